//! The law on a curved path (docs/equations.md, "The law on a curved path"):
//! convergence order, the C_L^β → 0 robustness, the straight line as a
//! special case to the bit, and closed forms on a circular arc.

mod common;

use common::{THRUSTS, curved_model, errors, example_model, run, run_to_rounding};
use rocket_guidance::GuidanceError;
use rocket_guidance::guidance::{Guidance, SolverOptions, halving::compare, naive};
use rocket_guidance::model::{FlightModel, example_tables};
use rocket_guidance::params::Parameters;
use rocket_guidance::path::Path;
use rocket_guidance::tables::{PathTable, parse_path};
use std::sync::Arc;

/// A path table of the rows (s, θ).
fn table(rows: impl IntoIterator<Item = (f64, f64)>) -> PathTable {
    PathTable {
        source: "test path".into(),
        rows: rows.into_iter().map(|(s, t)| [s, t]).collect(),
    }
}

/// The example's parameters on `path`.
fn model_on(p: Parameters, path: Path) -> Arc<FlightModel> {
    let (aero, mass) = example_tables();
    Arc::new(p.build_on(&aero, &mass, path).unwrap())
}

/// Second order in α, β and V on the curved path, as on the line
/// (tests/convergence.rs): Δt 2 → 1 → 0.5 ms against Δt = 0.5 ms / 32.
/// The iteration is taken to rounding: on the pitch-over α moves more per
/// step than on the line, and the default tolerance (1e-12 rad a step)
/// leaves a floor of about 1e-8 m/s in V at 0.5 ms, below the
/// discretization error the forward simulation sees but above the change
/// that this test measures.
#[test]
fn second_order_on_the_curved_path() {
    for thrust in THRUSTS {
        let model = curved_model(thrust, 1.0);
        let reference = run_to_rounding(&model, 0.5e-3 / 32.0, 25.0);
        let dts = [2e-3, 1e-3, 0.5e-3];
        let errs: Vec<[f64; 3]> = dts
            .iter()
            .map(|&dt| errors(&run_to_rounding(&model, dt, 25.0), &reference))
            .collect();
        for (k, pair) in errs.windows(2).enumerate() {
            let order: Vec<f64> = (0..3).map(|i| (pair[0][i] / pair[1][i]).log2()).collect();
            println!(
                "curved, T0 = {thrust:>6} N, dt {} -> {} ms: errors alpha {:.3e} rad, beta {:.3e} rad, V {:.3e} m/s; orders {:.3} {:.3} {:.3}",
                dts[k] * 1e3,
                dts[k + 1] * 1e3,
                pair[1][0],
                pair[1][1],
                pair[1][2],
                order[0],
                order[1],
                order[2]
            );
            let lo = if k == 0 { 1.85 } else { 1.93 };
            for (name, o) in ["alpha", "beta", "V"].iter().zip(&order) {
                assert!((lo..2.1).contains(o), "{name} order {o} for T0 = {thrust}");
            }
        }
    }
}

/// The paper's claim on the curved path: α and V converge whatever C_L^β,
/// down to 0 (the table of docs/verification.md, repeated on the curve).
#[test]
fn the_clb_table_on_the_curved_path() {
    for scale in [1.0, 0.1, 0.01, 0.001, 0.0] {
        let model = curved_model(23_000.0, scale);
        let coarse = run(&model, 1e-3, 25.0);
        let fine = run(&model, 0.5e-3, 25.0);
        assert!(
            coarse.error.is_none() && fine.error.is_none(),
            "{scale}: {:?} {:?}",
            coarse.error,
            fine.error
        );
        let [da, db, dv] = compare(&coarse, &fine);
        println!(
            "curved, C_L^beta x {scale}: relative change alpha {da:.2e}, beta {db:.2e}, V {dv:.2e}"
        );
        assert!(da < 1e-4, "alpha changes by {da} at scale {scale}");
        assert!(dv < 1e-9, "V changes by {dv} at scale {scale}");
    }
    // At C_L^β = 0 α converges at second order on the curve too.
    let model = curved_model(23_000.0, 0.0);
    let runs: Vec<_> = [2e-3, 1e-3, 0.5e-3]
        .iter()
        .map(|&dt| run_to_rounding(&model, dt, 25.0))
        .collect();
    let c: Vec<[f64; 3]> = runs.windows(2).map(|w| compare(&w[0], &w[1])).collect();
    let order = (c[0][0] / c[1][0]).log2();
    println!("curved, C_L^beta = 0: alpha order {order:.3}");
    assert!((1.8..2.2).contains(&order), "alpha order {order}");
}

/// A different formulation: the naive explicit RK4 on (13.c'), α̈ solved
/// from (12'), agrees with the paper's method on the curve at a small step
/// (where RK4 is stable): an independent check of (19') and of the body
/// rates in β.
#[test]
fn the_naive_formulation_agrees_on_the_curved_path() {
    let model = curved_model(50_000.0, 1.0);
    let opts = SolverOptions {
        dt: 0.25e-3,
        ..Default::default()
    };
    let paper = run_to_rounding(&model, 0.25e-3, 25.0);
    let other = naive::run(&model, &opts, 25.0);
    assert!(other.error.is_none(), "{:?}", other.error);
    let [da, db, dv] = errors(&other, &paper);
    println!(
        "naive vs paper on the curve at 0.25 ms: alpha {da:.2e} rad, beta {db:.2e} rad, V {dv:.2e} m/s"
    );
    // Both are within their discretization errors (2nd order for the
    // paper's method: ~1e-7 rad in α at 0.25 ms) of the same solution.
    assert!(da < 5e-7 && db < 5e-6 && dv < 1e-6, "{da} {db} {dv}");
    // And the check can fail: without the centripetal term the two differ.
    let line = example_model(50_000.0, 1.0);
    let [da, _, _] = errors(&run(&line, 0.25e-3, 25.0), &paper);
    assert!(da > 1e-3, "line vs curve differ by only {da} rad");
}

/// A table of one constant angle is the straight line: the same numbers, to
/// the bit, as the line at that angle.
#[test]
fn a_constant_angle_path_is_the_line_to_the_bit() {
    for theta in [15f64.to_radians(), -0.3, 0.0] {
        let t = table((0..6).map(|i| (1000.0 * i as f64, theta)));
        let path = Path::from_table(&t).unwrap();
        assert!(path.is_line());
        let mut p = Parameters::paper_example(50_000.0);
        p.launch.theta = theta;
        let on_path = model_on(p, path);
        let line = model_on(p, Path::line(theta));
        let a = run(&on_path, 1e-3, 25.0);
        let b = run(&line, 1e-3, 25.0);
        assert_eq!(a.samples, b.samples, "theta = {theta}");
    }
    // The path's angle is the table's, not the parameter theta's.
    let t = table((0..6).map(|i| (1000.0 * i as f64, 0.3)));
    let on_path = model_on(
        Parameters::paper_example(50_000.0),
        Path::from_table(&t).unwrap(),
    );
    let a = run(&on_path, 1e-3, 1.0);
    assert!(a.samples.iter().all(|s| s.gamma == 0.3 && s.kappa == 0.0));
}

/// A circular arc: θ = θ0 + κ s over 20 km (the spline reproduces the linear
/// θ to rounding away from the last rows, where it flattens onto the
/// straight end). With C_L^β = 0 the incidence at every point is the closed
/// form of the force balance, `T sin α + qd α C_L^α = m (g cos γ + κ V²)`,
/// solved here by bisection from the look-ups.
#[test]
fn on_a_circular_arc_alpha_is_the_force_balance_when_clb_is_zero() {
    for kappa in [2e-5, -2e-5] {
        let theta0 = 20f64.to_radians();
        let t = table((0..=80).map(|i| (250.0 * i as f64, theta0 + kappa * 250.0 * i as f64)));
        let path = Path::from_table(&t).unwrap();
        let mut p = Parameters::paper_example(50_000.0);
        p.factors.clb = 0.0;
        let model = model_on(p, path);
        let tr = run_to_rounding(&model, 1e-3, 12.0);
        assert!(tr.error.is_none(), "{:?}", tr.error);
        let mut worst = 0.0f64;
        for s in tr.samples.iter().filter(|s| s.x < 15_000.0) {
            assert!(
                (s.kappa - kappa).abs() < 1e-12,
                "kappa {} at x = {}",
                s.kappa,
                s.x
            );
            let k = model.conditions(s.t, s.x, s.v, s.stage).unwrap();
            let (m, g, qd, thrust) = (k.veh.mass, model.g, k.qd, k.veh.thrust);
            let rhs = m * (g * s.gamma.cos() + kappa * s.v * s.v);
            let residual = |a: f64| thrust * a.sin() + qd * a * k.aero.cla - rhs;
            let (mut lo, mut hi) = (-0.2, 0.2);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if residual(mid) > 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            worst = worst.max((s.alpha - 0.5 * (lo + hi)).abs());
        }
        println!("arc kappa = {kappa}: max |alpha - closed form| = {worst:.2e} rad");
        assert!(worst < 1e-12, "{worst}");
    }
}

/// The start of a circular arc at a steady incidence (α̇ = α̈ = 0, so the
/// body's q0 = κ V0 and ε0 = κ V̇0), C_L^β ≠ 0: α0 and β0 solve the force
/// balance across V (1.b') and the moment balance (1.c') written from the
/// forces and moments (not from (19')), by Newton's method here.
#[test]
fn at_the_start_of_an_arc_alpha_and_beta_are_the_steady_balance() {
    for kappa in [3e-5, -3e-5] {
        let theta0 = 20f64.to_radians();
        let t = table((0..=80).map(|i| (250.0 * i as f64, theta0 + kappa * 250.0 * i as f64)));
        let mut p = Parameters::paper_example(50_000.0);
        let model0 = model_on(p, Path::from_table(&t).unwrap());
        let k = model0
            .conditions(0.0, 0.0, p.launch.v0, model0.vehicle.stage_at(0.0))
            .unwrap();
        let (c, m, g, v, qd) = (k.aero, k.veh.mass, model0.g, k.v, k.qd);
        let (l, thrust, j, xi) = (
            model0.vehicle.params().ref_length,
            k.veh.thrust,
            k.veh.j,
            k.veh.xi,
        );
        let v_dot = |a: f64| (thrust * a.cos() - qd * k.cd(a)) / m - g * theta0.sin();
        // The two balances, in N and N m.
        let balance = |a: f64, b: f64| {
            let lift = qd * (a * c.cla + b * c.clb);
            let drag = qd * k.cd(a);
            let q = kappa * v;
            let moment = qd * l * (a * c.cma + b * c.cmb + q * l / (2.0 * v) * c.cmq)
                - xi * (lift * a.cos() + drag * a.sin());
            [
                thrust * a.sin() + lift - m * (g * theta0.cos() + kappa * v * v),
                moment - j * kappa * v_dot(a),
            ]
        };
        let (mut a, mut b) = (0.0, 0.0);
        for _ in 0..50 {
            let f = balance(a, b);
            let h = 1e-7;
            let fa = balance(a + h, b);
            let fb = balance(a, b + h);
            let jac = [
                [(fa[0] - f[0]) / h, (fb[0] - f[0]) / h],
                [(fa[1] - f[1]) / h, (fb[1] - f[1]) / h],
            ];
            let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
            a -= (f[0] * jac[1][1] - f[1] * jac[0][1]) / det;
            b -= (jac[0][0] * f[1] - jac[1][0] * f[0]) / det;
        }
        p.launch.q0 = kappa * v;
        p.launch.eps0 = kappa * v_dot(a);
        let model = model_on(p, Path::from_table(&t).unwrap());
        let g0 = Guidance::new(model, p.solver).unwrap();
        let s = g0.current();
        println!(
            "arc start kappa = {kappa}: alpha0 {:.9} (balance {a:.9}) rad, beta0 {:.9} (balance {b:.9}) rad",
            s.alpha, s.beta
        );
        assert!((s.alpha - a).abs() < 1e-9, "alpha0 {} vs {a}", s.alpha);
        assert!((s.beta - b).abs() < 1e-8, "beta0 {} vs {b}", s.beta);
        // Steady: the run's α moves slowly at the start (no transient).
        let mut g1 = g0.clone();
        g1.step_to(0.05, |_| {}).unwrap();
        assert!((g1.current().alpha - s.alpha).abs() < 1e-4);
        // Curving costs incidence: upward more, downward less than the line.
        let line = Guidance::new(
            model_on(Parameters::paper_example(50_000.0), Path::line(theta0)),
            p.solver,
        )
        .unwrap();
        assert_eq!((s.alpha > line.current().alpha), kappa > 0.0);
    }
}

/// A curvature the rocket cannot fly: α leaves its validity range, and the
/// solver says when and why, keeping the points before.
#[test]
fn a_curvature_too_tight_stops_with_the_time_and_the_reason() {
    // 20° to 60° over 2 km: κ ≈ 3.5e-4 1/m, about 30 g at 900 m/s.
    let t = table((0..=8).map(|i| {
        let u = i as f64 / 8.0;
        (
            250.0 * i as f64,
            (20.0 + 40.0 * (10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5))).to_radians(),
        )
    }));
    let model = model_on(
        Parameters::paper_example(50_000.0),
        Path::from_table(&t).unwrap(),
    );
    let tr = run(&model, 1e-3, 5.0);
    let Some(GuidanceError::AlphaOutOfRange { t, alpha, limit }) = tr.error else {
        panic!("expected alpha out of range, got {:?}", tr.error)
    };
    println!("too tight: stopped at t = {t} s, alpha = {alpha} rad");
    assert!(t > 0.0 && t < 2.5 && alpha.abs() >= limit);
    assert!(tr.samples.last().unwrap().t < t);
    assert!(tr.samples.len() > 1);
}

/// The example path as bundled parses and curves as documented.
#[test]
fn the_example_path_is_the_documented_pitch_over() {
    let t = parse_path(rocket_guidance::params::EXAMPLE_PATH_CSV, "data/path.csv").unwrap();
    let path = Path::from_table(&t).unwrap();
    assert!(!path.is_line());
    assert!((path.point(0.0).gamma - 25f64.to_radians()).abs() < 1e-15);
    assert!((path.point(8000.0).gamma - 15f64.to_radians()).abs() < 1e-15);
    assert_eq!(path.point(9000.0).kappa, 0.0);
    // The smoothstep's largest curvature, −10° · 15/8 / 8000 m, at s = 4 km.
    let k = path.point(4000.0).kappa;
    let want = -(10f64.to_radians()) * 1.875 / 8000.0;
    assert!((k - want).abs() < 1e-3 * want.abs(), "{k} vs {want}");
}
