//! The forward model: gamma of every candidate fastener -> the predicted measurements.
//!
//! [`ForwardModel`] is the only thing identification knows of the physics. Two kinds of model
//! implement it:
//! - [`InProcessModel`]: `railtwin-model` run in this process, with exact Jacobians from its
//!   forward sensitivities ([`railtwin_model::Sensitivities`]);
//! - a black box (an FMI 2.0 co-simulation FMU loaded by `railtwin-host`): implement
//!   [`ForwardModel::predict`] only (set each candidate's gamma parameter, run, read the
//!   outputs that the experiment's sensors name, sample them at the measurement times), and
//!   the default [`ForwardModel::predict_with_jacobian`] takes central finite differences,
//!   running the perturbed simulations in parallel.
//!
//! The prediction vector has the layout of the measurements: experiment by experiment,
//! sensor by sensor, sample by sample ([`ExperimentSet::measured`]).

use std::sync::atomic::{AtomicU64, Ordering};

use nalgebra::{DMatrix, DVector};
use railtwin_model::rail::RailPoint;
use railtwin_model::{
    FailedFastener, ModelError, Scenario, Sensitivities, Simulation, SupportParam,
};
use rayon::prelude::*;

use crate::error::IdentifyError;
use crate::experiment::{Candidate, ExperimentSet, Place, Quantity, Sensor};

/// Fewest sensitivity columns in one parallel chunk of [`InProcessModel`].
const MIN_CHUNK: usize = 4;

/// Finite-difference step on gamma of the black-box Jacobian.
pub const FD_STEP: f64 = 1e-3;

/// A model that predicts the measurements of an experiment set from the gammas of its
/// candidate fasteners.
pub trait ForwardModel: Sync {
    /// Number of parameters (the candidate fasteners, in order along the track).
    fn n_params(&self) -> usize;

    /// Length of the prediction vector.
    fn n_outputs(&self) -> usize;

    /// Predicted measurements for `gamma` (one value per parameter, each in [0, 1]).
    fn predict(&self, gamma: &[f64]) -> Result<DVector<f64>, IdentifyError>;

    /// Predicted measurements and the Jacobian `d prediction / d gamma_c` for the parameters
    /// `columns` (one Jacobian column each, in that order).
    ///
    /// The default is for black boxes: central differences with step [`FD_STEP`] (one-sided
    /// at the bounds 0 and 1), the perturbed runs in parallel.
    fn predict_with_jacobian(
        &self,
        gamma: &[f64],
        columns: &[usize],
    ) -> Result<(DVector<f64>, DMatrix<f64>), IdentifyError> {
        let base = self.predict(gamma)?;
        let cols: Vec<DVector<f64>> = columns
            .par_iter()
            .map(|&c| {
                let g = gamma[c];
                let (lo, hi) = ((g - FD_STEP).max(0.0), (g + FD_STEP).min(1.0));
                let at = |v: f64| {
                    let mut x = gamma.to_vec();
                    x[c] = v;
                    self.predict(&x)
                };
                let up = if hi > g { at(hi)? } else { base.clone() };
                let down = if lo < g { at(lo)? } else { base.clone() };
                Ok((up - down) / (hi - lo))
            })
            .collect::<Result<_, IdentifyError>>()?;
        let mut jac = DMatrix::zeros(base.len(), columns.len());
        for (j, c) in cols.iter().enumerate() {
            jac.set_column(j, c);
        }
        Ok((base, jac))
    }

    /// Forward simulations run so far (each pass of each experiment counts one).
    fn forward_runs(&self) -> u64;

    /// Sensitivity columns carried so far (0 for a black box).
    fn sensitivity_columns(&self) -> u64 {
        0
    }

    /// Whether this is the in-process model (which the field method runs itself).
    fn is_in_process(&self) -> bool {
        false
    }

    /// A black box that runs any scenario of a pass (the field method's nuisances and
    /// supports through the model's parameters), if it can.
    fn scenario_runner(&self) -> Option<&dyn ScenarioRunner> {
        None
    }
}

/// A black-box model that runs a pass with any scenario (speed, masses, fastener stiffness
/// and damping, per-fastener stiffness factors) and reads the pass's sensors: the field
/// method through an FMU, with finite-difference sensitivities.
pub trait ScenarioRunner: Sync {
    /// The sensors of experiment `pass` read at `times_s` (s from the static start, any
    /// order, repeats allowed): value of sensor `s` at `times_s[k]` in `[s * n + k]`.
    fn run_scenario(
        &self,
        pass: usize,
        sc: &Scenario,
        times_s: &[f64],
    ) -> Result<Vec<f64>, IdentifyError>;
}

/// One sample's share of the read-out at one step: `y(t_k) = sum w y(step)` (linear
/// interpolation between the steps around `t_k`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Contribution {
    step: u64,
    sample: usize,
    weight: f64,
}

#[derive(Debug, Clone)]
struct Pass {
    scenario: Scenario,
    sensors: Vec<Sensor>,
    n_samples: usize,
    contributions: Vec<Contribution>,
    /// Offset of this pass in the prediction vector.
    offset: usize,
}

/// The read-out of samples at `times_s` (s from the static start) by linear interpolation
/// between the steps of length `dt_s` around each, sorted by step.
pub(crate) fn contributions(times_s: &[f64], dt_s: f64) -> Vec<Contribution> {
    let mut out = Vec::with_capacity(2 * times_s.len());
    for (k, &t) in times_s.iter().enumerate() {
        let s = t.max(0.0) / dt_s;
        let n = s.floor();
        let w = s - n;
        let n = n as u64;
        if w <= 1e-9 {
            out.push(Contribution {
                step: n,
                sample: k,
                weight: 1.0,
            });
        } else if w >= 1.0 - 1e-9 {
            out.push(Contribution {
                step: n + 1,
                sample: k,
                weight: 1.0,
            });
        } else {
            out.push(Contribution {
                step: n,
                sample: k,
                weight: 1.0 - w,
            });
            out.push(Contribution {
                step: n + 1,
                sample: k,
                weight: w,
            });
        }
    }
    out.sort_by_key(|c| c.step);
    out
}

/// The parameters of the Jacobian columns of a run.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Columns<'a> {
    /// The invalidation factors of these fasteners (indices into the rail's fasteners).
    Gamma(&'a [usize]),
    /// General support parameters.
    Support(&'a [SupportParam]),
}

impl Columns<'_> {
    fn len(&self) -> usize {
        match self {
            Columns::Gamma(c) => c.len(),
            Columns::Support(c) => c.len(),
        }
    }
}

/// Runs `sc` from its static start and samples `sensors` as `contributions` say (`n_samples`
/// per sensor); with Jacobian `columns`, also the Jacobian rows (row-major, one value per
/// column per prediction). Returns (predictions, Jacobian).
pub(crate) fn sample_run(
    sc: &Scenario,
    sensors: &[Sensor],
    n_samples: usize,
    contributions: &[Contribution],
    columns: Columns,
) -> Result<(Vec<f64>, Vec<f64>), ModelError> {
    sample_run_reach(
        sc,
        sensors,
        n_samples,
        contributions,
        columns,
        Truncation::default(),
        true,
    )
}

/// How the sensitivities of a run are truncated (nothing by default: exact).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Truncation {
    /// Columns carried only within this distance of the vehicle, m
    /// ([`Sensitivities::set_reach`]).
    pub reach_m: Option<f64>,
    /// Rail rows carried only within this distance of the outer wheelsets, m
    /// ([`Sensitivities::set_row_window`]).
    pub row_margin_m: Option<f64>,
}

/// [`sample_run`] with truncated sensitivities; without `need_pred` the run stops once every
/// column is retired (the predictions are then incomplete, the Jacobian is not).
pub(crate) fn sample_run_reach(
    sc: &Scenario,
    sensors: &[Sensor],
    n_samples: usize,
    contributions: &[Contribution],
    columns: Columns,
    trunc: Truncation,
    need_pred: bool,
) -> Result<(Vec<f64>, Vec<f64>), ModelError> {
    let mut sim = Simulation::new(sc)?;
    let m = columns.len();
    let mut sens = match columns {
        _ if m == 0 => None,
        Columns::Gamma(idx) => Some(Sensitivities::new(&sim, idx)?),
        Columns::Support(sp) => Some(Sensitivities::of_support(&sim, sp)?),
    };
    if let Some(s) = sens.as_mut() {
        if let Some(r) = trunc.reach_m {
            s.set_reach(&sim, r);
        }
        if let Some(w) = trunc.row_margin_m {
            s.set_row_window(&sim, w)?;
        }
    }
    let points: Vec<Option<RailPoint>> = sensors
        .iter()
        .map(|s| match s.place {
            Place::Rail { x_m } => Some(sim.rail().locate(x_m)),
            Place::Wheelset(_) => None,
        })
        .collect();
    let ns = n_samples;
    let last_step = contributions.last().map_or(0, |c| c.step);
    let mut pred = vec![0.0; sensors.len() * ns];
    let mut jac = vec![0.0; sensors.len() * ns * m];
    let mut buf = vec![0.0; m];
    let mut ci = 0;
    for step in 0..=last_step {
        if !need_pred && sens.as_ref().is_some_and(|s| s.all_retired()) {
            break;
        }
        if step > 0 {
            sim.step()?;
            if let Some(s) = sens.as_mut() {
                s.step(&sim)?;
            }
        }
        while ci < contributions.len() && contributions[ci].step == step {
            let c = contributions[ci];
            for (si, sensor) in sensors.iter().enumerate() {
                let row = si * ns + c.sample;
                pred[row] += c.weight * read(&sim, sensor, points[si].as_ref());
                if let Some(s) = sens.as_ref() {
                    read_sens(s, sensor, points[si].as_ref(), &mut buf);
                    for (j, b) in jac[row * m..(row + 1) * m].iter_mut().zip(&buf) {
                        *j += c.weight * b;
                    }
                }
            }
            ci += 1;
        }
    }
    Ok((pred, jac))
}

/// `railtwin-model` in this process: exact Jacobians from forward sensitivities, parameter
/// chunks and experiments run in parallel (rayon).
#[derive(Debug)]
pub struct InProcessModel {
    passes: Vec<Pass>,
    candidates: Vec<Candidate>,
    n_outputs: usize,
    runs: AtomicU64,
    columns: AtomicU64,
}

impl InProcessModel {
    /// The model of an experiment set.
    pub fn new(set: &ExperimentSet) -> Self {
        let mut offset = 0;
        let passes = set
            .experiments
            .iter()
            .map(|e| {
                let contributions = contributions(&e.times_s, e.scenario.run.dt_s);
                let p = Pass {
                    scenario: e.scenario.clone(),
                    sensors: e.sensors.clone(),
                    n_samples: e.times_s.len(),
                    contributions,
                    offset,
                };
                offset += e.sensors.len() * e.times_s.len();
                p
            })
            .collect();
        Self {
            passes,
            candidates: set.candidates.clone(),
            n_outputs: offset,
            runs: AtomicU64::new(0),
            columns: AtomicU64::new(0),
        }
    }

    /// The pass's scenario with these gammas, on the whole rail (the sensitivities
    /// differentiate the whole-rail step, so the moving window is switched off).
    fn scenario_for(&self, pass: &Pass, gamma: &[f64]) -> Scenario {
        let mut sc = pass.scenario.clone();
        sc.run.moving_window = false;
        sc.track.failed_fasteners = self
            .candidates
            .iter()
            .zip(gamma)
            .filter(|(_, g)| **g > 0.0)
            .map(|(c, g)| FailedFastener {
                x_m: c.x_m,
                gamma: g.clamp(0.0, 1.0),
            })
            .collect();
        sc
    }

    /// Runs one pass; returns its predictions and, for `columns`, the Jacobian rows
    /// (row-major, `columns.len()` values per prediction).
    fn run_pass(
        &self,
        pass_index: usize,
        gamma: &[f64],
        columns: &[usize],
    ) -> Result<(Vec<f64>, Vec<f64>), IdentifyError> {
        let pass = &self.passes[pass_index];
        let err = |source| IdentifyError::Forward {
            experiment: pass_index,
            source,
        };
        let sc = self.scenario_for(pass, gamma);
        self.runs.fetch_add(1, Ordering::Relaxed);
        self.columns
            .fetch_add(columns.len() as u64, Ordering::Relaxed);
        let idx: Vec<usize> = columns.iter().map(|&c| self.candidates[c].index).collect();
        sample_run(
            &sc,
            &pass.sensors,
            pass.n_samples,
            &pass.contributions,
            Columns::Gamma(&idx),
        )
        .map_err(err)
    }
}

fn read(sim: &Simulation, s: &Sensor, point: Option<&RailPoint>) -> f64 {
    let st = sim.state();
    match (s.quantity, s.place) {
        (Quantity::RailDisplacement, _) => point.map_or(0.0, |p| p.interpolate(&st.rail_q)),
        (Quantity::RailAcceleration, _) => point.map_or(0.0, |p| p.interpolate(&st.rail_a)),
        (Quantity::ContactForce, Place::Wheelset(w)) => sim.contact_force_n()[w],
        (Quantity::WheelsetAcceleration, Place::Wheelset(w)) => {
            sim.vehicle_acceleration()[railtwin_model::vehicle::wheel_dof(w)]
        }
        (Quantity::RailDeflectionUnderWheel, Place::Wheelset(w)) => {
            sim.rail_displacement_under_wheels_m()[w]
        }
        _ => 0.0,
    }
}

fn read_sens(s: &Sensitivities, sensor: &Sensor, point: Option<&RailPoint>, out: &mut [f64]) {
    match (sensor.quantity, sensor.place, point) {
        (Quantity::RailDisplacement, _, Some(p)) => s.rail_displacement(p, out),
        (Quantity::RailAcceleration, _, Some(p)) => s.rail_acceleration(p, out),
        (Quantity::ContactForce, Place::Wheelset(w), _) => s.contact_force(w, out),
        (Quantity::WheelsetAcceleration, Place::Wheelset(w), _) => s.wheelset_acceleration(w, out),
        (Quantity::RailDeflectionUnderWheel, Place::Wheelset(w), _) => {
            s.rail_displacement_under_wheel(w, out)
        }
        _ => out.iter_mut().for_each(|v| *v = 0.0),
    }
}

impl ForwardModel for InProcessModel {
    fn n_params(&self) -> usize {
        self.candidates.len()
    }

    fn n_outputs(&self) -> usize {
        self.n_outputs
    }

    fn predict(&self, gamma: &[f64]) -> Result<DVector<f64>, IdentifyError> {
        let parts: Vec<(Vec<f64>, Vec<f64>)> = (0..self.passes.len())
            .into_par_iter()
            .map(|p| self.run_pass(p, gamma, &[]))
            .collect::<Result<_, _>>()?;
        let mut out = DVector::zeros(self.n_outputs);
        for (pass, (pred, _)) in self.passes.iter().zip(parts) {
            out.rows_mut(pass.offset, pred.len()).copy_from_slice(&pred);
        }
        Ok(out)
    }

    fn predict_with_jacobian(
        &self,
        gamma: &[f64],
        columns: &[usize],
    ) -> Result<(DVector<f64>, DMatrix<f64>), IdentifyError> {
        // Split the columns in as many chunks as there are threads; each chunk runs its own
        // simulation with its sensitivities (the primal is cheap beside them). A step of the
        // sensitivities has a fixed cost of about 12 columns' worth, so chunks hold at least
        // MIN_CHUNK columns: a few columns run as one chunk.
        let threads = rayon::current_num_threads().max(1);
        let chunk = columns.len().div_ceil(threads).max(MIN_CHUNK);
        let chunks: Vec<&[usize]> = if columns.is_empty() {
            vec![&[]]
        } else {
            columns.chunks(chunk).collect()
        };
        let tasks: Vec<(usize, usize)> = (0..self.passes.len())
            .flat_map(|p| (0..chunks.len()).map(move |c| (p, c)))
            .collect();
        let results: Vec<(Vec<f64>, Vec<f64>)> = tasks
            .par_iter()
            .map(|&(p, c)| self.run_pass(p, gamma, chunks[c]))
            .collect::<Result<_, _>>()?;
        let mut pred = DVector::zeros(self.n_outputs);
        let mut jac = DMatrix::zeros(self.n_outputs, columns.len());
        for (&(p, c), (y, j)) in tasks.iter().zip(&results) {
            let pass = &self.passes[p];
            if c == 0 {
                pred.rows_mut(pass.offset, y.len()).copy_from_slice(y);
            }
            let m = chunks[c].len();
            let col0 = c * chunk;
            for r in 0..y.len() {
                for k in 0..m {
                    jac[(pass.offset + r, col0 + k)] = j[r * m + k];
                }
            }
        }
        Ok((pred, jac))
    }

    fn forward_runs(&self) -> u64 {
        self.runs.load(Ordering::Relaxed)
    }

    fn sensitivity_columns(&self) -> u64 {
        self.columns.load(Ordering::Relaxed)
    }

    fn is_in_process(&self) -> bool {
        true
    }
}

impl ExperimentSet {
    /// The measured values in the layout of the predictions.
    pub fn measured(&self) -> DVector<f64> {
        let mut v = Vec::with_capacity(self.n_values());
        for e in &self.experiments {
            for s in &e.values {
                v.extend_from_slice(s);
            }
        }
        DVector::from_vec(v)
    }
}
