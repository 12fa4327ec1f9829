//! Output of the command line: CSV files, figures and reports. The physics is
//! the library's; `loop_design` linearises it (numerically) for the loop's report.

pub mod csv_out;
pub mod error;
pub mod fly;
pub mod loop_design;
pub mod loop_sweep;
pub mod params;
pub mod plot;
pub mod sweep;
