//! The wind in the plane of flight: a profile over altitude, splined from a
//! table `h,w_x,w_z` ([`crate::tables::WindTable`]) and held at its end rows
//! beyond them, or still air.
//!
//! Conventions: `w_x` is the horizontal component along the downrange
//! direction (positive: blowing downrange, a tailwind for a rocket flying
//! downrange), `w_z` the vertical one (positive: upward), m/s, in the ground
//! frame of the path. The air-relative velocity is the ground velocity less
//! the wind ([`AirRelative`]).
//!
//! Approximation: the wind is a function of altitude alone (a profile that
//! does not move or change in time); what changes in time (gusts,
//! turbulence) is added from outside at each step, held over it.

use crate::spline::Spline;
use crate::tables::WindTable;

/// A wind profile over altitude, or still air.
#[derive(Debug, Clone, Default)]
pub struct WindProfile {
    /// `None`: still air.
    spline: Option<Spline<2>>,
    source: String,
}

impl WindProfile {
    /// Still air everywhere.
    pub fn still() -> Self {
        WindProfile::default()
    }

    /// Splines a validated table (not-a-knot cubic in h, each component).
    pub fn new(table: &WindTable) -> Self {
        let h = table.abscissa();
        let rows: Vec<[f64; 2]> = table.rows.iter().map(|r| [r[1], r[2]]).collect();
        WindProfile {
            spline: Some(Spline::new(&h, &rows)),
            source: table.source.clone(),
        }
    }

    /// Whether this is still air (no table).
    pub fn is_still(&self) -> bool {
        self.spline.is_none()
    }

    /// Where the table came from ("" for still air).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// `[w_x, w_z]` at altitude `h`, m/s: the end rows' values beyond the
    /// table's range.
    #[inline]
    pub fn at(&self, h: f64) -> [f64; 2] {
        match &self.spline {
            Some(s) => s.eval(h).0,
            None => [0.0; 2],
        }
    }
}

impl WindProfile {
    /// `[w, dw/dh, d²w/dh²]` at altitude `h`, each `[w_x, w_z]` (m/s, 1/s,
    /// 1/(m s)): what the law's rates of the air path need. Beyond the table
    /// the end rows, held: derivatives of zero.
    #[inline]
    pub fn derivatives(&self, h: f64) -> [[f64; 2]; 3] {
        match &self.spline {
            Some(s) => s.eval_derivatives(h),
            None => [[0.0; 2]; 3],
        }
    }
}

/// The air-relative velocity of a body moving at ground speed `V` on the
/// flight-path angle γ through the wind `w`: its magnitude (the airspeed)
/// and the angle δ = γ_a − γ from the ground path to the air path, as its
/// sine and cosine and its value.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AirRelative {
    /// Airspeed |v − w|, m/s.
    pub airspeed: f64,
    /// sin(γ_a − γ).
    pub sin_delta: f64,
    /// cos(γ_a − γ).
    pub cos_delta: f64,
    /// γ_a − γ, rad: the incidence to the air is the ground incidence ϑ − γ
    /// less this.
    pub delta: f64,
}

impl AirRelative {
    /// Still air: the airspeed is the ground speed `v`, the paths agree.
    #[inline(always)]
    pub fn still(v: f64) -> Self {
        AirRelative {
            airspeed: v,
            sin_delta: 0.0,
            cos_delta: 1.0,
            delta: 0.0,
        }
    }

    /// In the frame of the ground path (unit vectors along and normal to
    /// it, `(sin γ, cos γ)` = `(sg, cg)`), the air-relative velocity is
    /// `(V − w_x cos γ − w_z sin γ, w_x sin γ − w_z cos γ)`. In still air
    /// exactly `(V, 1, 0, 0)`: no rounding enters the still-air arithmetic.
    #[inline]
    pub fn new(v: f64, sg: f64, cg: f64, w: [f64; 2]) -> Self {
        let [wx, wz] = w;
        if wx == 0.0 && wz == 0.0 {
            return AirRelative::still(v);
        }
        let along = v - wx * cg - wz * sg;
        let normal = wx * sg - wz * cg;
        let airspeed = along.hypot(normal);
        AirRelative {
            airspeed,
            sin_delta: normal / airspeed,
            cos_delta: along / airspeed,
            delta: normal.atan2(along),
        }
    }
}

/// The first two time derivatives of δ = γ_a − γ, the angle from the
/// ground path to the air path, from those of the ground speed
/// `[V, V̇, V̈]`, of the ground path's angle `[γ, γ̇, γ̈]` and of the wind
/// at the body `[w, ẇ, ẅ]` (each `[w_x, w_z]`; in a profile over altitude
/// `ẇ = w'(h) ḣ`, `ẅ = w''(h) ḣ² + w'(h) ḧ`). With the air-relative
/// velocity `(A, N)` in the ground path's frame (as [`AirRelative::new`]),
/// `A = V − P`, `P = w_x cos γ + w_z sin γ`, `N = w_x sin γ − w_z cos γ`:
///
/// ```text
/// δ = atan2(N, A)      δ̇ = (A Ṅ − N Ȧ) / V_a²
/// δ̈ = (A N̈ − N Ä) / V_a² − 2 δ̇ (A Ȧ + N Ṅ) / V_a²
/// ```
///
/// with `Ṅ = Q + γ̇ P`, `Q = ẇ_x sin γ − ẇ_z cos γ`, `Ṗ = ẇ_x cos γ +
/// ẇ_z sin γ − γ̇ N` and their derivatives. Still air (w, ẇ, ẅ all zero)
/// gives `[0, 0]`.
pub fn air_path_rates(v: [f64; 3], gamma: [f64; 3], w: [[f64; 2]; 3]) -> [f64; 2] {
    let [v, v1, v2] = v;
    let [g, g1, g2] = gamma;
    let [[wx, wz], [wx1, wz1], [wx2, wz2]] = w;
    let (s, c) = g.sin_cos();
    let p = wx * c + wz * s;
    let n = wx * s - wz * c;
    let a = v - p;
    let q = wx1 * s - wz1 * c;
    let n1 = q + g1 * p;
    let p1 = wx1 * c + wz1 * s - g1 * n;
    let a1 = v1 - p1;
    let n2 = wx2 * s - wz2 * c + g1 * (wx1 * c + wz1 * s) + g2 * p + g1 * p1;
    let p2 = wx2 * c + wz2 * s - g1 * q - g2 * n - g1 * n1;
    let a2 = v2 - p2;
    let va2 = a * a + n * n;
    let d1 = (a * n1 - n * a1) / va2;
    let d2 = (a * n2 - n * a2) / va2 - 2.0 * d1 * (a * a1 + n * n1) / va2;
    [d1, d2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::parse_wind;

    const TABLE: &str = "h,w_x,w_z\n0,0,0\n1000,10,1\n2000,20,2\n3000,30,3\n";

    #[test]
    fn the_profile_interpolates_and_holds_its_ends() {
        let w = WindProfile::new(&parse_wind(TABLE, "wind.csv").unwrap());
        // Linear data: the not-a-knot spline reproduces it.
        let [x, z] = w.at(1500.0);
        assert!((x - 15.0).abs() < 1e-12 && (z - 1.5).abs() < 1e-12);
        assert_eq!(w.at(-50.0), [0.0, 0.0]);
        assert_eq!(w.at(9000.0), [30.0, 3.0]);
        assert!(!w.is_still() && w.source() == "wind.csv");
        assert!(WindProfile::still().is_still());
        assert_eq!(WindProfile::still().at(1234.0), [0.0, 0.0]);
        // Its rates in h: the linear data's slopes, none beyond the ends.
        let [v, d1, d2] = w.derivatives(1500.0);
        assert!((v[0] - 15.0).abs() < 1e-12 && (v[1] - 1.5).abs() < 1e-12);
        assert!(
            (d1[0] - 0.01).abs() < 1e-15 && (d1[1] - 0.001).abs() < 1e-15,
            "{d1:?}"
        );
        assert!(d2[0].abs() < 1e-15 && d2[1].abs() < 1e-15, "{d2:?}");
        assert_eq!(w.derivatives(9000.0), [[30.0, 3.0], [0.0; 2], [0.0; 2]]);
        assert_eq!(WindProfile::still().derivatives(10.0), [[0.0; 2]; 3]);
    }

    #[test]
    fn the_air_relative_velocity_is_the_vector_difference() {
        // Independently: the ground velocity and the wind as vectors.
        let (v, gamma, w) = (800.0_f64, 0.3_f64, [12.0, -4.0]);
        let (sg, cg) = gamma.sin_cos();
        let a = AirRelative::new(v, sg, cg, w);
        let (ux, uz) = (v * cg - w[0], v * sg - w[1]);
        let gamma_a = uz.atan2(ux);
        assert!((a.airspeed - ux.hypot(uz)).abs() < 1e-12);
        assert!((a.delta - (gamma_a - gamma)).abs() < 1e-15);
        assert!((a.sin_delta - a.delta.sin()).abs() < 1e-15);
        assert!((a.cos_delta - a.delta.cos()).abs() < 1e-15);
        // A tailwind along the path lowers the airspeed by its size.
        let t = AirRelative::new(v, sg, cg, [10.0 * cg, 10.0 * sg]);
        assert!((t.airspeed - 790.0).abs() < 1e-9 && t.delta.abs() < 1e-15);
        assert_eq!(
            AirRelative::new(v, sg, cg, [0.0, 0.0]),
            AirRelative {
                airspeed: v,
                sin_delta: 0.0,
                cos_delta: 1.0,
                delta: 0.0
            }
        );
    }

    /// The rates of δ against central differences of δ itself, from
    /// [`AirRelative::new`], on smooth V(t), γ(t), w(t) (a curving path).
    #[test]
    fn the_air_paths_rates_are_the_derivatives_of_delta() {
        let v = |t: f64| [300.0 + 40.0 * t - 3.0 * t * t, 40.0 - 6.0 * t, -6.0];
        let g = |t: f64| {
            let w = 0.7;
            [
                0.6 + 0.05 * (w * t).sin(),
                0.05 * w * (w * t).cos(),
                -0.05 * w * w * (w * t).sin(),
            ]
        };
        let w = |t: f64| {
            [
                [8.0 + 3.0 * t * t, -2.0 + (1.3 * t).cos()],
                [6.0 * t, -1.3 * (1.3 * t).sin()],
                [6.0, -1.69 * (1.3 * t).cos()],
            ]
        };
        let delta = |t: f64| {
            let (sg, cg) = g(t)[0].sin_cos();
            AirRelative::new(v(t)[0], sg, cg, w(t)[0]).delta
        };
        for t in [0.0, 0.4, 1.1, 2.5] {
            let h = 1e-3;
            let fd1 = (delta(t + h) - delta(t - h)) / (2.0 * h);
            let fd2 = (delta(t + h) - 2.0 * delta(t) + delta(t - h)) / (h * h);
            let [d1, d2] = air_path_rates(v(t), g(t), w(t));
            assert!(
                (d1 - fd1).abs() < 1e-8 * (1.0 + fd1.abs()),
                "t={t}: {d1} vs {fd1}"
            );
            assert!(
                (d2 - fd2).abs() < 1e-5 * (1.0 + fd2.abs()),
                "t={t}: {d2} vs {fd2}"
            );
            assert!(
                d1.abs() > 1e-4 && d2.abs() > 1e-5,
                "a case that tests something"
            );
        }
        assert_eq!(air_path_rates(v(1.0), g(1.0), [[0.0; 2]; 3]), [0.0, 0.0]);
    }

    #[test]
    fn a_bad_wind_table_is_refused_with_its_line() {
        let e = parse_wind("h,w_x,w_z\n0,0,0\n0,1,1\n2,2,2\n3,3,3\n", "w.csv").unwrap_err();
        assert_eq!(e.line, Some(3));
        assert_eq!(e.column.as_deref(), Some("h"));
        let e = parse_wind("h,wx,w_z\n0,0,0\n", "w.csv").unwrap_err();
        assert!(e.to_string().contains("w.csv"), "{e}");
    }
}
