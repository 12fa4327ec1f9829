//! The workspace's folders and the commands the tasks run in it.

use crate::error::TaskError;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace's root folder.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask/ is in the workspace")
        .to_path_buf()
}

/// The cargo target folder: `CARGO_TARGET_DIR`, else `target/` in the workspace.
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

/// Runs `cmd` in the workspace root; `what` names it in the error.
pub fn run(cmd: Command, what: &str) -> Result<(), TaskError> {
    run_in(cmd, &root(), what)
}

/// Runs `cmd` in `dir`; `what` names it in the error.
pub fn run_in(mut cmd: Command, dir: &std::path::Path, what: &str) -> Result<(), TaskError> {
    let st = cmd
        .current_dir(dir)
        .status()
        .map_err(|source| TaskError::Start {
            what: what.to_string(),
            source,
        })?;
    if st.success() {
        Ok(())
    } else {
        Err(TaskError::Failed {
            what: what.to_string(),
            status: st,
        })
    }
}

/// Runs cargo (the one running this task) with `args`.
pub fn cargo(args: &[&str]) -> Result<(), TaskError> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.args(args);
    run(cmd, &format!("cargo {}", args.join(" ")))
}
