//! A line segment by segment (`railtwin_identify::line`), for a caller that places the
//! segments itself (railtwin-batch's `identify-line` on Dask): the plan, one segment's fit,
//! the pilots' combination and the stitched map. Every value crosses as plain Python data
//! (dicts, lists, floats; NaN stays NaN) through the Rust types' serde form, so a segment's
//! outcome pickles to a Dask worker and back unchanged. The experiment is a file, read by
//! each call (a worker reads it where it runs).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use pyo3::prelude::*;
use pythonize::{depythonize, pythonize};
use railtwin_cli::cmd_identify::cli_error;
use railtwin_identify::line::{
    self, LineSettings, SegmentCache, SegmentOutcome, SegmentPlan, SharedNuisances,
};
use railtwin_identify::{ExperimentSet, IdentifyError, Method, Options};
use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::{bad_input, py_err, raise};

/// The experiment file of a line, read and checked as `railtwin identify-line` does (the
/// field method whatever its `[search] method`).
fn load(path: &Path) -> Result<ExperimentSet, IdentifyError> {
    let mut set = ExperimentSet::load(path)?;
    set.search.method = Method::Field;
    Ok(set)
}

/// `LineSettings::default()` with the values given.
fn settings(
    segment_m: Option<f64>,
    overlap_m: Option<f64>,
    lead_in_m: Option<f64>,
    pilot_segments: Option<usize>,
    false_alarm_rate_per_km: Option<f64>,
) -> LineSettings {
    let d = LineSettings::default();
    LineSettings {
        segment_m: segment_m.unwrap_or(d.segment_m),
        overlap_m: overlap_m.unwrap_or(d.overlap_m),
        lead_in_m: lead_in_m.unwrap_or(d.lead_in_m),
        pilot_segments: pilot_segments.unwrap_or(d.pilot_segments),
        false_alarm_rate_per_km,
        pilot_placement: d.pilot_placement,
    }
}

/// A Rust value as Python data.
fn to_py<'py, T: Serialize>(py: Python<'py>, what: &str, v: &T) -> PyResult<Bound<'py, PyAny>> {
    pythonize(py, v).map_err(|e| raise(py, "RunError", format!("cannot convert {what}: {e}")))
}

/// Python data as a Rust value; a bad one is `BadInputError` naming the argument.
fn from_py<T: DeserializeOwned>(py: Python<'_>, what: &str, v: &Bound<'_, PyAny>) -> PyResult<T> {
    depythonize(v).map_err(|e| bad_input(py, format!("{what}: {e}")))
}

/// An identification error as the Python exception of the CLI's exit code.
fn id_err(py: Python<'_>, e: IdentifyError) -> PyErr {
    py_err(py, &cli_error(e))
}

/// Checks that `shared` has a gain and an offset for each of the experiment's sensors.
fn check_shared(py: Python<'_>, set: &ExperimentSet, s: &SharedNuisances) -> PyResult<()> {
    let n = set.experiments.first().map_or(0, |e| e.sensors.len());
    if s.gains.len() != n || s.offsets.len() != n {
        return Err(bad_input(
            py,
            format!(
                "shared: {} gains and {} offsets for the {n} sensors of {}: allowed one of each per sensor",
                s.gains.len(),
                s.offsets.len(),
                set.path.display()
            ),
        ));
    }
    Ok(())
}

/// The settings of a line as `railtwin identify-line`'s defaults (`LineSettings::default()`):
/// a dict `segment_m`, `overlap_m`, `lead_in_m` (m), `pilot_segments`.
#[pyfunction]
pub fn line_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    to_py(py, "the settings", &LineSettings::default())
}

/// The plan of a line (`railtwin identify-line --experiment`): a dict with `settings` (those
/// used: the defaults of `line_defaults()` where an argument is None), `segments` (each
/// segment's plan: `index`, its core `core_from_m .. core_to_m`, its fitted range
/// `search_from_m .. search_to_m`, `core_fasteners`, `last`), `pilots` (the indices of the
/// pilot segments, empty when no nuisance is estimated), `start` (the pass's nuisances the
/// pilots start from, or that every segment uses without pilots), `fasteners` (of the
/// line), `sensors` (their columns). Releases the interpreter while the record is read.
#[pyfunction]
#[pyo3(signature = (experiment, *, segment_m = None, overlap_m = None, lead_in_m = None, pilot_segments = None, false_alarm_rate_per_km = None))]
pub fn line_plan<'py>(
    py: Python<'py>,
    experiment: PathBuf,
    segment_m: Option<f64>,
    overlap_m: Option<f64>,
    lead_in_m: Option<f64>,
    pilot_segments: Option<usize>,
    false_alarm_rate_per_km: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    #[derive(Serialize)]
    struct Plan {
        settings: LineSettings,
        segments: Vec<SegmentPlan>,
        pilots: Vec<usize>,
        start: SharedNuisances,
        fasteners: usize,
        sensors: Vec<String>,
    }
    let settings = settings(
        segment_m,
        overlap_m,
        lead_in_m,
        pilot_segments,
        false_alarm_rate_per_km,
    );
    let plan = py
        .detach(|| -> Result<Plan, IdentifyError> {
            let set = load(&experiment)?;
            let segments = line::plan(&set, &settings)?;
            let (pilots, start) = line::pilots_start(&set, &settings, segments.len());
            Ok(Plan {
                settings,
                segments,
                pilots,
                start,
                fasteners: set.candidates.len(),
                sensors: set.experiments[0]
                    .sensors
                    .iter()
                    .map(|s| s.column.clone())
                    .collect(),
            })
        })
        .map_err(|e| id_err(py, e))?;
    to_py(py, "the plan", &plan)
}

/// Fits segment `index` of the line (`line_plan`'s `segments[index]`, with the same
/// settings) with the pass's nuisances `shared` (`line_plan`'s `start`, or
/// `line_combine`'s result): a pilot (`pilot=True`) estimates the file's nuisances from
/// there, any other segment fits its fasteners alone. Returns the segment's outcome (a
/// dict); a fit that fails is an outcome whose `error` is the message, not an exception.
/// Bad arguments (an index out of range, a `shared` of the wrong form) raise
/// `BadInputError`. `progress`, a callable, receives the fit's progress messages (from the
/// fit's threads). Releases the interpreter while it fits.
#[pyfunction]
#[pyo3(signature = (experiment, index, shared, *, pilot = false, segment_m = None, overlap_m = None, lead_in_m = None, pilot_segments = None, false_alarm_rate_per_km = None, progress = None))]
#[allow(clippy::too_many_arguments)]
pub fn line_segment<'py>(
    py: Python<'py>,
    experiment: PathBuf,
    index: usize,
    shared: &Bound<'py, PyAny>,
    pilot: bool,
    segment_m: Option<f64>,
    overlap_m: Option<f64>,
    lead_in_m: Option<f64>,
    pilot_segments: Option<usize>,
    false_alarm_rate_per_km: Option<f64>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let shared: SharedNuisances = from_py(py, "shared", shared)?;
    let settings = settings(
        segment_m,
        overlap_m,
        lead_in_m,
        pilot_segments,
        false_alarm_rate_per_km,
    );
    let set = py.detach(|| load(&experiment)).map_err(|e| id_err(py, e))?;
    check_shared(py, &set, &shared)?;
    let plans = line::plan(&set, &settings).map_err(|e| id_err(py, e))?;
    let Some(plan) = plans.get(index) else {
        return Err(bad_input(
            py,
            format!(
                "index: {index}: {} has {} segments: allowed 0 .. {}",
                experiment.display(),
                plans.len(),
                plans.len().saturating_sub(1)
            ),
        ));
    };
    let mut opts = Options::from_set(&set);
    if let Some(cb) = progress {
        // the fit's messages, each a call of `progress(message)` (an exception it raises is
        // printed, not passed on: it must not stop the fit)
        opts.progress = Some(Arc::new(move |m: &str| {
            Python::attach(|py| {
                if let Err(e) = cb.call1(py, (m,)) {
                    e.print(py);
                }
            })
        }));
    }
    let out = py.detach(|| line::fit_segment(&set, plan, &shared, &settings, &opts, pilot));
    to_py(py, "the outcome", &out)
}

/// The outcome of a segment that could not be fitted (e.g. its task was lost): `plan` is
/// its plan (`line_plan`'s `segments[i]`), `error` the message; its fasteners are missing
/// from the map.
#[pyfunction]
#[pyo3(signature = (plan, error, wall_s = 0.0))]
pub fn line_failed_segment<'py>(
    py: Python<'py>,
    plan: &Bound<'py, PyAny>,
    error: String,
    wall_s: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let plan: SegmentPlan = from_py(py, "plan", plan)?;
    let mut out = SegmentOutcome::empty(&plan);
    out.error = Some(error);
    out.wall_s = wall_s;
    to_py(py, "the outcome", &out)
}

/// The pass's nuisances from the pilots' outcomes (`line_segment(..., pilot=True)`),
/// starting from `start` (`line_plan`'s): inverse-variance weighted means. A pilot that
/// failed raises `RunError` with its message (no segment can be fitted without them).
#[pyfunction]
pub fn line_combine<'py>(
    py: Python<'py>,
    experiment: PathBuf,
    start: &Bound<'py, PyAny>,
    pilot_outcomes: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let start: SharedNuisances = from_py(py, "start", start)?;
    let pilots: Vec<SegmentOutcome> = from_py(py, "pilot_outcomes", pilot_outcomes)?;
    let set = py.detach(|| load(&experiment)).map_err(|e| id_err(py, e))?;
    check_shared(py, &set, &start)?;
    let shared = line::combine_pilots_checked(&set, &start, &pilots).map_err(|e| id_err(py, e))?;
    to_py(py, "the nuisances", &shared)
}

/// The line's map from every segment's outcome (`line_segment(..., pilot=False)` with
/// `shared`, the pilots' segments too, or `line_failed_segment`; any order; of two for the
/// same segment the first is kept, with a warning) and the pilots' outcomes that gave
/// `shared` (`pilot_outcomes`: kept in the result's `pilot_fits`, not in the map): a dict of
/// `railtwin identify-line`'s result (`fasteners`, `detections`, `length_m`,
/// `detections_per_100m`, `nuisances`, `pilot_segments`, `segments`, `pilot_fits`,
/// `false_alarm_rate`, `forward_runs`, `sensitivity_columns`, `wall_s`, `warnings`: one
/// for each failed segment). With `out_dir`, also writes fasteners.csv, segments.csv and
/// summary.json there as the CLI does (each file whole or not at all).
/// `false_alarm_rate_per_km`: the rate the segments were tested at (`line_segment`'s),
/// stated in the result's `test` with the threshold (None: the file's per-line rate).
#[pyfunction]
#[pyo3(signature = (experiment, shared, pilot_outcomes, outcomes, wall_s, out_dir = None, false_alarm_rate_per_km = None))]
#[allow(clippy::too_many_arguments)]
pub fn line_stitch<'py>(
    py: Python<'py>,
    experiment: PathBuf,
    shared: &Bound<'py, PyAny>,
    pilot_outcomes: &Bound<'py, PyAny>,
    outcomes: &Bound<'py, PyAny>,
    wall_s: f64,
    out_dir: Option<PathBuf>,
    false_alarm_rate_per_km: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let shared: SharedNuisances = from_py(py, "shared", shared)?;
    let outcomes: Vec<SegmentOutcome> = from_py(py, "outcomes", outcomes)?;
    let pilots: Vec<SegmentOutcome> = from_py(py, "pilot_outcomes", pilot_outcomes)?;
    let settings = LineSettings {
        false_alarm_rate_per_km,
        ..LineSettings::default()
    };
    let result = py
        .detach(|| -> Result<_, IdentifyError> {
            settings.validate()?;
            let set = load(&experiment)?;
            let r =
                line::stitch(&set, &shared, pilots, outcomes, wall_s).with_test(&set, &settings);
            if let Some(dir) = &out_dir {
                r.write(dir)?;
            }
            Ok(r)
        })
        .map_err(|e| id_err(py, e))?;
    to_py(py, "the result", &result)
}

/// Several passes' maps of one line fused into one (`railtwin identify-line` with several
/// `--experiment`): `experiments` the passes' experiment files, `results` their maps
/// (`line_stitch`'s dicts, in the same order), the settings those of the passes' runs.
/// Each fastener's data-only estimates are combined by their precisions and tested at the
/// line's threshold. With `out_dir`, writes the fused fasteners.csv, segments.csv,
/// summary.json and passes.csv there. Passes of other fasteners raise `BadInputError`
/// naming the pass.
#[pyfunction]
#[pyo3(signature = (experiments, results, wall_s, *, out_dir = None, segment_m = None, overlap_m = None, lead_in_m = None, pilot_segments = None, false_alarm_rate_per_km = None))]
#[allow(clippy::too_many_arguments)]
pub fn line_fuse<'py>(
    py: Python<'py>,
    experiments: Vec<PathBuf>,
    results: &Bound<'py, PyAny>,
    wall_s: f64,
    out_dir: Option<PathBuf>,
    segment_m: Option<f64>,
    overlap_m: Option<f64>,
    lead_in_m: Option<f64>,
    pilot_segments: Option<usize>,
    false_alarm_rate_per_km: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let maps: Vec<line::LineResult> = from_py(py, "results", results)?;
    if maps.len() != experiments.len() {
        return Err(bad_input(
            py,
            format!(
                "results: {} maps for {} experiments: allowed one map per experiment",
                maps.len(),
                experiments.len()
            ),
        ));
    }
    let settings = settings(
        segment_m,
        overlap_m,
        lead_in_m,
        pilot_segments,
        false_alarm_rate_per_km,
    );
    let fused = py
        .detach(|| -> Result<_, IdentifyError> {
            let sets = experiments
                .iter()
                .map(|e| load(e))
                .collect::<Result<Vec<_>, _>>()?;
            let refs: Vec<&ExperimentSet> = sets.iter().collect();
            railtwin_identify::line_fuse::check_same_line(&refs)?;
            let fused = railtwin_identify::line_fuse::fuse(&sets[0], &settings, &maps, wall_s)?;
            if let Some(dir) = &out_dir {
                railtwin_identify::line_fuse::write(dir, &fused, &refs, &maps)?;
            }
            Ok(fused)
        })
        .map_err(|e| id_err(py, e))?;
    to_py(py, "the fused map", &fused)
}

/// The finished segments of a line's run kept in `out_dir/segments` (as `railtwin
/// identify-line` keeps them), so that a stopped run resumes where it was: each segment's
/// file carries a fingerprint of the line's inputs (the experiment as read, the settings,
/// the version) and of the pass's nuisances it was fitted with. Opening it with `resume`
/// keeps the files of these inputs and removes the others (without `resume`: all of them).
/// `found`: a dict `reusable`, `failed` (fitted again), `removed`.
#[pyclass(frozen, module = "railtwin._railtwin")]
pub struct LineStore {
    store: railtwin_identify::line_store::SegmentStore,
}

#[pymethods]
impl LineStore {
    #[new]
    #[pyo3(signature = (out_dir, experiment, *, resume = true, segment_m = None, overlap_m = None, lead_in_m = None, pilot_segments = None, false_alarm_rate_per_km = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        out_dir: PathBuf,
        experiment: PathBuf,
        resume: bool,
        segment_m: Option<f64>,
        overlap_m: Option<f64>,
        lead_in_m: Option<f64>,
        pilot_segments: Option<usize>,
        false_alarm_rate_per_km: Option<f64>,
    ) -> PyResult<Self> {
        let settings = settings(
            segment_m,
            overlap_m,
            lead_in_m,
            pilot_segments,
            false_alarm_rate_per_km,
        );
        let store = py
            .detach(|| {
                let set = load(&experiment)?;
                railtwin_identify::line_store::SegmentStore::open(&out_dir, &set, &settings, resume)
            })
            .map_err(|e| id_err(py, e))?;
        Ok(Self { store })
    }

    /// What the directory held when the store was opened.
    #[getter]
    fn found<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let f = self.store.found();
        let d = pyo3::types::PyDict::new(py);
        d.set_item("reusable", f.reusable)?;
        d.set_item("failed", f.failed)?;
        d.set_item("removed", f.removed)?;
        Ok(d.into_any())
    }

    /// The directory of the segment files.
    #[getter]
    fn dir(&self) -> PathBuf {
        self.store.dir().to_path_buf()
    }

    /// The stored outcome of segment `index` (a pilot or not) fitted with `shared`, or None
    /// (taken once).
    #[pyo3(signature = (index, shared, *, pilot = false))]
    fn take<'py>(
        &self,
        py: Python<'py>,
        index: usize,
        shared: &Bound<'py, PyAny>,
        pilot: bool,
    ) -> PyResult<Option<Bound<'py, PyAny>>> {
        let shared: SharedNuisances = from_py(py, "shared", shared)?;
        self.store
            .take(index, pilot, &shared)
            .map(|o| to_py(py, "the outcome", &o))
            .transpose()
    }

    /// Writes a segment's outcome (fitted with `shared`) to its file, whole or not at all.
    #[pyo3(signature = (outcome, shared, *, pilot = false))]
    fn save(
        &self,
        py: Python<'_>,
        outcome: &Bound<'_, PyAny>,
        shared: &Bound<'_, PyAny>,
        pilot: bool,
    ) -> PyResult<()> {
        let outcome: SegmentOutcome = from_py(py, "outcome", outcome)?;
        let shared: SharedNuisances = from_py(py, "shared", shared)?;
        self.store
            .save(&outcome, pilot, &shared)
            .map_err(|e| id_err(py, e))
    }
}

/// Adds the line functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(line_defaults, m)?)?;
    m.add_function(wrap_pyfunction!(line_plan, m)?)?;
    m.add_function(wrap_pyfunction!(line_segment, m)?)?;
    m.add_function(wrap_pyfunction!(line_failed_segment, m)?)?;
    m.add_function(wrap_pyfunction!(line_combine, m)?)?;
    m.add_function(wrap_pyfunction!(line_stitch, m)?)?;
    m.add_function(wrap_pyfunction!(line_fuse, m)?)?;
    m.add_class::<LineStore>()?;
    Ok(())
}
