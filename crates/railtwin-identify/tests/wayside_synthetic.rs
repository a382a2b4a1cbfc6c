//! Identification on synthetic wayside data made by `synth` (the acceptance case):
//! rail displacement sensors at every 5th fastener over 50 m, 2 % noise, two failed
//! fasteners. Every failure must be found at the right fastener with gamma within 0.05, no
//! healthy fastener above 0.15, and the true gamma within two standard deviations; several
//! seeds and positions, including failures between two sensors.
//!
//! The data are exactly the model's (same mesh and step), so the expected values are the
//! truth the data were made from; the noise is Gaussian, so the standard deviations must
//! cover it.

mod common;

use railtwin_identify::{identify, InProcessModel, Options};

fn check(case: &str, failed: &[(f64, f64)], seed: u64) {
    let dir = tempfile::tempdir().unwrap();
    let sc = common::scenario(failed);
    let sensors = common::wayside(&sc, 5);
    assert_eq!(sensors.len(), 17);
    let set = common::make(dir.path(), sc, sensors, 0.02, seed, 1000.0);
    assert_eq!(set.candidates.len(), 81);
    let model = InProcessModel::new(&set);
    let id = identify(&set, &model, &Options::from_set(&set)).unwrap();
    let r = &id.result;
    eprintln!(
        "{case} (seed {seed}): {} forward runs, {} sensitivity columns, {} iterations, {:.1} s, rms {:.3}",
        r.forward_runs, r.sensitivity_columns, r.iterations, r.wall_s, r.residual_rms
    );
    for &(x, g) in failed {
        let f = r
            .fasteners
            .iter()
            .find(|f| (f.x_m - x).abs() < 1e-6)
            .unwrap();
        eprintln!(
            "  true {x} m gamma {g}: fitted {:.4} +- {:.4}",
            f.gamma, f.gamma_std
        );
        assert!(
            r.detections.iter().any(|d| (d.x_m - x).abs() < 1e-6),
            "{case}: failure at {x} m not detected: {:?}",
            r.detections
        );
        assert!(
            (f.gamma - g).abs() <= 0.05,
            "{case}: gamma at {x} m = {} (true {g})",
            f.gamma
        );
        assert!(
            (f.gamma - g).abs() <= 2.0 * f.gamma_std,
            "{case}: true gamma {g} at {x} m outside 2 std of {} +- {}",
            f.gamma,
            f.gamma_std
        );
    }
    for f in &r.fasteners {
        if failed.iter().all(|&(x, _)| (f.x_m - x).abs() > 1e-6) {
            assert!(
                f.gamma <= 0.15,
                "{case}: healthy fastener at {} m reported gamma {}",
                f.x_m,
                f.gamma
            );
        }
    }
    assert_eq!(
        r.detections.len(),
        failed.len(),
        "{case}: {:?}",
        r.detections
    );
}

// Sensors sit on fasteners 0, 5, 10, ..., 80 of the stretch (x = 40.2 + 0.625 k m).

#[test]
fn seed1_failure_at_a_sensor_and_one_between_sensors() {
    check(
        "k=10 (at a sensor) gamma 1.0, k=47 (between) gamma 0.5",
        &[(common::fastener_x(10), 1.0), (common::fastener_x(47), 0.5)],
        1,
    );
}

#[test]
fn seed2_two_failures_midway_between_sensors() {
    check(
        "k=22 gamma 0.3, k=63 gamma 0.8 (both between sensors)",
        &[(common::fastener_x(22), 0.3), (common::fastener_x(63), 0.8)],
        2,
    );
}

#[test]
fn seed3_failures_near_the_ends_of_the_stretch() {
    check(
        "k=3 gamma 0.7, k=76 gamma 0.4",
        &[(common::fastener_x(3), 0.7), (common::fastener_x(76), 0.4)],
        3,
    );
}

/// The longest of these cases (18 Levenberg-Marquardt iterations, 47 forward runs, 627
/// sensitivity columns, 109 s on an idle 2-core machine, against 3 iterations and 25-30 s
/// for each of the others): run it with `--ignored`. Measured: 0.5956 +- 0.0031 for 0.6 and
/// 0.9988 +- 0.0053 for 1.0, nothing else.
#[test]
#[ignore = "long (109 s): run with --ignored"]
fn seed4_two_failures_three_fasteners_apart() {
    check(
        "k=30 (at a sensor) gamma 0.6, k=33 (between) gamma 1.0",
        &[(common::fastener_x(30), 0.6), (common::fastener_x(33), 1.0)],
        4,
    );
}
