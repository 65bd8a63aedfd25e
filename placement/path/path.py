"""6-D tool paths X_d(s) (Eq. 1 of the paper), parametrized by arc length s in [0, L] [m].

A :class:`Path` is a position curve (:class:`Line`, :class:`Arc`, :class:`Helix`,
:class:`SplineCurve`, :class:`Composite`) plus an orientation law (:class:`FixedOrientation`,
:class:`EulerOrientation`, :class:`SlerpOrientation`, :class:`TangentOrientation`), all in the
world frame. Every method takes a scalar s or an array of s and returns batched results:
positions (..., 3), rotations (..., 3, 3), quaternions (w, x, y, z) (..., 4), twists (..., 6).
s outside [0, L] by more than 1e-9 * max(L, 1 m) is an error; tiny excursions are clipped.

Angular velocity is never an Euler-angle rate: ``omega_s`` is the world-frame angular
velocity per unit arc length, dR/ds = skew(omega_s) R, and the twist is
sdot * [dp/ds; omega_s] [m/s, rad/s].

Scene-file schema (YAML), read by :func:`path_from_dict`::

    path:
      curve:                                   # one of the curve types below
        type: composite
        segments:                              # consecutive segments must meet (1e-9 m)
          - {type: line, start: [x, y, z], end: [x, y, z]}
          - {type: arc, center: [..], normal: [..], start: [..], angle_deg: 90}
      # curve types and their keys ([m] unless stated; *_mm keys give the same in mm):
      #   line:      start, end
      #   arc:       center, normal, start, angle | angle_deg   (right-handed about normal)
      #   helix:     center, axis, radius, pitch (per turn), turns,
      #              [start_angle | start_angle_deg], [reference]
      #   spline:    waypoints (list of >= 3 points), [closed: false]
      #   composite: segments (list of curves)
      orientation:                             # one of:
        {type: fixed, quat: [w, x, y, z]}
        {type: fixed, euler_deg: [a, b, c], convention: zyz}     # or euler: [rad]
        {type: euler, convention: zyz, start_deg: [..], end_deg: [..]}
        {type: euler, convention: zyz, coefficients_deg: [[c0..], [c1..], ...]}
                                               # angle(s) = sum_k c_k (s/L)^k, one row per k
        {type: slerp, convention: zyz,         # default convention of euler keys
         keys: [{at: 0.0, euler_deg: [..]}, {at: 0.5, quat: [..]}, {at: 1.0, euler: [..]}]}
        {type: tangent, reference_normal: [0, 0, 1], tilt_deg: 10, travel_deg: 5,
         use_frenet: false}
      speed_law: {type: constant, speed: 1.0}  # optional, see placement.path.speed_law

Angles are radians unless the key ends in ``_deg``; for each quantity give exactly one
spelling. Unknown keys are errors. Errors read
``path.curve.segments[1].angle: <what is wrong>; fix: <what to do>``.
"""

from __future__ import annotations

import difflib
import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline

from placement.geometry.rotations import (
    EULER_CONVENTIONS,
    euler_sequence,
    euler_to_mat,
    mat_to_quat,
    quat_normalize,
    quat_to_mat,
    rot_x,
    rot_y,
    rot_z,
    slerp,
    so3_log,
)
from placement.path.speed_law import ConstantSpeed, SpeedLaw, speed_law_from_dict

__all__ = [
    "Arc",
    "Composite",
    "Curve",
    "EulerOrientation",
    "FixedOrientation",
    "Helix",
    "Line",
    "OrientationLaw",
    "Path",
    "SlerpOrientation",
    "SplineCurve",
    "TangentOrientation",
    "path_from_dict",
]

_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)
_ELEMENTARY = (rot_x, rot_y, rot_z)


def _vec3(v: ArrayLike, name: str) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: expected 3 finite numbers, got {v!r}; fix: give [x, y, z]")
    return a


def _unit(v: ArrayLike, name: str) -> np.ndarray:
    a = _vec3(v, name)
    n = np.linalg.norm(a)
    if n < 1e-12:
        raise ValueError(f"{name}: zero-length direction; fix: give a non-zero vector")
    return a / n


def _perp_unit(axis: np.ndarray) -> np.ndarray:
    # The world axis least aligned with `axis`, orthogonalized: a deterministic perpendicular.
    e = np.eye(3)[np.argmin(np.abs(axis))]
    e = e - (e @ axis) * axis
    return e / np.linalg.norm(e)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """np.cross for (..., 3) arrays without its axis bookkeeping (5x faster on small input)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1, keepdims=True)


def _merge(values: ArrayLike, length: float) -> np.ndarray:
    """Sorted unique s values in [0, L], merging those closer than 1e-12 * max(L, 1)."""
    v = np.sort(np.clip(np.asarray(values, dtype=float).ravel(), 0.0, length))
    if v.size == 0:
        return v
    tol = 1e-12 * max(length, 1.0)
    keep = np.concatenate([[True], np.diff(v) > tol])
    return v[keep]


class Curve(ABC):
    """A position curve p(s) parametrized by arc length s in [0, length] [m]."""

    @property
    @abstractmethod
    def length(self) -> float:
        """Arc length L [m]."""

    @abstractmethod
    def position(self, s: ArrayLike) -> np.ndarray:
        """Points p(s) [m], shape s.shape + (3,)."""

    @abstractmethod
    def tangent(self, s: ArrayLike) -> np.ndarray:
        """Unit tangents dp/ds, shape s.shape + (3,)."""

    @abstractmethod
    def curvature_vector(self, s: ArrayLike) -> np.ndarray:
        """d2p/ds2 [1/m] (curvature times principal normal), shape s.shape + (3,)."""

    def breakpoints(self) -> np.ndarray:
        """Sorted s values [m] where node placement should start: [0, L] at least."""
        return np.array([0.0, self.length])

    def _s(self, s: ArrayLike) -> np.ndarray:
        """s as a float array, checked against [0, L] and clipped for rounding excursions."""
        a = np.asarray(s, dtype=float)
        L = self.length
        if a.size:
            tol = 1e-9 * max(L, 1.0)
            lo, hi = np.min(a), np.max(a)
            if not (np.isfinite(lo) and np.isfinite(hi)) or lo < -tol or hi > L + tol:
                raise ValueError(
                    f"s: values must lie in [0, {L:.12g}] m, got [{lo:.12g}, {hi:.12g}]; "
                    "fix: clip s to the path length"
                )
        return np.clip(a, 0.0, L)


class Line(Curve):
    """Straight segment from ``start`` to ``end`` [m]."""

    def __init__(self, start: ArrayLike, end: ArrayLike) -> None:
        self.start = _vec3(start, "start")
        self.end = _vec3(end, "end")
        d = self.end - self.start
        self._L = float(np.linalg.norm(d))
        if self._L < 1e-12:
            raise ValueError("end: coincides with start; fix: give a line of non-zero length")
        self._u = d / self._L

    def __repr__(self) -> str:
        return f"Line(start={self.start.tolist()}, end={self.end.tolist()})"

    @property
    def length(self) -> float:
        return self._L

    def position(self, s: ArrayLike) -> np.ndarray:
        return self.start + self._s(s)[..., None] * self._u

    def tangent(self, s: ArrayLike) -> np.ndarray:
        return np.broadcast_to(self._u, (*np.shape(self._s(s)), 3)).copy()

    def curvature_vector(self, s: ArrayLike) -> np.ndarray:
        return np.zeros((*np.shape(self._s(s)), 3))


class _Circular(Curve):
    """Shared evaluation of arcs and helices.

    p(phi) = c + r (cos(th) e1 + sin(th) e2) + h phi a with th = th0 + sgn*phi and
    phi = s/k, k = sqrt(r^2 + h^2) the speed |dp/dphi|.
    """

    _c: np.ndarray
    _e1: np.ndarray
    _e2: np.ndarray
    _a: np.ndarray
    _r: float
    _h: float
    _sgn: float
    _th0: float
    _L: float

    @property
    def length(self) -> float:
        return self._L

    def _k(self) -> float:
        return math.hypot(self._r, self._h)

    def _theta(self, s: ArrayLike) -> np.ndarray:
        return (self._th0 + self._sgn * self._s(s) / self._k())[..., None]

    def position(self, s: ArrayLike) -> np.ndarray:
        s = self._s(s)
        th = self._theta(s)
        return (
            self._c
            + self._r * (np.cos(th) * self._e1 + np.sin(th) * self._e2)
            + (self._h / self._k()) * s[..., None] * self._a
        )

    def tangent(self, s: ArrayLike) -> np.ndarray:
        th = self._theta(s)
        rad = -np.sin(th) * self._e1 + np.cos(th) * self._e2
        return (self._sgn * self._r * rad + self._h * self._a) / self._k()

    def curvature_vector(self, s: ArrayLike) -> np.ndarray:
        th = self._theta(s)
        return -(self._r / self._k() ** 2) * (np.cos(th) * self._e1 + np.sin(th) * self._e2)


class Arc(_Circular):
    """Circular arc about the axis ``normal`` through ``center``.

    The arc begins at ``start`` and sweeps ``angle`` [rad] right-handed about ``normal``
    (negative sweeps clockwise; |angle| > 2 pi winds more than once). ``center`` may be any
    point of the axis: the circle's centre is the foot of ``start`` on it.

    Args:
        center: A point of the rotation axis [m].
        normal: Axis direction (normalized here).
        start: First point of the arc [m], off the axis.
        angle: Signed sweep [rad], non-zero.
    """

    def __init__(self, center: ArrayLike, normal: ArrayLike, start: ArrayLike, angle: float):
        self.normal = _unit(normal, "normal")
        self.start = _vec3(start, "start")
        c = _vec3(center, "center")
        self.center = c + ((self.start - c) @ self.normal) * self.normal
        self.angle = float(angle)
        if not math.isfinite(self.angle) or abs(self.angle) < 1e-12:
            raise ValueError(f"angle: must be non-zero and finite, got {angle}; fix: give a sweep")
        rv = self.start - self.center
        self._r = float(np.linalg.norm(rv))
        if self._r < 1e-12:
            raise ValueError("start: lies on the arc axis (radius 0); fix: move start off the axis")
        self._c, self._a, self._h, self._th0 = self.center, self.normal, 0.0, 0.0
        self._e1 = rv / self._r
        self._e2 = np.cross(self.normal, self._e1)
        self._sgn = 1.0 if self.angle > 0 else -1.0
        self._L = self._r * abs(self.angle)

    def __repr__(self) -> str:
        return (
            f"Arc(center={self.center.tolist()}, normal={self.normal.tolist()}, "
            f"start={self.start.tolist()}, angle={self.angle})"
        )

    @property
    def radius(self) -> float:
        """Radius [m]."""
        return self._r


class Helix(_Circular):
    """Circular helix about ``axis`` through ``center``.

    p(phi) = center + radius (cos(th) e1 + sin(th) e2) + pitch * phi/(2 pi) * axis,
    th = start_angle + phi, phi in [0, 2 pi turns]; e1 is ``reference`` orthogonalized
    against the axis (default: the world axis least aligned with it), e2 = axis x e1. The
    sweep is right-handed about ``axis``; a negative pitch descends along it.

    Args:
        center: Point of the axis at the height of the first point [m].
        axis: Helix axis direction (normalized here).
        radius: Radius [m], > 0.
        pitch: Rise along the axis per turn [m]; 0 gives a circle.
        turns: Number of turns, > 0 (fractions allowed).
        start_angle: Angle of the first point from e1 about the axis [rad].
        reference: Direction of angle 0, not parallel to the axis.
    """

    def __init__(
        self,
        center: ArrayLike,
        axis: ArrayLike,
        radius: float,
        pitch: float,
        turns: float,
        start_angle: float = 0.0,
        reference: ArrayLike | None = None,
    ) -> None:
        self.center = _vec3(center, "center")
        self.axis = _unit(axis, "axis")
        if not (math.isfinite(radius) and radius > 0):
            raise ValueError(f"radius: must be > 0, got {radius}; fix: give a positive radius")
        if not math.isfinite(pitch):
            raise ValueError(f"pitch: must be finite, got {pitch}")
        if not (math.isfinite(turns) and turns > 0):
            raise ValueError(f"turns: must be > 0, got {turns}; fix: give a positive count")
        self.radius, self.pitch, self.turns = float(radius), float(pitch), float(turns)
        self.start_angle = float(start_angle)
        if reference is None:
            e1 = _perp_unit(self.axis)
        else:
            ref = _unit(reference, "reference")
            e1 = ref - (ref @ self.axis) * self.axis
            if np.linalg.norm(e1) < 1e-9:
                raise ValueError(
                    "reference: parallel to the axis; fix: give a direction across the axis"
                )
            e1 = e1 / np.linalg.norm(e1)
        self._c, self._a, self._e1 = self.center, self.axis, e1
        self._e2 = np.cross(self.axis, e1)
        self._r, self._h = self.radius, self.pitch / (2.0 * math.pi)
        self._sgn, self._th0 = 1.0, self.start_angle
        self._L = 2.0 * math.pi * self.turns * self._k()

    def __repr__(self) -> str:
        return (
            f"Helix(center={self.center.tolist()}, axis={self.axis.tolist()}, "
            f"radius={self.radius}, pitch={self.pitch}, turns={self.turns}, "
            f"start_angle={self.start_angle})"
        )


class SplineCurve(Curve):
    """C2 cubic spline through waypoints, re-parametrized exactly by arc length.

    The spline is scipy's CubicSpline on the chord-length parameter u (natural end
    conditions, or periodic when ``closed``). s(u) is tabulated at 8 sub-intervals per piece
    by 16-point Gauss-Legendre quadrature; s -> u is inverted by cubic Hermite interpolation
    of that table followed by Newton steps on the quadrature, so |dp/ds| = 1 to rounding.

    ``breakpoints()`` adds the inflection points: where the signed curvature in the
    best-fit plane of the waypoints changes sign (the paper approximates convex and concave
    parts separately).

    Args:
        waypoints: Points [m], shape (n, 3), n >= 3, no two consecutive ones equal.
        closed: Close the loop back to the first waypoint with a periodic spline.
    """

    _N_SUB = 8

    def __init__(self, waypoints: ArrayLike, closed: bool = False) -> None:
        P = np.asarray(waypoints, dtype=float)
        if P.ndim != 2 or P.shape[1] != 3 or P.shape[0] < 3 or not np.all(np.isfinite(P)):
            raise ValueError(
                f"waypoints: expected at least 3 points of 3 finite numbers, got shape "
                f"{P.shape}; fix: give a list of [x, y, z] with >= 3 entries"
            )
        self.waypoints = P.copy()
        self.closed = bool(closed)
        if self.closed:
            if np.linalg.norm(P[-1] - P[0]) <= 1e-12:
                P = P[:-1]
            P = np.vstack([P, P[:1]])
            if P.shape[0] < 4:
                raise ValueError("waypoints: a closed spline needs >= 3 distinct points")
        chords = np.linalg.norm(np.diff(P, axis=0), axis=1)
        if np.any(chords <= 1e-12):
            i = int(np.argmax(chords <= 1e-12))
            raise ValueError(
                f"waypoints[{i + 1}]: repeats waypoint {i}; fix: remove duplicate points"
            )
        u = np.concatenate([[0.0], np.cumsum(chords)])
        cs = CubicSpline(u, P, axis=0, bc_type="periodic" if self.closed else "natural")
        self._x = cs.x  # knots (n_pieces + 1,)
        self._c = np.moveaxis(cs.c, 0, 1)  # (n_pieces, 4, 3), highest power first
        n_pc = self._c.shape[0]
        # |p'(tau)|^2 with p' = A tau^2 + B tau + C, as quartic coefficients (highest first).
        A, B, C = 3.0 * self._c[:, 0], 2.0 * self._c[:, 1], self._c[:, 2]
        AA, AB, AC, BB, BC, CC = (
            np.einsum("ij,ij->i", a, b) for a, b in ((A, A), (A, B), (A, C), (B, B), (B, C), (C, C))
        )
        self._q = np.stack([AA, 2 * AB, BB + 2 * AC, 2 * BC, CC], axis=-1)
        # Sub-interval table for s(u).
        frac = np.arange(self._N_SUB) / self._N_SUB
        h = np.diff(self._x)
        U = (self._x[:-1, None] + h[:, None] * frac).ravel()
        self._U = np.concatenate([U, self._x[-1:]])
        self._sub_piece = np.repeat(np.arange(n_pc), self._N_SUB)
        seg = self._integrate(self._sub_piece, self._U[:-1], self._U[1:])
        self._S = np.concatenate([[0.0], np.cumsum(seg)])
        self._L = float(self._S[-1])
        piece_end = np.append(self._sub_piece, n_pc - 1)
        self._G = self._speed(piece_end, self._U)
        if np.any(self._G < 1e-9):
            raise ValueError("waypoints: the spline has a cusp (zero speed); fix: move waypoints")
        self._cache: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self._breaks = _merge([0.0, self._L, *self._inflections()], self._L)

    def __repr__(self) -> str:
        return f"SplineCurve(waypoints=<{len(self.waypoints)} points>, closed={self.closed})"

    @property
    def length(self) -> float:
        return self._L

    @property
    def waypoint_s(self) -> np.ndarray:
        """Arc lengths [m] of the spline knots (the waypoints, plus the closing one)."""
        return self._S[:: self._N_SUB].copy()

    # Local polynomial of piece i in tau = u - x_i: p = c0 tau^3 + c1 tau^2 + c2 tau + c3.
    def _p(self, i: np.ndarray, u: np.ndarray) -> np.ndarray:
        c, t = self._c[i], (u - self._x[i])[..., None]
        return ((c[..., 0, :] * t + c[..., 1, :]) * t + c[..., 2, :]) * t + c[..., 3, :]

    def _d1(self, i: np.ndarray, u: np.ndarray) -> np.ndarray:
        c, t = self._c[i], (u - self._x[i])[..., None]
        return (3.0 * c[..., 0, :] * t + 2.0 * c[..., 1, :]) * t + c[..., 2, :]

    def _d2(self, i: np.ndarray, u: np.ndarray) -> np.ndarray:
        c, t = self._c[i], (u - self._x[i])[..., None]
        return 6.0 * c[..., 0, :] * t + 2.0 * c[..., 1, :]

    def _speed(self, i: np.ndarray, u: np.ndarray) -> np.ndarray:
        """|dp/du| from the quartic |p'|^2 of piece i (scalar Horner: 3x cheaper than norms)."""
        q, t = self._q[i], u - self._x[i]
        return np.sqrt(
            np.maximum(
                (((q[..., 0] * t + q[..., 1]) * t + q[..., 2]) * t + q[..., 3]) * t + q[..., 4], 0.0
            )
        )

    def _integrate(self, i: np.ndarray, ua: np.ndarray, ub: np.ndarray) -> np.ndarray:
        """Arc length from ua to ub within piece i (Gauss-Legendre, 16 points)."""
        half = 0.5 * (ub - ua)
        nodes = (0.5 * (ua + ub))[..., None] + half[..., None] * _GL_X
        return half * (self._speed(i[..., None], nodes) @ _GL_W)

    def _u_of_s(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Spline parameter u and piece index for arc lengths s (1-D)."""
        cache = self._cache
        if cache is not None and cache[0].shape == s.shape and np.array_equal(cache[0], s):
            return cache[1], cache[2]
        n = self._U.size - 1
        j = np.clip(np.searchsorted(self._S, s, side="right") - 1, 0, n - 1)
        s0, s1 = self._S[j], self._S[j + 1]
        u0, u1 = self._U[j], self._U[j + 1]
        ds = s1 - s0
        # Cubic Hermite guess of u(s) with slopes du/ds = 1/|p'(u)| at the table nodes.
        t = (s - s0) / ds
        m0, m1 = ds / self._G[j], ds / self._G[j + 1]
        t2, t3 = t * t, t * t * t
        u = (
            (2 * t3 - 3 * t2 + 1) * u0
            + (t3 - 2 * t2 + t) * m0
            + (-2 * t3 + 3 * t2) * u1
            + (t3 - t2) * m1
        )
        u = np.clip(u, u0, u1)
        piece = self._sub_piece[j]
        # Newton converges quadratically: once |r| < 1e-9 m the update leaves ~r^2 * curvature.
        tol = 1e-9 * max(self._L, 1.0)
        for _ in range(8):
            r = s0 + self._integrate(piece, u0, u) - s
            u = np.clip(u - r / self._speed(piece, u), u0, u1)
            if np.max(np.abs(r), initial=0.0) < tol:
                break
        self._cache = (s.copy(), u, piece)
        return u, piece

    def _s_of_u(self, u: np.ndarray) -> np.ndarray:
        j = np.clip(np.searchsorted(self._U, u, side="right") - 1, 0, self._U.size - 2)
        return self._S[j] + self._integrate(self._sub_piece[j], self._U[j], u)

    def _eval(self, s: ArrayLike, order: int) -> np.ndarray:
        s = self._s(s)
        u, i = self._u_of_s(s.ravel())
        if order == 0:
            out = self._p(i, u)
        else:
            d1 = self._d1(i, u)
            g = np.linalg.norm(d1, axis=-1, keepdims=True)
            t = d1 / g
            if order == 1:
                out = t
            else:
                d2 = self._d2(i, u)
                out = (d2 - _dot(d2, t) * t) / g**2
        return out.reshape(*s.shape, 3)

    def position(self, s: ArrayLike) -> np.ndarray:
        return self._eval(s, 0)

    def tangent(self, s: ArrayLike) -> np.ndarray:
        return self._eval(s, 1)

    def curvature_vector(self, s: ArrayLike) -> np.ndarray:
        return self._eval(s, 2)

    def breakpoints(self) -> np.ndarray:
        return self._breaks.copy()

    def _signed_curvature(self, n: np.ndarray, u: np.ndarray) -> np.ndarray:
        i = np.clip(np.searchsorted(self._x, u, side="right") - 1, 0, self._c.shape[0] - 1)
        d1, d2 = self._d1(i, u), self._d2(i, u)
        return (_cross(d1, d2) @ n) / np.linalg.norm(d1, axis=-1) ** 3

    def _inflections(self) -> list[float]:
        """Arc lengths where the signed curvature in the best-fit plane changes sign."""
        P = self.waypoints
        sv, vt = np.linalg.svd(P - P.mean(axis=0))[1:]
        if sv[1] <= 1e-12 * sv[0]:
            return []  # collinear waypoints: a straight line has no inflection
        n = vt[2]
        grid = np.linspace(self._x[0], self._x[-1], 16 * self._c.shape[0] + 1)
        kscale = np.max(np.abs(self._signed_curvature(n, grid)))
        if kscale * self._L < 1e-9:
            return []
        roots: list[float] = []
        for i, h in enumerate(np.diff(self._x)):
            a, b, c = self._c[i, 0], self._c[i, 1], self._c[i, 2]
            # n . (p' x p'') of a cubic is the quadratic below in tau = u - x_i.
            coef = [-6.0 * n @ np.cross(a, b), 6.0 * n @ np.cross(c, a), 2.0 * n @ np.cross(c, b)]
            if max(abs(x) for x in coef) == 0.0:
                continue
            for r in np.roots(np.trim_zeros(coef, "f")):
                if abs(r.imag) <= 1e-12 * h and -1e-9 * h <= r.real <= h * (1 + 1e-9):
                    roots.append(self._x[i] + min(max(r.real, 0.0), h))
        span = self._x[-1] - self._x[0]
        keep: list[float] = []
        for u in sorted(roots):
            if u - self._x[0] < 1e-6 * span or self._x[-1] - u < 1e-6 * span:
                continue  # the ends are breakpoints anyway (natural ends have zero curvature)
            if keep and u - keep[-1] < 1e-9 * span:
                continue
            d = 1e-4 * span / self._c.shape[0]
            k_lo, k_hi = self._signed_curvature(n, np.array([u - d, u + d]))
            if k_lo * k_hi < 0 and min(abs(k_lo), abs(k_hi)) > 1e-9 * kscale:
                keep.append(u)
        return [float(s) for s in self._s_of_u(np.array(keep))] if keep else []


class Composite(Curve):
    """Concatenation of curves; consecutive ones must meet within 1e-9 m.

    Tangent discontinuities (corners) are accepted; the joins are breakpoints, and at a join
    the later curve is evaluated (the earlier one at s = L).

    Args:
        curves: Curves in traversal order, at least one.
    """

    def __init__(self, curves: Sequence[Curve]) -> None:
        self.curves = tuple(curves)
        if not self.curves:
            raise ValueError("segments: empty; fix: give at least one curve")
        for i in range(1, len(self.curves)):
            a = self.curves[i - 1].position(self.curves[i - 1].length)
            b = self.curves[i].position(0.0)
            gap = float(np.linalg.norm(b - a))
            if gap > 1e-9:
                raise ValueError(
                    f"segments[{i}]: starts {gap:.6g} m from the end of segments[{i - 1}] "
                    f"(position continuity within 1e-9 m is required); fix: start it at "
                    f"{np.round(a, 12).tolist()}"
                )
        self._off = np.concatenate([[0.0], np.cumsum([c.length for c in self.curves])])
        self._L = float(self._off[-1])
        bps = [self._off]
        bps += [c.breakpoints() + o for c, o in zip(self.curves, self._off[:-1], strict=True)]
        self._breaks = _merge(np.concatenate(bps), self._L)

    def __repr__(self) -> str:
        return f"Composite({list(self.curves)!r})"

    @property
    def length(self) -> float:
        return self._L

    @property
    def joins(self) -> np.ndarray:
        """Arc lengths [m] of the internal joins."""
        return self._off[1:-1].copy()

    def _eval(self, s: ArrayLike, method: str) -> np.ndarray:
        s = self._s(s)
        flat = s.ravel()
        k = np.clip(np.searchsorted(self._off, flat, side="right") - 1, 0, len(self.curves) - 1)
        out = np.empty((flat.size, 3))
        for i, c in enumerate(self.curves):
            m = k == i
            if np.any(m):
                local = np.clip(flat[m] - self._off[i], 0.0, c.length)
                out[m] = getattr(c, method)(local)
        return out.reshape(*s.shape, 3)

    def position(self, s: ArrayLike) -> np.ndarray:
        return self._eval(s, "position")

    def tangent(self, s: ArrayLike) -> np.ndarray:
        return self._eval(s, "tangent")

    def curvature_vector(self, s: ArrayLike) -> np.ndarray:
        return self._eval(s, "curvature_vector")

    def breakpoints(self) -> np.ndarray:
        return self._breaks.copy()


# --------------------------------------------------------------------------- orientation


class OrientationLaw(ABC):
    """Tool orientation R(s) along a curve, world frame."""

    @abstractmethod
    def rotation(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        """Rotation matrices R(s), shape s.shape + (3, 3)."""

    def omega_s(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        """World angular velocity per unit arc length [rad/m]: dR/ds = skew(omega_s) R.

        Default: second-order finite differences of so3_log, centred inside each interval
        between breakpoints and one-sided next to them (so no stencil straddles a corner),
        with step h = min(1e-5 L, interval / 4); the error is of order h^2 |d2 omega/ds2|.
        """
        s = curve._s(s)
        flat = s.ravel()
        L = curve.length
        br = _merge(np.concatenate([curve.breakpoints(), self.breakpoints(curve)]), L)
        j = np.clip(np.searchsorted(br, flat, side="right") - 1, 0, br.size - 2)
        a, b = br[j], br[j + 1]
        h = np.minimum(1e-5 * L, 0.25 * (b - a))
        fwd = flat - h < a
        bwd = ~fwd & (flat + h > b)
        cen = ~fwd & ~bwd
        out = np.empty((flat.size, 3))

        def log_rel(sa: np.ndarray, sb: np.ndarray) -> np.ndarray:
            Ra = self.rotation(np.clip(sa, 0.0, L), curve)
            Rb = self.rotation(np.clip(sb, 0.0, L), curve)
            return so3_log(Ra @ np.swapaxes(Rb, -1, -2))

        if np.any(cen):
            x, hh = flat[cen], h[cen, None]
            out[cen] = log_rel(x + hh[:, 0], x - hh[:, 0]) / (2.0 * hh)
        for mask, sign in ((fwd, 1.0), (bwd, -1.0)):
            if np.any(mask):
                x, hh = flat[mask], h[mask]
                # log(R(s+d) R(s)^T) = d w + d^2 w'/2 + O(d^3): eliminate the d^2 term.
                x1 = log_rel(x + sign * hh, x)
                x2 = log_rel(x + 2 * sign * hh, x)
                out[mask] = sign * (4.0 * x1 - x2) / (2.0 * hh[:, None])
        return out.reshape(*s.shape, 3)

    def breakpoints(self, curve: Curve) -> np.ndarray:
        """Arc lengths [m] where omega_s jumps (e.g. slerp keys); empty by default."""
        return np.empty(0)


class FixedOrientation(OrientationLaw):
    """Constant orientation.

    Args:
        quat: Unit quaternion (w, x, y, z) (normalized here).
    """

    def __init__(self, quat: ArrayLike) -> None:
        q = np.asarray(quat, dtype=float)
        if q.shape != (4,) or not np.all(np.isfinite(q)):
            raise ValueError(f"quat: expected 4 finite numbers (w, x, y, z), got {quat!r}")
        self.quat = quat_normalize(q)
        self._R = quat_to_mat(self.quat)

    def __repr__(self) -> str:
        return f"FixedOrientation(quat={self.quat.tolist()})"

    def rotation(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        return np.broadcast_to(self._R, (*np.shape(curve._s(s)), 3, 3)).copy()

    def omega_s(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        return np.zeros((*np.shape(curve._s(s)), 3))


class EulerOrientation(OrientationLaw):
    """Euler angles that are polynomials in the normalized arc length x = s/L.

    angles(x) = sum_k coefficients[k] * x^k [rad]; by default the linear law from ``start``
    to ``end``. omega_s is analytic: for R = R_a(a_i) R_b(a_j) R_c(a_k),
    omega = a_i' e_a + a_j' R_a e_b + a_k' R_a R_b e_c.

    Args:
        start: Angles at s = 0 [rad], shape (3,).
        end: Angles at s = L [rad], shape (3,).
        convention: 'zyz' (default), 'xyz' or 'zyx', see ``rotations.euler_to_mat``.
        coefficients: Instead of start/end, shape (K, 3): row k multiplies (s/L)^k [rad].
    """

    def __init__(
        self,
        start: ArrayLike | None = None,
        end: ArrayLike | None = None,
        convention: str = "zyz",
        coefficients: ArrayLike | None = None,
    ) -> None:
        self._seq = euler_sequence(convention)
        self.convention = convention
        if coefficients is not None:
            if start is not None or end is not None:
                raise ValueError(
                    "coefficients: given together with start/end; fix: give one of the two"
                )
            C = np.asarray(coefficients, dtype=float)
            if C.ndim != 2 or C.shape[1] != 3 or C.shape[0] < 1 or not np.all(np.isfinite(C)):
                raise ValueError(
                    f"coefficients: expected shape (K, 3) of finite numbers, got {C.shape}; "
                    "fix: one row of 3 angles per power of s/L"
                )
        else:
            if start is None or end is None:
                raise ValueError("start/end: both required; fix: give start and end angles")
            a0, a1 = _vec3(start, "start"), _vec3(end, "end")
            C = np.stack([a0, a1 - a0])
        self.coefficients = C

    def __repr__(self) -> str:
        return (
            f"EulerOrientation(convention={self.convention!r}, "
            f"coefficients={self.coefficients.tolist()})"
        )

    def _angles(self, s: np.ndarray, L: float) -> tuple[np.ndarray, np.ndarray]:
        x = (s / L)[..., None]
        C = self.coefficients
        ang = np.zeros((*s.shape, 3))
        rate = np.zeros((*s.shape, 3))
        for k in range(C.shape[0] - 1, -1, -1):  # Horner for value and derivative
            rate = rate * x + ang
            ang = ang * x + C[k]
        return ang, rate / L

    def rotation(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        ang, _ = self._angles(curve._s(s), curve.length)
        return euler_to_mat(ang, self.convention)

    def omega_s(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        ang, rate = self._angles(curve._s(s), curve.length)
        R = np.broadcast_to(np.eye(3), (*ang.shape[:-1], 3, 3))
        omega = np.zeros(ang.shape)
        for axis, idx in self._seq:
            omega = omega + rate[..., idx, None] * R[..., :, axis]
            R = R @ _ELEMENTARY[axis](ang[..., idx])
        return omega


class SlerpOrientation(OrientationLaw):
    """Piecewise slerp between key orientations placed at fractions of the length.

    Between keys the angular velocity is constant in the world frame:
    omega_s = R_k log(R_k^T R_k+1) / ((f_k+1 - f_k) L); it jumps at the internal keys, which
    are therefore breakpoints. At a key the later segment is used.

    Args:
        keys: (fraction of L, quaternion (w, x, y, z)) pairs, fractions strictly
            increasing from 0.0 to 1.0, at least two keys.
    """

    def __init__(self, keys: Sequence[tuple[float, ArrayLike]]) -> None:
        if len(keys) < 2:
            raise ValueError("keys: need at least two keys (at 0 and at 1); fix: add keys")
        f = np.array([float(k[0]) for k in keys])
        if f[0] != 0.0 or f[-1] != 1.0 or np.any(np.diff(f) <= 0.0):
            raise ValueError(
                f"keys: fractions must increase strictly from 0 to 1, got {f.tolist()}; "
                "fix: sort the keys and start at 0.0, end at 1.0"
            )
        Q = np.array([np.asarray(k[1], dtype=float) for k in keys])
        if Q.shape[1:] != (4,) or not np.all(np.isfinite(Q)):
            raise ValueError("keys: each quaternion needs 4 finite numbers (w, x, y, z)")
        self.fractions, self.quats = f, quat_normalize(Q)
        R = quat_to_mat(self.quats)
        phi = so3_log(np.swapaxes(R[:-1], -1, -2) @ R[1:])  # body-frame relative rotations
        self._w = np.einsum("kij,kj->ki", R[:-1], phi) / np.diff(f)[:, None]  # world, per s/L

    def __repr__(self) -> str:
        keys = list(zip(self.fractions.tolist(), self.quats.tolist(), strict=True))
        return f"SlerpOrientation(keys={keys})"

    def _segment(self, s: np.ndarray, L: float) -> tuple[np.ndarray, np.ndarray]:
        x = s / L
        # s at a key (a node, from breakpoints()) must use the later segment: snap x onto
        # a key fraction it misses by rounding (e.g. 3.0 * 0.7 / 3.0 < 0.7).
        near = np.abs(x[..., None] - self.fractions) <= 8 * np.finfo(float).eps
        x = np.where(near.any(axis=-1), self.fractions[np.argmax(near, axis=-1)], x)
        k = np.clip(np.searchsorted(self.fractions, x, side="right") - 1, 0, len(self._w) - 1)
        return k, (x - self.fractions[k]) / (self.fractions[k + 1] - self.fractions[k])

    def rotation(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        k, t = self._segment(curve._s(s), curve.length)
        return quat_to_mat(slerp(self.quats[k], self.quats[k + 1], t))

    def omega_s(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        k, _ = self._segment(curve._s(s), curve.length)
        return self._w[k] / curve.length

    def breakpoints(self, curve: Curve) -> np.ndarray:
        return self.fractions[1:-1] * curve.length


class TangentOrientation(OrientationLaw):
    """Tool frame that follows the curve, e.g. a welding torch along a seam.

    Base frame: x = tangent, z = -n (approach axis pointing into the work), y = z x x,
    where n is ``reference_normal`` (the work surface's outward normal) orthogonalized
    against the tangent, or, with ``use_frenet``, the Frenet principal normal (pointing to
    the centre of curvature, so z points away from it; add tilt = pi to aim at the centre).
    Then R = R_base Rx(tilt) Ry(travel): the work angle ``tilt`` about the seam (x), then
    the travel/push angle ``travel`` about the new y.

    omega_s is analytic with a reference normal (omega = 1/2 sum_i e_i x de_i/ds over the
    frame axes e_i); with Frenet it needs the torsion, so finite differences are used.

    Args:
        reference_normal: Outward normal of the work surface, not parallel to the tangent.
        tilt: Work angle [rad] about the tool x axis.
        travel: Travel angle [rad] about the tool y axis.
        use_frenet: Use the principal normal instead; the curvature must not vanish.
    """

    def __init__(
        self,
        reference_normal: ArrayLike = (0.0, 0.0, 1.0),
        tilt: float = 0.0,
        travel: float = 0.0,
        use_frenet: bool = False,
    ) -> None:
        self.reference_normal = _unit(reference_normal, "reference_normal")
        self.tilt, self.travel, self.use_frenet = float(tilt), float(travel), bool(use_frenet)
        if not (math.isfinite(self.tilt) and math.isfinite(self.travel)):
            raise ValueError("tilt/travel: must be finite angles [rad]")
        self._C = rot_x(self.tilt) @ rot_y(self.travel)

    def __repr__(self) -> str:
        return (
            f"TangentOrientation(reference_normal={self.reference_normal.tolist()}, "
            f"tilt={self.tilt}, travel={self.travel}, use_frenet={self.use_frenet})"
        )

    def _normal(self, s: np.ndarray, t: np.ndarray, curve: Curve) -> tuple[np.ndarray, ...]:
        if self.use_frenet:
            m = curve.curvature_vector(s)
            what, fix = "curvature vanishes", "use a reference_normal instead of use_frenet"
        else:
            m = self.reference_normal - _dot(t, self.reference_normal) * t
            what, fix = "reference_normal is parallel to the tangent", "choose another normal"
        mn = np.linalg.norm(m, axis=-1, keepdims=True)
        bad = mn[..., 0] < 1e-9
        if np.any(bad):
            raise ValueError(
                f"orientation: {what} at s = {float(np.asarray(s)[bad].ravel()[0]):.6g} m, "
                f"so the tool frame is undefined; fix: {fix}"
            )
        return m, mn

    def _frame(self, s: np.ndarray, curve: Curve) -> tuple[np.ndarray, ...]:
        t = curve.tangent(s)
        m, mn = self._normal(s, t, curve)
        z = -m / mn
        return t, _cross(z, t), z, m, mn

    def rotation(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        s = curve._s(s)
        x, y, z, _, _ = self._frame(s, curve)
        return np.stack([x, y, z], axis=-1) @ self._C

    def omega_s(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        if self.use_frenet:
            return super().omega_s(s, curve)
        s = curve._s(s)
        x, y, z, m, mn = self._frame(s, curve)
        k = curve.curvature_vector(s)  # dx/ds
        r = self.reference_normal
        dm = -_dot(k, r) * x - _dot(x, r) * k  # d/ds of r - (r.t) t
        nh = m / mn
        dz = -(dm - _dot(nh, dm) * nh) / mn
        dy = _cross(dz, x) + _cross(z, k)
        # The constant body offset R_base -> R_base C leaves the world angular velocity as is.
        return 0.5 * (_cross(x, k) + _cross(y, dy) + _cross(z, dz))


# --------------------------------------------------------------------------------- path


@dataclass(frozen=True)
class Path:
    """A 6-D tool path X_d(s): a curve and an orientation law, world frame.

    Attributes:
        curve: Position curve, arc-length parametrized.
        orientation: Orientation law.
        speed_law: Default speed law for ``twist``; None means ConstantSpeed(speed=1.0),
            the paper's s(t) = t.

    Calls with a scalar s are memoized (position, rotation, pose, dpose_ds), since the
    trajectory approximation asks for the same node s for every GA candidate; the results
    are returned as copies.
    """

    curve: Curve
    orientation: OrientationLaw
    speed_law: SpeedLaw | None = None
    _memo: dict[tuple[str, float], Any] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )

    _MEMO_SIZE = 16384

    def __post_init__(self) -> None:
        # Fail at load time, not in the middle of a GA run, if the frame is undefined.
        s = _merge(
            np.concatenate([np.linspace(0.0, self.length, 257), self.breakpoints()]), self.length
        )
        self.orientation.rotation(s, self.curve)

    def _scalar(self, name: str, s: ArrayLike, fn: Callable[[ArrayLike], Any]) -> Any:
        """Memoizes scalar-s calls: a GA asks for the same node s for every candidate."""
        if np.ndim(s) != 0:
            return fn(s)
        key = (name, float(s))
        hit = self._memo.get(key)
        if hit is None:
            if len(self._memo) >= self._MEMO_SIZE:
                self._memo.clear()
            hit = fn(s)
            self._memo[key] = hit
        # Copies, so that callers may modify the results in place.
        return tuple(a.copy() for a in hit) if isinstance(hit, tuple) else hit.copy()

    @property
    def length(self) -> float:
        """Arc length L [m]."""
        return self.curve.length

    def position(self, s: ArrayLike) -> np.ndarray:
        """Tool positions [m], shape s.shape + (3,)."""
        return self._scalar("p", s, self.curve.position)

    def rotation(self, s: ArrayLike) -> np.ndarray:
        """Tool rotation matrices (tool axes in world), shape s.shape + (3, 3)."""
        return self._scalar("R", s, lambda x: self.orientation.rotation(x, self.curve))

    def pose(self, s: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Positions [m] (..., 3) and quaternions (w, x, y, z) with w >= 0 (..., 4)."""
        return self._scalar(
            "pose",
            s,
            lambda x: (
                self.curve.position(x),
                mat_to_quat(self.orientation.rotation(x, self.curve)),
            ),
        )

    def transform(self, s: ArrayLike) -> np.ndarray:
        """Homogeneous transforms tool -> world, shape s.shape + (4, 4)."""
        p, R = self.position(s), self.rotation(s)
        T = np.zeros((*p.shape[:-1], 4, 4))
        T[..., :3, :3], T[..., :3, 3], T[..., 3, 3] = R, p, 1.0
        return T

    def dpose_ds(self, s: ArrayLike) -> np.ndarray:
        """[dp/ds; omega_s] [1, rad/m], world frame, shape s.shape + (6,)."""
        return self._scalar(
            "d",
            s,
            lambda x: np.concatenate(
                [self.curve.tangent(x), self.orientation.omega_s(x, self.curve)], axis=-1
            ),
        )

    def _law(self, speed_law: SpeedLaw | None) -> SpeedLaw:
        if speed_law is not None:
            return speed_law
        return self.speed_law if self.speed_law is not None else ConstantSpeed(speed=1.0)

    def twist(self, s: ArrayLike, speed_law: SpeedLaw | None = None) -> np.ndarray:
        """Desired twist sdot * [dp/ds; omega_s] [m/s, rad/s], world frame, (..., 6).

        Args:
            s: Arc lengths [m].
            speed_law: Overrides ``self.speed_law`` (default ConstantSpeed(speed=1.0)).
        """
        sdot = np.asarray(self._law(speed_law).speed(s, self.length))
        return sdot[..., None] * self.dpose_ds(s)

    def duration(self, speed_law: SpeedLaw | None = None) -> float:
        """Traversal time [s] under ``speed_law`` (or the default, as in ``twist``)."""
        return self._law(speed_law).duration(self.length)

    def breakpoints(self) -> np.ndarray:
        """Sorted s [m]: 0, L, curve joins and inflections, orientation key points."""
        return _merge(
            np.concatenate([self.curve.breakpoints(), self.orientation.breakpoints(self.curve)]),
            self.length,
        )


# --------------------------------------------------------------------------- from dict

_LEN_UNITS = (("", 1.0, "m"), ("_mm", 1e-3, "mm"))
_ANG_UNITS = (("", 1.0, "rad"), ("_deg", math.pi / 180.0, "deg"))


class _Reader:
    """Reads one mapping of a scene file, tracking which keys were used."""

    def __init__(self, d: Any, where: str, example: str) -> None:
        if not isinstance(d, Mapping):
            raise ValueError(
                f"{where}: expected a mapping, got {type(d).__name__}; fix: write e.g. {example}"
            )
        self.d, self.where, self.used = d, where, {"type"}

    def err(self, key: str, problem: str, fix: str) -> ValueError:
        return ValueError(f"{self.where}.{key}: {problem}; fix: {fix}")

    def _pick(self, base: str, units: tuple, required: bool) -> tuple[str | None, float]:
        names = [(base + sfx, scale, unit) for sfx, scale, unit in units]
        self.used.update(n for n, _, _ in names)
        present = [(n, sc) for n, sc, _ in names if n in self.d]
        spell = " or ".join(f"'{n}' [{u}]" if u else f"'{n}'" for n, _, u in names)
        if len(present) > 1:
            raise self.err(base, f"given as both {spell}", "keep only one of them")
        if not present:
            if required:
                raise self.err(base, "missing", f"add {spell}")
            return None, 1.0
        return present[0]

    def raw(
        self, key: str, units: tuple = (("", 1.0, ""),), required: bool = True
    ) -> tuple[Any, str | None, float]:
        name, scale = self._pick(key, units, required)
        return (None, None, 1.0) if name is None else (self.d[name], name, scale)

    def number(
        self,
        key: str,
        units: tuple = (("", 1.0, ""),),
        required: bool = True,
        default: float | None = None,
    ) -> float | None:
        v, name, scale = self.raw(key, units, required)
        if name is None:
            return default
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise self.err(name, f"expected a finite number, got {v!r}", "give a number")
        return float(v) * scale

    def array(
        self, key: str, units: tuple = (("", 1.0, ""),), shape: tuple = (3,), required: bool = True
    ) -> np.ndarray | None:
        v, name, scale = self.raw(key, units, required)
        if name is None:
            return None
        want = {(3,): "[x, y, z]", (4,): "[w, x, y, z]", (-1, 3): "a list of [x, y, z]"}
        hint = want.get(shape, f"an array of shape {shape}")
        try:
            a = np.asarray(v, dtype=float)
        except (TypeError, ValueError):
            raise self.err(name, f"expected numbers, got {v!r}", f"give {hint}") from None
        ok = a.ndim == len(shape) and all(
            w in (-1, n) for w, n in zip(shape, a.shape, strict=False)
        )
        if not ok or not np.all(np.isfinite(a)):
            raise self.err(name, f"expected {hint} of finite numbers, got {v!r}", f"give {hint}")
        return a * scale

    def boolean(self, key: str, default: bool) -> bool:
        self.used.add(key)
        v = self.d.get(key, default)
        if not isinstance(v, bool):
            raise self.err(key, f"expected true or false, got {v!r}", "write true or false")
        return v

    def choice(self, key: str, choices: Sequence[str], default: str | None = None) -> str:
        self.used.add(key)
        v = self.d.get(key, default)
        if v not in choices:
            what = "missing" if v is None else f"unknown value {v!r}"
            raise self.err(key, what, f"use one of {', '.join(choices)}")
        return v

    def sub(self, key: str) -> Any:
        self.used.add(key)
        if key not in self.d:
            raise self.err(key, "missing", f"add '{key}'")
        return self.d[key]

    def finish(self) -> None:
        for key in self.d:
            if key not in self.used:
                close = difflib.get_close_matches(str(key), sorted(self.used), n=1)
                hint = f"did you mean '{close[0]}'?" if close else "remove it"
                raise self.err(
                    str(key), "unknown key", f"{hint} (valid keys: {', '.join(sorted(self.used))})"
                )


def _build(where: str, fn: Any, *args: Any, **kwargs: Any) -> Any:
    # Constructor messages start with the parameter name: prefix the dotted location.
    try:
        return fn(*args, **kwargs)
    except ValueError as e:
        raise ValueError(f"{where}.{e}") from None


_CURVE_TYPES = ("line", "arc", "helix", "spline", "composite")


def _curve_from_dict(d: Any, where: str) -> Curve:
    r = _Reader(d, where, "{type: line, start: [0, 0, 0], end: [0.5, 0, 0]}")
    kind = r.choice("type", _CURVE_TYPES)
    if kind == "line":
        args = (r.array("start", _LEN_UNITS), r.array("end", _LEN_UNITS))
        r.finish()
        return _build(where, Line, *args)
    if kind == "arc":
        kw = {
            "center": r.array("center", _LEN_UNITS),
            "normal": r.array("normal"),
            "start": r.array("start", _LEN_UNITS),
            "angle": r.number("angle", _ANG_UNITS),
        }
        r.finish()
        return _build(where, Arc, **kw)
    if kind == "helix":
        kw = {
            "center": r.array("center", _LEN_UNITS),
            "axis": r.array("axis"),
            "radius": r.number("radius", _LEN_UNITS),
            "pitch": r.number("pitch", _LEN_UNITS),
            "turns": r.number("turns"),
            "start_angle": r.number("start_angle", _ANG_UNITS, required=False, default=0.0),
            "reference": r.array("reference", required=False),
        }
        r.finish()
        return _build(where, Helix, **kw)
    if kind == "spline":
        pts = r.array("waypoints", _LEN_UNITS, shape=(-1, 3))
        closed = r.boolean("closed", False)
        r.finish()
        return _build(where, SplineCurve, pts, closed=closed)
    segs = r.sub("segments")
    r.finish()
    if not isinstance(segs, Sequence) or isinstance(segs, str) or not segs:
        raise r.err(
            "segments",
            f"expected a non-empty list of curves, got {segs!r}",
            "give a list such as [{type: line, ...}, {type: arc, ...}]",
        )
    curves = [_curve_from_dict(c, f"{where}.segments[{i}]") for i, c in enumerate(segs)]
    return _build(where, Composite, curves)


_ORIENT_TYPES = ("fixed", "euler", "slerp", "tangent")


def _rotation_spec(r: _Reader, convention: str, required: bool = True) -> np.ndarray | None:
    """A quaternion from exactly one of quat / euler / euler_deg (+ convention)."""
    q = r.array("quat", shape=(4,), required=False)
    e = r.array("euler", _ANG_UNITS, required=False)
    given = [k for k, v in (("quat", q), ("euler", e)) if v is not None]
    if len(given) > 1:
        raise r.err("quat", "given together with euler angles", "keep only one of them")
    if not given:
        if required:
            raise r.err(
                "quat",
                "missing orientation",
                "add 'quat: [w, x, y, z]' or 'euler_deg: [a, b, c]' (or 'euler' [rad])",
            )
        return None
    if q is not None:
        if np.linalg.norm(q) < 1e-12:
            raise r.err("quat", "zero quaternion", "give a unit quaternion [w, x, y, z]")
        return q / np.linalg.norm(q)
    return mat_to_quat(euler_to_mat(e, convention))


def _orientation_from_dict(d: Any, where: str) -> OrientationLaw:
    r = _Reader(d, where, "{type: fixed, quat: [1, 0, 0, 0]}")
    kind = r.choice("type", _ORIENT_TYPES)
    if kind == "fixed":
        conv = r.choice("convention", EULER_CONVENTIONS, "zyz")
        q = _rotation_spec(r, conv)
        r.finish()
        return FixedOrientation(q)
    if kind == "euler":
        conv = r.choice("convention", EULER_CONVENTIONS, "zyz")
        C = r.array("coefficients", _ANG_UNITS, shape=(-1, 3), required=False)
        a0 = r.array("start", _ANG_UNITS, required=C is None)
        a1 = r.array("end", _ANG_UNITS, required=C is None)
        if C is not None and (a0 is not None or a1 is not None):
            raise r.err(
                "coefficients",
                "given together with start/end",
                "give either start and end, or coefficients",
            )
        if C is not None and C.shape[0] == 0:
            raise r.err("coefficients", "empty", "give at least one row of 3 angles")
        r.finish()
        return _build(where, EulerOrientation, a0, a1, conv, C)
    if kind == "slerp":
        conv = r.choice("convention", EULER_CONVENTIONS, "zyz")
        keys = r.sub("keys")
        r.finish()
        if not isinstance(keys, Sequence) or isinstance(keys, str) or len(keys) < 2:
            raise r.err(
                "keys",
                f"expected a list of at least 2 keys, got {keys!r}",
                "give e.g. [{at: 0.0, quat: [1,0,0,0]}, {at: 1.0, euler_deg: [0,90,0]}]",
            )
        parsed = []
        for i, kd in enumerate(keys):
            kr = _Reader(kd, f"{where}.keys[{i}]", "{at: 0.0, quat: [1, 0, 0, 0]}")
            kconv = kr.choice("convention", EULER_CONVENTIONS, conv)
            at = kr.number("at")
            q = _rotation_spec(kr, kconv)
            kr.finish()
            if not 0.0 <= at <= 1.0:
                raise kr.err(
                    "at",
                    f"must lie in [0, 1] (a fraction of the length), got {at}",
                    "give the key's position as a fraction of the path length",
                )
            parsed.append((at, q))
        fr = [a for a, _ in parsed]
        if fr[0] != 0.0 or fr[-1] != 1.0:
            bad = 0 if fr[0] != 0.0 else len(fr) - 1
            raise ValueError(
                f"{where}.keys[{bad}].at: the first key must be at 0.0 and the last "
                f"at 1.0, got {fr}; fix: add or move keys to the path ends"
            )
        for i in range(1, len(fr)):
            if fr[i] <= fr[i - 1]:
                raise ValueError(
                    f"{where}.keys[{i}].at: {fr[i]} does not increase over "
                    f"{fr[i - 1]}; fix: sort the keys by 'at', without repeats"
                )
        return SlerpOrientation(parsed)
    ref = r.array("reference_normal", required=False)
    tilt = r.number("tilt", _ANG_UNITS, required=False, default=0.0)
    travel = r.number("travel", _ANG_UNITS, required=False, default=0.0)
    frenet = r.boolean("use_frenet", False)
    r.finish()
    ref = (0.0, 0.0, 1.0) if ref is None else ref
    return _build(where, TangentOrientation, ref, tilt, travel, frenet)


def path_from_dict(
    d: Mapping[str, Any], where: str = "path", speed_law: SpeedLaw | None = None
) -> Path:
    """Builds a :class:`Path` from a scene-file mapping (schema in the module docstring).

    Args:
        d: Mapping with ``curve``, ``orientation`` and optionally ``speed_law``.
        where: Dotted name of the mapping in the scene, used in error messages.
        speed_law: The path's default speed law when the scene gives it elsewhere; it is an
            error to give it both here and as ``speed_law`` in ``d``.

    Raises:
        ValueError: ``"<where>.<field>: <problem>; fix: <fix>"`` for any invalid input,
            including unknown keys.
    """
    r = _Reader(d, where, "{curve: {type: line, ...}, orientation: {type: fixed, ...}}")
    r.used.discard("type")
    curve = _curve_from_dict(r.sub("curve"), f"{where}.curve")
    orient = _orientation_from_dict(r.sub("orientation"), f"{where}.orientation")
    r.used.add("speed_law")
    if "speed_law" in d:
        if speed_law is not None:
            raise r.err(
                "speed_law", "given here and by the scene as well", "keep only one of the two"
            )
        speed_law = speed_law_from_dict(d["speed_law"], f"{where}.speed_law")
    r.finish()
    try:
        return Path(curve, orient, speed_law)
    except ValueError as e:
        raise ValueError(f"{where}.{e}") from None
