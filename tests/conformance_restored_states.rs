//! Restored FMU states are checked against what the model can reach
//! (issue 26): serialized states with a valid checksum but impossible
//! physics are refused by both APIs with a reason that names the quantity,
//! and valid states (one during a recoil pulse, and states saved at many
//! times of the paper's eight firing cases) are accepted and continue, the
//! paper cases bit for bit.
//!
//! The crafted states are made black-box from real ones: the serialized
//! format (docs/hardening.md) ends with the model's state vector (k f64
//! values, after its length k as u32) and the FNV-1a checksum; a slot of the
//! vector is found by its value (the output it equals at that instant, or
//! an input set to a value nothing else has), changed, and the length and
//! checksum are written anew.

mod fmi_common;
use fmi_common::*;

use armoured_vehicle::fmi3::api as f3;
use armoured_vehicle::model::vehicle::{idx, SERIAL_STATE_LEN};
use armoured_vehicle::study::paper_cases;
use std::ptr::null_mut;

// ------------------------------------------------------------ the format

fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// A serialized state with its model vector located.
#[derive(Clone)]
struct Serialized {
    bytes: Vec<u8>,
    /// Byte offset of the model vector's first value.
    at: usize,
    len: usize,
}

impl Serialized {
    fn new(bytes: Vec<u8>) -> Serialized {
        let n = bytes.len();
        // The vector's length k sits 8k + 4 bytes before the checksum (k
        // the model's: a search for any k that fits can hit a coincidence).
        let len = SERIAL_STATE_LEN;
        let p = n - 8 - 8 * len - 4;
        assert_eq!(
            u32::from_le_bytes(bytes[p..p + 4].try_into().unwrap()) as usize,
            len,
            "no model vector in the serialized state"
        );
        Serialized {
            at: n - 8 - 8 * len,
            bytes,
            len,
        }
    }
    fn get(&self, i: usize) -> f64 {
        let p = self.at + 8 * i;
        f64::from_le_bytes(self.bytes[p..p + 8].try_into().unwrap())
    }
    fn set(&mut self, i: usize, v: f64) {
        let p = self.at + 8 * i;
        self.bytes[p..p + 8].copy_from_slice(&v.to_le_bytes());
    }
    /// The first slot holding exactly `v`.
    fn find(&self, v: f64, what: &str) -> usize {
        (0..self.len)
            .find(|&i| self.get(i).to_bits() == v.to_bits())
            .unwrap_or_else(|| panic!("no slot holds {what} = {v}"))
    }
    /// The last slot holding exactly `v`: the running summary sits at the
    /// vector's end, after the state whose present value it may equal.
    fn rfind(&self, v: f64, what: &str) -> usize {
        (0..self.len)
            .rev()
            .find(|&i| self.get(i).to_bits() == v.to_bits())
            .unwrap_or_else(|| panic!("no slot holds {what} = {v}"))
    }
    fn restamped(mut self) -> Vec<u8> {
        let n = self.bytes.len();
        self.bytes[12..20].copy_from_slice(&(n as u64).to_le_bytes());
        let sum = fnv1a64(&self.bytes[..n - 8]);
        self.bytes[n - 8..].copy_from_slice(&sum.to_le_bytes());
        self.bytes
    }
}

fn serialize2(f: &Fmu) -> Vec<u8> {
    let mut s = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    let mut n = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut n) },
        fmi2OK
    );
    let mut b = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, s, b.as_mut_ptr() as *mut fmi2Byte, n) },
        fmi2OK
    );
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, fmi2OK);
    b
}

/// Restores `bytes` into a fresh FMI 2.0 instance: Ok(instance) if both
/// fmi2DeSerializeFMUstate and fmi2SetFMUstate accept it, else the
/// refusal's logged messages.
fn restore2(bytes: &[u8]) -> Result<Fmu, String> {
    let f = Fmu::try_new("restored", GUID, fmi2CoSimulation, false)
        .0
        .unwrap();
    let mut s = null_mut();
    let st = unsafe {
        fmi2DeSerializeFMUstate(f.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
    };
    let st = if st == fmi2OK {
        let r = unsafe { fmi2SetFMUstate(f.c, s) };
        unsafe { fmi2FreeFMUstate(f.c, &mut s) };
        r
    } else {
        st
    };
    if st == fmi2OK {
        f.clear();
        Ok(f)
    } else {
        assert_eq!(st, fmi2Error);
        let text: Vec<String> = f.records().into_iter().map(|r| r.message).collect();
        assert!(!text.is_empty(), "refused without a reason");
        Err(text.join(" | "))
    }
}

/// The same through the FMI 3.0 API; Err(messages) when refused.
fn restore3(bytes: &[u8]) -> Result<(), String> {
    let f = fmi_common::fmi3::Fmu3::new(false, false);
    let mut s = null_mut();
    let mut st = unsafe { f3::fmi3DeserializeFMUState(f.c, bytes.as_ptr(), bytes.len(), &mut s) };
    if st == 0 {
        st = unsafe { f3::fmi3SetFMUState(f.c, s) };
        unsafe { f3::fmi3FreeFMUState(f.c, &mut s) };
    }
    if st == 0 {
        Ok(())
    } else {
        let text: Vec<String> = f.records().into_iter().map(|r| r.message).collect();
        assert!(!text.is_empty(), "FMI 3.0 refused without a reason");
        Err(text.join(" | "))
    }
}

// ---------------------------------------------------- the crafted states

/// A valid state 0.4 s into the firing scenario of the harness (a shot at
/// 0.1 s, steering), with an AFS input, a brake torque and a bearing set
/// to values no other slot holds.
const AFS_RAD: f64 = 0.123_456_789;
const BEARING_RAD: f64 = 1.234_567_891;
const BRAKE_NM: f64 = 321.987_654;

/// The running summary's six values (peak |yaw rate|, peak |yaw angle|,
/// peak |roll angle|, smallest normal load, lift-off duration, first
/// lift-off time) stand just before the tip-over time.
const SUMMARY_LEN: usize = 6;

struct Base {
    ser: Serialized,
    time_s: f64,
    slot: std::collections::BTreeMap<&'static str, usize>,
}

fn base() -> Base {
    let f = Fmu::initialized();
    assert_eq!(f.set_real(vr("afs_road_wheel_angle"), AFS_RAD), fmi2OK);
    assert_eq!(f.set_real(vr("turret_bearing"), BEARING_RAD), fmi2OK);
    assert_eq!(f.set_real(vr("brake_torque_fl"), BRAKE_NM), fmi2OK);
    f.run(400, 1e-3);
    let ser = Serialized::new(serialize2(&f));
    let time_s = f.time();
    let mut slot = std::collections::BTreeMap::new();
    for out in [
        "roll_angle",
        "pitch_angle",
        "yaw_rate",
        "longitudinal_speed",
        "lateral_speed",
        "recoil_force",
        "peak_abs_roll_angle",
        "peak_abs_yaw_rate",
        "heave",
        "wheel_speed_fl",
    ] {
        let v = f.real(vr(out));
        let at = if out.starts_with("peak_") {
            ser.rfind(v, out)
        } else {
            ser.find(v, out)
        };
        slot.insert(out, at);
    }
    // Two slots by the state layout (`Vehicle::write_state`: the model
    // time, the state vector, ..., the running summary, the tip-over time):
    // no output gives a hub's displacement, and the smallest load of the
    // run may be 0 like the summary's lift-off values after it.
    slot.insert("wheel_z_rl", 1 + idx::WHEEL_Z + 2);
    let min_load_at = ser.len - 1 - SUMMARY_LEN + 3;
    assert_eq!(ser.get(min_load_at), f.real(vr("min_normal_load")));
    slot.insert("min_normal_load", min_load_at);
    slot.insert("afs", ser.find(AFS_RAD, "the AFS input"));
    slot.insert("bearing", ser.find(BEARING_RAD, "the bearing input"));
    slot.insert("brake", ser.find(BRAKE_NM, "the brake input"));
    slot.insert("shot_start", ser.find(0.1, "the shot's start"));
    slot.insert("shots", ser.find(1.0, "the shot count"));
    slot.insert("time", 0);
    slot.insert("tip_over_time", ser.len - 1);
    assert_eq!(ser.get(ser.len - 1), -1.0, "no tip-over: the marker -1");
    assert!(
        slot["shots"] == slot["shot_start"] + 1,
        "the count follows the start"
    );
    Base { ser, time_s, slot }
}

/// (what, the slots and values to write, words of which the reason must
/// name one).
type Case = (
    &'static str,
    Vec<(&'static str, f64)>,
    &'static [&'static str],
);

fn crafted(b: &Base) -> Vec<Case> {
    let t = b.time_s;
    let words = |kind: &str| -> &'static [&'static str] {
        match kind {
            "roll" => &["roll"],
            "pitch" => &["pitch"],
            "speed" => &["speed", "vx", "velocity"],
            "lateral" => &["speed", "vy", "lateral"],
            "yaw" => &["yaw"],
            "heave" => &["heave", "height", "vertical"],
            "shot" => &["shot", "pulse", "recoil"],
            "afs" => &["afs", "road_wheel", "road-wheel", "road wheel"],
            "tip" => &["tip"],
            "tip_roll" => &["tip", "roll"],
            "peak_roll" => &["peak", "roll", "summary"],
            "peak_yaw" => &["peak", "yaw", "summary"],
            "time" => &["time"],
            "wheel" => &["wheel", "vertical"],
            "min_load" => &["normal load", "smallest"],
            _ => &["finite", "nan", "roll"],
        }
    };
    vec![
        (
            "roll 3.1 rad, no tip-over recorded",
            vec![("roll_angle", 3.1)],
            words("roll"),
        ),
        (
            "roll -3.1 rad, no tip-over recorded",
            vec![("roll_angle", -3.1)],
            words("roll"),
        ),
        (
            "roll 1.0 rad, past the tip-over angle",
            vec![("roll_angle", 1.0)],
            words("roll"),
        ),
        ("pitch 1.5 rad", vec![("pitch_angle", 1.5)], words("pitch")),
        (
            "pitch -1.5 rad",
            vec![("pitch_angle", -1.5)],
            words("pitch"),
        ),
        (
            "vx 300 m/s",
            vec![("longitudinal_speed", 300.0)],
            words("speed"),
        ),
        (
            "vx -100 m/s",
            vec![("longitudinal_speed", -100.0)],
            words("speed"),
        ),
        (
            "vy 200 m/s",
            vec![("lateral_speed", 200.0)],
            words("lateral"),
        ),
        (
            "vy -200 m/s",
            vec![("lateral_speed", -200.0)],
            words("lateral"),
        ),
        (
            "yaw rate 100 rad/s",
            vec![("yaw_rate", 100.0)],
            words("yaw"),
        ),
        (
            "yaw rate -100 rad/s",
            vec![("yaw_rate", -100.0)],
            words("yaw"),
        ),
        ("heave +50 m", vec![("heave", 50.0)], words("heave")),
        (
            "heave -50 m, below the road",
            vec![("heave", -50.0)],
            words("heave"),
        ),
        (
            "a pulse starting 1 s in the future",
            vec![("shot_start", t + 1.0)],
            words("shot"),
        ),
        (
            "a pulse starting 10 ms ahead",
            vec![("shot_start", t + 0.01)],
            words("shot"),
        ),
        (
            "a fractional shot count",
            vec![("shots", 1.5)],
            words("shot"),
        ),
        (
            "a negative shot count",
            vec![("shots", -1.0)],
            words("shot"),
        ),
        (
            "road_wheel_angle input 4.99 rad",
            vec![("afs", 4.99)],
            words("afs"),
        ),
        (
            "road_wheel_angle input -4.99 rad",
            vec![("afs", -4.99)],
            words("afs"),
        ),
        (
            "tip-over 1 s in the past, stepping on",
            vec![("tip_over_time", t - 1.0)],
            words("tip"),
        ),
        (
            "tip-over 10 ms in the past, stepping on",
            vec![("tip_over_time", t - 0.01)],
            words("tip"),
        ),
        (
            "tip-over in the future",
            vec![("tip_over_time", t + 1.0)],
            words("tip"),
        ),
        (
            "tip-over recorded, roll 0",
            vec![("tip_over_time", t), ("roll_angle", 0.0)],
            words("tip_roll"),
        ),
        (
            "peak roll below the roll",
            vec![("peak_abs_roll_angle", 0.0)],
            words("peak_roll"),
        ),
        (
            "peak yaw rate below the yaw rate",
            vec![("peak_abs_yaw_rate", 0.0)],
            words("peak_yaw"),
        ),
        (
            "model time half a step off",
            vec![("time", t + 0.5e-3)],
            words("time"),
        ),
        (
            "model time a whole second off",
            vec![("time", t - 1.0)],
            words("time"),
        ),
        ("roll NaN", vec![("roll_angle", f64::NAN)], words("nan")),
        (
            "a hub 3 m below its static height",
            vec![("wheel_z_rl", -3.0)],
            words("wheel"),
        ),
        (
            "smallest normal load of the run above the present",
            vec![("min_normal_load", 1e9)],
            words("min_load"),
        ),
    ]
}

/// The exact words (quantity, and value where it is given) with which the
/// refusal of some of the cases names what it refused.
fn exact_reason(what: &str) -> Option<&'static str> {
    Some(match what {
        "roll 3.1 rad, no tip-over recorded" => "roll angle (rad) = 3.1",
        "pitch -1.5 rad" => "pitch angle (rad)",
        "vx 300 m/s" => "longitudinal speed vx (m/s) = 300",
        "vy -200 m/s" => "lateral speed vy (m/s)",
        "heave +50 m" => "heave (m) = 50",
        "a hub 3 m below its static height" => "wheel vertical displacement",
        "a pulse starting 1 s in the future" => "recoil pulse start (s)",
        "road_wheel_angle input 4.99 rad" => "road wheel angle (rad)",
        "smallest normal load of the run above the present" => "smallest normal load of the run",
        "peak roll below the roll" => "peak |roll angle| (rad)",
        "tip-over 10 ms in the past, stepping on" => {
            "a tip-over is recorded, in state StepComplete"
        }
        _ => return None,
    })
}

fn craft(b: &Base, edits: &[(&str, f64)]) -> Vec<u8> {
    let mut s = b.ser.clone();
    for (name, v) in edits {
        s.set(b.slot[name], *v);
    }
    s.restamped()
}

#[test]
fn the_base_state_restores_in_both_apis() {
    let b = base();
    let bytes = b.ser.clone().restamped();
    assert!(restore2(&bytes).is_ok());
    assert!(restore3(&bytes).is_ok());
}

#[test]
fn impossible_states_are_refused_by_both_apis_naming_the_quantity() {
    let b = base();
    let cases = crafted(&b);
    assert_eq!(cases.len(), 30);
    let apis = 2 * cases.len();
    let mut wrong = Vec::new();
    for (what, edits, words) in cases {
        let bytes = craft(&b, &edits);
        for (api, r) in [
            ("FMI 2.0", restore2(&bytes).map(|_| ())),
            ("FMI 3.0", restore3(&bytes)),
        ] {
            match r {
                Ok(()) => wrong.push(format!("{api}: {what}: accepted")),
                Err(m) => {
                    let lower = m.to_lowercase();
                    if !words.iter().any(|w| lower.contains(w)) {
                        wrong.push(format!(
                            "{api}: {what}: refused as {m:?}, naming none of {words:?}"
                        ));
                    }
                    if let Some(exact) = exact_reason(what) {
                        if !m.contains(exact) {
                            wrong
                                .push(format!("{api}: {what}: refused as {m:?}, not as {exact:?}"));
                        }
                    }
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {apis}:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

// ------------------------------------------------- valid states continue

/// A state taken 20 ms into the recoil pulse of a broadside shot (the
/// harness's `after_a_shot`) restores in both APIs and steps on.
#[test]
fn a_valid_state_during_the_recoil_pulse_restores_in_both_apis_and_steps_on() {
    let bytes = serialize2(&after_a_shot());
    let g = restore2(&bytes).unwrap_or_else(|m| panic!("FMI 2.0 refused: {m}"));
    assert_eq!(g.step(g.time(), 1e-3), fmi2OK, "{:?}", g.records());
    restore3(&bytes).unwrap_or_else(|m| panic!("FMI 3.0 refused: {m}"));
}

/// The paper's eight cases through the FMI 2.0 API (the FMU's own shot at
/// `scheduled_shot_time`, no steering): states saved every 0.25 s from 0
/// to 4.75 s restore in a fresh instance of either standard and continue
/// bit for bit with the uninterrupted run (0.25 s of 1 ms steps each).
#[test]
fn valid_states_of_the_paper_cases_restore_and_continue_bit_for_bit() {
    let h = 1e-3;
    let n = 5000;
    for (case, _) in paper_cases() {
        let f = Fmu::new();
        unsafe {
            assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        }
        assert_eq!(
            f.set_real(vr("initial_speed"), case.speed_km_h / 3.6),
            fmi2OK
        );
        assert_eq!(
            f.set_real(vr("turret_bearing"), case.bearing_deg.to_radians()),
            fmi2OK
        );
        let round = variables::by_name("ammunition")
            .unwrap()
            .enumeration()
            .unwrap()
            .items
            .iter()
            .position(|i| {
                i.name
                    .contains(if case.ammunition.projectile_mass_kg > 5.0 {
                        "75"
                    } else {
                        "57"
                    })
            })
            .unwrap() as i32
            + 1;
        assert_eq!(f.set_integer(vr("ammunition"), round), fmi2OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, fmi2OK);
        let mut saved = Vec::new();
        let mut outputs = Vec::with_capacity(n);
        for k in 0..n {
            if k % 250 == 0 {
                saved.push((k, serialize2(&f)));
            }
            assert_eq!(f.step(k as f64 * h, h), fmi2OK, "{case:?} at step {k}");
            outputs.push(f.output_bits());
        }
        for (k, bytes) in saved {
            let g = restore2(&bytes).unwrap_or_else(|m| panic!("{case:?} at {k}: {m}"));
            for (j, expected) in outputs.iter().enumerate().skip(k).take(250) {
                assert_eq!(g.step(j as f64 * h, h), fmi2OK);
                assert_eq!(&g.output_bits(), expected, "{case:?}: from {k}, step {j}");
            }
            restore3(&bytes).unwrap_or_else(|m| panic!("FMI 3.0, {case:?} at {k}: {m}"));
        }
    }
}
