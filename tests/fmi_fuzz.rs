//! Property-based fuzzing of the fmi2 C API, in-process: random sequences of
//! fmi2 calls with random arguments (instantiation arguments, states, value
//! references known and unknown, NULL pointers, NaN, infinite, huge and tiny
//! values and steps, random, mutated and re-checksummed serialized states,
//! pointers of the wrong kind) against the exported functions.
//!
//! Properties checked after every call:
//! * the returned status is a valid fmi2Status, and never fmi2Pending
//!   (no asynchronous steps) nor fmi2Fatal (which this FMU returns only for a
//!   caught panic, i.e. a bug);
//! * a call that the state-machine table forbids in the current state
//!   returns fmi2Error, and an fmi2Error leaves the instance in Error;
//! * every fmi2Error on a live instance with a logger was explained through
//!   the logger (which itself asserts that no string it gets is NULL);
//! * no call hangs: an accepted fmi2DoStep advances the model by at most
//!   `MAX_INTERNAL_STEPS_PER_DO_STEP` internal steps, and a watchdog aborts
//!   the process if any call runs longer than a minute;
//! * after an fmi2Error (and at the end of every session) the instance can
//!   be freed, together with every FMU state it handed out.
//!
//! The PRNG is a home-made splitmix64, so that a failure is replayed from its
//! seed: `FUZZ_SEED=<seed> FUZZ_CALLS=<n> cargo test --release --test
//! fmi_fuzz -- --nocapture`. The bounded run of the test suite makes
//! `FUZZ_CALLS` calls (default 150 000); docs/hardening.md has a longer run.

mod fmi_common;
use fmi_common::*;

use std::collections::{BTreeMap, BTreeSet};
use std::ffi::CString;
use std::os::raw::c_char;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use armoured_vehicle::fmi::api::MAX_INTERNAL_STEPS_PER_DO_STEP;
use armoured_vehicle::fmi::serialization::fnv1a64;
use armoured_vehicle::fmi::state_machine::{legal_states, Func};
use armoured_vehicle::model::vehicle::SERIAL_GROUND_LEN;

// ------------------------------------------------------------------ PRNG

/// splitmix64 (Steele, Lea, Flood 2014): tiny, fast, full period.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<T: Clone>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())].clone()
    }
    /// Log-uniform magnitude in [10^lo, 10^hi].
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(lo + (hi - lo) * self.unit())
    }
}

/// Values that break naive code.
const NASTY: &[f64] = &[
    f64::NAN,
    -f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    5e-324,
    -5e-324,
    f64::MIN_POSITIVE,
    f64::EPSILON,
    1e-300,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    1e9,
    -1.0,
    1.0,
    2147483648.0,
    -2147483649.0,
];

fn real_value(rng: &mut Rng, vr: u32) -> f64 {
    let var = variables::by_vr(vr);
    match rng.below(10) {
        0..=4 => {
            // Plausible: near the start value, often inside the range.
            let start = var.and_then(|v| v.start).unwrap_or(1.0);
            let x = start * (0.5 + rng.unit());
            match var.and_then(|v| v.min.zip(v.max)) {
                Some((lo, hi)) if rng.chance(0.8) => x.clamp(lo, hi),
                _ => x,
            }
        }
        5..=6 => {
            // The range's edges and just beyond.
            let v = var.and_then(|v| if rng.chance(0.5) { v.min } else { v.max });
            let x = v.unwrap_or(0.0);
            match rng.below(3) {
                0 => x,
                1 => x * (1.0 + 1e-12) + 1e-300,
                _ => x * (1.0 - 1e-12) - 1e-300,
            }
        }
        7 => (rng.unit() - 0.5) * rng.log_uniform(-10.0, 10.0),
        _ => rng.pick(NASTY),
    }
}

fn int_value(rng: &mut Rng) -> i32 {
    match rng.below(4) {
        0 => rng.below(5) as i32,
        1 => rng.pick(&[i32::MIN, i32::MAX, -1, 0]),
        _ => rng.next() as i32,
    }
}

fn bool_value(rng: &mut Rng) -> i32 {
    match rng.below(4) {
        0 => fmi2True,
        1 => fmi2False,
        2 => rng.pick(&[-1, 2, i32::MIN, i32::MAX]),
        _ => rng.next() as i32,
    }
}

fn value_reference(rng: &mut Rng) -> u32 {
    match rng.below(10) {
        0..=6 => VARIABLES[rng.below(VARIABLES.len())].vr,
        7 => rng.pick(&[9, 99, 121, 199, 224, 300, 1000, u32::MAX, u32::MAX - 1]),
        _ => rng.next() as u32,
    }
}

// ------------------------------------------------------------- harness

/// The variable types of fmi2Get/SetReal, Integer, Boolean, String.
const TYPES: [&[VarType]; 4] = [
    &[VarType::Real],
    &[VarType::Integer, VarType::Enumeration],
    &[VarType::Boolean],
    &[],
];

/// Statuses, paths, failures: what a run reports.
#[derive(Default)]
struct Stats {
    calls: u64,
    sessions: u64,
    instantiate_null: u64,
    /// (function, status, state before) triples seen.
    paths: BTreeSet<(&'static str, i32, &'static str)>,
    by_status: BTreeMap<i32, u64>,
    steps_accepted: u64,
    model_time: f64,
    deserialized_ok: u64,
    deserialize_attempts: u64,
    /// Valid serialized states seen (of every session), to mutate.
    buffers: Vec<Vec<u8>>,
}

/// The call in flight, for the watchdog: start time in ms since the run's
/// start (0 = none) and the function's index.
struct Watch {
    since_ms: AtomicU64,
    func: AtomicU64,
    t0: Instant,
}

const HANG_LIMIT: Duration = Duration::from_secs(60);

fn watchdog(w: Arc<Watch>) {
    std::thread::spawn(move || loop {
        std::thread::sleep(Duration::from_millis(500));
        let since = w.since_ms.load(Ordering::SeqCst);
        if since == 0 {
            continue;
        }
        let now = w.t0.elapsed().as_millis() as u64;
        if now.saturating_sub(since) > HANG_LIMIT.as_millis() as u64 {
            let f = Func::ALL[w.func.load(Ordering::SeqCst) as usize];
            eprintln!(
                "fuzz: {} has been running for more than {HANG_LIMIT:?}: hang",
                f.name()
            );
            std::process::abort();
        }
    });
}

struct Session<'a> {
    rng: &'a mut Rng,
    stats: &'a mut Stats,
    watch: &'a Watch,
    fmu: Fmu,
    /// Whether the instance was given a logger.
    logged: bool,
    /// FMU states handed out by this instance, still to free.
    states: Vec<fmi2FMUstate>,
    /// Readable memory that is no FMU state (a foreign pointer).
    junk: Box<[u64; 64]>,
}

impl Session<'_> {
    fn state(&self) -> ModelState {
        self.fmu.state()
    }

    /// Runs one fmi2 call `f` and checks the properties that hold for all.
    fn call(&mut self, func: Func, f: impl FnOnce(&mut Self) -> fmi2Status) -> fmi2Status {
        let before = self.state();
        let n_log = self.fmu.records().len();
        self.watch
            .func
            .store(func as usize as u64, Ordering::SeqCst);
        self.watch.since_ms.store(
            self.watch.t0.elapsed().as_millis() as u64 + 1,
            Ordering::SeqCst,
        );
        let status = f(self);
        self.watch.since_ms.store(0, Ordering::SeqCst);
        let after = self.state();
        self.stats.calls += 1;
        *self.stats.by_status.entry(status).or_default() += 1;
        self.stats
            .paths
            .insert((func.name(), status, before.name()));
        let ctx = || format!("{} in {} returned {status}", func.name(), before.name());
        assert!(
            (fmi2OK..=fmi2Fatal).contains(&status),
            "{}: not an fmi2Status",
            ctx()
        );
        assert_ne!(
            status,
            fmi2Fatal,
            "{}: a panic was caught: {:?}",
            ctx(),
            self.fmu.records().last()
        );
        if !legal_states(func).contains(before) {
            assert_eq!(status, fmi2Error, "{}: illegal in this state", ctx());
        }
        if status == fmi2Error {
            assert_eq!(after, ModelState::Error, "{}", ctx());
            if self.logged {
                let recs = self.fmu.records();
                assert!(
                    recs[n_log.min(recs.len())..]
                        .iter()
                        .any(|r| r.status == fmi2Error && !r.message.is_empty()),
                    "{}: no message logged",
                    ctx()
                );
            }
        }
        if self.fmu.records().len() > 10_000 {
            self.fmu.clear();
        }
        status
    }

    /// Value references, mostly of the types the calling function takes
    /// (`types`), else any known or unknown one.
    fn vrs(&mut self, types: &[VarType]) -> Vec<u32> {
        let n = match self.rng.below(10) {
            0 => 0,
            1..=6 => 1,
            7..=8 => 1 + self.rng.below(8),
            _ => 1 + self.rng.below(VARIABLES.len() + 4),
        };
        let typed: Vec<u32> = VARIABLES
            .iter()
            .filter(|v| types.contains(&v.ty))
            .map(|v| v.vr)
            .collect();
        (0..n)
            .map(|_| {
                if !typed.is_empty() && self.rng.chance(0.9) {
                    self.rng.pick(&typed)
                } else {
                    value_reference(self.rng)
                }
            })
            .collect()
    }

    /// A value-reference array, sometimes NULL (with n > 0 when non-empty).
    fn vr_ptr(&mut self, vrs: &[u32]) -> *const u32 {
        if self.rng.chance(0.03) {
            null()
        } else {
            vrs.as_ptr()
        }
    }

    fn maybe_null<T>(&mut self, p: *mut T) -> *mut T {
        if self.rng.chance(0.03) {
            null_mut()
        } else {
            p
        }
    }

    /// An fmi2FMUstate argument: a live one, NULL, the instance itself, or
    /// readable memory that is no state.
    fn state_arg(&mut self) -> fmi2FMUstate {
        match self.rng.below(10) {
            0..=6 if !self.states.is_empty() => self.states[self.rng.below(self.states.len())],
            7 => self.fmu.c,
            8 => self.junk.as_mut_ptr() as fmi2FMUstate,
            _ => null_mut(),
        }
    }

    /// The communication point the instance is at, read without a fuzzed
    /// call (through the status function only where it is legal).
    fn comm_time(&self) -> Option<f64> {
        let mut t = f64::NAN;
        let legal = matches!(
            self.state(),
            ModelState::StepComplete | ModelState::StepFailed | ModelState::Terminated
        );
        let ok = legal
            && unsafe { fmi2GetRealStatus(self.fmu.c, fmi2LastSuccessfulTime, &mut t) } == fmi2OK;
        ok.then_some(t)
    }

    fn step_size(&mut self) -> f64 {
        match self.rng.below(100) {
            0..=69 => 1e-3,
            70..=84 => self.rng.log_uniform(-6.0, -1.5),
            85..=89 => self.rng.log_uniform(-16.0, -6.0),
            90 => self.rng.log_uniform(-1.5, 1.0),
            // Around the per-call bound at the default internal step.
            91 => 1e-3 * MAX_INTERNAL_STEPS_PER_DO_STEP * self.rng.pick(&[0.2, 1.0001, 2.0, 1e4]),
            _ => self.rng.pick(NASTY),
        }
    }

    fn do_step(&mut self) {
        let now = self.comm_time();
        let t = match now {
            Some(t) if self.rng.chance(0.9) => t,
            Some(t) if self.rng.chance(0.5) => {
                t * (1.0 + 1e-12) + self.rng.pick(&[1e-12, 1e-6, -1e-6])
            }
            _ => real_value(self.rng, 0),
        };
        let h = self.step_size();
        let flag = bool_value(self.rng);
        let model_before = self.model_time();
        let s = self.call(Func::DoStep, |me| unsafe {
            fmi2DoStep(me.fmu.c, t, h, flag)
        });
        if s == fmi2OK || s == fmi2Warning {
            let model_after = self.model_time();
            if let (Some(a), Some(b), Some(dt)) = (model_before, model_after, self.internal_step())
            {
                let internal = (b - a) / dt;
                assert!(
                    internal <= MAX_INTERNAL_STEPS_PER_DO_STEP * (1.0 + 1e-9) + 1.0,
                    "fmi2DoStep(t = {t}, h = {h}) took {internal} internal steps"
                );
                self.stats.model_time += b - a;
            }
            self.stats.steps_accepted += 1;
        }
    }

    fn model_time(&self) -> Option<f64> {
        // The FMI clock minus the start time is the vehicle's clock; read
        // through the status function (communication time).
        self.comm_time()
    }

    fn internal_step(&self) -> Option<f64> {
        let (s, v) = self.fmu.get_real(vr("internal_step"));
        (s == fmi2OK).then_some(v)
    }

    fn get_values(&mut self) {
        let kind = self.rng.below(4);
        let vrs = self.vrs(TYPES[kind]);
        let p = self.vr_ptr(&vrs);
        let n = vrs.len();
        match kind {
            0 => {
                let mut out = vec![0.0; n];
                let o = self.maybe_null(out.as_mut_ptr());
                self.call(Func::GetReal, |me| unsafe {
                    fmi2GetReal(me.fmu.c, p, n, o)
                });
            }
            1 => {
                let mut out = vec![0; n];
                let o = self.maybe_null(out.as_mut_ptr());
                self.call(Func::GetInteger, |me| unsafe {
                    fmi2GetInteger(me.fmu.c, p, n, o)
                });
            }
            2 => {
                let mut out = vec![0; n];
                let o = self.maybe_null(out.as_mut_ptr());
                self.call(Func::GetBoolean, |me| unsafe {
                    fmi2GetBoolean(me.fmu.c, p, n, o)
                });
            }
            _ => {
                let mut out: Vec<fmi2String> = vec![null(); n];
                let o = self.maybe_null(out.as_mut_ptr());
                self.call(Func::GetString, |me| unsafe {
                    fmi2GetString(me.fmu.c, p, n, o)
                });
            }
        }
    }

    fn set_values(&mut self) {
        let kind = self.rng.below(4);
        let vrs = self.vrs(TYPES[kind]);
        let p = self.vr_ptr(&vrs);
        let n = vrs.len();
        match kind {
            0 => {
                let vals: Vec<f64> = vrs.iter().map(|&v| real_value(self.rng, v)).collect();
                let v = if self.rng.chance(0.03) {
                    null()
                } else {
                    vals.as_ptr()
                };
                self.call(Func::SetReal, |me| unsafe {
                    fmi2SetReal(me.fmu.c, p, n, v)
                });
            }
            1 => {
                let vals: Vec<i32> = (0..n).map(|_| int_value(self.rng)).collect();
                let v = if self.rng.chance(0.03) {
                    null()
                } else {
                    vals.as_ptr()
                };
                self.call(Func::SetInteger, |me| unsafe {
                    fmi2SetInteger(me.fmu.c, p, n, v)
                });
            }
            2 => {
                let vals: Vec<i32> = (0..n).map(|_| bool_value(self.rng)).collect();
                let v = if self.rng.chance(0.03) {
                    null()
                } else {
                    vals.as_ptr()
                };
                self.call(Func::SetBoolean, |me| unsafe {
                    fmi2SetBoolean(me.fmu.c, p, n, v)
                });
            }
            _ => {
                let s = c"text".as_ptr();
                let vals: Vec<fmi2String> = (0..n)
                    .map(|i| if i % 2 == 0 { s } else { null() })
                    .collect();
                let v = if self.rng.chance(0.03) {
                    null()
                } else {
                    vals.as_ptr()
                };
                self.call(Func::SetString, |me| unsafe {
                    fmi2SetString(me.fmu.c, p, n, v)
                });
            }
        }
    }

    fn get_state(&mut self) {
        let reuse = !self.states.is_empty() && self.rng.chance(0.3);
        let mut s: fmi2FMUstate = if reuse {
            self.states[self.rng.below(self.states.len())]
        } else {
            null_mut()
        };
        let out: *mut fmi2FMUstate = if self.rng.chance(0.03) {
            null_mut()
        } else {
            &mut s
        };
        let st = self.call(Func::GetFMUstate, |me| unsafe {
            fmi2GetFMUstate(me.fmu.c, out)
        });
        if st == fmi2OK && !reuse {
            assert!(!s.is_null());
            self.states.push(s);
        }
    }

    fn free_state(&mut self) {
        if self.states.is_empty() || self.rng.chance(0.1) {
            let mut s = self.state_arg();
            let orig = s;
            let is_live = self.states.contains(&s);
            let p: *mut fmi2FMUstate = if self.rng.chance(0.2) {
                null_mut()
            } else {
                &mut s
            };
            let st = self.call(Func::FreeFMUstate, |me| unsafe {
                fmi2FreeFMUstate(me.fmu.c, p)
            });
            if is_live && st == fmi2OK && !p.is_null() {
                assert!(s.is_null(), "fmi2FreeFMUstate did not clear the pointer");
                self.states.retain(|&x| x != orig);
            }
            return;
        }
        let i = self.rng.below(self.states.len());
        let mut s = self.states[i];
        let st = self.call(Func::FreeFMUstate, |me| unsafe {
            fmi2FreeFMUstate(me.fmu.c, &mut s)
        });
        if st == fmi2OK {
            assert!(s.is_null(), "fmi2FreeFMUstate did not clear the pointer");
            self.states.swap_remove(i);
        }
    }

    fn serialize(&mut self) {
        let s = self.state_arg();
        let mut size = 0usize;
        let p: *mut usize = if self.rng.chance(0.05) {
            null_mut()
        } else {
            &mut size
        };
        let st = self.call(Func::SerializedFMUstateSize, |me| unsafe {
            fmi2SerializedFMUstateSize(me.fmu.c, s, p)
        });
        let n = if st == fmi2OK {
            size
        } else {
            self.rng.below(600)
        };
        // A buffer of the right size, one too small, or a larger one.
        let len = match self.rng.below(6) {
            0 => n.saturating_sub(1 + self.rng.below(8)),
            1 => n + self.rng.below(64),
            _ => n,
        };
        let mut buf = vec![0u8; len];
        let b = if self.rng.chance(0.03) {
            null_mut()
        } else {
            buf.as_mut_ptr() as *mut c_char
        };
        let st2 = self.call(Func::SerializeFMUstate, |me| unsafe {
            fmi2SerializeFMUstate(me.fmu.c, s, b, len)
        });
        if st == fmi2OK && st2 == fmi2OK {
            buf.truncate(size);
            let pool = &mut self.stats.buffers;
            if pool.len() < 32 {
                pool.push(buf);
            } else {
                let i = self.rng.below(pool.len());
                pool[i] = buf;
            }
        }
    }

    /// A serialized state: valid, mutated (bytes, length, truncation), or
    /// mutated and then re-stamped with a correct length and checksum so
    /// that the field checks behind the checksum are reached too.
    fn state_bytes(&mut self) -> Vec<u8> {
        if self.stats.buffers.is_empty() || self.rng.chance(0.1) {
            let n = self.rng.below(700);
            return (0..n).map(|_| self.rng.next() as u8).collect();
        }
        let mut b = self.stats.buffers[self.rng.below(self.stats.buffers.len())].clone();
        let mode = self.rng.below(10);
        if mode == 0 {
            return b;
        }
        let flips = 1 + self.rng.below(4);
        for _ in 0..flips {
            if b.is_empty() {
                break;
            }
            let i = self.rng.below(b.len());
            match self.rng.below(4) {
                0 => b[i] ^= 1 << self.rng.below(8),
                1 => b[i] = self.rng.next() as u8,
                // Overwrite 8 bytes (an f64 field, if aligned on one) with a nasty value.
                2 => {
                    let j = i.min(b.len().saturating_sub(8));
                    let x = self.rng.pick(NASTY).to_le_bytes();
                    let end = (j + 8).min(b.len());
                    b[j..end].copy_from_slice(&x[..end - j]);
                }
                _ => b[i] = self.rng.pick(&[0, 1, 2, 7, 8, 0xff]),
            }
        }
        match mode {
            1 => b.truncate(self.rng.below(b.len() + 1)),
            2 => b.extend((0..1 + self.rng.below(16)).map(|_| self.rng.next() as u8)),
            3..=4 => {}
            _ => restamp(&mut b),
        }
        b
    }

    fn deserialize(&mut self) {
        let bytes = self.state_bytes();
        let reuse = !self.states.is_empty() && self.rng.chance(0.3);
        let mut s: fmi2FMUstate = if reuse {
            self.states[self.rng.below(self.states.len())]
        } else {
            null_mut()
        };
        let size = bytes.len();
        let b = if self.rng.chance(0.03) {
            null()
        } else {
            bytes.as_ptr() as *const c_char
        };
        let out: *mut fmi2FMUstate = if self.rng.chance(0.03) {
            null_mut()
        } else {
            &mut s
        };
        self.stats.deserialize_attempts += 1;
        let st = self.call(Func::DeSerializeFMUstate, |me| unsafe {
            fmi2DeSerializeFMUstate(me.fmu.c, b, size, out)
        });
        if st == fmi2OK {
            self.stats.deserialized_ok += 1;
            if !reuse {
                self.states.push(s);
            }
        }
    }

    fn set_state(&mut self) {
        let s = self.state_arg();
        self.call(Func::SetFMUstate, |me| unsafe {
            fmi2SetFMUstate(me.fmu.c, s)
        });
    }

    fn debug_logging(&mut self) {
        let names: [&[u8]; 8] = [
            b"logCalls\0",
            b"logAll\0",
            b"logStatusWarning\0",
            b"logStatusError\0",
            b"logStatusDiscard\0",
            b"nope\0",
            b"\xff\xfe\0",
            b"\0",
        ];
        let n = self.rng.below(4);
        let cats: Vec<*const c_char> = (0..n)
            .map(|_| {
                if self.rng.chance(0.05) {
                    null()
                } else {
                    self.rng.pick(&names).as_ptr() as *const c_char
                }
            })
            .collect();
        let p = if self.rng.chance(0.05) {
            null()
        } else {
            cats.as_ptr()
        };
        let on = bool_value(self.rng);
        self.call(Func::SetDebugLogging, |me| unsafe {
            fmi2SetDebugLogging(me.fmu.c, on, n, p)
        });
    }

    fn status_query(&mut self) {
        let kind = match self.rng.below(3) {
            0 => self.rng.pick(&[fmi2LastSuccessfulTime, fmi2Terminated]),
            1 => self.rng.below(5) as i32,
            _ => self.rng.next() as i32,
        };
        let null_out = self.rng.chance(0.05);
        match self.rng.below(5) {
            0 => {
                let mut v = 0;
                let p = if null_out { null_mut() } else { &mut v };
                self.call(Func::GetStatus, |me| unsafe {
                    fmi2GetStatus(me.fmu.c, kind, p)
                });
            }
            1 => {
                let mut v = 0.0;
                let p = if null_out { null_mut() } else { &mut v };
                self.call(Func::GetRealStatus, |me| unsafe {
                    fmi2GetRealStatus(me.fmu.c, kind, p)
                });
            }
            2 => {
                let mut v = 0;
                let p = if null_out { null_mut() } else { &mut v };
                self.call(Func::GetIntegerStatus, |me| unsafe {
                    fmi2GetIntegerStatus(me.fmu.c, kind, p)
                });
            }
            3 => {
                let mut v = 0;
                let p = if null_out { null_mut() } else { &mut v };
                self.call(Func::GetBooleanStatus, |me| unsafe {
                    fmi2GetBooleanStatus(me.fmu.c, kind, p)
                });
            }
            _ => {
                let mut v: fmi2String = null();
                let p = if null_out { null_mut() } else { &mut v };
                self.call(Func::GetStringStatus, |me| unsafe {
                    fmi2GetStringStatus(me.fmu.c, kind, p)
                });
            }
        }
    }

    fn setup(&mut self) {
        let tol_def = bool_value(self.rng);
        let tol = real_value(self.rng, 0);
        let start = if self.rng.chance(0.6) {
            0.0
        } else {
            real_value(self.rng, 0)
        };
        let stop_def = bool_value(self.rng);
        let stop = if self.rng.chance(0.5) {
            start + self.rng.log_uniform(-3.0, 2.0)
        } else {
            real_value(self.rng, 0)
        };
        self.call(Func::SetupExperiment, |me| unsafe {
            fmi2SetupExperiment(me.fmu.c, tol_def, tol, start, stop_def, stop)
        });
    }

    fn unsupported(&mut self) {
        let vrs = self.vrs(&[VarType::Real]);
        let n = vrs.len();
        let mut out = vec![0.0; n];
        let order = vec![1; n];
        match self.rng.below(4) {
            0 => self.call(Func::GetDirectionalDerivative, |me| unsafe {
                fmi2GetDirectionalDerivative(
                    me.fmu.c,
                    vrs.as_ptr(),
                    n,
                    vrs.as_ptr(),
                    n,
                    out.as_ptr(),
                    out.as_mut_ptr(),
                )
            }),
            1 => self.call(Func::SetRealInputDerivatives, |me| unsafe {
                fmi2SetRealInputDerivatives(me.fmu.c, vrs.as_ptr(), n, order.as_ptr(), out.as_ptr())
            }),
            2 => self.call(Func::GetRealOutputDerivatives, |me| unsafe {
                fmi2GetRealOutputDerivatives(
                    me.fmu.c,
                    vrs.as_ptr(),
                    n,
                    order.as_ptr(),
                    out.as_mut_ptr(),
                )
            }),
            _ => self.call(Func::CancelStep, |me| unsafe { fmi2CancelStep(me.fmu.c) }),
        };
    }

    /// One random call, weighted towards the paths an importer takes; in
    /// Error, mostly the standard's ways out (fmi2Reset, fmi2SetFMUstate).
    fn random_call(&mut self) {
        if self.state() == ModelState::Error && self.rng.chance(0.6) {
            if self.rng.chance(0.5) || self.states.is_empty() {
                self.call(Func::Reset, |me| unsafe { fmi2Reset(me.fmu.c) });
                if self.rng.chance(0.5) {
                    self.initialize();
                }
            } else {
                let s = self.states[self.rng.below(self.states.len())];
                self.call(Func::SetFMUstate, |me| unsafe {
                    fmi2SetFMUstate(me.fmu.c, s)
                });
            }
            return;
        }
        match self.rng.below(100) {
            0..=24 => self.do_step(),
            25..=36 => self.set_values(),
            37..=46 => self.get_values(),
            47..=50 => self.setup(),
            51..=55 => {
                self.call(Func::EnterInitializationMode, |me| unsafe {
                    fmi2EnterInitializationMode(me.fmu.c)
                });
            }
            56..=61 => {
                self.call(Func::ExitInitializationMode, |me| unsafe {
                    fmi2ExitInitializationMode(me.fmu.c)
                });
            }
            62..=63 => {
                self.call(Func::Terminate, |me| unsafe { fmi2Terminate(me.fmu.c) });
            }
            64..=66 => {
                self.call(Func::Reset, |me| unsafe { fmi2Reset(me.fmu.c) });
            }
            67..=70 => self.get_state(),
            71..=73 => self.set_state(),
            74..=76 => self.free_state(),
            77..=81 => self.serialize(),
            82..=88 => self.deserialize(),
            89..=90 => self.debug_logging(),
            91..=95 => self.status_query(),
            _ => self.unsupported(),
        }
    }

    /// Gets an instance to StepComplete the normal way, so that the random
    /// calls start from every state often enough.
    fn initialize(&mut self) {
        let stop = self.rng.chance(0.5);
        let stop_time = self.rng.log_uniform(-2.0, 0.0);
        unsafe {
            fmi2SetupExperiment(self.fmu.c, fmi2False, 0.0, 0.0, i32::from(stop), stop_time);
            fmi2EnterInitializationMode(self.fmu.c);
            fmi2ExitInitializationMode(self.fmu.c);
        }
    }

    /// Frees every state, then the instance (in any state but Fatal, which
    /// the properties exclude).
    fn finish(mut self) {
        for mut s in std::mem::take(&mut self.states) {
            let st = unsafe { fmi2FreeFMUstate(self.fmu.c, &mut s) };
            assert_eq!(
                st,
                fmi2OK,
                "freeing a state in {}: {:?}",
                self.state().name(),
                self.fmu.records().last()
            );
            assert!(s.is_null());
        }
        // Fmu's Drop calls fmi2FreeInstance.
    }
}

/// Re-stamps a serialized state's length field and checksum (the format of
/// src/fmi_core/serialization.rs) after a mutation.
fn restamp(b: &mut [u8]) {
    if b.len() < 28 {
        return;
    }
    let n = b.len();
    b[12..20].copy_from_slice(&(n as u64).to_le_bytes());
    let sum = fnv1a64(&b[..n - 8]);
    b[n - 8..].copy_from_slice(&sum.to_le_bytes());
}

/// fmi2Instantiate with random arguments: NULL or odd names and GUIDs, the
/// wrong FMU type, no callbacks or no logger. Returns a session when an
/// instance was made; asserts it was made exactly when the arguments are
/// acceptable.
fn instantiate<'a>(
    rng: &'a mut Rng,
    stats: &'a mut Stats,
    watch: &'a Watch,
) -> Option<Session<'a>> {
    let log = Box::<Log>::default();
    let with_logger = rng.chance(0.8);
    let mut cb = callbacks(&log);
    if !with_logger {
        cb.logger = None;
    }
    let good = rng.chance(0.85);
    let name = if good || rng.chance(0.5) {
        CString::new(format!("fuzz{}", rng.below(100))).ok()
    } else {
        rng.pick(&[
            None,
            Some(CString::default()),
            CString::new(vec![0xffu8, 0xfe]).ok(),
        ])
    };
    let guid = if good || rng.chance(0.5) {
        CString::new(GUID).ok()
    } else {
        rng.pick(&[None, CString::new("{x}").ok()])
    };
    let ty = if good || rng.chance(0.5) {
        fmi2CoSimulation
    } else {
        rng.pick(&[fmi2ModelExchange, 2, -1])
    };
    let cbp: *const fmi2CallbackFunctions = if good || rng.chance(0.5) { &cb } else { null() };
    let logging_on = bool_value(rng);
    let name_p = name.as_ref().map_or(null(), |s| s.as_ptr());
    let guid_p = guid.as_ref().map_or(null(), |s| s.as_ptr());
    let resource = if rng.chance(0.5) {
        null()
    } else {
        c"file:///nowhere".as_ptr()
    };
    let c = unsafe { fmi2Instantiate(name_p, ty, guid_p, resource, cbp, fmi2False, logging_on) };
    stats.calls += 1;
    let acceptable = name.as_ref().is_some_and(|n| !n.as_bytes().is_empty())
        && guid
            .as_ref()
            .is_some_and(|g| g.as_bytes() == GUID.as_bytes())
        && ty == fmi2CoSimulation
        && !cbp.is_null();
    assert_eq!(
        !c.is_null(),
        acceptable,
        "fmi2Instantiate(name {name:?}, guid {guid:?}, type {ty}, callbacks {})",
        !cbp.is_null()
    );
    if c.is_null() {
        stats.instantiate_null += 1;
        if with_logger && !cbp.is_null() {
            assert!(
                log.records.lock().map(|r| !r.is_empty()).unwrap_or(false),
                "a refused instantiation was not explained"
            );
        }
        return None;
    }
    stats.sessions += 1;
    Some(Session {
        rng,
        stats,
        watch,
        fmu: Fmu { c, log },
        logged: with_logger,
        states: Vec::new(),
        junk: Box::new([0x5a5a_5a5a_5a5a_5a5a; 64]),
    })
}

/// A decimal or 0x-prefixed hexadecimal number from the environment; an
/// unreadable value is an error, not silently the default.
fn env_u64(name: &str, default: u64) -> u64 {
    let Ok(v) = std::env::var(name) else {
        return default;
    };
    let parsed = match v.strip_prefix("0x").or_else(|| v.strip_prefix("0X")) {
        Some(hex) => u64::from_str_radix(&hex.replace('_', ""), 16).ok(),
        None => v.replace('_', "").parse().ok(),
    };
    parsed.unwrap_or_else(|| panic!("{name}={v:?} is not a number"))
}

#[test]
fn random_call_sequences_keep_every_property() {
    let seed = env_u64("FUZZ_SEED", 0x1707_2024);
    let budget = env_u64("FUZZ_CALLS", 150_000);
    let mut rng = Rng(seed);
    let mut stats = Stats::default();
    let watch = Arc::new(Watch {
        since_ms: AtomicU64::new(0),
        func: AtomicU64::new(0),
        t0: Instant::now(),
    });
    watchdog(watch.clone());
    let t0 = Instant::now();
    while stats.calls < budget {
        let Some(mut s) = instantiate(&mut rng, &mut stats, &watch) else {
            continue;
        };
        if s.rng.chance(0.7) {
            s.initialize();
        }
        let len = 1 + s.rng.below(400);
        for _ in 0..len {
            s.random_call();
            // After an error the instance must still be freeable: often do
            // so at once, with whatever states are outstanding.
            if s.state() == ModelState::Error && s.rng.chance(0.3) {
                break;
            }
        }
        s.finish();
    }
    let distinct_funcs: BTreeSet<_> = stats.paths.iter().map(|p| p.0).collect();
    println!(
        "fuzz: seed {seed:#x}: {} calls in {} sessions ({} refused instantiations) in {:.1} s",
        stats.calls,
        stats.sessions,
        stats.instantiate_null,
        t0.elapsed().as_secs_f64()
    );
    println!(
        "fuzz: {} distinct (function, status, state) paths over {} functions; statuses {:?}",
        stats.paths.len(),
        distinct_funcs.len(),
        stats.by_status
    );
    println!(
        "fuzz: {} steps accepted, {:.1} s of model time; {} of {} deserializations accepted",
        stats.steps_accepted, stats.model_time, stats.deserialized_ok, stats.deserialize_attempts
    );
    if std::env::var_os("FUZZ_PATHS").is_some() {
        for p in &stats.paths {
            println!("  {p:?}");
        }
    }
    // The run reached what it is meant to exercise.
    assert_eq!(
        distinct_funcs.len(),
        Func::ALL.len() - 1,
        "every function but FreeInstance (called by Drop)"
    );
    for st in [fmi2OK, fmi2Warning, fmi2Discard, fmi2Error] {
        assert!(
            stats.by_status.contains_key(&st),
            "status {st} never returned"
        );
    }
    assert!(stats.deserialized_ok > 0 && stats.steps_accepted > 0);
}

/// Serialized state of an initialized instance with the vehicle's clock set
/// to `model_time` (both copies of it), re-stamped so that it passes the
/// length and checksum checks.
fn state_with_model_time(model_time: f64) -> Vec<u8> {
    let f = Fmu::initialized();
    let mut s: fmi2FMUstate = null_mut();
    let mut n = 0;
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut n), fmi2OK);
    }
    let mut b = vec![0u8; n];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, b.as_mut_ptr() as *mut c_char, n),
            fmi2OK
        );
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2OK);
    }
    let stored = VARIABLES.iter().filter(|v| v.is_stored()).count();
    // ... the values, the trigger-driven flag, the vehicle flag.
    let at = 20 + 4 + GUID.len() + 1 + 8 + 1 + 8 + 8 + 4 + 13 * stored + 1 + 1;
    assert_eq!(f64::from_le_bytes(b[at..at + 8].try_into().unwrap()), 0.0);
    b[at..at + 8].copy_from_slice(&model_time.to_le_bytes());
    // After the model time: the ground's length and values, the state's
    // length, then the state, its time first.
    let state_at = at + 8 + 4 + 8 * SERIAL_GROUND_LEN + 4;
    b[state_at..state_at + 8].copy_from_slice(&model_time.to_le_bytes());
    restamp(&mut b);
    b
}

#[test]
fn a_state_whose_model_clock_disagrees_with_the_fmi_clock_is_rejected() {
    // Found by reasoning about re-stamped buffers: a vehicle clock of -1e300
    // (or 1e14, where 1 ms no longer advances it) made the next fmi2DoStep
    // loop forever. The two clocks must agree.
    for t in [-1e300, -1.0, 1e14, 0.5] {
        let b = state_with_model_time(t);
        let g = Fmu::new();
        let mut s: fmi2FMUstate = null_mut();
        let st =
            unsafe { fmi2DeSerializeFMUstate(g.c, b.as_ptr() as *const c_char, b.len(), &mut s) };
        assert_eq!(st, fmi2Error, "model time {t}: {:?}", g.records());
        assert!(g.has_message("model time"), "{:?}", g.records());
    }
    // The unmodified buffer, re-stamped, is accepted: the test edits the
    // right bytes.
    let b = state_with_model_time(0.0);
    let g = Fmu::new();
    let mut s: fmi2FMUstate = null_mut();
    let st = unsafe { fmi2DeSerializeFMUstate(g.c, b.as_ptr() as *const c_char, b.len(), &mut s) };
    assert_eq!(st, fmi2OK, "{:?}", g.records());
    assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut s) }, fmi2OK);
}
