//! The solver's contract: the law at each point, stepping, state, and errors.

mod common;

use common::{eq12, example_model, run};
use rocket_guidance::GuidanceError;
use rocket_guidance::guidance::law::{Differences, FixedPoint, IterationOptions, beta, solve};
use rocket_guidance::guidance::{Guidance, SolverOptions, halving};
use rocket_guidance::model::{FlightModel, Launch, Parameters, example_tables};
use rocket_guidance::vehicle::Stage;
use std::sync::Arc;

#[test]
fn every_point_satisfies_eq_12_and_the_force_balance() {
    let model = example_model(50_000.0, 1.0);
    let tr = run(&model, 1e-3, 25.0);
    assert!(tr.error.is_none());
    let tol = IterationOptions::default().tolerance;
    let dt = 1e-3;
    for s in tr.samples.iter().step_by(97) {
        common::assert_eq12(&model, s, dt, tol);
        let k = model.conditions(s.t, s.x, s.v, s.stage).unwrap();
        // (1.b): T sin α + L − m g cos θ = 0, with L from α and β.
        let lift = k.qd * (s.alpha * k.aero.cla + s.beta * k.aero.clb);
        let normal = s.thrust * s.alpha.sin() + lift - s.mass * model.g * k.path.cos;
        assert!(
            normal.abs() < 1e-6 * s.mass * model.g,
            "(1.b) residual {normal} N at t = {}",
            s.t
        );
    }
}

#[test]
fn the_limit_clb_zero_is_the_force_balance() {
    let model = example_model(23_000.0, 0.0);
    let k = model.conditions(0.5, 450.0, 905.0, Stage::Powered).unwrap();
    let fp = FixedPoint::new(
        &k,
        &Differences {
            b1: 1500.0,
            b2: -3.0,
            c1: 2e6,
            c2: -4e4,
        },
    );
    let sol = solve(&fp, 0.0, 0.5, &IterationOptions::default()).unwrap();
    // f(α) = [G* + T*(α − sin α)]/(C_L^α + T*): its fixed point solves
    // T* sin α + α C_L^α = G*.
    let a = sol.alpha;
    let r = k.t_star * a.sin() + a * k.aero.cla - k.g_star;
    assert!(r.abs() < 1e-12 * (k.aero.cla + k.t_star), "{r}");
    let f = (k.g_star + k.t_star * (a - a.sin())) / (k.aero.cla + k.t_star);
    assert!((f - a).abs() < 1e-12);
}

#[test]
fn initial_point_is_eqs_24_to_27() {
    let model = example_model(23_000.0, 1.0);
    let g = Guidance::new(model.clone(), SolverOptions::default()).unwrap();
    let s0 = *g.current();
    let k = model.conditions(0.0, 0.0, 900.0, Stage::Powered).unwrap();
    assert!(eq12(&k, s0.alpha, 0.0, 0.0).abs() < 1e-13);
    let b = beta(&k, s0.alpha, 0.0, 0.0).unwrap();
    assert_eq!(b, s0.beta);
    // (27): the first iterate from 0.
    let fp = FixedPoint::new(&k, &Differences::initial(0.0, 0.0));
    let first = fp.f(0.0);
    assert!(
        (first - s0.alpha).abs() < 1e-4 * s0.alpha.abs(),
        "{first} vs {}",
        s0.alpha
    );
    assert!(s0.iterations >= 2 && s0.lambda < 1e-3);
}

#[test]
fn step_to_on_the_same_grid_equals_one_run_bit_for_bit() {
    let model = example_model(100_000.0, 1.0);
    let whole = run(&model, 1e-3, 5.0);
    // (a) one step_to per grid point of the single run;
    let mut g = Guidance::new(model.clone(), SolverOptions::default()).unwrap();
    for s in &whole.samples[1..] {
        g.step_to(s.t, |_| {}).unwrap();
        assert_eq!(g.current(), s, "at t = {}", s.t);
    }
    // (b) pieces that end at the breakpoints give the same grid too.
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    let mut pieces = vec![*g.current()];
    for target in [2.6, 3.0, 5.0] {
        g.step_to(target, |s| pieces.push(*s)).unwrap();
    }
    assert_eq!(pieces, whole.samples);
}

/// Other pieces give other grids (t + L k/n rounds differently), so results
/// agree to rounding-level differences amplified by the run, not to the bit.
#[test]
fn step_to_in_arbitrary_pieces_agrees_to_rounding() {
    let model = example_model(100_000.0, 1.0);
    let whole = run(&model, 1e-3, 5.0);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    for target in [0.5, 1.25, 2.7, 4.0, 5.0] {
        g.step_to(target, |_| {}).unwrap();
    }
    let (a, b) = (g.current(), whole.samples.last().unwrap());
    assert_eq!(a.t, b.t);
    assert!(
        (a.alpha - b.alpha).abs() < 1e-12
            && (a.beta - b.beta).abs() < 1e-11
            && (a.v - b.v).abs() < 1e-9
    );
}

#[test]
fn breakpoints_are_landed_on_and_stages_are_left_limits() {
    let model = example_model(23_000.0, 1.0);
    let tr = run(&model, 0.3e-2 * 0.7, 4.0); // a step that does not divide 2.6
    let at = |t: f64| {
        tr.samples
            .iter()
            .find(|s| s.t == t)
            .expect("grid point at breakpoint")
    };
    assert_eq!(at(2.6).stage, Stage::Powered);
    assert_eq!(at(2.6).thrust, 23_000.0);
    assert_eq!(at(3.0).stage, Stage::Transition);
    assert!(at(3.0).thrust.abs() < 1e-9 && (at(3.0).mass - 400.0).abs() < 1e-9);
    let dt_max = tr
        .samples
        .windows(2)
        .map(|w| w[1].t - w[0].t)
        .fold(0.0, f64::max);
    assert!(dt_max <= 0.3e-2 * 0.7 * (1.0 + 1e-9));
}

#[test]
fn uneven_communication_steps_agree_with_the_uniform_grid() {
    let model = example_model(50_000.0, 1.0);
    let uniform = run(&model, 1e-3, 6.0);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    let mut t = 0.0;
    let mut k = 0u32;
    while t < 6.0 {
        // Steps of 0.3 to 1 ms, cycling.
        t = (t + 1e-3 * (0.3 + 0.7 * ((k * 7919) % 100) as f64 / 100.0)).min(6.0);
        g.step_to(t, |_| {}).unwrap();
        k += 1;
    }
    let (a, b) = (g.current(), uniform.samples.last().unwrap());
    println!(
        "alpha {} vs {}, beta {} vs {}, V {} vs {}",
        a.alpha, b.alpha, a.beta, b.beta, a.v, b.v
    );
    assert!((a.alpha - b.alpha).abs() < 1e-6);
    assert!((a.beta - b.beta).abs() < 1e-5);
    assert!((a.v - b.v).abs() < 1e-5);
}

#[test]
fn state_can_be_saved_restored_and_cloned() {
    let model = example_model(23_000.0, 1.0);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    g.step_to(1.0, |_| {}).unwrap();
    let saved = g.save();
    let mut other = g.clone();
    g.step_to(2.0, |_| {}).unwrap();
    let first = *g.current();
    g.restore(saved).unwrap();
    g.step_to(2.0, |_| {}).unwrap();
    assert_eq!(*g.current(), first);
    other.step_to(2.0, |_| {}).unwrap();
    assert_eq!(*other.current(), first);
    fn send_sync<T: Send + Sync>() {}
    send_sync::<Guidance>();
}

#[test]
fn corrector_pass_agrees_with_the_plain_method() {
    let model = example_model(23_000.0, 1.0);
    let plain = run(&model, 1e-3, 25.0);
    let opts = SolverOptions {
        corrector: true,
        ..Default::default()
    };
    let corr = Guidance::new(model, opts).unwrap().run(25.0);
    assert!(corr.error.is_none());
    let d = halving::compare(&plain, &corr);
    assert!(d.iter().all(|&x| x < 1e-5), "{d:?}");
    assert!(corr.diagnostics.iterations > plain.diagnostics.iterations);
}

#[test]
fn measured_position_and_speed_replace_the_solvers() {
    let model = example_model(23_000.0, 1.0);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    g.step_to(0.5, |_| {}).unwrap();
    let own = *g.current();
    let mut m = g.clone();
    m.set_position_speed(own.x + 1.0, own.v + 2.0).unwrap();
    g.step_to(0.501, |_| {}).unwrap();
    m.step_to(0.501, |_| {}).unwrap();
    assert!((m.current().v - g.current().v - 2.0).abs() < 1e-3);
    assert!(m.set_position_speed(0.0, f64::NAN).is_err());
    assert!(m.set_position_speed(0.0, 0.0).is_err(), "V = 0 is refused");
    assert!(m.set_position_speed(0.0, -1.0).is_err());
    assert!(m.set_position_speed(-5.0, 1e-9).is_ok(), "any x, any V > 0");
    assert!(m.set_position_speed(f64::INFINITY, 900.0).is_err());
}

#[test]
fn step_halving_reaches_the_tolerance() {
    let model = example_model(23_000.0, 1.0);
    let h = halving::run(
        model,
        SolverOptions {
            dt: 4e-3,
            ..Default::default()
        },
        25.0,
        1e-4,
        8,
    )
    .unwrap();
    assert!(h.converged);
    let last = h.levels.last().unwrap();
    assert!(last.differences.unwrap().iter().all(|&d| d <= 1e-4));
    // From 4 ms, relative changes of 1e-4 need Δt = 1 ms or below.
    assert!(last.max_step <= 1e-3, "{}", last.max_step);
    let h = halving::run(
        example_model(23_000.0, 0.0),
        SolverOptions::default(),
        25.0,
        1e-4,
        2,
    )
    .unwrap();
    assert!(!h.converged, "β impulses grow like 1/Δt at C_L^β = 0");
}

fn model_with(launch: Launch) -> Arc<FlightModel> {
    let (aero, mass) = example_tables();
    let mut p = Parameters::paper_example(23_000.0);
    p.launch = launch;
    Arc::new(p.build(&aero, &mass).unwrap())
}

#[test]
fn too_slow_a_rocket_leaves_the_validity_range_with_time_and_reason() {
    // At 80 m/s the lift needed at 15° is beyond |α| < 0.2 rad at once.
    let model = model_with(Launch {
        v0: 80.0,
        ..Launch::paper_example()
    });
    match Guidance::new(model, SolverOptions::default()) {
        Err(GuidanceError::AlphaOutOfRange { t, alpha, limit }) => {
            assert_eq!((t, limit), (0.0, 0.2));
            assert!(alpha > 0.2);
        }
        other => panic!("expected AlphaOutOfRange, got {other:?}"),
    }
    // At 280 m/s and 12 km it starts, then the coast slows it until α leaves the range (t ≈ 19.2 s).
    let model = model_with(Launch {
        v0: 280.0,
        h0: 12_000.0,
        ..Launch::paper_example()
    });
    let mut g = Guidance::new(
        model,
        SolverOptions {
            dt: 2e-3,
            ..Default::default()
        },
    )
    .unwrap();
    let tr = g.run(25.0);
    let e = tr.error.expect("must leave the range");
    let msg = e.to_string();
    println!("{msg}");
    assert!(matches!(e, GuidanceError::AlphaOutOfRange { .. }), "{msg}");
    let t = e.time().unwrap();
    assert!(t > 0.0 && t < 25.0 && msg.contains("validity range"));
    // The solver stays at its last good point.
    assert!((g.current().t - t).abs() <= 2e-3 + 1e-12 && g.current().t < t);
    assert_eq!(tr.samples.last().unwrap(), g.current());
}

#[test]
fn iteration_failures_are_errors_not_nan() {
    let model = example_model(23_000.0, 1.0);
    let it = IterationOptions {
        max_iterations: 1,
        ..Default::default()
    };
    match Guidance::new(
        model.clone(),
        SolverOptions {
            iteration: it,
            ..Default::default()
        },
    ) {
        Err(GuidanceError::NoConvergence { t, iterations, .. }) => {
            assert_eq!((t, iterations), (0.0, 1))
        }
        other => panic!("{other:?}"),
    }
    // A map that expands: f(α) = 3 cos α (A = B = C = E = 0, D = 1, F = −3).
    let fp = FixedPoint::from_coefficients([0.0, 0.0, 0.0, 1.0, 0.0, -3.0]);
    match solve(&fp, 0.01, 1.5, &IterationOptions::default()) {
        Err(GuidanceError::NotContracting {
            t,
            lambda,
            iteration,
            ..
        }) => {
            assert!(
                t == 1.5 && lambda >= 1.0 && iteration == 2,
                "{lambda} {iteration}"
            )
        }
        other => panic!("{other:?}"),
    }
    // A vanishing denominator: D + A − B cos α + C α² = 0.
    let fp = FixedPoint::from_coefficients([0.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    assert!(matches!(
        solve(&fp, 0.0, 2.0, &IterationOptions::default()),
        Err(GuidanceError::Singular { t: 2.0, .. })
    ));
    assert!(
        Guidance::new(
            model.clone(),
            SolverOptions {
                dt: 0.0,
                ..Default::default()
            }
        )
        .is_err()
    );
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    assert!(matches!(
        g.step_to(f64::NAN, |_| {}),
        Err(GuidanceError::BadStep { .. })
    ));
    g.step_to(1.0, |_| {}).unwrap();
    assert!(matches!(
        g.step_to(0.5, |_| {}),
        Err(GuidanceError::BadStep { .. })
    ));
}

/// A startup state (two points: the differences still use t0) whose
/// history does not begin at t0 is refused.
#[test]
fn a_startup_state_must_begin_at_t0() {
    let model = example_model(23_000.0, 1.0);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    g.step_to(1e-3, |_| {}).unwrap();
    let good = g.save();
    assert_eq!(good.count, 2);
    g.restore(good).unwrap();
    let mut bad = good;
    bad.hist_t[1] = 0.5 * (good.hist_t[0] + good.hist_t[1]);
    assert!(matches!(
        g.restore(bad),
        Err(GuidanceError::BadState { .. })
    ));
}

#[test]
fn a_bad_state_is_refused_and_the_solver_is_unchanged() {
    let model = example_model(23_000.0, 1.0);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    g.step_to(0.5, |_| {}).unwrap();
    let good = g.save();
    for bad in [
        {
            let mut s = good;
            s.v = f64::NAN;
            s
        },
        {
            let mut s = good;
            s.v = -1.0;
            s
        },
        {
            let mut s = good;
            s.count = 0;
            s
        },
        {
            let mut s = good;
            s.hist_t[1] = s.hist_t[0];
            s
        },
        {
            let mut s = good;
            s.hist_alpha[2] = f64::INFINITY;
            s
        },
        {
            let mut s = good;
            s.t = 7.0;
            s
        },
        {
            let mut s = good;
            s.format = rocket_guidance::guidance::saved::FORMAT + 1;
            s
        },
        {
            // A history that ends at t, but before the start.
            let mut s = good;
            s.t0 = s.t + 1.0;
            s
        },
        {
            // The carried cosine alone off.
            let mut s = good;
            s.sin_cos[1] += 1e-6;
            s
        },
    ] {
        assert!(matches!(
            g.restore(bad),
            Err(GuidanceError::BadState { .. })
        ));
        assert_eq!(g.save(), good);
    }
    g.step_to(0.6, |_| {}).unwrap();
}

/// The one-evaluation stop (λ from the slope |f'(α_0)|): the slope agrees with
/// a central difference of f; where it stops after one iterate, the iterate is
/// within the tolerance of the root found by iterating to rounding; a map that
/// contracts only moderately still takes the ratio path.
#[test]
fn one_evaluation_stop_honours_the_bound() {
    let model = example_model(23_000.0, 1.0);
    let k = model.conditions(1.0, 900.0, 880.0, Stage::Powered).unwrap();
    // Differences of a 1-ms uniform grid around α ≈ 0.0106 rad (eq. 15).
    let (dt, a1, a2, a3) = (1e-3, 0.010_591_4, 0.010_592_3, 0.010_593_2);
    let diff = Differences {
        b1: 1.5 / dt,
        b2: (-4.0 * a1 + a2) / (2.0 * dt),
        c1: 2.0 / (dt * dt),
        c2: (-5.0 * a1 + 4.0 * a2 - a3) / (dt * dt),
    };
    let fp = FixedPoint::new(&k, &diff);
    // The slope against a central difference of f (step 1e-5 rad: truncation
    // ~f''' h², rounding ~1e-16/1e-5; the slope is ~5e-8).
    let (f0, slope) = fp.f_slope(a1);
    assert_eq!(f0, fp.f(a1));
    let h = 1e-5;
    let fd = (fp.f(a1 + h) - fp.f(a1 - h)) / (2.0 * h);
    assert!((slope - fd).abs() < 1e-9, "{slope} vs {fd}");
    assert!(slope.abs() < 1e-6, "strongly contracting: {slope}");
    // The root by iterating to a fixed point to rounding (no stopping rule).
    let mut root = a1;
    for _ in 0..20 {
        root = fp.f(root);
    }
    let opts = IterationOptions::default();
    let sol = solve(&fp, a1, 1.0, &opts).unwrap();
    assert_eq!(sol.iterations, 1);
    assert!(sol.bound <= opts.tolerance);
    assert!(
        (sol.alpha - root).abs() <= opts.tolerance,
        "{} vs {root}",
        sol.alpha
    );
    // A tighter tolerance than the one-iterate bound takes the ratio path.
    let tight = IterationOptions {
        tolerance: sol.bound / 10.0,
        ..opts
    };
    let sol2 = solve(&fp, a1, 1.0, &tight).unwrap();
    assert!(sol2.iterations >= 2 && (sol2.alpha - root).abs() <= tight.tolerance.max(4e-18));
    // f(α) = E + 1.5 cos α (D = 1, F = −1.5) with its root at 0.1 rad:
    // |f'| = 1.5 sin 0.1 ≈ 0.15 > SLOPE_TRUSTED, so even a small first change
    // goes on to the ratio of changes.
    let e = 0.1 - 1.5 * 0.1f64.cos();
    let fp = FixedPoint::from_coefficients([0.0, 0.0, 0.0, 1.0, e, -1.5]);
    let mid = solve(&fp, 0.1 + 1e-6, 1.0, &opts).unwrap();
    assert!(
        mid.iterations >= 3 && (mid.alpha - 0.1).abs() < 1e-12,
        "{mid:?}"
    );
    assert!((mid.lambda - 1.5 * 0.1f64.sin()).abs() < 1e-3, "{mid:?}");
    // f constant (f' = 0): a first change above CHANGE_TRUSTED (a start far
    // from the root) does not stop after one iterate either.
    let fp = FixedPoint::from_coefficients([0.0, 0.0, 0.0, 1.0, 0.01, 0.0]);
    let far = solve(&fp, 0.01 + 2e-3, 1.0, &opts).unwrap();
    assert!(far.iterations >= 2 && far.alpha == 0.01, "{far:?}");
}

/// The sine and cosine of α carried from step to step by the angle addition
/// stay within a few ulp of libm's (re-anchored every REANCHOR_STEPS
/// steps), over the whole example.
#[test]
fn carried_sine_and_cosine_stay_at_rounding() {
    let model = example_model(23_000.0, 1.0);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    let mut worst: f64 = 0.0;
    let mut steps = 0;
    while g.current().t < 25.0 - 1e-9 {
        let t = g.current().t + 1e-3;
        g.step_to(t, |_| {}).unwrap();
        let st = g.save();
        let (s, c) = st.hist_alpha[0].sin_cos();
        worst = worst
            .max(((st.sin_cos[0] - s) / s).abs())
            .max((st.sin_cos[1] - c).abs());
        steps += 1;
    }
    assert!(steps > 20_000);
    println!(
        "worst drift of the carried sin, cos: {:.1} ulp",
        worst / f64::EPSILON
    );
    // Measured 17.5 ulp with re-anchoring every 64 steps (about a quarter
    // ulp per step); 32 leaves room for other platforms' libm.
    assert!(worst < 32.0 * f64::EPSILON, "drift {worst:e}");
    assert!(g.save().check().is_ok());
}

/// A solver restored from its own state before every step (no cached
/// conditions, the look-ups of the start evaluated afresh) gives the
/// uninterrupted run bit for bit, through the breakpoints.
#[test]
fn restoring_before_every_step_changes_nothing() {
    let model = example_model(50_000.0, 1.0);
    let whole = run(&model, 1e-3, 3.5);
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    for s in &whole.samples[1..] {
        let state = g.save();
        g.restore(state).unwrap();
        g.step_to(s.t, |_| {}).unwrap();
        assert_eq!(g.current(), s, "at t = {}", s.t);
    }
}
