//! The Co-Simulation rules of FMI 3.0, in safe code: what each function does
//! once [`crate::ffi::fmi3`] has checked the instance pointer, the state machine
//! and the argument pointers. The policy is the FMI 2.0 layer's (see
//! `fmi_export::fmi2::cosim`): a call refused for its arguments or its place in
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
//!   [`Model::intermediate_points`] ([`do_step`], [`Instance::intermediate_plan`];
//!   `ffi` gives the instance and calls the importer's callback, through
//!   [`Reentry`]);
//! * the status functions of 2.0 are gone (`lastSuccessfulTime` replaces
//!   fmi2GetRealStatus).

use crate::fmi3::instance::{Instance, Model, StepOutcome, StepStart};
use crate::fmi3::state::MachineState;
use crate::fmi3::types::*;
use fmi_unit::Log;
use fmi_unit::description::LOG_DISCARD;
use std::path::PathBuf;

pub use crate::instance::{ANCHOR_SLACK, Step, TIME_SLACK};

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
        if let Err(s) = self.set_experiment(start, stop) {
            return s;
        }
        self.data.state = MachineState::InitializationMode;
        fmi3Status::fmi3OK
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

    /// fmi3DoStep from `t` over `h` in one piece, for an importer that
    /// takes no intermediate updates ([`do_step`] runs the pieces): `t` must
    /// be the current time (to a relative [`TIME_SLACK`]), `h` finite and
    /// positive, and the step must not pass the stop time. The report is
    /// written for every status but `fmi3Error`'s refusals, where
    /// `lastSuccessfulTime` is the current time and nothing moved.
    pub fn do_step(&mut self, t: f64, h: f64) -> (fmi3Status, StepReport) {
        match self.begin_step(t, h) {
            Err(refused) => refused,
            Ok(step) => {
                let outcome = self.advance(step);
                self.finish_step(t, step.asked, outcome)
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

    /// fmi3DoStep's checks; gives the step, or the refusal with
    /// its report. An accepted step takes the model's checkpoint, for a
    /// discard to put back.
    pub fn begin_step(&mut self, t: f64, h: f64) -> Result<Step, (fmi3Status, StepReport)> {
        let step = match self.check_step(t, h) {
            Ok(step) => step,
            Err(e) => {
                let now = self.data.time;
                return Err((self.error("fmi3DoStep", e), Self::report(now)));
            }
        };
        let now = self.data.time;
        self.extra.step_start = Some(StepStart {
            checkpoint: self.data.model.checkpoint(),
            time: now,
            last_successful_time: self.data.last_successful_time,
        });
        Ok(step)
    }

    /// The status and report of a step from `t` to `end` (the importer's
    /// `t + h`, [`Step::asked`]) that ended with `outcome`. A discarded step puts the model, its time and every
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
        let start = self.extra.step_start.take();
        match outcome {
            StepOutcome::Done => {
                self.data.last_successful_time = end;
                (fmi3Status::fmi3OK, Self::report(end))
            }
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
}

/// How fmi3DoStep reaches its instance while the importer may call back
/// into the unit: `ffi` implements it with the instance pointer and the
/// panic guard, so that no reference to the instance lives across the
/// importer's callback.
pub trait Reentry<M: Model> {
    /// Runs `body` on the instance, if the machine is in one of `mask`'s
    /// states (else the refusal of `func`).
    fn enter(
        &mut self,
        func: &'static str,
        mask: u16,
        body: impl FnOnce(&mut Instance<M>) -> fmi3Status,
    ) -> fmi3Status;

    /// Calls the importer's intermediate-update callback at `tau` (FMI 3.0
    /// section 4.2.2: the unit may be read, and its intermediate inputs set,
    /// from inside it).
    fn intermediate_update(
        &mut self,
        callback: (fmi3IntermediateUpdateCallback, fmi3InstanceEnvironment),
        tau: f64,
    );
}

/// fmi3DoStep from `t` over `h`: the checks (`null_out` names the first
/// NULL out-argument, if any), then the step in one piece, or, if the
/// importer takes intermediate updates, piece by piece between the model's
/// [`Model::intermediate_points`] with the importer's callback at each inner
/// point, in `intermediateUpdateMode` (where only the inputs of the unit's
/// `intermediate_update` list can be set and no step, reset, state restore
/// or free is allowed). Gives the status and, unless the call was refused
/// before the step, the report for the out-arguments.
pub fn do_step<M: Model>(
    unit: &mut impl Reentry<M>,
    t: f64,
    h: f64,
    null_out: Option<&'static str>,
) -> (fmi3Status, Option<StepReport>) {
    const F: &str = "fmi3DoStep";
    const STEP: u16 = crate::fmi3::state::mask_of(F);
    const UPDATE: u16 = MachineState::IntermediateUpdateMode.bit();
    let mut report = None;
    let mut plan = None;
    let status = unit.enter(F, STEP, |inst| {
        if let Some(what) = null_out {
            return inst.error(F, format!("{what} is NULL"));
        }
        let step = match inst.begin_step(t, h) {
            Ok(step) => step,
            Err((s, r)) => {
                report = Some(r);
                return s;
            }
        };
        let end = step.end();
        match (inst.intermediate_plan(end), inst.extra.update) {
            (Some(points), Some(callback)) => {
                plan = Some((points, end, step.asked, callback));
                fmi3Status::fmi3OK
            }
            _ => {
                let outcome = inst.advance(step);
                let (s, r) = inst.finish_step(t, step.asked, outcome);
                report = Some(r);
                s
            }
        }
    });
    let Some((points, end, asked, callback)) = plan else {
        return (status, report);
    };
    for tau in points.iter().copied().chain([end]) {
        let mut piece = None;
        let s = unit.enter(F, STEP, |inst| {
            let outcome = inst.advance_to(tau);
            if outcome == StepOutcome::Done && tau < end {
                inst.data.state = MachineState::IntermediateUpdateMode;
                return fmi3Status::fmi3OK;
            }
            let (s, r) = inst.finish_step(t, asked, outcome);
            piece = Some(r);
            s
        });
        if piece.is_some() || s != fmi3Status::fmi3OK {
            return (s, piece);
        }
        unit.intermediate_update(callback, tau);
        unit.enter(F, UPDATE, |inst| {
            inst.data.state = MachineState::StepMode;
            fmi3Status::fmi3OK
        });
    }
    // The last piece ends at `end` and always reports.
    (status, report)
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
    crate::instance::check_token(info, token, ("instantiationToken", "instantiationToken"))?;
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
    /// Not this binary's GUID.
    #[error(transparent)]
    Token(#[from] crate::instance::TokenError),
    /// A resource path that is no folder.
    #[error("resourcePath '{0}' is not a folder")]
    NotAFolder(String),
}
