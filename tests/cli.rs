//! The command line as a user runs it.

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rocket-guidance"))
}

/// Runs the command and asserts that it succeeded (stderr in the message).
fn run_ok(cmd: &mut Command) -> std::process::Output {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rg-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn rows(csv: &str) -> Vec<Vec<f64>> {
    csv.lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect()
}

#[test]
fn simulate_writes_the_documented_csv() {
    let out = run_ok(bin().args(["simulate", "--t-final", "1", "--dt", "0.002"]));
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        text.lines().next().unwrap(),
        "t,x,h,V,mach,alpha,beta,q,thrust,mass,rho,a,iterations,gamma,kappa,downrange"
    );
    let r = rows(&text);
    assert_eq!(r.len(), 501);
    assert_eq!(r[0][0], 0.0);
    assert_eq!(r[500][0], 1.0);
    assert_eq!(r[0][3], 900.0);
    // Every number reads back to the f64 the library computed: the CSV round-trips.
    let (aero, mass) = rocket_guidance::model::example_tables();
    let mut p = rocket_guidance::model::Parameters::paper_example(23_000.0);
    p.solver.dt = 0.002;
    let model = std::sync::Arc::new(p.build(&aero, &mass).unwrap());
    let lib = rocket_guidance::guidance::Guidance::new(model, p.solver)
        .unwrap()
        .run(1.0);
    for (row, s) in r.iter().zip(&lib.samples) {
        assert_eq!(
            [row[0], row[5], row[6], row[3], row[13], row[14], row[15]],
            [s.t, s.alpha, s.beta, s.v, s.gamma, s.kappa, s.downrange]
        );
        // On the line: γ = θ, κ = 0, downrange = x cos θ.
        assert_eq!((row[13], row[14]), (15f64.to_radians(), 0.0));
    }
}

#[test]
fn every_flag_is_accepted() {
    let d = tmp("flags");
    let f = d.join("run.csv");
    run_ok(
        bin()
            .args([
                "simulate",
                "--theta-deg",
                "20",
                "--h0",
                "2000",
                "--x0",
                "10",
                "--v0",
                "850",
                "--q0",
                "0.001",
            ])
            .args([
                "--eps0", "0", "--thrust", "40000", "--t-burn", "2.5", "--t-tail", "0.3", "--m0",
                "600",
            ])
            .args([
                "--mf",
                "420",
                "--area",
                "1",
                "--ref-length",
                "0.7",
                "--t-final",
                "4",
                "--dt",
                "0.001",
            ])
            .args([
                "--atmosphere",
                "isa76",
                "--aero",
                "data/aero.csv",
                "--mass",
                "data/mass.csv",
            ])
            .arg("--out")
            .arg(&f),
    );
    let r = rows(&std::fs::read_to_string(&f).unwrap());
    assert_eq!(r.len(), 4001);
    assert!((r[0][2] - (2000.0 + 10.0 * 20f64.to_radians().sin())).abs() < 1e-9);
    // Thrust: full to 2.2 s, zero from 2.5 s.
    assert_eq!(r[2200][8], 40_000.0);
    assert!(r[2500][8].abs() < 1e-9 && r[3000][8] == 0.0);
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn step_halving_reports_what_it_reached() {
    let out = run_ok(bin().args([
        "simulate",
        "--t-final",
        "2",
        "--dt",
        "0.004",
        "--tol",
        "1e-3",
    ]));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("step halving converged at dt = "), "{err}");
}

#[test]
fn a_bad_table_is_exit_code_2_naming_file_line_and_column() {
    let d = tmp("bad");
    let f = d.join("bad aero.csv");
    std::fs::write(&f, "mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq\n0.5,0.03,1,0,1,0.1,0.1,0.3,-5\n1.0,0.04,1,0,1,0.1,zero,0.3,-5\n").unwrap();
    let out = bin().args(["simulate", "--aero"]).arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad aero.csv, line 3, column 'Cma'"), "{err}");
    let out = bin().args(["simulate", "--mf", "700"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("m_f"));
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn a_solver_failure_is_exit_code_1_with_the_points_so_far() {
    let d = tmp("fail");
    let f = d.join("fail.csv");
    let out = bin()
        .args([
            "simulate", "--v0", "280", "--h0", "12000", "--dt", "0.002", "--out",
        ])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("validity range") && err.contains("at t = 19."),
        "{err}"
    );
    let r = rows(&std::fs::read_to_string(&f).unwrap());
    assert!(r.last().unwrap()[0] > 19.0 && r.last().unwrap()[0] < 19.3);
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn naive_method_refuses_zero_clb() {
    let out = bin()
        .args([
            "simulate",
            "--method",
            "naive",
            "--clb-scale",
            "0",
            "--t-final",
            "1",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("divides by C_L^β"));
}

#[test]
fn example_writes_csvs_figures_and_a_summary() {
    let d = tmp("example");
    let out = run_ok(bin().args(["example", "--dt", "0.004", "--out"]).arg(&d));
    let summary = String::from_utf8_lossy(&out.stdout);
    assert!(
        summary.contains("23000") && summary.contains("100000"),
        "{summary}"
    );
    for f in ["T23000.csv", "T50000.csv", "T100000.csv"] {
        assert_eq!(
            rows(&std::fs::read_to_string(d.join(f)).unwrap()).len(),
            6251
        );
    }
    for stem in ["fig6_x", "fig7_V", "fig8_mach", "fig9_alpha", "fig10_beta"] {
        let png = std::fs::read(d.join(format!("{stem}.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let svg = std::fs::read_to_string(d.join(format!("{stem}.svg"))).unwrap();
        assert!(svg.contains("<svg") && svg.contains("T0 = 50000 N"));
    }
    // The curved example: the same thrusts on data/path.csv.
    assert!(summary.contains("curved path"), "{summary}");
    for f in ["T23000.csv", "T50000.csv", "T100000.csv"] {
        let r = rows(&std::fs::read_to_string(d.join("curved").join(f)).unwrap());
        assert_eq!(r.len(), 6251);
        assert_eq!(r[0][13], 25f64.to_radians());
        assert!((r[6250][13] - 15f64.to_radians()).abs() < 1e-15);
    }
    for stem in ["path_alpha", "path_beta", "path_gamma", "path_plane"] {
        let png = std::fs::read(d.join("curved").join(format!("{stem}.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn help_lists_the_flags() {
    let out = bin().args(["simulate", "--help"]).output().unwrap();
    let help = String::from_utf8_lossy(&out.stdout);
    for flag in [
        "--theta-deg",
        "--h0",
        "--x0",
        "--v0",
        "--q0",
        "--eps0",
        "--thrust",
        "--t-burn",
        "--t-tail",
        "--m0",
        "--mf",
        "--area",
        "--ref-length",
        "--t-final",
        "--dt",
        "--tol",
        "--aero",
        "--mass",
        "--atmosphere",
        "--out",
    ] {
        assert!(help.contains(flag), "{flag} missing from --help");
    }
}

#[test]
fn sweep_writes_samples_cases_summary_and_plots() {
    let d = tmp("sweep");
    let spec = d.join("spec.toml");
    // A wide thrust scatter and low speeds, so that some cases are infeasible.
    std::fs::write(&spec, "seed = 3\n[nominal]\nV0 = 300.0\nh0 = 11000.0\n[quantities.T0]\ndist = \"uniform\"\nlow = 0.0\nhigh = 40000.0\n[quantities.cmbFactor]\ndist = \"normal\"\nsigma = 0.1\n").unwrap();
    let out = run_ok(
        bin()
            .args(["sweep", "--samples", "24", "--threads", "2", "--spec"])
            .arg(&spec)
            .arg("--out")
            .arg(d.join("o")),
    );
    let summary = String::from_utf8_lossy(&out.stdout);
    assert!(
        summary.contains("| 99.9 |") && summary.contains("cmbFactor"),
        "{summary}"
    );
    let cases = std::fs::read_to_string(d.join("o/cases.csv")).unwrap();
    assert_eq!(cases.lines().count(), 25);
    assert!(
        cases
            .lines()
            .next()
            .unwrap()
            .ends_with("max_alpha,max_beta,max_beta_rate,final_V,valid,reason")
    );
    let infeasible = cases
        .lines()
        .skip(1)
        .filter(|l| l.contains(",0,\""))
        .count();
    assert!(infeasible > 0 && infeasible < 24, "{infeasible} infeasible");
    assert!(
        cases.contains("validity range"),
        "failures carry their reason"
    );
    assert_eq!(
        std::fs::read_to_string(d.join("o/samples.csv"))
            .unwrap()
            .lines()
            .count(),
        25
    );
    for f in [
        "summary.md",
        "max_beta_hist.png",
        "beta_envelope.png",
        "max_beta_vs_driver.png",
    ] {
        assert!(d.join("o").join(f).exists(), "{f}");
    }
    // The same seed gives the same sample set.
    let again = bin()
        .args(["sweep", "--samples", "24", "--spec"])
        .arg(&spec)
        .arg("--out")
        .arg(d.join("p"))
        .output()
        .unwrap();
    assert!(again.status.success());
    assert_eq!(
        std::fs::read(d.join("o/samples.csv")).unwrap(),
        std::fs::read(d.join("p/samples.csv")).unwrap()
    );
    std::fs::remove_dir_all(d).unwrap();
}

/// Every numeric flag takes a negative value the usual way (`--flag -0.5`,
/// not only `--flag=-0.5`): the run either goes (a descending line, a launch
/// below sea level, a negative factor) or refuses the value by the
/// parameter's name and flag, never with a parse error.
#[test]
fn every_numeric_flag_takes_a_negative_value() {
    let d = tmp("negative");
    let out_csv = d.join("out.csv");
    for p in &rocket_guidance::params::REAL {
        let flag = format!("--{}", p.flag);
        let out = bin()
            .args(["simulate", "--t-final", "0.01", &flag, "-0.5", "--out"])
            .arg(&out_csv)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("unexpected argument"), "{flag}: {err}");
        let bounded = !matches!(p.range, rocket_guidance::params::Range::Finite)
            && p.flag_unit == rocket_guidance::params::FlagUnit::Si;
        match out.status.code() {
            Some(0) | Some(1) => assert!(!bounded, "{flag} -0.5 accepted: {err}"),
            Some(2) => {
                assert!(bounded, "{flag} -0.5 refused: {err}");
                assert!(
                    err.contains(&format!("parameter {} = -0.5", p.name)) && err.contains(&flag),
                    "{flag}: {err}"
                );
            }
            c => panic!("{flag}: exit {c:?}: {err}"),
        }
    }
    // A descending line, the example.
    let out = run_ok(bin().args(["simulate", "--t-final", "0.5", "--theta-deg", "-30"]));
    let r = rows(&String::from_utf8(out.stdout).unwrap());
    assert!(
        r.last().unwrap()[2] < 1000.0,
        "h falls on a descending line"
    );
    let dir = d.to_str().unwrap();
    for (args, what) in [
        (&["simulate", "--t-final", "-1"][..], "--t-final -1"),
        (
            &["simulate", "--t-final", "1", "--tol", "-1"][..],
            "--tol -1",
        ),
        (
            &["example", "--dt", "-1", "--out", dir][..],
            "parameter dt = -1",
        ),
    ] {
        let out = bin().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(what), "{args:?}: {err}");
    }
}

/// `--path`: a constant-angle path is the line to the bit; the example path
/// flies; bad tables are refused naming the file, the line and the column.
#[test]
fn simulate_on_a_path() {
    let d = tmp("path");
    let line = run_ok(bin().args(["simulate", "--t-final", "2", "--theta-deg", "15"])).stdout;
    let flat = d.join("flat.csv");
    let theta = 15f64.to_radians();
    std::fs::write(
        &flat,
        format!("s,theta\n0,{theta:?}\n1000,{theta:?}\n2000,{theta:?}\n5000,{theta:?}\n"),
    )
    .unwrap();
    let on_flat = run_ok(
        bin()
            .args(["simulate", "--t-final", "2", "--path"])
            .arg(&flat),
    )
    .stdout;
    assert_eq!(
        line, on_flat,
        "a constant-angle path must be the line to the bit"
    );
    let curved =
        run_ok(bin().args(["simulate", "--t-final", "2", "--path", "data/path.csv"])).stdout;
    let r = rows(&String::from_utf8(curved).unwrap());
    assert!(r.iter().any(|row| row[14] < -1e-5), "the path curves");
    for (text, want) in [
        ("s,theta\n0,0.2\n100,0.2\n200,0.3\n", "has 3 data rows"),
        (
            "s,theta\n0,0.2\n100,0.2\n100,0.3\n300,0.3\n",
            "line 4, column 's'",
        ),
        (
            "s,theta\n0,0.2\n100,1.6\n200,0.3\n300,0.3\n",
            "line 3, column 'theta'",
        ),
        (
            "s,theta\n10,0.2\n100,0.2\n200,0.3\n300,0.3\n",
            "line 2, column 's'",
        ),
        (
            "s,angle\n0,0.2\n100,0.2\n200,0.3\n300,0.3\n",
            "line 1, column 'theta'",
        ),
        (
            "# a comment\ns,theta\n0,0.2\n100,x\n200,0.3\n300,0.3\n",
            "line 4, column 'theta'",
        ),
    ] {
        let f = d.join("bad.csv");
        std::fs::write(&f, text).unwrap();
        let out = bin()
            .args(["simulate", "--t-final", "1", "--path"])
            .arg(&f)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{text}: {err}");
        assert!(
            err.contains("bad.csv") && err.contains(want),
            "{text}: {err}"
        );
    }
    // A pitch-up too tight to fly: the solver stops with the time and reason.
    let tight = d.join("tight.csv");
    std::fs::write(
        &tight,
        "s,theta\n0,0.35\n250,0.4\n500,0.6\n750,0.9\n1000,1.0\n",
    )
    .unwrap();
    let out = bin()
        .args(["simulate", "--t-final", "3", "--path"])
        .arg(&tight)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("at t = ") && err.contains("leaves the validity range"),
        "{err}"
    );
    std::fs::remove_dir_all(d).unwrap();
}
