"""Type stubs of the extension module railtwin._railtwin (crates/railtwin-py/src/lib.rs).
Units: m, s, N, rad; displacements positive downward."""

import os
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

PathLike = Union[str, "os.PathLike[str]"]

class Scenario:
    """A run scenario: every input of a simulation, the paper's values as defaults.
    `Scenario()` is the paper's gamma = 1 case at 80 km/h."""

    def __init__(self) -> None: ...
    @staticmethod
    def from_file(path: PathLike) -> "Scenario":
        """Reads and checks a TOML scenario file (the CLI's parser and messages)."""
    @staticmethod
    def from_toml(text: str, name: str = "<string>") -> "Scenario":
        """Parses and checks scenario TOML text; `name` names it in messages."""
    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> "Scenario":
        """Builds and checks a scenario from nested dicts with the keys of a scenario file;
        errors name the key path (`run.speed_kmh`)."""
    @staticmethod
    def synth_default() -> "Scenario":
        """The default scenario of `railtwin synth` (no failed fastener)."""
    def to_dict(self) -> dict[str, Any]:
        """Every key, defaults included, as nested dicts."""
    def to_toml(self) -> str:
        """The scenario as a TOML scenario file."""
    def columns(self) -> list[str]:
        """The time-history column names of a run, in order (those of the CLI's CSV)."""
    @property
    def n_steps(self) -> int:
        """Number of time steps of the run."""
    @property
    def source(self) -> str:
        """Where the scenario came from (a file, "scenario dict", "<default>")."""
    def __eq__(self, other: object) -> bool: ...

def simulate_table(
    scenario: Optional[Scenario] = None,
) -> Tuple[list[str], npt.NDArray[np.float64], npt.NDArray[np.uint32]]:
    """(columns, rows x float columns table, iterations); `railtwin.simulate` wraps it."""

def synthesize(
    scenario: Optional[Scenario] = None,
    *,
    failed: Sequence[Tuple[float, float]] = ...,
    wayside_every: Optional[int] = None,
    from_m: float = 40.2,
    to_m: float = 90.2,
    wayside_quantity: str = "rail_displacement",
    sensors: Sequence[str] = ...,
    noise: float = 0.02,
    seed: int = 1,
    rate_hz: float = 1000.0,
    declare_noise: bool = False,
    declare_offset_sd: Optional[float] = None,
    out: Optional[PathLike] = None,
    field_like: bool = False,
    data_elements_per_spacing: Optional[int] = None,
    scatter_cov: Optional[float] = None,
    speed_factor: Optional[float] = None,
    clock_offset_s: Optional[float] = None,
    gain_spread: Optional[float] = None,
    offset_fraction: Optional[float] = None,
    carbody_mass_factor: Optional[float] = None,
    dropouts: Optional[float] = None,
    spikes: Optional[float] = None,
    dead: Sequence[str] = ...,
    reversed: Sequence[str] = ...,
    line_m: Optional[float] = None,
    spectrum: Optional[str] = None,
    model_form_error: bool = False,
    data_rail_beam: Optional[str] = None,
    data_pad_length_m: Optional[float] = None,
    primary_stiffness_factor: Optional[float] = None,
    primary_damping_factor: Optional[float] = None,
    bogie_mass_factor: Optional[float] = None,
    wheelset_mass_factor: Optional[float] = None,
    hertz_factor: Optional[float] = None,
    profile_noise_m: Optional[float] = None,
    profile_short_wave_error: Optional[float] = None,
    profile_shift_m: Optional[float] = None,
    profile_interpolation: Optional[str] = None,
    pass_seed: Optional[int] = None,
) -> dict[str, Any]:
    """Synthetic measurements (`railtwin synth`, the options of the same names): keys
    `time_s` (array), `columns` (list), `measured` and `clean` (dicts of arrays by column),
    `noise_sigma` (dict of floats), `truth` (dict). A line: `line_m`, `spectrum`
    (`"german-low"` etc.); the data's model-form error: `model_form_error`, `data_rail_beam`
    (`"euler-bernoulli"` or `"timoshenko"`), `data_pad_length_m` and the vehicle's factors;
    the error of the profile given to the fit: `profile_noise_m`,
    `profile_short_wave_error`, `profile_shift_m`, `profile_interpolation` ("linear" or
    "cubic"); `pass_seed`: this pass's recorder draws.
    With `out`, also writes measurements.csv, experiment.toml, truth.json."""

class Detection:
    """A detected fastener."""

    @property
    def x_m(self) -> float: ...
    @property
    def gamma(self) -> float: ...
    @property
    def gamma_std(self) -> float: ...

class Identification:
    """The result of `identify`."""

    @property
    def x_m(self) -> npt.NDArray[np.float64]:
        """Positions of the fasteners of the search range, m."""
    @property
    def gamma(self) -> npt.NDArray[np.float64]:
        """Gamma of every fastener of the search range."""
    @property
    def gamma_std(self) -> npt.NDArray[np.float64]:
        """Standard deviation of gamma of every fastener of the search range."""
    @property
    def detections(self) -> list[Detection]: ...
    @property
    def residual_rms(self) -> float: ...
    @property
    def threshold(self) -> float: ...
    @property
    def forward_runs(self) -> int: ...
    @property
    def iterations(self) -> int: ...
    @property
    def wall_s(self) -> float: ...
    @property
    def measured(self) -> npt.NDArray[np.float64]:
        """Measured values, all sensors of all passes one after the other."""
    @property
    def fitted(self) -> npt.NDArray[np.float64]:
        """The fitted prediction, same layout as `measured`."""
    def to_dict(self) -> dict[str, Any]:
        """The whole result as `railtwin identify` writes it to result.json."""

def identify(
    experiment: Union[PathLike, Mapping[str, Any]],
    data: Optional[Mapping[str, Mapping[str, npt.ArrayLike]]] = None,
) -> Identification:
    """Identifies the failed fasteners of an experiment file or dict; with `data`, each
    `measurements.file` names a table of `data` (column name -> 1-D array)."""

# A whole line segment by segment (railtwin_identify::line; `railtwin identify-line` does the
# same on the local cores, `railtwin-batch identify-line` on Dask). Values cross as plain
# dicts (the Rust types' serde form; NaN stays NaN). A setting left None takes the value of
# `line_defaults()` (Rust's LineSettings::default(), the CLI's defaults).

def line_defaults() -> dict[str, Any]:
    """The default settings: `segment_m`, `overlap_m`, `lead_in_m` (m), `pilot_segments`,
    `pilot_placement`. `false_alarm_rate_per_km` is absent: by default the experiment
    file's `[search] false_alarm_rate` holds for the whole line."""

def line_plan(
    experiment: PathLike,
    *,
    segment_m: Optional[float] = None,
    overlap_m: Optional[float] = None,
    lead_in_m: Optional[float] = None,
    pilot_segments: Optional[int] = None,
    false_alarm_rate_per_km: Optional[float] = None,
) -> dict[str, Any]:
    """The plan of the line of an experiment file: `settings` (those used), `segments`
    (each: `index`, `core_from_m`, `core_to_m`, `search_from_m`, `search_to_m`,
    `core_fasteners`, `last`), `pilots` (indices; empty when no nuisance is estimated),
    `start` (the pass's nuisances to start from), `fasteners`, `sensors`. Raises
    `BadInputError` for a bad file or setting."""

def line_segment(
    experiment: PathLike,
    index: int,
    shared: Mapping[str, Any],
    *,
    pilot: bool = False,
    segment_m: Optional[float] = None,
    overlap_m: Optional[float] = None,
    lead_in_m: Optional[float] = None,
    pilot_segments: Optional[int] = None,
    false_alarm_rate_per_km: Optional[float] = None,
    progress: Optional[Callable[[str], None]] = None,
) -> dict[str, Any]:
    """Fits segment `index` with the pass's nuisances `shared` (a pilot estimates them from
    there) and returns its outcome; a failed fit is an outcome with `error` set, not an
    exception. The settings must be those of the plan. `progress(message)` receives the
    fit's progress messages (called from the fit's threads). Releases the GIL while it fits."""

def line_failed_segment(
    plan: Mapping[str, Any], error: str, wall_s: float = 0.0
) -> dict[str, Any]:
    """The outcome of a segment that could not be fitted (e.g. its task was lost)."""

def line_combine(
    experiment: PathLike,
    start: Mapping[str, Any],
    pilot_outcomes: Sequence[Mapping[str, Any]],
) -> dict[str, Any]:
    """The pass's nuisances from the pilots' outcomes; a failed pilot raises `RunError`."""

def line_stitch(
    experiment: PathLike,
    shared: Mapping[str, Any],
    pilot_outcomes: Sequence[Mapping[str, Any]],
    outcomes: Sequence[Mapping[str, Any]],
    wall_s: float,
    out_dir: Optional[PathLike] = None,
    false_alarm_rate_per_km: Optional[float] = None,
) -> dict[str, Any]:
    """The line's map (`railtwin identify-line`'s result) from every segment's outcome
    fitted with `shared` (the pilots' segments too) and the pilots' outcomes that gave
    `shared` (kept in `pilot_fits`, not in the map); with `out_dir`, also writes
    fasteners.csv, segments.csv and summary.json there."""

def line_fuse(
    experiments: Sequence[PathLike],
    results: Sequence[Mapping[str, Any]],
    wall_s: float,
    *,
    out_dir: Optional[PathLike] = None,
    segment_m: Optional[float] = None,
    overlap_m: Optional[float] = None,
    lead_in_m: Optional[float] = None,
    pilot_segments: Optional[int] = None,
    false_alarm_rate_per_km: Optional[float] = None,
) -> dict[str, Any]:
    """Several passes' maps of one line (`line_stitch`'s dicts) fused into one; with
    `out_dir`, also writes fasteners.csv, segments.csv, summary.json and passes.csv."""

class LineStore:
    """The finished segments of a line's run in `out_dir/segments` (the files of `railtwin
    identify-line`), each with fingerprints of the line's inputs and of the nuisances it
    was fitted with: with `resume` the files of these inputs are kept (the others removed),
    without it all are removed."""

    def __init__(
        self,
        out_dir: PathLike,
        experiment: PathLike,
        *,
        resume: bool = True,
        segment_m: Optional[float] = None,
        overlap_m: Optional[float] = None,
        lead_in_m: Optional[float] = None,
        pilot_segments: Optional[int] = None,
        false_alarm_rate_per_km: Optional[float] = None,
    ) -> None: ...
    @property
    def found(self) -> dict[str, int]:
        """`reusable`, `failed` (fitted again) and `removed` files when it was opened."""
    @property
    def dir(self) -> str:
        """The directory of the segment files."""
    def take(
        self, index: int, shared: Mapping[str, Any], *, pilot: bool = False
    ) -> Optional[dict[str, Any]]:
        """The stored outcome of segment `index` fitted with `shared`, or None (taken once)."""
    def save(
        self, outcome: Mapping[str, Any], shared: Mapping[str, Any], *, pilot: bool = False
    ) -> None:
        """Writes a segment's outcome (fitted with `shared`) to its file, whole or not at all."""
