//! Errors of the command line, with their exit codes (2 = bad input, 1 = failure of a run).

use std::path::PathBuf;

use railtwin_model::ModelError;
use thiserror::Error;

/// Every error the CLI reports.
#[derive(Debug, Error)]
pub enum CliError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A file's content is invalid (parse error, with line and column where known).
    #[error("{path}: {message}")]
    BadFile { path: PathBuf, message: String },
    /// A scenario value is outside its range, or the run cannot start.
    #[error("{context}: {source}")]
    Model {
        context: String,
        #[source]
        source: ModelError,
    },
    /// The simulation failed while running (coupling divergence, vehicle off the rail).
    #[error("the run failed: {0}")]
    RunFailed(#[source] ModelError),
    /// Anything else.
    #[error("{0}")]
    Other(String),
}

impl CliError {
    /// The process exit code: 2 for bad input, 1 otherwise.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::BadFile { .. } | CliError::Model { .. } => 2,
            CliError::Io { .. } | CliError::RunFailed(_) | CliError::Other(_) => 1,
        }
    }

    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        CliError::Io {
            path: path.into(),
            source,
        }
    }
}
