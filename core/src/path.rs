//! The commanded path in the vertical plane: the paper's straight line, or a
//! curve given by its angle over arc length (the paper's deferred case).
//!
//! Coordinates: the path starts at s = 0 at the point (downrange 0, altitude
//! h0); s is the arc length along it (m), θ(s) its angle above the horizontal
//! (rad), κ = dθ/ds its curvature (1/m, **positive when the path turns
//! upward**, to the left of the direction of flight), κ' = dκ/ds (1/m²). The
//! point at s is `C(s) = (X(s), Z(s))`, `X' = cos θ`, `Z' = sin θ`, with
//! X(0) = Z(0) = 0 (the model adds h0). The unit tangent is
//! `T = (cos θ, sin θ)`, the unit normal to the left `N = (−sin θ, cos θ)`.
//!
//! * The **line** ([`Path::Line`]): θ constant, κ ≡ 0, `Z = s sin θ` (8).
//!   A table whose angles are all equal *is* the line and builds one: its
//!   numbers are the line's, to the bit.
//! * The **curve** ([`Path::Curve`]) from a table `s,theta` (at least 4 rows,
//!   s strictly increasing from 0, |θ| < 90°): θ(s) is the **cubic spline**
//!   through the rows, which is C²: κ and κ' are continuous (κ' piecewise
//!   linear), as γ̈ = κ' V² + κ V̇ in the pitch equation needs. Beyond the
//!   last row the path continues straight at the last angle, so its end
//!   conditions are θ' = 0 and θ'' = 0 at the last row (κ and κ' continuous
//!   into the straight part); a cubic spline has one condition per end, so
//!   one knot is added in the middle of the last interval, its value fixed by
//!   the second condition. The first end is not-a-knot (κ(0) and κ'(0) follow
//!   the data: a path may start curving). Before s = 0 (only a negative x0
//!   reaches it) the path is the straight line at θ(0), with κ = 0.
//! * The **position** `C(s)` is the integral of the tangent, computed once:
//!   each spline interval is cut into sub-intervals no longer than
//!   [`SUB_LENGTH`] and turning by no more than [`SUB_TURN`]; X and Z at their
//!   ends come from 8-point Gauss-Legendre quadrature of cos θ, sin θ (exact
//!   to rounding at these lengths), and between the ends from the quintic
//!   Hermite interpolant of (Z, Z' = sin θ, Z'' = κ cos θ) and the same for X.
//!   **Approximation**: its error is below `h⁶ max|Z⁽⁶⁾| / 46 080` on a
//!   sub-interval of length h, about `h SUB_TURN⁵ / 46 080` ≈ 7e-15 m at the
//!   limits (tested against adaptive quadrature).

use crate::tables::{PATH_HEADER, PathTable, TableError};

/// Longest sub-interval of the position's quintic pieces, m.
pub const SUB_LENGTH: f64 = 100.0;
/// Largest turn of the path over one sub-interval, rad.
pub const SUB_TURN: f64 = 0.005;

/// The path's angle and curvature at one arc length.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PathPoint {
    /// Path angle γ = θ(s) above the horizontal, rad.
    pub gamma: f64,
    /// sin γ.
    pub sin: f64,
    /// cos γ.
    pub cos: f64,
    /// Curvature κ = dθ/ds, 1/m (positive turning upward).
    pub kappa: f64,
    /// dκ/ds, 1/m².
    pub dkappa: f64,
}

/// A straight line at angle θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line {
    /// Angle above the horizontal θ, rad.
    pub theta: f64,
    /// sin θ.
    pub sin: f64,
    /// cos θ.
    pub cos: f64,
}

impl Line {
    /// The line at angle `theta` (rad).
    pub fn new(theta: f64) -> Self {
        Line {
            theta,
            sin: theta.sin(),
            cos: theta.cos(),
        }
    }

    /// The line's angle, κ = κ' = 0.
    #[inline]
    pub(crate) fn point(&self) -> PathPoint {
        PathPoint {
            gamma: self.theta,
            sin: self.sin,
            cos: self.cos,
            kappa: 0.0,
            dkappa: 0.0,
        }
    }
}

/// The commanded path.
#[derive(Debug, Clone)]
pub enum Path {
    /// The paper's straight line.
    Line(Line),
    /// A curve from a table (boxed: the line is the common case).
    Curve(Box<Curve>),
}

/// One sub-interval of the position: quintic polynomials of X and Z in
/// `w = s − start`, and the spline interval it lies in.
#[derive(Debug, Clone, Copy)]
struct Sub {
    piece: usize,
    x: [f64; 6],
    z: [f64; 6],
}

/// A curved path: the spline of θ(s), the position pieces, the straight end.
#[derive(Debug, Clone)]
pub struct Curve {
    rows: Vec<[f64; 2]>,
    knots: Vec<f64>,
    /// θ on each knot interval: `[a, b, c, d]`, θ = a + b u + c u² + d u³.
    pieces: Vec<[f64; 4]>,
    /// Start of each sub-interval, then the end of the last (len = subs + 1).
    sub_s: Vec<f64>,
    subs: Vec<Sub>,
    start: Line,
    end: Line,
    /// (s, X, Z) at the last row.
    end_point: [f64; 3],
}

impl Path {
    /// The straight line at angle `theta` (rad).
    pub fn line(theta: f64) -> Self {
        Path::Line(Line::new(theta))
    }

    /// The path of a validated table ([`crate::tables::parse_path`]): the
    /// line when every angle is the same, the curve otherwise. A spline that
    /// swings outside (−90°, 90°) between rows is refused, naming the rows.
    pub fn from_table(table: &PathTable) -> Result<Self, TableError> {
        crate::tables::check_path(table)?;
        let theta0 = table.rows[0][1];
        if table.rows.iter().all(|r| r[1] == theta0) {
            return Ok(Path::line(theta0));
        }
        Curve::new(table).map(|c| Path::Curve(Box::new(c)))
    }

    /// Whether this is the straight line.
    pub fn is_line(&self) -> bool {
        matches!(self, Path::Line(_))
    }

    /// Angle and curvature at arc length `s`.
    pub fn point(&self, s: f64) -> PathPoint {
        self.point_hinted(s, &mut 0)
    }

    /// [`Path::point`] with a search hint (the sub-interval of the last call).
    #[inline]
    pub fn point_hinted(&self, s: f64, hint: &mut usize) -> PathPoint {
        match self {
            Path::Line(l) => l.point(),
            Path::Curve(c) => c.point(s, hint),
        }
    }

    /// d²κ/ds² at arc length `s`, 1/m³: the spline's θ''' (constant on each
    /// piece of the cubic; at a knot, the piece the point look-up takes); 0
    /// on the line and on the straight ends. (The output derivatives' κ̈.)
    pub fn dkappa_rate(&self, s: f64) -> f64 {
        match self {
            Path::Line(_) => 0.0,
            Path::Curve(c) => c.dkappa_rate(s),
        }
    }

    /// Position `(X, Z)` at arc length `s`, relative to the start of the path.
    pub fn position(&self, s: f64) -> (f64, f64) {
        self.position_hinted(s, &mut 0)
    }

    /// [`Path::position`] with a search hint.
    #[inline]
    pub fn position_hinted(&self, s: f64, hint: &mut usize) -> (f64, f64) {
        match self {
            Path::Line(l) => (s * l.cos, s * l.sin),
            Path::Curve(c) => c.position(s, hint),
        }
    }

    /// Z(s) (relative altitude) and sin θ(s): what one Runge-Kutta stage of
    /// V̇ needs.
    #[inline]
    pub fn z_sin_hinted(&self, s: f64, hint: &mut usize) -> (f64, f64) {
        match self {
            Path::Line(l) => (s * l.sin, l.sin),
            Path::Curve(c) => c.z_sin(s, hint),
        }
    }

    /// The foot of the normal from the point `(x, z)` (relative to the start
    /// of the path) onto the path: `(s, d)`, the arc length of the foot and
    /// the signed normal distance `d = (P − C(s))·N(s)`, positive to the left
    /// of the direction of flight (above a climbing path). Meant for points
    /// within the radius of curvature of the path (|κ d| < 1), where the foot
    /// is unique.
    pub fn foot(&self, (x, z): (f64, f64)) -> (f64, f64) {
        match self {
            Path::Line(l) => (x * l.cos + z * l.sin, -x * l.sin + z * l.cos),
            Path::Curve(c) => c.foot((x, z)),
        }
    }
}

impl Curve {
    fn new(table: &PathTable) -> Result<Self, TableError> {
        let rows = table.rows.clone();
        let n = rows.len();
        let s: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let th: Vec<f64> = rows.iter().map(|r| r[1]).collect();
        // Knots: the rows, with one more in the middle of the last interval.
        let mid = 0.5 * (s[n - 2] + s[n - 1]);
        let mut knots = s[..n - 1].to_vec();
        knots.push(mid);
        knots.push(s[n - 1]);
        // The spline is linear in the added knot's value y: M_last(y) is
        // affine; choose y so that θ''(s_last) = 0 (θ'(s_last) = 0 is the
        // clamped end of both solves).
        let values = |y: f64| {
            let mut v = th[..n - 1].to_vec();
            v.push(y);
            v.push(th[n - 1]);
            v
        };
        let y_lin = 0.5 * (th[n - 2] + th[n - 1]);
        let m0 = second_derivatives(&knots, &values(y_lin));
        let m1 = second_derivatives(&knots, &values(y_lin + 1.0));
        let slope = m1[n] - m0[n];
        let y = match y_lin - m0[n] / slope {
            y if y.is_finite() => y,
            _ => y_lin,
        };
        let v = values(y);
        let m = second_derivatives(&knots, &v);
        let pieces: Vec<[f64; 4]> = (0..knots.len() - 1)
            .map(|i| {
                let h = knots[i + 1] - knots[i];
                let delta = (v[i + 1] - v[i]) / h;
                [
                    v[i],
                    delta - h * (2.0 * m[i] + m[i + 1]) / 6.0,
                    m[i] / 2.0,
                    (m[i + 1] - m[i]) / (6.0 * h),
                ]
            })
            .collect();
        let mut c = Curve {
            rows,
            knots,
            pieces,
            sub_s: Vec::new(),
            subs: Vec::new(),
            start: Line::new(th[0]),
            end: Line::new(th[n - 1]),
            end_point: [s[n - 1], 0.0, 0.0],
        };
        c.check_range(table)?;
        c.build_position();
        Ok(c)
    }

    /// θ, κ, κ' on piece `p` at `u = s − knot_p`.
    #[inline]
    fn theta(&self, p: usize, u: f64) -> (f64, f64, f64) {
        let [a, b, c, d] = self.pieces[p];
        (
            a + u * (b + u * (c + u * d)),
            b + u * (2.0 * c + 3.0 * d * u),
            2.0 * c + 6.0 * d * u,
        )
    }

    /// Refuses a spline that leaves (−90°, 90°) between rows: the extrema of
    /// each cubic piece are at its ends or where θ' = 0.
    fn check_range(&self, table: &PathTable) -> Result<(), TableError> {
        let limit = std::f64::consts::FRAC_PI_2;
        for (p, w) in self.knots.windows(2).enumerate() {
            let h = w[1] - w[0];
            let [_, b, c, d] = self.pieces[p];
            // Roots of b + 2c u + 3d u² in (0, h).
            let mut us = vec![0.0, h];
            if d != 0.0 {
                let disc = 4.0 * c * c - 12.0 * d * b;
                if disc >= 0.0 {
                    let r = disc.sqrt();
                    us.extend([(-2.0 * c + r) / (6.0 * d), (-2.0 * c - r) / (6.0 * d)]);
                }
            } else if c != 0.0 {
                us.push(-b / (2.0 * c));
            }
            for u in us.into_iter().filter(|u| (0.0..=h).contains(u)) {
                let (theta, _, _) = self.theta(p, u);
                if theta.abs() >= limit {
                    let i =
                        (self.rows.partition_point(|r| r[0] <= w[0]) - 1).min(self.rows.len() - 2);
                    return Err(TableError {
                        file: table.source.clone(),
                        line: None,
                        column: Some(PATH_HEADER[1].to_string()),
                        problem: format!(
                            "between data rows {} and {} (s = {} to {} m) the spline through the rows reaches theta = {:.3} deg at s = {} m, outside (-90 deg, 90 deg): add rows there",
                            i + 1,
                            i + 2,
                            self.rows[i][0],
                            self.rows[i + 1][0],
                            theta.to_degrees(),
                            w[0] + u
                        ),
                    });
                }
            }
        }
        Ok(())
    }

    /// The sub-intervals and the quintic pieces of X and Z.
    fn build_position(&mut self) {
        // 8-point Gauss-Legendre on [-1, 1].
        const GL: [(f64, f64); 8] = [
            (-0.960_289_856_497_536_2, 0.101_228_536_290_376_26),
            (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
            (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
            (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
            (0.183_434_642_495_649_8, 0.362_683_783_378_362),
            (0.525_532_409_916_329, 0.313_706_645_877_887_3),
            (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
            (0.960_289_856_497_536_2, 0.101_228_536_290_376_26),
        ];
        let (mut x, mut z) = (0.0, 0.0);
        for p in 0..self.pieces.len() {
            let (k0, k1) = (self.knots[p], self.knots[p + 1]);
            let h = k1 - k0;
            let [_, b, c, d] = self.pieces[p];
            let kmax = b.abs() + 2.0 * c.abs() * h + 3.0 * d.abs() * h * h;
            let n = ((h / SUB_LENGTH).max(kmax * h / SUB_TURN).ceil() as usize).max(1);
            for j in 0..n {
                let (a, e) = (
                    k0 + h * j as f64 / n as f64,
                    k0 + h * (j + 1) as f64 / n as f64,
                );
                let e = if j + 1 == n { k1 } else { e };
                let hs = e - a;
                let (mid, half) = (0.5 * (a + e), 0.5 * hs);
                let (mut ix, mut iz) = (0.0, 0.0);
                for (xi, w) in GL {
                    let (th, _, _) = self.theta(p, mid + half * xi - k0);
                    let (sn, cs) = th.sin_cos();
                    ix += w * cs;
                    iz += w * sn;
                }
                let (x1, z1) = (x + half * ix, z + half * iz);
                let ends = |s: f64| {
                    let (th, k, _) = self.theta(p, s - k0);
                    let (sn, cs) = th.sin_cos();
                    ([cs, -k * sn], [sn, k * cs])
                };
                let ((dx0, dz0), (dx1, dz1)) = (ends(a), ends(e));
                self.sub_s.push(a);
                self.subs.push(Sub {
                    piece: p,
                    x: quintic(hs, [x, dx0[0], dx0[1]], [x1, dx1[0], dx1[1]]),
                    z: quintic(hs, [z, dz0[0], dz0[1]], [z1, dz1[0], dz1[1]]),
                });
                (x, z) = (x1, z1);
            }
        }
        self.sub_s.push(*self.knots.last().expect("knots"));
        self.end_point[1] = x;
        self.end_point[2] = z;
    }

    /// The sub-interval holding `s` (inside the table), by the hint first.
    #[inline]
    fn locate(&self, s: f64, hint: &mut usize) -> usize {
        let last = self.subs.len() - 1;
        let h = (*hint).min(last);
        if s >= self.sub_s[h] && s <= self.sub_s[h + 1] {
            return h;
        }
        let j = self.sub_s.partition_point(|&k| k <= s).clamp(1, last + 1) - 1;
        *hint = j;
        j
    }

    fn inside(&self, s: f64) -> bool {
        s >= 0.0 && s <= self.end_point[0]
    }

    fn dkappa_rate(&self, s: f64) -> f64 {
        if !self.inside(s) {
            return 0.0;
        }
        6.0 * self.pieces[self.subs[self.locate(s, &mut 0)].piece][3]
    }

    #[inline]
    pub(crate) fn point(&self, s: f64, hint: &mut usize) -> PathPoint {
        if !self.inside(s) {
            return if s < 0.0 { self.start } else { self.end }.point();
        }
        let p = self.subs[self.locate(s, hint)].piece;
        let (gamma, kappa, dkappa) = self.theta(p, s - self.knots[p]);
        let (sin, cos) = gamma.sin_cos();
        PathPoint {
            gamma,
            sin,
            cos,
            kappa,
            dkappa,
        }
    }

    #[inline]
    pub(crate) fn position(&self, s: f64, hint: &mut usize) -> (f64, f64) {
        if s < 0.0 || s.is_nan() {
            return (s * self.start.cos, s * self.start.sin);
        }
        let [se, xe, ze] = self.end_point;
        if s > se {
            return (xe + (s - se) * self.end.cos, ze + (s - se) * self.end.sin);
        }
        let j = self.locate(s, hint);
        let w = s - self.sub_s[j];
        let q = &self.subs[j];
        (horner(&q.x, w), horner(&q.z, w))
    }

    fn z_sin(&self, s: f64, hint: &mut usize) -> (f64, f64) {
        if !self.inside(s) {
            let (_, z) = self.position(s, hint);
            return (z, if s < 0.0 { self.start } else { self.end }.sin);
        }
        let j = self.locate(s, hint);
        let q = &self.subs[j];
        let (theta, _, _) = self.theta(q.piece, s - self.knots[q.piece]);
        (horner(&q.z, s - self.sub_s[j]), theta.sin())
    }

    /// The foot of the normal: `g(s) = (P − C(s))·T(s)` decreases through
    /// the foot (`g' = κ d − 1 < 0` within the radius of curvature), so the
    /// sub-interval holding it is found by bisection on the sign of g at
    /// the sub-interval ends, then Newton's method inside it, kept in the
    /// bracket. A function of the point alone (no guess): deterministic.
    fn foot(&self, (x, z): (f64, f64)) -> (f64, f64) {
        let g = |s: f64| {
            let mut hint = 0;
            let (cx, cz) = self.position(s, &mut hint);
            let pt = self.point(s, &mut hint);
            let (dx, dz) = (x - cx, z - cz);
            (
                dx * pt.cos + dz * pt.sin,
                -dx * pt.sin + dz * pt.cos,
                pt.kappa,
            )
        };
        let (along0, normal0, _) = g(0.0);
        if along0 < 0.0 || along0.is_nan() {
            // Before the start: the straight line at θ(0) through the origin.
            return (along0, normal0);
        }
        let se = self.end_point[0];
        let (along_e, normal_e, _) = g(se);
        if along_e > 0.0 {
            return (se + along_e, normal_e);
        }
        let (mut lo, mut hi) = (0usize, self.sub_s.len() - 1);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if g(self.sub_s[mid]).0 >= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (mut a, mut b) = (self.sub_s[lo], self.sub_s[hi]);
        let mut s = a;
        for _ in 0..60 {
            let (along, normal, kappa_s) = g(s);
            if along >= 0.0 {
                a = a.max(s);
            } else {
                b = b.min(s);
            }
            let slope = 1.0 - kappa_s * normal;
            let mut next = s + along / slope;
            if !(next > a && next < b && slope > 0.0) {
                next = 0.5 * (a + b);
            }
            let done =
                (next - s).abs() <= 1e-13 * (1.0 + s.abs()) || b - a <= 1e-13 * (1.0 + a.abs());
            s = next;
            if done {
                break;
            }
        }
        (s, g(s).1)
    }
}

/// p(w) = c0 + c1 w + … + c5 w⁵.
#[inline]
fn horner(c: &[f64; 6], w: f64) -> f64 {
    c[0] + w * (c[1] + w * (c[2] + w * (c[3] + w * (c[4] + w * c[5]))))
}

/// The quintic on [0, h] with value, slope and curvature `f0` at 0 and `f1`
/// at h (Hermite interpolation), as coefficients in w.
fn quintic(h: f64, f0: [f64; 3], f1: [f64; 3]) -> [f64; 6] {
    let [y0, d0, c0] = f0;
    let [y1, d1, c1] = f1;
    let a = y1 - (y0 + d0 * h + 0.5 * c0 * h * h);
    let b = d1 - (d0 + c0 * h);
    let c = c1 - c0;
    let (h2, h3) = (h * h, h * h * h);
    [
        y0,
        d0,
        0.5 * c0,
        (10.0 * a - 4.0 * b * h + 0.5 * c * h2) / h3,
        (-15.0 * a + 7.0 * b * h - c * h2) / (h3 * h),
        (6.0 * a - 3.0 * b * h + 0.5 * c * h2) / (h3 * h2),
    ]
}

/// Second derivatives of the cubic spline through `(x_i, y_i)` (n ≥ 5)
/// with the not-a-knot condition at `x_1` and the clamped end
/// `S'(x_{n−1}) = 0`: the tridiagonal system of the continuity of S' at the
/// interior knots ([`crate::spline::thomas`]).
fn second_derivatives(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = y.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let delta: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Unknowns M_1 … M_{n−1}; row j for knot j + 1.
    let k = n - 1;
    let (mut sub, mut diag, mut sup, mut r) =
        (vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k]);
    for j in 0..k - 1 {
        let i = j + 1;
        sub[j] = h[i - 1];
        diag[j] = 2.0 * (h[i - 1] + h[i]);
        sup[j] = h[i];
        r[j] = 6.0 * (delta[i] - delta[i - 1]);
    }
    // Not-a-knot at x_1: M_0 = ((h0 + h1) M_1 − h0 M_2) / h1, folded into row 0.
    let (h0, h1) = (h[0], h[1]);
    diag[0] += h0 * (h0 + h1) / h1;
    sup[0] -= h0 * h0 / h1;
    // Clamped end: S'(x_{n−1}) = δ + h (M_{n−2} + 2 M_{n−1})/6 = 0.
    let hl = h[n - 2];
    sub[k - 1] = hl;
    diag[k - 1] = 2.0 * hl;
    r[k - 1] = -6.0 * delta[n - 2];
    let mut m = vec![0.0; n];
    crate::spline::thomas(&sub, &mut diag, &sup, &mut r, &mut m[1..=k]);
    m[0] = ((h0 + h1) * m[1] - h0 * m[2]) / h1;
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(rows: &[(f64, f64)]) -> Path {
        let t = PathTable {
            source: "t".into(),
            rows: rows.iter().map(|&(s, th)| [s, th]).collect(),
        };
        Path::from_table(&t).unwrap()
    }

    /// A wavy pitch-up on uneven rows (large turns per interval).
    fn wavy() -> Path {
        let rows: Vec<(f64, f64)> = (0..12)
            .map(|i| {
                let s = 400.0 * i as f64 + 30.0 * (i as f64).sqrt();
                (s, 0.3 + 0.4 * (s / 1500.0).sin())
            })
            .collect();
        curve(&rows)
    }

    /// ∫ f over [a, b] by adaptive Simpson, to `tol`.
    fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
        /// One interval: its ends and midpoint with their values, its
        /// Simpson estimate.
        struct Piece {
            a: (f64, f64),
            m: (f64, f64),
            b: (f64, f64),
            whole: f64,
        }
        fn rec(f: &dyn Fn(f64) -> f64, p: Piece, tol: f64, depth: u32) -> f64 {
            let half = |a: (f64, f64), b: (f64, f64)| {
                let m = 0.5 * (a.0 + b.0);
                let fm = f(m);
                Piece {
                    a,
                    m: (m, fm),
                    b,
                    whole: (b.0 - a.0) / 6.0 * (a.1 + 4.0 * fm + b.1),
                }
            };
            let (l, r) = (half(p.a, p.m), half(p.m, p.b));
            let sum = l.whole + r.whole;
            if depth == 0 || (sum - p.whole).abs() <= 15.0 * tol {
                return sum + (sum - p.whole) / 15.0;
            }
            rec(f, l, tol / 2.0, depth - 1) + rec(f, r, tol / 2.0, depth - 1)
        }
        let (fa, fm, fb) = (f(a), f(0.5 * (a + b)), f(b));
        let p = Piece {
            a: (a, fa),
            m: (0.5 * (a + b), fm),
            b: (b, fb),
            whole: (b - a) / 6.0 * (fa + 4.0 * fm + fb),
        };
        rec(f, p, tol, 40)
    }

    /// The position is the integral of the tangent: against adaptive
    /// Simpson quadrature of cos θ, sin θ, inside and beyond the table.
    #[test]
    fn the_position_is_the_integral_of_the_tangent() {
        let p = wavy();
        for k in 0..60 {
            let s = 97.3 * k as f64;
            let x = simpson(&|u| p.point(u).gamma.cos(), 0.0, s, 1e-13);
            let z = simpson(&|u| p.point(u).gamma.sin(), 0.0, s, 1e-13);
            let (px, pz) = p.position(s);
            assert!(
                (px - x).abs() < 1e-9 && (pz - z).abs() < 1e-9,
                "s = {s}: ({px}, {pz}) vs ({x}, {z})"
            );
        }
    }

    /// d²κ/ds² is the central difference of dκ/ds inside each piece (exact:
    /// κ' is linear there), 0 on the line and beyond the table.
    #[test]
    fn dkappa_rate_is_the_derivative_of_dkappa() {
        let p = wavy();
        let Path::Curve(c) = &p else {
            panic!("a curve")
        };
        for w in c.knots.windows(2) {
            let s = 0.5 * (w[0] + w[1]);
            let d = 0.25 * (w[1] - w[0]);
            let fd = (p.point(s + d).dkappa - p.point(s - d).dkappa) / (2.0 * d);
            let got = p.dkappa_rate(s);
            assert!(
                (got - fd).abs() <= 1e-9 * fd.abs().max(1e-15),
                "s = {s}: {got} vs {fd}"
            );
        }
        assert!(c.pieces.iter().any(|q| q[3] != 0.0));
        assert_eq!(p.dkappa_rate(-1.0), 0.0);
        assert_eq!(p.dkappa_rate(c.end_point[0] + 1.0), 0.0);
        assert_eq!(Path::line(0.3).dkappa_rate(100.0), 0.0);
    }

    /// The rows are interpolated; θ, κ and κ' are continuous at every knot,
    /// including the added one and the end, where κ = κ' = 0 joins the
    /// straight continuation; the straight part has the last angle.
    #[test]
    fn the_spline_interpolates_and_is_c2_into_the_straight_end() {
        let p = wavy();
        let Path::Curve(c) = &p else {
            panic!("a curve")
        };
        for r in &c.rows {
            assert!((p.point(r[0]).gamma - r[1]).abs() < 1e-14, "row {r:?}");
        }
        // Each piece's right end against the next piece's left end.
        for i in 0..c.pieces.len() - 1 {
            let h = c.knots[i + 1] - c.knots[i];
            let (t0, k0, d0) = c.theta(i, h);
            let (t1, k1, d1) = c.theta(i + 1, 0.0);
            assert!((t0 - t1).abs() < 1e-14, "theta at knot {}", i + 1);
            assert!(
                (k0 - k1).abs() < 1e-16,
                "kappa at knot {}: {k0} {k1}",
                i + 1
            );
            assert!(
                (d0 - d1).abs() < 1e-17,
                "kappa' at knot {}: {d0} {d1}",
                i + 1
            );
        }
        let end = *c.knots.last().unwrap();
        let at = p.point(end);
        assert!(at.kappa.abs() < 1e-15 && at.dkappa.abs() < 1e-15, "{at:?}");
        let beyond = p.point(end + 500.0);
        assert_eq!(
            (beyond.gamma, beyond.kappa, beyond.dkappa),
            (c.rows.last().unwrap()[1], 0.0, 0.0)
        );
        // Straight beyond the end: positions on the last tangent.
        let (x0, z0) = p.position(end);
        let (x1, z1) = p.position(end + 500.0);
        assert!(((x1 - x0) - 500.0 * beyond.cos).abs() < 1e-9);
        assert!(((z1 - z0) - 500.0 * beyond.sin).abs() < 1e-9);
        // Before the start: the line at θ(0).
        let (xb, zb) = p.position(-10.0);
        let t0 = c.rows[0][1];
        assert!((xb + 10.0 * t0.cos()).abs() < 1e-12 && (zb + 10.0 * t0.sin()).abs() < 1e-12);
    }

    /// The hinted and the plain look-ups agree to the bit, forward and back.
    #[test]
    fn hinted_lookups_equal_plain_ones() {
        let p = wavy();
        let mut hint = 0;
        for k in (0..500).chain((0..500).rev()) {
            let s = 11.7 * k as f64 - 50.0;
            assert_eq!(p.point_hinted(s, &mut hint), p.point(s));
            assert_eq!(p.position_hinted(s, &mut hint), p.position(s));
            let (z, sin) = p.z_sin_hinted(s, &mut hint);
            assert_eq!((z, sin), (p.position(s).1, p.point(s).sin), "s = {s}");
        }
    }

    /// The foot of the normal: a point put at a known normal offset from a
    /// known s is found there, with its signed distance (positive to the
    /// left), on the curve, before it, beyond it, and on the line.
    #[test]
    fn the_foot_of_the_normal_is_found() {
        for p in [wavy(), Path::line(0.4)] {
            for k in 0..40 {
                let s = -100.0 + 131.0 * k as f64;
                for d in [-30.0, -0.001, 0.0, 0.5, 25.0] {
                    let (cx, cz) = p.position(s);
                    let pt = p.point(s);
                    let q = (cx - d * pt.sin, cz + d * pt.cos);
                    let (fs, fd) = p.foot(q);
                    assert!(
                        (fs - s).abs() < 1e-8 && (fd - d).abs() < 1e-8,
                        "s = {s}, d = {d}: ({fs}, {fd})"
                    );
                }
            }
        }
    }

    /// A spline that swings past ±90° between valid rows is refused, naming
    /// the rows; a constant table is the line; the rows' rules hold for
    /// tables that did not come from a file.
    #[test]
    fn bad_paths_are_refused() {
        let t = PathTable {
            source: "swing.csv".into(),
            rows: vec![
                [0.0, 0.0],
                [100.0, 1.5],
                [200.0, 1.55],
                [300.0, 0.0],
                [400.0, 0.0],
            ],
        };
        let e = Path::from_table(&t).unwrap_err();
        assert!(
            e.to_string().contains("swing.csv")
                && e.to_string().contains("outside (-90 deg, 90 deg)"),
            "{e}"
        );
        assert!(curve(&[(0.0, 0.2), (10.0, 0.2), (20.0, 0.2), (30.0, 0.2)]).is_line());
        assert!(!wavy().is_line());
        for rows in [
            vec![[0.0, 0.1], [1.0, 0.1], [2.0, 0.2]],
            vec![[0.0, 0.1], [1.0, 0.1], [1.0, 0.2], [3.0, 0.2]],
            vec![[1.0, 0.1], [2.0, 0.1], [3.0, 0.2], [4.0, 0.2]],
            vec![[0.0, 0.1], [1.0, -1.6], [3.0, 0.2], [4.0, 0.2]],
            vec![[0.0, 0.1], [1.0, f64::NAN], [3.0, 0.2], [4.0, 0.2]],
        ] {
            let t = PathTable {
                source: "saved".into(),
                rows,
            };
            assert!(Path::from_table(&t).is_err(), "{:?}", t.rows);
        }
    }
}
