//! FMI 3.0 Co-Simulation, in safe code, beside [`crate::fmi2`] and of the
//! same shape: the C types of the official 3.0 headers ([`types`]), the
//! state machine as data ([`state`]), the Co-Simulation rules with
//! intermediate update and discards that undo the step ([`cosim`]), value
//! access by 3.0 type, arrays and structural parameters ([`instance`]), and
//! the 3.0 `modelDescription.xml` writer ([`description`]), from the same
//! description as the 2.0 one, with the same GUID as its instantiation
//! token. The exported functions are in [`crate::ffi::fmi3`].

pub mod cosim;
pub mod description;
pub mod instance;
pub mod state;
pub mod types;

pub use fmi_unit::{Log, Model, ModelInfo, Status, StepOutcome};

pub use instance::Fmi3;
