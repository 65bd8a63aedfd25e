"""The open-loop checks of a replay: the desired motion q(t), q_dot(t), q_ddot(t) of the
spline against the path, the joint ranges, the speed, acceleration and torque limits, and
the workcell.

Each check is a function of the sampled motion that returns one
:class:`~placement.sim.report.CheckResult` (figures in SI units, the message in mm and
deg). The joint torques that ``joint_torques`` checks come from the fitness's inverse
dynamics (:func:`placement.fitness.dynamics.mj_inverse_torques`, the one source), so
that the search and the replay see the same torques.

Imports from the fitness (the collision checker), the robot and the geometry.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from placement.fitness.collision import REPLAY_STEP, CollisionChecker
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_angle, quat_to_mat
from placement.path.pose_file import given_poses
from placement.robot.kinematics import MujocoKinematics
from placement.robot.model import Robot
from placement.sim.report import CheckResult

DEG = 180.0 / math.pi
"""Degrees per radian, for the messages."""


def base_model(robot: Robot, base: Pose) -> mujoco.MjModel:
    """A copy of the robot's model (base at the identity) with gravity in the base frame,
    R_base^T g, so that the dynamics of the placed arm are computed without moving it."""
    model = copy.copy(robot.model)
    model.opt.gravity[:] = base.rot.T @ np.asarray(robot.model.opt.gravity)
    return model


def fraction_check(
    name: str,
    what: str,
    robot: Robot,
    times: np.ndarray,
    values: np.ndarray,
    limits: np.ndarray | None,
    unit: tuple[str, float],
    value_key: str,
    no_limit: str = "no limit given",
) -> CheckResult:
    """max |value| per joint [SI], and as a fraction of the limits when given.

    Args:
        name: The check's name (``joint_speed``, ...).
        what: The quantity in the message (``q_dot``).
        robot: The arm (joint names).
        times: Sample times [s] (M,).
        values: The quantity at the samples (M, n).
        limits: Per-joint limits (n,), or None; inf where a joint has none.
        unit: The message's unit and its factor from SI (``("deg/s", 180 / pi)``).
        value_key: The figure holding max |value| per joint.
        no_limit: What the message says when no limit is given (the check passes).
    """
    absval = np.abs(values)
    peak = absval.max(axis=0)
    at = times[absval.argmax(axis=0)]
    label, scale = unit
    names = robot.joint_names
    figures: dict[str, Any] = {value_key: peak, "t_at_max": at, "limits": limits}
    if limits is None or not np.any(np.isfinite(limits)):
        j = int(np.argmax(peak))
        figures |= {"fraction": None, "max_fraction": None, "worst_joint": names[j]}
        return CheckResult(
            name,
            True,
            figures,
            f"max |{what}| {peak[j] * scale:.4g} {label} ({names[j]} at t={at[j]:.3f} s); "
            + no_limit,
        )
    frac = np.where(np.isfinite(limits), peak / limits, 0.0)
    j = int(np.argmax(frac))
    passed = bool(frac[j] <= 1.0)
    figures |= {"fraction": frac, "max_fraction": float(frac[j]), "worst_joint": names[j]}
    message = (
        f"max {100 * frac[j]:.1f} % of the limit ({names[j]}: {peak[j] * scale:.4g} of "
        f"{limits[j] * scale:.4g} {label} at t={at[j]:.3f} s)"
    )
    return CheckResult(name, passed, figures, message)


def _given_pose_deviation(
    scene: Problem, kin: MujocoKinematics, base: Pose, traj: Any
) -> dict[str, Any] | None:
    """The TCP against the poses of the scene's pose file (at their arc lengths), or None
    for a path that is not from a pose file (:func:`placement.path.pose_file.given_poses`)."""
    g = given_poses(scene.path)
    if g is None or traj is None:
        return None
    q = traj.at_time(np.asarray(scene.speed_law.time(g.s, scene.path.length)))[0]
    actual = kin.forward(q, base)
    dp = np.linalg.norm(actual.pos - g.positions, axis=-1)
    do = np.zeros(len(dp)) if g.quats is None else mat_angle(quat_to_mat(g.quats), actual.rot)
    ip, io = int(np.argmax(dp)), int(np.argmax(do))
    return {
        "file": str(g.file),
        "poses": len(dp),
        "max_position_deviation": float(dp[ip]),
        "row_max_position_deviation": int(g.rows[ip]),
        "max_orientation_deviation": float(do[io]),
        "row_max_orientation_deviation": int(g.rows[io]),
    }


def path_deviation(
    scene: Problem,
    kin: MujocoKinematics,
    base: Pose,
    times: np.ndarray,
    q: np.ndarray,
    traj: Any = None,
) -> CheckResult:
    """The TCP by forward kinematics (the base at its pose) against X_d(s(t)): max position
    distance and geodesic orientation angle against the scene's tolerance; for a path from
    a pose file, also at the file's poses (``traj`` evaluated there)."""
    s = scene.speed_law.arc_length(times, scene.path.length)
    actual = kin.forward(q, base)
    pos, quat = scene.path.pose(s)
    desired = Pose.from_quat(pos, quat)
    dp = np.linalg.norm(actual.pos - desired.pos, axis=-1)
    do = mat_angle(desired.rot, actual.rot)
    ip, io = int(np.argmax(dp)), int(np.argmax(do))
    tol = scene.tolerance
    passed = bool(dp[ip] <= tol.position and do[io] <= tol.orientation)
    figures = {
        "max_position_deviation": float(dp[ip]),
        "t_max_position_deviation": float(times[ip]),
        "max_orientation_deviation": float(do[io]),
        "t_max_orientation_deviation": float(times[io]),
        "position_tolerance": tol.position,
        "orientation_tolerance": tol.orientation,
    }
    message = (
        f"max {dp[ip] * 1e3:.4f} mm of {tol.position * 1e3:g} mm (t={times[ip]:.3f} s), "
        f"{DEG * do[io]:.4f} deg of {DEG * tol.orientation:g} deg (t={times[io]:.3f} s)"
    )
    given = _given_pose_deviation(scene, kin, base, traj)
    if given is not None:
        figures["given_poses"] = given
        passed = bool(
            passed
            and given["max_position_deviation"] <= tol.position
            and given["max_orientation_deviation"] <= tol.orientation
        )
        message += (
            f"; at the {given['poses']} poses of {Path(given['file']).name}: max "
            f"{given['max_position_deviation'] * 1e3:.4f} mm (row "
            f"{given['row_max_position_deviation']}), "
            f"{DEG * given['max_orientation_deviation']:.4f} deg (row "
            f"{given['row_max_orientation_deviation']})"
        )
    return CheckResult("path_deviation", passed, figures, message)


def joint_limits(robot: Robot, times: np.ndarray, q: np.ndarray) -> CheckResult:
    """q(t) inside the joint ranges at every sample; the smallest margin per joint."""
    margin = np.minimum(q - robot.lower, robot.upper - q)
    per_joint = margin.min(axis=0)
    j = int(np.argmax(-per_joint))
    k = int(np.argmin(margin[:, j]))
    passed = bool(per_joint[j] >= 0.0)
    names = robot.joint_names
    figures = {
        "q_min": q.min(axis=0),
        "q_max": q.max(axis=0),
        "lower": robot.lower,
        "upper": robot.upper,
        "min_margin": per_joint,
        "worst_joint": names[j],
        "t_worst": float(times[k]),
    }
    if passed:
        message = (
            f"inside the ranges; smallest margin {DEG * per_joint[j]:.2f} deg "
            f"({names[j]} at t={times[k]:.3f} s)"
        )
    else:
        message = (
            f"{names[j]} leaves its range by {-DEG * per_joint[j]:.3f} deg at t={times[k]:.3f} s"
        )
    return CheckResult("joint_limits", passed, figures, message)


def collisions(
    checker: CollisionChecker, scene: Problem, base: Pose, times: np.ndarray, q: np.ndarray
) -> CheckResult:
    """The robot against the workcell and itself at a subsample of the replay no more than
    :data:`~placement.fitness.collision.REPLAY_STEP` apart; the first contact named."""
    spacing = float(times[1] - times[0])
    stride = max(1, math.floor(REPLAY_STEP / spacing + 1e-9))
    idx = np.arange(0, len(times), stride)
    if idx[-1] != len(times) - 1:
        idx = np.append(idx, len(times) - 1)
    s = scene.speed_law.arc_length(times[idx], scene.path.length)
    contact = checker.first_contact(base, q[idx], np.atleast_1d(s))
    figures: dict[str, Any] = {
        "samples": len(idx),
        "step": stride * spacing,
        "margin": checker.options.margin,
        "contact": None,
    }
    if contact is None:
        return CheckResult(
            "collisions",
            True,
            figures,
            f"no contact at {len(idx)} samples (every {stride * spacing * 1e3:.3g} ms)",
        )
    figures["contact"] = {
        "t": contact.t,
        "s": contact.s,
        "geom1": contact.geom1,
        "geom2": contact.geom2,
        "depth": contact.depth,
    }
    return CheckResult("collisions", False, figures, f"first contact at {contact.message}")
