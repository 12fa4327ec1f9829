//! What an independent FMI 2.0.5 checker found, pinned (each test failed on
//! the units before the fix): statuses the unit cannot provide are
//! `fmi2Discard`, the resources folder belongs to the instance and not to its
//! state, every refusal names the variable and value that caused it, the
//! descriptions state the mass table's coverage, and the documented
//! leniencies behave as documented.
// The raw calls of an importer: each keeps the standard's contract (valid
// instance, arrays of the given length), which is what these tests check the
// unit against.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::*;
use fmi_export::fmi2::types::fmi2Status::*;
use fmi_export::fmi2::types::*;
use rocket_guidance::params::{self, REAL, Range};
use rocket_guidance_fmu::vr;
use std::path::PathBuf;

/// A resources folder of its own, with the bundled tables.
fn own_resources(name: &str) -> PathBuf {
    let d = std::env::temp_dir()
        .join(format!("rg conformance {} {name}", std::process::id()))
        .join("resources");
    std::fs::create_dir_all(&d).unwrap();
    for (n, t) in rocket_guidance_fmu::bundled_tables() {
        std::fs::write(d.join(n), t).unwrap();
    }
    d
}

fn instance_at(name: &str, resources: &std::path::Path) -> fmi2_import::Instance {
    fmu()
        .instantiate(name, &guid(), Some(&fmi2_import::file_uri(resources)), true)
        .unwrap()
}

/// Point 1: Every status kind the unit cannot provide, through every typed status
/// function: fmi2Discard, the reason in logStatusDiscard, the instance as it
/// was (it steps on, and the statuses it can provide still answer).
#[test]
fn unavailable_statuses_are_discards_with_a_reason() {
    let i = instance("status");
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    assert_eq!(i.do_step(0.0, 0.01), fmi2OK);
    let before = i.get_real(&[vr::ALPHA, vr::BETA]).unwrap();
    let a = i.api();
    let kinds = [
        FMI2_DO_STEP_STATUS,
        FMI2_PENDING_STATUS,
        FMI2_LAST_SUCCESSFUL_TIME,
        FMI2_TERMINATED,
    ];
    for kind in kinds {
        let (mut st, mut r, mut n, mut b, mut s) = (fmi2OK, 0.0, 0, 0, std::ptr::null());
        let calls: [(&str, fmi2Status, bool); 5] = unsafe {
            [
                ("fmi2GetStatus", (a.fmi2GetStatus)(i.c, kind, &mut st), true),
                (
                    "fmi2GetRealStatus",
                    (a.fmi2GetRealStatus)(i.c, kind, &mut r),
                    kind != FMI2_LAST_SUCCESSFUL_TIME,
                ),
                (
                    "fmi2GetIntegerStatus",
                    (a.fmi2GetIntegerStatus)(i.c, kind, &mut n),
                    true,
                ),
                (
                    "fmi2GetBooleanStatus",
                    (a.fmi2GetBooleanStatus)(i.c, kind, &mut b),
                    kind != FMI2_TERMINATED,
                ),
                (
                    "fmi2GetStringStatus",
                    (a.fmi2GetStringStatus)(i.c, kind, &mut s),
                    true,
                ),
            ]
        };
        let m = i.messages();
        for (func, status, unavailable) in calls {
            if unavailable {
                assert_eq!(status, fmi2Discard, "{func}({kind})");
                assert!(
                    m.iter().any(|(s, c, t)| *s == fmi2Discard
                        && c == "logStatusDiscard"
                        && t.starts_with(func)
                        && t.contains(&format!("status kind {kind}"))),
                    "{func}({kind}): {m:?}"
                );
            } else {
                assert_eq!(status, fmi2OK, "{func}({kind})");
            }
        }
    }
    assert_eq!(i.last_successful_time(), Ok(0.01));
    assert_eq!(i.get_real(&[vr::ALPHA, vr::BETA]).unwrap(), before);
    assert_eq!(i.do_step(0.01, 0.01), fmi2OK, "{:?}", i.messages());
}

/// Point 2: A state taken before initialization from an instance whose resources
/// folder is then deleted, set into (or deserialized by) another instance:
/// that instance initializes from its own folder.
#[test]
fn a_restored_state_reads_the_restoring_instances_resources() {
    let gone = own_resources("gone");
    let kept = own_resources("kept");
    let a = instance_at("a", &gone);
    assert_eq!(a.set_real(&[vr::T0], &[50_000.0]), fmi2OK);
    let s = a.get_state().unwrap();
    let bytes = a.serialize(&s).unwrap();
    std::fs::remove_dir_all(gone.parent().unwrap()).unwrap();
    let reference = instance_at("ref", &kept);
    assert_eq!(reference.set_real(&[vr::T0], &[50_000.0]), fmi2OK);
    assert_eq!(reference.initialize(0.0, None), fmi2OK);
    let want = reference
        .get_real(&[vr::ALPHA, vr::BETA, vr::THRUST])
        .unwrap();

    let b = instance_at("b", &kept);
    assert_eq!(b.set_state(&s), fmi2OK);
    assert_eq!(b.initialize(0.0, None), fmi2OK, "{:?}", b.messages());
    assert_eq!(
        b.get_real(&[vr::ALPHA, vr::BETA, vr::THRUST]).unwrap(),
        want
    );

    let c = instance_at("c", &kept);
    let s2 = c.deserialize(&bytes).unwrap();
    assert_eq!(c.set_state(&s2), fmi2OK);
    assert_eq!(c.initialize(0.0, None), fmi2OK, "{:?}", c.messages());
    assert_eq!(
        c.get_real(&[vr::ALPHA, vr::BETA, vr::THRUST]).unwrap(),
        want
    );
    a.free_state(s);
    c.free_state(s2);
}

/// Point 3: Every bounded Real parameter refused just outside its range, with a
/// message that names it and the value given; the mass-table refusals name
/// the table (by file) and t_a's value, not t_a's value under the table's
/// name.
#[test]
fn every_refusal_names_the_variable_and_the_value() {
    for p in REAL
        .iter()
        .filter(|p| p.scope == params::Scope::Both || p.id == vr::ALPHA_TOLERANCE)
    {
        let bad = match p.range {
            Range::Finite => f64::NAN,
            Range::Positive | Range::PositiveAtMost(_) => 0.0,
            Range::NonNegative | Range::NonNegativeAtMost(_) => -1.0,
            Range::Open { max, .. } => max,
        };
        let i = instance("refusal");
        assert_eq!(i.set_real(&[p.id], &[bad]), fmi2OK);
        assert_eq!(i.initialize(0.0, None), fmi2Error, "{}", p.name);
        let m = i.messages();
        let want = format!("parameter {} = {bad} is invalid", p.name);
        assert!(m.iter().any(|(_, _, t)| t.contains(&want)), "{want}: {m:?}");
    }
    // A burn longer than the mass table: the table is at fault, t_a named
    // with its value.
    let i = instance("coverage");
    assert_eq!(i.set_real(&[vr::T_A], &[3.15]), fmi2OK);
    assert_eq!(i.initialize(0.0, None), fmi2Error);
    let m = i.messages();
    assert!(
        m.iter()
            .any(|(_, _, t)| t.contains("parameter massTable = '")
                && t.contains("mass.csv'")
                && t.contains("t_a = 3.15")
                && !t.contains("massTable = 3.15")),
        "{m:?}"
    );
    // J(t_a) <= 0 from the table: every row positive, the cubic through them
    // (four rows: not-a-knot is the one cubic) dips to -47 at t_a = 3 s.
    let dir = own_resources("negative J");
    std::fs::write(
        dir.join("mass.csv"),
        "t,J,xi\n0,124,0.5\n1,124,0.5\n2,10,0.5\n4,124,0.5\n",
    )
    .unwrap();
    let i = instance_at("J", &dir);
    assert_eq!(i.initialize(0.0, None), fmi2Error);
    let m = i.messages();
    assert!(
        m.iter()
            .any(|(_, _, t)| t.contains("parameter massTable = '") && t.contains("J(3) = -47")),
        "{m:?}"
    );
}

/// Point 4: The model description says that the mass table must cover [0, t_a].
#[test]
fn the_descriptions_state_the_mass_tables_coverage() {
    let xml = fmi_export::fmi2::description::model_description(&rocket_guidance_fmu::INFO);
    for name in ["t_a", "massTable"] {
        let at = xml.find(&format!("name=\"{name}\"")).unwrap();
        let line = &xml[at..at + xml[at..].find('\n').unwrap()];
        assert!(
            line.contains("covering [0, t_a]") || line.contains("cover [0, t_a]"),
            "{line}"
        );
    }
}

/// Point 5: The deliberate leniencies, as documented: inputs set from
/// instantiation on; parameters and inputs read in initialization mode;
/// outputs read after a set, without a step, are the last communication
/// point's.
#[test]
fn the_documented_leniencies() {
    let i = instance("lenient");
    // (a) An input before fmi2EnterInitializationMode.
    assert_eq!(i.set_real(&[vr::V_IN], &[905.0]), fmi2OK);
    let a = i.api();
    unsafe {
        assert_eq!((a.fmi2SetupExperiment)(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(i.c), fmi2OK);
    }
    // (b) Parameters and inputs read in initialization mode.
    assert_eq!(
        i.get_real(&[vr::T0, vr::V_IN, vr::THETA]).unwrap(),
        vec![23_000.0, 905.0, 15f64.to_radians()]
    );
    assert_eq!(i.get_integer(&[vr::ATMOSPHERE]).unwrap(), vec![1]);
    unsafe { assert_eq!((a.fmi2ExitInitializationMode)(i.c), fmi2OK) };
    assert_eq!(i.do_step(0.0, 0.01), fmi2OK);
    // (c) A set, no step: the outputs are still those of t = 0.01 s.
    let out = [vr::ALPHA, vr::BETA, vr::V, vr::X];
    let before = i.get_real(&out).unwrap();
    assert_eq!(i.set_real(&[vr::X_IN, vr::V_IN], &[1.0, 2.0]), fmi2OK);
    assert_eq!(i.get_real(&out).unwrap(), before);
}
