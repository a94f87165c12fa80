//! The exported fmi2 functions, a thin C shell: each converts its C
//! arguments, and [`guarded`](crate::fmi_core::ffi::guarded) does the pointer and state-machine checks,
//! logs errors ([`FmiError`]) and catches panics. The work, the step policy
//! included ([`crate::fmi_core::step`]), is done by [`Instance`],
//! [`InstanceData`] and the serializer.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::fmi::ffi_types::*;
use crate::fmi::instance::{log_without_instance, Fmi2Sink, Instance};
use crate::fmi::state_machine::{check, Func, ModelState};
use crate::fmi_core::error::FmiError;
use crate::fmi_core::ffi::{self, slice, slice_mut};
use crate::fmi_core::fmu_state;
use crate::fmi_core::instance::InstanceData;
use crate::fmi_core::log_categories::Category;
use crate::fmi_core::logging::Logger;
use crate::fmi_core::serialization;
use crate::fmi_core::status::Status;
use crate::fmi_core::step::{self, StepEnd, StepOptions};
use crate::fmi_core::variables::{self, VarType, VariableDef};

pub use crate::fmi_core::instance::MAX_INTERNAL_STEPS_PER_DO_STEP;

/// Ok(status) is returned as is (the body has logged any warning or
/// discard); Err(e) is logged and becomes fmi2Error.
type Outcome = Result<Status, FmiError>;

/// The core's guard with the FMI 2.0 table: pointer and state-machine
/// checks, error logging and state transition, panic guard.
fn guarded(
    c: fmi2Component,
    func: Func,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> fmi2Status {
    ffi::guarded(c, func.name(), |s| check(func, s), body).code()
}

fn null(what: &'static str) -> FmiError {
    FmiError::Null(what)
}

mod states;
mod stepping;
mod unsupported;
mod values;

pub use states::*;
pub use stepping::*;
pub use unsupported::*;
pub use values::*;

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded(c, Func::SetDebugLogging, |inst| {
        let ptrs = slice(categories, nCategories).ok_or_else(|| null("categories"))?;
        let mut names = Vec::with_capacity(ptrs.len());
        for (index, p) in ptrs.iter().enumerate() {
            if p.is_null() {
                return Err(FmiError::BadCategory {
                    index,
                    why: "is NULL",
                });
            }
            let name = CStr::from_ptr(*p)
                .to_str()
                .map_err(|_| FmiError::BadCategory {
                    index,
                    why: "is not valid UTF-8",
                })?;
            names.push(name);
        }
        inst.logger
            .set_debug_logging(loggingOn != fmi2False, &names)?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = (fmuResourceLocation, visible); // no resources, no GUI
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut(); // no logger to tell
        }
        // Copied: the importer need not keep its struct alive.
        let f = *functions;
        let name = if instanceName.is_null() {
            None
        } else {
            Some(CStr::from_ptr(instanceName).to_string_lossy().into_owned())
        };
        let shown = name.clone().unwrap_or_else(|| "(no instance name)".into());
        let fail = |m: &dyn std::fmt::Display| {
            log_without_instance(Some(&f), &shown, &format!("fmi2Instantiate: {m}"));
            std::ptr::null_mut()
        };
        let name = match name {
            None => return fail(&null("instanceName")),
            Some(n) if n.is_empty() => return fail(&"instanceName is empty"),
            Some(n) => n,
        };
        if fmuType != fmi2CoSimulation {
            return fail(&format!(
                "fmuType = {fmuType}: this FMU supports Co-Simulation (fmi2CoSimulation = {fmi2CoSimulation}) only"
            ));
        }
        if fmuGUID.is_null() {
            return fail(&null("fmuGUID"));
        }
        let guid = CStr::from_ptr(fmuGUID).to_string_lossy();
        if guid != variables::GUID {
            return fail(&format!(
                "GUID {guid} does not match this binary's {}: the modelDescription.xml belongs to another FMU",
                variables::GUID
            ));
        }
        let logger = Logger::new(
            Fmi2Sink::new(f.logger, f.componentEnvironment, &name),
            loggingOn != fmi2False,
        );
        logger.trace(|| {
            format!(
                "fmi2Instantiate: instance {name} of {}",
                variables::MODEL_IDENTIFIER
            )
        });
        Box::into_raw(Instance::new(logger)) as fmi2Component
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    ffi::free_instance(
        c,
        Func::FreeInstance.name(),
        |s| check(Func::FreeInstance, s).is_ok(),
        Instance::invalidate,
    );
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded(c, Func::SetupExperiment, |inst| {
        inst.logger.trace(|| {
            format!("fmi2SetupExperiment: tolerance {toleranceDefined}/{tolerance} (unused: fixed-step model), start {startTime}, stop {stopTimeDefined}/{stopTime}")
        });
        let stop = (stopTimeDefined != fmi2False).then_some(stopTime);
        inst.data.set_experiment(startTime, stop)?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Func::EnterInitializationMode, |inst| {
        inst.data.state = ModelState::InitializationMode;
        inst.data.outputs = None;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Func::ExitInitializationMode, |inst| {
        if let Some(notice) = inst.data.exit_initialization(ModelState::StepComplete)? {
            inst.logger.info(Category::Info, || {
                format!("fmi2ExitInitializationMode: {notice}")
            });
        }
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, Func::Terminate, |inst| {
        inst.data.state = ModelState::Terminated;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, Func::Reset, |inst| {
        // Logging settings belong to the importer's session, not to the
        // model, so they survive a reset.
        inst.data = InstanceData::new();
        #[cfg(any(test, feature = "panic-test-hook"))]
        {
            inst.panic_in_next_step = false;
        }
        Ok(Status::Ok)
    })
}
