//! The options of an identification: the method and its thresholds, the iteration limits,
//! the field method's settings, the progress callback and the parallel chunks of a
//! Jacobian. [`Options::from_set`] takes what an experiment file asks for; a caller changes
//! them before it calls [`crate::identify()`] or [`crate::identify_field`].

use std::sync::Arc;

use crate::experiment::{ExperimentSet, Method};
use crate::settings::FieldSettings;

/// A progress callback (messages for a progress display).
pub type Progress = Arc<dyn Fn(&str) + Send + Sync>;

/// Settings of the identification.
#[derive(Clone)]
pub struct Options {
    /// Detection threshold on gamma.
    pub threshold: f64,
    pub method: Method,
    /// Chi-square decrease a fastener must bring to join the active set.
    pub score_threshold: f64,
    /// Largest active set.
    pub max_active: usize,
    /// Iterations of one Levenberg-Marquardt fit.
    pub max_iterations: u64,
    /// Settings of [`Method::Field`].
    pub field: FieldSettings,
    pub progress: Option<Progress>,
    /// Parallel chunks of a field fit's Jacobian (each runs its own simulation with its
    /// share of the sensitivity columns); `None`: one per thread of the pool. A line fits
    /// its segments in parallel, each in one chunk (its results then do not depend on the
    /// number of threads).
    pub jacobian_chunks: Option<usize>,
}

impl Options {
    /// The options an experiment file asks for.
    pub fn from_set(set: &ExperimentSet) -> Self {
        Self {
            threshold: set.search.threshold,
            method: set.search.method,
            score_threshold: 25.0,
            max_active: 12,
            max_iterations: 30,
            field: set.search.field.clone(),
            progress: None,
            jacobian_chunks: None,
        }
    }
}
