//! Several passes fitted jointly: two passes of the same vehicle at 80 and 60 km/h over a
//! small stretch, each with its own measurement file, sensors and run keys
//! (`[[experiments]]`), and the scenario given as a path. The failure is found, and the
//! joint fit is at least as certain as either pass alone (more data, same parameter).

use std::fmt::Write;

use railtwin_identify::experiment::Sensor;
use railtwin_identify::synth::{self, SynthSpec};
use railtwin_identify::{identify, ExperimentSet, InProcessModel, Options, Quantity};
use railtwin_model::{FailedFastener, Scenario};

fn healthy() -> Scenario {
    let mut sc = Scenario::default();
    sc.track.x_start_m = -9.8;
    sc.track.x_end_m = 40.2;
    sc.track.failed_fasteners.clear();
    sc.run.x_front_start_m = 10.0;
    sc.run.distance_m = 20.0;
    sc
}

fn sensors_toml(out: &mut String, table: &str, sensors: &[Sensor]) {
    for s in sensors {
        let railtwin_identify::experiment::Place::Rail { x_m } = s.place else {
            unreachable!()
        };
        writeln!(
            out,
            "[[{table}]]\ncolumn = \"{}\"\nquantity = \"rail_displacement\"\nx_m = {x_m}\n",
            s.column
        )
        .unwrap();
    }
}

#[test]
fn two_passes_at_two_speeds() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let base = healthy();
    let sensors = synth::wayside_sensors(&base, Quantity::RailDisplacement, 4, 10.2, 20.2);
    for (name, speed, seed) in [("p1", 80.0, 11), ("p2", 60.0, 12)] {
        let mut sc = base.clone();
        sc.run.speed_kmh = speed;
        sc.track.failed_fasteners = vec![FailedFastener {
            x_m: 15.825,
            gamma: 0.5,
        }];
        let spec = SynthSpec {
            scenario: sc,
            sensors: sensors.clone(),
            rate_hz: 1000.0,
            noise_fraction: 0.02,
            seed,
            search_x_m: (10.2, 20.2),
            declare_noise: false,
            declare_offset_sd: None,
            field: Default::default(),
        };
        let data = synth::synthesize(&spec).unwrap();
        synth::write(&d.join(name), &spec, &data).unwrap();
    }
    std::fs::write(d.join("scenario.toml"), toml::to_string(&base).unwrap()).unwrap();
    let mut text = String::from(
        "scenario = \"scenario.toml\"\n\n[search]\nx_min_m = 10.2\nx_max_m = 20.2\n\n",
    );
    for (name, speed) in [("p1", 80.0), ("p2", 60.0)] {
        writeln!(
            text,
            "[[experiments]]\nrun = {{ speed_kmh = {speed} }}\nmeasurements = {{ file = \"{name}/measurements.csv\", time_column = \"time_s\" }}\n"
        )
        .unwrap();
        sensors_toml(&mut text, "experiments.sensors", &sensors);
    }
    std::fs::write(d.join("joint.toml"), &text).unwrap();
    let joint = ExperimentSet::load(&d.join("joint.toml")).unwrap();
    assert_eq!(joint.experiments.len(), 2);
    assert_eq!(joint.experiments[1].scenario.run.speed_kmh, 60.0);
    let run = |set: &ExperimentSet| {
        let r = identify(set, &InProcessModel::new(set), &Options::from_set(set))
            .unwrap()
            .result;
        assert_eq!(r.detections.len(), 1, "{:?}", r.detections);
        assert!((r.detections[0].x_m - 15.825).abs() < 1e-6);
        assert!((r.detections[0].gamma - 0.5).abs() < 0.05);
        r.detections[0].gamma_std
    };
    let std_joint = run(&joint);
    let std_1 = run(&ExperimentSet::load(&d.join("p1/experiment.toml")).unwrap());
    let std_2 = run(&ExperimentSet::load(&d.join("p2/experiment.toml")).unwrap());
    eprintln!("gamma std: joint {std_joint:.4}, 80 km/h {std_1:.4}, 60 km/h {std_2:.4}");
    assert!(
        std_joint < std_1.min(std_2),
        "joint {std_joint} vs {std_1}, {std_2}"
    );
}
