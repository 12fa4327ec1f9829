//! What kind of value a parameter is: its SI unit ([`SiUnit`], with the
//! degrees as display), the range it may take ([`Range`]), which units
//! carry it ([`Scope`]) and how the command line takes it ([`FlagUnit`]).

/// A unit of the SI (with the radian as a base unit, as FMI counts it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SiUnit {
    /// Dimensionless.
    One,
    /// Metre.
    M,
    /// Square metre.
    M2,
    /// Metre per second.
    MPerS,
    /// Metre per second squared.
    MPerS2,
    /// Second.
    S,
    /// Kilogram.
    Kg,
    /// Newton.
    N,
    /// Radian.
    Rad,
    /// Radian per second.
    RadPerS,
    /// Radian per second squared.
    RadPerS2,
    /// Radian per metre (a curvature).
    RadPerM,
    /// Hertz (a frequency in cycles per second; its angular one is 2π times).
    Hz,
}

/// Degrees per radian, 180/π: the display factor of the angles.
pub const DEG_PER_RAD: f64 = 57.295_779_513_082_32;

impl SiUnit {
    /// Every unit with a symbol (all but [`SiUnit::One`]).
    pub const ALL: [SiUnit; 12] = [
        SiUnit::M,
        SiUnit::M2,
        SiUnit::MPerS,
        SiUnit::MPerS2,
        SiUnit::S,
        SiUnit::Kg,
        SiUnit::N,
        SiUnit::Rad,
        SiUnit::RadPerS,
        SiUnit::RadPerS2,
        SiUnit::RadPerM,
        SiUnit::Hz,
    ];

    /// The symbol in ASCII, as FMI names units (`m/s2`); `None` when
    /// dimensionless.
    pub const fn symbol(self) -> Option<&'static str> {
        Some(match self {
            SiUnit::One => return None,
            SiUnit::M => "m",
            SiUnit::M2 => "m2",
            SiUnit::MPerS => "m/s",
            SiUnit::MPerS2 => "m/s2",
            SiUnit::S => "s",
            SiUnit::Kg => "kg",
            SiUnit::N => "N",
            SiUnit::Rad => "rad",
            SiUnit::RadPerS => "rad/s",
            SiUnit::RadPerS2 => "rad/s2",
            SiUnit::RadPerM => "rad/m",
            SiUnit::Hz => "Hz",
        })
    }

    /// Exponents of kg, m, s and rad.
    pub const fn base(self) -> [i8; 4] {
        match self {
            SiUnit::One => [0, 0, 0, 0],
            SiUnit::M => [0, 1, 0, 0],
            SiUnit::M2 => [0, 2, 0, 0],
            SiUnit::MPerS => [0, 1, -1, 0],
            SiUnit::MPerS2 => [0, 1, -2, 0],
            SiUnit::S => [0, 0, 1, 0],
            SiUnit::Kg => [1, 0, 0, 0],
            SiUnit::N => [1, 1, -2, 0],
            SiUnit::Rad => [0, 0, 0, 1],
            SiUnit::RadPerS => [0, 0, -1, 1],
            SiUnit::RadPerS2 => [0, 0, -2, 1],
            SiUnit::RadPerM => [0, -1, 0, 1],
            SiUnit::Hz => [0, 0, -1, 0],
        }
    }

    /// The display unit and its factor (display value = factor × SI value):
    /// degrees for the angles, none for the rest.
    pub const fn display(self) -> Option<(&'static str, f64)> {
        match self {
            SiUnit::Rad => Some(("deg", DEG_PER_RAD)),
            SiUnit::RadPerS => Some(("deg/s", DEG_PER_RAD)),
            SiUnit::RadPerS2 => Some(("deg/s2", DEG_PER_RAD)),
            SiUnit::RadPerM => Some(("deg/km", DEG_PER_RAD * 1000.0)),
            _ => None,
        }
    }
}

/// The values a parameter may take. Every parameter must also be finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// Any finite value.
    Finite,
    /// `v > 0`.
    Positive,
    /// `v ≥ 0`.
    NonNegative,
    /// `min < v < max`, described by the text (in display units).
    Open {
        /// Lower bound (excluded).
        min: f64,
        /// Upper bound (excluded).
        max: f64,
        /// The range in words, e.g. `-90 deg < theta < 90 deg`.
        text: &'static str,
    },
    /// `0 < v ≤` the parameter named.
    PositiveAtMost(&'static str),
    /// `0 ≤ v ≤` the parameter named.
    NonNegativeAtMost(&'static str),
}

impl Range {
    /// Whether `v` is allowed (`bound`: the value of the parameter an
    /// `AtMost` range names).
    pub fn allows(&self, v: f64, bound: f64) -> bool {
        v.is_finite()
            && match *self {
                Range::Finite => true,
                Range::Positive => v > 0.0,
                Range::NonNegative => v >= 0.0,
                Range::Open { min, max, .. } => min < v && v < max,
                Range::PositiveAtMost(_) => v > 0.0 && v <= bound,
                Range::NonNegativeAtMost(_) => v >= 0.0 && v <= bound,
            }
    }

    /// The range in words for the parameter `name`, e.g. `V0 > 0`; empty for
    /// [`Range::Finite`]. Every description of a bounded parameter contains
    /// it (tested).
    pub fn text(&self, name: &str) -> String {
        match *self {
            Range::Finite => String::new(),
            Range::Positive => format!("{name} > 0"),
            Range::NonNegative => format!("{name} >= 0"),
            Range::Open { text, .. } => text.to_string(),
            Range::PositiveAtMost(b) => format!("0 < {name} <= {b}"),
            Range::NonNegativeAtMost(b) => format!("0 <= {name} <= {b}"),
        }
    }

    /// The range as an FMU variable's `min` and `max` (inclusive): an open
    /// bound is the nearest double inside it (`v > 0` is `min = 5e-324`,
    /// the smallest positive double), so that the description allows
    /// exactly the doubles [`Range::allows`] does. A bound that is another
    /// parameter's value (`t_tr <= t_a`) has no attribute: the description's
    /// words say it.
    pub const fn bounds(&self) -> (Option<f64>, Option<f64>) {
        match *self {
            Range::Finite => (None, None),
            Range::Positive | Range::PositiveAtMost(_) => (Some(f64::from_bits(1)), None),
            Range::NonNegative | Range::NonNegativeAtMost(_) => (Some(0.0), None),
            Range::Open { min, max, .. } => (Some(min.next_up()), Some(max.next_down())),
        }
    }

    /// The parameter an `AtMost` range names.
    pub fn bound(&self) -> Option<&'static str> {
        match *self {
            Range::PositiveAtMost(b) | Range::NonNegativeAtMost(b) => Some(b),
            _ => None,
        }
    }
}

/// Which FMUs carry a parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// RocketGuidance and RocketPlant (the rocket, the launch, the step).
    Both,
    /// RocketGuidance only (a setting of the paper's solver).
    Guidance,
}

/// How the command line takes a value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlagUnit {
    /// In the parameter's SI unit.
    Si,
    /// In degrees (the flag's name ends in `-deg`), converted by `to_radians`.
    Degrees,
}
