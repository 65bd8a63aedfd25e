"""Collision-aware fitness: contacts found with MuJoCo, in the serial and batched paths."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from placement.api import optimize
from placement.errors import SceneError
from placement.fitness.batched import BatchedEvaluator
from placement.fitness.evaluation import evaluate, evaluate_with_base
from placement.geometry.pose import Pose
from placement.scene.scene import load_scene, scene_from_dict

from conftest import ROOT

PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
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
    blind = optimize(dataclasses.replace(pipe, collisions=None)).best.evaluation
    aware = optimize(pipe).best.evaluation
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
