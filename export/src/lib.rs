//! # fmi-export
//!
//! Exports a unit written against `fmi-unit` (a [`fmi_unit::Model`] with its
//! [`fmi_unit::ModelInfo`]) as an FMI 2.0 and an FMI 3.0 Co-Simulation unit,
//! from one binary.
//!
//! - [`instance`]: what an instance is in both versions (the model and
//!   its clock, logging, start values, the rules that read the same,
//!   snapshots), generic over the [`instance::Version`];
//! - [`fmi2`] and [`fmi3`]: each version's C types, state table,
//!   Co-Simulation rules, value access and `modelDescription.xml` writer, in
//!   safe code;
//! - [`ffi`]: the exported C functions of both versions, the only unsafe
//!   code of the crate (denied elsewhere).

#![deny(unsafe_code)]

#[allow(unsafe_code)]
pub mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod instance;

pub use fmi_unit::{Log, Model, ModelInfo, Status, StepOutcome};
