"""Compiled row kernels of the batched evaluator (numba; the numpy code is the reference).

Each kernel does, one row at a time and without temporaries, what a piece of
:class:`placement.fitness.batched.BatchedEvaluator` does in numpy over the whole batch:

- :func:`node_rows`: the node checks of Step 2 (Eq. 14-16) and the node MVR (Eq. 22):
  joint ranges, the singularity bound by |J^-1|_F (an SVD left to the caller where the
  bound cannot decide), joint speeds, dq/ds = J^-1 dX_d/ds;
- :func:`within_mvr_segments`: forward kinematics and the deviation test (Eq. 20-21) at
  the check points of whole segments against their already formed target poses, staged
  (the middle point first, stopping at the first failure) and, where a point passes, the
  MVR (Eq. 6, 22) there from the same kinematics (the check points of the segments the
  test accepts are where the check-point AMMVR and the ``mvr_tolerance`` split look);
- :func:`relative_rows`, :func:`relative_grid`: pose products (targets in base frames);
- :func:`min_at`: ``np.minimum.at`` (a per-candidate minimum);
- :func:`rne_rows`: the recursive Newton-Euler torques of
  :class:`placement.fitness.dynamics.InverseDynamics`.

They run where :func:`placement.robot.jit.use_compiled` says so; tests/test_compiled.py holds
them to the numpy path at 1e-9.
"""

from __future__ import annotations

import numpy as np

from placement.robot.chain_kernels import fk_row, scratch
from placement.robot.jit import njit

CHAIN_REVISION = 2
"""Bump with every change of :func:`placement.robot.chain_kernels.fk_row`: numba's disk
cache keys these kernels on this file's text only, and they inline fk_row, so without an
edit here they would load builds of the old fk_row."""


@njit(inline="always")
def _pivot(m, col, width):
    """Partial pivoting: swaps into row ``col`` the row at or below it with the largest
    |m[r, col]| (over the first ``width`` columns); False where that pivot is 0 or not
    finite."""
    piv, best = col, abs(m[col, col])
    for r in range(col + 1, m.shape[0]):
        v = abs(m[r, col])
        if v > best:
            piv, best = r, v
    if best == 0.0 or not np.isfinite(best):
        return False
    if piv != col:
        for j in range(width):
            m[col, j], m[piv, j] = m[piv, j], m[col, j]
    return True


@njit(inline="always")
def _inverse(a, out, work):
    """out = a^-1 (n x n) by Gauss-Jordan with partial pivoting; NaN where a pivot is 0
    (numpy's inv raises there, and the evaluator's fallback writes NaN)."""
    n = a.shape[0]
    m = work
    for i in range(n):
        for j in range(n):
            m[i, j] = a[i, j]
            m[i, n + j] = 1.0 if i == j else 0.0
    for col in range(n):
        if not _pivot(m, col, 2 * n):
            for i in range(n):
                for j in range(n):
                    out[i, j] = np.nan
            return False
        inv_p = 1.0 / m[col, col]
        for j in range(2 * n):
            m[col, j] *= inv_p
        for r in range(n):
            if r != col:
                f = m[r, col]
                if f != 0.0:
                    for j in range(2 * n):
                        m[r, j] -= f * m[col, j]
    for i in range(n):
        for j in range(n):
            out[i, j] = m[i, n + j]
    return True


@njit(inline="always")
def _solve(a, b, out, work):
    """out = a^-1 b (n x n, n) by Gaussian elimination with partial pivoting; False where a
    pivot is 0."""
    n = a.shape[0]
    m = work
    for i in range(n):
        for j in range(n):
            m[i, j] = a[i, j]
        m[i, n] = b[i]
    for col in range(n):
        if not _pivot(m, col, n + 1):
            return False
        for r in range(col + 1, n):
            f = m[r, col] / m[col, col]
            if f != 0.0:
                for j in range(col, n + 1):
                    m[r, j] -= f * m[col, j]
    for i in range(n - 1, -1, -1):
        acc = m[i, n]
        for j in range(i + 1, n):
            acc -= m[i, j] * out[j]
        out[i] = acc / m[i, i]
    return True


@njit()
def node_rows(q, bidx, bpos, brot, dx, speed, lower, upper, vmax, sigma, sx, sq, force, ops):
    """The node checks of Step 2 (Eq. 14-16) and the node MVR (Eq. 22) per row.

    Args:
        q: Node configurations (M, n) [rad].
        bidx: Row of each configuration's base pose in bpos, brot (M,).
        bpos, brot: Base poses (B, 3), (B, 3, 3).
        dx: dX_d/ds of the path at each node (M, 6), world frame.
        speed: s_dot at each node (M,) [m/s].
        lower, upper, vmax: Joint ranges [rad] and speed limits [rad/s] (n,).
        sigma: The singularity threshold on sigma_min(J) (Eq. 14).
        sx, sq: sqrt of the MVR weights W_x (6,) and W_q (n,).
        force: Per row: 0 decide the singularity by the bounds, 1 not singular, 2 singular
            (the caller's SVD for rows returned unsure).

    Returns:
        code (M,): 0 ok, 1 joint range, 2 singular, 3 joint speed, -1 unsure (the bounds
        1/|J^-1|_F <= sigma_min <= sqrt(n)/|J^-1|_F do not decide: the caller runs the SVD
        and calls again with ``force``); MVR (M,) (0 where not ok); dq/ds (M, n) (0 where
        not ok).
    """
    nrow, n = q.shape
    code = np.zeros(nrow, dtype=np.int64)
    rv = np.zeros(nrow)
    dq = np.zeros((nrow, n))
    pos, rot, jac, work = np.empty(3), np.empty((3, 3)), np.zeros((6, n)), scratch(n)
    jinv, gj = np.empty((n, 6)), np.empty((6, 12))
    y = np.empty(n)
    root_n = np.sqrt(float(n))
    for i in range(nrow):
        inside = True
        for j in range(n):
            if not (q[i, j] >= lower[j] and q[i, j] <= upper[j]):
                inside = False
        if not inside:
            code[i] = 1
            continue
        b = bidx[i]
        fk_row(q[i], bpos[b], brot[b], ops, pos, rot, jac, True, work)
        _inverse(jac, jinv, gj)
        frob = 0.0
        for a in range(n):
            for c in range(6):
                frob += jinv[a, c] * jinv[a, c]
        frob = np.sqrt(frob)
        f = force[i]
        if f == 0:
            if 1.0 / frob > sigma:
                f = 1
            elif root_n / frob <= sigma:
                f = 2
            else:
                code[i] = -1
                continue
        if f == 2:
            code[i] = 2
            continue
        fast = True
        for a in range(n):
            acc = 0.0
            for c in range(6):
                acc += jinv[a, c] * dx[i, c]
            y[a] = acc
            if not abs(acc * speed[i]) <= vmax[a]:
                fast = False
        if not fast:
            code[i] = 3
            continue
        for a in range(n):
            dq[i, a] = y[a]
        # r = 1 / |W_q^1/2 J^-1 W_x^-1/2 u|, u = unit(W_x^1/2 dX_d/ds).
        norm_u = 0.0
        for c in range(6):
            norm_u += (sx[c] * dx[i, c]) ** 2
        norm_u = np.sqrt(norm_u)
        ny = 0.0
        for a in range(n):
            acc = 0.0
            for c in range(6):
                acc += jinv[a, c] * ((sx[c] * dx[i, c] / norm_u) / sx[c])
            ny += (sq[a] * acc) ** 2
        rv[i] = 1.0 / np.sqrt(ny)
    return code, rv, dq


@njit(inline="always")
def _mvr_of(jac, dq, sx, sq, jv, u, y, gj):
    """MVR (Eq. 6, 22) at a configuration with Jacobian jac (6, n) moving as dq/ds (n,)
    (the twist J dq/ds): 1 / |J_v^-1 u| with J_v = W_x^1/2 J W_q^-1/2,
    u = unit(W_x^1/2 J dq/ds); 0 where J is singular (as :func:`placement.fitness.mvr.mvr`);
    jv, u, y, gj: work buffers."""
    n = jac.shape[1]
    nu = 0.0
    for a in range(6):
        acc = 0.0
        for c in range(n):
            acc += jac[a, c] * dq[c]
            jv[a, c] = sx[a] * jac[a, c] / sq[c]
        u[a] = sx[a] * acc
        nu += u[a] * u[a]
    nu = np.sqrt(nu)
    for a in range(6):
        u[a] /= nu
    if not _solve(jv, u, y, gj):
        return 0.0
    ny = 0.0
    for a in range(6):
        ny += y[a] * y[a]
    return 1.0 / np.sqrt(ny)


@njit()
def within_mvr_segments(q, dq, c, bpos, brot, tpos, trot, order, tol_pos, tol_rot, sx, sq, ops):
    """dP <= tol_pos and dO <= tol_rot (Eq. 20-21) at the check points of whole segments
    and, where a point passes, the MVR (:func:`_mvr_of`) there from the same forward
    kinematics. Staged: per segment the points in ``order`` (the middle one first),
    stopping at the first that fails (the segment is split whichever fails: the verdict
    of testing all of them).

    Args:
        q, dq: The Hermite at the check points (S, m, n) [rad], [rad/m].
        c: Candidate of each segment, its row in bpos, brot (S,).
        bpos, brot: Base poses (P, 3), (P, 3, 3).
        tpos, trot: Targets in the world at the check points (S, m, 3), (S, m, 3, 3).
        order: The order the m points are tested in (m,).
        tol_pos, tol_rot: The bounds [m], [rad] (tolerance times the margin).
        sx, sq: sqrt of the MVR weights W_x (6,) and W_q (n,).
        ops: The chain (:class:`placement.robot.chain_kernels.ChainOps`).

    Returns:
        ok (S,): every point within the tolerances; the MVR (S, m) at the points tested
        and passed (NaN elsewhere).
    """
    nseg, m, n = q.shape
    ok = np.ones(nseg, dtype=np.bool_)
    rv = np.full((nseg, m), np.nan)
    pos, rot, jac, work = np.empty(3), np.empty((3, 3)), np.zeros((6, n)), scratch(n)
    r = np.empty((3, 3))
    jv, gj = np.empty((6, n)), np.empty((6, 7))
    u, y = np.empty(6), np.empty(6)
    for i in range(nseg):
        b = c[i]
        for kk in range(m):
            k = order[kk]
            fk_row(q[i, k], bpos[b], brot[b], ops, pos, rot, jac, True, work)
            d0, d1, d2 = pos[0] - tpos[i, k, 0], pos[1] - tpos[i, k, 1], pos[2] - tpos[i, k, 2]
            if not np.sqrt(d0 * d0 + d1 * d1 + d2 * d2) <= tol_pos:
                ok[i] = False
                break
            # mat_angle(target, actual): R = target^T actual, atan2(|vee(R - R^T)|, tr R - 1).
            ta = trot[i, k]
            for a in range(3):
                for e in range(3):
                    r[a, e] = ta[0, a] * rot[0, e] + ta[1, a] * rot[1, e] + ta[2, a] * rot[2, e]
            v0, v1, v2 = r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]
            angle = np.arctan2(
                np.sqrt(v0 * v0 + v1 * v1 + v2 * v2), r[0, 0] + r[1, 1] + r[2, 2] - 1.0
            )
            if not angle <= tol_rot:
                ok[i] = False
                break
            rv[i, k] = _mvr_of(jac, dq[i, k], sx, sq, jv, u, y, gj)
    return ok, rv


@njit()
def relative_rows(bidx, bpos, brot, pos, rot):
    """Poses (pos (M, 3), rot (M, 3, 3)) in the world seen from the frames
    (bpos, brot)[bidx] (M,): the product ``Pose(bpos, brot)[bidx] @ Pose(pos, rot)``
    (:class:`placement.geometry.pose.Pose`), e.g. a path target in a candidate's base frame
    with (bpos, brot) the inverse base poses."""
    m = len(bidx)
    out_p = np.empty((m, 3))
    out_r = np.empty((m, 3, 3))
    for i in range(m):
        b = bidx[i]
        br = brot[b]
        for a in range(3):
            out_p[i, a] = (
                bpos[b, a] + br[a, 0] * pos[i, 0] + br[a, 1] * pos[i, 1] + br[a, 2] * pos[i, 2]
            )
            for c in range(3):
                out_r[i, a, c] = (
                    br[a, 0] * rot[i, 0, c] + br[a, 1] * rot[i, 1, c] + br[a, 2] * rot[i, 2, c]
                )
    return out_p, out_r


@njit()
def relative_grid(bpos, brot, pos, rot):
    """``Pose(bpos, brot)[:, None] @ Pose(pos, rot)[None]``: the K world poses (K, 3),
    (K, 3, 3) seen from each of P frames (P, 3), (P, 3, 3) -> pos (P, K, 3), rot
    (P, K, 3, 3) (the march targets of every candidate)."""
    p, k = bpos.shape[0], pos.shape[0]
    out_p = np.empty((p, k, 3))
    out_r = np.empty((p, k, 3, 3))
    for c in range(p):
        br = brot[c]
        for i in range(k):
            for a in range(3):
                out_p[c, i, a] = (
                    bpos[c, a] + br[a, 0] * pos[i, 0] + br[a, 1] * pos[i, 1] + br[a, 2] * pos[i, 2]
                )
                for e in range(3):
                    out_r[c, i, a, e] = (
                        br[a, 0] * rot[i, 0, e] + br[a, 1] * rot[i, 1, e] + br[a, 2] * rot[i, 2, e]
                    )
    return out_p, out_r


@njit()
def min_at(out, idx, values):
    """out[idx[i]] = min(out[idx[i]], values[i]) for every i (``np.minimum.at``; NaN
    values are skipped, as a NaN never lowers a minimum here)."""
    for i in range(len(idx)):
        v = values[i]
        if v < out[idx[i]]:
            out[idx[i]] = v


@njit(inline="always")
def _cross3(a, b, out):
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]


@njit(inline="always")
def _rigid3(acc, dw, w, d, out, t1, t2):
    """out = acc + dw x d + w x (w x d)."""
    _cross3(dw, d, t1)
    _cross3(w, d, t2)
    out[0], out[1], out[2] = acc[0] + t1[0], acc[1] + t1[1], acc[2] + t1[2]
    _cross3(w, t2, t1)
    out[0] += t1[0]
    out[1] += t1[1]
    out[2] += t1[2]


@njit(inline="always")
def _mv3(m, v, out):
    for i in range(3):
        out[i] = m[i, 0] * v[0] + m[i, 1] * v[1] + m[i, 2] * v[2]


@njit(inline="always")
def _mtv3(m, v, out):
    for i in range(3):
        out[i] = m[0, i] * v[0] + m[1, i] * v[1] + m[2, i] * v[2]


@njit(inline="always")
def _mm3(a, b, out):
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]


@njit()
def rne_rows(q, qd, qdd, gravity, bodies, vecs, mats, scal, joint_terms):
    """Joint torques (M, n) [N m] by recursive Newton-Euler, as the numpy
    :meth:`placement.fitness.dynamics.InverseDynamics.torques` (its docstring), with the
    bodies' constant products formed once (a joint's rotation R0 Rot(axis, angle) as
    R0 + sin R0 K + (1 - cos) R0 K^2, the inertia in the body frame).

    Args:
        q, qd, qdd: Configurations, speeds, accelerations (M, n).
        gravity: Gravity in each base frame (M, 3) [m/s^2].
        bodies: Per body 1..nbody-1: (body id, parent id, joint index or -1) (B, 3).
        vecs: Per body: offset, R0 joint anchor, R0 joint axis, CoM offset, joint anchor
            (B, 5, 3).
        mats: Per body: offset rotation R0, R0 K, R0 K^2 (K the joint axis' cross
            matrix), inertia about the CoM in the body frame (B, 4, 3, 3).
        scal: Per body: q0 (the joint's reference angle), mass (B, 2).
        joint_terms: armature, damping, stiffness, spring reference (4, n).
    """
    nrow, n = q.shape
    nb = bodies.shape[0]
    size = nb + 1
    tau = np.zeros((nrow, n))
    # Per body: position, rotation (row-major 9), angular velocity and acceleration, linear
    # acceleration, force, moment, joint anchor and axis; scalars within a body (no views).
    pos, rot = np.zeros((size, 3)), np.zeros((size, 9))
    w, dw, acc = np.zeros((size, 3)), np.zeros((size, 3)), np.zeros((size, 3))
    force, moment = np.zeros((size, 3)), np.zeros((size, 3))
    anchor, axis = np.zeros((size, 3)), np.zeros((size, 3))
    rot[0, 0] = rot[0, 4] = rot[0, 8] = 1.0
    t = np.empty(9)  # the body's rotation relative to its parent
    for row in range(nrow):
        acc[0, 0], acc[0, 1], acc[0, 2] = -gravity[row, 0], -gravity[row, 1], -gravity[row, 2]
        for e in range(nb):
            b, p, i = bodies[e, 0], bodies[e, 1], bodies[e, 2]
            p0, p1, p2, p3, p4, p5, p6, p7, p8 = (rot[p, 0], rot[p, 1], rot[p, 2], rot[p, 3],
                rot[p, 4], rot[p, 5], rot[p, 6], rot[p, 7], rot[p, 8])  # fmt: skip
            wx, wy, wz = w[p, 0], w[p, 1], w[p, 2]
            ax, ay, az = dw[p, 0], dw[p, 1], dw[p, 2]
            o = vecs[e, 0]
            dx = p0 * o[0] + p1 * o[1] + p2 * o[2]
            dy = p3 * o[0] + p4 * o[1] + p5 * o[2]
            dz = p6 * o[0] + p7 * o[1] + p8 * o[2]
            rx, ry, rz = pos[p, 0] + dx, pos[p, 1] + dy, pos[p, 2] + dz
            # a + dw x d + w x (w x d)
            cx, cy, cz = wy * dz - wz * dy, wz * dx - wx * dz, wx * dy - wy * dx
            lx = acc[p, 0] + (ay * dz - az * dy) + (wy * cz - wz * cy)
            ly = acc[p, 1] + (az * dx - ax * dz) + (wz * cx - wx * cz)
            lz = acc[p, 2] + (ax * dy - ay * dx) + (wx * cy - wy * cx)
            m0 = mats[e, 0]
            if i >= 0:
                o = vecs[e, 1]
                dx = p0 * o[0] + p1 * o[1] + p2 * o[2]
                dy = p3 * o[0] + p4 * o[1] + p5 * o[2]
                dz = p6 * o[0] + p7 * o[1] + p8 * o[2]
                nx, ny, nz = rx + dx, ry + dy, rz + dz
                o = vecs[e, 2]
                ux = p0 * o[0] + p1 * o[1] + p2 * o[2]
                uy = p3 * o[0] + p4 * o[1] + p5 * o[2]
                uz = p6 * o[0] + p7 * o[1] + p8 * o[2]
                anchor[b, 0], anchor[b, 1], anchor[b, 2] = nx, ny, nz
                axis[b, 0], axis[b, 1], axis[b, 2] = ux, uy, uz
                cx, cy, cz = wy * dz - wz * dy, wz * dx - wx * dz, wx * dy - wy * dx
                lx = lx + (ay * dz - az * dy) + (wy * cz - wz * cy)  # the anchor's
                ly = ly + (az * dx - ax * dz) + (wz * cx - wx * cz)
                lz = lz + (ax * dy - ay * dx) + (wx * cy - wy * cx)
                angle = q[row, i] - scal[e, 0]
                sn, cs = np.sin(angle), 1.0 - np.cos(angle)
                m1, m2 = mats[e, 1], mats[e, 2]
                # R0 + sin R0 K + (1 - cos) R0 K^2
                for a in range(3):
                    for c in range(3):
                        t[3 * a + c] = m0[a, c] + sn * m1[a, c] + cs * m2[a, c]
            else:
                for a in range(3):
                    for c in range(3):
                        t[3 * a + c] = m0[a, c]
            r0 = p0 * t[0] + p1 * t[3] + p2 * t[6]
            r1 = p0 * t[1] + p1 * t[4] + p2 * t[7]
            r2 = p0 * t[2] + p1 * t[5] + p2 * t[8]
            r3 = p3 * t[0] + p4 * t[3] + p5 * t[6]
            r4 = p3 * t[1] + p4 * t[4] + p5 * t[7]
            r5 = p3 * t[2] + p4 * t[5] + p5 * t[8]
            r6 = p6 * t[0] + p7 * t[3] + p8 * t[6]
            r7 = p6 * t[1] + p7 * t[4] + p8 * t[7]
            r8 = p6 * t[2] + p7 * t[5] + p8 * t[8]
            if i >= 0:
                o = vecs[e, 4]
                dx = -(r0 * o[0] + r1 * o[1] + r2 * o[2])
                dy = -(r3 * o[0] + r4 * o[1] + r5 * o[2])
                dz = -(r6 * o[0] + r7 * o[1] + r8 * o[2])
                rx, ry, rz = nx + dx, ny + dy, nz + dz
                sx, sy, sz = ux * qd[row, i], uy * qd[row, i], uz * qd[row, i]  # spin
                qa = qdd[row, i]
                ax = ax + ux * qa + (wy * sz - wz * sy)
                ay = ay + uy * qa + (wz * sx - wx * sz)
                az = az + uz * qa + (wx * sy - wy * sx)
                wx, wy, wz = wx + sx, wy + sy, wz + sz
                cx, cy, cz = wy * dz - wz * dy, wz * dx - wx * dz, wx * dy - wy * dx
                lx = lx + (ay * dz - az * dy) + (wy * cz - wz * cy)
                ly = ly + (az * dx - ax * dz) + (wz * cx - wx * cz)
                lz = lz + (ax * dy - ay * dx) + (wx * cy - wy * cx)
            pos[b, 0], pos[b, 1], pos[b, 2] = rx, ry, rz
            w[b, 0], w[b, 1], w[b, 2] = wx, wy, wz
            dw[b, 0], dw[b, 1], dw[b, 2] = ax, ay, az
            acc[b, 0], acc[b, 1], acc[b, 2] = lx, ly, lz
            rot[b, 0], rot[b, 1], rot[b, 2] = r0, r1, r2
            rot[b, 3], rot[b, 4], rot[b, 5] = r3, r4, r5
            rot[b, 6], rot[b, 7], rot[b, 8] = r6, r7, r8
            o = vecs[e, 3]
            dx = r0 * o[0] + r1 * o[1] + r2 * o[2]
            dy = r3 * o[0] + r4 * o[1] + r5 * o[2]
            dz = r6 * o[0] + r7 * o[1] + r8 * o[2]
            cx, cy, cz = wy * dz - wz * dy, wz * dx - wx * dz, wx * dy - wy * dx
            mass = scal[e, 1]
            fx = mass * (lx + (ay * dz - az * dy) + (wy * cz - wz * cy))
            fy = mass * (ly + (az * dx - ax * dz) + (wz * cx - wx * cz))
            fz = mass * (lz + (ax * dy - ay * dx) + (wx * cy - wy * cx))
            gx, gy, gz = rx + dx, ry + dy, rz + dz  # the CoM
            ib = mats[e, 3]
            # I dw and I w in the base frame: R ib R^T v.
            vx = r0 * ax + r3 * ay + r6 * az
            vy = r1 * ax + r4 * ay + r7 * az
            vz = r2 * ax + r5 * ay + r8 * az
            ex = ib[0, 0] * vx + ib[0, 1] * vy + ib[0, 2] * vz
            ey = ib[1, 0] * vx + ib[1, 1] * vy + ib[1, 2] * vz
            ez = ib[2, 0] * vx + ib[2, 1] * vy + ib[2, 2] * vz
            idx = r0 * ex + r1 * ey + r2 * ez
            idy = r3 * ex + r4 * ey + r5 * ez
            idz = r6 * ex + r7 * ey + r8 * ez
            vx = r0 * wx + r3 * wy + r6 * wz
            vy = r1 * wx + r4 * wy + r7 * wz
            vz = r2 * wx + r5 * wy + r8 * wz
            ex = ib[0, 0] * vx + ib[0, 1] * vy + ib[0, 2] * vz
            ey = ib[1, 0] * vx + ib[1, 1] * vy + ib[1, 2] * vz
            ez = ib[2, 0] * vx + ib[2, 1] * vy + ib[2, 2] * vz
            iwx = r0 * ex + r1 * ey + r2 * ez
            iwy = r3 * ex + r4 * ey + r5 * ez
            iwz = r6 * ex + r7 * ey + r8 * ez
            force[b, 0], force[b, 1], force[b, 2] = fx, fy, fz
            moment[b, 0] = idx + (wy * iwz - wz * iwy) + (gy * fz - gz * fy)
            moment[b, 1] = idy + (wz * iwx - wx * iwz) + (gz * fx - gx * fz)
            moment[b, 2] = idz + (wx * iwy - wy * iwx) + (gx * fy - gy * fx)
        for e in range(nb - 1, -1, -1):
            b, p = bodies[e, 0], bodies[e, 1]
            if p > 0:
                for k in range(3):
                    force[p, k] += force[b, k]
                    moment[p, k] += moment[b, k]
        for e in range(nb):
            b, i = bodies[e, 0], bodies[e, 2]
            if i < 0:
                continue
            nx, ny, nz = anchor[b, 0], anchor[b, 1], anchor[b, 2]
            fx, fy, fz = force[b, 0], force[b, 1], force[b, 2]
            tau[row, i] = (
                axis[b, 0] * (moment[b, 0] - (ny * fz - nz * fy))
                + axis[b, 1] * (moment[b, 1] - (nz * fx - nx * fz))
                + axis[b, 2] * (moment[b, 2] - (nx * fy - ny * fx))
            )
        for j in range(n):
            tau[row, j] = (
                tau[row, j]
                + joint_terms[0, j] * qdd[row, j]
                + joint_terms[1, j] * qd[row, j]
                + joint_terms[2, j] * (q[row, j] - joint_terms[3, j])
            )
    return tau


@njit()
def hermite_rows(h, q0, q1, d0, d1, t):
    """:func:`placement.fitness.approximation.hermite_segments` with t (S, m) per segment:
    q (S, m, n) [rad] and dq/ds (S, m, n) [rad/m] of the cubic Hermite of Eq. (8)-(9)."""
    nseg, n = q0.shape
    m = t.shape[1]
    q = np.empty((nseg, m, n))
    dq = np.empty((nseg, m, n))
    for i in range(nseg):
        hh = h[i]
        for j in range(n):
            dd = q1[i, j] - q0[i, j]
            qc = 3.0 * dd / hh**2 - (d1[i, j] + 2.0 * d0[i, j]) / hh
            qd = -2.0 * dd / hh**3 + (d1[i, j] + d0[i, j]) / hh**2
            for k in range(m):
                x = t[i, k] * hh
                q[i, k, j] = q0[i, j] + d0[i, j] * x + qc * x**2 + qd * x**3
                dq[i, k, j] = d0[i, j] + 2.0 * qc * x + 3.0 * qd * x**2
    return q, dq
