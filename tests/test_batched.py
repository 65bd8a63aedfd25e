"""The batched evaluator against the serial reference: same verdicts, AMMVR and nodes."""

from __future__ import annotations

import numpy as np
import pytest

from placement.fitness.approximation import CHECKS, free_base
from placement.fitness.batched import BatchedEvaluator
from placement.fitness.evaluation import evaluate_at
from placement.geometry.pose import Pose
from placement.geometry.rotations import rot_z
from placement.robot.kinematics import MujocoKinematics
from placement.scene.result import result_dict
from placement.scene.scene import load_scene

from conftest import SCENES, newton_copy

SCENES_BY_NAME = {p.stem: p for p in SCENES}


def _candidates(scene, count: int, seed: int):
    """A mix like a GA sees: random q_s, and perturbations of the scene's placement."""
    rng = np.random.default_rng(seed)
    robot = scene.robot
    kin = MujocoKinematics(robot)
    if scene.placement.q_start is not None:
        q = rng.uniform(robot.lower, robot.upper, (count, robot.n))
        near = count // 4
        q[:near] = np.clip(
            scene.placement.q_start + rng.normal(scale=0.05, size=(near, robot.n)),
            robot.lower,
            robot.upper,
        )
        bases = [free_base(scene.path, kin, qi) for qi in q]
        return q, Pose(np.array([b.pos for b in bases]), np.array([b.rot for b in bases]))
    # A fixed-base scene: random upright bases around the scene's, every IK branch.
    ik = scene.closed_form
    pos0 = scene.placement.pos
    rows_q, rows_pos, rows_rot = [], [], []
    start_pos, start_quat = scene.path.pose(0.0)
    start = Pose.from_quat(start_pos, start_quat)
    while len(rows_q) < count:
        b = Pose(
            pos0 + np.r_[rng.normal(scale=0.3, size=2), 0.0], rot_z(rng.uniform(-np.pi, np.pi))
        )
        qs, ok = ik.solve_all(b.inverse() @ start)
        for qi in qs[ok]:
            rows_q.append(qi)
            rows_pos.append(b.pos)
            rows_rot.append(b.rot)
    return np.array(rows_q[:count]), Pose(np.array(rows_pos[:count]), np.array(rows_rot[:count]))


@pytest.mark.parametrize(
    "count", [150, pytest.param(600, marks=pytest.mark.slow)], ids=lambda c: f"{c}_candidates"
)
@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_batched_equals_serial(path, count):
    """Batched verdicts and values equal the serial reference's (collisions and torques
    included): 150 candidates per shipped scene in the default run, 600 in the slow one."""
    scene = load_scene(path).paths[0]  # the evaluator scores one path
    q, base = _candidates(scene, count, seed=0)
    feasible = _assert_batched_is_serial(scene, q, base)
    assert feasible >= count // 75  # the mix must exercise the feasible path too


def _assert_batched_is_serial(scene, q, base, kinds: dict | None = None) -> int:
    """The batched verdicts, AMMVR (and the paper's node AMMVR), node counts and failure
    reasons are the serial reference's for every candidate; returns the feasible count
    (and counts the agreeing failure kinds in ``kinds``)."""
    batched = BatchedEvaluator(scene).evaluate(q, base)
    kin = MujocoKinematics(scene.robot)
    feasible = agree = 0
    for i in range(len(q)):
        ref = evaluate_at(scene, q[i], base[i], kinematics=kin, dense=False)
        assert batched.feasible[i] == ref.feasible, (i, ref.reason)
        assert abs(batched.fitness[i] - ref.fitness) <= 1e-9
        assert abs(batched.node_ammvr[i] - (ref.node_ammvr if ref.feasible else 0.0)) <= 1e-9
        assert (batched.reason[i] == 0) == ref.feasible
        if ref.feasible:
            feasible += 1
            assert batched.nodes[i] == len(ref.nodes)
        else:
            same = CHECKS[batched.reason[i]] == ref.failure.check
            agree += same
            if same and kinds is not None:
                kinds[ref.failure.check] = kinds.get(ref.failure.check, 0) + 1
    # The batched bisection runs breadth first, the serial one depth first: a candidate
    # with several failures may name another first, but most have one.
    assert agree >= 0.9 * (len(q) - feasible), (agree, len(q) - feasible)
    return feasible


def test_batched_equals_serial_where_accelerations_and_torques_bind():
    """The limits between the nodes: the batched Newton-Euler torques and the serial
    mj_inverse ones give the same verdicts (the UR5e with tightened limits)."""
    from test_one_verdict import candidates, tightened

    shipped = load_scene(SCENES_BY_NAME["ur5e_dispense"]).paths[0]
    kinds: dict = {}
    for accel, torque in ((0.3, 1.0), (1.0, 0.25)):  # each binding in turn
        scene = tightened(shipped, accel, torque)
        pairs = candidates(scene, 100, 4)
        q = np.array([p[0] for p in pairs])
        base = Pose(np.array([p[1].pos for p in pairs]), np.array([p[1].rot for p in pairs]))
        assert _assert_batched_is_serial(scene, q, base, kinds) >= 5
    assert kinds.get("joint_acceleration", 0) >= 10 and kinds.get("joint_torque", 0) >= 2, kinds


def test_free_base_default_matches_explicit_base():
    scene = load_scene(SCENES[0])
    q, base = _candidates(scene, 64, seed=1)
    ev = BatchedEvaluator(scene)
    np.testing.assert_array_equal(ev.evaluate(q).feasible, ev.evaluate(q, base).feasible)
    np.testing.assert_allclose(ev.evaluate(q).fitness, ev.evaluate(q, base).fitness, atol=1e-12)


def test_a_ga_run_gives_the_same_result_with_either_evaluator():
    """The search alone (no robust search, no replay): the evaluators, not the workflow."""
    from placement.api import optimize

    scene = load_scene(SCENES[0])
    runs = [
        optimize(
            scene, method="ga", population=16, generations=4, seed=2, evaluator=e,
            robust="none", validate=False,
        )
        for e in ("serial", "batched")
    ]  # fmt: skip
    serial, batched = (result_dict(r) for r in runs)
    assert serial["feasible"] and batched["feasible"]
    np.testing.assert_array_equal(serial["q_start"], batched["q_start"])
    assert abs(serial["ammvr"] - batched["ammvr"]) <= 1e-9
    np.testing.assert_allclose(serial["history"]["best"], batched["history"]["best"], atol=1e-9)
    assert serial["evaluations"] == batched["evaluations"]


def test_a_candidates_fitness_does_not_depend_on_its_batch():
    """Bit for bit: the memo and the process pool rely on it."""
    scene = load_scene(SCENES[0])
    ev = BatchedEvaluator(scene)
    q, _ = _candidates(scene, 1500, seed=3)
    whole = ev.evaluate(q).fitness
    split = np.concatenate([ev.evaluate(q[i : i + 137]).fitness for i in range(0, 1500, 137)])
    alone = np.array([ev.evaluate(q[i : i + 1]).fitness[0] for i in range(0, 1500, 25)])
    assert (whole > 0).sum() >= 20
    np.testing.assert_array_equal(whole, split)
    np.testing.assert_array_equal(whole[::25], alone)


def test_batched_newton_equals_serial_newton(tmp_path):
    """An arm with no closed form (the PUMA solved by ``ik: newton``): the batched damped
    Newton gives the serial reference's verdicts, AMMVR, node counts and reasons."""
    analytic = load_scene(SCENES_BY_NAME["pipe_weld_puma560"])
    scene = load_scene(newton_copy(SCENES_BY_NAME["pipe_weld_puma560"], tmp_path))
    assert scene.ik == "newton" and scene.closed_form is None
    q, base = _candidates(analytic, 300, seed=3)
    assert _assert_batched_is_serial(scene, q, base) >= 3
