//! Synthetic measurements: a scenario with known gammas, chosen sensors, Gaussian noise of a
//! given fraction of each signal's peak, a seed. Writes the CSV, a matching experiment file
//! (inline `[scenario]` without the failures, so the truth is not in the input) and the truth.

use std::io::Write;
use std::path::{Path, PathBuf};

use railtwin_model::rail::RailBeam;
use railtwin_model::Scenario;
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use serde::Serialize;

use crate::error::IdentifyError;
use crate::experiment::{
    Candidate, Experiment, ExperimentSet, Method, Place, Quantity, Search, Sensor,
};
use crate::forward::{ForwardModel, InProcessModel};

/// First fastener of the default instrumented stretch (on the paper's grid -39.8 + k 0.625), m.
pub const STRETCH_FROM_M: f64 = 40.2;
/// Last fastener of the default stretch: 50 m, 81 fasteners, m.
pub const STRETCH_TO_M: f64 = 90.2;

/// The default synthetic pass: the paper's vehicle and rail at 80 km/h, no failures, the
/// rail from -9.8 m (25 m behind the rear wheelset at the start) and the vehicle from
/// x_front = 30 m for 75 m (20.2 m of rail ahead at the end): the whole vehicle crosses
/// the stretch [`STRETCH_FROM_M`] .. [`STRETCH_TO_M`].
pub fn stretch_scenario() -> Scenario {
    let mut sc = Scenario::default();
    sc.track.x_start_m = -9.8;
    sc.track.failed_fasteners.clear();
    sc.run.x_front_start_m = 30.0;
    sc.run.distance_m = 75.0;
    sc
}

/// What to synthesise.
#[derive(Debug, Clone)]
pub struct SynthSpec {
    /// The scenario, with the true failed fasteners in `track.failed_fasteners`.
    pub scenario: Scenario,
    /// Sensors (their `noise_sigma` is ignored).
    pub sensors: Vec<Sensor>,
    /// Sampling rate, Hz.
    pub rate_hz: f64,
    /// Noise standard deviation as a fraction of each signal's peak |value|.
    pub noise_fraction: f64,
    pub seed: u64,
    /// Search range written to the experiment file, m.
    pub search_x_m: (f64, f64),
    /// Whether the experiment file declares each sensor's noise_sigma.
    pub declare_noise: bool,
}

/// The synthetic data.
#[derive(Debug, Clone)]
pub struct SynthData {
    pub times_s: Vec<f64>,
    /// Noise-free values per sensor.
    pub clean: Vec<Vec<f64>>,
    /// Measured (noisy) values per sensor.
    pub noisy: Vec<Vec<f64>>,
    /// Noise standard deviation per sensor, in the quantity's unit.
    pub sigma: Vec<f64>,
}

/// A column name for a sensor: `rail_displacement_40.000m`, `contact_force_w1`.
pub fn column_name(q: Quantity, place: Place) -> String {
    match place {
        Place::Rail { x_m } => format!("{}_{x_m:.3}m", q.name()),
        Place::Wheelset(w) => format!("{}_w{}", q.name(), w + 1),
    }
}

/// Sample times `k / rate` inside the run.
fn sample_times(sc: &Scenario, rate_hz: f64) -> Vec<f64> {
    let duration = sc.run.n_steps() as f64 * sc.run.dt_s;
    let n = (duration * rate_hz * (1.0 + 1e-12)).floor() as usize;
    (0..=n).map(|k| k as f64 / rate_hz).collect()
}

/// Simulates the spec and adds the noise.
pub fn synthesize(spec: &SynthSpec) -> Result<SynthData, IdentifyError> {
    let sc = &spec.scenario;
    sc.validate().map_err(|source| IdentifyError::BadScenario {
        path: PathBuf::from("<synth>"),
        context: "scenario".into(),
        source,
    })?;
    let rail = RailBeam::new(sc);
    let tol = 1e-6 * sc.track.fastener_spacing_m;
    let candidates: Vec<Candidate> = sc
        .track
        .failed_fasteners
        .iter()
        .map(|ff| {
            rail.fasteners
                .iter()
                .position(|f| (f.x_m - ff.x_m).abs() <= tol)
                .map(|index| Candidate { index, x_m: ff.x_m })
                .ok_or_else(|| {
                    IdentifyError::bad(
                        "<synth>",
                        "failed fastener",
                        format!("no fastener at {} m", ff.x_m),
                    )
                })
        })
        .collect::<Result<_, _>>()?;
    let gammas: Vec<f64> = sc.track.failed_fasteners.iter().map(|f| f.gamma).collect();
    let mut healthy = sc.clone();
    healthy.track.failed_fasteners.clear();
    healthy.output.rail_sensors_x_m.clear();
    let times_s = sample_times(sc, spec.rate_hz);
    let n = times_s.len();
    let set = ExperimentSet {
        path: PathBuf::from("<synth>"),
        experiments: vec![Experiment {
            scenario: healthy,
            sensors: spec.sensors.clone(),
            times_s: times_s.clone(),
            values: vec![vec![0.0; n]; spec.sensors.len()],
            file: PathBuf::from("<synth>"),
        }],
        search: Search {
            x_min_m: spec.search_x_m.0,
            x_max_m: spec.search_x_m.1,
            threshold: 0.2,
            method: Method::Sparse,
        },
        candidates,
    };
    let pred = InProcessModel::new(&set).predict(&gammas)?;
    let mut rng = StdRng::seed_from_u64(spec.seed);
    let mut clean = Vec::new();
    let mut noisy = Vec::new();
    let mut sigma = Vec::new();
    for s in 0..spec.sensors.len() {
        let c: Vec<f64> = pred.rows(s * n, n).iter().copied().collect();
        let peak = c.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let sd = spec.noise_fraction * peak;
        let noise = Normal::new(0.0, sd.max(0.0))
            .map_err(|e| IdentifyError::bad("<synth>", "noise", format!("noise {sd}: {e}")))?;
        noisy.push(c.iter().map(|v| v + noise.sample(&mut rng)).collect());
        clean.push(c);
        sigma.push(sd);
    }
    Ok(SynthData {
        times_s,
        clean,
        noisy,
        sigma,
    })
}

#[derive(Serialize)]
struct ExperimentOut<'a> {
    measurements: MeasOut<'a>,
    search: SearchOut,
    sensors: Vec<SensorOut>,
    scenario: &'a Scenario,
}

#[derive(Serialize)]
struct MeasOut<'a> {
    file: &'a str,
    time_column: &'a str,
}

#[derive(Serialize)]
struct SearchOut {
    x_min_m: f64,
    x_max_m: f64,
}

#[derive(Serialize)]
struct SensorOut {
    column: String,
    quantity: Quantity,
    #[serde(skip_serializing_if = "Option::is_none")]
    x_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    wheelset: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    noise_sigma: Option<f64>,
}

#[derive(Serialize)]
struct Truth<'a> {
    failed_fasteners: &'a [railtwin_model::FailedFastener],
    noise_fraction: f64,
    seed: u64,
    rate_hz: f64,
    sensors: Vec<TruthSensor<'a>>,
}

#[derive(Serialize)]
struct TruthSensor<'a> {
    column: &'a str,
    noise_sigma: f64,
}

/// Writes `text` to `path` through a temporary file in the same directory (no partial file).
pub fn write_atomic(path: &Path, text: &[u8]) -> Result<(), IdentifyError> {
    let io = |source| IdentifyError::Io {
        path: path.to_path_buf(),
        source,
    };
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(io)?;
    tmp.write_all(text).map_err(io)?;
    tmp.as_file().sync_all().map_err(io)?;
    tmp.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}

/// Writes `measurements.csv`, `experiment.toml` and `truth.json` into `dir`.
pub fn write(dir: &Path, spec: &SynthSpec, data: &SynthData) -> Result<(), IdentifyError> {
    std::fs::create_dir_all(dir).map_err(|source| IdentifyError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut csv = String::from("time_s");
    for s in &spec.sensors {
        csv.push(',');
        csv.push_str(&s.column);
    }
    csv.push('\n');
    for (k, t) in data.times_s.iter().enumerate() {
        csv.push_str(&format!("{t}"));
        for v in &data.noisy {
            csv.push_str(&format!(",{:e}", v[k]));
        }
        csv.push('\n');
    }
    let mut healthy = spec.scenario.clone();
    healthy.track.failed_fasteners.clear();
    let exp = ExperimentOut {
        measurements: MeasOut {
            file: "measurements.csv",
            time_column: "time_s",
        },
        search: SearchOut {
            x_min_m: spec.search_x_m.0,
            x_max_m: spec.search_x_m.1,
        },
        sensors: spec
            .sensors
            .iter()
            .zip(&data.sigma)
            .map(|(s, &sd)| SensorOut {
                column: s.column.clone(),
                quantity: s.quantity,
                x_m: match s.place {
                    Place::Rail { x_m } => Some(x_m),
                    Place::Wheelset(_) => None,
                },
                wheelset: match s.place {
                    Place::Wheelset(w) => Some(w + 1),
                    Place::Rail { .. } => None,
                },
                noise_sigma: spec.declare_noise.then_some(sd),
            })
            .collect(),
        scenario: &healthy,
    };
    let toml_text = toml::to_string(&exp)
        .map_err(|e| IdentifyError::Solver(format!("cannot write the experiment file: {e}")))?;
    let header = format!(
        "# Synthetic experiment written by `railtwin synth` (seed {}, noise {} of each signal's peak).\n# The failed fasteners are in truth.json, not here.\n",
        spec.seed, spec.noise_fraction
    );
    let truth = Truth {
        failed_fasteners: &spec.scenario.track.failed_fasteners,
        noise_fraction: spec.noise_fraction,
        seed: spec.seed,
        rate_hz: spec.rate_hz,
        sensors: spec
            .sensors
            .iter()
            .zip(&data.sigma)
            .map(|(s, &sd)| TruthSensor {
                column: &s.column,
                noise_sigma: sd,
            })
            .collect(),
    };
    let truth_text = serde_json::to_string_pretty(&truth)
        .map_err(|e| IdentifyError::Solver(format!("cannot write truth.json: {e}")))?;
    write_atomic(&dir.join("measurements.csv"), csv.as_bytes())?;
    write_atomic(
        &dir.join("experiment.toml"),
        (header + &toml_text).as_bytes(),
    )?;
    write_atomic(&dir.join("truth.json"), truth_text.as_bytes())?;
    Ok(())
}

/// Wayside sensors of `quantity` at every `every`-th fastener with `x_from <= x <= x_to`.
pub fn wayside_sensors(
    sc: &Scenario,
    quantity: Quantity,
    every: usize,
    x_from: f64,
    x_to: f64,
) -> Vec<Sensor> {
    let rail = RailBeam::new(sc);
    let tol = 1e-6 * sc.track.fastener_spacing_m;
    rail.fasteners
        .iter()
        .filter(|f| f.x_m >= x_from - tol && f.x_m <= x_to + tol)
        .step_by(every.max(1))
        .map(|f| {
            let place = Place::Rail { x_m: f.x_m };
            Sensor {
                column: column_name(quantity, place),
                quantity,
                place,
                noise_sigma: None,
            }
        })
        .collect()
}
