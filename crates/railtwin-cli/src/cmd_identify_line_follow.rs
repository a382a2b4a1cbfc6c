//! `railtwin identify-line --follow`: the map of a record that grows while the train runs,
//! segment by segment as its data arrive ([`railtwin_identify::line_follow`]).

use std::path::PathBuf;

use railtwin_identify::line_follow::{self, FollowSettings};
use railtwin_identify::Method;

use crate::cmd_identify::cli_error;
use crate::cmd_identify_line::{
    draw_map, no_failed_segment, print_summary, Bars, IdentifyLineArgs,
};
use crate::CliError;

pub fn run(args: &IdentifyLineArgs) -> Result<(), CliError> {
    let settings = &crate::cmd_identify_line::settings(args)?;
    if args.experiment.len() != 1 {
        return Err(CliError::BadFile {
            path: PathBuf::from("command line"),
            message: format!(
                "--follow: {} --experiment files: a growing record is one pass (give one)",
                args.experiment.len()
            ),
        });
    }
    let t = args.follow_timeout_s;
    if !(t.is_finite() && t > 0.0) {
        return Err(CliError::BadFile {
            path: PathBuf::from("command line"),
            message: format!("--follow-timeout-s: {t}: allowed a time > 0 s"),
        });
    }
    if args.jobs == Some(0) {
        return Err(CliError::BadFile {
            path: PathBuf::from("command line"),
            message: "--jobs: 0: allowed an integer >= 1".into(),
        });
    }
    settings.validate().map_err(cli_error)?;
    crate::outputs::check_dir("--out", &args.out)?;
    let follow = FollowSettings {
        timeout_s: t,
        ..FollowSettings::default()
    };
    eprintln!(
        "{}: following the record (ends at its marker .end or after {t} s without growth)",
        args.experiment[0].display()
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::Other(format!("cannot start the worker threads: {e}")))?;
    let bars = Bars::new(0);
    let prepare = |s: &mut railtwin_identify::ExperimentSet| s.search.method = Method::Field;
    let f = line_follow::follow_line(
        &args.experiment[0],
        &prepare,
        settings,
        &follow,
        &args.out,
        !args.fresh,
        &pool,
        &bars,
    );
    bars.all.finish_and_clear();
    let f = f.map_err(cli_error)?;
    let r = &f.line;
    print_summary(r);
    let reused = f.segments.iter().filter(|s| s.reused).count();
    if reused > 0 {
        println!(
            "resumed: {reused} of {} segment(s) done by an earlier run of the same record, reused from {}/segments",
            f.segments.len(),
            args.out.display()
        );
    }
    // the lag of the segments fitted by this run
    let lags: Vec<f64> = f
        .segments
        .iter()
        .filter(|s| !s.reused)
        .map(|s| s.lag_s)
        .collect();
    println!(
        "followed: the record ended {}; lag from a segment's data to its result {:.1} s on average, {:.1} s at most",
        if f.by_marker { "at its marker" } else { "by the timeout" },
        lags.iter().sum::<f64>() / lags.len().max(1) as f64,
        lags.iter().cloned().fold(0.0, f64::max)
    );
    if !args.no_plots {
        let n = draw_map(&args.out, r)?;
        println!("plots: {n} files in {}", args.out.display());
    }
    println!(
        "results: {}/fasteners.csv, segments.csv, summary.json, segments/",
        args.out.display()
    );
    no_failed_segment(r)
}
