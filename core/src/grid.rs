//! The internal step grid: steps no larger than Δt that land exactly on the
//! thrust and mass breakpoints and on every requested time.
//!
//! Between the current time and the target, each stretch up to the next
//! breakpoint is split into `n = ⌈L/Δt⌉ · 2^refinement` equal steps, the k-th
//! point at `t + L·k/n` and the last exactly at the stretch's end. Halving Δt by
//! raising `refinement` doubles every stretch's count, so successive grids nest
//! exactly (bit for bit: `(2a)/(2n) = a/n` in floating point).
//!
//! A breakpoint closer than [`TIME_SLACK`] to the start of a stretch counts as
//! passed, and one closer than that to the target is not split off (the step
//! that ends at the target takes the stage of most of its length): no step is
//! ever a rounding-error sliver, which the backward differences would turn into
//! a division by almost zero.

use crate::vehicle::{Stage, Vehicle};

/// Times closer than this are one instant, s.
pub const TIME_SLACK: f64 = 1e-9;

/// One stretch of equal steps within one stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stretch {
    /// Start time, s.
    pub start: f64,
    /// End time, s.
    pub end: f64,
    /// Number of equal steps.
    pub steps: u64,
    /// The stage all its steps lie in.
    pub stage: Stage,
}

impl Stretch {
    /// Time of the k-th point, k = 1…steps; the last is exactly `end`.
    #[inline]
    pub fn time(&self, k: u64) -> f64 {
        if k >= self.steps {
            self.end
        } else {
            self.start + (self.end - self.start) * k as f64 / self.steps as f64
        }
    }
}

/// ⌈q⌉ as a step count, at least 1 (`q.ceil().max(1.0) as u64`, without the
/// libm call that `ceil` is on baseline x86-64: truncate, then round up when
/// something was cut off; exact for the counts a grid can have).
#[inline]
fn ceil_count(q: f64) -> u64 {
    let n = q as u64; // saturating: NaN and negatives give 0
    let n = if (n as f64) < q { n + 1 } else { n };
    n.max(1)
}

/// The next stretch from `t` toward `target`, or `None` when `t` is already at
/// the target (within [`TIME_SLACK`]).
pub fn next_stretch(
    vehicle: &Vehicle,
    t: f64,
    target: f64,
    dt: f64,
    refinement: u32,
) -> Option<Stretch> {
    if target - t <= TIME_SLACK {
        return None;
    }
    let mut end = target;
    for &bp in vehicle.breakpoints() {
        if bp > t + TIME_SLACK && bp < end - TIME_SLACK {
            end = bp;
            break;
        }
    }
    let len = end - t;
    let base = ceil_count((len / dt) - 1e-9);
    Some(Stretch {
        start: t,
        end,
        steps: base << refinement,
        stage: vehicle.stage_at(0.5 * (t + end)),
    })
}

#[cfg(test)]
mod tests {
    use super::ceil_count;

    #[test]
    fn ceil_count_is_ceil_at_least_one() {
        for q in [
            -3.0_f64,
            -0.5,
            0.0,
            1e-12,
            0.999_999,
            1.0,
            1.0 + 1e-15,
            2.5,
            1000.0,
            999.999_999_999,
            4.0e9 + 0.5,
        ] {
            let want = q.ceil().max(1.0) as u64;
            assert_eq!(ceil_count(q), want, "q = {q}");
        }
        assert_eq!(ceil_count(f64::NAN), 1);
    }
}
