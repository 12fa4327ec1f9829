//! The Co-Simulation rules, in safe code: what each FMI 2.0 function does
//! once [`crate::ffi`] has checked the instance pointer, the state machine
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

use crate::description::LOG_DISCARD;
use crate::instance::{Data, Instance, Log, Model, StepOutcome};
use crate::state::MachineState;
use crate::types::*;
use std::path::PathBuf;

/// Relative slack when comparing communication times, s per s.
pub const TIME_SLACK: f64 = 1e-9;

impl<M: Model> Instance<M> {
    /// fmi2SetupExperiment: the start and the optional stop time.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(e) = fmi_unit::check_experiment(start, stop) {
            return self.error(F, &e);
        }
        let d = &mut self.data;
        d.start_time = start;
        d.time = start;
        d.last_successful_time = start;
        d.stop_time = stop;
        fmi2Status::fmi2OK
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> fmi2Status {
        self.data.state = MachineState::InitializationMode;
        fmi2Status::fmi2OK
    }

    /// fmi2ExitInitializationMode: the model validates its parameters, loads
    /// its tables (relative paths against this instance's resources folder)
    /// and computes the outputs at the start time. On failure the model is
    /// left as it was and the instance is in the error state.
    pub fn exit_initialization(&mut self) -> fmi2Status {
        let start = self.data.start_time;
        let mut model = self.data.model.clone();
        match model.exit_initialization(start, self.resources(), &self.log()) {
            Ok(()) => {
                self.data.model = model;
                self.data.state = MachineState::StepComplete;
                fmi2Status::fmi2OK
            }
            Err(e) => {
                self.data.state = MachineState::Error;
                self.error("fmi2ExitInitializationMode", &e)
            }
        }
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> fmi2Status {
        self.data.state = MachineState::Terminated;
        fmi2Status::fmi2OK
    }

    /// fmi2DoStep from `t` over `h`: `t` must be the current time (to a
    /// relative [`TIME_SLACK`]), `h` finite and positive, and the step must
    /// not pass the stop time. A discarded step leaves the unit at the last
    /// point the model reached, in the stepFailed state.
    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        const F: &str = "fmi2DoStep";
        let now = self.data.time;
        let slack = TIME_SLACK * now.abs().max(1.0);
        if !(h.is_finite() && h > 0.0) {
            return self.error(
                F,
                format!("communicationStepSize = {h} must be finite and > 0"),
            );
        }
        if !t.is_finite() || (t - now).abs() > slack {
            return self.error(
                F,
                format!("expected currentCommunicationPoint = {now} but was {t}"),
            );
        }
        let end = t + h;
        if let Some(stop) = self.data.stop_time
            && end > stop + TIME_SLACK * stop.abs().max(1.0)
        {
            return self.error(
                F,
                format!("the step to {end} passes the stop time {stop} set by fmi2SetupExperiment"),
            );
        }
        match self.step(now, end - now) {
            StepOutcome::Done => {
                self.data.time = end;
                self.data.last_successful_time = end;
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

    /// fmi2GetFMUstate: a copy of everything but the importer's callbacks and
    /// the resources folder, which belong to the instance.
    pub fn snapshot(&self) -> Data<M> {
        self.data.clone()
    }

    /// fmi2SetFMUstate: the state, from this instance or another of the same
    /// unit; this instance keeps its own resources folder and logger.
    pub fn restore(&mut self, data: &Data<M>) -> fmi2Status {
        self.data = data.clone();
        fmi2Status::fmi2OK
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
    /// Another build's GUID.
    #[error(
        "GUID {given} does not match this binary's {expected}: the modelDescription.xml and the binary are from different builds"
    )]
    Guid {
        /// The importer's.
        given: String,
        /// This binary's.
        expected: &'static str,
    },
    /// No GUID.
    #[error("fmuGUID is NULL")]
    NullGuid,
    /// A resource location that is no local folder's `file:` URI.
    #[error(transparent)]
    Resources(#[from] crate::uri::UriError),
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
    let expected = info.guid();
    match guid {
        Some(g) if g == expected => {}
        Some(g) => {
            return Err(InstantiationError::Guid {
                given: g.to_string(),
                expected,
            });
        }
        None => return Err(InstantiationError::NullGuid),
    }
    match resource_location.map(crate::uri::resource_dir) {
        None => Ok((
            None,
            vec!["fmuResourceLocation is NULL: table paths must be absolute".into()],
        )),
        Some(Ok(p)) => Ok((Some(p), Vec::new())),
        Some(Err(e)) => Err(e.into()),
    }
}
