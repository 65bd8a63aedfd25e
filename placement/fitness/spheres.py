"""Sphere sets that contain a robot's collision geoms, fitted once per model.

The collision screen (:mod:`placement.fitness.clearance`) bounds the distance between
two geoms from below by the distance between sphere sets that contain them: if every
sphere of geom A is farther than d from every sphere of geom B, so is A from B, since
A lies inside the union of its spheres. Each set is built in its geom's frame from the
geom's primitive (the body frame pose is applied per configuration):

- a sphere is its own set;
- a capsule of radius r and half-length h: k + 1 spheres of radius sqrt(r^2 + (h/k)^2)
  centred on its axis 2h/k apart from end to end, k = ceil(h / r) (two neighbours cover
  the slab of the cylinder between them; the end caps lie within the end spheres); with an
  ``excess`` e, k = ceil(h / sqrt(e (2 r + e))), so no sphere reaches beyond r + e);
- a cylinder of radius r and half-length h: k spheres of that radius at the middles of
  k slabs of thickness 2h/k;
- any other geom (box, ellipsoid, mesh, ...) is contained in its local bounding box
  (``geom_aabb``), which is cut into cells of at most ``cell`` per side, each covered by
  the sphere through its corners.

Also the support function of a geom, :func:`geom_support` (its farthest point along a
direction), which places the floor under a robot's base.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

# MuJoCo's geom and joint types: the one place the collision modules take them from.
PLANE = int(mujoco.mjtGeom.mjGEOM_PLANE)
SPHERE = int(mujoco.mjtGeom.mjGEOM_SPHERE)
CAPSULE = int(mujoco.mjtGeom.mjGEOM_CAPSULE)
ELLIPSOID = int(mujoco.mjtGeom.mjGEOM_ELLIPSOID)
CYLINDER = int(mujoco.mjtGeom.mjGEOM_CYLINDER)
BOX = int(mujoco.mjtGeom.mjGEOM_BOX)
MESH = int(mujoco.mjtGeom.mjGEOM_MESH)
HINGE = int(mujoco.mjtJoint.mjJNT_HINGE)
SLIDE = int(mujoco.mjtJoint.mjJNT_SLIDE)
PRIMITIVES = (SPHERE, CAPSULE, CYLINDER, BOX)
"""The convex types bounded exactly by :mod:`placement.fitness.clearance_pairs`."""

CELL_FRACTION = 0.5
"""Box cells per side: at most this fraction of the box's largest side, and never below
its smallest side, so a box is covered by a few spheres (at most 3 x 3 x 3)."""


def geom_support(m: mujoco.MjModel, d: mujoco.MjData, g: int, u: np.ndarray) -> float:
    """max over the points p of geom g of p . u [m] (world frame, after kinematics).

    Args:
        m: The model.
        d: Its data with ``geom_xpos`` / ``geom_xmat`` computed.
        g: Geom id (not a plane: a plane is unbounded).
        u: Unit direction (3,).
    """
    c, rot = d.geom_xpos[g], d.geom_xmat[g].reshape(3, 3)
    size, kind = m.geom_size[g], int(m.geom_type[g])
    a = rot.T @ u  # the direction in the geom frame
    if kind == SPHERE:
        return float(c @ u + size[0])
    if kind == CAPSULE:
        return float(c @ u + abs(a[2]) * size[1] + size[0])
    if kind == CYLINDER:
        return float(c @ u + abs(a[2]) * size[1] + size[0] * math.sqrt(max(0.0, 1 - a[2] ** 2)))
    if kind == BOX:
        return float(c @ u + np.abs(a) @ size)
    if kind == ELLIPSOID:
        return float(c @ u + np.linalg.norm(a * size))
    if kind == MESH:
        adr, num = m.mesh_vertadr[m.geom_dataid[g]], m.mesh_vertnum[m.geom_dataid[g]]
        return float(c @ u + (m.mesh_vert[adr : adr + num] @ a).max())
    return float(c @ u + m.geom_rbound[g])


def geom_spheres(
    m: mujoco.MjModel, g: int, excess: float | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Spheres whose union contains geom g: centres (k, 3) [m] in the geom's frame and
    radii (k,) [m] (see the module docstring).

    Args:
        m: The model.
        g: Geom id.
        excess: For a capsule or cylinder, the most its spheres may reach beyond its
            radius [m] (more, smaller slabs: k = ceil(h / sqrt(e (2 r + e)))); None: the
            coarse set (k = ceil(h / r)).
    """
    size, kind = m.geom_size[g], int(m.geom_type[g])
    if kind == SPHERE:
        return np.zeros((1, 3)), np.array([size[0]])
    if kind in (CAPSULE, CYLINDER):
        r, h = float(size[0]), float(size[1])
        fine = excess is not None and kind == CAPSULE  # a cylinder's flat ends: coarse
        half = math.sqrt(excess * (2.0 * r + excess)) if fine else r
        k = max(1, math.ceil(h / half - 1e-9))
        if kind == CAPSULE:
            z = np.linspace(-h, h, k + 1)
        else:
            z = (2.0 * np.arange(k) + 1.0 - k) * (h / k)
        centres = np.zeros((len(z), 3))
        centres[:, 2] = z
        return centres, np.full(len(z), math.hypot(r, h / k))
    centre, half = m.geom_aabb[g][:3], m.geom_aabb[g][3:]
    cell = max(CELL_FRACTION * 2.0 * float(half.max()), 2.0 * float(half.min()))
    counts = np.maximum(1, np.ceil(2.0 * half / cell - 1e-9)).astype(int)
    sub = half / counts  # half-size of each cell
    axes = [(2.0 * np.arange(n) + 1.0 - n) * s for n, s in zip(counts, sub, strict=True)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return centre + grid, np.full(len(grid), float(np.linalg.norm(sub)))


@dataclass(frozen=True)
class SphereSet:
    """The spheres of a set of geoms, each in its body's frame.

    Attributes:
        geom: Geom id of each sphere (S,).
        body: Body id of each sphere (S,).
        centre: Centre of each sphere in its body's frame (S, 3) [m].
        radius: Radius of each sphere (S,) [m].
    """

    geom: np.ndarray
    body: np.ndarray
    centre: np.ndarray
    radius: np.ndarray

    @classmethod
    def fit(cls, m: mujoco.MjModel, geoms: np.ndarray, excess: float | None = None) -> SphereSet:
        """The spheres of ``geoms`` (ids, no plane), in their bodies' frames (``excess``:
        see :func:`geom_spheres`)."""
        out_g, out_c, out_r = [], [], []
        for g in np.asarray(geoms, dtype=int):
            if int(m.geom_type[g]) == PLANE:
                raise ValueError(f"geom {g}: a plane has no bounded sphere set")
            centres, radii = geom_spheres(m, int(g), excess)
            rot = np.zeros(9)
            mujoco.mju_quat2Mat(rot, m.geom_quat[g])
            out_c.append(m.geom_pos[g] + centres @ rot.reshape(3, 3).T)
            out_r.append(radii)
            out_g.append(np.full(len(radii), int(g)))
        if not out_g:
            return cls(np.zeros(0, int), np.zeros(0, int), np.zeros((0, 3)), np.zeros(0))
        geom = np.concatenate(out_g)
        return cls(geom, m.geom_bodyid[geom].astype(int), np.vstack(out_c), np.concatenate(out_r))

    @classmethod
    def concat(cls, *sets: SphereSet) -> SphereSet:
        """The spheres of several sets, in order."""
        return cls(
            np.concatenate([s.geom for s in sets]), np.concatenate([s.body for s in sets]),
            np.vstack([s.centre for s in sets]), np.concatenate([s.radius for s in sets]),
        )  # fmt: skip
