"""railtwin-host drives an FMU it did not build: fmu-manipulation-toolbox's FMU container
(its own C binary, which reads its resources through fmuResourceLocation) wrapping railtwin.fmu.
The final outputs equal those of railtwin.fmu simulated by fmpy."""

import json
import pathlib
import shutil
import subprocess
import sys

import pytest
from fmpy import simulate_fmu

from conftest import REPO


@pytest.fixture(scope="session")
def run_fmu() -> str:
    exe = REPO / "target" / "release" / "examples" / "run_fmu"
    if not exe.is_file():
        subprocess.run(["cargo", "build", "--release", "-p", "railtwin-host", "--example", "run_fmu"],
                       cwd=REPO, check=True)
    return str(exe)


def test_railtwin_host_runs_a_container_fmu_of_another_tool(fmu_path, run_fmu, tmp_path):
    shutil.copy(fmu_path, tmp_path / "railtwin.fmu")
    (tmp_path / "wrapped.json").write_text(json.dumps({
        "name": "wrapped.fmu", "step_size": 0.001, "auto_link": True, "auto_input": True,
        "auto_output": True, "fmu": ["railtwin.fmu"]}))
    fmucontainer = pathlib.Path(sys.executable).parent / "fmucontainer"
    subprocess.run([str(fmucontainer), "-container", "wrapped.json", "-fmu-directory", "."],
                   cwd=tmp_path, check=True, capture_output=True)
    wrapped = tmp_path / "wrapped.fmu"
    assert wrapped.is_file()
    names = ["contact_force_n[1]", "x_front_m", "rail_displacement_under_wheel_m[4]"]
    out = subprocess.run([run_fmu, str(wrapped), "0.001", *names], check=True, capture_output=True,
                         text=True).stdout
    got = {line.split(" = ")[0]: float(line.split(" = ")[1]) for line in out.splitlines() if " = " in line}
    ref = simulate_fmu(fmu_path, output_interval=1e-3, output=names)
    for n in names:
        assert got[n] == pytest.approx(ref[n][-1], rel=1e-12), n
    assert got["x_front_m"] == pytest.approx(100.0, rel=1e-12)
