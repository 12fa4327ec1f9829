//! The FMI 3.0 layer's defences against its own unit, with a fake model that
//! misbehaves on purpose: a panic inside fmi3DoStep is caught and reported
//! as fmi3Fatal with its message, after which only fmi3FreeInstance is
//! served; intermediate points outside the step, repeated or decreasing are
//! ignored (the step still ends exactly at its end); and a unit without
//! structural parameters refuses configuration mode.
#![allow(clippy::undocumented_unsafe_blocks)]

use fmi_export::ffi::fmi3 as f3;
use fmi_export::fmi3::types::fmi3Status::{self, *};
use fmi_unit::description::{
    Causality, GuidCache, Kind, ModelInfo, UnitDefinition, Variability, Variable,
};
use fmi_unit::{Log, Model, StepOutcome};
use std::ffi::{CStr, CString, c_void};
use std::path::Path;
use std::sync::Mutex;

static INFO: ModelInfo = ModelInfo {
    model_identifier: "Fake",
    description: "A unit that misbehaves on purpose",
    version: "0",
    log_categories: &[
        ("logStatusError", ""),
        ("logStatusWarning", ""),
        ("logStatusDiscard", ""),
    ],
    default_experiment: (0.0, 1.0, 0.1),
    units: &[UnitDefinition {
        name: "m",
        base: [0, 1, 0, 0],
        display: None,
    }],
    enumerations: &[],
    variables: &[
        Variable {
            name: "u",
            vr: 1,
            description: "input",
            causality: Causality::Input,
            variability: Variability::Continuous,
            kind: Kind::Real {
                start: Some(0.0),
                unit: Some("m"),
                display_unit: None,
                min: None,
                max: None,
            },
        },
        Variable {
            name: "steps",
            vr: 2,
            description: "pieces stepped",
            causality: Causality::Output,
            variability: Variability::Continuous,
            kind: Kind::Real {
                start: None,
                unit: None,
                display_unit: None,
                min: None,
                max: None,
            },
        },
    ],
    dimensions: &[],
    arrays: &[],
    about_html: "",
    max_output_derivative_order: 0,
    can_interpolate_inputs: false,
    intermediate_update: &[1],
    guid_cache: GuidCache::new(),
};

/// u < 0 at a step: panics. Its intermediate points: garbage around the
/// good ones.
#[derive(Clone, Default)]
struct Fake {
    u: f64,
    steps: f64,
    ends: Vec<f64>,
}

impl Model for Fake {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn new() -> Self {
        Fake::default()
    }
    fn get_real(&self, vr: u32) -> f64 {
        if vr == 1 { self.u } else { self.steps }
    }
    fn get_integer(&self, _: u32) -> i32 {
        0
    }
    fn get_string(&self, _: u32) -> &str {
        ""
    }
    fn set_real(&mut self, _: u32, v: f64) {
        self.u = v;
    }
    fn set_integer(&mut self, _: u32, _: i32) {}
    fn set_string(&mut self, _: u32, _: &str) {}
    fn exit_initialization(
        &mut self,
        _: f64,
        _: Option<&Path>,
        _: &impl Log,
    ) -> Result<(), Self::Error> {
        Ok(())
    }
    fn intermediate_points(&self, t: f64, h: f64) -> Vec<f64> {
        let q = h / 4.0;
        // Before the step, a good point, the same again, an earlier one, a
        // good one, the end, beyond the end.
        vec![t - q, t + q, t + q, t, t + 2.0 * q, t + h, t + 2.0 * h]
    }
    fn do_step(&mut self, t: f64, h: f64, _: &impl Log) -> StepOutcome {
        if self.u < 0.0 {
            panic!("u = {} is negative", self.u);
        }
        self.steps += 1.0;
        self.ends.push(t + h);
        StepOutcome::Done
    }
    type Checkpoint = (f64, f64);
    fn checkpoint(&self) -> (f64, f64) {
        (self.u, self.steps)
    }
    fn rollback(&mut self, (u, steps): (f64, f64)) {
        (self.u, self.steps) = (u, steps);
    }
    fn to_bytes(&self) -> Vec<u8> {
        Vec::new()
    }
    type Error = std::convert::Infallible;
    fn from_bytes(_: &[u8]) -> Result<Self, Self::Error> {
        Ok(Fake::default())
    }
}

static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(_: *mut c_void, s: fmi3Status, _: *const i8, m: *const i8) {
    let m = unsafe { CStr::from_ptr(m) }.to_string_lossy().into_owned();
    LOG.lock().unwrap().push((s as i32, m));
}

static CALLS: Mutex<Vec<f64>> = Mutex::new(Vec::new());

/// The tests share the log and the calls: each runs alone.
static SERIAL: Mutex<()> = Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

unsafe extern "C" fn update(
    _: *mut c_void,
    tau: f64,
    _: bool,
    _: bool,
    _: bool,
    _: bool,
    _: *mut u8,
    _: *mut f64,
) {
    CALLS.lock().unwrap().push(tau);
}

fn instance(with_update: bool) -> *mut c_void {
    instance_until(with_update, None)
}

/// An instance in step mode at t = 0, with the stop time `stop` if given.
fn instance_until(with_update: bool, stop: Option<f64>) -> *mut c_void {
    let t = CString::new(INFO.guid()).unwrap();
    let dir = CString::new(format!("{}/", std::env::temp_dir().display())).unwrap();
    let c = unsafe {
        f3::fmi3InstantiateCoSimulation::<Fake>(
            c"fake".as_ptr(),
            t.as_ptr(),
            dir.as_ptr(),
            0,
            1,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(logger),
            if with_update { Some(update) } else { None },
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(
            f3::fmi3EnterInitializationMode::<Fake>(
                c,
                0,
                0.0,
                0.0,
                u8::from(stop.is_some()),
                stop.unwrap_or(0.0)
            ),
            fmi3OK
        );
        assert_eq!(f3::fmi3ExitInitializationMode::<Fake>(c), fmi3OK);
    }
    c
}

fn step(c: *mut c_void, t: f64, h: f64) -> (fmi3Status, f64) {
    let (mut e, mut term, mut r, mut last) = (false, false, false, -1.0);
    let s = unsafe { f3::fmi3DoStep::<Fake>(c, t, h, 1, &mut e, &mut term, &mut r, &mut last) };
    (s, last)
}

fn get(c: *mut c_void, vr: u32) -> (fmi3Status, f64) {
    let mut v = f64::NAN;
    let s = unsafe { f3::fmi3GetFloat64::<Fake>(c, &vr, 1, &mut v, 1) };
    (s, v)
}

#[test]
fn a_panic_in_the_model_is_fatal_with_its_message() {
    let _serial = serial();
    for with_update in [false, true] {
        let c = instance(with_update);
        let u = -1.0;
        assert_eq!(
            unsafe { f3::fmi3SetFloat64::<Fake>(c, &1, 1, &u, 1) },
            fmi3OK
        );
        LOG.lock().unwrap().clear();
        assert_eq!(step(c, 0.0, 0.1).0, fmi3Fatal);
        let log = LOG.lock().unwrap().clone();
        assert!(
            log.iter().any(|(s, m)| *s == 4
                && m == "fmi3DoStep: internal error (panic: u = -1 is negative); the instance is unusable"),
            "{log:?}"
        );
        // Only fmi3FreeInstance now.
        assert_eq!(get(c, 2).0, fmi3Error);
        assert_eq!(unsafe { f3::fmi3Reset::<Fake>(c) }, fmi3Error);
        assert!(
            LOG.lock()
                .unwrap()
                .last()
                .unwrap()
                .1
                .contains("failed fatally before")
        );
        unsafe { f3::fmi3FreeInstance::<Fake>(c) };
    }
}

#[test]
fn intermediate_points_outside_the_step_are_ignored() {
    let _serial = serial();
    let c = instance(true);
    CALLS.lock().unwrap().clear();
    let (s, last) = step(c, 0.0, 0.4);
    assert_eq!((s, last), (fmi3OK, 0.4));
    // The good inner points only, in order; the step in three pieces.
    assert_eq!(*CALLS.lock().unwrap(), [0.1, 0.2]);
    assert_eq!(get(c, 2), (fmi3OK, 3.0));
    assert_eq!(get(c, 0), (fmi3OK, 0.4));
    unsafe { f3::fmi3FreeInstance::<Fake>(c) };
    // Without a callback: one piece.
    let c = instance(false);
    assert_eq!(step(c, 0.0, 0.4), (fmi3OK, 0.4));
    assert_eq!(get(c, 2), (fmi3OK, 1.0));
    unsafe { f3::fmi3FreeInstance::<Fake>(c) };
}

#[test]
fn no_structural_parameter_no_configuration_mode() {
    let _serial = serial();
    let t = CString::new(INFO.guid()).unwrap();
    let c = unsafe {
        f3::fmi3InstantiateCoSimulation::<Fake>(
            c"fake".as_ptr(),
            t.as_ptr(),
            std::ptr::null(),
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
    assert!(!c.is_null());
    assert_eq!(
        unsafe { f3::fmi3EnterConfigurationMode::<Fake>(c) },
        fmi3Error
    );
    assert!(
        LOG.lock()
            .unwrap()
            .iter()
            .any(|(_, m)| m.contains("the unit has no structural parameter"))
    );
    unsafe { f3::fmi3FreeInstance::<Fake>(c) };
}

#[test]
fn the_description_gives_time_a_unit_only_if_s_is_declared() {
    let _serial = serial();
    let xml = fmi_export::fmi3::description::model_description(&INFO);
    assert!(
        xml.contains(r#"causality="independent" variability="continuous"/>"#),
        "{xml}"
    );
    assert!(!xml.contains(r#"unit="s""#));
    let ours = fmi_export::fmi3::description::model_description(&rocket_guidance_fmu::INFO);
    assert!(ours.contains(r#"causality="independent" variability="continuous" unit="s"/>"#));
}

#[test]
fn the_packager_reads_the_description_the_writer_writes() {
    let _serial = serial();
    let p = fmi_export::ffi::fmi3::text::<rocket_guidance_fmu::RocketGuidance>();
    let text = unsafe { CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(
        text,
        fmi_export::fmi3::description::model_description(&rocket_guidance_fmu::INFO)
    );
    // And the FMI 2.0 layer's two texts.
    let text2 = |doc| {
        let p = fmi_export::ffi::fmi2::text::<rocket_guidance_fmu::RocketGuidance>(doc);
        unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
    };
    let info = &rocket_guidance_fmu::INFO;
    assert_eq!(
        text2(false),
        fmi_export::fmi2::description::model_description(info)
    );
    assert_eq!(text2(true), info.documentation());
}

/// The anchor rule on its edges: a communication point within a relative
/// [`ANCHOR_SLACK`] of the unit's clock is the clock (the step ends at
/// `clock + h`, where a model's look-ahead ended); one just
/// beyond is taken as it comes (`t + h`), so the clock follows an importer
/// that drifts; after a state restore the rule anchors on the restored
/// clock. Whichever the clock, a whole step reports the importer's own
/// `t + h` as its last successful time (an importer may compare the two to
/// the bit); `time` (value reference 0) is the clock.
///
/// [`ANCHOR_SLACK`]: fmi_export::instance::ANCHOR_SLACK
#[test]
fn the_step_anchors_on_the_units_clock_within_the_grid_tolerance() {
    use fmi_export::instance::ANCHOR_SLACK;
    let _serial = serial();
    let c = instance_until(false, None);
    assert_eq!(step(c, 0.0, 0.25), (fmi3OK, 0.25));
    // Within (at the edge): the clock's sum, not the importer's; the
    // report is the importer's.
    let within = 0.25 + 0.99 * ANCHOR_SLACK;
    assert_ne!(within + 0.25, 0.5);
    assert_eq!(step(c, within, 0.25), (fmi3OK, within + 0.25));
    assert_eq!(get(c, 0), (fmi3OK, 0.5));
    // Just outside: the importer's time, as it comes.
    let outside = 0.5 - 1.01 * ANCHOR_SLACK;
    assert_eq!(step(c, outside, 0.25), (fmi3OK, outside + 0.25));
    let clock = outside + 0.25;
    assert_eq!(get(c, 0), (fmi3OK, clock));
    // After a rollback to a saved state: the saved clock anchors.
    let mut saved = std::ptr::null_mut();
    unsafe { assert_eq!(f3::fmi3GetFMUState::<Fake>(c, &mut saved), fmi3OK) };
    assert_eq!(step(c, clock, 0.1), (fmi3OK, clock + 0.1));
    unsafe { assert_eq!(f3::fmi3SetFMUState::<Fake>(c, saved), fmi3OK) };
    let near = clock - 0.5 * ANCHOR_SLACK;
    assert_ne!(near + 0.125, clock + 0.125);
    assert_eq!(step(c, near, 0.125), (fmi3OK, near + 0.125));
    assert_eq!(get(c, 0), (fmi3OK, clock + 0.125));
    unsafe {
        assert_eq!(f3::fmi3FreeFMUState::<Fake>(c, &mut saved), fmi3OK);
        f3::fmi3FreeInstance::<Fake>(c);
    }
}

/// The step's checks on their edges (both versions share them): the
/// communication point is taken within a relative 1e-9 of the unit's time,
/// edge included, and a step may end up to a relative 1e-9 past the stop
/// time, edge included; just beyond either it is refused and nothing moves.
#[test]
fn the_step_checks_take_their_edges() {
    use fmi_export::instance::TIME_SLACK;
    let _serial = serial();
    let stop = 1.0;
    // The time: exactly the slack away is taken, twice it is not.
    let c = instance_until(false, Some(stop));
    assert_eq!(step(c, 2.0 * TIME_SLACK, 0.25).0, fmi3Error);
    assert_eq!(step(c, -2.0 * TIME_SLACK, 0.25).0, fmi3Error);
    assert_eq!(step(c, TIME_SLACK, 0.25), (fmi3OK, TIME_SLACK + 0.25));
    unsafe { f3::fmi3FreeInstance::<Fake>(c) };
    // The stop time: a step to exactly stop + slack is taken, one a slack
    // further is not.
    let limit = stop + TIME_SLACK * stop;
    let c = instance_until(false, Some(stop));
    assert_eq!(step(c, 0.0, limit + TIME_SLACK).0, fmi3Error);
    assert_eq!(get(c, 2), (fmi3OK, 0.0));
    assert_eq!(step(c, 0.0, limit), (fmi3OK, limit));
    unsafe { f3::fmi3FreeInstance::<Fake>(c) };
}
