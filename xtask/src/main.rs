//! The workspace's tasks, run as `cargo xtask <task>`:
//!
//! * `fmu [--out DIR]`: builds the units' cdylibs (RocketGuidance, RocketPlant, NullUnit) in release mode,
//!   regenerates `modelDescription/<Unit>.xml`, and writes `target/fmu/<Unit>.fmu`
//!   (`modelDescription.xml`, `binaries/linux64/<Unit>.so` for glibc 2.17 and
//!   `binaries/win64/<Unit>.dll`, see [`cross`]; `resources/`, `documentation/index.html`).
//! * `model-description`: only regenerates `modelDescription/`.
//! * `dist`: the release bundle `target/dist/rocket-guidance-VERSION/` ([`dist`]).
//! * `docs`: regenerates `docs/variables.md` (the units' variables, [`docs`])
//!   and `docs/names.md` (every name of each thing, [`names`]).
//! * `bench`: `fmu`, the release CLI, the unit of the commit before
//!   `beta_hold` (in `target/bench-base`, the step's cost reference), then
//!   the benchmark figures (`benches/figures.rs`, `benches/step.rs`).
//! * `example`: `fmu`, then the paper's example through the packaged FMU (a
//!   native importer: dlopen of the unpacked binary), written to
//!   `results/fmu/T*.csv`, and compared with the CLI's `results/T*.csv`.

mod cross;
mod dist;
mod docs;
mod error;
mod licenses;
mod names;
mod package;
mod workspace;

use workspace::cargo;

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let wrote = |ps: Vec<PathBuf>| ps.iter().for_each(|p| println!("wrote {}", p.display()));
    let r = match args.first().map(String::as_str) {
        Some("fmu") => match &args[1..] {
            [] => package::fmu(None).map(wrote),
            [flag, dir] if flag == "--out" => package::fmu(Some(dir.into())).map(wrote),
            _ => Err(error::TaskError::Usage("cargo xtask fmu [--out DIR]")),
        },
        Some("model-description") => package::write_model_description().map(wrote),
        Some("docs") => docs::write()
            .and_then(|mut v| {
                v.push(names::write()?);
                Ok(v)
            })
            .map(wrote),
        Some("dist") => dist::dist().map(|p| println!("wrote {}", p.display())),
        Some("example") => package::fmu(None).and_then(|ps| package::example(&ps[0])),
        Some("bench") => package::fmu(None)
            .and_then(|_| cargo(&["build", "--release", "--bin", "rocket-guidance"]))
            .and_then(|_| package::bench_base())
            .and_then(|_| {
                ["figures", "step"].iter().try_for_each(|bench| {
                    cargo(&[
                        "bench",
                        "--package",
                        "rocket-guidance-cli",
                        "--bench",
                        bench,
                    ])
                })
            }),
        _ => Err(error::TaskError::Usage(
            "cargo xtask fmu [--out DIR] | model-description | docs | dist | example | bench",
        )),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
