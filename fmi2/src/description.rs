//! The FMI 2.0 `modelDescription.xml`, written from the unit's description
//! ([`fmi_unit::description`], re-exported here), so the binary and the XML
//! cannot disagree.

pub use fmi_unit::description::*;
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

/// The unit's FMI 2.0 `modelDescription.xml`.
pub fn model_description(info: &ModelInfo) -> String {
    let this = info;
    let guid = this.guid();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let r = (|| -> std::io::Result<()> {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        let mut root = BytesStart::new("fmiModelDescription");
        root.push_attribute(("fmiVersion", "2.0"));
        root.push_attribute(("modelName", this.model_identifier));
        root.push_attribute(("guid", guid));
        root.push_attribute(("description", this.description));
        root.push_attribute(("version", this.version));
        root.push_attribute(("generationTool", "fmi2-slave (rocket-guidance workspace)"));
        root.push_attribute(("variableNamingConvention", "flat"));
        root.push_attribute(("numberOfEventIndicators", "0"));
        w.write_event(Event::Start(root))?;

        let mut cs = BytesStart::new("CoSimulation");
        let order = this.max_output_derivative_order.to_string();
        for (k, v) in [
            ("modelIdentifier", this.model_identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            (
                "canInterpolateInputs",
                if this.can_interpolate_inputs {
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

        fmi_unit::xml::units(&mut w, this)?;

        if !this.enumerations.is_empty() {
            w.write_event(Event::Start(BytesStart::new("TypeDefinitions")))?;
            for en in this.enumerations {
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

        fmi_unit::xml::categories_and_experiment(&mut w, this)?;

        w.write_event(Event::Start(BytesStart::new("ModelVariables")))?;
        for (i, v) in this.variables.iter().enumerate() {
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
            this.variables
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
        for (section, dependencies) in [("Outputs", ""), ("InitialUnknowns", parameters.as_str())] {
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
