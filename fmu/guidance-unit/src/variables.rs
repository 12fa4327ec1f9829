//! The variables of RocketGuidance, each declared once ([`fmi_unit::declare!`]):
//! its value reference, description, and how it is read, written and
//! differentiated. The registry's parameters come from
//! `rocket_guidance::params`. `modelDescription.xml` is generated from these
//! (`cargo xtask fmu`).

use crate::{LineFeedbackMode, RocketGuidance, StateSource};
use fmi_unit::description::{Enumeration, GuidCache, Kind, ModelInfo, Variable};
use rocket_fmu_common::{
    ATMOSPHERE_ENUM, POSITIVE, UNITS, bounded, concat, input, of_unit, output, param,
    parameter_count, parameters, real, shared,
};
use rocket_guidance::params::{Scope, SiUnit};

fmi_unit::declare! {
    RocketGuidance, reexport rocket_fmu_common::vr;
    // Value references: unique across all types, as FMI 3.0 asks (Real
    // 19-54, 61-64 and 70-71 (as RocketPlant's) beside the registry's 1-47; Integer and
    // Enumeration 100 + n, the registry's atmosphere is 101; Boolean 150;
    // the registry's Strings 201-204).
    STATE_SOURCE = 102 => Declared::integer(
        param(
            "stateSource",
            Kind::Enumeration {
                declared_type: "StateSource",
                start: Some(StateSource::Internal.number()),
            },
            "internal: the solver's own x and V; measured: x and V reset to x_in and V_in at the start of each step",
        ),
        |g| g.settings.state_source.number(),
    )
    .set_integer(|g, v| {
        // The layer has checked that v is an item of the enumeration.
        if let Some(s) = StateSource::from_number(v) {
            g.settings.state_source = s;
        }
    });
    X_IN = 20 => Declared::real(
        input(
            "x_in",
            real(Some(0.0), "m"),
            "Measured distance along the path (RocketPlant's x, the arc length of the foot of the normal): the solver's x when stateSource = measured, and where the line feedback reads the path's angle when lineFeedback = on",
        ),
        |g| g.settings.x_in,
    )
    .set_real(|g, v| g.settings.x_in = v);
    V_IN = 21 => Declared::real(
        input(
            "V_in",
            bounded(real(Some(900.0), "m/s"), Some(POSITIVE), None),
            "Measured speed, used only when stateSource = measured (> 0)",
        ),
        |g| g.settings.v_in,
    )
    .set_real(|g, v| g.settings.v_in = v);
    W_X = 70 => Declared::real(shared::W_X, |g| g.settings.wind_in[0])
    .set_real(|g, v| g.settings.wind_in[0] = v);
    W_Z = 71 => Declared::real(shared::W_Z, |g| g.settings.wind_in[1])
    .set_real(|g, v| g.settings.wind_in[1] = v);
    LINE_FEEDBACK = 103 => Declared::integer(
        param(
            "lineFeedback",
            Kind::Enumeration {
                declared_type: "LineFeedback",
                start: Some(LineFeedbackMode::Off.number()),
            },
            "off: the paper's feed-forward law; on: the loop on the measured deviation (deviation_in, gamma_in, x_in) commands a curvature on top of the path's",
        ),
        |g| g.settings.feedback.mode.number(),
    )
    .set_integer(|g, v| {
        if let Some(m) = LineFeedbackMode::from_number(v) {
            g.settings.feedback.mode = m;
        }
    });
    DEVIATION_IN = 22 => Declared::real(
        input(
            "deviation_in",
            real(Some(0.0), "m"),
            "Measured normal deviation from the path (RocketPlant's deviation, positive to the left of the direction of flight), used only when lineFeedback = on",
        ),
        |g| g.settings.feedback.deviation_in,
    )
    .set_real(|g, v| g.settings.feedback.deviation_in = v);
    GAMMA_IN = 23 => Declared::real(
        input(
            "gamma_in",
            of_unit(Some(0.0), SiUnit::Rad),
            "Measured flight-path angle (RocketPlant's gamma), used only when lineFeedback = on",
        ),
        |g| g.settings.feedback.gamma_in,
    )
    .set_real(|g, v| g.settings.feedback.gamma_in = v);
    LINE_BANDWIDTH = 24 => Declared::real(
        loop_parameter(
            "lineBandwidth",
            2.0,
            Some(POSITIVE),
            Some("rad/s"),
            "The loop's natural frequency omega, rad/s (> 0); its command filter sits at 10 omega",
        ),
        |g| g.settings.feedback.design.bandwidth,
    )
    .set_real(|g, v| g.settings.feedback.design.bandwidth = v);
    LINE_DAMPING = 25 => Declared::real(
        loop_parameter(
            "lineDamping",
            0.7,
            Some(POSITIVE),
            None,
            "The loop's damping ratio zeta (> 0)",
        ),
        |g| g.settings.feedback.design.damping,
    )
    .set_real(|g, v| g.settings.feedback.design.damping = v);
    LINE_INTEGRAL = 26 => Declared::real(
        loop_parameter(
            "lineIntegral",
            2.0 / 3.0,
            Some(0.0),
            Some("rad/s"),
            "The loop's integral pole a, rad/s (>= 0; 0: no integral action)",
        ),
        |g| g.settings.feedback.design.integral,
    )
    .set_real(|g, v| g.settings.feedback.design.integral = v);
    KAPPA_LOOP = 54 => Declared::real(
        output(
            "kappa_loop",
            of_unit(None, SiUnit::RadPerM),
            "The loop's share of the curvature flown (kappa minus the path's), rad/m; 0 with lineFeedback = off",
        ),
        |g| g.run.as_ref().map_or(0.0, |r| r.solver.feedback_curvature()),
    )
    .rates(|g| g.rates(|d| d.kappa_loop));
    // The outputs: before the end of initialization, the launch values where
    // they are parameters and 0 where they are computed.
    ALPHA = 30 => Declared::real(
        output(
            "alpha",
            of_unit(None, SiUnit::Rad),
            "Incidence: angle from the velocity to the body axis, nose-up positive (in a wind, from the air-relative velocity)",
        ),
        |g| g.sample_or(|s| s.alpha, |_| 0.0),
    )
    .rates(|g| g.rates(|d| d.alpha));
    BETA = 31 => Declared::real(
        output(
            "beta",
            of_unit(None, SiUnit::Rad),
            "Canard deflection that keeps the rocket on the path: the command (through the servo of servoFrequency, fed forward; clipped at canardLimit)",
        ),
        RocketGuidance::beta,
    )
    .rates(RocketGuidance::beta_rates);
    V = 32 => Declared::real(
        output("V", real(None, "m/s"), "Speed"),
        |g| g.sample_or(|s| s.v, |p| p.launch.v0),
    )
    .rates(|g| g.rates(|d| d.v));
    X = 33 => Declared::real(
        output(
            "x",
            real(None, "m"),
            "Distance along the path (arc length from its start)",
        ),
        |g| g.sample_or(|s| s.x, |p| p.launch.x0),
    )
    .rates(|g| g.rates(|d| d.x));
    H = 34 => Declared::real(
        output(
            "h",
            real(None, "m"),
            "Altitude (h0 + x sin(theta) on the straight line)",
        ),
        |g| g.sample_or(|s| s.h, |p| p.launch.h0 + p.launch.x0 * p.launch.theta.sin()),
    )
    .rates(|g| g.rates(|d| d.h));
    MACH = 35 => Declared::real(
        output(
            "mach",
            Kind::Real {
                start: None,
                unit: None,
                display_unit: None,
                min: None,
                max: None,
            },
            "Mach number (of the airspeed in a wind)",
        ),
        |g| g.sample_or(|s| s.mach, |_| 0.0),
    )
    .rates(|g| g.rates(|d| d.mach));
    Q = 36 => Declared::real(
        output(
            "q",
            of_unit(None, SiUnit::RadPerS),
            "Pitch rate d(alpha)/dt + d(gamma)/dt (d(alpha)/dt on the straight line)",
        ),
        |g| g.sample_or(|s| s.q, |p| p.launch.q0),
    )
    .rates(|g| g.rates(|d| d.q));
    THRUST = 37 => Declared::real(
        output(
            "thrust",
            real(None, "N"),
            "Thrust (at a breakpoint, the left limit)",
        ),
        |g| g.sample_or(|s| s.thrust, |p| p.vehicle.thrust),
    )
    .rates(|g| g.rates(|d| d.thrust));
    MASS = 38 => Declared::real(
        output("mass", real(None, "kg"), "Mass"),
        |g| g.sample_or(|s| s.mass, |p| p.vehicle.m0),
    )
    .rates(|g| g.rates(|d| d.mass));
    GAMMA = 50 => Declared::real(
        output(
            "gamma",
            of_unit(None, SiUnit::Rad),
            "Flight-path angle above the horizontal: the path's angle theta(x)",
        ),
        |g| g.sample_or(|s| s.gamma, |p| p.launch.theta),
    )
    .rates(|g| g.rates(|d| d.gamma));
    KAPPA = 51 => Declared::real(
        output(
            "kappa",
            of_unit(None, SiUnit::RadPerM),
            "Curvature of the path at x, d(theta)/ds, positive turning upward (0 on the straight line)",
        ),
        |g| g.sample_or(|s| s.kappa, |_| 0.0),
    )
    .rates(|g| g.rates(|d| d.kappa));
    BETA_HOLD = 53 => Declared::real(
        output(
            "beta_hold",
            of_unit(None, SiUnit::Rad),
            "For masters that hold inputs over a step: the mean of the command beta over the next communication step (of size holdStep, or the last step's), from the solver's own look-ahead; hold this at the plant",
        ),
        RocketGuidance::beta_hold,
    )
    .rates(RocketGuidance::hold_rates);
    CANARD_LIMIT = 64 => Declared::real(shared::CANARD_LIMIT, |g| g.settings.canard_limit)
    .set_real(|g, v| g.settings.canard_limit = v);
    SERVO_FREQUENCY = 61 => Declared::real(shared::SERVO_FREQUENCY, |g| g.settings.servo[0])
    .set_real(|g, v| g.settings.servo[0] = v);
    SERVO_DAMPING = 62 => Declared::real(shared::SERVO_DAMPING, |g| g.settings.servo[1])
    .set_real(|g, v| g.settings.servo[1] = v);
    SERVO_RATE_LIMIT = 63 => Declared::real(shared::SERVO_RATE_LIMIT, |g| g.settings.servo[2])
    .set_real(|g, v| g.settings.servo[2] = v);
    HOLD_STEP = 19 => Declared::real(
        param(
            "holdStep",
            Kind::Real {
                start: Some(0.0),
                unit: Some("s"),
                display_unit: None,
                min: Some(0.0),
                max: None,
            },
            "The communication step beta_hold averages over, s (>= 0; 0: the size of the last communication step, and before the first one the default experiment's step)",
        ),
        |g| g.settings.hold_step,
    )
    .set_real(|g, v| g.settings.hold_step = v);
    DOWNRANGE = 52 => Declared::real(
        output(
            "downrange",
            real(None, "m"),
            "Horizontal distance from the start of the path",
        ),
        |g| g.sample_or(|s| s.downrange, |p| p.launch.x0 * p.launch.theta.cos()),
    )
    .rates(|g| g.rates(|d| d.downrange));
    ITERATIONS = 130 => Declared::integer(
        output(
            "iterations",
            Kind::Integer { start: None },
            "Fixed-point iterations of the last internal step",
        ),
        |g| g.run.as_ref().map_or(0, |r| r.solver.current().iterations as i32),
    );
    SATURATED = 150 => Declared::boolean(
        output(
            "saturated",
            Kind::Boolean { start: None },
            "Whether the law's command at this point is beyond canardLimit (beta and beta_hold are then clipped and the loop's integral held); false without a limit",
        ),
        |g| g.run.as_ref().is_some_and(|r| r.beyond_limit()),
    );
    STAGE = 131 => Declared::integer(
        output(
            "stage",
            Kind::Enumeration {
                declared_type: "Stage",
                start: None,
            },
            "Flight stage of the last internal step",
        ),
        |g| g.run.as_ref().map_or(1, |r| r.solver.current().stage as i32 + 1),
    );
}

/// A Real parameter of the loop (fixed, a unit, no display unit).
const fn loop_parameter(
    name: &'static str,
    start: f64,
    min: Option<f64>,
    unit: Option<&'static str>,
    description: &'static str,
) -> Variable {
    let kind = Kind::Real {
        start: Some(start),
        unit,
        display_unit: None,
        min,
        max: None,
    };
    param(name, kind, description)
}

const LINE_FEEDBACK_ITEMS: [(&str, i32, &str); 2] = {
    let mut out = [("", 0, ""); 2];
    let mut i = 0;
    while i < out.len() {
        let s = LineFeedbackMode::ALL[i];
        out[i] = (s.name(), s.number(), s.description());
        i += 1;
    }
    out
};

const STATE_SOURCE_ITEMS: [(&str, i32, &str); 2] = {
    let mut out = [("", 0, ""); 2];
    let mut i = 0;
    while i < out.len() {
        let s = StateSource::ALL[i];
        out[i] = (s.name(), s.number(), s.description());
        i += 1;
    }
    out
};

const PARAMETERS: [Variable; parameter_count(Scope::Guidance)] = parameters(Scope::Guidance);
const ALL: [Variable; PARAMETERS.len() + VARIABLES.len()] = concat(PARAMETERS, VARIABLES);

/// The unit's description.
pub static INFO: ModelInfo = ModelInfo {
    model_identifier: "RocketGuidance",
    description: "Command law of a canard rocket on a straight line (A. Codoban's method) or a curved path through the atmosphere: \
the canard deflection beta(t), incidence alpha(t) and speed V(t) through the powered stage, the thrust tail-off and the coast",
    version: env!("CARGO_PKG_VERSION"),
    log_categories: &[
        (
            "logStatusError",
            "Errors: refused calls, bad parameters or tables, failed steps",
        ),
        (
            "logStatusWarning",
            "Warnings: Mach outside the aerodynamic table, unknown log categories",
        ),
        (
            "logStatusDiscard",
            "Discarded steps: the solver stopped inside a step, with the time and the reason",
        ),
        (
            "logSolver",
            "Solver trace: alpha, beta, V, iterations and contraction estimate after each step",
        ),
    ],
    default_experiment: (0.0, 25.0, 0.001),
    units: &UNITS,
    enumerations: &[
        ATMOSPHERE_ENUM,
        Enumeration {
            name: "StateSource",
            items: &STATE_SOURCE_ITEMS,
        },
        Enumeration {
            name: "LineFeedback",
            items: &LINE_FEEDBACK_ITEMS,
        },
        Enumeration {
            name: "Stage",
            items: &[
                ("powered", 1, "Full thrust"),
                ("transition", 2, "Linear thrust tail-off"),
                ("coast", 3, "No thrust"),
            ],
        },
    ],
    variables: &ALL,
    about_html: ABOUT,
    max_output_derivative_order: 2,
    can_interpolate_inputs: false,
    intermediate_update: &[],
    dimensions: &rocket_fmu_common::AERO_DIMENSIONS,
    arrays: &rocket_fmu_common::AERO_ARRAYS,
    guid_cache: GuidCache::new(),
};

const ABOUT: &str = r#"<p>After A. Codoban, <i>Determination of necessary commands for the motion of a rocket on a given linear
trajectory in the atmosphere</i> (Polytechnic Institute of Bucharest). Each <code>fmi2DoStep</code> (FMI 3.0: <code>fmi3DoStep</code>) advances the
paper's solver (Runge-Kutta-Gill for x and V, second-order backward differences and a contracting fixed-point
iteration for alpha, beta from the moment equation) with internal steps no larger than <code>dt</code>, landing
exactly on the thrust breakpoints t_a - t_tr and t_a. The outputs at t = startTime are valid from
<code>fmi2ExitInitializationMode</code> (<code>fmi3ExitInitializationMode</code>) on.</p>
<h2>Conventions</h2>
<ul>
<li>SI units; angles in rad (display unit deg). Time counts from ignition at the experiment's start time.</li>
<li>x is the distance along the commanded path: the line tilted theta above the horizontal (h = h0 + x sin(theta)), or the
arc length of the path of <code>pathTable</code>, whose angle is gamma = theta(x) and curvature kappa = d(theta)/ds (positive turning up).</li>
<li>alpha: from the velocity to the body axis; beta: canard deflection; both nose-up positive. q is the pitch rate,
d(alpha)/dt + kappa V (d(alpha)/dt on the line); q0 and eps0 are the initial pitch rate and acceleration.</li>
<li>Wind: <code>windTable</code> (header <code>h,w_x,w_z</code>, the forecast over altitude) plus the inputs <code>w_x</code>,
<code>w_z</code> (a measured wind, held over each step): x, V and gamma stay the ground's, the aerodynamics see the air-relative
velocity, alpha is the incidence to the air and mach the airspeed's; the same solver (the law in a known wind). Empty and zero: still air,
the paper's law to the bit.</li>
<li>Servo: with <code>servoFrequency</code> f &gt; 0 and <code>servoDamping</code> zeta (RocketPlant's servo, omega = 2 pi f), beta is the command
whose response through that servo is the law's deflection, beta_law + (2 zeta/omega) beta_law' + beta_law''/omega^2 (the rates from the
output derivatives), and beta_hold that command's mean over the hold step (its impulse exact from beta_law and beta_law' at the step's ends).
With <code>servoRateLimit</code>, a warning once per episode where beta_law changes faster than the servo can (the command is not changed).</li>
<li>A curvature the rocket cannot fly makes alpha leave |alpha| &lt; 0.2 rad: a discard, as below.</li>
<li>Moments about the fixed body point F; xi (mass table) is the distance from F to the centre of mass, positive when F lies aft of it.</li>
<li>stateSource = measured: at the start of each step the solver's x and V are replaced by x_in and V_in; the alpha history is the solver's own.</li>
<li>lineFeedback = on: at the start of each step the loop reads deviation_in, gamma_in and x_in (RocketPlant's deviation, gamma, x) and
commands the normal acceleration u = -(k_p d + k_d d' + k_i integral of d), d' = V sin(gamma_in - theta(x_in)), with the poles of d'' = u at
(s^2 + 2 zeta omega s + omega^2)(s + a) (lineBandwidth omega, lineDamping zeta, lineIntegral a); u passes three lags at 10 omega and is flown
as the curvature u/V^2 on top of the path's through the curved-path law. kappa_loop is that share. A measurement that is not finite, or a
deviation that needs |alpha| &gt;= 0.2 rad, is a discard.</li>
<li>Output derivatives (maxOutputDerivativeOrder = 2) of every Real output: alpha's from the method's own backward differences, x' = V,
V' from the equation of motion, q' the pitch acceleration, V'', q'', beta' and beta'' by second-order backward differences of the solver's
points since the last thrust breakpoint; from those, analytically: h, downrange, gamma and kappa along the path (x' = V), mach (with the
sound speed's derivatives with altitude), thrust and mass from their laws (the left limit at a breakpoint), kappa_loop from the loop's filter;
beta_hold's are those of the mean of beta over the coming hold step H, (beta(t + H) - beta(t))/H and (beta'(t + H) - beta'(t))/H, from the
look-ahead.</li>
<li>beta_hold: the mean of beta over the next communication step (holdStep, or the last step's size), from the solver's own look-ahead,
plus what earlier holds owe (impulse and its first moment, paid back in two steps): connect it to the plant in a master that holds inputs.</li>
<li>A step the solver cannot finish (alpha leaving |alpha| &lt; 0.2 rad, no convergence) is discarded, with the time where the law failed
in the log. FMI 2.0: fmi2Discard; the unit stays at its last good internal point, which fmi2GetRealStatus(fmi2LastSuccessfulTime) reports.
FMI 3.0: fmi3Discard; the unit is back where the step started, every variable as before the call, and fmi3DoStep's lastSuccessfulTime is
that start (a smaller step may be tried from there).</li>
</ul>
<h2>Tables</h2>
<p><code>aeroTable</code> (header <code>mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq</code>) and <code>massTable</code> (header
<code>t,J,xi</code>) are paths, absolute or relative to the resources folder; the bundled <code>resources/aero.csv</code> and
<code>resources/mass.csv</code> describe a notional rocket, not the paper's (its figures are lost). <code>pathTable</code>
(header <code>s,theta</code>: arc length in m from the start of the path at altitude h0, the first row at s = 0, and the
path angle in rad; at least 4 rows) is empty for the straight line at theta; the bundled <code>resources/path.csv</code> is a
pitch-over from 25 to 15 deg over 8 km. The path is the cubic spline through the rows, straight beyond the last.</p>"#;
