//! Whether the model explains the data. The failure test's false-alarm rate and power hold
//! only if it does; when it does not, the fit still converges, but it absorbs the misfit
//! into the nuisances (driven to their bounds or far from their priors), into the healthy
//! spread, or into a mesh correction that does not settle, and the residual that is left
//! is smooth rather than noise. Each detector here names what and by how much:
//! [`at_bound`], [`far_from_start`], [`spread_too_wide`], [`mesh_not_settling`], and per
//! sensor the misfit ratio and the residual's lag-1 autocorrelation ([`lag1_autocorrelation`],
//! [`structured`]); [`assess`] gathers them into the result's [`Adequacy`].
//!
//! Measured (tests/adequacy.rs, half the stretch, seed 1): on field-like data the misfit
//! ratios are 0.97 to 1.05 and the lag-1 autocorrelations -0.02 to 0.14, the spread 0.13, the
//! mesh rounds change by 100, 19, 9.5, 5.9, 2.9 %: nothing fires. On data from a rail twice
//! as stiff in bending the residuals look just as noise-like (1.00 to 1.09, 0.05 to 0.16):
//! the fit has absorbed the error, into a car body mass at its bound, gains 5 to 8 prior
//! standard deviations off and a spread of 0.89, which is what fires.

use nalgebra::DVector;

use crate::result::{Adequacy, BoundHit, DiscrepancyFit, PassAdequacy, PriorShift, SensorFit};

use super::layout::{cov_prior_sd, Layout};

/// A nuisance within this fraction of its range from a bound is taken as at the bound (the
/// fit was stopped by the bound, not by the data).
pub(super) const BOUND_MARGIN: f64 = 0.01;
/// A nuisance further than this many prior standard deviations from its start: a Gaussian
/// prior puts 6e-5 of its mass beyond 4 sigma, so the data pulled it there, not chance.
pub(super) const PRIOR_SIGMAS: f64 = 4.0;
/// The healthy spread above this many times the spread it starts from ([`super::TAU0`], a
/// pad stiffness scatter of CoV 10 %): healthy pads scattering twice as wide as a stated
/// population is the fit absorbing a model error into the supports.
pub(super) const SPREAD_FACTOR: f64 = 2.0;
/// The mesh correction's relative change of the last round must be below this: the rounds'
/// own settling criterion ([`super::identify_field`]).
pub(super) const MESH_TOLERANCE: f64 = 0.05;
/// Changes of the mesh correction below this are at the estimate's round-off level and do
/// not count as rising.
const MESH_FLOOR: f64 = 1e-3;
/// A sensor whose misfit ratio (robust residual scale / the data's own noise) is above
/// `sqrt(2)`: more than half of its residual's variance is not noise.
pub(super) const MISFIT_LIMIT: f64 = std::f64::consts::SQRT_2;
/// A residual whose lag-1 autocorrelation is above this is structured: a residual of white
/// noise plus a smooth part (autocorrelation near 1) has an autocorrelation of about the
/// smooth part's share of the variance, so above 0.5 more than half of it is smooth (the
/// same limit as [`MISFIT_LIMIT`], seen from the residual's shape rather than its size).
pub(super) const AUTOCORR_LIMIT: f64 = 0.5;
/// White noise of `n` samples has a lag-1 autocorrelation of standard deviation
/// `1 / sqrt(n)`: on short records the limit is at least this many of them.
const AUTOCORR_WHITE_SIGMAS: f64 = 5.0;

/// The nuisance `name` at `value` within [`BOUND_MARGIN`] of its range `(lo, hi)` (infinite
/// bounds never), in the parameter's own unit.
pub(super) fn at_bound(name: &str, value: f64, (lo, hi): (f64, f64)) -> Option<BoundHit> {
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let margin = BOUND_MARGIN * (hi - lo);
    let bound = if value <= lo + margin {
        lo
    } else if value >= hi - margin {
        hi
    } else {
        return None;
    };
    Some(BoundHit {
        name: name.into(),
        value,
        bound,
    })
}

/// The nuisance `name` moved from `start` to `value` by more than [`PRIOR_SIGMAS`] of its
/// prior standard deviation `sd` (none if it has no prior: `sd` infinite).
pub(super) fn far_from_start(name: &str, start: f64, value: f64, sd: f64) -> Option<PriorShift> {
    if !(sd.is_finite() && sd > 0.0) {
        return None;
    }
    let sigmas = (value - start).abs() / sd;
    (sigmas > PRIOR_SIGMAS).then(|| PriorShift {
        name: name.into(),
        start,
        value,
        prior_sd: sd,
        sigmas,
    })
}

/// The healthy spread `tau` against the spread it starts from, `tau0`: the reason if above
/// [`SPREAD_FACTOR`] times it.
pub(super) fn spread_too_wide(tau: f64, tau0: f64) -> Option<String> {
    (tau > SPREAD_FACTOR * tau0).then(|| {
        format!(
            "the healthy spread of support is {tau:.3}, {:.1} x the {tau0:.3} a healthy track has (limit {SPREAD_FACTOR} x): the supports absorb what the model does not explain",
            tau / tau0
        )
    })
}

/// The mesh correction's relative change per round (`changes`, the first 1: from none):
/// the reason if the last one is above [`MESH_TOLERANCE`], or above the round-off level and
/// not smaller than the one before (still rising as the rounds end). A rise in earlier
/// rounds that the later ones bring down to round-off has settled.
pub(super) fn mesh_not_settling(changes: &[f64]) -> Option<String> {
    let last = *changes.last()?;
    let rising = changes.len() >= 2 && last > MESH_FLOOR && last >= changes[changes.len() - 2];
    (last > MESH_TOLERANCE || rising).then(|| {
        let list: Vec<String> = changes.iter().map(|c| format!("{:.1} %", 100.0 * c)).collect();
        format!(
            "the mesh-error correction did not settle: it changed by {} in its rounds (the last must be below {:.0} % and smaller than the one before)",
            list.join(", "),
            100.0 * MESH_TOLERANCE
        )
    })
}

/// The lag-1 autocorrelation of the residual `r` (about 0 for white noise, near 1 for a
/// smooth residual); 0 for fewer than 3 samples or a constant one.
pub(super) fn lag1_autocorrelation(r: &[f64]) -> f64 {
    let n = r.len();
    if n < 3 {
        return 0.0;
    }
    let mean = r.iter().sum::<f64>() / n as f64;
    let var: f64 = r.iter().map(|v| (v - mean).powi(2)).sum();
    if var <= 0.0 {
        return 0.0;
    }
    r.windows(2)
        .map(|w| (w[0] - mean) * (w[1] - mean))
        .sum::<f64>()
        / var
}

/// The limit on the lag-1 autocorrelation of `n` samples: [`AUTOCORR_LIMIT`], at least
/// [`AUTOCORR_WHITE_SIGMAS`] standard deviations of white noise's.
pub(super) fn autocorr_limit(n: usize) -> f64 {
    AUTOCORR_LIMIT.max(AUTOCORR_WHITE_SIGMAS / (n.max(1) as f64).sqrt())
}

/// Whether a residual of `n` samples with lag-1 autocorrelation `rho` is structured.
pub(super) fn structured(rho: f64, n: usize) -> bool {
    rho > autocorr_limit(n)
}

/// The residual of a sensor (`pred - target` at its fitted rows `rs`), clipped at `clip`
/// (the Huber threshold times its scale, none if not positive) so that spikes do not make
/// white noise look structured, and its lag-1 autocorrelation.
pub(super) fn sensor_autocorrelation(
    rs: &[usize],
    pred: &DVector<f64>,
    target: &DVector<f64>,
    clip: f64,
) -> f64 {
    let r: Vec<f64> = rs
        .iter()
        .map(|&i| {
            let v = pred[i] - target[i];
            if clip > 0.0 {
                v.clamp(-clip, clip)
            } else {
                v
            }
        })
        .collect();
    lag1_autocorrelation(&r)
}

/// What the assessment reads: the layout, the start and the estimate, the covariance's
/// priors (the last round's spread and failures), the spread, the mesh rounds' changes.
pub(super) struct Inputs<'a> {
    pub(super) lay: &'a Layout,
    pub(super) theta0: &'a DVector<f64>,
    pub(super) theta: &'a DVector<f64>,
    pub(super) tau_h: f64,
    pub(super) tau0: f64,
    pub(super) failed: &'a [bool],
    pub(super) mesh_changes: &'a [f64],
    /// Number of passes.
    pub(super) n_passes: usize,
    /// The discrepancy terms as fitted ([`super::discrepancy::fits`]).
    pub(super) discrepancy: Vec<DiscrepancyFit>,
}

/// What to try when the detections are not reliable, for a fit of `track` (the experiment's)
/// with or without the discrepancy term, `vehicle_signals` whether a pass has contact force
/// or wheelset acceleration sensors: the richer rail and pads when the track is the
/// paper's point-supported Euler-Bernoulli rail (with what that rail does to on-board
/// supports), the discrepancy term when it is off.
pub(super) fn suggestions(
    a: &Adequacy,
    track: &railtwin_model::TrackParams,
    discrepancy: bool,
    vehicle_signals: bool,
) -> Vec<String> {
    let mut out = Vec::new();
    if a.detections_reliable {
        return out;
    }
    if track.rail_beam == railtwin_model::RailBeamTheory::EulerBernoulli
        && track.pad_length_m == 0.0
    {
        let mut s = String::from(
            "fit the track's rail and pads: [scenario.track] rail_beam = \"timoshenko\", pad_length_m = the pads' length (0.15 .. 0.2 m), elements_per_spacing = 4 (a real rail's shear and pads of finite length make the deflection under a wheel differ from the paper's rail on point supports by several percent)",
        );
        if vehicle_signals {
            s.push_str(
                "; the contact force and wheelset acceleration read each fastener through the rail's shear: a shear-flexible rail makes a fastener count 1.1 to 1.2 times more in them than the paper's rail does, so this fit misreads every support's deviation from nominal (the failures' gamma and the healthy spread off by up to about 20 %, with where the car body, the damping and the speed settle)",
            );
        }
        out.push(s);
    }
    if !discrepancy {
        out.push(
            "fit a discrepancy term ([search] discrepancy = true): it measures what the model's physics leave, shared by the sensors of a kind, and keeps it out of the supports".into(),
        );
    }
    out
}

/// The reason for a significant discrepancy term, `None` for one within its noise.
pub(super) fn discrepancy_reason(d: &DiscrepancyFit) -> Option<String> {
    d.significant.then(|| {
        format!(
            "pass {}, {}: the model's physics leave an error shared by its {} sensor(s), up to {:.3e} {} ({:.1} % of the signal's range; {:.1} x the noise level of the term, limit {}); a discrepancy term carries it",
            d.experiment + 1,
            d.quantity,
            d.sensors,
            d.peak,
            d.unit,
            100.0 * d.peak_fraction,
            d.significance,
            super::discrepancy::SIGNIFICANT
        )
    })
}

/// `v` in four significant figures: fixed below 1e4 and from 1e-2 (a factor, a gain),
/// else in exponent form (a profile correction in metres, a clock offset in seconds).
fn short(v: f64) -> String {
    if v == 0.0 || (1e-2..1e4).contains(&v.abs()) {
        format!("{v:.4}")
    } else {
        format!("{v:.3e}")
    }
}

/// Every detector over the nuisances, the spread, the mesh rounds and the used sensors
/// (`sensors`, with `residual_autocorrelation` filled): the [`Adequacy`] with its reasons.
pub(super) fn assess(i: &Inputs, sensors: &[SensorFit]) -> Adequacy {
    let lay = i.lay;
    let mut reasons = Vec::new();
    let mut at_bounds = Vec::new();
    let mut far = Vec::new();
    for k in (lay.nc..lay.n).filter(|&k| !lay.is_discrepancy(k)) {
        if let Some(h) = at_bound(&lay.names[k], i.theta[k], lay.bounds[k]) {
            reasons.push(format!(
                "{} is at its bound: {:.4} (bound {})",
                h.name, h.value, h.bound
            ));
            at_bounds.push(h);
        }
        let sd = cov_prior_sd(lay, k, i.tau_h, i.failed);
        if let Some(s) = far_from_start(&lay.names[k], i.theta0[k], i.theta[k], sd) {
            reasons.push(format!(
                "{} moved {:.1} prior standard deviations from its start: {} to {} (prior sd {})",
                s.name,
                s.sigmas,
                short(s.start),
                short(s.value),
                short(s.prior_sd)
            ));
            far.push(s);
        }
    }
    if let Some(r) = spread_too_wide(i.tau_h, i.tau0) {
        reasons.push(r);
    }
    if let Some(r) = mesh_not_settling(i.mesh_changes) {
        reasons.push(r);
    }
    let mut passes = Vec::new();
    for p in 0..i.n_passes {
        let used: Vec<&SensorFit> = sensors
            .iter()
            .filter(|s| s.experiment == p && s.used != Some(false))
            .collect();
        let worst = |f: fn(&SensorFit) -> Option<f64>| {
            used.iter()
                .filter_map(|s| f(s).map(|v| (v, s.column.clone())))
                .max_by(|a, b| a.0.total_cmp(&b.0))
        };
        let misfit = worst(|s| s.misfit_ratio);
        let autocorr = worst(|s| s.residual_autocorrelation);
        let mut unexplained = Vec::new();
        for s in &used {
            let m = s.misfit_ratio.unwrap_or(0.0);
            if m > MISFIT_LIMIT {
                reasons.push(format!(
                    "pass {}, {}: the residual is {m:.2} x the data's noise (limit {MISFIT_LIMIT:.2})",
                    p + 1,
                    s.column
                ));
            }
            if s.structured == Some(true) {
                reasons.push(format!(
                    "pass {}, {}: the residual is structured, not noise (lag-1 autocorrelation {:.2}, limit {:.2}; misfit {m:.2} x the noise)",
                    p + 1,
                    s.column,
                    s.residual_autocorrelation.unwrap_or(f64::NAN),
                    s.residual_autocorrelation_limit.unwrap_or(f64::NAN)
                ));
            }
            if m > MISFIT_LIMIT || s.structured == Some(true) {
                unexplained.push(s.column.clone());
            }
        }
        passes.push(PassAdequacy {
            experiment: p,
            misfit_ratio_max: misfit.as_ref().map_or(0.0, |w| w.0),
            misfit_ratio_max_sensor: misfit.map(|w| w.1),
            residual_autocorrelation_max: autocorr.as_ref().map_or(0.0, |w| w.0),
            residual_autocorrelation_max_sensor: autocorr.map(|w| w.1),
            unexplained_sensors: unexplained,
        });
    }
    let others = reasons.len();
    reasons.extend(i.discrepancy.iter().filter_map(discrepancy_reason));
    Adequacy {
        detections_reliable: others == 0,
        suggestions: Vec::new(),
        discrepancy: i.discrepancy.clone(),
        model_explains_data: reasons.is_empty(),
        reasons,
        nuisances_at_bounds: at_bounds,
        nuisances_far_from_start: far,
        healthy_scatter_start: i.tau0,
        mesh_correction_changes: i.mesh_changes.to_vec(),
        passes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A profile correction in metres and a clock offset in seconds are not shown as zero.
    #[test]
    fn small_values_are_shown_in_exponent_form() {
        assert_eq!(short(-3.1e-4), "-3.100e-4");
        assert_eq!(short(7.071e-5), "7.071e-5");
        assert_eq!(short(0.6), "0.6000");
        assert_eq!(short(0.0), "0.0000");
        assert_eq!(short(21800.0), "2.180e4");
    }
    use rand::rngs::StdRng;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    /// White noise has a lag-1 autocorrelation within a few `1/sqrt(n)` of 0; a sinusoid of
    /// the same RMS (50 samples a period) near 1: structured, though its size is the same.
    #[test]
    fn white_residual_is_not_structured_a_sinusoid_is() {
        let n = 4000;
        let mut rng = StdRng::seed_from_u64(3);
        let unit = Normal::new(0.0, 1.0).unwrap();
        let white: Vec<f64> = (0..n).map(|_| unit.sample(&mut rng)).collect();
        let sine: Vec<f64> = (0..n)
            .map(|i| 2f64.sqrt() * (2.0 * std::f64::consts::PI * i as f64 / 50.0).sin())
            .collect();
        let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
        assert!((rms(&white) - rms(&sine)).abs() < 0.05);
        let (rw, rs) = (lag1_autocorrelation(&white), lag1_autocorrelation(&sine));
        assert!(rw.abs() < 4.0 / (n as f64).sqrt(), "white {rw}");
        assert!(
            (rs - (2.0 * std::f64::consts::PI / 50.0).cos()).abs() < 0.01,
            "sine {rs}"
        );
        assert!(!structured(rw, n) && structured(rs, n));
        // short records: the limit is five white-noise standard deviations
        assert_eq!(autocorr_limit(n), AUTOCORR_LIMIT);
        assert!((autocorr_limit(64) - 5.0 / 8.0).abs() < 1e-15);
        assert_eq!(lag1_autocorrelation(&[1.0, 1.0, 1.0]), 0.0);
    }

    /// A parameter at (or within 1 % of the range of) a bound is reported with the bound;
    /// one inside, or with infinite bounds, is not.
    #[test]
    fn parameter_at_its_bound() {
        let h = at_bound("fastener stiffness factor", 1.4, (0.6, 1.4)).unwrap();
        assert_eq!((h.value, h.bound), (1.4, 1.4));
        let h = at_bound("fastener damping factor", 0.41, (0.4, 2.5)).unwrap();
        assert_eq!(h.bound, 0.4);
        assert!(at_bound("speed factor [0]", 1.02, (0.95, 1.05)).is_none());
        assert!(at_bound("offset[a] [0]", 1e9, (f64::NEG_INFINITY, f64::INFINITY)).is_none());
    }

    /// 0.4 from the start on a prior of sd 0.15 is 2.7 sigma (kept); 0.7 is 4.7 (reported);
    /// a parameter without a prior never.
    #[test]
    fn nuisance_far_from_its_start() {
        assert!(far_from_start("fastener stiffness factor", 1.0, 1.4, 0.15).is_none());
        let s = far_from_start("fastener damping factor", 1.0, 0.3, 0.15).unwrap();
        assert!((s.sigmas - 0.7 / 0.15).abs() < 1e-12);
        assert!(far_from_start("speed factor [0]", 1.0, 1.05, f64::INFINITY).is_none());
    }

    /// The spread of the board case (0.57) is reported, a healthy one (0.1, 0.15) not.
    #[test]
    fn spread_far_above_its_start() {
        let r = spread_too_wide(0.57, 0.1).unwrap();
        assert!(r.contains("0.570") && r.contains("5.7 x"), "{r}");
        assert!(spread_too_wide(0.1, 0.1).is_none() && spread_too_wide(0.15, 0.1).is_none());
    }

    fn fit(column: &str, misfit: f64, rho: f64, used: bool) -> SensorFit {
        SensorFit {
            experiment: 0,
            column: column.into(),
            quantity: "rail_displacement".into(),
            noise_sigma: misfit,
            noise_sigma_source: "robust residual".into(),
            residual_rms: misfit,
            noise_sigma_data: Some(1.0),
            misfit_ratio: Some(misfit),
            correlation_time: Some(1.0),
            masked: Some(0),
            downweighted: Some(0),
            used: Some(used),
            residual_autocorrelation: Some(rho),
            residual_autocorrelation_limit: Some(AUTOCORR_LIMIT),
            structured: Some(used && structured(rho, 4000)),
        }
    }

    /// The checks together on a hand-made fit: the speed at its bound, the damping factor
    /// 5.3 prior sd from its start, a sensor with a structured residual of misfit 1, another
    /// of misfit 1.6, a flagged one left out: `model_explains_data` false with a reason
    /// for each; the pass's worst sensors named. The same fit with every check passing
    /// explains the data.
    #[test]
    fn assessment_gathers_the_reasons() {
        use crate::experiment::Candidate;
        use crate::field::passes::testing::pass;
        use crate::nuisance::NuisanceSwitches;
        let passes = [pass(vec![vec![1.0; 3]; 3], vec![true, true, false], 0)];
        let sw = NuisanceSwitches {
            speed: true,
            fastener_damping: true,
            ..NuisanceSwitches::all(false)
        };
        let c = [Candidate {
            index: 0,
            x_m: 40.0,
        }];
        let lay = Layout::new(&c, 1, &passes, &sw, false);
        assert_eq!((lay.damping, lay.speed[0]), (Some(1), Some(2)));
        let theta0 = DVector::from_row_slice(&[0.0, 1.0, 1.0]);
        let theta = DVector::from_row_slice(&[0.3, 1.8, 1.05]);
        let changes = [1.0, 0.045, 0.004];
        let inputs = Inputs {
            lay: &lay,
            theta0: &theta0,
            theta: &theta,
            tau_h: 0.12,
            tau0: 0.1,
            failed: &[false],
            mesh_changes: &changes,
            n_passes: 1,
            discrepancy: Vec::new(),
        };
        let sensors = [
            fit("a", 1.0, 0.9, true),
            fit("b", 1.6, 0.01, true),
            fit("c", 9.0, 0.99, false),
        ];
        let a = assess(&inputs, &sensors);
        assert!(!a.model_explains_data);
        assert_eq!(a.reasons.len(), 4, "{:?}", a.reasons);
        assert_eq!(a.nuisances_at_bounds[0].name, "speed factor [0]");
        assert_eq!(a.nuisances_at_bounds[0].bound, 1.05);
        let s = &a.nuisances_far_from_start[0];
        assert_eq!(s.name, "fastener damping factor");
        assert!((s.sigmas - 0.8 / 0.15).abs() < 1e-12);
        let p = &a.passes[0];
        assert_eq!(p.misfit_ratio_max_sensor.as_deref(), Some("b"));
        assert_eq!(p.residual_autocorrelation_max_sensor.as_deref(), Some("a"));
        assert_eq!(p.unexplained_sensors, ["a", "b"]);
        assert!(a
            .reasons
            .iter()
            .any(|r| r.contains("a: the residual is structured")));
        assert!(a
            .reasons
            .iter()
            .any(|r| r.contains("b: the residual is 1.60 x")));
        // every check passing
        let theta = DVector::from_row_slice(&[0.3, 1.2, 1.02]);
        let inputs = Inputs {
            theta: &theta,
            ..inputs
        };
        let sensors = [fit("a", 1.02, 0.05, true), fit("b", 0.98, 0.01, true)];
        let a = assess(&inputs, &sensors);
        assert!(
            a.model_explains_data && a.reasons.is_empty() && a.detections_reliable,
            "{:?}",
            a.reasons
        );
        assert_eq!(a.mesh_correction_changes, changes);
        // a significant discrepancy term alone: the model's physics do not explain the data,
        // the detections hold; one within its noise is not reported
        let term = |significance: f64| DiscrepancyFit {
            experiment: 0,
            quantity: "rail_displacement".into(),
            unit: "m".into(),
            sensors: 17,
            coefficients: 64,
            peak: 6.4e-5,
            rms: 1e-5,
            signal_range: 1.8e-3,
            peak_fraction: 6.4e-5 / 1.8e-3,
            significance,
            significant: significance > super::super::discrepancy::SIGNIFICANT,
        };
        let inputs = Inputs {
            discrepancy: vec![term(29.5), term(1.1)],
            ..inputs
        };
        let a = assess(&inputs, &sensors);
        assert!(!a.model_explains_data && a.detections_reliable);
        assert_eq!(a.reasons.len(), 1, "{:?}", a.reasons);
        assert!(
            a.reasons[0].contains("pass 1, rail_displacement")
                && a.reasons[0].contains("3.6 % of the signal's range")
                && a.reasons[0].contains("29.5 x"),
            "{}",
            a.reasons[0]
        );
        assert_eq!(a.discrepancy.len(), 2);
        // reliable: nothing to suggest; not reliable on the paper's track without the term:
        // the richer track and the term; on a Timoshenko rail on pads with the term: nothing
        let mut track = railtwin_model::Scenario::default().track;
        assert!(suggestions(&a, &track, false, false).is_empty());
        let not = Adequacy {
            detections_reliable: false,
            ..a
        };
        let s = suggestions(&not, &track, false, false);
        assert_eq!(s.len(), 2, "{s:?}");
        assert!(s[0].contains("rail_beam = \"timoshenko\"") && s[1].contains("discrepancy = true"));
        assert!(!s[0].contains("misreads"));
        // with on-board vehicle signals it says what the paper's rail does to them
        let s = suggestions(&not, &track, true, true);
        assert_eq!(s.len(), 1, "{s:?}");
        assert!(s[0].contains("misreads every support's deviation"), "{s:?}");
        track.rail_beam = railtwin_model::RailBeamTheory::Timoshenko;
        track.pad_length_m = 0.156;
        assert!(suggestions(&not, &track, true, true).is_empty());
    }

    /// The board's rounds (100 %, 56 %, 33 %, 31 %) did not settle; 100 %, 4.5 %, 0.4 % did;
    /// a last change rising above round-off is reported even when small; a rise in earlier
    /// rounds brought down to round-off afterwards (a line's pilot: 100, 10, 12, then 0.0 %)
    /// has settled.
    #[test]
    fn mesh_correction_settling() {
        let r = mesh_not_settling(&[1.0, 0.56, 0.33, 0.31]).unwrap();
        assert!(r.contains("100.0 %, 56.0 %, 33.0 %, 31.0 %"), "{r}");
        assert!(mesh_not_settling(&[1.0, 0.045, 0.004]).is_none());
        assert!(mesh_not_settling(&[1.0, 0.02, 0.03]).is_some());
        assert!(mesh_not_settling(&[1.0, 0.02, 0.0005, 0.0006]).is_none());
        assert!(mesh_not_settling(&[1.0, 0.10, 0.12, 0.0004, 0.0003]).is_none());
        assert!(mesh_not_settling(&[1.0, 0.10, 0.12, 0.002, 0.003]).is_some());
        assert!(mesh_not_settling(&[]).is_none());
    }
}
