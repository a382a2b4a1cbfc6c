//! Data whose physics differ from the fit's (`synth::FieldEffects::with_model_form_error`:
//! a Timoshenko rail on 0.156 m pads, 8 elements per spacing, an off-nominal vehicle, healthy
//! scatter CoV 10 %, 2 % noise; failures gamma 0.6 on a sensor and 0.8 between two), fitted
//! with `method = "field"`:
//! - wayside, with the model's physics switched to the data's (Timoshenko rail, pads, 4
//!   elements per spacing): the adequacy report says the model explains the data, the
//!   discrepancy term is not significant, both failures are found within 0.1, nothing else;
//! - wayside, with the paper's model (and the discrepancy term, on by default): both failures
//!   found within 0.1, nothing else, and the report says that the model's physics do not
//!   explain the data (the wayside discrepancy term significant) but that the detections hold
//!   (no other check fired);
//! - on board (wheelsets 1 and 4: contact force, wheelset acceleration, rail deflection; the
//!   speed 0.7 % off the stated one), the paper's model: both failures found within 0.1,
//!   nothing else;
//! - healthy tracks with the same error, wayside and on board: no detection;
//! - in every case, the true support within two standard deviations for at least 90 % of the
//!   fasteners.
//!
//! A fit takes about 1 minute (the paper's model) or 3 (the data's) on a 2-core machine:
//! ignored in the test command, run with
//! `cargo test --release -p railtwin-identify --test model_form -- --ignored --test-threads 1`
//! (`MODEL_FORM_SEEDS=1,2,3` for more seeds, `MODEL_FORM_HEALTHY_SEEDS=1,2,...,10` for the
//! healthy tracks).

mod common;

use railtwin_identify::synth::FieldEffects;
use railtwin_identify::{identify, IdentifyResult, InProcessModel, Options};
use railtwin_model::RailBeamTheory;

const FAILED: [(f64, f64); 2] = [(58.95, 0.6), (78.95, 0.8)];

fn seeds(var: &str, default: &[u64]) -> Vec<u64> {
    std::env::var(var)
        .ok()
        .map(|s| s.split(',').map(|v| v.trim().parse().unwrap()).collect())
        .unwrap_or_else(|| default.to_vec())
}

/// One fit of the model-form case.
struct Case<'a> {
    seed: u64,
    failed: &'a [(f64, f64)],
    on_board: bool,
    /// The data's rail and pads in the fit (else the paper's model).
    data_physics: bool,
}

/// The case's fit and the fraction of fasteners whose true support lies within two
/// standard deviations of the estimate.
fn run(c: &Case) -> (IdentifyResult, f64) {
    let dir = tempfile::tempdir().unwrap();
    let sc = common::scenario(c.failed);
    let sensors = if c.on_board {
        common::on_board()
    } else {
        common::wayside(&sc, 5)
    };
    let field = FieldEffects {
        scatter_cov: 0.1,
        scatter_failed: false,
        speed_factor: if c.on_board { 1.007 } else { 1.0 },
        ..FieldEffects::default().with_model_form_error()
    };
    let (mut set, data) = common::make_field(
        dir.path(),
        sc,
        sensors,
        0.02,
        c.seed,
        field,
        (common::X_FROM_M, common::X_TO_M),
    );
    assert!(set.search.field.discrepancy, "the discrepancy term is on by default");
    if c.data_physics {
        for e in &mut set.experiments {
            let t = &mut e.scenario.track;
            t.rail_beam = RailBeamTheory::Timoshenko;
            t.pad_length_m = 0.156;
            t.elements_per_spacing = 4;
        }
    }
    let model = InProcessModel::new(&set);
    let mut opts = Options::from_set(&set);
    opts.progress = Some(std::sync::Arc::new(|m: &str| eprintln!("  {m}")));
    let r = identify(&set, &model, &opts).unwrap().result;
    let f = r.field.as_ref().unwrap();
    let a = f.adequacy.as_ref().unwrap();
    let mut covered = 0;
    for (fe, &(x, s_true)) in r.fasteners.iter().zip(&data.truth.support) {
        assert!((fe.x_m - x).abs() < 1e-6);
        let (s, sd) = (fe.support.unwrap(), fe.support_std.unwrap());
        if (s - s_true).abs() <= 2.0 * sd {
            covered += 1;
        }
    }
    let coverage = covered as f64 / r.fasteners.len() as f64;
    eprintln!(
        "seed {}, on board {}, data physics in the fit {}: {:.1} s, spread {:.3}, coverage {:.3}, detections {:?}, explains {}, reliable {}",
        c.seed,
        c.on_board,
        c.data_physics,
        r.wall_s,
        f.healthy_scatter,
        coverage,
        r.detections
            .iter()
            .map(|d| (d.x_m, d.gamma, d.gamma_std))
            .collect::<Vec<_>>(),
        a.model_explains_data,
        a.detections_reliable
    );
    for n in f.nuisances.iter().filter(|n| !n.name.starts_with("offset")) {
        eprintln!("  {} = {:.6} +- {:.6} {}", n.name, n.value, n.std, n.unit);
    }
    eprintln!(
        "  truth: speed {:.4} km/h, car body {} kg",
        data.truth.speed_kmh, data.truth.carbody_mass_kg
    );
    for d in &a.discrepancy {
        eprintln!("  discrepancy {d:?}");
    }
    for w in &a.reasons {
        eprintln!("  reason: {w}");
    }
    (r, coverage)
}

/// Every failure of `failed` found at its fastener with gamma within 0.1, nothing else, and
/// the true support within two standard deviations for at least 90 % of the fasteners.
fn check_detections(seed: u64, failed: &[(f64, f64)], r: &IdentifyResult, coverage: f64) {
    assert_eq!(
        r.detections.len(),
        failed.len(),
        "seed {seed}: {:?}",
        r.detections
    );
    for &(x, gamma) in failed {
        let d = r
            .detections
            .iter()
            .find(|d| (d.x_m - x).abs() < 1e-6)
            .unwrap_or_else(|| panic!("seed {seed}: {x} m not found"));
        assert!(
            (d.gamma - gamma).abs() < 0.1,
            "seed {seed}: {x} m {}",
            d.gamma
        );
    }
    assert!(coverage >= 0.9, "seed {seed}: coverage {coverage:.3}");
}

#[test]
#[ignore = "acceptance: about 3 minutes per fit"]
fn the_data_physics_in_the_fit_explain_the_data() {
    for seed in seeds("MODEL_FORM_SEEDS", &[1]) {
        let (r, coverage) = run(&Case {
            seed,
            failed: &FAILED,
            on_board: false,
            data_physics: true,
        });
        let a = r.field.as_ref().unwrap().adequacy.as_ref().unwrap();
        assert!(a.model_explains_data, "seed {seed}: {:?}", a.reasons);
        assert!(a.discrepancy.iter().all(|d| !d.significant));
        check_detections(seed, &FAILED, &r, coverage);
    }
}

#[test]
#[ignore = "acceptance: about 1 minute per fit"]
fn the_paper_model_finds_the_failures_and_reports_its_error() {
    for seed in seeds("MODEL_FORM_SEEDS", &[1]) {
        let (r, coverage) = run(&Case {
            seed,
            failed: &FAILED,
            on_board: false,
            data_physics: false,
        });
        let a = r.field.as_ref().unwrap().adequacy.as_ref().unwrap();
        check_detections(seed, &FAILED, &r, coverage);
        assert!(!a.model_explains_data, "seed {seed}");
        assert!(a.detections_reliable, "seed {seed}: {:?}", a.reasons);
        assert!(
            a.discrepancy
                .iter()
                .any(|d| d.significant && d.quantity == "rail_displacement"),
            "seed {seed}: {:?}",
            a.discrepancy
        );
    }
}

#[test]
#[ignore = "acceptance: several minutes per fit"]
fn on_board_the_paper_model_finds_the_failures() {
    for seed in seeds("MODEL_FORM_SEEDS", &[1]) {
        let (r, coverage) = run(&Case {
            seed,
            failed: &FAILED,
            on_board: true,
            data_physics: false,
        });
        check_detections(seed, &FAILED, &r, coverage);
    }
}

#[test]
#[ignore = "acceptance: about 1 minute per fit wayside, several on board"]
fn healthy_tracks_give_no_detection() {
    for on_board in [false, true] {
        for seed in seeds("MODEL_FORM_HEALTHY_SEEDS", &[1]) {
            let (r, coverage) = run(&Case {
                seed,
                failed: &[],
                on_board,
                data_physics: false,
            });
            check_detections(seed, &[], &r, coverage);
        }
    }
}
