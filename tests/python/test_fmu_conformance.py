"""The FMU passes the checkers real users run: fmpy's validator and fmutool -check."""

import pathlib
import subprocess
import sys

from fmpy import read_model_description
from fmpy.validation import validate_fmu


def test_fmpy_validate_reports_no_problem(fmu_path):
    problems = validate_fmu(fmu_path)
    assert problems == [], "\n".join(problems)


def test_fmutool_check_passes(fmu_path):
    fmutool = pathlib.Path(sys.executable).parent / "fmutool"
    r = subprocess.run([str(fmutool), "-input", fmu_path, "-check"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out
    assert "ERROR" not in out, out


def test_interface_names_are_the_documented_ones(fmu_path):
    md = read_model_description(fmu_path)
    names = {v.name: v for v in md.modelVariables}
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert sum(n.startswith("fastener_gamma[") for n in names) >= 512
    assert sum(n.startswith("sensor_x_m[") for n in names) >= 16
    assert names["fastener_gamma[169]"].start == "1"
    for j in range(1, 5):
        assert names[f"rail_irregularity_m[{j}]"].causality == "input"
        assert names[f"contact_force_n[{j}]"].causality == "output"
