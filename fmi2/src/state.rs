//! The FMI 2.0 Co-Simulation state machine, written once as data: for each
//! function, the set of states it may be called in (FMI 2.0.4, section 4.2.4,
//! the same masks as the Reference FMUs). Steps are synchronous, so
//! `stepInProgress` and `stepCanceled` are never entered.

/// A state of the machine (a bit, so that sets of states are masks).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u16)]
pub enum MachineState {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated = 1 << 0,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode = 1 << 1,
    /// Ready for fmi2DoStep.
    StepComplete = 1 << 2,
    /// An asynchronous step is running (never entered).
    StepInProgress = 1 << 3,
    /// The last fmi2DoStep returned fmi2Discard.
    StepFailed = 1 << 4,
    /// An asynchronous step was cancelled (never entered).
    StepCanceled = 1 << 5,
    /// After fmi2Terminate.
    Terminated = 1 << 6,
    /// A call failed with fmi2Error.
    Error = 1 << 7,
    /// A call failed with fmi2Fatal (a panic): only fmi2FreeInstance.
    Fatal = 1 << 8,
}

impl MachineState {
    /// The standard's name of the state.
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "instantiated",
            MachineState::InitializationMode => "initializationMode",
            MachineState::StepComplete => "stepComplete",
            MachineState::StepInProgress => "stepInProgress",
            MachineState::StepFailed => "stepFailed",
            MachineState::StepCanceled => "stepCanceled",
            MachineState::Terminated => "terminated",
            MachineState::Error => "error",
            MachineState::Fatal => "fatal",
        }
    }

    /// Every state, for tests that walk the machine.
    pub const ALL: [MachineState; 9] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepInProgress,
        MachineState::StepFailed,
        MachineState::StepCanceled,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];

    /// As a byte, for snapshots.
    pub fn to_u8(self) -> u8 {
        (self as u16).trailing_zeros() as u8
    }

    /// From [`MachineState::to_u8`].
    pub fn from_u8(b: u8) -> Option<Self> {
        Self::ALL.get(b as usize).copied()
    }
}

use MachineState as S;

const fn mask(states: &[MachineState]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i] as u16;
        i += 1;
    }
    m
}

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
    ("fmi2SetupExperiment", S::Instantiated as u16),
    ("fmi2EnterInitializationMode", S::Instantiated as u16),
    ("fmi2ExitInitializationMode", S::InitializationMode as u16),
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
    ("fmi2DoStep", S::StepComplete as u16),
    ("fmi2CancelStep", S::StepInProgress as u16),
    ("fmi2GetStatus", STATUS),
    ("fmi2GetRealStatus", STATUS),
    ("fmi2GetIntegerStatus", STATUS),
    ("fmi2GetBooleanStatus", STATUS),
    ("fmi2GetStringStatus", STATUS),
];

/// The mask of `function` in [`ALLOWED`], for use in constants (a name not in
/// the table fails to compile).
pub const fn mask_of(function: &str) -> u16 {
    match fmi_unit::machine::mask_in(ALLOWED, function) {
        Some(m) => m,
        None => panic!("not an FMI 2.0 function with an instance"),
    }
}

/// Whether `function` may be called in `state`.
pub fn allowed(function: &str, state: MachineState) -> bool {
    fmi_unit::machine::allowed_in(ALLOWED, function, state as u16)
}

/// The states `function` is allowed in, for messages.
pub fn allowed_states(function: &str) -> Vec<&'static str> {
    MachineState::ALL
        .iter()
        .filter(|s| allowed(function, **s))
        .map(|s| s.name())
        .collect()
}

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
