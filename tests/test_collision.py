"""Collision-aware fitness: contacts found with MuJoCo, in the serial and batched paths."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import yaml

from placement.api import optimize
from placement.errors import SceneError
from placement.fitness.approximation import free_base
from placement.fitness.batched import BatchedEvaluator
from placement.fitness.collision import REPLAY_DT, REPLAY_STEP, CollisionChecker
from placement.fitness.evaluation import evaluate, evaluate_at, evaluate_with_base
from placement.fitness.problem import CollisionOptions, Problem
from placement.fitness.trajectory import SplineTrajectory
from placement.geometry.pose import Pose
from placement.geometry.rotations import rot_z
from placement.robot.ik import Puma560IK
from placement.robot.kinematics import MujocoKinematics
from placement.scene.scene import load_scene, scene_from_dict
from placement.sim.validate import COLLISION_STEP, DEFAULT_DT, _collisions

from conftest import ROOT

PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
PAPER = ROOT / "scenes" / "paper_puma560.yaml"
# The collision-blind GA optimum of the paper scene (method ga, population 60, 30
# generations, seed 5): its pedestal stands 355 mm deep in the fixture under the path.
PAPER_BLIND_Q = np.array(
    [-1.4992837555345273, 0.8649444504329802, -3.7224616916475264,
     -0.6936690161466437, -1.1805840514518275, 1.7015962476566056]
)  # fmt: skip
# The collision-blind optimum of the pipe cell (placement optimize with collisions off):
# its forearm passes through the handle of the vertical toggle clamp beside the seam.
BLIND_BASE = Pose.from_quat(
    np.array([0.05498524880044403, -0.6399499506674651, 0.0]),
    np.array([0.9998507776707592, 0.0, 0.0, 0.017274906401425375]),
)


@pytest.fixture(scope="module")
def pipe():
    return load_scene(PIPE)


def test_shipped_placement_is_collision_free(pipe):
    assert pipe.collisions is not None and pipe.collisions.enabled
    ev = evaluate(pipe)
    assert ev.feasible, ev.reason


def test_a_colliding_placement_is_rejected_with_the_geom_pair(pipe):
    blind = evaluate_with_base(dataclasses.replace(pipe, collisions=None), BLIND_BASE)
    assert blind.feasible  # kinematically fine: only the cell makes it infeasible
    ev = evaluate_with_base(pipe, BLIND_BASE, branch=blind.branch)
    assert not ev.feasible and ev.failure.check == "collision"
    assert "robot/forearm_collision touches toggle_handle_a_collision" in ev.reason
    assert ev.fitness == 0.0
    # The batched evaluator rejects it too, and keeps the collision-blind verdict otherwise.
    q = blind.q_start[None]
    base = Pose(BLIND_BASE.pos[None], BLIND_BASE.rot[None])
    assert BatchedEvaluator(pipe).evaluate(q, base).fitness[0] == 0.0
    unchecked = dataclasses.replace(pipe, collisions=None)
    assert BatchedEvaluator(unchecked).evaluate(q, base).fitness[0] == pytest.approx(blind.ammvr)


def test_self_collision_is_detected_and_adjacent_links_are_not(pipe):
    """Random configurations far from the cell: some fold the arm onto itself."""
    import mujoco

    from placement.fitness.collision import CollisionChecker

    checker = CollisionChecker(pipe)
    m = checker.model
    far = Pose(np.array([0.0, -2.5, 0.0]), np.eye(3))  # away from the fixture and the wall
    rng = np.random.default_rng(0)
    q = rng.uniform(pipe.robot.lower, pipe.robot.upper, (400, 6))
    pairs = set()
    for qi in q:
        c = checker.first_contact(far, qi[None], np.zeros(1))
        if c is not None and c.geom2.startswith("robot/"):
            pairs.add((c.geom1, c.geom2))
    assert pairs, "no self-collision among 400 random configurations"
    for g1, g2 in pairs:
        b1 = m.geom_bodyid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, g1)]
        b2 = m.geom_bodyid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, g2)]
        assert m.body_parentid[b1] != b2 and m.body_parentid[b2] != b1  # not adjacent


def test_collisions_section_is_validated(tmp_path):
    raw = {
        "robot": {"model": str(ROOT / "models" / "puma560" / "puma560.xml")},
        "path": {
            "curve": {"type": "line", "start": [0.5, 0, 0.3], "end": [0.5, 0.1, 0.3]},
            "orientation": {"type": "fixed", "euler_deg": [0, 180, 0]},
        },
        "speed": {"type": "constant", "duration": 2.0},
        "tolerance": {"position_mm": 1, "orientation_deg": 1},
        "collisions": {"enabled": "yes"},
    }
    with pytest.raises(SceneError, match=r"collisions\.enabled: must be true or false"):
        scene_from_dict(raw, tmp_path / "s.yaml")
    raw["collisions"] = {"samples": 3}
    with pytest.raises(SceneError, match=r"collisions\.samples: unknown key"):
        scene_from_dict(raw, tmp_path / "s.yaml")


@pytest.mark.slow
def test_collision_free_optimum_differs_from_the_blind_one(pipe):
    blind = optimize(dataclasses.replace(pipe, collisions=None), robust="none").best.evaluation
    aware = optimize(pipe, robust="none").best.evaluation
    assert aware.feasible
    assert np.linalg.norm(aware.base_pos - blind.base_pos) > 1e-3
    blind_base = Pose.from_quat(blind.base_pos, blind.base_quat)
    rechecked = evaluate_with_base(pipe, blind_base, branch=blind.branch)
    assert not rechecked.feasible and rechecked.failure.check == "collision"


def test_the_fixed_base_is_checked_against_the_cell(pipe):
    """MuJoCo skips geoms welded to one body: the pedestal vs the static cell is tested apart."""
    from placement.fitness.collision import CollisionChecker

    checker = CollisionChecker(pipe)
    q = np.radians([[180.0, 60.0, -120.0, 0.0, 30.0, 0.0]])
    inside_plate = Pose(np.array([0.47, 0.0, 0.0]), np.eye(3))
    contact = checker.first_contact(inside_plate, q, np.zeros(1))
    assert contact is not None
    assert (contact.geom1, contact.geom2) == ("robot/pedestal_collision", "plate_collision")
    assert (
        checker.first_contact(Pose(np.array([0.0, -0.6, 0.0]), np.eye(3)), q, np.zeros(1)) is None
    )


# ------------------------------------------------------------------ collisions by default


def test_a_workcell_without_a_collisions_section_is_collision_checked():
    raw = yaml.safe_load(PAPER.read_text())
    assert "collisions" not in raw and "workcell" in raw
    scene = load_scene(PAPER)
    assert scene.collision_checked and not scene.collisions_disabled
    blind = evaluate(dataclasses.replace(scene, collisions=None), PAPER_BLIND_Q, dense=False)
    assert blind.feasible  # kinematically fine: only the fixture makes it infeasible
    ev = evaluate(scene, PAPER_BLIND_Q, dense=False)
    assert not ev.feasible and ev.failure.check == "collision"
    assert "robot/pedestal_collision touches fixture_collision" in ev.reason
    assert ev.failure.value > 0.3  # [m] deep
    batched = BatchedEvaluator(scene).evaluate(PAPER_BLIND_Q[None])
    assert batched.fitness[0] == 0.0 and not batched.feasible[0]


def test_collisions_enabled_false_turns_them_off_and_sets_the_warning(tmp_path):
    raw = yaml.safe_load(PAPER.read_text())
    raw["collisions"] = {"enabled": False}
    scene = scene_from_dict(raw, PAPER)
    assert not scene.collision_checked and scene.collisions_disabled
    assert evaluate(scene, PAPER_BLIND_Q, dense=False).feasible
    # No cell, or a cell without collision geometry: checked (the robot against itself
    # and the floor), and nothing to warn about.
    raw.pop("collisions")
    raw.pop("workcell")
    bare = scene_from_dict(raw, PAPER)
    assert bare.collisions == CollisionOptions() and bare.collision_checked
    assert not bare.collisions_disabled
    cell = tmp_path / "visual_cell.xml"
    cell.write_text(
        '<mujoco><worldbody><geom type="box" size="1 1 1" contype="0" conaffinity="0"/>'
        "</worldbody></mujoco>"
    )
    raw["workcell"] = {"model": str(cell)}
    visual = scene_from_dict(raw, PAPER)
    assert visual.collision_checked and not visual.collisions_disabled
    raw["collisions"] = {"enabled": False}
    assert not scene_from_dict(raw, PAPER).collisions_disabled


def test_the_collision_defaults_have_one_source(tmp_path):
    """CollisionOptions holds the defaults; the scene reader and Problem take them."""
    raw = yaml.safe_load(PAPER.read_text())
    raw.pop("workcell")
    default = CollisionOptions()
    assert default.enabled  # checked unless switched off
    assert scene_from_dict(raw, PAPER).collisions == default
    raw["collisions"] = {"margin_mm": 2.0}
    partial = scene_from_dict(raw, PAPER).collisions
    assert partial == dataclasses.replace(default, margin=0.002)
    fields = {f.name: f.default for f in dataclasses.fields(Problem)}
    assert fields["collisions"] is dataclasses.MISSING  # a factory: CollisionOptions()


# ------------------------------------------------------------------ no workcell: self, floor

IRB_WELD = ROOT / "scenes" / "irb2400_frame_weld.yaml"


def _bare_irb(duration: float = 20.0) -> dict:
    """The shipped IRB 2400 weld scene's robot (torch included) without its workcell, on a
    line-arc-line fillet with a tangent torch, slow (``duration`` [s]): its wrist can fold
    the torch onto the forearm, and nothing else is there to hit but the floor."""
    shipped = yaml.safe_load(IRB_WELD.read_text())
    robot = dict(shipped["robot"], model=str(IRB_WELD.parent / shipped["robot"]["model"]))
    return {
        "name": "irb2400_bare_fillet",
        "robot": robot,
        "path": {
            "curve": {
                "type": "composite",
                "segments": [
                    {"type": "line", "start": [0.85, -0.355, 0.88], "end": [1.1, -0.355, 0.88]},
                    {
                        "type": "arc",
                        "center": [1.1, -0.155, 0.88],
                        "normal": [0, 0, 1],
                        "start": [1.1, -0.355, 0.88],
                        "angle_deg": 90,
                    },
                    {"type": "line", "start": [1.3, -0.155, 0.88], "end": [1.3, 0.145, 0.88]},
                ],
            },
            "orientation": shipped["path"]["orientation"],
        },
        "speed": {"type": "constant", "duration": duration},
        "tolerance": shipped["tolerance"],
        "checks": {k: v for k, v in shipped["checks"].items() if k != "mvr_tolerance"},
        "optimizer": {
            "method": "multistart",
            "mode": "floor",
            "seed": 0,
            "floor": {
                "height": 0.0,
                "mount": "floor",
                "yaw_deg": [-180, 180],
                "region": {"box": {"x": [0.0, 2.2], "y": [-1.9, 1.5]}},
            },
        },
    }


def test_without_a_workcell_the_floor_is_the_plane_under_the_base(tmp_path):
    """The floor moves with the base (free mode, any mount); the base on it never counts."""
    scene = scene_from_dict(_bare_irb(), tmp_path / "bare.yaml")
    assert scene.workcell.model is None and scene.collision_checked
    checker = CollisionChecker(scene)
    assert checker.floor == pytest.approx(0.0, abs=1e-12)  # the base plate's underside
    assert checker.names[checker.floor_id] == "floor" and not checker.robot_geom[checker.floor_id]
    robot = scene.robot
    rng = np.random.default_rng(3)
    q = rng.uniform(robot.lower, robot.upper, (600, 6))
    upright = Pose(np.array([0.4, -0.2, 0.0]), rot_z(0.3))
    # A wall mount: the base 1.3 m up, its z axis along -y; the floor is the wall.
    wall = Pose(np.array([0.0, 0.5, 1.3]), np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]]))
    kinds = {"floor": 0, "self": 0, "none": 0}
    for qi in q:
        c = checker.first_contact(upright, qi[None], np.zeros(1))
        moved = checker.first_contact(wall, qi[None], np.zeros(1))
        assert (c is None) == (moved is None)
        if c is None:
            kinds["none"] += 1
            continue
        assert (c.geom1, c.geom2) == (moved.geom1, moved.geom2)
        assert c.depth == pytest.approx(moved.depth, abs=1e-6)
        assert c.geom1 not in ("robot/base_collision", "robot/base_column_collision")
        kinds["floor" if c.geom2 == "floor" else "self"] += 1
    assert kinds["floor"] >= 10 and kinds["self"] >= 10 and kinds["none"] >= 100, kinds
    # At home the base stands on the floor, touching it: no contact.
    assert checker.first_contact(upright, np.zeros((1, 6)), np.zeros(1)) is None


def test_a_search_without_a_workcell_passes_validates_collision_check(tmp_path):
    """Issue 16: the collision-blind answer folds the torch onto the forearm at t = 0, which
    validate rejects; the default (collision-aware) search's answer passes."""
    scene = scene_from_dict(_bare_irb(), tmp_path / "bare.yaml")
    budget = {"samples": 500, "starts": 2, "local_iterations": 20}
    blind = optimize(dataclasses.replace(scene, collisions=None), **budget).best.evaluation
    aware = optimize(scene, **budget).best.evaluation
    assert blind.feasible and aware.feasible
    checks = {}
    for name, ev in (("blind", blind), ("aware", aware)):
        base = Pose.from_quat(ev.base_pos, ev.base_quat)
        checks[name] = _replay_collisions(scene, base, ev.nodes)
    assert not checks["blind"].passed
    contact = checks["blind"].figures["contact"]
    assert {contact["geom1"], contact["geom2"]} == {
        "robot/forearm_collision", "robot/torch_collision",
    }  # fmt: skip
    assert checks["aware"].passed, checks["aware"].message
    assert checks["aware"].figures["samples"] == 4001  # every 5 ms over 20 s
    # The fitness rejects the blind answer (the same verdict as validate).
    again = evaluate_with_base(
        scene, Pose.from_quat(blind.base_pos, blind.base_quat), branch=blind.branch
    )
    assert not again.feasible and again.failure.check == "collision"


# ------------------------------------------------------------------ screen vs full check


def _paper_candidates(scene, rng):
    """Free-base q_s near the shipped placement, near the blind optimum and at random."""
    robot = scene.robot
    q = np.vstack(
        [
            scene.placement.q_start + rng.normal(scale=0.2, size=(300, 6)),
            PAPER_BLIND_Q + rng.normal(scale=0.3, size=(300, 6)),
            rng.uniform(robot.lower, robot.upper, (3000, 6)),
        ]
    )
    q = np.clip(q, robot.lower, robot.upper)
    kin = MujocoKinematics(robot)
    bases = [free_base(scene.path, kin, x) for x in q]
    return q, Pose(np.array([b.pos for b in bases]), np.array([b.rot for b in bases]))


def _pipe_candidates(scene, rng):
    """Upright bases near the shipped one, near the blind optimum (whose forearm hits the
    toggle clamp) and across the floor in front of the fixture, every IK branch."""
    ik = Puma560IK.from_robot(scene.robot)
    start = Pose.from_quat(*scene.path.pose(0.0))
    xy = np.vstack(
        [
            scene.placement.pos[:2] + rng.normal(scale=0.05, size=(150, 2)),
            BLIND_BASE.pos[:2] + rng.normal(scale=0.05, size=(150, 2)),
            rng.uniform([-0.45, -0.9], [0.45, 0.9], (700, 2)),
        ]
    )
    yaw = rng.uniform(-np.pi, np.pi, len(xy))
    yaw[:300] = np.r_[
        np.full(150, 2 * math.atan2(scene.placement.quat[3], scene.placement.quat[0])),
        np.full(150, 2 * math.atan2(BLIND_BASE.quat[3], BLIND_BASE.quat[0])),
    ] + rng.normal(scale=0.2, size=300)
    rows_q, rows_pos, rows_rot = [], [], []
    for (x, y), a in zip(xy, yaw, strict=True):
        b = Pose(np.array([x, y, 0.0]), rot_z(a))
        qs, ok = ik.solve_all(b.inverse() @ start)
        for qi in qs[ok]:
            rows_q.append(qi)
            rows_pos.append(b.pos)
            rows_rot.append(b.rot)
    return np.array(rows_q), Pose(np.array(rows_pos), np.array(rows_rot))


def test_the_full_check_samples_the_replay_instants_of_validate():
    assert (REPLAY_DT, REPLAY_STEP) == (DEFAULT_DT, COLLISION_STEP)


def _replay_collisions(scene, base, nodes):
    """The collisions check of ``placement validate`` at its default time step."""
    traj = SplineTrajectory(nodes, scene.path.length, scene.speed_law)
    count = max(2, math.ceil(traj.duration / DEFAULT_DT - 1e-9) + 1)
    times = np.linspace(0.0, traj.duration, count)
    q, _, _ = traj.at_time(times)
    return _collisions(scene, base, times, q)


def _replay_passes(scene, base, nodes) -> bool:
    return _replay_collisions(scene, base, nodes).passed


@pytest.fixture(scope="module", params=["paper", "pipe"])
def seeded(request):
    """>= 200 seeded candidates that pass every check but collisions, with their nodes."""
    scene = load_scene(PAPER if request.param == "paper" else PIPE)
    # The collision verdicts alone: no limits between the nodes (tests/test_dynamics.py).
    scene = dataclasses.replace(
        scene, options=dataclasses.replace(scene.options, spline_limits=False)
    )
    blind = dataclasses.replace(scene, collisions=None)
    rng = np.random.default_rng(7)
    make = _paper_candidates if request.param == "paper" else _pipe_candidates
    q, base = make(scene, rng)
    keep = np.nonzero(BatchedEvaluator(blind).evaluate(q, base).feasible)[0][:210]
    kin = MujocoKinematics(scene.robot)
    nodes = [evaluate_at(blind, q[i], base[i], kinematics=kin, dense=False).nodes for i in keep]
    assert len(keep) >= 200 and all(nodes)
    return scene, q[keep], base[keep], nodes


def test_the_screen_gives_the_full_checks_verdicts_on_seeded_candidates(seeded, monkeypatch):
    import placement.sim.validate as validate_module

    scene, q, base, nodes = seeded
    checker = CollisionChecker(scene)
    # The replay of ``placement validate`` as is, with this checker (not one per call).
    monkeypatch.setattr(validate_module, "CollisionChecker", lambda _: checker)
    s = np.concatenate([[n.s for n in ns] for ns in nodes])
    qn = np.concatenate([[n.q for n in ns] for ns in nodes])
    dq = np.concatenate([[n.dq_ds for n in ns] for ns in nodes])
    stop = np.cumsum([len(ns) for ns in nodes])
    start = stop - [len(ns) for ns in nodes]
    screen = [c is not None for c in checker.screen(base, s, qn, dq, start, stop)]
    full, alone, replay, stage = [], [], [], {"base": 0, "arm": 0}
    for i, ns in enumerate(nodes):
        a, b = start[i], stop[i]
        contact = checker.full_check(base[i], s[a:b], qn[a:b], dq[a:b])
        full.append(contact is not None)
        alone.append(checker.check_nodes(base[i], ns) is not None)
        replay.append(not _replay_passes(scene, base[i], ns))
        if contact is not None:
            stage["base" if checker.base_contact(base[i], qn[a]) else "arm"] += 1
    assert screen == full == alone == replay
    # Both outcomes, and contacts of the moving arm, not only of the pedestal.
    assert 10 <= sum(full) <= len(full) - 50, stage
    assert stage["arm"] >= 3, stage
    # The batched fitness agrees (its own nodes, equal to the serial ones).
    feasible = BatchedEvaluator(scene).evaluate(q, base).feasible
    np.testing.assert_array_equal(feasible, ~np.array(full))


@pytest.mark.slow
def test_the_screen_gives_the_full_checks_verdicts_on_grazing_candidates(seeded):
    """Each free candidate moved (rigidly, along a seeded direction) to its first contact:
    the full check's verdict just before and just after it."""
    scene, _, base, nodes = seeded
    checker = CollisionChecker(scene)
    rng = np.random.default_rng(11)
    scale = 3.5 if scene.name.startswith("paper") else 1.0
    cases = []
    for i in rng.permutation(len(nodes)):
        if len(cases) >= 120:
            break
        s = np.array([n.s for n in nodes[i]])
        qn = np.array([n.q for n in nodes[i]])
        dq = np.array([n.dq_ds for n in nodes[i]])
        if checker.full_check(base[i], s, qn, dq) is not None:
            continue
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)

        def hit(d, i=i, s=s, qn=qn, dq=dq, u=u):
            moved = Pose(base[i].pos + d * u, base[i].rot)
            return checker.full_check(moved, s, qn, dq) is not None

        lo, hi = 0.0, 0.05 * scale
        while not hit(hi) and hi < 2.0 * scale:
            hi *= 2.0
        if hi >= 2.0 * scale:
            continue
        for _ in range(16):
            lo, hi = (lo, 0.5 * (lo + hi)) if hit(0.5 * (lo + hi)) else (0.5 * (lo + hi), hi)
        for eps in (1e-4, 1e-3):
            for d in (lo - eps * scale, hi + eps * scale):
                cases.append((Pose(base[i].pos + d * u, base[i].rot), s, qn, dq))
    assert len(cases) >= 80
    full = [checker.full_check(*c) is not None for c in cases]
    screen = [checker.check_nodes(c[0], _nodes(*c[1:])) is not None for c in cases]
    assert screen == full and 0 < sum(full) < len(full)


def _nodes(s, q, dq):
    from placement.fitness.evaluation import NodeReport

    nan = float("nan")
    return [
        NodeReport(s=a, q=b, dq_ds=c, qdot=0 * b, mvr=nan, manipulability=nan, condition=nan,
                   sigma_min=nan)
        for a, b, c in zip(s, q, dq, strict=True)
    ]  # fmt: skip


def test_optimize_warns_once_when_collisions_are_switched_off(tmp_path, capsys):
    import yaml

    from placement.cli.main import main

    src = ROOT / "scenes" / "paper_puma560.yaml"
    raw = yaml.safe_load(src.read_text())
    raw["robot"]["model"] = str((src.parent / raw["robot"]["model"]).resolve())
    raw["workcell"]["model"] = str((src.parent / raw["workcell"]["model"]).resolve())
    raw["collisions"] = {"enabled": False}
    raw["optimizer"] = {"method": "ga", "population": 8, "generations": 2}
    path = tmp_path / "off.yaml"
    path.write_text(yaml.safe_dump(raw))
    main(["optimize", str(path), "--output", str(tmp_path / "o.yaml"), "--evaluator", "serial",
          "--result", str(tmp_path / "o.json")])  # fmt: skip
    err = capsys.readouterr().err
    assert err.count("collisions: enabled: false, but the cell paper_cell.xml") == 1


# ------------------------------------------------------------------ the screen at scale

UR5E = ROOT / "scenes" / "ur5e_dispense.yaml"


def test_the_screen_rejects_the_ur5e_grazes_the_ratio_bisection_missed():
    """Five UR5e candidates of a default optimize whose elbow flange grazes the controller
    tower between the points the old bisection (``screen_ratio`` 0.25) checked: it
    accepted them, the full check and validate's replay instants do not."""
    scene = load_scene(UR5E)
    checker = CollisionChecker(scene)
    data = np.load(ROOT / "tests" / "data" / "collision_ur5e_missed.npz")
    stop = np.cumsum(data["n"])
    start = stop - data["n"]
    bases = Pose(data["pos"], data["rot"])
    screen = checker.screen(bases, data["s"], data["q"], data["dq"], start, stop)
    for i, (a, b) in enumerate(zip(start, stop, strict=True)):
        full = checker.full_check(bases[i], data["s"][a:b], data["q"][a:b], data["dq"][a:b])
        assert full is not None and screen[i] is not None
        assert (screen[i].geom1, screen[i].geom2) == (full.geom1, full.geom2)
        assert screen[i].geom2 == "controller_collision"
    assert len(screen) == 5


def _screened_candidates(scene, rows: int, seed: int):
    """The node arrays the batched evaluator hands its collision screen for seeded
    decision vectors of the scene's own search box (base mode, floor region, yaw)."""
    from placement.search.base_modes import make_mode

    config = scene.optimizer
    mode = make_mode(
        scene, config.mode, constraints=getattr(config, "constraints", None),
        floor=getattr(config, "floor", None),
    )  # fmt: skip
    rng = np.random.default_rng(seed)
    cands = mode.candidates(rng.uniform(mode.lower, mode.upper, (rows, len(mode.lower))))
    evaluator = BatchedEvaluator(scene)
    calls = []
    screen = evaluator.checker.screen

    def record(bases, s, q, dq, start, stop):
        calls.append((bases, s, q, dq, np.asarray(start), np.asarray(stop)))
        return screen(bases, s, q, dq, start, stop)

    evaluator.checker.screen = record
    for i in range(0, len(cands.owner), 400):
        evaluator.evaluate(cands.q_start[i : i + 400], cands.base[i : i + 400])
    return evaluator.checker, calls


def _screen_vs_full(checker, calls) -> tuple[int, int]:
    """Screen and full check per recorded candidate: (candidates, contacts); asserts equal
    verdicts."""
    del checker.__dict__["screen"]  # the recording wrapper
    n = hits = 0
    for bases, s, q, dq, start, stop in calls:
        screen = checker.screen(bases, s, q, dq, start, stop)
        for i, (a, b) in enumerate(zip(start, stop, strict=True)):
            full = checker.full_check(bases[i], s[a:b], q[a:b], dq[a:b])
            assert (screen[i] is None) == (full is None), (i, full, screen[i])
            n += 1
            hits += full is not None
    return n, hits


def test_the_screen_gives_the_full_checks_verdicts_on_ur5e_candidates():
    checker, calls = _screened_candidates(load_scene(UR5E), 12, seed=3)
    n, hits = _screen_vs_full(checker, calls)
    assert n >= 20 and 0 < hits < n


@pytest.mark.slow
@pytest.mark.parametrize(
    "name", ["ur5e_dispense.yaml", "irb2400_frame_weld.yaml", "pipe_weld_puma560.yaml",
             "paper_puma560.yaml", "cut_contour_puma560.yaml", "cut_two_holes_puma560.yaml"],
)  # fmt: skip
def test_the_screen_gives_the_full_checks_verdicts_at_scale(name):
    """Thousands of screened candidates per shipped cell (the search's own box)."""
    scene = load_scene(ROOT / "scenes" / name)
    checker, calls = _screened_candidates(scene, 4000, seed=4)
    n, hits = _screen_vs_full(checker, calls)
    assert n >= 1000 and hits < n, (n, hits)
