//! What the solver gives: the solution at one point ([`Sample`]), the
//! counters ([`Diagnostics`]), a run ([`Trajectory`]), and what the command
//! delivers over an interval ([`Impulse`], [`ImpulseMeter`]).

use crate::error::GuidanceError;
use crate::model::{Conditions, FlightModel};
use crate::vehicle::Stage;
use serde::{Deserialize, Serialize};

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
    pub(super) fn record(&mut self, k: &Conditions, iterations: u32, lambda: f64) {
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
