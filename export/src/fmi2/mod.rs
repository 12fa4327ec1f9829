//! FMI 2.0 Co-Simulation, in safe code: the standard's C types
//! ([`types`]), its state machine as data ([`state`]), its Co-Simulation
//! rules ([`cosim`]), value access by base type ([`instance`]), file URIs
//! ([`uri`]) and the `modelDescription.xml` writer ([`description`]). The
//! exported functions are in [`crate::ffi::fmi2`]; what 2.0 shares with 3.0
//! is in [`crate::instance`].
//!
//! The GUID is a hash of the description, so binary and XML always agree.

pub mod cosim;
pub mod description;
pub mod instance;
pub mod state;
pub mod types;
pub mod uri;

pub use description::ModelInfo;
pub use fmi_unit::{Log, Model, Status, StepOutcome};

pub use instance::Fmi2;
