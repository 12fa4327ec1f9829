//! # RocketPlant: the rocket itself, an FMI 2.0 and 3.0 Co-Simulation unit
//!
//! The model on the [`fmi_unit::Model`] contract; the `rocket-plant-fmu`
//! crate exports it as the cdylib of both versions.
//!
//! Flies [`rocket_guidance::plant::Plant`] (a planar rigid body from the force
//! and moment balance, the same aerodynamic, mass, thrust and atmosphere models
//! as the guidance, with its own equations of motion) forward in time under a
//! canard deflection `beta` from outside, for closed-loop studies with
//! RocketGuidance.
//!
//! * Input: `beta` is held constant over each `fmi2DoStep` (zero-order
//!   hold: the value set before the step), unless the master gave its
//!   derivatives (`fmi2SetRealInputDerivatives`, orders 1 and 2): then it
//!   follows `β + β' τ + β'' τ²/2` (τ from the communication point) over
//!   that step. The derivatives hold for one step: after each `fmi2DoStep`
//!   they are 0 again, so a master that stops sending them gets the hold.
//!   FMI 3.0 has no input derivatives: there an importer that gave an
//!   intermediate-update callback may set `beta` at each inner substep end
//!   ([`fmi_unit::Model::intermediate_points`]).
//!   The step is integrated by classical RK4 in substeps no larger than `dt`,
//!   landing on t_a − t_tr and t_a.
//! * `thrustFactor` scales the thrust (the mass flow is unchanged): a mismatch
//!   between the guidance's model and the "real" rocket; `thrustScale`
//!   multiplies it (a motor's spread).
//! * The real rocket, each off by default
//!   ([`rocket_guidance::plant::Departures`]): a wind (`windTable` over
//!   altitude plus the inputs `w_x`, `w_z`, held over each step; `alpha` is
//!   then the incidence to the air, `V` and `gamma` the ground's), a canard
//!   servo with rate and position limits (`servoFrequency`, `servoDamping`,
//!   `servoRateLimit`, `canardLimit`; `beta_actual` is what it flies),
//!   launch errors (`gammaError0`, `pitchError0`, `tipOffRate`) and a
//!   misaligned thrust (`thrustAngle` at `nozzleArm`).
//! * Start: on the commanded path (`pathTable`, or the line at θ) at x0 with
//!   speed V0, flight path γ = θ(x0), pitch rate q0, and the attitude γ + α0
//!   where α0 is the trimmed incidence of the *nominal* rocket (eqs. 24-27
//!   with thrustFactor = 1): the launch the guidance assumes.
//! * `deviation` is the signed normal distance from the path (positive to the
//!   left of the direction of flight, above a climbing path), `pathDistance`
//!   (and `x`) the arc length of the foot of that normal.
//! * Time counts from ignition at the experiment's start time.

#![deny(unsafe_code)]

/// The registry parameters this unit carries.
const SCOPE: rocket_guidance::params::Scope = rocket_guidance::params::Scope::Both;

use fmi_unit::description::{Enumeration, GuidCache, Kind, ModelInfo, Variable};
use fmi_unit::{Log, Model, Status, StepOutcome};
use rocket_fmu_common::{
    ATMOSPHERE_ENUM, Rocket, RocketError, SavedTables, Tables, UNITS, bounded, concat, decode,
    encode, input, of_unit, output, param, parameter_count, parameters, real, shared,
};
use rocket_guidance::error::{InvalidParameter, ParameterValue};
use rocket_guidance::guidance::Guidance;
use rocket_guidance::params::{Scope, SiUnit};
use rocket_guidance::plant::{Departures, Plant};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

pub use rocket_fmu_common::bundled_tables;

fmi_unit::declare! {
    RocketPlant, reexport rocket_fmu_common::vr;
    THRUST_FACTOR = 16 => Declared::real(
        param(
            "thrustFactor",
            Kind::Real {
                start: Some(1.0),
                unit: None,
                display_unit: None,
                min: Some(0.0),
                max: None,
            },
            "Multiplicative thrust error of the real rocket (>= 0; 1 = nominal)",
        ),
        |p| p.settings.thrust_factor,
    )
    .set_real(|p, v| p.settings.thrust_factor = v);
    // The real rocket's departures from the law's (60-69), the wind from
    // outside (70-71), what it flies (80-81); the wind profile is the
    // registry's windTable (204).
    THRUST_SCALE = 60 => Declared::real(
        param(
            "thrustScale",
            Kind::Real {
                start: Some(1.0),
                unit: None,
                display_unit: None,
                min: Some(0.0),
                max: None,
            },
            "Motor-to-motor thrust factor (>= 0; 1 = nominal), multiplying thrustFactor: a dispersion's",
        ),
        |p| p.settings.thrust_scale,
    )
    .set_real(|p, v| p.settings.thrust_scale = v);
    SERVO_FREQUENCY = 61 => Declared::real(shared::SERVO_FREQUENCY, |p| p.settings.departures.servo.frequency)
    .set_real(|p, v| p.settings.departures.servo.frequency = v);
    SERVO_DAMPING = 62 => Declared::real(shared::SERVO_DAMPING, |p| p.settings.departures.servo.damping)
    .set_real(|p, v| p.settings.departures.servo.damping = v);
    SERVO_RATE_LIMIT = 63 => Declared::real(shared::SERVO_RATE_LIMIT, |p| p.settings.departures.servo.rate_limit)
    .set_real(|p, v| p.settings.departures.servo.rate_limit = v);
    CANARD_LIMIT = 64 => Declared::real(shared::CANARD_LIMIT, |p| p.settings.departures.servo.limit)
    .set_real(|p, v| p.settings.departures.servo.limit = v);
    GAMMA_ERROR0 = 65 => Declared::real(
        param(
            "gammaError0",
            of_unit(Some(0.0), SiUnit::Rad),
            "Launch error: the flight-path angle at t = 0 minus the path's",
        ),
        |p| p.settings.departures.launch.gamma,
    )
    .set_real(|p, v| p.settings.departures.launch.gamma = v);
    PITCH_ERROR0 = 66 => Declared::real(
        param(
            "pitchError0",
            of_unit(Some(0.0), SiUnit::Rad),
            "Launch error: the pitch attitude at t = 0 minus the law's (the path's angle plus its trimmed incidence)",
        ),
        |p| p.settings.departures.launch.pitch,
    )
    .set_real(|p, v| p.settings.departures.launch.pitch = v);
    TIP_OFF_RATE = 67 => Declared::real(
        param(
            "tipOffRate",
            of_unit(Some(0.0), SiUnit::RadPerS),
            "Launch error: the pitch rate at t = 0 added to q0 (tip-off)",
        ),
        |p| p.settings.departures.launch.rate,
    )
    .set_real(|p, v| p.settings.departures.launch.rate = v);
    THRUST_ANGLE = 68 => Declared::real(
        param(
            "thrustAngle",
            bounded(
                of_unit(Some(0.0), SiUnit::Rad),
                Some((-std::f64::consts::FRAC_PI_2).next_up()),
                Some(std::f64::consts::FRAC_PI_2.next_down()),
            ),
            "Thrust misalignment in the plane of flight, positive towards the body's upper side (|thrustAngle| < 90 deg): a nose-down moment nozzleArm T sin(thrustAngle)",
        ),
        |p| p.settings.departures.thrust_angle,
    )
    .set_real(|p, v| p.settings.departures.thrust_angle = v);
    NOZZLE_ARM = 69 => Declared::real(
        param(
            "nozzleArm",
            real(Some(0.0), "m"),
            "Distance of the nozzle aft of the centre of mass, the misaligned thrust's arm",
        ),
        |p| p.settings.departures.nozzle_arm,
    )
    .set_real(|p, v| p.settings.departures.nozzle_arm = v);
    W_X = 70 => Declared::real(shared::W_X, |p| p.settings.gust[0])
    .set_real(|p, v| p.settings.gust[0] = v);
    W_Z = 71 => Declared::real(shared::W_Z, |p| p.settings.gust[1])
    .set_real(|p, v| p.settings.gust[1] = v);
    BETA = 20 => Declared::real(
        input(
            "beta",
            of_unit(Some(0.0), SiUnit::Rad),
            "Canard deflection: held constant over each communication step, or, with its first and second derivatives set (FMI 2.0's input derivatives), the polynomial they give over that step; with FMI 3.0's intermediate update, also set at each internal substep",
        ),
        |p| p.settings.beta,
    )
    .set_real(|p, v| p.settings.beta = v);
    // The outputs: before the end of initialization, the launch values.
    X = 30 => Declared::real(
        output(
            "x",
            real(None, "m"),
            "Distance along the commanded path of the foot of the normal from the rocket (= pathDistance; the guidance's x_in)",
        ),
        |p| p.output_or(|o| o.x, |l| l.x0),
    );
    V = 31 => Declared::real(
        output("V", real(None, "m/s"), "Ground speed"),
        |p| p.output_or(|o| o.v, |l| l.v0),
    );
    H = 32 => Declared::real(
        output("h", real(None, "m"), "Altitude"),
        |p| p.output_or(|o| o.h, |l| l.h0 + l.x0 * l.theta.sin()),
    );
    GAMMA = 33 => Declared::real(
        output(
            "gamma",
            of_unit(None, SiUnit::Rad),
            "Ground flight-path angle above the horizontal",
        ),
        |p| p.output_or(|o| o.gamma, |l| l.theta),
    );
    ALPHA = 34 => Declared::real(
        output(
            "alpha",
            of_unit(None, SiUnit::Rad),
            "Incidence to the air: pitch attitude minus the air-relative flight-path angle (minus gamma in still air)",
        ),
        |p| p.output_or(|o| o.alpha, |_| 0.0),
    );
    Q = 35 => Declared::real(
        output("q", of_unit(None, SiUnit::RadPerS), "Pitch rate"),
        |p| p.output_or(|o| o.q, |l| l.q0),
    );
    DEVIATION = 36 => Declared::real(
        output(
            "deviation",
            real(None, "m"),
            "Signed normal distance from the commanded path, positive to the left of the direction of flight (above a climbing path)",
        ),
        |p| p.output_or(|o| o.deviation, |_| 0.0),
    );
    PATH_DISTANCE = 37 => Declared::real(
        output(
            "pathDistance",
            real(None, "m"),
            "Arc length along the commanded path of the foot of the normal from the rocket",
        ),
        |p| p.output_or(|o| o.x, |l| l.x0),
    );
    DOWNRANGE = 38 => Declared::real(
        output(
            "downrange",
            real(None, "m"),
            "Horizontal distance from the start of the path",
        ),
        |p| p.output_or(|o| o.downrange, |l| l.x0 * l.theta.cos()),
    );
    MACH = 39 => Declared::real(
        output(
            "mach",
            Kind::Real {
                start: None,
                unit: None,
                display_unit: None,
                min: None,
                max: None,
            },
            "Mach number: airspeed over the speed of sound at the altitude, in the atmosphere model",
        ),
        |p| match &p.run {
            Some(r) => r.plant.outputs().mach,
            // At the launch, as h before the end of initialization.
            None => {
                let params = &p.settings.rocket.params;
                let l = params.launch;
                let h = l.h0 + l.x0 * l.theta.sin();
                params.atmosphere.at(h).map_or(f64::NAN, |air| l.v0 / air.a)
            }
        },
    );
    AIRSPEED = 80 => Declared::real(
        output(
            "airspeed",
            real(None, "m/s"),
            "Airspeed: the speed relative to the air (V in still air)",
        ),
        |p| p.output_or(|o| o.airspeed, |l| l.v0),
    );
    BETA_ACTUAL = 81 => Declared::real(
        output(
            "beta_actual",
            of_unit(None, SiUnit::Rad),
            "Canard deflection flown: the servo's output (the command beta, clipped at canardLimit, with an ideal servo)",
        ),
        |p| match &p.run {
            Some(r) => r.plant.outputs().beta_actual,
            None => p.settings.beta,
        },
    );
}

const PARAMETERS: [Variable; parameter_count(Scope::Both)] = parameters(Scope::Both);
const ALL: [Variable; PARAMETERS.len() + VARIABLES.len()] = concat(PARAMETERS, VARIABLES);

/// The unit's description.
pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "RocketPlant",
    description: "The canard rocket flown forward in time (planar rigid body: position, speed, flight-path angle, attitude, pitch rate) under a canard deflection from outside",
    version: env!("CARGO_PKG_VERSION"),
    log_categories: &[
        (
            "logStatusError",
            "Errors: refused calls, bad parameters or tables, failed steps",
        ),
        ("logStatusWarning", "Warnings"),
        (
            "logStatusDiscard",
            "Discarded steps, with the time and the reason",
        ),
        (
            "logPlant",
            "Plant trace: position, deviation and incidence after each step",
        ),
    ],
    default_experiment: (0.0, 25.0, 0.001),
    units: &UNITS,
    enumerations: &[ATMOSPHERE_ENUM] as &[Enumeration],
    variables: &ALL,
    about_html: r#"<p>A planar rigid body in the vertical plane (horizontal position X, altitude Z, speed V, flight-path angle
gamma, pitch attitude theta_b, pitch rate q; alpha = theta_b - gamma) written from the force and moment balance, with thrust
along the body axis and the same aerodynamic, mass, thrust and atmosphere models as RocketGuidance. The canard deflection
<code>beta</code> is held constant over each <code>fmi2DoStep</code> (zero-order hold), or, when the master sets its first and
second derivatives (<code>fmi2SetRealInputDerivatives</code>; they hold for that one step), follows the polynomial they give.
FMI 3.0 has no input derivatives: there, an importer that passes an intermediate-update callback to
<code>fmi3InstantiateCoSimulation</code> is called at the end of each internal substep inside <code>fmi3DoStep</code> and may
set <code>beta</code> for the substeps that follow (<code>providesIntermediateUpdate</code>); without one, beta is held.
The step is integrated by classical RK4 in
substeps no larger than <code>dt</code>, landing on the thrust breakpoints. <code>thrustFactor</code> and <code>thrustScale</code> scale the thrust.
Off by default, the real rocket's departures: a wind (<code>windTable</code> over altitude plus the inputs <code>w_x</code>, <code>w_z</code>;
the aerodynamics then see the air-relative velocity, <code>alpha</code> is the incidence to the air and <code>airspeed</code> its speed),
a second-order canard servo with rate and position limits (<code>beta_actual</code> is the deflection flown), launch errors and a
misaligned thrust.
The rocket starts on the commanded path (<code>pathTable</code>, or the line at theta) at x0 with speed V0, flight path
gamma = theta(x0), pitch rate q0 and the trimmed incidence of the nominal rocket. <code>deviation</code> is the signed normal
distance from the path (positive to the left of the direction of flight, above a climbing path), <code>pathDistance</code>
the arc length of its foot.
Approximations: flat Earth, constant g, no jet damping, aerodynamics linear in alpha and beta.</p>"#,
    max_output_derivative_order: 0,
    can_interpolate_inputs: true,
    intermediate_update: &[vr::BETA],
    dimensions: &rocket_fmu_common::AERO_DIMENSIONS,
    arrays: &rocket_fmu_common::AERO_ARRAYS,
    guid_cache: GuidCache::new(),
};

#[derive(Debug, Clone)]
struct Run {
    plant: Plant,
    tables: Arc<Tables>,
    start_time: f64,
}

/// What the importer sets: the parameters and the input (serialized as
/// they are in a snapshot).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Settings {
    rocket: Rocket,
    thrust_factor: f64,
    /// thrustScale, multiplying `thrust_factor`.
    thrust_scale: f64,
    /// The servo, the launch errors and the thrust's misalignment (its
    /// thrust factor is set from the two above when the plant is built).
    departures: Departures,
    /// wind_x, wind_z.
    gust: [f64; 2],
    beta: f64,
    /// β' and β'' for the next step (fmi2SetRealInputDerivatives).
    beta_rates: [f64; 2],
}

/// One RocketPlant instance. (The resources folder is the instance's, not
/// part of this state: it comes with each initialization.)
#[derive(Debug, Clone)]
pub struct RocketPlant {
    settings: Settings,
    run: Option<Run>,
}

/// What a step changes ([`Model::checkpoint`]).
#[derive(Debug)]
pub struct Checkpoint {
    beta: f64,
    beta_rates: [f64; 2],
    gust: [f64; 2],
    plant: Option<Plant>,
}

#[derive(Serialize, Deserialize)]
struct Saved {
    settings: Settings,
    run: Option<SavedRun>,
}

#[derive(Serialize, Deserialize)]
struct SavedRun {
    tables: SavedTables,
    t: f64,
    y: [f64; 6],
    servo: [f64; 2],
    start_time: f64,
}

impl RocketPlant {
    /// An output of the plant (`before`: its value before the end of
    /// initialization, from the launch parameters).
    fn output_or(
        &self,
        now: fn(&rocket_guidance::plant::Outputs) -> f64,
        before: fn(&rocket_guidance::params::Launch) -> f64,
    ) -> f64 {
        match &self.run {
            Some(r) => now(&r.plant.outputs()),
            None => before(&self.settings.rocket.params.launch),
        }
    }

    fn build(&self, tables: Tables, start_time: f64) -> Result<Run, RocketError> {
        let params = self.settings.rocket.params;
        // Each factor by its own name (their product is checked as the
        // thrust factor the plant flies).
        for (name, v) in [
            ("thrustFactor", self.settings.thrust_factor),
            ("thrustScale", self.settings.thrust_scale),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(InvalidParameter {
                    name,
                    value: ParameterValue::Real(v),
                    expected: format!("a finite value with {name} >= 0"),
                }
                .into());
            }
        }
        let model = Arc::new(self.settings.rocket.build(&tables)?);
        // The nominal rocket's trimmed start at t = 0 (thrustFactor = 1, in
        // windTable's profile): the incidence to the air and the deflection
        // the law starts with.
        let start = *Guidance::new(model.clone(), params.solver)
            .map_err(RocketError::InitialIncidence)?
            .current();
        let departures = Departures {
            thrust_factor: self.settings.thrust_factor * self.settings.thrust_scale,
            ..self.settings.departures
        };
        let profile = Arc::new(tables.wind_profile());
        let mut plant = Plant::real(
            model,
            departures,
            profile,
            params.solver.dt,
            [start.alpha, start.beta],
        )
        .map_err(RocketError::Model)?;
        plant.set_gust(self.settings.gust);
        Ok(Run {
            plant,
            tables: Arc::new(tables),
            start_time,
        })
    }
}

impl Model for RocketPlant {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        RocketPlant {
            settings: Settings {
                rocket: Rocket::default(),
                thrust_factor: 1.0,
                thrust_scale: 1.0,
                departures: Departures::NONE,
                gust: [0.0; 2],
                beta: 0.0,
                beta_rates: [0.0; 2],
            },
            run: None,
        }
    }

    fn get_real(&self, r: u32) -> f64 {
        DECLARED
            .get_real(self, r)
            .or_else(|| self.settings.rocket.get_real(SCOPE, r))
            .unwrap_or(f64::NAN)
    }

    fn get_integer(&self, r: u32) -> i32 {
        self.settings.rocket.get_integer(r).unwrap_or(0)
    }

    fn get_string(&self, r: u32) -> &str {
        DECLARED
            .get_string(self, r)
            .or_else(|| self.settings.rocket.get_string(r))
            .unwrap_or("")
    }

    fn set_real(&mut self, r: u32, v: f64) {
        if !DECLARED.set_real(self, r, v) {
            self.settings.rocket.set_real(SCOPE, r, v);
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) {
        self.settings.rocket.set_integer(r, v);
    }

    fn set_string(&mut self, r: u32, v: &str) {
        if !DECLARED.set_string(self, r, v) {
            self.settings.rocket.set_string(r, v);
        }
    }

    fn dimension(&self, r: u32) -> u64 {
        self.settings.rocket.dimension(r).unwrap_or(0)
    }

    fn set_dimension(&mut self, r: u32, n: u64) {
        self.settings.rocket.set_dimension(r, n);
    }

    fn real_array(&self, r: u32) -> &[f64] {
        self.settings.rocket.real_array(r).unwrap_or(&[])
    }

    fn set_real_array(&mut self, r: u32, values: &[f64]) {
        self.settings.rocket.set_real_array(r, values);
    }

    fn exit_initialization(
        &mut self,
        start_time: f64,
        resources: Option<&Path>,
        log: &impl Log,
    ) -> Result<(), RocketError> {
        let tables = self.settings.rocket.load(resources)?;
        if log.enabled("logStatusWarning") {
            for w in self.settings.rocket.warnings(&tables) {
                log.log(fmi_unit::Status::Warning, "logStatusWarning", &w);
            }
        }
        self.run = Some(self.build(tables, start_time)?);
        Ok(())
    }

    fn interpolates(r: u32, order: i32) -> bool {
        r == vr::BETA && (1..=2).contains(&order)
    }

    fn set_input_derivative(&mut self, _r: u32, order: i32, value: f64) {
        self.settings.beta_rates[order as usize - 1] = value;
    }

    /// The plant's Runge-Kutta substep ends (at most `dt` apart, on the
    /// thrust breakpoints): an FMI 3.0 importer with an intermediate-update
    /// callback may set `beta` at each, for the substeps that follow.
    fn intermediate_points(&self, t: f64, h: f64) -> Vec<f64> {
        match &self.run {
            Some(run) => run
                .plant
                .substep_times(t + h - run.start_time)
                .into_iter()
                .map(|s| s + run.start_time)
                .collect(),
            None => vec![t + h],
        }
    }

    fn do_step(&mut self, t: f64, h: f64, log: &impl Log) -> StepOutcome {
        let beta = self.settings.beta;
        // The derivatives hold for this step only.
        let [b1, b2] = std::mem::take(&mut self.settings.beta_rates);
        let Some(run) = self.run.as_mut() else {
            return StepOutcome::Error(
                "no plant: the end of initialization mode did not succeed".into(),
            );
        };
        if !beta.is_finite() {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("input beta = {beta} is not finite"),
            };
        }
        let gust = self.settings.gust;
        if gust.iter().any(|w| !w.is_finite()) {
            return StepOutcome::Discard {
                reached: t,
                reason: format!("input wind_x, wind_z = {gust:?} is not finite"),
            };
        }
        run.plant.set_gust(gust);
        let target = t + h - run.start_time;
        let r = if b1 == 0.0 && b2 == 0.0 {
            run.plant.step_to(target, beta)
        } else {
            let tc = t - run.start_time;
            run.plant.step_to_with(target, |s| {
                let tau = s - tc;
                beta + tau * (b1 + 0.5 * tau * b2)
            })
        };
        if log.enabled("logPlant") {
            let o = run.plant.outputs();
            log.log(
                Status::Ok,
                "logPlant",
                &format!(
                    "t = {} s: x = {} m, deviation = {} m, alpha = {} rad, beta = {beta} rad",
                    run.plant.time() + run.start_time,
                    o.x,
                    o.deviation,
                    o.alpha
                ),
            );
        }
        match r {
            Ok(()) => StepOutcome::Done,
            Err(e) => StepOutcome::Discard {
                reached: run.plant.time() + run.start_time,
                reason: e.to_string(),
            },
        }
    }

    /// The input, its derivatives and the plant (an `Arc` to the model and
    /// plain data: no allocation).
    type Checkpoint = Checkpoint;

    fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            beta: self.settings.beta,
            beta_rates: self.settings.beta_rates,
            gust: self.settings.gust,
            plant: self.run.as_ref().map(|r| r.plant.clone()),
        }
    }

    fn rollback(&mut self, c: Checkpoint) {
        self.settings.beta = c.beta;
        self.settings.beta_rates = c.beta_rates;
        self.settings.gust = c.gust;
        if let (Some(run), Some(plant)) = (self.run.as_mut(), c.plant) {
            run.plant = plant;
        }
    }

    fn to_bytes(&self) -> Vec<u8> {
        let saved = Saved {
            settings: self.settings.clone(),
            run: self.run.as_ref().map(|r| SavedRun {
                tables: r.tables.save(),
                t: r.plant.time(),
                y: *r.plant.state(),
                servo: r.plant.servo_state(),
                start_time: r.start_time,
            }),
        };
        encode(&saved)
    }

    type Error = RocketError;

    fn from_bytes(bytes: &[u8]) -> Result<Self, RocketError> {
        let s: Saved = decode(bytes)?;
        let mut m = RocketPlant {
            settings: s.settings,
            run: None,
        };
        if let Some(r) = s.run {
            let mut run = m.build(Tables::restore(r.tables)?, r.start_time)?;
            run.plant
                .restore(r.t, r.y, r.servo)
                .map_err(RocketError::SavedState)?;
            m.run = Some(run);
        }
        Ok(m)
    }
}
