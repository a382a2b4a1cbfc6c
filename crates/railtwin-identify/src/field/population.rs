//! The healthy population: healthy fasteners scatter around the nominal, `g_k ~ N(0,
//! tau^2)`, with the spread `tau` estimated from the data by maximising the evidence
//! (MacKay's fixed point `tau^2 = sum g_k^2 / sum (1 - var_k / tau^2)` over the fasteners
//! taken as healthy: the denominator counts how many of them the data determine).

use nalgebra::{DMatrix, DVector};

/// Starting spread of healthy support.
pub(super) const TAU0: f64 = 0.1;
/// Floor of the healthy spread.
const TAU_MIN: f64 = 0.01;

/// The next spread from the estimates `theta` and the covariance `cov` of the first `n_test`
/// candidates at the spread `tau` (the prior of the fit), over those healthy in the last
/// round (`failed`) and in this round's test (`new_failed`); `tau` itself if fewer than
/// half a fastener is determined. Within [`TAU_MIN`] .. 1.
pub(super) fn next_spread(
    theta: &DVector<f64>,
    cov: &DMatrix<f64>,
    tau: f64,
    failed: &[bool],
    new_failed: &[bool],
    n_test: usize,
) -> f64 {
    let mut ss = 0.0;
    let mut n_eff = 0.0;
    let mut n_h = 0usize;
    for k in 0..n_test {
        let v = cov[(k, k)].max(f64::MIN_POSITIVE);
        if !new_failed[k] && !failed[k] {
            ss += theta[k] * theta[k];
            // how well the data determine this one: 1 - var / tau^2 (MacKay)
            n_eff += (1.0 - v / (tau * tau)).max(0.0);
            n_h += 1;
        }
    }
    if n_h > 0 && n_eff > 0.5 {
        (ss / n_eff).sqrt().clamp(TAU_MIN, 1.0)
    } else {
        tau
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Well-determined fasteners (variance far below tau^2) give the RMS of their `g`;
    /// failed ones are left out; poorly determined ones count less (the fixed point); none
    /// determined leaves the spread as it was; the floor holds.
    #[test]
    fn spread_is_the_evidence_fixed_point() {
        let g = [0.1, -0.2, 0.05, 0.9];
        let theta = DVector::from_row_slice(&g);
        let cov = DMatrix::from_diagonal(&DVector::from_row_slice(&[1e-12; 4]));
        let failed = [false, false, false, true];
        let none = [false; 4];
        let rms = ((0.01 + 0.04 + 0.0025) / 3.0f64).sqrt();
        let t = next_spread(&theta, &cov, 0.1, &failed, &none, 4);
        assert!((t - rms).abs() < 1e-9, "{t} against {rms}");
        // the same with the failure found in this round's test instead
        let t = next_spread(&theta, &cov, 0.1, &none, &failed, 4);
        assert!((t - rms).abs() < 1e-9, "{t}");
        // variances of half tau^2: each counts 1/2
        let cov = DMatrix::from_diagonal(&DVector::from_row_slice(&[0.005; 4]));
        let t = next_spread(&theta, &cov, 0.1, &failed, &none, 4);
        assert!((t - (0.0525f64 / 1.5).sqrt()).abs() < 1e-12, "{t}");
        // nothing determined: unchanged
        let cov = DMatrix::from_diagonal(&DVector::from_row_slice(&[1.0; 4]));
        assert_eq!(next_spread(&theta, &cov, 0.1, &failed, &none, 4), 0.1);
        // the floor
        let zero = DVector::zeros(4);
        let cov = DMatrix::from_diagonal(&DVector::from_row_slice(&[1e-12; 4]));
        assert_eq!(next_spread(&zero, &cov, 0.1, &failed, &none, 4), TAU_MIN);
    }
}
