"""Collisions of the robot along its motion, with MuJoCo's collision detection.

A :class:`CollisionChecker` holds a collision model of the assembled workcell (the scene's
``workcell:`` cell, or the default world) with the robot attached: the assembly of
:func:`placement.cell.workcell.assemble` with only the geoms that can collide. For
each candidate it moves the robot's base body, puts the arm at configurations of the
joint-space spline and runs ``mj_kinematics`` + ``mj_collision``. A contact counts when it
involves a robot geom and penetrates deeper than ``margin``: robot vs cell, and robot vs
itself. Adjacent links (parent and child) never count: MuJoCo skips those pairs itself
except below a body welded to the world (the robot's base), so the checker excludes the
base and its children explicitly. Contacts among the cell's own geoms do not count, nor
the robot's base body resting on a floor plane. The base (and whatever is welded to it)
is tested against the cell apart, once per candidate (:meth:`CollisionChecker.base_contact`),
since MuJoCo never tests two geoms that are both welded to the world.

Two checks of a motion give the same verdict:

- the **full check** (:meth:`CollisionChecker.full_check`, the reference): every
  configuration of :meth:`CollisionChecker.full_grid`, i.e. the nodes,
  ``samples_per_segment - 1`` points between each pair of nodes, and the spline at every
  :data:`REPLAY_STEP` of time under the speed law, the instants at which ``placement
  validate`` replays collisions (so a motion the full check passes has no contact at the
  replay's instants either);
- the **screen** (:meth:`CollisionChecker.screen`, what the fitness runs): the base first,
  then the nodes, then the configurations of the full grid in bisection order, where an
  interval between two configurations already checked is skipped when both are farther
  from any counted contact than ``screen_ratio`` times the arc length between them (MuJoCo
  reports those distances for the pairs within a margin). A contact the screen finds is
  one of the full check's. Whether a skipped interval can hide a contact depends on how
  fast the robot approaches the cell or itself; the default ``screen_ratio`` = 0.25 is
  twice the smallest ratio with which the screen gave the full check's verdict on every
  seeded grazing candidate of both shipped scenes (0.12; see ``tests/test_collision.py``,
  ``docs/performance.md``).

Robot geom pairs whose distance follows one joint alone are tabulated over the joint
range (:data:`TABLE_PAD` beyond it) when the checker is built; the pairs that touch
nowhere in that range (all of them on the PUMA 560 models) are left out of the model, for
the screen, the full check and the replay alike.

Scene section (see :class:`placement.fitness.problem.CollisionOptions`)::

    collisions: {enabled: true, samples_per_segment: 8, margin: 0.0}
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from placement.cell.workcell import assemble
from placement.errors import CellError, NoTrajectoryError
from placement.fitness.approximation import hermite, hermite_segments
from placement.fitness.clearance import Clearance
from placement.fitness.problem import CollisionOptions, Problem
from placement.fitness.spheres import geom_support
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_to_quat

REPLAY_DT = 0.001
"""Time step of the validation replay [s] (``placement.sim.validate.DEFAULT_DT``)."""
REPLAY_STEP = 0.005
"""Largest spacing of its collision samples [s] (``placement.sim.validate.COLLISION_STEP``)."""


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
    """Arc lengths (M,) [m] and configurations (M, n) [rad]: every node and
    ``per_segment - 1`` interior points per segment, in order."""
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


MARKER_STEP = 0.005
"""Arc-length spacing [m] of the replay samples of a law with no timing yet (the
``time_optimal`` marker, timed per placement; its own replay checks its instants)."""


def replay_arc_lengths(scene: Problem) -> np.ndarray:
    """The arc lengths [m] of the instants ``placement validate`` checks collisions at
    (:func:`replay_times` under the scene's speed law); every :data:`MARKER_STEP` of path
    for a speed law that has no timing before a placement is given."""
    law, length = scene.speed_law, scene.path.length
    try:
        duration = float(law.duration(length))
    except NoTrajectoryError:
        return np.linspace(0.0, length, max(2, math.ceil(length / MARKER_STEP) + 1))
    return np.asarray(law.arc_length(replay_times(duration), length), dtype=float)


def replay_times(duration: float, dt: float = REPLAY_DT, step: float = REPLAY_STEP) -> np.ndarray:
    """The instants [s] at which ``placement validate`` (default ``dt``) checks collisions:
    a replay every ``dt`` from 0 to ``duration``, subsampled no more than ``step`` apart,
    the last instant always included."""
    count = max(2, math.ceil(duration / dt - 1e-9) + 1)
    times = np.linspace(0.0, duration, count)
    stride = max(1, math.floor(step / float(times[1] - times[0]) + 1e-9))
    idx = np.arange(0, count, stride)
    if idx[-1] != count - 1:
        idx = np.append(idx, count - 1)
    return times[idx]


def _hermite_rows(
    h: np.ndarray, q0: np.ndarray, q1: np.ndarray, d0: np.ndarray, d1: np.ndarray, t: np.ndarray
) -> np.ndarray:
    """Eq. (8)-(9) per row: q (R, n) [rad] at fraction t (R,) of segments of length h (R,)
    [m] (:func:`placement.fitness.approximation.hermite_segments`, one fraction a row)."""
    return hermite_segments(h, q0, q1, d0, d1, np.asarray(t)[:, None])[0][:, 0]


def _hull(
    h: np.ndarray,
    q0: np.ndarray,
    q1: np.ndarray,
    d0: np.ndarray,
    d1: np.ndarray,
    ta: np.ndarray,
    tb: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Range (lo, hi) (R, n) [rad] of the spline between fractions ta and tb (R,) of
    segments of length h (R,) [m]: the convex hull of the Bezier points of that piece."""
    q, dqds = hermite_segments(h, q0, q1, d0, d1, np.stack([ta, tb], axis=1))
    qa, qb = q[:, 0], q[:, 1]
    third = ((tb - ta) * h / 3.0)[:, None]
    pa = qa + third * dqds[:, 0]
    pb = qb - third * dqds[:, 1]
    pad = 1e-9
    lo = np.minimum(np.minimum(qa, qb), np.minimum(pa, pb)) - pad
    hi = np.maximum(np.maximum(qa, qb), np.maximum(pa, pb)) + pad
    return lo, hi


BOUND_EPS = 1e-6
"""A piece of motion is certified free when its clearance bound exceeds this [m] (the
slack covers rounding between the bound and MuJoCo's distances)."""
LEAF_POINTS = 8
"""A piece with at most this many configurations of the full grid is checked point by
point (bounded alone, then MuJoCo)."""

FLOOR_GEOM = "floor"
"""Name of the floor plane under the base of a scene without a workcell."""

TABLE_SIZE = 4096
"""Samples of a single-joint pair's distance over its joint's range."""
TABLE_PAD = 0.2
"""Margin of those tables beyond the joint range [rad]."""


class _Table:
    """The distance of a robot geom pair that depends on one joint q_j (or on none).

    ``values[i]`` is the distance [m] at q_j = ``start + i step``; between two samples it
    is at least the smaller one minus ``slack`` (the geom's farthest point from the axis
    times step / 2). :meth:`lower_bound` gives the least distance over q_j ranges, by a
    sparse table of minima.
    """

    def __init__(self, g1, g2, joint, start, step, slack, values):
        self.g1, self.g2, self.joint = g1, g2, joint
        self.start, self.step, self.slack = start, step, slack
        values = np.asarray(values, dtype=float)
        self.least = float(values.min()) - slack
        levels = [values]
        while 2 ** len(levels) <= len(values):
            prev, w = levels[-1], 2 ** (len(levels) - 1)
            levels.append(np.minimum(prev[:-w], prev[w:]))
        self.levels = np.full((len(levels), len(values)), np.inf)
        for i, level in enumerate(levels):
            self.levels[i, : len(level)] = level

    def lower_bound(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """Least distance [m] for q_j anywhere in [lo, hi] (R,) [rad]; -inf off the table."""
        if self.joint < 0:
            return np.full(len(lo), self.least)
        n = self.levels.shape[1]
        i0 = np.floor((lo - self.start) / self.step).astype(int)
        i1 = np.ceil((hi - self.start) / self.step).astype(int)
        inside = (i0 >= 0) & (i1 <= n - 1)
        i0, i1 = np.clip(i0, 0, n - 1), np.clip(np.maximum(i1, i0), 0, n - 1)
        k = np.floor(np.log2(i1 - i0 + 1)).astype(int)
        least = np.minimum(self.levels[k, i0], self.levels[k, i1 - (1 << k) + 1])
        return np.where(inside, least - self.slack, -np.inf)


class CollisionChecker:
    """Robot-vs-cell and robot-vs-robot contacts for any base pose and configurations.

    Assembling the cell is the expensive part (tens of ms): build one checker per run and
    reuse it for every candidate (the evaluators own theirs).

    Attributes:
        prefilter: In the screen's bisection, skip MuJoCo at a configuration where the
            sphere bound of :mod:`placement.fitness.clearance` exceeds the margin MuJoCo
            would report within (and no tabulated pair can touch): MuJoCo would report
            nothing there (default False: on the shipped cells the bound costs more than
            the MuJoCo calls it saves; see docs/performance.md).
        bounded: Screen by certifying pieces of motion with the bound instead
            (:meth:`_screen_bounded`: every full-grid configuration certified free or
            checked exactly, the full check's verdict by construction; slower than the
            prefiltered bisection on the shipped cells today, so off by default).

    Args:
        scene: The problem (its workcell, robot, path, speed law and ``collisions``
            options; without options the defaults of :class:`CollisionOptions`).
    """

    bounded: bool = False
    prefilter: bool = False

    def __init__(self, scene: Problem):
        self.scene = scene
        self.options: CollisionOptions = scene.collisions or CollisionOptions()
        try:
            cell = assemble(scene, Pose.identity(), collision_only=True)
        except CellError:  # e.g. a moving cell body whose mass came from visual geoms
            cell = assemble(scene, Pose.identity(), path_samples=2)
        self.cell = cell
        # Without a workcell the floor is the plane the base stands on (it moves with it).
        self.floor = None if scene.workcell.model is not None else self._support(cell)
        m, tabulated = self._collision_model(cell, floor=self.floor)
        self.model = m
        self.data = mujoco.MjData(m)
        self._fromto = np.zeros(6)
        # Single-joint pairs: tabulated; those that touch nowhere in their table's range
        # (the joint range and TABLE_PAD beyond) are excluded from the model altogether.
        tables = [self._table(g1, g2, j, cell.joint_names) for g1, g2, j in tabulated]
        body = m.geom_bodyid
        touch = {(body[t.g1], body[t.g2]) for t in tables if t.least + self.options.margin <= 0}
        never = {(body[t.g1], body[t.g2]) for t in tables} - touch
        if never:
            m, _ = self._collision_model(cell, never, self.floor)
            self.model = m
        self._tables = [t for t in tables if (body[t.g1], body[t.g2]) in touch]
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
        robot_bodies = self._subtree(m, self.base_id)
        self.robot_geom = np.isin(m.geom_bodyid, robot_bodies)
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
        self.exact_checks = 0  # configurations the bounded screen sent to MuJoCo
        self._blocks: list[tuple[np.ndarray, np.ndarray]] | None = None
        self._world: tuple[np.ndarray, np.ndarray] | None = None  # bases of a screen
        self._s_replay = replay_arc_lengths(scene)

    @staticmethod
    def _support(cell: Any) -> float:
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

    @classmethod
    def _collision_model(
        cls, cell: Any, never: set[tuple[int, int]] = frozenset(), floor: float | None = None
    ) -> tuple[mujoco.MjModel, list[tuple[str, str, str | None]]]:
        """The assembled cell (collision geometry alone, see
        :func:`placement.cell.workcell.assemble`); with ``floor`` (no workcell), the
        default world's ground replaced by :data:`FLOOR_GEOM`, a plane on the robot's base
        body ``floor`` [m] below its origin along its z axis; with the robot's parent-child pairs
        below a body welded to the world excluded (MuJoCo skips parent-child pairs itself
        except there; the base and its first link touch by design), and the robot's body
        pairs whose relative pose follows one joint (:meth:`_single_joint_pairs`) made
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

        for b in cls._subtree(full, base_id):
            parent = int(full.body_parentid[b])
            if b != base_id and full.body_weldid[b] != 0 and full.body_weldid[parent] == 0:
                spec.add_exclude(bodyname1=name(parent), bodyname2=name(b))
        tabulated = cls._single_joint_pairs(full, base_id)
        for g1, g2, _ in tabulated:
            bodies = tuple(
                full.geom_bodyid[mujoco.mj_name2id(full, mujoco.mjtObj.mjOBJ_GEOM, g)]
                for g in (g1, g2)
            )
            if bodies not in never:
                spec.add_pair(geomname1=g1, geomname2=g2, margin=0.0, gap=0.0)
        for b1, b2 in never:
            spec.add_exclude(bodyname1=name(b1), bodyname2=name(b2))
        return spec.compile(), tabulated

    def _table(self, name1: str, name2: str, joint: str | None, joints: list[str]) -> _Table:
        """The distance of a single-joint pair over its joint's range (see :class:`_Table`)."""
        m, d = self.model, self.data
        g1 = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name1)
        g2 = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name2)
        far = 1e3 * max(float(m.stat.extent), 1.0)
        d.qpos[:] = m.qpos0
        if joint is None:
            mujoco.mj_kinematics(m, d)
            value = mujoco.mj_geomDistance(m, d, g1, g2, far, self._fromto)
            return _Table(g1, g2, -1, 0.0, 1.0, 0.0, np.array([value]))
        index = joints.index(joint)
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, joint)
        lo, hi = (
            self.scene.robot.lower[index] - TABLE_PAD,
            self.scene.robot.upper[index] + TABLE_PAD,
        )
        grid = np.linspace(lo, hi, TABLE_SIZE)
        adr = int(m.jnt_qposadr[j])
        values = np.empty(TABLE_SIZE)
        for i, v in enumerate(grid):
            d.qpos[adr] = v
            mujoco.mj_kinematics(m, d)
            values[i] = mujoco.mj_geomDistance(m, d, g1, g2, far, self._fromto)
        # Lipschitz constant: the farthest point of the moving geom from the joint axis.
        axis, anchor = d.xaxis[j], d.xanchor[j]
        off = d.geom_xpos[g2] - anchor
        radius = float(np.linalg.norm(off - (off @ axis) * axis) + m.geom_rbound[g2])
        step = float(grid[1] - grid[0])
        return _Table(g1, g2, index, float(lo), step, 0.5 * radius * step, values)

    @staticmethod
    def _dynamic_pair(m: mujoco.MjModel, b1: int, b2: int) -> bool:
        """Whether MuJoCo's collision detection tests bodies b1 and b2 at all: not welded
        together, and not parent and child (its rule, on welded groups of bodies)."""
        w1, w2 = m.body_weldid[b1], m.body_weldid[b2]
        if w1 == w2:
            return False
        p1, p2 = m.body_weldid[m.body_parentid[w1]], m.body_weldid[m.body_parentid[w2]]
        filtered = not m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_FILTERPARENT
        return not (filtered and w1 and w2 and (w1 == p2 or w2 == p1))

    @classmethod
    def _single_joint_pairs(
        cls, m: mujoco.MjModel, base_id: int
    ) -> list[tuple[str, str, str | None]]:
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
        moving = [b for b in cls._subtree(m, base_id) if m.body_weldid[b] != 0]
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
                if upper not in moving or not cls._dynamic_pair(m, upper, lower):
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
                joint = (
                    mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, hinges[0]) if hinges else None
                )
                out += [(names[a], names[c], joint) for a, c in pairs]
        return out

    @staticmethod
    def _subtree(m: mujoco.MjModel, root: int) -> list[int]:
        out = []
        for b in range(m.nbody):
            a = b
            while a > 0 and a != root:
                a = m.body_parentid[a]
            if a == root:
                out.append(b)
        return out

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
        q_r = _hermite_rows(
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

    # ------------------------------------------------------------------ the screen

    def check_nodes(self, base: Pose, nodes: list[Any]) -> Contact | None:
        """A contact along the spline through ``nodes`` (s, q, dq_ds each), or None.

        The screen (:meth:`screen`) of one candidate: the same verdict as the full check.
        """
        s = np.array([n.s for n in nodes], dtype=float)
        q = np.array([n.q for n in nodes], dtype=float)
        dq = np.array([n.dq_ds for n in nodes], dtype=float)
        return self.screen(
            Pose(np.asarray(base.pos)[None], np.asarray(base.rot)[None]),
            s, q, dq, np.array([0]), np.array([len(s)]),
        )[0]  # fmt: skip

    def screen(
        self,
        bases: Pose,
        s: np.ndarray,
        q: np.ndarray,
        dq: np.ndarray,
        start: np.ndarray,
        stop: np.ndarray,
    ) -> list[Contact | None]:
        """Contacts of many candidates' motions, screened cheaply first.

        In this order, each stage only for the candidates still free: the base against
        the cell (bounding spheres, then ``mj_geomDistance`` for the pairs that meet);
        the nodes; then the configurations of :meth:`full_grid` by bisection of the
        intervals between checked configurations, level by level over all candidates,
        skipping an interval when both ends are farther than ``screen_ratio`` times its
        arc length from a counted contact (MuJoCo reports the distances of the pairs
        within that margin). A candidate stops at its first contact.

        Args:
            bases: Base poses of the candidates (P,).
            s: Node arc lengths of all candidates, candidate by candidate, each in
                increasing order (N,) [m].
            q: Node configurations (N, n) [rad].
            dq: Node dq/ds (N, n) [rad/m].
            start: First node row of each candidate (P,).
            stop: One past its last node row (P,).

        Returns:
            Per candidate: a contact found (the first in screening order), or None.
        """
        npop = len(start)
        out: list[Contact | None] = [None] * npop
        if not npop:
            return out
        start, stop = np.asarray(start, dtype=int), np.asarray(stop, dtype=int)
        alive = np.ones(npop, dtype=bool)
        pos, quat = self._relative(bases)
        pos, quat = np.atleast_2d(pos), np.atleast_2d(quat)
        self._world = (
            np.atleast_2d(np.asarray(bases.pos, dtype=float)),
            np.asarray(bases.rot, dtype=float).reshape(-1, 3, 3),
        )
        cand = np.repeat(np.arange(npop), stop - start)
        self._screen_base(bases, cand, s, q, start, alive, out, pos, quat)
        if self.bounded and self.clearance is not None:
            self._screen_bounded(bases, cand, s, q, dq, start, stop, alive, out, pos, quat)
            self._set_margin(0.0)
            return out
        ratio = self.options.screen_ratio
        rows, clear = self._screen_nodes(cand, s, q, start, stop, alive, out, pos, quat)
        iv = {
            "c": cand[rows], "k": rows, "sa": s[rows], "sb": s[rows + 1],
            "ca": clear[rows], "cb": clear[rows + 1],
        }  # fmt: skip
        per = self.options.samples_per_segment
        eps = 1e-12 * max(float(self.scene.path.length), 1.0)
        r_all = self._s_replay
        last = len(r_all) - 1
        while len(iv["c"]):
            far = np.minimum(iv["ca"], iv["cb"]) > ratio * (iv["sb"] - iv["sa"])
            if self._tables and far.any():
                k = iv["k"][far]
                h = s[k + 1] - s[k]
                ta, tb = (iv["sa"][far] - s[k]) / h, (iv["sb"][far] - s[k]) / h
                far[far] = self._tables_clear(*_hull(h, q[k], q[k + 1], dq[k], dq[k + 1], ta, tb))
            iv = {key: v[alive[iv["c"]] & ~far] for key, v in iv.items()}
            if not len(iv["c"]):
                break
            # The grid point nearest the middle, strictly inside: a spline sample or a
            # replay instant, whichever is nearer.
            k, sa, sb = iv["k"], iv["sa"], iv["sb"]
            s0, h = s[k], s[k + 1] - s[k]
            mid = 0.5 * (sa + sb)
            u = (mid - s0) / h * per
            r = np.searchsorted(r_all, mid)
            choices = [(s0 + (j / per) * h, j / per) for j in (np.floor(u), np.ceil(u))]
            for x in (r_all[np.clip(r - 1, 0, last)], r_all[np.clip(r, 0, last)]):
                choices.append((x, (x - s0) / h))
            best_x, best_t = np.zeros(len(k)), np.zeros(len(k))
            best_d = np.full(len(k), np.inf)
            for x, t in choices:
                ok = (x > sa + eps) & (x < sb - eps) & (np.abs(x - mid) < best_d)
                best_x = np.where(ok, x, best_x)
                best_t = np.where(ok, t, best_t)
                best_d = np.where(ok, np.abs(x - mid), best_d)
            has = np.isfinite(best_d)
            iv = {key: v[has] for key, v in iv.items()}
            x, t, k = best_x[has], best_t[has], iv["k"]
            if not len(k):
                break
            qx = _hermite_rows(s[k + 1] - s[k], q[k], q[k + 1], dq[k], dq[k + 1], t)
            margin = ratio * np.maximum(x - iv["sa"], iv["sb"] - x)
            cx = self._screen_points(iv["c"], x, qx, margin, alive, out, pos, quat)
            left = {**iv, "sb": x, "cb": cx}
            right = {**iv, "sa": x, "ca": cx}
            iv = {key: np.concatenate([left[key], right[key]]) for key in iv}
            order = np.lexsort((iv["sa"], iv["c"]))
            iv = {key: v[order] for key, v in iv.items()}
        self._set_margin(0.0)
        self._world = None
        return out

    @property
    def clearance(self) -> Clearance | None:
        """The sphere bound of the robot's clearance (:class:`Clearance`), or None for a
        model it cannot bound (a ball or free joint on the arm): then the screen runs
        MuJoCo alone."""
        if self._clearance is False:
            try:
                tabulated = {(t.g1, t.g2) for t in self._tables}  # bounded by their tables
                self._clearance = Clearance(
                    self.model, self.base_id, self.robot_geom, self.qpos_adr, tabulated
                )
            except ValueError:
                self._clearance = None
        return self._clearance  # type: ignore[return-value]

    def _screen_bounded(self, bases, cand, s, q, dq, start, stop, alive, out, pos, quat):
        """The arm's motion of each free candidate, certified piece by piece.

        A piece of a segment (from a whole segment down, halved while uncertified) is
        free when :meth:`Clearance.bound` over its joint-space hull (:func:`_hull`) is
        positive and the tables of the single-joint pairs (:meth:`_tables_clear`, which
        the spheres leave out) clear it. A piece with at most :data:`LEAF_POINTS`
        configurations of the full grid (:meth:`full_grid`) is a leaf: each of its grid
        configurations is bounded alone, and those not certified go to MuJoCo, candidate
        by candidate in order of arc length. Every grid configuration is either certified
        free or checked exactly, so the verdict and the first contact are the full check's.
        """
        bound = self.clearance.bound
        wpos = np.atleast_2d(np.asarray(bases.pos, dtype=float))
        wrot = np.asarray(bases.rot, dtype=float).reshape(-1, 3, 3)
        # The nodes first, exactly where not certified: a node in contact ends its
        # candidate before any bisection.
        rows = np.nonzero(alive[cand])[0]
        near = bound(wpos[cand[rows]], wrot[cand[rows]], q[rows], np.zeros_like(q[rows]))
        near = near <= BOUND_EPS
        if self._tables:
            near |= ~self._tables_free(q[rows], q[rows])
        rows = rows[near]
        self._screen_points(
            cand[rows], s[rows], q[rows], np.zeros(len(rows)), alive, out, pos, quat
        )
        inner = np.ones(len(s), dtype=bool)
        inner[stop - 1] = False
        k = np.nonzero(inner & alive[cand])[0]
        c, sa, sb = cand[k], s[k], s[k + 1]
        per = self.options.samples_per_segment
        r_all = self._s_replay
        tiny = 1e-9
        leaves: list[tuple[np.ndarray, ...]] = []
        while len(k):
            h = s[k + 1] - s[k]
            ta, tb = (sa - s[k]) / h, (sb - s[k]) / h
            lo, hi = _hull(h, q[k], q[k + 1], dq[k], dq[k + 1], ta, tb)
            near = bound(wpos[c], wrot[c], 0.5 * (lo + hi), 0.5 * (hi - lo)) <= BOUND_EPS
            if self._tables:
                near |= ~self._tables_free(lo, hi)
            k, c, sa, sb, ta, tb = k[near], c[near], sa[near], sb[near], ta[near], tb[near]
            j0 = np.ceil(ta * per - tiny).astype(int)
            j1 = np.floor(tb * per + tiny).astype(int)
            count = np.maximum(j1 - j0 + 1, 0)
            count += np.searchsorted(r_all, sb, "right") - np.searchsorted(r_all, sa, "left")
            leaf = (count <= LEAF_POINTS) | (sb - sa <= tiny * max(float(s[-1]), 1.0))
            leaves.append((c[leaf], k[leaf], sa[leaf], sb[leaf], j0[leaf], j1[leaf]))
            split = ~leaf
            mid = 0.5 * (sa[split] + sb[split])
            k = np.tile(k[split], 2)
            c = np.tile(c[split], 2)
            sa, sb = np.concatenate([sa[split], mid]), np.concatenate([mid, sb[split]])
        if not leaves:
            return
        lc, lk, lsa, lsb, lj0, lj1 = (np.concatenate(x) for x in zip(*leaves, strict=True))
        if not len(lc):
            return
        # The grid configurations of the leaves: spline samples j / per, replay instants.
        n_spl = np.maximum(lj1 - lj0 + 1, 0)
        rep0 = np.searchsorted(r_all, lsa, "left")
        n_rep = np.searchsorted(r_all, lsb, "right") - rep0
        owner = np.repeat(np.arange(len(lc)), n_spl)
        offset = np.arange(len(owner)) - np.repeat(np.cumsum(n_spl) - n_spl, n_spl)
        t_spl = (lj0[owner] + offset) / per
        owner_r = np.repeat(np.arange(len(lc)), n_rep)
        offset_r = np.arange(len(owner_r)) - np.repeat(np.cumsum(n_rep) - n_rep, n_rep)
        x_rep = r_all[rep0[owner_r] + offset_r]
        kk = lk[np.concatenate([owner, owner_r])]
        h = s[kk + 1] - s[kk]
        t = np.concatenate([t_spl, (x_rep - s[lk[owner_r]]) / h[len(owner) :]])
        x = s[kk] + t * h
        pc = lc[np.concatenate([owner, owner_r])]
        qx = _hermite_rows(h, q[kk], q[kk + 1], dq[kk], dq[kk + 1], t)
        near = bound(wpos[pc], wrot[pc], qx, np.zeros_like(qx)) <= BOUND_EPS
        if self._tables:
            near |= ~self._tables_free(qx, qx)
        pc, x, qx = pc[near], x[near], qx[near]
        order = np.lexsort((x, pc))
        pc, x, qx = pc[order], x[order], qx[order]
        self._screen_points(pc, x, qx, np.zeros(len(pc)), alive, out, pos, quat)

    def _blocked(self, table: _Table) -> tuple[np.ndarray, np.ndarray]:
        """Where on its joint a tabulated pair may be in contact: sorted disjoint closed
        intervals (a, b) [rad] that hold every q_j with distance < -margin.

        Between two samples the distance is at least the smaller minus the table's slack,
        so a gap whose bound stays above -margin is free. A gap whose ends lie on both
        sides of -margin is cut at the crossing, found by bisection with MuJoCo to 1e-12
        rad (a gap is 0.06 deg wide, too narrow for a second crossing of the smooth
        distance of two convex geoms turning about one axis); any other gap is blocked
        whole (MuJoCo decides there)."""
        tol = self.options.margin
        if table.joint < 0:
            full = table.least + tol <= 0.0
            return (np.array([-np.inf]), np.array([np.inf])) if full else (np.zeros(0),) * 2
        v = table.levels[0]
        v = v[np.isfinite(v)]
        q = table.start + table.step * np.arange(len(v))
        neg = v < -tol
        m, d = self.model, self.data
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, self.cell.joint_names[table.joint])
        adr = int(m.jnt_qposadr[j])
        far = 1e3 * max(float(m.stat.extent), 1.0)

        def negative(x: float) -> bool:
            d.qpos[:] = m.qpos0
            d.qpos[adr] = x
            mujoco.mj_kinematics(m, d)
            return mujoco.mj_geomDistance(m, d, table.g1, table.g2, far, self._fromto) < -tol

        spans = [(-np.inf, q[0])] if neg[0] or v[0] - table.slack < -tol else []
        for i in range(len(v) - 1):
            a, b = q[i], q[i + 1]
            if min(v[i], v[i + 1]) - table.slack >= -tol:
                continue  # free throughout
            if neg[i] == neg[i + 1]:
                spans.append((a, b))
                continue
            lo, hi = (a, b) if neg[i] else (b, a)  # lo: in contact, hi: free
            for _ in range(60):
                if abs(hi - lo) <= 1e-12:
                    break
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if negative(mid) else (lo, mid)
            spans.append((a, hi + 1e-12) if neg[i] else (hi - 1e-12, b))
        if neg[-1] or v[-1] - table.slack < -tol:
            spans.append((q[-1], np.inf))
        merged: list[list[float]] = []
        for a, b in spans:
            if merged and a <= merged[-1][1]:
                merged[-1][1] = max(merged[-1][1], b)
            else:
                merged.append([a, b])
        arr = np.array(merged, dtype=float).reshape(-1, 2)
        return arr[:, 0], arr[:, 1]

    def _tables_free(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """Per piece whose configurations lie in [lo, hi] (R, n) [rad]: no tabulated pair
        can be in contact anywhere inside (:meth:`_blocked`)."""
        if self._blocks is None:
            self._blocks = [self._blocked(t) for t in self._tables]
        ok = np.ones(len(lo), dtype=bool)
        for table, (a, b) in zip(self._tables, self._blocks, strict=True):
            if not len(a):
                continue
            j = max(table.joint, 0)
            i = np.minimum(np.searchsorted(b, lo[:, j]), len(a) - 1)
            ok &= ~((b[i] >= lo[:, j]) & (a[i] <= hi[:, j]))
        return ok

    def _tables_clear(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """Per interval whose configurations lie in [lo, hi] (R, n) [rad]: no tabulated
        single-joint pair can touch anywhere inside."""
        ok = np.ones(len(lo), dtype=bool)
        tol = self.options.margin
        for table in self._tables:
            j = max(table.joint, 0)
            ok &= table.lower_bound(lo[:, j], hi[:, j]) + tol > 0.0
        return ok

    def _screen_nodes(self, cand, s, q, start, stop, alive, out, pos, quat):
        """The nodes of every candidate, each with the margin its two segments need.

        Returns:
            The node rows that begin a segment of a free candidate, and each node's
            clearance [m] (inf where far or unchecked).
        """
        ratio = self.options.screen_ratio
        inner = np.ones(len(s), dtype=bool)
        inner[stop - 1] = False
        seg = np.where(inner, np.diff(s, append=s[-1]), 0.0)
        before = np.concatenate([[0.0], seg[:-1]])
        before[start] = 0.0
        margin = ratio * np.maximum(seg, before)
        clear = self._screen_points(cand, s, q, margin, alive, out, pos, quat)
        return np.nonzero(inner & alive[cand])[0], clear

    def _screen_base(self, bases, cand, s, q, start, alive, out, pos, quat) -> None:
        """The base against the cell, once per distinct base pose, for the candidates
        whose bounding spheres meet."""
        if not self.base_pairs:
            return
        near = self._near_pairs(bases)
        m, d = self.model, self.data
        margin = self.options.margin
        done: dict[bytes, Contact | None] = {}
        for c in np.nonzero(near.any(axis=1))[0]:
            key = pos[c].tobytes() + quat[c].tobytes()
            if key not in done:
                m.body_pos[self.base_id] = pos[c]
                m.body_quat[self.base_id] = quat[c]
                row = start[c]
                d.qpos[self._qslice] = q[row]
                mujoco.mj_kinematics(m, d)
                done[key] = None
                for p in np.nonzero(near[c])[0]:
                    g1, g2 = self.base_pairs[p]
                    dist = mujoco.mj_geomDistance(m, d, g1, g2, margin + 1e-3, self._fromto)
                    if -dist > margin:
                        s0 = float(s[row])
                        t = float(self.scene.speed_law.time(s0, self.scene.path.length))
                        done[key] = Contact(s0, t, self.names[g1], self.names[g2], float(-dist))
                        break
            if done[key] is not None:
                out[c] = done[key]
                alive[c] = False

    def _screen_points(self, cand, x, qx, margin, alive, out, pos, quat) -> np.ndarray:
        """Checks configurations qx (R, n) [rad] at arc lengths x (R,) [m] of candidates
        cand (R,) (grouped by candidate, in screening order); MuJoCo's margin is the
        largest ``margin`` (R,) [m] of the candidate's configurations (a larger one only
        reports more pairs). Marks dead the candidates in contact.

        Returns:
            Per configuration, the smallest distance of a counted pair within the margin
            plus the tolerated penetration [m], or inf when no pair is that near.
        """
        clear = np.full(len(cand), np.inf)
        if not len(cand):
            return clear
        m, d = self.model, self.data
        qs, tol, base_id = self._qslice, self.options.margin, self.base_id
        collides, filtered = self._collides, self._filter
        kin, col = mujoco.mj_kinematics, mujoco.mj_collision
        first = np.flatnonzero(np.r_[True, cand[1:] != cand[:-1]])
        widest = np.maximum.reduceat(margin, first)
        group_of = np.repeat(np.arange(len(first)), np.diff(np.r_[first, len(cand)]))
        # The sphere bound first: where every pair MuJoCo would test is farther than the
        # margin (and no tabulated pair can touch), MuJoCo would report nothing.
        skip = np.zeros(len(cand), dtype=bool)
        if self.prefilter and self._world is not None and self.clearance is not None:
            wpos, wrot = self._world
            live_rows = np.nonzero(alive[cand])[0]
            b = self.clearance.bound(
                wpos[cand[live_rows]], wrot[cand[live_rows]], qx[live_rows],
                np.zeros_like(qx[live_rows]),
            )  # fmt: skip
            ok = b > widest[group_of[live_rows]] + BOUND_EPS
            if self._tables:
                ok &= self._tables_free(qx[live_rows], qx[live_rows])
            skip[live_rows] = ok
        self.exact_checks += int(np.count_nonzero(alive[cand] & ~skip))
        cand_l, group_l, rows = cand.tolist(), group_of.tolist(), list(qx)
        skip_l = skip.tolist()
        live = alive.tolist()
        current = -1
        for i, c in enumerate(cand_l):
            if not live[c] or skip_l[i]:
                continue
            if c != current:
                current = c
                m.body_pos[base_id] = pos[c]
                m.body_quat[base_id] = quat[c]
                m.geom_margin[collides] = widest[group_l[i]]
            d.qpos[qs] = rows[i]
            kin(m, d)
            col(m, d)
            if not d.ncon:
                continue
            if filtered:
                value = self._filtered_clearance() + tol
            else:
                value = min(d.contact.dist.tolist()) + tol
            if value < 0.0:
                contact = self._contact_here(float(x[i]))
                if contact is not None:
                    out[c] = contact
                    alive[c] = live[c] = False
                    continue
            clear[i] = value
        return clear

    def _filtered_clearance(self) -> float:
        """Smallest distance of a counted pair among the contacts of ``self.data`` [m]
        (negative: penetration), inf when none counts."""
        con = self.data.contact
        g, dist = con.geom, con.dist
        ok = self.counted[g[:, 0], g[:, 1]]
        return float(dist[ok].min()) if ok.any() else math.inf
