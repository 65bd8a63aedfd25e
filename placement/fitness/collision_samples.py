"""The configurations a motion is collision-checked at: the nodes, the spline between
them and the instants ``placement validate`` replays collisions at.

:mod:`placement.fitness.collision` checks a candidate's motion at the configurations of its
full grid (:meth:`placement.fitness.collision.CollisionChecker.full_grid`): the nodes,
``samples_per_segment - 1`` points of the Hermite spline (Eq. 8-9) between each pair of
nodes (:func:`spline_samples`) and the spline at every :data:`REPLAY_STEP` of time under
the speed law (:func:`replay_arc_lengths`). :func:`spline_hull` bounds a piece of the
spline by a box of configurations, for the clearance bound of
:mod:`placement.fitness.clearance`.
"""

from __future__ import annotations

import math

import numpy as np

from placement.errors import NoTrajectoryError
from placement.fitness.approximation import hermite, hermite_segments
from placement.fitness.problem import Problem

REPLAY_DT = 0.001
"""Time step of the validation replay [s] (``placement.sim.validate.DEFAULT_DT``)."""
REPLAY_STEP = 0.005
"""Largest spacing of its collision samples [s] (``placement.sim.validate.COLLISION_STEP``)."""


def spline_samples(
    s_nodes: np.ndarray, q_nodes: np.ndarray, dq_nodes: np.ndarray, per_segment: int
) -> tuple[np.ndarray, np.ndarray]:
    """Arc lengths (M,) [m] and configurations (M, n) [rad]: every node and
    ``per_segment - 1`` interior points per segment, in order."""
    t = np.arange(per_segment) / per_segment
    s_out, q_out = [], []
    for k in range(len(s_nodes) - 1):
        q, _ = hermite(
            s_nodes[k], s_nodes[k + 1], q_nodes[k], q_nodes[k + 1], dq_nodes[k], dq_nodes[k + 1], t
        )
        s_out.append(s_nodes[k] + t * (s_nodes[k + 1] - s_nodes[k]))
        q_out.append(q)
    s_out.append(s_nodes[-1:])
    q_out.append(q_nodes[-1:])
    return np.concatenate(s_out), np.vstack(q_out)


MARKER_STEP = 0.005
"""Arc-length spacing [m] of the replay samples of a law with no timing yet (the
``time_optimal`` marker, timed per placement; its own replay checks its instants)."""


def replay_arc_lengths(scene: Problem) -> np.ndarray:
    """The arc lengths [m] of the instants ``placement validate`` checks collisions at
    (:func:`replay_times` under the scene's speed law); every :data:`MARKER_STEP` of path
    for a speed law that has no timing before a placement is given."""
    law, length = scene.speed_law, scene.path.length
    try:
        duration = float(law.duration(length))
    except NoTrajectoryError:
        return np.linspace(0.0, length, max(2, math.ceil(length / MARKER_STEP) + 1))
    return np.asarray(law.arc_length(replay_times(duration), length), dtype=float)


def replay_times(duration: float, dt: float = REPLAY_DT, step: float = REPLAY_STEP) -> np.ndarray:
    """The instants [s] at which ``placement validate`` (default ``dt``) checks collisions:
    a replay every ``dt`` from 0 to ``duration``, subsampled no more than ``step`` apart,
    the last instant always included."""
    count = max(2, math.ceil(duration / dt - 1e-9) + 1)
    times = np.linspace(0.0, duration, count)
    stride = max(1, math.floor(step / float(times[1] - times[0]) + 1e-9))
    idx = np.arange(0, count, stride)
    if idx[-1] != count - 1:
        idx = np.append(idx, count - 1)
    return times[idx]


def hermite_rows(
    h: np.ndarray, q0: np.ndarray, q1: np.ndarray, d0: np.ndarray, d1: np.ndarray, t: np.ndarray
) -> np.ndarray:
    """Eq. (8)-(9) per row: q (R, n) [rad] at fraction t (R,) of segments of length h (R,)
    [m] (:func:`placement.fitness.approximation.hermite_segments`, one fraction a row)."""
    return hermite_segments(h, q0, q1, d0, d1, np.asarray(t)[:, None])[0][:, 0]


def spline_hull(
    h: np.ndarray,
    q0: np.ndarray,
    q1: np.ndarray,
    d0: np.ndarray,
    d1: np.ndarray,
    ta: np.ndarray,
    tb: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Range (lo, hi) (R, n) [rad] of the spline between fractions ta and tb (R,) of
    segments of length h (R,) [m]: the convex hull of the Bezier points of that piece."""
    q, dqds = hermite_segments(h, q0, q1, d0, d1, np.stack([ta, tb], axis=1))
    qa, qb = q[:, 0], q[:, 1]
    third = ((tb - ta) * h / 3.0)[:, None]
    pa = qa + third * dqds[:, 0]
    pb = qb - third * dqds[:, 1]
    pad = 1e-9
    lo = np.minimum(np.minimum(qa, qb), np.minimum(pa, pb)) - pad
    hi = np.maximum(np.maximum(qa, qb), np.maximum(pa, pb)) + pad
    return lo, hi
