//! The FMU's step as an importer runs it, through `dlopen` (`fmi2-import`):
//!
//! 3. **cost**: ns per `fmi2DoStep` + `fmi2GetReal` of three outputs at
//!    H = 1 ms over the 25-s example, for RocketGuidance today, the unit of
//!    the commit before `beta_hold` existed (built by `cargo xtask bench` in
//!    `target/bench-base`), and NullUnit (a unit on the same layer that does
//!    no work), loops interleaved; and RocketGuidance reading `beta_hold`
//!    instead of `beta`, and with `lineFeedback = on` (the loop's inputs set
//!    every step). The importer's time is `t = k·H`, as a C loop computes it.
//! 6. **latency**: every `fmi2DoStep` of 40 flights timed alone (25 s at
//!    1 ms, reading α, β, V; and at 10 ms with the measured state and the
//!    loop on, as a closed loop calls it), with a state saved and restored
//!    at 12.5 s: p50, p99, p99.9, p99.99 and the maximum of all steps, the
//!    same of each step's median over the flights (what the step costs
//!    without the machine's noise), the named steps (the first, the
//!    tail-off's, the burn-out's, the one after the restore), the slowest
//!    steps by their median, and the timer's own cost; histogram in
//!    `docs/perf/latency.png`.
//!
//! `cargo bench --bench step -- 3` or `-- 6` runs one figure. This machine is
//! shared: compare the figures of one run with each other (the ratios).

use fmi_export::fmi2::types::fmi2Status::fmi2OK;
use fmi2_import::{Fmu, Instance};
use plotters::prelude::*;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// The commit before `beta_hold` (71c5d9c's parent): the unit of one solver
/// pass a step, the cost target's reference.
pub const BASE: &str = "6f95302";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn guid_of(xml: &Path) -> Option<String> {
    let s = std::fs::read_to_string(xml).ok()?;
    let i = s.find("guid=\"")? + 6;
    Some(s[i..].split('"').next()?.to_string())
}

/// A unit to load: its library, GUID and the value references it reads.
struct Unit {
    name: &'static str,
    fmu: Arc<Fmu>,
    guid: String,
}

fn load(name: &'static str, so: PathBuf, xml: PathBuf) -> Option<Unit> {
    let guid = guid_of(&xml)?;
    let fmu = Fmu::load(&so).ok()?;
    Some(Unit { name, fmu, guid })
}

/// The bundled tables as an unpacked FMU's resources.
fn resources() -> PathBuf {
    let res = std::env::temp_dir().join(format!("rg-step-bench-{}", std::process::id()));
    std::fs::create_dir_all(&res).unwrap();
    std::fs::write(
        res.join("aero.csv"),
        rocket_guidance::model::EXAMPLE_AERO_CSV,
    )
    .unwrap();
    std::fs::write(
        res.join("mass.csv"),
        rocket_guidance::model::EXAMPLE_MASS_CSV,
    )
    .unwrap();
    res
}

/// What a loop sets before initialization (Integer value references and
/// values) and what it reads.
#[derive(Clone, Copy)]
struct Setup<'a> {
    integers: &'a [(u32, i32)],
    reads: &'a [u32],
}

fn instance(u: &Unit, res: &Path, s: Setup) -> Instance {
    let i = u
        .fmu
        .instantiate("bench", &u.guid, Some(&fmi2_import::file_uri(res)), false)
        .unwrap();
    for (vr, v) in s.integers {
        assert_eq!(i.set_integer(&[*vr], &[*v]), fmi2OK, "{}", u.name);
    }
    assert_eq!(i.initialize(0.0, None), fmi2OK, "{}", u.name);
    i
}

/// ns per doStep + getReal over the 25-s flight at 1 ms.
fn loop_ns(u: &Unit, res: &Path, s: Setup) -> f64 {
    let i = instance(u, res, s);
    let a = i.api();
    let mut out = vec![0.0; s.reads.len()];
    let n = 25_000;
    let t0 = Instant::now();
    for k in 0..n {
        // SAFETY: a live instance, arrays of the right length.
        unsafe {
            (a.fmi2DoStep)(i.c, k as f64 * 1e-3, 1e-3, 1);
            (a.fmi2GetReal)(i.c, s.reads.as_ptr(), s.reads.len(), out.as_mut_ptr());
        }
        black_box(&out);
    }
    t0.elapsed().as_nanos() as f64 / n as f64
}

/// ns per step of the loop as a closed loop runs it: the inputs x_in, V_in,
/// deviation_in (1 mm), gamma_in set from the unit's own outputs, doStep,
/// the outputs read.
fn closed_loop_ns(u: &Unit, res: &Path, s: Setup, h: f64) -> f64 {
    use rocket_guidance_fmu::vr;
    let i = instance(u, res, s);
    let a = i.api();
    let reads = [vr::X, vr::V, vr::BETA_HOLD, vr::GAMMA];
    let inputs = [vr::X_IN, vr::V_IN, vr::DEVIATION_IN, vr::GAMMA_IN];
    let mut out = [0.0; 4];
    let n = (25.0 / h) as usize;
    let t0 = Instant::now();
    for k in 0..n {
        // SAFETY: a live instance, arrays of the right length.
        unsafe {
            (a.fmi2GetReal)(i.c, reads.as_ptr(), 4, out.as_mut_ptr());
            let set = [out[0], out[1], 1e-3, out[3]];
            (a.fmi2SetReal)(i.c, inputs.as_ptr(), 4, set.as_ptr());
            (a.fmi2DoStep)(i.c, k as f64 * h, h, 1);
        }
    }
    t0.elapsed().as_nanos() as f64 / n as f64
}

fn main() {
    let chosen: Vec<u32> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let want = |n: u32| chosen.is_empty() || chosen.contains(&n);
    let rel = root().join("target/release");
    let md = root().join("modelDescription");
    let Some(rg) = load(
        "RocketGuidance",
        rel.join("librocket_guidance_fmu.so"),
        md.join("RocketGuidance.xml"),
    ) else {
        println!("cdylibs not built: run `cargo xtask bench` (or `cargo xtask fmu`) first");
        return;
    };
    let res = resources();
    if want(3) {
        figure_3(&rg, &res);
    }
    if want(6) {
        figure_6(&rg, &res);
    }
    std::fs::remove_dir_all(&res).ok();
}

fn figure_3(rg: &Unit, res: &Path) {
    use rocket_guidance_fmu::vr;
    println!("== 3. the step through a native importer (dlopen), H = 1 ms, t = k·H, 25 s");
    let rel = root().join("target/release");
    let md = root().join("modelDescription");
    let null = load(
        "NullUnit",
        rel.join("libnull_fmu.so"),
        md.join("NullUnit.xml"),
    )
    .expect("NullUnit built with the unit");
    let base_tree = root().join("target/bench-base");
    let base = load(
        "before beta_hold",
        base_tree.join("target/release/librocket_guidance_fmu.so"),
        base_tree.join("modelDescription/RocketGuidance.xml"),
    );
    let three = [vr::ALPHA, vr::BETA, vr::V];
    let plain = Setup {
        integers: &[],
        reads: &three,
    };
    let hold = Setup {
        integers: &[],
        reads: &[vr::ALPHA, vr::BETA_HOLD, vr::V],
    };
    let looped = Setup {
        integers: &[(vr::LINE_FEEDBACK, 2)],
        reads: &three,
    };
    let measured = Setup {
        integers: &[(vr::STATE_SOURCE, 2)],
        reads: &three,
    };
    let both = Setup {
        integers: &[(vr::STATE_SOURCE, 2), (vr::LINE_FEEDBACK, 2)],
        reads: &three,
    };
    let null_setup = Setup {
        integers: &[],
        reads: &[2, 2, 2],
    };
    // Seven rounds, every loop once a round, in the same order.
    let mut rows: Vec<(&str, Vec<f64>)> = [
        "RocketGuidance, alpha beta V",
        "before beta_hold, alpha beta V",
        "NullUnit",
        "RocketGuidance, alpha beta_hold V",
        "RocketGuidance, lineFeedback on (deviation_in 0)",
        "closed loop at 1 ms, measured, loop off",
        "closed loop at 1 ms, measured, loop on",
    ]
    .into_iter()
    .map(|n| (n, Vec::new()))
    .collect();
    for _ in 0..7 {
        rows[0].1.push(loop_ns(rg, res, plain));
        if let Some(b) = &base {
            rows[1].1.push(loop_ns(b, res, plain));
        }
        rows[2].1.push(loop_ns(&null, res, null_setup));
        rows[3].1.push(loop_ns(rg, res, hold));
        rows[4].1.push(loop_ns(rg, res, looped));
        rows[5].1.push(closed_loop_ns(rg, res, measured, 1e-3));
        rows[6].1.push(closed_loop_ns(rg, res, both, 1e-3));
    }
    let med: Vec<f64> = rows
        .iter()
        .map(|(_, v)| {
            if v.is_empty() {
                f64::NAN
            } else {
                median(v.clone())
            }
        })
        .collect();
    for ((name, _), m) in rows.iter().zip(&med) {
        println!("   {name:<52} {m:>7.0} ns");
    }
    if base.is_none() {
        println!(
            "   (before beta_hold: not built; `cargo xtask bench` builds {BASE} in target/bench-base)"
        );
    }
    println!(
        "   ratios: to before beta_hold {:.3} (target <= 1.1); to NullUnit {:.1} (<= 60); beta_hold read / beta {:.3} (<= 1.05); loop on / off {:.3} (<= 1.3); closed loop on / off {:.3}",
        med[0] / med[1],
        med[0] / med[2],
        med[3] / med[0],
        med[4] / med[0],
        med[6] / med[5]
    );
}

/// One flight's steps, timed one by one (ns), and the index of the step
/// after the state restore.
fn timed_flight(i: &Instance, h: f64, closed: bool, reads: &[u32]) -> (Vec<f64>, usize) {
    use rocket_guidance_fmu::vr;
    let a = i.api();
    let n = (25.0 / h).round() as usize;
    let restore_at = n / 2;
    let inputs = [vr::X_IN, vr::V_IN, vr::DEVIATION_IN, vr::GAMMA_IN];
    let loop_reads = [vr::X, vr::V, vr::BETA_HOLD, vr::GAMMA];
    let mut out = [0.0; 4];
    let mut times = Vec::with_capacity(n + 1);
    let mut k = 0;
    let mut restored = false;
    let mut after_restore = 0;
    while k < n {
        if closed {
            // SAFETY: a live instance, arrays of the right length.
            unsafe {
                (a.fmi2GetReal)(i.c, loop_reads.as_ptr(), 4, out.as_mut_ptr());
                let set = [out[0], out[1], 1e-3, out[3]];
                (a.fmi2SetReal)(i.c, inputs.as_ptr(), 4, set.as_ptr());
            }
        }
        let saved = (k == restore_at && !restored).then(|| i.get_state().unwrap());
        let t0 = Instant::now();
        // SAFETY: a live instance, arrays of the right length.
        unsafe {
            (a.fmi2DoStep)(i.c, k as f64 * h, h, 1);
            (a.fmi2GetReal)(i.c, reads.as_ptr(), reads.len(), out.as_mut_ptr());
        }
        let dt = t0.elapsed().as_nanos() as f64;
        black_box(&out);
        if let Some(s) = saved {
            // Back to the saved point: the next step is the one after the
            // restore (this one's time is not kept).
            assert_eq!(i.set_state(&s), fmi2OK);
            i.free_state(s);
            restored = true;
            after_restore = k;
            continue;
        }
        times.push(dt);
        k += 1;
    }
    (times, after_restore)
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    let i = ((p / 100.0) * (sorted.len() - 1) as f64).round() as usize;
    sorted[i]
}

fn summary(label: &str, v: &[f64]) -> [f64; 5] {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let q = [
        percentile(&s, 50.0),
        percentile(&s, 99.0),
        percentile(&s, 99.9),
        percentile(&s, 99.99),
        s[s.len() - 1],
    ];
    println!(
        "   {label:<46} {:>7.0} {:>7.0} {:>7.0} {:>8.0} {:>8.0}   p99.99/p50 {:.2}",
        q[0],
        q[1],
        q[2],
        q[3],
        q[4],
        q[3] / q[0]
    );
    q
}

fn figure_6(rg: &Unit, res: &Path) {
    use rocket_guidance_fmu::vr;
    println!(
        "== 6. latency of fmi2DoStep + fmi2GetReal, 40 flights of 25 s, every step timed (ns)"
    );
    // The timer's own cost: two clock reads around nothing.
    let mut empty: Vec<f64> = (0..100_000)
        .map(|_| {
            let t0 = Instant::now();
            t0.elapsed().as_nanos() as f64
        })
        .collect();
    empty.sort_by(f64::total_cmp);
    println!(
        "   the timer alone: p50 {:.0}, p99.99 {:.0} ns",
        percentile(&empty, 50.0),
        percentile(&empty, 99.99)
    );
    println!(
        "   {:<46} {:>7} {:>7} {:>7} {:>8} {:>8}",
        "", "p50", "p99", "p99.9", "p99.99", "max"
    );
    let model = rocket_guidance::model::FlightModel::paper_example(23_000.0).unwrap();
    let &[tail_off, burn_out] = model.vehicle.breakpoints() else {
        unreachable!("the example law has two breakpoints")
    };
    let three = [vr::ALPHA, vr::BETA, vr::V];
    let mut histograms = Vec::new();
    for (label, h, integers, closed) in [
        ("1 ms, alpha beta V", 1e-3, &[][..], false),
        (
            "10 ms, closed loop (measured, loop on)",
            1e-2,
            &[(vr::STATE_SOURCE, 2), (vr::LINE_FEEDBACK, 2)][..],
            true,
        ),
    ] {
        let setup = Setup {
            integers,
            reads: &three,
        };
        let mut flights = Vec::new();
        let mut after = 0;
        for _ in 0..40 {
            let i = instance(rg, res, setup);
            let (t, a) = timed_flight(&i, h, closed, &three);
            flights.push(t);
            after = a;
        }
        let n = flights[0].len();
        let all: Vec<f64> = flights.iter().flatten().copied().collect();
        summary(&format!("{label}: all {} steps", all.len()), &all);
        let per_step: Vec<f64> = (0..n)
            .map(|k| median(flights.iter().map(|f| f[k]).collect()))
            .collect();
        let q = summary("   each step's median over the 40 flights", &per_step);
        // The step that starts at t (from k·h to (k+1)·h, k·h = t to
        // rounding): the first one past a breakpoint.
        let step_of = |t: f64| ((t / h + 1e-6).floor() as usize).min(n - 1);
        let named = [
            ("the first step", 0),
            ("the tail-off's start", step_of(tail_off)),
            ("the burn-out", step_of(burn_out)),
            ("the step after the state restore", after),
        ];
        let rank = |v: f64| per_step.iter().filter(|x| **x < v).count() as f64 / n as f64 * 100.0;
        for (what, k) in named {
            println!(
                "     {what:<34} (t = {:>6.3} s) median {:>7.0} ns = {:.2}x p50, above {:.2} % of the steps",
                k as f64 * h,
                per_step[k],
                per_step[k] / q[0],
                rank(per_step[k])
            );
        }
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|a, b| per_step[*b].total_cmp(&per_step[*a]));
        let what = events(&model, h, n);
        println!("     slowest steps by median, and what happens in them:");
        for k in &order[..8] {
            println!(
                "       {:>6.3} s {:>6.0} ns = {:.2}x p50  {}",
                *k as f64 * h,
                per_step[*k],
                per_step[*k] / q[0],
                what[*k]
            );
        }
        histograms.push((label, all));
    }
    let path = root().join("docs/perf/latency.png");
    plot(&histograms, &path);
    println!("   histogram: {}", path.display());
}

/// What happens in each step of the example flown at `h` by the library's
/// solver in-process (the feed-forward flight: the closed loop's differs by
/// millimetres): the startup of the backward differences (eq. 16, steps 1
/// and 2), the fixed point's iterations when more than one, the breakpoints
/// of the thrust and the mass table's knots stepped from, the Mach-table
/// knots crossed (the interval search's hint moves) and the atmosphere's
/// 1-km density bands crossed.
fn events(model: &rocket_guidance::model::FlightModel, h: f64, n: usize) -> Vec<String> {
    use rocket_guidance::guidance::{Guidance, SolverOptions};
    let knots: Vec<f64> = rocket_guidance::model::EXAMPLE_AERO_CSV
        .lines()
        .filter_map(|l| l.split(',').next()?.trim().parse().ok())
        .collect();
    let mass_knots: Vec<f64> = rocket_guidance::model::EXAMPLE_MASS_CSV
        .lines()
        .filter_map(|l| l.split(',').next()?.trim().parse().ok())
        .collect();
    let &[tail_off, burn_out] = model.vehicle.breakpoints() else {
        unreachable!("the example law has two breakpoints")
    };
    let mut g = Guidance::new(Arc::new(model.clone()), SolverOptions::default()).unwrap();
    (0..n)
        .map(|k| {
            let before = *g.current();
            let mut internal = 0;
            let mut iterations = 0;
            let _ = g.step_to((k + 1) as f64 * h, |s| {
                internal += 1;
                iterations += s.iterations;
            });
            let after = g.current();
            let mut e = Vec::new();
            if k < 2 {
                e.push("the differences' startup".to_string());
            }
            if iterations > internal {
                e.push(format!(
                    "{iterations} fixed-point iterations in {internal} steps"
                ));
            }
            // A step that starts on a time (or passes it) looks up past it.
            let from = |t: f64| before.t <= t && t < after.t;
            for (name, t) in [("tail-off", tail_off), ("burn-out", burn_out)] {
                if from(t) {
                    e.push(format!("the {name} at {t} s"));
                }
            }
            for t in mass_knots.iter().filter(|t| from(**t)) {
                e.push(format!("mass-table knot {t} s"));
            }
            for m in knots
                .iter()
                .filter(|m| (before.mach - **m).signum() != (after.mach - **m).signum())
            {
                e.push(format!("Mach knot {m}"));
            }
            if (before.h / 1000.0).floor() != (after.h / 1000.0).floor() {
                e.push(format!("density band {} km", (after.h / 1000.0).floor()));
            }
            if e.is_empty() {
                "-".to_string()
            } else {
                e.join(", ")
            }
        })
        .collect()
}

/// The histograms of the step times (log count against ns), one panel per
/// flight kind.
fn plot(series: &[(&str, Vec<f64>)], path: &Path) {
    let _ = plotters::style::register_font(
        "sans-serif",
        FontStyle::Normal,
        include_bytes!("../assets/fonts/DejaVuSans.ttf"),
    );
    let area = BitMapBackend::new(path, (900, 360 * series.len() as u32)).into_drawing_area();
    area.fill(&WHITE).unwrap();
    let panels = area.split_evenly((series.len(), 1));
    for ((label, v), panel) in series.iter().zip(&panels) {
        let mut s = v.clone();
        s.sort_by(f64::total_cmp);
        let hi = percentile(&s, 99.99) * 1.5;
        let bins = 120;
        let w = hi / bins as f64;
        let mut counts = vec![0u64; bins];
        for x in &s {
            let b = ((x / w) as usize).min(bins - 1);
            counts[b] += 1;
        }
        let top = *counts.iter().max().unwrap() as f64;
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{label}: {} steps (last bin: all above)", s.len()),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..hi, (0.5..top * 2.0).log_scale())
            .unwrap();
        chart
            .configure_mesh()
            .x_desc("fmi2DoStep + fmi2GetReal, ns")
            .y_desc("steps")
            .draw()
            .unwrap();
        chart
            .draw_series(
                counts
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| **c > 0)
                    .map(|(b, c)| {
                        Rectangle::new(
                            [(b as f64 * w, 0.5), ((b + 1) as f64 * w, *c as f64)],
                            BLUE.mix(0.6).filled(),
                        )
                    }),
            )
            .unwrap();
        for (p, color) in [(50.0, &BLACK), (99.99, &RED)] {
            let x = percentile(&s, p);
            chart
                .draw_series(LineSeries::new([(x, 0.5), (x, top * 2.0)], color))
                .unwrap()
                .label(format!("p{p}: {x:.0} ns"))
                .legend(move |(a, b)| PathElement::new([(a, b), (a + 20, b)], color));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE)
            .border_style(BLACK)
            .draw()
            .unwrap();
    }
    area.present().unwrap();
}
