//! Benchmark of whole lines: a 1 km on-board pass at 80 km/h (wheelsets 1 and 4: contact
//! force, wheelset acceleration, rail deflection under the wheel; 1 kHz, 2 % noise; data
//! from a 4-element rail on a moving window with healthy scatter CoV 10 % and a German
//! low-disturbance rail profile that the fit is given; five failures with gamma 0.5 to 1,
//! two of them adjacent) identified in segments on this machine's cores. Prints the time of
//! every segment and of the line, the detections against the truth, and the peak memory.
//!
//! `cargo bench -p railtwin-identify --bench identify_line` runs 1 km then 2 km (the
//! ratio of their times is the linearity); `-- 1000` or `-- 2000` one of them;
//! `-- no-profile` fits without the rail profile (the data keep it); `-- pilots N`,
//! `-- segment M` change the line settings; `-- nuisances speed,clock` estimates only
//! these (default: every nuisance, as an experiment file without `[nuisance]`).

use std::time::Instant;

use railtwin_identify::line::{self, LineObserver, LineResult, LineSettings, SegmentOutcome};
use railtwin_identify::synth;
use railtwin_identify::{ExperimentSet, Method, NuisanceSwitches, Options};

/// The five failures of a line of `length_m`: `(x_m, gamma)` on fasteners at fixed
/// fractions of the line, the third and fourth adjacent.
fn failures(length_m: f64) -> Vec<(f64, f64)> {
    let ls = 0.625;
    let (x0, _) = synth::line_search_m(length_m);
    let at = |frac: f64| x0 + (frac * length_m / ls).round() * ls;
    vec![
        (at(0.13), 1.0),
        (at(0.37), 0.5),
        (at(0.55), 0.8),
        (at(0.55) + ls, 0.6),
        (at(0.81), 0.7),
    ]
}

struct Printer(Instant);

impl LineObserver for Printer {
    fn done(&self, o: &SegmentOutcome, pilot: bool) {
        eprintln!(
            "  {:7.1} s  {} {:3} ({:8.2} .. {:8.2} m): {} detection(s), {:3} runs, {:4} columns, {:5.1} s{}",
            self.0.elapsed().as_secs_f64(),
            if pilot { "pilot  " } else { "segment" },
            o.plan.index,
            o.plan.core_from_m,
            o.plan.core_to_m,
            o.detections.len(),
            o.forward_runs,
            o.sensitivity_columns,
            o.wall_s,
            o.error.as_deref().map(|e| format!("  FAILED: {e}")).unwrap_or_default()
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

fn run_line(
    length_m: f64,
    settings: &LineSettings,
    profile: bool,
    switches: Option<NuisanceSwitches>,
) -> (f64, bool) {
    let failed = failures(length_m);
    let dir = tempfile::tempdir().unwrap();
    let spec = synth::line_spec(length_m, &failed, 7);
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
    let t0 = Instant::now();
    let r: LineResult = line::identify_line(&set, &opts, settings, &Printer(t0)).unwrap();
    let wall = t0.elapsed().as_secs_f64();
    // the truth: the model's gamma of a failed fastener is 1 - its true support
    let truth = &data.truth.support;
    let mut ok = r.warnings.is_empty() && r.fasteners.len() == truth.len();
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
                eprintln!("  failure at {x:9.3} m (gamma {g}): MISSED");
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
    (wall, ok)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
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
    let lengths: Vec<f64> = [1000.0, 2000.0]
        .into_iter()
        .filter(|l| {
            let named = args.iter().any(|a| a == "1000" || a == "2000");
            !named || args.iter().any(|a| a.parse::<f64>().ok() == Some(*l))
        })
        .collect();
    eprintln!(
        "{} threads; segments of {} m, overlap {} m, lead-in {} m, {} pilot(s); nuisances {:?}",
        rayon::current_num_threads(),
        settings.segment_m,
        settings.overlap_m,
        settings.lead_in_m,
        settings.pilot_segments,
        switches.map_or("all (the default)".to_string(), |s| format!("{s:?}"))
    );
    let mut times = Vec::new();
    for l in lengths {
        times.push((l, run_line(l, &settings, profile, switches)));
    }
    if let [(l1, (t1, _)), (l2, (t2, _))] = times[..] {
        eprintln!(
            "linearity: {l2} m took {:.2} times {l1} m ({t2:.1} s / {t1:.1} s)",
            t2 / t1
        );
    }
}
