//! The synthetic wayside case of the issue: rail displacement sensors at every 5th fastener
//! over a 50 m stretch (81 fasteners, 17 sensors), one pass at 80 km/h sampled at 1 kHz.

#![allow(dead_code)]

use std::path::Path;

use railtwin_identify::experiment::Sensor;
use railtwin_identify::synth::{self, SynthSpec};
use railtwin_identify::{ExperimentSet, Quantity};
use railtwin_model::{FailedFastener, Scenario};

pub const X_FROM_M: f64 = synth::STRETCH_FROM_M;
pub const X_TO_M: f64 = synth::STRETCH_TO_M;

/// The pass over the stretch with these `(x_m, gamma)` failures.
pub fn scenario(failed: &[(f64, f64)]) -> Scenario {
    let mut sc = synth::stretch_scenario();
    sc.track.failed_fasteners = failed
        .iter()
        .map(|&(x_m, gamma)| FailedFastener { x_m, gamma })
        .collect();
    sc
}

/// On board: contact force, wheelset acceleration and rail deflection under the wheel of
/// wheelsets 1 and 4.
pub fn on_board() -> Vec<Sensor> {
    synth::on_board_sensors(&[0, 3])
}

pub fn wayside(sc: &Scenario, every: usize) -> Vec<Sensor> {
    synth::wayside_sensors(sc, Quantity::RailDisplacement, every, X_FROM_M, X_TO_M)
}

/// Synthesises the case into `dir` and loads it back through the experiment file.
pub fn make(
    dir: &Path,
    sc: Scenario,
    sensors: Vec<Sensor>,
    noise: f64,
    seed: u64,
    rate_hz: f64,
) -> ExperimentSet {
    let spec = SynthSpec {
        scenario: sc,
        sensors,
        rate_hz,
        noise_fraction: noise,
        seed,
        search_x_m: (X_FROM_M, X_TO_M),
        declare_noise: false,
        declare_offset_sd: None,
        field: Default::default(),
    };
    let data = synth::synthesize(&spec).unwrap();
    synth::write(dir, &spec, &data).unwrap();
    ExperimentSet::load(&dir.join("experiment.toml")).unwrap()
}

/// Position of the fastener `k` of the stretch.
pub fn fastener_x(k: usize) -> f64 {
    X_FROM_M + k as f64 * 0.625
}

/// Synthesises a field-like case (data made differently from the fitting model) into `dir`
/// and loads it with `method = "field"` (the nominal paper model).
pub fn make_field(
    dir: &Path,
    sc: Scenario,
    sensors: Vec<Sensor>,
    noise: f64,
    seed: u64,
    field: synth::FieldEffects,
    search_x_m: (f64, f64),
) -> (ExperimentSet, synth::SynthData) {
    let spec = SynthSpec {
        scenario: sc,
        sensors,
        rate_hz: 1000.0,
        noise_fraction: noise,
        seed,
        search_x_m,
        declare_noise: false,
        declare_offset_sd: None,
        field,
    };
    let data = synth::synthesize(&spec).unwrap();
    synth::write(dir, &spec, &data).unwrap();
    let path = dir.join("experiment.toml");
    let mut set = ExperimentSet::load(&path).unwrap();
    set.search.method = railtwin_identify::Method::Field;
    (set, data)
}
