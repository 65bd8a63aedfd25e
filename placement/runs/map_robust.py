"""The robust value and the margin of each cell of a placement map (issue 22, item 3).

For the best candidate of every feasible cell (its yaw and IK branch, as the AMMVR map
keeps it), :func:`cell_robustness` scores installation errors within the scene's
``optimizer.robust`` tolerance (5 mm / 0.5 deg by default) by the robust search's scorer
(:class:`placement.search.tolerance.ShiftScorer`: path 1 on the candidate's branch, paths
2.. on their best branch, the part offset with a part tolerance):

- **robust**: the worst fitness (Eq. 25) over the search's ball samples at the tolerance
  (the 2k axis extremes, the seeded surface directions and inner points of
  :func:`placement.search.robust.robust_points`, here at radius 1): 0 where some sampled
  installation fails, NaN where nothing is feasible;
- **margin**: the largest step of :data:`LADDER` (multiples of the tolerance) at which
  every sample still passes, with the samples of all cells at one step in one call, a cell
  leaving the ladder at its first failing step; reported in mm of base position error
  (the yaw error is the same multiple of ``yaw_deg``). A cheaper, coarser figure than the
  adversarial :func:`placement.search.tolerance.assess` of one placement (a fixed sample
  set, a ladder instead of a bisection), for a whole grid.
"""

from __future__ import annotations

import numpy as np

from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.search.base_modes import FloorBase
from placement.search.robust import INTERIOR, SURFACE
from placement.search.tolerance import RobustTolerance, ShiftScorer, ball_points

LADDER = (0.125, 0.25, 0.5, 1.0, 2.0)
"""Multiples of the tolerance the margin is resolved to (0 below the first)."""
CELLS_PER_CALL = 64
"""Cells whose samples go to the scorer in one call."""
VALUES = ("ammvr", "robust", "margin")
"""What ``placement map --value`` draws."""


def best_candidates(
    scene: Problem, mode: FloorBase, x: np.ndarray, branch: np.ndarray
) -> tuple[Pose, np.ndarray, np.ndarray]:
    """Base poses and start configurations of the cells' best candidates.

    Args:
        scene: The scene.
        mode: Its floor mode.
        x: (u, v, yaw) of each cell's best candidate (M, 3).
        branch: Its IK branch index (M,) (-1: Newton, one branch).

    Returns:
        (bases, q_start (K, n), rows of x found (K,)): a cell whose branch no longer starts
        (it cannot happen for a map's best candidate) is left out.
    """
    c = mode.candidates(x)
    ik = scene.closed_form
    mine = np.ones(len(c.owner), bool)
    if ik is not None and len(c.owner):
        mine = ik.branch_of(c.q_start) == branch[c.owner]
    idx = np.flatnonzero(mine)
    _, first = np.unique(c.owner[idx], return_index=True)  # one candidate per cell
    idx = idx[first]
    return c.base[idx], c.q_start[idx], c.owner[idx]


def cell_robustness(
    scene: Problem,
    mode: FloorBase,
    x: np.ndarray,
    branch: np.ndarray,
    tolerance: RobustTolerance,
    *,
    margin: bool,
    seed: int = 0,
) -> tuple[np.ndarray, np.ndarray | None, int]:
    """The robust value (and the margin) of the cells' best candidates.

    Args:
        scene: The scene.
        mode: Its floor mode.
        x: (u, v, yaw) of each feasible cell's best candidate (M, 3), then its theta
            genes with a free tool axis (the mode's box).
        branch: Its IK branch index (M,).
        tolerance: The installation tolerance.
        margin: Also climb :data:`LADDER` for the margin.
        seed: Seed of the ball samples (the scene's optimizer seed).

    Returns:
        (robust value (M,), margin [multiples of the tolerance] (M,) or None, shifted
        candidates scored).
    """
    scales = tolerance.scales("planar")
    dims = tolerance.path_dims
    points = ball_points(len(scales), SURFACE[3] + 4 * dims, INTERIOR, seed, dims)
    scorer = ShiftScorer(scene, path_dims=dims)
    robust = np.zeros(len(x))
    scale = np.zeros(len(x)) if margin else None
    base, q, rows = best_candidates(scene, mode, x, branch)

    axes = mode.axes(x[rows])  # a free tool axis: each cell's best rotation

    def worst(cells: np.ndarray, s: float) -> np.ndarray:
        out = np.empty(len(cells))
        for at in range(0, len(cells), CELLS_PER_CALL):
            part = cells[at : at + CELLS_PER_CALL]
            axis = None if axes is None else tuple(None if a is None else a[part] for a in axes)
            f = scorer.ball(base[part], q[part], points, s * scales, axis)
            out[at : at + len(part)] = f.min(axis=1)
        return out

    alive = np.arange(len(rows))
    for s in LADDER if margin else (1.0,):
        if not alive.size:
            break
        w = worst(alive, s)
        if s == 1.0:
            robust[rows[alive]] = w
        alive = alive[w > 0.0]
        if scale is not None:
            scale[rows[alive]] = s
    return robust, scale, scorer.evaluations
