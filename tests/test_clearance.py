"""The collision screen's clearance bound: spheres contain their geoms, the bound is below
MuJoCo's distances, and the compiled kernel equals the numpy reference."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from placement.fitness.clearance import geom_distance
from placement.fitness.collision import CollisionChecker
from placement.fitness.spheres import CAPSULE, CYLINDER, SPHERE, SphereSet
from placement.geometry.pose import Pose
from placement.scene.scene import load_scene

from conftest import ROOT

SCENES = ("pipe_weld_puma560.yaml", "ur5e_dispense.yaml", "irb2400_frame_weld.yaml")


@pytest.fixture(scope="module", params=SCENES)
def checker(request):
    return CollisionChecker(load_scene(ROOT / "scenes" / request.param))


def test_each_geoms_spheres_contain_it(checker):
    m = checker.model
    rng = np.random.default_rng(0)
    geoms = np.nonzero(checker.robot_geom & (m.geom_type != mujoco.mjtGeom.mjGEOM_PLANE))[0]
    inside_total = 0
    for i, g in enumerate(np.repeat(geoms, 2)):
        excess = None if i % 2 else 0.003  # the coarse and the fine set
        spheres = SphereSet.fit(m, np.array([g]), excess)
        centre, half = m.geom_aabb[g][:3], m.geom_aabb[g][3:]
        local = centre + rng.uniform(-1, 1, (4000, 3)) * half  # the geom's frame
        inside = local[geom_distance(m, g, local) <= 0.0]
        inside_total += len(inside)
        # The spheres are in the body frame: the geom's pose there.
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, m.geom_quat[g])
        body = m.geom_pos[g] + inside @ rot.reshape(3, 3).T
        gap = np.linalg.norm(body[:, None] - spheres.centre[None], axis=2) - spheres.radius
        assert (gap.min(axis=1) <= 1e-12).all(), checker.names[g]
    assert inside_total > 2000 * len(geoms)


def test_the_bound_is_below_mujocos_distances(checker):
    """Random boxes of configurations and bases; a configuration inside each: wherever the
    bound is positive, no tested pair is nearer than it."""
    cl = checker.clearance
    m, d = checker.model, checker.data
    rng = np.random.default_rng(1)
    robot = checker.scene.robot
    rows = 400
    q_mid = rng.uniform(robot.lower, robot.upper, (rows, len(robot.lower)))
    delta = np.abs(rng.normal(scale=0.01, size=q_mid.shape))
    pos = rng.normal(scale=0.4, size=(rows, 3)) * [1.0, 1.0, 0.0]
    pos += checker.scene.placement.pos if checker.scene.placement.pos is not None else 0.0
    rot = np.repeat(np.eye(3)[None], rows, 0)
    bound = cl.bound(pos, rot, q_mid, delta)
    np.testing.assert_allclose(bound, cl.bound_numpy(pos, rot, q_mid, delta), atol=1e-9)
    # The screen's clipped call (pairs that cannot change the clipped value skipped):
    # the same clip of the same values, so the same verdicts.
    high = 2e-6
    clipped = cl.bound(pos, rot, q_mid, delta, high)
    np.testing.assert_allclose(clipped, cl.bound_numpy(pos, rot, q_mid, delta, high), atol=1e-9)
    np.testing.assert_allclose(clipped, np.clip(bound, 0.0, high), atol=1e-9)
    assert 0 < np.count_nonzero(clipped > 1e-6) < rows
    m.geom_margin[checker._collides] = 1.0
    checked = 0
    tabulated = checker.tables.pairs() | {(b, a) for a, b in checker.tables.pairs()}
    try:
        for i in np.nonzero(bound > 0.0)[0]:
            checker._place(Pose(pos[i], rot[i]))
            for _ in range(3):
                d.qpos[checker._qslice] = q_mid[i] + rng.uniform(-1, 1, q_mid.shape[1]) * delta[i]
                mujoco.mj_kinematics(m, d)
                mujoco.mj_collision(m, d)
                g, dist = d.contact.geom[: d.ncon], d.contact.dist[: d.ncon]
                for (g1, g2), x in zip(g, dist, strict=True):
                    if not checker.counted[g1, g2] or (int(g1), int(g2)) in tabulated:
                        continue
                    assert x >= bound[i] - 1e-9, (checker.names[g1], checker.names[g2])
                    checked += 1
    finally:
        m.geom_margin[checker._collides] = 0.0
    assert checked >= 20


def test_the_screen_gives_the_exact_checks_verdicts_on_seeded_configurations(checker):
    """On seeded configurations near the shipped placement (one-node 'motions' of a
    candidate each, random bases around it): the screen (bound first) and the exact
    check (MuJoCo at every configuration) agree, and the bound spares MuJoCo some."""
    scene = checker.scene
    rng = np.random.default_rng(2)
    n = 120
    q = rng.uniform(scene.robot.lower, scene.robot.upper, (n, 6))
    s = np.zeros(n)
    base = Pose(
        np.asarray(scene.placement.pos) + rng.normal(scale=0.3, size=(n, 3)) * [1, 1, 0],
        np.repeat(np.eye(3)[None], n, 0),
    )
    start, stop = np.arange(n), np.arange(n) + 1
    verdicts, checks = [], []
    for exact in (False, True):
        checker.exact, checker.exact_checks = exact, 0
        try:
            out = checker.screen(base, s, q, np.zeros_like(q), start, stop)
        finally:
            checker.exact = False
        verdicts.append([c is not None for c in out])
        checks.append(checker.exact_checks)
    reference = [checker.first_contact(base[i], q[i : i + 1], s[:1]) is not None for i in range(n)]
    assert verdicts[0] == verdicts[1] == reference
    assert 5 <= sum(reference) <= n - 5
    assert checks[0] < checks[1]


def test_a_cell_geom_of_another_type_is_bounded_by_the_grid(monkeypatch):
    """Cell boxes taken as if they were meshes (not primitives): the fine spheres of the
    robot against the distance grid, compiled equal to numpy, below MuJoCo's distances."""
    import placement.fitness.clearance as clearance_module

    monkeypatch.setattr(clearance_module, "PRIMITIVES", (SPHERE, CAPSULE, CYLINDER))
    checker = CollisionChecker(load_scene(ROOT / "scenes" / "pipe_weld_puma560.yaml"))
    cl = checker.clearance
    assert cl._grid is not None and len(cl.spheres.radius) > 0
    m, d = checker.model, checker.data
    rng = np.random.default_rng(3)
    robot = checker.scene.robot
    rows = 300
    q = rng.uniform(robot.lower, robot.upper, (rows, len(robot.lower)))
    pos = np.asarray(checker.scene.placement.pos) + rng.normal(scale=0.3, size=(rows, 3)) * [
        1.0, 1.0, 0.0
    ]  # fmt: skip
    rot = np.repeat(np.eye(3)[None], rows, 0)
    delta = np.zeros_like(q)
    bound = cl.bound(pos, rot, q, delta)
    np.testing.assert_allclose(bound, cl.bound_numpy(pos, rot, q, delta), atol=1e-9)
    m.geom_margin[checker._collides] = 1.0
    checked = 0
    try:
        for i in np.nonzero(bound > 0.0)[0]:
            checker._place(Pose(pos[i], rot[i]))
            d.qpos[checker._qslice] = q[i]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_collision(m, d)
            for (g1, g2), x in zip(d.contact.geom[: d.ncon], d.contact.dist[: d.ncon], strict=True):
                if checker.counted[g1, g2]:
                    assert x >= bound[i] - 1e-9, (checker.names[g1], checker.names[g2])
                    checked += 1
    finally:
        m.geom_margin[checker._collides] = 0.0
    assert checked >= 20
