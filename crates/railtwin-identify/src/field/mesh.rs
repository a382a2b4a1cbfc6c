//! The rail mesh's error. On-board signals are read between the rail's nodes, where a
//! mesh of one element per fastener spacing is least exact: the fit's rail is refined for
//! them ([`on_board_mesh`]). And the model-form error of the mesh is corrected (deferred
//! correction): after each round the same parameters on a mesh twice as fine give the
//! difference `dy` of the predictions ([`mesh_error`]), and the next round fits the data
//! less `dy`; the part of `dy` that changed after the last round is taken out by one
//! Gauss-Newton step, its square added to the variances ([`correct`]).

use nalgebra::{DMatrix, DVector};

use crate::error::IdentifyError;
use crate::experiment::ExperimentSet;
use crate::settings::FieldSettings;

use super::layout::{cov_prior_sd, Layout};
use super::model::FieldModel;

/// `set` with the fit's rail refined to `on_board_elements_per_spacing` if it fits on-board
/// signals with the in-process model on a coarser rail, `None` otherwise.
pub(super) fn on_board_mesh(
    set: &ExperimentSet,
    settings: &FieldSettings,
    black_box: bool,
) -> Option<ExperimentSet> {
    let n = settings.on_board_elements_per_spacing;
    let coarse = set.experiments.iter().any(|e| {
        e.scenario.track.elements_per_spacing < n
            && e.sensors.iter().any(|s| !s.quantity.is_wayside())
    });
    if black_box || !coarse {
        return None;
    }
    let mut out = set.clone();
    for e in &mut out.experiments {
        e.scenario.track.elements_per_spacing = e.scenario.track.elements_per_spacing.max(n);
    }
    Some(out)
}

/// The mesh error of the prediction `pred` at `theta`: the prediction of the model on the
/// finer mesh (`fine`) less `pred`, per row.
pub(super) fn mesh_error(
    fine: &FieldModel,
    theta: &DVector<f64>,
    pred: &DVector<f64>,
) -> Result<DVector<f64>, IdentifyError> {
    let (pred_r, _) = fine.eval(theta, false, &[])?;
    Ok(pred_r - pred)
}

/// [`on_board_mesh`], said.
pub(super) fn fit_rail(
    set: &ExperimentSet,
    settings: &FieldSettings,
    black_box: bool,
    say: &dyn Fn(&str),
) -> Option<ExperimentSet> {
    let refined = on_board_mesh(set, settings, black_box);
    if refined.is_some() {
        say(&format!(
            "on-board signals: the fit's rail has {} elements per fastener spacing (the file's {}; on-board signals are read between the nodes)",
            settings.on_board_elements_per_spacing,
            set.experiments[0].scenario.track.elements_per_spacing
        ));
    }
    refined
}

/// Replaces the mesh-error estimate `mesh_dy` by that at `theta` ([`mesh_error`]); returns
/// how much it changed, relative to its largest value.
pub(super) fn update_estimate(
    fine: &FieldModel,
    theta: &DVector<f64>,
    pred: &DVector<f64>,
    mesh_dy: &mut DVector<f64>,
) -> Result<f64, IdentifyError> {
    let dy = mesh_error(fine, theta, pred)?;
    let change = (&dy - &*mesh_dy).amax() / dy.amax().max(f64::MIN_POSITIVE);
    *mesh_dy = dy;
    Ok(change)
}

/// The last correction: the last round fitted the data less `dy_used`, the mesh error at
/// its optimum is `dy_now`; one Gauss-Newton step `delta = H^-1 J^T W^2 (dy_now -
/// dy_used)` (`H = J^T W^2 J` with the last round's priors, [`cov_prior_sd`]) moves
/// `theta` (within the bounds) and adds `delta^2` to the variances of `cov`. Returns the
/// largest step of the first `n_test` support parameters, `None` if `H` is singular.
#[allow(clippy::too_many_arguments)]
pub(super) fn correct(
    lay: &Layout,
    jac: &DMatrix<f64>,
    w: &DVector<f64>,
    dy_now: &DVector<f64>,
    dy_used: &DVector<f64>,
    pred: &DVector<f64>,
    tau_h: f64,
    failed: &[bool],
    n_test: usize,
    theta: &mut DVector<f64>,
    cov: &mut DMatrix<f64>,
) -> Option<f64> {
    let pred_r = pred + dy_now - dy_used;
    let mut jw = jac.clone();
    for mut c in jw.column_iter_mut() {
        c.component_mul_assign(w);
    }
    let mut h = crate::solver::gram(&jw);
    for i in 0..lay.n {
        h[(i, i)] += 1.0 / (cov_prior_sd(lay, i, tau_h, failed)).powi(2);
    }
    let dr = (&pred_r - pred).component_mul(w);
    let rhs = jw.tr_mul(&dr);
    let ch = h.cholesky()?;
    let delta = ch.solve(&rhs);
    for i in 0..lay.n {
        let (lo, hi) = lay.bounds[i];
        theta[i] = (theta[i] - delta[i]).clamp(lo, hi);
        cov[(i, i)] += delta[i] * delta[i];
    }
    Some((0..n_test).map(|k| delta[k].abs()).fold(0.0, f64::max))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::{Candidate, Place, Quantity, Sensor};
    use crate::field::passes::testing::{rail_sensor, record, set};
    use crate::nuisance::NuisanceSwitches;

    fn set_of(sensors: Vec<Sensor>, elements_per_spacing: u32) -> ExperimentSet {
        let n = sensors.len();
        let mut e = record(sensors, vec![0.0, 1e-3], vec![vec![0.0; 2]; n]);
        e.scenario.track.elements_per_spacing = elements_per_spacing;
        let c = Candidate {
            index: 0,
            x_m: 40.0,
        };
        set(vec![e], vec![c])
    }

    /// On-board signals on a coarser rail than asked refine it (in-process model only);
    /// wayside signals, a fine enough rail or a black box keep the file's.
    #[test]
    fn on_board_signals_refine_the_fit_rail() {
        let st = FieldSettings::default();
        let on_board = Sensor {
            column: "f1".into(),
            quantity: Quantity::ContactForce,
            place: Place::Wheelset(0),
            noise_sigma: None,
            offset_sd: None,
        };
        let set = set_of(vec![rail_sensor(40.0), on_board.clone()], 1);
        let refined = on_board_mesh(&set, &st, false).expect("refined");
        assert_eq!(
            refined.experiments[0].scenario.track.elements_per_spacing,
            2
        );
        assert!(on_board_mesh(&set, &st, true).is_none());
        assert!(on_board_mesh(&set_of(vec![rail_sensor(40.0)], 1), &st, false).is_none());
        assert!(on_board_mesh(&set_of(vec![on_board], 2), &st, false).is_none());
    }

    /// On a linear model with no priors (both supports taken as failed) the correction
    /// step is the change of the mesh error itself: `theta` moves by it, the variances grow
    /// by its square, the largest step is reported.
    #[test]
    fn correction_step_of_a_linear_model() {
        let cs: Vec<Candidate> = (0..2)
            .map(|k| Candidate {
                index: k,
                x_m: 40.0 + 0.625 * k as f64,
            })
            .collect();
        let lay = Layout::new(&cs, 2, &[], &NuisanceSwitches::all(false), false);
        let jac = DMatrix::identity(2, 2);
        let w = DVector::from_element(2, 1.0);
        let dy_now = DVector::from_row_slice(&[0.3, -0.1]);
        let dy_used = DVector::from_row_slice(&[0.2, 0.1]);
        let pred = DVector::from_row_slice(&[5.0, 6.0]);
        let mut theta = DVector::from_row_slice(&[0.5, 0.0]);
        let mut cov = DMatrix::from_diagonal_element(2, 2, 0.01);
        let worst = correct(
            &lay,
            &jac,
            &w,
            &dy_now,
            &dy_used,
            &pred,
            0.1,
            &[true, true],
            2,
            &mut theta,
            &mut cov,
        );
        assert!((worst.unwrap() - 0.2).abs() < 1e-12);
        assert!(
            (theta[0] - 0.4).abs() < 1e-12 && (theta[1] - 0.2).abs() < 1e-12,
            "{theta}"
        );
        assert!((cov[(0, 0)] - 0.02).abs() < 1e-12 && (cov[(1, 1)] - 0.05).abs() < 1e-12);
    }
}
