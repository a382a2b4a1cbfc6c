//! Monitoring a line over time: two fastener maps of the same line (a baseline campaign and
//! the current one, each the fasteners.csv of `railtwin identify-line`) compared fastener by
//! fastener, a test of deterioration at a stated false-alarm rate per km, and the work list
//! of the current campaign.
//!
//! # The change and its standard deviation
//!
//! For a fastener in both maps the change is `d = support_current - support_baseline` and its
//! standard deviation `sqrt(s_b^2 + s_c^2 + s_model^2)`: `s_b`, `s_c` the maps' own standard
//! deviations (the fit's), and `s_model` what neither map states. The healthy scatter of the
//! fasteners' stiffness belongs to each fastener and cancels in the difference, but each
//! campaign's nuisances (profile, speed, gains not quite those of the fit) and the model's
//! error do not: they leave a spread of `d` over the whole line. `s_model` is estimated
//! from that spread robustly, `s_model^2 = max(0, sigma_rob^2 - median(s_b^2 + s_c^2))`
//! with `sigma_rob = 1.4826 MAD(d)`, so that the few fasteners that really changed do not
//! inflate it. The median of `d` (a shift of the whole line: each map's support is relative
//! to its own fitted nominal) is removed before the test and reported.
//!
//! # The test
//!
//! One-sided (support dropped): `z = (d - median(d)) / std`, a fastener has deteriorated when
//! `z <= -z_threshold`. The false-alarm rate is stated per km of line: Bonferroni over the
//! fasteners of one km (`1000 m / spacing`), `alpha = rate_per_km / (1000 / spacing)` per
//! fastener and `z_threshold = Phi^-1(1 - alpha)`; `p = Phi(z)`, the one-sided p-value.
//!
//! # The work list
//!
//! Every fastener detected in the current map or deteriorated since the baseline, by
//! urgency: first the detected ones (failed now) by P(failed), then gamma, both
//! descending, then the deteriorated ones not (yet) detected by z, most negative first.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, Normal};

use crate::IdentifyError;

/// One row of a fastener map (fasteners.csv).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapFastener {
    /// Position, m.
    pub x_m: f64,
    pub segment: Option<usize>,
    /// Support (1 = nominal) and its standard deviation (same unit).
    pub support: f64,
    pub support_std: f64,
    pub gamma: f64,
    pub gamma_std: f64,
    pub z: f64,
    pub p_fail: f64,
    pub detected: bool,
}

/// A fastener map read from a file.
#[derive(Debug, Clone, PartialEq)]
pub struct FastenerMap {
    /// The fasteners.csv read.
    pub path: PathBuf,
    pub fasteners: Vec<MapFastener>,
    /// Fastener spacing, m (the median step of x_m).
    pub spacing_m: f64,
}

/// `path` itself if it is a file, else `path/fasteners.csv`.
pub fn map_file(path: &Path) -> PathBuf {
    if path.is_dir() {
        path.join("fasteners.csv")
    } else {
        path.to_path_buf()
    }
}

fn parse_f64(path: &Path, line: u64, col: &str, v: &str) -> Result<f64, IdentifyError> {
    let v = v.trim();
    if v.is_empty() {
        return Ok(f64::NAN);
    }
    v.parse::<f64>().map_err(|_| {
        IdentifyError::bad(
            path,
            format!("line {line}, column '{col}'"),
            format!("'{v}' is not a number"),
        )
    })
}

fn parse_bool(path: &Path, line: u64, col: &str, v: &str) -> Result<bool, IdentifyError> {
    match v.trim().to_ascii_lowercase().as_str() {
        "true" | "1" => Ok(true),
        "false" | "0" | "" => Ok(false),
        other => Err(IdentifyError::bad(
            path,
            format!("line {line}, column '{col}'"),
            format!("'{other}' is not true or false"),
        )),
    }
}

/// Reads a fastener map: a fasteners.csv of `railtwin identify-line` or the directory
/// holding it. Errors name the file, the line and the column.
pub fn read_map(path: &Path) -> Result<FastenerMap, IdentifyError> {
    let file = map_file(path);
    let text = std::fs::read_to_string(&file).map_err(|source| IdentifyError::Io {
        path: file.clone(),
        source,
    })?;
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr
        .headers()
        .map_err(|e| IdentifyError::bad(&file, "line 1", format!("cannot read the header: {e}")))?
        .clone();
    let col = |name: &str| headers.iter().position(|h| h == name);
    let required = [
        "x_m",
        "support",
        "support_std",
        "gamma",
        "gamma_std",
        "z",
        "p_fail",
        "detected",
    ];
    let mut idx = [0usize; 8];
    for (k, name) in required.iter().enumerate() {
        idx[k] = col(name).ok_or_else(|| {
            IdentifyError::bad(
                &file,
                "line 1",
                format!(
                    "no column '{name}' (a fastener map has x_m, segment, support, support_std, gamma, gamma_std, z, p_fail, detected)"
                ),
            )
        })?;
    }
    let seg = col("segment");
    let mut fasteners = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            IdentifyError::bad(&file, format!("line {line}"), e.to_string())
        })?;
        let line = rec.position().map_or(0, |p| p.line());
        let get = |k: usize| rec.get(idx[k]).unwrap_or("");
        let num = |k: usize| parse_f64(&file, line, required[k], get(k));
        let x_m = num(0)?;
        if !x_m.is_finite() {
            return Err(IdentifyError::bad(
                &file,
                format!("line {line}, column 'x_m'"),
                format!("'{}' is not a finite position", get(0)),
            ));
        }
        let segment = match seg.and_then(|s| rec.get(s)).map(str::trim) {
            None | Some("") => None,
            Some(v) => Some(v.parse::<usize>().map_err(|_| {
                IdentifyError::bad(
                    &file,
                    format!("line {line}, column 'segment'"),
                    format!("'{v}' is not a segment number"),
                )
            })?),
        };
        fasteners.push(MapFastener {
            x_m,
            segment,
            support: num(1)?,
            support_std: num(2)?,
            gamma: num(3)?,
            gamma_std: num(4)?,
            z: num(5)?,
            p_fail: num(6)?,
            detected: parse_bool(&file, line, "detected", get(7))?,
        });
    }
    fasteners.sort_by(|a, b| a.x_m.total_cmp(&b.x_m));
    if let Some(w) = fasteners.windows(2).find(|w| w[1].x_m - w[0].x_m <= 1e-9) {
        return Err(IdentifyError::bad(
            &file,
            "x_m",
            format!(
                "{} m is given twice: a map has one row per fastener",
                w[0].x_m
            ),
        ));
    }
    let spacing_m = spacing_of(&fasteners).ok_or_else(|| {
        IdentifyError::bad(
            &file,
            "x_m",
            format!(
                "{} fastener(s) at distinct positions: a map needs at least two to give its spacing",
                fasteners.len()
            ),
        )
    })?;
    Ok(FastenerMap {
        path: file,
        fasteners,
        spacing_m,
    })
}

/// The median step between consecutive distinct positions, m.
fn spacing_of(f: &[MapFastener]) -> Option<f64> {
    let mut steps: Vec<f64> = f
        .windows(2)
        .map(|w| w[1].x_m - w[0].x_m)
        .filter(|d| *d > 1e-9)
        .collect();
    if steps.is_empty() {
        return None;
    }
    Some(median(&mut steps))
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The settings of a comparison.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CompareSettings {
    /// False deteriorations per km of healthy, unchanged line (one-sided test).
    pub false_alarm_per_km: f64,
}

impl Default for CompareSettings {
    fn default() -> Self {
        Self {
            false_alarm_per_km: 0.01,
        }
    }
}

/// Where a fastener of a comparison is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Presence {
    Both,
    BaselineOnly,
    CurrentOnly,
}

impl Presence {
    pub fn as_str(self) -> &'static str {
        match self {
            Presence::Both => "both",
            Presence::BaselineOnly => "baseline_only",
            Presence::CurrentOnly => "current_only",
        }
    }
}

/// A fastener's change between the campaigns (a row of changes.csv).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Change {
    /// Position, m (the current map's; the baseline's where only it has the fastener).
    pub x_m: f64,
    pub presence: Presence,
    /// Supports (1 = nominal) and their standard deviations; NaN where a map lacks it.
    pub support_baseline: f64,
    pub support_baseline_std: f64,
    pub support_current: f64,
    pub support_current_std: f64,
    /// current - baseline, and its standard deviation (incl. the model-error term).
    pub change: f64,
    pub change_std: f64,
    /// (change - median change) / change_std: negative = support dropped.
    pub z: f64,
    /// One-sided p-value of a drop, Phi(z).
    pub p: f64,
    pub deteriorated: bool,
    pub detected_baseline: bool,
    pub detected_current: bool,
}

/// The comparison of two maps (comparison.json; the rows go to changes.csv).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    pub baseline: PathBuf,
    pub current: PathBuf,
    pub settings: CompareSettings,
    /// Fastener spacing, m, and fasteners per km of line.
    pub spacing_m: f64,
    pub fasteners_per_km: f64,
    /// False-alarm probability per fastener (Bonferroni) and the one-sided threshold on -z.
    pub alpha_per_fastener: f64,
    pub z_threshold: f64,
    /// Median change over the line (removed before the test), support units.
    pub median_change: f64,
    /// Robust spread of the changes (1.4826 MAD), the median stated std, and the
    /// model-error term added in quadrature, support units.
    pub robust_spread: f64,
    pub median_stated_std: f64,
    pub s_model: f64,
    pub matched: usize,
    pub baseline_only: usize,
    pub current_only: usize,
    pub deteriorated: usize,
    pub changes: Vec<Change>,
    pub warnings: Vec<String>,
}

/// Compares `current` with `baseline`, fastener by fastener (matched by x_m on the
/// baseline's fastener grid). Errors if the spacings differ or a position is off the grid.
pub fn compare(
    baseline: &FastenerMap,
    current: &FastenerMap,
    settings: &CompareSettings,
) -> Result<Comparison, IdentifyError> {
    let r = settings.false_alarm_per_km;
    if !(r > 0.0 && r < 1.0) {
        return Err(IdentifyError::bad(
            "(settings)",
            "false_alarm_per_km",
            format!("{r} is not a probability in (0, 1)"),
        ));
    }
    let ls = baseline.spacing_m;
    if (current.spacing_m - ls).abs() > 1e-6 * ls.max(1.0) {
        return Err(IdentifyError::bad(
            &current.path,
            "x_m",
            format!(
                "fastener spacing {} m differs from the baseline's {} m ({}): the maps are not of the same line",
                current.spacing_m,
                ls,
                baseline.path.display()
            ),
        ));
    }
    let x_ref = baseline.fasteners[0].x_m;
    let key = |m: &FastenerMap, x: f64| -> Result<i64, IdentifyError> {
        let k = ((x - x_ref) / ls).round();
        if (x - x_ref - k * ls).abs() > 0.25 * ls {
            return Err(IdentifyError::bad(
                &m.path,
                "x_m",
                format!("{x} m is not on the baseline's fastener grid ({x_ref} m + k x {ls} m)"),
            ));
        }
        Ok(k as i64)
    };
    let mut grid: BTreeMap<i64, (Option<&MapFastener>, Option<&MapFastener>)> = BTreeMap::new();
    for f in &baseline.fasteners {
        grid.entry(key(baseline, f.x_m)?).or_default().0 = Some(f);
    }
    for f in &current.fasteners {
        grid.entry(key(current, f.x_m)?).or_default().1 = Some(f);
    }

    // The spread of the changes over the line.
    let mut d = Vec::new();
    let mut var = Vec::new();
    for (b, c) in grid.values() {
        if let (Some(b), Some(c)) = (b, c) {
            let dc = c.support - b.support;
            let v = b.support_std.powi(2) + c.support_std.powi(2);
            if dc.is_finite() && v.is_finite() {
                d.push(dc);
                var.push(v);
            }
        }
    }
    let mut warnings = Vec::new();
    let median_change = if d.is_empty() {
        0.0
    } else {
        median(&mut d.clone())
    };
    let mut dev: Vec<f64> = d.iter().map(|x| (x - median_change).abs()).collect();
    let robust_spread = 1.4826 * median(&mut dev);
    let median_var = median(&mut var);
    let (robust_spread, median_var) = if d.is_empty() {
        (f64::NAN, f64::NAN)
    } else {
        (robust_spread, median_var)
    };
    let s_model = if d.len() < 20 {
        warnings.push(format!(
            "{} fastener(s) with a finite change: too few to estimate the model-error term (taken as 0)",
            d.len()
        ));
        0.0
    } else {
        (robust_spread.powi(2) - median_var).max(0.0).sqrt()
    };

    let fasteners_per_km = 1000.0 / ls;
    let alpha = r / fasteners_per_km;
    let normal = Normal::new(0.0, 1.0).expect("standard normal");
    let z_threshold = normal.inverse_cdf(1.0 - alpha);

    let mut changes = Vec::with_capacity(grid.len());
    let (mut matched, mut b_only, mut c_only, mut n_det) = (0, 0, 0, 0);
    for (b, c) in grid.values() {
        let nan = f64::NAN;
        let presence = match (b, c) {
            (Some(_), Some(_)) => {
                matched += 1;
                Presence::Both
            }
            (Some(_), None) => {
                b_only += 1;
                Presence::BaselineOnly
            }
            _ => {
                c_only += 1;
                Presence::CurrentOnly
            }
        };
        let (sb, sbs) = b.map_or((nan, nan), |f| (f.support, f.support_std));
        let (sc, scs) = c.map_or((nan, nan), |f| (f.support, f.support_std));
        let change = sc - sb;
        let change_std = (sbs.powi(2) + scs.powi(2) + s_model.powi(2)).sqrt();
        let z = if change.is_finite() && change_std > 0.0 {
            (change - median_change) / change_std
        } else {
            nan
        };
        let p = if z.is_finite() { normal.cdf(z) } else { nan };
        let deteriorated = z.is_finite() && z <= -z_threshold;
        n_det += usize::from(deteriorated);
        changes.push(Change {
            x_m: c.or(*b).map_or(nan, |f| f.x_m),
            presence,
            support_baseline: sb,
            support_baseline_std: sbs,
            support_current: sc,
            support_current_std: scs,
            change,
            change_std,
            z,
            p,
            deteriorated,
            detected_baseline: b.is_some_and(|f| f.detected),
            detected_current: c.is_some_and(|f| f.detected),
        });
    }
    if b_only + c_only > 0 {
        warnings.push(format!(
            "{b_only} fastener(s) in the baseline only, {c_only} in the current map only (no change for them)"
        ));
    }
    Ok(Comparison {
        baseline: baseline.path.clone(),
        current: current.path.clone(),
        settings: *settings,
        spacing_m: ls,
        fasteners_per_km,
        alpha_per_fastener: alpha,
        z_threshold,
        median_change,
        robust_spread,
        median_stated_std: median_var.sqrt(),
        s_model,
        matched,
        baseline_only: b_only,
        current_only: c_only,
        deteriorated: n_det,
        changes,
        warnings,
    })
}

/// A number for CSV: empty when not finite (pandas reads it as NaN).
pub fn csv_num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

impl Comparison {
    /// changes.csv: one row per fastener of either map.
    pub fn changes_csv(&self) -> String {
        let mut out = String::from(
            "x_m,presence,support_baseline,support_baseline_std,support_current,support_current_std,change,change_std,z,p,deteriorated,detected_baseline,detected_current\n",
        );
        for c in &self.changes {
            out += &format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                c.x_m,
                c.presence.as_str(),
                csv_num(c.support_baseline),
                csv_num(c.support_baseline_std),
                csv_num(c.support_current),
                csv_num(c.support_current_std),
                csv_num(c.change),
                csv_num(c.change_std),
                csv_num(c.z),
                csv_num(c.p),
                c.deteriorated,
                c.detected_baseline,
                c.detected_current
            );
        }
        out
    }

    /// The change at `x_m` (within a quarter spacing).
    pub fn at(&self, x_m: f64) -> Option<&Change> {
        let i = self
            .changes
            .partition_point(|c| c.x_m < x_m - 0.25 * self.spacing_m);
        self.changes
            .get(i)
            .filter(|c| (c.x_m - x_m).abs() <= 0.25 * self.spacing_m)
    }
}

/// Where the line's chainage is: `chainage = offset + (x_m - origin)`, m.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Chainage {
    /// Model position of the chainage's reference point, m.
    pub line_origin_m: f64,
    /// The chainage at that point, m.
    pub chainage_offset_m: f64,
}

impl Chainage {
    /// The chainage of model position `x_m`, m.
    pub fn of(&self, x_m: f64) -> f64 {
        self.chainage_offset_m + (x_m - self.line_origin_m)
    }
}

/// A chainage in m written as km + m to 0.1 m: 12345.62 -> "12+345.6", -12.3 -> "-0+012.3".
pub fn format_chainage(m: f64) -> String {
    if !m.is_finite() {
        return String::new();
    }
    let sign = if m < 0.0 { "-" } else { "" };
    let tenths = (m.abs() * 10.0).round() as i64;
    let km = tenths / 10_000;
    let rem = tenths % 10_000;
    format!("{sign}{km}+{:03}.{}", rem / 10, rem % 10)
}

/// One row of the work list (worklist.csv).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorkItem {
    /// 1 = most urgent.
    pub rank: usize,
    /// "failed" (detected in the current map), "failed, deteriorated", "deteriorated".
    pub reason: String,
    /// Chainage, m, and written as km+m.
    pub chainage_m: f64,
    pub chainage: String,
    pub x_m: f64,
    /// Fastener number counted from the line origin: round((x_m - origin) / spacing).
    pub fastener: i64,
    pub support: f64,
    pub support_std: f64,
    pub gamma: f64,
    pub gamma_std: f64,
    pub p_fail: f64,
    pub detected: bool,
    pub deteriorated: bool,
    /// Change since the baseline and its z (NaN without a baseline).
    pub change: f64,
    pub change_std: f64,
    pub change_z: f64,
    /// The campaign in which the fastener first appeared on a work list.
    pub first_seen: String,
}

/// The work list's inputs beyond the maps.
#[derive(Debug, Clone, Default)]
pub struct WorklistSettings {
    pub chainage: Chainage,
    /// This campaign's label (e.g. 2026-12).
    pub campaign: String,
    /// The previous campaign's work list (its x_m and first_seen), if given.
    pub previous: Vec<(f64, String)>,
}

/// Reads a previous worklist.csv: its (x_m, first_seen) pairs.
pub fn read_previous_worklist(path: &Path) -> Result<Vec<(f64, String)>, IdentifyError> {
    let text = std::fs::read_to_string(path).map_err(|source| IdentifyError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr
        .headers()
        .map_err(|e| IdentifyError::bad(path, "line 1", format!("cannot read the header: {e}")))?
        .clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            IdentifyError::bad(
                path,
                "line 1",
                format!("no column '{name}' (a worklist.csv of `railtwin compare-maps` or `railtwin report` has x_m and first_seen)"),
            )
        })
    };
    let (ix, ifs) = (col("x_m")?, col("first_seen")?);
    let mut out = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            IdentifyError::bad(path, format!("line {line}"), e.to_string())
        })?;
        let line = rec.position().map_or(0, |p| p.line());
        let x = parse_f64(path, line, "x_m", rec.get(ix).unwrap_or(""))?;
        if !x.is_finite() {
            return Err(IdentifyError::bad(
                path,
                format!("line {line}, column 'x_m'"),
                "a work item needs a position",
            ));
        }
        out.push((x, rec.get(ifs).unwrap_or("").to_string()));
    }
    Ok(out)
}

/// The work list of `current`: every fastener detected in it or deteriorated since the
/// baseline (`comparison`), by urgency (see the module's documentation).
pub fn worklist(
    current: &FastenerMap,
    comparison: Option<&Comparison>,
    settings: &WorklistSettings,
) -> Vec<WorkItem> {
    let ls = current.spacing_m;
    let nan = f64::NAN;
    let mut items: Vec<WorkItem> = Vec::new();
    for f in &current.fasteners {
        let ch = comparison.and_then(|c| c.at(f.x_m));
        let deteriorated = ch.is_some_and(|c| c.deteriorated);
        if !(f.detected || deteriorated) {
            continue;
        }
        let reason = match (f.detected, deteriorated) {
            (true, true) => "failed, deteriorated",
            (true, false) => "failed",
            _ => "deteriorated",
        };
        let first_seen = settings
            .previous
            .iter()
            .find(|(x, _)| (x - f.x_m).abs() <= 0.25 * ls)
            .map_or(settings.campaign.clone(), |(_, s)| s.clone());
        let chainage_m = settings.chainage.of(f.x_m);
        items.push(WorkItem {
            rank: 0,
            reason: reason.into(),
            chainage_m,
            chainage: format_chainage(chainage_m),
            x_m: f.x_m,
            fastener: ((f.x_m - settings.chainage.line_origin_m) / ls).round() as i64,
            support: f.support,
            support_std: f.support_std,
            gamma: f.gamma,
            gamma_std: f.gamma_std,
            p_fail: f.p_fail,
            detected: f.detected,
            deteriorated,
            change: ch.map_or(nan, |c| c.change),
            change_std: ch.map_or(nan, |c| c.change_std),
            change_z: ch.map_or(nan, |c| c.z),
            first_seen,
        });
    }
    // Urgency: detected first (P(failed), then gamma, descending), then deteriorated by z
    // (most negative first); ties by position.
    let key = |v: f64| if v.is_nan() { f64::NEG_INFINITY } else { v };
    items.sort_by(|a, b| {
        b.detected
            .cmp(&a.detected)
            .then_with(|| {
                if a.detected {
                    key(b.p_fail)
                        .total_cmp(&key(a.p_fail))
                        .then_with(|| key(b.gamma).total_cmp(&key(a.gamma)))
                } else {
                    (-key(-a.change_z)).total_cmp(&(-key(-b.change_z)))
                }
            })
            .then_with(|| a.x_m.total_cmp(&b.x_m))
    });
    for (k, it) in items.iter_mut().enumerate() {
        it.rank = k + 1;
    }
    items
}

/// worklist.csv.
pub fn worklist_csv(items: &[WorkItem]) -> String {
    let mut out = String::from(
        "rank,reason,chainage,chainage_m,x_m,fastener,support,support_std,gamma,gamma_std,p_fail,detected,deteriorated,change,change_std,change_z,first_seen\n",
    );
    for w in items {
        out += &format!(
            "{},\"{}\",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            w.rank,
            w.reason,
            w.chainage,
            csv_num(w.chainage_m),
            w.x_m,
            w.fastener,
            csv_num(w.support),
            csv_num(w.support_std),
            csv_num(w.gamma),
            csv_num(w.gamma_std),
            csv_num(w.p_fail),
            w.detected,
            w.deteriorated,
            csv_num(w.change),
            csv_num(w.change_std),
            csv_num(w.change_z),
            w.first_seen.replace([',', '"', '\n'], " ")
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chainage_is_km_plus_m() {
        assert_eq!(format_chainage(12345.62), "12+345.6");
        assert_eq!(format_chainage(999.96), "1+000.0");
        assert_eq!(format_chainage(5.0), "0+005.0");
        assert_eq!(format_chainage(-12.3), "-0+012.3");
    }
}
