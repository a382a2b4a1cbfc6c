//! `railtwin synth`: synthetic measurements from a scenario with known gammas.

use std::path::PathBuf;

use railtwin_identify::experiment::{Place, Quantity, Sensor};
use railtwin_identify::synth::{self, SynthSpec};
use railtwin_model::scenario::RailBeamTheory;
use railtwin_model::FailedFastener;

use crate::cmd_identify::cli_error;
use crate::{scenario_file, CliError};

/// Make synthetic measurements: simulate a scenario with known failed fasteners, sample
/// chosen sensors, add Gaussian noise of a fraction of each signal's peak, and write
/// DIR/measurements.csv, DIR/experiment.toml (for `railtwin identify`, without the truth)
/// and DIR/truth.json.
#[derive(Debug, clap::Args)]
#[command(after_long_help = "Examples.\n\
    A wayside case: 17 rail displacement sensors at every 5th fastener over 50 m, 2 % \
    noise, two failures, data made by the identifying model itself:\n  \
    railtwin synth --failed 46.45:1 --failed 69.575:0.5 --wayside-every 5 \\\n    \
    --from 40.2 --to 90.2 --noise 0.02 --seed 1 --out synth\n  \
    railtwin identify --experiment synth/experiment.toml --plots synth/plots\n\
    The same as field data (a finer rail, healthy scatter, wrong speed, clock, gains, \
    offsets and load; the experiment file asks for method = \"field\"):\n  \
    railtwin synth --failed 46.45:1 --failed 69.575:0.5 --wayside-every 5 --field-like \\\n    \
    --out field\n  \
    railtwin identify --experiment field/experiment.toml")]
pub struct SynthArgs {
    /// Scenario file (TOML). Without it, the paper's vehicle and rail at 80 km/h with the rail
    /// from -9.8 m and the vehicle from x_front = 30 m for 75 m (it crosses 40.2 .. 90.2 m).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// A pass over a line of this many metres of fasteners from 40.2 m (for `railtwin
    /// identify-line`): the rail and the run sized for it (the rear wheelset passes 10 m
    /// beyond the last fastener), the data simulated on a moving window of rail,
    /// --from/--to set to the line's fasteners, and, without --sensor, the on-board
    /// sensors of wheelsets 1 and 4 (contact force, wheelset acceleration, rail deflection).
    #[arg(long, value_name = "M", conflicts_with = "scenario")]
    pub line_m: Option<f64>,
    /// A rail profile generated from a standard spectrum (german-low, german-high, fra-4,
    /// fra-5, fra-6; wavelengths 1 to 80 m, phases from --seed) under the data, and written
    /// to the experiment file's scenario (the profile is given to the fit).
    #[arg(long, value_name = "NAME")]
    pub spectrum: Option<railtwin_model::Spectrum>,
    /// A failed fastener, `X_M:GAMMA` (repeatable); replaces the scenario's failed fasteners.
    #[arg(long, value_name = "X_M:GAMMA", value_parser = parse_failed)]
    pub failed: Vec<FailedFastener>,
    /// Wayside sensors at every N-th fastener from --from to --to (quantity --wayside-quantity).
    #[arg(long, value_name = "N")]
    pub wayside_every: Option<usize>,
    /// Start of the instrumented stretch and default search range, m.
    #[arg(long, value_name = "X_M", default_value_t = synth::STRETCH_FROM_M)]
    pub from: f64,
    /// End of the instrumented stretch and default search range, m.
    #[arg(long, value_name = "X_M", default_value_t = synth::STRETCH_TO_M)]
    pub to: f64,
    /// Quantity of the --wayside-every sensors: rail_displacement or rail_acceleration.
    #[arg(long, default_value = "rail_displacement", value_parser = parse_quantity)]
    pub wayside_quantity: Quantity,
    /// A sensor, `QUANTITY@X_M` (wayside) or `QUANTITY#WHEELSET` (on board, 1-4); repeatable.
    #[arg(long, value_name = "SPEC", value_parser = parse_sensor)]
    pub sensor: Vec<Sensor>,
    /// Noise standard deviation as a fraction of each signal's peak (0.02 = 2 %).
    #[arg(long, default_value_t = 0.02)]
    pub noise: f64,
    /// Seed of the noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Sampling rate, Hz.
    #[arg(long, default_value_t = 1000.0)]
    pub rate_hz: f64,
    /// Write each sensor's noise_sigma into the experiment file (else identify estimates it).
    #[arg(long)]
    pub declare_noise: bool,
    /// Write each sensor's offset_sd into the experiment file, as this fraction of the
    /// signal's peak (0 < F <= 1): the sensors' zeros known that well, as after a
    /// calibration (else identify takes each offset as free).
    #[arg(long, value_name = "F")]
    pub declare_offset_sd: Option<f64>,
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "synth")]
    pub out: PathBuf,
    /// Field-like data in one flag: the data's rail 4 elements per spacing, healthy
    /// stiffness scatter CoV 10 %, train 2 % faster than stated, clock offset 0.05 s, gains
    /// +-5 %, offsets +-0.7 % of the peak, car body 25 % heavier (each overridable below).
    #[arg(
        long,
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub field_like: bool,
    /// Model-form error of the data in one flag: a Timoshenko rail (kappa 0.4, A 7.67e-3
    /// m^2, G 7.92e10 Pa, rotary inertia) on rail pads of 0.156 m, 8 elements per fastener
    /// spacing, primary stiffness +10 %, primary damping -20 %, bogie mass +8 %, wheelset
    /// mass +5 %, Hertz constant -8 %, car body mass +12 % (each overridable; combines with
    /// --field-like). The experiment file keeps the scenario's (the paper's) model.
    #[arg(
        long,
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub model_form_error: bool,
    /// Beam theory of the data's rail: euler-bernoulli or timoshenko.
    #[arg(
        long,
        value_name = "THEORY",
        value_parser = parse_rail_beam,
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub data_rail_beam: Option<RailBeamTheory>,
    /// Timoshenko shear coefficient of the data's rail, dimensionless (0.1 ..= 1).
    #[arg(
        long,
        value_name = "KAPPA",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub data_rail_shear_coefficient: Option<f64>,
    /// Cross-section area of the data's rail, m^2 (1e-4 ..= 5e-2).
    #[arg(
        long,
        value_name = "M2",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub data_rail_area_m2: Option<f64>,
    /// Shear modulus of the data's rail, Pa (E/3 ..= E/2 of the scenario's E).
    #[arg(
        long,
        value_name = "PA",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub data_rail_shear_modulus_pa: Option<f64>,
    /// Whether the data's Timoshenko rail carries rotary inertia (true or false).
    #[arg(
        long,
        value_name = "BOOL",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub data_rail_rotary_inertia: Option<bool>,
    /// Rail pad length of the data's track, m (0 = point fasteners ..= the fastener spacing).
    #[arg(
        long,
        value_name = "M",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub data_pad_length_m: Option<f64>,
    /// True primary suspension stiffness / stated (1.10 = 10 % stiffer).
    #[arg(
        long,
        value_name = "FACTOR",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub primary_stiffness_factor: Option<f64>,
    /// True primary suspension damping / stated (0.8 = 20 % less).
    #[arg(
        long,
        value_name = "FACTOR",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub primary_damping_factor: Option<f64>,
    /// True bogie mass and pitch inertia / stated.
    #[arg(
        long,
        value_name = "FACTOR",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub bogie_mass_factor: Option<f64>,
    /// True wheelset mass / stated.
    #[arg(
        long,
        value_name = "FACTOR",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub wheelset_mass_factor: Option<f64>,
    /// True Hertz constant / stated (0.92 = 8 % softer contact).
    #[arg(
        long,
        value_name = "FACTOR",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub hertz_factor: Option<f64>,
    /// White noise of this standard deviation, m, on the rail profile given to the fit (the
    /// experiment file's, as points every 0.25 m for a generated profile, at a given
    /// profile's own points); the data use the true profile.
    #[arg(
        long,
        value_name = "M",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub profile_noise_m: Option<f64>,
    /// Amplitude error of the 1-3 m wavelength band of the profile given to the fit (0.2:
    /// 0.2 x the true band added; needs --spectrum).
    #[arg(
        long,
        value_name = "FRACTION",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub profile_short_wave_error: Option<f64>,
    /// Shift along the rail of the profile given to the fit, m (given(x) = true(x - shift)).
    #[arg(
        long,
        value_name = "M",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub profile_shift_m: Option<f64>,
    /// How the fit reads the profile's points: linear (the default) or cubic (the natural
    /// cubic spline through them; `interpolation` of the experiment file's
    /// `[irregularity]`). Given, a generated profile goes to the fit as points every 0.25 m
    /// even without the errors above.
    #[arg(
        long,
        value_name = "HOW",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub profile_interpolation: Option<railtwin_model::Interpolation>,
    /// Beam elements per fastener spacing of the data's rail (the experiment file keeps the
    /// scenario's mesh).
    #[arg(
        long,
        value_name = "N",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub data_elements_per_spacing: Option<u32>,
    /// Coefficient of variation of healthy fastener stiffness (0.1 = 10 %).
    #[arg(
        long,
        value_name = "COV",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub scatter_cov: Option<f64>,
    /// Seed of this pass's recorder (noise, gains, offsets, dropouts, spikes): passes over
    /// one track (same --seed: same healthy scatter and profile) with different pass
    /// seeds, for `identify-line` with several passes. Default: from --seed.
    #[arg(
        long,
        value_name = "SEED",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub pass_seed: Option<u64>,
    /// True speed / stated speed (1.02 = 2 % faster than the experiment file says).
    #[arg(
        long,
        value_name = "FACTOR",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub speed_factor: Option<f64>,
    /// Clock offset, s: the record starts when the model's clock reads this.
    #[arg(
        long,
        value_name = "S",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub clock_offset_s: Option<f64>,
    /// Sensor gains uniform in 1 +- this (0.05 = 5 %).
    #[arg(
        long,
        value_name = "FRACTION",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub gain_spread: Option<f64>,
    /// Sensor offsets uniform in +- this fraction of each signal's peak.
    #[arg(
        long,
        value_name = "FRACTION",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub offset_fraction: Option<f64>,
    /// True car body mass / stated (1.25 = 25 % passenger load).
    #[arg(
        long,
        value_name = "FACTOR",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub carbody_mass_factor: Option<f64>,
    /// Fraction of samples lost in gaps of 25 samples (written as NaN).
    #[arg(
        long,
        value_name = "FRACTION",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub dropouts: Option<f64>,
    /// Fraction of samples hit by a spike of 30 noise sigmas.
    #[arg(
        long,
        value_name = "FRACTION",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub spikes: Option<f64>,
    /// A sensor column that records only noise (repeatable).
    #[arg(
        long,
        value_name = "COLUMN",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub dead: Vec<String>,
    /// A sensor column wired with the wrong sign (repeatable).
    #[arg(
        long,
        value_name = "COLUMN",
        help_heading = "Field effects (the data differ from the model written to experiment.toml)"
    )]
    pub reversed: Vec<String>,
}

/// The field effects the flags ask for, checked.
fn field_effects(
    args: &SynthArgs,
    sensors: &[Sensor],
    sc: &railtwin_model::Scenario,
) -> Result<synth::FieldEffects, CliError> {
    let bad = |key: &str, v: f64, allowed: &str| CliError::BadFile {
        path: PathBuf::from("command line"),
        message: format!("{key}: {v}: allowed {allowed}"),
    };
    let mut f = if args.field_like {
        synth::FieldEffects::field_like()
    } else {
        synth::FieldEffects::default()
    };
    if args.model_form_error {
        f = f.with_model_form_error();
    }
    let check = |key: &str, v: Option<f64>, ok: fn(f64) -> bool, allowed: &str| match v {
        Some(x) if !(x.is_finite() && ok(x)) => Err(bad(key, x, allowed)),
        other => Ok(other),
    };
    if let Some(n) = args.data_elements_per_spacing {
        if n == 0 || n > 64 {
            return Err(bad("--data-elements-per-spacing", n as f64, "1 ..= 64"));
        }
        f.elements_per_spacing = Some(n);
    }
    f.pass_seed = args.pass_seed;
    if let Some(v) = check(
        "--scatter-cov",
        args.scatter_cov,
        |x| (0.0..=0.5).contains(&x),
        "0 ..= 0.5",
    )? {
        f.scatter_cov = v;
    }
    if let Some(v) = check(
        "--speed-factor",
        args.speed_factor,
        |x| (0.5..=1.5).contains(&x),
        "0.5 ..= 1.5",
    )? {
        f.speed_factor = v;
    }
    if let Some(v) = check(
        "--clock-offset-s",
        args.clock_offset_s,
        |x| x.abs() <= 1.0,
        "-1 ..= 1 s",
    )? {
        f.clock_offset_s = v;
    }
    if let Some(v) = check(
        "--gain-spread",
        args.gain_spread,
        |x| (0.0..0.9).contains(&x),
        "0 <= x < 0.9",
    )? {
        f.gain_spread = v;
    }
    if let Some(v) = check(
        "--offset-fraction",
        args.offset_fraction,
        |x| (0.0..=1.0).contains(&x),
        "0 ..= 1",
    )? {
        f.offset_fraction = v;
    }
    if let Some(v) = check(
        "--carbody-mass-factor",
        args.carbody_mass_factor,
        |x| (0.5..=2.0).contains(&x),
        "0.5 ..= 2",
    )? {
        f.carbody_mass_factor = v;
    }
    if let Some(v) = check(
        "--dropouts",
        args.dropouts,
        |x| (0.0..0.5).contains(&x),
        "0 <= x < 0.5",
    )? {
        f.dropout_fraction = v;
    }
    if let Some(v) = check(
        "--spikes",
        args.spikes,
        |x| (0.0..0.1).contains(&x),
        "0 <= x < 0.1",
    )? {
        f.spike_fraction = v;
    }
    if let Some(b) = args.data_rail_beam {
        f.rail_beam = Some(b);
    }
    if let Some(v) = check(
        "--data-rail-shear-coefficient",
        args.data_rail_shear_coefficient,
        |x| (0.1..=1.0).contains(&x),
        "0.1 ..= 1",
    )? {
        f.rail_shear_coefficient = Some(v);
    }
    if let Some(v) = check(
        "--data-rail-area-m2",
        args.data_rail_area_m2,
        |x| (1e-4..=5e-2).contains(&x),
        "1e-4 ..= 5e-2 m^2",
    )? {
        f.rail_area_m2 = Some(v);
    }
    let e = sc.track.rail_youngs_modulus_pa;
    if let Some(g) = args.data_rail_shear_modulus_pa {
        // Poisson's ratio 0 ..= 0.5
        if !(g.is_finite() && g >= e / 3.0 && g <= e / 2.0) {
            return Err(bad(
                "--data-rail-shear-modulus-pa",
                g,
                &format!("{} ..= {} Pa (E/3 ..= E/2)", e / 3.0, e / 2.0),
            ));
        }
        f.rail_shear_modulus_pa = Some(g);
    }
    if let Some(b) = args.data_rail_rotary_inertia {
        f.rail_rotary_inertia = Some(b);
    }
    let ls = sc.track.fastener_spacing_m;
    if let Some(a) = args.data_pad_length_m {
        if !(a.is_finite() && (0.0..=ls).contains(&a)) {
            return Err(bad(
                "--data-pad-length-m",
                a,
                &format!("0 ..= {ls} m (the fastener spacing)"),
            ));
        }
        f.pad_length_m = Some(a);
    }
    for (key, v, slot) in [
        (
            "--primary-stiffness-factor",
            args.primary_stiffness_factor,
            &mut f.primary_stiffness_factor,
        ),
        (
            "--primary-damping-factor",
            args.primary_damping_factor,
            &mut f.primary_damping_factor,
        ),
        (
            "--bogie-mass-factor",
            args.bogie_mass_factor,
            &mut f.bogie_mass_factor,
        ),
        (
            "--wheelset-mass-factor",
            args.wheelset_mass_factor,
            &mut f.wheelset_mass_factor,
        ),
        ("--hertz-factor", args.hertz_factor, &mut f.hertz_factor),
    ] {
        if let Some(x) = check(key, v, |x| (0.5..=2.0).contains(&x), "0.5 ..= 2")? {
            *slot = x;
        }
    }
    let pe = &mut f.profile_error;
    if let Some(v) = check(
        "--profile-noise-m",
        args.profile_noise_m,
        |x| (0.0..=1e-2).contains(&x),
        "0 ..= 0.01 m",
    )? {
        pe.noise_m = v;
    }
    if let Some(v) = check(
        "--profile-short-wave-error",
        args.profile_short_wave_error,
        |x| (-1.0..=1.0).contains(&x),
        "-1 ..= 1",
    )? {
        pe.short_wave_error = v;
    }
    if let Some(v) = check(
        "--profile-shift-m",
        args.profile_shift_m,
        |x| x.abs() <= 10.0,
        "-10 ..= 10 m",
    )? {
        pe.shift_m = v;
    }
    pe.reading = args.profile_interpolation;
    if !pe.is_none() {
        match &sc.irregularity {
            None => {
                return Err(CliError::BadFile {
                    path: PathBuf::from("command line"),
                    message: "--profile-noise-m/--profile-short-wave-error/--profile-shift-m/\
                              --profile-interpolation: the data have no rail profile: give --spectrum NAME or a \
                              scenario with [irregularity]"
                        .into(),
                })
            }
            Some(irr) if irr.spectrum.is_none() && pe.short_wave_error != 0.0 => {
                return Err(bad(
                    "--profile-short-wave-error",
                    pe.short_wave_error,
                    "0 for a profile given as points (the 1-3 m band is known for --spectrum)",
                ))
            }
            Some(_) => {}
        }
    }
    for (key, list) in [("--dead", &args.dead), ("--reversed", &args.reversed)] {
        for c in list {
            if !sensors.iter().any(|s| &s.column == c) {
                return Err(CliError::BadFile {
                    path: PathBuf::from("command line"),
                    message: format!(
                        "{key}: no sensor column '{c}' (the columns are: {})",
                        sensors
                            .iter()
                            .map(|s| s.column.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                });
            }
        }
    }
    f.dead = args.dead.clone();
    f.reversed = args.reversed.clone();
    Ok(f)
}

/// Parses `X_M:GAMMA` (the `--failed` option).
pub fn parse_failed(s: &str) -> Result<FailedFastener, String> {
    let (x, g) = s
        .split_once(':')
        .ok_or_else(|| format!("'{s}': expected X_M:GAMMA, e.g. 65.2:0.5"))?;
    let num = |v: &str| {
        v.trim()
            .parse::<f64>()
            .map_err(|_| format!("'{v}' is not a number"))
    };
    Ok(FailedFastener {
        x_m: num(x)?,
        gamma: num(g)?,
    })
}

/// Parses a rail beam theory (`--data-rail-beam`).
pub fn parse_rail_beam(s: &str) -> Result<RailBeamTheory, String> {
    match s {
        "euler-bernoulli" => Ok(RailBeamTheory::EulerBernoulli),
        "timoshenko" => Ok(RailBeamTheory::Timoshenko),
        _ => Err(format!("'{s}': allowed euler-bernoulli, timoshenko")),
    }
}

/// Parses a quantity name (`rail_displacement`, ...).
pub fn parse_quantity(s: &str) -> Result<Quantity, String> {
    serde_json::from_value(serde_json::Value::String(s.to_string())).map_err(|_| {
        format!("'{s}': allowed rail_displacement, rail_acceleration, contact_force, wheelset_acceleration, rail_deflection_under_wheel")
    })
}

/// Parses `QUANTITY@X_M` or `QUANTITY#WHEELSET` (the `--sensor` option).
pub fn parse_sensor(s: &str) -> Result<Sensor, String> {
    let (q, place) = if let Some((q, x)) = s.split_once('@') {
        let x: f64 = x
            .trim()
            .parse()
            .map_err(|_| format!("'{x}' is not a position in m"))?;
        (parse_quantity(q)?, Place::Rail { x_m: x })
    } else if let Some((q, w)) = s.split_once('#') {
        let w: usize = w
            .trim()
            .parse()
            .ok()
            .filter(|w| (1..=4).contains(w))
            .ok_or_else(|| format!("'{w}': wheelset is 1, 2, 3 or 4"))?;
        (parse_quantity(q)?, Place::Wheelset(w - 1))
    } else {
        return Err(format!(
            "'{s}': expected QUANTITY@X_M (e.g. rail_acceleration@65.2) or QUANTITY#WHEELSET (e.g. contact_force#1)"
        ));
    };
    if q.is_wayside() != matches!(place, Place::Rail { .. }) {
        return Err(format!(
            "'{s}': {} is measured {}",
            q.name(),
            if q.is_wayside() {
                "on the rail: QUANTITY@X_M"
            } else {
                "on board: QUANTITY#WHEELSET"
            }
        ));
    }
    Ok(Sensor {
        column: synth::column_name(q, place),
        quantity: q,
        place,
        noise_sigma: None,
        offset_sd: None,
    })
}

pub fn run(args: SynthArgs) -> Result<(), CliError> {
    let sc = match (&args.scenario, args.line_m) {
        (Some(p), _) => scenario_file::load(Some(p))?,
        (None, Some(l)) => {
            if !(l.is_finite() && (1.0..=100_000.0).contains(&l)) {
                return Err(CliError::BadFile {
                    path: PathBuf::from("command line"),
                    message: format!("--line-m: {l}: allowed 1 <= length <= 100000 m"),
                });
            }
            let mut sc = synth::line_scenario(l);
            sc.run.moving_window = true;
            sc
        }
        (None, None) => synth::stretch_scenario(),
    };
    let spec = spec(&args, sc)?;
    crate::outputs::check_dir("--out", &args.out)?;
    eprintln!(
        "simulating {} steps with {} failed fastener(s), {} sensors...",
        spec.scenario.run.n_steps(),
        spec.scenario.track.failed_fasteners.len(),
        spec.sensors.len()
    );
    let data = synth::synthesize(&spec).map_err(cli_error)?;
    synth::write(&args.out, &spec, &data).map_err(cli_error)?;
    crate::atomic_file::honour_umask(
        &["measurements.csv", "experiment.toml", "truth.json"].map(|f| args.out.join(f)),
    )?;
    println!(
        "wrote {}/measurements.csv ({} samples x {} sensors), experiment.toml, truth.json",
        args.out.display(),
        data.times_s.len(),
        spec.sensors.len()
    );
    Ok(())
}

/// What `args` ask to synthesise from scenario `sc` (`args.scenario` is not read: `sc` is
/// that file's scenario, or [`synth::stretch_scenario`]), every option checked.
pub fn spec(args: &SynthArgs, mut sc: railtwin_model::Scenario) -> Result<SynthSpec, CliError> {
    if !args.failed.is_empty() {
        sc.track.failed_fasteners = args.failed.clone();
    }
    if let Some(sp) = args.spectrum {
        sc.irregularity = Some(railtwin_model::IrregularityParams {
            spectrum: Some(sp),
            seed: args.seed,
            ..Default::default()
        });
    }
    let (from, to) = match args.line_m {
        Some(l) => synth::line_search_m(l),
        None => (args.from, args.to),
    };
    let bad = |key: &str, message: String| CliError::BadFile {
        path: PathBuf::from("command line"),
        message: format!("{key}: {message}"),
    };
    if let Some(f) = args.declare_offset_sd {
        if !(f.is_finite() && f > 0.0 && f <= 1.0) {
            return Err(bad(
                "--declare-offset-sd",
                format!("{f}: allowed a fraction of the signal's peak, 0 < F <= 1"),
            ));
        }
    }
    if !(args.noise.is_finite() && args.noise >= 0.0) {
        return Err(bad(
            "--noise",
            format!("{}: allowed a fraction >= 0", args.noise),
        ));
    }
    // The data are samples of the model's steps: a rate above the step rate would only
    // repeat them (and a rate of MHz writes gigabytes).
    let step_rate_hz = 1.0 / sc.run.dt_s;
    if !(args.rate_hz.is_finite()
        && args.rate_hz > 0.0
        && args.rate_hz <= step_rate_hz * (1.0 + 1e-9))
    {
        return Err(bad(
            "--rate-hz",
            format!(
                "{}: allowed 0 < rate <= {} Hz (the model's step rate, 1 / run.dt_s)",
                args.rate_hz, step_rate_hz
            ),
        ));
    }
    if args.wayside_every == Some(0) {
        return Err(bad(
            "--wayside-every",
            "0: allowed an integer >= 1 (1 = a sensor at every fastener)".into(),
        ));
    }
    if from.partial_cmp(&to) != Some(std::cmp::Ordering::Less) {
        return Err(bad(
            "--from/--to",
            format!("{} .. {}: --from must be below --to", from, to),
        ));
    }
    sc.validate().map_err(|source| CliError::Model {
        context: "synth scenario".into(),
        source,
    })?;
    let mut sensors = args.sensor.clone();
    if args.line_m.is_some() && sensors.is_empty() && args.wayside_every.is_none() {
        sensors = synth::on_board_sensors(&[0, 3]);
    }
    if let Some(n) = args.wayside_every {
        if !args.wayside_quantity.is_wayside() {
            return Err(bad(
                "--wayside-quantity",
                "rail_displacement or rail_acceleration".into(),
            ));
        }
        sensors.extend(synth::wayside_sensors(
            &sc,
            args.wayside_quantity,
            n,
            from,
            to,
        ));
    }
    if sensors.is_empty() {
        return Err(bad(
            "--sensor/--wayside-every",
            "no sensors: give --wayside-every N or --sensor SPEC".into(),
        ));
    }
    for s in &sensors {
        if let Place::Rail { x_m } = s.place {
            if !(x_m >= sc.track.x_start_m && x_m <= sc.track.x_end_m) {
                return Err(bad(
                    "--sensor",
                    format!(
                        "sensor off the rail at {x_m} m: allowed {} <= x <= {} m",
                        sc.track.x_start_m, sc.track.x_end_m
                    ),
                ));
            }
        }
    }
    let field = field_effects(args, &sensors, &sc)?;
    Ok(SynthSpec {
        scenario: sc,
        sensors,
        rate_hz: args.rate_hz,
        noise_fraction: args.noise,
        seed: args.seed,
        search_x_m: (from, to),
        declare_noise: args.declare_noise,
        declare_offset_sd: args.declare_offset_sd,
        field,
    })
}
