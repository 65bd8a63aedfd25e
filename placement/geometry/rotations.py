"""Batched rotation utilities: quaternions, rotation matrices, rotation vectors, Euler angles.

Conventions (see DESIGN.md):

- Quaternions are (w, x, y, z), as MuJoCo, Hamilton product, active rotations.
- Rotation matrices are 3x3 and map body coordinates to world coordinates (columns are the
  body axes expressed in the world frame).
- Every function broadcasts over leading dimensions: quaternions are (..., 4), matrices
  (..., 3, 3), vectors (..., 3), angles (...).

Numerically delicate cases (angles near 0 and near pi) go through ``atan2`` and ``np.sinc``
instead of ``acos`` and explicit divisions, so that there are no branches in the hot path and
no loss of precision at either end.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from placement.errors import ArgumentError

__all__ = [
    "EULER_CONVENTIONS",
    "axis_angle_to_quat",
    "euler_sequence",
    "euler_to_mat",
    "mat_angle",
    "mat_to_quat",
    "quat_angle",
    "quat_conj",
    "quat_mul",
    "quat_normalize",
    "quat_to_mat",
    "rot_x",
    "rot_y",
    "rot_z",
    "skew",
    "slerp",
    "so3_exp",
    "so3_log",
]

# Each convention is the product R = R_a(angles[i]) R_b(angles[j]) R_c(angles[k]) written as
# ((axis_a, i), (axis_b, j), (axis_c, k)), axes 0=x, 1=y, 2=z, left to right.
_EULER: dict[str, tuple[tuple[int, int], ...]] = {
    # intrinsic z-y'-z'': R = Rz(a0) Ry(a1) Rz(a2)   (scipy 'ZYZ')
    "zyz": ((2, 0), (1, 1), (2, 2)),
    # roll-pitch-yaw, angles [roll, pitch, yaw]: R = Rz(yaw) Ry(pitch) Rx(roll)  (scipy 'xyz')
    "xyz": ((2, 2), (1, 1), (0, 0)),
    # intrinsic z-y'-x'', angles [yaw, pitch, roll]: R = Rz(a0) Ry(a1) Rx(a2)  (scipy 'ZYX')
    "zyx": ((2, 0), (1, 1), (0, 2)),
}
EULER_CONVENTIONS: tuple[str, ...] = tuple(_EULER)


def _f(a: ArrayLike) -> np.ndarray:
    return np.asarray(a, dtype=float)


def _join(w: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Quaternions from scalar parts (..., 1) and vector parts (..., 3), leading dims broadcast."""
    lead = np.broadcast_shapes(w.shape[:-1], v.shape[:-1])
    return np.concatenate([np.broadcast_to(w, (*lead, 1)), np.broadcast_to(v, (*lead, 3))], -1)


def quat_mul(qa: ArrayLike, qb: ArrayLike) -> np.ndarray:
    """Hamilton product qa * qb (rotation qb first, then qa).

    Args:
        qa: Quaternions (w, x, y, z), shape (..., 4).
        qb: Quaternions (w, x, y, z), shape (..., 4).

    Returns:
        The products, shape broadcast(...) + (4,).
    """
    qa, qb = _f(qa), _f(qb)
    aw, ax, ay, az = np.moveaxis(qa, -1, 0)
    bw, bx, by, bz = np.moveaxis(qb, -1, 0)
    return np.stack(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ],
        axis=-1,
    )


def quat_conj(q: ArrayLike) -> np.ndarray:
    """Conjugate (the inverse of a unit quaternion), shape (..., 4)."""
    q = _f(q)
    return np.concatenate([q[..., :1], -q[..., 1:]], axis=-1)


def quat_normalize(q: ArrayLike) -> np.ndarray:
    """Unit quaternions, shape (..., 4).

    Raises:
        ArgumentError: If a quaternion has (near) zero norm.
    """
    q = _f(q)
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(n < 1e-12) or not np.all(np.isfinite(n)):
        raise ArgumentError("quaternion", "zero or non-finite norm", "give a non-zero (w, x, y, z)")
    return q / n


def quat_to_mat(q: ArrayLike) -> np.ndarray:
    """Rotation matrices of quaternions, shape (..., 3, 3).

    Non-unit quaternions are accepted: the formula divides by |q|^2, so q and c*q give the
    same rotation.
    """
    q = _f(q)
    w, x, y, z = np.moveaxis(q, -1, 0)
    s = 2.0 / np.sum(q * q, axis=-1)
    xx, yy, zz = s * x * x, s * y * y, s * z * z
    xy, xz, yz = s * x * y, s * x * z, s * y * z
    wx, wy, wz = s * w * x, s * w * y, s * w * z
    return np.stack(
        [
            np.stack([1.0 - yy - zz, xy - wz, xz + wy], axis=-1),
            np.stack([xy + wz, 1.0 - xx - zz, yz - wx], axis=-1),
            np.stack([xz - wy, yz + wx, 1.0 - xx - yy], axis=-1),
        ],
        axis=-2,
    )


def mat_to_quat(R: ArrayLike) -> np.ndarray:
    """Unit quaternions of rotation matrices (Shepperd's method), w >= 0.

    Of the four algebraically equivalent formulas the one with the largest pivot
    (1 + trace, or 1 + 2 R_ii - trace) is used, so no division by a small number occurs.

    Args:
        R: Rotation matrices, shape (..., 3, 3).

    Returns:
        Quaternions (w, x, y, z), shape (..., 4), with w >= 0.
    """
    R = _f(R)
    m00, m01, m02 = R[..., 0, 0], R[..., 0, 1], R[..., 0, 2]
    m10, m11, m12 = R[..., 1, 0], R[..., 1, 1], R[..., 1, 2]
    m20, m21, m22 = R[..., 2, 0], R[..., 2, 1], R[..., 2, 2]
    tr = m00 + m11 + m22
    # Each candidate is 4*q_i*q for its pivot component q_i; normalizing removes the factor.
    cand = np.stack(
        [
            np.stack([1.0 + tr, m21 - m12, m02 - m20, m10 - m01], axis=-1),
            np.stack([m21 - m12, 1.0 + m00 - m11 - m22, m01 + m10, m02 + m20], axis=-1),
            np.stack([m02 - m20, m01 + m10, 1.0 - m00 + m11 - m22, m12 + m21], axis=-1),
            np.stack([m10 - m01, m02 + m20, m12 + m21, 1.0 - m00 - m11 + m22], axis=-1),
        ],
        axis=-2,
    )
    k = np.argmax(np.stack([tr, m00, m11, m22], axis=-1), axis=-1)
    q = np.take_along_axis(cand, k[..., None, None], axis=-2)[..., 0, :]
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0.0, -q, q)


def quat_angle(qa: ArrayLike, qb: ArrayLike) -> np.ndarray:
    """Geodesic angle between orientations, 2*acos(|<qa, qb>|), in [0, pi] [rad].

    Computed as 2*atan2(|vec(qa^-1 qb)|, |w(qa^-1 qb)|), which keeps full precision near 0
    (where acos loses half the digits) and is insensitive to the sign of either quaternion.
    """
    r = quat_mul(quat_conj(qa), qb)
    return 2.0 * np.arctan2(np.linalg.norm(r[..., 1:], axis=-1), np.abs(r[..., 0]))


def mat_angle(Ra: ArrayLike, Rb: ArrayLike) -> np.ndarray:
    """Geodesic angle between rotation matrices, in [0, pi] [rad].

    atan2(|vee(R - R^T)|, trace(R) - 1) with R = Ra^T Rb: both arguments carry an absolute
    error of order eps, which gives an absolute angle error of order eps near 0 and near pi.
    """
    R = np.swapaxes(_f(Ra), -1, -2) @ _f(Rb)
    v = np.stack(
        [R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]],
        axis=-1,
    )
    return np.arctan2(np.linalg.norm(v, axis=-1), np.trace(R, axis1=-2, axis2=-1) - 1.0)


def skew(v: ArrayLike) -> np.ndarray:
    """Cross-product matrices: skew(a) @ b == cross(a, b). (..., 3) -> (..., 3, 3)."""
    v = _f(v)
    x, y, z = np.moveaxis(v, -1, 0)
    o = np.zeros_like(x)
    return np.stack(
        [np.stack([o, -z, y], -1), np.stack([z, o, -x], -1), np.stack([-y, x, o], -1)], axis=-2
    )


def so3_exp(omega: ArrayLike) -> np.ndarray:
    """Rotation matrices of rotation vectors (Rodrigues), (..., 3) -> (..., 3, 3).

    Args:
        omega: Rotation vectors, axis times angle [rad].
    """
    omega = _f(omega)
    th = np.linalg.norm(omega, axis=-1)[..., None, None]
    # np.sinc(x) = sin(pi x)/(pi x) is exact at 0, so no small-angle branch is needed.
    a = np.sinc(th / np.pi)  # sin(th)/th
    b = 0.5 * np.sinc(th / (2.0 * np.pi)) ** 2  # (1 - cos th)/th^2
    K = skew(omega)
    return np.eye(3) + a * K + b * (K @ K)


def so3_log(R: ArrayLike) -> np.ndarray:
    """Rotation vectors of rotation matrices, (..., 3, 3) -> (..., 3), angle in [0, pi] [rad].

    Goes through the Shepperd quaternion, so it is stable near pi (where the formula
    vee(R - R^T)/(2 sin th) breaks down) and near 0. At exactly pi either of the two
    opposite rotation vectors may be returned.
    """
    q = mat_to_quat(R)
    v = q[..., 1:]
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    w = q[..., :1]
    # theta/n = 2*atan2(n, w)/n -> 2/w as n -> 0 (relative error n^2/3, below eps for n<1e-8).
    small = n < 1e-8
    exact = 2.0 * np.arctan2(n, w) / np.where(small, 1.0, n)
    scale = np.where(small, 2.0 / np.maximum(w, 0.5), exact)
    return v * scale


def axis_angle_to_quat(axis: ArrayLike, angle: ArrayLike) -> np.ndarray:
    """Quaternions of rotations by ``angle`` [rad] about ``axis`` (normalized here).

    Args:
        axis: Rotation axes, shape (..., 3), non-zero.
        angle: Angles [rad], shape (...), broadcast against axis[..., 0].

    Returns:
        Quaternions (w, x, y, z), shape (..., 4).
    """
    axis = _f(axis)
    n = np.linalg.norm(axis, axis=-1, keepdims=True)
    if np.any(n < 1e-12):
        raise ArgumentError("axis", "zero-length rotation axis", "give a non-zero axis vector")
    half = 0.5 * _f(angle)[..., None]
    return _join(np.cos(half), np.sin(half) * axis / n)


def _elementary(axis: int, angle: ArrayLike) -> np.ndarray:
    a = _f(angle)
    c, s = np.cos(a), np.sin(a)
    o, i = np.zeros_like(a), np.ones_like(a)
    if axis == 0:
        rows = [[i, o, o], [o, c, -s], [o, s, c]]
    elif axis == 1:
        rows = [[c, o, s], [o, i, o], [-s, o, c]]
    else:
        rows = [[c, -s, o], [s, c, o], [o, o, i]]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def rot_x(angle: ArrayLike) -> np.ndarray:
    """Rotation matrices about the x axis by ``angle`` [rad], (...) -> (..., 3, 3)."""
    return _elementary(0, angle)


def rot_y(angle: ArrayLike) -> np.ndarray:
    """Rotation matrices about the y axis by ``angle`` [rad], (...) -> (..., 3, 3)."""
    return _elementary(1, angle)


def rot_z(angle: ArrayLike) -> np.ndarray:
    """Rotation matrices about the z axis by ``angle`` [rad], (...) -> (..., 3, 3)."""
    return _elementary(2, angle)


def euler_sequence(convention: str) -> tuple[tuple[int, int], ...]:
    """The factors of an Euler convention as ((axis, angle_index), ...), left to right.

    R = R_{axis_0}(angles[i_0]) R_{axis_1}(angles[i_1]) R_{axis_2}(angles[i_2]), axes 0=x,
    1=y, 2=z. Useful to compute angular velocities from angle rates without a rate matrix.

    Raises:
        ArgumentError: For an unknown convention.
    """
    try:
        return _EULER[convention]
    except (KeyError, TypeError):
        raise ArgumentError(
            "convention",
            f"unknown Euler convention {convention!r}",
            f"use one of {', '.join(EULER_CONVENTIONS)}",
        ) from None


def euler_to_mat(angles: ArrayLike, convention: str = "zyz") -> np.ndarray:
    """Rotation matrices from Euler angles [rad], (..., 3) -> (..., 3, 3).

    Conventions:
        'zyz' (default): intrinsic z-y'-z'', angles [phi, theta, psi],
            R = Rz(phi) Ry(theta) Rz(psi)  (scipy ``from_euler('ZYZ', ...)``).
        'xyz': roll-pitch-yaw about the fixed world axes, angles [roll, pitch, yaw],
            R = Rz(yaw) Ry(pitch) Rx(roll)  (scipy ``from_euler('xyz', ...)``, extrinsic).
        'zyx': intrinsic z-y'-x'', angles [yaw, pitch, roll],
            R = Rz(yaw) Ry(pitch) Rx(roll)  (scipy ``from_euler('ZYX', ...)``): the same
            rotation as 'xyz' with the angles listed in the reverse order.
    """
    seq = euler_sequence(convention)
    angles = _f(angles)
    if angles.shape[-1:] != (3,):
        raise ArgumentError(
            "angles", f"expected shape (..., 3), got {angles.shape}", "give 3 angles"
        )
    R = _elementary(seq[0][0], angles[..., seq[0][1]])
    for axis, idx in seq[1:]:
        R = R @ _elementary(axis, angles[..., idx])
    return R


def slerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> np.ndarray:
    """Spherical linear interpolation along the shorter arc.

    Computed as q0 * exp(t * log(q0^-1 q1)) with the relative rotation taken with w >= 0,
    which is exact at t=0 and t=1 and stable for nearly equal or nearly opposite keys.

    Args:
        q0: Start quaternions, shape (..., 4); t=0 gives q0 (normalized).
        q1: End quaternions, shape (..., 4); t=1 gives +-q1 (normalized).
        t: Interpolation parameters, shape (...), usually in [0, 1].

    Returns:
        Unit quaternions, shape broadcast(...) + (4,).
    """
    q0 = quat_normalize(q0)
    r = quat_mul(quat_conj(q0), quat_normalize(q1))
    r = np.where(r[..., :1] < 0.0, -r, r)
    v = r[..., 1:]
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    half = np.arctan2(n, r[..., :1])  # half the relative angle, in [0, pi/2]
    t = _f(t)[..., None]
    # sin(t*half)/sin(half) -> t for tiny angles (relative error ~half^2, below eps there).
    ratio = np.where(n > 1e-12, np.sin(t * half) / np.where(n > 1e-12, n, 1.0), t)
    step = _join(np.cos(t * half), ratio * v)
    return quat_mul(q0, step)
