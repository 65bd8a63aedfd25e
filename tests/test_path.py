"""Tests of placement.path (curves, orientation laws, ToolPath, speed laws), their readers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from placement.errors import SceneError
from placement.geometry.rotations import euler_to_mat, mat_to_quat, quat_to_mat, so3_log
from placement.path.curves import Arc, Composite, Curve, Helix, Line, SplineCurve
from placement.path.orientation import (
    EulerOrientation,
    FixedOrientation,
    OrientationLaw,
    SlerpOrientation,
    TangentOrientation,
)
from placement.path.path import ToolPath
from placement.path.speed_law import ConstantSpeed, Trapezoidal
from placement.scene.path_section import path_from_dict
from placement.scene.scene import load_scene
from placement.scene.speed_section import speed_law_from_dict

from conftest import ROOT

S_CURVE = [[0, 0, 0], [0.25, 0.1, 0], [0.5, 0, 0], [0.75, -0.1, 0], [1.0, 0, 0]]


def make_curves() -> dict[str, Curve]:
    tilted = Rotation.from_euler("xyz", [0.3, -0.2, 0.5]).as_matrix()
    line = Line([0.5, 0.0, 0.3], [0.9, 0.2, 0.4])
    arc_start = line.position(line.length)
    return {
        "line": line,
        "arc": Arc([0.6, 0.3, 0.3], [0.2, -0.1, 1.0], [0.9, 0.2, 0.4], 2.0),
        "arc_neg": Arc([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.2, 0.0, 0.5], -math.radians(120)),
        "helix": Helix([0.6, 0.0, 0.2], [0.1, 0.0, 1.0], 0.15, 0.05, 1.5, start_angle=0.4),
        "spline": SplineCurve(np.asarray(S_CURVE) @ tilted.T + [0.5, 0.1, 0.3]),
        "spline3d": SplineCurve(
            [
                [0.4, 0, 0.2],
                [0.6, 0.15, 0.25],
                [0.8, 0.2, 0.35],
                [1.0, 0.1, 0.4],
                [1.15, -0.05, 0.35],
            ]
        ),
        "closed": SplineCurve([[0.3, 0, 0], [0, 0.2, 0.05], [-0.3, 0, 0], [0, -0.2, -0.05]], True),
        "composite": Composite(
            [
                line,
                Arc(arc_start + np.array([0.0, 0.1, 0.0]), [0, 0, 1], arc_start, math.pi / 2),
                Line(arc_start + np.array([0.1, 0.1, 0.0]), arc_start + np.array([0.1, 0.4, 0.0])),
            ]
        ),
    }


CURVES = make_curves()
SMOOTH = [k for k in CURVES if k != "composite"]


def interior(curve: Curve, n: int, margin: float) -> np.ndarray:
    """Dense s avoiding stencils across spline knots / composite joins (C2 only there)."""
    s = np.linspace(margin, curve.length - margin, n)
    cuts = np.concatenate([[0.0], curve.breakpoints()])
    if isinstance(curve, SplineCurve):
        cuts = np.concatenate([cuts, curve.waypoint_s])
    if isinstance(curve, Composite):
        for c, off in zip(
            curve.curves, np.r_[0.0, np.cumsum([c.length for c in curve.curves])], strict=False
        ):
            if isinstance(c, SplineCurve):
                cuts = np.concatenate([cuts, c.waypoint_s + off])
    return s[np.min(np.abs(s[:, None] - cuts[None, :]), axis=1) > 2 * margin]


# ----------------------------------------------------------------------------------- curves


@pytest.mark.parametrize("name", list(CURVES))
def test_arc_length_parametrization_is_exact(name: str) -> None:
    c = CURVES[name]
    s = np.linspace(0.0, c.length, 2001)
    np.testing.assert_allclose(np.linalg.norm(c.tangent(s), axis=-1), 1.0, atol=1e-13)
    # |p(s+h) - p(s-h)| / 2h = 1 - h^2 kappa^2 / 6 + O(h^4) for a unit-speed curve, also
    # across C2 knots (the jump of p''' is normal to the tangent there).
    h = 1e-4
    s = interior(c, 2001, h) if name == "composite" else np.linspace(h, c.length - h, 2001)
    speed = np.linalg.norm(c.position(s + h) - c.position(s - h), axis=-1) / (2 * h)
    kappa2 = np.sum(c.curvature_vector(s) ** 2, axis=-1)
    np.testing.assert_allclose(speed, 1.0 - h**2 * kappa2 / 6.0, atol=1e-9)


@pytest.mark.parametrize("name", list(CURVES))
def test_tangent_and_curvature_match_finite_differences(name: str) -> None:
    c = CURVES[name]
    h = 1e-5
    s = interior(c, 801, h)
    fd_t = (c.position(s + h) - c.position(s - h)) / (2 * h)
    np.testing.assert_allclose(c.tangent(s), fd_t, atol=1e-8)
    h = 2e-6
    fd_k = (c.tangent(s + h) - c.tangent(s - h)) / (2 * h)
    np.testing.assert_allclose(c.curvature_vector(s), fd_k, atol=1e-7)
    # d2p/ds2 is normal to the tangent for an arc-length parametrization.
    np.testing.assert_allclose(np.sum(c.curvature_vector(s) * c.tangent(s), -1), 0, atol=1e-9)


@pytest.mark.parametrize("name", list(CURVES))
def test_vectorized_and_scalar_calls_agree(name: str) -> None:
    c = CURVES[name]
    s = np.random.default_rng(0).uniform(0.0, c.length, 7)
    for method in (c.position, c.tangent, c.curvature_vector):
        batch = method(s)
        assert batch.shape == (7, 3)
        assert method(float(s[0])).shape == (3,)
        np.testing.assert_allclose(np.stack([method(x) for x in s]), batch, atol=1e-13)
        assert method(s.reshape(7, 1)).shape == (7, 1, 3)
        assert method(np.empty(0)).shape == (0, 3)


def test_s_outside_the_path_is_an_error_and_rounding_is_clipped() -> None:
    c = CURVES["spline"]
    np.testing.assert_allclose(c.position(c.length * (1 + 1e-13)), c.position(c.length))
    with pytest.raises(ValueError, match=r"s: values must lie in \[0"):
        c.position([0.0, c.length + 1e-3])
    with pytest.raises(ValueError, match="s:"):
        c.position(np.nan)


def test_line_arc_helix_geometry() -> None:
    line = Line([0, 0, 0], [3, 4, 0])
    assert line.length == pytest.approx(5.0)
    np.testing.assert_allclose(line.position(2.5), [1.5, 2.0, 0.0])
    arc = CURVES["arc"]
    n = arc.normal
    rot = Rotation.from_rotvec(n * arc.angle).as_matrix()
    np.testing.assert_allclose(
        arc.position(arc.length), arc.center + rot @ (arc.start - arc.center), atol=1e-14
    )
    np.testing.assert_allclose(arc.position(0.0), arc.start, atol=1e-15)
    neg = CURVES["arc_neg"]
    assert neg.length == pytest.approx(0.2 * math.radians(120))
    np.testing.assert_allclose(neg.position(neg.length)[2], 0.5)  # centre is the foot on axis
    assert neg.tangent(0.0)[1] < 0  # clockwise about +z from +x
    hx = Helix([0, 0, 0], [0, 0, 1], 0.2, 0.05, 2.0)
    k = math.hypot(0.2, 0.05 / (2 * math.pi))
    assert hx.length == pytest.approx(4 * math.pi * k)
    np.testing.assert_allclose(
        hx.position(hx.length / 2) - hx.position(0.0), [0, 0, 0.05], atol=1e-15
    )
    th = 0.3 / k  # the curvature vector points at the axis, |k| = r / (r^2 + h^2)
    expect = -(0.2 / k**2) * np.array([np.cos(th), np.sin(th), 0.0])
    np.testing.assert_allclose(hx.curvature_vector(0.3), expect, atol=1e-14)


def test_spline_passes_through_waypoints_and_closes() -> None:
    c = CURVES["spline3d"]
    np.testing.assert_allclose(c.position(c.waypoint_s), c.waypoints, atol=1e-12)
    cl = CURVES["closed"]
    np.testing.assert_allclose(cl.position(0.0), cl.position(cl.length), atol=1e-15)
    np.testing.assert_allclose(cl.tangent(0.0), cl.tangent(cl.length), atol=1e-12)
    np.testing.assert_allclose(cl.curvature_vector(0.0), cl.curvature_vector(cl.length), atol=1e-9)


def test_s_curve_breakpoints_contain_the_middle_inflection() -> None:
    c = CURVES["spline"]  # point-symmetric S: the inflection is exactly at L/2
    bps = c.breakpoints()
    assert bps[0] == 0.0 and bps[-1] == pytest.approx(c.length)
    inner = bps[1:-1]
    assert inner.size == 1
    assert inner[0] == pytest.approx(c.length / 2, abs=1e-9)
    # A convex arc through 4 points has no inflection.
    t = np.linspace(0, 2.0, 5)
    convex = SplineCurve(np.stack([np.cos(t), np.sin(t), 0 * t], axis=1))
    assert convex.breakpoints().size == 2
    # Asymmetric S: the breakpoint sits where the signed curvature changes sign.
    asym = SplineCurve([[0, 0, 0], [0.2, 0.15, 0], [0.4, 0.1, 0], [0.7, -0.2, 0], [1.0, 0, 0]])
    (b,) = asym.breakpoints()[1:-1]
    kz = np.cross(asym.tangent([b - 1e-4, b + 1e-4]), asym.curvature_vector([b - 1e-4, b + 1e-4]))
    assert kz[0, 2] * kz[1, 2] < 0


def test_collinear_spline_has_no_inflection_and_bad_waypoints_raise() -> None:
    c = SplineCurve([[0, 0, 0], [0.1, 0, 0], [0.3, 0, 0], [0.4, 0, 0]])
    assert c.breakpoints().size == 2
    assert c.length == pytest.approx(0.4)
    with pytest.raises(ValueError, match="waypoints"):
        SplineCurve([[0, 0, 0], [1, 0, 0]])
    with pytest.raises(ValueError, match=r"waypoints\[2\]"):
        SplineCurve([[0, 0, 0], [1, 0, 0], [1, 0, 0], [2, 1, 0]])


def test_composite_joins_continuity_and_corners() -> None:
    comp = CURVES["composite"]
    lengths = [c.length for c in comp.curves]
    joins = np.cumsum(lengths)[:-1]
    np.testing.assert_allclose(comp.joins, joins)
    for j in joins:
        assert np.min(np.abs(comp.breakpoints() - j)) < 1e-12
        np.testing.assert_allclose(comp.position(j - 1e-12), comp.position(j), atol=1e-11)
    assert comp.length == pytest.approx(sum(lengths))
    with pytest.raises(ValueError, match=r"segments\[1\]: starts"):
        Composite([Line([0, 0, 0], [1, 0, 0]), Line([1, 1e-6, 0], [2, 0, 0])])
    corner = Composite([Line([0, 0, 0], [1, 0, 0]), Line([1, 0, 0], [1, 1, 0])])
    np.testing.assert_allclose(corner.tangent([0.5, 1.0, 1.5]), [[1, 0, 0], [0, 1, 0], [0, 1, 0]])
    np.testing.assert_allclose(corner.tangent(2.0), [0, 1, 0])
    np.testing.assert_allclose(corner.breakpoints(), [0.0, 1.0, 2.0])
    nested = Composite([corner, Line([1, 1, 0], [1, 1, 1])])
    np.testing.assert_allclose(nested.breakpoints(), [0.0, 1.0, 2.0, 3.0])


# ------------------------------------------------------------------------------ orientation


def orientation_laws() -> dict[str, OrientationLaw]:
    q = lambda e: mat_to_quat(euler_to_mat(e))  # noqa: E731
    return {
        "fixed": FixedOrientation([0.9, 0.1, -0.3, 0.2]),
        "euler_zyz": EulerOrientation([0.1, 0.4, -0.2], [1.2, 1.0, 0.5]),
        "euler_xyz": EulerOrientation([0.1, 0.4, -0.2], [-0.5, 1.3, 2.0], convention="xyz"),
        "euler_poly": EulerOrientation(
            coefficients=[[0.1, 0.2, 0.3], [0.5, -1.0, 0.2], [0.0, 0.8, -0.4]], convention="zyx"
        ),
        "slerp": SlerpOrientation(
            [(0.0, q([0, 0.5, 0])), (0.3, q([0.4, 0.9, 0.2])), (1.0, q([1.5, 0.2, -0.6]))]
        ),
        "tangent": TangentOrientation((0.1, 0.2, 1.0), tilt=0.3, travel=-0.2),
        "frenet": TangentOrientation(use_frenet=True, tilt=0.1),
    }


LAWS = orientation_laws()
CASES = [
    (law, curve)
    for law in LAWS
    for curve in ("arc", "helix", "spline3d", "composite", "closed")
    # Frenet needs curvature everywhere: not on lines, nor at natural spline ends.
    if law != "frenet" or curve in ("arc", "helix", "closed")
]


@pytest.mark.parametrize(("law", "curve"), CASES)
def test_omega_s_matches_finite_difference_of_rotation(law: str, curve: str) -> None:
    c, o = CURVES[curve], LAWS[law]
    s = interior(c, 161, 1e-5)
    s = s[np.min(np.abs(s[:, None] - o.breakpoints(c)[None, :]), axis=1, initial=1.0) > 1e-5]
    w = o.omega_s(s, c)
    # The forward difference log(R(s+h) R(s)^T)/h is second-order accurate at s + h/2.
    h = 1e-6
    fd = so3_log(o.rotation(s + h, c) @ np.swapaxes(o.rotation(s, c), -1, -2)) / h
    np.testing.assert_allclose(o.omega_s(s + h / 2, c), fd, atol=1e-6)
    h = 2e-6
    cen = so3_log(o.rotation(s + h, c) @ np.swapaxes(o.rotation(s - h, c), -1, -2)) / (2 * h)
    np.testing.assert_allclose(w, cen, atol=1e-7)
    # At the ends (one-sided in the finite-difference fallback): quadratic extrapolation.
    d = 1e-4
    for end, step in ((0.0, d), (c.length, -d)):
        w1, w2, w3 = o.omega_s(end + step * np.arange(1, 4), c)
        np.testing.assert_allclose(o.omega_s(end, c), 3 * w1 - 3 * w2 + w3, atol=1e-6)


@pytest.mark.parametrize("law", list(LAWS))
def test_rotations_are_orthonormal_and_vectorized(law: str) -> None:
    c, o = CURVES["spline3d"], LAWS[law]
    s = np.random.default_rng(1).uniform(0, c.length, 9)
    R = o.rotation(s, c)
    assert R.shape == (9, 3, 3)
    np.testing.assert_allclose(
        R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=1e-13
    )
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-13)
    np.testing.assert_allclose(np.stack([o.rotation(x, c) for x in s]), R, atol=1e-13)
    w = o.omega_s(s, c)
    np.testing.assert_allclose(np.stack([o.omega_s(x, c) for x in s]), w, atol=1e-9)
    assert o.rotation(float(s[0]), c).shape == (3, 3)
    assert o.omega_s(float(s[0]), c).shape == (3,)


def test_euler_and_slerp_hit_their_ends_and_keys() -> None:
    c = CURVES["helix"]
    e = LAWS["euler_zyz"]
    np.testing.assert_allclose(e.rotation(0.0, c), euler_to_mat([0.1, 0.4, -0.2]), atol=1e-15)
    np.testing.assert_allclose(e.rotation(c.length, c), euler_to_mat([1.2, 1.0, 0.5]), atol=1e-14)
    sl = LAWS["slerp"]
    for f, q in zip(sl.fractions, sl.quats, strict=True):
        np.testing.assert_allclose(sl.rotation(f * c.length, c), quat_to_mat(q), atol=1e-13)
    np.testing.assert_allclose(sl.breakpoints(c), [0.3 * c.length])


def test_tangent_orientation_frame_conventions() -> None:
    line = Line([0, 0, 0], [1, 0, 0])
    R = TangentOrientation().rotation(0.5, line)
    np.testing.assert_allclose(R, [[1, 0, 0], [0, -1, 0], [0, 0, -1]], atol=1e-15)  # z down
    tilt = TangentOrientation(tilt=0.2).rotation(0.5, line)
    np.testing.assert_allclose(tilt[:, 0], [1, 0, 0], atol=1e-15)  # work angle keeps x
    np.testing.assert_allclose(tilt, R @ Rotation.from_euler("x", 0.2).as_matrix(), atol=1e-15)
    trav = TangentOrientation(travel=0.3).rotation(0.5, line)
    np.testing.assert_allclose(trav[:, 1], R[:, 1], atol=1e-15)  # travel angle keeps y
    arc = Arc([0, 0, 0], [0, 0, 1], [1, 0, 0], 1.0)
    Rf = TangentOrientation(use_frenet=True).rotation(0.0, arc)
    np.testing.assert_allclose(Rf[:, 2], [1, 0, 0], atol=1e-15)  # z = -principal normal
    with pytest.raises(ValueError, match="curvature vanishes"):
        ToolPath(line, TangentOrientation(use_frenet=True))
    with pytest.raises(ValueError, match="parallel to the tangent"):
        ToolPath(Line([0, 0, 0], [0, 0, 1]), TangentOrientation())


# ------------------------------------------------------------------------------------ ToolPath


def test_path_pose_twist_and_breakpoints() -> None:
    c = CURVES["composite"]
    path = ToolPath(c, LAWS["slerp"], speed_law=Trapezoidal(4.0, 0.25))
    s = np.linspace(0.0, path.length, 50)
    pos, quat = path.pose(s)
    assert pos.shape == (50, 3) and quat.shape == (50, 4)
    assert np.all(quat[:, 0] >= 0)
    np.testing.assert_allclose(quat_to_mat(quat), path.rotation(s), atol=1e-14)
    T = path.transform(s)
    np.testing.assert_allclose(T[:, :3, 3], pos)
    np.testing.assert_allclose(T[:, :3, :3], path.rotation(s))
    d = path.dpose_ds(s)
    assert d.shape == (50, 6)
    np.testing.assert_allclose(d[:, :3], c.tangent(s))
    law = path.speed_law
    np.testing.assert_allclose(path.twist(s), law.speed(s, path.length)[:, None] * d)
    np.testing.assert_allclose(path.twist(s[0]), np.zeros(6))  # trapezoidal starts at rest
    const = ConstantSpeed(duration=2.0)
    np.testing.assert_allclose(path.twist(s, const), path.length / 2.0 * d)
    plain = ToolPath(c, LAWS["fixed"])
    np.testing.assert_allclose(plain.twist(s), plain.dpose_ds(s))  # s(t) = t: sdot = 1
    assert plain.duration() == pytest.approx(path.length)
    assert path.duration() == 4.0
    bps = path.breakpoints()
    np.testing.assert_allclose(bps, np.unique(np.r_[c.breakpoints(), 0.3 * c.length]))
    grid = path.pose(s.reshape(5, 10))
    assert grid[0].shape == (5, 10, 3) and grid[1].shape == (5, 10, 4)
    assert path.dpose_ds(s.reshape(5, 10)).shape == (5, 10, 6)
    p1, q1 = path.pose(0.7)
    assert p1.shape == (3,) and q1.shape == (4,)
    assert path.twist(0.7).shape == (6,)


def test_scalar_memo_returns_independent_copies() -> None:
    path = ToolPath(CURVES["spline3d"], LAWS["tangent"])
    s = 0.123
    pos, quat = path.pose(s)
    d = path.dpose_ds(s)
    pos[:] = 0.0
    quat[:] = 0.0
    d[:] = 0.0
    np.testing.assert_allclose(path.pose(s)[0], path.position(np.array([s]))[0])
    np.testing.assert_allclose(path.pose(s)[1], path.pose(np.array([s]))[1][0])
    np.testing.assert_allclose(path.dpose_ds(s), path.dpose_ds(np.array([s]))[0])


settings_fast = settings(max_examples=25, deadline=None)


def gentle(p: list[tuple[float, float, float]]) -> bool:
    """Waypoints without tiny chords or hairpins (which give a spline a cusp)."""
    d = np.diff(np.asarray(p, dtype=float), axis=0)
    n = np.linalg.norm(d, axis=1)
    if np.min(n) < 0.05:
        return False
    cos_turn = np.sum(d[1:] * d[:-1], axis=1) / (n[1:] * n[:-1])
    return bool(np.all(cos_turn > -0.5))


@settings_fast
@given(
    radius=st.floats(0.05, 2.0),
    angle=st.floats(0.1, 6.0) | st.floats(-6.0, -0.1),
    normal=st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda v: np.linalg.norm(v) > 0.1),
)
def test_property_arc_is_unit_speed_with_constant_curvature(
    radius: float, angle: float, normal: tuple[float, float, float]
) -> None:
    n = np.asarray(normal) / np.linalg.norm(normal)
    start = np.cross(n, [0.3, -0.5, 0.8])
    start = radius * start / np.linalg.norm(start) + 0.2 * n
    arc = Arc([0.0, 0.0, 0.0], n, start, angle)
    s = np.linspace(0, arc.length, 33)
    np.testing.assert_allclose(np.linalg.norm(arc.tangent(s), axis=-1), 1.0, atol=1e-13)
    np.testing.assert_allclose(np.linalg.norm(arc.curvature_vector(s), axis=-1), 1 / radius)
    np.testing.assert_allclose(np.linalg.norm(arc.position(s) - 0.2 * n, axis=-1), radius)
    w = TangentOrientation(reference_normal=n).omega_s(s, arc)  # frame spins about the normal
    np.testing.assert_allclose(w, np.sign(angle) * np.broadcast_to(n, w.shape) / radius, atol=1e-9)


@settings_fast
@given(
    pts=st.lists(st.tuples(*[st.floats(-1, 1)] * 3), min_size=3, max_size=6).filter(gentle),
    frac=st.lists(st.floats(0, 1), min_size=1, max_size=8),
)
def test_property_spline_is_arc_length_and_vectorized(
    pts: list[tuple[float, float, float]], frac: list[float]
) -> None:
    c = SplineCurve(pts)
    s = np.asarray(frac) * c.length
    np.testing.assert_allclose(np.linalg.norm(c.tangent(s), axis=-1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.stack([c.position(x) for x in s]), c.position(s), atol=1e-12)
    assert c.length >= np.linalg.norm(np.asarray(pts[-1]) - pts[0]) - 1e-12
    np.testing.assert_allclose(c.position(c.waypoint_s), np.asarray(pts, float), atol=1e-9)


# ------------------------------------------------------------------------------ from dict


def test_path_from_dict_builds_all_types() -> None:
    d = {
        "curve": {
            "type": "composite",
            "segments": [
                {"type": "line", "start_mm": [500, 0, 300], "end": [0.9, 0.0, 0.3]},
                {
                    "type": "arc",
                    "center": [0.9, 0.2, 0.3],
                    "normal": [0, 0, 1],
                    "start": [0.9, 0.0, 0.3],
                    "angle_deg": 90,
                },
                {
                    "type": "spline",
                    "waypoints": [[1.1, 0.2, 0.3], [1.2, 0.4, 0.35], [1.1, 0.6, 0.3]],
                },
            ],
        },
        "orientation": {
            "type": "tangent",
            "reference_normal": [0, 0, 1],
            "tilt_deg": 10,
            "travel": 0.05,
        },
        "speed_law": {"type": "constant", "duration": 5.0},
    }
    path = path_from_dict(d)
    segs = path.curve.curves
    assert isinstance(segs[1], Arc) and segs[1].angle == pytest.approx(math.pi / 2)
    np.testing.assert_allclose(segs[0].start, [0.5, 0, 0.3])
    assert path.orientation.tilt == pytest.approx(math.radians(10))
    assert path.duration() == 5.0
    helix = path_from_dict(
        {
            "curve": {
                "type": "helix",
                "center": [0, 0, 0],
                "axis": [0, 0, 1],
                "radius_mm": 100,
                "pitch": 0.02,
                "turns": 2,
                "start_angle_deg": 30,
            },
            "orientation": {"type": "fixed", "euler_deg": [10, 20, 30], "convention": "xyz"},
        }
    )
    assert helix.curve.radius == pytest.approx(0.1)
    np.testing.assert_allclose(
        helix.rotation(0.0),
        Rotation.from_euler("xyz", [10, 20, 30], degrees=True).as_matrix(),
        atol=1e-14,
    )
    sl = path_from_dict(
        {
            "curve": {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
            "orientation": {
                "type": "slerp",
                "keys": [
                    {"at": 0.0, "euler_deg": [0, 90, 0]},
                    {"at": 0.5, "quat": [1, 0, 0, 0]},
                    {"at": 1.0, "euler": [0.1, 0.2, 0.3], "convention": "zyx"},
                ],
            },
        }
    )
    np.testing.assert_allclose(sl.rotation(0.5), np.eye(3), atol=1e-14)
    np.testing.assert_allclose(
        sl.rotation(1.0), Rotation.from_euler("ZYX", [0.1, 0.2, 0.3]).as_matrix(), atol=1e-14
    )
    eu = path_from_dict(
        {
            "curve": {"type": "spline", "waypoints_mm": [[0, 0, 0], [100, 50, 0], [200, 0, 0]]},
            "orientation": {"type": "euler", "start_deg": [0, 0, 0], "end_deg": [0, 90, 0]},
        }
    )
    np.testing.assert_allclose(eu.rotation(eu.length), euler_to_mat([0, np.pi / 2, 0]), atol=1e-14)
    poly = path_from_dict(
        {
            "curve": {
                "type": "arc",
                "center": [0, 0, 0],
                "normal": [0, 0, 1],
                "start": [1, 0, 0],
                "angle": -1.0,
            },
            "orientation": {
                "type": "euler",
                "convention": "zyz",
                "coefficients_deg": [[0, 10, 0], [90, 0, 0]],
            },
        }
    )
    np.testing.assert_allclose(
        poly.rotation(poly.length), euler_to_mat(np.radians([90, 10, 0])), atol=1e-14
    )


def test_path_from_dict_takes_the_speed_law_from_the_scene() -> None:
    d = {
        "curve": {"type": "line", "start": [0, 0, 0], "end": [2, 0, 0]},
        "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
    }
    path = path_from_dict(d, speed_law=ConstantSpeed(duration=4.0))
    np.testing.assert_allclose(path.twist(1.0)[:3], [0.5, 0, 0])
    with pytest.raises(ValueError, match=r"path\.speed_law: given here and by the scene"):
        path_from_dict(
            {**d, "speed_law": {"type": "constant", "speed": 1.0}},
            speed_law=ConstantSpeed(speed=2.0),
        )


BAD = [
    (
        {
            "curve": {
                "type": "composite",
                "segments": [
                    {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
                    {"type": "line", "strat": [1, 0, 0], "end": [2, 0, 0]},
                ],
            },
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
        },
        r"path\.curve\.segments\[1\]\.strat: unknown key for type line; fix: did you mean 'start'",
    ),
    (
        {
            "curve": {
                "type": "composite",
                "segments": [
                    {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
                    {
                        "type": "arc",
                        "center": [1, 1, 0],
                        "normal": [0, 0, 1],
                        "start": [1, 0, 0],
                        "angle": 1.0,
                        "angle_deg": 57,
                    },
                ],
            },
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
        },
        r"path\.curve\.segments\[1\]\.angle_deg: given together with 'angle'; "
        r"fix: keep one: 'angle' \[rad\] or 'angle_deg' \[deg\]",
    ),
    (
        {
            "curve": {
                "type": "composite",
                "segments": [
                    {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
                    {"type": "line", "start": [1, 0.01, 0], "end": [2, 0, 0]},
                ],
            },
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
        },
        r"path\.curve\.segments\[1\]: starts 0\.01 m from the end of segments\[0\].*fix: start it",
    ),
    (
        {
            "curve": {"type": "circle", "center": [0, 0, 0]},
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
        },
        r"path\.curve\.type: unknown value 'circle'; fix: use one of line, arc",
    ),
    (
        {
            "curve": {
                "type": "helix",
                "center": [0, 0, 0],
                "axis": [0, 0, 1],
                "radius": -0.1,
                "pitch": 0.0,
                "turns": 1,
            },
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
        },
        r"path\.curve\.radius: must be > 0",
    ),
    (
        {
            "curve": {"type": "line", "start": [0, 0], "end": [1, 0, 0]},
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
        },
        r"path\.curve\.start: must be \[x, y, z\] of finite numbers, got \[0, 0\]",
    ),
    (
        {
            "curve": {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
            "orientation": {"type": "fixed", "euler_deg": [0, 0, 0], "convention": "zxz"},
        },
        r"path\.orientation\.convention: unknown value 'zxz'; "
        r"fix: did you mean 'zyz'\? \(use one of zyz, xyz, zyx\)",
    ),
    (
        {
            "curve": {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0], "euler": [0, 0, 0]},
        },
        r"path\.orientation\.quat: given together with euler",
    ),
    (
        {
            "curve": {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
            "orientation": {
                "type": "slerp",
                "keys": [
                    {"at": 0.0, "quat": [1, 0, 0, 0]},
                    {"at": 0.0, "quat": [0, 1, 0, 0]},
                    {"at": 1.0, "quat": [0, 1, 0, 0]},
                ],
            },
        },
        r"path\.orientation\.keys\[1\]\.at: 0\.0 does not increase",
    ),
    (
        {
            "curve": {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
            "orientation": {"type": "tangent", "tilt_degs": 10},
        },
        r"path\.orientation\.tilt_degs: unknown key for type tangent; fix: did you mean 'tilt_deg'",
    ),
    (
        {
            "curve": {"type": "line", "start": [0, 0, 1], "end": [0, 0, 2]},
            "orientation": {"type": "tangent"},
        },
        r"path\.orientation: reference_normal is parallel to the tangent at s = 0",
    ),
    (
        {"curve": {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]}},
        r"path\.orientation: missing; fix: add 'orientation'",
    ),
    (
        {
            "curve": {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
            "speed_law": {"type": "constant", "duration": -5},
        },
        r"path\.speed_law\.duration: must be > 0",
    ),
    (
        {
            "curve": {"type": "spline", "waypoints": [[0, 0, 0], [1, 0, 0]], "closed": "yes"},
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
        },
        r"path\.curve\.closed: must be true or false, got 'yes'",
    ),
    (
        {
            "curve": {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
            "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
            "orientaton": {},
        },
        r"path\.orientaton: unknown key; fix: did you mean 'orientation'",
    ),
]


@pytest.mark.parametrize(("d", "pattern"), BAD)
def test_bad_dicts_name_the_field_and_the_fix(d: dict, pattern: str) -> None:
    with pytest.raises(ValueError, match=pattern) as info:
        path_from_dict(d)
    assert "fix:" in str(info.value)


def test_misspelled_curve_key_gives_one_line_with_did_you_mean() -> None:
    d = {
        "curve": {
            "type": "composite",
            "segments": [
                {"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]},
                {
                    "type": "arc",
                    "center": [1, 1, 0],
                    "normal": [0, 0, 1],
                    "strat_mm": [1000, 0, 0],
                    "angle_deg": 90,
                },
            ],
        },
        "orientation": {"type": "fixed", "quat": [1, 0, 0, 0]},
    }
    with pytest.raises(ValueError) as info:
        path_from_dict(d)
    msg = str(info.value)
    assert "\n" not in msg
    field, problem = msg.split(": ", 1)
    assert field == "path.curve.segments[1].strat_mm"
    assert problem == (
        "unknown key for type arc; fix: did you mean 'start_mm'? (valid keys: angle, "
        "angle_deg, angle_rad, center, center_mm, normal, start, start_mm, type)"
    )


def test_misspelled_curve_key_in_a_scene_file_names_the_file(tmp_path) -> None:
    text = (ROOT / "scenes" / "paper_puma560.yaml").read_text()
    text = text.replace("../models/", f"{ROOT}/models/").replace("radius: 1.5", "raduis: 1.5")
    assert "raduis: 1.5" in text  # the shipped scene still has the helix this test edits
    scene = tmp_path / "typo.yaml"
    scene.write_text(text)
    with pytest.raises(SceneError) as info:
        load_scene(scene)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(
        f"{scene}: path.curve.raduis: unknown key for type helix; fix: did you mean 'radius'?"
    )


# ----------------------------------------------------------------------------- speed laws


def test_constant_speed() -> None:
    paper = ConstantSpeed(speed=1.0)
    assert paper.duration(5.0) == 5.0
    np.testing.assert_allclose(paper.arc_length([0, 2.5, 5, 7], 5.0), [0, 2.5, 5, 5])
    by_time = ConstantSpeed(duration=4.0)
    np.testing.assert_allclose(by_time.speed(np.zeros(3), 2.0), 0.5)
    assert float(by_time.time(1.0, 2.0)) == pytest.approx(2.0)
    assert np.ndim(by_time.speed(0.3, 2.0)) == 0
    with pytest.raises(ValueError, match="exactly one"):
        ConstantSpeed()
    with pytest.raises(ValueError, match="exactly one"):
        ConstantSpeed(duration=1.0, speed=1.0)
    with pytest.raises(ValueError, match="speed"):
        ConstantSpeed(speed=0.0)


def test_trapezoidal_profile() -> None:
    law, L = Trapezoidal(6.0, 0.2), 2.0
    t = np.linspace(0, 6.0, 601)
    s = law.arc_length(t, L)
    assert s[0] == 0.0 and s[-1] == pytest.approx(L)
    assert np.all(np.diff(s) > 0)
    np.testing.assert_allclose(law.time(s, L), t, atol=1e-12)
    # sdot(s(t)) is ds/dt
    sdot = law.speed(s, L)
    fd = np.gradient(s, t)
    np.testing.assert_allclose(sdot[5:-5], fd[5:-5], atol=2e-3)
    assert sdot[0] == 0.0 and sdot[-1] == pytest.approx(0.0, abs=1e-7)
    assert np.all(sdot[1:-1] > 0)
    np.testing.assert_allclose(sdot.max(), L / (6.0 * 0.8))
    tri = Trapezoidal(2.0, 0.5)
    np.testing.assert_allclose(tri.arc_length(1.0, 1.0), 0.5)
    with pytest.raises(ValueError, match="accel_fraction"):
        Trapezoidal(1.0, 0.6)


def test_speed_law_from_dict() -> None:
    assert isinstance(speed_law_from_dict({"type": "constant", "speed": 1.0}), ConstantSpeed)
    tr = speed_law_from_dict({"type": "trapezoidal", "duration": 6.0, "accel_fraction": 0.2})
    assert tr.to_dict() == {"type": "trapezoidal", "duration": 6.0, "accel_fraction": 0.2}
    assert speed_law_from_dict(ConstantSpeed(duration=5.0).to_dict()).duration(1.0) == 5.0
    cases = [
        ({"type": "constant"}, r"speed_law: type constant needs exactly one"),
        ({"type": "constant", "speed": 1, "duration": 2}, r"exactly one.*fix:"),
        ({"type": "constant", "speed": "fast"}, r"speed_law\.speed: must be a number, got 'fast'"),
        ({"type": "trapezoidal", "duration": 6.0}, r"speed_law\.accel_fraction: missing"),
        (
            {"type": "trapezoidal", "duration": 6.0, "accel_fraction": 0.7},
            r"speed_law\.accel_fraction: must be <= 0\.5",
        ),
        ({"type": "constant", "speed": 1.0, "sped": 2}, r"speed_law\.sped: unknown key"),
        ({"type": "cubic"}, r"speed_law\.type: unknown value 'cubic'; fix: use one of"),
        ("constant", r"speed_law: must be a mapping, got str"),
    ]
    for d, pattern in cases:
        with pytest.raises(ValueError, match=pattern):
            speed_law_from_dict(d)


def test_a_spline_with_a_negligible_curvature_term_builds():
    """Hypothesis found it: a waypoint x of 2e-151 made the leading coefficient of the
    inflection quadratic 1e-151, which overflowed np.roots; it now counts as zero."""
    c = SplineCurve([(0.0, 0.125, 1.0), (0.0, 0.0, 0.0), (2.2732182492265863e-151, 1.0, 0.0)])
    assert np.isfinite(c.length) and c.length > 2.0
    np.testing.assert_allclose(np.linalg.norm(c.tangent(np.linspace(0, c.length, 9)), axis=-1), 1)
