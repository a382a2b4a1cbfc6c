//! `railtwin`: simulate a metro vehicle over a direct-fixation track with failed fasteners.

/// The allocator: mimalloc keeps the megabyte buffers that every model run of a fit allocates
/// and frees for the next run, where glibc's malloc gives them back to the system and faults
/// their pages in again (the 1 km line benchmark: 1.0 million page faults and 7.5 s of
/// system time with glibc's, 66 thousand and 1.9 s with mimalloc; 20-30 % less wall time).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use railtwin_cli::{
    cmd_bench, cmd_fmu, cmd_identify, cmd_identify_line, cmd_identify_line_follow, cmd_monitor,
    cmd_paper, cmd_profile, cmd_simulate, cmd_synth, cmd_verify, scenario_file, CliError,
};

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
        at 80 km/h.\n\n\
        Exit codes, the same for every command (and for railtwin-batch): 0 success; 1 a \
        failure of the run (the coupling did not converge, the vehicle left the rail, a check \
        of verify failed, an output could not be written); 2 bad input or usage (an \
        unknown option, a bad value, an input file that is missing, unreadable or invalid). \
        The message names the file, the line and column or the key, the value and what is \
        allowed.",
    after_help = "Start here:\n  \
        railtwin paper                       # reproduce the paper's Section 5 into out/paper\n  \
        railtwin simulate --out run.csv      # one run (the paper's gamma = 1 case) as CSV\n  \
        railtwin simulate --help             # a scenario file and the CSV columns\n  \
        railtwin bench                       # time per step\n\n\
        Exit codes: 0 success, 1 the run failed, 2 bad input or usage (missing files included)."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Check that a scenario file is valid and print the run it describes.
    #[command(allow_negative_numbers = true)]
    Check {
        /// Scenario file (TOML). Without it, the paper's gamma = 1 case at 80 km/h.
        #[arg(long)]
        scenario: Option<std::path::PathBuf>,
    },
    /// Package the FMI 2.0 (or, with --fmi-version 3, FMI 3.0) Co-Simulation FMU (default: dist/railtwin.fmu).
    #[command(allow_negative_numbers = true)]
    Fmu(cmd_fmu::FmuArgs),
    /// Run one scenario and write its time history (CSV) and, optionally, plots.
    #[command(allow_negative_numbers = true, long_about = cmd_simulate::LONG_ABOUT)]
    Simulate(cmd_simulate::SimulateArgs),
    /// Reproduce the paper's Section 5 (four cases) and compare with its numbers.
    #[command(allow_negative_numbers = true, long_about = cmd_paper::LONG_ABOUT)]
    Paper(cmd_paper::PaperArgs),
    /// Write a rail profile (generated from a spectrum, or a scenario's) as CSV.
    #[command(allow_negative_numbers = true)]
    Profile(cmd_profile::ProfileArgs),
    /// Time the model's step (microseconds per step, whole-run time).
    #[command(allow_negative_numbers = true, long_about = cmd_bench::LONG_ABOUT)]
    Bench(cmd_bench::BenchArgs),
    /// Identify failed fasteners (gamma per fastener, with its std) from measured responses.
    #[command(allow_negative_numbers = true)]
    Identify(cmd_identify::IdentifyArgs),
    /// Map every fastener of a whole line from one long on-board pass, in segments.
    #[command(allow_negative_numbers = true)]
    IdentifyLine(cmd_identify_line::IdentifyLineArgs),
    /// Compare a line's fastener map with a baseline's: changes, deteriorations, work list, page.
    #[command(allow_negative_numbers = true)]
    CompareMaps(cmd_monitor::CompareMapsArgs),
    /// Write a campaign's report page (report.html) from a line's result directory.
    #[command(allow_negative_numbers = true)]
    Report(cmd_monitor::ReportArgs),
    /// Make synthetic measurements (and a matching experiment file) from a scenario.
    #[command(allow_negative_numbers = true)]
    Synth(Box<cmd_synth::SynthArgs>),
    /// Run the analytic and convergence checks of the model (pass/fail table).
    #[command(allow_negative_numbers = true)]
    Verify(cmd_verify::VerifyArgs),
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Check { scenario } => {
            let sc = scenario_file::load(scenario.as_deref())?;
            // Every check `simulate` makes before its run, so that a scenario `check`
            // accepts is one `simulate` starts.
            let context = scenario
                .as_deref()
                .map_or("the default scenario".into(), |p| p.display().to_string());
            railtwin_cli::runner::check(&sc, 0.0, &context)?;
            railtwin_model::Simulation::new(&sc).map_err(|source| CliError::Model {
                context: context.clone(),
                source,
            })?;
            let n = sc.track.elements_per_spacing;
            println!(
                "valid scenario: {} steps of {} s at {} km/h, {n} element{} per fastener spacing",
                sc.run.n_steps(),
                sc.run.dt_s,
                sc.run.speed_kmh,
                if n == 1 { "" } else { "s" }
            );
            Ok(())
        }
        Command::Fmu(args) => cmd_fmu::run(args),
        Command::Simulate(args) => cmd_simulate::run(args),
        Command::Paper(args) => cmd_paper::run(args),
        Command::Profile(args) => cmd_profile::run(args),
        Command::Bench(args) => cmd_bench::run(args),
        Command::Identify(args) => cmd_identify::run(args),
        Command::IdentifyLine(args) if args.follow => cmd_identify_line_follow::run(&args),
        Command::IdentifyLine(args) => cmd_identify_line::run(args),
        Command::CompareMaps(args) => cmd_monitor::run_compare(args),
        Command::Report(args) => cmd_monitor::run_report(args),
        Command::Synth(args) => cmd_synth::run(*args),
        Command::Verify(args) => cmd_verify::run(args),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    quiet_on_closed_stdout();
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(cli)));
    match outcome {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) => {
            eprintln!("error: {}", e.chain());
            ExitCode::from(e.exit_code())
        }
        // The reader of stdout went away (`railtwin paper | head -2`): end quietly, as
        // other Unix tools do; the unwinding has removed any half-written output.
        Err(payload) if is_closed_stdout(payload.as_ref()) => ExitCode::SUCCESS,
        Err(payload) => std::panic::resume_unwind(payload),
    }
}

/// `println!` panics when stdout is a closed pipe; this hook keeps that panic silent (no
/// message, no backtrace) and leaves every other panic to the default hook.
fn quiet_on_closed_stdout() {
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !is_closed_stdout(info.payload()) {
            default_hook(info);
        }
    }));
}

/// Whether a panic payload is the standard library's "failed printing to stdout" of a
/// broken pipe (EPIPE).
fn is_closed_stdout(payload: &(dyn std::any::Any + Send)) -> bool {
    let text = payload
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| payload.downcast_ref::<&str>().copied())
        .unwrap_or("");
    text.starts_with("failed printing to stdout") && text.contains("Broken pipe")
}
