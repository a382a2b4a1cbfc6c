"""Batches of runs: designs (grid, Monte Carlo) and their execution, serial or on Dask, through
the FMU (``backend="fmu"``) or the Python bindings (``backend="bindings"``,
:mod:`railtwin_batch.bindings_runner`: one call per run, no FMI).

With the FMU, on Dask every worker thread holds ONE FMU instance (:class:`FmuRunner`), created
at its first task and reset between runs. The FMU file itself is scattered to the workers once (they need
no shared file system). A run that fails is a row with ``status = "failed"`` and the FMU's
message; a task whose worker dies is recorded the same way, so no run is ever lost.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import logging
import os
import socket
import subprocess
import tempfile
import threading
import time
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, List, Optional, Sequence, Tuple

import numpy as np
import pandas as pd

from .fmu_runner import SUMMARY_COLUMNS, FmuRunner, RunSpec
from .track import BadInput, TrackGrid

# ----- designs ------------------------------------------------------------------------------


def grid_design(
    gammas: Sequence[float],
    speeds_kmh: Sequence[float],
    failure_xs_m: Sequence[float],
    grid: TrackGrid,
    distance_m: float = 100.0,
    x_front_start_m: float = 0.0,
    step_s: float = 1e-3,
    dt_s: Optional[float] = None,
    settle_m: float = 0.0,
) -> List[RunSpec]:
    """Full factorial: every (gamma, speed, failure position); sensor 0 on the failed fastener.

    Failure positions are checked against the fastener grid here (BadInput); gammas are
    passed to the FMU as given, so that an out-of-range gamma is a failed run with the FMU's
    message, like any other refused parameter (`railtwin-batch sweep` refuses it before any
    run: exit 2)."""
    for x in failure_xs_m:
        grid.index_of(x)
    for v in speeds_kmh:
        if not v > 0:
            raise BadInput(f"--speed {v}: speeds must be > 0 km/h")
    specs = []
    for x in failure_xs_m:
        for v in speeds_kmh:
            for g in gammas:
                specs.append(
                    RunSpec(
                        run_id=len(specs),
                        speed_kmh=float(v),
                        failed_fasteners={float(x): float(g)},
                        sensor_x_m=float(x),
                        distance_m=distance_m,
                        x_front_start_m=x_front_start_m,
                        step_s=step_s,
                        dt_s=dt_s,
                        settle_m=settle_m,
                        inputs={"gamma": float(g), "failure_x_m": float(x)},
                    )
                )
    return specs


@dataclass(frozen=True)
class StiffnessDistribution:
    """Distribution of the fastener stiffness factor s = kf_i / kf (Mehrali et al.: random
    foundation stiffness along the track). ``kind`` is normal or lognormal (``mean``, ``cov``
    of s) or uniform (``low``, ``high``)."""

    kind: str = "normal"
    mean: float = 0.9
    cov: float = 0.1
    low: float = 0.5
    high: float = 1.0

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        if self.kind == "normal":
            return rng.normal(self.mean, self.cov * self.mean, n)
        if self.kind == "lognormal":
            s2 = np.log1p(self.cov**2)
            return rng.lognormal(np.log(self.mean) - s2 / 2, np.sqrt(s2), n)
        if self.kind == "uniform":
            return rng.uniform(self.low, self.high, n)
        raise BadInput(f"--kf-dist {self.kind!r}: allowed are normal, lognormal, uniform")


def monte_carlo_design(
    n_runs: int,
    seed: int,
    dist: StiffnessDistribution,
    grid: TrackGrid,
    speed_kmh: float = 80.0,
    sensor_x_m: float = 65.2,
    distance_m: float = 100.0,
    x_front_start_m: float = 0.0,
    step_s: float = 1e-3,
    dt_s: Optional[float] = None,
    settle_m: float = 0.0,
) -> Tuple[List[RunSpec], pd.DataFrame]:
    """Random fastener stiffness along the whole rail, one draw of every fastener per run.

    Each fastener's factor s_i goes to the FMU's ``fastener_stiffness_factor[i + 1]``
    (k_i = s_i kf); draws below 0 are clipped to 0 (counted in ``n_clipped_negative``) and
    draws above the FMU's upper limit (100) to it. Run r's draws come from
    ``numpy.random.default_rng([seed, r])``: reproducible whatever the order of execution.
    Returns the specs and the drawn factors (one row per run, one column per fastener)."""
    if n_runs < 1:
        raise BadInput(f"--n-runs {n_runs}: must be >= 1")
    if not speed_kmh > 0:
        raise BadInput(f"--speed {speed_kmh}: must be > 0 km/h")
    n_f = len(grid.positions_m())
    specs, draws = [], []
    for r in range(n_runs):
        rng = np.random.default_rng([seed, r])
        s = dist.draw(rng, n_f)
        draws.append(s)
        factor = np.clip(s, 0.0, 100.0)
        specs.append(
            RunSpec(
                run_id=r,
                speed_kmh=float(speed_kmh),
                sensor_x_m=sensor_x_m,
                distance_m=distance_m,
                x_front_start_m=x_front_start_m,
                step_s=step_s,
                dt_s=dt_s,
                settle_m=settle_m,
                fastener_stiffness={i: float(f) for i, f in enumerate(factor)},
                inputs={
                    "seed": seed,
                    "kf_dist": dist.kind,
                    "kf_factor_min": float(s.min()),
                    "kf_factor_mean": float(s.mean()),
                    # after clipping to what the FMU accepts, s in [0, 100]
                    "kf_factor_mean_effective": float(factor.mean()),
                    "kf_factor_at_sensor": float(s[grid.index_of(sensor_x_m)]),
                    "n_clipped_negative": int((s < 0.0).sum()),
                },
            )
        )
    factors = pd.DataFrame(np.vstack(draws), columns=[f"kf_factor[{i}]" for i in range(n_f)])
    factors.insert(0, "run_id", range(n_runs))
    return specs, factors


def with_profiles(specs: Sequence[RunSpec], profiles: Sequence[Tuple[str, str]]) -> List[RunSpec]:
    """Every run of ``specs`` over every rail profile ``(label, csv path)``: the profile is
    the FMU's ``rail_profile_file``; the label goes into the row as ``profile``. Run ids are
    renumbered (profile-major)."""
    out: List[RunSpec] = []
    for label, path in profiles:
        for s in specs:
            out.append(dataclasses.replace(s, run_id=len(out), rail_profile_file=str(path),
                                           inputs={**s.inputs, "profile": label}))
    return out


def spectrum_profiles(railtwin: str, spectrum: str, seeds: Sequence[int],
                      out_dir: Path) -> List[Tuple[str, str]]:
    """One rail profile per seed, generated from ``spectrum`` by ``railtwin profile`` (the
    model's own generator, so the FMU run equals ``railtwin simulate`` with that spectrum and
    seed) into ``out_dir/profiles/<spectrum>_seed<N>.csv``. Returns ``(label, path)``."""
    d = Path(out_dir) / "profiles"
    d.mkdir(parents=True, exist_ok=True)
    out = []
    for seed in seeds:
        path = d / f"{spectrum}_seed{int(seed)}.csv"
        r = subprocess.run([railtwin, "profile", "--spectrum", spectrum, "--seed", str(int(seed)),
                            "--out", str(path)], capture_output=True, text=True)
        if r.returncode != 0:
            raise BadInput(f"--profile-spectrum {spectrum} --profile-seeds {seed}: "
                           f"{r.stderr.strip() or 'railtwin profile failed'}")
        out.append((f"{spectrum} seed {int(seed)}", str(path.resolve())))
    return out


# ----- execution ----------------------------------------------------------------------------

_local = threading.local()


def _runner(fmu_path: str) -> FmuRunner:
    """The FMU instance of this thread (one per Dask worker thread), created once."""
    cache = getattr(_local, "runners", None)
    if cache is None:
        cache = _local.runners = {}
    if fmu_path not in cache:
        cache[fmu_path] = FmuRunner(fmu_path)
    return cache[fmu_path]


def failed_row(spec: RunSpec, message: str) -> dict:
    row = {"run_id": spec.run_id, **spec.inputs, "speed_kmh": spec.speed_kmh,
           "sensor_x_m": spec.sensor_x_m, "distance_m": spec.distance_m, "step_s": spec.step_s}
    row.update({c: float("nan") for c in SUMMARY_COLUMNS})
    row.update({"status": "failed", "message": message, "wall_s": float("nan"), "cpu_s": float("nan")})
    return row


def run_one(spec: RunSpec, fmu_path: str) -> dict:
    """One run on this thread's FMU instance; the row, never an exception."""
    try:
        runner = _runner(fmu_path)
        row = runner.run(spec).row
        row["n_instantiations"] = runner.n_instantiations
    except Exception as e:  # noqa: BLE001 - e.g. the FMU cannot be loaded on this worker
        row = failed_row(spec, f"{type(e).__name__}: {e}")
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return row


def run_one_bindings(spec: RunSpec) -> dict:
    """One run through the Python bindings; the row, never an exception."""
    from . import bindings_runner

    try:
        row = bindings_runner.run(spec).row
    except Exception as e:  # noqa: BLE001 - e.g. the bindings are not installed on this worker
        row = failed_row(spec, f"{type(e).__name__}: {e}")
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return row


def _local_fmu(blob: Tuple[str, bytes]) -> str:
    """The FMU bytes shipped by the client, as a file on this worker (written once)."""
    sha, data = blob
    path = Path(tempfile.gettempdir()) / f"railtwin-batch-{sha[:16]}.fmu"
    if not path.exists():
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".fmu.tmp")
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    return str(path)


def run_one_shipped(spec: RunSpec, blob: Tuple[str, bytes]) -> dict:
    """Dask task: one run with the FMU the client scattered."""
    try:
        path = _local_fmu(blob)
    except Exception as e:  # noqa: BLE001
        return failed_row(spec, f"cannot write the FMU on this worker: {e}")
    return run_one(spec, path)


def _progress(total: int, enabled: bool, desc: str):
    from tqdm import tqdm

    return tqdm(total=total, disable=not enabled, desc=desc, unit="run")


def _frame(rows: Iterable[dict]) -> pd.DataFrame:
    df = pd.DataFrame(sorted(rows, key=lambda r: r["run_id"]))
    front = [c for c in ("run_id", "status") if c in df.columns]
    return df[front + [c for c in df.columns if c not in front]]


def run_serial(specs: Sequence[RunSpec], fmu_path: Optional[str], progress: bool = False,
               backend: str = "fmu", log: Optional[Callable[[dict], None]] = None) -> pd.DataFrame:
    """Every run in this process, one after the other, on one FMU instance (or through the
    bindings: ``backend="bindings"``, ``fmu_path`` unused). ``progress``: a progress bar;
    ``log``: called with each row as its run ends."""
    rows = []
    with _progress(len(specs), progress, "runs (serial)") as bar:
        for s in specs:
            rows.append(run_one_bindings(s) if backend == "bindings" else run_one(s, str(fmu_path)))
            bar.update()
            if log is not None:
                log(rows[-1])
    return _frame(rows)


@dataclass
class BatchTiming:
    """Wall times of a Dask batch, s."""

    startup_s: float = 0.0  # cluster start / connect and FMU shipping
    runs_s: float = 0.0  # from the first submit to the last result


def run_dask(
    specs: Sequence[RunSpec],
    fmu_path: Optional[str],
    scheduler: Optional[str] = None,
    n_workers: int = 2,
    threads_per_worker: int = 1,
    progress: bool = False,
    timing: Optional[BatchTiming] = None,
    client=None,
    backend: str = "fmu",
    log: Optional[Callable[[dict], None]] = None,
) -> pd.DataFrame:
    """Every run on Dask: an in-process LocalCluster (``n_workers`` processes of
    ``threads_per_worker`` threads), or the cluster at ``scheduler`` (tcp://HOST:PORT), or an
    existing ``client``. Workers need this package installed (``pip install railtwin-batch``
    or ``pip install -e python/``) but not the FMU file; with ``backend="bindings"`` they need
    the bindings (``pip install ./crates/railtwin-py``) and no FMU at all. ``log``: called
    with each row as its run ends (in the order they end)."""
    from distributed import as_completed

    t0 = time.perf_counter()
    blob = None
    if backend != "bindings":
        data = Path(fmu_path).read_bytes()
        blob = (hashlib.sha256(data).hexdigest(), data)
    with contextlib.ExitStack() as stack:
        if client is None:
            client = dask_client(stack, scheduler, n_workers, threads_per_worker)
        blob_f = None if blob is None else client.scatter(blob, broadcast=True, hash=False)
        t1 = time.perf_counter()
        batch = uuid.uuid4().hex[:8]
        futures = {}
        # Longest runs first (simulated time ~ cost): the workers finish together.
        for s in sorted(specs, key=lambda s: -s.stop_time_s):
            task, args = (run_one_bindings, (s,)) if blob_f is None else (run_one_shipped, (s, blob_f))
            f = client.submit(task, *args, key=f"railtwin-run-{batch}-{s.run_id}",
                              pure=False, retries=0, priority=s.stop_time_s)
            futures[f.key] = (f, s)
        rows = []
        with _progress(len(specs), progress, "runs (dask)") as bar:
            for f in as_completed([f for f, _ in futures.values()]):
                spec = futures[f.key][1]
                try:
                    rows.append(f.result())
                except Exception as e:  # noqa: BLE001 - worker lost, task cancelled ...
                    rows.append(failed_row(spec, f"task lost on Dask: {type(e).__name__}: {e}"))
                bar.update()
                if log is not None:
                    log(rows[-1])
        t2 = time.perf_counter()
    if timing is not None:
        timing.startup_s, timing.runs_s = t1 - t0, t2 - t1
    return _frame(rows)


def dask_client(stack: contextlib.ExitStack, scheduler: Optional[str], n_workers: int,
                threads_per_worker: int, env: Optional[dict] = None):
    """A Dask client entered into ``stack``: of the running cluster at ``scheduler``
    (tcp://HOST:PORT; this package is shipped to its workers), or of an in-process
    LocalCluster of ``n_workers`` processes with ``threads_per_worker`` threads each and the
    environment variables ``env`` in every worker process.

    The LocalCluster's workers keep glibc's own malloc tuning: Dask's nannies set
    ``MALLOC_TRIM_THRESHOLD_=65536`` in their workers (``distributed.nanny.pre-spawn-environ``),
    which fixes glibc's thresholds, so that every allocation above 128 KiB is a fresh mmap
    whose pages fault in again; a line segment's fit then takes 14 % more CPU (twice the page
    faults: measured with ``perf stat`` on the CLI with and without that variable)."""
    import dask
    from distributed import Client, LocalCluster

    if scheduler:
        client = stack.enter_context(Client(scheduler))
        _upload_package(client)
        return client
    with dask.config.set({"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None}):
        cluster = stack.enter_context(
            LocalCluster(
                n_workers=n_workers,
                threads_per_worker=threads_per_worker,
                processes=True,
                dashboard_address=None,
                silence_logs=logging.ERROR,
                **({"env": env} if env else {}),
            )
        )
    return stack.enter_context(Client(cluster))


def _upload_package(client) -> None:
    """Ships this package to the workers of a remote cluster (they then need fmpy, numpy and
    pandas, not railtwin-batch itself)."""
    import zipfile

    pkg = Path(__file__).resolve().parent
    tmpdir = tempfile.mkdtemp(prefix="railtwin-batch-")
    z = Path(tmpdir) / "railtwin_batch_pkg.zip"
    with zipfile.ZipFile(z, "w") as zf:
        for f in sorted(pkg.glob("*.py")):
            zf.write(f, f"railtwin_batch/{f.name}")
    try:
        client.upload_file(str(z))  # on sys.path of every worker, imported there
    finally:
        import shutil

        shutil.rmtree(tmpdir, ignore_errors=True)


def parse_values(text: str, option: str) -> List[float]:
    """``a,b,c`` or ``start:stop:count`` (count values, both ends included)."""
    try:
        if ":" in text:
            parts = text.split(":")
            if len(parts) != 3:
                raise ValueError
            a, b, n = float(parts[0]), float(parts[1]), int(parts[2])
            if n < 1:
                raise ValueError
            return [float(x) for x in np.round(np.linspace(a, b, n), 12)]
        vals = [float(x) for x in text.split(",") if x.strip()]
        if not vals:
            raise ValueError
        return vals
    except ValueError:
        raise BadInput(
            f"{option} {text!r}: expected a comma list (0,0.5,1) or start:stop:count (0:1:11)"
        ) from None


__all__ = [
    "grid_design",
    "monte_carlo_design",
    "StiffnessDistribution",
    "run_serial",
    "run_dask",
    "run_one",
    "BatchTiming",
    "parse_values",
]
