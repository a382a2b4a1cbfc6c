"""A :class:`RunSpec` through the Python bindings (module ``railtwin``, crates/railtwin-py)
instead of the FMU: one call of ``railtwin.simulate`` per run, no Python loop per
communication step, any number of fasteners, the GIL released while the model runs (so
Dask worker threads run in parallel).

The run is the FMU's: the same parameters (a spec's FMU variable names are scenario keys,
``fastener_gamma[i + 1]`` is fastener ``i`` of :class:`TrackGrid`), the output sampled every
``step_s`` (``output.every_n_steps = step_s / dt_s``), the same summary row (see
:func:`railtwin_batch.fmu_runner.summarise`). A run the model refuses or that fails is a row
with ``status = "failed"`` and the bindings' message (the CLI's), never an exception.
Unlike the FMU, a run whose vehicle would leave the rail is refused before it starts
(``failed``), not stopped where it leaves (``stopped``).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Dict, Optional

import numpy as np

from . import names
from .fmu_runner import SUMMARY_COLUMNS, RunResult, RunSpec, summarise
from .track import BadInput, TrackGrid


def available() -> bool:
    """Whether the bindings are installed (``pip install ./crates/railtwin-py``)."""
    try:
        import railtwin  # noqa: F401
    except ImportError:
        return False
    return True


def require() -> None:
    """BadInput unless the bindings are installed."""
    if not available():
        raise BadInput("--backend bindings: the Python bindings are not installed "
                       "(pip install ./crates/railtwin-py), or use --backend fmu")


def default_grid() -> TrackGrid:
    """The fastener grid of the default scenario (the FMU's default track)."""
    import railtwin

    t = railtwin.Scenario().to_dict()["track"]
    return TrackGrid(t["x_start_m"], t["x_end_m"], t["first_fastener_x_m"], t["fastener_spacing_m"])


def scenario_dict(spec: RunSpec, grid: TrackGrid) -> dict:
    """The scenario (nested dict) of a run."""
    xs = grid.positions_m()
    gammas: Dict[int, float] = {grid.index_of(x): float(g) for x, g in spec.failed_fasteners.items()}
    gammas.update({int(i): float(g) for i, g in spec.fastener_gamma.items()})
    d: dict = {
        "run": {"speed_kmh": float(spec.speed_kmh), "x_front_start_m": float(spec.x_front_start_m),
                "distance_m": float(spec.distance_m)},
        "track": {
            "failed_fasteners": [{"x_m": xs[i], "gamma": g} for i, g in sorted(gammas.items())],
            "fastener_stiffness": [{"x_m": xs[int(i)], "factor": float(f)}
                                   for i, f in sorted(spec.fastener_stiffness.items())],
        },
        "output": {"rail_sensors_x_m": [float(spec.sensor_x_m)]},
    }
    if spec.dt_s is not None:
        d["run"]["dt_s"] = float(spec.dt_s)
    if spec.rail_profile_file:  # the FMU's rail_profile_file: the scenario's irregularity.file
        d["irregularity"] = {"file": str(Path(spec.rail_profile_file).resolve())}
    for name, value in spec.extra.items():  # FMU parameter names are scenario keys
        table, _, key = name.partition(".")
        d.setdefault(table, {})[key] = value
    dt = d["run"].get("dt_s", 1e-4)
    every = spec.step_s / dt
    if not (every >= 1 and abs(every - round(every)) < 1e-9 * every):
        raise BadInput(f"step_s = {spec.step_s} s: the bindings sample every N time steps: "
                       f"allowed a whole multiple of dt_s = {dt} s")
    d["output"]["every_n_steps"] = int(round(every))
    return d


def series_of(history: Dict[str, np.ndarray]) -> Dict[str, np.ndarray]:
    """The FMU runner's series (its output names) from a bindings time history."""
    sensor = next(c for c in history if c.startswith("rail_u_x"))
    out = {"time_s": history["time_s"], names.X_FRONT: history["x_front_m"],
           names.CARBODY_ACC: history["carbody_acc_m_s2"], names.sensor_displacement(0): history[sensor]}
    for j in (1, 2, 3, 4):
        out[names.contact_force(j)] = history[f"contact_force_w{j}_n"]
        out[names.rail_under_wheel(j)] = history[f"rail_u_w{j}_m"]
    return out


def run(spec: RunSpec, grid: Optional[TrackGrid] = None, record: bool = False) -> RunResult:
    """One run through the bindings; never raises for a refused or failed run."""
    import railtwin

    wall0, cpu0 = time.perf_counter(), time.thread_time()
    row: Dict[str, object] = {"run_id": spec.run_id, **spec.inputs, "speed_kmh": spec.speed_kmh,
                              "sensor_x_m": spec.sensor_x_m, "distance_m": spec.distance_m,
                              "step_s": spec.step_s}
    status, message, series = "ok", "", None
    try:
        sc = railtwin.Scenario.from_dict(scenario_dict(spec, grid or default_grid()))
        series = series_of(railtwin.simulate(sc))
        row.update(summarise(series, spec.x_front_start_m, spec.settle_m))
    except (railtwin.RailtwinError, BadInput) as e:
        status, message = "failed", str(e)
        row.update({c: float("nan") for c in SUMMARY_COLUMNS})
    row["status"] = status
    row["message"] = message
    row["wall_s"] = time.perf_counter() - wall0
    row["cpu_s"] = time.thread_time() - cpu0
    return RunResult(row=row, series=series if record else None)
