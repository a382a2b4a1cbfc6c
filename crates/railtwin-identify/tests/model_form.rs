//! Data whose physics differ from the fit's (`synth::FieldEffects::with_model_form_error`:
//! a Timoshenko rail on 0.156 m pads, 8 elements per spacing, an off-nominal vehicle, healthy
//! scatter CoV 10 %, 2 % noise; failures gamma 0.6 on a sensor and 0.8 between two), fitted
//! with `method = "field"`:
//! - wayside, with the model's physics switched to the data's (Timoshenko rail, pads, 4
//!   elements per spacing): the adequacy report says the model explains the data, the
//!   discrepancy term is not significant, both failures are found within 0.1, nothing else;
//! - wayside, with the paper's model (and the discrepancy term, `discrepancy = true`): both failures
//!   found within 0.1, nothing else, and the report says that the model's physics do not
//!   explain the data (the wayside discrepancy term significant) but that the detections hold
//!   (no other check fired);
//! - on board (wheelsets 1 and 4: contact force, wheelset acceleration, rail deflection; the
//!   speed 0.7 % off the stated one), the paper's model: both failures found within 0.1,
//!   nothing else (not met: the paper's rail misreads on-board supports, see
//!   [`on_board_the_paper_model_finds_the_failures`]); with the data's rail and pads in the
//!   fit: the same, with the absolute coverage;
//! - healthy tracks with the same error, wayside and on board: no detection;
//! - in every case, the true support within two standard deviations for at least 90 % of the
//!   fasteners: as it stands for the fit with the data's physics; against each side's
//!   healthy median for the paper's model, whose supports describe an equivalent track (on
//!   these cases its fastener stiffness x 1.07 .. 1.16 and healthy median 1.02 .. 1.15, the
//!   true median 0.99 .. 1.03: a point-supported Euler-Bernoulli rail needs a stiffer
//!   foundation to give the deflection basin of a shear-flexible rail on pads), so that only
//!   the relative supports have a true value to cover (the absolute coverage is printed:
//!   0.49 .. 0.91 on these cases).
//!
//! A fit takes about 1 minute (the paper's model) or 3 (the data's) on a 2-core machine:
//! ignored in the test command, run with
//! `cargo test --release -p railtwin-identify --test model_form -- --ignored --test-threads 1`
//! (`MODEL_FORM_SEEDS=1,2,3` for more seeds, `MODEL_FORM_HEALTHY_SEEDS=1,2,...,10` for the
//! healthy tracks, `MODEL_FORM_SIDES=on-board` for one side of them).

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
    /// The on-board vehicle factors (wheelset mass, Hertz constant) estimated too.
    vehicle: bool,
    /// The data's vehicle in the fit (its primary suspension, bogie and wheelset masses and
    /// Hertz constant; the car body stays a nuisance), else the nominal one.
    data_vehicle: bool,
    /// Elements per fastener spacing of the fit's rail with the data's physics (the data
    /// have 8).
    fit_elements: u32,
}

/// The fraction of fasteners whose true support lies within two standard deviations of the
/// estimate: as it stands, and with each side over its healthy median.
struct Coverage {
    absolute: f64,
    relative: f64,
}

/// The case's fit and its coverage.
fn run(c: &Case) -> (IdentifyResult, Coverage) {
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
    set.search.field.discrepancy = true;
    if c.data_physics {
        for e in &mut set.experiments {
            let t = &mut e.scenario.track;
            t.rail_beam = RailBeamTheory::Timoshenko;
            t.pad_length_m = 0.156;
            t.elements_per_spacing = c.fit_elements;
        }
    }
    if c.data_vehicle {
        // the factors the data were made with
        let mf = FieldEffects::default().with_model_form_error();
        for e in &mut set.experiments {
            let v = &mut e.scenario.vehicle;
            v.primary_stiffness_n_per_m *= mf.primary_stiffness_factor;
            v.primary_damping_n_s_per_m *= mf.primary_damping_factor;
            v.bogie_mass_kg *= mf.bogie_mass_factor;
            v.bogie_pitch_inertia_kg_m2 *= mf.bogie_mass_factor;
            v.wheelset_mass_kg *= mf.wheelset_mass_factor;
            e.scenario.contact.hertz_constant_n_per_m1_5 *= mf.hertz_factor;
        }
    }
    set.search.field.switches.wheelset_mass = c.vehicle;
    set.search.field.switches.hertz = c.vehicle;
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
        } else {
            eprintln!("  not covered: x {x:.3} m, support {s:.3} +- {sd:.3}, true {s_true:.3}");
        }
    }
    let coverage = covered as f64 / r.fasteners.len() as f64;
    // the same against each side's healthy median: a model of other physics fits an
    // equivalent track whose level can differ from the true one as a whole
    let healthy = |v: Vec<f64>| {
        let mut v = v;
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let failed_at = |x: f64| c.failed.iter().any(|&(xf, _)| (xf - x).abs() < 1e-6);
    let med_fit = healthy(
        r.fasteners
            .iter()
            .filter(|fe| !failed_at(fe.x_m))
            .map(|fe| fe.support.unwrap())
            .collect(),
    );
    let med_true = healthy(
        data.truth
            .support
            .iter()
            .filter(|&&(x, _)| !failed_at(x))
            .map(|&(_, s)| s)
            .collect(),
    );
    let relative = r
        .fasteners
        .iter()
        .zip(&data.truth.support)
        .filter(|(fe, &(_, s_true))| {
            let (s, sd) = (fe.support.unwrap(), fe.support_std.unwrap());
            (s / med_fit - s_true / med_true).abs() <= 2.0 * sd / med_fit
        })
        .count() as f64
        / r.fasteners.len() as f64;
    eprintln!(
        "  healthy median support {med_fit:.3} (true {med_true:.3}); coverage against the medians {relative:.3}"
    );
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
    let misfit = r
        .sensors
        .iter()
        .filter_map(|s| s.misfit_ratio)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), m| {
            (lo.min(m), hi.max(m))
        });
    eprintln!(
        "  misfit ratio per sensor {:.3} .. {:.3}",
        misfit.0, misfit.1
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
    (
        r,
        Coverage {
            absolute: coverage,
            relative,
        },
    )
}

/// Every failure of `failed` found at its fastener with gamma within 0.1, nothing else, and
/// the true support within two standard deviations for at least 90 % of the fasteners
/// (`coverage`: the absolute one when the fit has the data's physics, the one against the
/// healthy medians for the paper's model, which fits an equivalent track whose level as a
/// whole differs from the true one; `None`: not checked); the points missed, as messages.
fn check_detections(
    seed: u64,
    failed: &[(f64, f64)],
    r: &IdentifyResult,
    coverage: Option<f64>,
) -> Vec<String> {
    let mut missed = Vec::new();
    for d in &r.detections {
        if !failed.iter().any(|&(x, _)| (d.x_m - x).abs() < 1e-6) {
            missed.push(format!("seed {seed}: false detection at {} m", d.x_m));
        }
    }
    for &(x, gamma) in failed {
        match r.detections.iter().find(|d| (d.x_m - x).abs() < 1e-6) {
            None => missed.push(format!("seed {seed}: {x} m not found")),
            Some(d) if (d.gamma - gamma).abs() >= 0.1 => {
                missed.push(format!("seed {seed}: {x} m gamma {:.3}", d.gamma))
            }
            Some(_) => {}
        }
    }
    if let Some(c) = coverage.filter(|&c| c < 0.9) {
        missed.push(format!("seed {seed}: coverage {c:.3}"));
    }
    missed
}

/// Runs the case `case(seed)` on every seed of the environment variable `var` (default
/// `default`): every point missed, the detections and the coverage
/// ([`check_detections`]; `absolute` coverage or against the healthy medians) and what
/// `extra` finds missing in each fit.
fn over_seeds(
    var: &str,
    default: &[u64],
    case: impl Fn(u64) -> Case<'static>,
    absolute: bool,
    extra: impl Fn(u64, &IdentifyResult) -> Vec<String>,
) -> Vec<String> {
    let mut missed = Vec::new();
    for seed in seeds(var, default) {
        let c = case(seed);
        let (r, coverage) = run(&c);
        let cov = if absolute {
            coverage.absolute
        } else {
            coverage.relative
        };
        missed.extend(check_detections(seed, c.failed, &r, Some(cov)));
        missed.extend(extra(seed, &r));
    }
    missed
}

/// [`over_seeds`] over `MODEL_FORM_SEEDS` (default: seed 1), failing with every point
/// missed.
fn failure_seeds(
    case: impl Fn(u64) -> Case<'static>,
    absolute: bool,
    extra: impl Fn(u64, &IdentifyResult) -> Vec<String>,
) {
    all_met(over_seeds("MODEL_FORM_SEEDS", &[1], case, absolute, extra));
}

/// Fails with every point missed over the seeds (each seed runs).
fn all_met(missed: Vec<String>) {
    assert!(missed.is_empty(), "{}", missed.join("\n"));
}

impl Case<'static> {
    /// The paper's model in the fit, without the vehicle factors.
    fn paper(seed: u64, failed: &'static [(f64, f64)], on_board: bool) -> Self {
        Case {
            seed,
            failed,
            on_board,
            data_physics: false,
            vehicle: false,
            data_vehicle: false,
            fit_elements: 4,
        }
    }
}

/// The adequacy report of a fit.
fn adequacy(r: &IdentifyResult) -> &railtwin_identify::result::Adequacy {
    r.field.as_ref().unwrap().adequacy.as_ref().unwrap()
}

/// The points missed by a fit with the data's physics: it must explain the data, with no
/// significant discrepancy term.
fn explained(seed: u64, r: &IdentifyResult) -> Vec<String> {
    let a = adequacy(r);
    let mut missed = Vec::new();
    if !a.model_explains_data {
        missed.push(format!("seed {seed}: not explained: {:?}", a.reasons));
    }
    if a.discrepancy.iter().any(|d| d.significant) {
        missed.push(format!("seed {seed}: a significant discrepancy term"));
    }
    missed
}

/// The data's rail and pads in the fit, wayside or on board (there with the vehicle's
/// wheelset mass and Hertz constant estimated too): explained, and the failures found with
/// the absolute coverage.
fn data_physics_explain(on_board: bool) {
    let case = |seed| Case {
        data_physics: true,
        vehicle: on_board,
        ..Case::paper(seed, &FAILED, on_board)
    };
    failure_seeds(case, true, explained);
}

#[test]
#[ignore = "acceptance: about 3 minutes per fit"]
fn the_data_physics_in_the_fit_explain_the_data() {
    data_physics_explain(false);
}

/// The same on board, the vehicle's factors estimated. Measured (seed 1) with them: the
/// wheelset mass at its bound (x 1.2, true 1.05) from the first round on, the damping x 1.5
/// (stopped after 3 rounds, about 80 s each). Without them: both
/// failures (0.631, 0.843), no false detection, absolute coverage 0.938, no nuisance at a
/// bound, but not explained: the acceleration residuals structured (lag-1 0.57, 0.64) and
/// the contact force's term 5.9 x its noise (2.8 % of the signal), what the nominal vehicle
/// leaves (263 s).
#[test]
#[ignore = "not met: the vehicle factors go to their bounds (see the doc comment)"]
fn on_board_the_data_physics_in_the_fit_explain_the_data() {
    data_physics_explain(true);
}

/// On board with the data's rail, pads, mesh (8 elements per spacing) and vehicle in the
/// fit (only the car body, speed, clock, gains, offsets and nominal fasteners estimated, as
/// always): the data's physics less their noise, healthy scatter and recorder, so the
/// adequacy report must say the model explains the data (misfit about 1, no significant
/// discrepancy term, residuals not structured), and the failures are found within 0.1 with
/// the absolute coverage. Met (seed 1, 456 s): explained, detections reliable, misfit
/// ratios 0.59-1.17, no discrepancy term significant (force 2.6, acceleration 2.9,
/// deflection 0.03 x their noise, limit 4), 0.589 / 0.782, coverage 1.000, the mesh rounds
/// settled (1.7 % at the fifth).
/// Each difference left out shows in the report by name: with the fit's rail on 4
/// elements (355 s) the accelerations' residuals are structured (lag-1 0.54, 0.59, limit
/// 0.50; the failures 0.603 / 0.809, coverage 1.000, no discrepancy term significant);
/// with the nominal vehicle as well (below) the contact force's discrepancy term is 5.9 x
/// its noise.
#[test]
#[ignore = "acceptance: about 8 minutes per fit"]
fn on_board_the_data_physics_and_vehicle_in_the_fit_explain_the_data() {
    let case = |seed| Case {
        data_physics: true,
        data_vehicle: true,
        fit_elements: 8,
        ..Case::paper(seed, &FAILED, true)
    };
    failure_seeds(case, true, explained);
}

/// On board with the data's rail and pads in the fit and the nominal vehicle (its factors
/// not estimated): both failures within 0.1, nothing else, the absolute coverage. Met on
/// seeds 1, 2, 3: 0.621 / 0.831, 0.627 / 0.821, 0.638 / 0.838, coverage 0.988 / 1.000 /
/// 0.951, "not explained" (the vehicle's error: acceleration residuals structured, the
/// force and acceleration terms 5-6 times their noise), 386-627 s a fit on the shared
/// machine. What the on-board case needs where the paper's model cannot give it: a
/// shear-flexible rail makes
/// each fastener count more in the contact force and the wheelset acceleration than a
/// point-supported Euler-Bernoulli rail does (docs/identify.md, "Why the paper's rail
/// misreads on-board supports"), so the rail's shear has to be in the fit.
#[test]
#[ignore = "acceptance: about 4 minutes per fit"]
fn on_board_the_rails_shear_in_the_fit_finds_the_failures() {
    let case = |seed| Case {
        data_physics: true,
        ..Case::paper(seed, &FAILED, true)
    };
    failure_seeds(case, true, |_, _| Vec::new());
}

#[test]
#[ignore = "acceptance: about 1.5 minutes per fit"]
fn the_paper_model_finds_the_failures_and_reports_its_error() {
    let case = |seed| Case::paper(seed, &FAILED, false);
    failure_seeds(case, false, |seed, r| {
        let a = adequacy(r);
        let mut missed = Vec::new();
        if a.model_explains_data {
            missed.push(format!("seed {seed}: reported as explained"));
        }
        if !a.detections_reliable {
            missed.push(format!("seed {seed}: not reliable: {:?}", a.reasons));
        }
        if !a
            .discrepancy
            .iter()
            .any(|d| d.significant && d.quantity == "rail_displacement")
        {
            missed.push(format!("seed {seed}: no significant wayside term"));
        }
        missed
    });
}

/// Not met, and not to be met reliably by the paper's rail. Seeds 1, 2, 3 (the speed from
/// the sleeper line): gamma 0.569 / 0.782, 0.639 / 0.869, 0.729 / 0.945 for the true 0.6 /
/// 0.8 (seed 3 off by 0.13 and 0.15), no false detection, each reported "not reliable" (the
/// fastener damping at its bound; seed 1's car body +42 %). The estimates move with where
/// the car body, the damping and the speed settle, because the rail's shear makes each
/// fastener count 1.13-1.16 times more in the contact force and the wheelset acceleration
/// than the paper's point-supported rail gives (`railtwin-model`'s
/// `shear_makes_each_fastener_count_more_under_the_wheel`), which no nuisance of the
/// paper's model reproduces: with the speed started 0.03 % high (the wheelset-delay start
/// of earlier versions) every deviation came out about 1.2 times the truth (0.720 / 0.964,
/// 0.692 / 0.932, 0.731 / 0.961). With the rail's shear in the fit the failures are found
/// within 0.1 on every seed ([`on_board_the_rails_shear_in_the_fit_finds_the_failures`]).
#[test]
#[ignore = "not met: seed 3 off by 0.13 / 0.15, the paper's rail lacks the rail's shear (see the doc comment)"]
fn on_board_the_paper_model_finds_the_failures() {
    let case = |seed| Case::paper(seed, &FAILED, true);
    failure_seeds(case, false, |_, _| Vec::new());
}

/// On board with the vehicle's wheelset mass and Hertz constant estimated (`[nuisance]`
/// `wheelset_mass`, `hertz`): what was hoped, the failures as without them and the vehicle's
/// error no longer pushed into the fastener damping, the car body mass and the gains (no
/// nuisance at its bound). Measured (seed 1): not so. The wheelset mass goes to its bound
/// (1080 kg, true 945), the damping (x 0.4) and the car body (x 1.6) stay at theirs, the
/// contact force gain 0.74, and the gammas come out 0.516 / 0.692 (0.8 missed by 0.108):
/// the on-board signals' error is the rail's (shear, pads), which the vehicle's factors only
/// mimic.
#[test]
#[ignore = "not met: the vehicle factors go to their bounds on this case (see the doc comment)"]
fn on_board_with_the_vehicle_factors() {
    let case = |seed| Case {
        vehicle: true,
        ..Case::paper(seed, &FAILED, true)
    };
    failure_seeds(case, false, |seed, r| {
        adequacy(r)
            .nuisances_at_bounds
            .iter()
            .map(|h| format!("seed {seed}: {} at its bound {}", h.name, h.bound))
            .collect()
    });
}

/// Healthy tracks with the model-form error, wayside and on board: no detection, and the
/// true supports within two standard deviations (against the healthy medians) for at least
/// 90 % of the fasteners. Measured on seeds 1 to 10 (`MODEL_FORM_HEALTHY_SEEDS`), 21-43 s
/// a fit: no detection on any of the 20; the coverage on board 1.000 on every seed,
/// wayside 0.889-0.975 (mean 0.937), seed 9 at 0.889 (72 of 81 fasteners, one short of
/// 90 %): not met on that seed. A calibrated 2-sd interval covers 95.4 % of 81 fasteners
/// with a binomial sd of 2.3 %: exact standard deviations would leave a seed under 90 %
/// with probability 0.011, a coverage of 93.7 % (the ten seeds' mean) with 0.069.
#[test]
#[ignore = "acceptance: 1.5 to 2 minutes per fit; seed 9's wayside coverage 0.889 (see the doc comment)"]
fn healthy_tracks_give_no_detection() {
    let mut missed = Vec::new();
    // MODEL_FORM_SIDES: "wayside", "on-board" or both (the default)
    let sides = std::env::var("MODEL_FORM_SIDES").unwrap_or_default();
    let mut ran = 0;
    for on_board in [false, true] {
        let name = if on_board { "on-board" } else { "wayside" };
        if !sides.is_empty() && !sides.split(',').any(|s| s.trim() == name) {
            continue;
        }
        ran += 1;
        let case = |seed| Case::paper(seed, &[], on_board);
        missed.extend(over_seeds(
            "MODEL_FORM_HEALTHY_SEEDS",
            &[1],
            case,
            false,
            |_, _| Vec::new(),
        ));
    }
    assert!(
        ran > 0,
        "MODEL_FORM_SIDES={sides}: allowed wayside, on-board"
    );
    all_met(missed);
}

/// The vehicle's factors measure what they claim: on-board data of the paper's physics whose
/// only errors are a wheelset 10 % heavier and a contact 20 % softer than stated (healthy
/// scatter CoV 10 %, 2 % noise), fitted with `wheelset_mass` and `hertz` on: both factors
/// within 5 % of the truth, both failures found within 0.1, nothing else. Measured: not so.
/// The wheelset factor goes to its bound (1.2 +- 0.046), the Hertz factor to 0.875 +- 0.095,
/// and with them the fastener stiffness to x 0.69, the damping to its bound 0.4 and the car
/// body to +15 %; one failure (78.95 m, 0.591 +- 0.089) found, the other lost (183 s). With
/// a free offset per sensor the on-board signals give the static wheel load only through
/// their dynamic part, where the load, the track's stiffness and damping, the unsprung mass
/// and the contact stiffness trade off.
#[test]
#[ignore = "not met: the vehicle factors are not determined by these signals (see the doc comment)"]
fn on_board_vehicle_factors_recover_the_vehicle() {
    let dir = tempfile::tempdir().unwrap();
    let sc = common::scenario(&FAILED);
    let nominal = sc.clone();
    let field = FieldEffects {
        scatter_cov: 0.1,
        scatter_failed: false,
        wheelset_mass_factor: 1.1,
        hertz_factor: 0.8,
        ..FieldEffects::default()
    };
    let (mut set, _) = common::make_field(
        dir.path(),
        sc,
        common::on_board(),
        0.02,
        1,
        field,
        (common::X_FROM_M, common::X_TO_M),
    );
    set.search.field.switches.wheelset_mass = true;
    set.search.field.switches.hertz = true;
    let mut opts = Options::from_set(&set);
    opts.progress = Some(std::sync::Arc::new(|m: &str| eprintln!("  {m}")));
    let r = identify(&set, &InProcessModel::new(&set), &opts)
        .unwrap()
        .result;
    let value = |name: &str| {
        r.field
            .as_ref()
            .unwrap()
            .nuisances
            .iter()
            .find(|n| n.name == name)
            .map(|n| (n.value, n.std))
            .unwrap()
    };
    let (m, m_sd) = value("wheelset_mass_kg");
    let (h, h_sd) = value("hertz_constant_n_per_m1_5");
    let m_factor = m / nominal.vehicle.wheelset_mass_kg;
    let h_factor = h / nominal.contact.hertz_constant_n_per_m1_5;
    eprintln!(
        "wheelset x {m_factor:.4} +- {:.4} (true 1.1), Hertz x {h_factor:.4} +- {:.4} (true 0.8); detections {:?}",
        m_sd / nominal.vehicle.wheelset_mass_kg,
        h_sd / nominal.contact.hertz_constant_n_per_m1_5,
        r.detections
    );
    let mut missed = check_detections(1, &FAILED, &r, None);
    if (m_factor / 1.1 - 1.0).abs() > 0.05 {
        missed.push(format!("wheelset mass factor {m_factor:.4}, true 1.1"));
    }
    if (h_factor / 0.8 - 1.0).abs() > 0.05 {
        missed.push(format!("Hertz factor {h_factor:.4}, true 0.8"));
    }
    all_met(missed);
}
