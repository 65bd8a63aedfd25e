"""The compiled kernel of the clearance bound (:mod:`placement.fitness.clearance`).

:func:`bound_kernel` returns ``_bound_rows``, numba-compiled and cached to disk (the first
run compiles once), or None without numba or with ``PLACEMENT_NUMBA=0``: then
:meth:`placement.fitness.clearance.Clearance.bound_numpy`, the reference it equals to
1e-9 (``tests/test_clearance.py``), runs instead. Per row: the forward kinematics of the
robot's bodies, each robot geom's pose and its motion bound over the box of
configurations, the geom pairs (``_pair_lower``, the compiled
:func:`placement.fitness.clearance_pairs.pair_lower`), the planes, and for a cell geom
that is no primitive the distance grid with the exact distances where the grid cannot
clear a sphere (``_sdf``, the compiled :func:`placement.fitness.distance_grid.geom_distance`).
With a finite ``high`` the values are clipped to [0, high]: a pair whose cheap bounds
already clear the least so far returns at once, and a row stops at its first pair that
cannot clear 0.
"""

from __future__ import annotations

import numpy as np

from placement.fitness.clearance_pairs import PROJECTIONS, TINY
from placement.fitness.spheres import BOX, CAPSULE, CYLINDER, HINGE, SPHERE
from placement.robot.chain_kernels import mat_mat3, mat_vec3
from placement.robot.jit import njit, use_compiled


@njit(inline="always")
def _box_sdf(hx, hy, hz, x, y, z):  # signed distance to the box [-h, h] at (x, y, z)
    qx, qy, qz = abs(x) - hx, abs(y) - hy, abs(z) - hz
    outside = np.sqrt(max(qx, 0.0) ** 2 + max(qy, 0.0) ** 2 + max(qz, 0.0) ** 2)
    return outside + min(max(qx, qy, qz), 0.0)


@njit(inline="always")
def _point_sdf(kind, s, x, y, z):  # clearance_pairs.point_distance for one local point
    if kind == SPHERE:
        return np.sqrt(x * x + y * y + z * z) - s[0]
    if kind == CAPSULE:
        zc = min(max(z, -s[1]), s[1])
        return np.sqrt(x * x + y * y + (z - zc) ** 2) - s[0]
    if kind == CYLINDER:
        dr = np.sqrt(x * x + y * y) - s[0]
        dz = abs(z) - s[1]
        return np.sqrt(max(dr, 0.0) ** 2 + max(dz, 0.0) ** 2) + min(max(dr, dz), 0.0)
    return _box_sdf(s[0], s[1], s[2], x, y, z)


@njit(inline="always")
def _sdf(kind, size, aabb, x, y, z):  # distance_grid.geom_distance for one local point
    if kind == SPHERE or kind == CAPSULE or kind == CYLINDER or kind == BOX:  # noqa: SIM109
        return _point_sdf(kind, size, x, y, z)
    return _box_sdf(aabb[3], aabb[4], aabb[5], x - aabb[0], y - aabb[1], z - aabb[2])


# The pair bounds work on tuples (a geom's size s, centre c, rotation r row-major), not
# array views: a view per argument costs more than the arithmetic.


@njit(inline="always")
def _support(kind, s, a0, a1, a2):  # clearance_pairs.support, one local direction
    if kind == SPHERE:
        return s[0]
    if kind == CAPSULE:
        return s[1] * abs(a2) + s[0]
    if kind == CYLINDER:
        return s[1] * abs(a2) + s[0] * np.sqrt(max(0.0, 1.0 - a2 * a2))
    return s[0] * abs(a0) + s[1] * abs(a1) + s[2] * abs(a2)


@njit(inline="always")
def _radius(kind, s):  # clearance_pairs.bounding_radius
    if kind == SPHERE:
        return s[0]
    if kind == CAPSULE:
        return s[0] + s[1]
    if kind == CYLINDER:
        return np.sqrt(s[0] * s[0] + s[1] * s[1])
    return np.sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2])


@njit(inline="always")
def _core(kind, s):  # the radius about the core of clearance_pairs.project
    if kind == SPHERE or kind == CAPSULE:  # noqa: SIM109 (numba)
        return s[0]
    return 0.0


@njit(inline="always")
def _local(c, r, p0, p1, p2):  # a world point in the frame (c, r)
    d0, d1, d2 = p0 - c[0], p1 - c[1], p2 - c[2]
    return (
        d0 * r[0] + d1 * r[3] + d2 * r[6],
        d0 * r[1] + d1 * r[4] + d2 * r[7],
        d0 * r[2] + d1 * r[5] + d2 * r[8],
    )


@njit(inline="always")
def _project(kind, s, c, r, p0, p1, p2):  # clearance_pairs.project, in the world frame
    x, y, z = _local(c, r, p0, p1, p2)
    if kind == SPHERE:
        x, y, z = 0.0, 0.0, 0.0
    elif kind == CAPSULE:
        x, y, z = 0.0, 0.0, min(max(z, -s[1]), s[1])
    elif kind == CYLINDER:
        rho = np.sqrt(x * x + y * y)
        if rho > s[0]:
            scale = s[0] / max(rho, TINY)
            x, y = x * scale, y * scale
        z = min(max(z, -s[1]), s[1])
    else:
        x = min(max(x, -s[0]), s[0])
        y = min(max(y, -s[1]), s[1])
        z = min(max(z, -s[2]), s[2])
    return (
        c[0] + r[0] * x + r[1] * y + r[2] * z,
        c[1] + r[3] * x + r[4] * y + r[5] * z,
        c[2] + r[6] * x + r[7] * y + r[8] * z,
    )


@njit(inline="always")
def _along(ka, sa, ca, ra, kb, sb, cb, rb, u0, u1, u2):  # L(u) of clearance_pairs
    value = u0 * (ca[0] - cb[0]) + u1 * (ca[1] - cb[1]) + u2 * (ca[2] - cb[2])
    a0 = -(ra[0] * u0 + ra[3] * u1 + ra[6] * u2)
    a1 = -(ra[1] * u0 + ra[4] * u1 + ra[7] * u2)
    a2 = -(ra[2] * u0 + ra[5] * u1 + ra[8] * u2)
    b0 = rb[0] * u0 + rb[3] * u1 + rb[6] * u2
    b1 = rb[1] * u0 + rb[4] * u1 + rb[7] * u2
    b2 = rb[2] * u0 + rb[5] * u1 + rb[8] * u2
    return value - _support(ka, sa, a0, a1, a2) - _support(kb, sb, b0, b1, b2)


@njit(inline="always")
def _axes(kind):  # clearance_pairs.axes: the first local axis and their count
    if kind == SPHERE:
        return 0, 0
    if kind == CAPSULE or kind == CYLINDER:  # noqa: SIM109 (numba)
        return 2, 1
    return 0, 3


@njit(inline="always")
def _geom(size, centre, rot, i):  # geom i of the arrays as tuples
    s = (size[i, 0], size[i, 1], size[i, 2])
    c = (centre[i, 0], centre[i, 1], centre[i, 2])
    r = (
        rot[i, 0, 0], rot[i, 0, 1], rot[i, 0, 2], rot[i, 1, 0], rot[i, 1, 1], rot[i, 1, 2],
        rot[i, 2, 0], rot[i, 2, 1], rot[i, 2, 2],
    )  # fmt: skip
    return s, c, r


@njit(inline="always")
def _grid_lower(origin, step, grid, x, y, z):  # distance_grid.DistanceGrid.lower, one point
    ix = min(max(int(np.rint((x - origin[0]) / step)), 0), grid.shape[0] - 1)
    iy = min(max(int(np.rint((y - origin[1]) / step)), 0), grid.shape[1] - 1)
    iz = min(max(int(np.rint((z - origin[2]) / step)), 0), grid.shape[2] - 1)
    vx = x - (origin[0] + ix * step)
    vy = y - (origin[1] + iy * step)
    vz = z - (origin[2] + iz * step)
    return grid[ix, iy, iz] - np.sqrt(vx * vx + vy * vy + vz * vz)


@njit(inline="always")
def _pair_cheap(ka, sa, ca, ra, kb, sb, cb, rb):  # the first three bounds of _pair_lower
    g0, g1, g2 = ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]
    rad_a, rad_b = _radius(ka, sa), _radius(kb, sb)
    best = np.sqrt(g0 * g0 + g1 * g1 + g2 * g2) - rad_a - rad_b
    x, y, z = _local(cb, rb, ca[0], ca[1], ca[2])
    best = max(best, _point_sdf(kb, sb, x, y, z) - rad_a)
    x, y, z = _local(ca, ra, cb[0], cb[1], cb[2])
    return max(best, _point_sdf(ka, sa, x, y, z) - rad_b)


@njit()
def _pair_lower(ka, sa, ca, ra, kb, sb, cb, rb, skip, floor):
    """clearance_pairs.pair_lower for one row, where the caller keeps the least value
    clipped below: it returns as soon as the value is not below ``skip`` (no change to
    that least), or with the distance of two points of the geoms (above the value) once
    that is not above ``floor`` (the least is then at the clip)."""
    g0, g1, g2 = ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]
    rad_a, rad_b = _radius(ka, sa), _radius(kb, sb)
    best = np.sqrt(g0 * g0 + g1 * g1 + g2 * g2) - rad_a - rad_b
    if best >= skip:  # every later value is larger still: the caller's least is kept
        return best
    x, y, z = _local(cb, rb, ca[0], ca[1], ca[2])
    best = max(best, _point_sdf(kb, sb, x, y, z) - rad_a)
    if best >= skip:
        return best
    x, y, z = _local(ca, ra, cb[0], cb[1], cb[2])
    best = max(best, _point_sdf(ka, sa, x, y, z) - rad_b)
    if best >= skip:
        return best
    cores = _core(ka, sa) + _core(kb, sb)
    p0, p1, p2 = ca[0], ca[1], ca[2]
    for _ in range(PROJECTIONS):
        b0, b1, b2 = _project(kb, sb, cb, rb, p0, p1, p2)
        a0, a1, a2 = _project(ka, sa, ca, ra, b0, b1, b2)
        u0, u1, u2 = a0 - b0, a1 - b1, a2 - b2
        n = np.sqrt(u0 * u0 + u1 * u1 + u2 * u2)
        if n - cores <= floor:
            return n - cores
        if n > TINY:
            best = max(best, _along(ka, sa, ca, ra, kb, sb, cb, rb, u0 / n, u1 / n, u2 / n))
            if best >= skip:
                return best
        if p0 == a0 and p1 == a1 and p2 == a2:
            break  # converged: the next steps repeat this one
        p0, p1, p2 = a0, a1, a2
    fa, na = _axes(ka)
    fb, nb = _axes(kb)
    for i in range(na + nb + na * nb):
        if i < na:
            j = fa + i
            u0, u1, u2 = ra[j], ra[3 + j], ra[6 + j]
        elif i < na + nb:
            j = fb + i - na
            u0, u1, u2 = rb[j], rb[3 + j], rb[6 + j]
        else:
            k = i - na - nb
            x_, y_ = fa + k // nb, fb + k % nb
            u0 = ra[3 + x_] * rb[6 + y_] - ra[6 + x_] * rb[3 + y_]
            u1 = ra[6 + x_] * rb[y_] - ra[x_] * rb[6 + y_]
            u2 = ra[x_] * rb[3 + y_] - ra[3 + x_] * rb[y_]
        n = np.sqrt(u0 * u0 + u1 * u1 + u2 * u2)
        if n <= TINY:
            continue
        u0, u1, u2 = u0 / n, u1 / n, u2 / n
        if u0 * g0 + u1 * g1 + u2 * g2 < 0.0:
            u0, u1, u2 = -u0, -u1, -u2
        best = max(best, _along(ka, sa, ca, ra, kb, sb, cb, rb, u0, u1, u2))
        if best >= skip:
            return best
    return best


@njit(inline="always")
def _plane_lower(kind, s, c, r, point, normal):  # clearance_pairs.plane_lower
    n0, n1, n2 = normal[0], normal[1], normal[2]
    a0 = -(r[0] * n0 + r[3] * n1 + r[6] * n2)
    a1 = -(r[1] * n0 + r[4] * n1 + r[7] * n2)
    a2 = -(r[2] * n0 + r[5] * n1 + r[8] * n2)
    h = (c[0] - point[0]) * n0 + (c[1] - point[1]) * n1 + (c[2] - point[2]) * n2
    return h - _support(kind, s, a0, a1, a2)


@njit(inline="always")
def _reach(px, py, pz, b, anc, axw, wid, jkind, bmoves, ball=0.0):  # Clearance._reach
    # ball > 0: for every point within ``ball`` of p (each arm longer by at most ball)
    moved = 0.0
    for jj in range(len(jkind) - 1, -1, -1):
        if not bmoves[b, jj]:
            continue
        arm = 1.0
        if jkind[jj] == HINGE:
            o0, o1, o2 = px - anc[jj, 0], py - anc[jj, 1], pz - anc[jj, 2]
            along = o0 * axw[jj, 0] + o1 * axw[jj, 1] + o2 * axw[jj, 2]
            arm = np.sqrt(max(o0 * o0 + o1 * o1 + o2 * o2 - along * along, 0.0)) + moved + ball
        moved += arm * wid[jj]
    return moved


@njit()
def _corner_reach(e, b, bp, br, ecorner, cstart, anc, axw, wid, jkind, bmoves):
    # The motion bound of geom e (on body b): its largest value at the geom's corners.
    most = 0.0
    for k in range(cstart[e], cstart[e + 1]):
        p0 = bp[b, 0] + br[b, 0, 0] * ecorner[k, 0] + br[b, 0, 1] * ecorner[k, 1]
        p0 += br[b, 0, 2] * ecorner[k, 2]
        p1 = bp[b, 1] + br[b, 1, 0] * ecorner[k, 0] + br[b, 1, 1] * ecorner[k, 1]
        p1 += br[b, 1, 2] * ecorner[k, 2]
        p2 = bp[b, 2] + br[b, 2, 0] * ecorner[k, 0] + br[b, 2, 1] * ecorner[k, 1]
        p2 += br[b, 2, 2] * ecorner[k, 2]
        most = max(most, _reach(p0, p1, p2, b, anc, axw, wid, jkind, bmoves))
    return most


@njit()
def _bound_rows(
    pos, rot, qm, delta, parent, lpos, lrot, jstart, jkind, jarm, jaxis, janchor, jq0, bmoves,
    ekind, esize, ebody, epos, erot, ecorner, cstart, eball, self_pairs,
    ckind, csize, cpos, crot, prim_pairs, bgrid_origin, bgrid_step, bgrid, plane_pt, plane_n,
    plane_pairs,
    base_pt, base_n, base_pairs, sbody, scentre, sradius, origin, step, grid, has_grid,
    gkind, gpos, grot, gsize, gaabb, low, high,
):  # fmt: skip
    rows, nb, nj, ne, ns = len(qm), len(parent), len(jkind), len(ekind), len(sbody)
    out = np.empty(rows)
    bp = np.zeros((nb, 3))
    br = np.zeros((nb, 3, 3))
    anc = np.zeros((nj, 3))
    axw = np.zeros((nj, 3))
    wid = np.zeros(nj)
    ec = np.zeros((ne, 3))  # primitives in the base frame
    er = np.zeros((ne, 3, 3))
    wc = np.zeros((ne, 3))  # and in the world
    wr = np.zeros((ne, 3, 3))
    reach = np.zeros(ne)
    cheap = np.zeros(ne)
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
            for d in range(3):  # the body's frame before its joints: parent @ (lpos, lrot)
                if p < 0:
                    x[d] = lpos[i, d]
                    for e in range(3):
                        m[d, e] = lrot[i, d, e]
                else:
                    x[d] = bp[p, d]
                    for k in range(3):
                        x[d] += br[p, d, k] * lpos[i, k]
                    for e in range(3):
                        m[d, e] = (
                            br[p, d, 0] * lrot[i, 0, e] + br[p, d, 1] * lrot[i, 1, e]
                            + br[p, d, 2] * lrot[i, 2, e]
                        )  # fmt: skip
            for jj in range(jstart[i], jstart[i + 1]):
                k = jarm[jj]
                q = jq0[jj]
                w = 0.0
                if k >= 0:
                    q = qm[r, k]
                    w = delta[r, k]
                for d in range(3):
                    anc[jj, d] = x[d] + (
                        m[d, 0] * janchor[jj, 0] + m[d, 1] * janchor[jj, 1]
                        + m[d, 2] * janchor[jj, 2]
                    )  # fmt: skip
                    axw[jj, d] = (
                        m[d, 0] * jaxis[jj, 0] + m[d, 1] * jaxis[jj, 1] + m[d, 2] * jaxis[jj, 2]
                    )
                wid[jj] = w
                ang = q - jq0[jj]
                if jkind[jj] == HINGE:  # turn about the anchor
                    u0, u1, u2 = jaxis[jj, 0], jaxis[jj, 1], jaxis[jj, 2]
                    c, sn = np.cos(ang), np.sin(ang)
                    t = 1.0 - c
                    turn[0, 0] = t * u0 * u0 + c
                    turn[0, 1] = t * u0 * u1 - sn * u2
                    turn[0, 2] = t * u0 * u2 + sn * u1
                    turn[1, 0] = t * u0 * u1 + sn * u2
                    turn[1, 1] = t * u1 * u1 + c
                    turn[1, 2] = t * u1 * u2 - sn * u0
                    turn[2, 0] = t * u0 * u2 - sn * u1
                    turn[2, 1] = t * u1 * u2 + sn * u0
                    turn[2, 2] = t * u2 * u2 + c
                    mat_mat3(m, turn, m2)
                    for d in range(3):
                        for e in range(3):
                            m[d, e] = m2[d, e]
                    for d in range(3):
                        x[d] = anc[jj, d] - (
                            m[d, 0] * janchor[jj, 0] + m[d, 1] * janchor[jj, 1]
                            + m[d, 2] * janchor[jj, 2]
                        )  # fmt: skip
                else:  # slide
                    for d in range(3):
                        x[d] += axw[jj, d] * ang
            for d in range(3):
                bp[i, d] = x[d]
                for e in range(3):
                    br[i, d, e] = m[d, e]
        still = 0  # joints that do not move over the box (a single configuration: all)
        for jj in range(nj):
            if wid[jj] == 0.0:
                still += 1
        for e in range(ne):
            b = ebody[e]
            for d in range(3):
                if b < 0:  # welded to the base
                    ec[e, d] = epos[e, d]
                    for k in range(3):
                        er[e, d, k] = erot[e, d, k]
                else:
                    ec[e, d] = bp[b, d] + (
                        br[b, d, 0] * epos[e, 0] + br[b, d, 1] * epos[e, 1]
                        + br[b, d, 2] * epos[e, 2]
                    )  # fmt: skip
                    for k in range(3):
                        er[e, d, k] = (
                            br[b, d, 0] * erot[e, 0, k] + br[b, d, 1] * erot[e, 1, k]
                            + br[b, d, 2] * erot[e, 2, k]
                        )  # fmt: skip
            # The motion bound: first a cheap one over the geom's bounding ball (above
            # the corners' one), the corners' own only for a pair that needs it.
            reach[e] = 0.0
            cheap[e] = 0.0
            if b >= 0 and still < nj:
                reach[e] = -1.0  # not computed yet
                cheap[e] = _reach(
                    ec[e, 0], ec[e, 1], ec[e, 2], b, anc, axw, wid, jkind, bmoves, eball[e]
                )
            for d in range(3):
                wc[e, d] = pos[r, d] + (
                    rot[r, d, 0] * ec[e, 0] + rot[r, d, 1] * ec[e, 1] + rot[r, d, 2] * ec[e, 2]
                )
                for k in range(3):
                    wr[e, d, k] = (
                        rot[r, d, 0] * er[e, 0, k] + rot[r, d, 1] * er[e, 1, k]
                        + rot[r, d, 2] * er[e, 2, k]
                    )  # fmt: skip
        # The least value over the pairs, clipped to [low, high]: a pair that cannot go
        # below the least so far (or below high) stops early, and once the least is at
        # low the row is done.
        best = high
        for i in range(len(self_pairs)):
            if best <= low:
                break
            e1, e2 = self_pairs[i, 0], self_pairs[i, 1]
            s1, c1, r1 = _geom(esize, ec, er, e1)
            s2, c2, r2 = _geom(esize, ec, er, e2)
            if _pair_cheap(ekind[e1], s1, c1, r1, ekind[e2], s2, c2, r2) >= (
                best + cheap[e1] + cheap[e2]
            ):
                continue  # not below the least even with the cheap motion bounds
            for e in (e1, e2):
                if reach[e] < 0.0:
                    reach[e] = _corner_reach(
                        e, ebody[e], bp, br, ecorner, cstart, anc, axw, wid, jkind, bmoves
                    )
            slack = reach[e1] + reach[e2]
            g = _pair_lower(
                ekind[e1], s1, c1, r1, ekind[e2], s2, c2, r2, best + slack, low + slack
            ) - slack  # fmt: skip
            best = min(best, g)
        last = -1
        far = False
        broad = -np.inf
        for i in range(len(prim_pairs)):
            if best <= low:
                break
            e, t = prim_pairs[i, 0], prim_pairs[i, 1]
            if e != last:  # the pairs of a geom are listed together: one look-up for all
                last = e
                broad = _grid_lower(
                    bgrid_origin, bgrid_step, bgrid, wc[e, 0], wc[e, 1], wc[e, 2]
                ) - _radius(ekind[e], (esize[e, 0], esize[e, 1], esize[e, 2]))
                far = broad - cheap[e] >= best
            if far:  # the whole cell is farther than the least so far (best only falls)
                continue
            s1, c1, r1 = _geom(esize, wc, wr, e)
            s2, c2, r2 = _geom(csize, cpos, crot, t)
            if _pair_cheap(ekind[e], s1, c1, r1, ckind[t], s2, c2, r2) >= best + cheap[e]:
                continue
            if reach[e] < 0.0:
                reach[e] = _corner_reach(
                    e, ebody[e], bp, br, ecorner, cstart, anc, axw, wid, jkind, bmoves
                )
            g = _pair_lower(
                ekind[e], s1, c1, r1, ckind[t], s2, c2, r2, best + reach[e], low + reach[e]
            )  # fmt: skip
            best = min(best, max(g, broad) - reach[e])  # the grid's bound is one too
        for i in range(len(plane_pairs)):
            e, t = plane_pairs[i, 0], plane_pairs[i, 1]
            s1, c1, r1 = _geom(esize, wc, wr, e)
            g = _plane_lower(ekind[e], s1, c1, r1, plane_pt[t], plane_n[t])
            if g - cheap[e] < best:
                if reach[e] < 0.0:
                    reach[e] = _corner_reach(
                        e, ebody[e], bp, br, ecorner, cstart, anc, axw, wid, jkind, bmoves
                    )
                best = min(best, g - reach[e])
        for i in range(len(base_pairs)):
            e, t = base_pairs[i, 0], base_pairs[i, 1]
            s1, c1, r1 = _geom(esize, ec, er, e)
            g = _plane_lower(ekind[e], s1, c1, r1, base_pt[t], base_n[t])
            if g - cheap[e] < best:
                if reach[e] < 0.0:
                    reach[e] = _corner_reach(
                        e, ebody[e], bp, br, ecorner, cstart, anc, axw, wid, jkind, bmoves
                    )
                best = min(best, g - reach[e])
        if has_grid and best > low:
            for s in range(ns):
                b = sbody[s]
                mat_vec3(br[b], scentre[s], c3)
                for d in range(3):
                    c3[d] += bp[b, d]
                rad = sradius[s] + _reach(c3[0], c3[1], c3[2], b, anc, axw, wid, jkind, bmoves)
                mat_vec3(rot[r], c3, wpt)
                for d in range(3):
                    wpt[d] += pos[r, d]
                ix = min(max(int(np.rint((wpt[0] - origin[0]) / step)), 0), shape[0] - 1)
                iy = min(max(int(np.rint((wpt[1] - origin[1]) / step)), 0), shape[1] - 1)
                iz = min(max(int(np.rint((wpt[2] - origin[2]) / step)), 0), shape[2] - 1)
                vx = wpt[0] - (origin[0] + ix * step)
                vy = wpt[1] - (origin[1] + iy * step)
                vz = wpt[2] - (origin[2] + iz * step)
                g = grid[ix, iy, iz] - np.sqrt(vx * vx + vy * vy + vz * vz) - rad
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
                    g -= rad
                best = min(best, g)
        out[r] = max(best, low)
    return out


@njit()
def _pair_rows(ka, sa, ca, ra, kb, sb, cb, rb, high):
    """pair_lower of one geom pair per row (sizes (3,), centres (R, 3), rotations
    (R, 3, 3)), clipped to [0, high] as :meth:`Clearance.bound` with a finite high."""
    out = np.empty(len(ca))
    s1 = (sa[0], sa[1], sa[2])
    s2 = (sb[0], sb[1], sb[2])
    for i in range(len(ca)):
        _, c1, r1 = _geom(ra[:, :, 0], ca, ra, i)
        _, c2, r2 = _geom(rb[:, :, 0], cb, rb, i)
        value = _pair_lower(ka, s1, c1, r1, kb, s2, c2, r2, high, 0.0)
        out[i] = min(max(value, 0.0), high)
    return out


def pair_kernel():
    """The compiled pair bound over rows (``_pair_rows``), or None (numpy then)."""
    return _pair_rows if use_compiled() else None


def bound_kernel():
    """The compiled kernel of :meth:`placement.fitness.clearance.Clearance.bound`, or None
    without numba or with ``PLACEMENT_NUMBA=0`` (then its numpy reference runs)."""
    return _bound_rows if use_compiled() else None
