//! `railtwin synth`: synthetic measurements from a scenario with known gammas.

use std::path::PathBuf;

use railtwin_identify::experiment::{Place, Quantity, Sensor};
use railtwin_identify::synth::{self, SynthSpec};
use railtwin_model::FailedFastener;

use crate::cmd_identify::cli_error;
use crate::{scenario_file, CliError};

/// Make synthetic measurements: simulate a scenario with known failed fasteners, sample
/// chosen sensors, add Gaussian noise of a fraction of each signal's peak, and write
/// DIR/measurements.csv, DIR/experiment.toml (for `railtwin identify`, without the truth)
/// and DIR/truth.json.
#[derive(Debug, clap::Args)]
#[command(
    after_long_help = "Example (the issue's wayside case: 17 rail displacement sensors \
    at every 5th fastener over 50 m, 2 % noise, two failures):\n  \
    railtwin synth --failed 46.45:1 --failed 69.575:0.5 --wayside-every 5 \\\n    \
    --from 40.2 --to 90.2 --noise 0.02 --seed 1 --out synth\n  \
    railtwin identify --experiment synth/experiment.toml --plots synth/plots"
)]
pub struct SynthArgs {
    /// Scenario file (TOML). Without it, the paper's vehicle and rail at 80 km/h with the rail
    /// from -9.8 m and the vehicle from x_front = 30 m for 75 m (it crosses 40.2 .. 90.2 m).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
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
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "synth")]
    pub out: PathBuf,
}

fn parse_failed(s: &str) -> Result<FailedFastener, String> {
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

fn parse_quantity(s: &str) -> Result<Quantity, String> {
    serde_json::from_value(serde_json::Value::String(s.to_string())).map_err(|_| {
        format!("'{s}': allowed rail_displacement, rail_acceleration, contact_force, wheelset_acceleration, rail_deflection_under_wheel")
    })
}

fn parse_sensor(s: &str) -> Result<Sensor, String> {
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
    })
}

pub fn run(args: SynthArgs) -> Result<(), CliError> {
    let mut sc = match &args.scenario {
        Some(p) => scenario_file::load(Some(p))?,
        None => synth::stretch_scenario(),
    };
    if !args.failed.is_empty() {
        sc.track.failed_fasteners = args.failed.clone();
    }
    let bad = |key: &str, message: String| CliError::BadFile {
        path: PathBuf::from("command line"),
        message: format!("{key}: {message}"),
    };
    if !(args.noise.is_finite() && args.noise >= 0.0) {
        return Err(bad(
            "--noise",
            format!("{}: allowed a fraction >= 0", args.noise),
        ));
    }
    if !(args.rate_hz.is_finite() && args.rate_hz > 0.0) {
        return Err(bad("--rate-hz", format!("{}: allowed > 0", args.rate_hz)));
    }
    if args.from.partial_cmp(&args.to) != Some(std::cmp::Ordering::Less) {
        return Err(bad(
            "--from/--to",
            format!("{} .. {}: --from must be below --to", args.from, args.to),
        ));
    }
    sc.validate().map_err(|source| CliError::Model {
        context: "synth scenario".into(),
        source,
    })?;
    let mut sensors = args.sensor.clone();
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
            args.from,
            args.to,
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
    let spec = SynthSpec {
        scenario: sc,
        sensors,
        rate_hz: args.rate_hz,
        noise_fraction: args.noise,
        seed: args.seed,
        search_x_m: (args.from, args.to),
        declare_noise: args.declare_noise,
    };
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
