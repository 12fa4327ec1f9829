//! The loop on the measured deviation: a curvature commanded on top of the
//! path's, flown through the curved-path law (docs/equations.md, "The loop on
//! the measured deviation").
//!
//! The paper's law is feed-forward: it computes the β that flies the path if
//! the model is the rocket. With a thrust, aerodynamic or inertia error the
//! real rocket drifts. At each communication point the loop reads the
//! measured normal deviation d (positive to the left of the direction of
//! flight, above a climbing path) and flight-path angle γ_m, and commands
//! the normal acceleration
//!
//! ```text
//! u = −(k_p d + k_d ḋ + k_i ∫d dt),   ḋ = V sin(γ_m − θ(x_m))
//! ```
//!
//! (θ(x_m) the path's angle at the foot of the normal). The solver flies the
//! curvature `κ + u_f / V²`, where u_f is u through three first-order lags
//! at ω_f = [`FILTER_RATIO`] · ω: the law needs γ̈ and, through the
//! differences of α, its rate continuous (a step in the curvature would put
//! a spike into α̈ and so into β), which a third-order filter of a held
//! input gives (u_f is C², its third derivative jumps). Its own flight-path
//! angle departs from the path's by δγ, with `δγ̇ = u_f / V` between
//! communication points and `δγ = γ_m − θ(x)` at each (the measured angle:
//! gravity acts on the real flight path, and an integral action that holds
//! a steady u_f against a lift error does not wind δγ up).
//!
//! **Design** (dynamic inversion, then pole placement): the law makes the
//! rocket fly the commanded curvature, so `d̈ = V² κ_c = u_f` whatever the
//! dynamic pressure, speed or stage (the law does the scheduling: the
//! incidence a curvature needs is its own (19') at each point). The gains put
//! the poles of `d̈ = u` at `(s² + 2ζωs + ω²)(s + a)`:
//! `k_d = 2ζω + a`, `k_p = ω² + 2ζωa`, `k_i = ω²a`. The filter's lag is
//! then the loop's main departure from that design: at ω_f = 10ω the
//! sampled loop with the filter, one step of delay and the rocket's pitch
//! mode in series keeps a damping ratio of 0.40 at least for communication
//! steps up to 20 ms (the poles: `rocket-guidance loop-design`).
//!
//! **Approximations** (named): δγ enters the law's gravity terms and the
//! curvature, not the Runge-Kutta stages of V (their V̇ keeps `g sin θ(x)`:
//! an error `g δγ` in V̇, below 1e-3 m/s² for δγ < 1e-4 rad); x advances at V
//! (not `V cos δγ / (1 − κ d)`: relative error `δγ²/2 + κ d`); δγ is
//! integrated over each internal step by Simpson's rule with V at the middle
//! the mean of its ends; the integral of d is a rectangle sum over the
//! communication steps. The integral is not limited; a unit that clips the
//! command at the canards' stop holds it while clipped
//! ([`crate::guidance::Guidance::steer_with`]: conditional integration);
//! a deviation the law cannot correct otherwise stops the solver with
//! `AlphaOutOfRange` first.

use crate::error::{GuidanceError, InvalidParameter, require};
use serde::{Deserialize, Serialize};

/// ω_f / ω: the filter's lags sit a decade above the loop's bandwidth.
pub const FILTER_RATIO: f64 = 10.0;

/// The loop's design: a bandwidth ω, a damping ratio ζ and an integral pole
/// a (0: no integral action).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LineFeedback {
    /// ω, rad/s.
    pub bandwidth: f64,
    /// ζ.
    pub damping: f64,
    /// a, rad/s.
    pub integral: f64,
}

impl Default for LineFeedback {
    /// ω = 2 rad/s, ζ = 0.7, a = ω/3. Linearised (`rocket-guidance
    /// loop-design`, docs/loop/design.md): the loop's poles stay below
    /// 3.9 rad/s, a factor 5.7 at least below the rocket's short period
    /// (22-32 rad/s) and 8.9 below the law's α-equation mode (35-72 rad/s,
    /// the 9-11 Hz oscillation in β of powered flight), damped 0.40 at least
    /// for communication steps up to 20 ms; a 5 % thrust error then stays
    /// within 15 mm, a 10 % C_m^β error within 0.25 m (core/tests/feedback.rs).
    fn default() -> Self {
        LineFeedback {
            bandwidth: 2.0,
            damping: 0.7,
            integral: 2.0 / 3.0,
        }
    }
}

/// The gains of `u = −(k_p d + k_d ḋ + k_i ∫d dt)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// k_p, 1/s².
    pub kp: f64,
    /// k_d, 1/s.
    pub kd: f64,
    /// k_i, 1/s³.
    pub ki: f64,
}

impl LineFeedback {
    /// Refuses a bandwidth or damping that is not finite and > 0, an
    /// integral pole that is not finite and >= 0; names the FMU variable.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        let (w, z, a) = (self.bandwidth, self.damping, self.integral);
        require("lineBandwidth", w, w > 0.0, "lineBandwidth > 0 rad/s")?;
        require("lineDamping", z, z > 0.0, "lineDamping > 0")?;
        require("lineIntegral", a, a >= 0.0, "lineIntegral >= 0 rad/s")?;
        Ok(())
    }

    /// The gains that place the poles of `d̈ = u` at
    /// `(s² + 2ζωs + ω²)(s + a)`.
    pub fn gains(&self) -> Gains {
        let (w, z, a) = (self.bandwidth, self.damping, self.integral);
        Gains {
            kp: w * w + 2.0 * z * w * a,
            kd: 2.0 * z * w + a,
            ki: w * w * a,
        }
    }

    /// ω_f, rad/s.
    pub fn filter_rate(&self) -> f64 {
        FILTER_RATIO * self.bandwidth
    }
}

/// What the loop reads at a communication point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// Normal deviation from the path, m (positive to the left).
    pub deviation: f64,
    /// Flight-path angle, rad.
    pub gamma: f64,
    /// Arc length of the foot of the normal, m.
    pub x: f64,
}

impl Measurement {
    /// Refuses a measurement that is not finite, naming the FMU input.
    pub fn check(&self) -> Result<(), InvalidParameter> {
        require(
            "deviation_in",
            self.deviation,
            true,
            "a measured deviation in m",
        )?;
        require(
            "gamma_in",
            self.gamma,
            true,
            "a measured flight-path angle in rad",
        )?;
        require(
            "x_in",
            self.x,
            true,
            "a measured distance along the path in m",
        )?;
        Ok(())
    }
}

/// The loop's state, part of the solver's: plain data. All zero (and `on`
/// false) until the first measurement: the paper's law.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Steering {
    /// Whether a command was ever given (off: the solver's arithmetic is
    /// the paper's to the bit).
    pub on: bool,
    /// ω_f, rad/s.
    pub rate: f64,
    /// The held command u, m/s².
    pub command: f64,
    /// The filter's three lags; the last is u_f, m/s².
    pub filter: [f64; 3],
    /// δγ: the solver's flight-path angle minus the path's, rad.
    pub dgamma: f64,
    /// ∫ d dt over the communication steps, m·s.
    pub integral: f64,
}

impl Steering {
    /// The filter `dt` seconds on with the command held: the exact solution
    /// of the chain `y₁' = ω_f (u − y₁)`, `y₂' = ω_f (y₁ − y₂)`,
    /// `y₃' = ω_f (y₂ − y₃)` (in `z = y − u`: `z₁ e^{−τ}`,
    /// `(z₂ + τ z₁) e^{−τ}`, `(z₃ + τ z₂ + τ² z₁ / 2) e^{−τ}`, τ = ω_f dt).
    pub fn filter_at(&self, dt: f64) -> [f64; 3] {
        let u = self.command;
        let [z1, z2, z3] = self.filter.map(|y| y - u);
        let tau = self.rate * dt;
        let e = (-tau).exp();
        [
            u + z1 * e,
            u + (z2 + tau * z1) * e,
            u + (z3 + tau * z2 + 0.5 * tau * tau * z1) * e,
        ]
    }

    /// u_f and its rate `u̇_f = ω_f (y₂ − y₃)` for a filter state.
    pub fn accel(&self, y: &[f64; 3]) -> (f64, f64) {
        (y[2], self.rate * (y[1] - y[2]))
    }

    /// Whether the state can be continued (all finite, rate > 0 when on).
    pub fn check(&self) -> Result<(), GuidanceError> {
        let finite = [self.rate, self.command, self.dgamma, self.integral]
            .iter()
            .chain(&self.filter)
            .all(|v| v.is_finite());
        if !finite || (self.on && self.rate <= 0.0) {
            return Err(GuidanceError::BadState {
                why: format!("the steering state {self:?} is not finite"),
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The gains give the characteristic polynomial of the design:
    /// `s³ + k_d s² + k_p s + k_i = (s² + 2ζωs + ω²)(s + a)`, checked at
    /// three values of s.
    #[test]
    fn the_gains_place_the_poles() {
        let f = LineFeedback {
            bandwidth: 1.7,
            damping: 0.6,
            integral: 0.4,
        };
        let g = f.gains();
        for s in [-0.3, 1.1, 2.5] {
            let lhs = s * s * s + g.kd * s * s + g.kp * s + g.ki;
            let rhs = (s * s + 2.0 * 0.6 * 1.7 * s + 1.7 * 1.7) * (s + 0.4);
            assert!((lhs - rhs).abs() < 1e-12, "{lhs} vs {rhs}");
        }
        assert_eq!(f.filter_rate(), 17.0);
    }

    /// Bad designs are refused with the variable's name.
    #[test]
    fn a_bad_design_is_refused_by_name() {
        let ok = LineFeedback::default();
        assert!(ok.validate().is_ok());
        let zero_integral = LineFeedback {
            integral: 0.0,
            ..ok
        };
        assert!(zero_integral.validate().is_ok());
        for (bad, name) in [
            (
                LineFeedback {
                    bandwidth: 0.0,
                    ..ok
                },
                "lineBandwidth",
            ),
            (
                LineFeedback {
                    damping: f64::NAN,
                    ..ok
                },
                "lineDamping",
            ),
            (LineFeedback { damping: 0.0, ..ok }, "lineDamping"),
            (
                LineFeedback {
                    integral: -0.1,
                    ..ok
                },
                "lineIntegral",
            ),
        ] {
            let e = bad.validate().unwrap_err();
            assert_eq!(e.name, name);
        }
    }

    /// The closed-form filter against a fine classical RK4 of the chain,
    /// and its rate against a central difference of its output.
    #[test]
    fn the_filter_is_the_exact_solution_of_the_chain() {
        let s = Steering {
            on: true,
            rate: 20.0,
            command: 0.3,
            filter: [-0.1, 0.05, 0.2],
            ..Steering::default()
        };
        let rhs = |y: [f64; 3]| {
            [
                s.rate * (s.command - y[0]),
                s.rate * (y[0] - y[1]),
                s.rate * (y[1] - y[2]),
            ]
        };
        let (mut y, n, t) = (s.filter, 20_000, 0.37);
        let h = t / n as f64;
        let add =
            |a: [f64; 3], b: [f64; 3], k: f64| [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]];
        for _ in 0..n {
            let k1 = rhs(y);
            let k2 = rhs(add(y, k1, h / 2.0));
            let k3 = rhs(add(y, k2, h / 2.0));
            let k4 = rhs(add(y, k3, h));
            for i in 0..3 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        let exact = s.filter_at(t);
        for i in 0..3 {
            assert!((exact[i] - y[i]).abs() < 1e-12, "{i}: {exact:?} vs {y:?}");
        }
        let e = 1e-5;
        let slope = (s.filter_at(t + e)[2] - s.filter_at(t - e)[2]) / (2.0 * e);
        assert!((s.accel(&exact).1 - slope).abs() < 1e-7);
        for (a, b) in s.filter_at(0.0).iter().zip(&s.filter) {
            assert!((a - b).abs() < 1e-16);
        }
    }

    #[test]
    fn a_state_that_is_not_finite_is_refused() {
        assert!(Steering::default().check().is_ok());
        let mut s = Steering {
            on: true,
            rate: 20.0,
            ..Steering::default()
        };
        assert!(s.check().is_ok());
        s.filter[1] = f64::INFINITY;
        assert!(s.check().is_err());
        s.filter[1] = 0.0;
        s.rate = 0.0;
        assert!(s.check().is_err());
    }
}
