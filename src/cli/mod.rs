//! Output of the command line: CSV files and figures. Nothing here computes physics.

pub mod csv_out;
pub mod loop_sweep;
pub mod params;
pub mod plot;
pub mod sweep;
