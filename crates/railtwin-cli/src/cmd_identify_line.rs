//! `railtwin identify-line`: the fastener map of a whole line from one long on-board record,
//! in segments of constant cost fitted on the local cores.

use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use railtwin_identify::line::{
    self, LineObserver, LineResult, LineSettings, PilotPlacement, SegmentOutcome, SegmentPlan,
};
use railtwin_identify::line_fuse;
use railtwin_identify::line_store::SegmentStore;
use railtwin_identify::{ExperimentSet, Method, Options};

use crate::cmd_identify::cli_error;
use crate::plots::{self, Chart, Curve};
use crate::CliError;

/// Map every fastener of a line from one on-board pass (wheelset signals over kilometres):
/// the record is cut into overlapping segments whose cost does not depend on the line's
/// length, the pass's nuisances are estimated on a few pilot segments and shared, every
/// segment is fitted with the field method on the local cores, and the map is stitched.
#[derive(Debug, clap::Args)]
#[command(after_long_help = LINE_HELP)]
pub struct IdentifyLineArgs {
    /// Experiment file (TOML) of one on-board pass over the line, as for `railtwin
    /// identify` (its [search] range is the line's fasteners; `method` is taken as "field").
    /// Repeat it for several passes over the same line (other trains, speeds, days): each
    /// pass is mapped on its own into DIR/pass_K, with its own nuisances, and the maps are
    /// fused into DIR (each fastener's estimates combined by their precisions).
    #[arg(long, value_name = "FILE.toml", required = true)]
    pub experiment: Vec<PathBuf>,
    /// Output directory: fasteners.csv, segments.csv, summary.json, map.png and a zoom
    /// on each detection (detection_K_XXm.png).
    #[arg(long, value_name = "DIR", default_value = "line")]
    pub out: PathBuf,
    /// Length of a segment's core (the fasteners it reports), m.
    #[arg(long, value_name = "M", default_value_t = LineSettings::default().segment_m)]
    pub segment_m: f64,
    /// Fasteners fitted beyond each end of a core (shared with the neighbour), m.
    #[arg(long, value_name = "M", default_value_t = LineSettings::default().overlap_m)]
    pub overlap_m: f64,
    /// Vehicle travel before a segment's first fastener whose data are not fitted (the
    /// model's static start settles), m.
    #[arg(long, value_name = "M", default_value_t = LineSettings::default().lead_in_m)]
    pub lead_in_m: f64,
    /// Segments on which the pass's nuisances (speed, car body mass, gains, offsets, nominal
    /// fastener stiffness and damping) are estimated (their fits are kept as their
    /// segments'); 0 keeps the stated values. Every segment fits its own clock offset.
    #[arg(long, value_name = "N", default_value_t = LineSettings::default().pilot_segments)]
    pub pilot_segments: usize,
    /// Test at this false-alarm rate per km of line (expected false detections per km of
    /// healthy line, 0 < R < 1): the threshold is that of one km's fasteners, the same on
    /// every line whatever its length. Default: [search] false_alarm_rate is the
    /// probability of any false detection on the whole map (its threshold grows with the
    /// line's length).
    #[arg(long, value_name = "R")]
    pub false_alarm_rate_per_km: Option<f64>,
    /// Where the pilot segments are: `spread` along the line (default without --follow) or
    /// the `first` segments (the default and the only choice with --follow; a batch run
    /// with `first` gives the map --follow gives of the finished record, bit for bit).
    #[arg(long, value_name = "spread|first")]
    pub pilots: Option<String>,
    /// Follow a record that grows while the train runs (rows appended to the measurements
    /// CSV): each segment is fitted once the record covers it and written at once to
    /// DIR/segments/segment_NNNN.json, with fasteners.csv rewritten; the run ends when
    /// `<measurements file>.end` exists or the record has not grown for
    /// --follow-timeout-s. Started again on the same record and DIR after a stop, it takes
    /// each segment already done (once the record covers it again) instead of fitting it.
    #[arg(long)]
    pub follow: bool,
    /// With --follow: the record has ended once it has not grown for this long, s.
    #[arg(long, value_name = "S", default_value_t = 30.0)]
    pub follow_timeout_s: f64,
    /// Fit every segment again: without it, a run into an output directory that holds the
    /// segments of an earlier run of the same inputs (DIR/segments, written as each
    /// segment ends) reuses them, so a stopped run resumes where it was.
    #[arg(long)]
    pub fresh: bool,
    /// Segments fitted at once (default: the number of cores).
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Skip the plots.
    #[arg(long)]
    pub no_plots: bool,
}

const LINE_HELP: &str = "\
The experiment file is that of `railtwin identify` with on-board sensors only (wheelset =
1..4: contact_force, wheelset_acceleration, rail_deflection_under_wheel) and one pass; the
record's time is the model's (0 when the front wheelset is at run.x_front_start_m). A
rail profile ([irregularity] in the scenario) is given to every segment: give the measured
one if there is one (without it the response to the rail's irregularity is fitted as
fastener scatter, and the map loses most of its power: see the README).

Outputs (DIR):
  fasteners.csv   x_m, segment, support (1 = nominal), support_std, gamma, gamma_std, z,
                  p_fail, detected: one row per fastener (pandas.read_csv reads it)
  segments.csv    per segment: its core, detections, healthy spread, runs, wall time,
                  whether the model explains its data and its detections hold, and the
                  error of a segment that failed (its fasteners are then missing)
  summary.json    detections, detections per 100 m, the pass's nuisances with their
                  standard deviations, totals, warnings
  map.png         support along the line (km) with its +-2 std band and the detections
  detection_*.png support within 15 m of each detection
  segments/       each finished segment (segment_NNNN.json; a pilot's fit, which gives
                  the pass's nuisances before its segment is fitted again with them:
                  pilot_NNNN.json), written as it ends: run the same command again after a
                  stop and it resumes (--fresh: from nothing)

Several passes of the same line (--experiment repeated: other trains, speeds, days): each
pass is mapped into DIR/pass_K with its own nuisances, and DIR holds the fused map (each
fastener's estimates from the passes combined by their precisions) and passes.csv. More
passes shrink each fastener's std as 1/sqrt(N); the healthy fasteners' own spread stays in
the test (compare campaigns with `railtwin compare-maps` to cancel it).

A healthy line gives a false detection with probability false_alarm_rate ([search],
default 0.01): each segment tests its fasteners at that rate times its share of them, and
the threshold grows with the line's length (z 4.37 on 1 km, 4.52 on 2 km at 0.625 m).
With --false-alarm-rate-per-km R the threshold is that of one km's fasteners at R (4.37
at R = 0.01), the same on every line: a healthy line gives R x length (km) false
detections on average. Per line: one decision on the whole map (a short line, an
acceptance check). Per km: maps of long lines, comparable between lines, the crews'
workload planned per km. summary.json's `test` states the rate used and the threshold.

Example (a 200 m line, two failures):
  railtwin synth --line-m 200 --failed 80.2:1 --failed 150.2:0.6 \\
    --data-elements-per-spacing 4 --scatter-cov 0.1 --spectrum german-low --out line200
  railtwin identify-line --experiment line200/experiment.toml --out line200/map";

/// Progress: a bar over the segments and a line per running segment.
pub(crate) struct Bars {
    multi: MultiProgress,
    pub(crate) all: ProgressBar,
    /// The spinner of each running segment, by (pilot, index).
    running: Mutex<HashMap<(bool, usize), ProgressBar>>,
    t0: Instant,
    visible: bool,
}

impl Bars {
    pub(crate) fn new(n: usize) -> Self {
        let visible = std::io::stderr().is_terminal();
        let multi = MultiProgress::new();
        let all = if visible {
            multi.add(ProgressBar::new(n as u64))
        } else {
            ProgressBar::hidden()
        };
        all.set_style(
            ProgressStyle::with_template("{elapsed:>4} [{bar:30}] {pos}/{len} segments {msg}")
                .expect("valid template")
                .progress_chars("=> "),
        );
        Self {
            multi,
            all,
            running: Mutex::new(HashMap::new()),
            t0: Instant::now(),
            visible,
        }
    }
}

impl Bars {
    /// A segment's line above the bars (or in the log), and one more segment done.
    fn ended(&self, line: String) {
        if self.visible {
            self.multi.suspend(|| eprintln!("{line}"));
        } else {
            eprintln!("{:7.1} s  {line}", self.t0.elapsed().as_secs_f64());
        }
        self.all.inc(1);
    }
}

impl LineObserver for Bars {
    fn started(&self, plan: &SegmentPlan, pilot: bool, opts: &mut Options) {
        let name = format!(
            // the same numbers as the segment's summary line when it is done
            "{} {} ({:.1} .. {:.1} m)",
            if pilot { "pilot" } else { "segment" },
            plan.index,
            plan.core_from_m,
            plan.core_to_m
        );
        if !self.visible {
            eprintln!("{:7.1} s  {name} started", self.t0.elapsed().as_secs_f64());
            return;
        }
        let pb = self.multi.add(ProgressBar::new_spinner());
        pb.set_style(
            ProgressStyle::with_template("  {spinner} {elapsed:>4} {prefix}: {wide_msg}")
                .expect("valid template"),
        );
        pb.set_prefix(name);
        pb.enable_steady_tick(Duration::from_millis(200));
        let pb2 = pb.clone();
        opts.progress = Some(Arc::new(move |m: &str| pb2.set_message(m.to_string())));
        if let Ok(mut r) = self.running.lock() {
            r.insert((pilot, plan.index), pb);
        }
    }

    fn done(&self, o: &SegmentOutcome, pilot: bool) {
        if let Some(pb) = self
            .running
            .lock()
            .ok()
            .and_then(|mut r| r.remove(&(pilot, o.plan.index)))
        {
            pb.finish_and_clear();
            self.multi.remove(&pb);
        }
        self.ended(o.summary_line(pilot));
    }

    fn reused(&self, o: &SegmentOutcome, pilot: bool) {
        self.ended(format!("{} (reused)", o.summary_line(pilot)));
    }
}

/// The line's settings from the command line (checked).
pub(crate) fn settings(args: &IdentifyLineArgs) -> Result<LineSettings, CliError> {
    check_rate_per_km(args.false_alarm_rate_per_km)?;
    Ok(LineSettings {
        segment_m: args.segment_m,
        overlap_m: args.overlap_m,
        lead_in_m: args.lead_in_m,
        pilot_segments: args.pilot_segments,
        false_alarm_rate_per_km: args.false_alarm_rate_per_km,
        pilot_placement: pilot_placement(args.pilots.as_deref(), args.follow)?,
    })
}

/// `railtwin identify-line` without --follow (with it: `cmd_identify_line_follow::run`).
pub fn run(args: IdentifyLineArgs) -> Result<(), CliError> {
    let settings = settings(&args)?;
    if args.jobs == Some(0) {
        return Err(CliError::BadFile {
            path: PathBuf::from("command line"),
            message: "--jobs: 0: allowed an integer >= 1".into(),
        });
    }
    // every pass read and checked, every output checked, before the first fit
    let mut sets = Vec::with_capacity(args.experiment.len());
    for e in &args.experiment {
        let mut set = ExperimentSet::load(e).map_err(cli_error)?;
        set.search.method = Method::Field;
        line::plan(&set, &settings).map_err(cli_error)?;
        sets.push(set);
    }
    crate::outputs::check_dir("--out", &args.out)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::Other(format!("cannot start the worker threads: {e}")))?;
    let r = if sets.len() == 1 {
        map_pass(&sets[0], &args.out, &args, &settings, &pool)?
    } else {
        let refs: Vec<&ExperimentSet> = sets.iter().collect();
        line_fuse::check_same_line(&refs).map_err(cli_error)?;
        let t0 = Instant::now();
        let mut maps = Vec::with_capacity(sets.len());
        for (k, set) in sets.iter().enumerate() {
            let dir = pass_dir(&args.out, k);
            eprintln!(
                "pass {} of {}: {} -> {}",
                k + 1,
                sets.len(),
                set.path.display(),
                dir.display()
            );
            maps.push(map_pass(set, &dir, &args, &settings, &pool)?);
        }
        let fused = line_fuse::fuse(&sets[0], &settings, &maps, t0.elapsed().as_secs_f64())
            .map_err(cli_error)?;
        line_fuse::write(&args.out, &fused, &refs, &maps).map_err(cli_error)?;
        println!(
            "fused {} passes (each pass's map in {}/pass_K, passes.csv lists them):",
            sets.len(),
            args.out.display()
        );
        fused
    };
    print_summary(&r);
    if !args.no_plots {
        let n = draw_map(&args.out, &r)?;
        println!("plots: {n} files in {}", args.out.display());
    }
    println!(
        "results: {}/fasteners.csv, segments.csv, summary.json",
        args.out.display()
    );
    no_failed_segment(&r)
}

/// The directory of pass `k`'s own map (0-based `k`): DIR/pass_K, K from 1.
pub(crate) fn pass_dir(out: &Path, k: usize) -> PathBuf {
    out.join(format!("pass_{}", k + 1))
}

/// Maps one pass of `set` into `out` (its segments kept in out/segments: a stopped run
/// resumes), and returns the map.
fn map_pass(
    set: &ExperimentSet,
    out: &Path,
    args: &IdentifyLineArgs,
    settings: &LineSettings,
    pool: &rayon::ThreadPool,
) -> Result<LineResult, CliError> {
    let plans = line::plan(set, settings).map_err(cli_error)?;
    crate::outputs::check_dir("--out", out)?;
    // the pilots' fits, then every segment
    let n_pilots = if line::needs_pilots(set, settings) {
        settings.pilot_segments.min(plans.len())
    } else {
        0
    };
    eprintln!(
        "{}: {} fasteners from {} to {} m in {} of {:.1} m{}",
        set.path.display(),
        set.candidates.len(),
        set.search.x_min_m,
        set.search.x_max_m,
        count(plans.len(), "segment"),
        plans.first().map_or(0.0, |p| p.core_to_m - p.core_from_m),
        if n_pilots > 0 {
            format!("; the pass's nuisances from {n_pilots} pilot segment(s)")
        } else {
            String::new()
        }
    );
    let store = SegmentStore::open(out, set, settings, !args.fresh).map_err(cli_error)?;
    announce_store(&store);
    let bars = Bars::new(n_pilots + plans.len());
    let opts = Options::from_set(set);
    let r = pool.install(|| line::identify_line_cached(set, &opts, settings, &bars, Some(&store)));
    bars.all.finish_and_clear();
    let r = r.map_err(cli_error)?;
    r.write(out).map_err(cli_error)?;
    Ok(r)
}

/// Says what a run takes over from the segment files in its output directory.
fn announce_store(store: &SegmentStore) {
    let f = store.found();
    if f.reusable > 0 {
        eprintln!(
            "resuming: {} done by an earlier run of the same inputs, reused from {}{}",
            count(f.reusable, "segment"),
            store.dir().display(),
            if f.failed > 0 {
                format!(" ({} that failed fitted again)", count(f.failed, "segment"))
            } else {
                String::new()
            }
        );
    }
    if f.removed > 0 {
        eprintln!(
            "{}: {} of other inputs (or a --fresh run) removed",
            store.dir().display(),
            count(f.removed, "segment file")
        );
    }
}

/// The exit of a finished map: an error when segments failed (their fasteners are missing),
/// success otherwise (the adequacy warnings are printed, not failures).
pub(crate) fn no_failed_segment(r: &LineResult) -> Result<(), CliError> {
    let failed = r.segments.iter().filter(|s| s.error.is_some()).count();
    if failed > 0 {
        return Err(CliError::Other(format!(
            "{failed} segment(s) failed (see segments.csv); the others are in the map"
        )));
    }
    Ok(())
}

/// `--pilots`: spread (default) or first (the default and the only one with --follow).
fn pilot_placement(v: Option<&str>, follow: bool) -> Result<PilotPlacement, CliError> {
    let bad = |message: String| CliError::BadFile {
        path: PathBuf::from("command line"),
        message,
    };
    match (v, follow) {
        (None, false) | (Some("spread"), false) => Ok(PilotPlacement::Spread),
        (None, true) | (Some("first"), _) => Ok(PilotPlacement::First),
        (Some("spread"), true) => Err(bad(
            "--pilots spread: pilots spread along the line need the whole record; --follow takes the first segments (--pilots first)".into(),
        )),
        (Some(other), _) => Err(bad(format!(
            "--pilots: '{other}': allowed spread (along the line) or first (the first segments)"
        ))),
    }
}

/// `--false-alarm-rate-per-km` in 0 < R < 1 (exit 2 naming the option otherwise).
fn check_rate_per_km(r: Option<f64>) -> Result<(), CliError> {
    match r {
        Some(r) if !(r.is_finite() && r > 0.0 && r < 1.0) => Err(CliError::BadFile {
            path: PathBuf::from("command line"),
            message: format!(
                "--false-alarm-rate-per-km: {r}: allowed 0 < R < 1 (false detections per km)"
            ),
        }),
        _ => Ok(()),
    }
}

pub(crate) fn print_summary(r: &LineResult) {
    for w in &r.warnings {
        eprintln!("warning: {w}");
    }
    let test = match &r.test {
        Some(t) if t.per == "km" => format!(
            "tested at {} false alarms per km, z > {:.2}: a healthy line gives {:.3} on average",
            t.rate, t.z_threshold, t.expected_false_alarms
        ),
        Some(t) => format!(
            "z > {:.2}: a healthy line gives a false alarm with probability {}",
            t.z_threshold, t.rate
        ),
        None => format!(
            "a healthy line gives a false alarm with probability {}",
            r.false_alarm_rate
        ),
    };
    println!(
        "{} detection(s) on {:.1} m ({:.2} per 100 m; {test}):",
        r.detections.len(),
        r.length_m,
        r.detections_per_100m,
    );
    for d in &r.detections {
        let f = r.fasteners.iter().find(|f| f.x_m == d.x_m);
        println!(
            "  x = {:10.3} m   gamma = {:.3} +- {:.3}   z = {:.1}   P(failed) = {:.3}",
            d.x_m,
            d.gamma,
            d.gamma_std,
            f.map_or(f64::NAN, |f| f.z),
            f.map_or(f64::NAN, |f| f.p_fail)
        );
    }
    if !r.nuisances.is_empty() {
        println!(
            "the pass's nuisances (pilot segments {:?}):",
            r.pilot_segments
        );
        for n in r.nuisances.iter().filter(|n| !n.name.starts_with("offset")) {
            println!(
                "  {:<44} {:>14.6} +- {:<12.3e} {} (stated {})",
                n.name, n.value, n.std, n.unit, n.nominal
            );
        }
    }
    let times: Vec<f64> = r.segments.iter().map(|s| s.wall_s).collect();
    let mean = times.iter().sum::<f64>() / times.len().max(1) as f64;
    println!(
        "{} ({:.1} s each on average), {} forward runs, {} sensitivity columns, {:.1} s in all",
        count(r.segments.len(), "segment"),
        mean,
        r.forward_runs,
        r.sensitivity_columns,
        r.wall_s
    );
}

type Band = (
    Vec<(f64, f64)>,
    Vec<(f64, f64)>,
    Vec<(f64, f64)>,
    Vec<(f64, f64)>,
);

/// The support of the fasteners in `from .. to` (m) with its +-2 std band and the detected
/// ones, x scaled by `scale`.
fn band(r: &LineResult, from: f64, to: f64, scale: f64) -> Band {
    let f: Vec<_> = r
        .fasteners
        .iter()
        .filter(|f| f.x_m >= from && f.x_m <= to)
        .collect();
    (
        f.iter().map(|f| (f.x_m * scale, f.support)).collect(),
        f.iter()
            .map(|f| (f.x_m * scale, (f.support + 2.0 * f.support_std).min(2.0)))
            .collect(),
        f.iter()
            .map(|f| (f.x_m * scale, (f.support - 2.0 * f.support_std).max(-0.5)))
            .collect(),
        f.iter()
            .filter(|f| f.detected)
            .map(|f| (f.x_m * scale, f.support))
            .collect(),
    )
}

fn band_curves(b: &Band) -> Vec<Curve<'_>> {
    vec![
        Curve {
            label: "support (1 = nominal)".into(),
            points: &b.0,
        },
        Curve {
            label: "+2 std".into(),
            points: &b.1,
        },
        Curve {
            label: "-2 std".into(),
            points: &b.2,
        },
    ]
}

/// map.png (the whole line, km, each detection a stroke from 1 to 0) and a zoom within
/// 15 m of each detection; returns the number of files written.
pub(crate) fn draw_map(dir: &Path, r: &LineResult) -> Result<usize, CliError> {
    let (x0, x1) = (
        r.fasteners.first().map_or(0.0, |f| f.x_m),
        r.fasteners.last().map_or(1.0, |f| f.x_m),
    );
    let whole = band(r, x0, x1, 1e-3);
    let strokes: Vec<[(f64, f64); 2]> =
        whole.3.iter().map(|&(x, _)| [(x, 1.0), (x, 0.0)]).collect();
    let mut curves = band_curves(&whole);
    for (k, s) in strokes.iter().enumerate() {
        curves.push(Curve {
            label: if k == 0 {
                "detections".into()
            } else {
                String::new()
            },
            points: s,
        });
    }
    plots::draw(
        &dir.join("map.png"),
        &Chart {
            title: format!(
                "Fastener support along the line: {} detection(s) in {:.2} km",
                r.detections.len(),
                r.length_m * 1e-3
            ),
            x_label: "x (km)",
            y_label: "support (-)",
            curves,
        },
    )?;
    let mut written = 1;
    for (k, d) in r.detections.iter().enumerate() {
        let zoom = band(r, d.x_m - 15.0, d.x_m + 15.0, 1.0);
        let stroke = [(d.x_m, 1.0), (d.x_m, 0.0)];
        let mut curves = band_curves(&zoom);
        curves.push(Curve {
            label: format!("detection: gamma {:.3} +- {:.3}", d.gamma, d.gamma_std),
            points: &stroke,
        });
        plots::draw(
            &dir.join(format!("detection_{}_{:.1}m.png", k + 1, d.x_m)),
            &Chart {
                title: format!("Detection {} at {:.3} m", k + 1, d.x_m),
                x_label: "x (m)",
                y_label: "support (-)",
                curves,
            },
        )?;
        written += 1;
    }
    Ok(written)
}

/// `n` and the noun, plural unless `n` is 1 ("1 segment", "3 segments").
fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn counts_take_the_plural_unless_one() {
        assert_eq!(super::count(1, "segment"), "1 segment");
        assert_eq!(super::count(0, "segment"), "0 segments");
        assert_eq!(super::count(18, "segment"), "18 segments");
    }
}
