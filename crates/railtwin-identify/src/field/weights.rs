//! The weights of the rows: each sensor's scale (the data's noise at first, then the robust
//! scale of its residual), Huber weights on spikes (iteratively reweighted least squares),
//! and for the covariance each sensor's correlation time (its samples count as `N /
//! tau_int` independent ones, except in a pass whose rail profile is corrected in the fit).

use nalgebra::DVector;

use super::passes::{PassData, Rows};
use super::signal::{correlation_time, median};

/// Per-sensor scales and per-row robust weights.
pub(super) struct Weights {
    /// Scale of each sensor of each pass, in the sensor's unit.
    pub(super) sigma: Vec<Vec<f64>>,
    /// Huber weight of each row (1: not down-weighted).
    pub(super) robust: Vec<f64>,
    /// Integrated autocorrelation time of each sensor's residual, in samples.
    pub(super) corr_time: Vec<Vec<f64>>,
}

impl Weights {
    /// The start: each sensor's scale the data's noise, at least 1e-6 of the signal's peak
    /// (noise-free data would otherwise weigh infinitely); no row down-weighted; white
    /// residuals.
    pub(super) fn new(passes: &[PassData], n_rows: usize) -> Self {
        let sigma = passes
            .iter()
            .map(|pd| {
                pd.noise_data
                    .iter()
                    .zip(&pd.meas)
                    .map(|(&s, m)| {
                        let peak = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                        s.max(1e-6 * peak).max(f64::MIN_POSITIVE)
                    })
                    .collect()
            })
            .collect();
        Self {
            sigma,
            robust: vec![1.0; n_rows],
            corr_time: passes
                .iter()
                .map(|pd| vec![1.0; pd.sensors.len()])
                .collect(),
        }
    }

    /// The fit's weight of each row: `robust / sigma` (0 where not fitted).
    pub(super) fn fit(&self, rows: &Rows) -> DVector<f64> {
        self.of(rows, None)
    }

    /// The covariance's weight of each row: `robust / sigma / sqrt(tau_int)`, and `robust /
    /// sigma` in the passes whose rail profile is corrected in the fit (`profile_fitted[p]`).
    ///
    /// `N / tau_int` stands for a residual whose correlation comes from an error the fit has
    /// no parameters for (the vehicle's, the rail's physics): that error reaches the
    /// estimates as the residual's correlation says. A profile's error has parameters, the
    /// correction's coefficients, and their prior carries it into the covariance; what it
    /// leaves in the residual (smooth as well) is what those parameters could not absorb,
    /// and counting it again through `tau_int` counts the profile's error twice. Measured on
    /// a 300 m on-board line whose profile carries noise, a wavelength error and a shift:
    /// with `N / tau_int` the supports' sd is 1.2 to 1.5 times their actual error (2-sd
    /// coverage 97-100 %) and 1 of 4 failures is found; counted as white their actual error
    /// is 1.0 to 1.4 times the sd (86-95 %) and 3 of 4 are found, the three that the exact
    /// profile's map finds.
    pub(super) fn covariance(&self, rows: &Rows, profile_fitted: &[bool]) -> DVector<f64> {
        self.of(rows, Some(profile_fitted))
    }

    /// `robust / sigma`, divided by `sqrt(tau_int)` in the passes not marked in
    /// `white_passes` (`None`: in none); 0 where not fitted.
    fn of(&self, rows: &Rows, white_passes: Option<&[bool]>) -> DVector<f64> {
        DVector::from_fn(rows.present.len(), |row, _| {
            if !rows.present[row] {
                return 0.0;
            }
            let (p, s) = rows.sensor_of_row[row];
            let white = white_passes.is_none_or(|w| w.get(p).copied().unwrap_or(false));
            let c = if white { 1.0 } else { self.corr_time[p][s] };
            self.robust[row] / self.sigma[p][s] / c.sqrt()
        })
    }

    /// After a fit with residual `resid` (prediction - target, per row): each used
    /// sensor's scale the robust residual scale (1.4826 x the median absolute residual, at
    /// least 1e-6 of its data noise and 1e-9 of its peak), the Huber weight `huber / e` of
    /// each row whose residual is `e > huber` scales (none if `huber` is 0), and the
    /// correlation time of the weighted residual.
    pub(super) fn update(
        &mut self,
        passes: &[PassData],
        rows: &Rows,
        resid: &DVector<f64>,
        huber: f64,
    ) {
        for (p, pd) in passes.iter().enumerate() {
            for s in 0..pd.sensors.len() {
                if !pd.active[s] {
                    continue;
                }
                let rs = rows.of_sensor(pd, s);
                let mut ab: Vec<f64> = rs.iter().map(|&r| resid[r].abs()).collect();
                let peak = pd.meas[s].iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let scale = (1.4826 * median(&mut ab))
                    .max(1e-6 * pd.noise_data[s])
                    .max(1e-9 * peak)
                    .max(f64::MIN_POSITIVE);
                self.sigma[p][s] = scale;
                for &r in &rs {
                    let e = resid[r].abs() / scale;
                    self.robust[r] = if huber > 0.0 && e > huber {
                        huber / e
                    } else {
                        1.0
                    };
                }
                let rr: Vec<f64> = rs.iter().map(|&r| resid[r] * self.robust[r]).collect();
                self.corr_time[p][s] = correlation_time(&rr);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::passes::testing::pass;

    /// A residual of +-1 with one spike of 20: the scale is 1.4826 (the median absolute
    /// residual), the spike weighs `huber / e`, the rest 1, the alternating residual has a
    /// correlation time of 1; a flagged sensor keeps its start scale and weighs 0; a
    /// correlation time of 4 halves a row's covariance weight unless its pass's profile is
    /// corrected in the fit, and never touches the fit's weight.
    #[test]
    fn robust_scale_huber_weights_and_correlation_time() {
        let n = 101;
        let passes = [pass(vec![vec![1.0; n], vec![5.0; n]], vec![true, false], 0)];
        let rows = Rows::new(&passes, 2 * n);
        let mut wts = Weights::new(&passes, 2 * n);
        assert_eq!(wts.sigma[0], [0.01, 0.01]);
        let mut resid = DVector::from_fn(2 * n, |r, _| if r % 2 == 0 { 1.0 } else { -1.0 });
        resid[50] = 20.0;
        wts.update(&passes, &rows, &resid, 3.0);
        let scale = 1.4826;
        assert!((wts.sigma[0][0] - scale).abs() < 1e-12);
        assert_eq!(wts.sigma[0][1], 0.01);
        assert!((wts.robust[50] - 3.0 / (20.0 / scale)).abs() < 1e-12);
        assert!(wts.robust[..n]
            .iter()
            .enumerate()
            .all(|(r, &w)| r == 50 || w == 1.0));
        assert_eq!(wts.corr_time[0][0], 1.0);
        let w = wts.fit(&rows);
        assert!((w[0] - 1.0 / scale).abs() < 1e-12 && w[n] == 0.0);
        assert_eq!(wts.covariance(&rows, &[false])[0], w[0]);
        // a residual correlated over 4 samples: the covariance counts a quarter of them,
        // except in a pass whose profile is corrected in the fit
        wts.corr_time[0][0] = 4.0;
        assert!((wts.covariance(&rows, &[false])[0] - w[0] / 2.0).abs() < 1e-12);
        assert_eq!(wts.covariance(&rows, &[true])[0], w[0]);
        assert_eq!(wts.fit(&rows)[0], w[0]);
        // no Huber: every weight 1
        wts.update(&passes, &rows, &resid, 0.0);
        assert_eq!(wts.robust[50], 1.0);
    }
}
