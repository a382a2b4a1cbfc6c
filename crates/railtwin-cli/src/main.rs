//! `railtwin`: simulate a metro vehicle over a direct-fixation track with failed fasteners.

mod cli_error;
mod cmd_fmu;
mod scenario_file;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

pub use cli_error::CliError;

/// Simulate a metro vehicle running over a direct-fixation track whose rail fasteners may
/// have failed (the model of Wang, Mao & Hu 2015), reproduce the paper, verify the model.
#[derive(Debug, Parser)]
#[command(name = "railtwin", version, about, long_about = None)]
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
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let top = e.to_string();
            eprintln!("error: {top}");
            let mut src = std::error::Error::source(&e);
            while let Some(s) = src {
                let msg = s.to_string();
                if !top.contains(&msg) {
                    eprintln!("  caused by: {msg}");
                }
                src = s.source();
            }
            ExitCode::from(e.exit_code())
        }
    }
}
