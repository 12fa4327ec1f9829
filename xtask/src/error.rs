//! The tasks' errors, typed: each names the file, the command or the
//! platform, and the reason.

use std::path::{Path, PathBuf};

/// Why a task stopped.
#[derive(Debug, thiserror::Error)]
pub enum TaskError {
    /// A file or folder that cannot be read, written or made.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The system's reason.
        source: std::io::Error,
    },
    /// A command that does not start.
    #[error("{what}: cannot start: {source}")]
    Start {
        /// The command.
        what: String,
        /// The system's reason.
        source: std::io::Error,
    },
    /// A command that failed.
    #[error("{what} failed ({status})")]
    Failed {
        /// The command.
        what: String,
        /// Its exit status.
        status: std::process::ExitStatus,
    },
    /// A built binary that does not load, or lacks the packager's exports.
    #[error("{}: {source}", path.display())]
    Library {
        /// The binary.
        path: PathBuf,
        /// The loader's reason.
        source: libloading::Error,
    },
    /// The example's unit does not load.
    #[error(transparent)]
    Load(#[from] fmi2_import::LoadError),
    /// An FMU archive that cannot be written or read.
    #[error("{}: {source}", path.display())]
    Zip {
        /// The archive.
        path: PathBuf,
        /// zip's reason.
        source: zip::result::ZipError,
    },
    /// An archive entry whose name leaves the folder it is unpacked to.
    #[error("{}: unsafe entry name {name}", path.display())]
    UnsafeEntry {
        /// The archive.
        path: PathBuf,
        /// The entry.
        name: String,
    },
    /// A modelDescription.xml that is not what the writer writes.
    #[error("{file}: {why}")]
    Description {
        /// The unit or file.
        file: String,
        /// What is wrong.
        why: String,
    },
    /// A call of the example's unit that failed.
    #[error("{call}: {why}")]
    Fmi {
        /// The call.
        call: String,
        /// The status and the unit's messages.
        why: String,
    },
    /// `ROCKET_CROSS` with a value it does not take.
    #[error("ROCKET_CROSS = '{0}': expected auto, off or required")]
    Policy(String),
    /// A platform that must be built (ROCKET_CROSS=required) and cannot.
    #[error("{platform}: {why} (ROCKET_CROSS=required; {fix})")]
    CrossRequired {
        /// The platform.
        platform: String,
        /// Why it cannot be built.
        why: String,
        /// What installs its tools.
        fix: &'static str,
    },
    /// The command line.
    #[error("usage: {0}")]
    Usage(&'static str),
}

impl TaskError {
    /// An I/O failure on `path`.
    pub fn io(path: impl AsRef<Path>) -> impl FnOnce(std::io::Error) -> TaskError {
        let path = path.as_ref().to_path_buf();
        move |source| TaskError::Io { path, source }
    }

    /// A zip failure on `path`.
    pub fn zip(path: impl AsRef<Path>) -> impl FnOnce(zip::result::ZipError) -> TaskError {
        let path = path.as_ref().to_path_buf();
        move |source| TaskError::Zip { path, source }
    }

    /// A description that is not what the writer writes.
    pub fn description(file: impl Into<String>, why: impl Into<String>) -> TaskError {
        TaskError::Description {
            file: file.into(),
            why: why.into(),
        }
    }
}
