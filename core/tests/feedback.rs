//! The loop on the measured deviation ([`rocket_guidance::guidance::steer`]),
//! closed around the forward-simulated rocket ([`rocket_guidance::plant`])
//! without FMI: at each communication point of H the guidance measures the
//! plant (deviation, flight-path angle, foot of the normal; x and V), steps
//! over H, and the plant flies the mean of the command over that step (the
//! impulse the FMU's `beta_hold` delivers, here without its one-step delay:
//! the FMU's masters are tested in fmu-test/). The rocket is the guidance's
//! model with one error at a time.

use rocket_guidance::guidance::steer::{LineFeedback, Measurement};
use rocket_guidance::guidance::{Guidance, ImpulseMeter, SolverOptions};
use rocket_guidance::model::FlightModel;
use rocket_guidance::params::Factors;
use rocket_guidance::plant::Plant;
use std::sync::Arc;

const THRUSTS: [f64; 3] = [23_000.0, 50_000.0, 100_000.0];

/// Max |deviation| over 25 s and max |β|.
fn fly(
    thrust: f64,
    thrust_factor: f64,
    factors: Factors,
    feedback: Option<LineFeedback>,
    h: f64,
) -> (f64, f64) {
    let nominal = Arc::new(FlightModel::paper_example(thrust).unwrap());
    let real = Arc::new(FlightModel::paper_example_with(thrust, factors).unwrap());
    let opts = SolverOptions::default();
    let mut g = Guidance::new(nominal.clone(), opts).unwrap();
    let alpha0 = g.current().alpha;
    let mut p = Plant::new(real, thrust_factor, opts.dt, alpha0).unwrap();
    let n = (25.0 / h).round() as usize;
    let (mut dev, mut beta) = (0.0f64, 0.0f64);
    for k in 0..n {
        let o = p.outputs();
        dev = dev.max(o.deviation.abs());
        g.set_position_speed(o.x, o.v).unwrap();
        if let Some(f) = &feedback {
            let m = Measurement {
                deviation: o.deviation,
                gamma: o.gamma,
                x: o.x,
            };
            g.steer(f, m, h).unwrap();
        }
        let s = *g.current();
        let mut meter = ImpulseMeter::new(s.t, s.beta);
        g.step_to((k + 1) as f64 * h, |s| {
            meter.add(s.t, s.beta);
            beta = beta.max(s.beta.abs());
        })
        .unwrap();
        p.step_to((k + 1) as f64 * h, meter.finish().mean(s.beta))
            .unwrap();
    }
    (dev.max(p.outputs().deviation.abs()), beta)
}

/// The model errors of the findings, with the bound the loop must hold
/// each to. The paper's law alone (feedback off) exceeds every bound: that
/// is asserted too, so a loop that does nothing fails. J × 1.05 barely moves
/// the open loop (0.6-2.5 mm), so its bound is below that, not the 0.5 m of
/// the aerodynamic errors.
fn cases() -> [(&'static str, f64, Factors, f64); 6] {
    let f = Factors::default();
    [
        ("thrustFactor 0.95", 0.95, f, 0.1),
        ("thrustFactor 1.05", 1.05, f, 0.1),
        ("cd0Factor 1.10", 1.0, Factors { cd0: 1.10, ..f }, 0.5),
        ("claFactor 0.95", 1.0, Factors { cla: 0.95, ..f }, 0.5),
        ("cmbFactor 0.90", 1.0, Factors { cmb: 0.90, ..f }, 0.5),
        ("JFactor 1.05", 1.0, Factors { j: 1.05, ..f }, 2e-4),
    ]
}

#[test]
fn the_loop_holds_the_line_against_each_model_error() {
    let design = Some(LineFeedback::default());
    for thrust in [THRUSTS[0], THRUSTS[2]] {
        for (name, tf, factors, bound) in cases() {
            let (off, _) = fly(thrust, tf, factors, None, 1e-3);
            let (on, beta) = fly(thrust, tf, factors, design, 1e-3);
            println!(
                "T0 = {thrust} N, {name}: max |deviation| {off:.3e} m open, {on:.3e} m closed (max |beta| {beta:.4} rad)"
            );
            assert!(
                off > bound,
                "{thrust} {name}: the open loop stays within {bound} m ({off:.3e})"
            );
            assert!(on <= bound, "{thrust} {name}: {on:.3e} m > {bound} m");
        }
    }
}

/// At a 10 ms communication step, the worst two errors, at the middle thrust.
#[test]
fn the_loop_holds_at_a_10_ms_step() {
    let design = Some(LineFeedback::default());
    for (name, tf, factors, bound) in [cases()[1], cases()[4]] {
        let (on, _) = fly(THRUSTS[1], tf, factors, design, 1e-2);
        println!("H = 10 ms, {name}: {on:.3e} m");
        assert!(on <= bound, "{name}: {on:.3e} m > {bound} m");
    }
}

/// On the perfect model the loop has only the sampling's error to correct
/// (the open loop's 1.7e-5 m here, from holding the mean over each step):
/// it takes it down (measured 4.5e-7 m), it adds none.
#[test]
fn on_the_perfect_model_the_loop_changes_nothing() {
    let (off, _) = fly(THRUSTS[0], 1.0, Factors::default(), None, 1e-3);
    let (on, _) = fly(
        THRUSTS[0],
        1.0,
        Factors::default(),
        Some(LineFeedback::default()),
        1e-3,
    );
    assert!(off < 1e-4, "{off:.3e}");
    assert!(on < off / 10.0, "{off:.3e} {on:.3e}");
}

/// A state saved with the loop closed continues bit for bit, and a bad
/// measurement is refused with the variable's name, changing nothing.
#[test]
fn a_steered_state_restores_and_bad_measurements_are_refused() {
    let model = Arc::new(FlightModel::paper_example(THRUSTS[0]).unwrap());
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    let design = LineFeedback::default();
    let m = Measurement {
        deviation: 0.02,
        gamma: 0.3,
        x: 0.0,
    };
    g.steer(&design, m, 0.01).unwrap();
    g.step_to(0.5, |_| {}).unwrap();
    let saved = g.save();
    let mut other = g.clone();
    g.step_to(1.0, |_| {}).unwrap();
    other.restore(saved).unwrap();
    other.step_to(1.0, |_| {}).unwrap();
    assert_eq!(g.save(), other.save());
    assert!(g.feedback_curvature() != 0.0);
    for (bad, name) in [
        (
            Measurement {
                deviation: f64::NAN,
                ..m
            },
            "deviation_in",
        ),
        (
            Measurement {
                gamma: f64::INFINITY,
                ..m
            },
            "gamma_in",
        ),
        (Measurement { x: f64::NAN, ..m }, "x_in"),
    ] {
        let before = g.save();
        let e = g.steer(&design, bad, 0.01).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
        assert_eq!(g.save(), before);
    }
}

/// The command is the PID of the measurement: with the rocket on the
/// path's angle (ḋ = 0) and a deviation d, the first command is −k_p d, the
/// second −(k_p d + k_i d H) (the integral of the first step), a climb of
/// the angle adds −k_d V sin(Δγ); the curvature flown is the filter's
/// output over V², the sample's κ on the line.
#[test]
fn the_command_is_the_pid_of_the_measurement() {
    let model = Arc::new(FlightModel::paper_example(THRUSTS[0]).unwrap());
    let theta = model.launch.theta;
    let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
    let design = LineFeedback::default();
    let k = design.gains();
    let (d, h) = (0.1, 0.01);
    let m = Measurement {
        deviation: d,
        gamma: theta,
        x: 0.0,
    };
    assert_eq!(g.feedback_curvature(), 0.0);
    let u1 = g.steer(&design, m, h).unwrap();
    assert_eq!(u1, -k.kp * d);
    g.step_to(h, |_| {}).unwrap();
    let s = *g.current();
    let x = s.x;
    let u2 = g.steer(&design, Measurement { x, ..m }, h).unwrap();
    assert!((u2 - -(k.kp * d + k.ki * d * h)).abs() < 1e-15, "{u2}");
    let dg = 1e-4;
    let u3 = g
        .steer(
            &design,
            Measurement {
                gamma: theta + dg,
                x,
                ..m
            },
            h,
        )
        .unwrap();
    let expected = -(k.kp * d + k.kd * s.v * dg.sin() + k.ki * 2.0 * d * h);
    assert!((u3 - expected).abs() < 1e-12, "{u3} vs {expected}");
    g.step_to(2.0 * h, |_| {}).unwrap();
    let kappa = g.feedback_curvature();
    assert!(
        kappa < 0.0,
        "a deviation to the left is turned right: {kappa}"
    );
    assert!(
        (g.current().kappa - kappa).abs() <= 1e-15 * kappa.abs(),
        "{} vs {kappa}",
        g.current().kappa
    );
    let v = g.save().v;
    assert_eq!(kappa, g.save().steer.filter[2] / (v * v));
}

/// Flying to each of the plant's substep times in turn is the one flight to
/// the target, to the bit, across the thrust breakpoints; and the times are
/// the substep grid (increasing, at most dt apart, ending on the target).
#[test]
fn substep_by_substep_is_the_same_flight() {
    let model = Arc::new(FlightModel::paper_example(50_000.0).unwrap());
    let dt = SolverOptions::default().dt;
    let mut whole = Plant::new(model.clone(), 1.0, dt, 0.01).unwrap();
    let mut pieces = Plant::new(model, 1.0, dt, 0.01).unwrap();
    // Steps of 7.3 ms, so that the breakpoints (2.6 s, 3 s) fall inside some.
    let h = 7.3e-3;
    for k in 0..600 {
        let target = (k + 1) as f64 * h;
        let times = pieces.substep_times(target);
        assert_eq!(*times.last().unwrap(), target);
        let mut prev = pieces.time();
        for &t in &times {
            assert!(t > prev && t - prev <= dt * (1.0 + 1e-9), "{prev} -> {t}");
            prev = t;
            pieces.step_to(t, 0.02).unwrap();
        }
        whole.step_to(target, 0.02).unwrap();
        assert_eq!(whole.state(), pieces.state(), "at {target}");
    }
    assert!(whole.time() > 3.0);
    assert!(pieces.substep_times(pieces.time()).is_empty());
}
