//! The command law at one instant: α from the fixed point (17)-(23), β from (10).
//!
//! With the backward differences `α̇_i = b1 α_i + b2`, `α̈_i = c1 α_i + c2` (14),
//! eq. (12) becomes the scalar equation (17), rewritten as `α = f(α)` (18):
//!
//! ```text
//! f(α) = [E − F cos α + (A − B cos α + C α²)(α − sin α)] / [D + A − B cos α + C α²]
//! A = T* C_m^β + ξ̄ C_L^β C_D0 (+ C_Dfd)   B = ξ̄ T* C_L^β     C = ξ̄ k_D C_L^β
//! D = C_L^α C_m^β − C_L^β (C_m^α − J* c1 + (l/2V) C_m^q b1)
//! E = G* C_m^β − C_L^β (J* c2 − (l/2V) C_m^q b2)
//! F = ξ̄ G* C_L^β                                                      (19)
//! ```
//!
//! (the `ξ̄ C_L^β α C_L^α cos α` terms of (12) cancel). The same map with
//! `b1 = c1 = 0`, `b2 = q0`, `c2 = ε0` is the initial-incidence map f0 of
//! (24)-(25), and its first iterate from α = 0 is (27).

use super::sincos::SinCos;
use crate::error::GuidanceError;
use crate::model::Conditions;
// Defined with the registry (`crate::params`).
pub use crate::params::IterationOptions;

/// The backward-difference form of α̇ and α̈ at the new point, eq. (14).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Differences {
    /// Weight of α_i in α̇_i, 1/s.
    pub b1: f64,
    /// The rest of α̇_i (from the history), rad/s.
    pub b2: f64,
    /// Weight of α_i in α̈_i, 1/s².
    pub c1: f64,
    /// The rest of α̈_i, rad/s².
    pub c2: f64,
}

impl Differences {
    /// Known rates at t = 0: α̇ = q0, α̈ = ε0, independent of α (24)-(25).
    pub fn initial(q0: f64, eps0: f64) -> Self {
        Differences {
            b1: 0.0,
            b2: q0,
            c1: 0.0,
            c2: eps0,
        }
    }

    /// α̇ for a given α, rad/s.
    #[inline]
    pub fn rate(&self, alpha: f64) -> f64 {
        self.b1 * alpha + self.b2
    }

    /// α̈ for a given α, rad/s².
    #[inline]
    pub fn accel(&self, alpha: f64) -> f64 {
        self.c1 * alpha + self.c2
    }
}

/// The coefficients A…F of (19).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedPoint {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    f: f64,
}

impl FixedPoint {
    /// Eq. (19) from the conditions at the new point and the differences.
    #[inline]
    pub fn new(k: &Conditions, diff: &Differences) -> Self {
        let c = &k.aero;
        FixedPoint {
            a: k.t_star * c.cmb + k.xi_bar * c.clb * k.cd_zero,
            b: k.xi_bar * k.t_star * c.clb,
            c: k.xi_bar * c.kd * c.clb,
            d: c.cla * c.cmb - c.clb * (c.cma - k.j_star * diff.c1 + k.l_2v * c.cmq * diff.b1),
            e: k.g_star * c.cmb - c.clb * (k.j_star * diff.c2 - k.l_2v * c.cmq * diff.b2),
            f: k.xi_bar * k.g_star * c.clb,
        }
    }

    /// The map from given coefficients A…F of (19) (for tests and studies of
    /// the iteration itself).
    pub fn from_coefficients([a, b, c, d, e, f]: [f64; 6]) -> Self {
        FixedPoint { a, b, c, d, e, f }
    }

    /// f(α), eq. (18).
    #[inline]
    pub fn f(&self, alpha: f64) -> f64 {
        self.f_sc(&SinCos::new(alpha))
    }

    /// f(α) with sin α and cos α given.
    #[inline]
    pub(crate) fn f_sc(&self, sc: &SinCos) -> f64 {
        let (alpha, sin, cos) = (sc.angle, sc.sin, sc.cos);
        let w = self.a - self.b * cos + self.c * alpha * alpha;
        (self.e - self.f * cos + w * (alpha - sin)) / (self.d + w)
    }

    /// f(α) and its slope f'(α) (`f_slope_sc`, sin α and cos
    /// α from libm).
    pub fn f_slope(&self, alpha: f64) -> (f64, f64) {
        self.f_slope_sc(&SinCos::new(alpha))
    }

    /// f(α) and its slope f'(α), with sin α and cos α given. With
    /// `W = A − B cos α + C α²`, `N = E − F cos α + W (α − sin α)`, `f = N/(D + W)`:
    /// `f' = (N' − f W')/(D + W)`, `W' = B sin α + 2 C α`,
    /// `N' = F sin α + W' (α − sin α) + W (1 − cos α)`. f is the value
    /// [`FixedPoint::f_sc`] gives, to the bit.
    #[inline]
    pub(crate) fn f_slope_sc(&self, sc: &SinCos) -> (f64, f64) {
        let (alpha, sin, cos) = (sc.angle, sc.sin, sc.cos);
        let w = self.a - self.b * cos + self.c * alpha * alpha;
        let q = self.d + w;
        let f = (self.e - self.f * cos + w * (alpha - sin)) / q;
        let dw = self.b * sin + 2.0 * self.c * alpha;
        let dn = self.f * sin + dw * (alpha - sin) + w * (1.0 - cos);
        (f, (dn - f * dw) / q)
    }

    /// The residual of (17) divided by the denominator of f: `α − f(α)`.
    pub fn residual(&self, alpha: f64) -> f64 {
        alpha - self.f(alpha)
    }
}

/// The converged α of one step and how it was reached.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    /// α_i, rad.
    pub alpha: f64,
    /// Iterations n done (each one evaluation of f).
    pub iterations: u32,
    /// Estimated contraction constant λ: the last ratio of successive changes
    /// `|α_n − α_{n−1}| / |α_{n−1} − α_{n−2}|`, or `|f'|` at the start when
    /// one iteration sufficed (0 when the start was already the fixed point to
    /// rounding).
    pub lambda: f64,
    /// The a-posteriori bound (22) at the stop, rad.
    pub bound: f64,
}

/// Largest slope |f'(α_0)| taken as λ after the first iterate (see [`solve`]).
pub const SLOPE_TRUSTED: f64 = 1e-3;
/// Largest first change |α_1 − α_0| for which the slope is taken as λ, rad.
pub const CHANGE_TRUSTED: f64 = 1e-3;

/// Iterates α_n = f(α_{n−1}) (21) from `start` (23) until the bound (22)
/// `λ/(1−λ) |α_n − α_{n−1}|` is below the tolerance.
///
/// λ is estimated from the ratio of successive changes; by the mean-value
/// theorem that ratio never exceeds sup|f'| on a contraction, so a ratio ≥ 1
/// (on changes above rounding) means f is not contracting there: an error.
/// A change at the level of rounding (≤ 4 ulp of α) stops the iteration, since
/// no further digit can be gained.
///
/// After the first iterate there is no ratio yet; λ is then estimated by the
/// slope |f'(α_0)| at the start (`f_slope`: the ratio is
/// f' at a point between the iterates, so this is the same estimate taken at
/// one end). It is trusted only when f is strongly contracting there
/// (|f'| ≤ [`SLOPE_TRUSTED`]) and the first change is small (≤
/// [`CHANGE_TRUSTED`]), where f' cannot vary much across the interval; then
/// the bound (22) may stop the iteration after one evaluation of f. On the
/// example, where λ ≈ 5e-8 and α moves ~1e-6 rad per step, this is the usual
/// case: one evaluation instead of the two the ratio needs.
pub fn solve(
    fp: &FixedPoint,
    start: f64,
    t: f64,
    opts: &IterationOptions,
) -> Result<Solution, GuidanceError> {
    solve_from(fp, SinCos::new(start), t, opts).map(|(s, _)| s)
}

/// [`solve`] from a start with its sine and cosine; also returns those of the
/// solution (each iterate's from the previous one's, see `SinCos`).
pub fn solve_from(
    fp: &FixedPoint,
    start: SinCos,
    t: f64,
    opts: &IterationOptions,
) -> Result<(Solution, SinCos), GuidanceError> {
    let mut sc = start;
    let mut prev = start.angle;
    let mut prev_change = f64::NAN;
    let mut lambda = 0.0;
    let mut bound = f64::INFINITY;
    for n in 1..=opts.max_iterations {
        let (next, slope) = if n == 1 {
            fp.f_slope_sc(&sc)
        } else {
            (fp.f_sc(&sc), f64::NAN)
        };
        if !next.is_finite() {
            crate::cold::rare();
            return Err(GuidanceError::Singular {
                t,
                quantity: "the fixed-point iterate alpha",
                value: next,
                why: "the denominator D + A − B cos α + C α² of f vanished",
            });
        }
        let change = (next - prev).abs();
        let rounding = 4.0 * f64::EPSILON * next.abs().max(f64::MIN_POSITIVE);
        if n >= 2 && prev_change > 0.0 {
            lambda = change / prev_change;
        }
        sc = sc.at(next);
        if change <= rounding {
            return finish(next, n, lambda, change, t, opts).map(|s| (s, sc));
        }
        if n == 1 && slope.abs() <= SLOPE_TRUSTED && change <= CHANGE_TRUSTED {
            let l = slope.abs();
            let b = l / (1.0 - l) * change;
            if b <= opts.tolerance {
                return finish(next, 1, l, b, t, opts).map(|s| (s, sc));
            }
        }
        if n >= 2 {
            if lambda >= 1.0 {
                crate::cold::rare();
                return Err(GuidanceError::NotContracting {
                    t,
                    lambda,
                    iteration: n,
                    alpha: next,
                });
            }
            bound = lambda / (1.0 - lambda) * change;
            if bound <= opts.tolerance {
                return finish(next, n, lambda, bound, t, opts).map(|s| (s, sc));
            }
        }
        prev_change = change;
        prev = next;
    }
    Err(GuidanceError::NoConvergence {
        t,
        iterations: opts.max_iterations,
        change: prev_change,
        bound,
    })
}

fn finish(
    alpha: f64,
    iterations: u32,
    lambda: f64,
    bound: f64,
    t: f64,
    opts: &IterationOptions,
) -> Result<Solution, GuidanceError> {
    if alpha.abs() >= opts.alpha_max {
        crate::cold::rare();
        return Err(GuidanceError::AlphaOutOfRange {
            t,
            alpha,
            limit: opts.alpha_max,
        });
    }
    Ok(Solution {
        alpha,
        iterations,
        lambda,
        bound,
    })
}

/// β from the moment equation (10), with the same C_D as in (12):
///
/// ```text
/// β = [J* α̈ − α C_m^α − q̄ C_m^q + ξ̄ (α C_L^α cos α + C_D sin α)] / (C_m^β − ξ̄ C_L^β cos α)
/// ```
///
/// with `q̄ = α̇ l/(2V)`. The denominator is the control power about C; its
/// vanishing is an error.
#[inline]
pub fn beta(
    k: &Conditions,
    alpha: f64,
    alpha_dot: f64,
    alpha_ddot: f64,
) -> Result<f64, GuidanceError> {
    beta_sc(k, &SinCos::new(alpha), alpha_dot, alpha_ddot)
}

/// [`beta`] with sin α and cos α given.
#[inline]
pub fn beta_sc(
    k: &Conditions,
    sc: &SinCos,
    alpha_dot: f64,
    alpha_ddot: f64,
) -> Result<f64, GuidanceError> {
    let c = &k.aero;
    let (alpha, sin, cos) = (sc.angle, sc.sin, sc.cos);
    let control = c.cmb - k.xi_bar * c.clb * cos;
    let moment = k.j_star * alpha_ddot - alpha * c.cma - k.l_2v * alpha_dot * c.cmq
        + k.xi_bar * (alpha * c.cla * cos + k.cd(alpha) * sin);
    let beta = moment / control;
    if !beta.is_finite() || control == 0.0 {
        crate::cold::rare();
        return Err(GuidanceError::Singular {
            t: k.t,
            quantity: "the control power C_m^β − ξ̄ C_L^β cos α",
            value: control,
            why: "beta from eq. (10) is undefined",
        });
    }
    Ok(beta)
}
