//! The parameter vector: where each parameter sits ([`Layout`]: the support `g` of the
//! candidates and the guards, the global fastener factors, per pass the speed, clock and
//! mass, per sensor a gain and an offset), its bounds and names, the start values, and the
//! Gaussian priors of a round (the healthy population on `g`, the global factors, the
//! gains).

use nalgebra::{DMatrix, DVector};
use railtwin_model::rail::RailBeam;
use railtwin_model::{HatShape, ProfileHat, Scenario};

use crate::experiment::{Candidate, ExperimentSet};
use crate::nuisance::{self, NuisanceSwitches, PassPhysics};
use crate::settings::ProfileBasis;

use super::discrepancy::Group;
use super::passes::PassData;

/// Gaussian priors: `(index, mean, sd)`.
pub(super) type Priors = Vec<(usize, f64, f64)>;

/// Positions of the parameters in the parameter vector.
#[derive(Debug, Clone)]
pub(super) struct Layout {
    /// Support parameters: the search range's candidates (tested and reported), then the
    /// guards (fitted as healthy).
    pub(super) nc: usize,
    pub(super) stiffness: Option<usize>,
    pub(super) damping: Option<usize>,
    /// The rail bending stiffness factor (global, central differences).
    pub(super) bending: Option<usize>,
    pub(super) speed: Vec<Option<usize>>,
    pub(super) clock: Vec<Option<usize>>,
    pub(super) mass: Vec<Option<usize>>,
    /// Per pass with on-board sensors: the wheelset mass and Hertz constant factors (central
    /// differences).
    pub(super) wheelset_mass: Vec<Option<usize>>,
    pub(super) hertz: Vec<Option<usize>>,
    /// Per pass with a rail profile: the shift of the given profile, m (central differences).
    pub(super) profile_shift: Vec<Option<usize>>,
    /// Per pass: the gains' basis coefficients ([`GainBasis`]).
    pub(super) gains: Vec<Option<GainBasis>>,
    pub(super) offsets: Vec<Vec<Option<usize>>>,
    /// The offsets of sensors whose zero is known ([`crate::Sensor::offset_sd`]): (index,
    /// prior standard deviation in the quantity's unit).
    pub(super) offset_priors: Vec<(usize, f64)>,
    pub(super) n: usize,
    pub(super) bounds: Vec<(f64, f64)>,
    pub(super) names: Vec<String>,
    /// Whether `g` scales the damping of a fastener as well as its stiffness.
    pub(super) support_damping: bool,
    /// Per pass with a rail profile and `profile_sd_m`: the correction of its given profile.
    pub(super) profile: Vec<Option<ProfileCorrection>>,
    /// The model-form discrepancy terms ([`super::discrepancy`]), their coefficients last.
    pub(super) discrepancy: Vec<Group>,
}

/// A correction of a pass's given rail profile: `r(x) + sum_j c_j phi_j(x)` with the hats
/// `phi_j` ([`ProfileHat`], one [`crate::settings::ProfileBasis`]) evenly spaced under the
/// wheels' path, the coefficients `c_j` (m) at `first ..`, each with the prior
/// `N(0, sd_m^2)`.
#[derive(Debug, Clone)]
pub(super) struct ProfileCorrection {
    pub(super) first: usize,
    pub(super) hats: Vec<ProfileHat>,
    pub(super) sd_m: f64,
}

impl ProfileCorrection {
    /// The coefficients' indices in the parameter vector.
    pub(super) fn indices(&self) -> std::ops::Range<usize> {
        self.first..self.first + self.hats.len()
    }

    /// Whether it is made of cubic B-splines ([`ProfileBasis::Cubic`]).
    pub(super) fn is_cubic(&self) -> bool {
        self.hats
            .first()
            .is_some_and(|h| h.shape == HatShape::CubicBSpline)
    }
}

/// The relative gains of a pass's active sensors: `gain = 1 + B z`, with one Helmert block of
/// `B` per measured quantity (the sensors of one quantity in their order), so that the gains
/// of each quantity average 1. A quantity read by one sensor only keeps the gain 1.
///
/// A common gain of the sensors of one quantity moves that quantity like a physical
/// parameter does: the deflections like the load over the fastener stiffness, the contact
/// forces like the load, the accelerations like the unsprung mass's response. Gains summing
/// to zero over all the quantities together leave each of these directions free but their
/// sum: a fit could raise the deflections' gains while lowering the accelerations' and take
/// the difference out of the car body mass and the fastener stiffness. Each quantity's own
/// zero sum closes them. What is assumed is that each kind of transducer is calibrated on
/// average, which is what a calibration certificate states.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct GainBasis {
    /// Index of the first coefficient `z_0` in the parameter vector.
    pub(super) first: usize,
    /// The active sensors (indices in the pass's sensor list), the rows of `basis`.
    pub(super) act: Vec<usize>,
    /// `act.len() x n_coef`: block Helmert, one block per quantity.
    pub(super) basis: DMatrix<f64>,
}

impl GainBasis {
    /// The pass's gain basis for the active sensors `act` of `quantities` (one per sensor),
    /// its coefficients from `first`; `None` when no quantity has two active sensors.
    pub(super) fn new<Q: PartialEq + Copy>(
        first: usize,
        act: Vec<usize>,
        quantities: &[Q],
    ) -> Option<Self> {
        let mut groups: Vec<(Q, Vec<usize>)> = Vec::new();
        for (a, &s) in act.iter().enumerate() {
            match groups.iter_mut().find(|(q, _)| *q == quantities[s]) {
                Some((_, rows)) => rows.push(a),
                None => groups.push((quantities[s], vec![a])),
            }
        }
        let n_coef: usize = groups.iter().map(|(_, r)| r.len() - 1).sum();
        if n_coef == 0 {
            return None;
        }
        let mut basis = DMatrix::zeros(act.len(), n_coef);
        let mut col = 0;
        for (_, rows) in &groups {
            let h = helmert(rows.len());
            for (i, &r) in rows.iter().enumerate() {
                for j in 0..h.ncols() {
                    basis[(r, col + j)] = h[(i, j)];
                }
            }
            col += h.ncols();
        }
        Some(Self { first, act, basis })
    }

    /// Number of coefficients.
    pub(super) fn n_coef(&self) -> usize {
        self.basis.ncols()
    }

    /// The coefficients' indices in the parameter vector.
    pub(super) fn indices(&self) -> std::ops::Range<usize> {
        self.first..self.first + self.n_coef()
    }
}

/// Orthonormal basis of the zero-sum vectors of length `n` (Helmert): `n x (n - 1)`.
pub(super) fn helmert(n: usize) -> DMatrix<f64> {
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
    pub(super) fn new(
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
        let bending = sw.rail_bending.then(|| {
            push(
                nuisance::BENDING_FACTOR_RANGE,
                "rail bending stiffness factor".into(),
            )
        });
        let (mut speed, mut clock, mut mass, mut gains, mut offsets) =
            (vec![], vec![], vec![], vec![], vec![]);
        let (mut wheelset_mass, mut hertz, mut profile_shift) = (vec![], vec![], vec![]);
        let mut offset_priors = Vec::new();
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
            let on_board = pd
                .sensors
                .iter()
                .zip(&pd.active)
                .any(|(s, a)| *a && !s.quantity.is_wayside());
            wheelset_mass.push((sw.wheelset_mass && on_board).then(|| {
                push(
                    nuisance::WHEELSET_MASS_FACTOR_RANGE,
                    format!("wheelset mass factor [{p}]"),
                )
            }));
            hertz.push((sw.hertz && on_board).then(|| {
                push(
                    nuisance::HERTZ_FACTOR_RANGE,
                    format!("hertz constant factor [{p}]"),
                )
            }));
            profile_shift.push(
                (sw.profile_shift && pd.scenario.irregularity.is_some()).then(|| {
                    push(
                        nuisance::PROFILE_SHIFT_RANGE_M,
                        format!("profile shift m [{p}]"),
                    )
                }),
            );
            let act: Vec<usize> = (0..pd.sensors.len()).filter(|&s| pd.active[s]).collect();
            let quantities: Vec<_> = pd.sensors.iter().map(|s| s.quantity).collect();
            let mut basis = sw
                .gains
                .then(|| GainBasis::new(0, act, &quantities))
                .flatten();
            if let Some(b) = &mut basis {
                let idx: Vec<usize> = (0..b.n_coef())
                    .map(|j| push((-0.5, 0.5), format!("gain basis {j} [{p}]")))
                    .collect();
                b.first = idx[0];
            }
            gains.push(basis);
            offsets.push(
                (0..pd.sensors.len())
                    .map(|s| {
                        (sw.offsets && pd.active[s]).then(|| {
                            let i = push(
                                (f64::NEG_INFINITY, f64::INFINITY),
                                format!("offset[{}] [{p}]", pd.sensors[s].column),
                            );
                            if let Some(sd) = pd.sensors[s].offset_sd {
                                offset_priors.push((i, sd));
                            }
                            i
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
            bending,
            speed,
            clock,
            mass,
            wheelset_mass,
            hertz,
            profile_shift,
            gains,
            offsets,
            offset_priors,
            n,
            bounds,
            names,
            support_damping: true,
            profile: vec![None; passes.len()],
            discrepancy: Vec::new(),
        }
    }

    /// Adds a correction of the given rail profile of every pass with one (functions of
    /// `basis` from a rear wheelset's start to the front one's end, a B-spline's knot
    /// further on each side, with the prior that gives the corrected profile the standard
    /// deviation `sd_m` at the knots), after the other parameters (before the discrepancy
    /// terms).
    pub(super) fn add_profile_correction(
        &mut self,
        passes: &[PassData],
        sd_m: f64,
        basis: ProfileBasis,
    ) {
        let (dx, extra, shape, coefficient_sd_m) = match basis {
            ProfileBasis::Linear => (super::PROFILE_HAT_SPACING_M, 0, HatShape::Linear, sd_m),
            ProfileBasis::Cubic => (
                super::PROFILE_BSPLINE_SPACING_M,
                1,
                HatShape::CubicBSpline,
                std::f64::consts::SQRT_2 * sd_m,
            ),
        };
        for (p, pd) in passes.iter().enumerate() {
            let sc = &pd.scenario;
            if sc.irregularity.is_none() {
                continue;
            }
            let off = sc.vehicle.wheelset_offsets_m();
            let x0 = sc.run.x_front_start_m + off[3];
            let x1 = sc.run.x_front_start_m + sc.run.distance_m;
            let (k0, k1) = (
                (x0 / dx).floor() as i64 - extra,
                (x1 / dx).ceil() as i64 + extra,
            );
            let hats: Vec<ProfileHat> = (k0..=k1)
                .map(|k| ProfileHat {
                    x_m: k as f64 * dx,
                    half_width_m: dx,
                    shape,
                })
                .collect();
            let first = self.bounds.len();
            for h in &hats {
                self.bounds.push((
                    -super::PROFILE_SD_MAX_M * 10.0,
                    super::PROFILE_SD_MAX_M * 10.0,
                ));
                self.names
                    .push(format!("profile correction m [{:.3} m] [{p}]", h.x_m));
            }
            self.n = self.bounds.len();
            self.profile[p] = Some(ProfileCorrection {
                first,
                hats,
                sd_m: coefficient_sd_m,
            });
        }
    }

    /// The profile correction of pass `p` at `theta`: its hats and coefficients (m).
    pub(super) fn profile_of<'t>(
        &'t self,
        theta: &'t DVector<f64>,
        p: usize,
    ) -> Option<(&'t [ProfileHat], Vec<f64>)> {
        self.profile[p]
            .as_ref()
            .map(|c| (&c.hats[..], c.indices().map(|i| theta[i]).collect()))
    }

    /// The physical nuisances of pass `p` at `theta` (1 where not estimated).
    pub(super) fn physics(&self, theta: &DVector<f64>, p: usize) -> PassPhysics {
        let get = |i: Option<usize>| i.map_or(1.0, |i| theta[i]);
        PassPhysics {
            speed_factor: get(self.speed[p]),
            mass_factor: get(self.mass[p]),
            stiffness_factor: get(self.stiffness),
            damping_factor: get(self.damping),
            bending_factor: get(self.bending),
            wheelset_mass_factor: get(self.wheelset_mass[p]),
            hertz_factor: get(self.hertz[p]),
            profile_shift_m: self.profile_shift[p].map_or(0.0, |i| theta[i]),
        }
    }

    /// Gain of each sensor of pass `p`.
    pub(super) fn gains_of(&self, theta: &DVector<f64>, p: usize, n_sensors: usize) -> Vec<f64> {
        let mut g = vec![1.0; n_sensors];
        if let Some(gb) = &self.gains[p] {
            let z = theta.rows(gb.first, gb.n_coef());
            let e = &gb.basis * z;
            for (k, &s) in gb.act.iter().enumerate() {
                g[s] = 1.0 + e[k];
            }
        }
        g
    }
}

impl Layout {
    /// The start vector: `g` = 0, the global factors and the masses 1, each pass's speed
    /// factor and clock offset (s) from `speed0` and `clock0`.
    pub(super) fn start(&self, speed0: &[f64], clock0: &[f64]) -> DVector<f64> {
        let mut theta = DVector::zeros(self.n);
        for i in self
            .stiffness
            .iter()
            .chain(&self.damping)
            .chain(&self.bending)
        {
            theta[*i] = 1.0;
        }
        for p in 0..speed0.len() {
            if let Some(i) = self.speed[p] {
                theta[i] = speed0[p];
            }
            if let Some(i) = self.clock[p] {
                theta[i] = clock0[p];
            }
            for i in [self.mass[p], self.wheelset_mass[p], self.hertz[p]]
                .into_iter()
                .flatten()
            {
                theta[i] = 1.0;
            }
        }
        theta
    }

    /// The priors of a round: the fasteners not taken as `failed` are members of the healthy
    /// population `N(0, tau_h^2)`; the global factors `N(1, GLOBAL_FACTOR_PRIOR_SD^2)`; the
    /// wheelset mass and Hertz factors `N(1, WHEELSET_MASS_PRIOR_SD^2)` and
    /// `N(1, HERTZ_PRIOR_SD^2)`; the profile shift `N(0, PROFILE_SHIFT_PRIOR_SD_M^2)`; the gain basis coefficients `N(0, GAIN_PRIOR_SD^2)`;
    /// the offsets of sensors with an `offset_sd` `N(0, offset_sd^2)`; the discrepancy coefficients
    /// `N(0, prior_sd^2)`, those of a term `dropped` pinned at zero.
    pub(super) fn priors(&self, failed: &[bool], tau_h: f64, dropped: &[bool]) -> Priors {
        let mut priors: Priors = Vec::new();
        for (k, f) in failed.iter().enumerate() {
            if !f {
                priors.push((k, 0.0, tau_h));
            }
        }
        for i in self.stiffness.iter().chain(self.damping.iter()) {
            priors.push((*i, 1.0, nuisance::GLOBAL_FACTOR_PRIOR_SD));
        }
        if let Some(i) = self.bending {
            priors.push((i, 1.0, nuisance::BENDING_FACTOR_PRIOR_SD));
        }
        for i in self.wheelset_mass.iter().flatten() {
            priors.push((*i, 1.0, nuisance::WHEELSET_MASS_PRIOR_SD));
        }
        for i in self.hertz.iter().flatten() {
            priors.push((*i, 1.0, nuisance::HERTZ_PRIOR_SD));
        }
        for i in self.profile_shift.iter().flatten() {
            priors.push((*i, 0.0, nuisance::PROFILE_SHIFT_PRIOR_SD_M));
        }
        for c in self.profile.iter().flatten() {
            for i in c.indices() {
                priors.push((i, 0.0, c.sd_m));
            }
        }
        for gb in self.gains.iter().flatten() {
            for i in gb.indices() {
                priors.push((i, 0.0, nuisance::GAIN_PRIOR_SD));
            }
        }
        for &(i, sd) in &self.offset_priors {
            priors.push((i, 0.0, sd));
        }
        for (j, g) in self.discrepancy.iter().enumerate() {
            let sd = if dropped.get(j).copied().unwrap_or(false) {
                g.prior_sd * super::discrepancy::DROPPED_PRIOR_FRACTION
            } else {
                g.prior_sd
            };
            for k in 0..g.n {
                priors.push((g.first + k, 0.0, sd));
            }
        }
        priors
    }

    /// Adds the discrepancy terms of `passes` ([`super::discrepancy::groups`]) after the
    /// other parameters; none of the on-board quantities of a pass whose profile is
    /// corrected on cubic B-splines (their knots 0.25 m apart carry the wavelength of the
    /// fastener spacing too, which is the on-board term's: the two would share one error).
    /// `speed0`, `clock0`: the passes' start speed factors and clock offsets, s.
    pub(super) fn add_discrepancy(&mut self, passes: &[PassData], speed0: &[f64], clock0: &[f64]) {
        let on_board: Vec<bool> = self
            .profile
            .iter()
            .map(|c| !c.as_ref().is_some_and(ProfileCorrection::is_cubic))
            .collect();
        let (groups, names) =
            super::discrepancy::groups(passes, self.n, &guard_length_m, speed0, clock0, &on_board);
        for name in names {
            self.bounds.push((f64::NEG_INFINITY, f64::INFINITY));
            self.names.push(name);
        }
        self.n = self.bounds.len();
        self.discrepancy = groups;
    }

    /// Whether parameter `i` is a coefficient of a discrepancy term.
    pub(super) fn is_discrepancy(&self, i: usize) -> bool {
        self.discrepancy
            .iter()
            .any(|g| i >= g.first && i < g.first + g.n)
    }
}

/// The prior standard deviation of parameter `i` in the last round (infinite: none).
pub(super) fn cov_prior_sd(lay: &Layout, i: usize, tau_h: f64, failed: &[bool]) -> f64 {
    if i < lay.nc {
        return if failed[i] { f64::INFINITY } else { tau_h };
    }
    if Some(i) == lay.stiffness || Some(i) == lay.damping {
        return nuisance::GLOBAL_FACTOR_PRIOR_SD;
    }
    if Some(i) == lay.bending {
        return nuisance::BENDING_FACTOR_PRIOR_SD;
    }
    if lay.wheelset_mass.contains(&Some(i)) {
        return nuisance::WHEELSET_MASS_PRIOR_SD;
    }
    if lay.hertz.contains(&Some(i)) {
        return nuisance::HERTZ_PRIOR_SD;
    }
    if lay.profile_shift.contains(&Some(i)) {
        return nuisance::PROFILE_SHIFT_PRIOR_SD_M;
    }
    if let Some(c) = lay
        .profile
        .iter()
        .flatten()
        .find(|c| c.indices().contains(&i))
    {
        return c.sd_m;
    }
    if lay
        .gains
        .iter()
        .flatten()
        .any(|gb| gb.indices().contains(&i))
    {
        return nuisance::GAIN_PRIOR_SD;
    }
    if let Some(&(_, sd)) = lay.offset_priors.iter().find(|(j, _)| *j == i) {
        return sd;
    }
    if let Some(g) = lay
        .discrepancy
        .iter()
        .find(|g| i >= g.first && i < g.first + g.n)
    {
        return g.prior_sd;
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
pub(super) fn guard_fasteners(set: &ExperimentSet) -> Vec<Candidate> {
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

/// The support parameters' fasteners: the search range's candidates (tested and
/// reported), then the guards ([`guard_fasteners`]).
pub(super) fn with_guards(set: &ExperimentSet, say: &dyn Fn(&str)) -> Vec<Candidate> {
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
    cands
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::passes::testing::pass;

    fn cands(n: usize) -> Vec<Candidate> {
        (0..n)
            .map(|k| Candidate {
                index: k,
                x_m: 40.0 + 0.625 * k as f64,
            })
            .collect()
    }

    /// The Helmert basis: orthonormal columns, each summing to zero.
    #[test]
    fn helmert_is_an_orthonormal_zero_sum_basis() {
        let b = helmert(4);
        assert_eq!(b.shape(), (4, 3));
        let btb = b.transpose() * &b;
        assert!((btb - DMatrix::identity(3, 3)).amax() < 1e-15);
        for c in b.column_iter() {
            assert!(c.sum().abs() < 1e-15);
        }
    }

    /// One Helmert block per quantity: five active sensors of three quantities (two, two and
    /// one) give two coefficients; each quantity's gains sum to zero change for any
    /// coefficients, the lone sensor's stays 1; the columns are orthonormal. One sensor per
    /// quantity leaves no coefficient.
    #[test]
    fn gains_average_one_per_quantity() {
        use crate::experiment::Quantity::*;
        let q = [
            ContactForce,
            WheelsetAcceleration,
            RailDeflectionUnderWheel,
            ContactForce,
            WheelsetAcceleration,
            ContactForce,
        ];
        // sensor 5 is not active: the force has two active sensors (0, 3)
        let gb = GainBasis::new(7, vec![0, 1, 2, 3, 4], &q).expect("two coefficients");
        assert_eq!((gb.n_coef(), gb.indices()), (2, 7..9));
        let btb = gb.basis.transpose() * &gb.basis;
        assert!((btb - DMatrix::identity(2, 2)).amax() < 1e-15);
        let e = &gb.basis * DVector::from_vec(vec![0.3, -0.7]);
        assert!((e[0] + e[3]).abs() < 1e-15, "force gains {} {}", e[0], e[3]);
        assert!((e[1] + e[4]).abs() < 1e-15, "acceleration gains");
        assert_eq!(e[2], 0.0, "the lone deflection sensor keeps gain 1");
        assert!(e[0].abs() > 0.1 && e[1].abs() > 0.1);
        assert_eq!(GainBasis::new(0, vec![0, 1, 2], &q), None);
    }

    /// Every parameter a switch adds maps back to that switch's key
    /// ([`nuisance::switch_key`], which a line's warning uses to say what can be held): with
    /// every switch on and a pass with wayside and on-board sensors and a rail profile,
    /// switching one key off removes exactly the names that map to it; the fasteners map to
    /// none.
    #[test]
    fn every_nuisance_name_maps_to_its_switch() {
        use crate::experiment::{Place, Quantity};
        let mut p = pass(vec![vec![1.0; 3]; 4], vec![true; 4], 0);
        for (s, w) in [(2, 0), (3, 3)] {
            p.sensors[s].quantity = Quantity::ContactForce;
            p.sensors[s].place = Place::Wheelset(w);
            p.sensors[s].column = format!("f_{w}");
        }
        p.scenario.irregularity = Some(railtwin_model::IrregularityParams {
            points: vec![[0.0, 0.0], [100.0, 0.0]],
            ..Default::default()
        });
        let passes = [p];
        let names = |sw: &NuisanceSwitches| Layout::new(&cands(3), 3, &passes, sw, false).names;
        let all = names(&NuisanceSwitches::all(true));
        let on = toml::Value::try_from(NuisanceSwitches::all(true)).expect("a table");
        let keys: Vec<String> = on.as_table().expect("a table").keys().cloned().collect();
        assert_eq!(keys.len(), 11);
        for key in &keys {
            let mut t = on.clone();
            t.as_table_mut()
                .expect("a table")
                .insert(key.clone(), toml::Value::Boolean(false));
            let sw: NuisanceSwitches = t.try_into().expect("switches");
            let kept = names(&sw);
            let gone: Vec<&String> = all.iter().filter(|n| !kept.contains(n)).collect();
            let mapped: Vec<&String> = all
                .iter()
                .filter(|n| nuisance::switch_key(n) == Some(key.as_str()))
                .collect();
            assert!(!gone.is_empty(), "{key} adds no parameter: {all:?}");
            assert_eq!(gone, mapped, "{key}");
        }
        assert!(all[..3].iter().all(|n| nuisance::switch_key(n).is_none()));
    }

    /// With every nuisance on: the supports first (the guard named so), then the global
    /// factors (stiffness, damping, rail bending), the pass's speed, clock (two wayside sensors), mass, one gain coefficient for
    /// the two used sensors and their offsets; the start and the priors follow the layout
    /// (the offset of the sensor with an `offset_sd` has that prior, the other none);
    /// the gains multiply to a zero-sum change.
    #[test]
    fn layout_start_and_priors_of_one_pass() {
        let mut passes = [pass(
            vec![vec![1.0; 3], vec![1.0; 3], vec![1.0; 3]],
            vec![true, false, true],
            0,
        )];
        passes[0].sensors[2].offset_sd = Some(2e-5);
        let lay = Layout::new(&cands(3), 2, &passes, &NuisanceSwitches::all(true), false);
        assert_eq!(lay.nc, 3);
        assert_eq!(
            (lay.stiffness, lay.damping, lay.bending),
            (Some(3), Some(4), Some(5))
        );
        assert_eq!(
            (lay.speed[0], lay.clock[0], lay.mass[0]),
            (Some(6), Some(7), Some(8))
        );
        let gb = lay.gains[0].as_ref().expect("a gain basis");
        assert_eq!((gb.first, &gb.act, gb.n_coef()), (9, &vec![0, 2], 1));
        assert_eq!(lay.offsets[0], [Some(10), None, Some(11)]);
        assert_eq!(lay.n, 12);
        assert_eq!(lay.names[2], "g[41.250 m guard]");
        assert_eq!(lay.bounds[6], nuisance::SPEED_FACTOR_RANGE);
        assert_eq!(lay.bounds[5], nuisance::BENDING_FACTOR_RANGE);
        let theta = lay.start(&[1.02], &[0.05]);
        assert_eq!(
            theta.as_slice(),
            [0., 0., 0., 1., 1., 1., 1.02, 0.05, 1., 0., 0., 0.]
        );
        let priors = lay.priors(&[false, true, false], 0.1, &[]);
        assert_eq!(
            priors,
            [
                (0, 0.0, 0.1),
                (2, 0.0, 0.1),
                (3, 1.0, nuisance::GLOBAL_FACTOR_PRIOR_SD),
                (4, 1.0, nuisance::GLOBAL_FACTOR_PRIOR_SD),
                (5, 1.0, nuisance::BENDING_FACTOR_PRIOR_SD),
                (9, 0.0, nuisance::GAIN_PRIOR_SD),
                (11, 0.0, 2e-5)
            ]
        );
        assert_eq!(cov_prior_sd(&lay, 10, 0.1, &[false; 3]), f64::INFINITY);
        assert_eq!(cov_prior_sd(&lay, 11, 0.1, &[false; 3]), 2e-5);
        let mut t = theta.clone();
        t[9] = 0.2;
        let g = lay.gains_of(&t, 0, 3);
        assert_eq!(g[1], 1.0);
        assert!(
            (g[0] + g[2] - 2.0).abs() < 1e-15 && (g[0] - g[2] - 0.2 * 2f64.sqrt()).abs() < 1e-15
        );
        assert_eq!(
            cov_prior_sd(&lay, 1, 0.1, &[false, true, false]),
            f64::INFINITY
        );
        assert_eq!(
            cov_prior_sd(&lay, 9, 0.1, &[false; 3]),
            nuisance::GAIN_PRIOR_SD
        );
        assert_eq!(
            cov_prior_sd(&lay, 5, 0.1, &[false; 3]),
            nuisance::BENDING_FACTOR_PRIOR_SD
        );
        assert_eq!(cov_prior_sd(&lay, 6, 0.1, &[false; 3]), f64::INFINITY);
    }

    /// The wheelset mass and Hertz factors: none for a wayside pass even when switched on,
    /// per pass after its mass for one with an on-board sensor, starting at 1 with their
    /// priors, and in the pass's physics.
    #[test]
    fn vehicle_factors_only_for_on_board_passes() {
        use crate::experiment::{Place, Quantity, Sensor};
        let sw = NuisanceSwitches {
            wheelset_mass: true,
            hertz: true,
            ..NuisanceSwitches::all(false)
        };
        let lay = Layout::new(
            &cands(2),
            2,
            &[pass(vec![vec![1.0; 3]], vec![true], 0)],
            &sw,
            false,
        );
        assert_eq!((lay.wheelset_mass[0], lay.hertz[0], lay.n), (None, None, 2));
        let mut on_board = pass(vec![vec![1.0; 3]], vec![true], 0);
        on_board.sensors[0] = Sensor {
            column: "contact_force_w1".into(),
            quantity: Quantity::ContactForce,
            place: Place::Wheelset(0),
            noise_sigma: None,
            offset_sd: None,
        };
        let lay = Layout::new(&cands(2), 2, &[on_board], &sw, false);
        assert_eq!(
            (lay.wheelset_mass[0], lay.hertz[0], lay.n),
            (Some(2), Some(3), 4)
        );
        assert_eq!(lay.bounds[2], nuisance::WHEELSET_MASS_FACTOR_RANGE);
        assert_eq!(lay.bounds[3], nuisance::HERTZ_FACTOR_RANGE);
        let mut theta = lay.start(&[1.0], &[0.0]);
        assert_eq!(theta.as_slice(), [0.0, 0.0, 1.0, 1.0]);
        assert_eq!(
            lay.priors(&[false, false], 0.1, &[])[2..],
            [
                (2, 1.0, nuisance::WHEELSET_MASS_PRIOR_SD),
                (3, 1.0, nuisance::HERTZ_PRIOR_SD)
            ]
        );
        assert_eq!(
            cov_prior_sd(&lay, 3, 0.1, &[false; 2]),
            nuisance::HERTZ_PRIOR_SD
        );
        theta[2] = 1.05;
        theta[3] = 0.92;
        let ph = lay.physics(&theta, 0);
        assert_eq!((ph.wheelset_mass_factor, ph.hertz_factor), (1.05, 0.92));
        let sc = nuisance::apply(&Scenario::default(), &ph);
        let nominal = Scenario::default();
        assert_eq!(
            sc.vehicle.wheelset_mass_kg,
            nominal.vehicle.wheelset_mass_kg * 1.05
        );
        assert_eq!(
            sc.contact.hertz_constant_n_per_m1_5,
            nominal.contact.hertz_constant_n_per_m1_5 * 0.92
        );
    }

    /// The guard length on the paper's track is about 3.2 m (five fastener spacings), and
    /// shrinks as a stiffer support shortens the beam's reach (`k^(-1/4)`).
    #[test]
    fn guard_length_of_the_paper_track() {
        let mut sc = Scenario::default();
        let l = guard_length_m(&sc);
        assert!((l - 3.2).abs() < 0.15, "{l} m");
        sc.track.fastener_stiffness_n_per_m *= 16.0;
        assert!((guard_length_m(&sc) - l / 2.0).abs() < 1e-12);
    }
}
