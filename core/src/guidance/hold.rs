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
