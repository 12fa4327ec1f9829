//! Shared test helpers: the paper's example runs and an independent forward
//! simulation of the rocket.
#![allow(dead_code)]

pub mod plant;

use rocket_guidance::guidance::{Guidance, SolverOptions, Trajectory};
use rocket_guidance::model::{Factors, FlightModel};
use std::sync::Arc;

/// The paper's three thrusts, N.
pub const THRUSTS: [f64; 3] = [23_000.0, 50_000.0, 100_000.0];

/// The example model with thrust `thrust` and the C_L^β column scaled.
pub fn example_model(thrust: f64, clb_scale: f64) -> Arc<FlightModel> {
    let factors = Factors {
        clb: clb_scale,
        ..Factors::default()
    };
    Arc::new(FlightModel::paper_example_with(thrust, factors).unwrap())
}

/// The example path (data/path.csv: a pitch-over from 25° to 15° over 8 km).
pub fn example_path() -> rocket_guidance::path::Path {
    let t = rocket_guidance::tables::parse_path(
        rocket_guidance::params::EXAMPLE_PATH_CSV,
        "data/path.csv",
    )
    .expect("the bundled path is valid");
    rocket_guidance::path::Path::from_table(&t).expect("the bundled path is valid")
}

/// The example model with thrust `thrust` and the C_L^β column scaled, on
/// the example's curved path.
pub fn curved_model(thrust: f64, clb_scale: f64) -> Arc<FlightModel> {
    let (aero, mass) = rocket_guidance::model::example_tables();
    let mut p = rocket_guidance::params::Parameters::paper_example(thrust);
    p.factors.clb = clb_scale;
    Arc::new(p.build_on(&aero, &mass, example_path()).unwrap())
}

/// The paper's method on `model` to `t_final` with step `dt`.
pub fn run(model: &Arc<FlightModel>, dt: f64, t_final: f64) -> Trajectory {
    let opts = SolverOptions {
        dt,
        ..Default::default()
    };
    Guidance::new(model.clone(), opts).unwrap().run(t_final)
}

/// [`run`] with the fixed-point iteration taken to rounding (tolerance
/// 1e-16 rad): for measurements of the discretization error that reach below
/// the default tolerance of 1e-12 rad.
pub fn run_to_rounding(model: &Arc<FlightModel>, dt: f64, t_final: f64) -> Trajectory {
    let mut opts = SolverOptions {
        dt,
        ..Default::default()
    };
    opts.iteration.tolerance = 1e-16;
    Guidance::new(model.clone(), opts).unwrap().run(t_final)
}

/// Eq. (12) written out as in the paper, independently of (17)-(19):
/// `(T* sin α + α C_L^α − G*)(C_m^β − ξ̄ C_L^β cos α)
///   + C_L^β [J* α̈ − α C_m^α − q̄ C_m^q + ξ̄ (α C_L^α cos α + C_D sin α)]`.
pub fn eq12(k: &rocket_guidance::model::Conditions, alpha: f64, q: f64, eps: f64) -> f64 {
    let c = &k.aero;
    let (s, co) = alpha.sin_cos();
    (k.t_star * s + alpha * c.cla - k.g_star) * (c.cmb - k.xi_bar * c.clb * co)
        + c.clb
            * (k.j_star * eps - alpha * c.cma - k.l_2v * q * c.cmq
                + k.xi_bar * (alpha * c.cla * co + k.cd(alpha) * s))
}

/// Largest |α|, |β|, |V| errors of `coarse` against `reference` on the coarse grid.
pub fn errors(coarse: &Trajectory, reference: &Trajectory) -> [f64; 3] {
    let mut e = [0.0f64; 3];
    let mut j = 0;
    for s in &coarse.samples {
        while reference.samples[j].t < s.t {
            j += 1;
        }
        let r = &reference.samples[j];
        assert_eq!(r.t, s.t, "the grids must nest exactly");
        e[0] = e[0].max((s.alpha - r.alpha).abs());
        e[1] = e[1].max((s.beta - r.beta).abs());
        e[2] = e[2].max((s.v - r.v).abs());
    }
    e
}

/// Asserts that sample `s` satisfies eq. (12) on the step Δt = `dt` to the
/// iteration's tolerance: α is within `tol` of the root, and q, ε move with
/// it (b1 = 3/(2Δt), c1 = 2/Δt², eq. 15), so the residual may be
/// |dr/dα| · tol along that line (dominated by C_L^β J* c1), plus rounding.
pub fn assert_eq12(model: &FlightModel, s: &rocket_guidance::guidance::Sample, dt: f64, tol: f64) {
    let k = model.conditions(s.t, s.x, s.v, s.stage).unwrap();
    let r = eq12(&k, s.alpha, s.q, s.eps);
    let line = |d: f64| {
        eq12(
            &k,
            s.alpha + d,
            s.q + 1.5 / dt * d,
            s.eps + 2.0 / (dt * dt) * d,
        )
    };
    let slope = (line(1e-9) - line(-1e-9)) / 2e-9;
    assert!(
        r.abs() < slope.abs() * tol + 1e-11,
        "eq. (12) residual {r} at t = {} (allowed {})",
        s.t,
        slope.abs() * tol
    );
}
