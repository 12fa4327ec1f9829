//! FMI 3.0 Co-Simulation, in safe code, beside [`crate::fmi2`] and of the
//! same shape: the C types of the official 3.0 headers ([`types`]), the
//! state machine as data ([`state`]), the Co-Simulation rules with
//! intermediate update and discards that undo the step ([`cosim`]), value
//! access by 3.0 type, arrays and structural parameters ([`instance`]), and
//! the 3.0 `modelDescription.xml` writer ([`description`]), from the same
//! description as the 2.0 one, with the same GUID as its instantiation
//! token. The exported functions are in [`crate::ffi::fmi3`].

pub mod cosim;
pub mod description;
pub mod instance;
pub mod state;
pub mod types;

pub use fmi_unit::{Log, Model, ModelInfo, Status, StepOutcome};

use fmi_unit::StartValue;
use fmi_unit::description::Variable;
use state::MachineState;

/// FMI 3.0, as the shared code sees it ([`crate::instance::Version`]).
#[derive(Debug, Clone, Copy)]
pub struct Fmi3;

impl crate::instance::Version for Fmi3 {
    type Status = types::fmi3Status;
    type State = MachineState;
    type Extra<M: Model> = instance::Extra<M>;
    const MAGIC: &'static [u8; 8] = b"FMI3SNAP";
    const INSTANTIATE: &'static str = "fmi3InstantiateCoSimulation";
    const SETS_EXPERIMENT: &'static str = "fmi3EnterInitializationMode";
    const EXIT_INITIALIZATION: &'static str = "fmi3ExitInitializationMode";
    const SET_DEBUG_LOGGING: &'static str = "fmi3SetDebugLogging";
    const INITIALIZATION: MachineState = MachineState::InitializationMode;
    const READY: MachineState = MachineState::StepMode;
    const TERMINATED: MachineState = MachineState::Terminated;
    const FREE_INSTANCE: &'static str = "fmi3FreeInstance";
    const FMU_STATE: &'static str = "FMUState";
    const SERIALIZED_SIZE: &'static str = "fmi3SerializedFMUStateSize";
    const ARRAY_LENGTH: &'static str = "n";
    const VR_ARRAY: &'static str = "valueReferences[]";
    const VALUE_ARRAY: &'static str = "values[]";
    const VALUES: &'static str = "values";
    const ORDER_ARRAY: &'static str = "orders[]";

    fn not_provided(function: &str) -> &'static str {
        state::not_provided(function)
    }

    fn extra<M: Model>(info: &'static ModelInfo) -> instance::Extra<M> {
        instance::Extra::new(info)
    }

    /// Sets a start value as fmi3SetFloat64, fmi3SetInt32/Int64 or
    /// fmi3SetString.
    fn set_start<M: Model>(
        inst: &mut instance::Instance<M>,
        v: &'static Variable,
        value: StartValue<'_>,
    ) -> bool {
        const F: &str = "start values";
        let status = match value {
            StartValue::Real(x) => inst.set_float64(F, &[v.vr], &[x]),
            StartValue::Integer(x) => {
                inst.set_integers(F, instance::Type3::of(v), &[v.vr], &[i64::from(x)])
            }
            StartValue::String(x) => inst.set_strings(F, &[v.vr], &[x]),
        };
        status == types::fmi3Status::fmi3OK
    }
}
