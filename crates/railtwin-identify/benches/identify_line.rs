//! Benchmark of whole lines: a 1 km on-board pass at 80 km/h (wheelsets 1 and 4: contact
//! force, wheelset acceleration, rail deflection under the wheel; 1 kHz, 2 % noise; data
//! from a 4-element rail on a moving window with healthy scatter CoV 10 % and a German
//! low-disturbance rail profile that the fit is given; five failures with gamma 0.5 to 1,
//! two of them adjacent) identified in segments on this machine's cores. Prints the time of
//! every segment and of the line, the detections against the truth, and the peak memory.
//!
//! `cargo bench -p railtwin-identify --bench identify_line` runs 1 km then 2 km (the
//! ratio of their times is the linearity); `-- 1000`, `-- 2000` or `-- 4000` the lengths
//! named (each line's peak memory is the process's: run one length per process to compare);
//! `-- no-profile` fits without the rail profile (the data keep it); `-- pilots N`,
//! `-- segment M` change the line settings; `-- nuisances speed,clock` estimates only
//! these (default: every nuisance, as an experiment file without `[nuisance]`); `-- write
//! 1000 DIR` writes the line's data to DIR and stops (to time `railtwin identify-line` and
//! `railtwin-batch identify-line` on them); `-- nuisance-case` takes the data with every
//! nuisance of a pass ([`synth::line_spec_with_nuisances`]: speed stated 1 % off, clock
//! offset 0.05 s, car body 20 % heavier, gains +-5 %, offsets) and prints the estimates
//! against the truth; `-- per-km R` tests at R false alarms per km of line; `-- healthy K`
//! maps K lines without a failure (seeds from 101, or `-- first-seed S`) and counts the
//! false detections; `-- dt S`
//! fits with a time step of S seconds (the data keep theirs, 1e-4 s); `-- free-offsets`
//! drops the sensors' declared `offset_sd` (the data's file declares each zero within 1 %
//! of the signal's peak), so that every offset is free.

/// The command line's allocator (see its `main.rs`), so that the benchmark times what a
/// user's run takes.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

use std::time::Instant;

use railtwin_identify::line::{self, LineObserver, LineResult, LineSettings, SegmentOutcome};
use railtwin_identify::synth;
use railtwin_identify::{ExperimentSet, Method, NuisanceSwitches, Options};

struct Printer(Instant);

impl LineObserver for Printer {
    fn done(&self, o: &SegmentOutcome, pilot: bool) {
        eprintln!(
            "  {:7.1} s  {}",
            self.0.elapsed().as_secs_f64(),
            o.summary_line(pilot)
        );
        for n in o.nuisances.iter().filter(|n| !n.name.starts_with("offset")) {
            eprintln!(
                "             {} = {:.6} +- {:.3e} {}",
                n.name, n.value, n.std, n.unit
            );
        }
    }
}

/// Peak resident memory of this process so far, MB (Linux).
fn peak_rss_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

/// What one line of the benchmark is: its data's seed, whether it has failures (the five of
/// [`synth::line_failures`]) and every nuisance of a pass.
#[derive(Debug, Clone, Copy)]
struct Case {
    seed: u64,
    healthy: bool,
    nuisance_case: bool,
    /// The fitting model's time step, s (None: the data's).
    fit_dt_s: Option<f64>,
    /// Every sensor's offset free (the file's `offset_sd` dropped).
    free_offsets: bool,
}

/// Maps one line; its wall time, whether every point is met, and its false detections.
fn run_line(
    length_m: f64,
    settings: &LineSettings,
    profile: bool,
    switches: Option<NuisanceSwitches>,
    case: Case,
) -> (f64, bool, usize, f64) {
    let Case {
        seed,
        healthy,
        nuisance_case,
        ..
    } = case;
    let failed = if healthy {
        Vec::new()
    } else {
        synth::line_failures(length_m)
    };
    let dir = tempfile::tempdir().unwrap();
    let spec = if nuisance_case {
        synth::line_spec_with_nuisances(length_m, &failed, seed)
    } else {
        synth::line_spec(length_m, &failed, seed)
    };
    let t = Instant::now();
    let data = synth::synthesize(&spec).unwrap();
    synth::write(dir.path(), &spec, &data).unwrap();
    let mut set = ExperimentSet::load(&dir.path().join("experiment.toml")).unwrap();
    set.search.method = Method::Field;
    if !profile {
        set.experiments[0].scenario.irregularity = None;
    }
    if let Some(sw) = switches {
        set.search.field.switches = sw;
    }
    if case.free_offsets {
        for s in &mut set.experiments[0].sensors {
            s.offset_sd = None;
        }
    }
    if let Some(dt) = case.fit_dt_s {
        // the data keep the synthesis's 1e-4 s step; only the fitting model's changes
        set.experiments[0].scenario.run.dt_s = dt;
        eprintln!(
            "  the fitting model's time step: {dt} s (the data's: {} s)",
            spec.scenario.run.dt_s
        );
    }
    let plans = line::plan(&set, settings).unwrap();
    eprintln!(
        "line of {length_m} m: {} fasteners, {} samples x {} sensors synthesised in {:.1} s; {} segments{}",
        set.candidates.len(),
        data.times_s.len(),
        spec.sensors.len(),
        t.elapsed().as_secs_f64(),
        plans.len(),
        if profile { "" } else { "; the fit is NOT given the rail profile" }
    );
    let opts = Options::from_set(&set);
    eprintln!(
        "  the pass's speed from the record: {:.4} km/h (truth {})",
        line::record_speed_kmh(&set),
        data.truth.speed_kmh
    );
    let t0 = Instant::now();
    let r: LineResult = line::identify_line(&set, &opts, settings, &Printer(t0)).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    // the truth: the model's gamma of a failed fastener is 1 - its true support
    let truth = &data.truth.support;
    // a point is met when every segment was fitted and its detections hold (a segment whose
    // error the discrepancy terms carry is warned of, but its detections hold)
    let unreliable = r
        .segments
        .iter()
        .filter(|s| s.error.is_some() || s.detections_reliable == Some(false))
        .count();
    let mut ok = unreliable == 0 && r.fasteners.len() == truth.len();
    for w in &r.warnings {
        eprintln!("  WARNING: {w}");
    }
    if unreliable > 0 {
        eprintln!("  {unreliable} segment(s) failed or with detections that do not hold");
    }
    if r.fasteners.len() != truth.len() {
        eprintln!(
            "  {} fasteners mapped of the line's {}",
            r.fasteners.len(),
            truth.len()
        );
    }
    for &(x, g) in &failed {
        let s = truth.iter().find(|t| (t.0 - x).abs() < 1e-6).unwrap().1;
        match r.detections.iter().find(|d| (d.x_m - x).abs() < 1e-6) {
            Some(d) => {
                let good = (d.gamma - (1.0 - s)).abs() <= 0.1;
                ok &= good;
                eprintln!(
                    "  failure at {x:9.3} m (gamma {g}, true 1 - support {:.3}): found, gamma {:.3} +- {:.3}{}",
                    1.0 - s,
                    d.gamma,
                    d.gamma_std,
                    if good { "" } else { "  OFF BY MORE THAN 0.1" }
                );
            }
            None => {
                ok = false;
                let seen = r.fasteners.iter().find(|f| (f.x_m - x).abs() < 1e-6);
                let seg = seen.and_then(|f| r.segments.iter().find(|s| s.plan.index == f.segment));
                eprintln!(
                    "  failure at {x:9.3} m (gamma {g}, true 1 - support {:.3}): MISSED{}",
                    1.0 - s,
                    seen.map_or(String::new(), |f| format!(
                        ": gamma {:.3} +- {:.3}, z {:.2} (threshold {:.2}, healthy spread {:.3}), P(failed) {:.2}",
                        f.gamma,
                        f.gamma_std,
                        f.z,
                        seg.map_or(f64::NAN, |s| s.z_threshold),
                        seg.map_or(f64::NAN, |s| s.healthy_scatter),
                        f.p_fail
                    ))
                );
            }
        }
    }
    let false_det: Vec<_> = r
        .detections
        .iter()
        .filter(|d| !failed.iter().any(|&(x, _)| (d.x_m - x).abs() < 1e-6))
        .collect();
    ok &= false_det.is_empty();
    for d in &false_det {
        eprintln!("  FALSE detection at {:.3} m, gamma {:.3}", d.x_m, d.gamma);
    }
    for n in r.nuisances.iter().filter(|n| !n.name.starts_with("offset")) {
        eprintln!(
            "  shared {} = {:.6} +- {:.3e} {}",
            n.name, n.value, n.std, n.unit
        );
    }
    if let Some(t) = &r.test {
        eprintln!(
            "  tested per {} at {}: z threshold {:.3}, expected false alarms {:.4}",
            t.per, t.rate, t.z_threshold, t.expected_false_alarms
        );
    }
    if nuisance_case {
        let est = |name: &str| r.nuisances.iter().find(|n| n.name == name).map(|n| n.value);
        let tr = &data.truth;
        if let Some(v) = est("speed_kmh") {
            let rel = (v - tr.speed_kmh) / tr.speed_kmh;
            ok &= rel.abs() <= 1e-4;
            eprintln!(
                "  speed {v:.5} km/h, true {:.5}: {:+.5} %",
                tr.speed_kmh,
                100.0 * rel
            );
        }
        if let Some(m) = est("carbody_mass_kg") {
            let rel = (m - tr.carbody_mass_kg) / tr.carbody_mass_kg;
            ok &= rel.abs() <= 0.05;
            eprintln!(
                "  car body {m:.1} kg, true {:.1}: {:+.2} %",
                tr.carbody_mass_kg,
                100.0 * rel
            );
        }
    }
    time_breakdown(&r);
    let seg: Vec<f64> = r.segments.iter().map(|s| s.wall_s).collect();
    eprintln!(
        "line of {length_m} m: {} segments, {:.1} s per segment on average (max {:.1} s), {} forward runs, {} columns, {:.1} s in all; peak memory {:.0} MB; {}",
        r.segments.len(),
        seg.iter().sum::<f64>() / seg.len().max(1) as f64,
        seg.iter().cloned().fold(0.0, f64::max),
        r.forward_runs,
        r.sensitivity_columns,
        wall,
        peak_rss_mb(),
        if ok { "every failure found within 0.1, no false detection" } else { "NOT ALL POINTS MET" }
    );
    let expected = r
        .test
        .as_ref()
        .map_or(f64::NAN, |t| t.expected_false_alarms);
    (wall, ok, false_det.len(), expected)
}

/// Where the time goes: the pilots' and the other segments' fits (wall time each, forward
/// runs, sensitivity columns, Levenberg-Marquardt iterations and rounds), and the cost of one run and of one column from a least-squares
/// fit of the segments' wall times on their runs and columns (each segment's fit runs on
/// one core, its Jacobian in one chunk, so these are seconds of one core).
fn time_breakdown(r: &LineResult) {
    let stats = |pilot: bool| {
        let fits = if pilot { &r.pilot_fits } else { &r.segments };
        let s: Vec<&SegmentOutcome> = fits.iter().filter(|s| s.error.is_none()).collect();
        let n = s.len().max(1) as f64;
        let sum = |f: &dyn Fn(&SegmentOutcome) -> f64| s.iter().map(|o| f(o)).sum::<f64>();
        (
            s.len(),
            sum(&|o| o.wall_s),
            sum(&|o| o.forward_runs as f64) / n,
            sum(&|o| o.sensitivity_columns as f64) / n,
            sum(&|o| o.lm_iterations as f64) / n,
            sum(&|o| o.rounds as f64) / n,
        )
    };
    for (what, pilot) in [("pilots", true), ("segments", false)] {
        let (n, wall, runs, cols, iters, rounds) = stats(pilot);
        eprintln!(
            "  where the time goes: {n} {what}, {wall:.1} s of fits in all ({:.1} s each), {runs:.0} runs, {cols:.0} columns, {iters:.1} LM iterations in {rounds:.1} rounds each",
            wall / n.max(1) as f64
        );
    }
    // wall_s ~ a runs + b columns over the segments
    let (mut s11, mut s12, mut s22, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for o in r
        .segments
        .iter()
        .chain(&r.pilot_fits)
        .filter(|s| s.error.is_none())
    {
        let (x1, x2) = (o.forward_runs as f64, o.sensitivity_columns as f64);
        s11 += x1 * x1;
        s12 += x1 * x2;
        s22 += x2 * x2;
        y1 += x1 * o.wall_s;
        y2 += x2 * o.wall_s;
    }
    let det = s11 * s22 - s12 * s12;
    if det > 0.0 {
        let a = (y1 * s22 - y2 * s12) / det;
        let b = (s11 * y2 - s12 * y1) / det;
        let (runs, cols) = (r.forward_runs as f64, r.sensitivity_columns as f64);
        eprintln!(
            "  where the time goes: {a:.3} s per forward run, {b:.3} s per sensitivity column (least squares over the segments): runs {:.0} %, columns {:.0} % of the fits' time",
            100.0 * a * runs / (a * runs + b * cols),
            100.0 * b * cols / (a * runs + b * cols)
        );
    }
}

/// Seed of the line's noise, scatter and rail profile.
const SEED: u64 = 7;

/// `-- dt-error S`: what a time step of S seconds costs the fitting model in accuracy. The
/// model the fit uses (1 element per fastener spacing, nominal fasteners, the line's rail
/// profile, a moving window) over 100 m of the line is run at the data's 1e-4 s and at S;
/// per sensor, the RMS and largest difference of the samples (1 kHz) after the first
/// second (the lead-in a line's segment does not fit) in units of the data's noise (2 % of
/// the signal's peak). For scale, the same for the data's finer rail (4 elements per
/// spacing, at 1e-4 s) against the fit's: the mesh error every line fit lives with.
fn time_step_error(dt_s: f64) {
    let mut spec = synth::line_spec(100.0, &[], SEED);
    spec.field = synth::FieldEffects::default();
    let reference = synth::synthesize(&spec).unwrap();
    let mut coarse = spec.clone();
    coarse.scenario.run.dt_s = dt_s;
    let coarse = synth::synthesize(&coarse).unwrap();
    let mut fine = spec.clone();
    fine.field.elements_per_spacing = Some(4);
    let fine = synth::synthesize(&fine).unwrap();
    eprintln!(
        "time step {dt_s} s against {} s, 100 m of the line (1 element per spacing, nominal fasteners), samples after 1 s:",
        spec.scenario.run.dt_s
    );
    let first = reference
        .times_s
        .iter()
        .position(|&t| t >= 1.0)
        .unwrap_or(0);
    let stats = |a: &[f64], b: &[f64], sigma: f64| {
        let d: Vec<f64> = (first..a.len().min(b.len()))
            .map(|k| (b[k] - a[k]) / sigma)
            .collect();
        let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len().max(1) as f64).sqrt();
        (rms, d.iter().fold(0.0f64, |m, x| m.max(x.abs())))
    };
    for (s, sensor) in spec.sensors.iter().enumerate() {
        let sigma = reference.sigma[s];
        let (rms, max) = stats(&reference.clean[s], &coarse.clean[s], sigma);
        let (mrms, mmax) = stats(&reference.clean[s], &fine.clean[s], sigma);
        eprintln!(
            "  {:32} step: RMS {rms:.3}, largest {max:.3}; mesh: RMS {mrms:.3}, largest {mmax:.3} x the noise ({sigma:.3e} {})",
            sensor.column,
            sensor.quantity.unit()
        );
    }
}

/// `-- healthy K`: K lines without a failure (seeds 101 ..= 100 + K, or from `-- first-seed
/// S` on: each its own rail profile, healthy scatter and noise), their false detections
/// counted against the stated rate.
fn healthy_lines(
    seeds: std::ops::Range<u64>,
    length_m: f64,
    settings: &LineSettings,
    profile: bool,
    switches: Option<NuisanceSwitches>,
    template: Case,
) {
    let (mut counts, mut expected) = (Vec::new(), 0.0);
    let k = seeds.end - seeds.start;
    for seed in seeds {
        eprintln!("healthy line, seed {seed}:");
        let case = Case {
            seed,
            healthy: true,
            nuisance_case: false,
            ..template
        };
        let (wall, _, n, e) = run_line(length_m, settings, profile, switches, case);
        expected += e;
        eprintln!("healthy line, seed {seed}: {n} false detection(s), {wall:.1} s");
        counts.push(n);
    }
    let total: usize = counts.iter().sum();
    let km = k as f64 * length_m / 1000.0;
    eprintln!(
        "{k} healthy lines of {length_m} m ({km} km): {total} false detection(s) ({:?} per line), {:.3} per km; {expected:.2} expected at the stated rate",
        counts,
        total as f64 / km
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    // `-- write L DIR`: the data of the line of L m into DIR (for the CLI and Dask runs)
    if let Some(i) = args.iter().position(|a| a == "write") {
        let (Some(l), Some(dir)) = (
            args.get(i + 1).and_then(|v| v.parse::<f64>().ok()),
            args.get(i + 2),
        ) else {
            panic!("usage: -- write LENGTH_M DIR");
        };
        let spec = synth::line_spec(l, &synth::line_failures(l), SEED);
        let data = synth::synthesize(&spec).unwrap();
        synth::write(std::path::Path::new(dir), &spec, &data).unwrap();
        eprintln!("wrote the line of {l} m to {dir}");
        return;
    }
    let value = |key: &str| {
        args.iter()
            .position(|a| a == key)
            .and_then(|i| args.get(i + 1))
            .and_then(|v| v.parse::<f64>().ok())
    };
    let mut settings = LineSettings::default();
    if let Some(n) = value("pilots") {
        settings.pilot_segments = n as usize;
    }
    if let Some(m) = value("segment") {
        settings.segment_m = m;
    }
    settings.false_alarm_rate_per_km = value("per-km");
    let nuisance_case = args.iter().any(|a| a == "nuisance-case");
    let profile = !args.iter().any(|a| a == "no-profile");
    let switches = args
        .iter()
        .position(|a| a == "nuisances")
        .and_then(|i| args.get(i + 1))
        .map(|list| {
            let mut sw = NuisanceSwitches::all(false);
            for w in list.split(',') {
                match w {
                    "speed" => sw.speed = true,
                    "clock" => sw.clock = true,
                    "carbody_mass" => sw.carbody_mass = true,
                    "gains" => sw.gains = true,
                    "offsets" => sw.offsets = true,
                    "fastener_stiffness" => sw.fastener_stiffness = true,
                    "fastener_damping" => sw.fastener_damping = true,
                    other => panic!("unknown nuisance {other}"),
                }
            }
            sw
        });
    // 1 km then 2 km, or the lengths named (4 km only when named)
    let named: Vec<f64> = [1000.0, 2000.0, 4000.0]
        .into_iter()
        .filter(|l| args.iter().any(|a| a.parse::<f64>().ok() == Some(*l)))
        .collect();
    let lengths = if named.is_empty() {
        vec![1000.0, 2000.0]
    } else {
        named
    };
    eprintln!(
        "{} threads; segments of {} m, overlap {} m, lead-in {} m, {} pilot(s); nuisances {:?}",
        rayon::current_num_threads(),
        settings.segment_m,
        settings.overlap_m,
        settings.lead_in_m,
        settings.pilot_segments,
        switches.map_or("all (the default)".to_string(), |s| format!("{s:?}"))
    );
    if let Some(dt) = value("dt-error") {
        time_step_error(dt);
        return;
    }
    let template = Case {
        seed: SEED,
        healthy: false,
        nuisance_case,
        fit_dt_s: value("dt"),
        free_offsets: args.iter().any(|a| a == "free-offsets"),
    };
    if let Some(k) = value("healthy") {
        let first = value("first-seed").map_or(101, |s| s as u64);
        healthy_lines(
            first..first + k as u64,
            lengths[0],
            &settings,
            profile,
            switches,
            template,
        );
        return;
    }
    let mut times = Vec::new();
    for l in lengths {
        times.push((l, run_line(l, &settings, profile, switches, template)));
    }
    if let [(l1, (t1, ..)), (l2, (t2, ..))] = times[..] {
        eprintln!(
            "linearity: {l2} m took {:.2} times {l1} m ({t2:.1} s / {t1:.1} s)",
            t2 / t1
        );
    }
}
