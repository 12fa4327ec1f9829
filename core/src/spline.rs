//! Not-a-knot cubic splines over one abscissa, for several columns at once.
//!
//! The aerodynamic table has eight coefficients over one Mach axis: they share
//! the knots, so one interval search serves all eight ([`Spline::eval`]).
//!
//! On each interval `[x_i, x_{i+1}]`, with `s = x − x_i`,
//! `S(x) = y_i + b_i s + c_i s² + d_i s³`. The second derivatives `M_i` solve the
//! usual continuity equations
//! `h_{i−1} M_{i−1} + 2(h_{i−1}+h_i) M_i + h_i M_{i+1} = 6(δ_i − δ_{i−1})`,
//! `δ_i = (y_{i+1} − y_i)/h_i`, closed by the not-a-knot conditions (S''' is
//! continuous at `x_1` and `x_{n−2}`). Eliminating `M_0` and `M_{n−1}` with those
//! two conditions leaves a diagonally dominant tridiagonal system, solved in
//! O(n) by the Thomas algorithm. With four knots the spline is the one cubic
//! through them, so cubic data are reproduced exactly.
//!
//! Outside `[x_0, x_{n−1}]` the spline is **not** extrapolated: [`Spline::eval`]
//! holds the end value and says so ([`Clamp`]), for the caller to count.

/// Where an abscissa fell relative to the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Clamp {
    /// Inside the table.
    Inside,
    /// Below the first knot: the first row's values were used.
    Below,
    /// Above the last knot: the last row's values were used.
    Above,
}

/// Cubic pieces of `N` columns over shared knots.
#[derive(Debug, Clone)]
pub struct Spline<const N: usize> {
    x: Vec<f64>,
    /// Per interval, per column: `[y_i, b_i, c_i, d_i]`.
    pieces: Vec<[[f64; 4]; N]>,
    /// The last row, held above the table.
    last: [f64; N],
}

impl<const N: usize> Spline<N> {
    /// Builds the spline. `x` must be strictly increasing and finite, with at
    /// least 4 knots, and `rows[i]` is the row at `x[i]`; the table loader
    /// checks both before calling this (it panics otherwise).
    pub fn new(x: &[f64], rows: &[[f64; N]]) -> Self {
        let n = x.len();
        assert!(n >= 4 && rows.len() == n, "spline needs 4 or more rows");
        assert!(x.windows(2).all(|w| w[1] > w[0]), "knots must increase");
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let mut pieces = vec![[[0.0; 4]; N]; n - 1];
        let mut y = vec![0.0; n];
        for col in 0..N {
            for (yi, row) in y.iter_mut().zip(rows) {
                *yi = row[col];
            }
            let m = second_derivatives(&h, &y);
            for i in 0..n - 1 {
                let delta = (y[i + 1] - y[i]) / h[i];
                pieces[i][col] = [
                    y[i],
                    delta - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0,
                    m[i] / 2.0,
                    (m[i + 1] - m[i]) / (6.0 * h[i]),
                ];
            }
        }
        Spline {
            x: x.to_vec(),
            pieces,
            last: rows[n - 1],
        }
    }

    /// The knots.
    pub fn knots(&self) -> &[f64] {
        &self.x
    }

    /// All columns at `x`, with the end value held outside the table.
    #[inline]
    pub fn eval(&self, x: f64) -> ([f64; N], Clamp) {
        let first = self.x[0];
        if x < first {
            return (self.pieces[0].map(|p| p[0]), Clamp::Below);
        }
        if x > self.x[self.x.len() - 1] {
            return (self.last, Clamp::Above);
        }
        if x.is_nan() {
            return ([f64::NAN; N], Clamp::Inside);
        }
        // Interval i with x_i <= x (the last interval includes its right end).
        let i = (self.x.partition_point(|&k| k <= x) - 1).min(self.pieces.len() - 1);
        (self.piece::<N>(i, x), Clamp::Inside)
    }

    /// [`Spline::eval`] starting the interval search at `*hint` (the interval
    /// of the previous call, kept by the caller): the abscissa moves little
    /// from one call to the next, so the search is usually one comparison.
    /// Gives exactly the values of [`Spline::eval`].
    #[inline]
    pub fn eval_hinted(&self, x: f64, hint: &mut usize) -> ([f64; N], Clamp) {
        self.eval_first_hinted::<N>(x, hint)
    }

    /// The first `M` columns only (M ≤ N), otherwise as
    /// [`Spline::eval_hinted`]: the same values, to the bit, for those columns.
    /// A caller that needs a few columns (the drag pair of the aerodynamic
    /// table) skips the work on the others.
    #[inline]
    pub fn eval_first_hinted<const M: usize>(&self, x: f64, hint: &mut usize) -> ([f64; M], Clamp) {
        const { assert!(M <= N, "more columns asked for than the spline has") };
        let last = self.pieces.len() - 1;
        let h = (*hint).min(last);
        let inside = x >= self.x[h] && (x < self.x[h + 1] || (h == last && x <= self.x[h + 1]));
        #[cfg(test)]
        crate::cold::shortcuts::count(&crate::cold::shortcuts::HINT, inside);
        if !inside {
            crate::cold::rare();
            let (r, clamp) = self.eval(x);
            if clamp == Clamp::Inside && x.is_finite() {
                *hint = (self.x.partition_point(|&k| k <= x) - 1).min(last);
            }
            return (std::array::from_fn(|c| r[c]), clamp);
        }
        (self.piece::<M>(h, x), Clamp::Inside)
    }

    /// All columns at `x` with their first and second derivatives in x:
    /// `[value, d/dx, d²/dx²]`; outside the table the end values, held, and
    /// derivatives of zero (the held ends are constant).
    pub fn eval_derivatives(&self, x: f64) -> [[f64; N]; 3] {
        let (value, clamp) = self.eval(x);
        if clamp != Clamp::Inside || x.is_nan() {
            return [value, [0.0; N], [0.0; N]];
        }
        let i = (self.x.partition_point(|&k| k <= x) - 1).min(self.pieces.len() - 1);
        let s = x - self.x[i];
        let p = &self.pieces[i];
        [
            value,
            std::array::from_fn(|c| {
                let [_, b, cc, d] = p[c];
                b + s * (2.0 * cc + 3.0 * d * s)
            }),
            std::array::from_fn(|c| {
                let [_, _, cc, d] = p[c];
                2.0 * cc + 6.0 * d * s
            }),
        ]
    }

    /// The cubic of interval i at x, as `(y + b s) + s² (c + d s)` (Estrin's
    /// grouping: two short chains instead of Horner's three nested steps,
    /// same value to rounding).
    #[inline]
    fn piece<const M: usize>(&self, i: usize, x: f64) -> [f64; M] {
        let s = x - self.x[i];
        let s2 = s * s;
        let p = &self.pieces[i];
        std::array::from_fn(|c| {
            let [a, b, cc, d] = p[c];
            (a + b * s) + s2 * (cc + d * s)
        })
    }
}

/// Second derivatives `M_0 … M_{n−1}` of the not-a-knot spline (n ≥ 4).
fn second_derivatives(h: &[f64], y: &[f64]) -> Vec<f64> {
    let n = y.len();
    let k = n - 2; // unknowns M_1 … M_{n−2}
    let delta: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Tridiagonal rows i = 1 … n−2: sub[j] M_{j} + diag[j] M_{j+1} + sup[j] M_{j+2} = r[j].
    let mut sub = vec![0.0; k];
    let mut diag = vec![0.0; k];
    let mut sup = vec![0.0; k];
    let mut r = vec![0.0; k];
    for j in 0..k {
        let i = j + 1;
        sub[j] = h[i - 1];
        diag[j] = 2.0 * (h[i - 1] + h[i]);
        sup[j] = h[i];
        r[j] = 6.0 * (delta[i] - delta[i - 1]);
    }
    // Not-a-knot at x_1: M_0 = ((h0 + h1) M_1 − h0 M_2) / h1, folded into row 1.
    let (h0, h1) = (h[0], h[1]);
    diag[0] += h0 * (h0 + h1) / h1;
    sup[0] -= h0 * h0 / h1;
    // Not-a-knot at x_{n−2}: M_{n−1} = ((a + b) M_{n−2} − a M_{n−3}) / b,
    // with a = h_{n−2}, b = h_{n−3}, folded into row n−2.
    let (a, b) = (h[n - 2], h[n - 3]);
    diag[k - 1] += a * (a + b) / b;
    sub[k - 1] -= a * a / b;
    let mut m = vec![0.0; n];
    thomas(&sub, &mut diag, &sup, &mut r, &mut m[1..=k]);
    m[0] = ((h0 + h1) * m[1] - h0 * m[2]) / h1;
    m[n - 1] = ((a + b) * m[n - 2] - a * m[n - 3]) / b;
    m
}

/// Solves the tridiagonal system `sub[j] x[j−1] + diag[j] x[j] + sup[j] x[j+1]
/// = r[j]`, j = 0…k−1 (row 0's `sub` and row k−1's `sup` unused), by the
/// Thomas algorithm, into `x` (k ≥ 2; `diag` and `r` are overwritten). For
/// the diagonally dominant systems of the splines here.
pub(crate) fn thomas(sub: &[f64], diag: &mut [f64], sup: &[f64], r: &mut [f64], x: &mut [f64]) {
    let k = diag.len();
    for j in 1..k {
        let w = sub[j] / diag[j - 1];
        diag[j] -= w * sup[j - 1];
        r[j] -= w * r[j - 1];
    }
    x[k - 1] = r[k - 1] / diag[k - 1];
    for j in (0..k - 1).rev() {
        x[j] = (r[j] - sup[j] * x[j + 1]) / diag[j];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cubic is its own not-a-knot spline, whatever the knots: the spline
    /// must reproduce it between and at the knots to rounding.
    #[test]
    fn reproduces_cubics_on_uneven_knots() {
        let f = |x: f64| 0.5 - 1.25 * x + 0.75 * x * x - 0.2 * x * x * x;
        let g = |x: f64| 3.0 * x * x * x - x;
        for n in [4usize, 5, 7, 12] {
            let x: Vec<f64> = (0..n).map(|i| (i as f64).powf(1.3) * 0.7 - 1.0).collect();
            let rows: Vec<[f64; 2]> = x.iter().map(|&x| [f(x), g(x)]).collect();
            let s = Spline::new(&x, &rows);
            for k in 0..=200 {
                let xe = (x[0] + (x[n - 1] - x[0]) * k as f64 / 200.0).min(x[n - 1]);
                let ([a, b], c) = s.eval(xe);
                assert_eq!(c, Clamp::Inside);
                assert!((a - f(xe)).abs() < 1e-12, "n={n} x={xe} {a} vs {}", f(xe));
                assert!((b - g(xe)).abs() < 1e-10 * (1.0 + g(xe).abs()));
            }
        }
    }

    #[test]
    fn derivatives_are_the_cubics_own() {
        // A cubic is its own spline: its derivatives exactly, in and out.
        let f = |x: f64| 0.5 - 1.25 * x + 0.75 * x * x - 0.2 * x * x * x;
        let d1 = |x: f64| -1.25 + 1.5 * x - 0.6 * x * x;
        let d2 = |x: f64| 1.5 - 1.2 * x;
        let x: Vec<f64> = (0..6).map(|i| (i as f64).powf(1.3) * 0.7 - 1.0).collect();
        let rows: Vec<[f64; 1]> = x.iter().map(|&x| [f(x)]).collect();
        let s = Spline::new(&x, &rows);
        for k in 0..=50 {
            let xe = x[0] + (x[5] - x[0]) * k as f64 / 50.0;
            let [[v], [a], [b]] = s.eval_derivatives(xe);
            assert!((v - f(xe)).abs() < 1e-12);
            assert!((a - d1(xe)).abs() < 1e-10, "x={xe} {a} vs {}", d1(xe));
            assert!((b - d2(xe)).abs() < 1e-9, "x={xe} {b} vs {}", d2(xe));
        }
        let [[v], [a], [b]] = s.eval_derivatives(x[5] + 1.0);
        assert_eq!((v, a, b), (s.eval(x[5]).0[0], 0.0, 0.0));
        assert_eq!(s.eval_derivatives(x[0] - 1.0)[1], [0.0]);
    }

    #[test]
    fn interpolates_the_knots_and_is_smooth() {
        let x: Vec<f64> = (0..9).map(|i| i as f64 * 0.5).collect();
        let rows: Vec<[f64; 1]> = x.iter().map(|&x: &f64| [x.sin()]).collect();
        let s = Spline::new(&x, &rows);
        for (xi, r) in x.iter().zip(&rows) {
            assert!((s.eval(*xi).0[0] - r[0]).abs() < 1e-15);
        }
        // Spline error for sin with h = 0.5 is O(h^4): well below 1e-2.
        for k in 0..80 {
            let xe = k as f64 * 0.05;
            assert!((s.eval(xe).0[0] - xe.sin()).abs() < 5e-3);
        }
    }

    #[test]
    fn hinted_evaluation_equals_plain_evaluation() {
        let x: Vec<f64> = (0..12).map(|i| (i as f64).powf(1.2)).collect();
        let rows: Vec<[f64; 2]> = x.iter().map(|&x: &f64| [x.sin(), x.cos() * x]).collect();
        let s = Spline::new(&x, &rows);
        let mut hint = 0;
        for k in -20..300 {
            let xe = k as f64 * 0.07;
            assert_eq!(s.eval_hinted(xe, &mut hint), s.eval(xe), "x = {xe}");
        }
        for k in (0..300).rev() {
            let xe = k as f64 * 0.07;
            assert_eq!(s.eval_hinted(xe, &mut hint), s.eval(xe), "x = {xe}");
        }
        assert_eq!(s.eval_hinted(x[11], &mut hint), s.eval(x[11]));
        // The first column alone: the same values to the bit, and the same clamp.
        let mut hint = 0;
        for k in -20..300 {
            let xe = k as f64 * 0.07;
            let ([a, _], c) = s.eval(xe);
            assert_eq!(
                s.eval_first_hinted::<1>(xe, &mut hint),
                ([a], c),
                "x = {xe}"
            );
        }
    }

    #[test]
    fn holds_end_values_outside() {
        let x = [1.0, 2.0, 3.0, 4.0];
        let rows = [[10.0], [20.0], [25.0], [27.0]];
        let s = Spline::new(&x, &rows);
        assert_eq!(s.eval(0.5), ([10.0], Clamp::Below));
        assert_eq!(s.eval(9.0), ([27.0], Clamp::Above));
        let (v, c) = s.eval(4.0);
        assert!((v[0] - 27.0).abs() < 1e-12 && c == Clamp::Inside);
    }
}
