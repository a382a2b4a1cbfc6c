//! The report of a field fit: every candidate's estimate (gamma = `g`, the support
//! `stiffness factor x (1 - g)`, the test) and the detections, the nuisances in physical
//! units, each sensor's fit, the degenerate pairs of nuisances, and the fitted signals in
//! the layout of the measurements.

use std::time::Instant;

use nalgebra::{DMatrix, DVector};

use crate::experiment::{ExperimentSet, Method, Quantity};
use crate::result::{
    Detection, FastenerEstimate, FieldReport, Identification, IdentifyResult, NuisanceEstimate,
    SensorFit,
};
use crate::settings::FieldSettings;

use super::adequacy::{self, autocorr_limit, sensor_autocorrelation, structured};
use super::layout::Layout;
use super::passes::{PassData, Rows};
use super::weights::Weights;

/// Where the rounds ended: the estimates, their covariance, the test of each candidate.
pub(super) struct Estimates<'a> {
    pub(super) lay: &'a Layout,
    pub(super) theta: &'a DVector<f64>,
    pub(super) cov: &'a DMatrix<f64>,
    /// Test statistic and probability of failure of each candidate.
    pub(super) z: &'a [f64],
    pub(super) p_fail: &'a [f64],
    /// The threshold on `z`.
    pub(super) z_crit: f64,
    /// The healthy spread and the candidates taken as failed (no prior) of the test.
    pub(super) tau: f64,
    pub(super) failed: &'a [bool],
}

/// Everything the report is made of.
pub(super) struct Outcome<'a> {
    pub(super) set: &'a ExperimentSet,
    pub(super) passes: &'a [PassData],
    pub(super) rows: &'a Rows,
    pub(super) wts: &'a Weights,
    pub(super) est: Estimates<'a>,
    /// The prediction at the last round's optimum, per row.
    pub(super) pred: &'a DVector<f64>,
    /// What the last round fitted: the data less the mesh correction, per row.
    pub(super) target: &'a DVector<f64>,
    /// What the adequacy checks read ([`adequacy::assess`]).
    pub(super) checks: adequacy::Inputs<'a>,
    pub(super) settings: &'a FieldSettings,
    /// The healthy spread of the last round.
    pub(super) tau_h: f64,
    pub(super) rounds: u32,
    pub(super) iterations: u64,
    pub(super) flagged: Vec<String>,
    pub(super) warnings: Vec<String>,
    /// The largest mesh correction of a support parameter, if made.
    pub(super) mesh_shift: Option<f64>,
    /// Forward runs and sensitivity columns.
    pub(super) runs: (u64, u64),
    /// When the identification started.
    pub(super) t0: Instant,
}

/// The result and the field report: [`fasteners`], [`nuisances`], [`sensor_fits`],
/// [`degeneracies`], [`residual_rms`], [`signals`].
pub(super) fn assemble(o: Outcome) -> (Identification, FieldReport) {
    let (set, passes, est) = (o.set, o.passes, &o.est);
    let mut warnings = o.warnings;
    let (fasteners, detections) = fasteners(set, est);
    let nuisances = nuisances(set, passes, est);
    let huber = o.settings.huber;
    let sensors = sensor_fits(
        set,
        passes,
        o.rows,
        o.wts,
        o.pred,
        o.target,
        huber,
        &mut warnings,
    );
    let mut adequacy = adequacy::assess(&o.checks, &sensors);
    let vehicle_signals = passes.iter().any(|pd| {
        pd.sensors.iter().any(|s| {
            matches!(
                s.quantity,
                Quantity::ContactForce | Quantity::WheelsetAcceleration
            )
        })
    });
    adequacy.suggestions = adequacy::suggestions(
        &adequacy,
        &set.experiments[0].scenario.track,
        o.settings.discrepancy,
        vehicle_signals,
    );
    warnings.extend(adequacy.reasons.iter().cloned());
    let (residual_rms, n_used) = residual_rms(o.rows, o.wts, o.pred);
    let (fitted, measured) = signals(set, passes, o.pred);
    let report = FieldReport {
        nuisances,
        healthy_scatter: o.tau_h,
        false_alarm_rate: o.settings.false_alarm_rate,
        z_threshold: est.z_crit,
        rounds: o.rounds,
        flagged_sensors: o.flagged,
        degeneracies: degeneracies(est.lay, est.cov),
        warnings,
        mesh_correction_max: o.mesh_shift,
        adequacy: Some(adequacy),
    };
    let result = IdentifyResult {
        fasteners,
        detections,
        residual_rms,
        forward_runs: o.runs.0,
        iterations: o.iterations,
        wall_s: o.t0.elapsed().as_secs_f64(),
        method: Method::Field,
        threshold: est.z_crit,
        sensitivity_columns: o.runs.1,
        rounds: o.rounds,
        n_values: n_used,
        sensors,
        field: Some(report.clone()),
    };
    let id = Identification {
        result,
        measured,
        fitted,
    };
    (id, report)
}

/// Each candidate of the search range: its estimate, and a detection if `z` is above the
/// threshold. The support `s = ks (1 - g)` (`ks` the global stiffness factor) has the
/// variance of the gradient `(-ks, 1 - g)` on `(g, ks)`.
pub(super) fn fasteners(
    set: &ExperimentSet,
    est: &Estimates,
) -> (Vec<FastenerEstimate>, Vec<Detection>) {
    let (lay, theta, cov) = (est.lay, est.theta, est.cov);
    let ks = lay.stiffness.map_or(1.0, |i| theta[i]);
    let mut fasteners = Vec::with_capacity(set.candidates.len());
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
        let (gd, vd) = super::failure::data_only(
            g,
            var_g.max(f64::MIN_POSITIVE),
            est.tau,
            est.failed.get(k).copied().unwrap_or(false),
        );
        let e = FastenerEstimate {
            index: c.index,
            x_m: c.x_m,
            gamma: g,
            gamma_std: var_g.sqrt(),
            support: Some(ks * (1.0 - g)),
            support_std: Some(var_s.max(0.0).sqrt()),
            z: Some(est.z[k]),
            p_fail: Some(est.p_fail[k]),
            gamma_data: Some(gd),
            gamma_data_std: Some(vd.sqrt()),
        };
        if est.z[k] > est.z_crit {
            detections.push(Detection {
                x_m: c.x_m,
                gamma: g,
                gamma_std: var_g.sqrt(),
            });
        }
        fasteners.push(e);
    }
    (fasteners, detections)
}

/// The nuisances in physical units with their standard deviations: the nominal fastener
/// stiffness (N/m) and damping (N s/m), the rail's Young's modulus (Pa), then per pass the
/// speed (km/h), the clock offset (s), the car body mass (kg), the wheelset mass (kg), the
/// Hertz constant (N/m^1.5), and per used sensor its gain (from the basis, with the basis'
/// covariance) and offset (the sensor's unit).
pub(super) fn nuisances(
    set: &ExperimentSet,
    passes: &[PassData],
    est: &Estimates,
) -> Vec<NuisanceEstimate> {
    let (lay, theta, cov) = (est.lay, est.theta, est.cov);
    let mut out = Vec::new();
    let sd = |i: usize| cov[(i, i)].max(0.0).sqrt();
    // a factor `theta[i]` on the stated `nominal`, reported in the quantity's unit
    let factor = |idx: Option<usize>, name: &str, p: Option<usize>, nominal: f64, unit: &str| {
        idx.map(|i| NuisanceEstimate {
            name: name.into(),
            experiment: p,
            value: nominal * theta[i],
            std: nominal * sd(i),
            nominal,
            unit: unit.into(),
        })
    };
    let t0 = &set.experiments[0].scenario.track;
    out.extend(factor(
        lay.stiffness,
        "fastener_stiffness_n_per_m",
        None,
        t0.fastener_stiffness_n_per_m,
        "N/m",
    ));
    out.extend(factor(
        lay.damping,
        "fastener_damping_n_s_per_m",
        None,
        t0.fastener_damping_n_s_per_m,
        "N s/m",
    ));
    out.extend(factor(
        lay.bending,
        "rail_youngs_modulus_pa",
        None,
        t0.rail_youngs_modulus_pa,
        "Pa",
    ));
    for (p, pd) in passes.iter().enumerate() {
        let sc = &pd.scenario;
        out.extend(factor(
            lay.speed[p],
            "speed_kmh",
            Some(p),
            sc.run.speed_kmh,
            "km/h",
        ));
        if let Some(i) = lay.clock[p] {
            out.push(NuisanceEstimate {
                name: "clock_offset_s".into(),
                experiment: Some(p),
                value: theta[i],
                std: sd(i),
                nominal: 0.0,
                unit: "s".into(),
            });
        }
        out.extend(factor(
            lay.mass[p],
            "carbody_mass_kg",
            Some(p),
            sc.vehicle.carbody_mass_kg,
            "kg",
        ));
        out.extend(factor(
            lay.wheelset_mass[p],
            "wheelset_mass_kg",
            Some(p),
            sc.vehicle.wheelset_mass_kg,
            "kg",
        ));
        out.extend(factor(
            lay.hertz[p],
            "hertz_constant_n_per_m1_5",
            Some(p),
            sc.contact.hertz_constant_n_per_m1_5,
            "N/m^1.5",
        ));
        if let Some(i) = lay.profile_shift[p] {
            out.push(NuisanceEstimate {
                name: "profile_shift_m".into(),
                experiment: Some(p),
                value: theta[i],
                std: sd(i),
                nominal: 0.0,
                unit: "m".into(),
            });
        }
        let gains = lay.gains_of(theta, p, pd.sensors.len());
        let gain_sd = gain_std(lay, cov, p, pd.sensors.len());
        for (s, sensor) in pd.sensors.iter().enumerate() {
            if lay.gains[p].is_some() && pd.active[s] {
                out.push(NuisanceEstimate {
                    name: format!("gain[{}]", sensor.column),
                    experiment: Some(p),
                    value: gains[s],
                    std: gain_sd[s],
                    nominal: 1.0,
                    unit: "1".into(),
                });
            }
            if let Some(i) = lay.offsets[p][s] {
                out.push(NuisanceEstimate {
                    name: format!("offset[{}]", sensor.column),
                    experiment: Some(p),
                    value: theta[i],
                    std: sd(i),
                    nominal: 0.0,
                    unit: sensor.quantity.unit().into(),
                });
            }
        }
    }
    out
}

/// The standard deviation of each sensor's gain of pass `p` (0 without gains): the gains
/// are `1 + B z` with the block Helmert basis `B` ([`super::layout::GainBasis`]), so their covariance is `B C_z B^T`.
pub(super) fn gain_std(lay: &Layout, cov: &DMatrix<f64>, p: usize, n_sensors: usize) -> Vec<f64> {
    match &lay.gains[p] {
        Some(gb) => {
            let q = gb.n_coef();
            let cz = DMatrix::from_fn(q, q, |a, c| cov[(gb.first + a, gb.first + c)]);
            let cg = &gb.basis * cz * gb.basis.transpose();
            let mut out = vec![0.0; n_sensors];
            for (a, &s) in gb.act.iter().enumerate() {
                out[s] = cg[(a, a)].max(0.0).sqrt();
            }
            out
        }
        None => vec![0.0; n_sensors],
    }
}

/// Each sensor's fit at the prediction `pred`: its scale and the data's noise, their ratio,
/// the RMS of its residual, its correlation time, the samples masked (missing and outside
/// the run) and down-weighted (with a warning when 1 % or more of them are), and the lag-1
/// autocorrelation of its residual against `target` (the data less the mesh correction the
/// last round fitted) with whether it is structured ([`super::adequacy`]).
#[allow(clippy::too_many_arguments)]
pub(super) fn sensor_fits(
    set: &ExperimentSet,
    passes: &[PassData],
    rows: &Rows,
    wts: &Weights,
    pred: &DVector<f64>,
    target: &DVector<f64>,
    huber: f64,
    warnings: &mut Vec<String>,
) -> Vec<SensorFit> {
    let mut sensors = Vec::new();
    for (p, pd) in passes.iter().enumerate() {
        for (s, sensor) in pd.sensors.iter().enumerate() {
            let rs = rows.of_sensor(pd, s);
            let rms = if rs.is_empty() {
                0.0
            } else {
                (rs.iter()
                    .map(|&r| (pred[r] - rows.measured[r]).powi(2))
                    .sum::<f64>()
                    / rs.len() as f64)
                    .sqrt()
            };
            let down = rs.iter().filter(|&&r| wts.robust[r] < 1.0).count();
            if down > 0 && down * 200 < rs.len().max(1) * 2 {
                // fewer than 1 % down-weighted: ordinary
            } else if down > 0 {
                warnings.push(format!(
                    "pass {pass_no}, {}: {down} of {} samples down-weighted as outliers (Huber, beyond {} sigma)",
                    sensor.column,
                    rs.len(),
                    huber, pass_no = p + 1
                ));
            }
            let sigma = wts.sigma[p][s];
            let rho = sensor_autocorrelation(&rs, pred, target, huber * sigma);
            sensors.push(SensorFit {
                experiment: p,
                column: sensor.column.clone(),
                quantity: sensor.quantity.name().into(),
                noise_sigma: sigma,
                noise_sigma_source: "robust residual".into(),
                residual_rms: rms,
                noise_sigma_data: Some(pd.noise_data[s]),
                misfit_ratio: Some(sigma / pd.noise_data[s].max(f64::MIN_POSITIVE)),
                correlation_time: Some(wts.corr_time[p][s]),
                masked: Some(pd.masked[s] + (set.experiments[p].times_s.len() - pd.keep.len())),
                downweighted: Some(down),
                used: Some(pd.active[s]),
                residual_autocorrelation: Some(rho),
                residual_autocorrelation_limit: Some(autocorr_limit(rs.len())),
                structured: Some(pd.active[s] && structured(rho, rs.len())),
            });
        }
    }
    sensors
}

/// The pairs of nuisances (not offsets) whose correlation in `cov` is above 0.9: the data
/// determine their combination only.
pub(super) fn degeneracies(lay: &Layout, cov: &DMatrix<f64>) -> Vec<String> {
    let mut out = Vec::new();
    for i in lay.nc..lay.n {
        for j in (i + 1)..lay.n {
            let r = cov[(i, j)] / (cov[(i, i)] * cov[(j, j)]).sqrt().max(f64::MIN_POSITIVE);
            if r.abs() > 0.9
                && !lay.names[i].starts_with("offset")
                && !lay.names[j].starts_with("offset")
            {
                out.push(format!(
                    "{} and {} are not separated by the data (correlation {r:.3}): their combination is what is determined",
                    lay.names[i], lay.names[j]
                ));
            }
        }
    }
    out
}

/// The RMS of the weighted residual over the fitted rows (about 1 for a good fit) and
/// their number.
pub(super) fn residual_rms(rows: &Rows, wts: &Weights, pred: &DVector<f64>) -> (f64, usize) {
    let n_used = rows.present.iter().filter(|p| **p).count();
    let wfin = wts.fit(rows);
    let r = (pred - &rows.measured).component_mul(&wfin);
    ((r.norm_squared() / n_used.max(1) as f64).sqrt(), n_used)
}

/// `(fitted, measured)` in the layout of [`ExperimentSet::measured`]: the prediction at the
/// fitted samples, NaN elsewhere and where a value is missing.
pub(super) fn signals(
    set: &ExperimentSet,
    passes: &[PassData],
    pred: &DVector<f64>,
) -> (DVector<f64>, DVector<f64>) {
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::Candidate;
    use crate::field::passes::testing::{pass, set};
    use crate::nuisance::NuisanceSwitches;

    fn cands(n: usize) -> Vec<Candidate> {
        (0..n)
            .map(|k| Candidate {
                index: k,
                x_m: 40.0 + 0.625 * k as f64,
            })
            .collect()
    }

    /// The support `ks (1 - g)` and its standard deviation from the covariance of `g` and
    /// `ks`; a detection only above the threshold.
    #[test]
    fn support_and_detections_of_the_candidates() {
        let cs = cands(2);
        let sw = NuisanceSwitches {
            fastener_stiffness: true,
            ..NuisanceSwitches::all(false)
        };
        let lay = Layout::new(&cs, 2, &[], &sw, false);
        assert_eq!(lay.stiffness, Some(2));
        let theta = DVector::from_row_slice(&[0.2, 0.9, 1.1]);
        let cov = DMatrix::from_row_slice(
            3,
            3,
            &[0.01, 0.0, 0.002, 0.0, 0.04, 0.0, 0.002, 0.0, 0.0025],
        );
        let est = Estimates {
            lay: &lay,
            theta: &theta,
            cov: &cov,
            z: &[1.0, 5.0],
            p_fail: &[0.01, 0.99],
            z_crit: 3.0,
            tau: 0.2,
            failed: &[false, true],
        };
        let set = set(Vec::new(), cs.clone());
        let (f, d) = fasteners(&set, &est);
        // the data-only estimates: the prior N(0, 0.2^2) taken out of the first (precision
        // 1/0.01 - 1/0.04 = 75, estimate 0.2 x 100 / 75), the second's own (taken as failed)
        assert!((f[0].gamma_data.unwrap() - 0.2 * 100.0 / 75.0).abs() < 1e-12);
        assert!((f[0].gamma_data_std.unwrap() - (1.0f64 / 75.0).sqrt()).abs() < 1e-12);
        assert_eq!(
            (f[1].gamma_data, f[1].gamma_data_std),
            (Some(0.9), Some(0.2))
        );
        assert!((f[0].support.unwrap() - 1.1 * 0.8).abs() < 1e-15);
        let var: f64 = 1.21 * 0.01 + 0.64 * 0.0025 - 2.0 * 1.1 * 0.8 * 0.002;
        assert!((f[0].support_std.unwrap() - var.sqrt()).abs() < 1e-15);
        assert_eq!((f[0].gamma, f[0].gamma_std), (0.2, 0.1));
        assert_eq!(d.len(), 1);
        assert_eq!(
            (d[0].x_m, d[0].gamma, d[0].gamma_std),
            (cs[1].x_m, 0.9, 0.2)
        );
    }

    /// Nuisances correlated above 0.9 are reported as a pair, offsets never.
    #[test]
    fn degenerate_nuisance_pairs() {
        let passes = [pass(vec![vec![1.0; 3]], vec![true], 0)];
        let sw = NuisanceSwitches {
            speed: true,
            carbody_mass: true,
            offsets: true,
            ..NuisanceSwitches::all(false)
        };
        let lay = Layout::new(&cands(1), 1, &passes, &sw, false);
        assert_eq!(
            (lay.speed[0], lay.mass[0], lay.offsets[0][0]),
            (Some(1), Some(2), Some(3))
        );
        let mut cov = DMatrix::identity(4, 4);
        // speed and mass correlated 0.95, mass and the offset 0.99, g and speed 0.99
        for (i, j, r) in [(1, 2, 0.95), (2, 3, 0.99), (0, 1, 0.99)] {
            cov[(i, j)] = r;
            cov[(j, i)] = r;
        }
        let d = degeneracies(&lay, &cov);
        assert_eq!(d.len(), 1, "{d:?}");
        assert!(d[0].starts_with("speed factor [0] and mass factor [0] are not separated"));
        cov[(1, 2)] = 0.5;
        cov[(2, 1)] = 0.5;
        assert!(degeneracies(&lay, &cov).is_empty());
    }
}
