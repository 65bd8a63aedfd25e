"""Lower bounds of the distance between two primitive geoms, vectorized (numpy reference).

The clearance bound (:mod:`placement.fitness.clearance`) takes each robot geom as the
primitive it is (a sphere, capsule, cylinder or box; any other type as its local bounding
box, which contains it) against the cell's primitives and planes and against the robot's
other geoms, instead of sphere sets. Two convex sets A and B at distance d > 0 are
separated along every unit direction u by at most d, and by exactly d along the direction
between their closest points (strong duality):

    d(A, B) >= L(u) = u . (c_A - c_B) - h_A(-u) - h_B(u)          (any unit u)

with h the support function of a geom about its centre c (:func:`support`, closed form
for each primitive), so any u gives a rigorous bound, and a good u gives the distance.
:func:`pair_lower` takes u from a few steps of alternating projection between the two
geoms' cores (:func:`project`: the point of a sphere, the segment of a capsule, the solid
cylinder or box; each step is closed form), which converge to the closest points of two
convex sets, and the separating axes of the two (their own axes and the cross products:
exact where a face or two edges hold the closest points); the bound is the largest L(u)
over those directions and three cheap bounds: the bounding spheres' gap and each
geom's centre against the other geom (:func:`point_distance`) less its bounding radius.
The compiled twin is ``_pair_lower`` in :mod:`placement.fitness.clearance_kernel` (equal
to 1e-9, ``tests/test_clearance_pairs.py``, which also holds both against
``mj_geomDistance``).
"""

from __future__ import annotations

import numpy as np

from placement.fitness.spheres import CAPSULE, CYLINDER, SPHERE

PROJECTIONS = 8
"""Steps of alternating projection between the two cores (each gives a direction u)."""
TINY = 1e-12
"""Below this length [m] a difference of points gives no direction."""


def support(kind: int, size: np.ndarray, a: np.ndarray) -> np.ndarray:
    """max over the geom of p . a about its centre [m], for local unit directions a (R, 3).

    Args:
        kind: MuJoCo geom type (sphere, capsule, cylinder or box).
        size: The geom's ``geom_size`` (3,) (a box's half-sizes).
        a: Unit directions in the geom's frame (R, 3).
    """
    if kind == SPHERE:
        return np.full(len(a), float(size[0]))
    if kind == CAPSULE:
        return size[1] * np.abs(a[:, 2]) + size[0]
    if kind == CYLINDER:
        return size[1] * np.abs(a[:, 2]) + size[0] * np.sqrt(np.maximum(0.0, 1.0 - a[:, 2] ** 2))
    return np.abs(a) @ size[:3]


def project(kind: int, size: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The point of the geom's core nearest p (R, 3) in its frame: a sphere's centre, a
    capsule's segment, the solid cylinder or box."""
    out = np.zeros_like(p)
    if kind == SPHERE:
        return out
    if kind == CAPSULE:
        out[:, 2] = np.clip(p[:, 2], -size[1], size[1])
        return out
    if kind == CYLINDER:
        rho = np.hypot(p[:, 0], p[:, 1])
        scale = np.where(rho > size[0], size[0] / np.maximum(rho, TINY), 1.0)
        out[:, 0], out[:, 1] = p[:, 0] * scale, p[:, 1] * scale
        out[:, 2] = np.clip(p[:, 2], -size[1], size[1])
        return out
    return np.clip(p, -size[:3], size[:3])


def point_distance(kind: int, size: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Signed distance [m] from points p (..., 3), in the geom's frame, to a sphere,
    capsule, cylinder or box (exact)."""
    if kind == SPHERE:
        return np.linalg.norm(p, axis=-1) - size[0]
    if kind == CAPSULE:
        z = np.clip(p[..., 2], -size[1], size[1])
        return np.sqrt(p[..., 0] ** 2 + p[..., 1] ** 2 + (p[..., 2] - z) ** 2) - size[0]
    if kind == CYLINDER:
        dr = np.hypot(p[..., 0], p[..., 1]) - size[0]
        dz = np.abs(p[..., 2]) - size[1]
        outside = np.hypot(np.maximum(dr, 0.0), np.maximum(dz, 0.0))
        return outside + np.minimum(np.maximum(dr, dz), 0.0)
    q = np.abs(p) - size[:3]
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=-1)
    return outside + np.minimum(q.max(axis=-1), 0.0)


def bounding_radius(kind: int, size: np.ndarray) -> float:
    """Radius [m] of the sphere about the geom's centre that contains it."""
    if kind == SPHERE:
        return float(size[0])
    if kind == CAPSULE:
        return float(size[0] + size[1])
    if kind == CYLINDER:
        return float(np.hypot(size[0], size[1]))
    return float(np.linalg.norm(size[:3]))


def corners(kind: int, size: np.ndarray) -> np.ndarray:
    """Points (K, 3) in the geom's frame whose convex hull holds every point whose motion
    matters: a sphere's centre, a capsule's segment ends (its shape is the same about the
    moved segment), the corners of a box or of a cylinder's bounding box (a point's motion
    bound is convex in the point, so its largest value over the geom is at one of them)."""
    if kind == SPHERE:
        return np.zeros((1, 3))
    if kind == CAPSULE:
        return np.array([[0.0, 0.0, -size[1]], [0.0, 0.0, size[1]]])
    half = np.array([size[0], size[0], size[1]]) if kind == CYLINDER else np.asarray(size[:3])
    signs = np.array(np.meshgrid(*[[-1.0, 1.0]] * 3, indexing="ij")).reshape(3, -1).T
    return signs * half


def _unit(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    n = np.linalg.norm(v, axis=-1)
    ok = n > TINY
    return v / np.where(ok, n, 1.0)[:, None], ok


def pair_lower(
    ka: int,
    sa: np.ndarray,
    ca: np.ndarray,
    ra: np.ndarray,
    kb: int,
    sb: np.ndarray,
    cb: np.ndarray,
    rb: np.ndarray,
) -> np.ndarray:
    """A lower bound of the distance [m] between geoms A and B, per row, where it is
    positive (<= 0: they may touch; not a bound of the penetration depth).

    Args:
        ka, kb: MuJoCo geom types (sphere, capsule, cylinder or box).
        sa, sb: Their sizes (3,).
        ca, cb: Centres (R, 3) [m] (one frame for both).
        ra, rb: Rotations (R, 3, 3) of the geoms' frames.
    """
    rows = len(ca)
    rad_a, rad_b = bounding_radius(ka, sa), bounding_radius(kb, sb)
    gap = ca - cb
    # Cheap bounds first: the bounding spheres, each centre against the other geom.
    best = np.linalg.norm(gap, axis=1) - rad_a - rad_b
    best = np.maximum(best, point_distance(kb, sb, np.einsum("rji,rj->ri", rb, gap)) - rad_a)
    best = np.maximum(best, point_distance(ka, sa, np.einsum("rji,rj->ri", ra, -gap)) - rad_b)
    p = ca.copy()
    for _ in range(PROJECTIONS):
        b = cb + np.einsum("rij,rj->ri", rb, project(kb, sb, np.einsum("rji,rj->ri", rb, p - cb)))
        a = ca + np.einsum("rij,rj->ri", ra, project(ka, sa, np.einsum("rji,rj->ri", ra, b - ca)))
        u, ok = _unit(a - b)
        value = (
            np.einsum("ri,ri->r", u, gap)
            - support(ka, sa, np.einsum("rji,rj->ri", ra, -u))
            - support(kb, sb, np.einsum("rji,rj->ri", rb, u))
        )
        best = np.where(ok, np.maximum(best, value), best)
        p = a
    # The separating axes: the geoms' own axes and their cross products (exact where the
    # closest features of a box or a cylinder's end meet along a face normal or two edges).
    own_a, own_b = [ra[:, :, i] for i in axes(ka)], [rb[:, :, i] for i in axes(kb)]
    crossed = [np.cross(x, y) for x in own_a for y in own_b]
    for u in own_a + own_b + crossed:
        u, ok = _unit(u)
        u = np.where((np.einsum("ri,ri->r", u, gap) < 0.0)[:, None], -u, u)
        value = (
            np.einsum("ri,ri->r", u, gap)
            - support(ka, sa, np.einsum("rji,rj->ri", ra, -u))
            - support(kb, sb, np.einsum("rji,rj->ri", rb, u))
        )
        best = np.where(ok, np.maximum(best, value), best)
    return best if rows else np.zeros(0)


def axes(kind: int) -> tuple[int, ...]:
    """The local axes of a geom that may be a separating direction: none for a sphere,
    the axis of a capsule or cylinder, the three of a box."""
    if kind == SPHERE:
        return ()
    if kind in (CAPSULE, CYLINDER):
        return (2,)
    return (0, 1, 2)


def plane_lower(
    ka: int, sa: np.ndarray, ca: np.ndarray, ra: np.ndarray, point: np.ndarray, normal: np.ndarray
) -> np.ndarray:
    """The signed distance [m] of geom A (centres (R, 3), rotations (R, 3, 3)) above the
    plane through ``point`` with unit ``normal`` (3,): exact for a convex geom."""
    down = np.einsum("rji,j->ri", ra, -normal)
    return (ca - point) @ normal - support(ka, sa, down)
