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
  plus the explicit pairs). Robot vs the static cell: a signed-distance grid of the cell's
  bounded geoms, computed once per cell from their primitives (exact for spheres,
  capsules, boxes, cylinders; the local bounding box for anything else, which contains
  it): the distance at p is at least grid(v) - |p - v| at the grid vertex v nearest p
  (distance is 1-Lipschitz), and planes are exact half-spaces. Geoms fixed to the base
  body (the floor under a base of a scene without a workcell) are evaluated in the base
  frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from placement.fitness.spheres import SphereSet

_PLANE = int(mujoco.mjtGeom.mjGEOM_PLANE)
_SPHERE = int(mujoco.mjtGeom.mjGEOM_SPHERE)
_CAPSULE = int(mujoco.mjtGeom.mjGEOM_CAPSULE)
_CYLINDER = int(mujoco.mjtGeom.mjGEOM_CYLINDER)
_BOX = int(mujoco.mjtGeom.mjGEOM_BOX)
_HINGE = int(mujoco.mjtJoint.mjJNT_HINGE)
_SLIDE = int(mujoco.mjtJoint.mjJNT_SLIDE)

GRID_POINTS = 64
"""Grid vertices along the cell's longest side (the spacing follows); where the grid's
bound of a sphere is not positive, its exact distance to each cell geom is taken."""
GRID_PAD = 0.25
"""Margin of the grid around the cell's bounded geoms [m]."""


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


def geom_distance(m: mujoco.MjModel, g: int, p: np.ndarray) -> np.ndarray:
    """Signed distance [m] from points p (..., 3), in geom g's frame, to the geom: exact for
    planes, spheres, capsules, boxes and cylinders; to the geom's local bounding box (a
    lower bound) for any other type."""
    kind, size = int(m.geom_type[g]), m.geom_size[g]
    if kind == _PLANE:
        return p[..., 2]
    if kind == _SPHERE:
        return np.linalg.norm(p, axis=-1) - size[0]
    if kind == _CAPSULE:
        z = np.clip(p[..., 2], -size[1], size[1])
        return np.sqrt(p[..., 0] ** 2 + p[..., 1] ** 2 + (p[..., 2] - z) ** 2) - size[0]
    if kind == _CYLINDER:
        dr = np.hypot(p[..., 0], p[..., 1]) - size[0]
        dz = np.abs(p[..., 2]) - size[1]
        outside = np.hypot(np.maximum(dr, 0.0), np.maximum(dz, 0.0))
        return outside + np.minimum(np.maximum(dr, dz), 0.0)
    if kind == _BOX:
        centre, half = np.zeros(3), size[:3]
    else:
        centre, half = m.geom_aabb[g][:3], m.geom_aabb[g][3:]
    q = np.abs(p - centre) - half
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=-1)
    return outside + np.minimum(q.max(axis=-1), 0.0)


@dataclass(frozen=True)
class _Grid:
    """Signed distance to the union of geoms at grid vertices (world frame)."""

    origin: np.ndarray
    step: float
    values: np.ndarray  # (nx, ny, nz)

    def lower(self, p: np.ndarray) -> np.ndarray:
        """A lower bound of the distance at points p (..., 3) [m]."""
        shape = np.array(self.values.shape)
        idx = np.clip(np.rint((p - self.origin) / self.step), 0, shape - 1).astype(np.intp)
        v = self.origin + idx * self.step
        return self.values[idx[..., 0], idx[..., 1], idx[..., 2]] - np.linalg.norm(p - v, axis=-1)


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
        self.spheres = SphereSet.fit(m, moving)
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
        sid = self.spheres.geom
        pairs_i, pairs_k = [], []
        for a, b in self_pairs:
            ia = np.nonzero(sid == a)[0]
            if b in set(moving):
                ib = np.nonzero(sid == b)[0]
            else:
                ib = len(sid) + np.nonzero(self._base_spheres.geom == b)[0]
            pairs_i.append(np.repeat(ia, len(ib)))
            pairs_k.append(np.tile(ib, len(ia)))
        self._pi = np.concatenate(pairs_i) if pairs_i else np.zeros(0, dtype=int)
        self._pk = np.concatenate(pairs_k) if pairs_k else np.zeros(0, dtype=int)
        # The cell: which spheres face it, planes, geoms on the base body, a grid for the rest.
        facing = sorted({a for a, _ in cell_pairs})
        self._facing = np.isin(sid, facing)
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
        self._grid = self._make_grid(m, bounded) if bounded else None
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

    @staticmethod
    def _make_grid(m: mujoco.MjModel, geoms: list) -> _Grid:
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        for g, pos, rot in geoms:
            centre, half = m.geom_aabb[g][:3], m.geom_aabb[g][3:]
            corners = np.array(np.meshgrid(*[[-1, 1]] * 3, indexing="ij")).reshape(3, -1).T
            world = pos + (centre + corners * half) @ rot.T
            lo, hi = np.minimum(lo, world.min(0)), np.maximum(hi, world.max(0))
        lo, hi = lo - GRID_PAD, hi + GRID_PAD
        step = float((hi - lo).max()) / (GRID_POINTS - 1)
        counts = np.ceil((hi - lo) / step - 1e-9).astype(int) + 1
        axes = [lo[i] + step * np.arange(counts[i]) for i in range(3)]
        pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
        values = np.full(pts.shape[:3], np.inf)
        for g, pos, rot in geoms:
            values = np.minimum(values, geom_distance(m, g, (pts - pos) @ rot))
        return _Grid(lo, step, values)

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
        kernel = _kernel()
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


# --------------------------------------------------------------------------- compiled


try:  # the compiled kernel; without numba the numpy code of Clearance.bound_numpy runs
    import numba
except ImportError:  # pragma: no cover - numba is installed where it is available
    numba = None


def _njit(**options):
    """numba.njit cached to disk (the first run compiles once), or None without numba."""
    if numba is None:
        return lambda f: None
    return numba.njit(cache=True, **options)


@_njit(inline="always")
def _mv(m, v, out):  # out = m @ v (3 x 3, 3)
    for i in range(3):
        out[i] = m[i, 0] * v[0] + m[i, 1] * v[1] + m[i, 2] * v[2]


@_njit(inline="always")
def _mm(a, b, out):  # out = a @ b (3 x 3)
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]


@_njit()
def _sdf(kind, size, aabb, x, y, z):  # geom_distance for one local point
    if kind == 0:
        return np.sqrt(x * x + y * y + z * z) - size[0]
    if kind == 1:
        zc = min(max(z, -size[1]), size[1])
        return np.sqrt(x * x + y * y + (z - zc) ** 2) - size[0]
    if kind == 2:
        dr = np.sqrt(x * x + y * y) - size[0]
        dz = abs(z) - size[1]
        return np.sqrt(max(dr, 0.0) ** 2 + max(dz, 0.0) ** 2) + min(max(dr, dz), 0.0)
    if kind == 3:
        qx, qy, qz = abs(x) - size[0], abs(y) - size[1], abs(z) - size[2]
    else:
        qx = abs(x - aabb[0]) - aabb[3]
        qy = abs(y - aabb[1]) - aabb[4]
        qz = abs(z - aabb[2]) - aabb[5]
    outside = np.sqrt(max(qx, 0.0) ** 2 + max(qy, 0.0) ** 2 + max(qz, 0.0) ** 2)
    return outside + min(max(qx, qy, qz), 0.0)


@_njit()
def _bound_rows(
    pos, rot, qm, delta, parent, lpos, lrot, jstart, jkind, jarm, jaxis, janchor, jq0,
    sbody, scentre, sradius, sfacing, smoves, bcentre, bradius, pi, pk,
    plane_pt, plane_n, base_pt, base_n, origin, step, grid, has_grid,
    gkind, gpos, grot, gsize, gaabb,
):  # fmt: skip
    rows, nb, nj, ns, nfix = len(qm), len(parent), len(jkind), len(sbody), len(bcentre)
    out = np.empty(rows)
    bp = np.zeros((nb, 3))
    br = np.zeros((nb, 3, 3))
    anc = np.zeros((nj, 3))
    axw = np.zeros((nj, 3))
    wid = np.zeros(nj)
    cen = np.zeros((ns + nfix, 3))
    rad = np.zeros(ns + nfix)
    for s in range(nfix):
        cen[ns + s] = bcentre[s]
        rad[ns + s] = bradius[s]
    eye = np.eye(3)
    zero = np.zeros(3)
    x = np.zeros(3)
    m = np.zeros((3, 3))
    m2 = np.zeros((3, 3))
    tmp = np.zeros(3)
    turn = np.zeros((3, 3))
    c3 = np.zeros(3)
    wpt = np.zeros(3)
    shape = grid.shape
    for r in range(rows):
        for i in range(nb):
            p = parent[i]
            pp = zero if p < 0 else bp[p]
            pr = eye if p < 0 else br[p]
            _mv(pr, lpos[i], x)
            for d in range(3):
                x[d] += pp[d]
            _mm(pr, lrot[i], m)
            for jj in range(jstart[i], jstart[i + 1]):
                k = jarm[jj]
                q = jq0[jj]
                w = 0.0
                if k >= 0:
                    q = qm[r, k]
                    w = delta[r, k]
                _mv(m, janchor[jj], tmp)
                for d in range(3):
                    anc[jj, d] = x[d] + tmp[d]
                _mv(m, jaxis[jj], tmp)
                for d in range(3):
                    axw[jj, d] = tmp[d]
                wid[jj] = w
                ang = q - jq0[jj]
                if jkind[jj] == 3:  # hinge: turn about the anchor
                    u = jaxis[jj]
                    c, sn = np.cos(ang), np.sin(ang)
                    t = 1.0 - c
                    turn[0, 0] = t * u[0] * u[0] + c
                    turn[0, 1] = t * u[0] * u[1] - sn * u[2]
                    turn[0, 2] = t * u[0] * u[2] + sn * u[1]
                    turn[1, 0] = t * u[0] * u[1] + sn * u[2]
                    turn[1, 1] = t * u[1] * u[1] + c
                    turn[1, 2] = t * u[1] * u[2] - sn * u[0]
                    turn[2, 0] = t * u[0] * u[2] - sn * u[1]
                    turn[2, 1] = t * u[1] * u[2] + sn * u[0]
                    turn[2, 2] = t * u[2] * u[2] + c
                    _mm(m, turn, m2)
                    m[:, :] = m2
                    _mv(m, janchor[jj], tmp)
                    for d in range(3):
                        x[d] = anc[jj, d] - tmp[d]
                else:  # slide
                    for d in range(3):
                        x[d] += axw[jj, d] * ang
            bp[i] = x
            br[i] = m
        for s in range(ns):
            b = sbody[s]
            _mv(br[b], scentre[s], c3)
            for d in range(3):
                c3[d] += bp[b, d]
            moved = 0.0
            for jj in range(nj - 1, -1, -1):
                if not smoves[s, jj]:
                    continue
                arm = 1.0
                if jkind[jj] == 3:
                    o0 = c3[0] - anc[jj, 0]
                    o1 = c3[1] - anc[jj, 1]
                    o2 = c3[2] - anc[jj, 2]
                    along = o0 * axw[jj, 0] + o1 * axw[jj, 1] + o2 * axw[jj, 2]
                    arm = np.sqrt(max(o0 * o0 + o1 * o1 + o2 * o2 - along * along, 0.0))
                    arm += moved
                moved += arm * wid[jj]
            cen[s] = c3
            rad[s] = sradius[s] + moved
        best = np.inf
        for e in range(len(pi)):
            i1, i2 = pi[e], pk[e]
            dx = cen[i1, 0] - cen[i2, 0]
            dy = cen[i1, 1] - cen[i2, 1]
            dz = cen[i1, 2] - cen[i2, 2]
            g = np.sqrt(dx * dx + dy * dy + dz * dz) - rad[i1] - rad[i2]
            if g < best:
                best = g
        for s in range(ns):
            if not sfacing[s]:
                continue
            for e in range(len(base_pt)):
                g = -rad[s]
                for d in range(3):
                    g += (cen[s, d] - base_pt[e, d]) * base_n[e, d]
                if g < best:
                    best = g
            _mv(rot[r], cen[s], wpt)
            for d in range(3):
                wpt[d] += pos[r, d]
            for e in range(len(plane_pt)):
                g = -rad[s]
                for d in range(3):
                    g += (wpt[d] - plane_pt[e, d]) * plane_n[e, d]
                if g < best:
                    best = g
            if has_grid:
                ix = min(max(int(np.rint((wpt[0] - origin[0]) / step)), 0), shape[0] - 1)
                iy = min(max(int(np.rint((wpt[1] - origin[1]) / step)), 0), shape[1] - 1)
                iz = min(max(int(np.rint((wpt[2] - origin[2]) / step)), 0), shape[2] - 1)
                vx = wpt[0] - (origin[0] + ix * step)
                vy = wpt[1] - (origin[1] + iy * step)
                vz = wpt[2] - (origin[2] + iz * step)
                g = grid[ix, iy, iz] - np.sqrt(vx * vx + vy * vy + vz * vz) - rad[s]
                if g <= 0.0:  # near the cell: the exact distance to each geom
                    g = np.inf
                    for e in range(len(gkind)):
                        for d in range(3):
                            tmp[d] = wpt[d] - gpos[e, d]
                        lx = (
                            tmp[0] * grot[e, 0, 0] + tmp[1] * grot[e, 1, 0] + tmp[2] * grot[e, 2, 0]
                        )
                        ly = (
                            tmp[0] * grot[e, 0, 1] + tmp[1] * grot[e, 1, 1] + tmp[2] * grot[e, 2, 1]
                        )
                        lz = (
                            tmp[0] * grot[e, 0, 2] + tmp[1] * grot[e, 1, 2] + tmp[2] * grot[e, 2, 2]
                        )
                        g = min(g, _sdf(gkind[e], gsize[e], gaabb[e], lx, ly, lz))
                    g -= rad[s]
                if g < best:
                    best = g
        out[r] = best
    return out


def _kernel():
    return _bound_rows if numba is not None else None
