//! A motor's thrust curve in the law (docs/equations.md, "A motor's thrust
//! curve"): the notional progressive-regressive motor `data/motor.eng`
//! flown by the independent forward simulation of `common::plant` (DOP853 on
//! the plant's force balance) with the law's β; a curve constant at T0 up to
//! t_a is the paper's law with t_tr = 0 to the bit; the grid lands on every
//! point of the curve; and bad motor files are refused with their line.

mod common;

use common::{example_model, plant, run};
use rocket_guidance::model::FlightModel;
use rocket_guidance::motor::ThrustCurve;
use rocket_guidance::params::Parameters;
use rocket_guidance::tables::{parse_eng, parse_thrust};
use std::sync::Arc;

const MOTOR: &str = include_str!("../../data/motor.eng");

fn with_motor() -> Arc<FlightModel> {
    let (table, header) = parse_eng(MOTOR, "motor.eng").unwrap();
    assert_eq!(header.name, "RG-PR64");
    assert_eq!(header.propellant_mass, 200.0);
    let model = Arc::unwrap_or_clone(example_model(23_000.0, 1.0));
    Arc::new(model.with_thrust_curve(ThrustCurve::new(&table)).unwrap())
}

#[test]
fn the_command_with_a_motor_curve_flies_the_line() {
    let model = with_motor();
    let tr = run(&model, 1e-3, 25.0);
    assert!(tr.error.is_none(), "{:?}", tr.error);
    // The grid lands on every point of the curve.
    for t in [0.05, 0.5, 1.0, 1.5, 2.0, 2.5, 2.8, 3.0] {
        assert!(tr.samples.iter().any(|s| s.t == t), "no point at {t} s");
    }
    let f = plant::fly(&model, &tr);
    // The same rocket flown with the command of the paper's constant
    // thrust (to 5 s: beyond, its along-track drift outgrows the test
    // geometry's search for the foot): the curve matters.
    let paper = example_model(23_000.0, 1.0);
    let blind = plant::fly(&model, &run(&paper, 1e-3, 5.0));
    println!(
        "motor.eng: max deviation {:.3e} m, |d alpha| {:.3e} rad, |dV| {:.3e} m/s; the T0 law's command {:.2} m",
        f.max_deviation, f.max_alpha_error, f.max_speed_error, blind.max_deviation
    );
    assert!(f.max_deviation < 5e-3, "{} m", f.max_deviation);
    assert!(f.max_alpha_error < 1e-5, "{} rad", f.max_alpha_error);
    assert!(blind.max_deviation > 0.5, "{} m", blind.max_deviation);
}

/// The mass by the impulse: m0 − (m0 − m_f) I(t)/I(t_b), with I by hand
/// from the file's points (trapezoids, 64 825 N·s in all).
#[test]
fn the_mass_falls_with_the_impulse() {
    let model = with_motor();
    let v = &model.vehicle;
    assert_eq!(v.burn_time(), 3.0);
    let c = v.thrust_curve().unwrap();
    assert!(
        (c.total_impulse() - 64_825.0).abs() < 1e-8,
        "{}",
        c.total_impulse()
    );
    // I(1.25) = 450 + 8775 + 11 625 + 0.25 (25 500 + 26 750)/2 = 27 381.25 N·s.
    let (m, thrust) = v.mass_thrust(1.25, v.stage_at(1.25));
    assert!((thrust - 26_750.0).abs() < 1e-9, "{thrust}");
    let want = 600.0 - 200.0 * 27_381.25 / 64_825.0;
    assert!((m - want).abs() < 1e-9, "{m} vs {want}");
    let (m_end, t_end) = v.mass_thrust(3.0, v.stage_at(2.99));
    assert!((m_end - 400.0).abs() < 1e-9 && t_end.abs() < 1e-9);
    assert_eq!(v.mass_thrust(3.5, v.stage_at(3.5)), (400.0, 0.0));
    // The rates: ṁ = −(m0 − m_f) T/I, the piece's slope.
    let ([dm, ddm], [dt, ddt]) = v.mass_thrust_rates(1.25, v.stage_at(1.25));
    assert!((dm + 200.0 * 26_750.0 / 64_825.0).abs() < 1e-9, "{dm}");
    assert!((dt - 5_000.0).abs() < 1e-6 && ddt == 0.0, "{dt}");
    assert!((ddm + 200.0 * 5_000.0 / 64_825.0).abs() < 1e-9, "{ddm}");
}

/// A curve constant at T0 up to t_a is the paper's law with t_tr = 0 to the
/// bit (the impulse in units of the largest thrust: u ≡ 1, I_u(t) = t).
#[test]
fn a_constant_curve_is_the_paper_law_without_tail_off_to_the_bit() {
    let mut p = Parameters::paper_example(23_000.0);
    p.vehicle.t_tr = 0.0;
    let (aero, mass) = rocket_guidance::model::example_tables();
    let law = Arc::new(p.build(&aero, &mass).unwrap());
    let table = parse_thrust("t,T\n0,23000\n3,23000\n", "flat.csv").unwrap();
    let curve = Arc::new(
        p.build(&aero, &mass)
            .unwrap()
            .with_thrust_curve(ThrustCurve::new(&table))
            .unwrap(),
    );
    let (a, b) = (run(&law, 1e-3, 25.0), run(&curve, 1e-3, 25.0));
    assert!(a.error.is_none() && b.error.is_none());
    assert_eq!(a.samples, b.samples);
}

#[test]
fn bad_motor_files_are_refused_with_their_line() {
    let e = parse_eng("; c\nM 1 2 P 1 2 X\n0.1 10\n0.2 x\n0.3 0\n", "m.eng").unwrap_err();
    assert_eq!(e.line, Some(4));
    let e = parse_eng("M 1 2 P 1 2 X\n0.1 10\n0.3 5\n", "m.eng").unwrap_err();
    assert!(e.to_string().contains("ends at 0"), "{e}");
    let e = parse_eng("M 1 2 P\n0.1 10\n0.3 0\n", "m.eng").unwrap_err();
    assert_eq!(e.line, Some(1));
    let e = parse_eng("M 1 2 P 1 2 X\n0.1 10\n0.1 0\n", "m.eng").unwrap_err();
    assert!(e.to_string().contains("increase"), "{e}");
    let e = parse_thrust("t,T\n0.5,10\n1,0\n", "c.csv").unwrap_err();
    assert!(e.to_string().contains("t = 0"), "{e}");
    let e = parse_thrust("t,T\n0,10\n1,-1\n", "c.csv").unwrap_err();
    assert_eq!((e.line, e.column.as_deref()), (Some(3), Some("T")));
    // A mass table shorter than the burn.
    let long = parse_thrust("t,T\n0,100\n9,100\n", "long.csv").unwrap();
    let e = Arc::unwrap_or_clone(example_model(23_000.0, 1.0))
        .with_thrust_curve(ThrustCurve::new(&long))
        .unwrap_err();
    assert!(
        e.to_string().contains("[0, 9]") && e.to_string().contains("long.csv"),
        "{e}"
    );
}
