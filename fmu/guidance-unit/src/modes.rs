//! The unit's two enumerations: where the measured state comes from
//! (`stateSource`) and whether the loop on the deviation is closed
//! (`lineFeedback`), with their names, descriptions and numbers as the
//! descriptions declare them.

use serde::{Deserialize, Serialize};

/// Where the measured x and V come from (the `stateSource` enumeration).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StateSource {
    /// The solver's own x and V.
    Internal,
    /// x_in and V_in at the start of each step.
    Measured,
}

impl StateSource {
    /// Every item, in the order of their numbers.
    pub const ALL: [StateSource; 2] = [StateSource::Internal, StateSource::Measured];

    /// The item's name.
    pub const fn name(self) -> &'static str {
        match self {
            StateSource::Internal => "internal",
            StateSource::Measured => "measured",
        }
    }

    /// One line on what it means.
    pub const fn description(self) -> &'static str {
        match self {
            StateSource::Internal => "The solver's own x and V",
            StateSource::Measured => "x and V taken from x_in and V_in at the start of each step",
        }
    }

    /// The item's value in the enumeration: 1, 2.
    pub const fn number(self) -> i32 {
        self as i32 + 1
    }

    /// The item of value `n`.
    pub fn from_number(n: i32) -> Option<StateSource> {
        StateSource::ALL.into_iter().find(|s| s.number() == n)
    }
}

/// Whether the loop on the measured deviation is closed (the
/// `lineFeedback` enumeration).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum LineFeedbackMode {
    /// The paper's feed-forward law.
    Off,
    /// The loop on deviation_in, gamma_in and x_in.
    On,
}

impl LineFeedbackMode {
    /// Every item, in the order of their numbers.
    pub const ALL: [LineFeedbackMode; 2] = [LineFeedbackMode::Off, LineFeedbackMode::On];

    /// The item's name.
    pub const fn name(self) -> &'static str {
        match self {
            LineFeedbackMode::Off => "off",
            LineFeedbackMode::On => "on",
        }
    }

    /// One line on what it means.
    pub const fn description(self) -> &'static str {
        match self {
            LineFeedbackMode::Off => {
                "The paper's feed-forward law (the inputs deviation_in, gamma_in are ignored)"
            }
            LineFeedbackMode::On => {
                "A curvature commanded on top of the path's from deviation_in, gamma_in and x_in at the start of each step"
            }
        }
    }

    /// The item's value in the enumeration: 1, 2.
    pub const fn number(self) -> i32 {
        self as i32 + 1
    }

    /// The item of value `n`.
    pub fn from_number(n: i32) -> Option<LineFeedbackMode> {
        LineFeedbackMode::ALL.into_iter().find(|s| s.number() == n)
    }
}
