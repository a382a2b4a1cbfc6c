//! The coupled vehicle/track stepper: Newmark-beta on both subsystems, coupled through the
//! four Hertz contacts (Section 3 of the paper, solved in condensed form).
//!
//! One step from `t` to `t + dt`:
//! 1. Track, free of contact forces: `K_hat_T u_free = M_T h_m + C_T h_c`, with the Newmark
//!    history terms `h_m, h_c` of [`Newmark::history`]; only `u_free` under the wheels is
//!    needed, `N_j^T K_hat_T^{-1} rhs`, a few dot products with cached columns of
//!    `K_hat_T^{-1}`.
//! 2. Vehicle, free of contact forces: `z_free = K_hat_V^{-1} (F_g + M_V h_m + C_V h_c)`.
//! 3. The contact forces `f` enter both linearly, so under wheel `j`
//!    `delta_j = Zw_j - u_j - r_j = d_j - sum_i A_ji f_i`, with `d_j` from the free
//!    solutions, `A = H + G`, `H_ji = (K_hat_V^{-1})_{wj,wi}` and
//!    `G_ji = N_j^T K_hat_T^{-1} N_i`. The four equations `delta = d - A f(delta)`,
//!    `f = C_H max(delta, 0)^1.5` are solved by Newton until the displacement update is at most
//!    the tolerance (the criterion of Eq. 21). This converges to the same solution of the same
//!    discrete equations as the paper's iteration (docs/model.md, "Contact and solution").
//! 4. `u = K_hat_T^{-1} (M_T h_m + C_T h_c + sum_j N_j f_j)`, `z = z_free - K_hat_V^{-1} P^T f`,
//!    then the Newmark updates of accelerations and velocities.
//!
//! The columns of `K_hat_T^{-1}` at the DOFs of each wheel's element are cached and computed
//! again only when the wheel enters another element, so a step costs one banded solve
//! (step 4) of the rail DOFs solved: the whole rail, or a window that moves with the vehicle.

use nalgebra::{Matrix4, Vector4};
use serde::{Deserialize, Serialize};

use crate::banded::SymBanded;
use crate::contact::HertzContact;
use crate::error::ModelError;
use crate::irregularity::RailProfile;
use crate::newmark::Newmark;
use crate::rail::{RailBeam, RailPoint};
use crate::scenario::Scenario;
use crate::split_ldl::SplitLdl;
use crate::vehicle::{wheel_dof, Mat10, Vec10, Vehicle, VEHICLE_DOFS, ZV};

/// Version of the [`ModelState`] layout; bumped whenever it changes.
pub const STATE_VERSION: u32 = 1;

/// The whole dynamic state of a run: with the scenario, it restores a run exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelState {
    /// Layout version, [`STATE_VERSION`].
    pub version: u32,
    /// Time of the last landing on a step that was not a whole `dt` (or 0), s.
    pub anchor_time_s: f64,
    /// Full `dt` steps taken since the anchor.
    pub steps_since_anchor: u64,
    /// Total steps taken (full and partial).
    pub steps_total: u64,
    /// Vehicle displacements `[Zv, thv, Zt1, tht1, Zt2, tht2, Zw1..Zw4]`, m and rad.
    pub vehicle_z: [f64; VEHICLE_DOFS],
    /// Vehicle velocities, m/s and rad/s.
    pub vehicle_v: [f64; VEHICLE_DOFS],
    /// Vehicle accelerations, m/s^2 and rad/s^2.
    pub vehicle_a: [f64; VEHICLE_DOFS],
    /// Rail DOFs (free DOFs, `u, th` per interior node), m and rad.
    pub rail_q: Vec<f64>,
    /// Rail DOF velocities, m/s and rad/s.
    pub rail_v: Vec<f64>,
    /// Rail DOF accelerations, m/s^2 and rad/s^2.
    pub rail_a: Vec<f64>,
    /// Wheel/rail approach of each wheelset, m (positive = compression).
    pub approach_m: [f64; 4],
    /// Contact force of each wheelset, N.
    pub contact_force_n: [f64; 4],
    /// Vertical rail irregularity under each wheelset, m (positive downward = a dip).
    pub irregularity_m: [f64; 4],
    /// Coupling iterations of the last step.
    pub iterations: u32,
}

/// Rest of an [`Simulation::advance_to`] target below which (as a fraction of `dt`) it counts
/// as rounding noise: hosts that accumulate their time (`t += h`) drift from `i * h` by far
/// less than this (about 1e-13 s after 1e4 steps).
pub const TIME_SNAP_FRACTION: f64 = 1e-6;

/// Shortest internal step as a fraction of `dt`. A step of `r * dt` perturbs the contact force
/// of the paper case by about 1e-4 relative for r = 1e-4 and by the truncation level of any
/// partial step (2e-7 .. 6e-6) for r >= 1e-3; 1e-2 keeps a factor 10 from the knee.
pub const MIN_STEP_FRACTION: f64 = 1e-2;

/// What one step reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInfo {
    /// Coupling iterations the step needed.
    pub iterations: u32,
    /// Last displacement update of the coupling iteration, m.
    pub residual_m: f64,
}

/// The operators of a step of one size, on the current window of rail DOFs.
#[derive(Debug, Clone)]
struct StepOperator {
    nm: Newmark,
    /// `K_hat_T = K_T + a0 M_T + a1 C_T` of the whole rail.
    k_hat: SymBanded,
    /// The rail DOFs solved in this step: `window.0 .. window.1`; the others are held.
    window: (usize, usize),
    /// LDL^T of the window's principal sub-matrix of `K_hat_T`, in two halves.
    track: SplitLdl,
    /// `K_hat_V^{-1}`.
    vehicle_inv: Mat10,
    /// Wheel block of `K_hat_V^{-1}`.
    h: Matrix4<f64>,
    /// Per wheel: the element whose DOF columns of `K_hat_T^{-1}` are cached.
    cache_element: [usize; 4],
    /// Per wheel, per element DOF: the column of the window's `K_hat_T^{-1}`.
    columns: [[Vec<f64>; 4]; 4],
    /// Per column: the index range outside which its entries are below `1e-18` of its
    /// largest (the columns of `K_hat_T^{-1}` decay fast: the mass term dominates `K_hat`).
    column_range: [[(usize, usize); 4]; 4],
    /// Number of factorisations of the window so far.
    factorizations: u64,
}

impl StepOperator {
    fn new(dt_s: f64, vehicle: &Vehicle, rail: &RailBeam) -> Result<Self, ModelError> {
        let nm = Newmark::average_acceleration(dt_s);
        let mut k_hat = rail.stiffness.plus_scaled(nm.a0, &rail.mass);
        for (i, c) in rail.damping_diag.iter().enumerate() {
            k_hat.lower[i][0] += nm.a1 * c;
        }
        if let Some(c) = &rail.pad_damping {
            k_hat = k_hat.plus_scaled(nm.a1, c);
        }
        let kv = vehicle.stiffness + vehicle.mass * nm.a0 + vehicle.damping * nm.a1;
        let vehicle_inv = kv
            .cholesky()
            // The masses are validated > 0, so this fails only when M / (beta dt^2) overflows.
            .ok_or_else(|| ModelError::InvalidParameter {
                key: "run.dt_s".into(),
                value: format!("{dt_s:e}"),
                allowed: "a step for which the vehicle's effective stiffness K + M / (beta dt^2) \
                          is finite and positive definite (larger)"
                    .into(),
            })?
            .inverse();
        let mut h = Matrix4::zeros();
        for j in 0..4 {
            for i in 0..4 {
                h[(j, i)] = vehicle_inv[(wheel_dof(j), wheel_dof(i))];
            }
        }
        let n = rail.n_dofs();
        let col = || Vec::with_capacity(n);
        Ok(Self {
            nm,
            k_hat,
            window: (0, 0),
            track: SplitLdl::default(),
            vehicle_inv,
            h,
            cache_element: [usize::MAX; 4],
            columns: std::array::from_fn(|_| [col(), col(), col(), col()]),
            column_range: [[(0, 0); 4]; 4],
            factorizations: 0,
        })
    }

    /// Moves the solved window to `lo .. hi` (DOFs). The factor is computed again only if the
    /// window's effective stiffness differs from the one factored (a window shifted by whole
    /// fastener spacings over healthy track keeps its factor).
    fn set_window(&mut self, lo: usize, hi: usize) -> Result<(), ModelError> {
        if (lo, hi) == self.window {
            return Ok(());
        }
        let (old_lo, old_hi) = self.window;
        let same = hi - lo == old_hi - old_lo
            && old_hi > old_lo
            && self.k_hat.windows_equal(lo, old_lo, hi - lo);
        if !same {
            if !self.track.factor_window(&self.k_hat, lo, hi) {
                return Err(ModelError::InvalidParameter {
                    key: "track".into(),
                    value: "the assembled rail".into(),
                    allowed:
                        "a positive-definite effective stiffness (check masses and stiffnesses)"
                            .into(),
                });
            }
            self.factorizations += 1;
        }
        self.window = (lo, hi);
        self.cache_element = [usize::MAX; 4];
        Ok(())
    }

    /// Makes sure wheel `w`'s cached columns belong to `p.element` (`p` in window-local DOFs).
    fn ensure_columns(&mut self, w: usize, p: &RailPoint) {
        if self.cache_element[w] == p.element {
            return;
        }
        let m = self.window.1 - self.window.0;
        for k in 0..4 {
            let col = &mut self.columns[w][k];
            col.clear();
            col.resize(m, 0.0);
            col[p.dofs[k]] = 1.0;
            self.track.solve_in_place(col);
            let big = col.iter().fold(0.0_f64, |a, c| a.max(c.abs()));
            let significant = |c: &f64| c.abs() > 1e-18 * big;
            let first = col.iter().position(significant).unwrap_or(0);
            let last = col.iter().rposition(significant).map_or(0, |i| i + 1);
            self.column_range[w][k] = (first, last.max(first));
        }
        self.cache_element[w] = p.element;
    }

    /// `N_j^T K_hat_T^{-1} r` for wheel `j` at `p`, from the cached columns (`K_hat_T^{-1}` is
    /// symmetric): `sum_b N_j[b] (col_jb . r)`, each dot over the column's significant range.
    fn response_at_wheel(&self, j: usize, p: &RailPoint, r: &[f64]) -> f64 {
        let mut s = 0.0;
        for b in 0..4 {
            let (lo, hi) = self.column_range[j][b];
            s += p.weights[b] * dot(&self.columns[j][b][lo..hi], &r[lo..hi]);
        }
        s
    }

    /// `G_ji = N_j^T K_hat_T^{-1} N_i` from the cached columns.
    fn track_flexibility(&self, points: &[RailPoint; 4]) -> Matrix4<f64> {
        let mut g = Matrix4::zeros();
        for i in 0..4 {
            for j in 0..4 {
                let mut s = 0.0;
                for b in 0..4 {
                    let col = &self.columns[i][b];
                    s += points[i].weights[b] * points[j].interpolate(col);
                }
                g[(j, i)] = s;
            }
        }
        g
    }
}

/// The parts of a model that a step reads but never changes.
#[derive(Debug, Clone)]
struct Structure {
    scenario: Scenario,
    vehicle: Vehicle,
    rail: RailBeam,
    hertz: HertzContact,
    speed_m_s: f64,
    offsets_m: [f64; 4],
    /// Rail solved ahead of the front and behind the rear wheelset, m; `None`: whole rail.
    window_margin_m: Option<f64>,
    /// Extra rail solved ahead so that the window moves only every so many metres, m.
    window_slack_m: f64,
    /// The scenario's rail profile, if any.
    profile: Option<RailProfile>,
}

impl Structure {
    /// Irregularity under wheel `j` at `x_m`: the input held in the state plus the scenario's
    /// profile at the wheel's position, m (exactly the input when there is no profile).
    #[inline]
    fn irregularity_m(&self, input_m: f64, x_m: f64) -> f64 {
        match &self.profile {
            Some(p) => input_m + p.at(x_m),
            None => input_m,
        }
    }

    /// The DOF window `lo .. hi` to solve with the wheels at `wheel_x_m`: `current` if it
    /// still covers the margins, else a new one reaching `window_slack_m` further ahead.
    fn window_for(&self, current: (usize, usize), wheel_x_m: [f64; 4]) -> (usize, usize) {
        let n = self.rail.n_dofs();
        let Some(margin) = self.window_margin_m else {
            return (0, n);
        };
        let rail = &self.rail;
        let last = rail.n_nodes() - 2; // last interior node
        let need_lo = rail.interior_node(wheel_x_m[3] - margin, false);
        let need_hi = rail.interior_node(wheel_x_m[0] + margin, true);
        if current.1 > current.0 {
            let (lo_node, hi_node) = RailBeam::window_nodes(current.0, current.1);
            if lo_node <= need_lo && hi_node >= need_hi {
                return current;
            }
        }
        // Snap to whole fastener spacings so that shifted windows over healthy track are
        // equal and keep their factor.
        let per = self.scenario.track.elements_per_spacing.max(1) as usize;
        let lo_node = (need_lo / per * per).max(1);
        let hi_node = rail.interior_node(wheel_x_m[0] + margin + self.window_slack_m, true);
        let hi_node = (hi_node.div_ceil(per) * per).min(last);
        RailBeam::node_window_dofs(lo_node, hi_node)
    }

    fn locate_wheels(&self, time_s: f64) -> Result<[RailPoint; 4], ModelError> {
        let x_front = self.scenario.run.x_front_start_m + self.speed_m_s * time_s;
        let mut pts = [self.rail.locate(self.rail.x_start_m); 4];
        for (w, off) in self.offsets_m.iter().enumerate() {
            let x = x_front + off;
            if !self.rail.contains(x) {
                return Err(ModelError::VehicleOffRail {
                    time_s,
                    wheelset: w + 1,
                    x_m: x,
                    x_start_m: self.rail.x_start_m,
                    x_end_m: self.rail.x_end_m,
                });
            }
            pts[w] = self.rail.locate(x);
        }
        Ok(pts)
    }
}

/// Scratch vectors of the step (allocated once).
#[derive(Debug, Clone)]
struct Scratch {
    /// Effective load of the track, then its solution.
    rhs: Vec<f64>,
    /// Damping part of the history load, `C_T h_c`.
    damp: Vec<f64>,
    /// Mass part of the history, `h_m`.
    hist_m: Vec<f64>,
    /// Damping part of the history, `h_c` (rail pads only).
    hist_c: Vec<f64>,
}

/// Counters of the solver, for tests and benchmarks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SolverStats {
    /// Factorisations of the rail's effective stiffness (full steps).
    pub factorizations: u64,
    /// Rail DOFs solved in the last full step.
    pub window_dofs: usize,
    /// Rail DOFs in all.
    pub rail_dofs: usize,
}

/// The coupled vehicle/track model of one scenario, as a stepper.
#[derive(Debug, Clone)]
pub struct Simulation {
    s: Structure,
    full: StepOperator,
    partial: Option<StepOperator>,
    state: ModelState,
    wheel_points: [RailPoint; 4],
    sensor_points: Vec<RailPoint>,
    scratch: Scratch,
}

impl Simulation {
    /// Builds the model of a scenario and puts it in static equilibrium at t = 0.
    pub fn new(scenario: &Scenario) -> Result<Self, ModelError> {
        scenario.validate()?;
        let vehicle = Vehicle::new(&scenario.vehicle, scenario.run.gravity_m_s2);
        let rail = RailBeam::new(scenario);
        let hertz = HertzContact {
            constant_n_per_m1_5: scenario.contact.hertz_constant_n_per_m1_5,
        };
        let full = StepOperator::new(scenario.run.dt_s, &vehicle, &rail)?;
        let n = rail.n_dofs();
        let rail_has_pads = rail.pad_damping.is_some();
        let sensor_points = scenario
            .output
            .rail_sensors_x_m
            .iter()
            .map(|&x| rail.locate(x))
            .collect();
        let s = Structure {
            speed_m_s: scenario.run.speed_m_s(),
            offsets_m: scenario.vehicle.wheelset_offsets_m(),
            scenario: scenario.clone(),
            window_margin_m: scenario
                .run
                .moving_window
                .then_some(scenario.run.window_margin_m),
            window_slack_m: 4.0 * scenario.track.fastener_spacing_m,
            profile: scenario
                .irregularity
                .as_ref()
                .map(|irr| irr.profile(scenario.track.x_start_m, scenario.track.x_end_m)),
            vehicle,
            rail,
            hertz,
        };
        let wheel_points = s.locate_wheels(0.0)?;
        let mut sim = Self {
            s,
            full,
            partial: None,
            wheel_points,
            sensor_points,
            state: ModelState {
                version: STATE_VERSION,
                anchor_time_s: 0.0,
                steps_since_anchor: 0,
                steps_total: 0,
                vehicle_z: [0.0; VEHICLE_DOFS],
                vehicle_v: [0.0; VEHICLE_DOFS],
                vehicle_a: [0.0; VEHICLE_DOFS],
                rail_q: vec![0.0; n],
                rail_v: vec![0.0; n],
                rail_a: vec![0.0; n],
                approach_m: [0.0; 4],
                contact_force_n: [0.0; 4],
                irregularity_m: [0.0; 4],
                iterations: 0,
            },
            scratch: Scratch {
                rhs: vec![0.0; n],
                damp: vec![0.0; n],
                hist_m: vec![0.0; n],
                hist_c: if rail_has_pads {
                    vec![0.0; n]
                } else {
                    Vec::new()
                },
            },
        };
        sim.static_start()?;
        Ok(sim)
    }

    /// Static equilibrium of the coupled system with zero velocities (docs/model.md), and the
    /// accelerations that the equations of motion give there (zero up to round-off).
    ///
    /// The vehicle on four wheels is statically determinate, so its wheel loads follow from
    /// the vehicle alone; the rail then deflects under them (`K_T u = sum_j N_j f_j`), each
    /// wheel sits `(f_j / C_H)^(2/3)` into the rail, and the sprung masses follow.
    pub fn static_start(&mut self) -> Result<(), ModelError> {
        let s = &self.s;
        let (_, loads) = s.vehicle.static_equilibrium([0.0; 4]);
        let mut u = vec![0.0; s.rail.n_dofs()];
        for (p, f) in self.wheel_points.iter().zip(loads) {
            p.spread(f, &mut u);
        }
        let k = s.rail.static_factor()?;
        k.solve_in_place(&mut u);
        let mut zw = [0.0; 4];
        let x = points_x(s, self.time_s());
        for j in 0..4 {
            let approach = s.hertz.approach_m(loads[j]);
            self.state.approach_m[j] = approach;
            let r = s.irregularity_m(self.state.irregularity_m[j], x[j]);
            zw[j] = self.wheel_points[j].interpolate(&u) + r + approach;
            self.state.contact_force_n[j] = s.hertz.force_n(approach);
        }
        let (z, _) = s.vehicle.static_equilibrium(zw);
        self.state.vehicle_z = z.into();
        self.state.rail_q = u;
        self.state.vehicle_v = [0.0; VEHICLE_DOFS];
        self.state.rail_v.iter_mut().for_each(|v| *v = 0.0);
        self.initial_accelerations()
    }

    /// Accelerations from the equations of motion at the current displacements and velocities:
    /// `M a = F - C v - K u` for vehicle and rail.
    fn initial_accelerations(&mut self) -> Result<(), ModelError> {
        let s = &self.s;
        let f = self.state.contact_force_n;
        let z = Vec10::from(self.state.vehicle_z);
        let v = Vec10::from(self.state.vehicle_v);
        let mut load = s.vehicle.gravity_load_n - s.vehicle.damping * v - s.vehicle.stiffness * z;
        for j in 0..4 {
            load[wheel_dof(j)] -= f[j];
        }
        // The vehicle mass matrix is diagonal and positive (validated).
        let a = load.component_div(&s.vehicle.mass.diagonal());
        self.state.vehicle_a = a.into();
        let n = s.rail.n_dofs();
        let mut ku = vec![0.0; n];
        s.rail.stiffness.mul_vec(&self.state.rail_q, &mut ku);
        let mut rhs = vec![0.0; n];
        for (p, fj) in self.wheel_points.iter().zip(f) {
            p.spread(fj, &mut rhs);
        }
        for i in 0..n {
            rhs[i] -= ku[i] + s.rail.damping_diag[i] * self.state.rail_v[i];
        }
        if let Some(c) = &s.rail.pad_damping {
            let mut cv = vec![0.0; n];
            c.mul_vec(&self.state.rail_v, &mut cv);
            for (r, cv) in rhs.iter_mut().zip(&cv) {
                *r -= cv;
            }
        }
        let m = s
            .rail
            .mass
            .factor()
            .ok_or_else(|| ModelError::InvalidParameter {
                key: "track.rail_mass_kg_per_m".into(),
                value: format!("{}", s.scenario.track.rail_mass_kg_per_m),
                allowed: "a value giving a positive-definite mass matrix".into(),
            })?;
        m.solve_in_place(&mut rhs);
        self.state.rail_a = rhs;
        Ok(())
    }

    /// One full time step of `dt_s`.
    pub fn step(&mut self) -> Result<StepInfo, ModelError> {
        let t_new = self.state.anchor_time_s
            + (self.state.steps_since_anchor + 1) as f64 * self.s.scenario.run.dt_s;
        let info = advance(
            &self.s,
            &mut self.full,
            &mut self.state,
            &mut self.scratch,
            &mut self.wheel_points,
            t_new,
        )?;
        self.state.steps_since_anchor += 1;
        Ok(info)
    }

    /// Advances to `t_target_s` and returns the number of steps taken; on error the state is
    /// that of the last step that succeeded. No step is shorter than
    /// [`MIN_STEP_FRACTION`]` * dt` (a Newmark step much shorter than `dt` amplifies the
    /// coupling iteration's residual into the accelerations: a 1e-13 s step blows up) or
    /// longer than `(1 + MIN_STEP_FRACTION) dt`:
    /// - full steps of `dt` while at least `(1 + MIN_STEP_FRACTION) dt` remains;
    /// - then the rest `r`: within [`TIME_SNAP_FRACTION`]` * dt` of 0 or of `dt`, it is rounding
    ///   (nothing, or one full step, landing within that much of `t_target_s`); from
    ///   `MIN_STEP_FRACTION * dt` to `dt`, one shorter step that lands on `t_target_s` exactly;
    ///   from `dt` to `(1 + MIN_STEP_FRACTION) dt`, one step of `r` (the sliver beyond `dt` is
    ///   folded into the last step: the result moves continuously with `r`, and a step at most
    ///   1 % longer than `dt` has a truncation error at most 2 % larger);
    /// - a target less than `MIN_STEP_FRACTION * dt` ahead (and more than the snap) is not
    ///   stepped to at all: the model stays where it is (behind the target by less than
    ///   `MIN_STEP_FRACTION * dt`) and catches up at the next call.
    ///
    /// So a target a whole number of steps away (within the snap) gives exactly the full steps,
    /// whatever rounding noise it carries.
    pub fn advance_to(&mut self, t_target_s: f64) -> Result<u32, ModelError> {
        let dt = self.s.scenario.run.dt_s;
        let snap = TIME_SNAP_FRACTION * dt;
        let min_step = MIN_STEP_FRACTION * dt;
        let mut steps = 0;
        loop {
            let remaining = t_target_s - self.time_s();
            // (snap < min_step: a rest within the snap is covered too.)
            if remaining < min_step {
                return Ok(steps);
            }
            if remaining >= dt + min_step || (dt - snap..=dt + snap).contains(&remaining) {
                self.step()?;
            } else {
                // min_step <= remaining < dt - snap: a shorter step; dt + snap < remaining <
                // dt + min_step: a full step with the sliver folded in.
                self.step_partial(t_target_s)?;
            }
            steps += 1;
        }
    }

    /// One step other than `dt_s` (shorter, or at most 1 % longer) that ends at `t_new_s`
    /// exactly.
    fn step_partial(&mut self, t_new_s: f64) -> Result<StepInfo, ModelError> {
        let h = t_new_s - self.time_s();
        let dt = self.s.scenario.run.dt_s;
        let mut op = match self.partial.take() {
            Some(p) if (p.nm.dt_s - h).abs() <= 1e-9 * dt => p,
            _ => StepOperator::new(h, &self.s.vehicle, &self.s.rail)?,
        };
        let r = advance(
            &self.s,
            &mut op,
            &mut self.state,
            &mut self.scratch,
            &mut self.wheel_points,
            t_new_s,
        );
        self.partial = Some(op);
        let info = r?;
        self.state.anchor_time_s = t_new_s;
        self.state.steps_since_anchor = 0;
        Ok(info)
    }

    // ----- read-outs -----

    /// The scenario this model was built from.
    pub fn scenario(&self) -> &Scenario {
        &self.s.scenario
    }

    /// The rail (mesh, matrices, fasteners).
    pub fn rail(&self) -> &RailBeam {
        &self.s.rail
    }

    /// The vehicle's matrices.
    pub fn vehicle(&self) -> &Vehicle {
        &self.s.vehicle
    }

    /// Current time, s.
    pub fn time_s(&self) -> f64 {
        self.state.anchor_time_s + self.state.steps_since_anchor as f64 * self.s.scenario.run.dt_s
    }

    /// Position of the leading wheelset, m.
    pub fn x_front_m(&self) -> f64 {
        self.s.scenario.run.x_front_start_m + self.s.speed_m_s * self.time_s()
    }

    /// Positions of the four wheelsets, m.
    pub fn wheelset_x_m(&self) -> [f64; 4] {
        let x = self.x_front_m();
        self.s.offsets_m.map(|o| x + o)
    }

    /// Contact force of each wheelset, N.
    pub fn contact_force_n(&self) -> [f64; 4] {
        self.state.contact_force_n
    }

    /// Vehicle displacements `[Zv, thv, Zt1, tht1, Zt2, tht2, Zw1..Zw4]`, m and rad.
    pub fn vehicle_displacement(&self) -> [f64; VEHICLE_DOFS] {
        self.state.vehicle_z
    }

    /// Vehicle accelerations, m/s^2 and rad/s^2.
    pub fn vehicle_acceleration(&self) -> [f64; VEHICLE_DOFS] {
        self.state.vehicle_a
    }

    /// Vertical acceleration of the car body at its centre of mass, m/s^2.
    pub fn carbody_acceleration_m_s2(&self) -> f64 {
        self.state.vehicle_a[ZV]
    }

    /// Rail displacement under each wheelset, m.
    pub fn rail_displacement_under_wheels_m(&self) -> [f64; 4] {
        self.wheel_points.map(|p| p.interpolate(&self.state.rail_q))
    }

    /// Rail displacement at `x_m` (Hermite interpolation; clamped to the rail), m.
    pub fn rail_displacement_at_m(&self, x_m: f64) -> f64 {
        self.s.rail.locate(x_m).interpolate(&self.state.rail_q)
    }

    /// Rail acceleration at `x_m` (clamped to the rail), m/s^2.
    pub fn rail_acceleration_at_m_s2(&self, x_m: f64) -> f64 {
        self.s.rail.locate(x_m).interpolate(&self.state.rail_a)
    }

    /// Rail displacement at each sensor of the scenario, m.
    pub fn sensor_displacements_m(&self, out: &mut [f64]) {
        for (o, p) in out.iter_mut().zip(&self.sensor_points) {
            *o = p.interpolate(&self.state.rail_q);
        }
    }

    /// Counters of the solver.
    pub fn solver_stats(&self) -> SolverStats {
        SolverStats {
            factorizations: self.full.factorizations,
            window_dofs: self.full.window.1 - self.full.window.0,
            rail_dofs: self.s.rail.n_dofs(),
        }
    }

    /// Coupling iterations of the last step.
    pub fn iterations(&self) -> u32 {
        self.state.iterations
    }

    /// Sets the vertical rail irregularity under each wheelset (m, positive = a dip), held
    /// over the following steps.
    pub fn set_irregularity_m(&mut self, r: [f64; 4]) -> Result<(), ModelError> {
        for (j, v) in r.iter().enumerate() {
            if !v.is_finite() {
                return Err(ModelError::InvalidParameter {
                    key: format!("irregularity of wheelset {}", j + 1),
                    value: format!("{v}"),
                    allowed: "a finite number of metres".into(),
                });
            }
        }
        self.state.irregularity_m = r;
        Ok(())
    }

    /// Vertical irregularity under each wheelset now: the input
    /// ([`Simulation::set_irregularity_m`]) plus the scenario's profile, m (downward positive).
    pub fn irregularity_under_wheels_m(&self) -> [f64; 4] {
        let x = self.wheelset_x_m();
        [0, 1, 2, 3].map(|j| self.s.irregularity_m(self.state.irregularity_m[j], x[j]))
    }

    /// The whole dynamic state.
    pub fn state(&self) -> &ModelState {
        &self.state
    }

    /// Restores a state taken from a model of the same scenario.
    pub fn set_state(&mut self, st: &ModelState) -> Result<(), ModelError> {
        let n = self.s.rail.n_dofs();
        if st.version != STATE_VERSION {
            return Err(ModelError::StateMismatch {
                reason: format!(
                    "state version {} (this model reads {STATE_VERSION})",
                    st.version
                ),
            });
        }
        for (name, len) in [
            ("rail_q", st.rail_q.len()),
            ("rail_v", st.rail_v.len()),
            ("rail_a", st.rail_a.len()),
        ] {
            if len != n {
                return Err(ModelError::StateMismatch {
                    reason: format!("{name} has {len} entries, this rail has {n} DOFs"),
                });
            }
        }
        let time = st.anchor_time_s + st.steps_since_anchor as f64 * self.s.scenario.run.dt_s;
        let points = self.s.locate_wheels(time)?;
        self.state = st.clone();
        self.wheel_points = points;
        Ok(())
    }
}

/// `a . b` with four partial sums (so that it vectorises).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Positions of the four wheelsets at `time_s`, m.
fn points_x(s: &Structure, time_s: f64) -> [f64; 4] {
    let x_front = s.scenario.run.x_front_start_m + s.speed_m_s * time_s;
    s.offsets_m.map(|o| x_front + o)
}

/// The step itself, with the operator of its size. On error nothing but the operator's
/// column cache has changed.
fn advance(
    s: &Structure,
    op: &mut StepOperator,
    st: &mut ModelState,
    buf: &mut Scratch,
    wheel_points: &mut [RailPoint; 4],
    t_new: f64,
) -> Result<StepInfo, ModelError> {
    let points = s.locate_wheels(t_new)?;
    let wheel_x = points_x(s, t_new);
    let (lo, hi) = s.window_for(op.window, wheel_x);
    op.set_window(lo, hi)?;
    let m = hi - lo;
    let local = points.map(|p| p.shifted(lo));
    for (w, p) in local.iter().enumerate() {
        op.ensure_columns(w, p);
    }
    let nm = op.nm;
    let (rhs, damp, hist_m) = (&mut buf.rhs[..m], &mut buf.damp[..m], &mut buf.hist_m[..m]);
    let (q, v, acc) = (&st.rail_q[lo..hi], &st.rail_v[lo..hi], &st.rail_a[lo..hi]);
    let c = &s.rail.damping_diag[lo..hi];
    // 1. track history load over the window: rhs = M_T h_m + C_T h_c
    if let Some(pads) = &s.rail.pad_damping {
        let hist_c = &mut buf.hist_c[..m];
        for i in 0..m {
            (hist_m[i], hist_c[i]) = nm.history(q[i], v[i], acc[i]);
        }
        pads.mul_vec_window(lo, hist_c, damp);
    } else {
        for i in 0..m {
            let (hm, hc) = nm.history(q[i], v[i], acc[i]);
            hist_m[i] = hm;
            damp[i] = c[i] * hc;
        }
    }
    s.rail.mass_blocks.mul_vec_add(hist_m, damp, rhs);
    // 2. vehicle free response: z_free = K_hat_V^{-1} (F_g + M_V h_m + C_V h_c)
    let mut hm = Vec10::zeros();
    let mut hc = Vec10::zeros();
    for i in 0..VEHICLE_DOFS {
        (hm[i], hc[i]) = nm.history(st.vehicle_z[i], st.vehicle_v[i], st.vehicle_a[i]);
    }
    let rhs_v = s.vehicle.gravity_load_n + s.vehicle.mass * hm + s.vehicle.damping * hc;
    let z_free = op.vehicle_inv * rhs_v;
    // 3. condensed contact problem: delta = d - A f(delta)
    let a = op.h + op.track_flexibility(&local);
    let mut d = Vector4::zeros();
    for j in 0..4 {
        // N_j^T u_free with u_free = K_hat_T^{-1} rhs, the track free of contact forces
        let u_free = op.response_at_wheel(j, &local[j], rhs);
        let r = s.irregularity_m(st.irregularity_m[j], wheel_x[j]);
        d[j] = z_free[wheel_dof(j)] - u_free - r;
    }
    let tol = s.scenario.run.tolerance_m;
    let max_it = s.scenario.run.max_iterations;
    let mut delta = Vector4::from(st.approach_m);
    let mut residual = f64::INFINITY;
    let mut iterations = 0;
    while iterations < max_it {
        iterations += 1;
        let mut f = Vector4::zeros();
        let mut kf = Matrix4::zeros();
        for j in 0..4 {
            f[j] = s.hertz.force_n(delta[j]);
            kf[(j, j)] = s.hertz.stiffness_n_per_m(delta[j]);
        }
        // R = delta + A f(delta) - d ; J = I + A diag(f'(delta)) ; delta -= J^{-1} R
        let res = delta + a * f - d;
        let jac = Matrix4::identity() + a * kf;
        let Some(update) = jac.lu().solve(&res) else {
            break;
        };
        delta -= update;
        residual = update.amax();
        if !residual.is_finite() || residual <= tol {
            break;
        }
    }
    if residual.is_nan() || residual > tol {
        return Err(ModelError::CouplingNotConverged {
            time_s: t_new,
            residual_m: residual,
            tolerance_m: tol,
            iterations,
        });
    }
    let force = [0, 1, 2, 3].map(|j| s.hertz.force_n(delta[j]));
    // 4. final displacements, then the Newmark updates
    for (p, f) in local.iter().zip(force) {
        p.spread(f, rhs);
    }
    op.track.solve_in_place(rhs);
    let mut z_new = z_free;
    for (j, f) in force.iter().enumerate() {
        z_new -= op.vehicle_inv.column(wheel_dof(j)) * *f;
    }
    if !z_new.iter().all(|v| v.is_finite()) || !rhs.iter().all(|v| v.is_finite()) {
        return Err(ModelError::NonFinite {
            time_s: t_new,
            what: "the displacement field".into(),
        });
    }
    let (q, v, acc) = (
        &mut st.rail_q[lo..hi],
        &mut st.rail_v[lo..hi],
        &mut st.rail_a[lo..hi],
    );
    for i in 0..m {
        let a_new = nm.acceleration(rhs[i], q[i], v[i], acc[i]);
        v[i] = nm.velocity(v[i], acc[i], a_new);
        acc[i] = a_new;
        q[i] = rhs[i];
    }
    for i in 0..VEHICLE_DOFS {
        let a_new = nm.acceleration(z_new[i], st.vehicle_z[i], st.vehicle_v[i], st.vehicle_a[i]);
        st.vehicle_v[i] = nm.velocity(st.vehicle_v[i], st.vehicle_a[i], a_new);
        st.vehicle_a[i] = a_new;
        st.vehicle_z[i] = z_new[i];
    }
    st.approach_m = delta.into();
    st.contact_force_n = force;
    st.iterations = iterations;
    st.steps_total += 1;
    *wheel_points = points;
    Ok(StepInfo {
        iterations,
        residual_m: residual,
    })
}
