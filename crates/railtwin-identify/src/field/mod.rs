//! Field-ready identification ([`Method::Field`](crate::Method::Field)): failed fasteners
//! from data that no model reproduces exactly.
//!
//! **Parameters.** Every candidate fastener gets a support parameter `g_k` in [-1, 1]: its
//! stiffness and damping are `(1 - g_k)` times the (fitted) nominal ones, so a healthy
//! fastener may be softer (`g > 0`) or stiffer (`g < 0`) than nominal and a failed one has
//! `g` = its invalidation factor. Beside them, the nuisances of [`crate::nuisance`]: per pass
//! the speed, the clock offset and the car body mass; per sensor a gain and an offset; global
//! factors on the nominal fastener stiffness and damping. The prediction of sensor `s` at
//! recorder time `t` is `gain_s y_s(t + clock) + offset_s`, `y_s` from the model run with
//! the physical parameters. The Jacobian is exact for the support parameters and the
//! global factors (forward sensitivities of general support parameters,
//! [`railtwin_model::SupportParam`]), analytic for the clock (the model's time derivative),
//! gains and offsets, and central differences for the speed and the mass.
//!
//! **Healthy scatter as a population** (empirical Bayes). Healthy fasteners scatter around
//! the nominal: `g_k ~ N(0, tau^2)`, with the spread `tau` estimated from the data by
//! maximising the evidence (MacKay's fixed point `tau^2 = sum g_k^2 / sum (1 - var_k /
//! tau^2)` over the fasteners taken as healthy: the denominator counts how many of them the
//! data determine; it converges in a few rounds where the EM update needs tens). A fastener
//! taken as failed has no prior. After each fit, every fastener's data-only estimate
//! `g_d` and variance `v_d` follow from the posterior (`1/v_d = 1/var_k - 1/tau^2`,
//! `g_d = g_k / (v_d^-1 var_k)`), and under "healthy" `g_d ~ N(0, tau^2 + v_d)`: the test
//! statistic `z = g_d / sqrt(tau^2 + v_d)` is compared with the one-sided normal quantile at
//! `false_alarm_rate / n` (Bonferroni over the `n` candidates), so that a healthy stretch
//! gives a false alarm with probability at most `false_alarm_rate`. The probability of
//! failure reported beside it is the posterior of a two-class model (healthy `N(0, tau^2)`,
//! failed uniform in [0, 1], prior odds 1 : 50). Fit, test and spread are iterated until
//! the set of failures and `tau` settle.
//!
//! **Honest uncertainty.** Each sensor's noise is estimated from the data themselves (the
//! median absolute second difference, which the smooth signal hardly touches), independent
//! of the fit; the fit's residual is reported beside it (`misfit_ratio` = robust residual
//! scale / data noise: larger than 1 when the model does not explain the data; about 1 is
//! not enough, as the fit may absorb a model error into the nuisances: [`adequacy`] checks
//! those and the residual's structure too).
//! The fit weighs each sensor by its robust residual scale, and the covariance counts each
//! sensor's samples as `N / tau_int` independent ones, `tau_int` the integrated
//! autocorrelation time of its residual: a model error leaves smooth, correlated residuals,
//! and these inflate the standard deviations where white noise would not. A pass whose
//! rail profile is corrected in the fit counts its samples as white: the correction's
//! prior carries the profile's error into the covariance already ([`weights`]).
//!
//! **Dirty data.** Masked samples (NaN, empty cells) and samples outside the model run are
//! left out and counted; spikes are down-weighted by Huber weights (iteratively reweighted
//! least squares); a dead sensor (no signal above its noise) or a reversed one (negative
//! correlation with the model) is flagged by name and left out.

//!
//! **Stages.** [`identify_field`] runs them in order:
//! 1. [`passes`]: each pass prepared: masks, noise from the data, a nominal run, sensors
//!    flagged, the start values of speed and clock ([`start`]: axle-passage lags, sleeper
//!    frequency), the overlap with the model run; the rows of the residual;
//! 2. [`layout`]: the parameter vector (candidates, guards, nuisances), its start and the
//!    priors of a round;
//! 3. rounds of: the fit ([`problem`]: residual and Jacobian of [`model`], support columns
//!    reused), the weights ([`weights`]: robust scales, Huber, correlation times), the
//!    covariance, the failure test ([`failure`]: z, Bonferroni, P(failed)), the healthy
//!    spread ([`population`]), the mesh-error estimate ([`mesh`]); until the failures and
//!    the spread settle;
//! 4. the last mesh correction and the test again;
//! 5. the report ([`report`]), with whether the model explains the data ([`adequacy`]:
//!    nuisances at their bounds or far from their priors, the healthy spread, the mesh
//!    rounds' settling, each sensor's misfit and the structure of its residual).

use std::time::Instant;

use nalgebra::DVector;

use crate::error::IdentifyError;
use crate::experiment::ExperimentSet;
use crate::forward::ScenarioRunner;
use crate::nuisance::NuisanceSwitches;
use crate::options::Options;
use crate::result::Identification;

pub use crate::result::{FieldReport, NuisanceEstimate};
pub use crate::settings::FieldSettings;
pub use crate::settings::{
    ProfileBasis, PROFILE_BSPLINE_SPACING_M, PROFILE_HAT_SPACING_M, PROFILE_SD_MAX_M,
};
pub use signal::noise_from_data;

pub(crate) use layout::guard_length_m;
pub(crate) use start::on_board_speed_m_s;

mod adequacy;
mod discrepancy;
pub(crate) mod failure;
mod layout;
mod mesh;
mod model;
mod passes;
mod population;
mod problem;
mod report;
mod signal;
mod start;
mod weights;

use failure::{std_normal, test_all, z_threshold};
use layout::{with_guards, Layout};
use model::FieldModel;
use passes::{prepare_passes, Rows};
use population::{next_spread, TAU0};
use problem::{covariance, fit, Frozen};
use report::Outcome;
use weights::Weights;

/// Identifies the fasteners of `set` with every nuisance of `settings`.
///
/// `runner`: a black box that runs the passes (an FMU: the supports as per-fastener
/// stiffness factors, so stiffness only; speed, mass and the global factors as its
/// parameters; the Jacobian's support columns by forward differences), or `None` for the
/// in-process model.
pub fn identify_field(
    set: &ExperimentSet,
    opts: &Options,
    settings: &FieldSettings,
    runner: Option<&dyn ScenarioRunner>,
) -> Result<(Identification, FieldReport), IdentifyError> {
    let t0 = Instant::now();
    let say = |m: &str| {
        if let Some(p) = &opts.progress {
            p(m);
        }
    };
    let refined = mesh::fit_rail(set, settings, runner.is_some(), &say);
    let set = refined.as_ref().unwrap_or(set);

    // 1. The passes: masks, noise from the data, flagged sensors, start values, overlap.
    let prep = prepare_passes(set, settings, runner, &say)?;
    let passes = &prep.passes;
    let rows = Rows::new(passes, prep.n_rows);

    // 2. The parameters (a black box scales a fastener's stiffness only), their start, the
    // model on the file's mesh and on the finer one of the mesh check.
    let cands = with_guards(set, &say);
    let n_test = set.candidates.len();
    // a black box's parameters do not include the rail's bending stiffness
    let switches = NuisanceSwitches {
        rail_bending: settings.switches.rail_bending && runner.is_none(),
        ..settings.switches
    };
    let mut lay = Layout::new(&cands, n_test, passes, &switches, settings.on_board_clock);
    lay.support_damping = settings.support_damping && runner.is_none();
    if let Some(sd) = settings.profile_sd_m {
        if runner.is_none() {
            lay.add_profile_correction(passes, sd, settings.profile_basis);
            let n: usize = lay.profile.iter().flatten().map(|c| c.hats.len()).sum();
            let what = match settings.profile_basis {
                ProfileBasis::Linear => format!("linear hats every {PROFILE_HAT_SPACING_M} m"),
                ProfileBasis::Cubic => format!(
                    "cubic B-splines every {PROFILE_BSPLINE_SPACING_M} m (no on-board discrepancy term for these passes)"
                ),
            };
            say(&format!(
                "the given rail profile corrected on {n} {what}, its sd at the knots {:.3} mm",
                sd * 1e3
            ));
        } else {
            say("search.profile_sd_m: a black box's profile is not corrected (in-process model only)");
        }
    }
    if settings.discrepancy {
        lay.add_discrepancy(passes, &prep.speed0, &prep.clock0);
    }
    let lay = lay;
    let profile_fitted: Vec<bool> = lay.profile.iter().map(Option::is_some).collect();
    let mut theta = lay.start(&prep.speed0, &prep.clock0);
    let theta0 = theta.clone();
    let model = FieldModel::of_settings(
        &cands,
        runner,
        &prep,
        &lay,
        rows.sensor_of_row.clone(),
        settings,
        opts.jacobian_chunks,
    );
    let fine = model.refined(settings.mesh_refine.max(2));

    // 3. Rounds of fit, weights, covariance, test, spread and mesh error until the failures
    // and the spread settle.
    let mut wts = Weights::new(passes, prep.n_rows);
    let normal = std_normal();
    let z_crit = z_threshold(&normal, settings.false_alarm_rate, n_test);
    let frozen = Frozen::new(None);
    let (mut tau_h, mut failed) = (TAU0, vec![false; lay.nc]);
    let (mut rounds, mut iterations) = (0, 0);
    let (mut z, mut p_fail) = (vec![0.0; lay.nc], vec![0.0; lay.nc]);
    // the mesh-error estimate subtracted from the data (deferred correction)
    let mut mesh_dy: DVector<f64> = DVector::zeros(prep.n_rows);
    // its relative change in each round
    let mut mesh_changes = Vec::new();
    // the discrepancy terms found within their noise, dropped from the rounds after
    let mut selection = discrepancy::Selection::new(&lay.discrepancy);
    let (pred, jac, mut cov, target) = loop {
        rounds += 1;
        let dropped: Vec<bool> = (0..lay.discrepancy.len())
            .map(|g| selection.is_dropped(g))
            .collect();
        let priors = lay.priors(&failed, tau_h, &dropped);
        let target = &rows.measured - &mesh_dy;
        let n_failed = failed.iter().filter(|f| **f).count();
        say(&format!(
            "round {rounds}: fit of {} parameters ({} fasteners, healthy spread {tau_h:.3}, {n_failed} taken as failed)",
            lay.n, lay.nc
        ));
        let w = wts.fit(&rows);
        let max_iters = opts.max_iterations.min(12);
        let (round_iters, at_optimum);
        (theta, round_iters, at_optimum) = fit(
            &model, &lay, &target, &w, &priors, &theta, &frozen, max_iters, rounds,
        )?;
        iterations += round_iters;
        // the Jacobian at the optimum (support columns from within REUSE_SUPPORT of it: the
        // covariance and the test need them only to first order), as the fit's last step
        // left it when it ended there
        let (pred, jac) = match at_optimum {
            Some(pj) => pj,
            None => model.jacobian_reusing(&theta, &frozen)?,
        };
        wts.update(passes, &rows, &(&pred - &target), settings.huber);
        let cov = covariance(&jac, &wts.covariance(&rows, &profile_fitted), &priors)?;
        let (zt, pt) = (&mut z[..n_test], &mut p_fail[..n_test]);
        test_all(&normal, &theta, &cov, tau_h, &failed, zt, pt);
        let new_failed: Vec<bool> = (0..lay.nc).map(|k| k < n_test && z[k] > z_crit).collect();
        let new_tau = next_spread(&theta, &cov, tau_h, &failed, &new_failed, n_test);
        let n_new = new_failed.iter().filter(|f| **f).count();
        say_round(
            &say,
            &model,
            &theta,
            rounds,
            round_iters,
            z_crit,
            n_new,
            new_tau,
        );
        let mut settled = new_failed == failed && (new_tau - tau_h).abs() <= 0.03 * tau_h;
        if settings.mesh_check {
            let change = mesh::update_estimate(&fine, &theta, &pred, &mut mesh_dy)?;
            say(&format!(
                "round {rounds}: mesh-error estimate (mesh twice as fine) changed by {:.1} %",
                100.0 * change
            ));
            mesh_changes.push(change);
            settled = settled && change < adequacy::MESH_TOLERANCE;
        }
        if settled || rounds >= settings.max_rounds {
            break (pred, jac, cov, target);
        }
        let fits = discrepancy::fits(&lay.discrepancy, &theta, &cov, &|g| {
            model.discrepancy_values(&theta, g)
        });
        for d in selection.drop_insignificant(&lay.discrepancy, &fits, &mut theta) {
            say(&format!(
                "round {rounds}: pass {}, {}: the discrepancy term is within its noise ({:.1} x, limit {}): dropped from the next rounds",
                d.experiment + 1,
                d.quantity,
                d.significance,
                discrepancy::SIGNIFICANT
            ));
        }
        failed = new_failed;
        tau_h = new_tau;
    };

    // 4. The mesh error left after the last round (which fitted the data less `dy_used`),
    // and the test again.
    let mut mesh_shift = None;
    if settings.mesh_check {
        let (dy_used, w) = (&rows.measured - &target, wts.fit(&rows));
        let (th, cv) = (&mut theta, &mut cov);
        mesh_shift = mesh::correct(
            &lay, &jac, &w, &mesh_dy, &dy_used, &pred, tau_h, &failed, n_test, th, cv,
        );
        if mesh_shift.is_some() {
            let (zt, pt) = (&mut z[..n_test], &mut p_fail[..n_test]);
            test_all(&normal, &theta, &cov, tau_h, &failed, zt, pt);
        }
    }

    // 5. The report.
    Ok(report::assemble(Outcome {
        set,
        passes,
        rows: &rows,
        wts: &wts,
        est: report::Estimates {
            lay: &lay,
            theta: &theta,
            cov: &cov,
            z: &z,
            p_fail: &p_fail,
            z_crit,
            tau: tau_h,
            failed: &failed,
        },
        pred: &pred,
        target: &target,
        checks: adequacy::Inputs {
            lay: &lay,
            theta0: &theta0,
            theta: &theta,
            tau_h,
            tau0: TAU0,
            failed: &failed,
            mesh_changes: &mesh_changes,
            n_passes: passes.len(),
            discrepancy: selection.report(discrepancy::fits(
                &lay.discrepancy,
                &theta,
                &cov,
                &|g| model.discrepancy_values(&theta, g),
            )),
        },
        settings,
        tau_h,
        rounds,
        iterations,
        flagged: prep.flagged.clone(),
        warnings: prep.warnings.clone(),
        mesh_shift,
        runs: (model.runs(), model.columns()),
        t0,
    }))
}

/// The progress of a round: its iterations, the runs so far, the failures (`fails` at `z >
/// z_crit`) and the spread, and each pass's physical nuisances.
#[allow(clippy::too_many_arguments)]
fn say_round(
    say: &dyn Fn(&str),
    model: &FieldModel,
    theta: &DVector<f64>,
    rounds: u32,
    round_iters: u64,
    z_crit: f64,
    fails: usize,
    new_tau: f64,
) {
    say(&format!(
        "round {rounds}: {round_iters} iterations, {} runs and {} sensitivity columns so far; {fails} failures at z > {z_crit:.2}, healthy spread {new_tau:.4}",
        model.runs(),
        model.columns(),
    ));
    for (p, pd) in model.passes.iter().enumerate() {
        let ph = model.lay.physics(theta, p);
        let mut more = String::new();
        if model.lay.bending.is_some() {
            more += &format!(", rail bending x {:.3}", ph.bending_factor);
        }
        if model.lay.wheelset_mass[p].is_some() {
            more += &format!(
                ", wheelset {:.0} kg",
                pd.scenario.vehicle.wheelset_mass_kg * ph.wheelset_mass_factor
            );
        }
        if model.lay.hertz[p].is_some() {
            more += &format!(", Hertz constant x {:.3}", ph.hertz_factor);
        }
        if model.lay.profile_shift[p].is_some() {
            more += &format!(", profile shift {:+.4} m", ph.profile_shift_m);
        }
        if let Some((_, c)) = model.lay.profile_of(theta, p) {
            let rms = (c.iter().map(|v| v * v).sum::<f64>() / c.len().max(1) as f64).sqrt();
            more += &format!(", profile corrected by {:.4} mm RMS", rms * 1e3);
        }
        say(&format!(
            "round {rounds}, pass {pass_no}: speed {:.3} km/h, clock offset {:.5} s, car body {:.0} kg, fastener stiffness x {:.3}, damping x {:.3}{more}",
            pd.scenario.run.speed_kmh * ph.speed_factor,
            model.clock(theta, p),
            pd.scenario.vehicle.carbody_mass_kg * ph.mass_factor,
            ph.stiffness_factor,
            ph.damping_factor, pass_no = p + 1
        ));
    }
}
