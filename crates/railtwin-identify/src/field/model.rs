//! The model side of the field fit ([`FieldModel`]): the prediction of every row and its
//! Jacobian over the parameter vector. A pass's scenario carries the candidates' support
//! and the physical nuisances ([`pass_scenario`]); its runs are split into tasks
//! ([`Task`]): the prediction with chunks of the support columns (exact sensitivities of
//! the in-process model), and central differences of the speed and the mass. The clock
//! column is the model's time derivative, the gains' and offsets' are analytic; with a
//! black box the support columns are forward differences.

use std::sync::atomic::{AtomicU64, Ordering};

use nalgebra::{DMatrix, DVector};
use railtwin_model::rail::RailBeam;
use railtwin_model::{
    FastenerStiffness, FastenerTerm, HatShape, ProfileHat, Scenario, SupportParam,
};
use rayon::prelude::*;

use crate::error::IdentifyError;
use crate::experiment::Candidate;
use crate::forward::{
    contributions, sample_run, sample_run_reach, Columns, ScenarioRunner, Truncation,
};
use crate::nuisance::{self, PassPhysics};
use crate::settings::FieldSettings;

use super::discrepancy::{Group, SensorTerm};
use super::layout::Layout;
use super::passes::{PassData, Prepared};

/// Least number of Jacobian columns per parallel chunk.
const MIN_CHUNK: usize = 4;
/// Relative central-difference step of the speed factor.
const FD_SPEED: f64 = 1e-4;
/// Relative central-difference step of the other factors of [`FdParam`].
const FD_FACTOR: f64 = 1e-3;
/// Central-difference step of the rail profile shift, m.
const FD_SHIFT_M: f64 = 1e-3;

/// The nuisances whose columns are central differences of whole runs.
#[derive(Debug, Clone, Copy, PartialEq)]
enum FdParam {
    Speed,
    Mass,
    Bending,
    WheelsetMass,
    Hertz,
    ProfileShift,
}

impl FdParam {
    /// Each one with its index in the parameter vector for pass `p` (`None`: not estimated).
    fn of_pass(lay: &Layout, p: usize) -> [(FdParam, Option<usize>); 6] {
        [
            (FdParam::Speed, lay.speed[p]),
            (FdParam::Mass, lay.mass[p]),
            (FdParam::Bending, lay.bending),
            (FdParam::WheelsetMass, lay.wheelset_mass[p]),
            (FdParam::Hertz, lay.hertz[p]),
            (FdParam::ProfileShift, lay.profile_shift[p]),
        ]
    }

    /// The factor in `ph`.
    fn factor(self, ph: &mut PassPhysics) -> &mut f64 {
        match self {
            FdParam::Speed => &mut ph.speed_factor,
            FdParam::Mass => &mut ph.mass_factor,
            FdParam::Bending => &mut ph.bending_factor,
            FdParam::WheelsetMass => &mut ph.wheelset_mass_factor,
            FdParam::Hertz => &mut ph.hertz_factor,
            FdParam::ProfileShift => &mut ph.profile_shift_m,
        }
    }

    /// The factor's value in `ph`.
    fn value(self, mut ph: PassPhysics) -> f64 {
        *self.factor(&mut ph)
    }

    /// Relative step of a factor.
    fn step(self) -> f64 {
        if self == FdParam::Speed {
            FD_SPEED
        } else {
            FD_FACTOR
        }
    }

    /// `ph` with the parameter stepped by `sign` times its step: relative for a factor,
    /// [`FD_SHIFT_M`] for the profile shift.
    fn stepped(self, mut ph: PassPhysics, sign: f64) -> PassPhysics {
        let v = self.factor(&mut ph);
        if self == FdParam::ProfileShift {
            *v += sign * FD_SHIFT_M;
        } else {
            *v *= 1.0 + sign * self.step();
        }
        ph
    }

    /// The distance between the two central-difference points at `ph`.
    fn span(self, ph: PassPhysics) -> f64 {
        if self == FdParam::ProfileShift {
            2.0 * FD_SHIFT_M
        } else {
            2.0 * self.value(ph) * self.step()
        }
    }
}
/// Forward-difference step of a support parameter (and of the global stiffness and damping
/// factors) with a black-box model.
const FD_SUPPORT: f64 = 1e-3;

/// The scenario of a pass with the candidates' support `g` and the physical nuisances.
/// `g` scales each candidate's stiffness, and its damping too when `with_damping`.
pub(super) fn pass_scenario(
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

/// Points per knot interval at which a correction on cubic B-splines is sampled in
/// [`correct_profile`]: read linearly between them, the correction is off by at most
/// `(1/32)^2` of its largest coefficient, 1e-3 of it (the profile's own cubic reading is
/// sampled at half this density, `railtwin_model::SPLINE_SAMPLES_PER_INTERVAL`).
const BSPLINE_SAMPLES_PER_INTERVAL: u32 = 32;

/// `sc`'s rail profile with the correction `sum_j c_j phi_j` added: at its points (a
/// generated profile's on the grid the model samples it) and at the correction's knots (the
/// hats' centres and the outer hats' ends), the sum of both; linear hats are linear
/// between these points, so the corrected profile is exact; cubic B-splines are sampled
/// [`BSPLINE_SAMPLES_PER_INTERVAL`] times between knots as well. The hats are those of a
/// [`super::layout::ProfileCorrection`]: evenly spaced, in order.
pub(super) fn correct_profile(sc: &mut Scenario, hats: &[ProfileHat], c: &[f64]) {
    let (x0, x1) = (sc.track.x_start_m, sc.track.x_end_m);
    let Some(irr) = sc.irregularity.as_mut() else {
        return;
    };
    let (Some(h0), Some(hn)) = (hats.first(), hats.last()) else {
        return;
    };
    let prof = irr.profile(x0, x1);
    let dx = h0.half_width_m;
    let correction = |x: f64| {
        // the hats whose reach covers x: those within two spacings
        let k = ((x - h0.x_m) / dx).floor();
        let mut v = 0.0;
        for j in [k - 1.0, k, k + 1.0, k + 2.0] {
            if j >= 0.0 && (j as usize) < hats.len() {
                v += c[j as usize] * hats[j as usize].at(x);
            }
        }
        v
    };
    let ends = [h0.x_m - h0.reach_m(), hn.x_m + hn.reach_m()];
    let per = match h0.shape {
        HatShape::Linear => 1,
        HatShape::CubicBSpline => BSPLINE_SAMPLES_PER_INTERVAL,
    };
    let n_knots = ((ends[1] - ends[0]) / dx).round() as u32;
    let knots = (0..=n_knots * per).map(|i| ends[0] + dx * f64::from(i) / f64::from(per));
    let mut xs: Vec<f64> = prof.x_m.iter().copied().chain(knots).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| (*a - *b).abs() <= 1e-9);
    irr.set_linear_points(
        xs.into_iter()
            .map(|x| [x, prof.at(x) + correction(x)])
            .collect(),
    );
}

/// The support parameters of the Jacobian of pass `p`: the candidates' `g`, then the global
/// stiffness and damping factors when estimated, then the hats of its profile correction.
fn support_params(
    sc: &Scenario,
    base: &Scenario,
    cands: &[Candidate],
    lay: &Layout,
    ph: &PassPhysics,
    p: usize,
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
                profile: None,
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
    if let Some(c) = &lay.profile[p] {
        out.extend(c.hats.iter().map(|h| SupportParam {
            terms: Vec::new(),
            profile: Some(*h),
        }));
    }
    out
}

/// The model side of the field fit: predictions and Jacobians over the parameter vector.
pub(super) struct FieldModel<'a> {
    /// The support parameters' fasteners: the candidates, then the guards.
    pub(super) cands: &'a [Candidate],
    /// A black box that runs the passes (an FMU), or `None` for the in-process model with
    /// its sensitivities; with a black box the support columns are finite differences.
    pub(super) runner: Option<&'a dyn ScenarioRunner>,
    pub(super) passes: &'a [PassData],
    pub(super) lay: &'a Layout,
    /// Fixed clock offsets of passes whose clock is not estimated, s.
    pub(super) clock_fixed: Vec<f64>,
    pub(super) n_rows: usize,
    /// (pass, sensor) of every row.
    pub(super) row_sensor: Vec<(usize, usize)>,
    /// Factor on the rail mesh (1: the experiment's mesh; 2: the mesh-error check).
    pub(super) refine: u32,
    /// How the sensitivities are truncated ([`crate::FieldSettings::sensitivity_reach_m`] and
    /// [`crate::FieldSettings::sensitivity_row_margin_m`]).
    pub(super) trunc: Truncation,
    /// Parallel chunks of the support columns ([`crate::Options::jacobian_chunks`]).
    pub(super) chunks: Option<usize>,
    pub(super) runs: AtomicU64,
    pub(super) columns: AtomicU64,
}

/// One run's outputs for a pass.
enum Task {
    /// The run with these support parameters' sensitivities (the first task's run gives
    /// the prediction).
    Main(Vec<SupportParam>),
    /// The run with one factor stepped by `sign` times its relative step.
    Fd { which: FdParam, sign: f64 },
}

/// Per task of a pass: the values (sensor by sensor) and the sensitivities.
type TaskOutputs = Vec<(Vec<f64>, Vec<f64>)>;

/// One pass's evaluation: its scenario at `theta` and the recorder times of its runs.
struct PassEval<'s> {
    p: usize,
    /// The parameter vector.
    theta: &'s DVector<f64>,
    pd: &'s PassData,
    ph: PassPhysics,
    g: &'s [f64],
    sc: Scenario,
    /// Fitted samples.
    nu: usize,
    /// Model time step, s.
    dt: f64,
    /// Clock offset, s.
    tau: f64,
    /// Model times of the samples, and of the samples `dt` later and earlier (for the
    /// clock's column), s.
    tm: Vec<f64>,
}

impl<'a> FieldModel<'a> {
    /// The model of `passes` with the parameters of `lay` (on the experiment's mesh).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn new(
        cands: &'a [Candidate],
        runner: Option<&'a dyn ScenarioRunner>,
        passes: &'a [PassData],
        lay: &'a Layout,
        clock_fixed: Vec<f64>,
        row_sensor: Vec<(usize, usize)>,
        trunc: Truncation,
        chunks: Option<usize>,
        runs: u64,
    ) -> Self {
        Self {
            cands,
            runner,
            passes,
            lay,
            clock_fixed,
            n_rows: row_sensor.len(),
            row_sensor,
            refine: 1,
            trunc,
            chunks,
            runs: AtomicU64::new(runs),
            columns: AtomicU64::new(0),
        }
    }

    /// The model of the prepared passes: the clock offsets fixed at their start values
    /// where not estimated, the sensitivities truncated as `settings` say, the support
    /// columns in `chunks` parallel chunks; the nominal runs of the preparation counted.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn of_settings(
        cands: &'a [Candidate],
        runner: Option<&'a dyn ScenarioRunner>,
        prep: &'a Prepared,
        lay: &'a Layout,
        row_sensor: Vec<(usize, usize)>,
        settings: &FieldSettings,
        chunks: Option<usize>,
    ) -> Self {
        let clock_fixed = if settings.switches.clock {
            vec![0.0; prep.passes.len()]
        } else {
            prep.clock0.clone()
        };
        let trunc = Truncation {
            reach_m: settings.sensitivity_reach_m,
            row_margin_m: settings.sensitivity_row_margin_m,
        };
        let passes = &prep.passes;
        let runs = prep.init_runs;
        Self::new(
            cands,
            runner,
            passes,
            lay,
            clock_fixed,
            row_sensor,
            trunc,
            chunks,
            runs,
        )
    }

    /// The same model on a rail mesh `refine` times finer (its own run counts).
    pub(super) fn refined(&self, refine: u32) -> FieldModel<'a> {
        FieldModel {
            refine,
            runs: AtomicU64::new(0),
            columns: AtomicU64::new(0),
            row_sensor: self.row_sensor.clone(),
            clock_fixed: self.clock_fixed.clone(),
            ..*self
        }
    }

    /// Forward runs so far.
    pub(super) fn runs(&self) -> u64 {
        self.runs.load(Ordering::Relaxed)
    }

    /// Sensitivity columns carried so far.
    pub(super) fn columns(&self) -> u64 {
        self.columns.load(Ordering::Relaxed)
    }

    /// The clock offset of pass `p` at `theta`, s.
    pub(super) fn clock(&self, theta: &DVector<f64>, p: usize) -> f64 {
        self.lay.clock[p].map_or(self.clock_fixed[p], |i| theta[i])
    }

    /// Indices of the support columns: the candidates, the global stiffness and damping,
    /// the profile corrections' hats (exact sensitivities, all of them).
    pub(super) fn support_indices(&self) -> Vec<usize> {
        let mut out = self.support_indices_of(None);
        for c in self.lay.profile.iter().flatten() {
            out.extend(c.indices());
        }
        out
    }

    /// The support columns of pass `p` (`None`: those every pass shares), in the order of
    /// [`support_params`].
    fn support_indices_of(&self, p: Option<usize>) -> Vec<usize> {
        let hats = p
            .and_then(|p| self.lay.profile[p].as_ref())
            .map(|c| c.indices());
        (0..self.lay.nc)
            .chain(self.lay.stiffness)
            .chain(self.lay.damping)
            .chain(hats.into_iter().flatten())
            .collect()
    }

    /// The fastener spacing, m.
    pub(super) fn spacing_m(&self) -> f64 {
        self.passes
            .first()
            .map_or(1.0, |pd| pd.scenario.track.fastener_spacing_m)
    }

    /// Prediction (rows of every pass) and, if asked, the Jacobian `d pred / d theta`.
    /// Of the support columns (fasteners and the global stiffness and damping factors, the
    /// expensive ones) only those of `fresh` (parameter indices) are computed; the others
    /// are left at zero.
    pub(super) fn eval(
        &self,
        theta: &DVector<f64>,
        want_jac: bool,
        fresh: &[usize],
    ) -> Result<(DVector<f64>, Option<DMatrix<f64>>), IdentifyError> {
        let lay = self.lay;
        let g: Vec<f64> = theta.rows(0, lay.nc).iter().copied().collect();
        let mut pred = DVector::zeros(self.n_rows);
        let mut jac = want_jac.then(|| DMatrix::zeros(self.n_rows, lay.n));
        for p in 0..self.passes.len() {
            let pe = self.pass_eval(theta, p, &g);
            let (dests, tasks) = self.tasks(&pe, want_jac, fresh);
            let results = self.run_tasks(&pe, &tasks)?;
            let y = &results[0].0;
            let gains = lay.gains_of(theta, p, pe.pd.sensors.len());
            self.write_prediction(&pe, y, &gains, theta, &mut pred);
            if let Some(jac) = jac.as_mut() {
                self.write_jacobian(&pe, &tasks, &results, &dests, &gains, jac);
            }
        }
        // a black box: the support columns by forward differences, the runs in parallel
        if let (Some(jac), true) = (jac.as_mut(), self.runner.is_some()) {
            self.black_box_support_columns(theta, fresh, &pred, jac)?;
        }
        Ok((pred, jac))
    }

    /// Pass `p`'s scenario at `theta` (support `g` of the candidates, the physical
    /// nuisances, the mesh refined) and the model times of its runs.
    fn pass_eval<'s>(&'s self, theta: &'s DVector<f64>, p: usize, g: &'s [f64]) -> PassEval<'s> {
        let lay = self.lay;
        let pd = &self.passes[p];
        let ph = lay.physics(theta, p);
        let mut sc = pass_scenario(&pd.scenario, self.cands, g, &ph, lay.support_damping);
        if let Some((hats, c)) = lay.profile_of(theta, p) {
            correct_profile(&mut sc, hats, &c);
        }
        sc.track.elements_per_spacing *= self.refine;
        let dt = sc.run.dt_s;
        let tau = self.clock(theta, p);
        let nu = pd.times_s.len();
        let mut tm = Vec::with_capacity(3 * nu);
        for d in [0.0, dt, -dt] {
            tm.extend(pd.times_s.iter().map(|t| t + tau + d));
        }
        PassEval {
            p,
            theta,
            pd,
            ph,
            g,
            sc,
            nu,
            dt,
            tau,
            tm,
        }
    }

    /// The runs of one pass: the prediction with the support columns of `fresh` in
    /// parallel chunks ([`crate::Options::jacobian_chunks`], at least [`MIN_CHUNK`]
    /// columns each; none with a black box), then the central differences of the speed and
    /// the mass if a Jacobian is asked for. With the Jacobian columns of the support tasks
    /// in order (`dests`).
    fn tasks(&self, pe: &PassEval, want_jac: bool, fresh: &[usize]) -> (Vec<usize>, Vec<Task>) {
        let lay = self.lay;
        let mut tasks: Vec<Task> = Vec::new();
        // the support parameters asked for, and their columns in the Jacobian
        let (dests, support): (Vec<usize>, Vec<SupportParam>) =
            if want_jac && !fresh.is_empty() && self.runner.is_none() {
                self.support_indices_of(Some(pe.p))
                    .into_iter()
                    .zip(support_params(
                        &pe.sc,
                        &pe.pd.scenario,
                        self.cands,
                        lay,
                        &pe.ph,
                        pe.p,
                    ))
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
            for (which, idx) in FdParam::of_pass(lay, pe.p) {
                if idx.is_some() {
                    tasks.push(Task::Fd { which, sign: 1.0 });
                    tasks.push(Task::Fd { which, sign: -1.0 });
                }
            }
        }
        (dests, tasks)
    }

    /// Runs the tasks of a pass in parallel: per task the values (sensor by sensor; the
    /// main tasks at the three time sets of [`PassEval::tm`]) and the sensitivities.
    fn run_tasks(&self, pe: &PassEval, tasks: &[Task]) -> Result<TaskOutputs, IdentifyError> {
        let (p, pd, nu, dt) = (pe.p, pe.pd, pe.nu, pe.dt);
        let err = |source| IdentifyError::Forward {
            experiment: p,
            source,
        };
        let contrib = contributions(&pe.tm, dt);
        tasks
            .par_iter()
            .enumerate()
            .map(|(ti, t)| match t {
                Task::Main(_) if self.runner.is_some() => {
                    self.runs.fetch_add(1, Ordering::Relaxed);
                    let r = self.runner.expect("checked");
                    Ok((r.run_scenario(p, &pe.sc, &pe.tm)?, Vec::new()))
                }
                Task::Main(cols) => {
                    self.runs.fetch_add(1, Ordering::Relaxed);
                    self.columns.fetch_add(cols.len() as u64, Ordering::Relaxed);
                    // the first task gives the prediction; the others stop once their
                    // columns are out of the vehicle's reach
                    sample_run_reach(
                        &pe.sc,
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
                    let q = which.stepped(pe.ph, *sign);
                    let mut s2 =
                        pass_scenario(&pd.scenario, self.cands, pe.g, &q, self.lay.support_damping);
                    if let Some((hats, c)) = self.lay.profile_of(pe.theta, p) {
                        correct_profile(&mut s2, hats, &c);
                    }
                    s2.track.elements_per_spacing *= self.refine;
                    let tm1: Vec<f64> = pd.times_s.iter().map(|t| t + pe.tau).collect();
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
            .collect::<Result<_, IdentifyError>>()
    }

    /// The discrepancy term of each sensor of a pass (`None`: in no group), at the samples'
    /// model times.
    fn discrepancy_terms<'s>(&'s self, pe: &PassEval) -> Vec<Option<SensorTerm<'s>>> {
        let v = pe.sc.run.speed_kmh / 3.6;
        (0..pe.pd.sensors.len())
            .map(|s| {
                SensorTerm::new(
                    &self.lay.discrepancy,
                    pe.p,
                    pe.pd,
                    &pe.sc,
                    s,
                    &pe.tm[..pe.nu],
                    v,
                )
            })
            .collect()
    }

    /// The values of discrepancy term `group` at `theta` over its sensors' fitted (present)
    /// samples, in the quantity's unit.
    pub(super) fn discrepancy_values(&self, theta: &DVector<f64>, group: &Group) -> Vec<f64> {
        let g: Vec<f64> = theta.rows(0, self.lay.nc).iter().copied().collect();
        let pe = self.pass_eval(theta, group.p, &g);
        let terms = self.discrepancy_terms(&pe);
        let mut out = Vec::new();
        for &s in &group.sensors {
            let Some(t) = &terms[s] else { continue };
            for j in 0..pe.nu {
                if pe.pd.present[s][j] {
                    out.push(t.value(theta, j).0);
                }
            }
        }
        out
    }

    /// The prediction of a pass's rows: `gain_s y_s(t + clock) + offset_s + delta_s(t)` from
    /// the main run's values `y` (`delta_s` the sensor's discrepancy term, if any).
    fn write_prediction(
        &self,
        pe: &PassEval,
        y: &[f64],
        gains: &[f64],
        theta: &DVector<f64>,
        pred: &mut DVector<f64>,
    ) {
        let (pd, nu) = (pe.pd, pe.nu);
        let ns3 = 3 * nu;
        let terms = self.discrepancy_terms(pe);
        for (s, gain) in gains.iter().enumerate() {
            let off = self.lay.offsets[pe.p][s].map_or(0.0, |i| theta[i]);
            for j in 0..nu {
                let row = pd.offset + s * nu + j;
                let d = terms[s].as_ref().map_or(0.0, |t| t.value(theta, j).0);
                pred[row] = gain * y[s * ns3 + j] + off + d;
            }
        }
    }

    /// A pass's rows of the Jacobian: the support columns of the main tasks (in order, to
    /// `dests`), the central differences of speed and mass, the clock (the model's time
    /// derivative), the gain basis and the offsets, the discrepancy terms (their basis, and
    /// their share of the clock's and the speed's columns: the term moves with the vehicle).
    // rows are addressed by (sensor, sample) arithmetic over several buffers
    #[allow(clippy::needless_range_loop)]
    fn write_jacobian(
        &self,
        pe: &PassEval,
        tasks: &[Task],
        results: &[(Vec<f64>, Vec<f64>)],
        dests: &[usize],
        gains: &[f64],
        jac: &mut DMatrix<f64>,
    ) {
        let (lay, p, pd, nu, dt, ph) = (self.lay, pe.p, pe.pd, pe.nu, pe.dt, pe.ph);
        let y = &results[0].0;
        let ns3 = 3 * nu;
        // support columns (chunks in order)
        let mut col = 0;
        for (t, (_, jr)) in tasks.iter().zip(results) {
            if let Task::Main(cols) = t {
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
        }
        let n_main = tasks.iter().filter(|t| matches!(t, Task::Main(_))).count();
        // central differences of the factors
        let mut k = n_main;
        for (which, idx) in FdParam::of_pass(lay, p) {
            let Some(i) = idx else { continue };
            let (up, down) = (&results[k].0, &results[k + 1].0);
            k += 2;
            let h = which.span(ph);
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
        if let Some(gb) = &lay.gains[p] {
            for (a, &s) in gb.act.iter().enumerate() {
                for j in 0..nu {
                    let row = pd.offset + s * nu + j;
                    for q in 0..gb.n_coef() {
                        jac[(row, gb.first + q)] = gb.basis[(a, q)] * y[s * ns3 + j];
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
        // discrepancy: d x / d clock = v, d x / d speed factor = (v / factor) t
        let v = pe.sc.run.speed_kmh / 3.6;
        for (s, term) in self.discrepancy_terms(pe).iter().enumerate() {
            let Some(term) = term else { continue };
            let theta = pe.theta;
            for j in 0..nu {
                let row = pd.offset + s * nu + j;
                for &(k, b, _) in &term.basis[j] {
                    jac[(row, term.group.first + k)] += b;
                }
                let (_, slope) = term.value(theta, j);
                if let Some(i) = lay.clock[p] {
                    jac[(row, i)] += slope * v;
                }
                if let Some(i) = lay.speed[p] {
                    jac[(row, i)] += slope * v / ph.speed_factor * pe.tm[j];
                }
            }
        }
    }

    /// A black box: the support columns of `fresh` by forward differences from `pred`
    /// (backward at an upper bound), the runs in parallel.
    fn black_box_support_columns(
        &self,
        theta: &DVector<f64>,
        fresh: &[usize],
        pred: &DVector<f64>,
        jac: &mut DMatrix<f64>,
    ) -> Result<(), IdentifyError> {
        let lay = self.lay;
        let cols: Vec<DVector<f64>> = fresh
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
                Ok((up - pred) / h)
            })
            .collect::<Result<_, IdentifyError>>()?;
        for (&i, c) in fresh.iter().zip(&cols) {
            jac.set_column(i, c);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::settings::ProfileBasis;

    /// A candidate's support scales its stiffness (and damping, if asked) on top of a factor
    /// the scenario already gives it; the scenario's failures are replaced by the supports.
    #[test]
    fn pass_scenario_scales_the_candidates_support() {
        let mut base = Scenario::default();
        let x: Vec<f64> = RailBeam::new(&base).fasteners[10..12]
            .iter()
            .map(|f| f.x_m)
            .collect();
        base.track.fastener_stiffness.push(FastenerStiffness {
            x_m: x[0],
            factor: 0.8,
            damping_factor: 0.9,
        });
        base.track
            .failed_fasteners
            .push(railtwin_model::FailedFastener {
                x_m: x[1],
                gamma: 1.0,
            });
        let cands: Vec<Candidate> = x
            .iter()
            .enumerate()
            .map(|(k, &x_m)| Candidate { index: 10 + k, x_m })
            .collect();
        let ph = PassPhysics::default();
        let get = |sc: &Scenario| -> Vec<(f64, f64, f64)> {
            let mut v: Vec<(f64, f64, f64)> = sc
                .track
                .fastener_stiffness
                .iter()
                .map(|f| (f.x_m, f.factor, f.damping_factor))
                .collect();
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            v
        };
        let sc = pass_scenario(&base, &cands, &[0.5, 1.5], &ph, true);
        assert!(sc.track.failed_fasteners.is_empty());
        assert_eq!(get(&sc), [(x[0], 0.4, 0.45), (x[1], 0.0, 0.0)]);
        let sc = pass_scenario(&base, &cands, &[-0.5, 0.25], &ph, false);
        assert_eq!(get(&sc), [(x[0], 0.8 * 1.5, 0.9), (x[1], 0.75, 1.0)]);
    }

    /// A corrected profile is the given one plus the hats' sum everywhere on the rail (not
    /// only at the points), for a profile given as points off the hats' grid and for a
    /// generated one: exactly with linear hats; with cubic B-splines within the linear
    /// reading's error of their samples, `(delta^2 / 8) max |c''|` with `delta` the sample
    /// spacing and `|c''| <= 4 max |c_j| / h^2` (at most four B-splines overlap, each
    /// `|phi''| <= 1 / h^2` there on average).
    #[test]
    fn a_corrected_profile_is_the_given_one_plus_the_hats() {
        use railtwin_model::{IrregularityParams, Spectrum};
        let mut sc = Scenario::default();
        let (x0, x1) = (sc.track.x_start_m, sc.track.x_end_m);
        for (shape, h) in [(HatShape::Linear, 0.5), (HatShape::CubicBSpline, 0.25)] {
            let hats: Vec<ProfileHat> = (0..20)
                .map(|k| ProfileHat {
                    x_m: 3.0 + h * f64::from(k),
                    half_width_m: h,
                    shape,
                })
                .collect();
            let c: Vec<f64> = (0..20).map(|k| 1e-5 * (f64::from(k) * 1.7).sin()).collect();
            let sum = |x: f64| hats.iter().zip(&c).map(|(h, c)| c * h.at(x)).sum::<f64>();
            let tol = match shape {
                HatShape::Linear => 1e-15,
                HatShape::CubicBSpline => {
                    let delta = h / f64::from(BSPLINE_SAMPLES_PER_INTERVAL);
                    delta * delta / 8.0 * 4.0 * 1e-5 / (h * h) + 1e-15
                }
            };
            for irr in [
                IrregularityParams {
                    points: (0..=200)
                        .map(|i| {
                            let x = x0 + 0.137 + 0.3 * f64::from(i);
                            [x, 1e-3 * (0.8 * x).sin()]
                        })
                        .collect(),
                    ..Default::default()
                },
                IrregularityParams {
                    spectrum: Some(Spectrum::GermanLow),
                    ..Default::default()
                },
            ] {
                sc.irregularity = Some(irr.clone());
                let mut corrected = sc.clone();
                correct_profile(&mut corrected, &hats, &c);
                corrected.validate().expect("a corrected profile is valid");
                let (given, got) = (
                    irr.profile(x0, x1),
                    corrected
                        .irregularity
                        .as_ref()
                        .expect("kept")
                        .profile(x0, x1),
                );
                let mut largest = 0.0f64;
                for i in 0..2_000 {
                    let x = 1.0 + 0.0071 * f64::from(i);
                    let want = given.at(x) + sum(x);
                    largest = largest.max(sum(x).abs());
                    assert!(
                        (got.at(x) - want).abs() < tol,
                        "{shape:?}, x = {x} m: {} vs {want}",
                        got.at(x)
                    );
                }
                assert!(largest > 5e-6, "{shape:?}: the correction is there");
            }
        }
    }

    /// Checks the Jacobian of [`FieldModel::eval`] column by column against a central
    /// difference of the whole prediction that the same `eval` returns at `theta +- h e_i`,
    /// with every nuisance switched on: an on-board pass (contact force, wheelset
    /// acceleration and rail deflection under the front wheelset, which give the wheelset
    /// mass and Hertz factors, and a wayside rail displacement sensor, which gives the
    /// clock) over 3 m of a generated rail profile (which gives the profile shift and a
    /// correction of the profile), at a generic point: supports, factors, clock offset,
    /// profile shift, profile correction and gains off their start values, the clock
    /// between two model steps.
    ///
    /// The reference is independent of the Jacobian's own computation: the support columns,
    /// the global stiffness and damping factors and the profile correction's hats are the
    /// model's forward sensitivities,
    /// the gains' and offsets' analytic, and the central differences that `eval` makes
    /// itself (speed, car body mass, rail bending, wheelset mass, Hertz constant, profile
    /// shift; the clock over one model step) are made here at other points, with half their
    /// steps: less truncation than the model's own, so that what disagrees is the
    /// Jacobian's. Rows are weighed by their sensor's peak predicted value (a sensor's noise
    /// and so its weight in the fit scale with it), so that no unit hides another's error.
    /// The profile's correction on linear hats ([`ProfileBasis::Linear`]).
    #[test]
    fn jacobian_matches_central_differences_of_the_prediction() {
        jacobian_matches_central_differences(ProfileBasis::Linear);
    }

    /// The same with the profile's correction on cubic B-splines ([`ProfileBasis::Cubic`]).
    #[test]
    fn jacobian_matches_central_differences_with_a_cubic_correction() {
        jacobian_matches_central_differences(ProfileBasis::Cubic);
    }

    fn jacobian_matches_central_differences(basis: ProfileBasis) {
        use crate::experiment::{Place, Quantity, Sensor};
        use crate::nuisance::NuisanceSwitches;
        use railtwin_model::{IrregularityParams, Spectrum};

        /// Relative error allowed on a (weighed) column: a Jacobian within 1 % serves the
        /// Gauss-Newton steps and the covariance as an exact one; a wrong index, sign or
        /// scale is off by O(1).
        const TOL: f64 = 1e-2;
        /// The columns that move the response along the rail (speed, clock, profile
        /// shift) on the rows of the contact force and the wheelset acceleration: these
        /// carry the rail's pinned-pinned ringing (about 1.4 kHz for the 0.625 m spacing,
        /// 16 mm of rail at 80 km/h), which differences over a model step (the clock: omega
        /// dt = 0.88, seen about 13 % low; measured 0.13 / 0.05 / 0.027 at dt = 1e-4 / 5e-5
        /// / 2.5e-5 s) or over millimetres of rail (the shift, the speed; and the profile's
        /// points, every 1 mm here, put kinks in the prediction at that scale) do not
        /// resolve. The rows of the displacements, which do not ring, are held to TOL.
        const TOL_RINGING: f64 = 0.2;

        // 30 m of rail; the front wheelset over 10 .. 13 m at 80 km/h
        let mut sc = Scenario::default();
        sc.track.failed_fasteners.clear();
        sc.track.x_start_m = -9.8;
        sc.track.x_end_m = 20.2;
        sc.run.x_front_start_m = 10.0;
        sc.run.distance_m = 3.0;
        // a generated profile, given as points every millimetre (a generated profile's own
        // grid, 15.6 mm, makes the prediction kink in speed and shift at that scale)
        let generated = IrregularityParams {
            spectrum: Some(Spectrum::GermanLow),
            seed: 3,
            ..Default::default()
        }
        .profile(sc.track.x_start_m, sc.track.x_end_m);
        sc.irregularity = Some(IrregularityParams {
            points: (0..=30_000)
                .map(|k| {
                    let x = sc.track.x_start_m + 1e-3 * f64::from(k);
                    [x, generated.at(x)]
                })
                .collect(),
            ..Default::default()
        });
        let cands: Vec<Candidate> = RailBeam::new(&sc)
            .fasteners
            .iter()
            .enumerate()
            .filter(|(_, f)| f.x_m > 10.5 && f.x_m < 13.0)
            .map(|(index, f)| Candidate { index, x_m: f.x_m })
            .collect();
        let mut sensors = crate::synth::on_board_sensors(&[0]);
        sensors.push(Sensor {
            column: "rail_displacement".into(),
            quantity: Quantity::RailDisplacement,
            place: Place::Rail { x_m: cands[1].x_m },
            noise_sigma: None,
            offset_sd: None,
        });
        // a second sensor of one quantity: the gains of a quantity average 1, so a gain
        // coefficient needs two
        sensors.push(Sensor {
            column: "rail_displacement_2".into(),
            quantity: Quantity::RailDisplacement,
            place: Place::Rail { x_m: cands[2].x_m },
            noise_sigma: None,
            offset_sd: None,
        });
        let dt = sc.run.dt_s;
        let dur = sc.run.n_steps() as f64 * dt;
        // 1 kHz from 5 ms to 20 ms before the run's end
        let times_s: Vec<f64> = (5..)
            .map(|k| f64::from(k) * 1e-3)
            .take_while(|t| t + 0.02 < dur)
            .collect();
        let (ns, nu) = (sensors.len(), times_s.len());
        let passes = [PassData {
            scenario: sc,
            sensors,
            times_s,
            keep: (0..nu).collect(),
            meas: vec![vec![0.0; nu]; ns],
            present: vec![vec![true; nu]; ns],
            active: vec![true; ns],
            noise_data: vec![1.0; ns],
            masked: vec![0; ns],
            offset: 0,
        }];
        let sw = NuisanceSwitches::all(true);
        let mut lay = Layout::new(&cands, cands.len(), &passes, &sw, false);
        lay.add_profile_correction(&passes, 5e-5, basis);
        let lay = lay;
        let row_sensor: Vec<(usize, usize)> = (0..ns)
            .flat_map(|s| std::iter::repeat_n((0, s), nu))
            .collect();
        // exact sensitivities (no truncation)
        let model = FieldModel::new(
            &cands,
            None,
            &passes,
            &lay,
            vec![0.0],
            row_sensor,
            Truncation::default(),
            None,
            0,
        );
        let at = |i: Option<usize>| i.expect("estimated");
        let (stiffness, damping) = (at(lay.stiffness), at(lay.damping));
        let bending = at(lay.bending);
        let (speed, clock, mass) = (at(lay.speed[0]), at(lay.clock[0]), at(lay.mass[0]));
        let (wheelset, hertz) = (at(lay.wheelset_mass[0]), at(lay.hertz[0]));
        let shift = at(lay.profile_shift[0]);
        let gain = lay.gains[0].as_ref().expect("gains").first;
        let offset = at(lay.offsets[0][0]);
        // three hats of the profile's correction: under the front wheelset's start, on its
        // path, under the rear bogie's path
        let hats = lay.profile[0].as_ref().expect("a profile to correct");
        let hat_at = |x: f64| {
            hats.first
                + hats
                    .hats
                    .iter()
                    .position(|h| (h.x_m - x).abs() < 1e-9)
                    .expect("a hat there")
        };
        let hat = [hat_at(10.0), hat_at(11.5), hat_at(-1.0)];

        let mut theta = lay.start(&[1.0], &[0.0]);
        for (k, g) in [0.05, -0.03, 0.1, 0.02].into_iter().enumerate() {
            theta[k] = g;
        }
        for (i, v) in [
            (stiffness, 0.97),
            (damping, 1.1),
            (bending, 1.03),
            (speed, 1.01),
            (clock, 0.37 * dt),
            (mass, 1.1),
            (wheelset, 1.02),
            (hertz, 0.95),
            (shift, 0.02),
            (gain, 0.01),
            (hat[0], 2e-5),
            (hat[1], -3e-5),
            (hat[2], 1e-5),
        ] {
            theta[i] = v;
        }
        let (pred, jac) = model
            .eval(&theta, true, &model.support_indices())
            .expect("the pass runs");
        let jac = jac.expect("asked for");
        let peak: Vec<f64> = (0..ns).map(|s| pred.rows(s * nu, nu).amax()).collect();
        let weigh = |v: DVector<f64>| DVector::from_fn(v.len(), |r, _| v[r] / peak[r / nu]);

        // (parameter, step of the reference, tolerance)
        let mut checks: Vec<(usize, f64, f64)> = (0..lay.nc).map(|k| (k, 1e-3, TOL)).collect();
        checks.extend([
            (stiffness, 3e-3 * theta[stiffness], TOL),
            (damping, 3e-3 * theta[damping], TOL),
            (bending, 0.5 * FD_FACTOR * theta[bending], TOL),
            (speed, 0.5 * FD_SPEED * theta[speed], TOL_RINGING),
            (clock, 0.5 * dt, TOL_RINGING),
            (mass, 0.5 * FD_FACTOR * theta[mass], TOL),
            (wheelset, 0.5 * FD_FACTOR * theta[wheelset], TOL),
            (hertz, 0.5 * FD_FACTOR * theta[hertz], TOL),
            (shift, 0.5 * FD_SHIFT_M, TOL_RINGING),
            (gain, 1e-2, TOL),
            (offset, 1e-3 * peak[0], TOL),
            (hat[0], 1e-6, TOL),
            (hat[1], 1e-6, TOL),
            (hat[2], 1e-6, TOL),
        ]);
        let columns: Vec<&str> = passes[0].sensors.iter().map(|s| &s.column[..]).collect();
        eprintln!(
            "{:<30} {:>9} {:>9}  per sensor ({})",
            "parameter",
            "step",
            "rel. err",
            columns.join(", ")
        );
        let mut off = Vec::new();
        for (i, h, tol) in checks {
            let at_step = |sign: f64| {
                let mut t = theta.clone();
                t[i] += sign * h;
                model.eval(&t, false, &[]).expect("the pass runs").0
            };
            let fd = weigh((at_step(1.0) - at_step(-1.0)) / (2.0 * h));
            let col = weigh(jac.column(i).into_owned());
            // over `n` rows from `r0`
            let rel = |r0: usize, n: usize| {
                let (a, b) = (col.rows(r0, n), fd.rows(r0, n));
                (a - b).norm() / (b.norm() + 1e-12)
            };
            let err = rel(0, ns * nu);
            let per: Vec<String> = (0..ns)
                .map(|s| format!("{:.1e}", rel(s * nu, nu)))
                .collect();
            let name = &lay.names[i];
            eprintln!("{name:<30} {h:>9.2e} {err:>9.2e}  {}", per.join(" "));
            if err > tol {
                off.push(format!("{name}: {err:.2e} (allowed {tol:.0e})"));
            }
            if tol == TOL_RINGING {
                // the displacements' rows, which do not ring
                for (s, sensor) in passes[0].sensors.iter().enumerate() {
                    let e = rel(s * nu, nu);
                    let displacement = matches!(
                        sensor.quantity,
                        Quantity::RailDisplacement | Quantity::RailDeflectionUnderWheel
                    );
                    if displacement && e > TOL {
                        off.push(format!("{name}, {}: {e:.2e}", sensor.column));
                    }
                }
            }
        }
        assert!(
            off.is_empty(),
            "{basis:?} correction: Jacobian columns off the central differences of the prediction: {}",
            off.join("; ")
        );
    }
}
