//! FMI 2.0 Co-Simulation, in safe code: the standard's C types
//! ([`types`]), its state machine as data ([`state`]), its Co-Simulation
//! rules ([`cosim`]), value access by base type ([`instance`]), file URIs
//! ([`uri`]) and the `modelDescription.xml` writer ([`description`]). The
//! exported functions are in [`crate::ffi::fmi2`]; what 2.0 shares with 3.0
//! is in [`crate::instance`].
//!
//! The GUID is a hash of the description, so binary and XML always agree.

pub mod cosim;
pub mod description;
pub mod instance;
pub mod state;
pub mod types;
pub mod uri;

pub use description::ModelInfo;
pub use fmi_unit::{Log, Model, Status, StepOutcome};

use description::BaseType;
use fmi_unit::StartValue;
use fmi_unit::description::Variable;
use state::MachineState;

/// FMI 2.0, as the shared code sees it ([`crate::instance::Version`]).
#[derive(Debug, Clone, Copy)]
pub struct Fmi2;

impl crate::instance::Version for Fmi2 {
    type Status = types::fmi2Status;
    type State = MachineState;
    type Extra<M: Model> = instance::Index;
    const MAGIC: &'static [u8; 8] = b"FMI2SNAP";
    const INSTANTIATE: &'static str = "fmi2Instantiate";
    const SETS_EXPERIMENT: &'static str = "fmi2SetupExperiment";
    const EXIT_INITIALIZATION: &'static str = "fmi2ExitInitializationMode";
    const SET_DEBUG_LOGGING: &'static str = "fmi2SetDebugLogging";
    const INITIALIZATION: MachineState = MachineState::InitializationMode;
    const READY: MachineState = MachineState::StepComplete;
    const TERMINATED: MachineState = MachineState::Terminated;
    const FREE_INSTANCE: &'static str = "fmi2FreeInstance";
    const FMU_STATE: &'static str = "FMUstate";
    const SERIALIZED_SIZE: &'static str = "fmi2SerializedFMUstateSize";
    const ARRAY_LENGTH: &'static str = "nvr";
    const VR_ARRAY: &'static str = "vr[]";
    const VALUE_ARRAY: &'static str = "value[]";
    const VALUES: &'static str = "value";
    const ORDER_ARRAY: &'static str = "order[]";

    fn not_provided(_function: &str) -> &'static str {
        "not provided by this unit"
    }

    fn extra<M: Model>(info: &'static ModelInfo) -> instance::Index {
        instance::build_index(info)
    }

    /// Sets a start value as fmi2SetReal, fmi2SetInteger or fmi2SetString.
    fn set_start<M: Model>(
        inst: &mut instance::Instance<M>,
        v: &'static Variable,
        value: StartValue<'_>,
    ) -> bool {
        use instance::Values;
        let (f, vr) = ("start values", &[v.vr]);
        let status = match value {
            StartValue::Real(x) => inst.set(f, BaseType::Real, vr, Values::Real(&[x])),
            StartValue::Integer(x) => inst.set(f, BaseType::Integer, vr, Values::Integer(&[x])),
            StartValue::String(x) => inst.set(f, BaseType::String, vr, Values::String(&[x])),
        };
        status == types::fmi2Status::fmi2OK
    }
}
