//! canardLimit in the law: the closed loop (RocketGuidance's `beta_hold`
//! into RocketPlant's `beta`, the measured state and the loop on, 10 ms)
//! with the real canards stopping at a deflection the law asks to pass for
//! the first half second of the flight. The guidance told of the stop clips
//! `beta` and `beta_hold`, holds the loop's integral and warns once; it
//! recovers the line after the stop without the overshoot an integral grown
//! meanwhile would give, against the same loop not told of it.

use fmi_unit::{Log, Model, Status, StepOutcome};
use rocket_guidance_fmu::{RocketGuidance, vr};
use rocket_plant_unit::RocketPlant;
use std::cell::RefCell;

mod common;
use common::resources;

/// Collects the warnings.
#[derive(Default)]
struct Warnings(RefCell<Vec<String>>);

impl Log for Warnings {
    fn enabled(&self, category: &str) -> bool {
        category == "logStatusWarning"
    }
    fn log(&self, status: Status, _: &str, message: &str) {
        if status == Status::Warning {
            self.0.borrow_mut().push(message.to_string());
        }
    }
}

/// The deflection the canards stop at: the law's β starts at 0.0424 rad and
/// falls below this at 0.3 s (the paper's example at 23 kN), 0.5 s in the loop
/// that asks for more to correct what the stop left.
const STOP: f64 = 0.0405;
const H: f64 = 0.01;

struct Flight {
    t: Vec<f64>,
    deviation: Vec<f64>,
    beta_hold: Vec<f64>,
    law_beyond_until: f64,
    warnings: Vec<String>,
}

/// 6 s of the closed loop; the plant's canards stop at [`STOP`], the
/// guidance knows it (`told`) or not.
fn fly(told: bool, integral: bool) -> Flight {
    let res = resources();
    let log = Warnings::default();
    let mut g = RocketGuidance::new();
    g.set_integer(vr::STATE_SOURCE, 2);
    g.set_integer(vr::LINE_FEEDBACK, 2);
    if told {
        g.set_real(vr::CANARD_LIMIT, STOP);
    }
    if !integral {
        g.set_real(vr::LINE_INTEGRAL, 0.0);
    }
    g.exit_initialization(0.0, Some(&res), &log).unwrap();
    let mut p = RocketPlant::new();
    p.set_real(rocket_plant_unit::vr::CANARD_LIMIT, STOP);
    p.exit_initialization(0.0, Some(&res), &log).unwrap();
    use rocket_plant_unit::vr as pv;
    let mut f = Flight {
        t: Vec::new(),
        deviation: Vec::new(),
        beta_hold: Vec::new(),
        law_beyond_until: 0.0,
        warnings: Vec::new(),
    };
    let mut t = 0.0;
    for _ in 0..600 {
        let (x, v, dev, gamma) = (
            p.get_real(pv::X),
            p.get_real(pv::V),
            p.get_real(pv::DEVIATION),
            p.get_real(pv::GAMMA),
        );
        f.t.push(t);
        f.deviation.push(dev);
        g.set_real(vr::X_IN, x);
        g.set_real(vr::V_IN, v);
        g.set_real(vr::DEVIATION_IN, dev);
        g.set_real(vr::GAMMA_IN, gamma);
        let hold = g.get_real(vr::BETA_HOLD);
        f.beta_hold.push(hold);
        let beyond = g.solver().unwrap().current().beta > STOP;
        if beyond {
            f.law_beyond_until = t;
        }
        // The output says so exactly while the law asks for more (told).
        assert_eq!(g.get_boolean(vr::SATURATED), told && beyond, "t = {t}");
        p.set_real(pv::BETA, hold);
        assert_eq!(g.do_step(t, H, &log), StepOutcome::Done);
        assert_eq!(p.do_step(t, H, &log), StepOutcome::Done);
        t += H;
    }
    f.warnings = log.0.take();
    f
}

/// The largest |deviation| after `from`, and the largest excursion of the
/// sign opposite to the one the stop pushed the rocket to.
fn after(f: &Flight, from: f64, sign: f64) -> (f64, f64) {
    let (mut worst, mut over) = (0.0f64, 0.0f64);
    for (t, d) in f.t.iter().zip(&f.deviation) {
        if *t >= from {
            worst = worst.max(d.abs());
            over = over.max(-sign * d);
        }
    }
    (worst, over)
}

#[test]
fn the_loop_recovers_from_the_stop_without_windup() {
    let told = fly(true, true);
    let blind = fly(false, true);
    // The loop without its integral cannot wind up: the overshoot of its
    // proportional-derivative part alone, for comparison.
    let pd = fly(true, false);
    // The law asks past the stop for about half a second.
    let end = told.law_beyond_until;
    assert!((0.3..0.7).contains(&end), "beyond the stop until {end} s");
    // Told: the command never passes the stop, one warning where it starts.
    assert!(
        told.beta_hold.iter().all(|b| b.abs() <= STOP),
        "beta_hold passed the stop"
    );
    assert_eq!(told.warnings.len(), 1, "{:?}", told.warnings);
    assert!(
        told.warnings[0].contains("canardLimit"),
        "{:?}",
        told.warnings
    );
    assert!(blind.warnings.is_empty(), "{:?}", blind.warnings);
    assert!(blind.beta_hold.iter().any(|b| b.abs() > STOP));
    // The stop pushed the rocket off the line (less deflection than the
    // law asked: less lift); the peak, and its sign.
    let (peak, k) = told
        .deviation
        .iter()
        .enumerate()
        .map(|(k, d)| (d.abs(), k))
        .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a });
    let sign = told.deviation[k].signum();
    let (left_told, _) = after(&told, end + 2.0, sign);
    let (left_blind, _) = after(&blind, end + 2.0, sign);
    let (_, over_told) = after(&told, end, sign);
    let (_, over_blind) = after(&blind, end, sign);
    let (_, over_pd) = after(&pd, end, sign);
    eprintln!(
        "stop until {end:.2} s; peak {peak:.3e} m at {:.2} s; from 2 s after the stop: told {left_told:.2e} m, \
         blind {left_blind:.2e} m; overshoot after the stop: told {over_told:.2e} m, blind {over_blind:.2e} m, \
         no integral {over_pd:.2e} m",
        told.t[k]
    );
    assert!(peak > 1e-2, "the stop did not push the rocket off: {peak}");
    // Recovered within 2 s of the stop's end.
    assert!(left_told <= 0.2 * peak, "{left_told} of a {peak} peak");
    // The integral held during the stop: less overshoot than the loop that
    // integrated through it. What remains above the loop without integral
    // is the integral charging during the recovery itself (conditional
    // integration holds it only while clipped).
    assert!(over_told <= 0.8 * over_blind, "{over_told} vs {over_blind}");
    assert!(over_told <= 0.35 * peak, "{over_told} of a {peak} peak");
}

/// A negative or non-finite canardLimit is refused at the end of
/// initialization, by name; 0 is none.
#[test]
fn a_bad_limit_is_refused_by_name() {
    let res = resources();
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        let mut g = RocketGuidance::new();
        g.set_real(vr::CANARD_LIMIT, bad);
        let e = g
            .exit_initialization(0.0, Some(&res), &Warnings::default())
            .unwrap_err();
        assert!(e.to_string().contains("canardLimit"), "{e}");
    }
    let mut g = RocketGuidance::new();
    g.set_real(vr::CANARD_LIMIT, 0.0);
    assert!(
        g.exit_initialization(0.0, Some(&res), &Warnings::default())
            .is_ok()
    );
}
