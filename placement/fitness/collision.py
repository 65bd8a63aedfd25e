"""Collisions of the robot along its motion, with MuJoCo's collision detection.

A :class:`CollisionChecker` holds a collision model of the assembled workcell (the scene's
``workcell:`` cell, or the default world) with the robot attached
(:func:`placement.fitness.collision_model.collision_model`). For each candidate it moves
the robot's base body, puts the arm at configurations of the joint-space spline and runs
``mj_kinematics`` + ``mj_collision``. A contact counts when it involves a robot geom and
penetrates deeper than ``margin``: robot vs cell, and robot vs itself, over the pairs
MuJoCo tests (contype/conaffinity, exclusions, welded groups, parent and child). Adjacent
links (parent and child) never count: MuJoCo skips those pairs itself except below a body
welded to the world (the robot's base), so the model excludes the base and its children
explicitly. Contacts among the cell's own geoms do not count, nor the robot's base body
resting on a floor plane. The base (and whatever is welded to it) is tested against the
cell apart, once per candidate (:meth:`CollisionChecker.base_contact`), since MuJoCo never
tests two geoms that are both welded to the world.

Two checks of a motion give the same verdict:

- the **full check** (:meth:`CollisionChecker.full_check`, the reference): every
  configuration of :meth:`CollisionChecker.full_grid`, i.e. the nodes,
  ``samples_per_segment - 1`` points between each pair of nodes, and the spline at every
  :data:`REPLAY_STEP` of time under the speed law, the instants at which ``placement
  validate`` replays collisions (so a motion the full check passes has no contact at the
  replay's instants either);
- the **screen** (:meth:`CollisionChecker.screen`, what the fitness runs,
  :mod:`placement.fitness.collision_screen`): the same configurations, each either
  certified free by the sphere bound of :mod:`placement.fitness.clearance` or checked by
  MuJoCo, vectorized over candidates and pieces of motion.

Robot geom pairs whose distance follows one joint alone are tabulated over the joint
range when the checker is built (:mod:`placement.fitness.collision_tables`); the pairs
that touch nowhere in that range (all of them on the PUMA 560 models) are left out of the
model, for the screen, the full check and the replay alike.

Scene section (see :class:`placement.fitness.problem.CollisionOptions`)::

    collisions: {enabled: true, samples_per_segment: 8, margin: 0.0}
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np

from placement.cell.workcell import assemble
from placement.errors import CellError
from placement.fitness.clearance import Clearance
from placement.fitness.collision_model import (
    FLOOR_GEOM,
    collision_model,
    floor_height,
    subtree,
)
from placement.fitness.collision_samples import (
    MARKER_STEP,
    REPLAY_DT,
    REPLAY_STEP,
    hermite_rows,
    replay_arc_lengths,
    replay_times,
    spline_samples,
)
from placement.fitness.collision_screen import CollisionScreen, Contact
from placement.fitness.collision_tables import JointTables, joint_table
from placement.fitness.problem import CollisionOptions, Problem
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_to_quat

__all__ = [
    "FLOOR_GEOM",
    "MARKER_STEP",
    "REPLAY_DT",
    "REPLAY_STEP",
    "CollisionChecker",
    "Contact",
    "replay_arc_lengths",
    "replay_times",
    "spline_samples",
]


class CollisionChecker(CollisionScreen):
    """Robot-vs-cell and robot-vs-robot contacts for any base pose and configurations.

    Assembling the cell is the expensive part (tens of ms): build one checker per run and
    reuse it for every candidate (the evaluators own theirs). The screen's methods
    (:meth:`screen`, :meth:`check_nodes`) are those of
    :class:`placement.fitness.collision_screen.CollisionScreen`.

    Args:
        scene: The problem (its workcell, robot, path, speed law and ``collisions``
            options; without options the defaults of :class:`CollisionOptions`).
    """

    def __init__(self, scene: Problem):
        self.scene = scene
        self.options: CollisionOptions = scene.collisions or CollisionOptions()
        try:
            cell = assemble(scene, Pose.identity(), collision_only=True)
        except CellError:  # e.g. a moving cell body whose mass came from visual geoms
            cell = assemble(scene, Pose.identity(), path_samples=2)
        self.cell = cell
        # Without a workcell the floor is the plane the base stands on (it moves with it).
        self.floor = None if scene.workcell.model is not None else floor_height(cell)
        m, tabulated = collision_model(cell, floor=self.floor)
        self._fromto = np.zeros(6)
        # Single-joint pairs: tabulated; those that touch nowhere in their table's range
        # (the joint range and TABLE_PAD beyond) are excluded from the model altogether.
        d = mujoco.MjData(m)
        robot = scene.robot
        tables = []
        for g1, g2, joint in tabulated:
            i = cell.joint_names.index(joint) if joint is not None else -1
            limits = (float(robot.lower[i]), float(robot.upper[i])) if i >= 0 else (0.0, 0.0)
            tables.append(joint_table(m, d, (g1, g2), joint, i, limits))
        body = m.geom_bodyid
        touch = {(body[t.g1], body[t.g2]) for t in tables if t.least + self.options.margin <= 0}
        never = {(body[t.g1], body[t.g2]) for t in tables} - touch
        if never:
            m, _ = collision_model(cell, never, self.floor)
        self.model = m
        kept = [t for t in tables if (body[t.g1], body[t.g2]) in touch]
        self.tables = JointTables(m, kept, self.options.margin)
        self.data = mujoco.MjData(m)
        self.base_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, cell.base_body)
        joints = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n) for n in cell.joint_names]
        self.qpos_adr = m.jnt_qposadr[np.array(joints)].copy()
        a0 = int(self.qpos_adr[0])
        contiguous = np.array_equal(self.qpos_adr, np.arange(a0, a0 + len(joints)))
        self._qslice: Any = slice(a0, a0 + len(joints)) if contiguous else self.qpos_adr
        # World pose of the body the robot hangs from (static).
        mujoco.mj_kinematics(m, self.data)
        parent = m.body_parentid[self.base_id]
        self.parent = Pose(
            self.data.xpos[parent].copy(), self.data.xmat[parent].reshape(3, 3).copy()
        )
        self.robot_geom = np.isin(m.geom_bodyid, subtree(m, self.base_id))
        self.floor_id = -1
        if self.floor is not None:
            self.floor_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, FLOOR_GEOM)
            self.robot_geom[self.floor_id] = False  # on the base body, but not the robot
        collides = (m.geom_contype > 0) | (m.geom_conaffinity > 0)
        self._collides = np.nonzero(collides)[0]
        is_plane = m.geom_type == mujoco.mjtGeom.mjGEOM_PLANE
        # The pedestal standing on a floor plane is not a collision (it never moves).
        ignored = (m.geom_bodyid == self.base_id)[:, None] & is_plane[None, :]
        self.ignored = ignored | ignored.T
        robot = self.robot_geom
        self.counted = (robot[:, None] | robot[None, :]) & ~self.ignored
        # Every contact mj_collision reports is a counted one, unless the cell has moving
        # bodies (cell vs cell) or the base moves (base vs a floor plane): then filter.
        static_cell = np.all(m.body_weldid[m.geom_bodyid[~robot & collides]] == 0)
        self._filter = not static_cell or m.body_weldid[self.base_id] != 0
        self.names = [
            mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom{g}" for g in range(m.ngeom)
        ]
        # MuJoCo never tests two geoms welded to the world (the fixed base and the static
        # cell are both), so those are tested here, pair by pair, once per candidate.
        welded = m.body_weldid[m.geom_bodyid] == 0
        base_geoms = np.nonzero(robot & welded & collides)[0]
        cell_geoms = np.nonzero(~robot & collides & ~is_plane)[0]
        self.base_pairs = [
            (int(a), int(b))
            for a in base_geoms
            for b in cell_geoms
            if (m.geom_contype[a] & m.geom_conaffinity[b])
            or (m.geom_contype[b] & m.geom_conaffinity[a])
        ]
        # Bounding spheres of those pairs (the base geoms in the base body's frame, the
        # cell geoms in the world) skip the pairs that are far apart.
        data = self.data
        base_pose = Pose(data.xpos[self.base_id].copy(), data.xmat[self.base_id].reshape(3, 3))
        self._pair_a = np.array([a for a, _ in self.base_pairs], dtype=int)
        self._pair_b = np.array([b for _, b in self.base_pairs], dtype=int)
        self._a_local = np.einsum(
            "ij,kj->ki", base_pose.rot.T, data.geom_xpos[self._pair_a] - base_pose.pos
        )
        self._b_world = data.geom_xpos[self._pair_b].copy()
        self._reach = m.geom_rbound[self._pair_a] + m.geom_rbound[self._pair_b]
        self._clearance: Clearance | bool | None = False  # built on first use
        self.exact_checks = 0  # configurations the screen sent to MuJoCo
        self._s_replay = replay_arc_lengths(scene)

    # ------------------------------------------------------------------ low level

    def _relative(self, base: Pose) -> tuple[np.ndarray, np.ndarray]:
        """Base body pos (..., 3) and quat (..., 4) in its parent's frame."""
        rel = self.parent.inverse() @ base
        return np.asarray(rel.pos, dtype=float), mat_to_quat(rel.rot)

    def _place(self, base: Pose) -> None:
        pos, quat = self._relative(base)
        self.model.body_pos[self.base_id] = pos
        self.model.body_quat[self.base_id] = quat

    def _set_margin(self, margin: float) -> None:
        self.model.geom_margin[self._collides] = margin

    def _near_pairs(self, base: Pose) -> np.ndarray:
        """Indices of the base pairs whose bounding spheres meet, per base (P,) -> (P, k)."""
        pos = np.atleast_2d(base.pos)
        rot = base.rot.reshape(-1, 3, 3)
        a = pos[:, None] + np.einsum("pij,kj->pki", rot, self._a_local)
        gap = np.linalg.norm(a - self._b_world[None], axis=2) - self._reach[None]
        return gap <= self.options.margin + 1e-3

    def _contact_here(self, s: float) -> Contact | None:
        """The deepest counted contact of the configuration in ``self.data``, or None."""
        d = self.data
        n = d.ncon
        if not n:
            return None
        g = d.contact.geom[:n]
        dist = d.contact.dist[:n]
        ok = self.counted[g[:, 0], g[:, 1]] & (-dist > self.options.margin)
        if not ok.any():
            return None
        i = int(np.nonzero(ok)[0][np.argmin(dist[ok])])
        g1, g2 = int(g[i, 0]), int(g[i, 1])
        if not self.robot_geom[g1]:
            g1, g2 = g2, g1
        t = float(self.scene.speed_law.time(float(s), self.scene.path.length))
        return Contact(float(s), t, self.names[g1], self.names[g2], float(-dist[i]))

    def base_contact(self, base: Pose, q: np.ndarray, s: float = 0.0) -> Contact | None:
        """The base (and what is welded to it) against the cell, at one base pose.

        Args:
            base: Robot base pose in the world.
            q: A configuration (n,) [rad] (the base does not depend on it).
            s: Arc length to report [m].
        """
        near = np.nonzero(self._near_pairs(base)[0])[0] if self.base_pairs else []
        if not len(near):
            return None
        m, d = self.model, self.data
        self._place(base)
        d.qpos[self._qslice] = q
        mujoco.mj_kinematics(m, d)
        margin = self.options.margin
        for k in near:
            g1, g2 = self.base_pairs[k]
            dist = mujoco.mj_geomDistance(m, d, g1, g2, margin + 1e-3, self._fromto)
            if -dist > margin:
                t = float(self.scene.speed_law.time(float(s), self.scene.path.length))
                return Contact(float(s), t, self.names[g1], self.names[g2], float(-dist))
        return None

    # ------------------------------------------------------------------ the full check

    def first_contact(self, base: Pose, q: np.ndarray, s: np.ndarray) -> Contact | None:
        """The first configuration (in the given order) in contact, or None.

        The base against the cell first (once), then every configuration.

        Args:
            base: Robot base pose in the world.
            q: Configurations (M, n) [rad].
            s: Their arc lengths (M,) [m] (for the report).
        """
        if not len(q):
            return None
        contact = self.base_contact(base, q[0], float(s[0]))
        if contact is not None:
            return contact
        m, d = self.model, self.data
        self._place(base)
        self._set_margin(0.0)
        qs = self._qslice
        kin, col = mujoco.mj_kinematics, mujoco.mj_collision
        for i in range(len(q)):
            d.qpos[qs] = q[i]
            kin(m, d)
            col(m, d)
            if d.ncon:
                contact = self._contact_here(float(s[i]))
                if contact is not None:
                    return contact
        return None

    def full_grid(
        self, s_nodes: np.ndarray, q_nodes: np.ndarray, dq_nodes: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """The configurations of the full check, in order of arc length.

        The nodes, ``samples_per_segment - 1`` points between each pair
        (:func:`spline_samples`) and the spline at every replay instant
        (:func:`replay_times` under the speed law).

        Returns:
            Arc lengths (M,) [m] and configurations (M, n) [rad].
        """
        s_k, q_k = spline_samples(s_nodes, q_nodes, dq_nodes, self.options.samples_per_segment)
        eps = 1e-12 * max(float(s_nodes[-1]), 1.0)
        r = self._s_replay
        r = r[(r > s_nodes[0] + eps) & (r < s_nodes[-1] - eps)]
        near = np.searchsorted(s_k, r)
        lo = np.abs(r - s_k[np.clip(near - 1, 0, len(s_k) - 1)])
        hi = np.abs(r - s_k[np.clip(near, 0, len(s_k) - 1)])
        r = r[np.minimum(lo, hi) > eps]
        seg = np.clip(np.searchsorted(s_nodes, r, side="right") - 1, 0, len(s_nodes) - 2)
        h = s_nodes[seg + 1] - s_nodes[seg]
        q_r = hermite_rows(
            h, q_nodes[seg], q_nodes[seg + 1], dq_nodes[seg], dq_nodes[seg + 1],
            (r - s_nodes[seg]) / h,
        )  # fmt: skip
        s_all = np.concatenate([s_k, r])
        order = np.argsort(s_all, kind="stable")
        return s_all[order], np.vstack([q_k, q_r])[order]

    def full_check(
        self, base: Pose, s_nodes: np.ndarray, q_nodes: np.ndarray, dq_nodes: np.ndarray
    ) -> Contact | None:
        """The reference verdict: the first contact over :meth:`full_grid`, or None."""
        s, q = self.full_grid(s_nodes, q_nodes, dq_nodes)
        return self.first_contact(base, q, s)
