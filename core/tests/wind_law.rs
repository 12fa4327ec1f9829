//! The law in a known wind (docs/equations.md, "The law in a known wind"):
//! the command computed through a wind profile, flown by the independent
//! forward simulation of `common::plant` (the plant's force balance in the
//! air-relative velocity, DOP853) through the same wind, stays on the line;
//! the still-air command flown through it does not; and a wind of zeros is
//! still air to the bit.

mod common;

use common::{THRUSTS, example_model, plant, run};
use rocket_guidance::guidance::{Guidance, SolverOptions};
use rocket_guidance::model::FlightModel;
use rocket_guidance::tables::parse_wind;
use rocket_guidance::wind::WindProfile;
use std::sync::Arc;

/// A headwind growing to 10 m/s at 1 km (the shear the issue names, turning
/// to a tailwind above 3 km) with 3 m/s of vertical wind, smooth in h and
/// tabulated above the flight (beyond its last row the profile is held: a
/// kink the body cannot follow without a transient).
const SHEAR: &str = "h,w_x,w_z\n0,0,3\n500,-6,3\n1000,-10,3\n2000,-4,2\n3000,4,1\n6000,8,0\n12000,10,0\n30000,12,0\n";

fn shear() -> WindProfile {
    WindProfile::new(&parse_wind(SHEAR, "shear.csv").unwrap())
}

fn in_wind(thrust: f64, wind: WindProfile) -> Arc<FlightModel> {
    Arc::new(Arc::unwrap_or_clone(example_model(thrust, 1.0)).with_wind(wind))
}

#[test]
fn the_command_in_a_wind_flies_the_line_in_that_wind() {
    for thrust in THRUSTS {
        let model = in_wind(thrust, shear());
        let tr = run(&model, 1e-3, 25.0);
        assert!(tr.error.is_none(), "{:?}", tr.error);
        let f = plant::fly_in(&model, &tr, &shear());
        println!(
            "T0 = {thrust:>6} N: in the wind, max deviation {:.3e} m, |d alpha| {:.3e} rad, \
             |dV| {:.3e} m/s",
            f.max_deviation, f.max_alpha_error, f.max_speed_error
        );
        assert!(f.max_deviation < 2e-3, "deviation {} m", f.max_deviation);
        assert!(
            f.max_alpha_error < 1e-6,
            "incidence {} rad",
            f.max_alpha_error
        );
        assert!(f.max_speed_error < 1e-3, "speed {} m/s", f.max_speed_error);
    }
}

/// The check's teeth: the still-air command flown through the wind leaves
/// the line by metres (within 12 s: beyond, the along-track drift outgrows
/// the test geometry's search for the foot).
#[test]
fn the_still_air_command_leaves_the_line_in_the_wind() {
    let still = example_model(23_000.0, 1.0);
    let blind = plant::fly_in(&still, &run(&still, 1e-3, 12.0), &shear());
    println!(
        "the still-air command in the wind: {:.3} m",
        blind.max_deviation
    );
    assert!(blind.max_deviation > 1.0, "blind {} m", blind.max_deviation);
}

#[test]
fn a_wind_of_zeros_is_still_air_to_the_bit() {
    let zeros = "h,w_x,w_z\n0,0,0\n1000,0,0\n2000,0,0\n3000,0,0\n";
    let model = in_wind(
        23_000.0,
        WindProfile::new(&parse_wind(zeros, "z.csv").unwrap()),
    );
    let a = run(&model, 1e-3, 25.0);
    let b = run(&example_model(23_000.0, 1.0), 1e-3, 25.0);
    assert_eq!(a.samples, b.samples);
}

/// The measured wind held over the flight equals a profile constant at it
/// (the two enter the same sum): from the same saved state at 1 s, the two
/// solvers continue to the same command.
#[test]
fn a_measured_wind_is_a_constant_profile() {
    let w = [4.0, -2.5];
    let rows = format!(
        "h,w_x,w_z\n0,{0},{1}\n1e4,{0},{1}\n2e4,{0},{1}\n3e4,{0},{1}\n",
        w[0], w[1]
    );
    let model = in_wind(
        23_000.0,
        WindProfile::new(&parse_wind(&rows, "c.csv").unwrap()),
    );
    let mut profile = Guidance::new(model, SolverOptions::default()).unwrap();
    profile.step_to(1.0, |_| {}).unwrap();
    let mut gust = Guidance::new(example_model(23_000.0, 1.0), SolverOptions::default()).unwrap();
    gust.restore(profile.save()).unwrap();
    gust.set_gust(w).unwrap();
    assert_eq!(gust.gust(), w);
    profile.step_to(6.0, |_| {}).unwrap();
    gust.step_to(6.0, |_| {}).unwrap();
    let (a, b) = (profile.current(), gust.current());
    assert_eq!(a.t, b.t);
    assert!((a.beta - b.beta).abs() < 1e-12, "{} vs {}", a.beta, b.beta);
    assert!(
        (a.alpha - b.alpha).abs() < 1e-12,
        "{} vs {}",
        a.alpha,
        b.alpha
    );
    // The wind moved the command: the comparison compares something.
    let mut still = Guidance::new(example_model(23_000.0, 1.0), SolverOptions::default()).unwrap();
    still.restore(gust.save()).unwrap();
    still.set_gust([0.0; 2]).unwrap();
    let before = *still.current();
    still.step_to(7.0, |_| {}).unwrap();
    gust.step_to(7.0, |_| {}).unwrap();
    assert!(
        (still.current().beta - gust.current().beta).abs() > 1e-4,
        "{before:?}"
    );
    assert!(gust.set_gust([f64::NAN, 0.0]).is_err());
    assert_eq!(gust.gust(), w, "a refused wind changes nothing");
}

/// The naive formulation has no wind's terms: it refuses a model with a
/// wind profile, by the table's name, rather than fly it as still air.
#[test]
fn the_naive_method_refuses_a_wind() {
    let model = in_wind(23_000.0, shear());
    let tr = rocket_guidance::guidance::naive::run(&model, &SolverOptions::default(), 1.0);
    let e = tr.error.expect("refused");
    assert!(
        e.to_string().contains("windTable") && e.to_string().contains("shear.csv"),
        "{e}"
    );
    assert!(tr.samples.is_empty());
    let still = example_model(23_000.0, 1.0);
    assert!(
        rocket_guidance::guidance::naive::run(&still, &SolverOptions::default(), 1.0)
            .error
            .is_none()
    );
}
