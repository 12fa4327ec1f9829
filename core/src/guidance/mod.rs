//! The paper's solver: Runge-Kutta-Gill for (x, V), backward differences and a
//! contracting fixed-point iteration for α, and β from the moment equation.
//!
//! One internal step from `t_{i−1}` to `t_i` (all in the law of the step's stage):
//!
//! 1. **Predict α at the Runge-Kutta stage times** `t_{i−1} + Δt/2` and `t_i` from
//!    the α history: the quadratic through `α_{i−1}, α_{i−2}, α_{i−3}`
//!    extrapolated (at steps 1 and 2 the polynomial through α0, q0, ε0 and the
//!    values known so far).
//! 2. **Advance (x, V)** by one Runge-Kutta-Gill step of `ẋ = V`,
//!    `V̇ = (T cos α − D)/m − g sin θ` (13.a, 13.b). Gill's variant is the
//!    paper's; it has the stage times and the order of the classical RK4 and
//!    differs only in the weights (chosen by Gill to curb round-off with little
//!    storage), so either gives the same 4th order here. The first stage
//!    reuses the previous step's end conditions; the three inner stages look
//!    up only what V̇ needs, with the density from the step's start by a series
//!    ([`FlightModel::v_dot_at`], [`crate::atmosphere::Atmosphere::near`]).
//! 3. **Solve for α_i**: with `α̇_i = b1 α_i + b2`, `α̈_i = c1 α_i + c2` (14, 16,
//!    `differences`) eq. (12) becomes the fixed point `α = f(α)` (17)-(19),
//!    iterated from `α_{i−1}` (23) until the bound (22) is below the tolerance
//!    ([`law::solve`]; λ from the slope of f after the first iterate, from the
//!    ratio of changes after that). sin α and cos α come from the state,
//!    carried by the angle addition (`sincos`, [`REANCHOR_STEPS`]).
//! 4. Optionally (**corrector**), redo 2 and 3 once with α at the stage times
//!    interpolated through the new α_i instead of extrapolated.
//! 5. **β_i** from (10) with α̇_i, α̈_i from (14) ([`law::beta`]).
//!
//! The α-equation's dynamics, which the output shows and the docs of the crate
//! describe: solved for α̈, (12) is a lightly damped oscillator (natural
//! frequency `ω² ≈ (C_L^α C_m^β/C_L^β − C_m^α + T* C_m^β/C_L^β)/J*`, damping
//! `2ζω ≈ −(l/2V) C_m^q / J*`), excited at t = 0 when q0 is not the
//! quasi-steady rate, and at the breakpoints. The backward differences damp it
//! at coarse steps. As C_L^β → 0, ω → ∞: α and V stay well defined (the limit is
//! the force balance `T* sin α + α C_L^α = G*`), but β, which then carries
//! `J* α̈ / C_m^β`, shows impulses at those instants whose discrete height grows
//! like 1/Δt.
//!
//! Everything here is pure computation on in-memory data: no I/O, no global
//! state. [`Guidance`] is cheap to clone (the model is shared through an `Arc`,
//! the solver state is a few hundred bytes of plain data), `Send` and `Sync`,
//! and can be stepped to any time ([`Guidance::step_to`]) or run to the end
//! ([`Guidance::run`]); for the same grid both give identical numbers.

pub(crate) mod differences;
pub mod halving;
pub mod hold;
pub mod law;
pub mod naive;
pub mod rates;
pub mod saved;
pub(crate) mod sincos;
pub mod steer;

use crate::error::GuidanceError;
use crate::grid;
// Defined with the registry (`crate::params`).
use crate::model::{Conditions, FlightModel, Hints};
pub use crate::params::SolverOptions;
use crate::vehicle::Stage;
use differences::{
    Datum, confluent_weights, first_derivative_3, interpolate_3, second_derivative_4,
};
use law::{Differences, FixedPoint, IterationOptions};
pub use saved::SavedState;
use serde::{Deserialize, Serialize};
use sincos::SinCos;
use std::sync::Arc;
use steer::{LineFeedback, Measurement, Steering};

/// The solution at one point of the grid (SI units, radians).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Distance along the path, m.
    pub x: f64,
    /// Altitude, m.
    pub h: f64,
    /// Speed, m/s.
    pub v: f64,
    /// Mach number.
    pub mach: f64,
    /// Incidence α, rad.
    pub alpha: f64,
    /// Canard deflection β (the command), rad.
    pub beta: f64,
    /// Pitch rate q = α̇ + κV (α̇ on the line), rad/s.
    pub q: f64,
    /// Pitch acceleration ε = α̈ + γ̈ (α̈ on the line), rad/s².
    pub eps: f64,
    /// Thrust, N.
    pub thrust: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Air density, kg/m³.
    pub rho: f64,
    /// Speed of sound, m/s.
    pub a: f64,
    /// Fixed-point iterations of this point's α.
    pub iterations: u32,
    /// Estimated contraction constant λ of this point's iteration.
    pub lambda: f64,
    /// Stage of the step that ended here (left limit at a breakpoint).
    pub stage: Stage,
    /// Flight-path angle γ = θ(x), rad.
    pub gamma: f64,
    /// Curvature of the path κ = dθ/ds at x, rad/m (positive turning up).
    pub kappa: f64,
    /// Horizontal distance from the start of the path, m.
    pub downrange: f64,
}

impl Sample {
    /// The quantities of a run's table, in order: the command line's CSV
    /// header and the Python package's arrays (SI units, radians; `V` is
    /// [`Sample::v`]).
    pub const COLUMNS: [&'static str; 16] = [
        "t",
        "x",
        "h",
        "V",
        "mach",
        "alpha",
        "beta",
        "q",
        "thrust",
        "mass",
        "rho",
        "a",
        "iterations",
        "gamma",
        "kappa",
        "downrange",
    ];

    /// The sample's values in the order of [`Sample::COLUMNS`] (`iterations`
    /// as a float, which holds it exactly).
    pub fn values(&self) -> [f64; 16] {
        [
            self.t,
            self.x,
            self.h,
            self.v,
            self.mach,
            self.alpha,
            self.beta,
            self.q,
            self.thrust,
            self.mass,
            self.rho,
            self.a,
            f64::from(self.iterations),
            self.gamma,
            self.kappa,
            self.downrange,
        ]
    }
}

/// Counters over a run: work done and warnings.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Diagnostics {
    /// Internal steps taken.
    pub steps: u64,
    /// Fixed-point iterations, all steps (with the corrector, both passes).
    pub iterations: u64,
    /// Most iterations in one step.
    pub max_iterations: u32,
    /// Largest estimated contraction constant λ.
    pub max_lambda: f64,
    /// Points whose Mach number was below the aerodynamic table (end row held).
    pub mach_below: u64,
    /// Points whose Mach number was above the aerodynamic table (end row held).
    pub mach_above: u64,
    /// Time and Mach number of the first point outside the table.
    pub first_mach_clamp: Option<(f64, f64)>,
}

impl Diagnostics {
    fn record(&mut self, k: &Conditions, iterations: u32, lambda: f64) {
        self.iterations += iterations as u64;
        self.max_iterations = self.max_iterations.max(iterations);
        self.max_lambda = self.max_lambda.max(lambda);
        if let Some(c) = k.clamp {
            match c {
                crate::spline::Clamp::Below => self.mach_below += 1,
                _ => self.mach_above += 1,
            }
            self.first_mach_clamp.get_or_insert((k.t, k.mach));
        }
    }

    /// Human-readable warnings (empty when there is nothing to say).
    pub fn warnings(&self, model: &FlightModel) -> Vec<String> {
        let mut w = Vec::new();
        if self.mach_below + self.mach_above > 0 {
            let (lo, hi) = model.aero.mach_range();
            let (t, m) = self.first_mach_clamp.unwrap_or((f64::NAN, f64::NAN));
            w.push(format!(
                "Mach left the aerodynamic table [{lo}, {hi}] at {} points ({} below, {} above; first at t = {t} s, M = {m:.4}): the end rows were held, not extrapolated",
                self.mach_below + self.mach_above,
                self.mach_below,
                self.mach_above
            ));
        }
        w
    }
}

/// The solver's state: plain data, so a clone is a copy. Saved and
/// restored as a [`SavedState`], its wire format.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct State {
    /// Time of the last point, s.
    pub(crate) t: f64,
    /// Distance along the line, m.
    pub(crate) x: f64,
    /// Speed, m/s.
    pub(crate) v: f64,
    /// Times of the last three points, newest first.
    pub(crate) hist_t: [f64; 3],
    /// α at those points, newest first.
    pub(crate) hist_alpha: [f64; 3],
    /// sin α and cos α at the last point: carried from step to step by the
    /// angle addition ([`sincos`]), from libm every [`REANCHOR_STEPS`] steps.
    pub(crate) sin_cos: [f64; 2],
    /// Number of α values computed so far (1 after initialisation).
    pub(crate) count: u64,
    /// Start time t0, s.
    pub(crate) t0: f64,
    /// α̇ and α̈ at t0: `q0 − κ V0` and `ε0 − γ̈(t0)` (q0 and ε0 on the line),
    /// the startup data of the differences.
    pub(crate) rates0: [f64; 2],
    /// The last point.
    pub(crate) sample: Sample,
    /// Counters.
    pub(crate) diagnostics: Diagnostics,
    /// The loop on the measured deviation ([`steer`]; off until
    /// [`Guidance::steer`] is first called).
    pub(crate) steer: Steering,
    /// What the output derivatives need ([`rates`]).
    pub(crate) history: rates::History,
}

/// Every this many steps the sine and cosine of α are taken from libm
/// instead of carried by the angle addition, which bounds the drift of the
/// carried values (measured: about a quarter ulp per step, 17.5 ulp at most
/// over the example) to rounding level. Part of the method's arithmetic: a
/// state restored anywhere continues bit for bit.
pub const REANCHOR_STEPS: u64 = 64;

/// What the command β delivers over an interval `[t0, t0 + duration]`: its
/// integral and its first moment about the end. A zero-order hold of the
/// value `integral / duration` (the mean) gives the rocket the same impulse
/// `∫ β dt` as the command; the moment is what the hold's timing within the
/// interval changes (RocketGuidance's `beta_hold` pays both back over the
/// next steps). From the solver's points with β linear between them
/// (**approximation**: the trapezoid rule, error `duration Δt² max|β̈| / 12`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Impulse {
    /// Length of the interval, s.
    pub duration: f64,
    /// `∫ β dt`, rad·s.
    pub integral: f64,
    /// `∫ (t0 + duration − t) β dt`, rad·s².
    pub moment: f64,
}

impl Impulse {
    /// The mean of β over the interval (β itself when it has no length).
    pub fn mean(&self, beta: f64) -> f64 {
        if self.duration > 0.0 {
            self.integral / self.duration
        } else {
            beta
        }
    }
}

/// Accumulates an [`Impulse`] from the points of a run.
#[derive(Debug, Clone, Copy)]
pub struct ImpulseMeter {
    t0: f64,
    t: f64,
    beta: f64,
    integral: f64,
    /// `∫ (t − t0) β dt`.
    weighted: f64,
}

impl ImpulseMeter {
    /// Starts at the point (t0, β0).
    pub fn new(t0: f64, beta0: f64) -> Self {
        ImpulseMeter {
            t0,
            t: t0,
            beta: beta0,
            integral: 0.0,
            weighted: 0.0,
        }
    }

    /// The next point; β linear from the last one (exact integrals of the
    /// linear pieces).
    pub fn add(&mut self, t: f64, beta: f64) {
        let (a, b) = (self.t - self.t0, t - self.t0);
        let w = t - self.t;
        self.integral += 0.5 * w * (self.beta + beta);
        self.weighted += w / 6.0 * (a * (2.0 * self.beta + beta) + b * (self.beta + 2.0 * beta));
        (self.t, self.beta) = (t, beta);
    }

    /// The impulse from t0 to the last point.
    pub fn finish(&self) -> Impulse {
        let duration = self.t - self.t0;
        Impulse {
            duration,
            integral: self.integral,
            moment: duration * self.integral - self.weighted,
        }
    }
}

/// The solver: a shared model and its own state.
#[derive(Debug, Clone)]
pub struct Guidance {
    model: Arc<FlightModel>,
    options: SolverOptions,
    state: State,
    /// The conditions at the last point (a cache: the next step's first
    /// Runge-Kutta stage starts there; checked against (t, x, V, stage) before use).
    last: Option<Conditions>,
    /// Table-interval hints of the last look-ups (change no value).
    hints: Hints,
}

/// A run's points, counters, and the error that stopped it, if any.
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// The points, the initial one first.
    pub samples: Vec<Sample>,
    /// Counters.
    pub diagnostics: Diagnostics,
    /// Why the run stopped early (the samples end at the last good point).
    pub error: Option<GuidanceError>,
}

impl Trajectory {
    /// The trajectory if the run reached its end, the error otherwise.
    pub fn into_result(self) -> Result<Trajectory, GuidanceError> {
        match self.error {
            Some(e) => Err(e),
            None => Ok(self),
        }
    }
}

/// One Runge-Kutta-Gill step of (x, V) over `[t, t+h]`, with α given at the
/// stage times t (with its sine and cosine), t+h/2 and t+h. Returns (x, V) at
/// t+h. `start`, when given for (t, x, V) in `stage`, are the conditions there
/// already evaluated (the end of the previous step): they are used instead of
/// evaluating them again.
pub(crate) fn rk_gill_step(
    model: &FlightModel,
    stage: Stage,
    (t, x, v): (f64, f64, f64),
    h: f64,
    (sc0, a_mid, a1): (SinCos, f64, f64),
    start: Option<&Conditions>,
    hints: &mut Hints,
) -> Result<(f64, f64), GuidanceError> {
    // α at the stages with its cosine: at t from `sc0`, at the other stages by
    // the angle-addition theorem from it (see [`sincos`]).
    let (a0, a_mid, a1) = (
        (sc0.angle, sc0.cos),
        (a_mid, sc0.at(a_mid).cos),
        (a1, sc0.at(a1).cos),
    );
    // The conditions at the start, the previous step's end when given for this
    // very point, else evaluated here (the same values: a function of
    // (t, x, V, stage) alone, so a restored solver continues bit for bit):
    // the first stage, and the atmosphere's reference for the others.
    let evaluated;
    let start = start.filter(|k| k.t == t && k.x == x && k.v == v && k.stage == stage);
    #[cfg(test)]
    crate::cold::shortcuts::count(&crate::cold::shortcuts::REUSE, start.is_some());
    let start = match start {
        Some(k) => k,
        None => {
            evaluated = model.conditions_hinted(t, x, v, stage, hints)?;
            &evaluated
        }
    };
    let reference = Some((start.h, start.rho));
    // The inner stages need V̇ only: its look-ups alone (see [`FlightModel::v_dot_at`]).
    let mut rate = |tt: f64,
                    xx: f64,
                    vv: f64,
                    (alpha, cos): (f64, f64)|
     -> Result<(f64, f64), GuidanceError> {
        Ok((
            h * vv,
            h * model.v_dot_at(tt, xx, vv, stage, alpha, cos, reference, hints)?,
        ))
    };
    let r = std::f64::consts::FRAC_1_SQRT_2;
    let (k1x, k1v) = (h * v, h * model.v_dot_cos(start, a0.0, a0.1));
    let (k2x, k2v) = rate(t + 0.5 * h, x + 0.5 * k1x, v + 0.5 * k1v, a_mid)?;
    let (k3x, k3v) = rate(
        t + 0.5 * h,
        x + (r - 0.5) * k1x + (1.0 - r) * k2x,
        v + (r - 0.5) * k1v + (1.0 - r) * k2v,
        a_mid,
    )?;
    let (k4x, k4v) = rate(
        t + h,
        x - r * k2x + (1.0 + r) * k3x,
        v - r * k2v + (1.0 + r) * k3v,
        a1,
    )?;
    let (w2, w3) = (
        2.0 - std::f64::consts::SQRT_2,
        2.0 + std::f64::consts::SQRT_2,
    );
    Ok((
        x + (k1x + w2 * k2x + w3 * k3x + k4x) / 6.0,
        v + (k1v + w2 * k2v + w3 * k3v + k4v) / 6.0,
    ))
}

/// The first two time derivatives of `f(x(t))` from `[f', f'']` (in x) and
/// `[ẋ, ẍ]`: `[f' ẋ, f'' ẋ² + f' ẍ]`.
#[inline]
fn chain_rates([f1, f2]: [f64; 2], [x1, x2]: [f64; 2]) -> [f64; 2] {
    [f1 * x1, f2 * x1 * x1 + f1 * x2]
}

/// The first two time derivatives of `f/g` from `[f, ḟ, f̈]` and
/// `[g, ġ, g̈]`: `ḟ/g − f ġ/g²` and `f̈/g − 2ḟġ/g² − f g̈/g² + 2f ġ²/g³`.
#[inline]
fn quotient_rates([f, f1, f2]: [f64; 3], [g, g1, g2]: [f64; 3]) -> [f64; 2] {
    [
        f1 / g - f * g1 / (g * g),
        f2 / g - 2.0 * f1 * g1 / (g * g) - f * g2 / (g * g) + 2.0 * f * g1 * g1 / (g * g * g),
    ]
}

/// The path's share of the body's pitch rate and acceleration at a point,
/// `(γ̇, γ̈) = (κ V, κ' V² + κ V̇)`, with V̇ at incidence `alpha`; `None`
/// where the path is straight (κ = κ' = 0: the line, and a curve beyond its
/// last row), so that the straight line's arithmetic is the paper's to the bit.
///
/// **Approximation** (in the step): V̇ at the new point depends on α_i, not
/// yet known when the map is built; it is taken at the predicted α (the
/// extrapolation the Runge-Kutta stages use, error O(Δt³)), which puts an
/// error `κ ∂V̇/∂α · O(Δt³)` into γ̈, far below the O(Δt²) of the differences.
#[inline]
pub(crate) fn path_rates(model: &FlightModel, k: &Conditions, alpha: f64) -> Option<(f64, f64)> {
    let p = &k.path;
    if p.kappa == 0.0 && p.dkappa == 0.0 {
        return None;
    }
    let v_dot = model.v_dot(k, alpha);
    Some((p.kappa * k.v, p.dkappa * (k.v * k.v) + p.kappa * v_dot))
}

/// The law's conditions on the steered trajectory ([`steer`]): the flight
/// path angle `θ(x) + δγ` (gravity's share of G*_κ and of V̇), the
/// curvature `κ + u_f / V²`. The path's κ' is kept: the loop's share of γ̈
/// is added by [`steered_rates`].
#[inline]
pub(crate) fn steered(model: &FlightModel, k: &Conditions, uf: f64, dgamma: f64) -> Conditions {
    let mut s = *k;
    let v2 = k.v * k.v;
    s.path.gamma = k.path.gamma + dgamma;
    (s.path.sin, s.path.cos) = s.path.gamma.sin_cos();
    s.path.kappa = k.path.kappa + uf / v2;
    s.g_star = (s.veh.mass * model.g * s.path.cos + s.veh.mass * s.path.kappa * v2) / s.qd;
    s
}

/// `(γ̇, γ̈)` on the steered trajectory: `γ̇ = κV + u_f/V` (= the steered
/// κ times V), `γ̈ = κ'V² + κV̇ + u̇_f/V − u_f V̇/V²`, written with the
/// steered κ as `κ'V² + κ_s V̇ + u̇_f/V − 2 u_f V̇/V²` (V̇ at `alpha`, as in
/// [`path_rates`]). Without steering, [`path_rates`].
#[inline]
pub(crate) fn steered_rates(
    model: &FlightModel,
    k: &Conditions,
    alpha: f64,
    accel: Option<(f64, f64)>,
) -> Option<(f64, f64)> {
    let Some((uf, ufd)) = accel else {
        return path_rates(model, k, alpha);
    };
    let (v, p) = (k.v, &k.path);
    let v_dot = model.v_dot(k, alpha);
    Some((
        p.kappa * v,
        p.dkappa * (v * v) + p.kappa * v_dot + ufd / v - 2.0 * uf * v_dot / (v * v),
    ))
}

/// The differences of the body's pitch rate and acceleration, `q = α̇ + γ̇`,
/// `ε = α̈ + γ̈`, from those of α (14): the same weights b1, c1, the path's
/// rates added to b2, c2. Eq. (12') with these is (12) term for term.
#[inline]
pub(crate) fn body(diff: &Differences, rates: Option<(f64, f64)>) -> Differences {
    match rates {
        None => *diff,
        Some((gd, gdd)) => Differences {
            b2: diff.b2 + gd,
            c2: diff.c2 + gdd,
            ..*diff
        },
    }
}

/// The initial incidence α0 (24)-(27) and the conditions at t0.
pub(crate) fn initial_point(
    model: &FlightModel,
    t0: f64,
    opts: &IterationOptions,
) -> Result<(Conditions, law::Solution, f64), GuidanceError> {
    let l = &model.launch;
    let stage = model.vehicle.stage_at(t0);
    let k = model.conditions(t0, l.x0, l.v0, stage)?;
    // q0 and ε0 are the body's pitch rate and acceleration: the body form
    // of the differences at t0 (α̇ = q0 − κV on a curve).
    let fp = FixedPoint::new(&k, &Differences::initial(l.q0, l.eps0));
    // Starting from 0, the first iterate is (27): (E0 − F0)/(D0 + A0 − B0).
    let sol = law::solve(&fp, 0.0, t0, opts)?;
    let beta = law::beta(&k, sol.alpha, l.q0, l.eps0)?;
    Ok((k, sol, beta))
}

pub(crate) fn sample(
    k: &Conditions,
    alpha: f64,
    beta: f64,
    q: f64,
    eps: f64,
    it: u32,
    lambda: f64,
) -> Sample {
    Sample {
        t: k.t,
        x: k.x,
        h: k.h,
        v: k.v,
        mach: k.mach,
        alpha,
        beta,
        q,
        eps,
        thrust: k.veh.thrust,
        mass: k.veh.mass,
        rho: k.rho,
        a: k.a,
        iterations: it,
        lambda,
        stage: k.stage,
        gamma: k.path.gamma,
        kappa: k.path.kappa,
        downrange: k.downrange,
    }
}

impl Guidance {
    /// Sets up the solver at t = 0: validates the options and computes α0 by
    /// the fixed point (24)-(27) and β0 by (10).
    pub fn new(model: Arc<FlightModel>, options: SolverOptions) -> Result<Self, GuidanceError> {
        options.validate()?;
        let t0 = 0.0;
        let (k, sol, beta) = initial_point(&model, t0, &options.iteration)?;
        let l = model.launch;
        // α̇(t0), α̈(t0) from the body's q0, ε0.
        let rates0 = match path_rates(&model, &k, sol.alpha) {
            None => [l.q0, l.eps0],
            Some((gd, gdd)) => [l.q0 - gd, l.eps0 - gdd],
        };
        let history = rates::History::start((t0, beta, model.v_dot(&k, sol.alpha), l.eps0), rates0);
        let mut diagnostics = Diagnostics::default();
        diagnostics.record(&k, sol.iterations, sol.lambda);
        let s = sample(
            &k,
            sol.alpha,
            beta,
            l.q0,
            l.eps0,
            sol.iterations,
            sol.lambda,
        );
        Ok(Guidance {
            state: State {
                t: t0,
                x: l.x0,
                v: l.v0,
                hist_t: [t0; 3],
                hist_alpha: [sol.alpha; 3],
                sin_cos: {
                    let (s, c) = sol.alpha.sin_cos();
                    [s, c]
                },
                count: 1,
                t0,
                rates0,
                sample: s,
                diagnostics,
                steer: Steering::default(),
                history,
            },
            model,
            options,
            last: Some(k),
            hints: Hints::default(),
        })
    }

    /// The model.
    pub fn model(&self) -> &Arc<FlightModel> {
        &self.model
    }

    /// The options.
    pub fn options(&self) -> &SolverOptions {
        &self.options
    }

    /// The last point computed.
    pub fn current(&self) -> &Sample {
        &self.state.sample
    }

    /// The solver's counters (steps, halvings, iterations, clamps).
    pub fn diagnostics(&self) -> &Diagnostics {
        &self.state.diagnostics
    }

    /// Replaces the position and speed (measured-state mode): the next step
    /// starts from (x, V) instead of the solver's own values; the α history is
    /// kept. Refused unless both are finite and V > 0.
    pub fn set_position_speed(&mut self, x: f64, v: f64) -> Result<(), GuidanceError> {
        use crate::error::require;
        require("x_in", x, true, "a measured distance in m")?;
        require("V_in", v, v > 0.0, "a measured speed > 0 m/s")?;
        self.state.x = x;
        self.state.v = v;
        Ok(())
    }

    /// Closes the loop on the measured deviation at the current point
    /// ([`steer`]): the command `u = −(k_p d + k_d ḋ + k_i ∫d)` with
    /// `ḋ = V sin(γ_m − θ(x_m))` (V the solver's), held until the next call;
    /// then `∫d += d · dt` (dt the coming communication step). Returns u,
    /// m/s². Refused, changing nothing, unless the measurement is finite and
    /// the design valid.
    pub fn steer(
        &mut self,
        design: &LineFeedback,
        m: Measurement,
        dt: f64,
    ) -> Result<f64, GuidanceError> {
        use crate::error::require;
        design.validate()?;
        m.check()?;
        require("dt", dt, dt >= 0.0, "a communication step >= 0 s")?;
        let g = design.gains();
        let theta = self.model.path.point(m.x).gamma;
        let d_dot = self.state.v * (m.gamma - theta).sin();
        // The solver's flight-path angle is the measured one from here on:
        // δγ relative to the path's angle at the solver's own x.
        let dgamma = m.gamma - self.model.path.point(self.state.x).gamma;
        let s = &mut self.state.steer;
        let u = -(g.kp * m.deviation + g.kd * d_dot + g.ki * s.integral);
        s.on = true;
        s.rate = design.filter_rate();
        s.command = u;
        s.dgamma = dgamma;
        s.integral += m.deviation * dt;
        Ok(u)
    }

    /// The first and second time derivatives of the outputs at the current
    /// point. x, V, α, q and β from the solver's own points ([`rates`]); the
    /// others analytically from those, with `ẋ = V` along the path
    /// (γ = θ(x), κ = θ'(x)):
    ///
    /// * `γ̇ = κV`, `γ̈ = κ'V² + κV̇`; `κ̇ = κ'V`, `κ̈ = κ''V² + κ'V̇`
    ///   (κ' = dκ/ds, κ'' = d²κ/ds² of the path's spline), plus, with the
    ///   loop on, its share: γ and κ are then the flown ones, `θ(x) + δγ`
    ///   and `κ + k` (`k = u_f/V²`, `δγ̇ = kV`), so γ̇ gains `kV`, γ̈
    ///   `k̇V + kV̇`, κ̇ and κ̈ the loop's k̇, k̈;
    /// * `ḣ = V sin γ`, `ḧ = V̇ sin γ + V γ̇ cos γ`; the downrange distance
    ///   the same with cos γ and −sin γ;
    /// * Mach `M = V/A`, `A(t) = a(h(t))`: `Ṁ = V̇/A − V Ȧ/A²`,
    ///   `M̈ = V̈/A − 2V̇Ȧ/A² − V Ä/A² + 2V Ȧ²/A³`, `Ȧ = a' ḣ`,
    ///   `Ä = a'' ḣ² + a' ḧ` ([`crate::atmosphere::Atmosphere::sound_speed_rates`]);
    ///   V̈ is the differences' (second order);
    /// * thrust and mass from their laws ([`crate::vehicle::Vehicle::mass_thrust_rates`]),
    ///   the stage's: at a breakpoint the left limit's, as the values are;
    /// * the loop's curvature `k = u_f/V²` from the filter's lags
    ///   (`u̇_f = ω_f (y₂ − y₃)`, `ü_f = ω_f² (y₁ − 2y₂ + y₃)`):
    ///   `k̇ = u̇_f/V² − 2u_f V̇/V³`,
    ///   `k̈ = ü_f/V² − 4u̇_f V̇/V³ − 2u_f V̈/V³ + 6u_f V̇²/V⁴`.
    ///
    /// **Approximation** (named): x advances at V, also on the steered
    /// trajectory (see [`steer`]), so γ's and κ's rates are the path's at
    /// the solver's x.
    pub fn output_rates(&self) -> rates::OutputRates {
        let mut r = self.state.history.rates(self.state.v);
        let s = &self.state.sample;
        let m = &*self.model;
        let (v, [v1, v2]) = (s.v, r.v);
        let st = &self.state.steer;
        if st.on {
            let (y, w, vs) = (st.filter, st.rate, self.state.v);
            let (u, u1, u2) = (y[2], w * (y[1] - y[2]), w * w * (y[0] - 2.0 * y[1] + y[2]));
            let (vv, vvv) = (vs * vs, vs * vs * vs);
            r.kappa_loop = [
                u1 / vv - 2.0 * u * v1 / vvv,
                u2 / vv - 4.0 * u1 * v1 / vvv - 2.0 * u * v2 / vvv + 6.0 * u * v1 * v1 / (vv * vv),
            ];
        }
        let p = m.path.point(s.x);
        let (k, k1, k2) = (p.kappa, p.dkappa, m.path.dkappa_rate(s.x));
        // γ and κ are the trajectory's flown: the path's plus the loop's
        // (δγ̇ = u_f/V = k_loop V).
        let kl = self.feedback_curvature();
        r.gamma = [
            (k + kl) * v,
            k1 * v * v + k * v1 + r.kappa_loop[0] * v + kl * v1,
        ];
        r.kappa = [
            k1 * v + r.kappa_loop[0],
            k2 * v * v + k1 * v1 + r.kappa_loop[1],
        ];
        // h and the downrange distance are the path's at x.
        let (sin, cos, g1) = (p.sin, p.cos, k * v);
        r.h = [v * sin, v1 * sin + v * g1 * cos];
        r.downrange = [v * cos, v1 * cos - v * g1 * sin];
        let [a, a_h, a_hh] = m
            .atmosphere
            .sound_speed_rates(s.h)
            .unwrap_or([s.a, 0.0, 0.0]);
        let [a1, a2] = chain_rates([a_h, a_hh], r.h);
        r.mach = quotient_rates([v, v1, v2], [a, a1, a2]);
        (r.mass, r.thrust) = m.vehicle.mass_thrust_rates(s.stage);
        r
    }

    /// The loop's share of the curvature flown at the current point,
    /// `u_f / V²` (rad/m; 0 before the loop is closed).
    pub fn feedback_curvature(&self) -> f64 {
        let s = &self.state;
        s.steer.filter[2] / (s.v * s.v)
    }

    /// Advances to `target` (s) with steps no larger than Δt that land on the
    /// breakpoints and on `target`, calling `on_sample` with each new point.
    /// On error the solver stays at its last good point.
    pub fn step_to(
        &mut self,
        target: f64,
        mut on_sample: impl FnMut(&Sample),
    ) -> Result<(), GuidanceError> {
        let from = self.state.t;
        if !target.is_finite() {
            return Err(GuidanceError::BadStep {
                from,
                to: target,
                why: "the target time is not finite",
            });
        }
        if target < from - grid::TIME_SLACK {
            return Err(GuidanceError::BadStep {
                from,
                to: target,
                why: "the target lies in the past",
            });
        }
        while let Some(stretch) = grid::next_stretch(
            &self.model.vehicle,
            self.state.t,
            target,
            self.options.dt,
            self.options.refinement,
        ) {
            for k in 1..=stretch.steps {
                self.step(stretch.time(k), stretch.stage)?;
                on_sample(&self.state.sample);
            }
        }
        Ok(())
    }

    /// Looks `h` seconds ahead without moving: the command's [`Impulse`]
    /// over `[t, t + h]` and the solver at its end (a clone stepped there,
    /// the same numbers as stepping this one).
    pub fn look_ahead(&self, h: f64) -> Result<(Impulse, Guidance), GuidanceError> {
        let mut ahead = self.clone();
        let mut meter = ImpulseMeter::new(self.state.t, self.state.sample.beta);
        ahead.step_to(self.state.t + h, |s| meter.add(s.t, s.beta))?;
        Ok((meter.finish(), ahead))
    }

    /// Runs from the current point to `t_final`, keeping every point.
    pub fn run(&mut self, t_final: f64) -> Trajectory {
        let mut samples = vec![self.state.sample];
        let error = self.step_to(t_final, |s| samples.push(*s)).err();
        Trajectory {
            samples,
            diagnostics: self.state.diagnostics,
            error,
        }
    }

    /// α predicted at `t` from the history (before α_i is known).
    fn predict(&self, t: f64) -> f64 {
        let s = &self.state;
        let [q0, eps0] = s.rates0;
        match s.count {
            1 => {
                let tau = t - s.t0;
                s.hist_alpha[0] + q0 * tau + 0.5 * eps0 * tau * tau
            }
            2 => {
                let data = self.startup_data(None);
                let vals = [s.hist_alpha[1], q0, eps0, s.hist_alpha[0]];
                let w = confluent_weights(&data[..4], t, 0, s.hist_t[0] - s.t0)
                    .expect("distinct startup times");
                (0..4).map(|j| w[j] * vals[j]).sum()
            }
            _ => {
                let w = interpolate_3(t, &s.hist_t);
                (0..3).map(|j| w[j] * s.hist_alpha[j]).sum()
            }
        }
    }

    /// The startup data set: α0, q0, ε0 at t0, then α1 (if known), then the
    /// new point `t_new` (if given).
    fn startup_data(&self, t_new: Option<f64>) -> [Datum; 5] {
        let s = &self.state;
        let mut d = [Datum { t: s.t0, order: 0 }; 5];
        d[1].order = 1;
        d[2].order = 2;
        let mut n = 3;
        if s.count == 2 {
            d[n] = Datum {
                t: s.hist_t[0],
                order: 0,
            };
            n += 1;
        }
        if let Some(t) = t_new {
            d[n] = Datum { t, order: 0 };
        }
        d
    }

    /// The differences (14) at `t_new`, plus the weights that interpolate α at
    /// an arbitrary time from the same data (for the corrector).
    fn differences(&self, t_new: f64) -> Differences {
        let s = &self.state;
        let [q0, eps0] = s.rates0;
        if s.count <= 2 {
            let n = 3 + s.count as usize; // 4 data at step 1, 5 at step 2
            let data = self.startup_data(Some(t_new));
            let mut known = [s.hist_alpha[s.count as usize - 1], q0, eps0, 0.0];
            if s.count == 2 {
                known[3] = s.hist_alpha[0];
            }
            let scale = t_new - s.t0;
            let w1 =
                confluent_weights(&data[..n], t_new, 1, scale).expect("distinct startup times");
            let w2 =
                confluent_weights(&data[..n], t_new, 2, scale).expect("distinct startup times");
            let rest = |w: &[f64; 5]| (0..n - 1).map(|j| w[j] * known[j]).sum::<f64>();
            Differences {
                b1: w1[n - 1],
                b2: rest(&w1),
                c1: w2[n - 1],
                c2: rest(&w2),
            }
        } else {
            let [t1, t2, t3] = s.hist_t;
            let [a1, a2, a3] = s.hist_alpha;
            let w1 = first_derivative_3(&[t_new, t1, t2]);
            let w2 = second_derivative_4(&[t_new, t1, t2, t3]);
            Differences {
                b1: w1[0],
                b2: w1[1] * a1 + w1[2] * a2,
                c1: w2[0],
                c2: w2[1] * a1 + w2[2] * a2 + w2[3] * a3,
            }
        }
    }

    /// α at `t` interpolated through the new point (t_new, α_new) and the
    /// history: the data set of the α̈ formula (corrector pass).
    fn interpolate(&self, t: f64, t_new: f64, alpha_new: f64) -> f64 {
        let s = &self.state;
        let [q0, eps0] = s.rates0;
        if s.count <= 2 {
            let n = 3 + s.count as usize;
            let data = self.startup_data(Some(t_new));
            let mut vals = [s.hist_alpha[s.count as usize - 1], q0, eps0, 0.0, 0.0];
            if s.count == 2 {
                vals[3] = s.hist_alpha[0];
            }
            vals[n - 1] = alpha_new;
            let w =
                confluent_weights(&data[..n], t, 0, t_new - s.t0).expect("distinct startup times");
            (0..n).map(|j| w[j] * vals[j]).sum()
        } else {
            let [t1, t2, _] = s.hist_t;
            let [a1, a2, _] = s.hist_alpha;
            let w = interpolate_3(t, &[t_new, t1, t2]);
            w[0] * alpha_new + w[1] * a1 + w[2] * a2
        }
    }

    /// One internal step to `t_new` in `stage`; commits only on success.
    /// Compiled twice: without the loop's arithmetic (the paper's law, the
    /// same code as before the loop existed) and with it.
    #[inline]
    fn step(&mut self, t_new: f64, stage: Stage) -> Result<(), GuidanceError> {
        if self.state.steer.on {
            self.step_with::<true>(t_new, stage)
        } else {
            self.step_with::<false>(t_new, stage)
        }
    }

    /// [`Guidance::step`], steering or not.
    #[inline]
    fn step_with<const STEER: bool>(
        &mut self,
        t_new: f64,
        stage: Stage,
    ) -> Result<(), GuidanceError> {
        let model = &*self.model;
        // The few fields the step reads (not a copy of the whole state).
        let (t0, x0, v0) = (self.state.t, self.state.x, self.state.v);
        let (hist_t, hist_alpha) = (self.state.hist_t, self.state.hist_alpha);
        let h = t_new - t0;
        let t_mid = t0 + 0.5 * h;
        let alpha_prev = hist_alpha[0];
        let diff = self.differences(t_new);
        let it = &self.options.iteration;

        let sc_prev = if self.state.count.is_multiple_of(REANCHOR_STEPS) {
            SinCos::new(alpha_prev)
        } else {
            let [sin, cos] = self.state.sin_cos;
            SinCos {
                angle: alpha_prev,
                sin,
                cos,
            }
        };
        let alphas = (sc_prev, self.predict(t_mid), self.predict(t_new));
        let start = self.last.as_ref();
        let mut hints = self.hints;
        // The loop's filter over the step (exact), when steering.
        let steer = &self.state.steer;
        let filter = STEER.then(|| (steer.filter_at(0.5 * h), steer.filter_at(h)));
        // The law's conditions: the path's, or (steering) the steered
        // trajectory's, with the loop's (u_f, u̇_f) and δγ at the step's end
        // (the Runge-Kutta stages keep the path's: `last` stays unsteered).
        let steer_at = |k: &Conditions| -> Option<(Conditions, (f64, f64), f64)> {
            filter.map(|(mid, end)| {
                // δγ̇ = u_f / V by Simpson's rule, V at the middle the mean
                // of its ends.
                let u0 = steer.filter[2];
                let dgamma =
                    steer.dgamma + h / 6.0 * (u0 / v0 + 8.0 * mid[2] / (v0 + k.v) + end[2] / k.v);
                let accel = steer.accel(&end);
                (steered(model, k, accel.0, dgamma), accel, dgamma)
            })
        };
        let (x1, v1) = rk_gill_step(model, stage, (t0, x0, v0), h, alphas, start, &mut hints)?;
        let mut k = model.conditions_hinted(t_new, x1, v1, stage, &mut hints)?;
        let mut steered_k = steer_at(&k);
        let (mut pitch, mut sol, mut sc);
        {
            let ks = steered_k.as_ref().map_or(&k, |s| &s.0);
            // The body's rates: α's differences plus the path's γ̇, γ̈ (V̇
            // at the predicted α, see [`path_rates`]).
            pitch = body(
                &diff,
                steered_rates(model, ks, alphas.2, steered_k.as_ref().map(|s| s.1)),
            );
            (sol, sc) = law::solve_from(&FixedPoint::new(ks, &pitch), sc_prev, t_new, it)?;
        }
        let mut iterations = sol.iterations;
        if self.options.corrector {
            let alphas = (
                sc_prev,
                self.interpolate(t_mid, t_new, sol.alpha),
                sol.alpha,
            );
            let (x1, v1) = rk_gill_step(model, stage, (t0, x0, v0), h, alphas, start, &mut hints)?;
            k = model.conditions_hinted(t_new, x1, v1, stage, &mut hints)?;
            steered_k = steer_at(&k);
            let ks = steered_k.as_ref().map_or(&k, |s| &s.0);
            pitch = body(
                &diff,
                steered_rates(model, ks, sol.alpha, steered_k.as_ref().map(|s| s.1)),
            );
            (sol, sc) = law::solve_from(&FixedPoint::new(ks, &pitch), sc, t_new, it)?;
            iterations += sol.iterations;
        }
        let ks = steered_k.as_ref().map_or(&k, |s| &s.0);
        let alpha = sol.alpha;
        debug_assert_eq!(sc.angle, alpha);
        let (q, eps) = (pitch.rate(alpha), pitch.accel(alpha));
        let beta = law::beta_sc(ks, &sc, q, eps)?;

        // V̇ at the new point for the output derivatives (13.b, with the
        // carried cos α).
        let v_dot = model.v_dot_cos(ks, alpha, sc.cos);
        let new_stage = stage != self.state.sample.stage;
        let st = &mut self.state;
        st.history.push(
            (t_new, beta, v_dot, eps),
            [diff.rate(alpha), diff.accel(alpha)],
            new_stage,
        );
        st.t = t_new;
        st.x = k.x;
        st.v = k.v;
        st.hist_t = [t_new, hist_t[0], hist_t[1]];
        st.hist_alpha = [alpha, hist_alpha[0], hist_alpha[1]];
        st.sin_cos = [sc.sin, sc.cos];
        st.count += 1;
        st.sample = sample(ks, alpha, beta, q, eps, iterations, sol.lambda);
        if let (Some((_, end)), Some((_, _, dgamma))) = (filter, &steered_k) {
            st.steer.filter = end;
            st.steer.dgamma = *dgamma;
        }
        st.diagnostics.steps += 1;
        st.diagnostics.record(&k, iterations, sol.lambda);
        self.last = Some(k);
        self.hints = hints;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cold::shortcuts::{self, HINT, NEAR, REUSE};

    #[test]
    fn a_samples_values_are_its_fields_in_the_columns_order() {
        let s = Sample {
            t: 1.0,
            x: 2.0,
            h: 3.0,
            v: 4.0,
            mach: 5.0,
            alpha: 6.0,
            beta: 7.0,
            q: 8.0,
            eps: -1.0,
            thrust: 9.0,
            mass: 10.0,
            rho: 11.0,
            a: 12.0,
            iterations: 13,
            lambda: -2.0,
            stage: Stage::Coast,
            gamma: 14.0,
            kappa: 15.0,
            downrange: 16.0,
        };
        let want: Vec<f64> = (1..=16).map(f64::from).collect();
        assert_eq!(s.values().to_vec(), want);
        let mut names = Sample::COLUMNS.to_vec();
        assert_eq!((names[3], names[12]), ("V", "iterations"));
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), 16);
    }

    /// The meter integrates piecewise-linear β exactly: on uneven points of a
    /// linear function, the integral and the moment about the end are the
    /// closed forms.
    #[test]
    fn the_impulse_meter_is_exact_for_linear_beta() {
        let (t0, b0, slope) = (3.7, 0.02, -0.15);
        let beta = |t: f64| b0 + slope * (t - t0);
        let mut m = ImpulseMeter::new(t0, beta(t0));
        let mut t = t0;
        for w in [0.001, 0.0003, 0.002, 0.0017, 0.0005] {
            t += w;
            m.add(t, beta(t));
        }
        let imp = m.finish();
        let d = t - t0;
        let integral = b0 * d + slope * d * d / 2.0;
        // ∫ (t0 + d − τ)(b0 + slope (τ − t0)) dτ = b0 d²/2 + slope d³/6.
        let moment = b0 * d * d / 2.0 + slope * d * d * d / 6.0;
        assert!((imp.duration - d).abs() < 1e-15);
        assert!((imp.integral - integral).abs() < 1e-17, "{imp:?}");
        assert!((imp.moment - moment).abs() < 1e-19, "{imp:?} vs {moment}");
        assert_eq!(imp.mean(0.5), imp.integral / imp.duration);
        assert_eq!(ImpulseMeter::new(1.0, 0.25).finish().mean(0.25), 0.25);
    }

    /// The path's rates: none where the path is straight, γ̇ = κV and
    /// γ̈ = κ'V² + κV̇ where either κ or κ' is not zero (a point where the
    /// curvature passes through zero still has its γ̈).
    #[test]
    fn the_path_rates_are_those_of_the_path() {
        let model = FlightModel::paper_example(50_000.0).unwrap();
        let mut k = model.conditions(0.5, 400.0, 950.0, Stage::Powered).unwrap();
        assert_eq!(path_rates(&model, &k, 0.01), None);
        let v_dot = model.v_dot(&k, 0.01);
        k.path.kappa = 0.0;
        k.path.dkappa = 2e-9;
        assert_eq!(
            path_rates(&model, &k, 0.01),
            Some((0.0, 2e-9 * (950.0 * 950.0)))
        );
        k.path.kappa = -3e-5;
        k.path.dkappa = 0.0;
        let (gd, gdd) = path_rates(&model, &k, 0.01).unwrap();
        assert_eq!(gd, -3e-5 * 950.0);
        assert!((gdd - (-3e-5 * v_dot)).abs() <= 1e-18, "{gdd}");
    }

    /// The steered conditions: the path's turned by δγ and bent by u_f/V²,
    /// G*_κ with them; everything else the path's. Their rates against the
    /// other way of writing γ̈ (with the path's own κ):
    /// `κ'V² + κV̇ + u̇_f/V − u_f V̇/V²`.
    #[test]
    fn the_steered_conditions_turn_and_bend_the_path() {
        let model = FlightModel::paper_example(50_000.0).unwrap();
        let v = 950.0;
        let mut k = model.conditions(0.5, 400.0, v, Stage::Powered).unwrap();
        // A curving path's point, so that every term counts.
        k.path.kappa = 3e-5;
        k.path.dkappa = 2e-9;
        let (uf, ufd, dg) = (0.3, -2.0, 1e-3);
        let s = steered(&model, &k, uf, dg);
        assert_eq!(s.path.gamma, k.path.gamma + dg);
        assert_eq!((s.path.sin, s.path.cos), (k.path.gamma + dg).sin_cos());
        assert_eq!(s.path.kappa, 3e-5 + uf / (v * v));
        let g_star = s.veh.mass * (model.g * s.path.cos + s.path.kappa * v * v) / s.qd;
        assert!((s.g_star - g_star).abs() < 1e-12 * g_star);
        assert!(s.g_star != k.g_star);
        assert_eq!(
            (s.t_star, s.j_star, s.qd, s.x, s.v),
            (k.t_star, k.j_star, k.qd, k.x, k.v)
        );
        let alpha = 0.01;
        let (gd, gdd) = steered_rates(&model, &s, alpha, Some((uf, ufd))).unwrap();
        let v_dot = model.v_dot(&s, alpha);
        assert!((gd - (k.path.kappa * v + uf / v)).abs() < 1e-15);
        let other = k.path.dkappa * v * v + k.path.kappa * v_dot + ufd / v - uf * v_dot / (v * v);
        assert!((gdd - other).abs() < 1e-15, "{gdd} vs {other}");
        assert_eq!(
            steered_rates(&model, &k, alpha, None),
            path_rates(&model, &k, alpha)
        );
    }

    /// The body's differences: α's, with the path's γ̇ and γ̈ added to the
    /// known parts; α's own where the path is straight.
    #[test]
    fn the_body_differences_add_the_path_rates() {
        let d = Differences {
            b1: 1500.0,
            b2: -0.25,
            c1: 2e6,
            c2: 3.5,
        };
        assert_eq!(body(&d, None), d);
        let b = body(&d, Some((0.01, -0.002)));
        assert_eq!((b.b1, b.c1), (d.b1, d.c1));
        assert_eq!((b.b2, b.c2), (-0.25 + 0.01, 3.5 - 0.002));
        assert_eq!(b.rate(0.1), d.rate(0.1) + 0.01);
    }

    /// Looking ahead moves nothing, and ends where stepping ends, to the bit.
    #[test]
    fn looking_ahead_equals_stepping() {
        let model = Arc::new(FlightModel::paper_example(50_000.0).unwrap());
        let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
        g.step_to(2.595, |_| {}).unwrap();
        let before = g.state;
        // Across the tail-off breakpoint at 2.6 s.
        let (imp, ahead) = g.look_ahead(0.02).unwrap();
        assert_eq!(g.state, before);
        let mut betas = vec![(g.current().t, g.current().beta)];
        g.step_to(2.615, |s| betas.push((s.t, s.beta))).unwrap();
        assert_eq!(&ahead.state, &g.state);
        let trapezoid: f64 = betas
            .windows(2)
            .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
            .sum();
        assert!((imp.integral - trapezoid).abs() < 1e-15);
        assert!((imp.duration - 0.02).abs() < 1e-12);
        assert!(imp.mean(0.0) > 0.0);
    }

    /// [`Guidance::output_rates`] against central differences of the
    /// solver's own points at 1 ms on the example's curved path, with the
    /// loop closed on a measured deviation of 0.2 m (its share of γ, κ and
    /// kappa_loop), through the tail-off and into the coast (points within
    /// 4 ms of a breakpoint or a knot of the path left out): the analytic
    /// derivatives (h, downrange, γ, κ, Mach, thrust, mass, the loop's
    /// curvature) within 1e-3 of their range, plus the differences'
    /// rounding. (RocketGuidance's conformance3.rs checks the same through
    /// the FMU, with β's and beta_hold's.)
    #[test]
    fn the_output_rates_are_the_outputs_derivatives() {
        use crate::guidance::steer::{LineFeedback, Measurement};
        let (aero, mass) = crate::model::example_tables();
        let table = crate::tables::parse_path(crate::params::EXAMPLE_PATH_CSV, "path.csv").unwrap();
        let knots: Vec<f64> = table.rows.iter().map(|r| r[0]).collect();
        let path = crate::path::Path::from_table(&table).unwrap();
        let params = crate::params::Parameters::default();
        let model = Arc::new(params.build_on(&aero, &mass, path).unwrap());
        let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
        let design = LineFeedback::default();
        let h = 1e-3;
        type Pick = fn(&Sample) -> f64;
        type PickRate = fn(&rates::OutputRates) -> [f64; 2];
        let outputs: [(&str, Pick, PickRate); 8] = [
            ("h", |s| s.h, |r| r.h),
            ("downrange", |s| s.downrange, |r| r.downrange),
            ("gamma", |s| s.gamma, |r| r.gamma),
            ("kappa", |s| s.kappa, |r| r.kappa),
            ("mach", |s| s.mach, |r| r.mach),
            ("thrust", |s| s.thrust, |r| r.thrust),
            ("mass", |s| s.mass, |r| r.mass),
            ("x", |s| s.x, |r| r.x),
        ];
        let (mut y, mut d, mut loop_k, mut stages) = (vec![], vec![], vec![], vec![]);
        for k in 0..4000 {
            let s = *g.current();
            y.push(s);
            d.push(g.output_rates());
            loop_k.push(g.feedback_curvature());
            stages.push(s.stage);
            let m = Measurement {
                deviation: 0.2,
                gamma: s.gamma,
                x: s.x,
            };
            g.steer(&design, m, h).unwrap();
            g.step_to((k + 1) as f64 * h, |_| {}).unwrap();
        }
        let n = y.len();
        let quiet = |k: usize| {
            k >= 4
                && k + 4 < n
                && stages[k - 4..=k + 4].iter().all(|s| *s == stages[k])
                && !knots.iter().any(|s| (y[k - 4].x..=y[k + 4].x).contains(s))
        };
        let ks: Vec<usize> = (0..n).filter(|k| quiet(*k)).collect();
        assert!(ks.len() > 3500);
        let check = |name: &str, v: &dyn Fn(usize) -> f64, r: &dyn Fn(usize) -> [f64; 2]| {
            let size = (0..n).map(|k| v(k).abs()).fold(0.0, f64::max);
            for order in 0..2 {
                let fd = |k: usize| match order {
                    0 => (v(k + 1) - v(k - 1)) / (2.0 * h),
                    _ => (v(k + 1) - 2.0 * v(k) + v(k - 1)) / (h * h),
                };
                let range = ks.iter().map(|&k| fd(k).abs()).fold(0.0, f64::max);
                let noise = 64.0 * f64::EPSILON * size / h.powi(order + 1);
                let err = ks
                    .iter()
                    .map(|&k| (r(k)[order as usize] - fd(k)).abs())
                    .fold(0.0, f64::max);
                assert!(
                    err <= 1e-3 * range + noise,
                    "{name} order {}: error {err:e} of the range {range:e}",
                    order + 1
                );
            }
        };
        for (name, v, r) in outputs {
            check(name, &|k| v(&y[k]), &|k| r(&d[k]));
        }
        check("kappa_loop", &|k| loop_k[k], &|k| d[k].kappa_loop);
        // The loop did act, the path turns, the thrust fell: nothing checked
        // above is constant.
        assert!(loop_k.iter().any(|k| k.abs() > 1e-7));
        assert!(d.iter().any(|r| r.kappa[0] != 0.0) && d.iter().any(|r| r.thrust[0] != 0.0));
    }

    /// The chain and quotient rules of the Mach number's rates, exactly: on
    /// f(x) = x³ with x(t) = t² + t, and on (t² + 1)/(t + 2), at t = 0.7,
    /// against their derivatives worked by hand.
    #[test]
    fn the_chain_and_quotient_rules_are_exact() {
        let t: f64 = 0.7;
        let (x, x1, x2) = (t * t + t, 2.0 * t + 1.0, 2.0);
        let got = chain_rates([3.0 * x * x, 6.0 * x], [x1, x2]);
        // d/dt (t² + t)³ = 3(t² + t)²(2t + 1); d²/dt² = 6(t² + t)(2t + 1)² + 6(t² + t)².
        let want = [3.0 * x * x * x1, 6.0 * x * x1 * x1 + 6.0 * x * x];
        assert!(
            (got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12,
            "{got:?} {want:?}"
        );
        let got = quotient_rates([t * t + 1.0, 2.0 * t, 2.0], [t + 2.0, 1.0, 0.0]);
        // (t² + 1)/(t + 2) = t − 2 + 5/(t + 2).
        let g = t + 2.0;
        let want = [1.0 - 5.0 / (g * g), 10.0 / (g * g * g)];
        assert!(
            (got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12,
            "{got:?} {want:?}"
        );
        // A g̈ too: f = 1, g = e^t: (e^{-t})' = -e^{-t}, '' = e^{-t}.
        let e = t.exp();
        let got = quotient_rates([1.0, 0.0, 0.0], [e, e, e]);
        assert!(
            (got[0] + 1.0 / e).abs() < 1e-12 && (got[1] - 1.0 / e).abs() < 1e-12,
            "{got:?}"
        );
    }

    /// With the loop's command held and its filter settled (u_f constant),
    /// the loop's curvature is u_f/V(t)² alone: its rates are the speed's
    /// terms of [`Guidance::output_rates`] (−2u_f V̇/V³, and −2u_f V̈/V³ +
    /// 6u_f V̇²/V⁴), against central differences of the solver's points at
    /// 1 ms over the second after the filter settled, to 1 % of their range:
    /// the V̇ the rates use is the steered trajectory's, whose gravity has
    /// the flight-path angle θ + δγ, while the Runge-Kutta stages of V keep
    /// θ's (the approximation [`steer`] names: an error g δγ in V̇, and
    /// g u_f/V in V̈; with a 1 m deviation, u_f = 5 m/s², they make 0.7 %
    /// and 2 % of the rates' range, with the 0.1 m here a tenth of that).
    #[test]
    fn the_loop_curvature_rates_follow_the_speed_once_settled() {
        use crate::guidance::steer::{LineFeedback, Measurement};
        let model = Arc::new(FlightModel::paper_example(23_000.0).unwrap());
        let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
        let design = LineFeedback {
            integral: 0.0,
            ..LineFeedback::default()
        };
        let m = Measurement {
            deviation: 0.1,
            gamma: g.current().gamma,
            x: g.current().x,
        };
        g.steer(&design, m, 0.0).unwrap();
        g.step_to(1.0, |_| {}).unwrap();
        let h = 1e-3;
        let (mut k, mut dk, mut gamma, mut dg) = (vec![], vec![], vec![], vec![]);
        for i in 0..1000 {
            k.push(g.feedback_curvature());
            dk.push(g.output_rates().kappa_loop);
            gamma.push(g.current().gamma);
            dg.push(g.output_rates().gamma);
            g.step_to(1.0 + (i + 1) as f64 * h, |_| {}).unwrap();
        }
        // The flown angle θ + δγ on the line: γ̇ = kV, γ̈ = k̇V + kV̇.
        for (name, y, d) in [("kappa_loop", &k, &dk), ("gamma", &gamma, &dg)] {
            let size = y.iter().map(|v| v.abs()).fold(0.0, f64::max);
            assert!(size > 1e-7, "{name}: {size}");
            for order in 0..2 {
                let fd = |i: usize| match order {
                    0 => (y[i + 1] - y[i - 1]) / (2.0 * h),
                    _ => (y[i + 1] - 2.0 * y[i] + y[i - 1]) / (h * h),
                };
                let inner = 1..y.len() - 1;
                let range = inner.clone().map(|i| fd(i).abs()).fold(0.0, f64::max);
                let noise = 64.0 * f64::EPSILON * size / h.powi(order + 1);
                let err = inner
                    .map(|i| (d[i][order as usize] - fd(i)).abs())
                    .fold(0.0, f64::max);
                assert!(
                    range > 10.0 * noise,
                    "{name} order {}: {range:e}",
                    order + 1
                );
                assert!(
                    err <= 1e-2 * range + noise,
                    "{name} order {}: error {err:e} of the range {range:e}",
                    order + 1
                );
            }
        }
    }

    /// The performance shortcuts engage on the example's path: the inner
    /// Runge-Kutta stages take the density by the series from the step's
    /// start (three per step; the direct form only where a stage crosses a
    /// 1-km band or the start has no reference), and the table look-ups hit
    /// their interval hint but where a Mach or time node is crossed. Losing
    /// one changes no value, only the cost: this test is where it shows.
    #[test]
    fn the_shortcuts_engage_on_the_example() {
        let model = Arc::new(FlightModel::paper_example(23_000.0).unwrap());
        let mut g = Guidance::new(model, SolverOptions::default()).unwrap();
        shortcuts::take(&NEAR);
        shortcuts::take(&HINT);
        shortcuts::take(&REUSE);
        g.step_to(25.0, |_| {}).unwrap();
        let steps = g.state.diagnostics.steps;
        assert_eq!(steps, 25_000);
        let (series, direct) = shortcuts::take(&NEAR);
        assert_eq!(series + direct, 3 * steps, "three inner stages a step");
        // h goes from 1000 m to about 2.6 km: a few band crossings.
        assert!(
            direct <= 20,
            "{direct} direct evaluations of {}",
            series + direct
        );
        let (hits, searches) = shortcuts::take(&HINT);
        // Look-ups: the aero table at the 4 points of a step, the mass table
        // at the full look-up while it burns (3000 steps; constant after
        // t_a); each Mach or time node crossed costs one search.
        assert!(hits >= 4 * steps + 2_900, "{hits} hits");
        assert!(
            searches <= 100,
            "{searches} searches of {}",
            hits + searches
        );
        // The first stage starts from the previous step's end conditions,
        // but where the stage changes (2.6 s, 3 s): evaluated afresh there.
        assert_eq!(shortcuts::take(&REUSE), (steps - 2, 2));
        // After a restore or a measured state: afresh, once.
        let state = g.save();
        g.restore(state).unwrap();
        g.step_to(25.002, |_| {}).unwrap();
        assert_eq!(shortcuts::take(&REUSE), (1, 1));
        let s = *g.current();
        g.set_position_speed(s.x, s.v + 1.0).unwrap();
        g.step_to(25.004, |_| {}).unwrap();
        assert_eq!(shortcuts::take(&REUSE), (1, 1));
    }
}
