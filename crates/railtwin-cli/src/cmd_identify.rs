//! `railtwin identify`: which fasteners have failed, and how badly, from measured responses.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressStyle};
use railtwin_identify::experiment::Place;
use railtwin_identify::{
    identify, ExperimentSet, FmuModel, ForwardModel, IdentifyError, InProcessModel, Options,
};

use crate::plots::{self, Chart, Curve};
use crate::{atomic_file, CliError};

/// Identify the invalidation factor gamma (0 healthy .. 1 no support) of every fastener of a
/// stretch of track from rail and vehicle responses measured as a train passed.
#[derive(Debug, clap::Args)]
#[command(after_long_help = EXPERIMENT_HELP)]
pub struct IdentifyArgs {
    /// Experiment file (TOML): the scenario, the measurement CSV, the sensors and the search
    /// range (see below). `railtwin synth` writes one from synthetic data.
    #[arg(long, value_name = "FILE.toml")]
    pub experiment: PathBuf,
    /// Result file (JSON): gamma and its standard deviation per fastener, detections,
    /// residual statistics, forward runs, iterations, wall time.
    #[arg(long, value_name = "FILE.json", default_value = "result.json")]
    pub out: PathBuf,
    /// Directory for plots: gamma along the track with its +-2 std band, and measured vs
    /// fitted signals (PNG).
    #[arg(long, value_name = "DIR")]
    pub plots: Option<PathBuf>,
    /// Use this FMI 2.0 co-simulation FMU as the model (a black box: finite-difference
    /// Jacobian) instead of the in-process model with exact sensitivities. With method =
    /// "field" the nuisances go in through the FMU's parameters (speed, car body mass,
    /// fastener stiffness and damping) and each fastener's support through its
    /// fastener_stiffness_factor (stiffness only); gains, offsets and clock stay here.
    #[arg(long, value_name = "FILE.fmu")]
    pub fmu: Option<PathBuf>,
    /// Print every step of the fit (rounds, fasteners added, iterations) on stderr, a line
    /// each with the elapsed time (always so when stderr is not a terminal).
    #[arg(long, short)]
    pub verbose: bool,
}

const EXPERIMENT_HELP: &str = "\
Experiment file (units: m, s, N, positive downward):

  scenario = \"scenario.toml\"      # or an inline [scenario] table (the simulate keys)

  [measurements]
  file = \"measurements.csv\"       # relative to the experiment file
  time_column = \"time_s\"          # s since the start of the run (the static start)

  [[sensors]]                      # one per measured column
  column = \"u_40\"
  quantity = \"rail_displacement\"  # rail_displacement | rail_acceleration (need x_m)
                                   # contact_force | wheelset_acceleration |
                                   # rail_deflection_under_wheel (need wheelset = 1..4)
  x_m = 40.2
  noise_sigma = 2.8e-5             # optional; else estimated from the residual

  [search]
  x_min_m = 40.2                   # the fasteners identified; all others are healthy
  x_max_m = 90.2
  threshold = 0.2                  # optional: detection threshold on gamma (sparse, full)
  method = \"sparse\"                # optional: sparse (locate then fit) | full |
                                   #   field (field data: see below)
  false_alarm_rate = 0.01          # field: P(any false detection on a healthy stretch)
  robust = true                    # field: Huber weights against spikes

  [nuisance]                       # field: what is estimated with the fasteners
  speed = true                     #   per pass: train speed (stated +-5 %)
  clock = true                     #   per pass: recorder clock offset (+-0.3 s)
  carbody_mass = true              #   per pass: car body mass (passenger load)
  gains = true                     #   per sensor: gain (each quantity's average 1)
  offsets = true                   #   per sensor: offset
  fastener_stiffness = true        #   global: nominal fastener stiffness
  fastener_damping = true          #   global: nominal fastener damping

  [[experiments]]                  # optional further passes, fitted jointly:
  run = { speed_kmh = 60.0 }       #   run keys of this pass
  measurements = { file = \"pass2.csv\", time_column = \"time_s\" }
  [[experiments.sensors]]          #   its sensors, as above

method = \"field\" is for recordings that no model reproduces exactly: every fastener may be
softer or stiffer than nominal (a healthy population whose spread is estimated), a failure
is a fastener the population does not explain (a test at false_alarm_rate), the nuisances
above are fitted jointly, missing cells (NaN or empty) are masked, samples outside the run
are left out (the overlap is fitted), dead or reversed sensors are flagged and left out,
and each of these is reported as a warning with counts.

Bad input (a missing or empty file, a missing column, a non-numeric cell, time not strictly
increasing, a sensor off the rail, an empty search range or one wider than the track, more
rail sensors than the --fmu has slots; with sparse or full also a NaN cell or a time
outside the run) exits with code 2 and names the file and the line and column or key; a
fit or forward run that fails exits with code 1. Example:
  railtwin synth --out synth && railtwin identify --experiment synth/experiment.toml";

/// The CLI's error for an identification error.
pub fn cli_error(e: IdentifyError) -> CliError {
    match e {
        IdentifyError::Io { path, source } => CliError::Io { path, source },
        IdentifyError::BadInput {
            path,
            location,
            message,
        } => CliError::BadFile {
            path,
            message: format!("{location}: {message}"),
        },
        IdentifyError::BadScenario {
            path,
            context,
            source,
        } => CliError::Model {
            context: format!("{}: {context}", path.display()),
            source,
        },
        IdentifyError::Forward { source, .. } => CliError::RunFailed(source),
        other => CliError::Other(other.to_string()),
    }
}

fn spinner() -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new_spinner();
    pb.set_style(
        ProgressStyle::with_template("{spinner} {elapsed:>4} {msg}").expect("valid template"),
    );
    pb.enable_steady_tick(Duration::from_millis(120));
    pb
}

pub fn run(args: IdentifyArgs) -> Result<(), CliError> {
    let set = ExperimentSet::load(&args.experiment).map_err(cli_error)?;
    crate::outputs::check_file("--out", &args.out)?;
    if let Some(dir) = &args.plots {
        crate::outputs::check_dir("--plots", dir)?;
    }
    let n_sensors: usize = set.experiments.iter().map(|e| e.sensors.len()).sum();
    eprintln!(
        "{}: {} pass(es), {} sensors, {} values; {} fasteners from {} to {} m",
        args.experiment.display(),
        set.experiments.len(),
        n_sensors,
        set.n_values(),
        set.candidates.len(),
        set.search.x_min_m,
        set.search.x_max_m
    );
    let model: Box<dyn ForwardModel> = match &args.fmu {
        Some(p) if !p.is_file() => {
            return Err(CliError::BadFile {
                path: p.clone(),
                message: "--fmu: no such file (build it with scripts/build-fmu.sh or railtwin fmu)"
                    .into(),
            })
        }
        Some(p) => Box::new(FmuModel::new(p, &set).map_err(cli_error)?),
        None => Box::new(InProcessModel::new(&set)),
    };
    let pb = spinner();
    let mut opts = Options::from_set(&set);
    let pb2 = pb.clone();
    // Without a terminal (a log file, cron, CI) the spinner is hidden: every message becomes a
    // line with the elapsed time, so a fit that runs for minutes is never silent.
    let lines = args.verbose || !std::io::stderr().is_terminal();
    let t0 = std::time::Instant::now();
    opts.progress = Some(Arc::new(move |m: &str| {
        if lines {
            pb2.suspend(|| eprintln!("{:7.1} s  {m}", t0.elapsed().as_secs_f64()));
        }
        pb2.set_message(m.to_string());
    }));
    let id = identify(&set, model.as_ref(), &opts);
    pb.finish_and_clear();
    let id = id.map_err(cli_error)?;
    let r = &id.result;

    let json = serde_json::to_string_pretty(r)
        .map_err(|e| CliError::Other(format!("cannot encode the result: {e}")))?;
    let mut tmp = atomic_file::temp_beside(&args.out, ".json")?;
    std::io::Write::write_all(&mut tmp, json.as_bytes()).map_err(|e| CliError::io(&args.out, e))?;
    atomic_file::persist(tmp, &args.out)?;

    print_detections(r);
    println!(
        "residual rms {:.3} (in noise sigmas), {} forward runs ({} sensitivity columns), {} iterations, {} rounds, {:.1} s",
        r.residual_rms, r.forward_runs, r.sensitivity_columns, r.iterations, r.rounds, r.wall_s
    );
    println!("result: {}", args.out.display());
    if let Some(dir) = &args.plots {
        let written = draw_plots(dir, &set, &id)?;
        println!("plots: {} files in {}", written, dir.display());
    }
    Ok(())
}

/// The detections, and for the field method the test, the nuisances and the warnings.
fn print_detections(r: &railtwin_identify::IdentifyResult) {
    let Some(f) = &r.field else {
        println!(
            "{} detection(s) (gamma > {}):",
            r.detections.len(),
            r.threshold
        );
        for d in &r.detections {
            println!(
                "  x = {:9.3} m   gamma = {:.3} +- {:.3}",
                d.x_m, d.gamma, d.gamma_std
            );
        }
        return;
    };
    let adequacy = f.adequacy.as_ref();
    let reasons: &[String] = adequacy.map_or(&[], |a| &a.reasons);
    for w in f.warnings.iter().filter(|w| !reasons.contains(w)) {
        eprintln!("warning: {w}");
    }
    for s in &f.flagged_sensors {
        eprintln!("warning: sensor {s}");
    }
    for d in &f.degeneracies {
        eprintln!("note: {d}");
    }
    println!(
        "{} detection(s) (z > {:.2}: a healthy stretch gives a false alarm with probability {}; healthy spread of support {:.3}):",
        r.detections.len(),
        f.z_threshold,
        f.false_alarm_rate,
        f.healthy_scatter
    );
    for d in &r.detections {
        let fe = r.fasteners.iter().find(|e| e.x_m == d.x_m);
        println!(
            "  x = {:9.3} m   gamma = {:.3} +- {:.3}   z = {:.1}   P(failed) = {:.3}",
            d.x_m,
            d.gamma,
            d.gamma_std,
            fe.and_then(|e| e.z).unwrap_or(f64::NAN),
            fe.and_then(|e| e.p_fail).unwrap_or(f64::NAN)
        );
    }
    println!("nuisance estimates:");
    for n in f.nuisances.iter().filter(|n| !n.name.starts_with("offset")) {
        let pass = n
            .experiment
            .map_or(String::new(), |p| format!(" (pass {})", p + 1));
        println!(
            "  {:<44} {:>14.6} +- {:<12.3e} {} (stated {}){pass}",
            n.name, n.value, n.std, n.unit, n.nominal
        );
    }
    let worst = r
        .sensors
        .iter()
        .filter_map(|s| s.misfit_ratio.map(|m| (m, s)))
        .max_by(|a, b| a.0.total_cmp(&b.0));
    if let Some((m, s)) = worst {
        let shape = s.residual_autocorrelation.map_or(String::new(), |a| {
            format!(", its residual's lag-1 autocorrelation {a:.2}")
        });
        println!(
            "largest misfit: {} at {:.2} x its noise{shape} (noise alone: 1 and about 0; a misfit near 1 with a structured residual is a model error absorbed by the nuisances)",
            s.column, m
        );
    }
    print_adequacy(adequacy);
}

/// The block "the model does not explain the data:" with each reason, and what it means
/// for the detections; one line if the model explains the data.
fn print_adequacy(a: Option<&railtwin_identify::result::Adequacy>) {
    let Some(a) = a else {
        return;
    };
    if a.model_explains_data {
        println!(
            "the model explains the data: no nuisance at a bound or far from its prior, the healthy spread as expected, the mesh correction settled, every sensor's residual noise-like"
        );
        return;
    }
    eprintln!();
    eprintln!("the model does not explain the data:");
    for r in &a.reasons {
        eprintln!("  - {r}");
    }
    if a.detections_reliable {
        eprintln!(
            "Only the discrepancy terms above fired: the fit carried the model's error in them, what is left is noise, no nuisance is at a bound or far from its prior and the healthy spread is a healthy track's, so the detections hold at the stated false-alarm rate. The nuisances' values are those of the model plus the term (an effective track and vehicle), not measurements of the real ones."
        );
    } else {
        eprintln!(
            "The fit converged, but on a model that does not reproduce these data: the misfit went into the nuisances, the healthy spread or a residual that is not noise. The test's false-alarm rate and power assume the model explains the data, so the detections above (and the fasteners not detected) are less reliable than the stated rate says: check the model (track, vehicle, sensors) before acting on them."
        );
        if !a.suggestions.is_empty() {
            eprintln!("What to try:");
            for s in &a.suggestions {
                eprintln!("  - {s}");
            }
        }
    }
}

/// Most signals plotted (measured vs fitted), in file order.
const MAX_SIGNAL_PLOTS: usize = 40;

/// The curves of the estimate's plot: the +-2 std band and the level first, the estimate
/// last, so that it is drawn on top and not hidden under its band where the std is small.
fn estimate_curves<'a>(
    name: &str,
    estimate: &'a [(f64, f64)],
    hi: &'a [(f64, f64)],
    lo: &'a [(f64, f64)],
    level: &'a [(f64, f64)],
    level_label: String,
) -> Vec<Curve<'a>> {
    vec![
        Curve {
            label: format!("{name} + 2 std"),
            points: hi,
        },
        Curve {
            label: format!("{name} - 2 std"),
            points: lo,
        },
        Curve {
            label: level_label,
            points: level,
        },
        Curve {
            label: name.into(),
            points: estimate,
        },
    ]
}

fn draw_plots(
    dir: &std::path::Path,
    set: &ExperimentSet,
    id: &railtwin_identify::Identification,
) -> Result<usize, CliError> {
    std::fs::create_dir_all(dir).map_err(|e| CliError::io(dir, e))?;
    let f = &id.result.fasteners;
    let (x0, x1) = (set.search.x_min_m, set.search.x_max_m);
    // the field method: the support (1 = nominal) with its band, detections marked; the
    // others: gamma with its band and the threshold
    let field = id.result.field.is_some();
    let value = |e: &railtwin_identify::identify::FastenerEstimate| {
        if field {
            (
                e.support.unwrap_or(f64::NAN),
                e.support_std.unwrap_or(f64::NAN),
            )
        } else {
            (e.gamma, e.gamma_std)
        }
    };
    let g: Vec<(f64, f64)> = f.iter().map(|e| (e.x_m, value(e).0)).collect();
    let hi: Vec<(f64, f64)> = f
        .iter()
        .map(|e| (e.x_m, (value(e).0 + 2.0 * value(e).1).min(2.5)))
        .collect();
    let lo: Vec<(f64, f64)> = f
        .iter()
        .map(|e| (e.x_m, (value(e).0 - 2.0 * value(e).1).max(-0.5)))
        .collect();
    let (name, file, title, y_label, level, level_label) = if field {
        (
            "support",
            "support.png",
            "Fastener support along the track (1 = nominal)",
            "support (-)",
            1.0,
            "nominal".to_string(),
        )
    } else {
        (
            "gamma",
            "gamma.png",
            "Invalidation factor along the track",
            "gamma (-)",
            id.result.threshold,
            format!("threshold {}", id.result.threshold),
        )
    };
    let thr = [(x0, level), (x1, level)];
    // a detection: a vertical line at its fastener
    let detected: Vec<[(f64, f64); 2]> = id
        .result
        .detections
        .iter()
        .map(|d| [(d.x_m, -0.2), (d.x_m, 1.6)])
        .collect();
    let mut curves = estimate_curves(name, &g, &hi, &lo, &thr, level_label);
    if field {
        for (d, pts) in id.result.detections.iter().zip(&detected) {
            curves.push(Curve {
                label: format!("detected at {:.3} m", d.x_m),
                points: pts,
            });
        }
    }
    plots::draw(
        &dir.join(file),
        &Chart {
            title: format!("{title} ({} fasteners)", f.len()),
            x_label: "x (m)",
            y_label,
            curves,
        },
    )?;
    let mut written = 1;
    let mut offset = 0;
    for (ei, e) in set.experiments.iter().enumerate() {
        for s in &e.sensors {
            let n = e.times_s.len();
            if written <= MAX_SIGNAL_PLOTS {
                let meas: Vec<(f64, f64)> = (0..n)
                    .map(|k| (e.times_s[k], id.measured[offset + k]))
                    .filter(|p| p.1.is_finite())
                    .collect();
                let fit: Vec<(f64, f64)> = (0..n)
                    .map(|k| (e.times_s[k], id.fitted[offset + k]))
                    .filter(|p| p.1.is_finite())
                    .collect();
                let place = match s.place {
                    Place::Rail { x_m } => format!("x = {x_m} m"),
                    Place::Wheelset(w) => format!("wheelset {}", w + 1),
                };
                let safe: String = s
                    .column
                    .chars()
                    .map(|c| {
                        if c.is_ascii_alphanumeric() || c == '.' || c == '-' {
                            c
                        } else {
                            '_'
                        }
                    })
                    .collect();
                let y_label = format!("{} ({})", s.quantity.name(), s.quantity.unit());
                plots::draw(
                    &dir.join(format!("fit_{ei}_{safe}.png")),
                    &Chart {
                        title: format!("pass {}: {} at {place}", ei + 1, s.column),
                        x_label: "t (s)",
                        y_label: &y_label,
                        curves: vec![
                            Curve {
                                label: "measured".into(),
                                points: &meas,
                            },
                            Curve {
                                label: "fitted".into(),
                                points: &fit,
                            },
                        ],
                    },
                )?;
                written += 1;
            }
            offset += n;
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_estimate_is_drawn_over_its_band() {
        let g = [(0.0, 0.5), (1.0, 0.51)];
        let hi = [(0.0, 0.51), (1.0, 0.52)];
        let lo = [(0.0, 0.49), (1.0, 0.50)];
        let thr = [(0.0, 0.3), (1.0, 0.3)];
        let c = super::estimate_curves("gamma", &g, &hi, &lo, &thr, "threshold".into());
        let last = c.last().unwrap();
        assert_eq!(last.label, "gamma");
        assert_eq!(last.points, &g[..]);
        assert_eq!(c.len(), 4);
    }
}
