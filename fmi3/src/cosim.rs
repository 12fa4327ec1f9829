//! The Co-Simulation rules of FMI 3.0, in safe code: what each function does
//! once [`crate::ffi`] has checked the instance pointer, the state machine
//! and the argument pointers. The policy is the FMI 2.0 layer's (see
//! `fmi2_slave::cosim`): a call refused for its arguments or its place in
//! the call sequence changes nothing; a failure of the model moves the
//! instance to `error`, from which fmi3Reset, fmi3SetFMUState and
//! fmi3FreeInstance lead out.
//!
//! What 3.0 changes here:
//!
//! * the experiment (start, stop, tolerance) comes with
//!   fmi3EnterInitializationMode; there is no fmi3SetupExperiment;
//! * fmi3DoStep reports through its out-arguments: `eventHandlingNeeded`
//!   (always false: the unit has no event mode), `terminateSimulation`
//!   (always false: the unit never asks the importer to stop), `earlyReturn`
//!   (always false: the unit never returns early, also not after an
//!   intermediate update) and `lastSuccessfulTime`: the end of the step, or,
//!   for a discarded step (`fmi3Discard`), its start: unlike 2.0's, a
//!   discarded 3.0 step leaves the unit as before the call (the model's
//!   [`Model::checkpoint`] put back), so that the importer can retry a
//!   smaller step from the same point;
//! * with an importer's intermediate-update callback, a unit that declares
//!   intermediate inputs steps piece by piece between its
//!   [`Model::intermediate_points`]
//!   ([`Instance::intermediate_plan`]; `ffi` calls the importer between the
//!   pieces);
//! * the status functions of 2.0 are gone (`lastSuccessfulTime` replaces
//!   fmi2GetRealStatus).

use crate::instance::{Data, Instance, Model, StepOutcome, StepStart};
use crate::state::MachineState;
use crate::types::*;
use fmi_unit::Log;
use fmi_unit::description::LOG_DISCARD;
use std::path::PathBuf;

/// Relative slack when comparing communication times, s per s (as in 2.0).
pub const TIME_SLACK: f64 = 1e-9;

/// What fmi3DoStep writes through its out-arguments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// `eventHandlingNeeded`.
    pub event_handling_needed: bool,
    /// `terminateSimulation`.
    pub terminate_simulation: bool,
    /// `earlyReturn`.
    pub early_return: bool,
    /// `lastSuccessfulTime`, s.
    pub last_successful_time: f64,
}

impl<M: Model> Instance<M> {
    /// fmi3EnterInitializationMode: the experiment's start and optional
    /// stop time (the tolerance is not used: the solver's own tolerances
    /// are parameters).
    pub fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> fmi3Status {
        const F: &str = "fmi3EnterInitializationMode";
        if let Err(e) = fmi_unit::check_experiment(start, stop) {
            return self.error(F, &e);
        }
        let d = &mut self.data;
        d.start_time = start;
        d.time = start;
        d.last_successful_time = start;
        d.stop_time = stop;
        d.state = MachineState::InitializationMode;
        fmi3Status::fmi3OK
    }

    /// fmi3ExitInitializationMode: the model validates its parameters and
    /// loads its tables; on to `stepMode` (no event mode). On failure the
    /// model is left as it was and the instance is in the error state.
    pub fn exit_initialization(&mut self) -> fmi3Status {
        let start = self.data.start_time;
        let mut model = self.data.model.clone();
        match model.exit_initialization(start, self.resources(), &self.log()) {
            Ok(()) => {
                self.data.model = model;
                self.data.state = MachineState::StepMode;
                fmi3Status::fmi3OK
            }
            Err(e) => {
                self.data.state = MachineState::Error;
                self.error("fmi3ExitInitializationMode", &e)
            }
        }
    }

    /// fmi3EnterConfigurationMode: from `instantiated` to
    /// `configurationMode`, if the unit has structural parameters; from
    /// `stepMode` (reconfiguration) refused: it has no tunable one.
    pub fn enter_configuration(&mut self) -> fmi3Status {
        match self.data.state {
            _ if M::info().dimensions.is_empty() => self.error(
                "fmi3EnterConfigurationMode",
                "not provided: the unit has no structural parameter",
            ),
            MachineState::Instantiated => {
                self.data.state = MachineState::ConfigurationMode;
                fmi3Status::fmi3OK
            }
            s => self.error(
                "fmi3EnterConfigurationMode",
                format!(
                    "not provided in state {}: the unit has no tunable structural parameter to reconfigure",
                    s.name()
                ),
            ),
        }
    }

    /// fmi3ExitConfigurationMode: back to `instantiated`.
    pub fn exit_configuration(&mut self) -> fmi3Status {
        self.data.state = MachineState::Instantiated;
        fmi3Status::fmi3OK
    }

    /// fmi3Terminate.
    pub fn terminate(&mut self) -> fmi3Status {
        self.data.state = MachineState::Terminated;
        fmi3Status::fmi3OK
    }

    /// fmi3DoStep from `t` over `h`: `t` must be the current time (to a
    /// relative [`TIME_SLACK`]), `h` finite and positive, and the step must
    /// not pass the stop time. The report is written for every status but
    /// `fmi3Error`'s refusals, where `lastSuccessfulTime` is the current
    /// time and nothing moved.
    pub fn do_step(&mut self, t: f64, h: f64) -> (fmi3Status, StepReport) {
        // (`ffi` runs the same sequence, piece by piece with the importer's
        // callback between the pieces, when it takes intermediate updates.)
        match self.begin_step(t, h) {
            Err(refused) => refused,
            Ok(end) => {
                let outcome = self.advance(end);
                self.finish_step(t, end, outcome)
            }
        }
    }

    /// The report of a step that ended at `last`.
    pub fn report(last: f64) -> StepReport {
        StepReport {
            event_handling_needed: false,
            terminate_simulation: false,
            early_return: false,
            last_successful_time: last,
        }
    }

    /// fmi3DoStep's checks; gives the end of the step, or the refusal with
    /// its report. An accepted step takes the model's checkpoint, for a
    /// discard to put back.
    pub fn begin_step(&mut self, t: f64, h: f64) -> Result<f64, (fmi3Status, StepReport)> {
        const F: &str = "fmi3DoStep";
        let now = self.data.time;
        let refuse = |message: String| Err((self.error(F, &message), Self::report(now)));
        let slack = TIME_SLACK * now.abs().max(1.0);
        if !(h.is_finite() && h > 0.0) {
            return refuse(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ));
        }
        if !t.is_finite() || (t - now).abs() > slack {
            return refuse(format!(
                "expected currentCommunicationPoint = {now} but was {t}"
            ));
        }
        let end = t + h;
        if let Some(stop) = self.data.stop_time
            && end > stop + TIME_SLACK * stop.abs().max(1.0)
        {
            return refuse(format!(
                "the step to {end} passes the stop time {stop} set by fmi3EnterInitializationMode"
            ));
        }
        self.step_start = Some(StepStart {
            checkpoint: self.data.model.checkpoint(),
            time: now,
            last_successful_time: self.data.last_successful_time,
        });
        Ok(end)
    }

    /// The model from the current time to `to`; on success the instance is
    /// at `to`.
    pub fn advance(&mut self, to: f64) -> StepOutcome {
        let now = self.data.time;
        let outcome = self.step(now, to - now);
        if outcome == StepOutcome::Done {
            self.data.time = to;
            self.data.last_successful_time = to;
        }
        outcome
    }

    /// The status and report of a step from `t` to `end` that ended with
    /// `outcome`. A discarded step puts the model, its time and every
    /// variable back as they were before the call (FMI 3.0 section 4.2.1:
    /// fmi3Discard "if the FMU is in the same state as before the call"), in
    /// stepMode, with `lastSuccessfulTime = t`: the importer may retry a
    /// smaller step from `t`, or restore a state. Where the model failed is
    /// in the log. An error moves the instance to the error state.
    pub fn finish_step(
        &mut self,
        t: f64,
        end: f64,
        outcome: StepOutcome,
    ) -> (fmi3Status, StepReport) {
        const F: &str = "fmi3DoStep";
        let start = self.step_start.take();
        match outcome {
            StepOutcome::Done => (fmi3Status::fmi3OK, Self::report(end)),
            StepOutcome::Discard { reached, reason } => {
                if let Some(s) = start {
                    self.data.model.rollback(s.checkpoint);
                    self.data.time = s.time;
                    self.data.last_successful_time = s.last_successful_time;
                }
                self.data.state = MachineState::StepMode;
                let now = self.data.time;
                self.log().log(
                    fmi_unit::Status::Discard,
                    LOG_DISCARD,
                    &format!(
                        "{F}: step from {t} to {end} discarded (the model failed at t = {reached}): {reason}; the unit is back at t = {now}, as before the call"
                    ),
                );
                (fmi3Status::fmi3Discard, Self::report(now))
            }
            StepOutcome::Error(e) => {
                self.data.state = MachineState::Error;
                let now = self.data.time;
                (self.error(F, &e), Self::report(now))
            }
        }
    }

    /// The inner points of the step to `end` at which the importer's
    /// intermediate-update callback is called, if the importer gave one and
    /// the unit has inputs to set there (FMI 3.0 section 4.3.3): the model's
    /// points strictly between now and `end`, increasing (any other is
    /// dropped). `None`: the step runs in one piece.
    pub fn intermediate_plan(&self, end: f64) -> Option<Vec<f64>> {
        if !self.intermediate_update_wanted() || M::info().intermediate_update.is_empty() {
            return None;
        }
        let now = self.data.time;
        let mut last = now;
        let inner: Vec<f64> = self
            .data
            .model
            .intermediate_points(now, end - now)
            .into_iter()
            .filter(|p| {
                let keep = *p > last && *p < end;
                if keep {
                    last = *p;
                }
                keep
            })
            .collect();
        (!inner.is_empty()).then_some(inner)
    }

    /// fmi3GetFMUState: a copy of everything but the importer's callbacks
    /// and the resources folder, which belong to the instance.
    pub fn snapshot(&self) -> Data<M> {
        self.data.clone()
    }

    /// fmi3SetFMUState: the state, from this instance or another of the same
    /// unit; this instance keeps its own resources folder and logger.
    pub fn restore(&mut self, data: &Data<M>) -> fmi3Status {
        self.data = data.clone();
        fmi3Status::fmi3OK
    }
}

/// fmi3InstantiateCoSimulation's checks: the instantiation token of this
/// binary, a resource path that is a folder, no Event Mode asked for (the
/// units declare `hasEventMode = false`; section 2.3: "The flag may only be
/// fmi3True, if hasEventMode = true, otherwise the FMU must raise an
/// error"). Gives the resources folder and the warnings to log, or the
/// reason to refuse.
pub fn check_instantiation<M: Model>(
    name_is_null: bool,
    token: Option<&str>,
    resource_path: Option<&str>,
    event_mode_used: bool,
) -> Result<(Option<PathBuf>, Vec<String>), InstantiationError> {
    let info = M::info();
    if name_is_null {
        return Err(InstantiationError::NullName);
    }
    if event_mode_used {
        return Err(InstantiationError::EventMode);
    }
    let expected = info.guid();
    match token {
        Some(g) if g == expected => {}
        Some(g) => {
            return Err(InstantiationError::Token {
                given: g.to_string(),
                expected,
            });
        }
        None => return Err(InstantiationError::NullToken),
    }
    match resource_path {
        None => Ok((
            None,
            vec!["resourcePath is NULL: table paths must be absolute".into()],
        )),
        Some(p) => {
            let dir = PathBuf::from(p);
            if dir.is_dir() {
                Ok((Some(dir), Vec::new()))
            } else {
                Err(InstantiationError::NotAFolder(p.to_string()))
            }
        }
    }
}

/// Why fmi3InstantiateCoSimulation refuses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InstantiationError {
    /// No instance name.
    #[error("instanceName is NULL")]
    NullName,
    /// Event Mode asked of a unit that has none.
    #[error(
        "eventModeUsed = fmi3True, but this unit has no Event Mode (hasEventMode = false): instantiate it with eventModeUsed = fmi3False"
    )]
    EventMode,
    /// Another build's token.
    #[error(
        "instantiationToken {given} does not match this binary's {expected}: the modelDescription.xml and the binary are from different builds"
    )]
    Token {
        /// The importer's.
        given: String,
        /// This binary's.
        expected: &'static str,
    },
    /// No token.
    #[error("instantiationToken is NULL")]
    NullToken,
    /// A resource path that is no folder.
    #[error("resourcePath '{0}' is not a folder")]
    NotAFolder(String),
}
