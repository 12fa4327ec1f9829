use super::*;

/// build.rs's columns are, bit for bit, what the library's parser
/// reads from the bundled file, and they make the same table.
#[test]
fn the_arrays_start_as_the_bundled_table() {
    let t = tables::parse_aero(params::EXAMPLE_AERO_CSV, "aero.csv").unwrap();
    let a = AeroArrays::default();
    assert_eq!(a.n as usize, t.rows.len());
    for (c, column) in a.columns.iter().enumerate() {
        let parsed: Vec<u64> = t.rows.iter().map(|r| r[c].to_bits()).collect();
        let ours: Vec<u64> = column.iter().map(|x| x.to_bits()).collect();
        assert_eq!(ours, parsed, "{}", tables::AERO_HEADER[c]);
        assert_eq!(AERO_ARRAYS[c].start, column.as_slice());
        assert_eq!(
            AERO_ARRAYS[c].name,
            format!("aero.{}", tables::AERO_HEADER[c])
        );
    }
    assert_eq!(a.table().unwrap().rows, t.rows);
}

/// Changing aero.n leaves the arrays unset, and the table says which.
#[test]
fn a_new_length_needs_every_value() {
    let mut r = Rocket::default();
    assert!(r.set_dimension(AERO_N_VR, 5));
    assert!(r.aero.used);
    let e = r.aero.table().unwrap_err().to_string();
    assert!(
        e.contains("aero.mach[0] is not set") && e.contains("aero.n = 5"),
        "{e}"
    );
    for c in 0..9 {
        assert!(r.set_real_array(AERO_ARRAY_VR + c, &[0.0, 1.0, 2.0, 3.0, 4.0]));
    }
    assert!(r.aero.table().is_ok());
    assert!(r.set_real_array(AERO_ARRAY_VR, &[0.0, 2.0, 1.0, 3.0, 4.0]));
    let e = r.aero.table().unwrap_err().to_string();
    assert!(e.contains("the aero.* arrays") && e.contains("mach"), "{e}");
    assert!(!r.set_real_array(AERO_ARRAY_VR + 9, &[]));
    assert!(!r.set_dimension(AERO_N_VR + 1, 5));
    assert_eq!(r.real_array(AERO_ARRAY_VR + 9), None);
}

/// Each registry parameter is the FMI variable of its name, with its id,
/// unit, display unit, default and description, in both scopes as it
/// should be.
#[test]
fn the_variables_are_the_registry() {
    const G: [Variable; parameter_count(Scope::Guidance)] = parameters(Scope::Guidance);
    const B: [Variable; parameter_count(Scope::Both)] = parameters(Scope::Both);
    for p in &REAL {
        for (vars, scope) in [(&G[..], Scope::Guidance), (&B[..], Scope::Both)] {
            let v = vars.iter().find(|v| v.name == p.name);
            if !in_scope(p, scope) {
                assert!(v.is_none(), "{} in {scope:?}", p.name);
                continue;
            }
            let v = v.unwrap_or_else(|| panic!("{} missing in {scope:?}", p.name));
            assert_eq!(v.vr, p.id);
            assert_eq!(v.description, p.description);
            assert_eq!((v.causality, v.variability), (Parameter, Fixed));
            let Kind::Real {
                start,
                unit,
                display_unit,
                ..
            } = v.kind
            else {
                panic!("{} is not Real", p.name)
            };
            assert_eq!(start.map(f64::to_bits), Some(p.default.to_bits()));
            assert_eq!(unit, p.unit.symbol());
            assert_eq!(display_unit, p.unit.display().map(|d| d.0));
            if let Some(u) = unit {
                assert!(UNITS.iter().any(|x| x.name == u), "{u} not declared");
            }
        }
    }
    // The Real parameters in scope, the atmosphere and the tables.
    assert_eq!(G.len(), REAL.len() + 1 + TABLES.len());
    let both = REAL.iter().filter(|p| p.scope == Scope::Both).count();
    assert_eq!(B.len(), both + 1 + TABLES.len());
    let a = G.iter().find(|v| v.name == "atmosphere").unwrap();
    assert_eq!(a.vr, ATMOSPHERE.id);
    for t in &TABLES {
        let v = G.iter().find(|v| v.name == t.name).unwrap();
        assert_eq!(
            (v.vr, v.kind),
            (
                t.id,
                Kind::String {
                    start: Some(t.start)
                }
            )
        );
    }
}

#[test]
fn get_and_set_go_through_the_registry() {
    let mut r = Rocket::default();
    for p in &REAL {
        assert_eq!(r.get_real(Scope::Guidance, p.id), Some(p.default));
        assert!(r.set_real(Scope::Guidance, p.id, -3.5));
        assert_eq!((p.get)(&r.params), -3.5);
        // A unit of the other scope does not see a guidance-only one.
        let both = matches!(p.scope, Scope::Both);
        assert_eq!(r.get_real(Scope::Both, p.id).is_some(), both, "{}", p.name);
        assert_eq!(r.set_real(Scope::Both, p.id, 1.0), both, "{}", p.name);
    }
    assert_eq!(r.get_real(Scope::Guidance, 99), None);
    assert!(!r.set_real(Scope::Guidance, 99, 1.0));
    for m in Atmosphere::ALL {
        assert!(r.set_integer(ATMOSPHERE.id, m.number()));
        assert_eq!(r.get_integer(ATMOSPHERE.id), Some(m.number()));
        assert_eq!(r.params.atmosphere, m);
    }
    assert_eq!(ATMOSPHERE_ENUM.items.len(), Atmosphere::ALL.len());
}

#[test]
fn the_state_encoding_round_trips_and_refuses_leftovers() {
    let r = Rocket::default();
    let b = encode(&r);
    assert_eq!(decode::<Rocket>(&b).unwrap(), r);
    let mut longer = b.clone();
    longer.push(0);
    assert!(
        decode::<Rocket>(&longer)
            .unwrap_err()
            .to_string()
            .contains("1 unexpected bytes")
    );
    assert!(decode::<Rocket>(&b[..b.len() - 3]).is_err());
}
