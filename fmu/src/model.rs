//! The model glue: railtwin-model behind the [`Model`] trait of the FMI layer.
//!
//! Values of parameters and inputs are held by value reference. At
//! `fmi2ExitInitializationMode` (or at the first read of an output in initialization mode) a
//! [`Scenario`] is built from them and a [`Simulation`] started in static equilibrium. A
//! communication step `[t, t + h]` is `Simulation::advance_to(t + h - t_start)`: full internal
//! steps of `run.dt_s`, and no internal step shorter than 1 % of it (a rest within 1e-6 of
//! `run.dt_s` is rounding and dropped; a rest below 1 % is folded into the last full step; a
//! rest from 1 % to 100 % is one shorter step landing on `t + h`); the model's time is
//! `anchor + n * dt`, never accumulated.

use railtwin_model::{
    FailedFastener, FastenerStiffness, ModelError, ModelState, Scenario, Simulation,
};
use serde::{Deserialize, Serialize};

use crate::fmi::{Model, StepOutcome};
use crate::text::num;
use crate::variables::{
    default_sensor_x_m, element_name, fastener_positions_m, table, Binding, Causality, Output,
    Variable, N_FASTENER_GAMMAS, N_SENSORS,
};
pub use crate::variables_fmi3::ArrayKind;

/// The railtwin model as an FMU model.
pub struct RailtwinModel {
    /// Parameter and input values by value reference (outputs: unused, 0).
    values: Vec<f64>,
    /// The running model, once built.
    sim: Option<Simulation>,
    /// A parameter changed since `sim` was built.
    dirty: bool,
    start_time_s: f64,
    irregularity_vr: [u32; 4],
    /// `rail_profile_file`: path of a rail profile CSV ("" = none).
    profile_file: String,
    /// FMI 3.0: the fastener and sensor arrays, of any length (their structural parameters
    /// `n_fasteners`, `n_sensors`); the table's `fastener_gamma[i]`, ... entries of `values`
    /// are then unused. `None` (FMI 2.0): those values are the table's scalars in `values`.
    arrays: Option<Arrays>,
}

/// The per-fastener and per-sensor parameters as arrays (FMI 3.0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Arrays {
    /// `fastener_gamma`: invalidation factor of fastener i from the rail start.
    pub gamma: Vec<f64>,
    /// `fastener_stiffness_factor`: stiffness factor of fastener i.
    pub stiffness_factor: Vec<f64>,
    /// `sensor_x_m`: positions of the rail sensors, m.
    pub sensor_x_m: Vec<f64>,
}

impl Arrays {
    /// The arrays of the table's scalars in `values` (FMI 2.0), or of the start values.
    pub fn from_values(values: &[f64]) -> Self {
        let mut a = Arrays {
            gamma: vec![0.0; N_FASTENER_GAMMAS],
            stiffness_factor: vec![1.0; N_FASTENER_GAMMAS],
            sensor_x_m: vec![0.0; N_SENSORS],
        };
        for v in &table().vars {
            let x = values[v.vr as usize];
            match v.binding {
                Binding::FastenerGamma(i) => a.gamma[i] = x,
                Binding::FastenerStiffness(i) => a.stiffness_factor[i] = x,
                Binding::SensorX(i) => a.sensor_x_m[i] = x,
                _ => {}
            }
        }
        a
    }

    /// The array of a kind.
    pub fn get(&self, kind: ArrayKind) -> &Vec<f64> {
        match kind {
            ArrayKind::Gamma => &self.gamma,
            ArrayKind::StiffnessFactor => &self.stiffness_factor,
            ArrayKind::SensorX => &self.sensor_x_m,
        }
    }

    fn get_mut(&mut self, kind: ArrayKind) -> &mut Vec<f64> {
        match kind {
            ArrayKind::Gamma => &mut self.gamma,
            ArrayKind::StiffnessFactor => &mut self.stiffness_factor,
            ArrayKind::SensorX => &mut self.sensor_x_m,
        }
    }

    /// Resizes the fastener arrays (new fasteners healthy, factor 1) or the sensor array (new
    /// sensors at their default positions, [`default_sensor_x_m`]).
    pub fn resize(&mut self, fasteners: Option<usize>, sensors: Option<usize>) {
        if let Some(n) = fasteners {
            self.gamma.resize(n, 0.0);
            self.stiffness_factor.resize(n, 1.0);
        }
        if let Some(n) = sensors {
            let old = self.sensor_x_m.len();
            self.sensor_x_m.truncate(n);
            self.sensor_x_m.extend((old..n).map(default_sensor_x_m));
        }
    }
}

/// A saved state: every parameter and input value, and the model's dynamic state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Snapshot {
    /// Parameter and input values by value reference.
    pub values: Vec<f64>,
    /// The dynamic state, if the model was built.
    pub model_state: Option<ModelState>,
    /// FMI 3.0: the fastener and sensor arrays (absent in the states of FMI 2.0 instances).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arrays: Option<Arrays>,
    /// `rail_profile_file` (absent in states of older builds: none).
    #[serde(default)]
    pub profile_file: String,
}

impl RailtwinModel {
    /// The scenario the current parameter values describe (validated).
    pub fn scenario(&self) -> Result<Scenario, String> {
        let mut sc = match &self.arrays {
            Some(a) => scenario_from(&self.values, a),
            None => scenario_from_values(&self.values),
        }?;
        let cubic = table()
            .vars
            .iter()
            .find(|v| matches!(v.binding, Binding::ProfileInterpolation))
            .is_some_and(|v| self.values[v.vr as usize] != 0.0);
        if cubic && self.profile_file.is_empty() {
            return Err(
                "rail_profile_interpolation = 1 reads the points of rail_profile_file, and no \
                 rail_profile_file is given: give one, or leave rail_profile_interpolation at 0"
                    .into(),
            );
        }
        if !self.profile_file.is_empty() {
            let path = &self.profile_file;
            let bytes = std::fs::read(path)
                .map_err(|e| format!("rail_profile_file: cannot read {path}: {e}"))?;
            sc.set_profile_csv(&bytes, path)
                .map(|()| {
                    if let Some(irr) = sc.irregularity.as_mut() {
                        irr.interpolation = if cubic {
                            railtwin_model::Interpolation::Cubic
                        } else {
                            railtwin_model::Interpolation::Linear
                        };
                    }
                })
                .and_then(|()| sc.validate())
                .map_err(|e| format!("rail_profile_file: {e}"))?;
        }
        Ok(sc)
    }

    /// Switches to FMI 3.0 arrays (of the start values' lengths, 512 fasteners and 16 sensors).
    pub fn use_arrays(&mut self) {
        self.arrays = Some(Arrays::from_values(&self.values));
        self.dirty = true;
    }

    /// The FMI 3.0 arrays, if this model uses them.
    pub fn arrays(&self) -> Option<&Arrays> {
        self.arrays.as_ref()
    }

    /// Resizes the FMI 3.0 arrays (a structural parameter changed).
    pub fn resize_arrays(&mut self, fasteners: Option<usize>, sensors: Option<usize>) {
        if let Some(a) = &mut self.arrays {
            a.resize(fasteners, sensors);
            self.dirty = true;
        }
    }

    /// Sets element `i` of an FMI 3.0 array (checked by the caller for range and phase).
    pub fn set_array_element(&mut self, kind: ArrayKind, i: usize, x: f64) {
        if let Some(a) = &mut self.arrays {
            if let Some(e) = a.get_mut(kind).get_mut(i) {
                *e = x;
                self.dirty = true;
            }
        }
    }

    /// The rail displacement at every sensor, m (builds the model in initialization mode).
    pub fn sensor_displacements_m(&mut self) -> Result<Vec<f64>, String> {
        let sim = self.ensure_sim()?;
        let xs = sim.scenario().output.rail_sensors_x_m.clone();
        Ok(xs.iter().map(|&x| sim.rail_displacement_at_m(x)).collect())
    }

    /// The running simulation, if built.
    pub fn simulation(&self) -> Option<&Simulation> {
        self.sim.as_ref()
    }

    fn ensure_sim(&mut self) -> Result<&mut Simulation, String> {
        if self.sim.is_none() || self.dirty {
            let sc = self.scenario()?;
            let mut sim = Simulation::new(&sc).map_err(|e| e.to_string())?;
            let r = self.irregularity();
            if r != [0.0; 4] {
                sim.set_irregularity_m(r).map_err(|e| e.to_string())?;
                sim.static_start().map_err(|e| e.to_string())?;
            }
            self.sim = Some(sim);
            self.dirty = false;
        }
        Ok(self.sim.as_mut().expect("built above"))
    }

    fn irregularity(&self) -> [f64; 4] {
        self.irregularity_vr.map(|vr| self.values[vr as usize])
    }
}

/// Scenario error messages name scenario keys; name the FMU variables instead where they
/// differ (the scenario's 0-based `output.rail_sensors_x_m[i]` is `sensor_x_m[i + 1]`; the
/// `k`-th entry of the failed fastener or stiffness list is the variable `fastener_gamma[i + 1]`
/// or `fastener_stiffness_factor[i + 1]` it was built from: FMI names count from 1).
fn rename_keys(
    msg: &str,
    n_sensors: usize,
    gamma_of_entry: &[usize],
    factor_of_entry: &[usize],
) -> String {
    let mut out = msg.to_string();
    for i in 0..n_sensors {
        // `output.rail_sensors_x_m[i]` with its bracket closed: `[1]` does not match `[10]`,
        // and a replaced name no longer starts with `output.`, so none is renamed twice.
        out = out.replace(
            &format!("output.rail_sensors_x_m[{i}]"),
            &element_name("sensor_x_m", i),
        );
    }
    for (list, var, map) in [
        ("track.failed_fasteners", "fastener_gamma", gamma_of_entry),
        (
            "track.fastener_stiffness",
            "fastener_stiffness_factor",
            factor_of_entry,
        ),
    ] {
        for (k, i) in map.iter().enumerate() {
            for field in [".gamma", ".factor", ".x_m"] {
                out = out.replace(&format!("{list}[{k}]{field}"), &element_name(var, *i));
            }
        }
    }
    out
}

/// Builds and validates the scenario of a vector of values (by value reference; FMI 2.0).
pub fn scenario_from_values(values: &[f64]) -> Result<Scenario, String> {
    scenario_from(values, &Arrays::from_values(values))
}

/// Builds and validates the scenario of the scalar values (by value reference) and the
/// per-fastener and per-sensor arrays (of any length).
pub fn scenario_from(values: &[f64], arrays: &Arrays) -> Result<Scenario, String> {
    let t = table();
    let mut sc = Scenario::default();
    for v in &t.vars {
        let x = values[v.vr as usize];
        match v.binding {
            Binding::ScenarioReal { set, .. } => set(&mut sc, x),
            Binding::ScenarioInt { set, .. } => set(&mut sc, x as u32),
            Binding::FastenerGamma(_)
            | Binding::FastenerStiffness(_)
            | Binding::SensorX(_)
            | Binding::Irregularity(_)
            | Binding::ProfileFile
            | Binding::ProfileInterpolation
            | Binding::Output(_) => {}
        }
    }
    let (gammas, factors, sensors) = (&arrays.gamma, &arrays.stiffness_factor, &arrays.sensor_x_m);
    // The FMU runs until the host stops it: no run length (a vehicle reaching the rail end
    // is an early stop, fmi2Discard).
    sc.run.distance_m = 0.0;
    sc.output.rail_sensors_x_m.clone_from(sensors);
    // The scenario's run-length rule (the front wheelset stays on the rail over
    // run.distance_m) would name run.distance_m, which the FMU does not have: check the start.
    let (x0, x_end) = (sc.run.x_front_start_m, sc.track.x_end_m);
    if x0.is_finite() && x_end.is_finite() && x0 >= x_end {
        return Err(format!(
            "invalid parameter run.x_front_start_m = {}: allowed is < track.x_end_m = {} m, \
             so that the front wheelset starts on the rail",
            num(x0),
            num(x_end)
        ));
    }
    let positions = fastener_positions_m(&sc);
    let (mut gamma_of_entry, mut factor_of_entry) = (Vec::new(), Vec::new());
    sc.track.failed_fasteners.clear();
    for (i, &g) in gammas.iter().enumerate() {
        if g == 0.0 {
            continue;
        }
        let Some(&x_m) = positions.get(i) else {
            return Err(format!(
                "{} = {}, but the configured rail [{}, {}] m has only {n} fasteners \
                 (fastener_gamma[1] .. fastener_gamma[{n}]); set it to 0 or lengthen the track",
                element_name("fastener_gamma", i),
                num(g),
                num(sc.track.x_start_m),
                num(sc.track.x_end_m),
                n = positions.len(),
            ));
        };
        sc.track
            .failed_fasteners
            .push(FailedFastener { x_m, gamma: g });
        gamma_of_entry.push(i);
    }
    sc.track.fastener_stiffness.clear();
    for (i, &f) in factors.iter().enumerate() {
        if f == 1.0 {
            continue;
        }
        let Some(&x_m) = positions.get(i) else {
            return Err(format!(
                "{} = {}, but the configured rail [{}, {}] m has only {n} fasteners \
                 (fastener_stiffness_factor[1] .. [{n}]); set it to 1 or lengthen the track",
                element_name("fastener_stiffness_factor", i),
                num(f),
                num(sc.track.x_start_m),
                num(sc.track.x_end_m),
                n = positions.len(),
            ));
        };
        sc.track.fastener_stiffness.push(FastenerStiffness {
            x_m,
            factor: f,
            damping_factor: 1.0,
        });
        factor_of_entry.push(i);
    }
    sc.validate().map_err(|e| {
        rename_keys(
            &e.to_string(),
            sensors.len(),
            &gamma_of_entry,
            &factor_of_entry,
        )
    })?;
    let elements = (sc.track.x_end_m - sc.track.x_start_m) / sc.element_length_m();
    if elements > MAX_RAIL_ELEMENTS as f64 {
        return Err(format!(
            "the rail [track.x_start_m, track.x_end_m] = [{}, {}] m with track.fastener_spacing_m = {} m and \
             track.elements_per_spacing = {} has {elements:.3e} elements; this FMU allows at most {MAX_RAIL_ELEMENTS} \
             (shorten the track or coarsen the mesh)",
            sc.track.x_start_m,
            sc.track.x_end_m,
            num(sc.track.fastener_spacing_m),
            sc.track.elements_per_spacing
        ));
    }
    Ok(sc)
}

/// Largest rail mesh the FMU builds (a guard against a host asking for kilometres of rail at
/// the finest mesh, which would exhaust memory instead of failing with a message).
pub const MAX_RAIL_ELEMENTS: usize = 1_000_000;

/// The start values of every variable, by value reference (outputs 0).
pub fn start_values() -> Vec<f64> {
    table()
        .vars
        .iter()
        .map(|v| v.start.unwrap_or(0.0))
        .collect()
}

fn read_output(sim: &Simulation, o: Output) -> f64 {
    match o {
        Output::ContactForce(j) => sim.contact_force_n()[j],
        Output::VehicleDof(k) => sim.vehicle_displacement()[k],
        Output::CarbodyAcceleration => sim.carbody_acceleration_m_s2(),
        Output::XFront => sim.x_front_m(),
        Output::RailUnderWheel(j) => sim.rail_displacement_under_wheels_m()[j],
        Output::Sensor(i) => sim.rail_displacement_at_m(sim.scenario().output.rail_sensors_x_m[i]),
        Output::Iterations => f64::from(sim.iterations()),
    }
}

/// Model errors that end a run the FMI 2.0 way (early stop) rather than as an error.
fn is_early_stop(e: &ModelError) -> bool {
    matches!(
        e,
        ModelError::VehicleOffRail { .. }
            | ModelError::CouplingNotConverged { .. }
            | ModelError::NonFinite { .. }
    )
}

impl Model for RailtwinModel {
    type Snapshot = Snapshot;

    fn guid() -> &'static str {
        table().guid()
    }

    fn new() -> Self {
        let t = table();
        let irregularity_vr = [1, 2, 3, 4].map(|j| {
            t.vr_of(&format!("rail_irregularity_m[{j}]"))
                .expect("the table has four irregularity inputs")
        });
        Self {
            values: start_values(),
            sim: None,
            dirty: true,
            start_time_s: 0.0,
            irregularity_vr,
            arrays: None,
            profile_file: String::new(),
        }
    }

    fn variable(vr: u32) -> Option<&'static Variable> {
        table().get(vr)
    }

    fn setup_experiment(&mut self, start_time_s: f64, _stop_time_s: Option<f64>) {
        self.start_time_s = start_time_s;
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        self.ensure_sim().map(|_| ())
    }

    fn get(&mut self, var: &Variable) -> Result<f64, String> {
        match var.binding {
            Binding::Output(o) => {
                let sim = self.ensure_sim()?;
                Ok(read_output(sim, o))
            }
            _ => Ok(self.values[var.vr as usize]),
        }
    }

    fn set(&mut self, var: &Variable, value: f64) -> Result<(), String> {
        self.values[var.vr as usize] = value;
        if var.causality == Causality::Parameter {
            self.dirty = true;
        }
        Ok(())
    }

    fn get_string(&self, var: &Variable) -> Result<String, String> {
        match var.binding {
            Binding::ProfileFile => Ok(self.profile_file.clone()),
            _ => Err(format!("{} is not a String variable", var.name)),
        }
    }

    fn set_string(&mut self, var: &Variable, value: &str) -> Result<(), String> {
        match var.binding {
            Binding::ProfileFile => {
                self.profile_file = value.to_string();
                self.dirty = true;
                Ok(())
            }
            _ => Err(format!("{} is not a String variable", var.name)),
        }
    }

    fn time_s(&self) -> f64 {
        self.start_time_s + self.sim.as_ref().map_or(0.0, Simulation::time_s)
    }

    fn do_step(&mut self, t_end_s: f64) -> Result<StepOutcome, String> {
        let target = t_end_s - self.start_time_s;
        let r = self.irregularity();
        let sim = self.ensure_sim()?;
        sim.set_irregularity_m(r).map_err(|e| e.to_string())?;
        match sim.advance_to(target) {
            Ok(_) => Ok(StepOutcome::Completed),
            Err(e) if is_early_stop(&e) => Ok(StepOutcome::Stopped {
                reason: e.to_string(),
            }),
            Err(e) => Err(e.to_string()),
        }
    }

    fn last_successful_time_s(&self) -> f64 {
        self.time_s()
    }

    fn snapshot(&self) -> Snapshot {
        Snapshot {
            values: self.values.clone(),
            model_state: match (&self.sim, self.dirty) {
                (Some(sim), false) => Some(sim.state().clone()),
                _ => None,
            },
            arrays: self.arrays.clone(),
            profile_file: self.profile_file.clone(),
        }
    }

    fn restore(&mut self, s: &Snapshot) -> Result<(), String> {
        let n = table().vars.len();
        if s.values.len() != n {
            return Err(format!(
                "the state holds {} values, this FMU has {n} variables",
                s.values.len()
            ));
        }
        if s.arrays.is_some() != self.arrays.is_some() {
            let v = |a: bool| if a { "FMI 3.0" } else { "FMI 2.0" };
            return Err(format!(
                "the state was saved by an {} instance; this is an {} instance",
                v(s.arrays.is_some()),
                v(self.arrays.is_some())
            ));
        }
        self.values.clone_from(&s.values);
        self.arrays.clone_from(&s.arrays);
        self.profile_file.clone_from(&s.profile_file);
        match &s.model_state {
            None => {
                self.sim = None;
                self.dirty = true;
            }
            Some(ms) => {
                let sc = self.scenario()?;
                let same = self.sim.as_ref().is_some_and(|sim| *sim.scenario() == sc);
                if !same {
                    self.sim = Some(Simulation::new(&sc).map_err(|e| e.to_string())?);
                }
                self.dirty = false;
                let sim = self.sim.as_mut().expect("built above");
                sim.set_state(ms).map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    }
}
