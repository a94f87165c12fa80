//! FMI 3.0.1 Co-Simulation, clause by clause: each test takes one "shall",
//! "must" or "is only allowed" of the standard about a call this FMU offers
//! and checks it black-box through the exported fmi3 functions. A test's
//! name starts with the clause's section number (FMI 3.0.1, as numbered in
//! the published document); docs/fmi3.md ("Conformance") has the table of
//! clauses, tests and deliberate deviations.

mod conformance;
mod fmi_common;
use fmi_common::fmi3::*;
use fmi_common::{vr, Log, Record, GUID};

use std::cell::RefCell;
use std::ffi::CString;
use std::os::raw::c_void;
use std::ptr::{null, null_mut};

// ------------------------------------------------------------- harness

/// The importer's side of one instance: its log, and what its
/// intermediate-update callback saw and asks for.
#[derive(Default)]
#[repr(C)]
struct Env {
    /// First, so that the shared logMessage callback (`record3`) may read
    /// the environment as its `Log`.
    log: Log,
    /// (intermediateUpdateTime, intermediateStepFinished, canReturnEarly).
    updates: RefCell<Vec<(f64, bool, bool)>>,
    /// Ask for an early return at the first intermediate point at or after
    /// this time (with earlyReturnTime = that point).
    early_at: RefCell<Option<f64>>,
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn intermediate_update(
    env: *mut c_void,
    time: f64,
    _set_requested: u8,
    _get_allowed: u8,
    finished: u8,
    can_return_early: u8,
    early_requested: *mut u8,
    early_time: *mut f64,
) {
    let e = &*(env as *const Env);
    e.updates
        .borrow_mut()
        .push((time, finished != 0, can_return_early != 0));
    if let Some(at) = *e.early_at.borrow() {
        if time >= at && can_return_early != 0 {
            *early_requested = 1;
            *early_time = time;
        }
    }
}

#[derive(Clone, Copy, Default)]
struct Opts {
    logging_on: bool,
    event_mode: bool,
    early_return: bool,
    callback: bool,
}

/// Logging on, nothing else.
const LOGGING: Opts = Opts {
    logging_on: true,
    event_mode: false,
    early_return: false,
    callback: false,
};

struct Inst {
    c: fmi3Instance,
    env: Box<Env>,
}

impl Inst {
    fn try_new(o: Opts, name: &str, token: &str) -> (Option<Inst>, Box<Env>) {
        let env = Box::<Env>::default();
        let name = CString::new(name).unwrap();
        let token = CString::new(token).unwrap();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                fmi3False,
                u8::from(o.logging_on),
                u8::from(o.event_mode),
                u8::from(o.early_return),
                null(),
                0,
                &*env as *const Env as *mut c_void,
                Some(record3),
                if o.callback {
                    Some(intermediate_update)
                } else {
                    None
                },
            )
        };
        if c.is_null() {
            (None, env)
        } else {
            (Some(Inst { c, env }), Box::default())
        }
    }

    fn new(o: Opts) -> Inst {
        Self::try_new(o, "conformance3", GUID)
            .0
            .expect("instantiate")
    }

    fn enter_init(&self, start: f64, stop: Option<f64>) -> fmi3Status {
        unsafe {
            fmi3EnterInitializationMode(
                self.c,
                fmi3False,
                0.0,
                start,
                u8::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// Initialized and in Step Mode (through Event Mode when used).
    fn ready(o: Opts, stop: Option<f64>) -> Inst {
        let f = Inst::new(o);
        assert_eq!(f.enter_init(0.0, stop), fmi3OK);
        assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
        if o.event_mode {
            f.update_discrete_states();
            assert_eq!(unsafe { fmi3EnterStepMode(f.c) }, fmi3OK);
        }
        f.clear();
        f
    }

    /// (status, discreteStatesNeedUpdate, terminateSimulation,
    /// nextEventTimeDefined, nextEventTime).
    fn update_discrete_states(&self) -> (fmi3Status, bool, bool, bool, f64) {
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (9, 9, 9, 9, 9, f64::NAN);
        let s = unsafe {
            fmi3UpdateDiscreteStates(self.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t)
        };
        (s, a != 0, b != 0, e != 0, t)
    }

    fn step(&self, t: f64, h: f64) -> Step3 {
        let (mut e, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let s = unsafe {
            fmi3DoStep(
                self.c, t, h, fmi3False, &mut e, &mut term, &mut early, &mut last,
            )
        };
        (s, e != 0, term != 0, early != 0, last)
    }

    fn set_f64(&self, name: &str, v: f64) -> fmi3Status {
        let r = vr(name);
        unsafe { fmi3SetFloat64(self.c, &r, 1, &v, 1) }
    }

    fn set_bool(&self, name: &str, v: bool) -> fmi3Status {
        let r = vr(name);
        let b = u8::from(v);
        unsafe { fmi3SetBoolean(self.c, &r, 1, &b, 1) }
    }

    fn set_i64(&self, name: &str, v: i64) -> fmi3Status {
        let r = vr(name);
        unsafe { fmi3SetInt64(self.c, &r, 1, &v, 1) }
    }

    fn f64(&self, name: &str) -> f64 {
        let r = vr(name);
        let mut x = f64::NAN;
        let s = unsafe { fmi3GetFloat64(self.c, &r, 1, &mut x, 1) };
        assert_eq!(s, fmi3OK, "get {name}: {:?}", self.records());
        x
    }

    fn bits(&self, names: &[&str]) -> Vec<u64> {
        names.iter().map(|n| self.f64(n).to_bits()).collect()
    }

    fn records(&self) -> Vec<Record> {
        self.env.log.records.lock().unwrap().clone()
    }

    fn clear(&self) {
        self.env.log.records.lock().unwrap().clear();
        self.env.updates.borrow_mut().clear();
    }

    fn get_state(&self) -> fmi3FMUState {
        let mut s = null_mut();
        assert_eq!(unsafe { fmi3GetFMUState(self.c, &mut s) }, fmi3OK);
        assert!(!s.is_null());
        s
    }

    fn free_state(&self, mut s: fmi3FMUState) {
        assert_eq!(unsafe { fmi3FreeFMUState(self.c, &mut s) }, fmi3OK);
    }

    fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0;
        assert_eq!(
            unsafe { fmi3SerializedFMUStateSize(self.c, s, &mut n) },
            fmi3OK
        );
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe { fmi3SerializeFMUState(self.c, s, buf.as_mut_ptr(), n) },
            fmi3OK
        );
        buf
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

/// The outputs compared bit for bit in continuation tests.
const WATCHED: [&str; 8] = [
    "yaw_rate",
    "lateral_displacement",
    "roll_angle",
    "heave",
    "longitudinal_speed",
    "recoil_force",
    "road_wheel_angle",
    "normal_load",
];

/// The firing scenario of the harness: trigger held 0.1 to 0.15 s, bearing
/// at its start value (90 deg), steering sine; steps k*h.
fn run(f: &Inst, k0: usize, n: usize, h: f64) -> Vec<Vec<u64>> {
    let mut out = Vec::new();
    for k in k0..k0 + n {
        let t = k as f64 * h;
        assert_eq!(f.set_bool("fire_trigger", (0.1..0.15).contains(&t)), fmi3OK);
        assert_eq!(
            f.set_f64("steering_wheel_angle", 0.2 * (3.0 * t).sin()),
            fmi3OK
        );
        let (s, ..) = f.step(t, h);
        assert_eq!(s, fmi3OK, "{:?}", f.records());
        out.push(f.bits(&WATCHED[..7]));
    }
    out
}

/// A custom round five times the 75 mm projectile's mass fired broadside:
/// far beyond what the hull holds on its wheels (tests/fmi_outcomes.rs).
fn heavy_round(f: &Inst) {
    assert_eq!(f.set_i64("ammunition", 3), fmi3OK);
    assert_eq!(f.set_f64("custom_projectile_mass", 40.0), fmi3OK);
}

/// In Step Mode with the heavy round loaded and the trigger pulled.
fn about_to_tip(o: Opts) -> Inst {
    let f = Inst::new(o);
    assert_eq!(f.enter_init(0.0, None), fmi3OK);
    heavy_round(&f);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    if o.event_mode {
        f.update_discrete_states();
        assert_eq!(unsafe { fmi3EnterStepMode(f.c) }, fmi3OK);
    }
    assert_eq!(f.set_bool("fire_trigger", true), fmi3OK);
    f.clear();
    f
}

/// Steps by h until the first status other than OK; (k, step result).
fn step_until_not_ok(f: &Inst, h: f64, limit: usize) -> (usize, Step3) {
    let mut t = 0.0;
    for k in 0..limit {
        let r = f.step(t, h);
        if r.0 != fmi3OK || r.2 {
            return (k, r);
        }
        t = r.4;
    }
    panic!("no step other than OK in {limit} steps");
}

// ------------------------------------------------ 2.2.1 the C-API itself

/// 2.2.1: FMI functions must not change global settings such as the
/// floating-point control word; one that changes it must restore it. The
/// importer's rounding mode and flush-to-zero bits (the control part of
/// MXCSR, flags masked off) are the same after every call of a run.
#[cfg(target_arch = "x86_64")]
#[test]
fn s2_2_1_calls_leave_the_floating_point_control_word_as_they_found_it() {
    conformance::under_each_control_word(|check| {
        let o = Opts {
            event_mode: true,
            early_return: true,
            callback: true,
            logging_on: true,
        };
        let f = Inst::new(o);
        check("fmi3InstantiateCoSimulation");
        f.enter_init(0.0, Some(2.0));
        check("fmi3EnterInitializationMode");
        unsafe { fmi3ExitInitializationMode(f.c) };
        check("fmi3ExitInitializationMode");
        f.update_discrete_states();
        unsafe { fmi3EnterStepMode(f.c) };
        check("fmi3EnterStepMode");
        let mut t = 0.0;
        for _ in 0..30 {
            let r = f.step(t, 0.1);
            check("fmi3DoStep");
            t = r.4;
            if r.1 {
                unsafe { fmi3EnterEventMode(f.c) };
                f.update_discrete_states();
                unsafe { fmi3EnterStepMode(f.c) };
                check("Event Mode");
            }
        }
        let s = f.get_state();
        let _ = f.serialize(s);
        f.free_state(s);
        check("the state functions");
        drop(f);
        check("fmi3FreeInstance");
    });
}

// ---------------------------------- 2.2.5 version of the header files

/// 2.2.5: fmi3GetVersion returns the version of the header files the FMU
/// was compiled with, "3.0" for FMI 3.0.x, matching the description's
/// fmiVersion major and minor.
#[test]
fn s2_2_5_get_version_is_that_of_the_fmi3_headers() {
    let v = unsafe { std::ffi::CStr::from_ptr(fmi3GetVersion()) };
    assert_eq!(v.to_str().unwrap(), "3.0");
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription-fmi3.xml"
    ))
    .unwrap();
    assert!(xml.contains(r#"fmiVersion="3.0"#));
}

// ------------------------------------- 2.2.4 status returned by functions

/// 2.2.4: on illegal arguments the FMU must return fmi3Error: an unknown
/// value reference, a NULL values pointer, an nValues that does not match,
/// a value reference of the wrong type, an array element that is not an
/// FMI 3.0 variable.
#[test]
fn s2_2_4_illegal_arguments_return_error() {
    let yaw = vr("yaw_rate");
    let trig = vr("fire_trigger");
    let second_load = vr("normal_load_fr");
    type Bad = fn(fmi3Instance, u32, u32, u32) -> fmi3Status;
    let cases: [(&str, Bad); 5] = [
        ("unknown value reference", |c, _, _, _| {
            let (r, mut x) = (99_999u32, 0.0);
            unsafe { fmi3GetFloat64(c, &r, 1, &mut x, 1) }
        }),
        ("NULL values", |c, yaw, _, _| unsafe {
            fmi3GetFloat64(c, &yaw, 1, null_mut(), 1)
        }),
        ("nValues too large", |c, yaw, _, _| {
            let mut x = [0.0; 2];
            unsafe { fmi3GetFloat64(c, &yaw, 1, x.as_mut_ptr(), 2) }
        }),
        ("a Boolean through fmi3GetFloat64", |c, _, trig, _| {
            let mut x = 0.0;
            unsafe { fmi3GetFloat64(c, &trig, 1, &mut x, 1) }
        }),
        ("an array's second element", |c, _, _, el| {
            let mut x = 0.0;
            unsafe { fmi3GetFloat64(c, &el, 1, &mut x, 1) }
        }),
    ];
    for (what, call) in cases {
        let f = Inst::ready(Opts::default(), None);
        assert_eq!(call(f.c, yaw, trig, second_load), fmi3Error, "{what}");
        assert!(
            f.records().iter().any(|r| r.status == fmi3Error),
            "{what}: no reason logged"
        );
    }
}

/// 2.2.4: a call the state machine does not allow in the current state
/// must return fmi3Error (DoStep before initialization, ExitInitialization
/// twice, EnterStepMode in Step Mode, UpdateDiscreteStates in Step Mode).
#[test]
fn s2_2_4_a_call_not_allowed_in_the_state_returns_error() {
    let f = Inst::new(Opts::default());
    assert_eq!(f.step(0.0, 1e-3).0, fmi3Error);
    let f = Inst::new(Opts::default());
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3Error);
    let f = Inst::ready(Opts::default(), None);
    assert_eq!(unsafe { fmi3EnterStepMode(f.c) }, fmi3Error);
    let f = Inst::ready(Opts::default(), None);
    assert_eq!(f.update_discrete_states().0, fmi3Error);
}

/// 2.2.4: setting a variable that may not be set in the state (the
/// standard's example is a constant; here a fixed parameter after
/// initialization, and an output) must return fmi3Error.
#[test]
fn s2_2_4_setting_what_may_not_be_set_returns_error() {
    let f = Inst::ready(Opts::default(), None);
    assert_eq!(f.set_f64("sprung_mass", 12_000.0), fmi3Error);
    let f = Inst::ready(Opts::default(), None);
    assert_eq!(f.set_f64("yaw_rate", 0.0), fmi3Error);
    assert!(f.records().iter().any(|r| r.status == fmi3Error));
}

/// 2.2.4: after fmi3Error a previously retrieved FMU state can be restored
/// with fmi3SetFMUState, and the run continues from it as if nothing
/// happened.
#[test]
fn s2_2_4_after_an_error_a_saved_state_is_restored_and_continues() {
    let f = Inst::ready(Opts::default(), None);
    run(&f, 0, 100, 1e-3);
    let s = f.get_state();
    let expected = run(&f, 100, 100, 1e-3);
    assert_eq!(
        f.step(123.0, 1e-3).0,
        fmi3Error,
        "a wrong communication point"
    );
    assert_eq!(
        unsafe { fmi3SetFMUState(f.c, s) },
        fmi3OK,
        "{:?}",
        f.records()
    );
    assert_eq!(run(&f, 100, 100, 1e-3), expected);
    f.free_state(s);
}

/// 2.2.4: after fmi3Error, fmi3Reset brings the instance back to
/// Instantiated, from which a new run is the same as a fresh instance's.
#[test]
fn s2_2_4_after_an_error_reset_starts_afresh() {
    let fresh = Inst::ready(Opts::default(), None);
    let expected = run(&fresh, 0, 200, 1e-3);
    let f = Inst::ready(Opts::default(), None);
    run(&f, 0, 50, 1e-3);
    assert_eq!(f.step(-1.0, 1e-3).0, fmi3Error);
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3OK);
    assert_eq!(f.enter_init(0.0, None), fmi3OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    assert_eq!(run(&f, 0, 200, 1e-3), expected);
}

// ------------------------------------ 2.2.7 variables, ranges and states

/// 2.2.7.2: an Enumeration must be read and written with fmi3GetInt64 /
/// fmi3SetInt64: `ammunition` answers there, and the type-mismatched
/// fmi3GetInt32 and fmi3GetFloat64 are refused.
#[test]
fn s2_2_7_2_an_enumeration_goes_through_int64_only() {
    let f = Inst::ready(Opts::default(), None);
    let r = vr("ammunition");
    let mut v = -1i64;
    assert_eq!(unsafe { fmi3GetInt64(f.c, &r, 1, &mut v, 1) }, fmi3OK);
    assert!((1..=3).contains(&v), "ammunition = {v}");
    let f = Inst::ready(Opts::default(), None);
    let mut w = 0i32;
    assert_eq!(unsafe { fmi3GetInt32(f.c, &r, 1, &mut w, 1) }, fmi3Error);
    let f = Inst::ready(Opts::default(), None);
    let mut x = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(f.c, &r, 1, &mut x, 1) }, fmi3Error);
}

/// 2.2.7.1: an array variable's values are passed flat, nValues of them:
/// normal_load with nValues = 4 gives the four wheels' loads, and their sum
/// is the vehicle's weight at rest (statics: no other vertical force).
#[test]
fn s2_2_7_1_an_array_is_passed_as_its_values_in_order() {
    let f = Inst::ready(Opts::default(), None);
    let r = vr("normal_load_fl"); // the array's value reference
    let mut loads = [f64::NAN; 4];
    assert_eq!(
        unsafe { fmi3GetFloat64(f.c, &r, 1, loads.as_mut_ptr(), 4) },
        fmi3OK
    );
    let sprung = f.f64("sprung_mass");
    let wheel = f.f64("wheel_mass");
    let weight = (sprung + 4.0 * wheel) * 9.81;
    let sum: f64 = loads.iter().sum();
    assert!(
        (sum - weight).abs() < 1e-3 * weight,
        "sum of loads {sum} N, weight {weight} N"
    );
    // Left and right share a static axle load: symmetric vehicle at rest.
    assert!((loads[0] - loads[1]).abs() < 1e-6 * loads[0]);
    assert!((loads[2] - loads[3]).abs() < 1e-6 * loads[2]);
}

/// 2.2.7.3: integer outputs with min/max must be returned within them:
/// `shots_fired` (Int32) over a held trigger's burst (fired forward, which
/// the hull holds) stays in its declared range and counts up one by one.
#[test]
fn s2_2_7_3_integer_outputs_stay_within_their_declared_range() {
    let def = fmi_common::variables::by_name("shots_fired").unwrap();
    let (lo, hi) = (
        def.min.unwrap_or(0.0),
        def.max.unwrap_or(f64::from(i32::MAX)),
    );
    let f = Inst::new(Opts::default());
    assert_eq!(f.enter_init(0.0, None), fmi3OK);
    assert_eq!(f.set_f64("turret_bearing", 0.0), fmi3OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    assert_eq!(f.set_bool("fire_trigger", true), fmi3OK);
    let r = vr("shots_fired");
    let mut last = 0;
    for k in 0..200 {
        let st = f.step(k as f64 * 0.01, 0.01);
        assert_eq!(st.0, fmi3OK, "{k} {st:?} {:?}", f.records());
        let mut n = -1;
        assert_eq!(unsafe { fmi3GetInt32(f.c, &r, 1, &mut n, 1) }, fmi3OK);
        assert!((lo..=hi).contains(&f64::from(n)), "shots_fired {n}");
        assert!(n == last || n == last + 1, "{last} -> {n}");
        last = n;
    }
    assert!(last > 1, "a held trigger fires a burst");
}

/// 2.2.7.4: an FMU state must hold all that is needed to continue without
/// further calls: restored after the run went on, the continuation is the
/// same bit for bit.
#[test]
fn s2_2_7_4_a_state_continues_the_run_without_further_calls() {
    let f = Inst::ready(Opts::default(), None);
    run(&f, 0, 120, 1e-3);
    let s = f.get_state();
    let expected = run(&f, 120, 300, 1e-3);
    assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, fmi3OK);
    assert_eq!(run(&f, 120, 300, 1e-3), expected);
    f.free_state(s);
}

/// 2.2.7.4: the FMU must not change the provided state in fmi3SetFMUState,
/// so that it can be set many times: three restores, three equal runs.
#[test]
fn s2_2_7_4_setting_a_state_leaves_it_unchanged_for_the_next_set() {
    let f = Inst::ready(Opts::default(), None);
    run(&f, 0, 130, 1e-3);
    let s = f.get_state();
    let before = f.serialize(s);
    let mut runs = Vec::new();
    for _ in 0..3 {
        assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, fmi3OK);
        runs.push(run(&f, 130, 100, 1e-3));
        assert_eq!(f.serialize(s), before, "the state changed");
    }
    assert_eq!(runs[0], runs[1]);
    assert_eq!(runs[1], runs[2]);
    f.free_state(s);
}

/// 2.2.7.4: with *FMUState non-NULL, fmi3GetFMUState overwrites that
/// state with the current one (typically reusing its memory).
#[test]
fn s2_2_7_4_get_into_a_non_null_state_overwrites_it() {
    let f = Inst::ready(Opts::default(), None);
    run(&f, 0, 50, 1e-3);
    let mut s = f.get_state();
    run(&f, 50, 50, 1e-3);
    let t100 = f.f64("time");
    let old = s;
    assert_eq!(unsafe { fmi3GetFMUState(f.c, &mut s) }, fmi3OK);
    assert!(!s.is_null());
    let expected = run(&f, 100, 50, 1e-3);
    assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, fmi3OK);
    assert_eq!(
        f.f64("time"),
        t100,
        "the state is the current one, not the old"
    );
    assert_eq!(run(&f, 100, 50, 1e-3), expected);
    let _ = old;
    f.free_state(s);
}

/// 2.2.7.4: fmi3FreeFMUState returns NULL in its argument; freeing NULL
/// is harmless.
#[test]
fn s2_2_7_4_free_returns_a_null_pointer() {
    let f = Inst::ready(Opts::default(), None);
    let mut s = f.get_state();
    assert_eq!(unsafe { fmi3FreeFMUState(f.c, &mut s) }, fmi3OK);
    assert!(s.is_null());
    assert_eq!(unsafe { fmi3FreeFMUState(f.c, &mut s) }, fmi3OK);
}

/// 2.2.7.4: fmi3SerializedFMUStateSize gives the size the environment must
/// allocate; fmi3SerializeFMUState fills exactly that; a state deserialized
/// in another instance continues bit for bit. A buffer of the wrong size
/// is an illegal argument.
#[test]
fn s2_2_7_4_serialize_and_deserialize_round_trip_across_instances() {
    let a = Inst::ready(Opts::default(), None);
    run(&a, 0, 140, 1e-3);
    let s = a.get_state();
    let bytes = a.serialize(s);
    let expected = run(&a, 140, 200, 1e-3);
    let b = Inst::new(Opts::default());
    let mut t = null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(b.c, bytes.as_ptr(), bytes.len(), &mut t) },
        fmi3OK
    );
    assert_eq!(
        unsafe { fmi3SetFMUState(b.c, t) },
        fmi3OK,
        "{:?}",
        b.records()
    );
    assert_eq!(run(&b, 140, 200, 1e-3), expected);
    b.free_state(t);
    let mut short = vec![0u8; bytes.len() - 1];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(a.c, s, short.as_mut_ptr(), short.len()) },
        fmi3Error
    );
}

// --------------------------------- 2.3.1 instantiation, logging, states

/// 2.3.1: a NULL return means instantiation failed, and the FMU must then
/// call logMessage with the reason (a wrong instantiationToken).
#[test]
fn s2_3_1_a_refused_instantiation_returns_null_and_says_why() {
    let o = LOGGING;
    let (f, env) = Inst::try_new(o, "x", "{00000000-not-this-fmu}");
    assert!(f.is_none());
    let r = env.log.records.lock().unwrap().clone();
    assert!(
        r.iter()
            .any(|r| r.status == fmi3Error && r.message.contains("instantiationToken")),
        "{r:?}"
    );
}

/// 2.3.1: instanceName must be a non-empty string (at least one character
/// that is not white space): an empty or blank name is refused with a
/// reason, not accepted silently.
#[test]
fn s2_3_1_an_empty_or_blank_instance_name_is_refused() {
    let o = LOGGING;
    for name in ["", "  \t"] {
        let (f, env) = Inst::try_new(o, name, GUID);
        assert!(f.is_none(), "{name:?} accepted");
        assert!(!env.log.records.lock().unwrap().is_empty());
    }
}

/// 2.3.1: resourcePath must be NULL when no resource path can be given;
/// an FMU that needs no resources instantiates (this one has none).
#[test]
fn s2_3_1_a_null_resource_path_is_accepted() {
    let f = Inst::new(Opts::default()); // resourcePath NULL
    assert_eq!(f.enter_init(0.0, None), fmi3OK);
}

/// 2.3.1: eventModeUsed = true may only be given with hasEventMode = true,
/// which this FMU declares: the instance is created and uses Event Mode
/// (after initialization it is in Event Mode, where UpdateDiscreteStates
/// is legal).
#[test]
fn s2_3_1_event_mode_used_is_accepted_as_has_event_mode_is_true() {
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription-fmi3.xml"
    ))
    .unwrap();
    assert!(xml.contains(r#"hasEventMode="true""#));
    let f = Inst::new(Opts {
        event_mode: true,
        ..Opts::default()
    });
    assert_eq!(f.enter_init(0.0, None), fmi3OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    assert_eq!(f.update_discrete_states().0, fmi3OK);
    assert_eq!(unsafe { fmi3EnterStepMode(f.c) }, fmi3OK);
}

/// 2.3.1: a function that does not return fmi3OK must give its reason by
/// calling logMessage at least once with that status (logging on): a
/// Warning (a step past the stop time), a Discard or a terminating step (a
/// tip-over), an Error (an illegal call).
#[test]
fn s2_3_1_a_status_other_than_ok_is_explained_with_that_status() {
    let on = LOGGING;
    // Warning: past the stop time.
    let f = Inst::ready(on, Some(0.01));
    assert_eq!(f.step(0.0, 0.01).0, fmi3OK);
    assert_eq!(f.step(0.01, 0.01).0, fmi3Warning);
    assert!(f.records().iter().any(|r| r.status == fmi3Warning));
    // Error.
    let f = Inst::ready(on, None);
    assert_eq!(f.step(7.0, 0.01).0, fmi3Error);
    assert!(f.records().iter().any(|r| r.status == fmi3Error));
    // The tip-over: whatever status it returns, one other than OK has a
    // record of its own.
    let f = about_to_tip(on);
    let (_, (s, ..)) = step_until_not_ok(&f, 1e-3, 5000);
    if s != fmi3OK {
        assert!(f.records().iter().any(|r| r.status == s), "{s}");
    }
}

/// 2.3.1: every logMessage category is one of the description's
/// LogCategories (the FMU defines categories, so never NULL: the callback
/// asserts that).
#[test]
fn s2_3_1_every_category_is_a_declared_log_category() {
    let declared = conformance::declared_log_categories("modelDescription-fmi3.xml");
    let on = LOGGING;
    let mut records = Vec::new();
    let f = Inst::ready(on, Some(0.01));
    f.step(0.0, 0.02);
    f.step(0.02, 0.02);
    records.extend(f.records());
    let f = about_to_tip(on);
    step_until_not_ok(&f, 1e-3, 5000);
    records.extend(f.records());
    let f = Inst::ready(on, None);
    f.step(9.0, 1.0);
    records.extend(f.records());
    assert!(records.len() >= 3);
    for r in records {
        assert!(declared.contains(&r.category), "category {:?}", r.category);
    }
}

/// 2.3.1: fmi3SetDebugLogging with nCategories = 0 applies loggingOn to all
/// categories: an instance created with logging off, then switched on,
/// reports a Warning.
#[test]
fn s2_3_1_set_debug_logging_with_no_categories_applies_to_all() {
    let f = Inst::ready(Opts::default(), Some(0.01));
    assert_eq!(
        unsafe { fmi3SetDebugLogging(f.c, fmi3True, 0, null()) },
        fmi3OK
    );
    f.step(0.0, 0.01);
    assert_eq!(f.step(0.01, 0.01).0, fmi3Warning);
    assert!(f.records().iter().any(|r| r.status == fmi3Warning));
}

/// 2.3.1: logMessage must only be called for categories that are enabled:
/// with logStatusWarning switched off (the others on), a step past the stop
/// time returns fmi3Warning without a Warning message, and an Error is
/// still reported.
#[test]
fn s2_3_1_log_message_only_for_enabled_categories() {
    let f = Inst::ready(LOGGING, Some(0.01));
    let cats = [c"logStatusWarning".as_ptr()];
    assert_eq!(
        unsafe { fmi3SetDebugLogging(f.c, fmi3False, 1, cats.as_ptr()) },
        fmi3OK
    );
    f.step(0.0, 0.01);
    assert_eq!(f.step(0.01, 0.01).0, fmi3Warning);
    assert!(
        f.records().iter().all(|r| r.category != "logStatusWarning"),
        "{:?}",
        f.records()
    );
    assert_eq!(f.step(5.0, 0.01).0, fmi3Error);
    assert!(f.records().iter().any(|r| r.status == fmi3Error));
}

/// 2.3.1: the importer may only pass categories of the description; an
/// unknown one is an illegal argument (2.2.4: fmi3Error, with the reason).
#[test]
fn s2_3_1_an_unknown_log_category_is_refused() {
    let f = Inst::ready(LOGGING, None);
    let cats = [c"logNoSuchThing".as_ptr()];
    assert_eq!(
        unsafe { fmi3SetDebugLogging(f.c, fmi3True, 1, cats.as_ptr()) },
        fmi3Error
    );
    assert!(f
        .records()
        .iter()
        .any(|r| r.message.contains("logNoSuchThing")));
}

// ------------------------------------------------ 4.2.1 Step Mode

/// 4.2.1: at the first fmi3DoStep, currentCommunicationPoint must equal the
/// startTime of fmi3EnterInitializationMode: another time is refused.
#[test]
fn s4_2_1_the_first_step_starts_at_the_start_time() {
    let f = Inst::new(Opts::default());
    assert_eq!(f.enter_init(2.0, None), fmi3OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    assert_eq!(f.step(0.0, 1e-3).0, fmi3Error);
    let f = Inst::new(Opts::default());
    assert_eq!(f.enter_init(2.0, None), fmi3OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    let (s, _, _, _, last) = f.step(2.0, 1e-3);
    assert_eq!(s, fmi3OK);
    assert_eq!(last, 2.0 + 1e-3);
}

/// 4.2.1: communicationStepSize must be > 0: zero, negative and NaN steps
/// are refused with fmi3Error.
#[test]
fn s4_2_1_the_step_size_must_be_positive() {
    for h in [0.0, -1e-3, f64::NAN, -0.0] {
        let f = Inst::ready(Opts::default(), None);
        assert_eq!(f.step(0.0, h).0, fmi3Error, "h = {h}");
    }
}

/// 4.2.1: the FMU computes until t + h: without early return the step ends
/// there (lastSuccessfulTime = t + h), and the `time` variable reads it.
#[test]
fn s4_2_1_a_step_without_early_return_reaches_t_plus_h() {
    let f = Inst::ready(Opts::default(), None);
    let mut t = 0.0;
    for _ in 0..25 {
        let (s, _, _, early, last) = f.step(t, 0.1);
        assert_eq!(s, fmi3OK);
        assert!(!early);
        assert_eq!(last, t + 0.1);
        t = last;
        assert_eq!(f.f64("time"), t);
    }
}

/// 4.2.1: eventHandlingNeeded = true must not be signalled when the
/// importer instantiated with eventModeUsed = false, even where the FMU
/// has time events (the scheduled shot at 1.5 s and its pulse end), with
/// or without early return and callback.
#[test]
fn s4_2_1_no_event_handling_needed_without_event_mode() {
    for (early_return, callback) in [(false, false), (true, false), (false, true), (true, true)] {
        let f = Inst::ready(
            Opts {
                early_return,
                callback,
                ..Opts::default()
            },
            None,
        );
        let mut t = 0.0;
        while t < 2.5 {
            let (s, event, _, _, last) = f.step(t, 0.1);
            assert_eq!(s, fmi3OK);
            assert!(!event, "eventHandlingNeeded at {last}");
            t = last;
        }
    }
}

/// 4.2.1: fmi3EnterEventMode must not be called with eventModeUsed =
/// false: the FMU refuses it (2.2.4).
#[test]
fn s4_2_1_enter_event_mode_without_event_mode_used_is_an_error() {
    let f = Inst::ready(Opts::default(), None);
    assert_eq!(unsafe { fmi3EnterEventMode(f.c) }, fmi3Error);
}

/// 4.2.1: fmi3EnterConfigurationMode must not be called when the FMU has
/// no tunable structural parameters (this one has none): refused.
#[test]
fn s4_2_1_enter_configuration_mode_without_structural_parameters_is_an_error() {
    let f = Inst::ready(Opts::default(), None);
    assert_eq!(unsafe { fmi3EnterConfigurationMode(f.c) }, fmi3Error);
}

/// 4.2.1: with early return allowed, an early return's lastSuccessfulTime
/// is the time the FMU reached: `time` reads it, and the importer's next
/// step from there is accepted.
#[test]
fn s4_2_1_an_early_return_reports_the_time_reached() {
    let f = Inst::ready(
        Opts {
            early_return: true,
            event_mode: true,
            ..Opts::default()
        },
        None,
    );
    let mut t = 0.0;
    let mut earlies = 0;
    while t < 2.5 {
        let (s, event, _, early, last) = f.step(t, 0.1);
        assert_eq!(s, fmi3OK);
        if early {
            earlies += 1;
            assert!(last > t && last < t + 0.1, "{t} -> {last}");
        }
        assert_eq!(f.f64("time"), last);
        t = last;
        if event {
            assert_eq!(unsafe { fmi3EnterEventMode(f.c) }, fmi3OK);
            f.update_discrete_states();
            assert_eq!(unsafe { fmi3EnterStepMode(f.c) }, fmi3OK);
        }
    }
    assert!(
        earlies >= 1,
        "the scheduled shot's pulse end is inside a step"
    );
}

/// 4.2.1: earlyReturn = true must not be used to signal an error: whenever
/// it is set (pulse edges, a tip-over, an importer's request), the status
/// is OK or Warning.
#[test]
fn s4_2_1_early_return_is_never_an_error_signal() {
    let o = Opts {
        early_return: true,
        callback: true,
        event_mode: true,
        ..Opts::default()
    };
    let f = about_to_tip(o);
    let mut t = 0.0;
    for _ in 0..2000 {
        let (s, event, term, early, last) = f.step(t, 0.01);
        if early {
            assert!(
                s == fmi3OK || s == fmi3Warning,
                "earlyReturn with status {s}"
            );
        }
        if s != fmi3OK || term {
            return;
        }
        t = last;
        if event {
            unsafe { fmi3EnterEventMode(f.c) };
            f.update_discrete_states();
            unsafe { fmi3EnterStepMode(f.c) };
        }
    }
    panic!("the heavy round did not end the run");
}

// ------------------------------------- 4.2.2 Intermediate Update Mode

/// 4.2.2: the FMU must not call the intermediate-update callback with a
/// time before that of an earlier call with intermediateStepFinished; the
/// times lie within the step (early returns allowed: the steps end where
/// the FMU says).
#[test]
fn s4_2_2_intermediate_update_times_never_go_back() {
    let f = Inst::ready(
        Opts {
            callback: true,
            early_return: true,
            ..Opts::default()
        },
        None,
    );
    let mut updates = 0;
    let mut t = 0.0;
    let mut last_finished = f64::NEG_INFINITY;
    for _ in 0..20 {
        let (s, .., last) = f.step(t, 0.1);
        assert_eq!(s, fmi3OK);
        let ups = f.env.updates.borrow().clone();
        updates += ups.len();
        for (time, finished, _) in ups {
            assert!(
                time >= last_finished,
                "{time} after a finished {last_finished}"
            );
            assert!(
                time > t && time <= last + 1e-12,
                "{time} outside ({t}, {last}]"
            );
            if finished {
                last_finished = time;
            }
        }
        f.env.updates.borrow_mut().clear();
        t = last;
    }
    assert!(
        updates > 1000,
        "{updates} intermediate updates in 2 s of 1 ms steps"
    );
}

/// 4.2.2 with 4.1.3: an importer's request for an early return in the
/// callback (canReturnEarly true, as canReturnEarlyAfterIntermediateUpdate
/// is declared) ends the step at that intermediate time.
#[test]
fn s4_2_2_an_early_return_requested_in_the_callback_is_honoured() {
    let f = Inst::ready(
        Opts {
            callback: true,
            early_return: true,
            ..Opts::default()
        },
        None,
    );
    *f.env.early_at.borrow_mut() = Some(0.035);
    let (s, _, _, early, last) = f.step(0.0, 0.1);
    assert_eq!(s, fmi3OK);
    assert!(early);
    let asked = f
        .env
        .updates
        .borrow()
        .iter()
        .find(|u| u.0 >= 0.035 && u.2)
        .map(|u| u.0)
        .unwrap();
    assert_eq!(last, asked);
    assert_eq!(f.f64("time"), last);
}

/// 4.2.2: in Intermediate Update Mode discrete inputs must not be set: the
/// FMU refuses fmi3SetBoolean(fire_trigger) inside the callback.
#[test]
fn s4_2_2_a_discrete_input_cannot_be_set_inside_the_callback() {
    thread_local! {
        static SEEN: RefCell<Vec<fmi3Status>> = const { RefCell::new(Vec::new()) };
        static INSTANCE: RefCell<fmi3Instance> = const { RefCell::new(null_mut()) };
    }
    #[allow(clippy::too_many_arguments)]
    unsafe extern "C" fn set_in_callback(
        _env: *mut c_void,
        _time: f64,
        _a: u8,
        _b: u8,
        _c: u8,
        _d: u8,
        _e: *mut u8,
        _f: *mut f64,
    ) {
        let c = INSTANCE.with(|i| *i.borrow());
        if SEEN.with(|s| s.borrow().is_empty()) {
            let r = vr("fire_trigger");
            let b = 1u8;
            let s = fmi3SetBoolean(c, &r, 1, &b, 1);
            SEEN.with(|v| v.borrow_mut().push(s));
        }
    }
    let env = Box::<Env>::default();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"cb".as_ptr(),
            CString::new(GUID).unwrap().as_ptr(),
            null(),
            0,
            1,
            0,
            0,
            null(),
            0,
            &*env as *const Env as *mut c_void,
            Some(record3),
            Some(set_in_callback),
        )
    };
    assert!(!c.is_null());
    INSTANCE.with(|i| *i.borrow_mut() = c);
    unsafe {
        fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0);
        fmi3ExitInitializationMode(c);
        let (mut e, mut t, mut er, mut l) = (0, 0, 0, 0.0);
        fmi3DoStep(c, 0.0, 0.01, 0, &mut e, &mut t, &mut er, &mut l);
        fmi3FreeInstance(c);
    }
    assert_eq!(SEEN.with(|s| s.borrow().clone()), vec![fmi3Error]);
}

// ------------------------------------ the fixes of issue 26 (fmi branch)
//
// The other clauses of those fixes are tested once, in tests/fmi3_clauses.rs.

/// 2.3.5 with 4.2.1: one Event Mode per pulse edge. An importer stepping
/// by 1, 5 or 7 ms with early return allowed enters Event Mode when the
/// FMU asks (eventHandlingNeeded) or when it reaches nextEventTime; over
/// the default experiment the single scheduled shot has two edges (its
/// start and its pulse end), so two Event Modes, and no step shorter than
/// a microsecond (no sliver step at an edge).
#[test]
fn s2_3_5_one_event_mode_per_pulse_edge() {
    for h in [1e-3, 5e-3, 7e-3] {
        let f = Inst::new(Opts {
            event_mode: true,
            early_return: true,
            ..Opts::default()
        });
        assert_eq!(f.enter_init(0.0, None), fmi3OK);
        assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
        let (_, _, _, mut defined, mut next) = f.update_discrete_states();
        assert_eq!(unsafe { fmi3EnterStepMode(f.c) }, fmi3OK);
        let mut t = 0.0;
        let mut k = 1usize; // the next grid point is k*h
        let mut events = Vec::new();
        while t < 2.5 {
            let grid = k as f64 * h;
            let to = if defined && next > t && next < grid - 1e-9 * h {
                next
            } else {
                grid
            };
            let (s, event, _, early, last) = f.step(t, to - t);
            assert_eq!(s, fmi3OK, "{:?}", f.records());
            if early {
                assert!(last - t > 1e-6, "a sliver step {t} -> {last} (h = {h})");
            }
            if last >= grid - 1e-9 * h {
                k += 1;
            }
            t = last;
            if event || (defined && t >= next - 1e-9 * h) {
                events.push(t);
                assert_eq!(unsafe { fmi3EnterEventMode(f.c) }, fmi3OK);
                let u = f.update_discrete_states();
                (defined, next) = (u.3, u.4);
                assert_eq!(unsafe { fmi3EnterStepMode(f.c) }, fmi3OK);
            }
        }
        assert_eq!(events.len(), 2, "h = {h}: Event Modes at {events:?}");
    }
}
