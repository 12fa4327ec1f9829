//! The FMI 3.0 instance: value access with the standard's rules, in safe
//! code. What both versions share (the model and its clock, logging, start
//! values, snapshots) is in [`crate::instance`]; the Co-Simulation rules of
//! the functions are in [`crate::fmi3::cosim`].
//!
//! How the unit's variables map to 3.0's types: Real → `Float64`, Integer →
//! `Int32`, Enumeration → `Int64` (the standard reads and writes
//! enumerations as it; values outside `i32` are no item and are refused),
//! String → `String`; `time` (value reference 0) is a `Float64` that can be
//! read in every state that allows a get. The unit has no variable of the
//! other types: their getters and setters refuse every value reference.

use crate::fmi3::description::{
    ArrayVariable, Causality, Dimension, Kind, ModelInfo, TIME_VR, Variability, Variable,
};
use crate::fmi3::state::MachineState;
use crate::fmi3::types::*;
pub use crate::instance::{InstanceLog, Logger};
use fmi_unit::Refusal;
pub use fmi_unit::model::{Log, Model, START_VALUES_FILE, StartValue, Status, StepOutcome};

/// An FMI 3.0 instance.
pub type Instance<M> = crate::instance::Instance<Fmi3, M>;

/// What an FMI 3.0 snapshot captures.
pub type Data<M> = crate::instance::Data<MachineState, M>;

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
    /// Booleans.
    Boolean,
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
            Type3::Boolean => "Boolean",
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
            Kind::Boolean { .. } => Type3::Boolean,
        }
    }
}

/// What an FMI 3.0 instance holds besides the shared parts.
pub struct Extra<M: Model> {
    /// Value reference → the variable (value references are unique across
    /// types in FMI 3.0), built once so that a get or set looks up in O(1).
    index: Vec<Option<Entry>>,
    /// The importer's intermediate-update callback and its environment
    /// (called by `ffi`; `None` if the importer gave none).
    pub(crate) update: Option<(fmi3IntermediateUpdateCallback, fmi3InstanceEnvironment)>,
    /// Where the step under way started: what a discard puts back
    /// ([`crate::fmi3::cosim`]).
    pub(crate) step_start: Option<StepStart<M>>,
}

impl<M: Model> Extra<M> {
    pub(crate) fn new(info: &'static ModelInfo) -> Self {
        Extra {
            index: build_index(info),
            update: None,
            step_start: None,
        }
    }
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
    /// Notes the importer's intermediate-update callback.
    pub fn want_intermediate_update(
        &mut self,
        callback: fmi3IntermediateUpdateCallback,
        environment: fmi3InstanceEnvironment,
    ) {
        self.extra.update = callback.is_some().then_some((callback, environment));
    }

    /// Whether the importer gave an intermediate-update callback.
    pub fn intermediate_update_wanted(&self) -> bool {
        self.extra.update.is_some()
    }

    /// What `vr` names, accessed as `ty`, or a message saying what is wrong.
    fn lookup(&self, ty: Type3, vr: u32) -> Result<Entry, Refusal> {
        let info = M::info();
        let e =
            self.extra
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

    /// fmi3GetBoolean.
    pub fn get_booleans(&self, func: &str, vrs: &[u32], out: &mut [bool]) -> fmi3Status {
        if let Err(s) = self.count(func, vrs, out.len()) {
            return s;
        }
        for vr in vrs {
            if let Err(e) = self.scalar(Type3::Boolean, *vr) {
                return self.error(func, &e);
            }
        }
        for (vr, o) in vrs.iter().zip(out) {
            *o = self.data.model.get_boolean(*vr);
        }
        fmi3Status::fmi3OK
    }

    /// fmi3SetBoolean: the units' Booleans are outputs, so a set is
    /// refused by the set rules (an output cannot be set), after the
    /// checks of the value references.
    pub fn set_booleans(&mut self, func: &str, vrs: &[u32], n_values: usize) -> fmi3Status {
        if let Err(s) = self
            .count(func, vrs, n_values)
            .and_then(|()| self.check_set(func, Type3::Boolean, vrs))
        {
            return s;
        }
        match vrs.first() {
            None => fmi3Status::fmi3OK,
            Some(vr) => self.error(
                func,
                format!("value reference {vr}: the unit has no Boolean that can be set"),
            ),
        }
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
        Ok(self.strings(vrs))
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
                    min: None,
                    max: None,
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
        self.causality_allows(v)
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

    /// fmi3GetOutputDerivatives: one value per value reference
    /// ([`crate::instance::Instance::output_derivatives`]; `time` has none).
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
        self.output_derivatives(func, vrs, orders, out, |vr| {
            self.scalar(Type3::Float64, vr)?
                .ok_or_else(|| fmi_unit::DerivativeError::NotAnOutput("time").into())
        })
    }
}

/// FMI 3.0, as the shared code sees it ([`crate::instance::Version`]).
#[derive(Debug, Clone, Copy)]
pub struct Fmi3;

impl crate::instance::Version for Fmi3 {
    type Status = fmi3Status;
    type State = MachineState;
    type Extra<M: Model> = Extra<M>;
    const MAGIC: &'static [u8; 8] = b"FMI3SNAP";
    const INSTANTIATE: &'static str = "fmi3InstantiateCoSimulation";
    const SETS_EXPERIMENT: &'static str = "fmi3EnterInitializationMode";
    const EXIT_INITIALIZATION: &'static str = "fmi3ExitInitializationMode";
    const SET_DEBUG_LOGGING: &'static str = "fmi3SetDebugLogging";
    const INITIALIZATION: MachineState = MachineState::InitializationMode;
    const READY: MachineState = MachineState::StepMode;
    const TERMINATED: MachineState = MachineState::Terminated;
    const FREE_INSTANCE: &'static str = "fmi3FreeInstance";
    const FMU_STATE: &'static str = "FMUState";
    const SERIALIZED_SIZE: &'static str = "fmi3SerializedFMUStateSize";
    const ARRAY_LENGTH: &'static str = "n";
    const VR_ARRAY: &'static str = "valueReferences[]";
    const VALUE_ARRAY: &'static str = "values[]";
    const VALUES: &'static str = "values";
    const ORDER_ARRAY: &'static str = "orders[]";

    fn not_provided(function: &str) -> &'static str {
        crate::fmi3::state::not_provided(function)
    }

    fn extra<M: Model>(info: &'static ModelInfo) -> Extra<M> {
        Extra::new(info)
    }

    /// Sets a start value as fmi3SetFloat64, fmi3SetInt32/Int64 or
    /// fmi3SetString.
    fn set_start<M: Model>(
        inst: &mut Instance<M>,
        v: &'static Variable,
        value: StartValue<'_>,
    ) -> bool {
        const F: &str = "start values";
        let status = match value {
            StartValue::Real(x) => inst.set_float64(F, &[v.vr], &[x]),
            StartValue::Integer(x) => inst.set_integers(F, Type3::of(v), &[v.vr], &[i64::from(x)]),
            StartValue::String(x) => inst.set_strings(F, &[v.vr], &[x]),
        };
        status == fmi3Status::fmi3OK
    }
}
