//! The FMI 2.0 instance: value access with the standard's rules, by base
//! type (value references are unique per type in 2.0), in safe code. What
//! both versions share (the model and its clock, logging, start values,
//! snapshots) is in [`crate::instance`]; the Co-Simulation rules of the
//! functions are in [`crate::fmi2::cosim`].

use crate::fmi2::description::{BaseType, Causality, ModelInfo, Variable};
use crate::fmi2::state::MachineState;
use crate::fmi2::types::*;
pub use crate::instance::{InstanceLog, Logger};
pub use fmi_unit::model::{Log, Model, START_VALUES_FILE, Status, StepOutcome};
pub use fmi_unit::snapshot::SNAPSHOT_VERSION;
use fmi_unit::{Refusal, StartValue};
use std::ffi::CStr;

/// An FMI 2.0 instance.
pub type Instance<M> = crate::instance::Instance<Fmi2, M>;

/// What an FMI 2.0 snapshot captures.
pub type Data<M> = crate::instance::Data<MachineState, M>;

/// Per base type, value reference → index into the model's variables (built
/// once, so that a get or set looks a variable up in O(1)).
pub type Index = [Vec<Option<u16>>; 4];

fn type_slot(ty: BaseType) -> usize {
    match ty {
        BaseType::Real => 0,
        BaseType::Integer => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    }
}

pub(crate) fn build_index(info: &ModelInfo) -> Index {
    let mut index: Index = Default::default();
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
    /// The variable for `vr` accessed as `ty`, or a message saying what is wrong.
    pub(crate) fn lookup(&self, ty: BaseType, vr: u32) -> Result<&'static Variable, Refusal> {
        let info = M::info();
        let found = self.extra[type_slot(ty)]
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
            Out::Boolean(v) => vrs
                .iter()
                .zip(v)
                .for_each(|(r, o)| *o = i32::from(self.data.model.get_boolean(*r))),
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
        Ok(self.strings(vrs))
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
            if let Err(e) = self.causality_allows(v) {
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

/// A C string argument as UTF-8, or why not.
pub fn c_str<'a>(p: &'a CStr, what: &str) -> Result<&'a str, Refusal> {
    p.to_str().map_err(|_| Refusal::NotUtf8(what.to_string()))
}

/// FMI 2.0, as the shared code sees it ([`crate::instance::Version`]).
#[derive(Debug, Clone, Copy)]
pub struct Fmi2;

impl crate::instance::Version for Fmi2 {
    type Status = fmi2Status;
    type State = MachineState;
    type Extra<M: Model> = Index;
    const MAGIC: &'static [u8; 8] = b"FMI2SNAP";
    const INSTANTIATE: &'static str = "fmi2Instantiate";
    const SETS_EXPERIMENT: &'static str = "fmi2SetupExperiment";
    const EXIT_INITIALIZATION: &'static str = "fmi2ExitInitializationMode";
    const SET_DEBUG_LOGGING: &'static str = "fmi2SetDebugLogging";
    const INITIALIZATION: MachineState = MachineState::InitializationMode;
    const READY: MachineState = MachineState::StepComplete;
    const TERMINATED: MachineState = MachineState::Terminated;
    const FREE_INSTANCE: &'static str = "fmi2FreeInstance";
    const FMU_STATE: &'static str = "FMUstate";
    const SERIALIZED_SIZE: &'static str = "fmi2SerializedFMUstateSize";
    const ARRAY_LENGTH: &'static str = "nvr";
    const VR_ARRAY: &'static str = "vr[]";
    const VALUE_ARRAY: &'static str = "value[]";
    const VALUES: &'static str = "value";
    const ORDER_ARRAY: &'static str = "order[]";

    fn not_provided(_function: &str) -> &'static str {
        "not provided by this unit"
    }

    fn extra<M: Model>(info: &'static ModelInfo) -> Index {
        build_index(info)
    }

    /// Sets a start value as fmi2SetReal, fmi2SetInteger or fmi2SetString.
    fn set_start<M: Model>(
        inst: &mut Instance<M>,
        v: &'static Variable,
        value: StartValue<'_>,
    ) -> bool {
        let (f, vr) = ("start values", &[v.vr]);
        let status = match value {
            StartValue::Real(x) => inst.set(f, BaseType::Real, vr, Values::Real(&[x])),
            StartValue::Integer(x) => inst.set(f, BaseType::Integer, vr, Values::Integer(&[x])),
            StartValue::String(x) => inst.set(f, BaseType::String, vr, Values::String(&[x])),
        };
        status == fmi2Status::fmi2OK
    }
}
