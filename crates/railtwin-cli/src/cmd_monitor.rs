//! `railtwin compare-maps` and `railtwin report`: a line over time. Two fastener maps of
//! `railtwin identify-line` compared fastener by fastener (changes.csv, comparison.json), the
//! campaign's work list (worklist.csv) and its page (report.html).

use std::path::{Path, PathBuf};

use railtwin_identify::monitor::{
    self, Chainage, CompareSettings, Comparison, FastenerMap, WorklistSettings,
};

use crate::cmd_identify::cli_error;
use crate::report_html::{self, ReportInput};
use crate::CliError;

/// What compare-maps and report share: the test, the chainage, the campaign.
#[derive(Debug, Clone, clap::Args)]
pub struct MonitorOptions {
    /// False deteriorations per km of unchanged line (one-sided test; Bonferroni over the
    /// fasteners of one km).
    #[arg(long, value_name = "RATE", default_value_t = CompareSettings::default().false_alarm_per_km)]
    pub false_alarm_per_km: f64,
    /// Model position (x_m of the maps) of the chainage's reference point, m.
    #[arg(long, value_name = "M", default_value_t = 0.0)]
    pub line_origin_m: f64,
    /// Chainage at --line-origin-m, m (chainage = offset + (x_m - origin), written km+m).
    #[arg(long, value_name = "M", default_value_t = 0.0)]
    pub chainage_offset_m: f64,
    /// This campaign's label (e.g. 2026-12): the work list's first_seen of new items.
    #[arg(long, value_name = "LABEL", default_value = "")]
    pub campaign: String,
    /// The previous campaign's worklist.csv: an item already on it keeps its first_seen.
    #[arg(long, value_name = "FILE.csv")]
    pub baseline_worklist: Option<PathBuf>,
}

/// Compare the current fastener map of a line with a baseline's.
#[derive(Debug, clap::Args)]
#[command(after_long_help = COMPARE_HELP)]
pub struct CompareMapsArgs {
    /// Baseline map: a fasteners.csv of `railtwin identify-line` or its result directory.
    #[arg(long, value_name = "OLD")]
    pub baseline: PathBuf,
    /// Current map (the same line, a later campaign).
    #[arg(long, value_name = "NEW")]
    pub current: PathBuf,
    /// Output directory: changes.csv, comparison.json, worklist.csv, report.html.
    #[arg(long, value_name = "DIR", default_value = "changes")]
    pub out: PathBuf,
    #[command(flatten)]
    pub opts: MonitorOptions,
}

/// Write a campaign's page (and, with --worklist, its work list).
#[derive(Debug, clap::Args)]
#[command(after_long_help = REPORT_HELP)]
pub struct ReportArgs {
    /// The line's result directory of `railtwin identify-line` (or its fasteners.csv).
    #[arg(long, value_name = "DIR")]
    pub line: PathBuf,
    /// A baseline map to compare with (fasteners.csv or its directory).
    #[arg(long, value_name = "OLD")]
    pub baseline: Option<PathBuf>,
    /// The page.
    #[arg(long, value_name = "FILE.html", default_value = "report.html")]
    pub out: PathBuf,
    /// Also write the work list here.
    #[arg(long, value_name = "FILE.csv")]
    pub worklist: Option<PathBuf>,
    #[command(flatten)]
    pub opts: MonitorOptions,
}

const COMPARE_HELP: &str = "\
change = support_current - support_baseline, std = sqrt(s_b^2 + s_c^2 + s_model^2): the
healthy scatter of the fasteners cancels in the difference, each campaign's nuisances and
the model's error do not; s_model is what the robust spread of the changes over the line
(1.4826 MAD) has beyond the maps' stated stds, so that a few real changes do not inflate
it. The median change (each map is relative to its own fitted nominal) is removed. A
fastener has deteriorated when z <= -Phi^-1(1 - rate / (1000 m / spacing)).

Work list urgency: failed (detected in the current map) first, by P(failed) then gamma,
then deteriorated (not detected) by z, most negative first.

Outputs (DIR):
  changes.csv     x_m (m), presence (both, baseline_only, current_only), support_baseline,
                  support_baseline_std, support_current, support_current_std (1 = nominal),
                  change (current - baseline), change_std, z ((change - median change) /
                  change_std), p (one-sided, Phi(z)), deteriorated, detected_baseline,
                  detected_current: one row per fastener of either map
  comparison.json the test (spacing, fasteners per km, alpha per fastener, z threshold),
                  median change, robust spread, s_model, counts, warnings
  worklist.csv    rank, reason (failed; failed, deteriorated; deteriorated), chainage
                  (km+m), chainage_m, x_m, fastener (round((x_m - origin) / spacing)),
                  support, support_std, gamma, gamma_std, p_fail, detected, deteriorated,
                  change, change_std, change_z (empty without a baseline), first_seen
  report.html     the page: support along the line, zooms, changes, work list, segments,
                  nuisances, settings (self-contained: no network)";

const REPORT_HELP: &str = "\
The page reads DIR/fasteners.csv, DIR/segments.csv and DIR/summary.json (the last two if
there). With --baseline it shows the changes and the deteriorations as compare-maps does.";

fn check_input(option: &str, path: &Path) -> Result<(), CliError> {
    if !path.exists() {
        return Err(CliError::usage(
            option,
            format!("{}: no such file or directory", path.display()),
        ));
    }
    let f = monitor::map_file(path);
    if !f.is_file() {
        return Err(CliError::usage(
            option,
            format!(
                "{}: a directory without fasteners.csv (give a result directory of `railtwin identify-line` or its fasteners.csv)",
                path.display()
            ),
        ));
    }
    Ok(())
}

fn check_opts(o: &MonitorOptions) -> Result<(), CliError> {
    let r = o.false_alarm_per_km;
    if !(r > 0.0 && r < 1.0) {
        return Err(CliError::usage(
            "--false-alarm-per-km",
            format!("{r} is not a probability in (0, 1)"),
        ));
    }
    for (name, v) in [
        ("--line-origin-m", o.line_origin_m),
        ("--chainage-offset-m", o.chainage_offset_m),
    ] {
        if !v.is_finite() {
            return Err(CliError::usage(name, format!("{v} is not a finite length")));
        }
    }
    if o.campaign.contains([',', '"', '\n']) {
        return Err(CliError::usage(
            "--campaign",
            format!("'{}': a label without commas or quotes", o.campaign),
        ));
    }
    if let Some(p) = &o.baseline_worklist {
        if !p.is_file() {
            return Err(CliError::usage(
                "--baseline-worklist",
                format!("{}: no such file", p.display()),
            ));
        }
    }
    Ok(())
}

/// The work list's settings from the options.
fn worklist_settings(o: &MonitorOptions) -> Result<WorklistSettings, CliError> {
    let previous = match &o.baseline_worklist {
        Some(p) => monitor::read_previous_worklist(p).map_err(cli_error)?,
        None => Vec::new(),
    };
    Ok(WorklistSettings {
        chainage: Chainage {
            line_origin_m: o.line_origin_m,
            chainage_offset_m: o.chainage_offset_m,
        },
        campaign: o.campaign.clone(),
        previous,
    })
}

fn settings_rows(o: &MonitorOptions, baseline: Option<&Path>) -> Vec<(String, String)> {
    let mut v = vec![
        ("campaign".to_string(), o.campaign.clone()),
        (
            "false alarms per km (deterioration test)".to_string(),
            o.false_alarm_per_km.to_string(),
        ),
        ("line origin (m)".to_string(), o.line_origin_m.to_string()),
        (
            "chainage at the origin (m)".to_string(),
            o.chainage_offset_m.to_string(),
        ),
    ];
    if let Some(b) = baseline {
        v.push(("baseline".to_string(), b.display().to_string()));
    }
    if let Some(w) = &o.baseline_worklist {
        v.push(("baseline work list".to_string(), w.display().to_string()));
    }
    v
}

fn write(path: &Path, text: &str) -> Result<(), CliError> {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| CliError::io(d, e))?;
    }
    railtwin_identify::synth::write_atomic(path, text.as_bytes()).map_err(cli_error)
}

fn compare(
    base: &FastenerMap,
    cur: &FastenerMap,
    o: &MonitorOptions,
) -> Result<Comparison, CliError> {
    monitor::compare(
        base,
        cur,
        &CompareSettings {
            false_alarm_per_km: o.false_alarm_per_km,
        },
    )
    .map_err(cli_error)
}

/// Runs `railtwin compare-maps`.
pub fn run_compare(args: CompareMapsArgs) -> Result<(), CliError> {
    check_input("--baseline", &args.baseline)?;
    check_input("--current", &args.current)?;
    check_opts(&args.opts)?;
    let base = monitor::read_map(&args.baseline).map_err(cli_error)?;
    let cur = monitor::read_map(&args.current).map_err(cli_error)?;
    let cmp = compare(&base, &cur, &args.opts)?;
    let ws = worklist_settings(&args.opts)?;
    let items = monitor::worklist(&cur, Some(&cmp), &ws);
    std::fs::create_dir_all(&args.out).map_err(|e| CliError::io(&args.out, e))?;
    write(&args.out.join("changes.csv"), &cmp.changes_csv())?;
    let mut json = serde_json::to_value(&cmp).map_err(|e| CliError::Other(e.to_string()))?;
    if let Some(m) = json.as_object_mut() {
        m.remove("changes");
    }
    write(
        &args.out.join("comparison.json"),
        &serde_json::to_string_pretty(&json).map_err(|e| CliError::Other(e.to_string()))?,
    )?;
    write(
        &args.out.join("worklist.csv"),
        &monitor::worklist_csv(&items),
    )?;
    let line_dir = args.current.is_dir().then_some(args.current.as_path());
    let html = report_html::render(&ReportInput {
        campaign: &args.opts.campaign,
        line_dir,
        current: &cur,
        comparison: Some(&cmp),
        worklist: &items,
        chainage: ws.chainage,
        settings: settings_rows(&args.opts, Some(&args.baseline)),
    })?;
    write(&args.out.join("report.html"), &html)?;
    println!(
        "{} fasteners matched ({} baseline only, {} current only); s_model {:.4}, threshold z <= -{:.2} ({} false alarms per km): {} deteriorated; {} work item(s) -> {}",
        cmp.matched,
        cmp.baseline_only,
        cmp.current_only,
        cmp.s_model,
        cmp.z_threshold,
        args.opts.false_alarm_per_km,
        cmp.deteriorated,
        items.len(),
        args.out.display()
    );
    for w in &cmp.warnings {
        eprintln!("warning: {w}");
    }
    Ok(())
}

/// Runs `railtwin report`.
pub fn run_report(args: ReportArgs) -> Result<(), CliError> {
    check_input("--line", &args.line)?;
    if let Some(b) = &args.baseline {
        check_input("--baseline", b)?;
    }
    check_opts(&args.opts)?;
    let cur = monitor::read_map(&args.line).map_err(cli_error)?;
    let cmp = match &args.baseline {
        Some(b) => {
            let base = monitor::read_map(b).map_err(cli_error)?;
            Some(compare(&base, &cur, &args.opts)?)
        }
        None => None,
    };
    let ws = worklist_settings(&args.opts)?;
    let items = monitor::worklist(&cur, cmp.as_ref(), &ws);
    let line_dir = if args.line.is_dir() {
        Some(args.line.as_path())
    } else {
        args.line.parent()
    };
    let html = report_html::render(&ReportInput {
        campaign: &args.opts.campaign,
        line_dir,
        current: &cur,
        comparison: cmp.as_ref(),
        worklist: &items,
        chainage: ws.chainage,
        settings: settings_rows(&args.opts, args.baseline.as_deref()),
    })?;
    write(&args.out, &html)?;
    if let Some(w) = &args.worklist {
        write(w, &monitor::worklist_csv(&items))?;
    }
    println!(
        "{} work item(s){} -> {}",
        items.len(),
        cmp.as_ref().map_or(String::new(), |c| format!(
            ", {} deteriorated",
            c.deteriorated
        )),
        args.out.display()
    );
    Ok(())
}
