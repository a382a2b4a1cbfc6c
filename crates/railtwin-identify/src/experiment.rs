//! The experiment file (TOML) and its measurements (CSV).
//!
//! ```toml
//! scenario = "scenario.toml"        # or an inline [scenario] table with the scenario's keys
//!
//! [measurements]
//! file = "measurements.csv"         # relative to this file
//! time_column = "time_s"            # s, from the start of the run (t = 0: the static start)
//!
//! [[sensors]]
//! column = "u_40.000"
//! quantity = "rail_displacement"    # rail_displacement | rail_acceleration | contact_force |
//!                                   # wheelset_acceleration | rail_deflection_under_wheel
//! x_m = 40.0                        # rail quantities: the sensor's position, m
//! # wheelset = 1                    # on-board quantities: the wheelset, 1-4
//! # noise_sigma = 2.8e-5            # optional, in the quantity's unit; else from the residual
//! # offset_sd = 1.0e-5              # optional, in the quantity's unit: how well the sensor's
//!                                   # zero is known (calibration); else its offset is free
//!
//! [search]
//! x_min_m = 40.0                    # the fasteners to identify; all others are healthy
//! x_max_m = 89.375
//! # threshold = 0.2                 # detection threshold on gamma
//! # method = "sparse"               # "sparse" (locate then fit, default) or "full"
//!
//! # [[experiments]]                 # optional further passes, fitted jointly
//! # run = { speed_kmh = 60.0 }      # overrides of the scenario's [run] keys
//! # measurements = { file = "pass2.csv", time_column = "time_s" }
//! # [[experiments.sensors]] ...
//! ```
//!
//! Units are those of the scenario: metres, seconds, newtons, positive downward. Every error
//! names the file and the line and column or key.

use std::path::{Path, PathBuf};

use railtwin_model::rail::RailBeam;
use railtwin_model::Scenario;
use serde::{Deserialize, Serialize};
use toml::Spanned;

use crate::error::{line_column, IdentifyError};
use crate::nuisance::NuisanceSwitches;
use crate::settings::FieldSettings;

/// A measured quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Rail displacement at a fixed position, m (downward positive).
    RailDisplacement,
    /// Rail acceleration at a fixed position, m/s^2.
    RailAcceleration,
    /// Wheel/rail contact force of a wheelset, N.
    ContactForce,
    /// Vertical acceleration of a wheelset, m/s^2.
    WheelsetAcceleration,
    /// Rail deflection under a wheelset (a moving-deflection measuring vehicle), m.
    RailDeflectionUnderWheel,
}

impl Quantity {
    /// Whether the quantity is measured at a fixed position on the rail (else on board).
    pub fn is_wayside(self) -> bool {
        matches!(
            self,
            Quantity::RailDisplacement | Quantity::RailAcceleration
        )
    }

    /// The name used in files.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::RailDisplacement => "rail_displacement",
            Quantity::RailAcceleration => "rail_acceleration",
            Quantity::ContactForce => "contact_force",
            Quantity::WheelsetAcceleration => "wheelset_acceleration",
            Quantity::RailDeflectionUnderWheel => "rail_deflection_under_wheel",
        }
    }

    /// The SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::RailDisplacement | Quantity::RailDeflectionUnderWheel => "m",
            Quantity::RailAcceleration | Quantity::WheelsetAcceleration => "m/s^2",
            Quantity::ContactForce => "N",
        }
    }
}

/// Where a sensor is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Place {
    /// On the rail at `x_m`, m.
    Rail { x_m: f64 },
    /// On board, wheelset index 0-3 (the file's 1-4).
    Wheelset(usize),
}

/// One measured signal.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensor {
    /// CSV column.
    pub column: String,
    pub quantity: Quantity,
    pub place: Place,
    /// Noise standard deviation in the quantity's unit, if the file gives it.
    pub noise_sigma: Option<f64>,
    /// Standard deviation of the sensor's zero in the quantity's unit, if the file gives it
    /// (a calibrated transducer: the field method's offset of this sensor then has this
    /// Gaussian prior about 0; without it the offset is free).
    pub offset_sd: Option<f64>,
}

/// One pass of the vehicle: its scenario, sensors and measurements.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// The scenario with this pass's run keys and no failed fasteners.
    pub scenario: Scenario,
    pub sensors: Vec<Sensor>,
    /// Sample times, s (strictly increasing, inside the run).
    pub times_s: Vec<f64>,
    /// Measured values, one vector per sensor (same length as `times_s`).
    pub values: Vec<Vec<f64>>,
    /// The CSV file.
    pub file: PathBuf,
    /// The file's line of each sample (for messages; empty when made in memory).
    pub lines: Vec<u64>,
    /// The CSV's time column.
    pub time_column: String,
}

/// The identification method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Locate then fit: add the fastener with the largest significant score, fit the active
    /// set, repeat (few fasteners fail).
    #[default]
    Sparse,
    /// All fasteners of the search range at once (projected Levenberg-Marquardt from 0).
    Full,
    /// Field data: every fastener softer or stiffer than nominal against a healthy
    /// population whose spread is estimated, jointly with the nuisances of `[nuisance]`,
    /// detections by a test at a stated false-alarm rate ([`crate::field`]).
    Field,
}

/// What to identify.
#[derive(Debug, Clone, PartialEq)]
pub struct Search {
    pub x_min_m: f64,
    pub x_max_m: f64,
    /// Detection threshold on gamma (default 0.2).
    pub threshold: f64,
    pub method: Method,
    /// Settings of the field method (`[nuisance]`, `search.false_alarm_rate`).
    pub field: FieldSettings,
}

/// A fastener to identify.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// Index in the rail's fastener list (`Simulation::rail().fasteners`).
    pub index: usize,
    /// Position, m.
    pub x_m: f64,
}

/// An experiment file, loaded and checked.
#[derive(Debug, Clone)]
pub struct ExperimentSet {
    pub path: PathBuf,
    pub experiments: Vec<Experiment>,
    pub search: Search,
    /// The fasteners of the search range, in order along the track.
    pub candidates: Vec<Candidate>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile<S> {
    scenario: Option<S>,
    measurements: Option<RawMeasurements>,
    #[serde(default)]
    sensors: Vec<Spanned<RawSensor>>,
    search: Spanned<RawSearch>,
    #[serde(default)]
    experiments: Vec<Spanned<RawExperiment>>,
    nuisance: Option<NuisanceSwitches>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMeasurements {
    file: Spanned<String>,
    time_column: Spanned<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSensor {
    column: Spanned<String>,
    quantity: Quantity,
    x_m: Option<Spanned<f64>>,
    wheelset: Option<Spanned<i64>>,
    noise_sigma: Option<Spanned<f64>>,
    offset_sd: Option<Spanned<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSearch {
    x_min_m: Spanned<f64>,
    x_max_m: Spanned<f64>,
    threshold: Option<Spanned<f64>>,
    method: Option<Method>,
    false_alarm_rate: Option<Spanned<f64>>,
    robust: Option<bool>,
    discrepancy: Option<bool>,
    profile_sd_m: Option<Spanned<f64>>,
    profile_basis: Option<crate::settings::ProfileBasis>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExperiment {
    measurements: RawMeasurements,
    sensors: Vec<Spanned<RawSensor>>,
    run: Option<RunOverride>,
}

/// The run keys a pass may set (the scenario's `[run]` otherwise).
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RunOverride {
    speed_kmh: Option<f64>,
    x_front_start_m: Option<f64>,
    distance_m: Option<f64>,
    dt_s: Option<f64>,
}

/// One pass as the file gives it: key prefix, measurements, sensors, run overrides.
type PassSpec<'a> = (
    String,
    &'a RawMeasurements,
    &'a [Spanned<RawSensor>],
    Option<&'a RunOverride>,
);

/// Context for located errors in one text file.
struct Src<'a> {
    path: &'a Path,
    text: &'a str,
}

impl Src<'_> {
    fn at(
        &self,
        span: std::ops::Range<usize>,
        key: &str,
        message: impl Into<String>,
    ) -> IdentifyError {
        let (l, c) = line_column(self.text, span.start);
        IdentifyError::bad(
            self.path,
            format!("line {l}, column {c}, key {key}"),
            message,
        )
    }

    fn toml(&self, e: toml::de::Error) -> IdentifyError {
        let location = match e.span() {
            Some(s) => {
                let (l, c) = line_column(self.text, s.start);
                match key_of_value_at(self.text, s.start) {
                    Some(key) => format!("line {l}, column {c}, key {key}"),
                    None => format!("line {l}, column {c}"),
                }
            }
            None => "TOML".into(),
        };
        IdentifyError::bad(self.path, location, e.message().trim().to_string())
    }
}

/// The key of a `key = value` line when `at` (a byte offset) falls in its value: the key a
/// TOML type error is about (the parser's message names the type, not the key).
fn key_of_value_at(text: &str, at: usize) -> Option<&str> {
    let at = at.min(text.len());
    if !text.is_char_boundary(at) {
        return None;
    }
    let start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    let (key, _) = text[start..at].split_once('=')?;
    let key = key.trim();
    let bare = |c: char| c.is_ascii_alphanumeric() || "_-.\"".contains(c);
    (!key.is_empty() && key.chars().all(bare)).then_some(key)
}

/// Reads an experiment file; one that cannot be read (missing, a directory, no permission)
/// is bad input.
fn read(path: &Path) -> Result<String, IdentifyError> {
    std::fs::read_to_string(path)
        .map_err(|e| IdentifyError::bad(path, "experiment file", format!("cannot read it: {e}")))
}

impl ExperimentSet {
    /// Loads an experiment file and its measurement files, and checks everything.
    pub fn load(path: &Path) -> Result<Self, IdentifyError> {
        let text = read(path)?;
        Self::parse(&text, path)
    }

    /// Parses experiment text; `path` names it in messages and anchors relative paths.
    pub fn parse(text: &str, path: &Path) -> Result<Self, IdentifyError> {
        Self::parse_from(text, path, None)
    }

    /// Parses experiment text whose measurements are in memory: each `measurements.file`
    /// names a table of `tables` instead of a CSV file (the Python bindings). The tables are
    /// checked as the CSV files are (columns present, time strictly increasing, values
    /// finite or NaN for missing); messages name `data['NAME']`, the row and the column.
    pub fn parse_with_tables(
        text: &str,
        path: &Path,
        tables: &Tables,
    ) -> Result<Self, IdentifyError> {
        Self::parse_from(text, path, Some(tables))
    }

    /// Parses experiment text in stages: the base scenario ([`base_scenario`]), the passes
    /// the file gives ([`pass_specs`]) loaded with their run overrides ([`load_passes`]),
    /// the search range's fasteners ([`search_candidates`]), the method and its settings
    /// ([`search_settings`]); the clean methods check that every sample is usable.
    fn parse_from(text: &str, path: &Path, tables: Option<&Tables>) -> Result<Self, IdentifyError> {
        let src = Src { path, text };
        let dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
        let (base, raw) = base_scenario(&src, &dir)?;
        let passes = pass_specs(&src, &raw)?;
        let experiments = load_passes(&src, &dir, &base, passes, tables)?;
        let s = raw.search.get_ref();
        let (x0, x1, candidates) = search_candidates(&src, s, &experiments[0].scenario)?;
        let (threshold, method, field) = search_settings(&src, s, raw.nuisance)?;
        if method != Method::Field {
            // the clean methods fit the run as it is: every sample inside it, none missing
            for e in &experiments {
                check_clean(e)?;
            }
        }
        Ok(Self {
            path: path.to_path_buf(),
            experiments,
            search: Search {
                x_min_m: x0,
                x_max_m: x1,
                threshold,
                method,
                field,
            },
            candidates,
        })
    }

    /// Total number of measured values (residuals).
    pub fn n_values(&self) -> usize {
        self.experiments
            .iter()
            .map(|e| e.sensors.len() * e.times_s.len())
            .sum()
    }
}

/// The base scenario of an experiment file (a scenario file it names, relative to `dir`,
/// or its inline `[scenario]` table, the paper's without either; with its rail profile),
/// without failed fasteners or rail sensors, and the rest of the file.
fn base_scenario(src: &Src, dir: &Path) -> Result<(Scenario, RawFile<()>), IdentifyError> {
    let (text, path) = (src.text, src.path);
    let table: toml::Table = toml::from_str(text).map_err(|e| src.toml(e))?;
    let (base, raw): (Scenario, RawFile<()>) = match table.get("scenario") {
        Some(toml::Value::String(_)) => {
            let raw: RawFile<Spanned<String>> = toml::from_str(text).map_err(|e| src.toml(e))?;
            let sp = raw.scenario.as_ref().expect("scenario is a string");
            let sc_path = dir.join(sp.get_ref());
            let sc_text = std::fs::read_to_string(&sc_path).map_err(|e| {
                src.at(
                    sp.span(),
                    "scenario",
                    format!("cannot read scenario file {}: {e}", sc_path.display()),
                )
            })?;
            let sc_src = Src {
                path: &sc_path,
                text: &sc_text,
            };
            let mut sc: Scenario = toml::from_str(&sc_text).map_err(|e| sc_src.toml(e))?;
            read_profile(&mut sc, &sc_path)?;
            (sc, raw.without_scenario())
        }
        Some(toml::Value::Table(_)) | None => {
            let raw: RawFile<Scenario> = toml::from_str(text).map_err(|e| src.toml(e))?;
            let mut sc = raw.scenario.clone().unwrap_or_default();
            read_profile(&mut sc, path)?;
            (sc, raw.without_scenario())
        }
        Some(_) => {
            return Err(IdentifyError::bad(
                path,
                "key scenario",
                "must be a path (string) or a [scenario] table",
            ))
        }
    };
    let mut base = base;
    base.track.failed_fasteners.clear();
    base.output.rail_sensors_x_m.clear();
    Ok((base, raw))
}

/// The passes of the file: the top-level one (if any) then `[[experiments]]`; an error if
/// there are sensors without measurements, or no pass.
fn pass_specs<'a>(src: &Src, raw: &'a RawFile<()>) -> Result<Vec<PassSpec<'a>>, IdentifyError> {
    let mut passes: Vec<PassSpec> = Vec::new();
    match (&raw.measurements, raw.sensors.is_empty()) {
        (Some(m), _) => passes.push(("".into(), m, &raw.sensors, None)),
        (None, false) => {
            return Err(src.at(
                raw.sensors[0].span(),
                "sensors",
                "[[sensors]] without [measurements]: add [measurements] file and time_column",
            ))
        }
        (None, true) => {}
    }
    for (i, e) in raw.experiments.iter().enumerate() {
        let e = e.get_ref();
        passes.push((
            format!("experiments[{i}]."),
            &e.measurements,
            &e.sensors,
            e.run.as_ref(),
        ));
    }
    if passes.is_empty() {
        return Err(IdentifyError::bad(
            src.path,
            "key measurements",
            "no measurements: give [measurements] and [[sensors]], or [[experiments]]",
        ));
    }
    Ok(passes)
}

/// Each pass loaded ([`load_pass`]) on the base scenario with its run overrides, checked.
fn load_passes(
    src: &Src,
    dir: &Path,
    base: &Scenario,
    passes: Vec<PassSpec>,
    tables: Option<&Tables>,
) -> Result<Vec<Experiment>, IdentifyError> {
    let mut experiments = Vec::with_capacity(passes.len());
    for (prefix, meas, sensors, run) in passes {
        let mut sc = base.clone();
        if let Some(r) = run {
            let rr = &mut sc.run;
            rr.speed_kmh = r.speed_kmh.unwrap_or(rr.speed_kmh);
            rr.x_front_start_m = r.x_front_start_m.unwrap_or(rr.x_front_start_m);
            rr.distance_m = r.distance_m.unwrap_or(rr.distance_m);
            rr.dt_s = r.dt_s.unwrap_or(rr.dt_s);
        }
        sc.validate().map_err(|source| IdentifyError::BadScenario {
            path: src.path.to_path_buf(),
            context: if prefix.is_empty() {
                "scenario".into()
            } else {
                format!("{prefix}run")
            },
            source,
        })?;
        experiments.push(load_pass(src, dir, &prefix, &sc, meas, sensors, tables)?);
    }
    Ok(experiments)
}

/// The search range `x_min_m .. x_max_m` (m, checked to lie on the track of `sc0`) and its
/// fasteners (those at the clamped rail ends left out); an error if it holds none.
fn search_candidates(
    src: &Src,
    s: &RawSearch,
    sc0: &Scenario,
) -> Result<(f64, f64, Vec<Candidate>), IdentifyError> {
    let (x0, x1) = (*s.x_min_m.get_ref(), *s.x_max_m.get_ref());
    let (t0, t1) = (sc0.track.x_start_m, sc0.track.x_end_m);
    if !x0.is_finite() || !x1.is_finite() || x0 > x1 {
        return Err(src.at(
            s.x_min_m.span(),
            "search.x_min_m",
            format!("empty search range: x_min_m = {x0} m must be <= x_max_m = {x1} m"),
        ));
    }
    if x0 < t0 || x1 > t1 {
        let (sp, key, v) = if x0 < t0 {
            (s.x_min_m.span(), "search.x_min_m", x0)
        } else {
            (s.x_max_m.span(), "search.x_max_m", x1)
        };
        return Err(src.at(
            sp,
            key,
            format!(
                "search range {x0} .. {x1} m is wider than the track ({key} = {v}; allowed {t0} <= x <= {t1} m)"
            ),
        ));
    }
    let rail = RailBeam::new(sc0);
    let tol = 1e-6 * sc0.track.fastener_spacing_m;
    let candidates: Vec<Candidate> = rail
        .fasteners
        .iter()
        .enumerate()
        .filter(|(_, f)| f.x_m >= x0 - tol && f.x_m <= x1 + tol && rail.u_dof(f.node).is_some())
        .map(|(index, f)| Candidate { index, x_m: f.x_m })
        .collect();
    if candidates.is_empty() {
        return Err(src.at(
            s.x_min_m.span(),
            "search.x_min_m",
            format!(
                "empty search range: no fastener (other than at the clamped rail ends) lies in {x0} .. {x1} m; fasteners sit every {} m from {} m",
                sc0.track.fastener_spacing_m, sc0.track.first_fastener_x_m
            ),
        ));
    }
    Ok((x0, x1, candidates))
}

/// The detection threshold on gamma (default 0.2), the method, and the field method's
/// settings (the `[nuisance]` switches, the false-alarm rate, robust weights or not).
fn search_settings(
    src: &Src,
    s: &RawSearch,
    nuisance: Option<NuisanceSwitches>,
) -> Result<(f64, Method, FieldSettings), IdentifyError> {
    let threshold = match &s.threshold {
        Some(t) if !(0.0..=1.0).contains(t.get_ref()) => {
            return Err(src.at(
                t.span(),
                "search.threshold",
                format!("{} is not allowed: 0 <= threshold <= 1", t.get_ref()),
            ))
        }
        Some(t) => *t.get_ref(),
        None => 0.2,
    };
    let method = s.method.unwrap_or_default();
    let mut field = FieldSettings {
        switches: nuisance.unwrap_or_default(),
        ..FieldSettings::default()
    };
    if let Some(a) = &s.false_alarm_rate {
        let v = *a.get_ref();
        if !(v > 0.0 && v < 1.0) {
            return Err(src.at(
                a.span(),
                "search.false_alarm_rate",
                format!("{v} is not allowed: 0 < false_alarm_rate < 1"),
            ));
        }
        field.false_alarm_rate = v;
    }
    if s.robust == Some(false) {
        field.huber = 0.0;
    }
    if let Some(d) = s.discrepancy {
        field.discrepancy = d;
    }
    if let Some(a) = &s.profile_sd_m {
        let v = *a.get_ref();
        if !(v > 0.0 && v <= crate::settings::PROFILE_SD_MAX_M) {
            return Err(src.at(
                a.span(),
                "search.profile_sd_m",
                format!(
                    "{v} m is not allowed: 0 < profile_sd_m <= {} m (a rail profile's measurement error, in metres: 0.05 mm = 5e-5)",
                    crate::settings::PROFILE_SD_MAX_M
                ),
            ));
        }
        field.profile_sd_m = Some(v);
    }
    if let Some(b) = s.profile_basis {
        field.profile_basis = b;
    }
    Ok((threshold, method, field))
}

impl<S> RawFile<S> {
    fn without_scenario(self) -> RawFile<()> {
        RawFile {
            scenario: None,
            measurements: self.measurements,
            sensors: self.sensors,
            search: self.search,
            experiments: self.experiments,
            nuisance: self.nuisance,
        }
    }
}

/// One pass: its sensors checked against the scenario `sc` (keys under `prefix`), its
/// measurements read from the CSV file (relative to `dir`) or from `tables`.
fn load_pass(
    src: &Src,
    dir: &Path,
    prefix: &str,
    sc: &Scenario,
    meas: &RawMeasurements,
    raw_sensors: &[Spanned<RawSensor>],
    tables: Option<&Tables>,
) -> Result<Experiment, IdentifyError> {
    let (x0, x1) = (sc.track.x_start_m, sc.track.x_end_m);
    if raw_sensors.is_empty() {
        return Err(src.at(
            meas.file.span(),
            &format!("{prefix}sensors"),
            "no [[sensors]] for these measurements",
        ));
    }
    let mut sensors = Vec::with_capacity(raw_sensors.len());
    for (i, rs) in raw_sensors.iter().enumerate() {
        let key = format!("{prefix}sensors[{i}]");
        let r = rs.get_ref();
        let place = if r.quantity.is_wayside() {
            let Some(x) = &r.x_m else {
                return Err(src.at(
                    rs.span(),
                    &key,
                    format!(
                        "{} needs x_m (the sensor's position on the rail, m)",
                        r.quantity.name()
                    ),
                ));
            };
            let xv = *x.get_ref();
            if !(xv.is_finite() && xv >= x0 && xv <= x1) {
                return Err(src.at(
                    x.span(),
                    &format!("{key}.x_m"),
                    format!("sensor off the rail: x_m = {xv} m, allowed {x0} <= x_m <= {x1} m"),
                ));
            }
            Place::Rail { x_m: xv }
        } else {
            let Some(w) = &r.wheelset else {
                return Err(src.at(
                    rs.span(),
                    &key,
                    format!("{} needs wheelset (1-4)", r.quantity.name()),
                ));
            };
            let wv = *w.get_ref();
            if !(1..=4).contains(&wv) {
                return Err(src.at(
                    w.span(),
                    &format!("{key}.wheelset"),
                    format!("wheelset = {wv}: allowed 1, 2, 3 or 4"),
                ));
            }
            Place::Wheelset(wv as usize - 1)
        };
        let positive = |v: &Option<Spanned<f64>>, name: &str| match v {
            Some(s) if !(s.get_ref().is_finite() && *s.get_ref() > 0.0) => Err(src.at(
                s.span(),
                &format!("{key}.{name}"),
                format!(
                    "{name} = {}: allowed a finite number > 0, in the unit of {} ({})",
                    s.get_ref(),
                    r.quantity.name(),
                    r.quantity.unit()
                ),
            )),
            Some(s) => Ok(Some(*s.get_ref())),
            None => Ok(None),
        };
        let noise_sigma = positive(&r.noise_sigma, "noise_sigma")?;
        let offset_sd = positive(&r.offset_sd, "offset_sd")?;
        sensors.push(Sensor {
            column: r.column.get_ref().clone(),
            quantity: r.quantity,
            place,
            noise_sigma,
            offset_sd,
        });
    }
    let time_column = meas.time_column.get_ref();
    let (file, (times_s, values, lines)) = match tables {
        Some(tables) => {
            let name = meas.file.get_ref();
            let file = PathBuf::from(format!("data[{name:?}]"));
            let Some(table) = tables.get(name) else {
                return Err(src.at(
                    meas.file.span(),
                    &format!("{prefix}measurements.file"),
                    format!(
                        "no table {name:?} in the data (it has: {})",
                        tables.keys().cloned().collect::<Vec<_>>().join(", ")
                    ),
                ));
            };
            let cols = read_table(&file, table, time_column, &sensors)?;
            (file, cols)
        }
        None => {
            let file = dir.join(meas.file.get_ref());
            let cols = read_csv(&file, time_column, &sensors).map_err(|e| match e {
                // A measurements file that cannot be read is bad input: say which key names it.
                IdentifyError::Io { path, source } => src.at(
                    meas.file.span(),
                    "measurements.file",
                    format!("cannot read measurements file {}: {source}", path.display()),
                ),
                other => other,
            })?;
            (file, cols)
        }
    };
    Ok(Experiment {
        scenario: sc.clone(),
        sensors,
        times_s,
        values,
        file,
        lines,
        time_column: meas.time_column.get_ref().clone(),
    })
}

/// Reads the rail profile that the scenario names (`irregularity.file`, relative to the file
/// `named_in` that holds the scenario): a known profile is an input of the experiment.
fn read_profile(sc: &mut Scenario, named_in: &Path) -> Result<(), IdentifyError> {
    let Some(file) = sc.profile_file() else {
        return Ok(());
    };
    let p = named_in.parent().unwrap_or(Path::new("")).join(file);
    let bytes = std::fs::read(&p).map_err(|e| {
        IdentifyError::bad(
            named_in,
            "scenario.irregularity.file",
            format!("cannot read the rail profile {}: {e}", p.display()),
        )
    })?;
    sc.set_profile_csv(&bytes, &p.display().to_string())
        .map_err(|source| IdentifyError::BadScenario {
            path: named_in.to_path_buf(),
            context: "scenario.irregularity.file".into(),
            source,
        })
}

/// Times, values per sensor, and the file's line of each sample (none for a table).
type CsvColumns = (Vec<f64>, Vec<Vec<f64>>, Vec<u64>);

/// Measurements in memory (see [`ExperimentSet::parse_with_tables`]): by table name, the
/// table's columns, each a name and its values (NaN: a missing value).
pub type Tables = std::collections::BTreeMap<String, Vec<(String, Vec<f64>)>>;

/// The time column and the sensor columns of a table, checked like those of a CSV file.
fn read_table(
    path: &Path,
    table: &[(String, Vec<f64>)],
    time_column: &str,
    sensors: &[Sensor],
) -> Result<CsvColumns, IdentifyError> {
    let find = |name: &str| {
        table
            .iter()
            .find(|(c, _)| c == name)
            .map(|(_, v)| v)
            .ok_or_else(|| {
                IdentifyError::bad(
                    path,
                    format!("column '{name}'"),
                    format!(
                        "missing column '{name}' (the table has: {})",
                        table
                            .iter()
                            .map(|(c, _)| c.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })
    };
    let times = find(time_column)?;
    if times.is_empty() {
        return Err(IdentifyError::bad(
            path,
            format!("column '{time_column}'"),
            "no measurement rows",
        ));
    }
    for (i, w) in times.windows(2).enumerate() {
        if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
            return Err(IdentifyError::bad(
                path,
                format!("row {}, column '{time_column}'", i + 1),
                format!(
                    "time {} s is not after {} s at row {i}: time must be strictly increasing and finite",
                    w[1], w[0]
                ),
            ));
        }
    }
    if !times[0].is_finite() {
        return Err(IdentifyError::bad(
            path,
            format!("row 0, column '{time_column}'"),
            format!("time {} s: allowed a finite number", times[0]),
        ));
    }
    let mut values = Vec::with_capacity(sensors.len());
    for s in sensors {
        let v = find(&s.column)?;
        if v.len() != times.len() {
            return Err(IdentifyError::bad(
                path,
                format!("column '{}'", s.column),
                format!(
                    "{} values for {} times (column '{time_column}'): every column needs one value per time",
                    v.len(),
                    times.len()
                ),
            ));
        }
        if let Some(i) = v.iter().position(|x| x.is_infinite()) {
            return Err(IdentifyError::bad(
                path,
                format!("row {i}, column '{}'", s.column),
                format!(
                    "{} is not a measurement: allowed a finite number (NaN: missing)",
                    v[i]
                ),
            ));
        }
        values.push(v.clone());
    }
    Ok((times.clone(), values, Vec::new()))
}

/// Reads the time column and the sensor columns of a measurement CSV.
fn read_csv(
    path: &Path,
    time_column: &str,
    sensors: &[Sensor],
) -> Result<CsvColumns, IdentifyError> {
    let file = std::fs::File::open(path).map_err(|source| IdentifyError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut rd = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(std::io::BufReader::new(file));
    let csv_err = |e: csv::Error| {
        let loc = e
            .position()
            .map_or("CSV".to_string(), |p| format!("line {}", p.line()));
        IdentifyError::bad(path, loc, e.to_string())
    };
    let headers = rd.headers().map_err(csv_err)?.clone();
    if headers.iter().all(str::is_empty) {
        return Err(IdentifyError::bad(
            path,
            "line 1",
            format!(
                "the file is empty: expected a header line with the time column '{time_column}' and the sensor columns ({}), then one row per sample",
                sensors.iter().map(|s| s.column.as_str()).collect::<Vec<_>>().join(", ")
            ),
        ));
    }
    let find = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            IdentifyError::bad(
                path,
                format!("line 1, column '{name}'"),
                format!(
                    "missing column '{name}' (the header has: {})",
                    headers.iter().collect::<Vec<_>>().join(", ")
                ),
            )
        })
    };
    let t_col = find(time_column)?;
    let cols: Vec<usize> = sensors
        .iter()
        .map(|s| find(&s.column))
        .collect::<Result<_, _>>()?;
    let mut times: Vec<f64> = Vec::new();
    let mut lines: Vec<u64> = Vec::new();
    let mut values = vec![Vec::new(); sensors.len()];
    let mut prev_line = 0;
    for rec in rd.records() {
        let rec = rec.map_err(csv_err)?;
        let line = rec.position().map_or(0, |p| p.line());
        let cell = |c: usize, name: &str, missing_ok: bool| -> Result<f64, IdentifyError> {
            let txt = rec.get(c).unwrap_or("");
            if missing_ok && (txt.is_empty() || txt.eq_ignore_ascii_case("nan")) {
                return Ok(f64::NAN);
            }
            let v: f64 = txt.parse().map_err(|_| {
                IdentifyError::bad(
                    path,
                    format!("line {line}, column '{name}'"),
                    format!("'{txt}' is not a number"),
                )
            })?;
            if !v.is_finite() {
                return Err(IdentifyError::bad(
                    path,
                    format!("line {line}, column '{name}'"),
                    format!("{txt} is not a measurement: allowed a finite number"),
                ));
            }
            Ok(v)
        };
        let t = cell(t_col, time_column, false)?;
        if let Some(&tp) = times.last() {
            if t <= tp {
                return Err(IdentifyError::bad(
                    path,
                    format!("line {line}, column '{time_column}'"),
                    format!("time {t} s is not after {tp} s at line {prev_line}: time must be strictly increasing"),
                ));
            }
        }
        lines.push(line);
        times.push(t);
        for ((v, &c), s) in values.iter_mut().zip(&cols).zip(sensors) {
            v.push(cell(c, &s.column, true)?);
        }
        prev_line = line;
    }
    if times.is_empty() {
        return Err(IdentifyError::bad(path, "line 2", "no measurement rows"));
    }
    Ok((times, values, lines))
}

/// What the clean methods (sparse, full) need: every sample inside the run, no value
/// missing. The field method fits the overlap and masks missing values instead.
fn check_clean(e: &Experiment) -> Result<(), IdentifyError> {
    let duration_s = e.scenario.run.n_steps() as f64 * e.scenario.run.dt_s;
    // a file's line, or a table's row (tables have no lines)
    let line = |i: usize| match e.lines.get(i) {
        Some(l) => format!("line {l}"),
        None => format!("row {i}"),
    };
    for (i, &t) in e.times_s.iter().enumerate() {
        if t < 0.0 || t > duration_s * (1.0 + 1e-12) {
            return Err(IdentifyError::bad(
                &e.file,
                format!("{}, column '{}'", line(i), e.time_column),
                format!("time {t} s is outside the run, 0 <= t <= {duration_s} s (run.distance_m / speed); method = \"field\" fits the overlap"),
            ));
        }
    }
    for (s, v) in e.sensors.iter().zip(&e.values) {
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(IdentifyError::bad(
                &e.file,
                format!("{}, column '{}'", line(i), s.column),
                "a missing value (NaN or empty) is not a measurement: allowed a finite number; method = \"field\" masks missing values",
            ));
        }
    }
    Ok(())
}
