//! The FMI 3.0 Co-Simulation layer, beside `fmi2/` and of the same shape.
//!
//! Under construction (issue 15): so far the C types of the official headers
//! ([`types`], headers in `fmi3/c/`) and the Co-Simulation state machine as
//! data ([`state`]). No unit exports FMI 3.0 yet.

#![forbid(unsafe_code)]

pub mod state;
pub mod types;
