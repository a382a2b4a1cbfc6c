"""A whole line's fastener map on Dask (``railtwin-batch identify-line``).

The work is ``railtwin identify-line``'s, placed on Dask instead of the local cores: the
Python bindings plan the line (``railtwin.line_plan``), each pilot segment and then each
segment (the pilots' again, with the combined nuisances) is a Dask task (``railtwin.line_segment``, one call into Rust that releases the GIL),
the pilots' nuisances are combined (``railtwin.line_combine``) and the outcomes stitched and
written by the same Rust code as the CLI's (``railtwin.line_stitch``: fasteners.csv,
segments.csv, summary.json). A segment whose fit fails, whose task raises or whose worker is
lost is an outcome with its message (its fasteners are missing from the map, it is listed in
segments.csv and as a warning); the others go on. Workers read the experiment file (and its
measurement CSV) themselves: it must be at the same path on every worker.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import socket
import threading
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Dict, List, Optional, Tuple

from .track import BadInput


@dataclass
class LineRun:
    """What ``run_line`` did: the stitched result (``railtwin.line_stitch``'s dict), the
    outcomes by segment index with the worker that ran each, and wall times (s)."""

    result: dict
    workers: Dict[int, str] = field(default_factory=dict)
    startup_s: float = 0.0
    pilots_s: float = 0.0
    segments_s: float = 0.0
    wall_s: float = 0.0


def segment_task(experiment: str, index: int, shared: dict, pilot: bool, settings: dict,
                 topic: Optional[str] = None) -> Tuple[dict, str]:
    """Dask task: segment ``index`` fitted on this worker (``railtwin.line_segment``), and
    the worker's name. With ``topic``, the fit's progress messages go to the client as Dask
    events of that topic (``{"index", "pilot", "message"}``). Raises only when the bindings
    cannot run here at all."""
    import railtwin

    progress = None
    if topic:
        from distributed import get_worker

        worker = get_worker()

        def progress(message: str) -> None:
            worker.log_event(topic, {"index": index, "pilot": pilot, "message": message})

    out = railtwin.line_segment(experiment, index, shared, pilot=pilot, progress=progress,
                                **settings)
    return out, f"{socket.gethostname()}:{os.getpid()}"


class _Running:
    """A line (a tqdm bar without a bar) per running segment, showing its fit's last
    progress message; fed by the workers' events, closed when the segment ends."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self.lines: Dict[int, object] = {}
        self.ended: set = set()
        self.lock = threading.Lock()

    def event(self, event) -> None:
        from tqdm import tqdm

        msg = event[1]
        j = msg["index"]
        with self.lock:
            if j in self.ended:  # a message that came after the segment's end
                return
            line = self.lines.get(j)
            if line is None:
                line = self.lines[j] = tqdm(total=0, bar_format="  {desc}", leave=False)
            width = shutil.get_terminal_size((100, 20)).columns - 3
            line.set_description_str(f"{self.kind} {j}: {msg['message']}"[:width])

    def done(self, j: int) -> None:
        with self.lock:
            self.ended.add(j)
            line = self.lines.pop(j, None)
        if line is not None:
            line.close()

    def close(self) -> None:
        for j in list(self.lines):
            self.done(j)


def _settings_kwargs(settings: dict) -> dict:
    kw = {k: settings[k] for k in ("segment_m", "overlap_m", "lead_in_m", "pilot_segments")}
    # the rate per km of line (absent: the file's rate is per line)
    if settings.get("false_alarm_rate_per_km") is not None:
        kw["false_alarm_rate_per_km"] = settings["false_alarm_rate_per_km"]
    return kw


def describe(outcome: dict, pilot: bool) -> str:
    """One line on a finished segment (as the CLI prints it)."""
    p = outcome["plan"]
    what = "pilot" if pilot else "segment"
    if outcome.get("error"):
        return f"{what} {p['index']} FAILED: {outcome['error']}"
    return (f"{what} {p['index']} ({p['core_from_m']:.1f} .. {p['core_to_m']:.1f} m): "
            f"{len(outcome['detections'])} detection(s), {outcome['forward_runs']} runs, "
            f"{outcome['sensitivity_columns']} columns, {outcome['wall_s']:.1f} s")


def _gather(client, experiment: str, plans: List[dict], indices: List[int], shared: dict,
            pilot: bool, settings: dict, bar, log: Callable[[str], None],
            workers: Dict[int, str], fastener_bar=None, live: bool = False,
            store=None) -> List[dict]:
    """Submits the segments ``indices`` and collects their outcomes as they complete; a
    task that raises or is lost becomes a failed outcome with its message. ``live``: a line
    per running segment with its fit's progress. ``store`` (a ``railtwin.LineStore``): the
    segments it holds (fitted with ``shared``) are taken from it, not submitted, and every
    outcome collected is saved to it at once."""
    kind = "pilot" if pilot else "segment"
    reused = []
    if store is not None:
        todo = []
        for j in indices:
            out = store.take(j, shared, pilot=pilot)
            if out is None:
                todo.append(j)
                continue
            reused.append(out)
            workers[j] = ""
            log(describe(out, pilot) + " (reused)")
            bar.update()
            if fastener_bar is not None:
                fastener_bar.update(plans[j]["core_fasteners"])
        indices = todo
    if not indices:
        return reused
    batch = uuid.uuid4().hex[:8]
    topic = f"railtwin-line-{kind}-{batch}" if live else None
    running = _Running(kind)
    if topic:
        client.subscribe_topic(topic, running.event)
    futures = {}
    t_submit = time.perf_counter()
    for j in indices:
        f = client.submit(segment_task, experiment, j, shared, pilot, settings, topic,
                          key=f"railtwin-line-{kind}-{batch}-{j}", pure=False, retries=0)
        futures[f.key] = (f, j)
    save = None if store is None else (lambda out: store.save(out, shared, pilot=pilot))
    try:
        return reused + _collect(futures, plans, kind, t_submit, bar, log, workers,
                                 fastener_bar, running, save)
    finally:
        if topic:
            client.unsubscribe_topic(topic)
        running.close()


def _collect(futures, plans, kind, t_submit, bar, log, workers, fastener_bar, running,
             save=None):
    """The outcomes of ``futures`` as they complete (see ``_gather``), each passed to
    ``save`` first when given."""
    import railtwin
    from distributed import as_completed

    pilot = kind == "pilot"
    outcomes = []
    for f in as_completed([f for f, _ in futures.values()]):
        j = futures[f.key][1]
        running.done(j)
        try:
            out, worker = f.result()
        except Exception as e:  # noqa: BLE001 - the task raised, or its worker was lost
            out = railtwin.line_failed_segment(plans[j], f"{kind} task on Dask: "
                                               f"{type(e).__name__}: {e}",
                                               time.perf_counter() - t_submit)
            worker = ""
        workers[j] = worker
        if save is not None:
            save(out)
        outcomes.append(out)
        log(describe(out, pilot) + (f" [{worker}]" if worker else ""))
        bar.update()
        if fastener_bar is not None:
            fastener_bar.update(plans[j]["core_fasteners"])
    return outcomes


def run_line(experiment: str, out_dir: Optional[Path], settings: Optional[dict] = None,
             scheduler: Optional[str] = None, n_workers: int = 2, threads_per_worker: int = 1,
             progress: bool = False, log: Callable[[str], None] = print,
             client=None, model_threads: Optional[int] = None,
             plan: Optional[dict] = None, resume: bool = True) -> LineRun:
    """Identifies the line of ``experiment`` on Dask (an in-process LocalCluster of
    ``n_workers`` processes x ``threads_per_worker`` threads, the cluster at ``scheduler``,
    or ``client``): the pilots, the pass's nuisances, every segment, the stitched map
    (written to ``out_dir`` when given). ``model_threads``: the model's threads in each
    LocalCluster worker (RAYON_NUM_THREADS; default 1: a worker fits one segment at a time,
    its Jacobian in one chunk; the map does not depend on it). ``plan``: ``railtwin.line_plan(experiment, **settings)`` if already made. ``settings``: ``segment_m``, ``overlap_m``,
    ``lead_in_m``, ``pilot_segments`` (missing ones: ``railtwin.line_defaults()``).
    With ``out_dir``, each segment's outcome is written to ``out_dir/segments`` as it comes
    back (``railtwin.LineStore``, the files of ``railtwin identify-line``), and with
    ``resume`` (the default) the segments already there from an earlier run of the same
    inputs are reused, not fitted again: a run that stopped resumes where it was. Raises
    ``railtwin.BadInputError`` for a bad experiment or setting, ``railtwin.RunError`` when
    a pilot fails (no segment can be fitted without the pass's nuisances)."""
    import railtwin
    from tqdm import tqdm

    from .sweep import dask_client

    t0 = time.perf_counter()
    experiment = str(Path(experiment).resolve())
    if plan is None:
        plan = railtwin.line_plan(experiment, **(settings or {}))
    kw = _settings_kwargs(plan["settings"])
    plans = plan["segments"]
    pilots = plan["pilots"]
    workers: Dict[int, str] = {}
    store = None
    if out_dir is not None:
        store = railtwin.LineStore(str(out_dir), experiment, resume=resume, **kw)
        _announce(store, log)
    with contextlib.ExitStack() as stack:
        if client is None:
            env = {"RAYON_NUM_THREADS": str(model_threads or 1)}
            client = dask_client(stack, scheduler, n_workers, threads_per_worker, env)
        t1 = time.perf_counter()
        shared = plan["start"]
        pilot_outcomes: List[dict] = []
        if pilots:
            with tqdm(total=len(pilots), desc="pilots", unit="segment",
                      disable=not progress) as bar:
                pilot_outcomes = _gather(client, experiment, plans, pilots, shared, True, kw,
                                         bar, _writer(log, progress), workers, live=progress,
                                         store=store)
            shared = railtwin.line_combine(experiment, shared, pilot_outcomes)
        t2 = time.perf_counter()
        with contextlib.ExitStack() as bars:
            bar = bars.enter_context(tqdm(total=len(plans), desc="segments", unit="segment",
                                          disable=not progress, position=0))
            fbar = bars.enter_context(tqdm(total=plan["fasteners"], desc="fasteners (all)",
                                           unit="fastener", disable=not progress, position=1))
            # every segment with the combined nuisances, the pilots' again (a pilot's
            # supports move with its own nuisances); the longest fits first: the workers
            # end together
            order = sorted(range(len(plans)), key=lambda j: -plans[j]["core_fasteners"])
            outcomes = _gather(client, experiment, plans, order, shared, False, kw, bar,
                               _writer(log, progress), workers, fbar, live=progress,
                               store=store)
        t3 = time.perf_counter()
    result = railtwin.line_stitch(experiment, shared, pilot_outcomes, outcomes,
                                  time.perf_counter() - t0,
                                  out_dir=None if out_dir is None else str(out_dir),
                                  false_alarm_rate_per_km=kw.get("false_alarm_rate_per_km"))
    return LineRun(result=result, workers=workers, startup_s=t1 - t0, pilots_s=t2 - t1,
                   segments_s=t3 - t2, wall_s=time.perf_counter() - t0)


def _announce(store, log: Callable[[str], None]) -> None:
    """Says what a run takes over from the segment files of its output directory."""
    f = store.found
    if f["reusable"]:
        again = f" ({f['failed']} that failed fitted again)" if f["failed"] else ""
        log(f"resuming: {f['reusable']} segment(s) done by an earlier run of the same inputs, "
            f"reused from {store.dir}{again}")
    if f["removed"]:
        log(f"{store.dir}: {f['removed']} segment file(s) of other inputs (or a --fresh run) "
            "removed")


def _writer(log: Callable[[str], None], progress: bool) -> Callable[[str], None]:
    """``log``, with the bars cleared around each line while they are shown (so that they
    stay whole)."""
    if not progress:
        return log
    from tqdm import tqdm

    def write(s: str) -> None:
        with tqdm.external_write_mode():
            log(s)

    return write


def check_experiment(path: str) -> None:
    """BadInput unless ``path`` is a readable file (before a cluster is started)."""
    p = Path(path)
    if not p.is_file():
        raise BadInput(f"EXPERIMENT {path}: no such file (an experiment file of one on-board "
                       "pass, e.g. from `railtwin synth --line-m L`)")


__all__ = ["LineRun", "run_line", "segment_task", "describe", "check_experiment"]
