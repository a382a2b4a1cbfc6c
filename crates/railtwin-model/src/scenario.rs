//! The scenario: every input of a run, with the paper's values as defaults.
//!
//! This is the one place where the defaults live. Every key carries its unit in its name.
//! The defaults reproduce the paper's Case two (gamma = 1 at 80 km/h, Wang, Mao & Hu 2015,
//! Section 5) on the paper's mesh: an empty scenario file is that case.
//!
//! Sources: Table 1 (vehicle), Table 2 (track), Eq. 11 (Hertz constant), Section 5 (speed,
//! failed-fastener position), `docs/model.md` (track extents, gravity, time step).

use serde::{Deserialize, Serialize};

use crate::error::ModelError;
use crate::irregularity::IrregularityParams;

/// A complete run description. `Default` is the paper's gamma = 1 case at 80 km/h.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct Scenario {
    pub run: RunParams,
    pub vehicle: VehicleParams,
    pub track: TrackParams,
    pub contact: ContactParams,
    pub output: OutputParams,
    /// The vertical rail profile; none (the paper's smooth rail) unless given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub irregularity: Option<IrregularityParams>,
}

/// Speed, start, duration and solver settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunParams {
    /// Constant vehicle speed, km/h (paper Section 5: 80 km/h).
    pub speed_kmh: f64,
    /// Position of the leading wheelset at t = 0, m.
    pub x_front_start_m: f64,
    /// Distance travelled by the vehicle during the run, m (paper: 100 m).
    pub distance_m: f64,
    /// Newmark time step, s.
    pub dt_s: f64,
    /// Convergence tolerance of the wheel/rail coupling iteration, m (paper Eq. 21: 1e-6 m).
    pub tolerance_m: f64,
    /// Largest number of coupling iterations in one time step before the run is an error.
    pub max_iterations: u32,
    /// Gravitational acceleration, m/s^2 (docs/model.md: 9.8).
    pub gravity_m_s2: f64,
    /// Solve only a window of rail that moves with the vehicle instead of the whole rail
    /// (the reference). The rail outside the window is held at its last state.
    pub moving_window: bool,
    /// How far the moving window reaches beyond the front and the rear wheelset, m. The
    /// default is the paper's distance from the vehicle to the clamped rail ends (docs/model.md:
    /// at least 20 m, 25 m is safe): the window's edges then act like the paper's rail ends.
    /// The static influence of a wheel load decays as `exp(-beta x)` (`beta ~ 1 /m` with
    /// Table 2), 1.6e-11 at 25 m; what is left is flexural waves reflected at the edges,
    /// as they are at the paper's rail ends.
    pub window_margin_m: f64,
}

impl Default for RunParams {
    fn default() -> Self {
        Self {
            speed_kmh: 80.0,
            x_front_start_m: 0.0,
            distance_m: 100.0,
            dt_s: 1.0e-4,
            tolerance_m: 1.0e-6,
            max_iterations: 50,
            gravity_m_s2: 9.8,
            moving_window: false,
            window_margin_m: 25.0,
        }
    }
}

impl RunParams {
    /// Vehicle speed in m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_kmh / 3.6
    }

    /// Number of full time steps of the run: the duration `distance / speed` in steps of
    /// `dt_s`, rounded up (a duration within 1e-9 of a whole number of steps is not rounded).
    pub fn n_steps(&self) -> u64 {
        let steps = self.distance_m / self.speed_m_s() / self.dt_s;
        (steps - 1e-9).ceil().max(0.0) as u64
    }
}

/// The Zhengzhou metro vehicle of Table 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleParams {
    /// Mass of the car body m_v, kg.
    pub carbody_mass_kg: f64,
    /// Mass of one bogie m_t, kg.
    pub bogie_mass_kg: f64,
    /// Mass of one wheelset m_w, kg.
    pub wheelset_mass_kg: f64,
    /// Pitch moment of inertia of the car body I_v, kg m^2.
    pub carbody_pitch_inertia_kg_m2: f64,
    /// Pitch moment of inertia of one bogie I_t, kg m^2.
    pub bogie_pitch_inertia_kg_m2: f64,
    /// Primary suspension stiffness k_p (per wheelset), N/m.
    pub primary_stiffness_n_per_m: f64,
    /// Secondary suspension stiffness k_s (per bogie), N/m.
    pub secondary_stiffness_n_per_m: f64,
    /// Primary suspension damping c_p (per wheelset), N s/m.
    pub primary_damping_n_s_per_m: f64,
    /// Secondary suspension damping c_s (per bogie), N s/m.
    pub secondary_damping_n_s_per_m: f64,
    /// Half the distance between the two bogie centres l_t, m.
    pub bogie_half_spacing_m: f64,
    /// Half the distance between the two axles of a bogie l_w, m.
    pub axle_half_spacing_m: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        Self {
            carbody_mass_kg: 21800.0,
            bogie_mass_kg: 1300.0,
            wheelset_mass_kg: 900.0,
            carbody_pitch_inertia_kg_m2: 2.5e5,
            bogie_pitch_inertia_kg_m2: 800.0,
            primary_stiffness_n_per_m: 1.4e6,
            secondary_stiffness_n_per_m: 4.8e5,
            primary_damping_n_s_per_m: 3.0e4,
            secondary_damping_n_s_per_m: 1.6e5,
            bogie_half_spacing_m: 6.3,
            axle_half_spacing_m: 1.1,
        }
    }
}

impl VehicleParams {
    /// Offsets of the four wheelsets from the leading one along x, m:
    /// `[0, -2 lw, -2 lt, -2 lt - 2 lw]` (docs/model.md, Conventions).
    pub fn wheelset_offsets_m(&self) -> [f64; 4] {
        let (lt, lw) = (self.bogie_half_spacing_m, self.axle_half_spacing_m);
        [0.0, -2.0 * lw, -2.0 * lt, -2.0 * lt - 2.0 * lw]
    }

    /// Total vehicle mass, kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.carbody_mass_kg + 2.0 * self.bogie_mass_kg + 4.0 * self.wheelset_mass_kg
    }
}

/// The rail and fastener data of Table 2, the rail extents and the mesh.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrackParams {
    /// Position of the rail's first (clamped) end, m. Must lie on the node grid.
    pub x_start_m: f64,
    /// Position of the rail's last (clamped) end, m. Must lie on the node grid.
    pub x_end_m: f64,
    /// Position of one fastener; fasteners sit at `first_fastener_x_m + k * fastener_spacing_m`
    /// for every integer k that keeps them on the rail, m.
    pub first_fastener_x_m: f64,
    /// Beam elements per fastener spacing (1 is the paper's mesh).
    pub elements_per_spacing: u32,
    /// Rail mass per unit length m_r, kg/m.
    pub rail_mass_kg_per_m: f64,
    /// Young's modulus of the rail E_r, Pa.
    pub rail_youngs_modulus_pa: f64,
    /// Second moment of area of the rail I_r, m^4.
    pub rail_second_moment_m4: f64,
    /// Fastener spacing l_s, m.
    pub fastener_spacing_m: f64,
    /// Stiffness of a healthy fastener k_f, N/m.
    pub fastener_stiffness_n_per_m: f64,
    /// Damping of a healthy fastener c_f, N s/m (Table 2 prints N/m: an OCR typo).
    pub fastener_damping_n_s_per_m: f64,
    /// Failed fasteners: position and invalidation factor gamma (Eqs. 18-19).
    pub failed_fasteners: Vec<FailedFastener>,
    /// Fasteners whose stiffness differs from `fastener_stiffness_n_per_m` (a random track
    /// bed, as in Mehrali et al., ref. 11 of the paper): `k = factor (1 - gamma) k_f`,
    /// `c = damping_factor (1 - gamma) c_f` (damping_factor 1 unless given). Fasteners not
    /// listed have factors 1.
    pub fastener_stiffness: Vec<FastenerStiffness>,
    /// Beam theory of the rail: Euler-Bernoulli (the paper's Hermite elements, the default)
    /// or Timoshenko (shear deformation and rotary inertia, the interdependent-interpolation
    /// element of Friedman & Kosmatka 1993; docs/model.md, "Track options").
    #[serde(skip_serializing_if = "RailBeamTheory::is_default")]
    pub rail_beam: RailBeamTheory,
    /// Timoshenko shear coefficient kappa of the rail section, dimensionless (0.4 is common
    /// for a rail; 5/6 is a rectangle). Used only with `rail_beam = "timoshenko"`.
    #[serde(skip_serializing_if = "is_default_shear_coefficient")]
    pub rail_shear_coefficient: f64,
    /// Cross-section area of the rail A_r, m^2 (60E1 / UIC60: 7.67e-3 m^2). Used only with
    /// `rail_beam = "timoshenko"` (shear stiffness `kappa G A_r`, rotary inertia
    /// `m_r I_r / A_r`).
    #[serde(skip_serializing_if = "is_default_area")]
    pub rail_area_m2: f64,
    /// Shear modulus of the rail G_r, Pa (steel: `E / (2 (1 + 0.3))` = 7.92e10 Pa). Used only
    /// with `rail_beam = "timoshenko"`.
    #[serde(skip_serializing_if = "is_default_shear_modulus")]
    pub rail_shear_modulus_pa: f64,
    /// Whether the Timoshenko rail carries the rotary inertia of its sections, `rho I_r =
    /// m_r I_r / A_r` kg m per unit length (true, the default: a full Timoshenko beam; false:
    /// shear deformation only). Used only with `rail_beam = "timoshenko"`.
    #[serde(skip_serializing_if = "is_true")]
    pub rail_rotary_inertia: bool,
    /// Length of a rail pad along the rail, m: each fastener's stiffness and damping (with its
    /// gamma and factors) are spread uniformly over `[x_f - a/2, x_f + a/2]` as a Winkler
    /// foundation. 0 (the default, the paper's model) is a point spring at the fastener node.
    /// At most `fastener_spacing_m` (pads do not overlap); a pad reaching past a clamped end
    /// of the rail is cut there.
    #[serde(skip_serializing_if = "is_zero")]
    pub pad_length_m: f64,
}

/// Beam theory of the rail (`track.rail_beam`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum RailBeamTheory {
    /// Euler-Bernoulli beam, cubic Hermite elements (the paper's Eqs. 13-15).
    #[default]
    EulerBernoulli,
    /// Timoshenko beam: shear deformation (`kappa G A`) and rotary inertia.
    Timoshenko,
}

impl RailBeamTheory {
    fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// Default Timoshenko shear coefficient of a rail section, dimensionless.
pub const DEFAULT_RAIL_SHEAR_COEFFICIENT: f64 = 0.4;
/// Default rail cross-section area (60E1), m^2.
pub const DEFAULT_RAIL_AREA_M2: f64 = 7.67e-3;
/// Default shear modulus of rail steel, Pa.
pub const DEFAULT_RAIL_SHEAR_MODULUS_PA: f64 = 7.92e10;

fn is_default_shear_coefficient(v: &f64) -> bool {
    *v == DEFAULT_RAIL_SHEAR_COEFFICIENT
}

fn is_default_area(v: &f64) -> bool {
    *v == DEFAULT_RAIL_AREA_M2
}

fn is_default_shear_modulus(v: &f64) -> bool {
    *v == DEFAULT_RAIL_SHEAR_MODULUS_PA
}

fn is_true(v: &bool) -> bool {
    *v
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

impl TrackParams {
    /// Timoshenko shear parameter of an element of length `l_m`, `phi = 12 E I / (kappa G A
    /// l^2)`, dimensionless; 0 for the Euler-Bernoulli rail.
    pub fn shear_parameter(&self, l_m: f64) -> f64 {
        match self.rail_beam {
            RailBeamTheory::EulerBernoulli => 0.0,
            RailBeamTheory::Timoshenko => {
                12.0 * self.rail_youngs_modulus_pa * self.rail_second_moment_m4
                    / (self.rail_shear_coefficient
                        * self.rail_shear_modulus_pa
                        * self.rail_area_m2
                        * l_m
                        * l_m)
            }
        }
    }

    /// Rotary inertia of the rail per unit length, `rho I_r = m_r I_r / A_r`, kg m; 0 for the
    /// Euler-Bernoulli rail or when `rail_rotary_inertia` is off.
    pub fn rotary_inertia_kg_m(&self) -> f64 {
        match self.rail_beam {
            RailBeamTheory::Timoshenko if self.rail_rotary_inertia => {
                self.rail_mass_kg_per_m * self.rail_second_moment_m4 / self.rail_area_m2
            }
            _ => 0.0,
        }
    }
}

impl Default for TrackParams {
    fn default() -> Self {
        Self {
            // 65.2 - 168 * 0.625 and 65.2 + 96 * 0.625: the rail leaves 25 m behind the rear
            // wheelset at the start and 25.2 m ahead of the front one at the end of the run.
            x_start_m: -39.8,
            x_end_m: 125.2,
            first_fastener_x_m: -39.8,
            elements_per_spacing: 1,
            rail_mass_kg_per_m: 60.64,
            rail_youngs_modulus_pa: 2.06e11,
            rail_second_moment_m4: 3.217e-5,
            fastener_spacing_m: 0.625,
            fastener_stiffness_n_per_m: 1.6256e7,
            fastener_damping_n_s_per_m: 1.0e4,
            failed_fasteners: vec![FailedFastener {
                x_m: 65.2,
                gamma: 1.0,
            }],
            fastener_stiffness: Vec::new(),
            rail_beam: RailBeamTheory::EulerBernoulli,
            rail_shear_coefficient: DEFAULT_RAIL_SHEAR_COEFFICIENT,
            rail_area_m2: DEFAULT_RAIL_AREA_M2,
            rail_shear_modulus_pa: DEFAULT_RAIL_SHEAR_MODULUS_PA,
            rail_rotary_inertia: true,
            pad_length_m: 0.0,
        }
    }
}

/// One fastener with an invalidation factor: `k = (1 - gamma) k_f`, `c = (1 - gamma) c_f`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FailedFastener {
    /// Position of the fastener, m (on the fastener grid).
    pub x_m: f64,
    /// Invalidation factor gamma, dimensionless, in [0, 1].
    pub gamma: f64,
}

/// Largest stiffness factor of a fastener, dimensionless.
pub const MAX_STIFFNESS_FACTOR: f64 = 100.0;

/// One fastener whose stiffness is `factor` times the nominal `k_f` (and whose damping is
/// `damping_factor` times the nominal `c_f`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FastenerStiffness {
    /// Position of the fastener, m (on the fastener grid).
    pub x_m: f64,
    /// Stiffness factor, dimensionless, in [0, 100] (1 = nominal).
    pub factor: f64,
    /// Damping factor, dimensionless, in [0, 100] (1 = nominal, the default: a pad's
    /// stiffness scatters more than its damping is known).
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub damping_factor: f64,
}

fn one() -> f64 {
    1.0
}

fn is_one(v: &f64) -> bool {
    *v == 1.0
}

/// Wheel/rail contact (Eq. 11).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactParams {
    /// Hertz constant C_H, N/m^1.5.
    pub hertz_constant_n_per_m1_5: f64,
}

impl Default for ContactParams {
    fn default() -> Self {
        Self {
            hertz_constant_n_per_m1_5: 9.37e10,
        }
    }
}

/// What a run writes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OutputParams {
    /// Write one row every this many time steps (1 = every step).
    pub every_n_steps: u32,
    /// Positions of wayside rail-displacement sensors, m.
    pub rail_sensors_x_m: Vec<f64>,
}

impl Default for OutputParams {
    fn default() -> Self {
        Self {
            every_n_steps: 1,
            rail_sensors_x_m: Vec::new(),
        }
    }
}

fn check(key: &str, value: f64, ok: bool, allowed: &str) -> Result<(), ModelError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ModelError::InvalidParameter {
            key: key.to_string(),
            value: short_number(value),
            allowed: allowed.to_string(),
        })
    }
}

/// `value` as a person would write it: plain decimals in 1e-4 ..= 1e15, exponent form
/// outside (`1e-300`, not three hundred zeros), always the shortest form that reads back
/// to the same number.
pub fn short_number(value: f64) -> String {
    let a = value.abs();
    if a == 0.0 || !a.is_finite() || (1e-4..1e15).contains(&a) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

/// The fastest speed accepted, km/h: above any rail vehicle's service speed.
pub const MAX_SPEED_KMH: f64 = 600.0;
/// The coupling tolerance's range, m: below 1e-15 m the iteration cannot reach it in double
/// precision (the rail's displacements are about 1e-3 m); above 1e-3 m it accepts anything.
pub const MIN_TOLERANCE_M: f64 = 1e-15;
/// See [`MIN_TOLERANCE_M`].
pub const MAX_TOLERANCE_M: f64 = 1e-3;
/// The Hertz constant's range, N/m^1.5: steel wheels on steel rails of any radius and wear
/// lie well inside (the paper's 9.37e10).
pub const HERTZ_CONSTANT_RANGE_N_PER_M1_5: std::ops::RangeInclusive<f64> = 1e9..=1e13;

fn positive(key: &str, value: f64) -> Result<(), ModelError> {
    check(key, value, value > 0.0, "a finite number > 0")
}

fn non_negative(key: &str, value: f64) -> Result<(), ModelError> {
    check(key, value, value >= 0.0, "a finite number >= 0")
}

/// Tolerance used to decide that a position lies on a grid, as a fraction of the grid step.
pub const GRID_TOLERANCE: f64 = 1e-6;

/// `Some(k)` if `x` lies on the grid `origin + k * step` (within [`GRID_TOLERANCE`] of a step).
pub fn grid_index(x: f64, origin: f64, step: f64) -> Option<i64> {
    let k = (x - origin) / step;
    let r = k.round();
    ((k - r).abs() <= GRID_TOLERANCE).then_some(r as i64)
}

impl Scenario {
    /// The rail profile file named by `irregularity.file` (as written), if any: the scenario's
    /// loader reads it and hands its text to [`Scenario::set_profile_csv`] (the model reads no
    /// files).
    pub fn profile_file(&self) -> Option<&str> {
        self.irregularity.as_ref().and_then(|i| i.file.as_deref())
    }

    /// Replaces `irregularity.file` by the points of its CSV text (header `x_m,z_m`);
    /// `source` names the file in messages ([`crate::irregularity::parse_profile_csv`]).
    pub fn set_profile_csv(&mut self, text: &[u8], source: &str) -> Result<(), ModelError> {
        let points = crate::irregularity::parse_profile_csv(text, source)?;
        let irr = self.irregularity.get_or_insert_with(Default::default);
        irr.file = None;
        irr.points = points;
        Ok(())
    }

    /// Element length of the rail mesh, m.
    pub fn element_length_m(&self) -> f64 {
        self.track.fastener_spacing_m / f64::from(self.track.elements_per_spacing.max(1))
    }

    /// Checks every value against its allowed range, and the geometry of the run (grids, the
    /// vehicle staying on the rail, sensors on the rail). The error names the key.
    pub fn validate(&self) -> Result<(), ModelError> {
        let r = &self.run;
        check(
            "run.speed_kmh",
            r.speed_kmh,
            r.speed_kmh > 0.0 && r.speed_kmh <= MAX_SPEED_KMH,
            "a finite number with 0 < speed_kmh <= 600 km/h",
        )?;
        check(
            "run.x_front_start_m",
            r.x_front_start_m,
            true,
            "a finite number",
        )?;
        non_negative("run.distance_m", r.distance_m)?;
        positive("run.dt_s", r.dt_s)?;
        check("run.dt_s", r.dt_s, r.dt_s <= 0.01, "0 < dt_s <= 0.01")?;
        check(
            "run.tolerance_m",
            r.tolerance_m,
            (MIN_TOLERANCE_M..=MAX_TOLERANCE_M).contains(&r.tolerance_m),
            "1e-15 <= tolerance_m <= 1e-3 m (the rail's displacements are about 1e-3 m; \
             below 1e-15 m no iteration in double precision can reach the tolerance)",
        )?;
        positive("run.gravity_m_s2", r.gravity_m_s2)?;
        check(
            "run.window_margin_m",
            r.window_margin_m,
            r.window_margin_m >= 5.0,
            "a finite number >= 5 m",
        )?;
        if r.max_iterations == 0 {
            return Err(ModelError::InvalidParameter {
                key: "run.max_iterations".into(),
                value: "0".into(),
                allowed: "an integer >= 1".into(),
            });
        }
        let v = &self.vehicle;
        positive("vehicle.carbody_mass_kg", v.carbody_mass_kg)?;
        positive("vehicle.bogie_mass_kg", v.bogie_mass_kg)?;
        positive("vehicle.wheelset_mass_kg", v.wheelset_mass_kg)?;
        positive(
            "vehicle.carbody_pitch_inertia_kg_m2",
            v.carbody_pitch_inertia_kg_m2,
        )?;
        positive(
            "vehicle.bogie_pitch_inertia_kg_m2",
            v.bogie_pitch_inertia_kg_m2,
        )?;
        positive(
            "vehicle.primary_stiffness_n_per_m",
            v.primary_stiffness_n_per_m,
        )?;
        positive(
            "vehicle.secondary_stiffness_n_per_m",
            v.secondary_stiffness_n_per_m,
        )?;
        non_negative(
            "vehicle.primary_damping_n_s_per_m",
            v.primary_damping_n_s_per_m,
        )?;
        non_negative(
            "vehicle.secondary_damping_n_s_per_m",
            v.secondary_damping_n_s_per_m,
        )?;
        positive("vehicle.bogie_half_spacing_m", v.bogie_half_spacing_m)?;
        positive("vehicle.axle_half_spacing_m", v.axle_half_spacing_m)?;
        check(
            "vehicle.axle_half_spacing_m",
            v.axle_half_spacing_m,
            v.axle_half_spacing_m < v.bogie_half_spacing_m,
            "less than vehicle.bogie_half_spacing_m (the bogies must not overlap)",
        )?;
        let ch = self.contact.hertz_constant_n_per_m1_5;
        check(
            "contact.hertz_constant_n_per_m1_5",
            ch,
            HERTZ_CONSTANT_RANGE_N_PER_M1_5.contains(&ch),
            "1e9 <= C_H <= 1e13 N/m^1.5 (steel wheels on steel rails: about 4e10 to 2e11)",
        )?;

        let t = &self.track;
        positive("track.rail_mass_kg_per_m", t.rail_mass_kg_per_m)?;
        positive("track.rail_youngs_modulus_pa", t.rail_youngs_modulus_pa)?;
        positive("track.rail_second_moment_m4", t.rail_second_moment_m4)?;
        positive("track.fastener_spacing_m", t.fastener_spacing_m)?;
        non_negative(
            "track.fastener_stiffness_n_per_m",
            t.fastener_stiffness_n_per_m,
        )?;
        non_negative(
            "track.fastener_damping_n_s_per_m",
            t.fastener_damping_n_s_per_m,
        )?;
        check(
            "track.rail_shear_coefficient",
            t.rail_shear_coefficient,
            (0.1..=1.0).contains(&t.rail_shear_coefficient),
            "0.1 <= kappa <= 1 (a rail section: about 0.4; a rectangle: 5/6)",
        )?;
        check(
            "track.rail_area_m2",
            t.rail_area_m2,
            (1e-4..=5e-2).contains(&t.rail_area_m2),
            "1e-4 <= area <= 5e-2 m^2 (a 60E1 rail: 7.67e-3 m^2)",
        )?;
        if t.rail_beam == RailBeamTheory::Timoshenko {
            // Poisson's ratio 0 .. 0.5: E / 3 <= G <= E / 2.
            let e = t.rail_youngs_modulus_pa;
            check(
                "track.rail_shear_modulus_pa",
                t.rail_shear_modulus_pa,
                t.rail_shear_modulus_pa >= e / 3.0 && t.rail_shear_modulus_pa <= e / 2.0,
                &format!(
                    "E / 3 <= G <= E / 2 (Poisson's ratio 0 to 0.5), {:.4e} to {:.4e} Pa with \
                     track.rail_youngs_modulus_pa = {e:e}",
                    e / 3.0,
                    e / 2.0
                ),
            )?;
        }
        check(
            "track.pad_length_m",
            t.pad_length_m,
            t.pad_length_m >= 0.0 && t.pad_length_m <= t.fastener_spacing_m,
            &format!(
                "0 <= pad_length_m <= track.fastener_spacing_m = {} m (0: point fasteners; \
                 pads must not overlap)",
                t.fastener_spacing_m
            ),
        )?;
        let n = t.elements_per_spacing;
        if !(1..=64).contains(&n) {
            return Err(ModelError::InvalidParameter {
                key: "track.elements_per_spacing".into(),
                value: n.to_string(),
                allowed: "an integer from 1 to 64".into(),
            });
        }
        check("track.x_start_m", t.x_start_m, true, "a finite number")?;
        check(
            "track.first_fastener_x_m",
            t.first_fastener_x_m,
            true,
            "a finite number",
        )?;
        let le = self.element_length_m();
        let on_nodes = |key: &str, x: f64| -> Result<(), ModelError> {
            match grid_index(x, t.first_fastener_x_m, le) {
                Some(_) => Ok(()),
                None => {
                    let k = ((x - t.first_fastener_x_m) / le).floor();
                    let below = t.first_fastener_x_m + k * le;
                    Err(ModelError::InvalidParameter {
                        key: key.into(),
                        value: format!("{x}"),
                        allowed: format!(
                            "a node position first_fastener_x_m + k * {le} m, such as {below:.6} or {:.6}",
                            below + le
                        ),
                    })
                }
            }
        };
        on_nodes("track.x_start_m", t.x_start_m)?;
        on_nodes("track.x_end_m", t.x_end_m)?;
        let min_len = 2.0 * le;
        check(
            "track.x_end_m",
            t.x_end_m,
            t.x_end_m >= t.x_start_m + min_len - GRID_TOLERANCE * le,
            &format!("at least x_start_m + {min_len} m (two elements)"),
        )?;
        let on_rail = |x: f64| x >= t.x_start_m && x <= t.x_end_m;
        // A listed fastener: on the rail, on the fastener grid, listed once per list.
        let fastener = |list: &str, i: usize, x_m: f64, seen: &mut Vec<i64>| {
            let key_x = format!("track.{list}[{i}].x_m");
            check(
                &key_x,
                x_m,
                on_rail(x_m),
                &format!("on the rail, {} <= x_m <= {}", t.x_start_m, t.x_end_m),
            )?;
            let Some(k) = grid_index(x_m, t.first_fastener_x_m, t.fastener_spacing_m) else {
                let k = ((x_m - t.first_fastener_x_m) / t.fastener_spacing_m).floor();
                let below = t.first_fastener_x_m + k * t.fastener_spacing_m;
                return Err(ModelError::InvalidParameter {
                    key: key_x,
                    value: format!("{x_m}"),
                    allowed: format!(
                        "a fastener position first_fastener_x_m + k * {} m, such as {below:.6} or {:.6}",
                        t.fastener_spacing_m,
                        below + t.fastener_spacing_m
                    ),
                });
            };
            if seen.contains(&k) {
                return Err(ModelError::InvalidParameter {
                    key: key_x,
                    value: format!("{x_m}"),
                    allowed: format!("a fastener not already listed in track.{list}"),
                });
            }
            seen.push(k);
            Ok(())
        };
        let mut seen: Vec<i64> = Vec::with_capacity(t.failed_fasteners.len());
        for (i, ff) in t.failed_fasteners.iter().enumerate() {
            check(
                &format!("track.failed_fasteners[{i}].gamma"),
                ff.gamma,
                (0.0..=1.0).contains(&ff.gamma),
                "0 <= gamma <= 1",
            )?;
            fastener("failed_fasteners", i, ff.x_m, &mut seen)?;
        }
        let mut seen: Vec<i64> = Vec::with_capacity(t.fastener_stiffness.len());
        for (i, fs) in t.fastener_stiffness.iter().enumerate() {
            check(
                &format!("track.fastener_stiffness[{i}].factor"),
                fs.factor,
                (0.0..=MAX_STIFFNESS_FACTOR).contains(&fs.factor),
                &format!("0 <= factor <= {MAX_STIFFNESS_FACTOR}"),
            )?;
            check(
                &format!("track.fastener_stiffness[{i}].damping_factor"),
                fs.damping_factor,
                (0.0..=MAX_STIFFNESS_FACTOR).contains(&fs.damping_factor),
                &format!("0 <= damping_factor <= {MAX_STIFFNESS_FACTOR}"),
            )?;
            fastener("fastener_stiffness", i, fs.x_m, &mut seen)?;
        }
        for (i, &x) in self.output.rail_sensors_x_m.iter().enumerate() {
            check(
                &format!("output.rail_sensors_x_m[{i}]"),
                x,
                on_rail(x),
                &format!("on the rail, {} <= x <= {}", t.x_start_m, t.x_end_m),
            )?;
        }
        if self.output.every_n_steps == 0 {
            return Err(ModelError::InvalidParameter {
                key: "output.every_n_steps".into(),
                value: "0".into(),
                allowed: "an integer >= 1".into(),
            });
        }
        if let Some(irr) = &self.irregularity {
            irr.validate()?;
        }
        // The vehicle must stay on the rail for the whole run.
        let offs = v.wheelset_offsets_m();
        let rear_start = r.x_front_start_m + offs[3];
        let front_end = r.x_front_start_m + r.distance_m;
        check(
            "run.x_front_start_m",
            r.x_front_start_m,
            rear_start > t.x_start_m,
            &format!(
                "> track.x_start_m + {:.3} m = {:.3} m, so that the rear wheelset starts on the rail",
                -offs[3],
                t.x_start_m - offs[3]
            ),
        )?;
        check(
            "run.distance_m",
            r.distance_m,
            front_end < t.x_end_m,
            &format!(
                "< track.x_end_m - run.x_front_start_m = {:.3} m, so that the front wheelset stays on the rail",
                t.x_end_m - r.x_front_start_m
            ),
        )?;
        Ok(())
    }
}
