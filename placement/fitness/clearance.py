"""A lower bound of the robot's clearance over a box of configurations, vectorized.

The collision screen of :mod:`placement.fitness.collision` certifies whole pieces of a
motion free of contact without MuJoCo: for a box of configurations q_mid +- delta (the
joint-space hull of a piece of the spline) and a base pose, :meth:`Clearance.bound` gives
a number below the distance of every geom pair MuJoCo would test, at every configuration
of the box. Where it is above the tolerated penetration, no configuration of the piece is
in contact; only the rest goes to MuJoCo's exact check. Three conservative steps:

- **Geoms.** Each robot geom is taken as the primitive it is (sphere, capsule, cylinder
  or box; any other type as its local bounding box, which contains it).
- **Motion.** Over the box, a point p of a link moves at most D = sum_j R_j delta_j from
  its place at q_mid, where R_j bounds its distance from joint j's axis: R_j = |p - a_j|
  at q_mid plus sum_{k after j} R_k delta_k (the joints after j move p relative to a_j by
  no more), from the last joint to the first (a slide moves it by delta_j: R_j = 1). D is
  convex in p, so its largest value over a geom is at one of its corners
  (:func:`placement.fitness.clearance_pairs.corners`), and the geom over the whole box
  lies within that distance of itself at q_mid.
- **Distances.** Robot vs robot, over the geom pairs MuJoCo tests (not welded together,
  not parent and child, not excluded, contype/conaffinity match, plus the explicit
  pairs), and robot vs the cell's primitives: the pair bound of
  :func:`placement.fitness.clearance_pairs.pair_lower` (tight where the closest features
  meet, below ``mj_geomDistance`` always) less both geoms' D; planes: the exact signed
  distance of the geom (:func:`placement.fitness.clearance_pairs.plane_lower`). Any other
  cell geom (a mesh): fine spheres of the robot geoms that face it (capsules to
  :data:`FINE_EXCESS`) against the signed-distance grid of those geoms
  (:mod:`placement.fitness.distance_grid`, cached per cell; exact distances to their
  bounding boxes where the grid cannot clear a sphere). Geoms fixed to the base body (the
  floor under a base of a scene without a workcell) are evaluated in the base frame. A
  grid of the cell's primitives is a further bound of each robot geom against the whole
  cell (one look-up skips all its cell pairs in the kernel when it is farther than the
  least so far). The compiled kernel is :mod:`placement.fitness.clearance_kernel`.
"""

from __future__ import annotations

import mujoco
import numpy as np

from placement.fitness.clearance_kernel import bound_kernel
from placement.fitness.clearance_pairs import bounding_radius, corners, pair_lower, plane_lower
from placement.fitness.distance_grid import DistanceGrid, distance_grid, geom_distance
from placement.fitness.spheres import BOX, HINGE, PLANE, PRIMITIVES, SLIDE, SphereSet

FINE_EXCESS = 0.003
"""How far the spheres that face the cell may reach beyond their capsule or cylinder
[m] (:func:`placement.fitness.spheres.geom_spheres`)."""


def _quat_mat(quat: np.ndarray) -> np.ndarray:
    out = np.zeros(9)
    mujoco.mju_quat2Mat(out, quat)
    return out.reshape(3, 3)


def _axis_rot(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotations (R, 3, 3) by ``angle`` (R,) [rad] about the unit ``axis`` (3,)."""
    x, y, z = axis
    c, s = np.cos(angle), np.sin(angle)
    t = 1.0 - c
    return np.stack(
        [
            np.stack([t * x * x + c, t * x * y - s * z, t * x * z + s * y], -1),
            np.stack([t * x * y + s * z, t * y * y + c, t * y * z - s * x], -1),
            np.stack([t * x * z - s * y, t * y * z + s * x, t * z * z + c], -1),
        ],
        -2,
    )


class Clearance:
    """Lower bounds of the robot's clearance, for the screen of a collision checker.

    Args:
        m: The checker's collision model.
        base_id: The robot's base body.
        robot_geom: Which geoms belong to the robot (ngeom,) (the floor of a scene without
            a workcell does not).
        qpos_adr: qpos addresses of the arm's joints, base to tip.
        skip: Geom pairs (ids, either order) left out: those the caller bounds otherwise
            (the checker's tables of single-joint pairs).

    Raises:
        ValueError: A robot joint that is neither a hinge nor a slide (no bound: the
            checker then screens with MuJoCo alone).
    """

    def __init__(
        self,
        m: mujoco.MjModel,
        base_id: int,
        robot_geom: np.ndarray,
        qpos_adr: np.ndarray,
        skip: set[tuple[int, int]] = frozenset(),
    ):
        self.n = len(qpos_adr)
        d = mujoco.MjData(m)
        mujoco.mj_kinematics(m, d)
        collides = (m.geom_contype > 0) | (m.geom_conaffinity > 0)
        weld = m.body_weldid
        # The moving robot bodies, parents first, each with its joints (arm index or -1).
        subtree = [b for b in range(m.nbody) if self._below(m, b, base_id)]
        self.bodies = [b for b in subtree if b != base_id]
        arm = {int(a): i for i, a in enumerate(qpos_adr)}
        self._chain = []  # (body, parent, pos, rot, [(kind, arm index, axis, anchor, qpos0)])
        for b in self.bodies:
            joints = []
            for j in range(m.body_jntadr[b], m.body_jntadr[b] + m.body_jntnum[b]):
                kind = int(m.jnt_type[j])
                if kind not in (HINGE, SLIDE):
                    raise ValueError(f"joint {j}: only hinges and slides are bounded")
                adr = int(m.jnt_qposadr[j])
                joints.append(
                    (kind, arm.get(adr, -1), m.jnt_axis[j].copy(), m.jnt_pos[j].copy(),
                     float(m.qpos0[adr]))
                )  # fmt: skip
            self._chain.append(
                (b, int(m.body_parentid[b]), m.body_pos[b].copy(), _quat_mat(m.body_quat[b]),
                 joints)
            )  # fmt: skip
        moving = np.array(
            [g for g in range(m.ngeom) if collides[g] and m.geom_bodyid[g] in self.bodies],
            dtype=int,
        )
        body_row = {b: i for i, b in enumerate(self.bodies)}
        # Joints that move each body, base to tip: (body, chain position) masks.
        self._joint_list = [
            (i, k) for i, (_, _, _, _, js) in enumerate(self._chain) for k in range(len(js))
        ]
        ancestors = {}
        for i, (_, parent, *_rest) in enumerate(self._chain):
            ancestors[i] = [*ancestors.get(body_row.get(parent, -1), []), i]
        self._moves = np.array(
            [[i in ancestors[row] for i, _ in self._joint_list] for row in range(len(self._chain))],
            dtype=bool,
        ).reshape(len(self._chain), len(self._joint_list))
        # The geom pairs MuJoCo tests (its filter: welded groups, parent-child,
        # exclusions, contype/conaffinity), plus the explicit pairs.
        excluded = {int(x) for x in m.exclude_signature}
        filt = not m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_FILTERPARENT

        def tested(g1: int, g2: int) -> bool:
            b1, b2 = int(m.geom_bodyid[g1]), int(m.geom_bodyid[g2])
            w1, w2 = int(weld[b1]), int(weld[b2])
            if w1 == w2:
                return False
            p1, p2 = int(weld[m.body_parentid[w1]]), int(weld[m.body_parentid[w2]])
            if filt and w1 and w2 and (w1 == p2 or w2 == p1):
                return False
            if ((min(b1, b2) << 16) + max(b1, b2)) in excluded:
                return False
            return bool(
                (m.geom_contype[g1] & m.geom_conaffinity[g2])
                or (m.geom_contype[g2] & m.geom_conaffinity[g1])
            )

        explicit = {
            (int(min(a, b)), int(max(a, b)))
            for a, b in zip(m.pair_geom1, m.pair_geom2, strict=True)
        }
        others = [g for g in range(m.ngeom) if collides[g] and g not in set(moving)]
        skipped = {(min(a, b), max(a, b)) for a, b in skip}
        self_pairs = []
        for a in moving:
            for b in list(moving) + [g for g in others if robot_geom[g]]:
                if a == b or (b in moving and b < a):
                    continue
                if (min(a, b), max(a, b)) in skipped:
                    continue
                if tested(int(a), int(b)) or (min(a, b), max(a, b)) in explicit:
                    self_pairs.append((int(a), int(b)))
        cell_pairs = [
            (int(a), int(g))
            for a in moving
            for g in others
            if not robot_geom[g] and (tested(int(a), int(g)) or (min(a, g), max(a, g)) in explicit)
        ]
        base_pose = (d.xpos[base_id].copy(), d.xmat[base_id].reshape(3, 3).copy())
        # The robot's geoms as primitives (:mod:`clearance_pairs`), each in its body's
        # frame; those welded to the base (its pedestal) in the base frame, fixed.
        used = sorted({a for a, _ in self_pairs} | {b for _, b in self_pairs})
        used = sorted(set(used) | {a for a, _ in cell_pairs})
        self._prims = [self._primitive(m, d, g, body_row, base_id, base_pose) for g in used]
        index = {g: i for i, g in enumerate(used)}
        self._self_pairs = np.array(
            [(index[a], index[b]) for a, b in self_pairs], dtype=np.int64
        ).reshape(-1, 2)
        # The cell: planes (world, or on the base body), primitives, and a distance grid
        # for any other type (with the fine spheres of the robot geoms that face it).
        self._planes, self._on_base, self._cell, self._grid_geoms = [], [], [], []
        plane_pairs, base_pairs, prim_pairs, grid_facing = [], [], [], set()
        for a, g in cell_pairs:
            pos, rot = d.geom_xpos[g].copy(), d.geom_xmat[g].reshape(3, 3).copy()
            kind = int(m.geom_type[g])
            if m.geom_bodyid[g] == base_id or weld[m.geom_bodyid[g]] == weld[base_id] != 0:
                if kind != PLANE:
                    raise ValueError("only planes are bounded among the cell's geoms on the base")
                bpos, brot = base_pose
                base_pairs.append(
                    (
                        index[a],
                        self._slot(self._on_base, g, (brot.T @ (pos - bpos), brot.T @ rot[:, 2])),
                    )
                )
            elif kind == PLANE:
                plane_pairs.append((index[a], self._slot(self._planes, g, (pos, rot[:, 2].copy()))))
            elif kind in PRIMITIVES:
                prim_pairs.append(
                    (index[a], self._slot(self._cell, g, (kind, m.geom_size[g].copy(), pos, rot)))
                )
            else:
                self._slot(self._grid_geoms, g, (g, pos, rot))
                grid_facing.add(a)
        self._plane_pairs = np.array(plane_pairs, dtype=np.int64).reshape(-1, 2)
        self._base_pairs = np.array(base_pairs, dtype=np.int64).reshape(-1, 2)
        self._prim_pairs = np.array(prim_pairs, dtype=np.int64).reshape(-1, 2)
        bounded = [x for _, x in self._grid_geoms]
        self._bounded = bounded
        self._grid = distance_grid(m, bounded) if bounded else None
        # The cell's primitives as one grid too: a look-up per robot geom that skips all
        # its pairs with the cell when the whole cell is farther than the least so far.
        prims = [(g, v[2], v[3]) for g, v in self._cell]
        self._broad = distance_grid(m, prims) if prims else None
        self.spheres = SphereSet.fit(m, np.array(sorted(grid_facing), dtype=int), FINE_EXCESS)
        self._sphere_body = np.array([body_row[b] for b in self.spheres.body], dtype=int)
        self._model = m
        self._flat = self._flatten(m)

    @staticmethod
    def _slot(table: list, g: int, value) -> int:
        """The index of geom g in ``table`` ((g, value) rows), appended if new."""
        for i, (h, _) in enumerate(table):
            if h == g:
                return i
        table.append((g, value))
        return len(table) - 1

    @staticmethod
    def _primitive(m, d, g: int, body_row: dict, base_id: int, base_pose) -> tuple:
        """(kind, size (3,), body row or -1, pos (3,), rot (3, 3), corners (K, 3)) of robot
        geom g: its primitive (any other type: its local bounding box), placed in its body's
        frame (in the base frame for a geom welded to the base); the corners in that frame
        too (:func:`placement.fitness.clearance_pairs.corners`)."""
        kind, size = int(m.geom_type[g]), m.geom_size[g].copy()
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, m.geom_quat[g])
        rot = rot.reshape(3, 3)
        pos = m.geom_pos[g].copy()
        if kind not in PRIMITIVES:
            kind, size = BOX, m.geom_aabb[g][3:].copy()
            pos = pos + rot @ m.geom_aabb[g][:3]
        b = int(m.geom_bodyid[g])
        row = body_row.get(b, -1)
        if row < 0:  # welded to the base: its pose in the base frame
            bpos, brot = base_pose
            world_rot = d.xmat[b].reshape(3, 3) @ rot
            pos = brot.T @ (d.xpos[b] + d.xmat[b].reshape(3, 3) @ pos - bpos)
            rot = brot.T @ world_rot
        return kind, size, row, pos, rot, pos + corners(kind, size) @ rot.T

    def _flatten(self, m: mujoco.MjModel) -> tuple:
        """The arguments of the compiled kernel (after the rows' own)."""
        parent = np.array([self._index(e[1]) for e in self._chain], dtype=np.int64)
        lpos = np.array([e[2] for e in self._chain], dtype=float).reshape(-1, 3)
        lrot = np.array([e[3] for e in self._chain], dtype=float).reshape(-1, 3, 3)
        joints = [j for e in self._chain for j in e[4]]
        counts = [len(e[4]) for e in self._chain]
        jstart = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        jkind = np.array([j[0] for j in joints], dtype=np.int64)
        jarm = np.array([j[1] for j in joints], dtype=np.int64)
        jaxis = np.array([j[2] for j in joints], dtype=float).reshape(-1, 3)
        janchor = np.array([j[3] for j in joints], dtype=float).reshape(-1, 3)
        jq0 = np.array([j[4] for j in joints], dtype=float)
        prims = self._prims
        ekind = np.array([e[0] for e in prims], dtype=np.int64)
        esize = np.array([e[1] for e in prims], dtype=float).reshape(-1, 3)
        ebody = np.array([e[2] for e in prims], dtype=np.int64)
        epos = np.array([e[3] for e in prims], dtype=float).reshape(-1, 3)
        erot = np.array([e[4] for e in prims], dtype=float).reshape(-1, 3, 3)
        ecorner = np.vstack([e[5] for e in prims]) if prims else np.zeros((0, 3))
        cstart = np.concatenate([[0], np.cumsum([len(e[5]) for e in prims])]).astype(np.int64)
        eball = np.array(
            [np.linalg.norm(e[5] - e[3], axis=1).max() if len(e[5]) else 0.0 for e in prims]
        )  # the farthest corner from the geom's centre
        base_pt = np.array([v[0] for _, v in self._on_base], dtype=float).reshape(-1, 3)
        base_n = np.array([v[1] for _, v in self._on_base], dtype=float).reshape(-1, 3)
        plane_pt = np.array([v[0] for _, v in self._planes], dtype=float).reshape(-1, 3)
        plane_n = np.array([v[1] for _, v in self._planes], dtype=float).reshape(-1, 3)
        ckind = np.array([v[0] for _, v in self._cell], dtype=np.int64)
        csize = np.array([v[1] for _, v in self._cell], dtype=float).reshape(-1, 3)
        cpos = np.array([v[2] for _, v in self._cell], dtype=float).reshape(-1, 3)
        crot = np.array([v[3] for _, v in self._cell], dtype=float).reshape(-1, 3, 3)
        gkind = np.array([int(m.geom_type[g]) for g, _, _ in self._bounded], dtype=np.int64)
        gpos = np.array([p for _, p, _ in self._bounded], dtype=float).reshape(-1, 3)
        grot = np.array([r for _, _, r in self._bounded], dtype=float).reshape(-1, 3, 3)
        gsize = np.array([m.geom_size[g] for g, _, _ in self._bounded]).reshape(-1, 3)
        gaabb = np.array([m.geom_aabb[g] for g, _, _ in self._bounded]).reshape(-1, 6)
        broad = self._broad or DistanceGrid(np.zeros(3), 1.0, np.full((1, 1, 1), -np.inf))
        grid = self._grid
        origin = grid.origin if grid is not None else np.zeros(3)
        step = grid.step if grid is not None else 1.0
        values = grid.values if grid is not None else np.zeros((1, 1, 1))
        flat = (
            parent, lpos, lrot, jstart, jkind, jarm, jaxis, janchor, jq0, self._moves,
            ekind, esize, ebody, epos, erot, ecorner, cstart, eball, self._self_pairs,
            ckind, csize, cpos, crot, self._prim_pairs, broad.origin, float(broad.step),
            broad.values, plane_pt, plane_n, self._plane_pairs,
            base_pt, base_n, self._base_pairs,
            self._sphere_body.astype(np.int64), self.spheres.centre.reshape(-1, 3),
            self.spheres.radius, origin, float(step), values, grid is not None,
            gkind, gpos, grot, gsize.astype(float), gaabb.astype(float),
        )  # fmt: skip
        # One signature for the compiled kernel (its disk cache holds one build).
        out = []
        for x in flat:
            if isinstance(x, (bool, np.bool_)):
                out.append(np.int64(x))
            elif isinstance(x, float):
                out.append(np.float64(x))
            else:
                a = np.asarray(x)
                kind = np.int64 if a.dtype.kind in "iu" else np.float64
                out.append(np.ascontiguousarray(a, dtype=np.bool_ if a.dtype == bool else kind))
        return tuple(out)

    @staticmethod
    def _below(m: mujoco.MjModel, b: int, root: int) -> bool:
        while b > 0 and b != root:
            b = int(m.body_parentid[b])
        return b == root

    def bound(
        self,
        pos: np.ndarray,
        rot: np.ndarray,
        q_mid: np.ndarray,
        delta: np.ndarray,
        high: float = np.inf,
    ) -> np.ndarray:
        """Less than the distance [m] of every tested pair at every configuration in the
        box, per row, where that distance is positive (a value <= 0: a contact is
        possible; not a bound of the penetration depth).

        The compiled kernel (numba) when available, else :meth:`bound_numpy` (the
        reference, equal to 1e-9).

        Args:
            pos: Base positions (R, 3) [m].
            rot: Base rotations (R, 3, 3).
            q_mid: Box centres (R, n) [rad].
            delta: Box half-widths (R, n) [rad] (>= 0).
            high: Finite: the values are clipped to [0, high] [m], for a caller that only
                asks whether a row clears a threshold below ``high`` (the screen): the
                kernel then skips the pairs that cannot change the clipped value.
        """
        kernel = bound_kernel()
        low = 0.0 if np.isfinite(high) else -np.inf
        if not kernel or not len(q_mid):
            return self.bound_numpy(pos, rot, q_mid, delta, high)
        return kernel(
            np.ascontiguousarray(pos, dtype=float), np.ascontiguousarray(rot, dtype=float),
            np.ascontiguousarray(q_mid, dtype=float), np.ascontiguousarray(delta, dtype=float),
            *self._flat, np.float64(low), np.float64(high),
        )  # fmt: skip

    def bound_numpy(
        self,
        pos: np.ndarray,
        rot: np.ndarray,
        q_mid: np.ndarray,
        delta: np.ndarray,
        high: float = np.inf,
    ) -> np.ndarray:
        """:meth:`bound` in numpy (the reference of the compiled kernel).

        Args:
            pos: Base positions (R, 3) [m].
            rot: Base rotations (R, 3, 3).
            q_mid: Box centres (R, n) [rad].
            delta: Box half-widths (R, n) [rad] (>= 0).
            high: Finite: clip the values to [0, high] [m] (see :meth:`bound`).
        """
        rows = len(q_mid)
        nb = len(self._chain)
        bpos = np.zeros((rows, nb, 3))
        brot = np.zeros((rows, nb, 3, 3))
        anchors, axes_w, widths, kinds = [], [], [], []
        for i, (_, parent, lpos, lrot, joints) in enumerate(self._chain):
            pi = self._index(parent)
            ppos = np.zeros((rows, 3)) if pi < 0 else bpos[:, pi]
            prot = np.broadcast_to(np.eye(3), (rows, 3, 3)) if pi < 0 else brot[:, pi]
            p = ppos + prot @ lpos
            r = prot @ lrot
            for kind, k, axis, anchor, q0 in joints:
                q = q_mid[:, k] if k >= 0 else np.full(rows, q0)
                half = delta[:, k] if k >= 0 else np.zeros(rows)
                a_w = p + r @ anchor
                ax_w = r @ axis
                if kind == HINGE:
                    turn = _axis_rot(axis, q - q0)
                    r_new = r @ turn
                    p = a_w - r_new @ anchor
                    r = r_new
                else:
                    p = p + ax_w * (q - q0)[:, None]
                    a_w = p + r @ anchor
                anchors.append(a_w)
                axes_w.append(ax_w)
                widths.append(half)
                kinds.append(kind)
            bpos[:, i], brot[:, i] = p, r
        prims = self._prims
        reach = []  # per primitive: its motion bound over the box (rows,) [m]
        pose = []  # its centre (rows, 3) and rotation (rows, 3, 3) in the base frame
        for _, _, row, ppos, prot, pts in prims:
            if row < 0:
                pose.append((np.broadcast_to(ppos, (rows, 3)), np.broadcast_to(prot, (rows, 3, 3))))
                reach.append(np.zeros(rows))
                continue
            pose.append((bpos[:, row] + brot[:, row] @ ppos, brot[:, row] @ prot))
            at = bpos[:, row, None] + np.einsum("rij,kj->rki", brot[:, row], pts)
            reach.append(self._reach(at, row, anchors, axes_w, widths, kinds).max(axis=1))
        out = np.full(rows, np.inf)
        for e1, e2 in self._self_pairs:
            (k1, s1, *_), (k2, s2, *_) = prims[e1], prims[e2]
            low = pair_lower(k1, s1, *pose[e1], k2, s2, *pose[e2])
            out = np.minimum(out, low - reach[e1] - reach[e2])
        world = [(pos + np.einsum("rij,rj->ri", rot, c), rot @ r) for c, r in pose]
        broad = {}  # per robot geom: the cell's grid at its centre less its bounding radius
        for e, t in self._prim_pairs:
            kind, size = prims[e][:2]
            if e not in broad:
                broad[e] = self._broad.lower(world[e][0]) - bounding_radius(kind, size)
            ck, cs, cp, cr = self._cell[t][1]
            low = pair_lower(
                kind, size, *world[e], ck, cs, np.broadcast_to(cp, (rows, 3)),
                np.broadcast_to(cr, (rows, 3, 3)),
            )  # fmt: skip
            out = np.minimum(out, np.maximum(low, broad[e]) - reach[e])
        for pairs, planes, frame in (
            (self._plane_pairs, self._planes, world),
            (self._base_pairs, self._on_base, pose),
        ):
            for e, t in pairs:
                kind, size = prims[e][:2]
                point, normal = planes[t][1]
                out = np.minimum(out, plane_lower(kind, size, *frame[e], point, normal) - reach[e])
        if self._grid is not None and len(self.spheres.radius):
            sb = self._sphere_body
            centre = bpos[:, sb] + np.einsum("rsij,sj->rsi", brot[:, sb], self.spheres.centre)
            radius = self.spheres.radius[None] + np.stack(
                [self._reach(centre[:, [i]], b, anchors, axes_w, widths, kinds)[:, 0]
                 for i, b in enumerate(sb)], axis=1,
            )  # fmt: skip
            wpt = pos[:, None] + np.einsum("rij,rsj->rsi", rot, centre)
            near = self._grid.lower(wpt) - radius
            exact = np.full(near.shape, np.inf)
            for g, gpos, grot in self._bounded:
                exact = np.minimum(exact, geom_distance(self._model, g, (wpt - gpos) @ grot))
            near = np.where(near > 0.0, near, exact - radius)
            out = np.minimum(out, near.min(axis=1))
        return np.clip(out, 0.0, high) if np.isfinite(high) else out

    def _reach(self, at, row, anchors, axes_w, widths, kinds) -> np.ndarray:
        """How far points ``at`` (R, K, 3) of body ``row`` (base frame, at the box centre)
        move over the box (R, K) [m]: from the last joint to the first, each hinge's arm
        (the point's distance from its axis plus what the joints after it move it) times
        its half-width, a slide's half-width."""
        reach = np.zeros(at.shape[:2])
        for jj in range(len(self._joint_list) - 1, -1, -1):
            if not self._moves[row, jj]:
                continue
            if kinds[jj] == HINGE:
                off = at - anchors[jj][:, None]
                along = np.einsum("rki,ri->rk", off, axes_w[jj])
                arm = np.sqrt(np.maximum((off * off).sum(-1) - along**2, 0.0)) + reach
            else:
                arm = np.ones(at.shape[:2])
            reach = reach + arm * widths[jj][:, None]
        return reach

    def _index(self, body: int) -> int:
        for i, entry in enumerate(self._chain):
            if entry[0] == body:
                return i
        return -1
