#!/usr/bin/env python3
"""Resident memory of a process that loads, instantiates, frees and unloads the FMU in a loop,
as a sweep with `fmpy.simulate_fmu` does (issue 10: it must not grow per cycle).

    .venv/bin/python scripts/bench_load_unload.py [--fmu dist/railtwin.fmu] [--cycles 200]
        [--mode ctypes|fmpy] [--max-growth-mb 3]

One cycle (mode ctypes, the default): dlopen binaries/linux64/railtwin.so of the unpacked FMU,
fmi2Instantiate, fmi2SetupExperiment, fmi2EnterInitializationMode, fmi2ExitInitializationMode
(the model is built), one fmi2DoStep of 1 ms, fmi2Terminate, fmi2FreeInstance, dlclose.
Mode fmpy: one `fmpy.simulate_fmu(stop_time=1e-3)` per cycle (it unpacks, loads, runs, frees
and unloads; slower and with fmpy's own allocations on top).

Prints the resident set size (VmRSS) after 10 cycles and after the last, the growth per cycle
in between, and exits 1 if the growth exceeds --max-growth-mb.
"""

import _ctypes
import argparse
import ctypes
import gc
import os
import sys
import tempfile
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def rss_kb() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int,
                          ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p)


class CallbackFunctions(ctypes.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", ctypes.c_void_p),
                ("freeMemory", ctypes.c_void_p), ("stepFinished", ctypes.c_void_p),
                ("componentEnvironment", ctypes.c_void_p)]


def _log(env, name, status, category, fmt, msg):
    if status >= 3:
        print(f"FMU [{status}] {msg.decode(errors='replace')}", file=sys.stderr)


_LOGGER = LOGGER(_log)


def ctypes_cycle(so: str, guid: bytes, resources: bytes) -> None:
    lib = ctypes.CDLL(so, mode=os.RTLD_NOW | os.RTLD_LOCAL)
    lib.fmi2Instantiate.restype = ctypes.c_void_p
    lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                                    ctypes.c_char_p, ctypes.POINTER(CallbackFunctions),
                                    ctypes.c_int, ctypes.c_int]
    for f in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate"):
        getattr(lib, f).argtypes = [ctypes.c_void_p]
    lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    lib.fmi2FreeInstance.restype = None
    lib.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double,
                                        ctypes.c_double, ctypes.c_int, ctypes.c_double]
    lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    cb = CallbackFunctions(_LOGGER, None, None, None, None)
    c = lib.fmi2Instantiate(b"cycle", 1, guid, resources, ctypes.byref(cb), 0, 0)
    if not c:
        raise RuntimeError("fmi2Instantiate returned NULL")
    status = [lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0),
              lib.fmi2EnterInitializationMode(c), lib.fmi2ExitInitializationMode(c),
              lib.fmi2DoStep(c, 0.0, 1e-3, 1), lib.fmi2Terminate(c)]
    lib.fmi2FreeInstance(c)
    if any(s != 0 for s in status):
        raise RuntimeError(f"a call failed: statuses {status}")
    handle = lib._handle
    del lib
    _ctypes.dlclose(handle)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(REPO / "dist" / "railtwin.fmu"))
    ap.add_argument("--cycles", type=int, default=200)
    ap.add_argument("--mode", choices=["ctypes", "fmpy"], default="ctypes")
    ap.add_argument("--max-growth-mb", type=float, default=3.0,
                    help="largest allowed RSS growth from cycle 10 to the last, MB")
    a = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        with zipfile.ZipFile(a.fmu) as z:
            z.extractall(tmp)
        xml = Path(tmp, "modelDescription.xml").read_text()
        guid = xml.split('guid="', 1)[1].split('"', 1)[0].encode()
        so = str(Path(tmp, "binaries", "linux64", "railtwin.so"))
        resources = Path(tmp, "resources").as_uri().encode()
        if a.mode == "fmpy":
            import fmpy

            def cycle():
                fmpy.simulate_fmu(a.fmu, stop_time=1e-3, output_interval=1e-3,
                                  fmi_type="CoSimulation")
        else:
            def cycle():
                ctypes_cycle(so, guid, resources)

        at10 = None
        for k in range(1, a.cycles + 1):
            cycle()
            if k == 10:
                gc.collect()
                at10 = rss_kb()
        gc.collect()
        last = rss_kb()
    per_cycle = (last - at10) / max(a.cycles - 10, 1)
    print(f"mode {a.mode}: VmRSS after 10 cycles {at10 / 1024:.1f} MB, after {a.cycles} "
          f"{last / 1024:.1f} MB: growth {(last - at10) / 1024:.2f} MB, {per_cycle:.1f} kB per cycle", flush=True)
    if (last - at10) / 1024 > a.max_growth_mb:
        print(f"error: resident memory grew by more than {a.max_growth_mb} MB", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
