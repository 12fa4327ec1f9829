//! Shared test helpers: the paper's example runs and an independent forward
//! simulation of the rocket.
#![allow(dead_code)]

pub mod plant;

use rocket_guidance::guidance::{Guidance, SolverOptions, Trajectory};
use rocket_guidance::model::{Factors, Model};
use std::sync::Arc;

/// The paper's three thrusts, N.
pub const THRUSTS: [f64; 3] = [23_000.0, 50_000.0, 100_000.0];

/// The example model with thrust `thrust` and the C_L^β column scaled.
pub fn example_model(thrust: f64, clb_scale: f64) -> Arc<Model> {
    let factors = Factors {
        clb: clb_scale,
        ..Factors::default()
    };
    Arc::new(Model::paper_example_with(thrust, factors).unwrap())
}

/// The paper's method on `model` to `t_final` with step `dt`.
pub fn run(model: &Arc<Model>, dt: f64, t_final: f64) -> Trajectory {
    let opts = SolverOptions {
        dt,
        ..Default::default()
    };
    Guidance::new(model.clone(), opts).unwrap().run(t_final)
}

/// [`run`] with the fixed-point iteration taken to rounding (tolerance
/// 1e-16 rad): for measurements of the discretization error that reach below
/// the default tolerance of 1e-12 rad.
pub fn run_to_rounding(model: &Arc<Model>, dt: f64, t_final: f64) -> Trajectory {
    let mut opts = SolverOptions {
        dt,
        ..Default::default()
    };
    opts.iteration.tolerance = 1e-16;
    Guidance::new(model.clone(), opts).unwrap().run(t_final)
}
