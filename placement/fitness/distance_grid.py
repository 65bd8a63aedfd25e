"""The static cell as a signed-distance grid, computed once per cell.

:func:`distance_grid` samples the signed distance to the union of the cell's bounded geoms
(:func:`geom_distance`: exact for spheres, capsules, boxes and cylinders; the geom's local
bounding box for any other type, meshes included, which contains the geom) at the
vertices of a regular grid around them (:data:`GRID_POINTS` along the longest side,
:data:`GRID_PAD` beyond the geoms). Distance is 1-Lipschitz, so at a point p it is at
least grid(v) - |p - v| at the vertex v nearest p (:meth:`DistanceGrid.lower`); the
clearance bound (:mod:`placement.fitness.clearance`) takes the exact primitive distances
where that cannot clear a sphere. Grids are cached by the geometry they sample, so the
checkers of one cell (the evaluator's, the replay's) compute it once.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from placement.fitness.clearance_pairs import point_distance
from placement.fitness.spheres import BOX, CAPSULE, CYLINDER, PLANE, SPHERE

GRID_POINTS = 64
"""Grid vertices along the cell's longest side (the spacing follows); where the grid's
bound of a sphere is not positive, its exact distance to each cell geom is taken."""
GRID_PAD = 0.25
"""Margin of the grid around the cell's bounded geoms [m]."""
CACHE_SIZE = 8
"""Grids kept (the most recent cells)."""


def geom_distance(m: mujoco.MjModel, g: int, p: np.ndarray) -> np.ndarray:
    """Signed distance [m] from points p (..., 3), in geom g's frame, to the geom: exact for
    planes, spheres, capsules, boxes and cylinders; to the geom's local bounding box (a
    lower bound) for any other type."""
    kind, size = int(m.geom_type[g]), m.geom_size[g]
    if kind == PLANE:
        return p[..., 2]
    if kind in (SPHERE, CAPSULE, CYLINDER, BOX):
        return point_distance(kind, size, p)
    centre, half = m.geom_aabb[g][:3], m.geom_aabb[g][3:]
    q = np.abs(p - centre) - half
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=-1)
    return outside + np.minimum(q.max(axis=-1), 0.0)


@dataclass(frozen=True)
class DistanceGrid:
    """Signed distance to the union of geoms at grid vertices (world frame)."""

    origin: np.ndarray
    step: float
    values: np.ndarray  # (nx, ny, nz)

    def lower(self, p: np.ndarray) -> np.ndarray:
        """A lower bound of the distance at points p (..., 3) [m]."""
        shape = np.array(self.values.shape)
        idx = np.clip(np.rint((p - self.origin) / self.step), 0, shape - 1).astype(np.intp)
        v = self.origin + idx * self.step
        return self.values[idx[..., 0], idx[..., 1], idx[..., 2]] - np.linalg.norm(p - v, axis=-1)


_cache: dict[bytes, DistanceGrid] = {}


def distance_grid(m: mujoco.MjModel, geoms: list) -> DistanceGrid:
    """The grid of ``geoms`` ((id, world pos (3,), world rot (3, 3)) each, no plane),
    cached by their types, sizes, bounding boxes and poses.

    Args:
        m: The model the geom ids refer to.
        geoms: The static geoms to sample.
    """
    ids = np.array([g for g, _, _ in geoms], dtype=int)
    parts = (m.geom_type[ids], m.geom_size[ids], m.geom_aabb[ids])
    key = b"".join(np.ascontiguousarray(a, dtype=float).tobytes() for a in parts)
    key += b"".join(
        np.ascontiguousarray(x, dtype=float).tobytes() for _, p, r in geoms for x in (p, r)
    )
    grid = _cache.get(key)
    if grid is None:
        grid = _make_grid(m, geoms)
        if len(_cache) >= CACHE_SIZE:
            _cache.pop(next(iter(_cache)))
        _cache[key] = grid
    return grid


def _make_grid(m: mujoco.MjModel, geoms: list) -> DistanceGrid:
    """The grid of ``geoms`` (see :func:`distance_grid`), uncached."""
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for g, pos, rot in geoms:
        centre, half = m.geom_aabb[g][:3], m.geom_aabb[g][3:]
        corners = np.array(np.meshgrid(*[[-1, 1]] * 3, indexing="ij")).reshape(3, -1).T
        world = pos + (centre + corners * half) @ rot.T
        lo, hi = np.minimum(lo, world.min(0)), np.maximum(hi, world.max(0))
    lo, hi = lo - GRID_PAD, hi + GRID_PAD
    step = float((hi - lo).max()) / (GRID_POINTS - 1)
    counts = np.ceil((hi - lo) / step - 1e-9).astype(int) + 1
    axes = [lo[i] + step * np.arange(counts[i]) for i in range(3)]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    values = np.full(pts.shape[:3], np.inf)
    for g, pos, rot in geoms:
        values = np.minimum(values, geom_distance(m, g, (pts - pos) @ rot))
    return DistanceGrid(lo, step, values)
