//! # The closed loop without FMI: RocketGuidance commanding RocketPlant
//!
//! The two units' models ([`RocketGuidance`], [`RocketPlant`]) under a
//! fixed-step Jacobi master of step H, called as an FMI master calls them
//! through the C functions (fmpy's loop in `fmu-test/rocketsim.py`, the
//! SSP of `write_ssp`): start values set by the variables' names, the end of
//! initialization at t = 0, then at each communication point t_k the
//! guidance's command (`beta_hold` or `beta`) into the plant's `beta`, the
//! plant's `x`, `V`, `deviation`, `gamma` into the guidance's `x_in`,
//! `V_in`, `deviation_in`, `gamma_in`, the time-varying inputs of the
//! point, and both units step from t_k to t_k + H. The units' clocks are
//! the master's sums of H, as the FMI layer's anchor rule makes them under
//! a master that computes t_k = k·H: the numbers are the FMUs' under fmpy
//! (the Python package's test compares them).
//!
//! The Python package's `closed_loop` is [`run`]; the physics is the
//! units', this crate knows only their variables' names ([`fmi_unit`]'s
//! descriptions).

use fmi_unit::description::{Causality, Kind, ModelInfo, Variable};
use fmi_unit::{Log, Model, Status, StepOutcome};
pub use rocket_guidance_unit::RocketGuidance;
pub use rocket_plant_unit::RocketPlant;
use std::cell::RefCell;
use std::path::{Path, PathBuf};

mod resources;
pub use resources::bundled_resources;

/// A start value, as a user writes it.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A Real; also an Enumeration's or Integer's value if it is whole.
    Real(f64),
    /// An Integer or an Enumeration's value.
    Integer(i64),
    /// A String, or an Enumeration's item by name.
    Text(String),
}

/// Which of the guidance's outputs drives the plant's `beta`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Command {
    /// `beta_hold`: the mean of the command over the coming step (what a
    /// zero-order hold should be given; the guide's recommendation).
    BetaHold,
    /// `beta`: the command at the communication point (it lags by half a
    /// step under a hold).
    Beta,
}

impl Command {
    /// The guidance output's name.
    pub fn name(self) -> &'static str {
        match self {
            Command::BetaHold => "beta_hold",
            Command::Beta => "beta",
        }
    }
}

/// One of the two units.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// RocketGuidance.
    Guidance,
    /// RocketPlant.
    Plant,
}

impl Unit {
    /// The unit's model identifier.
    pub fn name(self) -> &'static str {
        self.info().model_identifier
    }

    fn info(self) -> &'static ModelInfo {
        match self {
            Unit::Guidance => RocketGuidance::info(),
            Unit::Plant => RocketPlant::info(),
        }
    }

    /// The variables a master may set: parameters and inputs, in the
    /// description's order.
    pub fn settable(self) -> impl Iterator<Item = &'static Variable> {
        self.info()
            .variables
            .iter()
            .filter(|v| v.causality != Causality::Output)
    }

    /// The unit's variable called `name`, if it has one.
    pub fn variable(self, name: &str) -> Option<&'static Variable> {
        self.info().variables.iter().find(|v| v.name == name)
    }
}

/// The system: the step, the end, the connection, each unit's start values
/// and time-varying inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// The communication step H, s.
    pub step: f64,
    /// The end, s (the last communication point is the nearest k·H).
    pub t_final: f64,
    /// What drives the plant's `beta`.
    pub command: Command,
    /// RocketGuidance's start values, by name.
    pub guidance: Vec<(String, Value)>,
    /// RocketPlant's start values, by name.
    pub plant: Vec<(String, Value)>,
    /// Inputs of RocketGuidance that change over time: a value per
    /// communication point (held over the step that starts there).
    pub guidance_inputs: Vec<(String, Vec<f64>)>,
    /// The same for RocketPlant (a gust through `w_z`, say).
    pub plant_inputs: Vec<(String, Vec<f64>)>,
    /// Where the units' own relative table names (their defaults,
    /// `aero.csv` and `mass.csv`) are found, as an FMU's in `resources/`:
    /// by default [`bundled_resources`], the bundled tables. A relative
    /// name given as a start value is taken from the current directory.
    pub resources: Option<PathBuf>,
}

impl System {
    /// H = `step`, to `t_final`, `beta_hold` connected, default start values.
    pub fn new(step: f64, t_final: f64) -> Self {
        System {
            step,
            t_final,
            command: Command::BetaHold,
            guidance: Vec::new(),
            plant: Vec::new(),
            guidance_inputs: Vec::new(),
            plant_inputs: Vec::new(),
            resources: None,
        }
    }

    /// The number of communication steps.
    pub fn steps(&self) -> usize {
        (self.t_final / self.step).round() as usize
    }
}

/// What the loop gave, at each communication point t_k = k·H (k = 0 … n).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    /// t_k, s.
    pub t: Vec<f64>,
    /// The plant's `deviation` from the path, m.
    pub deviation: Vec<f64>,
    /// The guidance's `beta` (the law's command at t_k), rad.
    pub beta: Vec<f64>,
    /// The value the plant was given for the step from t_k (`beta_hold` or
    /// `beta`), rad; NaN at the last point.
    pub command: Vec<f64>,
    /// The plant's `beta_actual` (the deflection its servo flies), rad.
    pub beta_actual: Vec<f64>,
    /// The plant's `alpha` (to the air), rad.
    pub alpha: Vec<f64>,
    /// The plant's ground speed `V`, m/s.
    pub v: Vec<f64>,
    /// The plant's `x` (arc length of the foot of the normal), m.
    pub x: Vec<f64>,
    /// The plant's ground flight-path angle `gamma`, rad.
    pub gamma: Vec<f64>,
    /// The guidance's `saturated` (the command at its canardLimit).
    pub saturated: Vec<bool>,
    /// The warnings the units logged, as `unit: message`.
    pub warnings: Vec<String>,
}

/// Why the loop did not run to the end.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SystemError {
    /// A start value or input the unit does not have or cannot take.
    #[error("{unit}: {message}")]
    Variable {
        /// The unit.
        unit: &'static str,
        /// The variable's name as given.
        name: String,
        /// What is wrong, naming it.
        message: String,
    },
    /// The step, the end or an input's length is wrong.
    #[error("{0}")]
    Setting(String),
    /// A unit refused its start values at the end of initialization.
    #[error("{unit}: {message}")]
    Initialization {
        /// The unit.
        unit: &'static str,
        /// The unit's message (it names the variable or file).
        message: String,
    },
    /// A unit could not complete a step; the trace ends at the point
    /// before it.
    #[error("{unit} at t = {time} s: {reason}")]
    Step {
        /// The unit.
        unit: &'static str,
        /// Where the step started, s.
        time: f64,
        /// The unit's reason.
        reason: String,
        /// The points up to `time`.
        trace: Box<Trace>,
    },
    /// The caller's `keep_going` said stop; the trace ends where it did.
    #[error("interrupted at t = {time} s")]
    Interrupted {
        /// The last point reached, s.
        time: f64,
        /// The points up to `time`.
        trace: Box<Trace>,
    },
}

/// The units' warnings and errors, kept for the trace.
#[derive(Default)]
struct Collect {
    unit: &'static str,
    messages: RefCell<Vec<String>>,
}

impl Log for Collect {
    fn enabled(&self, category: &str) -> bool {
        matches!(category, "logStatusWarning" | "logStatusError")
    }

    fn log(&self, status: Status, _category: &str, message: &str) {
        if matches!(status, Status::Warning | Status::Error) {
            self.messages
                .borrow_mut()
                .push(format!("{}: {message}", self.unit));
        }
    }
}

/// A unit's model with its variables' value references looked up by name.
struct Instance<M: Model> {
    model: M,
    unit: Unit,
    log: Collect,
}

impl<M: Model> Instance<M> {
    fn new(unit: Unit) -> Self {
        Instance {
            model: M::new(),
            unit,
            log: Collect {
                unit: unit.name(),
                messages: RefCell::default(),
            },
        }
    }

    fn error(&self, name: &str, message: String) -> SystemError {
        SystemError::Variable {
            unit: self.unit.name(),
            name: name.to_string(),
            message,
        }
    }

    /// The variable `name`, which a master may set (a parameter before the
    /// run, or an input).
    fn settable(&self, name: &str, input: bool) -> Result<&'static Variable, SystemError> {
        let Some(v) = self.unit.variable(name) else {
            let hint = self.unit.info().arrays.iter().any(|a| a.name == name);
            return Err(self.error(
                name,
                if hint {
                    format!("'{name}' is an FMI 3.0 array parameter; give the table's file instead")
                } else {
                    format!("{} has no variable '{name}'", self.unit.name())
                },
            ));
        };
        match (v.causality, input) {
            (Causality::Output, _) => Err(self.error(
                name,
                format!(
                    "'{name}' is an output of {}: it cannot be set",
                    self.unit.name()
                ),
            )),
            (Causality::Parameter, true) => Err(self.error(
                name,
                format!(
                    "'{name}' is a parameter of {}: it takes one value, not one per step",
                    self.unit.name()
                ),
            )),
            _ => Ok(v),
        }
    }

    fn set(&mut self, name: &str, value: &Value) -> Result<(), SystemError> {
        let v = self.settable(name, false)?;
        let wrong = |what: &str| self.error(name, format!("{name} = {value:?}: expected {what}"));
        match (v.kind, value) {
            (Kind::Real { .. }, Value::Real(x)) => self.model.set_real(v.vr, *x),
            (Kind::Real { .. }, Value::Integer(i)) => self.model.set_real(v.vr, *i as f64),
            (Kind::String { .. }, Value::Text(s)) => {
                // A file named relative to where the user is (the units'
                // own defaults stay relative: the bundled tables).
                let p = Path::new(s);
                let file = if s.is_empty() || p.is_absolute() {
                    s.clone()
                } else {
                    std::path::absolute(p)
                        .map_err(|e| self.error(name, format!("{name} = '{s}': {e}")))?
                        .display()
                        .to_string()
                };
                self.model.set_string(v.vr, &file);
            }
            (Kind::Integer { .. } | Kind::Enumeration { .. }, _) => {
                let x = self
                    .integer(v, value)
                    .ok_or_else(|| wrong(&self.integer_text(v)))?;
                if let Some(e) = self.unit.info().enumeration_error(v, x) {
                    return Err(self.error(name, e));
                }
                self.model.set_integer(v.vr, x);
            }
            (Kind::Real { .. }, _) => return Err(wrong("a number")),
            (Kind::String { .. }, _) => return Err(wrong("a string (a file name)")),
            (Kind::Boolean { .. }, _) => return Err(wrong("nothing: no Boolean can be set")),
        }
        Ok(())
    }

    /// An Integer's or Enumeration's value: a whole number, or an item's name.
    fn integer(&self, v: &Variable, value: &Value) -> Option<i32> {
        match value {
            Value::Integer(i) => i32::try_from(*i).ok(),
            Value::Real(x) if x.fract() == 0.0 && x.abs() <= i32::MAX as f64 => Some(*x as i32),
            Value::Text(s) => {
                let Kind::Enumeration { declared_type, .. } = v.kind else {
                    return None;
                };
                let e = self
                    .unit
                    .info()
                    .enumerations
                    .iter()
                    .find(|e| e.name == declared_type)?;
                e.items.iter().find(|(n, _, _)| n == s).map(|(_, x, _)| *x)
            }
            Value::Real(_) => None,
        }
    }

    fn integer_text(&self, v: &Variable) -> String {
        let Kind::Enumeration { declared_type, .. } = v.kind else {
            return "a whole number".into();
        };
        let items: Vec<&str> = self
            .unit
            .info()
            .enumerations
            .iter()
            .filter(|e| e.name == declared_type)
            .flat_map(|e| e.items.iter().map(|(n, _, _)| *n))
            .collect();
        format!("one of {}", items.join(", "))
    }

    /// The value reference of the Real (or Boolean) `name`, which the unit
    /// has (the master's own connections).
    fn vr(&self, name: &str) -> u32 {
        self.unit
            .variable(name)
            .unwrap_or_else(|| panic!("{} declares {name}", self.unit.name()))
            .vr
    }

    fn initialize(&mut self, resources: &Path) -> Result<(), SystemError> {
        self.model
            .exit_initialization(0.0, Some(resources), &self.log)
            .map_err(|e| SystemError::Initialization {
                unit: self.unit.name(),
                message: e.to_string(),
            })
    }

    fn step(&mut self, t: f64, h: f64) -> Result<(), String> {
        match self.model.do_step(t, h, &self.log) {
            StepOutcome::Done => Ok(()),
            StepOutcome::Discard { reason, .. } => Err(reason),
            StepOutcome::Error(reason) => Err(reason),
        }
    }
}

/// The start values of each unit: the guidance's, and the plant's — those
/// of the guidance's parameters the plant also has (the rocket, the path,
/// the wind, the servo: known to both), then the plant's own (which win).
fn plant_values(system: &System) -> Vec<(String, Value)> {
    let shared = system.guidance.iter().filter(|(name, _)| {
        Unit::Plant
            .variable(name)
            .is_some_and(|v| v.causality == Causality::Parameter)
    });
    shared.chain(&system.plant).cloned().collect()
}

/// The value references of a unit's time-varying inputs with their
/// values, checked: inputs it has, a value for each of the `n` steps.
fn input_columns<'a, M: Model>(
    unit: &Instance<M>,
    list: &'a [(String, Vec<f64>)],
    n: usize,
) -> Result<Vec<(u32, &'a [f64])>, SystemError> {
    list.iter()
        .map(|(name, values)| {
            let v = unit.settable(name, true)?;
            if values.len() < n {
                return Err(unit.error(
                    name,
                    format!("input {name}: {} values for {n} steps", values.len()),
                ));
            }
            Ok((v.vr, values.as_slice()))
        })
        .collect()
}

/// Runs the closed loop to the end. `keep_going(k, n)` is asked before
/// every 64th step k of n (a progress report, and where a caller stops the
/// run: `false` ends it with [`SystemError::Interrupted`]).
pub fn run(
    system: &System,
    keep_going: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<Trace, SystemError> {
    let h = system.step;
    if !(h.is_finite() && h > 0.0) {
        return Err(SystemError::Setting(format!(
            "H = {h}: expected a finite communication step > 0 s"
        )));
    }
    if !(system.t_final.is_finite() && system.t_final >= h) {
        return Err(SystemError::Setting(format!(
            "t_final = {}: expected a finite end >= H = {h} s",
            system.t_final
        )));
    }
    let n = system.steps();
    let mut g = Instance::<RocketGuidance>::new(Unit::Guidance);
    let mut p = Instance::<RocketPlant>::new(Unit::Plant);
    for (name, value) in &system.guidance {
        g.set(name, value)?;
    }
    for (name, value) in &plant_values(system) {
        p.set(name, value)?;
    }
    let g_inputs = input_columns(&g, &system.guidance_inputs, n)?;
    let p_inputs = input_columns(&p, &system.plant_inputs, n)?;
    let resources = match &system.resources {
        Some(r) => r.clone(),
        None => bundled_resources().map_err(|e| {
            SystemError::Setting(format!("the bundled tables could not be written: {e}"))
        })?,
    };
    g.initialize(&resources)?;
    p.initialize(&resources)?;

    let gv = |name| g.vr(name);
    let (command, beta, saturated) = (gv(system.command.name()), gv("beta"), gv("saturated"));
    let (x_in, v_in, deviation_in, gamma_in) =
        (gv("x_in"), gv("V_in"), gv("deviation_in"), gv("gamma_in"));
    let pv = |name| p.vr(name);
    let (beta_in, deviation, x, v) = (pv("beta"), pv("deviation"), pv("x"), pv("V"));
    let (alpha, gamma, beta_actual) = (pv("alpha"), pv("gamma"), pv("beta_actual"));

    let mut trace = Trace::default();
    let record =
        |trace: &mut Trace, t: f64, g: &Instance<RocketGuidance>, p: &Instance<RocketPlant>| {
            trace.t.push(t);
            trace.deviation.push(p.model.get_real(deviation));
            trace.beta.push(g.model.get_real(beta));
            trace.beta_actual.push(p.model.get_real(beta_actual));
            trace.alpha.push(p.model.get_real(alpha));
            trace.v.push(p.model.get_real(v));
            trace.x.push(p.model.get_real(x));
            trace.gamma.push(p.model.get_real(gamma));
            trace.saturated.push(g.model.get_boolean(saturated));
        };
    let finish = |mut trace: Trace, g: &Instance<RocketGuidance>, p: &Instance<RocketPlant>| {
        // The last point starts no step (after a failed one: the value
        // that step was given).
        trace.command.resize(trace.t.len(), f64::NAN);
        trace.warnings = g.log.messages.take();
        trace.warnings.extend(p.log.messages.take());
        trace
    };
    record(&mut trace, 0.0, &g, &p);
    // The units' clock: the sums of H (what the FMI layer's anchor rule
    // makes of a master's k·H).
    let mut clock = 0.0;
    for k in 0..n {
        if k % 64 == 0 && !keep_going(k, n) {
            let time = trace.t[k];
            return Err(SystemError::Interrupted {
                time,
                trace: Box::new(finish(trace, &g, &p)),
            });
        }
        let held = g.model.get_real(command);
        trace.command.push(held);
        p.model.set_real(beta_in, held);
        for (vr, values) in &p_inputs {
            p.model.set_real(*vr, values[k]);
        }
        for (vr, values) in &g_inputs {
            g.model.set_real(*vr, values[k]);
        }
        for (to, from) in [
            (x_in, x),
            (v_in, v),
            (deviation_in, deviation),
            (gamma_in, gamma),
        ] {
            g.model.set_real(to, p.model.get_real(from));
        }
        let stepped = g
            .step(clock, h)
            .map_err(|r| (Unit::Guidance, r))
            .and_then(|()| p.step(clock, h).map_err(|r| (Unit::Plant, r)));
        if let Err((unit, reason)) = stepped {
            return Err(SystemError::Step {
                unit: unit.name(),
                time: trace.t[k],
                reason,
                trace: Box::new(finish(trace, &g, &p)),
            });
        }
        clock += h;
        record(&mut trace, (k + 1) as f64 * h, &g, &p);
    }
    Ok(finish(trace, &g, &p))
}
