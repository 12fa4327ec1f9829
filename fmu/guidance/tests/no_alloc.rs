//! fmi2DoStep (and fmi2GetReal) allocate nothing: a counting global allocator
//! around whole 25-s flights of the paper's example, called in-process,
//! through FMI 2.0 and 3.0, reading `beta_hold` (its look-ahead) and as a
//! closed loop calls the unit (the measured state and the loop on).
// The raw calls of an importer: each keeps the standard's contract (valid
// instance, arrays of the given length), which is what these tests check the
// unit against.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use fmi_export::fmi2::types::fmi2Status::fmi2OK;
use fmi2_import::{Fmu, in_process};
use rocket_guidance_fmu::vr;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::Ordering;

struct Counting;

thread_local! {
    /// Counting on this thread only: the test harness's own threads may
    /// allocate meanwhile (its main thread waiting on a channel does, now and
    /// then, on a loaded machine), which is not the unit's doing.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    /// The allocations counted on this thread (each test counts its own:
    /// the tests run in parallel).
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

/// This thread's count, as the atomic counter's interface.
struct ThreadCount;

impl ThreadCount {
    fn fetch_add(&self, n: u64, _: Ordering) {
        let _ = COUNT.try_with(|c| c.set(c.get() + n));
    }
    fn store(&self, n: u64, _: Ordering) {
        COUNT.with(|c| c.set(n));
    }
    fn load(&self, _: Ordering) -> u64 {
        COUNT.with(Cell::get)
    }
}

static ALLOCATIONS: ThreadCount = ThreadCount;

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
            Some(&fmi2_import::file_uri(&common::resources())),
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

/// The same through the FMI 3.0 functions (called in-process): fmi3DoStep
/// (which takes a checkpoint each step), fmi3GetFloat64 of four outputs
/// (`beta_hold` among them: its look-ahead each step) and
/// fmi3GetInt32/Int64 of the two integer outputs allocate nothing.
#[test]
fn fmi3_do_step_and_gets_allocate_nothing() {
    use fmi_export::ffi::fmi3 as f3;
    use fmi_export::fmi3::types::fmi3Status::fmi3OK;
    use rocket_guidance_fmu::RocketGuidance as G;
    let token = std::ffi::CString::new(rocket_guidance_fmu::INFO.guid()).unwrap();
    let res = std::ffi::CString::new(format!("{}/", common::resources().display())).unwrap();
    let c = unsafe {
        f3::fmi3InstantiateCoSimulation::<G>(
            c"alloc3".as_ptr(),
            token.as_ptr(),
            res.as_ptr(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(
            f3::fmi3EnterInitializationMode::<G>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
        assert_eq!(f3::fmi3ExitInitializationMode::<G>(c), fmi3OK);
    }
    let vrs = [vr::ALPHA, vr::BETA, vr::V, vr::BETA_HOLD];
    let (iterations, stage) = (vr::ITERATIONS, vr::STAGE);
    let mut out = [0.0; 4];
    let (mut n, mut st) = (0i32, 0i64);
    let (mut e, mut t, mut r, mut last) = (false, false, false, 0.0);
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    for k in 0..25_000 {
        // SAFETY: a live instance, arrays and out-arguments of the right size.
        let s = unsafe {
            [
                f3::fmi3DoStep::<G>(
                    c,
                    k as f64 * 1e-3,
                    1e-3,
                    1,
                    &mut e,
                    &mut t,
                    &mut r,
                    &mut last,
                ),
                f3::fmi3GetFloat64::<G>(c, vrs.as_ptr(), 4, out.as_mut_ptr(), 4),
                f3::fmi3GetInt32::<G>(c, &iterations, 1, &mut n, 1),
                f3::fmi3GetInt64::<G>(c, &stage, 1, &mut st, 1),
            ]
        };
        assert!(s.iter().all(|s| *s == fmi3OK), "{s:?}");
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(
        ALLOCATIONS.load(Ordering::SeqCst),
        0,
        "allocations during 25 000 fmi3DoStep + gets"
    );
    assert!(out[1].is_finite() && st == 3 && n >= 1);
    // The counter has teeth here too: with the solver trace on, a step
    // allocates its message.
    unsafe {
        assert_eq!(
            f3::fmi3SetDebugLogging::<G>(c, 1, 0, std::ptr::null()),
            fmi3OK
        )
    };
    COUNTING.with(|c| c.set(true));
    let s = unsafe { f3::fmi3DoStep::<G>(c, 25.0, 1e-3, 1, &mut e, &mut t, &mut r, &mut last) };
    COUNTING.with(|c| c.set(false));
    assert_eq!(s, fmi3OK);
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > 0);
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}

/// `beta_hold`'s look-ahead (read at every point, with its derivatives) and
/// a closed loop's calls (the measured state and the loop on, the four
/// inputs set before each step, 10 ms) allocate nothing over whole flights.
#[test]
fn the_look_ahead_and_the_loop_allocate_nothing() {
    use fmi_export::fmi2::types::fmi2Integer;
    let unit = Fmu::from_api(in_process!(rocket_guidance_fmu));
    for closed in [false, true] {
        let i = unit
            .instantiate(
                "alloc",
                &common::guid(),
                Some(&fmi2_import::file_uri(&common::resources())),
                false,
            )
            .unwrap();
        if closed {
            let modes: [fmi2Integer; 2] = [2, 2];
            assert_eq!(
                i.set_integer(&[vr::STATE_SOURCE, vr::LINE_FEEDBACK], &modes),
                fmi2OK
            );
        }
        assert_eq!(i.initialize(0.0, None), fmi2OK);
        let a = i.api();
        let h = if closed { 1e-2 } else { 1e-3 };
        let reads = [vr::X, vr::V, vr::BETA_HOLD, vr::GAMMA];
        let inputs = [vr::X_IN, vr::V_IN, vr::DEVIATION_IN, vr::GAMMA_IN];
        let (hold, orders) = ([vr::BETA_HOLD; 2], [1, 2]);
        let (mut out, mut rates) = ([0.0; 4], [0.0; 2]);
        ALLOCATIONS.store(0, Ordering::SeqCst);
        COUNTING.with(|c| c.set(true));
        for k in 0..(25.0 / h) as usize {
            // SAFETY: a live instance, arrays of the right length.
            let s = unsafe {
                let g = (a.fmi2GetReal)(i.c, reads.as_ptr(), 4, out.as_mut_ptr());
                let d = (a.fmi2GetRealOutputDerivatives)(
                    i.c,
                    hold.as_ptr(),
                    2,
                    orders.as_ptr(),
                    rates.as_mut_ptr(),
                );
                let set = [out[0], out[1], 1e-3, out[3]];
                let p = (a.fmi2SetReal)(i.c, inputs.as_ptr(), 4, set.as_ptr());
                [g, d, p, (a.fmi2DoStep)(i.c, k as f64 * h, h, 1)]
            };
            assert!(s.iter().all(|s| *s == fmi2OK), "{s:?} at step {k}");
        }
        COUNTING.with(|c| c.set(false));
        assert_eq!(
            ALLOCATIONS.load(Ordering::SeqCst),
            0,
            "allocations over a flight reading beta_hold, closed loop: {closed}"
        );
        assert!(out[2].is_finite() && rates[0].is_finite());
    }
}
