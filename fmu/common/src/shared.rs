//! The variables both units carry with one meaning, each declared here once
//! (name, type, unit, start, description); each unit gives its own access
//! in its `declare!` list, at the same value reference
//! (`fmu/guidance/tests/model_description.rs` checks they agree).

use crate::{POSITIVE, bounded, input, of_unit, param, real};
use fmi_unit::description::{Kind, Variable};
use rocket_guidance::params::SiUnit;

/// `servoFrequency` (value reference 61).
pub const SERVO_FREQUENCY: Variable = param(
    "servoFrequency",
    bounded(of_unit(Some(0.0), SiUnit::Hz), Some(0.0), None),
    "Natural frequency of the canard servo, a second-order lag from the command to the deflection flown (>= 0; 0 = ideal: the deflection is the command): RocketPlant flies it; RocketGuidance, told of it, sends the command whose servo response is the law's deflection, beta + (2 zeta/omega) beta' + beta''/omega^2, and beta_hold that command's mean",
);

/// `servoDamping` (62).
pub const SERVO_DAMPING: Variable = param(
    "servoDamping",
    Kind::Real {
        start: Some(0.7),
        unit: None,
        display_unit: None,
        min: Some(POSITIVE),
        max: None,
    },
    "Damping ratio zeta of the canard servo (> 0; used when servoFrequency > 0)",
);

/// `servoRateLimit` (63).
pub const SERVO_RATE_LIMIT: Variable = param(
    "servoRateLimit",
    bounded(of_unit(Some(0.0), SiUnit::RadPerS), Some(0.0), None),
    "Largest deflection rate of the canard servo (>= 0; 0 = none): RocketPlant's servo moves no faster (with servoFrequency > 0); RocketGuidance warns, once per episode, where the law's beta changes faster (the servo cannot follow; the command is not changed)",
);

/// `canardLimit` (64).
pub const CANARD_LIMIT: Variable = param(
    "canardLimit",
    bounded(of_unit(Some(0.0), SiUnit::Rad), Some(0.0), None),
    "Largest canard deflection, either side (>= 0; 0 = none): RocketPlant clips its command there and its deflection stops there; RocketGuidance, where the law asks for more, clips beta and beta_hold there, holds the loop's integral, logs a warning once and sets saturated",
);

/// `w_x` (70).
pub const W_X: Variable = input(
    "w_x",
    real(Some(0.0), "m/s"),
    "Wind added to windTable's, horizontal component along the downrange direction (gusts, turbulence, a measured wind from another unit), held over each communication step: RocketPlant flies in it, RocketGuidance's law from the start of each step",
);

/// `w_z` (71).
pub const W_Z: Variable = input(
    "w_z",
    real(Some(0.0), "m/s"),
    "Wind added to windTable's, vertical component (positive upward), held over each communication step, as w_x",
);
