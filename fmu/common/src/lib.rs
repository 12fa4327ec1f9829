//! What the two rocket units share: the registry's parameters
//! ([`rocket_guidance::params`]) as FMI variables, generated at compile time
//! (names, units, descriptions, start values, value references), their values
//! in one instance ([`Rocket`]), table loading, the SI units and the
//! Atmosphere enumeration, and the encoding of the models' part of a
//! serialized state.
#![forbid(unsafe_code)]

mod error;
pub mod shared;

pub use error::RocketError;

use fmi_unit::description::{
    ArrayVariable, Causality::*, Dimension, Enumeration, Kind, UnitDefinition, Variability::*,
    Variable,
};
use rocket_guidance::atmosphere::Atmosphere;
use rocket_guidance::params::{
    self, ATMOSPHERE, Param, Parameters, REAL, Scope, TABLES, TableParam,
};
use rocket_guidance::tables::{
    self, AeroTable, EngHeader, MassTable, PathTable, Table, TableError, ThrustTable, WindTable,
};
use rocket_guidance::wind::WindProfile;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Value references of the registry's parameters (the Real parameters' ids,
/// the atmosphere's, the tables'), as constants for the units and their
/// tests: the registry's own [`rocket_guidance::params::ids`].
pub mod vr {
    pub use rocket_guidance::params::ids::*;
}

/// A Real with a unit.
pub const fn real(start: Option<f64>, unit: &'static str) -> Kind {
    Kind::Real {
        start,
        unit: Some(unit),
        display_unit: None,
        min: None,
        max: None,
    }
}

/// A Real of the registry's unit `u` (its display unit, if it has one).
pub const fn of_unit(start: Option<f64>, u: params::SiUnit) -> Kind {
    Kind::Real {
        start,
        unit: u.symbol(),
        display_unit: match u.display() {
            Some((d, _)) => Some(d),
            None => None,
        },
        min: None,
        max: None,
    }
}

// The helpers below describe a variable; its value reference comes from
// where it is declared (`fmi_unit::declare!` for a unit's own, the
// registry's id for a registry parameter).

/// A fixed parameter.
pub const fn param(name: &'static str, kind: Kind, description: &'static str) -> Variable {
    Variable {
        name,
        vr: 0,
        description,
        causality: Parameter,
        variability: Fixed,
        kind,
    }
}

/// An output (Real continuous, others discrete).
pub const fn output(name: &'static str, kind: Kind, description: &'static str) -> Variable {
    let variability = match kind {
        Kind::Real { .. } => Continuous,
        _ => Discrete,
    };
    Variable {
        name,
        vr: 0,
        description,
        causality: Output,
        variability,
        kind,
    }
}

/// An input.
pub const fn input(name: &'static str, kind: Kind, description: &'static str) -> Variable {
    Variable {
        name,
        vr: 0,
        description,
        causality: Input,
        variability: Continuous,
        kind,
    }
}

/// A registry parameter as a fixed FMI parameter, its range as `min` and
/// `max` ([`rocket_guidance::params::Range::bounds`]).
pub const fn real_parameter(p: &Param) -> Variable {
    let (min, max) = p.range.bounds();
    let kind = bounded(of_unit(Some(p.default), p.unit), min, max);
    Variable {
        vr: p.id,
        ..param(p.name, kind, p.description)
    }
}

/// The smallest positive double, 5e-324: the `min` of a variable that
/// must be > 0 (the nearest representable value inside the open bound).
pub const POSITIVE: f64 = f64::from_bits(1);

/// `kind` (a Real) bounded below by `min` and above by `max` (inclusive;
/// `None`: unbounded that side).
pub const fn bounded(kind: Kind, min: Option<f64>, max: Option<f64>) -> Kind {
    match kind {
        Kind::Real {
            start,
            unit,
            display_unit,
            ..
        } => Kind::Real {
            start,
            unit,
            display_unit,
            min,
            max,
        },
        other => other,
    }
}

const fn in_scope(p: &Param, unit: Scope) -> bool {
    matches!(p.scope, Scope::Both) || matches!(unit, Scope::Guidance)
}

/// How many parameters a unit of `scope` has: its Real parameters, the
/// atmosphere and the tables.
pub const fn parameter_count(scope: Scope) -> usize {
    let mut n = 1 + TABLES.len();
    let mut i = 0;
    while i < REAL.len() {
        if in_scope(&REAL[i], scope) {
            n += 1;
        }
        i += 1;
    }
    n
}

/// The parameters of a unit of `scope`, from the registry: the Real
/// parameters in id order, the atmosphere, the tables. `N` is
/// [`parameter_count`]`(scope)`.
pub const fn parameters<const N: usize>(scope: Scope) -> [Variable; N] {
    let mut out = [real_parameter(&REAL[0]); N];
    let mut n = 0;
    let mut i = 0;
    while i < REAL.len() {
        if in_scope(&REAL[i], scope) {
            out[n] = real_parameter(&REAL[i]);
            n += 1;
        }
        i += 1;
    }
    out[n] = Variable {
        vr: ATMOSPHERE.id,
        ..param(
            ATMOSPHERE.name,
            Kind::Enumeration {
                declared_type: ATMOSPHERE.type_name,
                start: Some(ATMOSPHERE.default.number()),
            },
            ATMOSPHERE.description,
        )
    };
    n += 1;
    let mut k = 0;
    while k < TABLES.len() {
        let t = &TABLES[k];
        out[n] = Variable {
            vr: t.id,
            ..param(
                t.name,
                Kind::String {
                    start: Some(t.start),
                },
                t.description,
            )
        };
        n += 1;
        k += 1;
    }
    assert!(n == N, "N is parameter_count(scope)");
    out
}

/// `a` then `b`, at compile time.
pub const fn concat<const A: usize, const B: usize, const C: usize>(
    a: [Variable; A],
    b: [Variable; B],
) -> [Variable; C] {
    assert!(A + B == C);
    let mut out = [a[0]; C];
    let mut i = 0;
    while i < A {
        out[i] = a[i];
        i += 1;
    }
    while i < C {
        out[i] = b[i - A];
        i += 1;
    }
    out
}

/// The SI units both units use: the registry's.
pub const UNITS: [UnitDefinition; params::SiUnit::ALL.len()] = {
    let mut out = [UnitDefinition {
        name: "",
        base: [0; 4],
        display: None,
    }; params::SiUnit::ALL.len()];
    let mut i = 0;
    while i < out.len() {
        let u = params::SiUnit::ALL[i];
        let b = u.base();
        out[i] = UnitDefinition {
            name: u.symbol().expect("every unit of SiUnit::ALL has a symbol"),
            base: [b[0] as i32, b[1] as i32, b[2] as i32, b[3] as i32],
            display: u.display(),
        };
        i += 1;
    }
    out
};

const ATMOSPHERE_ITEMS: [(&str, i32, &str); Atmosphere::ALL.len()] = {
    let mut out = [("", 0, ""); Atmosphere::ALL.len()];
    let mut i = 0;
    while i < out.len() {
        let m = Atmosphere::ALL[i];
        out[i] = (m.name(), m.number(), m.description());
        i += 1;
    }
    out
};

/// The Atmosphere enumeration: [`Atmosphere::ALL`].
pub const ATMOSPHERE_ENUM: Enumeration = Enumeration {
    name: ATMOSPHERE.type_name,
    items: &ATMOSPHERE_ITEMS,
};

/// The bundled aerodynamic table's columns (generated by build.rs).
mod bundled_aero {
    include!(concat!(env!("OUT_DIR"), "/aero_columns.rs"));
}

/// The value reference of `aero.n`, the number of rows of the aerodynamic
/// table given as FMI 3.0 arrays.
pub const AERO_N_VR: u32 = 300;
/// The value reference of `aero.mach`; the other columns follow in the
/// order of [`tables::AERO_HEADER`] (301 to 309).
pub const AERO_ARRAY_VR: u32 = 301;

/// `aero.n`: the aerodynamic table's rows, as a structural parameter.
pub const AERO_DIMENSIONS: [Dimension; 1] = [Dimension {
    name: "aero.n",
    vr: AERO_N_VR,
    description: "Rows of the aerodynamic table given as the aero.* arrays (FMI 3.0, set in configuration mode)",
    start: bundled_aero::ROWS,
    min: tables::MIN_ROWS as u64,
    max: 100_000,
}];

/// The aerodynamic table as nine FMI 3.0 arrays of `aero.n` values, one
/// per column; their start values are the bundled table. Setting any of
/// them makes the arrays the table (instead of `aeroTable`'s file), checked
/// at initialization as a file would be.
pub const AERO_ARRAYS: [ArrayVariable; 9] = {
    const DESCRIPTIONS: [&str; 9] = [
        "Aerodynamic table as arrays: Mach number (strictly increasing, >= 0)",
        "Aerodynamic table as arrays: zero-lift drag coefficient CD0",
        "Aerodynamic table as arrays: induced-drag factor kD, 1/rad",
        "Aerodynamic table as arrays: canard drag factor CDfd, 1/rad",
        "Aerodynamic table as arrays: lift slope CLa, 1/rad",
        "Aerodynamic table as arrays: canard lift slope CLb, 1/rad",
        "Aerodynamic table as arrays: moment slope Cma about F, 1/rad",
        "Aerodynamic table as arrays: canard moment slope Cmb about F, 1/rad",
        "Aerodynamic table as arrays: pitch damping Cmq, per unit q l/(2V)",
    ];
    const NAMES: [&str; 9] = [
        "aero.mach",
        "aero.CD0",
        "aero.kD",
        "aero.CDfd",
        "aero.CLa",
        "aero.CLb",
        "aero.Cma",
        "aero.Cmb",
        "aero.Cmq",
    ];
    let mut a = [ArrayVariable {
        name: "",
        vr: 0,
        description: "",
        dimension: AERO_N_VR,
        unit: None,
        start: &[],
    }; 9];
    let mut i = 0;
    while i < 9 {
        a[i].name = NAMES[i];
        a[i].vr = AERO_ARRAY_VR + i as u32;
        a[i].description = DESCRIPTIONS[i];
        a[i].start = bundled_aero::COLUMNS[i];
        i += 1;
    }
    a
};

/// The aerodynamic table as the FMI 3.0 arrays hold it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AeroArrays {
    /// `aero.n`.
    pub n: u64,
    /// The nine columns, each of `n` values (NaN where not yet set after
    /// `aero.n` changed).
    pub columns: [Vec<f64>; 9],
    /// Whether any array was set: then they are the table.
    pub used: bool,
}

impl Default for AeroArrays {
    fn default() -> Self {
        AeroArrays {
            n: bundled_aero::ROWS,
            columns: bundled_aero::COLUMNS.map(|c| c.to_vec()),
            used: false,
        }
    }
}

impl AeroArrays {
    /// The table they make, checked as a file would be; errors name the
    /// array variable.
    pub fn table(&self) -> Result<AeroTable, RocketError> {
        for (c, a) in self.columns.iter().zip(&AERO_ARRAYS) {
            if let Some(index) = c.iter().position(|x| x.is_nan()) {
                return Err(RocketError::ArrayValueUnset {
                    array: a.name,
                    index,
                    n: self.n,
                });
            }
        }
        let rows = (0..self.n as usize)
            .map(|i| std::array::from_fn(|c| self.columns[c][i]))
            .collect();
        let t = Table {
            source: "the aero.* arrays".to_string(),
            rows,
        };
        tables::check_aero(&t).map_err(RocketError::Arrays)?;
        Ok(t)
    }
}

/// The shared parameter values of one instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rocket {
    /// The registry's Real parameters and the atmosphere.
    pub params: Parameters,
    /// The table parameters' values, in the order of [`params::TABLES`]
    /// (aeroTable, massTable, pathTable, windTable; an empty pathTable: the
    /// straight line at theta; an empty windTable: still air).
    pub tables: [String; TABLES.len()],
    /// The aerodynamic table as FMI 3.0 arrays (used only once set).
    pub aero: AeroArrays,
}

impl Default for Rocket {
    fn default() -> Self {
        Rocket {
            params: Parameters::default(),
            tables: TABLES.map(|t| t.start.to_string()),
            aero: AeroArrays::default(),
        }
    }
}

/// The registry's Real parameter of value reference `r` in a unit of `scope`.
#[inline]
fn real_in(scope: Scope, r: u32) -> Option<&'static Param> {
    params::by_id(r).filter(|p| in_scope(p, scope))
}

impl Rocket {
    /// A registry Real parameter of a unit of `scope`, if `r` is one's value
    /// reference.
    #[inline]
    pub fn get_real(&self, scope: Scope, r: u32) -> Option<f64> {
        real_in(scope, r).map(|p| (p.get)(&self.params))
    }

    /// Sets a registry Real parameter of a unit of `scope`; false if `r` is
    /// not one.
    #[inline]
    pub fn set_real(&mut self, scope: Scope, r: u32, v: f64) -> bool {
        real_in(scope, r)
            .map(|p| (p.set)(&mut self.params, v))
            .is_some()
    }

    /// The atmosphere, if `r` is its value reference.
    pub fn get_integer(&self, r: u32) -> Option<i32> {
        (r == ATMOSPHERE.id).then(|| self.params.atmosphere.number())
    }

    /// Sets the atmosphere; false if `r` is not its value reference (the
    /// layer has checked that `v` is an item of the enumeration).
    pub fn set_integer(&mut self, r: u32, v: i32) -> bool {
        if r != ATMOSPHERE.id {
            return false;
        }
        if let Some(a) = Atmosphere::from_number(v) {
            self.params.atmosphere = a;
        }
        true
    }

    /// The value of the table parameter `t`.
    pub fn table(&self, t: &TableParam) -> &str {
        TABLES
            .iter()
            .position(|p| p.id == t.id)
            .map_or("", |i| &self.tables[i])
    }

    /// A table parameter.
    pub fn get_string(&self, r: u32) -> Option<&str> {
        let i = TABLES.iter().position(|t| t.id == r)?;
        Some(&self.tables[i])
    }

    /// Sets a table parameter; false if `r` is not one.
    pub fn set_string(&mut self, r: u32, v: &str) -> bool {
        match TABLES.iter().position(|t| t.id == r) {
            Some(i) => {
                v.clone_into(&mut self.tables[i]);
                true
            }
            None => false,
        }
    }

    /// The array dimension `vr`, if it is `aero.n`.
    pub fn dimension(&self, vr: u32) -> Option<u64> {
        (vr == AERO_N_VR).then_some(self.aero.n)
    }

    /// Sets `aero.n`: the arrays become `n` values each, not yet set
    /// (NaN), and are the table from now on. False if `vr` is not `aero.n`.
    pub fn set_dimension(&mut self, vr: u32, n: u64) -> bool {
        if vr != AERO_N_VR {
            return false;
        }
        if n != self.aero.n {
            self.aero.n = n;
            self.aero.columns = std::array::from_fn(|_| vec![f64::NAN; n as usize]);
            self.aero.used = true;
        }
        true
    }

    /// The array `vr`, if it is one of `aero.*`.
    pub fn real_array(&self, vr: u32) -> Option<&[f64]> {
        let i = vr.checked_sub(AERO_ARRAY_VR)? as usize;
        self.aero.columns.get(i).map(|c| c.as_slice())
    }

    /// Sets the array `vr` (the layer checked the length); the arrays are
    /// the table from now on. False if `vr` is not one of `aero.*`.
    pub fn set_real_array(&mut self, vr: u32, values: &[f64]) -> bool {
        let Some(c) = vr
            .checked_sub(AERO_ARRAY_VR)
            .and_then(|i| self.aero.columns.get_mut(i as usize))
        else {
            return false;
        };
        c.clear();
        c.extend_from_slice(values);
        self.aero.used = true;
        true
    }

    /// Loads both tables (relative paths against `resources`; the
    /// aerodynamic table from the `aero.*` arrays once they are set);
    /// errors name the parameter, the file and the problem.
    pub fn load_tables(
        &self,
        resources: Option<&Path>,
    ) -> Result<(AeroTable, MassTable), RocketError> {
        let (a, m) = (&params::AERO_TABLE, &params::MASS_TABLE);
        let aero = if self.aero.used {
            self.aero.table()?
        } else {
            tables::load_aero(&resolve(resources, a.name, self.table(a))?)
                .map_err(table_error(a))?
        };
        let mass = tables::load_mass(&resolve(resources, m.name, self.table(m))?)
            .map_err(table_error(m))?;
        Ok((aero, mass))
    }

    /// Loads the five tables (the path, the wind and the thrust curve only
    /// if one is given: empty is the straight line, still air, the law of
    /// T0, t_a and t_tr).
    pub fn load(&self, resources: Option<&Path>) -> Result<Tables, RocketError> {
        let (aero, mass) = self.load_tables(resources)?;
        let p = &params::PATH_TABLE;
        let path = if self.table(p).is_empty() {
            None
        } else {
            Some(
                tables::load_path(&resolve(resources, p.name, self.table(p))?)
                    .map_err(table_error(p))?,
            )
        };
        let w = &params::WIND_TABLE;
        let wind = if self.table(w).is_empty() {
            None
        } else {
            Some(
                tables::load_wind(&resolve(resources, w.name, self.table(w))?)
                    .map_err(table_error(w))?,
            )
        };
        let m = &params::THRUST_TABLE;
        let (thrust, motor) = if self.table(m).is_empty() {
            (None, None)
        } else {
            let (t, h) = tables::load_thrust(&resolve(resources, m.name, self.table(m))?)
                .map_err(table_error(m))?;
            (Some(t), h)
        };
        Ok(Tables {
            aero,
            mass,
            path,
            wind,
            thrust,
            motor,
        })
    }

    /// The model of these parameters on the given tables, in their wind;
    /// errors name the parameter or the table.
    pub fn build(&self, t: &Tables) -> Result<rocket_guidance::model::FlightModel, RocketError> {
        let path = match &t.path {
            None => rocket_guidance::path::Path::line(self.params.launch.theta),
            Some(t) => rocket_guidance::path::Path::from_table(t)
                .map_err(table_error(&params::PATH_TABLE))?,
        };
        let model = self
            .params
            .build_on(&t.aero, &t.mass, path)?
            .with_wind(t.wind_profile());
        Ok(match &t.thrust {
            None => model,
            Some(c) => model.with_thrust_curve(rocket_guidance::motor::ThrustCurve::new(c))?,
        })
    }

    /// What a user should know of the tables against the parameters: a
    /// motor file's propellant mass that disagrees with m0 − m_f by more
    /// than 1 %, the burn time a thrust curve sets in place of t_a.
    pub fn warnings(&self, t: &Tables) -> Vec<String> {
        t.thrust.as_ref().map_or_else(Vec::new, |c| {
            rocket_guidance::motor::warnings(&self.params.vehicle, c, t.motor.as_ref())
        })
    }
}

/// The error of a table file that does not load: the parameter's name
/// before the table's own message.
fn table_error(t: &'static TableParam) -> impl Fn(TableError) -> RocketError {
    |source| RocketError::Table {
        name: t.name,
        source,
    }
}

/// The tables an instance was built on.
#[derive(Debug, Clone, PartialEq)]
pub struct Tables {
    /// The aerodynamic table.
    pub aero: AeroTable,
    /// The mass-properties table.
    pub mass: MassTable,
    /// The path table, if the path is not the straight line.
    pub path: Option<PathTable>,
    /// The wind table, if the air is not still.
    pub wind: Option<WindTable>,
    /// The thrust curve, if a motor's replaces the law of T0, t_a, t_tr.
    pub thrust: Option<ThrustTable>,
    /// The motor file's header, if the curve came from a RASP file (not
    /// saved: it serves the warnings at initialization).
    pub motor: Option<EngHeader>,
}

/// [`Tables`] as plain data, for serialized states.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SavedTables {
    aero: (String, Vec<Vec<f64>>),
    mass: (String, Vec<Vec<f64>>),
    path: Option<(String, Vec<Vec<f64>>)>,
    wind: Option<(String, Vec<Vec<f64>>)>,
    thrust: Option<(String, Vec<Vec<f64>>)>,
}

impl Tables {
    /// The wind profile of the wind table (still air without one).
    pub fn wind_profile(&self) -> WindProfile {
        self.wind
            .as_ref()
            .map_or_else(WindProfile::still, WindProfile::new)
    }

    /// As plain data.
    pub fn save(&self) -> SavedTables {
        SavedTables {
            aero: table_out(&self.aero),
            mass: table_out(&self.mass),
            path: self.path.as_ref().map(table_out),
            wind: self.wind.as_ref().map(table_out),
            thrust: self.thrust.as_ref().map(table_out),
        }
    }

    /// From plain data, each table checked as a file would be (a state from
    /// outside is untrusted input).
    pub fn restore(t: SavedTables) -> Result<Self, RocketError> {
        Ok(Tables {
            aero: aero_in(t.aero)?,
            mass: mass_in(t.mass)?,
            path: t.path.map(path_in).transpose()?,
            wind: t.wind.map(wind_in).transpose()?,
            thrust: t.thrust.map(thrust_in).transpose()?,
            motor: None,
        })
    }

    /// Where each table came from, for the log.
    pub fn sources(&self) -> String {
        let mut s = format!("{}, {}", self.aero.source, self.mass.source);
        if let Some(p) = &self.path {
            s += &format!(", {}", p.source);
        }
        if let Some(w) = &self.wind {
            s += &format!(", {}", w.source);
        }
        if let Some(t) = &self.thrust {
            s += &format!(", {}", t.source);
        }
        s
    }
}

/// A table path: absolute as given, relative to the resources directory otherwise.
pub fn resolve(
    resources: Option<&Path>,
    name: &'static str,
    path: &str,
) -> Result<PathBuf, RocketError> {
    let p = Path::new(path);
    if path.is_empty() {
        return Err(RocketError::EmptyTable { name });
    }
    if p.is_absolute() {
        return Ok(p.to_path_buf());
    }
    match resources {
        Some(r) => Ok(r.join(p)),
        None => Err(RocketError::RelativeTable {
            name,
            path: path.to_string(),
        }),
    }
}

/// A table as plain data, for serialized states.
pub fn table_out<const N: usize>(t: &Table<N>) -> (String, Vec<Vec<f64>>) {
    (
        t.source.clone(),
        t.rows.iter().map(|r| r.to_vec()).collect(),
    )
}

/// The inverse of [`table_out`] for an aerodynamic table, checked as a file
/// would be (a state from outside is untrusted input).
pub fn aero_in(t: (String, Vec<Vec<f64>>)) -> Result<AeroTable, RocketError> {
    let t = table_in(t)?;
    tables::check_aero(&t).map_err(saved("aerodynamic"))?;
    Ok(t)
}

/// The error of a saved table the rules refuse.
fn saved(kind: &'static str) -> impl Fn(TableError) -> RocketError {
    move |source| RocketError::SavedTable { kind, source }
}

/// The inverse of [`table_out`] for a path table, checked as a file would be.
pub fn path_in(t: (String, Vec<Vec<f64>>)) -> Result<PathTable, RocketError> {
    let t = table_in(t)?;
    tables::check_path(&t).map_err(saved("path"))?;
    Ok(t)
}

/// The inverse of [`table_out`] for a wind table, checked as a file would be.
pub fn wind_in(t: (String, Vec<Vec<f64>>)) -> Result<WindTable, RocketError> {
    let t = table_in(t)?;
    tables::check_wind(&t).map_err(saved("wind"))?;
    Ok(t)
}

/// The inverse of [`table_out`] for a thrust curve, checked as a file would be.
pub fn thrust_in(t: (String, Vec<Vec<f64>>)) -> Result<ThrustTable, RocketError> {
    let t = table_in(t)?;
    tables::check_thrust(&t).map_err(saved("thrust"))?;
    Ok(t)
}

/// The inverse of [`table_out`] for a mass table, checked as a file would be.
pub fn mass_in(t: (String, Vec<Vec<f64>>)) -> Result<MassTable, RocketError> {
    let t = table_in(t)?;
    tables::check_mass(&t).map_err(saved("mass"))?;
    Ok(t)
}

fn table_in<const N: usize>(
    (source, rows): (String, Vec<Vec<f64>>),
) -> Result<Table<N>, RocketError> {
    let rows = rows
        .into_iter()
        .map(|r| <[f64; N]>::try_from(r).map_err(|_| RocketError::SavedRowWidth(source.clone())))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Table { source, rows })
}

/// The bundled tables, for packaging into `resources/`: (file name, text).
pub fn bundled_tables() -> [(&'static str, &'static str); TABLES.len()] {
    TABLES.map(|t| (t.resource, t.bundled))
}

/// The models' part of a serialized state: postcard's compact encoding of
/// plain data (the layer's envelope adds the version, the unit, the GUID and
/// a CRC-32).
pub fn encode<T: Serialize>(value: &T) -> Vec<u8> {
    postcard::to_allocvec(value).expect("plain data encodes")
}

/// The inverse of [`encode`]; refuses bytes that do not decode, or that
/// decode with bytes left over.
pub fn decode<'a, T: Deserialize<'a>>(bytes: &'a [u8]) -> Result<T, RocketError> {
    let (value, rest) = postcard::take_from_bytes(bytes)?;
    if !rest.is_empty() {
        return Err(RocketError::TrailingBytes(rest.len()));
    }
    Ok(value)
}

#[cfg(test)]
mod tests;
