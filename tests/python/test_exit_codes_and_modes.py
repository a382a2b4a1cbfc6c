"""railtwin-batch follows the exit-code rule of every railtwin command (0 success, 1 a
failure of the run, 2 bad input or usage, missing files included), its "wrote" lines list
every file it writes, and its files honour the umask. Also: `railtwin identify --fmu` with
more rail sensors than the FMU has slots is bad input with a message that says what to do.
"""

import pathlib
import re
import stat
import subprocess
import sys

import pytest

BATCH = [sys.executable, "-m", "railtwin_batch.cli"]


def _run(argv, cwd, umask=None):
    if umask is not None:
        # Through sh, so that pytest's own umask is left alone.
        argv = ["sh", "-c", f'umask {umask} && exec "$0" "$@"', *argv]
    return subprocess.run(argv, cwd=cwd, capture_output=True, text=True, timeout=600)


def _files(d: pathlib.Path):
    return sorted(p for p in d.rglob("*") if p.is_file())


def _wrote(stdout: str, cwd: pathlib.Path):
    return sorted((cwd / m).resolve() for m in re.findall(r"^wrote (\S+)", stdout, re.M))


@pytest.mark.parametrize("argv, words", [
    (["validate-paper", "--fmu", "missing.fmu"], ["--fmu missing.fmu", "no such file"]),
    (["sweep", "--fmu", "missing.fmu"], ["--fmu missing.fmu", "no such file"]),
    (["sweep", "--no-such-option"], ["--no-such-option"]),
    ([], ["COMMAND"]),
])
def test_bad_usage_and_missing_files_exit_2(tmp_path, argv, words):
    r = _run(BATCH + argv, tmp_path)
    assert r.returncode == 2, r.stderr
    for w in words:
        assert w in r.stderr, r.stderr
    assert _files(tmp_path) == [], "nothing written"


def test_bad_values_exit_2(fmu_path, tmp_path):
    for argv, word in [(["sweep", "--step", "0"], "--step"), (["sweep", "--distance", "-1"], "--distance"),
                       (["validate-paper", "--step", "5"], "--step")]:
        r = _run(BATCH + argv + ["--fmu", fmu_path], tmp_path)
        assert r.returncode == 2, (argv, r.stderr)
        assert word in r.stderr, r.stderr


def test_not_an_fmu_exits_2(tmp_path):
    (tmp_path / "x.fmu").write_text("not a zip")
    r = _run(BATCH + ["sweep", "--fmu", "x.fmu"], tmp_path)
    assert r.returncode == 2 and "not an FMU" in r.stderr, r.stderr


def test_an_fmu_with_an_invalid_model_description_exits_2(tmp_path):
    import zipfile

    with zipfile.ZipFile(tmp_path / "x.fmu", "w") as z:
        z.writestr("modelDescription.xml", "<fmiModelDescription")
    for cmd in ["validate-paper", "sweep"]:
        r = _run(BATCH + [cmd, "--fmu", "x.fmu"], tmp_path)
        assert r.returncode == 2, r.stderr
        assert "invalid modelDescription.xml" in r.stderr, r.stderr


def test_a_run_that_does_not_end_ok_with_fail_on_error_exits_1(fmu_path, tmp_path):
    # the leading wheelset leaves the rail (125.2 m) after 5.2 m: the FMU stops the run
    r = _run(BATCH + ["sweep", "--fmu", fmu_path, "--gamma", "0", "--speed", "80", "--distance", "10",
                      "--x-front-start", "120", "--serial", "--no-progress", "--fail-on-error",
                      "--out-dir", "o"], tmp_path)
    assert r.returncode == 1, r.stderr
    assert "0 ok, 1 not ok" in r.stdout and "left the rail" in r.stdout, r.stdout


def test_an_output_that_cannot_be_written_exits_2_before_any_run(fmu_path, tmp_path):
    (tmp_path / "file").write_text("not a directory")
    r = _run(BATCH + ["sweep", "--fmu", fmu_path, "--gamma", "0", "--speed", "80", "--distance", "2",
                      "--serial", "--no-progress", "--out-dir", "file/s"], tmp_path)
    assert r.returncode == 2, r.stderr
    assert "railtwin-batch sweep: error: --out-dir file/s: file exists and is not a directory" \
        in r.stderr, r.stderr
    assert "runs (grid) through" not in r.stderr, "no run started"
    assert "Traceback" not in r.stderr, r.stderr


def test_validate_paper_exits_0_lists_every_file_and_honours_umask_022(fmu_path, tmp_path):
    r = _run(BATCH + ["validate-paper", "--fmu", fmu_path, "--out-dir", "v", "--no-progress"], tmp_path,
             umask="022")
    assert r.returncode == 0, r.stderr
    files = _files(tmp_path / "v")
    assert len(files) == 9, files  # 4 CSVs, 4 figures, validate.json
    # no bar (--no-progress, and stderr is a pipe): a line per finished case, FMU and bindings
    for via in ("the FMU", "the bindings"):
        done = re.findall(rf"^case (\S+) through {via}: ok \[(\d)/4\], \d+\.\d s$", r.stderr, re.M)
        assert [n for _, n in done] == ["1", "2", "3", "4"], r.stderr
        assert done[0][0] == "gamma0_80kmh" and done[3][0] == "validation_62kmh", r.stderr
    assert _wrote(r.stdout, tmp_path) == [p.resolve() for p in files], r.stdout
    for p in files:
        mode = stat.S_IMODE(p.stat().st_mode)
        assert mode == 0o644, f"{p}: {mode:o} (umask 022: readable by group and others)"


def test_sweep_lists_every_file_and_honours_umask_027(fmu_path, tmp_path):
    r = _run(BATCH + ["sweep", "--fmu", fmu_path, "--gamma", "0,1", "--speed", "80", "--distance", "2",
                      "--serial", "--no-progress", "--out-dir", "s"], tmp_path, umask="027")
    assert r.returncode == 0, r.stderr
    files = _files(tmp_path / "s")
    assert {p.name for p in files} == {"results.csv", "heatmap_x65.2.png", "sweep-manifest.json"}, files
    assert _wrote(r.stdout, tmp_path) == [p.resolve() for p in files], r.stdout
    for p in files:
        assert stat.S_IMODE(p.stat().st_mode) == 0o640, p


def test_identify_through_the_fmu_with_too_many_sensors_exits_2(railtwin_cli, fmu_path, tmp_path):
    r = _run([railtwin_cli, "synth", "--failed", "46.45:1", "--wayside-every", "5", "--out", "synth"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert "17 sensors" in r.stdout, r.stdout
    r = _run([railtwin_cli, "identify", "--experiment", "synth/experiment.toml", "--fmu", fmu_path], tmp_path)
    assert r.returncode == 2, r.stderr
    for w in ["synth/experiment.toml", "17 rail displacement sensors", "16 rail sensor slots",
              "use at most 16", "without --fmu"]:
        assert w in r.stderr, r.stderr
    assert not (tmp_path / "result.json").exists()
