//! The unit's side of the contract: what a model implements ([`Model`]),
//! where it logs ([`Log`]) and how a step ends ([`StepOutcome`]). Nothing
//! here is of one FMI version: the FMI 2.0 and 3.0 layers check value
//! references, types, the state machine and the set rules, then call these.

use crate::description::{Causality, Kind, ModelInfo, Variable};
use crate::error::{DerivativeError, ExperimentError, StartValueError};
use std::path::Path;

/// A file in the resources folder whose `name = value` lines replace start values.
pub const START_VALUES_FILE: &str = "startValues.txt";

/// The status of a log message; the same numbers as `fmi2Status` and
/// `fmi3Status` (OK 0 to Fatal 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// Information.
    Ok = 0,
    /// Something the user should know; the call succeeded.
    Warning = 1,
    /// A step not completed.
    Discard = 2,
    /// A failed call.
    Error = 3,
    /// The instance is beyond use.
    Fatal = 4,
}

/// Where the model sends messages.
pub trait Log {
    /// Whether messages of `category` reach the importer (check before
    /// formatting a debug message, so that a quiet step allocates nothing).
    fn enabled(&self, category: &str) -> bool;
    /// Sends one message.
    fn log(&self, status: Status, category: &str, message: &str);
}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The whole step was done.
    Done,
    /// Only part of it: the model stands at `reached` (its last good point;
    /// FMI 3.0 then puts it back where the step started, [`Model::rollback`]).
    Discard {
        /// Time reached, s (absolute, the importer's clock).
        reached: f64,
        /// Why, with the numbers.
        reason: String,
    },
    /// The step failed and the model cannot go on.
    Error(String),
}

/// What a unit implements: a safe, FMI-free contract. The layer checks value
/// references, types, the state machine and the set rules before calling it.
pub trait Model: Clone + Send + 'static {
    /// The unit's description (variables, units, log categories).
    fn info() -> &'static ModelInfo;
    /// A fresh instance with the start values. (The resources folder belongs
    /// to the instance, not to the model's state: it is passed to
    /// [`Model::exit_initialization`], so that a state restored from another
    /// instance reads this instance's files.)
    fn new() -> Self;
    /// A Real variable (called only with a valid Real value reference).
    fn get_real(&self, vr: u32) -> f64;
    /// An Integer or Enumeration variable.
    fn get_integer(&self, vr: u32) -> i32;
    /// A String variable.
    fn get_string(&self, vr: u32) -> &str;
    /// A Boolean variable (the units' Booleans are outputs; a unit without
    /// any need not implement it).
    fn get_boolean(&self, vr: u32) -> bool {
        let _ = vr;
        false
    }
    /// Sets a Real parameter or input (values are checked at initialization
    /// and at each step).
    fn set_real(&mut self, vr: u32, value: f64);
    /// Sets an Integer or Enumeration parameter (enumeration values are checked
    /// against the declared items by the layer).
    fn set_integer(&mut self, vr: u32, value: i32);
    /// Sets a String parameter.
    fn set_string(&mut self, vr: u32, value: &str);
    /// Leaves initialization mode at `start_time`: validate, load (relative
    /// file names against `resources`, the instance's unpacked `resources/`
    /// folder, if the importer gave one), compute the initial outputs. An
    /// error message names the variable or file at fault.
    fn exit_initialization(
        &mut self,
        start_time: f64,
        resources: Option<&Path>,
        log: &impl Log,
    ) -> Result<(), Self::Error>;
    /// Why the model refuses its parameters, its files or a saved state:
    /// the message names the variable or file at fault (the layers log it).
    type Error: std::error::Error + Send + Sync + 'static;
    /// Advances from `t` (the instance's current time) by `h`.
    fn do_step(&mut self, t: f64, h: f64, log: &impl Log) -> StepOutcome;
    /// What a step changes (the solver's state and the inputs a step may
    /// take), copied without allocating: FMI 3.0 puts it back when a step is
    /// discarded, so that the unit is as before the call
    /// ([`Model::rollback`]).
    type Checkpoint: Send + 'static;
    /// The checkpoint of the model as it is (called before each FMI 3.0
    /// step; must not allocate).
    fn checkpoint(&self) -> Self::Checkpoint;
    /// Puts the model back to `checkpoint`: every variable, the solver and
    /// its time as they were when it was taken.
    fn rollback(&mut self, checkpoint: Self::Checkpoint);
    /// The `order`-th time derivative (1 ..= the info's
    /// `max_output_derivative_order`) of the Real output `vr` at the
    /// current communication point; `None` where the unit provides none for
    /// this variable (the layer refuses the call, naming it).
    fn output_derivative(&self, _vr: u32, _order: i32) -> Option<f64> {
        None
    }
    /// Whether the Real input `vr` takes an `order`-th derivative (the
    /// layer checks `can_interpolate_inputs` first, and calls
    /// [`Model::set_input_derivative`] only when every pair of the call is
    /// accepted).
    fn interpolates(_vr: u32, _order: i32) -> bool {
        false
    }
    /// Sets the `order`-th derivative of the Real input `vr` for the next
    /// step (called only for pairs [`Model::interpolates`] accepts).
    fn set_input_derivative(&mut self, _vr: u32, _order: i32, _value: f64) {}
    /// The points of a step from `t` over `h` (absolute times, increasing,
    /// the last `t + h`) between which the model can take new inputs: FMI
    /// 3.0's intermediate update, for the inputs of
    /// [`ModelInfo::intermediate_update`]. Stepping from point to point with
    /// [`Model::do_step`], inputs unchanged, must give the bits of the one
    /// step. The default: the end only.
    fn intermediate_points(&self, t: f64, h: f64) -> Vec<f64> {
        vec![t + h]
    }
    /// The length of the array dimension `vr` (a [`ModelInfo::dimensions`]
    /// value reference; FMI 3.0 only).
    fn dimension(&self, _vr: u32) -> u64 {
        0
    }
    /// Sets the array dimension `vr` (in configuration mode); the arrays of
    /// that dimension then hold `n` values that must all be set.
    fn set_dimension(&mut self, _vr: u32, _n: u64) {}
    /// The values of the array parameter `vr` (a [`ModelInfo::arrays`]
    /// value reference), as many as its dimension says.
    fn real_array(&self, _vr: u32) -> &[f64] {
        &[]
    }
    /// Sets the array parameter `vr` (the layer has checked that `values`
    /// has its dimension's length).
    fn set_real_array(&mut self, _vr: u32, _values: &[f64]) {}
    /// The model's part of a serialized snapshot.
    fn to_bytes(&self) -> Vec<u8>;
    /// The inverse of [`Model::to_bytes`]; refuses what it did not write.
    fn from_bytes(bytes: &[u8]) -> Result<Self, Self::Error>;
}

/// A start value of [`START_VALUES_FILE`], typed by its parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StartValue<'a> {
    /// For a Real parameter.
    Real(f64),
    /// For an Integer or Enumeration parameter.
    Integer(i32),
    /// For a String parameter.
    String(&'a str),
}

/// One line of a [`START_VALUES_FILE`]: the parameter and its value, or why not.
pub type StartLine<'a> = Result<(&'static Variable, StartValue<'a>), StartValueError>;

/// The `name = value` lines of a [`START_VALUES_FILE`] (blank lines and
/// `#` comments skipped): for each, its line number (from 1) and the
/// parameter with its typed value, or why the line cannot be used. The layer
/// then sets each value through its own set rules.
pub fn start_values<'a>(info: &'static ModelInfo, text: &'a str) -> Vec<(usize, StartLine<'a>)> {
    let one = |line: &'a str| -> StartLine<'a> {
        let (name, value) = line.split_once('=').ok_or(StartValueError::Syntax)?;
        let (name, value) = (name.trim(), value.trim());
        let v = info
            .variables
            .iter()
            .find(|v| v.name == name && v.causality == Causality::Parameter)
            .ok_or_else(|| StartValueError::NotAParameter(name.to_string()))?;
        let bad = || StartValueError::Value {
            name: v.name,
            value: value.to_string(),
        };
        let typed = match v.kind {
            Kind::Real { .. } => StartValue::Real(value.parse().map_err(|_| bad())?),
            Kind::Integer { .. } | Kind::Enumeration { .. } => {
                StartValue::Integer(value.parse().map_err(|_| bad())?)
            }
            Kind::String { .. } => StartValue::String(value),
            // No unit has a Boolean parameter (its Booleans are outputs).
            Kind::Boolean { .. } => return Err(bad()),
        };
        Ok((v, typed))
    };
    text.lines()
        .enumerate()
        .map(|(n, l)| (n + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
        .map(|(n, l)| (n, one(l)))
        .collect()
}

/// Which log categories reach the importer: its `loggingOn` and the
/// selection of `fmi2SetDebugLogging` / `fmi3SetDebugLogging`. Errors
/// ([`crate::description::LOG_ERROR`]) always do: the importer must be able
/// to say why a call failed.
#[derive(Debug, Clone)]
pub struct Categories {
    info: &'static ModelInfo,
    on: bool,
    /// Per category of the unit (in the order of its description).
    enabled: Vec<bool>,
}

impl Categories {
    /// All of the unit's categories selected, logging `on` or off.
    pub fn new(info: &'static ModelInfo, on: bool) -> Self {
        Categories {
            info,
            on,
            enabled: vec![true; info.log_categories.len()],
        }
    }

    /// Whether messages of `category` reach the importer. With logging off
    /// that is the error category only, and the answer needs no search (a
    /// unit asks at every step).
    pub fn enabled(&self, category: &str) -> bool {
        if category == crate::description::LOG_ERROR {
            return true;
        }
        if !self.on {
            return false;
        }
        let i = self
            .info
            .log_categories
            .iter()
            .position(|(c, _)| *c == category);
        i.is_some_and(|i| self.enabled[i])
    }

    /// Sets logging `on` with the categories `names` (none: all of them);
    /// gives the warning for the names that are no category of the unit
    /// (ignored), if any.
    pub fn set(&mut self, on: bool, names: &[&str]) -> Option<String> {
        let cats = self.info.log_categories;
        self.on = on;
        self.enabled.iter_mut().for_each(|e| *e = names.is_empty());
        let mut unknown = Vec::new();
        for n in names {
            match cats.iter().position(|(c, _)| c == n) {
                Some(i) => self.enabled[i] = true,
                None => unknown.push(*n),
            }
        }
        (!unknown.is_empty()).then(|| {
            let known: Vec<&str> = cats.iter().map(|(c, _)| *c).collect();
            format!("unknown log categories {unknown:?} ignored; the categories are {known:?}")
        })
    }
}

/// The experiment's times, as both versions check them: a finite start, a
/// stop (if any) not before it. Gives the reason to refuse.
pub fn check_experiment(start: f64, stop: Option<f64>) -> Result<(), ExperimentError> {
    if !start.is_finite() {
        return Err(ExperimentError::Start(start));
    }
    match stop {
        Some(stop) if stop.is_nan() || stop < start => Err(ExperimentError::Stop { start, stop }),
        _ => Ok(()),
    }
}

/// The `order`-th derivative of the variable `v` of `model`, or why the
/// importer cannot have it: `v` is no output, the order is outside 1 ..=
/// the unit's `maxOutputDerivativeOrder`, or the model gives none for `v`.
/// Both layers' output-derivative functions check each request with it.
pub fn output_derivative<M: Model>(
    model: &M,
    v: &Variable,
    order: i32,
) -> Result<f64, DerivativeError> {
    let max = M::info().max_output_derivative_order;
    if v.causality != Causality::Output {
        return Err(DerivativeError::NotAnOutput(v.name));
    }
    if !(1..=max as i32).contains(&order) {
        return Err(DerivativeError::Order {
            name: v.name,
            order,
            max,
        });
    }
    model
        .output_derivative(v.vr, order)
        .ok_or(DerivativeError::Unavailable(v.name))
}
