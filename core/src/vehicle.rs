//! Mass, thrust and mass properties over time, eqs. (2)-(5).
//!
//! * Mass, linear while the fuel burns: `m = m0 (1 − Q t)` on `[0, t_a]`,
//!   `Q = (1 − m_f/m0)/t_a`, and `m = m_f` afterwards (2, 3). The mass keeps
//!   falling through the thrust tail-off.
//! * Thrust: `T0` on `[0, t_a − t_tr)`, then the linear tail-off (5)
//!   `T = T0 [1 − (t − t_a + t_tr)/t_tr]` to zero at `t_a`, zero afterwards.
//! * J(t) (pitch inertia about C, kg·m²) and ξ(t) (F to C, m, positive when F
//!   lies aft of C) splined from the mass-properties table on `[0, t_a]`, held at
//!   their `t_a` values afterwards.
//!
//! The two breakpoints `t_a − t_tr` and `t_a` split the flight into three
//! [`Stage`]s. The solver never steps across a breakpoint, and each step is
//! evaluated with the law of the stage it lies in (so the values at a
//! breakpoint are the left limits of the stage that ends there).
//!
//! With a motor's thrust curve ([`Vehicle::with_thrust_curve`],
//! [`crate::motor`]) the thrust is the curve's, the burn ends at its last
//! point t_b (which replaces t_a; t_tr and T0 are unused), the mass falls
//! with the impulse delivered, and every point of the curve is a breakpoint:
//! the stage is powered to t_b (the curve's pieces have no stage of their
//! own) and the coast after.

use crate::error::{InvalidParameter, ParameterValue};
use crate::motor::ThrustCurve;
// Defined with the registry (`crate::params`).
pub use crate::params::VehicleParams;
use crate::spline::Spline;
use crate::tables::MassTable;
use serde::{Deserialize, Serialize};

/// Flight stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Stage {
    /// Full thrust, `[0, t_a − t_tr)`.
    #[default]
    Powered,
    /// Linear thrust tail-off, `[t_a − t_tr, t_a)`.
    Transition,
    /// No thrust, `t ≥ t_a`; the base drag C_Dfd is added.
    Coast,
}

impl Stage {
    /// Lower-case name, as written in files.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Powered => "powered",
            Stage::Transition => "transition",
            Stage::Coast => "coast",
        }
    }
}

/// Mass, thrust and mass properties at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleState {
    /// Mass m, kg.
    pub mass: f64,
    /// Thrust T, N.
    pub thrust: f64,
    /// Pitch moment of inertia about C, J, kg·m².
    pub j: f64,
    /// Distance ξ from F to C (positive when F is aft of C), m.
    pub xi: f64,
}

/// The rocket: parameters plus the splined mass-properties table.
#[derive(Debug, Clone)]
pub struct Vehicle {
    params: VehicleParams,
    /// Mass-loss rate Q = (1 − m_f/m0)/t_a, 1/s.
    q_rate: f64,
    /// Columns J, ξ over time.
    props: Spline<2>,
    /// J and ξ at t_a (at t_b with a thrust curve).
    props_end: [f64; 2],
    source: String,
    /// The motor's curve, if one replaces the law (5).
    curve: Option<ThrustCurve>,
    /// The end of the burn: t_a, or the curve's t_b, s.
    burn: f64,
    /// The breakpoints: `[t_a − t_tr, t_a]`, or the curve's points after 0.
    breaks: Vec<f64>,
}

impl Vehicle {
    /// Builds the vehicle; the mass table must cover `[0, t_a]`.
    pub fn new(params: VehicleParams, table: &MassTable) -> Result<Self, InvalidParameter> {
        params.validate()?;
        let t = table.abscissa();
        let (t0, t1) = (t[0], t[t.len() - 1]);
        if t0 > 0.0 || t1 < params.t_a {
            return Err(InvalidParameter {
                name: crate::params::MASS_TABLE.name,
                value: ParameterValue::Table(table.source.clone()),
                expected: format!(
                    "a mass table covering [0, t_a] = [0, {}] s (t_a = {}); it covers [{t0}, {t1}] s",
                    params.t_a, params.t_a
                ),
            });
        }
        let rows: Vec<[f64; 2]> = table.rows.iter().map(|r| [r[1], r[2]]).collect();
        let props = Spline::new(&t, &rows);
        let (props_end, _) = props.eval(params.t_a);
        if props_end[0] <= 0.0 {
            return Err(InvalidParameter {
                name: crate::params::MASS_TABLE.name,
                value: ParameterValue::Table(table.source.clone()),
                expected: format!(
                    "J(t_a) > 0; the table gives J({}) = {}",
                    params.t_a, props_end[0]
                ),
            });
        }
        Ok(Vehicle {
            q_rate: (1.0 - params.m_f / params.m0) / params.t_a,
            params,
            props,
            props_end,
            source: table.source.clone(),
            curve: None,
            burn: params.t_a,
            breaks: vec![params.t_a - params.t_tr, params.t_a],
        })
    }

    /// The vehicle with the motor's thrust curve in place of the law (5):
    /// the burn ends at the curve's last point t_b, the mass falls with the
    /// impulse ([`crate::motor`]); the mass table must cover `[0, t_b]`.
    pub fn with_thrust_curve(mut self, curve: ThrustCurve) -> Result<Self, InvalidParameter> {
        let t_b = curve.burn_time();
        let knots = self.props.knots();
        let end = knots[knots.len() - 1];
        if end < t_b {
            return Err(InvalidParameter {
                name: crate::params::MASS_TABLE.name,
                value: ParameterValue::Table(self.source.clone()),
                expected: format!(
                    "a mass table covering the thrust curve's burn [0, {t_b}] s ({}); it ends at {end} s",
                    curve.source()
                ),
            });
        }
        let (props_end, _) = self.props.eval(t_b);
        if props_end[0] <= 0.0 {
            return Err(InvalidParameter {
                name: crate::params::MASS_TABLE.name,
                value: ParameterValue::Table(self.source.clone()),
                expected: format!("J(t_b) > 0; the table gives J({t_b}) = {}", props_end[0]),
            });
        }
        self.props_end = props_end;
        self.q_rate = (1.0 - self.params.m_f / self.params.m0) / curve.impulse_units();
        self.burn = t_b;
        self.breaks = curve.kinks().to_vec();
        self.curve = Some(curve);
        Ok(self)
    }

    /// The motor's thrust curve, if one replaces the law (5).
    pub fn thrust_curve(&self) -> Option<&ThrustCurve> {
        self.curve.as_ref()
    }

    /// The end of the burn, s: t_a, or the thrust curve's last point.
    pub fn burn_time(&self) -> f64 {
        self.burn
    }

    /// The parameters.
    pub fn params(&self) -> &VehicleParams {
        &self.params
    }

    /// Where the mass table came from.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The thrust and mass breakpoints, increasing: `[t_a − t_tr, t_a]`,
    /// or the thrust curve's points after 0, s.
    pub fn breakpoints(&self) -> &[f64] {
        &self.breaks
    }

    /// The stage of the interval that starts at `t` (right-continuous).
    pub fn stage_at(&self, t: f64) -> Stage {
        if self.curve.is_some() {
            return if t < self.burn {
                Stage::Powered
            } else {
                Stage::Coast
            };
        }
        let (b1, b2) = (self.params.t_a - self.params.t_tr, self.params.t_a);
        if t < b1 {
            Stage::Powered
        } else if t < b2 {
            Stage::Transition
        } else {
            Stage::Coast
        }
    }

    /// Mass, thrust, J and ξ at `t` under the law of `stage`.
    #[inline]
    pub fn at(&self, t: f64, stage: Stage) -> VehicleState {
        self.at_hinted(t, stage, &mut 0)
    }

    /// [`Vehicle::at`] with the caller's interval hint into the mass table.
    #[inline]
    pub fn at_hinted(&self, t: f64, stage: Stage, hint: &mut usize) -> VehicleState {
        let (mass, thrust) = self.mass_thrust(t, stage);
        let [j, xi] = match stage {
            Stage::Coast => self.props_end,
            Stage::Powered | Stage::Transition => {
                self.props.eval_hinted(t.clamp(0.0, self.burn), hint).0
            }
        };
        VehicleState {
            mass,
            thrust,
            j,
            xi,
        }
    }

    /// Mass and thrust alone at `t` under the law of `stage`, eqs. (2)-(5) (no
    /// table look-up): the values [`Vehicle::at`] gives for them.
    #[inline]
    pub fn mass_thrust(&self, t: f64, stage: Stage) -> (f64, f64) {
        let p = &self.params;
        if let Some(c) = &self.curve {
            return self.curve_mass_thrust(c, t, stage);
        }
        match stage {
            Stage::Coast => (p.m_f, 0.0),
            Stage::Powered => (p.m0 * (1.0 - self.q_rate * t), p.thrust),
            Stage::Transition => (
                p.m0 * (1.0 - self.q_rate * t),
                p.thrust * (1.0 - (t - p.t_a + p.t_tr) / p.t_tr),
            ),
        }
    }

    /// [`Vehicle::mass_thrust`] on a thrust curve (out of line: the law's
    /// look-up stays short).
    #[cold]
    #[inline(never)]
    fn curve_mass_thrust(&self, c: &ThrustCurve, t: f64, stage: Stage) -> (f64, f64) {
        let p = &self.params;
        match stage {
            Stage::Coast => (p.m_f, 0.0),
            _ => {
                let (thrust, _, impulse) = c.at(t);
                (p.m0 * (1.0 - self.q_rate * impulse), thrust)
            }
        }
    }

    /// The time derivatives of [`Vehicle::mass_thrust`] at `t` under the law
    /// of `stage`: `([ṁ, m̈], [Ṫ, T̈])`, exact (the laws are linear in t on
    /// each stage: ṁ = −m0 q over the burn, Ṫ = −T0/t_tr over the tail-off,
    /// all else 0; with a thrust curve, on its piece, Ṫ its slope, T̈ = 0,
    /// ṁ = −m0 q T/T_ref and m̈ = −m0 q Ṫ/T_ref).
    pub fn mass_thrust_rates(&self, t: f64, stage: Stage) -> ([f64; 2], [f64; 2]) {
        let p = &self.params;
        if let Some(c) = &self.curve {
            return match stage {
                Stage::Coast => ([0.0; 2], [0.0; 2]),
                _ => {
                    let (thrust, slope, _) = c.at(t);
                    let k = -p.m0 * self.q_rate;
                    ([k * c.share(thrust), k * c.share(slope)], [slope, 0.0])
                }
            };
        }
        match stage {
            Stage::Coast => ([0.0; 2], [0.0; 2]),
            Stage::Powered => ([-p.m0 * self.q_rate, 0.0], [0.0; 2]),
            Stage::Transition => ([-p.m0 * self.q_rate, 0.0], [-p.thrust / p.t_tr, 0.0]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::parse_mass;

    fn vehicle() -> Vehicle {
        let table = parse_mass(
            "t,J,xi\n0,124,0.56\n1,116,0.55\n2,108,0.53\n3,100,0.5\n",
            "m.csv",
        )
        .unwrap();
        Vehicle::new(VehicleParams::paper_example(23_000.0), &table).unwrap()
    }

    #[test]
    fn stages_have_their_names_and_the_vehicle_its_source() {
        let names = [Stage::Powered, Stage::Transition, Stage::Coast].map(Stage::name);
        assert_eq!(names, ["powered", "transition", "coast"]);
        assert_eq!(vehicle().source(), "m.csv");
    }

    #[test]
    fn thrust_and_mass_follow_eqs_2_to_5() {
        let v = vehicle();
        assert_eq!(v.breakpoints(), &[2.6, 3.0]);
        assert_eq!(v.stage_at(0.0), Stage::Powered);
        assert_eq!(v.stage_at(2.6), Stage::Transition);
        assert_eq!(v.stage_at(3.0), Stage::Coast);
        let p = v.at(1.5, Stage::Powered);
        assert_eq!(p.thrust, 23_000.0);
        assert!((p.mass - 500.0).abs() < 1e-12); // 600 (1 − (1/3)/3 · 1.5)
        // Tail-off: full at its start, half in its middle, zero at t_a (left limit).
        assert!((v.at(2.6, Stage::Transition).thrust - 23_000.0).abs() < 1e-9);
        assert!((v.at(2.8, Stage::Transition).thrust - 11_500.0).abs() < 1e-9);
        assert!(v.at(3.0, Stage::Transition).thrust.abs() < 1e-9);
        // The mass keeps falling through the tail-off and reaches m_f at t_a.
        assert!((v.at(2.8, Stage::Transition).mass - 600.0 * (1.0 - 2.8 / 9.0)).abs() < 1e-9);
        assert!((v.at(3.0, Stage::Transition).mass - 400.0).abs() < 1e-9);
        let c = v.at(10.0, Stage::Coast);
        assert_eq!((c.mass, c.thrust, c.j, c.xi), (400.0, 0.0, 100.0, 0.5));
    }

    /// The rates are the slopes of the stages' laws: central differences
    /// inside each stage (exact for linear laws, to rounding).
    #[test]
    fn mass_and_thrust_rates_are_the_laws_slopes() {
        let v = vehicle();
        for (t, stage) in [
            (1.0, Stage::Powered),
            (2.8, Stage::Transition),
            (5.0, Stage::Coast),
        ] {
            let d = 0.01;
            let (m1, t1) = v.mass_thrust(t + d, stage);
            let (m0, t0) = v.mass_thrust(t - d, stage);
            let ([dm, ddm], [dt, ddt]) = v.mass_thrust_rates(t, stage);
            assert!((dm - (m1 - m0) / (2.0 * d)).abs() < 1e-9, "{stage:?}: {dm}");
            assert!((dt - (t1 - t0) / (2.0 * d)).abs() < 1e-6, "{stage:?}: {dt}");
            assert_eq!((ddm, ddt), (0.0, 0.0));
        }
        assert!((v.mass_thrust_rates(1.0, Stage::Powered).0[0] + 200.0 / 3.0).abs() < 1e-12);
        assert!((v.mass_thrust_rates(2.8, Stage::Transition).1[0] + 23_000.0 / 0.4).abs() < 1e-9);
    }

    #[test]
    fn mass_properties_are_splined_and_held_after_burn_out() {
        let v = vehicle();
        let s = v.at(1.0, Stage::Powered);
        assert!((s.j - 116.0).abs() < 1e-12 && (s.xi - 0.55).abs() < 1e-12);
        let end = v.at(3.0, Stage::Transition);
        assert!((end.j - 100.0).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_and_short_tables_are_refused() {
        let table = parse_mass(
            "t,J,xi\n0,124,0.56\n1,116,0.55\n2,108,0.53\n2.5,100,0.5\n",
            "short.csv",
        )
        .unwrap();
        let e = Vehicle::new(VehicleParams::paper_example(1.0), &table).unwrap_err();
        assert!(
            e.to_string().contains("short.csv") && e.to_string().contains("[0, 3]"),
            "{e}"
        );
        let mut p = VehicleParams::paper_example(1.0);
        p.m_f = 700.0;
        assert_eq!(p.validate().unwrap_err().name, "m_f");
        let mut p = VehicleParams::paper_example(1.0);
        p.t_tr = 3.5;
        assert_eq!(p.validate().unwrap_err().name, "t_tr");
        let mut p = VehicleParams::paper_example(1.0);
        p.area = f64::NAN;
        assert_eq!(p.validate().unwrap_err().name, "S");
    }
}
