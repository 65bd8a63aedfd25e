"""The result of a placement map: :class:`PlacementMap`, the grid of cells with each cell's
best AMMVR, yaw and branch or the reason nothing there is feasible, and its file (JSON or
NPZ, written atomically).

The reason codes are the indices of :data:`REASONS` (those of
:data:`placement.fitness.approximation.CHECKS`, 'base' named 'outside_region').
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from placement.errors import OptionError, OutputError
from placement.files import atomic_path, json_ready, write_text_atomic
from placement.fitness.approximation import CHECKS

REASONS: tuple[str, ...] = tuple("outside_region" if c == "base" else c for c in CHECKS)
"""Reason names by code: 0 'feasible', then the failures of the approximation's checks."""
FEASIBLE = 0
OUTSIDE = REASONS.index("outside_region")
GRID_SUFFIXES = (".json", ".npz")


@dataclass(frozen=True)
class PlacementMap:
    """The grid of a placement map. Arrays over cells are (ny, nx): row iy is y[iy].

    Attributes:
        scene: The scene's name.
        scene_file: The scene file.
        mount: The mounting plane ('floor', 'wall', 'ceiling' or 'rpy').
        x: Cell centres along the plane's u axis (nx,) [m] (world x on a floor).
        y: Cell centres along v (ny,) [m] (world y on a floor).
        yaw: The yaw samples (nyaw,) [rad].
        region: The mapped box (x0, x1, y0, y1) [m].
        polygon: The scene's region polygon (K, 2) [m], or None for a box region.
        ammvr: Best AMMVR per cell [-]; NaN where nothing is feasible.
        best_yaw: Yaw of the best candidate [rad]; NaN where nothing is feasible.
        best_branch: IK branch index of the best candidate (into ``branches``); -1 where
            nothing is feasible (or Newton IK).
        reason: Reason code per cell (index into :data:`REASONS`; 0 where feasible).
        branches: Branch names of the closed-form IK (empty for Newton).
        candidates: Candidates scored (yaws x branches that start within the limits, on
            each path from the bases that passed the paths before it).
        screened: Candidates of those screened for collisions (the lazy screen).
        seconds: Computation time [s].
        base_pos: World positions of the cell centres (ny, nx, 3) [m].
        paths: The paths' labels (one for a single-path scene).
        failed_path: Index of the path a cell's reason concerns (into ``paths``); -1 where
            feasible or outside the region.
        value: What the picture draws: 'ammvr', 'robust' or 'margin'
            (:mod:`placement.runs.map_robust`).
        robust: Worst AMMVR within the tolerance of each cell's best candidate (0: some
            installation fails; NaN where nothing is feasible), or None (not computed).
        margin_mm: The survivable base position error of each cell's best candidate [mm]
            (the yaw error the same multiple of the tolerance's), or None.
        tolerance: The installation tolerance of ``robust`` and ``margin_mm``
            (:meth:`RobustTolerance.to_dict`), or None.
        time_optimal_time: With ``speed: {type: time_optimal}``, the best cell's
            time-optimal traversal [s] (the sum over the paths), else None.
        free_axis: Whether some path's tool axis is free (the map then searched its
            rotation: each cell's value is the best over ``axis`` too).
        axis: Per path, the rotations [rad] scored at every cell (None: not free), or None.
        best_axis: Each path's rotation of the best candidate (ny, nx, paths) [rad] (NaN
            where nothing is feasible or the axis is not free), or None.
    """

    scene: str
    scene_file: str
    mount: str
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    region: tuple[float, float, float, float]
    polygon: np.ndarray | None
    ammvr: np.ndarray
    best_yaw: np.ndarray
    best_branch: np.ndarray
    reason: np.ndarray
    branches: tuple[str, ...]
    candidates: int
    screened: int
    seconds: float
    base_pos: np.ndarray
    paths: tuple[str, ...] = ()
    failed_path: np.ndarray | None = None
    value: str = "ammvr"
    robust: np.ndarray | None = None
    margin_mm: np.ndarray | None = None
    tolerance: dict[str, float] | None = None
    time_optimal_time: float | None = None
    free_axis: bool = False
    axis: tuple[np.ndarray | None, ...] | None = None
    best_axis: np.ndarray | None = None

    @property
    def drawn(self) -> np.ndarray:
        """The per-cell values the picture draws (``value``)."""
        return {"ammvr": self.ammvr, "robust": self.robust, "margin": self.margin_mm}[self.value]

    def best_robust(self) -> dict[str, Any] | None:
        """The cell whose best candidate has the largest robust value (then margin): its
        indices, centre [m], yaw [rad], AMMVR, robust value and margin [mm]; None when no
        robust value was computed or every cell's is 0."""
        if self.robust is None:
            return None
        r = np.where(self.feasible, np.nan_to_num(self.robust), -1.0)
        m = np.zeros(self.shape) if self.margin_mm is None else np.nan_to_num(self.margin_mm)
        if r.max() <= 0.0:
            return None
        iy, ix = np.unravel_index(int(np.lexsort((-m.ravel(), -r.ravel()))[0]), self.shape)
        return {
            "cell": [int(ix), int(iy)],
            "x": float(self.x[ix]),
            "y": float(self.y[iy]),
            "yaw": float(self.best_yaw[iy, ix]),
            "ammvr": float(self.ammvr[iy, ix]),
            "robust": float(self.robust[iy, ix]),
            "margin_mm": None if self.margin_mm is None else float(self.margin_mm[iy, ix]),
        }

    @property
    def shape(self) -> tuple[int, int]:
        """(ny, nx)."""
        return self.ammvr.shape

    @property
    def feasible(self) -> np.ndarray:
        """Cells with a feasible candidate (ny, nx)."""
        return self.reason == FEASIBLE

    @property
    def best_cell(self) -> tuple[int, int] | None:
        """(iy, ix) of the best cell (the first in row order among ties), or None."""
        if not self.feasible.any():
            return None
        iy, ix = np.unravel_index(int(np.nanargmax(self.ammvr)), self.shape)
        return int(iy), int(ix)

    def best(self) -> dict[str, Any] | None:
        """The best cell: its indices, centre [m], yaw [rad], branch, AMMVR and world base
        position [m]; None when no cell is feasible."""
        cell = self.best_cell
        if cell is None:
            return None
        iy, ix = cell
        b = int(self.best_branch[iy, ix])
        return {
            "cell": [ix, iy],
            "x": float(self.x[ix]),
            "y": float(self.y[iy]),
            "yaw": float(self.best_yaw[iy, ix]),
            "branch": self.branches[b] if b >= 0 and self.branches else None,
            "ammvr": float(self.ammvr[iy, ix]),
            "base_pos": self.base_pos[iy, ix].tolist(),
            "time_optimal_time": self.time_optimal_time,
            "axis_offset": None
            if self.best_axis is None
            else [None if np.isnan(t) else [float(t)] for t in self.best_axis[iy, ix]],
        }

    def counts(self) -> dict[str, int]:
        """Cells per reason (feasible included), reasons that occur only."""
        codes, n = np.unique(self.reason, return_counts=True)
        return {REASONS[int(c)]: int(k) for c, k in zip(codes, n, strict=True)}

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (SI units, angles in rad; NaN as null)."""
        return json_ready({
            "scene": self.scene,
            "scene_file": self.scene_file,
            "mount": self.mount,
            "cells": [len(self.x), len(self.y)],
            "yaw_samples": len(self.yaw),
            "region": list(self.region),
            "polygon": None if self.polygon is None else self.polygon.tolist(),
            "x": self.x,
            "y": self.y,
            "yaw": self.yaw,
            "ammvr": self.ammvr,
            "best_yaw": self.best_yaw,
            "best_branch": self.best_branch,
            "branches": list(self.branches),
            "reason": self.reason,
            "reason_names": list(REASONS),
            "reason_rule": "the candidate that got furthest: later path, then collision > "
            "failure along the path (larger s first) > start outside the joint ranges > "
            "start unreachable",
            "paths": list(self.paths),
            "failed_path": self.failed_path,
            "counts": self.counts(),
            "best": self.best(),
            "candidates": self.candidates,
            "screened": self.screened,
            "seconds": self.seconds,
            "value": self.value,
            "robust": self.robust,
            "margin_mm": self.margin_mm,
            "tolerance": self.tolerance,
            "best_robust": self.best_robust(),
            "free_axis": self.free_axis,
            "axis": None if self.axis is None else [a for a in self.axis],
            "axis_samples": None
            if self.axis is None
            else max(len(a) for a in self.axis if a is not None),
            "best_axis": self.best_axis,
        })  # fmt: skip

    def save(self, path: str | Path) -> Path:
        """Writes the grid to ``path`` (atomically): ``.json`` (:meth:`to_dict`) or ``.npz``
        (the arrays of :meth:`to_dict` under the same names, names as string arrays).

        Raises:
            OptionError: Another suffix.
            OutputError: The file cannot be written.
        """
        path = Path(path)
        suffix = path.suffix.lower()
        if suffix not in GRID_SUFFIXES:
            raise OptionError(
                "grid", f"{path}: unknown format {path.suffix!r}", "end the name in .json or .npz"
            )
        try:
            if suffix == ".json":
                write_text_atomic(path, json.dumps(self.to_dict(), indent=1, allow_nan=False))
            else:
                with atomic_path(path) as tmp, open(tmp, "wb") as fh:
                    np.savez_compressed(fh, **self._arrays())
        except OSError as exc:
            raise OutputError(
                f"{path}: cannot write ({exc.strerror}); fix: check the folder"
            ) from None
        return path

    def _arrays(self) -> dict[str, np.ndarray]:
        return {
            "x": self.x,
            "y": self.y,
            "yaw": self.yaw,
            "region": np.array(self.region),
            "ammvr": self.ammvr,
            "best_yaw": self.best_yaw,
            "best_branch": self.best_branch,
            "reason": self.reason,
            "reason_names": np.array(REASONS),
            "branches": np.array(self.branches, dtype=str),
            "base_pos": self.base_pos,
            "scene": np.array(self.scene),
            "paths": np.array(self.paths, dtype=str),
            "failed_path": self.failed_path if self.failed_path is not None else np.zeros(0),
            "value": np.array(self.value),
            "robust": self.robust if self.robust is not None else np.zeros(0),
            "margin_mm": self.margin_mm if self.margin_mm is not None else np.zeros(0),
            "free_axis": np.array(self.free_axis),
            "best_axis": self.best_axis if self.best_axis is not None else np.zeros(0),
        }
