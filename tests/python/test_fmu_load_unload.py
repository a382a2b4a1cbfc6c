"""Loading, instantiating, freeing and unloading the FMU in a loop (as a sweep with
fmpy.simulate_fmu does) keeps the resident memory flat (issue 10: it grew by 612 kB per cycle,
the variable table a static held, until the library destructor freed it)."""

import pathlib
import subprocess
import sys

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "bench_load_unload.py"


def test_200_load_unload_cycles_keep_memory_flat(fmu_path):
    r = subprocess.run([sys.executable, str(SCRIPT), "--fmu", fmu_path, "--cycles", "200",
                        "--max-growth-mb", "3"], capture_output=True, text=True)
    print(r.stdout, r.stderr)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "after 200" in r.stdout
