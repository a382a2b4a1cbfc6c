//! The black-box path of [`ForwardModel`] (predictions only; the Jacobian from the trait's
//! default finite differences, as an FMU would be used) gives the same detections as the
//! in-process model with exact sensitivities, on a small case.
//!
//! Two black boxes: the in-process model with its Jacobian hidden, and the packaged FMU
//! (`dist/railtwin.fmu`, built by `scripts/build-fmu.sh`, or `$RAILTWIN_FMU`) loaded by
//! `railtwin-host` ([`FmuModel`]).

use nalgebra::DVector;
use railtwin_identify::experiment::{Place, Quantity, Sensor};
use railtwin_identify::synth::{self, SynthSpec};
use railtwin_identify::{
    identify, ExperimentSet, FmuModel, ForwardModel, IdentifyError, InProcessModel, Options,
};
use railtwin_model::{FailedFastener, IrregularityParams, Scenario, Spectrum};

struct BlackBox(InProcessModel);

impl ForwardModel for BlackBox {
    fn n_params(&self) -> usize {
        self.0.n_params()
    }
    fn n_outputs(&self) -> usize {
        self.0.n_outputs()
    }
    fn predict(&self, gamma: &[f64]) -> Result<DVector<f64>, IdentifyError> {
        self.0.predict(gamma)
    }
    fn forward_runs(&self) -> u64 {
        self.0.forward_runs()
    }
}

/// 50 m of rail, the vehicle over 10.2 .. 20.2 m (17 fasteners); 5 wayside sensors (every
/// 4th fastener) and the contact force of wheelset 1; failures at 13.325 m (gamma 0.6) and
/// 18.95 m (gamma 1), both between sensors.
fn small_set(dir: &std::path::Path) -> ExperimentSet {
    small_set_case(dir, Default::default(), None)
}

/// [`small_set`] with field effects in the data.
fn small_set_with(dir: &std::path::Path, field: synth::FieldEffects) -> ExperimentSet {
    small_set_case(dir, field, None)
}

/// [`small_set`] over a rail profile.
fn small_set_over(
    dir: &std::path::Path,
    irregularity: Option<IrregularityParams>,
) -> ExperimentSet {
    small_set_case(dir, Default::default(), irregularity)
}

/// [`small_set`] with field effects in the data, over a rail profile.
fn small_set_case(
    dir: &std::path::Path,
    field: synth::FieldEffects,
    irregularity: Option<IrregularityParams>,
) -> ExperimentSet {
    let mut sc = Scenario {
        irregularity,
        ..Default::default()
    };
    sc.track.x_start_m = -9.8;
    sc.track.x_end_m = 40.2;
    sc.run.x_front_start_m = 10.0;
    sc.run.distance_m = 20.0;
    sc.track.failed_fasteners = vec![
        FailedFastener {
            x_m: 13.325,
            gamma: 0.6,
        },
        FailedFastener {
            x_m: 18.95,
            gamma: 1.0,
        },
    ];
    let mut sensors = synth::wayside_sensors(&sc, Quantity::RailDisplacement, 4, 10.2, 20.2);
    sensors.push(Sensor {
        column: "contact_force_w1".into(),
        quantity: Quantity::ContactForce,
        place: Place::Wheelset(0),
        noise_sigma: None,
        offset_sd: None,
    });
    let spec = SynthSpec {
        scenario: sc,
        sensors,
        rate_hz: 1000.0,
        noise_fraction: 0.02,
        seed: 7,
        search_x_m: (10.2, 20.2),
        declare_noise: false,
        declare_offset_sd: None,
        field,
    };
    let data = synth::synthesize(&spec).unwrap();
    synth::write(dir, &spec, &data).unwrap();
    ExperimentSet::load(&dir.join("experiment.toml")).unwrap()
}

#[test]
fn finite_difference_black_box_finds_the_same_fasteners() {
    let dir = tempfile::tempdir().unwrap();
    let set = small_set(dir.path());
    assert_eq!(set.candidates.len(), 17);
    let opts = Options::from_set(&set);
    let exact = identify(&set, &InProcessModel::new(&set), &opts)
        .unwrap()
        .result;
    let bb_model = BlackBox(InProcessModel::new(&set));
    let bb = identify(&set, &bb_model, &opts).unwrap().result;
    eprintln!(
        "in-process: {:?}\nblack box: {:?}",
        exact.detections, bb.detections
    );
    eprintln!(
        "forward runs: in-process {} ({} sensitivity columns), black box {}",
        exact.forward_runs, exact.sensitivity_columns, bb.forward_runs
    );
    let xs = |r: &railtwin_identify::IdentifyResult| {
        r.detections.iter().map(|d| d.x_m).collect::<Vec<_>>()
    };
    let close = |a: &[f64], b: &[f64]| {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
    };
    assert!(close(&xs(&exact), &[13.325, 18.95]), "{:?}", xs(&exact));
    assert!(
        close(&xs(&exact), &xs(&bb)),
        "{:?} vs {:?}",
        xs(&exact),
        xs(&bb)
    );
    for (a, b) in exact.detections.iter().zip(&bb.detections) {
        assert!((a.gamma - b.gamma).abs() < 2e-3, "{a:?} vs {b:?}");
        assert!(
            (a.gamma_std - b.gamma_std).abs() < 0.05 * a.gamma_std,
            "{a:?} vs {b:?}"
        );
    }
    assert_eq!(bb.sensitivity_columns, 0);
}

fn fmu_path() -> std::path::PathBuf {
    let p = std::env::var_os("RAILTWIN_FMU")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| {
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../dist/railtwin.fmu")
        });
    assert!(
        p.is_file(),
        "{} does not exist: build it with scripts/build-fmu.sh (or set RAILTWIN_FMU)",
        p.display()
    );
    p
}

#[test]
fn packaged_fmu_finds_the_same_fasteners() {
    let dir = tempfile::tempdir().unwrap();
    let set = small_set(dir.path());
    let opts = Options::from_set(&set);
    let in_process = InProcessModel::new(&set);
    let fmu = FmuModel::new(&fmu_path(), &set).unwrap();
    // the same physics: the FMU's predictions equal the in-process ones
    let g: Vec<f64> = (0..set.candidates.len())
        .map(|k| if k == 5 { 0.7 } else { 0.0 })
        .collect();
    let (a, b) = (in_process.predict(&g).unwrap(), fmu.predict(&g).unwrap());
    let scale = a.amax();
    let diff = (&a - &b).amax();
    eprintln!("max |in-process - FMU| = {diff:e} (scale {scale:e})");
    assert!(diff <= 1e-9 * scale, "predictions differ by {diff:e}");
    let exact = identify(&set, &in_process, &opts).unwrap().result;
    let bb = identify(&set, &fmu, &opts).unwrap().result;
    eprintln!(
        "in-process: {:?}\nFMU: {:?}\nforward runs: in-process {}, FMU {} in {:.1} s",
        exact.detections, bb.detections, exact.forward_runs, bb.forward_runs, bb.wall_s
    );
    assert_eq!(exact.detections.len(), bb.detections.len());
    for (a, b) in exact.detections.iter().zip(&bb.detections) {
        assert!((a.x_m - b.x_m).abs() < 1e-6, "{a:?} vs {b:?}");
        assert!((a.gamma - b.gamma).abs() < 2e-3, "{a:?} vs {b:?}");
    }
}

/// The field method through the packaged FMU (nuisances through its parameters, supports as
/// its per-fastener stiffness factors, support columns by forward differences) against the
/// in-process field method with exact sensitivities and the same parametrisation (support
/// scaling stiffness only), on field-like data (4-element rail, scatter CoV 10 %, speed
/// +2 %, clock 0.05 s, gains, offsets, car body +25 %), with the discrepancy term (the
/// default) and without it: the same detections, gammas within 0.02 of each other, speed,
/// mass and clock within a tenth of their standard deviation of each other (a quarter with
/// the term), and the speed
/// within 0.1 % of the truth. The gammas against the truth: within 0.1 without the term;
/// with it (5 sensors over 10 m share it, the failure at 13.325 m moves two of them) the
/// gamma-0.6 fastener comes out 0.486 in-process and 0.491 through the FMU (0.517 without
/// the term, standard deviation 0.042): within three of its standard deviations.
#[test]
fn packaged_fmu_runs_the_field_method() {
    let dir = tempfile::tempdir().unwrap();
    let fe = synth::FieldEffects::field_like();
    let nominal = Scenario::default();
    let (v_true, m_true) = (
        nominal.run.speed_kmh * fe.speed_factor,
        nominal.vehicle.carbody_mass_kg * fe.carbody_mass_factor,
    );
    let mut set = small_set_with(dir.path(), fe);
    set.search.method = railtwin_identify::Method::Field;
    let fmu = FmuModel::new(&fmu_path(), &set).unwrap();
    for discrepancy in [false, true] {
        let mut opts = Options::from_set(&set);
        opts.field.support_damping = false;
        // the same rail in both: the FMU runs the file's mesh (1 element per spacing), so the
        // in-process fit does not refine it for its on-board signal (the contact force); with
        // the refinement it fits 0.999 at 18.95 m and the mass to -1.4 % (the FMU: 0.958, -9.9 %)
        opts.field.on_board_elements_per_spacing = 1;
        opts.field.discrepancy = discrepancy;
        let a = identify(&set, &InProcessModel::new(&set), &opts)
            .unwrap()
            .result;
        let b = identify(&set, &fmu, &opts).unwrap().result;
        check_fmu_field_fit(&a, &b, discrepancy, v_true);
    }
    // (the car body mass of this short case, 10 m of sensors, is not the point: it
    // comes out about 11 % low in both, m_true printed for the record)
    eprintln!("car body mass truth {m_true} kg");
}

/// The checks of [`packaged_fmu_runs_the_field_method`] on the in-process fit `a` and the
/// FMU's `b`.
fn check_fmu_field_fit(
    a: &railtwin_identify::IdentifyResult,
    b: &railtwin_identify::IdentifyResult,
    discrepancy: bool,
    v_true: f64,
) {
    let nuis = |r: &railtwin_identify::IdentifyResult, name: &str| {
        let n = r
            .field
            .as_ref()
            .unwrap()
            .nuisances
            .iter()
            .find(|n| n.name == name)
            .unwrap();
        (n.value, n.std)
    };
    for r in [a, b] {
        eprintln!(
            "discrepancy {discrepancy}: {:?}: {} runs, {:.1} s, speed {:?}, mass {:?}, clock {:?}",
            r.detections,
            r.forward_runs,
            r.wall_s,
            nuis(r, "speed_kmh"),
            nuis(r, "carbody_mass_kg"),
            nuis(r, "clock_offset_s")
        );
    }
    let xs = |r: &railtwin_identify::IdentifyResult| {
        r.detections.iter().map(|d| d.x_m).collect::<Vec<_>>()
    };
    assert_eq!(xs(a).len(), 2, "{:?}", xs(a));
    assert_eq!(xs(a), xs(b));
    for (da, db) in a.detections.iter().zip(&b.detections) {
        let truth = if (da.x_m - 13.325).abs() < 1e-6 {
            0.6
        } else {
            1.0
        };
        assert!((da.gamma - db.gamma).abs() < 0.02, "{da:?} vs {db:?}");
        let tol = if discrepancy { 3.0 * db.gamma_std } else { 0.1 };
        assert!(
            (db.gamma - truth).abs() < tol,
            "discrepancy {discrepancy}: {db:?}, truth {truth}, tolerance {tol}"
        );
    }
    // the same fit: the nuisances agree within a tenth of their standard deviations (with
    // the term, a quarter: its 85 coefficients give the two Jacobians' paths more room;
    // measured 0.17 for the car body mass, 0.003 without the term)
    let within = if discrepancy { 0.25 } else { 0.1 };
    for name in ["speed_kmh", "carbody_mass_kg", "clock_offset_s"] {
        let ((va, sa), (vb, _)) = (nuis(a, name), nuis(b, name));
        assert!(
            (va - vb).abs() < within * sa,
            "{name}: {va} vs {vb} (std {sa}, within {within} of it)"
        );
    }
    let (v, _) = nuis(b, "speed_kmh");
    assert!((v / v_true - 1.0).abs() < 1e-3, "speed {v}, truth {v_true}");
}

/// A rail profile in the experiment reaches the FMU (as a temporary CSV named by its
/// `rail_profile_file`): its predictions equal the in-process model's over the same profile,
/// and differ from those over the smooth rail.
#[test]
fn packaged_fmu_sees_the_experiments_rail_profile() {
    let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let rough = small_set_over(
        d1.path(),
        Some(IrregularityParams {
            spectrum: Some(Spectrum::GermanHigh),
            seed: 4,
            ..Default::default()
        }),
    );
    let smooth = small_set(d2.path());
    let g: Vec<f64> = (0..rough.candidates.len())
        .map(|k| if k == 5 { 0.7 } else { 0.0 })
        .collect();
    let a = InProcessModel::new(&rough).predict(&g).unwrap();
    let b = FmuModel::new(&fmu_path(), &rough)
        .unwrap()
        .predict(&g)
        .unwrap();
    let c = InProcessModel::new(&smooth).predict(&g).unwrap();
    let scale = a.amax();
    let (diff, effect) = ((&a - &b).amax(), (&a - &c).amax());
    eprintln!("over a profile: max |in-process - FMU| = {diff:e}, profile effect {effect:e} (scale {scale:e})");
    assert!(diff <= 1e-9 * scale, "predictions differ by {diff:e}");
    assert!(
        effect > 1e-3 * scale,
        "the profile changes the predictions by only {effect:e}"
    );
}
