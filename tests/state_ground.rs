//! The FMU state carries the ground it stands on (the road inputs of its
//! last step): outputs after restoring, in the same or another instance,
//! and the restored-state check see that ground, not the restoring
//! instance's; a buffer with a ground value the input check would refuse
//! is refused, naming it.

mod fmi_common;
use fmi_common::*;

use std::ptr::null_mut;

use armoured_vehicle::model::vehicle::{SERIAL_GROUND_LEN, SERIAL_STATE_LEN};

/// A banked, graded, rough road, friction split between the sides.
const ROAD: [(&str, f64); 14] = [
    ("road_bank_angle", 0.12),
    ("road_grade_angle", -0.05),
    ("road_height_fl", 0.02),
    ("road_height_fr", -0.01),
    ("road_height_rl", 0.005),
    ("road_height_rr", 0.03),
    ("road_height_rate_fl", 0.4),
    ("road_height_rate_fr", -0.2),
    ("road_height_rate_rl", 0.1),
    ("road_height_rate_rr", 0.6),
    ("road_friction_scale_fl", 1.0),
    ("road_friction_scale_fr", 0.3),
    ("road_friction_scale_rl", 1.0),
    ("road_friction_scale_rr", 0.3),
];

fn set_road(f: &Fmu, road: &[(&str, f64)]) {
    for &(name, v) in road {
        assert_eq!(f.set_real(vr(name), v), fmi2OK, "{name}");
    }
}

fn level_road() -> Vec<(&'static str, f64)> {
    ROAD.iter()
        .map(|&(n, _)| {
            (
                n,
                if n.starts_with("road_friction") {
                    1.0
                } else {
                    0.0
                },
            )
        })
        .collect()
}

/// Initialized, then stepped over [`ROAD`] through a shot; the inputs then
/// set back to a level road, as an importer sets the next step's inputs
/// before it takes a state: the state's ground is still that of its last
/// step.
fn on_the_road() -> Fmu {
    let f = Fmu::initialized();
    set_road(&f, &ROAD);
    assert_eq!(
        f.set_real(vr("turret_bearing"), std::f64::consts::FRAC_PI_2),
        fmi2OK
    );
    f.run(200, 1e-3);
    set_road(&f, &level_road());
    f
}

/// The byte offset of the ground's `k`th value in a serialized state (the
/// ground comes before the model state's length and values, which end the
/// buffer before the checksum).
fn ground_at(buf: &[u8], k: usize) -> usize {
    buf.len() - 8 - 8 * SERIAL_STATE_LEN - 4 - 8 * SERIAL_GROUND_LEN + 8 * k
}

fn reseal(b: &mut [u8]) {
    let n = b.len() - 8;
    let sum = armoured_vehicle::fmi::serialization::fnv1a64(&b[..n]);
    b[n..].copy_from_slice(&sum.to_le_bytes());
}

#[test]
fn the_ground_slots_hold_the_last_steps_road() {
    let f = on_the_road();
    let s = get_state(&f);
    let b = serialize(&f, s);
    free_state(&f, s);
    for (k, &(name, v)) in ROAD.iter().enumerate() {
        let at = ground_at(&b, k);
        let stored = f64::from_le_bytes(b[at..at + 8].try_into().unwrap());
        assert_eq!(stored.to_bits(), v.to_bits(), "{name}");
    }
}

#[test]
fn a_state_on_a_banked_rough_split_road_restores_in_a_fresh_instance_bit_for_bit() {
    let f = on_the_road();
    let at_state = f.output_bits();
    let s = get_state(&f);
    let b = serialize(&f, s);
    free_state(&f, s);
    let after = f.run(150, 1e-3);

    // A fresh instance on a level road (its start values).
    let g = Fmu::initialized();
    let (r, gs) = deserialize(&g, &b);
    assert_eq!(r, fmi2OK, "{:?}", g.records());
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, gs) }, fmi2OK);
    assert_same(&[at_state], &[g.output_bits()]);
    // Continued, it follows the original step for step (the inputs the
    // buffer stores: the level road the original was set to).
    assert_same(&after, &g.run(150, 1e-3));
    free_state(&g, gs);
}

#[test]
fn an_fmu_state_set_into_another_instance_brings_its_ground() {
    let f = on_the_road();
    let at_state = f.output_bits();
    let s = get_state(&f);
    let after = f.run(100, 1e-3);
    let g = Fmu::initialized();
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, s) }, fmi2OK);
    assert_same(&[at_state], &[g.output_bits()]);
    assert_same(&after, &g.run(100, 1e-3));
    free_state(&f, s);
}

/// The state of [`on_the_road`] serialized with its ground's values
/// replaced by `road` (resealed), and the outcome of deserializing it into
/// a fresh instance.
fn with_ground(road: &[(&str, f64)]) -> (Fmu, Fmu, fmi2Status, fmi2FMUstate) {
    let f = on_the_road();
    let s = get_state(&f);
    let mut b = serialize(&f, s);
    free_state(&f, s);
    for (k, &(_, v)) in road.iter().enumerate() {
        let at = ground_at(&b, k);
        b[at..at + 8].copy_from_slice(&v.to_le_bytes());
    }
    reseal(&mut b);
    let g = Fmu::initialized();
    let (r, gs) = deserialize(&g, &b);
    (f, g, r, gs)
}

#[test]
fn the_outputs_at_the_state_depend_on_its_ground() {
    // Without this, the bitwise tests above could pass with a ground that
    // changes no output. The same state on a bank 0.01 rad less steep: the
    // gravity lever across the support and the gun's earth-frame elevation
    // change; on a road 5 mm lower under the front-left wheel: that tyre's
    // deflection and load; with the front-right friction 0.3 -> 0.6: the
    // tyre forces, so the lateral acceleration.
    for (k, change, outputs) in [
        (0, -0.01, &["stability_margin", "gun_elevation"][..]),
        (2, -0.005, &["normal_load_fl"][..]),
        (11, 0.3, &["lateral_acceleration"][..]),
    ] {
        let mut road = ROAD.to_vec();
        road[k].1 += change;
        let (f, g, r, gs) = with_ground(&road);
        assert_eq!(r, fmi2OK, "{:?}", g.records());
        assert_eq!(unsafe { fmi2SetFMUstate(g.c, gs) }, fmi2OK);
        for name in outputs {
            assert_ne!(
                g.real(vr(name)).to_bits(),
                f.real(vr(name)).to_bits(),
                "{name} with {} changed",
                ROAD[k].0
            );
        }
        free_state(&g, gs);
    }
}

#[test]
fn the_restored_state_check_uses_the_restored_ground() {
    // The state on its own road is accepted (the tests above). Read as if
    // it stood on a level, flat road, the road heights no longer press the
    // tyres where they did: a tyre's load at the state falls below the
    // smallest load the run recorded up to and including the state, which
    // no run reaches, so the check refuses it.
    let (_f, g, r, gs) = with_ground(&level_road());
    assert_eq!(r, fmi2Error);
    assert!(gs.is_null());
    assert!(
        g.has_message("smallest normal load of the run (N)"),
        "{:?}",
        g.records()
    );
}

#[test]
fn a_ground_value_out_of_its_range_or_nan_is_refused_naming_it() {
    let f = on_the_road();
    let s = get_state(&f);
    let b = serialize(&f, s);
    free_state(&f, s);
    // 36 deg of bank (the input takes 35), a friction scale of 2 (1.5),
    // a road height of 0.6 m (0.5), NaN on a rate.
    for (k, bad, named) in [
        (0, 36f64.to_radians(), "road_bank_rad"),
        (1, -0.7, "road_grade_rad"),
        (5, 0.6, "road_height_m[RR]"),
        (7, f64::NAN, "road_height_rate_m_s[FR]"),
        (11, 2.0, "road_friction_scale[FR]"),
        (13, 0.0, "road_friction_scale[RR]"),
    ] {
        let mut c = b.clone();
        let at = ground_at(&c, k);
        c[at..at + 8].copy_from_slice(&bad.to_le_bytes());
        reseal(&mut c);
        let g = Fmu::initialized();
        let (r, gs) = deserialize(&g, &c);
        assert_eq!(r, fmi2Error, "{named}");
        assert!(gs.is_null());
        assert!(
            g.has_message(&format!("the ground it stands on has {named} = {bad}")),
            "{named}: {:?}",
            g.records()
        );
        // The instance is still usable: reset, it takes the good state and
        // steps on from it.
        assert_eq!(unsafe { fmi2Reset(g.c) }, fmi2OK);
        let (r, gs) = deserialize(&g, &b);
        assert_eq!(r, fmi2OK, "{:?}", g.records());
        assert_eq!(unsafe { fmi2SetFMUstate(g.c, gs) }, fmi2OK);
        assert_eq!(g.run(5, 1e-3).len(), 5);
        free_state(&g, gs);
    }
}

#[test]
fn a_version_3_state_is_refused_as_an_older_releases() {
    let f = on_the_road();
    let s = get_state(&f);
    let mut b = serialize(&f, s);
    free_state(&f, s);
    b[8..12].copy_from_slice(&3u32.to_le_bytes());
    reseal(&mut b);
    let g = Fmu::initialized();
    let (r, gs) = deserialize(&g, &b);
    assert_eq!(r, fmi2Error);
    assert!(gs.is_null());
    assert!(
        g.has_message("format version 3 is an older release's"),
        "{:?}",
        g.records()
    );
}

#[test]
fn an_fmi2_state_on_the_road_restores_in_an_fmi3_instance_with_its_ground() {
    use fmi_common::fmi3::*;
    let f = on_the_road();
    let s = get_state(&f);
    let b = serialize(&f, s);
    free_state(&f, s);
    let g = Fmu3::new(false, false);
    g.init_at(0.0, None);
    let mut gs = null_mut();
    let r = unsafe { fmi3DeserializeFMUState(g.c, b.as_ptr(), b.len(), &mut gs) };
    assert_eq!(r, fmi3OK, "{:?}", g.records());
    assert_eq!(unsafe { fmi3SetFMUState(g.c, gs) }, fmi3OK);
    // FMI 3.0 publishes the normal loads as an array FL FR RL RR, at the
    // value reference of the front-left one.
    for (first, n) in [
        ("normal_load_fl", 4),
        ("wheel_lift_fl", 1),
        ("wheel_lift_rr", 1),
        ("stability_margin", 1),
        ("gun_elevation", 1),
        ("lateral_acceleration", 1),
    ] {
        let (st, v) = g.get_f64(vr(first), n);
        assert_eq!(st, fmi3OK, "{first}: {:?}", g.records());
        let wheels = ["fl", "fr", "rl", "rr"];
        for (k, x) in v.iter().enumerate() {
            let name = if n == 1 {
                first.to_string()
            } else {
                first.replace("fl", wheels[k])
            };
            assert_eq!(x.to_bits(), f.real(vr(&name)).to_bits(), "{name}");
        }
    }
    assert_eq!(unsafe { fmi3FreeFMUState(g.c, &mut gs) }, fmi3OK);
}
