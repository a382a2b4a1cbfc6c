"""Figures: the paper's Figs. 5-8 (validate-paper), heatmaps and histograms (sweep)."""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Optional

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from . import names  # noqa: E402
from .atomic import atomic_path  # noqa: E402
from .fmu_runner import RunResult  # noqa: E402


def _save(fig, path: Path) -> Path:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120, format="png")
    plt.close(fig)
    return path


def _figure(series: Dict[str, Dict[str, np.ndarray]], x: str, y: str, y_scale: float, xlabel: str,
            ylabel: str, title: str, path: Path, mark_x: Optional[float] = None) -> Path:
    """One line per labelled series, `y * y_scale` over `x`."""
    fig, ax = plt.subplots(figsize=(8, 4))
    for label, s in series.items():
        ax.plot(s[x], y_scale * s[y], lw=0.8, label=label)
    if mark_x is not None:
        ax.axvline(mark_x, color="k", lw=0.5, ls="--")
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title)
    if len(series) > 1:
        # Beside the axes, so that it covers no curve.
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return _save(fig, path)


def paper_figures(results: Dict[str, RunResult], out_dir: Path) -> List[Path]:
    """Figs. 5-8 of the paper from the four validate-paper runs."""
    labels = {"gamma0_80kmh": "gamma = 0", "gamma0.5_80kmh": "gamma = 0.5", "gamma1_80kmh": "gamma = 1"}
    cases = {label: results[name].series for name, label in labels.items()}
    u_fsf = names.sensor_displacement(0)
    return [
        _figure({"62 km/h": results["validation_62kmh"].series}, "time_s", u_fsf, 1e3,
                "time [s]", "rail displacement [mm] (down +)",
                "Fig. 5: rail displacement at x = 65.2 m, 62 km/h, no failed fastener",
                out_dir / "fig5_rail_displacement_62kmh.png"),
        _figure(cases, names.X_FRONT, names.contact_force(1), 1e-3,
                "position of wheelset 1 [m]", "contact force [kN]",
                "Fig. 6: wheelset-1 contact force, 80 km/h, FSF at 65.2 m",
                out_dir / "fig6_contact_force_w1.png", mark_x=65.2),
        _figure(cases, "time_s", names.CARBODY_ACC, 1.0,
                "time [s]", "carbody acceleration [m/s^2] (down +)",
                "Fig. 7: carbody vertical acceleration, 80 km/h",
                out_dir / "fig7_carbody_acceleration.png"),
        _figure(cases, "time_s", u_fsf, 1e3,
                "time [s]", "rail displacement [mm] (down +)",
                "Fig. 8: rail displacement at the failed fastener (65.2 m), 80 km/h",
                out_dir / "fig8_rail_displacement_fsf.png"),
    ]


# Heatmap panels: column, scale to display units, colour-bar label.
HEATMAP_PANELS = [
    ("contact_force_max_n", 1e-3, "max contact force (all wheelsets) [kN]"),
    ("rail_u_fsf_max_m", 1e3, "max rail displacement at the failed fastener [mm]"),
    ("carbody_acc_max_m_s2", 1e3, "max |carbody acceleration| [mm/s^2]"),
]


def heatmap(df: pd.DataFrame, path: Path, columns=None, title: str = "") -> Path:
    """Heatmaps over gamma (x) and speed (y) of the given summary columns (ok runs only).
    With one speed (or one gamma) a heatmap would be one row of cells on a made-up axis:
    each panel is then the value against gamma (or speed), a line with its points."""
    panels = [p for p in HEATMAP_PANELS if columns is None or p[0] in columns]
    ok = df[df["status"] == "ok"]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.6 * len(panels), 4.8), squeeze=False)
    for ax, (col, scale, label) in zip(axes[0], panels):
        piv = ok.pivot_table(index="speed_kmh", columns="gamma", values=col, aggfunc="mean") * scale
        g = piv.columns.to_numpy(dtype=float)
        v = piv.index.to_numpy(dtype=float)
        if len(g) == 1 or len(v) == 1:
            _profile(ax, piv, g, v, label)
            continue
        im = ax.pcolormesh(_edges(g), _edges(v), piv.to_numpy(), shading="flat", cmap="viridis")
        fig.colorbar(im, ax=ax, label=label)
        if piv.size <= 120:
            for iy, vy in enumerate(v):
                for ix, gx in enumerate(g):
                    z = piv.to_numpy()[iy, ix]
                    if np.isfinite(z):
                        ax.text(gx, vy, f"{z:.3g}", ha="center", va="center", fontsize=7,
                                color=label_colour(im.cmap(im.norm(z))))
        ax.set(xlabel="gamma of the failed fastener", ylabel="speed [km/h]")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


GAMMA_LIMITS = (-0.05, 1.05)  # gamma's range, 0 .. 1, with a margin


def _profile(ax, piv: pd.DataFrame, g: np.ndarray, v: np.ndarray, label: str) -> None:
    """One panel of a grid with one speed or one gamma: the value against the other input
    (against gamma when both are single), limits from the data (gamma: 0 .. 1)."""
    if len(v) == 1:  # one speed: against gamma
        x, y = g, piv.to_numpy()[0, :]
        ax.set(xlabel="gamma of the failed fastener", xlim=GAMMA_LIMITS,
               title=f"at {v[0]:g} km/h")
    else:  # one gamma: against speed
        x, y = v, piv.to_numpy()[:, 0]
        ax.set(xlabel="speed [km/h]", title=f"gamma {g[0]:g}")
    ax.plot(x, y, "o-", color="tab:blue")
    ax.set_ylabel(label)
    finite = y[np.isfinite(y)]
    if len(finite) and np.ptp(finite) == 0:  # one value: +-5 % around it, not +-0.1 %
        c = finite[0]
        half = 0.05 * abs(c) if c != 0 else 1.0
        ax.set_ylim(c - half, c + half)
    ax.grid(alpha=0.3)


def label_colour(rgba) -> str:
    """Black on light cells (the yellow end of viridis), white on dark ones: the colour of
    higher contrast by relative luminance (WCAG)."""
    lin = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in rgba[:3]]
    lum = 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]
    # contrast with white (1.05 / (lum + 0.05)) vs with black ((lum + 0.05) / 0.05)
    return "k" if (lum + 0.05) / 0.05 > 1.05 / (lum + 0.05) else "w"


def _edges(c: np.ndarray) -> np.ndarray:
    """Cell edges around sorted centres."""
    if len(c) == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = (c[1:] + c[:-1]) / 2
    return np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])


def histograms(df: pd.DataFrame, path: Path, title: str = "") -> Path:
    """Distributions of the summary outputs over the ok runs of a Monte Carlo design."""
    ok = df[df["status"] == "ok"]
    panels = [(c, k, "max rail displacement at the sensor (--sensor-x) [mm]" if c == "rail_u_fsf_max_m" else lab)
              for c, k, lab in HEATMAP_PANELS]
    panels.append(("rail_u_under_wheel_max_m", 1e3, "max rail displacement under a wheel [mm]"))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6), squeeze=False)
    for ax, (col, scale, label) in zip(axes[0], panels):
        ax.hist(ok[col].to_numpy() * scale, bins=min(30, max(5, len(ok) // 3)))
        ax.set(xlabel=label, ylabel="runs")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


def line_map(result: dict, path: Path, zoom_m: float = 15.0, max_zooms: int = 12) -> Path:
    """The fastener map of a line (``railtwin.line_stitch``'s result): the support of every
    fastener along the line (km) with its +-2 std band, the detections marked and the cores
    of failed segments shaded; below, a zoom of +-``zoom_m`` around each detection (m; the
    first ``max_zooms``)."""
    f = pd.DataFrame(result["fasteners"])
    dets = result["detections"][:max_zooms]
    n_z = len(dets)
    cols = min(n_z, 4)
    rows = 1 + (n_z + cols - 1) // cols if n_z else 1
    fig = plt.figure(figsize=(12, 3.6 + 2.8 * (rows - 1)))
    grid = fig.add_gridspec(rows, max(cols, 1), height_ratios=[1.3] + [1.0] * (rows - 1))
    ax = fig.add_subplot(grid[0, :])

    def band(a, part, scale):
        if part.empty:
            return
        x = part["x_m"].to_numpy() * scale
        s, sd = part["support"].to_numpy(), part["support_std"].to_numpy()
        a.fill_between(x, s - 2 * sd, s + 2 * sd, color="tab:blue", alpha=0.25, lw=0,
                       label="+-2 std")
        a.plot(x, s, color="tab:blue", lw=0.7, label="support (1 = nominal)")
        hit = part[part["detected"]]
        a.plot(hit["x_m"].to_numpy() * scale, hit["support"].to_numpy(), "v", color="tab:red",
               ms=6, label="detected")
        a.axhline(1.0, color="k", lw=0.4, ls=":")
        a.grid(alpha=0.3)

    band(ax, f, 1e-3)
    for s in result["segments"]:
        if s.get("error"):
            p = s["plan"]
            ax.axvspan(p["core_from_m"] * 1e-3, p["core_to_m"] * 1e-3, color="0.8", lw=0,
                       label="failed segment")
    handles, labels = ax.get_legend_handles_labels()
    seen = dict(zip(labels, handles))
    ax.legend(seen.values(), seen.keys(), loc="lower right", bbox_to_anchor=(1.0, 1.0),
              fontsize=8, ncol=4, frameon=False)
    failed = sum(1 for s in result["segments"] if s.get("error"))
    ax.set_title(f"Fastener support along the line: {len(result['detections'])} detection(s) in "
                 f"{result['length_m'] * 1e-3:.3f} km"
                 + (f", {failed} segment(s) failed" if failed else "")
                 + (f" (zooms: the first {max_zooms})" if len(result["detections"]) > max_zooms else ""),
                 loc="left", fontsize=10)
    ax.set(xlabel="x [km]", ylabel="support [-]")
    for k, d in enumerate(dets):
        az = fig.add_subplot(grid[1 + k // cols, k % cols])
        band(az, f[(f["x_m"] >= d["x_m"] - zoom_m) & (f["x_m"] <= d["x_m"] + zoom_m)], 1.0)
        az.axvline(d["x_m"], color="tab:red", lw=0.5, ls="--")
        az.set(xlabel="x [m]", ylabel="support [-]",
               title=f"{d['x_m']:.3f} m: gamma {d['gamma']:.3f} +- {d['gamma_std']:.3f}")
        az.title.set_fontsize(9)
    fig.tight_layout()
    return _save(fig, path)
