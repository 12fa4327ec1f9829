//! sin and cos of nearby angles by the angle-addition theorem.
//!
//! Within one step the solver needs sin α and cos α at α_{i−1}, at the
//! extrapolated stage values, and at every fixed-point iterate: angles that
//! differ by ~1e-6 rad. One libm `sin_cos` per step gives the base; the others
//! follow from `sin(a+δ) = sin a cos δ + cos a sin δ`,
//! `cos(a+δ) = cos a cos δ − sin a sin δ`, with cos δ and sin δ by their Taylor
//! series to δ⁶ and δ⁷: for |δ| ≤ 1e-3 the truncation is below 1e-21, far
//! under rounding, so the results differ from libm's by rounding only (an
//! ulp or two). Larger increments go to libm.

/// An angle with its sine and cosine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SinCos {
    /// The angle, rad.
    pub angle: f64,
    /// sin(angle).
    pub sin: f64,
    /// cos(angle).
    pub cos: f64,
}

/// Largest increment taken by the series, rad.
const MAX_STEP: f64 = 1e-3;

/// Largest increment taken by the short series (to δ² and δ³: the next terms,
/// δ⁴/24 and δ⁵/120, are below 5e-22 there), rad.
const SHORT_STEP: f64 = 1e-5;

/// 1/n for the series' denominators.
const INV: [f64; 43] = {
    let mut t = [0.0; 43];
    let mut n = 1;
    while n < 43 {
        t[n] = 1.0 / n as f64;
        n += 1;
    }
    t
};

impl SinCos {
    /// sin and cos by libm.
    #[inline]
    pub fn new(angle: f64) -> Self {
        let (sin, cos) = angle.sin_cos();
        SinCos { angle, sin, cos }
    }

    /// sin and cos of `angle`, from this one when it is near.
    #[inline]
    pub fn at(&self, angle: f64) -> Self {
        let d = angle - self.angle;
        if d.is_nan() || d.abs() > MAX_STEP {
            return SinCos::new(angle);
        }
        // The series' divisions as products with the reciprocals (the compiler
        // may not do that itself: 1/12 is not exact): it changes the inner
        // terms by an ulp of quantities ≤ 1e-7 of the result, below its rounding.
        let d2 = d * d;
        if d.abs() <= SHORT_STEP {
            return SinCos {
                angle,
                sin: self.sin * (1.0 - d2 * 0.5) + self.cos * (d - d * d2 * INV[6]),
                cos: self.cos * (1.0 - d2 * 0.5) - self.sin * (d - d * d2 * INV[6]),
            };
        }
        let cd = 1.0 - d2 * 0.5 * (1.0 - d2 * INV[12] * (1.0 - d2 * INV[30]));
        let sd = d * (1.0 - d2 * INV[6] * (1.0 - d2 * INV[20] * (1.0 - d2 * INV[42])));
        SinCos {
            angle,
            sin: self.sin * cd + self.cos * sd,
            cos: self.cos * cd - self.sin * sd,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearby_angles_agree_with_libm_to_rounding() {
        for base in [-0.19, -0.01, 0.0, 0.0115, 0.05, 0.2, 1.3] {
            let b = SinCos::new(base);
            for d in [1e-9, -3e-7, 2.5e-6, -1e-4, 9.9e-4, 5e-3] {
                let a = b.at(base + d);
                let (s, c) = (base + d).sin_cos();
                assert!(
                    (a.sin - s).abs() <= 4.0 * f64::EPSILON * s.abs().max(1e-300) + 1e-18,
                    "{base} {d}: {} {s}",
                    a.sin
                );
                assert!((a.cos - c).abs() <= 4.0 * f64::EPSILON, "{base} {d}");
            }
        }
    }
}
