//! The rocket itself, flown forward in time: a planar rigid body in the
//! vertical plane, written from the force and moment balance (not from the
//! guidance's rearranged formulas). It shares the look-ups with the guidance
//! (atmosphere, aerodynamic table, mass, thrust, J, ξ) and nothing else.
//!
//! State `[X, Z, V, γ, ϑ, q]`: horizontal position and altitude (m), speed
//! (m/s), flight-path angle γ, pitch attitude ϑ (rad, above the horizontal) and
//! pitch rate q = ϑ̇ (rad/s); the incidence is α = ϑ − γ. With thrust along the
//! body axis:
//!
//! ```text
//! Ẋ = V cos γ              Ż = V sin γ
//! m V̇  = T cos α − D − m g sin γ
//! m V γ̇ = T sin α + L − m g cos γ
//! ϑ̇ = q                    J q̇ = M_F − ξ (L cos α + D sin α)
//! L = qd (α C_L^α + β C_L^β),  D = qd C_D(α),  M_F = qd l (α C_m^α + β C_m^β + (q l/2V) C_m^q)
//! ```
//!
//! Approximations, the paper's: flat Earth and constant g; no jet damping and
//! no J̇ term in the moment balance; aerodynamics linear in α and β as in (6).

use crate::error::GuidanceError;
use crate::grid;
use crate::model::FlightModel;
use crate::path::Path;
use crate::vehicle::Stage;
use std::sync::Arc;

/// `[X, Z, V, γ, ϑ, q]`.
pub type State = [f64; 6];

/// The state derivative at `t` with canard deflection `beta`, thrust scaled by
/// `thrust_factor` (a thrust error of the real rocket).
#[inline]
pub fn derivatives(
    model: &FlightModel,
    stage: Stage,
    t: f64,
    y: &State,
    beta: f64,
    thrust_factor: f64,
) -> Result<State, GuidanceError> {
    let [_x, z, v, gamma, theta, q] = *y;
    if v.is_nan() || v <= 0.0 {
        return Err(GuidanceError::NonPositiveSpeed { t, v });
    }
    let p = model.vehicle.params();
    let air = model
        .atmosphere
        .at(z)
        .map_err(|source| GuidanceError::Altitude { t, source })?;
    let (c, _) = model.aero.coeffs(v / air.a);
    let veh = model.vehicle.at(t, stage);
    let thrust = veh.thrust * thrust_factor;
    let alpha = theta - gamma;
    let qd = 0.5 * air.rho * v * v * p.area;
    let cd0 = if stage == Stage::Coast {
        c.cd0 + c.cdfd
    } else {
        c.cd0
    };
    let lift = qd * (alpha * c.cla + beta * c.clb);
    let drag = qd * (cd0 + c.kd * alpha * alpha);
    let (sa, ca) = alpha.sin_cos();
    let (sg, cg) = gamma.sin_cos();
    let moment_f =
        qd * p.ref_length * (alpha * c.cma + beta * c.cmb + q * p.ref_length / (2.0 * v) * c.cmq);
    Ok([
        v * cg,
        v * sg,
        (thrust * ca - drag) / veh.mass - model.g * sg,
        (thrust * sa + lift - veh.mass * model.g * cg) / (veh.mass * v),
        q,
        (moment_f - veh.xi * (lift * ca + drag * sa)) / veh.j,
    ])
}

/// What the plant reports, relative to the commanded path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// Distance along the path of the foot of the normal from the rocket
    /// (the arc length s; along the line on the line), m.
    pub x: f64,
    /// Horizontal distance from the start of the path, m.
    pub downrange: f64,
    /// Speed, m/s.
    pub v: f64,
    /// Altitude, m.
    pub h: f64,
    /// Flight-path angle, rad.
    pub gamma: f64,
    /// Incidence ϑ − γ, rad.
    pub alpha: f64,
    /// Pitch rate, rad/s.
    pub q: f64,
    /// Signed normal distance from the path, positive to the left of the
    /// direction of flight (above a climbing path), m.
    pub deviation: f64,
    /// Mach number V/a(h), with the model's atmosphere (NaN outside its
    /// altitude range).
    pub mach: f64,
}

/// The rocket flown by classical RK4 with steps no larger than `dt`, landing
/// on the thrust breakpoints and on every requested time. The deflection is
/// held constant over each [`Plant::step_to`] call (zero-order hold).
#[derive(Debug, Clone)]
pub struct Plant {
    model: Arc<FlightModel>,
    thrust_factor: f64,
    dt: f64,
    t: f64,
    y: State,
}

impl Plant {
    /// The rocket at t = 0 on the path at x0, speed V0, flight path γ = θ(x0),
    /// pitch rate q0, and attitude γ + `alpha0` (the trimmed start the
    /// guidance assumes: pass its α0).
    pub fn new(
        model: Arc<FlightModel>,
        thrust_factor: f64,
        dt: f64,
        alpha0: f64,
    ) -> Result<Self, GuidanceError> {
        use crate::error::require;
        require(
            "thrustFactor",
            thrust_factor,
            thrust_factor >= 0.0,
            "thrustFactor ≥ 0",
        )?;
        require("dt", dt, dt > 0.0, "dt > 0 s")?;
        let l = model.launch;
        let (x, z) = model.path.position(l.x0);
        let gamma = model.path.point(l.x0).gamma;
        let y = [x, l.h0 + z, l.v0, gamma, gamma + alpha0, l.q0];
        Ok(Plant {
            model,
            thrust_factor,
            dt,
            t: 0.0,
            y,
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

    /// Puts back a state (with its time); refused unless finite with V > 0.
    pub fn restore(&mut self, t: f64, y: State) -> Result<(), GuidanceError> {
        if !t.is_finite() || y.iter().any(|v| !v.is_finite()) || y[2] <= 0.0 {
            return Err(GuidanceError::BadState {
                why: format!("plant state t = {t}, {y:?} must be finite with V > 0"),
            });
        }
        self.t = t;
        self.y = y;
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
        Outputs {
            x: along,
            downrange: x,
            v,
            h: z,
            gamma,
            alpha: theta - gamma,
            q,
            deviation,
            mach: self
                .model
                .atmosphere
                .at(z)
                .map_or(f64::NAN, |air| v / air.a),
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

    /// Flies to `target` with the deflection `beta` held. On error the plant
    /// stays at its last good substep.
    pub fn step_to(&mut self, target: f64, beta: f64) -> Result<(), GuidanceError> {
        self.step_to_with(target, |_| beta)
    }

    /// Flies to `target` with the deflection a function of time (evaluated
    /// at the Runge-Kutta stage times: an input that follows a polynomial
    /// over the step, for instance). On error the plant stays at its last
    /// good substep.
    pub fn step_to_with(
        &mut self,
        target: f64,
        beta: impl Fn(f64) -> f64,
    ) -> Result<(), GuidanceError> {
        while let Some(st) = grid::next_stretch(&self.model.vehicle, self.t, target, self.dt, 0) {
            for k in 1..=st.steps {
                let t1 = st.time(k);
                let h = t1 - self.t;
                let f = |t: f64, y: &State| {
                    derivatives(&self.model, st.stage, t, y, beta(t), self.thrust_factor)
                };
                let add = |a: &State, b: &State, s: f64| -> State {
                    std::array::from_fn(|i| a[i] + s * b[i])
                };
                let t0 = self.t;
                let k1 = f(t0, &self.y)?;
                let k2 = f(t0 + 0.5 * h, &add(&self.y, &k1, 0.5 * h))?;
                let k3 = f(t0 + 0.5 * h, &add(&self.y, &k2, 0.5 * h))?;
                let k4 = f(t1, &add(&self.y, &k3, h))?;
                let y: State = std::array::from_fn(|i| {
                    self.y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                });
                if y.iter().any(|v| !v.is_finite()) {
                    return Err(GuidanceError::Singular {
                        t: t1,
                        quantity: "the plant state",
                        value: f64::NAN,
                        why: "the integration diverged",
                    });
                }
                self.y = y;
                self.t = t1;
            }
        }
        Ok(())
    }
}
