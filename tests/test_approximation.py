"""The trajectory approximation (Fig. 4) and the AMMVR against dense ground truth."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from placement.fitness.approximation import ApproximationOptions, Tolerance, free_base, hermite
from placement.fitness.evaluation import evaluate, evaluate_at
from placement.geometry.pose import Pose
from placement.robot.kinematics import MujocoKinematics
from placement.scene.scene import load_scene, scene_from_dict

from conftest import ROOT, SCENES

STRICT = Tolerance(1e-4, np.radians(0.001))  # the paper's second case: 0.1 mm / 0.001 deg


def _with_tolerance(scene, tol: Tolerance, **options):
    opts = dataclasses.replace(scene.options, tolerance=tol, **options)
    return dataclasses.replace(scene, options=opts)


@pytest.fixture(params=SCENES, ids=[p.stem for p in SCENES], scope="module")
def scene(request):
    return load_scene(request.param)


def test_shipped_placements_are_feasible(scene):
    ev = evaluate(scene)
    assert ev.feasible, ev.reason
    assert 2 <= len(ev.nodes) <= scene.options.max_nodes


def test_dense_deviations_stay_within_tolerance(scene):
    """Not only at the tested points: 50 samples per segment along the whole spline."""
    for tol in (scene.tolerance, STRICT):
        ev = evaluate(_with_tolerance(scene, tol))
        assert ev.feasible, ev.reason
        assert ev.max_position_deviation <= tol.position
        assert ev.max_orientation_deviation <= tol.orientation


def test_ammvr_agrees_with_the_dense_minimum_of_the_mvr(scene):
    ev = evaluate(scene)
    dense_min = ev.dense_min_mvr
    assert ev.ammvr_tolerance == scene.options.ammvr_tolerance == 0.01
    assert abs(ev.ammvr - dense_min) <= ev.ammvr_tolerance * dense_min
    assert ev.node_ammvr == min(n.mvr for n in ev.nodes)  # the paper's Eq. (23)
    assert ev.ammvr <= ev.node_ammvr
    d = ev.to_dict()
    assert (d["ammvr"], d["node_ammvr"], d["ammvr_tolerance"]) == (
        ev.ammvr,
        ev.node_ammvr,
        ev.ammvr_tolerance,
    )
    paper = evaluate(_with_tolerance(scene, scene.tolerance, ammvr_check_points=False))
    assert paper.ammvr == paper.node_ammvr == ev.node_ammvr and paper.ammvr_tolerance is None


def test_nodes_lie_on_the_path_and_carry_the_path_velocity(scene):
    ev = evaluate(scene)
    kin = MujocoKinematics(scene.robot)
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    for n in ev.nodes:
        pose, jac = kin.forward_jacobian(n.q, base)
        pos, quat = scene.path.pose(n.s)
        np.testing.assert_allclose(pose.pos, pos, atol=1e-9)
        np.testing.assert_allclose(pose.rot, Pose.from_quat(pos, quat).rot, atol=1e-9)
        np.testing.assert_allclose(jac @ n.dq_ds, scene.path.dpose_ds(n.s), atol=1e-9)
        speed = scene.speed_law.speed(n.s, scene.path.length)
        np.testing.assert_allclose(n.qdot, n.dq_ds * speed, atol=1e-12)
        assert np.all(np.abs(n.qdot) <= scene.robot.speed_limits)
        assert scene.robot.within_limits(n.q)


def test_stricter_tolerance_needs_more_nodes():
    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    loose = evaluate(scene)
    strict = evaluate(_with_tolerance(scene, STRICT))
    assert len(strict.nodes) > len(loose.nodes)


def test_hermite_matches_end_values_and_slopes():
    rng = np.random.default_rng(0)
    q0, q1, d0, d1 = rng.normal(size=(4, 6))
    q, dq = hermite(0.3, 1.1, q0, q1, d0, d1, np.array([0.0, 1.0]))
    np.testing.assert_allclose(q, [q0, q1], atol=1e-14)
    np.testing.assert_allclose(dq, [d0, d1], atol=1e-13)
    # dq/ds is the derivative of q(s) (Eq. 9 from Eq. 8).
    t, h = np.array([0.37]), 1e-6
    _qa, dqa = hermite(0.3, 1.1, q0, q1, d0, d1, t)
    qp, _ = hermite(0.3, 1.1, q0, q1, d0, d1, t + h / 0.8)
    qm, _ = hermite(0.3, 1.1, q0, q1, d0, d1, t - h / 0.8)
    np.testing.assert_allclose(dqa, (qp - qm) / (2 * h), atol=1e-7)


def _s_scene(deviation_checks: int):
    """One period of a sine in front of the real PUMA, its inflection in the middle."""
    u = np.linspace(0.0, 1.0, 17)
    waypoints = np.stack(
        [0.45 + 0.03 * np.sin(2 * np.pi * u), -0.15 + 0.3 * u, np.full_like(u, 0.25)], axis=1
    ).tolist()
    raw = {
        "robot": {"model": "../models/puma560/puma560.xml"},
        "path": {
            "curve": {"type": "spline", "waypoints": waypoints},
            "orientation": {"type": "fixed", "euler_deg": [0, 180, 0]},
        },
        "speed": {"type": "constant", "duration": 8.0},
        "tolerance": {"position_mm": 0.5, "orientation_deg": 0.5},
        "checks": {"deviation_checks": deviation_checks},
        "base": {"pos": [0, 0, 0], "quat": [1, 0, 0, 0]},
    }
    return scene_from_dict(raw, ROOT / "scenes" / "s_curve.yaml")


def test_s_curve_is_split_at_its_inflection_and_stays_within_tolerance():
    """The paper's advice (Section 5): approximate convex and concave parts separately."""
    for checks in (1, 3):
        ev = evaluate(_s_scene(deviation_checks=checks))
        assert ev.feasible, ev.reason
        length = ev.nodes[-1].s
        assert any(abs(n.s - length / 2) < 1e-6 * length for n in ev.nodes[1:-1])
        assert ev.max_position_deviation <= 0.5e-3
        assert ev.max_orientation_deviation <= np.radians(0.5)


def test_more_check_points_never_accept_a_segment_the_midpoint_rejects():
    """Extra check points only add nodes: deviation_checks=3 includes the midpoint."""
    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    mid = evaluate(
        dataclasses.replace(scene, options=dataclasses.replace(scene.options, deviation_checks=1))
    )
    three = evaluate(scene)
    assert set(np.round([n.s for n in mid.nodes], 12)) <= set(
        np.round([n.s for n in three.nodes], 12)
    )
    assert three.max_position_deviation <= scene.tolerance.position


def test_infeasible_candidates_name_the_check_and_the_joint():
    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    kin = MujocoKinematics(scene.robot)
    q = scene.placement.q_start.copy()
    # Far too fast: the joint-speed check of Eq. (16) fails first at the start node.
    fast = dataclasses.replace(scene, speed_law=type(scene.speed_law)(duration=0.05))
    ev = evaluate_at(fast, q, free_base(scene.path, kin, q), kinematics=kin)
    assert not ev.feasible and ev.failure.check == "joint_speed"
    assert "Eq. 16" in ev.reason and ev.fitness == 0.0
    # Start outside the range of joint 2: Eq. (15).
    q_bad = q.copy()
    q_bad[1] = scene.robot.upper[1] + 0.1
    ev = evaluate_at(scene, q_bad, free_base(scene.path, kin, q_bad), kinematics=kin)
    assert ev.failure.check == "joint_limit" and ev.failure.joint == 1
    # A wrist singularity at the start (q5 = 0): Eq. (14).
    q_sing = q.copy()
    q_sing[4] = 0.0
    ev = evaluate_at(scene, q_sing, free_base(scene.path, kin, q_sing), kinematics=kin)
    assert ev.failure.check == "singular"


def test_unreachable_from_a_far_base():
    scene = load_scene(ROOT / "scenes" / "pipe_weld_puma560.yaml")
    from placement.fitness.evaluation import evaluate_with_base

    far = Pose(np.array([10.0, 0.0, 0.0]), np.eye(3))
    ev = evaluate_with_base(scene, far)
    assert not ev.feasible and ev.failure.check == "unreachable"


def test_node_cap_makes_a_candidate_infeasible():
    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    capped = dataclasses.replace(scene, options=dataclasses.replace(scene.options, max_nodes=3))
    ev = evaluate(capped)
    assert not ev.feasible and ev.failure.check == "max_nodes"


def test_options_check_points():
    opts = ApproximationOptions(Tolerance(1e-3, 1e-3), deviation_checks=3)
    np.testing.assert_allclose(opts.check_points(), [0.25, 0.5, 0.75])


def test_dense_deviations_stay_within_tolerance_for_many_candidates():
    """Not just the shipped placements: 60 feasible random starts of the paper scene."""
    from placement.fitness.batched import BatchedEvaluator
    from placement.robot.kinematics import ChainKinematics

    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    kin = ChainKinematics(scene.robot)
    q = np.random.default_rng(5).uniform(scene.robot.lower, scene.robot.upper, (12000, 6))
    feasible = q[BatchedEvaluator(scene).evaluate(q).feasible][:60]
    assert len(feasible) >= 40
    # With checks.mvr_tolerance the node minimum also follows the spline's MVR minimum
    # (without it, the paper's rule, we measured up to 2.8% on these candidates); by
    # default the check points are in the AMMVR too.
    refined = dataclasses.replace(
        scene, options=dataclasses.replace(scene.options, mvr_tolerance=0.01)
    )
    checked = 0
    for qi in feasible:
        base = free_base(scene.path, kin, qi)
        ev = evaluate_at(scene, qi, base, kinematics=kin)
        assert ev.max_position_deviation <= scene.tolerance.position
        assert ev.max_orientation_deviation <= scene.tolerance.orientation
        assert abs(ev.ammvr - ev.dense_min_mvr) <= ev.ammvr_tolerance * ev.dense_min_mvr
        ev = evaluate_at(refined, qi, base, kinematics=kin)
        if not ev.feasible:  # a node added at an MVR dip may break a node check
            continue
        checked += 1
        assert ev.max_position_deviation <= scene.tolerance.position
        assert abs(ev.ammvr - ev.dense_min_mvr) <= 0.02 * ev.dense_min_mvr
    assert checked >= 30
