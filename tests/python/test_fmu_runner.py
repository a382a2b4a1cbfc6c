"""FmuRunner: several instances in one process, each with its own FMU log."""

import gc

from railtwin_batch.fmu_runner import FmuRunner, RunSpec


def _bad(run_id, gamma):
    return RunSpec(run_id=run_id, speed_kmh=80.0, failed_fasteners={65.2: gamma}, distance_m=1.0)


def test_each_instance_gets_its_own_messages_and_a_collected_one_breaks_nothing(fmu_path):
    a, b = FmuRunner(fmu_path), FmuRunner(fmu_path)
    ra, rb = a.run(_bad(0, 1.25)).row, b.run(_bad(1, 1.75)).row
    assert "= 1.25 is outside" in ra["message"] and "1.75" not in ra["message"]
    assert "= 1.75 is outside" in rb["message"] and "1.25" not in rb["message"]
    # fmpy's native log formatter holds one process-wide logger: once the runner made last is
    # collected, the others must still log (this crashed with a logger per instance).
    del b
    gc.collect()
    c = FmuRunner(fmu_path)
    del c
    gc.collect()
    ra = a.run(_bad(2, 2.5)).row
    assert ra["status"] == "failed" and "= 2.5 is outside" in ra["message"]
    ok = a.run(RunSpec(run_id=3, speed_kmh=80.0, distance_m=1.0)).row
    assert ok["status"] == "ok" and ok["message"] == ""
    assert a.n_instantiations == 1  # reset after each failed run, no re-instantiation
    a.close()
