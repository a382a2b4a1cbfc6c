//! `railtwin bench`: time the model's step on the paper's gamma = 1 case (or a scenario).

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use railtwin_model::Simulation;

use crate::scenario_file;
use crate::CliError;

/// The long help of the command (also set on its subcommand in `main.rs`: clap lets the
/// subcommand's doc comment replace the long help of its arguments otherwise).
pub const LONG_ABOUT: &str =
    "Time the model on the paper's gamma = 1 case at 80 km/h (dt = 1e-4 s, one \
    element per fastener spacing, 100 m run: 45,000 steps), or on --scenario.\n\n\
    Each run builds the model (static start, timed apart) and steps it to the end of the \
    run without writing anything. Prints, per run and as the minimum and median over the \
    runs: microseconds per time step, the whole-run time and steps per second. Run it on \
    an otherwise idle machine, with a release build.";

/// Arguments of `railtwin bench`.
#[derive(Debug, Args)]
#[command(
    long_about = LONG_ABOUT,
    after_help = "Examples:\n  \
        railtwin bench\n  \
        railtwin bench --runs 10 --scenario fine-mesh.toml"
)]
pub struct BenchArgs {
    /// Number of timed runs.
    #[arg(long, value_name = "N", default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..))]
    pub runs: u32,
    /// Scenario file (TOML). Without it: the paper's gamma = 1 case at 80 km/h.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// The speed-and-scale table instead: paper case, 1 km and 10 km of track, with the
    /// moving window and with the whole rail; cost per metre; a batch of 16 runs on one core
    /// and on all cores. Takes about a minute; RAILTWIN_BENCH_MAX_DISTANCE_M=M in the
    /// environment cuts every run to M metres of travel (a quick look).
    #[arg(long, conflicts_with = "scenario")]
    pub suite: bool,
}

/// Timing of one run.
#[derive(Debug, Clone, Copy)]
struct Timing {
    build_s: f64,
    steps_s: f64,
}

/// Runs `railtwin bench`.
pub fn run(args: BenchArgs) -> Result<(), CliError> {
    if args.suite {
        return crate::bench_suite::run(args.runs);
    }
    let sc = scenario_file::load(args.scenario.as_deref())?;
    let n = sc.run.n_steps();
    if n == 0 {
        return Err(CliError::Other(
            "the scenario has no time step to time (run.distance_m = 0)".into(),
        ));
    }
    println!(
        "bench: {} steps of {} s, {} km/h, {} element(s) per fastener spacing, {} rail DOFs, {} run(s)",
        n,
        sc.run.dt_s,
        sc.run.speed_kmh,
        sc.track.elements_per_spacing,
        Simulation::new(&sc)
            .map_err(|source| CliError::Model {
                context: "scenario".into(),
                source
            })?
            .rail()
            .n_dofs(),
        args.runs
    );
    let mut timings = Vec::with_capacity(args.runs as usize);
    for i in 0..args.runs {
        let t0 = Instant::now();
        let mut sim = Simulation::new(&sc).map_err(|source| CliError::Model {
            context: "scenario".into(),
            source,
        })?;
        let build_s = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let mut iterations = 0u64;
        for _ in 0..n {
            iterations += u64::from(sim.step().map_err(CliError::RunFailed)?.iterations);
        }
        let steps_s = t1.elapsed().as_secs_f64();
        std::hint::black_box(sim.contact_force_n());
        println!(
            "  run {}: {:8.3} us/step, {:7.3} s for the run (+ {:.2} ms build), {:9.0} steps/s, {:.2} coupling iterations/step",
            i + 1,
            steps_s / n as f64 * 1e6,
            steps_s,
            build_s * 1e3,
            n as f64 / steps_s,
            iterations as f64 / n as f64
        );
        timings.push(Timing { build_s, steps_s });
    }
    let mut steps: Vec<f64> = timings.iter().map(|t| t.steps_s).collect();
    steps.sort_by(f64::total_cmp);
    let min = steps[0];
    let median = if steps.len() % 2 == 1 {
        steps[steps.len() / 2]
    } else {
        0.5 * (steps[steps.len() / 2 - 1] + steps[steps.len() / 2])
    };
    let build_min = timings
        .iter()
        .map(|t| t.build_s)
        .fold(f64::INFINITY, f64::min);
    for (what, t) in [("min", min), ("median", median)] {
        println!(
            "{what:>6}: {:8.3} us/step, {:7.3} s for the whole run ({n} steps), {:9.0} steps/s",
            t / n as f64 * 1e6,
            t,
            n as f64 / t
        );
    }
    println!(
        "model build and static start: {:.2} ms (min)",
        build_min * 1e3
    );
    Ok(())
}
