//! `cargo xtask dist`: the release bundle, `target/dist/rocket-guidance-VERSION/`:
//! the FMUs of both versions (every platform the machine's cross tools
//! build, the others named in the bundle's README), the command line for
//! Linux x86_64 (glibc 2.17) and Windows x86_64, the Python wheel, the closed
//! loop as an SSP package, the licences, the changelog, a CycloneDX SBOM of
//! the Rust dependencies and `SHA256SUMS`. `scripts/check_dist.py` checks it.

use crate::cross::{self, Platform};
use crate::error::TaskError;
use crate::workspace::{root, run, target_dir};
use sha2::{Digest, Sha256};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The FMI platform folders each version names, for the README's list of
/// what was built and what was not.
const PLATFORMS: [(&str, &[&str]); 2] = [
    ("2.0", &["linux64", "win64"]),
    ("3.0", &["x86_64-linux", "x86_64-windows", "aarch64-linux"]),
];

fn copy(from: &Path, to: &Path) -> Result<(), TaskError> {
    if let Some(d) = to.parent() {
        std::fs::create_dir_all(d).map_err(TaskError::io(d))?;
    }
    std::fs::copy(from, to).map_err(TaskError::io(from))?;
    Ok(())
}

/// The `binaries/` folders of an FMU.
fn platforms_of(fmu: &Path) -> Result<Vec<String>, TaskError> {
    let file = std::fs::File::open(fmu).map_err(TaskError::io(fmu))?;
    let z = zip::ZipArchive::new(file).map_err(TaskError::zip(fmu))?;
    let mut out: Vec<String> = z
        .file_names()
        .filter_map(|n| n.strip_prefix("binaries/"))
        .filter_map(|n| n.split('/').next())
        .map(str::to_string)
        .collect();
    out.sort();
    out.dedup();
    Ok(out)
}

/// Runs `cmd` and gives its standard output.
fn output(mut cmd: Command, what: &str) -> Result<String, TaskError> {
    let o = cmd
        .current_dir(root())
        .output()
        .map_err(|source| TaskError::Start {
            what: what.to_string(),
            source,
        })?;
    if !o.status.success() {
        eprintln!("{}", String::from_utf8_lossy(&o.stderr));
        return Err(TaskError::Failed {
            what: what.to_string(),
            status: o.status,
        });
    }
    Ok(String::from_utf8_lossy(&o.stdout).into_owned())
}

/// The wheel, built by `python/build-wheel.sh` (maturin and zig from
/// `scripts/cross-tools.sh`), copied into `python/`.
fn wheel(out: &Path) -> Result<PathBuf, TaskError> {
    let mut cmd = Command::new("bash");
    cmd.arg("python/build-wheel.sh");
    let built = output(cmd, "python/build-wheel.sh")?;
    let built = PathBuf::from(built.trim());
    let to = out
        .join("python")
        .join(built.file_name().unwrap_or_default());
    copy(&built, &to)?;
    Ok(to)
}

/// `ssp/RocketLoop.ssp`: `rocket_guidance.write_ssp` with its defaults (the
/// measured state, the loop on, `beta_hold`, H = 10 ms), run from the wheel
/// in a venv of its own (`target/dist-venv`).
fn ssp(out: &Path, wheel: &Path) -> Result<PathBuf, TaskError> {
    let venv = target_dir().join("dist-venv");
    let python = venv.join("bin/python");
    if !python.is_file() {
        let mut cmd = Command::new("python3");
        cmd.args(["-m", "venv"]).arg(&venv);
        run(cmd, "python3 -m venv target/dist-venv")?;
    }
    let numpy = std::fs::read_to_string(root().join("fmu-test/requirements.txt"))
        .map_err(TaskError::io(root().join("fmu-test/requirements.txt")))?
        .lines()
        .find(|l| l.starts_with("numpy=="))
        .unwrap_or("numpy")
        .to_string();
    let mut cmd = Command::new(venv.join("bin/pip"));
    cmd.args(["install", "-q", "--force-reinstall", "--no-deps"])
        .arg(wheel);
    run(cmd, "pip install the wheel into target/dist-venv")?;
    let mut cmd = Command::new(venv.join("bin/pip"));
    cmd.args(["install", "-q", &numpy]);
    run(cmd, "pip install numpy into target/dist-venv")?;
    let to = out.join("ssp").join("RocketLoop.ssp");
    std::fs::create_dir_all(to.parent().unwrap()).map_err(TaskError::io(&to))?;
    let mut cmd = Command::new(&python);
    cmd.args([
        "-c",
        "import sys, rocket_guidance as rg; rg.write_ssp(sys.argv[1])",
    ])
    .arg(&to);
    run(cmd, "rocket_guidance.write_ssp")?;
    Ok(to)
}

/// The CycloneDX SBOMs (JSON) of the Rust dependencies of what the bundle
/// ships: the two FMUs' binaries and the command line, by cargo-cyclonedx.
fn sbom(out: &Path) -> Result<Vec<PathBuf>, TaskError> {
    let dir = out.join("sbom");
    std::fs::create_dir_all(&dir).map_err(TaskError::io(&dir))?;
    let mut written = Vec::new();
    for (package, manifest) in [
        ("rocket-guidance-fmu", "fmu/guidance/Cargo.toml"),
        ("rocket-plant-fmu", "fmu/plant/Cargo.toml"),
        ("rocket-guidance-cli", "Cargo.toml"),
    ] {
        // cargo-cyclonedx from scripts/cross-tools.sh (under .cross/), run
        // as the cargo subcommand it is.
        let tool = root().join(".cross/bin/cargo-cyclonedx");
        let mut cmd = Command::new(&tool);
        cmd.args([
            "cyclonedx",
            "--format",
            "json",
            "--spec-version",
            "1.5",
            "--override-filename",
            "sbom-dist",
            "--target",
            "all",
            "--no-build-deps",
            "--manifest-path",
        ])
        .arg(root().join(manifest));
        run(
            cmd,
            &format!(
                "{} for {package} (scripts/cross-tools.sh installs it)",
                tool.display()
            ),
        )?;
        // cargo-cyclonedx writes beside each Cargo.toml of the workspace.
        let made = root()
            .join(manifest)
            .parent()
            .unwrap()
            .join("sbom-dist.json");
        let to = dir.join(format!("{package}.cdx.json"));
        std::fs::rename(&made, &to).map_err(TaskError::io(&made))?;
        written.push(to);
    }
    // The other members' files of the same runs.
    for entry in walk(&root())? {
        if entry.file_name().is_some_and(|n| n == "sbom-dist.json") {
            std::fs::remove_file(&entry).map_err(TaskError::io(&entry))?;
        }
    }
    Ok(written)
}

/// Every file under `dir` (not following `target/`, `.git`, `.cross`).
fn walk(dir: &Path) -> Result<Vec<PathBuf>, TaskError> {
    let mut out = Vec::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for e in std::fs::read_dir(&d).map_err(TaskError::io(&d))?.flatten() {
            let p = e.path();
            let name = e.file_name();
            let skip = [
                "target",
                ".git",
                ".cross",
                ".venv",
                "node_modules",
                "__pycache__",
            ];
            if p.is_dir() {
                if !skip.iter().any(|s| name == *s) {
                    todo.push(p);
                }
            } else {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}

/// `SHA256SUMS` of every other file, in `sha256sum -c`'s format.
fn sums(out: &Path) -> Result<PathBuf, TaskError> {
    let mut text = String::new();
    for f in walk(out)? {
        let rel = f
            .strip_prefix(out)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if rel == "SHA256SUMS" {
            continue;
        }
        let bytes = std::fs::read(&f).map_err(TaskError::io(&f))?;
        let hash: String = Sha256::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        let _ = writeln!(text, "{hash}  {rel}");
    }
    let p = out.join("SHA256SUMS");
    std::fs::write(&p, text).map_err(TaskError::io(&p))?;
    Ok(p)
}

/// The bundle's README: what each file is, what was built for which
/// platform and what was not.
fn readme(
    version: &str,
    fmus: &[(String, Vec<String>)],
    cli: &[(String, String)],
    cli_missing: &[(Platform, String)],
    wheel: &str,
) -> String {
    let mut s = format!(
        "# rocket-guidance {version}\n\n\
         The command law of a canard rocket (A. Codoban's method) as FMI 2.0 and 3.0\n\
         Co-Simulation units, with the command line, the Python package and the closed loop\n\
         as an SSP package. MIT or Apache-2.0, at your choice (`LICENSE-MIT`,\n\
         `LICENSE-APACHE`); the FMUs carry both and the notices of what they link\n\
         (`documentation/licenses/`). What changed: `CHANGELOG.md`. Check the files with\n\
         `sha256sum -c SHA256SUMS`.\n\n\
         ## The FMUs\n\n\
         | file | platforms |\n|---|---|\n"
    );
    for (file, platforms) in fmus {
        let _ = writeln!(s, "| `{file}` | {} |", platforms.join(", "));
    }
    for (version, expected) in PLATFORMS {
        let built: Vec<&String> = fmus
            .iter()
            .filter(|(f, _)| f.contains(if version == "2.0" { "fmi2" } else { "fmi3" }))
            .flat_map(|(_, p)| p)
            .collect();
        let missing: Vec<&&str> = expected
            .iter()
            .filter(|e| !built.iter().any(|b| b == *e))
            .collect();
        if !missing.is_empty() {
            let names: Vec<String> = missing.iter().map(|m| format!("`{m}`")).collect();
            let _ = writeln!(
                s,
                "\nNot built on this machine for FMI {version}: {} (its cross tools were missing: \
                 `scripts/cross-tools.sh`).",
                names.join(", ")
            );
        }
    }
    s.push_str(
        "\nThe FMI 2.0 FMUs have no `darwin64` folder and the FMI 3.0 ones no `*-darwin`:\n\
         there is no macOS build.\n\n## The command line\n\n| file | platform |\n|---|---|\n",
    );
    for (file, how) in cli {
        let _ = writeln!(s, "| `{file}` | {how} |");
    }
    for (platform, why) in cli_missing {
        let _ = writeln!(s, "| (none) | {platform:?}: not built here: {why} |");
    }
    let _ = write!(
        s,
        "\n`rocket-guidance --help` lists the commands; `rocket-guidance fly --help` the closed\n\
         loop.\n\n## The Python package\n\n\
         `python/{wheel}`: CPython 3.9 and later, Linux x86_64 with glibc 2.17 or newer,\n\
         both versions' FMUs inside (`pip install python/{wheel}`).\n\n\
         ## The closed loop for FMI tools\n\n\
         `ssp/RocketLoop.ssp`: RocketGuidance flying RocketPlant (`beta_hold` to `beta`, the\n\
         plant's `x`, `V`, `deviation`, `gamma` to the guidance's measured inputs), SSP 1.0,\n\
         the units as copies that carry their start values (the measured state and the loop\n\
         on), for a fixed communication step of 10 ms (`rocket_guidance.write_ssp`'s defaults).\n\n\
         ## The bill of materials\n\n\
         `sbom/rocket-guidance-fmu.cdx.json`, `sbom/rocket-plant-fmu.cdx.json`,\n\
         `sbom/rocket-guidance-cli.cdx.json`: CycloneDX 1.5 (JSON), the Rust dependencies of\n\
         each, by cargo-cyclonedx.\n"
    );
    s
}

/// Builds the bundle; gives its folder.
pub fn dist() -> Result<PathBuf, TaskError> {
    let version = env!("CARGO_PKG_VERSION");
    let out = target_dir()
        .join("dist")
        .join(format!("rocket-guidance-{version}"));
    if out.exists() {
        std::fs::remove_dir_all(&out).map_err(TaskError::io(&out))?;
    }
    std::fs::create_dir_all(&out).map_err(TaskError::io(&out))?;
    let mut fmus = Vec::new();
    for fmu in crate::package::fmu(None)? {
        let name = fmu.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with("NullUnit") {
            continue;
        }
        let folder = if fmu.parent().is_some_and(|p| p.ends_with("fmi3")) {
            "fmi3"
        } else {
            "fmi2"
        };
        let rel = format!("fmus/{folder}/{name}");
        copy(&fmu, &out.join(&rel))?;
        fmus.push((rel, platforms_of(&fmu)?));
    }
    let (built, cli_missing) = cross::build_cli()?;
    let mut cli = Vec::new();
    for b in built {
        let (file, folder) = match b.platform {
            Platform::Win64 => ("rocket-guidance.exe", "x86_64-windows"),
            _ => ("rocket-guidance", "x86_64-linux"),
        };
        let rel = format!("cli/{folder}/{file}");
        copy(&b.dir.join(file), &out.join(&rel))?;
        cli.push((rel, b.how));
    }
    let wheel = wheel(&out)?;
    ssp(&out, &wheel)?;
    for f in ["LICENSE-MIT", "LICENSE-APACHE", "CHANGELOG.md"] {
        copy(&root().join(f), &out.join(f))?;
    }
    sbom(&out)?;
    let wheel_name = wheel.file_name().unwrap().to_string_lossy().into_owned();
    let text = readme(version, &fmus, &cli, &cli_missing, &wheel_name);
    std::fs::write(out.join("README.md"), text).map_err(TaskError::io(&out))?;
    sums(&out)?;
    Ok(out)
}
