//! `rocket-guidance loop-sweep`: the closed-loop dispersion study. The
//! rocket (RocketPlant's equations) dispersed by a spec, flown by the
//! nominal command law with its loop on the measured deviation closed,
//! under a Jacobi master of step H holding `beta_hold`
//! ([`rocket_guidance_dispersion::closed_loop`]); on all cores.

use super::error::CliError;
use rayon::prelude::*;
use rocket_guidance::guidance::steer::LineFeedback;
use rocket_guidance::tables::{AeroTable, MassTable};
use rocket_guidance_dispersion::closed_loop::{LINE, LoopOptions, LoopResult, run_loop_case};
use rocket_guidance_dispersion::{Spec, percentile};
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// Runs the study and writes `cases.csv` and `summary.md` into `out`;
/// returns the summary.
pub fn run(
    spec: &Spec,
    (aero, mass): (&AeroTable, &MassTable),
    n: usize,
    options: LoopOptions,
    threads: Option<usize>,
    out: &Path,
) -> Result<String, CliError> {
    std::fs::create_dir_all(out).map_err(CliError::create(out))?;
    let cases = spec.sample(n);
    let pool = super::sweep::pool(threads)?;
    let started = Instant::now();
    let results: Vec<LoopResult> = pool.install(|| {
        cases
            .par_iter()
            .map(|c| run_loop_case(spec, aero, mass, c, options))
            .collect()
    });
    let elapsed = started.elapsed().as_secs_f64();
    let mut csv = String::from("case");
    for (name, _) in cases.first().map_or(&[][..], |c| &c.values[..]) {
        let _ = write!(csv, ",{name}");
    }
    csv.push_str(",max_deviation,final_deviation,max_beta,saturated,valid,reason\n");
    for (c, r) in cases.iter().zip(&results) {
        let _ = write!(csv, "{}", c.index);
        for (_, v) in &c.values {
            let _ = write!(csv, ",{v:?}");
        }
        let reason = r.failure.as_deref().unwrap_or("").replace(['"', '\n'], "'");
        let _ = writeln!(
            csv,
            ",{:?},{:?},{:?},{},{},\"{reason}\"",
            r.max_deviation,
            r.final_deviation,
            r.max_beta,
            r.saturated as u8,
            r.failure.is_none() as u8
        );
    }
    let p = out.join("cases.csv");
    std::fs::write(&p, csv).map_err(CliError::write(&p))?;
    let text = summary(&results, n, options, pool.current_num_threads(), elapsed);
    let p = out.join("summary.md");
    std::fs::write(&p, &text).map_err(CliError::write(&p))?;
    Ok(text)
}

fn summary(r: &[LoopResult], n: usize, o: LoopOptions, threads: usize, elapsed: f64) -> String {
    let ok: Vec<&LoopResult> = r.iter().filter(|r| r.failure.is_none()).collect();
    let dev: Vec<f64> = ok.iter().map(|r| r.max_deviation).collect();
    let beta: Vec<f64> = ok.iter().map(|r| r.max_beta.to_degrees()).collect();
    let mut t = String::new();
    let _ = writeln!(t, "# Closed-loop dispersion: {n} cases\n");
    let loop_text = match o.feedback {
        Some(f) => format!(
            "lineFeedback = on (bandwidth {} rad/s, damping {}, integral {} rad/s)",
            f.bandwidth, f.damping, f.integral
        ),
        None => "lineFeedback = off".to_string(),
    };
    let _ = writeln!(
        t,
        "The rocket dispersed by the spec (all but {}), the nominal law with {loop_text}, measured x and V, \
         a Jacobi master at H = {} s holding beta_hold. {threads} threads, {elapsed:.2} s: {:.1} cases/s.\n",
        LINE.join(", "),
        o.step,
        n as f64 / elapsed
    );
    let _ = writeln!(
        t,
        "Failed: {} of {n}. Saturated (the command held at the plant beyond its canardLimit at some step): {} of {n}.\n\n\
         | percentile | max abs(deviation) [m] | max abs(beta) [deg] |\n|---|---|---|",
        r.len() - ok.len(),
        r.iter().filter(|r| r.saturated).count()
    );
    for p in [50.0, 90.0, 99.0, 99.9, 100.0] {
        let _ = writeln!(
            t,
            "| {p} | {:.3e} | {:.4} |",
            percentile(&dev, p),
            percentile(&beta, p)
        );
    }
    for r in r.iter().filter(|r| r.failure.is_some()).take(5) {
        let _ = writeln!(
            t,
            "\ncase {}: {}",
            r.index,
            r.failure.as_deref().unwrap_or("")
        );
    }
    t
}

/// The loop's design from the command line: `None` with `--feedback off`.
pub fn design(
    on: bool,
    bandwidth: f64,
    damping: f64,
    integral: f64,
) -> Result<Option<LineFeedback>, CliError> {
    if !on {
        return Ok(None);
    }
    let f = LineFeedback {
        bandwidth,
        damping,
        integral,
    };
    f.validate()?;
    Ok(Some(f))
}
