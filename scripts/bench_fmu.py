#!/usr/bin/env python3
"""Benchmark: the paper case (gamma = 1, 80 km/h, 4.5 s) through fmpy with a 1 ms
communication step, against `railtwin simulate` of the same case (a CSV row every 1 ms).

    .venv/bin/python scripts/bench_fmu.py [dist/railtwin.fmu]

Prints the best of seven wall times of each (the runs alternating) and their ratio (target: fmpy <= 1.5 x CLI),
then where fmpy's extra time goes: reading modelDescription.xml from the .fmu, unpacking it, and
fmpy's own Python per communication step (the FMU's native time is the CLI's: see the README).
"""

import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

from fmpy import extract, read_model_description, simulate_fmu

REPO = pathlib.Path(__file__).resolve().parents[1]


def best_of_alternating(n, fs):
    """Best wall time of each function over n rounds, the functions alternating within each
    round, so that a machine whose speed drifts (a shared VM) treats them alike."""
    best = [float("inf")] * len(fs)
    for _ in range(n):
        for i, f in enumerate(fs):
            t = time.perf_counter()
            f()
            best[i] = min(best[i], time.perf_counter() - t)
    return best


def main():
    fmu = sys.argv[1] if len(sys.argv) > 1 else str(REPO / "dist" / "railtwin.fmu")
    cli = REPO / "target" / "release" / "railtwin"
    with tempfile.TemporaryDirectory() as tmp:
        sc = pathlib.Path(tmp) / "paper.toml"
        sc.write_text("[output]\nevery_n_steps = 10\n")
        out = pathlib.Path(tmp) / "paper.csv"
        d = extract(fmu)
        md = read_model_description(d)
        t_cli, t_fmpy, t_fmpy_unpacked, t_fmpy_4 = best_of_alternating(7, [
            lambda: subprocess.run([str(cli), "simulate", "--scenario", str(sc), "--out", str(out)],
                                   check=True, stdout=subprocess.DEVNULL),
            lambda: simulate_fmu(fmu, output_interval=1e-3),
            lambda: simulate_fmu(d, model_description=md, output_interval=1e-3),
            lambda: simulate_fmu(d, model_description=md, output_interval=1e-3,
                                 output=[f"contact_force_n[{j}]" for j in range(1, 5)]),
        ])
    print(f"railtwin simulate (process, 45000 steps, CSV every 1 ms): {t_cli:.3f} s")
    print(f"fmpy simulate_fmu, 1 ms step, all outputs, from the .fmu:  {t_fmpy:.3f} s  ({t_fmpy / t_cli:.2f} x)")
    print(f"fmpy simulate_fmu, 1 ms step, all outputs, pre-extracted:  {t_fmpy_unpacked:.3f} s  ({t_fmpy_unpacked / t_cli:.2f} x)")
    print(f"fmpy simulate_fmu, 1 ms step, 4 outputs, pre-extracted:    {t_fmpy_4:.3f} s  ({t_fmpy_4 / t_cli:.2f} x)")

    def unpack():
        shutil.rmtree(extract(fmu))

    t_md, t_unpack = best_of_alternating(15, [lambda: read_model_description(fmu), unpack])
    n_steps = 4500
    print(f"  of which fmpy reads modelDescription.xml from the .fmu ({len(md.modelVariables)} variables): {t_md * 1e3:.1f} ms")
    print(f"  and unpacks and removes the .fmu: {t_unpack * 1e3:.1f} ms")
    print(f"  fmpy's loop with all outputs, beyond the CLI, per 1 ms communication step: "
          f"{(t_fmpy_unpacked - t_cli) / n_steps * 1e6:.1f} us ({n_steps} steps)")


if __name__ == "__main__":
    main()
