"""Orientation laws R(s): the tool orientation along a curve, world frame.

The laws are :class:`FixedOrientation`, :class:`EulerOrientation`, :class:`SlerpOrientation`
and :class:`TangentOrientation`; :class:`AxisOffset` turns any of them about the tool z axis
(a round tool's free axis); :class:`BlendedOrientation` wraps a law whose rate jumps
(a tangent tool where a line meets an arc, a slerp key) and makes it C1 across each jump
over a blend length, as a robot controller's blend zone does. Every method takes a scalar
s or an array of s [m] and returns batched results: rotations (..., 3, 3) and angular
velocities per unit arc length (..., 3) [rad/m].

Angular velocity is never an Euler-angle rate: ``omega_s`` is the world-frame angular
velocity per unit arc length, dR/ds = skew(omega_s) R.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline

from placement.errors import ArgumentError
from placement.geometry.rotations import (
    euler_sequence,
    euler_to_mat,
    quat_normalize,
    quat_to_mat,
    rot_x,
    rot_y,
    rot_z,
    skew,
    slerp,
    so3_exp,
    so3_log,
)
from placement.path.curves import Curve, _cross, _dot, _merge, _unit, _vec3

__all__ = [
    "FREE_AXIS",
    "AxisOffset",
    "BlendedOrientation",
    "EulerOrientation",
    "FixedOrientation",
    "OrientationLaw",
    "SlerpOrientation",
    "TangentOrientation",
    "axis_basis",
    "free_axis",
]

_ELEMENTARY = (rot_x, rot_y, rot_z)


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
            raise ArgumentError(f"quat: expected 4 finite numbers (w, x, y, z), got {quat!r}")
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
                raise ArgumentError(
                    "coefficients: given together with start/end; fix: give one of the two"
                )
            C = np.asarray(coefficients, dtype=float)
            if C.ndim != 2 or C.shape[1] != 3 or C.shape[0] < 1 or not np.all(np.isfinite(C)):
                raise ArgumentError(
                    f"coefficients: expected shape (K, 3) of finite numbers, got {C.shape}; "
                    "fix: one row of 3 angles per power of s/L"
                )
        else:
            if start is None or end is None:
                raise ArgumentError("start/end: both required; fix: give start and end angles")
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
            raise ArgumentError("keys: need at least two keys (at 0 and at 1); fix: add keys")
        f = np.array([float(k[0]) for k in keys])
        if f[0] != 0.0 or f[-1] != 1.0 or np.any(np.diff(f) <= 0.0):
            raise ArgumentError(
                f"keys: fractions must increase strictly from 0 to 1, got {f.tolist()}; "
                "fix: sort the keys and start at 0.0, end at 1.0"
            )
        Q = np.array([np.asarray(k[1], dtype=float) for k in keys])
        if Q.shape[1:] != (4,) or not np.all(np.isfinite(Q)):
            raise ArgumentError("keys: each quaternion needs 4 finite numbers (w, x, y, z)")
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
            raise ArgumentError("tilt/travel: must be finite angles [rad]")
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
            raise ArgumentError(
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


JUMP = 1e-6
"""Smallest jump of omega_s [rad/m] that :class:`BlendedOrientation` blends."""


def _right_jacobian(phi: np.ndarray, inverse: bool = False) -> np.ndarray:
    """SO(3) right Jacobian J_r(phi) (exp(phi + d) = exp(phi) exp(J_r d) + O(d^2)), or its
    inverse, (..., 3) -> (..., 3, 3)."""
    th = np.linalg.norm(phi, axis=-1)[..., None, None]
    K = skew(phi)
    small = th < 1e-6
    t = np.where(small, 1.0, th)
    if inverse:
        c = np.where(small, 1.0 / 12.0, 1.0 / t**2 - (1.0 + np.cos(t)) / (2.0 * t * np.sin(t)))
        return np.eye(3) + 0.5 * K + c * (K @ K)
    a = np.where(small, 0.5, (1.0 - np.cos(t)) / t**2)
    b = np.where(small, 1.0 / 6.0, (t - np.sin(t)) / t**3)
    return np.eye(3) - a * K + b * (K @ K)


class BlendedOrientation(OrientationLaw):
    """A law with every jump of its rate omega_s blended over a length: C1 across it.

    At each internal breakpoint s_k (curve joins, the law's keys) where omega_s jumps by
    more than :data:`JUMP`, the zone [a, b] = [s_k - h, s_k + h] (h = blend / 2, shortened
    to half the distance to the next junction or to a path end) replaces the law by a
    cubic Hermite in the rotation vector p(s) of R(s) = R_a exp(p(s)):

        p(a) = 0,                      p'(a) = R_a^T omega_s(a)
        p(b) = log(R_a^T R_b),         p'(b) = J_r(p(b))^-1 R_b^T omega_s(b)

    (J_r the right Jacobian of SO(3)), so the frame and its rate match the law at both
    ends: R is C1 along the whole path, omega_s = R J_r(p) p'(s) is continuous, and the
    tool turns smoothly over the zone instead of at once, as a controller's blend zone
    does. Inside the zone the frame leaves the law's by at most about the angle the law
    turns over the zone (e.g. h / r for a tangent tool entering an arc of radius r).
    Outside the zones the law is unchanged.

    Args:
        inner: The law blended.
        blend: Zone length [m] (> 0).
    """

    def __init__(self, inner: OrientationLaw, blend: float) -> None:
        if not (math.isfinite(blend) and blend > 0.0):
            raise ArgumentError(f"blend: must be a length > 0 [m], got {blend!r}")
        self.inner, self.blend = inner, float(blend)
        self._zones: tuple[Curve, np.ndarray, tuple[np.ndarray, ...]] | None = None

    def __repr__(self) -> str:
        return f"BlendedOrientation({self.inner!r}, blend={self.blend})"

    def zones(self, curve: Curve) -> np.ndarray:
        """The blend zones [a, b] (K, 2) [m] on ``curve``, in s order."""
        return self._zone_data(curve)[0]

    def _zone_data(self, curve: Curve) -> tuple[np.ndarray, tuple[np.ndarray, ...]]:
        if self._zones is not None and self._zones[0] is curve:
            return self._zones[1], self._zones[2]
        L = curve.length
        br = _merge(np.concatenate([curve.breakpoints(), self.inner.breakpoints(curve)]), L)
        inner_s = br[1:-1]
        eps = 1e-7 * L
        jumps = []
        if inner_s.size:
            w = self.inner.omega_s(np.concatenate([inner_s - eps, inner_s]), curve)
            rate = np.linalg.norm(w[inner_s.size :] - w[: inner_s.size], axis=-1)
            jumps = inner_s[rate > JUMP]
        js = np.asarray(jumps, dtype=float)
        room = np.minimum(js, L - js)
        if js.size > 1:
            gaps = np.diff(js) / 2.0
            room = np.minimum(room, np.minimum(np.append(gaps, np.inf), np.insert(gaps, 0, np.inf)))
        h = np.minimum(self.blend / 2.0, room)
        z = np.stack([js - h, js + h], axis=-1) if js.size else np.zeros((0, 2))
        z = z[h > 0.0]
        if len(z):
            Ra = self.inner.rotation(z[:, 0], curve)
            Rb = self.inner.rotation(z[:, 1], curve)
            wa = self.inner.omega_s(z[:, 0], curve)
            wb = self.inner.omega_s(z[:, 1], curve)
            Ra_t = np.swapaxes(Ra, -1, -2)
            p1 = so3_log(Ra_t @ Rb)
            m0 = np.einsum("kij,kj->ki", Ra_t, wa)
            m1 = np.einsum(
                "kij,kj->ki", _right_jacobian(p1, inverse=True),
                np.einsum("kji,kj->ki", Rb, wb),
            )  # fmt: skip
            data: tuple[np.ndarray, ...] = (Ra, p1, m0, m1)
        else:
            data = (np.zeros((0, 3, 3)),) + (np.zeros((0, 3)),) * 3
        self._zones = (curve, z, data)
        return z, data

    def _blend(
        self, s: np.ndarray, curve: Curve
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(mask of s inside a zone, zone index, R_a, p, p'(s)) of the flat s."""
        z, (Ra, p1, m0, m1) = self._zone_data(curve)
        k = np.searchsorted(z[:, 0], s, side="right") - 1 if len(z) else np.full(s.shape, -1)
        inside = (k >= 0) & (s < z[np.maximum(k, 0), 1]) if len(z) else np.zeros(s.shape, bool)
        k = k[inside]
        a, b = z[k, 0], z[k, 1]
        d = (b - a)[:, None]
        u = ((s[inside] - a) / (b - a))[:, None]
        h01, h10, h11 = u * u * (3 - 2 * u), u * (1 - u) ** 2, u * u * (u - 1)
        g01, g10, g11 = 6 * u * (1 - u), (1 - u) * (1 - 3 * u), u * (3 * u - 2)
        p = h01 * p1[k] + d * (h10 * m0[k] + h11 * m1[k])
        dp = g01 * p1[k] / d + g10 * m0[k] + g11 * m1[k]
        return inside, k, Ra[k], p, dp

    def rotation(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        s = curve._s(s)
        flat = s.ravel()
        out = self.inner.rotation(flat, curve)
        inside, _, Ra, p, _ = self._blend(flat, curve)
        if np.any(inside):
            out[inside] = Ra @ so3_exp(p)
        return out.reshape(*s.shape, 3, 3)

    def omega_s(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        s = curve._s(s)
        flat = s.ravel()
        out = self.inner.omega_s(flat, curve).reshape(-1, 3)
        inside, _, Ra, p, dp = self._blend(flat, curve)
        if np.any(inside):
            R = Ra @ so3_exp(p)
            out[inside] = np.einsum("kij,kj->ki", R @ _right_jacobian(p), dp)
        return out.reshape(*s.shape, 3)

    def breakpoints(self, curve: Curve) -> np.ndarray:
        """The law's own and the zone ends (omega_s is continuous there, its slope not)."""
        return np.concatenate([self.inner.breakpoints(curve), self.zones(curve).ravel()])


FREE_AXIS = (-math.pi, math.pi)
"""Default range [rad] of the rotation about a free tool axis (``free_axis_deg``)."""


def axis_basis(s: ArrayLike, length: float, knots: int) -> tuple[np.ndarray, np.ndarray]:
    """The knot basis of a rotation law theta(s) about the tool axis, and its s-derivative.

    theta(s) = B(s) @ k over ``knots`` values k at evenly spaced arc lengths
    s_j = j L / (knots - 1): one knot is a constant; two, the line between the path ends;
    more, the natural cubic spline through them (theta'' continuous, so the tool's angular
    velocity has no jump). theta is linear in the knot values, so one basis serves every
    candidate of a population.

    Args:
        s: Arc lengths [m], any shape.
        length: Path length L [m].
        knots: Number of knots (>= 1).

    Returns:
        B (s.shape + (knots,)) and dB/ds (s.shape + (knots,)) [1/m].
    """
    s = np.asarray(s, dtype=float)
    if knots == 1:
        return np.ones((*s.shape, 1)), np.zeros((*s.shape, 1))
    spline = CubicSpline(np.linspace(0.0, length, knots), np.eye(knots), bc_type="natural")
    x = np.clip(s, 0.0, length)
    return spline(x), spline(x, 1)


class AxisOffset(OrientationLaw):
    """A law turned about its own tool z axis: R(s) = R_inner(s) Rz(theta(s)).

    A round tool (torch, nozzle, spindle) does the same work at any rotation about its
    axis, so that rotation is a decision, not a requirement. theta(s) is a constant
    (one knot) or a smooth law through a few knots (:func:`axis_basis`). A constant leaves
    the positions and the world angular velocity of the path unchanged
    (d/ds (R Rz) = skew(omega_s) R Rz): only the target rotation of the IK changes; a law
    adds theta'(s) about the tool axis, omega_s = omega_inner + theta'(s) R_inner e_z
    (the z axis of R_inner Rz(theta) is that of R_inner).

    Args:
        inner: The law turned.
        offset: theta [rad]: one number (a constant) or the knot values (K,).
        free: The range (lo, hi) [rad] the search may choose each knot in, or None when
            the rotation is fixed (the tool's axis is not free).
    """

    def __init__(
        self,
        inner: OrientationLaw,
        offset: float | ArrayLike = 0.0,
        free: tuple[float, float] | None = FREE_AXIS,
    ) -> None:
        knots = np.atleast_1d(np.asarray(offset, dtype=float))
        if knots.ndim != 1 or not knots.size or not np.all(np.isfinite(knots)):
            raise ArgumentError(f"offset: must be finite angles [rad], got {offset!r}")
        if free is not None:
            lo, hi = float(free[0]), float(free[1])
            if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
                raise ArgumentError(
                    f"free: expected a range lo < hi [rad], got {free!r}; fix: e.g. "
                    "free_axis_deg: [-180, 180]"
                )
            free = (lo, hi)
        self.inner, self.knots, self.free = inner, knots, free
        self._Rz = rot_z(float(knots[0])) if knots.size == 1 else None

    def __repr__(self) -> str:
        return f"AxisOffset({self.inner!r}, offset={self.knots.tolist()}, free={self.free})"

    @property
    def offset(self) -> np.ndarray:
        """The knot values (K,) [rad] (one: a constant rotation)."""
        return self.knots

    def with_offset(self, offset: float | ArrayLike) -> AxisOffset:
        """The same law and range at other knot values [rad] (their number may change)."""
        return AxisOffset(self.inner, offset, self.free)

    def theta(self, s: ArrayLike, curve: Curve) -> tuple[np.ndarray, np.ndarray]:
        """theta(s) [rad] and theta'(s) [rad/m]."""
        B, dB = axis_basis(curve._s(s), curve.length, self.knots.size)
        return B @ self.knots, dB @ self.knots

    def rotation(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        if self._Rz is not None:
            return self.inner.rotation(s, curve) @ self._Rz
        theta, _ = self.theta(s, curve)
        return self.inner.rotation(s, curve) @ rot_z(theta)

    def omega_s(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        w = self.inner.omega_s(s, curve)
        if self._Rz is not None:
            return w  # a body-frame constant: omega unchanged
        _, rate = self.theta(s, curve)
        return w + rate[..., None] * self.inner.rotation(s, curve)[..., :, 2]

    def breakpoints(self, curve: Curve) -> np.ndarray:
        return self.inner.breakpoints(curve)


def free_axis(law: OrientationLaw) -> tuple[float, float] | None:
    """The range [rad] of a law's free tool axis, or None when its axis is not free."""
    return law.free if isinstance(law, AxisOffset) else None
