//! The FMI 3.0 `modelDescription.xml`, written from the same description
//! ([`fmi_unit::description`], re-exported here) as the FMI 2.0 one: the same
//! names, value references, units, descriptions, start values and GUID (as
//! the instantiation token). What 3.0 adds or names differently:
//!
//! * the independent variable `time` (value reference 0, which the
//!   description keeps free for it);
//! * `Float64`, `Int32`, `Enumeration` (read and written as Int64) and
//!   `String` (its start value as a `<Start>` child) instead of
//!   `ScalarVariable` with a type element;
//! * `EnumerationType` in the type definitions;
//! * the model structure by value reference instead of index;
//! * the array parameters and their lengths ([`ModelInfo::arrays`],
//!   [`ModelInfo::dimensions`]), which 2.0 cannot declare.

pub use fmi_unit::description::*;
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

/// The value reference of `time`, the independent variable.
pub const TIME_VR: u32 = 0;

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The capability flags of `<CoSimulation>`, as written (and as tested
/// against the functions' behaviour).
pub fn capabilities(info: &ModelInfo) -> Vec<(&'static str, String)> {
    let f = |b: bool| if b { "true" } else { "false" }.to_string();
    vec![
        ("modelIdentifier", info.model_identifier.to_string()),
        ("needsExecutionTool", f(false)),
        ("canBeInstantiatedOnlyOncePerProcess", f(false)),
        ("canGetAndSetFMUState", f(true)),
        ("canSerializeFMUState", f(true)),
        ("providesDirectionalDerivatives", f(false)),
        ("providesAdjointDerivatives", f(false)),
        ("providesPerElementDependencies", f(false)),
        ("canHandleVariableCommunicationStepSize", f(true)),
        (
            "maxOutputDerivativeOrder",
            info.max_output_derivative_order.to_string(),
        ),
        (
            "providesIntermediateUpdate",
            f(!info.intermediate_update.is_empty()),
        ),
        ("mightReturnEarlyFromDoStep", f(false)),
        ("canReturnEarlyAfterIntermediateUpdate", f(false)),
        ("hasEventMode", f(false)),
        ("providesEvaluateDiscreteStates", f(false)),
    ]
}

/// The unit's FMI 3.0 `modelDescription.xml`.
pub fn model_description(info: &ModelInfo) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let r = (|| -> std::io::Result<()> {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        let mut root = BytesStart::new("fmiModelDescription");
        root.push_attribute(("fmiVersion", "3.0"));
        root.push_attribute(("modelName", info.model_identifier));
        root.push_attribute(("instantiationToken", info.guid()));
        root.push_attribute(("description", info.description));
        root.push_attribute(("version", info.version));
        root.push_attribute(("generationTool", "fmi3-slave (rocket-guidance workspace)"));
        root.push_attribute(("variableNamingConvention", "flat"));
        w.write_event(Event::Start(root))?;

        let mut cs = BytesStart::new("CoSimulation");
        for (k, v) in capabilities(info) {
            cs.push_attribute((k, v.as_str()));
        }
        w.write_event(Event::Empty(cs))?;

        fmi_unit::xml::units(&mut w, info)?;

        if !info.enumerations.is_empty() {
            w.write_event(Event::Start(BytesStart::new("TypeDefinitions")))?;
            for en in info.enumerations {
                let mut st = BytesStart::new("EnumerationType");
                st.push_attribute(("name", en.name));
                w.write_event(Event::Start(st))?;
                for (item, value, desc) in en.items {
                    let mut i = BytesStart::new("Item");
                    i.push_attribute(("name", *item));
                    i.push_attribute(("value", value.to_string().as_str()));
                    i.push_attribute(("description", *desc));
                    w.write_event(Event::Empty(i))?;
                }
                w.write_event(Event::End(BytesEnd::new("EnumerationType")))?;
            }
            w.write_event(Event::End(BytesEnd::new("TypeDefinitions")))?;
        }

        fmi_unit::xml::categories_and_experiment(&mut w, info)?;

        w.write_event(Event::Start(BytesStart::new("ModelVariables")))?;
        let mut time = BytesStart::new("Float64");
        time.push_attribute(("name", "time"));
        time.push_attribute(("valueReference", TIME_VR.to_string().as_str()));
        time.push_attribute(("description", "Simulation time"));
        time.push_attribute(("causality", "independent"));
        time.push_attribute(("variability", "continuous"));
        if info.units.iter().any(|u| u.name == "s") {
            time.push_attribute(("unit", "s"));
        }
        w.write_event(Event::Empty(time))?;
        for v in info.variables {
            let tag = match v.kind {
                Kind::Real { .. } => "Float64",
                Kind::Integer { .. } => "Int32",
                Kind::Enumeration { .. } => "Enumeration",
                Kind::String { .. } => "String",
            };
            let mut e = BytesStart::new(tag);
            e.push_attribute(("name", v.name));
            e.push_attribute(("valueReference", v.vr.to_string().as_str()));
            e.push_attribute(("description", v.description));
            e.push_attribute(("causality", causality(v.causality)));
            e.push_attribute(("variability", variability(v.variability)));
            if let Some(init) = v.initial() {
                e.push_attribute(("initial", init));
            }
            if info.intermediate_update.contains(&v.vr) {
                e.push_attribute(("intermediateUpdate", "true"));
            }
            let mut string_start = None;
            match v.kind {
                Kind::Real {
                    start,
                    unit,
                    display_unit,
                } => {
                    if let Some(u) = unit {
                        e.push_attribute(("unit", u));
                    }
                    if let Some(d) = display_unit {
                        e.push_attribute(("displayUnit", d));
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
                Kind::String { start } => string_start = start,
            }
            match string_start {
                None => w.write_event(Event::Empty(e))?,
                Some(s) => {
                    w.write_event(Event::Start(e))?;
                    let mut st = BytesStart::new("Start");
                    st.push_attribute(("value", s));
                    w.write_event(Event::Empty(st))?;
                    w.write_event(Event::End(BytesEnd::new(tag)))?;
                }
            }
        }
        for d in info.dimensions {
            let mut e = BytesStart::new("UInt64");
            e.push_attribute(("name", d.name));
            e.push_attribute(("valueReference", d.vr.to_string().as_str()));
            e.push_attribute(("description", d.description));
            e.push_attribute(("causality", "structuralParameter"));
            e.push_attribute(("variability", "fixed"));
            e.push_attribute(("initial", "exact"));
            e.push_attribute(("min", d.min.to_string().as_str()));
            e.push_attribute(("max", d.max.to_string().as_str()));
            e.push_attribute(("start", d.start.to_string().as_str()));
            w.write_event(Event::Empty(e))?;
        }
        for a in info.arrays {
            let mut e = BytesStart::new("Float64");
            e.push_attribute(("name", a.name));
            e.push_attribute(("valueReference", a.vr.to_string().as_str()));
            e.push_attribute(("description", a.description));
            e.push_attribute(("causality", "parameter"));
            e.push_attribute(("variability", "fixed"));
            e.push_attribute(("initial", "exact"));
            if let Some(u) = a.unit {
                e.push_attribute(("unit", u));
            }
            let start: Vec<String> = a.start.iter().map(|x| format!("{x:?}")).collect();
            e.push_attribute(("start", start.join(" ").as_str()));
            w.write_event(Event::Start(e))?;
            let mut d = BytesStart::new("Dimension");
            d.push_attribute(("valueReference", a.dimension.to_string().as_str()));
            w.write_event(Event::Empty(d))?;
            w.write_event(Event::End(BytesEnd::new("Float64")))?;
        }
        w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;

        // The dependencies, as in the FMI 2.0 description: no output depends
        // directly on an input (an output at a communication point follows
        // from the inputs set before the step that ended there), and the
        // initial outputs follow from the parameters alone.
        w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
        let vrs = |c: Causality| -> Vec<String> {
            info.variables
                .iter()
                .filter(|v| v.causality == c)
                .map(|v| v.vr.to_string())
                .collect()
        };
        let outputs = vrs(Causality::Output);
        let mut parameters = vrs(Causality::Parameter);
        parameters.extend(info.dimensions.iter().map(|d| d.vr.to_string()));
        parameters.extend(info.arrays.iter().map(|a| a.vr.to_string()));
        let parameters = parameters.join(" ");
        for (tag, dependencies) in [("Output", ""), ("InitialUnknown", parameters.as_str())] {
            for vr in &outputs {
                let mut u = BytesStart::new(tag);
                u.push_attribute(("valueReference", vr.as_str()));
                u.push_attribute(("dependencies", dependencies));
                w.write_event(Event::Empty(u))?;
            }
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
