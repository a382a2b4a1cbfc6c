//! Running one scenario to its end: the loop shared by `simulate` and `paper` (the CSV
//! writer, the summary, the plot traces and the progress bar are all fed from here).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use railtwin_model::{Scenario, Simulation};

use crate::history::{self, HistoryArrays, HistoryCsv};
use crate::plots::{FinishedTraces, Traces};
use crate::sample::Sample;
use crate::summary::RunSummary;
use crate::CliError;

/// Steps between two updates of the progress bar.
const PROGRESS_EVERY: u64 = 1000;

/// What a run writes besides its summary.
pub struct RunOptions<'a> {
    /// Where the scenario came from (a file name, a paper case), for messages.
    pub context: &'a str,
    /// Time-history CSV to write (through a temporary file), if any.
    pub csv: Option<&'a Path>,
    /// Distance the vehicle travels before the summary counts time points, m (0: the whole
    /// run; see [`RunSummary`]). The CSV and the plots always hold the whole run.
    pub settle_m: f64,
    /// Whether to keep decimated traces for plots.
    pub traces: bool,
    /// Whether to keep the time history in memory (the CSV's rows, in [`RunOutput::arrays`]).
    pub arrays: bool,
    /// Progress bar to advance (hidden when stderr is not a terminal).
    pub progress: ProgressBar,
}

/// The results of a finished run.
pub struct RunOutput {
    /// Extremes over the run.
    pub summary: RunSummary,
    /// Traces for plots, if asked for.
    pub traces: Option<FinishedTraces>,
    /// The CSV written, if any.
    pub csv: Option<PathBuf>,
    /// The time history in memory, if asked for.
    pub arrays: Option<HistoryArrays>,
    /// Wall-clock time of the run (model build, steps and CSV), s.
    pub wall_s: f64,
}

/// A progress bar of `len` steps on stderr, or a hidden one when stderr is not a terminal.
pub fn progress_bar(len: u64, prefix: &str) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(len);
    pb.set_style(
        ProgressStyle::with_template(
            "{prefix:>22} [{bar:40}] {percent:>3}% {human_pos}/{human_len} steps, {elapsed} (eta {eta})",
        )
        .expect("valid progress template")
        .progress_chars("=> "),
    );
    pb.set_prefix(prefix.to_string());
    pb
}

/// Checks the `--settle-m` option against the run: a finite distance, `0 <= M < distance_m`.
pub fn check_settle(settle_m: f64, sc: &Scenario) -> Result<(), CliError> {
    if settle_m.is_finite()
        && settle_m >= 0.0
        && settle_m < sc.run.distance_m.max(f64::MIN_POSITIVE)
    {
        return Ok(());
    }
    Err(CliError::Model {
        context: "command line".into(),
        source: railtwin_model::ModelError::InvalidParameter {
            key: "--settle-m".into(),
            value: format!("{settle_m}"),
            allowed: format!(
                "0 <= M < run.distance_m = {} m (M metres of travel left out of the extremes)",
                sc.run.distance_m
            ),
        },
    })
}

/// The checks of [`run`] that need no model: `--settle-m` and unique CSV columns. Commands
/// call it before creating any output directory.
pub fn check(sc: &Scenario, settle_m: f64, context: &str) -> Result<(), CliError> {
    check_settle(settle_m, sc)?;
    history::check_unique_columns(sc).map_err(|source| CliError::Model {
        context: context.to_string(),
        source,
    })
}

/// Builds the model of `sc` (an invalid scenario is bad input, exit 2) and runs it to its end
/// (a failure while stepping is a failed run, exit 1). On failure no CSV is left behind.
pub fn run(sc: &Scenario, opts: RunOptions) -> Result<RunOutput, CliError> {
    let t0 = Instant::now();
    let bad_input = |source| CliError::Model {
        context: opts.context.to_string(),
        source,
    };
    check(sc, opts.settle_m, opts.context)?;
    let mut sim = Simulation::new(sc).map_err(bad_input)?;
    let n_steps = sc.run.n_steps();
    let mut csv = match opts.csv {
        Some(p) => Some(HistoryCsv::create(p, sc)?),
        None => None,
    };
    let mut sample = Sample::new(sc);
    sample.read(&sim);
    let mut summary = RunSummary::new(&sample, opts.settle_m);
    let mut traces = opts.traces.then(|| Traces::new(&sample, n_steps));
    if let Some(t) = traces.as_mut() {
        t.push(&sample);
    }
    if let Some(w) = csv.as_mut() {
        w.write(&sample)?;
    }
    let mut arrays = opts.arrays.then(|| HistoryArrays::new(sc));
    if let Some(a) = arrays.as_mut() {
        a.push(&sample);
    }
    let pb = opts.progress;
    pb.set_length(n_steps);
    for step in 1..=n_steps {
        let info = sim.step().map_err(CliError::RunFailed)?;
        summary.count_step(info.iterations);
        sample.read(&sim);
        summary.observe(&sample);
        if let Some(t) = traces.as_mut() {
            t.push(&sample);
        }
        if let Some(w) = csv.as_mut() {
            if w.wants(step) || step == n_steps {
                w.write(&sample)?;
            }
        }
        if let Some(a) = arrays.as_mut() {
            if a.wants(step) || step == n_steps {
                a.push(&sample);
            }
        }
        if step.is_multiple_of(PROGRESS_EVERY) {
            pb.set_position(step);
        }
    }
    let csv = csv.map(HistoryCsv::finish).transpose()?;
    pb.finish();
    if let Some(w) = implausible_result(sc, &summary) {
        pb.suspend(|| eprintln!("warning: {}: {w}", opts.context));
    }
    Ok(RunOutput {
        summary,
        traces: traces.map(Traces::finish),
        csv,
        arrays,
        wall_s: t0.elapsed().as_secs_f64(),
    })
}

/// A run's results beyond what any track and vehicle in contact show: a contact force above
/// [`MAX_FORCE_OVER_STATIC`] times the static wheel load (a profile in the wrong unit, a
/// stiffness or mass off by orders of magnitude). The run is not wrong in its own terms, so
/// this is a warning, naming the value and the bound.
pub fn implausible_result(sc: &Scenario, s: &RunSummary) -> Option<String> {
    let v = &sc.vehicle;
    let static_n = (v.carbody_mass_kg + 2.0 * v.bogie_mass_kg + 4.0 * v.wheelset_mass_kg)
        * sc.run.gravity_m_s2
        / 4.0;
    let f = s.contact_force_max_n;
    (f > MAX_FORCE_OVER_STATIC * static_n).then(|| {
        format!(
            "the largest contact force, {:.1} kN, is {:.0} times the static wheel load \
             ({:.2} kN); wheel/rail forces in service stay within a few times it: check the \
             rail profile's unit (m) and the stiffnesses and masses",
            f * 1e-3,
            f / static_n,
            static_n * 1e-3
        )
    })
}

/// See [`implausible_result`].
pub const MAX_FORCE_OVER_STATIC: f64 = 10.0;

/// Peak resident memory of this process so far (Linux `VmHWM`), MB; `None` elsewhere.
pub fn peak_memory_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}
