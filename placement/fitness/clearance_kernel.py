"""The compiled kernel of the clearance bound (:mod:`placement.fitness.clearance`).

:func:`bound_kernel` returns ``_bound_rows``, numba-compiled and cached to disk (the first
run compiles once), or None without numba: then
:meth:`placement.fitness.clearance.Clearance.bound_numpy`, the reference it equals to
1e-9 (``tests/test_clearance.py``), runs instead. Per row: the forward kinematics of the
robot's bodies, each sphere's centre and its motion bound over the box of configurations,
the sphere pairs, the planes and the distance grid of the cell with the exact primitive
distances where the grid cannot clear a sphere (``_sdf``, the compiled
:func:`placement.fitness.distance_grid.geom_distance`).
"""

from __future__ import annotations

import numpy as np

from placement.robot.chain_kernels import mat_mat3, mat_vec3
from placement.robot.jit import njit, numba


@njit()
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


@njit()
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
            mat_vec3(pr, lpos[i], x)
            for d in range(3):
                x[d] += pp[d]
            mat_mat3(pr, lrot[i], m)
            for jj in range(jstart[i], jstart[i + 1]):
                k = jarm[jj]
                q = jq0[jj]
                w = 0.0
                if k >= 0:
                    q = qm[r, k]
                    w = delta[r, k]
                mat_vec3(m, janchor[jj], tmp)
                for d in range(3):
                    anc[jj, d] = x[d] + tmp[d]
                mat_vec3(m, jaxis[jj], tmp)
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
                    mat_mat3(m, turn, m2)
                    m[:, :] = m2
                    mat_vec3(m, janchor[jj], tmp)
                    for d in range(3):
                        x[d] = anc[jj, d] - tmp[d]
                else:  # slide
                    for d in range(3):
                        x[d] += axw[jj, d] * ang
            bp[i] = x
            br[i] = m
        for s in range(ns):
            b = sbody[s]
            mat_vec3(br[b], scentre[s], c3)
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
            mat_vec3(rot[r], cen[s], wpt)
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


def bound_kernel():
    """The compiled kernel of :meth:`placement.fitness.clearance.Clearance.bound`, or None
    without numba (then its numpy reference runs)."""
    return _bound_rows if numba is not None else None
