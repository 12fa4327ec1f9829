//! The Co-Simulation rules, in safe code: what each FMI 2.0 function does
//! once [`crate::ffi::fmi2`] has checked the instance pointer, the state machine
//! and the argument pointers. Times, step sizes and the stop time are checked
//! here; the model's results move the machine state here; every refusal is
//! logged with its reason.
//!
//! Policy (FMI 2.0.5 leaves room here):
//!
//! * A call refused for its arguments or its place in the call sequence
//!   (`fmi2Error` with a logged reason) changes nothing: the machine state and
//!   the model stay as they were, so the instance stays usable.
//! * A failure of the model itself (bad parameters at initialization, a step
//!   that cannot go on) moves it to the `error` state, from which the standard
//!   allows fmi2Reset, fmi2SetFMUstate and fmi2FreeInstance.
//! * A status the unit cannot provide (it has no asynchronous step, so there is
//!   no pending status, and FMI 2.0 defines no Integer status) is answered
//!   with `fmi2Discard` and a reason in `logStatusDiscard`, as section 4.2.3
//!   of the standard asks, and leaves the instance as it was.
//! * Deliberately lenient, where serving a call is harmless and common practice
//!   (each pinned by a test in `fmu/guidance/tests/misuse.rs`): inputs may be
//!   set from instantiation on (the standard's table allows it only from
//!   initialization mode); parameters and inputs may be read in
//!   initialization mode (the table allows outputs and initial unknowns
//!   there); outputs read after a set, without an fmi2DoStep in between, are
//!   those of the last communication point.

use crate::fmi2::description::LOG_DISCARD;
use crate::fmi2::instance::{Instance, Log, Model, StepOutcome};
use crate::fmi2::state::MachineState;
use crate::fmi2::types::*;
use std::path::PathBuf;

pub use crate::instance::{ANCHOR_SLACK, Step, TIME_SLACK};

impl<M: Model> Instance<M> {
    /// fmi2SetupExperiment: the start and the optional stop time.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        match self.set_experiment(start, stop) {
            Ok(()) => fmi2Status::fmi2OK,
            Err(s) => s,
        }
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> fmi2Status {
        self.data.state = MachineState::InitializationMode;
        fmi2Status::fmi2OK
    }

    /// fmi2DoStep from `t` over `h` ([`Instance::check_step`]). A discarded
    /// step leaves the unit at the last point the model reached, in the
    /// stepFailed state.
    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        const F: &str = "fmi2DoStep";
        let step = match self.check_step(t, h) {
            Ok(step) => step,
            Err(e) => return self.error(F, e),
        };
        let end = step.end();
        let (model, log) = self.model_and_log();
        match model.do_step(step.from, step.h, &log) {
            StepOutcome::Done => {
                self.data.time = end;
                self.data.last_successful_time = step.asked;
                fmi2Status::fmi2OK
            }
            StepOutcome::Discard { reached, reason } => {
                self.data.time = reached;
                self.data.last_successful_time = reached;
                self.data.state = MachineState::StepFailed;
                self.log().log(
                    fmi_unit::Status::Discard,
                    LOG_DISCARD,
                    &format!("{F}: step from {t} to {end} discarded at t = {reached}: {reason}"),
                );
                fmi2Status::fmi2Discard
            }
            StepOutcome::Error(e) => {
                self.data.state = MachineState::Error;
                self.error(F, &e)
            }
        }
    }

    /// A status the unit cannot provide: `fmi2Discard`, with the reason in
    /// `logStatusDiscard`; nothing changes.
    pub fn status_unavailable(&self, func: &str, why: &str) -> fmi2Status {
        self.log().log(
            fmi_unit::Status::Discard,
            LOG_DISCARD,
            &format!("{func}: {why}"),
        );
        fmi2Status::fmi2Discard
    }

    /// fmi2GetStatus: steps are synchronous, so no kind is available.
    pub fn status(&self, kind: fmi2StatusKind) -> fmi2Status {
        self.status_unavailable(
            "fmi2GetStatus",
            &format!(
                "status kind {kind} is not available: fmi2DoStep is synchronous and never returns fmi2Pending"
            ),
        )
    }

    /// fmi2GetRealStatus: `fmi2LastSuccessfulTime` only.
    pub fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, fmi2Status> {
        if kind == FMI2_LAST_SUCCESSFUL_TIME {
            Ok(self.data.last_successful_time)
        } else {
            Err(self.status_unavailable(
                "fmi2GetRealStatus",
                &format!("status kind {kind} is not a Real status (fmi2LastSuccessfulTime = 2)"),
            ))
        }
    }

    /// fmi2GetIntegerStatus: FMI 2.0 defines none.
    pub fn integer_status(&self, kind: fmi2StatusKind) -> fmi2Status {
        self.status_unavailable(
            "fmi2GetIntegerStatus",
            &format!("status kind {kind}: FMI 2.0 defines no Integer status"),
        )
    }

    /// fmi2GetBooleanStatus: `fmi2Terminated` only; the unit never asks the
    /// master to end the simulation.
    pub fn boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, fmi2Status> {
        if kind == FMI2_TERMINATED {
            Ok(false)
        } else {
            Err(self.status_unavailable(
                "fmi2GetBooleanStatus",
                &format!("status kind {kind} is not a Boolean status (fmi2Terminated = 3)"),
            ))
        }
    }

    /// fmi2GetStringStatus: no step is ever pending.
    pub fn string_status(&self, kind: fmi2StatusKind) -> fmi2Status {
        self.status_unavailable(
            "fmi2GetStringStatus",
            &format!("status kind {kind}: no step is pending, so there is no pending status"),
        )
    }

    /// A function the unit does not provide (its capability flag in the
    /// model description says so): `fmi2Error` with the reason.
    pub fn not_provided(&self, func: &str, why: &str) -> fmi2Status {
        self.error(func, format!("not provided ({why})"))
    }
}

/// Why fmi2Instantiate refuses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InstantiationError {
    /// No instance name.
    #[error("instanceName is NULL")]
    NullName,
    /// Model Exchange asked of a Co-Simulation unit.
    #[error("fmuType = {fmu_type}: {unit} is a Co-Simulation unit only (fmi2CoSimulation = 1)")]
    NotCoSimulation {
        /// The type asked.
        fmu_type: fmi2Type,
        /// The unit.
        unit: &'static str,
    },
    /// Not this binary's GUID.
    #[error(transparent)]
    Token(#[from] crate::instance::TokenError),
    /// A resource location that is no local folder's `file:` URI.
    #[error(transparent)]
    Resources(#[from] crate::fmi2::uri::UriError),
}

/// fmi2Instantiate's checks: a Co-Simulation instance, the GUID of this
/// binary, a resources location that is a local folder. Gives the resources
/// folder and the warnings to log, or the reason to refuse.
pub fn check_instantiation<M: Model>(
    name_is_null: bool,
    fmu_type: fmi2Type,
    guid: Option<&str>,
    resource_location: Option<&str>,
) -> Result<(Option<PathBuf>, Vec<String>), InstantiationError> {
    let info = M::info();
    if name_is_null {
        return Err(InstantiationError::NullName);
    }
    if fmu_type != FMI2_COSIMULATION {
        return Err(InstantiationError::NotCoSimulation {
            fmu_type,
            unit: info.model_identifier,
        });
    }
    crate::instance::check_token(info, guid, ("GUID", "fmuGUID"))?;
    match resource_location.map(crate::fmi2::uri::resource_dir) {
        None => Ok((
            None,
            vec!["fmuResourceLocation is NULL: table paths must be absolute".into()],
        )),
        Some(Ok(p)) => Ok((Some(p), Vec::new())),
        Some(Err(e)) => Err(e.into()),
    }
}
