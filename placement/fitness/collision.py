"""Collisions of the robot along its motion, with MuJoCo's collision detection.

A :class:`CollisionChecker` holds the assembled workcell (the scene's ``workcell:`` cell,
or the default world) with the robot attached; for each candidate it moves the robot's
base body, puts the arm at configurations along the approximated spline (the nodes and
``samples_per_segment`` points between each pair) and runs ``mj_kinematics`` +
``mj_collision``. A contact counts when it involves a robot geom and penetrates deeper
than ``margin``: robot vs cell, and robot vs itself (parent-child pairs, i.e. adjacent
links, are excluded by MuJoCo). Contacts among the cell's own geoms do not count, nor
the robot's base body resting on a floor plane.

Scene section (see :class:`placement.fitness.problem.CollisionOptions`)::

    collisions: {enabled: true, samples_per_segment: 8, margin: 0.0}
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from placement.cell.workcell import assemble
from placement.fitness.approximation import hermite
from placement.fitness.problem import CollisionOptions, Problem
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_to_quat


@dataclass(frozen=True)
class Contact:
    """The first contact found along a motion.

    Attributes:
        s: Arc length of the configuration [m].
        t: Time along the trajectory [s].
        geom1: Name of the first geom (a robot geom).
        geom2: Name of the other geom.
        depth: Penetration depth [m] (>= 0).
    """

    s: float
    t: float
    geom1: str
    geom2: str
    depth: float

    @property
    def message(self) -> str:
        return (
            f"t={self.t:.3f} s (s={self.s:.4f} m): {self.geom1} touches {self.geom2} "
            f"({self.depth * 1e3:.1f} mm deep)"
        )


def spline_samples(
    s_nodes: np.ndarray, q_nodes: np.ndarray, dq_nodes: np.ndarray, per_segment: int
) -> tuple[np.ndarray, np.ndarray]:
    """Arc lengths (M,) and configurations (M, n): every node and ``per_segment - 1``
    interior points per segment, in order (the serial and batched paths share this)."""
    t = np.arange(per_segment) / per_segment
    s_out, q_out = [], []
    for k in range(len(s_nodes) - 1):
        q, _ = hermite(
            s_nodes[k], s_nodes[k + 1], q_nodes[k], q_nodes[k + 1], dq_nodes[k], dq_nodes[k + 1], t
        )
        s_out.append(s_nodes[k] + t * (s_nodes[k + 1] - s_nodes[k]))
        q_out.append(q)
    s_out.append(s_nodes[-1:])
    q_out.append(q_nodes[-1:])
    return np.concatenate(s_out), np.vstack(q_out)


class CollisionChecker:
    """Robot-vs-cell and robot-vs-robot contacts for any base pose and configurations.

    Assembling the cell is the expensive part (tens of ms): build one checker per run and
    reuse it for every candidate (the evaluators own theirs).

    Args:
        scene: The problem (its workcell, robot, path and ``collisions`` options).
    """

    def __init__(self, scene: Problem):
        self.scene = scene
        self.options: CollisionOptions = scene.collisions or CollisionOptions()
        cell = assemble(scene, Pose.identity(), path_samples=2)
        self.cell = cell
        m = self.model = cell.model
        self.data = mujoco.MjData(m)
        self.base_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, cell.base_body)
        # World pose of the body the robot hangs from (static).
        mujoco.mj_kinematics(m, self.data)
        parent = m.body_parentid[self.base_id]
        self.parent = Pose(
            self.data.xpos[parent].copy(), self.data.xmat[parent].reshape(3, 3).copy()
        )
        robot_bodies = set()
        for b in range(m.nbody):
            a = b
            while a > 0 and a != self.base_id:
                a = m.body_parentid[a]
            if a == self.base_id:
                robot_bodies.add(b)
        self.robot_geom = np.isin(m.geom_bodyid, sorted(robot_bodies))
        # The pedestal standing on a floor plane is not a collision (it never moves).
        self.ignored = (m.geom_bodyid == self.base_id)[:, None] & (
            m.geom_type == mujoco.mjtGeom.mjGEOM_PLANE
        )[None, :]
        self.ignored = self.ignored | self.ignored.T
        self.names = [
            mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom{g}" for g in range(m.ngeom)
        ]
        # MuJoCo never tests geoms welded to the same body (the fixed base and the static
        # cell are both welded to the world), so the base is tested against the cell here,
        # pair by pair, once per candidate (it does not move along the path).
        collides = (m.geom_contype > 0) | (m.geom_conaffinity > 0)
        base_geoms = np.nonzero((m.geom_bodyid == self.base_id) & collides)[0]
        not_plane = m.geom_type != mujoco.mjtGeom.mjGEOM_PLANE
        cell_geoms = np.nonzero(~self.robot_geom & collides & not_plane)[0]
        self.base_pairs = [
            (int(a), int(b))
            for a in base_geoms
            for b in cell_geoms
            if (m.geom_contype[a] & m.geom_conaffinity[b])
            or (m.geom_contype[b] & m.geom_conaffinity[a])
        ]
        self._fromto = np.zeros(6)

    def _place(self, base: Pose) -> None:
        rel = self.parent.inverse() @ base
        self.model.body_pos[self.base_id] = rel.pos
        self.model.body_quat[self.base_id] = mat_to_quat(rel.rot)

    def first_contact(self, base: Pose, q: np.ndarray, s: np.ndarray) -> Contact | None:
        """The first configuration (in the given order) in contact, or None.

        Args:
            base: Robot base pose in the world.
            q: Configurations (M, n) [rad].
            s: Their arc lengths (M,) [m] (for the report).
        """
        m, d = self.model, self.data
        self._place(base)
        adr = self.cell.qpos_adr
        law, length = self.scene.speed_law, self.scene.path.length
        if self.base_pairs and len(q):
            d.qpos[adr] = q[0]
            mujoco.mj_kinematics(m, d)
            for g1, g2 in self.base_pairs:
                dist = mujoco.mj_geomDistance(
                    m, d, g1, g2, self.options.margin + 1e-3, self._fromto
                )
                if -dist > self.options.margin:
                    t = float(law.time(float(s[0]), length))
                    return Contact(float(s[0]), t, self.names[g1], self.names[g2], float(-dist))
        for i in range(len(q)):
            d.qpos[adr] = q[i]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_collision(m, d)
            for c in d.contact[: d.ncon]:
                g1, g2 = int(c.geom1), int(c.geom2)
                if not (self.robot_geom[g1] or self.robot_geom[g2]) or self.ignored[g1, g2]:
                    continue
                if -c.dist <= self.options.margin:
                    continue
                if not self.robot_geom[g1]:
                    g1, g2 = g2, g1
                t = float(law.time(float(s[i]), length))
                return Contact(float(s[i]), t, self.names[g1], self.names[g2], float(-c.dist))
        return None

    def check_nodes(self, base: Pose, nodes: list[Any]) -> Contact | None:
        """First contact along the spline through ``nodes`` (s, q, dq_ds each)."""
        s, q = spline_samples(
            np.array([n.s for n in nodes]),
            np.array([n.q for n in nodes]),
            np.array([n.dq_ds for n in nodes]),
            self.options.samples_per_segment,
        )
        return self.first_contact(base, q, s)
