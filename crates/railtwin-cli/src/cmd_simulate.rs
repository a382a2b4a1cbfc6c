//! `railtwin simulate`: run one scenario, write its time history (CSV) and, if asked, plots.

use std::path::{Path, PathBuf};

use clap::Args;

use crate::history;
use crate::plots::{self, Chart, Curve, FinishedTraces};
use crate::runner::{self, RunOptions};
use crate::scenario_file;
use crate::summary::RunSummary;
use crate::CliError;

/// The long help of the command (also set on its subcommand in `main.rs`: clap lets the
/// subcommand's doc comment replace the long help of its arguments otherwise).
pub const LONG_ABOUT: &str = "Run one scenario and write its time history as CSV.\n\n\
    The scenario is a TOML file whose every key has its unit in its name and whose every \
    default is the paper's value: without --scenario (or with an empty file) the run is \
    the paper's gamma = 1 case at 80 km/h (fastener at x = 65.2 m fully failed, 100 m run, \
    dt = 1e-4 s, one beam element per fastener spacing).\n\n\
    The CSV has one row at t = 0 (static equilibrium), one every output.every_n_steps \
    steps and one at the last step, with the columns: time_s, x_front_m, contact_force_w1_n..contact_force_w4_n, \
    carbody_z_m, carbody_pitch_rad, carbody_acc_m_s2, bogie1_z_m, bogie1_pitch_rad, \
    bogie2_z_m, bogie2_pitch_rad, wheelset1_z_m..wheelset4_z_m, rail_u_w1_m..rail_u_w4_m \
    (rail under each wheel), rail_u_x<pos>_m (each sensor of output.rail_sensors_x_m), \
    rail_u_ff_x<pos>_m (each failed fastener), iterations (coupling iterations of the \
    step). Displacements are positive downward, pitch positive front-down. Floats are \
    written at full round-trip precision.\n\n\
    Exit codes: 0 success, 2 bad input (the message names the file, the key, the value \
    and the allowed range), 1 a run that failed (coupling not converged, vehicle off the \
    rail). On failure no output file is left behind (an existing one is kept as it was).";

/// Arguments of `railtwin simulate`.
#[derive(Debug, Args)]
#[command(
    long_about = LONG_ABOUT,
    after_help = "Examples:\n  \
        railtwin simulate                                  # paper case gamma = 1, 80 km/h -> run.csv\n  \
        railtwin simulate --scenario my.toml --out out/my.csv --plots out/plots\n\n\
        A scenario file (any key left out keeps the paper's value):\n  \
        [run]\n  speed_kmh = 62.0\n  distance_m = 100.0          # the vehicle passes the failed fastener\n  \
        [[track.failed_fasteners]]\n  x_m = 65.2\n  gamma = 0.5\n  \
        [output]\n  every_n_steps = 10\n  rail_sensors_x_m = [60.2, 65.2]   # a healthy and the failed fastener\n  \
        # [irregularity]             # a vertical rail profile (none: the paper's smooth rail)\n  \
        # file = \"profile.csv\"       # header x_m,z_m (m, downward positive), beside the scenario\n  \
        # spectrum = \"german-low\"    # or generated: german-low|german-high|fra-4|fra-5|fra-6, seed = N\n\n\
        Load the CSV with pandas: pandas.read_csv(\"run.csv\")"
)]
pub struct SimulateArgs {
    /// Scenario file (TOML). Without it: the paper's gamma = 1 case at 80 km/h. Give it
    /// several times to run a batch in parallel (one CSV per scenario in --out-dir).
    #[arg(long, value_name = "FILE")]
    pub scenario: Vec<PathBuf>,
    /// Time-history CSV to write (its directory is created if missing); one scenario only
    /// [default: run.csv].
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// With several --scenario: the directory of the CSVs, one `<scenario file stem>.csv`
    /// each [default: out/batch].
    #[arg(long, value_name = "DIR")]
    pub out_dir: Option<PathBuf>,
    /// With several --scenario: how many runs at once (default: one per core).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub jobs: Option<u32>,
    /// Also draw PNG plots into this directory: contact force vs position, rail displacement
    /// vs time (at each sensor and failed fastener), car body acceleration vs time.
    #[arg(long, value_name = "DIR")]
    pub plots: Option<PathBuf>,
    /// Leave the first M metres of travel out of the printed extremes (the start-up transient
    /// from the static start); the CSV always holds the whole run.
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub settle_m: f64,
}

/// Runs `railtwin simulate`.
pub fn run(args: SimulateArgs) -> Result<(), CliError> {
    check_options(&args)?;
    if args.scenario.len() > 1 {
        return run_batch(&args);
    }
    let out_csv = args.out.clone().unwrap_or_else(|| PathBuf::from("run.csv"));
    let scenario = args.scenario.first();
    let sc = scenario_file::load(scenario.map(PathBuf::as_path))?;
    let context = match scenario {
        Some(p) => p.display().to_string(),
        None => "the default scenario".to_string(),
    };
    runner::check(&sc, args.settle_m, &context)?;
    // Fail before the run, not after it, if an output cannot be written.
    crate::outputs::check_file("--out", &out_csv)?;
    if let Some(dir) = &args.plots {
        crate::outputs::check_dir("--plots", dir)?;
    }
    let pb = runner::progress_bar(sc.run.n_steps(), "simulate");
    let out = runner::run(
        &sc,
        RunOptions {
            context: &context,
            settle_m: args.settle_m,
            csv: Some(&out_csv),
            traces: args.plots.is_some(),
            arrays: false,
            progress: pb,
        },
    )?;
    let every = u64::from(sc.output.every_n_steps);
    let steps = out.summary.steps;
    // t = 0, every `every` steps, and the last step if it is not one of those
    let rows = steps / every + 1 + u64::from(steps % every != 0);
    println!(
        "wrote {} ({} rows of {} columns, {} steps of {} s in {:.2} s)",
        out.csv.as_deref().unwrap_or(&out_csv).display(),
        rows,
        history::columns(&sc).len(),
        out.summary.steps,
        sc.run.dt_s,
        out.wall_s
    );
    print_summary(&out.summary);
    if let Some(mb) = runner::peak_memory_mb() {
        println!("peak memory: {mb:.1} MB");
    }
    if let (Some(dir), Some(tr)) = (args.plots.as_deref(), out.traces.as_ref()) {
        for p in draw_plots(dir, tr, &out.summary)? {
            println!("wrote {}", p.display());
        }
    }
    Ok(())
}

/// Several scenarios in parallel: every file is read and checked before any run starts (bad
/// input: exit 2, nothing written); each run writes its own CSV; a failed run is reported
/// and does not stop the others (exit 1 at the end if any failed).
fn run_batch(args: &SimulateArgs) -> Result<(), CliError> {
    use rayon::prelude::*;
    let out_dir = args
        .out_dir
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/batch"));
    let mut jobs = Vec::with_capacity(args.scenario.len());
    for path in &args.scenario {
        let sc = scenario_file::load(Some(path))?;
        let context = path.display().to_string();
        runner::check(&sc, args.settle_m, &context)?;
        let stem = path
            .file_stem()
            .map_or_else(|| "run".to_string(), |s| s.to_string_lossy().into_owned());
        jobs.push((sc, context, out_dir.join(format!("{stem}.csv"))));
    }
    for (i, (_, _, csv)) in jobs.iter().enumerate() {
        if let Some(j) = jobs[..i].iter().position(|(_, _, c)| c == csv) {
            return Err(CliError::BadFile {
                path: args.scenario[i].clone(),
                message: format!(
                    "its CSV {} would overwrite that of {} (scenario files need distinct names)",
                    csv.display(),
                    args.scenario[j].display()
                ),
            });
        }
    }
    crate::outputs::check_dir("--out-dir", &out_dir)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.map_or(0, |j| j as usize))
        .build()
        .map_err(|e| CliError::Other(format!("cannot start the worker threads: {e}")))?;
    let t0 = std::time::Instant::now();
    let results: Vec<Result<runner::RunOutput, CliError>> = pool.install(|| {
        jobs.par_iter()
            .map(|(sc, context, csv)| {
                runner::run(
                    sc,
                    RunOptions {
                        context,
                        settle_m: args.settle_m,
                        csv: Some(csv),
                        traces: false,
                        arrays: false,
                        progress: indicatif::ProgressBar::hidden(),
                    },
                )
            })
            .collect()
    });
    let mut failed = 0;
    for ((_, context, csv), r) in jobs.iter().zip(&results) {
        match r {
            Ok(out) => println!(
                "{context}: wrote {} ({} steps in {:.2} s); max contact force {:.3} kN",
                csv.display(),
                out.summary.steps,
                out.wall_s,
                out.summary.contact_force_max_n * 1e-3
            ),
            Err(e) => {
                failed += 1;
                eprintln!("{context}: FAILED: {}", e.chain());
            }
        }
    }
    println!(
        "batch: {} runs, {failed} failed, {:.2} s wall time on {} thread(s)",
        jobs.len(),
        t0.elapsed().as_secs_f64(),
        pool.current_num_threads()
    );
    if failed > 0 {
        return Err(CliError::Other(format!(
            "{failed} of {} runs failed",
            jobs.len()
        )));
    }
    Ok(())
}

/// The options that belong to one run or to a batch, not both: an option the chosen mode
/// would ignore is a usage error (exit 2) naming it.
fn check_options(args: &SimulateArgs) -> Result<(), CliError> {
    let n = args.scenario.len();
    if n > 1 {
        let batch_ignores = [
            ("--out", args.out.is_some()),
            ("--plots", args.plots.is_some()),
        ];
        for (option, given) in batch_ignores {
            if given {
                return Err(CliError::usage(
                    option,
                    format!(
                        "is for one scenario; a batch of {n} --scenario files writes one CSV \
                         each into --out-dir (default out/batch) and draws no plots"
                    ),
                ));
            }
        }
    } else {
        let single_ignores = [
            ("--out-dir", args.out_dir.is_some()),
            ("--jobs", args.jobs.is_some()),
        ];
        for (option, given) in single_ignores {
            if given {
                return Err(CliError::usage(
                    option,
                    "is for a batch of two or more --scenario files; one scenario writes \
                     --out (default run.csv)",
                ));
            }
        }
    }
    Ok(())
}

/// Prints the extremes of a run, one per line, with units.
pub fn print_summary(s: &RunSummary) {
    println!(
        "contact force: wheelset 1 {:.3} - {:.3} kN; all wheelsets {:.3} - {:.3} kN",
        s.contact_force_w1_min_n * 1e-3,
        s.contact_force_w1_max_n * 1e-3,
        s.contact_force_min_n * 1e-3,
        s.contact_force_max_n * 1e-3
    );
    println!(
        "max |car body acceleration|: {:.5e} m/s^2 at t = {:.4} s",
        s.carbody_acc_max_m_s2, s.carbody_acc_max_time_s
    );
    for &(x, u) in &s.rail_u_failed_max_m {
        println!(
            "max rail displacement at failed fastener x = {x} m: {:.4} mm",
            u * 1e3
        );
    }
    for &(x, u) in &s.rail_u_sensor_max_m {
        println!(
            "max rail displacement at sensor x = {x} m: {:.4} mm",
            u * 1e3
        );
    }
    println!(
        "coupling iterations per step: mean {:.2}, max {}",
        s.iterations_mean(),
        s.iterations_max
    );
}

fn draw_plots(dir: &Path, tr: &FinishedTraces, s: &RunSummary) -> Result<Vec<PathBuf>, CliError> {
    let mut written = Vec::new();
    let forces = Chart {
        title: "Wheel/rail contact force".into(),
        x_label: "position of the wheelset x (m)",
        y_label: "contact force (kN)",
        curves: tr
            .contact_force_kn_vs_x
            .iter()
            .enumerate()
            .map(|(j, p)| Curve {
                label: format!("wheelset {}", j + 1),
                points: p,
            })
            .collect(),
    };
    written.push(plots::draw(&dir.join("contact_force.png"), &forces)?);
    let mut curves: Vec<Curve> = s
        .rail_u_failed_max_m
        .iter()
        .zip(&tr.rail_u_failed_mm_vs_t)
        .map(|(&(x, _), p)| Curve {
            label: format!("failed fastener x = {x} m"),
            points: p,
        })
        .collect();
    curves.extend(
        s.rail_u_sensor_max_m
            .iter()
            .zip(&tr.rail_u_sensor_mm_vs_t)
            .map(|(&(x, _), p)| Curve {
                label: format!("sensor x = {x} m"),
                points: p,
            }),
    );
    if curves.is_empty() {
        eprintln!(
            "note: no rail displacement plot (the scenario has no failed fastener and no \
             output.rail_sensors_x_m)"
        );
    } else {
        let rail = Chart {
            title: "Rail displacement".into(),
            x_label: "time (s)",
            y_label: "rail displacement, downward + (mm)",
            curves,
        };
        written.push(plots::draw(&dir.join("rail_displacement.png"), &rail)?);
    }
    let acc = Chart {
        title: "Car body vertical acceleration".into(),
        x_label: "time (s)",
        y_label: "acceleration (m/s^2)",
        curves: vec![Curve {
            label: String::new(),
            points: &tr.carbody_acc_vs_t,
        }],
    };
    written.push(plots::draw(&dir.join("carbody_acceleration.png"), &acc)?);
    Ok(written)
}
