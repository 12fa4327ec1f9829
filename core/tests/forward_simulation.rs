//! The command law, flown: an independent forward simulation driven by the
//! computed β(t) must stay on the commanded line.
//!
//! The bounds: at Δt = 1 ms the solver's α is second-order accurate with an
//! error of about 2e-7 rad (tests/convergence.rs), which, acting as a lateral
//! acceleration qd S C_L^α δα / m ≈ 1e-4 m/s² for a fraction of a second after
//! each excitation (t = 0 and the breakpoints), gives deviations of the order of
//! a tenth of a millimetre to a millimetre. Measured (DOP853 at rtol = atol =
//! 1e-11, whose own error is part of it): 2e-5, 3e-5 and 1.7e-4 m. We allow
//! 2 mm. A sign error or a wrong term in (10)-(12) gives metres within seconds
//! (see the second test).

mod common;

use common::{THRUSTS, curved_model, example_model, plant, run};

#[test]
fn the_rocket_stays_on_the_line_for_the_three_thrusts() {
    for thrust in THRUSTS {
        let model = example_model(thrust, 1.0);
        let tr = run(&model, 1e-3, 25.0);
        assert!(tr.error.is_none(), "{:?}", tr.error);
        let f = plant::fly(&model, &tr);
        println!(
            "T0 = {thrust:>6} N: max deviation {:.3e} m, max |gamma - theta| {:.3e} rad, \
             max |d alpha| {:.3e} rad, max |dV| {:.3e} m/s, max |dx| {:.3e} m ({} DOP853 evaluations)",
            f.max_deviation,
            f.max_gamma_error,
            f.max_alpha_error,
            f.max_speed_error,
            f.max_along_error,
            f.evaluations
        );
        assert!(f.max_deviation < 2e-3, "deviation {} m", f.max_deviation);
        assert!(
            f.max_gamma_error < 1e-7,
            "flight-path error {} rad",
            f.max_gamma_error
        );
        assert!(
            f.max_alpha_error < 1e-6,
            "incidence error {} rad",
            f.max_alpha_error
        );
        assert!(
            f.max_speed_error < 1e-3,
            "speed error {} m/s",
            f.max_speed_error
        );
    }
}

/// The check has teeth: the same flight with β off by 1 % leaves the line by
/// metres.
#[test]
fn a_wrong_command_leaves_the_line() {
    let model = example_model(23_000.0, 1.0);
    let mut tr = run(&model, 1e-3, 25.0);
    for s in &mut tr.samples {
        s.beta *= 1.01;
    }
    let f = plant::fly(&model, &tr);
    println!("beta x 1.01: max deviation {:.3} m", f.max_deviation);
    assert!(
        f.max_deviation > 1.0,
        "deviation only {} m",
        f.max_deviation
    );
}

/// The curved path (the paper's deferred case): the command computed on the
/// example pitch-over (25° to 15° over 8 km, then the line) flies it. The
/// deviation is the normal distance from the path, measured with the test's
/// own geometry (common::plant::RefPath), and γ is compared with θ at the
/// foot of the normal. Bounds from the issue: 1 mm and 1e-6 rad.
#[test]
fn the_rocket_flies_the_curved_path_for_the_three_thrusts() {
    for thrust in THRUSTS {
        let model = curved_model(thrust, 1.0);
        let tr = run(&model, 1e-3, 25.0);
        assert!(tr.error.is_none(), "{:?}", tr.error);
        assert!(
            tr.samples.iter().any(|s| s.kappa.abs() > 3e-5),
            "the path curves"
        );
        let f = plant::fly(&model, &tr);
        println!(
            "curved, T0 = {thrust:>6} N: max deviation {:.3e} m, max |gamma - theta(s)| {:.3e} rad, \
             max |d alpha| {:.3e} rad, max |dV| {:.3e} m/s, max |ds| {:.3e} m",
            f.max_deviation,
            f.max_gamma_error,
            f.max_alpha_error,
            f.max_speed_error,
            f.max_along_error,
        );
        assert!(f.max_deviation <= 1e-3, "deviation {} m", f.max_deviation);
        assert!(
            f.max_gamma_error <= 1e-6,
            "flight-path error {} rad",
            f.max_gamma_error
        );
        // Measured: 1.7e-7, 4.6e-7, 1.5e-6 rad (the pitch-over's α̈ is
        // larger than the line's; the error is the method's O(Δt²)).
        assert!(
            f.max_alpha_error < 3e-6,
            "incidence error {} rad",
            f.max_alpha_error
        );
        assert!(
            f.max_speed_error < 1e-3,
            "speed error {} m/s",
            f.max_speed_error
        );
        assert!(
            f.max_along_error < 1e-3,
            "arc-length error {} m",
            f.max_along_error
        );
    }
}

/// On the curve too, β off by 1 % leaves the path by metres.
#[test]
fn a_wrong_command_leaves_the_curved_path() {
    let model = curved_model(23_000.0, 1.0);
    let mut tr = run(&model, 1e-3, 25.0);
    for s in &mut tr.samples {
        s.beta *= 1.01;
    }
    let f = plant::fly(&model, &tr);
    println!(
        "curved, beta x 1.01: max deviation {:.3} m",
        f.max_deviation
    );
    assert!(
        f.max_deviation > 1.0,
        "deviation only {} m",
        f.max_deviation
    );
}
