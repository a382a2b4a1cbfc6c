//! Synthetic measurements: a scenario with known gammas, chosen sensors, Gaussian noise of a
//! given fraction of each signal's peak, a seed. Writes the CSV, a matching experiment file
//! (inline `[scenario]` without the failures, so the truth is not in the input) and the truth.

use std::io::Write;
use std::path::{Path, PathBuf};

use railtwin_model::rail::RailBeam;
use railtwin_model::scenario::RailBeamTheory;
use railtwin_model::Scenario;
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use serde::Serialize;

use crate::error::IdentifyError;
use crate::experiment::{Method, Place, Quantity, Sensor};
use crate::forward::{contributions, sample_run, Columns};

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

/// A pass over a line whose search range is the `length_m` of fasteners from
/// [`STRETCH_FROM_M`]: the rail and the vehicle's start as in [`stretch_scenario`], the run
/// long enough for the rear wheelset to pass 10 m beyond the range's end, and the rail 20 m
/// beyond the front wheelset's end.
pub fn line_scenario(length_m: f64) -> Scenario {
    let mut sc = stretch_scenario();
    let ls = sc.track.fastener_spacing_m;
    let n = (length_m / ls).round().max(1.0);
    sc.run.distance_m = n * ls + 35.0;
    sc.track.x_end_m = sc.run.x_front_start_m + sc.run.distance_m + 20.0 + 0.2;
    sc
}

/// The search range of [`line_scenario`]: its first and last fastener, m.
pub fn line_search_m(length_m: f64) -> (f64, f64) {
    let ls = Scenario::default().track.fastener_spacing_m;
    let n = (length_m / ls).round().max(1.0);
    (STRETCH_FROM_M, STRETCH_FROM_M + (n - 1.0) * ls)
}

/// The five failures `(x_m, gamma)` of the line benchmark on a line of `length_m`: on
/// fasteners at 13, 37, 55 and 81 % of the line with gamma 1, 0.5, 0.8 and 0.7, and one
/// more with gamma 0.6 next to the third (two adjacent failures).
pub fn line_failures(length_m: f64) -> Vec<(f64, f64)> {
    let ls = Scenario::default().track.fastener_spacing_m;
    let (x0, _) = line_search_m(length_m);
    let at = |frac: f64| x0 + (frac * length_m / ls).round() * ls;
    vec![
        (at(0.13), 1.0),
        (at(0.37), 0.5),
        (at(0.55), 0.8),
        (at(0.55) + ls, 0.6),
        (at(0.81), 0.7),
    ]
}

/// The line case of the line-scale tests and benchmark: an on-board pass (wheelsets 1 and 4:
/// contact force, wheelset acceleration, rail deflection under the wheel; 1 kHz, 2 % noise)
/// over [`line_scenario`]`(length_m)` with the failures `(x_m, gamma)`, on data made
/// differently from the fit: a rail of 4 elements per spacing solved on a moving window,
/// healthy stiffness scatter CoV 10 % (the failed fasteners keep exactly `1 - gamma` of the
/// nominal), and a rail profile generated from the German low-disturbance spectrum (phases
/// from `seed`) that the experiment file gives the fit. The file declares each sensor's zero
/// within [`LINE_OFFSET_SD_FRACTION`] of its peak (`offset_sd`).
pub fn line_spec(length_m: f64, failed: &[(f64, f64)], seed: u64) -> SynthSpec {
    let mut sc = line_scenario(length_m);
    sc.track.failed_fasteners = failed
        .iter()
        .map(|&(x_m, gamma)| railtwin_model::FailedFastener { x_m, gamma })
        .collect();
    sc.irregularity = Some(railtwin_model::IrregularityParams {
        spectrum: Some(railtwin_model::Spectrum::GermanLow),
        seed,
        ..Default::default()
    });
    sc.run.moving_window = true;
    SynthSpec {
        scenario: sc,
        sensors: on_board_sensors(&[0, 3]),
        rate_hz: 1000.0,
        noise_fraction: 0.02,
        seed,
        search_x_m: line_search_m(length_m),
        declare_noise: false,
        // the sensors' zeros known within 1 % of their peak, as after a calibration (the
        // nuisance case's offsets are within 0.7 %): with free offsets a pilot's car body
        // mass is left to the dynamics (the offsets take the static load)
        declare_offset_sd: Some(LINE_OFFSET_SD_FRACTION),
        field: FieldEffects {
            elements_per_spacing: Some(4),
            scatter_cov: 0.10,
            // "healthy scatter": a failed fastener keeps exactly 1 - gamma of the nominal
            scatter_failed: false,
            ..FieldEffects::default()
        },
    }
}

/// The `offset_sd` [`line_spec`] declares for each sensor, as a fraction of its peak.
pub const LINE_OFFSET_SD_FRACTION: f64 = 0.01;

/// [`line_spec`] with every nuisance of a pass: the speed stated 1 % low (the true speed
/// is 1.01 x the stated), a clock offset of 0.05 s, the car body 20 % heavier than stated,
/// sensor gains `1 +- 5 %` and offsets `+- 0.7 %` of each signal's peak.
pub fn line_spec_with_nuisances(length_m: f64, failed: &[(f64, f64)], seed: u64) -> SynthSpec {
    let mut spec = line_spec(length_m, failed, seed);
    spec.field.speed_factor = 1.01;
    spec.field.clock_offset_s = 0.05;
    spec.field.carbody_mass_factor = 1.2;
    spec.field.gain_spread = 0.05;
    spec.field.offset_fraction = 0.007;
    spec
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
    /// The `offset_sd` the experiment file declares for each sensor, as a fraction of the
    /// signal's peak |value| (`None`: not declared, the offsets free).
    pub declare_offset_sd: Option<f64>,
    /// What makes the data differ from the fitting model (none by default).
    pub field: FieldEffects,
}

/// What makes synthetic data look like a field recording: the data come from a model that
/// differs from the nominal one written to the experiment file, and the recorder adds its
/// own errors. The defaults change nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldEffects {
    /// Beam elements per fastener spacing of the data's rail (None: the scenario's).
    pub elements_per_spacing: Option<u32>,
    /// Coefficient of variation of healthy fastener stiffness (every fastener of the rail:
    /// factor `1 + cov N(0, 1)`, at least 0.05).
    pub scatter_cov: f64,
    /// Whether the failed fasteners scatter too (their stiffness: factor x `(1 - gamma)` of
    /// the nominal); false: a failed fastener has exactly `(1 - gamma)` of it (the draws of
    /// the others are the same either way).
    pub scatter_failed: bool,
    /// True speed / stated speed.
    pub speed_factor: f64,
    /// Clock offset, s: model time = recorder time + offset (the record starts when the
    /// model's clock reads the offset).
    pub clock_offset_s: f64,
    /// Sensor gains uniform in `1 +- gain_spread`.
    pub gain_spread: f64,
    /// Sensor offsets uniform in `+- offset_fraction` of each signal's peak.
    pub offset_fraction: f64,
    /// True car body mass / stated (mass and pitch inertia).
    pub carbody_mass_factor: f64,
    /// Fraction of samples lost, in gaps of 25 samples (written as NaN).
    pub dropout_fraction: f64,
    /// Fraction of samples hit by a spike of 30 noise standard deviations.
    pub spike_fraction: f64,
    /// Columns of sensors that record nothing but their noise (a dead sensor).
    pub dead: Vec<String>,
    /// Columns of sensors wired with the wrong sign.
    pub reversed: Vec<String>,
    /// Beam theory of the data's rail (None: the scenario's).
    pub rail_beam: Option<RailBeamTheory>,
    /// Timoshenko shear coefficient kappa of the data's rail, dimensionless (None: the
    /// scenario's).
    pub rail_shear_coefficient: Option<f64>,
    /// Cross-section area of the data's rail, m^2 (None: the scenario's).
    pub rail_area_m2: Option<f64>,
    /// Shear modulus of the data's rail, Pa (None: the scenario's).
    pub rail_shear_modulus_pa: Option<f64>,
    /// Whether the data's Timoshenko rail carries rotary inertia (None: the scenario's).
    pub rail_rotary_inertia: Option<bool>,
    /// Rail pad length of the data's track, m (None: the scenario's).
    pub pad_length_m: Option<f64>,
    /// True primary suspension stiffness / stated, dimensionless.
    pub primary_stiffness_factor: f64,
    /// True primary suspension damping / stated, dimensionless.
    pub primary_damping_factor: f64,
    /// True bogie mass / stated (mass and pitch inertia), dimensionless.
    pub bogie_mass_factor: f64,
    /// True wheelset mass / stated, dimensionless.
    pub wheelset_mass_factor: f64,
    /// True Hertz constant / stated, dimensionless.
    pub hertz_factor: f64,
    /// The rail profile given to the fit (the experiment file's) differs from the data's by
    /// these errors (all 0: the experiment file states the data's profile as it is).
    pub profile_error: ProfileError,
    /// Seed of this pass's recorder: its noise, gains, offsets, dropouts and spikes (None:
    /// they follow the track's draws from the spec's seed). Passes of one track (the same
    /// seed: the same healthy scatter and profile) recorded with different pass seeds.
    pub pass_seed: Option<u64>,
}

/// Errors of the rail profile the experiment file gives the fit, as points: the true profile
/// shifted by `shift_m` along the rail, plus `short_wave_error` times its 1-3 m wavelength
/// band, plus white noise of standard deviation `noise_m` at each point. The points are
/// those of a profile given as points, else every [`PROFILE_ERROR_SPACING_M`] over the rail;
/// `reading` says how the fit reads them.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ProfileError {
    /// Standard deviation of the white noise at each point, m.
    pub noise_m: f64,
    /// Fraction of the true 1-3 m band added to the profile, dimensionless.
    pub short_wave_error: f64,
    /// Shift of the given profile along the rail, m: given(x) = true(x - shift).
    pub shift_m: f64,
    /// How the fit reads the given points (None: linear, and a generated profile without
    /// errors is given as its spectrum; Some: as points, with or without errors).
    pub reading: Option<railtwin_model::Interpolation>,
}

/// Spacing of the points of an erroneous generated profile, m.
pub const PROFILE_ERROR_SPACING_M: f64 = 0.25;

impl ProfileError {
    /// Whether the given profile is the true one.
    pub fn is_none(&self) -> bool {
        *self == Self::default()
    }

    /// The profile points the fit is given in place of `irr`'s profile over the rail
    /// `[x_start_m, x_end_m]`; the noise from `seed`. Errors (a message) if the short-wave
    /// error is asked of a profile given as points (its band is known only for a spectrum).
    pub fn points(
        &self,
        irr: &railtwin_model::IrregularityParams,
        x_start_m: f64,
        x_end_m: f64,
        seed: u64,
    ) -> Result<Vec<[f64; 2]>, String> {
        let truth = irr.profile(x_start_m, x_end_m);
        let xs: Vec<f64> = if irr.spectrum.is_some() {
            let n = ((x_end_m - x_start_m) / PROFILE_ERROR_SPACING_M)
                .ceil()
                .max(1.0) as usize;
            (0..=n)
                .map(|i| (x_start_m + i as f64 * PROFILE_ERROR_SPACING_M).min(x_end_m))
                .collect()
        } else {
            truth.x_m.clone()
        };
        let band: Vec<(f64, f64, f64)> = match irr.spectrum {
            Some(sp) => railtwin_model::irregularity::harmonics(sp, irr)
                .into_iter()
                .filter(|&(w, _, _)| {
                    let lambda = std::f64::consts::TAU / w;
                    (1.0..=3.0).contains(&lambda)
                })
                .collect(),
            None if self.short_wave_error != 0.0 => {
                return Err(
                    "a short-wave profile error needs a generated profile (--spectrum)".into(),
                )
            }
            None => Vec::new(),
        };
        // a stream of its own: the data's draws stay those without a profile error
        let mut rng = StdRng::seed_from_u64(seed ^ 0x5052_4f46_494c_4531);
        let unit = Normal::new(0.0, 1.0).expect("unit normal");
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(xs.len());
        for &x in &xs {
            let xt = x - self.shift_m;
            let b: f64 = band.iter().map(|&(w, a, ph)| a * (w * xt + ph).cos()).sum();
            let z = truth.at(xt) + self.short_wave_error * b + self.noise_m * unit.sample(&mut rng);
            if pts.last().is_none_or(|p| x > p[0]) {
                pts.push([x, z]);
            }
        }
        Ok(pts)
    }
}

impl Default for FieldEffects {
    fn default() -> Self {
        Self {
            elements_per_spacing: None,
            scatter_cov: 0.0,
            scatter_failed: true,
            speed_factor: 1.0,
            clock_offset_s: 0.0,
            gain_spread: 0.0,
            offset_fraction: 0.0,
            carbody_mass_factor: 1.0,
            dropout_fraction: 0.0,
            spike_fraction: 0.0,
            dead: Vec::new(),
            reversed: Vec::new(),
            rail_beam: None,
            rail_shear_coefficient: None,
            rail_area_m2: None,
            rail_shear_modulus_pa: None,
            rail_rotary_inertia: None,
            pad_length_m: None,
            primary_stiffness_factor: 1.0,
            primary_damping_factor: 1.0,
            bogie_mass_factor: 1.0,
            wheelset_mass_factor: 1.0,
            hertz_factor: 1.0,
            profile_error: ProfileError::default(),
            pass_seed: None,
        }
    }
}

impl FieldEffects {
    /// The field-like case of the acceptance tests: data mesh 4 elements per spacing,
    /// healthy scatter CoV 10 %, speed 2 % off, clock offset 0.05 s, gains +-5 %, offsets
    /// +-0.7 % of the peak (10 um on a 1.4 mm deflection), car body mass +25 %.
    pub fn field_like() -> Self {
        Self {
            elements_per_spacing: Some(4),
            scatter_cov: 0.10,
            speed_factor: 1.02,
            clock_offset_s: 0.05,
            gain_spread: 0.05,
            offset_fraction: 0.007,
            carbody_mass_factor: 1.25,
            ..Self::default()
        }
    }

    /// Model-form error of the data (`railtwin synth --model-form-error`), applied on top of
    /// `self`: a Timoshenko rail (the scenario's kappa, A, G, rotary inertia) on rail pads of
    /// 0.156 m, 8 elements per fastener spacing, primary stiffness +10 %, primary damping
    /// -20 %, bogie mass +8 %, wheelset mass +5 %, Hertz constant -8 %, car body mass +12 %.
    pub fn with_model_form_error(self) -> Self {
        Self {
            rail_beam: Some(RailBeamTheory::Timoshenko),
            pad_length_m: Some(0.156),
            elements_per_spacing: Some(8),
            primary_stiffness_factor: 1.10,
            primary_damping_factor: 0.80,
            bogie_mass_factor: 1.08,
            wheelset_mass_factor: 1.05,
            hertz_factor: 0.92,
            carbody_mass_factor: 1.12,
            ..self
        }
    }

    fn is_clean(&self) -> bool {
        // the recorder's seed alone changes only the draws
        Self {
            pass_seed: None,
            ..self.clone()
        } == Self::default()
    }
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
    /// What the data's model and recorder really were (written to truth.json).
    pub truth: FieldTruth,
}

/// The true values behind field-like data.
#[derive(Debug, Clone, Default, Serialize)]
pub struct FieldTruth {
    /// Support of every fastener of the search range: stiffness / nominal `k_f`
    /// (`scatter factor x (1 - gamma)`).
    pub support: Vec<(f64, f64)>,
    pub speed_kmh: f64,
    pub clock_offset_s: f64,
    pub carbody_mass_kg: f64,
    pub elements_per_spacing: u32,
    /// Per sensor: (column, gain, offset in the quantity's unit).
    pub sensors: Vec<(String, f64, f64)>,
    /// Samples written as NaN, and samples with a spike.
    pub dropouts: usize,
    pub spikes: usize,
    /// The data's rail and vehicle (the physics the experiment file does not state).
    pub physics: DataPhysics,
}

/// The physics of the data's model that the fit's model may lack.
#[derive(Debug, Clone, Default, Serialize)]
pub struct DataPhysics {
    pub rail_beam: RailBeamTheory,
    /// Timoshenko shear coefficient, dimensionless.
    pub rail_shear_coefficient: f64,
    pub rail_area_m2: f64,
    pub rail_shear_modulus_pa: f64,
    pub rail_rotary_inertia: bool,
    pub pad_length_m: f64,
    pub primary_stiffness_n_per_m: f64,
    pub primary_damping_n_s_per_m: f64,
    pub bogie_mass_kg: f64,
    pub bogie_pitch_inertia_kg_m2: f64,
    pub wheelset_mass_kg: f64,
    pub hertz_constant_n_per_m1_5: f64,
}

impl DataPhysics {
    fn of(sc: &Scenario) -> Self {
        let (t, v) = (&sc.track, &sc.vehicle);
        Self {
            rail_beam: t.rail_beam,
            rail_shear_coefficient: t.rail_shear_coefficient,
            rail_area_m2: t.rail_area_m2,
            rail_shear_modulus_pa: t.rail_shear_modulus_pa,
            rail_rotary_inertia: t.rail_rotary_inertia,
            pad_length_m: t.pad_length_m,
            primary_stiffness_n_per_m: v.primary_stiffness_n_per_m,
            primary_damping_n_s_per_m: v.primary_damping_n_s_per_m,
            bogie_mass_kg: v.bogie_mass_kg,
            bogie_pitch_inertia_kg_m2: v.bogie_pitch_inertia_kg_m2,
            wheelset_mass_kg: v.wheelset_mass_kg,
            hertz_constant_n_per_m1_5: sc.contact.hertz_constant_n_per_m1_5,
        }
    }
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

/// The scenario the data really come from: the spec's with the field effects' mesh,
/// scatter, speed and mass.
pub fn true_scenario(spec: &SynthSpec, rng: &mut StdRng) -> Scenario {
    let fe = &spec.field;
    let mut sc = spec.scenario.clone();
    if let Some(n) = fe.elements_per_spacing {
        sc.track.elements_per_spacing = n;
    }
    sc.run.speed_kmh *= fe.speed_factor;
    crate::nuisance::scale_carbody(&mut sc, fe.carbody_mass_factor);
    let t = &mut sc.track;
    if let Some(b) = fe.rail_beam {
        t.rail_beam = b;
    }
    if let Some(v) = fe.rail_shear_coefficient {
        t.rail_shear_coefficient = v;
    }
    if let Some(v) = fe.rail_area_m2 {
        t.rail_area_m2 = v;
    }
    if let Some(v) = fe.rail_shear_modulus_pa {
        t.rail_shear_modulus_pa = v;
    }
    if let Some(v) = fe.rail_rotary_inertia {
        t.rail_rotary_inertia = v;
    }
    if let Some(v) = fe.pad_length_m {
        t.pad_length_m = v;
    }
    let v = &mut sc.vehicle;
    v.primary_stiffness_n_per_m *= fe.primary_stiffness_factor;
    v.primary_damping_n_s_per_m *= fe.primary_damping_factor;
    v.bogie_mass_kg *= fe.bogie_mass_factor;
    v.bogie_pitch_inertia_kg_m2 *= fe.bogie_mass_factor;
    v.wheelset_mass_kg *= fe.wheelset_mass_factor;
    sc.contact.hertz_constant_n_per_m1_5 *= fe.hertz_factor;
    if fe.scatter_cov > 0.0 {
        let rail = RailBeam::new(&sc);
        let unit = Normal::new(0.0, 1.0).expect("unit normal");
        let tol = 1e-6 * sc.track.fastener_spacing_m;
        for f in &rail.fasteners {
            if sc
                .track
                .fastener_stiffness
                .iter()
                .any(|fs| (fs.x_m - f.x_m).abs() <= tol)
            {
                continue;
            }
            let factor = (1.0 + fe.scatter_cov * unit.sample(rng)).max(0.05);
            let failed = sc
                .track
                .failed_fasteners
                .iter()
                .any(|ff| (ff.x_m - f.x_m).abs() <= tol);
            if failed && !fe.scatter_failed {
                continue;
            }
            sc.track
                .fastener_stiffness
                .push(railtwin_model::FastenerStiffness {
                    x_m: f.x_m,
                    factor,
                    damping_factor: 1.0,
                });
        }
    }
    sc
}

/// Simulates the spec and adds the noise (and the field effects).
pub fn synthesize(spec: &SynthSpec) -> Result<SynthData, IdentifyError> {
    let bad_scenario = |source| IdentifyError::BadScenario {
        path: PathBuf::from("<synth>"),
        context: "scenario".into(),
        source,
    };
    spec.scenario.validate().map_err(bad_scenario)?;
    let fe = &spec.field;
    let mut rng = StdRng::seed_from_u64(spec.seed);
    let sc = true_scenario(spec, &mut rng);
    sc.validate().map_err(bad_scenario)?;
    if let Some(p) = fe.pass_seed {
        // the track drawn (scatter), the recorder's own draws from here on
        rng = StdRng::seed_from_u64(p ^ 0x5041_5353_5345_4544);
    }
    // recorder times k / rate whose model time (+ clock offset) lies in the true run
    let duration = sc.run.n_steps() as f64 * sc.run.dt_s;
    let times_s: Vec<f64> = if fe.is_clean() {
        sample_times(&sc, spec.rate_hz)
    } else {
        (0..)
            .map(|k| k as f64 / spec.rate_hz)
            .take_while(|t| t + fe.clock_offset_s <= duration * (1.0 + 1e-12))
            .filter(|t| t + fe.clock_offset_s >= 0.0)
            .collect()
    };
    let n = times_s.len();
    let model_times: Vec<f64> = times_s.iter().map(|t| t + fe.clock_offset_s).collect();
    // the scenario's own rail: the whole rail, or a moving window for a long line (the data
    // then differ from the fit's whole-rail model by the window's truncation as well)
    let mut run_sc = sc.clone();
    run_sc.output.rail_sensors_x_m.clear();
    let (pred, _) = sample_run(
        &run_sc,
        &spec.sensors,
        n,
        &contributions(&model_times, sc.run.dt_s),
        Columns::Gamma(&[]),
    )
    .map_err(|source| IdentifyError::Forward {
        experiment: 0,
        source,
    })?;
    let unif = |rng: &mut StdRng, a: f64| {
        if a > 0.0 {
            rand_distr::Uniform::new_inclusive(-a, a)
                .expect("a valid range")
                .sample(rng)
        } else {
            0.0
        }
    };
    let mut clean = Vec::new();
    let mut noisy = Vec::new();
    let mut sigma = Vec::new();
    let mut truth_sensors = Vec::new();
    let (mut dropouts, mut spikes) = (0, 0);
    for (s, sensor) in spec.sensors.iter().enumerate() {
        let c: Vec<f64> = pred[s * n..(s + 1) * n].to_vec();
        let peak = c.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let sd = spec.noise_fraction * peak;
        let noise = Normal::new(0.0, sd.max(0.0))
            .map_err(|e| IdentifyError::bad("<synth>", "noise", format!("noise {sd}: {e}")))?;
        let mut gain = 1.0 + unif(&mut rng, fe.gain_spread);
        let offset = unif(&mut rng, fe.offset_fraction) * peak;
        if fe.dead.contains(&sensor.column) {
            gain = 0.0;
        }
        if fe.reversed.contains(&sensor.column) {
            gain = -gain;
        }
        let mut v: Vec<f64> = c
            .iter()
            .map(|y| gain * y + offset + noise.sample(&mut rng))
            .collect();
        if fe.spike_fraction > 0.0 {
            for x in v.iter_mut() {
                if rand::RngExt::random_bool(&mut rng, fe.spike_fraction.min(1.0)) {
                    *x += 30.0
                        * sd
                        * if rand::RngExt::random_bool(&mut rng, 0.5) {
                            1.0
                        } else {
                            -1.0
                        };
                    spikes += 1;
                }
            }
        }
        if fe.dropout_fraction > 0.0 {
            let gap = 25;
            let p_start = (fe.dropout_fraction / gap as f64).min(1.0);
            let mut i = 0;
            while i < n {
                if rand::RngExt::random_bool(&mut rng, p_start) {
                    for x in v.iter_mut().skip(i).take(gap) {
                        *x = f64::NAN;
                        dropouts += 1;
                    }
                    i += gap;
                } else {
                    i += 1;
                }
            }
        }
        noisy.push(v);
        clean.push(c);
        sigma.push(sd);
        truth_sensors.push((sensor.column.clone(), gain, offset));
    }
    let rail = RailBeam::new(&sc);
    let (x0, x1) = spec.search_x_m;
    let tol = 1e-6 * sc.track.fastener_spacing_m;
    let support = rail
        .fasteners
        .iter()
        .filter(|f| f.x_m >= x0 - tol && f.x_m <= x1 + tol)
        .map(|f| (f.x_m, f.stiffness_factor * (1.0 - f.gamma)))
        .collect();
    Ok(SynthData {
        times_s,
        clean,
        noisy,
        sigma,
        truth: FieldTruth {
            support,
            speed_kmh: sc.run.speed_kmh,
            clock_offset_s: fe.clock_offset_s,
            carbody_mass_kg: sc.vehicle.carbody_mass_kg,
            elements_per_spacing: sc.track.elements_per_spacing,
            sensors: truth_sensors,
            dropouts,
            spikes,
            physics: DataPhysics::of(&sc),
        },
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
    #[serde(skip_serializing_if = "Option::is_none")]
    method: Option<Method>,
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
    #[serde(skip_serializing_if = "Option::is_none")]
    offset_sd: Option<f64>,
}

#[derive(Serialize)]
struct Truth<'a> {
    failed_fasteners: &'a [railtwin_model::FailedFastener],
    noise_fraction: f64,
    seed: u64,
    /// The seed of this pass's recorder draws (`--pass-seed`), when given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pass_seed: Option<u64>,
    rate_hz: f64,
    sensors: Vec<TruthSensor<'a>>,
    /// The field effects' true values (absent for clean data).
    #[serde(skip_serializing_if = "Option::is_none")]
    field: Option<&'a FieldTruth>,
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
    let mut builder = tempfile::Builder::new();
    // the file gets the mode of any new file (0666 less the umask), not a temp file's 0600
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(dir).map_err(io)?;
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
            if v[k].is_finite() {
                csv.push_str(&format!(",{:e}", v[k]));
            } else {
                csv.push_str(",NaN");
            }
        }
        csv.push('\n');
    }
    let mut healthy = spec.scenario.clone();
    healthy.track.failed_fasteners.clear();
    let pe = spec.field.profile_error;
    if !pe.is_none() {
        let t = &healthy.track;
        let irr = healthy.irregularity.clone().ok_or_else(|| {
            IdentifyError::bad(
                "<synth>",
                "profile error",
                "the scenario has no rail profile",
            )
        })?;
        let points = pe
            .points(&irr, t.x_start_m, t.x_end_m, spec.seed)
            .map_err(|m| IdentifyError::bad("<synth>", "profile error", m))?;
        healthy.irregularity = Some(railtwin_model::IrregularityParams {
            points,
            interpolation: pe.reading.unwrap_or_default(),
            ..Default::default()
        });
    }
    // the fit differentiates whole-rail steps
    healthy.run.moving_window = false;
    let exp = ExperimentOut {
        measurements: MeasOut {
            file: "measurements.csv",
            time_column: "time_s",
        },
        search: SearchOut {
            x_min_m: spec.search_x_m.0,
            x_max_m: spec.search_x_m.1,
            method: (!spec.field.is_clean()).then_some(Method::Field),
        },
        sensors: spec
            .sensors
            .iter()
            .zip(&data.sigma)
            .zip(&data.clean)
            .map(|((s, &sd), clean)| SensorOut {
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
                offset_sd: spec
                    .declare_offset_sd
                    .map(|f| f * clean.iter().fold(0.0f64, |a, v| a.max(v.abs()))),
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
        pass_seed: spec.field.pass_seed,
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
        field: (!spec.field.is_clean()).then_some(&data.truth),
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

/// On-board sensors of a measuring pass: contact force, wheelset acceleration and rail
/// deflection under the wheel of each of `wheelsets` (0-based).
pub fn on_board_sensors(wheelsets: &[usize]) -> Vec<Sensor> {
    let mut v = Vec::new();
    for &w in wheelsets {
        for q in [
            Quantity::ContactForce,
            Quantity::WheelsetAcceleration,
            Quantity::RailDeflectionUnderWheel,
        ] {
            let place = Place::Wheelset(w);
            v.push(Sensor {
                column: column_name(q, place),
                quantity: q,
                place,
                noise_sigma: None,
                offset_sd: None,
            });
        }
    }
    v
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
                offset_sd: None,
            }
        })
        .collect()
}
