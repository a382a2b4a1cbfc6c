//! A black-box forward model: an FMI 2.0 co-simulation FMU loaded by `railtwin-host`.
//!
//! It implements [`ForwardModel::predict`] only; the Jacobian comes from the trait's default
//! central finite differences (the perturbed runs in parallel, one FMU instance each).
//!
//! The FMU is driven by names (the railtwin FMU's variable table, structured naming):
//! - every scalar key of the experiment's scenario (`run.speed_kmh`, `track.x_start_m`, ...)
//!   that the FMU has as a parameter is set to the scenario's value;
//! - `fastener_gamma[i + 1]` for the fastener of index i (counted from 0 from the first
//!   fastener at or after `track.x_start_m`, the index of result.json; the FMU's names count
//!   from 1): every one is set to 0, then the candidates to their gamma (all fasteners outside
//!   the search range are healthy);
//! - wayside rail displacement sensors take the slots `sensor_x_m[s]` (s = 1, 2, ...) and are
//!   read from `sensor_rail_displacement_m[s]`; unused slots are put on the first sensor;
//! - on-board: `contact_force_n[w]`, `rail_displacement_under_wheel_m[w]` (w = 1..4);
//! - a rail profile of the scenario (`[irregularity]`) is written, as the model samples it,
//!   to a temporary CSV that the String parameter `rail_profile_file` names.
//!
//! Each sample time is a communication point (the FMU lands on it exactly); t = 0 is read
//! after initialization (the static start).

use std::sync::atomic::{AtomicU64, Ordering};

use nalgebra::DVector;
use railtwin_host::{Fmu, StepResult};

use crate::error::IdentifyError;
use crate::experiment::{Candidate, ExperimentSet, Place, Quantity};
use crate::forward::{ForwardModel, ScenarioRunner};
use railtwin_model::rail::RailBeam;
use railtwin_model::Scenario;

/// How one sensor is read from the FMU.
#[derive(Debug, Clone)]
struct Output {
    name: String,
}

#[derive(Debug, Clone)]
struct FmuPass {
    /// (name, value) of the parameters set at initialization.
    parameters: Vec<(String, f64)>,
    /// (name, value) of the sensor slots among them.
    slots: Vec<(String, f64)>,
    outputs: Vec<Output>,
    times_s: Vec<f64>,
    /// The CSV of the pass's rail profile, for `rail_profile_file`.
    profile_file: Option<String>,
}

/// An FMU as a [`ForwardModel`] (black box, finite-difference Jacobian).
pub struct FmuModel {
    fmu: Fmu,
    /// The FMU's parameters, by name.
    parameter_names: std::collections::HashSet<String>,
    /// Number of `fastener_stiffness_factor[k]` parameters (k = 1 ..).
    n_factors: usize,
    passes: Vec<FmuPass>,
    candidates: Vec<Candidate>,
    n_gammas: usize,
    n_outputs: usize,
    runs: AtomicU64,
    /// The temporary profile CSVs (removed when the model is dropped).
    _profiles: Vec<tempfile::TempPath>,
}

fn fmu_err(e: railtwin_host::HostError) -> IdentifyError {
    IdentifyError::Fmu(e.to_string())
}

/// The FMU's String parameter naming a rail profile CSV.
const PROFILE_FILE: &str = "rail_profile_file";

/// A rail profile as a temporary CSV (`x_m,z_m`, shortest round-trip floats: read back it is
/// the same profile bit for bit).
fn write_profile(p: &railtwin_model::RailProfile) -> Result<tempfile::TempPath, IdentifyError> {
    use std::io::Write;
    let io = |e: std::io::Error| {
        IdentifyError::Fmu(format!("cannot write the rail profile for the FMU: {e}"))
    };
    let mut f = tempfile::Builder::new()
        .prefix("railtwin-profile-")
        .suffix(".csv")
        .tempfile()
        .map_err(io)?;
    let mut text = String::from("x_m,z_m\n");
    for (x, z) in p.x_m.iter().zip(&p.z_m) {
        text.push_str(&format!("{x:?},{z:?}\n"));
    }
    f.write_all(text.as_bytes()).map_err(io)?;
    Ok(f.into_temp_path())
}

/// Scalar `section.key` values of a scenario.
fn scenario_parameters(sc: &railtwin_model::Scenario) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    if let Ok(serde_json::Value::Object(sections)) = serde_json::to_value(sc) {
        for (section, v) in sections {
            if let serde_json::Value::Object(keys) = v {
                for (key, val) in keys {
                    let x = match val {
                        serde_json::Value::Number(n) => n.as_f64(),
                        serde_json::Value::Bool(b) => Some(if b { 1.0 } else { 0.0 }),
                        _ => None,
                    };
                    if let Some(x) = x {
                        out.push((format!("{section}.{key}"), x));
                    }
                }
            }
        }
    }
    out
}

impl FmuModel {
    /// Opens the FMU at `path` for the experiments of `set`.
    pub fn new(path: &std::path::Path, set: &ExperimentSet) -> Result<Self, IdentifyError> {
        // An FMU that cannot be opened (missing, not a zip, no usable model description or
        // binary) is bad input, not a failed run.
        let fmu = Fmu::open(path)
            .map_err(|e| IdentifyError::bad(path, "FMU", format!("cannot open the FMU: {e}")))?;
        let md = fmu.description().clone();
        let has_param = |name: &str| {
            md.variable(name)
                .is_some_and(|v| v.causality == "parameter")
        };
        let n_gammas = (1..)
            .take_while(|k| md.variable(&format!("fastener_gamma[{k}]")).is_some())
            .count();
        let n_factors = (1..)
            .take_while(|k| has_param(&format!("fastener_stiffness_factor[{k}]")))
            .count();
        let parameter_names = md
            .variables
            .iter()
            .filter(|v| v.causality == "parameter")
            .map(|v| v.name.clone())
            .collect();
        if let Some(c) = set.candidates.iter().find(|c| c.index >= n_gammas) {
            return Err(IdentifyError::bad(
                &set.path,
                "search",
                format!(
                    "the FMU {} has fastener_gamma[1 .. {n_gammas}]; the fastener at {} m (index {}) is fastener_gamma[{}]",
                    path.display(),
                    c.x_m,
                    c.index,
                    c.index + 1
                ),
            ));
        }
        let mut passes = Vec::new();
        let mut n_outputs = 0;
        let mut profiles = Vec::new();
        for e in &set.experiments {
            let profile_file = match &e.scenario.irregularity {
                None => None,
                Some(_) if !has_param(PROFILE_FILE) => {
                    return Err(IdentifyError::bad(
                        &set.path,
                        "scenario.irregularity",
                        format!(
                            "the experiment has a rail profile but the FMU {} has no {PROFILE_FILE} parameter",
                            path.display()
                        ),
                    ))
                }
                Some(irr) => {
                    let t = &e.scenario.track;
                    let tmp = write_profile(&irr.profile(t.x_start_m, t.x_end_m))?;
                    let name = tmp.to_string_lossy().into_owned();
                    profiles.push(tmp);
                    Some(name)
                }
            };
            let mut parameters: Vec<(String, f64)> = scenario_parameters(&e.scenario)
                .into_iter()
                .filter(|(n, _)| has_param(n))
                .collect();
            let mut outputs = Vec::new();
            let mut slots = Vec::new();
            let mut slot: usize = 0;
            let mut first_x = None;
            for s in &e.sensors {
                let name = match (s.quantity, s.place) {
                    (Quantity::RailDisplacement, Place::Rail { x_m }) => {
                        let p = format!("sensor_x_m[{}]", slot + 1);
                        if !has_param(&p) {
                            // The experiment does not fit this FMU: bad input, not a failed run.
                            let n_rail = e
                                .sensors
                                .iter()
                                .filter(|s| s.quantity == Quantity::RailDisplacement)
                                .count();
                            return Err(IdentifyError::bad(
                                &set.path,
                                "sensors",
                                format!(
                                    "{n_rail} rail displacement sensors, but the FMU {} has {slot} rail sensor slots (sensor_x_m[1..{slot}]), so sensor {} has none: use at most {slot} rail displacement sensors with --fmu (e.g. railtwin synth with fewer sensors: a larger --wayside-every or a shorter --from/--to stretch), or identify without --fmu (the in-process model takes any number)",
                                    path.display(),
                                    s.column
                                ),
                            ));
                        }
                        parameters.push((p.clone(), x_m));
                        slots.push((p, x_m));
                        first_x.get_or_insert(x_m);
                        slot += 1;
                        format!("sensor_rail_displacement_m[{slot}]")
                    }
                    (Quantity::ContactForce, Place::Wheelset(w)) => {
                        format!("contact_force_n[{}]", w + 1)
                    }
                    (Quantity::RailDeflectionUnderWheel, Place::Wheelset(w)) => {
                        format!("rail_displacement_under_wheel_m[{}]", w + 1)
                    }
                    (q, _) => {
                        return Err(IdentifyError::bad(
                            &set.path,
                            "sensors",
                            format!(
                                "sensor {}: {} is not an output of the FMU {}",
                                s.column,
                                q.name(),
                                path.display()
                            ),
                        ))
                    }
                };
                if md.variable(&name).is_none() {
                    return Err(IdentifyError::Fmu(format!("the FMU has no output {name}")));
                }
                outputs.push(Output { name });
            }
            let park =
                first_x.unwrap_or(0.5 * (e.scenario.track.x_start_m + e.scenario.track.x_end_m));
            let mut k = slot + 1;
            while has_param(&format!("sensor_x_m[{k}]")) {
                parameters.push((format!("sensor_x_m[{k}]"), park));
                slots.push((format!("sensor_x_m[{k}]"), park));
                k += 1;
            }
            n_outputs += outputs.len() * e.times_s.len();
            passes.push(FmuPass {
                parameters,
                slots,
                outputs,
                times_s: e.times_s.clone(),
                profile_file,
            });
        }
        Ok(Self {
            fmu,
            parameter_names,
            n_factors,
            passes,
            candidates: set.candidates.clone(),
            n_gammas,
            n_outputs,
            runs: AtomicU64::new(0),
            _profiles: profiles,
        })
    }

    fn run_pass(
        &self,
        p: &FmuPass,
        gamma: &[f64],
        out: &mut Vec<f64>,
    ) -> Result<(), IdentifyError> {
        let gammas: Vec<(usize, f64)> = self
            .candidates
            .iter()
            .zip(gamma)
            .map(|(c, g)| (c.index, g.clamp(0.0, 1.0)))
            .collect();
        let values = self.simulate(p, &p.parameters, &gammas, &[], &p.times_s)?;
        out.extend_from_slice(&values);
        Ok(())
    }

    /// One run: `parameters`, every gamma 0 but `gammas` (index, gamma), every stiffness
    /// factor 1 but `factors` (index, factor); the outputs of `p` at the increasing
    /// `times_s`, sensor by sensor.
    fn simulate(
        &self,
        p: &FmuPass,
        parameters: &[(String, f64)],
        gammas: &[(usize, f64)],
        factors: &[(usize, f64)],
        times_s: &[f64],
    ) -> Result<Vec<f64>, IdentifyError> {
        self.runs.fetch_add(1, Ordering::Relaxed);
        let n = times_s.len();
        let mut inst = self.fmu.instantiate("identify").map_err(fmu_err)?;
        let t_end = times_s.last().copied().unwrap_or(0.0);
        inst.setup_experiment(0.0, Some(t_end)).map_err(fmu_err)?;
        inst.enter_initialization_mode().map_err(fmu_err)?;
        for (name, v) in parameters {
            inst.set_by_name(name, *v).map_err(fmu_err)?;
        }
        if let Some(f) = &p.profile_file {
            inst.set_string_by_name(PROFILE_FILE, f).map_err(fmu_err)?;
        }
        // Names count from 1: fastener index i is fastener_gamma[i + 1].
        for k in 1..=self.n_gammas {
            inst.set_real_by_name(&format!("fastener_gamma[{k}]"), 0.0)
                .map_err(fmu_err)?;
        }
        for (i, g) in gammas {
            inst.set_real_by_name(&format!("fastener_gamma[{}]", i + 1), *g)
                .map_err(fmu_err)?;
        }
        for (i, f) in factors {
            inst.set_real_by_name(&format!("fastener_stiffness_factor[{}]", i + 1), *f)
                .map_err(fmu_err)?;
        }
        inst.exit_initialization_mode().map_err(fmu_err)?;
        let vrs: Vec<u32> = p
            .outputs
            .iter()
            .map(|o| inst.vr(&o.name))
            .collect::<Result<_, _>>()
            .map_err(fmu_err)?;
        let mut values = vec![0.0; p.outputs.len() * n];
        let mut t = 0.0;
        for (k, &tk) in times_s.iter().enumerate() {
            if tk > t {
                if inst.do_step(t, tk - t).map_err(fmu_err)? == StepResult::Discarded {
                    return Err(IdentifyError::Fmu(format!(
                        "the FMU stopped early at t = {tk} s"
                    )));
                }
                t = tk;
            }
            let y = inst.get_real(&vrs).map_err(fmu_err)?;
            for (s, v) in y.iter().enumerate() {
                values[s * n + k] = *v;
            }
        }
        inst.terminate().map_err(fmu_err)?;
        Ok(values)
    }
}

impl ScenarioRunner for FmuModel {
    fn run_scenario(
        &self,
        pass: usize,
        sc: &Scenario,
        times_s: &[f64],
    ) -> Result<Vec<f64>, IdentifyError> {
        let p = &self.passes[pass];
        let mut parameters: Vec<(String, f64)> = scenario_parameters(sc)
            .into_iter()
            .filter(|(n, _)| self.parameter_names.contains(n))
            .collect();
        parameters.extend(p.slots.iter().cloned());
        let rail = RailBeam::new(sc);
        let tol = 1e-6 * sc.track.fastener_spacing_m;
        let index_of = |x: f64| rail.fasteners.iter().position(|f| (f.x_m - x).abs() <= tol);
        let mut gammas = Vec::new();
        for ff in &sc.track.failed_fasteners {
            if let Some(i) = index_of(ff.x_m).filter(|&i| i < self.n_gammas) {
                gammas.push((i, ff.gamma));
            }
        }
        let mut factors = Vec::new();
        for fs in &sc.track.fastener_stiffness {
            let i = index_of(fs.x_m).filter(|&i| i < self.n_factors).ok_or_else(|| {
                IdentifyError::Fmu(format!(
                    "the FMU has fastener_stiffness_factor[1 .. {}]: the fastener at {} m is beyond them",
                    self.n_factors,
                    fs.x_m
                ))
            })?;
            if (fs.damping_factor - 1.0).abs() > 1e-12 {
                return Err(IdentifyError::Fmu(format!(
                    "the FMU scales a fastener's stiffness only (fastener_stiffness_factor[{}]); a damping factor of {} at {} m cannot be set",
                    i + 1,
                    fs.damping_factor,
                    fs.x_m
                )));
            }
            factors.push((i, fs.factor));
        }
        // the FMU steps forward only: the times in order, each once
        let mut order: Vec<usize> = (0..times_s.len()).collect();
        order.sort_by(|&a, &b| times_s[a].total_cmp(&times_s[b]));
        let mut sorted: Vec<f64> = order.iter().map(|&k| times_s[k].max(0.0)).collect();
        sorted.dedup();
        let v = self.simulate(p, &parameters, &gammas, &factors, &sorted)?;
        let (ns, n) = (p.outputs.len(), sorted.len());
        let mut out = vec![0.0; ns * times_s.len()];
        for (k, &t) in times_s.iter().enumerate() {
            let j = sorted.partition_point(|&x| x < t.max(0.0)).min(n - 1);
            for s in 0..ns {
                out[s * times_s.len() + k] = v[s * n + j];
            }
        }
        Ok(out)
    }
}

impl ForwardModel for FmuModel {
    fn n_params(&self) -> usize {
        self.candidates.len()
    }

    fn n_outputs(&self) -> usize {
        self.n_outputs
    }

    fn predict(&self, gamma: &[f64]) -> Result<DVector<f64>, IdentifyError> {
        let mut out = Vec::with_capacity(self.n_outputs);
        for p in &self.passes {
            self.run_pass(p, gamma, &mut out)?;
        }
        Ok(DVector::from_vec(out))
    }

    fn forward_runs(&self) -> u64 {
        self.runs.load(Ordering::Relaxed)
    }

    fn scenario_runner(&self) -> Option<&dyn ScenarioRunner> {
        Some(self)
    }
}
