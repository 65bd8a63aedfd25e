"""Compiled checks of the limits between the nodes (numba; the numpy code of
:mod:`placement.fitness.dynamics` is the reference).

- :func:`spline_limits`: the joint ranges, speeds and accelerations of the timed spline,
  exactly (the extremes of :func:`placement.fitness.dynamics.check_splines`), with the
  first failure per candidate kept as its ``_Failures`` bookkeeping does, and the vertices
  where a joint's |q_ddot| peaks inside a piece (torque points);
- :func:`torque_points`: the points where :func:`placement.fitness.dynamics.check_torques`
  evaluates the torques, in its row order, and the spline's states there;
- :func:`add_failures`, :func:`torque_peaks`: its failure bookkeeping and its screen.

Same operations in the same order as the numpy path, so the verdicts and the failure
messages are the same (tests/test_compiled.py). ``error_model="numpy"``: a division by
zero gives inf / NaN as in numpy instead of raising.
"""

from __future__ import annotations

import numpy as np

from placement.robot.jit import njit


@njit(inline="always", error_model="numpy")
def _roots(a, b, c):
    """:func:`placement.fitness.cycle_time.quadratic_roots` of one quadratic
    a x^2 + b x + c: (r1, r2, vertex), NaN where none."""
    disc = b * b - 4.0 * a * c
    sq = np.sqrt(disc) if disc >= 0.0 else np.nan
    qq = -0.5 * (b + np.copysign(sq, b))
    r1, r2 = qq / a, c / qq
    if np.abs(a) <= 1e-12 * (np.abs(b) + np.abs(c) + 1e-300):
        r1, r2 = -c / b, np.nan
    vertex = -b / (2.0 * a) if np.abs(a) > 0.0 else np.nan
    return r1, r2, vertex


@njit(inline="always", error_model="numpy")
def _inside(x, lo, hi):
    return x if (x > lo and x < hi) else np.nan


@njit(inline="always")
def _offer(c, s, j, v, lim, found, bs, bj, bv, bl):
    """Keeps entry (s, j, v, lim) for candidate c where it is its first at the smallest s,
    then the lowest joint (earlier entries win ties, as the stable lexsort)."""
    if not found[c] or s < bs[c] or (s == bs[c] and j < bj[c]):
        found[c] = True
        bs[c], bj[c], bv[c], bl[c] = s, j, v, lim


@njit(inline="always")
def _commit(check, found, bs, bj, bv, bl, code, fs, fj, fv, fl):
    """Writes the entries kept by :func:`_offer` into the failures, resets ``found``."""
    for c in range(len(found)):
        if found[c]:
            code[c], fs[c], fj[c], fv[c], fl[c] = check, bs[c], bj[c], bv[c], bl[c]
            found[c] = False


@njit(error_model="numpy")
def spline_limits(
    cand, sa, h, qa, b, c, d, x0, x1, alpha, beta, lower, upper, speed, accel, codes,
    code, fs, fj, fv, fl,
):  # fmt: skip
    """The kinematic part of :func:`placement.fitness.dynamics.check_splines`.

    Args:
        cand: Candidate of each segment (S,) (sorted).
        sa: Arc length of each segment's start (S,) [m]; h its length (S,) [m].
        qa, b, c, d: The Hermite coefficients (S, n).
        x0, x1, alpha, beta: The pieces (S, K) (``_pieces``).
        lower, upper, speed: Joint ranges [rad], speed limits [rad/s] (n,).
        accel: Acceleration limits (n,) [rad/s^2] (empty: not checked).
        codes: The :data:`placement.fitness.approximation.CHECKS` indices of joint_limit,
            joint_speed, joint_acceleration (3,).
        code, fs, fj, fv, fl: The failures per candidate (P,), updated in place.

    Returns:
        The peak vertices (S, K, n) [m] (NaN where a joint's |q_ddot| does not peak
        inside the piece).
    """
    nseg, n = b.shape
    npc = x0.shape[1]
    npop = len(code)
    found = np.zeros(npop, dtype=np.bool_)
    bs, bj = np.empty(npop), np.zeros(npop, dtype=np.int64)
    bv, bl = np.empty(npop), np.empty(npop)
    # Joint ranges: the roots of q' inside each segment, rows (segment, root).
    for i in range(nseg):
        p = cand[i]
        if code[p] != 0:
            continue
        for r in range(2):
            for j in range(n):
                r1, r2, _ = _roots(3.0 * d[i, j], 2.0 * c[i, j], b[i, j])
                x = _inside(r1 if r == 0 else r2, 0.0, h[i])
                q = qa[i, j] + b[i, j] * x + c[i, j] * x**2 + d[i, j] * x**3
                mid = 0.5 * (lower[j] + upper[j])
                v = np.abs(q - mid)
                if v > 0.5 * (upper[j] - lower[j]) and np.isfinite(v):
                    _offer(p, sa[i] + x, j, q, upper[j] if q > mid else lower[j],
                           found, bs, bj, bv, bl)  # fmt: skip
    _commit(codes[0], found, bs, bj, bv, bl, code, fs, fj, fv, fl)
    vert = np.full((nseg, npc, n), np.nan)
    acc_x = np.empty((nseg, npc, 3, n))  # the acceleration points: ends and vertex
    acc_v = np.empty((nseg, npc, 3, n))
    sr = np.empty((2, n))  # the roots of q_ddot inside the piece, per joint
    # Speeds, piece by piece (a candidate failing in one piece is closed for the next).
    for k in range(npc):
        for i in range(nseg):
            p = cand[i]
            lo, hi = x0[i, k], x1[i, k]
            al, be = alpha[i, k], beta[i, k]
            for j in range(n):
                bb, cc, dd = b[i, j], c[i, j], d[i, j]
                k0 = 2.0 * cc * al + bb * be / 2.0
                k1 = 6.0 * dd * al + 3.0 * cc * be
                k2 = 7.5 * dd * be
                r1, r2, vx = _roots(k2, k1, k0)
                sr[0, j], sr[1, j] = _inside(r1, lo, hi), _inside(r2, lo, hi)
                acc_x[i, k, 0, j], acc_x[i, k, 1, j] = lo, hi
                acc_x[i, k, 2, j] = _inside(vx, lo, hi)
                for e in range(3):
                    x = acc_x[i, k, e, j]
                    v1 = bb + 2.0 * cc * x + 3.0 * dd * x**2
                    acc_v[i, k, e, j] = (2.0 * cc + 6.0 * dd * x) * (al + be * x) + v1 * be / 2.0
                a0, a1 = np.abs(acc_v[i, k, 0, j]), np.abs(acc_v[i, k, 1, j])
                if not (np.isnan(a0) or np.isnan(a1)) and np.abs(acc_v[i, k, 2, j]) > max(a0, a1):
                    vert[i, k, j] = acc_x[i, k, 2, j]
            if code[p] != 0:
                continue
            for e in range(4):
                for j in range(n):
                    x = lo if e == 0 else (hi if e == 1 else sr[e - 2, j])
                    v1 = b[i, j] + 2.0 * c[i, j] * x + 3.0 * d[i, j] * x**2
                    s2 = al + be * x
                    v = np.abs(v1 * np.sqrt(0.0 if s2 < 0.0 else s2))
                    if v > speed[j] and np.isfinite(v):
                        _offer(p, sa[i] + x, j, v, speed[j], found, bs, bj, bv, bl)
        _commit(codes[1], found, bs, bj, bv, bl, code, fs, fj, fv, fl)
    if len(accel):
        for k in range(npc):
            for i in range(nseg):
                p = cand[i]
                if code[p] != 0:
                    continue
                for e in range(3):
                    for j in range(n):
                        v = np.abs(acc_v[i, k, e, j])
                        if v > accel[j] and np.isfinite(v):
                            _offer(p, sa[i] + acc_x[i, k, e, j], j, v, accel[j],
                                   found, bs, bj, bv, bl)  # fmt: skip
            _commit(codes[2], found, bs, bj, bv, bl, code, fs, fj, fv, fl)
    return vert


@njit(error_model="numpy")
def torque_points(segs, fractions, ends, cand, sa, h, qa, b, c, d, x0, x1, alpha, beta, vert):
    """The torque points of segments ``segs`` (ascending) and the spline's states there, in
    the row order of ``evaluate`` in :func:`placement.fitness.dynamics.check_torques`:
    per segment, per piece, its one-sided ends and peak vertices (when ``ends``) and the
    fractions of the segment that lie in the piece (boundaries included).

    Returns:
        Candidate (M,), s (M,) [m], q, q_dot, q_ddot (M, n).
    """
    n = b.shape[1]
    npc = x0.shape[1]
    nf = len(fractions)
    count = 0
    for g in segs:
        for k in range(npc):
            if ends:
                count += 2
                for j in range(n):
                    v = vert[g, k, j]
                    if v >= x0[g, k] and v <= x1[g, k]:
                        count += 1
            for f in range(nf):
                x = fractions[f] * h[g]
                if x >= x0[g, k] and x <= x1[g, k]:
                    count += 1
    out_c = np.empty(count, dtype=np.int64)
    out_s = np.empty(count)
    qv, qd, qdd = np.empty((count, n)), np.empty((count, n)), np.empty((count, n))
    m = 0
    xs = np.empty(2 + n + nf)
    for g in segs:
        for k in range(npc):
            lo, hi = x0[g, k], x1[g, k]
            w = 0
            if ends:
                xs[0], xs[1] = lo, hi
                w = 2
                for j in range(n):
                    v = vert[g, k, j]
                    if v >= lo and v <= hi:
                        xs[w] = v
                        w += 1
            for f in range(nf):
                x = fractions[f] * h[g]
                if x >= lo and x <= hi:
                    xs[w] = x
                    w += 1
            al, be = alpha[g, k], beta[g, k]
            for e in range(w):
                xx = xs[e]
                s2 = al + be * xx
                s2 = 0.0 if s2 < 0.0 else s2
                sd = np.sqrt(s2)
                for j in range(n):
                    v = b[g, j] + 2.0 * c[g, j] * xx + 3.0 * d[g, j] * xx**2
                    qv[m, j] = qa[g, j] + b[g, j] * xx + c[g, j] * xx**2 + d[g, j] * xx**3
                    qd[m, j] = v * sd
                    qdd[m, j] = (2.0 * c[g, j] + 6.0 * d[g, j] * xx) * s2 + v * be / 2.0
                out_c[m] = cand[g]
                out_s[m] = sa[g] + xx
                m += 1
    return out_c, out_s, qv, qd, qdd


@njit(error_model="numpy")
def add_failures(check, cand, s, value, limit, code, fs, fj, fv, fl):
    """``_Failures.add`` of rows (M,) at s (M,) with values (M, n): |value| above limit
    (n,) fails; per candidate still open, the first at the smallest s, then the lowest
    joint, reported as |value| and limit."""
    npop = len(code)
    found = np.zeros(npop, dtype=np.bool_)
    bs, bj = np.empty(npop), np.zeros(npop, dtype=np.int64)
    bv, bl = np.empty(npop), np.empty(npop)
    n = value.shape[1]
    for r in range(len(cand)):
        p = cand[r]
        if code[p] != 0:
            continue
        for j in range(n):
            v = np.abs(value[r, j])
            if v > limit[j] and np.isfinite(v):
                _offer(p, s[r], j, v, limit[j], found, bs, bj, bv, bl)
    _commit(check, found, bs, bj, bv, bl, code, fs, fj, fv, fl)


@njit(error_model="numpy")
def torque_peaks(cand, tau, limit, npop):
    """Per candidate, the largest |tau| / limit over its rows and joints with a finite
    limit (0 where none; NaN sticks, as ``np.maximum.at`` of the rows' ``nanmax``)."""
    peak = np.zeros(npop)
    n = tau.shape[1]
    for r in range(len(cand)):
        frac = np.nan
        for j in range(n):
            v = np.abs(tau[r, j]) / limit[j] if np.isfinite(limit[j]) else 0.0
            if not np.isnan(v) and (np.isnan(frac) or v > frac):
                frac = v
        p = cand[r]
        if np.isnan(frac) or np.isnan(peak[p]):
            peak[p] = np.nan
        elif frac > peak[p]:
            peak[p] = frac
    return peak
