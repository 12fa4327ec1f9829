//! The instance: the model's safe contract ([`Model`]), logging, value access
//! with the standard's rules, and state snapshots. No unsafe code here (the
//! importer's logger is called through `ffi::call_logger`); the
//! Co-Simulation rules of the functions are in [`crate::cosim`].

use crate::description::{
    BaseType, Causality, Kind, LOG_ERROR, LOG_WARNING, ModelInfo, Variability, Variable,
};
use crate::state::MachineState;
use crate::types::*;
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};

/// A file in the resources folder whose `name = value` lines replace start values.
pub const START_VALUES_FILE: &str = "startValues.txt";

/// Where the model sends messages.
pub trait Log {
    /// Whether messages of `category` reach the importer (check before
    /// formatting a debug message, so that a quiet step allocates nothing).
    fn enabled(&self, category: &str) -> bool;
    /// Sends one message.
    fn log(&self, status: fmi2Status, category: &str, message: &str);
}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The whole step was done.
    Done,
    /// Only part of it: the model stands at `reached` (its last good point).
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
    ) -> Result<(), String>;
    /// Advances from `t` (the instance's current time) by `h`.
    fn do_step(&mut self, t: f64, h: f64, log: &impl Log) -> StepOutcome;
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
    /// The model's part of a serialized snapshot.
    fn to_bytes(&self) -> Vec<u8>;
    /// The inverse of [`Model::to_bytes`]; refuses what it did not write.
    fn from_bytes(bytes: &[u8]) -> Result<Self, String>;
}

/// What a snapshot captures: everything but the importer's callbacks.
#[derive(Debug, Clone)]
pub struct Data<M> {
    /// Machine state.
    pub state: MachineState,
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

impl<M: Model> Data<M> {
    fn new(model: M) -> Self {
        Data {
            state: MachineState::Instantiated,
            model,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
        }
    }
}

/// The importer's logger and the enabled categories.
pub struct Logger {
    callbacks: fmi2CallbackFunctions,
    name: CString,
    logging_on: bool,
    /// Enabled categories (indices into the model's log categories).
    enabled: Vec<bool>,
}

impl Logger {
    /// A logger for `name` with the importer's callbacks.
    pub fn new(
        callbacks: fmi2CallbackFunctions,
        name: &str,
        logging_on: bool,
        categories: usize,
    ) -> Self {
        Logger {
            callbacks,
            name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
            logging_on,
            enabled: vec![true; categories],
        }
    }

    /// Sets what fmi2SetDebugLogging asked: with no categories, all of them.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<usize>]) {
        self.logging_on = on;
        if categories.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = true);
        } else {
            self.enabled.iter_mut().for_each(|e| *e = false);
            for i in categories.iter().flatten() {
                self.enabled[*i] = true;
            }
        }
    }
}

/// The logger as seen by a model of info `info`.
pub struct InstanceLog<'a> {
    logger: &'a Logger,
    info: &'static ModelInfo,
}

impl Log for InstanceLog<'_> {
    fn enabled(&self, category: &str) -> bool {
        // Errors always reach the importer: it must be able to say why a call
        // failed. With logging off that is the only category, and the answer
        // needs no search (a unit asks at every step).
        if category == LOG_ERROR {
            return true;
        }
        if !self.logger.logging_on {
            return false;
        }
        let i = self
            .info
            .log_categories
            .iter()
            .position(|(c, _)| *c == category);
        i.is_some_and(|i| self.logger.enabled[i])
    }

    fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let cat = CString::new(category).unwrap_or_default();
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        crate::ffi::call_logger(
            &self.logger.callbacks,
            &self.logger.name,
            status,
            &cat,
            &msg,
        );
    }
}

/// One instance of a unit.
pub struct Instance<M: Model> {
    /// The model and its machine state.
    pub data: Data<M>,
    logger: Logger,
    resources: Option<PathBuf>,
    strings: Vec<CString>,
    /// Per base type, value reference → index into the model's variables
    /// (built once, so that a get or set looks a variable up in O(1)).
    index: [Vec<Option<u16>>; 4],
}

fn type_slot(ty: BaseType) -> usize {
    match ty {
        BaseType::Real => 0,
        BaseType::Integer => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    }
}

fn build_index(info: &ModelInfo) -> [Vec<Option<u16>>; 4] {
    let mut index: [Vec<Option<u16>>; 4] = Default::default();
    for (i, v) in info.variables.iter().enumerate() {
        let slot = &mut index[type_slot(v.base_type())];
        let vr = v.vr as usize;
        if vr >= slot.len() {
            slot.resize(vr + 1, None);
        }
        slot[vr] = Some(i as u16);
    }
    index
}

/// A value to set, by type.
pub enum Values<'a> {
    /// Reals.
    Real(&'a [f64]),
    /// Integers (and enumerations).
    Integer(&'a [i32]),
    /// Booleans (as ints).
    Boolean(&'a [i32]),
    /// Strings (already checked to be UTF-8).
    String(&'a [&'a str]),
}

impl<M: Model> Instance<M> {
    /// A new instance. If the resources folder holds a file
    /// [`START_VALUES_FILE`], its `name = value` lines replace the start values
    /// of those parameters (a way to ship variants of a unit with other
    /// defaults, e.g. the cross-check cases); a line that names no parameter or
    /// holds no valid value is reported as a warning and ignored.
    pub fn new(logger: Logger, resources: Option<PathBuf>) -> Self {
        let model = M::new();
        let mut inst = Instance {
            data: Data::new(model),
            logger,
            resources,
            strings: Vec::new(),
            index: build_index(M::info()),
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
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let problem = match line.split_once('=') {
                None => Some("expected 'name = value'".to_string()),
                Some((name, value)) => self.set_start(name.trim(), value.trim()).err(),
            };
            if let Some(p) = problem {
                self.warning(
                    "fmi2Instantiate",
                    &format!("{}, line {}: {p}; ignored", path.display(), n + 1),
                );
            }
        }
    }

    fn set_start(&mut self, name: &str, value: &str) -> Result<(), String> {
        let v = M::info()
            .variables
            .iter()
            .find(|v| v.name == name && v.causality == Causality::Parameter)
            .ok_or_else(|| format!("'{name}' is not a parameter"))?;
        let bad = || format!("'{value}' is not a valid value of {name}");
        let status = match v.kind {
            Kind::Real { .. } => self.set(
                "start values",
                BaseType::Real,
                &[v.vr],
                Values::Real(&[value.parse::<f64>().map_err(|_| bad())?]),
            ),
            Kind::Integer { .. } | Kind::Enumeration { .. } => self.set(
                "start values",
                BaseType::Integer,
                &[v.vr],
                Values::Integer(&[value.parse::<i32>().map_err(|_| bad())?]),
            ),
            Kind::String { .. } => self.set(
                "start values",
                BaseType::String,
                &[v.vr],
                Values::String(&[value]),
            ),
        };
        if status == fmi2Status::fmi2OK {
            Ok(())
        } else {
            Err(format!("{name} = {value} was refused"))
        }
    }

    /// The model's logger.
    pub fn log(&self) -> InstanceLog<'_> {
        InstanceLog {
            logger: &self.logger,
            info: M::info(),
        }
    }

    /// Logs an error of function `func` (category `logStatusError`).
    pub fn error(&self, func: &str, message: &str) -> fmi2Status {
        self.log().log(
            fmi2Status::fmi2Error,
            LOG_ERROR,
            &format!("{func}: {message}"),
        );
        fmi2Status::fmi2Error
    }

    /// Logs a warning of function `func` (category `logStatusWarning`).
    pub fn warning(&self, func: &str, message: &str) {
        self.log().log(
            fmi2Status::fmi2Warning,
            LOG_WARNING,
            &format!("{func}: {message}"),
        );
    }

    /// The resources directory.
    pub fn resources(&self) -> Option<&Path> {
        self.resources.as_deref()
    }

    /// fmi2SetDebugLogging with category names already read.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> fmi2Status {
        let cats = M::info().log_categories;
        let idx: Vec<Option<usize>> = names
            .iter()
            .map(|n| cats.iter().position(|(c, _)| c == n))
            .collect();
        self.logger.set_debug_logging(on, &idx);
        let unknown: Vec<&str> = names
            .iter()
            .zip(&idx)
            .filter(|(_, i)| i.is_none())
            .map(|(n, _)| *n)
            .collect();
        if unknown.is_empty() {
            fmi2Status::fmi2OK
        } else {
            let known: Vec<&str> = cats.iter().map(|(c, _)| *c).collect();
            self.warning(
                "fmi2SetDebugLogging",
                &format!(
                    "unknown log categories {unknown:?} ignored; the categories are {known:?}"
                ),
            );
            fmi2Status::fmi2Warning
        }
    }

    /// The variable for `vr` accessed as `ty`, or a message saying what is wrong.
    fn lookup(&self, ty: BaseType, vr: u32) -> Result<&'static Variable, String> {
        let info = M::info();
        let found = self.index[type_slot(ty)]
            .get(vr as usize)
            .copied()
            .flatten();
        found
            .map(|i| &info.variables[i as usize])
            .ok_or_else(|| match info.any_variable(vr) {
                Some(v) => format!(
                    "value reference {vr} is '{}', a {}, not a {}",
                    v.name,
                    v.base_type().name(),
                    ty.name()
                ),
                None => format!(
                    "value reference {vr} is not a {} variable of {}",
                    ty.name(),
                    info.model_identifier
                ),
            })
    }

    /// fmi2GetReal/Integer/Boolean on checked slices.
    pub fn get_numbers(&self, func: &str, ty: BaseType, vrs: &[u32], out: Out<'_>) -> fmi2Status {
        for vr in vrs {
            if let Err(e) = self.lookup(ty, *vr) {
                return self.error(func, &e);
            }
        }
        match out {
            Out::Real(v) => vrs
                .iter()
                .zip(v)
                .for_each(|(r, o)| *o = self.data.model.get_real(*r)),
            Out::Integer(v) => vrs
                .iter()
                .zip(v)
                .for_each(|(r, o)| *o = self.data.model.get_integer(*r)),
            Out::Boolean(_) => {}
        }
        fmi2Status::fmi2OK
    }

    /// fmi2GetString: the returned pointers live until the next call.
    pub fn get_strings(
        &mut self,
        func: &str,
        vrs: &[u32],
    ) -> Result<Vec<*const std::ffi::c_char>, fmi2Status> {
        for vr in vrs {
            if let Err(e) = self.lookup(BaseType::String, *vr) {
                return Err(self.error(func, &e));
            }
        }
        self.strings = vrs
            .iter()
            .map(|vr| {
                CString::new(self.data.model.get_string(*vr).replace('\0', " ")).unwrap_or_default()
            })
            .collect();
        Ok(self.strings.iter().map(|s| s.as_ptr()).collect())
    }

    /// Whether `v` may be set in the current state (FMI 2.0 section 4.2.4):
    /// parameters before fmi2ExitInitializationMode; inputs from instantiation on.
    fn settable(&self, v: &Variable) -> Result<(), String> {
        let s = self.data.state;
        match v.causality {
            Causality::Output => Err(format!("'{}' is an output and cannot be set", v.name)),
            Causality::Input => Ok(()),
            Causality::Parameter if v.variability == Variability::Fixed => match s {
                MachineState::Instantiated | MachineState::InitializationMode => Ok(()),
                _ => Err(format!(
                    "'{}' is a fixed parameter: it can be set only before fmi2ExitInitializationMode (the instance is in state {})",
                    v.name,
                    s.name()
                )),
            },
            Causality::Parameter => Ok(()),
        }
    }

    /// fmi2SetReal/Integer/Boolean/String: all values are checked first, then
    /// all set, so a refused call changes nothing.
    pub fn set(&mut self, func: &str, ty: BaseType, vrs: &[u32], values: Values<'_>) -> fmi2Status {
        let info = M::info();
        for (i, vr) in vrs.iter().enumerate() {
            let v = match self.lookup(ty, *vr) {
                Ok(v) => v,
                Err(e) => return self.error(func, &e),
            };
            if let Err(e) = self.settable(v) {
                return self.error(func, &e);
            }
            if let (Kind::Enumeration { declared_type, .. }, Values::Integer(x)) = (v.kind, &values)
            {
                let items = info
                    .enumerations
                    .iter()
                    .find(|e| e.name == declared_type)
                    .map_or(&[][..], |e| e.items);
                if !items.iter().any(|(_, value, _)| *value == x[i]) {
                    let allowed: Vec<String> = items
                        .iter()
                        .map(|(n, val, _)| format!("{val} ({n})"))
                        .collect();
                    return self.error(
                        func,
                        &format!(
                            "{} = {} is not an item of {declared_type}: allowed {}",
                            v.name,
                            x[i],
                            allowed.join(", ")
                        ),
                    );
                }
            }
        }
        let m = &mut self.data.model;
        match values {
            Values::Real(x) => vrs.iter().zip(x).for_each(|(r, v)| m.set_real(*r, *v)),
            Values::Integer(x) => vrs.iter().zip(x).for_each(|(r, v)| m.set_integer(*r, *v)),
            Values::Boolean(_) => {}
            Values::String(x) => vrs.iter().zip(x).for_each(|(r, v)| m.set_string(*r, v)),
        }
        fmi2Status::fmi2OK
    }

    /// fmi2GetRealOutputDerivatives: every (vr, order) is checked first (a
    /// Real output, 1 <= order <= maxOutputDerivativeOrder, one the unit
    /// provides), then all are written.
    pub fn get_output_derivatives(
        &self,
        func: &str,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> fmi2Status {
        let max = M::info().max_output_derivative_order;
        for (vr, order) in vrs.iter().zip(orders) {
            let v = match self.lookup(BaseType::Real, *vr) {
                Ok(v) => v,
                Err(e) => return self.error(func, &e),
            };
            if v.causality != Causality::Output {
                return self.error(func, &format!("'{}' is not an output", v.name));
            }
            if !(1..=max as i32).contains(order) {
                return self.error(
                    func,
                    &format!(
                        "order = {order} for '{}': this unit provides orders 1 to {max} (maxOutputDerivativeOrder)",
                        v.name
                    ),
                );
            }
            if self.data.model.output_derivative(*vr, *order).is_none() {
                return self.error(
                    func,
                    &format!(
                        "no derivative of '{}' is available (this unit gives derivatives of the outputs its documentation lists, once initialized)",
                        v.name
                    ),
                );
            }
        }
        for ((vr, order), o) in vrs.iter().zip(orders).zip(out) {
            *o = self
                .data
                .model
                .output_derivative(*vr, *order)
                .unwrap_or(f64::NAN);
        }
        fmi2Status::fmi2OK
    }

    /// fmi2SetRealInputDerivatives: refused unless canInterpolateInputs;
    /// every (vr, order, value) is checked first (a Real input the unit
    /// interpolates to that order, a finite value), then all are set.
    pub fn set_input_derivatives(
        &mut self,
        func: &str,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> fmi2Status {
        if !M::info().can_interpolate_inputs {
            return self.not_provided(
                func,
                "inputs are held constant over a step: canInterpolateInputs=\"false\"",
            );
        }
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let v = match self.lookup(BaseType::Real, *vr) {
                Ok(v) => v,
                Err(e) => return self.error(func, &e),
            };
            if v.causality != Causality::Input || !M::interpolates(*vr, *order) {
                return self.error(
                    func,
                    &format!("'{}' takes no derivative of order {order}", v.name),
                );
            }
            if !value.is_finite() {
                return self.error(
                    func,
                    &format!("the derivative of order {order} of '{}' is {value}", v.name),
                );
            }
        }
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            self.data.model.set_input_derivative(*vr, *order, *value);
        }
        fmi2Status::fmi2OK
    }

    /// Runs the model's step with the instance's logger.
    pub fn step(&mut self, t: f64, h: f64) -> StepOutcome {
        let log = InstanceLog {
            logger: &self.logger,
            info: M::info(),
        };
        self.data.model.do_step(t, h, &log)
    }

    /// fmi2Reset: back to the start values, as after fmi2Instantiate
    /// (`startValues.txt` applied again).
    pub fn reset(&mut self) -> fmi2Status {
        self.data = Data::new(M::new());
        self.apply_start_values();
        fmi2Status::fmi2OK
    }
}

/// Output buffers of a get, by type.
pub enum Out<'a> {
    /// Reals.
    Real(&'a mut [f64]),
    /// Integers.
    Integer(&'a mut [i32]),
    /// Booleans.
    Boolean(&'a mut [i32]),
}

// ------------------------------------------------------------------ snapshots

const MAGIC: &[u8; 8] = b"FMI2SNAP";
/// Version of the serialized snapshot format (2: the guidance solver's state
/// carries sin α and cos α; 3: the models' part in postcard's encoding, the
/// atmosphere as its enumeration, no resources folder).
pub const SNAPSHOT_VERSION: u32 = 5;

/// Serializes a snapshot: a self-describing envelope (magic, format version,
/// model identifier, GUID, machine state, times), the model's bytes, and a
/// CRC-32 of all of it.
pub fn serialize<M: Model>(data: &Data<M>) -> Vec<u8> {
    let info = M::info();
    let guid = info.guid();
    let model = data.model.to_bytes();
    let mut b = Vec::with_capacity(64 + model.len());
    b.extend_from_slice(MAGIC);
    b.extend_from_slice(&SNAPSHOT_VERSION.to_le_bytes());
    b.extend_from_slice(&0u32.to_le_bytes()); // total length, filled in below
    for s in [info.model_identifier, guid] {
        b.extend_from_slice(&(s.len() as u16).to_le_bytes());
        b.extend_from_slice(s.as_bytes());
    }
    b.push(data.state.to_u8());
    for x in [
        data.time,
        data.start_time,
        data.stop_time.unwrap_or(f64::NAN),
        data.last_successful_time,
    ] {
        b.extend_from_slice(&x.to_le_bytes());
    }
    b.push(data.stop_time.is_some() as u8);
    b.extend_from_slice(&(model.len() as u32).to_le_bytes());
    b.extend_from_slice(&model);
    let total = (b.len() + 4) as u32;
    b[12..16].copy_from_slice(&total.to_le_bytes());
    let crc = crc32fast::hash(&b);
    b.extend_from_slice(&crc.to_le_bytes());
    b
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|e| *e <= self.b.len())
            .ok_or_else(|| {
                format!(
                    "truncated: {} bytes where at least {} are needed",
                    self.b.len(),
                    self.at.saturating_add(n)
                )
            })?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u16(&mut self) -> Result<u16, String> {
        Ok(u16::from_le_bytes(
            self.take(2)?.try_into().expect("2 bytes"),
        ))
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn str(&mut self) -> Result<&'a str, String> {
        let n = self.u16()? as usize;
        std::str::from_utf8(self.take(n)?).map_err(|_| "a name is not UTF-8".to_string())
    }
}

/// Reads what [`serialize`] wrote; refuses truncated, corrupted, other-version
/// and other-unit byte strings with a message that says which.
pub fn deserialize<M: Model>(bytes: &[u8]) -> Result<Data<M>, String> {
    let info = M::info();
    if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
        return Err("not a serialized FMU state of this layer (bad magic bytes)".into());
    }
    let mut r = Reader {
        b: bytes,
        at: MAGIC.len(),
    };
    let version = r.u32()?;
    if version != SNAPSHOT_VERSION {
        return Err(format!(
            "serialized with format version {version}; this unit reads version {SNAPSHOT_VERSION}"
        ));
    }
    let total = r.u32()? as usize;
    if bytes.len() != total {
        let what = if bytes.len() < total {
            "truncated"
        } else {
            "too long"
        };
        return Err(format!(
            "{what}: {} bytes where the header says {total}",
            bytes.len()
        ));
    }
    let (body, crc) = bytes.split_at(bytes.len() - 4);
    if crc32fast::hash(body).to_le_bytes() != crc {
        return Err("corrupted: the CRC-32 checksum does not match".into());
    }
    let mut r = Reader {
        b: body,
        at: MAGIC.len() + 8,
    };
    let id = r.str()?;
    if id != info.model_identifier {
        return Err(format!(
            "the state belongs to '{id}', not to '{}'",
            info.model_identifier
        ));
    }
    let guid = r.str()?;
    if guid != info.guid() {
        return Err(format!(
            "the state was written by a unit with GUID {guid}; this one is {}",
            info.guid()
        ));
    }
    let state = MachineState::from_u8(r.take(1)?[0]).ok_or("unknown machine state")?;
    let (time, start_time, stop, last) = (r.f64()?, r.f64()?, r.f64()?, r.f64()?);
    let has_stop = r.take(1)?[0] != 0;
    let n = r.u32()? as usize;
    let model_bytes = r.take(n)?;
    if r.at != body.len() {
        return Err(format!(
            "{} unexpected bytes after the state",
            body.len() - r.at
        ));
    }
    Ok(Data {
        state,
        model: M::from_bytes(model_bytes)?,
        time,
        start_time,
        stop_time: has_stop.then_some(stop),
        last_successful_time: last,
    })
}

/// A C string argument as UTF-8, or why not.
pub fn c_str<'a>(p: &'a CStr, what: &str) -> Result<&'a str, String> {
    p.to_str().map_err(|_| format!("{what} is not UTF-8"))
}
