//! One cross-check case through the `fmi` crate (FMI 2.0 Co-Simulation),
//! printed as CSV on stdout: time and the named Real outputs every 10th
//! 1-ms step, 0 to 25 s, with the case FMU's defaults.
//!
//!     fmi-rs-run CASE.fmu NAME...

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (fmu, names) = args.split_first().ok_or("usage: fmi-rs-run CASE.fmu NAME...")?;
    let import: Fmi2Import = fmi::import::from_path(fmu)?;
    let vrs = names
        .iter()
        .map(|n| {
            import
                .model_description()
                .model_variables
                .variables
                .iter()
                .find(|v| &v.name == n)
                .map(|v| v.value_reference)
                .ok_or_else(|| format!("{fmu} has no variable {n}"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut cs = import.instantiate_cs("case", false, true)?;
    cs.setup_experiment(None, 0.0, None).map_err(|e| format!("{e:?}"))?;
    cs.enter_initialization_mode().map_err(|e| format!("{e:?}"))?;
    cs.exit_initialization_mode().map_err(|e| format!("{e:?}"))?;
    println!("time,{}", names.join(","));
    let mut values = vec![0.0; vrs.len()];
    let h = 1e-3;
    for k in 0..=25_000u32 {
        if k > 0 {
            cs.do_step(f64::from(k - 1) * h, h, true).map_err(|e| format!("{e:?}"))?;
        }
        if k % 10 == 0 {
            cs.get_real(&vrs, &mut values).map_err(|e| format!("{e:?}"))?;
            let row: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
            println!("{:?},{}", f64::from(k) * h, row.join(","));
        }
    }
    cs.terminate().map_err(|e| format!("{e:?}"))?;
    Ok(())
}
