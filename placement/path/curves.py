"""Position curves p(s) of tool paths, parametrized by arc length s in [0, L] [m].

The curves are :class:`Line`, :class:`Arc`, :class:`Helix`, :class:`SplineCurve` and
:class:`Composite` (a concatenation of the others), all in the world frame. Every method takes
a scalar s or an array of s and returns batched results of shape s.shape + (3,): positions
[m], unit tangents dp/ds and curvature vectors d2p/ds2 [1/m]. s outside [0, L] by more than
1e-9 * max(L, 1 m) is an error; tiny excursions are clipped.

Degenerate curves are refused when built: a line, an arc, a helix or a spline chord shorter
than :data:`MIN_LENGTH`, an arc or helix sweeping less than :data:`MIN_SWEEP`, a radius
below :data:`MIN_LENGTH`, and any non-finite number. The errors are
:class:`~placement.errors.ArgumentError` (a ``ValueError`` too) worded
``<parameter>: <problem>; fix: <fix>`` (the scene reader prefixes the dotted field).

The private vector helpers here (``_vec3``, ``_unit``, ``_cross``, ``_dot``, ``_merge``) are
shared with :mod:`placement.path.orientation` and :mod:`placement.path.path`.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline

from placement.checks import is_real
from placement.errors import ArgumentError

__all__ = [
    "MIN_LENGTH",
    "MIN_SWEEP",
    "Arc",
    "Composite",
    "Curve",
    "Helix",
    "Line",
    "SplineCurve",
    "arc_radius",
]

MIN_LENGTH = 1e-6
"""Shortest line, arc, helix, spline chord and radius [m] a curve accepts (1 um)."""

MIN_SWEEP = 1e-6
"""Smallest |angle| [rad] an arc or a helix may sweep."""

_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)


def _vec3(v: ArrayLike, name: str) -> np.ndarray:
    try:
        a = np.asarray(v, dtype=float)
    except (TypeError, ValueError):  # a string, a ragged list
        a = np.full(0, np.nan)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ArgumentError(name, f"expected 3 finite numbers, got {v!r}", "give [x, y, z]")
    return a


def _unit(v: ArrayLike, name: str) -> np.ndarray:
    a = _vec3(v, name)
    n = np.linalg.norm(a)
    if n < 1e-12:
        raise ArgumentError(name, "zero-length direction", "give a non-zero vector")
    return a / n


def arc_radius(center: ArrayLike, normal: ArrayLike, start: ArrayLike) -> float:
    """The radius [m] of :class:`Arc` (center, normal, start): start's distance from the axis.

    Raises:
        ValueError: A parameter is not 3 finite numbers, or the normal is zero.
    """
    n, p, c = _unit(normal, "normal"), _vec3(start, "start"), _vec3(center, "center")
    return float(np.linalg.norm((p - c) - ((p - c) @ n) * n))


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
                raise ArgumentError(
                    "s",
                    f"values must lie in [0, {L:.12g}] m, got [{lo:.12g}, {hi:.12g}]",
                    "clip s to the path length",
                )
        return np.clip(a, 0.0, L)


class Line(Curve):
    """Straight segment from ``start`` to ``end`` [m]."""

    def __init__(self, start: ArrayLike, end: ArrayLike) -> None:
        self.start = _vec3(start, "start")
        self.end = _vec3(end, "end")
        d = self.end - self.start
        self._L = float(np.linalg.norm(d))
        if self._L < MIN_LENGTH:
            raise ArgumentError(
                "end",
                f"{self._L:.3g} m from start is a degenerate line",
                f"remove the line or end it at least {MIN_LENGTH:g} m from start",
            )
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
        if not is_real(angle):
            raise ArgumentError("angle", f"must be finite, got {angle!r}", "give the sweep [rad]")
        self.angle = float(angle)
        rv = self.start - self.center
        self._r = float(np.linalg.norm(rv))
        if self._r < MIN_LENGTH:
            raise ArgumentError(
                "start",
                f"lies {self._r:.3g} m from the arc axis (radius below {MIN_LENGTH:g} m)",
                "move start off the axis",
            )
        need = max(MIN_SWEEP, MIN_LENGTH / self._r)
        if abs(self.angle) < need:
            raise ArgumentError(
                "angle",
                f"{self.angle:.3g} rad is degenerate (arc length "
                f"{self._r * abs(self.angle):.3g} m)",
                f"remove the arc or give |angle| >= {need:.3g} rad",
            )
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
        if not (is_real(radius) and radius >= MIN_LENGTH):
            raise ArgumentError(
                "radius", f"must be >= {MIN_LENGTH:g} m, got {radius!r}", "give a positive radius"
            )
        if not is_real(pitch):
            raise ArgumentError("pitch", f"must be finite, got {pitch!r}", "give the rise per turn")
        if not (is_real(turns) and turns > 0):
            raise ArgumentError("turns", f"must be > 0, got {turns!r}", "give a positive count")
        if not is_real(start_angle):
            raise ArgumentError(
                "start_angle", f"must be finite, got {start_angle!r}", "give it in [rad]"
            )
        length = 2.0 * math.pi * turns * math.hypot(radius, pitch / (2.0 * math.pi))
        if 2.0 * math.pi * turns < MIN_SWEEP or length < MIN_LENGTH:
            raise ArgumentError(
                "turns",
                f"{turns:.3g} is degenerate (helix length {length:.3g} m)",
                f"remove the helix or give more turns (a sweep >= {MIN_SWEEP:g} rad, a length "
                f">= {MIN_LENGTH:g} m)",
            )
        self.radius, self.pitch, self.turns = float(radius), float(pitch), float(turns)
        self.start_angle = float(start_angle)
        if reference is None:
            e1 = _perp_unit(self.axis)
        else:
            ref = _unit(reference, "reference")
            e1 = ref - (ref @ self.axis) * self.axis
            if np.linalg.norm(e1) < 1e-9:
                raise ArgumentError(
                    "reference", "parallel to the axis", "give a direction across the axis"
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
    conditions by default, or ``end_conditions``; periodic when ``closed``). s(u) is
    tabulated at 8 sub-intervals per piece by 16-point Gauss-Legendre quadrature; s -> u is
    inverted by cubic Hermite interpolation of that table followed by Newton steps on the
    quadrature, so |dp/ds| = 1 to rounding.

    ``breakpoints()`` adds the inflection points: where the signed curvature in the
    best-fit plane of the waypoints changes sign (the paper approximates convex and concave
    parts separately).

    Args:
        waypoints: Points [m], shape (n, 3), n >= 3, no two consecutive ones equal.
        closed: Close the loop back to the first waypoint with a periodic spline.
        end_conditions: scipy's ``bc_type`` of an open spline: 'natural' (zero curvature
            at the ends, the default) or 'not-a-knot' (the end curvature of the data: the
            better fit to points sampled from a curve, :mod:`placement.path.pose_file`).
    """

    _N_SUB = 8

    def __init__(
        self, waypoints: ArrayLike, closed: bool = False, end_conditions: str = "natural"
    ) -> None:
        try:
            P = np.asarray(waypoints, dtype=float)
        except (TypeError, ValueError):  # strings, ragged lists
            P = np.full((0,), np.nan)
        if P.ndim != 2 or P.shape[1] != 3 or P.shape[0] < 3 or not np.all(np.isfinite(P)):
            raise ArgumentError(
                "waypoints",
                f"expected at least 3 points of 3 finite numbers, got shape {P.shape}",
                "give a list of [x, y, z] with >= 3 entries",
            )
        self.waypoints = P.copy()
        self.closed = bool(closed)
        if end_conditions not in ("natural", "not-a-knot"):
            raise ArgumentError(
                "end_conditions", f"unknown {end_conditions!r}", "use 'natural' or 'not-a-knot'"
            )
        if self.closed:
            if np.linalg.norm(P[-1] - P[0]) < MIN_LENGTH:
                P = P[:-1]
            P = np.vstack([P, P[:1]])
            if P.shape[0] < 4:
                raise ArgumentError(
                    "waypoints", "a closed spline needs >= 3 distinct points", "add a point"
                )
        chords = np.linalg.norm(np.diff(P, axis=0), axis=1)
        if np.any(chords < MIN_LENGTH):
            i = int(np.argmax(chords < MIN_LENGTH))
            j = 0 if self.closed and i == len(chords) - 1 else i + 1
            raise ArgumentError(
                f"waypoints[{j}]",
                f"{chords[i]:.3g} m from waypoints[{i}] (coincident points)",
                f"remove one of them or keep consecutive points >= {MIN_LENGTH:g} m apart",
            )
        u = np.concatenate([[0.0], np.cumsum(chords)])
        cs = CubicSpline(u, P, axis=0, bc_type="periodic" if self.closed else end_conditions)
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
            raise ArgumentError(
                "waypoints", "the spline has a cusp (zero speed)", "move the waypoints apart"
            )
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
            # A term negligible over the piece (tau in [0, h]) is dropped: a leading 1e-151
            # would overflow np.roots' companion matrix.
            size = [abs(coef[0]) * h * h, abs(coef[1]) * h, abs(coef[2])]
            if max(size) == 0.0:
                continue
            coef = [x if m > 1e-13 * max(size) else 0.0 for x, m in zip(coef, size, strict=True)]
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
            raise ArgumentError("segments", "empty", "give at least one curve")
        for i, c in enumerate(self.curves):
            if not isinstance(c, Curve):
                raise ArgumentError(
                    f"segments[{i}]", f"not a Curve: {type(c).__name__}", "give a Line, Arc ..."
                )
        for i in range(1, len(self.curves)):
            a = self.curves[i - 1].position(self.curves[i - 1].length)
            b = self.curves[i].position(0.0)
            gap = float(np.linalg.norm(b - a))
            if gap > 1e-9:
                raise ArgumentError(
                    f"segments[{i}]",
                    f"starts {gap:.6g} m from the end of segments[{i - 1}] (position "
                    "continuity within 1e-9 m is required)",
                    f"start it at {np.round(a, 12).tolist()}",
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
