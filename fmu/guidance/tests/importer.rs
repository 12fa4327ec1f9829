//! RocketGuidance loaded as an importer loads it: dlopen of the built cdylib,
//! the 34 functions by name.
// The raw calls of an importer: each keeps the standard's contract (valid
// instance, arrays of the given length), which is what these tests check the
// unit against.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::*;
use fmi_export::fmi2::types::fmi2Status::{self, *};
use rocket_guidance::guidance::{Guidance, SolverOptions};
use rocket_guidance::model::Parameters;
use rocket_guidance_fmu::vr;
use std::sync::Arc;

const OUT: [u32; 5] = [vr::ALPHA, vr::BETA, vr::V, vr::X, vr::MACH];

/// The library's solver on the paper's example with the bundled tables (the
/// FMU's defaults).
fn library(thrust: f64) -> Guidance {
    let model = rocket_guidance::model::FlightModel::paper_example(thrust).unwrap();
    Guidance::new(Arc::new(model), SolverOptions::default()).unwrap()
}

fn run(inst: &fmi2_import::Instance, t_end: f64, h: f64) -> Vec<Vec<f64>> {
    let mut rows = vec![inst.get_real(&OUT).unwrap()];
    let n = (t_end / h).round() as u32;
    for k in 0..n {
        assert_eq!(
            inst.do_step(k as f64 * h, h),
            fmi2OK,
            "{:?}",
            inst.messages()
        );
        rows.push(inst.get_real(&OUT).unwrap());
    }
    rows
}

#[test]
fn exports_all_34_functions() {
    assert_eq!(fmi2_import::FUNCTIONS.len(), 34);
    let _ = fmu(); // Fmu::load resolves every one of them, or fails
}

#[test]
fn full_simulation_equals_the_library_on_the_same_grid() {
    // The library's grid at dt = 1 ms on [0, 2.6] is 2.6 k / 2600; drive the
    // FMU to exactly those times: results must be identical to the bit.
    let lib = library(23_000.0).run(2.6);
    let inst = instance("bit-exact");
    assert_eq!(inst.initialize(0.0, Some(25.0)), fmi2OK);
    let s0 = inst.get_real(&[vr::ALPHA, vr::BETA]).unwrap();
    assert_eq!(s0, vec![lib.samples[0].alpha, lib.samples[0].beta]);
    for w in lib.samples.windows(2) {
        assert_eq!(inst.do_step(w[0].t, w[1].t - w[0].t), fmi2OK);
        let v = inst.get_real(&[vr::ALPHA, vr::BETA, vr::V, vr::X]).unwrap();
        assert_eq!(
            v,
            vec![w[1].alpha, w[1].beta, w[1].v, w[1].x],
            "at t = {}",
            w[1].t
        );
    }
    assert_eq!(
        inst.get_integer(&[vr::ITERATIONS, vr::STAGE]).unwrap()[1],
        1
    );
}

#[test]
fn communication_steps_larger_than_dt_are_split() {
    let a = instance("fine");
    let b = instance("coarse");
    assert_eq!(a.initialize(0.0, None), fmi2OK);
    assert_eq!(b.initialize(0.0, None), fmi2OK);
    let fine = run(&a, 4.0, 1e-3);
    let coarse = run(&b, 4.0, 0.1); // 100 internal steps of 1 ms per communication step
    let (f, c) = (fine.last().unwrap(), coarse.last().unwrap());
    for i in 0..OUT.len() {
        assert!(
            (f[i] - c[i]).abs() <= 1e-12 * f[i].abs().max(1.0),
            "{i}: {} vs {}",
            f[i],
            c[i]
        );
    }
    assert_eq!(b.get_integer(&[vr::STAGE]).unwrap(), vec![3]);
}

#[test]
fn rollback_replays_bit_identically() {
    let inst = instance("rollback");
    assert_eq!(inst.initialize(0.0, None), fmi2OK);
    run(&inst, 1.0, 0.01);
    let s = inst.get_state().unwrap();
    let first: Vec<Vec<f64>> = (0..50)
        .map(|k| {
            assert_eq!(inst.do_step(1.0 + k as f64 * 0.01, 0.01), fmi2OK);
            inst.get_real(&OUT).unwrap()
        })
        .collect();
    assert_eq!(inst.set_state(&s), fmi2OK);
    let again: Vec<Vec<f64>> = (0..50)
        .map(|k| {
            assert_eq!(inst.do_step(1.0 + k as f64 * 0.01, 0.01), fmi2OK);
            inst.get_real(&OUT).unwrap()
        })
        .collect();
    assert_eq!(first, again);
    // Serialized, restored into a fresh instance: the same continuation.
    let bytes = inst.serialize(&s).unwrap();
    assert_eq!(inst.free_state(s), fmi2OK);
    let other = instance("restored");
    let s2 = other.deserialize(&bytes).unwrap();
    assert_eq!(other.set_state(&s2), fmi2OK);
    let third: Vec<Vec<f64>> = (0..50)
        .map(|k| {
            assert_eq!(
                other.do_step(1.0 + k as f64 * 0.01, 0.01),
                fmi2OK,
                "{:?}",
                other.messages()
            );
            other.get_real(&OUT).unwrap()
        })
        .collect();
    assert_eq!(first, third);
    other.free_state(s2);
}

#[test]
fn corrupt_and_foreign_states_are_refused() {
    let inst = instance("states");
    assert_eq!(inst.initialize(0.0, None), fmi2OK);
    let s = inst.get_state().unwrap();
    let bytes = inst.serialize(&s).unwrap();
    inst.free_state(s);
    inst.messages();
    let mut flipped = bytes.clone();
    flipped[bytes.len() / 2] ^= 0x40;
    let mut version = bytes.clone();
    version[8] = version[8].wrapping_add(1);
    for (what, b) in [
        ("truncated", bytes[..bytes.len() - 7].to_vec()),
        ("corrupted", flipped),
        ("version", version),
        ("magic", b"not a state at all".to_vec()),
        ("magic", Vec::new()),
    ] {
        assert_eq!(inst.deserialize(&b).unwrap_err(), fmi2Error, "{what}");
        let m = inst.messages();
        assert!(
            m.iter()
                .any(|(_, _, t)| t.contains("refused") && t.contains(what)),
            "{what}: {m:?}"
        );
    }
    // The instance is still usable.
    assert_eq!(inst.do_step(0.0, 0.01), fmi2OK);
}

#[test]
fn two_instances_in_threads_match_serial_runs() {
    let serial: Vec<Vec<Vec<f64>>> = [23_000.0, 100_000.0]
        .iter()
        .map(|&t| {
            let i = instance("serial");
            i.set_real(&[vr::T0], &[t]);
            assert_eq!(i.initialize(0.0, None), fmi2OK);
            run(&i, 3.5, 0.005)
        })
        .collect();
    let handles: Vec<_> = [23_000.0, 100_000.0]
        .into_iter()
        .map(|t| {
            std::thread::spawn(move || {
                let i = instance("threaded");
                i.set_real(&[vr::T0], &[t]);
                assert_eq!(i.initialize(0.0, None), fmi2OK);
                run(&i, 3.5, 0.005)
            })
        })
        .collect();
    for (h, s) in handles.into_iter().zip(&serial) {
        assert_eq!(&h.join().unwrap(), s);
    }
}

#[test]
fn guid_mismatch_returns_null_with_a_reason() {
    let e = fmu()
        .instantiate("bad", "{00000000-0000-0000-0000-000000000000}", None, true)
        .err()
        .unwrap();
    assert!(
        e.iter()
            .any(|(s, _, m)| *s == fmi2Error && m.contains("does not match")),
        "{e:?}"
    );
}

#[test]
fn resource_locations_in_every_form_find_the_tables() {
    let dir = resources();
    let plain = format!("file://{}", dir.display());
    let forms = [
        fmi2_import::file_uri(&dir),
        format!("{}/", fmi2_import::file_uri(&dir)),
        plain.replacen("file://", "file:", 1),
        plain,
    ];
    for uri in forms {
        let i = fmu().instantiate("uri", &guid(), Some(&uri), true).unwrap();
        assert_eq!(i.initialize(0.0, None), fmi2OK, "{uri}: {:?}", i.messages());
    }
    let e = fmu()
        .instantiate("uri", &guid(), Some("http://example.invalid/r"), true)
        .err()
        .unwrap();
    assert!(e.iter().any(|(_, _, m)| m.contains("not a file: URI")));
}

#[test]
fn custom_and_bad_tables() {
    let dir = std::env::temp_dir().join(format!("rg tables {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A custom aero table: the bundled one with C_L^β halved, at a path with a space.
    let (aero, _) = rocket_guidance::model::example_tables();
    let mut text = String::from("mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq\n");
    for r in &aero.rows {
        let mut r = *r;
        r[5] *= 0.5;
        text.push_str(
            &r.iter()
                .map(|v| format!("{v:?}"))
                .collect::<Vec<_>>()
                .join(","),
        );
        text.push('\n');
    }
    let custom = dir.join("my aero.csv");
    std::fs::write(&custom, text).unwrap();
    let i = instance("custom");
    assert_eq!(
        i.set_string(&[vr::AERO_TABLE], &[custom.to_str().unwrap()]),
        fmi2OK
    );
    assert_eq!(i.initialize(0.0, None), fmi2OK, "{:?}", i.messages());
    let b_custom = i.get_real(&[vr::BETA]).unwrap()[0];
    let d = instance("default");
    assert_eq!(d.initialize(0.0, None), fmi2OK);
    assert!((b_custom - d.get_real(&[vr::BETA]).unwrap()[0]).abs() > 1e-3);
    // Missing and bad tables: fmi2Error at initialization naming the file and the problem.
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "t,J,xi\n0,124,0.5\n1,-3,0.5\n2,110,0.5\n3,100,0.5\n").unwrap();
    for (vref, path, needle) in [
        (vr::AERO_TABLE, dir.join("missing.csv"), "cannot read"),
        (vr::MASS_TABLE, bad.clone(), "line 3, column 'J'"),
        (vr::AERO_TABLE, dir.clone(), "is a directory"),
    ] {
        let i = instance("bad");
        assert_eq!(i.set_string(&[vref], &[path.to_str().unwrap()]), fmi2OK);
        assert_eq!(i.initialize(0.0, None), fmi2Error);
        let m = i.messages();
        assert!(
            m.iter().any(|(s, _, t)| *s == fmi2Error
                && t.contains(path.file_name().unwrap().to_str().unwrap())
                && t.contains(needle)),
            "{m:?}"
        );
        // Error state: reset brings the instance back.
        assert_eq!(i.reset(), fmi2OK);
        assert_eq!(i.initialize(0.0, None), fmi2OK);
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn solver_failure_is_a_discard_with_time_and_reason() {
    let i = instance("slow");
    i.set_real(&[vr::V0, vr::H0], &[280.0, 12_000.0]);
    i.set_real(&[vr::V_IN], &[280.0]);
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    let mut t = 0.0;
    let status = loop {
        let s = i.do_step(t, 0.1);
        if s != fmi2OK {
            break s;
        }
        t += 0.1;
    };
    assert_eq!(status, fmi2Discard);
    let last = i.last_successful_time().unwrap();
    assert!(
        last > t && last < t + 0.1,
        "last successful {last} in ({t}, {})",
        t + 0.1
    );
    let m = i.messages();
    assert!(
        m.iter()
            .any(|(s, _, x)| *s == fmi2Discard && x.contains("validity range")),
        "{m:?}"
    );
    // Outputs are those of the last good point; doStep is refused in stepFailed.
    assert!(i.get_real(&[vr::ALPHA]).unwrap()[0].abs() < 0.2);
    assert_eq!(i.do_step(last, 0.1), fmi2Error);
    assert_eq!(i.reset(), fmi2OK);
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    assert_eq!(i.get_real(&[vr::V]).unwrap()[0], 900.0);
}

#[test]
fn misuse_is_refused_and_leaves_the_instance_usable() {
    let i = instance("misuse");
    let a = i.api();
    // Getting before initialization mode, doStep before initialization.
    assert_eq!(i.get_real(&[vr::ALPHA]).unwrap_err(), fmi2Error);
    assert_eq!(i.do_step(0.0, 0.1), fmi2Error);
    assert_eq!(i.initialize(0.0, Some(1.0)), fmi2OK);
    // Wrong references and types, NULL arrays, nvr = 0.
    assert_eq!(i.get_real(&[9999]).unwrap_err(), fmi2Error);
    assert_eq!(i.get_real(&[vr::ITERATIONS + 1000]).unwrap_err(), fmi2Error);
    assert_eq!(i.get_integer(&[vr::MACH]).unwrap_err(), fmi2Error);
    assert!(
        i.messages()
            .iter()
            .any(|(_, _, t)| t.contains("'mach', a Real, not a Integer"))
    );
    unsafe {
        assert_eq!(
            (a.fmi2GetReal)(i.c, std::ptr::null(), 1, [0.0].as_mut_ptr()),
            fmi2Error
        );
        assert_eq!(
            (a.fmi2GetReal)(i.c, [vr::ALPHA].as_ptr(), 1, std::ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            (a.fmi2GetReal)(i.c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(
            (a.fmi2GetReal)(
                std::ptr::null_mut(),
                [vr::ALPHA].as_ptr(),
                1,
                [0.0].as_mut_ptr()
            ),
            fmi2Error
        );
        assert_eq!((a.fmi2DoStep)(std::ptr::null_mut(), 0.0, 0.1, 1), fmi2Error);
    }
    // Fixed parameters after initialization; outputs never.
    assert_eq!(i.set_real(&[vr::THETA], &[0.1]), fmi2Error);
    assert_eq!(i.set_real(&[vr::BETA], &[0.1]), fmi2Error);
    let m = i.messages();
    assert!(
        m.iter()
            .any(|(_, _, t)| t.contains("fixed parameter") && t.contains("theta")),
        "{m:?}"
    );
    // Bad steps: wrong start, h <= 0, NaN, past the stop time.
    for (t, h, needle) in [
        (0.5, 0.1, "expected currentCommunicationPoint = 0"),
        (0.0, 0.0, "> 0"),
        (0.0, f64::NAN, "finite"),
        (0.0, 1.5, "stop time"),
    ] {
        assert_eq!(i.do_step(t, h), fmi2Error);
        let m = i.messages();
        assert!(
            m.iter().any(|(_, _, x)| x.contains(needle)),
            "{needle}: {m:?}"
        );
    }
    // Still usable: the refused calls changed nothing.
    assert_eq!(i.do_step(0.0, 0.5), fmi2OK);
    assert_eq!(
        i.do_step(0.5, 0.5 + 1e-12),
        fmi2OK,
        "a step ending within slack of the stop time"
    );
    assert_eq!(i.terminate(), fmi2OK);
    assert_eq!(i.do_step(1.0, 0.1), fmi2Error);
    assert!(i.get_real(&[vr::X]).is_ok());
}

#[test]
fn enumerations_and_strings_are_checked() {
    let i = instance("enums");
    assert_eq!(i.set_integer(&[vr::ATMOSPHERE], &[3]), fmi2Error);
    let m = i.messages();
    assert!(
        m.iter().any(|(_, _, t)| t.contains("1 (paper), 2 (isa76)")),
        "{m:?}"
    );
    assert_eq!(i.set_integer(&[vr::ATMOSPHERE], &[2]), fmi2OK);
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    assert_eq!(
        i.get_string(&[vr::AERO_TABLE, vr::MASS_TABLE]).unwrap(),
        vec!["aero.csv", "mass.csv"]
    );
    assert_eq!(i.get_integer(&[vr::ATMOSPHERE]).unwrap(), vec![2]);
}

#[test]
fn measured_state_uses_the_inputs() {
    let own = instance("own");
    let meas = instance("measured");
    meas.set_integer(&[vr::STATE_SOURCE], &[2]);
    assert_eq!(own.initialize(0.0, None), fmi2OK);
    assert_eq!(meas.initialize(0.0, None), fmi2OK);
    // Feed the measured instance the internal one's own state: identical.
    for k in 0..200 {
        let xv = own.get_real(&[vr::X, vr::V]).unwrap();
        assert_eq!(meas.set_real(&[vr::X_IN, vr::V_IN], &xv), fmi2OK);
        assert_eq!(own.do_step(k as f64 * 0.005, 0.005), fmi2OK);
        assert_eq!(meas.do_step(k as f64 * 0.005, 0.005), fmi2OK);
    }
    assert_eq!(own.get_real(&OUT).unwrap(), meas.get_real(&OUT).unwrap());
    // A NaN measurement is refused with a reason.
    meas.set_real(&[vr::V_IN], &[f64::NAN]);
    assert_eq!(meas.do_step(1.0, 0.005), fmi2Discard);
    assert!(meas.messages().iter().any(|(_, _, t)| t.contains("V_in")));
}

#[test]
fn parameters_are_validated_at_initialization() {
    for (vref, value, name) in [
        (vr::M_F, 700.0, "m_f"),
        (vr::S, 0.0, "S"),
        (vr::DT, -1.0, "dt"),
        (vr::THETA, 2.0, "theta"),
        (vr::V0, f64::INFINITY, "V0"),
        (vr::T_TR, 4.0, "t_tr"),
    ] {
        let i = instance("params");
        assert_eq!(i.set_real(&[vref], &[value]), fmi2OK);
        assert_eq!(i.initialize(0.0, None), fmi2Error);
        let m = i.messages();
        assert!(
            m.iter()
                .any(|(_, _, t)| t.contains(&format!("parameter {name} ="))),
            "{name}: {m:?}"
        );
    }
}

#[test]
fn debug_logging_categories() {
    let i = instance("log");
    let cats = [c"logSolver".as_ptr()];
    unsafe {
        assert_eq!(
            (i.api().fmi2SetDebugLogging)(i.c, 1, 1, cats.as_ptr()),
            fmi2OK
        )
    };
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    assert_eq!(i.do_step(0.0, 0.01), fmi2OK);
    let m = i.messages();
    assert!(
        m.iter()
            .any(|(_, c, t)| c == "logSolver" && t.contains("alpha = ")),
        "{m:?}"
    );
    unsafe {
        assert_eq!(
            (i.api().fmi2SetDebugLogging)(i.c, 0, 0, std::ptr::null()),
            fmi2OK
        )
    };
    assert_eq!(i.do_step(0.01, 0.01), fmi2OK);
    assert!(i.messages().is_empty());
    let unknown = [c"noSuchCategory".as_ptr()];
    unsafe {
        assert_eq!(
            (i.api().fmi2SetDebugLogging)(i.c, 1, 1, unknown.as_ptr()),
            fmi2Status::fmi2Warning
        )
    };
}

#[test]
fn start_values_file_in_resources_replaces_defaults() {
    let d = std::env::temp_dir().join(format!("rg startvalues {}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    for (n, t) in rocket_guidance_fmu::bundled_tables() {
        std::fs::write(d.join(n), t).unwrap();
    }
    std::fs::write(
        d.join("startValues.txt"),
        "# variant\nT0 = 50000\natmosphere = 2\nnoSuch = 1\nV0 = fast\n",
    )
    .unwrap();
    let i = fmu()
        .instantiate("variant", &guid(), Some(&fmi2_import::file_uri(&d)), true)
        .unwrap();
    let m = i.messages();
    assert!(
        m.iter()
            .any(|(_, _, t)| t.contains("line 4") && t.contains("'noSuch' is not a parameter")),
        "{m:?}"
    );
    assert!(
        m.iter()
            .any(|(_, _, t)| t.contains("line 5") && t.contains("'fast'")),
        "{m:?}"
    );
    // The two good lines set their values without a word.
    assert_eq!(
        m.iter()
            .filter(|(_, _, t)| t.contains("startValues.txt"))
            .count(),
        2,
        "{m:?}"
    );
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    assert_eq!(i.get_real(&[vr::T0]).unwrap(), vec![50_000.0]);
    assert_eq!(i.get_integer(&[vr::ATMOSPHERE]).unwrap(), vec![2]);
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn sixteen_instances_in_eight_threads_match_serial_runs() {
    let thrusts: Vec<f64> = (0..16).map(|k| 20_000.0 + 5_000.0 * k as f64).collect();
    let fly = |t: f64| {
        let i = instance("soak");
        i.set_real(&[vr::T0], &[t]);
        assert_eq!(i.initialize(0.0, None), fmi2OK);
        run(&i, 4.0, 0.01)
    };
    let serial: Vec<_> = thrusts.iter().map(|&t| fly(t)).collect();
    let chunks: Vec<Vec<f64>> = thrusts.chunks(2).map(|c| c.to_vec()).collect();
    // All 16 alive at once: each thread creates its two and steps them in turn.
    let handles: Vec<_> = chunks
        .into_iter()
        .map(|c| {
            std::thread::spawn(move || {
                let insts: Vec<_> = c
                    .iter()
                    .map(|&t| {
                        let i = instance("thread");
                        i.set_real(&[vr::T0], &[t]);
                        assert_eq!(i.initialize(0.0, None), fmi2OK);
                        i
                    })
                    .collect();
                let mut rows: Vec<Vec<Vec<f64>>> = insts
                    .iter()
                    .map(|i| vec![i.get_real(&OUT).unwrap()])
                    .collect();
                for k in 0..400 {
                    for (i, r) in insts.iter().zip(&mut rows) {
                        assert_eq!(i.do_step(k as f64 * 0.01, 0.01), fmi2OK);
                        r.push(i.get_real(&OUT).unwrap());
                    }
                }
                rows
            })
        })
        .collect();
    let threaded: Vec<_> = handles
        .into_iter()
        .flat_map(|h| h.join().unwrap())
        .collect();
    assert_eq!(threaded.len(), 16);
    for (k, (a, b)) in serial.iter().zip(&threaded).enumerate() {
        assert_eq!(
            a, b,
            "instance {k} differs between serial and threaded runs"
        );
    }
}

#[test]
fn time_counts_from_ignition_at_the_start_time() {
    // The same flight started at t = 0 and at t = 100 s: the outputs agree
    // (up to the rounding of t − startTime).
    let a = instance("t0");
    let b = instance("t100");
    assert_eq!(a.initialize(0.0, None), fmi2OK);
    assert_eq!(b.initialize(100.0, None), fmi2OK);
    for k in 0..3000 {
        assert_eq!(a.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
        assert_eq!(b.do_step(100.0 + k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    let (x, y) = (a.get_real(&OUT).unwrap(), b.get_real(&OUT).unwrap());
    for i in 0..OUT.len() {
        assert!(
            (x[i] - y[i]).abs() <= 1e-9 * x[i].abs().max(1.0),
            "{i}: {} vs {}",
            x[i],
            y[i]
        );
    }
    assert_eq!(b.get_integer(&[vr::STAGE]).unwrap(), vec![2]); // t = 3 s after ignition: the left limit of the tail-off
    // The importer's own t + h (the unit's clock, its sum of the steps,
    // is within the anchor's slack of it).
    assert_eq!(
        b.last_successful_time().unwrap(),
        100.0 + 2999.0 * 1e-3 + 1e-3
    );
}

/// `pathTable`: the bundled example path gives the library's curved run to
/// the bit; a constant-angle table gives the line's, to the bit; bad tables
/// are refused at initialization naming the file, the line and the column;
/// a curvature too tight to fly is a discard at the last good point.
#[test]
fn the_path_table() {
    use rocket_guidance::path::Path;
    let (aero, mass) = rocket_guidance::model::example_tables();
    let p = Parameters::paper_example(23_000.0);
    let table = rocket_guidance::tables::parse_path(
        rocket_guidance::params::EXAMPLE_PATH_CSV,
        "data/path.csv",
    )
    .unwrap();
    let model = p
        .build_on(&aero, &mass, Path::from_table(&table).unwrap())
        .unwrap();
    let lib = Guidance::new(Arc::new(model), SolverOptions::default())
        .unwrap()
        .run(2.6);
    let all = [
        vr::ALPHA,
        vr::BETA,
        vr::V,
        vr::X,
        vr::H,
        vr::Q,
        vr::GAMMA,
        vr::KAPPA,
        vr::DOWNRANGE,
    ];
    let curved = instance("curved");
    assert_eq!(curved.set_string(&[vr::PATH_TABLE], &["path.csv"]), fmi2OK);
    assert_eq!(
        curved.initialize(0.0, None),
        fmi2OK,
        "{:?}",
        curved.messages()
    );
    for w in lib.samples.windows(2) {
        assert_eq!(curved.do_step(w[0].t, w[1].t - w[0].t), fmi2OK);
        let s = &w[1];
        assert_eq!(
            curved.get_real(&all).unwrap(),
            vec![
                s.alpha,
                s.beta,
                s.v,
                s.x,
                s.h,
                s.q,
                s.gamma,
                s.kappa,
                s.downrange
            ]
        );
    }
    assert!(lib.samples.last().unwrap().kappa < -1e-5);

    let dir = std::env::temp_dir().join(format!("rg paths {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let theta = 15f64.to_radians();
    let flat = dir.join("flat path.csv");
    std::fs::write(
        &flat,
        format!("s,theta\r\n0,{theta:?}\r\n100,{theta:?}\r\n200,{theta:?}\r\n9000,{theta:?}\r\n"),
    )
    .unwrap();
    let (a, b) = (instance("flat"), instance("line"));
    assert_eq!(
        a.set_string(&[vr::PATH_TABLE], &[flat.to_str().unwrap()]),
        fmi2OK
    );
    assert_eq!(a.initialize(0.0, None), fmi2OK, "{:?}", a.messages());
    assert_eq!(b.initialize(0.0, None), fmi2OK);
    for k in 0..200 {
        let t = k as f64 * 0.01;
        assert_eq!((a.do_step(t, 0.01), b.do_step(t, 0.01)), (fmi2OK, fmi2OK));
        assert_eq!(
            a.get_real(&all).unwrap(),
            b.get_real(&all).unwrap(),
            "t = {t}"
        );
    }

    for (text, needle) in [
        ("s,theta\n0,0.2\n100,0.3\n200,0.3\n", "has 3 data rows"),
        (
            "s,theta\n0,0.2\n100,0.2\n50,0.3\n300,0.3\n",
            "line 4, column 's'",
        ),
        (
            "s,theta\n0,0.2\n100,-1.6\n200,0.3\n300,0.3\n",
            "line 3, column 'theta'",
        ),
    ] {
        let bad = dir.join("bad path.csv");
        std::fs::write(&bad, text).unwrap();
        let i = instance("bad path");
        assert_eq!(
            i.set_string(&[vr::PATH_TABLE], &[bad.to_str().unwrap()]),
            fmi2OK
        );
        assert_eq!(i.initialize(0.0, None), fmi2Error);
        let m = i.messages();
        assert!(
            m.iter().any(|(s, _, t)| *s == fmi2Error
                && t.contains("pathTable")
                && t.contains("bad path.csv")
                && t.contains(needle)),
            "{needle}: {m:?}"
        );
    }

    let tight = dir.join("tight.csv");
    std::fs::write(
        &tight,
        "s,theta\n0,0.35\n250,0.4\n500,0.6\n750,0.9\n1000,1.0\n",
    )
    .unwrap();
    let i = instance("tight");
    assert_eq!(
        i.set_string(&[vr::PATH_TABLE], &[tight.to_str().unwrap()]),
        fmi2OK
    );
    assert_eq!(i.initialize(0.0, None), fmi2OK);
    let mut t = 0.0;
    let status = loop {
        let s = i.do_step(t, 0.1);
        if s != fmi2OK {
            break s;
        }
        t += 0.1;
        assert!(t < 3.0, "no discard");
    };
    assert_eq!(status, fmi2Discard);
    let last = i.last_successful_time().unwrap();
    assert!(last > t && last < t + 0.1);
    let m = i.messages();
    assert!(
        m.iter().any(|(s, c, text)| *s == fmi2Discard
            && c == "logStatusDiscard"
            && text.contains("leaves the validity range")),
        "{m:?}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// `beta_hold`: held over each step, it delivers the command's impulse
/// `∫ β dt` and its first moment (the double integral), which holding
/// `beta` does not: checked against the library's own points. The
/// look-ahead reused by the next step gives the same numbers as stepping
/// afresh (a state round trip drops it); a bad `holdStep` is refused by name.
#[test]
fn beta_hold_delivers_the_commands_impulse() {
    use rocket_guidance::guidance::ImpulseMeter;
    let mut lib = library(23_000.0);
    let h = 0.01;
    let a = instance("hold");
    assert_eq!(a.set_real(&[vr::HOLD_STEP], &[h]), fmi2OK);
    assert_eq!(a.initialize(0.0, None), fmi2OK);
    let b = instance("hold, afresh");
    assert_eq!(b.set_real(&[vr::HOLD_STEP], &[h]), fmi2OK);
    assert_eq!(b.initialize(0.0, None), fmi2OK);
    let out = [vr::BETA, vr::BETA_HOLD, vr::ALPHA, vr::V, vr::X];
    // Owed [∫ (β − b), ∫∫ (β − b)] for b = beta_hold and for b = beta.
    let (mut hold, mut plain) = ([0.0f64; 2], [0.0f64; 2]);
    let (mut worst_hold, mut worst_plain) = ([0.0f64; 2], [0.0f64; 2]);
    // The units step on their clocks, sums of h (the anchor rule).
    let mut clock = 0.0;
    for k in 0..300 {
        let t = k as f64 * h;
        let from = *lib.current();
        let mut m = ImpulseMeter::new(from.t, from.beta);
        clock += h;
        lib.step_to(clock, |s| m.add(s.t, s.beta)).unwrap();
        let imp = m.finish();
        let v = a.get_real(&out).unwrap();
        assert_eq!(v[0], from.beta);
        assert_eq!(v, b.get_real(&out).unwrap(), "t = {t}");
        for (o, held, worst) in [
            (&mut hold, v[1], &mut worst_hold),
            (&mut plain, v[0], &mut worst_plain),
        ] {
            let d = imp.duration;
            *o = [
                o[0] + imp.integral - held * d,
                o[1] + o[0] * d + imp.moment - held * d * d / 2.0,
            ];
            for i in 0..2 {
                worst[i] = worst[i].max(o[i].abs());
            }
        }
        assert_eq!(a.do_step(t, h), fmi2OK);
        let s = b.get_state().unwrap();
        let bytes = b.serialize(&s).unwrap();
        b.free_state(s);
        let s = b.deserialize(&bytes).unwrap();
        assert_eq!(b.set_state(&s), fmi2OK);
        b.free_state(s);
        assert_eq!(b.do_step(t, h), fmi2OK);
    }
    println!("owed over 3 s at 10 ms: beta_hold {worst_hold:?}, beta {worst_plain:?}");
    // Held: what is owed stays at about one step's moment error (measured
    // 1.1e-7 rad s and 1.5e-9 rad s², at the tail-off; without the moment's
    // payback 5.9e-9 rad s², a mutant caught by this bound); holding β falls
    // behind by half a step of the command's change, more each step
    // (8.8e-5, 1.4e-4).
    assert!(
        worst_hold[0] < 1e-6 && worst_hold[1] < 3e-9,
        "{worst_hold:?}"
    );
    assert!(
        worst_plain[0] > 1e-5 && worst_plain[1] > 1e-5,
        "{worst_plain:?}"
    );
    let i = instance("bad hold");
    assert_eq!(i.set_real(&[vr::HOLD_STEP], &[-1.0]), fmi2OK);
    assert_eq!(i.initialize(0.0, None), fmi2Error);
    assert!(
        i.messages()
            .iter()
            .any(|(_, _, t)| t.contains("holdStep = -1")),
        "{:?}",
        i.messages()
    );
}

/// fmi2GetRealOutputDerivatives: orders 1 and 2 of every Real output but
/// beta_hold are the library's [`Guidance::output_rates`] at the same
/// point, to the bit (beta_hold's: `conformance3.rs`, against finite
/// differences); inputs, order 0 or 3 are refused with the reason.
#[test]
fn output_derivatives_are_the_solvers() {
    let mut lib = library(23_000.0);
    let inst = instance("derivatives");
    assert_eq!(inst.initialize(0.0, None), fmi2OK);
    let mut clock = 0.0;
    for k in 0..40 {
        let t = k as f64 * 0.05;
        assert_eq!(inst.do_step(t, 0.05), fmi2OK);
        // The unit's clock: its sum of the steps (the anchor rule).
        clock += 0.05;
        lib.step_to(clock, |_| {}).unwrap();
    }
    let r = lib.output_rates();
    let vrs = [
        vr::ALPHA,
        vr::BETA,
        vr::V,
        vr::X,
        vr::Q,
        vr::H,
        vr::MACH,
        vr::THRUST,
        vr::MASS,
        vr::GAMMA,
        vr::KAPPA,
        vr::DOWNRANGE,
        vr::KAPPA_LOOP,
    ];
    let wanted = [
        r.alpha,
        r.beta,
        r.v,
        r.x,
        r.q,
        r.h,
        r.mach,
        r.thrust,
        r.mass,
        r.gamma,
        r.kappa,
        r.downrange,
        r.kappa_loop,
    ];
    for order in [1, 2] {
        let got = inst.get_output_derivatives(&vrs, &[order; 13]).unwrap();
        let expected: Vec<f64> = wanted.iter().map(|p| p[order as usize - 1]).collect();
        assert_eq!(got, expected, "order {order}");
    }
    assert!(r.beta.iter().chain(&r.alpha).all(|v| *v != 0.0));
    assert!(
        r.mach
            .iter()
            .chain(&r.h)
            .chain(&r.mass[..1])
            .all(|v| *v != 0.0)
    );
    inst.messages();
    for (vrs, orders, why) in [
        (vec![vr::X_IN], vec![1], "not an output"),
        (vec![vr::BETA], vec![3], "orders 1 to 2"),
        (vec![vr::BETA, vr::BETA], vec![1, 0], "order = 0"),
    ] {
        assert_eq!(inst.get_output_derivatives(&vrs, &orders), Err(fmi2Error));
        let m = inst.messages();
        assert!(m.iter().any(|m| m.2.contains(why)), "{why}: {m:?}");
    }
    // Refused calls change nothing: the step goes on.
    assert_eq!(inst.do_step(2.0, 0.05), fmi2OK);
    // RocketGuidance does not interpolate its inputs.
    assert_eq!(
        inst.set_input_derivatives(&[vr::X_IN], &[1], &[900.0]),
        fmi2Error
    );
}

/// The loop's failures: a design that is not valid is refused at
/// initialization naming the parameter; a measurement that is not finite,
/// and a deviation the law cannot correct within the α range, are discards
/// with the reason, at the last good point; with the loop off the same
/// inputs are ignored.
#[test]
fn the_loops_bad_inputs_are_refused_by_name() {
    let bad = instance("bad design");
    assert_eq!(bad.set_integer(&[vr::LINE_FEEDBACK], &[2]), fmi2OK);
    assert_eq!(bad.set_real(&[vr::LINE_BANDWIDTH], &[0.0]), fmi2OK);
    assert_eq!(bad.initialize(0.0, None), fmi2Error);
    assert!(
        bad.messages().iter().any(|m| m.2.contains("lineBandwidth")),
        "the parameter is named"
    );
    let steer = |on: bool, deviation: f64| {
        let i = instance("loop");
        assert_eq!(
            i.set_integer(&[vr::LINE_FEEDBACK], &[if on { 2 } else { 1 }]),
            fmi2OK
        );
        assert_eq!(i.initialize(0.0, None), fmi2OK);
        // The rocket's own start: x0 = 0, gamma = theta.
        let theta = i.get_real(&[vr::THETA]).unwrap()[0];
        assert_eq!(i.set_real(&[vr::GAMMA_IN, vr::X_IN], &[theta, 0.0]), fmi2OK);
        assert_eq!(i.do_step(0.0, 0.01), fmi2OK, "{:?}", i.messages());
        i.messages();
        assert_eq!(i.set_real(&[vr::DEVIATION_IN], &[deviation]), fmi2OK);
        let status = i.do_step(0.01, 0.5);
        (status, i.messages(), i.last_successful_time().unwrap())
    };
    let (status, m, t) = steer(true, f64::NAN);
    assert_eq!(status, fmi2Discard);
    assert_eq!(t, 0.01);
    assert!(m.iter().any(|m| m.2.contains("deviation_in")), "{m:?}");
    // 2 km off the line: the curvature that would bring it back in a few
    // seconds needs far more than 0.2 rad of incidence.
    let (status, m, t) = steer(true, 2000.0);
    assert_eq!(status, fmi2Discard);
    assert!(t > 0.01 && t < 0.51, "{t}");
    assert!(
        m.iter().any(|m| m
            .2
            .contains("cannot be corrected within the incidence range")),
        "{m:?}"
    );
    for d in [f64::NAN, 2000.0] {
        assert_eq!(steer(false, d).0, fmi2OK);
    }
}

/// With the loop closed, a serialized state restored into another instance
/// continues bit for bit (the loop's filter, integral and δγ, the
/// derivatives' history and the inputs travel with it).
#[test]
fn a_steered_state_travels() {
    let drive = |i: &fmi2_import::Instance, from: u32, to: u32| -> Vec<Vec<f64>> {
        (from..to)
            .map(|k| {
                let t = k as f64 * 0.01;
                let d = 0.01 * (t * 3.0).sin();
                assert_eq!(i.set_real(&[vr::DEVIATION_IN], &[d]), fmi2OK);
                assert_eq!(i.do_step(t, 0.01), fmi2OK, "{:?}", i.messages());
                let mut v = i
                    .get_real(&[vr::ALPHA, vr::BETA, vr::BETA_HOLD, vr::KAPPA_LOOP])
                    .unwrap();
                v.extend(
                    i.get_output_derivatives(&[vr::BETA, vr::BETA], &[1, 2])
                        .unwrap(),
                );
                v
            })
            .collect()
    };
    let setup = |name: &str| {
        let i = instance(name);
        assert_eq!(i.set_integer(&[vr::LINE_FEEDBACK], &[2]), fmi2OK);
        assert_eq!(i.initialize(0.0, None), fmi2OK);
        let theta = i.get_real(&[vr::THETA]).unwrap()[0];
        assert_eq!(i.set_real(&[vr::GAMMA_IN], &[theta + 1e-5]), fmi2OK);
        i
    };
    let a = setup("a");
    drive(&a, 0, 50);
    let bytes = a.serialize(&a.get_state().unwrap()).unwrap();
    let after = drive(&a, 50, 100);
    assert!(after.iter().any(|v| v[3] != 0.0), "the loop acted");
    let b = setup("b");
    let s = b.deserialize(&bytes).unwrap();
    assert_eq!(b.set_state(&s), fmi2OK);
    assert_eq!(drive(&b, 50, 100), after);
}
