"""validate-paper: the paper's Section 5 through the packaged FMU with fmpy."""

import json
import subprocess
import sys

import pytest

from railtwin_batch import cli, paper
from railtwin_batch.fmu_runner import RunResult


@pytest.fixture(scope="module")
def validated(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("validate")
    code = cli.main(["validate-paper", "--fmu", fmu_path, "--out-dir", str(out), "--no-progress"])
    return code, out


def test_validate_paper_passes_within_one_percent_of_the_paper(validated):
    code, out = validated
    assert code == 0
    doc = json.loads((out / "validate.json").read_text())
    assert len(doc["checks"]) == 7
    for c in doc["checks"]:
        assert c["passed"], c
        assert abs(c["rel_err"]) <= 0.01, c


def test_fmu_matches_the_in_process_rust_model(validated):
    """Second method: the FMU sampled at every internal step (communication step = dt) gives
    the extremes the bindings compute in-process in the same run (to round-off), and those of
    `railtwin paper` as recorded (4 significant digits, to the last digit)."""
    _, out = validated
    doc = json.loads((out / "validate.json").read_text())
    for c in doc["checks"]:
        assert c["in_process_source"] == "the Python bindings (railtwin.simulate), this run", c
        assert c["value"] == pytest.approx(c["in_process"], rel=1e-9), c
        assert c["value"] == pytest.approx(float(c["reference"]), rel=1e-4,
                                          abs=0.006 if c["unit"] == "kN" else 6e-5), c


def test_figures_5_to_8_and_series_are_written(validated):
    _, out = validated
    for name in ("fig5_rail_displacement_62kmh", "fig6_contact_force_w1",
                 "fig7_carbody_acceleration", "fig8_rail_displacement_fsf"):
        png = out / f"{name}.png"
        assert png.stat().st_size > 10_000
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    import pandas as pd

    df = pd.read_csv(out / "gamma1_80kmh.csv")
    # 100 m at 80 km/h = 4.5 s, sampled every 1e-4 s, plus t = 0.
    assert len(df) == 45001
    assert df["x_front_m"].iloc[-1] == pytest.approx(100.0, abs=1e-9)
    # Static start: wheelset 1 carries the axle load, 68.60 kN (docs/model.md).
    assert df["contact_force_n[1]"].iloc[0] == pytest.approx(68.60e3, rel=2e-3)


def _fake(row):
    base = {"status": "ok", "carbody_acc_max_m_s2": 1.0, "rail_u_fsf_max_m": 1e-3}
    return RunResult(row={**base, **row})


def test_a_number_outside_its_tolerance_fails():
    good = {
        "gamma0_80kmh": _fake({"contact_force_w1_min_n": 67.52e3, "contact_force_w1_max_n": 69.76e3,
                               "rail_u_fsf_max_m": 1.37e-3}),
        "gamma0.5_80kmh": _fake({"contact_force_w1_max_n": 70.15e3, "rail_u_fsf_max_m": 1.63e-3}),
        "gamma1_80kmh": _fake({"contact_force_w1_max_n": 70.71e3, "rail_u_fsf_max_m": 2.01e-3}),
        "validation_62kmh": _fake({}),
    }
    assert all(c.passed for c in paper.evaluate(good))
    bad = dict(good)
    bad["gamma1_80kmh"] = _fake({"contact_force_w1_max_n": 70.71e3, "rail_u_fsf_max_m": 2.01e-3 * 1.011})
    failed = [c.check.quantity for c in paper.evaluate(bad) if not c.passed]
    assert failed == ["u_FSF max, gamma 1"]
    bad["gamma1_80kmh"] = RunResult(row={"status": "failed", "message": "x"})
    assert sum(not c.passed for c in paper.evaluate(bad)) == 2


def _good_results():
    return {
        "gamma0_80kmh": _fake({"contact_force_w1_min_n": 67.52e3, "contact_force_w1_max_n": 69.76e3,
                               "rail_u_fsf_max_m": 1.37e-3}),
        "gamma0.5_80kmh": _fake({"contact_force_w1_max_n": 70.15e3, "rail_u_fsf_max_m": 1.63e-3}),
        "gamma1_80kmh": _fake({"contact_force_w1_max_n": 70.71e3, "rail_u_fsf_max_m": 2.01e-3}),
        "validation_62kmh": _fake({}),
    }


def _row(text: str, quantity: str) -> str:
    return next(line for line in text.splitlines() if line.startswith(quantity))


def test_without_the_bindings_the_in_process_column_is_labelled_as_the_recorded_reference():
    results = _good_results()
    text = paper.table_text(results, paper.evaluate(results))
    assert "67.6800" not in text and "1.37350" not in text, "no digits the reference lacks"
    head = text.splitlines()[0]
    assert "reference*" in head and "in-process" not in head, head
    assert _row(text, "F_w1 min, gamma 0").split()[-2] == "67.68"
    assert _row(text, "u_FSF max, gamma 1").split()[-2] == "2.0128"
    assert "* not computed by this run: `railtwin paper`" in text
    assert "as recorded in the README to 4 significant digits" in text


def test_with_the_bindings_the_in_process_column_is_computed():
    results = _good_results()
    bindings = {k: RunResult(row={**r.row}) for k, r in results.items()}
    bindings["gamma0_80kmh"].row["contact_force_w1_min_n"] = 67.7012e3  # not the reference
    checks = paper.evaluate(results, bindings)
    assert checks[0].in_process == pytest.approx(67.7012)
    text = paper.table_text(results, checks)
    assert "bindings" in text.splitlines()[0]
    assert _row(text, "F_w1 min, gamma 0").split()[-2] == "67.7012"
    assert _row(text, "F_w1 max, gamma 1").split()[-2] == "70.7100"
    assert "computed in-process by this run through the Python bindings" in text
    assert "reference*" not in text


def test_missing_fmu_is_bad_input_exit_2(tmp_path):
    r = subprocess.run([sys.executable, "-m", "railtwin_batch.cli", "validate-paper", "--fmu",
                        str(tmp_path / "nope.fmu"), "--out-dir", str(tmp_path / "out")],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert "--fmu" in r.stderr and "nope.fmu" in r.stderr and "no such file" in r.stderr
    assert not (tmp_path / "out").exists()
