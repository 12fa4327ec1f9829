//! The FMI 3.0 instance: logging, value access with the standard's rules,
//! and state snapshots, in safe code (the importer's logger is called
//! through `ffi::call_logger`). The Co-Simulation rules of the functions are
//! in [`crate::cosim`]; the model is the same [`Model`] the FMI 2.0 layer
//! serves.
//!
//! How the unit's variables map to 3.0's types: Real → `Float64`, Integer →
//! `Int32`, Enumeration → `Int64` (the standard reads and writes
//! enumerations as it; values outside `i32` are no item and are refused),
//! String → `String`; `time` (value reference 0) is a `Float64` that can be
//! read in every state that allows a get. The unit has no variable of the
//! other types: their getters and setters refuse every value reference.

use crate::description::{
    ArrayVariable, Causality, Dimension, Kind, LOG_ERROR, LOG_WARNING, ModelInfo, TIME_VR,
    Variability, Variable,
};
use crate::state::MachineState;
use crate::types::*;
pub use fmi_unit::model::{Log, Model, START_VALUES_FILE, StartValue, Status, StepOutcome};
use fmi_unit::snapshot::Envelope;
use fmi_unit::{Refusal, SnapshotError};
use std::ffi::CString;
use std::path::{Path, PathBuf};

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
    environment: fmi3InstanceEnvironment,
    callback: fmi3LogMessageCallback,
    /// The categories that reach it.
    categories: fmi_unit::Categories,
}

impl Logger {
    /// A logger calling `callback` with the importer's `environment`.
    pub fn new(
        environment: fmi3InstanceEnvironment,
        callback: fmi3LogMessageCallback,
        logging_on: bool,
        info: &'static ModelInfo,
    ) -> Self {
        Logger {
            environment,
            callback,
            categories: fmi_unit::Categories::new(info, logging_on),
        }
    }
}

/// The logger as seen by a model.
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
        crate::ffi::call_logger(
            self.logger.callback,
            self.logger.environment,
            fmi3Status::from(status),
            &cat,
            &msg,
        );
    }
}

/// The FMI 3.0 types a getter or setter is for. The unit's variables are of
/// the first four; the others exist in the API only.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type3 {
    /// Reals and `time`.
    Float64,
    /// Integers.
    Int32,
    /// Enumerations.
    Int64,
    /// Array lengths (structural parameters).
    UInt64,
    /// Strings.
    String,
    /// A type the unit has no variable of (named for the message).
    Other(&'static str),
}

impl Type3 {
    fn name(self) -> &'static str {
        match self {
            Type3::Float64 => "Float64",
            Type3::Int32 => "Int32",
            Type3::Int64 => "Int64",
            Type3::UInt64 => "UInt64",
            Type3::String => "String",
            Type3::Other(n) => n,
        }
    }

    /// The 3.0 type `v` is read and written as.
    pub fn of(v: &Variable) -> Type3 {
        match v.kind {
            Kind::Real { .. } => Type3::Float64,
            Kind::Integer { .. } => Type3::Int32,
            Kind::Enumeration { .. } => Type3::Int64,
            Kind::String { .. } => Type3::String,
        }
    }
}

/// One instance of a unit.
pub struct Instance<M: Model> {
    /// The model and its machine state.
    pub data: Data<M>,
    logger: Logger,
    resources: Option<PathBuf>,
    strings: Vec<CString>,
    /// Value reference → the variable (value references are unique across
    /// types in FMI 3.0), built once so that a get or set looks up in O(1).
    index: Vec<Option<Entry>>,
    /// Whether the importer gave an intermediate-update callback (the
    /// callback itself is kept by `ffi`).
    intermediate: bool,
    /// Where the step under way started: what a discard puts back
    /// ([`crate::cosim`]).
    pub(crate) step_start: Option<StepStart<M>>,
}

/// The model and the clock at the start of a step.
pub(crate) struct StepStart<M: Model> {
    pub(crate) checkpoint: M::Checkpoint,
    pub(crate) time: f64,
    pub(crate) last_successful_time: f64,
}

/// What a value reference names.
#[derive(Debug, Clone, Copy)]
pub enum Entry {
    /// `time`.
    Time,
    /// A scalar variable.
    Scalar(&'static Variable),
    /// An array parameter.
    Array(&'static ArrayVariable),
    /// An array's length (a structural parameter, UInt64).
    Dimension(&'static Dimension),
}

impl Entry {
    /// The 3.0 type it is read and written as.
    pub fn type3(self) -> Type3 {
        match self {
            Entry::Time | Entry::Array(_) => Type3::Float64,
            Entry::Scalar(v) => Type3::of(v),
            Entry::Dimension(_) => Type3::UInt64,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Entry::Time => "time",
            Entry::Scalar(v) => v.name,
            Entry::Array(a) => a.name,
            Entry::Dimension(d) => d.name,
        }
    }
}

fn build_index(info: &'static ModelInfo) -> Vec<Option<Entry>> {
    let mut index = Vec::new();
    let mut put = |vr: u32, e: Entry| {
        let vr = vr as usize;
        if vr >= index.len() {
            index.resize(vr + 1, None);
        }
        index[vr] = Some(e);
    };
    put(TIME_VR, Entry::Time);
    info.variables
        .iter()
        .for_each(|v| put(v.vr, Entry::Scalar(v)));
    info.arrays.iter().for_each(|a| put(a.vr, Entry::Array(a)));
    info.dimensions
        .iter()
        .for_each(|d| put(d.vr, Entry::Dimension(d)));
    index
}

impl<M: Model> Instance<M> {
    /// A new instance, with the start values of [`START_VALUES_FILE`] in the
    /// resources folder applied as by the FMI 2.0 layer.
    pub fn new(logger: Logger, resources: Option<PathBuf>) -> Self {
        let mut inst = Instance {
            data: Data::new(M::new()),
            logger,
            resources,
            strings: Vec::new(),
            index: build_index(M::info()),
            intermediate: false,
            step_start: None,
        };
        inst.apply_start_values();
        inst
    }

    /// Notes that the importer gave an intermediate-update callback.
    pub fn want_intermediate_update(&mut self) {
        self.intermediate = true;
    }

    /// Whether the importer gave an intermediate-update callback.
    pub fn intermediate_update_wanted(&self) -> bool {
        self.intermediate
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
                Ok((v, value)) => {
                    let ok = match value {
                        StartValue::Real(x) => self.set_float64("start values", &[v.vr], &[x]),
                        StartValue::Integer(x) => {
                            self.set_integers("start values", Type3::of(v), &[v.vr], &[x as i64])
                        }
                        StartValue::String(x) => self.set_strings("start values", &[v.vr], &[x]),
                    };
                    (ok != fmi3Status::fmi3OK).then(|| {
                        Refusal::StartValue {
                            name: v.name,
                            value: format!("{value:?}"),
                        }
                        .to_string()
                    })
                }
            };
            if let Some(p) = problem {
                self.warning(
                    "fmi3InstantiateCoSimulation",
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

    /// Logs an error of function `func` (category `logStatusError`).
    pub fn error(&self, func: &str, message: impl std::fmt::Display) -> fmi3Status {
        self.log()
            .log(Status::Error, LOG_ERROR, &format!("{func}: {message}"));
        fmi3Status::fmi3Error
    }

    /// Logs a warning of function `func` (category `logStatusWarning`).
    pub fn warning(&self, func: &str, message: impl std::fmt::Display) {
        self.log()
            .log(Status::Warning, LOG_WARNING, &format!("{func}: {message}"));
    }

    /// The resources directory.
    pub fn resources(&self) -> Option<&Path> {
        self.resources.as_deref()
    }

    /// fmi3SetDebugLogging with category names already read.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> fmi3Status {
        match self.logger.categories.set(on, names) {
            None => fmi3Status::fmi3OK,
            Some(w) => {
                self.warning("fmi3SetDebugLogging", &w);
                fmi3Status::fmi3Warning
            }
        }
    }

    /// What `vr` names, accessed as `ty`, or a message saying what is wrong.
    fn lookup(&self, ty: Type3, vr: u32) -> Result<Entry, Refusal> {
        let info = M::info();
        let e = self
            .index
            .get(vr as usize)
            .copied()
            .flatten()
            .ok_or(Refusal::NoVariable {
                vr,
                unit: info.model_identifier,
            })?;
        if e.type3() == ty {
            Ok(e)
        } else {
            Err(Refusal::WrongType {
                vr,
                name: e.name(),
                is: e.type3().name(),
                asked: ty.name(),
            })
        }
    }

    /// The scalar variable for `vr` (`None` for `time`) accessed as `ty`.
    fn scalar(&self, ty: Type3, vr: u32) -> Result<Option<&'static Variable>, Refusal> {
        match self.lookup(ty, vr)? {
            Entry::Scalar(v) => Ok(Some(v)),
            Entry::Time => Ok(None),
            e => Err(Refusal::Array {
                name: e.name(),
                getter: "fmi3GetFloat64",
            }),
        }
    }

    /// How many values `e` takes: 1, or an array's current length.
    fn length(&self, e: Entry) -> usize {
        match e {
            Entry::Array(a) => self.data.model.dimension(a.dimension) as usize,
            _ => 1,
        }
    }

    /// Checks that `n_values` is the number of values `vrs` take (one each:
    /// the unit's variables are scalars).
    fn count(&self, func: &str, vrs: &[u32], n_values: usize) -> Result<(), fmi3Status> {
        if n_values == vrs.len() {
            Ok(())
        } else {
            Err(self.error(
                func,
                format!(
                    "nValues = {n_values}, but the {} value references take {} values (all are scalars)",
                    vrs.len(),
                    vrs.len()
                ),
            ))
        }
    }

    /// The Float64 entries of `vrs` and the number of values they take
    /// together; a refusal names the first wrong one, and an array whose
    /// length `n_values` does not match.
    fn float64_entries<'v>(
        &'v self,
        func: &str,
        vrs: &'v [u32],
        n_values: usize,
    ) -> Result<impl Iterator<Item = Entry> + 'v, fmi3Status> {
        // Two passes over the value references (check and count, then the
        // caller's), so that a get or set allocates nothing.
        let mut total = 0;
        for vr in vrs {
            let e = self
                .lookup(Type3::Float64, *vr)
                .map_err(|e| self.error(func, &e))?;
            total += self.length(e);
        }
        let entries = vrs
            .iter()
            .filter_map(|vr| self.lookup(Type3::Float64, *vr).ok());
        if total != n_values {
            let arrays: Vec<String> = entries
                .filter_map(|e| match e {
                    Entry::Array(a) => Some(format!(
                        "{} has {} values ({} = {})",
                        a.name,
                        self.length(e),
                        M::info()
                            .dimensions
                            .iter()
                            .find(|d| d.vr == a.dimension)
                            .map_or("its dimension", |d| d.name),
                        self.length(e)
                    )),
                    _ => None,
                })
                .collect();
            let detail = if arrays.is_empty() {
                "all are scalars".to_string()
            } else {
                arrays.join(", ")
            };
            return Err(self.error(
                func,
                format!(
                    "nValues = {n_values}, but the {} value references take {total} values ({detail})",
                    vrs.len()
                ),
            ));
        }
        Ok(entries)
    }

    /// fmi3GetFloat64: reals, arrays and `time`.
    pub fn get_float64(&self, func: &str, vrs: &[u32], out: &mut [f64]) -> fmi3Status {
        let entries = match self.float64_entries(func, vrs, out.len()) {
            Ok(e) => e,
            Err(s) => return s,
        };
        let mut at = 0;
        for e in entries {
            match e {
                Entry::Time => out[at] = self.data.time,
                Entry::Scalar(v) => out[at] = self.data.model.get_real(v.vr),
                Entry::Array(a) => {
                    let values = self.data.model.real_array(a.vr);
                    out[at..at + values.len()].copy_from_slice(values);
                    at += values.len();
                    continue;
                }
                Entry::Dimension(_) => unreachable!("a dimension is no Float64"),
            }
            at += 1;
        }
        fmi3Status::fmi3OK
    }

    /// fmi3GetUInt64: the array lengths.
    pub fn get_uint64(&self, func: &str, vrs: &[u32], out: &mut [u64]) -> fmi3Status {
        if let Err(s) = self.count(func, vrs, out.len()) {
            return s;
        }
        for (vr, o) in vrs.iter().zip(out) {
            match self.lookup(Type3::UInt64, *vr) {
                Ok(Entry::Dimension(d)) => *o = self.data.model.dimension(d.vr),
                Ok(_) => unreachable!("only dimensions are UInt64"),
                Err(e) => return self.error(func, &e),
            }
        }
        fmi3Status::fmi3OK
    }

    /// fmi3SetUInt64: an array length, in configuration mode only, within
    /// the dimension's bounds; all checked first.
    pub fn set_uint64(&mut self, func: &str, vrs: &[u32], values: &[u64]) -> fmi3Status {
        if let Err(s) = self.count(func, vrs, values.len()) {
            return s;
        }
        let mut dims = Vec::with_capacity(vrs.len());
        for (vr, x) in vrs.iter().zip(values) {
            let d = match self.lookup(Type3::UInt64, *vr) {
                Ok(Entry::Dimension(d)) => d,
                Ok(_) => unreachable!("only dimensions are UInt64"),
                Err(e) => return self.error(func, &e),
            };
            let s = self.data.state;
            if s != MachineState::ConfigurationMode {
                return self.error(
                    func,
                    format!(
                        "'{}' is a structural parameter: it can be set only in configuration mode (fmi3EnterConfigurationMode after instantiation; the instance is in state {})",
                        d.name,
                        s.name()
                    ),
                );
            }
            if !(d.min..=d.max).contains(x) {
                return self.error(
                    func,
                    format!("{} = {x} is outside [{}, {}]", d.name, d.min, d.max),
                );
            }
            dims.push(d.vr);
        }
        for (vr, x) in dims.iter().zip(values) {
            self.data.model.set_dimension(*vr, *x);
        }
        fmi3Status::fmi3OK
    }

    /// fmi3GetInt32 (integers) and fmi3GetInt64 (enumerations).
    /// The values are the model's `i32`s, which fit both types.
    pub fn get_integers<T: From<i32>>(
        &self,
        func: &str,
        ty: Type3,
        vrs: &[u32],
        out: &mut [T],
    ) -> fmi3Status {
        if let Err(s) = self.count(func, vrs, out.len()) {
            return s;
        }
        for vr in vrs {
            if let Err(e) = self.scalar(ty, *vr) {
                return self.error(func, &e);
            }
        }
        for (vr, o) in vrs.iter().zip(out) {
            *o = T::from(self.data.model.get_integer(*vr));
        }
        fmi3Status::fmi3OK
    }

    /// A getter or setter of a type the unit has no variable of: refuses any
    /// value reference, accepts an empty call.
    pub fn no_variables(&self, func: &str, ty: &'static str, vrs: &[u32]) -> fmi3Status {
        match vrs.first() {
            None => fmi3Status::fmi3OK,
            Some(vr) => {
                let what = match self.lookup(Type3::Other(ty), *vr) {
                    Err(e) => e.to_string(),
                    Ok(_) => format!("value reference {vr} is not a {ty}"),
                };
                self.error(
                    func,
                    format!(
                        "{what}: {} has no {ty} variable",
                        M::info().model_identifier
                    ),
                )
            }
        }
    }

    /// fmi3GetString: the returned pointers live until the next call.
    pub fn get_strings(
        &mut self,
        func: &str,
        vrs: &[u32],
        n_values: usize,
    ) -> Result<Vec<*const std::ffi::c_char>, fmi3Status> {
        self.count(func, vrs, n_values)?;
        for vr in vrs {
            if let Err(e) = self.scalar(Type3::String, *vr) {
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

    /// Whether `v` may be set in the current state (FMI 3.0 section 2.3.1's
    /// table, with the FMI 2.0 layer's leniency for inputs): fixed
    /// parameters in `instantiated` and `initializationMode`; inputs in every
    /// state that allows a set but `configurationMode` (only structural
    /// parameters are set there, and the unit has none yet); `time` never.
    fn settable(&self, e: Entry) -> Result<(), Refusal> {
        let s = self.data.state;
        let v = match e {
            Entry::Time => return Err(Refusal::Time),
            Entry::Dimension(d) => unreachable!("{} is set by set_uint64", d.name),
            // Arrays are fixed parameters.
            Entry::Array(a) => &Variable {
                name: a.name,
                vr: a.vr,
                description: a.description,
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                kind: Kind::Real {
                    start: None,
                    unit: a.unit,
                    display_unit: None,
                },
            },
            Entry::Scalar(v) => v,
        };
        if s == MachineState::IntermediateUpdateMode
            && !M::info().intermediate_update.contains(&v.vr)
        {
            return Err(Refusal::NotIntermediate {
                name: v.name,
                allowed: M::info()
                    .intermediate_update
                    .iter()
                    .filter_map(|vr| M::info().variables.iter().find(|x| x.vr == *vr))
                    .map(|x| x.name)
                    .collect(),
            });
        }
        if matches!(
            s,
            MachineState::ConfigurationMode | MachineState::ReconfigurationMode
        ) {
            return Err(Refusal::NotStructural {
                name: v.name,
                state: s.name(),
            });
        }
        match v.causality {
            Causality::Output => Err(Refusal::Output(v.name)),
            Causality::Input => Ok(()),
            Causality::Parameter if v.variability == Variability::Fixed => match s {
                MachineState::Instantiated | MachineState::InitializationMode => Ok(()),
                _ => Err(Refusal::Fixed {
                    name: v.name,
                    until: "fmi3ExitInitializationMode",
                    state: s.name(),
                }),
            },
            Causality::Parameter => Ok(()),
        }
    }

    fn check_set(&self, func: &str, ty: Type3, vrs: &[u32]) -> Result<(), fmi3Status> {
        for vr in vrs {
            let e = self.lookup(ty, *vr).map_err(|e| self.error(func, &e))?;
            if ty != Type3::Float64 && !matches!(e, Entry::Scalar(_)) {
                return Err(self.error(func, format!("'{}' is not a scalar", e.name())));
            }
            self.settable(e).map_err(|e| self.error(func, &e))?;
        }
        Ok(())
    }

    /// fmi3SetFloat64: reals and arrays (each array with its dimension's
    /// length); all values checked first, then all set, so a refused call
    /// changes nothing.
    pub fn set_float64(&mut self, func: &str, vrs: &[u32], values: &[f64]) -> fmi3Status {
        if let Err(s) = self
            .float64_entries(func, vrs, values.len())
            .map(|_| ())
            .and_then(|()| self.check_set(func, Type3::Float64, vrs))
        {
            return s;
        }
        let mut at = 0;
        for vr in vrs {
            let Ok(e) = self.lookup(Type3::Float64, *vr) else {
                continue;
            };
            let n = self.length(e);
            let m = &mut self.data.model;
            match e {
                Entry::Scalar(v) => m.set_real(v.vr, values[at]),
                Entry::Array(a) => m.set_real_array(a.vr, &values[at..at + n]),
                Entry::Time | Entry::Dimension(_) => unreachable!("refused by check_set"),
            }
            at += n;
        }
        fmi3Status::fmi3OK
    }

    /// fmi3SetInt32 (integers) and fmi3SetInt64 (enumerations: the value
    /// must be one of the type's items).
    pub fn set_integers(
        &mut self,
        func: &str,
        ty: Type3,
        vrs: &[u32],
        values: &[i64],
    ) -> fmi3Status {
        if let Err(s) = self
            .count(func, vrs, values.len())
            .and_then(|()| self.check_set(func, ty, vrs))
        {
            return s;
        }
        let info = M::info();
        for (vr, x) in vrs.iter().zip(values) {
            let Ok(Some(v)) = self.scalar(ty, *vr) else {
                continue;
            };
            let x32 = i32::try_from(*x);
            let problem = match x32 {
                Err(_) => Some(format!("{} = {x} is out of range", v.name)),
                Ok(x) => info.enumeration_error(v, x),
            };
            if let Some(p) = problem {
                return self.error(func, &p);
            }
        }
        let m = &mut self.data.model;
        vrs.iter()
            .zip(values)
            .for_each(|(r, v)| m.set_integer(*r, *v as i32));
        fmi3Status::fmi3OK
    }

    /// fmi3SetString.
    pub fn set_strings(&mut self, func: &str, vrs: &[u32], values: &[&str]) -> fmi3Status {
        if let Err(s) = self
            .count(func, vrs, values.len())
            .and_then(|()| self.check_set(func, Type3::String, vrs))
        {
            return s;
        }
        let m = &mut self.data.model;
        vrs.iter()
            .zip(values)
            .for_each(|(r, v)| m.set_string(*r, v));
        fmi3Status::fmi3OK
    }

    /// fmi3GetOutputDerivatives: every (vr, order) is checked first (a
    /// Float64 output, 1 <= order <= maxOutputDerivativeOrder, one the unit
    /// provides), then all are written.
    pub fn get_output_derivatives(
        &self,
        func: &str,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> fmi3Status {
        if let Err(s) = self.count(func, vrs, out.len()) {
            return s;
        }
        for (vr, order) in vrs.iter().zip(orders) {
            let checked = match self.scalar(Type3::Float64, *vr) {
                Ok(Some(v)) => {
                    fmi_unit::output_derivative(&self.data.model, v, *order).map_err(Refusal::from)
                }
                Ok(None) => Err(fmi_unit::DerivativeError::NotAnOutput("time").into()),
                Err(e) => Err(e),
            };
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
        fmi3Status::fmi3OK
    }

    /// Runs the model's step with the instance's logger.
    pub fn step(&mut self, t: f64, h: f64) -> StepOutcome {
        let log = InstanceLog {
            logger: &self.logger,
        };
        self.data.model.do_step(t, h, &log)
    }

    /// fmi3Reset: back to the start values, as after instantiation
    /// (`startValues.txt` applied again).
    pub fn reset(&mut self) -> fmi3Status {
        self.data = Data::new(M::new());
        self.apply_start_values();
        fmi3Status::fmi3OK
    }
}

// ------------------------------------------------------------------ snapshots

/// The magic bytes of an FMI 3.0 state (the 2.0 layer refuses it).
const MAGIC: &[u8; 8] = b"FMI3SNAP";

/// Serializes a snapshot in the envelope of [`fmi_unit::snapshot`].
pub fn serialize<M: Model>(data: &Data<M>) -> Vec<u8> {
    fmi_unit::snapshot::serialize::<M>(
        MAGIC,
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

/// Reads what [`serialize`] wrote; refuses truncated, corrupted, other-version,
/// other-layer and other-unit byte strings with a message that says which.
pub fn deserialize<M: Model>(bytes: &[u8]) -> Result<Data<M>, SnapshotError> {
    let (e, model) = fmi_unit::snapshot::deserialize::<M>(MAGIC, bytes)?;
    Ok(Data {
        state: MachineState::from_u8(e.state).ok_or(SnapshotError::UnknownState(e.state))?,
        model,
        time: e.time,
        start_time: e.start_time,
        stop_time: e.stop_time,
        last_successful_time: e.last_successful_time,
    })
}
