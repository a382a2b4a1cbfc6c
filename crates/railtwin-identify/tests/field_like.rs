//! Identification on field-like data (the issue's acceptance case): the data come from a
//! different model than the fit (4 elements per fastener spacing instead of 1, healthy
//! stiffness scatter CoV 10 %, the train 2 % faster than stated, a clock offset of 0.05 s,
//! sensor gains +-5 % and offsets, a car body 25 % heavier than nominal, 2 % noise), and the
//! fit uses the nominal paper scenario with every nuisance estimated.
//!
//! The expected values are the truth the data were made from (truth.json): every failure
//! found at its fastener with gamma within 0.1, no false detection, speed within 0.1 %,
//! clock within 1 ms, car body mass within 5 %, and the true support within two standard
//! deviations for at least 90 % of the fasteners.

mod common;

use railtwin_identify::synth::FieldEffects;
use railtwin_identify::{identify, InProcessModel, Options};

struct Case<'a> {
    name: &'a str,
    failed: &'a [(f64, f64)],
    seed: u64,
    field: FieldEffects,
    /// The fasteners identified, m.
    search_x_m: (f64, f64),
    /// On-board sensors (wheelsets 1 and 4) instead of the wayside ones.
    on_board: bool,
}

const STRETCH: (f64, f64) = (common::X_FROM_M, common::X_TO_M);

fn run(case: &Case) -> Run {
    let dir = tempfile::tempdir().unwrap();
    let mut sc = common::scenario(case.failed);
    if let Ok(n) = std::env::var("PROBE_FIT_MESH") {
        sc.track.elements_per_spacing = n.parse().unwrap();
    }
    let sensors = if case.on_board {
        common::on_board()
    } else {
        common::wayside(&sc, 5)
    };
    let (set, data) = common::make_field(
        dir.path(),
        sc,
        sensors,
        0.02,
        case.seed,
        case.field.clone(),
        case.search_x_m,
    );
    let model = InProcessModel::new(&set);
    let mut opts = Options::from_set(&set);
    opts.progress = Some(std::sync::Arc::new(|m: &str| eprintln!("  {m}")));
    if std::env::var("PROBE_KONLY").is_ok() {
        opts.field.support_damping = false;
    }
    if let Ok(r) = std::env::var("PROBE_REFINE") {
        opts.field.mesh_refine = r.parse().unwrap();
    }
    if std::env::var("PROBE_NOMESH").is_ok() {
        opts.field.mesh_check = false;
    }
    let id = identify(&set, &model, &opts).unwrap();
    let r = &id.result;
    assert_eq!(r.method, railtwin_identify::Method::Field);
    let f = r.field.as_ref().unwrap();
    let t = &data.truth;
    eprintln!(
        "{} (seed {}): {} forward runs, {} sensitivity columns, {} iterations, {:.1} s, spread {:.3}, z* {:.2}",
        case.name, case.seed, r.forward_runs, r.sensitivity_columns, r.iterations, r.wall_s, f.healthy_scatter, f.z_threshold
    );
    for n in &f.nuisances {
        if !n.name.starts_with("offset") {
            eprintln!(
                "  {} = {:.6} +- {:.6} {} (nominal {})",
                n.name, n.value, n.std, n.unit, n.nominal
            );
        }
    }
    eprintln!(
        "  truth: speed {:.4} km/h, clock {} s, mass {} kg",
        t.speed_kmh, t.clock_offset_s, t.carbody_mass_kg
    );
    eprintln!("  mesh correction max {:?}", f.mesh_correction_max);
    for w in f
        .warnings
        .iter()
        .chain(&f.degeneracies)
        .chain(&f.flagged_sensors)
    {
        eprintln!("  note: {w}");
    }
    for s in &r.sensors {
        eprintln!(
            "  sensor {}: sigma {:.3e}, data noise {:.3e}, misfit {:.2}, corr time {:.1}, masked {}, down {}",
            s.column, s.noise_sigma, s.noise_sigma_data.unwrap(), s.misfit_ratio.unwrap(),
            s.correlation_time.unwrap(), s.masked.unwrap(), s.downweighted.unwrap()
        );
    }
    let mut covered = 0;
    for (fe, &(x, s_true)) in r.fasteners.iter().zip(&t.support) {
        assert!((fe.x_m - x).abs() < 1e-6);
        let s = fe.support.unwrap();
        let sd = fe.support_std.unwrap();
        if (s - s_true).abs() <= 2.0 * sd {
            covered += 1;
        }
        let failed = case.failed.iter().any(|&(xf, _)| (xf - x).abs() < 1e-6);
        if failed || fe.z.unwrap() > f.z_threshold || (s - s_true).abs() > 2.0 * sd {
            eprintln!(
                "  x {x:.3}: support {s:.3} +- {sd:.3} (true {s_true:.3}), gamma {:.3}, z {:.2}, p {:.3}{}",
                fe.gamma, fe.z.unwrap(), fe.p_fail.unwrap(), if failed { "  FAILED" } else { "" }
            );
        }
    }
    eprintln!("  coverage {covered} / {}", r.fasteners.len());
    if let Ok(path) = std::env::var("PROBE_CSV") {
        let mut out = String::from("x_m,support,support_std,true_support,gamma,z\n");
        for (fe, &(x, s_true)) in r.fasteners.iter().zip(&t.support) {
            out += &format!(
                "{x},{},{},{s_true},{},{}\n",
                fe.support.unwrap(),
                fe.support_std.unwrap(),
                fe.gamma,
                fe.z.unwrap()
            );
        }
        std::fs::write(path, out).unwrap();
    }
    for d in &r.detections {
        eprintln!(
            "  detection at {:.3} m, gamma {:.3} +- {:.3}",
            d.x_m, d.gamma, d.gamma_std
        );
    }
    Run {
        coverage: covered as f64 / r.fasteners.len() as f64,
        result: id.result,
        truth: Some(data.truth),
    }
}

/// What a case must show; `None` skips a point.
struct Expect {
    /// Largest error of a failure's gamma.
    gamma_tol: f64,
    /// Relative speed error.
    speed_tol: Option<f64>,
    /// Clock error, s.
    clock_tol_s: Option<f64>,
    /// Relative car body mass error.
    mass_tol: Option<f64>,
    /// Least fraction of fasteners whose true support lies within two standard deviations.
    coverage: Option<f64>,
}

/// The issue's acceptance criteria.
const ISSUE: Expect = Expect {
    gamma_tol: 0.1,
    speed_tol: Some(1e-3),
    clock_tol_s: Some(1e-3),
    mass_tol: Some(0.05),
    coverage: Some(0.9),
};

/// Runs a case and checks it: every failure found at its fastener with gamma within
/// `gamma_tol` of the truth, no other detection, and the nuisances as `expect` says.
fn check(case: &Case, expect: &Expect) -> railtwin_identify::IdentifyResult {
    let r = run(case);
    let t = r.truth.as_ref().unwrap();
    let res = &r.result;
    let f = res.field.as_ref().unwrap();
    for &(x, g) in case.failed {
        assert!(
            res.detections.iter().any(|d| (d.x_m - x).abs() < 1e-6),
            "{}: failure at {x} m not detected: {:?}",
            case.name,
            res.detections
        );
        let fe = res
            .fasteners
            .iter()
            .find(|e| (e.x_m - x).abs() < 1e-6)
            .unwrap();
        assert!(
            (fe.gamma - g).abs() <= expect.gamma_tol,
            "{}: gamma at {x} m = {:.3}, true {g}",
            case.name,
            fe.gamma
        );
    }
    assert_eq!(
        res.detections.len(),
        case.failed.len(),
        "{}: false detections: {:?}",
        case.name,
        res.detections
    );
    let nuis = |name: &str| f.nuisances.iter().find(|n| n.name == name).unwrap().value;
    if let Some(tol) = expect.speed_tol {
        let v = nuis("speed_kmh");
        assert!(
            (v / t.speed_kmh - 1.0).abs() <= tol,
            "{}: speed {v} km/h, true {}",
            case.name,
            t.speed_kmh
        );
    }
    if let Some(tol) = expect.clock_tol_s {
        let c = nuis("clock_offset_s");
        assert!(
            (c - t.clock_offset_s).abs() <= tol,
            "{}: clock {c} s, true {}",
            case.name,
            t.clock_offset_s
        );
    }
    if let Some(tol) = expect.mass_tol {
        let m = nuis("carbody_mass_kg");
        assert!(
            (m / t.carbody_mass_kg - 1.0).abs() <= tol,
            "{}: mass {m} kg, true {}",
            case.name,
            t.carbody_mass_kg
        );
    }
    if let Some(c) = expect.coverage {
        assert!(
            r.coverage >= c,
            "{}: coverage {:.3} < {c}",
            case.name,
            r.coverage
        );
    }
    r.result
}

/// The identification of a case and the truth behind it.
struct Run {
    result: railtwin_identify::IdentifyResult,
    truth: Option<railtwin_identify::synth::FieldTruth>,
    coverage: f64,
}

/// Field effects from the environment (`PROBE=mesh,clock,...`), for measuring each one.
fn probe_effects() -> FieldEffects {
    let Ok(list) = std::env::var("PROBE") else {
        return FieldEffects::field_like();
    };
    let all = FieldEffects::field_like();
    let mut f = FieldEffects::default();
    for w in list.split(',') {
        match w {
            "mesh" => f.elements_per_spacing = all.elements_per_spacing,
            "scatter" => f.scatter_cov = all.scatter_cov,
            "speed" => f.speed_factor = all.speed_factor,
            "clock" => f.clock_offset_s = all.clock_offset_s,
            "gains" => f.gain_spread = all.gain_spread,
            "offsets" => f.offset_fraction = all.offset_fraction,
            "mass" => f.carbody_mass_factor = all.carbody_mass_factor,
            "" => {}
            other => panic!("unknown effect {other}"),
        }
    }
    f
}

/// A case for measuring: `PROBE` as above, `PROBE_SEED` (default 1), `PROBE_FAILED` as
/// `K:GAMMA,...` with K the fastener of the stretch (default `10:1,47:0.5`).
#[test]
#[ignore]
fn probe() {
    let seed = std::env::var("PROBE_SEED").map_or(1, |s| s.parse().unwrap());
    let failed: Vec<(f64, f64)> = std::env::var("PROBE_FAILED")
        .unwrap_or_else(|_| "10:1,47:0.5".into())
        .split(',')
        .filter(|w| !w.is_empty())
        .map(|w| {
            let (k, g) = w.split_once(':').unwrap();
            (common::fastener_x(k.parse().unwrap()), g.parse().unwrap())
        })
        .collect();
    run(&Case {
        name: "probe",
        failed: &failed,
        seed,
        field: probe_effects(),
        search_x_m: STRETCH,
        on_board: std::env::var("PROBE_ONBOARD").is_ok(),
    });
}

/// The issue's case, seed 1: a failure at a sensor (gamma 1) and one between sensors (0.5).
/// Checked here: the failures (gamma within 0.1), no false detection, the speed within
/// 0.1 %, the clock within 1 ms, the car body mass within 5 %. The coverage (90 %) is
/// checked on three seeds by `issue_acceptance_all_points`.
#[test]
fn field_like_failure_at_a_sensor_and_one_between_sensors() {
    check(
        &Case {
            name: "field-like seed 1: k=10 gamma 1, k=47 gamma 0.5",
            failed: &[(common::fastener_x(10), 1.0), (common::fastener_x(47), 0.5)],
            seed: 1,
            field: FieldEffects::field_like(),
            search_x_m: STRETCH,
            on_board: false,
        },
        &Expect {
            coverage: None,
            ..ISSUE
        },
    );
}

/// What the issue asks of a healthy track: no detection at all (the nuisances are printed;
/// on seed 2 the car body mass comes out 0.8 % high, 76 of 81 true supports within 2 std;
/// without the guard fasteners: 5.4 % and 44 of 81).
const NO_DETECTION: Expect = Expect {
    gamma_tol: 0.1,
    speed_tol: None,
    clock_tol_s: None,
    mass_tol: None,
    coverage: None,
};

/// On board only (wheelsets 1 and 4: contact force, wheelset acceleration, rail deflection
/// under the wheel), the same field-like data but position-referenced (the record's times
/// from the vehicle's position, so no clock offset: on-board signals cannot tell one from
/// the vehicle's position). The fit's rail gets 2 elements per spacing (on-board signals are
/// read between the nodes). Measured: both failures (0.997, 0.526), speed -0.005 %, mass
/// -1.95 %, 81 of 81 within 2 std, 44 s.
#[test]
fn on_board_field_like_failures_found() {
    check(
        &Case {
            name: "on board, field-like seed 1: k=10 gamma 1, k=47 gamma 0.5",
            failed: &[(common::fastener_x(10), 1.0), (common::fastener_x(47), 0.5)],
            seed: 1,
            field: on_board_effects(),
            search_x_m: STRETCH,
            on_board: true,
        },
        &Expect {
            clock_tol_s: None,
            coverage: None,
            ..ISSUE
        },
    );
}

/// The field-like effects of a position-referenced on-board record (no clock offset).
fn on_board_effects() -> FieldEffects {
    FieldEffects {
        clock_offset_s: 0.0,
        ..FieldEffects::field_like()
    }
}

/// The acceptance cases: three seeds, each with two failures `(x_m, gamma)` at other
/// positions.
fn acceptance_cases() -> [(u64, Vec<(f64, f64)>); 3] {
    [
        (
            1,
            vec![(common::fastener_x(10), 1.0), (common::fastener_x(47), 0.5)],
        ),
        (
            3,
            vec![(common::fastener_x(22), 0.7), (common::fastener_x(63), 0.9)],
        ),
        (
            5,
            vec![(common::fastener_x(30), 0.6), (common::fastener_x(71), 1.0)],
        ),
    ]
}

/// On board, three seeds and positions, every point but the clock (not identifiable on
/// board). Measured: seeds 1/3/5 gammas 0.997/0.526, 0.669/0.870, 0.575/0.997, speed within
/// 0.007 %, mass -1.95 %, +4.7 %, +0.3 %, 81 of 81 within 2 std in each.
#[test]
#[ignore]
fn on_board_acceptance_three_seeds() {
    for (seed, failed) in acceptance_cases() {
        check(
            &Case {
                name: &format!("on board, field-like seed {seed}"),
                failed: &failed,
                seed,
                field: on_board_effects(),
                search_x_m: STRETCH,
                on_board: true,
            },
            &Expect {
                clock_tol_s: None,
                ..ISSUE
            },
        );
    }
}

/// A healthy track with the same scatter and nuisances: no detection at all.
#[test]
fn field_like_healthy_track_has_no_detection() {
    check(
        &Case {
            name: "field-like seed 2, healthy",
            failed: &[],
            seed: 2,
            field: FieldEffects::field_like(),
            search_x_m: STRETCH,
            on_board: false,
        },
        &NO_DETECTION,
    );
}

/// Every point of the issue on three seeds and positions (about 4 min on one core).
/// Measured with the sensitivities' 12 m reach: coverage 74, 73, 73 of 81 (the least is
/// 90.1 %: one fastener from failing; 72 before the reach, whose 1.6e-3 truncation moves
/// the standard deviations slightly), gammas 0.999/0.499, 0.657/0.839, 0.573/1.000.
#[test]
#[ignore]
fn issue_acceptance_all_points() {
    for (seed, failed) in acceptance_cases() {
        check(
            &Case {
                name: &format!("field-like seed {seed}"),
                failed: &failed,
                seed,
                field: FieldEffects::field_like(),
                search_x_m: STRETCH,
                on_board: false,
            },
            &ISSUE,
        );
    }
}

/// Ten healthy tracks with the issue's scatter and nuisances: no detection at all (about
/// 30 min).
#[test]
#[ignore]
fn healthy_tracks_ten_seeds() {
    for seed in 10..20 {
        check(
            &Case {
                name: &format!("healthy seed {seed}"),
                failed: &[],
                seed,
                field: FieldEffects::field_like(),
                search_x_m: STRETCH,
                on_board: false,
            },
            &NO_DETECTION,
        );
    }
}

/// Dirty data on top of the field-like case: 2 % of the samples lost in gaps, 0.2 % hit by
/// spikes of 30 sigma, one dead and one reversed sensor, and the train 1 % slower than
/// stated, so that the record runs past the stated run. The dead and the reversed sensor are
/// flagged by name and left out, the gaps masked and counted, the spikes down-weighted, the
/// record fitted where it overlaps the run; the failure is still found and nothing else.
/// (Fasteners of the first half of the stretch only, to keep the test short.)
#[test]
fn dirty_data_are_flagged_masked_and_still_fitted() {
    let mut field = FieldEffects::field_like();
    field.speed_factor = 0.99;
    field.dropout_fraction = 0.02;
    field.spike_fraction = 0.002;
    field.dead = vec!["rail_displacement_80.825m".into()];
    field.reversed = vec!["rail_displacement_58.950m".into()];
    let case = Case {
        name: "dirty field-like data, k=10 gamma 1",
        failed: &[(common::fastener_x(10), 1.0)],
        seed: 7,
        field,
        search_x_m: (common::X_FROM_M, common::fastener_x(40)),
        on_board: false,
    };
    let r = check(
        &case,
        &Expect {
            clock_tol_s: None,
            coverage: None,
            ..ISSUE
        },
    );
    let f = r.field.as_ref().unwrap();
    let flagged = f.flagged_sensors.join("\n");
    assert!(
        flagged.contains("rail_displacement_80.825m") && flagged.contains("dead"),
        "{flagged}"
    );
    assert!(
        flagged.contains("rail_displacement_58.950m") && flagged.contains("reversed"),
        "{flagged}"
    );
    let warnings = f.warnings.join("\n");
    assert!(warnings.contains("outside the model run"), "{warnings}");
    // One name for a pass, counted from 1 as the nuisances count it ("pass 1").
    assert!(
        flagged.contains("(pass 1)") && warnings.contains("pass 1"),
        "{flagged}\n{warnings}"
    );
    assert!(
        !flagged.contains("experiment 0") && !warnings.contains("experiment 0"),
        "{flagged}\n{warnings}"
    );
    assert!(
        warnings.contains("missing (NaN or empty): masked"),
        "{warnings}"
    );
    let used: Vec<_> = r.sensors.iter().filter(|s| s.used == Some(true)).collect();
    assert_eq!(used.len(), 15);
    assert!(used.iter().all(|s| s.masked.unwrap() > 0));
    let down: usize = used.iter().map(|s| s.downweighted.unwrap()).sum();
    assert!(down > 0, "no sample down-weighted");
}
