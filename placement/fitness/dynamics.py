"""The limits of the timed spline between the nodes: joint ranges, speeds, accelerations
and torques, checked exactly where their maxima can be, for a batch of candidates.

The paper checks joint values and speeds at the nodes only (Eq. 15-16); the replay of
``placement validate`` checks the whole motion densely in time, and joint accelerations
and torques too. This module closes the gap, so that a placement the fitness accepts
passes the replay's kinematic and dynamic checks (docs/method.md, "Limits between the
nodes").

The argument. On a segment the spline is the cubic of Eq. (8)-(9) in x = s - s_0,
q = A + B x + C x^2 + D x^3. Both speed laws (:mod:`placement.path.speed_law`) move with a
constant path acceleration s_ddot between their breakpoints, so s_dot^2 = alpha + beta x is
affine there (beta = 2 s_ddot). Between consecutive nodes and breakpoints (a *piece*):

- q_j(x) is a cubic: its extremes are the piece ends and the roots of q'_j (a quadratic);
- q_dot_j = q'_j s_dot; its extremes are the piece ends and where d q_dot_j / dt =
  q_ddot_j = 0;
- q_ddot_j = q''_j s_dot^2 + q'_j s_ddot = k_0 + k_1 x + k_2 x^2 with
  k_0 = 2 C alpha + B beta / 2, k_1 = 6 D alpha + 3 C beta, k_2 = 7.5 D beta: a quadratic
  (linear at constant speed), its extremes the piece ends and its vertex.

So the three kinematic checks are exact: no sampling, no margin. The acceleration jumps at
the nodes (the spline is C1) and at the breakpoints; each piece is evaluated with its own
one-sided values, which bound the replay's central differences there.

Joint torques tau = M(q) q_ddot + c(q, q_dot) + g(q) (+ armature q_ddot + damping q_dot,
as ``mj_inverse`` with constraints off) have no closed-form extremes. They are evaluated at
both one-sided ends of every piece (where the acceleration jumps), at the vertices where a
joint's |q_ddot| peaks inside a piece, and at the middle deviation check point; where that
comes within :data:`TORQUE_SCREEN` of the margin, at the other check points too. They are
held to ``ApproximationOptions.torque_margin`` of the limit, above the measured gap between
those points and the dense maximum (docs/performance.md). They run last (after the
collisions), on the candidates that pass every cheaper check. The serial reference
computes them with ``mj_inverse`` row by row (:func:`mj_inverse_torques`); the batched
evaluator with :class:`InverseDynamics`, a recursive Newton-Euler pass vectorized over rows
(held to ``mj_inverse`` by the tests).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import mujoco
import numpy as np

from placement.fitness import kernels, limit_kernels
from placement.fitness.approximation import CHECKS, Infeasibility, hermite_coefficients
from placement.fitness.cycle_time import joint_accel_limits, quadratic_roots
from placement.geometry.rotations import quat_to_mat
from placement.path.speed_law import SpeedLaw
from placement.robot.jit import use_compiled
from placement.robot.model import Robot

_CODE = {name: i for i, name in enumerate(CHECKS)}
_KINEMATIC = np.array([_CODE[k] for k in ("joint_limit", "joint_speed", "joint_acceleration")])
TORQUE_SCREEN = 0.9
"""A candidate whose torques stay below this share of the margin at its piece ends, peak
vertices and middle check points is not evaluated at its other check points."""


@dataclass(frozen=True)
class SplineLimits:
    """What the spline between the nodes is held to.

    Attributes:
        lower, upper: Joint ranges (n,) [rad].
        speed: Joint-speed limits (n,) [rad/s].
        accel: Joint-acceleration limits (n,) [rad/s^2], or None (not checked).
        torque: Joint-torque limits (n,) [N m], or None (not checked); inf where a joint
            has none.
        torque_margin: Share of ``torque`` the evaluated points must meet.
    """

    lower: np.ndarray
    upper: np.ndarray
    speed: np.ndarray
    accel: np.ndarray | None
    torque: np.ndarray | None
    torque_margin: float

    @classmethod
    def of(cls, robot: Robot, torque_margin: float) -> SplineLimits:
        """The robot's limits: accelerations from its ``joint_accel_limits`` numeric, torques
        where ``actuatorfrcrange`` sets a finite one."""
        tau = np.asarray(robot.torque_limits, dtype=float)
        return cls(
            robot.lower,
            robot.upper,
            robot.speed_limits,
            joint_accel_limits(robot),
            tau if np.any(np.isfinite(tau)) else None,
            torque_margin,
        )


@dataclass(frozen=True)
class Splines:
    """The final segments of a batch of candidates' splines (rows sorted by candidate, s).

    Attributes:
        c: Candidate of each segment (S,).
        sa, sb: Arc lengths of its ends (S,) [m].
        qa, qb: Joint values at its ends (S, n) [rad].
        da, db: dq/ds at its ends (S, n) [rad/m].
    """

    c: np.ndarray
    sa: np.ndarray
    sb: np.ndarray
    qa: np.ndarray
    qb: np.ndarray
    da: np.ndarray
    db: np.ndarray

    @classmethod
    def from_nodes(
        cls, c: np.ndarray, s: np.ndarray, q: np.ndarray, dq: np.ndarray
    ) -> tuple[Splines, np.ndarray]:
        """Segments between consecutive nodes of each candidate (nodes in any order).

        Returns:
            The segments, and the node order used (indices into the inputs).
        """
        order = np.lexsort((s, c))
        c, s, q, dq = c[order], s[order], q[order], dq[order]
        same = c[1:] == c[:-1]
        a = np.nonzero(same)[0]
        b = a + 1
        return cls(c[a], s[a], s[b], q[a], q[b], dq[a], dq[b]), order

    def points(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Segment index (S*m,), s (S*m,) [m] and local offset x (S*m,) [m] of the
        fractions t (m,) of every segment."""
        h = self.sb - self.sa
        k = np.repeat(np.arange(len(h)), len(t))
        x = (t[None, :] * h[:, None]).reshape(-1)
        return k, self.sa[k] + x, x


@dataclass(frozen=True)
class SplineFailure:
    """The first limit each candidate's spline breaks.

    Attributes:
        code: Index into :data:`CHECKS` (0 where none) (P,).
        s: Arc length [m] (nan where none) (P,).
        joint: Joint index (-1 where none) (P,).
        value: The offending |value| (rad, rad/s, rad/s^2 or N m) (P,).
        limit: The bound it broke (P,).
    """

    code: np.ndarray
    s: np.ndarray
    joint: np.ndarray
    value: np.ndarray
    limit: np.ndarray

    def infeasibility(self, i: int) -> Infeasibility | None:
        """Candidate i's failure, named (None when its spline keeps every limit)."""
        if self.code[i] == 0:
            return None
        check = CHECKS[int(self.code[i])]
        s, j, v, lim = (
            float(self.s[i]),
            int(self.joint[i]),
            float(self.value[i]),
            float(self.limit[i]),
        )
        deg = np.degrees
        if check == "joint_limit":
            text = f"joint {j + 1} reaches {deg(v):.2f} deg, beyond {deg(lim):.1f} deg"
        elif check == "joint_speed":
            text = f"joint {j + 1} speed {deg(v):.2f} deg/s exceeds {deg(lim):.1f}"
        elif check == "joint_acceleration":
            text = f"joint {j + 1} acceleration {deg(v):.1f} deg/s^2 exceeds {deg(lim):.1f}"
        else:
            text = f"joint {j + 1} torque {v:.4g} N m exceeds {lim:.4g}"
        return Infeasibility(check, s, j, v, lim, f"{text} at s = {s:.4f} m (between the nodes)")


class _Failures:
    """Collects failing (candidate, s, joint, value, limit) entries of one check."""

    def __init__(self, npop: int):
        self.npop = npop
        self.out = SplineFailure(
            np.zeros(npop, dtype=int), np.full(npop, np.nan), np.full(npop, -1),
            np.full(npop, np.nan), np.full(npop, np.nan),
        )  # fmt: skip

    def open(self) -> np.ndarray:
        return self.out.code == 0

    def add(self, code: int, c, s, value, limit, shown=None, bound=None) -> None:
        """Entries (E, n) of candidates c (E,) at s (E, n): |value| above ``limit`` (n,)
        fails; per candidate still open, the one at the smallest s (then the lowest joint)
        is kept, reported as ``shown`` and ``bound`` (E, n) when given (else |value|, limit).
        """
        value = np.abs(value)
        limit = np.broadcast_to(limit, value.shape)
        bad = (value > limit) & np.isfinite(value) & self.open()[c][:, None]
        rows, joints = np.nonzero(bad)
        if not len(rows):
            return
        cc, ss = c[rows], s[rows, joints]
        order = np.lexsort((joints, ss, cc))
        cc, first = np.unique(cc[order], return_index=True)
        r, j = rows[order[first]], joints[order[first]]
        shown = value if shown is None else shown
        bound = limit if bound is None else bound
        o = self.out
        o.code[cc], o.s[cc], o.joint[cc] = code, s[r, j], j
        o.value[cc], o.limit[cc] = shown[r, j], bound[r, j]


def _pieces(sp: Splines, law: SpeedLaw, length: float):
    """Each segment cut at the speed law's breakpoints: piece bounds x0, x1 (S, K) [m] in
    the segment's local x, and s_dot^2 = alpha + beta x on each (S, K)."""
    h = sp.sb - sp.sa
    bps = np.asarray(law.breakpoints(length), dtype=float)
    cuts = np.clip(bps[None, :] - sp.sa[:, None], 0.0, h[:, None])
    bounds = np.sort(np.concatenate([np.zeros((len(h), 1)), cuts, h[:, None]], axis=1), axis=1)
    x0, x1 = bounds[:, :-1], bounds[:, 1:]
    mid = sp.sa[:, None] + 0.5 * (x0 + x1)
    beta = 2.0 * np.asarray(law.acceleration(mid, length), dtype=float)
    sdot0 = np.asarray(law.speed(sp.sa[:, None] + x0, length), dtype=float)
    alpha = sdot0**2 - beta * x0
    return x0, x1, alpha, beta


def _inside(x: np.ndarray, x0: np.ndarray, x1: np.ndarray) -> np.ndarray:
    """x where strictly inside (x0, x1), else nan."""
    return np.where((x > x0) & (x < x1), x, np.nan)


def check_splines(
    sp: Splines,
    npop: int,
    law: SpeedLaw,
    length: float,
    limits: SplineLimits,
    compiled: bool | None = None,
) -> tuple[SplineFailure, TorquePoints]:
    """The first kinematic limit each candidate's spline breaks between (and at) its nodes.

    In this order, each at the smallest s: the joint ranges, speeds and accelerations,
    exactly (module docstring). The torques are :func:`check_torques`' (run them on the
    candidates that pass every cheaper check).

    Args:
        sp: The candidates' final segments.
        npop: Candidates (P,); those with no segment pass.
        law: The speed law (s_ddot constant between its breakpoints).
        length: Path length L [m].
        limits: The limits.
        compiled: The whole check by the compiled kernel
            (:func:`placement.fitness.limit_kernels.spline_limits`) or numpy (the
            reference); None: :func:`placement.robot.jit.use_compiled`.

    Returns:
        The failures per candidate, and the points where the torques are to be evaluated.
    """
    fails = _Failures(npop)
    if not len(sp.c):
        return fails.out, TorquePoints(sp, None, None)
    h = sp.sb - sp.sa
    _, b, c, d = hermite_coefficients(h, sp.qa, sp.qb, sp.da, sp.db)
    x0, x1, alpha, beta = _pieces(sp, law, length)
    nseg, n = b.shape
    terms = (h, b, c, d, x0, alpha, beta, x1)

    fast = use_compiled(compiled)
    if fast:  # the whole check in one kernel (limit_kernels.spline_limits)
        terms = tuple(np.ascontiguousarray(a, dtype=float) for a in terms)
        o = fails.out
        vert = limit_kernels.spline_limits(
            np.ascontiguousarray(sp.c), np.ascontiguousarray(sp.sa, dtype=float),
            terms[0], np.ascontiguousarray(sp.qa, dtype=float), *terms[1:4],
            terms[4], terms[7], terms[5], terms[6],
            *(np.ascontiguousarray(a, dtype=float) for a in (limits.lower, limits.upper,
                                                              limits.speed)),
            np.empty(0) if limits.accel is None else np.ascontiguousarray(limits.accel, float),
            _KINEMATIC, o.code, o.s, o.joint, o.value, o.limit,
        )  # fmt: skip
        return o, TorquePoints(sp, terms, vert)

    def poly(x, k):  # q, q', and the piece's q_ddot at x (S, ..., n)
        bb, cc, dd = b[:, None], c[:, None], d[:, None]
        q = sp.qa[:, None] + bb * x + cc * x**2 + dd * x**3
        d1 = bb + 2.0 * cc * x + 3.0 * dd * x**2
        al, be = alpha[:, k, None, None], beta[:, k, None, None]
        acc = (2.0 * cc + 6.0 * dd * x) * (al + be * x) + d1 * be / 2.0
        return q, d1, acc, np.sqrt(np.maximum(al + be * x, 0.0))

    # Joint ranges: the roots of q' inside each segment (the ends are nodes, checked).
    roots = quadratic_roots(3.0 * d, 2.0 * c, b)[:2]
    zero, hh = np.zeros((nseg, 1)), h[:, None]
    xr = np.stack([_inside(r, zero, hh) for r in roots], axis=1)  # (S, 2, n)
    q = sp.qa[:, None] + b[:, None] * xr + c[:, None] * xr**2 + d[:, None] * xr**3
    s_r = (sp.sa[:, None, None] + xr).reshape(-1, n)
    cr = np.repeat(sp.c, 2)
    mid = 0.5 * (limits.lower + limits.upper)
    q = q.reshape(-1, n)
    side = np.where(q > mid, limits.upper, limits.lower)
    fails.add(_CODE["joint_limit"], cr, s_r, q - mid, 0.5 * (limits.upper - limits.lower), q, side)

    # Speeds and accelerations, piece by piece: ends, q_ddot's vertex and roots.
    npc = x0.shape[1]
    speed_pts, acc_pts, tau_pts = [], [], []
    for k in range(npc):
        lo, hi = x0[:, k, None], x1[:, k, None]
        al, be = alpha[:, k, None], beta[:, k, None]
        k0 = 2.0 * c * al + b * be / 2.0
        k1 = 6.0 * d * al + 3.0 * c * be
        k2 = 7.5 * d * be
        r1, r2, vx = quadratic_roots(np.broadcast_to(k2, b.shape), k1, k0)
        ends = np.stack([np.broadcast_to(lo, b.shape), np.broadcast_to(hi, b.shape)], axis=1)
        sroots = np.stack([_inside(r1, lo, hi), _inside(r2, lo, hi)], axis=1)
        vert = _inside(vx, lo, hi)[:, None]
        pts = np.concatenate([ends, vert], axis=1)
        _, _, acc, _ = poly(pts, k)
        speed_pts.append((k, np.concatenate([ends, sroots], axis=1)))
        acc_pts.append((k, pts, acc))
        # A vertex where |q_ddot| peaks inside the piece is a torque point too.
        peak = np.abs(acc[:, 2]) > np.maximum(np.abs(acc[:, 0]), np.abs(acc[:, 1]))
        tau_pts.append(np.where(peak, vert[:, 0], np.nan))
    for k, x in speed_pts:
        _, d1, _, sd = poly(x, k)
        m = x.shape[1]
        fails.add(_CODE["joint_speed"], np.repeat(sp.c, m),
                  (sp.sa[:, None, None] + x).reshape(-1, n), (d1 * sd).reshape(-1, n),
                  limits.speed)  # fmt: skip
    if limits.accel is not None:
        for _, x, acc in acc_pts:
            m = x.shape[1]
            fails.add(_CODE["joint_acceleration"], np.repeat(sp.c, m),
                      (sp.sa[:, None, None] + x).reshape(-1, n), acc.reshape(-1, n),
                      limits.accel)  # fmt: skip
    return fails.out, TorquePoints(sp, terms, np.stack(tau_pts, axis=1))


class TorquePoints:
    """Where :func:`check_torques` evaluates a spline's torques: both one-sided ends of
    every piece, the vertices where a joint's |q_ddot| peaks inside one (from
    :func:`check_splines`), and the check points.

    Attributes:
        sp: The segments.
        terms: (h, b, c, d, x0, alpha, beta, x1): the segments' lengths (S,) [m], Hermite
            coefficients (S, n) and pieces (S, K) (None where there is no segment).
        vert: The peak vertices (S, K, n) [m] (NaN where a joint's |q_ddot| does not peak
            inside the piece).
    """

    def __init__(self, sp: Splines, terms, vert):
        self.sp, self.terms, self.vert = sp, terms, vert


def check_torques(
    points: TorquePoints,
    failure: SplineFailure,
    alive: np.ndarray,
    limits: SplineLimits,
    torques,
    t_check: np.ndarray,
    compiled: bool | None = None,
) -> None:
    """Adds to ``failure`` the first torque limit each candidate alive breaks (at the
    smallest s, held to ``limits.torque_margin`` of the limit).

    Args:
        points: From :func:`check_splines`.
        failure: Its failures, updated in place for the candidates alive it holds none for.
        alive: The candidates to check (P,) bool.
        limits: The limits (``torque`` None: nothing to check).
        torques: Callable (c (M,), q, q_dot, q_ddot (M, n)) -> tau (M, n) [N m] of
            candidates c (their base frames' gravity).
        t_check: Interior fractions of each segment where torques are evaluated too.
        compiled: The points, the spline's states there and the bookkeeping by the
            compiled kernels (:func:`placement.fitness.limit_kernels.torque_points`,
            :func:`~placement.fitness.limit_kernels.add_failures`,
            :func:`~placement.fitness.limit_kernels.torque_peaks`) or numpy (the
            reference); None: :func:`placement.robot.jit.use_compiled`.
    """
    sp = points.sp
    if limits.torque is None or points.terms is None:
        return
    fails = _Failures(len(alive))
    fails.out = failure
    keep = fails.open()[sp.c] & alive[sp.c]
    if not np.any(keep):
        return
    h, b, c, d, x0, alpha, beta, x1 = points.terms
    fast = use_compiled(compiled)
    o = failure
    if fast:  # the points and the bookkeeping compiled (limit_kernels)
        h, b, c, d, x0, alpha, beta, x1 = (np.ascontiguousarray(a, dtype=float)
                                           for a in points.terms)  # fmt: skip
        qa, vert = np.ascontiguousarray(sp.qa, dtype=float), np.ascontiguousarray(points.vert)
        cs, sa = np.ascontiguousarray(sp.c), np.ascontiguousarray(sp.sa, dtype=float)

    def evaluate(seg: np.ndarray, fractions: np.ndarray, ends: bool) -> tuple:
        """tau at the piece ends (and peak vertices) when ``ends``, and at the fractions of
        segments seg: (candidate (M,), s (M,), tau (M, n))."""
        if fast:
            cand, s, qv, qd, qdd = limit_kernels.torque_points(
                seg, np.ascontiguousarray(fractions, dtype=float), ends,
                cs, sa, h, qa, b, c, d, x0, x1, alpha, beta, vert,
            )  # fmt: skip
            return cand, s, torques(cand, qv, qd, qdd)
        rows_k, rows_x = [], []
        for k in range(x0.shape[1]):
            lo, hi, vx = x0[:, k], x1[:, k], points.vert[:, k]
            parts = [lo[seg, None], hi[seg, None], vx[seg]] if ends else []
            xs = np.concatenate([*parts, fractions[None, :] * h[seg, None]], axis=1)
            inpiece = (xs >= x0[seg, k, None]) & (xs <= x1[seg, k, None])
            if ends:
                inpiece[:, :2] = True  # each piece's own one-sided ends
            rows_k.append(np.full(xs.shape, k))
            rows_x.append(np.where(inpiece, xs, np.nan))  # a point belongs to its piece
        xs, ks = np.concatenate(rows_x, axis=1), np.concatenate(rows_k, axis=1)
        si, pj = np.nonzero(np.isfinite(xs))
        segi, x, k = seg[si], xs[si, pj], ks[si, pj]
        xx = x[:, None]
        bb, cc, dd = b[segi], c[segi], d[segi]
        qv = sp.qa[segi] + bb * xx + cc * xx**2 + dd * xx**3
        d1 = bb + 2.0 * cc * xx + 3.0 * dd * xx**2
        al, be = alpha[segi, k][:, None], beta[segi, k][:, None]
        sd2 = np.maximum(al + be * xx, 0.0)
        qdd = (2.0 * cc + 6.0 * dd * xx) * sd2 + d1 * be / 2.0
        return sp.c[segi], sp.sa[segi] + x, torques(sp.c[segi], qv, d1 * np.sqrt(sd2), qdd)

    bound = limits.torque * limits.torque_margin
    if fast:
        bound = np.ascontiguousarray(bound, dtype=float)

    def add(cand, s, tau):
        if fast:
            limit_kernels.add_failures(
                _CODE["joint_torque"], cand, s, np.ascontiguousarray(tau, dtype=float), bound,
                o.code, o.s, o.joint, o.value, o.limit,
            )  # fmt: skip
        else:
            fails.add(_CODE["joint_torque"], cand, np.broadcast_to(s[:, None], tau.shape),
                      tau, bound)  # fmt: skip

    # Stage 1, every candidate: the ends, the peak vertices and the middle check point.
    mid = np.array([t_check[np.argmin(np.abs(t_check - 0.5))]]) if len(t_check) else t_check
    seg = np.nonzero(keep)[0]
    cand, s, tau = evaluate(seg, mid, True)
    add(cand, s, tau)
    # Stage 2, the other check points, only where stage 1 comes near the limit: between
    # those points the torque exceeded their maximum by at most 1.2 % (measured), far less
    # than the TORQUE_SCREEN gap.
    rest = np.setdiff1d(t_check, mid)
    if not len(rest):
        return
    if fast:
        peak = limit_kernels.torque_peaks(
            cand, np.ascontiguousarray(tau, dtype=float),
            np.ascontiguousarray(limits.torque, dtype=float), len(alive),
        )  # fmt: skip
    else:
        with np.errstate(invalid="ignore", divide="ignore"):
            frac = np.nanmax(
                np.where(np.isfinite(limits.torque), np.abs(tau) / limits.torque, 0.0), axis=1
            )
        peak = np.zeros(len(alive))
        np.maximum.at(peak, cand, frac)
    near = (peak >= TORQUE_SCREEN * limits.torque_margin) & fails.open()
    seg = np.nonzero(keep & near[sp.c])[0]
    if len(seg):
        add(*evaluate(seg, rest, False))


# --- inverse dynamics ----------------------------------------------------------------------


def base_gravity(robot: Robot, base_rot: np.ndarray) -> np.ndarray:
    """The model's gravity in each base frame, base.rot^T g (..., 3) [m/s^2]."""
    g = np.asarray(robot.model.opt.gravity, dtype=float)
    return np.einsum("...ji,j->...i", np.asarray(base_rot), g)


def mj_inverse_torques(
    robot: Robot, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, gravity: np.ndarray
) -> np.ndarray:
    """Joint torques (M, n) [N m] by ``mj_inverse`` row by row: the robot's own model, base
    at the identity, gravity (M, 3) per row, constraints off (as ``placement validate``)."""
    model = copy.copy(robot.model)
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    data = mujoco.MjData(model)
    tau = np.empty_like(q)
    for k in range(len(q)):
        model.opt.gravity[:] = gravity[k]
        data.qpos[robot.qpos_adr] = q[k]
        data.qvel[robot.dof_adr] = qd[k]
        data.qacc[robot.dof_adr] = qdd[k]
        mujoco.mj_inverse(model, data)
        tau[k] = data.qfrc_inverse[robot.dof_adr]
    return tau


# Vectors are (3, M) and rotations (3, 3, M), rows last: every operation below runs on
# contiguous (M,) arrays, several times faster than on (M, 3) rows (or small GEMMs).


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b (3, M)."""
    return np.stack(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def _fixed(rot: np.ndarray, x: np.ndarray) -> np.ndarray:
    """rot (3, 3, M) times a fixed vector (3,) -> (3, M) or matrix (3, 3) -> (3, 3, M)."""
    if x.ndim == 1:
        return rot[:, 0] * x[0] + rot[:, 1] * x[1] + rot[:, 2] * x[2]
    return np.stack([rot[:, 0] * x[0, j] + rot[:, 1] * x[1, j] + rot[:, 2] * x[2, j]
                     for j in range(3)], axis=1)  # fmt: skip


def _apply(rot: np.ndarray, v: np.ndarray) -> np.ndarray:
    """rot v (3, M)."""
    return rot[:, 0] * v[0] + rot[:, 1] * v[1] + rot[:, 2] * v[2]


def _apply_t(rot: np.ndarray, v: np.ndarray) -> np.ndarray:
    """rot^T v (3, M)."""
    return rot[0] * v[0] + rot[1] * v[1] + rot[2] * v[2]


def _rigid(acc: np.ndarray, dw: np.ndarray, w: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Acceleration of a point d further on a rigid body: a + dw x d + w x (w x d)."""
    return acc + _cross(dw, d) + _cross(w, _cross(w, d))


class InverseDynamics:
    """Joint torques of many configurations at once: recursive Newton-Euler, vectorized.

    Reproduces ``mj_inverse`` of the robot's own model with constraints off: body masses and
    inertias, joint armature, damping and stiffness, gravity given per row. Supports models
    whose bodies hold at most one joint, a hinge of the arm (every shipped arm); for any
    other :attr:`supported` is False and :meth:`torques` falls back to ``mj_inverse``.
    Compiled (:func:`placement.fitness.kernels.rne_rows`, the same pass row by row) where
    :func:`placement.robot.jit.use_compiled` says so.

    Args:
        robot: The arm.
        compiled: True/False to choose the compiled kernel or the numpy pass; None:
            :func:`placement.robot.jit.use_compiled`.
    """

    def __init__(self, robot: Robot, compiled: bool | None = None):
        self.robot = robot
        self.compiled = use_compiled(compiled)
        m = robot.model
        jindex = {int(j): i for i, j in enumerate(robot.joint_ids)}
        self.supported = bool(not np.any(m.body_gravcomp)) and m.nv == robot.n
        self._bodies = []
        for b in range(1, m.nbody):
            nj = int(m.body_jntnum[b])
            j = int(m.body_jntadr[b]) if nj else -1
            if nj > 1 or (nj and (m.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE or j not in jindex)):
                self.supported = False
            self._bodies.append(
                (
                    b,
                    int(m.body_parentid[b]),
                    m.body_pos[b].copy(),
                    quat_to_mat(m.body_quat[b].copy()),
                    jindex.get(j, -1),
                    m.jnt_pos[j].copy() if nj else None,
                    m.jnt_axis[j].copy() if nj else None,
                    float(m.qpos0[m.jnt_qposadr[j]]) if nj else 0.0,
                    float(m.body_mass[b]),
                    m.body_ipos[b].copy(),
                    quat_to_mat(m.body_iquat[b].copy()),
                    m.body_inertia[b].copy(),
                )
            )
        dof = robot.dof_adr
        self._armature = m.dof_armature[dof].copy()
        self._damping = m.dof_damping[dof].copy()
        self._stiffness = m.jnt_stiffness[robot.joint_ids].copy()
        self._springref = m.qpos_spring[robot.qpos_adr].copy()
        self._arrays = self._kernel_arrays() if self.supported else None

    def _kernel_arrays(self) -> tuple[np.ndarray, ...]:
        """The bodies as :func:`placement.fitness.kernels.rne_rows` takes them."""
        rows, vecs, mats, scal = [], [], [], []
        zero = np.zeros(3)
        for b, p, off, roff, i, jpos, jaxis, q0, mass, ipos, irot, inertia in self._bodies:
            jpos = zero if jpos is None else jpos
            jaxis = zero if jaxis is None else jaxis
            k = np.array([[0, -jaxis[2], jaxis[1]], [jaxis[2], 0, -jaxis[0]],
                          [-jaxis[1], jaxis[0], 0]], dtype=float)  # fmt: skip
            rows.append((b, p, i))
            vecs.append((off, roff @ jpos, roff @ jaxis, ipos, jpos))
            mats.append((roff, roff @ k, roff @ k @ k, irot @ np.diag(inertia) @ irot.T))
            scal.append((q0, mass))
        terms = np.stack([self._armature, self._damping, self._stiffness, self._springref])
        return (
            np.array(rows, dtype=np.int64).reshape(-1, 3),
            np.array(vecs, dtype=float).reshape(-1, 5, 3),
            np.array(mats, dtype=float).reshape(-1, 4, 3, 3),
            np.array(scal, dtype=float).reshape(-1, 2),
            np.ascontiguousarray(terms, dtype=float),
        )

    def torques(
        self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray, gravity: np.ndarray
    ) -> np.ndarray:
        """tau (M, n) [N m] of configurations q, speeds qd, accelerations qdd (M, n) under
        gravity (M, 3) [m/s^2] in the base frame."""
        if not self.supported:
            return mj_inverse_torques(self.robot, q, qd, qdd, gravity)
        if self.compiled:
            rows = len(q)
            return kernels.rne_rows(
                *(np.ascontiguousarray(x, dtype=float) for x in (q, qd, qdd)),
                np.ascontiguousarray(np.broadcast_to(gravity, (rows, 3)), dtype=float),
                *self._arrays,
            )
        nrow = len(q)
        q, qd, qdd = q.T, qd.T, qdd.T  # (n, M): a joint's values contiguous
        zero = np.zeros((3, nrow))
        pos = {0: zero}
        rot = {0: np.broadcast_to(np.eye(3)[:, :, None], (3, 3, nrow))}
        w, dw = {0: zero}, {0: zero}
        acc = {
            0: -np.broadcast_to(np.asarray(gravity).T, (3, nrow))
        }  # gravity as a base acceleration
        force, moment, joint_of = {}, {}, []
        for b, p, off, roff, i, jpos, jaxis, q0, mass, ipos, irot, inertia in self._bodies:
            d = _fixed(rot[p], off)
            r, rr = pos[p] + d, _fixed(rot[p], roff)
            wb, dwb = w[p], dw[p]
            ab = _rigid(acc[p], dw[p], w[p], d)
            if i >= 0:
                d = _fixed(rr, jpos)
                anchor, axis = r + d, _fixed(rr, jaxis)
                a_anchor = _rigid(ab, dwb, wb, d)
                # rr Rot(axis, angle) by Rodrigues: rr (I + sin K + (1 - cos) K^2).
                k = np.array([[0, -jaxis[2], jaxis[1]], [jaxis[2], 0, -jaxis[0]],
                              [-jaxis[1], jaxis[0], 0]])  # fmt: skip
                angle = q[i] - q0
                rr = rr + np.sin(angle) * _fixed(rr, k) + (1.0 - np.cos(angle)) * _fixed(rr, k @ k)
                d = -_fixed(rr, jpos)
                r = anchor + d
                spin = axis * qd[i]
                dwb = dwb + axis * qdd[i] + _cross(wb, spin)
                wb = wb + spin
                ab = _rigid(a_anchor, dwb, wb, d)
                joint_of.append((b, i, anchor, axis))
            pos[b], rot[b], w[b], dw[b], acc[b] = r, rr, wb, dwb, ab
            d = _fixed(rr, ipos)
            com = r + d
            f = mass * _rigid(ab, dwb, wb, d)
            ri = _fixed(rr, irot)  # principal axes of inertia
            force[b] = f
            moment[b] = (
                _apply(ri, inertia[:, None] * _apply_t(ri, dwb))
                + _cross(wb, _apply(ri, inertia[:, None] * _apply_t(ri, wb)))
                + _cross(com, f)
            )  # about the base origin
        for b, p, *_ in reversed(self._bodies):
            if p > 0:
                force[p] = force[p] + force[b]
                moment[p] = moment[p] + moment[b]
        tau = np.zeros((nrow, len(q)))
        for b, i, anchor, axis in joint_of:
            tau[:, i] = np.sum(axis * (moment[b] - _cross(anchor, force[b])), axis=0)
        q, qd, qdd = q.T, qd.T, qdd.T
        return (
            tau
            + self._armature * qdd
            + self._damping * qd
            + self._stiffness * (q - self._springref)
        )
