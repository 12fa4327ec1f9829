//! `rocket-guidance fly` as a user runs it: the trace is the two units'
//! closed loop of `rocket_system` (the library the Python package calls),
//! to the bit; the exit codes name what failed.

use rocket_system::{System, Value, run};
use std::process::Command;

fn fly(args: &[&str]) -> (std::process::Output, String) {
    let dir = std::env::temp_dir().join(format!("rg-fly-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join(format!("{}.csv", args.len()));
    let o = Command::new(env!("CARGO_BIN_EXE_rocket-guidance"))
        .arg("fly")
        .args(args)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let csv = std::fs::read_to_string(&out).unwrap_or_default();
    (o, csv)
}

fn column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let i = header.iter().position(|h| *h == name).unwrap();
    lines
        .map(|l| l.split(',').nth(i).unwrap().parse().unwrap_or(f64::NAN))
        .collect()
}

#[test]
fn fly_writes_the_two_units_closed_loop_to_the_bit() {
    let (o, csv) = fly(&[
        "--plant",
        "servoFrequency=15",
        "--plant",
        "gammaError0=0.003",
        "--guidance",
        "T0=40000",
        "--gust",
        "10,2,1",
        "--t-final",
        "5",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("max |deviation|"), "{text}");

    let mut s = System::new(0.01, 5.0);
    s.guidance = vec![
        ("stateSource".into(), Value::Text("measured".into())),
        ("lineFeedback".into(), Value::Text("on".into())),
        ("T0".into(), Value::Real(40_000.0)),
    ];
    s.plant = vec![
        ("servoFrequency".into(), Value::Real(15.0)),
        ("gammaError0".into(), Value::Real(0.003)),
    ];
    let gust = (0..500)
        .map(|k| {
            let t = k as f64 * 0.01;
            if (2.0..=3.0).contains(&t) {
                5.0 * (1.0 - (2.0 * std::f64::consts::PI * (t - 2.0)).cos())
            } else {
                0.0
            }
        })
        .collect();
    s.plant_inputs = vec![("w_z".into(), gust)];
    let trace = run(&s, &mut |_, _| true).unwrap();
    assert_eq!(column(&csv, "deviation"), trace.deviation);
    assert_eq!(column(&csv, "beta_actual"), trace.beta_actual);
    assert_eq!(column(&csv, "t"), trace.t);
    let command = column(&csv, "command");
    assert_eq!(command[..500], trace.command[..500]);
    assert!(command[500].is_nan());
}

#[test]
fn fly_exit_codes_name_the_variable_or_the_failed_step() {
    let (o, _) = fly(&["--plant", "foo=1"]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("RocketPlant has no variable 'foo'"), "{e}");
    let (o, _) = fly(&["--gust", "1,2"]);
    assert_eq!(o.status.code(), Some(2));
    // Launched 17 deg off the line: the loop cannot bring it back within
    // the incidence range; the points before the failed step are written.
    let (o, csv) = fly(&["--plant", "gammaError0=0.3", "--t-final", "5"]);
    assert_eq!(o.status.code(), Some(1));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("RocketGuidance at t = 0.08 s"), "{e}");
    assert_eq!(column(&csv, "t").len(), 9);
}

#[test]
fn fly_lists_every_settable_variable_of_both_units() {
    let o = Command::new(env!("CARGO_BIN_EXE_rocket-guidance"))
        .args(["fly", "--variables"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    for line in [
        "RocketPlant\tthrustScale\tparameter\t1\t1.0\t",
        "RocketPlant\tw_z\tinput\tm/s\t0.0\t",
        "RocketGuidance\tcanardLimit\tparameter\trad\t0.0\t",
        "RocketGuidance\tlineFeedback\tparameter\t\t1\t",
    ] {
        assert!(text.contains(line), "{line}");
    }
    assert!(!text.contains("\tbeta_hold\t"), "an output is not settable");
}

/// A relative table file is the current directory's (the units' defaults
/// stay the bundled tables): the same flight as with its absolute path.
#[test]
fn a_relative_table_file_is_taken_from_the_current_directory() {
    let root = env!("CARGO_MANIFEST_DIR");
    let run = |wind: &str, out: &str| {
        let out = std::env::temp_dir().join(format!("rg-fly-{}-{out}.csv", std::process::id()));
        let o = Command::new(env!("CARGO_BIN_EXE_rocket-guidance"))
            .current_dir(root)
            .args(["fly", "--t-final", "3", "--plant"])
            .arg(format!("windTable={wind}"))
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read_to_string(out).unwrap()
    };
    let relative = run("data/wind.csv", "relative");
    assert_eq!(relative, run(&format!("{root}/data/wind.csv"), "absolute"));
    // The wind flown: not the still air's flight.
    let (o, still) = fly(&["--t-final", "3"]);
    assert!(o.status.success());
    assert_ne!(column(&relative, "alpha"), column(&still, "alpha"));
}
