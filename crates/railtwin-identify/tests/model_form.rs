//! Wayside data whose physics differ from the fit's (`synth::FieldEffects::with_model_form_error`:
//! a Timoshenko rail on 0.156 m pads, 8 elements per spacing, an off-nominal vehicle, healthy
//! scatter CoV 10 %, 2 % noise; failures gamma 0.6 on a sensor and 0.8 between two), fitted
//! with `method = "field"`:
//! - with the model's physics switched to the data's (Timoshenko rail, pads, 4 elements per
//!   spacing) and the discrepancy term on: the adequacy report says the model explains the
//!   data, the discrepancy term is not significant, both failures are found within 0.1, nothing
//!   else;
//! - with the paper's model and the discrepancy term on: the report says that the model's
//!   physics do not explain the data (the wayside discrepancy term significant).
//!
//! Each fit takes about 3 minutes on a 2-core machine: ignored in the test command, run with
//! `cargo test --release -p railtwin-identify --test model_form -- --ignored`
//! (`MODEL_FORM_SEEDS=1,2,3` for more seeds).

mod common;

use railtwin_identify::synth::FieldEffects;
use railtwin_identify::{identify, IdentifyResult, InProcessModel, Options};
use railtwin_model::RailBeamTheory;

const FAILED: [(f64, f64); 2] = [(58.95, 0.6), (78.95, 0.8)];

fn seeds() -> Vec<u64> {
    std::env::var("MODEL_FORM_SEEDS")
        .ok()
        .map(|s| s.split(',').map(|v| v.trim().parse().unwrap()).collect())
        .unwrap_or_else(|| vec![1])
}

/// The wayside case, fitted with the paper's model or (`data_physics`) with the
/// data's rail and pads.
fn run(seed: u64, data_physics: bool) -> IdentifyResult {
    let dir = tempfile::tempdir().unwrap();
    let sc = common::scenario(&FAILED);
    let sensors = common::wayside(&sc, 5);
    let field = FieldEffects {
        scatter_cov: 0.1,
        scatter_failed: false,
        ..FieldEffects::default().with_model_form_error()
    };
    let (mut set, _) = common::make_field(
        dir.path(),
        sc,
        sensors,
        0.02,
        seed,
        field,
        (common::X_FROM_M, common::X_TO_M),
    );
    set.search.field.discrepancy = true;
    if data_physics {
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
    eprintln!(
        "seed {seed}, data physics in the fit {data_physics}: spread {:.3}, detections {:?}, explains {}, reliable {}",
        f.healthy_scatter,
        r.detections
            .iter()
            .map(|d| (d.x_m, d.gamma))
            .collect::<Vec<_>>(),
        a.model_explains_data,
        a.detections_reliable
    );
    for d in &a.discrepancy {
        eprintln!("  discrepancy {d:?}");
    }
    for w in &a.reasons {
        eprintln!("  reason: {w}");
    }
    r
}

#[test]
#[ignore = "acceptance: about 3 minutes per fit"]
fn the_data_physics_in_the_fit_explain_the_data() {
    for seed in seeds() {
        let r = run(seed, true);
        let a = r.field.as_ref().unwrap().adequacy.as_ref().unwrap();
        assert!(a.model_explains_data, "seed {seed}: {:?}", a.reasons);
        assert!(a.discrepancy.iter().all(|d| !d.significant));
        assert_eq!(r.detections.len(), FAILED.len(), "seed {seed}");
        for (x, gamma) in FAILED {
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
    }
}

#[test]
#[ignore = "acceptance: about 3 minutes per fit"]
fn the_paper_model_is_reported_as_not_explaining_the_data() {
    for seed in seeds() {
        let r = run(seed, false);
        let a = r.field.as_ref().unwrap().adequacy.as_ref().unwrap();
        assert!(!a.model_explains_data, "seed {seed}");
        assert!(
            a.discrepancy
                .iter()
                .any(|d| d.significant && d.quantity == "rail_displacement"),
            "seed {seed}: {:?}",
            a.discrepancy
        );
    }
}
