//! Backward-difference weights for α̇ and α̈ on any grid, eqs. (14)-(16).
//!
//! The paper differentiates the α history with second-order backward
//! differences on a uniform step Δt (eq. 15):
//!
//! ```text
//! α̇_i = (3 α_i − 4 α_{i−1} + α_{i−2}) / (2Δt)
//! α̈_i = (2 α_i − 5 α_{i−1} + 4 α_{i−2} − α_{i−3}) / Δt²
//! ```
//!
//! These are the first derivative of the quadratic through the last three
//! points and the second derivative of the cubic through the last four, both
//! taken at the newest point. `lagrange_weights` (in the tests) computes the same
//! derivatives of the interpolating polynomial on a **non-uniform** grid
//! (Fornberg's algorithm, B. Fornberg, "Calculation of weights in finite
//! difference formulas", SIAM Review 40 (1998) 685-691), which reduces to (15)
//! when the steps are equal, so the FMU can take communication steps of any size.
//!
//! **Startup** (eq. 16, whose formulas the scan lost). At steps 1 and 2 fewer
//! than four α values exist, but α0, α̇0 = q0 and α̈0 = ε0 are known. We use the
//! derivatives of the polynomial that matches every datum known at that step:
//!
//! * step 1: the cubic p with p(t0) = α0, p'(t0) = q0, p''(t0) = ε0, p(t1) = α1;
//! * step 2: the quartic with those three conditions at t0 and p(t1) = α1,
//!   p(t2) = α2.
//!
//! α̇_i = p'(t_i) and α̈_i = p''(t_i) are linear in the data, so they keep the
//! form (14) `α̇_i = b1 α_i + b2`, `α̈_i = c1 α_i + c2`, with b1, c1 the weights of
//! the unknown α_i and b2, c2 the rest. On a uniform grid, step 1 gives
//! `b1 = 3/Δt`, `c1 = 6/Δt²`: the weights of the cubic Hermite–Birkhoff problem;
//! [`confluent_weights`] computes them for any data set of values and
//! derivatives by solving the small linear system `Σ_j w_j L_j(τ^k) = L*(τ^k)`,
//! k = 0…n−1, in the scaled variable `τ = (t − t*)/Δt` (which keeps it well
//! conditioned). Both give formulas exact for polynomials of the degree used.

/// Weights `w[j][k]` such that the k-th derivative at `z` of the polynomial
/// interpolating `(x[j], f_j)` is `Σ_j w[j][k] f_j`, for k = 0…M−1, with `P`
/// nodes (Fornberg 1998, algorithm of section 3). Requires distinct nodes.
#[cfg(test)]
pub fn lagrange_weights<const P: usize, const M: usize>(z: f64, x: &[f64; P]) -> [[f64; M]; P] {
    let mut c = [[0.0; M]; P];
    let m = M - 1;
    let mut c1 = 1.0;
    let mut c4 = x[0] - z;
    c[0][0] = 1.0;
    for i in 1..P {
        let mn = i.min(m);
        let mut c2 = 1.0;
        let c5 = c4;
        c4 = x[i] - z;
        for j in 0..i {
            let c3 = x[i] - x[j];
            c2 *= c3;
            if j == i - 1 {
                for k in (1..=mn).rev() {
                    c[i][k] = c1 * (k as f64 * c[i - 1][k - 1] - c5 * c[i - 1][k]) / c2;
                }
                c[i][0] = -c1 * c5 * c[i - 1][0] / c2;
            }
            for k in (1..=mn).rev() {
                c[j][k] = (c4 * c[j][k] - k as f64 * c[j][k - 1]) / c3;
            }
            c[j][0] = c4 * c[j][0] / c3;
        }
        c1 = c2;
    }
    c
}

/// Weights of the first derivative at `x[0]` of the quadratic through
/// `x[0], x[1], x[2]` (closed form of `lagrange_weights` for this stencil):
/// with `h1 = x0 − x1`, `h2 = x1 − x2`, `H = h1 + h2`,
/// `w = [1/h1 + 1/H, −H/(h1 h2), h1/(h2 H)]`, i.e. `[3, −4, 1]/(2Δt)` when uniform.
#[inline]
pub fn first_derivative_3(x: &[f64; 3]) -> [f64; 3] {
    let (h1, h2) = (x[0] - x[1], x[1] - x[2]);
    let big = h1 + h2;
    [1.0 / h1 + 1.0 / big, -big / (h1 * h2), h1 / (h2 * big)]
}

/// Weights of the second derivative at `x[0]` of the cubic through the four
/// nodes (closed form of `lagrange_weights`): with `d_m = x0 − x_m`,
/// `w_0 = 2(d1 + d2 + d3)/(d1 d2 d3)` and, for j ≠ 0,
/// `w_j = 2(d_a + d_b) / Π_{m≠j} (x_j − x_m)` where {a, b} are the two other
/// nodes besides 0 and j; `[2, −5, 4, −1]/Δt²` when uniform.
#[inline]
pub fn second_derivative_4(x: &[f64; 4]) -> [f64; 4] {
    let d = [0.0, x[0] - x[1], x[0] - x[2], x[0] - x[3]];
    let w0 = 2.0 * (d[1] + d[2] + d[3]) / (d[1] * d[2] * d[3]);
    let w = |j: usize, a: usize, b: usize| {
        2.0 * (d[a] + d[b]) / ((x[j] - x[0]) * (x[j] - x[a]) * (x[j] - x[b]))
    };
    [w0, w(1, 2, 3), w(2, 1, 3), w(3, 1, 2)]
}

/// Weights of the value at `t` of the quadratic through three nodes
/// (Lagrange basis; used to extrapolate α to the Runge-Kutta stage times).
#[inline]
pub fn interpolate_3(t: f64, x: &[f64; 3]) -> [f64; 3] {
    let (a, b, c) = (t - x[0], t - x[1], t - x[2]);
    [
        b * c / ((x[0] - x[1]) * (x[0] - x[2])),
        a * c / ((x[1] - x[0]) * (x[1] - x[2])),
        a * b / ((x[2] - x[0]) * (x[2] - x[1])),
    ]
}

/// One datum of a Hermite–Birkhoff interpolation problem: the `order`-th
/// derivative of the polynomial at time `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Datum {
    /// Time, s.
    pub t: f64,
    /// Derivative order: 0 for a value, 1 for a rate, 2 for an acceleration.
    pub order: u32,
}

/// Largest number of data [`confluent_weights`] takes (the quartic of step 2).
pub const MAX_DATA: usize = 5;

/// Weights `w_j` such that `p^(order)(t_star) = Σ_j w_j d_j` for the polynomial
/// p of degree `data.len() − 1` matching the data `d_j` described by `data`.
/// `scale` is a typical step (s), used only to condition the system. Returns
/// `None` when the data do not determine the polynomial (a singular system).
pub fn confluent_weights(
    data: &[Datum],
    t_star: f64,
    order: u32,
    scale: f64,
) -> Option<[f64; MAX_DATA]> {
    let n = data.len();
    assert!(n <= MAX_DATA && n > 0);
    // A[k][j] = L_j(τ^k), the j-th datum functional applied to the k-th
    // monomial in τ = (t − t*)/scale; r[k] = (d/dτ)^order τ^k at τ = 0.
    let mut a = [[0.0; MAX_DATA]; MAX_DATA];
    let mut r = [0.0; MAX_DATA];
    for k in 0..n {
        for (j, d) in data.iter().enumerate() {
            let tau = (d.t - t_star) / scale;
            a[k][j] = monomial_derivative(k as u32, d.order, tau);
        }
        r[k] = monomial_derivative(k as u32, order, 0.0);
    }
    let w = solve(&mut a, &mut r, n)?;
    // Back to time units: p^(o*)(t*) = scale^−o* Σ w_j scale^{o_j} d_j.
    let mut out = [0.0; MAX_DATA];
    for (j, d) in data.iter().enumerate() {
        out[j] = w[j] * scale.powi(d.order as i32 - order as i32);
    }
    Some(out)
}

/// (d/dτ)^o τ^k at τ.
fn monomial_derivative(k: u32, o: u32, tau: f64) -> f64 {
    if o > k {
        return 0.0;
    }
    let falling: f64 = ((k - o + 1)..=k).map(f64::from).product();
    falling * tau.powi((k - o) as i32)
}

/// Solves the n×n system `a w = r` by Gaussian elimination with partial
/// pivoting; `None` if it is singular.
#[allow(clippy::needless_range_loop)] // row and column indices are the algorithm
fn solve(
    a: &mut [[f64; MAX_DATA]; MAX_DATA],
    r: &mut [f64; MAX_DATA],
    n: usize,
) -> Option<[f64; MAX_DATA]> {
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() < 1e-300 || !a[piv][col].is_finite() {
            return None;
        }
        a.swap(col, piv);
        r.swap(col, piv);
        for row in col + 1..n {
            let f = a[row][col] / a[col][col];
            for k in col..n {
                a[row][k] -= f * a[col][k];
            }
            r[row] -= f * r[col];
        }
    }
    let mut w = [0.0; MAX_DATA];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| a[row][k] * w[k]).sum();
        w[row] = (r[row] - s) / a[row][row];
    }
    Some(w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1.0)
    }

    /// On a uniform grid the weights are those of eq. (15).
    #[test]
    fn uniform_grid_gives_eq_15() {
        for dt in [1e-3, 0.01, 0.37] {
            let t = 2.0;
            let w1 = lagrange_weights::<3, 2>(t, &[t, t - dt, t - 2.0 * dt]);
            let b = [1.5 / dt, -2.0 / dt, 0.5 / dt];
            for j in 0..3 {
                assert!(close(w1[j][1], b[j], 1e-10), "{:?}", w1);
            }
            let w2 = lagrange_weights::<4, 3>(t, &[t, t - dt, t - 2.0 * dt, t - 3.0 * dt]);
            let c = [2.0, -5.0, 4.0, -1.0].map(|v| v / (dt * dt));
            for j in 0..4 {
                assert!(close(w2[j][2], c[j], 1e-9), "{:?}", w2);
            }
        }
    }

    /// On an uneven grid the weights differentiate cubics exactly.
    #[test]
    fn uneven_grid_is_exact_for_cubics() {
        let p = |t: f64| 0.3 - 2.0 * t + 1.5 * t * t + 0.8 * t * t * t;
        let dp = |t: f64| -2.0 + 3.0 * t + 2.4 * t * t;
        let ddp = |t: f64| 3.0 + 4.8 * t;
        let x = [1.0, 0.93, 0.9, 0.71];
        let w = lagrange_weights::<4, 3>(x[0], &x);
        let (v, d, dd) = (0..4).fold((0.0, 0.0, 0.0), |(v, d, dd), j| {
            (
                v + w[j][0] * p(x[j]),
                d + w[j][1] * p(x[j]),
                dd + w[j][2] * p(x[j]),
            )
        });
        assert!(close(v, p(1.0), 1e-12));
        assert!(close(d, dp(1.0), 1e-11));
        assert!(close(dd, ddp(1.0), 1e-9));
    }

    /// Step 1 of the startup: the cubic through α0, q0, ε0 at t0 and α1 at t1.
    /// On a uniform grid its weights are b1 = 3/Δt, c1 = 6/Δt²; and it is exact
    /// for any cubic.
    #[test]
    fn startup_cubic_is_exact() {
        let dt = 1e-3;
        let data = [
            Datum { t: 0.0, order: 0 },
            Datum { t: 0.0, order: 1 },
            Datum { t: 0.0, order: 2 },
            Datum { t: dt, order: 0 },
        ];
        let w1 = confluent_weights(&data, dt, 1, dt).unwrap();
        let w2 = confluent_weights(&data, dt, 2, dt).unwrap();
        assert!(close(w1[3], 3.0 / dt, 1e-12));
        assert!(close(w2[3], 6.0 / (dt * dt), 1e-12));
        let p = |t: f64| 0.01 + 0.5 * t - 3.0 * t * t + 40.0 * t * t * t;
        let vals = [p(0.0), 0.5, -6.0, p(dt)];
        let d: f64 = (0..4).map(|j| w1[j] * vals[j]).sum();
        let dd: f64 = (0..4).map(|j| w2[j] * vals[j]).sum();
        assert!(close(d, 0.5 - 6.0 * dt + 120.0 * dt * dt, 1e-9));
        assert!(close(dd, -6.0 + 240.0 * dt, 1e-7));
    }

    /// Step 2: the quartic, exact for quartics on an uneven grid.
    #[test]
    fn startup_quartic_is_exact() {
        let (t1, t2) = (0.7e-3, 1.9e-3);
        let data = [
            Datum { t: 0.0, order: 0 },
            Datum { t: 0.0, order: 1 },
            Datum { t: 0.0, order: 2 },
            Datum { t: t1, order: 0 },
            Datum { t: t2, order: 0 },
        ];
        let p = |t: f64| 0.02 + 0.1 * t + 2.0 * t * t - 50.0 * t.powi(3) + 9e3 * t.powi(4);
        let dp = |t: f64| 0.1 + 4.0 * t - 150.0 * t * t + 36e3 * t.powi(3);
        let ddp = |t: f64| 4.0 - 300.0 * t + 108e3 * t * t;
        let vals = [p(0.0), 0.1, 4.0, p(t1), p(t2)];
        for (order, want) in [(0, p(t2)), (1, dp(t2)), (2, ddp(t2))] {
            let w = confluent_weights(&data, t2, order, t2).unwrap();
            let got: f64 = (0..5).map(|j| w[j] * vals[j]).sum();
            assert!(close(got, want, 1e-8), "order {order}: {got} vs {want}");
        }
    }

    /// With values only, the confluent solver agrees with Fornberg's weights.
    #[test]
    fn confluent_matches_lagrange_for_values() {
        let x = [3.0, 2.999, 2.9975, 2.996];
        let data = x.map(|t| Datum { t, order: 0 });
        let w = lagrange_weights::<4, 3>(x[0], &x);
        for order in 0..3u32 {
            let c = confluent_weights(&data, x[0], order, 1e-3).unwrap();
            for j in 0..4 {
                assert!(close(c[j], w[j][order as usize], 1e-8), "{order} {j}");
            }
        }
    }

    /// The closed forms used on the hot path equal Fornberg's weights.
    #[test]
    fn closed_forms_match_fornberg() {
        for x in [
            [3.0, 2.999, 2.9975, 2.996],
            [1.0, 0.9, 0.7, 0.65],
            [5.0, 4.999, 4.998, 4.997],
        ] {
            let f1 = lagrange_weights::<3, 2>(x[0], &[x[0], x[1], x[2]]);
            let c1 = first_derivative_3(&[x[0], x[1], x[2]]);
            let f2 = lagrange_weights::<4, 3>(x[0], &x);
            let c2 = second_derivative_4(&x);
            let t = x[0] + 0.37 * (x[0] - x[1]);
            let f0 = lagrange_weights::<3, 1>(t, &[x[1], x[2], x[3]]);
            let c0 = interpolate_3(t, &[x[1], x[2], x[3]]);
            for j in 0..3 {
                assert!(close(c1[j], f1[j][1], 1e-11), "{x:?} {j}");
                assert!(close(c0[j], f0[j][0], 1e-11), "{x:?} {j}");
            }
            for j in 0..4 {
                assert!(
                    close(c2[j], f2[j][2], 1e-9),
                    "{x:?} {j}: {} vs {}",
                    c2[j],
                    f2[j][2]
                );
            }
        }
    }

    #[test]
    fn singular_data_are_refused() {
        let data = [Datum { t: 0.0, order: 0 }, Datum { t: 0.0, order: 0 }];
        assert!(confluent_weights(&data, 0.0, 1, 1.0).is_none());
    }
}
