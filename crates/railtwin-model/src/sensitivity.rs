//! Forward sensitivities of a run with respect to the invalidation factors `gamma_k` of chosen
//! fasteners: the exact derivative of the discrete Newmark/Hertz recursion of
//! [`crate::simulation`], carried alongside a running [`Simulation`].
//!
//! Fastener `k` (free displacement DOF `i`) enters only the track matrices:
//! `K = K_0 + (1 - gamma_k) k_f e_i e_i^T`, `C = C_0 + (1 - gamma_k) c_f e_i e_i^T`, so
//! `dK/dgamma_k = -k_f e_i e_i^T`, `dC/dgamma_k = -c_f e_i e_i^T`.
//!
//! One step (`K_hat u1 = M h_m + C h_c + sum_j N_j f_j`, `K_hat = K + a0 M + a1 C`),
//! differentiated, with `s = du/dgamma_k` and the same `K_hat`:
//!
//! `K_hat s1 = M dh_m + C dh_c + N df + e_i (k_f u1_i + c_f v1_i)`
//!
//! (the last term is `-dK_hat u1 + dC h_c`, using the Newmark identity
//! `v1 = a1 (u1 - u) - a4 v - a5 a`). The contact forces are linearised at the converged
//! approach: `df = F' ddelta`, `F' = diag(1.5 C_H sqrt(delta))`, and from
//! `delta = d - A f(delta)`: `(I + A F') ddelta = dd`, where `dd` is the sensitivity of the
//! contact-free approach (`dd_j = dz_free_wj - N_j^T s_free`). This is the same as carrying
//! `dA = dG = -N^T K_hat^{-1} dK_hat K_hat^{-1} N` explicitly, but needs no extra solve:
//! `s1 = s_free + sum_j (K_hat^{-1} N_j) df_j`. The vehicle does not depend on gamma:
//! `dz1 = dz_free - K_hat_V^{-1} P^T df`. Accelerations and velocities follow the Newmark
//! updates, which are linear.
//!
//! The static start is differentiated too: `K u0 = sum_j N_j f_j` with loads that do not
//! depend on gamma gives `K s0 = k_f u0_i e_i`; the wheels follow the rail under them and the
//! sprung masses follow the wheels (`dz_r = -K_rr^{-1} K_rw dz_w`).
//!
//! All parameters are carried at once: every rail field is an `n x m` matrix stored row by
//! row (`x[i * m + p]`), so each row operation is a contiguous loop over the parameters.
//!
//! Only full steps ([`Simulation::step`]) are differentiated; call [`Sensitivities::step`]
//! after each of them. A run on a moving window of rail (`run.moving_window`) is followed
//! only by sensitivities with a row window within it ([`Sensitivities::set_row_window`]).

use nalgebra::{Dyn, Matrix4, OMatrix, Vector4, U10};

use crate::banded::{BandedLdl, SymBanded, BAND};
use crate::contact::HertzContact;
use crate::error::ModelError;
use crate::newmark::Newmark;
use crate::rail::{RailBeam, RailPoint};
use crate::simulation::Simulation;
use crate::vehicle::{wheel_dof, Mat10, VEHICLE_DOFS};

/// A 10 x m matrix: one column of vehicle sensitivities per parameter.
type VehicleMat = OMatrix<f64, U10, Dyn>;

/// How one parameter changes one fastener: the derivatives of its stiffness and damping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastenerTerm {
    /// Index of the fastener in `RailBeam::fasteners`.
    pub fastener: usize,
    /// `dk / dp`, N/m per unit of the parameter.
    pub dk_n_per_m: f64,
    /// `dc / dp`, N s/m per unit of the parameter.
    pub dc_n_s_per_m: f64,
}

/// A parameter of the track's support: it changes the stiffness and damping of one or more
/// fasteners linearly (`K = K_0 + p sum dk_i S_i`, the same for `C`, with `S_i` the support
/// matrix of fastener `i`: `e_i e_i^T` at its node for a point fastener, the pad's foundation
/// matrix with `track.pad_length_m > 0`, [`crate::rail::RailBeam::support_pattern`]). The invalidation
/// factor of one fastener is one term with `dk = -factor k_f`, `dc = -damping_factor c_f`; a
/// global stiffness scale is a term on every fastener.
///
/// A parameter can move the rail profile too ([`ProfileHat`]): the profile under the wheels
/// becomes `r(x) + p phi(x)`, the way a correction of a measured profile enters the model.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SupportParam {
    pub terms: Vec<FastenerTerm>,
    /// The parameter's hat on the rail profile (`None`: it does not move the profile).
    pub profile: Option<ProfileHat>,
}

/// A hat function on the rail profile, m of profile (downward positive) per unit of the
/// parameter: linear, `phi(x) = max(0, 1 - |x - x_m| / half_width_m)` (hats `half_width_m`
/// apart interpolate a correction linearly between their centres), or the cubic B-spline
/// on knots `half_width_m` apart (hats that far apart make a correction that is a cubic
/// spline, twice continuously differentiable, as a measured profile read through a cubic
/// spline is).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileHat {
    /// Centre, m.
    pub x_m: f64,
    /// Half width, m (> 0); of a cubic B-spline its knot spacing (it reaches twice as far).
    pub half_width_m: f64,
    /// The hat's shape.
    pub shape: HatShape,
}

/// The shape of a [`ProfileHat`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HatShape {
    /// Linear: `max(0, 1 - |t|)`, `t = (x - x_m) / half_width_m`.
    #[default]
    Linear,
    /// The uniform cubic B-spline: `(4 - 6 t^2 + 3 |t|^3) / 6` for `|t| < 1`,
    /// `(2 - |t|)^3 / 6` for `1 <= |t| < 2`, 0 beyond.
    CubicBSpline,
}

impl ProfileHat {
    /// `phi(x)` at `x` (m).
    #[inline]
    pub fn at(&self, x: f64) -> f64 {
        let t = (x - self.x_m).abs() / self.half_width_m;
        match self.shape {
            HatShape::Linear => (1.0 - t).max(0.0),
            HatShape::CubicBSpline if t < 1.0 => (4.0 - 6.0 * t * t + 3.0 * t * t * t) / 6.0,
            HatShape::CubicBSpline if t < 2.0 => (2.0 - t).powi(3) / 6.0,
            HatShape::CubicBSpline => 0.0,
        }
    }

    /// How far from its centre `phi` is not zero, m.
    pub fn reach_m(&self) -> f64 {
        match self.shape {
            HatShape::Linear => self.half_width_m,
            HatShape::CubicBSpline => 2.0 * self.half_width_m,
        }
    }
}

impl SupportParam {
    /// A factor on the stiffness of every fastener of `rail`, at factor `current` (the
    /// derivative of each fastener's stiffness is its stiffness / `current`).
    pub fn stiffness_scale(rail: &crate::rail::RailBeam, current: f64) -> Self {
        Self::scale(rail, current, true)
    }

    /// A factor on the damping of every fastener of `rail`, at factor `current`.
    pub fn damping_scale(rail: &crate::rail::RailBeam, current: f64) -> Self {
        Self::scale(rail, current, false)
    }

    fn scale(rail: &crate::rail::RailBeam, current: f64, stiffness: bool) -> Self {
        Self {
            terms: rail
                .fasteners
                .iter()
                .enumerate()
                .map(|(i, f)| FastenerTerm {
                    fastener: i,
                    dk_n_per_m: if stiffness {
                        f.stiffness_n_per_m / current
                    } else {
                        0.0
                    },
                    dc_n_s_per_m: if stiffness {
                        0.0
                    } else {
                        f.damping_n_s_per_m / current
                    },
                })
                .collect(),
            profile: None,
        }
    }
}

/// How far beyond the margin a moved row window reaches ahead, m (it moves in jumps).
const ROW_SLACK_M: f64 = 2.0;

/// One parameter as the recursion uses it: the entries of `-dK/dp` and `-dC/dp` (a point
/// fastener is one diagonal entry on its displacement DOF, a rail pad the entries of its
/// support matrix; a term at a clamped end has no effect and is dropped).
#[derive(Debug, Clone, PartialEq)]
struct Param {
    /// (row DOF, column DOF, `-dk/dp` N/m, `-dc/dp` N s/m); both triangles listed.
    terms: Vec<(usize, usize, f64, f64)>,
    /// Positions of its first and last fastener (and of its profile hat's ends), m.
    x_range: (f64, f64),
    /// Its hat on the rail profile.
    profile: Option<ProfileHat>,
}

/// Forward sensitivities `d(state)/d(gamma_k)` for a list of fasteners, in step with a
/// [`Simulation`] of the same scenario.
#[derive(Debug, Clone)]
pub struct Sensitivities {
    params: Vec<Param>,
    m: usize,
    n: usize,
    steps: u64,
    nm: Newmark,
    /// LDL^T of `K_hat` on the rows carried (`rows`; the whole rail by default).
    k_hat: BandedLdl,
    /// `K_hat` itself, for the factors of moved row windows.
    k_hat_matrix: SymBanded,
    /// The rail DOFs carried: `rows.0 .. rows.1`; the others are zero.
    rows: (usize, usize),
    /// How far the carried rows reach beyond the outer wheelsets, m (`None`: every row).
    row_margin_m: Option<f64>,
    mass_rows: Vec<[f64; 2 * BAND + 1]>,
    damping_diag: Vec<f64>,
    /// Rows of the pads' damping matrix (rail pads only; empty for point fasteners).
    pad_damping_rows: Vec<[f64; 2 * BAND + 1]>,
    vehicle_mass: Mat10,
    vehicle_damping: Mat10,
    vehicle_inv: Mat10,
    /// Wheel block of `K_hat_V^{-1}`.
    h: Matrix4<f64>,
    hertz: HertzContact,
    cache_element: [usize; 4],
    /// Per wheel, per element DOF: the column of `K_hat_T^{-1}`.
    columns: [[Vec<f64>; 4]; 4],
    /// Per wheel: `K_hat_T^{-1} N_j` at the current point.
    wheel_response: [Vec<f64>; 4],
    points: [RailPoint; 4],
    sq: Vec<f64>,
    sv: Vec<f64>,
    sa: Vec<f64>,
    work: Vec<f64>,
    work2: Vec<f64>,
    /// Scratch of the pads' damping product (rail pads only).
    work3: Vec<f64>,
    tz: VehicleMat,
    tv: VehicleMat,
    ta: VehicleMat,
    /// Per wheel: contact force sensitivities, N per unit gamma.
    df: [Vec<f64>; 4],
    /// Reach of a parameter's influence beyond the vehicle, m (`None`: every parameter is
    /// carried through the whole run). See [`Sensitivities::set_reach`].
    reach_m: Option<f64>,
    /// Per parameter: carried in this step; retired (the vehicle has left its reach).
    active: Vec<bool>,
    retired: Vec<bool>,
    /// The active parameters as ranges of consecutive indices.
    ranges: Vec<std::ops::Range<usize>>,
}

fn mismatch(reason: impl Into<String>) -> ModelError {
    ModelError::StateMismatch {
        reason: reason.into(),
    }
}

/// Rows of a banded matrix as 7 coefficients for columns `i - 3 ..= i + 3` (0 off the matrix).
fn band_rows(a: &SymBanded) -> Vec<[f64; 2 * BAND + 1]> {
    let n = a.n();
    (0..n)
        .map(|i| {
            let mut r = [0.0; 2 * BAND + 1];
            for (c, v) in r.iter_mut().enumerate() {
                let j = i as i64 - BAND as i64 + c as i64;
                if j >= 0 && (j as usize) < n {
                    *v = a.get(i, j as usize);
                }
            }
            r
        })
        .collect()
}

/// `Y = A X` for a banded `A` given by [`band_rows`] and `n x m` row-major `X`, `Y`, in the
/// columns `cols` and the rows `lo .. hi` (the others of `Y` are left as they are; `X`
/// counts as zero outside the rows).
fn band_mul_many(
    rows: &[[f64; 2 * BAND + 1]],
    x: &[f64],
    y: &mut [f64],
    m: usize,
    cols: &[std::ops::Range<usize>],
    (lo, n): (usize, usize),
) {
    for (i, row) in rows.iter().enumerate().take(n).skip(lo) {
        let out = &mut y[i * m..(i + 1) * m];
        for cr in cols {
            out[cr.clone()].iter_mut().for_each(|v| *v = 0.0);
        }
        for (c, &a) in row.iter().enumerate() {
            let j = i as i64 - BAND as i64 + c as i64;
            if a == 0.0 || j < lo as i64 || j as usize >= n {
                continue;
            }
            let xj = &x[j as usize * m..(j as usize + 1) * m];
            for cr in cols {
                for (o, v) in out[cr.clone()].iter_mut().zip(&xj[cr.clone()]) {
                    *o += a * v;
                }
            }
        }
    }
}

/// The rearmost and the foremost of the wheelsets at `wheels_x` (m).
fn vehicle_span(wheels_x: [f64; 4]) -> (f64, f64) {
    wheels_x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(r, f), &x| {
            (r.min(x), f.max(x))
        })
}

/// Ranges of consecutive `true` indices.
fn runs(flags: &[bool]) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, &f) in flags.iter().enumerate() {
        match (f, start) {
            (true, None) => start = Some(i),
            (false, Some(a)) => {
                out.push(a..i);
                start = None;
            }
            _ => {}
        }
    }
    if let Some(a) = start {
        out.push(a..flags.len());
    }
    out
}

/// `sum_k N_k x[dof_k, p]` for column `p` of an `n x m` row-major field.
#[inline]
fn interpolate_col(pt: &RailPoint, x: &[f64], m: usize, p: usize) -> f64 {
    let mut s = 0.0;
    for k in 0..4 {
        s += pt.weights[k] * x[pt.dofs[k] * m + p];
    }
    s
}

fn interpolate_all(pt: &RailPoint, x: &[f64], m: usize, out: &mut [f64]) {
    assert_eq!(
        out.len(),
        m,
        "read-out length must equal the number of parameters"
    );
    for (p, o) in out.iter_mut().enumerate() {
        *o = interpolate_col(pt, x, m, p);
    }
}

impl Sensitivities {
    /// Starts the sensitivities of `sim` (which must be at its static start, t = 0) with
    /// respect to the gamma of the fasteners `fasteners` (indices into
    /// `sim.rail().fasteners`).
    pub fn new(sim: &Simulation, fasteners: &[usize]) -> Result<Self, ModelError> {
        let rail = sim.rail();
        let t = &sim.scenario().track;
        let params = fasteners
            .iter()
            .map(|&k| {
                let f = rail.fasteners.get(k);
                SupportParam {
                    terms: vec![FastenerTerm {
                        fastener: k,
                        dk_n_per_m: -f.map_or(1.0, |f| f.stiffness_factor)
                            * t.fastener_stiffness_n_per_m,
                        dc_n_s_per_m: -f.map_or(1.0, |f| f.damping_factor)
                            * t.fastener_damping_n_s_per_m,
                    }],
                    profile: None,
                }
            })
            .collect::<Vec<_>>();
        Self::of_support(sim, &params)
    }

    /// Starts the sensitivities of `sim` (at its static start) with respect to general
    /// support parameters ([`SupportParam`]).
    pub fn of_support(sim: &Simulation, support: &[SupportParam]) -> Result<Self, ModelError> {
        let st = sim.state();
        if st.steps_total != 0 {
            return Err(mismatch(
                "sensitivities start from the static start (no step taken yet)",
            ));
        }
        let rail = sim.rail();
        let sc = sim.scenario();
        let n = rail.n_dofs();
        let m = support.len();
        let mut params = Vec::with_capacity(m);
        for sp in support {
            let mut terms = Vec::with_capacity(sp.terms.len());
            let mut x_range = (f64::INFINITY, f64::NEG_INFINITY);
            for term in &sp.terms {
                let f = rail.fasteners.get(term.fastener).ok_or_else(|| {
                    ModelError::InvalidParameter {
                        key: "fastener index".into(),
                        value: term.fastener.to_string(),
                        allowed: format!("0 ..= {}", rail.fasteners.len().saturating_sub(1)),
                    }
                })?;
                if rail.pad_damping.is_none() {
                    if let Some(i) = rail.u_dof(f.node) {
                        terms.push((i, i, -term.dk_n_per_m, -term.dc_n_s_per_m));
                        x_range = (x_range.0.min(f.x_m), x_range.1.max(f.x_m));
                    }
                } else {
                    let pattern = rail.support_pattern(f.x_m);
                    for &(i, j, w) in &pattern {
                        let (dk, dc) = (-term.dk_n_per_m * w, -term.dc_n_s_per_m * w);
                        terms.push((i, j, dk, dc));
                        if i != j {
                            terms.push((j, i, dk, dc));
                        }
                    }
                    if !pattern.is_empty() {
                        x_range = (x_range.0.min(f.x_m), x_range.1.max(f.x_m));
                    }
                }
            }
            if let Some(h) = sp.profile {
                if !(h.half_width_m > 0.0 && h.half_width_m.is_finite() && h.x_m.is_finite()) {
                    return Err(ModelError::InvalidParameter {
                        key: "profile hat".into(),
                        value: format!("centre {} m, half width {} m", h.x_m, h.half_width_m),
                        allowed: "a finite centre and a finite half width > 0".into(),
                    });
                }
                x_range = (
                    x_range.0.min(h.x_m - h.reach_m()),
                    x_range.1.max(h.x_m + h.reach_m()),
                );
            }
            params.push(Param {
                terms,
                x_range,
                profile: sp.profile,
            });
        }
        let not_pd = |what: &str| ModelError::InvalidParameter {
            key: "track".into(),
            value: "the assembled rail".into(),
            allowed: format!("a positive-definite {what}"),
        };
        // The same effective stiffness as the simulation's step operator.
        let nm = Newmark::average_acceleration(sc.run.dt_s);
        let mut k_hat = rail.stiffness.plus_scaled(nm.a0, &rail.mass);
        for (i, c) in rail.damping_diag.iter().enumerate() {
            k_hat.lower[i][0] += nm.a1 * c;
        }
        if let Some(c) = &rail.pad_damping {
            k_hat = k_hat.plus_scaled(nm.a1, c);
        }
        let k_hat_matrix = k_hat;
        let k_hat = k_hat_matrix
            .factor()
            .ok_or_else(|| not_pd("effective stiffness"))?;
        let veh = sim.vehicle();
        let kv = veh.stiffness + veh.mass * nm.a0 + veh.damping * nm.a1;
        let vehicle_inv = kv
            .cholesky()
            .ok_or_else(|| mismatch("the vehicle's effective stiffness is not positive definite"))?
            .inverse();
        let mut h = Matrix4::zeros();
        for j in 0..4 {
            for i in 0..4 {
                h[(j, i)] = vehicle_inv[(wheel_dof(j), wheel_dof(i))];
            }
        }
        let points = sim.wheelset_x_m().map(|x| rail.locate(x));
        let col = || vec![0.0; n];
        let mut s = Self {
            params,
            m,
            n,
            steps: 0,
            nm,
            k_hat,
            k_hat_matrix,
            rows: (0, n),
            row_margin_m: None,
            mass_rows: band_rows(&rail.mass),
            damping_diag: rail.damping_diag.clone(),
            pad_damping_rows: rail.pad_damping.as_ref().map_or(Vec::new(), band_rows),
            vehicle_mass: veh.mass,
            vehicle_damping: veh.damping,
            vehicle_inv,
            h,
            hertz: HertzContact {
                constant_n_per_m1_5: sc.contact.hertz_constant_n_per_m1_5,
            },
            cache_element: [usize::MAX; 4],
            columns: std::array::from_fn(|_| [col(), col(), col(), col()]),
            wheel_response: std::array::from_fn(|_| col()),
            points,
            sq: vec![0.0; n * m],
            sv: vec![0.0; n * m],
            sa: vec![0.0; n * m],
            work: vec![0.0; n * m],
            work2: vec![0.0; n * m],
            work3: if rail.pad_damping.is_some() {
                vec![0.0; n * m]
            } else {
                Vec::new()
            },
            tz: VehicleMat::zeros(m),
            tv: VehicleMat::zeros(m),
            ta: VehicleMat::zeros(m),
            df: std::array::from_fn(|_| vec![0.0; m]),
            reach_m: None,
            active: vec![true; m],
            retired: vec![false; m],
            ranges: runs(&vec![true; m]),
        };
        s.static_start(sim)?;
        Ok(s)
    }

    /// Sensitivities of the static start (see the module doc).
    fn static_start(&mut self, sim: &Simulation) -> Result<(), ModelError> {
        let (n, m) = (self.n, self.m);
        let rail = sim.rail();
        let u0 = &sim.state().rail_q;
        let k = rail.static_factor()?;
        // K s0 = k_f u0_i e_i
        let mut forcing = vec![0.0; n * m];
        for (p, par) in self.params.iter().enumerate() {
            for &(i, j, kf, _) in &par.terms {
                forcing[i * m + p] += kf * u0[j];
            }
        }
        self.sq.copy_from_slice(&forcing);
        k.solve_many_in_place(&mut self.sq, m);
        // rail accelerations: M a = F - K u (v = 0): M da = k_f u0_i e_i - K s0 (~0)
        band_mul_many(
            &band_rows(&rail.stiffness),
            &self.sq,
            &mut self.work,
            m,
            std::slice::from_ref(&(0..m)),
            (0, n),
        );
        for (a, (f, ks)) in self.sa.iter_mut().zip(forcing.iter().zip(&self.work)) {
            *a = f - ks;
        }
        let mf = rail
            .mass
            .factor()
            .ok_or_else(|| ModelError::InvalidParameter {
                key: "track.rail_mass_kg_per_m".into(),
                value: format!("{}", sim.scenario().track.rail_mass_kg_per_m),
                allowed: "a value giving a positive-definite mass matrix".into(),
            })?;
        mf.solve_many_in_place(&mut self.sa, m);
        // vehicle: wheels follow the rail; dz_r = -K_rr^{-1} K_rw dz_w
        let veh = sim.vehicle();
        let k_rr = veh.stiffness.fixed_view::<6, 6>(0, 0).into_owned();
        let k_rw = veh.stiffness.fixed_view::<6, 4>(0, 6).into_owned();
        let chol = k_rr
            .cholesky()
            .ok_or_else(|| mismatch("the sprung vehicle's stiffness is not positive definite"))?;
        let x0 = sim.wheelset_x_m();
        for p in 0..m {
            // the wheels sit on the rail and on the profile under them
            let hat = self.params[p].profile;
            let dzw = Vector4::from_fn(|j, _| {
                interpolate_col(&self.points[j], &self.sq, m, p) + hat.map_or(0.0, |h| h.at(x0[j]))
            });
            let dzr = chol.solve(&(-(k_rw * dzw)));
            for r in 0..6 {
                self.tz[(r, p)] = dzr[r];
            }
            for j in 0..4 {
                self.tz[(wheel_dof(j), p)] = dzw[j];
            }
        }
        // M_V a = F_g - K_V z - P^T f with f fixed: M_V da = -K_V dz
        let kz = veh.stiffness * &self.tz;
        for r in 0..VEHICLE_DOFS {
            let mr = veh.mass[(r, r)];
            for p in 0..m {
                self.ta[(r, p)] = -kz[(r, p)] / mr;
            }
        }
        Ok(())
    }

    /// Number of parameters (fasteners).
    pub fn n_params(&self) -> usize {
        self.m
    }

    /// Carries a parameter only while the vehicle is within `reach_m` of its fasteners:
    /// from when the front wheelset comes within `reach_m` of its first fastener until the
    /// rear wheelset is `reach_m` past its last one; before and after, its sensitivities are
    /// taken as zero (a parameter on every fastener, such as a global stiffness factor, is
    /// carried throughout). A fastener's influence on the rail under a load decays as
    /// `exp(-beta x)` (`beta` about 1 /m on the paper's track) and the vehicle's response
    /// to it decays after the vehicle has passed, so the truncation error falls fast with
    /// the reach (measured in the tests). Call at the static start, before any step.
    pub fn set_reach(&mut self, sim: &Simulation, reach_m: f64) {
        self.reach_m = Some(reach_m);
        self.update_activity(vehicle_span(sim.wheelset_x_m()));
    }

    /// Carries only the rail DOFs within `margin_m` of the outer wheelsets (a window that
    /// moves with the vehicle, solved with the factor of its own block of `K_hat`); the
    /// others are taken as zero. `K_hat = K + a0 M + a1 C` is dominated by the mass term
    /// (`a0 = 4 / dt^2`), so one step's response to a load decays within a fraction of a
    /// metre; what reaches further is the rail's waves, damped by the fasteners. The
    /// truncation error falls with the margin (measured in the tests). Call at the static
    /// start, before any step.
    ///
    /// With a row window the simulation may solve a moving window of rail too
    /// (`run.moving_window`), if that reaches at least as far (`run.window_margin_m >=
    /// margin_m`): the sensitivities then read its state only where it is solved.
    pub fn set_row_window(&mut self, sim: &Simulation, margin_m: f64) -> Result<(), ModelError> {
        let run = &sim.scenario().run;
        if run.moving_window && run.window_margin_m < margin_m {
            return Err(ModelError::InvalidParameter {
                key: "run.window_margin_m".into(),
                value: format!("{}", run.window_margin_m),
                allowed: format!(
                    ">= the sensitivities' row margin {margin_m} m (the rows they carry must be solved)"
                ),
            });
        }
        self.row_margin_m = Some(margin_m);
        self.update_rows(sim.rail(), vehicle_span(sim.wheelset_x_m()))
    }

    /// The rows the vehicle spanning `(rear, front)` (m) on `rail` needs (see
    /// [`Self::set_row_window`]); moves the window (zeroing the rows it leaves, refactoring
    /// its block) if they are not covered.
    fn update_rows(
        &mut self,
        rail: &RailBeam,
        (rear, front): (f64, f64),
    ) -> Result<(), ModelError> {
        let Some(margin) = self.row_margin_m else {
            return Ok(());
        };
        let need_lo = rail.interior_node(rear - margin, false);
        let need_hi = rail.interior_node(front + margin, true);
        let (lo, hi) = self.rows;
        let (lo_node, hi_node) = RailBeam::window_nodes(lo, hi);
        let whole = (lo, hi) == (0, self.n);
        if !whole && lo_node <= need_lo && hi_node >= need_hi {
            return Ok(());
        }
        // a new window reaching a slack further ahead, so that it moves in jumps
        let slack = rail.interior_node(front + margin + ROW_SLACK_M, true);
        let (new_lo, new_hi) = RailBeam::node_window_dofs(need_lo, slack);
        let m = self.m;
        for i in (lo..hi).filter(|&i| i < new_lo || i >= new_hi) {
            for f in [&mut self.sq, &mut self.sv, &mut self.sa] {
                f[i * m..(i + 1) * m].iter_mut().for_each(|v| *v = 0.0);
            }
        }
        for r in &mut self.wheel_response {
            r.iter_mut().for_each(|v| *v = 0.0);
        }
        if !self
            .k_hat_matrix
            .factor_window_into(new_lo, new_hi, &mut self.k_hat)
        {
            return Err(mismatch(
                "the effective stiffness of a row window is not positive definite",
            ));
        }
        self.rows = (new_lo, new_hi);
        self.cache_element = [usize::MAX; 4];
        Ok(())
    }

    /// Parameters carried in the last step.
    pub fn active_params(&self) -> usize {
        self.active.iter().filter(|&&a| a).count()
    }

    /// Whether every parameter is retired (the vehicle has left the reach of all of them:
    /// their sensitivities are zero from now on).
    pub fn all_retired(&self) -> bool {
        self.reach_m.is_some() && self.retired.iter().all(|&r| r)
    }

    fn zero_param(&mut self, p: usize) {
        let m = self.m;
        for i in 0..self.n {
            self.sq[i * m + p] = 0.0;
            self.sv[i * m + p] = 0.0;
            self.sa[i * m + p] = 0.0;
        }
        for r in 0..VEHICLE_DOFS {
            self.tz[(r, p)] = 0.0;
            self.tv[(r, p)] = 0.0;
            self.ta[(r, p)] = 0.0;
        }
        for d in &mut self.df {
            d[p] = 0.0;
        }
    }

    /// Which parameters the vehicle spanning `(rear, front)` (m) reaches (see
    /// [`Self::set_reach`]).
    fn update_activity(&mut self, (rear, front): (f64, f64)) {
        let Some(reach) = self.reach_m else {
            return;
        };
        let mut changed = false;
        for p in 0..self.m {
            if self.retired[p] {
                continue;
            }
            let (x0, x1) = self.params[p].x_range;
            let gone = rear > x1 + reach;
            let on = !gone && front >= x0 - reach;
            if gone {
                self.retired[p] = true;
            }
            if on != self.active[p] {
                changed = true;
                if self.active[p] {
                    self.zero_param(p);
                }
                self.active[p] = on;
            }
        }
        if changed {
            self.ranges = runs(&self.active);
        }
    }

    fn ensure_columns(&mut self, w: usize) {
        let p = self.points[w];
        if self.cache_element[w] == p.element {
            return;
        }
        let (lo, hi) = self.rows;
        for k in 0..4 {
            let col = &mut self.columns[w][k];
            col.iter_mut().for_each(|c| *c = 0.0);
            let d = p.dofs[k];
            if d >= lo && d < hi {
                col[d] = 1.0;
                self.k_hat.solve_in_place(&mut col[lo..hi]);
            }
        }
        self.cache_element[w] = p.element;
    }

    /// Advances the sensitivities over the step that `sim` has just taken
    /// ([`Simulation::step`], a full step).
    pub fn step(&mut self, sim: &Simulation) -> Result<(), ModelError> {
        let st = sim.state();
        if st.steps_total != self.steps + 1 || st.anchor_time_s != 0.0 {
            return Err(mismatch(format!(
                "sensitivities follow full steps one at a time: at step {}, the model is at step {} (anchor {} s)",
                self.steps, st.steps_total, st.anchor_time_s
            )));
        }
        let (m, nm) = (self.m, self.nm);
        if sim.scenario().run.moving_window && self.row_margin_m.is_none() {
            return Err(mismatch(
                "the run solves a moving window of rail: the sensitivities need a row window (set_row_window) to follow it",
            ));
        }
        let span = vehicle_span(sim.wheelset_x_m());
        self.update_activity(span);
        self.update_rows(sim.rail(), span)?;
        let (lo, hi) = self.rows;
        let cols = std::mem::take(&mut self.ranges);
        // 1. R = M (a0 s + a2 v + a3 a) + C (a1 s + a4 v + a5 a) + e_i (k_f u1_i + c_f v1_i)
        for i in lo..hi {
            for cr in &cols {
                let row = i * m + cr.start..i * m + cr.end;
                for (h, ((q, v), a)) in self.work[row.clone()].iter_mut().zip(
                    self.sq[row.clone()]
                        .iter()
                        .zip(&self.sv[row.clone()])
                        .zip(&self.sa[row]),
                ) {
                    *h = nm.a0 * q + nm.a2 * v + nm.a3 * a;
                }
            }
        }
        band_mul_many(
            &self.mass_rows,
            &self.work,
            &mut self.work2,
            m,
            &cols,
            (lo, hi),
        );
        let r = &mut self.work2;
        for (i, &c) in self.damping_diag.iter().enumerate().take(hi).skip(lo) {
            if c == 0.0 {
                continue;
            }
            for cr in &cols {
                let row = i * m + cr.start..i * m + cr.end;
                for (((ri, q), v), a) in r[row.clone()]
                    .iter_mut()
                    .zip(&self.sq[row.clone()])
                    .zip(&self.sv[row.clone()])
                    .zip(&self.sa[row])
                {
                    *ri += c * (nm.a1 * q + nm.a4 * v + nm.a5 * a);
                }
            }
        }
        if !self.pad_damping_rows.is_empty() {
            // the pads' damping is banded: R += C (a1 s + a4 v + a5 a)
            for i in lo..hi {
                for cr in &cols {
                    let row = i * m + cr.start..i * m + cr.end;
                    for (h, ((q, v), a)) in self.work[row.clone()].iter_mut().zip(
                        self.sq[row.clone()]
                            .iter()
                            .zip(&self.sv[row.clone()])
                            .zip(&self.sa[row]),
                    ) {
                        *h = nm.a1 * q + nm.a4 * v + nm.a5 * a;
                    }
                }
            }
            band_mul_many(
                &self.pad_damping_rows,
                &self.work,
                &mut self.work3,
                m,
                &cols,
                (lo, hi),
            );
            for i in lo..hi {
                for cr in &cols {
                    let row = i * m + cr.start..i * m + cr.end;
                    for (ri, c) in r[row.clone()].iter_mut().zip(&self.work3[row]) {
                        *ri += c;
                    }
                }
            }
        }
        for (p, par) in self.params.iter().enumerate() {
            if !self.active[p] {
                continue;
            }
            for &(i, j, kf, cf) in &par.terms {
                if i >= lo && i < hi {
                    r[i * m + p] += kf * st.rail_q[j] + cf * st.rail_v[j];
                }
            }
        }
        // s_free = K_hat^{-1} R
        self.k_hat
            .solve_many_in_place_cols(&mut r[lo * m..hi * m], m, &cols);
        // 2. vehicle free response
        let hm = &self.tz * nm.a0 + &self.tv * nm.a2 + &self.ta * nm.a3;
        let hc = &self.tz * nm.a1 + &self.tv * nm.a4 + &self.ta * nm.a5;
        let z_free = self.vehicle_inv * (self.vehicle_mass * hm + self.vehicle_damping * hc);
        // 3. linearised contact: (I + A F') ddelta = dd
        let rail = sim.rail();
        self.points = sim.wheelset_x_m().map(|x| rail.locate(x));
        for w in 0..4 {
            self.ensure_columns(w);
            let pt = self.points[w];
            let resp = &mut self.wheel_response[w][lo..hi];
            resp.iter_mut().for_each(|v| *v = 0.0);
            for b in 0..4 {
                let wb = pt.weights[b];
                if wb != 0.0 {
                    for (o, c) in resp.iter_mut().zip(&self.columns[w][b][lo..hi]) {
                        *o += wb * c;
                    }
                }
            }
        }
        let mut a = self.h;
        for i in 0..4 {
            for j in 0..4 {
                a[(j, i)] += self.points[j].interpolate(&self.wheel_response[i]);
            }
        }
        let kc = Vector4::from_fn(|j, _| self.hertz.stiffness_n_per_m(st.approach_m[j]));
        let jac = Matrix4::identity() + a * Matrix4::from_diagonal(&kc);
        let lu = jac.lu();
        let s_free = &self.work2;
        let wheel_x = sim.wheelset_x_m();
        for p in cols.iter().flat_map(|c| c.clone()) {
            // d = z_free - u_free - r(x): a profile hat lowers the approach where it lifts the
            // rail's top
            let hat = self.params[p].profile;
            let dd = Vector4::from_fn(|j, _| {
                z_free[(wheel_dof(j), p)]
                    - interpolate_col(&self.points[j], s_free, m, p)
                    - hat.map_or(0.0, |h| h.at(wheel_x[j]))
            });
            let ddelta = lu.solve(&dd).ok_or_else(|| ModelError::NonFinite {
                time_s: sim.time_s(),
                what: "the linearised contact problem of the sensitivities".into(),
            })?;
            for j in 0..4 {
                self.df[j][p] = kc[j] * ddelta[j];
            }
        }
        // 4. s1 = s_free + sum_j (K_hat^{-1} N_j) df_j ; z1 = z_free - K_hat_V^{-1} P^T df
        let s1 = &mut self.work2;
        for i in lo..hi {
            let row = &mut s1[i * m..(i + 1) * m];
            for j in 0..4 {
                let wij = self.wheel_response[j][i];
                if wij != 0.0 {
                    for cr in &cols {
                        for (o, d) in row[cr.clone()].iter_mut().zip(&self.df[j][cr.clone()]) {
                            *o += wij * d;
                        }
                    }
                }
            }
        }
        let mut z1 = z_free;
        for j in 0..4 {
            let col = self.vehicle_inv.column(wheel_dof(j));
            for p in 0..m {
                let d = self.df[j][p];
                for r in 0..VEHICLE_DOFS {
                    z1[(r, p)] -= col[r] * d;
                }
            }
        }
        // Newmark updates: a1 = a0 (s1 - s) - a2 v - a3 a ; v1 = v + a6 a + a7 a1
        for i in lo..hi {
            for cr in &cols {
                let row = i * m + cr.start..i * m + cr.end;
                for (((q, v), a), q1) in self.sq[row.clone()]
                    .iter_mut()
                    .zip(self.sv[row.clone()].iter_mut())
                    .zip(self.sa[row.clone()].iter_mut())
                    .zip(s1[row].iter())
                {
                    let a_new = nm.a0 * (q1 - *q) - nm.a2 * *v - nm.a3 * *a;
                    *v += nm.a6 * *a + nm.a7 * a_new;
                    *a = a_new;
                    *q = *q1;
                }
            }
        }
        self.ranges = cols;
        let a_new = (&z1 - &self.tz) * nm.a0 - &self.tv * nm.a2 - &self.ta * nm.a3;
        self.tv += &self.ta * nm.a6 + &a_new * nm.a7;
        self.ta = a_new;
        self.tz = z1;
        if !self.sq[lo * m..hi * m].iter().all(|v| v.is_finite()) {
            return Err(ModelError::NonFinite {
                time_s: sim.time_s(),
                what: "the rail sensitivities".into(),
            });
        }
        self.steps += 1;
        Ok(())
    }

    // ----- read-outs: one value per parameter, in the order given to `new` -----

    /// `d u(x) / d gamma_k` of the rail displacement at a point (from `rail().locate(x)`),
    /// m per unit gamma.
    pub fn rail_displacement(&self, point: &RailPoint, out: &mut [f64]) {
        interpolate_all(point, &self.sq, self.m, out);
    }

    /// `d a(x) / d gamma_k` of the rail acceleration at a point, m/s^2 per unit gamma.
    pub fn rail_acceleration(&self, point: &RailPoint, out: &mut [f64]) {
        interpolate_all(point, &self.sa, self.m, out);
    }

    /// Sensitivity of the rail displacement under wheelset `w` (0-based), m per unit gamma.
    pub fn rail_displacement_under_wheel(&self, w: usize, out: &mut [f64]) {
        interpolate_all(&self.points[w], &self.sq, self.m, out);
    }

    /// Sensitivity of the contact force of wheelset `w` (0-based), N per unit gamma.
    pub fn contact_force(&self, w: usize, out: &mut [f64]) {
        out.copy_from_slice(&self.df[w]);
    }

    /// Sensitivity of the vertical acceleration of wheelset `w` (0-based),
    /// m/s^2 per unit gamma.
    pub fn wheelset_acceleration(&self, w: usize, out: &mut [f64]) {
        for (p, o) in out.iter_mut().enumerate() {
            *o = self.ta[(wheel_dof(w), p)];
        }
    }

    /// Sensitivity of vehicle DOF `dof` (see `VEHICLE_DOF_NAMES`), m or rad per unit gamma.
    pub fn vehicle_displacement(&self, dof: usize, out: &mut [f64]) {
        for (p, o) in out.iter_mut().enumerate() {
            *o = self.tz[(dof, p)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{HatShape, ProfileHat};

    /// The cubic hat is the uniform cubic B-spline: 2/3 at its centre and 1/6 at the next
    /// knots, zero from two knots on; a row of them sums to 1 and to `x` weighted by their
    /// centres (the B-splines reproduce linear functions); and its first and second
    /// derivatives are continuous at the knots.
    #[test]
    fn a_cubic_hat_is_the_uniform_b_spline() {
        let h = 0.25;
        let hat = |k: i32| ProfileHat {
            x_m: 1.0 + h * f64::from(k),
            half_width_m: h,
            shape: HatShape::CubicBSpline,
        };
        let c = hat(0);
        for (x, want) in [
            (1.0, 2.0 / 3.0),
            (1.25, 1.0 / 6.0),
            (0.75, 1.0 / 6.0),
            (1.5, 0.0),
            (0.3, 0.0),
        ] {
            assert!(
                (c.at(x) - want).abs() < 1e-15,
                "phi({x}) = {}, not {want}",
                c.at(x)
            );
        }
        assert_eq!(c.reach_m(), 2.0 * h);
        let row: Vec<ProfileHat> = (-10..=10).map(hat).collect();
        for i in 0..400 {
            let x = 1.0 - 1.5 + 3.0 * f64::from(i) / 400.0 + 1e-3;
            let (s0, s1) = row
                .iter()
                .fold((0.0, 0.0), |(a, b), r| (a + r.at(x), b + r.x_m * r.at(x)));
            assert!((s0 - 1.0).abs() < 1e-14, "sum at {x}: {s0}");
            assert!((s1 - x).abs() < 1e-13, "first moment at {x}: {s1}");
        }
        // one-sided differences of phi, phi' and phi'' on both sides of each knot
        let e = 1e-4;
        for knot in [-2.0, -1.0, 0.0, 1.0, 2.0] {
            let x = 1.0 + knot * h;
            let d1 = |x: f64| (c.at(x + e) - c.at(x - e)) / (2.0 * e);
            let d2 = |x: f64| (c.at(x + e) - 2.0 * c.at(x) + c.at(x - e)) / (e * e);
            let (l, r) = (x - 3.0 * e, x + 3.0 * e);
            // phi changes by at most |phi'| 6e = 2 / (3 h) 6e between l and r
            let allowed = 2.0 / (3.0 * h) * 6.0 * e * 1.5;
            assert!(
                (c.at(l) - c.at(r)).abs() < allowed,
                "phi jumps at knot {knot}"
            );
            // phi' by at most |phi''| 6e = 2 / h^2 6e
            assert!(
                (d1(l) - d1(r)).abs() < 2.0 / (h * h) * 6.0 * e * 1.5,
                "phi' jumps at knot {knot}: {} vs {}",
                d1(l),
                d1(r)
            );
            // phi'' changes by at most |phi'''| 6e = 3/h^3 6e over the 6e between l and r
            let allowed = 3.0 / (h * h * h) * 6.0 * e * 1.5;
            assert!(
                (d2(l) - d2(r)).abs() < allowed,
                "phi'' jumps at knot {knot}: {} vs {}",
                d2(l),
                d2(r)
            );
        }
        // the linear hat as before
        let lin = ProfileHat {
            shape: HatShape::Linear,
            ..c
        };
        assert_eq!(
            (lin.at(1.0), lin.at(1.125), lin.at(1.3), lin.reach_m()),
            (1.0, 0.5, 0.0, h)
        );
    }
}
