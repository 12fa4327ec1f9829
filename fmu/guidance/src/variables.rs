//! The variable table of RocketGuidance: the one place the unit's interface is
//! written. `modelDescription.xml` is generated from it (`cargo xtask fmu`).

use fmi_unit::description::{
    Causality::*, Enumeration, GuidCache, Kind, ModelInfo, Variability::*, Variable,
};
use rocket_fmu_common::{
    ATMOSPHERE_ENUM, UNITS, concat, input, of_unit, output, param, parameter_count, parameters,
    real,
};
use rocket_guidance::params::{Scope, Unit};

/// Value references (unique per base type: Real, Integer, String); the
/// registry parameters' come from `rocket_fmu_common::vr`.
pub mod vr {
    #![allow(missing_docs)]
    pub use rocket_fmu_common::vr::*;
    // Real inputs
    pub const X_IN: u32 = 20;
    pub const V_IN: u32 = 21;
    pub const DEVIATION_IN: u32 = 22;
    pub const GAMMA_IN: u32 = 23;
    // Real parameters of the loop on the measured deviation
    pub const LINE_BANDWIDTH: u32 = 24;
    pub const LINE_DAMPING: u32 = 25;
    pub const LINE_INTEGRAL: u32 = 26;
    // Real parameter of the unit
    pub const HOLD_STEP: u32 = 19;
    // Real outputs
    pub const ALPHA: u32 = 30;
    pub const BETA: u32 = 31;
    pub const V: u32 = 32;
    pub const X: u32 = 33;
    pub const H: u32 = 34;
    pub const MACH: u32 = 35;
    pub const Q: u32 = 36;
    pub const THRUST: u32 = 37;
    pub const MASS: u32 = 38;
    pub const GAMMA: u32 = 50;
    pub const KAPPA: u32 = 51;
    pub const DOWNRANGE: u32 = 52;
    pub const BETA_HOLD: u32 = 53;
    pub const KAPPA_LOOP: u32 = 54;
    // Integer and Enumeration: 100 + n, unique across all types (as FMI 3.0
    // asks; the registry's atmosphere is 101).
    pub const STATE_SOURCE: u32 = 102;
    pub const LINE_FEEDBACK: u32 = 103;
    pub const ITERATIONS: u32 = 130;
    pub const STAGE: u32 = 131;
}

const OWN: [Variable; 26] = [
    Variable {
        name: "stateSource",
        vr: vr::STATE_SOURCE,
        description: "internal: the solver's own x and V; measured: x and V reset to x_in and V_in at the start of each step",
        causality: Parameter,
        variability: Fixed,
        kind: Kind::Enumeration {
            declared_type: "StateSource",
            start: Some(crate::StateSource::Internal.number()),
        },
    },
    input(
        "x_in",
        vr::X_IN,
        real(Some(0.0), "m"),
        "Measured distance along the path (RocketPlant's x, the arc length of the foot of the normal): the solver's x when stateSource = measured, and where the line feedback reads the path's angle when lineFeedback = on",
    ),
    input(
        "V_in",
        vr::V_IN,
        real(Some(900.0), "m/s"),
        "Measured speed, used only when stateSource = measured (> 0)",
    ),
    Variable {
        name: "lineFeedback",
        vr: vr::LINE_FEEDBACK,
        description: "off: the paper's feed-forward law; on: the loop on the measured deviation (deviation_in, gamma_in, x_in) commands a curvature on top of the path's",
        causality: Parameter,
        variability: Fixed,
        kind: Kind::Enumeration {
            declared_type: "LineFeedback",
            start: Some(crate::LineFeedbackMode::Off.number()),
        },
    },
    input(
        "deviation_in",
        vr::DEVIATION_IN,
        real(Some(0.0), "m"),
        "Measured normal deviation from the path (RocketPlant's deviation, positive to the left of the direction of flight), used only when lineFeedback = on",
    ),
    input(
        "gamma_in",
        vr::GAMMA_IN,
        of_unit(Some(0.0), Unit::Rad),
        "Measured flight-path angle (RocketPlant's gamma), used only when lineFeedback = on",
    ),
    loop_parameter(
        "lineBandwidth",
        vr::LINE_BANDWIDTH,
        2.0,
        Some("rad/s"),
        "The loop's natural frequency omega, rad/s (> 0); its command filter sits at 10 omega",
    ),
    loop_parameter(
        "lineDamping",
        vr::LINE_DAMPING,
        0.7,
        None,
        "The loop's damping ratio zeta (> 0)",
    ),
    loop_parameter(
        "lineIntegral",
        vr::LINE_INTEGRAL,
        2.0 / 3.0,
        Some("rad/s"),
        "The loop's integral pole a, rad/s (>= 0; 0: no integral action)",
    ),
    output(
        "kappa_loop",
        vr::KAPPA_LOOP,
        of_unit(None, Unit::RadPerM),
        "The loop's share of the curvature flown (kappa minus the path's), rad/m; 0 with lineFeedback = off",
    ),
    output(
        "alpha",
        vr::ALPHA,
        of_unit(None, Unit::Rad),
        "Incidence: angle from the velocity to the body axis, nose-up positive",
    ),
    output(
        "beta",
        vr::BETA,
        of_unit(None, Unit::Rad),
        "Canard deflection that keeps the rocket on the path: the command",
    ),
    output("V", vr::V, real(None, "m/s"), "Speed"),
    output(
        "x",
        vr::X,
        real(None, "m"),
        "Distance along the path (arc length from its start)",
    ),
    output(
        "h",
        vr::H,
        real(None, "m"),
        "Altitude (h0 + x sin(theta) on the straight line)",
    ),
    output(
        "mach",
        vr::MACH,
        Kind::Real {
            start: None,
            unit: None,
            display_unit: None,
        },
        "Mach number",
    ),
    output(
        "q",
        vr::Q,
        of_unit(None, Unit::RadPerS),
        "Pitch rate d(alpha)/dt + d(gamma)/dt (d(alpha)/dt on the straight line)",
    ),
    output(
        "thrust",
        vr::THRUST,
        real(None, "N"),
        "Thrust (at a breakpoint, the left limit)",
    ),
    output("mass", vr::MASS, real(None, "kg"), "Mass"),
    output(
        "gamma",
        vr::GAMMA,
        of_unit(None, Unit::Rad),
        "Flight-path angle above the horizontal: the path's angle theta(x)",
    ),
    output(
        "kappa",
        vr::KAPPA,
        of_unit(None, Unit::RadPerM),
        "Curvature of the path at x, d(theta)/ds, positive turning upward (0 on the straight line)",
    ),
    output(
        "beta_hold",
        vr::BETA_HOLD,
        of_unit(None, Unit::Rad),
        "For masters that hold inputs over a step: the mean of the command beta over the next communication step (of size holdStep, or the last step's), from the solver's own look-ahead; hold this at the plant",
    ),
    Variable {
        name: "holdStep",
        vr: vr::HOLD_STEP,
        description: "The communication step beta_hold averages over, s (>= 0; 0: the size of the last communication step, and before the first one the default experiment's step)",
        causality: Parameter,
        variability: Fixed,
        kind: Kind::Real {
            start: Some(0.0),
            unit: Some("s"),
            display_unit: None,
        },
    },
    output(
        "downrange",
        vr::DOWNRANGE,
        real(None, "m"),
        "Horizontal distance from the start of the path",
    ),
    output(
        "iterations",
        vr::ITERATIONS,
        Kind::Integer { start: None },
        "Fixed-point iterations of the last internal step",
    ),
    output(
        "stage",
        vr::STAGE,
        Kind::Enumeration {
            declared_type: "Stage",
            start: None,
        },
        "Flight stage of the last internal step",
    ),
];

/// A Real parameter of the loop (fixed, a unit, no display unit).
const fn loop_parameter(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: Option<&'static str>,
    description: &'static str,
) -> Variable {
    let kind = Kind::Real {
        start: Some(start),
        unit,
        display_unit: None,
    };
    param(name, vr, kind, description)
}

const LINE_FEEDBACK_ITEMS: [(&str, i32, &str); 2] = {
    let mut out = [("", 0, ""); 2];
    let mut i = 0;
    while i < out.len() {
        let s = crate::LineFeedbackMode::ALL[i];
        out[i] = (s.name(), s.number(), s.description());
        i += 1;
    }
    out
};

const STATE_SOURCE_ITEMS: [(&str, i32, &str); 2] = {
    let mut out = [("", 0, ""); 2];
    let mut i = 0;
    while i < out.len() {
        let s = crate::StateSource::ALL[i];
        out[i] = (s.name(), s.number(), s.description());
        i += 1;
    }
    out
};

const PARAMETERS: [Variable; parameter_count(Scope::Guidance)] = parameters(Scope::Guidance);
const VARIABLES: [Variable; PARAMETERS.len() + OWN.len()] = concat(PARAMETERS, OWN);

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
    variables: &VARIABLES,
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
