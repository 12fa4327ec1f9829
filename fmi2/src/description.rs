//! The model's description as data, and `modelDescription.xml` written from it.
//!
//! A unit declares its variables once ([`ModelInfo`]); the XML, the GUID, the
//! value-reference checks and the set/get rules of the layer all come from that
//! one table, so the binary and the XML cannot disagree.

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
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

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before the run.
    Parameter,
    /// Set by the master at communication points.
    Input,
    /// Read by the master.
    Output,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// Changes only at communication points (Integer, Enumeration outputs).
    Discrete,
    /// Changes continuously (Real).
    Continuous,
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
}

/// The four FMI base types, for access checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    /// fmi2GetReal / fmi2SetReal.
    Real,
    /// fmi2GetInteger / fmi2SetInteger (Integer and Enumeration).
    Integer,
    /// fmi2GetBoolean / fmi2SetBoolean.
    Boolean,
    /// fmi2GetString / fmi2SetString.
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

/// A unit: its name, its SI base-unit exponents and an optional display unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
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
    pub units: &'static [Unit],
    /// Enumeration types.
    pub enumerations: &'static [Enumeration],
    /// Variables, in the order of `<ModelVariables>`.
    pub variables: &'static [Variable],
    /// HTML paragraphs for `documentation/index.html`: the method, the
    /// conventions, what the inputs do.
    pub about_html: &'static str,
    /// `maxOutputDerivativeOrder` (0: fmi2GetRealOutputDerivatives refused).
    pub max_output_derivative_order: u32,
    /// `canInterpolateInputs` (false: fmi2SetRealInputDerivatives refused).
    pub can_interpolate_inputs: bool,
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

    /// The GUID: derived from the description itself (SHA-256 of the XML
    /// written with a placeholder GUID), so it changes whenever the variables
    /// do. Computed once per description.
    pub fn guid(&self) -> &str {
        let bytes = self.guid_cache.0.get_or_init(|| {
            let xml = self.xml_with_guid("{00000000-0000-0000-0000-000000000000}");
            let h = Sha256::digest(xml.as_bytes());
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

    /// Whether the description is consistent: the three standard log
    /// categories declared, value references unique across all variables and
    /// not 0 (FMI 3.0's rules, stricter than 2.0's), every
    /// unit and enumeration a variable uses declared, and every start value
    /// of an enumeration one of its items. Each unit's tests call it.
    pub fn check(&self) -> Result<(), String> {
        let id = self.model_identifier;
        for c in [LOG_ERROR, LOG_WARNING, LOG_DISCARD] {
            if !self.log_categories.iter().any(|(n, _)| *n == c) {
                return Err(format!("{id}: the log category {c} is not declared"));
            }
        }
        for (i, a) in self.variables.iter().enumerate() {
            for b in &self.variables[i + 1..] {
                if a.name == b.name {
                    return Err(format!("{id}: two variables are called {}", a.name));
                }
                // FMI 2.0 asks for one value reference per variable of a
                // type, FMI 3.0 for one across all types: kept to the latter.
                if a.vr == b.vr {
                    return Err(format!(
                        "{id}: {} and {} share the value reference {}",
                        a.name, b.name, a.vr
                    ));
                }
            }
            if a.vr == 0 {
                return Err(format!(
                    "{id}: {} has the value reference 0, kept for FMI 3.0's independent variable (time)",
                    a.name
                ));
            }
            match a.kind {
                Kind::Real { unit: Some(u), .. } if !self.units.iter().any(|x| x.name == u) => {
                    return Err(format!("{id}: {} has the undeclared unit {u}", a.name));
                }
                Kind::Enumeration {
                    declared_type,
                    start,
                } => {
                    let Some(e) = self.enumerations.iter().find(|e| e.name == declared_type) else {
                        return Err(format!(
                            "{id}: {} has the undeclared type {declared_type}",
                            a.name
                        ));
                    };
                    if let Some(s) = start
                        && !e.items.iter().any(|(_, v, _)| *v == s)
                    {
                        return Err(format!("{id}: {} starts at {s}, not an item", a.name));
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// `modelDescription.xml`.
    pub fn model_description(&self) -> String {
        self.xml_with_guid(self.guid())
    }

    fn xml_with_guid(&self, guid: &str) -> String {
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        let r = (|| -> std::io::Result<()> {
            w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
            let mut root = BytesStart::new("fmiModelDescription");
            root.push_attribute(("fmiVersion", "2.0"));
            root.push_attribute(("modelName", self.model_identifier));
            root.push_attribute(("guid", guid));
            root.push_attribute(("description", self.description));
            root.push_attribute(("version", self.version));
            root.push_attribute(("generationTool", "fmi2-slave (rocket-guidance workspace)"));
            root.push_attribute(("variableNamingConvention", "flat"));
            root.push_attribute(("numberOfEventIndicators", "0"));
            w.write_event(Event::Start(root))?;

            let mut cs = BytesStart::new("CoSimulation");
            let order = self.max_output_derivative_order.to_string();
            for (k, v) in [
                ("modelIdentifier", self.model_identifier),
                ("needsExecutionTool", "false"),
                ("canHandleVariableCommunicationStepSize", "true"),
                (
                    "canInterpolateInputs",
                    if self.can_interpolate_inputs {
                        "true"
                    } else {
                        "false"
                    },
                ),
                ("maxOutputDerivativeOrder", order.as_str()),
                ("canRunAsynchronuously", "false"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", "false"),
            ] {
                cs.push_attribute((k, v));
            }
            w.write_event(Event::Empty(cs))?;

            if !self.units.is_empty() {
                w.write_event(Event::Start(BytesStart::new("UnitDefinitions")))?;
                for u in self.units {
                    let mut e = BytesStart::new("Unit");
                    e.push_attribute(("name", u.name));
                    w.write_event(Event::Start(e))?;
                    let mut b = BytesStart::new("BaseUnit");
                    for (name, exp) in ["kg", "m", "s", "rad"].iter().zip(u.base) {
                        if exp != 0 {
                            b.push_attribute((*name, exp.to_string().as_str()));
                        }
                    }
                    w.write_event(Event::Empty(b))?;
                    if let Some((name, factor)) = u.display {
                        let mut d = BytesStart::new("DisplayUnit");
                        d.push_attribute(("name", name));
                        d.push_attribute(("factor", format!("{factor:?}").as_str()));
                        w.write_event(Event::Empty(d))?;
                    }
                    w.write_event(Event::End(BytesEnd::new("Unit")))?;
                }
                w.write_event(Event::End(BytesEnd::new("UnitDefinitions")))?;
            }

            if !self.enumerations.is_empty() {
                w.write_event(Event::Start(BytesStart::new("TypeDefinitions")))?;
                for en in self.enumerations {
                    let mut st = BytesStart::new("SimpleType");
                    st.push_attribute(("name", en.name));
                    w.write_event(Event::Start(st))?;
                    w.write_event(Event::Start(BytesStart::new("Enumeration")))?;
                    for (item, value, desc) in en.items {
                        let mut i = BytesStart::new("Item");
                        i.push_attribute(("name", *item));
                        i.push_attribute(("value", value.to_string().as_str()));
                        i.push_attribute(("description", *desc));
                        w.write_event(Event::Empty(i))?;
                    }
                    w.write_event(Event::End(BytesEnd::new("Enumeration")))?;
                    w.write_event(Event::End(BytesEnd::new("SimpleType")))?;
                }
                w.write_event(Event::End(BytesEnd::new("TypeDefinitions")))?;
            }

            w.write_event(Event::Start(BytesStart::new("LogCategories")))?;
            for (name, desc) in self.log_categories {
                let mut c = BytesStart::new("Category");
                c.push_attribute(("name", *name));
                c.push_attribute(("description", *desc));
                w.write_event(Event::Empty(c))?;
            }
            w.write_event(Event::End(BytesEnd::new("LogCategories")))?;

            let (start, stop, step) = self.default_experiment;
            let mut de = BytesStart::new("DefaultExperiment");
            de.push_attribute(("startTime", format!("{start:?}").trim_end_matches(".0")));
            de.push_attribute(("stopTime", format!("{stop:?}").trim_end_matches(".0")));
            de.push_attribute(("stepSize", format!("{step:?}").as_str()));
            w.write_event(Event::Empty(de))?;

            w.write_event(Event::Start(BytesStart::new("ModelVariables")))?;
            for (i, v) in self.variables.iter().enumerate() {
                w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
                    " index {} ",
                    i + 1
                ))))?;
                let mut sv = BytesStart::new("ScalarVariable");
                sv.push_attribute(("name", v.name));
                sv.push_attribute(("valueReference", v.vr.to_string().as_str()));
                sv.push_attribute(("description", v.description));
                sv.push_attribute((
                    "causality",
                    match v.causality {
                        Causality::Parameter => "parameter",
                        Causality::Input => "input",
                        Causality::Output => "output",
                    },
                ));
                sv.push_attribute((
                    "variability",
                    match v.variability {
                        Variability::Fixed => "fixed",
                        Variability::Discrete => "discrete",
                        Variability::Continuous => "continuous",
                    },
                ));
                if let Some(init) = v.initial() {
                    sv.push_attribute(("initial", init));
                }
                w.write_event(Event::Start(sv))?;
                let elem = match v.kind {
                    Kind::Real {
                        start,
                        unit,
                        display_unit,
                    } => {
                        let mut e = BytesStart::new("Real");
                        if let Some(u) = unit {
                            e.push_attribute(("unit", u));
                        }
                        if let Some(d) = display_unit {
                            e.push_attribute(("displayUnit", d));
                        }
                        if let Some(s) = start {
                            e.push_attribute(("start", format!("{s:?}").as_str()));
                        }
                        e
                    }
                    Kind::Integer { start } => {
                        let mut e = BytesStart::new("Integer");
                        if let Some(s) = start {
                            e.push_attribute(("start", s.to_string().as_str()));
                        }
                        e
                    }
                    Kind::Enumeration {
                        declared_type,
                        start,
                    } => {
                        let mut e = BytesStart::new("Enumeration");
                        e.push_attribute(("declaredType", declared_type));
                        if let Some(s) = start {
                            e.push_attribute(("start", s.to_string().as_str()));
                        }
                        e
                    }
                    Kind::String { start } => {
                        let mut e = BytesStart::new("String");
                        if let Some(s) = start {
                            e.push_attribute(("start", s));
                        }
                        e
                    }
                };
                w.write_event(Event::Empty(elem))?;
                w.write_event(Event::End(BytesEnd::new("ScalarVariable")))?;
            }
            w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;

            // The real dependencies, so that an importer sees no algebraic
            // loop where there is none:
            // * Outputs: no direct feedthrough from the inputs: an output at
            //   a communication point depends on the inputs set before the
            //   step that ended there, not on those set after it (empty list).
            // * InitialUnknowns: the outputs at initialization are computed
            //   from the parameters alone (the inputs are read at each step,
            //   not at initialization): the parameters' indices.
            w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
            let indices = |c: Causality| -> Vec<usize> {
                self.variables
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.causality == c)
                    .map(|(i, _)| i + 1)
                    .collect()
            };
            let outputs = indices(Causality::Output);
            let parameters = indices(Causality::Parameter)
                .iter()
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(" ");
            for (section, dependencies) in
                [("Outputs", ""), ("InitialUnknowns", parameters.as_str())]
            {
                w.write_event(Event::Start(BytesStart::new(section)))?;
                for i in &outputs {
                    let mut u = BytesStart::new("Unknown");
                    u.push_attribute(("index", i.to_string().as_str()));
                    u.push_attribute(("dependencies", dependencies));
                    w.write_event(Event::Empty(u))?;
                }
                w.write_event(Event::End(BytesEnd::new(section)))?;
            }
            w.write_event(Event::End(BytesEnd::new("ModelStructure")))?;
            w.write_event(Event::End(BytesEnd::new("fmiModelDescription")))?;
            Ok(())
        })();
        r.expect("writing XML to memory cannot fail");
        let mut s = String::from_utf8(w.into_inner()).expect("the XML is UTF-8");
        s.push('\n');
        s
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
