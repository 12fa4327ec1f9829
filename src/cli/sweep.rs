//! `rocket-guidance sweep`: a dispersion study on all cores, its files and plots.

use super::error::CliError;
use indicatif::{ProgressBar, ProgressStyle};
use plotters::prelude::*;
use rayon::prelude::*;
use rocket_guidance::tables::{AeroTable, MassTable};
use rocket_guidance_dispersion::{Case, CaseResult, Spec, Summary, percentile, summarize};
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// Runs the study and writes `samples.csv`, `cases.csv`, `summary.md` and the plots into `out`.
pub fn run(
    spec: &Spec,
    aero: &AeroTable,
    mass: &MassTable,
    n: usize,
    threads: Option<usize>,
    out: &Path,
) -> Result<String, CliError> {
    std::fs::create_dir_all(out).map_err(CliError::create(out))?;
    let cases = spec.sample(n);
    write(out, "samples.csv", &samples_csv(&cases))?;
    let bar = ProgressBar::new(n as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {per_sec}, eta {eta}")
            .unwrap_or(ProgressStyle::default_bar()),
    );
    let pool = pool(threads)?;
    let started = Instant::now();
    let results: Vec<CaseResult> = pool.install(|| {
        cases
            .par_iter()
            .map(|c| {
                let r = rocket_guidance_dispersion::run_case(spec, aero, mass, c);
                bar.inc(1);
                r
            })
            .collect()
    });
    let elapsed = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    write(out, "cases.csv", &cases_csv(&cases, &results))?;
    let summary = summarize(&cases, &results);
    let mut text = summary_md(&summary, n, pool.current_num_threads(), elapsed);
    plots(out, &cases, &results, &summary)
        .map_err(|e| CliError::figure(out.join("plots"))(e.to_string()))?;
    write(out, "summary.md", &text)?;
    let _ = writeln!(
        text,
        "\nwrote samples.csv, cases.csv, summary.md and 3 plots to {}",
        out.display()
    );
    Ok(text)
}

/// A thread pool of `threads` workers (default: one per core).
pub fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(CliError::from)
}

fn write(out: &Path, name: &str, text: &str) -> Result<(), CliError> {
    let p = out.join(name);
    std::fs::write(&p, text).map_err(CliError::write(&p))
}

fn samples_csv(cases: &[Case]) -> String {
    let mut s = String::from("case");
    for (name, _) in cases.first().map_or(&[][..], |c| &c.values[..]) {
        let _ = write!(s, ",{name}");
    }
    s.push('\n');
    for c in cases {
        let _ = write!(s, "{}", c.index);
        for (_, v) in &c.values {
            let _ = write!(s, ",{v:?}");
        }
        s.push('\n');
    }
    s
}

fn cases_csv(cases: &[Case], results: &[CaseResult]) -> String {
    let mut s = samples_csv(&cases[..0]).trim_end().to_string();
    if let Some(c) = cases.first() {
        s = String::from("case");
        for (name, _) in &c.values {
            let _ = write!(s, ",{name}");
        }
    }
    s.push_str(",max_alpha,max_beta,max_beta_rate,final_V,valid,reason\n");
    for (c, r) in cases.iter().zip(results) {
        let _ = write!(s, "{}", c.index);
        for (_, v) in &c.values {
            let _ = write!(s, ",{v:?}");
        }
        let reason = r.failure.as_deref().unwrap_or("").replace(['"', '\n'], "'");
        let _ = writeln!(
            s,
            ",{:?},{:?},{:?},{:?},{},\"{reason}\"",
            r.max_alpha,
            r.max_beta,
            r.max_beta_rate,
            r.final_v,
            r.failure.is_none() as u8
        );
    }
    s
}

fn summary_md(s: &Summary, n: usize, threads: usize, elapsed: f64) -> String {
    let deg = |v: f64| v.to_degrees();
    let mut t = String::new();
    let _ = writeln!(t, "# Dispersion study: {n} cases\n");
    let _ = writeln!(
        t,
        "{threads} threads, {elapsed:.2} s: {:.1} cases/s.\n",
        n as f64 / elapsed
    );
    let _ = writeln!(
        t,
        "Infeasible: {} of {} ({:.2} %).\n",
        s.infeasible,
        s.cases,
        100.0 * s.infeasible as f64 / s.cases.max(1) as f64
    );
    let _ = writeln!(
        t,
        "| percentile | max abs(beta) [deg] | max abs(alpha) [deg] |\n|---|---|---|"
    );
    for (i, p) in ["50", "90", "99", "99.9"].iter().enumerate() {
        let _ = writeln!(
            t,
            "| {p} | {:.4} | {:.4} |",
            deg(s.max_beta[i]),
            deg(s.max_alpha[i])
        );
    }
    let _ = writeln!(
        t,
        "\nRank correlation (Spearman) of each input with max abs(beta):\n\n| input | rho |\n|---|---|"
    );
    for (name, r) in &s.drivers {
        let _ = writeln!(t, "| {name} | {r:+.3} |");
    }
    t
}

fn plots(
    out: &Path,
    cases: &[Case],
    results: &[CaseResult],
    summary: &Summary,
) -> Result<(), Box<dyn std::error::Error>> {
    super::plot::register_font();
    let ok: Vec<&CaseResult> = results.iter().filter(|r| r.failure.is_none()).collect();
    if ok.is_empty() {
        return Ok(());
    }
    let mb: Vec<f64> = ok.iter().map(|r| r.max_beta.to_degrees()).collect();
    // Histogram of max |beta|.
    {
        let path = out.join("max_beta_hist.png");
        let root = BitMapBackend::new(&path, (900, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let (lo, hi) = (percentile(&mb, 0.0), percentile(&mb, 100.0));
        let bins = 40usize;
        let w = ((hi - lo) / bins as f64).max(1e-9);
        let mut counts = vec![0u32; bins];
        for v in &mb {
            counts[(((v - lo) / w) as usize).min(bins - 1)] += 1;
        }
        let top = *counts.iter().max().unwrap_or(&1);
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("max |beta| over {} feasible cases", ok.len()),
                ("sans-serif", 22),
            )
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(lo..hi + w, 0u32..top + top / 10 + 1)?;
        chart
            .configure_mesh()
            .x_desc("max |beta| [deg]")
            .y_desc("cases")
            .label_style(("sans-serif", 14))
            .draw()?;
        chart.draw_series(counts.iter().enumerate().map(|(i, c)| {
            let x0 = lo + i as f64 * w;
            Rectangle::new(
                [(x0, 0), (x0 + w, *c)],
                RGBColor(0, 90, 181).mix(0.7).filled(),
            )
        }))?;
        root.present()?;
    }
    // beta(t) envelope: percentile bands over time.
    {
        let path = out.join("beta_envelope.png");
        let root = BitMapBackend::new(&path, (900, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let n_t = ok[0].beta_trace.len();
        let band = |p: f64| -> Vec<(f64, f64)> {
            (0..n_t)
                .map(|k| {
                    let col: Vec<f64> = ok
                        .iter()
                        .map(|r| r.beta_trace[k].to_degrees())
                        .filter(|v| v.is_finite())
                        .collect();
                    (k as f64 * 0.1, percentile(&col, p))
                })
                .collect()
        };
        let (p01, p50, p99, p25, p75) = (band(0.5), band(50.0), band(99.5), band(25.0), band(75.0));
        let ymin = p01.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        let ymax = p99.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "beta(t): median, 25-75 % and 0.5-99.5 % bands",
                ("sans-serif", 22),
            )
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..(n_t - 1) as f64 * 0.1, ymin - 0.2..ymax + 0.2)?;
        chart
            .configure_mesh()
            .x_desc("t [s]")
            .y_desc("beta [deg]")
            .label_style(("sans-serif", 14))
            .draw()?;
        let area = |lo: &[(f64, f64)], hi: &[(f64, f64)]| -> Vec<(f64, f64)> {
            lo.iter().copied().chain(hi.iter().rev().copied()).collect()
        };
        chart.draw_series(std::iter::once(Polygon::new(
            area(&p01, &p99),
            RGBColor(0, 90, 181).mix(0.18),
        )))?;
        chart.draw_series(std::iter::once(Polygon::new(
            area(&p25, &p75),
            RGBColor(0, 90, 181).mix(0.35),
        )))?;
        chart.draw_series(LineSeries::new(p50, RGBColor(0, 60, 140).stroke_width(2)))?;
        root.present()?;
    }
    // Scatter of max |beta| against the strongest driver.
    if let Some((name, rho)) = summary.drivers.first() {
        let q = cases[0]
            .values
            .iter()
            .position(|(n, _)| n == name)
            .unwrap_or(0);
        let pts: Vec<(f64, f64)> = results
            .iter()
            .zip(cases)
            .filter(|(r, _)| r.failure.is_none())
            .map(|(r, c)| (c.values[q].1, r.max_beta.to_degrees()))
            .collect();
        let xs: Vec<f64> = pts.iter().map(|p| p.0).collect();
        let (x0, x1) = (percentile(&xs, 0.0), percentile(&xs, 100.0));
        let (y0, y1) = (percentile(&mb, 0.0), percentile(&mb, 100.0));
        let path = out.join("max_beta_vs_driver.png");
        let root = BitMapBackend::new(&path, (900, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("max |beta| against {name} (Spearman {rho:+.2})"),
                ("sans-serif", 22),
            )
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1 + (x1 - x0).abs() * 1e-6 + 1e-12, y0..y1 + 1e-9)?;
        chart
            .configure_mesh()
            .x_desc(name.as_str())
            .y_desc("max |beta| [deg]")
            .label_style(("sans-serif", 14))
            .draw()?;
        chart.draw_series(
            pts.iter()
                .map(|p| Circle::new(*p, 2, RGBColor(220, 50, 32).mix(0.4).filled())),
        )?;
        root.present()?;
    }
    Ok(())
}
