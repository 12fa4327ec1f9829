//! The unit seen from C: `tests/c/importer.c`, compiled against the official
//! FMI 2.0 headers, takes all 34 functions through the standard's function
//! types and runs 1 s of the 50 kN case, a snapshot replay and the calls that do
//! not apply. Its numbers must equal the library's.

mod common;

use rocket_guidance::guidance::{Guidance, SolverOptions};
use rocket_guidance::model::Parameters;
use std::path::Path;
use std::process::Command;
use std::sync::Arc;

#[test]
fn a_c_importer_built_on_the_official_headers_runs_the_unit() {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let exe = std::env::temp_dir().join(format!("rg-c-importer-{}", std::process::id()));
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(&cc)
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-O1", "-I"])
        .arg(here.join("../../third_party/fmi2-headers"))
        .arg(here.join("tests/c/importer.c"))
        .args(["-ldl", "-o"])
        .arg(&exe)
        .output()
        .expect("a C compiler");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(&exe)
        .arg(common::so_path())
        .arg(common::guid())
        .arg(fmi2_import::file_uri(&common::resources()))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let field = |k: &str| -> f64 {
        stdout
            .split_whitespace()
            .find_map(|w| w.strip_prefix(&format!("{k}=")))
            .unwrap()
            .parse()
            .unwrap()
    };
    assert_eq!(field("loaded"), 34.0);
    let (aero, mass) = rocket_guidance::model::example_tables();
    let p = Parameters::paper_example(50_000.0);
    let mut g = Guidance::new(
        Arc::new(p.build(&aero, &mass).unwrap()),
        SolverOptions::default(),
    )
    .unwrap();
    let mut t = 0.0;
    for k in 1..=1000 {
        t = k as f64 * 1e-3;
        g.step_to(t, |_| {}).unwrap();
    }
    let s = g.current();
    // The C side steps from k·1e-3 by 1e-3, the library to k·1e-3: the grids
    // coincide up to rounding in the last bit of t.
    for (k, v) in [("alpha", s.alpha), ("beta", s.beta), ("V", s.v), ("x", s.x)] {
        assert!(
            (field(k) - v).abs() <= 1e-11 * v.abs().max(1.0),
            "{k}: C {} vs library {v}",
            field(k)
        );
    }
    assert_eq!(field("stage"), 1.0);
    // The last successful time is the C side's own t + h, to the bit,
    // though the unit's clock is its own sum of the steps (the anchor
    // rule), a few ulp away.
    assert_eq!(field("last"), t);
    let clock = (0..1000).fold(0.0, |c, _| c + 1e-3);
    assert!(clock != t && (clock - t).abs() < 1e-14);
    std::fs::remove_file(exe).ok();
}
