//! FMU states are owned by their instance (issue 26): an importer that
//! takes a state and frees the instance without freeing the state leaks
//! nothing. 10^5 cycles of instantiate, initialize, GetFMUstate,
//! FreeInstance per standard leave the resident set flat.
//!
//! One test in its own binary: the resident set is the process's, and
//! another test running beside it would move it (as it would the count of
//! instances, with whose last one the shared peak-slip tables are freed).
//!
//! The bound: a state holds the model's dynamic state and the instance's
//! values (the parameters and what they derive are shared with the
//! instance), `size_of::<FmuState>()` bytes in one allocation, 2.9 KiB
//! (13.4 KiB when the audit measured 30 000 leaked cycles: +401 MB).
//! 10^5 leaked states would add about 220 MiB; a leak of 134 bytes a cycle
//! adds 13 MiB. The allowance of 8 MiB over the resident set after 2 000
//! warm-up cycles (allocator pools, lazily mapped pages) is below both, and
//! above the few pages the allocator's own bookkeeping may move by.

mod fmi_common;
use fmi_common::*;

use armoured_vehicle::fmi3::api as f3;
use armoured_vehicle::model::tyre::fast::peak_slip_cache_len;
use std::ptr::null_mut;

const CYCLES: usize = 100_000;
const WARM_UP: usize = 2_000;
const ALLOWANCE_B: usize = 8 << 20;

fn resident_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: usize = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY: sysconf has no preconditions.
    pages * unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as usize
}

/// Runs `cycle` CYCLES times; fails as soon as the resident set has grown
/// past the allowance (so that a leak stops early, at about 100 MB).
fn stays_flat(api: &str, mut cycle: impl FnMut()) {
    let mut base = 0;
    for k in 0..CYCLES {
        if k == WARM_UP {
            base = resident_bytes();
        }
        cycle();
        if k > WARM_UP && k % 5_000 == 0 {
            let grown = resident_bytes().saturating_sub(base);
            assert!(
                grown <= ALLOWANCE_B,
                "{api}: +{} KiB after {} cycles ({} B a cycle)",
                grown >> 10,
                k - WARM_UP,
                grown / (k - WARM_UP)
            );
        }
    }
    let grown = resident_bytes().saturating_sub(base);
    println!(
        "{api}: resident set +{} KiB over {} cycles",
        grown >> 10,
        CYCLES - WARM_UP
    );
    assert!(grown <= ALLOWANCE_B, "{api}: +{grown} B");
}

#[test]
fn states_left_to_free_instance_leak_nothing_in_either_api() {
    let state_b = std::mem::size_of::<armoured_vehicle::fmi_core::fmu_state::FmuState>();
    println!("one FMU state: {state_b} B");
    // One leaked state a cycle must be far above the allowance.
    assert!((CYCLES - WARM_UP) * state_b > 10 * ALLOWANCE_B);
    stays_flat("FMI 2.0", || {
        let f = Fmu::initialized();
        let mut s = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
        assert!(!s.is_null());
        drop(f); // fmi2FreeInstance, the state never freed
    });
    stays_flat("FMI 3.0", || {
        let f = fmi_common::fmi3::Fmu3::new(false, false);
        f.init_at(0.0, None);
        let mut s = null_mut();
        assert_eq!(unsafe { f3::fmi3GetFMUState(f.c, &mut s) }, 0);
        assert!(!s.is_null());
        drop(f); // fmi3FreeInstance
    });
    // The tables the instances shared go with the last of them: an
    // importer that unloads the FMU next leaves nothing allocated.
    let f = Fmu::initialized();
    assert!(peak_slip_cache_len() >= 1);
    drop(f);
    assert_eq!(peak_slip_cache_len(), 0);
}
