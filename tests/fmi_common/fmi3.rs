//! The FMI 3.0 side of the harness: an instance called through the exported
//! fmi3 functions, with a logMessage callback recording into the same
//! [`Log`] as the FMI 2.0 side (FMI 3.0 passes no instance name: the
//! record's instance is "").

use super::{Log, Record};
use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_int, c_void};

pub use armoured_vehicle::fmi3::api::*;
pub use armoured_vehicle::fmi3::ffi_types::*;

/// The logMessage callback: `env` points at a [`Log`], or at a `#[repr(C)]`
/// struct whose first field is one.
pub unsafe extern "C" fn record3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    assert!(
        !category.is_null() && !message.is_null(),
        "NULL string passed to logMessage"
    );
    let log = &*(env as *const Log);
    let r = Record {
        instance: String::new(),
        status,
        category: CStr::from_ptr(category).to_string_lossy().into_owned(),
        message: CStr::from_ptr(message).to_string_lossy().into_owned(),
        format: String::new(),
    };
    if let Ok(mut v) = log.records.lock() {
        v.push(r);
    }
}

pub struct Fmu3 {
    pub c: fmi3Instance,
    pub log: Box<Log>,
}

/// What fmi3DoStep returned: status, eventHandlingNeeded,
/// terminateSimulation, earlyReturn, lastSuccessfulTime.
pub type Step3 = (fmi3Status, bool, bool, bool, f64);

impl Fmu3 {
    pub fn try_new(token: &str, event_mode: bool, early_return: bool) -> (Option<Fmu3>, Box<Log>) {
        let log = Box::<Log>::default();
        let name = CString::new("vehicle3").unwrap();
        let token = CString::new(token).unwrap();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                fmi3False,
                fmi3False,
                u8::from(event_mode),
                u8::from(early_return),
                std::ptr::null(),
                0,
                &*log as *const Log as *mut c_void,
                Some(record3),
                None,
            )
        };
        if c.is_null() {
            (None, log)
        } else {
            (Some(Fmu3 { c, log }), Box::default())
        }
    }

    pub fn new(event_mode: bool, early_return: bool) -> Fmu3 {
        Self::try_new(super::GUID, event_mode, early_return)
            .0
            .expect("fmi3InstantiateCoSimulation")
    }

    /// EnterInitializationMode(start, stop), ExitInitializationMode (then
    /// Step Mode, or Event Mode when the instance uses it).
    pub fn init_at(&self, start: f64, stop: Option<f64>) {
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(
                    self.c,
                    fmi3False,
                    0.0,
                    start,
                    u8::from(stop.is_some()),
                    stop.unwrap_or(0.0)
                ),
                fmi3OK
            );
            assert_eq!(
                fmi3ExitInitializationMode(self.c),
                fmi3OK,
                "{:?}",
                self.records()
            );
        }
    }

    pub fn enter_step_mode(&self) -> fmi3Status {
        unsafe { fmi3EnterStepMode(self.c) }
    }

    pub fn step(&self, t: f64, h: f64) -> Step3 {
        let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, f64::NAN);
        let s = unsafe {
            fmi3DoStep(
                self.c, t, h, fmi3True, &mut e, &mut term, &mut early, &mut last,
            )
        };
        (s, e != 0, term != 0, early != 0, last)
    }

    pub fn set_f64(&self, vr: u32, v: &[f64]) -> fmi3Status {
        unsafe { fmi3SetFloat64(self.c, &vr, 1, v.as_ptr(), v.len()) }
    }

    pub fn set_bool(&self, vr: u32, v: bool) -> fmi3Status {
        let b = u8::from(v);
        unsafe { fmi3SetBoolean(self.c, &vr, 1, &b, 1) }
    }

    pub fn get_f64(&self, vr: u32, n: usize) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        let s = unsafe { fmi3GetFloat64(self.c, &vr, 1, out.as_mut_ptr(), n) };
        (s, out)
    }

    pub fn records(&self) -> Vec<Record> {
        self.log
            .records
            .lock()
            .map(|v| v.clone())
            .unwrap_or_default()
    }

    pub fn has_message(&self, part: &str) -> bool {
        self.records().iter().any(|r| r.message.contains(part))
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}
