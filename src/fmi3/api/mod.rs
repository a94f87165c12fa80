//! The exported fmi3 functions, all 75 of fmi3Functions.h (an importer may
//! look every one up). Those of Model Exchange, Scheduled Execution, clocks
//! and configuration mode are never legal here and say why. Each function is
//! a thin shell over [`guarded`](crate::fmi_core::ffi::guarded): pointer checks, the state-machine check,
//! the panic guard; the FMI-level work is shared with FMI 2.0
//! ([`InstanceData`], the serializer, the logger).

#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::fmi3::arrays;
use crate::fmi3::ffi_types::*;
use crate::fmi3::instance::{count_values, lookup, Fmi3Sink, Instance3};
use crate::fmi3::state_machine::{check, Func};
use crate::fmi_core::error::FmiError;
use crate::fmi_core::ffi::{self, put, slice, slice_mut};
use crate::fmi_core::fmu_state;
use crate::fmi_core::instance::{time_tolerance, InstanceData};
use crate::fmi_core::log_categories::Category;
use crate::fmi_core::logging::Logger;
use crate::fmi_core::serialization;
use crate::fmi_core::state::ModelState;
use crate::fmi_core::status::Status;
use crate::fmi_core::step::{self, StepEnd, StepHost, StepOptions};
use crate::fmi_core::variables::{self, Causality, VarType};

/// The most internal steps one fmi3DoStep may take (as fmi2DoStep).
pub use crate::fmi::api::MAX_INTERNAL_STEPS_PER_DO_STEP;

type Outcome = Result<Status, FmiError>;

/// The core's guard with the FMI 3.0 table, the instance as a raw pointer
/// (for the step, whose callback may call back into the instance).
fn guarded_raw(
    c: fmi3Instance,
    func: Func,
    body: impl FnOnce(*mut Instance3) -> Outcome,
) -> fmi3Status {
    ffi::guarded_raw(c, func.name(), |s| check(func, s), body).code()
}

fn guarded(
    c: fmi3Instance,
    func: Func,
    body: impl FnOnce(&mut Instance3) -> Outcome,
) -> fmi3Status {
    ffi::guarded(c, func.name(), |s| check(func, s), body).code()
}

fn null(what: &'static str) -> FmiError {
    FmiError::Null(what)
}

fn flag(b: bool) -> fmi3Boolean {
    if b {
        fmi3True
    } else {
        fmi3False
    }
}

mod dependencies;
mod states;
mod stepping;
mod unsupported;
mod values;

pub use dependencies::*;
pub use states::*;
pub use stepping::*;
pub use unsupported::*;
pub use values::*;

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    guarded(instance, Func::SetDebugLogging, |inst| {
        let ptrs = slice(categories, nCategories).ok_or_else(|| null("categories"))?;
        let mut names = Vec::with_capacity(ptrs.len());
        for (index, p) in ptrs.iter().enumerate() {
            if p.is_null() {
                return Err(FmiError::BadCategory {
                    index,
                    why: "is NULL",
                });
            }
            names.push(
                CStr::from_ptr(*p)
                    .to_str()
                    .map_err(|_| FmiError::BadCategory {
                        index,
                        why: "is not valid UTF-8",
                    })?,
            );
        }
        inst.logger
            .set_debug_logging(loggingOn != fmi3False, &names)?;
        Ok(Status::Ok)
    })
}

/// Logs a refused instantiation through the bare callback.
fn refuse(
    log: Option<fmi3LogMessageCallback>,
    env: fmi3InstanceEnvironment,
    name: &str,
    message: &str,
) -> fmi3Instance {
    let _ = name; // FMI 3.0's logMessage has no instance name
    Logger::new(Fmi3Sink::new(log, env), false).log(
        Status::Error,
        &format!("fmi3InstantiateCoSimulation: {message}"),
    );
    std::ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    intermediateUpdate: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    let _ = (resourcePath, visible); // no resources, no GUI
    let r = catch_unwind(AssertUnwindSafe(|| {
        let env = instanceEnvironment;
        let name = if instanceName.is_null() {
            None
        } else {
            Some(CStr::from_ptr(instanceName).to_string_lossy().into_owned())
        };
        let shown = name.clone().unwrap_or_else(|| "(no instance name)".into());
        let name = match name {
            None => return refuse(logMessage, env, &shown, "instanceName is NULL"),
            Some(n) if n.trim().is_empty() => {
                return refuse(logMessage, env, &shown, "instanceName is empty")
            }
            Some(n) => n,
        };
        if instantiationToken.is_null() {
            return refuse(logMessage, env, &name, "instantiationToken is NULL");
        }
        let token = CStr::from_ptr(instantiationToken).to_string_lossy();
        if token != variables::GUID {
            return refuse(
                logMessage,
                env,
                &name,
                &format!(
                    "instantiationToken {token} does not match this binary's {}: the modelDescription.xml belongs to another FMU",
                    variables::GUID
                ),
            );
        }
        // Every output can be read at an intermediate point; none is needed
        // to be named, but the ones named must exist.
        let Some(required) = slice(
            requiredIntermediateVariables,
            nRequiredIntermediateVariables,
        ) else {
            return refuse(
                logMessage,
                env,
                &name,
                "requiredIntermediateVariables is NULL",
            );
        };
        if let Some(vr) = required
            .iter()
            .find(|vr| arrays::fmi3_by_vr(**vr).is_none())
        {
            return refuse(
                logMessage,
                env,
                &name,
                &format!("requiredIntermediateVariables: unknown value reference {vr}"),
            );
        }
        let logger = Logger::new(Fmi3Sink::new(logMessage, env), loggingOn != fmi3False);
        logger.trace(|| {
            format!(
                "fmi3InstantiateCoSimulation: instance {name} of {}",
                variables::MODEL_IDENTIFIER
            )
        });
        let inst = Instance3::new(
            logger,
            eventModeUsed != fmi3False,
            earlyReturnAllowed != fmi3False,
            intermediateUpdate,
            env,
        );
        Box::into_raw(inst) as fmi3Instance
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    let _ = (instantiationToken, resourcePath, visible, loggingOn);
    let name = if instanceName.is_null() {
        String::from("(no instance name)")
    } else {
        CStr::from_ptr(instanceName).to_string_lossy().into_owned()
    };
    let _ = name; // FMI 3.0's logMessage has no instance name
    Logger::new(Fmi3Sink::new(logMessage, instanceEnvironment), false).log(
        Status::Error,
        "fmi3InstantiateModelExchange: this FMU implements Co-Simulation only",
    );
    std::ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    clockUpdate: Option<fmi3ClockUpdateCallback>,
    lockPreemption: Option<fmi3LockPreemptionCallback>,
    unlockPreemption: Option<fmi3UnlockPreemptionCallback>,
) -> fmi3Instance {
    let _ = (
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    let name = if instanceName.is_null() {
        String::from("(no instance name)")
    } else {
        CStr::from_ptr(instanceName).to_string_lossy().into_owned()
    };
    let _ = name; // FMI 3.0's logMessage has no instance name
    Logger::new(Fmi3Sink::new(logMessage, instanceEnvironment), false).log(
        Status::Error,
        "fmi3InstantiateScheduledExecution: this FMU implements Co-Simulation only",
    );
    std::ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    ffi::free_instance(
        instance,
        Func::FreeInstance.name(),
        |s| check(Func::FreeInstance, s).is_ok(),
        Instance3::invalidate,
    );
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    guarded(instance, Func::EnterInitializationMode, |inst| {
        inst.logger.trace(|| {
            format!("fmi3EnterInitializationMode: tolerance {toleranceDefined}/{tolerance} (unused: fixed-step model), start {startTime}, stop {stopTimeDefined}/{stopTime}")
        });
        let stop = (stopTimeDefined != fmi3False).then_some(stopTime);
        inst.data.set_experiment(startTime, stop)?;
        let d = &mut inst.data;
        d.state = ModelState::InitializationMode;
        d.outputs = None;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    guarded(instance, Func::ExitInitializationMode, |inst| {
        let next = inst.initialized_state();
        if let Some(notice) = inst.data.exit_initialization(next)? {
            inst.logger.info(Category::Info, || {
                format!("fmi3ExitInitializationMode: {notice}")
            });
        }
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    guarded(instance, Func::EnterEventMode, |inst| {
        if !inst.event_mode_used {
            return Err(FmiError::EventModeNotUsed);
        }
        inst.data.state = ModelState::EventMode;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    guarded(instance, Func::Terminate, |inst| {
        inst.data.state = ModelState::Terminated;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    guarded(instance, Func::Reset, |inst| {
        inst.data = InstanceData::new();
        Ok(Status::Ok)
    })
}
