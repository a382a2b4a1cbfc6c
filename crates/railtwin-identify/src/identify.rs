//! The identification: gamma of every candidate fastener from the measurements, with its
//! standard deviation, the detections, and statistics, by the method the options name:
//! [`Method::Sparse`] and [`Method::Full`] ([`crate::sparse`]) for clean data,
//! [`Method::Field`] ([`crate::field`]) for field data.
//!
//! The result types ([`crate::result`]) and the options ([`crate::options`]) are
//! re-exported here under their former paths.

use crate::error::IdentifyError;
use crate::experiment::{ExperimentSet, Method};
use crate::field::identify_field;
use crate::forward::ForwardModel;
pub use crate::options::{Options, Progress};
pub use crate::result::{Detection, FastenerEstimate, Identification, IdentifyResult, SensorFit};
use crate::sparse::{identify_full, identify_sparse};

/// Identifies the gamma of every candidate of `set` with `model` by `opts.method`. The field
/// method runs the in-process model itself, or a model that runs any scenario (an FMU with
/// the railtwin parameters) as a black box.
pub fn identify<M: ForwardModel + ?Sized>(
    set: &ExperimentSet,
    model: &M,
    opts: &Options,
) -> Result<Identification, IdentifyError> {
    match opts.method {
        Method::Field if model.is_in_process() => {
            identify_field(set, opts, &opts.field, None).map(|(id, _)| id)
        }
        Method::Field => {
            let Some(runner) = model.scenario_runner() else {
                return Err(IdentifyError::Solver(
                    "method = \"field\" needs a model that runs any scenario (the in-process model, or an FMU with the railtwin parameters): this one runs the experiment's gammas only; use method = \"sparse\"".into(),
                ));
            };
            identify_field(set, opts, &opts.field, Some(runner)).map(|(id, _)| id)
        }
        Method::Sparse => identify_sparse(set, model, opts),
        Method::Full => identify_full(set, model, opts),
    }
}
