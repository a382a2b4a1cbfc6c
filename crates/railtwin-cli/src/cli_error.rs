//! Errors of the command line, with their exit codes (2 = bad input, 1 = failure of a run).
//!
//! Each variant's `Display` says only its own level (the file, the context); the cause is its
//! `source()`. `main` prints the whole chain on one line, joined by ": ", so no message is
//! printed twice (see [`CliError::chain`]).

use std::path::PathBuf;

use railtwin_model::ModelError;
use thiserror::Error;

/// Every error the CLI reports.
#[derive(Debug, Error)]
pub enum CliError {
    /// A file could not be read or written.
    #[error("{}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A file's content is invalid (parse error, with line and column where known).
    #[error("{}: {message}", path.display())]
    BadFile { path: PathBuf, message: String },
    /// A scenario value is outside its range, or the run cannot start.
    #[error("{context}")]
    Model {
        context: String,
        #[source]
        source: ModelError,
    },
    /// The simulation failed while running (coupling divergence, vehicle off the rail).
    #[error("the run failed")]
    RunFailed(#[source] ModelError),
    /// A bad option or combination of options on the command line (exit 2): `option` names
    /// it (`--out`), `message` says what is wrong and what is allowed.
    #[error("{option}: {message}")]
    Usage { option: String, message: String },
    /// Anything else.
    #[error("{0}")]
    Other(String),
}

impl CliError {
    /// The process exit code: 2 for bad input, 1 otherwise.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::BadFile { .. } | CliError::Model { .. } | CliError::Usage { .. } => 2,
            CliError::Io { .. } | CliError::RunFailed(_) | CliError::Other(_) => 1,
        }
    }

    /// The message and all its causes on one line, joined by ": ", each said once.
    pub fn chain(&self) -> String {
        let mut out = self.to_string();
        let mut src = std::error::Error::source(self);
        while let Some(s) = src {
            let msg = s.to_string();
            // A cause whose text is already said (some wrappers repeat their source) is skipped.
            if !out.contains(&msg) {
                out.push_str(": ");
                out.push_str(&msg);
            }
            src = s.source();
        }
        out
    }

    /// A usage error of `option`.
    pub fn usage(option: impl Into<String>, message: impl Into<String>) -> Self {
        CliError::Usage {
            option: option.into(),
            message: message.into(),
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
