//! The FMU state functions: get, set, free, serialize.

#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::*;

/// A snapshot of an FMI 2.0 instance in a state FMI 3.0 does not have.
fn restorable(d: &InstanceData) -> Result<(), FmiError> {
    if d.state == ModelState::StepCanceled {
        return Err(FmiError::NotRestorable(
            "is in StepCanceled, which FMI 3.0 does not have",
        ));
    }
    Ok(())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    guarded(instance, Func::GetFMUState, |inst| {
        fmu_state::store(
            FMUState,
            inst.data.clone(),
            "FMUState pointer",
            &inst.states,
        )?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    guarded(instance, Func::SetFMUState, |inst| {
        let data = fmu_state::lookup(FMUState, "FMUState")?.data.clone();
        restorable(&data)?;
        if data.state == ModelState::EventMode && !inst.event_mode_used {
            return Err(FmiError::NotRestorable(
                "is in Event Mode, this instance does not use it (eventModeUsed = false)",
            ));
        }
        inst.data = data;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    guarded(instance, Func::FreeFMUState, |_| {
        fmu_state::free(FMUState, "FMUState pointer")?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    guarded(instance, Func::SerializedFMUStateSize, |_| {
        let st = fmu_state::lookup(FMUState, "FMUState")?;
        put(size, serialization::serialized_len(&st.data), "size")?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    guarded(instance, Func::SerializeFMUState, |_| {
        let st = fmu_state::lookup(FMUState, "FMUState")?;
        let bytes = serialization::serialize(&st.data);
        if size < bytes.len() {
            return Err(FmiError::StateBufferTooSmall {
                size,
                needed: bytes.len(),
                size_function: "fmi3SerializedFMUStateSize",
            });
        }
        let out = slice_mut(serializedState, bytes.len()).ok_or_else(|| null("serializedState"))?;
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    guarded(instance, Func::DeserializeFMUState, |inst| {
        let bytes = slice(serializedState, size).ok_or_else(|| null("serializedState"))?;
        let data = serialization::deserialize_fmi3(bytes, inst.data.vehicle.as_ref())?;
        fmu_state::store(FMUState, data, "FMUState pointer", &inst.states)?;
        Ok(Status::Ok)
    })
}
