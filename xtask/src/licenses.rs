//! The licence texts and third-party notices an FMU carries in
//! `documentation/licenses/`: the project's two licences, and for each
//! crate the unit's binary links (its normal dependencies on the target,
//! proc macros excluded: they run at build time and are not linked) its
//! name, version, licence expression, repository and the licence files it
//! ships, read from cargo's registry sources.

use crate::error::TaskError;
use crate::workspace::root;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::Command;

/// The files of `documentation/licenses/` for the unit of cargo package
/// `package`: (name, contents).
pub fn files(package: &str) -> Result<Vec<(String, Vec<u8>)>, TaskError> {
    let mut out = Vec::new();
    for name in ["LICENSE-MIT", "LICENSE-APACHE"] {
        let p = root().join(name);
        out.push((
            name.to_string(),
            std::fs::read(&p).map_err(TaskError::io(&p))?,
        ));
    }
    out.push((
        "THIRD-PARTY-NOTICES.txt".to_string(),
        notices(package)?.into_bytes(),
    ));
    Ok(out)
}

/// One linked crate from the registry.
struct Crate {
    name: String,
    version: String,
    license: String,
    repository: String,
}

/// The crates `package` links on any of its platforms (`--target all`:
/// `libc` is `cpufeatures`' on ARM Linux), outside the workspace.
fn linked(package: &str) -> Result<Vec<Crate>, TaskError> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let what = format!("cargo tree -p {package}");
    let out = Command::new(&cargo)
        .current_dir(root())
        .args([
            "tree",
            "-p",
            package,
            "-e",
            "normal,no-proc-macro",
            "--target",
            "all",
            "--prefix",
            "none",
            "--format",
            "{p}|{l}|{r}",
        ])
        .output()
        .map_err(|source| TaskError::Start {
            what: what.clone(),
            source,
        })?;
    if !out.status.success() {
        return Err(TaskError::Failed {
            what,
            status: out.status,
        });
    }
    let mut crates: Vec<Crate> = Vec::new();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let mut cells = line.split('|');
        let (Some(p), Some(license), Some(repo)) = (cells.next(), cells.next(), cells.next())
        else {
            continue;
        };
        // The workspace's own crates carry a path: the project's licence.
        if p.contains(" (/") || p.contains(" (\\") {
            continue;
        }
        let Some((name, version)) = p.split_once(" v") else {
            continue;
        };
        let version = version.split_whitespace().next().unwrap_or(version);
        if crates
            .iter()
            .any(|c| c.name == name && c.version == version)
        {
            continue;
        }
        crates.push(Crate {
            name: name.to_string(),
            version: version.to_string(),
            license: license.to_string(),
            repository: repo.trim_end_matches(" (*)").trim().to_string(),
        });
    }
    crates.sort_by(|a, b| (&a.name, &a.version).cmp(&(&b.name, &b.version)));
    Ok(crates)
}

/// Where cargo unpacked a registry crate's sources.
fn source_dir(name: &str, version: &str) -> Option<PathBuf> {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))?;
    let registry = home.join("registry").join("src");
    std::fs::read_dir(registry)
        .ok()?
        .flatten()
        .map(|index| index.path().join(format!("{name}-{version}")))
        .find(|d| d.is_dir())
}

/// The notices file: the linked crates, each with its licence files.
pub fn notices(package: &str) -> Result<String, TaskError> {
    let crates = linked(package)?;
    let title = format!("Third-party software in the {package} binary");
    let mut text = format!(
        "{title}\n{}\n\n\
         The binary is the project's code (MIT OR Apache-2.0: LICENSE-MIT,\n\
         LICENSE-APACHE beside this file) and links the Rust standard library\n\
         (MIT OR Apache-2.0, https://github.com/rust-lang/rust) and these {}\n\
         crates, each under its own licence, reproduced below as the crate\n\
         ships it. The Windows binaries also link the mingw-w64 runtime and\n\
         libgcc's unwinder (GCC Runtime Library Exception), as Rust's\n\
         x86_64-pc-windows-gnu target does.\n\n",
        "=".repeat(title.len()),
        crates.len()
    );
    for c in &crates {
        let _ = writeln!(
            text,
            "  {} {}  ({})  {}",
            c.name, c.version, c.license, c.repository
        );
    }
    for c in &crates {
        let _ = write!(
            text,
            "\n\n{0}\n{1} {2}: {3}\n{0}\n",
            "=".repeat(72),
            c.name,
            c.version,
            c.license
        );
        let files = source_dir(&c.name, &c.version)
            .map(|d| licence_files(&d))
            .unwrap_or_default();
        if files.is_empty() {
            let _ = writeln!(
                text,
                "\n(The crate's package ships no licence file; its licence is {}.)",
                c.license
            );
        }
        for (file, body) in files {
            let _ = write!(text, "\n--- {file} ---\n\n{}\n", body.trim_end());
        }
    }
    Ok(text)
}

/// The licence and notice files at the top of a crate's sources.
fn licence_files(dir: &std::path::Path) -> Vec<(String, String)> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<(String, String)> = entries
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let upper = name.to_uppercase();
            let wanted = [
                "LICENSE",
                "LICENCE",
                "COPYING",
                "NOTICE",
                "UNLICENSE",
                "COPYRIGHT",
            ]
            .iter()
            .any(|p| upper.starts_with(p));
            (wanted && e.path().is_file())
                .then(|| std::fs::read_to_string(e.path()).ok().map(|t| (name, t)))
                .flatten()
        })
        .collect();
    files.sort();
    files
}
