//! The workspace's tasks, run as `cargo xtask <task>`:
//!
//! * `fmu [--out DIR]`: builds the units' cdylibs (RocketGuidance, RocketPlant, NullUnit) in release mode,
//!   regenerates `modelDescription/<Unit>.xml`, and writes `target/fmu/<Unit>.fmu`
//!   (`modelDescription.xml`, `binaries/linux64/<Unit>.so` for glibc 2.17 and
//!   `binaries/win64/<Unit>.dll`, see [`cross`]; `resources/`, `documentation/index.html`).
//! * `model-description`: only regenerates `modelDescription/`.
//! * `docs`: regenerates `docs/variables.md` (the units' variables, [`docs`]).
//! * `bench`: `fmu`, the release CLI, then the benchmark figures
//!   (`benches/figures.rs`).
//! * `example`: `fmu`, then the paper's example through the packaged FMU (a
//!   native importer: dlopen of the unpacked binary), written to
//!   `results/fmu/T*.csv`, and compared with the CLI's `results/T*.csv`.

mod cross;
mod docs;
mod package;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask/ is in the workspace")
        .to_path_buf()
}

/// Runs `cmd` in the workspace root; `what` names it in the error.
fn run(mut cmd: Command, what: &str) -> Result<(), String> {
    let st = cmd
        .current_dir(root())
        .status()
        .map_err(|e| format!("{what}: cannot start: {e}"))?;
    if st.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({st})"))
    }
}

fn cargo(args: &[&str]) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.args(args);
    run(cmd, &format!("cargo {}", args.join(" ")))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let wrote = |ps: Vec<PathBuf>| ps.iter().for_each(|p| println!("wrote {}", p.display()));
    let r = match args.first().map(String::as_str) {
        Some("fmu") => match &args[1..] {
            [] => package::fmu(None).map(wrote),
            [flag, dir] if flag == "--out" => package::fmu(Some(dir.into())).map(wrote),
            _ => Err("usage: cargo xtask fmu [--out DIR]".into()),
        },
        Some("model-description") => package::write_model_description().map(wrote),
        Some("docs") => docs::write().map(wrote),
        Some("example") => package::fmu(None).and_then(|ps| package::example(&ps[0])),
        Some("bench") => package::fmu(None)
            .and_then(|_| cargo(&["build", "--release", "--bin", "rocket-guidance"]))
            .and_then(|_| {
                cargo(&[
                    "bench",
                    "--package",
                    "rocket-guidance-cli",
                    "--bench",
                    "figures",
                ])
            }),
        _ => Err(
            "usage: cargo xtask fmu [--out DIR] | model-description | docs | example | bench"
                .into(),
        ),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
