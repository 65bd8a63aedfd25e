"""The placement a scene states, as the replay takes it: ``q_start``, base and the nodes
of its spline, for one path or every path of a cell.

Imports from the fitness (the evaluation that derives the nodes) and the geometry.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from placement.errors import NoTrajectoryError
from placement.fitness.evaluation import evaluate, evaluate_with_base
from placement.fitness.problem import Problem
from placement.fitness.trajectory import Placed
from placement.geometry.pose import Pose

REPLAYED_FAILURES = (
    "joint_limit",
    "joint_speed",
    "joint_acceleration",
    "joint_torque",
    "collision",
)
"""Fitness verdicts that the replay checks itself (a placement rejected so is replayed)."""


def _relaxed(scene: Problem) -> Problem:
    """The scene without the checks the replay makes itself: node speeds, the limits
    between the nodes (ranges, speeds, accelerations, torques) and collisions."""
    robot = dataclasses.replace(scene.robot, speed_limits=np.full(scene.robot.n, np.inf))
    options = dataclasses.replace(scene.options, spline_limits=False)
    return dataclasses.replace(scene, robot=robot, options=options, collisions=None)


def scene_placement(scene: Problem) -> tuple[Placed, str | None]:
    """The scene's own placement and the nodes of its spline, as ``validate`` replays it.

    The nodes come from :func:`placement.fitness.evaluation.evaluate`. When the fitness rejects
    the placement, the nodes are derived again with the checks that the replay makes
    itself (speeds, the limits between the nodes, collisions) switched off, so that a
    placement rejected for any of them is still replayed and the failing check named with
    its figures. With a base pose and no branch, that picks the best IK branch feasible
    without those checks.

    Args:
        scene: A scene with a ``base:`` placement.

    Returns:
        The placement, and a one-line note when the fitness rejects it (else None).

    Raises:
        SceneError: The scene has no placement.
        NoTrajectoryError: The path cannot be approximated from this placement
            (unreachable, singular, joint limit, ...), so there is nothing to replay.
    """
    scene.require_placement("validate")
    ev = evaluate(scene, dense=False)
    if ev.feasible:
        return Placed(ev.q_start, Pose.from_quat(ev.base_pos, ev.base_quat), ev.nodes), None
    relaxed = evaluate(_relaxed(scene), dense=False)
    if not relaxed.feasible:
        raise NoTrajectoryError(f"{scene.file}: base: no trajectory to replay: {ev.reason}")
    if ev.failure is not None and ev.failure.check in REPLAYED_FAILURES:
        why = ev.reason
    else:
        why = "joint speed or collision on every IK branch"
    note = f"the fitness rejects this placement ({why}); replayed regardless"
    base = Pose.from_quat(relaxed.base_pos, relaxed.base_quat)
    return Placed(relaxed.q_start, base, relaxed.nodes), note


def scene_placements(scene: Problem) -> tuple[list[Placed], str | None]:
    """:func:`scene_placement` for every path of the scene (one base serves them all): the
    placements in path order, and a note when the fitness rejects one of them.

    Raises:
        SceneError, NoTrajectoryError: As :func:`scene_placement`, naming the path.
    """
    if not scene.other_paths:
        placed, note = scene_placement(scene)
        return [placed], note
    first, note = scene_placement(scene.paths[0])
    out, notes = [first], [note] if note else []
    for k, p in enumerate(scene.other_paths, start=2):
        ev = evaluate_with_base(p, first.base, branch=p.placement.branch, dense=False)
        if not ev.feasible:
            ev_r = evaluate_with_base(
                _relaxed(p), first.base, branch=p.placement.branch, dense=False
            )
            if not ev_r.feasible:
                raise NoTrajectoryError(
                    f"{scene.file}: path {k} ({p.label}): no trajectory to replay: {ev.reason}"
                )
            notes.append(f"path {k}: the fitness rejects it ({ev.reason}); replayed regardless")
            ev = ev_r
        out.append(Placed(ev.q_start, first.base, ev.nodes))
    return out, "; ".join(notes) or None
