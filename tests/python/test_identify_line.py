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


@pytest.fixture(scope="module")
def cli_map(line20, railtwin_cli, tmp_path_factory) -> pathlib.Path:
    """The CLI's map of the 20 m line (one pilot), run once without interruption."""
    out = tmp_path_factory.mktemp("cli_map") / "map"
    c = subprocess.run([railtwin_cli, "identify-line", "--experiment", str(line20), "--out",
                        str(out), *SEG, "--pilot-segments", "1", "--no-plots"],
                       capture_output=True, text=True, timeout=900)
    assert c.returncode == 0, c.stderr
    return out


def _rows(path: pathlib.Path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _batch(*args, cwd=None):
    return subprocess.run([BATCH, "identify-line", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, timeout=900)


def test_dask_equals_the_cli(line20, cli_map, tmp_path):
    """Two Dask workers fit the segments that the CLI fits on its threads, through the same
    Rust function with the same inputs (the pilot, then both segments with its nuisances), so
    the map is the same to the last bit: fasteners.csv (every value written in full,
    shortest round-trip form) is byte-identical, and so are the segments' rows and the
    summary but for the wall times."""
    cli_out, dask_out = cli_map, tmp_path / "dask"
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
    # one pilot, then each segment once (the pilot's again, with the pass's nuisances)
    lines = d.stderr.splitlines()
    assert sum(line.startswith("pilot 1 ") for line in lines) == 1, d.stderr
    assert sum(line.startswith("segment 0 ") for line in lines) == 1, d.stderr
    assert sum(line.startswith("segment 1 ") for line in lines) == 1, d.stderr
    assert dj["forward_runs"] == sum(int(r["forward_runs"]) for r in ds) + sum(
        o["forward_runs"] for o in
        (json.loads(p.read_text())["outcome"] for p in (dask_out / "segments").glob("pilot_*")))


def _without_wall(rows):
    for r in rows:
        r.pop("wall_s")
    return rows


def test_a_killed_cli_run_resumes_where_it_was(line20, railtwin_cli, cli_map, tmp_path):
    """`railtwin identify-line` is killed (SIGKILL: nothing of it runs after) once the pilot
    has ended and while the segments are being fitted. Restarted, it says that it
    resumes, takes the pilot from DIR/segments instead of fitting it, fits both segments
    with the pass's nuisances combined from the stored pilot, and gives the map of the
    uninterrupted run byte for byte (fasteners.csv; segments.csv but for the wall times)."""
    import signal
    import time

    out = tmp_path / "map"
    cmd = [railtwin_cli, "identify-line", "--experiment", str(line20), "--out", str(out),
           *SEG, "--pilot-segments", "1", "--no-plots", "--jobs", "1"]
    run = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    pilot_file = out / "segments" / "pilot_0001.json"
    t0 = time.monotonic()
    while not pilot_file.exists() and run.poll() is None and time.monotonic() - t0 < 600:
        time.sleep(0.05)
    run.send_signal(signal.SIGKILL)
    run.wait()
    assert pilot_file.exists()
    # killed mid-run: the segments and the map were not written
    assert not list((out / "segments").glob("segment_*.json"))
    assert not (out / "fasteners.csv").exists()
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    assert "resuming: 1 segment done by an earlier run of the same inputs" in r.stderr, r.stderr
    lines = r.stderr.splitlines()
    assert sum("pilot 1 (" in x and x.endswith("(reused)") for x in lines) == 1, r.stderr
    for j in (0, 1):
        assert sum(f"segment {j} (" in x and "detection(s)" in x and not x.endswith("(reused)")
                   for x in lines) == 1, r.stderr
    assert (out / "fasteners.csv").read_bytes() == (cli_map / "fasteners.csv").read_bytes()
    assert _without_wall(_rows(out / "segments.csv")) == \
        _without_wall(_rows(cli_map / "segments.csv"))


def test_the_store_keeps_only_segments_of_the_same_inputs(line20, cli_map, tmp_path):
    """railtwin.LineStore (the store of the CLI's DIR/segments): the two segments of the
    same inputs are reusable; a segment is taken only with the nuisances it was fitted with
    (the pilot with the plan's start, not the other segment) and only once; opened with
    other settings, the files describe another map and are removed, and so are all of them
    for a fresh run; a copied experiment (same content, another path) is the same
    inputs."""
    import shutil

    out = tmp_path / "map"
    shutil.copytree(cli_map / "segments", out / "segments")
    kw = {"segment_m": 10.0, "pilot_segments": 1}
    plan = railtwin.line_plan(str(line20), **kw)
    moved = tmp_path / "moved"
    shutil.copytree(line20.parent, moved)
    store = railtwin.LineStore(str(out), str(moved / "experiment.toml"), **kw)
    assert store.found == {"reusable": 3, "failed": 0, "removed": 0}
    assert store.take(0, plan["start"]) is None  # fitted with the pilot's nuisances
    assert store.take(1, plan["start"]) is None  # the pilot's segment: the same
    pilot = store.take(1, plan["start"], pilot=True)
    stored = json.loads((out / "segments" / "pilot_0001.json").read_text())
    assert pilot == stored["outcome"] and stored["pilot"] is True
    assert store.take(1, plan["start"], pilot=True) is None  # taken once
    other = railtwin.LineStore(str(out), str(line20), segment_m=12.0, pilot_segments=1)
    assert other.found == {"reusable": 0, "failed": 0, "removed": 3}
    assert list((out / "segments").iterdir()) == []
    # a fresh run (--fresh) removes the files of the same inputs too
    shutil.copytree(cli_map / "segments", out / "segments", dirs_exist_ok=True)
    fresh = railtwin.LineStore(str(out), str(line20), resume=False, **kw)
    assert fresh.found == {"reusable": 0, "failed": 0, "removed": 3}
    assert fresh.take(1, plan["start"], pilot=True) is None


def test_a_dask_run_resumes_and_survives_a_killed_worker(line20, cli_map, tmp_path):
    """A run stopped after its pilot (the pilot's file in DIR/segments, the segments' not:
    copied from the CLI's run of the same inputs) is resumed on a LocalCluster of two worker
    processes: the pilot is reused, not fitted; a worker fitting a segment is killed
    (SIGKILL) in the middle of its fit, Dask runs the task again on a live worker, and the
    map is the uninterrupted CLI's, byte for byte."""
    import shutil
    import signal
    import threading
    import time

    from distributed import Client, LocalCluster

    out = tmp_path / "dask"
    (out / "segments").mkdir(parents=True)
    stored = sorted((cli_map / "segments").glob("*.json"))
    assert [p.name for p in stored] == \
        ["pilot_0001.json", "segment_0000.json", "segment_0001.json"], stored
    pilot = [p for p in stored if json.loads(p.read_text())["pilot"]]
    assert [p.name for p in pilot] == ["pilot_0001.json"], stored
    shutil.copy(pilot[0], out / "segments")
    kw = {"segment_m": 10.0, "pilot_segments": 1}
    killed = {}

    def kill_the_segment_worker(client):
        t0 = time.monotonic()
        while time.monotonic() - t0 < 600:
            busy = [w for w, keys in client.processing().items()
                    if any("railtwin-line-segment-" in str(k) for k in keys)]
            if busy:
                time.sleep(2.0)  # well inside the fit (about 10 s)
                pid = client.run(os.getpid, workers=busy[:1])[busy[0]]
                os.kill(pid, signal.SIGKILL)
                killed["pid"] = pid
                return
            time.sleep(0.05)

    logs = []
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        killer = threading.Thread(target=kill_the_segment_worker, args=(client,))
        killer.start()
        run = batch_line.run_line(str(line20), out, kw, client=client, log=logs.append)
        killer.join()
    assert "pid" in killed, logs
    # both segments came back from other worker processes than the killed one
    for j in (0, 1):
        assert not run.workers[j].endswith(f":{killed['pid']}"), (run.workers, killed)
    assert not any("FAILED" in x for x in logs), logs
    assert any(x.startswith("resuming: 1 segment(s) done by an earlier run") for x in logs), logs
    assert [x.startswith("pilot 1 (") and x.endswith("(reused)") for x in logs[1:]] == \
        [True, False, False], logs
    assert (out / "fasteners.csv").read_bytes() == (cli_map / "fasteners.csv").read_bytes()


@pytest.fixture(scope="module")
def pass2(line20, railtwin_cli, tmp_path_factory) -> pathlib.Path:
    """A second pass over the 20 m line: the same track (scatter and profile from the same
    --seed), its own recorder (--pass-seed 2)."""
    p2 = tmp_path_factory.mktemp("pass2")
    subprocess.run([railtwin_cli, "synth", "--line-m", "20", "--failed", "50.2:1",
                    "--data-elements-per-spacing", "4", "--scatter-cov", "0.1",
                    "--spectrum", "german-low", "--pass-seed", "2", "--out", str(p2)],
                   check=True, capture_output=True)
    exp = p2 / "experiment.toml"
    exp.write_text(exp.read_text() + NUISANCE)
    return exp


@pytest.fixture(scope="module")
def fused_map(line20, pass2, railtwin_cli, cli_map, tmp_path_factory):
    """`railtwin identify-line` of both passes, pass 1's segments copied from the CLI's map
    (that pass is resumed, not fitted): (the output directory, the run)."""
    import shutil

    out = tmp_path_factory.mktemp("fused") / "map"
    shutil.copytree(cli_map / "segments", out / "pass_1" / "segments")
    r = subprocess.run([railtwin_cli, "identify-line", "--experiment", str(line20),
                        "--experiment", str(pass2), "--out", str(out), *SEG,
                        "--pilot-segments", "1", "--no-plots"],
                       capture_output=True, text=True, timeout=900)
    return out, r


def test_two_passes_are_fused(line20, pass2, cli_map, fused_map):
    """The second pass has the first's track (truth.json) and its own noise. The first
    pass is resumed, not fitted, and its map is the CLI's. The fused map checked against
    the fusion's formula computed here from the passes' segment files (each fastener's
    data-only estimates combined by their precisions, z = g / sqrt(tau^2 + v) with tau the
    passes' mean healthy spread): every z to 1e-9, the failure found, nothing else, and
    each fastener's data-only std below both passes'."""
    import math

    out, r = fused_map
    truth1 = json.loads((line20.parent / "truth.json").read_text())
    truth2 = json.loads((pass2.parent / "truth.json").read_text())
    assert "pass_seed" not in truth1 and truth2.pop("pass_seed") == 2
    assert truth2 == truth1
    assert r.returncode == 0, r.stderr
    assert "fused 2 passes" in r.stdout, r.stdout
    assert "resuming: 3 segments done by an earlier run" in r.stderr, r.stderr
    assert (out / "pass_1" / "fasteners.csv").read_bytes() == (cli_map / "fasteners.csv").read_bytes()
    passes = _rows(out / "passes.csv")
    assert [p["pass"] for p in passes] == ["1", "2"]
    summary = json.loads((out / "summary.json").read_text())
    z_thr = summary["test"]["z_threshold"]
    fused = {float(f["x_m"]): f for f in _rows(out / "fasteners.csv")}
    assert len(fused) == 32
    for j in (0, 1):
        segs = [json.loads((out / f"pass_{k}" / "segments" / f"segment_{j:04d}.json").read_text())
                ["outcome"] for k in (1, 2)]
        tau = sum(s["healthy_scatter"] for s in segs) / 2
        for a, b in zip(segs[0]["fasteners"], segs[1]["fasteners"]):
            assert a["x_m"] == b["x_m"]
            prec = a["gamma_data_std"] ** -2 + b["gamma_data_std"] ** -2
            g = (a["gamma_data"] * a["gamma_data_std"] ** -2
                 + b["gamma_data"] * b["gamma_data_std"] ** -2) / prec
            z = g / math.sqrt(tau ** 2 + 1 / prec)
            f = fused[a["x_m"]]
            assert abs(float(f["z"]) - z) < 1e-9, (a["x_m"], f["z"], z)
            assert (f["detected"] == "true") == (z > z_thr)
            assert prec ** -0.5 < min(a["gamma_data_std"], b["gamma_data_std"])
    assert [x for x, f in fused.items() if f["detected"] == "true"] == [50.2]


def test_dask_fuses_passes_as_the_cli(line20, pass2, fused_map, tmp_path):
    """railtwin-batch identify-line with two experiments, the passes' segments taken from
    the CLI's fused run (resumed on Dask, not fitted): the same fused map, byte for byte,
    and passes.csv with both passes."""
    import shutil

    cli_out, _ = fused_map
    out = tmp_path / "dask"
    for k in (1, 2):
        shutil.copytree(cli_out / f"pass_{k}" / "segments", out / f"pass_{k}" / "segments")
    d = _batch(line20, pass2, "--out", out, *SEG, "--pilot-segments", "1", "--no-plots")
    assert d.returncode == 0, d.stderr
    assert "fused 2 passes" in d.stdout, d.stdout
    assert d.stderr.count("(reused)") == 6, d.stderr
    for name in ("fasteners.csv", "pass_1/fasteners.csv", "pass_2/fasteners.csv"):
        assert (out / name).read_bytes() == (cli_out / name).read_bytes(), name
    assert [p["pass"] for p in _rows(out / "passes.csv")] == ["1", "2"]


def test_passes_of_other_segments_are_not_fused(line20, pass2, fused_map, tmp_path):
    """Two passes whose maps were cut into other segments (here pass 2's first segment
    moved by hand) are refused with a BadInputError naming the pass and the segment; the
    passes as mapped fuse (their stored segments reused, nothing fitted)."""
    import copy
    import shutil

    from distributed import Client, LocalCluster

    cli_out, _ = fused_map
    kw = {"segment_m": 10.0, "pilot_segments": 1}
    results = []
    with LocalCluster(n_workers=1, processes=False, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        for k, exp in ((1, line20), (2, pass2)):
            out = tmp_path / f"pass_{k}"
            shutil.copytree(cli_out / f"pass_{k}" / "segments", out / "segments")
            logs = []
            run = batch_line.run_line(str(exp), out, kw, client=client, log=logs.append)
            assert sum(x.endswith("(reused)") for x in logs) == 3, logs
            results.append(run.result)
    exps = [str(line20), str(pass2)]
    fused = railtwin.line_fuse(exps, results, 0.0, **kw)
    assert [f["x_m"] for f in fused["fasteners"] if f.get("z") is not None
            and f["z"] > fused["test"]["z_threshold"]] == [50.2]
    # the fused map's work is its passes' work, their pilots' fits included
    for key in ("forward_runs", "sensitivity_columns"):
        assert fused[key] == sum(r[key] for r in results), key
        assert fused[key] > sum(s[key] for r in results for s in r["segments"]), key
    moved = copy.deepcopy(results)
    moved[1]["segments"][0]["plan"]["core_from_m"] += 0.625
    with pytest.raises(railtwin.BadInputError) as e:
        railtwin.line_fuse(exps, moved, 0.0, **kw)
    assert "pass 2 segment 0" in str(e.value) and "same line settings" in str(e.value), e.value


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
    r = railtwin.line_stitch(line20, plan["start"], [], [failed], 3.0)
    assert r["segments"][0]["healthy_scatter"] != r["segments"][0]["healthy_scatter"]
    assert r["wall_s"] == 3.0 and r["fasteners"] == []
    assert r["warnings"][0].startswith("segment 1 (")
    assert r["warnings"][0].endswith("failed, its 16 fasteners are missing: lost")
