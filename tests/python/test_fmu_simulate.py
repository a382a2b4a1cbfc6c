"""fmpy simulates the FMU: the paper case equals the CLI's CSV; gammas and sensors set by
name move the results as the physics says; an early stop ends the run cleanly."""

import csv
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

V_M_S = 80 / 3.6


def test_paper_case_matches_railtwin_simulate_csv(fmu_path, railtwin_cli, tmp_path):
    # The paper's gamma = 1 case at 80 km/h, 1 ms communication step through fmpy ...
    res = simulate_fmu(fmu_path, output_interval=1e-3)
    # ... and `railtwin simulate` of the same case, a row every 10 internal steps (1 ms).
    sc = tmp_path / "paper.toml"
    sc.write_text("[output]\nevery_n_steps = 10\n")
    csv_path = tmp_path / "paper.csv"
    subprocess.run([railtwin_cli, "simulate", "--scenario", str(sc), "--out", str(csv_path)], check=True)
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    cli = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    assert len(res) == len(cli["time_s"]) == 4501
    np.testing.assert_allclose(res["time"], cli["time_s"], rtol=0, atol=1e-12)
    pairs = [("x_front_m", "x_front_m"), ("carbody_acceleration_m_s2", "carbody_acc_m_s2")]
    for j in range(1, 5):
        pairs += [
            (f"contact_force_n[{j}]", f"contact_force_w{j}_n"),
            (f"rail_displacement_under_wheel_m[{j}]", f"rail_u_w{j}_m"),
            (f"wheelset_displacement_m[{j}]", f"wheelset{j}_z_m"),
        ]
    for fmu_name, cli_name in pairs:
        np.testing.assert_allclose(res[fmu_name], cli[cli_name], rtol=1e-12, atol=1e-300, err_msg=fmu_name)
    # Sensor 0 sits on the failed fastener (65.2 m), like the CLI's failed-fastener column.
    np.testing.assert_allclose(res["sensor_rail_displacement_m[1]"], cli["rail_u_ff_x65.2_m"], rtol=1e-12)


def _max_displacement_at(fmu_path, gamma, sensors):
    start = {"run.x_front_start_m": 40.0, "fastener_gamma[169]": gamma}
    start.update({f"sensor_x_m[{k}]": x for k, x in enumerate(sensors, start=1)})
    names = [f"sensor_rail_displacement_m[{k}]" for k in range(1, len(sensors) + 1)]
    # 40 m -> 84 m: every wheelset passes 65.2 m (rear one at 65.2 m after 1.60 s).
    res = simulate_fmu(fmu_path, start_values=start, stop_time=2.0, output_interval=1e-3, output=names)
    return [res[n].max() for n in names]


def test_failed_fastener_displacement_grows_with_gamma_as_in_the_paper(fmu_path):
    sensors = [65.2, 80.0]  # the failed fastener, a healthy one 24 fastener spacings ahead
    got = {g: _max_displacement_at(fmu_path, g, sensors) for g in (0.0, 0.5, 1.0)}
    at_ff = [got[g][0] * 1e3 for g in (0.0, 0.5, 1.0)]
    # Paper Section 5: 1.37 / 1.63 / 2.01 mm at the failed fastener.
    assert at_ff[0] < at_ff[1] < at_ff[2]
    for mm, paper in zip(at_ff, (1.37, 1.63, 2.01)):
        assert mm == pytest.approx(paper, rel=0.02)
    # A healthy fastener 15 m from the failed one sees the healthy value whatever gamma is:
    # only the vehicle's lingering oscillation reaches it (measured: 0.16 % at gamma = 1,
    # against +47 % at the failed fastener itself).
    healthy = [got[g][1] * 1e3 for g in (0.0, 0.5, 1.0)]
    assert max(healthy) - min(healthy) < 0.01 * healthy[0]
    assert healthy[0] == pytest.approx(at_ff[0], rel=0.01)


def test_setting_gamma_moves_the_failure(fmu_path):
    # Fail fastener 200 (x = -39.8 + 200 * 0.625 = 85.2 m) instead of 168 and put a sensor on it.
    start = {"fastener_gamma[169]": 0.0, "fastener_gamma[201]": 1.0, "sensor_x_m[1]": 85.2,
             "sensor_x_m[2]": 65.2, "run.x_front_start_m": 60.0}
    res = simulate_fmu(fmu_path, start_values=start, stop_time=2.0, output_interval=1e-3,
                       output=["sensor_rail_displacement_m[1]", "sensor_rail_displacement_m[2]"])
    assert res["sensor_rail_displacement_m[1]"].max() * 1e3 == pytest.approx(2.01, rel=0.02)
    assert res["sensor_rail_displacement_m[2]"].max() * 1e3 == pytest.approx(1.37, rel=0.02)


def test_early_stop_at_the_rail_end_ends_the_fmpy_run_cleanly(fmu_path):
    # The leading wheelset leaves the rail (125.2 m) after 5.2 m / 22.2 m/s = 0.234 s.
    res = simulate_fmu(fmu_path, start_values={"run.x_front_start_m": 120.0}, stop_time=1.0,
                       output_interval=1e-3, output=["x_front_m"])
    t_end = res["time"][-1]
    assert 0.23 <= t_end <= 5.2 / V_M_S + 1e-9
    assert res["x_front_m"][-1] <= 125.2
