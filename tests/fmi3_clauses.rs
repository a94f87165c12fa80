//! The FMI 3.0.1 clauses of issue 26's fixes, one test per clause (and the
//! FMI 2.0.4 side where it applies), named after the clause: early return,
//! the tip-over as terminateSimulation, logging with logging off, time
//! events of the recoil pulses, earlyReturnTime, initial dependencies,
//! start values before initialization, FMU states owned by their instance,
//! message text.

mod fmi_common;
use fmi_common::fmi3::*;
use fmi_common::*;

use std::ffi::{c_void, CString};
use std::sync::Mutex;

/// What the intermediate-update callback saw and what it asks for.
#[derive(Default)]
struct Hook {
    log: Log,
    /// (intermediateUpdateTime, canReturnEarly) of every call.
    calls: Mutex<Vec<(f64, bool)>>,
    /// Ask for an early return at the first call, at that time + this.
    request_after_s: Option<f64>,
}

unsafe extern "C" fn update(
    env: fmi3InstanceEnvironment,
    time: fmi3Float64,
    _set_requested: fmi3Boolean,
    _get_allowed: fmi3Boolean,
    _step_finished: fmi3Boolean,
    can_return_early: fmi3Boolean,
    requested: *mut fmi3Boolean,
    requested_time: *mut fmi3Float64,
) {
    let hook = &*(env as *const Hook);
    let mut calls = hook.calls.lock().unwrap();
    calls.push((time, can_return_early != fmi3False));
    if let (Some(dt), 1) = (hook.request_after_s, calls.len()) {
        *requested = fmi3True;
        *requested_time = time + dt;
    }
}

unsafe extern "C" fn record(
    env: *mut c_void,
    status: i32,
    category: *const i8,
    message: *const i8,
) {
    let hook = &*(env as *const Hook);
    hook.log.records.lock().unwrap().push(Record {
        instance: String::new(),
        status,
        category: std::ffi::CStr::from_ptr(category).to_string_lossy().into(),
        message: std::ffi::CStr::from_ptr(message).to_string_lossy().into(),
        format: String::new(),
    });
}

/// An instance with the choices of fmi3InstantiateCoSimulation; `hook`
/// also records the log. Logging is off unless `logging_on`.
fn instance(
    hook: &Hook,
    event_mode: bool,
    early_return: bool,
    with_callback: bool,
    logging_on: bool,
) -> fmi3Instance {
    let name = CString::new("clauses").unwrap();
    let token = CString::new(GUID).unwrap();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            fmi3False,
            u8::from(logging_on),
            u8::from(event_mode),
            u8::from(early_return),
            std::ptr::null(),
            0,
            hook as *const Hook as *mut c_void,
            Some(record),
            if with_callback { Some(update) } else { None },
        )
    };
    assert!(!c.is_null());
    c
}

fn init(c: fmi3Instance) {
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
    }
}

fn do_step(c: fmi3Instance, t: f64, h: f64) -> Step3 {
    let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, f64::NAN);
    let s = unsafe { fmi3DoStep(c, t, h, fmi3True, &mut e, &mut term, &mut early, &mut last) };
    (s, e != 0, term != 0, early != 0, last)
}

/// (nextEventTimeDefined, nextEventTime) from fmi3UpdateDiscreteStates.
fn next_event(c: fmi3Instance) -> Option<f64> {
    let (mut a, mut b, mut d, mut e, mut defined) = (0u8, 0u8, 0u8, 0u8, 0u8);
    let mut next = f64::NAN;
    let s = unsafe {
        fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut defined, &mut next)
    };
    assert_eq!(s, fmi3OK);
    (defined != 0).then_some(next)
}

fn f64_of(c: fmi3Instance, name: &str) -> f64 {
    let mut x = f64::NAN;
    let r = vr(name);
    assert_eq!(unsafe { fmi3GetFloat64(c, &r, 1, &mut x, 1) }, fmi3OK);
    x
}

/// A round five times the 75 mm projectile's mass, fired broadside by the
/// FMU's own scheduled shot at 1.5 s: far beyond what the hull can hold on
/// its wheels (the same case as tests/fmi_outcomes.rs).
fn heavy_round(c: fmi3Instance) {
    let (a, m) = (vr("ammunition"), vr("custom_projectile_mass"));
    unsafe {
        assert_eq!(fmi3SetInt64(c, &a, 1, &3, 1), fmi3OK);
        assert_eq!(fmi3SetFloat64(c, &m, 1, &40.0, 1), fmi3OK);
    }
}

/// The scheduled shot starts at 1.5 s; the 75 mm round's cycle ends 0.25 s
/// later (`cycle_time_s`, src/model/gun.rs).
const SHOT_S: f64 = 1.5;
const PULSE_END_S: f64 = 1.75;

#[test]
fn fmi3_4_2_1_early_return_is_only_allowed_if_early_return_allowed() {
    // The audit's case: a callback, earlyReturnAllowed = false, a step
    // across the pulse end (1.7 to 1.8 s). With and without the callback,
    // with and without Event Mode, every step reaches t + h.
    for (with_callback, event_mode) in [(true, false), (true, true), (false, true), (false, false)]
    {
        let hook = Hook::default();
        let c = instance(&hook, event_mode, false, with_callback, false);
        init(c);
        if event_mode {
            assert_eq!(unsafe { fmi3EnterStepMode(c) }, fmi3OK);
        }
        let h = 0.1;
        for k in 0..25 {
            let t = k as f64 * h;
            let (s, event, term, early, last) = do_step(c, t, h);
            assert_eq!(s, fmi3OK, "step {k}");
            assert!(!term && !early, "step from {t}: earlyReturn not allowed");
            assert_eq!(last, t + h);
            if event {
                assert_eq!(unsafe { fmi3EnterEventMode(c) }, fmi3OK);
                next_event(c);
                assert_eq!(unsafe { fmi3EnterStepMode(c) }, fmi3OK);
            }
        }
        assert!(hook.calls.lock().unwrap().iter().all(|(_, can)| !can));
        unsafe { fmi3FreeInstance(c) };
    }
}

#[test]
fn fmi3_2_2_3_discard_leaves_the_state_so_a_tip_over_terminates_simulation_instead() {
    for early_allowed in [false, true] {
        let hook = Hook::default();
        let c = instance(&hook, false, early_allowed, false, false);
        heavy_round(c);
        init(c);
        let h = 0.4; // the tip-over falls inside a step
        let mut t = 0.0;
        let (s, _, term, early, last) = loop {
            let r = do_step(c, t, h);
            if r.2 || r.0 != fmi3OK {
                break r;
            }
            t = r.4; // t + h, or an early return at a pulse edge
            assert!(
                t < 6.0,
                "the heavy broadside shot must turn the vehicle over"
            );
        };
        // OK with terminateSimulation, not Discard: the FMU stands at the
        // last good internal step, which is lastSuccessfulTime, the time
        // the outputs are of, and where the tip-over is recorded.
        assert_eq!(s, fmi3OK, "{:?}", hook.log.records);
        assert!(term);
        assert!(last > t && last < t + h, "{last} inside the step from {t}");
        assert_eq!(early, early_allowed, "earlyReturn only where allowed");
        assert_eq!(f64_of(c, "time"), last);
        let tip = f64_of(c, "tip_over_time");
        assert!(
            (tip - last).abs() <= 2e-3,
            "tip-over at {tip}, FMU at {last}"
        );
        // The run is over: no further step, but terminate is legal.
        assert_eq!(do_step(c, last, h).0, fmi3Error);
        let hook2 = Hook::default();
        let c2 = instance(&hook2, false, early_allowed, false, false);
        heavy_round(c2);
        init(c2);
        let mut t2 = 0.0;
        loop {
            let (s2, _, term2, _, last2) = do_step(c2, t2, h);
            assert_eq!(s2, fmi3OK);
            if term2 {
                break;
            }
            t2 = last2;
        }
        assert_eq!(unsafe { fmi3Terminate(c2) }, fmi3OK);
        unsafe {
            fmi3FreeInstance(c2);
            fmi3FreeInstance(c);
        }
    }
}

#[test]
fn fmi3_2_3_1_no_log_message_with_logging_off_except_error_and_fatal() {
    let hook = Hook::default();
    let c = instance(&hook, false, false, false, false);
    heavy_round(c);
    unsafe { assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 1.0), fmi3OK) };
    unsafe { assert_eq!(fmi3ExitInitializationMode(c), fmi3OK) };
    // A warning (past the stop time) and a tip-over: no call at all.
    let mut t = 0.0;
    loop {
        let (s, _, term, _, last) = do_step(c, t, 0.5);
        assert_ne!(s, fmi3Error);
        if term {
            break;
        }
        t = last;
    }
    assert!(
        hook.log.records.lock().unwrap().is_empty(),
        "{:?}",
        hook.log.records
    );
    // The tip-over's channel is the outputs.
    let tipped = vr("tipped_over");
    let mut b = 0u8;
    assert_eq!(unsafe { fmi3GetBoolean(c, &tipped, 1, &mut b, 1) }, fmi3OK);
    assert_eq!(b, 1, "the tip-over is in the outputs");
    assert!(f64_of(c, "tip_over_time") > 0.0);
    // An error is still told.
    assert_eq!(do_step(c, 99.0, 0.5).0, fmi3Error);
    let records = hook.log.records.lock().unwrap().clone();
    assert_eq!(records.len(), 1, "{records:?}");
    assert_eq!(records[0].status, fmi3Error);
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn fmi2_2_1_3_the_logger_still_hears_a_discard_with_logging_off() {
    // FMI 2.0.4 section 2.1.3 has the FMU call the logger before fmi2Discard
    // (the logger shows it only in debug mode): unchanged.
    let f = Fmu::new();
    assert_eq!(f.set_integer(vr("ammunition"), 3), fmi2OK);
    assert_eq!(f.set_real(vr("custom_projectile_mass"), 40.0), fmi2OK);
    f.init();
    let mut k = 0;
    while f.step(k as f64 * 0.01, 0.01) == fmi2OK {
        k += 1;
    }
    assert!(f.records().iter().any(|r| r.status == fmi2Discard));
}

#[test]
fn fmi3_next_event_time_announces_the_scheduled_shot_and_the_pulse_end() {
    let hook = Hook::default();
    let c = instance(&hook, true, true, false, false);
    init(c); // Event Mode after initialization
    assert_eq!(f64_of(c, "scheduled_shot_time"), SHOT_S);
    assert_eq!(next_event(c), Some(SHOT_S));
    assert_eq!(unsafe { fmi3EnterStepMode(c) }, fmi3OK);
    // One 0.4 s step: returns early at the shot, then at the pulse end.
    let mut t = 0.0;
    let mut stops = Vec::new();
    while t < 2.0 {
        let (s, event, term, early, last) = do_step(c, t, 0.4);
        assert_eq!(s, fmi3OK);
        assert!(!term);
        if event {
            assert!(early || (last - (t + 0.4)).abs() < 1e-12);
            stops.push(last);
            assert_eq!(unsafe { fmi3EnterEventMode(c) }, fmi3OK);
            let next = next_event(c);
            if (last - SHOT_S).abs() < 1e-9 {
                assert_eq!(next, Some(PULSE_END_S), "after the shot: its pulse end");
            } else {
                assert_eq!(next, None, "after the pulse end: nothing scheduled");
            }
            assert_eq!(unsafe { fmi3EnterStepMode(c) }, fmi3OK);
        }
        t = last;
    }
    assert_eq!(stops.len(), 2, "{stops:?}");
    assert!(
        (stops[0] - SHOT_S).abs() < 1e-9 && (stops[1] - PULSE_END_S).abs() < 1e-9,
        "{stops:?}"
    );
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn fmi3_one_event_mode_per_pulse_edge_and_no_sliver_steps_at_1_5_7_ms() {
    for early_allowed in [true, false] {
        for h in [1e-3, 5e-3, 7e-3] {
            let hook = Hook::default();
            let c = instance(&hook, true, early_allowed, false, false);
            init(c);
            assert_eq!(unsafe { fmi3EnterStepMode(c) }, fmi3OK);
            let (mut t, mut events): (f64, Vec<f64>) = (0.0, Vec::new());
            while t < 2.0 {
                // The importer's grid n h, as fmpy steps: after an early
                // return, from lastSuccessfulTime to the next grid point.
                let n = (t / h + 1e-6).floor();
                let (s, event, _, early, last) = do_step(c, t, (n + 1.0) * h - t);
                assert_eq!(s, fmi3OK, "t = {t}, h = {h}: {:?}", hook.log.records);
                assert!(
                    last - t > 1e-9,
                    "a sliver step from {t} to {last} (h = {h})"
                );
                if event {
                    events.push(last);
                    assert_eq!(unsafe { fmi3EnterEventMode(c) }, fmi3OK);
                    next_event(c);
                    assert_eq!(unsafe { fmi3EnterStepMode(c) }, fmi3OK);
                }
                let _ = early;
                t = last;
            }
            assert_eq!(
                events.len(),
                2,
                "h = {h}, early {early_allowed}: {events:?}"
            );
            for (e, edge) in events.iter().zip([SHOT_S, PULSE_END_S]) {
                let tolerance = if early_allowed { 1e-9 } else { h + 1e-9 };
                assert!(
                    *e >= edge - 1e-9 && *e - edge <= tolerance,
                    "h = {h}: event at {e} for {edge}"
                );
            }
            unsafe { fmi3FreeInstance(c) };
        }
    }
}

#[test]
fn fmi3_4_2_1_a_requested_early_return_time_is_honoured() {
    let hook = Hook {
        request_after_s: Some(3.5e-3),
        ..Hook::default()
    };
    let c = instance(&hook, false, true, true, false);
    init(c);
    let (s, _, term, early, last) = do_step(c, 0.0, 0.01);
    assert_eq!(s, fmi3OK);
    assert!(!term && early);
    // First intermediate point at 1 ms: asked for 4.5 ms.
    assert!((last - 4.5e-3).abs() < 1e-12, "{last}");
    assert!((f64_of(c, "time") - last).abs() < 1e-12);
    assert!(hook.calls.lock().unwrap().iter().all(|(_, can)| *can));
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn fmi3_initial_dependencies_are_answered_in_initialization_mode() {
    let hook = Hook::default();
    let c = instance(&hook, false, false, false, false);
    let xml = include_str!("../modelDescription-fmi3.xml");
    // An output with initial dependencies in the XML (the tyre loads).
    let output = armoured_vehicle::fmi3::arrays::fmi3_variables()
        .find(|v| v.name == "normal_load")
        .expect("normal_load");
    let line = xml
        .lines()
        .find(|l| l.contains(&format!("<InitialUnknown valueReference=\"{}\"", output.vr)))
        .expect("its InitialUnknown");
    let listed: Vec<u32> = line
        .split("dependencies=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap_or("")
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    assert!(!listed.is_empty());
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        let mut n = 0usize;
        assert_eq!(
            fmi3GetNumberOfVariableDependencies(c, output.vr, &mut n),
            fmi3OK
        );
        assert_eq!(n, listed.len());
        let mut el = vec![9usize; n];
        let mut known = vec![0u32; n];
        let mut el_known = vec![9usize; n];
        let mut kinds = vec![-1; n];
        assert_eq!(
            fmi3GetVariableDependencies(
                c,
                output.vr,
                el.as_mut_ptr(),
                known.as_mut_ptr(),
                el_known.as_mut_ptr(),
                kinds.as_mut_ptr(),
                n
            ),
            fmi3OK
        );
        assert_eq!(known, listed);
        assert!(kinds.iter().all(|k| *k == 5), "fmi3Dependent");
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        // After initialization: Output dependencies="".
        assert_eq!(
            fmi3GetNumberOfVariableDependencies(c, output.vr, &mut n),
            fmi3OK
        );
        assert_eq!(n, 0);
        fmi3FreeInstance(c);
    }
}

#[test]
fn fmi3_start_values_can_be_read_in_instantiated() {
    let hook = Hook::default();
    let c = instance(&hook, false, false, false, false);
    let speed = VARIABLES
        .iter()
        .find(|v| v.name == "initial_speed")
        .unwrap();
    assert_eq!(f64_of(c, "initial_speed"), speed.start.unwrap());
    assert_eq!(
        unsafe { armoured_vehicle::fmi3::test_hooks::state(c) },
        ModelState::Instantiated
    );
    // An output has no start value: refused, with the reason.
    let r = vr("yaw_rate");
    let mut x = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(c, &r, 1, &mut x, 1) }, fmi3Error);
    assert!(hook.log.records.lock().unwrap()[0]
        .message
        .contains("no start value"));
    unsafe { fmi3FreeInstance(c) };
    // Reading a start value leaves the instance usable.
    let hook = Hook::default();
    let c = instance(&hook, false, false, false, false);
    assert_eq!(f64_of(c, "initial_speed"), speed.start.unwrap());
    init(c);
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn fmu_states_are_owned_by_their_instance_and_freed_with_it() {
    use armoured_vehicle::fmi_core::fmu_state::live_states;
    // The only test of this binary that makes FMU states: the count is ours.
    let before = live_states();
    let f = Fmu::initialized();
    let hook = Hook::default();
    let c = instance(&hook, false, false, false, false);
    init(c);
    let mut s2 = [std::ptr::null_mut(); 3];
    let mut s3 = [std::ptr::null_mut(); 3];
    for k in 0..3 {
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s2[k]) }, fmi2OK);
        assert_eq!(unsafe { fmi3GetFMUState(c, &mut s3[k]) }, fmi3OK);
    }
    assert_eq!(live_states(), before + 6);
    // One freed by the importer, through another instance of the FMU (its
    // owner lives): it leaves its owner's list.
    assert_eq!(unsafe { fmi3FreeFMUState(c, &mut s2[0]) }, fmi3OK);
    assert_eq!(live_states(), before + 5);
    // A state restored into another instance while its owner lives.
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s2[1]) }, fmi2OK);
    drop(f); // fmi2FreeInstance: its two other states go with it
    assert_eq!(live_states(), before + 3);
    unsafe { fmi3FreeInstance(c) };
    assert_eq!(live_states(), before);
}

#[test]
fn messages_double_hashes_and_print_huge_numbers_short() {
    let hook = Hook::default();
    let c = instance(&hook, false, false, false, false);
    let bad = CString::new("log#Mine").unwrap();
    let p = bad.as_ptr();
    assert_eq!(
        unsafe { fmi3SetDebugLogging(c, fmi3True, 1, &p) },
        fmi3Error
    );
    let m = hook.log.records.lock().unwrap()[0].message.clone();
    // FMI 3.0.1 section 2.3.1: '#' starts a variable reference, "##" is '#'.
    assert!(m.contains("\"log##Mine\""), "{m}");
    assert!(
        !hook
            .log
            .records
            .lock()
            .unwrap()
            .iter()
            .any(|r| r.message.replace("##", "").contains('#')),
        "a lone '#' in {:?}",
        hook.log.records
    );
    unsafe { fmi3FreeInstance(c) };
    let hook = Hook::default();
    let c = instance(&hook, false, false, false, false);
    let r = vr("initial_speed");
    assert_eq!(unsafe { fmi3SetFloat64(c, &r, 1, &1e300, 1) }, fmi3Error);
    let m = hook.log.records.lock().unwrap()[0].message.clone();
    assert!(m.contains("1e300") && m.len() < 300, "{m}");
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn fmi3_log_categories_are_described_in_fmi3_terms() {
    let xml = include_str!("../modelDescription-fmi3.xml");
    let categories: Vec<&str> = xml.lines().filter(|l| l.contains("<Category ")).collect();
    assert!(!categories.is_empty());
    assert!(
        categories.iter().all(|l| !l.contains("fmi2")),
        "{categories:?}"
    );
}

#[test]
fn the_scheduled_shot_is_announced_once_at_initialization_when_logging_is_on() {
    for (logging_on, enabled, expected) in [(true, true, 1), (false, true, 0), (true, false, 0)] {
        let hook = Hook::default();
        let c = instance(&hook, false, false, false, logging_on);
        let r = vr("scheduled_shot_enabled");
        let b = u8::from(enabled);
        assert_eq!(unsafe { fmi3SetBoolean(c, &r, 1, &b, 1) }, fmi3OK);
        init(c);
        for k in 0..3 {
            do_step(c, k as f64 * 1e-3, 1e-3);
        }
        let notices: Vec<Record> = hook
            .log
            .records
            .lock()
            .unwrap()
            .iter()
            .filter(|r| r.category == "logInfo")
            .cloned()
            .collect();
        assert_eq!(notices.len(), expected, "{notices:?}");
        if let Some(n) = notices.first() {
            assert!(
                n.message.contains("t = 1.5 s")
                    && n.message.contains("scheduled_shot_enabled = false"),
                "{}",
                n.message
            );
        }
        unsafe { fmi3FreeInstance(c) };
    }
    // FMI 2.0 says the same through its logger.
    let (f, _) = Fmu::try_new("vehicle", GUID, fmi2CoSimulation, true);
    let f = f.unwrap();
    f.init();
    assert_eq!(
        f.records()
            .iter()
            .filter(|r| r.category == "logInfo")
            .count(),
        1
    );
}
