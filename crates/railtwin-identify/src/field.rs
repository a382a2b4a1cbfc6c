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
//! scale / data noise: about 1 when the model explains the data, larger when it does not).
//! The fit weighs each sensor by its robust residual scale, and the covariance counts each
//! sensor's samples as `N / tau_int` independent ones, `tau_int` the integrated
//! autocorrelation time of its residual: a model error leaves smooth, correlated residuals,
//! and these inflate the standard deviations where white noise would not.
//!
//! **Dirty data.** Masked samples (NaN, empty cells) and samples outside the model run are
//! left out and counted; spikes are down-weighted by Huber weights (iteratively reweighted
//! least squares); a dead sensor (no signal above its noise) or a reversed one (negative
//! correlation with the model) is flagged by name and left out.

use std::time::Instant;

use nalgebra::{DMatrix, DVector};
use railtwin_model::rail::RailBeam;
use railtwin_model::{FastenerStiffness, FastenerTerm, Scenario, SupportParam};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use statrs::distribution::{Continuous, ContinuousCDF, Normal};

use argmin::core::{Error, Executor, Jacobian, Operator, State};
use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::IdentifyError;
use crate::experiment::{Candidate, ExperimentSet, Place, Quantity};
use crate::forward::{
    contributions, sample_run, sample_run_reach, Columns, ScenarioRunner, Truncation,
};
use crate::identify::{
    Detection, FastenerEstimate, Identification, IdentifyResult, Options, SensorFit,
};
use crate::nuisance::{self, NuisanceSwitches, PassPhysics};
use crate::solver::{best_param, ProjectedLevenbergMarquardt};

/// Settings of the field method (the experiment file's `[nuisance]` and `[search]` keys).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldSettings {
    pub switches: NuisanceSwitches,
    /// Probability of one or more false detections on a healthy stretch.
    pub false_alarm_rate: f64,
    /// Huber threshold in noise standard deviations (0: plain least squares).
    pub huber: f64,
    /// Fit / test / spread rounds at most.
    pub max_rounds: u32,
    /// Correct the estimates for the rail mesh's error, estimated from a finer mesh.
    pub mesh_check: bool,
    /// How many times finer that mesh is (2: elements of half the length).
    pub mesh_refine: u32,
    /// Least number of beam elements per fastener spacing of the fit's rail when on-board
    /// signals are fitted (in-process model). They are read under the moving wheel, between
    /// the rail's nodes, where the paper's mesh of one element per spacing is least exact:
    /// on field-like data its error there is larger than the mesh correction can settle
    /// (one failure of two found), with two elements it settles in two rounds.
    pub on_board_elements_per_spacing: u32,
    /// Reach of a fastener's sensitivity beyond the vehicle, m (`None`: carried through
    /// the whole run). A fastener's Jacobian column is computed only while the vehicle is
    /// within this distance of it, and taken as zero before and after
    /// ([`railtwin_model::Sensitivities::set_reach`]): 12 m leaves 1.6e-3 of the column
    /// (the car body's response after the vehicle has passed) and carries about 40 % of
    /// the columns of a stretch at a time.
    pub sensitivity_reach_m: Option<f64>,
    /// Rail rows of the sensitivities carried only within this distance of the outer
    /// wheelsets, m (`None`: the whole rail; [`railtwin_model::Sensitivities::set_row_window`]).
    /// 20 m leaves 2e-2 of the contact force's and wheelset acceleration's columns (waves
    /// reflected at the window's edges) and carries a fixed length of rail whatever the
    /// rail's length: the segments of a line use it; a stretch carries the whole rail.
    pub sensitivity_row_margin_m: Option<f64>,
    /// Estimate the clock offset of a pass with on-board signals alone (if `clock` is
    /// switched on). On board a clock offset is a shift of the vehicle along the rail: the
    /// sleeper ripple fixes it modulo a fastener spacing, failures and a given rail profile
    /// absolutely, so a small offset (within a few tenths of a spacing) can be fitted. Off
    /// for a stretch (give position-referenced times); the segments of a line use it to
    /// absorb what the pass's speed leaves of their position.
    pub on_board_clock: bool,
    /// How far the lag between the data and the nominal run is searched for the start of
    /// speed and clock with `on_board_clock`, s (at least 0.45 sleeper periods, which is
    /// what the sleeper ripple alone can tell apart; further only where a rail profile makes
    /// the response a unique pattern along the rail: a line's pilot far down the line).
    pub on_board_lag_search_s: f64,
    /// Whether a fastener's support parameter scales its damping with its stiffness (as
    /// gamma does) or its stiffness only (as the scatter of pads does).
    pub support_damping: bool,
}

impl Default for FieldSettings {
    fn default() -> Self {
        Self {
            switches: NuisanceSwitches::default(),
            false_alarm_rate: 0.01,
            huber: 3.0,
            max_rounds: 8,
            mesh_check: true,
            mesh_refine: 2,
            on_board_elements_per_spacing: 2,
            sensitivity_reach_m: Some(12.0),
            sensitivity_row_margin_m: None,
            on_board_clock: false,
            on_board_lag_search_s: 0.0,
            support_damping: true,
        }
    }
}

/// One nuisance parameter's estimate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NuisanceEstimate {
    /// e.g. `speed_kmh`, `clock_offset_s`, `carbody_mass_kg`, `gain[rail_displacement_40.2m]`.
    pub name: String,
    /// Pass (experiment index), if per pass or per sensor.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub experiment: Option<usize>,
    pub value: f64,
    /// Standard deviation, same unit.
    pub std: f64,
    /// The stated (nominal) value it started from.
    pub nominal: f64,
    pub unit: String,
}

/// What the field method adds to the result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct FieldReport {
    pub nuisances: Vec<NuisanceEstimate>,
    /// Estimated spread of healthy fasteners' support (standard deviation of `g`).
    pub healthy_scatter: f64,
    /// The stated false-alarm rate and the test threshold on `z` it gives.
    pub false_alarm_rate: f64,
    pub z_threshold: f64,
    /// Fit / test / spread rounds run.
    pub rounds: u32,
    /// Sensors left out, with the reason.
    pub flagged_sensors: Vec<String>,
    /// Pairs of parameters the data do not separate (correlation above 0.9).
    pub degeneracies: Vec<String>,
    /// What was fitted partially (masked samples, overlap, down-weighted spikes).
    pub warnings: Vec<String>,
    /// Largest correction of a fastener's `g` for the rail mesh's error (the mesh-error
    /// check), if run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh_correction_max: Option<f64>,
}

/// Least number of Jacobian columns per parallel chunk.
const MIN_CHUNK: usize = 4;
/// Relative central-difference steps of the speed and the mass factors.
const FD_SPEED: f64 = 1e-4;
const FD_MASS: f64 = 1e-3;
/// Prior odds of failure for the reported probability (1 : 50).
const FAILURE_PRIOR: f64 = 1.0 / 51.0;
/// Starting spread of healthy support.
const TAU0: f64 = 0.1;
/// Floor of the healthy spread.
const TAU_MIN: f64 = 0.01;

/// One pass, prepared.
struct PassData {
    scenario: Scenario,
    sensors: Vec<crate::experiment::Sensor>,
    /// Recorder times of the fitted samples, s.
    times_s: Vec<f64>,
    /// Indices of the fitted samples in the file's rows.
    keep: Vec<usize>,
    /// Measured value per sensor per fitted sample (0 where masked).
    meas: Vec<Vec<f64>>,
    /// Whether each value is present.
    present: Vec<Vec<bool>>,
    /// Sensor used (not flagged).
    active: Vec<bool>,
    /// Noise standard deviation from the data, per sensor.
    noise_data: Vec<f64>,
    /// Masked values per sensor (NaN, empty).
    masked: Vec<usize>,
    /// Row offset in the residual vector.
    offset: usize,
}

/// Positions of the parameters in the parameter vector.
#[derive(Debug, Clone)]
struct Layout {
    /// Support parameters: the search range's candidates (tested and reported), then the
    /// guards (fitted as healthy).
    nc: usize,
    stiffness: Option<usize>,
    damping: Option<usize>,
    speed: Vec<Option<usize>>,
    clock: Vec<Option<usize>>,
    mass: Vec<Option<usize>>,
    /// Per pass: first index of the gain basis coefficients and the active sensors.
    gains: Vec<Option<(usize, Vec<usize>)>>,
    offsets: Vec<Vec<Option<usize>>>,
    n: usize,
    bounds: Vec<(f64, f64)>,
    names: Vec<String>,
    /// Whether `g` scales the damping of a fastener as well as its stiffness.
    support_damping: bool,
}

/// Orthonormal basis of the zero-sum vectors of length `n` (Helmert): `n x (n - 1)`.
fn helmert(n: usize) -> DMatrix<f64> {
    DMatrix::from_fn(n, n.saturating_sub(1), |i, j| {
        let j1 = (j + 1) as f64;
        let s = (j1 * (j1 + 1.0)).sqrt();
        if i <= j {
            1.0 / s
        } else if i == j + 1 {
            -j1 / s
        } else {
            0.0
        }
    })
}

impl Layout {
    /// `on_board_clock`: a pass's clock is estimated without wayside sensors too.
    fn new(
        cands: &[Candidate],
        n_test: usize,
        passes: &[PassData],
        sw: &NuisanceSwitches,
        on_board_clock: bool,
    ) -> Self {
        let nc = cands.len();
        let mut bounds = vec![(-1.0, 1.0); nc];
        let mut names: Vec<String> = cands
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let guard = if k >= n_test { " guard" } else { "" };
                format!("g[{:.3} m{guard}]", c.x_m)
            })
            .collect();
        let mut push = |b: (f64, f64), name: String| {
            bounds.push(b);
            names.push(name);
            bounds.len() - 1
        };
        let stiffness = sw.fastener_stiffness.then(|| {
            push(
                nuisance::STIFFNESS_FACTOR_RANGE,
                "fastener stiffness factor".into(),
            )
        });
        let damping = sw.fastener_damping.then(|| {
            push(
                nuisance::DAMPING_FACTOR_RANGE,
                "fastener damping factor".into(),
            )
        });
        let (mut speed, mut clock, mut mass, mut gains, mut offsets) =
            (vec![], vec![], vec![], vec![], vec![]);
        for (p, pd) in passes.iter().enumerate() {
            let wayside = pd
                .sensors
                .iter()
                .zip(&pd.active)
                .filter(|(s, a)| **a && s.quantity.is_wayside())
                .count();
            speed.push(
                sw.speed
                    .then(|| push(nuisance::SPEED_FACTOR_RANGE, format!("speed factor [{p}]"))),
            );
            clock.push((sw.clock && (wayside > 0 || on_board_clock)).then(|| {
                push(
                    nuisance::CLOCK_OFFSET_RANGE_S,
                    format!("clock offset [{p}]"),
                )
            }));
            mass.push(
                sw.carbody_mass
                    .then(|| push(nuisance::MASS_FACTOR_RANGE, format!("mass factor [{p}]"))),
            );
            let act: Vec<usize> = (0..pd.sensors.len()).filter(|&s| pd.active[s]).collect();
            gains.push(if sw.gains && act.len() >= 2 {
                let idx: Vec<usize> = (0..act.len() - 1)
                    .map(|j| push((-0.5, 0.5), format!("gain basis {j} [{p}]")))
                    .collect();
                Some((idx[0], act))
            } else {
                None
            });
            offsets.push(
                (0..pd.sensors.len())
                    .map(|s| {
                        (sw.offsets && pd.active[s]).then(|| {
                            push(
                                (f64::NEG_INFINITY, f64::INFINITY),
                                format!("offset[{}] [{p}]", pd.sensors[s].column),
                            )
                        })
                    })
                    .collect(),
            );
        }
        let n = bounds.len();
        Self {
            nc,
            stiffness,
            damping,
            speed,
            clock,
            mass,
            gains,
            offsets,
            n,
            bounds,
            names,
            support_damping: true,
        }
    }

    fn physics(&self, theta: &DVector<f64>, p: usize) -> PassPhysics {
        let get = |i: Option<usize>| i.map_or(1.0, |i| theta[i]);
        PassPhysics {
            speed_factor: get(self.speed[p]),
            mass_factor: get(self.mass[p]),
            stiffness_factor: get(self.stiffness),
            damping_factor: get(self.damping),
        }
    }

    /// Gain of each sensor of pass `p`.
    fn gains_of(&self, theta: &DVector<f64>, p: usize, n_sensors: usize) -> Vec<f64> {
        let mut g = vec![1.0; n_sensors];
        if let Some((first, act)) = &self.gains[p] {
            let b = helmert(act.len());
            let z = theta.rows(*first, act.len() - 1);
            let e = &b * z;
            for (k, &s) in act.iter().enumerate() {
                g[s] = 1.0 + e[k];
            }
        }
        g
    }
}

/// The scenario of a pass with the candidates' support `g` and the physical nuisances.
/// `g` scales each candidate's stiffness, and its damping too when `with_damping`.
fn pass_scenario(
    base: &Scenario,
    cands: &[Candidate],
    g: &[f64],
    ph: &PassPhysics,
    with_damping: bool,
) -> Scenario {
    let mut sc = nuisance::apply(base, ph);
    sc.track.failed_fasteners.clear();
    let tol = 1e-6 * sc.track.fastener_spacing_m;
    for (c, &gk) in cands.iter().zip(g) {
        let (bf, bd) = match sc
            .track
            .fastener_stiffness
            .iter()
            .position(|fs| (fs.x_m - c.x_m).abs() <= tol)
        {
            Some(i) => {
                let fs = sc.track.fastener_stiffness.remove(i);
                (fs.factor, fs.damping_factor)
            }
            None => (1.0, 1.0),
        };
        let s = (1.0 - gk).max(0.0);
        sc.track.fastener_stiffness.push(FastenerStiffness {
            x_m: c.x_m,
            factor: bf * s,
            damping_factor: if with_damping { bd * s } else { bd },
        });
    }
    sc
}

/// The support parameters of the Jacobian: the candidates' `g`, then the global stiffness
/// and damping factors when estimated.
fn support_params(
    sc: &Scenario,
    base: &Scenario,
    cands: &[Candidate],
    lay: &Layout,
    ph: &PassPhysics,
) -> Vec<SupportParam> {
    let tol = 1e-6 * sc.track.fastener_spacing_m;
    let base_factor = |x: f64| {
        base.track
            .fastener_stiffness
            .iter()
            .find(|fs| (fs.x_m - x).abs() <= tol)
            .map_or((1.0, 1.0), |fs| (fs.factor, fs.damping_factor))
    };
    let mut out: Vec<SupportParam> = cands
        .iter()
        .map(|c| {
            let (bf, bd) = base_factor(c.x_m);
            SupportParam {
                terms: vec![FastenerTerm {
                    fastener: c.index,
                    dk_n_per_m: -bf * sc.track.fastener_stiffness_n_per_m,
                    dc_n_s_per_m: if lay.support_damping {
                        -bd * sc.track.fastener_damping_n_s_per_m
                    } else {
                        0.0
                    },
                }],
            }
        })
        .collect();
    if lay.stiffness.is_some() || lay.damping.is_some() {
        let rail = RailBeam::new(sc);
        if lay.stiffness.is_some() {
            out.push(SupportParam::stiffness_scale(&rail, ph.stiffness_factor));
        }
        if lay.damping.is_some() {
            out.push(SupportParam::damping_scale(&rail, ph.damping_factor));
        }
    }
    out
}

/// The model side of the field fit: predictions and Jacobians over the parameter vector.
struct FieldModel<'a> {
    /// The support parameters' fasteners: the candidates, then the guards.
    cands: &'a [Candidate],
    /// A black box that runs the passes (an FMU), or `None` for the in-process model with
    /// its sensitivities; with a black box the support columns are finite differences.
    runner: Option<&'a dyn ScenarioRunner>,
    passes: &'a [PassData],
    lay: &'a Layout,
    /// Fixed clock offsets of passes whose clock is not estimated, s.
    clock_fixed: Vec<f64>,
    n_rows: usize,
    /// (pass, sensor) of every row.
    row_sensor: Vec<(usize, usize)>,
    /// Factor on the rail mesh (1: the experiment's mesh; 2: the mesh-error check).
    refine: u32,
    /// How the sensitivities are truncated ([`FieldSettings::sensitivity_reach_m`] and
    /// [`FieldSettings::sensitivity_row_margin_m`]).
    trunc: Truncation,
    /// Parallel chunks of the support columns ([`Options::jacobian_chunks`]).
    chunks: Option<usize>,
    runs: AtomicU64,
    columns: AtomicU64,
}

/// Largest change of a support parameter (and of the global factors) over which a
/// Jacobian's support columns are reused.
const REUSE_SUPPORT: f64 = 0.05;

/// One run's outputs for a pass.
enum Task {
    Main(Vec<SupportParam>),
    Fd { which: usize, sign: f64 },
}

impl FieldModel<'_> {
    fn clock(&self, theta: &DVector<f64>, p: usize) -> f64 {
        self.lay.clock[p].map_or(self.clock_fixed[p], |i| theta[i])
    }

    /// Prediction (rows of every pass) and, if asked, the Jacobian `d pred / d theta`.
    /// Of the support columns (fasteners and the global stiffness and damping factors, the
    /// expensive ones) only those of `fresh` (parameter indices) are computed; the others
    /// are left at zero.
    // rows are addressed by (sensor, sample) arithmetic over several buffers
    #[allow(clippy::needless_range_loop)]
    fn eval(
        &self,
        theta: &DVector<f64>,
        want_jac: bool,
        fresh: &[usize],
    ) -> Result<(DVector<f64>, Option<DMatrix<f64>>), IdentifyError> {
        let lay = self.lay;
        let g: Vec<f64> = theta.rows(0, lay.nc).iter().copied().collect();
        let mut pred = DVector::zeros(self.n_rows);
        let mut jac = want_jac.then(|| DMatrix::zeros(self.n_rows, lay.n));
        for (p, pd) in self.passes.iter().enumerate() {
            let err = |source| IdentifyError::Forward {
                experiment: p,
                source,
            };
            let ph = lay.physics(theta, p);
            let base = &pd.scenario;
            let mut sc = pass_scenario(base, self.cands, &g, &ph, lay.support_damping);
            sc.track.elements_per_spacing *= self.refine;
            let dt = sc.run.dt_s;
            let tau = self.clock(theta, p);
            let nu = pd.times_s.len();
            let mut tm = Vec::with_capacity(3 * nu);
            for d in [0.0, dt, -dt] {
                tm.extend(pd.times_s.iter().map(|t| t + tau + d));
            }
            let contrib = contributions(&tm, dt);
            let mut tasks: Vec<Task> = Vec::new();
            // the support parameters asked for, and their columns in the Jacobian
            let (dests, support): (Vec<usize>, Vec<SupportParam>) =
                if want_jac && !fresh.is_empty() && self.runner.is_none() {
                    self.support_indices()
                        .into_iter()
                        .zip(support_params(&sc, base, self.cands, lay, &ph))
                        .filter(|(i, _)| fresh.contains(i))
                        .unzip()
                } else {
                    (Vec::new(), Vec::new())
                };
            let m = support.len();
            if m == 0 {
                tasks.push(Task::Main(Vec::new()));
            } else {
                let threads = self
                    .chunks
                    .unwrap_or_else(rayon::current_num_threads)
                    .max(1);
                let chunk = m.div_ceil(threads).max(MIN_CHUNK);
                for c in support.chunks(chunk) {
                    tasks.push(Task::Main(c.to_vec()));
                }
            }
            if want_jac {
                for (which, idx) in [(0usize, lay.speed[p]), (1, lay.mass[p])] {
                    if idx.is_some() {
                        tasks.push(Task::Fd { which, sign: 1.0 });
                        tasks.push(Task::Fd { which, sign: -1.0 });
                    }
                }
            }
            let results: Vec<(Vec<f64>, Vec<f64>)> = tasks
                .par_iter()
                .enumerate()
                .map(|(ti, t)| match t {
                    Task::Main(_) if self.runner.is_some() => {
                        self.runs.fetch_add(1, Ordering::Relaxed);
                        let r = self.runner.expect("checked");
                        Ok((r.run_scenario(p, &sc, &tm)?, Vec::new()))
                    }
                    Task::Main(cols) => {
                        self.runs.fetch_add(1, Ordering::Relaxed);
                        self.columns.fetch_add(cols.len() as u64, Ordering::Relaxed);
                        // the first task gives the prediction; the others stop once their
                        // columns are out of the vehicle's reach
                        sample_run_reach(
                            &sc,
                            &pd.sensors,
                            3 * nu,
                            &contrib,
                            Columns::Support(cols),
                            self.trunc,
                            ti == 0,
                        )
                        .map_err(err)
                    }
                    Task::Fd { which, sign } => {
                        self.runs.fetch_add(1, Ordering::Relaxed);
                        let mut q = ph;
                        if *which == 0 {
                            q.speed_factor *= 1.0 + sign * FD_SPEED;
                        } else {
                            q.mass_factor *= 1.0 + sign * FD_MASS;
                        }
                        let mut s2 = pass_scenario(base, self.cands, &g, &q, lay.support_damping);
                        s2.track.elements_per_spacing *= self.refine;
                        let tm1: Vec<f64> = pd.times_s.iter().map(|t| t + tau).collect();
                        match self.runner {
                            Some(r) => Ok((r.run_scenario(p, &s2, &tm1)?, Vec::new())),
                            None => sample_run(
                                &s2,
                                &pd.sensors,
                                nu,
                                &contributions(&tm1, dt),
                                Columns::Support(&[]),
                            )
                            .map_err(err),
                        }
                    }
                })
                .collect::<Result<_, IdentifyError>>()?;
            let y = &results[0].0;
            let gains = lay.gains_of(theta, p, pd.sensors.len());
            let ns3 = 3 * nu;
            for s in 0..pd.sensors.len() {
                let off = lay.offsets[p][s].map_or(0.0, |i| theta[i]);
                for j in 0..nu {
                    let row = pd.offset + s * nu + j;
                    pred[row] = gains[s] * y[s * ns3 + j] + off;
                }
            }
            let Some(jac) = jac.as_mut() else { continue };
            // support columns (chunks in order)
            let mut col = 0;
            let mut fd = Vec::new();
            for (t, (_, jr)) in tasks.iter().zip(&results) {
                match t {
                    Task::Main(cols) => {
                        let mc = cols.len();
                        for s in 0..pd.sensors.len() {
                            for j in 0..nu {
                                let row = pd.offset + s * nu + j;
                                let src = (s * ns3 + j) * mc;
                                for k in 0..mc {
                                    jac[(row, dests[col + k])] = gains[s] * jr[src + k];
                                }
                            }
                        }
                        col += mc;
                    }
                    Task::Fd { .. } => fd.push(t),
                }
            }
            let n_main = tasks.iter().filter(|t| matches!(t, Task::Main(_))).count();
            // finite differences of speed and mass
            let mut k = n_main;
            for (which, idx) in [(0usize, lay.speed[p]), (1, lay.mass[p])] {
                let Some(i) = idx else { continue };
                let (up, down) = (&results[k].0, &results[k + 1].0);
                k += 2;
                let base_v = if which == 0 {
                    ph.speed_factor
                } else {
                    ph.mass_factor
                };
                let h = 2.0 * base_v * if which == 0 { FD_SPEED } else { FD_MASS };
                for s in 0..pd.sensors.len() {
                    for j in 0..nu {
                        let row = pd.offset + s * nu + j;
                        jac[(row, i)] = gains[s] * (up[s * nu + j] - down[s * nu + j]) / h;
                    }
                }
            }
            // clock: the model's time derivative
            if let Some(i) = lay.clock[p] {
                for s in 0..pd.sensors.len() {
                    for j in 0..nu {
                        let row = pd.offset + s * nu + j;
                        let d = (y[s * ns3 + nu + j] - y[s * ns3 + 2 * nu + j]) / (2.0 * dt);
                        jac[(row, i)] = gains[s] * d;
                    }
                }
            }
            // gains (basis) and offsets
            if let Some((first, act)) = &lay.gains[p] {
                let b = helmert(act.len());
                for (a, &s) in act.iter().enumerate() {
                    for j in 0..nu {
                        let row = pd.offset + s * nu + j;
                        for q in 0..act.len() - 1 {
                            jac[(row, first + q)] = b[(a, q)] * y[s * ns3 + j];
                        }
                    }
                }
            }
            for s in 0..pd.sensors.len() {
                if let Some(i) = lay.offsets[p][s] {
                    for j in 0..nu {
                        jac[(pd.offset + s * nu + j, i)] = 1.0;
                    }
                }
            }
        }
        // a black box: the support columns by forward differences, the runs in parallel
        if let (Some(jac), true) = (jac.as_mut(), self.runner.is_some()) {
            let sup = fresh;
            let cols: Vec<DVector<f64>> = sup
                .par_iter()
                .map(|&i| {
                    let mut t = theta.clone();
                    let h = if t[i] + FD_SUPPORT <= lay.bounds[i].1 {
                        FD_SUPPORT
                    } else {
                        -FD_SUPPORT
                    };
                    t[i] += h;
                    let (up, _) = self.eval(&t, false, &[])?;
                    Ok((up - &pred) / h)
                })
                .collect::<Result<_, IdentifyError>>()?;
            for (&i, c) in sup.iter().zip(&cols) {
                jac.set_column(i, c);
            }
        }
        Ok((pred, jac))
    }
}

/// Forward-difference step of a support parameter (and of the global stiffness and damping
/// factors) with a black-box model.
const FD_SUPPORT: f64 = 1e-3;

/// One evaluation: (theta, prediction, Jacobian if computed).
type Evaluation = (DVector<f64>, DVector<f64>, Option<DMatrix<f64>>);

/// Gaussian priors: `(index, mean, sd)`.
type Priors = Vec<(usize, f64, f64)>;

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

impl FieldModel<'_> {
    /// Indices of the support columns.
    fn support_indices(&self) -> Vec<usize> {
        (0..self.lay.nc)
            .chain(self.lay.stiffness)
            .chain(self.lay.damping)
            .collect()
    }

    /// The Jacobian at `theta`, its support columns reused from `frozen` where close.
    ///
    /// `frozen` holds a Jacobian and, per parameter, the value at which the columns near it
    /// were last computed. A support column is refreshed when a support parameter within
    /// [`REFRESH_REACH`] fastener spacings of its fastener (itself included) has moved by
    /// more than [`REUSE_SUPPORT`] since (a fastener's sensitivity depends on its own
    /// support and its neighbours', hardly on far ones); the global stiffness and damping
    /// columns whenever any is. The reused columns are rescaled by the change of the gains.
    fn jacobian_reusing(
        &self,
        theta: &DVector<f64>,
        frozen: &RefCell<Option<(DVector<f64>, DMatrix<f64>)>>,
    ) -> Result<(DVector<f64>, DMatrix<f64>), IdentifyError> {
        let sup = self.support_indices();
        let fresh: Vec<usize> = match frozen.borrow().as_ref() {
            None => sup.clone(),
            Some((t0, _)) => {
                let moved: Vec<usize> = (0..self.lay.nc)
                    .filter(|&i| (t0[i] - theta[i]).abs() > REUSE_SUPPORT)
                    .collect();
                let globals_moved = sup[self.lay.nc..].iter().any(|&i| {
                    let reuse = if Some(i) == self.lay.damping {
                        REUSE_DAMPING
                    } else {
                        REUSE_SUPPORT
                    };
                    (t0[i] - theta[i]).abs() > reuse
                });
                if globals_moved || moved.len() * 4 > self.lay.nc {
                    sup.clone()
                } else if moved.is_empty() {
                    Vec::new()
                } else {
                    let reach = REFRESH_REACH * self.spacing_m() * (1.0 + 1e-9);
                    let mut f: Vec<usize> = (0..self.lay.nc)
                        .filter(|&k| {
                            moved
                                .iter()
                                .any(|&i| (self.cands[i].x_m - self.cands[k].x_m).abs() <= reach)
                        })
                        .collect();
                    f.extend(&sup[self.lay.nc..]);
                    f
                }
            }
        };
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

    /// The fastener spacing, m.
    fn spacing_m(&self) -> f64 {
        self.passes
            .first()
            .map_or(1.0, |pd| pd.scenario.track.fastener_spacing_m)
    }
}

/// Largest change of the global damping factor over which the support columns are reused:
/// the fasteners' damping forces are small beside their spring forces at the frequencies
/// of a pass (`c omega / k` = 0.04 at 60 rad/s, 0.14 at the sleeper-passing 36 Hz on the
/// paper's track), so a 30 % change of the damping moves the columns by 1-4 % (the solver
/// checks every step's cost; the columns only steer).
const REUSE_DAMPING: f64 = 0.3;

/// How far (in fastener spacings) a support parameter's move makes the sensitivity columns
/// of its neighbours stale.
const REFRESH_REACH: f64 = 2.0;

impl FieldProblem<'_, '_> {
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

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Noise standard deviation from the data alone: the median absolute second difference
/// (`y[i-1] - 2 y[i] + y[i+1]` has variance `6 sigma^2` for white noise), robust to spikes
/// and hardly touched by a signal that is smooth at the sampling rate.
pub fn noise_from_data(values: &[f64], present: &[bool]) -> f64 {
    let mut d: Vec<f64> = (1..values.len().saturating_sub(1))
        .filter(|&i| present[i - 1] && present[i] && present[i + 1])
        .map(|i| (values[i - 1] - 2.0 * values[i] + values[i + 1]).abs())
        .collect();
    1.4826 * median(&mut d) / 6f64.sqrt()
}

/// Integrated autocorrelation time of a residual (1 for white noise), summed up to the first
/// lag whose autocorrelation falls below 0.05 (at most 500 lags).
fn correlation_time(r: &[f64]) -> f64 {
    let n = r.len();
    if n < 4 {
        return 1.0;
    }
    let mean = r.iter().sum::<f64>() / n as f64;
    let var: f64 = r.iter().map(|v| (v - mean).powi(2)).sum::<f64>();
    if var <= 0.0 {
        return 1.0;
    }
    let mut tau = 1.0;
    for lag in 1..n.min(500) {
        let c: f64 = (0..n - lag)
            .map(|i| (r[i] - mean) * (r[i + lag] - mean))
            .sum::<f64>()
            / var;
        if c < 0.05 {
            break;
        }
        tau += 2.0 * c;
    }
    tau
}

/// Normalised cross-correlations `sum a[i] b[i - l] / (|a| |b|)` for the integer lags `l`
/// of `lags`.
fn lag_correlations(a: &[f64], b: &[f64], lags: std::ops::RangeInclusive<i64>) -> Vec<f64> {
    let n = a.len().min(b.len()) as i64;
    let na = a.iter().map(|v| v * v).sum::<f64>().sqrt();
    let nb = b.iter().map(|v| v * v).sum::<f64>().sqrt();
    lags.map(|l| {
        let mut s = 0.0;
        for i in 0.max(l)..n.min(n + l) {
            s += a[i as usize] * b[(i - l) as usize];
        }
        s / (na * nb).max(f64::MIN_POSITIVE)
    })
    .collect()
}

/// The largest of `ys` by `key`, its index refined by a parabola through it and its
/// neighbours: (fractional index, value).
fn parabolic_peak(ys: &[f64], key: impl Fn(f64) -> f64) -> (f64, f64) {
    let (ib, &yb) = ys
        .iter()
        .enumerate()
        .max_by(|x, y| key(*x.1).total_cmp(&key(*y.1)))
        .expect("at least one value");
    let mut frac = 0.0;
    if ib > 0 && ib + 1 < ys.len() {
        let (y0, y1, y2) = (ys[ib - 1], ys[ib], ys[ib + 1]);
        let den = y0 - 2.0 * y1 + y2;
        if den.abs() > 0.0 {
            frac = (0.5 * (y0 - y2) / den).clamp(-0.5, 0.5);
        }
    }
    (ib as f64 + frac, yb)
}

/// Lag (s) maximising the cross-correlation of `a` and `b` (both on a grid of step `h` s):
/// `a(t) ~ b(t - lag)`, within `max_lag_s`, with the normalised correlation there.
fn best_lag(a: &[f64], b: &[f64], h: f64, max_lag_s: f64) -> (f64, f64) {
    let lmax = (max_lag_s / h).round() as i64;
    let cs = lag_correlations(a, b, -lmax..=lmax);
    let (i, c) = parabolic_peak(&cs, f64::abs);
    ((i - lmax as f64) * h, c)
}

/// Windows of the record over which [`windowed_lag_start`] measures the lag.
const LAG_WINDOWS: usize = 4;

/// On board with a clock that is a position along the rail: the speed factor and the clock
/// offset (s) from the lag between the data `a` and the nominal run `b` (pairs per sensor,
/// de-meaned, on a grid of step `h` s, `a` zero where there are no data), measured in
/// [`LAG_WINDOWS`] windows of the recorded part within `max_lag_s` and summed over the
/// sensors. At recorder time `t` the data read what the nominal run (speed `v0`) reads at
/// model time `vf (t + c)`: the lag `t - vf (t + c)` is a straight line in `t`, fitted by
/// least squares. With the least correlation of the windows; `None` if there is too little
/// record.
fn windowed_lag_start(
    series: &[(Vec<f64>, Vec<f64>)],
    h: f64,
    max_lag_s: f64,
) -> Option<(f64, f64, f64)> {
    let n = series.iter().map(|(a, b)| a.len().min(b.len())).min()?;
    let (first, last) = series.iter().fold((n, 0), |(f, l), (a, _)| {
        let f2 = a[..n].iter().position(|v| *v != 0.0).unwrap_or(n);
        let l2 = a[..n].iter().rposition(|v| *v != 0.0).unwrap_or(0);
        (f.min(f2), l.max(l2))
    });
    let lmax = (max_lag_s / h).round() as i64;
    let width = (last + 1).saturating_sub(first) / LAG_WINDOWS;
    if width < 4 * lmax.max(1) as usize {
        return None;
    }
    let mut pts = Vec::new();
    let mut cmin = f64::INFINITY;
    for w in 0..LAG_WINDOWS {
        let r = first + w * width..first + (w + 1) * width;
        let mut cs = vec![0.0; (2 * lmax + 1) as usize];
        for (a, b) in series {
            for (acc, c) in
                cs.iter_mut()
                    .zip(lag_correlations(&a[r.clone()], &b[r.clone()], -lmax..=lmax))
            {
                *acc += c / series.len() as f64;
            }
        }
        let (i, c) = parabolic_peak(&cs, |v| v);
        cmin = cmin.min(c);
        let t_mid = (r.start + r.end) as f64 * 0.5 * h;
        pts.push((t_mid, (i - lmax as f64) * h));
    }
    // lag = t - vf (t + c) = (1 - vf) t - vf c
    let k = pts.len() as f64;
    let tm = pts.iter().map(|p| p.0).sum::<f64>() / k;
    let lm = pts.iter().map(|p| p.1).sum::<f64>() / k;
    let stt: f64 = pts.iter().map(|p| (p.0 - tm).powi(2)).sum();
    let stl: f64 = pts.iter().map(|p| (p.0 - tm) * (p.1 - lm)).sum();
    let slope = stl / stt;
    let vf = 1.0 - slope;
    let c = -(lm - slope * tm) / vf;
    Some((vf, c, cmin))
}

/// On board: the speed (m/s) from the time a rear wheelset takes to reach where a front one
/// was. The same quantity on two wheelsets `d` apart reads the same fasteners (their healthy
/// scatter, failures, the sleeper ripple) `d / v` later. The signals, resampled at step `h`
/// and less their moving average over two sleeper periods, are cross-correlated (summed
/// over the quantities measured on two wheelsets) within half a sleeper period of `d /
/// v_guess` (the ripple repeats every sleeper period: `v_guess` must be within a few tenths
/// of a per cent, as the sleeper-passing frequency gives). `None` without such a pair.
fn wheelset_lag_speed(
    e: &crate::experiment::Experiment,
    active: &[bool],
    present: &[Vec<bool>],
    offsets_m: &[f64; 4],
    spacing_m: f64,
    v_guess: f64,
) -> Option<(f64, f64)> {
    let h = 1e-3;
    let (t0, t1) = (*e.times_s.first()?, *e.times_s.last()?);
    let n = ((t1 - t0) / h).floor() as usize + 1;
    let period = spacing_m / v_guess;
    let win = ((2.0 * period / h).round() as usize).max(1);
    let prepared = |s: usize| -> Vec<f64> {
        let y: Vec<f64> = (0..n)
            .map(|k| resample(&e.times_s, &e.values[s], &present[s], t0 + k as f64 * h))
            .collect();
        // less the centred moving average (a running sum)
        let mut cum = vec![0.0; n + 1];
        for k in 0..n {
            cum[k + 1] = cum[k] + y[k];
        }
        (0..n)
            .map(|k| {
                let (a, b) = (k.saturating_sub(win / 2), (k + win / 2 + 1).min(n));
                y[k] - (cum[b] - cum[a]) / (b - a) as f64
            })
            .collect()
    };
    let mut total: Option<(f64, Vec<f64>)> = None;
    let mut quantities: Vec<Quantity> = Vec::new();
    for sensor in &e.sensors {
        if !quantities.contains(&sensor.quantity) && !sensor.quantity.is_wayside() {
            quantities.push(sensor.quantity);
        }
    }
    for q in quantities {
        let on: Vec<(usize, usize)> = e
            .sensors
            .iter()
            .enumerate()
            .filter(|(s, sn)| active[*s] && sn.quantity == q)
            .filter_map(|(s, sn)| match sn.place {
                Place::Wheelset(w) => Some((s, w)),
                Place::Rail { .. } => None,
            })
            .collect();
        let front = on.iter().min_by_key(|x| x.1);
        let rear = on.iter().max_by_key(|x| x.1);
        let (Some(&(sf, wf)), Some(&(sr, wr))) = (front, rear) else {
            continue;
        };
        if wf == wr {
            continue;
        }
        let d = offsets_m[wf] - offsets_m[wr];
        let lag0 = d / v_guess / h;
        let half = 0.5 * period / h;
        let (lo, hi) = ((lag0 - half).floor() as i64, (lag0 + half).ceil() as i64);
        let cs = lag_correlations(&prepared(sr), &prepared(sf), lo..=hi);
        match &mut total {
            None => total = Some((d, cs)),
            Some((d0, acc)) if (*d0 - d).abs() < 1e-9 => {
                for (a, c) in acc.iter_mut().zip(&cs) {
                    *a += c;
                }
            }
            Some(_) => {}
        }
    }
    let (d, cs) = total?;
    let lag0 = d / v_guess / h;
    let lo = (lag0 - 0.5 * period / h).floor();
    let (i, c) = parabolic_peak(&cs, |v| v);
    let lag = (lo + i) * h;
    (lag > 0.0).then(|| (d / lag, c))
}

/// On board: where the speed of a pass starts from, from its record alone.
struct SpeedStart {
    /// The sleeper-passing frequency of the sensor that shows it best, Hz, and the speed it
    /// gives, m/s.
    sleeper_hz: f64,
    sleeper_m_s: f64,
    /// The speed refined by the front-to-rear wheelset delay, m/s, and the correlation
    /// there (if the delay gives one within 1 % of the sleeper speed).
    delay: Option<(f64, f64)>,
}

impl SpeedStart {
    /// The refined speed if there is one, else the sleeper speed, m/s.
    fn best_m_s(&self) -> f64 {
        self.delay.map_or(self.sleeper_m_s, |d| d.0)
    }
}

/// On board: the speed start of the pass `e` from the sensors `active` (their samples
/// `present`); `None` without an active sensor.
fn on_board_speed_start(
    e: &crate::experiment::Experiment,
    active: &[bool],
    present: &[Vec<bool>],
) -> Option<SpeedStart> {
    let sc = &e.scenario;
    let ls = sc.track.fastener_spacing_m;
    let v0 = sc.run.speed_m_s();
    let (f, _) = e
        .sensors
        .iter()
        .enumerate()
        .filter(|(s, _)| active[*s])
        .map(|(s, _)| sleeper_frequency(&e.times_s, &e.values[s], &present[s], v0 / ls))
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    let v = f * ls;
    let offs = sc.vehicle.wheelset_offsets_m();
    let delay = wheelset_lag_speed(e, active, present, &offs, ls, v)
        .filter(|&(vr, c)| c > 0.0 && (vr / v - 1.0).abs() < 0.01);
    Some(SpeedStart {
        sleeper_hz: f,
        sleeper_m_s: v,
        delay,
    })
}

/// On board: the speed (m/s) of the pass `e` from its record alone, as the field method
/// starts from it ([`on_board_speed_start`] over its on-board sensors); `None` without
/// on-board sensors.
pub(crate) fn on_board_speed_m_s(e: &crate::experiment::Experiment) -> Option<f64> {
    let present: Vec<Vec<bool>> = e
        .values
        .iter()
        .map(|v| v.iter().map(|x| x.is_finite()).collect())
        .collect();
    let active: Vec<bool> = e.sensors.iter().map(|s| !s.quantity.is_wayside()).collect();
    on_board_speed_start(e, &active, &present).map(|s| s.best_m_s())
}

/// The frequency (Hz) within +-5 % of `f0` at which the de-meaned signal has the most power
/// at it and its second and third harmonics (a scan in steps of 0.02 % of `f0`, refined by
/// a parabola), and that power relative to the signal's variance.
fn sleeper_frequency(t: &[f64], v: &[f64], present: &[bool], f0: f64) -> (f64, f64) {
    let pts: Vec<(f64, f64)> = t
        .iter()
        .zip(v)
        .zip(present)
        .filter(|(_, p)| **p)
        .map(|((t, v), _)| (*t, *v))
        .collect();
    let n = pts.len().max(1) as f64;
    let mean = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let var = pts.iter().map(|p| (p.1 - mean).powi(2)).sum::<f64>() / n;
    let power = |f: f64| {
        let w = 2.0 * std::f64::consts::PI * f;
        let (mut c, mut s) = (0.0, 0.0);
        for (t, y) in &pts {
            c += (y - mean) * (w * t).cos();
            s += (y - mean) * (w * t).sin();
        }
        (c * c + s * s) / (n * n)
    };
    let steps = 500;
    let fs: Vec<f64> = (0..=steps)
        .map(|k| f0 * (0.95 + 0.1 * k as f64 / steps as f64))
        .collect();
    // the ripple is rich in harmonics: their powers summed sharpen the peak
    let ps: Vec<f64> = fs
        .iter()
        .map(|&f| power(f) + power(2.0 * f) + power(3.0 * f))
        .collect();
    let (i, pb) = parabolic_peak(&ps, |v| v);
    let f = fs[0] + i * (fs[1] - fs[0]);
    (f, pb / var.max(f64::MIN_POSITIVE))
}

/// Linear interpolation of `(t, v)` (with `present`) at `tq`; 0 outside or at gaps.
fn resample(t: &[f64], v: &[f64], present: &[bool], tq: f64) -> f64 {
    if t.is_empty() || tq < t[0] || tq > t[t.len() - 1] {
        return 0.0;
    }
    let i = t.partition_point(|&x| x <= tq).saturating_sub(1);
    if i + 1 >= t.len() {
        return if present[i] { v[i] } else { 0.0 };
    }
    if !(present[i] && present[i + 1]) {
        return 0.0;
    }
    let w = (tq - t[i]) / (t[i + 1] - t[i]);
    v[i] * (1.0 - w) + v[i + 1] * w
}

/// The standard normal.
fn std_normal() -> Normal {
    Normal::new(0.0, 1.0).expect("unit normal")
}

/// The test of one fastener against the healthy population: `(z, P(failed))` from its
/// posterior mean `g` and variance `v` under the prior `N(0, tau^2)` (none if `no_prior`).
/// The data-only estimate `g_d = g / (v / v_d)` and variance `v_d` (`1/v_d = 1/v - 1/tau^2`)
/// give `z = g_d / sqrt(tau^2 + v_d)`; `P(failed)` weighs the healthy density `N(0, tau^2 +
/// v_d)` against a failure uniform in [0, 1] at the prior odds [`FAILURE_PRIOR`].
fn failure_test(normal: &Normal, g: f64, v: f64, tau: f64, no_prior: bool) -> (f64, f64) {
    let prior_prec = if no_prior { 0.0 } else { 1.0 / (tau * tau) };
    let pd_prec = (1.0 / v - prior_prec).max(1e-12);
    let gd = g / (v * pd_prec);
    let vd = 1.0 / pd_prec;
    let s = (tau * tau + vd).sqrt();
    let z = gd / s;
    let l1 = normal.cdf(z) - normal.cdf((gd - 1.0) / s);
    let l0 = normal.pdf(z) / s;
    let p = FAILURE_PRIOR * l1
        / (FAILURE_PRIOR * l1 + (1.0 - FAILURE_PRIOR) * l0).max(f64::MIN_POSITIVE);
    (z, p)
}

/// The prior standard deviation of parameter `i` in the last round (infinite: none).
fn cov_prior_sd(lay: &Layout, i: usize, tau_h: f64, failed: &[bool]) -> f64 {
    if i < lay.nc {
        return if failed[i] { f64::INFINITY } else { tau_h };
    }
    if Some(i) == lay.stiffness || Some(i) == lay.damping {
        return nuisance::GLOBAL_FACTOR_PRIOR_SD;
    }
    if lay
        .gains
        .iter()
        .flatten()
        .any(|(first, act)| i >= *first && i < first + act.len() - 1)
    {
        return nuisance::GAIN_PRIOR_SD;
    }
    f64::INFINITY
}

/// How far beside the search range a fastener still moves the fitted data: `pi / beta`, the
/// first zero of a Winkler beam's static deflection, with `beta = (k_f / (l_s 4 E I))^(1/4)`
/// (the fasteners smeared over their spacing), m. About 3.2 m on the paper's track.
pub(crate) fn guard_length_m(sc: &Scenario) -> f64 {
    let t = &sc.track;
    let ei = t.rail_youngs_modulus_pa * t.rail_second_moment_m4;
    let beta = (t.fastener_stiffness_n_per_m / t.fastener_spacing_m / (4.0 * ei)).powf(0.25);
    std::f64::consts::PI / beta
}

/// The guards: fasteners within [`guard_length_m`] beside the search range. Healthy fasteners
/// scatter there too, and a sensor near the range's ends sees them: fitted as members of the
/// healthy population (never tested, never reported as fasteners of the range), they keep
/// their scatter out of the candidates' estimates.
fn guard_fasteners(set: &ExperimentSet) -> Vec<Candidate> {
    let Some(sc) = set.experiments.first().map(|e| &e.scenario) else {
        return Vec::new();
    };
    let (Some(first), Some(last)) = (set.candidates.first(), set.candidates.last()) else {
        return Vec::new();
    };
    let (x0, x1) = (first.x_m, last.x_m);
    let reach = guard_length_m(sc);
    let tol = 1e-6 * sc.track.fastener_spacing_m;
    let rail = RailBeam::new(sc);
    rail.fasteners
        .iter()
        .enumerate()
        .filter(|(_, f)| {
            let outside = f.x_m < x0 - tol || f.x_m > x1 + tol;
            let near = f.x_m >= x0 - reach - tol && f.x_m <= x1 + reach + tol;
            outside && near && rail.u_dof(f.node).is_some()
        })
        .map(|(index, f)| Candidate { index, x_m: f.x_m })
        .collect()
}

/// `set` with the fit's rail refined to `on_board_elements_per_spacing` if it fits on-board
/// signals with the in-process model on a coarser rail, `None` otherwise.
fn on_board_mesh(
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

/// Identifies the fasteners of `set` with every nuisance of `settings`.
// rows are addressed by (sensor, sample) arithmetic over several buffers
#[allow(clippy::needless_range_loop)]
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
    let mut warnings = Vec::new();
    let mut flagged = Vec::new();
    let sw = settings.switches;
    let refined;
    let set = match on_board_mesh(set, settings, runner.is_some()) {
        Some(s) => {
            say(&format!(
                "on-board signals: the fit's rail has {} elements per fastener spacing (the file's {}; on-board signals are read between the nodes)",
                settings.on_board_elements_per_spacing,
                set.experiments[0].scenario.track.elements_per_spacing
            ));
            refined = s;
            &refined
        }
        None => set,
    };

    // 1. The passes: masks, noise from the data, a nominal run for the start values.
    let mut passes: Vec<PassData> = Vec::new();
    let mut clock0 = Vec::new();
    let mut speed0 = Vec::new();
    let mut init_runs = 0u64;
    for (p, e) in set.experiments.iter().enumerate() {
        let mut sc = e.scenario.clone();
        // the runs solve a moving window of rail only if the sensitivities do too
        sc.run.moving_window &= settings.sensitivity_row_margin_m.is_some();
        sc.track.failed_fasteners.clear();
        let present: Vec<Vec<bool>> = e
            .values
            .iter()
            .map(|v| v.iter().map(|x| x.is_finite()).collect())
            .collect();
        let noise_data: Vec<f64> = e
            .values
            .iter()
            .zip(&present)
            .map(|(v, pr)| noise_from_data(v, pr))
            .collect();
        // nominal run on a 1 ms grid over the whole run
        let dur = sc.run.n_steps() as f64 * sc.run.dt_s;
        let h = 1e-3;
        let grid: Vec<f64> = (0..=((dur / h).floor() as usize))
            .map(|k| k as f64 * h)
            .collect();
        let y0 = match runner {
            Some(r) => r.run_scenario(p, &sc, &grid)?,
            None => {
                sample_run(
                    &sc,
                    &e.sensors,
                    grid.len(),
                    &contributions(&grid, sc.run.dt_s),
                    Columns::Support(&[]),
                )
                .map_err(|source| IdentifyError::Forward {
                    experiment: p,
                    source,
                })?
                .0
            }
        };
        init_runs += 1;
        let ng = grid.len();
        let mut active = vec![true; e.sensors.len()];
        let mut lags = Vec::new();
        // on board: the de-meaned data and model on the grid, for the windowed lags
        let mut on_board_series: Vec<(Vec<f64>, Vec<f64>)> = Vec::new();
        for (s, sensor) in e.sensors.iter().enumerate() {
            let model: Vec<f64> = y0[s * ng..(s + 1) * ng].to_vec();
            let mut mm = model.clone();
            let model_med = median(&mut mm);
            let model_range = model
                .iter()
                .fold(0.0f64, |a, v| a.max((v - model_med).abs()));
            let mut vals: Vec<f64> = e.values[s]
                .iter()
                .zip(&present[s])
                .filter(|(_, p)| **p)
                .map(|(v, _)| *v)
                .collect();
            let n_present = vals.len();
            let med = median(&mut vals);
            let mut dev: Vec<f64> = vals.iter().map(|v| (v - med).abs()).collect();
            dev.sort_by(|a, b| a.total_cmp(b));
            let data_range = dev
                .get(((dev.len() as f64) * 0.995) as usize)
                .copied()
                .unwrap_or(0.0);
            if n_present < 10 || data_range < 0.1 * model_range.max(f64::MIN_POSITIVE) {
                active[s] = false;
                flagged.push(format!(
                    "{} (experiment {p}): dead: its signal ({data_range:.3e} {u}) is below a tenth of the model's ({model_range:.3e} {u}); left out",
                    sensor.column,
                    u = sensor.quantity.unit()
                ));
                continue;
            }
            // measured on the grid at recorder times, de-meaned
            let a: Vec<f64> = grid
                .iter()
                .map(|&t| {
                    let v = resample(&e.times_s, &e.values[s], &present[s], t);
                    if v == 0.0 {
                        0.0
                    } else {
                        v - med
                    }
                })
                .collect();
            let b: Vec<f64> = model.iter().map(|v| v - model_med).collect();
            let (lag, c) = best_lag(&a, &b, h, 0.45);
            if c < -0.5 {
                active[s] = false;
                flagged.push(format!(
                    "{} (experiment {p}): reversed: its correlation with the model is {c:.2} (a sign error in the wiring or the calibration?); left out",
                    sensor.column
                ));
                continue;
            }
            match sensor.place {
                Place::Rail { x_m } => lags.push((x_m, lag, c.abs())),
                Place::Wheelset(_) => on_board_series.push((a, b)),
            }
        }
        // speed and clock from the lags: lag = (x - x_eff)(1/v - 1/v0) - clock
        let v0 = sc.run.speed_m_s();
        let offs = sc.vehicle.wheelset_offsets_m();
        let x_eff = sc.run.x_front_start_m + offs.iter().sum::<f64>() / 4.0;
        let (mut vf, mut tau) = (1.0, 0.0);
        if lags.len() >= 2 && (sw.speed || sw.clock) {
            let n = lags.len() as f64;
            let xm = lags.iter().map(|l| l.0 - x_eff).sum::<f64>() / n;
            let lm = lags.iter().map(|l| l.1).sum::<f64>() / n;
            let sxx: f64 = lags.iter().map(|l| (l.0 - x_eff - xm).powi(2)).sum();
            let sxy: f64 = lags.iter().map(|l| (l.0 - x_eff - xm) * (l.1 - lm)).sum();
            let b = if sw.speed && sxx > 0.0 {
                sxy / sxx
            } else {
                0.0
            };
            let a = lm - b * xm;
            if sw.speed {
                vf = (1.0 / (1.0 / v0 + b)) / v0;
                vf = vf.clamp(
                    nuisance::SPEED_FACTOR_RANGE.0,
                    nuisance::SPEED_FACTOR_RANGE.1,
                );
            }
            if sw.clock {
                tau = (-a).clamp(
                    nuisance::CLOCK_OFFSET_RANGE_S.0,
                    nuisance::CLOCK_OFFSET_RANGE_S.1,
                );
            }
            say(&format!(
                "experiment {p}: start values from the axle passages: speed {:.3} km/h, clock offset {:.4} s",
                sc.run.speed_kmh * vf,
                tau
            ));
        } else if lags.is_empty() {
            if sw.clock && !settings.on_board_clock {
                warnings.push(format!(
                    "experiment {p}: clock offset not estimated: on-board signals alone cannot tell it from the position of the vehicle (0 s assumed: give position-referenced times)"
                ));
            }
            // on board: the speed from the sleeper-passing frequency v / l_s
            if let Some(start) = on_board_speed_start(e, &active, &present).filter(|_| sw.speed) {
                let range = nuisance::SPEED_FACTOR_RANGE;
                vf = (start.sleeper_m_s / v0).clamp(range.0, range.1);
                say(&format!(
                    "experiment {p}: start value from the sleeper-passing frequency {:.3} Hz: speed {:.3} km/h",
                    start.sleeper_hz,
                    sc.run.speed_kmh * vf
                ));
                // refined by the time between the front and the rear wheelset
                if let Some((v, c)) = start.delay {
                    let refined = v / v0;
                    if refined >= range.0 && refined <= range.1 {
                        vf = refined;
                        say(&format!(
                            "experiment {p}: refined by the front-to-rear wheelset delay (correlation {c:.2}): speed {:.3} km/h",
                            sc.run.speed_kmh * vf
                        ));
                    }
                }
            }
            // a clock that is a position along the rail: speed and clock from the drift of
            // the lag between the data and the nominal run along the record
            if settings.on_board_clock && (sw.speed || sw.clock) {
                let max_lag =
                    (0.45 * sc.track.fastener_spacing_m / v0).max(settings.on_board_lag_search_s);
                if let Some((vl, cl, cmin)) = windowed_lag_start(&on_board_series, h, max_lag) {
                    let vl = if sw.speed { vl } else { 1.0 };
                    // accepted near the speed the record gives (a lag of another sleeper
                    // would move the speed by a sleeper period over the record)
                    if cmin > 0.3 && (!sw.speed || (vl - vf).abs() < 3e-3) {
                        if sw.speed {
                            vf = vl.clamp(
                                nuisance::SPEED_FACTOR_RANGE.0,
                                nuisance::SPEED_FACTOR_RANGE.1,
                            );
                        }
                        if sw.clock {
                            tau = cl.clamp(
                                nuisance::CLOCK_OFFSET_RANGE_S.0,
                                nuisance::CLOCK_OFFSET_RANGE_S.1,
                            );
                        }
                        say(&format!(
                            "experiment {p}: start values from the lag to the nominal run along the record (least correlation {cmin:.2}): speed {:.3} km/h, clock offset {:.5} s",
                            sc.run.speed_kmh * vf,
                            tau
                        ));
                    }
                }
            }
        }
        // the samples inside the run
        let dur_v = dur / vf;
        let margin = 0.01 + 0.005 * dur_v;
        let keep: Vec<usize> = e
            .times_s
            .iter()
            .enumerate()
            .filter(|(_, &t)| t + tau >= 0.0 && t + tau <= dur_v - margin)
            .map(|(i, _)| i)
            .collect();
        if keep.len() < e.times_s.len() {
            warnings.push(format!(
                "experiment {p}: {} of {} samples lie outside the model run (recorder time + clock offset outside 0 .. {:.3} s): fitted the overlap, {} samples",
                e.times_s.len() - keep.len(),
                e.times_s.len(),
                dur_v - margin,
                keep.len()
            ));
        }
        let mut masked = Vec::new();
        let mut meas = Vec::new();
        let mut pres = Vec::new();
        for s in 0..e.sensors.len() {
            let m: Vec<f64> = keep
                .iter()
                .map(|&i| if present[s][i] { e.values[s][i] } else { 0.0 })
                .collect();
            let pr: Vec<bool> = keep.iter().map(|&i| present[s][i]).collect();
            let nm = present[s].iter().filter(|p| !**p).count();
            if nm > 0 {
                warnings.push(format!(
                    "experiment {p}, {}: {nm} of {} values missing (NaN or empty): masked",
                    e.sensors[s].column,
                    present[s].len()
                ));
            }
            masked.push(nm);
            meas.push(m);
            pres.push(pr);
        }
        if keep.is_empty() {
            return Err(IdentifyError::bad(
                &e.file,
                "time column",
                "no sample lies inside the model run: check the clock (times from the static start, s) and run.distance_m",
            ));
        }
        passes.push(PassData {
            scenario: sc,
            sensors: e.sensors.clone(),
            times_s: keep.iter().map(|&i| e.times_s[i]).collect(),
            keep,
            meas,
            present: pres,
            active,
            noise_data,
            masked,
            offset: 0,
        });
        clock0.push(tau);
        speed0.push(vf);
    }
    let mut n_rows = 0;
    for pd in &mut passes {
        pd.offset = n_rows;
        n_rows += pd.sensors.len() * pd.times_s.len();
    }
    if passes.iter().all(|p| p.active.iter().all(|a| !a)) {
        return Err(IdentifyError::Solver(format!(
            "every sensor was left out: {}",
            flagged.join("; ")
        )));
    }

    // 2. Parameters and start values.
    let mut cands = set.candidates.clone();
    let guards = guard_fasteners(set);
    if !guards.is_empty() {
        say(&format!(
            "{} guard fasteners beside the search range (within {:.2} m of it) fitted as healthy",
            guards.len(),
            guard_length_m(&set.experiments[0].scenario)
        ));
    }
    cands.extend(guards);
    let n_test = set.candidates.len();
    let mut lay = Layout::new(&cands, n_test, &passes, &sw, settings.on_board_clock);
    // a black box scales a fastener's stiffness only
    lay.support_damping = settings.support_damping && runner.is_none();
    let lay = lay;
    let mut theta = DVector::zeros(lay.n);
    for i in lay.stiffness.iter().chain(lay.damping.iter()) {
        theta[*i] = 1.0;
    }
    for p in 0..passes.len() {
        if let Some(i) = lay.speed[p] {
            theta[i] = speed0[p];
        }
        if let Some(i) = lay.clock[p] {
            theta[i] = clock0[p];
        }
        if let Some(i) = lay.mass[p] {
            theta[i] = 1.0;
        }
    }
    let model = FieldModel {
        cands: &cands,
        runner,
        passes: &passes,
        lay: &lay,
        clock_fixed: if sw.clock {
            vec![0.0; passes.len()]
        } else {
            clock0.clone()
        },
        n_rows,
        row_sensor: Vec::new(),
        refine: 1,
        trunc: Truncation {
            reach_m: settings.sensitivity_reach_m,
            row_margin_m: settings.sensitivity_row_margin_m,
        },
        chunks: opts.jacobian_chunks,
        runs: AtomicU64::new(init_runs),
        columns: AtomicU64::new(0),
    };
    let mut model = model;
    let mut measured = DVector::zeros(n_rows);
    let mut present = vec![false; n_rows];
    let mut sensor_of_row = vec![(0usize, 0usize); n_rows];
    for (p, pd) in passes.iter().enumerate() {
        let nu = pd.times_s.len();
        for s in 0..pd.sensors.len() {
            for j in 0..nu {
                let row = pd.offset + s * nu + j;
                measured[row] = pd.meas[s][j];
                present[row] = pd.present[s][j] && pd.active[s];
                sensor_of_row[row] = (p, s);
            }
        }
    }
    model.row_sensor = sensor_of_row.clone();
    let model = model;
    let frozen: RefCell<Option<(DVector<f64>, DMatrix<f64>)>> = RefCell::new(None);
    // per-sensor scale: the data's noise at first, at least 1e-6 of the signal's peak (noise-
    // free data would otherwise weigh infinitely)
    let mut sigma: Vec<Vec<f64>> = passes
        .iter()
        .map(|pd| {
            pd.noise_data
                .iter()
                .zip(&pd.meas)
                .map(|(&s, m)| {
                    let peak = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                    s.max(1e-6 * peak).max(f64::MIN_POSITIVE)
                })
                .collect()
        })
        .collect();
    let mut robust = vec![1.0; n_rows];
    let mut corr_time: Vec<Vec<f64>> = passes
        .iter()
        .map(|pd| vec![1.0; pd.sensors.len()])
        .collect();
    let weights_of = |sigma: &Vec<Vec<f64>>, robust: &[f64], corr: Option<&Vec<Vec<f64>>>| {
        DVector::from_fn(n_rows, |row, _| {
            if !present[row] {
                return 0.0;
            }
            let (p, s) = sensor_of_row[row];
            let c = corr.map_or(1.0, |c| c[p][s]);
            robust[row] / sigma[p][s] / c.sqrt()
        })
    };

    let nc = lay.nc;
    let normal = std_normal();
    let z_crit = normal.inverse_cdf(1.0 - settings.false_alarm_rate / n_test.max(1) as f64);
    let mut tau_h = TAU0;
    let mut failed: Vec<bool> = vec![false; nc];
    let mut rounds = 0;
    let mut iterations = 0;
    let mut last: Option<(DVector<f64>, DMatrix<f64>, DMatrix<f64>)>;
    // the mesh-error estimate subtracted from the data (deferred correction), and the model
    // on the finer mesh that gives it
    let mut mesh_dy: DVector<f64> = DVector::zeros(n_rows);
    let mut last_target: DVector<f64>;
    let fine = FieldModel {
        refine: settings.mesh_refine.max(2),
        runs: AtomicU64::new(0),
        columns: AtomicU64::new(0),
        row_sensor: model.row_sensor.clone(),
        clock_fixed: model.clock_fixed.clone(),
        ..model
    };
    let mesh_error =
        |theta: &DVector<f64>, pred: &DVector<f64>| -> Result<DVector<f64>, IdentifyError> {
            let (pred_r, _) = fine.eval(theta, false, &[])?;
            Ok(pred_r - pred)
        };
    let mut z_all = vec![0.0; nc];
    let mut pfail = vec![0.0; nc];
    loop {
        rounds += 1;
        let mut priors: Priors = Vec::new();
        for (k, f) in failed.iter().enumerate() {
            if !f {
                priors.push((k, 0.0, tau_h));
            }
        }
        for i in lay.stiffness.iter().chain(lay.damping.iter()) {
            priors.push((*i, 1.0, nuisance::GLOBAL_FACTOR_PRIOR_SD));
        }
        for (first, act) in lay.gains.iter().flatten() {
            for q in 0..act.len() - 1 {
                priors.push((first + q, 0.0, nuisance::GAIN_PRIOR_SD));
            }
        }
        let w = weights_of(&sigma, &robust, None);
        // the data less the mesh error estimated at the last round's parameters
        let target = &measured - &mesh_dy;
        last_target = target.clone();
        let problem = FieldProblem {
            model: &model,
            measured: &target,
            weights: &w,
            priors: &priors,
            cache: RefCell::new(None),
            frozen: RefCell::new(frozen.borrow_mut().take()),
        };
        say(&format!(
            "round {rounds}: fit of {} parameters ({} fasteners, healthy spread {tau_h:.3}, {} taken as failed)",
            lay.n,
            nc,
            failed.iter().filter(|f| **f).count()
        ));
        let mut solver = ProjectedLevenbergMarquardt::with_bounds(lay.bounds.clone());
        solver.cost_tolerance = 1e-5;
        let res = Executor::new(problem, solver)
            .configure(|s| {
                s.param(theta.clone())
                    .max_iters(opts.max_iterations.min(12))
            })
            .run()
            .map_err(|e| match e.downcast::<IdentifyError>() {
                Ok(ie) => ie,
                Err(e) => IdentifyError::Solver(e.to_string()),
            })?;
        let round_iters = res.state().get_iter();
        iterations += round_iters;
        theta =
            best_param(res.state()).ok_or_else(|| IdentifyError::Solver("no parameters".into()))?;
        if let Some(i) = theta.iter().position(|v| !v.is_finite()) {
            return Err(IdentifyError::Solver(format!(
                "round {rounds}: the fit gave a non-finite {} (check the data for constant or extreme columns)",
                lay.names[i]
            )));
        }
        let problem = res.problem.problem.expect("problem returned");
        // prediction and Jacobian at the optimum (support columns from within
        // REUSE_SUPPORT of it: the covariance and the test need them only to first order)
        *frozen.borrow_mut() = problem.frozen.borrow_mut().take();
        let (pred, jac) = model.jacobian_reusing(&theta, &frozen)?;
        // robust residual scale, Huber weights, correlation time per sensor
        let resid = &pred - &target;
        for (p, pd) in passes.iter().enumerate() {
            let nu = pd.times_s.len();
            for s in 0..pd.sensors.len() {
                if !pd.active[s] {
                    continue;
                }
                let rows: Vec<usize> = (0..nu)
                    .map(|j| pd.offset + s * nu + j)
                    .filter(|&r| present[r])
                    .collect();
                let mut ab: Vec<f64> = rows.iter().map(|&r| resid[r].abs()).collect();
                let peak = pd.meas[s].iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let scale = (1.4826 * median(&mut ab))
                    .max(1e-6 * pd.noise_data[s])
                    .max(1e-9 * peak)
                    .max(f64::MIN_POSITIVE);
                sigma[p][s] = scale;
                for &r in &rows {
                    let e = resid[r].abs() / scale;
                    robust[r] = if settings.huber > 0.0 && e > settings.huber {
                        settings.huber / e
                    } else {
                        1.0
                    };
                }
                let rr: Vec<f64> = rows.iter().map(|&r| resid[r] * robust[r]).collect();
                corr_time[p][s] = correlation_time(&rr);
            }
        }
        // information with the covariance weights, and the priors
        let wc = weights_of(&sigma, &robust, Some(&corr_time));
        let mut jw = jac.clone();
        for mut c in jw.column_iter_mut() {
            c.component_mul_assign(&wc);
        }
        let mut info = jw.tr_mul(&jw);
        for &(i, _, sd) in &priors {
            info[(i, i)] += 1.0 / (sd * sd);
        }
        let cov = info
            .clone()
            .cholesky()
            .map(|c| c.inverse())
            .or_else(|| info.clone().pseudo_inverse(1e-12).ok())
            .ok_or_else(|| IdentifyError::Solver("singular information matrix".into()))?;
        // the test and the spread
        let mut new_failed = vec![false; nc];
        let mut ss = 0.0;
        let mut n_eff = 0.0;
        let mut n_h = 0usize;
        for k in 0..n_test {
            let v = cov[(k, k)].max(f64::MIN_POSITIVE);
            let (z, p) = failure_test(&normal, theta[k], v, tau_h, failed[k]);
            z_all[k] = z;
            pfail[k] = p;
            new_failed[k] = z > z_crit;
            if !new_failed[k] && !failed[k] {
                ss += theta[k] * theta[k];
                // how well the data determine this one: 1 - var / tau^2 (MacKay)
                n_eff += (1.0 - v / (tau_h * tau_h)).max(0.0);
                n_h += 1;
            }
        }
        let new_tau = if n_h > 0 && n_eff > 0.5 {
            (ss / n_eff).sqrt().clamp(TAU_MIN, 1.0)
        } else {
            tau_h
        };
        let settled = new_failed == failed && (new_tau - tau_h).abs() <= 0.03 * tau_h;
        say(&format!(
            "round {rounds}: {round_iters} iterations, {} runs and {} sensitivity columns so far; {} failures at z > {z_crit:.2}, healthy spread {new_tau:.4}",
            model.runs.load(Ordering::Relaxed),
            model.columns.load(Ordering::Relaxed),
            new_failed.iter().filter(|f| **f).count()
        ));
        for (p, pd) in passes.iter().enumerate() {
            let ph = lay.physics(&theta, p);
            say(&format!(
                "round {rounds}, experiment {p}: speed {:.3} km/h, clock offset {:.5} s, car body {:.0} kg, fastener stiffness x {:.3}, damping x {:.3}",
                pd.scenario.run.speed_kmh * ph.speed_factor,
                model.clock(&theta, p),
                pd.scenario.vehicle.carbody_mass_kg * ph.mass_factor,
                ph.stiffness_factor,
                ph.damping_factor
            ));
        }
        let settled = if settings.mesh_check {
            let dy = mesh_error(&theta, &pred)?;
            let change = (&dy - &mesh_dy).amax() / dy.amax().max(f64::MIN_POSITIVE);
            say(&format!(
                "round {rounds}: mesh-error estimate (mesh twice as fine) changed by {:.1} %",
                100.0 * change
            ));
            mesh_dy = dy;
            settled && change < 0.05
        } else {
            settled
        };
        last = Some((pred, jac, cov));
        if settled || rounds >= settings.max_rounds {
            break;
        }
        failed = new_failed;
        tau_h = new_tau;
    }
    let (pred, jac, mut cov) = last.expect("one round at least");

    // 2b. Model-form error of the rail mesh (deferred correction): after each round the same
    // parameters on a mesh twice as fine give the difference `dy` of the predictions, and
    // the next round fits the data less `dy`. The part of `dy` that changed after the last
    // round is taken out by one Gauss-Newton step, `delta = H^-1 J^T W^2 (dy_now -
    // dy_used)`, and the square of that step is added to the variances.
    let mut mesh_shift = None;
    if settings.mesh_check {
        // the last round fitted the data less `mesh_dy_used`; the step removes the rest
        let dy_now = mesh_dy.clone();
        let dy_used = &measured - &last_target;
        let pred_r = &pred + &dy_now - &dy_used;
        let w = weights_of(&sigma, &robust, None);
        let mut jw = jac.clone();
        for mut c in jw.column_iter_mut() {
            c.component_mul_assign(&w);
        }
        let mut h = jw.tr_mul(&jw);
        for i in 0..lay.n {
            h[(i, i)] += 1.0 / (cov_prior_sd(&lay, i, tau_h, &failed)).powi(2);
        }
        let dr = (&pred_r - &pred).component_mul(&w);
        let rhs = jw.tr_mul(&dr);
        if let Some(ch) = h.cholesky() {
            let delta = ch.solve(&rhs);
            for i in 0..lay.n {
                let (lo, hi) = lay.bounds[i];
                theta[i] = (theta[i] - delta[i]).clamp(lo, hi);
                cov[(i, i)] += delta[i] * delta[i];
            }
            let worst = (0..n_test).map(|k| delta[k].abs()).fold(0.0, f64::max);
            mesh_shift = Some(worst);
            // the test again with the corrected estimates
            for k in 0..n_test {
                let v = cov[(k, k)].max(f64::MIN_POSITIVE);
                (z_all[k], pfail[k]) = failure_test(&normal, theta[k], v, tau_h, failed[k]);
            }
        }
    }

    // 3. The result.
    let ks = lay.stiffness.map_or(1.0, |i| theta[i]);
    let mut fasteners = Vec::with_capacity(n_test);
    let mut detections = Vec::new();
    for (k, c) in set.candidates.iter().enumerate() {
        let g = theta[k];
        let var_g = cov[(k, k)].max(0.0);
        // support = ks (1 - g): gradient (-ks, 1 - g) on (g, ks)
        let var_s = match lay.stiffness {
            Some(i) => {
                ks * ks * var_g + (1.0 - g).powi(2) * cov[(i, i)]
                    - 2.0 * ks * (1.0 - g) * cov[(k, i)]
            }
            None => var_g,
        };
        let est = FastenerEstimate {
            index: c.index,
            x_m: c.x_m,
            gamma: g,
            gamma_std: var_g.sqrt(),
            support: Some(ks * (1.0 - g)),
            support_std: Some(var_s.max(0.0).sqrt()),
            z: Some(z_all[k]),
            p_fail: Some(pfail[k]),
        };
        if z_all[k] > z_crit {
            detections.push(Detection {
                x_m: c.x_m,
                gamma: g,
                gamma_std: var_g.sqrt(),
            });
        }
        fasteners.push(est);
    }
    let mut nuisances = Vec::new();
    let sd = |i: usize| cov[(i, i)].max(0.0).sqrt();
    let sc0 = &set.experiments[0].scenario;
    if let Some(i) = lay.stiffness {
        let kf = sc0.track.fastener_stiffness_n_per_m;
        nuisances.push(NuisanceEstimate {
            name: "fastener_stiffness_n_per_m".into(),
            experiment: None,
            value: kf * theta[i],
            std: kf * sd(i),
            nominal: kf,
            unit: "N/m".into(),
        });
    }
    if let Some(i) = lay.damping {
        let cf = sc0.track.fastener_damping_n_s_per_m;
        nuisances.push(NuisanceEstimate {
            name: "fastener_damping_n_s_per_m".into(),
            experiment: None,
            value: cf * theta[i],
            std: cf * sd(i),
            nominal: cf,
            unit: "N s/m".into(),
        });
    }
    let mut sensors = Vec::new();
    for (p, pd) in passes.iter().enumerate() {
        let sc = &pd.scenario;
        if let Some(i) = lay.speed[p] {
            nuisances.push(NuisanceEstimate {
                name: "speed_kmh".into(),
                experiment: Some(p),
                value: sc.run.speed_kmh * theta[i],
                std: sc.run.speed_kmh * sd(i),
                nominal: sc.run.speed_kmh,
                unit: "km/h".into(),
            });
        }
        if let Some(i) = lay.clock[p] {
            nuisances.push(NuisanceEstimate {
                name: "clock_offset_s".into(),
                experiment: Some(p),
                value: theta[i],
                std: sd(i),
                nominal: 0.0,
                unit: "s".into(),
            });
        }
        if let Some(i) = lay.mass[p] {
            nuisances.push(NuisanceEstimate {
                name: "carbody_mass_kg".into(),
                experiment: Some(p),
                value: sc.vehicle.carbody_mass_kg * theta[i],
                std: sc.vehicle.carbody_mass_kg * sd(i),
                nominal: sc.vehicle.carbody_mass_kg,
                unit: "kg".into(),
            });
        }
        let gains = lay.gains_of(&theta, p, pd.sensors.len());
        let gain_sd: Vec<f64> = match &lay.gains[p] {
            Some((first, act)) => {
                let b = helmert(act.len());
                let q = act.len() - 1;
                let cz = DMatrix::from_fn(q, q, |a, c| cov[(first + a, first + c)]);
                let cg = &b * cz * b.transpose();
                let mut out = vec![0.0; pd.sensors.len()];
                for (a, &s) in act.iter().enumerate() {
                    out[s] = cg[(a, a)].max(0.0).sqrt();
                }
                out
            }
            None => vec![0.0; pd.sensors.len()],
        };
        let nu = pd.times_s.len();
        for (s, sensor) in pd.sensors.iter().enumerate() {
            if lay.gains[p].is_some() && pd.active[s] {
                nuisances.push(NuisanceEstimate {
                    name: format!("gain[{}]", sensor.column),
                    experiment: Some(p),
                    value: gains[s],
                    std: gain_sd[s],
                    nominal: 1.0,
                    unit: "1".into(),
                });
            }
            if let Some(i) = lay.offsets[p][s] {
                nuisances.push(NuisanceEstimate {
                    name: format!("offset[{}]", sensor.column),
                    experiment: Some(p),
                    value: theta[i],
                    std: sd(i),
                    nominal: 0.0,
                    unit: sensor.quantity.unit().into(),
                });
            }
            let rows: Vec<usize> = (0..nu)
                .map(|j| pd.offset + s * nu + j)
                .filter(|&r| present[r])
                .collect();
            let rms = if rows.is_empty() {
                0.0
            } else {
                (rows
                    .iter()
                    .map(|&r| (pred[r] - measured[r]).powi(2))
                    .sum::<f64>()
                    / rows.len() as f64)
                    .sqrt()
            };
            let down = rows.iter().filter(|&&r| robust[r] < 1.0).count();
            if down > 0 && down * 200 < rows.len().max(1) * 2 {
                // fewer than 1 % down-weighted: ordinary
            } else if down > 0 {
                warnings.push(format!(
                    "experiment {p}, {}: {down} of {} samples down-weighted as outliers (Huber, beyond {} sigma)",
                    sensor.column,
                    rows.len(),
                    settings.huber
                ));
            }
            sensors.push(SensorFit {
                experiment: p,
                column: sensor.column.clone(),
                quantity: sensor.quantity.name().into(),
                noise_sigma: sigma[p][s],
                noise_sigma_source: "robust residual".into(),
                residual_rms: rms,
                noise_sigma_data: Some(pd.noise_data[s]),
                misfit_ratio: Some(sigma[p][s] / pd.noise_data[s].max(f64::MIN_POSITIVE)),
                correlation_time: Some(corr_time[p][s]),
                masked: Some(pd.masked[s] + (set.experiments[p].times_s.len() - pd.keep.len())),
                downweighted: Some(down),
                used: Some(pd.active[s]),
            });
        }
    }
    // degeneracies among the nuisances
    let mut degeneracies = Vec::new();
    for i in nc..lay.n {
        for j in (i + 1)..lay.n {
            let r = cov[(i, j)] / (cov[(i, i)] * cov[(j, j)]).sqrt().max(f64::MIN_POSITIVE);
            if r.abs() > 0.9
                && !lay.names[i].starts_with("offset")
                && !lay.names[j].starts_with("offset")
            {
                degeneracies.push(format!(
                    "{} and {} are not separated by the data (correlation {r:.3}): their combination is what is determined",
                    lay.names[i], lay.names[j]
                ));
            }
        }
    }
    let n_used = present.iter().filter(|p| **p).count();
    let wfin = weights_of(&sigma, &robust, None);
    let r = (&pred - &measured).component_mul(&wfin);
    let residual_rms = (r.norm_squared() / n_used.max(1) as f64).sqrt();
    let fitted = {
        let mut f = DVector::zeros(set.n_values());
        let mut m = set.measured();
        let mut off = 0;
        for (p, e) in set.experiments.iter().enumerate() {
            let pd = &passes[p];
            let nt = e.times_s.len();
            let nu = pd.times_s.len();
            for s in 0..e.sensors.len() {
                for i in 0..nt {
                    f[off + s * nt + i] = f64::NAN;
                }
                for (j, &i) in pd.keep.iter().enumerate() {
                    f[off + s * nt + i] = pred[pd.offset + s * nu + j];
                }
            }
            off += e.sensors.len() * nt;
        }
        for v in m.iter_mut() {
            if !v.is_finite() {
                *v = f64::NAN;
            }
        }
        (f, m)
    };
    let report = FieldReport {
        nuisances,
        healthy_scatter: tau_h,
        false_alarm_rate: settings.false_alarm_rate,
        z_threshold: z_crit,
        rounds,
        flagged_sensors: flagged,
        degeneracies,
        warnings,
        mesh_correction_max: mesh_shift,
    };
    let result = IdentifyResult {
        fasteners,
        detections,
        residual_rms,
        forward_runs: model.runs.load(Ordering::Relaxed),
        iterations,
        wall_s: t0.elapsed().as_secs_f64(),
        method: crate::Method::Field,
        threshold: z_crit,
        sensitivity_columns: model.columns.load(Ordering::Relaxed),
        rounds,
        n_values: n_used,
        sensors,
        field: Some(report.clone()),
    };
    Ok((
        Identification {
            result,
            measured: fitted.1,
            fitted: fitted.0,
        },
        report,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::{Experiment, Sensor};
    use rand::{rngs::StdRng, SeedableRng};
    use rand_distr::Distribution;

    /// A signal along the track: a sleeper ripple of period `ls` plus a random fingerprint
    /// (the healthy scatter), read by a wheelset passing `x` at time `(x - x0) / v`.
    fn along(x: f64, ls: f64, bumps: &[(f64, f64)]) -> f64 {
        let ripple = (2.0 * std::f64::consts::PI * x / ls).cos();
        let print: f64 = bumps
            .iter()
            .map(|(xb, a)| a * (-((x - xb) / 0.3).powi(2)).exp())
            .sum();
        1.0 + 0.3 * ripple + print
    }

    /// The front-to-rear delay gives the speed that made the signals (constructed, not
    /// simulated), to 0.02 %, from a guess 0.4 % off, with the ripple (period 28 ms here)
    /// repeating far inside the +-3 % of a stated speed.
    #[test]
    fn wheelset_delay_gives_the_speed() {
        let (v, ls) = (22.6, 0.625);
        let offs = [0.0, -2.5, -15.7, -18.2];
        let mut rng = StdRng::seed_from_u64(3);
        let unit = rand_distr::Normal::new(0.0, 1.0).unwrap();
        let bumps: Vec<(f64, f64)> = (0..200)
            .map(|k| (k as f64 * ls, 0.1 * unit.sample(&mut rng)))
            .collect();
        let times: Vec<f64> = (0..3000).map(|k| k as f64 * 1e-3).collect();
        let sensor = |w: usize| Sensor {
            column: format!("w{w}"),
            quantity: Quantity::RailDeflectionUnderWheel,
            place: Place::Wheelset(w),
            noise_sigma: None,
        };
        let x_front0 = 30.0;
        let values: Vec<Vec<f64>> = [0usize, 3]
            .iter()
            .map(|&w| {
                times
                    .iter()
                    .map(|t| {
                        along(x_front0 + offs[w] + v * t, ls, &bumps) + 0.01 * unit.sample(&mut rng)
                    })
                    .collect()
            })
            .collect();
        let e = Experiment {
            scenario: Scenario::default(),
            sensors: vec![sensor(0), sensor(3)],
            times_s: times.clone(),
            values,
            file: "test.csv".into(),
            lines: Vec::new(),
            time_column: "time_s".into(),
        };
        let present = vec![vec![true; times.len()]; 2];
        let (got, c) =
            wheelset_lag_speed(&e, &[true, true], &present, &offs, ls, v * 1.004).unwrap();
        assert!((got / v - 1.0).abs() < 2e-4, "speed {got} m/s for {v}");
        assert!(c > 0.5, "correlation {c}");
        // one wheelset only: no estimate
        let e1 = Experiment {
            sensors: vec![sensor(0), sensor(0)],
            ..e
        };
        assert!(wheelset_lag_speed(&e1, &[true, true], &present, &offs, ls, v).is_none());
    }

    /// The parabola through a sampled peak finds its fractional position.
    #[test]
    fn parabolic_peak_of_a_sampled_parabola() {
        let ys: Vec<f64> = (0..9).map(|i| -(i as f64 - 4.3).powi(2)).collect();
        let (i, _) = parabolic_peak(&ys, |v| v);
        assert!((i - 4.3).abs() < 1e-12, "{i}");
    }
}
