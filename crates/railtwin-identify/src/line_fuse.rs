//! Several passes over one line fused into one map: each pass is mapped on its own (its own
//! nuisances: speed, clock, load, gains, its pilots), then each fastener's estimates are
//! combined.
//!
//! What combines is what the data of each pass alone say of a fastener: its data-only
//! estimate `g_d` with variance `v_d` (the segment's estimate with the healthy population's
//! prior taken out, [`crate::result::FastenerEstimate::gamma_data`]). The passes' noise,
//! nuisances and fits are independent, so the fused data-only estimate is the
//! inverse-variance mean, `1/v = sum 1/v_d`, `g = v sum g_d / v_d`, and its standard
//! deviation falls as `1/sqrt(N)` with `N` passes. The population's prior is counted once,
//! not once per pass. The healthy spread `tau` is the track's (the same fasteners in every
//! pass): the mean of the passes' estimates for the segment. The test is the field method's
//! on the fused estimate, `z = g / sqrt(tau^2 + v)`, at the line's threshold (per line or per
//! km, [`crate::line::line_test`]); a fastener above it is reported with its data-only
//! estimate (as a fastener taken as failed is), any other with the estimate under the
//! population's prior `N(0, tau^2)`.
//!
//! What fusion cannot do: `tau` stays in the test however many passes there are, so a
//! fastener whose support is within a few `tau` of the healthy ones is not found by more
//! passes of one campaign (it is by the comparison with its own earlier support:
//! `railtwin compare-maps`). Each fastener's estimate is combined alone (the correlation
//! between neighbours within a pass is not carried). A segment that failed in a pass is
//! fused from the other passes (a warning says which); a segment that failed in every pass
//! is missing from the map.

use crate::error::IdentifyError;
use crate::experiment::ExperimentSet;
use crate::field::failure;
use crate::line::{self, LineResult, LineSettings, SegmentOutcome, SharedNuisances};
use crate::result::{Detection, FastenerEstimate, NuisanceEstimate};

/// Checks that every pass's experiment is the line of the first: the same fasteners (count
/// and positions) and fastener spacing; the error names the pass that differs.
pub fn check_same_line(sets: &[&ExperimentSet]) -> Result<(), IdentifyError> {
    let Some(first) = sets.first() else {
        return Err(IdentifyError::bad("passes", "experiments", "no pass given"));
    };
    let spacing = |s: &ExperimentSet| s.experiments[0].scenario.track.fastener_spacing_m;
    for (k, s) in sets.iter().enumerate().skip(1) {
        let same = s.candidates.len() == first.candidates.len()
            && s.candidates
                .iter()
                .zip(&first.candidates)
                .all(|(a, b)| (a.x_m - b.x_m).abs() < 1e-9)
            && spacing(s) == spacing(first);
        if !same {
            return Err(IdentifyError::bad(
                &s.path,
                "[search]",
                format!(
                    "pass {} is not the line of pass 1 ({}): {} fasteners from {} to {} m at {} m spacing against {} from {} to {} m at {} m: allowed passes over the same fasteners",
                    k + 1,
                    first.path.display(),
                    s.candidates.len(),
                    s.search.x_min_m,
                    s.search.x_max_m,
                    spacing(s),
                    first.candidates.len(),
                    first.search.x_min_m,
                    first.search.x_max_m,
                    spacing(first)
                ),
            ));
        }
    }
    Ok(())
}

/// The fused map of `passes` (each pass's map of the line of `set`, mapped with
/// `settings`): see the module. The result is a line map like a pass's (fasteners.csv,
/// segments.csv, summary.json; each segment's runs, columns and wall time summed over the
/// passes; its nuisances those of every pass, each with its pass index; the line's runs and
/// columns those of the passes' segment and pilot fits).
pub fn fuse(
    set: &ExperimentSet,
    settings: &LineSettings,
    passes: &[LineResult],
    wall_s: f64,
) -> Result<LineResult, IdentifyError> {
    let plans = line::plan(set, settings)?;
    let test = line::line_test(set, settings);
    let normal = failure::std_normal();
    let mut warnings = Vec::new();
    let mut segments = Vec::with_capacity(plans.len());
    for plan in &plans {
        let fitted: Vec<(usize, &SegmentOutcome)> = passes
            .iter()
            .enumerate()
            .filter_map(|(p, r)| {
                r.segments
                    .iter()
                    .find(|s| s.plan.index == plan.index && s.error.is_none())
                    .map(|s| (p, s))
            })
            .collect();
        let mut out = SegmentOutcome::empty(plan);
        if fitted.is_empty() {
            out.error = Some(format!(
                "failed in every one of the {} passes",
                passes.len()
            ));
            segments.push(out);
            continue;
        }
        if fitted.len() < passes.len() {
            let missing: Vec<String> = (0..passes.len())
                .filter(|p| !fitted.iter().any(|(q, _)| q == p))
                .map(|p| (p + 1).to_string())
                .collect();
            warnings.push(format!(
                "segment {} ({:.3} .. {:.3} m) failed in pass(es) {}: fused from the other {}",
                plan.index,
                plan.core_from_m,
                plan.core_to_m,
                missing.join(", "),
                fitted.len()
            ));
        }
        let tol = 1e-6 * set.experiments[0].scenario.track.fastener_spacing_m;
        for (p, s) in &fitted {
            let same = (s.plan.core_from_m - plan.core_from_m).abs() <= tol
                && (s.plan.core_to_m - plan.core_to_m).abs() <= tol
                && s.fasteners.len() == fitted[0].1.fasteners.len();
            if !same {
                return Err(IdentifyError::bad(
                    "passes",
                    format!("pass {} segment {}", p + 1, plan.index),
                    format!(
                        "its core {:.3} .. {:.3} m with {} fasteners is not the line's {:.3} .. {:.3} m with {}: allowed passes mapped with the same line settings",
                        s.plan.core_from_m,
                        s.plan.core_to_m,
                        s.fasteners.len(),
                        plan.core_from_m,
                        plan.core_to_m,
                        fitted[0].1.fasteners.len()
                    ),
                ));
            }
        }
        let tau = fitted.iter().map(|(_, s)| s.healthy_scatter).sum::<f64>() / fitted.len() as f64;
        let first = fitted[0].1;
        for (k, f0) in first.fasteners.iter().enumerate() {
            // the same fastener in every pass (its position, not only its place in the list)
            let each: Vec<&FastenerEstimate> = fitted
                .iter()
                .filter_map(|(_, s)| s.fasteners.get(k))
                .filter(|f| (f.x_m - f0.x_m).abs() <= tol)
                .collect();
            if each.len() != fitted.len() {
                return Err(IdentifyError::bad(
                    "passes",
                    format!("segment {} fastener {}", plan.index, f0.index),
                    format!(
                        "the passes' segments list their fasteners at different positions (pass 1 at {:.3} m): allowed passes over the same fasteners",
                        f0.x_m
                    ),
                ));
            }
            let f = fuse_fastener(&normal, &each, tau, test.z_threshold)?;
            if f.z.is_some_and(|z| z > test.z_threshold) {
                out.detections.push(Detection {
                    x_m: f0.x_m,
                    gamma: f.gamma,
                    gamma_std: f.gamma_std,
                });
            }
            out.fasteners.push(f);
        }
        out.healthy_scatter = tau;
        out.z_threshold = test.z_threshold;
        for (p, s) in &fitted {
            out.nuisances
                .extend(s.nuisances.iter().map(|n| NuisanceEstimate {
                    experiment: Some(*p),
                    ..n.clone()
                }));
            out.warnings
                .extend(s.warnings.iter().map(|w| format!("pass {}: {w}", p + 1)));
            out.forward_runs += s.forward_runs;
            out.sensitivity_columns += s.sensitivity_columns;
            out.wall_s += s.wall_s;
        }
        let all = |v: &dyn Fn(&SegmentOutcome) -> Option<bool>| {
            fitted
                .iter()
                .map(|(_, s)| v(s))
                .try_fold(true, |a, b| b.map(|b| a && b))
        };
        out.model_explains_data = all(&|s| s.model_explains_data);
        out.detections_reliable = all(&|s| s.detections_reliable);
        out.adequacy_reasons = fitted
            .iter()
            .flat_map(|(p, s)| {
                s.adequacy_reasons
                    .iter()
                    .map(move |r| format!("pass {}: {r}", p + 1))
            })
            .collect();
        segments.push(out);
    }
    let shared = SharedNuisances {
        estimates: passes
            .iter()
            .enumerate()
            .flat_map(|(p, r)| {
                r.nuisances.iter().map(move |n| NuisanceEstimate {
                    experiment: Some(p),
                    ..n.clone()
                })
            })
            .collect(),
        ..line::stated(set)
    };
    let mut r = line::stitch(set, &shared, Vec::new(), segments, wall_s).with_test(set, settings);
    // the work of the passes' pilot fits too (kept apart from their segments')
    let pilot_fits = || passes.iter().flat_map(|m| &m.pilot_fits);
    r.forward_runs += pilot_fits().map(|s| s.forward_runs).sum::<u64>();
    r.sensitivity_columns += pilot_fits().map(|s| s.sensitivity_columns).sum::<u64>();
    r.warnings.splice(0..0, warnings);
    Ok(r)
}

/// passes.csv: one row per fused pass (`sets[k]`'s map `maps[k]`).
pub fn passes_csv(sets: &[&ExperimentSet], maps: &[LineResult]) -> String {
    let mut out = String::from(
        "pass,experiment,fasteners,detections,support_std_median,failed_segments,segments_s,wall_s\n",
    );
    for (k, (set, m)) in sets.iter().zip(maps).enumerate() {
        let mut stds: Vec<f64> = m.fasteners.iter().map(|f| f.support_std).collect();
        stds.sort_by(f64::total_cmp);
        let n = stds.len();
        let median = match n {
            0 => f64::NAN,
            _ if n % 2 == 1 => stds[n / 2],
            _ => 0.5 * (stds[n / 2 - 1] + stds[n / 2]),
        };
        out += &format!(
            "{},\"{}\",{},{},{},{},{},{}\n",
            k + 1,
            set.path.display().to_string().replace('"', "\"\""),
            m.fasteners.len(),
            m.detections.len(),
            median,
            m.segments.iter().filter(|s| s.error.is_some()).count(),
            m.segments
                .iter()
                .chain(&m.pilot_fits)
                .map(|s| s.wall_s)
                .sum::<f64>(),
            m.wall_s
        );
    }
    out
}

/// Writes the fused map to `dir` (fasteners.csv, segments.csv, summary.json, as a pass's)
/// and passes.csv, each file whole or not at all.
pub fn write(
    dir: &std::path::Path,
    fused: &LineResult,
    sets: &[&ExperimentSet],
    maps: &[LineResult],
) -> Result<(), IdentifyError> {
    fused.write(dir)?;
    crate::synth::write_atomic(&dir.join("passes.csv"), passes_csv(sets, maps).as_bytes())
}

/// One fastener's estimates from several passes fused (see the module).
fn fuse_fastener(
    normal: &statrs::distribution::Normal,
    each: &[&FastenerEstimate],
    tau: f64,
    z_threshold: f64,
) -> Result<FastenerEstimate, IdentifyError> {
    let f0 = each[0];
    let (mut prec, mut sum) = (0.0, 0.0);
    let (mut ks_sum, mut ks_n) = (0.0, 0.0);
    for f in each {
        let (Some(g), Some(s)) = (f.gamma_data, f.gamma_data_std) else {
            return Err(IdentifyError::Solver(format!(
                "the fastener at {} m has no data-only estimate (a map made before passes could be fused, or not by the field method): map the passes again",
                f.x_m
            )));
        };
        let w = 1.0 / (s * s).max(f64::MIN_POSITIVE);
        prec += w;
        sum += w * g;
        // the pass's stiffness factor: support = ks (1 - gamma)
        if let Some(sup) = f.support {
            if (1.0 - f.gamma).abs() > 1e-6 {
                ks_sum += sup / (1.0 - f.gamma);
                ks_n += 1.0;
            }
        }
    }
    let (gd, vd) = (sum / prec, 1.0 / prec);
    let (z, p_fail) = failure::failure_test(normal, gd, vd, tau, true);
    // detected: the data-only estimate (as the field method reports a fastener taken as
    // failed); otherwise under the healthy population's prior N(0, tau^2)
    let (g, v) = if z > z_threshold {
        (gd, vd)
    } else {
        let v = 1.0 / (prec + 1.0 / (tau * tau));
        (v * sum, v)
    };
    let ks = if ks_n > 0.0 { ks_sum / ks_n } else { 1.0 };
    Ok(FastenerEstimate {
        index: f0.index,
        x_m: f0.x_m,
        gamma: g,
        gamma_std: v.sqrt(),
        support: Some(ks * (1.0 - g)),
        support_std: Some(ks * v.sqrt()),
        z: Some(z),
        p_fail: Some(p_fail),
        gamma_data: Some(gd),
        gamma_data_std: Some(vd.sqrt()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn est(g: f64, s: f64) -> FastenerEstimate {
        FastenerEstimate {
            index: 0,
            x_m: 40.2,
            gamma: g,
            gamma_std: s,
            support: Some(1.0 - g),
            support_std: Some(s),
            z: None,
            p_fail: None,
            gamma_data: Some(g),
            gamma_data_std: Some(s),
        }
    }

    /// Two passes with data-only estimates 0.2 +- 0.04 and 0.5 +- 0.03: the fused estimate
    /// is their inverse-variance mean (by hand: (0.2/16 + 0.5/9) / (1/16 + 1/9) = 0.392,
    /// std 0.024), and z = 0.392 / sqrt(0.1^2 + 0.024^2) = 3.81: under a threshold of 4 the
    /// reported gamma is shrunk by the population's prior (one prior, not two: precision
    /// 1/0.024^2 + 1/0.1^2); above a threshold of 3 it is the data-only one. N equal passes
    /// give std / sqrt(N).
    #[test]
    fn passes_fuse_by_their_precisions_with_one_prior() {
        let n = failure::std_normal();
        let (a, b) = (est(0.2, 0.04), est(0.5, 0.03));
        let f = fuse_fastener(&n, &[&a, &b], 0.1, 4.0).unwrap();
        let prec = 1.0 / 0.04f64.powi(2) + 1.0 / 0.03f64.powi(2);
        let gd = (0.2 / 0.04f64.powi(2) + 0.5 / 0.03f64.powi(2)) / prec;
        assert!((f.gamma_data.unwrap() - 0.392).abs() < 5e-4, "{f:?}");
        assert!((f.gamma_data.unwrap() - gd).abs() < 1e-12);
        assert!((f.gamma_data_std.unwrap() - 0.024).abs() < 1e-12);
        let z = gd / (0.01 + 1.0 / prec).sqrt();
        assert!(
            (f.z.unwrap() - z).abs() < 1e-12 && (z - 3.81).abs() < 5e-3,
            "{z}"
        );
        let v = 1.0 / (prec + 100.0);
        assert!((f.gamma - v * gd * prec).abs() < 1e-12 && (f.gamma_std - v.sqrt()).abs() < 1e-12);
        let f = fuse_fastener(&n, &[&a, &b], 0.1, 3.0).unwrap();
        assert!((f.gamma - gd).abs() < 1e-12 && (f.gamma_std - 0.024).abs() < 1e-12);
        for k in [1usize, 2, 4, 8] {
            let e = est(0.3, 0.05);
            let all: Vec<&FastenerEstimate> = (0..k).map(|_| &e).collect();
            let f = fuse_fastener(&n, &all, 0.1, 4.0).unwrap();
            let want = 0.05 / (k as f64).sqrt();
            assert!(
                (f.gamma_data_std.unwrap() - want).abs() < 1e-12,
                "{k}: {f:?}"
            );
            assert!((f.gamma_data.unwrap() - 0.3).abs() < 1e-12);
        }
    }

    /// A map without data-only estimates cannot be fused: the error says so.
    #[test]
    fn a_map_without_data_only_estimates_is_refused() {
        let mut a = est(0.2, 0.04);
        a.gamma_data = None;
        let e = fuse_fastener(&failure::std_normal(), &[&a], 0.1, 4.0).unwrap_err();
        assert!(e.to_string().contains("no data-only estimate"), "{e}");
    }
}
