//! # fmi2-slave
//!
//! A small, safe layer for writing FMI 2.0 Co-Simulation units in Rust, shared
//! by the units of this workspace. The call chain, from the importer down:
//!
//! 1. `extern "C" fn fmi2DoStep(...)` — one of the 34 symbols that
//!    [`export_fmi2!`] generates in the unit's cdylib from the one list of
//!    prototypes, [`fmi2_functions!`], each a one-line call into [`ffi`].
//! 2. [`ffi::fmi2DoStep`] — the only unsafe code (the crate denies it
//!    elsewhere): checks the instance pointer, the state machine
//!    ([`state::ALLOWED`], one mask per function), catches panics, turns C
//!    arguments into Rust values.
//! 3. [`cosim`] — safe: the Co-Simulation rules of each function (times, step
//!    sizes, the stop time, discards, statuses, what a failure does to the
//!    machine state).
//! 4. [`instance::Instance`] — safe: value-reference and type checks against the
//!    unit's [`description::ModelInfo`], the set rules, logging (categories by
//!    name), snapshots.
//! 5. [`instance::Model`] (`fmi_unit::Model`, the contract the FMI 3.0 layer
//!    serves too) — the unit itself: plain Rust that never sees an FMI type.
//!
//! `modelDescription.xml` is written from the same [`description::ModelInfo`],
//! and the GUID is a hash of that description, so binary and XML always agree.

#![deny(unsafe_code)]

pub mod cosim;
pub mod description;
#[allow(unsafe_code)]
pub mod ffi;
pub mod instance;
pub mod state;
pub mod types;
pub mod uri;

pub use description::ModelInfo;
pub use fmi_unit::{Log, Model, Status, StepOutcome};
