"""The picture of a placement map: the best AMMVR over the floor, and why the rest fails.

:func:`plot_placement_map` draws a grid of cells (:mod:`placement.runs.placement_map` computes
it) with Matplotlib's Agg canvas (``matplotlib.figure.Figure``, no pyplot, no display):

- the feasible cells coloured by their best AMMVR, with a colour bar (``AMMVR [-]``);
- the infeasible cells as a second layer, one light colour and hatch per reason, with a
  legend giving each reason's cell count;
- the region outline, the path seen from above (its positions in plane coordinates) and
  the marked bases (the map's best cell, the scene's base, ...) with their yaw as a tick;
- axis labels in m, a title with the scene and the grid size.

The PNG is written atomically.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from placement.errors import ArgumentError, OutputError
from placement.files import atomic_path

DPI = 100
REASON_STYLE = {
    "unreachable": ("#d9d9d9", ""),
    "joint_limit": ("#fdd0a2", "//"),
    "singular": ("#c6dbef", "xx"),
    "joint_speed": ("#fcbba1", "\\\\"),
    "discontinuity": ("#dadaeb", "--"),
    "max_nodes": ("#e5f5e0", "++"),
    "collision": ("#f4a6a6", ".."),
    "outside_region": ("#ffffff", ""),
}
"""Face colour and hatch of each infeasibility reason's cells."""
MARKER_STYLE = {
    "map best": {"marker": "*", "color": "#ffd400", "markersize": 15, "mec": "k", "zorder": 5},
    "scene base": {"marker": "o", "color": "#e41a1c", "markersize": 14, "mfc": "none",
                   "mew": 2.2, "zorder": 4},
    "stored optimum": {"marker": "D", "color": "#984ea3", "markersize": 12, "mfc": "none",
                       "mew": 2.0, "zorder": 4},
}  # fmt: skip
"""Marker style by marker key (others: a black plus)."""
PATH_COLORS = ("#ff7f00", "#e7298a", "#1b9e77", "#7570b3")
"""Colours of the paths, in order."""


class Marker(NamedTuple):
    """A base marked on the map.

    Attributes:
        key: Its kind ('map best', 'scene base', 'stored optimum'), which picks the style.
        x: Position along the horizontal axis [m].
        y: Position along the vertical axis [m].
        yaw: Base yaw [rad] (drawn as a tick along the base x axis), or NaN.
        label: The legend text.
    """

    key: str
    x: float
    y: float
    yaw: float
    label: str


def _edges(c: np.ndarray) -> np.ndarray:
    """Cell edges (n + 1,) of equally spaced centres (n,) (one cell: +-0.5 of a unit)."""
    if len(c) == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    d = c[1] - c[0]
    return np.concatenate([c - 0.5 * d, [c[-1] + 0.5 * d]])


def plot_placement_map(
    out: str | Path,
    *,
    x: np.ndarray,
    y: np.ndarray,
    ammvr: np.ndarray,
    reason: np.ndarray,
    reason_names: Sequence[str],
    outline: np.ndarray | None = None,
    paths: Sequence[tuple[str, np.ndarray]] = (),
    markers: Sequence[Marker] = (),
    title: str = "",
    axis_labels: tuple[str, str] = ("x [m]", "y [m]"),
    value_label: str = "AMMVR [-]",
    size: tuple[float, float] = (7.0, 6.4),
    dpi: int = DPI,
) -> Path:
    """Draws a placement map to a PNG.

    Args:
        out: The PNG file.
        x: Cell centres along the horizontal axis (nx,) [m], equally spaced.
        y: Cell centres along the vertical axis (ny,) [m], equally spaced.
        ammvr: The value drawn per cell (ny, nx) (the best AMMVR [-] by default), NaN
            where infeasible.
        reason: Reason code per cell (ny, nx), 0 where feasible.
        reason_names: Name of each code.
        outline: The region's outline (K, 2) [m] (closed for the drawing).
        paths: The paths seen from above: (label, points (M, 2) [m]) each.
        markers: Bases to mark.
        title: The title.
        axis_labels: Labels of the two axes (with units).
        value_label: The colour bar's label: what ``ammvr`` holds (the best AMMVR, or a
            cell's robust value or margin, :mod:`placement.runs.map_robust`).
        size: Figure size [in].
        dpi: Resolution [dots per inch].

    Returns:
        The PNG file.

    Raises:
        OutputError: The file cannot be written.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    ammvr, reason = np.asarray(ammvr, float), np.asarray(reason)
    if ammvr.shape != (len(y), len(x)) or reason.shape != ammvr.shape:
        raise ArgumentError(
            "ammvr/reason",
            f"shape {ammvr.shape}, expected {(len(y), len(x))}",
            "give one value per cell, rows along y",
        )
    fig = Figure(figsize=size, layout="constrained")
    ax = fig.subplots()
    xe, ye = _edges(x), _edges(y)
    values = np.ma.masked_invalid(np.where(reason == 0, ammvr, np.nan))
    handles: list = []
    if values.count():
        lo, hi = float(values.min()), float(values.max())
        if hi <= lo:
            lo, hi = lo - 0.5 * max(abs(lo), 1e-3), hi + 0.5 * max(abs(hi), 1e-3)
        mesh = ax.pcolormesh(xe, ye, values, cmap="viridis", vmin=lo, vmax=hi, shading="flat")
        bar = fig.colorbar(mesh, ax=ax, shrink=0.9, pad=0.02)
        bar.set_label(value_label)
    for code in sorted(set(np.unique(reason).tolist()) - {0}):
        name = reason_names[code]
        face, hatch = REASON_STYLE.get(name, ("#eeeeee", "oo"))
        mask = np.ma.masked_where(reason != code, np.ones(reason.shape))
        ax.pcolor(xe, ye, mask, cmap=ListedColormap([face]), hatch=hatch or None,
                  edgecolor="none", linewidth=0.0)  # fmt: skip
        count = int(np.count_nonzero(reason == code))
        handles.append(Patch(facecolor=face, edgecolor="0.4", hatch=hatch or None,
                             label=f"{name.replace('_', ' ')} ({count})"))  # fmt: skip
    lines: list = []
    if outline is not None and len(outline):
        o = np.vstack([outline, outline[:1]])
        ax.plot(o[:, 0], o[:, 1], color="k", lw=1.2)
        lines.append(Line2D([], [], color="k", lw=1.2, label="region"))
    for i, (label, pts) in enumerate(paths):
        color = PATH_COLORS[i % len(PATH_COLORS)]
        ax.plot(pts[:, 0], pts[:, 1], color=color, lw=2.5)
        ax.plot(pts[:1, 0], pts[:1, 1], "o", color=color, ms=5)
        lines.append(Line2D([], [], color=color, lw=2.5, label=f"{label} (top view, o start)"))
    span = max(xe[-1] - xe[0], ye[-1] - ye[0])
    for m in markers:
        style = MARKER_STYLE.get(m.key, {"marker": "P", "color": "k", "markersize": 9})
        if np.isfinite(m.yaw):
            tick = 0.06 * span
            ax.plot([m.x, m.x + tick * np.cos(m.yaw)], [m.y, m.y + tick * np.sin(m.yaw)],
                    color="k", lw=1.5)  # fmt: skip
        ax.plot([m.x], [m.y], ls="none", **style)
        lines.append(Line2D([], [], ls="none", label=m.label,
                            **{k: v for k, v in style.items() if k != "zorder"}))  # fmt: skip
    pts = np.vstack([np.array([[xe[0], ye[0]], [xe[-1], ye[-1]]]), *(p for _, p in paths)])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.02 * float(np.max(hi - lo))
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")
    ax.set_xlabel(axis_labels[0])
    ax.set_ylabel(axis_labels[1])
    ax.set_title(title, fontsize=10)
    if lines:
        fig.legend(handles=lines, loc="outside lower left", fontsize=8, frameon=False)
    if handles:
        fig.legend(handles=handles, loc="outside lower right", fontsize=8, frameon=False,
                   title="infeasible: first failure of the furthest candidate",
                   title_fontsize=8, ncols=2 if len(handles) > 3 else 1)  # fmt: skip
    out = Path(out)
    try:
        with atomic_path(out, suffix=".png") as tmp:
            fig.savefig(tmp, dpi=dpi)
    except OSError as exc:
        raise OutputError(f"{out}: cannot write ({exc.strerror}); fix: check the folder") from None
    return out
