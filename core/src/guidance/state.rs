//! The solver's state ([`State`]: plain data, saved as a
//! [`super::SavedState`]) and what the step reads from its history: α
//! predicted at the Runge-Kutta stages, the backward differences (14), (16)
//! at the new point, and α interpolated through it (the corrector).

use super::differences::{
    Datum, confluent_weights, first_derivative_3, interpolate_3, second_derivative_4,
};
use super::law::Differences;
use super::rates;
use super::sample::{Diagnostics, Sample};
use super::saved::{FORMAT, SavedState};
use super::steer::Steering;

/// The solver's state: plain data, so a clone is a copy. Saved and
/// restored as a [`SavedState`], its wire format.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct State {
    /// Time of the last point, s.
    pub(crate) t: f64,
    /// Distance along the line, m.
    pub(crate) x: f64,
    /// Speed, m/s.
    pub(crate) v: f64,
    /// Times of the last three points, newest first.
    pub(crate) hist_t: [f64; 3],
    /// α at those points, newest first.
    pub(crate) hist_alpha: [f64; 3],
    /// sin α and cos α at the last point: carried from step to step by the
    /// angle addition ([`sincos`]), from libm every [`REANCHOR_STEPS`] steps.
    pub(crate) sin_cos: [f64; 2],
    /// Number of α values computed so far (1 after initialisation).
    pub(crate) count: u64,
    /// Start time t0, s.
    pub(crate) t0: f64,
    /// α̇ and α̈ at t0: `q0 − κ V0` and `ε0 − γ̈(t0)` (q0 and ε0 on the line),
    /// the startup data of the differences.
    pub(crate) rates0: [f64; 2],
    /// The last point.
    pub(crate) sample: Sample,
    /// Counters.
    pub(crate) diagnostics: Diagnostics,
    /// The loop on the measured deviation ([`steer`]; off until
    /// [`Guidance::steer`] is first called).
    pub(crate) steer: Steering,
    /// What the output derivatives need ([`rates`]).
    pub(crate) history: rates::History,
}

impl From<&State> for SavedState {
    fn from(s: &State) -> Self {
        SavedState {
            format: FORMAT,
            t: s.t,
            x: s.x,
            v: s.v,
            hist_t: s.hist_t,
            hist_alpha: s.hist_alpha,
            sin_cos: s.sin_cos,
            count: s.count,
            t0: s.t0,
            rates0: s.rates0,
            sample: s.sample,
            diagnostics: s.diagnostics,
            steer: s.steer,
            history: s.history,
        }
    }
}

impl From<&SavedState> for State {
    fn from(s: &SavedState) -> Self {
        State {
            t: s.t,
            x: s.x,
            v: s.v,
            hist_t: s.hist_t,
            hist_alpha: s.hist_alpha,
            sin_cos: s.sin_cos,
            count: s.count,
            t0: s.t0,
            rates0: s.rates0,
            sample: s.sample,
            diagnostics: s.diagnostics,
            steer: s.steer,
            history: s.history,
        }
    }
}

impl State {
    /// α predicted at `t` from the history (before α_i is known).
    pub(crate) fn predict(&self, t: f64) -> f64 {
        let s = self;
        let [q0, eps0] = s.rates0;
        match s.count {
            1 => {
                let tau = t - s.t0;
                s.hist_alpha[0] + q0 * tau + 0.5 * eps0 * tau * tau
            }
            2 => {
                let data = self.startup_data(None);
                let vals = [s.hist_alpha[1], q0, eps0, s.hist_alpha[0]];
                let w = confluent_weights(&data[..4], t, 0, s.hist_t[0] - s.t0)
                    .expect("distinct startup times");
                (0..4).map(|j| w[j] * vals[j]).sum()
            }
            _ => {
                let w = interpolate_3(t, &s.hist_t);
                (0..3).map(|j| w[j] * s.hist_alpha[j]).sum()
            }
        }
    }

    /// The startup data set: α0, q0, ε0 at t0, then α1 (if known), then the
    /// new point `t_new` (if given).
    fn startup_data(&self, t_new: Option<f64>) -> [Datum; 5] {
        let s = self;
        let mut d = [Datum { t: s.t0, order: 0 }; 5];
        d[1].order = 1;
        d[2].order = 2;
        let mut n = 3;
        if s.count == 2 {
            d[n] = Datum {
                t: s.hist_t[0],
                order: 0,
            };
            n += 1;
        }
        if let Some(t) = t_new {
            d[n] = Datum { t, order: 0 };
        }
        d
    }

    /// The differences (14) at `t_new`, plus the weights that interpolate α at
    /// an arbitrary time from the same data (for the corrector).
    pub(crate) fn differences(&self, t_new: f64) -> Differences {
        let s = self;
        let [q0, eps0] = s.rates0;
        if s.count <= 2 {
            let n = 3 + s.count as usize; // 4 data at step 1, 5 at step 2
            let data = self.startup_data(Some(t_new));
            let mut known = [s.hist_alpha[s.count as usize - 1], q0, eps0, 0.0];
            if s.count == 2 {
                known[3] = s.hist_alpha[0];
            }
            let scale = t_new - s.t0;
            let w1 =
                confluent_weights(&data[..n], t_new, 1, scale).expect("distinct startup times");
            let w2 =
                confluent_weights(&data[..n], t_new, 2, scale).expect("distinct startup times");
            let rest = |w: &[f64; 5]| (0..n - 1).map(|j| w[j] * known[j]).sum::<f64>();
            Differences {
                b1: w1[n - 1],
                b2: rest(&w1),
                c1: w2[n - 1],
                c2: rest(&w2),
            }
        } else {
            let [t1, t2, t3] = s.hist_t;
            let [a1, a2, a3] = s.hist_alpha;
            let w1 = first_derivative_3(&[t_new, t1, t2]);
            let w2 = second_derivative_4(&[t_new, t1, t2, t3]);
            Differences {
                b1: w1[0],
                b2: w1[1] * a1 + w1[2] * a2,
                c1: w2[0],
                c2: w2[1] * a1 + w2[2] * a2 + w2[3] * a3,
            }
        }
    }

    /// α at `t` interpolated through the new point (t_new, α_new) and the
    /// history: the data set of the α̈ formula (corrector pass).
    pub(crate) fn interpolate(&self, t: f64, t_new: f64, alpha_new: f64) -> f64 {
        let s = self;
        let [q0, eps0] = s.rates0;
        if s.count <= 2 {
            let n = 3 + s.count as usize;
            let data = self.startup_data(Some(t_new));
            let mut vals = [s.hist_alpha[s.count as usize - 1], q0, eps0, 0.0, 0.0];
            if s.count == 2 {
                vals[3] = s.hist_alpha[0];
            }
            vals[n - 1] = alpha_new;
            let w =
                confluent_weights(&data[..n], t, 0, t_new - s.t0).expect("distinct startup times");
            (0..n).map(|j| w[j] * vals[j]).sum()
        } else {
            let [t1, t2, _] = s.hist_t;
            let [a1, a2, _] = s.hist_alpha;
            let w = interpolate_3(t, &[t_new, t1, t2]);
            w[0] * alpha_new + w[1] * a1 + w[2] * a2
        }
    }
}
