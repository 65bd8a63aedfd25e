"""Writes models/cells/riser_block.stl: the mesh fixture of docs/cells.md's worked example.

A riser block as a CAD program would export it: a binary STL in millimetres, 200 x 160 mm
at the foot, 120 x 120 mm at the top, 250 mm tall (a convex frustum: MuJoCo collides a
mesh by its convex hull, so a convex part collides as drawn). Its origin is the centre of
the foot, z up. Run from anywhere: ``python models/cells/make_fixture_stl.py``.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

FOOT = (200.0, 160.0)  # x, y [mm]
TOP = (120.0, 120.0)  # x, y [mm]
HEIGHT = 250.0  # [mm]


def frustum_triangles(foot: tuple[float, float], top: tuple[float, float], height: float):
    """The 12 triangles (12, 3, 3) of a rectangular frustum, outward winding [mm]."""
    (fx, fy), (tx, ty) = (0.5 * foot[0], 0.5 * foot[1]), (0.5 * top[0], 0.5 * top[1])
    low = [(-fx, -fy, 0.0), (fx, -fy, 0.0), (fx, fy, 0.0), (-fx, fy, 0.0)]
    high = [(-tx, -ty, height), (tx, -ty, height), (tx, ty, height), (-tx, ty, height)]
    v = np.array(low + high)
    quads = [(0, 3, 2, 1), (4, 5, 6, 7)]  # bottom (normal -z), top (+z)
    quads += [(i, (i + 1) % 4, 4 + (i + 1) % 4, 4 + i) for i in range(4)]  # sides
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    return v[np.array(tris)]


def write_binary_stl(path: Path, triangles: np.ndarray, header: str) -> None:
    """A binary STL: 80-byte header, count, then normal, three vertices, attribute."""
    out = [header.encode("ascii")[:80].ljust(80, b" "), struct.pack("<I", len(triangles))]
    for t in triangles:
        n = np.cross(t[1] - t[0], t[2] - t[0])
        n /= np.linalg.norm(n)
        out.append(struct.pack("<12fH", *n, *t.ravel(), 0))
    path.write_bytes(b"".join(out))


if __name__ == "__main__":
    file = Path(__file__).with_name("riser_block.stl")
    write_binary_stl(file, frustum_triangles(FOOT, TOP, HEIGHT), "riser block, mm, placement")
    print(f"wrote {file}")
