//! The time derivatives of the solution at its last point (RocketGuidance's
//! output derivatives), from the solver's own points.
//!
//! * α̇, α̈: the method's own (14) and (16) at the point: the second-order
//!   backward difference through three points and the second-order one
//!   through four (at the first steps the startup formulas with q0, ε0).
//! * ẋ = V, ẍ = V̇ and V̇: eq. (13.b) at the point's α (the right-hand side
//!   the Runge-Kutta stages integrate).
//! * q̇ = ε: the body's pitch acceleration the law computed (12').
//! * V̈, ε̇, β̇: the three-point backward difference (14)'s formula applied
//!   to V̇, ε and β (second order, the same weights as α̇'s); β̈: the
//!   four-point formula of (16) (second order).
//!
//! * The other outputs' rates follow from these analytically
//!   ([`crate::guidance::Guidance::output_rates`]): ḣ, γ̇, κ̇ and the
//!   downrange's from ẋ = V along the path, the Mach number's from V̇, V̈
//!   and the sound speed's derivatives with altitude, the thrust's and the
//!   mass's from their laws, the loop's curvature from its filter's state.
//!
//! The differences use the points since the last stage change only: at the
//! thrust breakpoints the thrust's rate jumps, and α̇ with it, so a difference
//! across one would mix the two sides. After a breakpoint (and at t0) they
//! start again from the breakpoint's point at lower order: with two points
//! the two-point difference (first order) and a second derivative of 0, with
//! three the three-point formulas for both (second and first order).

use super::differences::{first_derivative_3, second_derivative_4};
use crate::error::GuidanceError;
use serde::{Deserialize, Serialize};

/// The last points' values the differences need: a ring of four, the
/// newest at `head` (a push writes one slot, nothing moves).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct History {
    /// Times, s.
    pub t: [f64; 4],
    /// β, rad.
    pub beta: [f64; 4],
    /// V̇, m/s².
    pub v_dot: [f64; 4],
    /// ε, rad/s².
    pub eps: [f64; 4],
    /// α̇ and α̈ at the newest point: (14), (16).
    pub alpha: [f64; 2],
    /// The slot of the newest point.
    pub head: u8,
    /// How many points of this stage are held (1 to 4).
    pub n: u8,
}

/// The first and second time derivatives at the last point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OutputRates {
    /// ẋ, ẍ.
    pub x: [f64; 2],
    /// V̇, V̈.
    pub v: [f64; 2],
    /// α̇, α̈.
    pub alpha: [f64; 2],
    /// q̇, q̈.
    pub q: [f64; 2],
    /// β̇, β̈.
    pub beta: [f64; 2],
    /// ḣ, ḧ (from V, V̇ and the path's angle: [`crate::guidance::Guidance::output_rates`]).
    pub h: [f64; 2],
    /// The downrange distance's rates.
    pub downrange: [f64; 2],
    /// γ̇, γ̈ of the path's angle θ(x).
    pub gamma: [f64; 2],
    /// κ̇, κ̈ of the path's curvature κ(x).
    pub kappa: [f64; 2],
    /// The Mach number's rates.
    pub mach: [f64; 2],
    /// Ṫ, T̈.
    pub thrust: [f64; 2],
    /// ṁ, m̈.
    pub mass: [f64; 2],
    /// The rates of the loop's share of the curvature, `u_f / V²`.
    pub kappa_loop: [f64; 2],
}

/// One point's values: (t, β, V̇, ε).
pub type Point = (f64, f64, f64, f64);

impl History {
    /// The history of one point.
    pub fn start(p: Point, alpha: [f64; 2]) -> Self {
        let (t, beta, v_dot, eps) = p;
        History {
            t: [t; 4],
            beta: [beta; 4],
            v_dot: [v_dot; 4],
            eps: [eps; 4],
            alpha,
            head: 0,
            n: 1,
        }
    }

    /// The next point; `restart`: the step that led to it began a new stage
    /// (the history restarts from the last point, the breakpoint's).
    #[inline]
    pub fn push(&mut self, p: Point, alpha: [f64; 2], restart: bool) {
        let i = ((self.head + 1) & 3) as usize;
        self.t[i] = p.0;
        self.beta[i] = p.1;
        self.v_dot[i] = p.2;
        self.eps[i] = p.3;
        self.alpha = alpha;
        self.head = i as u8;
        self.n = if restart { 2 } else { (self.n + 1).min(4) };
    }

    /// An array newest first.
    fn ordered(&self, a: &[f64; 4]) -> [f64; 4] {
        let h = self.head as usize;
        std::array::from_fn(|j| a[(h + 4 - j) & 3])
    }

    /// The derivatives of x, V, α, q and β at the newest point, with V
    /// there (the other fields 0).
    pub fn rates(&self, v: f64) -> OutputRates {
        let t = self.ordered(&self.t);
        let d1 = |f: &[f64; 4]| first(&t, &self.ordered(f), self.n);
        let d2 = |f: &[f64; 4]| second(&t, &self.ordered(f), self.n);
        let v_dot = self.v_dot[self.head as usize & 3];
        OutputRates {
            x: [v, v_dot],
            v: [v_dot, d1(&self.v_dot)],
            alpha: self.alpha,
            q: [self.eps[self.head as usize & 3], d1(&self.eps)],
            beta: [d1(&self.beta), d2(&self.beta)],
            ..OutputRates::default()
        }
    }

    /// V̈ at a new point (t, V̇) as [`History::rates`] would give it after
    /// the point's push (`restart` as there): the law's estimate in a wind
    /// ([`crate::wind::air_path_rates`]).
    #[inline]
    pub fn v_ddot_with(&self, t: f64, v_dot: f64, restart: bool) -> f64 {
        let mut next = *self;
        next.push((t, 0.0, v_dot, 0.0), [0.0; 2], restart);
        first(&next.ordered(&next.t), &next.ordered(&next.v_dot), next.n)
    }

    /// The time of the newest point.
    pub fn time(&self) -> f64 {
        self.t[self.head as usize & 3]
    }

    /// Whether the history can be continued: 1 to 4 points, a slot in the
    /// ring, finite, times strictly decreasing from the newest.
    pub fn check(&self) -> Result<(), GuidanceError> {
        let n = self.n as usize;
        let ok =
            (1..=4).contains(&n) && self.head < 4 && self.alpha.iter().all(|v| v.is_finite()) && {
                let t = self.ordered(&self.t);
                [self.t, self.beta, self.v_dot, self.eps]
                    .iter()
                    .all(|a| self.ordered(a)[..n].iter().all(|v| v.is_finite()))
                    && t[..n].windows(2).all(|w| w[0] > w[1])
            };
        if ok {
            Ok(())
        } else {
            Err(GuidanceError::BadState {
                why: format!("the derivatives' history {self:?} is invalid"),
            })
        }
    }
}

/// f' at t[0] from the n newest points.
fn first(t: &[f64; 4], f: &[f64; 4], n: u8) -> f64 {
    match n {
        0 | 1 => 0.0,
        2 => (f[0] - f[1]) / (t[0] - t[1]),
        _ => {
            let w = first_derivative_3(&[t[0], t[1], t[2]]);
            w[0] * f[0] + w[1] * f[1] + w[2] * f[2]
        }
    }
}

/// f'' at t[0] from the n newest points.
fn second(t: &[f64; 4], f: &[f64; 4], n: u8) -> f64 {
    match n {
        0..=2 => 0.0,
        3 => 2.0 * ((f[0] - f[1]) / (t[0] - t[1]) - (f[1] - f[2]) / (t[1] - t[2])) / (t[0] - t[2]),
        _ => {
            let w = second_derivative_4(t);
            w[0] * f[0] + w[1] * f[1] + w[2] * f[2] + w[3] * f[3]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On uneven points of a quartic, the differences have the errors of
    /// their order: the three-point first derivative (exact for a
    /// quadratic) and the four-point second (exact for a cubic) have errors
    /// that shrink as h² when the spacing halves.
    #[test]
    fn the_differences_have_their_order() {
        let f = |t: f64| 0.3 + 1.2 * t - 0.7 * t * t + 0.9 * t.powi(3) - 2.0 * t.powi(4);
        let df = |t: f64| 1.2 - 1.4 * t + 2.7 * t * t - 8.0 * t.powi(3);
        let ddf = |t: f64| -1.4 + 5.4 * t - 24.0 * t * t;
        let err = |h: f64| {
            let mut hist = History::start((0.0, f(0.0), 0.0, 0.0), [0.0; 2]);
            let mut t = 0.0;
            for k in [1.0, 1.3, 0.8] {
                t += k * h;
                hist.push((t, f(t), 0.0, 0.0), [0.0; 2], false);
            }
            let r = hist.rates(0.0);
            ((r.beta[0] - df(t)).abs(), (r.beta[1] - ddf(t)).abs())
        };
        let (e1, e2) = (err(0.001), err(0.0005));
        assert!(e1.0 / e2.0 > 3.8 && e1.0 / e2.0 < 4.2, "{e1:?} {e2:?}");
        assert!(e1.1 / e2.1 > 3.5 && e1.1 / e2.1 < 4.5, "{e1:?} {e2:?}");
        // A quadratic: exact to rounding.
        let q = |t: f64| 2.0 - t + 3.0 * t * t;
        let mut hist = History::start((1.0, q(1.0), 0.0, 0.0), [0.0; 2]);
        for t in [1.01, 1.023, 1.031] {
            hist.push((t, q(t), 0.0, 0.0), [0.0; 2], false);
        }
        let r = hist.rates(0.0);
        assert!((r.beta[0] - (-1.0 + 6.0 * 1.031)).abs() < 1e-9, "{r:?}");
        assert!((r.beta[1] - 6.0).abs() < 1e-6, "{r:?}");
    }

    /// With one point the derivatives are 0 (nothing to difference); with
    /// three, both formulas are exact for a quadratic.
    #[test]
    fn few_points_give_the_lower_orders() {
        let q = |t: f64| 2.0 - t + 3.0 * t * t;
        let h = History::start((1.0, q(1.0), 4.0, 0.5), [0.1, 0.2]);
        let r = h.rates(900.0);
        assert_eq!((r.beta, r.v[1], r.q[1]), ([0.0, 0.0], 0.0, 0.0));
        assert_eq!((r.v[0], r.q[0]), (4.0, 0.5));
        let mut h = h;
        for t in [1.01, 1.023] {
            h.push((t, q(t), 0.0, 0.0), [0.0; 2], false);
        }
        assert_eq!(h.n, 3);
        let r = h.rates(0.0);
        assert!((r.beta[0] - (-1.0 + 6.0 * 1.023)).abs() < 1e-9, "{r:?}");
        assert!((r.beta[1] - 6.0).abs() < 1e-7, "{r:?}");
    }

    /// A restart keeps only the breakpoint's point: the next derivative is
    /// the two-point one, the second derivative 0.
    #[test]
    fn a_stage_change_restarts_the_history() {
        let mut h = History::start((0.0, 1.0, 5.0, 0.1), [0.2, 0.3]);
        for (t, b) in [(0.1, 1.1), (0.2, 1.3), (0.3, 1.6)] {
            h.push((t, b, 5.0, 0.1), [0.2, 0.3], false);
        }
        assert_eq!(h.n, 4);
        h.push((0.4, 2.0, 6.0, 0.2), [0.4, 0.5], true);
        assert_eq!(h.n, 2);
        let r = h.rates(900.0);
        assert!((r.beta[0] - (2.0 - 1.6) / 0.1).abs() < 1e-12);
        assert_eq!(r.beta[1], 0.0);
        assert!((r.v[1] - 10.0).abs() < 1e-9);
        assert_eq!(r.x, [900.0, 6.0]);
        assert_eq!(r.q[0], 0.2);
        assert!((r.q[1] - 1.0).abs() < 1e-9);
        assert_eq!(r.alpha, [0.4, 0.5]);
        assert!(h.check().is_ok());
        let mut bad = h;
        bad.t[(bad.head as usize + 3) & 3] = bad.time();
        assert!(bad.check().is_err());
        bad = h;
        bad.head = 4;
        assert!(bad.check().is_err());
    }
}
