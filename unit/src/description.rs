//! The unit's description as data, independent of the FMI version.
//!
//! A unit declares its variables once ([`ModelInfo`]); both layers write their
//! `modelDescription.xml` from it (`fmi_export::fmi2::description` and
//! `fmi_export::fmi3::description`), check value references and the set rules
//! against it, and take the GUID (FMI 3.0's instantiation token) from it, so
//! the binaries and the two XML files cannot disagree.
use crate::error::DescriptionError;
use sha2::{Digest, Sha256};
use std::sync::OnceLock;

/// The log category of errors; every unit declares it, and its messages
/// always reach the importer.
pub const LOG_ERROR: &str = "logStatusError";
/// The log category of warnings; every unit declares it.
pub const LOG_WARNING: &str = "logStatusWarning";
/// The log category of discarded steps and unavailable statuses; every unit
/// declares it.
pub const LOG_DISCARD: &str = "logStatusDiscard";

/// Causality (the same three in FMI 2.0 and 3.0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before the run.
    Parameter,
    /// Set by the master at communication points.
    Input,
    /// Read by the master.
    Output,
}

impl Causality {
    /// The attribute's value in both versions' XML.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// Variability (the same in FMI 2.0 and 3.0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// Changes only at communication points (Integer, Enumeration outputs).
    Discrete,
    /// Changes continuously (Real).
    Continuous,
}

impl Variability {
    /// The attribute's value in both versions' XML.
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// The type, start value and attributes of a variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A Real with its SI unit (and display unit) and optional start.
    Real {
        /// Start value (parameters and inputs).
        start: Option<f64>,
        /// Unit name from [`ModelInfo::units`].
        unit: Option<&'static str>,
        /// Display unit (e.g. `deg` for a `rad` variable).
        display_unit: Option<&'static str>,
        /// The smallest value allowed (`min`), if bounded below: an open
        /// bound is the nearest representable value inside it.
        min: Option<f64>,
        /// The largest value allowed (`max`), if bounded above.
        max: Option<f64>,
    },
    /// An Integer.
    Integer {
        /// Start value.
        start: Option<i32>,
    },
    /// An Enumeration of a type in [`ModelInfo::enumerations`], accessed as Integer.
    Enumeration {
        /// The type's name.
        declared_type: &'static str,
        /// Start value.
        start: Option<i32>,
    },
    /// A String.
    String {
        /// Start value.
        start: Option<&'static str>,
    },
    /// A Boolean.
    Boolean {
        /// Start value.
        start: Option<bool>,
    },
}

/// The four FMI base types, for access checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    /// Real (FMI 3.0: Float64).
    Real,
    /// Integer and Enumeration (FMI 3.0: Int32, and Int64 for enumerations).
    Integer,
    /// Boolean.
    Boolean,
    /// String.
    String,
}

impl BaseType {
    /// The type's name as in the standard.
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

/// One scalar variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// Name (flat naming convention).
    pub name: &'static str,
    /// Value reference, unique per base type.
    pub vr: u32,
    /// One sentence for the user.
    pub description: &'static str,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Type and attributes.
    pub kind: Kind,
}

impl Variable {
    /// The base type the variable is accessed as.
    pub fn base_type(&self) -> BaseType {
        match self.kind {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } | Kind::Enumeration { .. } => BaseType::Integer,
            Kind::String { .. } => BaseType::String,
            Kind::Boolean { .. } => BaseType::Boolean,
        }
    }

    /// The `initial` attribute: `exact` for parameters, `calculated` for
    /// outputs, none for inputs.
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Output => Some("calculated"),
            Causality::Input => None,
        }
    }
}

/// A structural parameter that is an array's length (FMI 3.0's `UInt64`
/// with causality `structuralParameter`, set in configuration mode only).
/// FMI 2.0 has no arrays: its description leaves these out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dimension {
    /// Name.
    pub name: &'static str,
    /// Value reference, unique across all variables.
    pub vr: u32,
    /// One sentence for the user.
    pub description: &'static str,
    /// Start value.
    pub start: u64,
    /// Smallest value accepted.
    pub min: u64,
    /// Largest value accepted (the arrays are allocated at this length).
    pub max: u64,
}

/// A fixed Real parameter that is an array (FMI 3.0's `Float64` with a
/// `<Dimension>`), its length the value of a [`Dimension`]. FMI 2.0 has no
/// arrays: its description leaves these out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArrayVariable {
    /// Name.
    pub name: &'static str,
    /// Value reference, unique across all variables.
    pub vr: u32,
    /// One sentence for the user.
    pub description: &'static str,
    /// The value reference of the [`Dimension`] giving its length.
    pub dimension: u32,
    /// Unit name from [`ModelInfo::units`], if it has one.
    pub unit: Option<&'static str>,
    /// Start values: as many as the dimension's start.
    pub start: &'static [f64],
}

/// A unit: its name, its SI base-unit exponents and an optional display unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDefinition {
    /// Name, e.g. `m/s`.
    pub name: &'static str,
    /// Exponents of (kg, m, s, rad).
    pub base: [i32; 4],
    /// A display unit: (name, factor), value_display = factor · value.
    pub display: Option<(&'static str, f64)>,
}

/// An enumeration type: name and (item, value) pairs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Enumeration {
    /// Type name.
    pub name: &'static str,
    /// Items with their values and descriptions.
    pub items: &'static [(&'static str, i32, &'static str)],
}

/// The GUID of a description, computed on first use and kept (38 ASCII
/// bytes in place: no allocation that outlives the call).
#[derive(Debug, Default)]
pub struct GuidCache(OnceLock<[u8; 38]>);

impl GuidCache {
    /// Empty: the GUID is computed on first use.
    pub const fn new() -> Self {
        GuidCache(OnceLock::new())
    }
}

impl Clone for GuidCache {
    /// An empty cache: a cloned description may be changed before use.
    fn clone(&self) -> Self {
        GuidCache::new()
    }
}

impl PartialEq for GuidCache {
    /// Caches compare equal: they hold what the descriptions determine.
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Everything `modelDescription.xml` says.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// modelName and modelIdentifier.
    pub model_identifier: &'static str,
    /// One paragraph.
    pub description: &'static str,
    /// Version of the unit.
    pub version: &'static str,
    /// Log categories and their descriptions; [`LOG_ERROR`], [`LOG_WARNING`]
    /// and [`LOG_DISCARD`] among them ([`ModelInfo::check`]).
    pub log_categories: &'static [(&'static str, &'static str)],
    /// Default experiment (start, stop, step), s.
    pub default_experiment: (f64, f64, f64),
    /// Units.
    pub units: &'static [UnitDefinition],
    /// Enumeration types.
    pub enumerations: &'static [Enumeration],
    /// Variables, in the order of `<ModelVariables>`.
    pub variables: &'static [Variable],
    /// Array lengths, for [`ModelInfo::arrays`] (FMI 3.0 only).
    pub dimensions: &'static [Dimension],
    /// Array parameters (FMI 3.0 only), after the variables in `<ModelVariables>`.
    pub arrays: &'static [ArrayVariable],
    /// HTML paragraphs for `documentation/index.html`: the method, the
    /// conventions, what the inputs do.
    pub about_html: &'static str,
    /// `maxOutputDerivativeOrder` (0: output derivatives refused).
    pub max_output_derivative_order: u32,
    /// `canInterpolateInputs` (FMI 2.0 only; false: fmi2SetRealInputDerivatives refused).
    pub can_interpolate_inputs: bool,
    /// The inputs the importer may set during an FMI 3.0 intermediate update
    /// (at the points of [`crate::Model::intermediate_points`]); not empty:
    /// `providesIntermediateUpdate="true"`.
    pub intermediate_update: &'static [u32],
    /// The GUID, once computed: write `GuidCache::new()`.
    pub guid_cache: GuidCache,
}

impl ModelInfo {
    /// The variable with value reference `vr` of base type `ty`.
    pub fn variable(&self, ty: BaseType, vr: u32) -> Option<&'static Variable> {
        self.variables
            .iter()
            .find(|v| v.vr == vr && v.base_type() == ty)
    }

    /// Any variable with value reference `vr` (for messages).
    pub fn any_variable(&self, vr: u32) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.vr == vr)
    }

    /// The GUID, which is also FMI 3.0's instantiation token: a hash
    /// (SHA-256, first 16 bytes) of everything the description says, so it
    /// changes whenever the variables, units or flags do, and both
    /// versions' descriptions of a unit carry the same one. Computed once per
    /// description.
    pub fn guid(&self) -> &str {
        let bytes = self.guid_cache.0.get_or_init(|| {
            let h = Sha256::digest(self.canonical_text().as_bytes());
            let hex: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
            let g = format!(
                "{{{}-{}-{}-{}-{}}}",
                &hex[0..8],
                &hex[8..12],
                &hex[12..16],
                &hex[16..20],
                &hex[20..32]
            );
            g.as_bytes().try_into().expect("a GUID is 38 ASCII bytes")
        });
        std::str::from_utf8(bytes).expect("a GUID is ASCII")
    }

    /// Every field but the cache, in Rust's debug notation (numbers in their
    /// shortest exact form): the text the GUID hashes.
    fn canonical_text(&self) -> String {
        format!(
            "fmi-unit description 1\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}\n{:?}",
            self.model_identifier,
            self.description,
            self.version,
            self.log_categories,
            self.default_experiment,
            self.units,
            self.enumerations,
            self.variables,
            self.dimensions,
            self.arrays,
            self.about_html,
            self.max_output_derivative_order,
            self.can_interpolate_inputs,
            self.intermediate_update,
        )
    }

    /// Why `x` cannot be the value of the enumeration variable `v` (not one
    /// of its type's items; the message lists them), or `None` when it can
    /// or `v` is no enumeration.
    pub fn enumeration_error(&self, v: &Variable, x: i32) -> Option<String> {
        let Kind::Enumeration { declared_type, .. } = v.kind else {
            return None;
        };
        let items = self
            .enumerations
            .iter()
            .find(|e| e.name == declared_type)
            .map_or(&[][..], |e| e.items);
        if items.iter().any(|(_, value, _)| *value == x) {
            return None;
        }
        let allowed: Vec<String> = items
            .iter()
            .map(|(n, val, _)| format!("{val} ({n})"))
            .collect();
        Some(format!(
            "{} = {x} is not an item of {declared_type}: allowed {}",
            v.name,
            allowed.join(", ")
        ))
    }

    /// Whether the description is consistent: the three standard log
    /// categories declared, value references unique across all variables and
    /// not 0 (FMI 3.0's rules, stricter than 2.0's), every
    /// unit and enumeration a variable uses declared, and every start value
    /// of an enumeration one of its items. Each unit's tests call it.
    pub fn check(&self) -> Result<(), DescriptionError> {
        use DescriptionError as E;
        let unit = self.model_identifier;
        let mut names: Vec<(&str, u32)> = self.variables.iter().map(|v| (v.name, v.vr)).collect();
        names.extend(self.dimensions.iter().map(|d| (d.name, d.vr)));
        names.extend(self.arrays.iter().map(|a| (a.name, a.vr)));
        // FMI 2.0 asks for one value reference per variable of a type, FMI
        // 3.0 for one across all types (arrays and their lengths included):
        // kept to the latter.
        for (i, a) in names.iter().enumerate() {
            for b in &names[i + 1..] {
                if a.0 == b.0 {
                    return Err(E::DuplicateName { unit, name: a.0 });
                }
                if a.1 == b.1 {
                    return Err(E::SharedValueReference {
                        unit,
                        a: a.0,
                        b: b.0,
                        vr: a.1,
                    });
                }
            }
        }
        if let Some(v) = self
            .variables
            .iter()
            .find(|v| v.causality == Causality::Parameter && v.variability != Variability::Fixed)
        {
            return Err(E::TunableParameter { unit, name: v.name });
        }
        for vr in self.intermediate_update {
            if !self
                .variables
                .iter()
                .any(|v| v.vr == *vr && v.causality == Causality::Input)
            {
                return Err(E::IntermediateNotInput { unit, vr: *vr });
            }
        }
        for a in self.arrays {
            let Some(d) = self.dimensions.iter().find(|d| d.vr == a.dimension) else {
                return Err(E::NoDimension {
                    unit,
                    array: a.name,
                    dimension: a.dimension,
                });
            };
            if !(d.min..=d.max).contains(&d.start) {
                return Err(E::DimensionStart {
                    unit,
                    name: d.name,
                    min: d.min,
                    max: d.max,
                });
            }
            if a.start.len() as u64 != d.start {
                return Err(E::ArrayStart {
                    unit,
                    array: a.name,
                    len: a.start.len(),
                    dimension: d.name,
                    start: d.start,
                });
            }
            if let Some(u) = a.unit
                && !self.units.iter().any(|x| x.name == u)
            {
                return Err(E::UndeclaredUnit {
                    unit,
                    variable: a.name,
                    si: u,
                });
            }
        }
        for c in [LOG_ERROR, LOG_WARNING, LOG_DISCARD] {
            if !self.log_categories.iter().any(|(n, _)| *n == c) {
                return Err(E::MissingCategory { unit, category: c });
            }
        }
        for a in self.variables {
            if a.vr == 0 {
                return Err(E::ValueReferenceZero {
                    unit,
                    variable: a.name,
                });
            }
            match a.kind {
                Kind::Real { unit: Some(u), .. } if !self.units.iter().any(|x| x.name == u) => {
                    return Err(E::UndeclaredUnit {
                        unit,
                        variable: a.name,
                        si: u,
                    });
                }
                Kind::Enumeration {
                    declared_type,
                    start,
                } => {
                    let Some(e) = self.enumerations.iter().find(|e| e.name == declared_type) else {
                        return Err(E::UndeclaredType {
                            unit,
                            variable: a.name,
                            declared_type,
                        });
                    };
                    if let Some(s) = start
                        && !e.items.iter().any(|(_, v, _)| *v == s)
                    {
                        return Err(E::StartNotAnItem {
                            unit,
                            variable: a.name,
                            start: s,
                        });
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }
}

fn html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `documentation/index.html`: what the unit does, its variables and conventions.
impl ModelInfo {
    /// `documentation/index.html`: what the unit does, its variables and
    /// enumerations, after the unit's own [`ModelInfo::about_html`].
    pub fn documentation(&self) -> String {
        let info = self;
        let about = info.about_html;
        let mut rows = String::new();
        for v in info.variables {
            let (ty, unit, start) = match v.kind {
                Kind::Real {
                    start,
                    unit,
                    display_unit,
                    ..
                } => (
                    "Real",
                    format!(
                        "{}{}",
                        unit.unwrap_or(""),
                        display_unit
                            .map(|d| format!(" (display {d})"))
                            .unwrap_or_default()
                    ),
                    start.map(|s| format!("{s}")).unwrap_or_default(),
                ),
                Kind::Integer { start } => (
                    "Integer",
                    String::new(),
                    start.map(|s| s.to_string()).unwrap_or_default(),
                ),
                Kind::Enumeration {
                    declared_type,
                    start,
                } => (
                    declared_type,
                    String::new(),
                    start.map(|s| s.to_string()).unwrap_or_default(),
                ),
                Kind::String { start } => {
                    ("String", String::new(), start.unwrap_or("").to_string())
                }
                Kind::Boolean { start } => (
                    "Boolean",
                    String::new(),
                    start.map(|s| s.to_string()).unwrap_or_default(),
                ),
            };
            let causality = match v.causality {
                Causality::Parameter => "parameter",
                Causality::Input => "input",
                Causality::Output => "output",
            };
            let variability = match v.variability {
                Variability::Fixed => "fixed",
                Variability::Discrete => "discrete",
                Variability::Continuous => "continuous",
            };
            rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{causality}</td><td>{variability}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name, v.vr, ty, html(&unit), html(&start), html(v.description)
        ));
        }
        let enums: String = info
            .enumerations
            .iter()
            .map(|e| {
                let items: Vec<String> = e
                    .items
                    .iter()
                    .map(|(n, v, d)| format!("{v} = <code>{n}</code> ({})", html(d)))
                    .collect();
                format!("<li><b>{}</b>: {}</li>", e.name, items.join("; "))
            })
            .collect();
        format!(
            r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{id}</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto;line-height:1.4}}td,th{{border-bottom:1px solid #ccc;padding:.2em .5em;text-align:left;vertical-align:top}}table{{border-collapse:collapse}}</style>
</head><body>
<h1>{id}</h1>
<p>{desc}</p>
{about}
<h2>Variables</h2>
<table><tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
<h2>Enumerations</h2><ul>{enums}</ul>
</body></html>
"#,
            id = info.model_identifier,
            desc = html(info.description),
            about = about,
        )
    }
}
