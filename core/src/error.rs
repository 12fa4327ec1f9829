//! Errors of the guidance library. Each says when, what and why, with numbers.

use crate::atmosphere::AltitudeOutOfRange;

/// A name that is no Real parameter of the registry.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("'{0}' is not a parameter")]
pub struct UnknownParameter(pub String);

/// A parameter outside its allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("parameter {name} = {value} is invalid: expected {expected}")]
pub struct InvalidParameter {
    /// The parameter's name (as in the registry, `crate::params`, and the
    /// FMU's variables).
    pub name: &'static str,
    /// The value given.
    pub value: ParameterValue,
    /// What is allowed.
    pub expected: String,
}

/// The value of a refused parameter: a number, or a table (named by where it
/// came from).
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue {
    /// A Real parameter's value.
    Real(f64),
    /// A table parameter, by its source (file name).
    Table(String),
}

impl std::fmt::Display for ParameterValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParameterValue::Real(v) => write!(f, "{v}"),
            ParameterValue::Table(source) => write!(f, "'{source}'"),
        }
    }
}

/// `Ok` if `ok` and `value` is finite, else an [`InvalidParameter`].
pub(crate) fn require(
    name: &'static str,
    value: f64,
    ok: bool,
    expected: &str,
) -> Result<(), InvalidParameter> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(InvalidParameter {
            name,
            value: ParameterValue::Real(value),
            expected: format!("a finite value with {expected}"),
        })
    }
}

/// Why the solver could not produce the next point.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GuidanceError {
    /// A parameter is out of range.
    #[error(transparent)]
    Parameter(#[from] InvalidParameter),
    /// The fixed-point iteration for α did not meet its tolerance.
    #[error(
        "at t = {t} s the fixed-point iteration for alpha did not converge in {iterations} iterations (last change {change:e} rad, bound {bound:e} rad)"
    )]
    NoConvergence {
        /// Time, s.
        t: f64,
        /// Iterations done.
        iterations: u32,
        /// Last change |α_n − α_{n−1}|, rad.
        change: f64,
        /// Last a-posteriori error bound, rad (infinite if none yet).
        bound: f64,
    },
    /// Successive changes of the iteration did not shrink: f is not a
    /// contraction there (estimated λ ≥ 1).
    #[error(
        "at t = {t} s the fixed-point map for alpha is not a contraction: estimated lambda = {lambda:.4} at iteration {iteration} (alpha = {alpha} rad)"
    )]
    NotContracting {
        /// Time, s.
        t: f64,
        /// Ratio of successive changes.
        lambda: f64,
        /// Iteration at which it was seen.
        iteration: u32,
        /// Iterate then, rad.
        alpha: f64,
    },
    /// α left the declared validity range of the method.
    #[error(
        "at t = {t} s the incidence alpha = {alpha} rad ({deg:.2} deg) leaves the validity range |alpha| < {limit} rad",
        deg = alpha.to_degrees()
    )]
    AlphaOutOfRange {
        /// Time, s.
        t: f64,
        /// The incidence found, rad.
        alpha: f64,
        /// The declared limit, rad.
        limit: f64,
    },
    /// A computed quantity is NaN or infinite, or a denominator vanished.
    #[error("at t = {t} s {quantity} is {value}: {why}")]
    Singular {
        /// Time, s.
        t: f64,
        /// What was computed.
        quantity: &'static str,
        /// Its value.
        value: f64,
        /// Why this is fatal.
        why: &'static str,
    },
    /// The altitude left the atmosphere model's range.
    #[error("at t = {t} s: {source}")]
    Altitude {
        /// Time, s.
        t: f64,
        /// The atmosphere's error.
        source: AltitudeOutOfRange,
    },
    /// The speed is not positive (the rocket stopped or the state is bad).
    #[error("at t = {t} s the speed V = {v} m/s is not positive")]
    NonPositiveSpeed {
        /// Time, s.
        t: f64,
        /// Speed, m/s.
        v: f64,
    },
    /// A saved state that this solver cannot continue from.
    #[error("the solver state is invalid: {why}")]
    BadState {
        /// What is wrong with it.
        why: String,
    },
    /// A step was asked for that cannot be taken.
    #[error("cannot step from t = {from} s to t = {to} s: {why}")]
    BadStep {
        /// Current time, s.
        from: f64,
        /// Requested time, s.
        to: f64,
        /// Why.
        why: &'static str,
    },
}

impl GuidanceError {
    /// The simulation time the error refers to, if any.
    pub fn time(&self) -> Option<f64> {
        match self {
            GuidanceError::Parameter(_) | GuidanceError::BadState { .. } => None,
            GuidanceError::NoConvergence { t, .. }
            | GuidanceError::NotContracting { t, .. }
            | GuidanceError::AlphaOutOfRange { t, .. }
            | GuidanceError::Singular { t, .. }
            | GuidanceError::Altitude { t, .. }
            | GuidanceError::NonPositiveSpeed { t, .. } => Some(*t),
            GuidanceError::BadStep { from, .. } => Some(*from),
        }
    }
}
