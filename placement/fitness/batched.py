"""The batched fitness evaluator: all candidates of a population advance together.

Same algorithm and same verdicts as the serial reference (:mod:`placement.fitness.approximation`,
run by :func:`placement.fitness.evaluation.evaluate_at`), reorganized for throughput:

- kinematics of every candidate's configurations in one vectorized call
  (:class:`placement.robot.kinematics.ChainKinematics`, held to ``mj_jacSite`` by the tests);
- the closed-form IK of the arm's family (:class:`placement.robot.closed_form.ClosedFormIK`)
  vectorized over candidates;
- the bisection runs level by level over a queue of segments of all candidates, instead
  of depth first per candidate. The final node set of a feasible candidate does not
  depend on the order (a segment's split depends only on its two end nodes), and every
  node created belongs to the final set, so the AMMVR is the minimum MVR over the nodes
  created. A candidate is infeasible iff some check fails or its final node count would
  exceed the cap, the serial rule too;
- the path is evaluated once per distinct arc length (all candidates share the dyadic
  grid of s values bisection produces) and cached across generations.

Problems with ``ik: newton`` use :class:`placement.robot.ik.NewtonIK`, the serial damped
Newton batched over candidates (the same iteration row by row).

The per-row work (kinematics, the node checks, the deviation tests, the MVR, the inverse
dynamics) runs in compiled kernels (:mod:`placement.fitness.kernels`,
:mod:`placement.robot.chain_kernels`) where numba is available, else in numpy, the
reference (``compiled=False`` or ``PLACEMENT_NUMBA=0`` forces it; tests/test_compiled.py
holds the two equal to 1e-9).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from placement.errors import ArgumentError
from placement.fitness import kernels
from placement.fitness.approximation import CHECKS, MIN_SEGMENT, hermite_segments, march_schedule
from placement.fitness.collision import CollisionChecker
from placement.fitness.dynamics import (
    InverseDynamics,
    SplineLimits,
    Splines,
    base_gravity,
    check_splines,
    check_torques,
)
from placement.fitness.mvr import mvr
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_angle, quat_to_mat, rot_z
from placement.path.orientation import axis_basis
from placement.robot.ik import NewtonIK
from placement.robot.jit import contiguous, use_compiled
from placement.robot.kinematics import ChainKinematics


class PathCache:
    """Poses and dX/ds of the path at arc lengths seen before (world frame).

    The arc lengths are kept sorted (``_keys``, with the row of each in ``_order``), so a
    lookup is one binary search for every s and the path is evaluated only at s values
    not seen before.
    """

    def __init__(self, path, speed_law):
        self.path, self.law = path, speed_law
        self._keys = np.zeros(0)
        self._order = np.zeros(0, dtype=np.int64)
        self._pos = np.zeros((0, 3))
        self._rot = np.zeros((0, 3, 3))
        self._dx = np.zeros((0, 6))
        self._speed = np.zeros(0)

    def _find(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Index into ``_keys`` of each s (clipped) and whether it is there."""
        i = np.minimum(np.searchsorted(self._keys, s), max(len(self._keys) - 1, 0))
        if not len(self._keys):
            return i, np.zeros(s.shape, dtype=bool)
        return i, self._keys[i] == s

    def lookup(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """pos (M, 3), rot (M, 3, 3), dX/ds (M, 6), s_dot (M,) at s (M,)."""
        s = np.asarray(s, dtype=float)
        i, hit = self._find(s)
        if not hit.all():
            m = np.unique(s[~hit])
            pos, quat = self.path.pose(m)
            start = len(self._pos)
            self._pos = np.concatenate([self._pos, pos])
            self._rot = np.concatenate([self._rot, quat_to_mat(quat)])
            self._dx = np.concatenate([self._dx, self.path.dpose_ds(m)])
            self._speed = np.concatenate([self._speed, self.law.speed(m, self.path.length)])
            keys = np.concatenate([self._keys, m])
            order = np.concatenate([self._order, start + np.arange(len(m))])
            sort = np.argsort(keys, kind="stable")
            self._keys, self._order = keys[sort], order[sort]
            i, _ = self._find(s)
        rows = self._order[i]
        return self._pos[rows], self._rot[rows], self._dx[rows], self._speed[rows]


_CODE = {name: i for i, name in enumerate(CHECKS)}


@dataclass
class BatchedResult:
    """Per-candidate outcome: fitness (Eq. 25), feasibility, node count and failure.

    Attributes:
        fitness: AMMVR (Eq. 23) where feasible, else 0 (P,).
        feasible: (P,).
        nodes: Final node count where feasible, else 0 (P,).
        reason: Index into :data:`placement.fitness.approximation.CHECKS` of the first
            failure found (0 where feasible) (P,). With several failures in one
            candidate, the one the level-by-level bisection meets first.
        s_fail: Arc length of that failure [m] (nan where feasible or not tied to a
            point) (P,): how far along the path the candidate got.
        node_ammvr: The paper's AMMVR, the minimum MVR at the nodes (Eq. 23), where
            feasible, else 0 (P,); ``fitness`` adds the check points
            (``ApproximationOptions.ammvr_check_points``).
    """

    fitness: np.ndarray
    feasible: np.ndarray
    nodes: np.ndarray
    reason: np.ndarray
    s_fail: np.ndarray
    node_ammvr: np.ndarray | None = None


class _Verdicts:
    """Alive flags with the first failure of each candidate (reason code and s)."""

    def __init__(self, npop: int):
        self.alive = np.ones(npop, dtype=bool)
        self.reason = np.zeros(npop, dtype=int)
        self.s = np.full(npop, np.nan)

    def kill(self, c: np.ndarray, code: int | np.ndarray, s: np.ndarray | float = np.nan) -> None:
        """Marks candidates c dead (those alive keep the first reason given)."""
        c = np.asarray(c, dtype=int)
        if not c.size:
            return
        code = np.broadcast_to(code, c.shape)
        s = np.broadcast_to(np.asarray(s, dtype=float), c.shape)
        # The first failure per candidate: in c order, and only while alive.
        first = np.zeros(c.shape, dtype=bool)
        if c.size:
            _, idx = np.unique(c, return_index=True)
            first[idx] = True
        new = first & self.alive[c]
        self.reason[c[new]] = code[new]
        self.s[c[new]] = s[new]
        self.alive[c] = False


def _inv_or_nan(jac: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.inv(jac)
    except np.linalg.LinAlgError:
        return np.full(jac.shape, np.nan)


def _rows(base: Pose) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A batch of base poses (M,) as the kernels take them: row indices and contiguous
    pos (M, 3), rot (M, 3, 3)."""
    pos = contiguous(base.pos, dtype=float)
    rot = contiguous(base.rot, dtype=float)
    return np.arange(len(pos)), pos, rot


def _take(seg: dict[str, np.ndarray], mask: np.ndarray) -> dict[str, np.ndarray]:
    """The segments (a dict of per-segment arrays) where mask holds."""
    return {k: v[mask] for k, v in seg.items()}


class BatchedEvaluator:
    """Fitness of many candidates per call, for one problem (reuse it across generations).

    Args:
        scene: The problem (closed-form or Newton IK); its path cache grows with use.
        checker: The collision checker to use when the problem checks collisions (default:
            one is built on first use and kept).
        compiled: Run the compiled kernels (True), the numpy reference (False), or choose
            by :func:`placement.robot.jit.use_compiled` (None: compiled unless
            ``PLACEMENT_NUMBA=0`` or numba is missing). Arms of other than 6 joints run
            numpy.
    """

    def __init__(
        self, scene: Problem, checker: CollisionChecker | None = None, compiled: bool | None = None
    ):
        self.scene = scene
        self._checker = checker
        self.robot = scene.robot
        self.compiled = use_compiled(compiled) and scene.robot.n == 6
        self.kin = ChainKinematics(scene.robot, compiled=self.compiled)
        w = scene.weights
        self._sx, self._sq = np.sqrt(np.asarray(w.wx, float)), np.sqrt(np.asarray(w.wq, float))
        # Arms with no closed form: damped Newton, batched over candidates.
        self.ik = scene.closed_form or NewtonIK(self.kin)
        self.opt = scene.options
        self.cache = PathCache(scene.path, scene.speed_law)
        self.is_node, self.s_march = march_schedule(scene.path, self.opt.march_samples)
        self.t_check = self.opt.check_points()
        self.length = scene.path.length
        self.limits = SplineLimits.of(scene.robot, self.opt.torque_margin)
        self._dynamics: InverseDynamics | None = None

    @property
    def dynamics(self) -> InverseDynamics:
        """The vectorized inverse dynamics of the arm (built on first use)."""
        if self._dynamics is None:
            self._dynamics = InverseDynamics(self.robot, compiled=self.compiled)
        return self._dynamics

    @property
    def checker(self) -> CollisionChecker:
        """The collision checker of this evaluator (built on first use)."""
        if self._checker is None:
            self._checker = CollisionChecker(self.scene)
        return self._checker

    def _turn(self, s: np.ndarray, knots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Rz(theta(s)) (M, 3, 3) and theta'(s) (M,) [rad/m] of rows turning about a free
        tool axis by the knot values ``knots`` (M, K) [rad] (placement.path.orientation)."""
        B, dB = axis_basis(s, self.length, knots.shape[-1])
        return rot_z(np.sum(B * knots, axis=-1)), np.sum(dB * knots, axis=-1)

    def _targets(self, inv: Pose, s: np.ndarray, knots: np.ndarray | None = None) -> Pose:
        """Path poses X_d(s) in each candidate's base frame (inv: world -> base, (M,)),
        turned about a free tool axis by the rows' ``knots`` (M, K) where given."""
        pos, rot, _, _ = self.cache.lookup(s)
        return inv @ Pose(pos, rot if knots is None else rot @ self._turn(s, knots)[0])

    def _targets_rows(self, inv_rows, c: np.ndarray, s: np.ndarray, knots) -> Pose:
        """:meth:`_targets` by :func:`placement.fitness.kernels.relative_rows`, the
        world -> base poses inv_rows (pos (P, 3), rot (P, 3, 3)) indexed by candidate c."""
        pos, rot, _, _ = self.cache.lookup(s)
        if knots is not None:
            rot = rot @ self._turn(s, knots)[0]
        return Pose(*kernels.relative_rows(c, inv_rows[0], inv_rows[1], pos,
                                           contiguous(rot)))  # fmt: skip

    def _hermite(self, h, q0, q1, d0, d1, t):
        """:func:`placement.fitness.approximation.hermite_segments` (compiled where the
        evaluator is)."""
        if not self.compiled:
            return hermite_segments(h, q0, q1, d0, d1, t)
        t = np.broadcast_to(np.asarray(t, dtype=float), (len(h), np.shape(t)[-1]))
        c = contiguous
        return kernels.hermite_rows(c(h, dtype=float), c(q0), c(q1), c(d0), c(d1), c(t))

    def _solve(self, targets: Pose, branch: np.ndarray, q_ref: np.ndarray):
        """IK of the new nodes (the closed form compiled where the evaluator is)."""
        if isinstance(self.ik, NewtonIK):
            return self.ik.solve(targets, branch, q_ref)
        return self.ik.solve(targets, branch, q_ref, compiled=self.compiled)

    def _above_singularity(self, jac: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """sigma_min(J) > threshold (Eq. 14), an SVD only where bounds cannot decide.

        With F = |J^-1|_Frobenius, 1/F <= sigma_min <= sqrt(n)/F: most nodes are far from
        the threshold, and one batched LU inverse decides them.

        Returns:
            The verdict (M,) and J^-1 (M, n, 6) (NaN where J is singular).
        """
        thr = self.opt.sigma_min
        with np.errstate(all="ignore"):
            try:
                jinv = np.linalg.inv(jac)
            except np.linalg.LinAlgError:  # an exactly singular J in the batch: row by row,
                jinv = np.stack([_inv_or_nan(j) for j in jac])  # so no row depends on others
            frob = np.linalg.norm(jinv, axis=(1, 2))
        lower, upper = 1.0 / frob, np.sqrt(jac.shape[-1]) / frob
        good = lower > thr
        unsure = ~good & ~(upper <= thr)
        if np.any(unsure):
            good[unsure] = np.linalg.svd(jac[unsure], compute_uv=False)[:, -1] > thr
        return good, jinv

    def _within(
        self, q: np.ndarray, s: np.ndarray, base: Pose, knots: np.ndarray | None = None
    ) -> np.ndarray:
        """dP and dO within the tolerances times the margin (Eq. 20-21), per row (the
        target turned by ``knots`` (M, K) where given, as :meth:`_targets`)."""
        tol, margin = self.opt.tolerance, self.opt.deviation_margin
        pos, rot, _, _ = self.cache.lookup(s)
        rot = rot if knots is None else rot @ self._turn(s, knots)[0]
        actual = self.kin.forward(q, base)
        dp = np.linalg.norm(actual.pos - pos, axis=1)
        return (dp <= tol.position * margin) & (
            mat_angle(rot, actual.rot) <= tol.orientation * margin
        )

    def _deviation(self, q, dq_chk, seg, base: Pose, tc) -> np.ndarray:
        """Steps 4-5 for the segments ``seg`` (numpy): split (S,), True where a check
        point deviates (Eq. 20-21) or the MVR dips (``mvr_tolerance``). Staged: the middle
        check point first, then the others only for the segments it passes (same verdict
        as testing all, far fewer FK rows). q, dq_chk: the Hermite at the check points
        (S, m, n); base, tc: per segment."""
        t = self.t_check
        m, mid = len(t), self.opt.mid_check()
        h = seg["sb"] - seg["sa"]
        split = ~self._within(q[:, mid], seg["sa"] + t[mid] * h, base, tc)
        rest = np.nonzero(~split)[0]
        if len(rest) and m > 1:
            others = np.delete(np.arange(m), mid)
            s_o = seg["sa"][rest, None] + t[None, others] * h[rest, None]
            ok = self._within(
                q[rest][:, others].reshape(len(rest) * (m - 1), -1),
                s_o.reshape(-1),
                base[np.repeat(rest, m - 1)],
                None if tc is None else tc[np.repeat(rest, m - 1)],
            )
            split[rest] = ~ok.reshape(-1, m - 1).all(axis=1)
        if self.opt.mvr_tolerance is not None and not split.all():
            split |= self._mvr_dips(~split, q[:, mid], dq_chk[:, mid], base, seg)
        return split

    def _deviation_compiled(self, q, dq_chk, seg, rows, knots, cp_min) -> np.ndarray:
        """:meth:`_deviation` by :func:`placement.fitness.kernels.within_mvr_segments`: the
        MVR at the check points comes from the deviation test's own kinematics, so the
        ``mvr_tolerance`` split needs no second pass, and the check points of the
        segments accepted here (final: a segment not split is never split later) lower
        ``cp_min`` (P,), the check-point AMMVR, without one either.

        Args:
            q, dq_chk: The Hermite at the check points (S, m, n).
            seg: The segments; rows: (bpos, brot) of the whole population.
            knots: Free tool axis knots of the population (P, K) or None.
            cp_min: Per candidate, the smallest MVR over the check points of its accepted
                segments (lowered in place).
        """
        t = self.t_check
        m, mid = len(t), self.opt.mid_check()
        c, sa = seg["c"], seg["sa"]
        h = seg["sb"] - sa
        s_pts = (sa[:, None] + t[None, :] * h[:, None]).reshape(-1)
        tol, margin = self.opt.tolerance, self.opt.deviation_margin
        pos, rot, _, _ = self.cache.lookup(s_pts)
        if knots is not None:
            rot = rot @ self._turn(s_pts, knots[np.repeat(c, m)])[0]
        order = np.r_[mid, np.delete(np.arange(m), mid)].astype(np.int64)
        ok, r_pts = kernels.within_mvr_segments(
            contiguous(q), contiguous(dq_chk), contiguous(c, dtype=np.int64), rows[0], rows[1],
            pos.reshape(len(c), m, 3), contiguous(rot).reshape(len(c), m, 3, 3), order,
            tol.position * margin, tol.orientation * margin, self._sx, self._sq, self.kin.ops,
        )  # fmt: skip
        split = ~ok
        if self.opt.mvr_tolerance is not None and not split.all():
            ends = (1.0 - self.opt.mvr_tolerance) * np.minimum(seg["ra"], seg["rb"])
            split |= ~split & (r_pts[:, mid] < ends)
        final = np.nonzero(~split)[0]
        if len(final) and self.opt.ammvr_check_points:
            kernels.min_at(cp_min, c[final], r_pts[final].min(axis=1))
        return split

    def _mvr_dips(self, accepted, q_mid, dq_mid, base: Pose, seg) -> np.ndarray:
        """Per segment: accepted, yet the MVR at the middle check point falls more than
        ``mvr_tolerance`` below its end nodes' (see ApproximationOptions)."""
        rows = np.nonzero(accepted)[0]
        inner = self._mvr_at(q_mid[rows], dq_mid[rows], base[rows])
        ends = (1.0 - self.opt.mvr_tolerance) * np.minimum(seg["ra"], seg["rb"])[rows]
        dips = np.zeros(len(accepted), dtype=bool)
        dips[rows] = inner < ends
        return dips

    def _mvr_at(self, q: np.ndarray, dq: np.ndarray, base: Pose) -> np.ndarray:
        """MVR (Eq. 22) at configurations q (M, n) moving as dq/ds (M, n), base (M,)."""
        _, jac = self.kin.forward_jacobian(q, base)
        return mvr(jac, np.einsum("kij,kj->ki", jac, dq), self.scene.weights)

    def _rates(self, s: np.ndarray, knots: np.ndarray | None):
        """dX_d/ds (M, 6) and the speed (M,) at s, dX_d/ds turned by the rows' free tool
        axis law ``knots`` (M, K) where given (omega_s + theta'(s) e_z)."""
        _, rot, dx, speed = self.cache.lookup(s)
        if knots is not None and knots.shape[1] > 1:  # a law: theta' about the tool axis
            dx = dx.copy()
            dx[:, 3:] += self._turn(s, knots)[1][:, None] * rot[:, :, 2]
        return dx, speed

    def _node_checks_compiled(
        self, q, s, base: Pose, knots: np.ndarray | None = None, bidx=None, rows=None
    ):
        """:meth:`_node_checks` by :func:`placement.fitness.kernels.node_rows`; with bidx
        (M,), row i has the base pose base[bidx[i]] (rows: its contiguous (pos, rot))."""
        r = self.robot
        dx, speed = self._rates(s, knots)
        dx = contiguous(dx)
        if bidx is None:
            bidx, bpos, brot = _rows(base)
        else:
            bpos, brot = rows
        q = contiguous(q)
        args = (r.lower, r.upper, r.speed_limits, self.opt.sigma_min, self._sx, self._sq)
        force = np.zeros(len(q), dtype=np.int64)
        code, rv, dq = kernels.node_rows(q, bidx, bpos, brot, dx, speed, *args, force, self.kin.ops)
        unsure = np.nonzero(code < 0)[0]
        if len(unsure):  # the bounds cannot decide: the SVD, then the rest of the checks
            _, jac = self.kin.forward_jacobian(q[unsure], base[bidx[unsure]])
            good = np.linalg.svd(jac, compute_uv=False)[:, -1] > self.opt.sigma_min
            force = np.where(good, 1, 2).astype(np.int64)
            c2, r2, d2 = kernels.node_rows(
                q[unsure], bidx[unsure], bpos, brot, dx[unsure], speed[unsure], *args, force,
                self.kin.ops,
            )  # fmt: skip
            code[unsure], rv[unsure], dq[unsure] = c2, r2, d2
        codes = np.array([0, _CODE["joint_limit"], _CODE["singular"], _CODE["joint_speed"]])
        return code == 0, rv, dq, codes[code]

    def _node_checks(self, q, s, base: Pose, knots: np.ndarray | None = None):
        """Eq. (14)-(16) for nodes (M,): ok (M,), MVR (M,) (0 where not ok), dq/ds and
        the failure code (M,) (0 where ok); dX_d/ds turned by the rows' free tool axis
        law ``knots`` (M, K) where given (:meth:`_rates`)."""
        if self.compiled:
            return self._node_checks_compiled(q, s, base, knots)
        r = self.robot
        ok = np.all((q >= r.lower) & (q <= r.upper), axis=1)
        code = np.where(ok, 0, _CODE["joint_limit"])
        rv = np.zeros(len(q))
        dq_ds = np.zeros_like(q)
        rows = np.nonzero(ok)[0]
        if not len(rows):
            return ok, rv, dq_ds, code
        _, jac = self.kin.forward_jacobian(q[rows], base[rows])
        good, jinv = self._above_singularity(jac)
        code[rows[~good]] = _CODE["singular"]
        rows, jinv = rows[good], jinv[good]
        ok[:] = False
        dx, speed = self._rates(s[rows], None if knots is None else knots[rows])
        d = np.einsum("kij,kj->ki", jinv, dx)  # dq/ds = J^-1 dX_d/ds, with the inverse at hand
        qdot = d * speed[:, None]
        fast = np.all(np.abs(qdot) <= r.speed_limits, axis=1)
        code[rows[~fast]] = _CODE["joint_speed"]
        rows, jinv, d, dx = rows[fast], jinv[fast], d[fast], dx[fast]
        ok[rows] = True
        dq_ds[rows] = d
        # Eq. (22) along J dq/ds = dX_d/ds (as placement.fitness.approximation.node_mvr):
        # r = 1 / |W_q^1/2 J^-1 W_x^-1/2 u|, u = unit(W_x^1/2 dX_d/ds).
        w = self.scene.weights
        u = np.sqrt(w.wx) * dx
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        y = np.sqrt(w.wq) * np.einsum("kij,kj->ki", jinv, u / np.sqrt(w.wx))
        rv[rows] = 1.0 / np.linalg.norm(y, axis=1)
        return ok, rv, dq_ds, code

    def evaluate(
        self, q_start: np.ndarray, base: Pose | None = None, axis: np.ndarray | None = None
    ) -> BatchedResult:
        """Runs the approximation for every candidate.

        Args:
            q_start: Start configurations (P, n) [rad].
            base: Base poses (P,), or None for the free base of Fig. 2.
            axis: Per-candidate rotation about the tool z axis on top of the path's
                orientation, X_d(s) Rz(theta(s)) (a free tool axis): theta (P,) [rad], or
                the knot values (P, K) [rad] of a law (:func:`axis_basis`); or None.
        """
        q_start = np.atleast_2d(np.asarray(q_start, dtype=float))
        npop = len(q_start)
        knots = None if axis is None else np.asarray(axis, float).reshape(npop, -1)
        if base is None:
            pos0, rot0, _, _ = self.cache.lookup(np.zeros(1))
            start = Pose(
                np.broadcast_to(pos0[0], (npop, 3)),
                np.broadcast_to(rot0[0], (npop, 3, 3))
                if knots is None
                else rot0[0] @ self._turn(np.zeros(npop), knots)[0],
            )
            base = start @ self.kin.forward(q_start).inverse()
        inv = base.inverse()
        branch = self.ik.branch_of(q_start)
        verdict = _Verdicts(npop)
        alive = verdict.alive  # updated in place by verdict.kill

        # Step 1: IK along the march by continuity, all candidates and samples at once.
        k = len(self.s_march) - 1
        pos, rot, _, _ = self.cache.lookup(self.s_march[1:])
        if knots is not None:  # X_d(s) Rz(theta(s)), (P, K) rows
            B = axis_basis(self.s_march[1:], self.length, knots.shape[1])[0]
            rot = rot[None] @ rot_z(knots @ B.T)
            pos = np.broadcast_to(pos, (*rot.shape[:-2], 3))
            targets = inv[:, None] @ Pose(pos, rot)  # (P, K)
        elif self.compiled:  # the same product, one kernel
            inv_pos, inv_rot = _rows(inv)[1:]
            targets = Pose(*kernels.relative_grid(inv_pos, inv_rot, pos, rot))
        else:
            targets = inv[:, None] @ Pose(np.broadcast_to(pos, (1, *pos.shape)), rot[None])
        if isinstance(self.ik, NewtonIK):  # loose between the nodes, as the serial march
            qm, ok = self.ik.march(targets, branch, q_start, exact=self.is_node[1:])
        else:
            qm, ok = self.ik.march(targets, branch, q_start, compiled=self.compiled)
        march_ok = ok
        node_q = [q_start] + [qm[:, i] for i in range(k)]
        idx = np.nonzero(self.is_node)[0]
        s0 = self.s_march[idx]
        n0 = len(idx)
        q0 = np.stack([node_q[i] for i in idx], axis=1)  # (P, n0, n)

        # Step 2 at the initial nodes.
        cand = np.repeat(np.arange(npop), n0)
        s_flat = np.tile(s0, npop)
        ok, rv, dq, code = self._node_checks(
            q0.reshape(-1, q_start.shape[1]), s_flat, base[cand],
            None if knots is None else knots[cand],
        )  # fmt: skip
        ok, code = ok.reshape(npop, n0), code.reshape(npop, n0)
        # In the serial order: q_s itself, then the march, then the other initial nodes.
        verdict.kill(np.nonzero(~ok[:, 0])[0], code[~ok[:, 0], 0], 0.0)
        out = np.nonzero(~march_ok.all(axis=1))[0]
        s_out = self.s_march[1:][np.argmin(march_ok[out], axis=1)]
        verdict.kill(out, _CODE["unreachable"], s_out)
        bad = np.nonzero(~ok.all(axis=1))[0]
        first = np.argmin(ok[bad], axis=1)
        verdict.kill(bad, code[bad, first], s0[first])
        if n0 > self.opt.max_nodes:
            verdict.kill(np.arange(npop), _CODE["max_nodes"])
        ammvr = rv.reshape(npop, n0).min(axis=1)
        count = np.full(npop, n0)
        # Every node created belongs to the final set: keep them for the collision check.
        collide = self.scene.collision_checked
        keep = collide or self.opt.spline_limits or self.opt.ammvr_check_points
        kept = [(cand, s_flat, q0.reshape(-1, q_start.shape[1]), dq)] if keep else []
        dq = dq.reshape(npop, n0, -1)

        # Segment queue: candidate c, and s, q, dq/ds and MVR of both ends (a, b).
        c = np.repeat(np.arange(npop), n0 - 1)
        rv = rv.reshape(npop, n0)
        seg = {
            "c": c,
            "sa": np.tile(s0[:-1], npop), "sb": np.tile(s0[1:], npop),
            "qa": q0[:, :-1].reshape(len(c), -1), "qb": q0[:, 1:].reshape(len(c), -1),
            "da": dq[:, :-1].reshape(len(c), -1), "db": dq[:, 1:].reshape(len(c), -1),
            "ra": rv[:, :-1].reshape(-1), "rb": rv[:, 1:].reshape(-1),
        }  # fmt: skip
        seg = _take(seg, alive[c])
        t = self.t_check
        if self.compiled:  # the kernels index the population's base poses by candidate
            rows = _rows(base)[1:]
            inv_rows = _rows(inv)[1:]
            cp_min = np.full(npop, np.inf)
        while len(seg["c"]):
            c, h = seg["c"], seg["sb"] - seg["sa"]
            q, dq_chk = self._hermite(h, seg["qa"], seg["qb"], seg["da"], seg["db"], t)
            # Step 4-5, staged: the middle check point first, then the others only for
            # the segments it passes (same verdict as testing all, far fewer FK rows).
            tc = None if knots is None else knots[c]
            if self.compiled:
                split = self._deviation_compiled(q, dq_chk, seg, rows, knots, cp_min)
            else:
                split = self._deviation(q, dq_chk, seg, base[c], tc)
            seg = _take(seg, split)
            if not len(seg["c"]):
                break
            # Too fine a split means a jump; more nodes than the cap is infeasible.
            c, h = seg["c"], seg["sb"] - seg["sa"]
            jump = h < MIN_SEGMENT * self.length
            verdict.kill(c[jump], _CODE["discontinuity"], seg["sa"][jump])
            count += np.bincount(c, minlength=npop)
            verdict.kill(np.nonzero(count > self.opt.max_nodes)[0], _CODE["max_nodes"])
            seg = _take(seg, alive[c])
            if not len(seg["c"]):
                break
            # Step 3: a new node at the midpoint, IK warm-started from the spline.
            c, h = seg["c"], seg["sb"] - seg["sa"]
            sm = 0.5 * (seg["sa"] + seg["sb"])
            q_pred = self._hermite(h, seg["qa"], seg["qb"], seg["da"], seg["db"], np.array([0.5]))
            kc = None if knots is None else knots[c]
            if self.compiled:
                qm, ok = self._solve(self._targets_rows(inv_rows, c, sm, kc), branch[c],
                                     q_pred[0][:, 0])  # fmt: skip
                okn, rvm, dm, code = self._node_checks_compiled(qm, sm, base, kc, c, rows)
            else:
                qm, ok = self._solve(self._targets(inv[c], sm, kc), branch[c], q_pred[0][:, 0])
                okn, rvm, dm, code = self._node_checks(qm, sm, base[c], kc)
            code = np.where(ok, code, _CODE["unreachable"])
            ok &= okn
            verdict.kill(c[~ok], code[~ok], sm[~ok])
            if self.compiled:
                kernels.min_at(ammvr, c[ok], rvm[ok])
            else:
                np.minimum.at(ammvr, c, np.where(ok, rvm, np.inf))
            if keep:
                kept.append((c[ok], sm[ok], qm[ok], dm[ok]))
            live = alive[c]
            seg, sm, qm, dm, rvm = _take(seg, live), sm[live], qm[live], dm[live], rvm[live]
            left = {**seg, "sb": sm, "qb": qm, "db": dm, "rb": rvm}
            right = {**seg, "sa": sm, "qa": qm, "da": dm, "ra": rvm}
            seg = {k: np.concatenate([left[k], right[k]]) for k in seg}
        node_ammvr = ammvr.copy()
        if keep and np.any(alive):
            # The cheaper checks first: kinematic limits, collisions, then the torques.
            sp = self._final_splines(alive, kept)
            if self.opt.spline_limits:
                failure, points = check_splines(
                    sp, npop, self.scene.speed_law, self.length, self.limits, self.compiled
                )
                self._kill(verdict, failure)
            if collide:
                self._reject_collisions(verdict, base, kept)
            if self.opt.spline_limits:
                self._reject_torques(verdict, base, failure, points)
            if self.opt.ammvr_check_points and self.compiled:
                np.minimum(ammvr, cp_min, out=ammvr)  # from the deviation tests
            elif self.opt.ammvr_check_points:
                self._check_point_mvr(ammvr, alive, base, sp)
        fitness = np.where(alive, ammvr, 0.0)
        return BatchedResult(
            fitness, alive, np.where(alive, count, 0), verdict.reason, verdict.s,
            np.where(alive, node_ammvr, 0.0),
        )  # fmt: skip

    @staticmethod
    def _final_splines(alive: np.ndarray, kept: list) -> Splines:
        """The final segments of the candidates alive (every node created is final)."""
        c = np.concatenate([k[0] for k in kept])
        live = alive[c]
        sp, _ = Splines.from_nodes(
            c[live],
            np.concatenate([k[1] for k in kept])[live],
            np.concatenate([k[2] for k in kept])[live],
            np.concatenate([k[3] for k in kept])[live],
        )
        return sp

    @staticmethod
    def _kill(verdict: _Verdicts, failure) -> None:
        bad = np.nonzero(failure.code)[0]
        verdict.kill(bad, failure.code[bad], failure.s[bad])

    def _reject_torques(self, verdict: _Verdicts, base: Pose, failure, points) -> None:
        """Marks dead the candidates alive whose torques break a limit between the nodes
        (:func:`placement.fitness.dynamics.check_torques`, by the vectorized Newton-Euler
        pass)."""
        gravity = base_gravity(self.robot, base.rot)

        def torques(c, q, qd, qdd):
            return self.dynamics.torques(q, qd, qdd, gravity[c])

        check_torques(
            points, failure, verdict.alive, self.limits, torques, self.t_check, self.compiled
        )
        self._kill(verdict, failure)

    def _check_point_mvr(self, ammvr, alive, base: Pose, sp: Splines) -> None:
        """Lowers each live candidate's AMMVR to the smallest MVR at the deviation check
        points of its final segments (as the serial
        :func:`placement.fitness.evaluation.check_point_mvr`)."""
        live = alive[sp.c]
        if not np.any(live):
            return
        c = sp.c[live]
        q, dq = self._hermite(
            (sp.sb - sp.sa)[live], sp.qa[live], sp.qb[live], sp.da[live], sp.db[live],
            self.t_check,
        )  # fmt: skip
        m, n = len(self.t_check), q.shape[-1]
        rows = np.repeat(c, m)
        r = self._mvr_at(q.reshape(-1, n), dq.reshape(-1, n), base[rows])
        np.minimum.at(ammvr, rows, r)

    def _reject_collisions(self, verdict: _Verdicts, base: Pose, kept: list) -> None:
        """Marks dead the feasible candidates whose motion touches the cell or itself.

        Runs after every other check, on the survivors only, all in one screen
        (:meth:`placement.fitness.collision.CollisionChecker.screen`: the base once per
        base pose, then the nodes, then the spline by bisection).
        """
        alive = verdict.alive
        c = np.concatenate([k[0] for k in kept])
        keep = alive[c]
        c = c[keep]
        s = np.concatenate([k[1] for k in kept])[keep]
        q = np.concatenate([k[2] for k in kept])[keep]
        dq = np.concatenate([k[3] for k in kept])[keep]
        order = np.lexsort((s, c))
        c, s, q, dq = c[order], s[order], q[order], dq[order]
        ids = np.nonzero(alive)[0]
        start = np.searchsorted(c, ids, side="left")
        stop = np.searchsorted(c, ids, side="right")
        contacts = self.checker.screen(base[ids], s, q, dq, start, stop)
        hit = np.array([x is not None for x in contacts], dtype=bool)
        s_hit = np.array([x.s if x is not None else np.nan for x in contacts], dtype=float)
        verdict.kill(ids[hit], _CODE["collision"], s_hit[hit])


class MemoizedFitness:
    """Remembers the fitness of candidates already scored (exact byte match of q_s, base).

    A GA re-submits many unchanged chromosomes (pairs not crossed, genes not mutated, the
    elite); those are looked up instead of re-run. Bounded: the oldest entries go first.

    Args:
        evaluate: Batch fitness callable (q_start (P, n), base | None) -> (P,).
        capacity: Entries kept.
    """

    def __init__(self, evaluate, capacity: int = 200_000):
        self.evaluate = evaluate
        self.capacity = capacity
        self._memo: dict[bytes, float] = {}
        self.hits = 0

    def __call__(
        self, q_start: np.ndarray, base: Pose | None = None, axis: np.ndarray | None = None
    ) -> np.ndarray:
        q_start = contiguous(np.atleast_2d(q_start), dtype=float)
        keys = [
            q_start[i].tobytes()
            if base is None
            else q_start[i].tobytes() + base.pos[i].tobytes() + base.rot[i].tobytes()
            for i in range(len(q_start))
        ]
        if axis is not None:  # a free tool axis: theta is part of the candidate
            axis = np.asarray(axis, dtype=float).reshape(len(q_start), -1)
            keys = [k + b"axis" + axis[i].tobytes() for i, k in enumerate(keys)]
        out = np.empty(len(q_start))
        todo = []
        for i, k in enumerate(keys):
            v = self._memo.get(k)
            if v is None:
                todo.append(i)
            else:
                out[i] = v
        self.hits += len(q_start) - len(todo)
        if todo:
            idx = np.array(todo)
            b = None if base is None else base[idx]
            out[idx] = (
                self.evaluate(q_start[idx], b)
                if axis is None
                else self.evaluate(q_start[idx], b, axis[idx])
            )
            for i in todo:
                self._memo[keys[i]] = float(out[i])
            while len(self._memo) > self.capacity:
                self._memo.pop(next(iter(self._memo)))
        return out


_WORKER: BatchedEvaluator | None = None


def _worker_init(scene: Problem) -> None:
    global _WORKER
    _WORKER = BatchedEvaluator(scene)


def _worker_eval(args: tuple[np.ndarray, np.ndarray | None, np.ndarray | None]) -> np.ndarray:
    q, pos, rot = args
    return _WORKER.evaluate(q, None if pos is None else Pose(pos, rot)).fitness


class ParallelEvaluator:
    """The batched evaluator over a pool of worker processes, one chunk of the population each.

    Each worker keeps its own evaluator and path cache for the life of the pool. Results
    are those of :class:`BatchedEvaluator` exactly (the chunks are independent).

    Args:
        scene: The scene.
        workers: Worker processes (>= 2; use :class:`BatchedEvaluator` for one).
    """

    def __init__(self, scene: Problem, workers: int = 2):
        import multiprocessing as mp

        if workers < 2:
            raise ArgumentError(f"workers: must be >= 2, got {workers}; fix: use BatchedEvaluator")
        self.workers = workers
        # fork: the scene (compiled model, path) is inherited, not pickled.
        self._pool = mp.get_context("fork").Pool(workers, _worker_init, (scene,))

    def fitness(self, q_start: np.ndarray, base: Pose | None = None) -> np.ndarray:
        q_start = np.atleast_2d(q_start)
        chunks = np.array_split(np.arange(len(q_start)), self.workers)
        args = [
            (
                q_start[c],
                None if base is None else base.pos[c],
                None if base is None else base.rot[c],
            )
            for c in chunks
        ]
        return np.concatenate(self._pool.map(_worker_eval, args))

    def close(self) -> None:
        self._pool.close()
        self._pool.join()

    def __enter__(self) -> ParallelEvaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
