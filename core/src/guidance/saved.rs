//! The solver's state as it is saved and restored: [`SavedState`], the
//! wire format of the FMUs' snapshots, its own struct with its own format
//! number, so that the solver's fields can change without changing what a
//! saved state means: a change of [`SavedState`] is a new [`FORMAT`].

use super::rates;
use super::sample::{Diagnostics, Sample};
use super::steer::Steering;
use crate::error::GuidanceError;
use serde::{Deserialize, Serialize};

/// The format of [`SavedState`] this build writes and reads (1: the fields
/// of the solver's state at 0.1.0, with the loop and the derivatives'
/// history).
pub const FORMAT: u32 = 1;

/// The solver's state as saved ([`super::Guidance::save`]) and restored
/// ([`super::Guidance::restore`]): plain data. A state from outside is checked
/// before it is used.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SavedState {
    /// The format it was written in ([`FORMAT`]).
    pub format: u32,
    /// Time of the last point, s.
    pub t: f64,
    /// Distance along the line, m.
    pub x: f64,
    /// Speed, m/s.
    pub v: f64,
    /// Times of the last three points, newest first.
    pub hist_t: [f64; 3],
    /// α at those points, newest first.
    pub hist_alpha: [f64; 3],
    /// sin α and cos α at the last point: carried from step to step by the
    /// angle addition, from libm every [`super::REANCHOR_STEPS`] steps.
    pub sin_cos: [f64; 2],
    /// Number of α values computed so far (1 after initialisation).
    pub count: u64,
    /// Start time t0, s.
    pub t0: f64,
    /// α̇ and α̈ at t0: `q0 − κ V0` and `ε0 − γ̈(t0)` (q0 and ε0 on the line),
    /// the startup data of the differences.
    pub rates0: [f64; 2],
    /// The last point.
    pub sample: Sample,
    /// Counters.
    pub diagnostics: Diagnostics,
    /// The loop on the measured deviation ([`super::steer`]; off until
    /// [`super::Guidance::steer`] is first called).
    pub steer: Steering,
    /// What the output derivatives need ([`rates`]).
    pub history: rates::History,
}

impl SavedState {
    /// Why the solver cannot continue from this state, if it cannot (see
    /// [`super::Guidance::restore`]).
    fn problem(&self) -> Result<(), GuidanceError> {
        let bad = |why: String| GuidanceError::BadState { why };
        if self.format != FORMAT {
            return Err(bad(format!(
                "saved in format {}; this build reads format {FORMAT}",
                self.format
            )));
        }
        let finite = [
            self.t,
            self.x,
            self.v,
            self.t0,
            self.rates0[0],
            self.rates0[1],
        ]
        .iter()
        .all(|v| v.is_finite());
        if !finite || self.v <= 0.0 {
            return Err(bad(format!(
                "t = {}, x = {}, V = {}, t0 = {}, the rates at t0 {:?} must be finite with V > 0",
                self.t, self.x, self.v, self.t0, self.rates0
            )));
        }
        if self.count == 0 {
            return Err(bad("no initial point".into()));
        }
        let k = self.count.min(3) as usize;
        if self.hist_t[0] != self.t || self.t < self.t0 {
            return Err(bad(format!("the history does not end at t = {}", self.t)));
        }
        if self.hist_t[..k]
            .windows(2)
            .any(|w| w[0] <= w[1] || w[1].is_nan())
            || self.hist_alpha[..k].iter().any(|a| !a.is_finite())
        {
            return Err(bad(
                "the α history is not a strictly ordered set of finite points".into(),
            ));
        }
        if self.count <= 2 && self.hist_t[k - 1] != self.t0 {
            return Err(bad("the startup history does not begin at t0".into()));
        }
        self.steer.check()?;
        self.history.check()?;
        if self.history.time() != self.t {
            return Err(bad(format!(
                "the derivatives' history ends at {}, not at t = {}",
                self.history.time(),
                self.t
            )));
        }
        // The carried sine and cosine: those of the last α, to well within
        // what the angle addition drifts between re-anchorings (~1e-14).
        let (sin, cos) = self.hist_alpha[0].sin_cos();
        let [s, c] = self.sin_cos;
        if !((s - sin).abs() <= 1e-12 && (c - cos).abs() <= 1e-12) {
            return Err(bad(format!(
                "sin α, cos α = {s}, {c} are not those of α = {}",
                self.hist_alpha[0]
            )));
        }
        Ok(())
    }
}

impl SavedState {
    /// Whether the solver can continue from this state: the format of this
    /// build, finite values, a positive speed, a history the differences
    /// can use, a loop and a derivatives' history that end where the state
    /// does.
    pub fn check(&self) -> Result<(), GuidanceError> {
        self.problem()
    }
}
