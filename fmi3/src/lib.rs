//! # fmi3-slave
//!
//! The FMI 3.0 Co-Simulation layer, beside `fmi2-slave` and of the same
//! shape, serving the same units (an [`fmi_unit::Model`] with its
//! [`fmi_unit::ModelInfo`]). The call chain, from the importer down:
//!
//! 1. `extern "C" fn fmi3DoStep(...)`: one of the 75 symbols that
//!    [`export_fmi3!`] generates from the one list of prototypes,
//!    [`fmi3_functions!`], each a one-line call into [`ffi`].
//! 2. [`ffi::fmi3DoStep`]: the only unsafe code (denied elsewhere): the
//!    instance pointer, the state machine ([`state::ALLOWED`]), the panic
//!    guard, C arguments into Rust values.
//! 3. [`cosim`]: the Co-Simulation rules (times, the stop time, discards and
//!    `lastSuccessfulTime`, what a failure does to the machine state).
//! 4. [`instance::Instance`]: value references and FMI 3.0 types against the
//!    unit's description, the set rules, logging, snapshots.
//! 5. The unit's [`fmi_unit::Model`].
//!
//! The 3.0 `modelDescription.xml` ([`description`]) is written from the same
//! description as the 2.0 one, and carries the same GUID as its
//! instantiation token.

#![deny(unsafe_code)]

pub mod cosim;
pub mod description;
#[allow(unsafe_code)]
pub mod ffi;
pub mod instance;
pub mod state;
pub mod types;

pub use fmi_unit::{Log, Model, ModelInfo, Status, StepOutcome};
