//! The failure test: each candidate's data-only estimate against the healthy population,
//! `z = g_d / sqrt(tau^2 + v_d)`, compared with the one-sided normal quantile at
//! `false_alarm_rate / n` (Bonferroni over the `n` candidates: a healthy stretch gives a
//! false alarm with probability at most `false_alarm_rate`), and the probability of failure
//! of a two-class model (healthy `N(0, tau^2)`, failed uniform in [0, 1], prior odds
//! 1 : 50).

use nalgebra::{DMatrix, DVector};
use statrs::distribution::{Continuous, ContinuousCDF, Normal};

/// Prior odds of failure for the reported probability (1 : 50).
const FAILURE_PRIOR: f64 = 1.0 / 51.0;

/// The standard normal.
pub(crate) fn std_normal() -> Normal {
    Normal::new(0.0, 1.0).expect("unit normal")
}

/// The test threshold on `z` for a probability `false_alarm_rate` of one or more false
/// detections among `n_test` healthy candidates (Bonferroni): the standard normal's
/// quantile at `1 - false_alarm_rate / n_test`.
pub(crate) fn z_threshold(normal: &Normal, false_alarm_rate: f64, n_test: usize) -> f64 {
    normal.inverse_cdf(1.0 - false_alarm_rate / n_test.max(1) as f64)
}

/// The data-only estimate `(g_d, v_d)` of a posterior mean `g` and variance `v` under the
/// prior `N(0, tau^2)` (none if `no_prior`: then `(g, v)` itself): `1/v_d = 1/v - 1/tau^2`,
/// `g_d = g v_d / v`. What the data alone say of a fastener, so that independent passes
/// combine by their precisions without counting the population's prior once per pass.
pub(crate) fn data_only(g: f64, v: f64, tau: f64, no_prior: bool) -> (f64, f64) {
    let prior_prec = if no_prior { 0.0 } else { 1.0 / (tau * tau) };
    let pd_prec = (1.0 / v - prior_prec).max(1e-12);
    (g / (v * pd_prec), 1.0 / pd_prec)
}

/// The test of one fastener against the healthy population: `(z, P(failed))` from its
/// posterior mean `g` and variance `v` under the prior `N(0, tau^2)` (none if `no_prior`).
/// The data-only estimate `g_d = g / (v / v_d)` and variance `v_d` (`1/v_d = 1/v - 1/tau^2`)
/// give `z = g_d / sqrt(tau^2 + v_d)`; `P(failed)` weighs the healthy density `N(0, tau^2 +
/// v_d)` against a failure uniform in [0, 1] at the prior odds [`FAILURE_PRIOR`].
pub(crate) fn failure_test(
    normal: &Normal,
    g: f64,
    v: f64,
    tau: f64,
    no_prior: bool,
) -> (f64, f64) {
    let (gd, vd) = data_only(g, v, tau, no_prior);
    let s = (tau * tau + vd).sqrt();
    let z = gd / s;
    let l1 = normal.cdf(z) - normal.cdf((gd - 1.0) / s);
    let l0 = normal.pdf(z) / s;
    let p = FAILURE_PRIOR * l1
        / (FAILURE_PRIOR * l1 + (1.0 - FAILURE_PRIOR) * l0).max(f64::MIN_POSITIVE);
    (z, p)
}

/// The tests of the first `z.len()` candidates ([`failure_test`] with the estimates `theta`,
/// the variances of `cov`, the healthy spread `tau`, no prior on those taken as `failed`),
/// written to `z` and `p_fail`.
pub(super) fn test_all(
    normal: &Normal,
    theta: &DVector<f64>,
    cov: &DMatrix<f64>,
    tau: f64,
    failed: &[bool],
    z: &mut [f64],
    p_fail: &mut [f64],
) {
    for k in 0..z.len() {
        let v = cov[(k, k)].max(f64::MIN_POSITIVE);
        (z[k], p_fail[k]) = failure_test(normal, theta[k], v, tau, failed[k]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Bonferroni threshold leaves `rate / n` above it: checked against the normal's
    /// upper tail (statrs' `sf`, not the quantile it came from) and tabulated values
    /// (z = 2.3263 at 1 %, 3.5401 at 0.01 / 50).
    #[test]
    fn bonferroni_threshold_leaves_rate_over_n() {
        let n = std_normal();
        for (rate, n_test) in [(0.01, 1usize), (0.01, 50), (0.05, 81), (0.001, 400)] {
            let z = z_threshold(&n, rate, n_test);
            let tail = n.sf(z);
            assert!(
                (tail * n_test as f64 / rate - 1.0).abs() < 1e-9,
                "rate {rate}, n {n_test}: z {z}, tail {tail}"
            );
        }
        assert!((z_threshold(&n, 0.01, 1) - 2.326_347_874).abs() < 1e-8);
        assert!((z_threshold(&n, 0.01, 50) - 3.540_083_799).abs() < 1e-8);
        // no candidate counts as one
        assert_eq!(z_threshold(&n, 0.01, 0), z_threshold(&n, 0.01, 1));
    }

    /// With no prior the data-only estimate is the estimate itself: `z = g / sqrt(tau^2 +
    /// v)`. With the prior, the shrinkage is undone: a posterior `g` from a data-only
    /// `g_d` gives back `z = g_d / sqrt(tau^2 + v_d)`. P(failed) grows with `g`.
    #[test]
    fn z_undoes_the_prior_and_p_fail_grows() {
        let n = std_normal();
        let (tau, g, v) = (0.1, 0.4, 0.0025);
        let (z, _) = failure_test(&n, g, v, tau, true);
        assert!((z - g / (tau * tau + v).sqrt()).abs() < 1e-12, "{z}");
        // posterior of g_d = 0.5, v_d = 0.0036 under N(0, 0.01)
        let (gd, vd) = (0.5, 0.0036);
        let v_post = 1.0 / (1.0 / vd + 1.0 / (tau * tau));
        let g_post = v_post * gd / vd;
        let (z, _) = failure_test(&n, g_post, v_post, tau, false);
        assert!((z - gd / (tau * tau + vd).sqrt()).abs() < 1e-9, "{z}");
        let ps: Vec<f64> = [0.0, 0.1, 0.2, 0.4, 0.8]
            .iter()
            .map(|&g| failure_test(&n, g, v, tau, true).1)
            .collect();
        assert!(ps.windows(2).all(|w| w[1] > w[0]), "{ps:?}");
        assert!(ps[0] < 0.01 && ps[4] > 0.99, "{ps:?}");
    }
}
