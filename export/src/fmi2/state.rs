//! The FMI 2.0 Co-Simulation state machine, written once as data: for each
//! function, the set of states it may be called in (FMI 2.0.4, section 4.2.4,
//! the same masks as the Reference FMUs). Steps are synchronous, so
//! `stepInProgress` and `stepCanceled` are never entered.

fmi_unit::machine_states! {
    /// A state of the machine (a bit, so that sets of states are masks).
    pub enum MachineState: ALLOWED, "FMI 2.0" {
        /// After fmi2Instantiate or fmi2Reset.
        Instantiated = "instantiated",
        /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
        InitializationMode = "initializationMode",
        /// Ready for fmi2DoStep.
        StepComplete = "stepComplete",
        /// An asynchronous step is running (never entered).
        StepInProgress = "stepInProgress",
        /// The last fmi2DoStep returned fmi2Discard.
        StepFailed = "stepFailed",
        /// An asynchronous step was cancelled (never entered).
        StepCanceled = "stepCanceled",
        /// After fmi2Terminate.
        Terminated = "terminated",
        /// A call failed with fmi2Error.
        Error = "error",
        /// A call failed with fmi2Fatal (a panic): only fmi2FreeInstance.
        Fatal = "fatal",
    }
    instantiated: Instantiated, error: Error, fatal: Fatal
}

use MachineState as S;

const ANY_INSTANCE: u16 = mask(&[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
const FREE: u16 = mask(&[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
const GET: u16 = mask(&[
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
const SET_REAL: u16 = mask(&[S::Instantiated, S::InitializationMode, S::StepComplete]);
const STATUS: u16 = mask(&[
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::Terminated,
]);

/// The functions that take an instance, with the states each is allowed in.
pub const ALLOWED: &[(&str, u16)] = &[
    ("fmi2SetDebugLogging", ANY_INSTANCE),
    ("fmi2FreeInstance", FREE),
    ("fmi2SetupExperiment", S::Instantiated.bit()),
    ("fmi2EnterInitializationMode", S::Instantiated.bit()),
    ("fmi2ExitInitializationMode", S::InitializationMode.bit()),
    ("fmi2Terminate", mask(&[S::StepComplete, S::StepFailed])),
    ("fmi2Reset", FREE),
    ("fmi2GetReal", GET),
    ("fmi2GetInteger", GET),
    ("fmi2GetBoolean", GET),
    ("fmi2GetString", GET),
    ("fmi2SetReal", SET_REAL),
    ("fmi2SetInteger", SET_REAL),
    ("fmi2SetBoolean", SET_REAL),
    ("fmi2SetString", SET_REAL),
    ("fmi2GetFMUstate", FREE),
    ("fmi2SetFMUstate", FREE),
    ("fmi2FreeFMUstate", FREE),
    ("fmi2SerializedFMUstateSize", FREE),
    ("fmi2SerializeFMUstate", FREE),
    ("fmi2DeSerializeFMUstate", FREE),
    ("fmi2GetDirectionalDerivative", GET),
    (
        "fmi2SetRealInputDerivatives",
        mask(&[S::Instantiated, S::InitializationMode, S::StepComplete]),
    ),
    (
        "fmi2GetRealOutputDerivatives",
        mask(&[
            S::StepComplete,
            S::StepFailed,
            S::StepCanceled,
            S::Terminated,
            S::Error,
        ]),
    ),
    ("fmi2DoStep", S::StepComplete.bit()),
    ("fmi2CancelStep", S::StepInProgress.bit()),
    ("fmi2GetStatus", STATUS),
    ("fmi2GetRealStatus", STATUS),
    ("fmi2GetIntegerStatus", STATUS),
    ("fmi2GetBooleanStatus", STATUS),
    ("fmi2GetStringStatus", STATUS),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_follow_the_standard() {
        assert!(allowed("fmi2DoStep", S::StepComplete));
        assert!(!allowed("fmi2DoStep", S::StepFailed));
        assert!(allowed("fmi2Terminate", S::StepFailed));
        assert!(!allowed("fmi2Terminate", S::Instantiated));
        assert!(allowed("fmi2Reset", S::Error));
        assert!(!allowed("fmi2GetReal", S::Instantiated));
        assert!(allowed("fmi2SetReal", S::StepComplete));
        for s in MachineState::ALL {
            assert!(!allowed("fmi2GetReal", S::Fatal) && !allowed("fmi2Reset", S::Fatal));
            assert_eq!(MachineState::from_u8(s.to_u8()), Some(s));
        }
        assert_eq!(
            allowed_states("fmi2ExitInitializationMode"),
            vec!["initializationMode"]
        );
    }
}
