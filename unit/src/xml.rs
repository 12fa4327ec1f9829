//! The parts of `modelDescription.xml` that FMI 2.0 and 3.0 write alike:
//! the document and its root element ([`model_description`]),
//! `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>`. Each
//! layer writes the rest (its capability flags, its variables and model
//! structure) and calls these in the schema's order.

use crate::description::{Kind, ModelInfo};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use std::io::{Result, Write};

/// A whole `modelDescription.xml`: the XML declaration, the root element
/// `fmiModelDescription` with the attributes both versions write
/// (`fmiVersion`, the model's name, its GUID under the version's name for it
/// `token`, description, version, the generation tool, the flat naming
/// convention; then `extra`), what `body` writes inside it, and a final
/// newline.
pub fn model_description(
    info: &ModelInfo,
    fmi_version: &str,
    token: &str,
    extra: &[(&str, &str)],
    body: impl FnOnce(&mut Writer<Vec<u8>>) -> Result<()>,
) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let r = (|| -> Result<()> {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        let mut root = BytesStart::new("fmiModelDescription");
        root.push_attribute(("fmiVersion", fmi_version));
        root.push_attribute(("modelName", info.model_identifier));
        root.push_attribute((token, info.guid()));
        root.push_attribute(("description", info.description));
        root.push_attribute(("version", info.version));
        root.push_attribute(("generationTool", "fmi-export (rocket-guidance workspace)"));
        root.push_attribute(("variableNamingConvention", "flat"));
        for a in extra {
            root.push_attribute(*a);
        }
        w.write_event(Event::Start(root))?;
        body(&mut w)?;
        w.write_event(Event::End(BytesEnd::new("fmiModelDescription")))
    })();
    r.expect("writing XML to memory cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("the XML is UTF-8");
    s.push('\n');
    s
}

/// `<UnitDefinitions>`: each unit's SI base exponents and display unit
/// (nothing if the unit declares none).
pub fn units<W: Write>(w: &mut Writer<W>, info: &ModelInfo) -> Result<()> {
    if info.units.is_empty() {
        return Ok(());
    }
    w.write_event(Event::Start(BytesStart::new("UnitDefinitions")))?;
    for u in info.units {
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
    w.write_event(Event::End(BytesEnd::new("UnitDefinitions")))
}

/// `<LogCategories>` and `<DefaultExperiment>`, which follow the type
/// definitions in both versions.
pub fn categories_and_experiment<W: Write>(w: &mut Writer<W>, info: &ModelInfo) -> Result<()> {
    w.write_event(Event::Start(BytesStart::new("LogCategories")))?;
    for (name, desc) in info.log_categories {
        let mut c = BytesStart::new("Category");
        c.push_attribute(("name", *name));
        c.push_attribute(("description", *desc));
        w.write_event(Event::Empty(c))?;
    }
    w.write_event(Event::End(BytesEnd::new("LogCategories")))?;
    let (start, stop, step) = info.default_experiment;
    let mut de = BytesStart::new("DefaultExperiment");
    de.push_attribute(("startTime", format!("{start:?}").trim_end_matches(".0")));
    de.push_attribute(("stopTime", format!("{stop:?}").trim_end_matches(".0")));
    de.push_attribute(("stepSize", format!("{step:?}").as_str()));
    w.write_event(Event::Empty(de))
}

/// `<ModelStructure>`, the real dependencies, so that an importer sees no
/// algebraic loop where there is none: no output depends directly on an
/// input (an output at a communication point follows from the inputs set
/// before the step that ended there, not from those set after it: an empty
/// list), and at initialization the outputs follow from the parameters
/// alone (`parameters`, the version's references to them). `outputs` are
/// the outputs' references, written as `key="…"` in the version's elements:
/// `sections` gives, for the outputs and then the initial unknowns, the
/// element's name and the section that wraps them, if any (2.0:
/// `<Outputs><Unknown index=…/></Outputs>`; 3.0: `<Output
/// valueReference=…/>`).
pub fn model_structure<W: Write>(
    w: &mut Writer<W>,
    sections: [(&str, Option<&str>); 2],
    key: &str,
    outputs: &[String],
    parameters: &str,
) -> Result<()> {
    w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
    for ((element, wrapper), dependencies) in sections.into_iter().zip(["", parameters]) {
        if let Some(s) = wrapper {
            w.write_event(Event::Start(BytesStart::new(s)))?;
        }
        for k in outputs {
            let mut u = BytesStart::new(element);
            u.push_attribute((key, k.as_str()));
            u.push_attribute(("dependencies", dependencies));
            w.write_event(Event::Empty(u))?;
        }
        if let Some(s) = wrapper {
            w.write_event(Event::End(BytesEnd::new(s)))?;
        }
    }
    w.write_event(Event::End(BytesEnd::new("ModelStructure")))
}

/// The attributes of a variable's type element that both versions write
/// alike: a Real's `unit`, `displayUnit` and `start`, an Integer's or an
/// Enumeration's `start` (and `declaredType`). A String's start is written
/// by each version (an attribute in 2.0, a `<Start>` element in 3.0): it is
/// returned.
pub fn kind_attributes(e: &mut BytesStart, kind: Kind) -> Option<&'static str> {
    match kind {
        Kind::Real {
            start,
            unit,
            display_unit,
            min,
            max,
        } => {
            if let Some(u) = unit {
                e.push_attribute(("unit", u));
            }
            if let Some(d) = display_unit {
                e.push_attribute(("displayUnit", d));
            }
            if let Some(m) = min {
                e.push_attribute(("min", format!("{m:?}").as_str()));
            }
            if let Some(m) = max {
                e.push_attribute(("max", format!("{m:?}").as_str()));
            }
            if let Some(s) = start {
                e.push_attribute(("start", format!("{s:?}").as_str()));
            }
        }
        Kind::Integer { start } => {
            if let Some(s) = start {
                e.push_attribute(("start", s.to_string().as_str()));
            }
        }
        Kind::Enumeration {
            declared_type,
            start,
        } => {
            e.push_attribute(("declaredType", declared_type));
            if let Some(s) = start {
                e.push_attribute(("start", s.to_string().as_str()));
            }
        }
        Kind::String { start } => return start,
        Kind::Boolean { start } => {
            if let Some(s) = start {
                e.push_attribute(("start", if s { "true" } else { "false" }));
            }
        }
    }
    None
}

/// `<TypeDefinitions>`, the unit's enumeration types (nothing if it has
/// none): each an element `element` with its name (2.0: `SimpleType`; 3.0:
/// `EnumerationType`), in 2.0 around an `<Enumeration>` (`inner`), then its
/// `<Item>`s.
pub fn type_definitions<W: Write>(
    w: &mut Writer<W>,
    info: &ModelInfo,
    element: &str,
    inner: Option<&str>,
) -> Result<()> {
    if info.enumerations.is_empty() {
        return Ok(());
    }
    w.write_event(Event::Start(BytesStart::new("TypeDefinitions")))?;
    for en in info.enumerations {
        let mut st = BytesStart::new(element);
        st.push_attribute(("name", en.name));
        w.write_event(Event::Start(st))?;
        if let Some(i) = inner {
            w.write_event(Event::Start(BytesStart::new(i)))?;
        }
        for (item, value, desc) in en.items {
            let mut i = BytesStart::new("Item");
            i.push_attribute(("name", *item));
            i.push_attribute(("value", value.to_string().as_str()));
            i.push_attribute(("description", *desc));
            w.write_event(Event::Empty(i))?;
        }
        if let Some(i) = inner {
            w.write_event(Event::End(BytesEnd::new(i)))?;
        }
        w.write_event(Event::End(BytesEnd::new(element)))?;
    }
    w.write_event(Event::End(BytesEnd::new("TypeDefinitions")))
}
