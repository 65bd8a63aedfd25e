"""Compiled closed-form IK of the PUMA 560, OPW and Universal Robots families, row by row
(numba).

The same formulas, in the same order, as the numpy ``solve_wrapped`` of
:class:`placement.robot.puma.Puma560IK`, :class:`placement.robot.opw.OpwIK` and
:class:`placement.robot.ur.UrIK` (the reference; tests/test_compiled.py holds them equal
to 1e-9), and the continuity wraps of :meth:`placement.robot.closed_form.ClosedFormIK.march`.
"""

from __future__ import annotations

import numpy as np

from placement.robot.chain_kernels import mat_mat3t
from placement.robot.jit import njit


@njit(inline="always")
def _wrap(a):
    return np.pi - np.mod(np.pi - a, 2.0 * np.pi)


@njit(inline="always")
def _zyz(r, s_wrist, a_ref, out, off):
    """:func:`placement.robot.closed_form.zyz_wrist` of one 3x3 r, into out[off:off + 3]."""
    sb = np.hypot(r[0, 2], r[1, 2])
    a = a_ref if sb < 1e-12 else np.arctan2(s_wrist * r[1, 2], s_wrist * r[0, 2])
    ca, sa = np.cos(a), np.sin(a)
    b = np.arctan2(ca * r[0, 2] + sa * r[1, 2], r[2, 2])
    if sb < 1e-12:
        b = s_wrist * abs(b)
    c = np.arctan2(ca * r[1, 0] - sa * r[0, 0], ca * r[1, 1] - sa * r[0, 1])
    out[off], out[off + 1], out[off + 2] = a, b, c


@njit()
def puma_rows(pos, rot, signs, q_ref4, tool, d1, a2, a3, d3, d4):
    """The PUMA 560 branch solution per row (``Puma560IK.solve_wrapped``).

    Args:
        pos, rot: TCP poses in the base frame (M, 3), (M, 3, 3).
        signs: (arm, elbow, wrist) signs per row (M, 3).
        q_ref4: Reference q4 per row for a degenerate wrist (M,) [rad].
        tool: The TCP offset in frame 6 (3,) [m]; d1 .. d4 the DH lengths [m].

    Returns:
        q (M, 6) wrapped to (-pi, pi] and ok (M,).
    """
    m = pos.shape[0]
    q = np.empty((m, 6))
    ok = np.empty(m, dtype=np.bool_)
    r36 = np.empty((3, 3))
    ang = np.empty(3)
    l3 = np.hypot(a3, d4)
    phi = np.arctan2(d4, a3)
    for i in range(m):
        s_arm, s_elbow, s_wrist = signs[i, 0], signs[i, 1], signs[i, 2]
        r = rot[i]
        wx = pos[i, 0] - (r[0, 0] * tool[0] + r[0, 1] * tool[1] + r[0, 2] * tool[2])
        wy = pos[i, 1] - (r[1, 0] * tool[0] + r[1, 1] * tool[1] + r[1, 2] * tool[2])
        wz = pos[i, 2] - (r[2, 0] * tool[0] + r[2, 1] * tool[1] + r[2, 2] * tool[2])
        px, py, pz = wx, wy, wz - d1
        r2 = px * px + py * py
        good = r2 >= d3 * d3
        xx = s_arm * np.sqrt(max(r2 - d3 * d3, 0.0))
        q1 = np.arctan2(py, px) - np.arctan2(-d3, xx)
        k = (xx * xx + pz * pz - a2 * a2 - l3 * l3) / (2.0 * a2 * l3)
        good = good and abs(k) <= 1.0
        q3 = -phi - s_elbow * s_arm * np.arccos(min(max(k, -1.0), 1.0))
        c3, s3 = np.cos(q3), np.sin(q3)
        big_a = a2 + a3 * c3 - d4 * s3
        big_b = a3 * s3 + d4 * c3
        q2 = np.arctan2(pz, xx) - np.arctan2(big_b, big_a)
        c1, s1 = np.cos(q1), np.sin(q1)
        c23, s23 = np.cos(q2 + q3), np.sin(q2 + q3)
        for j in range(3):
            m0 = c1 * r[0, j] + s1 * r[1, j]
            m1 = c1 * r[1, j] - s1 * r[0, j]
            m2 = r[2, j]
            r36[0, j] = c23 * m0 + s23 * m2
            r36[1, j] = m1
            r36[2, j] = c23 * m2 - s23 * m0
        _zyz(r36, -s_wrist, q_ref4[i], ang, 0)
        q[i, 0], q[i, 1], q[i, 2] = _wrap(q1), _wrap(q2), _wrap(q3)
        q[i, 3], q[i, 4], q[i, 5] = _wrap(ang[0]), _wrap(-ang[1]), _wrap(ang[2])
        ok[i] = good
    return q, ok


@njit()
def opw_rows(pos, rot, signs, q_ref4, tool_pos, tool_rot, lengths, offsets, jsigns):
    """The OPW branch solution per row (``OpwIK.solve_wrapped``).

    Args:
        pos, rot, signs, q_ref4: As :func:`puma_rows`.
        tool_pos, tool_rot: The TCP in frame 6 (3,), (3, 3).
        lengths: a1 a2 b c1 c2 c3 c4 (7,) [m].
        offsets, jsigns: Joint offsets [rad] and sign corrections (6,).

    Returns:
        q (M, 6) wrapped to (-pi, pi] and ok (M,).
    """
    a1, a2, bb, c1_, c2, c3, c4 = (lengths[0], lengths[1], lengths[2], lengths[3], lengths[4],
                                   lengths[5], lengths[6])  # fmt: skip
    m = pos.shape[0]
    q = np.empty((m, 6))
    ok = np.empty(m, dtype=np.bool_)
    r6 = np.empty((3, 3))
    rce = np.empty((3, 3))
    theta = np.empty(6)
    kappa2 = a2 * a2 + c3 * c3
    kappa = np.sqrt(kappa2)
    psi = np.arctan2(a2, c3)
    for i in range(m):
        s_arm, s_elbow, s_wrist = signs[i, 0], signs[i, 1], signs[i, 2]
        r = rot[i]
        mat_mat3t(r, tool_rot, r6)  # R6 = R Rt^T
        cx = pos[i, 0] - (r6[0, 0] * tool_pos[0] + r6[0, 1] * tool_pos[1] + r6[0, 2] * tool_pos[2])
        cy = pos[i, 1] - (r6[1, 0] * tool_pos[0] + r6[1, 1] * tool_pos[1] + r6[1, 2] * tool_pos[2])
        cz = pos[i, 2] - (r6[2, 0] * tool_pos[0] + r6[2, 1] * tool_pos[1] + r6[2, 2] * tool_pos[2])
        cx, cy, cz = cx - c4 * r6[0, 2], cy - c4 * r6[1, 2], cz - c4 * r6[2, 2]
        n2 = cx * cx + cy * cy - bb * bb
        good = n2 >= 0.0
        n = np.sqrt(max(n2, 0.0))
        t1 = np.arctan2(cy, cx) - np.arctan2(bb, s_arm * n)
        h = s_arm * n - a1
        v = cz - c1_
        cos_g = (h * h + v * v - c2 * c2 - kappa2) / (2.0 * c2 * kappa)
        good = good and abs(cos_g) <= 1.0
        cos_g = min(max(cos_g, -1.0), 1.0)
        sin_g = s_arm * s_elbow * np.sqrt(1.0 - cos_g * cos_g)
        gamma = np.arctan2(sin_g, cos_g)
        t3 = gamma - psi
        t2 = np.arctan2(h, v) - np.arctan2(kappa * sin_g, c2 + kappa * cos_g)
        c1, s1 = np.cos(t1), np.sin(t1)
        c23, s23 = np.cos(t2 + t3), np.sin(t2 + t3)
        for j in range(3):
            m0 = c1 * r6[0, j] + s1 * r6[1, j]
            m1 = c1 * r6[1, j] - s1 * r6[0, j]
            m2 = r6[2, j]
            rce[0, j] = c23 * m0 - s23 * m2
            rce[1, j] = m1
            rce[2, j] = s23 * m0 + c23 * m2
        t4_ref = jsigns[3] * q_ref4[i] - offsets[3]
        theta[0], theta[1], theta[2] = t1, t2, t3
        _zyz(rce, s_wrist, t4_ref, theta, 3)
        for j in range(6):
            q[i, j] = _wrap(jsigns[j] * (theta[j] + offsets[j]))
        ok[i] = good
    return q, ok


@njit()
def ur_rows(pos, rot, signs, q_ref6, tool_pos, tool_rot, dh, slack, degenerate):
    """The Universal Robots branch solution per row (``UrIK.solve_wrapped``, Hawkins 2013).

    Args:
        pos, rot, signs: As :func:`puma_rows` ((shoulder, elbow, wrist) signs).
        q_ref6: Reference q6 per row for a singular wrist (M,) [rad].
        tool_pos, tool_rot: The TCP in the flange frame (3,), (3, 3).
        dh: d1 a2 a3 d4 d5 d6 (6,) [m].
        slack: Relative slack of the reach tests; degenerate: |sin q5| of a singular wrist.

    Returns:
        q (M, 6) wrapped to (-pi, pi] and ok (M,).
    """
    d1, a2, a3, d4, d5, d6 = dh[0], dh[1], dh[2], dh[3], dh[4], dh[5]
    m = pos.shape[0]
    q = np.empty((m, 6))
    ok = np.empty(m, dtype=np.bool_)
    r06 = np.empty((3, 3))
    for i in range(m):
        s_sh, s_el, s_wr = signs[i, 0], signs[i, 1], signs[i, 2]
        r = rot[i]
        mat_mat3t(r, tool_rot, r06)  # R06 = R Rt^T
        p6 = np.empty(3)
        for a in range(3):
            p6[a] = pos[i, a] - (
                r06[a, 0] * tool_pos[0] + r06[a, 1] * tool_pos[1] + r06[a, 2] * tool_pos[2]
            )
        px, py, pz = p6[0] - d6 * r06[0, 2], p6[1] - d6 * r06[1, 2], p6[2] - d6 * r06[2, 2]
        rr = np.hypot(px, py)
        good = rr >= d4 * (1.0 - slack)
        h = np.sqrt(max((rr - d4) * (rr + d4), 0.0))
        q1 = np.arctan2(py, px) + np.arctan2(d4, s_sh * h)
        c1, s1 = np.cos(q1), np.sin(q1)
        row00 = c1 * r06[0, 0] + s1 * r06[1, 0]
        row01 = c1 * r06[0, 1] + s1 * r06[1, 1]
        row10, row11 = r06[2, 0], r06[2, 1]
        row20 = s1 * r06[0, 0] - c1 * r06[1, 0]
        row21 = s1 * r06[0, 1] - c1 * r06[1, 1]
        row22 = s1 * r06[0, 2] - c1 * r06[1, 2]
        s_b = -s_wr
        singular = np.hypot(row20, row21) < degenerate
        q6 = q_ref6[i] if singular else np.arctan2(s_b * row21, -s_b * row20)
        c6, s6 = np.cos(q6), np.sin(q6)
        m01 = row00 * s6 + row01 * c6
        m11 = row10 * s6 + row11 * c6
        m20 = row20 * c6 - row21 * s6
        q234 = np.arctan2(-m01, m11)
        b = np.arctan2(-m20, row22)
        if singular:
            b = s_b * abs(b)
        q5 = -b
        s234, c234 = np.sin(q234), np.cos(q234)
        x = c1 * px + s1 * py - d5 * s234
        y = pz - d1 + d5 * c234
        k = (x * x + y * y - a2**2 - a3**2) / (2.0 * a2 * a3)
        good = good and abs(k) <= 1.0 + slack
        q3 = -s_el * s_sh * np.arccos(min(max(k, -1.0), 1.0))
        q2 = np.arctan2(y, x) - np.arctan2(a3 * np.sin(q3), a2 + a3 * np.cos(q3))
        q4 = q234 - q2 - q3
        q[i, 0], q[i, 1], q[i, 2] = _wrap(q1), _wrap(q2), _wrap(q3)
        q[i, 3], q[i, 4], q[i, 5] = _wrap(q4), _wrap(q5), _wrap(q6)
        ok[i] = good
    return q, ok


@njit()
def march_wraps(raw, q_start):
    """Each march sample the 2 pi wrap nearest the previous (``ClosedFormIK.march``):
    raw (P, K, n) wrapped angles, q_start (P, n) -> q (P, K, n)."""
    p, k, n = raw.shape
    q = np.empty_like(raw)
    two_pi = 2.0 * np.pi
    for c in range(p):
        for j in range(n):
            prev = q_start[c, j]
            for i in range(k):
                a = raw[c, i, j]
                prev = a + two_pi * np.round((prev - a) / two_pi)
                q[c, i, j] = prev
    return q
