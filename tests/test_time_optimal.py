"""The time-optimal traversal (issue 17 item 1): toppra's profile as a speed law, never
slower than the constant and trapezoid profiles, its replay within the limits."""

from __future__ import annotations

import copy
import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from placement.errors import NoTrajectoryError, SceneError
from placement.fitness.cycle_time import cycle_times, joint_accel_limits
from placement.fitness.evaluation import evaluate
from placement.fitness.time_optimal import (
    TimeOptimalSpeed,
    placements_of,
    resolve,
    spline_traversal,
    time_optimal_times,
    traversal,
)
from placement.fitness.trajectory import SplineTrajectory
from placement.scene.scene import load_scene
from placement.scene.speed_section import speed_law_from_dict

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / "scenes").glob("*.yaml"))
TO_SCENE = ROOT / "tests" / "data" / "paper_time_optimal.yaml"
REPLAY_TOL = 1e-3
"""Relative excess over a limit allowed in the dense replay (the profile is checked to 1e-6
at its own points; the replay differentiates q_dot numerically over 1e-6 T)."""


def _placed(path):
    scene = load_scene(path)
    ev = evaluate(scene)
    assert ev.feasible, ev.reason
    return scene, ev, placements_of(scene, ev)


def _torques(robot, base, q, qd, qdd):
    m = copy.copy(robot.model)
    m.opt.gravity[:] = base.rot.T @ np.asarray(robot.model.opt.gravity)
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    d = mujoco.MjData(m)
    out = np.empty_like(q)
    for k in range(len(q)):
        d.qpos[robot.qpos_adr], d.qvel[robot.dof_adr], d.qacc[robot.dof_adr] = q[k], qd[k], qdd[k]
        mujoco.mj_inverse(m, d)
        out[k] = d.qfrc_inverse[robot.dof_adr]
    return out


def test_law_closed_form_is_consistent():
    law = TimeOptimalSpeed(None, [0.0, 0.5, 1.0, 2.0], [0.5, 1.0, 0.8, 0.2])
    L = 2.0
    s = np.linspace(0.0, L, 2001)
    t = law.time(s, L)
    assert np.all(np.diff(t) > 0.0)
    np.testing.assert_allclose(law.arc_length(t, L), s, atol=1e-12)
    # ds/dt by differences of s(t) equals speed(s); d(sdot)/dt equals acceleration(s).
    tt = np.linspace(0.0, law.duration(L), 40001)
    ss = law.arc_length(tt, L)
    v = np.gradient(ss, tt)
    np.testing.assert_allclose(v[1:-1], law.speed(ss, L)[1:-1], atol=2e-3)
    a = np.gradient(law.speed(ss, L), tt)
    inside = np.abs(ss[:, None] - np.array([0.5, 1.0])).min(axis=1) > 1e-2
    np.testing.assert_allclose(a[inside][1:-1], law.acceleration(ss, L)[inside][1:-1], atol=1e-3)
    # Interval times 2 h / (v_i + v_i+1).
    assert law.duration(L) == pytest.approx(2 * 0.5 / 1.5 + 2 * 0.5 / 1.8 + 2 * 1.0 / 1.0)
    assert law.scaled(2.0).duration(L) == pytest.approx(law.duration(L) / 2.0)


def test_marker_has_no_timing_and_no_speed():
    law = TimeOptimalSpeed(0.2)
    assert not law.resolved
    assert np.all(law.speed(np.array([0.0, 1.0]), 1.0) == 0.0)  # the fitness skips Eq. 16
    with pytest.raises(NoTrajectoryError, match="resolve"):
        law.duration(1.0)
    assert law.to_dict() == {"type": "time_optimal", "max_speed": 0.2}


def test_scene_mapping():
    law = speed_law_from_dict({"type": "time_optimal", "max_speed_mm_s": 250, "rest": True})
    assert isinstance(law, TimeOptimalSpeed) and law.max_speed == pytest.approx(0.25) and law.rest
    assert speed_law_from_dict(law.to_dict()).to_dict() == law.to_dict()
    for bad, word in (
        ({"type": "time_optimal", "max_speed": -1}, "max_speed"),
        ({"type": "time_optimal", "duration": 3}, "duration"),
        ({"type": "time_optimal", "rest": "yes"}, "rest"),
        ({"type": "time_optimal", "max_speed": 1, "max_speed_mm_s": 5}, "max_speed"),
    ):
        with pytest.raises(SceneError, match=word):
            speed_law_from_dict(bad, "speed")


@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_never_slower_than_constant_and_trapezoid_and_replay_within_limits(path):
    scene, ev, placed = _placed(path)
    times = cycle_times(scene, ev)
    robot = scene.robot
    amax = joint_accel_limits(robot)
    checked = 0
    for problem, x, ct in zip(scene.paths, placed, times, strict=True):
        tr = traversal(problem, x)
        assert tr.time <= ct.constant_time, (tr.time, ct.constant_time)
        assert tr.time <= ct.trapezoid_time, (tr.time, ct.trapezoid_time)
        assert max(tr.ratios.values()) <= 1.0 + 1e-6
        traj = SplineTrajectory(list(x.nodes), problem.path.length, tr.law)
        t = np.linspace(0.0, traj.duration, max(2000, int(traj.duration / 1e-3)))
        q, qd, qdd = traj.at_time(t)
        assert np.all(np.abs(qd) <= robot.speed_limits * (1 + REPLAY_TOL))
        if amax is not None:
            assert np.all(np.abs(qdd) <= amax * (1 + REPLAY_TOL))
        tau = _torques(robot, x.base, q, qd, qdd)
        finite = np.isfinite(robot.torque_limits)
        assert np.all(np.abs(tau[:, finite]) <= robot.torque_limits[finite] * (1 + REPLAY_TOL))
        # Something binds: the profile is as fast as the limits allow.
        assert max(tr.ratios.values()) >= 0.999
        checked += len(t)
    assert checked >= 2000 * len(scene.paths)


def test_rest_and_max_speed():
    scene, _, placed = _placed(ROOT / "scenes" / "paper_puma560.yaml")
    free = traversal(scene, placed[0])
    rest = traversal(dataclasses.replace(scene, speed_law=TimeOptimalSpeed(rest=True)), placed[0])
    assert rest.law.grid_speeds[0] == 0.0 and rest.law.grid_speeds[-1] == 0.0
    assert free.law.grid_speeds[0] > 0.0
    assert free.time < rest.time <= cycle_times(scene, evaluate(scene))[0].trapezoid_time
    capped = traversal(dataclasses.replace(scene, speed_law=TimeOptimalSpeed(0.5)), placed[0])
    assert capped.binding == "path_speed"
    assert np.max(capped.law.grid_speeds) <= 0.5 * (1 + 1e-6)
    assert capped.time >= scene.path.length / 0.5


def test_spline_traversal_argument_errors():
    s, q = np.array([0.0, 1.0]), np.zeros((2, 2))
    with pytest.raises(ValueError, match="nodes"):
        spline_traversal(s[::-1], q, q, speed_limits=np.ones(2))
    with pytest.raises(ValueError, match="grid_per_segment"):
        spline_traversal(s, q, q + 1.0, speed_limits=np.ones(2), grid_per_segment=0)


def test_marker_scene_skips_the_joint_speed_check():
    fast = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    fast = dataclasses.replace(
        fast, speed_law=speed_law_from_dict({"type": "constant", "duration": 0.5})
    )
    assert evaluate(fast).failure.check == "joint_speed"
    scene = load_scene(TO_SCENE)
    ev = evaluate(scene)
    assert ev.feasible
    timed = resolve(scene, placements_of(scene, ev))
    assert timed.speed_law.resolved and not scene.speed_law.resolved
    assert timed.speed_law.duration(scene.path.length) == pytest.approx(
        traversal(scene, placements_of(scene, ev)[0]).time
    )
    assert evaluate(timed).feasible  # the profile keeps the joint speeds by construction


def _cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "placement.cli", *args],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )  # fmt: skip


def test_evaluate_json_reports_time_optimal_beside_constant_and_trapezoid():
    out = _cli("evaluate", "--json", "scenes/cut_two_holes_puma560.yaml")
    assert out.returncode == 0, out.stderr
    ct = json.loads(out.stdout)["cycle_time"]
    paths = [p["time_optimal"]["time"] for p in ct["paths"]]
    assert len(paths) == 2
    for p in ct["paths"]:
        assert 0.0 < p["time_optimal"]["time"] <= min(p["constant"]["time"], p["trapezoid"]["time"])
    assert ct["cell"]["time_optimal_time"] == pytest.approx(sum(paths))


def test_validate_replays_a_time_optimal_scene_within_acceleration_and_torque_limits():
    out = _cli("validate", "--json", str(TO_SCENE.relative_to(ROOT)))
    assert out.returncode == 0, out.stdout + out.stderr
    rep = json.loads(out.stdout)
    checks = rep["checks"]
    assert checks["joint_acceleration"]["passed"] and checks["joint_torques"]["passed"]
    assert checks["joint_speed"]["passed"]
    # The replay is the profile: its duration is the time-optimal time, and an
    # acceleration limit binds (the fraction near 1).
    assert rep["duration"] == pytest.approx(rep["cycle_time"]["time_optimal"]["time"], rel=1e-3)
    assert 0.99 <= checks["joint_acceleration"]["figures"]["max_fraction"] <= 1.0 + REPLAY_TOL
    assert rep["duration"] < rep["cycle_time"]["constant"]["time"]


def test_api_validate_replays_the_profile_and_true_limits():
    from placement import api

    scene = load_scene(TO_SCENE)
    report = api.validate(scene)
    assert report.passed
    want = traversal(scene, placements_of(scene, evaluate(scene))[0]).time
    assert report.duration == pytest.approx(want, rel=1e-9)


def test_evaluate_an_infeasible_placement_of_a_time_optimal_scene():
    out = _cli("evaluate", str(TO_SCENE.relative_to(ROOT)), "--q-start", "0 0 0 0 0 0")
    assert out.returncode == 1, out.stderr
    assert "duration: time-optimal (not timed: no feasible placement" in out.stdout
    assert "INFEASIBLE" in out.stdout


def test_torque_limit_beyond_gravity_has_no_traversal_and_is_reported_as_none():
    s = np.array([0.0, 0.5, 1.0])
    q = np.array([[0.0, 0.0], [0.2, 0.1], [0.4, 0.0]])
    dq = np.array([[0.4, 0.2], [0.4, 0.0], [0.4, -0.2]])

    def gravity(qq, qd, qdd):
        return np.array([50.0, 0.0]) + qdd[:2]  # 50 N m at rest on joint 1

    ok = spline_traversal(
        s, q, dq, speed_limits=np.ones(2), torque_limits=np.array([60.0, np.inf]),
        inverse_dynamics=gravity,
    )  # fmt: skip
    assert ok.ratios["torque"] <= 1.0 + 1e-6 and ok.binding in ("torque", "speed")
    with pytest.raises(NoTrajectoryError, match="no traversal"):
        spline_traversal(
            s, q, dq, speed_limits=np.ones(2), torque_limits=np.array([4.0, np.inf]),
            inverse_dynamics=gravity,
        )  # fmt: skip
    # The commands report None for such a placement instead of failing.
    scene, ev, placed = _placed(ROOT / "scenes" / "paper_puma560.yaml")
    weak = dataclasses.replace(
        scene, robot=dataclasses.replace(scene.robot, torque_limits=np.full(6, 1e-3))
    )
    (t,) = time_optimal_times(weak, placed, cycle_times(weak, ev))
    assert t.time_optimal_time is None and t.to_dict()["time_optimal"] is None


def test_map_reports_the_best_cells_time_optimal_traversal():
    from placement.fitness.evaluation import evaluate_with_base
    from placement.runs.placement_map import placement_map
    from placement.search.base_modes import FloorBase, stored_pose
    from placement.search.objectives import cycle_time_of

    scene = load_scene(ROOT / "scenes" / "cut_contour_puma560.yaml")
    plain = placement_map(scene, cells=3, yaw_samples=4)
    assert plain.best() is not None and plain.best()["time_optimal_time"] is None
    timed = dataclasses.replace(scene, speed_law=TimeOptimalSpeed())
    pmap = placement_map(timed, cells=3, yaw_samples=4)
    best = pmap.best()
    assert best["ammvr"] == pytest.approx(plain.best()["ammvr"])  # the marker keeps the MVR
    t = best["time_optimal_time"]
    assert pmap.to_dict()["best"]["time_optimal_time"] == t
    # The value is the serial reference's at the best cell, timed by toppra.
    mode = FloorBase(timed, timed.optimizer.floor)
    pos, quat = (a[0] for a in mode.poses(np.array([[best["x"], best["y"], best["yaw"]]])))
    ev = evaluate_with_base(timed, stored_pose(pos, quat), branch=best["branch"], dense=False)
    assert ev.ammvr == pytest.approx(best["ammvr"], rel=1e-9)
    assert t == pytest.approx(cycle_time_of(timed, ev))
    assert 0.0 < t < timed.path.length / 0.03  # faster than the scene's 30 mm/s
