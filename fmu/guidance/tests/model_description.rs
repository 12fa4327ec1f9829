//! The committed modelDescription/RocketGuidance.xml is the one the variable
//! table generates (regenerate with `cargo xtask model-description`).

use fmi_unit::description::Variable;
use rocket_guidance_fmu::INFO;

#[test]
fn committed_model_description_is_up_to_date() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/RocketGuidance.xml");
    let committed =
        std::fs::read_to_string(&path).expect("modelDescription/RocketGuidance.xml exists");
    assert!(
        committed == fmi_export::fmi2::description::model_description(&INFO),
        "modelDescription/RocketGuidance.xml is out of date: run `cargo xtask model-description` and commit it"
    );
}

#[test]
fn committed_fmi3_model_description_is_up_to_date() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/fmi3/RocketGuidance.xml");
    let committed =
        std::fs::read_to_string(&path).expect("modelDescription/fmi3/RocketGuidance.xml exists");
    assert!(
        committed == fmi_export::fmi3::description::model_description(&INFO),
        "modelDescription/fmi3/RocketGuidance.xml is out of date: run `cargo xtask model-description` and commit it"
    );
}

#[test]
fn guid_is_stable_and_changes_with_the_table() {
    let g = INFO.guid();
    assert_eq!(g.len(), 38);
    assert!(
        fmi_export::fmi2::description::model_description(&INFO).contains(&format!("guid=\"{g}\""))
    );
    assert!(
        fmi_export::fmi3::description::model_description(&INFO)
            .contains(&format!("instantiationToken=\"{g}\""))
    );
    let mut other = INFO.clone();
    other.default_experiment.1 = 30.0;
    assert_ne!(other.guid(), g);
}

#[test]
fn every_variable_has_a_description_and_unique_reference() {
    use fmi_export::fmi2::description::BaseType;
    for v in INFO.variables {
        assert!(!v.description.is_empty(), "{}", v.name);
        let same = INFO
            .variables
            .iter()
            .filter(|w| w.vr == v.vr && w.base_type() == v.base_type())
            .count();
        assert_eq!(same, 1, "{} shares its value reference", v.name);
    }
    let names: Vec<&str> = INFO.variables.iter().map(|v| v.name).collect();
    for n in [
        "theta",
        "h0",
        "x0",
        "V0",
        "q0",
        "eps0",
        "T0",
        "t_a",
        "t_tr",
        "m0",
        "m_f",
        "S",
        "l",
        "g",
        "dt",
        "alphaTolerance",
        "atmosphere",
        "stateSource",
        "aeroTable",
        "massTable",
        "x_in",
        "V_in",
        "alpha",
        "beta",
        "V",
        "x",
        "h",
        "mach",
        "q",
        "thrust",
        "mass",
        "iterations",
        "stage",
    ] {
        assert!(names.contains(&n), "missing variable {n}");
    }
    assert!(
        INFO.variable(BaseType::Real, rocket_guidance_fmu::vr::BETA)
            .is_some()
    );
}

/// The unit's description passes the layer's consistency check (RocketPlant's
/// and NullUnit's are checked in their crates), and the check refuses what it
/// should: a missing standard log category, two
/// variables sharing a value reference (of one type or of two), the value
/// reference 0, an undeclared unit, an
/// enumeration start that is not an item.
#[test]
fn the_descriptions_are_consistent_and_the_check_can_fail() {
    INFO.check().unwrap();
    let mut no_discard = INFO.clone();
    no_discard.log_categories = &[("logStatusError", ""), ("logStatusWarning", "")];
    assert!(
        no_discard
            .check()
            .unwrap_err()
            .to_string()
            .contains("logStatusDiscard")
    );
    // A parameter that is not fixed.
    let vars: &'static mut [fmi_export::fmi2::description::Variable] =
        Box::leak(INFO.variables.to_vec().into_boxed_slice());
    vars[0].variability = fmi_export::fmi2::description::Variability::Discrete;
    let mut tunable = INFO.clone();
    tunable.variables = vars;
    let e = tunable.check().unwrap_err().to_string();
    assert!(e.contains("the parameter theta is not fixed"), "{e}");
    let vars: &'static mut [fmi_export::fmi2::description::Variable] =
        Box::leak(INFO.variables.to_vec().into_boxed_slice());
    vars[1].vr = vars[0].vr;
    let mut shared = INFO.clone();
    shared.variables = vars;
    let e = shared.check().unwrap_err().to_string();
    assert!(e.contains("share the value reference 1"), "{e}");
    // Across types too (FMI 3.0's rule): a String on a Real's number.
    let vars: &'static mut [fmi_export::fmi2::description::Variable] =
        Box::leak(INFO.variables.to_vec().into_boxed_slice());
    let string = vars.iter().position(|v| v.name == "aeroTable").unwrap();
    vars[string].vr = 1;
    let mut across = INFO.clone();
    across.variables = vars;
    let e = across.check().unwrap_err().to_string();
    assert!(
        e.contains("aeroTable") && e.contains("share the value reference 1"),
        "{e}"
    );
    let vars: &'static mut [fmi_export::fmi2::description::Variable] =
        Box::leak(INFO.variables.to_vec().into_boxed_slice());
    vars[0].vr = 0;
    let mut zero = INFO.clone();
    zero.variables = vars;
    assert!(
        zero.check()
            .unwrap_err()
            .to_string()
            .contains("kept for FMI 3.0")
    );
    let mut no_units = INFO.clone();
    no_units.units = &[];
    assert!(
        no_units
            .check()
            .unwrap_err()
            .to_string()
            .contains("undeclared unit")
    );
    let mut no_enums = INFO.clone();
    no_enums.enumerations = &[];
    assert!(
        no_enums
            .check()
            .unwrap_err()
            .to_string()
            .contains("undeclared type")
    );
    // One variable wrong among the declared units and types.
    use fmi_export::fmi2::description::Kind;
    let wrong = |name: &str, kind: Kind| {
        let vars: &'static mut [fmi_export::fmi2::description::Variable] =
            Box::leak(INFO.variables.to_vec().into_boxed_slice());
        vars.iter_mut().find(|v| v.name == name).unwrap().kind = kind;
        let mut info = INFO.clone();
        info.variables = vars;
        info.check().unwrap_err().to_string()
    };
    let e = wrong(
        "T0",
        Kind::Real {
            start: Some(1.0),
            unit: Some("furlong"),
            display_unit: None,
            min: None,
            max: None,
        },
    );
    assert!(e.contains("T0 has the undeclared unit furlong"), "{e}");
    let e = wrong(
        "atmosphere",
        Kind::Enumeration {
            declared_type: "Weather",
            start: Some(1),
        },
    );
    assert!(
        e.contains("atmosphere has the undeclared type Weather"),
        "{e}"
    );
    let e = wrong(
        "atmosphere",
        Kind::Enumeration {
            declared_type: "Atmosphere",
            start: Some(7),
        },
    );
    assert!(e.contains("atmosphere starts at 7, not an item"), "{e}");
}

/// The value references users' SSP files and scripts refer to, as published
/// before the parameter registry (modelDescription of commit ebd86ab): every
/// Real keeps its number. The Integer, Enumeration and String variables moved
/// once, to 100 + and 200 + their old numbers, when the units became FMI 3.0
/// ready (there, a value reference names one variable across all types; an
/// importer still using an old number gets fmi2Error naming it, not another
/// variable).
#[test]
fn published_value_references_are_kept() {
    let published: &[(&str, u32)] = &[
        ("theta", 1),
        ("h0", 2),
        ("x0", 3),
        ("V0", 4),
        ("q0", 5),
        ("eps0", 6),
        ("T0", 7),
        ("t_a", 8),
        ("t_tr", 9),
        ("m0", 10),
        ("m_f", 11),
        ("S", 12),
        ("l", 13),
        ("g", 14),
        ("dt", 15),
        ("cd0Factor", 40),
        ("claFactor", 41),
        ("clbFactor", 42),
        ("cmaFactor", 43),
        ("cmbFactor", 44),
        ("cmqFactor", 45),
        ("JFactor", 46),
        ("xiFactor", 47),
        ("atmosphere", 101),
        ("aeroTable", 201),
        ("massTable", 202),
        ("pathTable", 203),
        ("alphaTolerance", 16),
        ("stateSource", 102),
        ("x_in", 20),
        ("V_in", 21),
        ("alpha", 30),
        ("beta", 31),
        ("V", 32),
        ("x", 33),
        ("h", 34),
        ("mach", 35),
        ("q", 36),
        ("thrust", 37),
        ("mass", 38),
        ("gamma", 50),
        ("kappa", 51),
        ("downrange", 52),
        ("beta_hold", 53),
        ("holdStep", 19),
        ("lineFeedback", 103),
        ("deviation_in", 22),
        ("gamma_in", 23),
        ("lineBandwidth", 24),
        ("lineDamping", 25),
        ("lineIntegral", 26),
        ("kappa_loop", 54),
        ("canardLimit", 64),
        ("servoFrequency", 61),
        ("servoDamping", 62),
        ("servoRateLimit", 63),
        ("windTable", 204),
        ("thrustTable", 205),
        ("w_x", 70),
        ("w_z", 71),
        ("iterations", 130),
        ("saturated", 150),
        ("stage", 131),
    ];
    for (name, vr) in published {
        let v = INFO.variables.iter().find(|v| v.name == *name);
        assert_eq!(v.map(|v| v.vr), Some(*vr), "{name}");
    }
    assert_eq!(INFO.variables.len(), published.len());
}

/// ModelStructure: the outputs have no direct feedthrough (dependencies=""),
/// and at initialization they depend on the parameters only, not on the
/// inputs (so the measured loop, plant x and V into x_in and V_in, is no
/// algebraic loop for an importer).
#[test]
fn the_model_structure_declares_the_real_dependencies() {
    use fmi_export::fmi2::description::Causality;
    let xml = fmi_export::fmi2::description::model_description(&INFO);
    let index = |c: Causality| -> Vec<usize> {
        INFO.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == c)
            .map(|(i, _)| i + 1)
            .collect()
    };
    let section = |name: &str| {
        let a = xml.find(&format!("<{name}>")).unwrap();
        let b = xml.find(&format!("</{name}>")).unwrap();
        xml[a..b].to_string()
    };
    let params: Vec<String> = index(Causality::Parameter)
        .iter()
        .map(|i| i.to_string())
        .collect();
    let inputs = index(Causality::Input);
    assert!(!inputs.is_empty());
    for (name, deps) in [
        ("Outputs", String::new()),
        ("InitialUnknowns", params.join(" ")),
    ] {
        let s = section(name);
        for o in index(Causality::Output) {
            let want = format!("<Unknown index=\"{o}\" dependencies=\"{deps}\"/>");
            assert!(s.contains(&want), "{name}: {want}");
        }
        for i in &inputs {
            assert!(
                !deps.split(' ').any(|d| d == i.to_string()),
                "{name} depends on input {i}"
            );
        }
    }
}

/// The check covers the FMI 3.0 arrays: an array on a missing dimension,
/// with the wrong number of start values, or on another variable's value
/// reference, and a dimension starting outside its bounds.
#[test]
fn the_check_covers_the_arrays() {
    use fmi_export::fmi2::description::{ArrayVariable, Dimension};
    let arrays = |f: &dyn Fn(&mut ArrayVariable)| -> &'static [ArrayVariable] {
        let a: &'static mut [ArrayVariable] = Box::leak(INFO.arrays.to_vec().into_boxed_slice());
        f(&mut a[2]);
        a
    };
    let mut info = INFO.clone();
    info.arrays = arrays(&|a| a.dimension = 999);
    assert!(
        info.check()
            .unwrap_err()
            .to_string()
            .contains("aero.kD has no dimension 999")
    );
    info.arrays = arrays(&|a| a.start = &[1.0, 2.0]);
    let e = info.check().unwrap_err().to_string();
    assert!(e.contains("aero.kD starts with 2 values, aero.n = "), "{e}");
    info.arrays = arrays(&|a| a.vr = 1);
    let e = info.check().unwrap_err().to_string();
    assert!(
        e.contains("theta and aero.kD share the value reference 1"),
        "{e}"
    );
    info.arrays = arrays(&|a| a.unit = Some("furlong"));
    assert!(
        info.check()
            .unwrap_err()
            .to_string()
            .contains("aero.kD has the undeclared unit furlong")
    );
    info.arrays = arrays(&|a| a.unit = Some("rad"));
    assert!(info.check().is_ok());
    // Intermediate updates set inputs only.
    let mut info = INFO.clone();
    info.intermediate_update = &[rocket_guidance_fmu::vr::X_IN];
    assert!(info.check().is_ok());
    info.intermediate_update = &[rocket_guidance_fmu::vr::BETA];
    let e = info.check().unwrap_err().to_string();
    assert!(
        e.contains("value reference 31 is set in intermediate updates but is no input"),
        "{e}"
    );
    info.intermediate_update = &[999];
    assert!(info.check().is_err());
    let mut info = INFO.clone();
    let d: &'static mut [Dimension] = Box::leak(INFO.dimensions.to_vec().into_boxed_slice());
    d[0].min = d[0].start + 1;
    info.dimensions = d;
    assert!(
        info.check()
            .unwrap_err()
            .to_string()
            .contains("aero.n starts outside")
    );
}

/// The units' variable names, of both versions, from the committed
/// descriptions (`modelDescription/`, kept equal to the tables above).
fn names_of_every_unit() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription");
    let mut out = Vec::new();
    for unit in ["RocketGuidance", "RocketPlant", "NullUnit"] {
        for file in [
            dir.join(format!("{unit}.xml")),
            dir.join(format!("fmi3/{unit}.xml")),
        ] {
            let xml = std::fs::read_to_string(&file).expect("the committed description");
            let body = &xml[xml.find("<ModelVariables>").expect("variables")..];
            for piece in body.split(" name=\"").skip(1) {
                out.push((
                    unit.to_string(),
                    piece[..piece.find('"').unwrap()].to_string(),
                ));
            }
        }
    }
    out
}

/// The naming rule of the units' variables (docs/guide.md, "Names"): a
/// quantity of the equations keeps its symbol, with a subscript after an
/// underscore only after a one-letter symbol or a Greek letter's name
/// (`t_a`, `m_f`, `beta_hold`, `kappa_loop`); `<output>_in` is an input that
/// carries a measurement of that output (`x_in`, `deviation_in`); `aero.` a
/// column of FMI 3.0's aerodynamic arrays; every other name is one word or
/// lowerCamelCase words (`alphaTolerance`, `holdStep`, `pathDistance`).
fn follows_the_naming_rule(name: &str, outputs: &[&str]) -> bool {
    const GREEK: [&str; 7] = ["alpha", "beta", "gamma", "kappa", "theta", "eps", "xi"];
    let word = |w: &str| {
        w.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && w.chars().all(|c| c.is_ascii_alphanumeric())
    };
    if let Some(column) = name.strip_prefix("aero.") {
        return word(column);
    }
    match name.split_once('_') {
        None => word(name),
        Some((stem, "in")) => outputs.contains(&stem),
        Some((stem, sub)) => {
            sub.chars().all(|c| c.is_ascii_lowercase())
                && !sub.is_empty()
                && (stem.len() == 1 || GREEK.contains(&stem))
        }
    }
}

#[test]
fn every_variable_name_follows_the_one_naming_rule() {
    let names = names_of_every_unit();
    let outputs = ["x", "V", "deviation", "gamma", "beta", "alpha", "h", "q"];
    let broken: Vec<_> = names
        .iter()
        .filter(|(_, n)| !follows_the_naming_rule(n, &outputs))
        .collect();
    assert!(broken.is_empty(), "names against the rule: {broken:?}");
    assert!(names.len() > 150, "{} names read", names.len());
    // The rule refuses what it must.
    for bad in [
        "hold_step",
        "x_In",
        "foo_in",
        "aero_n",
        "beta_",
        "2x",
        "line-feedback",
    ] {
        assert!(!follows_the_naming_rule(bad, &outputs), "{bad}");
    }
}

/// The variables both units carry with one meaning are one declaration
/// (`rocket_fmu_common::shared`): the same variable, at the same value
/// reference, in both descriptions.
#[test]
fn the_shared_variables_are_the_same_in_both_units() {
    use rocket_fmu_common::shared;
    for v in [
        shared::SERVO_FREQUENCY,
        shared::SERVO_DAMPING,
        shared::SERVO_RATE_LIMIT,
        shared::CANARD_LIMIT,
        shared::W_X,
        shared::W_Z,
    ] {
        let find = |info: &fmi_unit::description::ModelInfo| {
            info.variables.iter().find(|x| x.name == v.name).copied()
        };
        let (g, p) = (find(&INFO), find(&rocket_plant_unit::INFO));
        let (g, p) = (g.expect(v.name), p.expect(v.name));
        assert_eq!(g, p, "{}", v.name);
        assert_eq!(Variable { vr: g.vr, ..v }, g, "{}", v.name);
    }
}
