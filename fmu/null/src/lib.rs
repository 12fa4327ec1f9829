//! NullUnit: y = u, nothing else, on the same FMI layer as the rocket units.
//! Its cost per step is the floor of the layer and of the importer, against
//! which the benchmarks compare RocketGuidance.

#![deny(unsafe_code)]

use fmi_unit::description::{Causality, GuidCache, Kind, ModelInfo, Variability, Variable};
use fmi_unit::{Log, Model, StepOutcome};
use std::path::Path;

/// A Real without a unit.
const fn real(
    name: &'static str,
    causality: Causality,
    start: Option<f64>,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr: 0,
        description,
        causality,
        variability: Variability::Continuous,
        kind: Kind::Real {
            start,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
        },
    }
}

fmi_unit::declare! {
    NullUnit;
    U = 1 => Declared::real(real("u", Causality::Input, Some(0.0), "Input"), |n| n.u)
        .set_real(|n, v| n.u = v);
    Y = 2 => Declared::real(
        real("y", Causality::Output, None, "Output: u at the last step"),
        |n| n.y,
    );
}

/// The description.
pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "NullUnit",
    description: "Does no work: y = u (a benchmark floor)",
    version: env!("CARGO_PKG_VERSION"),
    log_categories: &[
        ("logStatusError", "Errors"),
        ("logStatusWarning", "Warnings"),
        (
            "logStatusDiscard",
            "Discarded steps and unavailable statuses",
        ),
    ],
    default_experiment: (0.0, 25.0, 0.001),
    units: &[],
    enumerations: &[],
    variables: &VARIABLES,
    about_html: "<p>A unit that does no work, as the floor of benchmarks.</p>",
    max_output_derivative_order: 0,
    can_interpolate_inputs: false,
    intermediate_update: &[],
    dimensions: &[],
    arrays: &[],
    guid_cache: GuidCache::new(),
};

/// A saved state of another length than the unit's 16 bytes (the only
/// thing NullUnit refuses).
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("{0} bytes where 16 are expected")]
pub struct StateLength(pub usize);

/// The state: the input and the output.
#[derive(Debug, Clone, Default)]
pub struct NullUnit {
    u: f64,
    y: f64,
}

impl Model for NullUnit {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn new() -> Self {
        NullUnit::default()
    }
    fn get_real(&self, vr: u32) -> f64 {
        DECLARED.get_real(self, vr).unwrap_or(f64::NAN)
    }
    fn get_integer(&self, _: u32) -> i32 {
        0
    }
    fn get_string(&self, _: u32) -> &str {
        ""
    }
    fn set_real(&mut self, vr: u32, v: f64) {
        DECLARED.set_real(self, vr, v);
    }
    fn set_integer(&mut self, _: u32, _: i32) {}
    fn set_string(&mut self, _: u32, _: &str) {}
    fn exit_initialization(
        &mut self,
        _: f64,
        _: Option<&Path>,
        _: &impl Log,
    ) -> Result<(), StateLength> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &impl Log) -> StepOutcome {
        self.y = self.u;
        StepOutcome::Done
    }
    type Checkpoint = NullUnit;
    fn checkpoint(&self) -> NullUnit {
        self.clone()
    }
    fn rollback(&mut self, c: NullUnit) {
        *self = c;
    }
    fn to_bytes(&self) -> Vec<u8> {
        [self.u.to_le_bytes(), self.y.to_le_bytes()].concat()
    }
    type Error = StateLength;

    fn from_bytes(b: &[u8]) -> Result<Self, StateLength> {
        if b.len() != 16 {
            return Err(StateLength(b.len()));
        }
        let f = |i: usize| f64::from_le_bytes(b[i..i + 8].try_into().expect("8 bytes"));
        Ok(NullUnit { u: f(0), y: f(8) })
    }
}

fmi_export::export_fmi2!(crate::NullUnit);
fmi_export::export_fmi3!(crate::NullUnit);

#[cfg(test)]
mod tests {
    #[test]
    fn the_description_is_consistent() {
        super::INFO.check().unwrap();
    }
}
