"""One railtwin FMU instance, reused run after run (instantiate once, `fmi2Reset` between runs).

The FMU's variable names come from its modelDescription.xml (generated from
`fmu/src/variables.rs`); nothing here hard-codes a value reference.

A run is described by a :class:`RunSpec` (plain data, picklable, so that Dask can ship it)
and returns a :class:`RunResult`: the summary row and, when asked, the sampled time series.
A run that the FMU refuses or that fails is returned with ``status = "failed"`` and the FMU's
log text as its message, never raised: batch drivers must not lose a run.
"""

from __future__ import annotations

import atexit
import ctypes
import itertools
import math
import os
import shutil
import sys
import time
import weakref
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Discard,
    fmi2Fatal,
    free,
)
from fmpy.logging import addLoggerProxy

from . import names
from .track import TrackGrid

# Status labels of fmi2Status, for log lines.
_STATUS = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]

# The outputs sampled at every communication point, in this order (columns of the series).
SERIES_OUTPUTS: List[str] = (
    [names.X_FRONT]
    + [names.contact_force(j) for j in (1, 2, 3, 4)]
    + [names.CARBODY_ACC]
    + [names.sensor_displacement(0)]
    + [names.rail_under_wheel(j) for j in (1, 2, 3, 4)]
)


@dataclass
class RunSpec:
    """One run of the FMU.

    Attributes:
        run_id: identifier of the run in its batch (row key of the results).
        speed_kmh: vehicle speed, km/h.
        failed_fasteners: ``{x_m: gamma}`` of the failed fasteners (x on the fastener grid, m;
            gamma the invalidation factor, k = (1 - gamma) kf). Every other fastener is healthy.
        sensor_x_m: position of the rail sensor whose displacement is summarised as
            ``rail_u_fsf_max_m``, m (normally the failed fastener).
        distance_m: travel of the leading wheelset, m (stop time = distance / speed).
        x_front_start_m: start position of the leading wheelset, m.
        step_s: communication step, s (the internal Newmark step is ``dt_s``).
        dt_s: internal time step, s (None: the FMU's default, the paper's 1e-4 s).
        settle_m: metres of travel left out of the extremes (start-up transient), m.
        fastener_gamma: optional per-fastener gammas by 0-based fastener index ``i`` (the FMU's
            ``fastener_gamma[i + 1]``: its names count from 1);
            overrides ``failed_fasteners`` where both name a fastener.
        fastener_stiffness: optional per-fastener stiffness factors by index ``i`` of
            ``fastener_stiffness_factor[i + 1]`` (Monte Carlo designs; k_i = s_i (1 - gamma_i) kf).
        extra: other FMU parameters by FMU variable name (e.g. ``track.elements_per_spacing``).
        rail_profile_file: optional path of a rail profile CSV (header ``x_m,z_m``, m,
            downward positive) for the FMU's String parameter ``rail_profile_file``; it must
            be readable where the run executes (the Dask worker).
        inputs: descriptive inputs copied into the result row (gamma, failure_x_m, seed ...).
    """

    run_id: int
    speed_kmh: float
    failed_fasteners: Dict[float, float] = field(default_factory=dict)
    sensor_x_m: float = 65.2
    distance_m: float = 100.0
    x_front_start_m: float = 0.0
    step_s: float = 1e-3
    dt_s: Optional[float] = None
    settle_m: float = 0.0
    fastener_gamma: Dict[int, float] = field(default_factory=dict)
    fastener_stiffness: Dict[int, float] = field(default_factory=dict)
    extra: Dict[str, float] = field(default_factory=dict)
    rail_profile_file: Optional[str] = None
    inputs: Dict[str, object] = field(default_factory=dict)

    @property
    def stop_time_s(self) -> float:
        """Stop time of the run, s."""
        return self.distance_m / (self.speed_kmh / 3.6)


@dataclass
class RunResult:
    """Outcome of one run: the summary row and, if recorded, the time series."""

    row: Dict[str, object]
    series: Optional[Dict[str, np.ndarray]] = None

    @property
    def ok(self) -> bool:
        return self.row["status"] == "ok"


# Summary columns (outputs) of a row, with their units in the names.
SUMMARY_COLUMNS = [
    "contact_force_max_n",
    "contact_force_w1_min_n",
    "contact_force_w1_max_n",
    "rail_u_fsf_max_m",
    "rail_u_under_wheel_max_m",
    "carbody_acc_max_m_s2",
    "t_end_s",
    "n_samples",
]


def summarise(series: Dict[str, np.ndarray], x_front_start_m: float, settle_m: float) -> dict:
    """Extremes of a sampled run: contact forces (N), rail displacement at the sensor and
    under the wheels (m, downward positive), largest carbody acceleration magnitude (m/s^2).
    Samples within the first ``settle_m`` metres of travel are left out."""
    x = series[names.X_FRONT]
    keep = x >= x_front_start_m + settle_m - 1e-9
    if not keep.any():
        keep = np.ones_like(x, dtype=bool)
    forces = np.vstack([series[names.contact_force(j)][keep] for j in (1, 2, 3, 4)])
    under = np.vstack([series[names.rail_under_wheel(j)][keep] for j in (1, 2, 3, 4)])
    f1 = series[names.contact_force(1)][keep]
    return {
        "contact_force_max_n": float(forces.max()),
        "contact_force_w1_min_n": float(f1.min()),
        "contact_force_w1_max_n": float(f1.max()),
        "rail_u_fsf_max_m": float(series[names.sensor_displacement(0)][keep].max()),
        "rail_u_under_wheel_max_m": float(under.max()),
        "carbody_acc_max_m_s2": float(np.abs(series[names.CARBODY_ACC][keep]).max()),
        "t_end_s": float(series["time_s"][-1]),
        "n_samples": int(len(x)),
    }


# ----- the FMU logger ------------------------------------------------------------------------
# fmpy's native proxy (fmpy.logging.addLoggerProxy), which formats the variadic message that
# ctypes cannot pass to Python, keeps the Python logger in ONE process-wide static. A logger
# per instance would leave that static pointing at a freed callback once its runner is
# collected (a segfault at the next message). So there is one logger for the process, alive
# as long as this module, and it hands each message to its runner by instance name.
_RUNNERS: "weakref.WeakValueDictionary[str, FmuRunner]" = weakref.WeakValueDictionary()
_SERIAL = itertools.count()


def _log_message(env, instance_name, status, category, message):
    """fmi2CallbackLogger, after fmpy's proxy has formatted the message."""
    name = instance_name.decode("utf-8", "replace") if instance_name else ""
    label = _STATUS[status] if 0 <= status < len(_STATUS) else str(status)
    text = message.decode("utf-8", "replace") if message else ""
    runner = _RUNNERS.get(name)
    if runner is not None:
        runner._log.append(f"[{label}] {text}")
    else:
        print(f"[{label}] {name}: {text}", file=sys.stderr)


_LOGGER = fmi2CallbackLoggerTYPE(_log_message)
_CALLBACKS = fmi2CallbackFunctions()
_CALLBACKS.logger = _LOGGER
_CALLBACKS.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
_CALLBACKS.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
addLoggerProxy(ctypes.byref(_CALLBACKS))  # _CALLBACKS.logger is now the native proxy


def _pin_logger() -> None:
    """Points fmpy's proxy at this module's logger again (other fmpy users, e.g.
    fmpy.simulate_fmu, may have pointed it elsewhere). A scratch struct is used, since
    addLoggerProxy replaces the struct's logger by the proxy."""
    scratch = fmi2CallbackFunctions()
    scratch.logger = _LOGGER
    addLoggerProxy(ctypes.byref(scratch))


class FmuRunner:
    """One instance of the railtwin FMU, reused for many runs.

    The FMU is extracted once into a temporary directory (removed at exit) and instantiated
    once; between runs it is reset with ``fmi2Reset`` (every variable back to its start
    value), and re-instantiated only after ``fmi2Fatal``.
    """

    def __init__(self, fmu_path: str | Path, instance_name: str = "railtwin"):
        self.fmu_path = str(fmu_path)
        self.md = read_model_description(self.fmu_path)
        if self.md.coSimulation is None:
            raise ValueError(f"{self.fmu_path}: not a co-simulation FMU")
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.start = {
            v.name: float(v.start)
            for v in self.md.modelVariables
            if v.start is not None and v.type != "String"
        }
        self.grid = TrackGrid.from_start_values(self.start)
        self.n_gammas = sum(1 for n in self.vars if n.startswith("fastener_gamma["))
        self._series_vrs = [self.vars[n].valueReference for n in SERIES_OUTPUTS]
        self._gamma_vrs = [
            self.vars[names.fastener_gamma(i)].valueReference for i in range(self.n_gammas)
        ]
        self.unzipdir = extract(self.fmu_path)
        atexit.register(shutil.rmtree, self.unzipdir, True)
        # Unique: the shared logger finds this runner's log by the instance name.
        self.instance_name = f"{instance_name}-{os.getpid()}-{next(_SERIAL)}"
        self._log: List[str] = []
        _RUNNERS[self.instance_name] = self
        self.fmu: Optional[FMU2Slave] = None
        self._needs_reset = False
        self.n_instantiations = 0
        self._instantiate()

    # ----- instance life cycle -------------------------------------------------------------

    def _instantiate(self) -> None:
        _pin_logger()
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=self.instance_name,
        )
        self.fmu.instantiate(callbacks=_CALLBACKS, loggingOn=True)
        self.n_instantiations += 1
        self._needs_reset = False

    def _renew(self) -> None:
        """Reset the instance for the next run; re-instantiate if reset is refused."""
        if not self._needs_reset:
            return
        try:
            self.fmu.reset()
            self._needs_reset = False
        except FMICallException:
            self._free()
            self._instantiate()

    def _free(self) -> None:
        if self.fmu is not None:
            try:
                self.fmu.freeInstance()
            except Exception:  # noqa: BLE001 - the instance is gone either way
                pass
            self.fmu = None

    def close(self) -> None:
        """Free the instance and unload the binary."""
        self._free()

    # ----- running -------------------------------------------------------------------------

    def start_values(self, spec: RunSpec) -> Dict[str, float]:
        """The FMU parameter values of a run (every fastener gamma and stiffness factor is set:
        after a reset the FMU's own defaults, with the paper's failed fastener, would otherwise
        remain, or the previous run's factors)."""
        gammas = [0.0] * self.n_gammas
        factors = [1.0] * self.n_gammas
        for i, f in spec.fastener_stiffness.items():
            factors[int(i)] = float(f)
        for x_m, g in spec.failed_fasteners.items():
            gammas[self.grid.index_of(x_m)] = float(g)
        for i, g in spec.fastener_gamma.items():
            gammas[int(i)] = float(g)
        values = {
            names.SPEED: float(spec.speed_kmh),
            names.X_FRONT_START: float(spec.x_front_start_m),
            names.sensor_x(0): float(spec.sensor_x_m),
        }
        if spec.dt_s is not None:
            values[names.DT] = float(spec.dt_s)
        values.update(spec.extra)
        for i, g in enumerate(gammas):
            values[names.fastener_gamma(i)] = g
        for i, f in enumerate(factors):
            values[names.fastener_stiffness_factor(i)] = f
        return values

    def _set(self, values: Dict[str, float]) -> None:
        real_vr, real_v, int_vr, int_v = [], [], [], []
        for name, x in values.items():
            v = self.vars.get(name)
            if v is None:
                raise KeyError(f"the FMU has no variable {name!r}")
            if v.type == "Integer":
                int_vr.append(v.valueReference)
                int_v.append(int(x))
            else:
                real_vr.append(v.valueReference)
                real_v.append(float(x))
        # One variable at a time, so that the FMU's message names the one it refuses.
        for vr, x in zip(real_vr, real_v):
            self.fmu.setReal([vr], [x])
        for vr, x in zip(int_vr, int_v):
            self.fmu.setInteger([vr], [x])

    def run(self, spec: RunSpec, record: bool = False) -> RunResult:
        """Run one case; never raises for a failure of the FMU (status = "failed")."""
        wall0, cpu0 = time.perf_counter(), time.thread_time()
        _pin_logger()
        self._renew()
        self._log.clear()
        self._needs_reset = True
        row: Dict[str, object] = {"run_id": spec.run_id}
        row.update(spec.inputs)
        row.update(
            {
                "speed_kmh": spec.speed_kmh,
                "sensor_x_m": spec.sensor_x_m,
                "distance_m": spec.distance_m,
                "step_s": spec.step_s,
            }
        )
        status, message = "ok", ""
        samples: List[List[float]] = []
        times: List[float] = []
        fmu = self.fmu
        try:
            values = self.start_values(spec)
            stop = spec.stop_time_s
            if not (math.isfinite(stop) and stop > 0):
                raise ValueError(f"speed_kmh = {spec.speed_kmh}: must be > 0")
            fmu.setupExperiment(startTime=0.0, stopTime=stop)
            fmu.enterInitializationMode()
            self._set(values)
            if spec.rail_profile_file:
                fmu.setString([self.vars[names.RAIL_PROFILE_FILE].valueReference],
                              [str(spec.rail_profile_file)])
            fmu.exitInitializationMode()
            times.append(0.0)
            samples.append(fmu.getReal(self._series_vrs))
            n = max(1, int(math.ceil(stop / spec.step_s - 1e-9)))
            t = 0.0
            for k in range(1, n + 1):
                t_next = stop if k == n else k * spec.step_s
                try:
                    fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
                except FMICallException as e:
                    if e.status == fmi2Discard:
                        status = "stopped"
                        break
                    raise
                t = t_next
                times.append(t)
                samples.append(fmu.getReal(self._series_vrs))
        except FMICallException as e:
            status = "failed"
            if e.status == fmi2Fatal:
                self._free()
                self._instantiate()
        except (ValueError, KeyError, IndexError) as e:
            status = "failed"
            self._log.append(f"[ERROR] {e}")
        errors = [m for m in self._log if not m.startswith("[OK]")]
        if status != "ok":
            message = " | ".join(errors) if errors else "the FMU returned an error status"
        series = None
        if len(samples) >= 1:
            arr = np.asarray(samples, dtype=float)
            series = {"time_s": np.asarray(times)}
            for c, name in enumerate(SERIES_OUTPUTS):
                series[name] = arr[:, c]
        if status in ("ok", "stopped") and series is not None and len(times) > 1:
            row.update(summarise(series, spec.x_front_start_m, spec.settle_m))
        else:
            row.update({c: float("nan") for c in SUMMARY_COLUMNS})
        row["status"] = status
        row["message"] = message
        row["wall_s"] = time.perf_counter() - wall0
        row["cpu_s"] = time.thread_time() - cpu0  # CPU time of this thread, s
        return RunResult(row=row, series=series if record else None)
