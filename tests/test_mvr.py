"""MVR (Eq. 6, 22) against its definition through the singular value decomposition."""

from __future__ import annotations

import numpy as np

from placement.fitness.mvr import MvrWeights, condition_number, manipulability, mvr


def test_mvr_along_a_left_singular_vector_equals_that_singular_value():
    rng = np.random.default_rng(0)
    weights = MvrWeights(rng.uniform(0.5, 2.0, 6), rng.uniform(0.5, 2.0, 6))
    for _ in range(20):
        jac = rng.normal(size=(6, 6))
        jv = np.sqrt(weights.wx)[:, None] * jac / np.sqrt(weights.wq)[None, :]
        u_svd, sigma, _ = np.linalg.svd(jv)
        for k in range(6):
            # Xdot_v = W_x^1/2 Xdot along u_k: Xdot = W_x^-1/2 u_k (any positive scale).
            xdot = 3.7 * u_svd[:, k] / np.sqrt(weights.wx)
            np.testing.assert_allclose(mvr(jac, xdot, weights), sigma[k], rtol=1e-10)
            # Only the direction counts: another scale, or the opposite sign, gives the same.
            np.testing.assert_allclose(mvr(jac, -0.01 * xdot, weights), sigma[k], rtol=1e-10)
        # Any other direction lies between the smallest and the largest singular value.
        r = mvr(jac, rng.normal(size=6), weights)
        assert sigma[-1] * (1 - 1e-12) <= r <= sigma[0] * (1 + 1e-12)


def test_mvr_is_the_velocity_ratio_of_eq_3():
    """r = |Xdot_v| / |qdot_v| with qdot = J^-1 Xdot (identity weights)."""
    rng = np.random.default_rng(1)
    w = MvrWeights.identity()
    jac = rng.normal(size=(50, 6, 6))
    xdot = rng.normal(size=(50, 6))
    qdot = np.linalg.solve(jac, xdot[..., None])[..., 0]
    expected = np.linalg.norm(xdot, axis=-1) / np.linalg.norm(qdot, axis=-1)
    np.testing.assert_allclose(mvr(jac, xdot, w), expected, rtol=1e-12)


def test_mvr_is_bounded_by_the_extreme_singular_values():
    rng = np.random.default_rng(2)
    jac = rng.normal(size=(200, 6, 6))
    r = mvr(jac, rng.normal(size=(200, 6)), MvrWeights.identity())
    sv = np.linalg.svd(jac, compute_uv=False)
    assert np.all(r <= sv[:, 0] * (1 + 1e-12)) and np.all(r >= sv[:, -1] * (1 - 1e-12))


def test_manipulability_and_condition_number():
    rng = np.random.default_rng(3)
    jac = rng.normal(size=(10, 6, 6))
    np.testing.assert_allclose(manipulability(jac), np.abs(np.linalg.det(jac)), rtol=1e-10)
    sv = np.linalg.svd(jac, compute_uv=False)
    np.testing.assert_allclose(condition_number(jac), sv[:, 0] / sv[:, -1], rtol=1e-12)
