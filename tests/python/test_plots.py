"""The figures of railtwin-batch stay readable: heatmap cell labels contrast with their cell
(black on the yellow end of viridis, white on the purple end), and the legend of the paper's
figures sits beside the axes, covering no curve."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from railtwin_batch import plots  # noqa: E402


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
