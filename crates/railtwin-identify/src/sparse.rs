//! The sparse and full methods ([`crate::Method::Sparse`], [`crate::Method::Full`]): gamma
//! of every candidate fastener from clean measurements, with its standard deviation, the
//! detections, and statistics.
//!
//! Few fasteners fail, so the default method ([`crate::Method::Sparse`]) locates, then fits:
//! 1. At the current estimate (all healthy at first), one run with the sensitivities of
//!    every candidate gives the weighted Jacobian `J` and residual `r`.
//! 2. Each fastener `k` not yet in the active set `A` is scored by the decrease of the
//!    chi-square that freeing it would bring in the linearised model, with the active ones
//!    refitted: `s_k = (J_k'^T r)^2 / (J_k'^T J_k')`, `J_k'` = `J_k` minus its projection on
//!    `J_A` (one-sided: only when its step would raise gamma, as gamma >= 0). Under the null
//!    hypothesis that `k` is healthy, `s_k` is chi-square with one degree of freedom.
//! 3. If the best score exceeds the threshold (25, "5 sigma"), that fastener joins `A`, `A` is
//!    fitted by projected Levenberg-Marquardt (cheap: its few sensitivities only), fasteners
//!    of `A` driven back to 0 leave it, and the loop returns to 1. Otherwise it stops.
//!    When none is significant, active fasteners whose gamma is not significant (Wald
//!    statistic `gamma^2 / var < 25`) leave for good, the weakest first, one at a time with a
//!    refit of the others, and the loop goes on (this undoes picks made on the way, e.g. between two close failures).
//!    Other significant local maxima of the score at least 8 fasteners (5 m) away from every
//!    fastener taken join in the same round (failures far apart need one round together).
//!
//! [`crate::Method::Full`] fits every candidate at once from gamma = 0 instead (kept to
//! measure what the sparse method gains).
//!
//! Noise: a sensor's `noise_sigma` from the file is used as given; otherwise it is estimated
//! from the sensor's residual at the current estimate, `sigma^2 = RSS / (N - p N / N_total)`,
//! at every round (at first the residual still holds the failures' signal, which makes the
//! score test conservative). The standard deviation of gamma comes from the Gauss-Newton
//! covariance at the optimum, `(J^T J)^{-1}` with the weighted Jacobian: for the active
//! fasteners the block of `A`; for the others the variance they would have if freed next to
//! `A`, `1 / (J_k'^T J_k')`.

use std::time::Instant;

use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{Error, Executor, State, KV};
use nalgebra::{DMatrix, DVector};

use crate::error::IdentifyError;
use crate::experiment::ExperimentSet;
use crate::forward::ForwardModel;
use crate::options::{Options, Progress};
use crate::result::{Detection, FastenerEstimate, Identification, IdentifyResult, SensorFit};
use crate::solver::{best_param, FitState, LeastSquares, ProjectedLevenbergMarquardt};

/// Least distance, in fasteners, between two fasteners added in one locate round.
const SEPARATION: usize = 8;

/// Reports each iteration of a fit (labelled) to the progress callback.
struct ProgressObserver(Progress, String);

impl Observe<FitState> for ProgressObserver {
    fn observe_iter(&mut self, state: &FitState, _kv: &KV) -> Result<(), Error> {
        (self.0)(&format!(
            "{}: iteration {}, chi-square {:.6e}",
            self.1,
            state.get_iter(),
            2.0 * state.get_cost()
        ));
        Ok(())
    }
}

/// One sensor's rows in the measurement vector.
struct Block {
    offset: usize,
    len: usize,
    given_sigma: Option<f64>,
}

/// The sensor blocks of the measurement vector, pass by pass.
fn blocks(set: &ExperimentSet) -> Vec<Block> {
    let mut out = Vec::new();
    let mut offset = 0;
    for e in &set.experiments {
        for s in &e.sensors {
            out.push(Block {
                offset,
                len: e.times_s.len(),
                given_sigma: s.noise_sigma,
            });
            offset += e.times_s.len();
        }
    }
    out
}

/// Per-value weights `1 / sigma`, sigma per sensor from the file or from `resid` (physical
/// residuals) with `p` parameters spent.
fn noise(blocks: &[Block], resid: &DVector<f64>, p: usize) -> (Vec<f64>, DVector<f64>) {
    let total: usize = blocks.iter().map(|b| b.len).sum();
    let mut sigmas = Vec::with_capacity(blocks.len());
    let mut w = DVector::zeros(total);
    for b in blocks {
        let s = b.given_sigma.unwrap_or_else(|| {
            let rss = resid.rows(b.offset, b.len).norm_squared();
            let dof = (b.len as f64 * (1.0 - p as f64 / total as f64)).max(1.0);
            let peak = resid.rows(b.offset, b.len).amax();
            (rss / dof).sqrt().max(1e-12 * peak).max(f64::MIN_POSITIVE)
        });
        sigmas.push(s);
        w.rows_mut(b.offset, b.len).fill(1.0 / s);
    }
    (sigmas, w)
}

/// A progress message, if the options ask for them.
fn say(opts: &Options, msg: &str) {
    if let Some(p) = &opts.progress {
        p(msg);
    }
}

/// Fits the gamma of `free` (the others fixed at `gamma`) by projected Levenberg-Marquardt
/// with the weights `weights`, gamma clamped to [0, 1]; returns the iterations.
fn fit<M: ForwardModel + ?Sized>(
    model: &M,
    measured: &DVector<f64>,
    weights: &DVector<f64>,
    gamma: &mut [f64],
    free: &[usize],
    opts: &Options,
    label: String,
) -> Result<u64, IdentifyError> {
    let problem = LeastSquares::new(model, measured, weights, gamma.to_vec(), free.to_vec());
    let x0 = DVector::from_iterator(free.len(), free.iter().map(|&i| gamma[i]));
    let mut exec = Executor::new(problem, ProjectedLevenbergMarquardt::default())
        .configure(|s| s.param(x0).max_iters(opts.max_iterations));
    if let Some(p) = &opts.progress {
        exec = exec.add_observer(ProgressObserver(p.clone(), label), ObserverMode::Always);
    }
    let res = exec
        .run()
        .map_err(|e| match e.downcast::<IdentifyError>() {
            Ok(ie) => ie,
            Err(e) => IdentifyError::Solver(e.to_string()),
        })?;
    let st = res.state();
    let x = best_param(st).ok_or_else(|| IdentifyError::Solver("no parameters".into()))?;
    for (k, &i) in free.iter().enumerate() {
        gamma[i] = x[k].clamp(0.0, 1.0);
    }
    Ok(st.get_iter())
}

/// `(J^T J, J^T r)` of the weighted problem.
fn normal_equations(
    jac: &DMatrix<f64>,
    w: &DVector<f64>,
    r: &DVector<f64>,
) -> (DMatrix<f64>, DVector<f64>) {
    let mut jw = jac.clone();
    for mut c in jw.column_iter_mut() {
        c.component_mul_assign(w);
    }
    (crate::solver::gram(&jw), jw.tr_mul(r))
}

/// For each fastener not in `active`: (score, step, conditional variance); see the module doc.
fn scores(g: &DMatrix<f64>, b: &DVector<f64>, active: &[usize]) -> Vec<(f64, f64, f64)> {
    let n = g.nrows();
    let a = active.len();
    let gaa = DMatrix::from_fn(a, a, |i, j| g[(active[i], active[j])]);
    let inv = gaa.clone().try_inverse().unwrap_or_else(|| {
        gaa.pseudo_inverse(1e-12)
            .unwrap_or_else(|_| DMatrix::zeros(a, a))
    });
    let ba = DVector::from_fn(a, |i, _| b[active[i]]);
    (0..n)
        .map(|k| {
            if active.contains(&k) {
                return (0.0, 0.0, f64::NAN);
            }
            let c = DVector::from_fn(a, |i, _| g[(active[i], k)]);
            let jj = g[(k, k)] - c.dot(&(&inv * &c));
            let jr = b[k] - c.dot(&(&inv * &ba));
            if jj <= 0.0 {
                return (0.0, 0.0, f64::INFINITY);
            }
            let step = -jr / jj;
            let score = if step > 0.0 { jr * jr / jj } else { 0.0 };
            (score, step, 1.0 / jj)
        })
        .collect()
}

/// Where a search stands: gamma of every candidate, the active set, the fasteners that left
/// it for good, and the iterations and rounds spent.
struct SearchState {
    gamma: Vec<f64>,
    active: Vec<usize>,
    eliminated: Vec<usize>,
    iterations: u64,
    rounds: u32,
}

impl SearchState {
    /// Every candidate healthy, none active.
    fn new(n_par: usize) -> Self {
        Self {
            gamma: vec![0.0; n_par],
            active: Vec::new(),
            eliminated: Vec::new(),
            iterations: 0,
            rounds: 0,
        }
    }
}

/// The end of a search: the prediction, the noise (per sensor, in its unit) and the weights
/// `1 / sigma` per value, and the weighted normal equations `(J^T J, J^T r)` there.
struct Optimum {
    pred: DVector<f64>,
    sigmas: Vec<f64>,
    w: DVector<f64>,
    g: DMatrix<f64>,
    b: DVector<f64>,
}

/// The data of a search: the experiments, the model, the measured vector and its sensor
/// blocks, the options.
struct Data<'a, M: ForwardModel + ?Sized> {
    set: &'a ExperimentSet,
    model: &'a M,
    measured: DVector<f64>,
    blocks: Vec<Block>,
    opts: &'a Options,
}

impl<M: ForwardModel + ?Sized> Data<'_, M> {
    /// Fits the gamma of `free` (the others fixed) with the weights `w`; returns the
    /// iterations.
    fn fit(
        &self,
        w: &DVector<f64>,
        gamma: &mut [f64],
        free: &[usize],
        label: String,
    ) -> Result<u64, IdentifyError> {
        fit(self.model, &self.measured, w, gamma, free, self.opts, label)
    }

    /// The prediction, the noise and the normal equations at `gamma` with the
    /// sensitivities of every candidate; `p` parameters spent on the noise.
    fn linearise(&self, gamma: &[f64], p: usize) -> Result<Optimum, IdentifyError> {
        let all: Vec<usize> = (0..self.model.n_params()).collect();
        let (pred, jac) = self.model.predict_with_jacobian(gamma, &all)?;
        let resid = &pred - &self.measured;
        let (sigmas, w) = noise(&self.blocks, &resid, p);
        let r = resid.component_mul(&w);
        let (g, b) = normal_equations(&jac, &w, &r);
        Ok(Optimum {
            pred,
            sigmas,
            w,
            g,
            b,
        })
    }
}

/// Identifies the gamma of every candidate of `set` with `model` by the sparse method
/// ([`crate::Method::Sparse`], the module doc): rounds of [`locate_round`] until no
/// fastener is significant, then the result ([`estimates`]).
pub fn identify_sparse<M: ForwardModel + ?Sized>(
    set: &ExperimentSet,
    model: &M,
    opts: &Options,
) -> Result<Identification, IdentifyError> {
    let t0 = Instant::now();
    let data = Data {
        set,
        model,
        measured: set.measured(),
        blocks: blocks(set),
        opts,
    };
    let mut st = SearchState::new(model.n_params());
    let opt = loop {
        if let Some(opt) = locate_round(&data, &mut st)? {
            break opt;
        }
    };
    Ok(finish(&data, st, opt, t0))
}

/// One round of the sparse method at the current estimate: the scores of the inactive
/// fasteners; the best and the far local maxima that are significant join the active set,
/// which is fitted; when none is, [`eliminate_insignificant`] may free a fastener (another
/// round follows), or the search ends (`Some`: the optimum).
fn locate_round<M: ForwardModel + ?Sized>(
    data: &Data<'_, M>,
    st: &mut SearchState,
) -> Result<Option<Optimum>, IdentifyError> {
    let opts = data.opts;
    let n_par = data.model.n_params();
    st.rounds += 1;
    let rounds = st.rounds;
    say(
        opts,
        &format!(
            "round {rounds}: sensitivities of all {n_par} fasteners ({} active)",
            st.active.len()
        ),
    );
    let opt = data.linearise(&st.gamma, st.active.len())?;
    let mut sc = scores(&opt.g, &opt.b, &st.active);
    for &k in &st.eliminated {
        sc[k].0 = 0.0;
    }
    let (best, &(score, _, _)) = sc
        .iter()
        .enumerate()
        .max_by(|x, y| x.1 .0.total_cmp(&y.1 .0))
        .expect("at least one candidate");
    if score < opts.score_threshold || st.active.len() >= opts.max_active {
        if eliminate_insignificant(data, st, &opt)? {
            return Ok(None);
        }
        say(
            opts,
            &format!("round {rounds}: best remaining score {score:.1}: done"),
        );
        return Ok(Some(opt));
    }
    let picked = far_maxima(&sc, best, &st.active, opts);
    for &k in &picked {
        say(
            opts,
            &format!(
                "round {rounds}: adding fastener at {:.3} m (score {:.3e})",
                data.set.candidates[k].x_m, sc[k].0
            ),
        );
        st.active.push(k);
        st.gamma[k] = sc[k].1.clamp(0.01, 1.0);
    }
    let label = format!("round {rounds}, fit of {} fasteners", st.active.len());
    st.iterations += data.fit(&opt.w, &mut st.gamma, &st.active, label)?;
    let gamma = &mut st.gamma;
    st.active.retain(|&k| {
        let keep = gamma[k] > 1e-6;
        if !keep {
            gamma[k] = 0.0;
        }
        keep
    });
    Ok(None)
}

/// Backward elimination: active fasteners whose Wald statistic `gamma^2 / var(gamma)` is not
/// significant leave (a pick made on the way to the right ones, e.g. between two close
/// failures); the rest are refitted and the locate loop goes on. It cannot come back. One
/// at a time, the weakest first, with the refitted gamma and this round's `J^T J` (close to
/// the optimum, it changes little): correlated neighbours may both look weak until one of
/// them has gone. Returns whether any left.
fn eliminate_insignificant<M: ForwardModel + ?Sized>(
    data: &Data<'_, M>,
    st: &mut SearchState,
    opt: &Optimum,
) -> Result<bool, IdentifyError> {
    let (opts, g, rounds) = (data.opts, &opt.g, st.rounds);
    let mut removed = false;
    loop {
        let a = st.active.len();
        let active = &st.active;
        let gaa = DMatrix::from_fn(a, a, |i, j| g[(active[i], active[j])]);
        let weakest = gaa.try_inverse().and_then(|cov| {
            (0..a)
                .map(|i| (i, st.gamma[active[i]].powi(2) / cov[(i, i)]))
                .min_by(|x, y| x.1.total_cmp(&y.1))
        });
        let Some((i, wald)) = weakest.filter(|&(_, wd)| wd < opts.score_threshold) else {
            break;
        };
        let k = st.active.remove(i);
        say(
            opts,
            &format!(
                "round {rounds}: removing fastener at {:.3} m (gamma {:.3}, Wald {wald:.1})",
                data.set.candidates[k].x_m, st.gamma[k]
            ),
        );
        st.gamma[k] = 0.0;
        st.eliminated.push(k);
        removed = true;
        if !st.active.is_empty() {
            let label = format!("round {rounds}, refit of {} fasteners", st.active.len());
            st.iterations += data.fit(&opt.w, &mut st.gamma, &st.active, label)?;
        }
    }
    Ok(removed)
}

/// The fasteners that join the active set in one round: the best (`best`), and every other
/// local maximum of the score that is significant too and lies at least [`SEPARATION`]
/// fasteners from the others taken and the active ones (a second failure elsewhere on the
/// stretch): this saves a round per failure. A wrong pick is driven back to 0 by the fit
/// and leaves the active set.
fn far_maxima(sc: &[(f64, f64, f64)], best: usize, active: &[usize], opts: &Options) -> Vec<usize> {
    let n_par = sc.len();
    let mut order: Vec<usize> = (0..n_par)
        .filter(|&k| sc[k].0 >= opts.score_threshold)
        .collect();
    order.sort_by(|&x, &y| sc[y].0.total_cmp(&sc[x].0));
    let mut picked = vec![best];
    for &k in &order {
        let local_max =
            (k == 0 || sc[k].0 >= sc[k - 1].0) && (k + 1 == n_par || sc[k].0 >= sc[k + 1].0);
        let far = picked
            .iter()
            .chain(active)
            .all(|&j| j.abs_diff(k) >= SEPARATION);
        if local_max && far && active.len() + picked.len() < opts.max_active {
            picked.push(k);
        }
    }
    picked
}

/// Identifies the gamma of every candidate of `set` with `model` by the full method
/// ([`crate::Method::Full`]): every candidate fitted from gamma = 0 with the noise from the
/// residual there, refitted with the noise from the residual at the fit.
pub fn identify_full<M: ForwardModel + ?Sized>(
    set: &ExperimentSet,
    model: &M,
    opts: &Options,
) -> Result<Identification, IdentifyError> {
    let t0 = Instant::now();
    let data = Data {
        set,
        model,
        measured: set.measured(),
        blocks: blocks(set),
        opts,
    };
    let n_par = model.n_params();
    let all: Vec<usize> = (0..n_par).collect();
    let mut st = SearchState::new(n_par);
    // sigma from the residual at gamma = 0 first, then once more at the fit
    let pred0 = model.predict(&st.gamma)?;
    let (_, w0) = noise(&data.blocks, &(&pred0 - &data.measured), 0);
    st.iterations += data.fit(&w0, &mut st.gamma, &all, "fit of all fasteners".into())?;
    let p0 = model.predict(&st.gamma)?;
    let (_, w1) = noise(&data.blocks, &(&p0 - &data.measured), n_par);
    let label = "refit with the noise from the residual".to_string();
    st.iterations += data.fit(&w1, &mut st.gamma, &all, label)?;
    let opt = data.linearise(&st.gamma, n_par)?;
    st.active = all;
    Ok(finish(&data, st, opt, t0))
}

/// The result of a search ended at `opt`: [`estimates`], the detections above the
/// threshold, the residual statistics, [`sensor_fits`].
fn finish<M: ForwardModel + ?Sized>(
    data: &Data<'_, M>,
    st: SearchState,
    opt: Optimum,
    t0: Instant,
) -> Identification {
    let (set, opts) = (data.set, data.opts);
    let fasteners = estimates(set, &st.gamma, &st.active, &opt.g, &opt.b);
    let detections = fasteners
        .iter()
        .filter(|f| f.gamma > opts.threshold)
        .map(|f| Detection {
            x_m: f.x_m,
            gamma: f.gamma,
            gamma_std: f.gamma_std,
        })
        .collect();
    let resid = &opt.pred - &data.measured;
    let r = resid.component_mul(&opt.w);
    let residual_rms = (r.norm_squared() / r.len() as f64).sqrt();
    let sensors = sensor_fits(set, &data.blocks, &opt.sigmas, &resid);
    Identification {
        result: IdentifyResult {
            fasteners,
            detections,
            residual_rms,
            forward_runs: data.model.forward_runs(),
            iterations: st.iterations,
            wall_s: t0.elapsed().as_secs_f64(),
            method: opts.method,
            threshold: opts.threshold,
            sensitivity_columns: data.model.sensitivity_columns(),
            rounds: st.rounds,
            n_values: data.measured.len(),
            sensors,
            field: None,
        },
        measured: data.measured.clone(),
        fitted: opt.pred,
    }
}

/// Every candidate's estimate with its standard deviation from the Gauss-Newton covariance
/// `(J^T J)^-1` (`g` = `J^T J`, `b` = `J^T r`, weighted): for the active fasteners the block
/// of the active set; for the others the variance they would have if freed next to it.
fn estimates(
    set: &ExperimentSet,
    gamma: &[f64],
    active: &[usize],
    g: &DMatrix<f64>,
    b: &DVector<f64>,
) -> Vec<FastenerEstimate> {
    let a = active.len();
    let gaa = DMatrix::from_fn(a, a, |i, j| g[(active[i], active[j])]);
    let cov = gaa.clone().try_inverse().unwrap_or_else(|| {
        gaa.pseudo_inverse(1e-12)
            .unwrap_or_else(|_| DMatrix::from_element(a, a, f64::INFINITY))
    });
    let sc = scores(g, b, active);
    let mut fasteners = Vec::with_capacity(gamma.len());
    for (k, c) in set.candidates.iter().enumerate() {
        let var = match active.iter().position(|&i| i == k) {
            Some(pos) => cov[(pos, pos)],
            None => sc[k].2,
        };
        fasteners.push(FastenerEstimate {
            index: c.index,
            x_m: c.x_m,
            gamma: gamma[k],
            gamma_std: var.max(0.0).sqrt(),
            support: None,
            support_std: None,
            z: None,
            p_fail: None,
            gamma_data: None,
            gamma_data_std: None,
        });
    }
    fasteners
}

/// Each sensor's fit: the noise used (in the quantity's unit) and where it came from, the
/// RMS of its residual `resid` (fitted - measured, physical).
fn sensor_fits(
    set: &ExperimentSet,
    blocks: &[Block],
    sigmas: &[f64],
    resid: &DVector<f64>,
) -> Vec<SensorFit> {
    let mut sensors = Vec::new();
    let mut bi = 0;
    for (ei, e) in set.experiments.iter().enumerate() {
        for s in &e.sensors {
            let bl = &blocks[bi];
            sensors.push(SensorFit {
                experiment: ei,
                column: s.column.clone(),
                quantity: s.quantity.name().into(),
                noise_sigma: sigmas[bi],
                noise_sigma_source: if bl.given_sigma.is_some() {
                    "file".into()
                } else {
                    "residual".into()
                },
                residual_rms: (resid.rows(bl.offset, bl.len).norm_squared() / bl.len as f64).sqrt(),
                noise_sigma_data: None,
                misfit_ratio: None,
                correlation_time: None,
                masked: None,
                downweighted: None,
                used: None,
                residual_autocorrelation: None,
                residual_autocorrelation_limit: None,
                structured: None,
            });
            bi += 1;
        }
    }
    sensors
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts() -> Options {
        Options {
            threshold: 0.2,
            method: crate::Method::Sparse,
            score_threshold: 25.0,
            max_active: 12,
            max_iterations: 30,
            field: Default::default(),
            progress: None,
            jacobian_chunks: None,
        }
    }

    /// Beside the best, the significant local maxima at least SEPARATION fasteners from
    /// those taken and the active ones join; a maximum too close or not significant does not.
    #[test]
    fn far_significant_maxima_join_the_best() {
        let mut sc = vec![(0.0, 0.1, 1.0); 40];
        for (k, s) in [(5, 100.0), (9, 60.0), (20, 80.0), (30, 10.0), (36, 50.0)] {
            sc[k].0 = s;
        }
        assert_eq!(far_maxima(&sc, 5, &[], &opts()), [5, 20, 36]);
        // an active fastener near 36 keeps it out
        assert_eq!(far_maxima(&sc, 5, &[33], &opts()), [5, 20]);
    }

    /// The score of a fastener is the chi-square decrease of freeing it next to the active
    /// ones: `(J_k'^T r)^2 / (J_k'^T J_k')` with `J_k'` orthogonal to the active columns;
    /// an active fastener scores 0, a step that would lower gamma too.
    #[test]
    fn scores_are_the_conditional_chi_square_decrease() {
        // J = [j0 j1 j2], r: the residual (prediction - measured)
        let jac = DMatrix::from_row_slice(3, 3, &[1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0]);
        let r = DVector::from_row_slice(&[-1.0, -2.0, 0.5]);
        let (g, b) = normal_equations(&jac, &DVector::from_element(3, 1.0), &r);
        let sc = scores(&g, &b, &[0]);
        assert_eq!(sc[0].0, 0.0);
        // j1 less its projection on j0: (0, 1, 0)
        let (jj, jr) = (1.0, -2.0);
        assert!((sc[1].0 - jr * jr / jj).abs() < 1e-12 && (sc[1].1 - 2.0).abs() < 1e-12);
        assert!((sc[1].2 - 1.0 / jj).abs() < 1e-12);
        // j2 is orthogonal to j0; J_2^T r = -2 + 0.5 < 0 would raise gamma: it scores
        let jr2: f64 = -1.5;
        assert!((sc[2].0 - jr2 * jr2 / 2.0).abs() < 1e-12);
        // with the residual's sign flipped the steps would lower gamma: no score
        let (_, b) = normal_equations(&jac, &DVector::from_element(3, 1.0), &(-&r));
        assert!(scores(&g, &b, &[0]).iter().all(|s| s.0 == 0.0));
    }
}
