//! `railtwin bench --suite`: the speed-and-scale table (paper case, 1 km and 10 km of track,
//! moving window and whole rail), the peak memory of a 10 km run with sensors every 100 m,
//! and a batch of 16 paper-sized scenarios on one core and on all cores.

use std::path::PathBuf;
use std::time::Instant;

use railtwin_model::batch::{run_batch, run_to_end};
use railtwin_model::{Scenario, Simulation};

use crate::CliError;

/// The paper's rail reaches this far beyond the vehicle at both ends, m.
const END_MARGIN_M: f64 = 25.2;

/// The paper's gamma = 1 case on a rail of `length_m` (rounded to whole fastener spacings),
/// the vehicle running as far as the rail allows (or `distance_m`).
pub fn long_track(length_m: f64, distance_m: Option<f64>, window: bool) -> Scenario {
    let mut sc = Scenario::default();
    let ls = sc.track.fastener_spacing_m;
    let k = (length_m / ls).round();
    sc.track.x_end_m = sc.track.x_start_m + k * ls;
    sc.run.distance_m = distance_m.unwrap_or(sc.track.x_end_m - END_MARGIN_M);
    sc.run.moving_window = window;
    sc
}

struct Row {
    case: String,
    rail_dofs: usize,
    solved_dofs: usize,
    steps: u64,
    /// Fastest block of steps, s per step.
    step_s: f64,
    /// Whole run(s), s per step.
    mean_step_s: f64,
    distance_m: f64,
}

/// Steps per timed block: the paper case's whole run.
const BLOCK_STEPS: u64 = 45_000;

/// Times `sc` over `runs` runs in blocks of [`BLOCK_STEPS`] steps. The fastest block is the
/// figure compared between cases (the machine's speed drifts; every case gets its best
/// moment alike), the whole-run mean is printed beside it.
fn time_case(case: &str, sc: &Scenario, runs: u32) -> Result<Row, CliError> {
    let model_err = |source| CliError::Model {
        context: case.to_string(),
        source,
    };
    let n = sc.run.n_steps();
    let mut best = f64::INFINITY;
    let mut total = 0.0;
    let mut stats = None;
    for _ in 0..runs {
        let mut sim = Simulation::new(sc).map_err(model_err)?;
        let mut done = 0;
        while done < n {
            let block = BLOCK_STEPS.min(n - done);
            let t = Instant::now();
            for _ in 0..block {
                sim.step().map_err(CliError::RunFailed)?;
            }
            let dt = t.elapsed().as_secs_f64();
            total += dt;
            best = best.min(dt / block as f64);
            done += block;
        }
        std::hint::black_box(sim.contact_force_n());
        stats = Some(sim.solver_stats());
    }
    let stats = stats.ok_or_else(|| CliError::Other("no run".into()))?;
    Ok(Row {
        case: case.to_string(),
        rail_dofs: stats.rail_dofs,
        solved_dofs: stats.window_dofs,
        steps: n,
        step_s: best,
        mean_step_s: total / (n as f64 * f64::from(runs)),
        distance_m: sc.run.distance_m,
    })
}

/// Runs the suite and prints its tables.
pub fn run(runs: u32) -> Result<(), CliError> {
    let cap = max_distance_m()?;
    let capped = |mut sc: Scenario| {
        if let Some(d) = cap {
            sc.run.distance_m = sc.run.distance_m.min(d);
        }
        sc
    };
    let paper = Scenario::default();
    let mut paper_win = paper.clone();
    paper_win.run.moving_window = true;
    // (name, scenario, timed runs, whether the name states the run's travel)
    let cases: Vec<(&str, Scenario, u32, bool)> = vec![
        ("paper, 165 m rail, whole rail", paper.clone(), runs, false),
        ("paper, 165 m rail, window", paper_win, runs, false),
        (
            "1 km rail, window",
            long_track(1000.0, None, true),
            runs.min(3),
            false,
        ),
        (
            "1 km rail, whole rail",
            long_track(1000.0, Some(10.0), false),
            1,
            true,
        ),
        (
            "10 km rail, window",
            long_track(10000.0, None, true),
            1,
            false,
        ),
        (
            "10 km rail, whole rail",
            long_track(10000.0, Some(1.0), false),
            1,
            true,
        ),
    ];
    // The names say the travel actually run (after the cap of MAX_DISTANCE_ENV).
    let cases: Vec<(String, Scenario, u32)> = cases
        .into_iter()
        .map(|(name, sc, n, says_distance)| {
            let sc = capped(sc);
            let name = if says_distance {
                format!("{name} ({} m run)", sc.run.distance_m)
            } else {
                name.to_string()
            };
            (name, sc, n)
        })
        .collect();
    if let Some(d) = cap {
        println!("(every run cut to at most {d} m of travel by {MAX_DISTANCE_ENV})");
    }
    println!(
        "{:<36} {:>9} {:>8} {:>9} {:>9} {:>9} {:>11} {:>13} {:>12}",
        "case",
        "rail DOF",
        "solved",
        "steps",
        "us/step",
        "(mean)",
        "steps/s",
        "DOF-steps/s",
        "us/m travel"
    );
    let mut rows = Vec::new();
    for (name, sc, r) in &cases {
        let row = time_case(name, sc, *r)?;
        let per_m = row.step_s * row.steps as f64 / row.distance_m * 1e6;
        println!(
            "{:<36} {:>9} {:>8} {:>9} {:>9.3} {:>9.3} {:>11.0} {:>13.3e} {:>12.1}",
            row.case,
            row.rail_dofs,
            row.solved_dofs,
            row.steps,
            row.step_s * 1e6,
            row.mean_step_s * 1e6,
            1.0 / row.step_s,
            row.solved_dofs as f64 / row.step_s,
            per_m
        );
        rows.push((row, per_m));
    }
    let per_m = |i: usize| rows[i].1;
    println!(
        "cost per metre travelled, window: 10 km / paper = {:.3}, 1 km / paper = {:.3}",
        per_m(4) / per_m(1),
        per_m(2) / per_m(1)
    );
    println!(
        "paper case, window: {:.1} ms for the whole run of {} steps",
        rows[1].0.step_s * rows[1].0.steps as f64 * 1e3,
        rows[1].0.steps
    );

    // A batch of 16 paper-sized scenarios (gamma from 0 to 1), one thread vs all cores.
    let batch: Vec<Scenario> = (0..16)
        .map(|i| {
            let mut sc = Scenario::default();
            sc.track.failed_fasteners[0].gamma = f64::from(i) / 15.0;
            capped(sc)
        })
        .collect();
    let time_batch = |threads: Option<usize>| -> Result<f64, CliError> {
        let t = Instant::now();
        for r in run_batch(&batch, threads, |_, sim| run_to_end(sim)) {
            r.map_err(CliError::RunFailed)?;
        }
        Ok(t.elapsed().as_secs_f64())
    };
    // Alternating rounds, the fastest of each: the machine's speed drifts.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let (mut one, mut all) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..3 {
        one = one.min(time_batch(Some(1))?);
        all = all.min(time_batch(None)?);
    }
    println!(
        "batch of 16 paper cases (whole rail), fastest of 3 alternating rounds: 1 thread {one:.3} s, {cores} threads {all:.3} s, ratio {:.3}",
        all / one
    );
    peak_memory_of_long_run(cap)
}

/// The environment variable that caps the travel of every run of the suite, m (a quick look,
/// e.g. the test that runs the README's commands).
pub const MAX_DISTANCE_ENV: &str = "RAILTWIN_BENCH_MAX_DISTANCE_M";

/// The cap of [`MAX_DISTANCE_ENV`], if set; a value that is not a positive number is bad input.
fn max_distance_m() -> Result<Option<f64>, CliError> {
    let Ok(text) = std::env::var(MAX_DISTANCE_ENV) else {
        return Ok(None);
    };
    match text.trim().parse::<f64>() {
        Ok(d) if d.is_finite() && d > 0.0 => Ok(Some(d)),
        _ => Err(CliError::BadFile {
            path: PathBuf::from("environment"),
            message: format!("{MAX_DISTANCE_ENV} = '{text}': allowed a distance in m > 0"),
        }),
    }
}

/// `railtwin simulate` of the 10 km window case with rail sensors every 100 m and a CSV row
/// every 100 steps, in a child process, whose peak memory `simulate` reports.
fn peak_memory_of_long_run(cap: Option<f64>) -> Result<(), CliError> {
    let mut sc = long_track(10000.0, None, true);
    if let Some(d) = cap {
        sc.run.distance_m = sc.run.distance_m.min(d);
    }
    sc.output.every_n_steps = 100;
    let mut x = sc.track.x_start_m + 100.0;
    while x < sc.track.x_end_m {
        sc.output.rail_sensors_x_m.push(x);
        x += 100.0;
    }
    let dir = tempfile::tempdir().map_err(|e| CliError::io(std::env::temp_dir(), e))?;
    let toml_path = dir.path().join("10km.toml");
    let text = toml::to_string(&sc).map_err(|e| CliError::Other(e.to_string()))?;
    std::fs::write(&toml_path, text).map_err(|e| CliError::io(&toml_path, e))?;
    let exe = std::env::current_exe().map_err(|e| CliError::io("railtwin", e))?;
    let out = std::process::Command::new(exe)
        .arg("simulate")
        .arg("--scenario")
        .arg(&toml_path)
        .arg("--out")
        .arg(dir.path().join("10km.csv"))
        .output()
        .map_err(|e| CliError::io("railtwin simulate", e))?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        return Err(CliError::Other(format!(
            "the 10 km run failed: {}",
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    let csv_mb =
        std::fs::metadata(dir.path().join("10km.csv")).map_or(0.0, |m| m.len() as f64 / 1e6);
    for line in stdout
        .lines()
        .filter(|l| l.starts_with("wrote") || l.starts_with("peak memory"))
    {
        println!(
            "10 km run, {} sensors, CSV of {csv_mb:.1} MB: {line}",
            sc.output.rail_sensors_x_m.len()
        );
    }
    Ok(())
}
