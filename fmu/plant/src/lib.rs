//! # RocketPlant as an FMU: the FMI 2.0 and 3.0 C functions
//!
//! The cdylib that `cargo xtask fmu` packages: [`rocket_plant_unit`]'s
//! model (its variables and behaviour, re-exported here) behind the
//! exporter's functions of both versions ([`fmi_export`]), as
//! RocketGuidance's (`rocket-guidance-fmu`).

#![deny(unsafe_code)]

pub use rocket_plant_unit::*;

fmi_export::export_fmi2!(rocket_plant_unit::RocketPlant);
fmi_export::export_fmi3!(rocket_plant_unit::RocketPlant);
