//! fmi2DoStep (and fmi2GetReal) allocate nothing: a counting global allocator
//! around 25 000 steps of the paper's example, called in-process.
// The raw calls of an importer: each keeps the standard's contract (valid
// instance, arrays of the given length), which is what these tests check the
// unit against.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use fmi2_host::{Fmu, in_process};
use fmi2_slave::types::fmi2Status::fmi2OK;
use rocket_guidance_fmu::vr;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicU64, Ordering};

struct Counting;

thread_local! {
    /// Counting on this thread only: the test harness's own threads may
    /// allocate meanwhile (its main thread waiting on a channel does, now and
    /// then, on a loaded machine), which is not the unit's doing.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}
static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

fn counting() -> bool {
    // `try_with`: during thread teardown the slot may be gone.
    COUNTING.try_with(Cell::get).unwrap_or(false)
}

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn do_step_and_get_real_allocate_nothing() {
    let unit = Fmu::from_api(in_process!(rocket_guidance_fmu));
    // Logging off, as in production runs: a debug trace allocates its message.
    let i = unit
        .instantiate(
            "alloc",
            &common::guid(),
            Some(&fmi2_host::file_uri(&common::resources())),
            false,
        )
        .unwrap();
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    let a = i.api();
    let vrs = [vr::ALPHA, vr::BETA, vr::V];
    let mut out = [0.0; 3];
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    for k in 0..25_000 {
        // SAFETY: a live instance, arrays of the right length.
        let (s1, s2) = unsafe {
            (
                (a.fmi2DoStep)(i.c, k as f64 * 1e-3, 1e-3, 1),
                (a.fmi2GetReal)(i.c, vrs.as_ptr(), 3, out.as_mut_ptr()),
            )
        };
        assert!(s1 == fmi2OK && s2 == fmi2OK);
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(
        ALLOCATIONS.load(Ordering::SeqCst),
        0,
        "allocations during 25 000 fmi2DoStep + fmi2GetReal"
    );
    assert!(out[1].is_finite());
    // The counter has teeth: the same step with the solver trace on allocates.
    // SAFETY: a live instance; NULL categories with n = 0 means all.
    unsafe { assert_eq!((a.fmi2SetDebugLogging)(i.c, 1, 0, std::ptr::null()), fmi2OK) };
    COUNTING.with(|c| c.set(true));
    assert_eq!(i.do_step(25.0, 1e-3), fmi2OK);
    COUNTING.with(|c| c.set(false));
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > 0);
}
