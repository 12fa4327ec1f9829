//! The FMI 3.0 Co-Simulation state machine, written once as data: for each
//! function that takes an instance, the set of states it may be called in
//! (FMI 3.0, section 4.3 "Co-Simulation", and the common states of section
//! 3.2 "Common states"). The unit declares no event mode
//! (`hasEventMode="false"`), so `eventMode` is never entered, and it runs no
//! Scheduled Execution or Model Exchange, whose functions are allowed in no
//! state: they answer `fmi3Error` with the reason.

fmi_unit::machine_states! {
    /// A state of the machine (a bit, so that sets of states are masks).
    pub enum MachineState: ALLOWED, "FMI 3.0" {
        /// After fmi3InstantiateCoSimulation or fmi3Reset.
        Instantiated = "instantiated",
        /// Between fmi3EnterConfigurationMode and fmi3ExitConfigurationMode, from
        /// `instantiated`: structural parameters may be set.
        ConfigurationMode = "configurationMode",
        /// Between fmi3EnterInitializationMode and fmi3ExitInitializationMode.
        InitializationMode = "initializationMode",
        /// Event mode (never entered: the unit has no event mode).
        EventMode = "eventMode",
        /// Ready for fmi3DoStep.
        StepMode = "stepMode",
        /// Inside the intermediate-update callback during fmi3DoStep.
        IntermediateUpdateMode = "intermediateUpdateMode",
        /// Between fmi3EnterConfigurationMode and fmi3ExitConfigurationMode, from
        /// `stepMode`: tunable structural parameters may be set.
        ReconfigurationMode = "reconfigurationMode",
        /// After fmi3Terminate.
        Terminated = "terminated",
        /// A call failed with fmi3Error.
        Error = "error",
        /// A call failed with fmi3Fatal (a panic): only fmi3FreeInstance.
        Fatal = "fatal",
    }
    instantiated: Instantiated, error: Error, fatal: Fatal
}

use MachineState as S;

/// Every state but `fatal`.
const ANY: u16 = mask(&[
    S::Instantiated,
    S::ConfigurationMode,
    S::InitializationMode,
    S::EventMode,
    S::StepMode,
    S::IntermediateUpdateMode,
    S::ReconfigurationMode,
    S::Terminated,
    S::Error,
]);
const GET: u16 = mask(&[
    S::ConfigurationMode,
    S::InitializationMode,
    S::EventMode,
    S::StepMode,
    S::IntermediateUpdateMode,
    S::ReconfigurationMode,
    S::Terminated,
    S::Error,
]);
const SET: u16 = mask(&[
    S::Instantiated,
    S::ConfigurationMode,
    S::InitializationMode,
    S::EventMode,
    S::StepMode,
    S::IntermediateUpdateMode,
    S::ReconfigurationMode,
]);
const STATE: u16 = mask(&[
    S::Instantiated,
    S::InitializationMode,
    S::EventMode,
    S::StepMode,
    S::Terminated,
    S::Error,
]);
const NEVER: u16 = 0;

/// The functions that take an instance, with the states each is allowed in.
/// The setters and getters of types the units have no variable of (Float32,
/// the 8-, 16-bit and unsigned integers, Binary, Clock) follow the same rules
/// and refuse every value reference.
pub const ALLOWED: &[(&str, u16)] = &[
    ("fmi3SetDebugLogging", ANY),
    ("fmi3FreeInstance", ANY | S::Fatal.bit()),
    ("fmi3EnterInitializationMode", S::Instantiated.bit()),
    ("fmi3ExitInitializationMode", S::InitializationMode.bit()),
    ("fmi3EnterEventMode", NEVER),
    ("fmi3Terminate", mask(&[S::EventMode, S::StepMode])),
    ("fmi3Reset", ANY & !(S::IntermediateUpdateMode.bit())),
    ("fmi3GetFloat32", GET),
    ("fmi3GetFloat64", GET),
    ("fmi3GetInt8", GET),
    ("fmi3GetUInt8", GET),
    ("fmi3GetInt16", GET),
    ("fmi3GetUInt16", GET),
    ("fmi3GetInt32", GET),
    ("fmi3GetUInt32", GET),
    ("fmi3GetInt64", GET),
    ("fmi3GetUInt64", GET),
    ("fmi3GetBoolean", GET),
    ("fmi3GetString", GET),
    ("fmi3GetBinary", GET),
    ("fmi3GetClock", NEVER),
    ("fmi3SetFloat32", SET),
    ("fmi3SetFloat64", SET),
    ("fmi3SetInt8", SET),
    ("fmi3SetUInt8", SET),
    ("fmi3SetInt16", SET),
    ("fmi3SetUInt16", SET),
    ("fmi3SetInt32", SET),
    ("fmi3SetUInt32", SET),
    ("fmi3SetInt64", SET),
    ("fmi3SetUInt64", SET),
    ("fmi3SetBoolean", SET),
    ("fmi3SetString", SET),
    ("fmi3SetBinary", SET),
    ("fmi3SetClock", NEVER),
    ("fmi3GetNumberOfVariableDependencies", NEVER),
    ("fmi3GetVariableDependencies", NEVER),
    ("fmi3GetFMUState", STATE),
    ("fmi3SetFMUState", STATE),
    ("fmi3FreeFMUState", STATE),
    ("fmi3SerializedFMUStateSize", STATE),
    ("fmi3SerializeFMUState", STATE),
    ("fmi3DeserializeFMUState", STATE),
    ("fmi3GetDirectionalDerivative", NEVER),
    ("fmi3GetAdjointDerivative", NEVER),
    (
        "fmi3EnterConfigurationMode",
        mask(&[S::Instantiated, S::StepMode]),
    ),
    (
        "fmi3ExitConfigurationMode",
        mask(&[S::ConfigurationMode, S::ReconfigurationMode]),
    ),
    ("fmi3GetIntervalDecimal", NEVER),
    ("fmi3GetIntervalFraction", NEVER),
    ("fmi3GetShiftDecimal", NEVER),
    ("fmi3GetShiftFraction", NEVER),
    ("fmi3SetIntervalDecimal", NEVER),
    ("fmi3SetIntervalFraction", NEVER),
    ("fmi3SetShiftDecimal", NEVER),
    ("fmi3SetShiftFraction", NEVER),
    ("fmi3EvaluateDiscreteStates", NEVER),
    ("fmi3UpdateDiscreteStates", NEVER),
    ("fmi3EnterContinuousTimeMode", NEVER),
    ("fmi3CompletedIntegratorStep", NEVER),
    ("fmi3SetTime", NEVER),
    ("fmi3SetContinuousStates", NEVER),
    ("fmi3GetContinuousStateDerivatives", NEVER),
    ("fmi3GetEventIndicators", NEVER),
    ("fmi3GetContinuousStates", NEVER),
    ("fmi3GetNominalsOfContinuousStates", NEVER),
    ("fmi3GetNumberOfEventIndicators", NEVER),
    ("fmi3GetNumberOfContinuousStates", NEVER),
    ("fmi3EnterStepMode", NEVER),
    (
        "fmi3GetOutputDerivatives",
        mask(&[S::StepMode, S::Terminated, S::Error]),
    ),
    ("fmi3DoStep", S::StepMode.bit()),
    ("fmi3ActivateModelPartition", NEVER),
];

/// Why a function the table allows in no state is not provided, for its
/// refusal (`fmi3Error` with this reason in `logStatusError`).
pub fn not_provided(function: &str) -> &'static str {
    const MODEL_EXCHANGE: [&str; 11] = [
        "fmi3EnterContinuousTimeMode",
        "fmi3CompletedIntegratorStep",
        "fmi3SetTime",
        "fmi3SetContinuousStates",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetEventIndicators",
        "fmi3GetContinuousStates",
        "fmi3GetNominalsOfContinuousStates",
        "fmi3GetNumberOfEventIndicators",
        "fmi3GetNumberOfContinuousStates",
        "fmi3InstantiateModelExchange",
    ];
    if MODEL_EXCHANGE.contains(&function) {
        "a Model Exchange function: this unit is Co-Simulation only"
    } else if function == "fmi3ActivateModelPartition"
        || function == "fmi3InstantiateScheduledExecution"
    {
        "a Scheduled Execution function: this unit is Co-Simulation only"
    } else if function.contains("Interval")
        || function.contains("Shift")
        || function.contains("Clock")
    {
        "the unit has no clocks"
    } else if function.contains("DiscreteStates")
        || function == "fmi3EnterEventMode"
        || function == "fmi3EnterStepMode"
    {
        "the unit has no event mode (hasEventMode=\"false\")"
    } else if function.contains("VariableDependencies") {
        "the dependencies are in modelDescription.xml (providesPerElementDependencies=\"false\")"
    } else if function.contains("DirectionalDerivative") {
        "providesDirectionalDerivatives=\"false\""
    } else if function.contains("AdjointDerivative") {
        "providesAdjointDerivatives=\"false\""
    } else {
        "not a function of this unit"
    }
}

/// The functions without an instance.
pub const WITHOUT_INSTANCE: [&str; 4] = [
    "fmi3GetVersion",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Every function type the official header declares.
    fn header_functions() -> Vec<String> {
        let h = include_str!("../../../third_party/fmi3-headers/fmi3FunctionTypes.h");
        h.split("typedef")
            .filter_map(|t| {
                let name = t.split("TYPE").next()?;
                let name = name.rsplit(|c: char| !c.is_ascii_alphanumeric()).next()?;
                (name.starts_with("fmi3") && t.contains(&format!("{name}TYPE")))
                    .then(|| name.to_string())
            })
            .collect()
    }

    #[test]
    fn the_table_has_every_function_of_the_headers_once() {
        let header = header_functions();
        assert_eq!(header.len(), 75, "{header:?}");
        let mut ours: Vec<&str> = ALLOWED.iter().map(|(f, _)| *f).collect();
        ours.extend(WITHOUT_INSTANCE);
        let mut sorted = ours.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), ours.len(), "a function twice");
        for f in &header {
            assert!(ours.contains(&f.as_str()), "{f} missing from the table");
        }
        for f in &ours {
            assert!(header.iter().any(|h| h == f), "{f} is not in the headers");
        }
    }

    #[test]
    fn the_co_simulation_path() {
        use MachineState as S;
        let path = [
            ("fmi3EnterConfigurationMode", S::Instantiated),
            ("fmi3SetInt64", S::ConfigurationMode),
            ("fmi3ExitConfigurationMode", S::ConfigurationMode),
            ("fmi3SetFloat64", S::Instantiated),
            ("fmi3EnterInitializationMode", S::Instantiated),
            ("fmi3GetFloat64", S::InitializationMode),
            ("fmi3ExitInitializationMode", S::InitializationMode),
            ("fmi3DoStep", S::StepMode),
            ("fmi3GetOutputDerivatives", S::StepMode),
            ("fmi3GetFMUState", S::StepMode),
            ("fmi3EnterConfigurationMode", S::StepMode),
            ("fmi3ExitConfigurationMode", S::ReconfigurationMode),
            ("fmi3Terminate", S::StepMode),
            ("fmi3GetFloat64", S::Terminated),
            ("fmi3Reset", S::Terminated),
            ("fmi3FreeInstance", S::Fatal),
        ];
        for (f, s) in path {
            assert!(allowed(f, s), "{f} in {}", s.name());
        }
        for (f, s) in [
            ("fmi3DoStep", S::InitializationMode),
            ("fmi3DoStep", S::Terminated),
            ("fmi3SetFloat64", S::Terminated),
            ("fmi3GetFloat64", S::Instantiated),
            ("fmi3ExitInitializationMode", S::StepMode),
            ("fmi3GetFMUState", S::ConfigurationMode),
            ("fmi3Reset", S::Fatal),
            ("fmi3EnterEventMode", S::StepMode),
            ("fmi3NoSuchFunction", S::StepMode),
        ] {
            assert!(!allowed(f, s), "{f} in {}", s.name());
        }
        assert_eq!(allowed_states("fmi3DoStep"), ["stepMode"]);
        assert!(allowed_states("fmi3SetTime").is_empty());
    }

    /// Every function the table allows in no state has its family's
    /// reason, and the families are the standard's.
    #[test]
    fn each_function_not_provided_says_why() {
        let expect = [
            ("fmi3SetTime", "Model Exchange"),
            ("fmi3GetContinuousStates", "Model Exchange"),
            ("fmi3CompletedIntegratorStep", "Model Exchange"),
            ("fmi3InstantiateModelExchange", "Model Exchange"),
            ("fmi3ActivateModelPartition", "Scheduled Execution"),
            ("fmi3InstantiateScheduledExecution", "Scheduled Execution"),
            ("fmi3GetIntervalDecimal", "no clocks"),
            ("fmi3SetShiftFraction", "no clocks"),
            ("fmi3GetClock", "no clocks"),
            ("fmi3UpdateDiscreteStates", "no event mode"),
            ("fmi3EvaluateDiscreteStates", "no event mode"),
            ("fmi3EnterEventMode", "no event mode"),
            ("fmi3EnterStepMode", "no event mode"),
            (
                "fmi3GetVariableDependencies",
                "providesPerElementDependencies",
            ),
            (
                "fmi3GetNumberOfVariableDependencies",
                "providesPerElementDependencies",
            ),
            (
                "fmi3GetDirectionalDerivative",
                "providesDirectionalDerivatives",
            ),
            ("fmi3GetAdjointDerivative", "providesAdjointDerivatives"),
            ("fmi3DoStep", "not a function of this unit"),
        ];
        for (f, why) in expect {
            assert!(not_provided(f).contains(why), "{f}: {}", not_provided(f));
        }
        // Every function of no state is one of the families above.
        for (f, m) in ALLOWED {
            if *m == NEVER {
                assert_ne!(not_provided(f), "not a function of this unit", "{f}");
            }
        }
        assert_eq!(MachineState::StepMode.name(), "stepMode");
        assert_eq!(
            allowed_states("fmi3ExitConfigurationMode"),
            ["configurationMode", "reconfigurationMode"]
        );
    }

    #[test]
    fn states_round_trip_through_a_byte() {
        for s in MachineState::ALL {
            assert_eq!(MachineState::from_u8(s.to_u8()), Some(s));
        }
        assert_eq!(MachineState::from_u8(10), None);
    }
}
