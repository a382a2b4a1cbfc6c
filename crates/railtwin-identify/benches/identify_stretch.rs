//! Benchmark of the issue: identify all fasteners of a 50 m stretch (81 fasteners) from one
//! pass of 17 wayside rail displacement sensors at 1 kHz (2 % noise, two failures), target
//! at most 60 s on 2 cores. Prints forward runs, sensitivity columns and wall time.
//!
//! `cargo bench -p railtwin-identify --bench identify_stretch` runs the benchmark once;
//! `... -- table` also runs the README table: detection vs noise (1, 2, 5, 10 %), vs sensor
//! spacing, with on-board signals only, and the full (non-sparse) method for comparison;
//! `... -- field` runs the field-like case (data from a 4-element rail with healthy scatter
//! CoV 10 %, speed +2 %, clock 0.05 s, gains +-5 %, offsets, car body +25 %) with the field
//! method, with every nuisance estimated and with none, and on board only (`-- field
//! on-board`: that row alone; `-- field wayside`: the two wayside rows alone), and prints
//! the table of the README's field section; `... -- model-form` runs the two speed targets
//! of model-form error: the wayside case (a Timoshenko rail on 0.156 m pads, an off-nominal
//! vehicle, fitted with the paper's model; target 90 s) and a 90 m on-board pass of one
//! wheelset (speed 1.5 % off, car body +20 %, a 4-element rail; target 120 s).

/// The command line's allocator (see its `main.rs`), so that the benchmark times what a
/// user's run takes.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

use std::time::Instant;

use railtwin_identify::experiment::{Method, Quantity, Sensor};
use railtwin_identify::synth::FieldEffects;
use railtwin_identify::synth::{self, SynthSpec, STRETCH_FROM_M, STRETCH_TO_M};
use railtwin_identify::{identify, ExperimentSet, InProcessModel, NuisanceSwitches, Options};
use railtwin_model::FailedFastener;

/// The failures of the benchmark: fastener 10 of the stretch (at a sensor) and 47 (between).
const FAILED: [(f64, f64); 2] = [(46.45, 0.9), (69.575, 0.4)];

struct Row {
    label: String,
    found: usize,
    false_detections: usize,
    max_gamma_error: f64,
    max_healthy_gamma: f64,
    within_2_std: usize,
    forward_runs: u64,
    columns: u64,
    wall_s: f64,
}

/// Synthetic data in a temporary directory, loaded through its experiment file, and the
/// truth.
type ExperimentData = (tempfile::TempDir, ExperimentSet, synth::SynthData);

/// Synthetic data of the stretch with these failures, written to a temporary directory and
/// loaded back through its experiment file.
fn synthesize(
    failed: &[(f64, f64)],
    sensors: Vec<Sensor>,
    noise: f64,
    seed: u64,
    field: FieldEffects,
) -> ExperimentData {
    let mut sc = synth::stretch_scenario();
    sc.track.failed_fasteners = failed
        .iter()
        .map(|&(x_m, gamma)| FailedFastener { x_m, gamma })
        .collect();
    synthesize_spec(SynthSpec {
        scenario: sc,
        sensors,
        rate_hz: 1000.0,
        noise_fraction: noise,
        seed,
        search_x_m: (STRETCH_FROM_M, STRETCH_TO_M),
        declare_noise: false,
        declare_offset_sd: None,
        field,
    })
}

/// The data of `spec`, written to a temporary directory and loaded back.
fn synthesize_spec(spec: SynthSpec) -> ExperimentData {
    let dir = tempfile::tempdir().unwrap();
    let data = synth::synthesize(&spec).unwrap();
    synth::write(dir.path(), &spec, &data).unwrap();
    let set = ExperimentSet::load(&dir.path().join("experiment.toml")).unwrap();
    (dir, set, data)
}

fn run(label: &str, sensors: Vec<Sensor>, noise: f64, seed: u64, method: Method) -> Row {
    let (_dir, set, _) = synthesize(&FAILED, sensors, noise, seed, FieldEffects::default());
    let mut opts = Options::from_set(&set);
    opts.method = method;
    let t0 = Instant::now();
    let model = InProcessModel::new(&set);
    let r = identify(&set, &model, &opts).unwrap().result;
    let wall_s = t0.elapsed().as_secs_f64();
    let is_failed = |x: f64| FAILED.iter().any(|&(xf, _)| (xf - x).abs() < 1e-6);
    let mut row = Row {
        label: label.to_string(),
        found: 0,
        false_detections: 0,
        max_gamma_error: 0.0,
        max_healthy_gamma: 0.0,
        within_2_std: 0,
        forward_runs: r.forward_runs,
        columns: r.sensitivity_columns,
        wall_s,
    };
    for d in &r.detections {
        if is_failed(d.x_m) {
            row.found += 1;
        } else {
            row.false_detections += 1;
        }
    }
    for f in &r.fasteners {
        match FAILED.iter().find(|&&(xf, _)| (xf - f.x_m).abs() < 1e-6) {
            Some(&(_, g)) => {
                row.max_gamma_error = row.max_gamma_error.max((f.gamma - g).abs());
                if (f.gamma - g).abs() <= 2.0 * f.gamma_std {
                    row.within_2_std += 1;
                }
            }
            None => row.max_healthy_gamma = row.max_healthy_gamma.max(f.gamma),
        }
    }
    row
}

fn print(rows: &[Row]) {
    println!("| case | failures found | false detections | max abs gamma error | max healthy gamma | true gamma within 2 std | forward runs | sensitivity columns | wall s |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        println!(
            "| {} | {}/2 | {} | {:.3} | {:.3} | {}/2 | {} | {} | {:.1} |",
            r.label,
            r.found,
            r.false_detections,
            r.max_gamma_error,
            r.max_healthy_gamma,
            r.within_2_std,
            r.forward_runs,
            r.columns,
            r.wall_s
        );
    }
}

fn wayside(every: usize) -> Vec<Sensor> {
    synth::wayside_sensors(
        &synth::stretch_scenario(),
        Quantity::RailDisplacement,
        every,
        STRETCH_FROM_M,
        STRETCH_TO_M,
    )
}

fn on_board() -> Vec<Sensor> {
    synth::on_board_sensors(&[0, 3])
}

/// `set` fitted with the field method, and the wall time, s.
fn fit_field(set: &mut ExperimentSet) -> (railtwin_identify::IdentifyResult, f64) {
    set.search.method = Method::Field;
    let opts = Options::from_set(set);
    let t0 = Instant::now();
    let model = InProcessModel::new(set);
    let r = identify(set, &model, &opts).unwrap().result;
    (r, t0.elapsed().as_secs_f64())
}

/// One field-method run on field-like data: prints a table row.
fn field_row(
    label: &str,
    sensors: Vec<Sensor>,
    switches: NuisanceSwitches,
    seed: u64,
    field: FieldEffects,
) {
    let (_dir, mut set, data) = synthesize(&FAILED_FIELD, sensors, 0.02, seed, field);
    set.search.field.switches = switches;
    let (r, wall_s) = fit_field(&mut set);
    let f = r.field.as_ref().unwrap();
    let t = &data.truth;
    let found = FAILED_FIELD
        .iter()
        .filter(|&&(x, _)| r.detections.iter().any(|d| (d.x_m - x).abs() < 1e-6))
        .count();
    let false_det = r.detections.len() - found;
    let gerr = FAILED_FIELD
        .iter()
        .map(|&(x, g)| {
            let e = r
                .fasteners
                .iter()
                .find(|e| (e.x_m - x).abs() < 1e-6)
                .unwrap();
            (e.gamma - g).abs()
        })
        .fold(0.0, f64::max);
    let nuis = |name: &str| f.nuisances.iter().find(|n| n.name == name).map(|n| n.value);
    let speed = nuis("speed_kmh").map_or("-".into(), |v| {
        format!("{:+.3} %", 100.0 * (v / t.speed_kmh - 1.0))
    });
    let clock = nuis("clock_offset_s").map_or("-".into(), |v| {
        format!("{:+.2} ms", 1e3 * (v - t.clock_offset_s))
    });
    let mass = nuis("carbody_mass_kg").map_or("-".into(), |v| {
        format!("{:+.1} %", 100.0 * (v / t.carbody_mass_kg - 1.0))
    });
    let covered = r
        .fasteners
        .iter()
        .zip(&t.support)
        .filter(|(e, &(_, s))| (e.support.unwrap() - s).abs() <= 2.0 * e.support_std.unwrap())
        .count();
    println!(
        "| {label} | {found}/2 | {false_det} | {gerr:.3} | {speed} | {clock} | {mass} | {covered}/{} | {:.3} | {} | {} | {wall_s:.1} |",
        r.fasteners.len(),
        f.healthy_scatter,
        r.forward_runs,
        r.sensitivity_columns
    );
}

/// The failures of the field-like case: at a sensor (gamma 1) and between sensors (0.5).
const FAILED_FIELD: [(f64, f64); 2] = [(46.45, 1.0), (69.575, 0.5)];

fn field_table() {
    println!("| case | failures found | false detections | max abs gamma error | speed error | clock error | car body mass error | true support within 2 std | healthy spread | forward runs | sensitivity columns | wall s |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    let only = std::env::args().any(|a| a == "on-board");
    if !only {
        field_row(
            "field-like, every nuisance estimated (benchmark)",
            wayside(5),
            NuisanceSwitches::default(),
            1,
            FieldEffects::field_like(),
        );
        field_row(
            "field-like, no nuisance estimated",
            wayside(5),
            NuisanceSwitches::all(false),
            1,
            FieldEffects::field_like(),
        );
    }
    if std::env::args().any(|a| a == "wayside") {
        return;
    }
    // on board the record's times are referenced to the vehicle's position (odometry): no
    // clock offset in the data, none estimated
    let mut on_board_effects = FieldEffects::field_like();
    on_board_effects.clock_offset_s = 0.0;
    field_row(
        "field-like but position-referenced (no clock offset), on board only (wheelsets 1 and 4), every other nuisance",
        on_board(),
        NuisanceSwitches {
            clock: false,
            ..NuisanceSwitches::default()
        },
        1,
        on_board_effects,
    );
}

/// One field-method fit with the defaults and the discrepancy term: what it found against `failed`, its wall time
/// against `target_s`.
fn model_form_row(label: &str, failed: &[(f64, f64)], made: ExperimentData, target_s: f64) {
    let (_dir, mut set, _data) = made;
    set.search.field.discrepancy = true;
    let (r, wall_s) = fit_field(&mut set);
    let f = r.field.as_ref().unwrap();
    let found: Vec<String> = failed
        .iter()
        .filter_map(|&(x, g)| {
            r.detections
                .iter()
                .find(|d| (d.x_m - x).abs() < 1e-6)
                .map(|d| format!("{x} m {:.3} (true {g})", d.gamma))
        })
        .collect();
    let false_det = r.detections.len() - found.len();
    let a = f.adequacy.as_ref().unwrap();
    println!(
        "| {label} | {}/{}: {} | {false_det} | {:.3} | {} | {wall_s:.1} (target {target_s}: {}) |",
        found.len(),
        failed.len(),
        found.join(", "),
        f.healthy_scatter,
        match (a.model_explains_data, a.detections_reliable) {
            (true, _) => "explained",
            (false, true) => "not explained, detections reliable",
            (false, false) => "not explained, detections not reliable",
        },
        if wall_s <= target_s { "ok" } else { "SLOWER" }
    );
}

/// The speed targets of model-form error (see the module's doc).
fn model_form_table() {
    println!("| case | failures found | false detections | healthy spread | adequacy | wall s |");
    println!("|---|---|---|---|---|---|");
    let failed = [(58.95, 0.6), (78.95, 0.8)];
    let field = FieldEffects {
        scatter_cov: 0.1,
        scatter_failed: false,
        ..FieldEffects::default().with_model_form_error()
    };
    model_form_row(
        "wayside, model-form error, the paper's model",
        &failed,
        synthesize(&failed, wayside(5), 0.02, 1, field),
        90.0,
    );
    let failed = [(58.95, 0.6), (95.2, 0.8)];
    let mut spec = synth::line_spec(90.0, &failed, 1);
    spec.scenario.irregularity = None;
    spec.sensors = synth::on_board_sensors(&[0]);
    spec.field.speed_factor = 1.015;
    spec.field.carbody_mass_factor = 1.2;
    model_form_row(
        "on board, one wheelset, 90 m, speed 1.5 % off, car body +20 %",
        &failed,
        synthesize_spec(spec),
        120.0,
    );
}

fn main() {
    if std::env::args().any(|a| a == "model-form") {
        model_form_table();
        return;
    }
    if std::env::args().any(|a| a == "field") {
        field_table();
        return;
    }
    let table = std::env::args().any(|a| a == "table");
    println!(
        "identify: 81 fasteners on 40.2 .. 90.2 m, 17 wayside sensors at 1 kHz, one pass at 80 km/h, 2 % noise, {} threads",
        rayon::current_num_threads()
    );
    let bench = run(
        "benchmark: every 5th fastener, 2 %",
        wayside(5),
        0.02,
        1,
        Method::Sparse,
    );
    println!(
        "forward runs {}, sensitivity columns {}, wall {:.1} s (target <= 60 s): {}",
        bench.forward_runs,
        bench.columns,
        bench.wall_s,
        if bench.wall_s <= 60.0 {
            "ok"
        } else {
            "SLOWER THAN TARGET"
        }
    );
    let mut rows = vec![bench];
    if table {
        for noise in [0.01, 0.05, 0.10] {
            rows.push(run(
                &format!("every 5th fastener, {} %", noise * 100.0),
                wayside(5),
                noise,
                1,
                Method::Sparse,
            ));
        }
        for every in [10, 20] {
            rows.push(run(
                &format!("every {every}th fastener, 2 %"),
                wayside(every),
                0.02,
                1,
                Method::Sparse,
            ));
        }
        rows.push(run("on board only (wheelsets 1 and 4: contact force, wheelset acceleration, rail deflection), 2 %", on_board(), 0.02, 1, Method::Sparse));
        rows.push(run(
            "full method (no sparsity), every 5th fastener, 2 %",
            wayside(5),
            0.02,
            1,
            Method::Full,
        ));
    }
    print(&rows);
}
