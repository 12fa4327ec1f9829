//! # RocketGuidance as an FMU: the FMI 2.0 and 3.0 C functions
//!
//! The cdylib that `cargo xtask fmu` packages: [`rocket_guidance_unit`]'s
//! model (its variables and behaviour, re-exported here) behind the
//! exporter's functions of both versions ([`fmi_export`]). The model lives
//! in its own crate so that a program may link both units' models without
//! their two sets of C symbols (`rocket-system`, the Python package, the
//! CLI's `fly`).

#![deny(unsafe_code)]

pub use rocket_guidance_unit::*;

fmi_export::export_fmi2!(rocket_guidance_unit::RocketGuidance);
fmi_export::export_fmi3!(rocket_guidance_unit::RocketGuidance);
