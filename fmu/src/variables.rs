//! The FMU's interface: ONE variable table, the only source of it.
//!
//! Every variable's name, value reference, causality, variability, initial, start, unit,
//! range, description, and how it maps onto the [`Scenario`] or the model's outputs is
//! declared here, in [`table`]. `modelDescription.xml` is generated from this table
//! ([`crate::model_description`]), the GUID is a hash of it ([`Table::guid`]), and the model
//! glue ([`crate::model`]) reads and writes values only through it.
//!
//! Value references are the positions in the table (0-based) and are unique across types.
//!
//! Naming (structured naming convention):
//! - scenario parameters carry their scenario key, e.g. `vehicle.carbody_mass_kg`,
//!   `track.fastener_spacing_m`, `run.speed_kmh` (units in the names, as in scenario files);
//! - one rule for every indexed name: `name[k]` counts from 1 (as Modelica and the hosts that
//!   map `name[k]` onto arrays do; [`element_name`]);
//! - `fastener_gamma[k]`, k = 1 .. 512: the invalidation factor of the k-th fastener counted
//!   from the rail start (`fastener_gamma[1]` is the first fastener at or after
//!   `track.x_start_m`). With the default track the paper's failed fastener at x = 65.2 m is
//!   `fastener_gamma[169]` (start 1), 168 spacings after the rail start;
//!   `fastener_stiffness_factor[k]` likewise;
//! - `sensor_x_m[k]`, k = 1 .. 16: positions of the rail sensors; their displacements are the
//!   outputs `sensor_rail_displacement_m[k]`;
//! - wheelsets and bogies are numbered from the front, as in the paper:
//!   `contact_force_n[1]` is the leading wheelset.
//!
//! (Before 0.2.0 the fastener and sensor names counted from 0: old `fastener_gamma[k]` is new
//! `fastener_gamma[k+1]`.) Inside the crate, indices (`Binding::FastenerGamma(i)`, ...) stay
//! 0-based; only names add 1.

use std::collections::HashMap;
use std::sync::{PoisonError, RwLock};

use railtwin_model::scenario::{RailBeamTheory, MAX_STIFFNESS_FACTOR};
use railtwin_model::Scenario;
use sha2::{Digest, Sha256};

/// Number of `fastener_gamma[k]` parameters.
pub const N_FASTENER_GAMMAS: usize = 512;
/// Number of rail sensors (`sensor_x_m[k]` parameters and their outputs).
pub const N_SENSORS: usize = 16;
/// The model identifier: the binary is `binaries/linux64/railtwin.so`.
pub const MODEL_IDENTIFIER: &str = "railtwin";
/// Model name in modelDescription.xml.
pub const MODEL_NAME: &str = "railtwin";
/// Default sensor positions (`i` 0-based): sensor_x_m[1] on the paper's failed fastener
/// (65.2 m), then every half fastener spacing ahead of it (fastener, mid-span, ...), m.
pub fn default_sensor_x_m(i: usize) -> f64 {
    65.2 + i as f64 * 0.3125
}

/// Log categories of the FMU (declared in modelDescription.xml; the FMI layer files its
/// messages under them).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Initialization, early stops, state save and restore",
    ),
    ("logStatusWarning", "Messages with status fmi2Warning"),
    (
        "logStatusDiscard",
        "Messages with status fmi2Discard (the model cannot go on)",
    ),
    (
        "logStatusError",
        "Messages with status fmi2Error (always passed to the logger)",
    ),
    (
        "logStatusFatal",
        "Messages with status fmi2Fatal (always passed to the logger)",
    ),
];

/// The FMI name of element `i` (0-based, as the crate indexes) of the indexed variable
/// `base`: `base[i + 1]`, names count from 1.
pub fn element_name(base: &str, i: usize) -> String {
    format!("{base}[{}]", i + 1)
}

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    /// Held by the model, not in the f64 values (start value "").
    String,
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    /// Readable, not an output: solver diagnostics (hosts do not record them by default).
    Local,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization, constant afterwards.
    Fixed,
    /// Changes only at communication points (Integer outputs).
    Discrete,
    /// Real inputs and outputs.
    Continuous,
}

/// FMI `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// An output of the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    /// Contact force of wheelset `j` (0-based), N.
    ContactForce(usize),
    /// Vehicle displacement DOF `k` of `[Zv, thv, Zt1, tht1, Zt2, tht2, Zw1..Zw4]`, m or rad.
    VehicleDof(usize),
    /// Carbody vertical acceleration at its centre of mass, m/s^2.
    CarbodyAcceleration,
    /// Position of the leading wheelset, m.
    XFront,
    /// Rail displacement under wheelset `j` (0-based), m.
    RailUnderWheel(usize),
    /// Rail displacement at sensor `i`, m.
    Sensor(usize),
    /// Coupling iterations of the last time step.
    Iterations,
}

/// How a variable maps onto the model.
#[derive(Debug, Clone, Copy)]
pub enum Binding {
    /// A real scenario value: its default (the start value) and how to write it.
    ScenarioReal {
        get: fn(&Scenario) -> f64,
        set: fn(&mut Scenario, f64),
    },
    /// An integer scenario value.
    ScenarioInt {
        get: fn(&Scenario) -> u32,
        set: fn(&mut Scenario, u32),
    },
    /// `fastener_gamma[i + 1]`: the fastener `i` (0-based) from the rail start.
    FastenerGamma(usize),
    /// `fastener_stiffness_factor[i + 1]`: the fastener `i` (0-based) from the rail start.
    FastenerStiffness(usize),
    /// `sensor_x_m[i + 1]` (`i` 0-based).
    SensorX(usize),
    /// `rail_irregularity_m[j]`: input, wheelset `j` (0-based).
    Irregularity(usize),
    /// `rail_profile_file`: path of a rail profile CSV (String parameter).
    ProfileFile,
    /// `rail_profile_interpolation`: how the file's points are read (Integer parameter,
    /// 0 = linear, 1 = cubic), applied with the file.
    ProfileInterpolation,
    /// A model output.
    Output(Output),
}

/// One scalar variable of the FMU.
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    /// Value reference (= position in the table).
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` where FMI forbids the attribute (inputs).
    pub initial: Option<Initial>,
    /// Start value (integers are held exactly as f64); `None` for calculated outputs.
    pub start: Option<f64>,
    /// Smallest allowed value (inclusive), checked when the variable is set.
    pub min: Option<f64>,
    /// Largest allowed value (inclusive), checked when the variable is set.
    pub max: Option<f64>,
    /// Unit name (declared in [`UNITS`]).
    pub unit: Option<&'static str>,
    pub description: String,
    pub binding: Binding,
}

/// A unit: name, SI base-unit exponents `(kg, m, s, rad)`, and factor (value in SI =
/// factor * value). `None` exponents: a unit FMI cannot express with integer exponents.
pub struct UnitDef {
    pub name: &'static str,
    pub base: Option<([i32; 4], f64)>,
}

/// Every unit the table uses.
pub const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "m",
        base: Some(([0, 1, 0, 0], 1.0)),
    },
    UnitDef {
        name: "s",
        base: Some(([0, 0, 1, 0], 1.0)),
    },
    UnitDef {
        name: "kg",
        base: Some(([1, 0, 0, 0], 1.0)),
    },
    UnitDef {
        name: "rad",
        base: Some(([0, 0, 0, 1], 1.0)),
    },
    UnitDef {
        name: "N",
        base: Some(([1, 1, -2, 0], 1.0)),
    },
    UnitDef {
        name: "km/h",
        base: Some(([0, 1, -1, 0], 1.0 / 3.6)),
    },
    UnitDef {
        name: "m/s2",
        base: Some(([0, 1, -2, 0], 1.0)),
    },
    UnitDef {
        name: "kg.m2",
        base: Some(([1, 2, 0, 0], 1.0)),
    },
    UnitDef {
        name: "kg/m",
        base: Some(([1, -1, 0, 0], 1.0)),
    },
    UnitDef {
        name: "N/m",
        base: Some(([1, 0, -2, 0], 1.0)),
    },
    UnitDef {
        name: "N.s/m",
        base: Some(([1, 0, -1, 0], 1.0)),
    },
    UnitDef {
        name: "Pa",
        base: Some(([1, -1, -2, 0], 1.0)),
    },
    UnitDef {
        name: "m2",
        base: Some(([0, 2, 0, 0], 1.0)),
    },
    UnitDef {
        name: "m4",
        base: Some(([0, 4, 0, 0], 1.0)),
    },
    // kg m^-1/2 s^-2: not expressible with the integer exponents of FMI 2.0.
    UnitDef {
        name: "N/m1.5",
        base: None,
    },
];

/// The variable table with a name index.
pub struct Table {
    pub vars: Vec<Variable>,
    by_name: HashMap<String, u32>,
    guid: String,
}

impl Table {
    /// The variable with value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    /// The value reference of the variable named `name`.
    pub fn vr_of(&self, name: &str) -> Option<u32> {
        self.by_name.get(name).copied()
    }

    /// The GUID: the SHA-256 of a canonical text of the whole table (and the model
    /// identifier), formatted as `{8-4-4-4-12}` hex. It changes whenever any variable does.
    pub fn guid(&self) -> &str {
        &self.guid
    }
}

/// The table: built at the first call, leaked into a `&'static`, and published here until
/// the FMU's library destructor takes it back ([`take_table`], in `fmi2_c.rs`) when a host
/// unloads the library. Memory a static holds is never freed otherwise, and a host that loads
/// and unloads the FMU in a loop would lose the table's 600 kB on every cycle.
static TABLE: RwLock<Option<&'static Table>> = RwLock::new(None);

/// The table (built once per load of the library, immutable).
pub fn table() -> &'static Table {
    if let Some(t) = *TABLE.read().unwrap_or_else(PoisonError::into_inner) {
        return t;
    }
    let mut w = TABLE.write().unwrap_or_else(PoisonError::into_inner);
    match *w {
        Some(t) => t,
        None => {
            let t: &'static Table = Box::leak(Box::new(build()));
            *w = Some(t);
            t
        }
    }
}

/// Unpublishes the table and returns it (the next [`table`] call builds it again). The
/// returned reference is that of a `Box::leak`: the library destructor frees it.
pub fn take_table() -> Option<&'static Table> {
    TABLE.write().unwrap_or_else(PoisonError::into_inner).take()
}

struct Builder {
    vars: Vec<Variable>,
}

impl Builder {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        name: String,
        ty: VarType,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        start: Option<f64>,
        range: (Option<f64>, Option<f64>),
        unit: Option<&'static str>,
        description: String,
        binding: Binding,
    ) {
        let vr = self.vars.len() as u32;
        self.vars.push(Variable {
            name,
            vr,
            ty,
            causality,
            variability,
            initial,
            start,
            min: range.0,
            max: range.1,
            unit,
            description,
            binding,
        });
    }

    fn real_param(
        &mut self,
        name: &str,
        unit: Option<&'static str>,
        description: &str,
        get: fn(&Scenario) -> f64,
        set: fn(&mut Scenario, f64),
        range: (Option<f64>, Option<f64>),
    ) {
        let start = get(&Scenario::default());
        self.push(
            name.to_string(),
            VarType::Real,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(start),
            range,
            unit,
            description.to_string(),
            Binding::ScenarioReal { get, set },
        );
    }

    fn int_param(
        &mut self,
        name: &str,
        description: &str,
        get: fn(&Scenario) -> u32,
        set: fn(&mut Scenario, u32),
        range: (f64, f64),
    ) {
        let start = f64::from(get(&Scenario::default()));
        self.push(
            name.to_string(),
            VarType::Integer,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(start),
            (Some(range.0), Some(range.1)),
            None,
            description.to_string(),
            Binding::ScenarioInt { get, set },
        );
    }

    fn output(&mut self, name: String, unit: Option<&'static str>, description: String, o: Output) {
        // The coupling iterations are a diagnostic of the solver, not a response of the track:
        // a local variable, readable by any host, but not recorded by default.
        let causality = if o == Output::Iterations {
            Causality::Local
        } else {
            Causality::Output
        };
        let ty = if o == Output::Iterations {
            VarType::Integer
        } else {
            VarType::Real
        };
        let variability = if ty == VarType::Integer {
            Variability::Discrete
        } else {
            Variability::Continuous
        };
        self.push(
            name,
            ty,
            causality,
            variability,
            Some(Initial::Calculated),
            None,
            (None, None),
            unit,
            description,
            Binding::Output(o),
        );
    }
}

/// Index of the default scenario's fastener at `x_m`, counted from the rail start.
fn default_fastener_index(sc: &Scenario, x_m: f64) -> Option<usize> {
    fastener_positions_m(sc)
        .iter()
        .position(|&x| (x - x_m).abs() <= 1e-6 * sc.track.fastener_spacing_m)
}

/// Positions of the fasteners on the rail of a scenario, from the rail start, m: the grid
/// `first_fastener_x_m + k * fastener_spacing_m` within `[x_start_m, x_end_m]`. Index `i`
/// `i` (0-based) of this list is `fastener_gamma[i + 1]`.
pub fn fastener_positions_m(sc: &Scenario) -> Vec<f64> {
    let t = &sc.track;
    let tol = 1e-6 * t.fastener_spacing_m;
    let spacing_ok = t.fastener_spacing_m.is_finite() && t.fastener_spacing_m > 0.0;
    if !spacing_ok || !t.x_start_m.is_finite() || !t.x_end_m.is_finite() {
        return Vec::new();
    }
    let k0 = ((t.x_start_m - t.first_fastener_x_m - tol) / t.fastener_spacing_m).ceil();
    let mut out = Vec::new();
    // Bounded: a rail of absurd extent or spacing gives a long list, never an endless loop.
    for i in 0..2_000_000u32 {
        let x = t.first_fastener_x_m + (k0 + f64::from(i)) * t.fastener_spacing_m;
        if x > t.x_end_m + tol || !x.is_finite() {
            break;
        }
        if x >= t.x_start_m - tol {
            out.push(x);
        }
    }
    out
}

fn build() -> Table {
    let mut b = Builder { vars: Vec::new() };
    // FMI's min is inclusive: a value that must be > 0 declares the smallest positive f64 as
    // its min (0 is outside the declared range, so hosts and fmi2SetReal reject it with the
    // variable's name), one that may be 0 declares 0.
    let pos = (Some(f64::MIN_POSITIVE), None);
    let nonneg = (Some(0.0), None);
    let any = (None, None);
    macro_rules! real {
        ($name:literal, $unit:expr, $desc:literal, $($field:ident).+, $range:expr) => {
            b.real_param(
                $name,
                $unit,
                $desc,
                |s| s.$($field).+,
                |s, v| s.$($field).+ = v,
                $range,
            )
        };
    }
    // --- run (docs/model.md, paper Section 5) ---
    real!(
        "run.speed_kmh",
        Some("km/h"),
        "Constant vehicle speed (paper Section 5: 80 km/h)",
        run.speed_kmh,
        pos
    );
    real!(
        "run.x_front_start_m",
        Some("m"),
        "Position of the leading wheelset at the start time (x = 0 in the paper)",
        run.x_front_start_m,
        any
    );
    real!("run.dt_s", Some("s"), "Internal Newmark time step: a communication step is sub-stepped with it, landing on the communication point (within 1e-6 of it); no internal step is shorter than 1 % of it (a shorter rest is folded into the last step)", run.dt_s, (Some(f64::MIN_POSITIVE), Some(0.01)));
    real!(
        "run.tolerance_m",
        Some("m"),
        "Convergence tolerance of the wheel/rail coupling iteration (paper Eq. 21: 1e-6 m)",
        run.tolerance_m,
        pos
    );
    b.int_param(
        "run.max_iterations",
        "Largest number of coupling iterations in one time step; more ends the run (fmi2Discard)",
        |s| s.run.max_iterations,
        |s, v| s.run.max_iterations = v,
        (1.0, 10000.0),
    );
    real!(
        "run.gravity_m_s2",
        Some("m/s2"),
        "Gravitational acceleration (docs/model.md: 9.8)",
        run.gravity_m_s2,
        pos
    );
    // --- vehicle, Table 1 ---
    real!(
        "vehicle.carbody_mass_kg",
        Some("kg"),
        "Car body mass m_v (Table 1)",
        vehicle.carbody_mass_kg,
        pos
    );
    real!(
        "vehicle.bogie_mass_kg",
        Some("kg"),
        "Mass of one bogie m_t (Table 1)",
        vehicle.bogie_mass_kg,
        pos
    );
    real!(
        "vehicle.wheelset_mass_kg",
        Some("kg"),
        "Mass of one wheelset m_w (Table 1)",
        vehicle.wheelset_mass_kg,
        pos
    );
    real!(
        "vehicle.carbody_pitch_inertia_kg_m2",
        Some("kg.m2"),
        "Car body pitch moment of inertia I_v (Table 1)",
        vehicle.carbody_pitch_inertia_kg_m2,
        pos
    );
    real!(
        "vehicle.bogie_pitch_inertia_kg_m2",
        Some("kg.m2"),
        "Bogie pitch moment of inertia I_t (Table 1)",
        vehicle.bogie_pitch_inertia_kg_m2,
        pos
    );
    real!(
        "vehicle.primary_stiffness_n_per_m",
        Some("N/m"),
        "Primary suspension stiffness k_p per wheelset (Table 1)",
        vehicle.primary_stiffness_n_per_m,
        pos
    );
    real!(
        "vehicle.secondary_stiffness_n_per_m",
        Some("N/m"),
        "Secondary suspension stiffness k_s per bogie (Table 1)",
        vehicle.secondary_stiffness_n_per_m,
        pos
    );
    real!(
        "vehicle.primary_damping_n_s_per_m",
        Some("N.s/m"),
        "Primary suspension damping c_p per wheelset (Table 1)",
        vehicle.primary_damping_n_s_per_m,
        nonneg
    );
    real!(
        "vehicle.secondary_damping_n_s_per_m",
        Some("N.s/m"),
        "Secondary suspension damping c_s per bogie (Table 1)",
        vehicle.secondary_damping_n_s_per_m,
        nonneg
    );
    real!(
        "vehicle.bogie_half_spacing_m",
        Some("m"),
        "Half the distance between the bogie centres l_t (Table 1)",
        vehicle.bogie_half_spacing_m,
        pos
    );
    real!(
        "vehicle.axle_half_spacing_m",
        Some("m"),
        "Half the axle distance of a bogie l_w (Table 1)",
        vehicle.axle_half_spacing_m,
        pos
    );
    // --- track, Table 2 and the mesh ---
    real!(
        "track.x_start_m",
        Some("m"),
        "Position of the rail's first (clamped) end; must lie on the node grid",
        track.x_start_m,
        any
    );
    real!("track.x_end_m", Some("m"), "Position of the rail's last (clamped) end; must lie on the node grid. The vehicle reaching it ends the run (fmi2Discard)", track.x_end_m, any);
    real!(
        "track.first_fastener_x_m",
        Some("m"),
        "Origin of the fastener grid: fasteners sit at first_fastener_x_m + k * fastener_spacing_m",
        track.first_fastener_x_m,
        any
    );
    b.int_param(
        "track.elements_per_spacing",
        "Rail beam elements per fastener spacing (1 = the paper's mesh)",
        |s| s.track.elements_per_spacing,
        |s, v| s.track.elements_per_spacing = v,
        (1.0, 64.0),
    );
    real!(
        "track.rail_mass_kg_per_m",
        Some("kg/m"),
        "Rail mass per unit length m_r (Table 2)",
        track.rail_mass_kg_per_m,
        pos
    );
    real!(
        "track.rail_youngs_modulus_pa",
        Some("Pa"),
        "Young's modulus of the rail E_r (Table 2)",
        track.rail_youngs_modulus_pa,
        pos
    );
    real!(
        "track.rail_second_moment_m4",
        Some("m4"),
        "Second moment of area of the rail I_r (Table 2)",
        track.rail_second_moment_m4,
        pos
    );
    real!(
        "track.fastener_spacing_m",
        Some("m"),
        "Fastener spacing l_s (Table 2)",
        track.fastener_spacing_m,
        pos
    );
    real!(
        "track.fastener_stiffness_n_per_m",
        Some("N/m"),
        "Stiffness of a healthy fastener k_f (Table 2)",
        track.fastener_stiffness_n_per_m,
        nonneg
    );
    real!(
        "track.fastener_damping_n_s_per_m",
        Some("N.s/m"),
        "Damping of a healthy fastener c_f (Table 2, unit corrected to N s/m)",
        track.fastener_damping_n_s_per_m,
        nonneg
    );
    // --- contact, Eq. 11 ---
    real!(
        "contact.hertz_constant_n_per_m1_5",
        Some("N/m1.5"),
        "Hertz contact constant C_H (Eq. 11)",
        contact.hertz_constant_n_per_m1_5,
        pos
    );

    // --- fastener gammas ---
    let sc = Scenario::default();
    let mut default_gamma = vec![0.0; N_FASTENER_GAMMAS];
    for ff in &sc.track.failed_fasteners {
        if let Some(i) = default_fastener_index(&sc, ff.x_m) {
            if i < N_FASTENER_GAMMAS {
                default_gamma[i] = ff.gamma;
            }
        }
    }
    for (i, g) in default_gamma.iter().enumerate() {
        let k = i + 1;
        b.push(
            element_name("fastener_gamma", i),
            VarType::Real,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(*g),
            (Some(0.0), Some(1.0)),
            None,
            format!(
                "Invalidation factor of fastener {k} counted from the rail start (1 = the first) \
                 (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)"
            ),
            Binding::FastenerGamma(i),
        );
    }
    // --- sensors ---
    for i in 0..N_SENSORS {
        b.push(
            element_name("sensor_x_m", i),
            VarType::Real,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(default_sensor_x_m(i)),
            (None, None),
            Some("m"),
            format!(
                "Position of rail sensor {} along the track (must lie on the rail)",
                i + 1
            ),
            Binding::SensorX(i),
        );
    }
    // --- inputs ---
    for j in 0..4 {
        b.push(
            format!("rail_irregularity_m[{}]", j + 1),
            VarType::Real,
            Causality::Input,
            Variability::Continuous,
            None,
            Some(0.0),
            (None, None),
            Some("m"),
            format!(
                "Vertical rail irregularity under wheelset {} (downward positive = a dip), \
                 held over the communication step",
                j + 1
            ),
            Binding::Irregularity(j),
        );
    }
    // --- outputs ---
    for j in 0..4 {
        b.output(
            format!("contact_force_n[{}]", j + 1),
            Some("N"),
            format!(
                "Wheel/rail contact force of wheelset {} (compression positive)",
                j + 1
            ),
            Output::ContactForce(j),
        );
    }
    b.output(
        "carbody_displacement_m".into(),
        Some("m"),
        "Car body vertical displacement Zv (downward positive)".into(),
        Output::VehicleDof(0),
    );
    b.output(
        "carbody_pitch_rad".into(),
        Some("rad"),
        "Car body pitch thv (front-down positive)".into(),
        Output::VehicleDof(1),
    );
    for k in 0..2 {
        b.output(
            format!("bogie_displacement_m[{}]", k + 1),
            Some("m"),
            format!(
                "Vertical displacement of bogie {} (downward positive)",
                k + 1
            ),
            Output::VehicleDof(2 + 2 * k),
        );
        b.output(
            format!("bogie_pitch_rad[{}]", k + 1),
            Some("rad"),
            format!("Pitch of bogie {} (front-down positive)", k + 1),
            Output::VehicleDof(3 + 2 * k),
        );
    }
    for j in 0..4 {
        b.output(
            format!("wheelset_displacement_m[{}]", j + 1),
            Some("m"),
            format!(
                "Vertical displacement of wheelset {} (downward positive)",
                j + 1
            ),
            Output::VehicleDof(6 + j),
        );
    }
    b.output(
        "carbody_acceleration_m_s2".into(),
        Some("m/s2"),
        "Car body vertical acceleration at its centre of mass (downward positive)".into(),
        Output::CarbodyAcceleration,
    );
    b.output(
        "x_front_m".into(),
        Some("m"),
        "Position of the leading wheelset along the track".into(),
        Output::XFront,
    );
    for j in 0..4 {
        b.output(
            format!("rail_displacement_under_wheel_m[{}]", j + 1),
            Some("m"),
            format!(
                "Rail displacement under wheelset {} (downward positive)",
                j + 1
            ),
            Output::RailUnderWheel(j),
        );
    }
    for i in 0..N_SENSORS {
        b.output(
            element_name("sensor_rail_displacement_m", i),
            Some("m"),
            format!(
                "Rail displacement at sensor {k} (at sensor_x_m[{k}], downward positive)",
                k = i + 1
            ),
            Output::Sensor(i),
        );
    }
    b.output(
        "coupling_iterations".into(),
        None,
        "Wheel/rail coupling iterations of the last internal time step".into(),
        Output::Iterations,
    );
    // --- fastener stiffness factors (after every other variable, so that the value
    // references of the variables above stay as they were) ---
    for i in 0..N_FASTENER_GAMMAS {
        let k = i + 1;
        b.push(
            element_name("fastener_stiffness_factor", i),
            VarType::Real,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            Some(1.0),
            (Some(0.0), Some(MAX_STIFFNESS_FACTOR)),
            None,
            format!(
                "Stiffness factor of fastener {k} counted from the rail start (1 = the first) \
                 (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)"
            ),
            Binding::FastenerStiffness(i),
        );
    }
    // --- the rail profile file (last, for the same reason) ---
    b.push(
        "rail_profile_file".into(),
        VarType::String,
        Causality::Parameter,
        Variability::Fixed,
        Some(Initial::Exact),
        None,
        (None, None),
        None,
        "Path of a rail profile CSV (header x_m,z_m; m, downward positive; absolute or relative \
         to the host's working directory), read at fmi2ExitInitializationMode; each wheel sees \
         it at its position, added to rail_irregularity_m[j]. Empty: a smooth rail"
            .into(),
        Binding::ProfileFile,
    );
    // --- track options (docs/model.md, "Track options"; last, for the same reason) ---
    b.int_param(
        "track.rail_beam",
        "Beam theory of the rail: 0 = Euler-Bernoulli (the paper's Hermite elements), \
         1 = Timoshenko (shear deformation and rotary inertia, Friedman & Kosmatka 1993)",
        |s| match s.track.rail_beam {
            RailBeamTheory::EulerBernoulli => 0,
            RailBeamTheory::Timoshenko => 1,
        },
        |s, v| {
            s.track.rail_beam = if v == 0 {
                RailBeamTheory::EulerBernoulli
            } else {
                RailBeamTheory::Timoshenko
            }
        },
        (0.0, 1.0),
    );
    real!(
        "track.rail_shear_coefficient",
        None,
        "Timoshenko shear coefficient kappa of the rail section (dimensionless; used only with track.rail_beam = 1)",
        track.rail_shear_coefficient,
        (Some(0.1), Some(1.0))
    );
    real!(
        "track.rail_area_m2",
        Some("m2"),
        "Cross-section area of the rail A_r (60E1: 7.67e-3 m2; used only with track.rail_beam = 1)",
        track.rail_area_m2,
        (Some(1e-4), Some(5e-2))
    );
    real!(
        "track.rail_shear_modulus_pa",
        Some("Pa"),
        "Shear modulus of the rail G_r, E/3 .. E/2 (used only with track.rail_beam = 1)",
        track.rail_shear_modulus_pa,
        pos
    );
    b.int_param(
        "track.rail_rotary_inertia",
        "Whether the Timoshenko rail carries the rotary inertia of its sections m_r I_r / A_r: \
         1 = yes (a full Timoshenko beam), 0 = shear deformation only (used only with \
         track.rail_beam = 1)",
        |s| u32::from(s.track.rail_rotary_inertia),
        |s, v| s.track.rail_rotary_inertia = v != 0,
        (0.0, 1.0),
    );
    real!(
        "track.pad_length_m",
        Some("m"),
        "Rail pad length along the rail, 0 .. track.fastener_spacing_m: each fastener's stiffness and damping spread uniformly over it (0 = point fasteners, the paper's model)",
        track.pad_length_m,
        nonneg
    );
    // --- how the profile file's points are read (last, for the same reason) ---
    b.push(
        "rail_profile_interpolation".into(),
        VarType::Integer,
        Causality::Parameter,
        Variability::Fixed,
        Some(Initial::Exact),
        Some(0.0),
        (Some(0.0), Some(1.0)),
        None,
        "How the points of rail_profile_file are read between them: 0 = linearly, 1 = through \
         the natural cubic spline that passes through them (slope and curvature continuous; \
         for measured profiles, whose linear reading puts a kink at every point). 1 needs a \
         rail_profile_file"
            .into(),
        Binding::ProfileInterpolation,
    );

    let by_name = b.vars.iter().map(|v| (v.name.clone(), v.vr)).collect();
    let guid = guid_of(&b.vars);
    Table {
        vars: b.vars,
        by_name,
        guid,
    }
}

/// SHA-256 of a canonical text of every field of every variable and unit.
fn guid_of(vars: &[Variable]) -> String {
    let mut h = Sha256::new();
    h.update(format!("railtwin-fmu-table v1 {MODEL_IDENTIFIER}\n"));
    for u in UNITS {
        h.update(format!("unit {} {:?}\n", u.name, u.base));
    }
    for v in vars {
        let bits = |x: Option<f64>| x.map(f64::to_bits);
        h.update(format!(
            "{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{}|{:?}\n",
            v.name,
            v.vr,
            v.ty,
            v.causality,
            v.variability,
            v.initial,
            bits(v.start),
            bits(v.min),
            bits(v.max),
            v.unit,
            v.description,
            binding_tag(&v.binding),
        ));
    }
    let d = h.finalize();
    let x: String = d.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    )
}

/// A text naming a binding (function pointers have no stable text).
fn binding_tag(b: &Binding) -> String {
    match b {
        Binding::ScenarioReal { .. } => "scenario-real".into(),
        Binding::ScenarioInt { .. } => "scenario-int".into(),
        Binding::FastenerGamma(i) => format!("gamma {i}"),
        Binding::FastenerStiffness(i) => format!("stiffness factor {i}"),
        Binding::SensorX(i) => format!("sensor {i}"),
        Binding::Irregularity(j) => format!("irregularity {j}"),
        Binding::ProfileFile => "profile file".into(),
        Binding::ProfileInterpolation => "profile interpolation".into(),
        Binding::Output(o) => format!("{o:?}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_vrs_are_unique_and_vr_is_position() {
        let t = table();
        let mut names = std::collections::HashSet::new();
        for (i, v) in t.vars.iter().enumerate() {
            assert_eq!(v.vr as usize, i);
            assert!(names.insert(v.name.clone()), "duplicate {}", v.name);
        }
    }

    #[test]
    fn paper_failed_fastener_is_gamma_169() {
        // (65.2 - (-39.8)) / 0.625 = 168 spacings from the rail start: the 169th fastener,
        // counting the one at the rail start as the first.
        let t = table();
        let v = t.get(t.vr_of("fastener_gamma[169]").unwrap()).unwrap();
        assert_eq!(v.start, Some(1.0));
        let ones = t
            .vars
            .iter()
            .filter(|v| matches!(v.binding, Binding::FastenerGamma(_)) && v.start != Some(0.0))
            .count();
        assert_eq!(ones, 1);
    }

    #[test]
    fn indexed_names_count_from_1() {
        let t = table();
        for base in [
            "fastener_gamma",
            "fastener_stiffness_factor",
            "sensor_x_m",
            "sensor_rail_displacement_m",
            "contact_force_n",
            "rail_irregularity_m",
        ] {
            assert!(t.vr_of(&format!("{base}[0]")).is_none(), "{base}[0]");
            assert!(t.vr_of(&format!("{base}[1]")).is_some(), "{base}[1]");
        }
        assert!(t.vr_of("fastener_gamma[512]").is_some());
        assert!(t.vr_of("fastener_gamma[513]").is_none());
        assert!(t.vr_of("sensor_x_m[16]").is_some());
        assert!(t.vr_of("sensor_x_m[17]").is_none());
    }

    #[test]
    fn default_rail_has_265_fasteners() {
        // 165 m of rail / 0.625 m = 264 spacings, so 265 fasteners including both ends.
        let p = fastener_positions_m(&Scenario::default());
        assert_eq!(p.len(), 265);
        assert!((p[0] + 39.8).abs() < 1e-12);
        assert!((p[264] - 125.2).abs() < 1e-9);
    }

    #[test]
    fn every_unit_used_is_declared() {
        for v in &table().vars {
            if let Some(u) = v.unit {
                assert!(UNITS.iter().any(|d| d.name == u), "{} uses {u}", v.name);
            }
        }
    }
}
