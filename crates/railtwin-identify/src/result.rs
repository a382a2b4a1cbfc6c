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
    /// Field method: robust residual scale / noise from the data (about 1 when the model
    /// explains the data; larger reveals a model error at this sensor).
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
}
