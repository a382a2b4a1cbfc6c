#!/usr/bin/env python3
"""Times the 24-run sweep on a Dask LocalCluster of 2 workers x 1 thread against the same
runs made serially in one process (issue 6 target: Dask <= 0.65 x serial).

    .venv/bin/python scripts/bench_sweep.py [--fmu dist/railtwin.fmu] [--distance 100]

The 24 runs: gamma 0, 0.5, 1 x speed 60, 80, 100, 120 km/h x failed fastener at 65.2 and
66.45 m, 100 m of travel from x_front = 0, communication step 1 ms. Prints both wall times,
their ratio, and checks that both give the same numbers.
"""

import argparse
import contextlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from railtwin_batch import sweep
from railtwin_batch.fmu_runner import SUMMARY_COLUMNS
from railtwin_batch.track import TrackGrid


@contextlib.contextmanager
def _cluster(a):
    """Address of a Dask cluster of a.workers workers x 1 thread."""
    from distributed import LocalCluster

    if not a.own_sessions:
        with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster:
            yield cluster.scheduler_address
        return
    dask = str(Path(sys.executable).with_name("dask"))
    tmp = tempfile.mkdtemp(prefix="railtwin-bench-")
    sched_file = os.path.join(tmp, "scheduler.json")
    quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    procs = [subprocess.Popen([dask, "scheduler", "--port", "0", "--no-dashboard",
                               "--scheduler-file", sched_file], **quiet)]
    try:
        for _ in range(600):
            if os.path.exists(sched_file):
                break
            time.sleep(0.1)
        for _ in range(a.workers):
            procs.append(subprocess.Popen([dask, "worker", "--scheduler-file", sched_file,
                                           "--nthreads", "1", "--nworkers", "1",
                                           "--no-dashboard"], **quiet))
        with open(sched_file) as f:
            yield json.load(f)["address"]
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            p.wait(timeout=30)
        shutil.rmtree(tmp, ignore_errors=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=os.environ.get("RAILTWIN_FMU", "dist/railtwin.fmu"))
    ap.add_argument("--distance", type=float, default=100.0, help="travel per run, m")
    ap.add_argument("--step", type=float, default=1e-3, help="communication step, s")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--own-sessions", action="store_true",
                    help="run the scheduler and each worker as separate `dask` processes in their "
                         "own sessions (setsid), as on a cluster, instead of a LocalCluster "
                         "spawned from this process: with Linux sched_autogroup all processes of "
                         "one setsid group share one CPU slice when other groups keep the machine "
                         "busy, so a LocalCluster cannot get more CPU than the serial run")
    ap.add_argument("--repeat", type=int, default=1,
                    help="alternate serial and Dask this many times; report the fastest of each "
                         "(the machine may be shared)")
    a = ap.parse_args()
    from distributed import Client

    md = read_model_description(a.fmu)
    grid = TrackGrid.from_start_values({v.name: float(v.start) for v in md.modelVariables
                                        if v.start is not None})
    specs = sweep.grid_design([0.0, 0.5, 1.0], [60.0, 80.0, 100.0, 120.0], [65.2, 66.45], grid,
                              distance_m=a.distance, step_s=a.step)
    load0 = os.getloadavg()
    t_serial, t_dask, t_start = float("inf"), float("inf"), 0.0
    t0 = time.perf_counter()
    with _cluster(a) as address, Client(address) as client:
        client.wait_for_workers(a.workers, timeout=120)
        t_start = time.perf_counter() - t0
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            serial = sweep.run_serial(specs, a.fmu)
            t_serial = min(t_serial, time.perf_counter() - t0)
            timing = sweep.BatchTiming()
            dask = sweep.run_dask(specs, a.fmu, client=client, timing=timing)
            t_dask = min(t_dask, timing.startup_s + timing.runs_s)
    same = all(np.array_equal(dask[c].to_numpy(), serial[c].to_numpy(), equal_nan=True)
               for c in SUMMARY_COLUMNS)
    ok = (serial["status"] == "ok").all() and (dask["status"] == "ok").all()
    where = "own sessions (dask scheduler/worker processes)" if a.own_sessions else "LocalCluster"
    print(f"Dask cluster: {where}")
    print(f"best of {a.repeat}: {len(specs)} runs of {a.distance:g} m, communication step {a.step:g} s, {os.cpu_count()} cores")
    print(f"serial, one process, one FMU instance : {t_serial:7.2f} s "
          f"(sum of per-run wall {serial['wall_s'].sum():.2f} s)")
    print(f"Dask, {a.workers} workers x 1 thread            : {t_dask:7.2f} s "
          f"(sum of per-run wall {dask['wall_s'].sum():.2f} s; cluster start {t_start:.2f} s "
          "not counted; FMU shipping counted; round 1 also instantiates the FMUs)")
    print(f"CPU time of the runs, serial / Dask     : {serial['cpu_s'].sum():.2f} s / "
          f"{dask['cpu_s'].sum():.2f} s (equal: no Dask overhead in the runs themselves)")
    per_worker = dask.groupby("worker")["cpu_s"].sum()
    print(f"CPU time per worker                   : {', '.join(f'{x:.2f} s' for x in per_worker)} "
          f"-> on {a.workers} idle cores the ratio would be ~{per_worker.max() / serial['cpu_s'].sum():.2f} "
          "(CPU-bound estimate: busiest worker's CPU over the serial CPU)")
    print(f"load average before / after           : {load0} / {os.getloadavg()}")
    print(f"ratio Dask / serial                   : {t_dask / t_serial:7.3f} (target <= 0.65)")
    print(f"all runs ok: {ok}; Dask results identical to serial: {same}")
    return 0 if (ok and same) else 1


if __name__ == "__main__":
    sys.exit(main())
