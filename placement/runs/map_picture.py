"""The picture of a placement map: the scene's paths and bases in plane coordinates, the
markers (the map's best cell, the scene's base, the last stored optimum), drawn by
:func:`placement.sim.map_plot.plot_placement_map`.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from placement.fitness.problem import Problem
from placement.geometry.rotations import quat_to_mat
from placement.runs.map_grid import floor_spec
from placement.runs.map_result import REASONS, PlacementMap
from placement.scene.base_record import base_record, last_optimum
from placement.search.base_modes import FloorSpec
from placement.sim.map_plot import Marker, plot_placement_map


def _plane(spec: FloorSpec, points: np.ndarray) -> np.ndarray:
    """World points (M, 3) in plane coordinates (u, v) (M, 2)."""
    local = (np.asarray(points, float) - np.array([0.0, 0.0, spec.height])) @ spec.mount
    return local[:, :2]


def _yaw_of(spec: FloorSpec, quat: np.ndarray) -> float:
    """Yaw [rad] about the plane normal of a base orientation (w, x, y, z)."""
    r = spec.mount.T @ quat_to_mat(np.asarray(quat, float) / np.linalg.norm(quat))
    return float(math.atan2(r[1, 0], r[0, 0]))


def map_markers(scene: Problem, pmap: PlacementMap, spec: FloorSpec) -> list[Marker]:
    """The bases the picture marks: the map's best cell, the scene's base (and the last
    optimum of its history when the base was not written by ``placement optimize``)."""
    out = []
    best = pmap.best()
    if best is not None:
        out.append(Marker(
            "map best", best["x"], best["y"], best["yaw"], f"map best (AMMVR {best['ammvr']:.4f})"
        ))  # fmt: skip
    p = scene.placement
    if p.pos is not None:
        (u, v), yaw = _plane(spec, p.pos[None])[0], _yaw_of(spec, p.quat)
        record = base_record(scene)
        stored = None if record is None else record.ammvr
        what = "scene base"
        if stored is not None:
            what += f" ({record.method or 'optimize'}, AMMVR {stored:.4f})"
        out.append(Marker("scene base", float(u), float(v), yaw, what))
        last = last_optimum(scene) if stored is None else None
        if last is not None:
            (u, v), yaw = _plane(spec, last.pos[None])[0], _yaw_of(spec, last.quat)
            label = f"stored optimum (AMMVR {last.ammvr:.4f})"
            out.append(Marker("stored optimum", float(u), float(v), yaw, label))
    return out


def write_map_png(
    scene: Problem, pmap: PlacementMap, out: str | Path, *, floor: FloorSpec | None = None
) -> Path:
    """Draws the map (:func:`placement.sim.map_plot.plot_placement_map`) to a PNG.

    Args:
        scene: The scene the map was made of (its path and bases are drawn).
        pmap: The map.
        out: The PNG file.
        floor: The floor region (default: the scene's).
    """
    spec = floor_spec(scene, floor)
    paths = []
    for p in scene.paths:
        s = np.linspace(0.0, p.path.length, 400)
        label = "path" if len(scene.paths) == 1 else f"path {p.label}"
        paths.append((label, _plane(spec, p.path.pose(s)[0])))
    floor_mount = spec.mount_name == "floor"
    what = "AMMVR" if len(paths) == 1 else f"(smallest of {len(paths)} paths) AMMVR"
    label = "AMMVR [-]"
    if pmap.value != "ammvr":  # the best candidate's robustness (map_robust)
        t = pmap.tolerance or {}
        within = f"{t.get('position_mm', 0):g} mm / {t.get('yaw_deg', 0):g} deg"
        if t.get("path_tolerance_mm"):
            within += f" / {t['path_tolerance_mm']:g} mm part"
        if pmap.value == "robust":
            what = f"{what}'s worst within {within}"
            label = f"worst AMMVR within {within} [-]"
        else:
            what = f"{what}'s survivable error (of {within})"
            label = "survivable base error [mm]"
    outline = (
        np.asarray(spec.polygon, float)
        if spec.polygon is not None
        else np.array([[a, b] for a, b in _box_corners(spec.box)])
    )
    return plot_placement_map(
        out,
        x=pmap.x,
        y=pmap.y,
        ammvr=pmap.drawn,
        reason=pmap.reason,
        value_label=label,
        reason_names=REASONS,
        outline=outline,
        paths=paths,
        markers=map_markers(scene, pmap, spec),
        title=f"{pmap.scene}: {len(pmap.x)} x {len(pmap.y)} cells\nbest {what} over "
        f"{len(pmap.yaw)} yaws x IK branches",
        axis_labels=("x [m]", "y [m]") if floor_mount else ("u [m]", "v [m]"),
    )


def _box_corners(box) -> list[tuple[float, float]]:
    (u0, u1), (v0, v1) = box
    return [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
