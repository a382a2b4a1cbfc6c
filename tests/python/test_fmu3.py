"""The FMI 3.0 Co-Simulation FMU (dist/railtwin-fmi3.fmu, `railtwin fmu --fmi-version 3`) in fmpy.

- fmpy's validation reports no problem; the archive holds binaries/x86_64-linux and x86_64-windows.
- The paper case (defaults, 4.5 s, 1 ms steps) equals the FMI 2.0 FMU's to 1e-12 relative in every
  output: both descriptions come from one variable table and one binary runs them, so the only
  thing that could differ is how the values travel (arrays vs scalars).
- 2,000 fasteners and 100 sensors through the arrays: the paper's failed fastener moved to index
  1800 of a 1,249 m rail, seen by sensor 50 of 100. The reference is the FMI 2.0 paper case (the
  same vehicle and failure 65.2 m ahead of the start, on a rail that is longer but equally
  clamped far from the wheels), so the peaks agree to the influence of the far rail ends.
- FMU state: get/set and serialize/deserialize as for FMI 2.0, restored in another process,
  including the array sizes.
"""

import pathlib
import zipfile

import numpy as np
from conftest import run_child
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

REPO = pathlib.Path(__file__).resolve().parents[2]
H = 1e-3


@pytest.fixture(scope="module")
def fmu3_path() -> str:
    p = REPO / "dist" / "railtwin-fmi3.fmu"
    assert p.is_file(), f"{p} does not exist: build it with scripts/build-fmu.sh"
    return str(p)


@pytest.fixture(scope="module")
def unpacked(fmu3_path):
    d = extract(fmu3_path)
    return d, read_model_description(d)


def _slave(d, md, name="fmi3"):
    s = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate()
    return s


def test_fmpy_validates_it_with_no_problem_and_both_platforms_are_packaged(fmu3_path):
    assert validate_fmu(fmu3_path) == []
    z3 = zipfile.ZipFile(fmu3_path)
    assert "binaries/x86_64-linux/railtwin.so" in z3.namelist()
    assert "binaries/x86_64-windows/railtwin.dll" in z3.namelist()
    # The binaries are those of the FMI 2.0 FMU, whose DLL the Wine test runs
    # (test_fmu_windows.py): one binary per platform serves both FMI versions.
    z2 = zipfile.ZipFile(REPO / "dist" / "railtwin.fmu")
    assert z3.read("binaries/x86_64-linux/railtwin.so") == z2.read("binaries/linux64/railtwin.so")
    assert z3.read("binaries/x86_64-windows/railtwin.dll") == z2.read("binaries/win64/railtwin.dll")
    md = read_model_description(fmu3_path)
    assert md.fmiVersion == "3.0"
    # fmpy reads FMI 3.0's canGetAndSetFMUState / canSerializeFMUState into these fields.
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    v = {x.name: x for x in md.modelVariables}
    assert v["n_fasteners"].causality == "structuralParameter"
    assert v["fastener_gamma"].shape == (512,)
    assert v["sensor_rail_displacement_m"].shape == (16,)


def test_paper_case_equals_the_fmi2_fmu_to_1e_12(fmu3_path, fmu_path):
    r3 = simulate_fmu(fmu3_path, output_interval=H)
    r2 = simulate_fmu(fmu_path, output_interval=H)
    assert len(r3) == len(r2) == 4501
    worst = 0.0
    compared = 0
    for name in r3.dtype.names:
        a = r3[name].reshape(len(r3), -1)
        if name == "sensor_rail_displacement_m":
            b = np.stack([r2[f"{name}[{k}]"] for k in range(1, a.shape[1] + 1)], axis=1)
        else:
            b = r2[name].reshape(len(r2), -1)
        scale = np.maximum(np.abs(b).max(axis=0), 1e-300)
        worst = max(worst, float((np.abs(a - b) / scale).max()))
        compared += a.shape[1]
    print(f"FMI 3.0 vs FMI 2.0, paper case: {compared} outputs, largest difference {worst:.3e} relative")
    assert compared == 37  # time + 36 outputs
    assert worst <= 1e-12
    assert 70.38e3 < r3["contact_force_n[1]"].max() < 70.40e3


def _configure(s, md, n_fasteners, n_sensors):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.enterConfigurationMode()
    s.setUInt64([vr["n_fasteners"], vr["n_sensors"]], [n_fasteners, n_sensors])
    s.exitConfigurationMode()
    return vr


def _run(s, vr, n_steps, sensors):
    peak = np.full(sensors, -np.inf)
    for k in range(n_steps):
        _, terminate, _, _ = s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        assert not terminate
        u = np.array(s.getFloat64([vr["sensor_rail_displacement_m"]], nValues=sensors))
        peak = np.maximum(peak, u)
    return peak


def test_2000_fasteners_and_100_sensors_through_the_arrays(unpacked, fmu_path):
    d, md = unpacked
    s = _slave(d, md)
    vr = _configure(s, md, 2000, 100)
    assert s.getUInt64([vr["n_fasteners"], vr["n_sensors"]]) == [2000, 100]
    # 2000 fasteners from -39.8 m: the last at -39.8 + 1999 * 0.625 = 1209.575 m.
    spacing, x0 = 0.625, -39.8
    failed = 1800
    x_failed = x0 + failed * spacing  # 1085.2 m
    gamma = np.zeros(2000)
    gamma[failed] = 1.0
    sensors = x_failed + (np.arange(100) - 50) * 0.3125
    s.enterInitializationMode(startTime=0.0)
    s.setFloat64([vr["track.x_end_m"], vr["run.x_front_start_m"]], [x0 + 1999 * spacing, x_failed - 65.2])
    s.setFloat64([vr["fastener_gamma"]], list(gamma))
    s.setFloat64([vr["fastener_stiffness_factor"]], [1.0] * 2000)
    s.setFloat64([vr["sensor_x_m"]], list(sensors))
    s.exitInitializationMode()
    got = s.getFloat64([vr["fastener_gamma"]], nValues=2000)
    assert got[failed] == 1.0 and sum(got) == 1.0
    assert list(s.getFloat64([vr["sensor_x_m"]], nValues=100)) == list(sensors)
    n = 3400  # 3.4 s: every wheelset passes the failed fastener (65.2 m + 14.8 m at 22.2 m/s = 3.6 s)
    peak3 = _run(s, vr, n, 100)
    s.terminate()
    s.freeInstance()

    # The reference: the FMI 2.0 paper case, the failed fastener 65.2 m ahead of the start under
    # sensor 1 and sensors every 0.3125 m beyond it (the defaults), as C indices 50..65 here. The
    # wheels and the failure sit at the same distances from each other; only the far rail ends
    # differ (clamped 20 m or more from the wheels in both), which moves the peaks by 2e-8 of
    # their size (measured; the ends' influence decays like exp(-beta x), beta = (k_f / (4 l_s E I))^(1/4) = 1.0 1/m).
    r2 = simulate_fmu(fmu_path, stop_time=n * H, output_interval=H,
                      output=[f"sensor_rail_displacement_m[{k}]" for k in range(1, 17)])
    peak2 = np.array([r2[f"sensor_rail_displacement_m[{k}]"].max() for k in range(1, 17)])
    rel = np.abs(peak3[50:66] - peak2) / peak2.max()
    print(f"2000 fasteners / 100 sensors vs the FMI 2.0 paper case: peaks at the failed fastener "
          f"{peak3[50]:.6e} vs {peak2[0]:.6e} m, largest difference {rel.max():.2e} of the peak")
    assert rel.max() < 1e-6
    assert 2.00e-3 < peak3[50] < 2.03e-3  # README: 2.0128 mm at the failed fastener, gamma = 1
    # Sensors far from the failure (25 sensors, 7.8 m before it) see the healthy track only.
    assert peak3[0] < 0.75 * peak3[50]


def test_structural_parameters_only_in_configuration_mode_and_bad_sizes_are_errors(unpacked):
    d, md = unpacked
    messages = []
    s = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="bad")
    s.instantiate(logMessage=lambda env, status, cat, msg: messages.append(msg.decode()))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with pytest.raises(Exception):
        s.setUInt64([vr["n_fasteners"]], [100])
    assert "Configuration Mode" in messages[-1], messages
    s.reset()
    s.enterConfigurationMode()
    with pytest.raises(Exception):
        s.setUInt64([vr["n_sensors"]], [0])
    assert "n_sensors = 0 is outside its allowed range [1, 100000]" in messages[-1], messages
    s.reset()
    _configure(s, md, 10, 3)
    s.enterInitializationMode(startTime=0.0)
    with pytest.raises(Exception):
        s.setFloat64([vr["fastener_gamma"]], [0.0] * 9)
    assert "nValues = 9, but the value references hold 10 values" in messages[-1], messages
    s.reset()  # after an error only reset, terminate, free and getters are legal
    _configure(s, md, 10, 3)
    s.enterInitializationMode(startTime=0.0)
    with pytest.raises(Exception):
        s.setFloat64([vr["fastener_gamma"]], [0.0] * 9 + [1.5])
    # The 10th element (C index 9): names count from 1, in FMI 3.0 messages as in FMI 2.0 names.
    assert "fastener_gamma[10] = 1.5 is outside its allowed range [0, 1]" in messages[-1], messages
    s.terminate()
    s.freeInstance()


CHILD = r'''
import sys, numpy as np
from fmpy import read_model_description
from fmpy.fmi3 import FMU3Slave
out, d, blob, h, t0, n = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6])
md = read_model_description(d)
vr = {v.name: v.valueReference for v in md.modelVariables}
s = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="child")
s.instantiate()
state = s.deserializeFMUState(open(blob, "rb").read())
s.setFMUState(state)
nsens = s.getUInt64([vr["n_sensors"]])[0]
rows = []
for k in range(n):
    s.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
    rows.append(s.getFloat64([vr["contact_force_n[1]"], vr["sensor_rail_displacement_m"]], nValues=1 + nsens))
np.save(out, np.array(rows))
s.terminate(); s.freeInstance()
'''


def test_state_get_set_and_serialized_into_another_process(unpacked, tmp_path):
    d, md = unpacked
    s = _slave(d, md, "parent")
    vr = _configure(s, md, 400, 20)
    s.enterInitializationMode(startTime=0.0)
    gamma = [0.0] * 400
    gamma[168] = 0.6
    s.setFloat64([vr["run.x_front_start_m"]], [60.0])
    s.setFloat64([vr["fastener_gamma"]], gamma)
    s.exitInitializationMode()
    names = [vr["contact_force_n[1]"], vr["sensor_rail_displacement_m"]]

    def steps(k0, k1):
        """Communication steps k0 .. k1 - 1; the outputs after each (force and 20 sensors)."""
        rows = []
        for k in range(k0, k1):
            s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            rows.append(s.getFloat64(names, nValues=21))
        return np.array(rows)

    steps(0, 300)
    state = s.getFMUState()
    blob = tmp_path / "state.json"
    blob.write_bytes(bytes(s.serializeFMUState(state)))
    expected = steps(300, 500)
    # get/set in the same process: back to t = 0.3 s, the same 200 steps again.
    s.setFMUState(state)
    again = steps(300, 500)
    np.testing.assert_array_equal(again, expected)
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()

    np.testing.assert_array_equal(run_child(tmp_path, CHILD, d, blob, H, 300 * H, 200), expected)
    text = blob.read_text()
    assert text.startswith('{"format":"railtwin-fmu-state","version":1') and '"arrays"' in text
