//! # railtwin-identify
//!
//! Finds failed rail fasteners from measured responses of a passing train: the invalidation
//! factor gamma (0 = healthy, 1 = no support) of every fastener in a stretch of track, with
//! its standard deviation, fitted to wayside signals (rail displacement and acceleration at
//! fixed positions) and on-board signals (contact force, wheelset acceleration, rail
//! deflection under a wheel) of one or several passes.
//!
//! - [`experiment`]: the experiment file (TOML) and its measurements (CSV);
//! - [`forward`]: the [`ForwardModel`] trait (gamma -> predicted measurements, optionally
//!   with the Jacobian) and the in-process model with exact sensitivities;
//! - [`fmu_model`]: an FMI 2.0 co-simulation FMU (via `railtwin-host`) as a black box;
//! - [`solver`]: the least-squares problem and a projected Levenberg-Marquardt solver for
//!   argmin (gamma stays in [0, 1]);
//! - [`settings`], [`options`], [`result`]: the field method's settings, the options of an
//!   identification, and what it gives (shared by every method);
//! - [`identify`]: the identification by the method the options name;
//! - [`sparse`]: locate-then-fit using the sparsity of failures (and the full fit),
//!   covariance, the result;
//! - [`field`]: field data: supports both ways against an estimated healthy population, a
//!   test at a stated false-alarm rate, nuisances ([`nuisance`]) fitted jointly, the mesh's
//!   error corrected, masks, robust weights and sensor flags, in stages;
//! - [`line`]: whole lines: a long on-board record in overlapping segments of constant
//!   cost, the pass's nuisances shared, the fastener map stitched;
//! - [`monitor`]: a line over time: two maps compared fastener by fastener, deterioration
//!   tested at a false-alarm rate per km, the work list;
//! - [`synth`]: synthetic measurements from a scenario with known gammas.

pub mod error;
pub mod experiment;
pub mod field;
pub mod fmu_model;
pub mod forward;
pub mod identify;
pub mod line;
pub mod line_follow;
pub mod line_fuse;
pub mod line_store;
pub mod monitor;
pub mod nuisance;
pub mod options;
pub mod result;
pub mod settings;
pub mod solver;
pub mod sparse;
pub mod synth;

pub use error::IdentifyError;
pub use experiment::{ExperimentSet, Method, Quantity};
pub use field::identify_field;
pub use fmu_model::FmuModel;
pub use forward::{ForwardModel, InProcessModel};
pub use identify::identify;
pub use nuisance::NuisanceSwitches;
pub use options::Options;
pub use result::{
    Detection, FastenerEstimate, FieldReport, Identification, IdentifyResult, NuisanceEstimate,
    SensorFit,
};
pub use settings::{FieldSettings, ProfileBasis};
