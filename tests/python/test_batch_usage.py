"""railtwin-batch's usage checks, made before any run: an output directory that cannot be
written and a design value out of its range are usage errors (exit 2) whose message names the
option, the value and what is allowed; the help says which backend a sweep really uses; a
long command without a progress bar prints a line per finished run. Through the Python
bindings (no FMU needed), except where an FMU's model description is enough."""

import os
import pathlib
import re
import subprocess
import sys
import zipfile

import pytest

import railtwin  # noqa: F401 - the bindings must be installed (scripts/test.sh does it)
from railtwin_batch import cli

REPO = pathlib.Path(__file__).resolve().parents[2]
BATCH = [sys.executable, "-m", "railtwin_batch.cli"]
# short runs through the bindings: 2 m from x_front = 60 m
QUICK = ["--backend", "bindings", "--distance", "2", "--x-front-start", "60", "--serial"]


def _run(argv, cwd, env=None):
    return subprocess.run(BATCH + argv, cwd=cwd, capture_output=True, text=True, timeout=600,
                          env=env)


def _unwritable_dir(tmp_path: pathlib.Path) -> pathlib.Path:
    """A directory in which no file can be created: a read-only directory, or, for root
    (who writes anywhere), /sys (sysfs: nobody creates files there)."""
    if os.geteuid() == 0:
        return pathlib.Path("/sys")
    d = tmp_path / "ro"
    d.mkdir()
    d.chmod(0o555)
    return d


# ----- 1. the output directory is checked before the work starts ------------------------------


def test_sweep_out_dir_that_is_a_file_is_exit_2_before_any_run(tmp_path):
    (tmp_path / "afile").write_text("mine")
    r = _run(["sweep", *QUICK, "--gamma", "0", "--out-dir", "afile"], tmp_path)
    assert r.returncode == 2, r.stderr
    assert "railtwin-batch sweep: error: --out-dir afile: exists and is not a directory" in r.stderr
    assert "runs (grid) through" not in r.stderr, "no run started"
    assert "wrote" not in r.stdout
    assert (tmp_path / "afile").read_text() == "mine"
    # below a file: the file is named
    r = _run(["sweep", *QUICK, "--gamma", "0", "--out-dir", "afile/sub"], tmp_path)
    assert r.returncode == 2, r.stderr
    assert "--out-dir afile/sub: afile exists and is not a directory" in r.stderr
    assert "Traceback" not in r.stderr


def test_sweep_out_dir_that_cannot_be_written_is_exit_2_before_any_run(tmp_path):
    ro = _unwritable_dir(tmp_path)
    for out in (ro, ro / "new"):
        r = _run(["sweep", *QUICK, "--gamma", "0", "--out-dir", str(out)], tmp_path)
        assert r.returncode == 2, (out, r.stderr)
        assert f"--out-dir {out}: cannot " in r.stderr, r.stderr
        assert "runs (grid) through" not in r.stderr, "no run started"
        assert "Traceback" not in r.stderr
    assert not (ro / "new").exists()


def _model_description_only_fmu(tmp_path: pathlib.Path) -> pathlib.Path:
    """An FMU archive with the real modelDescription.xml and no binary: it passes the
    checks of --fmu, and fails only when a case is run (exit 1)."""
    fmu = tmp_path / "md-only.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(REPO / "modelDescription" / "modelDescription.xml", "modelDescription.xml")
    return fmu


def test_validate_paper_checks_its_out_dir_before_the_first_case(tmp_path):
    fmu = _model_description_only_fmu(tmp_path)
    (tmp_path / "afile").write_text("mine")
    r = _run(["validate-paper", "--fmu", str(fmu), "--out-dir", "afile", "--no-progress"], tmp_path)
    assert r.returncode == 2, r.stderr
    assert "railtwin-batch validate-paper: error: --out-dir afile: exists and is not a directory" \
        in r.stderr
    ro = _unwritable_dir(tmp_path)
    r = _run(["validate-paper", "--fmu", str(fmu), "--out-dir", str(ro), "--no-progress"], tmp_path)
    assert r.returncode == 2, r.stderr
    assert f"--out-dir {ro}: cannot write in this directory" in r.stderr, r.stderr
    # a writable one: the check passes and the first case fails to load the binary (exit 1),
    # so the out-dir check came first
    r = _run(["validate-paper", "--fmu", str(fmu), "--out-dir", "ok", "--no-progress"], tmp_path)
    assert r.returncode == 1, r.stderr
    assert "--out-dir" not in r.stderr


# ----- 3. design values out of their range: exit 2 before any run -----------------------------


@pytest.mark.parametrize("args, message", [
    (["--gamma", "1.5"], "--gamma 1.5: allowed is 0 <= gamma <= 1"),
    (["--gamma", "-0.1"], "--gamma -0.1: allowed is 0 <= gamma <= 1"),
    (["--gamma=-0.1"], "--gamma -0.1: allowed is 0 <= gamma <= 1"),
    (["--gamma", "-1:1:3"], "--gamma -1: allowed is 0 <= gamma <= 1"),
    (["--gamma", "0,nan"], "--gamma nan: allowed is 0 <= gamma <= 1"),
    (["--speed", "-80"], "--speed -80: allowed is speed > 0 km/h"),
    (["--speed", "80,0"], "--speed 0: allowed is speed > 0 km/h"),
    (["--failure-x", "65.3"], "--failure-x 65.3: position 65.3 m is not a fastener of the track"),
    (["--failure-x", "500"], "--failure-x 500: position 500 m is not a fastener of the track: "
                             "fasteners sit at -39.8 + k * 0.625 m within [-39.8, 125.2] m "
                             "(nearest: 125.2000 m)"),
    (["--x-front-start", "-100"],
     "--x-front-start -100: allowed is -39.8 <= x_front_start <= 125.2 m (on the rail)"),
    (["--settle", "5"], "--settle 5: allowed is 0 <= settle < 2 m (less than --distance 2 m)"),
    (["--dt", "-1e-4"], "--dt -0.0001: allowed is 0 < dt <= 0.01 s"),
    (["--workers", "0"], "--workers 0: allowed an integer >= 1"),
    (["--design", "montecarlo", "--n-runs", "0"], "--n-runs 0: allowed an integer >= 1"),
    (["--design", "montecarlo", "--seed", "-1"], "--seed -1: allowed an integer >= 0"),
    (["--design", "montecarlo", "--sensor-x", "65.3"], "--sensor-x 65.3: position 65.3 m is not"),
    (["--design", "montecarlo", "--kf-mean", "0"], "--kf-mean 0: allowed is 0 < kf_mean <= 100"),
    (["--design", "montecarlo", "--kf-cov", "-0.1"], "--kf-cov -0.1: allowed is kf_cov >= 0"),
    (["--design", "montecarlo", "--kf-dist", "uniform", "--kf-range", "1,0.5"],
     "--kf-range 1,0.5: allowed LOW,HIGH with 0 <= LOW < HIGH <= 100"),
    (["--design", "montecarlo", "--kf-dist", "uniform", "--kf-range", "-0.5,1"],
     "--kf-range -0.5,1: allowed LOW,HIGH with 0 <= LOW < HIGH <= 100"),
])
def test_a_value_out_of_its_range_is_exit_2_naming_option_value_and_range(tmp_path, capsys, args,
                                                                         message):
    out = tmp_path / "out"
    code = cli.main(["sweep", *QUICK, "--no-progress", "--out-dir", str(out), *args])
    err = capsys.readouterr().err
    assert code == 2, err
    assert f"railtwin-batch sweep: error: {message}" in err, err
    assert "runs (" not in err, "no run started"
    assert not out.exists()


def test_gamma_out_of_range_from_the_shell_is_exit_2_not_failed_rows(tmp_path):
    for gamma in (["--gamma", "1.5"], ["--gamma", "-0.1"], ["--gamma=-0.1"]):
        r = _run(["sweep", *QUICK, "--no-progress", "--out-dir", "o", *gamma], tmp_path)
        assert r.returncode == 2, (gamma, r.stderr)
        assert "allowed is 0 <= gamma <= 1" in r.stderr, r.stderr
        assert not (tmp_path / "o").exists()


# ----- 4. the help says what happens by default -----------------------------------------------


def _sweep_help() -> str:
    ap = cli.build_parser()
    sub = next(a for a in ap._actions if isinstance(a, cli.argparse._SubParsersAction))
    return " ".join(sub.choices["sweep"].format_help().split())


def test_the_sweep_help_names_the_default_backend_and_how_to_choose_the_fmu():
    h = _sweep_help()
    assert "Each run goes through the Python bindings (module railtwin, one railtwin.simulate " \
           "call per run) by default when they are installed and no --fmu is given" in h, h
    assert "through the FMU (FMI 2.0 co-simulation in fmpy" in h and "with --backend fmu" in h, h
    assert "Runs a design through the FMU" not in h
    # and it is what the command does: bindings installed, no --fmu
    args = cli.build_parser().parse_args(["sweep"])
    assert cli.choose_backend(args) == "bindings"
    assert cli.choose_backend(cli.build_parser().parse_args(["sweep", "--fmu", "x.fmu"])) == "fmu"
    assert cli.choose_backend(cli.build_parser().parse_args(["sweep", "--backend", "fmu"])) == "fmu"


def test_the_top_help_does_not_say_everything_goes_through_the_fmu():
    h = " ".join(cli.build_parser().format_help().split())
    assert "Drive the railtwin FMU" not in h
    assert "through the Python bindings (module railtwin) when they are installed, else " \
           "through the FMU" in h, h


# ----- 6. a line per finished run when no bar is shown ----------------------------------------


@pytest.mark.parametrize("mode", [["--serial", "--no-progress"], ["--serial"],
                                  ["--workers", "1", "--no-progress"]],
                         ids=["serial-no-progress", "serial-pipe", "dask-no-progress"])
def test_sweep_prints_a_line_per_finished_run_without_a_terminal(tmp_path, mode):
    argv = ["sweep", *[a for a in QUICK if a != "--serial"], *mode, "--gamma", "0,1", "--out-dir", "o"]
    r = _run(argv, tmp_path)  # stderr is a pipe: not a terminal
    assert r.returncode == 0, r.stderr
    lines = re.findall(r"^run (\d+) ok \[(\d)/2\] \(gamma (\S+), speed_kmh 80, failure_x_m 65.2\), "
                       r"\d+\.\d s$", r.stderr, re.M)
    assert sorted(int(i) for i, _, _ in lines) == [0, 1], r.stderr
    assert sorted(n for _, n, _ in lines) == ["1", "2"], r.stderr
    assert "\r" not in r.stderr, "no progress bar into a pipe"
