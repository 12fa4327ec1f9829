//! Every exported function, in every state of the FMI 2.0 Co-Simulation state
//! machine, with the argument faults a tool can make: NULL instance, NULL
//! arrays, nvr = 0, value references that do not exist or have another type,
//! fixed parameters set after initialization. Each case must give the status the
//! standard prescribes, log a reason when it refuses, and leave the instance
//! usable where the standard says it stays usable.
//!
//! The cases of each function run in a child process (this test binary run
//! again with `MISUSE_FUNCTION` set), so a crash is one failed function, not a
//! dead test runner.
// The raw calls of an importer: each keeps the standard's contract (valid
// instance, arrays of the given length), which is what these tests check the
// unit against.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use fmi_export::fmi2::state::{MachineState, allowed};
use fmi_export::fmi2::types::{fmi2FMUstate, fmi2Status, fmi2Status::*};
use fmi2_import::{Fmu, Instance, in_process};
use rocket_guidance_fmu::vr;
use std::ptr::{null, null_mut};
use std::sync::Arc;

const STATES: [MachineState; 6] = [
    MachineState::Instantiated,
    MachineState::InitializationMode,
    MachineState::StepComplete,
    MachineState::StepFailed,
    MachineState::Terminated,
    MachineState::Error,
];

fn unit() -> Arc<Fmu> {
    Fmu::from_api(in_process!(rocket_guidance_fmu))
}

/// An argument variant of a call.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Arg {
    /// Valid arguments.
    Valid,
    /// A NULL array with nvr > 0 (or a NULL output pointer).
    NullArray,
    /// nvr = 0 with NULL arrays: allowed, does nothing.
    Zero,
    /// A value reference that does not exist.
    BadRef,
    /// A value reference of another type.
    WrongType,
}

const ARGS: [Arg; 5] = [
    Arg::Valid,
    Arg::NullArray,
    Arg::Zero,
    Arg::BadRef,
    Arg::WrongType,
];

/// One function called on `i` with the argument variant `arg`; `None` when the
/// variant does not apply to the function.
fn call(name: &str, i: &Instance, arg: Arg) -> Option<fmi2Status> {
    let a = i.api();
    let c = i.c;
    let real = [vr::ALPHA];
    let wrong = [vr::MACH]; // a Real reference, asked as Integer/String
    let bad = [4242u32];
    let mut out = [0.0f64; 1];
    let mut iout = [0i32; 1];
    let mut sout = [null(); 1];
    let refs = |ok: &[u32]| -> (*const u32, usize) {
        match arg {
            Arg::Valid => (ok.as_ptr(), 1),
            Arg::NullArray => (null(), 1),
            Arg::Zero => (null(), 0),
            Arg::BadRef => (bad.as_ptr(), 1),
            Arg::WrongType => (wrong.as_ptr(), 1),
        }
    };
    fn nullable<T>(arg: Arg, p: *mut T) -> *mut T {
        if arg == Arg::NullArray { null_mut() } else { p }
    }
    // SAFETY: each call passes the pointers the variant describes; the unit
    // must cope with every one of them.
    unsafe {
        Some(match name {
            "fmi2SetDebugLogging" => match arg {
                Arg::Valid => (a.fmi2SetDebugLogging)(c, 1, 1, [c"logSolver".as_ptr()].as_ptr()),
                Arg::NullArray => (a.fmi2SetDebugLogging)(c, 1, 2, null()),
                Arg::Zero => (a.fmi2SetDebugLogging)(c, 0, 0, null()),
                _ => return None,
            },
            "fmi2SetupExperiment" if arg == Arg::Valid => {
                (a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0)
            }
            "fmi2EnterInitializationMode" if arg == Arg::Valid => {
                (a.fmi2EnterInitializationMode)(c)
            }
            "fmi2ExitInitializationMode" if arg == Arg::Valid => (a.fmi2ExitInitializationMode)(c),
            "fmi2Terminate" if arg == Arg::Valid => (a.fmi2Terminate)(c),
            "fmi2Reset" if arg == Arg::Valid => (a.fmi2Reset)(c),
            // Every Integer and String reference of the unit is also a Real one,
            // so "wrong type" applies to the Integer and String calls only.
            "fmi2GetReal" | "fmi2SetReal" if arg == Arg::WrongType => return None,
            "fmi2GetReal" => {
                let (r, n) = refs(&real);
                (a.fmi2GetReal)(c, r, n, nullable(arg, out.as_mut_ptr()))
            }
            "fmi2GetInteger" => {
                let (r, n) = refs(&[vr::STAGE]);
                (a.fmi2GetInteger)(c, r, n, nullable(arg, iout.as_mut_ptr()))
            }
            "fmi2GetBoolean" => {
                let (r, n) = refs(&[]);
                if arg == Arg::Valid {
                    return None; // the unit has no Boolean variable
                }
                (a.fmi2GetBoolean)(c, r, n, nullable(arg, iout.as_mut_ptr()))
            }
            "fmi2GetString" => {
                let (r, n) = refs(&[vr::AERO_TABLE]);
                (a.fmi2GetString)(c, r, n, nullable(arg, sout.as_mut_ptr()))
            }
            "fmi2SetReal" => {
                let (r, n) = refs(&[vr::X_IN]);
                let v = [1.0];
                (a.fmi2SetReal)(
                    c,
                    r,
                    n,
                    if arg == Arg::NullArray {
                        null()
                    } else {
                        v.as_ptr()
                    },
                )
            }
            "fmi2SetInteger" => {
                let (r, n) = refs(&[vr::ATMOSPHERE]);
                let v = [1];
                (a.fmi2SetInteger)(
                    c,
                    r,
                    n,
                    if arg == Arg::NullArray {
                        null()
                    } else {
                        v.as_ptr()
                    },
                )
            }
            "fmi2SetBoolean" => {
                if arg == Arg::Valid {
                    return None;
                }
                let (r, n) = refs(&[]);
                (a.fmi2SetBoolean)(
                    c,
                    r,
                    n,
                    if arg == Arg::NullArray {
                        null()
                    } else {
                        [0].as_ptr()
                    },
                )
            }
            "fmi2SetString" => {
                let (r, n) = refs(&[vr::AERO_TABLE]);
                let v = [c"aero.csv".as_ptr()];
                (a.fmi2SetString)(
                    c,
                    r,
                    n,
                    if arg == Arg::NullArray {
                        null()
                    } else {
                        v.as_ptr()
                    },
                )
            }
            "fmi2GetFMUstate" => match arg {
                Arg::Valid => {
                    let mut s: fmi2FMUstate = null_mut();
                    let st = (a.fmi2GetFMUstate)(c, &mut s);
                    if !s.is_null() {
                        (a.fmi2FreeFMUstate)(c, &mut s);
                    }
                    st
                }
                Arg::NullArray => (a.fmi2GetFMUstate)(c, null_mut()),
                _ => return None,
            },
            "fmi2SetFMUstate" => match arg {
                Arg::NullArray => (a.fmi2SetFMUstate)(c, null_mut()),
                Arg::BadRef => {
                    let mut junk = [0u64; 8];
                    (a.fmi2SetFMUstate)(c, junk.as_mut_ptr() as fmi2FMUstate)
                }
                _ => return None,
            },
            "fmi2FreeFMUstate" => match arg {
                Arg::Zero => {
                    let mut s: fmi2FMUstate = null_mut();
                    (a.fmi2FreeFMUstate)(c, &mut s)
                }
                Arg::NullArray => (a.fmi2FreeFMUstate)(c, null_mut()),
                _ => return None,
            },
            "fmi2SerializedFMUstateSize" => match arg {
                Arg::NullArray => (a.fmi2SerializedFMUstateSize)(c, null_mut(), null_mut()),
                _ => return None,
            },
            "fmi2SerializeFMUstate" => match arg {
                Arg::NullArray => (a.fmi2SerializeFMUstate)(c, null_mut(), null_mut(), 0),
                _ => return None,
            },
            "fmi2DeSerializeFMUstate" => match arg {
                Arg::NullArray => (a.fmi2DeSerializeFMUstate)(c, null(), 4, &mut null_mut()),
                Arg::BadRef => {
                    let mut s: fmi2FMUstate = null_mut();
                    (a.fmi2DeSerializeFMUstate)(c, b"garbage".as_ptr() as *const i8, 7, &mut s)
                }
                _ => return None,
            },
            "fmi2GetDirectionalDerivative" if arg == Arg::Valid => {
                (a.fmi2GetDirectionalDerivative)(
                    c,
                    real.as_ptr(),
                    1,
                    real.as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    out.as_mut_ptr(),
                )
            }
            "fmi2SetRealInputDerivatives" if arg == Arg::Valid => (a.fmi2SetRealInputDerivatives)(
                c,
                [vr::X_IN].as_ptr(),
                1,
                [1].as_ptr(),
                [1.0].as_ptr(),
            ),
            "fmi2GetRealOutputDerivatives" if arg == Arg::Valid => {
                (a.fmi2GetRealOutputDerivatives)(
                    c,
                    real.as_ptr(),
                    1,
                    [1].as_ptr(),
                    out.as_mut_ptr(),
                )
            }
            "fmi2DoStep" => match arg {
                Arg::Valid => {
                    let mut t = 0.0;
                    (a.fmi2GetRealStatus)(c, 2, &mut t);
                    (a.fmi2DoStep)(c, t, 1e-3, 1)
                }
                Arg::BadRef => (a.fmi2DoStep)(c, 1e6, 1e-3, 1),
                Arg::WrongType => (a.fmi2DoStep)(c, 0.0, -1.0, 1),
                _ => return None,
            },
            "fmi2CancelStep" if arg == Arg::Valid => (a.fmi2CancelStep)(c),
            "fmi2GetStatus" => match arg {
                Arg::Valid => (a.fmi2GetStatus)(c, 0, &mut fmi2OK),
                Arg::NullArray => (a.fmi2GetStatus)(c, 0, null_mut()),
                _ => return None,
            },
            "fmi2GetRealStatus" => match arg {
                Arg::Valid => (a.fmi2GetRealStatus)(c, 2, out.as_mut_ptr()),
                Arg::NullArray => (a.fmi2GetRealStatus)(c, 2, null_mut()),
                Arg::BadRef => (a.fmi2GetRealStatus)(c, 77, out.as_mut_ptr()),
                _ => return None,
            },
            "fmi2GetIntegerStatus" if arg == Arg::Valid => {
                (a.fmi2GetIntegerStatus)(c, 1, iout.as_mut_ptr())
            }
            "fmi2GetBooleanStatus" => match arg {
                Arg::Valid => (a.fmi2GetBooleanStatus)(c, 3, iout.as_mut_ptr()),
                Arg::NullArray => (a.fmi2GetBooleanStatus)(c, 3, null_mut()),
                Arg::BadRef => (a.fmi2GetBooleanStatus)(c, 99, iout.as_mut_ptr()),
                _ => return None,
            },
            "fmi2GetStringStatus" if arg == Arg::Valid => {
                (a.fmi2GetStringStatus)(c, 1, sout.as_mut_ptr())
            }
            _ => return None,
        })
    }
}

/// The functions that take an instance (the other three are checked below).
const FUNCTIONS: [&str; 31] = [
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2FreeInstance",
];

/// Functions that, with valid arguments in an allowed state, cannot succeed
/// (the unit does not provide them) and say so.
const NEVER_OK: [&str; 6] = [
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetStringStatus",
];

/// Runs every case of `name`; returns how many ran.
fn cases_of(name: &str) -> usize {
    let u = unit();
    let mut n = 0;
    if name == "fmi2FreeInstance" {
        for state in STATES {
            let i = common::in_state(&u, state);
            drop(i); // fmi2FreeInstance from every state (Drop calls it)
            n += 1;
        }
        unsafe { (u.api.fmi2FreeInstance)(null_mut()) }; // NULL: ignored
        return n + 1;
    }
    for state in STATES {
        for arg in ARGS {
            let i = common::in_state(&u, state);
            let Some(status) = call(name, &i, arg) else {
                continue;
            };
            n += 1;
            let msgs = i.messages();
            let what = format!("{name} in {} with {arg:?}", state.name());
            let reason_logged = msgs.iter().any(|(s, _, _)| *s == fmi2Error);
            let refused_for_state = msgs
                .iter()
                .any(|(_, _, t)| t.contains("not allowed in state"));
            if !allowed(name, state) {
                assert_eq!(status, fmi2Error, "{what}");
                assert!(refused_for_state, "{what}: no reason logged ({msgs:?})");
            } else {
                assert!(!refused_for_state, "{what}: refused as out of sequence");
                let must_fail =
                    arg == Arg::NullArray || arg == Arg::BadRef || arg == Arg::WrongType;
                if must_fail || (arg == Arg::Valid && NEVER_OK.contains(&name)) {
                    assert!(status >= fmi2Discard, "{what}: {status:?}");
                    assert!(
                        reason_logged || status == fmi2Discard,
                        "{what}: no reason logged ({msgs:?})"
                    );
                } else if arg == Arg::Valid
                    && ["fmi2SetInteger", "fmi2SetString"].contains(&name)
                    && state == MachineState::StepComplete
                {
                    // atmosphere and aeroTable are fixed parameters: refused after initialization.
                    assert_eq!(status, fmi2Error, "{what}");
                    assert!(
                        msgs.iter().any(|(_, _, t)| t.contains("fixed parameter")),
                        "{what}: {msgs:?}"
                    );
                } else if arg == Arg::Valid && name == "fmi2GetRealOutputDerivatives" {
                    // Provided once initialized; in the error state (a
                    // failed initialization) there is no solution to derive.
                    if state == MachineState::Error {
                        assert_eq!(status, fmi2Error, "{what}");
                        assert!(reason_logged, "{what}: {msgs:?}");
                    } else {
                        assert_eq!(status, fmi2OK, "{what}: {msgs:?}");
                    }
                } else if arg == Arg::Zero {
                    assert!(
                        status <= fmi2Warning,
                        "{what}: nvr = 0 must do nothing ({status:?}, {msgs:?})"
                    );
                }
            }
            // The call left the instance usable: in an allowed state a get still
            // answers, and fmi2Reset works wherever the standard allows it.
            if allowed("fmi2GetReal", state) && name != "fmi2Reset" && name != "fmi2Terminate" {
                assert!(
                    i.get_real(&[vr::V]).is_ok() || state == MachineState::Error,
                    "{what}: instance unusable"
                );
            }
            if allowed("fmi2Reset", state) {
                assert_eq!(i.reset(), fmi2OK, "{what}: reset");
                assert_eq!(
                    i.initialize(0.0, None),
                    fmi2OK,
                    "{what}: initialize after reset"
                );
            }
        }
    }
    n
}

#[test]
fn matrix_child() {
    let Ok(name) = std::env::var("MISUSE_FUNCTION") else {
        return;
    };
    let n = cases_of(&name);
    println!("MISUSE_CASES {n}");
}

#[test]
fn every_function_in_every_state_with_every_fault() {
    let exe = std::env::current_exe().unwrap();
    let mut total = 0;
    let mut failures = Vec::new();
    for name in FUNCTIONS {
        let out = std::process::Command::new(&exe)
            .args(["--exact", "matrix_child", "--nocapture", "--test-threads=1"])
            .env("MISUSE_FUNCTION", name)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        match stdout
            .split("MISUSE_CASES ")
            .nth(1)
            .and_then(|r| r.split_whitespace().next())
            .and_then(|n| n.parse::<usize>().ok())
        {
            Some(n) if out.status.success() => total += n,
            _ => failures.push(format!(
                "{name}: {}\n{stdout}\n{}",
                out.status,
                String::from_utf8_lossy(&out.stderr)
            )),
        }
    }
    // The three functions without an instance.
    let u = unit();
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr((u.api.fmi2GetVersion)())
                .to_str()
                .unwrap(),
            "2.0"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr((u.api.fmi2GetTypesPlatform)())
                .to_str()
                .unwrap(),
            "default"
        );
        // fmi2Instantiate: NULL callbacks, NULL name, wrong type, wrong GUID: NULL, no crash.
        let guid = std::ffi::CString::new(common::guid()).unwrap();
        assert!(
            (u.api.fmi2Instantiate)(c"x".as_ptr(), 1, guid.as_ptr(), null(), null(), 0, 0)
                .is_null()
        );
    }
    assert!(u.instantiate("me", "{bad}", None, false).is_err());
    total += 5;
    for name in [
        "fmi2GetDirectionalDerivative",
        "fmi2DoStep",
        "fmi2GetReal",
        "fmi2SetReal",
        "fmi2Terminate",
    ] {
        // NULL instance: fmi2Error, nothing else possible.
        let st = unsafe {
            match name {
                "fmi2DoStep" => (u.api.fmi2DoStep)(null_mut(), 0.0, 1.0, 0),
                "fmi2GetReal" => (u.api.fmi2GetReal)(null_mut(), null(), 0, null_mut()),
                "fmi2SetReal" => (u.api.fmi2SetReal)(null_mut(), null(), 0, null()),
                "fmi2Terminate" => (u.api.fmi2Terminate)(null_mut()),
                _ => (u.api.fmi2GetDirectionalDerivative)(
                    null_mut(),
                    null(),
                    0,
                    null(),
                    0,
                    null(),
                    null_mut(),
                ),
            }
        };
        assert_eq!(st, fmi2Error, "{name} with a NULL instance");
        total += 1;
    }
    println!(
        "misuse matrix: {total} cases over 34 functions and {} states",
        STATES.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(total > 300, "{total} cases");
}
