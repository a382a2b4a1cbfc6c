//! `railtwin simulate` on a real short scenario: the CSV has the documented columns, parses,
//! starts at the static wheel load of Table 1, and holds the model's values exactly.

use std::path::Path;

use railtwin_model::{Scenario, Simulation};

mod common;
use common::railtwin;

const SCENARIO: &str = r#"
# 2 m at 80 km/h: 900 steps of 1e-4 s.
[run]
distance_m = 2.0

[[track.failed_fasteners]]
x_m = 10.2
gamma = 1.0

[[track.failed_fasteners]]
x_m = 0.825
gamma = 0.5

[output]
every_n_steps = 7
rail_sensors_x_m = [1.0, -3.0, 12.5]
"#;

/// The documented columns (README / `simulate --help`), written out by hand.
const COLUMNS: [&str; 27] = [
    "time_s",
    "x_front_m",
    "contact_force_w1_n",
    "contact_force_w2_n",
    "contact_force_w3_n",
    "contact_force_w4_n",
    "carbody_z_m",
    "carbody_pitch_rad",
    "carbody_acc_m_s2",
    "bogie1_z_m",
    "bogie1_pitch_rad",
    "bogie2_z_m",
    "bogie2_pitch_rad",
    "wheelset1_z_m",
    "wheelset2_z_m",
    "wheelset3_z_m",
    "wheelset4_z_m",
    "rail_u_w1_m",
    "rail_u_w2_m",
    "rail_u_w3_m",
    "rail_u_w4_m",
    "rail_u_x1_m",
    "rail_u_x-3_m",
    "rail_u_x12.5_m",
    "rail_u_ff_x10.2_m",
    "rail_u_ff_x0.825_m",
    "iterations",
];

fn run_simulate(dir: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    std::fs::write(dir.join("short.toml"), SCENARIO).unwrap();
    let out = railtwin(
        &[
            "simulate",
            "--scenario",
            "short.toml",
            "--out",
            "res/run.csv",
            "--plots",
            "plots",
        ],
        dir,
    );
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut rdr = csv::Reader::from_path(dir.join("res/run.csv")).unwrap();
    let header: Vec<String> = rdr.headers().unwrap().iter().map(String::from).collect();
    let rows: Vec<Vec<f64>> = rdr
        .records()
        .map(|r| {
            r.unwrap()
                .iter()
                .map(|f| f.parse::<f64>().expect("every field is a number"))
                .collect()
        })
        .collect();
    (header, rows)
}

#[test]
fn simulate_writes_the_documented_csv() {
    let dir = tempfile::tempdir().unwrap();
    let (header, rows) = run_simulate(dir.path());
    assert_eq!(header, COLUMNS);
    let col = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap();

    // 900 steps, a row at t = 0, every 7 steps (0, 7, ..., 896) and at the last step (900).
    assert_eq!(rows.len(), 900 / 7 + 2);
    let v_m_s = 80.0 / 3.6;
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), COLUMNS.len());
        assert!(r.iter().all(|v| v.is_finite()), "row {i}: {r:?}");
        let step = if i + 1 == rows.len() { 900 } else { 7 * i };
        let t = step as f64 * 1e-4;
        assert!((r[col("time_s")] - t).abs() < 1e-12, "row {i}");
        assert!((r[col("x_front_m")] - v_m_s * t).abs() < 1e-9, "row {i}");
        let it = r[col("iterations")];
        assert_eq!(it.fract(), 0.0);
        if i == 0 {
            assert_eq!(it, 0.0, "no coupling iteration at the static start");
        } else {
            assert!(it >= 1.0, "row {i}");
        }
    }

    // Static start: each wheel carries a quarter of the vehicle weight, Table 1:
    // (21800 + 2 * 1300 + 4 * 900) kg * 9.8 m/s^2 / 4 = 68600 N (the paper's axle load).
    let axle_load_n = (21800.0 + 2.0 * 1300.0 + 4.0 * 900.0) * 9.8 / 4.0;
    assert_eq!(axle_load_n, 68600.0);
    for j in 1..=4 {
        let f = rows[0][col(&format!("contact_force_w{j}_n"))];
        assert!(
            (f - axle_load_n).abs() <= 1e-9 * axle_load_n,
            "wheelset {j}: {f} N"
        );
    }
    // During the run the forces stay near the axle load (within 5 %) on this healthy stretch.
    for r in &rows {
        for j in 1..=4 {
            let f = r[col(&format!("contact_force_w{j}_n"))];
            assert!((f / axle_load_n - 1.0).abs() < 0.05, "{f}");
        }
    }
    for name in [
        "contact_force.png",
        "rail_displacement.png",
        "carbody_acceleration.png",
    ] {
        let png = std::fs::read(dir.path().join("plots").join(name)).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{name} is a PNG");
    }
    // Only the outputs asked for: no temporary file left over.
    let mut left: Vec<String> = std::fs::read_dir(dir.path().join("res"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["run.csv"]);
}

/// The last row equals, bit for bit, what the model itself gives after the same steps: the
/// columns hold the quantities they name, at full round-trip precision.
#[test]
fn csv_values_round_trip_the_model_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let (header, rows) = run_simulate(dir.path());
    let sc: Scenario = toml::from_str(SCENARIO).unwrap();
    let mut sim = Simulation::new(&sc).unwrap();
    let last = rows.last().unwrap();
    // the last row is the run's last step
    let steps = sc.run.n_steps();
    for _ in 0..steps {
        sim.step().unwrap();
    }
    let mut expect: Vec<(String, f64)> = vec![
        ("time_s".into(), sim.time_s()),
        ("x_front_m".into(), sim.x_front_m()),
        ("carbody_acc_m_s2".into(), sim.carbody_acceleration_m_s2()),
        ("iterations".into(), f64::from(sim.iterations())),
    ];
    for (j, f) in sim.contact_force_n().iter().enumerate() {
        expect.push((format!("contact_force_w{}_n", j + 1), *f));
    }
    let z = sim.vehicle_displacement();
    for (name, v) in [
        ("carbody_z_m", z[0]),
        ("carbody_pitch_rad", z[1]),
        ("bogie1_z_m", z[2]),
        ("bogie1_pitch_rad", z[3]),
        ("bogie2_z_m", z[4]),
        ("bogie2_pitch_rad", z[5]),
        ("wheelset1_z_m", z[6]),
        ("wheelset4_z_m", z[9]),
    ] {
        expect.push((name.into(), v));
    }
    for (j, u) in sim.rail_displacement_under_wheels_m().iter().enumerate() {
        expect.push((format!("rail_u_w{}_m", j + 1), *u));
    }
    for (name, x) in [
        ("rail_u_x1_m", 1.0),
        ("rail_u_x-3_m", -3.0),
        ("rail_u_x12.5_m", 12.5),
        ("rail_u_ff_x10.2_m", 10.2),
        ("rail_u_ff_x0.825_m", 0.825),
    ] {
        expect.push((name.into(), sim.rail_displacement_at_m(x)));
    }
    for (name, v) in expect {
        let i = header.iter().position(|h| *h == name).unwrap();
        assert_eq!(
            last[i].to_bits(),
            v.to_bits(),
            "{name}: csv {} model {v}",
            last[i]
        );
    }
}

/// The track options of a scenario file reach the model: a Timoshenko rail on 0.156 m pads,
/// run by the binary, gives the in-process model's contact force exactly, and differs from
/// the paper's rail.
#[test]
fn track_options_from_the_scenario_file_reach_the_model() {
    const OPTIONS: &str = r#"
[run]
distance_m = 0.5

[track]
elements_per_spacing = 2
rail_beam = "timoshenko"
rail_shear_coefficient = 0.34
rail_area_m2 = 7.7e-3
rail_shear_modulus_pa = 8.0e10
rail_rotary_inertia = false
pad_length_m = 0.156
"#;
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("pads.toml"), OPTIONS).unwrap();
    let out = railtwin(
        &["simulate", "--scenario", "pads.toml", "--out", "run.csv"],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let sc: Scenario = toml::from_str(OPTIONS).unwrap();
    let t = &sc.track;
    assert_eq!(t.rail_beam, railtwin_model::RailBeamTheory::Timoshenko);
    assert_eq!(
        (
            t.rail_shear_coefficient,
            t.rail_area_m2,
            t.rail_shear_modulus_pa
        ),
        (0.34, 7.7e-3, 8.0e10)
    );
    assert!(!t.rail_rotary_inertia);
    assert_eq!(t.pad_length_m, 0.156);
    let run = |sc: &Scenario| {
        let mut sim = Simulation::new(sc).unwrap();
        for _ in 0..sc.run.n_steps() {
            sim.step().unwrap();
        }
        sim.contact_force_n()[0]
    };
    let mut rdr = csv::Reader::from_path(dir.path().join("run.csv")).unwrap();
    let col = rdr
        .headers()
        .unwrap()
        .iter()
        .position(|h| h == "contact_force_w1_n")
        .unwrap();
    let last: f64 = rdr.records().last().unwrap().unwrap()[col].parse().unwrap();
    assert_eq!(last, run(&sc));
    let mut paper = sc.clone();
    paper.track = railtwin_model::TrackParams {
        elements_per_spacing: 2,
        ..Default::default()
    };
    assert_ne!(last, run(&paper));
}
