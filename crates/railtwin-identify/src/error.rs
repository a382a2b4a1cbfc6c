//! Errors of identification. Bad input names the file and where in it (line, column, key);
//! [`IdentifyError::is_bad_input`] tells the CLI to exit with code 2.

use std::path::PathBuf;

use railtwin_model::ModelError;
use thiserror::Error;

/// Every error of this crate.
#[derive(Debug, Error)]
pub enum IdentifyError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A file's content is invalid. `location` is "line L, column C" or "line L, column
    /// 'name'" or a key; `message` says what is wrong and what is allowed.
    #[error("{path}: {location}: {message}")]
    BadInput {
        path: PathBuf,
        location: String,
        message: String,
    },
    /// The scenario of an experiment is invalid (the key and allowed range are in the source).
    #[error("{path}: {context}: {source}")]
    BadScenario {
        path: PathBuf,
        context: String,
        #[source]
        source: ModelError,
    },
    /// A forward run failed (coupling divergence, vehicle off the rail, non-finite values).
    #[error("forward run failed for experiment {experiment}: {source}")]
    Forward {
        experiment: usize,
        #[source]
        source: ModelError,
    },
    /// The FMU of a black-box model failed or lacks a variable.
    #[error("FMU: {0}")]
    Fmu(String),
    /// The optimiser failed.
    #[error("the fit failed: {0}")]
    Solver(String),
}

impl IdentifyError {
    /// Whether the error is the user's input (exit code 2) rather than a failure of a run.
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            IdentifyError::BadInput { .. } | IdentifyError::BadScenario { .. }
        )
    }

    /// A bad-input error.
    pub fn bad(
        path: impl Into<PathBuf>,
        location: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        IdentifyError::BadInput {
            path: path.into(),
            location: location.into(),
            message: message.into(),
        }
    }
}

/// "line L, column C" of a byte offset in `text` (1-based; the column counts characters).
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}
