"""An FMU state serialized in one process is restored in another and continues identically."""

import pathlib

import numpy as np
from conftest import run_child
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

H = 1e-3
OUTPUTS = ["contact_force_n[1]", "contact_force_n[4]", "rail_displacement_under_wheel_m[2]", "x_front_m"]

CHILD = r'''
import sys, numpy as np
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
out, d, blob, h, t0, n = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6])
md = read_model_description(d)
vr = {v.name: v.valueReference for v in md.modelVariables}
names = sys.argv[7:]
s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="child")
s.instantiate()
state = s.deSerializeFMUstate(open(blob, "rb").read())
s.setFMUstate(state)
rows = []
for k in range(n):
    s.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
    rows.append(s.getReal([vr[x] for x in names]))
np.save(out, np.array(rows))
s.terminate(); s.freeInstance()
'''


def _slave(d, md, name):
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate()
    return s


def test_serialized_state_continues_identically_in_another_process(fmu_path, tmp_path):
    d = extract(fmu_path)
    md = read_model_description(d)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = _slave(d, md, "parent")
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["run.x_front_start_m"], vr["fastener_gamma[169]"]], [60.0, 0.6])
    s.exitInitializationMode()
    for k in range(300):
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    state = s.getFMUstate()
    blob = tmp_path / "state.json"
    blob.write_bytes(bytes(s.serializeFMUstate(state)))
    expected = []
    for k in range(300, 700):
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        expected.append(s.getReal([vr[x] for x in OUTPUTS]))
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()

    got = run_child(tmp_path, CHILD, d, blob, H, 300 * H, 400, *OUTPUTS)
    np.testing.assert_array_equal(got, np.array(expected))
    assert pathlib.Path(blob).read_text().startswith('{"format":"railtwin-fmu-state","version":1')
