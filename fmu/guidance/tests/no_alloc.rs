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

/// An FMI 2.0 instance of the unit called in-process, on the bundled
/// tables; logging off, as in production runs (a debug trace allocates its
/// message).
fn instance() -> fmi2_import::Instance {
    Fmu::from_api(in_process!(rocket_guidance_fmu))
        .instantiate(
            "alloc",
            &common::guid(),
            Some(&fmi2_import::file_uri(&common::resources())),
            false,
        )
        .unwrap()
}

#[test]
fn do_step_and_get_real_allocate_nothing() {
    let i = instance();
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    let a = i.api();
    let vrs = [vr::ALPHA, vr::BETA, vr::V];
    let mut out = [0.0; 3];
    begin();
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
    assert_eq!(
        end(),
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
    begin();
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
    assert_eq!(end(), 0, "allocations during 25 000 fmi3DoStep + gets");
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

/// `beta_hold`'s look-ahead (read at every point, with its derivatives)
/// allocates nothing over a whole flight at 1 ms.
#[test]
fn the_look_ahead_allocates_nothing() {
    fly_reading_beta_hold(false);
}

/// Nor do a closed loop's calls (the measured state and the loop on, the
/// four inputs set before each step, 10 ms).
#[test]
fn the_closed_loop_allocates_nothing() {
    fly_reading_beta_hold(true);
}

fn fly_reading_beta_hold(closed: bool) {
    use fmi_export::fmi2::types::fmi2Integer;
    let i = instance();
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
    begin();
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
    assert_eq!(
        end(),
        0,
        "allocations over a flight reading beta_hold, closed loop: {closed}"
    );
    assert!(out[2].is_finite() && rates[0].is_finite());
}

/// The counted region of each test above: [`begin`] to [`end`].
const FLIGHTS: [&str; 4] = [
    "do_step_and_get_real_allocate_nothing",
    "fmi3_do_step_and_gets_allocate_nothing",
    "the_look_ahead_allocates_nothing",
    "the_closed_loop_allocates_nothing",
];

/// No step makes a system call: each test above runs again in a child
/// process whose test thread, from [`begin`] to [`end`], may make none but
/// `exit_group` (a seccomp filter that kills the process at any other);
/// [`end`] reports and exits there. A failing assertion in a child shows as
/// SIGSYS too (its panic writes): run the test alone to see it.
#[cfg(target_os = "linux")]
#[test]
fn no_step_makes_a_system_call() {
    use std::os::unix::process::ExitStatusExt;
    for test in FLIGHTS {
        let out = syscalls::child(test, "forbid");
        assert_eq!(
            out.status.code(),
            Some(syscalls::FLOWN),
            "{test}: {:?} (signal {:?}; {} = SIGSYS, a system call in a step)\n{}\n{}",
            out.status,
            out.status.signal(),
            libc::SIGSYS,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // The filter has teeth: one system call where the steps are (getppid,
    // which touches nothing) kills the child.
    let out = syscalls::child(FLIGHTS[0], "probe");
    assert_eq!(out.status.signal(), Some(libc::SIGSYS), "{:?}", out.status);
}

/// Starts counting this thread's allocations; in a child run of
/// [`no_step_makes_a_system_call`], forbids the thread's system calls.
fn begin() {
    #[cfg(target_os = "linux")]
    let child = syscalls::mode();
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    #[cfg(target_os = "linux")]
    if let Some(probe) = child {
        syscalls::forbid(probe);
    }
}

/// Stops counting: the allocations since [`begin`]. In a child run, reports
/// and exits here (the thread may make no other system call).
fn end() -> u64 {
    COUNTING.with(|c| c.set(false));
    let n = ALLOCATIONS.load(Ordering::SeqCst);
    #[cfg(target_os = "linux")]
    syscalls::exit_if_forbidden(n);
    n
}

/// The seccomp filter of [`no_step_makes_a_system_call`]'s children.
#[cfg(target_os = "linux")]
mod syscalls {
    use std::cell::Cell;
    use std::process::{Command, Output};

    /// The child's mode: `forbid` (the flight under the filter) or `probe`
    /// (the same, with one system call after the filter).
    const CHILD: &str = "RG_NO_SYSCALL_CHILD";
    /// A child's exit code when its flight ran under the filter to
    /// [`super::end`] with no allocation (3: with some); not 0, which a
    /// child that never got there would give.
    pub const FLOWN: i32 = 77;

    thread_local! {
        static FORBIDDEN: Cell<bool> = const { Cell::new(false) };
    }

    /// This test binary running one test in a child process.
    pub fn child(test: &str, mode: &str) -> Output {
        Command::new(std::env::current_exe().unwrap())
            .args([test, "--exact", "--nocapture", "--test-threads=1"])
            .env(CHILD, mode)
            .output()
            .unwrap()
    }

    /// `Some(probe)` in a child run.
    pub fn mode() -> Option<bool> {
        std::env::var(CHILD).ok().map(|m| m == "probe")
    }

    /// From here on, any system call of this thread but `exit_group` kills
    /// the process (SIGSYS); with `probe`, makes one.
    pub fn forbid(probe: bool) {
        #[cfg(target_arch = "x86_64")]
        const ARCH: u32 = 0xC000_003E; // AUDIT_ARCH_X86_64
        #[cfg(target_arch = "aarch64")]
        const ARCH: u32 = 0xC000_00B7; // AUDIT_ARCH_AARCH64
        // struct seccomp_data: the call's number at 0, the ABI at 4.
        let (ld, jeq, ret) = (
            (libc::BPF_LD | libc::BPF_W | libc::BPF_ABS) as u16,
            (libc::BPF_JMP | libc::BPF_JEQ | libc::BPF_K) as u16,
            (libc::BPF_RET | libc::BPF_K) as u16,
        );
        let f = |code, jt, jf, k| libc::sock_filter { code, jt, jf, k };
        let filter = [
            f(ld, 0, 0, 4),
            f(jeq, 1, 0, ARCH),
            f(ret, 0, 0, libc::SECCOMP_RET_KILL_PROCESS),
            f(ld, 0, 0, 0),
            f(jeq, 1, 0, libc::SYS_exit_group as u32),
            f(ret, 0, 0, libc::SECCOMP_RET_KILL_PROCESS),
            f(ret, 0, 0, libc::SECCOMP_RET_ALLOW),
        ];
        let prog = libc::sock_fprog {
            len: filter.len() as u16,
            filter: filter.as_ptr().cast_mut(),
        };
        // SAFETY: prctl with its documented arguments; the filter outlives
        // the call (the kernel copies it).
        unsafe {
            assert_eq!(libc::prctl(libc::PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0), 0);
            assert_eq!(
                libc::prctl(
                    libc::PR_SET_SECCOMP,
                    libc::SECCOMP_MODE_FILTER,
                    &raw const prog
                ),
                0,
                "seccomp filter refused"
            );
        }
        FORBIDDEN.with(|c| c.set(true));
        if probe {
            // SAFETY: no arguments, no memory.
            unsafe { libc::getppid() };
        }
    }

    /// In a child run, the exit, its code the report ([`FLOWN`]): the one
    /// system call allowed.
    pub fn exit_if_forbidden(allocations: u64) {
        if FORBIDDEN.with(Cell::get) {
            // SAFETY: exit_group, ending the process here.
            unsafe { libc::_exit(if allocations == 0 { FLOWN } else { 3 }) };
        }
    }
}
