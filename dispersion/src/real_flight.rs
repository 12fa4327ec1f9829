//! The real rocket's departures a closed-loop study disperses (RocketPlant's
//! parameters, the wind and a gust): names, nominal values, and what a case's
//! values make of them. They are not registry parameters: the law (the
//! guidance) keeps the nominal rocket; only the plant flies them, so they act
//! in `rocket-guidance loop-sweep` alone (the open-loop `sweep` refuses them
//! per case).

use rocket_guidance::InvalidParameter;
use rocket_guidance::params::EXAMPLE_WIND_CSV;
use rocket_guidance::plant::{Departures, LaunchErrors, Servo};
use rocket_guidance::tables::parse_wind;
use rocket_guidance::wind::WindProfile;

/// One real-flight quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// Its name: RocketPlant's parameter, or the wind's.
    pub name: &'static str,
    /// Its value when the spec neither sets nor disperses it.
    pub nominal: f64,
    /// What it is, with its unit.
    pub description: &'static str,
}

/// The quantities, with their nominal values (the paper's rocket: none
/// departs).
pub const QUANTITIES: [Quantity; 14] = [
    q(
        "thrustScale",
        1.0,
        "RocketPlant's thrustScale: the motor-to-motor thrust factor",
    ),
    q(
        "gammaError0",
        0.0,
        "RocketPlant's gammaError0: the flight-path angle's launch error, rad",
    ),
    q(
        "pitchError0",
        0.0,
        "RocketPlant's pitchError0: the attitude's launch error, rad",
    ),
    q(
        "tipOffRate",
        0.0,
        "RocketPlant's tipOffRate: the pitch rate at launch, rad/s",
    ),
    q(
        "thrustAngle",
        0.0,
        "RocketPlant's thrustAngle: the thrust's misalignment, rad",
    ),
    q(
        "nozzleArm",
        0.0,
        "RocketPlant's nozzleArm: the nozzle aft of the centre of mass, m",
    ),
    q(
        "servoFrequency",
        0.0,
        "RocketPlant's servoFrequency, Hz (0: ideal)",
    ),
    q("servoDamping", 0.7, "RocketPlant's servoDamping"),
    q(
        "servoRateLimit",
        0.0,
        "RocketPlant's servoRateLimit, rad/s (0: none)",
    ),
    q(
        "canardLimit",
        0.0,
        "RocketPlant's canardLimit, rad (0: none)",
    ),
    q(
        "windScale",
        0.0,
        "The factor on the example wind profile data/wind.csv (0: still air; negative: the wind reversed)",
    ),
    q(
        "gustAmplitude",
        0.0,
        "A vertical 1-cos gust's peak through w_z, m/s (0: none)",
    ),
    q("gustTime", 8.0, "The gust's start, s"),
    q("gustLength", 1.0, "The gust's length, s (> 0)"),
];

const fn q(name: &'static str, nominal: f64, description: &'static str) -> Quantity {
    Quantity {
        name,
        nominal,
        description,
    }
}

/// The real-flight quantity called `name`, if it is one.
pub fn quantity(name: &str) -> Option<&'static Quantity> {
    QUANTITIES.iter().find(|q| q.name == name)
}

/// The real rocket of one case: its departures, its wind profile and gust.
#[derive(Debug, Clone)]
pub struct RealFlight {
    /// The plant's departures (the thrust factor is thrustScale).
    pub departures: Departures,
    /// The wind profile the plant flies (the example's, scaled).
    pub wind: WindProfile,
    /// `[amplitude (m/s), start (s), length (s)]` of the vertical gust.
    pub gust: [f64; 3],
}

impl RealFlight {
    /// From `(name, value)` pairs (the spec's nominal values and a case's;
    /// later pairs win), the other quantities nominal. Refused, naming the
    /// parameter, if the departures are invalid.
    pub fn new<'a>(
        values: impl IntoIterator<Item = (&'a str, f64)>,
    ) -> Result<Self, InvalidParameter> {
        let mut v: Vec<f64> = QUANTITIES.iter().map(|q| q.nominal).collect();
        for (name, x) in values {
            if let Some(i) = QUANTITIES.iter().position(|q| q.name == name) {
                v[i] = x;
            }
        }
        let get = |name: &str| {
            v[QUANTITIES
                .iter()
                .position(|q| q.name == name)
                .expect("a quantity")]
        };
        let departures = Departures {
            thrust_factor: get("thrustScale"),
            thrust_angle: get("thrustAngle"),
            nozzle_arm: get("nozzleArm"),
            servo: Servo {
                frequency: get("servoFrequency"),
                damping: get("servoDamping"),
                rate_limit: get("servoRateLimit"),
                limit: get("canardLimit"),
            },
            launch: LaunchErrors {
                gamma: get("gammaError0"),
                pitch: get("pitchError0"),
                rate: get("tipOffRate"),
            },
        };
        departures.validate()?;
        let length = get("gustLength");
        if !(length.is_finite() && length > 0.0) {
            return Err(InvalidParameter {
                name: "gustLength",
                value: rocket_guidance::error::ParameterValue::Real(length),
                expected: "a finite gust length > 0 s".into(),
            });
        }
        let scale = get("windScale");
        let wind = if scale == 0.0 {
            WindProfile::still()
        } else {
            let mut t = parse_wind(EXAMPLE_WIND_CSV, "data/wind.csv")
                .expect("the bundled wind table is valid");
            for r in &mut t.rows {
                r[1] *= scale;
                r[2] *= scale;
            }
            t.source = format!("data/wind.csv x {scale}");
            WindProfile::new(&t)
        };
        Ok(RealFlight {
            departures,
            wind,
            gust: [get("gustAmplitude"), get("gustTime"), length],
        })
    }

    /// The gust's vertical wind at `t`, m/s: `A (1 − cos(2π (t − t_g)/L))/2`
    /// on `[t_g, t_g + L]`, 0 elsewhere.
    pub fn gust_at(&self, t: f64) -> f64 {
        let [a, start, length] = self.gust;
        if a == 0.0 || t < start || t > start + length {
            return 0.0;
        }
        0.5 * a * (1.0 - (2.0 * std::f64::consts::PI * (t - start) / length).cos())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cases_values_make_the_real_rocket() {
        let rf = RealFlight::new([
            ("thrustScale", 0.97),
            ("gammaError0", 0.002),
            ("servoFrequency", 15.0),
            ("windScale", -2.0),
            ("gustAmplitude", 10.0),
            ("gustTime", 3.0),
            ("gustLength", 2.0),
            ("T0", 1.0), // not a real-flight quantity: ignored here
        ])
        .unwrap();
        let d = rf.departures;
        assert_eq!(
            (d.thrust_factor, d.launch.gamma, d.servo.frequency),
            (0.97, 0.002, 15.0)
        );
        assert_eq!(
            (d.servo.damping, d.launch.pitch, d.nozzle_arm),
            (0.7, 0.0, 0.0)
        );
        // The example wind reversed and doubled: -10 m/s at 1 km becomes +20.
        let [wx, wz] = rf.wind.at(1000.0);
        assert!(
            (wx - 20.0).abs() < 1e-9 && (wz + 6.0).abs() < 1e-9,
            "{wx} {wz}"
        );
        // The gust: zero outside, its peak in the middle, 1-cos.
        assert_eq!(rf.gust_at(2.9), 0.0);
        assert_eq!(rf.gust_at(5.1), 0.0);
        assert!((rf.gust_at(4.0) - 10.0).abs() < 1e-12);
        assert!((rf.gust_at(3.5) - 5.0).abs() < 1e-12);
        // Nominal: the paper's rocket, still air, no gust.
        let n = RealFlight::new([]).unwrap();
        assert_eq!(n.departures, Departures::NONE);
        assert!(n.wind.is_still() && n.gust_at(8.5) == 0.0);
    }

    #[test]
    fn bad_departures_are_refused_by_name() {
        let e = RealFlight::new([("servoDamping", -1.0)]).unwrap_err();
        assert_eq!(e.name, "servoDamping");
        let e = RealFlight::new([("gustLength", 0.0)]).unwrap_err();
        assert_eq!(e.name, "gustLength");
        assert!(quantity("windScale").is_some() && quantity("T0").is_none());
    }
}
