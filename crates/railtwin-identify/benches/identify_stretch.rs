//! Benchmark of the issue: identify all fasteners of a 50 m stretch (81 fasteners) from one
//! pass of 17 wayside rail displacement sensors at 1 kHz (2 % noise, two failures), target
//! at most 60 s on 2 cores. Prints forward runs, sensitivity columns and wall time.
//!
//! `cargo bench -p railtwin-identify --bench identify_stretch` runs the benchmark once;
//! `... -- table` also runs the README table: detection vs noise (1, 2, 5, 10 %), vs sensor
//! spacing, with on-board signals only, and the full (non-sparse) method for comparison.

use std::time::Instant;

use railtwin_identify::experiment::{Method, Place, Quantity, Sensor};
use railtwin_identify::synth::{self, SynthSpec, STRETCH_FROM_M, STRETCH_TO_M};
use railtwin_identify::{identify, ExperimentSet, InProcessModel, Options};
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

fn run(label: &str, sensors: Vec<Sensor>, noise: f64, seed: u64, method: Method) -> Row {
    let mut sc = synth::stretch_scenario();
    sc.track.failed_fasteners = FAILED
        .iter()
        .map(|&(x_m, gamma)| FailedFastener { x_m, gamma })
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let spec = SynthSpec {
        scenario: sc,
        sensors,
        rate_hz: 1000.0,
        noise_fraction: noise,
        seed,
        search_x_m: (STRETCH_FROM_M, STRETCH_TO_M),
        declare_noise: false,
    };
    let data = synth::synthesize(&spec).unwrap();
    synth::write(dir.path(), &spec, &data).unwrap();
    let set = ExperimentSet::load(&dir.path().join("experiment.toml")).unwrap();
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
    let mut v = Vec::new();
    for w in [0, 3] {
        for q in [
            Quantity::ContactForce,
            Quantity::WheelsetAcceleration,
            Quantity::RailDeflectionUnderWheel,
        ] {
            let place = Place::Wheelset(w);
            v.push(Sensor {
                column: synth::column_name(q, place),
                quantity: q,
                place,
                noise_sigma: None,
            });
        }
    }
    v
}

fn main() {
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
