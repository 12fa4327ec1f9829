//! # fmi-unit
//!
//! The contract of a Co-Simulation unit, independent of the FMI version. A
//! unit is a [`Model`] with its [`ModelInfo`] (the variables, units,
//! enumerations, log categories and capability flags, as data); the
//! exporter (`fmi-export`, its `fmi2` and `fmi3` modules) turns that into
//! each standard's C functions and `modelDescription.xml`. A unit
//! written against this crate is exported in both versions by two macro
//! calls, from one binary. Its own variables are declared once each, with
//! [`declare!`] ([`access`]).

#![forbid(unsafe_code)]

pub mod access;
pub mod description;
pub mod error;
pub mod machine;
pub mod model;
pub mod snapshot;
pub mod xml;

pub use description::ModelInfo;
pub use error::{
    DerivativeError, DescriptionError, ExperimentError, Refusal, SnapshotError, StartValueError,
};
pub use model::{
    Categories, Log, Model, START_VALUES_FILE, StartValue, Status, StepOutcome, check_experiment,
    output_derivative, start_values,
};
