"""The grid of a placement map: the floor region mapped, the options that size the grid
(cells, yaw samples, a sub-box, the rotations of a free tool axis) checked up front, the
cell centres, the yaw samples and the tool-axis rotations.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from placement.checks import integer, is_integer
from placement.errors import OptionError, SceneError
from placement.fitness.problem import Problem
from placement.search.base_modes import FloorSpec

CELLS = 50
"""Default cells along each axis."""
YAW_SAMPLES = 24
"""Default yaw samples per cell."""
AXIS_SAMPLES = 4
"""Default rotations of a free tool axis per cell (a full turn: every 90 deg, 0 among
them). On the shipped arms the last joint turns about the tool axis, so a rotation is
mostly undone by it (docs/method.md): a few samples find where its range binds."""
MAX_CELLS = 1000
MAX_YAW_SAMPLES = 720
MAX_AXIS_SAMPLES = 72


def _int_option(name: str, v: Any, hi: int, example: str) -> int:
    return integer(name, v, minimum=1, maximum=hi, fix=f"e.g. {example}", error=OptionError)


def floor_spec(scene: Problem, floor: FloorSpec | None = None) -> FloorSpec:
    """The floor region to map: ``floor``, or the scene's ``optimizer.floor``.

    Raises:
        SceneError: The scene is not a floor-mode scene.
    """
    if floor is not None:
        return floor
    config = getattr(scene, "optimizer", None)
    spec = getattr(config, "floor", None)
    if spec is None:
        mode = getattr(config, "mode", "free")
        raise SceneError(
            f"{scene.file}: optimizer.floor: missing (mode {mode!r}); the map covers a floor "
            "region; fix: give optimizer: {mode: floor, floor: {height: 0.0, region: {box: "
            "{x: [lo, hi], y: [lo, hi]}}}} [m]"
        )
    return spec


def check_map_options(
    spec: FloorSpec,
    *,
    cells: int | Sequence[int] = CELLS,
    yaw_samples: int = YAW_SAMPLES,
    region: Sequence[float] | None = None,
) -> tuple[tuple[int, int], int, tuple[float, float, float, float]]:
    """Validated ``(nx, ny)``, yaw samples and the box (x0, x1, y0, y1) [m] to map.

    Raises:
        OptionError: Naming the keyword (``cells``, ``yaw_samples``, ``region``).
    """
    if is_integer(cells):
        cells = (cells, cells)
    if isinstance(cells, (str, bytes)) or not isinstance(cells, Sequence) or len(cells) != 2:
        raise OptionError("cells", f"must be N or (nx, ny), got {cells!r}", "e.g. 50 or (60, 40)")
    nx, ny = (_int_option("cells", c, MAX_CELLS, "50") for c in cells)
    nyaw = _int_option("yaw_samples", yaw_samples, MAX_YAW_SAMPLES, "24")
    (u0, u1), (v0, v1) = spec.box
    if region is None:
        return (nx, ny), nyaw, (float(u0), float(u1), float(v0), float(v1))
    try:
        box = tuple(float(r) for r in region)
    except (TypeError, ValueError):
        box = ()
    if len(box) != 4 or not all(math.isfinite(b) for b in box):
        raise OptionError(
            "region",
            f"must be 4 numbers x0 x1 y0 y1 [m], got {region!r}",
            "e.g. -0.2 0.2 -0.8 -0.4",
        )
    x0, x1, y0, y1 = box
    if not (x0 < x1 and y0 < y1):
        raise OptionError("region", f"empty box {list(box)}", "give x0 < x1 and y0 < y1 [m]")
    eps = 1e-9 * max(1.0, abs(u1 - u0), abs(v1 - v0))
    if x0 < u0 - eps or x1 > u1 + eps or y0 < v0 - eps or y1 > v1 + eps:
        raise OptionError(
            "region",
            f"{list(box)} is not within the scene's region "
            f"x [{u0:g}, {u1:g}], y [{v0:g}, {v1:g}] m",
            "give a sub-box of it",
        )
    return (nx, ny), nyaw, (x0, x1, y0, y1)


def yaw_grid(spec: FloorSpec, samples: int) -> np.ndarray:
    """Yaw samples [rad]: over a full turn ``samples`` equal steps (the end is the start);
    over a bounded range both ends included (one sample: the middle)."""
    lo, hi = spec.yaw
    if hi - lo >= 2.0 * math.pi - 1e-9:
        return lo + (hi - lo) * np.arange(samples) / samples
    if samples == 1:
        return np.array([0.5 * (lo + hi)])
    return np.linspace(lo, hi, samples)


def check_axis_samples(samples: Any) -> int:
    """Validated rotations of a free tool axis per cell.

    Raises:
        OptionError: Naming ``axis_samples``.
    """
    return _int_option("axis_samples", samples, MAX_AXIS_SAMPLES, str(AXIS_SAMPLES))


def axis_grid(span: tuple[float, float], samples: int) -> np.ndarray:
    """Rotations [rad] of a free tool axis over its range ``span`` (``free_axis_deg``),
    sorted, 0 always among them where the range holds it (the fixed axis: the map of a
    free axis is then never below the fixed axis's): over a full turn ``samples`` equal
    steps from 0; over a bounded range both ends and the steps between, and 0."""
    lo, hi = span
    if hi - lo >= 2.0 * math.pi - 1e-9:
        g = 2.0 * math.pi * np.arange(samples) / samples
        g = np.where(g >= hi, g - 2.0 * math.pi, g)  # into [lo, hi)
        g = np.where(g < lo, g + 2.0 * math.pi, g)
    else:
        g = np.array([0.5 * (lo + hi)]) if samples == 1 else np.linspace(lo, hi, samples)
        if lo <= 0.0 <= hi:
            g = np.append(g, 0.0)
    return np.unique(g)


def cell_centres(box: tuple[float, float, float, float], nx: int, ny: int):
    """Centres (nx,), (ny,) [m] of an nx x ny grid of equal cells over the box."""
    x0, x1, y0, y1 = box
    return (
        x0 + (np.arange(nx) + 0.5) * (x1 - x0) / nx,
        y0 + (np.arange(ny) + 0.5) * (y1 - y0) / ny,
    )
