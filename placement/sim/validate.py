"""Validating a placement in simulation: the spline replayed, checked and servoed in MuJoCo.

:func:`validate` takes one placement (``q_start``, base pose, the nodes of its spline) and
replays the joint-space spline of the approximation (Eq. 8-9) under the scene's speed law
(:class:`placement.fitness.trajectory.SplineTrajectory`) at a fine time step ``dt``. One
:class:`CheckResult` per check, in this order (:data:`CHECKS`):

kinematic replay (every ``dt``, :mod:`placement.sim.checks`)
    ``path_deviation``: TCP pose by MuJoCo forward kinematics (the base at its pose) vs
    the desired X_d(s(t)) against the scene's tolerance. ``joint_limits``: q(t) inside the
    joint ranges. ``joint_speed``: max |q_dot| as a fraction of the speed limits.
    ``joint_acceleration``: max |q_ddot| as a fraction of the model's
    ``joint_accel_limits`` custom numeric [rad/s^2] (without it the values are reported
    and the check passes, saying that no limit is given).
``collisions``
    the robot against the scene's workcell and itself (:class:`CollisionChecker`, also
    without a ``collisions:`` section), at every replay sample no more than
    :data:`COLLISION_STEP` apart; the first contact is named (time, geom pair, depth).
``joint_torques``
    inverse dynamics (``mj_inverse``) of the desired motion on the robot's own model
    (base at the identity, gravity rotated into the base frame, constraints off) vs the
    joint torque limits (``actuatorfrcrange``).
``closed_loop``
    the tool's computed-torque controller (:mod:`placement.sim.servo`) drives the arm
    along the spline under ``mj_step`` at the model's timestep, its torque clipped to the
    limits; fails when the TCP leaves the tracking tolerance, a joint saturates, or MuJoCo
    reports a warning or a non-finite state.

:func:`validate_cell` validates every path of a multi-path scene and the moves between
them (:class:`CellReport`). The reports and their tables live in
:mod:`placement.sim.report`, the scene's own placement in :mod:`placement.sim.placements`;
this module re-exports them. Figures are SI (m, rad, s, N m); see docs/validation.md.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from placement.fitness.approximation import Tolerance
from placement.fitness.collision import REPLAY_DT, REPLAY_STEP, CollisionChecker
from placement.fitness.cycle_time import (
    ACCEL_LIMITS_NUMERIC,
    joint_accel_limits,
    spline_cycle_time,
)
from placement.fitness.dynamics import base_gravity, mj_inverse_torques
from placement.fitness.problem import Problem
from placement.fitness.trajectory import Placed, SplineTrajectory, Transition, nodes_from_dicts
from placement.geometry.pose import Pose
from placement.robot.kinematics import MujocoKinematics
from placement.sim import checks
from placement.sim.arguments import (
    MAX_DT,
    MIN_TRACKING_ORIENTATION,
    MIN_TRACKING_POSITION,
    NODE_Q_TOLERANCE,
    TRACKING_FACTOR,
    check_dt,
    check_inputs,
    check_placements,
    check_scene,
    check_unknown,
)
from placement.sim.placements import REPLAYED_FAILURES, scene_placement, scene_placements
from placement.sim.report import (
    CHECKS,
    CellReport,
    CheckResult,
    ValidationReport,
    format_cell_report,
    format_report,
)
from placement.sim.servo import closed_loop

__all__ = [
    "CHECKS",
    "COLLISION_STEP",
    "DEFAULT_DT",
    "MAX_DT",
    "MIN_TRACKING_ORIENTATION",
    "MIN_TRACKING_POSITION",
    "NODE_Q_TOLERANCE",
    "REPLAYED_FAILURES",
    "TRACKING_FACTOR",
    "CellReport",
    "CheckResult",
    "ValidationReport",
    "format_cell_report",
    "format_report",
    "scene_placement",
    "scene_placements",
    "validate",
    "validate_cell",
]

DEFAULT_DT = REPLAY_DT
"""Replay time step [s] (the fitness's :data:`~placement.fitness.collision.REPLAY_DT`)."""
COLLISION_STEP = REPLAY_STEP
"""Largest spacing of the collision samples [s] (the fitness's ``REPLAY_STEP``)."""
MOVE_STEP = math.radians(0.5)
"""Largest joint step between the collision samples of a move between paths [rad]."""


# ------------------------------------------------------------------------------ validate


def _collisions(scene: Problem, base: Pose, times: np.ndarray, q: np.ndarray) -> CheckResult:
    """The ``collisions`` check with a checker of the scene (:func:`checks.collisions`)."""
    return checks.collisions(CollisionChecker(scene), scene, base, times, q)


def _replay_checks(
    scene: Problem, base: Pose, traj: SplineTrajectory, times: np.ndarray,
    tracking: Tolerance, a_limits: np.ndarray | None,
) -> tuple[CheckResult, ...]:  # fmt: skip
    """The checks of :data:`CHECKS`, in order, on the replay sampled at ``times``."""
    robot = scene.robot
    q, qd, qdd = traj.at_time(times)
    kin = MujocoKinematics(robot)
    # The fitness's inverse dynamics (the one source): the same torques on both sides.
    tau = mj_inverse_torques(
        robot, q, qd, qdd, np.broadcast_to(base_gravity(robot, base.rot), (len(q), 3))
    )
    per_s, per_s2 = ("deg/s", checks.DEG), ("deg/s^2", checks.DEG)
    no_accel = f"no limit given (the model has no '{ACCEL_LIMITS_NUMERIC}' numeric)"
    return (
        checks.path_deviation(scene, kin, base, times, q, traj),
        checks.joint_limits(robot, times, q),
        checks.fraction_check(
            "joint_speed", "q_dot", robot, times, qd, robot.speed_limits, per_s, "max_abs_qdot"
        ),
        checks.fraction_check(
            "joint_acceleration", "q_ddot", robot, times, qdd, a_limits, per_s2,
            "max_abs_qddot", no_accel,
        ),
        _collisions(scene, base, times, q),
        checks.fraction_check(
            "joint_torques", "tau", robot, times, tau, robot.torque_limits, ("N m", 1.0),
            "max_abs_tau",
        ),
        closed_loop(scene, kin, base, traj, tracking),
    )  # fmt: skip


def validate(
    scene: Problem,
    q_start: np.ndarray,
    base: Pose,
    nodes: Sequence[Any],
    *,
    dt: float = DEFAULT_DT,
    tracking_tolerance: float | Tolerance | None = None,
    **unknown: Any,
) -> ValidationReport:
    """Replays one placement's spline trajectory and checks it in simulation.

    Args:
        scene: The scene (robot, path, speed law, tolerance, workcell).
        q_start: Start configuration q_s [rad] (n,); must equal the first node's q.
        base: Robot base pose in the world [m, rotation matrix].
        nodes: The spline's nodes sorted by s, spanning [0, L] (NodeReport objects, or
            dicts as in a result file), at least two.
        dt: Replay time step [s], in (0, 0.01]; collisions are checked at a subsample at
            most 5 ms apart; the closed loop runs at the model's own timestep.
        tracking_tolerance: Closed-loop TCP tolerance: a position [m] (the orientation
            keeps its default), a Tolerance (position [m], orientation [rad]), or None
            for 10x the scene's tolerance, at least 1 mm and 0.5 deg.
        **unknown: Refused (an ArgumentError names them).

    Returns:
        The report, one :class:`CheckResult` per name in :data:`CHECKS`.

    Raises:
        ArgumentError: A bad argument, named, before any simulation (also a ValueError
            and a TypeError).
        RobotModelError: A malformed ``joint_accel_limits`` numeric in the model.
    """
    check_unknown(unknown, "dt and tracking_tolerance")
    q_start, base, reports, dt, tracking = check_inputs(
        scene, q_start, base, nodes, dt, tracking_tolerance
    )
    robot = scene.robot
    a_limits = joint_accel_limits(robot)
    traj = SplineTrajectory(reports, scene.path.length, scene.speed_law)
    count = max(2, math.ceil(traj.duration / dt - 1e-9) + 1)
    times = np.linspace(0.0, traj.duration, count)
    return ValidationReport(
        scene=scene.name,
        scene_file=str(scene.file),
        joint_names=tuple(robot.joint_names),
        duration=float(traj.duration),
        dt=float(times[1] - times[0]),
        samples=count,
        tracking_tolerance=tracking,
        checks=_replay_checks(scene, base, traj, times, tracking, a_limits),
        cycle_time=spline_cycle_time(
            np.array([r.s for r in reports]),
            np.array([r.q for r in reports]),
            np.array([r.dq_ds for r in reports]),
            speed_limits=robot.speed_limits,
            accel_limits=a_limits,
        ),
    )


# ------------------------------------------------------------------------------ cells


def _move(first: Problem, second: Problem, base: Pose, a: Placed, b: Placed, k: int) -> CheckResult:
    """The move from the end of path k (``a``) to the start of path k + 1 (``b``): back
    off, across, approach (:class:`~placement.fitness.trajectory.Transition`)."""
    q_end = nodes_from_dicts(list(a.nodes), where="nodes")[-1].q
    move = Transition(first, second, base, q_end, b.q_start, joint_accel_limits(first.robot))
    travel = sum(float(np.abs(m.q_b - m.q_a).max()) for m in move.moves)
    steps = max(2, math.ceil(travel / MOVE_STEP) + 1)
    times = np.linspace(0.0, move.duration, steps)
    q, _, _ = move.at_time(times)
    checker = CollisionChecker(first)
    # The sample index stands in for the arc length the checker reports (a move has none).
    contact = checker.first_contact(base, q, np.arange(steps, dtype=float))
    figures: dict[str, Any] = {
        "from_path": k,
        "to_path": k + 1,
        "duration": move.duration,
        "samples": steps,
        "waypoints": [w.tolist() for w in move.waypoints],
        "contact": None,
    }
    where = f"move {k}-{k + 1} ({move.duration:.3f} s, {steps} samples)"
    if contact is None:
        return CheckResult("collisions", True, figures, f"{where}: no contact")
    t = float(times[round(contact.s)])
    figures["contact"] = {
        "t": t,
        "geom1": contact.geom1,
        "geom2": contact.geom2,
        "depth": contact.depth,
    }
    msg = (
        f"{where}: at t={t:.3f} s {contact.geom1} touches {contact.geom2} "
        f"({contact.depth * 1e3:.1f} mm deep)"
    )
    return CheckResult("collisions", False, figures, msg)


def validate_cell(
    scene: Problem,
    placements: Sequence[Placed],
    *,
    dt: float = DEFAULT_DT,
    tracking_tolerance: float | Tolerance | None = None,
    **unknown: Any,
) -> CellReport:
    """Validates every path of a multi-path scene from one base, and the moves between.

    Args:
        scene: The scene; ``scene.paths`` gives the paths, in order.
        placements: One placement per path (the same base), e.g. from
            :func:`scene_placements`.
        dt: Replay time step [s] (see :func:`validate`).
        tracking_tolerance: See :func:`validate`.
        **unknown: Refused (an ArgumentError names them).

    Raises:
        ArgumentError: The placements do not match the paths, or a bad argument (see
            :func:`validate`).
    """
    check_unknown(unknown, "dt and tracking_tolerance")
    check_placements(check_scene(scene), placements)
    check_dt(dt)
    reports = tuple(
        validate(p, pl.q_start, pl.base, pl.nodes, dt=dt, tracking_tolerance=tracking_tolerance)
        for p, pl in zip(scene.paths, placements, strict=True)
    )
    base = placements[0].base
    moves = tuple(
        _move(scene.paths[k], scene.paths[k + 1], base, placements[k], placements[k + 1], k + 1)
        for k in range(len(placements) - 1)
    )
    return CellReport(
        scene.name, str(scene.file), tuple(p.label for p in scene.paths), reports, moves
    )
