//! The parameter registry: every parameter of a run written once, with its
//! name, unit, allowed range, default and description, and [`Parameters`], the
//! flat set of their values.
//!
//! Everything that names a parameter is derived from here: the command line's
//! flags (`rocket-guidance simulate`), the FMU variables of both units (names,
//! units, descriptions, start values, value references), the names a
//! dispersion study varies, and the validation ([`Parameters::validate`],
//! whose messages name the parameter and its range). Each consumer has a test
//! that it matches the registry.
//!
//! * [`REAL`]: the Real parameters ([`Param`]), in the order of their ids.
//! * [`ATMOSPHERE`]: the atmosphere model, an enumeration ([`Atmosphere::ALL`]).
//! * [`TABLES`]: the five table files ([`TableParam`]).
//!
//! SI units inside; angles in rad ([`SiUnit::Rad`], displayed in degrees). The
//! defaults are the paper's example (section 6) with T0 = 23 000 N on the
//! bundled tables, Δt = 1 ms.

use crate::atmosphere::{Atmosphere, G0};
use crate::error::{InvalidParameter, UnknownParameter, require};
use crate::tables::{AeroTable, MassTable};
use serde::{Deserialize, Serialize};

mod kinds;
pub use kinds::{DEG_PER_RAD, FlagUnit, Range, Scope, SiUnit};

/// One Real parameter.
#[derive(Debug, Clone, Copy)]
pub struct Param {
    /// The name: the FMU variable's and the dispersion specification's.
    pub name: &'static str,
    /// The command line's long flag, without the dashes.
    pub flag: &'static str,
    /// What the command line's value is in.
    pub flag_unit: FlagUnit,
    /// A stable number, unique among the Real parameters: the FMU variable's
    /// value reference (users' scripts and SSP files refer to it).
    pub id: u32,
    /// SI unit.
    pub unit: SiUnit,
    /// Allowed values.
    pub range: Range,
    /// Default (the paper's example), in the SI unit.
    pub default: f64,
    /// What it is, with its range in words ([`Range::text`]).
    pub description: &'static str,
    /// Which FMUs carry it.
    pub scope: Scope,
    /// Its value in a [`Parameters`].
    pub get: fn(&Parameters) -> f64,
    /// Sets its value in a [`Parameters`].
    pub set: fn(&mut Parameters, f64),
}

impl Param {
    /// `Ok` if `v` is in the range (`bound`: the value of the parameter an
    /// `AtMost` range names), else the error that names the parameter.
    pub fn check(&self, v: f64, bound: f64) -> Result<(), InvalidParameter> {
        if self.range.allows(v, bound) {
            return Ok(());
        }
        let unit = self
            .unit
            .symbol()
            .map_or(String::new(), |u| format!(" ({u})"));
        let range = self.range.text(self.name);
        Err(InvalidParameter {
            name: self.name,
            value: crate::error::ParameterValue::Real(v),
            expected: if range.is_empty() {
                format!("a finite value{unit}")
            } else {
                format!("a finite value with {range}{unit}")
            },
        })
    }
}

/// The defaults of a [`Param`] declaration: the command line takes the
/// value in its SI unit, both units carry it, any finite value.
const BASE: Param = Param {
    name: "",
    flag: "",
    flag_unit: FlagUnit::Si,
    id: 0,
    unit: SiUnit::One,
    range: Range::Finite,
    default: f64::NAN,
    description: "",
    scope: Scope::Both,
    get: |_| f64::NAN,
    set: |_, _| {},
};

/// Declares the Real parameters, each once: `CONST = id => field.path {
/// name: …, … }` gives `pub const CONST: Param` with that id, reading and
/// writing that field of [`Parameters`], and the fields given (the others
/// are [`BASE`]'s: `FlagUnit::Si`, `Scope::Both`, `Range::Finite`); then
/// [`REAL`], every one in the order declared, and [`ids`], their value
/// references as constants. The FMU variables, the command line's flags,
/// the Python keywords and the dispersion names are derived from these.
macro_rules! registry {
    ($($(#[$doc:meta])* $c:ident = $id:literal => $($field:ident).+ { $($key:ident: $value:expr),+ $(,)? };)+) => {
        $(
            $(#[$doc])*
            pub const $c: Param = Param {
                id: $id,
                get: |p| p.$($field).+,
                set: |p, v| p.$($field).+ = v,
                $($key: $value,)+
                ..BASE
            };
        )+
        /// Every Real parameter, in the order declared (their ids increasing).
        pub const REAL: [Param; [$($id),+].len()] = [$($c),+];

        /// The value references of the registry's FMU variables: the Real
        /// parameters' ids, the atmosphere's and the tables'.
        pub mod ids {
            #![allow(missing_docs)]
            $(pub const $c: u32 = $id;)+
            pub const ATMOSPHERE: u32 = super::ATMOSPHERE.id;
            pub const AERO_TABLE: u32 = super::AERO_TABLE.id;
            pub const MASS_TABLE: u32 = super::MASS_TABLE.id;
            pub const PATH_TABLE: u32 = super::PATH_TABLE.id;
            pub const WIND_TABLE: u32 = super::WIND_TABLE.id;
            pub const THRUST_TABLE: u32 = super::THRUST_TABLE.id;
        }
    };
}

registry! {
    /// Line angle above the horizontal θ.
    THETA = 1 => launch.theta {
        name: "theta",
        flag: "theta-deg",
        flag_unit: FlagUnit::Degrees,
        unit: SiUnit::Rad,
        range: Range::Open {
            min: -std::f64::consts::FRAC_PI_2,
            max: std::f64::consts::FRAC_PI_2,
            text: "-90 deg < theta < 90 deg",
        },
        // 15°: 15f64.to_radians() (tested).
        default: 0.261_799_387_799_149_4,
        description: "Angle of the commanded line above the horizontal (-90 deg < theta < 90 deg)",
    };
    /// Altitude of the line at x = 0, h0.
    H0 = 2 => launch.h0 {
        name: "h0",
        flag: "h0",
        unit: SiUnit::M,
        default: 1000.0,
        description: "Altitude of the line at x = 0",
    };
    /// Initial distance along the line x0.
    X0 = 3 => launch.x0 {
        name: "x0",
        flag: "x0",
        unit: SiUnit::M,
        default: 0.0,
        description: "Initial distance along the line",
    };
    /// Initial speed V0.
    V0 = 4 => launch.v0 {
        name: "V0",
        flag: "v0",
        unit: SiUnit::MPerS,
        range: Range::Positive,
        default: 900.0,
        description: "Initial speed (V0 > 0)",
    };
    /// Initial pitch rate q0 (α̇(0) on the line, α̇(0) + κ V0 on a path).
    Q0 = 5 => launch.q0 {
        name: "q0",
        flag: "q0",
        unit: SiUnit::RadPerS,
        default: 0.0,
        description: "Initial pitch rate at t = 0 (d(alpha)/dt on the straight line; d(alpha)/dt + kappa V on a path)",
    };
    /// Initial pitch acceleration ε0 (α̈(0) on the line, α̈(0) + γ̈(0) on a path).
    EPS0 = 6 => launch.eps0 {
        name: "eps0",
        flag: "eps0",
        unit: SiUnit::RadPerS2,
        default: 0.0,
        description: "Initial pitch acceleration at t = 0 (d2(alpha)/dt2 on the straight line; plus d2(gamma)/dt2 on a path)",
    };
    /// Full thrust T0.
    T0 = 7 => vehicle.thrust {
        name: "T0",
        flag: "thrust",
        unit: SiUnit::N,
        range: Range::NonNegative,
        default: 23_000.0,
        description: "Full thrust (T0 >= 0)",
    };
    /// Burn time t_a, tail-off included.
    T_A = 8 => vehicle.t_a {
        name: "t_a",
        flag: "t-burn",
        unit: SiUnit::S,
        range: Range::Positive,
        default: 3.0,
        description: "Burn time, tail-off included (t_a > 0); the mass table must cover [0, t_a]",
    };
    /// Duration of the linear thrust tail-off t_tr.
    T_TR = 9 => vehicle.t_tr {
        name: "t_tr",
        flag: "t-tail",
        unit: SiUnit::S,
        range: Range::NonNegativeAtMost("t_a"),
        default: 0.4,
        description: "Duration of the linear thrust tail-off (0 <= t_tr <= t_a)",
    };
    /// Initial mass m0.
    M0 = 10 => vehicle.m0 {
        name: "m0",
        flag: "m0",
        unit: SiUnit::Kg,
        range: Range::Positive,
        default: 600.0,
        description: "Initial mass (m0 > 0)",
    };
    /// Mass after burn-out m_f.
    M_F = 11 => vehicle.m_f {
        name: "m_f",
        flag: "mf",
        unit: SiUnit::Kg,
        range: Range::PositiveAtMost("m0"),
        default: 400.0,
        description: "Mass after burn-out (0 < m_f <= m0)",
    };
    /// Reference area S of the aerodynamic coefficients.
    S = 12 => vehicle.area {
        name: "S",
        flag: "area",
        unit: SiUnit::M2,
        range: Range::Positive,
        default: 1.0,
        description: "Reference area of the aerodynamic coefficients (S > 0)",
    };
    /// Reference length l of the moment coefficients.
    L = 13 => vehicle.ref_length {
        name: "l",
        flag: "ref-length",
        unit: SiUnit::M,
        range: Range::Positive,
        default: 0.7,
        description: "Reference length of the moment coefficients (l > 0)",
    };
    /// Gravity g.
    G = 14 => g {
        name: "g",
        flag: "g",
        unit: SiUnit::MPerS2,
        range: Range::Positive,
        default: G0,
        description: "Gravity (g > 0)",
    };
    /// Largest internal step Δt.
    DT = 15 => solver.dt {
        name: "dt",
        flag: "dt",
        unit: SiUnit::S,
        range: Range::Positive,
        default: 1e-3,
        description: "Largest internal step (dt > 0); each communication step is split into steps no larger than this",
    };
    /// Stopping tolerance of the fixed-point iteration for α.
    ALPHA_TOLERANCE = 16 => solver.iteration.tolerance {
        name: "alphaTolerance",
        flag: "alpha-tol",
        unit: SiUnit::Rad,
        range: Range::Positive,
        default: 1e-12,
        description: "Stopping tolerance of the fixed-point iteration for alpha, the error bound of eq. (22) (alphaTolerance > 0)",
        scope: Scope::Guidance,
    };
    /// Factor on the C_D0 column.
    CD0_FACTOR = 40 => factors.cd0 {
        name: "cd0Factor",
        flag: "cd0-factor",
        unit: SiUnit::One,
        default: 1.0,
        description: "Factor on the CD0 column of the aerodynamic table (dispersion, model error)",
    };
    /// Factor on the C_L^α column.
    CLA_FACTOR = 41 => factors.cla {
        name: "claFactor",
        flag: "cla-factor",
        unit: SiUnit::One,
        default: 1.0,
        description: "Factor on the CLa column of the aerodynamic table",
    };
    /// Factor on the C_L^β column.
    CLB_FACTOR = 42 => factors.clb {
        name: "clbFactor",
        flag: "clb-factor",
        unit: SiUnit::One,
        default: 1.0,
        description: "Factor on the CLb column of the aerodynamic table",
    };
    /// Factor on the C_m^α column.
    CMA_FACTOR = 43 => factors.cma {
        name: "cmaFactor",
        flag: "cma-factor",
        unit: SiUnit::One,
        default: 1.0,
        description: "Factor on the Cma column of the aerodynamic table",
    };
    /// Factor on the C_m^β column.
    CMB_FACTOR = 44 => factors.cmb {
        name: "cmbFactor",
        flag: "cmb-factor",
        unit: SiUnit::One,
        default: 1.0,
        description: "Factor on the Cmb column of the aerodynamic table",
    };
    /// Factor on the C_m^q column.
    CMQ_FACTOR = 45 => factors.cmq {
        name: "cmqFactor",
        flag: "cmq-factor",
        unit: SiUnit::One,
        default: 1.0,
        description: "Factor on the Cmq column of the aerodynamic table",
    };
    /// Factor on the J column.
    J_FACTOR = 46 => factors.j {
        name: "JFactor",
        flag: "j-factor",
        unit: SiUnit::One,
        range: Range::Positive,
        default: 1.0,
        description: "Factor on the J column of the mass table (JFactor > 0)",
    };
    /// Factor on the ξ column.
    XI_FACTOR = 47 => factors.xi {
        name: "xiFactor",
        flag: "xi-factor",
        unit: SiUnit::One,
        default: 1.0,
        description: "Factor on the xi column of the mass table",
    };
}

/// The Real parameter called `name`.
pub fn find(name: &str) -> Option<&'static Param> {
    REAL.iter().find(|p| p.name == name)
}

/// The largest Real parameter id, plus one.
const ID_END: usize = {
    let mut end = 0;
    let mut i = 0;
    while i < REAL.len() {
        if REAL[i].id as usize >= end {
            end = REAL[i].id as usize + 1;
        }
        i += 1;
    }
    end
};

/// Real parameter index by id, built at compile time.
const BY_ID: [u8; ID_END] = {
    let mut t = [u8::MAX; ID_END];
    let mut i = 0;
    while i < REAL.len() {
        let id = REAL[i].id as usize;
        assert!(t[id] == u8::MAX, "Real ids are unique");
        t[id] = i as u8;
        i += 1;
    }
    t
};

/// The Real parameter of id `id` (one indexed load).
#[inline]
pub fn by_id(id: u32) -> Option<&'static Param> {
    let i = *BY_ID.get(id as usize)?;
    REAL.get(i as usize)
}

mod choices;
pub use choices::{
    AERO_TABLE, ATMOSPHERE, ChoiceParam, EXAMPLE_AERO_CSV, EXAMPLE_MASS_CSV, EXAMPLE_MOTOR_ENG,
    EXAMPLE_PATH_CSV, EXAMPLE_WIND_CSV, MASS_TABLE, PATH_TABLE, TABLES, THRUST_TABLE, TableParam,
    WIND_TABLE,
};

// ----------------------------------------------------------- parameter groups

/// Launch conditions and the commanded line (SI units, radians).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Launch {
    /// Line angle above the horizontal θ, rad.
    pub theta: f64,
    /// Altitude at x = 0, h0, m.
    pub h0: f64,
    /// Initial distance along the line x0, m.
    pub x0: f64,
    /// Initial speed V0, m/s.
    pub v0: f64,
    /// Initial pitch rate q0 (α̇(0) on the line), rad/s.
    pub q0: f64,
    /// Initial pitch acceleration ε0 (α̈(0) on the line), rad/s².
    pub eps0: f64,
}

impl Launch {
    /// The paper's example: the registry's defaults (θ = 15°, h0 = 1000 m,
    /// V0 = 900 m/s, x0 = q0 = ε0 = 0).
    pub fn paper_example() -> Self {
        Launch {
            theta: THETA.default,
            h0: H0.default,
            x0: X0.default,
            v0: V0.default,
            q0: Q0.default,
            eps0: EPS0.default,
        }
    }

    /// Checks every parameter against its registry range; the error names
    /// the first one out of range.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        for (p, v) in [
            (&THETA, self.theta),
            (&H0, self.h0),
            (&X0, self.x0),
            (&V0, self.v0),
            (&Q0, self.q0),
            (&EPS0, self.eps0),
        ] {
            p.check(v, f64::NAN)?;
        }
        Ok(())
    }
}

/// The rocket's propulsion and mass parameters (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Initial mass m0, kg.
    pub m0: f64,
    /// Mass after burn-out m_f, kg.
    pub m_f: f64,
    /// Full thrust T0, N.
    pub thrust: f64,
    /// Burn time t_a (includes the tail-off), s.
    pub t_a: f64,
    /// Tail-off duration t_tr, s.
    pub t_tr: f64,
    /// Reference area S, m².
    pub area: f64,
    /// Reference length l of the moment coefficients, m.
    pub ref_length: f64,
}

impl VehicleParams {
    /// The paper's example rocket (section 6) with thrust `thrust` (N): the
    /// registry's defaults for the rest.
    pub fn paper_example(thrust: f64) -> Self {
        VehicleParams {
            m0: M0.default,
            m_f: M_F.default,
            thrust,
            t_a: T_A.default,
            t_tr: T_TR.default,
            area: S.default,
            ref_length: L.default,
        }
    }

    /// Checks every parameter against its registry range (m_f ≤ m0,
    /// t_tr ≤ t_a included); the error names the first one out of range.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        T0.check(self.thrust, f64::NAN)?;
        T_A.check(self.t_a, f64::NAN)?;
        T_TR.check(self.t_tr, self.t_a)?;
        M0.check(self.m0, f64::NAN)?;
        M_F.check(self.m_f, self.m0)?;
        S.check(self.area, f64::NAN)?;
        L.check(self.ref_length, f64::NAN)?;
        Ok(())
    }
}

/// How the solver steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverOptions {
    /// Largest internal step Δt, s.
    pub dt: f64,
    /// Each stretch's step count is multiplied by 2^refinement (the step
    /// halving uses it, so that successive grids nest exactly).
    pub refinement: u32,
    /// The fixed-point iteration's stopping rule and validity range.
    pub iteration: IterationOptions,
    /// Redo each step once with α at the stage times interpolated through the
    /// new α_i (off: extrapolated from the history only, as the paper).
    pub corrector: bool,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            dt: DT.default,
            refinement: 0,
            iteration: IterationOptions::default(),
            corrector: false,
        }
    }
}

impl SolverOptions {
    /// Checks the options (Δt and the tolerance against their registry
    /// ranges); the error names the first one out of range.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        DT.check(self.dt, f64::NAN)?;
        let it = &self.iteration;
        ALPHA_TOLERANCE.check(it.tolerance, f64::NAN)?;
        require(
            "alphaMax",
            it.alpha_max,
            it.alpha_max > 0.0 && it.alpha_max < 1.5,
            "0 < alpha_max < 1.5 rad",
        )?;
        require(
            "maxIterations",
            it.max_iterations as f64,
            it.max_iterations >= 1,
            "at least 1 iteration",
        )?;
        require(
            "refinement",
            self.refinement as f64,
            self.refinement <= 20,
            "at most 20 halvings",
        )?;
        Ok(())
    }
}

/// Stopping rule and validity range of the iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IterationOptions {
    /// Stop when the a-posteriori bound (22) `λ/(1−λ)|α_n − α_{n−1}|` is at most
    /// this, rad.
    pub tolerance: f64,
    /// Give up after this many iterations.
    pub max_iterations: u32,
    /// The declared validity range |α| < `alpha_max` of the method (the paper
    /// proves the contraction for |α| < 0.2 rad), rad.
    pub alpha_max: f64,
}

impl Default for IterationOptions {
    fn default() -> Self {
        IterationOptions {
            tolerance: ALPHA_TOLERANCE.default,
            max_iterations: 50,
            alpha_max: 0.2,
        }
    }
}

/// Multiplicative factors on table columns (dispersion studies, model
/// mismatch): each column of the aerodynamic or mass table is multiplied by its
/// factor before splining. All 1 by default. k_D, C_Dfd are not scaled.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Factors {
    /// On C_D0.
    pub cd0: f64,
    /// On C_L^α.
    pub cla: f64,
    /// On C_L^β.
    pub clb: f64,
    /// On C_m^α.
    pub cma: f64,
    /// On C_m^β.
    pub cmb: f64,
    /// On C_m^q.
    pub cmq: f64,
    /// On J.
    pub j: f64,
    /// On ξ.
    pub xi: f64,
}

impl Default for Factors {
    fn default() -> Self {
        Factors {
            cd0: 1.0,
            cla: 1.0,
            clb: 1.0,
            cma: 1.0,
            cmb: 1.0,
            cmq: 1.0,
            j: 1.0,
            xi: 1.0,
        }
    }
}

impl Factors {
    /// The tables with the factors applied; refused unless every factor is
    /// finite and the J factor positive.
    pub fn apply(
        &self,
        aero: &AeroTable,
        mass: &MassTable,
    ) -> Result<(AeroTable, MassTable), InvalidParameter> {
        for (p, v) in [
            (&CD0_FACTOR, self.cd0),
            (&CLA_FACTOR, self.cla),
            (&CLB_FACTOR, self.clb),
            (&CMA_FACTOR, self.cma),
            (&CMB_FACTOR, self.cmb),
            (&CMQ_FACTOR, self.cmq),
            (&J_FACTOR, self.j),
            (&XI_FACTOR, self.xi),
        ] {
            p.check(v, f64::NAN)?;
        }
        let mut a = aero.clone();
        for r in &mut a.rows {
            r[1] *= self.cd0;
            r[4] *= self.cla;
            r[5] *= self.clb;
            r[6] *= self.cma;
            r[7] *= self.cmb;
            r[8] *= self.cmq;
        }
        let mut m = mass.clone();
        for r in &mut m.rows {
            r[1] *= self.j;
            r[2] *= self.xi;
        }
        Ok((a, m))
    }
}

/// Every scalar parameter of a run, flat and in SI units (angles in rad): the
/// registry's [`REAL`] parameters and the [`ATMOSPHERE`] choice, plus the
/// solver settings no user-facing interface exposes (the refinement, the
/// iteration limits, the corrector pass).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// Line and initial state.
    pub launch: Launch,
    /// Rocket.
    pub vehicle: VehicleParams,
    /// Gravity, m/s².
    pub g: f64,
    /// Atmosphere model.
    pub atmosphere: Atmosphere,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Factors on the table columns.
    pub factors: Factors,
}

impl Default for Parameters {
    /// The registry's defaults: the paper's example with T0 = 23 000 N.
    fn default() -> Self {
        Parameters::paper_example(T0.default)
    }
}

impl Parameters {
    /// The paper's example (section 6) with thrust `thrust` (N), Δt = 1 ms:
    /// every other parameter at its registry default.
    pub fn paper_example(thrust: f64) -> Self {
        Parameters {
            launch: Launch::paper_example(),
            vehicle: VehicleParams::paper_example(thrust),
            g: G.default,
            atmosphere: ATMOSPHERE.default,
            // Δt and the tolerance at their registry defaults (SolverOptions'
            // and IterationOptions' own defaults are those).
            solver: SolverOptions::default(),
            factors: Factors::default(),
        }
    }

    /// The value of the Real parameter called `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        find(name).map(|p| (p.get)(self))
    }

    /// Sets the Real parameter called `name`; the error names the unknown one.
    pub fn set(&mut self, name: &str, v: f64) -> Result<(), UnknownParameter> {
        let p = find(name).ok_or_else(|| UnknownParameter(name.to_string()))?;
        (p.set)(self, v);
        Ok(())
    }

    /// Checks every Real parameter against its range, in the registry's
    /// order, then the solver's own settings; the error names the first one
    /// out of range.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        for p in &REAL {
            let bound = p
                .range
                .bound()
                .and_then(|b| self.get(b))
                .unwrap_or(f64::NAN);
            p.check((p.get)(self), bound)?;
        }
        self.solver.validate()
    }
}

#[cfg(test)]
mod tests;
