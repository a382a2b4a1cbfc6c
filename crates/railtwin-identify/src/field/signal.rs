//! Signal tools of the field method: robust scales (median, noise from second differences),
//! the correlation time of a residual, normalised cross-correlations and their peak,
//! resampling with gaps. Times in s, values in the signal's unit.

/// The median of `v` (sorted in place), 0 if empty.
pub(super) fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Noise standard deviation from the data alone: the median absolute second difference
/// (`y[i-1] - 2 y[i] + y[i+1]` has variance `6 sigma^2` for white noise), robust to spikes
/// and hardly touched by a signal that is smooth at the sampling rate.
pub fn noise_from_data(values: &[f64], present: &[bool]) -> f64 {
    let mut d: Vec<f64> = (1..values.len().saturating_sub(1))
        .filter(|&i| present[i - 1] && present[i] && present[i + 1])
        .map(|i| (values[i - 1] - 2.0 * values[i] + values[i + 1]).abs())
        .collect();
    1.4826 * median(&mut d) / 6f64.sqrt()
}

/// Integrated autocorrelation time of a residual (1 for white noise), summed up to the first
/// lag whose autocorrelation falls below 0.05 (at most 500 lags).
pub(super) fn correlation_time(r: &[f64]) -> f64 {
    let n = r.len();
    if n < 4 {
        return 1.0;
    }
    let mean = r.iter().sum::<f64>() / n as f64;
    let var: f64 = r.iter().map(|v| (v - mean).powi(2)).sum::<f64>();
    if var <= 0.0 {
        return 1.0;
    }
    let mut tau = 1.0;
    for lag in 1..n.min(500) {
        let c: f64 = (0..n - lag)
            .map(|i| (r[i] - mean) * (r[i + lag] - mean))
            .sum::<f64>()
            / var;
        if c < 0.05 {
            break;
        }
        tau += 2.0 * c;
    }
    tau
}

/// Normalised cross-correlations `sum a[i] b[i - l] / (|a| |b|)` for the integer lags `l`
/// of `lags`.
pub(super) fn lag_correlations(
    a: &[f64],
    b: &[f64],
    lags: std::ops::RangeInclusive<i64>,
) -> Vec<f64> {
    let n = a.len().min(b.len()) as i64;
    let na = a.iter().map(|v| v * v).sum::<f64>().sqrt();
    let nb = b.iter().map(|v| v * v).sum::<f64>().sqrt();
    lags.map(|l| {
        let mut s = 0.0;
        for i in 0.max(l)..n.min(n + l) {
            s += a[i as usize] * b[(i - l) as usize];
        }
        s / (na * nb).max(f64::MIN_POSITIVE)
    })
    .collect()
}

/// The largest of `ys` by `key`, its index refined by a parabola through it and its
/// neighbours: (fractional index, value).
pub(super) fn parabolic_peak(ys: &[f64], key: impl Fn(f64) -> f64) -> (f64, f64) {
    let (ib, &yb) = ys
        .iter()
        .enumerate()
        .max_by(|x, y| key(*x.1).total_cmp(&key(*y.1)))
        .expect("at least one value");
    let mut frac = 0.0;
    if ib > 0 && ib + 1 < ys.len() {
        let (y0, y1, y2) = (ys[ib - 1], ys[ib], ys[ib + 1]);
        let den = y0 - 2.0 * y1 + y2;
        if den.abs() > 0.0 {
            frac = (0.5 * (y0 - y2) / den).clamp(-0.5, 0.5);
        }
    }
    (ib as f64 + frac, yb)
}

/// Lag (s) maximising the cross-correlation of `a` and `b` (both on a grid of step `h` s):
/// `a(t) ~ b(t - lag)`, within `max_lag_s`, with the normalised correlation there.
pub(super) fn best_lag(a: &[f64], b: &[f64], h: f64, max_lag_s: f64) -> (f64, f64) {
    let lmax = (max_lag_s / h).round() as i64;
    let cs = lag_correlations(a, b, -lmax..=lmax);
    let (i, c) = parabolic_peak(&cs, f64::abs);
    ((i - lmax as f64) * h, c)
}

/// Linear interpolation of `(t, v)` (with `present`) at `tq`; 0 outside or at gaps.
pub(super) fn resample(t: &[f64], v: &[f64], present: &[bool], tq: f64) -> f64 {
    if t.is_empty() || tq < t[0] || tq > t[t.len() - 1] {
        return 0.0;
    }
    let i = t.partition_point(|&x| x <= tq).saturating_sub(1);
    if i + 1 >= t.len() {
        return if present[i] { v[i] } else { 0.0 };
    }
    if !(present[i] && present[i + 1]) {
        return 0.0;
    }
    let w = (tq - t[i]) / (t[i + 1] - t[i]);
    v[i] * (1.0 - w) + v[i + 1] * w
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{rngs::StdRng, SeedableRng};
    use rand_distr::{Distribution, Normal};

    /// The median of odd and even counts, and of none.
    #[test]
    fn median_of_odd_even_and_empty() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 3.0, 2.0]), 2.5);
        assert_eq!(median(&mut []), 0.0);
    }

    /// White noise of sigma 0.3 on a smooth signal gives sigma within 6 %, spikes (one
    /// sample in 200) and masked values left aside.
    #[test]
    fn noise_from_second_differences() {
        let mut rng = StdRng::seed_from_u64(5);
        let n = Normal::new(0.0, 0.3).unwrap();
        let mut v: Vec<f64> = (0..4000)
            .map(|i| 10.0 * (i as f64 * 1e-3).sin() + n.sample(&mut rng))
            .collect();
        let mut present = vec![true; v.len()];
        for i in (0..v.len()).step_by(199) {
            v[i] += 50.0;
        }
        for p in present.iter_mut().skip(1000).take(500) {
            *p = false;
        }
        let s = noise_from_data(&v, &present);
        assert!((s / 0.3 - 1.0).abs() < 0.06, "sigma {s}");
    }

    /// White noise has a correlation time near 1; a moving average of 5 samples about 5.
    #[test]
    fn correlation_time_of_white_and_smoothed_noise() {
        let mut rng = StdRng::seed_from_u64(9);
        let n = Normal::new(0.0, 1.0).unwrap();
        let w: Vec<f64> = (0..20000).map(|_| n.sample(&mut rng)).collect();
        let t1 = correlation_time(&w);
        assert!((t1 - 1.0).abs() < 0.1, "white {t1}");
        let m: Vec<f64> = w.windows(5).map(|x| x.iter().sum::<f64>()).collect();
        let t5 = correlation_time(&m);
        // sum over |l| < 5 of (5 - |l|) / 5 = 5, less the lags below the 0.05 cut
        assert!(t5 > 4.0 && t5 < 5.5, "moving average {t5}");
    }

    /// The parabola through a sampled peak finds its fractional position.
    #[test]
    fn parabolic_peak_of_a_sampled_parabola() {
        let ys: Vec<f64> = (0..9).map(|i| -(i as f64 - 4.3).powi(2)).collect();
        let (i, _) = parabolic_peak(&ys, |v| v);
        assert!((i - 4.3).abs() < 1e-12, "{i}");
    }

    /// A pulse delayed by 12 ms is found 12 ms late with correlation 1; reversed, with -1.
    #[test]
    fn best_lag_of_a_delayed_pulse() {
        let h = 1e-3;
        let pulse = |t: f64| (-((t - 0.2) / 0.01).powi(2)).exp();
        let b: Vec<f64> = (0..400).map(|k| pulse(k as f64 * h)).collect();
        let a: Vec<f64> = (0..400).map(|k| pulse(k as f64 * h - 0.012)).collect();
        let (lag, c) = best_lag(&a, &b, h, 0.05);
        assert!(
            (lag - 0.012).abs() < 1e-4 && (c - 1.0).abs() < 1e-3,
            "{lag} {c}"
        );
        let neg: Vec<f64> = a.iter().map(|v| -v).collect();
        let (lag, c) = best_lag(&neg, &b, h, 0.05);
        assert!(
            (lag - 0.012).abs() < 1e-4 && (c + 1.0).abs() < 1e-3,
            "{lag} {c}"
        );
    }

    /// Linear interpolation inside, 0 outside and next to a missing sample.
    #[test]
    fn resample_interpolates_and_leaves_gaps_at_zero() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let v = [0.0, 10.0, 20.0, 30.0];
        let present = [true, true, false, true];
        assert_eq!(resample(&t, &v, &present, 0.25), 2.5);
        assert_eq!(resample(&t, &v, &present, 1.5), 0.0);
        assert_eq!(resample(&t, &v, &present, -0.1), 0.0);
        assert_eq!(resample(&t, &v, &present, 3.0), 30.0);
    }
}
