//! The system against the closed-loop study of the dispersion crate (the
//! same loop written on the core library's calls, not on the units'), and
//! the master's own rules: the connection, the start values each unit gets,
//! the errors that name the variable, the interruption.

use rocket_guidance::guidance::steer::LineFeedback;
use rocket_guidance::model::example_tables;
use rocket_guidance::params::EXAMPLE_WIND_CSV;
use rocket_guidance_dispersion::Spec;
use rocket_guidance_dispersion::closed_loop::{LoopOptions, run_loop_case};
use rocket_system::{Command, System, SystemError, Trace, Value, run};

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn go(s: &System) -> Trace {
    run(s, &mut |_, _| true).unwrap_or_else(|e| panic!("{e}"))
}

fn real(x: f64) -> Value {
    Value::Real(x)
}

/// A real rocket (thrust scale, launch errors, a misaligned thrust, a servo
/// with its limits, the example wind reversed and scaled, a vertical gust)
/// and the law's rocket dispersed in T0: the study's case and the system's
/// flight give the same deviation to the rounding of their step ends
/// (measured: 1.1e-12 relative in the max, 1.8e-12 m at the end).
#[test]
fn the_system_flies_the_closed_loop_studys_case() {
    let spec = Spec::parse(
        r#"
seed = 7
t_final = 12.0
[nominal]
servoDamping = 0.6
servoRateLimit = 5.0
canardLimit = 0.25
nozzleArm = 1.5
[quantities.T0]
dist = "normal"
sigma = 460.0
[quantities.thrustScale]
dist = "normal"
sigma = 0.02
[quantities.gammaError0]
dist = "normal"
sigma = 0.004
[quantities.tipOffRate]
dist = "normal"
sigma = 0.03
[quantities.thrustAngle]
dist = "normal"
sigma = 0.001
[quantities.servoFrequency]
dist = "uniform"
low = 12.0
high = 18.0
[quantities.windScale]
dist = "uniform"
low = -1.5
high = -0.5
[quantities.gustAmplitude]
dist = "uniform"
low = 5.0
high = 10.0
[quantities.gustTime]
dist = "uniform"
low = 4.0
high = 6.0
"#,
        "the test's spec",
    )
    .unwrap();
    let (aero, mass) = example_tables();
    let case = &spec.sample(3)[1];
    let value = |name: &str| {
        case.values
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| *v)
            .or_else(|| spec.nominal.get(name).copied())
    };
    let design = LineFeedback {
        bandwidth: 3.0,
        ..LineFeedback::default()
    };
    let h = 0.01;
    let study = run_loop_case(
        &spec,
        &aero,
        &mass,
        case,
        LoopOptions {
            step: h,
            feedback: Some(design),
        },
    );
    assert_eq!(study.failure, None);

    // The example wind, scaled, as the plant's windTable.
    let scale = value("windScale").unwrap();
    let mut csv = String::new();
    for (i, line) in EXAMPLE_WIND_CSV.lines().enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        if i == 0 || line.starts_with('#') || cells.len() != 3 {
            csv += line;
        } else {
            let w = |c: &str| c.trim().parse::<f64>().unwrap() * scale;
            csv += &format!("{},{:?},{:?}", cells[0], w(cells[1]), w(cells[2]));
        }
        csv.push('\n');
    }
    let dir = std::env::temp_dir().join(format!("rocket-system-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let wind = dir.join("wind.csv");
    std::fs::write(&wind, csv).unwrap();

    let mut s = System::new(h, spec.t_final);
    s.guidance = vec![
        ("stateSource".into(), Value::Text("measured".into())),
        ("lineFeedback".into(), Value::Text("on".into())),
        ("lineBandwidth".into(), real(3.0)),
        ("holdStep".into(), real(h)),
    ];
    let departures = [
        "T0",
        "thrustScale",
        "gammaError0",
        "tipOffRate",
        "thrustAngle",
        "nozzleArm",
        "servoFrequency",
        "servoDamping",
        "servoRateLimit",
        "canardLimit",
    ];
    s.plant = departures
        .iter()
        .map(|n| (n.to_string(), real(value(n).unwrap())))
        .collect();
    s.plant
        .push(("windTable".into(), Value::Text(wind.display().to_string())));
    let (a, start, length) = (
        value("gustAmplitude").unwrap(),
        value("gustTime").unwrap(),
        1.0,
    );
    let gust = (0..s.steps())
        .map(|k| {
            let t = k as f64 * h;
            if (start..=start + length).contains(&t) {
                0.5 * a * (1.0 - (2.0 * std::f64::consts::PI * (t - start) / length).cos())
            } else {
                0.0
            }
        })
        .collect();
    s.plant_inputs = vec![("w_z".into(), gust)];
    let trace = go(&s);
    std::fs::remove_dir_all(&dir).ok();

    let flown = max_abs(&trace.deviation);
    assert!(flown > 0.02, "a real rocket: {flown} m");
    assert!(
        (flown - study.max_deviation).abs() <= 1e-10 * flown,
        "{flown} vs the study's {}",
        study.max_deviation
    );
    let last = *trace.deviation.last().unwrap();
    assert!(
        (last - study.final_deviation).abs() <= 1e-10,
        "{last} vs {}",
        study.final_deviation
    );
    assert_eq!(trace.t.len(), s.steps() + 1);
    assert_eq!(trace.t[1200], 12.0);
    // The servo flies what it was sent, late: never the command itself.
    assert_ne!(trace.beta_actual[100], trace.command[100]);
}

/// Loop off, the internal state: `beta_hold` keeps the plant on the line to
/// a millimetre; `beta`, held over the step, lags by half of it and the
/// rocket leaves the line by decimetres (the guide's warning).
#[test]
fn beta_hold_holds_the_line_where_beta_lags() {
    let mut s = System::new(0.01, 25.0);
    s.guidance = vec![("T0".into(), real(50_000.0))];
    let hold = go(&s);
    s.command = Command::Beta;
    let lagging = go(&s);
    let (a, b) = (max_abs(&hold.deviation), max_abs(&lagging.deviation));
    assert!(a < 1e-3, "beta_hold: {a} m");
    assert!(b > 0.05 && b > 100.0 * a, "beta: {b} m vs {a} m");
    // What is connected is what the plant is given.
    assert_eq!(lagging.command[10], lagging.beta[10]);
    assert_ne!(hold.command[10], hold.beta[10]);
    assert!(hold.command.last().unwrap().is_nan());
}

/// A parameter of the guidance the plant also has goes to both (the same
/// rocket); the plant's own values win.
#[test]
fn the_guidances_rocket_is_the_plants_unless_the_plant_says_otherwise() {
    let mut s = System::new(0.01, 10.0);
    s.guidance = vec![("T0".into(), real(50_000.0))];
    let same = go(&s);
    s.plant = vec![("T0".into(), real(23_000.0))];
    let other = go(&s);
    assert!(max_abs(&same.deviation) < 1e-3);
    assert!(
        max_abs(&other.deviation) > 10.0,
        "{}",
        max_abs(&other.deviation)
    );
}

fn refused(s: &System) -> SystemError {
    run(s, &mut |_, _| true).expect_err("refused")
}

#[test]
fn bad_settings_are_refused_naming_the_variable() {
    let with = |g: Vec<(&str, Value)>| {
        let mut s = System::new(0.01, 1.0);
        s.guidance = g.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
        refused(&s).to_string()
    };
    let e = with(vec![("T", real(1.0))]);
    assert_eq!(e, "RocketGuidance: RocketGuidance has no variable 'T'");
    let e = with(vec![("beta", real(1.0))]);
    assert!(e.contains("'beta' is an output"), "{e}");
    let e = with(vec![("lineFeedback", Value::Text("maybe".into()))]);
    assert!(e.contains("expected one of off, on"), "{e}");
    let e = with(vec![("stateSource", Value::Integer(7))]);
    assert!(e.contains("stateSource"), "{e}");
    let e = with(vec![("T0", Value::Text("big".into()))]);
    assert!(e.contains("expected a number"), "{e}");
    let e = with(vec![("aeroTable", real(1.0))]);
    assert!(e.contains("expected a string"), "{e}");
    let e = with(vec![("aero.mach", real(1.0))]);
    assert!(e.contains("FMI 3.0 array"), "{e}");
    // Refused at the end of initialization, by the unit, naming it.
    let e = with(vec![("V0", real(-1.0))]);
    assert!(e.starts_with("RocketGuidance: ") && e.contains("V0"), "{e}");
    let mut s = System::new(0.01, 1.0);
    s.plant = vec![("servoDamping".into(), real(-1.0))];
    let e = refused(&s).to_string();
    assert!(
        e.starts_with("RocketPlant: ") && e.contains("servoDamping"),
        "{e}"
    );
    s.plant.clear();
    s.plant_inputs = vec![("thrustScale".into(), vec![1.0; 100])];
    let e = refused(&s).to_string();
    assert!(e.contains("a parameter of RocketPlant"), "{e}");
    s.plant_inputs = vec![("w_z".into(), vec![1.0; 99])];
    let e = refused(&s).to_string();
    assert!(e.contains("99 values for 100 steps"), "{e}");
    for (h, t) in [
        (0.0, 1.0),
        (f64::NAN, 1.0),
        (0.01, 0.001),
        (0.01, f64::INFINITY),
    ] {
        assert!(matches!(
            refused(&System::new(h, t)),
            SystemError::Setting(_)
        ));
    }
}

/// A failing step ends the trace at the point before it, with the reason.
#[test]
fn a_refused_step_keeps_the_points_before_it() {
    let mut s = System::new(0.01, 2.0);
    let mut v = vec![0.0; 200];
    v[150] = f64::NAN;
    s.guidance_inputs = vec![("w_x".into(), v)];
    match refused(&s) {
        SystemError::Step {
            unit, time, trace, ..
        } => {
            assert_eq!(unit, "RocketGuidance");
            assert_eq!(time, 1.5);
            assert_eq!(trace.t.len(), 151);
            assert_eq!(trace.command.len(), 151);
        }
        e => panic!("{e}"),
    }
}

#[test]
fn keep_going_is_asked_every_64_steps_and_stops_the_run() {
    let s = System::new(0.01, 2.0);
    let mut asked = Vec::new();
    let e = run(&s, &mut |k, n| {
        asked.push((k, n));
        k < 128
    })
    .expect_err("stopped");
    assert_eq!(asked, [(0, 200), (64, 200), (128, 200)]);
    match e {
        SystemError::Interrupted { time, trace } => {
            assert_eq!(time, 1.28);
            assert_eq!(trace.t.len(), 129);
        }
        e => panic!("{e}"),
    }
}

/// The units' warnings reach the trace: a rate limit the servo fed forward
/// cannot follow.
#[test]
fn the_units_warnings_are_kept() {
    let mut s = System::new(0.01, 5.0);
    s.guidance = vec![
        ("servoFrequency".into(), real(15.0)),
        ("servoRateLimit".into(), real(0.01)),
    ];
    let t = go(&s);
    assert!(
        t.warnings.iter().any(|w| w.starts_with("RocketGuidance: ")),
        "{:?}",
        t.warnings
    );
}

/// An Enumeration takes its item's name, its value, or a whole Real (a
/// number from Python or the CLI); anything else is refused naming it. An
/// empty table name is the unit's "none" (still air), not a file.
#[test]
fn enumerations_take_names_values_and_whole_numbers() {
    // A weaker motor: with the measured state the law follows the plant's
    // speed, with its own it does not.
    let fly = |v: Value| {
        let mut s = System::new(0.01, 2.0);
        s.guidance = vec![("stateSource".into(), v)];
        s.plant = vec![
            ("windTable".into(), Value::Text(String::new())),
            ("thrustScale".into(), real(0.9)),
        ];
        run(&s, &mut |_, _| true).map(|t| t.deviation)
    };
    let measured = fly(Value::Text("measured".into())).unwrap();
    let internal = fly(Value::Text("internal".into())).unwrap();
    assert_ne!(measured, internal);
    assert_eq!(fly(Value::Integer(2)).unwrap(), measured);
    assert_eq!(fly(Value::Real(2.0)).unwrap(), measured);
    assert_eq!(fly(Value::Real(1.0)).unwrap(), internal);
    for bad in [
        Value::Real(1.5),
        Value::Real(3e9),
        Value::Real(-3e9),
        Value::Real(f64::NAN),
    ] {
        let e = fly(bad.clone()).expect_err("refused").to_string();
        assert!(
            e.contains("stateSource") && e.contains("expected one of internal, measured"),
            "{bad:?}: {e}"
        );
    }
}
