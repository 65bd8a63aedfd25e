"""Compiled forward kinematics and geometric Jacobians of a serial chain (numba).

The same chain, in the same order of operations, as the numpy
:meth:`placement.robot.kinematics.ChainKinematics._run` (the reference), one configuration
per loop iteration and no temporaries. The chain is a list of *ops* (:class:`ChainOps`):
a fixed body offset (a translation alone where its rotation is the identity), a joint
about a body axis through the body origin (the fast path), or
a joint about a general axis through an anchor. The row functions (``fk_row``) are called
by the fitness kernels (:mod:`placement.fitness.kernels`) too: numba's disk cache keys
those on their own module's text, so a change of ``fk_row`` must bump
``placement.fitness.kernels.CHAIN_REVISION``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from placement.robot.jit import njit

FIXED, FAST, GENERAL, TRANSLATE = 0, 1, 2, 3


class ChainOps(NamedTuple):
    """A serial chain as arrays (S ops).

    Attributes:
        kind: FIXED, FAST, GENERAL or TRANSLATE (a FIXED offset whose rotation is the
            identity: the rotation product is skipped, with the same result) (S,).
        vec: Offset position (FIXED, TRANSLATE) or joint anchor (GENERAL) (S, 3) [m].
        mat: Offset rotation (FIXED) or the axis's cross matrix K (GENERAL) (S, 3, 3).
        axis: Joint axis in the body frame (S, 3).
        joint: Index of the joint in q (-1 for FIXED) (S,).
        k: Body axis of a FAST joint (0 x, 1 y, 2 z) (S,).
        sign: Its sign (S,).
        site_pos: TCP site offset in the last body (3,) [m].
        site_rot: Its rotation (3, 3).
    """

    kind: np.ndarray
    vec: np.ndarray
    mat: np.ndarray
    axis: np.ndarray
    joint: np.ndarray
    k: np.ndarray
    sign: np.ndarray
    site_pos: np.ndarray
    site_rot: np.ndarray


@njit(inline="always")
def mat_vec3(m, v, out):  # out = m @ v (3 x 3, 3)
    for i in range(3):
        out[i] = m[i, 0] * v[0] + m[i, 1] * v[1] + m[i, 2] * v[2]


@njit(inline="always")
def mat_mat3(a, b, out):  # out = a @ b (3 x 3)
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]


@njit(inline="always")
def mat_mat3t(a, b, out):  # out = a @ b^T (3 x 3)
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[j, 0] + a[i, 1] * b[j, 1] + a[i, 2] * b[j, 2]


@njit(inline="always")
def _copy33(a, out):
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, j]


@njit()
def scratch(n):
    """The work buffer of :func:`fk_row` for n joints (allocate once per batch)."""
    return np.empty((11 + n, 3))


@njit(inline="always")
def fk_row(q, bpos, brot, ops, pos, rot, jac, with_jac, work):
    """TCP pose (pos (3,), rot (3, 3)) and Jacobian jac (6, n) of one configuration q (n,)
    in the frame of the base pose (bpos, brot), written into the outputs; work from
    :func:`scratch`."""
    kind, vec, mat, axis, joint, kk, sign, site_pos, site_rot = ops
    p, r, tmp, tr, rj, anchors = work[0], work[1:4], work[4], work[5:8], work[8:11], work[11:]
    for i in range(3):
        p[i] = bpos[i]
        for j in range(3):
            r[i, j] = brot[i, j]
    col = 0
    for s in range(len(kind)):
        if kind[s] == TRANSLATE:
            mat_vec3(r, vec[s], tmp)
            for i in range(3):
                p[i] += tmp[i]
            continue
        if kind[s] == FIXED:
            mat_vec3(r, vec[s], tmp)
            for i in range(3):
                p[i] += tmp[i]
            mat_mat3(r, mat[s], tr)
            _copy33(tr, r)
            continue
        i_q = joint[s]
        if kind[s] == FAST:
            k = kk[s]
            if with_jac:
                for i in range(3):
                    anchors[col, i] = p[i]
                    jac[3 + i, col] = r[i, k] * sign[s]
                col += 1
            angle = q[i_q] * sign[s]
            c, sn = np.cos(angle), np.sin(angle)
            a, b = (k + 1) % 3, (k + 2) % 3
            for i in range(3):
                ca, cb = r[i, a], r[i, b]
                r[i, a] = c * ca + sn * cb
                r[i, b] = c * cb - sn * ca
            continue
        # GENERAL: about the anchor, p' = a + R R_j (-a) with R_j by Rodrigues.
        mat_vec3(r, vec[s], tmp)
        aw0, aw1, aw2 = p[0] + tmp[0], p[1] + tmp[1], p[2] + tmp[2]
        if with_jac:
            anchors[col, 0], anchors[col, 1], anchors[col, 2] = aw0, aw1, aw2
            mat_vec3(r, axis[s], tmp)
            for i in range(3):
                jac[3 + i, col] = tmp[i]
            col += 1
        sn, c = np.sin(q[i_q]), np.cos(q[i_q])
        km = mat[s]
        for i in range(3):
            for j in range(3):
                k2 = km[i, 0] * km[0, j] + km[i, 1] * km[1, j] + km[i, 2] * km[2, j]
                rj[i, j] = (1.0 if i == j else 0.0) + sn * km[i, j] + (1.0 - c) * k2
        mat_mat3(r, rj, tr)
        _copy33(tr, r)
        for i in range(3):
            tmp[i] = -vec[s, i]
        p[0] = aw0 + tr[0, 0] * tmp[0] + tr[0, 1] * tmp[1] + tr[0, 2] * tmp[2]
        p[1] = aw1 + tr[1, 0] * tmp[0] + tr[1, 1] * tmp[1] + tr[1, 2] * tmp[2]
        p[2] = aw2 + tr[2, 0] * tmp[0] + tr[2, 1] * tmp[1] + tr[2, 2] * tmp[2]
    mat_vec3(r, site_pos, tmp)
    for i in range(3):
        pos[i] = p[i] + tmp[i]
    mat_mat3(r, site_rot, rot)
    if with_jac:
        for j in range(col):
            z0, z1, z2 = jac[3, j], jac[4, j], jac[5, j]
            d0, d1, d2 = pos[0] - anchors[j, 0], pos[1] - anchors[j, 1], pos[2] - anchors[j, 2]
            jac[0, j] = z1 * d2 - z2 * d1
            jac[1, j] = z2 * d0 - z0 * d2
            jac[2, j] = z0 * d1 - z1 * d0


@njit()
def fk_batch(q, bpos, brot, ops, with_jac):
    """:func:`fk_row` over rows: q (N, n), base poses (N, 3), (N, 3, 3) -> pos (N, 3),
    rot (N, 3, 3), jac (N, 6, n) (zeros unless with_jac)."""
    nrow, n = q.shape
    pos = np.empty((nrow, 3))
    rot = np.empty((nrow, 3, 3))
    jac = np.zeros((nrow, 6, n))
    work = scratch(n)
    for i in range(nrow):
        fk_row(q[i], bpos[i], brot[i], ops, pos[i], rot[i], jac[i], with_jac, work)
    return pos, rot, jac
