//! The value a master should hold over the next communication step so that
//! a zero-order hold delivers the command (RocketGuidance's `beta_hold`).
//!
//! Holding the command's mean over a step gives the rocket the command's
//! impulse `∫ β dt`. Two errors would still add up: a step of another size
//! than the look-ahead assumed leaves part of the impulse undelivered, and a
//! constant delivers its impulse at the step's middle where the command
//! delivers it where it is (the first moment): through the pitch dynamics a
//! moment error is an attitude error, which the lift turns into a drift from
//! the path. [`Hold`] keeps both as what is owed and pays them back.
//!
//! A canard servo between the command and the deflection flown
//! ([`FeedForward`]): the command sent is the one whose servo response is
//! the law's β, and the hold delivers that command's impulse and moment.

use super::Impulse;
use serde::{Deserialize, Serialize};

/// A deflection `beta` clipped at the canards' stop `limit` either side
/// (0: no stop).
#[inline]
pub fn clip(beta: f64, limit: f64) -> f64 {
    if limit > 0.0 {
        beta.clamp(-limit, limit)
    } else {
        beta
    }
}

/// The inverse of a second-order canard servo `δ̈ = ω² (u − δ) − 2ζω δ̇`
/// (RocketPlant's, [`crate::plant::Servo`]): the command
/// `u = β + (2ζ/ω) β̇ + β̈/ω²` makes the deflection flown δ the law's β
/// (from matching initial conditions; the servo is linear between its
/// limits).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FeedForward {
    /// ω = 2π × the servo's natural frequency, rad/s.
    pub omega: f64,
    /// Damping ratio ζ.
    pub zeta: f64,
}

impl FeedForward {
    /// The servo of natural frequency `frequency` (Hz) and damping ratio
    /// `damping`; `None` for frequency 0 (an ideal servo: no feed-forward).
    /// Refused unless both are finite, the frequency ≥ 0 and the damping
    /// > 0.
    pub fn new(frequency: f64, damping: f64) -> Result<Option<Self>, crate::InvalidParameter> {
        use crate::error::require;
        require(
            "servoFrequency",
            frequency,
            frequency >= 0.0,
            "a frequency >= 0 Hz (0: ideal)",
        )?;
        require(
            "servoDamping",
            damping,
            damping > 0.0,
            "a damping ratio > 0",
        )?;
        Ok((frequency > 0.0).then_some(FeedForward {
            omega: 2.0 * std::f64::consts::PI * frequency,
            zeta: damping,
        }))
    }

    /// `(a, b) = (2ζ/ω, 1/ω²)`: the weights of β̇ and β̈.
    #[inline]
    fn weights(&self) -> (f64, f64) {
        (
            2.0 * self.zeta / self.omega,
            1.0 / (self.omega * self.omega),
        )
    }

    /// The command for β with its rates `[β̇, β̈]`.
    #[inline]
    pub fn command(&self, beta: f64, [d1, d2]: [f64; 2]) -> f64 {
        let (a, b) = self.weights();
        beta + a * d1 + b * d2
    }

    /// The command's impulse over an interval from β's `impulse` there and
    /// `(β, β̇)` at its `start` and `end`: integrating the rates' terms (by
    /// parts for the moment, `∫ (t_e − t) f' dt = −D f(t_s) + ∫ f dt`),
    ///
    /// ```text
    /// ∫ u   = ∫ β + a (β_e − β_s) + b (β̇_e − β̇_s)
    /// ∫ (t_e − t) u = M_β + a (∫ β − D β_s) + b (β_e − β_s − D β̇_s)
    /// ```
    ///
    /// exact for any β of the interval.
    pub fn impulse(&self, impulse: &Impulse, start: [f64; 2], end: [f64; 2]) -> Impulse {
        let (a, b) = self.weights();
        let d = impulse.duration;
        Impulse {
            duration: d,
            integral: impulse.integral + a * (end[0] - start[0]) + b * (end[1] - start[1]),
            moment: impulse.moment
                + a * (impulse.integral - d * start[0])
                + b * (end[0] - start[0] - d * start[1]),
        }
    }
}

/// The held value and what the holds so far have not delivered.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Hold {
    /// The value to hold over the next step, rad.
    pub value: f64,
    /// `[∫ (β − b) dt, ∫ (t − τ)(β − b) dτ]` over the steps so far (b the
    /// held values), rad·s and rad·s².
    pub owed: [f64; 2],
}

impl Hold {
    /// The step just flown: the command delivered `impulse` while the
    /// master held [`Hold::value`].
    pub fn record(&mut self, impulse: &Impulse) {
        let (b, d) = (self.value, impulse.duration);
        self.owed = [
            self.owed[0] + impulse.integral - b * d,
            self.owed[1] + self.owed[0] * d + impulse.moment - b * d * d / 2.0,
        ];
    }

    /// The value for a next step of size `h` over which the command's mean
    /// is `mean`: `mean + (1.5 owed₀ + owed₁/h)/h`. This pays both back in
    /// two steps: the map `(o₀, o₁/h) → ((1 − k₀) o₀ − k₁ o₁/h,
    /// (1 − k₀/2) o₀ + (1 − k₁/2) o₁/h)` of the owed quantities after a step
    /// held at `mean + (k₀ o₀ + k₁ o₁/h)/h` has both eigenvalues 0 for
    /// k₀ = 1.5, k₁ = 1 (dead-beat).
    pub fn set_next(&mut self, mean: f64, h: f64) {
        self.value = mean + (1.5 * self.owed[0] + self.owed[1] / h) / h;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The command's impulse against a fine quadrature of
    /// `β + (2ζ/ω) β̇ + β̈/ω²` for a β with every rate (a sine), and the
    /// command against the servo's equation: δ = β solves it with
    /// `u = command(β)`.
    #[test]
    fn the_feed_forward_is_the_servos_inverse() {
        let f = FeedForward::new(15.0, 0.7).unwrap().unwrap();
        let (w, z) = (f.omega, f.zeta);
        let beta = |t: f64| {
            [
                0.02 * (3.0 * t).sin(),
                0.06 * (3.0 * t).cos(),
                -0.18 * (3.0 * t).sin(),
            ]
        };
        let (t0, t1) = (0.3, 0.31);
        let n = 20_000;
        let (mut ib, mut mb, mut iu, mut mu) = (0.0, 0.0, 0.0, 0.0);
        for k in 0..n {
            // Midpoint rule on n cells: error O(h²) far below the bounds.
            let t = t0 + (k as f64 + 0.5) * (t1 - t0) / n as f64;
            let h = (t1 - t0) / n as f64;
            let [b, d1, d2] = beta(t);
            let u = f.command(b, [d1, d2]);
            // The servo's equation with δ = β: ω²(u − β) = β̈ + 2ζω β̇.
            assert!((w * w * (u - b) - (d2 + 2.0 * z * w * d1)).abs() < 1e-12);
            ib += b * h;
            mb += (t1 - t) * b * h;
            iu += u * h;
            mu += (t1 - t) * u * h;
        }
        let (s, e) = (beta(t0), beta(t1));
        let got = f.impulse(
            &Impulse {
                duration: t1 - t0,
                integral: ib,
                moment: mb,
            },
            [s[0], s[1]],
            [e[0], e[1]],
        );
        assert!(
            (got.integral - iu).abs() < 1e-12 * iu.abs().max(1e-6),
            "{} vs {iu}",
            got.integral
        );
        assert!((got.moment - mu).abs() < 1e-12, "{} vs {mu}", got.moment);
        assert!(
            (got.integral - ib).abs() > 1e-6,
            "the feed-forward moved the impulse"
        );
        assert_eq!(FeedForward::new(0.0, 0.7).unwrap(), None);
        assert!(FeedForward::new(-1.0, 0.7).is_err());
        assert!(FeedForward::new(15.0, 0.0).is_err());
        assert!(FeedForward::new(f64::NAN, 0.7).is_err());
    }

    /// Dead-beat: a step of the wrong size leaves a debt that the next two
    /// holds pay back exactly, for a command that is constant afterwards.
    #[test]
    fn what_is_owed_is_paid_back_in_two_steps() {
        let beta = 0.05;
        let mut hold = Hold::default();
        // The look-ahead assumed 10 ms at β = 0.05, the master then held
        // 0 over a first step (say, a master that started from 0).
        hold.record(&Impulse {
            duration: 0.01,
            integral: beta * 0.01,
            moment: beta * 0.01 * 0.01 / 2.0,
        });
        assert!(hold.owed[0] > 0.0);
        for _ in 0..2 {
            hold.set_next(beta, 0.01);
            hold.record(&Impulse {
                duration: 0.01,
                integral: beta * 0.01,
                moment: beta * 0.01 * 0.01 / 2.0,
            });
        }
        assert!(
            hold.owed[0].abs() < 1e-17 && hold.owed[1].abs() < 1e-19,
            "{:?}",
            hold.owed
        );
        hold.set_next(beta, 0.01);
        assert!((hold.value - beta).abs() < 1e-15);
    }
}
