"""The FMU through fmpy's FMU2Slave with the time arithmetic real hosts use (issue 10).

A host that accumulates its time (`t += h`, as the FMU Compliance Checker does) must get the
results of a host that computes `t = i h`: bit for bit when h is a whole number of internal
steps (dt = 1e-4 s), within 1e-9 relative otherwise (3.3e-4 s: the two hosts' points differ
by up to an ulp of t, so the rests of 0.3 dt and the wheel positions differ by that much at
every step, and the differences add up to 7.8e-10 over the 13,636 steps to 4.5 s). Random
step lengths must give the in-process
model's numbers at the same times (crates/railtwin-host/tests/host_time_arithmetic.rs) and
stay as close to a run with dt / 10 as the plain run is; here they are checked against the
`t = i h` run at 1e-4 s interpolated, with the bound that run's own discretization error sets.
"""

import shutil
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

STOP = 4.5


@pytest.fixture(scope="module")
def unpacked(fmu_path):
    d = extract(fmu_path, unzipdir=tempfile.mkdtemp())
    yield d, read_model_description(fmu_path)
    shutil.rmtree(d, ignore_errors=True)


def _slave(unpacked, name, stop):
    d, md = unpacked
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0, stopTime=stop)
    s.enterInitializationMode()
    s.exitInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr


def _run(unpacked, calls, stop):
    """contact_force_n[1] after each (t, h) of `calls`; every status must be fmi2OK."""
    s, vr = _slave(unpacked, "host_time", stop)
    f1 = vr["contact_force_n[1]"]
    out = np.empty(len(calls))
    statuses = set()
    for k, (t, h) in enumerate(calls):
        statuses.add(s.fmi2DoStep(s.component, t, h, 1))
        out[k] = s.getReal([f1])[0]
    s.terminate()
    s.freeInstance()
    assert statuses == {0}, f"statuses returned by fmi2DoStep: {statuses}"
    return out


def _accumulated(h, n):
    calls, t = [], 0.0
    for _ in range(n):
        calls.append((t, h))
        t += h
    return calls


@pytest.mark.parametrize("h,whole", [(1e-3, True), (1e-4, True), (3.3e-4, False), (2.5e-3, True)])
def test_accumulated_time_gives_the_t_equals_i_h_results(unpacked, h, whole):
    n = int(round(STOP / h))
    acc = _accumulated(h, n)
    drift = max(abs(t - i * h) for i, (t, _) in enumerate(acc))
    fa = _run(unpacked, acc, STOP + h)
    fb = _run(unpacked, [(i * h, h) for i in range(n)], STOP + h)
    rel = np.max(np.abs(fa - fb) / np.maximum(np.abs(fb), 1e-300))
    print(f"h = {h}: drift {drift:.3e} s, largest relative difference {rel:.3e}, peak {fa.max():.4f} N")
    assert drift > 0, "the accumulated clock must drift for the test to mean something"
    if whole:
        assert np.array_equal(fa, fb)
    else:
        assert rel <= 1e-9
    # The paper case passes the failed fastener with the paper's peak (about 70.4 kN).
    assert 70_000 < fa.max() < 71_000


def _run_all(unpacked, calls, stop):
    """Every Real output (by name) after each (t, h) of `calls`, with its unit."""
    d, md = unpacked
    s, vr = _slave(unpacked, "host_time_all", stop)
    outs = [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    vrs = [v.valueReference for v in outs]
    y = np.empty((len(calls), len(vrs)))
    for k, (t, h) in enumerate(calls):
        assert s.fmi2DoStep(s.component, t, h, 1) == 0
        y[k] = s.getReal(vrs)
    s.terminate()
    s.freeInstance()
    return [(v.name, v.unit or v.declaredType and v.declaredType.unit, y[:, i]) for i, v in enumerate(outs)]


def test_accumulated_time_output_by_output(unpacked):
    # docs/fmu.md "Host time arithmetic": at h = 3.3e-4 s the largest difference over the run
    # relative to the output's largest magnitude is 7.7e-10 for the forces, 8.2e-10 for the
    # displacements, 2.7e-9 for the pitches and 3.1e-5 for the car body acceleration
    # (crates/railtwin-host/tests/host_time_arithmetic.rs measures and asserts the same bounds).
    h = 3.3e-4
    n = int(round(STOP / h))
    a = _run_all(unpacked, _accumulated(h, n), STOP + h)
    b = _run_all(unpacked, [(i * h, h) for i in range(n)], STOP + h)
    bound = {"N": 1e-9, "m": 1e-9, "rad": 5e-9, "m/s2": 1e-4}
    worst = {}
    for (name, unit, ya), (_, _, yb) in zip(a, b):
        rel = np.max(np.abs(ya - yb)) / np.max(np.abs(yb))
        worst[unit] = max(worst.get(unit, 0.0), rel)
        assert rel <= bound[unit], (name, rel)
    print({u: f"{r:.2e}" for u, r in worst.items()})
    assert set(worst) == set(bound)
    assert worst["m/s2"] > 1e-9  # the acceleration does differ: the bound is tested


def test_random_steps_follow_the_t_equals_i_dt_run(unpacked):
    rng = np.random.default_rng(10)
    calls, t = [], 0.0
    while t < STOP:
        h = 10 ** rng.uniform(-5, -2)
        calls.append((t, h))
        t += h
    f = _run(unpacked, calls, t + 1.0)
    # The t = i h run at h = dt = 1e-4 s, interpolated linearly at the random times.
    n = int(round(STOP / 1e-4)) + 200
    grid_t = np.arange(1, n + 1) * 1e-4
    grid_f = _run(unpacked, [(i * 1e-4, 1e-4) for i in range(n)], n * 1e-4 + 1.0)
    ends = np.array([t + h for t, h in calls])
    ref = np.interp(ends, grid_t, grid_f)
    rel = np.max(np.abs(f - ref) / np.abs(ref))
    print(f"{len(calls)} random steps: largest relative difference vs the 1e-4 s grid {rel:.3e}")
    # Bound: the dt = 1e-4 s run itself differs from a dt = 1e-5 s run by 2.0e-3 relative at the
    # failed fastener (host_time_arithmetic.rs prints it), and linear interpolation between
    # 1e-4 s samples adds less than that; a blow-up or a lost step would be orders above.
    assert rel < 4e-3


def test_a_skipped_step_is_rejected(unpacked):
    s, _ = _slave(unpacked, "gap", 1.0)
    h = 1e-3
    for i in range(10):
        s.doStep(currentCommunicationPoint=i * h, communicationStepSize=h)
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=11 * h, communicationStepSize=h)
    # After the error the host may still terminate and free the instance.
    s.terminate()
    s.freeInstance()


def test_a_last_step_past_stop_time_is_computed(unpacked):
    # fmi-sim 0.7 with --output-interval 3.3e-4 and a stop time of 4.5 s steps whole intervals
    # and ends at 4.50021 s: the step that starts before stopTime and ends after it completes.
    h = 3.3e-4
    calls, t = [], 0.0
    while t < STOP:
        calls.append((t, h))
        t += h
    assert calls[-1][0] + h > STOP + 1e-4
    f = _run(unpacked, calls, STOP)
    assert 70_000 < f.max() < 71_000
    # One step more starts after stopTime: an error.
    from fmpy.fmi1 import FMICallException

    s, _ = _slave(unpacked, "past_stop", 1e-3)
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=1e-3, communicationStepSize=1e-3)
    s.terminate()
    s.freeInstance()
