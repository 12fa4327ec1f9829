//! The FMI 2.0 `modelDescription.xml`, written from the unit's description
//! ([`fmi_unit::description`], re-exported here), so the binary and the XML
//! cannot disagree.

pub use fmi_unit::description::*;
use quick_xml::events::{BytesEnd, BytesStart, Event};

/// The unit's FMI 2.0 `modelDescription.xml`.
pub fn model_description(info: &ModelInfo) -> String {
    let this = info;
    fmi_unit::xml::model_description(
        this,
        "2.0",
        "guid",
        &[("numberOfEventIndicators", "0")],
        |w| {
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

            fmi_unit::xml::units(w, this)?;

            fmi_unit::xml::type_definitions(w, this, "SimpleType", Some("Enumeration"))?;

            fmi_unit::xml::categories_and_experiment(w, this)?;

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
                sv.push_attribute(("causality", v.causality.name()));
                sv.push_attribute(("variability", v.variability.name()));
                if let Some(init) = v.initial() {
                    sv.push_attribute(("initial", init));
                }
                w.write_event(Event::Start(sv))?;
                let mut elem = BytesStart::new(match v.kind {
                    Kind::Real { .. } => "Real",
                    Kind::Integer { .. } => "Integer",
                    Kind::Enumeration { .. } => "Enumeration",
                    Kind::String { .. } => "String",
                    Kind::Boolean { .. } => "Boolean",
                });
                if let Some(s) = fmi_unit::xml::kind_attributes(&mut elem, v.kind) {
                    elem.push_attribute(("start", s));
                }
                w.write_event(Event::Empty(elem))?;
                w.write_event(Event::End(BytesEnd::new("ScalarVariable")))?;
            }
            w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;

            // The dependencies (indices into ModelVariables, from 1).
            let indices = |c: Causality| -> Vec<String> {
                this.variables
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.causality == c)
                    .map(|(i, _)| (i + 1).to_string())
                    .collect()
            };
            fmi_unit::xml::model_structure(
                w,
                [
                    ("Unknown", Some("Outputs")),
                    ("Unknown", Some("InitialUnknowns")),
                ],
                "index",
                &indices(Causality::Output),
                &indices(Causality::Parameter).join(" "),
            )?;
            Ok(())
        },
    )
}
