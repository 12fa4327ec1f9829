//! The solver where the example's own data do not reach: a launch with a
//! non-zero pitch rate and acceleration, a measured state, stage changes with
//! base drag and without a tail-off, a flight that leaves the aerodynamic
//! table at both ends, and every parameter at its bounds.

mod common;

use common::{eq12, errors};
use rocket_guidance::guidance::law::IterationOptions;
use rocket_guidance::guidance::{Guidance, SolverOptions, Trajectory};
use rocket_guidance::model::{FlightModel, example_tables};
use rocket_guidance::params::{FlagUnit, Parameters, REAL, Range};
use rocket_guidance::tables::AeroTable;
use rocket_guidance::vehicle::Stage;
use std::sync::Arc;

const Q0: f64 = 0.02;
const EPS0: f64 = -0.5;

fn model(p: &Parameters, aero: &AeroTable) -> Arc<FlightModel> {
    let (_, mass) = example_tables();
    Arc::new(p.build(aero, &mass).unwrap())
}

fn launched_pitching() -> Arc<FlightModel> {
    let mut p = Parameters::paper_example(50_000.0);
    p.launch.q0 = Q0;
    p.launch.eps0 = EPS0;
    model(&p, &example_tables().0)
}

fn run(model: &Arc<FlightModel>, dt: f64, t_final: f64) -> Trajectory {
    let opts = SolverOptions {
        dt,
        ..Default::default()
    };
    Guidance::new(model.clone(), opts).unwrap().run(t_final)
}

/// q0 = 0.02 rad/s, ε0 = −0.5 rad/s²: α0 solves (12) with them, β0 is (10)
/// with them, written out here.
#[test]
fn a_pitching_launch_starts_on_eq_12_and_eq_10() {
    let m = launched_pitching();
    let g = Guidance::new(m.clone(), SolverOptions::default()).unwrap();
    let s0 = *g.current();
    assert_eq!((s0.q, s0.eps), (Q0, EPS0));
    let k = m.conditions(0.0, 0.0, 900.0, Stage::Powered).unwrap();
    assert!(
        eq12(&k, s0.alpha, Q0, EPS0).abs() < 1e-13,
        "{}",
        eq12(&k, s0.alpha, Q0, EPS0)
    );
    // (10) with α̇ = q0, α̈ = ε0, q̄ = q0 l/(2V0).
    let c = &k.aero;
    let a = s0.alpha;
    let beta0 = (k.j_star * EPS0 - a * c.cma - k.l_2v * Q0 * c.cmq
        + k.xi_bar * (a * c.cla * a.cos() + k.cd(a) * a.sin()))
        / (c.cmb - k.xi_bar * c.clb * a.cos());
    assert!((s0.beta - beta0).abs() < 1e-14, "{} vs {beta0}", s0.beta);
    // The launch at rest in pitch gives other values: q0 and ε0 matter
    // (J* ε0 / C_m^β alone is some 1e-5 rad here).
    let rest = Guidance::new(
        common::example_model(50_000.0, 1.0),
        SolverOptions::default(),
    )
    .unwrap();
    let (db, da) = (
        rest.current().beta - s0.beta,
        rest.current().alpha - s0.alpha,
    );
    assert!(db.abs() > 1e-6 && da.abs() > 1e-10, "{db} {da}");
}

/// Every point of the pitching launch satisfies (12), and the first points'
/// α̇, α̈ (from the startup differences (16), which use q0 and ε0) follow the
/// Taylor expansion from the launch.
#[test]
fn a_pitching_launch_satisfies_eq_12_and_starts_at_q0_and_eps0() {
    let m = launched_pitching();
    let dt = 1e-4;
    let tr = run(&m, dt, 0.2);
    assert!(tr.error.is_none());
    let tol = IterationOptions::default().tolerance;
    for s in &tr.samples {
        common::assert_eq12(&m, s, dt, tol);
    }
    // α̇(t) = q0 + ε0 t + O(t²), α̈(t) = ε0 + O(t): with α''' of the pitch
    // oscillation (~100 rad/s³ here: ω² ≈ 3200 s⁻² times q0, plus the
    // forcing) the remainders and the differences' own truncation at
    // t ≤ 2e-4 s stay below 1e-5 rad/s and 5e-2 rad/s² (1.5e-6 and 1.5e-2
    // measured). Ignoring q0 would be off by 0.02 rad/s, ignoring ε0 by
    // 1e-4 rad/s in α̇ and 0.5 rad/s² in α̈.
    for s in &tr.samples[1..3] {
        assert!(
            (s.q - (Q0 + EPS0 * s.t)).abs() < 1e-5,
            "q = {} at t = {}",
            s.q,
            s.t
        );
        assert!(
            (s.eps - EPS0).abs() < 5e-2,
            "eps = {} at t = {}",
            s.eps,
            s.t
        );
    }
}

/// Second order from the pitching launch too (the startup differences are
/// of the same order as the rest).
#[test]
fn a_pitching_launch_converges_at_second_order() {
    let m = launched_pitching();
    let reference = run(&m, 0.5e-3 / 32.0, 2.0);
    let dts = [2e-3, 1e-3, 0.5e-3];
    let errs: Vec<[f64; 3]> = dts
        .iter()
        .map(|&dt| errors(&run(&m, dt, 2.0), &reference))
        .collect();
    for pair in errs.windows(2) {
        for (i, name) in ["alpha", "beta", "V"].iter().enumerate() {
            let order = (pair[0][i] / pair[1][i]).log2();
            assert!(
                (1.85..2.1).contains(&order),
                "{name} order {order}: {errs:?}"
            );
        }
    }
}

/// After a measured x and V replace the solver's, the next steps are those
/// of a solver restored to that state, bit for bit: nothing of the previous
/// step's end conditions is reused.
#[test]
fn a_measured_state_continues_as_a_restored_one() {
    let m = common::example_model(23_000.0, 1.0);
    let mut g = Guidance::new(m.clone(), SolverOptions::default()).unwrap();
    for t_end in [0.5, 2.6, 3.0] {
        // before a step, across the start of the tail-off, across burn-out
        g.step_to(t_end - 0.002, |_| {}).unwrap();
        let s = *g.current();
        g.set_position_speed(s.x + 3.0, s.v - 1.5).unwrap();
        let mut r = Guidance::new(m.clone(), SolverOptions::default()).unwrap();
        r.restore(g.save()).unwrap();
        for k in 1..=4 {
            let t = t_end - 0.002 + k as f64 * 0.001;
            g.step_to(t, |_| {}).unwrap();
            r.step_to(t, |_| {}).unwrap();
            assert_eq!(g.current(), r.current(), "at t = {t}");
        }
    }
}

/// Restoring before every step changes nothing, also where the stage change
/// changes the conditions discontinuously: with base drag after burn-out
/// (C_Dfd ≠ 0), and with no tail-off (t_tr = 0, thrust cut at t_a).
#[test]
fn restoring_before_every_step_changes_nothing_across_discontinuous_stages() {
    let (mut aero, _) = example_tables();
    for r in &mut aero.rows {
        r[3] = 0.08;
    }
    let mut no_tail = Parameters::paper_example(50_000.0);
    no_tail.vehicle.t_tr = 0.0;
    for (name, m) in [
        (
            "C_Dfd = 0.08",
            model(&Parameters::paper_example(50_000.0), &aero),
        ),
        ("t_tr = 0", model(&no_tail, &example_tables().0)),
    ] {
        let whole = run(&m, 1e-3, 3.5);
        assert!(whole.error.is_none(), "{name}");
        let mut g = Guidance::new(m, SolverOptions::default()).unwrap();
        for s in &whole.samples[1..] {
            let state = g.save();
            g.restore(state).unwrap();
            g.step_to(s.t, |_| {}).unwrap();
            assert_eq!(g.current(), s, "{name}, at t = {}", s.t);
        }
    }
}

/// A table cut to Mach 1.6-2.75: the example flight (T0 = 23 kN) starts
/// inside at M = 2.68, leaves it above during the burn (M up to 2.78) and
/// below in the coast (down to 1.31). The counters count the points
/// outside, on each side, and the warning gives the first.
#[test]
fn leaving_the_mach_range_at_both_ends_is_counted_and_warned() {
    let (full, _) = example_tables();
    let mut cut = full.clone();
    cut.rows.retain(|r| (1.6..=2.75).contains(&r[0]));
    let m = model(&Parameters::paper_example(23_000.0), &cut);
    assert_eq!(m.aero.mach_range(), (1.6, 2.75));
    let tr = run(&m, 1e-3, 25.0);
    assert!(tr.error.is_none());
    let below = tr.samples.iter().filter(|s| s.mach < 1.6).count() as u64;
    let above = tr.samples.iter().filter(|s| s.mach > 2.75).count() as u64;
    let first = tr
        .samples
        .iter()
        .find(|s| !(1.6..=2.75).contains(&s.mach))
        .unwrap();
    assert!(below > 1000 && above > 100, "{below} below, {above} above");
    let d = &tr.diagnostics;
    assert_eq!((d.mach_below, d.mach_above), (below, above));
    assert_eq!(d.first_mach_clamp, Some((first.t, first.mach)));
    let w = d.warnings(&m);
    assert_eq!(w.len(), 1);
    let text = format!(
        "at {} points ({below} below, {above} above; first at t = {} s",
        below + above,
        first.t
    );
    assert!(
        w[0].contains(&text) && w[0].contains("[1.6, 2.75]"),
        "{}",
        w[0]
    );
    // Inside the table: no warning.
    assert!(
        run(&common::example_model(23_000.0, 1.0), 1e-3, 1.0)
            .diagnostics
            .warnings(&m)
            .is_empty()
    );
}

/// Each parameter at and beyond its bounds: refused with its name where the
/// bound is open (or the value beyond a closed one), accepted where the range
/// is closed; by the registry's validation and by the check of its own group
/// (the one a hand-built FlightModel, Vehicle or Guidance runs).
#[test]
fn every_parameter_is_checked_at_its_bounds() {
    let (aero, mass) = example_tables();
    // (value, accepted) for each parameter's range.
    let cases = |p: &rocket_guidance::params::Param, d: &Parameters| -> Vec<(f64, bool)> {
        let mut c = vec![(f64::NAN, false), (f64::INFINITY, false)];
        match p.range {
            Range::Finite => c.extend([(-1e6, true), (0.0, true)]),
            Range::Positive => {
                // Just above 0, or, where another parameter is bounded by
                // this one (m_f <= m0, t_tr <= t_a), down to that one.
                let floor = REAL
                    .iter()
                    .find(|q| q.range.bound() == Some(p.name))
                    .map_or(1e-300, |q| (q.get)(d));
                c.extend([(0.0, false), (-1e-300, false), (floor, true)])
            }
            Range::NonNegative => c.extend([(0.0, true), (-1e-300, false)]),
            Range::Open { min, max, .. } => c.extend([
                (min, false),
                (max, false),
                (0.99 * max, true),
                (0.99 * min, true),
            ]),
            Range::PositiveAtMost(b) => {
                let b = d.get(b).unwrap();
                c.extend([(0.0, false), (b, true), (b * (1.0 + 1e-15), false)])
            }
            Range::NonNegativeAtMost(b) => {
                let b = d.get(b).unwrap();
                c.extend([
                    (0.0, true),
                    (-1e-300, false),
                    (b, true),
                    (b * (1.0 + 1e-15), false),
                ])
            }
        }
        c
    };
    let group = |p: &Parameters| -> Result<(), rocket_guidance::InvalidParameter> {
        p.launch.validate()?;
        p.vehicle.validate()?;
        p.solver.validate()?;
        p.factors.apply(&aero, &mass)?;
        rocket_guidance::params::G.check(p.g, f64::NAN)
    };
    let mut checked = 0;
    for r in &REAL {
        let d = Parameters::default();
        for (v, ok) in cases(r, &d) {
            let mut p = d;
            (r.set)(&mut p, v);
            for (how, result) in [("validate", p.validate()), ("group", group(&p))] {
                match (ok, result) {
                    (true, Ok(())) => {}
                    (false, Err(e)) => {
                        assert_eq!(e.name, r.name, "{how}: {} = {v}", r.name);
                        assert!(e.to_string().contains(&format!("{} = {v}", r.name)), "{e}");
                    }
                    (ok, res) => panic!("{how}: {} = {v}: expected ok = {ok}, got {res:?}", r.name),
                }
            }
            // A model is built exactly when the value is accepted (the run
            // itself may still fail later, for physical reasons).
            assert_eq!(p.build(&aero, &mass).is_ok(), ok, "{} = {v}", r.name);
            checked += 1;
        }
        // The flag unit of the command line does not change the range.
        assert!(r.flag_unit == FlagUnit::Si || r.name == "theta");
    }
    assert!(checked > 80);
}

/// A table the flight leaves on one side only (above, during the burn): the
/// warning still comes, with nothing below.
#[test]
fn leaving_the_mach_range_on_one_side_is_warned() {
    let (full, _) = example_tables();
    let mut cut = full.clone();
    cut.rows.retain(|r| (1.0..=2.75).contains(&r[0]));
    let m = model(&Parameters::paper_example(23_000.0), &cut);
    let tr = run(&m, 1e-3, 25.0);
    let d = &tr.diagnostics;
    let above = tr.samples.iter().filter(|s| s.mach > 2.75).count() as u64;
    assert_eq!((d.mach_below, d.mach_above), (0, above));
    let w = d.warnings(&m);
    assert_eq!(w.len(), 1);
    assert!(
        w[0].contains(&format!("at {above} points (0 below, {above} above")),
        "{}",
        w[0]
    );
}

/// The first step of the pitching launch against an independent step:
/// classical RK4 (the same order and stage times as Gill's variant) of
/// ẋ = V, V̇ = (13.b) with α(t) = α0 + q0 t + ε0 t²/2 at the stages, the
/// launch's Taylor expansion, which is what the startup prediction must use.
/// Without q0 in the prediction V(Δt) moves by ~1e-6 m/s, without ε0 by
/// ~1e-9; RK4 and Gill differ by ~1e-13 here.
#[test]
fn the_first_step_predicts_alpha_from_q0_and_eps0() {
    let m = launched_pitching();
    let dt = 1e-3;
    let g = Guidance::new(m.clone(), SolverOptions::default()).unwrap();
    let a0 = g.current().alpha;
    let mut g1 = g.clone();
    g1.step_to(dt, |_| {}).unwrap();
    let s1 = *g1.current();
    let alpha = |t: f64| a0 + Q0 * t + 0.5 * EPS0 * t * t;
    let f = |t: f64, x: f64, v: f64| -> (f64, f64) {
        let k = m.conditions(t, x, v, Stage::Powered).unwrap();
        (v, m.v_dot(&k, alpha(t)))
    };
    let (x, v) = (0.0, 900.0);
    let (k1x, k1v) = f(0.0, x, v);
    let (k2x, k2v) = f(0.5 * dt, x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    let (k3x, k3v) = f(0.5 * dt, x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    let (k4x, k4v) = f(dt, x + dt * k3x, v + dt * k3v);
    let v1 = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    let x1 = x + dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    assert!(
        (s1.v - v1).abs() < 1e-10,
        "V {} vs {v1}: {:e}",
        s1.v,
        s1.v - v1
    );
    assert!((s1.x - x1).abs() < 1e-12, "x {} vs {x1}", s1.x);
}
