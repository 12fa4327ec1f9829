//! The paper's step halving, as a procedure over the whole run: repeat the run
//! with Δt halved until two successive runs agree within a tolerance.
//!
//! Two runs are compared on the coarser run's grid (the finer grid contains it
//! exactly, see `grid`) for α, β and V, each difference relative to
//! that quantity's largest magnitude over the coarse run:
//! `max_i |y_fine(t_i) − y_coarse(t_i)| / max_i |y_coarse(t_i)|`. The run stops
//! when all three are at most the tolerance; the finer run is the result.

use super::{Guidance, SolverOptions, Trajectory};
use crate::error::GuidanceError;
use crate::model::FlightModel;
use std::sync::Arc;

/// One level of the halving.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Level {
    /// The largest step of this run, s.
    pub max_step: f64,
    /// Relative differences of α, β, V against the previous (coarser) run;
    /// `None` for the first run.
    pub differences: Option<[f64; 3]>,
}

/// The outcome of the halving.
#[derive(Debug, Clone)]
pub struct Halving {
    /// The finest run.
    pub trajectory: Trajectory,
    /// Every run, coarsest first.
    pub levels: Vec<Level>,
    /// Whether the last two runs agreed within the tolerance.
    pub converged: bool,
}

/// Relative differences of α, β, V of `fine` against `coarse` on the coarse grid.
pub fn compare(coarse: &Trajectory, fine: &Trajectory) -> [f64; 3] {
    let mut diff = [0.0f64; 3];
    let mut scale = [0.0f64; 3];
    let mut j = 0;
    for c in &coarse.samples {
        while j < fine.samples.len() && fine.samples[j].t < c.t {
            j += 1;
        }
        let Some(f) = fine.samples.get(j) else { break };
        if f.t != c.t {
            continue;
        }
        for (i, (a, b)) in [(c.alpha, f.alpha), (c.beta, f.beta), (c.v, f.v)]
            .into_iter()
            .enumerate()
        {
            diff[i] = diff[i].max((a - b).abs());
            scale[i] = scale[i].max(a.abs());
        }
    }
    std::array::from_fn(|i| {
        if scale[i] > 0.0 {
            diff[i] / scale[i]
        } else {
            diff[i]
        }
    })
}

/// Runs to `t_final` with `options.dt`, then Δt/2, Δt/4, … (at most
/// `max_halvings` times) until two successive runs agree within `tolerance`.
pub fn run(
    model: Arc<FlightModel>,
    options: SolverOptions,
    t_final: f64,
    tolerance: f64,
    max_halvings: u32,
) -> Result<Halving, GuidanceError> {
    crate::error::require(
        "tol",
        tolerance,
        tolerance > 0.0,
        "a relative tolerance > 0",
    )?;
    let run_at = |refinement: u32| -> Result<Trajectory, GuidanceError> {
        let opts = SolverOptions {
            refinement: options.refinement + refinement,
            ..options
        };
        Guidance::new(model.clone(), opts)?
            .run(t_final)
            .into_result()
    };
    let max_step = |r: u32| options.dt / f64::from(1u32 << (options.refinement + r));
    let mut coarse = run_at(0)?;
    let mut levels = vec![Level {
        max_step: max_step(0),
        differences: None,
    }];
    for r in 1..=max_halvings {
        let fine = run_at(r)?;
        let d = compare(&coarse, &fine);
        levels.push(Level {
            max_step: max_step(r),
            differences: Some(d),
        });
        if d.iter().all(|&x| x <= tolerance) {
            return Ok(Halving {
                trajectory: fine,
                levels,
                converged: true,
            });
        }
        coarse = fine;
    }
    Ok(Halving {
        trajectory: coarse,
        levels,
        converged: max_halvings == 0,
    })
}
