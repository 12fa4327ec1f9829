//! What an instance is in both versions, in safe code: the model with its
//! clock and machine state ([`Data`], what a snapshot captures), the
//! importer's logger, the resources folder, the start values of
//! `startValues.txt`, the strings a getter hands out, the rules of the calls
//! that read the same in 2.0 and 3.0 (the experiment's times, the step's
//! checks, initialization, output derivatives, reset, snapshots) and the
//! snapshot's bytes. Each version adds its value-reference index, its typed
//! getters and setters and its own rules in `fmi2::instance` and
//! `fmi3::instance`, as inherent methods of `Instance<Fmi2, M>` and
//! `Instance<Fmi3, M>`.

use fmi_unit::description::{Causality, LOG_ERROR, LOG_WARNING, Variable};
use fmi_unit::machine::Machine;
use fmi_unit::model::{Log, Model, START_VALUES_FILE, StartValue, Status, StepOutcome};
use fmi_unit::snapshot::Envelope;
use fmi_unit::{Categories, ModelInfo, Refusal, SnapshotError};
use std::ffi::{CStr, CString, c_char};
use std::path::{Path, PathBuf};

/// Relative slack when comparing communication times, s per s: a step's
/// `t` farther than this from the unit's clock is refused.
pub const TIME_SLACK: f64 = 1e-9;

/// Relative slack within which a step's `t` is the unit's own clock (the
/// anchor rule of [`Instance::check_step`]), s per s: a hundredth of
/// [`TIME_SLACK`], and more than the sum of the steps of a 25-s flight
/// drifts from `k·H` (at most 3e-13 at H = 1 ms, 1.8e-12 at 0.1 ms).
pub const ANCHOR_SLACK: f64 = 1e-11;

/// A step [`Instance::check_step`] accepted: from `from` (the unit's clock,
/// or the importer's time where the anchor rule does not apply) over `h`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// Where the step starts, s.
    pub from: f64,
    /// Its size, s (the importer's, as given).
    pub h: f64,
    /// Where the importer's step ends as it computes it, `t + h`: what
    /// `lastSuccessfulTime` reports after a whole step (an importer may
    /// compare it with its own `t + h` to the bit), a few ulp at most from
    /// [`Step::end`].
    pub asked: f64,
}

impl Step {
    /// Where it ends, `from + h`: the same sum the model makes.
    pub fn end(&self) -> f64 {
        self.from + self.h
    }
}

/// One FMI version, as the shared code sees it: its status type, its
/// machine, what it adds to an instance, and the names its messages use.
pub trait Version: Sized + 'static {
    /// `fmi2Status` or `fmi3Status`.
    type Status: Copy + PartialEq + std::fmt::Debug + From<Status>;
    /// The version's machine state.
    type State: Machine;
    /// What an instance of this version holds besides the shared parts (its
    /// value-reference index, the step under way, ...).
    type Extra<M: Model>;
    /// The magic bytes of the version's snapshots (the other version refuses
    /// them: the machine states differ).
    const MAGIC: &'static [u8; 8];
    /// The instantiation function (start values are applied there).
    const INSTANTIATE: &'static str;
    /// The function that sets the experiment's times.
    const SETS_EXPERIMENT: &'static str;
    /// The function that ends initialization.
    const EXIT_INITIALIZATION: &'static str;
    /// The function that sets the log categories.
    const SET_DEBUG_LOGGING: &'static str;
    /// The state between Enter- and ExitInitializationMode.
    const INITIALIZATION: Self::State;
    /// The state after a successful initialization.
    const READY: Self::State;
    /// The state after Terminate.
    const TERMINATED: Self::State;
    /// The function that frees an instance.
    const FREE_INSTANCE: &'static str;
    /// The standard's name of the snapshot type (`FMUstate`, `FMUState`).
    const FMU_STATE: &'static str;
    /// The function that gives a snapshot's serialized size.
    const SERIALIZED_SIZE: &'static str;
    /// The standard's names of the getters' and setters' arguments: the
    /// length of the arrays, the value references, the values, the orders.
    const ARRAY_LENGTH: &'static str;
    /// See [`Version::ARRAY_LENGTH`].
    const VR_ARRAY: &'static str;
    /// See [`Version::ARRAY_LENGTH`].
    const VALUE_ARRAY: &'static str;
    /// See [`Version::ARRAY_LENGTH`] (the array's name without `[]`).
    const VALUES: &'static str;
    /// See [`Version::ARRAY_LENGTH`].
    const ORDER_ARRAY: &'static str;

    /// Why a function the state table allows in no state is not provided.
    fn not_provided(function: &str) -> &'static str;

    /// The extra parts of a new instance of a unit of `info`.
    fn extra<M: Model>(info: &'static ModelInfo) -> Self::Extra<M>;

    /// Sets a start value of `startValues.txt` with the version's setter
    /// (and so its rules); whether it was taken.
    fn set_start<M: Model>(
        inst: &mut Instance<Self, M>,
        v: &'static Variable,
        value: StartValue<'_>,
    ) -> bool;
}

/// What a snapshot captures: everything but the importer's callbacks.
#[derive(Debug, Clone)]
pub struct Data<S, M> {
    /// Machine state.
    pub state: S,
    /// The model.
    pub model: M,
    /// Current time, s.
    pub time: f64,
    /// Experiment start, s.
    pub start_time: f64,
    /// Experiment stop, if defined, s.
    pub stop_time: Option<f64>,
    /// Last time a step ended successfully, s.
    pub last_successful_time: f64,
}

impl<S: Machine, M: Model> Data<S, M> {
    fn new(model: M) -> Self {
        Data {
            state: S::INSTANTIATED,
            model,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
        }
    }
}

/// Sends one message to the importer: status, category, text (the C
/// strings outlive the call). Made by `ffi` around the importer's callback.
pub type Emit = Box<dyn Fn(Status, &CStr, &CStr)>;

/// The importer's logger and the enabled categories.
pub struct Logger {
    emit: Emit,
    categories: Categories,
}

impl Logger {
    /// A logger that sends through `emit` the categories enabled for a unit
    /// of `info` (all of them with `logging_on`; errors always).
    pub fn new(emit: Emit, logging_on: bool, info: &'static ModelInfo) -> Self {
        Logger {
            emit,
            categories: Categories::new(info, logging_on),
        }
    }
}

/// The logger as the model sees it.
pub struct InstanceLog<'a> {
    logger: &'a Logger,
}

impl Log for InstanceLog<'_> {
    fn enabled(&self, category: &str) -> bool {
        self.logger.categories.enabled(category)
    }

    fn log(&self, status: Status, category: &str, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let cat = CString::new(category).unwrap_or_default();
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        (self.logger.emit)(status, &cat, &msg);
    }
}

/// One instance of a unit, in version `V`.
pub struct Instance<V: Version, M: Model> {
    /// The model and its machine state.
    pub data: Data<V::State, M>,
    logger: Logger,
    resources: Option<PathBuf>,
    strings: Vec<CString>,
    /// What version `V` adds.
    pub extra: V::Extra<M>,
}

impl<V: Version, M: Model> Instance<V, M> {
    /// A new instance. If the resources folder holds a file
    /// [`START_VALUES_FILE`], its `name = value` lines replace the start
    /// values of those parameters (a way to ship variants of a unit with
    /// other defaults, e.g. the cross-check cases); a line that names no
    /// parameter or holds no valid value is reported as a warning and
    /// ignored.
    pub fn new(logger: Logger, resources: Option<PathBuf>) -> Self {
        let mut inst = Instance {
            data: Data::new(M::new()),
            logger,
            resources,
            strings: Vec::new(),
            extra: V::extra::<M>(M::info()),
        };
        inst.apply_start_values();
        inst
    }

    fn apply_start_values(&mut self) {
        let Some(path) = self.resources.as_ref().map(|r| r.join(START_VALUES_FILE)) else {
            return;
        };
        let Ok(text) = std::fs::read_to_string(&path) else {
            return;
        };
        for (n, line) in fmi_unit::start_values(M::info(), &text) {
            let problem = match line {
                Err(e) => Some(e.to_string()),
                Ok((v, value)) => (!V::set_start(self, v, value)).then(|| {
                    Refusal::StartValue {
                        name: v.name,
                        value: format!("{value:?}"),
                    }
                    .to_string()
                }),
            };
            if let Some(p) = problem {
                self.warning(
                    V::INSTANTIATE,
                    format!("{}, line {n}: {p}; ignored", path.display()),
                );
            }
        }
    }

    /// The model's logger.
    pub fn log(&self) -> InstanceLog<'_> {
        InstanceLog {
            logger: &self.logger,
        }
    }

    /// Logs an error of function `func` (category `logStatusError`) and
    /// gives the status to return.
    pub fn error(&self, func: &str, message: impl std::fmt::Display) -> V::Status {
        self.log()
            .log(Status::Error, LOG_ERROR, &format!("{func}: {message}"));
        V::Status::from(Status::Error)
    }

    /// Logs a warning of function `func` (category `logStatusWarning`).
    pub fn warning(&self, func: &str, message: impl std::fmt::Display) {
        self.log()
            .log(Status::Warning, LOG_WARNING, &format!("{func}: {message}"));
    }

    /// The status of a call that succeeded.
    pub fn ok(&self) -> V::Status {
        V::Status::from(Status::Ok)
    }

    /// The resources directory.
    pub fn resources(&self) -> Option<&Path> {
        self.resources.as_deref()
    }

    /// SetDebugLogging with category names already read.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> V::Status {
        match self.logger.categories.set(on, names) {
            None => self.ok(),
            Some(w) => {
                self.warning(V::SET_DEBUG_LOGGING, &w);
                V::Status::from(Status::Warning)
            }
        }
    }

    /// The experiment's start and optional stop time, checked; the clock
    /// at the start.
    pub fn set_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), V::Status> {
        if let Err(e) = fmi_unit::check_experiment(start, stop) {
            return Err(self.error(V::SETS_EXPERIMENT, &e));
        }
        let d = &mut self.data;
        d.start_time = start;
        d.time = start;
        d.last_successful_time = start;
        d.stop_time = stop;
        Ok(())
    }

    /// Whether `v` may be set in the current state, by its causality (the
    /// rule both versions share; each adds its own before it): outputs
    /// never; inputs in every state that allows a set (more lenient than
    /// 2.0's table, which allows them from initialization mode on);
    /// parameters only before ExitInitializationMode (every parameter is
    /// fixed: [`fmi_unit::ModelInfo::check`] refuses another).
    pub fn causality_allows(&self, v: &Variable) -> Result<(), Refusal> {
        let s = self.data.state;
        match v.causality {
            Causality::Output => Err(Refusal::Output(v.name)),
            Causality::Input => Ok(()),
            Causality::Parameter
                if s == <V::State as Machine>::INSTANTIATED || s == V::INITIALIZATION =>
            {
                Ok(())
            }
            Causality::Parameter => Err(Refusal::Fixed {
                name: v.name,
                until: V::EXIT_INITIALIZATION,
                state: s.name(),
            }),
        }
    }

    /// ExitInitializationMode: the model validates its parameters and loads
    /// its tables (relative paths against this instance's resources folder);
    /// on to the version's ready state. On failure the model is left as it
    /// was and the instance is in the error state.
    pub fn exit_initialization(&mut self) -> V::Status {
        let start = self.data.start_time;
        let mut model = self.data.model.clone();
        match model.exit_initialization(start, self.resources(), &self.log()) {
            Ok(()) => {
                self.data.model = model;
                self.data.state = V::READY;
                self.ok()
            }
            Err(e) => {
                self.data.state = <V::State as Machine>::ERROR;
                self.error(V::EXIT_INITIALIZATION, &e)
            }
        }
    }

    /// A DoStep's arguments: `t` must be the current time (to a relative
    /// [`TIME_SLACK`]), `h` finite and positive, and the step must not pass
    /// the stop time. Gives the step, or why not.
    ///
    /// **The anchor rule**: a `t` within [`ANCHOR_SLACK`] of the unit's
    /// clock means the clock: the step starts there, not at `t`, and ends
    /// at `clock + h`. A loop that computes `t = k·H`, or sums H in another
    /// order, lands a few ulp off the unit's own sum, and taken as it comes
    /// that `t` would move every step's end by those ulp; anchored, the
    /// unit's grid is its own sums of the steps asked for, and a model that
    /// prepared the next step (RocketGuidance's look-ahead for `beta_hold`,
    /// to `clock + H`) finds its end again. A `t` farther off (but within
    /// [`TIME_SLACK`]) is taken as it comes: so the clock never drifts from
    /// the importer's by more than [`ANCHOR_SLACK`], however long the run.
    /// After a state restore the clock is the snapshot's. The last
    /// successful time a whole step reports is the importer's `t + h`
    /// ([`Step::asked`]).
    pub fn check_step(&self, t: f64, h: f64) -> Result<Step, StepRefusal> {
        let now = self.data.time;
        let slack = TIME_SLACK * now.abs().max(1.0);
        if !(h.is_finite() && h > 0.0) {
            return Err(StepRefusal::StepSize(h));
        }
        if !t.is_finite() || (t - now).abs() > slack {
            return Err(StepRefusal::Time {
                expected: now,
                was: t,
            });
        }
        let from = if (t - now).abs() <= ANCHOR_SLACK * now.abs().max(1.0) {
            now
        } else {
            t
        };
        let step = Step {
            from,
            h,
            asked: t + h,
        };
        let end = step.end();
        if let Some(stop) = self.data.stop_time
            && end > stop + TIME_SLACK * stop.abs().max(1.0)
        {
            return Err(StepRefusal::PastStop {
                end,
                stop,
                set_by: V::SETS_EXPERIMENT,
            });
        }
        Ok(step)
    }

    /// The model and the logger, borrowed apart (for a step: the model's
    /// `do_step` takes the logger while the model is borrowed mutably).
    pub fn model_and_log(&mut self) -> (&mut M, InstanceLog<'_>) {
        (
            &mut self.data.model,
            InstanceLog {
                logger: &self.logger,
            },
        )
    }

    /// The model over a step [`Instance::check_step`] accepted; on success
    /// the instance is at its end.
    pub fn advance(&mut self, step: Step) -> StepOutcome {
        let (model, log) = self.model_and_log();
        let outcome = model.do_step(step.from, step.h, &log);
        if outcome == StepOutcome::Done {
            self.data.time = step.end();
            self.data.last_successful_time = step.asked;
        }
        outcome
    }

    /// The model from the current time to the inner point `to` of a step
    /// taken in pieces (FMI 3.0's intermediate updates): over `to − now`.
    pub fn advance_to(&mut self, to: f64) -> StepOutcome {
        let now = self.data.time;
        let (model, log) = self.model_and_log();
        let outcome = model.do_step(now, to - now, &log);
        if outcome == StepOutcome::Done {
            self.data.time = to;
            self.data.last_successful_time = to;
        }
        outcome
    }

    /// The strings of `vrs` (already checked), as C strings that live until
    /// the next call.
    pub fn strings(&mut self, vrs: &[u32]) -> Vec<*const c_char> {
        self.strings = vrs
            .iter()
            .map(|vr| {
                CString::new(self.data.model.get_string(*vr).replace('\0', " ")).unwrap_or_default()
            })
            .collect();
        self.strings.iter().map(|s| s.as_ptr()).collect()
    }

    /// GetOutputDerivatives: every `(vr, order)` is checked first (`real`
    /// finds the Real variable of a value reference in the version's index;
    /// it must be an output, and `order` one the unit provides, 1 <= order
    /// <= maxOutputDerivativeOrder), then all are written.
    pub fn output_derivatives(
        &self,
        func: &str,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
        real: impl Fn(u32) -> Result<&'static Variable, Refusal>,
    ) -> V::Status {
        for (vr, order) in vrs.iter().zip(orders) {
            let checked = real(*vr).and_then(|v| {
                fmi_unit::output_derivative(&self.data.model, v, *order)?;
                Ok(())
            });
            if let Err(e) = checked {
                return self.error(func, &e);
            }
        }
        for ((vr, order), o) in vrs.iter().zip(orders).zip(out) {
            *o = self
                .data
                .model
                .output_derivative(*vr, *order)
                .unwrap_or(f64::NAN);
        }
        self.ok()
    }

    /// Reset: back to the start values, as after instantiation
    /// (`startValues.txt` applied again).
    pub fn reset(&mut self) -> V::Status {
        self.data = Data::new(M::new());
        self.apply_start_values();
        self.ok()
    }

    /// Terminate.
    pub fn terminate(&mut self) -> V::Status {
        self.data.state = V::TERMINATED;
        self.ok()
    }

    /// GetFMUState: a copy of everything but the importer's callbacks and
    /// the resources folder, which belong to the instance.
    pub fn snapshot(&self) -> Data<V::State, M> {
        self.data.clone()
    }

    /// SetFMUState: the state, from this instance or another of the same
    /// unit; this instance keeps its own resources folder and logger.
    pub fn restore(&mut self, data: &Data<V::State, M>) -> V::Status {
        self.data = data.clone();
        self.ok()
    }
}

/// A snapshot as bytes, in the envelope of [`fmi_unit::snapshot`] with the
/// version's magic.
pub fn serialize<V: Version, M: Model>(data: &Data<V::State, M>) -> Vec<u8> {
    fmi_unit::snapshot::serialize::<M>(
        V::MAGIC,
        &Envelope {
            state: data.state.to_u8(),
            time: data.time,
            start_time: data.start_time,
            stop_time: data.stop_time,
            last_successful_time: data.last_successful_time,
        },
        &data.model,
    )
}

/// Reads what [`serialize`] wrote; refuses truncated, corrupted,
/// other-version, other-layer and other-unit byte strings with a message
/// that says which.
pub fn deserialize<V: Version, M: Model>(bytes: &[u8]) -> Result<Data<V::State, M>, SnapshotError> {
    let (e, model) = fmi_unit::snapshot::deserialize::<M>(V::MAGIC, bytes)?;
    Ok(Data {
        state: <V::State as Machine>::from_u8(e.state)
            .ok_or(SnapshotError::UnknownState(e.state))?,
        model,
        time: e.time,
        start_time: e.start_time,
        stop_time: e.stop_time,
        last_successful_time: e.last_successful_time,
    })
}

/// Why a DoStep is refused before the model runs (both versions).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepRefusal {
    /// A step size that is not finite and positive.
    #[error("communicationStepSize = {0} must be finite and > 0")]
    StepSize(f64),
    /// Not the current time.
    #[error("expected currentCommunicationPoint = {expected} but was {was}")]
    Time {
        /// The instance's time, s.
        expected: f64,
        /// The importer's, s.
        was: f64,
    },
    /// A step past the experiment's stop time.
    #[error("the step to {end} passes the stop time {stop} set by {set_by}")]
    PastStop {
        /// Where the step would end, s.
        end: f64,
        /// The stop time, s.
        stop: f64,
        /// The function that set it.
        set_by: &'static str,
    },
}

/// A GUID (2.0) or instantiation token (3.0) refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TokenError {
    /// Another build's.
    #[error(
        "{name} {given} does not match this binary's {expected}: the modelDescription.xml and the binary are from different builds"
    )]
    Mismatch {
        /// The version's name for it (`GUID`, `instantiationToken`).
        name: &'static str,
        /// The importer's.
        given: String,
        /// This binary's.
        expected: &'static str,
    },
    /// None given.
    #[error("{0} is NULL")]
    Null(&'static str),
}

/// The instantiation's check of this binary's GUID, in both versions
/// (`given`, the importer's, under the argument's name `argument`; `name`,
/// the version's name for it).
pub fn check_token(
    info: &'static ModelInfo,
    given: Option<&str>,
    (name, argument): (&'static str, &'static str),
) -> Result<(), TokenError> {
    let expected = info.guid();
    match given {
        Some(g) if g == expected => Ok(()),
        Some(g) => Err(TokenError::Mismatch {
            name,
            given: g.to_string(),
            expected,
        }),
        None => Err(TokenError::Null(argument)),
    }
}
