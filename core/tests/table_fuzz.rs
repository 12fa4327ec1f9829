//! The table loader against arbitrary and mutated input (proptest): it never
//! panics or hangs, and whatever it accepts is a table the spline can take.
//! A coverage-guided fuzz target for the same loader is in `fuzz/` (cargo fuzz).

use proptest::prelude::*;
use rocket_guidance::aero::Aerodynamics;
use rocket_guidance::model::{EXAMPLE_AERO_CSV, EXAMPLE_MASS_CSV};
use rocket_guidance::tables::{load_aero, parse_aero, parse_mass};

fn check(text: &str) {
    if let Ok(t) = parse_aero(text, "fuzz.csv") {
        assert!(t.rows.len() >= 4);
        assert!(t.rows.windows(2).all(|w| w[1][0] > w[0][0]));
        assert!(t.rows.iter().flatten().all(|v| v.is_finite()));
        let a = Aerodynamics::new(&t);
        let (lo, hi) = a.mach_range();
        for m in [lo - 1.0, lo, 0.5 * (lo + hi), hi, hi + 1.0] {
            let (c, _) = a.coeffs(m);
            assert!(c.cla.is_finite() || hi - lo > 1e300);
        }
    }
    let _ = parse_mass(text, "fuzz.csv");
}

/// A mutation of a valid file: replace, insert or delete characters.
fn mutate(base: &str, edits: &[(usize, u8, u8)]) -> String {
    let mut b = base.as_bytes().to_vec();
    for &(pos, kind, byte) in edits {
        if b.is_empty() {
            break;
        }
        let p = pos % b.len();
        let c = b",.-e0123456789# \r\nNaNinf\t"[byte as usize % 25];
        match kind % 3 {
            0 => b[p] = c,
            1 => b.insert(p, c),
            _ => {
                b.remove(p);
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 20_000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(s in ".{0,400}") {
        check(&s);
    }

    #[test]
    fn arbitrary_bytes_never_panic(b in proptest::collection::vec(any::<u8>(), 0..400)) {
        check(&String::from_utf8_lossy(&b));
    }

    #[test]
    fn mutated_valid_files_never_panic(edits in proptest::collection::vec((any::<usize>(), any::<u8>(), any::<u8>()), 1..8)) {
        check(&mutate(EXAMPLE_AERO_CSV, &edits));
        let _ = parse_mass(&mutate(EXAMPLE_MASS_CSV, &edits), "fuzz.csv");
    }
}

#[test]
fn huge_empty_and_binary_files_are_refused_with_a_reason() {
    let d = std::env::temp_dir().join(format!("rg-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let huge = d.join("huge.csv");
    std::fs::File::create(&huge)
        .unwrap()
        .set_len(100 << 20)
        .unwrap(); // sparse: 100 MiB
    let e = load_aero(&huge).unwrap_err().to_string();
    assert!(e.contains("more than"), "{e}");
    let empty = d.join("empty.csv");
    std::fs::write(&empty, "").unwrap();
    assert!(
        load_aero(&empty)
            .unwrap_err()
            .to_string()
            .contains("no header")
    );
    let binary = d.join("binary.csv");
    std::fs::write(&binary, [0u8, 159, 146, 150, 0, 255]).unwrap();
    assert!(
        load_aero(&binary)
            .unwrap_err()
            .to_string()
            .contains("not UTF-8")
    );
    std::fs::remove_dir_all(d).unwrap();
}
