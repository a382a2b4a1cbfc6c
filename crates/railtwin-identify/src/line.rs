//! Line scale: the fastener map of a long on-board record, at a cost linear in its length.
//!
//! A pass over a whole line is split into segments. Segment `j` reports the fasteners of its
//! **core** (consecutive cores tile the search range) and fits those of its core widened by
//! `overlap_m` on each side (plus the field method's guards beyond). Its model is a short
//! rail around the stretch the vehicle travels while its fasteners influence the data: the
//! vehicle starts `lead_in_m` before the segment's first fitted fastener (its static start
//! is not the moving vehicle's state: the data of the lead-in are not fitted, the start
//! transient of the overdamped car body has decayed by then) and stops once the rear
//! wheelset has passed the last one. The rail reaches 25 m behind the rear wheelset at the
//! start and 20 m ahead of the front one at the end, as the paper's rail does. Its runs solve
//! a moving window of that rail, its sensitivities carry the rows within
//! [`SEGMENT_ROW_MARGIN_M`] of the vehicle and the fasteners within the field method's reach
//! of it. The cost of a segment does not depend on the line's length, so the line costs
//! segments x segment, and the segments are independent (any order, any machine).
//!
//! **Shared nuisances.** The nuisances of a pass (speed, car body mass, sensor gains and
//! offsets, the nominal fastener stiffness and damping) are the same along the line. They
//! are estimated once, by the field method on `pilot_segments` segments spread along the
//! line, combined (inverse-variance weighted means), and applied to every segment, which
//! then fits its fasteners and its own clock offset. The pilots' segments are fitted again
//! with the combined nuisances, like every other: a pilot's supports, fitted with its own
//! nuisances, move with them as a block (a pilot's car body 10 % heavier than the pass's
//! moved its supports by about 0.05), and the map's supports must all rest on the same
//! nuisances (passes compared fastener by fastener, campaign against campaign, would
//! otherwise see a pilot's segment change). The record's time axis maps to
//! positions through the pass's speed, first taken from the whole record (the
//! sleeper-passing frequency) and then from the pilots; a speed error of 1e-4 moves a
//! segment 1 km down the line by 0.1 m, and the segment's clock (a shift along the rail on
//! board: the sleeper ripple and the profile fix it) absorbs what is left.
//!
//! **The test over the line.** Each segment tests its fasteners at the false-alarm rate
//! `rate x n_segment / n_line` (Bonferroni over the line's fasteners), so that a healthy line
//! gives a false detection with probability at most the stated rate (`[search]
//! false_alarm_rate`, **per line**: the default). The threshold then grows with the line's
//! length: 4.37 on 1 km, 4.52 on 2 km at 0.01 with 0.625 m spacing, and a failure found on
//! 1 km may be missed on a longer line. With [`LineSettings::false_alarm_rate_per_km`] `R`
//! the Bonferroni is over the fasteners of one km (`1000 m / spacing`) at `R`: the
//! threshold does not depend on the line's length and a healthy line gives on average at
//! most `R x length (km)` false detections.
//!
//! Which to use: per line when the map is read as one decision ("is anything wrong on this
//! map?": a short line, an acceptance check after works, where any false alarm sends a
//! crew out); per km for the maps of long lines and networks, where a fixed sensitivity
//! along every km and maps comparable between lines of different lengths matter more than
//! a bound on the whole map, and the crews' workload is planned as `R x km` false alarms.

use std::time::Instant;

use railtwin_model::rail::RailBeam;
use railtwin_model::Scenario;
use serde::{Deserialize, Serialize};

use crate::error::IdentifyError;
use crate::experiment::{Candidate, Experiment, ExperimentSet, Place};
use crate::field::identify_field;
use crate::nuisance::{self, NuisanceSwitches};
use crate::options::Options;
use crate::result::{BoundHit, Detection, FastenerEstimate, NuisanceEstimate};

/// How a line is split.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LineSettings {
    /// Length of a segment's core (the fasteners it reports), m.
    pub segment_m: f64,
    /// Fasteners fitted beyond each end of the core (shared with the neighbour), m.
    pub overlap_m: f64,
    /// Vehicle travel before a segment's first fitted fastener whose data are not fitted, m.
    pub lead_in_m: f64,
    /// Segments on which the pass's nuisances are estimated (0: none, the stated values).
    pub pilot_segments: usize,
    /// False-alarm rate per km of line (expected false detections per km of a healthy
    /// line, 0 < R < 1): the test's threshold is the Bonferroni threshold over the fasteners
    /// of one km, independent of the line's length. None: the file's `false_alarm_rate` is
    /// the probability of any false detection on the whole line (its threshold grows with
    /// the line's length).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub false_alarm_rate_per_km: Option<f64>,
    /// Where the pilots are: spread along the line (the default), or the first segments
    /// (a record that grows while the train runs: `railtwin identify-line --follow`).
    pub pilot_placement: PilotPlacement,
}

/// Where a line's pilot segments are.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PilotPlacement {
    /// Spread evenly along the line ([`pilot_indices`]), the record's speed from its middle
    /// [`SPEED_RECORD_S`]: the pass's nuisances where the whole line's data are.
    #[default]
    Spread,
    /// The first `pilot_segments` segments, the record's speed from the
    /// [`SPEED_RECORD_S`] around their middle: everything a segment needs is in the record
    /// once the train has passed it, so that a growing record is mapped as it arrives, and
    /// the map of the finished record is the batch map with this placement.
    First,
}

impl Default for LineSettings {
    fn default() -> Self {
        Self {
            segment_m: 50.0,
            overlap_m: 2.5,
            lead_in_m: 15.0,
            pilot_segments: 2,
            false_alarm_rate_per_km: None,
            pilot_placement: PilotPlacement::Spread,
        }
    }
}

impl LineSettings {
    /// Checks the settings; errors name the setting, its value and the allowed range.
    pub fn validate(&self) -> Result<(), IdentifyError> {
        let bad = |key: &str, v: f64, allowed: &str| {
            Err(IdentifyError::bad(
                "line settings",
                key,
                format!("{v} is not allowed: {allowed}"),
            ))
        };
        if !(self.segment_m.is_finite() && self.segment_m >= 5.0) {
            return bad("segment_m", self.segment_m, "segment_m >= 5 m");
        }
        if !(self.overlap_m.is_finite() && self.overlap_m >= 0.0) {
            return bad("overlap_m", self.overlap_m, "overlap_m >= 0 m");
        }
        if !(self.lead_in_m.is_finite() && self.lead_in_m >= 0.0) {
            return bad("lead_in_m", self.lead_in_m, "lead_in_m >= 0 m");
        }
        if let Some(r) = self.false_alarm_rate_per_km {
            if !(r.is_finite() && r > 0.0 && r < 1.0) {
                return bad(
                    "false_alarm_rate_per_km",
                    r,
                    "0 < false_alarm_rate_per_km < 1 (per km)",
                );
            }
        }
        Ok(())
    }
}

/// Fasteners per km of line at the spacing `spacing_m` (m).
pub fn fasteners_per_km(spacing_m: f64) -> f64 {
    1000.0 / spacing_m
}

/// The false-alarm rate of one fastener's test (the Bonferroni share): `rate / n_line`
/// for the per-line rate `line_rate` over the line's `n_line` fasteners, or `R / (1000 m
/// / spacing)` with `settings.false_alarm_rate_per_km` = R.
pub fn fastener_false_alarm_rate(
    settings: &LineSettings,
    line_rate: f64,
    n_line: usize,
    spacing_m: f64,
) -> f64 {
    match settings.false_alarm_rate_per_km {
        Some(r) => r / fasteners_per_km(spacing_m),
        None => line_rate / n_line.max(1) as f64,
    }
}

/// The one-sided normal threshold of a fastener's z at its test's false-alarm rate `a`.
pub fn z_threshold_at(a: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, Normal};
    Normal::new(0.0, 1.0)
        .expect("unit normal")
        .inverse_cdf(1.0 - a)
}

/// How a line was tested (summary.json): the rate, what it is per, and the threshold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineTest {
    /// "line": `rate` is the probability of any false detection on the map; "km": `rate`
    /// is the expected false detections per km of healthy line.
    pub per: String,
    pub rate: f64,
    /// Expected false detections on this (healthy) line at most: `rate` per line, `rate x
    /// length (km)` per km.
    pub expected_false_alarms: f64,
    /// Each fastener's test rate (the Bonferroni share) and its z threshold.
    pub fastener_rate: f64,
    pub z_threshold: f64,
}

/// The test of `set`'s line with `settings`.
pub fn line_test(set: &ExperimentSet, settings: &LineSettings) -> LineTest {
    let ls = set.experiments[0].scenario.track.fastener_spacing_m;
    let n = set.candidates.len();
    let a = fastener_false_alarm_rate(settings, set.search.field.false_alarm_rate, n, ls);
    let (per, rate, expected) = match settings.false_alarm_rate_per_km {
        Some(r) => ("km", r, r * n as f64 * ls * 1e-3),
        None => (
            "line",
            set.search.field.false_alarm_rate,
            set.search.field.false_alarm_rate,
        ),
    };
    LineTest {
        per: per.into(),
        rate,
        expected_false_alarms: expected,
        fastener_rate: a,
        z_threshold: z_threshold_at(a),
    }
}

/// The pass's nuisances as applied to every segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SharedNuisances {
    /// The pass's speed, km/h.
    pub speed_kmh: f64,
    /// Factor on the stated car body mass and pitch inertia.
    pub carbody_mass_factor: f64,
    /// Factors on the stated fastener stiffness and damping.
    pub stiffness_factor: f64,
    pub damping_factor: f64,
    /// Factor on the rail's stated bending stiffness (its Young's modulus).
    #[serde(default = "one")]
    pub bending_factor: f64,
    /// Factors on the stated wheelset mass and Hertz constant.
    #[serde(default = "one")]
    pub wheelset_mass_factor: f64,
    #[serde(default = "one")]
    pub hertz_factor: f64,
    /// Shift of the given rail profile along the rail, m (the model rolls over
    /// `given(x + shift)`).
    #[serde(default)]
    pub profile_shift_m: f64,
    /// Per sensor (the experiment's order): gain and offset (quantity's unit).
    pub gains: Vec<f64>,
    pub offsets: Vec<f64>,
    /// The combined estimates with their standard deviations (empty: the stated values).
    pub estimates: Vec<NuisanceEstimate>,
    /// The pilots' clock offsets at the speed above, `[recorder time s, offset s]` at the
    /// middle of each pilot, in time order: a segment starts from the offset interpolated
    /// (extrapolated) linearly to its own middle, so that what a speed error leaves of the
    /// positions along the line is taken out before its fit (empty: 0 s).
    #[serde(default)]
    pub clock_points: Vec<[f64; 2]>,
}

impl SharedNuisances {
    /// The clock offset at recorder time `t_s` from [`Self::clock_points`], s.
    pub fn clock_at(&self, t_s: f64) -> f64 {
        match self.clock_points[..] {
            [] => 0.0,
            [[_, c]] => c,
            _ => {
                let k = self
                    .clock_points
                    .partition_point(|p| p[0] <= t_s)
                    .clamp(1, self.clock_points.len() - 1);
                let ([t0, c0], [t1, c1]) = (self.clock_points[k - 1], self.clock_points[k]);
                if t1 > t0 {
                    c0 + (c1 - c0) * (t_s - t0) / (t1 - t0)
                } else {
                    0.5 * (c0 + c1)
                }
            }
        }
    }
}

/// One segment of the line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SegmentPlan {
    pub index: usize,
    /// The fasteners this segment reports: `core_from_m <= x < core_to_m` (the last
    /// segment includes its end), m.
    pub core_from_m: f64,
    pub core_to_m: f64,
    /// The fasteners it fits, m.
    pub search_from_m: f64,
    pub search_to_m: f64,
    /// Fasteners in the core.
    pub core_fasteners: usize,
    /// The last segment (its core includes its end).
    pub last: bool,
}

/// What a segment gives (or why it failed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SegmentOutcome {
    pub plan: SegmentPlan,
    /// The estimates of the core's fasteners (index into the line's rail).
    pub fasteners: Vec<FastenerEstimate>,
    pub detections: Vec<Detection>,
    /// Estimated spread of healthy support in this segment.
    pub healthy_scatter: f64,
    pub z_threshold: f64,
    /// The segment's nuisance estimates (pilots only).
    pub nuisances: Vec<NuisanceEstimate>,
    pub warnings: Vec<String>,
    /// The fit's adequacy ([`crate::result::Adequacy`]): whether the model explains the
    /// segment's data, and whether its detections hold (`None`: not fitted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model_explains_data: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detections_reliable: Option<bool>,
    /// The adequacy's reasons (a subset of `warnings`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub adequacy_reasons: Vec<String>,
    /// The nuisances the fit left at a bound (a pilot's: the pass's nuisances that the
    /// data do not determine).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub nuisances_at_bounds: Vec<BoundHit>,
    pub forward_runs: u64,
    pub sensitivity_columns: u64,
    /// Levenberg-Marquardt iterations over all rounds of the segment's fit.
    #[serde(default)]
    pub lm_iterations: u64,
    /// Rounds of fit, population, test and mesh correction.
    #[serde(default)]
    pub rounds: u32,
    pub wall_s: f64,
    /// The error of a failed segment (its fasteners are missing from the map).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

impl SegmentOutcome {
    /// One line on the finished segment: `pilot 3 (..): 1 detection(s), ..., 21.3 s`, or
    /// its error.
    pub fn summary_line(&self, pilot: bool) -> String {
        let what = if pilot { "pilot" } else { "segment" };
        match &self.error {
            Some(e) => format!("{what} {} FAILED: {e}", self.plan.index),
            None => format!(
                "{what} {} ({:.1} .. {:.1} m): {} detection(s), {} runs, {} columns, {:.1} s",
                self.plan.index,
                self.plan.core_from_m,
                self.plan.core_to_m,
                self.detections.len(),
                self.forward_runs,
                self.sensitivity_columns,
                self.wall_s
            ),
        }
    }

    /// The outcome of `plan` before its fit: nothing fitted, no error.
    pub fn empty(plan: &SegmentPlan) -> Self {
        Self {
            plan: plan.clone(),
            fasteners: Vec::new(),
            detections: Vec::new(),
            healthy_scatter: f64::NAN,
            z_threshold: f64::NAN,
            nuisances: Vec::new(),
            warnings: Vec::new(),
            model_explains_data: None,
            detections_reliable: None,
            adequacy_reasons: Vec::new(),
            nuisances_at_bounds: Vec::new(),
            forward_runs: 0,
            sensitivity_columns: 0,
            lm_iterations: 0,
            rounds: 0,
            wall_s: 0.0,
            error: None,
        }
    }
}

/// A fastener of the line's map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineFastener {
    /// Position, m.
    pub x_m: f64,
    /// Support (stiffness relative to the fitted nominal) and its standard deviation.
    pub support: f64,
    pub support_std: f64,
    pub gamma: f64,
    pub gamma_std: f64,
    /// Test statistic against the segment's healthy population, and its threshold.
    pub z: f64,
    pub p_fail: f64,
    pub detected: bool,
    pub segment: usize,
}

/// The line's result (summary.json; the fasteners go to fasteners.csv).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineResult {
    pub fasteners: Vec<LineFastener>,
    pub detections: Vec<Detection>,
    /// Length of the search range, m, and the detections per 100 m of it.
    pub length_m: f64,
    pub detections_per_100m: f64,
    /// The pass's nuisances (shared by the segments) with their standard deviations.
    pub nuisances: Vec<NuisanceEstimate>,
    pub pilot_segments: Vec<usize>,
    /// Every segment's fit with the pass's nuisances (one per segment; a pilot's segment
    /// fitted again with the combined nuisances, like the others).
    pub segments: Vec<SegmentOutcome>,
    /// The pilots' fits (each with its own estimates of the pass's nuisances), which gave
    /// `nuisances`; their supports are not in the map (they move with the pilot's own
    /// nuisances: a pilot's car body 10 % heavier moves its supports by about 0.05).
    #[serde(default)]
    pub pilot_fits: Vec<SegmentOutcome>,
    pub false_alarm_rate: f64,
    /// The rate the line was tested at, what it is per, and the threshold (None: not
    /// stated by the caller of [`stitch`], see [`LineResult::with_test`]).
    #[serde(default)]
    pub test: Option<LineTest>,
    pub forward_runs: u64,
    pub sensitivity_columns: u64,
    /// Wall-clock time of the whole line, s.
    pub wall_s: f64,
    pub warnings: Vec<String>,
}

/// Distance from the front to the rear wheelset, m.
fn vehicle_length_m(sc: &Scenario) -> f64 {
    -sc.vehicle.wheelset_offsets_m()[3]
}

/// Checks that `set` is a line: one pass, on-board sensors only.
fn check_line(set: &ExperimentSet) -> Result<&Experiment, IdentifyError> {
    if set.experiments.len() != 1 {
        return Err(IdentifyError::bad(
            &set.path,
            "experiments",
            format!(
                "a line is identified from one pass: the file has {} (identify each pass as its own line)",
                set.experiments.len()
            ),
        ));
    }
    let e = &set.experiments[0];
    if let Some(s) = e
        .sensors
        .iter()
        .find(|s| matches!(s.place, Place::Rail { .. }))
    {
        return Err(IdentifyError::bad(
            &set.path,
            format!("sensor {}", s.column),
            "a line is identified from on-board signals (wheelset = N); a wayside sensor (x_m) belongs to a stretch: use `railtwin identify`",
        ));
    }
    Ok(e)
}

/// The segments of `set`'s search range.
pub fn plan(
    set: &ExperimentSet,
    settings: &LineSettings,
) -> Result<Vec<SegmentPlan>, IdentifyError> {
    settings.validate()?;
    check_line(set)?;
    let cands = &set.candidates;
    let (first, last) = match (cands.first(), cands.last()) {
        (Some(a), Some(b)) => (a.x_m, b.x_m),
        _ => {
            return Err(IdentifyError::bad(
                &set.path,
                "search",
                "no fastener to identify",
            ))
        }
    };
    let ls = set.experiments[0].scenario.track.fastener_spacing_m;
    let len = last - first + ls;
    let n = ((len / settings.segment_m).round() as usize).max(1);
    let core = len / n as f64;
    let tol = 1e-6 * ls;
    Ok((0..n)
        .map(|j| {
            let from = first - 0.5 * ls + j as f64 * core;
            let to = if j + 1 == n {
                last + 0.5 * ls
            } else {
                from + core
            };
            let in_core = |c: &&Candidate| c.x_m >= from - tol && c.x_m < to - tol;
            SegmentPlan {
                index: j,
                core_from_m: from,
                core_to_m: to,
                search_from_m: (from - settings.overlap_m).max(first - tol),
                search_to_m: (to + settings.overlap_m).min(last + tol),
                core_fasteners: cands
                    .iter()
                    .filter(|c| in_core(c) || (j + 1 == n && (c.x_m - to).abs() <= tol))
                    .count(),
                last: j + 1 == n,
            }
        })
        .collect())
}

/// 1.0, the default of a factor missing from an older file.
fn one() -> f64 {
    1.0
}

/// The pass's stated nuisances (nothing estimated).
pub fn stated(set: &ExperimentSet) -> SharedNuisances {
    let e = &set.experiments[0];
    SharedNuisances {
        speed_kmh: e.scenario.run.speed_kmh,
        carbody_mass_factor: 1.0,
        stiffness_factor: 1.0,
        damping_factor: 1.0,
        bending_factor: 1.0,
        wheelset_mass_factor: 1.0,
        hertz_factor: 1.0,
        profile_shift_m: 0.0,
        gains: vec![1.0; e.sensors.len()],
        offsets: vec![0.0; e.sensors.len()],
        estimates: Vec::new(),
        clock_points: Vec::new(),
    }
}

/// Recorder time at which the vehicle is centred on the middle of `plan`'s core at the
/// speed `speed_kmh`, s.
fn core_time_s(set: &ExperimentSet, plan: &SegmentPlan, speed_kmh: f64) -> f64 {
    let sc = &set.experiments[0].scenario;
    let x_front = 0.5 * (plan.core_from_m + plan.core_to_m) + 0.5 * vehicle_length_m(sc);
    (x_front - sc.run.x_front_start_m) / (speed_kmh / 3.6)
}

/// The pass's speed from the whole record (the start of the pilots' fits), km/h: the
/// sleeper-passing frequency over all of it (the speed is constant), whose line narrows as
/// the record grows (on the benchmark's lines 79.9999, 80.0001 and 80.0000 km/h for the
/// true 80 on 1, 2 and 4 km; from the middle [`SPEED_RECORD_S`], refined by the
/// front-to-rear wheelset delay, +0.009 %, +0.12 % and +0.13 % off).
pub fn record_speed_kmh(set: &ExperimentSet) -> f64 {
    let e = &set.experiments[0];
    crate::field::on_board_speed_m_s(e).map_or(e.scenario.run.speed_kmh, |v| v * 3.6)
}

/// The recorder time around which the pass's speed is taken from the record with the
/// pilots of `settings` among `plans`, s: the record's middle ([`PilotPlacement::Spread`])
/// or, with the first segments as pilots, the time the vehicle is at the middle of their
/// cores at the stated speed (not later than [`SPEED_RECORD_S`] / 2 after the record's
/// start), so that it depends on the plan alone.
pub fn speed_window_middle_s(
    set: &ExperimentSet,
    settings: &LineSettings,
    plans: &[SegmentPlan],
) -> Option<f64> {
    let n = settings.pilot_segments.min(plans.len());
    match settings.pilot_placement {
        PilotPlacement::Spread => None,
        PilotPlacement::First if n == 0 => None,
        PilotPlacement::First => {
            let sc = &set.experiments[0].scenario;
            let mid = SegmentPlan {
                core_from_m: plans[0].core_from_m,
                core_to_m: plans[n - 1].core_to_m,
                ..plans[0].clone()
            };
            Some(core_time_s(set, &mid, sc.run.speed_kmh).max(0.5 * SPEED_RECORD_S))
        }
    }
}

/// The pass's speed from the [`SPEED_RECORD_S`] of the record around recorder time
/// `mid_s`, km/h (the stated speed if the record has no speed there).
pub fn record_speed_kmh_around(set: &ExperimentSet, mid_s: f64) -> f64 {
    let e = &set.experiments[0];
    let (lo, hi) = (mid_s - 0.5 * SPEED_RECORD_S, mid_s + 0.5 * SPEED_RECORD_S);
    let keep: Vec<usize> = (0..e.times_s.len())
        .filter(|&i| e.times_s[i] >= lo && e.times_s[i] <= hi)
        .collect();
    let part = Experiment {
        times_s: keep.iter().map(|&i| e.times_s[i]).collect(),
        values: e
            .values
            .iter()
            .map(|v| keep.iter().map(|&i| v[i]).collect())
            .collect(),
        lines: Vec::new(),
        ..e.clone()
    };
    crate::field::on_board_speed_m_s(&part).map_or(e.scenario.run.speed_kmh, |v| v * 3.6)
}

/// Rail carried by a segment's sensitivities beyond the outer wheelsets, m (see
/// [`crate::FieldSettings::sensitivity_row_margin_m`]).
pub const SEGMENT_ROW_MARGIN_M: f64 = 20.0;

/// Length of record from which the pass's speed is first estimated, s.
pub const SPEED_RECORD_S: f64 = 6.0;

/// Relative error of the speed from the record ([`record_speed_kmh`]) that a pilot's start
/// allows for (measured on the benchmark's lines: within 0.0002 % on 1, 2 and 4 km; it was
/// +0.12 % on 2 km from 6 s of record refined by the wheelset delay).
pub const RECORD_SPEED_UNCERTAINTY: f64 = 2e-3;

/// How far a pilot searches the record's clock offset (with the clock estimated and a rail
/// profile given), s, beside what the speed's uncertainty adds: a recorder started by a
/// trigger or a balise is not at the stated position to the sleeper (0.1 s is 2.2 m at
/// 80 km/h). Searched only as far as the speed's uncertainty, a pilot 300 m down the
/// nuisance line case (clock 0.05 s) took the sleeper two spacings off (-0.005 s) and the
/// segments near it absorbed the error in their supports.
pub const RECORD_CLOCK_UNCERTAINTY_S: f64 = 0.1;

/// Snaps `x` onto the rail's node grid, downwards or upwards.
fn snap(sc: &Scenario, x: f64, up: bool) -> f64 {
    let le = sc.element_length_m();
    let x0 = sc.track.first_fastener_x_m;
    let k = (x - x0) / le;
    x0 + le * if up { k.ceil() } else { k.floor() }
}

/// The experiment set of segment `plan` with the nuisances `shared` applied; `pilot`
/// keeps the file's nuisance switches (the speed starts from `shared`'s), otherwise every
/// nuisance is fixed at `shared` and the fasteners alone are fitted.
pub fn segment_set(
    set: &ExperimentSet,
    plan: &SegmentPlan,
    shared: &SharedNuisances,
    settings: &LineSettings,
    pilot: bool,
) -> Result<ExperimentSet, IdentifyError> {
    let e = check_line(set)?;
    let full = &e.scenario;
    let v = shared.speed_kmh / 3.6;
    let ls = full.track.fastener_spacing_m;
    let guard = crate::field::guard_length_m(full);
    let lv = vehicle_length_m(full);
    let reach = guard + ls;
    // front wheelset positions whose data are fitted
    let fit_from = plan.search_from_m - guard - reach;
    let fit_to = plan.search_to_m + guard + reach + lv;
    let x0 = full.run.x_front_start_m;
    let x_end_full = x0 + full.run.distance_m;
    let start = snap(full, (fit_from - settings.lead_in_m).max(x0), false).max(x0);
    let end = fit_to.min(x_end_full);
    if end <= start {
        return Err(IdentifyError::bad(
            &set.path,
            format!("segment {}", plan.index),
            format!(
                "the record does not cover the segment's fasteners {:.3} .. {:.3} m",
                plan.search_from_m, plan.search_to_m
            ),
        ));
    }
    let mut sc = full.clone();
    sc.run.speed_kmh = shared.speed_kmh;
    sc.run.x_front_start_m = start;
    sc.run.distance_m = end - start;
    // the runs solve a window of rail around the vehicle, the sensitivities a narrower one
    sc.run.moving_window = true;
    sc.run.window_margin_m = sc.run.window_margin_m.max(SEGMENT_ROW_MARGIN_M);
    sc.track.x_start_m = snap(full, start - lv - 25.0, false).max(full.track.x_start_m);
    sc.track.x_end_m = snap(full, end + 20.0, true).min(full.track.x_end_m);
    let (r0, r1) = (sc.track.x_start_m, sc.track.x_end_m);
    sc.track
        .fastener_stiffness
        .retain(|f| f.x_m > r0 && f.x_m < r1);
    sc.track.failed_fasteners.clear();
    sc.output.rail_sensors_x_m.clear();
    if let Some(irr) = sc.irregularity.as_mut() {
        if !clip_profile(irr, r0, r1) {
            sc.irregularity = None;
        }
    }
    if !pilot {
        // the speed is the shared one already
        sc = nuisance::apply(
            &sc,
            &nuisance::PassPhysics {
                speed_factor: 1.0,
                mass_factor: shared.carbody_mass_factor,
                stiffness_factor: shared.stiffness_factor,
                damping_factor: shared.damping_factor,
                bending_factor: shared.bending_factor,
                wheelset_mass_factor: shared.wheelset_mass_factor,
                hertz_factor: shared.hertz_factor,
                profile_shift_m: shared.profile_shift_m,
            },
        );
    }
    sc.validate().map_err(|source| IdentifyError::BadScenario {
        path: set.path.clone(),
        context: format!(
            "segment {} ({:.3} .. {:.3} m)",
            plan.index, plan.core_from_m, plan.core_to_m
        ),
        source,
    })?;
    // the record's samples while the front wheelset is in fit_from .. end, on the clock
    // the pilots predict here (the segment fits what is left of it)
    let tau = shared.clock_at(core_time_s(set, plan, shared.speed_kmh));
    let t_start = (start - x0) / v;
    let (t_a, t_b) = ((fit_from.max(start) - x0) / v, (end - x0) / v);
    let keep: Vec<usize> = (0..e.times_s.len())
        .filter(|&i| e.times_s[i] + tau >= t_a && e.times_s[i] + tau <= t_b)
        .collect();
    let values = e
        .values
        .iter()
        .enumerate()
        .map(|(s, col)| {
            keep.iter()
                .map(|&i| {
                    if pilot {
                        col[i]
                    } else {
                        (col[i] - shared.offsets[s]) / shared.gains[s]
                    }
                })
                .collect()
        })
        .collect();
    let rail = RailBeam::new(&sc);
    let tol = 1e-6 * ls;
    let candidates: Vec<Candidate> = rail
        .fasteners
        .iter()
        .enumerate()
        .filter(|(_, f)| {
            f.x_m >= plan.search_from_m - tol
                && f.x_m <= plan.search_to_m + tol
                && rail.u_dof(f.node).is_some()
        })
        .map(|(index, f)| Candidate { index, x_m: f.x_m })
        .collect();
    let mut search = set.search.clone();
    search.x_min_m = plan.search_from_m;
    search.x_max_m = plan.search_to_m;
    search.field.false_alarm_rate = fastener_false_alarm_rate(
        settings,
        set.search.field.false_alarm_rate,
        set.candidates.len(),
        ls,
    ) * candidates.len() as f64;
    if !pilot {
        search.field.switches = NuisanceSwitches::all(false);
    }
    // the segment's own clock offset: what the pass's speed leaves of its position along
    // the line (a speed error of 1e-4 moves a segment 1 km on by 0.1 m)
    search.field.switches.clock = set.search.field.switches.clock;
    // and its own shift of the rail profile (a measured profile's chainage error drifts
    // along the line as odometry does), from the pass's
    search.field.switches.profile_shift = set.search.field.switches.profile_shift;
    search.field.on_board_clock = true;
    // a pilot's speed starts from the whole record's (the stated speed here), not from its
    // own few seconds
    search.field.on_board_speed_scan = false;
    // a pilot's position is the record speed's and clock's: the speed's error grows with the
    // distance down the line, and with a rail profile the lag to the nominal run is searched
    // that far, and as far as the record's clock is uncertain where it is estimated
    if pilot && sc.irregularity.is_some() {
        let from_x0 = 0.5 * (plan.core_from_m + plan.core_to_m) - x0;
        let clock_s = if set.search.field.switches.clock {
            RECORD_CLOCK_UNCERTAINTY_S
        } else {
            0.0
        };
        search.field.on_board_lag_search_s =
            from_x0.abs().max(50.0) * RECORD_SPEED_UNCERTAINTY / v + clock_s;
    }
    // a segment carries its sensitivities on a window of rail around the vehicle
    search.field.sensitivity_row_margin_m = search
        .field
        .sensitivity_row_margin_m
        .or(Some(SEGMENT_ROW_MARGIN_M));
    Ok(ExperimentSet {
        path: set.path.clone(),
        experiments: vec![Experiment {
            scenario: sc,
            sensors: e.sensors.clone(),
            times_s: keep.iter().map(|&i| e.times_s[i] + tau - t_start).collect(),
            values,
            file: e.file.clone(),
            lines: keep
                .iter()
                .filter_map(|&i| e.lines.get(i).copied())
                .collect(),
            time_column: e.time_column.clone(),
        }],
        search,
        candidates,
    })
}

/// The recorder time up to which segment `plan`'s data reach with the nuisances `shared`
/// ([`segment_set`]'s last sample), s: a record that grows covers the segment once it has a
/// sample after this time.
pub fn segment_data_end_s(
    set: &ExperimentSet,
    plan: &SegmentPlan,
    shared: &SharedNuisances,
) -> f64 {
    let full = &set.experiments[0].scenario;
    let guard = crate::field::guard_length_m(full);
    let reach = guard + full.track.fastener_spacing_m;
    let fit_to = plan.search_to_m + guard + reach + vehicle_length_m(full);
    let x0 = full.run.x_front_start_m;
    let end = fit_to.min(x0 + full.run.distance_m);
    let tau = shared.clock_at(core_time_s(set, plan, shared.speed_kmh));
    (end - x0) / (shared.speed_kmh / 3.6) - tau
}

/// The profile of the segment's rail `r0 .. r1` as points: a generated one is evaluated
/// once here (not at every run of the segment), given points (read through the whole
/// line's spline when cubic: the samples of it) are cut to the rail (with one point beyond
/// each end, so that the interpolation on the rail is unchanged). False if no
/// two points remain (the profile is zero on this rail).
fn clip_profile(
    irr: &mut railtwin_model::irregularity::IrregularityParams,
    r0: f64,
    r1: f64,
) -> bool {
    let p = irr.profile(r0, r1);
    let lo = p.x_m.partition_point(|&x| x < r0).saturating_sub(1);
    let hi = (p.x_m.partition_point(|&x| x <= r1) + 1).min(p.x_m.len());
    irr.set_linear_points((lo..hi).map(|i| [p.x_m[i], p.z_m[i]]).collect());
    irr.points.len() >= 2
}

/// Fits segment `plan` (a pilot with the file's nuisances, otherwise its fasteners alone)
/// and keeps what its core reports. A failed fit is an outcome with its error, not an
/// error: the other segments go on.
pub fn fit_segment(
    set: &ExperimentSet,
    plan: &SegmentPlan,
    shared: &SharedNuisances,
    settings: &LineSettings,
    opts: &Options,
    pilot: bool,
) -> SegmentOutcome {
    let t0 = Instant::now();
    let mut out = SegmentOutcome::empty(plan);
    let fitted = segment_set(set, plan, shared, settings, pilot).and_then(|seg| {
        let mut o = opts.clone();
        o.field = seg.search.field.clone();
        // the segments run in parallel: each one's Jacobian in one chunk
        o.jacobian_chunks.get_or_insert(1);
        identify_field(&seg, &o, &seg.search.field, None).map(|r| (seg, r))
    });
    match fitted {
        Ok((seg, (id, report))) => {
            // the clock offset on the line's clock at the segment's fitted speed v_p: its
            // model puts the front wheelset at start + v_p (t + tau - (start - x0) / v_s + c)
            // at recorder time t (v_s: the speed its times were cut with), which is
            // x0 + v_p (t + C) with C = tau + c + (start - x0) (1 / v_p - 1 / v_s)
            let sc = &set.experiments[0].scenario;
            let from_x0 = seg.experiments[0].scenario.run.x_front_start_m - sc.run.x_front_start_m;
            let v_s = shared.speed_kmh / 3.6;
            let v_p = report
                .nuisances
                .iter()
                .find(|n| n.name == "speed_kmh")
                .map_or(v_s, |n| n.value / 3.6);
            let tau = shared.clock_at(core_time_s(set, plan, shared.speed_kmh));
            let clock_shift = tau + from_x0 * (1.0 / v_p - 1.0 / v_s);
            let r = id.result;
            let tol = 1e-6 * set.experiments[0].scenario.track.fastener_spacing_m;
            let last = plan.last;
            let in_core = |x: f64| {
                x >= plan.core_from_m - tol
                    && (x < plan.core_to_m - tol || (last && x <= plan.core_to_m + tol))
            };
            // the segment's fastener indices refer to its own rail: map them to the line's
            let line_index = |x: f64| {
                set.candidates
                    .iter()
                    .find(|c| (c.x_m - x).abs() <= tol)
                    .map_or(usize::MAX, |c| c.index)
            };
            out.fasteners = r
                .fasteners
                .into_iter()
                .filter(|f| in_core(f.x_m))
                .map(|mut f| {
                    f.index = line_index(f.x_m);
                    f
                })
                .collect();
            out.detections = r
                .detections
                .into_iter()
                .filter(|d| in_core(d.x_m))
                .collect();
            out.healthy_scatter = report.healthy_scatter;
            out.z_threshold = report.z_threshold;
            out.nuisances = report.nuisances;
            for n in out
                .nuisances
                .iter_mut()
                .filter(|n| n.name == "clock_offset_s")
            {
                n.value += clock_shift;
            }
            out.warnings = report.warnings;
            if let Some(a) = &report.adequacy {
                out.model_explains_data = Some(a.model_explains_data);
                out.detections_reliable = Some(a.detections_reliable);
                out.adequacy_reasons = a.reasons.clone();
                out.nuisances_at_bounds = a.nuisances_at_bounds.clone();
            }
            out.forward_runs = r.forward_runs;
            out.sensitivity_columns = r.sensitivity_columns;
            out.lm_iterations = r.iterations;
            out.rounds = r.rounds;
        }
        Err(e) => out.error = Some(e.to_string()),
    }
    out.wall_s = t0.elapsed().as_secs_f64();
    out
}

/// The pilots: `n` segments spread evenly along the line (their indices).
pub fn pilot_indices(n_segments: usize, n: usize) -> Vec<usize> {
    let n = n.min(n_segments);
    (0..n)
        .map(|i| ((i as f64 + 0.5) * n_segments as f64 / n as f64).floor() as usize)
        .map(|i| i.min(n_segments - 1))
        .collect()
}

/// The pass's nuisances from the pilots' estimates: for each nuisance, the
/// inverse-variance weighted mean of the pilots that estimated it, its standard deviation
/// `1 / sqrt(sum 1/std^2)`; what no pilot estimated keeps its value in `start`. The pilots
/// are taken in the order of their segments, whatever the order given (the order they
/// finished in), so that the sums are the same to the last bit.
pub fn combine_pilots(
    set: &ExperimentSet,
    start: &SharedNuisances,
    pilots: &[SegmentOutcome],
) -> SharedNuisances {
    let mut pilots: Vec<&SegmentOutcome> = pilots.iter().collect();
    pilots.sort_by_key(|p| p.plan.index);
    let e = &set.experiments[0];
    let mut out = start.clone();
    let mut names: Vec<String> = Vec::new();
    for p in &pilots {
        for n in &p.nuisances {
            if !names.contains(&n.name) {
                names.push(n.name.clone());
            }
        }
    }
    for name in names.into_iter().filter(|n| n != "clock_offset_s") {
        let (mut sw, mut swx) = (0.0, 0.0);
        let mut proto = None;
        for n in pilots
            .iter()
            .flat_map(|p| &p.nuisances)
            .filter(|n| n.name == name)
        {
            let w = if n.std > 0.0 && n.std.is_finite() {
                1.0 / (n.std * n.std)
            } else {
                1.0
            };
            sw += w;
            swx += w * n.value;
            proto.get_or_insert_with(|| n.clone());
        }
        let Some(mut est) = proto else { continue };
        est.value = swx / sw;
        est.std = 1.0 / sw.sqrt();
        est.experiment = None;
        let sc = &e.scenario;
        match name.as_str() {
            "speed_kmh" => out.speed_kmh = est.value,
            "carbody_mass_kg" => out.carbody_mass_factor = est.value / sc.vehicle.carbody_mass_kg,
            "fastener_stiffness_n_per_m" => {
                out.stiffness_factor = est.value / sc.track.fastener_stiffness_n_per_m
            }
            "fastener_damping_n_s_per_m" => {
                out.damping_factor = est.value / sc.track.fastener_damping_n_s_per_m
            }
            "rail_youngs_modulus_pa" => {
                out.bending_factor = est.value / sc.track.rail_youngs_modulus_pa
            }
            "wheelset_mass_kg" => {
                out.wheelset_mass_factor = est.value / sc.vehicle.wheelset_mass_kg
            }
            "hertz_constant_n_per_m1_5" => {
                out.hertz_factor = est.value / sc.contact.hertz_constant_n_per_m1_5
            }
            "profile_shift_m" => out.profile_shift_m = est.value,
            other => {
                let col = |prefix: &str| {
                    other
                        .strip_prefix(prefix)
                        .and_then(|r| r.strip_suffix(']'))
                        .and_then(|c| e.sensors.iter().position(|s| s.column == c))
                };
                if let Some(s) = col("gain[") {
                    out.gains[s] = est.value;
                } else if let Some(s) = col("offset[") {
                    out.offsets[s] = est.value;
                }
            }
        }
        out.estimates.push(est);
    }
    // each pilot's clock on the combined speed: the same positions, x0 + v_p (t + c_p) =
    // x0 + v (t + c), at the middle of its core
    let value = |p: &SegmentOutcome, name: &str| {
        p.nuisances.iter().find(|n| n.name == name).map(|n| n.value)
    };
    out.clock_points = pilots
        .iter()
        .filter_map(|p| {
            let c_p = value(p, "clock_offset_s")?;
            let v_p = value(p, "speed_kmh").unwrap_or(start.speed_kmh);
            let t = core_time_s(set, &p.plan, v_p);
            Some([t, (v_p / out.speed_kmh) * (t + c_p) - t])
        })
        .collect();
    out.clock_points.sort_by(|a, b| a[0].total_cmp(&b[0]));
    out
}

/// The line's warnings on its segments' adequacy: the segments whose data the model does not
/// explain, those among them whose detections are not reliable (with the first reason of
/// each), and what follows for the map. None when every fitted segment is explained.
pub fn adequacy_warnings(segments: &[SegmentOutcome]) -> Vec<String> {
    let range = |s: &SegmentOutcome| {
        format!(
            "{} ({:.1} .. {:.1} m)",
            s.plan.index, s.plan.core_from_m, s.plan.core_to_m
        )
    };
    let fitted = segments
        .iter()
        .filter(|s| s.model_explains_data.is_some())
        .count();
    let unreliable: Vec<&SegmentOutcome> = segments
        .iter()
        .filter(|s| s.detections_reliable == Some(false))
        .collect();
    let only_term = segments
        .iter()
        .filter(|s| s.model_explains_data == Some(false) && s.detections_reliable == Some(true))
        .count();
    let mut out = Vec::new();
    if !unreliable.is_empty() {
        let list: Vec<String> = unreliable
            .iter()
            .map(|s| {
                let why = s.adequacy_reasons.first().map_or("", String::as_str);
                format!("{}: {why}", range(s))
            })
            .collect();
        out.push(format!(
            "the model does not explain the data of {} of {fitted} segment(s), and their detections are not reliable (a failure there may be missed or a healthy fastener taken as failed; segments.csv, detections_reliable): {}",
            unreliable.len(),
            list.join("; ")
        ));
    }
    if only_term > 0 {
        out.push(format!(
            "in {only_term} of {fitted} segment(s) only the discrepancy terms fired: the model's physics leave an error, which the terms carry; the detections there hold"
        ));
    }
    out
}

/// The line's warning on the pass's nuisances when a pilot's fit left any at a bound:
/// pushed as far as allowed to absorb what the model does not explain, they are not what
/// the data determine, and every segment is fitted with them. None otherwise.
pub fn pilot_bounds_warning(pilot_fits: &[SegmentOutcome]) -> Option<String> {
    let hits: Vec<String> = pilot_fits
        .iter()
        .filter(|p| !p.nuisances_at_bounds.is_empty())
        .map(|p| {
            let list: Vec<String> = p
                .nuisances_at_bounds
                .iter()
                .map(|h| format!("{} {:.4} (bound {})", h.name, h.value, h.bound))
                .collect();
            format!("pilot {}: {}", p.plan.index, list.join(", "))
        })
        .collect();
    let mut keys: Vec<&str> = Vec::new();
    for h in pilot_fits.iter().flat_map(|p| &p.nuisances_at_bounds) {
        if let Some(k) = nuisance::switch_key(&h.name).filter(|k| !keys.contains(k)) {
            keys.push(k);
        }
    }
    let hold = if keys.is_empty() {
        String::new()
    } else {
        let list: Vec<String> = keys.iter().map(|k| format!("{k} = false")).collect();
        format!(
            "; what is known from elsewhere (the track's design or a wayside measurement for the fasteners, the train's load weighing for the car body) can be held at its stated value with [nuisance] {}",
            list.join(", ")
        )
    };
    (!hits.is_empty()).then(|| {
        format!(
            "the pass's nuisances are not what the data determine: the pilot fits left them at their bounds ({}); every segment is fitted with them, so the map inherits what they absorbed (segments.csv, detections_reliable, says how each segment fared){hold}",
            hits.join("; ")
        )
    })
}

/// Stitches the segments' outcomes (one per segment, each fitted with the pass's
/// nuisances `shared`; of two for the same segment the first is kept, with a warning) into
/// the line's map; `pilot_fits` are the pilots' fits that gave `shared` (kept in the
/// result, not in the map).
pub fn stitch(
    set: &ExperimentSet,
    shared: &SharedNuisances,
    mut pilot_fits: Vec<SegmentOutcome>,
    mut segments: Vec<SegmentOutcome>,
    wall_s: f64,
) -> LineResult {
    pilot_fits.sort_by_key(|s| s.plan.index);
    segments.sort_by_key(|s| s.plan.index);
    let mut warnings = Vec::new();
    let n_given = segments.len();
    segments.dedup_by_key(|s| s.plan.index);
    if segments.len() < n_given {
        warnings.push(format!(
            "{} segment outcome(s) given twice: the first of each kept",
            n_given - segments.len()
        ));
    }
    warnings.extend(adequacy_warnings(&segments));
    warnings.extend(pilot_bounds_warning(&pilot_fits));
    let mut fasteners = Vec::new();
    let mut detections = Vec::new();
    for s in &segments {
        if let Some(err) = &s.error {
            warnings.push(format!(
                "segment {} ({:.3} .. {:.3} m) failed, its {} fasteners are missing: {err}",
                s.plan.index, s.plan.core_from_m, s.plan.core_to_m, s.plan.core_fasteners
            ));
            continue;
        }
        for f in &s.fasteners {
            let z = f.z.unwrap_or(f64::NAN);
            fasteners.push(LineFastener {
                x_m: f.x_m,
                support: f.support.unwrap_or(1.0 - f.gamma),
                support_std: f.support_std.unwrap_or(f.gamma_std),
                gamma: f.gamma,
                gamma_std: f.gamma_std,
                z,
                p_fail: f.p_fail.unwrap_or(f64::NAN),
                detected: s.detections.iter().any(|d| (d.x_m - f.x_m).abs() < 1e-9),
                segment: s.plan.index,
            });
        }
        detections.extend(s.detections.iter().cloned());
    }
    let ls = set.experiments[0].scenario.track.fastener_spacing_m;
    let length_m = match (set.candidates.first(), set.candidates.last()) {
        (Some(a), Some(b)) => b.x_m - a.x_m + ls,
        _ => 0.0,
    };
    LineResult {
        detections_per_100m: detections.len() as f64 / length_m.max(f64::MIN_POSITIVE) * 100.0,
        fasteners,
        detections,
        length_m,
        nuisances: shared.estimates.clone(),
        pilot_segments: pilot_fits.iter().map(|s| s.plan.index).collect(),
        forward_runs: segments
            .iter()
            .chain(&pilot_fits)
            .map(|s| s.forward_runs)
            .sum(),
        sensitivity_columns: segments
            .iter()
            .chain(&pilot_fits)
            .map(|s| s.sensitivity_columns)
            .sum(),
        segments,
        pilot_fits,
        false_alarm_rate: set.search.field.false_alarm_rate,
        test: None,
        wall_s,
        warnings,
    }
}

/// Whether the file asks for any nuisance that the pilots estimate.
pub fn needs_pilots(set: &ExperimentSet, settings: &LineSettings) -> bool {
    let s = set.search.field.switches;
    settings.pilot_segments > 0
        && (s.speed
            || s.carbody_mass
            || s.gains
            || s.offsets
            || s.fastener_stiffness
            || s.fastener_damping
            || s.rail_bending
            || s.wheelset_mass
            || s.hertz
            || s.profile_shift)
}

/// The pilot segments of a line of `n_segments` (their indices; none when the file
/// estimates no nuisance or `pilot_segments` is 0) and the nuisances they start from: the
/// stated ones, with the speed from the whole record when the speed is estimated.
pub fn pilots_start(
    set: &ExperimentSet,
    settings: &LineSettings,
    n_segments: usize,
) -> (Vec<usize>, SharedNuisances) {
    let mut shared = stated(set);
    if set.search.field.switches.speed {
        let plans = plan(set, settings).unwrap_or_default();
        shared.speed_kmh = match speed_window_middle_s(set, settings, &plans) {
            Some(mid) => record_speed_kmh_around(set, mid),
            None => record_speed_kmh(set),
        };
    }
    if !needs_pilots(set, settings) || n_segments == 0 {
        return (Vec::new(), shared);
    }
    let pilots = match settings.pilot_placement {
        PilotPlacement::Spread => pilot_indices(n_segments, settings.pilot_segments),
        PilotPlacement::First => (0..settings.pilot_segments.min(n_segments)).collect(),
    };
    (pilots, shared)
}

/// What the caller sees of a line's work (progress bars, logs).
pub trait LineObserver: Sync {
    /// A segment starts; the options it is fitted with may carry its own progress.
    fn started(&self, _plan: &SegmentPlan, _pilot: bool, _opts: &mut Options) {}
    /// A segment has ended (fitted or failed).
    fn done(&self, _outcome: &SegmentOutcome, _pilot: bool) {}
    /// A segment's stored outcome is taken instead of a fit (a resumed run).
    fn reused(&self, outcome: &SegmentOutcome, pilot: bool) {
        self.done(outcome, pilot)
    }
}

/// Finished segments kept across runs ([`crate::line_store::SegmentStore`]): a run takes a
/// segment's stored outcome instead of fitting it, and saves each outcome it fits.
pub trait SegmentCache: Sync {
    /// The stored outcome of segment `index` (a pilot or not) fitted with `shared`.
    fn take(&self, index: usize, pilot: bool, shared: &SharedNuisances) -> Option<SegmentOutcome>;
    /// Keeps the outcome of a segment fitted with `shared`.
    fn save(
        &self,
        outcome: &SegmentOutcome,
        pilot: bool,
        shared: &SharedNuisances,
    ) -> Result<(), IdentifyError>;
}

/// Observes nothing.
pub struct Quiet;
impl LineObserver for Quiet {}

/// Identifies the line of `set` on this machine's cores (rayon): the pilots, then every
/// segment with their combined nuisances (the pilots' segments again), then the map.
pub fn identify_line(
    set: &ExperimentSet,
    opts: &Options,
    settings: &LineSettings,
    observer: &dyn LineObserver,
) -> Result<LineResult, IdentifyError> {
    identify_line_cached(set, opts, settings, observer, None)
}

/// [`identify_line`] with the segments' outcomes kept in `cache`: a segment stored there
/// (fitted with the same nuisances) is taken instead of fitted, every other one is saved as
/// soon as its fit ends. A segment that cannot be saved is a warning of the map (the map
/// itself is whole).
pub fn identify_line_cached(
    set: &ExperimentSet,
    opts: &Options,
    settings: &LineSettings,
    observer: &dyn LineObserver,
    cache: Option<&dyn SegmentCache>,
) -> Result<LineResult, IdentifyError> {
    use rayon::prelude::*;
    let t0 = Instant::now();
    let plans = plan(set, settings)?;
    let unsaved = std::sync::Mutex::new(Vec::<String>::new());
    let fit = |p: &SegmentPlan, shared: &SharedNuisances, pilot: bool| {
        if let Some(out) = cache.and_then(|c| c.take(p.index, pilot, shared)) {
            observer.reused(&out, pilot);
            return out;
        }
        let mut o = opts.clone();
        observer.started(p, pilot, &mut o);
        let out = fit_segment(set, p, shared, settings, &o, pilot);
        if let Some(Err(e)) = cache.map(|c| c.save(&out, pilot, shared)) {
            if let Ok(mut u) = unsaved.lock() {
                u.push(format!("segment {}: {e}", p.index));
            }
        }
        observer.done(&out, pilot);
        out
    };
    let (pilots, mut shared) = pilots_start(set, settings, plans.len());
    let mut pilot_outcomes = Vec::new();
    if !pilots.is_empty() {
        pilot_outcomes = pilots
            .par_iter()
            .with_max_len(1)
            .map(|&j| fit(&plans[j], &shared, true))
            .collect();
        shared = combine_pilots_checked(set, &shared, &pilot_outcomes)?;
    }
    // every segment with the combined nuisances, the pilots' too: a pilot's supports, fitted
    // with its own nuisances, move with them as a block
    // one segment per task (`with_max_len(1)`): rayon's default splits of a slice hand each
    // core a block of segments, and a core that finishes its block early idles while the
    // other still has several to fit
    let segments: Vec<SegmentOutcome> = plans
        .par_iter()
        .with_max_len(1)
        .map(|p| fit(p, &shared, false))
        .collect();
    let mut r = stitch(
        set,
        &shared,
        pilot_outcomes,
        segments,
        t0.elapsed().as_secs_f64(),
    )
    .with_test(set, settings);
    let unsaved = unsaved.into_inner().unwrap_or_default();
    if !unsaved.is_empty() {
        r.warnings.push(format!(
            "{} segment result(s) could not be kept for a resumed run (the map is whole): {}",
            unsaved.len(),
            unsaved.join("; ")
        ));
    }
    Ok(r)
}

/// [`combine_pilots`], or the error of a pilot that failed (without the pass's nuisances
/// no segment can be fitted).
pub fn combine_pilots_checked(
    set: &ExperimentSet,
    start: &SharedNuisances,
    pilots: &[SegmentOutcome],
) -> Result<SharedNuisances, IdentifyError> {
    if let Some(bad) = pilots.iter().find(|o| o.error.is_some()) {
        return Err(IdentifyError::Solver(format!(
            "the pilot segment {} ({:.3} .. {:.3} m), which estimates the pass's nuisances, failed: {}",
            bad.plan.index,
            bad.plan.core_from_m,
            bad.plan.core_to_m,
            bad.error.as_deref().unwrap_or("")
        )));
    }
    Ok(combine_pilots(set, start, pilots))
}

/// The summary of a line (summary.json): everything but the fastener rows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineSummary {
    pub length_m: f64,
    pub fasteners: usize,
    pub detections: Vec<Detection>,
    pub detections_per_100m: f64,
    pub false_alarm_rate: f64,
    /// The rate used ("line" or "km"), the expected false detections and the threshold.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub test: Option<LineTest>,
    pub nuisances: Vec<NuisanceEstimate>,
    pub pilot_segments: Vec<usize>,
    pub segments: usize,
    pub failed_segments: usize,
    pub forward_runs: u64,
    pub sensitivity_columns: u64,
    pub wall_s: f64,
    pub warnings: Vec<String>,
}

impl LineResult {
    /// The result with the test of `set`'s line with `settings` stated (summary.json).
    pub fn with_test(mut self, set: &ExperimentSet, settings: &LineSettings) -> Self {
        self.test = Some(line_test(set, settings));
        self
    }

    /// The summary.
    pub fn summary(&self) -> LineSummary {
        LineSummary {
            length_m: self.length_m,
            fasteners: self.fasteners.len(),
            detections: self.detections.clone(),
            detections_per_100m: self.detections_per_100m,
            false_alarm_rate: self.false_alarm_rate,
            test: self.test.clone(),
            nuisances: self.nuisances.clone(),
            pilot_segments: self.pilot_segments.clone(),
            segments: self.segments.len(),
            failed_segments: self.segments.iter().filter(|s| s.error.is_some()).count(),
            forward_runs: self.forward_runs,
            sensitivity_columns: self.sensitivity_columns,
            wall_s: self.wall_s,
            warnings: self.warnings.clone(),
        }
    }

    /// fasteners.csv: one row per fastener of the line.
    pub fn fasteners_csv(&self) -> String {
        let mut out =
            String::from("x_m,segment,support,support_std,gamma,gamma_std,z,p_fail,detected\n");
        for f in &self.fasteners {
            out += &format!(
                "{},{},{},{},{},{},{},{},{}\n",
                f.x_m,
                f.segment,
                f.support,
                f.support_std,
                f.gamma,
                f.gamma_std,
                f.z,
                f.p_fail,
                f.detected
            );
        }
        out
    }

    /// segments.csv: one row per segment (the error of a failed one in its last column).
    pub fn segments_csv(&self) -> String {
        let mut out = String::from(
            "segment,core_from_m,core_to_m,fasteners,detections,healthy_scatter,z_threshold,forward_runs,sensitivity_columns,lm_iterations,rounds,wall_s,pilot,model_explains_data,detections_reliable,error\n",
        );
        let flag = |b: Option<bool>| b.map_or(String::new(), |b| b.to_string());
        for s in &self.segments {
            let err = s.error.as_deref().unwrap_or("").replace('"', "'");
            out += &format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},\"{}\"\n",
                s.plan.index,
                s.plan.core_from_m,
                s.plan.core_to_m,
                s.plan.core_fasteners,
                s.detections.len(),
                s.healthy_scatter,
                s.z_threshold,
                s.forward_runs,
                s.sensitivity_columns,
                s.lm_iterations,
                s.rounds,
                s.wall_s,
                self.pilot_segments.contains(&s.plan.index),
                flag(s.model_explains_data),
                flag(s.detections_reliable),
                err
            );
        }
        out
    }

    /// Writes fasteners.csv, segments.csv and summary.json to `dir` (each through a
    /// temporary file: none is left half-written).
    pub fn write(&self, dir: &std::path::Path) -> Result<(), IdentifyError> {
        std::fs::create_dir_all(dir).map_err(|source| IdentifyError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
        let summary = serde_json::to_string_pretty(&self.summary())
            .map_err(|e| IdentifyError::Solver(format!("cannot encode the summary: {e}")))?;
        crate::synth::write_atomic(&dir.join("fasteners.csv"), self.fasteners_csv().as_bytes())?;
        crate::synth::write_atomic(&dir.join("segments.csv"), self.segments_csv().as_bytes())?;
        crate::synth::write_atomic(&dir.join("summary.json"), summary.as_bytes())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use statrs::distribution::{ContinuousCDF, Normal};

    /// Segment `index` of a line of 50 m segments from 40 m.
    fn plan_at(index: usize) -> SegmentPlan {
        SegmentPlan {
            index,
            core_from_m: 40.0 + 50.0 * index as f64,
            core_to_m: 90.0 + 50.0 * index as f64,
            search_from_m: 40.0 + 50.0 * index as f64,
            search_to_m: 90.0 + 50.0 * index as f64,
            core_fasteners: 80,
            last: false,
        }
    }

    /// The adequacy warnings: none when every fitted segment is explained (or not fitted);
    /// the segments whose detections are not reliable named with their range and first
    /// reason, counted over the fitted ones; those where only the discrepancy terms fired
    /// counted apart.
    #[test]
    fn adequacy_warnings_name_the_unreliable_segments() {
        let seg = |index: usize, explained: Option<bool>, reliable: Option<bool>| {
            let plan = plan_at(index);
            SegmentOutcome {
                model_explains_data: explained,
                detections_reliable: reliable,
                adequacy_reasons: if explained == Some(false) {
                    vec![format!("reason of {index}")]
                } else {
                    Vec::new()
                },
                ..SegmentOutcome::empty(&plan)
            }
        };
        let fine = [seg(0, Some(true), Some(true)), seg(1, None, None)];
        assert!(adequacy_warnings(&fine).is_empty());
        let w = adequacy_warnings(&[
            seg(0, Some(true), Some(true)),
            seg(1, Some(false), Some(false)),
            seg(2, Some(false), Some(true)),
            seg(3, Some(false), Some(false)),
        ]);
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(w[0].contains("2 of 4 segment(s)"), "{}", w[0]);
        assert!(
            w[0].contains("1 (90.0 .. 140.0 m): reason of 1"),
            "{}",
            w[0]
        );
        assert!(
            w[0].contains("3 (190.0 .. 240.0 m): reason of 3"),
            "{}",
            w[0]
        );
        assert!(!w[0].contains("reason of 2"), "{}", w[0]);
        assert!(w[1].starts_with("in 1 of 4 segment(s) only the discrepancy terms fired"));
    }

    /// A pilot whose fit left a nuisance at a bound gives a line warning naming the pilot,
    /// the nuisance, its value and the bound; pilots within their bounds give none.
    #[test]
    fn pilots_at_their_bounds_are_named_in_a_warning() {
        let within = SegmentOutcome::empty(&plan_at(1));
        assert_eq!(pilot_bounds_warning(std::slice::from_ref(&within)), None);
        let at = SegmentOutcome {
            nuisances_at_bounds: vec![BoundHit {
                name: "fastener stiffness factor".into(),
                value: 0.6,
                bound: 0.6,
            }],
            ..SegmentOutcome::empty(&plan_at(4))
        };
        let w = pilot_bounds_warning(&[within, at.clone()]).expect("a warning");
        assert!(
            w.contains("pilot 4: fastener stiffness factor 0.6000 (bound 0.6)"),
            "{w}"
        );
        assert!(!w.contains("pilot 1"), "{w}");
        assert!(
            w.ends_with("held at its stated value with [nuisance] fastener_stiffness = false"),
            "{w}"
        );
        // two pilots at the stiffness's bound, one at the load's: each switch named once
        let mut both = at.clone();
        both.plan = plan_at(1);
        both.nuisances_at_bounds.push(BoundHit {
            name: "mass factor [0]".into(),
            value: 0.8,
            bound: 0.8,
        });
        let w = pilot_bounds_warning(&[both, at]).expect("a warning");
        assert!(
            w.ends_with("[nuisance] fastener_stiffness = false, carbody_mass = false"),
            "{w}"
        );
    }

    /// The per-km threshold is that of one km's fasteners whatever the line's length; the
    /// per-line one grows with it.
    #[test]
    fn the_threshold_per_km_does_not_grow_with_the_line() {
        let spacing_m = 0.625;
        let per_km = LineSettings {
            false_alarm_rate_per_km: Some(0.01),
            ..LineSettings::default()
        };
        let per_line = LineSettings::default();
        let normal = Normal::new(0.0, 1.0).unwrap();
        // 1600 fasteners in one km at 0.625 m
        let one_km = normal.inverse_cdf(1.0 - 0.01 / 1600.0);
        let mut last_line = 0.0;
        for km in [1usize, 2, 4] {
            let n = 1600 * km;
            let z_km = z_threshold_at(fastener_false_alarm_rate(&per_km, 0.01, n, spacing_m));
            assert!(
                (z_km - one_km).abs() < 1e-12,
                "{km} km: per-km threshold {z_km} != {one_km}"
            );
            let z_line = z_threshold_at(fastener_false_alarm_rate(&per_line, 0.01, n, spacing_m));
            let expected = normal.inverse_cdf(1.0 - 0.01 / n as f64);
            assert!((z_line - expected).abs() < 1e-12, "{km} km: {z_line}");
            assert!(
                z_line > last_line + 0.1,
                "{km} km: {z_line} after {last_line}"
            );
            last_line = z_line;
        }
        // the numbers: 4.37 on 1 km, 4.52 on 2 km
        assert!((one_km - 4.37).abs() < 0.01, "{one_km}");
        let two_km = z_threshold_at(fastener_false_alarm_rate(&per_line, 0.01, 3200, spacing_m));
        assert!((two_km - 4.52).abs() < 0.01, "{two_km}");
    }

    #[test]
    fn a_rate_per_km_outside_0_1_is_refused_by_name() {
        for r in [0.0, 1.0, -0.1, f64::NAN] {
            let s = LineSettings {
                false_alarm_rate_per_km: Some(r),
                ..LineSettings::default()
            };
            let e = s.validate().expect_err("refused").to_string();
            assert!(e.contains("false_alarm_rate_per_km"), "{e}");
        }
    }
}
