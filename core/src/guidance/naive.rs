//! The naive method, for comparison only: explicit RK4 on the first-order
//! system (13.a)-(13.d), with α̈ from eq. (12) solved for it:
//!
//! ```text
//! α̈ = [ (G* − T* sin α − α C_L^α)(C_m^β − ξ̄ C_L^β cos α) / C_L^β
//!       + α C_m^α + q̄ C_m^q − ξ̄ (α C_L^α cos α + C_D sin α) ] / J*
//! ```
//!
//! C_L^β stands in the denominator: the system is stiff when it is small (the
//! pitch oscillation's frequency grows like 1/√C_L^β, and explicit RK4 is
//! stable only for ωΔt ≲ 2.8) and undefined when it is zero. This is the
//! formulation the paper's method avoids; it is here to show why.
//!
//! On a curved path the same with (12'): G* is G*_κ (in the conditions), the
//! damping term sees the body's pitch rate q + κV, and α̈ = ε − γ̈ with
//! `γ̈ = κ' V² + κ V̇`; the state's q is α̇. Still air only: a model with a
//! wind profile is refused (the comparison is of the formulations, not of
//! the wind's terms).

use super::law;
use super::{Diagnostics, SolverOptions, Trajectory, initial_point, sample};
use crate::error::GuidanceError;
use crate::grid;
use crate::model::FlightModel;
use crate::vehicle::Stage;

/// α̈ from (13.d) at (t, x, V, α, q).
fn alpha_ddot(
    model: &FlightModel,
    stage: Stage,
    t: f64,
    y: [f64; 4],
) -> Result<[f64; 4], GuidanceError> {
    let [x, v, alpha, q] = y;
    let k = model.conditions(t, x, v, stage)?;
    let c = &k.aero;
    if c.clb == 0.0 {
        return Err(GuidanceError::Singular {
            t,
            quantity: "C_L^β",
            value: 0.0,
            why: "the naive formulation (13.d) divides by C_L^β",
        });
    }
    let (sin, cos) = alpha.sin_cos();
    let force = k.g_star - k.t_star * sin - alpha * c.cla;
    let (gd, gdd) = super::path_rates(model, &k, alpha).unwrap_or((0.0, 0.0));
    let eps = (force * (c.cmb - k.xi_bar * c.clb * cos) / c.clb
        + alpha * c.cma
        + k.l_2v * (q + gd) * c.cmq
        - k.xi_bar * (alpha * c.cla * cos + k.cd(alpha) * sin))
        / k.j_star;
    Ok([v, model.v_dot(&k, alpha), q, eps - gdd])
}

/// Runs the naive method from t = 0 to `t_final` on the same grid as the
/// paper's method (`options.dt`, breakpoints, refinement). α0 and β0 are the
/// same as the paper's method's; β at each point from (10).
pub fn run(model: &FlightModel, options: &SolverOptions, t_final: f64) -> Trajectory {
    let mut samples = Vec::new();
    let mut diagnostics = Diagnostics::default();
    let error = (|| -> Result<(), GuidanceError> {
        options.validate()?;
        if !model.wind.is_still() {
            return Err(GuidanceError::Parameter(crate::error::InvalidParameter {
                name: "windTable",
                value: crate::error::ParameterValue::Table(model.wind.source().to_string()),
                expected: "still air: the naive method has no wind's terms".to_string(),
            }));
        }
        let l = model.launch;
        let (k0, sol, beta0, _) = initial_point(model, 0.0, &options.iteration)?;
        samples.push(sample(&k0, sol.alpha, beta0, l.q0, l.eps0, 0, 0.0));
        // The state's rate is α̇: the body's q0 less the path's κV0.
        let gd0 = super::path_rates(model, &k0, sol.alpha).map_or(0.0, |r| r.0);
        let (mut t, mut y) = (0.0, [l.x0, l.v0, sol.alpha, l.q0 - gd0]);
        while let Some(stretch) =
            grid::next_stretch(&model.vehicle, t, t_final, options.dt, options.refinement)
        {
            let stage = stretch.stage;
            for n in 1..=stretch.steps {
                let t1 = stretch.time(n);
                let h = t1 - t;
                let f = |tt: f64, yy: [f64; 4]| alpha_ddot(model, stage, tt, yy);
                let add =
                    |a: [f64; 4], b: [f64; 4], s: f64| std::array::from_fn(|i| a[i] + s * b[i]);
                let k1 = f(t, y)?;
                let k2 = f(t + 0.5 * h, add(y, k1, 0.5 * h))?;
                let k3 = f(t + 0.5 * h, add(y, k2, 0.5 * h))?;
                let k4 = f(t1, add(y, k3, h))?;
                y = std::array::from_fn(|i| {
                    y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                });
                t = t1;
                let dy = f(t, y)?;
                let alpha = y[2];
                if !alpha.is_finite() || alpha.abs() >= options.iteration.alpha_max {
                    return Err(GuidanceError::AlphaOutOfRange {
                        t,
                        alpha,
                        limit: options.iteration.alpha_max,
                    });
                }
                let k = model.conditions(t, y[0], y[1], stage)?;
                let (gd, gdd) = super::path_rates(model, &k, alpha).unwrap_or((0.0, 0.0));
                let (q, eps) = (y[3] + gd, dy[3] + gdd);
                let beta = law::beta(&k, alpha, q, eps)?;
                samples.push(sample(&k, alpha, beta, q, eps, 0, 0.0));
                diagnostics.steps += 1;
            }
        }
        Ok(())
    })()
    .err();
    Trajectory {
        samples,
        diagnostics,
        error,
    }
}
