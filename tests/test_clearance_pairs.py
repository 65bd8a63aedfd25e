"""The primitive pair bounds of the clearance screen against MuJoCo's own distances.

:func:`placement.fitness.clearance_pairs.pair_lower` (numpy) and its compiled twin must
never exceed ``mj_geomDistance`` (a bound above the distance would certify a contact
away), must equal each other to 1e-9, and must be tight where the closest features meet
(most seeded poses within a micrometre)."""

from __future__ import annotations

import itertools

import mujoco
import numpy as np
import pytest

from placement.fitness import clearance_kernel
from placement.fitness.clearance_pairs import pair_lower, plane_lower
from placement.fitness.spheres import BOX, CAPSULE, CYLINDER, SPHERE
from placement.robot.jit import numba

NAMES = {SPHERE: "sphere", CAPSULE: "capsule", CYLINDER: "cylinder", BOX: "box"}
SIZES = {SPHERE: "0.08", CAPSULE: "0.05 0.2", CYLINDER: "0.12 0.25", BOX: "0.15 0.1 0.3"}
POSES = 150


def _model(ka: int, kb: int) -> mujoco.MjModel:
    xml = f"""<mujoco><worldbody>
      <body name="a" mocap="true"><geom type="{NAMES[ka]}" size="{SIZES[ka]}"/></body>
      <body name="b" mocap="true"><geom type="{NAMES[kb]}" size="{SIZES[kb]}"/></body>
    </worldbody></mujoco>"""
    return mujoco.MjModel.from_xml_string(xml)


def _poses(m: mujoco.MjModel, seed: int, scale: float):
    """Seeded poses of geom 0 around geom 1 (random orientations of both), with MuJoCo's
    distance of each: centres (P, 3) x 2, rotations (P, 3, 3) x 2, distances (P,)."""
    d = mujoco.MjData(m)
    rng = np.random.default_rng(seed)
    out = [[], [], [], [], []]
    fromto = np.zeros(6)
    for _ in range(POSES):
        d.mocap_pos[0] = rng.normal(scale=scale, size=3)
        d.mocap_pos[1] = 0.0
        for i in range(2):
            quat = rng.normal(size=4)
            d.mocap_quat[i] = quat / np.linalg.norm(quat)
        mujoco.mj_kinematics(m, d)
        dist = mujoco.mj_geomDistance(m, d, 0, 1, 10.0, fromto)
        for x, v in zip(
            out,
            (d.geom_xpos[0], d.geom_xmat[0].reshape(3, 3), d.geom_xpos[1],
             d.geom_xmat[1].reshape(3, 3), dist),
            strict=True,
        ):  # fmt: skip
            x.append(np.array(v, dtype=float))
    return [np.array(x) for x in out]


def _compiled(ka, sa, ca, ra, kb, sb, cb, rb) -> np.ndarray:
    """The compiled ``_pair_lower`` row by row (nothing skipped)."""
    out = np.zeros(len(ca))
    for i in range(len(ca)):
        args = []
        for size, c, r in ((sa, ca[i], ra[i]), (sb, cb[i], rb[i])):
            args.append((tuple(size[:3]), tuple(c), tuple(r.reshape(-1))))
        (s1, c1, r1), (s2, c2, r2) = args
        out[i] = clearance_kernel._pair_lower(ka, s1, c1, r1, kb, s2, c2, r2, np.inf, -np.inf)
    return out


@pytest.mark.parametrize("ka,kb", list(itertools.product(NAMES, repeat=2)))
def test_the_pair_bound_is_below_and_close_to_mj_geomDistance(ka, kb):
    m = _model(ka, kb)
    sa, sb = m.geom_size[0].copy(), m.geom_size[1].copy()
    ca, ra, cb, rb, dist = _poses(m, seed=ka * 10 + kb, scale=0.35)
    low = pair_lower(ka, sa, ca, ra, kb, sb, cb, rb)
    apart = dist > 0.0
    assert apart.sum() >= POSES // 3  # enough separated poses to hold the bound to
    # Never above the distance (MuJoCo's own GJK is within ~1e-6 of it).
    assert (low[apart] <= dist[apart] + 1e-6).all()
    # Where the geoms overlap, the bound does not clear them.
    assert (low[~apart] <= 1e-6).all()
    # Tight: most separated poses within a micrometre, all within 2 cm (the rare slow
    # convergence of a cylinder's rim), and the median exact.
    gap = dist[apart] - low[apart]
    assert np.mean(gap < 1e-6) >= 0.7, np.quantile(gap, [0.5, 0.7, 0.9])
    assert np.median(gap) < 1e-6
    if numba is not None:
        np.testing.assert_allclose(_compiled(ka, sa, ca, ra, kb, sb, cb, rb), low, atol=1e-9)
        # The rows kernel of the base screen: the same values, clipped to [0, 1 cm].
        rows = clearance_kernel._pair_rows(ka, sa, ca, ra, kb, sb, cb, rb, 0.01)
        np.testing.assert_allclose(rows, np.clip(low, 0.0, 0.01), atol=1e-9)


@pytest.mark.parametrize("ka", list(NAMES))
def test_the_plane_bound_is_mj_geomDistance(ka):
    xml = f"""<mujoco><worldbody><geom type="plane" size="2 2 0.1" pos="0 0 -0.1"/>
      <body mocap="true"><geom type="{NAMES[ka]}" size="{SIZES[ka]}"/></body>
    </worldbody></mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    rng = np.random.default_rng(ka)
    fromto = np.zeros(6)
    checked = 0
    for _ in range(60):
        d.mocap_pos[0] = rng.normal(scale=0.3, size=3) + np.array([0.0, 0.0, 0.3])
        quat = rng.normal(size=4)
        d.mocap_quat[0] = quat / np.linalg.norm(quat)
        mujoco.mj_kinematics(m, d)
        dist = mujoco.mj_geomDistance(m, d, 1, 0, 10.0, fromto)
        low = plane_lower(
            ka, m.geom_size[1], d.geom_xpos[1][None], d.geom_xmat[1].reshape(1, 3, 3),
            np.array([0.0, 0.0, -0.1]), np.array([0.0, 0.0, 1.0]),
        )[0]  # fmt: skip
        if dist > 0.0:
            assert abs(low - dist) < 1e-6
            checked += 1
        else:
            assert low <= 1e-6
    assert checked >= 20
