//! The performance figures, as medians measured side by side in one run:
//!
//! 1. one internal solver step, ns, in each stage (powered, transition, coast);
//! 2. the whole example (25 s at Δt = 1 ms, T0 = 23 000 N) in-process, ms, and
//!    through the CLI as a whole process, ms;
//! 3. (and 6.) the FMU through a native importer: `benches/step.rs`;
//! 4. the FMU through fmpy: µs per step of a raw `FMU2Slave` loop, beside
//!    NullUnit (fmpy's floor), and `simulate_fmu` for the whole example;
//! 5. accuracy per cost: max error of β and V against a very fine reference,
//!    against wall time, for the paper's method and the naive explicit method
//!    (C_L^β at the table value and at 1/100 of it), with the cost per step
//!    across Δt = 8 … 0.125 ms (linear in t_f/Δt); plot in docs/perf/accuracy.png.
//!
//! Run with `cargo xtask bench` (packages the FMUs, then `cargo bench --bench
//! figures`). Timings are medians of repeated runs; this is a shared 2-core
//! machine, so compare figures of one run with each other, not across runs.

use rocket_guidance::guidance::{Guidance, SolverOptions, Trajectory, naive};
use rocket_guidance::model::{Factors, FlightModel};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn model(clb_scale: f64) -> Arc<FlightModel> {
    let factors = Factors {
        clb: clb_scale,
        ..Factors::default()
    };
    Arc::new(FlightModel::paper_example_with(23_000.0, factors).unwrap())
}

/// Figure 1: ns per internal step: `n` consecutive steps inside one stage from
/// `at`, timed together (the state is put back before each sample).
fn step_ns(m: &Arc<FlightModel>, at: f64, n: u32) -> f64 {
    let mut g = Guidance::new(m.clone(), SolverOptions::default()).unwrap();
    g.step_to(at, |_| {}).unwrap();
    let saved = g.clone();
    let samples = (0..31)
        .map(|_| {
            g = saved.clone();
            let t0 = Instant::now();
            g.step_to(at + f64::from(n) * 1e-3, |_| {}).unwrap();
            black_box(g.current().beta);
            t0.elapsed().as_nanos() as f64 / f64::from(n)
        })
        .collect();
    median(samples)
}

fn whole_run(m: &Arc<FlightModel>, dt: f64) -> (f64, Guidance) {
    let t0 = Instant::now();
    let mut g = Guidance::new(
        m.clone(),
        SolverOptions {
            dt,
            ..Default::default()
        },
    )
    .unwrap();
    g.step_to(25.0, |_| {}).unwrap();
    (t0.elapsed().as_secs_f64(), g)
}

fn cli_process_ms() -> Option<f64> {
    let bin = root().join("target/release/rocket-guidance");
    if !bin.exists() {
        return None;
    }
    let out = std::env::temp_dir().join("rg-bench.csv");
    let samples = (0..9)
        .map(|_| {
            let t0 = Instant::now();
            let st = std::process::Command::new(&bin)
                .args(["simulate", "--out"])
                .arg(&out)
                .status()
                .unwrap();
            assert!(st.success());
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    Some(median(samples))
}

fn errors(run: &Trajectory, reference: &Trajectory) -> (f64, f64) {
    let (mut eb, mut ev) = (0.0f64, 0.0f64);
    let mut j = 0;
    for s in &run.samples {
        while j < reference.samples.len() && reference.samples[j].t < s.t {
            j += 1;
        }
        let Some(r) = reference.samples.get(j) else {
            break;
        };
        if r.t == s.t {
            eb = eb.max((s.beta - r.beta).abs());
            ev = ev.max((s.v - r.v).abs());
        }
    }
    (eb, ev)
}

fn main() {
    // `cargo bench` passes --bench; figure numbers after `--` choose figures
    // (`cargo bench --bench figures -- 1 4`); none: all four.
    let chosen: Vec<u32> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let want = |n: u32| chosen.is_empty() || chosen.contains(&n);
    let m = model(1.0);
    if want(1) {
        figure_1(&m);
    }
    if want(2) {
        figure_2(&m);
    }
    if want(4) {
        figure_4();
    }
    if want(5) {
        figure_5(&m);
    }
}

fn figure_1(m: &Arc<FlightModel>) {
    println!("== 1. one internal step (median ns; Δt = 1 ms)");
    for (stage, at, n) in [
        ("powered", 0.3, 2000),
        ("transition", 2.65, 300),
        ("coast", 10.0, 2000),
    ] {
        println!("   {stage:<10} {:>7.0} ns", step_ns(m, at, n));
    }
}

fn figure_2(m: &Arc<FlightModel>) {
    println!("== 2. the whole example, 25 s at Δt = 1 ms (T0 = 23 000 N)");
    let runs: Vec<f64> = (0..15).map(|_| whole_run(m, 1e-3).0 * 1e3).collect();
    println!(
        "   in-process (solver from a loaded vehicle to the last point) {:>7.2} ms",
        median(runs)
    );
    match cli_process_ms() {
        Some(ms) => {
            println!("   CLI process (rocket-guidance simulate, CSV written)         {ms:>7.2} ms")
        }
        None => println!(
            "   CLI process: target/release/rocket-guidance not built (cargo build --release)"
        ),
    }
}

fn figure_4() {
    println!("== 4. the FMU through fmpy");
    let py = root().join("fmu-test/.venv/bin/python");
    if py.exists() {
        let out = std::process::Command::new(&py)
            .arg(root().join("fmu-test/bench_fmpy.py"))
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        let field = |k: &str| -> f64 {
            text.split(&format!("\"{k}\": "))
                .nth(1)
                .and_then(|r| r.split([',', '}']).next())
                .and_then(|v| v.trim().parse().ok())
                .unwrap_or(f64::NAN)
        };
        let (rg, nu, sim) = (
            field("guidance_us_per_step"),
            field("null_us_per_step"),
            field("simulate_fmu_s"),
        );
        println!(
            "   raw FMU2Slave loop, RocketGuidance {rg:>6.2} µs/step; NullUnit (fmpy's floor) {nu:>6.2} µs/step; ratio {:.3}",
            rg / nu
        );
        // Our share of a step, after fmpy's own work (cold caches) and right
        // after another doStep (warm): from the loop with two half steps.
        let (rg2, nu2) = (
            field("guidance_split_us_per_step"),
            field("null_split_us_per_step"),
        );
        let first = (rg - nu) * 1e3;
        let second = ((rg2 - nu2) - (rg - nu)) * 1e3;
        println!(
            "   RocketGuidance's share of a step beyond NullUnit: {first:.0} ns after fmpy's own work, {second:.0} ns right after another doStep"
        );
        println!("   simulate_fmu, the whole example   {:>6.0} ms", sim * 1e3);
    } else {
        println!(
            "   fmu-test/.venv missing: run scripts/test-all.sh (or fmu-test/setup-venv.sh) first"
        );
    }
}

fn figure_5(m: &Arc<FlightModel>) {
    println!(
        "== 5. accuracy per cost (T0 = 23 000 N, 25 s; errors against the paper's method at Δt = 1/64 ms)"
    );
    let mut rows = Vec::new();
    let ref_tr = {
        let mut g = Guidance::new(
            m.clone(),
            SolverOptions {
                dt: 1e-3 / 64.0,
                ..Default::default()
            },
        )
        .unwrap();
        g.run(25.0)
    };
    println!(
        "   {:<22} {:>8} {:>10} {:>11} {:>11} {:>9}",
        "method", "dt [ms]", "time [ms]", "max|dβ| rad", "max|dV| m/s", "ns/step"
    );
    for (label, scale, naive_method) in [
        ("paper, CLb x1", 1.0, false),
        ("naive RK4, CLb x1", 1.0, true),
        ("paper, CLb x0.01", 0.01, false),
        ("naive RK4, CLb x0.01", 0.01, true),
    ] {
        let mm = model(scale);
        let reference = if scale == 1.0 {
            ref_tr.clone()
        } else {
            Guidance::new(
                mm.clone(),
                SolverOptions {
                    dt: 1e-3 / 64.0,
                    ..Default::default()
                },
            )
            .unwrap()
            .run(25.0)
        };
        for k in 0..7 {
            let dt = 8e-3 / f64::from(1u32 << k);
            let opts = SolverOptions {
                dt,
                ..Default::default()
            };
            let mut tr = None;
            let times: Vec<f64> = (0..5)
                .map(|_| {
                    let t0 = Instant::now();
                    let r = if naive_method {
                        naive::run(&mm, &opts, 25.0)
                    } else {
                        Guidance::new(mm.clone(), opts).unwrap().run(25.0)
                    };
                    let el = t0.elapsed().as_secs_f64() * 1e3;
                    tr = Some(r);
                    el
                })
                .collect();
            let tr = tr.unwrap();
            let t = median(times);
            let steps = tr.samples.len() as f64 - 1.0;
            if let Some(e) = &tr.error {
                println!(
                    "   {label:<22} {:>8.4} {t:>10.3} {:>11} {:>11} {:>9.0}",
                    dt * 1e3,
                    "fails",
                    format!("t={:.3}", e.time().unwrap_or(f64::NAN)),
                    t * 1e6 / steps.max(1.0)
                );
                continue;
            }
            let (eb, ev) = errors(&tr, &reference);
            println!(
                "   {label:<22} {:>8.4} {t:>10.3} {eb:>11.2e} {ev:>11.2e} {:>9.0}",
                dt * 1e3,
                t * 1e6 / steps
            );
            rows.push((label, t, eb, ev));
        }
    }
    plot(&rows, &root().join("docs/perf/accuracy.png"));
    println!("   plot: docs/perf/accuracy.png");
}

fn plot(rows: &[(&str, f64, f64, f64)], path: &Path) {
    use plotters::prelude::*;
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let _ = plotters::style::register_font(
        "sans-serif",
        FontStyle::Normal,
        include_bytes!("../assets/fonts/DejaVuSans.ttf"),
    );
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).unwrap();
    let (tmin, tmax) = rows
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), r| (a.min(r.1), b.max(r.1)));
    let (emin, emax) = rows.iter().fold((f64::MAX, 0.0f64), |(a, b), r| {
        (a.min(r.2.max(1e-16)), b.max(r.2))
    });
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Accuracy per cost: max |Δβ| against wall time (25 s, T0 = 23 kN)",
            ("sans-serif", 20),
        )
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (tmin * 0.7..tmax * 1.4).log_scale(),
            (emin * 0.5..emax * 2.0).log_scale(),
        )
        .unwrap();
    chart
        .configure_mesh()
        .x_desc("wall time per run [ms]")
        .y_desc("max |Δβ| [rad]")
        .label_style(("sans-serif", 14))
        .draw()
        .unwrap();
    let colors = [
        RGBColor(0, 90, 181),
        RGBColor(220, 50, 32),
        RGBColor(0, 140, 70),
        RGBColor(150, 80, 0),
    ];
    let labels: Vec<&str> = rows.iter().map(|r| r.0).fold(Vec::new(), |mut v, l| {
        if !v.contains(&l) {
            v.push(l);
        }
        v
    });
    for (i, l) in labels.iter().enumerate() {
        let c = colors[i % 4];
        let pts: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.0 == *l)
            .map(|r| (r.1, r.2.max(1e-16)))
            .collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
            .unwrap()
            .label(*l)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart
            .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, c.filled())))
            .unwrap();
    }
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.9))
        .label_font(("sans-serif", 14))
        .draw()
        .unwrap();
    root.present().unwrap();
}
