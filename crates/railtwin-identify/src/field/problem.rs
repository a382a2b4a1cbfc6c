//! The least-squares problem of one round ([`FieldProblem`]): the weighted data rows and
//! the prior rows, for argmin's projected Levenberg-Marquardt ([`fit`]); the Jacobian
//! with its support columns reused while the support parameters near them stay put
//! ([`FieldModel::jacobian_reusing`]); the covariance of the estimates ([`covariance`]).

use std::cell::RefCell;

use argmin::core::{Error, Executor, Jacobian, Operator, State};
use nalgebra::{DMatrix, DVector};

use crate::error::IdentifyError;
use crate::experiment::Candidate;
use crate::solver::{best_param, ProjectedLevenbergMarquardt};

use super::layout::{Layout, Priors};
use super::model::FieldModel;

/// Largest change of a support parameter (and of the global factors) over which a
/// Jacobian's support columns are reused. Above the healthy scatter (a CoV of 0.1 moves a
/// healthy support by 0.1 from the nominal start), so that the columns of the first
/// iteration serve until a failure moves its neighbourhood: the columns steer the solver,
/// which checks every step's cost, and give the covariance to first order (on the 1 km
/// line benchmark the estimates moved by at most 0.001 and their standard deviations by at
/// most 0.001 against 0.05, with a quarter fewer columns).
const REUSE_SUPPORT: f64 = 0.15;

/// Largest change of the global damping factor over which the support columns are reused:
/// the fasteners' damping forces are small beside their spring forces at the frequencies
/// of a pass (`c omega / k` = 0.04 at 60 rad/s, 0.14 at the sleeper-passing 36 Hz on the
/// paper's track), so a 30 % change of the damping moves the columns by 1-4 % (the solver
/// checks every step's cost; the columns only steer).
const REUSE_DAMPING: f64 = 0.3;

/// How far (in fastener spacings) a support parameter's move makes the sensitivity columns
/// of its neighbours stale.
const REFRESH_REACH: f64 = 2.0;

/// One evaluation: (theta, prediction, Jacobian if computed).
type Evaluation = (DVector<f64>, DVector<f64>, Option<DMatrix<f64>>);

/// A Jacobian with support columns to reuse, and the parameters they were computed at.
pub(super) type Frozen = RefCell<Option<(DVector<f64>, DMatrix<f64>)>>;

/// The weighted least-squares problem of one fit: data rows and prior rows.
struct FieldProblem<'a, 'b> {
    model: &'b FieldModel<'a>,
    measured: &'b DVector<f64>,
    weights: &'b DVector<f64>,
    priors: &'b Priors,
    /// Last evaluation: (theta, prediction, Jacobian).
    cache: RefCell<Option<Evaluation>>,
    /// The last Jacobian with fresh support columns, and where: its support columns are
    /// reused (rescaled by the gains) while the support parameters stay within
    /// [`REUSE_SUPPORT`] of it (a Gauss-Newton step with them frozen still decreases the
    /// cost, which the solver checks).
    frozen: RefCell<Option<(DVector<f64>, DMatrix<f64>)>>,
}

impl FieldProblem<'_, '_> {
    /// The residual rows: the weighted data rows `(pred - measured) w`, then the prior
    /// rows `(theta_i - mean) / sd`.
    fn residual(&self, theta: &DVector<f64>, pred: &DVector<f64>) -> DVector<f64> {
        let nd = pred.len();
        let mut r = DVector::zeros(nd + self.priors.len());
        for i in 0..nd {
            r[i] = (pred[i] - self.measured[i]) * self.weights[i];
        }
        for (k, &(i, mu, sd)) in self.priors.iter().enumerate() {
            r[nd + k] = (theta[i] - mu) / sd;
        }
        r
    }
}

impl Operator for FieldProblem<'_, '_> {
    type Param = DVector<f64>;
    type Output = DVector<f64>;

    fn apply(&self, theta: &DVector<f64>) -> Result<DVector<f64>, Error> {
        if let Some((t, p, _)) = self.cache.borrow().as_ref() {
            if t == theta {
                return Ok(self.residual(theta, p));
            }
        }
        let (p, _) = self.model.eval(theta, false, &[]).map_err(Error::new)?;
        let r = self.residual(theta, &p);
        *self.cache.borrow_mut() = Some((theta.clone(), p, None));
        Ok(r)
    }
}

impl Jacobian for FieldProblem<'_, '_> {
    type Param = DVector<f64>;
    type Jacobian = DMatrix<f64>;

    fn jacobian(&self, theta: &DVector<f64>) -> Result<DMatrix<f64>, Error> {
        let (p, j) = self
            .model
            .jacobian_reusing(theta, &self.frozen)
            .map_err(Error::new)?;
        let nd = p.len();
        let mut out = DMatrix::zeros(nd + self.priors.len(), j.ncols());
        for c in 0..j.ncols() {
            for i in 0..nd {
                out[(i, c)] = j[(i, c)] * self.weights[i];
            }
        }
        for (k, &(i, _, sd)) in self.priors.iter().enumerate() {
            out[(nd + k, i)] = 1.0 / sd;
        }
        *self.cache.borrow_mut() = Some((theta.clone(), p, Some(j)));
        Ok(out)
    }
}

/// The support columns (`sup`: the `nc` fasteners', then the global factors', `damping`
/// among them) to compute afresh at `theta`, the others reused from a Jacobian computed at
/// `t0` (`None`: every one). A fastener's column is refreshed when a support parameter
/// within [`REFRESH_REACH`] fastener spacings (`spacing_m`, m) of its fastener (itself
/// included) has moved by more than [`REUSE_SUPPORT`] (a fastener's sensitivity depends on
/// its own support and its neighbours', hardly on far ones); the global columns whenever
/// any is; every column when a global factor has moved (by more than [`REUSE_DAMPING`] for
/// the damping) or more than a quarter of the fasteners have. `sup` holds the `nc`
/// fasteners, then the `n_global` global factors, then the hats of a profile correction:
/// these are refreshed only with every column (the response to the profile hardly depends
/// on the other parameters, and they are the most numerous).
#[allow(clippy::too_many_arguments)]
pub(super) fn fresh_support(
    sup: &[usize],
    nc: usize,
    n_global: usize,
    damping: Option<usize>,
    cands: &[Candidate],
    spacing_m: f64,
    t0: Option<&DVector<f64>>,
    theta: &DVector<f64>,
) -> Vec<usize> {
    match t0 {
        None => sup.to_vec(),
        Some(t0) => {
            let moved: Vec<usize> = (0..nc)
                .filter(|&i| (t0[i] - theta[i]).abs() > REUSE_SUPPORT)
                .collect();
            let globals_moved = sup[nc..nc + n_global].iter().any(|&i| {
                let reuse = if Some(i) == damping {
                    REUSE_DAMPING
                } else {
                    REUSE_SUPPORT
                };
                (t0[i] - theta[i]).abs() > reuse
            });
            if globals_moved || moved.len() * 4 > nc {
                sup.to_vec()
            } else if moved.is_empty() {
                Vec::new()
            } else {
                let reach = REFRESH_REACH * spacing_m * (1.0 + 1e-9);
                let mut f: Vec<usize> = (0..nc)
                    .filter(|&k| {
                        moved
                            .iter()
                            .any(|&i| (cands[i].x_m - cands[k].x_m).abs() <= reach)
                    })
                    .collect();
                f.extend(&sup[nc..nc + n_global]);
                f
            }
        }
    }
}

impl FieldModel<'_> {
    /// The Jacobian at `theta`, its support columns reused from `frozen` where close.
    ///
    /// `frozen` holds a Jacobian and, per parameter, the value at which the columns near it
    /// were last computed; [`fresh_support`] tells which to refresh. The reused columns are
    /// rescaled by the change of the gains.
    pub(super) fn jacobian_reusing(
        &self,
        theta: &DVector<f64>,
        frozen: &Frozen,
    ) -> Result<(DVector<f64>, DMatrix<f64>), IdentifyError> {
        let sup = self.support_indices();
        let n_global =
            usize::from(self.lay.stiffness.is_some()) + usize::from(self.lay.damping.is_some());
        let fresh = fresh_support(
            &sup,
            self.lay.nc,
            n_global,
            self.lay.damping,
            self.cands,
            self.spacing_m(),
            frozen.borrow().as_ref().map(|(t0, _)| t0),
            theta,
        );
        let (p, j) = self.eval(theta, true, &fresh)?;
        let mut j = j.expect("asked");
        let mut fr = frozen.borrow_mut();
        if let Some((t0, j0)) = fr.as_mut() {
            let g_now: Vec<Vec<f64>> = self
                .passes
                .iter()
                .enumerate()
                .map(|(p, pd)| self.lay.gains_of(theta, p, pd.sensors.len()))
                .collect();
            let g_then: Vec<Vec<f64>> = self
                .passes
                .iter()
                .enumerate()
                .map(|(p, pd)| self.lay.gains_of(t0, p, pd.sensors.len()))
                .collect();
            let stale: Vec<usize> = sup.iter().copied().filter(|i| !fresh.contains(i)).collect();
            for row in 0..self.n_rows {
                let (p, s) = self.row_sensor[row];
                let ratio = g_now[p][s] / g_then[p][s];
                for &c in &stale {
                    j[(row, c)] = j0[(row, c)] * ratio;
                }
            }
        }
        // the new reference: the fresh columns' parameters (and every other parameter, the
        // gains of the rescaling among them) at `theta`; the reused ones keep theirs
        let mut t_ref = theta.clone();
        if let Some((t0, _)) = fr.as_ref() {
            for &i in &sup {
                if !fresh.contains(&i) {
                    t_ref[i] = t0[i];
                }
            }
        }
        // (nothing recomputed: the old reference and columns stay)
        if !fresh.is_empty() {
            *fr = Some((t_ref, j.clone()));
        }
        Ok((p, j))
    }
}

/// One round's fit: the data `target` (rows of `model`) with the weights `w` and the
/// `priors`, from `theta0` within the layout's bounds, at most `max_iters` iterations of
/// projected Levenberg-Marquardt (cost tolerance 1e-5). The support columns are reused
/// from and left in `frozen`. Returns the best parameters, the iterations, and the
/// prediction and Jacobian at them when the last evaluation of the fit was there (the
/// solver's last accepted step computes them: what [`FieldModel::jacobian_reusing`] would
/// give at them again, bit for bit, with `frozen` as left); an error if a parameter came out
/// non-finite (named, with the `round`).
#[allow(clippy::too_many_arguments)]
pub(super) fn fit(
    model: &FieldModel,
    lay: &Layout,
    target: &DVector<f64>,
    w: &DVector<f64>,
    priors: &Priors,
    theta0: &DVector<f64>,
    frozen: &Frozen,
    max_iters: u64,
    round: u32,
) -> Result<Fitted, IdentifyError> {
    let problem = FieldProblem {
        model,
        measured: target,
        weights: w,
        priors,
        cache: RefCell::new(None),
        frozen: RefCell::new(frozen.borrow_mut().take()),
    };
    let mut solver = ProjectedLevenbergMarquardt::with_bounds(lay.bounds.clone());
    solver.cost_tolerance = 1e-5;
    let res = Executor::new(problem, solver)
        .configure(|s| s.param(theta0.clone()).max_iters(max_iters))
        .run()
        .map_err(|e| match e.downcast::<IdentifyError>() {
            Ok(ie) => ie,
            Err(e) => IdentifyError::Solver(e.to_string()),
        })?;
    let iters = res.state().get_iter();
    let theta =
        best_param(res.state()).ok_or_else(|| IdentifyError::Solver("no parameters".into()))?;
    if let Some(i) = theta.iter().position(|v| !v.is_finite()) {
        return Err(IdentifyError::Solver(format!(
            "round {round}: the fit gave a non-finite {} (check the data for constant or extreme columns)",
            lay.names[i]
        )));
    }
    let problem = res.problem.problem.expect("problem returned");
    *frozen.borrow_mut() = problem.frozen.borrow_mut().take();
    let at_theta = match problem.cache.borrow_mut().take() {
        Some((t, p, Some(j))) if t == theta => Some((p, j)),
        _ => None,
    };
    Ok((theta, iters, at_theta))
}

/// What [`fit`] gives: the parameters, the iterations, and the prediction and Jacobian at
/// the parameters if the fit's last evaluation was there.
pub(super) type Fitted = (DVector<f64>, u64, Option<(DVector<f64>, DMatrix<f64>)>);

/// The covariance of the estimates: the inverse of the information `J^T W^2 J` (`w`: the
/// covariance weights per row) plus the priors' `1 / sd^2` (Cholesky, else the
/// pseudo-inverse).
pub(super) fn covariance(
    jac: &DMatrix<f64>,
    w: &DVector<f64>,
    priors: &Priors,
) -> Result<DMatrix<f64>, IdentifyError> {
    let mut jw = jac.clone();
    for mut c in jw.column_iter_mut() {
        c.component_mul_assign(w);
    }
    let mut info = crate::solver::gram(&jw);
    for &(i, _, sd) in priors {
        info[(i, i)] += 1.0 / (sd * sd);
    }
    info.clone()
        .cholesky()
        .map(|c| c.inverse())
        .or_else(|| info.clone().pseudo_inverse(1e-12).ok())
        .ok_or_else(|| IdentifyError::Solver("singular information matrix".into()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forward::Truncation;
    use crate::nuisance::NuisanceSwitches;

    fn cands(n: usize) -> Vec<Candidate> {
        (0..n)
            .map(|k| Candidate {
                index: k,
                x_m: 40.0 + 0.625 * k as f64,
            })
            .collect()
    }

    /// Nothing moved: nothing recomputed; one support moved: its neighbours within two
    /// spacings and the globals (not the profile's hats); the damping moved within its wider
    /// tolerance: nothing; a global or more than a quarter of the supports moved, or no
    /// reference: everything, the hats too.
    #[test]
    fn support_columns_refreshed_near_what_moved() {
        let (nc, cs) = (8, cands(8));
        // 8 fasteners, stiffness and damping, two hats of a profile correction
        let sup: Vec<usize> = (0..12).collect();
        let t0 = DVector::from_fn(12, |i, _| if (nc..10).contains(&i) { 1.0 } else { 0.0 });
        let fresh = |theta: &DVector<f64>| {
            fresh_support(&sup, nc, 2, Some(9), &cs, 0.625, Some(&t0), theta)
        };
        assert!(fresh(&t0).is_empty());
        // a healthy fastener's scatter (0.1) is within the reuse tolerance
        let mut t = t0.clone();
        t[3] = 0.1;
        assert!(fresh(&t).is_empty());
        t[3] = 0.2;
        assert_eq!(fresh(&t), [1, 2, 3, 4, 5, 8, 9]);
        let mut t = t0.clone();
        t[9] = 1.2;
        assert!(fresh(&t).is_empty());
        t[9] = 1.4;
        assert_eq!(fresh(&t), sup);
        let mut t = t0.clone();
        t[0] = 0.2;
        t[4] = 0.2;
        t[7] = 0.2;
        assert_eq!(fresh(&t), sup);
        assert_eq!(
            fresh_support(&sup, nc, 2, Some(9), &cs, 0.625, None, &t0),
            sup
        );
        // a hat moved alone: nothing
        let mut t = t0.clone();
        t[10] = 1e-4;
        assert!(fresh(&t).is_empty());
    }

    /// The residual: the weighted data rows, then a row `(theta_i - mean) / sd` per prior.
    #[test]
    fn residual_has_data_rows_then_prior_rows() {
        let cs = cands(2);
        let lay = Layout::new(&cs, 2, &[], &NuisanceSwitches::all(false), false);
        let trunc = Truncation {
            reach_m: None,
            row_margin_m: None,
        };
        let model = FieldModel::new(&cs, None, &[], &lay, vec![], vec![], trunc, None, 0);
        let measured = DVector::from_row_slice(&[1.0, 2.0, 3.0]);
        let weights = DVector::from_row_slice(&[2.0, 0.0, 0.5]);
        let priors: Priors = vec![(0, 0.0, 0.1), (1, 1.0, 0.5)];
        let problem = FieldProblem {
            model: &model,
            measured: &measured,
            weights: &weights,
            priors: &priors,
            cache: RefCell::new(None),
            frozen: RefCell::new(None),
        };
        let theta = DVector::from_row_slice(&[0.05, 0.5]);
        let pred = DVector::from_row_slice(&[1.5, 7.0, 2.0]);
        let r = problem.residual(&theta, &pred);
        assert_eq!(r.as_slice(), [1.0, 0.0, -0.5, 0.05 / 0.1, -0.5 / 0.5]);
    }

    /// The covariance is the inverse of `J^T W^2 J` plus the priors' precisions.
    #[test]
    fn covariance_inverts_the_information() {
        let jac = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 2.0, 1.0, 1.0]);
        let w = DVector::from_row_slice(&[1.0, 1.0, 2.0]);
        let cov = covariance(&jac, &w, &vec![(0, 0.0, 2.0)]).unwrap();
        // J^T W^2 J = [[1 + 4, 4], [4, 4 + 4]], plus 1/4 on (0, 0)
        let info = DMatrix::from_row_slice(2, 2, &[5.25, 4.0, 4.0, 8.0]);
        assert!((cov * info - DMatrix::identity(2, 2)).amax() < 1e-12);
    }
}
