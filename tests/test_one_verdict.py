"""One verdict: the fitness accepts a placement iff ``placement validate`` passes its
kinematic and dynamic checks of the same spline (path deviation, joint ranges, speeds,
accelerations, torques), on candidates drawn from the search's own sampling.

The replay's collision and closed-loop checks (other owners') are stubbed out here so
that the dense replay runs alone; collisions are off in the fitness too.
"""

from __future__ import annotations

import copy
import dataclasses
import math

import mujoco
import numpy as np
import pytest

import placement.sim.validate as validate_module
from placement.fitness.approximation import free_base
from placement.fitness.cycle_time import ACCEL_LIMITS_NUMERIC
from placement.fitness.evaluation import evaluate_at
from placement.robot.kinematics import MujocoKinematics
from placement.scene.scene import load_scene
from placement.search.base_modes import make_mode

from conftest import SCENES

KINDS = ("path_deviation", "joint_limits", "joint_speed", "joint_acceleration", "joint_torques")
"""The replay's checks the fitness must agree with."""
LIMIT_FAILURES = ("joint_limit", "joint_speed", "joint_acceleration", "joint_torque")
"""The fitness verdicts on the spline between the nodes."""


def _stub(name: str):
    def check(*args, **kwargs):
        return validate_module.CheckResult(name, True, {}, "not run (tests/test_one_verdict.py)")

    return check


def _stored_genes(scene, mode) -> np.ndarray:
    """The genes x of the scene's stored placement in its optimizer mode."""
    p = scene.placement
    if scene.optimizer.mode == "free":
        return np.asarray(p.q_start, dtype=float)
    spec = mode.spec
    uv = spec.mount.T @ (np.asarray(p.pos) - np.array([0.0, 0.0, spec.height]))
    w, z = p.quat[0], p.quat[3]  # an upright base: a yaw about the mount's normal
    return np.array([uv[0], uv[1], 2.0 * math.atan2(z, w)])


def candidates(scene, count: int, seed: int):
    """(q_start, base) pairs as the search samples them: genes of the scene's optimizer
    mode, a quarter uniform over its gene box, the rest near the stored placement at three
    scales (where the search's local runs go, and many candidates are feasible)."""
    rng = np.random.default_rng(seed)
    cfg = scene.optimizer
    mode = make_mode(scene, cfg.mode, constraints=cfg.constraints, floor=cfg.floor)
    x0, span = _stored_genes(scene, mode), mode.upper - mode.lower
    out = []
    while len(out) < count:
        x = rng.uniform(mode.lower, mode.upper, (count, len(x0)))
        near = count - count // 4
        scale = rng.choice([0.005, 0.02, 0.08], size=(near, 1))
        x[:near] = np.clip(
            x0 + scale * span * rng.normal(size=(near, len(x0))), mode.lower, mode.upper
        )
        if cfg.mode == "free":
            kin = MujocoKinematics(scene.robot)
            out += [(xi, free_base(scene.path, kin, xi)) for xi in x]
        else:
            cand = mode.candidates(x)
            out += [(cand.q_start[i], cand.base[i]) for i in range(len(cand.q_start))]
    order = rng.permutation(len(out))[:count]
    return [out[i] for i in order]


def tightened(scene, accel: float, torque: float):
    """The scene with its arm's acceleration and torque limits scaled (so that they bind)."""
    robot = scene.robot
    model = copy.copy(robot.model)
    nid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, ACCEL_LIMITS_NUMERIC)
    adr = model.numeric_adr[nid]
    model.numeric_data[adr : adr + robot.n] *= accel
    robot = dataclasses.replace(robot, model=model, torque_limits=robot.torque_limits * torque)
    return dataclasses.replace(scene, robot=robot)


def compare(scene, pairs, monkeypatch) -> dict:
    """Fitness verdicts vs the replay's, for every candidate whose nodes exist.

    Returns counts: 'splines' compared, 'agree', 'fitness_only_fails' (the fitness
    rejects what the replay passes), 'replay_only_fails' (the reverse), and 'kinds' of
    the fitness's spline failures; each fitness-only failure is (check, value / limit (a
    joint range: |value - bound| [rad]), reason).
    """
    monkeypatch.setattr(validate_module, "_collisions", lambda *a, **k: _stub("collisions")())
    monkeypatch.setattr(validate_module, "closed_loop", lambda *a, **k: _stub("closed_loop")())
    monkeypatch.setattr(validate_module, "spline_cycle_time", lambda *a, **k: None)
    blind = dataclasses.replace(scene, collisions=None)
    nodes_only = dataclasses.replace(
        blind, options=dataclasses.replace(blind.options, spline_limits=False)
    )
    kin = MujocoKinematics(scene.robot)
    # The replay's 1 ms, or at most 5,000 samples for a slow path (the 62.5 s weld: 10 ms,
    # 0.08 mm of path).
    duration = scene.speed_law.duration(scene.path.length)
    dt = min(validate_module.MAX_DT, max(validate_module.DEFAULT_DT, duration / 5000))
    out = {"splines": 0, "agree": 0, "fitness_only_fails": [], "replay_only_fails": [],
           "kinds": {}}  # fmt: skip
    for q, base in pairs:
        spline = evaluate_at(nodes_only, q, base, kinematics=kin, dense=False)
        if not spline.feasible:
            continue  # a node check failed: no spline to replay (the same verdict both ways)
        ev = evaluate_at(blind, q, base, kinematics=kin, dense=False)
        report = validate_module.validate(scene, q, base, spline.nodes, dt=dt)
        passed = all(report.check(k).passed for k in KINDS)
        out["splines"] += 1
        if not ev.feasible:
            assert ev.failure.check in LIMIT_FAILURES, ev.reason
            out["kinds"][ev.failure.check] = out["kinds"].get(ev.failure.check, 0) + 1
        if ev.feasible == passed:
            out["agree"] += 1
        elif ev.feasible:
            failed = [k for k in KINDS if not report.check(k).passed]
            out["replay_only_fails"].append((failed, [report.check(k).message for k in failed]))
        else:
            f = ev.failure
            excess = abs(f.value - f.limit) if f.check == "joint_limit" else f.value / f.limit
            out["fitness_only_fails"].append((f.check, excess, ev.reason))
    return out


def _assert_one_verdict(path, count, seed, monkeypatch, min_splines, tight=None):
    scene = load_scene(path).paths[0]
    if tight is not None:
        scene = tightened(scene, *tight)
    res = compare(scene, candidates(scene, count, seed), monkeypatch)
    assert res["splines"] >= min_splines, res
    # Safe side, always: what the fitness accepts passes the replay.
    assert not res["replay_only_fails"], res["replay_only_fails"]
    # The other side: only the torques' documented margin (the torque between the
    # evaluated points may be below the limit while a point is above the margin), or an
    # exact maximum the replay's samples miss by a hair (they fall <= 0.1 % short at 1 ms).
    margin = scene.options.torque_margin
    for check, fraction, reason in res["fitness_only_fails"]:
        if check == "joint_torque":
            assert margin < fraction <= 1.0 / margin, reason
        elif check == "joint_limit":
            assert fraction <= 1e-4, reason  # [rad] past the bound
        else:
            assert 1.0 < fraction <= 1.01, reason
    assert len(res["fitness_only_fails"]) <= max(1, math.ceil(0.02 * res["splines"])), res
    return res


@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_the_fitness_and_the_replay_agree(path, monkeypatch):
    _assert_one_verdict(path, 40, 0, monkeypatch, min_splines=5)


TIGHT = {"ur5e_dispense": (0.3, 0.3), "paper_puma560": (0.6, 0.45)}
"""Acceleration and torque limit factors under which those limits bind on about half the
candidates."""


@pytest.mark.parametrize("name", sorted(TIGHT))
def test_the_verdicts_agree_where_accelerations_and_torques_bind(name, monkeypatch):
    path = next(p for p in SCENES if p.stem == name)
    res = _assert_one_verdict(path, 40, 2, monkeypatch, min_splines=5, tight=TIGHT[name])
    assert res["kinds"].get("joint_acceleration", 0) + res["kinds"].get("joint_torque", 0) >= 2


@pytest.mark.slow
@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_the_fitness_and_the_replay_agree_on_1000_candidates(path, monkeypatch):
    _assert_one_verdict(path, 1000, 1, monkeypatch, min_splines=200)
