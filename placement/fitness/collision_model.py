"""The collision model of a workcell with the robot in it, and its robot geom pairs.

:func:`collision_model` compiles the assembled cell (collision geometry alone, see
:func:`placement.cell.workcell.assemble`) with the project's contact rules: the robot's
parent-child pairs below a body welded to the world excluded (MuJoCo skips parent-child
pairs itself except there; the base and its first link touch by design), a floor plane on
the base body for a scene without a workcell (:data:`FLOOR_GEOM`, :func:`floor_height`),
and the robot geom pairs whose distance follows one joint (:func:`single_joint_pairs`)
made explicit pairs, bounded by the tables of :mod:`placement.fitness.collision_tables`.
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np

from placement.fitness.spheres import geom_support

FLOOR_GEOM = "floor"
"""Name of the floor plane under the base of a scene without a workcell."""


def floor_height(cell: Any) -> float:
    """Height [m] along the base z axis, in the base frame, of the plane the robot's
    base stands on: the lowest point of the base body's collision geoms (0 without
    any). The cell is assembled with the base at the identity."""
    m = cell.model
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    base = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, cell.base_body)
    pos, rot = d.xpos[base], d.xmat[base].reshape(3, 3)
    down = -rot[:, 2]
    lows = [
        -geom_support(m, d, g, down) - pos @ down
        for g in range(m.ngeom)
        if m.geom_bodyid[g] == base
        and (m.geom_contype[g] or m.geom_conaffinity[g])
        and m.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE
    ]
    return min(lows) if lows else 0.0


def collision_model(
    cell: Any, never: set[tuple[int, int]] = frozenset(), floor: float | None = None
) -> tuple[mujoco.MjModel, list[tuple[str, str, str | None]]]:
    """The assembled cell (collision geometry alone, see
    :func:`placement.cell.workcell.assemble`); with ``floor`` (no workcell), the
    default world's ground replaced by :data:`FLOOR_GEOM`, a plane on the robot's base
    body ``floor`` [m] below its origin along its z axis; with the robot's parent-child pairs
    below a body welded to the world excluded (MuJoCo skips parent-child pairs itself
    except there; the base and its first link touch by design), and the robot's body
    pairs whose relative pose follows one joint (:func:`single_joint_pairs`) made
    explicit pairs without margin, so that MuJoCo reports them only in contact (the
    screen bounds them by a table); the body pairs in ``never`` (ids) are excluded."""
    full = cell.model
    base_id = mujoco.mj_name2id(full, mujoco.mjtObj.mjOBJ_BODY, cell.base_body)
    spec = cell.spec.copy()
    if floor is not None:
        ground = spec.geom(FLOOR_GEOM)  # the default world's ground plane
        if ground is not None:
            spec.delete(ground)
        spec.body(cell.base_body).add_geom(
            name=FLOOR_GEOM, type=mujoco.mjtGeom.mjGEOM_PLANE, pos=[0.0, 0.0, floor],
            size=[0.0, 0.0, 0.05],
        )  # fmt: skip

    def name(b: int) -> str:
        return mujoco.mj_id2name(full, mujoco.mjtObj.mjOBJ_BODY, int(b))

    for b in subtree(full, base_id):
        parent = int(full.body_parentid[b])
        if b != base_id and full.body_weldid[b] != 0 and full.body_weldid[parent] == 0:
            spec.add_exclude(bodyname1=name(parent), bodyname2=name(b))
    tabulated = single_joint_pairs(full, base_id)
    for g1, g2, _ in tabulated:
        bodies = tuple(
            full.geom_bodyid[mujoco.mj_name2id(full, mujoco.mjtObj.mjOBJ_GEOM, g)] for g in (g1, g2)
        )
        if bodies not in never:
            spec.add_pair(geomname1=g1, geomname2=g2, margin=0.0, gap=0.0)
    for b1, b2 in never:
        spec.add_exclude(bodyname1=name(b1), bodyname2=name(b2))
    return spec.compile(), tabulated


def dynamic_pair(m: mujoco.MjModel, b1: int, b2: int) -> bool:
    """Whether MuJoCo's collision detection tests bodies b1 and b2 at all: not welded
    together, and not parent and child (its rule, on welded groups of bodies)."""
    w1, w2 = m.body_weldid[b1], m.body_weldid[b2]
    if w1 == w2:
        return False
    p1, p2 = m.body_weldid[m.body_parentid[w1]], m.body_weldid[m.body_parentid[w2]]
    filtered = not m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_FILTERPARENT
    return not (filtered and w1 and w2 and (w1 == p2 or w2 == p1))


def single_joint_pairs(m: mujoco.MjModel, base_id: int) -> list[tuple[str, str, str | None]]:
    """Geom pairs of the robot whose distance is a function of one joint (or none).

    For two moving robot bodies, one below the other and not parent and child, the
    relative pose follows the hinges on the bodies after the upper one down to the
    lower one. A hinge on the lower body itself that spins its geoms about their own
    axis (spheres centred on the axis, capsules and cylinders along it) does not change
    it. When one hinge at most remains, every geom pair of the two bodies that MuJoCo
    would collide is listed (no pair of bodies with an explicit ``<pair>`` already,
    or with an unnamed geom), with the name of that hinge (None: a constant distance).
    """
    names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(m.ngeom)]
    collides = (m.geom_contype > 0) | (m.geom_conaffinity > 0)
    moving = [b for b in subtree(m, base_id) if m.body_weldid[b] != 0]
    own = {int(m.pair_geom1[i]) for i in range(m.npair)}
    own |= {int(m.pair_geom2[i]) for i in range(m.npair)}

    def geoms(b: int) -> list[int]:
        return [g for g in range(m.ngeom) if m.geom_bodyid[g] == b and collides[g]]

    def spins(j: int, b: int) -> bool:
        if int(m.jnt_type[j]) != int(mujoco.mjtJoint.mjJNT_HINGE) or m.jnt_bodyid[j] != b:
            return False
        axis, anchor = m.jnt_axis[j], m.jnt_pos[j]
        for g in geoms(b):
            off = m.geom_pos[g] - anchor
            if np.linalg.norm(off - (off @ axis) * axis) > 1e-9:
                return False
            if int(m.geom_type[g]) == int(mujoco.mjtGeom.mjGEOM_SPHERE):
                continue
            if int(m.geom_type[g]) not in (
                int(mujoco.mjtGeom.mjGEOM_CAPSULE),
                int(mujoco.mjtGeom.mjGEOM_CYLINDER),
            ):
                return False
            rot = np.zeros(9)
            mujoco.mju_quat2Mat(rot, m.geom_quat[g])
            if np.linalg.norm(np.cross(rot.reshape(3, 3)[:, 2], axis)) > 1e-9:
                return False
        return True

    out = []
    for lower in moving:
        chain = []
        b = lower
        while b != base_id and b > 0:
            chain.append(b)
            b = m.body_parentid[b]
        for depth, upper in enumerate(chain[1:], start=1):
            if upper not in moving or not dynamic_pair(m, upper, lower):
                continue
            between = chain[:depth]
            hinges = [
                j
                for x in between
                for j in range(m.body_jntadr[x], m.body_jntadr[x] + m.body_jntnum[x])
                if not spins(j, lower)
            ]
            if len(hinges) > 1 or any(
                int(m.jnt_type[j]) != int(mujoco.mjtJoint.mjJNT_HINGE) for j in hinges
            ):
                continue
            pairs = [
                (a, c)
                for a in geoms(upper)
                for c in geoms(lower)
                if (m.geom_contype[a] & m.geom_conaffinity[c])
                or (m.geom_contype[c] & m.geom_conaffinity[a])
            ]
            if not pairs or any(g in own or not names[g] for p in pairs for g in p):
                continue
            joint = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, hinges[0]) if hinges else None
            out += [(names[a], names[c], joint) for a, c in pairs]
    return out


def subtree(m: mujoco.MjModel, root: int) -> list[int]:
    out = []
    for b in range(m.nbody):
        a = b
        while a > 0 and a != root:
            a = m.body_parentid[a]
        if a == root:
            out.append(b)
    return out
