//! Python bindings of railtwin: the extension module `railtwin._railtwin`, wrapped by the
//! Python package `railtwin` (crates/railtwin-py/python/railtwin).
//!
//! A thin layer over the libraries: scenarios are read by the command line's own parser
//! (`railtwin_cli::scenario_file`), runs go through its run loop (`railtwin_cli::runner`) and
//! its time-history columns (`railtwin_cli::history`), synthetic measurements through
//! `railtwin synth`'s option checks (`railtwin_cli::cmd_synth::spec`), identification through
//! `railtwin_identify`. So every result and every message equals the CLI's. Each error is a
//! Python exception: bad input (the CLI's exit code 2) `railtwin.BadInputError`, a failed run
//! (exit code 1) `railtwin.RunError`, both `railtwin.RailtwinError`. The long calls release
//! the interpreter (`Python::detach`), so threads run them in parallel.

use std::path::{Path, PathBuf};

/// The command line's allocator (see its `main.rs`) for the module's own allocations: the
/// fits it runs allocate and free megabyte buffers at every model run.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

mod line;

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use railtwin_cli::cmd_identify::cli_error;
use railtwin_cli::cmd_synth::{self, SynthArgs};
use railtwin_cli::runner::{self, RunOptions};
use railtwin_cli::{scenario_file, CliError};
use railtwin_identify::experiment::Quantity;
use railtwin_identify::experiment::Tables;
use railtwin_identify::synth;
use railtwin_identify::{
    identify as run_identify, ExperimentSet, IdentifyError, InProcessModel, Options,
};
use railtwin_model::FailedFastener;

/// The Python exception for a CLI error: `BadInputError` for bad input (exit code 2),
/// `RunError` otherwise; the message is the CLI's (`error: ` left out).
fn py_err(py: Python<'_>, e: &CliError) -> PyErr {
    let class = if e.exit_code() == 2 {
        "BadInputError"
    } else {
        "RunError"
    };
    raise(py, class, e.chain())
}

/// An exception of `railtwin._errors` (the package defines them in Python, so that they
/// derive from both `RailtwinError` and `ValueError` or `RuntimeError`).
fn raise(py: Python<'_>, class: &str, message: String) -> PyErr {
    let made = py
        .import("railtwin._errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1((message.clone(),)));
    match made {
        Ok(exc) => PyErr::from_value(exc),
        // the package is not importable (the extension loaded on its own): a plain ValueError
        Err(_) => pyo3::exceptions::PyValueError::new_err(message),
    }
}

/// A bad-input error with a message.
fn bad_input(py: Python<'_>, message: String) -> PyErr {
    raise(py, "BadInputError", message)
}

/// A run scenario: every input of a simulation, with the paper's values as defaults.
///
/// `Scenario()` is the paper's gamma = 1 case at 80 km/h; `Scenario.from_file(path)` reads a
/// TOML scenario file and `Scenario.from_dict(d)` takes the same keys as nested dicts, both
/// through the command line's parser: an unknown key, a value of the wrong type or out of
/// its range raises `BadInputError` naming the key, the value and the allowed range.
#[pyclass(frozen, module = "railtwin._railtwin", eq)]
#[derive(Clone)]
struct Scenario {
    inner: railtwin_model::Scenario,
    /// Where it came from (a file, "<dict>", "<default>"), for messages.
    source: String,
}

/// Two scenarios are equal when every value is (wherever they came from).
impl PartialEq for Scenario {
    fn eq(&self, other: &Self) -> bool {
        self.inner == other.inner
    }
}

impl Scenario {
    fn parse_text(py: Python<'_>, text: &str, name: &str) -> PyResult<Self> {
        let inner = scenario_file::parse(text, Path::new(name)).map_err(|e| py_err(py, &e))?;
        Ok(Self {
            inner,
            source: name.to_string(),
        })
    }
}

#[pymethods]
impl Scenario {
    /// The paper's gamma = 1 case at 80 km/h (an empty scenario file).
    #[new]
    fn new() -> Self {
        Self {
            inner: railtwin_model::Scenario::default(),
            source: "<default>".into(),
        }
    }

    /// Reads and checks a TOML scenario file (the CLI's `--scenario FILE`).
    #[staticmethod]
    fn from_file(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let inner = scenario_file::load(Some(&path)).map_err(|e| py_err(py, &e))?;
        Ok(Self {
            inner,
            source: path.display().to_string(),
        })
    }

    /// Parses and checks scenario TOML text; `name` names it in messages.
    #[staticmethod]
    #[pyo3(signature = (text, name = "<string>"))]
    fn from_toml(py: Python<'_>, text: &str, name: &str) -> PyResult<Self> {
        Self::parse_text(py, text, name)
    }

    /// Builds and checks a scenario from nested dicts with the keys of a scenario file,
    /// e.g. `{"run": {"speed_kmh": 62.0}, "output": {"rail_sensors_x_m": [65.2]}}`. Keys left
    /// out keep the paper's values. Errors name the key path (`run.speed_kmh`).
    #[staticmethod]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>) -> PyResult<Self> {
        let value = to_toml(py, d, "")?;
        let toml::Value::Table(table) = value else {
            return Err(bad_input(
                py,
                "scenario dict: expected a dict of tables (run, vehicle, track, contact, output)"
                    .into(),
            ));
        };
        let text = toml::to_string(&table)
            .map_err(|e| bad_input(py, format!("scenario dict: cannot encode it: {e}")))?;
        scenario_file::parse(&text, Path::new("scenario dict"))
            .map(|inner| Self {
                inner,
                source: "scenario dict".into(),
            })
            .map_err(|e| {
                let msg = e.chain();
                bad_input(py, locate_key("scenario dict", &msg, &text))
            })
    }

    /// The scenario as nested dicts (every key, defaults included).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let json = serde_json::to_string(&self.inner)
            .map_err(|e| raise(py, "RunError", format!("cannot encode the scenario: {e}")))?;
        py.import("json")?.call_method1("loads", (json,))
    }

    /// The scenario as TOML text (a scenario file).
    fn to_toml(&self, py: Python<'_>) -> PyResult<String> {
        toml::to_string(&self.inner)
            .map_err(|e| raise(py, "RunError", format!("cannot encode the scenario: {e}")))
    }

    /// Number of time steps of the run.
    #[getter]
    fn n_steps(&self) -> u64 {
        self.inner.run.n_steps()
    }

    /// Where the scenario came from (a file name, "scenario dict", "<default>").
    #[getter]
    fn source(&self) -> &str {
        &self.source
    }

    /// The time-history column names of a run of this scenario, in order.
    fn columns(&self) -> Vec<String> {
        railtwin_cli::history::columns(&self.inner)
    }

    /// The default scenario of `railtwin synth` (the paper's vehicle and rail, the vehicle
    /// crossing the instrumented stretch 40.2 .. 90.2 m, no failed fastener).
    #[staticmethod]
    fn synth_default() -> Self {
        Self {
            inner: synth::stretch_scenario(),
            source: "<synth default>".into(),
        }
    }

    fn __repr__(&self) -> String {
        let r = &self.inner.run;
        format!(
            "Scenario(source={:?}, speed_kmh={}, distance_m={}, dt_s={}, {} failed fastener(s), {} sensor(s))",
            self.source,
            r.speed_kmh,
            r.distance_m,
            r.dt_s,
            self.inner.track.failed_fasteners.len(),
            self.inner.output.rail_sensors_x_m.len()
        )
    }

    /// Pickling (for process pools and Dask): the scenario's TOML text.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let ctor = py.get_type::<Scenario>().getattr("from_toml")?;
        let args = (self.to_toml(py)?, self.source.clone());
        (ctor, args).into_pyobject(py)
    }
}

/// Converts a Python value (dicts, lists, numbers, strings, bools, numpy scalars and 1-D
/// arrays) to TOML; `key` is its path, for messages.
fn to_toml(py: Python<'_>, v: &Bound<'_, PyAny>, key: &str) -> PyResult<toml::Value> {
    let name = |k: &str| {
        if key.is_empty() {
            k.to_string()
        } else {
            format!("{key}.{k}")
        }
    };
    if let Ok(sc) = v.cast::<Scenario>() {
        return toml::Value::try_from(&sc.get().inner)
            .map_err(|e| raise(py, "RunError", format!("cannot encode the scenario: {e}")));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, x) in d.iter() {
            let Ok(k) = k.extract::<String>() else {
                return Err(bad_input(
                    py,
                    format!(
                        "scenario dict: key {}: keys must be strings, not {}",
                        if key.is_empty() { "(top level)" } else { key },
                        k.repr()?
                    ),
                ));
            };
            let x = to_toml(py, &x, &name(&k))?;
            t.insert(k, x);
        }
        return Ok(toml::Value::Table(t));
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return match v.extract::<i64>() {
            Ok(i) => Ok(toml::Value::Integer(i)),
            Err(_) => Err(bad_input(
                py,
                format!(
                    "scenario dict: key {key}: {} is too large an integer",
                    v.repr()?
                ),
            )),
        };
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract()?));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let mut out = Vec::new();
        for (i, x) in v.try_iter()?.enumerate() {
            out.push(to_toml(py, &x?, &format!("{key}[{i}]"))?);
        }
        return Ok(toml::Value::Array(out));
    }
    // numpy scalars and arrays: through their Python equivalents
    if v.hasattr("tolist")? {
        let plain = v.call_method0("tolist")?;
        if !plain.is(v) && !plain.hasattr("tolist")? {
            return to_toml(py, &plain, key);
        }
    }
    Err(bad_input(
        py,
        format!(
            "scenario dict: key {key}: {} is not a scenario value (allowed: dict, list, float, int, bool, str)",
            v.repr()?
        ),
    ))
}

/// Replaces "NAME: line L, column C: " in a parse error of a dict's TOML text by the key path
/// at that line (the user never sees the text); "NAME: line L, column C, key K: " (the
/// experiment's own checks) becomes "NAME: key K: ".
fn locate_key(name: &str, msg: &str, text: &str) -> String {
    let Some(rest) = msg
        .strip_prefix(name)
        .and_then(|m| m.strip_prefix(": line "))
    else {
        return msg.to_string();
    };
    let Some((line, after)) = rest.split_once(", column ") else {
        return msg.to_string();
    };
    let Some((column, message)) = after.split_once(": ") else {
        return msg.to_string();
    };
    if let Some((_, key)) = column.split_once(", key ") {
        return format!("{name}: key {key}: {message}");
    }
    let Ok(line) = line.parse::<usize>() else {
        return msg.to_string();
    };
    let lines: Vec<&str> = text.lines().collect();
    let Some(here) = lines.get(line.saturating_sub(1)) else {
        return msg.to_string();
    };
    // the table the line is in: the last header above it, with its index if it is an
    // array of tables
    let mut table = String::new();
    for (i, l) in lines[..line.saturating_sub(1)].iter().enumerate().rev() {
        let l = l.trim();
        if let Some(h) = l.strip_prefix("[[").and_then(|h| h.strip_suffix("]]")) {
            let header = l;
            let n = lines[..=i].iter().filter(|x| x.trim() == header).count();
            table = format!("{h}[{}]", n - 1);
            break;
        }
        if let Some(h) = l.strip_prefix('[').and_then(|h| h.strip_suffix(']')) {
            table = h.to_string();
            break;
        }
    }
    let here = here.trim();
    if here.starts_with('[') {
        // a table of its own (an unknown table): its header is the key
        let key = here.trim_matches(|c| c == '[' || c == ']');
        return format!("{name}: key {key}: {message}");
    }
    let key = match here.split_once('=') {
        Some((k, _)) => k.trim().trim_matches('"').to_string(),
        None => here.to_string(),
    };
    let path = if table.is_empty() {
        key
    } else {
        format!("{table}.{key}")
    };
    format!("{name}: key {path}: {message}")
}

/// Runs a scenario to its end through the command line's run loop and returns its time
/// history: `(columns, float columns, iterations)`.
fn run_history(sc: &Scenario) -> Result<railtwin_cli::history::HistoryArrays, CliError> {
    let out = runner::run(
        &sc.inner,
        RunOptions {
            context: &sc.source,
            csv: None,
            settle_m: 0.0,
            traces: false,
            arrays: true,
            progress: indicatif::ProgressBar::hidden(),
        },
    )?;
    out.arrays
        .ok_or_else(|| CliError::Other("the run kept no history".into()))
}

/// Simulates a scenario and returns its time history as `(columns, table, iterations)`:
/// the column names of `railtwin simulate`'s CSV, a 2-D float array of its rows (every
/// column but the last, `iterations`), and the `iterations` column. `railtwin.simulate`
/// makes the dict of column arrays (views into `table`). Releases the interpreter while it
/// runs.
#[pyfunction]
#[pyo3(signature = (scenario = None))]
#[allow(clippy::type_complexity)]
fn simulate_table<'py>(
    py: Python<'py>,
    scenario: Option<&Scenario>,
) -> PyResult<(Vec<String>, Bound<'py, PyAny>, Bound<'py, PyArray1<u32>>)> {
    let sc = scenario.cloned().unwrap_or_else(Scenario::new);
    let h = py.detach(|| run_history(&sc)).map_err(|e| py_err(py, &e))?;
    let (rows, n) = (h.rows(), h.columns.len() - 1);
    let table = PyArray1::from_vec(py, h.floats).reshape([rows, n])?;
    Ok((
        h.columns,
        table.into_any(),
        PyArray1::from_vec(py, h.iterations),
    ))
}

/// The arguments of `railtwin synth` with its defaults.
fn synth_args() -> SynthArgs {
    SynthArgs {
        scenario: None,
        line_m: None,
        spectrum: None,
        failed: Vec::new(),
        wayside_every: None,
        from: synth::STRETCH_FROM_M,
        to: synth::STRETCH_TO_M,
        wayside_quantity: Quantity::RailDisplacement,
        sensor: Vec::new(),
        noise: 0.02,
        seed: 1,
        rate_hz: 1000.0,
        declare_noise: false,
        declare_offset_sd: None,
        out: PathBuf::from("synth"),
        field_like: false,
        data_elements_per_spacing: None,
        scatter_cov: None,
        pass_seed: None,
        speed_factor: None,
        clock_offset_s: None,
        gain_spread: None,
        offset_fraction: None,
        carbody_mass_factor: None,
        dropouts: None,
        spikes: None,
        dead: Vec::new(),
        reversed: Vec::new(),
        model_form_error: false,
        data_rail_beam: None,
        data_rail_shear_coefficient: None,
        data_rail_area_m2: None,
        data_rail_shear_modulus_pa: None,
        data_rail_rotary_inertia: None,
        data_pad_length_m: None,
        primary_stiffness_factor: None,
        primary_damping_factor: None,
        bogie_mass_factor: None,
        wheelset_mass_factor: None,
        hertz_factor: None,
        profile_noise_m: None,
        profile_short_wave_error: None,
        profile_shift_m: None,
        profile_interpolation: None,
    }
}

/// Synthetic measurements (`railtwin synth`): simulates `scenario` (default: the synth
/// stretch, `Scenario.synth_default()`) with the `failed` fasteners `[(x_m, gamma), ...]`
/// (replacing the scenario's), samples the sensors (`wayside_every` N-th fastener from
/// `from_m` to `to_m`, and/or `sensors` such as `"rail_acceleration@65.2"` or
/// `"contact_force#1"`) at `rate_hz`, and adds Gaussian noise of `noise` times each signal's
/// peak (seed `seed`). The field effects are those of the CLI's options of the same names,
/// and so are the model-form error of the data (`model_form_error`, `data_rail_beam` as
/// `"euler-bernoulli"` or `"timoshenko"`, `data_pad_length_m`, the vehicle's
/// `primary_stiffness_factor`, `primary_damping_factor`, `bogie_mass_factor`,
/// `wheelset_mass_factor`, `hertz_factor`), a line (`line_m`, `spectrum` as `"german-low"`
/// etc.) and the error of the rail profile given to the fit (`profile_noise_m`,
/// `profile_short_wave_error`, `profile_shift_m`, `profile_interpolation` as `"linear"` or
/// `"cubic"`), and `pass_seed` (the seed of this pass's
/// recorder: passes over one track with one `seed`). With `out`, also writes DIR/measurements.csv, experiment.toml and truth.json as the CLI
/// does. Returns a dict: `time_s` (array), `columns` (list), `measured` and `clean` (dicts of
/// arrays by column), `noise_sigma` (dict of floats), `truth` (dict).
#[pyfunction]
#[pyo3(signature = (
    scenario = None, *, failed = Vec::new(), wayside_every = None,
    from_m = synth::STRETCH_FROM_M, to_m = synth::STRETCH_TO_M,
    wayside_quantity = "rail_displacement", sensors = Vec::new(), noise = 0.02, seed = 1,
    rate_hz = 1000.0, declare_noise = false, declare_offset_sd = None, out = None,
    field_like = false,
    data_elements_per_spacing = None, scatter_cov = None, speed_factor = None,
    clock_offset_s = None, gain_spread = None, offset_fraction = None,
    carbody_mass_factor = None, dropouts = None, spikes = None, dead = Vec::new(),
    reversed = Vec::new(), line_m = None, spectrum = None, model_form_error = false,
    data_rail_beam = None, data_pad_length_m = None, primary_stiffness_factor = None,
    primary_damping_factor = None, bogie_mass_factor = None, wheelset_mass_factor = None,
    hertz_factor = None, profile_noise_m = None, profile_short_wave_error = None,
    profile_shift_m = None, profile_interpolation = None, pass_seed = None
))]
#[allow(clippy::too_many_arguments)]
fn synthesize<'py>(
    py: Python<'py>,
    scenario: Option<&Scenario>,
    failed: Vec<(f64, f64)>,
    wayside_every: Option<usize>,
    from_m: f64,
    to_m: f64,
    wayside_quantity: &str,
    sensors: Vec<String>,
    noise: f64,
    seed: u64,
    rate_hz: f64,
    declare_noise: bool,
    declare_offset_sd: Option<f64>,
    out: Option<PathBuf>,
    field_like: bool,
    data_elements_per_spacing: Option<u32>,
    scatter_cov: Option<f64>,
    speed_factor: Option<f64>,
    clock_offset_s: Option<f64>,
    gain_spread: Option<f64>,
    offset_fraction: Option<f64>,
    carbody_mass_factor: Option<f64>,
    dropouts: Option<f64>,
    spikes: Option<f64>,
    dead: Vec<String>,
    reversed: Vec<String>,
    line_m: Option<f64>,
    spectrum: Option<&str>,
    model_form_error: bool,
    data_rail_beam: Option<&str>,
    data_pad_length_m: Option<f64>,
    primary_stiffness_factor: Option<f64>,
    primary_damping_factor: Option<f64>,
    bogie_mass_factor: Option<f64>,
    wheelset_mass_factor: Option<f64>,
    hertz_factor: Option<f64>,
    profile_noise_m: Option<f64>,
    profile_short_wave_error: Option<f64>,
    profile_shift_m: Option<f64>,
    profile_interpolation: Option<&str>,
    pass_seed: Option<u64>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut args = synth_args();
    args.pass_seed = pass_seed;
    args.line_m = line_m;
    args.spectrum = spectrum
        .map(|s| s.parse::<railtwin_model::Spectrum>())
        .transpose()
        .map_err(|m| bad_input(py, format!("spectrum: {m}")))?;
    args.model_form_error = model_form_error;
    args.data_rail_beam = data_rail_beam
        .map(cmd_synth::parse_rail_beam)
        .transpose()
        .map_err(|m| bad_input(py, format!("data_rail_beam: {m}")))?;
    args.data_pad_length_m = data_pad_length_m;
    args.primary_stiffness_factor = primary_stiffness_factor;
    args.primary_damping_factor = primary_damping_factor;
    args.bogie_mass_factor = bogie_mass_factor;
    args.wheelset_mass_factor = wheelset_mass_factor;
    args.hertz_factor = hertz_factor;
    args.profile_noise_m = profile_noise_m;
    args.profile_short_wave_error = profile_short_wave_error;
    args.profile_shift_m = profile_shift_m;
    args.profile_interpolation = profile_interpolation
        .map(|s| s.parse::<railtwin_model::Interpolation>())
        .transpose()
        .map_err(|m| bad_input(py, format!("profile_interpolation: {m}")))?;
    args.failed = failed
        .into_iter()
        .map(|(x_m, gamma)| FailedFastener { x_m, gamma })
        .collect();
    args.wayside_every = wayside_every;
    args.from = from_m;
    args.to = to_m;
    args.wayside_quantity = cmd_synth::parse_quantity(wayside_quantity)
        .map_err(|m| bad_input(py, format!("wayside_quantity: {m}")))?;
    for (i, s) in sensors.iter().enumerate() {
        let sensor =
            cmd_synth::parse_sensor(s).map_err(|m| bad_input(py, format!("sensors[{i}]: {m}")))?;
        args.sensor.push(sensor);
    }
    args.noise = noise;
    args.seed = seed;
    args.rate_hz = rate_hz;
    args.declare_noise = declare_noise;
    args.declare_offset_sd = declare_offset_sd;
    args.field_like = field_like;
    args.data_elements_per_spacing = data_elements_per_spacing;
    args.scatter_cov = scatter_cov;
    args.speed_factor = speed_factor;
    args.clock_offset_s = clock_offset_s;
    args.gain_spread = gain_spread;
    args.offset_fraction = offset_fraction;
    args.carbody_mass_factor = carbody_mass_factor;
    args.dropouts = dropouts;
    args.spikes = spikes;
    args.dead = dead;
    args.reversed = reversed;
    let sc = scenario.map_or_else(synth::stretch_scenario, |s| s.inner.clone());
    let spec = cmd_synth::spec(&args, sc).map_err(|e| py_err(py, &e))?;
    let data = py
        .detach(|| -> Result<_, CliError> {
            let data = synth::synthesize(&spec).map_err(cli_error)?;
            if let Some(dir) = &out {
                synth::write(dir, &spec, &data).map_err(cli_error)?;
            }
            Ok(data)
        })
        .map_err(|e| py_err(py, &e))?;
    let d = PyDict::new(py);
    let columns: Vec<&str> = spec.sensors.iter().map(|s| s.column.as_str()).collect();
    let measured = PyDict::new(py);
    let clean = PyDict::new(py);
    let sigma = PyDict::new(py);
    for (((c, m), k), s) in columns
        .iter()
        .zip(data.noisy)
        .zip(data.clean)
        .zip(&data.sigma)
    {
        measured.set_item(c, PyArray1::from_vec(py, m))?;
        clean.set_item(c, PyArray1::from_vec(py, k))?;
        sigma.set_item(c, *s)?;
    }
    d.set_item("time_s", PyArray1::from_vec(py, data.times_s))?;
    d.set_item("columns", columns)?;
    d.set_item("measured", measured)?;
    d.set_item("clean", clean)?;
    d.set_item("noise_sigma", sigma)?;
    let truth = serde_json::to_string(&data.truth)
        .map_err(|e| raise(py, "RunError", format!("cannot encode the truth: {e}")))?;
    d.set_item("truth", py.import("json")?.call_method1("loads", (truth,))?)?;
    Ok(d)
}

/// A detected fastener: its gamma is above the detection threshold (or, with the field
/// method, its test statistic is).
#[pyclass(frozen, get_all, module = "railtwin._railtwin")]
#[derive(Clone)]
struct Detection {
    /// Position of the fastener, m.
    x_m: f64,
    /// Invalidation factor gamma (0 healthy, 1 no support).
    gamma: f64,
    /// Standard deviation of gamma.
    gamma_std: f64,
}

#[pymethods]
impl Detection {
    fn __repr__(&self) -> String {
        format!(
            "Detection(x_m={}, gamma={:.4}, gamma_std={:.4})",
            self.x_m, self.gamma, self.gamma_std
        )
    }
}

/// The result of `identify`: the estimate of every fastener of the search range (arrays),
/// the detections (objects), fit statistics, and the measured and fitted signals.
#[pyclass(frozen, module = "railtwin._railtwin")]
struct Identification {
    result: railtwin_identify::IdentifyResult,
    measured: Vec<f64>,
    fitted: Vec<f64>,
}

#[pymethods]
impl Identification {
    /// Positions of the fasteners of the search range, m.
    #[getter]
    fn x_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_iter(py, self.result.fasteners.iter().map(|f| f.x_m))
    }
    /// Gamma of every fastener of the search range.
    #[getter]
    fn gamma<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_iter(py, self.result.fasteners.iter().map(|f| f.gamma))
    }
    /// Standard deviation of gamma of every fastener of the search range.
    #[getter]
    fn gamma_std<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_iter(py, self.result.fasteners.iter().map(|f| f.gamma_std))
    }
    /// The detected fasteners.
    #[getter]
    fn detections(&self) -> Vec<Detection> {
        self.result
            .detections
            .iter()
            .map(|d| Detection {
                x_m: d.x_m,
                gamma: d.gamma,
                gamma_std: d.gamma_std,
            })
            .collect()
    }
    /// RMS of the residuals in noise sigmas (about 1 for a good fit).
    #[getter]
    fn residual_rms(&self) -> f64 {
        self.result.residual_rms
    }
    /// Detection threshold on gamma.
    #[getter]
    fn threshold(&self) -> f64 {
        self.result.threshold
    }
    /// Forward runs of the model.
    #[getter]
    fn forward_runs(&self) -> u64 {
        self.result.forward_runs
    }
    /// Levenberg-Marquardt iterations.
    #[getter]
    fn iterations(&self) -> u64 {
        self.result.iterations
    }
    /// Wall-clock time of the identification, s.
    #[getter]
    fn wall_s(&self) -> f64 {
        self.result.wall_s
    }
    /// The measured values, all sensors of all passes one after the other.
    #[getter]
    fn measured<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.measured)
    }
    /// The fitted prediction at the final gamma, same layout as `measured`.
    #[getter]
    fn fitted<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.fitted)
    }
    /// The whole result as `railtwin identify` writes it to result.json (dicts and lists).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let json = serde_json::to_string(&self.result)
            .map_err(|e| raise(py, "RunError", format!("cannot encode the result: {e}")))?;
        py.import("json")?.call_method1("loads", (json,))
    }
    fn __repr__(&self) -> String {
        format!(
            "Identification({} fasteners, {} detection(s), residual_rms={:.3})",
            self.result.fasteners.len(),
            self.result.detections.len(),
            self.result.residual_rms
        )
    }
}

/// The measurement tables of `identify(..., data=...)`: each value a dict of 1-D arrays.
fn tables(py: Python<'_>, data: &Bound<'_, PyDict>) -> PyResult<Tables> {
    let np = py.import("numpy")?;
    let mut out = Tables::new();
    for (name, table) in data.iter() {
        let Ok(name) = name.extract::<String>() else {
            return Err(bad_input(
                py,
                format!("data: key {}: table names are strings", name.repr()?),
            ));
        };
        let Ok(table) = table.cast::<PyDict>() else {
            return Err(bad_input(
                py,
                format!("data[{name:?}]: expected a dict of column name -> 1-D array"),
            ));
        };
        let mut cols = Vec::with_capacity(table.len());
        for (col, values) in table.iter() {
            let Ok(col) = col.extract::<String>() else {
                return Err(bad_input(
                    py,
                    format!(
                        "data[{name:?}]: column names are strings, not {}",
                        col.repr()?
                    ),
                ));
            };
            let here = format!("data[{name:?}][{col:?}]");
            let arr = np
                .call_method1("asarray", (values, "float64"))
                .map_err(|e| bad_input(py, format!("{here}: not an array of numbers: {e}")))?;
            let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
            if shape.len() != 1 {
                return Err(bad_input(
                    py,
                    format!(
                        "{here}: expected a 1-D array (one value per time), got shape {shape:?}"
                    ),
                ));
            }
            let arr: PyReadonlyArray1<'_, f64> = arr.extract()?;
            cols.push((col, arr.as_array().to_vec()));
        }
        out.insert(name, cols);
    }
    Ok(out)
}

/// Identifies the failed fasteners of an experiment (`railtwin identify --experiment`):
/// `experiment` is an experiment file (its measurement CSVs and scenario are read and
/// checked as the CLI does) or a dict with the same keys (`scenario` may be a `Scenario`).
/// With `data`, the measurements are in memory: each `measurements.file` names a table of
/// `data`, a dict of column name -> 1-D array (NaN: missing), e.g.
/// `{"pass1": {"time_s": t, "u_40": u}}`. Releases the interpreter while it runs.
#[pyfunction]
#[pyo3(signature = (experiment, data = None))]
fn identify(
    py: Python<'_>,
    experiment: &Bound<'_, PyAny>,
    data: Option<&Bound<'_, PyDict>>,
) -> PyResult<Identification> {
    let tables = data.map(|d| tables(py, d)).transpose()?;
    // the experiment's text (a dict as TOML) or its file
    let (text, path) = if experiment.is_instance_of::<PyDict>() {
        let value = to_toml(py, experiment, "")?;
        let text = toml::to_string(&value)
            .map_err(|e| bad_input(py, format!("experiment dict: cannot encode it: {e}")))?;
        (Some(text), PathBuf::from("experiment dict"))
    } else {
        let path: PathBuf = experiment.extract().map_err(|_| {
            PyTypeError::new_err("experiment: a path (str or os.PathLike) or a dict")
        })?;
        (None, path)
    };
    let load = || -> Result<ExperimentSet, IdentifyError> {
        let text = match &text {
            Some(t) => t.clone(),
            None if tables.is_none() => return ExperimentSet::load(&path),
            None => std::fs::read_to_string(&path).map_err(|e| {
                IdentifyError::bad(&path, "experiment file", format!("cannot read it: {e}"))
            })?,
        };
        match &tables {
            Some(t) => ExperimentSet::parse_with_tables(&text, &path, t),
            None => ExperimentSet::parse(&text, &path),
        }
    };
    let result = py.detach(|| -> Result<Identification, CliError> {
        let set = load().map_err(cli_error)?;
        let model = InProcessModel::new(&set);
        let id = run_identify(&set, &model, &Options::from_set(&set)).map_err(cli_error)?;
        Ok(Identification {
            result: id.result,
            measured: id.measured.as_slice().to_vec(),
            fitted: id.fitted.as_slice().to_vec(),
        })
    });
    result.map_err(|e| match &text {
        // a dict: its keys, not the lines of its hidden TOML text
        Some(t) => {
            let class = if e.exit_code() == 2 {
                "BadInputError"
            } else {
                "RunError"
            };
            raise(py, class, locate_key("experiment dict", &e.chain(), t))
        }
        None => py_err(py, &e),
    })
}

#[pymodule]
fn _railtwin(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Scenario>()?;
    m.add_class::<Detection>()?;
    m.add_class::<Identification>()?;
    m.add_function(wrap_pyfunction!(simulate_table, m)?)?;
    m.add_function(wrap_pyfunction!(synthesize, m)?)?;
    m.add_function(wrap_pyfunction!(identify, m)?)?;
    line::register(m)?;
    Ok(())
}
