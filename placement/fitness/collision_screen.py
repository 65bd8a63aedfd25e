"""The collision screen: the full check's verdict for many candidates at once.

:class:`CollisionScreen` is the screening half of
:class:`placement.fitness.collision.CollisionChecker` (which holds the model and the full
check). For a population of candidates (node arrays, candidate by candidate), in this
order, each stage only for the candidates still free:

1. the base against the cell, once per distinct base pose (bounding spheres, then the
   primitive pair bound of :mod:`placement.fitness.clearance_pairs`, then
   ``mj_geomDistance`` for the pairs neither clears);
2. the nodes: the clearance bound of :mod:`placement.fitness.clearance` (and the joint
   tables of :mod:`placement.fitness.collision_tables`) at each node, MuJoCo's exact check
   (``mj_kinematics`` + ``mj_collision``) where the bound is not above :data:`BOUND_EPS`;
3. the spline between the nodes, piece by piece, vectorized over all candidates: a piece
   (a whole segment first, cut into :data:`FIRST_SPLIT` when uncertain, then halved) is
   free when the bound over its joint-space hull
   (:func:`placement.fitness.collision_samples.spline_hull`) is above :data:`BOUND_EPS`
   and the tables clear it. A piece with at most :data:`LEAF_POINTS` configurations of
   the full grid is a leaf: each of its grid configurations is bounded
   alone, and only those not certified go to MuJoCo, in order of arc length.

Every configuration of the full grid is either certified free by a bound below every
distance MuJoCo would report there, or checked by MuJoCo itself: the verdict is the full
check's by construction (``tests/test_collision.py``, ``tests/test_clearance.py`` compare
them). With :attr:`CollisionScreen.exact` (or a model the bound cannot handle: a ball or
free joint on the arm) nothing is certified and every grid configuration goes to MuJoCo
(the full check, vectorized the same way).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from placement.fitness.clearance import Clearance
from placement.fitness.clearance_kernel import pair_kernel
from placement.fitness.clearance_pairs import pair_lower
from placement.fitness.collision_samples import hermite_rows, spline_hull
from placement.fitness.spheres import BOX, PRIMITIVES
from placement.geometry.pose import Pose

BOUND_EPS = 1e-6
"""A configuration or a piece of motion is certified free when its clearance bound
exceeds this [m] (the slack covers rounding between the bound and MuJoCo's distances)."""
LEAF_POINTS = 8
"""A piece with at most this many configurations of the full grid is checked point by
point (bounded alone, then MuJoCo)."""
FIRST_SPLIT = 8
"""Pieces a whole segment the bound cannot clear is cut into (later pieces are halved): on
the cluttered cells its halves and quarters are seldom cleared either."""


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


class CollisionScreen:
    """The screen of :class:`placement.fitness.collision.CollisionChecker` (a mixin: the
    checker's constructor sets the model, the tables and the index arrays it uses).

    Attributes:
        exact: Certify nothing: every full-grid configuration goes to MuJoCo (the
            reference cost; default False).
        exact_checks: Configurations sent to MuJoCo so far (a counter for benchmarks).
    """

    exact: bool = False
    exact_checks: int = 0
    _base_prims: list | None = None  # the base pairs as primitives, built on first use

    # The checker's attributes used here (set by its constructor).
    model: mujoco.MjModel
    data: mujoco.MjData
    scene: Any
    options: Any
    base_id: int
    robot_geom: np.ndarray
    qpos_adr: np.ndarray
    counted: np.ndarray
    names: list[str]
    base_pairs: list[tuple[int, int]]
    tables: Any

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
        """Contacts of many candidates' motions: the full check's verdict, screened by the
        clearance bound first (see the module docstring). A candidate stops at its first
        contact.

        Args:
            bases: Base poses of the candidates (P,).
            s: Node arc lengths of all candidates, candidate by candidate, each in
                increasing order (N,) [m].
            q: Node configurations (N, n) [rad].
            dq: Node dq/ds (N, n) [rad/m].
            start: First node row of each candidate (P,).
            stop: One past its last node row (P,).

        Returns:
            Per candidate: a contact found (at a node if any, else the first along the
            path), or None.
        """
        npop = len(start)
        out: list[Contact | None] = [None] * npop
        if not npop:
            return out
        start, stop = np.asarray(start, dtype=int), np.asarray(stop, dtype=int)
        alive = np.ones(npop, dtype=bool)
        pos, quat = self._relative(bases)
        pos, quat = np.atleast_2d(pos), np.atleast_2d(quat)
        cand = np.repeat(np.arange(npop), stop - start)
        self._set_margin(0.0)
        self._screen_base(bases, cand, s, q, start, alive, out, pos, quat)
        self._screen_motion(bases, cand, s, q, dq, stop, alive, out, pos, quat)
        return out

    @property
    def clearance(self) -> Clearance | None:
        """The sphere bound of the robot's clearance (:class:`Clearance`), or None for a
        model it cannot bound (a ball or free joint on the arm): then every grid
        configuration goes to MuJoCo."""
        if self._clearance is False:
            try:
                self._clearance = Clearance(
                    self.model, self.base_id, self.robot_geom, self.qpos_adr, self.tables.pairs()
                )
            except ValueError:
                self._clearance = None
        return self._clearance  # type: ignore[return-value]

    def _uncertain(self, wpos, wrot, c, lo, hi) -> np.ndarray:
        """Per box [lo, hi] (R, n) [rad] of candidate c (R,): whether a contact is possible
        (the bound not above :data:`BOUND_EPS`, or a tabulated pair not cleared)."""
        clearance = None if self.exact else self.clearance
        if clearance is None:
            return np.ones(len(c), dtype=bool)
        bound = clearance.bound(
            wpos[c], wrot[c], 0.5 * (lo + hi), 0.5 * (hi - lo), high=2.0 * BOUND_EPS
        )  # only whether it clears BOUND_EPS matters here
        near = bound <= BOUND_EPS
        if len(self.tables):
            near |= ~self.tables.free(lo, hi)
        return near

    def _screen_motion(self, bases, cand, s, q, dq, stop, alive, out, pos, quat):
        """The nodes, then the pieces of the spline of each free candidate (stages 2 and
        3 of the module docstring)."""
        wpos = np.atleast_2d(np.asarray(bases.pos, dtype=float))
        wrot = np.asarray(bases.rot, dtype=float).reshape(-1, 3, 3)
        # The nodes first, exactly where not certified: a node in contact ends its
        # candidate before any bisection.
        rows = np.nonzero(alive[cand])[0]
        rows = rows[self._uncertain(wpos, wrot, cand[rows], q[rows], q[rows])]
        self._screen_points(cand[rows], s[rows], q[rows], alive, out, pos, quat)
        inner = np.ones(len(s), dtype=bool)
        inner[stop - 1] = False
        k = np.nonzero(inner & alive[cand])[0]
        c, sa, sb = cand[k], s[k], s[k + 1]
        per = self.options.samples_per_segment
        r_all = self._s_replay
        tiny = 1e-9
        leaves: list[tuple[np.ndarray, ...]] = []
        first = True
        while len(k):
            h = s[k + 1] - s[k]
            ta, tb = (sa - s[k]) / h, (sb - s[k]) / h
            lo, hi = spline_hull(h, q[k], q[k + 1], dq[k], dq[k + 1], ta, tb)
            near = self._uncertain(wpos, wrot, c, lo, hi)
            k, c, sa, sb, ta, tb = k[near], c[near], sa[near], sb[near], ta[near], tb[near]
            j0 = np.ceil(ta * per - tiny).astype(int)
            j1 = np.floor(tb * per + tiny).astype(int)
            count = np.maximum(j1 - j0 + 1, 0)
            count += np.searchsorted(r_all, sb, "right") - np.searchsorted(r_all, sa, "left")
            leaf = (count <= LEAF_POINTS) | (sb - sa <= tiny * max(float(s[-1]), 1.0))
            leaves.append((c[leaf], k[leaf], sa[leaf], sb[leaf], j0[leaf], j1[leaf]))
            split = ~leaf
            parts = FIRST_SPLIT if first else 2  # a whole segment not cleared: cut finer
            first = False
            f = np.arange(parts) / parts
            k, c = np.repeat(k[split], parts), np.repeat(c[split], parts)
            h = np.repeat(sb[split] - sa[split], parts)
            sa = np.repeat(sa[split], parts) + np.tile(f, int(split.sum())) * h
            sb = sa + h / parts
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
        qx = hermite_rows(h, q[kk], q[kk + 1], dq[kk], dq[kk + 1], t)
        near = self._uncertain(wpos, wrot, pc, qx, qx)
        pc, x, qx = pc[near], x[near], qx[near]
        order = np.lexsort((x, pc))
        self._screen_points(pc[order], x[order], qx[order], alive, out, pos, quat)

    def _screen_base(self, bases, cand, s, q, start, alive, out, pos, quat) -> None:
        """The base against the cell, once per distinct base pose, for the candidates
        whose bounding spheres meet."""
        if not self.base_pairs:
            return
        near = self._near_pairs(bases)
        if not self.exact:  # the pairs the primitive bound clears need no MuJoCo
            ci, pi = np.nonzero(near)
            cleared = self._base_bound(bases, ci, pi) > BOUND_EPS
            near[ci[cleared], pi[cleared]] = False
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

    def _base_bound(self, bases: Pose, ci: np.ndarray, pi: np.ndarray) -> np.ndarray:
        """A lower bound of the distance [m] of base pair pi (R,) at the base of candidate
        ci (R,) (:func:`placement.fitness.clearance_pairs.pair_lower`; -inf for a pair
        with a cell geom that is no primitive)."""
        if self._base_prims is None:
            self._base_prims = [self._base_prim(a, b) for a, b in self.base_pairs]
        out = np.full(len(ci), -np.inf)
        wpos = np.atleast_2d(np.asarray(bases.pos, dtype=float))
        wrot = np.asarray(bases.rot, dtype=float).reshape(-1, 3, 3)
        for p in np.unique(pi):
            prim = self._base_prims[p]
            if prim is None:
                continue
            (ka, sa, la, ra), (kb, sb, cb, rb) = prim
            rows = np.nonzero(pi == p)[0]
            rot = wrot[ci[rows]]
            ca = wpos[ci[rows]] + rot @ la
            n = len(rows)
            args = (
                ka, sa, ca, np.ascontiguousarray(rot @ ra), kb, sb,
                np.ascontiguousarray(np.broadcast_to(cb, (n, 3))),
                np.ascontiguousarray(np.broadcast_to(rb, (n, 3, 3))),
            )  # fmt: skip
            kernel = pair_kernel()
            if kernel is not None:
                out[rows] = kernel(*args, 2.0 * BOUND_EPS)
            else:
                out[rows] = np.clip(pair_lower(*args), 0.0, 2.0 * BOUND_EPS)
        return out

    def _base_prim(self, a: int, b: int):
        """(kind, size, pos, rot) of base geom a in the base frame and of cell geom b in
        the world, as primitives (a robot geom of another type: its bounding box), or
        None when b is no primitive."""
        m, d = self.model, self.data
        if int(m.geom_type[b]) not in PRIMITIVES:
            return None
        mujoco.mj_kinematics(m, d)  # the cell assembled with the base at the identity
        base_rot = d.xmat[self.base_id].reshape(3, 3)
        base_pos = d.xpos[self.base_id]
        ka, sa = int(m.geom_type[a]), m.geom_size[a].copy()
        pa, ra = d.geom_xpos[a].copy(), d.geom_xmat[a].reshape(3, 3).copy()
        if ka not in PRIMITIVES:
            ka, sa = BOX, m.geom_aabb[a][3:].copy()
            pa = pa + ra @ m.geom_aabb[a][:3]
        local = (ka, sa, base_rot.T @ (pa - base_pos), base_rot.T @ ra)
        world = (int(m.geom_type[b]), m.geom_size[b].copy(), d.geom_xpos[b].copy(),
                 d.geom_xmat[b].reshape(3, 3).copy())  # fmt: skip
        return local, world

    def _screen_points(self, cand, x, qx, alive, out, pos, quat) -> None:
        """MuJoCo's exact check of configurations qx (R, n) [rad] at arc lengths x (R,)
        [m] of candidates cand (R,) (grouped by candidate, in screening order), geom
        margin 0; marks dead the candidates in contact, at their first contact."""
        if not len(cand):
            return
        m, d = self.model, self.data
        qs, tol, base_id = self._qslice, self.options.margin, self.base_id
        filtered = self._filter
        kin, col = mujoco.mj_kinematics, mujoco.mj_collision
        live = alive.tolist()
        current, checked = -1, 0
        for i, c in enumerate(cand.tolist()):
            if not live[c]:
                continue
            if c != current:
                current = c
                m.body_pos[base_id] = pos[c]
                m.body_quat[base_id] = quat[c]
            d.qpos[qs] = qx[i]
            checked += 1
            kin(m, d)
            col(m, d)
            if not d.ncon:
                continue
            value = self._filtered_clearance() if filtered else min(d.contact.dist.tolist())
            if value + tol < 0.0:
                contact = self._contact_here(float(x[i]))
                if contact is not None:
                    out[c] = contact
                    alive[c] = live[c] = False
        self.exact_checks += checked

    def _filtered_clearance(self) -> float:
        """Smallest distance of a counted pair among the contacts of ``self.data`` [m]
        (negative: penetration), inf when none counts."""
        con = self.data.contact
        g, dist = con.geom, con.dist
        ok = self.counted[g[:, 0], g[:, 1]]
        return float(dist[ok].min()) if ok.any() else math.inf
