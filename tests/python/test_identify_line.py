"""railtwin-batch identify-line (a line's segments on Dask through the bindings) against the
CLI's ``railtwin identify-line``, failed segments, bad input; and the bindings' line
functions (railtwin.line_*).

The line is small so that the suite stays quick: 20 m of on-board data (wheelsets 1 and 4,
4-element data rail, healthy scatter CoV 10 %, a german-low profile given to the fit, a
failed fastener at 50.2 m, near the boundary of the two 10 m segments), the pass's gains and
offsets estimated on one pilot segment (the other nuisances, whose columns are finite
differences, are switched off: they would triple the cost).
"""

import csv
import json
import os
import pathlib
import subprocess
import sys

import pytest

import railtwin  # the bindings must be installed (scripts/test.sh does it)
from railtwin_batch import line as batch_line

REPO = pathlib.Path(__file__).resolve().parents[2]
BATCH = str(REPO / ".venv" / "bin" / "railtwin-batch")
SEG = ["--segment-m", "10"]
NUISANCE = """
[nuisance]
speed = false
clock = false
carbody_mass = false
gains = true
offsets = true
fastener_stiffness = false
fastener_damping = false
"""


def _synth(cli: str, out: pathlib.Path) -> pathlib.Path:
    subprocess.run([cli, "synth", "--line-m", "20", "--failed", "50.2:1",
                    "--data-elements-per-spacing", "4", "--scatter-cov", "0.1",
                    "--spectrum", "german-low", "--out", str(out)],
                   check=True, capture_output=True)
    return out / "experiment.toml"


@pytest.fixture(scope="module")
def line20(tmp_path_factory, railtwin_cli) -> pathlib.Path:
    """The 20 m line's experiment file, gains and offsets estimated."""
    exp = _synth(railtwin_cli, tmp_path_factory.mktemp("line20"))
    exp.write_text(exp.read_text() + NUISANCE)
    return exp


def _rows(path: pathlib.Path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _batch(*args, cwd=None):
    return subprocess.run([BATCH, "identify-line", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, timeout=900)


def test_dask_equals_the_cli(line20, railtwin_cli, tmp_path):
    """Two Dask workers fit the segments that the CLI fits on its threads, through the same
    Rust function with the same inputs (the pilot's outcome is its segment's in both), so
    the map is the same to the last bit: fasteners.csv (every value written in full,
    shortest round-trip form) is byte-identical, and so are the segments' rows and the
    summary but for the wall times."""
    cli_out, dask_out = tmp_path / "cli", tmp_path / "dask"
    c = subprocess.run([railtwin_cli, "identify-line", "--experiment", str(line20), "--out",
                        str(cli_out), *SEG, "--pilot-segments", "1", "--no-plots"],
                       capture_output=True, text=True, timeout=900)
    assert c.returncode == 0, c.stderr
    d = _batch(line20, "--out", dask_out, *SEG, "--pilot-segments", "1", "--workers", "2")
    assert d.returncode == 0, d.stderr
    # the failure is found (at its fastener), in both
    fasteners = _rows(dask_out / "fasteners.csv")
    found = [float(r["x_m"]) for r in fasteners if r["detected"] == "true"]
    assert found == [50.2], found
    assert len(fasteners) == 32
    assert (dask_out / "fasteners.csv").read_text() == (cli_out / "fasteners.csv").read_text()
    cs, ds = _rows(cli_out / "segments.csv"), _rows(dask_out / "segments.csv")
    for r in cs + ds:
        r.pop("wall_s")
    assert ds == cs
    cj = json.loads((cli_out / "summary.json").read_text())
    dj = json.loads((dask_out / "summary.json").read_text())
    assert cj.pop("wall_s") > 0 and dj.pop("wall_s") > 0
    assert dj == cj
    # the pass's nuisances came from the pilot: a gain and an offset per sensor
    assert sorted(n["name"].split("[")[0] for n in dj["nuisances"]) == ["gain"] * 6 + ["offset"] * 6
    assert dj["pilot_segments"] == [1]
    # the map: whole line and a zoom on the detection
    assert (dask_out / "map.png").stat().st_size > 10_000
    # the pilot's fit is its segment's: one pilot, one other segment
    lines = d.stderr.splitlines()
    assert sum(line.startswith("pilot 1 ") for line in lines) == 1, d.stderr
    assert sum(line.startswith("segment 0 ") for line in lines) == 1, d.stderr
    assert not any(line.startswith("segment 1 ") for line in lines), d.stderr


def test_the_map_does_not_depend_on_the_threads(line20, railtwin_cli, tmp_path):
    """Each segment's Jacobian is computed in one chunk, so the number of model threads
    does not move the results: one model thread per worker (--model-threads 1) gives the
    map of the CLI on all its cores (its default --jobs) to the last bit, the two segments
    on the two workers."""
    cli_out, dask_out = tmp_path / "cli", tmp_path / "dask"
    c = subprocess.run([railtwin_cli, "identify-line", "--experiment", str(line20), "--out",
                        str(cli_out), *SEG, "--pilot-segments", "0", "--no-plots"],
                       capture_output=True, text=True, timeout=900)
    assert c.returncode == 0, c.stderr
    d = _batch(line20, "--out", dask_out, *SEG, "--pilot-segments", "0", "--no-plots",
               "--model-threads", "1")
    assert d.returncode == 0, d.stderr
    assert (dask_out / "fasteners.csv").read_text() == (cli_out / "fasteners.csv").read_text()
    assert [float(r["x_m"]) for r in _rows(dask_out / "fasteners.csv") if r["detected"] == "true"] == [50.2]
    # both workers were used (one line per segment names its worker)
    workers = {line.rsplit("[", 1)[1] for line in d.stderr.splitlines()
               if line.startswith("segment ") and "[" in line}
    assert len(workers) == 2, d.stderr


def test_a_failed_segment_is_reported_and_the_others_go_on(railtwin_cli, tmp_path):
    """The record stops (0.45 s) before the second segment's data begin: that segment fails
    with the message of the fit; the first is fitted and in the map; exit 1, as the CLI.
    On a running cluster (--scheduler): the package is shipped to its workers."""
    from distributed import LocalCluster

    exp = _synth(railtwin_cli, tmp_path / "cut")
    data = exp.parent / "measurements.csv"
    lines = data.read_text().splitlines()
    kept = [lines[0]] + [ln for ln in lines[1:] if float(ln.split(",")[0]) < 0.45]
    assert 100 < len(kept) < len(lines) / 2
    data.write_text("\n".join(kept) + "\n")
    out = tmp_path / "map"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        r = _batch(exp, "--out", out, *SEG, "--pilot-segments", "0", "--no-plots",
                   "--scheduler", cluster.scheduler_address)
    assert r.returncode == 1, r.stderr
    assert f"on {cluster.scheduler_address}" in r.stderr
    assert "segment 1 FAILED" in r.stderr and "no sample lies inside the model run" in r.stderr
    assert "1 segment(s) failed" in r.stderr
    segs = {int(s["segment"]): s for s in _rows(out / "segments.csv")}
    assert segs[0]["error"] == ""
    assert "no sample lies inside the model run" in segs[1]["error"]
    rows = _rows(out / "fasteners.csv")
    assert len(rows) == int(segs[0]["fasteners"]) == 16
    assert {r["segment"] for r in rows} == {"0"}
    summary = json.loads((out / "summary.json").read_text())
    assert summary["failed_segments"] == 1 and summary["fasteners"] == 16
    assert any("segment 1" in w and "16 fasteners are missing" in w for w in summary["warnings"])


def test_a_task_that_raises_on_its_worker_is_a_failed_segment(line20):
    """A task that raises on its worker (here the bindings refuse nuisances with the wrong
    number of gains) is an outcome with the worker's message; the map lists it."""
    from distributed import Client, LocalCluster

    plan = railtwin.line_plan(str(line20), segment_m=10.0)
    bad = dict(plan["start"], gains=[1.0])
    kw = {k: plan["settings"][k] for k in ("segment_m", "overlap_m", "lead_in_m", "pilot_segments")}
    seen = []
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        from tqdm import tqdm

        with tqdm(total=2, disable=True) as bar:
            outcomes = batch_line._gather(client, str(line20), plan["segments"], [0, 1], bad,
                                          False, kw, bar, seen.append, {})
    assert len(outcomes) == 2 and len(seen) == 2
    for o in outcomes:
        assert o["error"].startswith("segment task on Dask: BadInputError: shared: 1 gains"), o
    r = railtwin.line_stitch(str(line20), plan["start"], [], outcomes, 1.0)
    assert r["fasteners"] == [] and len(r["warnings"]) == 2


@pytest.mark.parametrize("args, message", [
    (["missing.toml"], "missing.toml: no such file"),
    (["{exp}", "--segment-m", "2"], "segment_m: 2 is not allowed: segment_m >= 5 m"),
    (["{exp}", "--overlap-m", "-1"], "overlap_m: -1 is not allowed"),
    (["{exp}", "--workers", "0"], "--workers 0: allowed an integer >= 1"),
    (["{exp}", "--pilot-segments", "-1"], "--pilot-segments -1: allowed an integer >= 0"),
    (["{exp}", "--model-threads", "0"], "--model-threads 0: allowed an integer >= 1"),
    (["{exp}", "--model-threads", "1", "--scheduler", "tcp://127.0.0.1:1"],
     "--model-threads: only for the in-process LocalCluster"),
    (["{wayside}"], "a line is identified from on-board signals"),
    (["{exp}", "--segment-m", "ten"], "invalid float value: 'ten'"),
])
def test_bad_input_exits_2_with_a_clear_message_and_writes_nothing(line20, railtwin_cli, tmp_path,
                                                                  args, message):
    wayside = tmp_path / "wayside"
    if "{wayside}" in args:
        subprocess.run([railtwin_cli, "synth", "--failed", "46.45:1", "--wayside-every", "5",
                        "--to", "50.2", "--out", str(wayside)], check=True, capture_output=True)
    args = [a.format(exp=line20, wayside=wayside / "experiment.toml") for a in args]
    out = tmp_path / "out"
    r = _batch(*args, "--out", out, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert message in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    assert not out.exists()


def test_an_out_that_cannot_be_written_exits_2_before_any_segment(line20, tmp_path):
    (tmp_path / "afile").write_text("mine")
    r = _batch(line20, *SEG, "--out", "afile", cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    # the error is all it printed: no plan, no cluster, no segment
    assert r.stderr.splitlines() == [
        "railtwin-batch identify-line: error: --out afile: exists and is not a directory"], r.stderr
    assert (tmp_path / "afile").read_text() == "mine"
    ro = pathlib.Path("/sys") if os.geteuid() == 0 else tmp_path / "ro"
    if ro != pathlib.Path("/sys"):
        ro.mkdir()
        ro.chmod(0o555)
    r = _batch(line20, *SEG, "--out", ro / "line", cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert f"--out {ro / 'line'}: cannot create the directory" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


def test_the_defaults_are_rusts():
    """The command's defaults are the bindings' (Rust's LineSettings::default()), which the
    CLI shows in its --help."""
    from railtwin_batch.cli import build_parser

    d = railtwin.line_defaults()
    args = build_parser().parse_args(["identify-line", "x.toml"])
    assert {k: getattr(args, k) for k in d} == d
    cli = subprocess.run([str(REPO / "target" / "release" / "railtwin"), "identify-line", "--help"],
                         capture_output=True, text=True).stdout
    for opt, key in [("--segment-m", "segment_m"), ("--overlap-m", "overlap_m"),
                     ("--lead-in-m", "lead_in_m"), ("--pilot-segments", "pilot_segments")]:
        assert f"[default: {d[key]:g}]" in cli.split(opt + " <", 1)[1].split("\n      --", 1)[0]


def test_bindings_line_errors_and_failed_outcomes(line20):
    plan = railtwin.line_plan(line20, segment_m=10.0, pilot_segments=1)
    assert [s["index"] for s in plan["segments"]] == [0, 1]
    assert plan["pilots"] == [1] and plan["fasteners"] == 32
    with pytest.raises(railtwin.BadInputError, match=r"index: 2: .* has 2 segments: allowed 0 \.\. 1"):
        railtwin.line_segment(line20, 2, plan["start"], segment_m=10.0)
    with pytest.raises(railtwin.BadInputError, match="shared: missing field `speed_kmh`"):
        railtwin.line_segment(line20, 0, {}, segment_m=10.0)
    # a failed outcome crosses to Python and back with its NaNs (no fit: NaN spread)
    failed = railtwin.line_failed_segment(plan["segments"][1], "lost", 2.5)
    assert failed["error"] == "lost" and failed["wall_s"] == 2.5
    assert failed["healthy_scatter"] != failed["healthy_scatter"]  # NaN
    with pytest.raises(railtwin.RunError, match="the pilot segment 1 .* failed: lost"):
        railtwin.line_combine(line20, plan["start"], [failed])
    r = railtwin.line_stitch(line20, plan["start"], plan["pilots"], [failed], 3.0)
    assert r["segments"][0]["healthy_scatter"] != r["segments"][0]["healthy_scatter"]
    assert r["wall_s"] == 3.0 and r["fasteners"] == []
    assert r["warnings"][0].startswith("segment 1 (")
    assert r["warnings"][0].endswith("failed, its 16 fasteners are missing: lost")
