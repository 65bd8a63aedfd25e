"""A lower bound of the robot's clearance over a box of configurations, vectorized.

The collision screen of :mod:`placement.fitness.collision` certifies whole pieces of a
motion free of contact without MuJoCo: for a box of configurations q_mid +- delta (the
joint-space hull of a piece of the spline) and a base pose, :meth:`Clearance.bound` gives
a number below the distance of every geom pair MuJoCo would test, at every configuration
of the box. Where it is above the tolerated penetration, no configuration of the piece is
in contact; only the rest goes to MuJoCo's exact check. Three conservative steps:

- **Spheres.** Each moving robot geom is contained in a set of spheres
  (:class:`placement.fitness.spheres.SphereSet`).
- **Motion.** Over the box, a sphere centre p moves at most D = sum_j R_j delta_j from its
  place at q_mid, where R_j bounds its distance from joint j's axis: R_j = |p - a_j| at
  q_mid plus sum_{k after j} R_k delta_k (the joints after j move p relative to a_j by no
  more), from the last joint to the first (a slide moves it by delta_j: R_j = 1). Each
  sphere is inflated by D.
- **Distances.** Robot vs robot: sphere vs sphere, over the geom pairs MuJoCo tests
  (not welded together, not parent and child, not excluded, contype/conaffinity match,
  plus the explicit pairs; the coarse spheres). Robot vs the static cell: the finer
  spheres (capsules to :data:`FINE_EXCESS`) against the signed-distance grid of the
  cell's bounded geoms (:mod:`placement.fitness.distance_grid`, cached per cell; exact
  primitive distances where the grid cannot clear a sphere), and planes as exact
  half-spaces. Geoms fixed to the base body (the floor under a base of a scene without
  a workcell) are evaluated in the base frame. The compiled kernel is
  :mod:`placement.fitness.clearance_kernel`.
"""

from __future__ import annotations

import mujoco
import numpy as np

from placement.fitness.clearance_kernel import bound_kernel
from placement.fitness.distance_grid import distance_grid, geom_distance
from placement.fitness.spheres import SphereSet

_PLANE = int(mujoco.mjtGeom.mjGEOM_PLANE)
_SPHERE = int(mujoco.mjtGeom.mjGEOM_SPHERE)
_CAPSULE = int(mujoco.mjtGeom.mjGEOM_CAPSULE)
_CYLINDER = int(mujoco.mjtGeom.mjGEOM_CYLINDER)
_BOX = int(mujoco.mjtGeom.mjGEOM_BOX)
_HINGE = int(mujoco.mjtJoint.mjJNT_HINGE)
_SLIDE = int(mujoco.mjtJoint.mjJNT_SLIDE)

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
                if kind not in (_HINGE, _SLIDE):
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
        # Coarse spheres for the robot's own pairs (their count multiplies), fine ones
        # (FINE_EXCESS) against the cell (their count adds): one set, coarse first.
        coarse = SphereSet.fit(m, moving)
        self._coarse = len(coarse.radius)
        self.spheres = SphereSet.concat(coarse, SphereSet.fit(m, moving, FINE_EXCESS))
        body_row = {b: i for i, b in enumerate(self.bodies)}
        self._sphere_body = np.array([body_row[b] for b in self.spheres.body], dtype=int)
        # Joints that move each sphere, base to tip: (sphere, chain position) masks.
        self._joint_list = [
            (i, k) for i, (_, _, _, _, js) in enumerate(self._chain) for k in range(len(js))
        ]
        ancestors = {}
        for i, (_, parent, *_rest) in enumerate(self._chain):
            ancestors[i] = [*ancestors.get(body_row.get(parent, -1), []), i]
        self._moves = np.zeros((len(self.spheres.radius), len(self._joint_list)), dtype=bool)
        for s, row in enumerate(self._sphere_body):
            for jj, (i, _) in enumerate(self._joint_list):
                self._moves[s, jj] = i in ancestors[row]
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
        # Robot geoms welded to the base (its pedestal) hold fixed spheres in the base
        # frame, for the pairs with moving links.
        base_geoms = sorted({b for _, b in self_pairs if b not in set(moving)})
        self._base_spheres = SphereSet.fit(m, np.array(base_geoms, dtype=int))
        base_pose = (d.xpos[base_id].copy(), d.xmat[base_id].reshape(3, 3).copy())
        self._base_centre = self._to_base(
            m, d, self._base_spheres, base_id, base_pose
        )  # (Sb, 3) in the base frame
        sid = self.spheres.geom[: self._coarse]
        pairs_i, pairs_k = [], []
        for a, b in self_pairs:
            ia = np.nonzero(sid == a)[0]
            if b in set(moving):
                ib = np.nonzero(sid == b)[0]
            else:
                ib = len(self.spheres.geom) + np.nonzero(self._base_spheres.geom == b)[0]
            pairs_i.append(np.repeat(ia, len(ib)))
            pairs_k.append(np.tile(ib, len(ia)))
        self._pi = np.concatenate(pairs_i) if pairs_i else np.zeros(0, dtype=int)
        self._pk = np.concatenate(pairs_k) if pairs_k else np.zeros(0, dtype=int)
        # The cell: which spheres face it, planes, geoms on the base body, a grid for the rest.
        facing = sorted({a for a, _ in cell_pairs})
        self._facing = np.isin(self.spheres.geom, facing)
        self._facing[: self._coarse] = False
        targets = sorted({g for _, g in cell_pairs})
        self._planes, self._on_base, bounded = [], [], []
        for g in targets:
            pos, rot = d.geom_xpos[g].copy(), d.geom_xmat[g].reshape(3, 3).copy()
            if m.geom_bodyid[g] == base_id or weld[m.geom_bodyid[g]] == weld[base_id] != 0:
                bpos, brot = base_pose
                self._on_base.append((g, brot.T @ (pos - bpos), brot.T @ rot))
            elif int(m.geom_type[g]) == _PLANE:
                self._planes.append((pos, rot[:, 2].copy()))
            else:
                bounded.append((g, pos, rot))
        self._bounded = bounded
        self._grid = distance_grid(m, bounded) if bounded else None
        self._model = m
        self._flat = self._flatten(m)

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
        if any(int(m.geom_type[g]) != _PLANE for g, _, _ in self._on_base):
            raise ValueError("only planes are bounded among the non-robot geoms on the base")
        base_pt = np.array([p for _, p, _ in self._on_base], dtype=float).reshape(-1, 3)
        base_n = np.array([r[:, 2] for _, _, r in self._on_base], dtype=float).reshape(-1, 3)
        plane_pt = np.array([p for p, _ in self._planes], dtype=float).reshape(-1, 3)
        plane_n = np.array([n for _, n in self._planes], dtype=float).reshape(-1, 3)
        kinds = {_SPHERE: 0, _CAPSULE: 1, _CYLINDER: 2, _BOX: 3}
        gkind = np.array([kinds.get(int(m.geom_type[g]), 4) for g, _, _ in self._bounded])
        gpos = np.array([p for _, p, _ in self._bounded], dtype=float).reshape(-1, 3)
        grot = np.array([r for _, _, r in self._bounded], dtype=float).reshape(-1, 3, 3)
        gsize = np.array([m.geom_size[g] for g, _, _ in self._bounded]).reshape(-1, 3)
        gaabb = np.array([m.geom_aabb[g] for g, _, _ in self._bounded]).reshape(-1, 6)
        grid = self._grid
        origin = grid.origin if grid is not None else np.zeros(3)
        step = grid.step if grid is not None else 1.0
        values = grid.values if grid is not None else np.zeros((1, 1, 1))
        flat = (
            parent, lpos, lrot, jstart, jkind, jarm, jaxis, janchor, jq0,
            self._sphere_body.astype(np.int64), self.spheres.centre, self.spheres.radius,
            self._facing, self._moves, self._base_centre.reshape(-1, 3),
            self._base_spheres.radius, self._pi.astype(np.int64), self._pk.astype(np.int64),
            plane_pt, plane_n, base_pt, base_n, origin, float(step), values, grid is not None,
            gkind.astype(np.int64), gpos, grot, gsize.astype(float), gaabb.astype(float),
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

    @staticmethod
    def _to_base(m, d, spheres: SphereSet, base_id: int, base_pose) -> np.ndarray:
        bpos, brot = base_pose
        out = np.zeros((len(spheres.radius), 3))
        for i, (b, c) in enumerate(zip(spheres.body, spheres.centre, strict=True)):
            world = d.xpos[b] + d.xmat[b].reshape(3, 3) @ c
            out[i] = brot.T @ (world - bpos)
        return out

    def bound(
        self, pos: np.ndarray, rot: np.ndarray, q_mid: np.ndarray, delta: np.ndarray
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
        """
        kernel = bound_kernel()
        if not kernel or not len(q_mid):
            return self.bound_numpy(pos, rot, q_mid, delta)
        return kernel(
            np.ascontiguousarray(pos, dtype=float), np.ascontiguousarray(rot, dtype=float),
            np.ascontiguousarray(q_mid, dtype=float), np.ascontiguousarray(delta, dtype=float),
            *self._flat,
        )  # fmt: skip

    def bound_numpy(
        self, pos: np.ndarray, rot: np.ndarray, q_mid: np.ndarray, delta: np.ndarray
    ) -> np.ndarray:
        """:meth:`bound` in numpy (the reference of the compiled kernel).

        Args:
            pos: Base positions (R, 3) [m].
            rot: Base rotations (R, 3, 3).
            q_mid: Box centres (R, n) [rad].
            delta: Box half-widths (R, n) [rad] (>= 0).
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
                if kind == _HINGE:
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
        sb = self._sphere_body
        centre = bpos[:, sb] + np.einsum("rsij,sj->rsi", brot[:, sb], self.spheres.centre)
        # Motion of each sphere over the box, from the last joint to the first.
        reach = np.zeros(centre.shape[:2])
        moved = np.zeros(centre.shape[:2])
        for jj in range(len(self._joint_list) - 1, -1, -1):
            mask = self._moves[:, jj]
            if not mask.any():
                continue
            if kinds[jj] == _HINGE:
                off = centre - anchors[jj][:, None]
                along = np.einsum("rsi,ri->rs", off, axes_w[jj])
                arm = np.sqrt(np.maximum((off * off).sum(-1) - along**2, 0.0)) + moved
            else:
                arm = np.ones(centre.shape[:2])
            step = np.where(mask, arm * widths[jj][:, None], 0.0)
            reach += step
            moved += step
        radius = self.spheres.radius[None] + reach
        out = np.full(rows, np.inf)
        if len(self._pi):
            allc = np.concatenate(
                [centre, np.broadcast_to(self._base_centre, (rows, *self._base_centre.shape))],
                axis=1,
            )
            fixed = np.broadcast_to(self._base_spheres.radius, (rows, len(self._base_centre)))
            allr = np.concatenate([radius, fixed], axis=1)
            gap = np.linalg.norm(allc[:, self._pi] - allc[:, self._pk], axis=-1)
            out = np.minimum(out, (gap - allr[:, self._pi] - allr[:, self._pk]).min(axis=1))
        if self._facing.any():
            c, r = centre[:, self._facing], radius[:, self._facing]
            for g, gpos, grot in self._on_base:
                local = (c - gpos) @ grot
                out = np.minimum(out, (geom_distance(self._model, g, local) - r).min(axis=1))
            if self._planes or self._grid is not None:
                world = pos[:, None] + np.einsum("rij,rsj->rsi", rot, c)
                for ppos, normal in self._planes:
                    out = np.minimum(out, (((world - ppos) @ normal) - r).min(axis=1))
                if self._grid is not None:
                    near = self._grid.lower(world) - r
                    exact = np.full(near.shape, np.inf)
                    for g, gpos, grot in self._bounded:
                        exact = np.minimum(
                            exact, geom_distance(self._model, g, (world - gpos) @ grot)
                        )
                    near = np.where(near > 0.0, near, exact - r)
                    out = np.minimum(out, near.min(axis=1))
        return out

    def _index(self, body: int) -> int:
        for i, entry in enumerate(self._chain):
            if entry[0] == body:
                return i
        return -1
