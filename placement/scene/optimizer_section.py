"""The ``optimizer:`` section of a scene file, read into the search's settings.

The keys and their meaning are those of :class:`placement.search.optimize.OptimizerConfig`
(its defaults stand for every key left out); ``constraints`` (free mode) and ``floor``
(floor mode) are read into :class:`~placement.search.base_modes.FreeConstraints` and
:class:`~placement.search.base_modes.FloorSpec`. A count may be written as a float with an
integer value (``samples: 2e4``, a float in YAML 1.2). Errors name ``optimizer.<field>``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from placement.errors import SceneError
from placement.geometry.rotations import euler_to_mat
from placement.scene.fields import Fields, all_numbers, as_integer, boolean_problem, show
from placement.search.base_modes import MOUNTS, FloorSpec, FreeConstraints
from placement.search.optimize import OPTIONS, OptimizerConfig, option_problem
from placement.search.tolerance import RobustTolerance

SECTION_KEYS = {*OPTIONS, "constraints", "floor", "robust"}


def section(file: Path, prefix: str, data: Any, allowed: set[str]) -> Fields:
    """A reader of one mapping of the ``optimizer:`` section; errors name its fields."""
    return Fields(file, prefix, data, allowed, error=SceneError)


def optimizer_from_dict(data: Any, file: Path) -> OptimizerConfig:
    """The validated ``optimizer:`` section (None or empty: every default).

    Raises:
        SceneError: One line naming ``optimizer.<field>`` and the fix.
    """
    sec = section(file, "optimizer", data if data is not None else {}, SECTION_KEYS)
    values: dict[str, Any] = {}
    for key, v in sec.data.items():
        if key in ("constraints", "floor", "robust"):
            continue
        bad = option_problem(key, v)
        if bad and option_problem(key, as_integer(v)) is None:
            v, bad = as_integer(v), None  # 1e3: YAML 1.2 reads a float, the setting is a count
        if bad and bad[0].startswith("must be true or false"):
            bad = boolean_problem(v)  # yes / no are text in YAML 1.2: say which to write
        if bad:
            sec.fail(key, *bad)
        values[key] = float(v) if key in ("min_distance", "local_sigma") else v
    values["constraints"] = parse_constraints(file, sec.data.get("constraints"))
    if "robust" in sec.data:
        values["robust"] = parse_robust(file, sec.data["robust"])
    if values.get("mode") == "floor" or "floor" in sec.data:
        values["floor"] = parse_floor(file, sec.data.get("floor"))
    return OptimizerConfig(**values)


def parse_constraints(file: Path, data: Any) -> FreeConstraints:
    """Reads ``optimizer.constraints`` (free mode)."""
    if data is None:
        return FreeConstraints()
    sec = section(file, "optimizer.constraints", data, {"base_z", "max_tilt", "max_tilt_deg"})
    base_z = sec.interval("base_z") if "base_z" in sec.data else None
    tilt = sec.angle("max_tilt")
    if tilt is not None and not 0.0 <= tilt <= np.pi:
        sec.fail(sec.one_of("max_tilt", "max_tilt_deg"), "must be in [0, 180] deg", "e.g. 20")
    return FreeConstraints(base_z, tilt)


def parse_robust(file: Path, data: Any) -> RobustTolerance | str | None:
    """Reads ``optimizer.robust``: ``auto`` (the default: 5 mm / 0.5 deg in floor mode,
    none in free mode), ``none`` (or null, false: the nominal search) or
    ``{position_mm: 5, yaw_deg: 0.5, path_tolerance_mm: 1}`` (keys left out: 0, not searched
    over; ``path_tolerance_mm``: the part's offset on its fixture)."""
    if data is None or data is False or (isinstance(data, str) and data.lower() == "none"):
        return None
    if data == "auto":
        return data
    if not isinstance(data, dict):
        raise SceneError(
            f"{file}: optimizer.robust: must be auto, none or a mapping, got {show(data)}; "
            "fix: write robust: {position_mm: 5, yaw_deg: 0.5}, robust: auto or robust: none"
        )
    keys = {"position_mm", "yaw_deg", "path_tolerance_mm"}
    sec = section(file, "optimizer.robust", data, keys)
    pos = sec.number("position_mm", 0.0, minimum=0.0, fix="give a base error >= 0 [mm], e.g. 5")
    yaw = sec.number("yaw_deg", 0.0, minimum=0.0, fix="give an angle error >= 0 [deg], e.g. 0.5")
    part = sec.number(
        "path_tolerance_mm", 0.0, minimum=0.0, fix="give a part offset >= 0 [mm], e.g. 1"
    )
    if pos == 0.0 and yaw == 0.0 and part == 0.0:
        sec.fail(
            "position_mm",
            "yaw_deg and path_tolerance_mm are all 0",
            "give one > 0, or write robust: none",
        )
    return RobustTolerance(pos, yaw, part)


def parse_floor(file: Path, data: Any) -> FloorSpec:
    """Reads ``optimizer.floor`` (floor mode)."""
    if data is None:
        raise SceneError(
            f"{file}: optimizer.floor: missing for mode floor; fix: add floor: "
            "{height: 0.0, region: {box: {x: [lo, hi], y: [lo, hi]}}} [m]"
        )
    allowed = {"height", "mount", "mount_rpy", "mount_rpy_deg", "region", "yaw", "yaw_deg"}
    sec = section(file, "optimizer.floor", data, allowed)
    height = sec.number("height") if "height" in sec.data else 0.0
    rpy_key = sec.one_of("mount_rpy", "mount_rpy_deg")
    if "mount" in sec.data and rpy_key:
        sec.fail(rpy_key, "given together with 'mount'", "keep one")
    rpy = sec.angles("mount_rpy", 3)
    if rpy is not None:
        mount, name = euler_to_mat(rpy, "xyz"), "rpy"
    else:
        name = sec.data.get("mount", "floor")
        if not isinstance(name, str) or name not in MOUNTS:
            sec.fail("mount", f"unknown mount {name!r}", f"use one of {sorted(MOUNTS)}")
        mount = MOUNTS[name]
    yaw = sec.angle_interval("yaw") or (-np.pi, np.pi)
    if "region" not in sec.data:
        sec.fail("region", "missing", "give region: {box: {x: [lo, hi], y: [lo, hi]}} [m]")
    reg = section(file, "optimizer.floor.region", sec.data["region"], {"box", "polygon"})
    if reg.one_of("box", "polygon") is None:
        reg.fail("box", "missing", "give box: {x: [lo, hi], y: [lo, hi]} or polygon: [[x, y], ...]")
    polygon = None
    if "box" in reg.data:
        bx = section(file, "optimizer.floor.region.box", reg.data["box"], {"x", "y"})
        for k in ("x", "y"):
            if k not in bx.data:
                bx.fail(k, "missing", f"give {k}: [lo, hi] [m]")
        box = (bx.interval("x"), bx.interval("y"))
    else:
        polygon = _polygon(reg, reg.data["polygon"])
        box = tuple((float(polygon[:, i].min()), float(polygon[:, i].max())) for i in (0, 1))
    return FloorSpec(height, np.asarray(mount, dtype=float), name, box, polygon, yaw)


def _polygon(reg: Fields, v: Any) -> np.ndarray:
    if not (all_numbers(v) and isinstance(v, list) and len(v) >= 3):
        reg.fail(
            "polygon",
            f"must be a list of >= 3 [x, y] points, got {show(v)}",
            "e.g. [[0, 0], [1, 0], [0, 1]] [m]",
        )
    poly = reg.array("polygon", (-1, 2))  # finite numbers of realistic size, shape (n, 2)
    if np.linalg.matrix_rank(poly - poly[0], tol=1e-12) < 2:
        reg.fail("polygon", "has zero area", "give at least 3 points not on one line")
    crossing = crossing_edges(poly)
    if crossing is not None:
        i, j = crossing
        reg.fail(
            "polygon",
            f"edges {i} and {j} cross (edge k joins point k to point k+1, the last closes "
            "it): the outline is not a simple polygon",
            "list the corners in order around the region (clockwise or counter-clockwise)",
        )
    x, y = poly[:, 0], poly[:, 1]
    if abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) < 1e-12:
        reg.fail("polygon", "has zero area", "give at least 3 points not on one line")
    return poly


def _orient(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> float:
    """Twice the signed area of the triangle a, b, c (> 0: counter-clockwise)."""
    return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))


def _segments_meet(p: np.ndarray, q: np.ndarray, r: np.ndarray, s: np.ndarray) -> bool:
    """Whether the closed segments pq and rs share a point (touching counts)."""
    d1, d2 = _orient(r, s, p), _orient(r, s, q)
    d3, d4 = _orient(p, q, r), _orient(p, q, s)
    if ((d1 > 0) != (d2 > 0)) and d1 != 0 and d2 != 0 and (d3 > 0) != (d4 > 0) and d3 and d4:
        return True

    def on(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: float) -> bool:  # c on ab
        return (
            d == 0
            and min(a[0], b[0]) <= c[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= c[1] <= max(a[1], b[1])
        )

    return on(r, s, p, d1) or on(r, s, q, d2) or on(p, q, r, d3) or on(p, q, s, d4)


def crossing_edges(poly: np.ndarray) -> tuple[int, int] | None:
    """The first two edges of a closed polygon that cross or touch, or None (simple).

    Edge k (1-based) joins point k to point k+1; edge n closes the outline. Neighbouring
    edges share a corner and are not compared, unless they fold back on each other.

    Args:
        poly: The corners (n, 2) [m].

    Returns:
        The 1-based numbers (i, j), i < j, of the first crossing pair; None when none do.
    """
    n = len(poly)
    edges = [(poly[k], poly[(k + 1) % n]) for k in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            p, q = edges[i]
            r, s = edges[j]
            if j == i + 1 or (i == 0 and j == n - 1):  # neighbours: only a fold-back counts
                shared, far_i, far_j = (q, p, s) if j == i + 1 else (p, q, r)
                if (
                    _orient(shared, far_i, far_j) == 0
                    and np.dot(far_i - shared, far_j - shared) > 0
                ):
                    return i + 1, j + 1
                continue
            if _segments_meet(p, q, r, s):
                return i + 1, j + 1
    return None
