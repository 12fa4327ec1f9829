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

/// The air-relative velocity of a body moving at ground speed `V` on the
/// flight-path angle γ through the wind `w`: its magnitude (the airspeed)
/// and the angle δ = γ_a − γ from the ground path to the air path, as its
/// sine and cosine and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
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
    /// In the frame of the ground path (unit vectors along and normal to
    /// it, `(sin γ, cos γ)` = `(sg, cg)`), the air-relative velocity is
    /// `(V − w_x cos γ − w_z sin γ, w_x sin γ − w_z cos γ)`. In still air
    /// exactly `(V, 1, 0, 0)`: no rounding enters the still-air arithmetic.
    #[inline]
    pub fn new(v: f64, sg: f64, cg: f64, w: [f64; 2]) -> Self {
        let [wx, wz] = w;
        if wx == 0.0 && wz == 0.0 {
            return AirRelative {
                airspeed: v,
                sin_delta: 0.0,
                cos_delta: 1.0,
                delta: 0.0,
            };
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

    #[test]
    fn a_bad_wind_table_is_refused_with_its_line() {
        let e = parse_wind("h,w_x,w_z\n0,0,0\n0,1,1\n2,2,2\n3,3,3\n", "w.csv").unwrap_err();
        assert_eq!(e.line, Some(3));
        assert_eq!(e.column.as_deref(), Some("h"));
        let e = parse_wind("h,wx,w_z\n0,0,0\n", "w.csv").unwrap_err();
        assert!(e.to_string().contains("w.csv"), "{e}");
    }
}
