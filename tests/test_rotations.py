"""Tests of placement.geometry.rotations against scipy.spatial.transform (ground truth)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from placement.geometry.rotations import (
    axis_angle_to_quat,
    euler_sequence,
    euler_to_mat,
    mat_angle,
    mat_to_quat,
    quat_angle,
    quat_conj,
    quat_mul,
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


def rand_quats(n: int, seed: int) -> np.ndarray:
    q = np.random.default_rng(seed).normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def scipy_rot(q: np.ndarray) -> Rotation:
    return Rotation.from_quat(q, scalar_first=True)


def same_quat(qa: np.ndarray, qb: np.ndarray, atol: float = 1e-12) -> bool:
    d = np.minimum(np.abs(qa - qb).max(axis=-1), np.abs(qa + qb).max(axis=-1))
    return bool(np.all(d < atol))


def random_axes(n: int, seed: int) -> np.ndarray:
    a = np.random.default_rng(seed).normal(size=(n, 3))
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def test_quat_mul_and_conj_match_scipy() -> None:
    qa, qb = rand_quats(200, 1), rand_quats(200, 2)
    ref = (scipy_rot(qa) * scipy_rot(qb)).as_quat(scalar_first=True)
    assert same_quat(quat_mul(qa, qb), ref)
    ident = quat_mul(qa, quat_conj(qa))
    np.testing.assert_allclose(ident, np.tile([1.0, 0, 0, 0], (200, 1)), atol=1e-15)


def test_quat_to_mat_matches_scipy_and_ignores_scale() -> None:
    q = rand_quats(300, 3)
    ref = scipy_rot(q).as_matrix()
    np.testing.assert_allclose(quat_to_mat(q), ref, atol=1e-14)
    np.testing.assert_allclose(quat_to_mat(3.7 * q), ref, atol=1e-14)


def test_mat_to_quat_matches_scipy_with_w_nonnegative() -> None:
    q = rand_quats(500, 4)
    out = mat_to_quat(scipy_rot(q).as_matrix())
    assert np.all(out[:, 0] >= 0.0)
    assert same_quat(out, q)
    np.testing.assert_allclose(np.linalg.norm(out, axis=1), 1.0, atol=1e-15)


@pytest.mark.parametrize("angle", [0.0, 1e-12, 1e-6, np.pi - 1e-6, np.pi - 1e-12, np.pi])
def test_mat_to_quat_round_trip_near_zero_and_pi(angle: float) -> None:
    axes = random_axes(100, 5)
    q = axis_angle_to_quat(axes, angle)
    out = mat_to_quat(quat_to_mat(q))
    assert same_quat(out, q, atol=1e-14)


def test_quat_normalize_and_zero() -> None:
    q = np.random.default_rng(6).normal(size=(5, 4))
    np.testing.assert_allclose(np.linalg.norm(quat_normalize(q), axis=1), 1.0, atol=1e-15)
    with pytest.raises(ValueError, match="quaternion"):
        quat_normalize([0.0, 0, 0, 0])


def test_quat_angle_matches_scipy_and_is_sign_invariant() -> None:
    qa, qb = rand_quats(300, 7), rand_quats(300, 8)
    ref = (scipy_rot(qa).inv() * scipy_rot(qb)).magnitude()
    np.testing.assert_allclose(quat_angle(qa, qb), ref, atol=1e-13)
    np.testing.assert_allclose(quat_angle(qa, -qb), ref, atol=1e-13)


@pytest.mark.parametrize("angle", [1e-11, 1e-7, 0.3, np.pi - 1e-7, np.pi])
def test_quat_and_mat_angle_are_accurate_near_zero_and_pi(angle: float) -> None:
    qa = rand_quats(50, 9)
    dq = axis_angle_to_quat(random_axes(50, 10), angle)
    qb = quat_mul(qa, dq)
    np.testing.assert_allclose(quat_angle(qa, qb), angle, rtol=1e-9, atol=1e-15)
    got = mat_angle(quat_to_mat(qa), quat_to_mat(qb))
    np.testing.assert_allclose(got, angle, rtol=1e-8, atol=1e-14)


def test_mat_angle_matches_scipy() -> None:
    Ra, Rb = scipy_rot(rand_quats(200, 11)), scipy_rot(rand_quats(200, 12))
    ref = (Ra.inv() * Rb).magnitude()
    np.testing.assert_allclose(mat_angle(Ra.as_matrix(), Rb.as_matrix()), ref, atol=1e-13)


def test_skew_is_cross_product() -> None:
    rng = np.random.default_rng(13)
    a, b = rng.normal(size=(20, 3)), rng.normal(size=(20, 3))
    np.testing.assert_allclose(np.einsum("nij,nj->ni", skew(a), b), np.cross(a, b), atol=1e-14)


def test_so3_exp_and_log_match_scipy() -> None:
    rng = np.random.default_rng(14)
    w = rng.normal(size=(400, 3))
    w *= (rng.uniform(0, np.pi - 1e-3, size=400) / np.linalg.norm(w, axis=1))[:, None]
    np.testing.assert_allclose(so3_exp(w), Rotation.from_rotvec(w).as_matrix(), atol=1e-14)
    R = scipy_rot(rand_quats(400, 15))
    np.testing.assert_allclose(so3_log(R.as_matrix()), R.as_rotvec(), atol=1e-13)


@pytest.mark.parametrize("angle", [0.0, 1e-14, 1e-9, 1e-5, 1.0, np.pi - 1e-5, np.pi - 1e-10])
def test_so3_log_exp_round_trip_near_zero_and_pi(angle: float) -> None:
    w = random_axes(60, 16) * angle
    back = so3_log(so3_exp(w))
    np.testing.assert_allclose(back, w, rtol=1e-9, atol=1e-15)


def test_so3_log_at_exactly_pi_gives_pi_about_the_axis() -> None:
    axes = random_axes(60, 17)
    w = so3_log(so3_exp(axes * np.pi))
    np.testing.assert_allclose(np.linalg.norm(w, axis=1), np.pi, atol=1e-12)
    np.testing.assert_allclose(np.abs(np.sum(w * axes, axis=1)), np.pi, atol=1e-12)


def test_so3_exp_small_angles_are_exact_to_first_order() -> None:
    w = np.array([1e-10, -2e-10, 3e-10])
    np.testing.assert_allclose(so3_exp(w), np.eye(3) + skew(w), atol=1e-19)


def test_axis_angle_to_quat_matches_scipy_and_normalizes_axis() -> None:
    rng = np.random.default_rng(18)
    axes = rng.normal(size=(100, 3))
    ang = rng.uniform(-4, 4, size=100)
    ref = Rotation.from_rotvec(axes / np.linalg.norm(axes, axis=1)[:, None] * ang[:, None])
    assert same_quat(axis_angle_to_quat(axes * 5.0, ang), ref.as_quat(scalar_first=True))
    with pytest.raises(ValueError, match="axis"):
        axis_angle_to_quat([0.0, 0.0, 0.0], 1.0)


@pytest.mark.parametrize(
    ("convention", "scipy_seq"), [("zyz", "ZYZ"), ("xyz", "xyz"), ("zyx", "ZYX")]
)
def test_euler_to_mat_matches_scipy(convention: str, scipy_seq: str) -> None:
    ang = np.random.default_rng(19).uniform(-np.pi, np.pi, size=(200, 3))
    ref = Rotation.from_euler(scipy_seq, ang).as_matrix()
    np.testing.assert_allclose(euler_to_mat(ang, convention), ref, atol=1e-14)


def test_euler_roll_pitch_yaw_is_rz_ry_rx() -> None:
    roll, pitch, yaw = 0.3, -0.7, 1.9
    expect = rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)
    np.testing.assert_allclose(euler_to_mat([roll, pitch, yaw], "xyz"), expect, atol=1e-15)
    np.testing.assert_allclose(euler_to_mat([yaw, pitch, roll], "zyx"), expect, atol=1e-15)
    np.testing.assert_allclose(
        euler_to_mat([roll, pitch, yaw]), rot_z(roll) @ rot_y(pitch) @ rot_z(yaw), atol=1e-15
    )


def test_euler_bad_convention_and_shape() -> None:
    with pytest.raises(ValueError, match="convention"):
        euler_to_mat([0, 0, 0], "zxz")
    with pytest.raises(ValueError, match="convention"):
        euler_sequence("ZYZ")
    with pytest.raises(ValueError, match="angles"):
        euler_to_mat([0, 0], "zyz")


def test_slerp_matches_scipy_and_hits_the_keys() -> None:
    q0, q1 = rand_quats(1, 20)[0], rand_quats(1, 21)[0]
    t = np.linspace(0.0, 1.0, 41)
    ref = Slerp([0.0, 1.0], scipy_rot(np.stack([q0, q1])))(t).as_quat(scalar_first=True)
    out = slerp(q0, q1, t)
    assert out.shape == (41, 4)
    assert same_quat(out, ref, atol=1e-13)
    assert same_quat(out[0], q0, atol=1e-15)
    assert same_quat(out[-1], q1, atol=1e-14)


def test_slerp_takes_the_short_way_and_handles_tiny_angles() -> None:
    q0 = rand_quats(1, 22)[0]
    q1 = quat_mul(q0, axis_angle_to_quat([0.0, 0.0, 1.0], 0.4))
    mid = slerp(q0, -q1, 0.5)  # -q1 is the same orientation: still 0.2 rad from q0
    np.testing.assert_allclose(quat_angle(q0, mid), 0.2, atol=1e-13)
    # Nearly equal keys: no 0/0, and the angle is halved to full relative precision.
    ident, tiny = np.array([1.0, 0, 0, 0]), axis_angle_to_quat([1.0, 0.0, 0.0], 1e-14)
    np.testing.assert_allclose(quat_angle(ident, slerp(ident, tiny, 0.5)), 5e-15, rtol=1e-9)
    np.testing.assert_allclose(slerp(q0, q0, 0.3), q0, atol=1e-15)


def test_functions_broadcast_over_leading_dims() -> None:
    q = rand_quats(10, 23).reshape(2, 5, 4)
    R = quat_to_mat(q)
    assert R.shape == (2, 5, 3, 3)
    assert mat_to_quat(R).shape == (2, 5, 4)
    assert so3_log(R).shape == (2, 5, 3)
    assert so3_exp(so3_log(R)).shape == (2, 5, 3, 3)
    assert quat_angle(q, q[0]).shape == (2, 5)
    assert mat_angle(R, np.eye(3)).shape == (2, 5)
    assert quat_mul(q, q[:, :1]).shape == (2, 5, 4)
    assert euler_to_mat(np.zeros((2, 5, 3))).shape == (2, 5, 3, 3)
    assert slerp(q[0], q[1], np.linspace(0, 1, 5)).shape == (5, 4)
    np.testing.assert_allclose(so3_exp(so3_log(R)), R, atol=1e-13)


unit_vectors = st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda v: np.linalg.norm(v) > 1e-3)


@settings(max_examples=60, deadline=None)
@given(axis=unit_vectors, angle=st.floats(0.0, np.pi - 1e-6))
def test_property_log_inverts_exp(axis: tuple[float, float, float], angle: float) -> None:
    w = np.asarray(axis) / np.linalg.norm(axis) * angle
    np.testing.assert_allclose(so3_log(so3_exp(w)), w, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(q=st.tuples(*[st.floats(-1, 1)] * 4).filter(lambda v: np.linalg.norm(v) > 1e-2))
def test_property_quat_mat_round_trip(q: tuple[float, float, float, float]) -> None:
    qn = quat_normalize(q)
    assert same_quat(mat_to_quat(quat_to_mat(qn)), qn, atol=1e-13)
    assert quat_angle(qn, mat_to_quat(quat_to_mat(qn))) < 1e-12
