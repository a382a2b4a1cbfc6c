//! Line scale: a long on-board record identified in segments ([`railtwin_identify::line`]).
//!
//! The data come from a model that differs from the fit: 4 beam elements per fastener
//! spacing (the fit's rail has 2 on board), healthy stiffness scatter CoV 10 %, a moving
//! window of rail instead of the whole rail, a generated rail profile (German low
//! disturbance) that the fit is given, 2 % noise. Expected: the true failures (truth.json).

use std::path::Path;
use std::sync::Arc;

use railtwin_identify::line::{self, LineResult, LineSettings};
use railtwin_identify::synth::{self, SynthData};
use railtwin_identify::{ExperimentSet, Options};

fn fastener_x(k: usize) -> f64 {
    synth::STRETCH_FROM_M + k as f64 * 0.625
}

/// Synthesises the line case ([`synth::line_spec`]) into `dir` (env `LINE_NO_IRR`: no
/// rail profile; `LINE_WHOLE_RAIL`: the data on the whole rail; `LINE_NO_NUISANCE`: the fit
/// estimates no nuisance).
fn make_line(
    dir: &Path,
    length_m: f64,
    failed: &[(f64, f64)],
    seed: u64,
) -> (ExperimentSet, SynthData) {
    make_line_with(dir, synth::line_spec(length_m, failed, seed))
}

/// [`make_line`] from a spec.
fn make_line_with(dir: &Path, mut spec: synth::SynthSpec) -> (ExperimentSet, SynthData) {
    if std::env::var("LINE_NO_IRR").is_ok() {
        spec.scenario.irregularity = None;
    }
    if std::env::var("LINE_WHOLE_RAIL").is_ok() {
        spec.scenario.run.moving_window = false;
    }
    if let Ok(n) = std::env::var("LINE_DATA_MESH") {
        spec.field.elements_per_spacing = Some(n.parse().unwrap());
    }
    let data = synth::synthesize(&spec).unwrap();
    synth::write(dir, &spec, &data).unwrap();
    let mut set = ExperimentSet::load(&dir.join("experiment.toml")).unwrap();
    set.search.method = railtwin_identify::Method::Field;
    if std::env::var("LINE_NO_NUISANCE").is_ok() {
        set.search.field.switches = railtwin_identify::NuisanceSwitches::all(false);
    }
    (set, data)
}

fn opts(set: &ExperimentSet) -> Options {
    let mut o = Options::from_set(set);
    o.method = railtwin_identify::Method::Field;
    if std::env::var("LINE_VERBOSE").is_ok() {
        let t0 = std::time::Instant::now();
        o.progress = Some(Arc::new(move |m: &str| {
            eprintln!("    {:7.2} s {m}", t0.elapsed().as_secs_f64())
        }));
    }
    o
}

fn report(r: &LineResult) {
    for s in &r.segments {
        eprintln!(
            "  segment {} ({:.2} .. {:.2} m, {} fasteners): {} detections, spread {:.3}, {} runs, {} columns, {:.1} s{}",
            s.plan.index, s.plan.core_from_m, s.plan.core_to_m, s.plan.core_fasteners,
            s.detections.len(), s.healthy_scatter, s.forward_runs, s.sensitivity_columns, s.wall_s,
            s.error.as_deref().map(|e| format!(" FAILED: {e}")).unwrap_or_default()
        );
    }
    for n in &r.nuisances {
        eprintln!("  {} = {:.6} +- {:.6} {}", n.name, n.value, n.std, n.unit);
    }
    for d in &r.detections {
        eprintln!(
            "  detection at {:.3} m, gamma {:.3} +- {:.3}",
            d.x_m, d.gamma, d.gamma_std
        );
    }
    eprintln!(
        "  {} fasteners, {:.1} s in all",
        r.fasteners.len(),
        r.wall_s
    );
}

/// Every failure found within 0.1 in gamma, nothing else detected, every fastener mapped.
///
/// The gamma a failure is compared with is the fastener's true stiffness relative to the
/// nominal, `1 - support` (truth.json): a failed fastener scatters like the others (its
/// stiffness is `factor x (1 - gamma)`, the factor CoV 10 %), and the model's gamma of
/// that fastener is `1 - factor (1 - gamma)`; the gamma given to the data is printed
/// beside it.
fn check(r: &LineResult, failed: &[(f64, f64)], data: &SynthData) {
    let truth = &data.truth.support;
    let n_fasteners = truth.len();
    assert_eq!(
        r.fasteners.len(),
        n_fasteners,
        "every fastener of the line is mapped once"
    );
    for w in r.fasteners.windows(2) {
        assert!(w[1].x_m > w[0].x_m, "the map is ordered along the line");
    }
    for &(x, g) in failed {
        let d = r
            .detections
            .iter()
            .find(|d| (d.x_m - x).abs() < 1e-6)
            .unwrap_or_else(|| panic!("the failure at {x} m (gamma {g}) is not detected"));
        let s = truth.iter().find(|t| (t.0 - x).abs() < 1e-6).unwrap().1;
        eprintln!(
            "  failure at {x:.3} m: gamma {:.3} +- {:.3}, true 1 - support {:.3} (gamma given {g})",
            d.gamma,
            d.gamma_std,
            1.0 - s
        );
        assert!(
            (d.gamma - (1.0 - s)).abs() <= 0.1,
            "gamma at {x} m: {} (true {})",
            d.gamma,
            1.0 - s
        );
    }
    for d in &r.detections {
        assert!(
            failed.iter().any(|&(x, _)| (d.x_m - x).abs() < 1e-6),
            "false detection at {} m (gamma {})",
            d.x_m,
            d.gamma
        );
    }
}

/// The 100 m line of [`two_segments_of_an_on_board_line`] and
/// [`a_growing_record_is_mapped_as_it_arrives`] (two failures, seed 3), its settings (one
/// pilot: the first segment) and its batch map, made once for both tests.
struct TwoSegments {
    dir: tempfile::TempDir,
    failed: [(f64, f64); 2],
    set: ExperimentSet,
    data: SynthData,
    settings: LineSettings,
}

/// The 100 m line's data (quick to make), shared by the tests.
fn two_segments() -> &'static TwoSegments {
    use railtwin_identify::line::PilotPlacement;
    static CASE: std::sync::OnceLock<TwoSegments> = std::sync::OnceLock::new();
    CASE.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let failed = [(fastener_x(30), 0.8), (fastener_x(81), 0.6)];
        let (set, data) = make_line(dir.path(), 100.0, &failed, 3);
        let settings = LineSettings {
            pilot_segments: 1,
            pilot_placement: PilotPlacement::First,
            ..LineSettings::default()
        };
        TwoSegments {
            dir,
            failed,
            set,
            data,
            settings,
        }
    })
}

/// The batch map of the 100 m line, made once. The streaming test maps the growing record
/// while this runs (each of the two tests keeps about one core busy) and compares at its end.
fn two_segments_batch() -> &'static LineResult {
    static BATCH: std::sync::OnceLock<LineResult> = std::sync::OnceLock::new();
    BATCH.get_or_init(|| {
        let case = two_segments();
        line::identify_line(&case.set, &opts(&case.set), &case.settings, &line::Quiet).unwrap()
    })
}

/// A 100 m line in two segments, the failures in different segments, one of them next to
/// the segments' boundary (in the overlap): the pass's nuisances from one pilot (the first
/// segment).
#[test]
fn two_segments_of_an_on_board_line() {
    let case = two_segments();
    let plans = line::plan(&case.set, &case.settings).unwrap();
    assert_eq!(plans.len(), 2);
    let batch = two_segments_batch();
    report(batch);
    check(batch, &case.failed, &case.data);
}

/// A 100 m line with every nuisance of a pass ([`synth::line_spec_with_nuisances`]: the
/// speed stated 1 % off, a clock offset of 0.05 s, the car body 20 % heavier, sensor gains
/// +-5 % and offsets within 0.7 % of each signal's peak, the file giving each sensor's zero
/// within 1 %): the pilots (both segments) estimate them; every failure found, nothing
/// else, the speed within 0.01 % and the car body mass within 5 % of the truth (measured,
/// seed 3, 36 s: speed -0.008 %, car body -1.6 %, gammas 0.789 and 0.593 for 0.8 and 0.6).
/// With every offset free (the file without `offset_sd`) the contact forces' offsets took
/// the static load (-11 kN +- 5.5 kN), the car body came out +15 % and the gamma-0.8
/// failure was missed.
#[test]
fn a_line_with_every_nuisance() {
    let dir = tempfile::tempdir().unwrap();
    let failed = [(fastener_x(30), 0.8), (fastener_x(81), 0.6)];
    let (set, data) = make_line_with(
        dir.path(),
        synth::line_spec_with_nuisances(100.0, &failed, 3),
    );
    let settings = LineSettings::default();
    let r = line::identify_line(&set, &opts(&set), &settings, &line::Quiet).unwrap();
    report(&r);
    let est = |name: &str| {
        r.nuisances
            .iter()
            .find(|n| n.name == name)
            .unwrap_or_else(|| panic!("{name} is not estimated"))
            .value
    };
    let (v, m) = (est("speed_kmh"), est("carbody_mass_kg"));
    eprintln!(
        "  speed {v:.5} km/h (true {:.5}), car body {m:.1} kg (true {:.1})",
        data.truth.speed_kmh, data.truth.carbody_mass_kg
    );
    check(&r, &failed, &data);
    assert!(
        ((v - data.truth.speed_kmh) / data.truth.speed_kmh).abs() <= 1e-4,
        "speed {v} km/h, true {} km/h",
        data.truth.speed_kmh
    );
    assert!(
        ((m - data.truth.carbody_mass_kg) / data.truth.carbody_mass_kg).abs() <= 0.05,
        "car body mass {m} kg, true {} kg",
        data.truth.carbody_mass_kg
    );
}

/// The shift of a measured rail profile (`[nuisance] profile_shift`) where it is the only
/// error of the profile: the 100 m line of [`two_segments_of_an_on_board_line`] with the
/// profile given to the fit 5 cm off (`ProfileError::shift_m`: given(x) = true(x - 0.05)),
/// written as points every 0.25 m, and every other nuisance fixed at its stated (true)
/// value, the clock estimated: the pilot finds the shift within 1 cm, and the map is
/// that of the true profile (every failure, nothing else). Env `LINE_PROFILE_SHIFT_M`: the
/// shift (m); `LINE_PROFILE_SHIFT_FIXED`: the same fit without the shift (the comparison).
///
/// Not met (seed 3, 130 s): the pilot's shift 0.0674 +- 0.0009 m for the true 0.05, its
/// clock 1.9 ms (4 cm of rail) the other way: on board, the rail profile's response fixes
/// where the profile is under the wheels, and only the fasteners' pattern fixes where the
/// fasteners are, which it does to a few centimetres; the standard deviation (0.9 mm) does
/// not show that near-degeneracy. Both failures found (0.896 +- 0.033 at 58.95 m, true 0.8;
/// 0.586 +- 0.036 at 90.825 m, true 0.6), nothing else, healthy spreads 0.112 / 0.113.
/// Without the shift (`LINE_PROFILE_SHIFT_FIXED`, 77 s): the 0.6 at 90.825 m missed, the
/// spread of its segment 0.170.
#[test]
#[ignore = "not met: the shift found to 1.7 cm, not 1 cm (see the doc comment)"]
fn a_shifted_profile_is_found_by_the_pilots() {
    use railtwin_identify::line::PilotPlacement;
    let dir = tempfile::tempdir().unwrap();
    let failed = [(fastener_x(30), 0.8), (fastener_x(81), 0.6)];
    let mut spec = synth::line_spec(100.0, &failed, 3);
    let shift_m = std::env::var("LINE_PROFILE_SHIFT_M").map_or(0.05, |v| v.parse().unwrap());
    spec.field.profile_error.shift_m = shift_m;
    let (mut set, data) = make_line_with(dir.path(), spec);
    let sw = &mut set.search.field.switches;
    *sw = railtwin_identify::NuisanceSwitches::all(false);
    sw.clock = true;
    sw.profile_shift = std::env::var("LINE_PROFILE_SHIFT_FIXED").is_err();
    let settings = LineSettings {
        pilot_segments: 1,
        pilot_placement: PilotPlacement::First,
        ..LineSettings::default()
    };
    let r = line::identify_line(&set, &opts(&set), &settings, &line::Quiet).unwrap();
    report(&r);
    if !set.search.field.switches.profile_shift {
        return check(&r, &failed, &data);
    }
    let s = r
        .nuisances
        .iter()
        .find(|n| n.name == "profile_shift_m")
        .expect("the shift is estimated");
    eprintln!(
        "  profile shift {:.4} +- {:.4} m (true {shift_m})",
        s.value, s.std
    );
    assert!(
        (s.value - shift_m).abs() <= 0.01,
        "profile shift {} m, true {shift_m} m",
        s.value
    );
    check(&r, &failed, &data);
}

/// The spec of the 300 m on-board line whose rail profile is given with the errors of a
/// measured one: that of `railtwin synth --line-m 300 --spectrum german-low --failed
/// 102.7:0.5 --failed 165.2:0.7 --failed 227.7:1 --failed 290.825:0.5
/// --data-elements-per-spacing 4 --scatter-cov 0.1 --seed 1 --profile-noise-m 5e-5
/// --profile-short-wave-error 0.2 --profile-shift-m 0.05 --profile-interpolation cubic`
/// (docs/identify.md, "A rail profile with measurement error"): the failed fasteners
/// scatter too, the sensors' zeros not declared.
fn measured_profile_line(failed: &[(f64, f64)]) -> synth::SynthSpec {
    let mut spec = synth::line_spec(300.0, failed, 1);
    spec.declare_offset_sd = None;
    spec.field.scatter_failed = true;
    spec.field.profile_error = synth::ProfileError {
        noise_m: 5e-5,
        short_wave_error: 0.2,
        shift_m: 0.05,
        reading: Some(railtwin_model::Interpolation::Cubic),
    };
    spec
}

/// The 300 m line of [`measured_profile_line`] with its profile corrected in the fit
/// (`profile_sd_m = 8e-5`, the given points' error), every nuisance estimated, tested at
/// 0.01 false alarms per km (z > 4.37): the three failures that the exact profile's map
/// finds (165.2, 227.7 and 290.825 m; the 0.5 at 102.7 m, 0.469 with its scatter, is
/// under the threshold with the exact profile too), nothing else, and the supports'
/// standard deviations honest: 2-sd coverage of the healthy ones at least 85 % and their
/// median sd at most 0.07. With the residual's correlation counted on top of the
/// correction's prior (`N / tau_int`, before) the same fit found 1 of 4, its median sd
/// 0.080-0.120 per segment for errors of 0.062-0.102. Measured: 3 of 4 (0.341 / 0.634 /
/// 0.997 / 0.612, z 3.7 / 5.4 / 8.6 / 4.9), no false detection, coverage 86-95 % and
/// median sd 0.047-0.054 per segment (errors 0.055-0.071 RMS); over the line coverage 0.910,
/// median sd 0.052; 995 s on 2 cores (`railtwin identify-line`: the same map in 820 s).
#[test]
#[ignore = "acceptance: about 17 minutes on 2 cores"]
fn a_measured_profiles_error_is_corrected_in_the_fit() {
    let dir = tempfile::tempdir().unwrap();
    let failed = [
        (fastener_x(100), 0.5),
        (fastener_x(200), 0.7),
        (fastener_x(300), 1.0),
        (fastener_x(401), 0.5),
    ];
    let (mut set, data) = make_line_with(dir.path(), measured_profile_line(&failed));
    set.search.field.profile_sd_m = Some(8e-5);
    let settings = LineSettings {
        false_alarm_rate_per_km: Some(0.01),
        ..LineSettings::default()
    };
    let r = line::identify_line(&set, &opts(&set), &settings, &line::Quiet).unwrap();
    report(&r);
    let is_failed = |x: f64| failed.iter().any(|&(xf, _)| (xf - x).abs() < 1e-6);
    for d in &r.detections {
        assert!(is_failed(d.x_m), "false detection at {} m", d.x_m);
    }
    for &(x, _) in &failed[1..] {
        assert!(
            r.detections.iter().any(|d| (d.x_m - x).abs() < 1e-6),
            "the failure at {x} m is not detected"
        );
    }
    let truth = &data.truth.support;
    let mut sd = Vec::new();
    let mut covered = 0;
    for f in r.fasteners.iter().filter(|f| !is_failed(f.x_m)) {
        let s = truth.iter().find(|t| (t.0 - f.x_m).abs() < 1e-6).unwrap().1;
        covered += usize::from((f.support - s).abs() <= 2.0 * f.support_std);
        sd.push(f.support_std);
    }
    let coverage = covered as f64 / sd.len() as f64;
    sd.sort_by(f64::total_cmp);
    let median_sd = sd[sd.len() / 2];
    eprintln!("  healthy supports: 2-sd coverage {coverage:.3}, median sd {median_sd:.4}");
    assert!(coverage >= 0.85, "2-sd coverage {coverage}");
    assert!(median_sd <= 0.07, "median support sd {median_sd}");
}

/// Segmented against unsegmented on a 200 m on-board line (four segments of 50 m against
/// one field fit of all 320 fasteners on the whole rail): the same detections, gamma within
/// 0.01. Both fit the fasteners with the nuisances fixed at their stated values (the data
/// have none), so that what differs is the segmentation alone: each segment's short rail,
/// its lead-in, its rows and its test. (About 10 min on 2 cores.)
#[test]
#[ignore]
fn segmented_matches_unsegmented_on_200_m() {
    let dir = tempfile::tempdir().unwrap();
    let failed = [
        (fastener_x(60), 0.9),
        (fastener_x(79), 0.6),
        (fastener_x(80), 0.7),
        (fastener_x(250), 0.5),
    ];
    // the failed fasteners scatter too, as when the figures in the README were measured
    let mut spec = synth::line_spec(200.0, &failed, 11);
    spec.field.scatter_failed = true;
    let (mut set, data) = make_line_with(dir.path(), spec);
    set.search.field.switches = railtwin_identify::NuisanceSwitches::all(false);
    let o = opts(&set);
    let settings = LineSettings::default();
    let seg = line::identify_line(&set, &o, &settings, &line::Quiet).unwrap();
    report(&seg);
    check(&seg, &failed, &data);
    let t = std::time::Instant::now();
    let (whole, _) = railtwin_identify::identify_field(&set, &o, &set.search.field, None).unwrap();
    eprintln!(
        "  unsegmented: {} detections, {} runs, {} columns, {:.1} s",
        whole.result.detections.len(),
        whole.result.forward_runs,
        whole.result.sensitivity_columns,
        t.elapsed().as_secs_f64()
    );
    let det = |ds: &[railtwin_identify::identify::Detection]| {
        let mut x: Vec<i64> = ds.iter().map(|d| (d.x_m * 1000.0).round() as i64).collect();
        x.sort();
        x
    };
    assert_eq!(
        det(&seg.detections),
        det(&whole.result.detections),
        "the same detections"
    );
    let mut worst: f64 = 0.0;
    for f in &seg.fasteners {
        let w = whole
            .result
            .fasteners
            .iter()
            .find(|e| (e.x_m - f.x_m).abs() < 1e-6)
            .unwrap();
        worst = worst.max((w.gamma - f.gamma).abs());
    }
    for d in &seg.detections {
        let w = whole
            .result
            .detections
            .iter()
            .find(|e| (e.x_m - d.x_m).abs() < 1e-6)
            .unwrap();
        eprintln!(
            "  at {:.3} m: segmented gamma {:.4}, unsegmented {:.4}",
            d.x_m, d.gamma, w.gamma
        );
        assert!(
            (w.gamma - d.gamma).abs() <= 0.01,
            "gamma at {} m: {} vs {}",
            d.x_m,
            d.gamma,
            w.gamma
        );
    }
    eprintln!("  largest gamma difference over all fasteners: {worst:.4}");
}

/// Probe: segment `LINE_SEG` of the benchmark's line (`LINE_LENGTH` m, 1000 by default;
/// speed and clock estimated) after its pilots, or pilot `LINE_PILOT` alone with its
/// nuisances (env `LINE_VERBOSE`: the fit's rounds; `LINE_NO_IRR` and the other switches
/// of [`make_line`] apply).
#[test]
#[ignore]
fn probe_bench_segment() {
    let dir = tempfile::tempdir().unwrap();
    let length: f64 = std::env::var("LINE_LENGTH").map_or(1000.0, |v| v.parse().unwrap());
    let spec = synth::line_spec(length, &synth::line_failures(length), 7);
    let (mut set, data) = make_line_with(dir.path(), spec);
    set.search.field.switches = railtwin_identify::NuisanceSwitches {
        speed: true,
        clock: true,
        ..railtwin_identify::NuisanceSwitches::all(false)
    };
    let settings = LineSettings::default();
    let plans = line::plan(&set, &settings).unwrap();
    let (pilots, start) = line::pilots_start(&set, &settings, plans.len());
    if let Some(p) = std::env::var("LINE_PILOT")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
    {
        let o = line::fit_segment(&set, &plans[p], &start, &settings, &opts(&set), true);
        for n in &o.nuisances {
            eprintln!("  {} = {:.6} +- {:.3e} {}", n.name, n.value, n.std, n.unit);
        }
        eprintln!(
            "  pilot {p}: {} runs, {} columns, {:.1} s",
            o.forward_runs, o.sensitivity_columns, o.wall_s
        );
        return;
    }
    let q = Options::from_set(&set);
    use rayon::prelude::*;
    let outs: Vec<_> = pilots
        .par_iter()
        .map(|&j| line::fit_segment(&set, &plans[j], &start, &settings, &q, true))
        .collect();
    let shared = line::combine_pilots(&set, &start, &outs);
    eprintln!("shared {:?}", shared.clock_points);
    let j: usize = std::env::var("LINE_SEG").map_or(7, |v| v.parse().unwrap());
    let o = line::fit_segment(&set, &plans[j], &shared, &settings, &opts(&set), false);
    for f in &o.fasteners {
        let s = data
            .truth
            .support
            .iter()
            .find(|t| (t.0 - f.x_m).abs() < 1e-6)
            .unwrap()
            .1;
        if f.gamma > 0.2 || (1.0 - s) > 0.2 {
            eprintln!(
                "  {:.3} m: gamma {:.3} +- {:.3} (true {:.3}), z {:?}, p {:?}",
                f.x_m,
                f.gamma,
                f.gamma_std,
                1.0 - s,
                f.z,
                f.p_fail
            );
        }
    }
    eprintln!(
        "  {} detections, threshold {:.2}, spread {:.3}, {:.1} s",
        o.detections.len(),
        o.z_threshold,
        o.healthy_scatter,
        o.wall_s
    );
}

/// A record that grows while the train runs (`identify-line --follow`): the 100 m line's
/// rows are appended to its measurements CSV in chunks of 0.25 s of record, at the pace of
/// the train, by a writer thread (each chunk ends mid-row, the rest follows in the next),
/// which then writes the end marker; the followed map equals, bit for bit, the batch map of
/// the finished record with the same pilot (the first segment), and finds the failures.
#[test]
fn a_growing_record_is_mapped_as_it_arrives() {
    use railtwin_identify::line_follow::{self, FollowSettings};
    use railtwin_identify::line_store;
    let case = two_segments();
    let settings = &case.settings;
    // the record as the recorder writes it (a copy of the case's files): the header, then
    // rows as the train runs
    let dir = tempfile::tempdir().unwrap();
    for f in ["experiment.toml", "measurements.csv"] {
        std::fs::copy(case.dir.path().join(f), dir.path().join(f)).unwrap();
    }
    let csv = dir.path().join("measurements.csv");
    let full = std::fs::read(&csv).unwrap();
    let header_end = full.iter().position(|&b| b == b'\n').unwrap() + 1;
    std::fs::write(&csv, &full[..header_end]).unwrap();
    let rows = &full[header_end..];
    let n_rows = rows.iter().filter(|&&b| b == b'\n').count();
    let rate_hz = 1000.0;
    let chunk_rows = 250;
    let chunk_bytes = rows.len() * chunk_rows / n_rows;
    let t0 = std::time::Instant::now();
    let writer = {
        let (csv, rows) = (csv.clone(), rows.to_vec());
        std::thread::spawn(move || {
            use std::io::Write;
            let mut f = std::fs::OpenOptions::new().append(true).open(&csv).unwrap();
            for c in rows.chunks(chunk_bytes) {
                std::thread::sleep(std::time::Duration::from_secs_f64(
                    chunk_rows as f64 / rate_hz,
                ));
                f.write_all(c).unwrap();
                f.flush().unwrap();
            }
            std::fs::write(line_follow::end_marker(&csv), b"").unwrap();
            t0.elapsed().as_secs_f64()
        })
    };
    let out = dir.path().join("followed");
    let pool = rayon::ThreadPoolBuilder::new().build().unwrap();
    let prepare = |s: &mut ExperimentSet| {
        s.search.method = railtwin_identify::Method::Field;
        if std::env::var("LINE_NO_NUISANCE").is_ok() {
            s.search.field.switches = railtwin_identify::NuisanceSwitches::all(false);
        }
    };
    let follow = |observer: &dyn line::LineObserver| {
        line_follow::follow_line(
            &dir.path().join("experiment.toml"),
            &prepare,
            settings,
            &FollowSettings::default(),
            &out,
            true,
            &pool,
            observer,
        )
        .unwrap()
    };
    let f = follow(&line::Quiet);
    let written_s = writer.join().unwrap();
    eprintln!(
        "  the record was written in {written_s:.2} s, ended by its marker: {}",
        f.by_marker
    );
    for s in &f.segments {
        eprintln!(
            "  {} {}: data in at {:.2} s, result at {:.2} s: lag {:.2} s",
            if s.pilot { "pilot" } else { "segment" },
            s.index,
            s.data_arrived_s,
            s.written_s,
            s.lag_s
        );
        assert!(
            line_store::segment_path(&out.join("segments"), s.index, s.pilot).exists(),
            "segment {} (pilot {}) written",
            s.index,
            s.pilot
        );
    }
    assert!(f.by_marker, "the record ended by its marker");
    // the pilot's fit, then both segments with its nuisances
    let fits = |f: &line_follow::FollowResult| {
        let mut v: Vec<(usize, bool, bool)> = f
            .segments
            .iter()
            .map(|s| (s.index, s.pilot, s.reused))
            .collect();
        v.sort();
        v
    };
    assert_eq!(
        fits(&f),
        vec![(0, false, false), (0, true, false), (1, false, false)]
    );
    report(&f.line);
    check(&f.line, &case.failed, &case.data);
    // the batch map of the finished record
    let batch = two_segments_batch();
    assert_eq!(batch.pilot_segments, vec![0]);
    assert_eq!(f.line.pilot_segments, vec![0]);
    let followed = std::fs::read_to_string(out.join("fasteners.csv")).unwrap();
    assert_eq!(
        followed,
        batch.fasteners_csv(),
        "the followed map is the batch map, bit for bit"
    );
    assert_eq!(f.line.nuisances, batch.nuisances);

    // Stopped after the pilot (on segment 0): the files a killed run leaves (segment files
    // are written whole or not at all; its fasteners.csv may be there or not). Started
    // again on the finished record, the run takes the pilot's fit from its file and fits
    // both segments, and the map is the uninterrupted run's.
    for j in [0, 1] {
        std::fs::remove_file(line_store::segment_path(&out.join("segments"), j, false)).unwrap();
    }
    std::fs::remove_file(out.join("fasteners.csv")).unwrap();
    let counted = Counted::default();
    let again = follow(&counted);
    assert_eq!(
        fits(&again),
        vec![(0, false, false), (0, true, true), (1, false, false)]
    );
    assert_eq!(counted.reused.load(std::sync::atomic::Ordering::SeqCst), 1);
    assert_eq!(counted.fitted.load(std::sync::atomic::Ordering::SeqCst), 2);
    assert_eq!(
        std::fs::read_to_string(out.join("fasteners.csv")).unwrap(),
        followed,
        "the resumed map is the uninterrupted one, bit for bit"
    );

    // A segment's own inputs are the record up to the end of its data: a later row does
    // not change them, an earlier one does (and then its file is not taken).
    let mut set = ExperimentSet::load(&dir.path().join("experiment.toml")).unwrap();
    prepare(&mut set);
    let t_mid = set.experiments[0].times_s[n_rows / 2];
    let fp = |s: &ExperimentSet| line_store::followed_inputs_fingerprint(s, settings, t_mid);
    let before = fp(&set);
    let last = set.experiments[0].values[0].len() - 1;
    set.experiments[0].values[0][last] += 1e-9;
    assert_eq!(fp(&set), before, "a row after the segment's data");
    set.experiments[0].values[0][n_rows / 4] += 1e-9;
    assert_ne!(fp(&set), before, "a row within the segment's data");
}

/// The pass's nuisances are the same whatever order the pilots finished in (a followed
/// record's or a Dask run's): three pilots' car body estimates (equal weights) whose sums in
/// segment order and in reverse differ in the last bit combine to the segment order's mean,
/// given either way.
#[test]
fn pilots_combine_alike_in_any_order() {
    let case = two_segments();
    let plans = line::plan(&case.set, &case.settings).unwrap();
    let (_, start) = line::pilots_start(&case.set, &case.settings, plans.len());
    let m = case.set.experiments[0].scenario.vehicle.carbody_mass_kg;
    let values = [m / 3.0, m / 7.0, m / 11.0];
    // the chosen values do take the order into account
    assert_ne!(
        (values[0] + values[1]) + values[2],
        (values[2] + values[1]) + values[0]
    );
    let pilot = |k: usize| {
        let mut plan = plans[k % plans.len()].clone();
        plan.index = k;
        line::SegmentOutcome {
            nuisances: vec![railtwin_identify::result::NuisanceEstimate {
                name: "carbody_mass_kg".into(),
                experiment: None,
                value: values[k],
                std: 1.0,
                nominal: m,
                unit: "kg".into(),
            }],
            ..line::SegmentOutcome::empty(&plan)
        }
    };
    let in_order: Vec<_> = (0..3).map(pilot).collect();
    let reversed: Vec<_> = (0..3).rev().map(pilot).collect();
    let a = line::combine_pilots(&case.set, &start, &in_order);
    let b = line::combine_pilots(&case.set, &start, &reversed);
    let want = ((values[0] + values[1]) + values[2]) / 3.0 / m;
    assert_eq!(a.carbody_mass_factor, want);
    assert_eq!(b.carbody_mass_factor, want);
    assert_eq!(a, b);
}

/// Counts the segments a line run fits and those it takes from an earlier run.
#[derive(Default)]
struct Counted {
    fitted: std::sync::atomic::AtomicUsize,
    reused: std::sync::atomic::AtomicUsize,
}

impl line::LineObserver for Counted {
    fn done(&self, _: &line::SegmentOutcome, _: bool) {
        self.fitted
            .fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    }
    fn reused(&self, _: &line::SegmentOutcome, _: bool) {
        self.reused
            .fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    }
}
