//! A model-form discrepancy term: what the model's physics get wrong the same way at every
//! sensor of a kind, fitted beside the fasteners so that neither the supports nor the
//! nuisances absorb it.
//!
//! A track whose physics differ from the model's (shear in the rail, pads of finite length,
//! a vehicle whose suspension and unsprung masses are not the nominal ones) gives every
//! sensor of a kind the same error: a wayside sensor sees the train pass, and the model's
//! error is a function of where the vehicle is relative to the sensor (its influence line is
//! wrong the same way at every sensor of a uniform track); an on-board sensor sees the
//! sleepers go by, and the model's error of the sleeper-passing response is periodic in the
//! wheelset's position over a fastener spacing. A failed fastener is local: it changes the
//! signal of one or two wayside sensors out of many, or one stretch of an on-board record.
//! So the term is shared, per pass and quantity:
//! - **wayside**: `delta = sum_w phi(r + o_w)`, `r = x_front - x_sensor` the leading
//!   wheelset's distance past the sensor, `o_w` the wheelsets' offsets (m): the track is
//!   linear, so the error of its response to four wheels is the sum of the error of its
//!   influence line `phi` under each. `phi` is made of hat functions every eighth of a
//!   fastener spacing over the guard length either side of the wheel (a rail's shear
//!   deformation is felt within a few tenths of a metre of the load: `sqrt(E I / kappa G A)`
//!   is 0.17 m on the paper's rail), zero beyond;
//! - **on board**: `delta(x)` periodic over the fastener spacing, `x` the wheelset's
//!   position, m; [`ON_BOARD_HARMONICS`] sine and cosine pairs (the mean is the sensor's
//!   offset).
//!
//! The prediction of sensor `s` is `gain_s y_s(t + clock) + offset_s + delta(r_s)`. The
//! coefficients have a Gaussian prior of standard deviation [`PRIOR_FRACTION`] of the
//! group's signal range, wide enough for a model error of several percent, narrow enough
//! that a coefficient the data do not see stays near zero. After the fit, a group whose
//! coefficients are jointly far from zero ([`SIGNIFICANT`]) is the data saying that the
//! model's physics do not explain them: the adequacy report says so, by how much, and
//! whether what is left after the term is noise.

use nalgebra::{DMatrix, DVector};
use railtwin_model::Scenario;

use crate::experiment::{Place, Quantity};
use crate::result::DiscrepancyFit;

use super::passes::PassData;

/// Knot spacing of the wayside term over the fastener spacing.
pub(super) const WAYSIDE_KNOT_FRACTION: f64 = 0.125;
/// Sine and cosine pairs of the on-board term (the shortest period a quarter of a fastener
/// spacing).
pub(super) const ON_BOARD_HARMONICS: usize = 4;
/// Prior standard deviation of a coefficient over the group's signal range (the median over
/// its sensors of the measured maximum less minimum).
pub(super) const PRIOR_FRACTION: f64 = 0.1;
/// A group's term is significant when the mean of `(c_j / sd_j)^2` over its coefficients is
/// above this (`sd_j` the posterior standard deviation): for coefficients that are zero
/// plus noise the mean is about 1, and 4 is two standard deviations on average over them all.
pub(super) const SIGNIFICANT: f64 = 4.0;
/// A term found within its noise after a round is dropped from the rounds that follow: its
/// coefficients pinned at zero by a prior of this fraction of their prior standard deviation
/// (the data's noise, not the term, then sets the supports' uncertainty, as without it).
pub(super) const DROPPED_PRIOR_FRACTION: f64 = 1e-3;

/// Which terms are still fitted, and the fit of each dropped term in the round it was
/// dropped (what the report gives for it).
#[derive(Debug, Clone)]
pub(super) struct Selection {
    pub(super) dropped: Vec<Option<DiscrepancyFit>>,
}

impl Selection {
    pub(super) fn new(groups: &[Group]) -> Self {
        Self {
            dropped: vec![None; groups.len()],
        }
    }

    pub(super) fn is_dropped(&self, g: usize) -> bool {
        self.dropped[g].is_some()
    }

    /// Drops the terms of `fits` (a round's) within their noise that are still fitted, zeroes
    /// their coefficients in `theta`, and returns them.
    pub(super) fn drop_insignificant(
        &mut self,
        groups: &[Group],
        fits: &[DiscrepancyFit],
        theta: &mut DVector<f64>,
    ) -> Vec<DiscrepancyFit> {
        let mut out = Vec::new();
        for (g, (group, f)) in groups.iter().zip(fits).enumerate() {
            if self.dropped[g].is_none() && !f.significant {
                self.dropped[g] = Some(f.clone());
                for k in 0..group.n {
                    theta[group.first + k] = 0.0;
                }
                out.push(f.clone());
            }
        }
        out
    }

    /// The report's fits: the last round's for the terms still fitted, the dropped terms'
    /// from the round they were dropped.
    pub(super) fn report(&self, last: Vec<DiscrepancyFit>) -> Vec<DiscrepancyFit> {
        last.into_iter()
            .zip(&self.dropped)
            .map(|(f, d)| d.clone().unwrap_or(f))
            .collect()
    }
}

/// The shape of a group's term.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Basis {
    /// Hat functions at knots `r0 + j h`, `j = 0..n`, of each wheelset's distance past the
    /// sensor, `r + o` (`r = x_front - x_sensor`, `o` each of `wheel_offsets_m`; none: `r`
    /// itself), summed, m.
    Wayside {
        r0_m: f64,
        h_m: f64,
        wheel_offsets_m: Vec<f64>,
    },
    /// Sine and cosine pairs of the wheelset's position over `period_m`, measured from
    /// `x_ref_m` (a fastener).
    OnBoard { period_m: f64, x_ref_m: f64 },
}

/// The term of one quantity's sensors of one pass.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Group {
    pub(super) p: usize,
    pub(super) quantity: Quantity,
    /// The pass's sensors (indices) that share it.
    pub(super) sensors: Vec<usize>,
    pub(super) basis: Basis,
    /// First coefficient's index in the parameter vector.
    pub(super) first: usize,
    /// Number of coefficients.
    pub(super) n: usize,
    /// The coefficients are those of the columns of this matrix (basis functions x
    /// coefficients) over the basis functions (wayside: orthonormal, orthogonal to the
    /// measured signal and its slope); `None`: of the basis functions themselves.
    pub(super) reduce: Option<DMatrix<f64>>,
    /// Prior standard deviation of a coefficient, in the quantity's unit.
    pub(super) prior_sd: f64,
}

impl Group {
    /// The argument of the basis for sensor `sensor` with the leading wheelset at
    /// `x_front_m`, m.
    pub(super) fn argument(&self, place: &Place, sc: &Scenario, x_front_m: f64) -> f64 {
        match (place, &self.basis) {
            (Place::Rail { x_m }, _) => x_front_m - x_m,
            (Place::Wheelset(w), Basis::OnBoard { x_ref_m, .. }) => {
                x_front_m + sc.vehicle.wheelset_offsets_m()[*w] - x_ref_m
            }
            (Place::Wheelset(w), Basis::Wayside { .. }) => {
                x_front_m + sc.vehicle.wheelset_offsets_m()[*w]
            }
        }
    }

    /// The basis functions that are not zero at `x` (the argument, m): `(j, value,
    /// d value / d x)`, `j` from 0 to `n`.
    pub(super) fn basis_at(&self, x: f64, out: &mut Vec<(usize, f64, f64)>) {
        self.raw_basis_at(x, out);
        if let Some(q) = &self.reduce {
            let mut red = vec![(0.0, 0.0); q.ncols()];
            for &(j, b, db) in out.iter() {
                for (i, r) in red.iter_mut().enumerate() {
                    r.0 += b * q[(j, i)];
                    r.1 += db * q[(j, i)];
                }
            }
            out.clear();
            if red.iter().any(|r| r.0 != 0.0 || r.1 != 0.0) {
                out.extend(red.into_iter().enumerate().map(|(i, (b, db))| (i, b, db)));
            }
        }
    }

    /// Number of basis functions before [`Group::reduce`].
    fn n_raw(&self) -> usize {
        self.reduce.as_ref().map_or(self.n, |q| q.nrows())
    }

    /// [`Group::basis_at`] of the basis functions themselves.
    fn raw_basis_at(&self, x: f64, out: &mut Vec<(usize, f64, f64)>) {
        out.clear();
        let n = self.n_raw();
        match &self.basis {
            Basis::Wayside {
                r0_m,
                h_m,
                wheel_offsets_m,
            } => {
                let (r0_m, h_m) = (*r0_m, *h_m);
                let offsets: &[f64] = if wheel_offsets_m.is_empty() {
                    &[0.0]
                } else {
                    wheel_offsets_m
                };
                for o in offsets {
                    let u = (x + o - r0_m) / h_m;
                    if !(u > -1.0 && u < n as f64) {
                        continue;
                    }
                    let j = u.floor();
                    let f = u - j;
                    let j = j as i64;
                    if j >= 0 {
                        out.push((j as usize, 1.0 - f, -1.0 / h_m));
                    }
                    if j + 1 < n as i64 {
                        out.push(((j + 1) as usize, f, 1.0 / h_m));
                    }
                }
            }
            Basis::OnBoard {
                period_m,
                x_ref_m: _,
            } => {
                let period_m = *period_m;
                let w = 2.0 * std::f64::consts::PI / period_m;
                for k in 0..n / 2 {
                    let a = w * (k + 1) as f64;
                    let (s, c) = (a * x).sin_cos();
                    out.push((2 * k, c, -a * s));
                    out.push((2 * k + 1, s, a * c));
                }
            }
        }
    }
}

/// The groups of every pass (the active sensors of one quantity share one), their
/// coefficients from index `first` on, and the coefficients' names; `reach_m(scenario)`: how
/// far beside a wayside sensor the vehicle still moves it, m.
/// `speed0`, `clock0`: each pass's start speed factor and clock offset (s), where the
/// wayside term is made orthogonal to the measured signal; `on_board[p]`: whether pass `p`
/// gets terms of its on-board quantities.
pub(super) fn groups(
    passes: &[PassData],
    mut first: usize,
    reach_m: &dyn Fn(&Scenario) -> f64,
    speed0: &[f64],
    clock0: &[f64],
    on_board: &[bool],
) -> (Vec<Group>, Vec<String>) {
    let (mut out, mut names) = (Vec::new(), Vec::new());
    for (p, pd) in passes.iter().enumerate() {
        let sc = &pd.scenario;
        let mut quantities: Vec<Quantity> = Vec::new();
        for (s, sensor) in pd.sensors.iter().enumerate() {
            if pd.active[s] && !quantities.contains(&sensor.quantity) {
                quantities.push(sensor.quantity);
            }
        }
        quantities.retain(|q| q.is_wayside() || on_board[p]);
        for q in quantities {
            let sensors: Vec<usize> = (0..pd.sensors.len())
                .filter(|&s| pd.active[s] && pd.sensors[s].quantity == q)
                .collect();
            let spacing = sc.track.fastener_spacing_m;
            let (basis, n) = if q.is_wayside() {
                let reach = reach_m(sc);
                let h = WAYSIDE_KNOT_FRACTION * spacing;
                // the knots strictly inside (-reach, reach) of a wheel: the term is zero at
                // and beyond both ends
                let r0 = -reach + h;
                let n = (2.0 * reach / h).floor() as usize - 1;
                let basis = Basis::Wayside {
                    r0_m: r0,
                    h_m: h,
                    wheel_offsets_m: sc.vehicle.wheelset_offsets_m().to_vec(),
                };
                (basis, n)
            } else {
                let x_ref = sc.track.first_fastener_x_m;
                (
                    Basis::OnBoard {
                        period_m: spacing,
                        x_ref_m: x_ref,
                    },
                    2 * ON_BOARD_HARMONICS,
                )
            };
            let mut ranges: Vec<f64> = sensors
                .iter()
                .map(|&s| {
                    let v = pd.meas[s]
                        .iter()
                        .zip(&pd.present[s])
                        .filter(|(_, ok)| **ok)
                        .map(|(v, _)| *v);
                    let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                        (a.min(x), b.max(x))
                    });
                    if hi > lo {
                        hi - lo
                    } else {
                        0.0
                    }
                })
                .collect();
            ranges.sort_by(f64::total_cmp);
            let range = ranges.get(ranges.len() / 2).copied().unwrap_or(0.0);
            if range <= 0.0 || range.is_nan() || n == 0 {
                continue;
            }
            let mut group = Group {
                p,
                quantity: q,
                sensors,
                basis,
                first,
                n,
                reduce: None,
                prior_sd: PRIOR_FRACTION * range,
            };
            if q.is_wayside() {
                let v = sc.run.speed_kmh / 3.6 * speed0.get(p).copied().unwrap_or(1.0);
                group.reduce = orthogonal_to_signal(&group, pd, v, clock0.get(p).copied());
                group.n = group.reduce.as_ref().map_or(n, |r| r.ncols());
            }
            let n = group.n;
            names.extend((0..n).map(|j| format!("discrepancy {} {j} [{p}]", q.name())));
            out.push(group);
            first += n;
        }
    }
    (out, names)
}

/// The wayside term's coefficients orthogonal to the measured signal and to its slope along
/// the rail (the columns of the result, orthonormal): a term along the signal would be a
/// change of the axle load (the car body mass) or of the track's overall stiffness, one
/// along its slope a shift in time (the clock); those are the nuisances' to carry, and a
/// term free to take them would leave the nuisances undetermined. `None` if the signal gives
/// no direction.
fn orthogonal_to_signal(
    g: &Group,
    pd: &PassData,
    v_m_s: f64,
    clock_s: Option<f64>,
) -> Option<DMatrix<f64>> {
    let n = g.n;
    let mut a = DMatrix::<f64>::zeros(n, 2);
    let x0 = pd.scenario.run.x_front_start_m;
    let tau = clock_s.unwrap_or(0.0);
    let mut buf = Vec::new();
    for &s in &g.sensors {
        let mut vals: Vec<f64> = (0..pd.times_s.len())
            .filter(|&j| pd.present[s][j])
            .map(|j| pd.meas[s][j])
            .collect();
        vals.sort_by(f64::total_cmp);
        let level = vals.get(vals.len() / 2).copied().unwrap_or(0.0);
        for (j, t) in pd.times_s.iter().enumerate() {
            if !pd.present[s][j] {
                continue;
            }
            let m = pd.meas[s][j] - level;
            let x = g.argument(&pd.sensors[s].place, &pd.scenario, x0 + v_m_s * (t + tau));
            g.raw_basis_at(x, &mut buf);
            for &(k, b, db) in &buf {
                a[(k, 0)] += b * m;
                a[(k, 1)] += db * m;
            }
        }
    }
    let ata = a.transpose() * &a;
    let inv = ata.try_inverse()?;
    let proj = DMatrix::<f64>::identity(n, n) - &a * inv * a.transpose();
    let eig = nalgebra::SymmetricEigen::new(proj);
    let keep: Vec<usize> = (0..n).filter(|&i| eig.eigenvalues[i] > 0.5).collect();
    if keep.is_empty() {
        return None;
    }
    let q = DMatrix::from_fn(n, keep.len(), |r, c| eig.eigenvectors[(r, keep[c])]);
    Some(q)
}

/// The term of one sensor over a pass's samples: its group and, per sample, the basis.
pub(super) struct SensorTerm<'a> {
    pub(super) group: &'a Group,
    /// Per sample: the basis functions that are not zero.
    pub(super) basis: Vec<Vec<(usize, f64, f64)>>,
}

impl<'a> SensorTerm<'a> {
    /// The basis of sensor `s` of pass `pd` at model times `tm`, s, the leading wheelset at
    /// `x0_m + v_m_s t`; `None` if the sensor is in no group.
    pub(super) fn new(
        groups: &'a [Group],
        p: usize,
        pd: &PassData,
        sc: &Scenario,
        s: usize,
        tm: &[f64],
        v_m_s: f64,
    ) -> Option<Self> {
        let group = groups.iter().find(|g| g.p == p && g.sensors.contains(&s))?;
        let place = &pd.sensors[s].place;
        let x0 = sc.run.x_front_start_m;
        let mut buf = Vec::new();
        let basis = tm
            .iter()
            .map(|t| {
                group.basis_at(group.argument(place, sc, x0 + v_m_s * t), &mut buf);
                buf.clone()
            })
            .collect();
        Some(Self { group, basis })
    }

    /// The term at sample `j`, and its derivative along `x` (per m).
    pub(super) fn value(&self, theta: &DVector<f64>, j: usize) -> (f64, f64) {
        self.basis[j]
            .iter()
            .fold((0.0, 0.0), |(v, d), &(k, b, db)| {
                let c = theta[self.group.first + k];
                (v + c * b, d + c * db)
            })
    }
}

/// Every group's fitted term: its size against the signal and its uncertainty, from the
/// estimate `theta` and its covariance `cov`; `terms(group)`: the term's values at the
/// group's fitted samples.
pub(super) fn fits(
    groups: &[Group],
    theta: &DVector<f64>,
    cov: &DMatrix<f64>,
    terms: &dyn Fn(&Group) -> Vec<f64>,
) -> Vec<DiscrepancyFit> {
    groups
        .iter()
        .map(|g| {
            let z2: f64 = (0..g.n)
                .map(|k| {
                    let i = g.first + k;
                    let sd = cov[(i, i)].max(0.0).sqrt();
                    if sd > 0.0 {
                        (theta[i] / sd).powi(2)
                    } else {
                        0.0
                    }
                })
                .sum::<f64>()
                / g.n.max(1) as f64;
            let values = terms(g);
            let peak = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let rms =
                (values.iter().map(|v| v * v).sum::<f64>() / values.len().max(1) as f64).sqrt();
            let range = g.prior_sd / PRIOR_FRACTION;
            DiscrepancyFit {
                experiment: g.p,
                quantity: g.quantity.name().into(),
                unit: g.quantity.unit().into(),
                sensors: g.sensors.len(),
                coefficients: g.n,
                peak,
                rms,
                signal_range: range,
                peak_fraction: if range > 0.0 { peak / range } else { 0.0 },
                significance: z2,
                significant: z2 > SIGNIFICANT,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wayside(n: usize) -> Group {
        Group {
            p: 0,
            quantity: Quantity::RailDisplacement,
            sensors: vec![0],
            basis: Basis::Wayside {
                r0_m: -1.0,
                h_m: 0.5,
                wheel_offsets_m: Vec::new(),
            },
            first: 0,
            n,
            reduce: None,
            prior_sd: 1.0,
        }
    }

    /// After a round, only the terms within their noise are dropped: their coefficients are
    /// zeroed, a dropped term stays dropped, and the report keeps its fit of the round it
    /// was dropped in while the others report the last round's.
    #[test]
    fn only_terms_within_their_noise_are_dropped() {
        let mut a = wayside(2);
        let mut b = wayside(3);
        a.first = 0;
        b.first = 2;
        let groups = [a, b];
        let fit = |significance: f64, peak: f64| DiscrepancyFit {
            experiment: 0,
            quantity: "rail_displacement".into(),
            unit: "m".into(),
            sensors: 1,
            coefficients: 2,
            peak,
            rms: peak,
            signal_range: 1.0,
            peak_fraction: peak,
            significance,
            significant: significance > SIGNIFICANT,
        };
        let mut sel = Selection::new(&groups);
        let mut theta = DVector::from_vec(vec![0.5, -0.5, 2.0, 3.0, 4.0]);
        let dropped = sel.drop_insignificant(&groups, &[fit(1.5, 0.1), fit(9.0, 0.2)], &mut theta);
        assert_eq!(dropped.len(), 1);
        assert_eq!(dropped[0].significance, 1.5);
        assert_eq!(theta.as_slice(), &[0.0, 0.0, 2.0, 3.0, 4.0]);
        assert!(sel.is_dropped(0) && !sel.is_dropped(1));
        // a later round: the dropped term is not dropped again, the significant one stays
        let again = sel.drop_insignificant(&groups, &[fit(0.0, 0.0), fit(8.0, 0.3)], &mut theta);
        assert!(again.is_empty());
        let report = sel.report(vec![fit(0.0, 0.0), fit(8.0, 0.3)]);
        assert_eq!((report[0].significance, report[0].peak), (1.5, 0.1));
        assert_eq!((report[1].significance, report[1].peak), (8.0, 0.3));
    }

    /// The hat functions: two at most are non-zero, they sum to 1 inside the knots, their
    /// slopes are the finite difference of the values, and nothing is left outside.
    #[test]
    fn hat_functions_partition_unity_inside_and_vanish_outside() {
        let g = wayside(5);
        let mut b = Vec::new();
        for &x in &[-1.0, -0.8, 0.1, 0.74, 1.0] {
            g.basis_at(x, &mut b);
            let sum: f64 = b.iter().map(|e| e.1).sum();
            assert!((sum - 1.0).abs() < 1e-15, "{x}: {b:?}");
            assert!(b.len() <= 2);
            let mut b2 = Vec::new();
            g.basis_at(x + 1e-7, &mut b2);
            for (e, e2) in b.iter().zip(&b2) {
                assert_eq!(e.0, e2.0);
                assert!(((e2.1 - e.1) / 1e-7 - e.2).abs() < 1e-6, "{x}");
            }
        }
        for &x in &[-1.5, -1.0 - 0.5, 2.0, 3.0] {
            g.basis_at(x, &mut b);
            assert!(b.iter().all(|e| e.1 == 0.0), "{x}: {b:?}");
        }
        // between the last knot and the end the term falls linearly to zero
        g.basis_at(1.25, &mut b);
        assert_eq!(b.len(), 1);
        assert!((b[0].1 - 0.5).abs() < 1e-15);
    }

    /// The on-board basis is periodic over the fastener spacing, with analytic slopes.
    #[test]
    fn on_board_basis_is_periodic() {
        let g = Group {
            basis: Basis::OnBoard {
                period_m: 0.625,
                x_ref_m: 0.0,
            },
            n: 8,
            ..wayside(8)
        };
        let (mut a, mut b) = (Vec::new(), Vec::new());
        g.basis_at(0.3, &mut a);
        g.basis_at(0.3 + 3.0 * 0.625, &mut b);
        for (e, f) in a.iter().zip(&b) {
            assert!((e.1 - f.1).abs() < 1e-12 && (e.2 - f.2).abs() < 1e-9);
        }
        let mut c = Vec::new();
        g.basis_at(0.3 + 1e-7, &mut c);
        for (e, f) in a.iter().zip(&c) {
            assert!(((f.1 - e.1) / 1e-7 - e.2).abs() < 1e-4 * e.2.abs().max(1.0));
        }
    }

    /// The wayside term of three sensors that read a pulse of the vehicle's position: one
    /// group, its coefficients orthonormal and orthogonal to the measured signal and to its
    /// slope (the directions of the load and of the clock), two fewer than the hat functions.
    #[test]
    fn wayside_term_is_orthogonal_to_the_signal() {
        use super::super::passes::testing::pass;
        let n = 3000;
        let sc = Scenario::default();
        let v = sc.run.speed_kmh / 3.6;
        let pulse = |x_s: f64| -> Vec<f64> {
            (0..n)
                .map(|k| {
                    let r = sc.run.x_front_start_m + v * k as f64 * 1e-3 - x_s;
                    1e-3 * (-(r / 1.0).powi(2)).exp()
                })
                .collect()
        };
        let pd = pass(
            vec![pulse(40.0), pulse(41.0), pulse(42.0)],
            vec![true; 3],
            0,
        );
        let (gs, names) = groups(
            std::slice::from_ref(&pd),
            7,
            &|_| 3.2,
            &[1.0],
            &[0.0],
            &[true],
        );
        assert_eq!(gs.len(), 1);
        let g = &gs[0];
        assert_eq!((g.first, g.sensors.clone()), (7, vec![0, 1, 2]));
        let q = g.reduce.as_ref().expect("reduced");
        assert_eq!(q.ncols() + 2, q.nrows());
        assert_eq!((names.len(), g.n), (q.ncols(), q.ncols()));
        assert!((q.transpose() * q - DMatrix::identity(g.n, g.n)).amax() < 1e-12);
        // the signal's and its slope's projections on the basis functions
        let mut a = DMatrix::<f64>::zeros(q.nrows(), 2);
        let mut buf = Vec::new();
        for (s, x_s) in [40.0, 41.0, 42.0].into_iter().enumerate() {
            let mut sorted = pd.meas[s].clone();
            sorted.sort_by(f64::total_cmp);
            let level = sorted[n / 2];
            for k in 0..n {
                // as the term computes it (the slope jumps at a support's edge: a sample
                // there must fall on the same side)
                let x_front = sc.run.x_front_start_m + v * (pd.times_s[k] + 0.0);
                g.raw_basis_at(x_front - x_s, &mut buf);
                for &(j, b, db) in &buf {
                    a[(j, 0)] += b * (pd.meas[s][k] - level);
                    a[(j, 1)] += db * (pd.meas[s][k] - level);
                }
            }
        }
        let left = q.transpose() * &a;
        assert!(left.amax() < 1e-12 * a.amax(), "{}", left.amax() / a.amax());
        // the prior: a tenth of the signal's range (1e-3 m less the baseline)
        assert!((g.prior_sd - PRIOR_FRACTION * 1e-3).abs() < 1e-9);
    }
}
