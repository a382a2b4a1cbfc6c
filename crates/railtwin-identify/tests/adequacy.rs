//! Whether the field method says when its model does not explain the data: on field-like
//! data (which the model with its nuisances and the mesh correction explains) every
//! adequacy check passes and `model_explains_data` is true; on data from a rail twice as
//! stiff in bending as the experiment file's (a model error no nuisance represents) it is
//! false, with the reasons. Fasteners of the first half (and quarter) of the stretch only,
//! to keep the tests short.

mod common;

use railtwin_identify::synth::FieldEffects;
use railtwin_identify::{identify, IdentifyResult, InProcessModel, Options};

/// Identifies a case with the failure at fastener 10 (gamma 1) over the first half of the
/// stretch; `rail_bending_factor` is the data's rail bending stiffness over the experiment
/// file's.
fn run(
    name: &str,
    seed: u64,
    field: FieldEffects,
    rail_bending_factor: f64,
    last_fastener: usize,
    max_rounds: Option<u32>,
) -> IdentifyResult {
    let dir = tempfile::tempdir().unwrap();
    let failed = [(common::fastener_x(10), 1.0)];
    let mut sc = common::scenario(&failed);
    let file_second_moment_m4 = sc.track.rail_second_moment_m4;
    sc.track.rail_second_moment_m4 *= rail_bending_factor;
    let sensors = common::wayside(&sc, 5);
    let (mut set, _) = common::make_field(
        dir.path(),
        sc,
        sensors,
        0.02,
        seed,
        field,
        (common::X_FROM_M, common::fastener_x(last_fastener)),
    );
    for e in &mut set.experiments {
        e.scenario.track.rail_second_moment_m4 = file_second_moment_m4;
    }
    if let Some(n) = max_rounds {
        set.search.field.max_rounds = n;
    }
    let model = InProcessModel::new(&set);
    let mut opts = Options::from_set(&set);
    opts.progress = Some(std::sync::Arc::new(|m: &str| eprintln!("  {m}")));
    let r = identify(&set, &model, &opts).unwrap().result;
    let f = r.field.as_ref().unwrap();
    let a = f.adequacy.as_ref().unwrap();
    eprintln!(
        "{name}: spread {:.3}, detections {:?}, model explains the data: {}",
        f.healthy_scatter,
        r.detections.iter().map(|d| d.x_m).collect::<Vec<_>>(),
        a.model_explains_data
    );
    eprintln!("  mesh correction changes {:?}", a.mesh_correction_changes);
    for n in f.nuisances.iter().filter(|n| !n.name.starts_with("offset")) {
        eprintln!(
            "  {} = {:.6} {} (nominal {})",
            n.name, n.value, n.unit, n.nominal
        );
    }
    for s in r.sensors.iter().filter(|s| s.used == Some(true)) {
        eprintln!(
            "  sensor {}: misfit {:.3}, lag-1 autocorrelation {:.3} (limit {:.3}), corr time {:.1}",
            s.column,
            s.misfit_ratio.unwrap(),
            s.residual_autocorrelation.unwrap(),
            s.residual_autocorrelation_limit.unwrap(),
            s.correlation_time.unwrap()
        );
    }
    for p in &a.passes {
        eprintln!("  pass {p:?}");
    }
    for w in &a.reasons {
        eprintln!("  reason: {w}");
    }
    r
}

/// Field-like data (mesh, scatter, speed, clock, gains, offsets, mass): the model with its
/// nuisances explains them, so no check fires, and every sensor's residual is noise-like.
/// Measured: misfit ratios 0.97 to 1.05, lag-1 autocorrelations -0.02 to 0.14 (limit 0.5),
/// spread 0.129 (limit 0.2), mesh correction changes 100, 19, 9.5, 5.9, 2.9 %.
#[test]
fn field_like_data_are_explained() {
    let r = run("field-like", 1, FieldEffects::field_like(), 1.0, 40, None);
    let f = r.field.as_ref().unwrap();
    let a = f.adequacy.as_ref().unwrap();
    assert!(a.model_explains_data, "{:?}", a.reasons);
    assert!(a.reasons.is_empty() && a.nuisances_at_bounds.is_empty());
    assert!(a.nuisances_far_from_start.is_empty());
    assert!(!f.warnings.iter().any(|w| w.contains("structured")));
    let used: Vec<_> = r.sensors.iter().filter(|s| s.used == Some(true)).collect();
    assert!(!used.is_empty());
    for s in used {
        assert_eq!(s.structured, Some(false), "{}", s.column);
        assert!(s.misfit_ratio.unwrap() < std::f64::consts::SQRT_2);
    }
    assert!(r
        .detections
        .iter()
        .any(|d| (d.x_m - common::fastener_x(10)).abs() < 1e-6));
}

/// Data from a rail twice as stiff in bending as the file's: no nuisance represents it, so
/// the fit leaves a structured residual or drives nuisances and the spread to absorb it,
/// and the result says the model does not explain the data, with the reasons. Fasteners
/// 0 to 20 and four rounds, to keep it short (with the default eight rounds: the same
/// reasons, and the fastener damping at its bound too). Measured: the fit absorbs the
/// error so well that every sensor's residual looks like noise (misfit ratios 0.98 to 1.05,
/// lag-1 autocorrelations below 0.08), but at the price of a car body mass at its bound
/// (0.80), gains 4 to 5 prior standard deviations from 1, the nominal fastener stiffness
/// x 0.78, a healthy spread of 0.36 and a mesh correction that does not settle (100, 11,
/// 8.6, 6.0 %); the failure is lost.
#[test]
fn wrong_rail_bending_stiffness_is_reported() {
    let r = run("rail EI x 2", 1, FieldEffects::default(), 2.0, 20, Some(4));
    let f = r.field.as_ref().unwrap();
    let a = f.adequacy.as_ref().unwrap();
    assert!(!a.model_explains_data);
    assert!(!a.reasons.is_empty());
    assert!(f.healthy_scatter > 2.0 * a.healthy_scatter_start);
    assert!(a.reasons.iter().any(|r| r.contains("healthy spread")));
    assert!(a
        .nuisances_at_bounds
        .iter()
        .any(|h| h.name.starts_with("mass factor")));
    assert!(a
        .nuisances_far_from_start
        .iter()
        .any(|s| s.name.starts_with("gain basis")));
    for reason in &a.reasons {
        assert!(
            f.warnings.contains(reason),
            "{reason} not among the warnings"
        );
    }
}
