//! A motor's thrust curve (`thrustTable`): the thrust over time from a table
//! `t,T` or a RASP `.eng` file ([`crate::tables::parse_thrust`],
//! [`crate::tables::parse_eng`]), linear between its points as the format
//! means, zero after its last point, which ends the burn.
//!
//! The mass falls with the impulse delivered:
//! `m(t) = m0 − (m0 − m_f) I(t) / I(t_b)`, `I(t) = ∫₀ᵗ T dτ`, t_b the last
//! point. The impulse is accumulated in units of the curve's largest thrust
//! T_ref (`u = T/T_ref`, exact trapezoids on the linear pieces) and the mass
//! written `m0 (1 − q I_u(t))` with `q = (1 − m_f/m0) / I_u(t_b)`: for a
//! constant curve u ≡ 1, so `I_u(t) = t` and `q = (1 − m_f/m0)/t_b` exactly,
//! the paper's law (2) with t_tr = 0 to the bit.
//!
//! **Approximation** (the format's): the thrust is linear between the
//! points the motor's maker tabulated; the mass follows the impulse (the
//! propellant burns in proportion to the thrust).

use crate::params::VehicleParams;
use crate::tables::{EngHeader, ThrustTable};

/// What a user should know of a thrust curve against the vehicle's
/// parameters: a motor file's propellant mass that disagrees with
/// m0 − m_f by more than 1 % (the mass falls from m0 to m_f all the same),
/// and the burn time the curve sets in place of t_a.
pub fn warnings(v: &VehicleParams, curve: &ThrustTable, motor: Option<&EngHeader>) -> Vec<String> {
    let mut out = Vec::new();
    let burnt = v.m0 - v.m_f;
    if let Some(h) = motor
        && (h.propellant_mass - burnt).abs() > 0.01 * burnt
    {
        out.push(format!(
            "thrustTable {}: the motor {}'s propellant mass is {} kg, but m0 - m_f = {burnt} kg; the mass falls from m0 to m_f",
            curve.source, h.name, h.propellant_mass
        ));
    }
    let t_b = curve.rows[curve.rows.len() - 1][0];
    if t_b != v.t_a {
        out.push(format!(
            "thrustTable {}: the burn ends at the curve's last point, {t_b} s (t_a = {} s, t_tr and T0 are not used)",
            curve.source, v.t_a
        ));
    }
    out
}

/// The thrust curve, ready for look-ups.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrustCurve {
    /// Times, s, strictly increasing from 0.
    t: Vec<f64>,
    /// Thrust at those times, N.
    thrust: Vec<f64>,
    /// The largest thrust T_ref, N.
    reference: f64,
    /// `I_u` at the points: ∫ T/T_ref dt, s.
    impulse: Vec<f64>,
    source: String,
}

impl ThrustCurve {
    /// The curve of a validated table (at least 2 rows, t from 0 strictly
    /// increasing, T ≥ 0 and not all 0).
    pub fn new(table: &ThrustTable) -> Self {
        let t: Vec<f64> = table.rows.iter().map(|r| r[0]).collect();
        let thrust: Vec<f64> = table.rows.iter().map(|r| r[1]).collect();
        let reference = thrust.iter().copied().fold(0.0, f64::max);
        let mut impulse = vec![0.0; t.len()];
        for k in 1..t.len() {
            let (u0, u1) = (thrust[k - 1] / reference, thrust[k] / reference);
            impulse[k] = impulse[k - 1] + (t[k] - t[k - 1]) * (u0 + u1) / 2.0;
        }
        ThrustCurve {
            t,
            thrust,
            reference,
            impulse,
            source: table.source.clone(),
        }
    }

    /// Where the table came from.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The burn time t_b: the last point, s.
    pub fn burn_time(&self) -> f64 {
        self.t[self.t.len() - 1]
    }

    /// The points after t = 0 (the kinks and the burn's end), s: where the
    /// solver's grid lands.
    pub fn kinks(&self) -> &[f64] {
        &self.t[1..]
    }

    /// The total impulse ∫ T dt over the burn, N·s.
    pub fn total_impulse(&self) -> f64 {
        self.impulse[self.impulse.len() - 1] * self.reference
    }

    /// `I_u(t_b)`, s: the total impulse over the largest thrust.
    pub(crate) fn impulse_units(&self) -> f64 {
        self.impulse[self.impulse.len() - 1]
    }

    /// The interval `[t_k, t_{k+1}]` holding `t` (clamped to the burn).
    #[inline]
    fn interval(&self, t: f64) -> usize {
        let n = self.t.len();
        (self.t.partition_point(|&x| x <= t).max(1) - 1).min(n - 2)
    }

    /// The thrust T(t), the slope Ṫ of its piece and `I_u(t)`, inside the
    /// burn (`t` in `[0, t_b]`; beyond, the last piece's values).
    #[inline]
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let k = self.interval(t);
        let (t0, t1) = (self.t[k], self.t[k + 1]);
        let (a, b) = (self.thrust[k], self.thrust[k + 1]);
        let slope = (b - a) / (t1 - t0);
        let thrust = a + slope * (t - t0);
        let (u0, u) = (a / self.reference, thrust / self.reference);
        (thrust, slope, self.impulse[k] + (t - t0) * (u0 + u) / 2.0)
    }

    /// T / T_ref at `t`: the mass's rate in units of `m0 q`.
    #[inline]
    pub(crate) fn share(&self, thrust: f64) -> f64 {
        thrust / self.reference
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::parse_thrust;

    #[test]
    fn the_curve_interpolates_and_integrates_its_pieces() {
        let c =
            ThrustCurve::new(&parse_thrust("t,T\n0,0\n0.1,100\n1,60\n1.5,0\n", "m.csv").unwrap());
        assert_eq!(c.burn_time(), 1.5);
        assert_eq!(c.kinks(), &[0.1, 1.0, 1.5]);
        let (t, s, _) = c.at(0.05);
        assert!((t - 50.0).abs() < 1e-12 && (s - 1000.0).abs() < 1e-9);
        let (t, s, _) = c.at(0.55);
        assert!((t - 80.0).abs() < 1e-12 && (s + 40.0 / 0.9).abs() < 1e-9);
        // Trapezoids by hand: 5 + 72 + 15 = 92 N·s.
        assert!(
            (c.total_impulse() - 92.0).abs() < 1e-12,
            "{}",
            c.total_impulse()
        );
        // I(0.55) = 5 + 0.45 (100 + 80)/2 = 45.5 N·s.
        let (_, _, iu) = c.at(0.55);
        assert!((iu * 100.0 - 45.5).abs() < 1e-12, "{}", iu * 100.0);
        assert_eq!(c.at(1.5).0, 0.0);
    }

    #[test]
    fn a_motor_that_disagrees_with_the_masses_is_named() {
        let table = parse_thrust("t,T\n0,10\n3,10\n", "m.csv").unwrap();
        let v = VehicleParams::paper_example(23_000.0);
        assert!(warnings(&v, &table, None).is_empty());
        let h = EngHeader {
            name: "M1".into(),
            size_mm: [1.0, 2.0],
            delays: "P".into(),
            propellant_mass: 150.0,
            total_mass: 200.0,
            manufacturer: "X".into(),
        };
        let w = warnings(&v, &table, Some(&h));
        assert!(
            w.len() == 1 && w[0].contains("150 kg") && w[0].contains("200 kg"),
            "{w:?}"
        );
        // Within 1 % (199 of 200 kg): no warning.
        let close = EngHeader {
            propellant_mass: 199.0,
            ..h.clone()
        };
        assert!(warnings(&v, &table, Some(&close)).is_empty());
        let long = parse_thrust("t,T\n0,10\n4,10\n", "m.csv").unwrap();
        let w = warnings(
            &v,
            &long,
            Some(&EngHeader {
                propellant_mass: 200.0,
                ..h
            }),
        );
        assert!(w.len() == 1 && w[0].contains("4 s"), "{w:?}");
    }
}
