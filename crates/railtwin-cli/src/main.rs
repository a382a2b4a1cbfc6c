//! `railtwin`: simulate a metro vehicle over a direct-fixation track with failed fasteners.

mod atomic_file;
mod bench_suite;
mod cli_error;
mod cmd_bench;
mod cmd_fmu;
mod cmd_identify;
mod cmd_paper;
mod cmd_simulate;
mod cmd_synth;
mod cmd_verify;
mod history;
mod plots;
mod runner;
mod sample;
mod scenario_file;
mod summary;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

pub use cli_error::CliError;

/// Simulate a metro vehicle running over a direct-fixation track whose rail fasteners may
/// have failed (the model of Wang, Mao & Hu 2015), reproduce the paper, verify the model.
#[derive(Debug, Parser)]
#[command(
    name = "railtwin",
    version,
    about,
    long_about = "Simulate a metro vehicle running over a direct-fixation track whose rail \
        fasteners may have failed: the vertical vehicle/track model of Wang, Mao & Hu (2015), \
        a 10-DOF vehicle on an Euler-Bernoulli rail on discrete fasteners with Hertz contact.\n\n\
        A run is described by a scenario file (TOML) whose every key carries its unit in its \
        name and defaults to the paper's value; no file at all is the paper's gamma = 1 case \
        at 80 km/h. Bad input exits with code 2 and a message naming the key, the value and \
        the allowed range; a run that fails exits with code 1.",
    after_help = "Start here:\n  \
        railtwin paper                       # reproduce the paper's Section 5 into out/paper\n  \
        railtwin simulate --out run.csv      # one run (the paper's gamma = 1 case) as CSV\n  \
        railtwin simulate --help             # scenario keys and CSV columns\n  \
        railtwin bench                       # time per step"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Check that a scenario file is valid and print the run it describes.
    Check {
        /// Scenario file (TOML). Without it, the paper's gamma = 1 case at 80 km/h.
        #[arg(long)]
        scenario: Option<std::path::PathBuf>,
    },
    /// Package the FMI 2.0 Co-Simulation FMU (default: dist/railtwin.fmu).
    Fmu(cmd_fmu::FmuArgs),
    /// Run one scenario and write its time history (CSV) and, optionally, plots.
    Simulate(cmd_simulate::SimulateArgs),
    /// Reproduce the paper's Section 5 (four cases) and compare with its numbers.
    Paper(cmd_paper::PaperArgs),
    /// Time the model's step (microseconds per step, whole-run time).
    Bench(cmd_bench::BenchArgs),
    /// Identify failed fasteners (gamma per fastener, with its std) from measured responses.
    Identify(cmd_identify::IdentifyArgs),
    /// Make synthetic measurements (and a matching experiment file) from a scenario.
    Synth(Box<cmd_synth::SynthArgs>),
    /// Run the analytic and convergence checks of the model (pass/fail table).
    Verify(cmd_verify::VerifyArgs),
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Check { scenario } => {
            let sc = scenario_file::load(scenario.as_deref())?;
            println!(
                "valid scenario: {} steps of {} s at {} km/h, {} elements per fastener spacing",
                sc.run.n_steps(),
                sc.run.dt_s,
                sc.run.speed_kmh,
                sc.track.elements_per_spacing
            );
            Ok(())
        }
        Command::Fmu(args) => cmd_fmu::run(args),
        Command::Simulate(args) => cmd_simulate::run(args),
        Command::Paper(args) => cmd_paper::run(args),
        Command::Bench(args) => cmd_bench::run(args),
        Command::Identify(args) => cmd_identify::run(args),
        Command::Synth(args) => cmd_synth::run(*args),
        Command::Verify(args) => cmd_verify::run(args),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", e.chain());
            ExitCode::from(e.exit_code())
        }
    }
}
