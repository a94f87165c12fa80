//! The FMU state functions: get, set, free, serialize.

#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::*;

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, Func::GetFMUstate, |inst| {
        fmu_state::store(
            FMUstate,
            inst.data.clone(),
            "FMUstate pointer",
            &inst.states,
        )?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guarded(c, Func::SetFMUstate, |inst| {
        inst.data = fmu_state::lookup(FMUstate, "FMUstate")?.data.clone();
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, Func::FreeFMUstate, |_| {
        fmu_state::free(FMUstate, "FMUstate pointer")?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded(c, Func::SerializedFMUstateSize, |_| {
        let st = fmu_state::lookup(FMUstate, "FMUstate")?;
        if size.is_null() {
            return Err(null("size"));
        }
        *size = serialization::serialized_len(&st.data);
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded(c, Func::SerializeFMUstate, |_| {
        let st = fmu_state::lookup(FMUstate, "FMUstate")?;
        let bytes = serialization::serialize(&st.data);
        if size < bytes.len() {
            return Err(FmiError::StateBufferTooSmall {
                size,
                needed: bytes.len(),
                size_function: "fmi2SerializedFMUstateSize",
            });
        }
        let out = slice_mut(serializedState as *mut u8, bytes.len())
            .ok_or_else(|| null("serializedState"))?;
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, Func::DeSerializeFMUstate, |inst| {
        let bytes =
            slice(serializedState as *const u8, size).ok_or_else(|| null("serializedState"))?;
        let data = serialization::deserialize(bytes, inst.data.vehicle.as_ref())?;
        fmu_state::store(FMUstate, data, "FMUstate pointer", &inst.states)?;
        Ok(Status::Ok)
    })
}
