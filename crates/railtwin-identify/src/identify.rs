//! The identification: gamma of every candidate fastener from the measurements, with its
//! standard deviation, the detections, and statistics.
//!
//! Few fasteners fail, so the default method ([`Method::Sparse`]) locates, then fits:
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
//! [`Method::Full`] fits every candidate at once from gamma = 0 instead (kept to measure what
//! the sparse method gains).
//!
//! Noise: a sensor's `noise_sigma` from the file is used as given; otherwise it is estimated
//! from the sensor's residual at the current estimate, `sigma^2 = RSS / (N - p N / N_total)`,
//! at every round (at first the residual still holds the failures' signal, which makes the
//! score test conservative). The standard deviation of gamma comes from the Gauss-Newton
//! covariance at the optimum, `(J^T J)^{-1}` with the weighted Jacobian: for the active
//! fasteners the block of `A`; for the others the variance they would have if freed next to
//! `A`, `1 / (J_k'^T J_k')`.

use std::sync::Arc;
use std::time::Instant;

use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{Error, Executor, State, KV};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::IdentifyError;
use crate::experiment::{ExperimentSet, Method};
use crate::field::{FieldReport, FieldSettings};
use crate::forward::ForwardModel;
use crate::solver::{best_param, FitState, LeastSquares, ProjectedLevenbergMarquardt};

/// A progress callback (messages for a progress display).
pub type Progress = Arc<dyn Fn(&str) + Send + Sync>;

/// Least distance, in fasteners, between two fasteners added in one locate round.
const SEPARATION: usize = 8;

/// Settings of the identification.
#[derive(Clone)]
pub struct Options {
    /// Detection threshold on gamma.
    pub threshold: f64,
    pub method: Method,
    /// Chi-square decrease a fastener must bring to join the active set.
    pub score_threshold: f64,
    /// Largest active set.
    pub max_active: usize,
    /// Iterations of one Levenberg-Marquardt fit.
    pub max_iterations: u64,
    /// Settings of [`Method::Field`].
    pub field: FieldSettings,
    pub progress: Option<Progress>,
    /// Parallel chunks of a field fit's Jacobian (each runs its own simulation with its
    /// share of the sensitivity columns); `None`: one per thread of the pool. A line fits
    /// its segments in parallel, each in one chunk (its results then do not depend on the
    /// number of threads).
    pub jacobian_chunks: Option<usize>,
}

impl Options {
    /// The options an experiment file asks for.
    pub fn from_set(set: &ExperimentSet) -> Self {
        Self {
            threshold: set.search.threshold,
            method: set.search.method,
            score_threshold: 25.0,
            max_active: 12,
            max_iterations: 30,
            field: set.search.field.clone(),
            progress: None,
            jacobian_chunks: None,
        }
    }
}

/// One fastener's estimate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FastenerEstimate {
    /// Index of the fastener in the rail's fastener list (0 = the first fastener at or after
    /// `track.x_start_m`).
    pub index: usize,
    /// Position, m.
    pub x_m: f64,
    /// Invalidation factor, in [0, 1].
    pub gamma: f64,
    /// Standard deviation of gamma.
    pub gamma_std: f64,
    /// Field method: the support (stiffness and damping relative to the file's nominal,
    /// `stiffness factor x (1 - gamma)`), and its standard deviation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_std: Option<f64>,
    /// Field method: the test statistic against the healthy population (detected above
    /// the result's `threshold`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z: Option<f64>,
    /// Field method: the probability that the fastener has failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub p_fail: Option<f64>,
}

/// A fastener whose gamma exceeds the threshold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    pub x_m: f64,
    pub gamma: f64,
    pub gamma_std: f64,
}

/// The fit of one sensor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensorFit {
    /// Experiment index (0 = the first pass).
    pub experiment: usize,
    pub column: String,
    pub quantity: String,
    /// Noise standard deviation used, in the quantity's unit.
    pub noise_sigma: f64,
    /// "file" or "residual".
    pub noise_sigma_source: String,
    /// RMS of the residual (fitted - measured), in the quantity's unit.
    pub residual_rms: f64,
    /// Field method: the noise standard deviation estimated from the data alone (second
    /// differences), independent of the fit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise_sigma_data: Option<f64>,
    /// Field method: robust residual scale / noise from the data (about 1 when the model
    /// explains the data; larger reveals a model error at this sensor).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub misfit_ratio: Option<f64>,
    /// Field method: integrated autocorrelation time of the residual, in samples (1 for
    /// white noise); the covariance counts the samples as this many times fewer.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub correlation_time: Option<f64>,
    /// Field method: samples not fitted (missing values and samples outside the run).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub masked: Option<usize>,
    /// Field method: samples down-weighted as outliers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub downweighted: Option<usize>,
    /// Field method: false if the sensor was flagged (dead, reversed) and left out.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub used: Option<bool>,
}

/// The result (written as result.json).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IdentifyResult {
    pub fasteners: Vec<FastenerEstimate>,
    pub detections: Vec<Detection>,
    /// RMS of the residuals divided by their noise sigma (about 1 for a good fit).
    pub residual_rms: f64,
    /// Forward simulations run (each pass of each experiment counts one).
    pub forward_runs: u64,
    /// Levenberg-Marquardt iterations (all fits).
    pub iterations: u64,
    /// Wall-clock time, s.
    pub wall_s: f64,
    pub method: Method,
    pub threshold: f64,
    /// Sensitivity columns carried by the forward runs (0 for a black-box model).
    pub sensitivity_columns: u64,
    /// Locate rounds (sparse method).
    pub rounds: u32,
    /// Number of measured values.
    pub n_values: usize,
    pub sensors: Vec<SensorFit>,
    /// Field method: the nuisance estimates, the healthy spread, the test, the flags.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<FieldReport>,
}

/// The result and the signals behind it.
#[derive(Debug, Clone)]
pub struct Identification {
    pub result: IdentifyResult,
    /// Measured values (layout of [`ExperimentSet::measured`]).
    pub measured: DVector<f64>,
    /// Fitted prediction at the final gamma, same layout.
    pub fitted: DVector<f64>,
}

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

fn say(opts: &Options, msg: &str) {
    if let Some(p) = &opts.progress {
        p(msg);
    }
}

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
    (jw.tr_mul(&jw), jw.tr_mul(r))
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

/// Identifies the gamma of every candidate of `set` with `model`.
pub fn identify<M: ForwardModel + ?Sized>(
    set: &ExperimentSet,
    model: &M,
    opts: &Options,
) -> Result<Identification, IdentifyError> {
    let t0 = Instant::now();
    let measured = set.measured();
    let blocks = blocks(set);
    let n_par = model.n_params();
    let all: Vec<usize> = (0..n_par).collect();
    let mut gamma = vec![0.0; n_par];
    let mut iterations = 0;
    let mut rounds = 0;
    let mut active: Vec<usize> = Vec::new();
    let mut eliminated: Vec<usize> = Vec::new();

    let (pred, sigmas, w, g, b) = match opts.method {
        Method::Field if model.is_in_process() => {
            return crate::field::identify_field(set, opts, &opts.field, None).map(|(id, _)| id)
        }
        Method::Field => {
            let Some(runner) = model.scenario_runner() else {
                return Err(IdentifyError::Solver(
                    "method = \"field\" needs a model that runs any scenario (the in-process model, or an FMU with the railtwin parameters): this one runs the experiment's gammas only; use method = \"sparse\"".into(),
                ));
            };
            return crate::field::identify_field(set, opts, &opts.field, Some(runner))
                .map(|(id, _)| id);
        }
        Method::Sparse => loop {
            rounds += 1;
            say(
                opts,
                &format!(
                    "round {rounds}: sensitivities of all {n_par} fasteners ({} active)",
                    active.len()
                ),
            );
            let (pred, jac) = model.predict_with_jacobian(&gamma, &all)?;
            let resid = &pred - &measured;
            let (sigmas, w) = noise(&blocks, &resid, active.len());
            let r = resid.component_mul(&w);
            let (g, b) = normal_equations(&jac, &w, &r);
            let mut sc = scores(&g, &b, &active);
            for &k in &eliminated {
                sc[k].0 = 0.0;
            }
            let (best, &(score, _, _)) = sc
                .iter()
                .enumerate()
                .max_by(|x, y| x.1 .0.total_cmp(&y.1 .0))
                .expect("at least one candidate");
            if score < opts.score_threshold || active.len() >= opts.max_active {
                // Backward elimination: active fasteners whose Wald statistic
                // gamma^2 / var(gamma) is not significant leave (a pick made on the way to
                // the right ones, e.g. between two close failures); the rest are refitted and
                // the locate loop goes on. It cannot come back.
                // One at a time, the weakest first, with the refitted gamma and this round's
                // J^T J (close to the optimum, it changes little): correlated neighbours may
                // both look weak until one of them has gone.
                let mut removed = false;
                loop {
                    let a = active.len();
                    let gaa = DMatrix::from_fn(a, a, |i, j| g[(active[i], active[j])]);
                    let weakest = gaa.try_inverse().and_then(|cov| {
                        (0..a)
                            .map(|i| (i, gamma[active[i]].powi(2) / cov[(i, i)]))
                            .min_by(|x, y| x.1.total_cmp(&y.1))
                    });
                    let Some((i, wald)) = weakest.filter(|&(_, wd)| wd < opts.score_threshold)
                    else {
                        break;
                    };
                    let k = active.remove(i);
                    say(
                        opts,
                        &format!(
                            "round {rounds}: removing fastener at {:.3} m (gamma {:.3}, Wald {wald:.1})",
                            set.candidates[k].x_m, gamma[k]
                        ),
                    );
                    gamma[k] = 0.0;
                    eliminated.push(k);
                    removed = true;
                    if !active.is_empty() {
                        iterations += fit(
                            model,
                            &measured,
                            &w,
                            &mut gamma,
                            &active,
                            opts,
                            format!("round {rounds}, refit of {} fasteners", active.len()),
                        )?;
                    }
                }
                if removed {
                    continue;
                }
                say(
                    opts,
                    &format!("round {rounds}: best remaining score {score:.1}: done"),
                );
                break (pred, sigmas, w, g, b);
            }
            // The best, and every other local maximum of the score that is significant too and
            // lies at least SEPARATION fasteners from the others taken (a second failure
            // elsewhere on the stretch): this saves a round per failure. A wrong pick is
            // driven back to 0 by the fit and leaves the active set.
            let mut order: Vec<usize> = (0..n_par)
                .filter(|&k| sc[k].0 >= opts.score_threshold)
                .collect();
            order.sort_by(|&x, &y| sc[y].0.total_cmp(&sc[x].0));
            let mut picked = vec![best];
            for &k in &order {
                let local_max = (k == 0 || sc[k].0 >= sc[k - 1].0)
                    && (k + 1 == n_par || sc[k].0 >= sc[k + 1].0);
                let far = picked
                    .iter()
                    .chain(&active)
                    .all(|&j| j.abs_diff(k) >= SEPARATION);
                if local_max && far && active.len() + picked.len() < opts.max_active {
                    picked.push(k);
                }
            }
            for &k in &picked {
                say(
                    opts,
                    &format!(
                        "round {rounds}: adding fastener at {:.3} m (score {:.3e})",
                        set.candidates[k].x_m, sc[k].0
                    ),
                );
                active.push(k);
                gamma[k] = sc[k].1.clamp(0.01, 1.0);
            }
            iterations += fit(
                model,
                &measured,
                &w,
                &mut gamma,
                &active,
                opts,
                format!("round {rounds}, fit of {} fasteners", active.len()),
            )?;
            active.retain(|&k| {
                let keep = gamma[k] > 1e-6;
                if !keep {
                    gamma[k] = 0.0;
                }
                keep
            });
        },
        Method::Full => {
            // sigma from the residual at gamma = 0 first, then once more at the fit
            let pred0 = model.predict(&gamma)?;
            let (_, w0) = noise(&blocks, &(&pred0 - &measured), 0);
            iterations += fit(
                model,
                &measured,
                &w0,
                &mut gamma,
                &all,
                opts,
                "fit of all fasteners".into(),
            )?;
            let p0 = model.predict(&gamma)?;
            let (_, w1) = noise(&blocks, &(&p0 - &measured), n_par);
            iterations += fit(
                model,
                &measured,
                &w1,
                &mut gamma,
                &all,
                opts,
                "refit with the noise from the residual".into(),
            )?;
            let (pred, jac) = model.predict_with_jacobian(&gamma, &all)?;
            let resid = &pred - &measured;
            let (sigmas, w) = noise(&blocks, &resid, n_par);
            let r = resid.component_mul(&w);
            let (g, b) = normal_equations(&jac, &w, &r);
            active = all.clone();
            (pred, sigmas, w, g, b)
        }
    };

    // standard deviations
    let a = active.len();
    let gaa = DMatrix::from_fn(a, a, |i, j| g[(active[i], active[j])]);
    let cov = gaa.clone().try_inverse().unwrap_or_else(|| {
        gaa.pseudo_inverse(1e-12)
            .unwrap_or_else(|_| DMatrix::from_element(a, a, f64::INFINITY))
    });
    let sc = scores(&g, &b, &active);
    let mut fasteners = Vec::with_capacity(n_par);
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
        });
    }
    let detections = fasteners
        .iter()
        .filter(|f| f.gamma > opts.threshold)
        .map(|f| Detection {
            x_m: f.x_m,
            gamma: f.gamma,
            gamma_std: f.gamma_std,
        })
        .collect();
    let resid = &pred - &measured;
    let r = resid.component_mul(&w);
    let residual_rms = (r.norm_squared() / r.len() as f64).sqrt();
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
            });
            bi += 1;
        }
    }
    Ok(Identification {
        result: IdentifyResult {
            fasteners,
            detections,
            residual_rms,
            forward_runs: model.forward_runs(),
            iterations,
            wall_s: t0.elapsed().as_secs_f64(),
            method: opts.method,
            threshold: opts.threshold,
            sensitivity_columns: model.sensitivity_columns(),
            rounds,
            n_values: measured.len(),
            sensors,
            field: None,
        },
        measured,
        fitted: pred,
    })
}
