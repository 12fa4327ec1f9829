//! The FMI 3.0 layer in-process, function by function as an importer uses
//! it: instantiation checks, the experiment, fmi3DoStep's out-arguments and
//! its refusals, a discarded step, the aerodynamic table as arrays through
//! configuration mode, output derivatives, states, the modelDescription, and
//! RocketPlant's intermediate update with a C callback. fmu-test/test_fmi3.py
//! drives the packaged FMUs the same way through fmpy; these run where
//! cargo-mutants sees them.
#![allow(clippy::undocumented_unsafe_blocks)]

use fmi_export::ffi::fmi3 as f3;
use fmi_export::fmi3::types::fmi3Status::{self, *};
use rocket_guidance_fmu::{RocketGuidance as G, vr};
use rocket_plant_unit::RocketPlant as P;
use std::ffi::{CStr, CString, c_void};
use std::sync::Mutex;

static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());
/// The log of the instances made with the environment [`OWN`] (the tests
/// run in parallel: one test counts its own messages there).
static OWN_LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());
const OWN: usize = 0x5eed;

unsafe extern "C" fn logger(env: *mut c_void, s: fmi3Status, _: *const i8, m: *const i8) {
    let m = unsafe { CStr::from_ptr(m) }.to_string_lossy().into_owned();
    if env as usize == OWN {
        OWN_LOG.lock().unwrap().push((s as i32, m.clone()));
    }
    LOG.lock().unwrap().push((s as i32, m));
}

/// The tests share the log: each runs alone.
static SERIAL: Mutex<()> = Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

fn last_error() -> String {
    LOG.lock()
        .unwrap()
        .iter()
        .rev()
        .find(|(s, _)| *s == 3)
        .map(|(_, m)| m.clone())
        .unwrap_or_default()
}

/// The bundled tables in a folder, written once (the tests run in parallel).
fn resources() -> CString {
    static DIR: std::sync::OnceLock<CString> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("rg-conf3-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        for (n, t) in rocket_guidance_fmu::bundled_tables() {
            std::fs::write(d.join(n), t).unwrap();
        }
        CString::new(format!("{}/", d.display())).unwrap()
    })
    .clone()
}

type Update = fmi_export::fmi3::types::fmi3IntermediateUpdateCallback;

macro_rules! new {
    ($m:ty, $token:expr, $update:expr) => {{
        let t = CString::new($token).unwrap();
        let r = resources();
        unsafe {
            f3::fmi3InstantiateCoSimulation::<$m>(
                c"conf3".as_ptr(),
                t.as_ptr(),
                r.as_ptr(),
                0,
                1,
                0,
                0,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(logger),
                $update,
            )
        }
    }};
}

fn guidance() -> *mut c_void {
    let c = new!(G, rocket_guidance_fmu::INFO.guid(), None);
    assert!(!c.is_null());
    c
}

fn init<M: fmi_export::Model>(c: *mut c_void, stop: Option<f64>) {
    unsafe {
        let s = f3::fmi3EnterInitializationMode::<M>(
            c,
            0,
            0.0,
            0.0,
            stop.is_some() as u8,
            stop.unwrap_or(0.0),
        );
        assert_eq!(s, fmi3OK);
        assert_eq!(
            f3::fmi3ExitInitializationMode::<M>(c),
            fmi3OK,
            "{}",
            last_error()
        );
    }
}

/// One fmi3DoStep: status and the four out-arguments.
fn step<M: fmi_export::Model>(c: *mut c_void, t: f64, h: f64) -> (fmi3Status, [bool; 3], f64) {
    let (mut e, mut term, mut r, mut last) = (true, true, true, -1.0);
    let s = unsafe { f3::fmi3DoStep::<M>(c, t, h, 1, &mut e, &mut term, &mut r, &mut last) };
    (s, [e, term, r], last)
}

fn get<M: fmi_export::Model>(c: *mut c_void, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![f64::NAN; vrs.len()];
    let s =
        unsafe { f3::fmi3GetFloat64::<M>(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) };
    assert_eq!(s, fmi3OK, "{}", last_error());
    out
}

fn set<M: fmi_export::Model>(c: *mut c_void, vrs: &[u32], values: &[f64]) -> fmi3Status {
    unsafe { f3::fmi3SetFloat64::<M>(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
}

#[test]
fn instantiation_checks_the_token_and_the_resource_path() {
    let _serial = serial();
    assert!(new!(G, "{00000000-0000-0000-0000-000000000000}", None).is_null());
    assert!(last_error().contains("does not match this binary"));
    let t = CString::new(rocket_guidance_fmu::INFO.guid()).unwrap();
    let c = unsafe {
        f3::fmi3InstantiateCoSimulation::<G>(
            c"x".as_ptr(),
            t.as_ptr(),
            c"/no/such/folder/".as_ptr(),
            0,
            1,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(logger),
            None,
        )
    };
    assert!(c.is_null());
    assert!(last_error().contains("is not a folder"));
    // eventModeUsed = fmi3True without an Event Mode (section 2.3: "the FMU
    // must raise an error"): NULL, the reason logged; earlyReturnAllowed is
    // accepted (the unit never returns early).
    let r = resources();
    for (event_mode, early, ok) in [(1, 0, false), (1, 1, false), (0, 1, true)] {
        let c = unsafe {
            f3::fmi3InstantiateCoSimulation::<G>(
                c"x".as_ptr(),
                t.as_ptr(),
                r.as_ptr(),
                0,
                1,
                event_mode,
                early,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(logger),
                None,
            )
        };
        assert_eq!(!c.is_null(), ok, "eventModeUsed {event_mode}");
        if ok {
            unsafe { f3::fmi3FreeInstance::<G>(c) };
        } else {
            assert!(
                last_error().contains("eventModeUsed = fmi3True, but this unit has no Event Mode"),
                "{}",
                last_error()
            );
        }
    }
    let v = unsafe { CStr::from_ptr(f3::fmi3GetVersion::<G>()) };
    assert_eq!(v.to_str().unwrap(), "3.0");
}

#[test]
fn steps_report_their_end_and_refusals_change_nothing() {
    let _serial = serial();
    let c = guidance();
    init::<G>(c, Some(1.0));
    assert_eq!(get::<G>(c, &[0]), [0.0]); // time
    let (s, flags, last) = step::<G>(c, 0.0, 0.25);
    assert_eq!((s, flags, last), (fmi3OK, [false; 3], 0.25));
    assert_eq!(get::<G>(c, &[0]), [0.25]);
    // The wrong time, a zero step, a step past the stop time: refused, the
    // report says where the instance still is.
    for (t, h, why) in [
        (0.5, 0.1, "expected currentCommunicationPoint = 0.25"),
        (0.25, 0.0, "must be finite and > 0"),
        (0.25, 0.8, "passes the stop time 1"),
    ] {
        let (s, _, last) = step::<G>(c, t, h);
        assert_eq!((s, last), (fmi3Error, 0.25), "{why}");
        assert!(last_error().contains(why), "{}", last_error());
    }
    // A fixed parameter after initialization, an output, time: refused.
    assert_eq!(set::<G>(c, &[vr::T0], &[1.0]), fmi3Error);
    assert!(
        last_error().contains("'T0' is a fixed parameter"),
        "{}",
        last_error()
    );
    assert_eq!(set::<G>(c, &[vr::BETA], &[1.0]), fmi3Error);
    assert!(last_error().contains("'beta' is an output"));
    assert_eq!(set::<G>(c, &[0], &[1.0]), fmi3Error);
    assert!(last_error().contains("'time' is the independent variable"));
    // An input: accepted.
    assert_eq!(set::<G>(c, &[vr::X_IN], &[1.0]), fmi3OK);
    // Within the slack of the current time: accepted, and within the
    // anchor's the unit's clock (layer3.rs has the edges); the report is
    // the importer's t + h.
    let (s, _, last) = step::<G>(c, 0.25 + 1e-12, 0.25);
    assert_eq!((s, last), (fmi3OK, 0.25 + 1e-12 + 0.25));
    assert_eq!(get::<G>(c, &[0]), [0.5]);
    let (s, _, last) = step::<G>(c, 0.5 + 1e-10, 0.25);
    assert_eq!((s, last), (fmi3OK, 0.5 + 1e-10 + 0.25));
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}

/// The layer's three leniencies, where FMI 3.0 tells the importer not to
/// make a call and the unit serves it (docs/reliability.md): after a call
/// refused with fmi3Error in step mode the unit stays there and goes on
/// (the standard's table has it enter Terminated); outputs read after a
/// set with no step in between are the last communication point's; in
/// Configuration Mode every variable can be read, not only the structural
/// parameters (the start values).
#[test]
fn the_leniencies_behave_as_documented() {
    let _serial = serial();
    let c = guidance();
    unsafe {
        assert_eq!(f3::fmi3EnterConfigurationMode::<G>(c), fmi3OK);
    }
    assert_eq!(get::<G>(c, &[vr::V, vr::T0]), [900.0, 23_000.0]);
    unsafe {
        assert_eq!(f3::fmi3ExitConfigurationMode::<G>(c), fmi3OK);
    }
    init::<G>(c, None);
    assert_eq!(step::<G>(c, 0.0, 0.01).0, fmi3OK);
    let before = everything(c);
    assert_eq!(set::<G>(c, &[vr::V_IN], &[850.0]), fmi3OK);
    assert_eq!(everything(c), before);
    assert_eq!(set::<G>(c, &[9999], &[1.0]), fmi3Error);
    assert_eq!(everything(c), before);
    assert_eq!(step::<G>(c, 0.01, 0.01).0, fmi3OK);
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}

/// The value references of the unit's Real outputs, in the table's order.
fn real_outputs() -> Vec<u32> {
    use fmi_unit::description::{Causality, Kind};
    rocket_guidance_fmu::INFO
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, Kind::Real { .. }))
        .map(|v| v.vr)
        .collect()
}

/// Everything an importer can read of the guidance after a step: time,
/// every Real output, stage and iterations, and the output derivatives.
fn everything(c: *mut c_void) -> Vec<f64> {
    let outs = real_outputs();
    let mut all = get::<G>(c, &[0]);
    all.extend(get::<G>(c, &outs));
    let (stage, it) = stage_and_iterations(c);
    all.extend([stage as f64, it as f64]);
    for order in [1, 2] {
        all.extend(derivatives(c, &outs, order));
    }
    all
}

/// The guidance's `stage` (Int64) and `iterations` (Int32).
fn stage_and_iterations(c: *mut c_void) -> (i64, i32) {
    let (mut stage, mut it) = (0i64, 0i32);
    unsafe {
        assert_eq!(
            f3::fmi3GetInt64::<G>(c, &vr::STAGE, 1, &mut stage, 1),
            fmi3OK
        );
        assert_eq!(
            f3::fmi3GetInt32::<G>(c, &vr::ITERATIONS, 1, &mut it, 1),
            fmi3OK
        );
    }
    (stage, it)
}

/// fmi3GetOutputDerivatives of `vrs`, all of one order.
fn derivatives(c: *mut c_void, vrs: &[u32], order: i32) -> Vec<f64> {
    let orders = vec![order; vrs.len()];
    let mut d = vec![f64::NAN; vrs.len()];
    let s = unsafe {
        f3::fmi3GetOutputDerivatives::<G>(
            c,
            vrs.as_ptr(),
            vrs.len(),
            orders.as_ptr(),
            d.as_mut_ptr(),
            d.len(),
        )
    };
    assert_eq!(s, fmi3OK, "{}", last_error());
    d
}

/// FMI 3.0 section 4.2.1: fmi3DoStep "can return with fmi3Discard, if the
/// FMU is in the same state as before the call". The issue's trace: from
/// 0.5 s a step to 120 s fails where the law leaves the incidence range
/// (53.7 s): fmi3Discard, lastSuccessfulTime = 0.5, every variable (and the
/// output derivatives, the solver's history) as before the call, the
/// failure's time in the log; the importer's retry of a smaller step from
/// 0.5 s is accepted and gives a fresh instance's bits. A discard before
/// any point is computed (a NaN measurement) is the same.
#[test]
fn a_discarded_step_leaves_the_unit_as_before_the_call() {
    let _serial = serial();
    let c = guidance();
    init::<G>(c, None);
    assert_eq!(step::<G>(c, 0.0, 0.5).0, fmi3OK);
    let before = everything(c);
    assert_eq!(before[1 + real_outputs().len()], 1.0, "powered");
    LOG.lock().unwrap().clear();
    let (s, flags, last) = step::<G>(c, 0.5, 120.0);
    assert_eq!((s, flags, last), (fmi3Discard, [false; 3], 0.5));
    let same: Vec<bool> = everything(c)
        .iter()
        .zip(&before)
        .map(|(a, b)| a.to_bits() == b.to_bits())
        .collect();
    assert!(same.iter().all(|s| *s), "{same:?}");
    let log = LOG.lock().unwrap().clone();
    assert!(
        log.iter().any(|(s, m)| *s == 2
            && m.contains("the model failed at t = 53.")
            && m.contains("back at t = 0.5")),
        "{log:?}"
    );
    // The retry from the same point, against a fresh instance.
    assert_eq!(step::<G>(c, 0.5, 0.01), (fmi3OK, [false; 3], 0.51));
    let fresh = guidance();
    init::<G>(fresh, None);
    assert_eq!(step::<G>(fresh, 0.0, 0.5).0, fmi3OK);
    assert_eq!(step::<G>(fresh, 0.5, 0.01).0, fmi3OK);
    let (a, b) = (everything(c), everything(fresh));
    assert!(
        a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()),
        "{a:?}\n{b:?}"
    );
    unsafe {
        f3::fmi3FreeInstance::<G>(c);
        f3::fmi3FreeInstance::<G>(fresh);
    }

    // With the loop on, a NaN measurement: refused before the step moves.
    let c = guidance();
    let line = vr::LINE_FEEDBACK;
    assert_eq!(unsafe { f3::fmi3SetInt64::<G>(c, &line, 1, &2, 1) }, fmi3OK);
    init::<G>(c, None);
    assert_eq!(step::<G>(c, 0.0, 0.01).0, fmi3OK);
    let before = everything(c);
    assert_eq!(set::<G>(c, &[vr::DEVIATION_IN], &[f64::NAN]), fmi3OK);
    let (s, flags, last) = step::<G>(c, 0.01, 0.01);
    assert_eq!((s, flags, last), (fmi3Discard, [false; 3], 0.01));
    assert!(
        everything(c)
            .iter()
            .zip(&before)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
    // Still in step mode: a good input and the step from there succeed.
    assert_eq!(set::<G>(c, &[vr::DEVIATION_IN], &[0.0]), fmi3OK);
    assert_eq!(step::<G>(c, last, 0.01).0, fmi3OK);
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}

/// Each point's Real outputs, their first and second derivatives, and the
/// stage.
struct Points {
    y: Vec<Vec<f64>>,
    d: [Vec<Vec<f64>>; 2],
    stages: Vec<i64>,
}

/// A guidance on the bundled curved path, initialized, stepped at `h` to
/// `t1` with `each` called before each step.
fn derivative_run(
    t1: f64,
    h: f64,
    loop_on: bool,
    mut each: impl FnMut(*mut c_void, &[f64]),
) -> Points {
    let c = guidance();
    let path = c"path.csv";
    let s = unsafe { f3::fmi3SetString::<G>(c, &vr::PATH_TABLE, 1, &path.as_ptr(), 1) };
    assert_eq!(s, fmi3OK);
    if loop_on {
        let line = vr::LINE_FEEDBACK;
        assert_eq!(unsafe { f3::fmi3SetInt64::<G>(c, &line, 1, &2, 1) }, fmi3OK);
    }
    init::<G>(c, None);
    let outs = real_outputs();
    let (mut y, mut d, mut stages) = (Vec::new(), [Vec::new(), Vec::new()], Vec::new());
    let n = (t1 / h).round() as usize;
    for k in 0..=n {
        let now = get::<G>(c, &outs);
        for (order, dk) in d.iter_mut().enumerate() {
            dk.push(derivatives(c, &outs, order as i32 + 1));
        }
        let mut stage = 0i64;
        unsafe { f3::fmi3GetInt64::<G>(c, &vr::STAGE, 1, &mut stage, 1) };
        stages.push(stage);
        if k < n {
            each(c, &now);
            assert_eq!(step::<G>(c, k as f64 * h, h).0, fmi3OK, "{}", last_error());
        }
        y.push(now);
    }
    unsafe { f3::fmi3FreeInstance::<G>(c) };
    Points { y, d, stages }
}

/// Every Real output of RocketGuidance has its first and second
/// derivatives (FMI 3.0 section 4.1.2 and maxOutputDerivativeOrder = 2),
/// and they are the derivatives of the outputs: against central
/// differences of a run at 1 ms on the bundled curved path, through the
/// powered stage, the tail-off and the coast (points within 3 ms of a
/// thrust breakpoint or of a knot of the path's spline left out: the
/// second derivatives jump there). Once with the loop off (for beta_hold,
/// whose hold then owes nothing), once with the loop on and a measured
/// deviation of 0.2 m (for kappa_loop). The error allowed is a fraction of
/// the derivative's range over the run (1e-3 for the analytic ones; 5e-3
/// and 0.3 for the first and second derivatives the method takes by
/// backward differences, whose worst is just after the tail-off starts)
/// plus the central differences' rounding; `--nocapture` prints them.
#[test]
fn every_real_output_has_its_derivatives() {
    let _serial = serial();
    // The issue's trace: three second derivatives in one call.
    let c = guidance();
    init::<G>(c, None);
    assert_eq!(step::<G>(c, 0.0, 0.01).0, fmi3OK);
    let vrs = [vr::KAPPA, vr::ALPHA, vr::GAMMA];
    let mut d = [f64::NAN; 3];
    let s = unsafe {
        f3::fmi3GetOutputDerivatives::<G>(c, vrs.as_ptr(), 3, [2, 2, 2].as_ptr(), d.as_mut_ptr(), 3)
    };
    assert_eq!(s, fmi3OK, "{}", last_error());
    // On the line: no curvature, the angle constant.
    assert_eq!((d[0], d[2]), (0.0, 0.0));
    assert!(d[1] != 0.0);
    unsafe { f3::fmi3FreeInstance::<G>(c) };

    let outs = real_outputs();
    let name = |vr: u32| {
        rocket_guidance_fmu::INFO
            .variables
            .iter()
            .find(|v| v.vr == vr)
            .unwrap()
            .name
    };
    let h = 1e-3;
    let knots: Vec<f64> = rocket_guidance_fmu::bundled_tables()
        .iter()
        .find(|(n, _)| *n == "path.csv")
        .unwrap()
        .1
        .lines()
        .filter_map(|l| l.split(',').next()?.parse().ok())
        .collect();
    assert!(knots.len() > 10);
    let ix = outs.iter().position(|v| *v == vr::X).unwrap();
    let mut worst = Vec::new();
    for loop_on in [false, true] {
        let Points { y, d, stages } = derivative_run(6.0, h, loop_on, |c, now| {
            if loop_on {
                // The guidance's own x and angle, a deviation of 0.2 m.
                let at = |v| now[outs.iter().position(|o| *o == v).unwrap()];
                set::<G>(
                    c,
                    &[vr::X_IN, vr::GAMMA_IN, vr::DEVIATION_IN],
                    &[at(vr::X), at(vr::GAMMA), 0.2],
                );
            }
        });
        let n = y.len();
        let quiet = |k: usize| {
            k >= 4
                && k + 4 < n
                && stages[k - 4..=k + 4].iter().all(|s| *s == stages[k])
                && !knots
                    .iter()
                    .any(|s| (y[k - 4][ix]..=y[k + 4][ix]).contains(s))
        };
        for (j, &v) in outs.iter().enumerate() {
            if (v == vr::BETA_HOLD && loop_on) || (v == vr::KAPPA_LOOP && !loop_on) {
                continue;
            }
            for (order, d) in d.iter().enumerate() {
                let fd = |k: usize| match order {
                    0 => (y[k + 1][j] - y[k - 1][j]) / (2.0 * h),
                    _ => (y[k + 1][j] - 2.0 * y[k][j] + y[k - 1][j]) / (h * h),
                };
                let ks: Vec<usize> = (0..n).filter(|k| quiet(*k)).collect();
                assert!(ks.len() > 5000, "{}", ks.len());
                let range = ks.iter().map(|&k| fd(k).abs()).fold(0.0, f64::max);
                // The differences' rounding: a few ulps of the output over h^order.
                let size = y.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
                let noise = 64.0 * f64::EPSILON * size / h.powi(order as i32 + 1);
                let (err, at) = ks
                    .iter()
                    .map(|&k| ((d[k][j] - fd(k)).abs(), k))
                    .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a });
                // Backward differences (the method's own: α, β, q and
                // through the look-ahead's β̇ beta_hold) lag where β swings
                // fastest, just after the tail-off starts; the others are
                // analytic in the solver's x, V, V̇, V̈ and the filter.
                let differenced = [vr::ALPHA, vr::BETA, vr::Q, vr::BETA_HOLD].contains(&v);
                let tol = match (differenced, order) {
                    (true, 0) => 5e-3,
                    (true, _) => 0.3,
                    (false, _) => 1e-3,
                };
                assert!(
                    err <= tol * range + noise,
                    "{} order {} (loop {loop_on}): error {err:e} at t = {} of the range {range:e}",
                    name(v),
                    order + 1,
                    at as f64 * h
                );
                worst.push((
                    name(v),
                    order + 1,
                    loop_on,
                    err / range,
                    range,
                    at as f64 * h,
                ));
            }
        }
    }
    for w in &worst {
        eprintln!(
            "{:>11} order {} loop {:5}: max error {:.2e} of the range {:.3e} (at t = {:.3} s)",
            w.0, w.1, w.2, w.3, w.4, w.5
        );
    }
}

/// The bundled table's columns, as the arrays start.
fn bundled() -> Vec<Vec<f64>> {
    let t =
        rocket_guidance::tables::parse_aero(rocket_guidance::params::EXAMPLE_AERO_CSV, "aero.csv")
            .unwrap();
    (0..9)
        .map(|c| t.rows.iter().map(|r| r[c]).collect())
        .collect()
}

const ARRAYS: [u32; 9] = [301, 302, 303, 304, 305, 306, 307, 308, 309];
const AERO_N: u32 = 300;

fn fly_beta(c: *mut c_void) -> f64 {
    init::<G>(c, None);
    for k in 0..300 {
        assert_eq!(step::<G>(c, k as f64 * 1e-2, 1e-2).0, fmi3OK);
    }
    get::<G>(c, &[vr::BETA])[0]
}

#[test]
fn the_aerodynamic_table_as_arrays() {
    let _serial = serial();
    let columns = bundled();
    let rows = columns[0].len();
    // Read back as they start, in instantiated (no get) and initialization mode.
    let c = guidance();
    let mut n = 0u64;
    assert_eq!(
        unsafe { f3::fmi3GetUInt64::<G>(c, &AERO_N, 1, &mut n, 1) },
        fmi3Error
    );
    init::<G>(c, None);
    assert_eq!(
        unsafe { f3::fmi3GetUInt64::<G>(c, &AERO_N, 1, &mut n, 1) },
        fmi3OK
    );
    assert_eq!(n as usize, rows);
    let mut all = vec![0.0; 9 * rows];
    let s = unsafe { f3::fmi3GetFloat64::<G>(c, ARRAYS.as_ptr(), 9, all.as_mut_ptr(), all.len()) };
    assert_eq!(s, fmi3OK);
    assert_eq!(all, columns.concat());
    // A scalar and an array in one call, in order.
    let pair = [vr::T0, ARRAYS[0]];
    let mut out = vec![0.0; 1 + rows];
    let s = unsafe { f3::fmi3GetFloat64::<G>(c, pair.as_ptr(), 2, out.as_mut_ptr(), out.len()) };
    assert_eq!(s, fmi3OK);
    assert_eq!(out[0], 23000.0);
    assert_eq!(&out[1..], &columns[0][..]);
    let s = unsafe { f3::fmi3GetFloat64::<G>(c, pair.as_ptr(), 2, out.as_mut_ptr(), rows) };
    assert_eq!(s, fmi3Error);
    assert!(last_error().contains(&format!("aero.mach has {rows} values (aero.n = {rows})")));
    unsafe { f3::fmi3FreeInstance::<G>(c) };

    // The bundled table from the file, and the same values as arrays.
    let file = fly_beta(guidance());
    let c = guidance();
    assert_eq!(set::<G>(c, &ARRAYS, &columns.concat()), fmi3OK);
    assert_eq!(fly_beta(c), file);
    // Another table, as arrays: other numbers; every other row through
    // configuration mode.
    let c = guidance();
    let mut changed = columns.clone();
    changed[5].iter_mut().for_each(|x| *x *= 1.2);
    assert_eq!(set::<G>(c, &ARRAYS, &changed.concat()), fmi3OK);
    let more_lift = fly_beta(c);
    assert_ne!(more_lift, file);
    let c = guidance();
    unsafe {
        assert_eq!(f3::fmi3EnterConfigurationMode::<G>(c), fmi3OK);
        let half = rows.div_ceil(2) as u64;
        assert_eq!(f3::fmi3SetUInt64::<G>(c, &AERO_N, 1, &half, 1), fmi3OK);
        let too_few = 3u64;
        assert_eq!(
            f3::fmi3SetUInt64::<G>(c, &AERO_N, 1, &too_few, 1),
            fmi3Error
        );
        assert!(last_error().contains("aero.n = 3 is outside [4, 100000]"));
        assert_eq!(f3::fmi3ExitConfigurationMode::<G>(c), fmi3OK);
    }
    let coarse: Vec<Vec<f64>> = columns
        .iter()
        .map(|c| c.iter().step_by(2).copied().collect())
        .collect();
    assert_eq!(set::<G>(c, &ARRAYS, &coarse.concat()), fmi3OK);
    let b = fly_beta(c);
    assert!(
        (b - file).abs() < 1e-2 * file.abs() && b != file,
        "{b} {file}"
    );
    // Resized and not set: initialization names the array.
    let c = guidance();
    unsafe {
        assert_eq!(f3::fmi3EnterConfigurationMode::<G>(c), fmi3OK);
        assert_eq!(f3::fmi3SetUInt64::<G>(c, &AERO_N, 1, &5, 1), fmi3OK);
        assert_eq!(f3::fmi3ExitConfigurationMode::<G>(c), fmi3OK);
        assert_eq!(
            f3::fmi3EnterInitializationMode::<G>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi3OK
        );
        assert_eq!(f3::fmi3ExitInitializationMode::<G>(c), fmi3Error);
    }
    assert!(
        last_error().contains("aero.mach[0] is not set"),
        "{}",
        last_error()
    );
}

#[test]
fn output_derivatives_and_integers() {
    let _serial = serial();
    let c = guidance();
    init::<G>(c, None);
    for k in 0..100 {
        assert_eq!(step::<G>(c, k as f64 * 1e-2, 1e-2).0, fmi3OK);
    }
    let vrs = [vr::BETA, vr::BETA, vr::ALPHA];
    let orders = [1, 2, 1];
    let mut d = [0.0; 3];
    let s = unsafe {
        f3::fmi3GetOutputDerivatives::<G>(c, vrs.as_ptr(), 3, orders.as_ptr(), d.as_mut_ptr(), 3)
    };
    assert_eq!(s, fmi3OK);
    assert!(d.iter().all(|x| x.is_finite() && *x != 0.0), "{d:?}");
    for (v, o, why) in [
        (vr::BETA, 3, "orders 1 to 2"),
        (vr::T0, 1, "'T0' is not an output"),
        (0, 1, "'time' is not an output"),
    ] {
        let s = unsafe { f3::fmi3GetOutputDerivatives::<G>(c, &v, 1, &o, d.as_mut_ptr(), 1) };
        assert_eq!(s, fmi3Error);
        assert!(last_error().contains(why), "{}", last_error());
    }
    let (stage, mut it) = stage_and_iterations(c);
    unsafe {
        assert_eq!(
            f3::fmi3GetInt32::<G>(c, &vr::STAGE, 1, &mut it, 1),
            fmi3Error
        );
        assert!(
            last_error().contains("value reference 131 is 'stage', a Int64, not a Int32"),
            "{}",
            last_error()
        );
        let mut x = 0i64;
        assert_eq!(f3::fmi3GetInt64::<G>(c, &301, 1, &mut x, 1), fmi3Error);
        assert!(
            last_error().contains("'aero.mach', a Float64, not a Int64"),
            "{}",
            last_error()
        );
    }
    assert_eq!(stage, 1);
    assert!(it >= 1);
    // nValues must be the number of scalars asked for, for every type.
    let mut two = [0i64; 2];
    let mut two32 = [0i32; 2];
    let mut two64 = [0u64; 2];
    let mut names = [std::ptr::null(); 2];
    unsafe {
        assert_eq!(
            f3::fmi3GetInt64::<G>(c, &vr::STAGE, 1, two.as_mut_ptr(), 2),
            fmi3Error
        );
        assert!(last_error().contains("nValues = 2, but the 1 value references take 1 values"));
        assert_eq!(
            f3::fmi3GetInt32::<G>(c, &vr::ITERATIONS, 1, two32.as_mut_ptr(), 2),
            fmi3Error
        );
        assert_eq!(
            f3::fmi3GetUInt64::<G>(c, &300, 1, two64.as_mut_ptr(), 2),
            fmi3Error
        );
        assert_eq!(
            f3::fmi3GetString::<G>(c, &vr::AERO_TABLE, 1, names.as_mut_ptr(), 2),
            fmi3Error
        );
        assert_eq!(
            f3::fmi3SetInt64::<G>(c, &vr::ATMOSPHERE, 1, two.as_ptr(), 2),
            fmi3Error
        );
        let mut d2 = [0.0; 2];
        let o = 1;
        assert_eq!(
            f3::fmi3GetOutputDerivatives::<G>(c, &vr::BETA, 1, &o, d2.as_mut_ptr(), 2),
            fmi3Error
        );
    }
    let mut name: *const i8 = std::ptr::null();
    assert_eq!(
        unsafe { f3::fmi3GetString::<G>(c, &vr::AERO_TABLE, 1, &mut name, 1) },
        fmi3OK
    );
    assert_eq!(
        unsafe { CStr::from_ptr(name) }.to_str().unwrap(),
        "aero.csv"
    );
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}

#[test]
fn states_roll_back_and_travel_between_instances() {
    let _serial = serial();
    let c = guidance();
    init::<G>(c, None);
    for k in 0..100 {
        step::<G>(c, k as f64 * 1e-2, 1e-2);
    }
    let mut s = std::ptr::null_mut();
    unsafe { assert_eq!(f3::fmi3GetFMUState::<G>(c, &mut s), fmi3OK) };
    for k in 100..200 {
        step::<G>(c, k as f64 * 1e-2, 1e-2);
    }
    let first = get::<G>(c, &[vr::BETA, vr::X, 0]);
    let mut size = 0;
    unsafe {
        assert_eq!(f3::fmi3SetFMUState::<G>(c, s), fmi3OK);
        assert_eq!(f3::fmi3SerializedFMUStateSize::<G>(c, s, &mut size), fmi3OK);
    }
    let mut bytes = vec![0u8; size];
    unsafe {
        assert_eq!(
            f3::fmi3SerializeFMUState::<G>(c, s, bytes.as_mut_ptr(), size - 1),
            fmi3Error
        );
        assert_eq!(
            f3::fmi3SerializeFMUState::<G>(c, s, bytes.as_mut_ptr(), size),
            fmi3OK
        );
    }
    assert_eq!(&bytes[..8], b"FMI3SNAP");
    for k in 100..200 {
        step::<G>(c, k as f64 * 1e-2, 1e-2);
    }
    assert_eq!(get::<G>(c, &[vr::BETA, vr::X, 0]), first);
    let other = guidance();
    let mut r = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            f3::fmi3DeserializeFMUState::<G>(other, bytes.as_ptr(), size, &mut r),
            fmi3OK
        );
        assert_eq!(f3::fmi3SetFMUState::<G>(other, r), fmi3OK);
    }
    // The clock: the sum of the hundred steps (the anchor rule).
    assert_eq!(get::<G>(other, &[0]), [(0..100).fold(0.0, |t, _| t + 1e-2)]);
    for k in 100..200 {
        step::<G>(other, k as f64 * 1e-2, 1e-2);
    }
    assert_eq!(get::<G>(other, &[vr::BETA, vr::X, 0]), first);
    unsafe {
        assert_eq!(f3::fmi3FreeFMUState::<G>(c, &mut s), fmi3OK);
        assert!(s.is_null());
        assert_eq!(f3::fmi3FreeFMUState::<G>(other, &mut r), fmi3OK);
        f3::fmi3FreeInstance::<G>(c);
        f3::fmi3FreeInstance::<G>(other);
    }
}

#[test]
fn the_description_says_what_the_functions_do() {
    let _serial = serial();
    let xml = fmi_export::fmi3::description::model_description(&rocket_guidance_fmu::INFO);
    for needle in [
        r#"fmiVersion="3.0""#,
        &format!(
            r#"instantiationToken="{}""#,
            rocket_guidance_fmu::INFO.guid()
        ),
        r#"canGetAndSetFMUState="true""#,
        r#"canSerializeFMUState="true""#,
        r#"maxOutputDerivativeOrder="2""#,
        r#"providesIntermediateUpdate="false""#,
        r#"hasEventMode="false""#,
        r#"<Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>"#,
        r#"<UInt64 name="aero.n" valueReference="300""#,
        r#"causality="structuralParameter" variability="fixed" initial="exact" min="4" max="100000""#,
        r#"<Dimension valueReference="300"/>"#,
        r#"<Enumeration name="atmosphere" valueReference="101""#,
        r#"<EnumerationType name="Atmosphere">"#,
        r#"<String name="aeroTable" valueReference="201""#,
        r#"<Start value="aero.csv"/>"#,
        r#"<Output valueReference="31" dependencies=""/>"#,
    ] {
        assert!(xml.contains(needle), "{needle}");
    }
    let plant = fmi_export::fmi3::description::model_description(&rocket_plant_unit::INFO);
    assert!(plant.contains(r#"providesIntermediateUpdate="true""#));
    assert!(
        plant.contains(r#"causality="input" variability="continuous" intermediateUpdate="true""#)
    );
    let null = fmi_export::fmi3::description::model_description(&null_fmu::INFO);
    assert!(!null.contains("intermediateUpdate=\"true\"") && !null.contains("UInt64"));
}

// ---- RocketPlant's intermediate update, with a C callback ------------------

struct Seen {
    instance: *mut c_void,
    times: Vec<f64>,
    statuses: Vec<fmi3Status>,
    beta: Option<f64>,
}

static SEEN: Mutex<Option<SeenCell>> = Mutex::new(None);
struct SeenCell(Seen);
// SAFETY: the test's only thread uses it.
unsafe impl Send for SeenCell {}

unsafe extern "C" fn update(
    _: *mut c_void,
    tau: f64,
    set_requested: bool,
    get_ok: bool,
    finished: bool,
    early: bool,
    _: *mut u8,
    _: *mut f64,
) {
    assert!(set_requested && get_ok && finished && !early);
    let mut g = SEEN.lock().unwrap();
    let s = &mut g.as_mut().unwrap().0;
    s.times.push(tau);
    let c = s.instance;
    // time is readable at the point; beta settable, a parameter not; no step.
    s.statuses.push(get_status(c, tau));
    if let Some(b) = s.beta {
        s.statuses
            .push(set::<P>(c, &[rocket_plant_unit::vr::BETA], &[b]));
    }
    s.statuses.push(set::<P>(c, &[vr::T0], &[1.0]));
    s.statuses.push(step::<P>(c, tau, 1e-3).0);
    s.statuses.push(unsafe { f3::fmi3Reset::<P>(c) });
    unsafe { f3::fmi3FreeInstance::<P>(c) };
}

fn get_status(c: *mut c_void, tau: f64) -> fmi3Status {
    let t = get::<P>(c, &[0])[0];
    if t == tau { fmi3OK } else { fmi3Fatal }
}

fn plant_flight(callback: Update, beta: Option<f64>) -> (Vec<f64>, Vec<f64>, Vec<fmi3Status>) {
    let c = new!(P, rocket_plant_unit::INFO.guid(), callback);
    assert!(!c.is_null());
    *SEEN.lock().unwrap() = Some(SeenCell(Seen {
        instance: c,
        times: Vec::new(),
        statuses: Vec::new(),
        beta,
    }));
    init::<P>(c, None);
    assert_eq!(set::<P>(c, &[rocket_plant_unit::vr::BETA], &[0.02]), fmi3OK);
    for k in 0..100 {
        let (s, flags, last) = step::<P>(c, k as f64 * 1e-2, 1e-2);
        assert_eq!((s, flags), (fmi3OK, [false; 3]));
        // The importer's own t + h.
        assert_eq!(last, k as f64 * 1e-2 + 1e-2);
    }
    let out = get::<P>(c, &[rocket_plant_unit::vr::X, rocket_plant_unit::vr::ALPHA]);
    unsafe { f3::fmi3FreeInstance::<P>(c) };
    let s = SEEN.lock().unwrap().take().unwrap().0;
    (out, s.times, s.statuses)
}

#[test]
fn the_plant_takes_beta_at_its_substeps() {
    let _serial = serial();
    let (held, none, _) = plant_flight(None, None);
    assert!(none.is_empty());
    let (same, times, statuses) = plant_flight(Some(update), None);
    assert_eq!(same, held, "a callback that sets nothing leaves the bits");
    assert_eq!(times.len(), 100 * 9);
    assert!(times.windows(2).all(|w| w[1] > w[0]));
    assert!((times[0] - 1e-3).abs() < 1e-15 && (times[8] - 9e-3).abs() < 1e-15);
    // Per call: time read, T0 refused, the step refused, reset refused.
    assert!(
        statuses
            .chunks(4)
            .all(|c| c == [fmi3OK, fmi3Error, fmi3Error, fmi3Error]),
        "{:?}",
        &statuses[..8]
    );
    let (moved, _, statuses) = plant_flight(Some(update), Some(0.03));
    assert!(
        statuses
            .chunks(5)
            .all(|c| c == [fmi3OK, fmi3OK, fmi3Error, fmi3Error, fmi3Error])
    );
    assert_ne!(moved, held);
    // beta set at every inner point to the same value as before the step:
    // the flight with beta = 0.03 held from the start of each step... only
    // after the first substep: closer to 0.03 held than to 0.02 held.
    let c = new!(P, rocket_plant_unit::INFO.guid(), None);
    init::<P>(c, None);
    assert_eq!(set::<P>(c, &[rocket_plant_unit::vr::BETA], &[0.03]), fmi3OK);
    for k in 0..100 {
        step::<P>(c, k as f64 * 1e-2, 1e-2);
    }
    let high = get::<P>(c, &[rocket_plant_unit::vr::X, rocket_plant_unit::vr::ALPHA]);
    unsafe { f3::fmi3FreeInstance::<P>(c) };
    assert!(
        (moved[1] - high[1]).abs() < (moved[1] - held[1]).abs(),
        "{moved:?} {high:?} {held:?}"
    );
}

/// The plant's instance for [`poison`], and the inner points it has seen.
static POISONED: std::sync::atomic::AtomicPtr<c_void> =
    std::sync::atomic::AtomicPtr::new(std::ptr::null_mut());
static POISON_CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// At the fifth inner point of the step, beta = NaN: the next piece fails.
unsafe extern "C" fn poison(
    _: *mut c_void,
    _: f64,
    _: bool,
    _: bool,
    _: bool,
    _: bool,
    _: *mut u8,
    _: *mut f64,
) {
    use std::sync::atomic::Ordering::SeqCst;
    if POISON_CALLS.fetch_add(1, SeqCst) == 4 {
        let c = POISONED.load(SeqCst);
        assert_eq!(
            set::<P>(c, &[rocket_plant_unit::vr::BETA], &[f64::NAN]),
            fmi3OK
        );
    }
}

/// A step discarded in its sixth piece, after five intermediate updates
/// (the importer set beta = NaN in the fifth): the plant is back where the
/// step started, beta as it was before the call (the importer's set inside
/// the call undone with the rest), and the retry flies to a plain run's
/// bits.
#[test]
fn a_step_discarded_between_intermediate_updates_is_undone_whole() {
    use rocket_plant_unit::vr as pv;
    use std::sync::atomic::Ordering::SeqCst;
    let _serial = serial();
    let c = new!(P, rocket_plant_unit::INFO.guid(), Some(poison));
    POISONED.store(c, SeqCst);
    init::<P>(c, None);
    assert_eq!(set::<P>(c, &[pv::BETA], &[0.02]), fmi3OK);
    let outs = [0, pv::BETA, pv::X, pv::V, pv::ALPHA, pv::Q, pv::DEVIATION];
    POISON_CALLS.store(100, SeqCst);
    assert_eq!(step::<P>(c, 0.0, 1e-2).0, fmi3OK);
    let before = get::<P>(c, &outs);
    POISON_CALLS.store(0, SeqCst);
    let (s, flags, last) = step::<P>(c, 1e-2, 1e-2);
    assert_eq!((s, flags, last), (fmi3Discard, [false; 3], 1e-2));
    assert!(POISON_CALLS.load(SeqCst) == 5, "the sixth piece failed");
    let after = get::<P>(c, &outs);
    assert!(
        after
            .iter()
            .zip(&before)
            .all(|(a, b)| a.to_bits() == b.to_bits()),
        "{after:?} {before:?}"
    );
    // The retry (the callback now sets nothing: its count is past 4).
    assert_eq!(step::<P>(c, 1e-2, 1e-2).0, fmi3OK);
    let plain = new!(P, rocket_plant_unit::INFO.guid(), None);
    init::<P>(plain, None);
    assert_eq!(set::<P>(plain, &[pv::BETA], &[0.02]), fmi3OK);
    for k in 0..2 {
        assert_eq!(step::<P>(plain, k as f64 * 1e-2, 1e-2).0, fmi3OK);
    }
    assert_eq!(get::<P>(c, &outs), get::<P>(plain, &outs));
    unsafe {
        f3::fmi3FreeInstance::<P>(c);
        f3::fmi3FreeInstance::<P>(plain);
    }
}

#[test]
fn the_experiment_is_checked_at_initialization() {
    let _serial = serial();
    let c = guidance();
    unsafe {
        for (start, stop_defined, stop, why) in [
            (f64::NAN, 0, 0.0, "startTime = NaN is not finite"),
            (f64::INFINITY, 0, 0.0, "startTime = inf is not finite"),
            (1.0, 1, 0.5, "stopTime = 0.5 is before startTime = 1"),
            (1.0, 1, f64::NAN, "stopTime = NaN is before startTime = 1"),
        ] {
            let s = f3::fmi3EnterInitializationMode::<G>(c, 0, 0.0, start, stop_defined, stop);
            assert_eq!(s, fmi3Error, "{why}");
            assert!(last_error().contains(why), "{}", last_error());
        }
        // A stop time equal to the start, or undefined: accepted; the
        // experiment starts at startTime.
        assert_eq!(
            f3::fmi3EnterInitializationMode::<G>(c, 0, 0.0, 2.0, 1, 2.0),
            fmi3OK
        );
        assert_eq!(f3::fmi3ExitInitializationMode::<G>(c), fmi3OK);
    }
    assert_eq!(get::<G>(c, &[0]), [2.0]);
    assert_eq!(step::<G>(c, 2.0, 1e-3).0, fmi3Error);
    assert!(last_error().contains("passes the stop time 2"));
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}

/// The slack on the communication point is relative (1e-9 of the time, at
/// least 1e-9 s), and a step may end exactly on the stop time.
#[test]
fn the_time_slack_is_relative_and_the_stop_time_is_reachable() {
    let _serial = serial();
    let c = guidance();
    init::<G>(c, Some(12.0));
    for k in 0..10 {
        assert_eq!(step::<G>(c, k as f64, 1.0).0, fmi3OK);
    }
    // At t = 10 s the slack is 1e-8 s: 5e-9 s off is accepted, 5e-8 s not.
    assert_eq!(step::<G>(c, 10.0 + 5e-8, 1.0).0, fmi3Error);
    let (s, _, last) = step::<G>(c, 10.0 + 5e-9, 1.0 - 5e-9);
    assert_eq!((s, last), (fmi3OK, 11.0));
    // To the stop time exactly, then not beyond it.
    assert_eq!(step::<G>(c, 11.0, 1.0), (fmi3OK, [false; 3], 12.0));
    assert_eq!(step::<G>(c, 12.0, 1e-3).0, fmi3Error);
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}

/// The stop time's slack is relative too: at 12 s, 5e-9 s past it is
/// within it.
#[test]
fn the_stop_time_slack_is_relative() {
    let _serial = serial();
    let c = guidance();
    init::<G>(c, Some(12.0));
    assert_eq!(step::<G>(c, 0.0, 12.0 + 5e-9).0, fmi3OK);
    unsafe { f3::fmi3FreeInstance::<G>(c) };
    let c = guidance();
    init::<G>(c, Some(12.0));
    assert_eq!(step::<G>(c, 0.0, 12.0 + 5e-8).0, fmi3Error);
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}

/// startValues.txt in the resources folder replaces start values, as in
/// FMI 2.0; a line naming no parameter is a warning. Errors reach the
/// logger with logging off; warnings only once their category is on.
#[test]
fn start_values_and_log_categories() {
    let _serial = serial();
    let d = std::env::temp_dir().join(format!("rg-conf3-start-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    for (n, t) in rocket_guidance_fmu::bundled_tables() {
        std::fs::write(d.join(n), t).unwrap();
    }
    std::fs::write(
        d.join("startValues.txt"),
        "# the variant\nT0 = 50000\nnoSuch = 1\natmosphere = 2\n",
    )
    .unwrap();
    let r = CString::new(format!("{}/", d.display())).unwrap();
    let t = CString::new(rocket_guidance_fmu::INFO.guid()).unwrap();
    let make = |logging: u8| unsafe {
        f3::fmi3InstantiateCoSimulation::<G>(
            c"start".as_ptr(),
            t.as_ptr(),
            r.as_ptr(),
            0,
            logging,
            0,
            0,
            std::ptr::null(),
            0,
            OWN as *mut c_void,
            Some(logger),
            None,
        )
    };
    let c = make(1);
    assert!(!c.is_null());
    let warnings: Vec<String> = OWN_LOG
        .lock()
        .unwrap()
        .iter()
        .filter(|(s, _)| *s == 1)
        .map(|(_, m)| m.clone())
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let warned =
        OWN_LOG.lock().unwrap().iter().any(|(s, m)| {
            *s == 1 && m.contains("line 3") && m.contains("'noSuch' is not a parameter")
        });
    assert!(warned, "{:?}", OWN_LOG.lock().unwrap());
    init::<G>(c, None);
    assert_eq!(get::<G>(c, &[vr::T0]), [50000.0]);
    let mut atm = 0i64;
    assert_eq!(
        unsafe { f3::fmi3GetInt64::<G>(c, &vr::ATMOSPHERE, 1, &mut atm, 1) },
        fmi3OK
    );
    assert_eq!(atm, 2);
    unsafe { f3::fmi3FreeInstance::<G>(c) };
    // Logging off: the warning is not passed on, an error is.
    OWN_LOG.lock().unwrap().clear();
    let c = make(0);
    assert!(OWN_LOG.lock().unwrap().is_empty());
    assert_eq!(step::<G>(c, 0.0, 0.1).0, fmi3Error);
    assert_eq!(OWN_LOG.lock().unwrap().len(), 1);
    // Warnings on: an unknown category is a warning itself.
    let cats = [c"logStatusWarning".as_ptr(), c"noSuchCategory".as_ptr()];
    assert_eq!(
        unsafe { f3::fmi3SetDebugLogging::<G>(c, 1, 2, cats.as_ptr()) },
        fmi3Warning
    );
    let own = OWN_LOG.lock().unwrap().last().unwrap().1.clone();
    assert!(
        own.contains("unknown log categories [\"noSuchCategory\"]"),
        "{own}"
    );
    unsafe { f3::fmi3FreeInstance::<G>(c) };
    std::fs::remove_dir_all(&d).unwrap();
}

/// An enumeration takes its items only; the refusal lists them.
#[test]
fn enumerations_take_their_items() {
    let _serial = serial();
    let c = guidance();
    unsafe {
        assert_eq!(
            f3::fmi3SetInt64::<G>(c, &vr::ATMOSPHERE, 1, &7, 1),
            fmi3Error
        );
        let e = last_error();
        assert!(
            e.contains("atmosphere = 7 is not an item of Atmosphere: allowed 1 (paper), 2 (isa76)"),
            "{e}"
        );
        assert_eq!(f3::fmi3SetInt64::<G>(c, &vr::ATMOSPHERE, 1, &2, 1), fmi3OK);
        // Another enumeration, other items.
        let feedback = vr::STATE_SOURCE;
        assert_eq!(f3::fmi3SetInt64::<G>(c, &feedback, 1, &0, 1), fmi3Error);
        assert!(
            last_error().contains("stateSource = 0 is not an item of StateSource"),
            "{}",
            last_error()
        );
    }
    init::<G>(c, None);
    let mut a = 0i64;
    assert_eq!(
        unsafe { f3::fmi3GetInt64::<G>(c, &vr::ATMOSPHERE, 1, &mut a, 1) },
        fmi3OK
    );
    assert_eq!(a, 2);
    unsafe { f3::fmi3FreeInstance::<G>(c) };
}
