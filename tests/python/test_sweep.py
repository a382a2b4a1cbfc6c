"""sweep: designs, Dask execution (2 workers x 1 thread) against serial, failed runs."""

import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from fmpy import read_model_description

from railtwin_batch import sweep
from railtwin_batch.fmu_runner import SUMMARY_COLUMNS, FmuRunner
from railtwin_batch.track import BadInput, TrackGrid

# Short runs: the leading wheelset from 55 m over 15 m of track, across the failed
# fastener (65.2 or 66.45 m) with wheelsets 1 and 2.
SHORT = dict(distance_m=15.0, x_front_start_m=55.0, step_s=1e-3)


@pytest.fixture(scope="module")
def grid(fmu_path):
    md = read_model_description(fmu_path)
    return TrackGrid.from_start_values({v.name: float(v.start) for v in md.modelVariables
                                        if v.start is not None and v.type != "String"})


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as c:
        yield c


def test_fastener_numbering_follows_the_fmu(grid):
    # variables.rs: with the default track the paper's failed fastener at 65.2 m is index 168
    # (fasteners from -39.8 m every 0.625 m: 105 / 0.625 = 168), the FMU's fastener_gamma[169]
    # (names count from 1).
    assert grid.index_of(65.2) == 168
    assert grid.positions_m()[168] == pytest.approx(65.2)
    assert len(grid.positions_m()) == 265  # (125.2 + 39.8) / 0.625 + 1
    with pytest.raises(BadInput, match="65.3 m is not a fastener"):
        grid.index_of(65.3)


def _specs24(grid):
    return sweep.grid_design([0.0, 0.5, 1.0], [60.0, 80.0, 100.0, 120.0], [65.2, 66.45], grid, **SHORT)


def test_24_runs_on_two_workers_equal_the_serial_runs(fmu_path, grid, client):
    specs = _specs24(grid)
    assert len(specs) == 24
    serial = sweep.run_serial(specs, fmu_path)
    dask = sweep.run_dask(specs, fmu_path, client=client)
    assert (serial["status"] == "ok").all(), serial[["run_id", "message"]]
    assert (dask["status"] == "ok").all(), dask[["run_id", "message"]]
    assert list(dask["run_id"]) == list(range(24))
    # Same binary, same inputs, deterministic model: bit-identical, whichever instance ran it.
    for col in SUMMARY_COLUMNS:
        np.testing.assert_array_equal(dask[col].to_numpy(), serial[col].to_numpy(), err_msg=col)
    # Both workers took part, each with ONE FMU instance for all its runs (reset between).
    assert dask["worker"].nunique() == 2
    assert (dask["n_instantiations"] == 1).all()
    assert (serial["n_instantiations"] == 1).all()
    # The runs differ (a sweep that ignored its inputs would give one value 24 times), and
    # the failed fastener raises the rail displacement over it (paper: 1.37 -> 2.01 mm).
    by = serial.set_index(["failure_x_m", "speed_kmh", "gamma"])["rail_u_fsf_max_m"]
    for x in (65.2, 66.45):
        for v in (60.0, 80.0, 100.0, 120.0):
            assert by[(x, v, 0.0)] < by[(x, v, 0.5)] < by[(x, v, 1.0)]


def test_a_reused_instance_gives_what_a_fresh_one_gives(fmu_path, grid):
    specs = sweep.grid_design([1.0, 0.0], [80.0], [65.2], grid, **SHORT)
    reused = FmuRunner(fmu_path)
    rows_reused = [reused.run(s).row for s in specs]
    fresh = FmuRunner(fmu_path)
    row_fresh = fresh.run(specs[1]).row
    for col in SUMMARY_COLUMNS:
        assert rows_reused[1][col] == row_fresh[col], col
    # gamma 0 after gamma 1 on the same instance: the reset did not keep the failed fastener.
    assert rows_reused[1]["rail_u_fsf_max_m"] < 0.9 * rows_reused[0]["rail_u_fsf_max_m"]


def test_invalid_gamma_is_a_failed_run_with_the_fmus_message(fmu_path, grid, client):
    specs = sweep.grid_design([0.0, 1.5, 1.0, 0.5], [80.0], [65.2], grid, **SHORT)
    df = sweep.run_dask(specs, fmu_path, client=client)
    assert list(df["run_id"]) == [0, 1, 2, 3]
    bad = df.set_index("gamma").loc[1.5]
    assert bad["status"] == "failed"
    # The FMU's own log text (fmi2SetReal's range check), not a message made up here.
    assert "fastener_gamma[169] = 1.5 is outside its allowed range" in bad["message"]
    assert np.isnan(bad["contact_force_max_n"])
    good = df[df["gamma"] != 1.5]
    assert (good["status"] == "ok").all(), good[["gamma", "message"]]
    serial = sweep.run_serial([s for s in specs if s.inputs["gamma"] != 1.5], fmu_path)
    np.testing.assert_array_equal(good["rail_u_fsf_max_m"].to_numpy(), serial["rail_u_fsf_max_m"].to_numpy())


def test_monte_carlo_design_is_reproducible_and_sets_stiffness_factors(grid):
    dist = sweep.StiffnessDistribution("normal", mean=0.9, cov=0.1)
    a, fa = sweep.monte_carlo_design(5, 3, dist, grid, **SHORT)
    b, fb = sweep.monte_carlo_design(5, 3, dist, grid, **SHORT)
    pd.testing.assert_frame_equal(fa, fb)
    s = fa.iloc[2, 1:].to_numpy()
    f = np.array([a[2].fastener_stiffness[i] for i in range(len(s))])
    np.testing.assert_array_equal(f, np.clip(s, 0, 100))  # k_i = s_i kf, stiffer ones too
    assert (s > 1).any(), "a normal draw of mean 0.9 and cov 0.1 has factors above 1"
    assert a[2].inputs["n_clipped_negative"] == int((s < 0).sum())
    assert abs(fa.iloc[:, 1:].to_numpy().mean() - 0.9) < 0.01  # 5 x 265 draws


def test_monte_carlo_runs(fmu_path, grid):
    dist = sweep.StiffnessDistribution("uniform", low=0.5, high=1.0)
    specs, _ = sweep.monte_carlo_design(2, 1, dist, grid, **SHORT)
    df = sweep.run_serial(specs, fmu_path)
    assert (df["status"] == "ok").all(), df["message"]
    nominal = sweep.run_serial(sweep.grid_design([0.0], [80.0], [65.2], grid, **SHORT), fmu_path)
    # Every fastener at 0.5 .. 1 kf (mean 0.75): a softer track. Winkler: deflection ~ k^(-3/4),
    # 0.75^(-3/4) = 1.24; at least 10 % more than on the nominal track.
    u0 = nominal["rail_u_under_wheel_max_m"].iloc[0]
    assert (df["rail_u_under_wheel_max_m"] > 1.1 * u0).all(), (df["rail_u_under_wheel_max_m"], u0)


def test_monte_carlo_stiffer_track_deflects_less(fmu_path, grid):
    # Every fastener at 1.5 .. 2 kf (mean 1.75): a stiffer track, which fastener_gamma alone
    # cannot express. Winkler: deflection ~ k^(-3/4), 1.75^(-3/4) = 0.66; at least 20 % less.
    dist = sweep.StiffnessDistribution("uniform", low=1.5, high=2.0)
    specs, _ = sweep.monte_carlo_design(1, 4, dist, grid, **SHORT)
    df = sweep.run_serial(specs, fmu_path)
    assert (df["status"] == "ok").all(), df["message"]
    nominal = sweep.run_serial(sweep.grid_design([0.0], [80.0], [65.2], grid, **SHORT), fmu_path)
    u0 = nominal["rail_u_under_wheel_max_m"].iloc[0]
    assert (df["rail_u_under_wheel_max_m"] < 0.8 * u0).all(), (df["rail_u_under_wheel_max_m"], u0)


def test_sweep_cli_writes_results_and_heatmap(fmu_path, tmp_path):
    out = tmp_path / "sw"
    r = subprocess.run([sys.executable, "-m", "railtwin_batch.cli", "sweep", "--backend", "fmu",
                        "--fmu", fmu_path, "--out-dir", str(out), "--gamma", "0,1", "--speed", "80,100",
                        "--distance", "15", "--x-front-start", "55", "--serial", "--no-progress"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(out / "results.csv")
    assert len(df) == 4 and (df["status"] == "ok").all()
    for col in ["gamma", "speed_kmh", "failure_x_m", "contact_force_max_n", "rail_u_fsf_max_m",
                "carbody_acc_max_m_s2", "status", "message", "wall_s"]:
        assert col in df.columns
    assert (out / "heatmap_x65.2.png").stat().st_size > 10_000


def test_sweep_cli_bad_failure_position_is_exit_2(fmu_path, tmp_path):
    out = tmp_path / "sw"
    r = subprocess.run([sys.executable, "-m", "railtwin_batch.cli", "sweep", "--fmu", fmu_path,
                        "--out-dir", str(out), "--failure-x", "65.3", "--serial"],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert "65.3 m is not a fastener" in r.stderr and "65.2000" in r.stderr
    assert not out.exists()


def test_an_early_stop_is_recorded_as_stopped_with_the_fmus_message(fmu_path, grid):
    # 40 m from x_front = 100 m: wheelset 1 leaves the rail at its end, 125.2 m.
    specs = sweep.grid_design([0.0], [120.0], [65.2], grid, distance_m=40.0, x_front_start_m=100.0)
    row = sweep.run_serial(specs, fmu_path).iloc[0]
    assert row["status"] == "stopped"
    assert "[DISCARD]" in row["message"] and "left the rail" in row["message"]
    # The part that ran is summarised: it stopped after ~25.2 m at 120 km/h = 0.756 s.
    assert row["t_end_s"] == pytest.approx(25.2 / (120 / 3.6), abs=2e-3)
    assert np.isfinite(row["contact_force_max_n"])


def test_sweep_cli_on_a_running_cluster_via_scheduler(fmu_path, client, tmp_path):
    out = tmp_path / "sw"
    r = subprocess.run([sys.executable, "-m", "railtwin_batch.cli", "sweep", "--backend", "fmu",
                        "--fmu", fmu_path, "--out-dir", str(out), "--gamma", "0,1", "--speed", "80",
                        "--distance", "10", "--x-front-start", "60", "--no-progress",
                        "--scheduler", client.scheduler.address],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(out / "results.csv")
    assert list(df["status"]) == ["ok", "ok"]
    assert "2 ok, 0 not ok" in r.stdout
    # a run that is stopped (the vehicle leaves the rail) on the cluster: a row, and exit 1
    # with --fail-on-error
    r = subprocess.run([sys.executable, "-m", "railtwin_batch.cli", "sweep", "--backend", "fmu",
                        "--fmu", fmu_path, "--out-dir", str(out), "--gamma", "1", "--speed", "80",
                        "--distance", "10", "--x-front-start", "120", "--fail-on-error",
                        "--no-progress", "--scheduler", client.scheduler.address],
                       capture_output=True, text=True)
    assert r.returncode == 1, r.stderr
    assert list(pd.read_csv(out / "results.csv")["status"]) == ["stopped"]


def test_sweep_over_profile_seeds_equals_railtwin_simulate(fmu_path, railtwin_cli, tmp_path):
    # One seed per profile through the FMU's rail_profile_file: each row's largest contact
    # force is that of `railtwin simulate` with the same spectrum and seed in its scenario
    # (sampled at the same 1 ms points), and the two seeds differ.
    out = tmp_path / "sw"
    r = subprocess.run([sys.executable, "-m", "railtwin_batch.cli", "sweep", "--fmu", fmu_path,
                        "--out-dir", str(out), "--gamma", "1", "--speed", "80",
                        "--distance", "10", "--x-front-start", "55", "--serial", "--no-progress",
                        "--profile-spectrum", "german-high", "--profile-seeds", "3,4",
                        "--railtwin", railtwin_cli],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    df = pd.read_csv(out / "results.csv")
    assert list(df["profile"]) == ["german-high seed 3", "german-high seed 4"]
    assert (df["status"] == "ok").all(), df["message"]
    for seed, row in zip((3, 4), df.itertuples()):
        sc = tmp_path / f"seed{seed}.toml"
        sc.write_text(f"[run]\nx_front_start_m = 55.0\ndistance_m = 10.0\n[output]\nevery_n_steps = 10\n"
                      f'[irregularity]\nspectrum = "german-high"\nseed = {seed}\n')
        csv_path = tmp_path / f"seed{seed}.csv"
        subprocess.run([railtwin_cli, "simulate", "--scenario", str(sc), "--out", str(csv_path)],
                       check=True, capture_output=True)
        cli = pd.read_csv(csv_path)
        f_max = cli[[f"contact_force_w{j}_n" for j in range(1, 5)]].to_numpy().max()
        assert row.contact_force_max_n == pytest.approx(f_max, rel=1e-12)
    # (different phases: the maxima differ by tens of newtons; the same profile would tie)
    assert abs(df["contact_force_max_n"][0] - df["contact_force_max_n"][1]) > 1.0


def test_sweep_cli_missing_profile_is_exit_2(fmu_path, tmp_path):
    r = subprocess.run([sys.executable, "-m", "railtwin_batch.cli", "sweep", "--fmu", fmu_path,
                        "--out-dir", str(tmp_path), "--gamma", "1", "--serial", "--no-progress",
                        "--profile", str(tmp_path / "nope.csv")],
                       capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    assert "nope.csv" in r.stderr
