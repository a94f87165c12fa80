//! What an FMU state pointer (fmi2FMUstate, fmi3FMUState) points to, and
//! the memory functions both standards share: get into a new or reused
//! state, look a pointer up, free.
//!
//! Every FMU state belongs to the instance that allocated it
//! ([`OwnedStates`]) and is freed with it at FreeInstance, whether or not
//! the importer freed it. A state may still be restored into, or freed
//! through, another instance of the FMU while its owner lives; once the
//! owner is freed its states are gone, and their pointers are as invalid
//! as a freed instance's.

use std::os::raw::c_void;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use crate::fmi_core::error::FmiError;
use crate::fmi_core::instance::InstanceData;
use crate::model::Vehicle;

/// Magic of an [`FmuState`], distinct from the instances'.
pub const FMU_STATE_MAGIC: u64 = 0x4156_4653_5441_5431; // "AVFSTAT1"

/// What an FMU state pointer points to: a snapshot of the instance data.
/// `repr(C)`, magic first, as the instances: a pointer of the wrong kind
/// (an FMU state passed as an instance or the other way round) has its
/// magic read at offset 0, inside either allocation.
#[repr(C)]
pub struct FmuState {
    magic: u64,
    pub data: InstanceData,
    /// The instance's list this state is in.
    owner: *const OwnedStates,
}

/// FMU states alive in the process, for the tests of their ownership.
static LIVE: AtomicUsize = AtomicUsize::new(0);

/// The number of FMU states allocated and not yet freed, in all instances.
pub fn live_states() -> usize {
    LIVE.load(Ordering::Relaxed)
}

impl FmuState {
    fn new(data: InstanceData, owner: &OwnedStates) -> Box<FmuState> {
        LIVE.fetch_add(1, Ordering::Relaxed);
        Box::new(FmuState {
            magic: FMU_STATE_MAGIC,
            data,
            owner,
        })
    }

    pub fn is_valid(&self) -> bool {
        self.magic == FMU_STATE_MAGIC
    }

    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

impl Drop for FmuState {
    fn drop(&mut self) {
        LIVE.fetch_sub(1, Ordering::Relaxed);
    }
}

/// The FMU states an instance allocated and the importer has not freed.
/// A mutex, as a state may be freed through another instance, which may
/// run in another thread. Every instance of either standard has exactly
/// one, from instantiation to FreeInstance: it also counts the instances.
#[derive(Debug)]
pub struct OwnedStates {
    states: Mutex<Vec<usize>>,
}

/// Instances alive in the process, both standards.
static INSTANCES: AtomicUsize = AtomicUsize::new(0);

impl Default for OwnedStates {
    fn default() -> Self {
        INSTANCES.fetch_add(1, Ordering::Relaxed);
        OwnedStates {
            states: Mutex::default(),
        }
    }
}

impl OwnedStates {
    fn list(&self) -> std::sync::MutexGuard<'_, Vec<usize>> {
        // A panic while the list was held left it intact: use it.
        self.states.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Drop for OwnedStates {
    /// FreeInstance: the states the importer did not free go with it; with
    /// the last instance, the model's caches shared between instances (an
    /// importer that unloads the FMU next would otherwise leave them
    /// allocated behind a library that is gone, once per load).
    fn drop(&mut self) {
        if INSTANCES.fetch_sub(1, Ordering::AcqRel) == 1 {
            Vehicle::clear_shared_caches();
        }
        for addr in self.list().drain(..) {
            let st = addr as *mut FmuState;
            // SAFETY: every address in the list is a live Box<FmuState>
            // allocated by `store` and not yet freed by `free` (which takes
            // it out of the list first).
            unsafe {
                (*st).invalidate();
                drop(Box::from_raw(st));
            }
        }
    }
}

/// The snapshot behind an FMU state pointer (the argument `what`), checked.
///
/// # Safety
/// A non-NULL `s` is what [`store`] allocated, or stale memory whose magic
/// was cleared.
pub unsafe fn lookup<'a>(s: *mut c_void, what: &'static str) -> Result<&'a mut FmuState, FmiError> {
    if s.is_null() {
        return Err(FmiError::Null(what));
    }
    let st = &mut *(s as *mut FmuState);
    if st.is_valid() {
        Ok(st)
    } else {
        Err(FmiError::ForeignFmuState)
    }
}

/// Stores `data` in `*out`: reuses the state it points to, if any (the
/// standards' contract for a non-NULL state pointer), else allocates one
/// owned by `owner`.
///
/// # Safety
/// `out` is NULL or writable; `*out` as in [`lookup`]; `owner` lives in the
/// instance, at a fixed address until it is freed.
pub unsafe fn store(
    out: *mut *mut c_void,
    data: InstanceData,
    what: &'static str,
    owner: &OwnedStates,
) -> Result<(), FmiError> {
    if out.is_null() {
        return Err(FmiError::Null(what));
    }
    if (*out).is_null() {
        let st = Box::into_raw(FmuState::new(data, owner));
        owner.list().push(st as usize);
        *out = st as *mut c_void;
    } else {
        lookup(*out, what)?.data = data;
    }
    Ok(())
}

/// Frees the state `*s` points to and sets `*s` to NULL; a NULL `*s` is
/// ignored (the standards say so).
///
/// # Safety
/// As [`store`].
pub unsafe fn free(s: *mut *mut c_void, what: &'static str) -> Result<(), FmiError> {
    if s.is_null() {
        return Err(FmiError::Null(what));
    }
    if (*s).is_null() {
        return Ok(());
    }
    let st = lookup(*s, what)?;
    let addr = st as *mut FmuState as usize;
    // SAFETY: a valid state's owner is alive (it frees its states first).
    (*st.owner).list().retain(|a| *a != addr);
    st.invalidate();
    drop(Box::from_raw(st as *mut FmuState));
    *s = std::ptr::null_mut();
    Ok(())
}
