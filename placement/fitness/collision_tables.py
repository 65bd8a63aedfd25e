"""Tables of the robot geom pairs whose distance follows one joint alone.

Two robot bodies, one below the other, whose relative pose follows a single hinge
(:func:`placement.fitness.collision_model.single_joint_pairs`) have a distance that is a
function of that joint: it is tabulated over the joint range (:data:`TABLE_PAD` beyond it)
once per model (:func:`joint_table`), and :class:`JointTables` turns the tables into the
joint intervals where such a pair may be in contact. The collision screen
(:mod:`placement.fitness.collision_screen`) certifies a box of configurations free of
these pairs when the box misses those intervals on every tabulated joint; the sphere bound
of :mod:`placement.fitness.clearance` leaves them out (a link and the tool on it are
tight by design, which no sphere set bounds well).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

TABLE_SIZE = 4096
"""Samples of a single-joint pair's distance over its joint's range."""
TABLE_PAD = 0.2
"""Margin of those tables beyond the joint range [rad]."""


@dataclass(frozen=True)
class JointTable:
    """The distance of a robot geom pair that depends on one joint q_j (or on none).

    ``values[i]`` is the distance [m] at q_j = ``start + i step``; between two samples it
    is at least the smaller one minus ``slack`` (the geom's farthest point from the axis
    times step / 2).

    Attributes:
        g1: The upper geom (id).
        g2: The lower geom (id), turned by the joint.
        joint: Index of the joint in the arm (-1: a constant distance).
        adr: qpos address of the joint (-1 without one).
        start: The joint value of ``values[0]`` [rad].
        step: The joint spacing of the samples [rad].
        slack: How far the distance can fall between two samples [m].
        values: The distances [m] (K,).
    """

    g1: int
    g2: int
    joint: int
    adr: int
    start: float
    step: float
    slack: float
    values: np.ndarray

    @property
    def least(self) -> float:
        """A lower bound of the distance over the whole table [m]."""
        return float(self.values.min()) - self.slack


def joint_table(
    m: mujoco.MjModel,
    d: mujoco.MjData,
    names: tuple[str, str],
    joint: str | None,
    index: int,
    limits: tuple[float, float],
) -> JointTable:
    """The distance of a single-joint pair over its joint's range (see :class:`JointTable`).

    Args:
        m: The collision model.
        d: Its data (scratch: qpos is reset to ``qpos0``).
        names: The two geoms' names (upper body first).
        joint: The joint's name (None: the distance is constant).
        index: The joint's index in the arm (ignored without a joint).
        limits: The joint's range (lower, upper) [rad].
    """
    g1 = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, names[0])
    g2 = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, names[1])
    far = 1e3 * max(float(m.stat.extent), 1.0)
    fromto = np.zeros(6)
    d.qpos[:] = m.qpos0
    if joint is None:
        mujoco.mj_kinematics(m, d)
        value = mujoco.mj_geomDistance(m, d, g1, g2, far, fromto)
        return JointTable(g1, g2, -1, -1, 0.0, 1.0, 0.0, np.array([value]))
    j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, joint)
    lo, hi = limits[0] - TABLE_PAD, limits[1] + TABLE_PAD
    grid = np.linspace(lo, hi, TABLE_SIZE)
    adr = int(m.jnt_qposadr[j])
    values = np.empty(TABLE_SIZE)
    for i, v in enumerate(grid):
        d.qpos[adr] = v
        mujoco.mj_kinematics(m, d)
        values[i] = mujoco.mj_geomDistance(m, d, g1, g2, far, fromto)
    # Lipschitz constant: the farthest point of the moving geom from the joint axis.
    axis, anchor = d.xaxis[j], d.xanchor[j]
    off = d.geom_xpos[g2] - anchor
    radius = float(np.linalg.norm(off - (off @ axis) * axis) + m.geom_rbound[g2])
    step = float(grid[1] - grid[0])
    return JointTable(g1, g2, index, adr, float(lo), step, 0.5 * radius * step, values)


class JointTables:
    """The tabulated pairs of a collision model, as joint intervals to avoid.

    Args:
        m: The collision model (the final one: the bisection of :meth:`blocked` runs on it).
        tables: The tables of the pairs that can touch somewhere in their range.
        margin: Tolerated penetration [m] (``collisions.margin``).
    """

    def __init__(self, m: mujoco.MjModel, tables: list[JointTable], margin: float):
        self.model, self.tables, self.margin = m, tables, margin
        self._data = mujoco.MjData(m)
        self._blocks: list[tuple[np.ndarray, np.ndarray]] | None = None

    def __len__(self) -> int:
        return len(self.tables)

    def pairs(self) -> set[tuple[int, int]]:
        """The tabulated geom pairs (ids, as tabulated)."""
        return {(t.g1, t.g2) for t in self.tables}

    def blocked(self, table: JointTable) -> tuple[np.ndarray, np.ndarray]:
        """Where on its joint a tabulated pair may be in contact: sorted disjoint closed
        intervals (a, b) [rad] that hold every q_j with distance < -margin.

        Between two samples the distance is at least the smaller minus the table's slack,
        so a gap whose bound stays above -margin is free. A gap whose ends lie on both
        sides of -margin is cut at the crossing, found by bisection with MuJoCo to 1e-12
        rad (a gap is 0.06 deg wide, too narrow for a second crossing of the smooth
        distance of two convex geoms turning about one axis); any other gap is blocked
        whole (MuJoCo decides there)."""
        tol = self.margin
        if table.joint < 0:
            full = table.least + tol <= 0.0
            return (np.array([-np.inf]), np.array([np.inf])) if full else (np.zeros(0),) * 2
        v = table.values
        q = table.start + table.step * np.arange(len(v))
        neg = v < -tol
        m, d = self.model, self._data
        far = 1e3 * max(float(m.stat.extent), 1.0)
        fromto = np.zeros(6)

        def negative(x: float) -> bool:
            d.qpos[:] = m.qpos0
            d.qpos[table.adr] = x
            mujoco.mj_kinematics(m, d)
            return mujoco.mj_geomDistance(m, d, table.g1, table.g2, far, fromto) < -tol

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

    def free(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """Per box of configurations [lo, hi] (R, n) [rad]: no tabulated pair can be in
        contact anywhere inside (:meth:`blocked`, computed on first use)."""
        if self._blocks is None:
            self._blocks = [self.blocked(t) for t in self.tables]
        ok = np.ones(len(lo), dtype=bool)
        for table, (a, b) in zip(self.tables, self._blocks, strict=True):
            if not len(a):
                continue
            j = max(table.joint, 0)
            i = np.minimum(np.searchsorted(b, lo[:, j]), len(a) - 1)
            ok &= ~((b[i] >= lo[:, j]) & (a[i] <= hi[:, j]))
        return ok
