//! The run CSV: `t,x,h,V,mach,alpha,beta,q,thrust,mass,rho,a,iterations,gamma,kappa,downrange`,
//! one row per internal step, SI units and radians (κ in rad/m), every number
//! in the shortest form that reads back to the same `f64`. x is the distance
//! along the path, q the pitch rate (α̇ + κV), γ the flight-path angle θ(x),
//! downrange the horizontal distance from the start of the path.

use rocket_guidance::guidance::Sample;
use std::io::{self, Write};
use std::path::Path;

/// The header line.
pub const HEADER: &str =
    "t,x,h,V,mach,alpha,beta,q,thrust,mass,rho,a,iterations,gamma,kappa,downrange";

/// Writes the samples to `w`.
pub fn write(w: &mut impl Write, samples: &[Sample]) -> io::Result<()> {
    let mut w = io::BufWriter::new(w);
    writeln!(w, "{HEADER}")?;
    for s in samples {
        // `{:?}` on f64 is the shortest representation that round-trips.
        writeln!(
            w,
            "{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{},{:?},{:?},{:?}",
            s.t,
            s.x,
            s.h,
            s.v,
            s.mach,
            s.alpha,
            s.beta,
            s.q,
            s.thrust,
            s.mass,
            s.rho,
            s.a,
            s.iterations,
            s.gamma,
            s.kappa,
            s.downrange
        )?;
    }
    w.flush()
}

/// Writes the samples to the file `path`; the error names the file.
pub fn write_file(path: &Path, samples: &[Sample]) -> Result<(), String> {
    let mut f = std::fs::File::create(path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    write(&mut f, samples).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
