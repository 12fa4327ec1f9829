use super::law::Differences;
use super::*;
use crate::cold::shortcuts::{self, HINT, NEAR, REUSE};

#[test]
fn a_samples_values_are_its_fields_in_the_columns_order() {
    let s = Sample {
        t: 1.0,
        x: 2.0,
        h: 3.0,
        v: 4.0,
        mach: 5.0,
        alpha: 6.0,
        beta: 7.0,
        q: 8.0,
        eps: -1.0,
        thrust: 9.0,
        mass: 10.0,
        rho: 11.0,
        a: 12.0,
        iterations: 13,
        lambda: -2.0,
        stage: Stage::Coast,
        gamma: 14.0,
        kappa: 15.0,
        downrange: 16.0,
    };
    let want: Vec<f64> = (1..=16).map(f64::from).collect();
    assert_eq!(s.values().to_vec(), want);
    let mut names = Sample::COLUMNS.to_vec();
    assert_eq!((names[3], names[12]), ("V", "iterations"));
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), 16);
}

/// The meter integrates piecewise-linear β exactly: on uneven points of a
/// linear function, the integral and the moment about the end are the
/// closed forms.
#[test]
fn the_impulse_meter_is_exact_for_linear_beta() {
    let (t0, b0, slope) = (3.7, 0.02, -0.15);
    let beta = |t: f64| b0 + slope * (t - t0);
    let mut m = ImpulseMeter::new(t0, beta(t0));
    let mut t = t0;
    for w in [0.001, 0.0003, 0.002, 0.0017, 0.0005] {
        t += w;
        m.add(t, beta(t));
    }
    let imp = m.finish();
    let d = t - t0;
    let integral = b0 * d + slope * d * d / 2.0;
    // ∫ (t0 + d − τ)(b0 + slope (τ − t0)) dτ = b0 d²/2 + slope d³/6.
    let moment = b0 * d * d / 2.0 + slope * d * d * d / 6.0;
    assert!((imp.duration - d).abs() < 1e-15);
    assert!((imp.integral - integral).abs() < 1e-17, "{imp:?}");
    assert!((imp.moment - moment).abs() < 1e-19, "{imp:?} vs {moment}");
    assert_eq!(imp.mean(0.5), imp.integral / imp.duration);
    assert_eq!(ImpulseMeter::new(1.0, 0.25).finish().mean(0.25), 0.25);
}

/// The path's rates: none where the path is straight, γ̇ = κV and
/// γ̈ = κ'V² + κV̇ where either κ or κ' is not zero (a point where the
/// curvature passes through zero still has its γ̈).
#[test]
fn the_path_rates_are_those_of_the_path() {
    let model = FlightModel::paper_example(50_000.0).unwrap();
    let mut k = model.conditions(0.5, 400.0, 950.0, Stage::Powered).unwrap();
    assert_eq!(path_rates(&model, &k, 0.01), None);
    let v_dot = model.v_dot(&k, 0.01);
    k.path.kappa = 0.0;
    k.path.dkappa = 2e-9;
    assert_eq!(
        path_rates(&model, &k, 0.01),
        Some((0.0, 2e-9 * (950.0 * 950.0)))
    );
    k.path.kappa = -3e-5;
    k.path.dkappa = 0.0;
    let (gd, gdd) = path_rates(&model, &k, 0.01).unwrap();
    assert_eq!(gd, -3e-5 * 950.0);
    assert!((gdd - (-3e-5 * v_dot)).abs() <= 1e-18, "{gdd}");
}

/// The steered conditions: the path's turned by δγ and bent by u_f/V²,
/// G*_κ with them; everything else the path's. Their rates against the
/// other way of writing γ̈ (with the path's own κ):
/// `κ'V² + κV̇ + u̇_f/V − u_f V̇/V²`.
#[test]
fn the_steered_conditions_turn_and_bend_the_path() {
    let model = FlightModel::paper_example(50_000.0).unwrap();
    let v = 950.0;
    let mut k = model.conditions(0.5, 400.0, v, Stage::Powered).unwrap();
    // A curving path's point, so that every term counts.
    k.path.kappa = 3e-5;
    k.path.dkappa = 2e-9;
    let (uf, ufd, dg) = (0.3, -2.0, 1e-3);
    let s = steered(&model, &k, uf, dg);
    assert_eq!(s.path.gamma, k.path.gamma + dg);
    assert_eq!((s.path.sin, s.path.cos), (k.path.gamma + dg).sin_cos());
    assert_eq!(s.path.kappa, 3e-5 + uf / (v * v));
    let g_star = s.veh.mass * (model.g * s.path.cos + s.path.kappa * v * v) / s.qd;
    assert!((s.g_star - g_star).abs() < 1e-12 * g_star);
    assert!(s.g_star != k.g_star);
    assert_eq!(
        (s.t_star, s.j_star, s.qd, s.x, s.v),
        (k.t_star, k.j_star, k.qd, k.x, k.v)
    );
    let alpha = 0.01;
    let (gd, gdd) = steered_rates(&model, &s, alpha, Some((uf, ufd))).unwrap();
    let v_dot = model.v_dot(&s, alpha);
    assert!((gd - (k.path.kappa * v + uf / v)).abs() < 1e-15);
    let other = k.path.dkappa * v * v + k.path.kappa * v_dot + ufd / v - uf * v_dot / (v * v);
    assert!((gdd - other).abs() < 1e-15, "{gdd} vs {other}");
    assert_eq!(
        steered_rates(&model, &k, alpha, None),
        path_rates(&model, &k, alpha)
    );
}

/// The body's differences: α's, with the path's γ̇ and γ̈ added to the
/// known parts; α's own where the path is straight.
#[test]
fn the_body_differences_add_the_path_rates() {
    let d = Differences {
        b1: 1500.0,
        b2: -0.25,
        c1: 2e6,
        c2: 3.5,
    };
    assert_eq!(body(&d, None), d);
    let b = body(&d, Some((0.01, -0.002)));
    assert_eq!((b.b1, b.c1), (d.b1, d.c1));
    assert_eq!((b.b2, b.c2), (-0.25 + 0.01, 3.5 - 0.002));
    assert_eq!(b.rate(0.1), d.rate(0.1) + 0.01);
}

/// Looking ahead moves nothing, and ends where stepping ends, to the bit.
#[test]
fn looking_ahead_equals_stepping() {
    let model = Arc::new(FlightModel::paper_example(50_000.0).unwrap());
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    g.step_to(2.595, |_| {}).unwrap();
    let before = g.state;
    // Across the tail-off breakpoint at 2.6 s.
    let (imp, ahead) = g.look_ahead(0.02).unwrap();
    assert_eq!(g.state, before);
    let mut betas = vec![(g.current().t, g.current().beta)];
    g.step_to(2.615, |s| betas.push((s.t, s.beta))).unwrap();
    assert_eq!(&ahead.state, &g.state);
    let trapezoid: f64 = betas
        .windows(2)
        .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
        .sum();
    assert!((imp.integral - trapezoid).abs() < 1e-15);
    assert!((imp.duration - 0.02).abs() < 1e-12);
    assert!(imp.mean(0.0) > 0.0);
}

/// `clone_from` into a solver of another model takes the source's model
/// and state: the two then fly the same points.
#[test]
fn clone_from_takes_the_sources_model_and_state() {
    let a = Guidance::new(
        Arc::new(FlightModel::paper_example(23_000.0).unwrap()),
        SolverOptions::default(),
    )
    .unwrap();
    let mut b = Guidance::new(
        Arc::new(FlightModel::paper_example(50_000.0).unwrap()),
        SolverOptions::default(),
    )
    .unwrap();
    b.clone_from(&a);
    assert!(Arc::ptr_eq(b.model(), a.model()));
    let mut a = a;
    a.step_to(0.5, |_| {}).unwrap();
    b.step_to(0.5, |_| {}).unwrap();
    assert_eq!(a.state, b.state);
}

/// [`Guidance::output_rates`] against central differences of the
/// solver's own points at 1 ms on the example's curved path, with the
/// loop closed on a measured deviation of 0.2 m (its share of γ, κ and
/// kappa_loop), through the tail-off and into the coast (points within
/// 4 ms of a breakpoint or a knot of the path left out): the analytic
/// derivatives (h, downrange, γ, κ, Mach, thrust, mass, the loop's
/// curvature) within 1e-3 of their range, plus the differences'
/// rounding. (RocketGuidance's conformance3.rs checks the same through
/// the FMU, with β's and beta_hold's.)
#[test]
fn the_output_rates_are_the_outputs_derivatives() {
    use crate::guidance::steer::{LineFeedback, Measurement};
    let (aero, mass) = crate::model::example_tables();
    let table = crate::tables::parse_path(crate::params::EXAMPLE_PATH_CSV, "path.csv").unwrap();
    let knots: Vec<f64> = table.rows.iter().map(|r| r[0]).collect();
    let path = crate::path::Path::from_table(&table).unwrap();
    let params = crate::params::Parameters::default();
    let model = Arc::new(params.build_on(&aero, &mass, path).unwrap());
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    let design = LineFeedback::default();
    let h = 1e-3;
    type Pick = fn(&Sample) -> f64;
    type PickRate = fn(&rates::OutputRates) -> [f64; 2];
    let outputs: [(&str, Pick, PickRate); 8] = [
        ("h", |s| s.h, |r| r.h),
        ("downrange", |s| s.downrange, |r| r.downrange),
        ("gamma", |s| s.gamma, |r| r.gamma),
        ("kappa", |s| s.kappa, |r| r.kappa),
        ("mach", |s| s.mach, |r| r.mach),
        ("thrust", |s| s.thrust, |r| r.thrust),
        ("mass", |s| s.mass, |r| r.mass),
        ("x", |s| s.x, |r| r.x),
    ];
    let (mut y, mut d, mut loop_k, mut stages) = (vec![], vec![], vec![], vec![]);
    for k in 0..4000 {
        let s = *g.current();
        y.push(s);
        d.push(g.output_rates());
        loop_k.push(g.feedback_curvature());
        stages.push(s.stage);
        let m = Measurement {
            deviation: 0.2,
            gamma: s.gamma,
            x: s.x,
        };
        g.steer(&design, m, h).unwrap();
        g.step_to((k + 1) as f64 * h, |_| {}).unwrap();
    }
    let n = y.len();
    let quiet = |k: usize| {
        k >= 4
            && k + 4 < n
            && stages[k - 4..=k + 4].iter().all(|s| *s == stages[k])
            && !knots.iter().any(|s| (y[k - 4].x..=y[k + 4].x).contains(s))
    };
    let ks: Vec<usize> = (0..n).filter(|k| quiet(*k)).collect();
    assert!(ks.len() > 3500);
    let check = |name: &str, v: &dyn Fn(usize) -> f64, r: &dyn Fn(usize) -> [f64; 2]| {
        let size = (0..n).map(|k| v(k).abs()).fold(0.0, f64::max);
        for order in 0..2 {
            let fd = |k: usize| match order {
                0 => (v(k + 1) - v(k - 1)) / (2.0 * h),
                _ => (v(k + 1) - 2.0 * v(k) + v(k - 1)) / (h * h),
            };
            let range = ks.iter().map(|&k| fd(k).abs()).fold(0.0, f64::max);
            let noise = 64.0 * f64::EPSILON * size / h.powi(order + 1);
            let err = ks
                .iter()
                .map(|&k| (r(k)[order as usize] - fd(k)).abs())
                .fold(0.0, f64::max);
            assert!(
                err <= 1e-3 * range + noise,
                "{name} order {}: error {err:e} of the range {range:e}",
                order + 1
            );
        }
    };
    for (name, v, r) in outputs {
        check(name, &|k| v(&y[k]), &|k| r(&d[k]));
    }
    check("kappa_loop", &|k| loop_k[k], &|k| d[k].kappa_loop);
    // The loop did act, the path turns, the thrust fell: nothing checked
    // above is constant.
    assert!(loop_k.iter().any(|k| k.abs() > 1e-7));
    assert!(d.iter().any(|r| r.kappa[0] != 0.0) && d.iter().any(|r| r.thrust[0] != 0.0));
}

/// The chain and quotient rules of the Mach number's rates, exactly: on
/// f(x) = x³ with x(t) = t² + t, and on (t² + 1)/(t + 2), at t = 0.7,
/// against their derivatives worked by hand.
#[test]
fn the_chain_and_quotient_rules_are_exact() {
    let t: f64 = 0.7;
    let (x, x1, x2) = (t * t + t, 2.0 * t + 1.0, 2.0);
    let got = chain_rates([3.0 * x * x, 6.0 * x], [x1, x2]);
    // d/dt (t² + t)³ = 3(t² + t)²(2t + 1); d²/dt² = 6(t² + t)(2t + 1)² + 6(t² + t)².
    let want = [3.0 * x * x * x1, 6.0 * x * x1 * x1 + 6.0 * x * x];
    assert!(
        (got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12,
        "{got:?} {want:?}"
    );
    let got = quotient_rates([t * t + 1.0, 2.0 * t, 2.0], [t + 2.0, 1.0, 0.0]);
    // (t² + 1)/(t + 2) = t − 2 + 5/(t + 2).
    let g = t + 2.0;
    let want = [1.0 - 5.0 / (g * g), 10.0 / (g * g * g)];
    assert!(
        (got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12,
        "{got:?} {want:?}"
    );
    // A g̈ too: f = 1, g = e^t: (e^{-t})' = -e^{-t}, '' = e^{-t}.
    let e = t.exp();
    let got = quotient_rates([1.0, 0.0, 0.0], [e, e, e]);
    assert!(
        (got[0] + 1.0 / e).abs() < 1e-12 && (got[1] - 1.0 / e).abs() < 1e-12,
        "{got:?}"
    );
}

/// With the loop's command held and its filter settled (u_f constant),
/// the loop's curvature is u_f/V(t)² alone: its rates are the speed's
/// terms of [`Guidance::output_rates`] (−2u_f V̇/V³, and −2u_f V̈/V³ +
/// 6u_f V̇²/V⁴), against central differences of the solver's points at
/// 1 ms over the second after the filter settled, to 1 % of their range:
/// the V̇ the rates use is the steered trajectory's, whose gravity has
/// the flight-path angle θ + δγ, while the Runge-Kutta stages of V keep
/// θ's (the approximation [`steer`] names: an error g δγ in V̇, and
/// g u_f/V in V̈; with a 1 m deviation, u_f = 5 m/s², they make 0.7 %
/// and 2 % of the rates' range, with the 0.1 m here a tenth of that).
#[test]
fn the_loop_curvature_rates_follow_the_speed_once_settled() {
    use crate::guidance::steer::{LineFeedback, Measurement};
    let model = Arc::new(FlightModel::paper_example(23_000.0).unwrap());
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    let design = LineFeedback {
        integral: 0.0,
        ..LineFeedback::default()
    };
    let m = Measurement {
        deviation: 0.1,
        gamma: g.current().gamma,
        x: g.current().x,
    };
    g.steer(&design, m, 0.0).unwrap();
    g.step_to(1.0, |_| {}).unwrap();
    let h = 1e-3;
    let (mut k, mut dk, mut gamma, mut dg) = (vec![], vec![], vec![], vec![]);
    for i in 0..1000 {
        k.push(g.feedback_curvature());
        dk.push(g.output_rates().kappa_loop);
        gamma.push(g.current().gamma);
        dg.push(g.output_rates().gamma);
        g.step_to(1.0 + (i + 1) as f64 * h, |_| {}).unwrap();
    }
    // The flown angle θ + δγ on the line: γ̇ = kV, γ̈ = k̇V + kV̇.
    for (name, y, d) in [("kappa_loop", &k, &dk), ("gamma", &gamma, &dg)] {
        let size = y.iter().map(|v| v.abs()).fold(0.0, f64::max);
        assert!(size > 1e-7, "{name}: {size}");
        for order in 0..2 {
            let fd = |i: usize| match order {
                0 => (y[i + 1] - y[i - 1]) / (2.0 * h),
                _ => (y[i + 1] - 2.0 * y[i] + y[i - 1]) / (h * h),
            };
            let inner = 1..y.len() - 1;
            let range = inner.clone().map(|i| fd(i).abs()).fold(0.0, f64::max);
            let noise = 64.0 * f64::EPSILON * size / h.powi(order + 1);
            let err = inner
                .map(|i| (d[i][order as usize] - fd(i)).abs())
                .fold(0.0, f64::max);
            assert!(
                range > 10.0 * noise,
                "{name} order {}: {range:e}",
                order + 1
            );
            assert!(
                err <= 1e-2 * range + noise,
                "{name} order {}: error {err:e} of the range {range:e}",
                order + 1
            );
        }
    }
}

/// The performance shortcuts engage on the example's path: the inner
/// Runge-Kutta stages take the density by the series from the step's
/// start (three per step; the direct form only where a stage crosses a
/// 1-km band or the start has no reference), and the table look-ups hit
/// their interval hint but where a Mach or time node is crossed. Losing
/// one changes no value, only the cost: this test is where it shows.
#[test]
fn the_shortcuts_engage_on_the_example() {
    let model = Arc::new(FlightModel::paper_example(23_000.0).unwrap());
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    shortcuts::take(&NEAR);
    shortcuts::take(&HINT);
    shortcuts::take(&REUSE);
    g.step_to(25.0, |_| {}).unwrap();
    let steps = g.state.diagnostics.steps;
    assert_eq!(steps, 25_000);
    let (series, direct) = shortcuts::take(&NEAR);
    assert_eq!(series + direct, 3 * steps, "three inner stages a step");
    // h goes from 1000 m to about 2.6 km: a few band crossings.
    assert!(
        direct <= 20,
        "{direct} direct evaluations of {}",
        series + direct
    );
    let (hits, searches) = shortcuts::take(&HINT);
    // Look-ups: the aero table at the 4 points of a step, the mass table
    // at the full look-up while it burns (3000 steps; constant after
    // t_a); each Mach or time node crossed costs one search.
    assert!(hits >= 4 * steps + 2_900, "{hits} hits");
    assert!(
        searches <= 100,
        "{searches} searches of {}",
        hits + searches
    );
    // The first stage starts from the previous step's end conditions,
    // but where the stage changes (2.6 s, 3 s): evaluated afresh there.
    assert_eq!(shortcuts::take(&REUSE), (steps - 2, 2));
    // After a restore or a measured state: afresh, once.
    let state = g.save();
    g.restore(state).unwrap();
    g.step_to(25.002, |_| {}).unwrap();
    assert_eq!(shortcuts::take(&REUSE), (1, 1));
    let s = *g.current();
    g.set_position_speed(s.x, s.v + 1.0).unwrap();
    g.step_to(25.004, |_| {}).unwrap();
    assert_eq!(shortcuts::take(&REUSE), (1, 1));
}

/// `run_while` stops where it is told, on the points the whole run flies
/// (the stop changes no step), and reports that it stopped.
#[test]
fn run_while_stops_where_told_on_the_whole_runs_points() {
    let model = Arc::new(FlightModel::paper_example(50_000.0).unwrap());
    let whole = Guidance::new(model.clone(), SolverOptions::default())
        .unwrap()
        .run(4.0);
    assert!(whole.error.is_none());
    let mut g = Guidance::new(model.clone(), SolverOptions::default()).unwrap();
    let mut asked = 0;
    let (part, finished) = g.run_while(4.0, |_| {
        asked += 1;
        asked < 3000
    });
    assert!(!finished);
    assert_eq!((asked, part.samples.len()), (3000, 3001));
    assert_eq!(part.samples[..], whole.samples[..3001]);
    assert_eq!(g.current(), &whole.samples[3000]);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    let (all, finished) = g.run_while(4.0, |_| true);
    assert!(finished && all.error.is_none());
    assert_eq!(all.samples, whole.samples);
}

/// A target in the past, beyond the grid's slack, is refused and moves
/// nothing; one within the slack is the present (no step); a non-finite one
/// is refused.
#[test]
fn a_target_in_the_past_or_not_finite_is_refused() {
    let model = Arc::new(FlightModel::paper_example(50_000.0).unwrap());
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    g.step_to(0.5, |_| {}).unwrap();
    let before = g.state;
    let slack = crate::grid::TIME_SLACK;
    for target in [0.5 - 3.0 * slack, 0.4, f64::NAN, f64::INFINITY] {
        let e = g.step_to(target, |_| {}).unwrap_err();
        assert!(matches!(e, GuidanceError::BadStep { .. }), "{target}: {e}");
        assert_eq!(g.state, before, "{target}");
    }
    let mut points = 0;
    for target in [0.5 - 0.5 * slack, 0.5 - slack] {
        assert!(
            g.step_while(target, |_| {
                points += 1;
                true
            })
            .unwrap()
        );
    }
    assert_eq!((points, g.state), (0, before));
}
