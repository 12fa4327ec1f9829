//! The rocket itself, flown forward in time: a planar rigid body in the
//! vertical plane, written from the force and moment balance (not from the
//! guidance's rearranged formulas). It shares the look-ups with the guidance
//! (atmosphere, aerodynamic table, mass, thrust, J, ξ) and nothing else.
//!
//! State `[X, Z, V, γ, ϑ, q]`: horizontal position and altitude (m), ground
//! speed (m/s), ground flight-path angle γ, pitch attitude ϑ (rad, above the
//! horizontal) and pitch rate q = ϑ̇ (rad/s); with a servo ([`Servo`]) also
//! the deflection flown δ and its rate. In a wind `w` ([`crate::wind`]) the
//! aerodynamics see the air-relative velocity `v − w`: airspeed V_a, air
//! path angle γ_a = γ + δ_γ, incidence α = ϑ − γ_a; lift is normal to it,
//! drag along it. With the thrust at ε to the body axis (a misalignment,
//! [`Departures::thrust_angle`]) acting at l_n aft of the centre of mass:
//!
//! ```text
//! Ẋ = V cos γ              Ż = V sin γ
//! m V̇  = T cos(ϑ − γ + ε) − D cos δ_γ − L sin δ_γ − m g sin γ
//! m V γ̇ = T sin(ϑ − γ + ε) + L cos δ_γ − D sin δ_γ − m g cos γ
//! ϑ̇ = q                    J q̇ = M_F − ξ (L cos α + D sin α) − l_n T sin ε
//! L = qd (α C_L^α + δ C_L^β),  D = qd C_D(α),  M_F = qd l (α C_m^α + δ C_m^β + (q l/2V_a) C_m^q)
//! qd = ½ ρ V_a² S, the coefficients at the Mach number V_a / a
//! ```
//!
//! In still air δ_γ = 0, V_a = V and α = ϑ − γ: the paper's rocket, whose
//! arithmetic is exactly the still-air case's (no rounding enters it:
//! [`AirRelative::new`]).
//!
//! Approximations, the paper's: flat Earth and constant g; no jet damping and
//! no J̇ term in the moment balance; aerodynamics linear in α and β as in (6).
//! The wind's: a profile over altitude plus a part held over each step, no
//! wind gradient across the body (no moment from the wind's shear). The
//! servo's: a second-order lag whose rate and position limits are
//! enforced at the end of each Runge-Kutta substep (the integration is first
//! order across a limit's onset, the error of one substep of at most `dt`).

use crate::error::{GuidanceError, InvalidParameter, require};
use crate::grid;
use crate::model::FlightModel;
use crate::path::Path;
use crate::vehicle::Stage;
use crate::wind::{AirRelative, WindProfile};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// `[X, Z, V, γ, ϑ, q]`.
pub type State = [f64; 6];

/// The rigid body and the servo `[δ, δ̇]` (rad, rad/s), as integrated.
type Full = [f64; 8];

/// The canard servo between the command β and the deflection flown δ: a
/// second-order lag `δ̈ = ω² (β_c − δ) − 2 ζ ω δ̇` (ω = 2π · frequency), the
/// rate |δ̇| at most `rate_limit` and the deflection |δ| at most `limit`
/// (the command clipped there too). Frequency 0: an ideal servo, δ = β
/// (clipped at `limit`); a zero limit is none.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Servo {
    /// Natural frequency, Hz (0: ideal).
    pub frequency: f64,
    /// Damping ratio ζ.
    pub damping: f64,
    /// Largest deflection rate, rad/s (0: none).
    pub rate_limit: f64,
    /// Largest deflection, rad (0: none).
    pub limit: f64,
}

impl Servo {
    /// The paper's: the canards move instantly to any angle.
    pub const IDEAL: Servo = Servo {
        frequency: 0.0,
        damping: 0.7,
        rate_limit: 0.0,
        limit: 0.0,
    };

    /// Whether the servo has dynamics (a frequency).
    pub fn is_dynamic(&self) -> bool {
        self.frequency > 0.0
    }

    fn validate(&self) -> Result<(), InvalidParameter> {
        require(
            "servoFrequency",
            self.frequency,
            self.frequency >= 0.0,
            "servoFrequency >= 0 Hz (0: ideal)",
        )?;
        require(
            "servoDamping",
            self.damping,
            self.damping > 0.0,
            "servoDamping > 0",
        )?;
        require(
            "servoRateLimit",
            self.rate_limit,
            self.rate_limit >= 0.0,
            "servoRateLimit >= 0 rad/s (0: none)",
        )?;
        require(
            "servoRateLimit",
            self.rate_limit,
            self.rate_limit == 0.0 || self.is_dynamic(),
            "servoRateLimit = 0 unless servoFrequency > 0 (an ideal servo has no rate)",
        )?;
        require(
            "canardLimit",
            self.limit,
            self.limit >= 0.0,
            "canardLimit >= 0 rad (0: none)",
        )
    }

    /// The command the servo follows: β clipped at the limit (the plant's
    /// own clip: the forward model uses nothing of the solver).
    #[inline]
    fn command(&self, beta: f64) -> f64 {
        if self.limit > 0.0 {
            beta.clamp(-self.limit, self.limit)
        } else {
            beta
        }
    }

    /// `[δ̇, δ̈]` towards the command `u`, the rate limit applied where the
    /// deflection moves: at the rate clipped to it, so that no Runge-Kutta
    /// stage moves it faster (the rate itself is clipped at the substep's
    /// end, [`Servo::project`]).
    #[inline]
    fn rates(&self, u: f64, delta: f64, rate: f64) -> [f64; 2] {
        let w = std::f64::consts::TAU * self.frequency;
        let acc = w * w * (u - delta) - 2.0 * self.damping * w * rate;
        let r = self.rate_limit;
        if r > 0.0 {
            return [rate.clamp(-r, r), acc];
        }
        [rate, acc]
    }

    /// The limits on a substep's end: the rate clipped, the deflection
    /// clipped, and a deflection on its stop not moving further out.
    #[inline]
    fn project(&self, delta: &mut f64, rate: &mut f64) {
        if self.rate_limit > 0.0 {
            *rate = rate.clamp(-self.rate_limit, self.rate_limit);
        }
        let l = self.limit;
        if l > 0.0 && delta.abs() >= l {
            *delta = delta.clamp(-l, l);
            if *rate * *delta > 0.0 {
                *rate = 0.0;
            }
        }
    }
}

impl Default for Servo {
    fn default() -> Self {
        Servo::IDEAL
    }
}

/// How the rocket leaves the rail, relative to what the law assumes: the
/// flight-path angle, the attitude and the pitch rate at t = 0.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LaunchErrors {
    /// γ(0) minus the path's angle at x0, rad.
    pub gamma: f64,
    /// ϑ(0) minus the law's attitude (the path's angle plus α0), rad.
    pub pitch: f64,
    /// q(0) minus the launch's q0 (tip-off), rad/s.
    pub rate: f64,
}

/// How the real rocket departs from the law's model (RocketPlant's own
/// parameters). [`Departures::NONE`] is the paper's rocket.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Departures {
    /// Factor on the thrust (thrustFactor × thrustScale), ≥ 0; the mass
    /// flow is unchanged.
    pub thrust_factor: f64,
    /// Thrust misalignment ε, rad: the thrust acts along ϑ + ε (positive:
    /// towards the body's upper side), at `nozzle_arm` aft of the centre of
    /// mass, so its moment is −l_n T sin ε (nose down for ε > 0).
    pub thrust_angle: f64,
    /// l_n, m aft of the centre of mass.
    pub nozzle_arm: f64,
    /// The canard servo.
    pub servo: Servo,
    /// The launch errors.
    pub launch: LaunchErrors,
}

impl Departures {
    /// None: the paper's rocket.
    pub const NONE: Departures = Departures {
        thrust_factor: 1.0,
        thrust_angle: 0.0,
        nozzle_arm: 0.0,
        servo: Servo::IDEAL,
        launch: LaunchErrors {
            gamma: 0.0,
            pitch: 0.0,
            rate: 0.0,
        },
    };

    /// Only a thrust factor.
    pub fn thrust(thrust_factor: f64) -> Self {
        Departures {
            thrust_factor,
            ..Departures::NONE
        }
    }

    /// Refuses what is out of range, naming the parameter.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        require(
            "thrustFactor",
            self.thrust_factor,
            self.thrust_factor >= 0.0,
            "thrustFactor ≥ 0",
        )?;
        require(
            "thrustAngle",
            self.thrust_angle,
            self.thrust_angle.abs() < std::f64::consts::FRAC_PI_2,
            "|thrustAngle| < 90 deg",
        )?;
        require("nozzleArm", self.nozzle_arm, true, "any sign")?;
        let l = self.launch;
        require("gammaError0", l.gamma, true, "any sign")?;
        require("pitchError0", l.pitch, true, "any sign")?;
        require("tipOffRate", l.rate, true, "any sign")?;
        self.servo.validate()
    }
}

impl Default for Departures {
    fn default() -> Self {
        Departures::NONE
    }
}

/// The state derivative at `t` of the paper's rocket in still air with
/// canard deflection `beta`, thrust scaled by `thrust_factor` (a thrust error
/// of the real rocket): [`derivatives_in`] with nothing else departing.
#[inline]
pub fn derivatives(
    model: &FlightModel,
    stage: Stage,
    t: f64,
    y: &State,
    beta: f64,
    thrust_factor: f64,
) -> Result<State, GuidanceError> {
    derivatives_in(
        model,
        &Departures::thrust(thrust_factor),
        [0.0; 2],
        stage,
        t,
        y,
        beta,
    )
    .map(|(d, _)| d)
}

/// The state derivative at `t` with the deflection flown `delta`, the
/// departures `d` and the wind `w` = `[w_x, w_z]` at the body (m/s), and
/// the air-relative velocity it was computed with.
#[inline]
pub fn derivatives_in(
    model: &FlightModel,
    d: &Departures,
    w: [f64; 2],
    stage: Stage,
    t: f64,
    y: &State,
    delta: f64,
) -> Result<(State, AirRelative), GuidanceError> {
    let [_x, z, v, gamma, theta, q] = *y;
    if v.is_nan() || v <= 0.0 {
        return Err(GuidanceError::NonPositiveSpeed { t, v });
    }
    let p = model.vehicle.params();
    let air = model
        .atmosphere
        .at(z)
        .map_err(|source| GuidanceError::Altitude { t, source })?;
    let (sg, cg) = gamma.sin_cos();
    let rel = AirRelative::new(v, sg, cg, w);
    let va = rel.airspeed;
    if va.is_nan() || va <= 0.0 {
        return Err(GuidanceError::Singular {
            t,
            quantity: "the airspeed",
            value: va,
            why: "the rocket moves with the wind: no aerodynamic force is defined",
        });
    }
    let (c, _) = model.aero.coeffs(va / air.a);
    let veh = model.vehicle.at(t, stage);
    let thrust = veh.thrust * d.thrust_factor;
    // The incidence to the ground path (the thrust's) and to the air (the
    // aerodynamics'): the same in still air.
    let alpha_g = theta - gamma;
    let alpha = alpha_g - rel.delta;
    let qd = 0.5 * air.rho * va * va * p.area;
    let cd0 = if stage == Stage::Coast {
        c.cd0 + c.cdfd
    } else {
        c.cd0
    };
    let lift = qd * (alpha * c.cla + delta * c.clb);
    let drag = qd * (cd0 + c.kd * alpha * alpha);
    let (sa, ca) = alpha.sin_cos();
    // The thrust's angle to the ground path: sin and cos of α_g + ε.
    let (st, ct) = if d.thrust_angle == 0.0 && rel.delta == 0.0 {
        (sa, ca)
    } else {
        (alpha_g + d.thrust_angle).sin_cos()
    };
    let (sd, cd) = (rel.sin_delta, rel.cos_delta);
    let moment_f =
        qd * p.ref_length * (alpha * c.cma + delta * c.cmb + q * p.ref_length / (2.0 * va) * c.cmq);
    let mut moment = moment_f - veh.xi * (lift * ca + drag * sa);
    if d.thrust_angle != 0.0 {
        moment -= d.nozzle_arm * thrust * d.thrust_angle.sin();
    }
    Ok((
        [
            v * cg,
            v * sg,
            (thrust * ct - (drag * cd + lift * sd)) / veh.mass - model.g * sg,
            (thrust * st + (lift * cd - drag * sd) - veh.mass * model.g * cg) / (veh.mass * v),
            q,
            moment / veh.j,
        ],
        rel,
    ))
}

/// What the plant reports, relative to the commanded path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// Distance along the path of the foot of the normal from the rocket
    /// (the arc length s; along the line on the line), m.
    pub x: f64,
    /// Horizontal distance from the start of the path, m.
    pub downrange: f64,
    /// Ground speed, m/s.
    pub v: f64,
    /// Altitude, m.
    pub h: f64,
    /// Ground flight-path angle, rad.
    pub gamma: f64,
    /// Incidence to the air ϑ − γ_a (ϑ − γ in still air), rad.
    pub alpha: f64,
    /// Pitch rate, rad/s.
    pub q: f64,
    /// Signed normal distance from the path, positive to the left of the
    /// direction of flight (above a climbing path), m.
    pub deviation: f64,
    /// Mach number V_a/a(h), with the model's atmosphere (NaN outside its
    /// altitude range).
    pub mach: f64,
    /// Airspeed V_a, m/s (the ground speed in still air).
    pub airspeed: f64,
    /// The canard deflection flown (the servo's output), rad.
    pub beta_actual: f64,
}

/// The rocket flown by classical RK4 with steps no larger than `dt`, landing
/// on the thrust breakpoints and on every requested time. The command is
/// held constant over each [`Plant::step_to`] call (zero-order hold), and so
/// is the wind added from outside ([`Plant::set_gust`]).
#[derive(Debug, Clone)]
pub struct Plant {
    model: Arc<FlightModel>,
    departures: Departures,
    wind: Arc<WindProfile>,
    /// The wind added to the profile's, m/s, held over a step.
    gust: [f64; 2],
    dt: f64,
    t: f64,
    y: State,
    /// The servo's `[δ, δ̇]` (with an ideal servo, δ follows the command
    /// and this is the last one flown).
    servo: [f64; 2],
}

impl Plant {
    /// The paper's rocket in still air at t = 0 on the path at x0, speed V0,
    /// flight path γ = θ(x0), pitch rate q0, and attitude γ + `alpha0` (the
    /// trimmed start the guidance assumes: pass its α0), its thrust scaled
    /// by `thrust_factor`: [`Plant::real`] with nothing else departing.
    pub fn new(
        model: Arc<FlightModel>,
        thrust_factor: f64,
        dt: f64,
        alpha0: f64,
    ) -> Result<Self, GuidanceError> {
        Plant::real(
            model,
            Departures::thrust(thrust_factor),
            Arc::new(WindProfile::still()),
            dt,
            [alpha0, 0.0],
        )
    }

    /// The real rocket: the departures `d`, in the wind profile `wind`, at
    /// t = 0 on the path at x0 with speed V0, flight path θ(x0) + γ error,
    /// pitch rate q0 + tip-off, attitude θ(x0) + δ_γ0 + α0 + pitch error,
    /// and the servo at rest at β0 (`trim` = `[α0, β0]`, the law's start; α0
    /// to the air: δ_γ0 is the air path's angle from the path at x0, V0 in
    /// the profile's wind at the start, 0 in still air).
    pub fn real(
        model: Arc<FlightModel>,
        d: Departures,
        wind: Arc<WindProfile>,
        dt: f64,
        trim: [f64; 2],
    ) -> Result<Self, GuidanceError> {
        d.validate()?;
        require("dt", dt, dt > 0.0, "dt > 0 s")?;
        let l = model.launch;
        let e = d.launch;
        let (x, z) = model.path.position(l.x0);
        let path = model.path.point(l.x0).gamma;
        let [alpha0, beta0] = trim;
        let (sg, cg) = path.sin_cos();
        let delta0 = AirRelative::new(l.v0, sg, cg, wind.at(l.h0 + z)).delta;
        let y = [
            x,
            l.h0 + z,
            l.v0,
            path + e.gamma,
            path + delta0 + alpha0 + e.pitch,
            l.q0 + e.rate,
        ];
        Ok(Plant {
            model,
            departures: d,
            wind,
            gust: [0.0; 2],
            dt,
            t: 0.0,
            y,
            servo: [d.servo.command(beta0), 0.0],
        })
    }

    /// Time, s.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The state `[X, Z, V, γ, ϑ, q]`.
    pub fn state(&self) -> &State {
        &self.y
    }

    /// The servo's state `[δ, δ̇]`, rad and rad/s.
    pub fn servo_state(&self) -> [f64; 2] {
        self.servo
    }

    /// The departures it flies with.
    pub fn departures(&self) -> &Departures {
        &self.departures
    }

    /// The wind added to the profile's from the next step on, `[w_x, w_z]`
    /// m/s (gusts, turbulence), held over each step.
    pub fn set_gust(&mut self, w: [f64; 2]) {
        self.gust = w;
    }

    /// The wind at altitude `z`: the profile's plus the gust.
    #[inline]
    fn wind_at(&self, z: f64) -> [f64; 2] {
        let [px, pz] = self.wind.at(z);
        [px + self.gust[0], pz + self.gust[1]]
    }

    /// Puts back a state (with its time and the servo's); refused unless
    /// finite with V > 0.
    pub fn restore(&mut self, t: f64, y: State, servo: [f64; 2]) -> Result<(), GuidanceError> {
        if !t.is_finite() || y.iter().chain(&servo).any(|v| !v.is_finite()) || y[2] <= 0.0 {
            return Err(GuidanceError::BadState {
                why: format!(
                    "plant state t = {t}, {y:?}, servo {servo:?} must be finite with V > 0"
                ),
            });
        }
        self.t = t;
        self.y = y;
        self.servo = servo;
        Ok(())
    }

    /// The outputs, relative to the path.
    pub fn outputs(&self) -> Outputs {
        let l = self.model.launch;
        let [x, z, v, gamma, theta, q] = self.y;
        let (along, deviation) = match &self.model.path {
            // The line: relative to the start point, as before the paths.
            Path::Line(line) => {
                let (s, c) = (line.sin, line.cos);
                let (dx, dz) = (x - l.x0 * c, z - self.model.altitude(l.x0));
                (l.x0 + dx * c + dz * s, -dx * s + dz * c)
            }
            path => path.foot((x, z - l.h0)),
        };
        let (sg, cg) = gamma.sin_cos();
        let rel = AirRelative::new(v, sg, cg, self.wind_at(z));
        Outputs {
            x: along,
            downrange: x,
            v,
            h: z,
            gamma,
            alpha: theta - gamma - rel.delta,
            q,
            deviation,
            mach: self
                .model
                .atmosphere
                .at(z)
                .map_or(f64::NAN, |air| rel.airspeed / air.a),
            airspeed: rel.airspeed,
            beta_actual: self.servo[0],
        }
    }

    /// The times its Runge-Kutta substeps would end at on the way to
    /// `target`, in order, the last `target` itself (none if it is not
    /// ahead). Flying to each in turn with [`Plant::step_to`] gives the bits
    /// of one flight to `target` (each is one substep of the same length and
    /// stage): the points at which a co-simulation can hand the plant a new
    /// deflection between communication points.
    pub fn substep_times(&self, target: f64) -> Vec<f64> {
        let mut out = Vec::new();
        let mut t = self.t;
        while let Some(st) = grid::next_stretch(&self.model.vehicle, t, target, self.dt, 0) {
            out.extend((1..=st.steps).map(|k| st.time(k)));
            t = st.end;
        }
        out
    }

    /// Flies to `target` with the command `beta` held. On error the plant
    /// stays at its last good substep.
    pub fn step_to(&mut self, target: f64, beta: f64) -> Result<(), GuidanceError> {
        self.step_to_with(target, |_| beta)
    }

    /// Flies to `target` with the command a function of time (evaluated
    /// at the Runge-Kutta stage times: an input that follows a polynomial
    /// over the step, for instance). On error the plant stays at its last
    /// good substep.
    pub fn step_to_with(
        &mut self,
        target: f64,
        beta: impl Fn(f64) -> f64,
    ) -> Result<(), GuidanceError> {
        let servo = self.departures.servo;
        let dynamic = servo.is_dynamic();
        while let Some(st) = grid::next_stretch(&self.model.vehicle, self.t, target, self.dt, 0) {
            for k in 1..=st.steps {
                let t1 = st.time(k);
                let h = t1 - self.t;
                let f = |t: f64, y: &Full| -> Result<Full, GuidanceError> {
                    let body: State = std::array::from_fn(|i| y[i]);
                    let u = servo.command(beta(t));
                    let delta = if dynamic { y[6] } else { u };
                    let w = self.wind_at(body[1]);
                    let (d, _) = derivatives_in(
                        &self.model,
                        &self.departures,
                        w,
                        st.stage,
                        t,
                        &body,
                        delta,
                    )?;
                    let [dd, dr] = if dynamic {
                        servo.rates(u, y[6], y[7])
                    } else {
                        [0.0; 2]
                    };
                    Ok([d[0], d[1], d[2], d[3], d[4], d[5], dd, dr])
                };
                let add = |a: &Full, b: &Full, s: f64| -> Full {
                    std::array::from_fn(|i| a[i] + s * b[i])
                };
                let t0 = self.t;
                let y0: Full =
                    std::array::from_fn(|i| if i < 6 { self.y[i] } else { self.servo[i - 6] });
                let k1 = f(t0, &y0)?;
                let k2 = f(t0 + 0.5 * h, &add(&y0, &k1, 0.5 * h))?;
                let k3 = f(t0 + 0.5 * h, &add(&y0, &k2, 0.5 * h))?;
                let k4 = f(t1, &add(&y0, &k3, h))?;
                let mut y: Full = std::array::from_fn(|i| {
                    y0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                });
                if y.iter().any(|v| !v.is_finite()) {
                    return Err(GuidanceError::Singular {
                        t: t1,
                        quantity: "the plant state",
                        value: f64::NAN,
                        why: "the integration diverged",
                    });
                }
                if dynamic {
                    let [a, b] = &mut y[6..8] else { unreachable!() };
                    servo.project(a, b);
                } else {
                    // The deflection flown at the substep's end.
                    y[6] = servo.command(beta(t1));
                }
                self.y = std::array::from_fn(|i| y[i]);
                self.servo = [y[6], y[7]];
                self.t = t1;
            }
        }
        Ok(())
    }
}
