//! What an identification gives: every fastener's estimate, the detections, each sensor's
//! fit, the statistics of the run ([`IdentifyResult`], written as result.json), with the
//! signals behind it ([`Identification`]), and what the field method adds
//! ([`FieldReport`]: the nuisances, the healthy spread, the test, the flags). Every method
//! (sparse, full, field, line) fills these types; none of them depends on a method.

use nalgebra::DVector;
use serde::{Deserialize, Serialize};

use crate::experiment::Method;

/// One fastener's estimate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FastenerEstimate {
    /// Index of the fastener in the rail's fastener list (0 = the first fastener at or after
    /// `track.x_start_m`).
    pub index: usize,
    /// Position, m.
    pub x_m: f64,
    /// Invalidation factor, in [0, 1].
    pub gamma: f64,
    /// Standard deviation of gamma.
    pub gamma_std: f64,
    /// Field method: the support (stiffness and damping relative to the file's nominal,
    /// `stiffness factor x (1 - gamma)`), and its standard deviation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_std: Option<f64>,
    /// Field method: the test statistic against the healthy population (detected above
    /// the result's `threshold`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z: Option<f64>,
    /// Field method: the probability that the fastener has failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub p_fail: Option<f64>,
    /// Field method: what the data alone say of gamma (the estimate without the healthy
    /// population's prior, and its standard deviation; the estimate itself for a fastener
    /// taken as failed): what the test reads, and what passes over one line combine.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma_data: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma_data_std: Option<f64>,
}

/// A fastener whose gamma exceeds the threshold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    pub x_m: f64,
    pub gamma: f64,
    pub gamma_std: f64,
}

/// The fit of one sensor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensorFit {
    /// Experiment index (0 = the first pass).
    pub experiment: usize,
    pub column: String,
    pub quantity: String,
    /// Noise standard deviation used, in the quantity's unit.
    pub noise_sigma: f64,
    /// "file" or "residual".
    pub noise_sigma_source: String,
    /// RMS of the residual (fitted - measured), in the quantity's unit.
    pub residual_rms: f64,
    /// Field method: the noise standard deviation estimated from the data alone (second
    /// differences), independent of the fit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise_sigma_data: Option<f64>,
    /// Field method: robust residual scale / noise from the data, dimensionless (larger
    /// than 1 reveals a model error at this sensor; about 1 is not enough to say the model
    /// explains it: the fit may have absorbed the misfit into the nuisances, see
    /// `structured`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub misfit_ratio: Option<f64>,
    /// Field method: integrated autocorrelation time of the residual, in samples (1 for
    /// white noise); the covariance counts the samples as this many times fewer.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub correlation_time: Option<f64>,
    /// Field method: samples not fitted (missing values and samples outside the run).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub masked: Option<usize>,
    /// Field method: samples down-weighted as outliers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub downweighted: Option<usize>,
    /// Field method: false if the sensor was flagged (dead, reversed) and left out.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub used: Option<bool>,
    /// Field method: lag-1 autocorrelation of the residual (fitted less measured, the mesh
    /// correction taken off, spikes clipped at the Huber threshold), dimensionless: about 0
    /// (within a few `1/sqrt(N)`) for white noise, near 1 for a smooth residual the model
    /// left, whatever its size.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual_autocorrelation: Option<f64>,
    /// Field method: the limit on `residual_autocorrelation` (0.5, or five white-noise
    /// standard deviations `5/sqrt(N)` on a short record).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual_autocorrelation_limit: Option<f64>,
    /// Field method: whether the residual is structured (`residual_autocorrelation` above
    /// its limit): the model has not explained this sensor even if its `misfit_ratio` is
    /// about 1 (the fit may have absorbed the misfit into nuisances).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structured: Option<bool>,
}

/// The result (written as result.json).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IdentifyResult {
    pub fasteners: Vec<FastenerEstimate>,
    pub detections: Vec<Detection>,
    /// RMS of the residuals divided by their noise sigma (about 1 for a good fit).
    pub residual_rms: f64,
    /// Forward simulations run (each pass of each experiment counts one).
    pub forward_runs: u64,
    /// Levenberg-Marquardt iterations (all fits).
    pub iterations: u64,
    /// Wall-clock time, s.
    pub wall_s: f64,
    pub method: Method,
    pub threshold: f64,
    /// Sensitivity columns carried by the forward runs (0 for a black-box model).
    pub sensitivity_columns: u64,
    /// Locate rounds (sparse method).
    pub rounds: u32,
    /// Number of measured values.
    pub n_values: usize,
    pub sensors: Vec<SensorFit>,
    /// Field method: the nuisance estimates, the healthy spread, the test, the flags.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<FieldReport>,
}

/// The result and the signals behind it.
#[derive(Debug, Clone)]
pub struct Identification {
    pub result: IdentifyResult,
    /// Measured values (layout of [`crate::ExperimentSet::measured`]).
    pub measured: DVector<f64>,
    /// Fitted prediction at the final gamma, same layout.
    pub fitted: DVector<f64>,
}

/// One nuisance parameter's estimate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NuisanceEstimate {
    /// e.g. `speed_kmh`, `clock_offset_s`, `carbody_mass_kg`, `gain[rail_displacement_40.2m]`.
    pub name: String,
    /// Pass (experiment index), if per pass or per sensor.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub experiment: Option<usize>,
    pub value: f64,
    /// Standard deviation, same unit.
    pub std: f64,
    /// The stated (nominal) value it started from.
    pub nominal: f64,
    pub unit: String,
}

/// What the field method adds to the result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct FieldReport {
    pub nuisances: Vec<NuisanceEstimate>,
    /// Estimated spread of healthy fasteners' support (standard deviation of `g`).
    pub healthy_scatter: f64,
    /// The stated false-alarm rate and the test threshold on `z` it gives.
    pub false_alarm_rate: f64,
    pub z_threshold: f64,
    /// Fit / test / spread rounds run.
    pub rounds: u32,
    /// Sensors left out, with the reason.
    pub flagged_sensors: Vec<String>,
    /// Pairs of parameters the data do not separate (correlation above 0.9).
    pub degeneracies: Vec<String>,
    /// What was fitted partially (masked samples, overlap, down-weighted spikes).
    pub warnings: Vec<String>,
    /// Largest correction of a fastener's `g` for the rail mesh's error (the mesh-error
    /// check), if run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh_correction_max: Option<f64>,
    /// Whether the model explains the data, and if not why (the reasons are in `warnings`
    /// too).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub adequacy: Option<Adequacy>,
}

/// Whether the fitting model explains the data. The test's false-alarm rate and power
/// assume it does: when `model_explains_data` is false, the detections (and the absence of
/// detections) are less reliable than the stated rate says.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Adequacy {
    /// True if none of the checks below fired.
    pub model_explains_data: bool,
    /// Each check that fired, naming what and by how much.
    pub reasons: Vec<String>,
    /// Nuisances at, or within 1 % of their range of, a bound.
    pub nuisances_at_bounds: Vec<BoundHit>,
    /// Nuisances with a prior further than 4 prior standard deviations from their start.
    pub nuisances_far_from_start: Vec<PriorShift>,
    /// The healthy spread of support (standard deviation of `g`, dimensionless) the fit
    /// starts from; `healthy_scatter` above twice it is reported.
    pub healthy_scatter_start: f64,
    /// The mesh-error correction's relative change in each round (largest change / largest
    /// value, dimensionless; the first is 1: from none). Empty without the mesh check. They
    /// must fall round after round, the last below 0.05.
    pub mesh_correction_changes: Vec<f64>,
    /// Per pass: its worst sensors.
    pub passes: Vec<PassAdequacy>,
    /// The model-form discrepancy terms fitted (per pass and quantity; empty when switched
    /// off). A significant one means the model's physics do not explain the data.
    #[serde(default)]
    pub discrepancy: Vec<DiscrepancyFit>,
    /// Whether the detections hold at the stated false-alarm rate: every check passed, or
    /// the only ones that fired are significant discrepancy terms (the term carries the
    /// model error, the residual left is noise, no nuisance is at a bound or far from its
    /// prior, the spread is a healthy track's).
    #[serde(default)]
    pub detections_reliable: bool,
    /// What to try when the detections are not reliable: the model options that represent
    /// the commonest physics the fitted model lacks (empty when they are reliable).
    #[serde(default)]
    pub suggestions: Vec<String>,
}

/// A model-form discrepancy term ([`Adequacy::discrepancy`]) as fitted: one quantity's
/// sensors of one pass share it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiscrepancyFit {
    /// The pass (0-based).
    pub experiment: usize,
    /// The quantity, e.g. `rail_displacement`.
    pub quantity: String,
    /// Its unit.
    pub unit: String,
    /// Sensors that share the term.
    pub sensors: usize,
    /// Coefficients of the term.
    pub coefficients: usize,
    /// Largest absolute value of the term over the fitted samples, in `unit`.
    pub peak: f64,
    /// Its RMS over the fitted samples, in `unit`.
    pub rms: f64,
    /// The signal's range (median over the sensors of maximum less minimum), in `unit`.
    pub signal_range: f64,
    /// `peak / signal_range`, dimensionless.
    pub peak_fraction: f64,
    /// Mean of `(coefficient / its standard deviation)^2` (about 1 for a term of noise).
    pub significance: f64,
    /// Whether `significance` is above 4: the data carry a model error of this shape.
    pub significant: bool,
}

/// A nuisance stopped by a bound of its range (in the fit's parameter: a factor on the
/// stated value, dimensionless; the clock offset in s; a gain basis coefficient).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoundHit {
    /// The parameter, e.g. `fastener stiffness factor`, `speed factor [0]`.
    pub name: String,
    pub value: f64,
    /// The bound it is at.
    pub bound: f64,
}

/// A nuisance that moved far from its start, in prior standard deviations (same unit as
/// [`BoundHit`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PriorShift {
    pub name: String,
    pub start: f64,
    pub value: f64,
    /// The prior's standard deviation.
    pub prior_sd: f64,
    /// `|value - start| / prior_sd`.
    pub sigmas: f64,
}

/// The model's adequacy on one pass: its used sensors' largest misfit ratio (robust
/// residual scale / the data's own noise, dimensionless; 1 for noise) and largest lag-1
/// autocorrelation of the residual (0 for white noise), and the sensors it does not explain
/// (misfit ratio above `sqrt(2)` or a structured residual).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PassAdequacy {
    /// Experiment index (0 = the first pass).
    pub experiment: usize,
    pub misfit_ratio_max: f64,
    pub misfit_ratio_max_sensor: Option<String>,
    pub residual_autocorrelation_max: f64,
    pub residual_autocorrelation_max_sensor: Option<String>,
    pub unexplained_sensors: Vec<String>,
}
