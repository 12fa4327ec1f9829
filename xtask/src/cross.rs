//! The FMUs' platforms, and how each binary is built.
//!
//! * `linux64`: built for glibc 2.17 (the manylinux2014 baseline) by
//!   cargo-zigbuild with zig, both from `scripts/cross-tools.sh` under
//!   `.cross/`; the machine's Rust toolchain compiles, zig links against the
//!   2.17 symbol versions. Without them, the native build is packaged: it
//!   needs this machine's glibc or newer.
//! * `win64`: built for `x86_64-pc-windows-gnu` by Debian's `rustc-web` and
//!   `cargo-web` with the standard library compiled from `rust-web-src`
//!   (`-Zbuild-std`, hence `RUSTC_BOOTSTRAP=1`) and linked by mingw-w64: the
//!   rustup toolchain here has no Windows standard library and cannot fetch
//!   one. Without them, the FMUs carry no Windows binary.
//!
//! `ROCKET_CROSS` chooses: unset or `auto` builds what the tools allow and
//! says what it skipped; `off` packages the native linux64 binary only;
//! `required` fails when a platform cannot be built (the test command uses it).
//! The tools are looked for in `ROCKET_CROSS_TOOLS` (default `.cross/`) and
//! under `ROCKET_WIN64_PREFIX` (default `/usr`, Debian's layout).

use crate::error::TaskError;
use crate::workspace::{root, run};
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The FMI version of a package.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    /// FMI 2.0.
    Fmi2,
    /// FMI 3.0.
    Fmi3,
}

/// A platform folder of `binaries/`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    /// 64-bit ARM Linux: FMI 3.0 names a folder for it, FMI 2.0 none.
    Aarch64Linux,
}

impl Platform {
    /// The folder's name in an FMU of `version` (FMI 2.0, section 2.2.6;
    /// FMI 3.0, section 2.5.1.1), or `None` if that version names no folder
    /// for the platform.
    pub fn folder(self, version: Version) -> Option<&'static str> {
        Some(match (self, version) {
            (Platform::Linux64, Version::Fmi2) => "linux64",
            (Platform::Win64, Version::Fmi2) => "win64",
            (Platform::Linux64, Version::Fmi3) => "x86_64-linux",
            (Platform::Win64, Version::Fmi3) => "x86_64-windows",
            (Platform::Aarch64Linux, Version::Fmi3) => "aarch64-linux",
            (Platform::Aarch64Linux, Version::Fmi2) => return None,
        })
    }

    /// The file a cargo cdylib named `lib` is built as.
    pub fn built_file(self, lib: &str) -> String {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => format!("lib{lib}.so"),
            Platform::Win64 => format!("{lib}.dll"),
        }
    }

    /// The binary's name in the FMU: the model identifier.
    pub fn packaged_file(self, id: &str) -> String {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => format!("{id}.so"),
            Platform::Win64 => format!("{id}.dll"),
        }
    }
}

/// Where one platform's cdylibs are, and how they were built.
pub struct Binaries {
    pub platform: Platform,
    pub dir: PathBuf,
    pub how: String,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Policy {
    Auto,
    Off,
    Required,
}

/// `ROCKET_CROSS`'s value (`None`: unset) as a policy.
fn policy(value: Option<&str>) -> Result<Policy, TaskError> {
    match value {
        None | Some("") | Some("auto") => Ok(Policy::Auto),
        Some("off") => Ok(Policy::Off),
        Some("required") => Ok(Policy::Required),
        Some(other) => Err(TaskError::Policy(other.to_string())),
    }
}

fn tools() -> PathBuf {
    std::env::var_os("ROCKET_CROSS_TOOLS")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join(".cross"))
}

fn target_dir(name: &str) -> PathBuf {
    crate::workspace::target_dir().join(name)
}

/// The cargo arguments that select the libraries of `packages`.
fn libraries(packages: &[&str]) -> Vec<String> {
    let mut out = vec!["--lib".to_string()];
    for p in packages {
        out.extend(["--package".to_string(), p.to_string()]);
    }
    out
}

/// The cargo arguments that select the command line's binary.
const CLI: [&str; 4] = [
    "--bin",
    "rocket-guidance",
    "--package",
    "rocket-guidance-cli",
];

/// What is missing for the glibc 2.17 build, if anything.
fn zig_missing() -> Option<String> {
    let zigbuild = tools().join("bin/cargo-zigbuild");
    let python = tools().join("venv/bin/python");
    if !zigbuild.is_file() {
        return Some(format!("{} is missing", zigbuild.display()));
    }
    let zig = Command::new(&python)
        .args(["-m", "ziglang", "version"])
        .output();
    match zig {
        Ok(o) if o.status.success() => None,
        _ => Some(format!("zig is missing ({} -m ziglang)", python.display())),
    }
}

/// A Linux build for glibc 2.17 with cargo-zigbuild: `target` (a rustup
/// target) into `target/<dir>`.
fn linux_glibc217(
    platform: Platform,
    target: &str,
    dir: &str,
    select: &[String],
) -> Result<Binaries, TaskError> {
    let dir = target_dir(dir);
    let mut path = OsString::from(tools().join("venv/bin"));
    path.push(":");
    path.push(std::env::var_os("PATH").unwrap_or_default());
    let mut cmd = Command::new(tools().join("bin/cargo-zigbuild"));
    cmd.args(["zigbuild", "--release"])
        .args(select)
        .arg("--target")
        .arg(format!("{target}.2.17"))
        .arg("--target-dir")
        .arg(&dir)
        .env("PATH", path);
    run(cmd, &format!("cargo zigbuild ({target}, glibc 2.17)"))?;
    Ok(Binaries {
        platform,
        dir: dir.join(target).join("release"),
        how: format!("{target}, glibc 2.17 (cargo-zigbuild)"),
    })
}

/// The ARM target of the machine's toolchain, if rustup installed its
/// standard library (`rustup target add aarch64-unknown-linux-gnu`).
fn aarch64_missing() -> Option<String> {
    let sysroot = Command::new(std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into()))
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    let lib = sysroot.map(|s| s.join("lib/rustlib/aarch64-unknown-linux-gnu/lib"));
    match lib {
        Some(l) if l.is_dir() => None,
        _ => Some("the standard library of aarch64-unknown-linux-gnu is not installed (rustup target add aarch64-unknown-linux-gnu)".into()),
    }
}

/// Debian's toolchain for the Windows build.
struct DebianRust {
    cargo: PathBuf,
    rustc: PathBuf,
}

/// Debian's toolchain, if its packages are installed, and else why not.
fn win64_tools() -> (Option<DebianRust>, String) {
    let prefix = std::env::var_os("ROCKET_WIN64_PREFIX")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr"));
    let cargo = prefix.join("bin/cargo");
    let rustc = prefix.join("bin/rustc");
    let source = prefix.join("lib/rustlib/src/rust/library");
    let mingw = prefix.join("bin/x86_64-w64-mingw32-gcc");
    let missing: Vec<&str> = [
        (cargo.is_file(), "cargo-web"),
        (rustc.is_file(), "rustc-web"),
        (source.is_dir(), "rust-web-src"),
        (mingw.is_file(), "gcc-mingw-w64-x86-64"),
    ]
    .iter()
    .filter(|(there, _)| !there)
    .map(|(_, package)| *package)
    .collect();
    let why = format!(
        "Debian packages missing under {}: {}",
        prefix.display(),
        missing.join(" ")
    );
    (
        missing.is_empty().then_some(DebianRust { cargo, rustc }),
        why,
    )
}

/// win64 with Debian's rustc and the standard library built from source.
fn win64(debian: DebianRust, select: &[String]) -> Result<Binaries, TaskError> {
    const TARGET: &str = "x86_64-pc-windows-gnu";
    let dir = target_dir("cross-win64");
    let mut cmd = Command::new(&debian.cargo);
    // The environment of `cargo xtask` names rustup's cargo, toolchain and
    // wrappers: none of them may reach Debian's (CARGO_HOME and the
    // registry settings may).
    for (k, _) in std::env::vars_os() {
        let k = k.to_string_lossy();
        let rustup = k == "CARGO" || k.starts_with("RUSTUP") || k.starts_with("RUSTC");
        if rustup || k.starts_with("RUSTDOC") || k.starts_with("CARGO_BUILD_RUSTC") {
            cmd.env_remove(k.as_ref());
        }
    }
    cmd.args(["build", "--release", "-Zbuild-std=std,panic_unwind"])
        .args(select)
        .args(["--target", TARGET])
        .arg("--target-dir")
        .arg(&dir)
        .env("RUSTC", &debian.rustc)
        .env("RUSTC_BOOTSTRAP", "1")
        .env("CARGO_PROFILE_RELEASE_STRIP", "symbols");
    run(cmd, "cargo build (win64, Debian's rustc with -Zbuild-std)")?;
    Ok(Binaries {
        platform: Platform::Win64,
        dir: dir.join(TARGET).join("release"),
        how: format!("{TARGET} (Debian's rustc with mingw-w64)"),
    })
}

/// The binaries of every platform to package: linux64 always (the 2.17
/// build, or the native one in `native`), win64 when it can be built. What was
/// skipped is said on stderr.
pub fn build(packages: &[&str], native: &Path) -> Result<Vec<Binaries>, TaskError> {
    let policy = policy(std::env::var("ROCKET_CROSS").ok().as_deref())?;
    let skip = |platform: &str, why: String| -> Result<(), TaskError> {
        let fix = "scripts/cross-tools.sh installs the cross tools";
        match policy {
            Policy::Required => Err(TaskError::CrossRequired {
                platform: platform.to_string(),
                why,
                fix,
            }),
            _ => {
                eprintln!("xtask: {platform} skipped: {why}; {fix}");
                Ok(())
            }
        }
    };
    let native_linux = || Binaries {
        platform: Platform::Linux64,
        dir: native.to_path_buf(),
        how: "native (needs this machine's glibc or newer)".into(),
    };
    if policy == Policy::Off {
        eprintln!(
            "xtask: ROCKET_CROSS=off: the glibc 2.17 build, aarch64-linux and win64 skipped; linux64 is the native build"
        );
        return Ok(vec![native_linux()]);
    }
    let select = libraries(packages);
    let mut out = Vec::new();
    let zig = zig_missing();
    match &zig {
        None => out.push(linux_glibc217(
            Platform::Linux64,
            "x86_64-unknown-linux-gnu",
            "cross-linux64",
            &select,
        )?),
        Some(why) => {
            skip("the glibc 2.17 build of linux64", why.clone())?;
            out.push(native_linux());
        }
    }
    match zig.or_else(aarch64_missing) {
        None => out.push(linux_glibc217(
            Platform::Aarch64Linux,
            "aarch64-unknown-linux-gnu",
            "cross-aarch64",
            &select,
        )?),
        Some(why) => skip("aarch64-linux (FMI 3.0 only)", why)?,
    }
    match win64_tools() {
        (Some(debian), _) => out.push(win64(debian, &select)?),
        (None, why) => skip("win64", why)?,
    }
    Ok(out)
}

/// The platforms not built, each with why.
pub type Skipped = Vec<(Platform, String)>;

/// The command line for the release bundle: Linux x86_64 for glibc 2.17
/// and Windows x86_64, each if its tools are there; with, for each
/// platform that could not be built, why (the bundle's README names them).
pub fn build_cli() -> Result<(Vec<Binaries>, Skipped), TaskError> {
    let select: Vec<String> = CLI.iter().map(|s| s.to_string()).collect();
    let (mut built, mut missing) = (Vec::new(), Vec::new());
    match zig_missing() {
        None => built.push(linux_glibc217(
            Platform::Linux64,
            "x86_64-unknown-linux-gnu",
            "cross-linux64",
            &select,
        )?),
        Some(why) => missing.push((Platform::Linux64, why)),
    }
    match win64_tools() {
        (Some(debian), _) => built.push(win64(debian, &select)?),
        (None, why) => missing.push((Platform::Win64, why)),
    }
    Ok((built, missing))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fmi_names_of_each_platform() {
        assert_eq!(Platform::Linux64.folder(Version::Fmi2), Some("linux64"));
        assert_eq!(Platform::Win64.folder(Version::Fmi2), Some("win64"));
        assert_eq!(
            Platform::Linux64.folder(Version::Fmi3),
            Some("x86_64-linux")
        );
        assert_eq!(
            Platform::Win64.folder(Version::Fmi3),
            Some("x86_64-windows")
        );
        assert_eq!(Platform::Linux64.built_file("a_b"), "liba_b.so");
        assert_eq!(Platform::Win64.built_file("a_b"), "a_b.dll");
        assert_eq!(Platform::Linux64.packaged_file("Unit"), "Unit.so");
        assert_eq!(Platform::Win64.packaged_file("Unit"), "Unit.dll");
    }

    #[test]
    fn rocket_cross_values() {
        assert_eq!(policy(None).unwrap(), Policy::Auto);
        assert_eq!(policy(Some("")).unwrap(), Policy::Auto);
        assert_eq!(policy(Some("auto")).unwrap(), Policy::Auto);
        assert_eq!(policy(Some("off")).unwrap(), Policy::Off);
        assert_eq!(policy(Some("required")).unwrap(), Policy::Required);
        let e = policy(Some("yes")).unwrap_err().to_string();
        assert!(
            e.contains("'yes'") && e.contains("auto, off or required"),
            "{e}"
        );
    }
}
