//! The run CSV: `t,x,h,V,mach,alpha,beta,q,thrust,mass,rho,a,iterations,gamma,kappa,downrange`,
//! one row per internal step, SI units and radians (κ in rad/m), every number
//! in the shortest form that reads back to the same `f64`. x is the distance
//! along the path, q the pitch rate (α̇ + κV), γ the flight-path angle θ(x),
//! downrange the horizontal distance from the start of the path.

use super::error::CliError;
use rocket_guidance::guidance::Sample;
use std::io::{self, Write};
use std::path::Path;

/// Writes the samples to `w`: the header [`Sample::COLUMNS`], then a row per
/// sample.
pub fn write(w: &mut impl Write, samples: &[Sample]) -> io::Result<()> {
    let mut w = io::BufWriter::new(w);
    writeln!(w, "{}", Sample::COLUMNS.join(","))?;
    for s in samples {
        for (i, (name, v)) in Sample::COLUMNS.iter().zip(s.values()).enumerate() {
            let sep = if i == 0 { "" } else { "," };
            if *name == "iterations" {
                write!(w, "{sep}{}", s.iterations)?;
            } else {
                // `{:?}` on f64 is the shortest representation that round-trips.
                write!(w, "{sep}{v:?}")?;
            }
        }
        writeln!(w)?;
    }
    w.flush()
}

/// Writes the samples to the file `path`; the error names the file.
pub fn write_file(path: &Path, samples: &[Sample]) -> Result<(), CliError> {
    let mut f = std::fs::File::create(path).map_err(CliError::create(path))?;
    write(&mut f, samples).map_err(CliError::write(path))
}
