use super::*;

#[test]
fn ids_are_in_order_and_names_and_flags_unique() {
    for w in REAL.windows(2) {
        assert!(w[0].id < w[1].id, "{} before {}", w[0].name, w[1].name);
    }
    for (i, a) in REAL.iter().enumerate() {
        for b in &REAL[i + 1..] {
            assert_ne!(a.name, b.name);
            assert_ne!(a.flag, b.flag);
        }
        assert_eq!(by_id(a.id).map(|p| p.name), Some(a.name));
        assert_eq!(find(a.name).map(|p| p.id), Some(a.id));
    }
    assert!(by_id(0).is_none() && by_id(17).is_none() && by_id(1000).is_none());
}

#[test]
fn defaults_are_the_paper_example() {
    let p = Parameters::default();
    for r in &REAL {
        assert_eq!((r.get)(&p).to_bits(), r.default.to_bits(), "{}", r.name);
    }
    assert_eq!(THETA.default, 15f64.to_radians());
    assert_eq!(p.atmosphere, Atmosphere::Paper);
    p.validate().unwrap();
}

#[test]
fn get_and_set_reach_the_named_field_and_only_it() {
    for (i, r) in REAL.iter().enumerate() {
        let mut p = Parameters::default();
        p.set(r.name, 0.123_456).unwrap();
        assert_eq!(p.get(r.name), Some(0.123_456));
        for (j, other) in REAL.iter().enumerate() {
            if i != j {
                assert_eq!(
                    (other.get)(&p),
                    other.default,
                    "{} moved {}",
                    r.name,
                    other.name
                );
            }
        }
    }
    assert!(
        Parameters::default()
            .set("nope", 1.0)
            .unwrap_err()
            .to_string()
            .contains("'nope'")
    );
    assert_eq!(Parameters::default().get("nope"), None);
}

/// The base exponents are those the symbol spells (parsed here: factors
/// of kg, m, s, rad, N and Hz with optional powers, `/` before the
/// denominator),
/// and only the angles display in degrees, 180/π of them.
#[test]
fn units_are_what_their_symbols_say() {
    fn parse(symbol: &str) -> [i8; 4] {
        let mut e = [0i8; 4];
        for (k, part) in symbol.split('/').enumerate() {
            let sign = if k == 0 { 1 } else { -1 };
            let base = part.trim_end_matches(|c: char| c.is_ascii_digit());
            let power: i8 = part[base.len()..].parse().unwrap_or(1);
            let i = match base {
                "kg" => 0,
                "m" => 1,
                "s" => 2,
                "rad" => 3,
                "N" => {
                    // N = kg m / s2
                    e[0] += sign;
                    e[1] += sign;
                    e[2] -= 2 * sign;
                    continue;
                }
                "Hz" => {
                    // Hz = 1 / s
                    e[2] -= sign;
                    continue;
                }
                other => panic!("unknown base unit {other}"),
            };
            e[i] += sign * power;
        }
        e
    }
    for u in SiUnit::ALL {
        let s = u.symbol().unwrap();
        assert_eq!(u.base(), parse(s), "{s}");
        match u.display() {
            // Curvature in deg/km, the rest rad -> deg.
            Some(("deg/km", f)) => {
                assert_eq!(s, "rad/m");
                assert_eq!(f, 180.0 / std::f64::consts::PI * 1000.0);
            }
            Some((d, f)) => {
                assert!(
                    s.starts_with("rad") && d == s.replacen("rad", "deg", 1),
                    "{s}"
                );
                assert_eq!(f, 180.0 / std::f64::consts::PI);
            }
            None => assert!(!s.starts_with("rad"), "{s}"),
        }
    }
    assert_eq!(
        (
            SiUnit::One.symbol(),
            SiUnit::One.base(),
            SiUnit::One.display()
        ),
        (None, [0; 4], None)
    );
    let symbols: Vec<_> = SiUnit::ALL.iter().map(|u| u.symbol().unwrap()).collect();
    assert_eq!(
        symbols,
        [
            "m", "m2", "m/s", "m/s2", "s", "kg", "N", "rad", "rad/s", "rad/s2", "rad/m", "Hz"
        ]
    );
}

/// The range in words, and the refusal that names the parameter, its
/// value, the range and the unit.
#[test]
fn ranges_read_as_written_and_refusals_say_so() {
    let nan = f64::NAN;
    let texts = [
        (V0.range.text("V0"), "V0 > 0"),
        (T0.range.text("T0"), "T0 >= 0"),
        (M_F.range.text("m_f"), "0 < m_f <= m0"),
        (T_TR.range.text("t_tr"), "0 <= t_tr <= t_a"),
        (THETA.range.text("theta"), "-90 deg < theta < 90 deg"),
        (H0.range.text("h0"), ""),
    ];
    for (got, want) in texts {
        assert_eq!(got, want);
    }
    let refusals = [
        (
            V0.check(0.0, nan),
            "parameter V0 = 0 is invalid: expected a finite value with V0 > 0 (m/s)",
        ),
        (
            M_F.check(601.0, 600.0),
            "parameter m_f = 601 is invalid: expected a finite value with 0 < m_f <= m0 (kg)",
        ),
        (
            H0.check(nan, nan),
            "parameter h0 = NaN is invalid: expected a finite value (m)",
        ),
        (
            CD0_FACTOR.check(f64::INFINITY, nan),
            "parameter cd0Factor = inf is invalid: expected a finite value",
        ),
    ];
    for (got, want) in refusals {
        assert_eq!(got.unwrap_err().to_string(), want);
    }
    assert_eq!(M_F.range.bound(), Some("m0"));
    assert_eq!(T_TR.range.bound(), Some("t_a"));
    assert_eq!(V0.range.bound(), None);
    assert!(M_F.check(600.0, 600.0).is_ok() && T_TR.check(3.0, 3.0).is_ok());
}

/// Each factor multiplies its own column, and only it.
#[test]
fn factors_scale_their_columns() {
    let aero = crate::tables::parse_aero(EXAMPLE_AERO_CSV, "aero.csv").unwrap();
    let mass = crate::tables::parse_mass(EXAMPLE_MASS_CSV, "mass.csv").unwrap();
    let f = Factors {
        cd0: 2.0,
        cla: 3.0,
        clb: 5.0,
        cma: 7.0,
        cmb: 11.0,
        cmq: 13.0,
        j: 17.0,
        xi: 19.0,
    };
    let (a, m) = f.apply(&aero, &mass).unwrap();
    let aero_factors = [1.0, 2.0, 1.0, 1.0, 3.0, 5.0, 7.0, 11.0, 13.0];
    for (r, s) in aero.rows.iter().zip(&a.rows) {
        for c in 0..9 {
            assert_eq!(s[c], r[c] * aero_factors[c], "aero column {c}");
        }
    }
    for (r, s) in mass.rows.iter().zip(&m.rows) {
        assert_eq!(*s, [r[0], r[1] * 17.0, r[2] * 19.0]);
    }
    let bad = Factors { j: 0.0, ..f };
    assert_eq!(bad.apply(&aero, &mass).unwrap_err().name, "JFactor");
}

/// The solver's own settings (no interface exposes them) at their bounds.
#[test]
fn solver_settings_are_checked_at_their_bounds() {
    let ok = SolverOptions::default();
    let with = |f: &dyn Fn(&mut SolverOptions)| {
        let mut o = ok;
        f(&mut o);
        o.validate().map_err(|e| e.name)
    };
    assert_eq!(with(&|_| {}), Ok(()));
    assert_eq!(with(&|o| o.iteration.alpha_max = 0.0), Err("alphaMax"));
    assert_eq!(with(&|o| o.iteration.alpha_max = 1.5), Err("alphaMax"));
    assert_eq!(with(&|o| o.iteration.alpha_max = 1.49), Ok(()));
    assert_eq!(with(&|o| o.iteration.alpha_max = 1e-9), Ok(()));
    assert_eq!(
        with(&|o| o.iteration.max_iterations = 0),
        Err("maxIterations")
    );
    assert_eq!(with(&|o| o.iteration.max_iterations = 1), Ok(()));
    assert_eq!(with(&|o| o.refinement = 21), Err("refinement"));
    assert_eq!(with(&|o| o.refinement = 20), Ok(()));
    assert_eq!(with(&|o| o.dt = 0.0), Err("dt"));
    assert_eq!(
        with(&|o| o.iteration.tolerance = 0.0),
        Err("alphaTolerance")
    );
}

#[test]
fn descriptions_state_the_ranges() {
    for r in &REAL {
        let text = r.range.text(r.name);
        assert!(
            r.description.contains(&text),
            "{}: '{}' lacks '{text}'",
            r.name,
            r.description
        );
        if let Some(b) = r.range.bound() {
            assert!(
                find(b).is_some(),
                "{} is bounded by an unknown '{b}'",
                r.name
            );
        }
    }
}

/// A range's `min` and `max` are exactly the doubles [`Range::allows`]
/// accepts at its edges: the bound itself allowed, the next double out
/// refused; an `AtMost` range's upper bound (another parameter's value) and
/// a finite range have none.
#[test]
fn every_ranges_bounds_are_the_edges_it_allows() {
    for p in &REAL {
        let (min, max) = p.range.bounds();
        let far = 1e300;
        match p.range {
            Range::Finite => assert_eq!((min, max), (None, None), "{}", p.name),
            Range::PositiveAtMost(_) | Range::NonNegativeAtMost(_) => assert_eq!(max, None),
            _ => {}
        }
        if let Some(m) = min {
            assert!(p.range.allows(m, far), "{} min {m:e}", p.name);
            assert!(
                !p.range.allows(m.next_down(), far),
                "{} below {m:e}",
                p.name
            );
        }
        if let Some(m) = max {
            assert!(p.range.allows(m, far), "{} max {m:e}", p.name);
            assert!(!p.range.allows(m.next_up(), far), "{} above {m:e}", p.name);
        }
    }
    assert_eq!(Range::Positive.bounds(), (Some(f64::from_bits(1)), None));
    assert_eq!(Range::NonNegative.bounds(), (Some(0.0), None));
    assert_eq!(
        THETA.range.bounds().1,
        Some(std::f64::consts::FRAC_PI_2.next_down())
    );
    assert_eq!(Range::NonNegativeAtMost("t_a").bounds(), (Some(0.0), None));
}
