//! Start values of a pass's speed factor and clock offset, from its record alone (the fit is
//! local: a start more than a sleeper period off ends on the wrong sleeper).
//!
//! Wayside: each sensor's axle passages lag the nominal run by `(x - x_eff)(1/v - 1/v0) -
//! clock` ([`wayside_start`]). On board: the sleeper-passing frequency `v / l_s`
//! ([`sleeper_passing_hz`]); with a clock that is a
//! position along the rail, the drift of the lag to the nominal run along the record
//! ([`windowed_lag_start`]). [`start_values`] takes what applies.

use crate::experiment::Experiment;
use crate::nuisance::{self, NuisanceSwitches};
use crate::settings::FieldSettings;
use railtwin_model::Scenario;

use super::passes::Screening;
use super::signal::{lag_correlations, parabolic_peak};

/// Wayside: the speed factor and the clock offset (s) from the lags of the axle passages at
/// the sensors, `(x_m, lag_s, |correlation|)`, to the nominal run (speed `v0` m/s): the
/// least-squares line `lag = a + b (x - x_eff)` gives `1/v = 1/v0 + b` and `clock = -a`
/// (`x_eff`, m: the vehicle's mean wheelset position at the start), each clamped to its
/// range and left at 1 / 0 s when switched off.
pub(super) fn wayside_start(
    lags: &[(f64, f64, f64)],
    x_eff: f64,
    v0: f64,
    sw: &NuisanceSwitches,
) -> (f64, f64) {
    let (mut vf, mut tau) = (1.0, 0.0);
    let n = lags.len() as f64;
    let xm = lags.iter().map(|l| l.0 - x_eff).sum::<f64>() / n;
    let lm = lags.iter().map(|l| l.1).sum::<f64>() / n;
    let sxx: f64 = lags.iter().map(|l| (l.0 - x_eff - xm).powi(2)).sum();
    let sxy: f64 = lags.iter().map(|l| (l.0 - x_eff - xm) * (l.1 - lm)).sum();
    let b = if sw.speed && sxx > 0.0 {
        sxy / sxx
    } else {
        0.0
    };
    let a = lm - b * xm;
    if sw.speed {
        vf = (1.0 / (1.0 / v0 + b)) / v0;
        vf = vf.clamp(
            nuisance::SPEED_FACTOR_RANGE.0,
            nuisance::SPEED_FACTOR_RANGE.1,
        );
    }
    if sw.clock {
        tau = (-a).clamp(
            nuisance::CLOCK_OFFSET_RANGE_S.0,
            nuisance::CLOCK_OFFSET_RANGE_S.1,
        );
    }
    (vf, tau)
}

/// The start values `(speed factor, clock offset s)` of pass `p` (record `e`, its fitted
/// scenario `sc`, the sensors screened in `scr` on a grid of step `h` s, samples `present`):
/// from the wayside lags with two wayside sensors or more; without any, on board, from the
/// sleeper frequency, then (with `on_board_clock`) the drift of the
/// lag along the record. Progress goes to `say`, what cannot be estimated to `warnings`.
#[allow(clippy::too_many_arguments)]
pub(super) fn start_values(
    p: usize,
    e: &Experiment,
    sc: &Scenario,
    scr: &Screening,
    present: &[Vec<bool>],
    settings: &FieldSettings,
    h: f64,
    say: &dyn Fn(&str),
    warnings: &mut Vec<String>,
) -> (f64, f64) {
    let sw = settings.switches;
    let (lags, active) = (&scr.lags, &scr.active);
    let v0 = sc.run.speed_m_s();
    let offs = sc.vehicle.wheelset_offsets_m();
    let x_eff = sc.run.x_front_start_m + offs.iter().sum::<f64>() / 4.0;
    let (mut vf, mut tau) = (1.0, 0.0);
    if lags.len() >= 2 && (sw.speed || sw.clock) {
        (vf, tau) = wayside_start(lags, x_eff, v0, &sw);
        say(&format!(
            "pass {pass_no}: start values from the axle passages: speed {:.3} km/h, clock offset {:.4} s",
            sc.run.speed_kmh * vf,
            tau, pass_no = p + 1
        ));
    } else if lags.is_empty() {
        if sw.clock && !settings.on_board_clock {
            warnings.push(format!(
                "pass {pass_no}: clock offset not estimated: on-board signals alone cannot tell it from the position of the vehicle (0 s assumed: give position-referenced times)", pass_no = p + 1
            ));
        }
        // on board: the speed from the sleeper-passing frequency v / l_s (not scanned when
        // the speed is not estimated, a line's segments take the pilots', nor when the
        // stated speed is already the record's, a line's pilots take the whole record's)
        let sleeper = (sw.speed && settings.on_board_speed_scan)
            .then(|| sleeper_passing_hz(e, active, present))
            .flatten();
        if let Some(f) = sleeper {
            let range = nuisance::SPEED_FACTOR_RANGE;
            vf = (f * sc.track.fastener_spacing_m / v0).clamp(range.0, range.1);
            say(&format!(
                "pass {pass_no}: start value from the sleeper-passing frequency {:.3} Hz: speed {:.3} km/h",
                f,
                sc.run.speed_kmh * vf, pass_no = p + 1
            ));
        }
        // a clock that is a position along the rail: speed and clock from the drift of
        // the lag between the data and the nominal run along the record
        if settings.on_board_clock && (sw.speed || sw.clock) {
            let max_lag =
                (0.45 * sc.track.fastener_spacing_m / v0).max(settings.on_board_lag_search_s);
            if let Some((vl, cl, cmin)) = windowed_lag_start(&scr.on_board_series, h, max_lag) {
                let vl = if sw.speed { vl } else { 1.0 };
                // accepted near the speed the record gives (a lag of another sleeper
                // would move the speed by a sleeper period over the record)
                if cmin > 0.3 && (!sw.speed || (vl - vf).abs() < 3e-3) {
                    if sw.speed {
                        vf = vl.clamp(
                            nuisance::SPEED_FACTOR_RANGE.0,
                            nuisance::SPEED_FACTOR_RANGE.1,
                        );
                    }
                    if sw.clock {
                        tau = cl.clamp(
                            nuisance::CLOCK_OFFSET_RANGE_S.0,
                            nuisance::CLOCK_OFFSET_RANGE_S.1,
                        );
                    }
                    say(&format!(
                        "pass {pass_no}: start values from the lag to the nominal run along the record (least correlation {cmin:.2}): speed {:.3} km/h, clock offset {:.5} s",
                        sc.run.speed_kmh * vf,
                        tau, pass_no = p + 1
                    ));
                }
            }
        }
    }
    (vf, tau)
}

/// Windows of the record over which [`windowed_lag_start`] measures the lag.
const LAG_WINDOWS: usize = 4;

/// On board with a clock that is a position along the rail: the speed factor and the clock
/// offset (s) from the lag between the data `a` and the nominal run `b` (pairs per sensor,
/// de-meaned, on a grid of step `h` s, `a` zero where there are no data), measured in
/// [`LAG_WINDOWS`] windows of the recorded part within `max_lag_s` and summed over the
/// sensors. At recorder time `t` the data read what the nominal run (speed `v0`) reads at
/// model time `vf (t + c)`: the lag `t - vf (t + c)` is a straight line in `t`, fitted by
/// least squares. With the least correlation of the windows; `None` if there is too little
/// record.
fn windowed_lag_start(
    series: &[(Vec<f64>, Vec<f64>)],
    h: f64,
    max_lag_s: f64,
) -> Option<(f64, f64, f64)> {
    let n = series.iter().map(|(a, b)| a.len().min(b.len())).min()?;
    let (first, last) = series.iter().fold((n, 0), |(f, l), (a, _)| {
        let f2 = a[..n].iter().position(|v| *v != 0.0).unwrap_or(n);
        let l2 = a[..n].iter().rposition(|v| *v != 0.0).unwrap_or(0);
        (f.min(f2), l.max(l2))
    });
    let lmax = (max_lag_s / h).round() as i64;
    let width = (last + 1).saturating_sub(first) / LAG_WINDOWS;
    if width < 4 * lmax.max(1) as usize {
        return None;
    }
    let mut pts = Vec::new();
    let mut cmin = f64::INFINITY;
    for w in 0..LAG_WINDOWS {
        let r = first + w * width..first + (w + 1) * width;
        let mut cs = vec![0.0; (2 * lmax + 1) as usize];
        for (a, b) in series {
            for (acc, c) in
                cs.iter_mut()
                    .zip(lag_correlations(&a[r.clone()], &b[r.clone()], -lmax..=lmax))
            {
                *acc += c / series.len() as f64;
            }
        }
        let (i, c) = parabolic_peak(&cs, |v| v);
        cmin = cmin.min(c);
        let t_mid = (r.start + r.end) as f64 * 0.5 * h;
        pts.push((t_mid, (i - lmax as f64) * h));
    }
    // lag = t - vf (t + c) = (1 - vf) t - vf c
    let k = pts.len() as f64;
    let tm = pts.iter().map(|p| p.0).sum::<f64>() / k;
    let lm = pts.iter().map(|p| p.1).sum::<f64>() / k;
    let stt: f64 = pts.iter().map(|p| (p.0 - tm).powi(2)).sum();
    let stl: f64 = pts.iter().map(|p| (p.0 - tm) * (p.1 - lm)).sum();
    let slope = stl / stt;
    let vf = 1.0 - slope;
    let c = -(lm - slope * tm) / vf;
    Some((vf, c, cmin))
}

/// On board: the sleeper-passing frequency of the pass `e`, Hz, as the sensor among
/// `active` (their samples `present`) that shows it best reads it (the speed starts from it
/// times the fastener spacing); `None` without an active sensor.
fn sleeper_passing_hz(e: &Experiment, active: &[bool], present: &[Vec<bool>]) -> Option<f64> {
    use rayon::prelude::*;
    let sc = &e.scenario;
    let f0 = sc.run.speed_m_s() / sc.track.fastener_spacing_m;
    // the sensors' scans in parallel (a line's whole record is scanned before any fit can
    // start); collected in order, so the choice is that of a scan in sequence
    let scans: Vec<(f64, f64)> = (0..e.sensors.len())
        .into_par_iter()
        .filter(|&s| active[s])
        .map(|s| sleeper_frequency(&e.times_s, &e.values[s], &present[s], f0))
        .collect();
    scans
        .into_iter()
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(f, _)| f)
}

/// On board: the speed (m/s) of the pass `e` from its record alone, as the field method
/// starts from it ([`sleeper_passing_hz`] over its on-board sensors); `None` without
/// on-board sensors.
pub(crate) fn on_board_speed_m_s(e: &Experiment) -> Option<f64> {
    let present: Vec<Vec<bool>> = e
        .values
        .iter()
        .map(|v| v.iter().map(|x| x.is_finite()).collect())
        .collect();
    let active: Vec<bool> = e.sensors.iter().map(|s| !s.quantity.is_wayside()).collect();
    sleeper_passing_hz(e, &active, &present).map(|f| f * e.scenario.track.fastener_spacing_m)
}

/// The frequency (Hz) within +-5 % of `f0` at which the de-meaned signal has the most power
/// at it and its second and third harmonics (a scan in steps of 0.02 % of `f0`, refined by
/// a parabola), and that power relative to the signal's variance.
fn sleeper_frequency(t: &[f64], v: &[f64], present: &[bool], f0: f64) -> (f64, f64) {
    let pts: Vec<(f64, f64)> = t
        .iter()
        .zip(v)
        .zip(present)
        .filter(|(_, p)| **p)
        .map(|((t, v), _)| (*t, *v))
        .collect();
    let n = pts.len().max(1) as f64;
    let mean = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let var = pts.iter().map(|p| (p.1 - mean).powi(2)).sum::<f64>() / n;
    let steps = 500;
    let (fa, df) = (0.95 * f0, 0.1 * f0 / steps as f64);
    let ps = scan_powers(&pts, mean, fa, df, steps);
    let (i, _) = parabolic_peak(&ps, |v| v);
    // a long record's line is narrower than the scan's step (1 / duration against 0.02 % of
    // f0 = 0.007 Hz at 35 Hz, 140 s): scanned again within two steps of the peak
    let fine = 100;
    let (fa2, df2) = (fa + (i - 2.0) * df, 4.0 * df / fine as f64);
    let ps = scan_powers(&pts, mean, fa2, df2, fine);
    let (i, pb) = parabolic_peak(&ps, |v| v);
    (fa2 + i * df2, pb / var.max(f64::MIN_POSITIVE))
}

/// Per frequency `f_k = fa + k df` (`k = 0 ..= steps`): the power of the de-meaned samples
/// `pts` (time s, value) at `f_k`, `2 f_k` and `3 f_k` summed, each `|sum y e^(i w t)|^2 / n^2`.
/// Per sample the phasor at the scan's first frequency is rotated by the step's phasor
/// (`h f_k = h fa + k h df`): two sines and cosines per sample and harmonic, where
/// evaluating each term needs one per frequency.
fn scan_powers(pts: &[(f64, f64)], mean: f64, fa: f64, df: f64, steps: usize) -> Vec<f64> {
    let n = pts.len().max(1) as f64;
    let mut acc = vec![(0.0f64, 0.0f64); 3 * (steps + 1)];
    for (t, y) in pts {
        let y = y - mean;
        for h in 1..=3 {
            let w = 2.0 * std::f64::consts::PI * h as f64;
            let (s0, c0) = (w * fa * t).sin_cos();
            let (sq, cq) = (w * df * t).sin_cos();
            let (mut zr, mut zi) = (c0, s0);
            for a in &mut acc[(h - 1) * (steps + 1)..h * (steps + 1)] {
                a.0 += y * zr;
                a.1 += y * zi;
                (zr, zi) = (zr * cq - zi * sq, zr * sq + zi * cq);
            }
        }
    }
    let power = |a: (f64, f64)| (a.0 * a.0 + a.1 * a.1) / (n * n);
    // the ripple is rich in harmonics: their powers summed sharpen the peak
    (0..=steps)
        .map(|k| (0..3).map(|h| power(acc[h * (steps + 1) + k])).sum())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rotated phasors give the Fourier sums term by term: against the direct sum of
    /// cosines and sines at every tenth frequency of a 500-step scan, on unevenly spaced
    /// samples (a gap, jittered times), to 1e-9 of the largest power.
    #[test]
    fn scan_powers_match_the_direct_sums() {
        let pts: Vec<(f64, f64)> = (0..3000)
            .filter(|k| !(1200..1500).contains(k))
            .map(|k| {
                let t = k as f64 * 1e-3 + 1e-4 * ((k * 7919) % 13) as f64 / 13.0;
                (
                    t,
                    (2.0 * std::f64::consts::PI * 34.0 * t).cos() + 0.2 * (t * 91.0).sin(),
                )
            })
            .collect();
        let mean = pts.iter().map(|p| p.1).sum::<f64>() / pts.len() as f64;
        let (fa, df, steps) = (33.0, 0.0072, 500);
        let fast = scan_powers(&pts, mean, fa, df, steps);
        let n = pts.len() as f64;
        let direct = |f: f64| {
            let w = 2.0 * std::f64::consts::PI * f;
            let (c, s) = pts.iter().fold((0.0, 0.0), |(c, s), (t, y)| {
                (
                    c + (y - mean) * (w * t).cos(),
                    s + (y - mean) * (w * t).sin(),
                )
            });
            (c * c + s * s) / (n * n)
        };
        let top = fast.iter().cloned().fold(0.0, f64::max);
        for k in (0..=steps).step_by(10) {
            let f = fa + k as f64 * df;
            let want = direct(f) + direct(2.0 * f) + direct(3.0 * f);
            assert!(
                (fast[k] - want).abs() <= 1e-9 * top,
                "at {f} Hz: {} against {want}",
                fast[k]
            );
        }
    }
    /// Lags made from a speed 2 % above the nominal and a clock offset of 0.05 s give them
    /// back; with the speed switched off, the clock alone from the mean lag.
    #[test]
    fn wayside_lags_give_speed_and_clock() {
        let (v0, vf, clock, x_eff) = (22.0, 1.02, 0.05, 20.0);
        let lags: Vec<(f64, f64, f64)> = [40.0, 52.5, 65.0, 77.5, 90.0]
            .iter()
            .map(|&x| (x, (x - x_eff) * (1.0 / (vf * v0) - 1.0 / v0) - clock, 1.0))
            .collect();
        let (f, c) = wayside_start(&lags, x_eff, v0, &NuisanceSwitches::all(true));
        assert!(
            (f - vf).abs() < 1e-12 && (c - clock).abs() < 1e-12,
            "{f} {c}"
        );
        let clock_only = NuisanceSwitches {
            speed: false,
            ..NuisanceSwitches::all(true)
        };
        let mean_lag = lags.iter().map(|l| l.1).sum::<f64>() / lags.len() as f64;
        let (f, c) = wayside_start(&lags, x_eff, v0, &clock_only);
        assert_eq!(f, 1.0);
        assert!((c + mean_lag).abs() < 1e-12, "{c}");
    }

    /// `n` samples at 1 kHz of a ripple at `f` Hz with a second harmonic (phase `phase2`).
    fn ripple(f: f64, n: usize, phase2: f64) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..n).map(|k| k as f64 * 1e-3).collect();
        let w = 2.0 * std::f64::consts::PI * f;
        let v = t
            .iter()
            .map(|t| (w * t).cos() + 0.3 * (2.0 * w * t + phase2).cos())
            .collect();
        (t, v)
    }

    /// A long record's ripple (60 s, its line 0.017 Hz wide, narrower than the first scan's
    /// 0.007 Hz steps can place by a parabola) is found within 2e-6 from a guess 2 % off:
    /// the second, finer scan.
    #[test]
    fn sleeper_frequency_of_a_long_record() {
        let f = 35.2013;
        let (t, v) = ripple(f, 60_000, 0.4);
        let (got, _) = sleeper_frequency(&t, &v, &vec![true; t.len()], f * 0.98);
        assert!((got / f - 1.0).abs() < 2e-6, "{got} Hz for {f}");
    }

    /// A ripple at 35.2 Hz with its harmonics is found within 0.05 % from a guess 3 % off.
    #[test]
    fn sleeper_frequency_of_a_ripple() {
        let f = 35.2;
        let (t, v) = ripple(f, 2000, 0.0);
        let (got, rel) = sleeper_frequency(&t, &v, &vec![true; t.len()], f * 1.03);
        assert!((got / f - 1.0).abs() < 5e-4, "{got} Hz");
        assert!(rel > 0.1, "relative power {rel}");
    }
}
