//! The vertical rail profile (irregularity) that the wheels roll over.
//!
//! A profile is given in the scenario's `[irregularity]` table, either as points (`x_m`,
//! `z_m`, downward positive: `z > 0` is a dip; read from a CSV file by the scenario's loader,
//! the model itself reads no files) or generated from a standard spectrum. Both end up as a
//! [`RailProfile`]: linear interpolation between increasing positions, zero outside them.
//!
//! # Reading given points
//!
//! Given points are read linearly between them (`interpolation = "linear"`, the default) or
//! through the natural cubic spline that passes through them (`interpolation = "cubic"`).
//! A measured profile sampled every 0.25 m and read linearly has a kink at each point: its
//! curvature, which the wheel's acceleration and the contact force feel, is twice the true
//! one's RMS on a metro line's profile. The spline is continuous in slope and curvature.
//! With second derivatives `M_i` at the points (`M_0 = M_n = 0`), spacings
//! `h_i = x_{i+1} - x_i` and slopes `d_i = (z_{i+1} - z_i) / h_i`, the `M_i` solve the
//! symmetric tridiagonal system
//! `h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1})`, and on
//! `[x_i, x_{i+1}]`, with `t = (x - x_i) / h_i`,
//! `z(x) = (1 - t) z_i + t z_{i+1} - h_i^2 t (1 - t) ((2 - t) M_i + (1 + t) M_{i+1}) / 6`
//! (de Boor, *A Practical Guide to Splines*, ch. IV). The spline is sampled
//! [`SPLINE_SAMPLES_PER_INTERVAL`] times per interval and read linearly between the samples
//! (a wave four intervals long loses at most 0.08 % of its amplitude).
//!
//! # Generated profiles
//!
//! `z(x) = s * sum_{k=1..N} sqrt(2 S(Omega_k) dOmega) cos(Omega_k x + phi_k)` with
//! `Omega_k = Omega_min + (k - 1/2) dOmega`, `dOmega = (Omega_max - Omega_min) / N`,
//! `Omega_min = 2 pi / wavelength_max_m`, `Omega_max = 2 pi / wavelength_min_m` (rad/m),
//! `s = amplitude_scale`, `N = harmonics`, and phases `phi_k` uniform in `[0, 2 pi)` from a
//! SplitMix64 generator seeded with `seed` (so a seed gives the same profile on every
//! machine). `S` is a one-sided PSD in m^2/(rad/m) of the spatial frequency `Omega` (rad/m):
//! each harmonic carries the variance `S(Omega_k) dOmega` of its band. The profile is
//! evaluated on a grid of spacing `wavelength_min_m / 64` over the rail and interpolated
//! linearly like a measured one (the shortest wave loses at most `(2 pi / 64)^2 / 12 = 0.08 %`
//! of its amplitude).
//!
//! The spectra (see [`Spectrum`]):
//! - German track spectra (low and high disturbance):
//!   `S(Omega) = A_v Omega_c^2 / ((Omega^2 + Omega_r^2) (Omega^2 + Omega_c^2))`,
//!   `Omega_c = 0.8246 rad/m`, `Omega_r = 0.0206 rad/m`, `A_v = 4.032e-7` (low) or
//!   `1.080e-6` (high) m^2 rad/m.
//! - FRA (US Federal Railroad Administration) track classes 4 to 6:
//!   `S(Omega) = k A_v Omega_c^2 / (Omega^2 (Omega^2 + Omega_c^2))`, `k = 0.25`,
//!   `Omega_c = 0.8245 rad/m`, `A_v = 0.5376`, `0.2095`, `0.0339` cm^2 rad/m for classes 4, 5,
//!   6 (`0.5376e-4` .. m^2 rad/m).
//!
//! Sources: X. Lei, *High Speed Railway Track Dynamics*, Springer 2017, ch. 5 "Track
//! Irregularity Power Spectrum and Numerical Simulation"; W. Zhai, *Vehicle-Track Coupled
//! Dynamics*, Springer 2020, ch. 3 (track irregularity spectra); the FRA classes from FRA,
//! *Statistical Representations of Track Geometry* (1980). docs/model.md gives the same.

use serde::{Deserialize, Serialize};

use crate::error::ModelError;

/// A standard spectrum of the vertical profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Spectrum {
    /// German track spectrum, low disturbance (A_v = 4.032e-7 m^2 rad/m).
    #[serde(rename = "german-low")]
    GermanLow,
    /// German track spectrum, high disturbance (A_v = 1.080e-6 m^2 rad/m).
    #[serde(rename = "german-high")]
    GermanHigh,
    /// FRA class 4 (A_v = 0.5376 cm^2 rad/m).
    #[serde(rename = "fra-4")]
    Fra4,
    /// FRA class 5 (A_v = 0.2095 cm^2 rad/m).
    #[serde(rename = "fra-5")]
    Fra5,
    /// FRA class 6 (A_v = 0.0339 cm^2 rad/m).
    #[serde(rename = "fra-6")]
    Fra6,
}

impl Spectrum {
    /// Every spectrum with its name in scenario files and on command lines.
    pub const ALL: [(Spectrum, &'static str); 5] = [
        (Spectrum::GermanLow, "german-low"),
        (Spectrum::GermanHigh, "german-high"),
        (Spectrum::Fra4, "fra-4"),
        (Spectrum::Fra5, "fra-5"),
        (Spectrum::Fra6, "fra-6"),
    ];
}

impl std::str::FromStr for Spectrum {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Spectrum::ALL
            .iter()
            .find(|(_, n)| *n == s)
            .map(|(sp, _)| *sp)
            .ok_or_else(|| {
                let names: Vec<&str> = Spectrum::ALL.iter().map(|(_, n)| *n).collect();
                format!("unknown spectrum {s:?}: allowed are {}", names.join(", "))
            })
    }
}

/// `Omega_c` of the German spectra, rad/m.
pub const GERMAN_OMEGA_C_RAD_PER_M: f64 = 0.8246;
/// `Omega_r` of the German spectra, rad/m.
pub const GERMAN_OMEGA_R_RAD_PER_M: f64 = 0.0206;
/// `Omega_c` of the FRA spectra, rad/m.
pub const FRA_OMEGA_C_RAD_PER_M: f64 = 0.8245;
/// The factor `k` of the FRA spectra, dimensionless.
pub const FRA_K: f64 = 0.25;

impl Spectrum {
    /// The roughness coefficient `A_v`, m^2 rad/m.
    pub fn a_v_m2_rad_per_m(self) -> f64 {
        match self {
            Spectrum::GermanLow => 4.032e-7,
            Spectrum::GermanHigh => 1.080e-6,
            // cm^2 rad/m -> m^2 rad/m
            Spectrum::Fra4 => 0.5376e-4,
            Spectrum::Fra5 => 0.2095e-4,
            Spectrum::Fra6 => 0.0339e-4,
        }
    }

    /// One-sided PSD of the vertical profile at the spatial frequency `omega` (rad/m),
    /// m^2/(rad/m).
    pub fn psd_m2_per_rad_per_m(self, omega: f64) -> f64 {
        let a = self.a_v_m2_rad_per_m();
        let w2 = omega * omega;
        match self {
            Spectrum::GermanLow | Spectrum::GermanHigh => {
                let (c, r) = (GERMAN_OMEGA_C_RAD_PER_M, GERMAN_OMEGA_R_RAD_PER_M);
                a * c * c / ((w2 + r * r) * (w2 + c * c))
            }
            Spectrum::Fra4 | Spectrum::Fra5 | Spectrum::Fra6 => {
                let c = FRA_OMEGA_C_RAD_PER_M;
                FRA_K * a * c * c / (w2 * (w2 + c * c))
            }
        }
    }
}

/// How given points are read between them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Interpolation {
    /// Straight lines between the points (the default).
    #[default]
    #[serde(rename = "linear")]
    Linear,
    /// The natural cubic spline through the points (continuous slope and curvature).
    #[serde(rename = "cubic")]
    Cubic,
}

impl Interpolation {
    fn is_linear(&self) -> bool {
        *self == Interpolation::Linear
    }
}

impl std::str::FromStr for Interpolation {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "linear" => Ok(Interpolation::Linear),
            "cubic" => Ok(Interpolation::Cubic),
            _ => Err(format!(
                "unknown interpolation {s:?}: allowed are linear, cubic"
            )),
        }
    }
}

/// How many samples per interval of given points a cubic spline is read at, dimensionless.
/// The samples are read linearly, like a generated profile's grid: a wave `L` intervals long
/// loses at most `(2 pi / (16 L))^2 / 12` of its amplitude (0.08 % for `L = 4`, a 1 m wave
/// of points every 0.25 m).
pub const SPLINE_SAMPLES_PER_INTERVAL: usize = 16;

/// The scenario's `[irregularity]` table: where the vertical rail profile comes from.
/// Exactly one of `file`, `points` and `spectrum`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IrregularityParams {
    /// A CSV file with the header `x_m,z_m` (m, m downward positive), relative to the file
    /// that names it. The model reads no files: the scenario's loader (CLI, identify, FMU)
    /// reads it and replaces it by `points` ([`crate::Scenario::set_profile_csv`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// The profile as `[x_m, z_m]` points, x strictly increasing (m), z downward positive (m).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub points: Vec<[f64; 2]>,
    /// A standard spectrum to generate the profile from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spectrum: Option<Spectrum>,
    /// Seed of the random phases of a generated profile.
    pub seed: u64,
    /// Shortest wavelength of a generated profile, m.
    pub wavelength_min_m: f64,
    /// Longest wavelength of a generated profile, m.
    pub wavelength_max_m: f64,
    /// Number of harmonics of a generated profile.
    pub harmonics: u32,
    /// Factor on the profile (generated or given), dimensionless.
    pub amplitude_scale: f64,
    /// How given points (`file`, `points`) are read between them: `linear` (the default)
    /// or `cubic` (the natural cubic spline through them).
    #[serde(skip_serializing_if = "Interpolation::is_linear")]
    pub interpolation: Interpolation,
}

impl Default for IrregularityParams {
    fn default() -> Self {
        Self {
            file: None,
            points: Vec::new(),
            spectrum: None,
            seed: 1,
            wavelength_min_m: 1.0,
            wavelength_max_m: 80.0,
            harmonics: 1000,
            amplitude_scale: 1.0,
            interpolation: Interpolation::Linear,
        }
    }
}

/// Largest number of harmonics of a generated profile.
pub const MAX_HARMONICS: u32 = 100_000;

impl IrregularityParams {
    /// Checks the keys; errors name `irregularity.<key>`.
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |key: &str, value: String, allowed: &str| ModelError::InvalidParameter {
            key: format!("irregularity.{key}"),
            value,
            allowed: allowed.into(),
        };
        if let Some(f) = &self.file {
            return Err(bad(
                "file",
                f.clone(),
                "a file read by the scenario's loader (railtwin simulate/synth/identify, the FMU): \
                 the model reads no files; give `points` to pass a profile directly",
            ));
        }
        let given = usize::from(!self.points.is_empty()) + usize::from(self.spectrum.is_some());
        if given != 1 {
            return Err(bad(
                "spectrum",
                format!("{given} profile sources"),
                "exactly one of file, points and spectrum",
            ));
        }
        let s = self.amplitude_scale;
        if !(s.is_finite() && s >= 0.0) {
            return Err(bad(
                "amplitude_scale",
                format!("{s}"),
                "a finite number >= 0",
            ));
        }
        if !self.points.is_empty() {
            check_points(&self.points, |i, what| {
                bad(&format!("points[{i}]"), what.0, what.1)
            })?;
        }
        if self.spectrum.is_some() && !self.interpolation.is_linear() {
            return Err(bad(
                "interpolation",
                "\"cubic\"".into(),
                "\"linear\" with a spectrum (a generated profile is sampled finely; the \
                 spline reads given points)",
            ));
        }
        if self.spectrum.is_some() {
            let (lo, hi) = (self.wavelength_min_m, self.wavelength_max_m);
            if !(lo.is_finite() && lo >= 0.01) {
                return Err(bad(
                    "wavelength_min_m",
                    format!("{lo}"),
                    "a finite number >= 0.01 m",
                ));
            }
            if !(hi.is_finite() && hi > lo) {
                return Err(bad(
                    "wavelength_max_m",
                    format!("{hi}"),
                    "a finite number > wavelength_min_m",
                ));
            }
            if !(1..=MAX_HARMONICS).contains(&self.harmonics) {
                return Err(bad(
                    "harmonics",
                    self.harmonics.to_string(),
                    &format!("an integer from 1 to {MAX_HARMONICS}"),
                ));
            }
        }
        Ok(())
    }

    /// The profile over `[x_start_m, x_end_m]` (the rail). Validate first.
    pub fn profile(&self, x_start_m: f64, x_end_m: f64) -> RailProfile {
        let scale = self.amplitude_scale;
        if let Some(sp) = self.spectrum {
            return generate(sp, self, x_start_m, x_end_m);
        }
        let x_m: Vec<f64> = self.points.iter().map(|p| p[0]).collect();
        let z_m: Vec<f64> = self.points.iter().map(|p| scale * p[1]).collect();
        match self.interpolation {
            Interpolation::Linear => RailProfile { x_m, z_m },
            Interpolation::Cubic => natural_spline_samples(&x_m, &z_m, SPLINE_SAMPLES_PER_INTERVAL),
        }
    }

    /// Replaces the profile by `points`, read linearly (a profile already sampled as the
    /// model reads it: a segment's clip, a shifted or corrected profile).
    pub fn set_linear_points(&mut self, points: Vec<[f64; 2]>) {
        self.points = points;
        self.spectrum = None;
        self.file = None;
        self.amplitude_scale = 1.0;
        self.interpolation = Interpolation::Linear;
    }
}

/// The natural cubic spline through `(xs, zs)` (xs strictly increasing, at least 2 points),
/// sampled `per_interval` times per interval (the points themselves included): see the
/// module's doc for the equations.
fn natural_spline_samples(xs: &[f64], zs: &[f64], per_interval: usize) -> RailProfile {
    let n = xs.len();
    let mut m = vec![0.0; n];
    if n > 2 {
        // the interior second derivatives M_1 .. M_{n-2}: symmetric positive definite
        // (diagonally dominant) tridiagonal system
        let h: Vec<f64> = xs.windows(2).map(|w| w[1] - w[0]).collect();
        let d: Vec<f64> = (0..n - 1).map(|i| (zs[i + 1] - zs[i]) / h[i]).collect();
        let mut a = crate::banded::SymBanded::zeros(n - 2);
        for k in 0..n - 2 {
            // row k is the equation of point i = k + 1
            a.add(k, k, 2.0 * (h[k] + h[k + 1]));
            if k > 0 {
                a.add(k, k - 1, h[k]);
            }
        }
        let mut rhs: Vec<f64> = d.windows(2).map(|w| 6.0 * (w[1] - w[0])).collect();
        // a strictly diagonally dominant matrix with a positive diagonal is positive
        // definite: the factor exists for any strictly increasing xs
        if let Some(f) = a.factor() {
            f.solve_in_place(&mut rhs);
            m[1..n - 1].copy_from_slice(&rhs);
        }
    }
    let per = per_interval.max(1);
    let mut x_m = Vec::with_capacity((n - 1) * per + 1);
    let mut z_m = Vec::with_capacity((n - 1) * per + 1);
    for i in 0..n - 1 {
        let hi = xs[i + 1] - xs[i];
        for s in 0..per {
            let t = s as f64 / per as f64;
            let lin = (1.0 - t) * zs[i] + t * zs[i + 1];
            let bend = hi * hi * t * (1.0 - t) * ((2.0 - t) * m[i] + (1.0 + t) * m[i + 1]) / 6.0;
            x_m.push(xs[i] + t * hi);
            z_m.push(lin - bend);
        }
    }
    x_m.push(xs[n - 1]);
    z_m.push(zs[n - 1]);
    RailProfile { x_m, z_m }
}

/// Checks increasing finite x and finite z; `err(i, (value, allowed))` builds the error.
/// The largest rail profile depth accepted, m: measured vertical irregularities of track in
/// service are millimetres to a few centimetres; a profile beyond 5 cm is almost always one
/// given in millimetres where metres are meant.
pub const MAX_PROFILE_DEPTH_M: f64 = 0.05;

fn check_points(
    points: &[[f64; 2]],
    err: impl Fn(usize, (String, &str)) -> ModelError,
) -> Result<(), ModelError> {
    if points.len() < 2 {
        return Err(err(
            0,
            (format!("{} points", points.len()), "at least 2 points"),
        ));
    }
    for (i, p) in points.iter().enumerate() {
        if !p[0].is_finite() || !p[1].is_finite() {
            return Err(err(i, (format!("{p:?}"), "finite x_m and z_m")));
        }
        if i > 0 && p[0] <= points[i - 1][0] {
            return Err(err(
                i,
                (
                    format!("x_m = {} after {}", p[0], points[i - 1][0]),
                    "x_m strictly increasing",
                ),
            ));
        }
    }
    // The order first (a list out of order is the first thing to mend), then the depth.
    for (i, p) in points.iter().enumerate() {
        if p[1].abs() > MAX_PROFILE_DEPTH_M {
            return Err(err(
                i,
                (
                    format!("z_m = {}", p[1]),
                    "|z_m| <= 0.05 m (profiles are in metres: 1 mm = 0.001)",
                ),
            ));
        }
    }
    Ok(())
}

/// Parses a profile CSV (header `x_m,z_m`, one point a row; spaces around values allowed).
/// Errors name `source`, the line and the column: a missing or wrong header, a row of the
/// wrong length, a value that is not a finite number, an x not above the one before, fewer
/// than two rows.
pub fn parse_profile_csv(text: &[u8], source: &str) -> Result<Vec<[f64; 2]>, ModelError> {
    let bad = |line: u64, message: String| ModelError::BadProfile {
        file: source.to_string(),
        line,
        message,
    };
    let mut rd = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(text);
    let headers = rd.headers().map_err(|e| bad(1, e.to_string()))?.clone();
    let names: Vec<&str> = headers.iter().collect();
    if names != ["x_m", "z_m"] {
        return Err(bad(
            1,
            format!("header is {names:?}: expected exactly the columns x_m,z_m"),
        ));
    }
    let mut points: Vec<[f64; 2]> = Vec::new();
    for rec in rd.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            bad(line, e.to_string())
        })?;
        let line = rec.position().map_or(0, |p| p.line());
        if rec.len() != 2 {
            return Err(bad(
                line,
                format!("{} fields: expected 2 (x_m,z_m)", rec.len()),
            ));
        }
        let mut p = [0.0; 2];
        for (c, name) in ["x_m", "z_m"].iter().enumerate() {
            let s = &rec[c];
            p[c] = match s.parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => {
                    return Err(bad(
                        line,
                        format!("column {} ({name}): {s:?} is not a finite number", c + 1),
                    ))
                }
            };
        }
        if p[1].abs() > MAX_PROFILE_DEPTH_M {
            return Err(bad(
                line,
                format!(
                    "column 2 (z_m): {} m is deeper than any track's profile: allowed |z_m| <= {MAX_PROFILE_DEPTH_M} m (profiles are in metres: 1 mm = 0.001)",
                    p[1]
                ),
            ));
        }
        if let Some(prev) = points.last() {
            if p[0] <= prev[0] {
                return Err(bad(
                    line,
                    format!(
                        "column 1 (x_m): {} is not above the previous x_m = {} (x must increase)",
                        p[0], prev[0]
                    ),
                ));
            }
        }
        points.push(p);
    }
    if points.len() < 2 {
        return Err(bad(
            1,
            format!("{} data rows: a profile needs at least 2", points.len()),
        ));
    }
    Ok(points)
}

/// A vertical rail profile: linear interpolation between points, zero outside them.
#[derive(Debug, Clone, PartialEq)]
pub struct RailProfile {
    /// Positions, m, strictly increasing.
    pub x_m: Vec<f64>,
    /// Profile at the positions, m (downward positive).
    pub z_m: Vec<f64>,
}

impl RailProfile {
    /// The profile at `x` (m), m.
    #[inline]
    pub fn at(&self, x: f64) -> f64 {
        let (xs, zs) = (&self.x_m, &self.z_m);
        let n = xs.len();
        if n == 0 || !(x >= xs[0] && x <= xs[n - 1]) {
            return 0.0;
        }
        // first index with xs[i] > x, in 1..=n
        let i = xs.partition_point(|&xi| xi <= x).clamp(1, n - 1);
        let (x0, x1) = (xs[i - 1], xs[i]);
        let w = (x - x0) / (x1 - x0);
        zs[i - 1] + w * (zs[i] - zs[i - 1])
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): a small portable generator, so a seed gives the
/// same phases everywhere.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// The harmonics `(Omega_k rad/m, amplitude m, phase rad)` of a generated profile.
pub fn harmonics(sp: Spectrum, p: &IrregularityParams) -> Vec<(f64, f64, f64)> {
    let tau = std::f64::consts::TAU;
    let (w_lo, w_hi) = (tau / p.wavelength_max_m, tau / p.wavelength_min_m);
    let n = p.harmonics.max(1);
    let dw = (w_hi - w_lo) / f64::from(n);
    let mut rng = SplitMix64(p.seed);
    (0..n)
        .map(|k| {
            let w = w_lo + (f64::from(k) + 0.5) * dw;
            let a = p.amplitude_scale * (2.0 * sp.psd_m2_per_rad_per_m(w) * dw).sqrt();
            (w, a, tau * rng.next_f64())
        })
        .collect()
}

/// [`generate_uncached`], remembered: a fit runs the same scenario hundreds of times, and
/// each run would otherwise sum every harmonic at every point of its rail again. The last
/// [`PROFILE_CACHE_ENTRIES`] profiles are kept, keyed by every input bit for bit, so a
/// remembered profile is the one the sum gives.
fn generate(sp: Spectrum, p: &IrregularityParams, x0: f64, x1: f64) -> RailProfile {
    use std::sync::{Arc, Mutex};
    type Key = (Spectrum, u64, [u64; 5], u32);
    static CACHE: Mutex<Vec<(Key, Arc<RailProfile>)>> = Mutex::new(Vec::new());
    let key: Key = (
        sp,
        p.seed,
        [
            p.wavelength_min_m.to_bits(),
            p.wavelength_max_m.to_bits(),
            p.amplitude_scale.to_bits(),
            x0.to_bits(),
            x1.to_bits(),
        ],
        p.harmonics,
    );
    // a poisoned lock (a panic elsewhere while it was held) only costs the memo
    if let Ok(cache) = CACHE.lock() {
        if let Some((_, prof)) = cache.iter().find(|(k, _)| *k == key) {
            return RailProfile::clone(prof);
        }
    }
    let prof = Arc::new(generate_uncached(sp, p, x0, x1));
    if let Ok(mut cache) = CACHE.lock() {
        if cache.len() >= PROFILE_CACHE_ENTRIES {
            cache.remove(0);
        }
        cache.push((key, Arc::clone(&prof)));
    }
    Arc::unwrap_or_clone(prof)
}

/// How many generated profiles [`generate`] remembers (a line fit's segments on every core).
const PROFILE_CACHE_ENTRIES: usize = 16;

fn generate_uncached(sp: Spectrum, p: &IrregularityParams, x0: f64, x1: f64) -> RailProfile {
    let h = harmonics(sp, p);
    let dx = p.wavelength_min_m / 64.0;
    let n = ((x1 - x0) / dx).ceil().max(1.0) as usize;
    let x_m: Vec<f64> = (0..=n)
        .map(|i| x0 + (x1 - x0) * i as f64 / n as f64)
        .collect();
    let z_m = x_m
        .iter()
        .map(|&x| h.iter().map(|&(w, a, ph)| a * (w * x + ph).cos()).sum())
        .collect();
    RailProfile { x_m, z_m }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_is_linear_and_zero_outside() {
        let p = RailProfile {
            x_m: vec![0.0, 1.0, 3.0],
            z_m: vec![1.0, 3.0, -1.0],
        };
        assert_eq!(p.at(-0.1), 0.0);
        assert_eq!(p.at(3.1), 0.0);
        assert_eq!(p.at(0.0), 1.0);
        assert_eq!(p.at(0.5), 2.0);
        assert_eq!(p.at(1.0), 3.0);
        assert_eq!(p.at(2.0), 1.0);
        assert_eq!(p.at(3.0), -1.0);
    }

    /// The cubic reading of points against the function they sample: `sin(k x)` on a
    /// whole number of half waves (its curvature is zero at both ends, as the natural
    /// spline's is), at unevenly spaced points. The spline's error is bounded by
    /// `5/384 h^4 max|z''''|` (Hall & Meyer 1976, for a spline whose end conditions the
    /// function meets), the linear reading of its samples adds at most `(h/16)^2 k^2 / 8`;
    /// the points' linear reading is off by up to `h^2 k^2 / 8`, tens of times more.
    #[test]
    fn a_cubic_reading_of_points_follows_the_function_they_sample() {
        let k = std::f64::consts::PI; // a 2 m wave
        let (x0, x1) = (0.0, 6.0);
        // points about every 0.25 m, moved by up to +- 0.05 m (none at the ends)
        let mut xs = vec![x0];
        let mut i = 1;
        while 0.25 * f64::from(i) < x1 - 0.2 {
            let jitter = 0.05 * (1.7 * f64::from(i)).sin();
            xs.push(0.25 * f64::from(i) + jitter);
            i += 1;
        }
        xs.push(x1);
        let h_max = xs.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let amp = 1e-3;
        let z = |x: f64| amp * (k * x).sin();
        let mut p = IrregularityParams {
            points: xs.iter().map(|&x| [x, z(x)]).collect(),
            interpolation: Interpolation::Cubic,
            ..Default::default()
        };
        p.validate().unwrap();
        let cubic = p.profile(x0, x1);
        p.interpolation = Interpolation::Linear;
        let linear = p.profile(x0, x1);
        let bound =
            amp * (5.0 / 384.0 * h_max.powi(4) * k.powi(4) + (h_max / 16.0).powi(2) * k * k / 8.0);
        let (mut err_c, mut err_l) = (0.0_f64, 0.0_f64);
        for j in 0..=6_000 {
            let x = x0 + (x1 - x0) * f64::from(j) / 6_000.0;
            err_c = err_c.max((cubic.at(x) - z(x)).abs());
            err_l = err_l.max((linear.at(x) - z(x)).abs());
        }
        assert!(err_c <= bound, "cubic error {err_c:e} > bound {bound:e}");
        assert!(err_l > 20.0 * err_c, "linear {err_l:e}, cubic {err_c:e}");
        // the spline passes through every point (to the rounding of the linear reading)
        for &x in &xs {
            assert!((cubic.at(x) - z(x)).abs() <= 1e-15 * amp, "at x = {x}");
        }
        // two points: the spline is the straight line
        let two = IrregularityParams {
            points: vec![[0.0, 1e-3], [2.0, -1e-3]],
            interpolation: Interpolation::Cubic,
            ..Default::default()
        }
        .profile(0.0, 2.0);
        assert!((two.at(0.5) - 0.5e-3).abs() < 1e-18, "{}", two.at(0.5));
    }

    /// `cubic` reads given points; with a spectrum it is an error naming the key. The
    /// default is not written out (a scenario without it serializes as before).
    #[test]
    fn interpolation_is_checked_and_its_default_not_written() {
        let p = IrregularityParams {
            spectrum: Some(Spectrum::GermanLow),
            interpolation: Interpolation::Cubic,
            ..Default::default()
        };
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("irregularity.interpolation"), "{e}");
        let lin = IrregularityParams {
            points: vec![[0.0, 0.0], [1.0, 1e-3]],
            ..Default::default()
        };
        let text = toml::to_string(&lin).unwrap();
        assert!(!text.contains("interpolation"), "{text}");
        let cubic = IrregularityParams {
            interpolation: Interpolation::Cubic,
            ..lin
        };
        let text = toml::to_string(&cubic).unwrap();
        assert!(text.contains("interpolation = \"cubic\""), "{text}");
        let back: IrregularityParams = toml::from_str(&text).unwrap();
        assert_eq!(back, cubic);
        let bad = toml::from_str::<IrregularityParams>("interpolation = \"spline\"");
        let e = bad.unwrap_err().to_string();
        assert!(e.contains("spline") && e.contains("cubic"), "{e}");
    }

    #[test]
    fn csv_errors_name_source_line_and_column() {
        let e = parse_profile_csv(b"x_m,z_m\n0,0\n1,abc\n", "p.csv").unwrap_err();
        let s = e.to_string();
        assert!(
            s.contains("p.csv") && s.contains("line 3") && s.contains("z_m"),
            "{s}"
        );
        let e = parse_profile_csv(b"x_m,z_m\n0,0\n1,0\n1,0\n", "p.csv").unwrap_err();
        assert!(e.to_string().contains("line 4"), "{e}");
        let e = parse_profile_csv(b"x_m,z_m\n0,0\n1,inf\n", "p.csv").unwrap_err();
        assert!(e.to_string().contains("line 3"), "{e}");
        let e = parse_profile_csv(b"x,z\n0,0\n1,0\n", "p.csv").unwrap_err();
        assert!(e.to_string().contains("line 1"), "{e}");
        let e = parse_profile_csv(b"x_m,z_m\n0,0\n1,0,2\n", "p.csv").unwrap_err();
        assert!(e.to_string().contains("line 3"), "{e}");
        let ok = parse_profile_csv(b"x_m, z_m\n0, 1e-3\n2.5,-2e-3\n", "p.csv").unwrap();
        assert_eq!(ok, vec![[0.0, 1e-3], [2.5, -2e-3]]);
    }

    /// The variance of a generated profile is the integral of its PSD over the band (each
    /// harmonic carries `S dOmega`), computed here by an independent quadrature (Simpson)
    /// and compared with the profile's mean square over a long stretch.
    #[test]
    fn generated_variance_matches_the_spectrum() {
        for sp in [Spectrum::GermanLow, Spectrum::Fra5] {
            let p = IrregularityParams {
                spectrum: Some(sp),
                wavelength_min_m: 1.0,
                wavelength_max_m: 30.0,
                harmonics: 200,
                seed: 7,
                ..Default::default()
            };
            let tau = std::f64::consts::TAU;
            let (a, b) = (tau / 30.0, tau / 1.0);
            let n = 20_000;
            let hq = (b - a) / n as f64;
            let mut integral = 0.0;
            for i in 0..=n {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                integral += w * sp.psd_m2_per_rad_per_m(a + i as f64 * hq);
            }
            integral *= hq / 3.0;
            // mean square over 2 km: the cross terms of the harmonics average out over
            // lengths much longer than 2 pi / dOmega = 209 m
            let prof = p.profile(0.0, 2_000.0);
            let ms: f64 = prof.z_m.iter().map(|z| z * z).sum::<f64>() / prof.z_m.len() as f64;
            let rel = (ms - integral).abs() / integral;
            assert!(
                rel < 0.05,
                "{sp:?}: mean square {ms:e}, integral {integral:e}"
            );
        }
    }

    #[test]
    fn a_seed_gives_the_same_profile_and_another_a_different_one() {
        let p = IrregularityParams {
            spectrum: Some(Spectrum::GermanHigh),
            ..Default::default()
        };
        let a = p.profile(0.0, 10.0);
        assert_eq!(a, p.profile(0.0, 10.0));
        // the remembered profile is the sum's, bit for bit
        assert_eq!(a, generate_uncached(p.spectrum.unwrap(), &p, 0.0, 10.0));
        let q = IrregularityParams { seed: 2, ..p };
        assert_ne!(a, q.profile(0.0, 10.0));
    }
}
