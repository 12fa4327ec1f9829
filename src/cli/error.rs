//! The command line's errors, typed: each says which file or stage failed
//! and why; `main` maps them to the exit code and prints them.

use rocket_guidance::{GuidanceError, InvalidParameter};
use std::path::PathBuf;

/// What stops a command after its arguments were read.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A folder that cannot be made.
    #[error("cannot create {}: {source}", path.display())]
    Create {
        /// The folder or file.
        path: PathBuf,
        /// The system's reason.
        source: std::io::Error,
    },
    /// A file that cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's reason.
        source: std::io::Error,
    },
    /// A figure that cannot be drawn (plotters' message).
    #[error("{}: {message}", path.display())]
    Figure {
        /// The figure's file.
        path: PathBuf,
        /// What plotters said.
        message: String,
    },
    /// The worker threads.
    #[error("thread pool: {0}")]
    ThreadPool(#[from] rayon::ThreadPoolBuildError),
    /// The solver or the model.
    #[error(transparent)]
    Guidance(#[from] GuidanceError),
    /// A parameter out of its range.
    #[error(transparent)]
    Parameter(#[from] InvalidParameter),
    /// The linearisation found no oscillating mode.
    #[error("the Jacobian at T0 = {thrust} N, t = {t} s has no eigenvalues")]
    NoEigenvalues {
        /// The thrust, N.
        thrust: f64,
        /// The time, s.
        t: f64,
    },
}

impl CliError {
    /// A failure to create `path`.
    pub fn create(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> CliError {
        let path = path.into();
        move |source| CliError::Create { path, source }
    }

    /// A failure to write `path`.
    pub fn write(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> CliError {
        let path = path.into();
        move |source| CliError::Write { path, source }
    }

    /// A figure's failure.
    pub fn figure(path: impl Into<PathBuf>) -> impl FnOnce(String) -> CliError {
        let path = path.into();
        move |message| CliError::Figure { path, message }
    }
}
