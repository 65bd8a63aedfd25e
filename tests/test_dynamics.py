"""The limits between the nodes (placement.fitness.dynamics): exact kinematic extremes on
the timed spline, and the vectorized inverse dynamics held to mj_inverse."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from placement.fitness.dynamics import (
    InverseDynamics,
    SplineLimits,
    Splines,
    base_gravity,
    check_splines,
    check_torques,
    mj_inverse_torques,
)
from placement.fitness.evaluation import evaluate
from placement.fitness.trajectory import SplineTrajectory
from placement.geometry.rotations import quat_to_mat
from placement.path.speed_law import ConstantSpeed, Trapezoidal
from placement.scene.scene import load_scene

from conftest import SCENES

ARMS = {p.stem: p for p in SCENES if p.stem != "cut_two_holes_puma560"}  # 4 distinct arms


@pytest.mark.parametrize("name", sorted(ARMS))
def test_newton_euler_equals_mj_inverse(name):
    robot = load_scene(ARMS[name]).robot
    rng = np.random.default_rng(0)
    m = 300
    q = rng.uniform(robot.lower, robot.upper, (m, robot.n))
    qd, qdd = rng.normal(size=(m, robot.n)), 5.0 * rng.normal(size=(m, robot.n))
    quat = rng.normal(size=(m, 4))
    gravity = base_gravity(robot, quat_to_mat(quat / np.linalg.norm(quat, axis=1, keepdims=True)))
    dyn = InverseDynamics(robot)
    assert dyn.supported
    ref = mj_inverse_torques(robot, q, qd, qdd, gravity)
    got = dyn.torques(q, qd, qdd, gravity)
    scale = np.abs(ref).max(axis=0)
    assert np.all(scale > 0)
    np.testing.assert_allclose(got / scale, ref / scale, atol=1e-9)


@pytest.mark.parametrize("law", [ConstantSpeed(duration=6.0), Trapezoidal(6.0, 0.3),
                                 Trapezoidal(6.0, 0.5)], ids=repr)  # fmt: skip
def test_speed_law_acceleration_is_the_derivative_of_the_speed(law):
    length = 0.8
    t = np.linspace(0.01, 5.99, 400)
    s = law.arc_length(t, length)
    h = 1e-6
    v = (law.speed(law.arc_length(t + h, length), length)
         - law.speed(law.arc_length(t - h, length), length)) / (2 * h)  # fmt: skip
    away = np.all(np.abs(s[:, None] - law.breakpoints(length)[None, :]) > 1e-3, axis=1)
    assert away.sum() > 300
    np.testing.assert_allclose(law.acceleration(s, length)[away], v[away], atol=1e-5)


def _spline(law):
    scene = load_scene(ARMS["ur5e_dispense"]).paths[0]
    # The nodes alone (the limits between them are what the tests set).
    options = dataclasses.replace(scene.options, spline_limits=False)
    scene = dataclasses.replace(scene, speed_law=law, options=options, collisions=None)
    ev = evaluate(scene, dense=False)
    assert ev.feasible, ev.reason
    nodes = ev.nodes
    s = np.array([n.s for n in nodes])
    q, dq = np.array([n.q for n in nodes]), np.array([n.dq_ds for n in nodes])
    sp, _ = Splines.from_nodes(np.zeros(len(s), dtype=int), s, q, dq)
    return scene, nodes, sp


@pytest.mark.parametrize("law", [ConstantSpeed(duration=4.0), Trapezoidal(4.0, 0.25)], ids=repr)
def test_the_kinematic_extremes_are_exact(law):
    """Limits just above the dense maxima of the replay pass, just below fail: the
    analytic extremes are the spline's (accelerations, speeds)."""
    scene, nodes, sp = _spline(law)
    robot, length = scene.robot, scene.path.length
    traj = SplineTrajectory(nodes, length, law)
    t = np.linspace(0.0, traj.duration, 40001)
    _, qd, qdd = traj.at_time(t)
    vmax, amax = np.abs(qd).max(axis=0), np.abs(qdd).max(axis=0)

    def verdict(speed, accel):
        lim = SplineLimits(robot.lower, robot.upper, speed, accel, None, 1.0)
        return check_splines(sp, 1, law, length, lim)[0]

    vmax, amax = vmax + 1e-9, amax + 1e-9  # a joint that keeps still: no rounding verdict
    assert verdict(vmax * 1.001, amax * 1.001).code[0] == 0
    moving = np.nonzero(amax > 1e-6)[0]
    assert len(moving) >= 4
    for j in moving:
        tight = amax * 1.001
        tight[j] = amax[j] * 0.999
        out = verdict(vmax * 1.001, tight)
        assert out.code[0] != 0 and out.joint[0] == j
        fail = out.infeasibility(0)
        assert fail.check == "joint_acceleration"
        assert f"joint {j + 1} acceleration" in fail.message and "deg/s^2 exceeds" in fail.message
        assert amax[j] * 0.999 < fail.value <= amax[j] * 1.001
        tight = vmax * 1.001
        tight[j] = vmax[j] * 0.999
        out = verdict(tight, amax * 1.001)
        assert out.infeasibility(0).check == "joint_speed" and out.joint[0] == j


def test_a_joint_range_crossed_between_nodes_is_found():
    scene, nodes, sp = _spline(ConstantSpeed(duration=6.0))
    robot = scene.robot
    traj = SplineTrajectory(nodes, scene.path.length, scene.speed_law)
    q, _ = traj.at_s(np.linspace(0.0, scene.path.length, 40001))
    node_q = np.array([n.q for n in nodes])
    # Ranges that every node keeps but the spline leaves (the joint moving most).
    j = int(np.argmax(q.max(axis=0) - node_q.max(axis=0)))
    upper = robot.upper.copy()
    upper[j] = 0.5 * (q[:, j].max() + node_q[:, j].max())
    lim = SplineLimits(robot.lower, upper, robot.speed_limits, None, None, 1.0)
    out, _ = check_splines(sp, 1, scene.speed_law, scene.path.length, lim)
    fail = out.infeasibility(0)
    assert fail.check == "joint_limit" and fail.joint == j and fail.value > upper[j]


def test_torques_are_held_to_the_margin():
    scene, nodes, sp = _spline(ConstantSpeed(duration=6.0))
    robot = scene.robot
    gravity = np.array([0.0, 0.0, -9.81])
    seen = []

    def torques(c, q, qd, qdd):
        seen.append(len(q))
        return mj_inverse_torques(robot, q, qd, qdd, np.broadcast_to(gravity, q[:, :3].shape))

    t_check = scene.options.check_points()
    lim = SplineLimits(robot.lower, robot.upper, robot.speed_limits, None, robot.torque_limits, 1.0)

    def verdict(limits):
        out, points = check_splines(sp, 1, scene.speed_law, scene.path.length, limits)
        assert out.code[0] == 0
        check_torques(points, out, np.ones(1, dtype=bool), limits, torques, t_check)
        return out

    assert verdict(lim).code[0] == 0
    # Every segment: both ends and the middle check point, at least; far below the
    # limits (stage 1), not the other check points.
    assert len(seen) == 1 and seen[0] >= len(sp.c) * 3
    traj = SplineTrajectory(nodes, scene.path.length, scene.speed_law)
    t = np.linspace(0.0, traj.duration, 4001)
    q, qd, qdd = traj.at_time(t)
    peak = np.abs(mj_inverse_torques(robot, q, qd, qdd, np.broadcast_to(gravity, (len(t), 3))))
    tight = dataclasses.replace(lim, torque=peak.max(axis=0) * 0.99)
    seen.clear()
    fail = verdict(tight).infeasibility(0)
    assert fail.check == "joint_torque" and "N m exceeds" in fail.message
    # Near the limit, the other check points are evaluated too.
    near = dataclasses.replace(lim, torque=peak.max(axis=0) * 1.004)
    seen.clear()
    assert verdict(near).code[0] == 0 and len(seen) == 2
    assert seen[1] == len(sp.c) * (len(t_check) - 1)
