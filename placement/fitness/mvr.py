"""Velocity-performance indices: the MVR (Eq. 3-6, 22), manipulability, condition number."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class MvrWeights:
    """Diagonal weighting matrices of Eq. (3)-(6).

    Attributes:
        wx: Diagonal of W_x (6,), task-space weights for [v; omega].
        wq: Diagonal of W_q (n,), joint-space weights.
    """

    wx: np.ndarray
    wq: np.ndarray

    @classmethod
    def identity(cls, n: int = 6) -> MvrWeights:
        return cls(np.ones(6), np.ones(n))


def mvr(jac: np.ndarray, xdot: np.ndarray, weights: MvrWeights) -> np.ndarray:
    """Manipulator velocity ratio r_v of Dubey and Luh, Eq. (6) and (22).

    r_v = 1 / sqrt(u^T (J_v J_v^T)^-1 u), J_v = W_x^1/2 J W_q^-1/2,
    u = W_x^1/2 Xdot / |W_x^1/2 Xdot|. For the square J of a non-redundant arm this is
    1 / |J_v^-1 u|, which is what is computed (one linear solve, no inverse).

    Args:
        jac: Geometric Jacobians (..., 6, 6).
        xdot: End-effector twists [v; omega] (..., 6) [m/s, rad/s] (Eq. 22's Xdot_r).
        weights: W_x and W_q diagonals.

    Returns:
        MVR values (...); 0 where J is singular.
    """
    sx = np.sqrt(weights.wx)
    jv = sx[:, None] * jac / np.sqrt(weights.wq)[None, :]
    u = sx * xdot
    u = u / np.linalg.norm(u, axis=-1, keepdims=True)
    try:
        y = np.linalg.solve(jv, u[..., None])[..., 0]
    except np.linalg.LinAlgError:
        return np.array(
            [_mvr_one(j, v) for j, v in zip(jv.reshape(-1, 6, 6), u.reshape(-1, 6), strict=False)]
        )
    return 1.0 / np.linalg.norm(y, axis=-1)


def _mvr_one(jv: np.ndarray, u: np.ndarray) -> float:
    try:
        return 1.0 / float(np.linalg.norm(np.linalg.solve(jv, u)))
    except np.linalg.LinAlgError:
        return 0.0


def manipulability(jac: np.ndarray) -> np.ndarray:
    """Yoshikawa's manipulability sqrt(det(J J^T)) (...), |det J| for a square J."""
    return np.sqrt(np.abs(np.linalg.det(jac @ np.swapaxes(jac, -1, -2))))


def condition_number(jac: np.ndarray) -> np.ndarray:
    """sigma_max / sigma_min of J (...) (Salisbury and Craig); inf at a singularity."""
    sv = np.linalg.svd(jac, compute_uv=False)
    with np.errstate(divide="ignore"):
        return sv[..., 0] / sv[..., -1]
