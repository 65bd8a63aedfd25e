"""The placement map of a floor-mode scene: the best AMMVR a base gets at each point of its
region, or why nothing there is feasible.

:func:`placement_map` lays a grid of cells over the bounding box of the scene's floor
region (``optimizer.floor``, :class:`~placement.search.base_modes.FloorSpec`; the plane
coordinates u, v are world x, y for a floor mount), and scores at each cell centre every
yaw sample of the region's yaw range and every IK branch that reaches the path start within
the joint limits (:meth:`FloorBase.candidates <placement.search.base_modes.FloorBase.candidates>`),
with the collisions the scene checks. The candidates of many cells go to the batched
evaluator in one call (:class:`~placement.fitness.batched.BatchedEvaluator`, the one behind
:class:`~placement.fitness.evaluators.PopulationFitness`, which also gives each candidate's
first failure), closed-form or Newton IK alike. Collisions are screened lazily: every
candidate is scored collision-blind, and only those that can set a cell's value are then
scored with collisions (:func:`placement.runs.map_screen.score_batch`); the map is the one
of scoring every candidate with collisions.

A path with a free tool axis (``orientation: {..., free_axis: true}``, beyond the paper)
is scored at every rotation of a small grid over its ``free_axis_deg`` range
(:func:`~placement.runs.map_grid.axis_grid`: ``axis_samples`` of a full turn, 0 among
them, so a free-axis map is never below the fixed axis's), each rotation like one more
branch of that path: a cell's value is the best over yaws, branches and rotations, and the
map keeps each path's rotation of the best (``best_axis``; ``free_axis: true`` in its file).

A cell keeps its best candidate (AMMVR, yaw, branch). With several paths (a scene's
``paths:``, :attr:`Problem.other_paths`) a base's value is, as in the search, the smallest
AMMVR over the paths, each on its best branch from that base, each path scored from the
bases that passed the ones before it; the branch kept is path 1's.

A cell with no feasible candidate keeps the reason of the candidate that got furthest
(:class:`FailureRecords`): a failure on a later path beats one on an earlier path; on one
path a collision (the whole path was approximated, the motion touches something) beats a
check that failed along the path, and those rank by the arc length s where they failed (a
failure tied to no point, such as ``max_nodes``, counts as s = 0); last come the bases
where no branch starts: ``joint_limit`` when IK reaches X_d(0) outside the joint ranges,
``unreachable`` otherwise. Cells outside a polygon region are ``outside_region``. The
reason codes are the indices of :data:`REASONS` (those of
:data:`placement.fitness.approximation.CHECKS`, 'base' named 'outside_region').

The map is split by noun: the grid and its options (:mod:`placement.runs.map_grid`), the
lazy collision screen (:mod:`placement.runs.map_screen`), the result and its file
(:mod:`placement.runs.map_result`: :meth:`PlacementMap.save` writes JSON or NPZ) and the
picture (:mod:`placement.runs.map_picture`: :func:`write_map_png`); the robust value and
the margin per cell (``value='robust'`` or ``'margin'``) are :mod:`placement.runs.map_robust`'s.
This module holds the run, :func:`placement_map`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

import numpy as np

from placement.errors import ArgumentError, OptionError
from placement.fitness.evaluation import evaluate_with_base, with_axis
from placement.fitness.problem import Problem
from placement.fitness.time_optimal import TimeOptimalSpeed
from placement.path.orientation import free_axis
from placement.robot.kinematics import ChainKinematics
from placement.runs.map_grid import (
    AXIS_SAMPLES,
    CELLS,
    YAW_SAMPLES,
    axis_grid,
    cell_centres,
    check_axis_samples,
    check_map_options,
    floor_spec,
    yaw_grid,
)
from placement.runs.map_result import FEASIBLE, OUTSIDE, PlacementMap
from placement.runs.map_robust import VALUES, cell_robustness
from placement.runs.map_screen import PathScorer, score_batch
from placement.search.base_modes import FloorBase, FloorSpec
from placement.search.objectives import cycle_time_of
from placement.search.tolerance import DEFAULT, RobustTolerance

__all__ = ["placement_map"]

POSES_PER_BATCH = 1024
"""Base poses (cells x yaws) per evaluator call; their branches are scored together."""


def placement_map(
    scene: Problem,
    *,
    cells: int | Sequence[int] = CELLS,
    yaw_samples: int = YAW_SAMPLES,
    region: Sequence[float] | None = None,
    floor: FloorSpec | None = None,
    progress: Callable[[int, int], None] | None = None,
    value: str = "ammvr",
    tolerance: RobustTolerance | None = None,
    axis_samples: int = AXIS_SAMPLES,
) -> PlacementMap:
    """The best AMMVR (or the reason nothing is feasible) over a grid of floor positions.

    Args:
        scene: A floor-mode scene (or a problem with ``floor``); with several paths the
            value of a base is the smallest AMMVR over them, as in the search.
        cells: Cells along both axes, N or (nx, ny), each in [1, 1000].
        yaw_samples: Yaw samples per cell over the region's yaw range, in [1, 720].
        region: A sub-box (x0, x1, y0, y1) [m] of the scene's region (default: its
            bounding box), in plane coordinates.
        floor: The plane and region (default: the scene's ``optimizer.floor``).
        progress: Called as ``progress(cells_done, cells_total)`` after each batch.
        value: What the map's picture draws: 'ammvr' (the best AMMVR), 'robust' (also the
            worst AMMVR within the installation tolerance of each cell's best candidate)
            or 'margin' (also its survivable error), :mod:`placement.runs.map_robust`.
        tolerance: The installation tolerance of 'robust' and 'margin' (default: the
            scene's ``optimizer.robust``, or 5 mm / 0.5 deg where that is none).
        axis_samples: Rotations per cell of each free tool axis, in [1, 72] (a path
            without ``free_axis`` has none).

    Returns:
        The :class:`PlacementMap`.

    Raises:
        SceneError: The scene has no floor region.
        OptionError: A bad option (named by its keyword).
        ArgumentError: ``scene``, ``floor`` or ``progress`` of a wrong type.
    """
    if not isinstance(scene, Problem):
        raise ArgumentError(
            "scene", f"expected a Scene, got {type(scene).__name__}", "give load_scene(FILE)"
        )
    if floor is not None and not isinstance(floor, FloorSpec):
        raise ArgumentError(
            "floor", f"expected a FloorSpec, got {type(floor).__name__}", "give one, or None"
        )
    if progress is not None and not callable(progress):
        raise ArgumentError(
            "progress", "must be callable or None", "give a function of (done, total)"
        )
    if value not in VALUES:
        raise OptionError("value", f"unknown {value!r}", f"use one of {', '.join(VALUES)}")
    spec = floor_spec(scene, floor)
    (nx, ny), nyaw, box = check_map_options(
        spec, cells=cells, yaw_samples=yaw_samples, region=region
    )
    naxis = check_axis_samples(axis_samples)
    spans = [free_axis(p.path.orientation) for p in scene.paths]
    grids = [None if a is None else axis_grid(a, naxis) for a in spans]
    laws = [p.path.orientation for p in scene.paths]
    own = [None if a is None else law.offset for law, a in zip(laws, spans, strict=True)]
    # the rotations relative to each path's own law (a constant over the knots)
    axes = None
    if any(g is not None for g in grids):
        axes = [
            None if g is None else g[:, None] - o[None, :] for g, o in zip(grids, own, strict=True)
        ]

    t0 = time.perf_counter()
    mode = FloorBase(scene, spec)
    chain = ChainKinematics(scene.robot)
    paths = [PathScorer(p) for p in scene.paths]
    span = max(p.path.length for p in scene.paths) + 1.0
    xc, yc = cell_centres(box, nx, ny)
    yaws = yaw_grid(spec, nyaw)
    gx, gy = np.meshgrid(xc, yc)  # (ny, nx), row-major cells: k = iy * nx + ix
    centres = np.column_stack([gx.ravel(), gy.ravel()])
    ncell = len(centres)
    ammvr = np.full(ncell, np.nan)
    best_yaw = np.full(ncell, np.nan)
    best_branch = np.full(ncell, -1)
    reason = np.full(ncell, OUTSIDE)
    failed_path = np.full(ncell, -1)
    best_axis = None if axes is None else np.full((ncell, len(scene.paths)), np.nan)
    inside = np.flatnonzero(mode.inside(np.column_stack([centres, np.zeros(ncell)])))
    total = screened = 0
    per_batch = max(1, POSES_PER_BATCH // nyaw)
    for start in range(0, len(inside), per_batch):
        cell = inside[start : start + per_batch]
        x = np.column_stack([np.repeat(centres[cell], nyaw, axis=0), np.tile(yaws, len(cell))])
        b = score_batch(paths, mode.row_bases(x), nyaw, chain, span, axes)
        total += b.candidates
        screened += b.screened
        good = b.reason == FEASIBLE
        ammvr[cell] = b.value
        best_yaw[cell[good]] = yaws[b.pose[good] % nyaw]
        best_branch[cell] = b.branch
        reason[cell] = b.reason
        failed_path[cell] = b.path
        if best_axis is not None and b.axis is not None:  # back to absolute rotations
            best_axis[cell] = b.axis + np.array([np.nan if o is None else o[0] for o in own])
        if progress is not None:
            progress(min(start + per_batch, len(inside)), len(inside))
    pos, _ = mode.poses(np.column_stack([centres, np.zeros(ncell)]))
    shape = (ny, nx)
    robust = margin = tol = None
    if value != "ammvr":  # the installation tolerance of each cell's best candidate
        cfg = getattr(scene, "optimizer", None)
        tol = tolerance or (cfg.robust_tolerance if cfg is not None else None) or DEFAULT
        good = np.flatnonzero(reason == FEASIBLE)
        x = np.column_stack([centres[good], best_yaw[good]])
        if best_axis is not None:  # the theta genes of the mode: each knot at the constant
            x = np.column_stack([x, _theta_genes(mode, best_axis[good])])
        seed = cfg.seed if cfg is not None else 0
        r, m, shifted = cell_robustness(
            scene, mode, x, best_branch[good], tol, margin=value == "margin", seed=seed
        )
        total += shifted
        robust = np.full(ncell, np.nan)
        robust[good] = r
        robust = robust.reshape(shape)
        if m is not None:
            margin = np.full(ncell, np.nan)
            margin[good] = m * tol.position_mm
            margin = margin.reshape(shape)
    best_time = None  # speed: time_optimal: the best cell's traversal time (toppra)
    timed = any(isinstance(p.speed_law, TimeOptimalSpeed) for p in scene.paths)
    if timed and np.any(reason == FEASIBLE):
        k = int(np.nanargmax(ammvr))  # the best cell, as PlacementMap.best_cell
        base = mode.row_bases(np.array([[*centres[k], best_yaw[k]]]))[0]
        name = scene.branches[best_branch[k]] if best_branch[k] >= 0 and scene.branches else None
        turns = None if best_axis is None else _turns(best_axis[k], own)
        timed_scene = scene if turns is None else with_axis(scene, turns)
        ev = evaluate_with_base(timed_scene, base, branch=name, dense=False)
        best_time = cycle_time_of(timed_scene, ev)
    return PlacementMap(
        scene=scene.name,
        scene_file=str(scene.file),
        mount=spec.mount_name,
        x=xc,
        y=yc,
        yaw=yaws,
        region=box,
        polygon=None if spec.polygon is None else np.asarray(spec.polygon, dtype=float),
        ammvr=ammvr.reshape(shape),
        best_yaw=best_yaw.reshape(shape),
        best_branch=best_branch.reshape(shape),
        reason=reason.reshape(shape),
        branches=tuple(scene.branches),
        candidates=total,
        screened=screened,
        seconds=time.perf_counter() - t0,
        base_pos=pos.reshape(ny, nx, 3),
        paths=tuple(p.label for p in scene.paths),
        failed_path=failed_path.reshape(shape),
        value=value,
        robust=robust,
        margin_mm=margin,
        tolerance=None if tol is None else tol.to_dict(),
        time_optimal_time=best_time,
        free_axis=best_axis is not None,
        axis=None if best_axis is None else tuple(grids),
        best_axis=None if best_axis is None else best_axis.reshape(ny, nx, len(scene.paths)),
    )


def _turns(theta: np.ndarray, own: list[np.ndarray | None]) -> list[np.ndarray | None]:
    """Each path's knot values at its constant rotation ``theta[i]`` [rad] (None: not free)."""
    return [None if o is None else np.full(o.size, t) for t, o in zip(theta, own, strict=True)]


def _theta_genes(mode: FloorBase, theta: np.ndarray) -> np.ndarray:
    """The theta genes (M, d - 3) of the floor mode for per-path constants theta (M, P)."""
    cols = []
    for i in range(theta.shape[1]):
        x = mode.axis_of(np.zeros((1, len(mode.lower))), i)
        if x is not None:
            cols.append(np.repeat(theta[:, i : i + 1], x.shape[1], axis=1))
    return np.hstack(cols)
