"""The arguments of :func:`placement.sim.validate.validate` and
:func:`~placement.sim.validate.validate_cell`, checked before any simulation: each bad one
raises :class:`~placement.errors.ArgumentError` naming the argument and the fix.

Imports from the fitness (the node and tolerance types) and the geometry.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np

from placement.checks import is_real
from placement.errors import ArgumentError
from placement.fitness.approximation import Tolerance
from placement.fitness.evaluation import NodeReport
from placement.fitness.problem import Problem
from placement.fitness.trajectory import nodes_from_dicts
from placement.geometry.pose import Pose, check_single_pose

MAX_DT = 0.01
"""Largest replay time step accepted [s]."""
TRACKING_FACTOR = 10.0
"""Default tracking tolerance: this many times the scene's tolerance ..."""
MIN_TRACKING_POSITION = 1e-3
"""... but at least 1 mm [m] ..."""
MIN_TRACKING_ORIENTATION = math.radians(0.5)
"""... and at least 0.5 deg [rad]."""
NODE_Q_TOLERANCE = 1e-6
"""Largest difference between q_start and the first node's q [rad]."""


def check_scene(scene: Any) -> Problem:
    """``scene`` is a loaded scene (a Problem)."""
    if not isinstance(scene, Problem):
        raise ArgumentError(
            "scene", f"must be a placement.fitness.problem.Problem, got {type(scene).__name__}",
            "pass a loaded scene (placement.load_scene)",
        )  # fmt: skip
    return scene


def check_unknown(options: dict[str, Any], known: str) -> None:
    if options:
        raise ArgumentError(
            ", ".join(sorted(options)), "unknown keyword argument", f"use only {known}"
        )


def check_base(base: Any) -> Pose:
    """``base`` as one finite Pose (:func:`check_single_pose`), its errors as ArgumentError."""
    try:
        check_single_pose(base)
    except (TypeError, ValueError) as exc:
        problem, _, fix = str(exc).removeprefix("base: ").partition("; fix: ")
        raise ArgumentError(
            "base", problem, fix or "pass one placement.geometry.pose.Pose"
        ) from None
    return base


def check_nodes(scene: Problem, q: np.ndarray, nodes: Any) -> list[NodeReport]:
    """The nodes as NodeReports: >= 2, n finite values each, s spanning [0, L] strictly
    increasing, the first at ``q``."""
    if isinstance(nodes, (str, bytes)) or not isinstance(nodes, Sequence):
        raise ArgumentError(
            "nodes", f"must be a sequence of nodes, got {type(nodes).__name__}",
            "pass Evaluation.nodes or a result's 'nodes' list",
        )  # fmt: skip
    try:
        reports = nodes_from_dicts(list(nodes), where="nodes")
    except ValueError as exc:
        raise ArgumentError("nodes", str(exc), "pass the nodes of one placement") from None
    n, length = scene.robot.n, scene.path.length
    if len(reports) < 2:
        raise ArgumentError(
            "nodes", f"a trajectory needs >= 2 nodes, got {len(reports)}", "pass every node"
        )
    for i, r in enumerate(reports):
        if r.q.shape != (n,) or r.dq_ds.shape != (n,):
            raise ArgumentError(f"nodes[{i}]", f"q and dq_ds must hold {n} values each", "fix it")
        if not (np.all(np.isfinite(r.q)) and np.all(np.isfinite(r.dq_ds))):
            raise ArgumentError(f"nodes[{i}]", "q or dq_ds is not finite", "fix it")
    s = np.array([r.s for r in reports])
    if np.any(np.diff(s) <= 0.0):
        raise ArgumentError("nodes", "arc lengths s must increase strictly", "sort the nodes")
    if abs(s[0]) > 1e-9 * max(length, 1.0) or abs(s[-1] - length) > 1e-6 * max(length, 1.0):
        raise ArgumentError(
            "nodes", f"span s = {s[0]:.6g}..{s[-1]:.6g} m, the path spans 0..{length:.6g} m",
            "pass the nodes of this scene's placement",
        )  # fmt: skip
    gap = float(np.max(np.abs(reports[0].q - q)))
    if gap > NODE_Q_TOLERANCE:
        raise ArgumentError(
            "q_start", f"differs from nodes[0].q by {gap:.3g} rad",
            "pass the q_start and nodes of one placement",
        )  # fmt: skip
    return reports


def check_dt(dt: Any) -> float:
    if not is_real(dt) or not 0.0 < dt <= MAX_DT:
        raise ArgumentError(
            "dt", f"must be a time step in (0, {MAX_DT:g}] s, got {dt!r}", "e.g. dt=0.001"
        )
    return float(dt)


def check_tracking(scene: Problem, tracking_tolerance: Any) -> Tolerance:
    """The closed loop's tolerance: given, or 10x the scene's (at least 1 mm, 0.5 deg)."""
    tol = scene.tolerance
    default = Tolerance(
        max(TRACKING_FACTOR * tol.position, MIN_TRACKING_POSITION),
        max(TRACKING_FACTOR * tol.orientation, MIN_TRACKING_ORIENTATION),
    )
    if tracking_tolerance is None:
        tracking = default
    elif isinstance(tracking_tolerance, Tolerance):
        tracking = tracking_tolerance
    elif isinstance(tracking_tolerance, numbers.Real) and not isinstance(tracking_tolerance, bool):
        tracking = Tolerance(float(tracking_tolerance), default.orientation)
    else:
        raise ArgumentError(
            "tracking_tolerance",
            f"must be None, a position [m] or a Tolerance, got {type(tracking_tolerance).__name__}",
            "pass e.g. tracking_tolerance=0.001",
        )
    for name, v in (("position", tracking.position), ("orientation", tracking.orientation)):
        if not (math.isfinite(v) and v > 0.0):
            raise ArgumentError(
                "tracking_tolerance", f"{name} must be > 0, got {v!r}", "pass a positive value"
            )
    return tracking


def check_q_start(scene: Problem, q_start: Any, name: str = "q_start") -> np.ndarray:
    """``q_start`` as the robot's n finite joint values [rad] (n,).

    Raises:
        ArgumentError: Named ``name``, with the value given and the fix.
    """
    n = scene.robot.n
    try:
        q = np.asarray(q_start, dtype=float)
    except (TypeError, ValueError):
        q = np.zeros(0)
    if q.shape != (n,) or not np.all(np.isfinite(q)):
        raise ArgumentError(
            name, f"must be {n} finite joint values [rad], got {q_start!r:.80}",
            "pass the placement's start configuration q_start",
        )  # fmt: skip
    return q


def check_inputs(
    scene: Any, q_start: Any, base: Any, nodes: Any, dt: Any, tracking_tolerance: Any
) -> tuple[np.ndarray, Pose, list[NodeReport], float, Tolerance]:
    """Every argument of :func:`~placement.sim.validate.validate`, checked in turn."""
    q = check_q_start(check_scene(scene), q_start)
    base = check_base(base)
    reports = check_nodes(scene, q, nodes)
    return q, base, reports, check_dt(dt), check_tracking(scene, tracking_tolerance)


def check_placements(scene: Problem, placements: Any) -> None:
    """One placement per path of ``scene``, for :func:`~placement.sim.validate.validate_cell`."""
    if isinstance(placements, (str, bytes)) or not isinstance(placements, Sequence):
        raise ArgumentError(
            "placements", f"must be a sequence of Placed, got {type(placements).__name__}",
            "pass scene_placements(scene)[0]",
        )  # fmt: skip
    if len(placements) != len(scene.paths):
        raise ArgumentError(
            "placements", f"{len(placements)} given for {len(scene.paths)} paths", "one per path"
        )
    for k, p in enumerate(placements):
        if not (isinstance(p, tuple) and len(p) == 3):
            raise ArgumentError(
                f"placements[{k}]", f"must be a Placed (q_start, base, nodes), got {p!r:.60}",
                "pass scene_placements(scene)[0]",
            )  # fmt: skip
