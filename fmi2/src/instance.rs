//! The instance: the model's safe contract ([`Model`]), logging, value access
//! with the standard's rules, and state snapshots. No unsafe code here (the
//! importer's logger is called through `ffi::call_logger`); the
//! Co-Simulation rules of the functions are in [`crate::cosim`].

use crate::description::{
    BaseType, Causality, LOG_ERROR, LOG_WARNING, ModelInfo, Variability, Variable,
};
use crate::state::MachineState;
use crate::types::*;
pub use fmi_unit::model::{Log, Model, START_VALUES_FILE, Status, StepOutcome};
use fmi_unit::snapshot::Envelope;
pub use fmi_unit::snapshot::SNAPSHOT_VERSION;
use fmi_unit::{Refusal, SnapshotError, StartValue};
use std::ffi::{CStr, CString};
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
    callbacks: fmi2CallbackFunctions,
    name: CString,
    /// The categories that reach it.
    categories: fmi_unit::Categories,
}

impl Logger {
    /// A logger for `name` with the importer's callbacks.
    pub fn new(
        callbacks: fmi2CallbackFunctions,
        name: &str,
        logging_on: bool,
        info: &'static ModelInfo,
    ) -> Self {
        Logger {
            callbacks,
            name: CString::new(name.replace('\0', " ")).unwrap_or_default(),
            categories: fmi_unit::Categories::new(info, logging_on),
        }
    }
}

/// The logger as seen by a model of info `info`.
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
            &self.logger.callbacks,
            &self.logger.name,
            fmi2Status::from(status),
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
        for (n, line) in fmi_unit::start_values(M::info(), &text) {
            let problem = match line {
                Err(e) => Some(e.to_string()),
                Ok((v, value)) => self.set_start(v, value).err().map(|e| e.to_string()),
            };
            if let Some(p) = problem {
                self.warning(
                    "fmi2Instantiate",
                    format!("{}, line {n}: {p}; ignored", path.display()),
                );
            }
        }
    }

    fn set_start(&mut self, v: &'static Variable, value: StartValue<'_>) -> Result<(), Refusal> {
        const F: &str = "start values";
        let status = match value {
            StartValue::Real(x) => self.set(F, BaseType::Real, &[v.vr], Values::Real(&[x])),
            StartValue::Integer(x) => {
                self.set(F, BaseType::Integer, &[v.vr], Values::Integer(&[x]))
            }
            StartValue::String(x) => self.set(F, BaseType::String, &[v.vr], Values::String(&[x])),
        };
        if status == fmi2Status::fmi2OK {
            Ok(())
        } else {
            Err(Refusal::StartValue {
                name: v.name,
                value: format!("{value:?}"),
            })
        }
    }

    /// The model's logger.
    pub fn log(&self) -> InstanceLog<'_> {
        InstanceLog {
            logger: &self.logger,
        }
    }

    /// Logs an error of function `func` (category `logStatusError`).
    pub fn error(&self, func: &str, message: impl std::fmt::Display) -> fmi2Status {
        self.log()
            .log(Status::Error, LOG_ERROR, &format!("{func}: {message}"));
        fmi2Status::fmi2Error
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

    /// fmi2SetDebugLogging with category names already read.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> fmi2Status {
        match self.logger.categories.set(on, names) {
            None => fmi2Status::fmi2OK,
            Some(w) => {
                self.warning("fmi2SetDebugLogging", &w);
                fmi2Status::fmi2Warning
            }
        }
    }

    /// The variable for `vr` accessed as `ty`, or a message saying what is wrong.
    fn lookup(&self, ty: BaseType, vr: u32) -> Result<&'static Variable, Refusal> {
        let info = M::info();
        let found = self.index[type_slot(ty)]
            .get(vr as usize)
            .copied()
            .flatten();
        found
            .map(|i| &info.variables[i as usize])
            .ok_or_else(|| match info.any_variable(vr) {
                Some(v) => Refusal::WrongType {
                    vr,
                    name: v.name,
                    is: v.base_type().name(),
                    asked: ty.name(),
                },
                None => Refusal::NotOfType {
                    vr,
                    ty: ty.name(),
                    unit: info.model_identifier,
                },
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
    fn settable(&self, v: &'static Variable) -> Result<(), Refusal> {
        let s = self.data.state;
        match v.causality {
            Causality::Output => Err(Refusal::Output(v.name)),
            Causality::Input => Ok(()),
            Causality::Parameter if v.variability == Variability::Fixed => match s {
                MachineState::Instantiated | MachineState::InitializationMode => Ok(()),
                _ => Err(Refusal::Fixed {
                    name: v.name,
                    until: "fmi2ExitInitializationMode",
                    state: s.name(),
                }),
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
            if let Values::Integer(x) = &values
                && let Some(e) = info.enumeration_error(v, x[i])
            {
                return self.error(func, &e);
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
        for (vr, order) in vrs.iter().zip(orders) {
            let checked = self
                .lookup(BaseType::Real, *vr)
                .and_then(|v| Ok(fmi_unit::output_derivative(&self.data.model, v, *order)?));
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
                    format!("'{}' takes no derivative of order {order}", v.name),
                );
            }
            if !value.is_finite() {
                return self.error(
                    func,
                    format!("the derivative of order {order} of '{}' is {value}", v.name),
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

/// The magic bytes of an FMI 2.0 state (a 3.0 unit refuses it: the machine
/// states differ).
const MAGIC: &[u8; 8] = b"FMI2SNAP";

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

/// Reads what [`serialize`] wrote; refuses truncated, corrupted, other-version
/// and other-unit byte strings with a message that says which.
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

/// A C string argument as UTF-8, or why not.
pub fn c_str<'a>(p: &'a CStr, what: &str) -> Result<&'a str, Refusal> {
    p.to_str().map_err(|_| Refusal::NotUtf8(what.to_string()))
}
