"""Command line: ``railtwin-batch validate-paper`` and ``railtwin-batch sweep``.

Exit codes, the rule of every railtwin command: 0 success; 1 a failure of the run (a check of
validate-paper failed, with --fail-on-error a run of the sweep failed, or an unexpected error);
2 bad input or usage (a bad option or value, a missing or invalid FMU; the message names the
option, the value and what is allowed).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import shutil
import sys
import textwrap
import time
import zipfile
from pathlib import Path
from typing import List, Optional

DEFAULT_FMU = os.environ.get("RAILTWIN_FMU", "dist/railtwin.fmu")

EPILOG_TOP = """\
validate-paper needs the FMU, and so does sweep without the Python bindings (or with
--backend fmu / --fmu). Build it first (from the repository root):
  scripts/build-fmu.sh                 # writes dist/railtwin.fmu
The bindings (sweep's default backend, needed by identify-line):
  pip install ./crates/railtwin-py
then, for example:
  railtwin-batch validate-paper
  railtwin-batch sweep --gamma 0:1:11 --speed 40:120:9
  railtwin-batch sweep --backend fmu --gamma 0:1:11 --speed 40:120:9
  railtwin-batch sweep --design montecarlo --n-runs 200 --kf-dist normal --kf-mean 0.9 --kf-cov 0.1

Exit codes (as for every railtwin command): 0 success; 1 a failure of the run (a failed check
of validate-paper; a failed sweep run with --fail-on-error); 2 bad input or usage (a bad option
or value, a missing or invalid FMU, an output directory that cannot be written), before any
run.
"""


class _Fmt(argparse.RawDescriptionHelpFormatter):
    """Keeps the description's line breaks; shows defaults that say something."""

    def _get_help_string(self, action):
        h = action.help or ""
        hidden = action.default is None or action.default is False or action.default == argparse.SUPPRESS
        if not hidden and "%(default)" not in h:
            h += " (default: %(default)s)"
        return h


def _default_distance() -> float:
    """--distance's default: 100 m, or $RAILTWIN_SWEEP_DISTANCE_M (checked like --distance)."""
    text = os.environ.get("RAILTWIN_SWEEP_DISTANCE_M")
    if text is None:
        return 100.0
    try:
        return float(text)
    except ValueError:
        return float("nan")  # refused by cmd_sweep's --distance check (exit 2)


def _wrap(text: str) -> str:
    return textwrap.fill(text, width=88, break_on_hyphens=False)


def _common(p: argparse.ArgumentParser, out_default: str, step_default: float) -> None:
    p.add_argument("--fmu", default=None, metavar="PATH",
                   help=f"the packaged railtwin FMU (default {DEFAULT_FMU}; env RAILTWIN_FMU "
                        "overrides the default)")
    p.add_argument("--out-dir", default=out_default, metavar="DIR",
                   help="output directory (created if missing; checked to be writable before "
                        "the first run)")
    p.add_argument("--step", type=float, default=step_default, metavar="SECONDS",
                   help="communication step of fmpy's doStep loop, s; the FMU sub-steps it "
                        "with its internal dt (1e-4 s) and the extremes are taken over the "
                        "communication points")
    p.add_argument("--no-progress", action="store_true",
                   help="no progress bar (none either when stderr is not a terminal): a line "
                        "per finished run (case) on stderr instead")


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="railtwin-batch",
        description=_wrap("Batch runs of the railtwin model from Python: validate the FMU "
                    "(FMI 2.0 co-simulation, through fmpy) against the paper (Wang, Mao & Hu "
                    "2015); run parameter sweeps and Monte Carlo designs on Dask, through the "
                    "Python bindings (module railtwin) when they are installed, else through "
                    "the FMU; map a line's fasteners on Dask (bindings)."),
        epilog=EPILOG_TOP,
        formatter_class=_Fmt,
    )
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    v = sub.add_parser(
        "validate-paper",
        help="run the paper's four cases through the FMU and check the numbers",
        formatter_class=_Fmt,
        description=_wrap("Runs the paper's Section 5 through the FMU with fmpy: gamma = 0, 0.5, 1 "
                    "for the fastener at 65.2 m at 80 km/h and the 62 km/h validation case, "
                    "100 m of travel from x_front = 0. Prints the FMU's numbers beside the "
                    "paper's and the in-process model's: computed by this run through the "
                    "Python bindings when they are installed (column 'bindings'), else the "
                    "numbers of `railtwin paper` recorded in the README, with their 4 "
                    "significant digits (column 'reference*'). Writes Figs. 5-8 "
                    "(fig5_rail_displacement_62kmh.png, fig6_contact_force_w1.png, "
                    "fig7_carbody_acceleration.png, fig8_rail_displacement_fsf.png), "
                    "validate.json and one time-series CSV per case into --out-dir. Exits 1 "
                    "when a force or displacement is more than 1 % from the paper (the "
                    "carbody acceleration ratios are reported, not checked)."),
        epilog="Example:\n  railtwin-batch validate-paper --fmu dist/railtwin.fmu --out-dir out/validate",
    )
    _common(v, "out/validate-paper", 1e-4)

    s = sub.add_parser(
        "sweep",
        help="run a grid or Monte Carlo design on Dask (bindings by default, or the FMU)",
        formatter_class=_Fmt,
        description=_wrap("Runs a design on Dask (an in-process LocalCluster by default, or "
                    "--scheduler tcp://HOST:PORT; --serial: in this process). Each run goes "
                    "through the Python bindings (module railtwin, one railtwin.simulate call "
                    "per run) by default when they are installed and no --fmu is given; "
                    "through the FMU (FMI 2.0 co-simulation in fmpy, one FMU instance per "
                    "worker thread, reset between runs) with --backend fmu, with --fmu PATH, "
                    "or when the bindings are not installed. The first line on stderr says "
                    "which (\"N runs (grid) through ...\"). Values out of their range (gamma "
                    "outside 0..1, a speed <= 0, a position off the fastener grid, ...) and "
                    "an --out-dir that cannot be written are usage errors (exit 2) before "
                    "any run. Writes results.csv (one row per run: its "
                    "inputs; contact_force_max_n (all wheelsets), contact_force_w1_min_n/"
                    "_max_n, rail_u_fsf_max_m (rail displacement at the failed fastener, or "
                    "at --sensor-x for Monte Carlo), rail_u_under_wheel_max_m, "
                    "carbody_acc_max_m_s2 (largest magnitude), t_end_s, n_samples; status "
                    "ok/failed/stopped, message (the model's or the FMU's text), wall_s, "
                    "worker) and plots: heatmap_x<pos>.png over gamma and speed for a grid "
                    "(the values against gamma, or speed, when the grid has one speed, or "
                    "one gamma), histograms.png and kf_factors.csv for Monte Carlo, and "
                    "sweep-manifest.json, the list of these files: a later sweep into the "
                    "same --out-dir removes the files of that list it does not write again "
                    "(no other file). A failed run is a row with its message; the other "
                    "runs go on. Without a progress bar (--no-progress, or stderr not a "
                    "terminal) a line per finished run goes to stderr."),
        epilog="Value lists: a comma list (0,0.5,1) or start:stop:count (0:1:11).\n"
               "Examples:\n"
               "  railtwin-batch sweep --gamma 0:1:11 --speed 40:120:9\n"
               "  railtwin-batch sweep --gamma 0,1 --speed 80 --failure-x 65.2,70.2 --serial\n"
               "  railtwin-batch sweep --design montecarlo --n-runs 100 --seed 7 --kf-cov 0.2\n"
               "  railtwin-batch sweep --scheduler tcp://10.0.0.5:8786 --gamma 0:1:21 --speed 40:160:13",
    )
    _common(s, "out/sweep", 1e-3)
    s.add_argument("--design", choices=["grid", "montecarlo"], default="grid",
                   help="grid: every (gamma, speed, failure position); montecarlo: random "
                        "stiffness of every fastener")
    s.add_argument("--gamma", default="0:1:5", metavar="LIST",
                   help="grid: invalidation factors of the failed fastener (0 healthy .. 1 failed)")
    s.add_argument("--speed", default="80", metavar="LIST", help="speeds, km/h (montecarlo: one value)")
    s.add_argument("--failure-x", default="65.2", metavar="LIST",
                   help="grid: failed fastener positions, m (on the 0.625 m fastener grid)")
    s.add_argument("--distance", type=float, default=_default_distance(), metavar="M",
                   help="travel of the leading wheelset, m (env RAILTWIN_SWEEP_DISTANCE_M "
                        "overrides the default, e.g. for a quick look)")
    s.add_argument("--x-front-start", type=float, default=0.0, metavar="M",
                   help="start position of the leading wheelset, m")
    s.add_argument("--settle", type=float, default=0.0, metavar="M",
                   help="metres of travel left out of the extremes (start-up transient)")
    s.add_argument("--dt", type=float, default=None, metavar="SECONDS",
                   help="internal time step of the FMU, s (default: the FMU's, 1e-4)")
    s.add_argument("--n-runs", type=int, default=50, help="montecarlo: number of runs")
    s.add_argument("--seed", type=int, default=1, help="montecarlo: random seed")
    s.add_argument("--kf-dist", choices=["normal", "lognormal", "uniform"], default="normal",
                   help="montecarlo: distribution of each fastener's stiffness factor kf_i/kf")
    s.add_argument("--kf-mean", type=float, default=0.9, help="montecarlo: mean factor (normal, lognormal)")
    s.add_argument("--kf-cov", type=float, default=0.1,
                   help="montecarlo: coefficient of variation (normal, lognormal)")
    s.add_argument("--kf-range", default="0.5,1.0", metavar="LOW,HIGH", help="montecarlo: uniform bounds")
    s.add_argument("--sensor-x", type=float, default=65.2, metavar="M",
                   help="montecarlo: fastener position whose rail displacement is rail_u_fsf_max_m")
    s.add_argument("--profile", default=None, metavar="CSV",
                   help="a rail profile CSV (header x_m,z_m; m, downward positive) under every "
                        "run, through the FMU's rail_profile_file (default: the smooth rail)")
    s.add_argument("--profile-spectrum", default=None, metavar="NAME",
                   help="generate one rail profile per --profile-seeds value from a spectrum "
                        "(german-low, german-high, fra-4, fra-5, fra-6) with `railtwin profile`; "
                        "every run of the design runs over each (a column 'profile')")
    s.add_argument("--profile-seeds", default="1", metavar="LIST",
                   help="seeds of --profile-spectrum (a list: one profile per seed)")
    s.add_argument("--railtwin", default=None, metavar="PATH",
                   help="the railtwin command line for --profile-spectrum (default: the "
                        "repository's target/release/railtwin, else railtwin on PATH)")
    s.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                   help="Dask scheduler of a running cluster (default: an in-process LocalCluster)")
    s.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    s.add_argument("--threads-per-worker", type=int, default=1,
                   help="LocalCluster threads per worker (one FMU instance per thread)")
    s.add_argument("--serial", action="store_true", help="no Dask: every run in this process")
    s.add_argument("--fail-on-error", action="store_true", help="exit 1 if any run failed")
    s.add_argument("--backend", choices=["bindings", "fmu"], default=None,
                   help="run each case through the Python bindings (module railtwin: one call "
                        "per run, faster) or through the FMU (FMI 2.0 co-simulation in fmpy); "
                        "default: fmu when --fmu is given or the bindings are not installed, "
                        "else bindings")
    d = _line_defaults()
    li = sub.add_parser(
        "identify-line",
        help="map every fastener of a line from one on-board pass, segments on Dask",
        formatter_class=_Fmt,
        description=_wrap("The fastener map of a whole line from one long on-board record, "
                    "as `railtwin identify-line` makes it, with the segments fitted on Dask "
                    "(an in-process LocalCluster of --workers processes x 1 thread by "
                    "default, or --scheduler tcp://HOST:PORT) through the Python bindings: "
                    "the pilot segments first (the pass's nuisances), then every segment as "
                    "a task, gathered as they complete. Writes the CLI's files into --out "
                    "(fasteners.csv, segments.csv, summary.json, by the same code) and "
                    "map.png (support along the line in km, the detections, a zoom on each). "
                    "A segment that fails is reported with its message and listed in "
                    "segments.csv (its fasteners are missing from the map); the others go "
                    "on, and the exit code is 1. The workers read EXPERIMENT and its "
                    "measurement file themselves: on a cluster they must be at the same "
                    "path on every worker (a shared file system), and the workers need the "
                    "bindings (pip install ./crates/railtwin-py)."),
        epilog="Example (a 200 m line, two failures):\n"
               "  railtwin synth --line-m 200 --failed 80.2:1 --failed 150.2:0.6 \\\n"
               "    --data-elements-per-spacing 4 --scatter-cov 0.1 --spectrum german-low --out line200\n"
               "  railtwin-batch identify-line line200/experiment.toml --out line200/dask\n"
               "  railtwin-batch identify-line line200/experiment.toml --scheduler tcp://10.0.0.5:8786",
    )
    li.add_argument("experiment", metavar="EXPERIMENT", nargs="+",
                    help="experiment file (TOML) of one on-board pass, as for `railtwin "
                         "identify-line`; read by every worker (same path on each). Several: "
                         "passes over the same line, each mapped into DIR/pass_K with its own "
                         "nuisances and fused into DIR (as `railtwin identify-line` with "
                         "--experiment repeated)")
    li.add_argument("--out", default="line", metavar="DIR",
                    help="output directory (created if missing; checked to be writable before "
                         "the first segment)")
    li.add_argument("--segment-m", type=float, default=d["segment_m"], metavar="M",
                    help="length of a segment's core (the fasteners it reports), m")
    li.add_argument("--overlap-m", type=float, default=d["overlap_m"], metavar="M",
                    help="fasteners fitted beyond each end of a core, m")
    li.add_argument("--lead-in-m", type=float, default=d["lead_in_m"], metavar="M",
                    help="vehicle travel before a segment's first fastener whose data are "
                         "not fitted, m")
    li.add_argument("--pilot-segments", type=int, default=d["pilot_segments"], metavar="N",
                    help="segments on which the pass's nuisances are estimated; 0 keeps the "
                         "stated values")
    li.add_argument("--pilots", dest="pilot_placement", choices=["spread"], default=d["pilot_placement"],
                    help="where the pilot segments lie: spread along the line (the Dask map's "
                         "one placement; `railtwin identify-line --follow --pilots first` maps "
                         "a growing record from its first segments)")
    li.add_argument("--false-alarm-rate-per-km", type=float, default=None, metavar="R",
                    help="test at R false alarms per km of line (0 < R < 1: the threshold of "
                         "one km's fasteners, whatever the line's length); default: the "
                         "file's false_alarm_rate is the probability of any on the map")
    li.add_argument("--fresh", action="store_true",
                    help="fit every segment again: without it, the segments of an earlier run "
                         "of the same inputs in DIR/segments (written as each segment ends) "
                         "are reused, so a stopped run resumes where it was")
    li.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                    help="Dask scheduler of a running cluster (default: an in-process LocalCluster)")
    li.add_argument("--workers", type=int, default=2,
                    help="LocalCluster worker processes (1 thread each; the model's own "
                         "threads run inside)")
    li.add_argument("--model-threads", type=int, default=None, metavar="N",
                    help="threads of the model in each LocalCluster worker (default 1: a "
                         "worker fits one segment at a time, its Jacobian in one chunk, and "
                         "more threads would only wait). The map does not depend on it (nor "
                         "on the CLI's --jobs). A running cluster (--scheduler) keeps its "
                         "workers' setting (RAYON_NUM_THREADS)")
    li.add_argument("--no-plots", action="store_true", help="skip map.png")
    li.add_argument("--no-progress", action="store_true",
                    help="no progress bars (none either when stderr is not a terminal: a line "
                         "per finished segment)")
    return ap


def _line_defaults() -> dict:
    """identify-line's defaults: the bindings' (Rust's ``LineSettings::default()``, the
    CLI's); None when the bindings are missing (the command then says so)."""
    try:
        import railtwin

        return railtwin.line_defaults()
    except ImportError:
        return dict.fromkeys(("segment_m", "overlap_m", "lead_in_m", "pilot_segments", "pilot_placement"))


def _check_fmu(path: str) -> Path:
    from .track import BadInput

    p = Path(path)
    if not p.is_file():
        raise BadInput(f"--fmu {path}: no such file (build it with scripts/build-fmu.sh)")
    if not zipfile.is_zipfile(p):
        raise BadInput(f"--fmu {path}: not an FMU (not a zip archive)")
    with zipfile.ZipFile(p) as z:
        if "modelDescription.xml" not in z.namelist():
            raise BadInput(f"--fmu {path}: not an FMU (no modelDescription.xml at the zip root)")
    from fmpy import read_model_description

    try:
        read_model_description(str(p))
    except Exception as e:  # fmpy raises plain exceptions for invalid XML
        raise BadInput(f"--fmu {path}: invalid modelDescription.xml: {e}") from None
    return p


def _check_step(step: float) -> None:
    from .track import BadInput

    if not (step > 0 and step <= 1.0):
        raise BadInput(f"--step {step}: allowed is 0 < step <= 1 s")


def cmd_validate(args) -> int:
    from tqdm import tqdm

    from . import bindings_runner, paper, plots
    from .checks import writable_dir
    from .fmu_runner import FmuRunner

    fmu = _check_fmu(args.fmu or DEFAULT_FMU)
    _check_step(args.step)
    out = writable_dir("--out-dir", args.out_dir)  # before the first case
    bar = not args.no_progress and sys.stderr.isatty()
    n = len(paper.CASES)
    runner = FmuRunner(fmu)
    results = {}
    t0 = time.perf_counter()
    for i, case in enumerate(tqdm(paper.CASES, desc="paper cases", unit="case", disable=not bar)):
        t = time.perf_counter()
        results[case.name] = runner.run(case.spec(i, args.step), record=True)
        if not bar:
            print(f"case {case.name} through the FMU: {results[case.name].row['status']} "
                  f"[{i + 1}/{n}], {time.perf_counter() - t:.1f} s", file=sys.stderr, flush=True)
    wall = time.perf_counter() - t0
    runner.close()
    in_process = None
    if bindings_runner.available():  # the in-process model's numbers, computed
        in_process = {}
        for i, case in enumerate(tqdm(paper.CASES, desc="paper cases (bindings)", unit="case",
                                      disable=not bar)):
            t = time.perf_counter()
            in_process[case.name] = bindings_runner.run(case.spec(i, args.step))
            if not bar:
                print(f"case {case.name} through the bindings: "
                      f"{in_process[case.name].row['status']} [{i + 1}/{n}], "
                      f"{time.perf_counter() - t:.1f} s", file=sys.stderr, flush=True)
    checks = paper.evaluate(results, in_process)
    print(paper.table_text(results, checks))
    print(f"({len(paper.CASES)} cases through {fmu} in {wall:.1f} s, communication step {args.step} s)")

    import pandas as pd

    from .atomic import atomic_path, write_csv

    for name, r in results.items():
        if r.series is not None:
            print(f"wrote {write_csv(pd.DataFrame(r.series), out / f'{name}.csv')}")
    if all(r.series is not None and len(r.series["time_s"]) > 1 for r in results.values()):
        for p in plots.paper_figures(results, out):
            print(f"wrote {p}")
    doc = {
        "fmu": str(fmu),
        "step_s": args.step,
        "cases": [r.row for r in results.values()],
        "checks": [
            {"quantity": c.check.quantity, "value": c.value, "unit": c.check.unit,
             "paper": c.check.paper * c.check.scale, "rel_err": c.rel_err,
             "rel_tol": c.check.rel_tol, "passed": c.passed,
             # computed by this run through the bindings (None: not installed)
             "in_process": c.in_process,
             "in_process_source": "the Python bindings (railtwin.simulate), this run"
             if c.in_process is not None else None,
             # the recorded number, with its digits
             "reference": c.check.reference, "reference_source": paper.REFERENCE_SOURCE}
            for c in checks
        ],
    }
    with atomic_path(out / "validate.json") as tmp:
        Path(tmp).write_text(json.dumps(doc, indent=2, default=float))
    print(f"wrote {out / 'validate.json'}")
    failed = [c for c in checks if not c.passed]
    if failed:
        print(f"FAIL: {len(failed)} of {len(checks)} checks outside tolerance", file=sys.stderr)
        return 1
    print(f"PASS: all {len(checks)} checks within tolerance")
    return 0


def _railtwin_cli(given: Optional[str]) -> str:
    if given:
        return given
    repo_cli = Path(__file__).resolve().parents[2] / "target" / "release" / "railtwin"
    if repo_cli.is_file():
        return str(repo_cli)
    return shutil.which("railtwin") or "railtwin"


def _apply_profiles(args, specs, out: Path):
    """The design over the rail profiles of --profile or --profile-spectrum/--profile-seeds."""
    from .sweep import parse_values, spectrum_profiles, with_profiles
    from .track import BadInput

    if args.profile and args.profile_spectrum:
        raise BadInput("--profile and --profile-spectrum: give one of them")
    if args.profile:
        p = Path(args.profile)
        if not p.is_file():
            raise BadInput(f"--profile {args.profile}: no such file")
        return with_profiles(specs, [(p.name, str(p.resolve()))])
    if args.profile_spectrum:
        seeds = parse_values(args.profile_seeds, "--profile-seeds")
        if any(s != int(s) or s < 0 for s in seeds):
            raise BadInput(f"--profile-seeds {args.profile_seeds!r}: seeds are integers >= 0")
        profiles = spectrum_profiles(_railtwin_cli(args.railtwin), args.profile_spectrum,
                                     [int(s) for s in seeds], out)
        return with_profiles(specs, profiles)
    return specs


def _check_design(args, grid) -> None:
    """The design's values against their ranges (the FMU's and the model's, the fastener
    grid of the track), before any run: BadInput naming the option, the value and what is
    allowed."""
    from .checks import in_range, integer_at_least
    from .sweep import parse_values
    from .track import BadInput

    x_lo, x_hi = grid.x_start_m, grid.x_end_m

    def on_grid(option: str, xs) -> None:
        for x in xs:
            try:
                grid.index_of(x)
            except BadInput as e:
                raise BadInput(f"{option} {x:g}: {e}") from None

    speeds = parse_values(args.speed, "--speed")
    in_range("--speed", speeds, 0.0, low_open=True, what="speed", unit="km/h")
    in_range("--x-front-start", [args.x_front_start], x_lo, x_hi, what="x_front_start",
             unit="m (on the rail)")
    in_range("--settle", [args.settle], 0.0, args.distance, high_open=True, what="settle",
             unit=f"m (less than --distance {args.distance:g} m)")
    if args.dt is not None:
        in_range("--dt", [args.dt], 0.0, 0.01, low_open=True, what="dt", unit="s")
    if args.design == "grid":
        in_range("--gamma", parse_values(args.gamma, "--gamma"), 0.0, 1.0, what="gamma",
                 unit="(0 healthy .. 1 failed)")
        on_grid("--failure-x", parse_values(args.failure_x, "--failure-x"))
        return
    if len(speeds) != 1:
        raise BadInput(f"--speed {args.speed!r}: montecarlo takes one speed")
    integer_at_least("--n-runs", args.n_runs, 1)
    integer_at_least("--seed", args.seed, 0)
    on_grid("--sensor-x", [args.sensor_x])
    # the FMU's fastener_stiffness_factor[i] is in [0, 100]
    if args.kf_dist == "uniform":
        low_high = parse_values(args.kf_range, "--kf-range")
        if len(low_high) != 2 or not 0.0 <= low_high[0] < low_high[1] <= 100.0:
            raise BadInput(f"--kf-range {args.kf_range}: allowed LOW,HIGH with "
                           "0 <= LOW < HIGH <= 100 (factors of kf)")
    else:
        in_range("--kf-mean", [args.kf_mean], 0.0, 100.0, low_open=True, what="kf_mean")
        in_range("--kf-cov", [args.kf_cov], 0.0, what="kf_cov")


def choose_backend(args) -> str:
    """sweep's backend: --backend if given; else the FMU with --fmu or without the bindings,
    else the bindings (what the help says)."""
    from . import bindings_runner

    if args.backend:
        return args.backend
    return "fmu" if args.fmu is not None or not bindings_runner.available() else "bindings"


def cmd_sweep(args) -> int:
    from . import plots
    from .atomic import write_csv
    from .checks import writable_dir
    from .manifest import Manifest
    from fmpy import read_model_description

    from .sweep import (
        BatchTiming,
        StiffnessDistribution,
        grid_design,
        monte_carlo_design,
        parse_values,
        run_dask,
        run_serial,
    )
    from .track import BadInput, TrackGrid

    _check_step(args.step)
    if not args.distance > 0:
        raise BadInput(f"--distance {args.distance:g}: allowed is distance > 0 m"
                       + (f" (RAILTWIN_SWEEP_DISTANCE_M = {os.environ['RAILTWIN_SWEEP_DISTANCE_M']!r})"
                          if "RAILTWIN_SWEEP_DISTANCE_M" in os.environ else ""))
    if args.workers < 1:
        raise BadInput(f"--workers {args.workers}: allowed an integer >= 1")
    if args.threads_per_worker < 1:
        raise BadInput(f"--threads-per-worker {args.threads_per_worker}: allowed an integer >= 1")
    from . import bindings_runner

    backend = choose_backend(args)
    if backend == "bindings":
        bindings_runner.require()
        fmu, via = None, "the Python bindings"
        grid = bindings_runner.default_grid()  # the default scenario's track, the FMU's
    else:
        fmu = _check_fmu(args.fmu or DEFAULT_FMU)
        via = str(fmu)
        md = read_model_description(str(fmu))
        start = {v.name: float(v.start) for v in md.modelVariables
                 if v.start is not None and v.type != "String"}
        grid = TrackGrid.from_start_values(start)  # the FMU's default track
    _check_design(args, grid)
    if args.profile and args.profile_spectrum:
        raise BadInput("--profile and --profile-spectrum: give one of them")
    if args.profile and not Path(args.profile).is_file():
        raise BadInput(f"--profile {args.profile}: no such file")
    common = dict(distance_m=args.distance, x_front_start_m=args.x_front_start,
                  step_s=args.step, dt_s=args.dt, settle_m=args.settle)
    factors = None
    if args.design == "grid":
        specs = grid_design(parse_values(args.gamma, "--gamma"), parse_values(args.speed, "--speed"),
                            parse_values(args.failure_x, "--failure-x"), grid, **common)
    else:
        speeds = parse_values(args.speed, "--speed")
        low_high = (parse_values(args.kf_range, "--kf-range") if args.kf_dist == "uniform"
                    else [0.5, 1.0])
        dist = StiffnessDistribution(args.kf_dist, args.kf_mean, args.kf_cov, *low_high)
        specs, factors = monte_carlo_design(args.n_runs, args.seed, dist, grid, speed_kmh=speeds[0],
                                            sensor_x_m=args.sensor_x, **common)
        clipped = sum(s.inputs["n_clipped_negative"] for s in specs)
        if clipped:
            print(f"note: {clipped} of {len(specs) * len(grid.positions_m())} draws were negative "
                  "and run as fasteners of zero stiffness (kf_i = 0)", file=sys.stderr)
    # the outputs can be written: checked before the first run (and before profiles are made)
    out = writable_dir("--out-dir", args.out_dir)
    specs = _apply_profiles(args, specs, out)
    print(f"{len(specs)} runs ({args.design}) through {via}", file=sys.stderr)
    t0 = time.perf_counter()
    bar = not args.no_progress and sys.stderr.isatty()
    log = None if bar else _run_line_writer(len(specs))
    if args.serial:
        df = run_serial(specs, fmu and str(fmu), progress=bar, backend=backend, log=log)
    else:
        timing = BatchTiming()
        try:
            df = run_dask(specs, fmu and str(fmu), scheduler=args.scheduler, n_workers=args.workers,
                          threads_per_worker=args.threads_per_worker, progress=bar,
                          timing=timing, backend=backend, log=log)
        except (OSError, TimeoutError) as e:
            if not args.scheduler:
                raise
            raise BadInput(f"--scheduler {args.scheduler}: cannot reach the Dask scheduler: {e}") from None
    wall = time.perf_counter() - t0
    with Manifest(out, "sweep") as written:
        path = write_csv(df, out / "results.csv")
        written.add(path)
        print(f"wrote {path}")
        if factors is not None:
            path = write_csv(factors, out / "kf_factors.csv")
            written.add(path)
            print(f"wrote {path}")
        if args.profile_spectrum:  # the generated profiles (out/profiles/*.csv)
            for profile in sorted({s.rail_profile_file for s in specs}):
                written.add(Path(profile))
        ok = df[df["status"] == "ok"]
        if args.design == "grid" and len(ok):
            for x, part in df.groupby("failure_x_m"):
                p = plots.heatmap(part, out / f"heatmap_x{x:g}.png",
                                  title=f"failed fastener at {x:g} m, {args.distance:g} m of travel")
                written.add(p)
                print(f"wrote {p}")
        elif len(ok):
            p = plots.histograms(df, out / "histograms.png", title=f"{len(ok)} Monte Carlo runs")
            written.add(p)
            print(f"wrote {p}")
    print(f"wrote {written.path}")
    for p in written.removed:
        print(f"removed {p} (written by an earlier sweep into {out}, not by this one)")
    n_bad = int((df["status"] != "ok").sum())
    print(f"{len(df) - n_bad} ok, {n_bad} not ok, {wall:.1f} s")
    for _, r in df[df["status"] != "ok"].iterrows():
        print(f"  run {r['run_id']}: {r['status']}: {r['message']}")
    return 1 if (n_bad and args.fail_on_error) else 0


def _run_line_writer(total: int):
    """A line on stderr per finished run (when no progress bar is shown: --no-progress, or
    stderr is not a terminal), so that a long sweep is not silent."""
    done = [0]

    def log(row: dict) -> None:
        done[0] += 1
        keys = [k for k in ("gamma", "speed_kmh", "failure_x_m", "profile") if k in row]
        what = ", ".join(f"{k} {row[k]:g}" if isinstance(row[k], float) else f"{k} {row[k]}"
                         for k in keys)
        msg = "" if row.get("status") == "ok" else f": {row.get('message', '')}"
        wall = row.get("wall_s", float("nan"))
        print(f"run {row['run_id']} {row.get('status')} [{done[0]}/{total}] ({what}), "
              f"{wall:.1f} s{msg}", file=sys.stderr, flush=True)

    return log


def cmd_identify_line(args) -> int:
    from . import bindings_runner
    from .checks import writable_dir
    from .line import check_experiment, run_line
    from .track import BadInput

    if not bindings_runner.available():
        raise BadInput("identify-line needs the Python bindings (pip install ./crates/railtwin-py)")
    import railtwin

    for e in args.experiment:
        check_experiment(e)
    if args.workers < 1:
        raise BadInput(f"--workers {args.workers}: allowed an integer >= 1")
    if args.model_threads is not None and args.model_threads < 1:
        raise BadInput(f"--model-threads {args.model_threads}: allowed an integer >= 1")
    if args.model_threads is not None and args.scheduler:
        raise BadInput("--model-threads: only for the in-process LocalCluster; the workers of "
                       "--scheduler keep their own (RAYON_NUM_THREADS where they start)")
    if args.pilot_segments < 0:
        raise BadInput(f"--pilot-segments {args.pilot_segments}: allowed an integer >= 0")
    r = args.false_alarm_rate_per_km
    if r is not None and not 0.0 < r < 1.0:
        raise BadInput(f"--false-alarm-rate-per-km {r}: allowed 0 < R < 1 (false alarms per km)")
    settings = {"segment_m": args.segment_m, "overlap_m": args.overlap_m,
                "lead_in_m": args.lead_in_m, "pilot_segments": args.pilot_segments}
    if r is not None:
        settings["false_alarm_rate_per_km"] = r
    # bad input: exit 2 before Dask
    plans = [railtwin.line_plan(e, **settings) for e in args.experiment]
    out = writable_dir("--out", args.out)  # before the cluster starts and any segment runs
    several = len(plans) > 1
    runs = []
    try:
        with contextlib.ExitStack() as stack:
            client = None
            if several:  # one cluster for every pass
                from .sweep import dask_client

                env = {"RAYON_NUM_THREADS": str(args.model_threads or 1)}
                client = dask_client(stack, args.scheduler, args.workers, 1, env)
            for k, (exp, plan) in enumerate(zip(args.experiment, plans)):
                n = len(plan["segments"])
                first = plan["segments"][0]
                pass_out = out / f"pass_{k + 1}" if several else out
                print((f"pass {k + 1} of {len(plans)}: " if several else "")
                      + f"{exp}: {plan['fasteners']} fasteners in {n} segments of "
                      f"{first['core_to_m'] - first['core_from_m']:.1f} m"
                      + (f"; the pass's nuisances from {len(plan['pilots'])} pilot segment(s)"
                         if plan["pilots"] else "")
                      + (f", on {args.scheduler}" if args.scheduler
                         else f", on {args.workers} Dask workers"),
                      file=sys.stderr)
                runs.append(run_line(exp, pass_out, settings, scheduler=args.scheduler,
                                     n_workers=args.workers, model_threads=args.model_threads,
                                     plan=plan, resume=not args.fresh, client=client,
                                     progress=not args.no_progress and sys.stderr.isatty(),
                                     log=lambda s: print(s, file=sys.stderr)))
    except (OSError, TimeoutError) as e:
        if not args.scheduler:
            raise
        raise BadInput(f"--scheduler {args.scheduler}: cannot reach the Dask scheduler: {e}") from None
    run = runs[0]
    r = run.result
    if several:
        r = railtwin.line_fuse([str(e) for e in args.experiment], [x.result for x in runs],
                               sum(x.wall_s for x in runs), out_dir=str(out), **settings)
        print(f"fused {len(runs)} passes (each pass's map in {out}/pass_K, passes.csv lists "
              "them):")
    for w in r["warnings"]:
        print(f"warning: {w}", file=sys.stderr)
    print_line_summary(r)
    if not args.no_plots:
        from . import plots

        print(f"wrote {plots.line_map(r, out / 'map.png')}")
    print(f"results: {out}/fasteners.csv, segments.csv, summary.json "
          f"(Dask: start {sum(x.startup_s for x in runs):.1f} s, "
          f"pilots {sum(x.pilots_s for x in runs):.1f} s, "
          f"segments {sum(x.segments_s for x in runs):.1f} s)")
    failed = sum(1 for s in r["segments"] if s.get("error"))
    if failed:
        print(f"railtwin-batch identify-line: error: {failed} segment(s) failed (see "
              "segments.csv); the others are in the map", file=sys.stderr)
        return 1
    return 0


def print_line_summary(r: dict) -> None:
    """The detections, the pass's nuisances and the totals (as `railtwin identify-line`)."""
    by_x = {f["x_m"]: f for f in r["fasteners"]}
    print(f"{len(r['detections'])} detection(s) on {r['length_m']:.1f} m "
          f"({r['detections_per_100m']:.2f} per 100 m; a healthy line gives a false alarm "
          f"with probability {r['false_alarm_rate']}):")
    for d in r["detections"]:
        f = by_x.get(d["x_m"], {})
        print(f"  x = {d['x_m']:10.3f} m   gamma = {d['gamma']:.3f} +- {d['gamma_std']:.3f}   "
              f"z = {f.get('z', float('nan')):.1f}   P(failed) = {f.get('p_fail', float('nan')):.3f}")
    if r["nuisances"]:
        print(f"the pass's nuisances (pilot segments {r['pilot_segments']}):")
        for n in r["nuisances"]:
            if not n["name"].startswith("offset"):
                print(f"  {n['name']:<44} {n['value']:>14.6f} +- {n['std']:<12.3e} {n['unit']} "
                      f"(stated {n['nominal']})")
    segs = r["segments"]
    mean = sum(s["wall_s"] for s in segs) / max(len(segs), 1)
    print(f"{len(segs)} segments ({mean:.1f} s each on average), {r['forward_runs']} forward "
          f"runs, {r['sensitivity_columns']} sensitivity columns, {r['wall_s']:.1f} s in all")


def _value_options(ap: argparse.ArgumentParser) -> set:
    """The option strings of ``ap`` and its subcommands that take a value."""
    out = set()
    for a in ap._actions:
        if isinstance(a, argparse._SubParsersAction):
            for sub in a.choices.values():
                out |= _value_options(sub)
        elif a.option_strings and a.nargs != 0:
            out.update(a.option_strings)
    return out


_NEGATIVE = re.compile(r"^-(\d|\.\d|inf|nan)", re.IGNORECASE)


def _join_negative_values(ap: argparse.ArgumentParser, argv: List[str]) -> List[str]:
    """``--opt -1e-3`` and ``--gamma -1:1:3`` as ``--opt=-1e-3``: argparse takes a value
    that starts with '-' for an option only when it looks like a plain negative number
    (-1, -0.5), so that ``--dt -1e-4`` would be "expected one argument" instead of the
    range check's message. No option of railtwin-batch starts with '-' and a digit."""
    takes = _value_options(ap)
    out: List[str] = []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--":
            out += argv[i:]
            break
        if a in takes and i + 1 < len(argv) and _NEGATIVE.match(argv[i + 1]):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def main(argv: Optional[List[str]] = None) -> int:
    from .track import BadInput

    ap = build_parser()
    args = ap.parse_args(_join_negative_values(ap, sys.argv[1:] if argv is None else list(argv)))
    try:
        if args.command == "validate-paper":
            return cmd_validate(args)
        if args.command == "identify-line":
            return cmd_identify_line(args)
        return cmd_sweep(args)
    except BadInput as e:
        print(f"railtwin-batch {args.command}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        raise
    except Exception as e:  # a failure of the run: exit 1 with the message, not a traceback
        kind = _railtwin_error(e)
        if kind == "BadInputError":  # the bindings' bad input (the Rust message): exit 2
            print(f"railtwin-batch {args.command}: error: {e}", file=sys.stderr)
            return 2
        name = "" if kind == "RunError" else f"{type(e).__name__}: "
        print(f"railtwin-batch {args.command}: error: {name}{e}", file=sys.stderr)
        return 1


def _railtwin_error(e: BaseException) -> Optional[str]:
    """"BadInputError" or "RunError" for the bindings' exceptions, else None."""
    try:
        import railtwin
    except ImportError:
        return None
    for name in ("BadInputError", "RunError"):
        if isinstance(e, getattr(railtwin, name)):
            return name
    return None


if __name__ == "__main__":
    sys.exit(main())
