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
use quick_xml::events::{BytesEnd, BytesStart, Event};

/// The value reference of `time`, the independent variable.
pub const TIME_VR: u32 = 0;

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
    fmi_unit::xml::model_description(info, "3.0", "instantiationToken", &[], |w| {
        let mut cs = BytesStart::new("CoSimulation");
        for (k, v) in capabilities(info) {
            cs.push_attribute((k, v.as_str()));
        }
        w.write_event(Event::Empty(cs))?;

        fmi_unit::xml::units(w, info)?;

        fmi_unit::xml::type_definitions(w, info, "EnumerationType", None)?;

        fmi_unit::xml::categories_and_experiment(w, info)?;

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
                Kind::Boolean { .. } => "Boolean",
            };
            let mut e = BytesStart::new(tag);
            e.push_attribute(("name", v.name));
            e.push_attribute(("valueReference", v.vr.to_string().as_str()));
            e.push_attribute(("description", v.description));
            e.push_attribute(("causality", v.causality.name()));
            e.push_attribute(("variability", v.variability.name()));
            if let Some(init) = v.initial() {
                e.push_attribute(("initial", init));
            }
            if info.intermediate_update.contains(&v.vr) {
                e.push_attribute(("intermediateUpdate", "true"));
            }
            let string_start = fmi_unit::xml::kind_attributes(&mut e, v.kind);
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

        // The dependencies (value references; the parameters include the
        // array lengths and the arrays).
        let vrs = |c: Causality| -> Vec<String> {
            info.variables
                .iter()
                .filter(|v| v.causality == c)
                .map(|v| v.vr.to_string())
                .collect()
        };
        let mut parameters = vrs(Causality::Parameter);
        parameters.extend(info.dimensions.iter().map(|d| d.vr.to_string()));
        parameters.extend(info.arrays.iter().map(|a| a.vr.to_string()));
        fmi_unit::xml::model_structure(
            w,
            [("Output", None), ("InitialUnknown", None)],
            "valueReference",
            &vrs(Causality::Output),
            &parameters.join(" "),
        )?;
        Ok(())
    })
}
