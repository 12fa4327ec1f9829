//! The FMI 3.0 misuse matrix: every one of the 75 functions that takes an
//! instance, in every state an importer can bring an instance to
//! (instantiated, configurationMode, initializationMode, stepMode,
//! terminated, error), with the argument faults a tool can make: all
//! arguments zero (NULL arrays with counts of 0, NULL out-pointers), and NULL
//! arrays with counts of 1. The calls go to the layer's functions in-process,
//! generated from the one prototype list (`fmi3_functions!`).
//!
//! Each call must: never answer `fmi3Fatal` (no panic escapes, none is
//! caught), answer `fmi3Error` with a logged reason where the state table
//! refuses the function or an argument is NULL with a count, and leave the
//! instance usable: afterwards it is reset and flies 20 ms to a clean
//! instance's bits.
// The raw calls of an importer, with the arguments each case names.
#![allow(clippy::undocumented_unsafe_blocks)]

use fmi_export::fmi3::state::{MachineState, allowed};
use fmi_export::fmi3::types::*;
use rocket_guidance_fmu::RocketGuidance;
use std::ffi::{CStr, c_char, c_void};
use std::sync::Mutex;

/// The log of the instance under test (one test at a time touches it: [`serial`]).
static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    _: *mut c_void,
    status: fmi3Status,
    _: fmi3String,
    message: fmi3String,
) {
    let m = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push((status as i32, m));
}

/// How a case fills each argument.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Fault {
    /// Every argument zero: NULL pointers, counts 0, numbers 0.
    Zero,
    /// NULL pointers with counts of 1.
    NullWithCount,
}

/// An argument value for a case: the instance for `c`, else by type.
trait Make {
    fn make(name: &str, inst: fmi3Instance, fault: Fault) -> Self;
}

impl<T> Make for *mut T {
    fn make(name: &str, inst: fmi3Instance, _: Fault) -> Self {
        if name == "c" {
            inst as *mut T
        } else {
            std::ptr::null_mut()
        }
    }
}

impl<T> Make for *const T {
    fn make(_: &str, _: fmi3Instance, _: Fault) -> Self {
        std::ptr::null()
    }
}

impl Make for usize {
    fn make(_: &str, _: fmi3Instance, fault: Fault) -> Self {
        (fault == Fault::NullWithCount) as usize
    }
}

macro_rules! zero {
    ($($t:ty),*) => {
        $(impl Make for $t {
            fn make(_: &str, _: fmi3Instance, _: Fault) -> Self {
                Default::default()
            }
        })*
    };
}
zero!(f64, u8, u32, i32, bool);

impl<F> Make for Option<F> {
    fn make(_: &str, _: fmi3Instance, _: Fault) -> Self {
        None
    }
}

/// The status a function returned, if it returns one.
trait Outcome {
    fn status(self) -> Option<fmi3Status>;
}

impl Outcome for fmi3Status {
    fn status(self) -> Option<fmi3Status> {
        Some(self)
    }
}

impl Outcome for () {
    fn status(self) -> Option<fmi3Status> {
        None
    }
}

impl Outcome for *const c_char {
    fn status(self) -> Option<fmi3Status> {
        None
    }
}

impl Outcome for *mut c_void {
    fn status(self) -> Option<fmi3Status> {
        None
    }
}

/// The functions without an instance, and fmi3FreeInstance (its case is the
/// end of every case).
const NOT_CALLED: [&str; 5] = [
    "fmi3GetVersion",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
];

macro_rules! cases {
    ([] $($name:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        /// Every function with its caller: (name, call(instance, fault)).
        fn functions() -> Vec<(&'static str, Box<dyn Fn(fmi3Instance, Fault) -> Option<fmi3Status>>)> {
            vec![$(
                (
                    stringify!($name),
                    Box::new(|_inst: fmi3Instance, _fault: Fault| -> Option<fmi3Status> {
                        if NOT_CALLED.contains(&stringify!($name)) {
                            return None;
                        }
                        let r: $ret = unsafe {
                            fmi_export::ffi::fmi3::$name::<RocketGuidance>(
                                $(<$ty as Make>::make(stringify!($arg), _inst, _fault)),*
                            )
                        };
                        r.status()
                    }),
                ),
            )*]
        }
    };
}
fmi_export::fmi3_functions!(cases);

fn token() -> std::ffi::CString {
    std::ffi::CString::new(rocket_guidance_fmu::INFO.guid()).unwrap()
}

/// The bundled tables in a resources folder, written once per process (the
/// tests run in threads: a table rewritten while another test's unit reads
/// it would be read truncated).
fn resources() -> std::ffi::CString {
    static DIR: std::sync::OnceLock<std::ffi::CString> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("rg-misuse3-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        for (n, t) in rocket_guidance_fmu::bundled_tables() {
            std::fs::write(d.join(n), t).unwrap();
        }
        std::ffi::CString::new(format!("{}/", d.display())).unwrap()
    })
    .clone()
}

/// One test at a time: they share [`LOG`].
fn serial() -> std::sync::MutexGuard<'static, ()> {
    static SERIAL: Mutex<()> = Mutex::new(());
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

fn instantiate() -> fmi3Instance {
    let (t, r) = (token(), resources());
    let c = unsafe {
        fmi_export::ffi::fmi3::fmi3InstantiateCoSimulation::<RocketGuidance>(
            c"misuse".as_ptr(),
            t.as_ptr(),
            r.as_ptr(),
            0,
            1,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(logger),
            None,
        )
    };
    assert!(!c.is_null());
    c
}

fn enter_init(c: fmi3Instance) -> fmi3Status {
    unsafe {
        fmi_export::ffi::fmi3::fmi3EnterInitializationMode::<RocketGuidance>(
            c, 0, 0.0, 0.0, 1, 10.0,
        )
    }
}

fn exit_init(c: fmi3Instance) -> fmi3Status {
    unsafe { fmi_export::ffi::fmi3::fmi3ExitInitializationMode::<RocketGuidance>(c) }
}

/// A fresh instance brought to `state`.
fn in_state(state: MachineState) -> fmi3Instance {
    use fmi3Status::fmi3OK as OK;
    let c = instantiate();
    let f = fmi_export::ffi::fmi3::fmi3EnterConfigurationMode::<RocketGuidance>;
    match state {
        MachineState::Instantiated => {}
        MachineState::ConfigurationMode => assert_eq!(unsafe { f(c) }, OK),
        MachineState::InitializationMode => assert_eq!(enter_init(c), OK),
        MachineState::StepMode => {
            assert_eq!(enter_init(c), OK);
            assert_eq!(exit_init(c), OK);
        }
        MachineState::Terminated => {
            assert_eq!(enter_init(c), OK);
            assert_eq!(exit_init(c), OK);
            assert_eq!(
                unsafe { fmi_export::ffi::fmi3::fmi3Terminate::<RocketGuidance>(c) },
                OK
            );
        }
        MachineState::Error => {
            let vr = rocket_guidance_fmu::vr::AERO_TABLE;
            let bad = c"no-such-table.csv".as_ptr();
            assert_eq!(
                unsafe {
                    fmi_export::ffi::fmi3::fmi3SetString::<RocketGuidance>(c, &vr, 1, &bad, 1)
                },
                OK
            );
            assert_eq!(enter_init(c), OK);
            assert_ne!(exit_init(c), OK);
        }
        s => unreachable!("{s:?}"),
    }
    c
}

/// Reset, initialize, fly 20 ms; beta at the end.
fn fly(c: fmi3Instance) -> f64 {
    use fmi3Status::fmi3OK as OK;
    unsafe {
        assert_eq!(fmi_export::ffi::fmi3::fmi3Reset::<RocketGuidance>(c), OK);
        assert_eq!(enter_init(c), OK);
        assert_eq!(exit_init(c), OK);
        let (mut e, mut t, mut r, mut last) = (false, false, false, 0.0);
        for k in 0..20 {
            let s = fmi_export::ffi::fmi3::fmi3DoStep::<RocketGuidance>(
                c,
                k as f64 * 1e-3,
                1e-3,
                1,
                &mut e,
                &mut t,
                &mut r,
                &mut last,
            );
            assert_eq!(s, OK);
        }
        let vr = rocket_guidance_fmu::vr::BETA;
        let mut beta = f64::NAN;
        assert_eq!(
            fmi_export::ffi::fmi3::fmi3GetFloat64::<RocketGuidance>(c, &vr, 1, &mut beta, 1),
            OK
        );
        beta
    }
}

#[test]
fn every_function_in_every_state_with_every_fault() {
    let _serial = serial();
    let states = [
        MachineState::Instantiated,
        MachineState::ConfigurationMode,
        MachineState::InitializationMode,
        MachineState::StepMode,
        MachineState::Terminated,
        MachineState::Error,
    ];
    let clean = {
        let c = instantiate();
        let b = fly(c);
        unsafe { fmi_export::ffi::fmi3::fmi3FreeInstance::<RocketGuidance>(c) };
        b
    };
    let functions = functions();
    assert_eq!(functions.len(), 75);
    let mut calls = 0;
    for (name, call) in &functions {
        if NOT_CALLED.contains(name) {
            continue;
        }
        for state in states {
            for fault in [Fault::Zero, Fault::NullWithCount] {
                let c = in_state(state);
                LOG.lock().unwrap().clear();
                let status = call(c, fault).expect("a status");
                calls += 1;
                let what = format!("{name} in {} with {fault:?}", state.name());
                assert_ne!(status, fmi3Status::fmi3Fatal, "{what}");
                let log = LOG.lock().unwrap().clone();
                if status == fmi3Status::fmi3Error {
                    assert!(
                        log.iter().any(|(s, m)| *s == 3 && m.starts_with(name)),
                        "{what}: refused without a reason naming the function: {log:?}"
                    );
                }
                if !allowed(name, state) {
                    assert_eq!(status, fmi3Status::fmi3Error, "{what}");
                    let m = &log.last().unwrap().1;
                    let states = fmi_export::fmi3::state::allowed_states(name).join(", ");
                    let refused = format!(
                        "not allowed in state {} (allowed in: {states})",
                        state.name()
                    );
                    let reason = format!(
                        "not provided ({})",
                        fmi_export::fmi3::state::not_provided(name)
                    );
                    assert!(
                        m.contains(&refused) || (states.is_empty() && m.contains(&reason)),
                        "{what}: {m}"
                    );
                }
                if fault == Fault::NullWithCount && allowed(name, state) {
                    // A count of 1 with NULL arrays is never a valid call
                    // of a function that takes arrays.
                    let takes_arrays = ["Get", "Set", "Serialize", "Deserialize", "Output"]
                        .iter()
                        .any(|p| name.starts_with(&format!("fmi3{p}")))
                        && !name.ends_with("FMUState")
                        && !name.contains("SerializedFMUStateSize");
                    if takes_arrays {
                        assert_eq!(status, fmi3Status::fmi3Error, "{what}");
                    }
                }
                assert_eq!(
                    fly(c),
                    clean,
                    "{what}: the instance left the clean trajectory"
                );
                unsafe { fmi_export::ffi::fmi3::fmi3FreeInstance::<RocketGuidance>(c) };
            }
        }
    }
    assert_eq!(calls, 70 * 6 * 2);
}

/// A handle of another kind or of the other version is refused, not read
/// as one of this version's boxes: a 3.0 instance given as its own state,
/// a 2.0 state given to fmi3SetFMUState, a 2.0 instance given to a 3.0
/// function (the boxes' cookies differ by kind and by version). The 3.0
/// instance stays usable.
#[test]
fn handles_of_another_kind_or_version_are_refused() {
    let _serial = serial();
    use fmi_export::ffi::{fmi2 as f2, fmi3 as f3};
    use fmi_export::fmi2::types::{FMI2_COSIMULATION, fmi2CallbackFunctions, fmi2Status};
    let c3 = instantiate();
    LOG.lock().unwrap().clear();
    assert_eq!(
        unsafe { f3::fmi3SetFMUState::<RocketGuidance>(c3, c3) },
        fmi3Status::fmi3Error
    );
    assert!(
        LOG.lock()
            .unwrap()
            .iter()
            .any(|(_, m)| m.contains("not a state of this unit")),
        "{:?}",
        LOG.lock().unwrap()
    );
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = token();
    let c2 = unsafe {
        f2::fmi2Instantiate::<RocketGuidance>(
            c"two".as_ptr(),
            FMI2_COSIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        )
    };
    assert!(!c2.is_null());
    let mut s2 = std::ptr::null_mut();
    assert_eq!(
        unsafe { f2::fmi2GetFMUstate::<RocketGuidance>(c2, &mut s2) },
        fmi2Status::fmi2OK
    );
    LOG.lock().unwrap().clear();
    assert_eq!(
        unsafe { f3::fmi3SetFMUState::<RocketGuidance>(c3, s2) },
        fmi3Status::fmi3Error
    );
    assert!(
        LOG.lock()
            .unwrap()
            .iter()
            .any(|(_, m)| m.contains("not a state of this unit"))
    );
    assert_eq!(
        unsafe { f3::fmi3Reset::<RocketGuidance>(c2) },
        fmi3Status::fmi3Error
    );
    assert_eq!(
        unsafe { f3::fmi3Reset::<RocketGuidance>(c3) },
        fmi3Status::fmi3OK
    );
    assert_eq!(
        unsafe { f2::fmi2FreeFMUstate::<RocketGuidance>(c2, &mut s2) },
        fmi2Status::fmi2OK
    );
    unsafe {
        f2::fmi2FreeInstance::<RocketGuidance>(c2);
        f3::fmi3FreeInstance::<RocketGuidance>(c3);
    }
}

/// A pointer to memory that is no box of this unit (every word 0, 1 or all
/// ones: what a stale or foreign pointer may hold) is refused as an instance
/// and as a state, in both versions, by its cookie alone.
#[test]
fn foreign_memory_is_refused_as_an_instance_and_as_a_state() {
    let _serial = serial();
    use fmi_export::ffi::{fmi2 as f2, fmi3 as f3};
    use fmi_export::fmi2::types::fmi2Status;
    let c3 = instantiate();
    for fill in [0u64, 1, u64::MAX] {
        let mut block = vec![fill; 8192];
        let p = block.as_mut_ptr() as *mut c_void;
        assert_eq!(
            unsafe { f3::fmi3Reset::<RocketGuidance>(p) },
            fmi3Status::fmi3Error
        );
        assert_eq!(
            unsafe { f2::fmi2Reset::<RocketGuidance>(p) },
            fmi2Status::fmi2Error
        );
        assert_eq!(
            unsafe { f3::fmi3SetFMUState::<RocketGuidance>(c3, p) },
            fmi3Status::fmi3Error
        );
        assert!(block.iter().all(|w| *w == fill), "nothing written");
    }
    assert_eq!(
        unsafe { f3::fmi3Reset::<RocketGuidance>(c3) },
        fmi3Status::fmi3OK
    );
    unsafe { f3::fmi3FreeInstance::<RocketGuidance>(c3) };
}
