//! Issue 27, part 4: what makes per-case and FMU state operations cheap
//! changes no result. The peak-slip tables are built once per tyre and
//! shared (a bounded cache, safe across threads) and give the same bits as
//! tables built anew; an FMU state shares the instance's parameters and
//! restores them with the dynamic state; deserialization into an instance
//! of the same parameters reuses what they derive, and is checked exactly
//! as deserialization into a fresh instance; a state taken with other
//! parameters (another instance, or before a parameter was set) brings its
//! own parameters back, as the FMU states always have.

mod fmi_common;
use fmi_common::fmi3::*;
use fmi_common::*;

use std::ptr::null_mut;

use armoured_vehicle::fmi::serialization::fnv1a64;
use armoured_vehicle::model::tyre::fast::{
    clear_peak_slip_cache, peak_slip_cache_len, Tyre, PEAK_SLIP_CACHE_CAPACITY,
};
use armoured_vehicle::model::tyre::TyreParams;
use armoured_vehicle::model::vehicle::{idx, SERIAL_STATE_LEN};
use armoured_vehicle::model::{Inputs, Vehicle, VehicleParams};

// ------------------------------------------------------- peak-slip tables

/// The forces of `tyre` over loads from unloaded to past the fitted range
/// and slips from pure to combined, as bits.
fn force_bits(tyre: &Tyre) -> Vec<u64> {
    let mut out = Vec::new();
    for fz_n in [0.0, 300.0, 2_500.0, 7_200.0, 14_500.0, 31_000.0, 60_000.0] {
        for alpha in [-0.4, -0.05, 0.0, 0.01, 0.12, 0.5] {
            for kappa in [-0.8, -0.02, 0.0, 0.03, 0.3] {
                let f = tyre.forces(fz_n, alpha, kappa);
                out.extend([f.fx_n.to_bits(), f.fy_n.to_bits(), f.mz_nm.to_bits()]);
            }
        }
    }
    out
}

#[test]
fn cached_tables_give_the_bits_of_tables_built_anew() {
    // An instance alive: the FMI layer empties the cache with the last one.
    let _alive = Fmu::new();
    for p in [TyreParams::default(), TyreParams::sae_870421()] {
        let fresh = Tyre::new_uncached(&p);
        let cached = Tyre::new(&p);
        let again = Tyre::new(&p);
        assert!(
            cached.shares_peak_slip_tables(&again),
            "a second tyre reuses the first's tables"
        );
        assert!(!fresh.shares_peak_slip_tables(&cached));
        assert_eq!(fresh.peak_slip_tabulated(), cached.peak_slip_tabulated());
        assert_eq!(force_bits(&fresh), force_bits(&cached));
    }
}

#[test]
fn only_what_the_tables_depend_on_selects_them() {
    // An instance alive: the FMI layer empties the cache with the last one.
    let _alive = Fmu::new();
    let base = TyreParams::default();
    let tyre = Tyre::new(&base);
    // Friction, stiffness and trail scales and the rated load scale the
    // formula around the tables: the same tables.
    let scaled = TyreParams {
        road_friction: 0.4,
        cornering_stiffness_scale: 0.9,
        trail_scale: 1.1,
        rated_load_n: 12_000.0,
        ..base.clone()
    };
    assert!(Tyre::new(&scaled).shares_peak_slip_tables(&tyre));
    // The fitted load range and a coefficient of a tabulated set change
    // the tables.
    let range = TyreParams {
        max_fit_load_kn: 7.5,
        ..base.clone()
    };
    assert!(!Tyre::new(&range).shares_peak_slip_tables(&tyre));
    let mut coefficient = base.clone();
    coefficient.longitudinal.a[7] += 1e-3;
    let other = Tyre::new(&coefficient);
    assert!(!other.shares_peak_slip_tables(&tyre));
    assert_eq!(
        force_bits(&other),
        force_bits(&Tyre::new_uncached(&coefficient))
    );
}

#[test]
fn the_cache_never_holds_more_than_its_capacity() {
    // An instance alive: the FMI layer empties the cache with the last one.
    let _alive = Fmu::new();
    for k in 0..PEAK_SLIP_CACHE_CAPACITY + 8 {
        let p = TyreParams {
            max_fit_load_kn: 6.0 + 0.01 * k as f64,
            ..TyreParams::default()
        };
        let tyre = Tyre::new(&p);
        assert!(peak_slip_cache_len() <= PEAK_SLIP_CACHE_CAPACITY);
        // Evicted or not, a tyre keeps its own tables, and they are right.
        assert_eq!(
            force_bits(&tyre)[..60],
            force_bits(&Tyre::new_uncached(&p))[..60]
        );
    }
}

/// 0.4 s of the firing case at `speed_m_s` from a vehicle built now, the
/// state vector's bits at the end.
fn run_bits(speed_m_s: f64, road_friction: f64) -> Vec<u64> {
    let mut p = VehicleParams::default();
    p.sim.initial_speed_m_s = speed_m_s;
    p.tyre.road_friction = road_friction;
    let mut u = Inputs {
        turret_bearing_rad: std::f64::consts::FRAC_PI_2,
        ..Inputs::default()
    };
    let mut v = Vehicle::new(p, &u).expect("valid parameters");
    v.advance_to(0.1, &u).expect("cruise");
    u.fire_trigger = true;
    v.advance_to(0.4, &u).expect("recoil");
    v.state().iter().map(|x| x.to_bits()).collect()
}

#[test]
fn vehicles_built_on_many_threads_at_once_are_those_built_alone() {
    let cases = [(40.0 / 3.6, 1.0), (60.0 / 3.6, 1.0), (60.0 / 3.6, 0.5)];
    let alone: Vec<_> = cases.iter().map(|&(v, mu)| run_bits(v, mu)).collect();
    clear_peak_slip_cache();
    let handles: Vec<_> = (0..6)
        .map(|k| {
            std::thread::spawn(move || {
                let (v, mu) = cases[k % cases.len()];
                (k % cases.len(), run_bits(v, mu))
            })
        })
        .collect();
    for h in handles {
        let (i, bits) = h.join().expect("no panic");
        assert_eq!(bits, alone[i], "case {i}");
    }
}

#[test]
fn parameters_compare_bit_for_bit() {
    let p = VehicleParams::default();
    let v = Vehicle::new(p.clone(), &Inputs::default()).unwrap();
    assert!(v.has_params(&p));
    let mut signed_zero = p.clone();
    signed_zero.tyre.lateral_relaxation_length_m = -0.0;
    assert!(signed_zero.validate().is_ok());
    assert!(
        !v.has_params(&signed_zero),
        "-0 is not 0 to a bit-for-bit check"
    );
    let mut heavier = p;
    heavier.ride.sprung_mass_kg += 1.0;
    assert!(!v.has_params(&heavier));
}

// ------------------------------------------------------------- FMU states

fn get_state(f: &Fmu) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    s
}

fn free_state(f: &Fmu, mut s: fmi2FMUstate) {
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, fmi2OK);
}

fn serialize(f: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut n) },
        fmi2OK
    );
    let mut buf = vec![0u8; n];
    let out = buf.as_mut_ptr() as *mut fmi2Byte;
    assert_eq!(unsafe { fmi2SerializeFMUstate(f.c, s, out, n) }, fmi2OK);
    buf
}

fn deserialize(f: &Fmu, buf: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = null_mut();
    let r =
        unsafe { fmi2DeSerializeFMUstate(f.c, buf.as_ptr() as *const fmi2Byte, buf.len(), &mut s) };
    (r, s)
}

/// A new instance in Initialization Mode, its experiment from 0 s.
fn in_initialization_mode() -> Fmu {
    let f = Fmu::new();
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
    }
    f
}

/// An instance after 0.3 s of the test scenario at `speed_m_s`.
fn running_at(speed_m_s: f64) -> Fmu {
    let f = in_initialization_mode();
    assert_eq!(f.set_real(vr("initial_speed"), speed_m_s), fmi2OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, fmi2OK);
    f.run(300, 1e-3);
    f
}

#[test]
fn a_deserialized_state_continues_bit_for_bit_into_the_same_or_a_fresh_instance() {
    let f = running_at(60.0 / 3.6);
    let s = get_state(&f);
    let buf = serialize(&f, s);
    let straight_on = f.run(150, 1e-3);

    // Into the instance that wrote it: its vehicle's parameters are the
    // buffer's, so nothing is derived again.
    let (r, same) = deserialize(&f, &buf);
    assert_eq!(r, fmi2OK, "{:?}", f.records());
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, same) }, fmi2OK);
    assert_same(&f.run(150, 1e-3), &straight_on);
    // Into a fresh instance: the vehicle is built from the buffer.
    let g = Fmu::named("fresh");
    let (r, fresh) = deserialize(&g, &buf);
    assert_eq!(r, fmi2OK, "{:?}", g.records());
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, fresh) }, fmi2OK);
    assert_same(&g.run(150, 1e-3), &straight_on);
    // Both restored states serialize to the very bytes they came from.
    assert_eq!(serialize(&f, same), buf);
    assert_eq!(serialize(&g, fresh), buf);
    free_state(&f, same);
    free_state(&g, fresh);
    free_state(&f, s);
}

#[test]
fn a_state_of_other_parameters_brings_its_parameters_back() {
    // A state of a 40 km/h instance set into a 60 km/h one, while its
    // owner lives: the instance runs on as the 40 km/h one, with its
    // parameters; then its own state brings the 60 km/h run back.
    let slow = running_at(40.0 / 3.6);
    let fast = running_at(60.0 / 3.6);
    let slow_state = get_state(&slow);
    let fast_state = get_state(&fast);
    let slow_on = slow.run(100, 1e-3);
    let fast_on = fast.run(100, 1e-3);
    assert_eq!(unsafe { fmi2SetFMUstate(fast.c, slow_state) }, fmi2OK);
    assert_eq!(fast.real(vr("initial_speed")), 40.0 / 3.6);
    assert_same(&fast.run(100, 1e-3), &slow_on);
    assert_eq!(unsafe { fmi2SetFMUstate(fast.c, fast_state) }, fmi2OK);
    assert_eq!(fast.real(vr("initial_speed")), 60.0 / 3.6);
    assert_same(&fast.run(100, 1e-3), &fast_on);

    // The same through bytes: the slow state deserialized by the fast
    // instance (other parameters: built once) restores the slow run.
    let buf = serialize(&slow, slow_state);
    let (r, s) = deserialize(&fast, &buf);
    assert_eq!(r, fmi2OK, "{:?}", fast.records());
    assert_eq!(unsafe { fmi2SetFMUstate(fast.c, s) }, fmi2OK);
    assert_eq!(fast.real(vr("initial_speed")), 40.0 / 3.6);
    assert_same(&fast.run(100, 1e-3), &slow_on);
    free_state(&fast, s);
    free_state(&fast, fast_state);
    free_state(&slow, slow_state);
}

#[test]
fn a_state_taken_before_a_parameter_was_set_restores_the_old_value() {
    let f = in_initialization_mode();
    let s = get_state(&f);
    assert_eq!(f.set_real(vr("sprung_mass"), 5_000.0), fmi2OK);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, fmi2OK);
    let default_mass = VehicleParams::default().ride.sprung_mass_kg;
    assert_eq!(f.real(vr("sprung_mass")), default_mass);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, fmi2OK);
    // The vehicle built is the default one: the same run as an instance
    // whose mass was never touched.
    let untouched = Fmu::initialized();
    assert_same(&f.run(200, 1e-3), &untouched.run(200, 1e-3));
    free_state(&f, s);
}

/// `buf` with model-state value `k` (0 is the model time) set to `value`,
/// resealed.
fn crafted(buf: &[u8], k: usize, value: f64) -> Vec<u8> {
    let mut b = buf.to_vec();
    let at = b.len() - 8 - 8 * SERIAL_STATE_LEN + 8 * k;
    b[at..at + 8].copy_from_slice(&value.to_le_bytes());
    let n = b.len() - 8;
    let sum = fnv1a64(&b[..n]);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

#[test]
fn the_instance_of_the_same_parameters_checks_restored_states_as_a_fresh_one() {
    let f = running_at(60.0 / 3.6);
    let s = get_state(&f);
    let buf = serialize(&f, s);
    let expected = f.run(100, 1e-3);
    for (k, value, quantity) in [
        (1 + idx::ROLL, 3.1, "roll angle (rad) = 3.1"),
        (1 + idx::VX, 300.0, "longitudinal speed vx (m/s)"),
        (1 + idx::HEAVE, 50.0, "heave (m)"),
    ] {
        let bad = crafted(&buf, k, value);
        let (r, none) = deserialize(&f, &bad);
        assert_eq!(r, fmi2Error, "{quantity}");
        assert!(none.is_null());
        assert!(
            f.has_message(quantity),
            "expected {quantity:?}: {:?}",
            f.records()
        );
        let f3 = Fmu3::new(false, false);
        f3.init_at(0.0, None);
        let mut s3: fmi3FMUState = null_mut();
        let r3 = unsafe { fmi3DeserializeFMUState(f3.c, bad.as_ptr(), bad.len(), &mut s3) };
        assert_eq!(r3, fmi3Error, "{quantity}");
        assert!(
            f3.has_message(quantity),
            "expected {quantity:?}: {:?}",
            f3.records()
        );
        // The standard's way out of Error: the good state restores, and
        // the run goes on as it did.
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, fmi2OK);
        assert_same(&f.run(100, 1e-3), &expected);
    }
    free_state(&f, s);
}

#[test]
fn fmi3_get_and_set_continue_bit_for_bit_and_keep_the_state() {
    let f3 = Fmu3::new(false, false);
    f3.init_at(0.0, None);
    let run = |from: usize| -> Vec<u64> {
        (from..from + 200)
            .flat_map(|k| {
                let t = k as f64 * 1e-3;
                assert_eq!(
                    f3.set_bool(vr("fire_trigger"), (0.1..0.15).contains(&t)),
                    fmi3OK
                );
                assert_eq!(f3.step(t, 1e-3).0, fmi3OK);
                let (r, v) = f3.get_f64(vr("roll_angle"), 1);
                assert_eq!(r, fmi3OK);
                v.into_iter().map(f64::to_bits)
            })
            .collect()
    };
    let _ = run(0);
    let mut s: fmi3FMUState = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(f3.c, &mut s) }, fmi3OK);
    let first = run(200);
    for _ in 0..2 {
        assert_eq!(unsafe { fmi3SetFMUState(f3.c, s) }, fmi3OK);
        assert_eq!(run(200), first);
    }
    assert_eq!(unsafe { fmi3FreeFMUState(f3.c, &mut s) }, fmi3OK);
}
