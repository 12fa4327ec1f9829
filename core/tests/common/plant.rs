//! An independent forward simulation of the rocket, for verification only.
//!
//! The equations of motion are the library's `plant` module: a planar rigid
//! body (X, Z, V, γ, ϑ, q) written from the force and moment balance, not from
//! the solver's rearranged formulas; it shares only the look-ups (atmosphere,
//! aero table, mass and thrust) with the guidance. Here it is integrated by an
//! independent, high-order integrator, the `ode_solvers` crate's DOP853
//! (Dormand-Prince 8(5,3)), driven by β(t), the command computed by the solver,
//! splined (not-a-knot cubic) through its grid values within each stage.

use ode_solvers::{Dop853, System, Vector6};
use rocket_guidance::guidance::Trajectory;
use rocket_guidance::model::Model;
use rocket_guidance::spline::Spline;
use rocket_guidance::vehicle::Stage;

const RTOL: f64 = 1e-11;

struct Rocket<'a> {
    model: &'a Model,
    stage: Stage,
    beta: &'a Spline<1>,
}

impl System<f64, Vector6<f64>> for Rocket<'_> {
    fn system(&self, t: f64, y: &Vector6<f64>, dy: &mut Vector6<f64>) {
        let s = [y[0], y[1], y[2], y[3], y[4], y[5]];
        let beta = self.beta.eval(t).0[0];
        let d = rocket_guidance::plant::derivatives(self.model, self.stage, t, &s, beta, 1.0)
            .expect("the flight stays inside the model's range");
        for i in 0..6 {
            dy[i] = d[i];
        }
    }
}

/// What the forward simulation found.
#[derive(Debug, Clone, Copy)]
pub struct Flight {
    /// Largest |perpendicular distance from the line|, m.
    pub max_deviation: f64,
    /// Largest |γ − θ|, rad.
    pub max_gamma_error: f64,
    /// Largest |α_plant − α_guidance| at the grid points, rad.
    pub max_alpha_error: f64,
    /// Largest |V_plant − V_guidance|, m/s.
    pub max_speed_error: f64,
    /// Largest |distance along the line − x_guidance|, m.
    pub max_along_error: f64,
    /// DOP853 function evaluations.
    pub evaluations: u64,
}

/// Flies the rocket with the command β(t) of `tr` from the launch state of
/// `model`, comparing with the guidance at every grid point.
pub fn fly(model: &Model, tr: &Trajectory) -> Flight {
    let l = model.launch;
    let (sin_t, cos_t) = (l.theta.sin(), l.theta.cos());
    let s0 = &tr.samples[0];
    let mut y = Vector6::new(
        l.x0 * cos_t,
        model.altitude(l.x0),
        l.v0,
        l.theta,
        l.theta + s0.alpha,
        l.q0,
    );
    let mut out = Flight {
        max_deviation: 0.0,
        max_gamma_error: 0.0,
        max_alpha_error: 0.0,
        max_speed_error: 0.0,
        max_along_error: 0.0,
        evaluations: 0,
    };
    // Split the samples at the stage changes: each stage's β is one spline.
    let mut start = 0;
    while start + 1 < tr.samples.len() {
        let stage = tr.samples[start + 1].stage;
        let mut end = start + 1;
        while end + 1 < tr.samples.len() && tr.samples[end + 1].stage == stage {
            end += 1;
        }
        let seg = &tr.samples[start..=end];
        assert!(
            seg.len() >= 4,
            "a stage needs at least 4 grid points for the β spline"
        );
        let t: Vec<f64> = seg.iter().map(|s| s.t).collect();
        let b: Vec<[f64; 1]> = seg.iter().map(|s| [s.beta]).collect();
        let beta = Spline::new(&t, &b);
        // β is a cubic on each grid interval, with jumps in its third derivative
        // at the knots: integrate interval by interval, so that DOP853 never
        // steps across a knot.
        for (i, g) in seg.iter().enumerate().skip(1) {
            let mut solver = Dop853::from_param(
                Rocket {
                    model,
                    stage,
                    beta: &beta,
                },
                t[i - 1],
                t[i],
                t[i] - t[i - 1],
                y,
                RTOL,
                RTOL,
                0.9,
                0.0,
                0.333,
                6.0,
                t[i] - t[i - 1],
                t[i] - t[i - 1],
                100_000,
                1000,
                ode_solvers::dop_shared::OutputType::Sparse,
            );
            let stats = solver.integrate().expect("DOP853 integrates the flight");
            out.evaluations += stats.num_eval as u64;
            y = *solver.y_out().last().expect("an end point");
            let dev = -(y[0] - l.x0 * cos_t) * sin_t + (y[1] - model.altitude(l.x0)) * cos_t;
            let along =
                l.x0 + (y[0] - l.x0 * cos_t) * cos_t + (y[1] - model.altitude(l.x0)) * sin_t;
            out.max_deviation = out.max_deviation.max(dev.abs());
            out.max_gamma_error = out.max_gamma_error.max((y[3] - l.theta).abs());
            out.max_alpha_error = out.max_alpha_error.max((y[4] - y[3] - g.alpha).abs());
            out.max_speed_error = out.max_speed_error.max((y[2] - g.v).abs());
            out.max_along_error = out.max_along_error.max((along - g.x).abs());
        }
        start = end;
    }
    out
}
