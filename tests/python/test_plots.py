"""The figures of railtwin-batch stay readable: heatmap cell labels contrast with their cell
(black on the yellow end of viridis, white on the purple end), the legend of the paper's
figures sits beside the axes, covering no curve, and a sweep grid with one speed or one gamma
is a line of values with limits from the data, not a heatmap on a made-up axis. A new sweep
into the same directory removes the plots of the last one it does not write again (listed in
its manifest), never a user's file."""

import json
import pathlib

import matplotlib
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.collections import QuadMesh  # noqa: E402

from railtwin_batch import plots  # noqa: E402
from railtwin_batch.manifest import Manifest  # noqa: E402


def test_heatmap_labels_contrast_with_their_cells():
    cmap = plt.get_cmap("viridis")
    assert plots.label_colour(cmap(1.0)) == "k"  # yellow
    assert plots.label_colour(cmap(0.85)) == "k"  # light green
    assert plots.label_colour(cmap(0.0)) == "w"  # dark purple
    assert plots.label_colour(cmap(0.3)) == "w"  # blue


def test_the_legend_of_a_line_figure_covers_no_curve(monkeypatch, tmp_path):
    saved = {}

    def keep(fig, path):
        saved["fig"] = fig
        return path

    monkeypatch.setattr(plots, "_save", keep)
    t = np.linspace(0, 1, 200)
    series = {f"gamma = {g}": {"t": t, "y": np.full_like(t, g)} for g in (0.0, 0.5, 1.0)}
    plots._figure(series, "t", "y", 1.0, "t", "y", "flat lines at the top and bottom", tmp_path / "f.png")
    fig = saved["fig"]
    fig.canvas.draw()
    ax = fig.axes[0]
    legend = ax.get_legend()
    assert legend is not None and len(legend.get_texts()) == 3
    box, area = legend.get_window_extent(), ax.get_window_extent()
    assert box.x0 >= area.x1, f"legend {box} overlaps the axes {area}"
    assert box.x1 <= fig.bbox.x1 + 1, f"legend {box} is cut off by the figure {fig.bbox}"
    plt.close(fig)


# ----- the sweep's grid figure with a single speed or gamma, and stale files ------------------

def _grid_rows(gammas, speeds):
    rows = []
    for v in speeds:
        for g in gammas:
            rows.append({"status": "ok", "gamma": g, "speed_kmh": v, "failure_x_m": 65.2,
                         "contact_force_max_n": 70e3 + 700 * g + 10 * v,
                         "rail_u_fsf_max_m": 1.37e-3 + 0.64e-3 * g,
                         "carbody_acc_max_m_s2": 0.03 * g + 1e-4 * v})
    return pd.DataFrame(rows)


def _heatmap_figure(monkeypatch, tmp_path, df):
    saved = {}

    def keep(fig, path):
        saved["fig"] = fig
        return path

    monkeypatch.setattr(plots, "_save", keep)
    plots.heatmap(df, tmp_path / "h.png")
    fig = saved["fig"]
    fig.canvas.draw()
    return fig, [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]


def test_one_speed_draws_each_value_against_gamma(monkeypatch, tmp_path):
    gammas = [0.0, 0.5, 1.0]
    df = _grid_rows(gammas, [80.0])
    fig, axes = _heatmap_figure(monkeypatch, tmp_path, df)
    assert len(axes) == len(plots.HEATMAP_PANELS)
    for ax, (col, scale, label) in zip(axes, plots.HEATMAP_PANELS):
        assert not [c for c in ax.collections if isinstance(c, QuadMesh)], "no 1-row heatmap"
        assert ax.get_xlabel() == "gamma of the failed fastener"
        assert ax.get_ylabel() == label, "the value on y, not the speed"
        assert ax.get_xlim() == pytest.approx(plots.GAMMA_LIMITS)
        (line,) = ax.get_lines()
        np.testing.assert_allclose(line.get_xdata(), gammas)
        np.testing.assert_allclose(line.get_ydata(), df[col].to_numpy() * scale)
        lo, hi = ax.get_ylim()
        y = df[col].to_numpy() * scale
        assert lo <= y.min() and hi >= y.max()
        assert hi - lo < 2 * (y.max() - y.min()) + 1e-12, (lo, hi, "limits from the data")
        assert "80 km/h" in ax.get_title()
    plt.close(fig)


def test_one_gamma_draws_each_value_against_speed(monkeypatch, tmp_path):
    speeds = [40.0, 80.0, 120.0]
    df = _grid_rows([1.0], speeds)
    fig, axes = _heatmap_figure(monkeypatch, tmp_path, df)
    for ax, (col, scale, label) in zip(axes, plots.HEATMAP_PANELS):
        assert not [c for c in ax.collections if isinstance(c, QuadMesh)]
        assert ax.get_xlabel() == "speed [km/h]" and ax.get_ylabel() == label
        (line,) = ax.get_lines()
        np.testing.assert_allclose(line.get_xdata(), speeds)
        np.testing.assert_allclose(line.get_ydata(), df[col].to_numpy() * scale)
        lo, hi = ax.get_xlim()
        assert 30 < lo <= 40 and 120 <= hi < 130, (lo, hi)
    plt.close(fig)


def test_one_run_is_a_point_with_sensible_limits(monkeypatch, tmp_path):
    df = _grid_rows([1.0], [80.0])
    fig, axes = _heatmap_figure(monkeypatch, tmp_path, df)
    for ax, (col, scale, _) in zip(axes, plots.HEATMAP_PANELS):
        assert ax.get_xlim() == pytest.approx(plots.GAMMA_LIMITS)  # not 0.5 .. 1.5
        y = df[col].iloc[0] * scale
        assert ax.get_ylim() == pytest.approx((0.95 * y, 1.05 * y))  # not y -+ 0.5
    plt.close(fig)


def test_a_full_grid_is_still_a_heatmap(monkeypatch, tmp_path):
    fig, axes = _heatmap_figure(monkeypatch, tmp_path, _grid_rows([0.0, 0.5, 1.0], [60.0, 80.0]))
    for ax in axes:
        assert [c for c in ax.collections if isinstance(c, QuadMesh)]
        assert ax.get_ylabel() == "speed [km/h]"
        assert ax.get_ylim() == pytest.approx((50.0, 90.0))
    plt.close(fig)


def test_a_new_sweep_removes_the_files_of_the_last_one_it_does_not_write_again(tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    with Manifest(out, "sweep") as m:
        for name in ("results.csv", "heatmap_x65.2.png", "heatmap_x66.45.png"):
            (out / name).write_text("sweep 1")
            m.add(out / name)
    assert json.loads(m.path.read_text())["files"] == ["heatmap_x65.2.png", "heatmap_x66.45.png",
                                                       "results.csv"]
    # the user's own files, one of a name the sweep could write
    (out / "notes.txt").write_text("mine")
    (out / "heatmap_x70.png").write_text("mine")
    with Manifest(out, "sweep") as m2:
        for name in ("results.csv", "heatmap_x65.2.png"):
            (out / name).write_text("sweep 2")
            m2.add(out / name)
    assert m2.removed == [out / "heatmap_x66.45.png"]
    assert sorted(p.name for p in out.iterdir()) == ["heatmap_x65.2.png", "heatmap_x70.png",
                                                     "notes.txt", "results.csv",
                                                     "sweep-manifest.json"]
    assert (out / "notes.txt").read_text() == "mine" and (out / "heatmap_x70.png").read_text() == "mine"


def test_a_manifest_never_removes_what_the_sweep_does_not_write(tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    (tmp_path / "outside.png").write_text("mine")
    (out / "notes.txt").write_text("mine")
    (out / "sweep-manifest.json").write_text(json.dumps(
        {"command": "sweep", "files": ["notes.txt", "../outside.png", "/etc/passwd", "results.csv"]}))
    (out / "results.csv").write_text("old")
    with Manifest(out, "sweep") as m:
        pass
    assert m.removed == [out / "results.csv"]
    assert (out / "notes.txt").exists() and (tmp_path / "outside.png").exists()
    with pytest.raises(ValueError, match="not a file name sweep writes"):
        m.add(out / "notes.txt")


def test_a_failed_sweep_removes_nothing_and_keeps_both_lists(tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    with Manifest(out, "sweep") as m:
        (out / "heatmap_x65.2.png").write_text("1")
        m.add(out / "heatmap_x65.2.png")
    with pytest.raises(RuntimeError):
        with Manifest(out, "sweep") as m:
            (out / "results.csv").write_text("2")
            m.add(out / "results.csv")
            raise RuntimeError("plotting failed")
    assert (out / "heatmap_x65.2.png").exists()
    assert json.loads(m.path.read_text())["files"] == ["heatmap_x65.2.png", "results.csv"]


def test_the_sweep_command_leaves_no_stale_heatmap(tmp_path):
    import subprocess
    import sys

    pytest.importorskip("railtwin")  # through the bindings, no FMU
    base = [sys.executable, "-m", "railtwin_batch.cli", "sweep", "--backend", "bindings",
            "--distance", "2", "--x-front-start", "60", "--serial", "--no-progress",
            "--gamma", "0,1", "--out-dir", "o"]
    r = subprocess.run(base + ["--failure-x", "65.2,66.45"], cwd=tmp_path, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "o"
    assert (out / "heatmap_x65.2.png").is_file() and (out / "heatmap_x66.45.png").is_file()
    (out / "mine.png").write_text("a user's file")
    r = subprocess.run(base + ["--failure-x", "65.2"], cwd=tmp_path, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert not (out / "heatmap_x66.45.png").exists(), "the last sweep's plot is gone"
    assert f"removed {pathlib.Path('o') / 'heatmap_x66.45.png'}" in r.stdout, r.stdout
    assert sorted(p.name for p in out.iterdir()) == ["heatmap_x65.2.png", "mine.png", "results.csv",
                                                     "sweep-manifest.json"]
    assert "wrote o/sweep-manifest.json" in r.stdout, r.stdout
