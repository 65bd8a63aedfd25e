"""The cycle time a placement allows (placement.fitness.cycle_time): analytic cases, replays of
the shipped placements within the limits (and 2 % faster outside them), finite differences."""

from __future__ import annotations

import dataclasses
import itertools
import json
import math

import numpy as np
import pytest

from placement.errors import NoTrajectoryError, OptionError, PlacementError
from placement.files import json_ready
from placement.fitness.cycle_time import (
    CycleTime,
    cell_cycle_time,
    cycle_time,
    cycle_times,
    joint_accel_limits,
    spline_cycle_time,
)
from placement.fitness.trajectory import SplineTrajectory
from placement.path.speed_law import Trapezoidal
from placement.scene.result import result_dict

from conftest import ROOT

SCENES = ("pipe_weld_puma560", "paper_puma560")
TOL = 1e-6  # relative excess allowed on the dense replay


@pytest.fixture(scope="module", params=SCENES)
def placed(request):
    """(scene, evaluation, cycle time) of a shipped scene's stored placement."""
    from placement.api import evaluate, load_scene

    scene = load_scene(ROOT / "scenes" / f"{request.param}.yaml")
    ev = evaluate(scene, dense=False)
    assert ev.feasible
    return scene, ev, cycle_time(scene, ev)


# --- an independent evaluation of the spline: its own Hermite coefficients ---------------


def _derivatives(nodes, s):
    """q' (M, n) and q'' (M, n) of the node spline at s (M,), written out independently of
    the module (Eq. 8-9: q = A + B x + C x^2 + D x^3); a point on a node takes the segment
    on its right (the last node: its left)."""
    sn = np.array([n.s for n in nodes])
    q = np.array([n.q for n in nodes])
    d = np.array([n.dq_ds for n in nodes])
    k = np.clip(np.searchsorted(sn, s, side="right") - 1, 0, len(sn) - 2)
    h = (sn[k + 1] - sn[k])[:, None]
    x = (s - sn[k])[:, None]
    c = 3 * (q[k + 1] - q[k]) / h**2 - (d[k + 1] + 2 * d[k]) / h
    dd = -2 * (q[k + 1] - q[k]) / h**3 + (d[k + 1] + d[k]) / h**2
    return d[k] + 2 * c * x + 3 * dd * x**2, 2 * c + 6 * dd * x


def _dense_s(nodes, per_segment=2000):
    """Arc lengths: every segment sampled uniformly, its ends approached from both sides."""
    sn = np.array([n.s for n in nodes])
    t = np.linspace(0.0, 1.0, per_segment + 1)
    s = [a + t * (b - a) for a, b in itertools.pairwise(sn)]
    eps = 1e-12 * sn[-1]
    return np.concatenate([*s, sn[1:-1] - eps])  # the left side of the inner nodes


def _profile(ct: CycleTime, s: np.ndarray, kind: str, scale: float = 1.0):
    """s_dot (M,) and s_ddot (M,) of a profile at s, its speeds scaled by ``scale``
    (time scaling: v -> k v, a -> k^2 a)."""
    L = ct.length
    if kind == "constant":
        return np.full(len(s), scale * ct.constant_speed), np.zeros(len(s))
    v, a = scale * ct.trapezoid_speed, scale**2 * ct.trapezoid_accel
    ramp = v**2 / (2 * a)
    sdot = np.minimum(np.sqrt(2 * a * np.clip(np.minimum(s, L - s), 0.0, None)), v)
    sddot = np.where(s < ramp, a, np.where(s > L - ramp, -a, 0.0))
    return sdot, sddot


def _worst(scene, nodes, ct, kind, scale=1.0):
    """max |q_dot| / limit and max |q_ddot| / limit over the dense replay."""
    s = _dense_s(nodes)
    d1, d2 = _derivatives(nodes, s)
    sdot, sddot = _profile(ct, s, kind, scale)
    qdot = d1 * sdot[:, None]
    qddot = d2 * sdot[:, None] ** 2 + d1 * sddot[:, None]
    if kind == "trapezoid":  # both sides of the two phase switches, where s_ddot jumps
        ramp = ct.trapezoid_ramp  # the same shape at every scale
        sw = np.array([ramp, ct.length - ramp])
        e1, e2 = _derivatives(nodes, sw)
        v, a = scale * ct.trapezoid_speed, scale**2 * ct.trapezoid_accel
        for sgn in (np.array([1.0, -1.0]), np.zeros(2)):
            qddot = np.vstack([qddot, e2 * v**2 + e1 * (sgn * a)[:, None]])
    amax = joint_accel_limits(scene.robot)
    return (
        float(np.max(np.abs(qdot) / scene.robot.speed_limits)),
        float(np.max(np.abs(qddot) / amax)),
    )


# --- analytic cases ------------------------------------------------------------------------


def _linear_nodes(k, length=2.0, count=5):
    """Nodes of q(s) = q0 + k s: the Hermite reproduces it, q' = k and q'' = 0 exactly."""
    s = np.linspace(0.0, length, count)
    q0 = np.array([0.1, -0.2, 0.3])
    return s, q0 + s[:, None] * k, np.broadcast_to(k, (count, len(k))).copy()


def test_constant_joint_rates_give_the_closed_form_bounds():
    """q' = k constant, q'' = 0: v* = min vmax/|k| (speed binds, at the fastest joint); the
    trapezoid is the classic one with a = min amax/|k| and v = min(v*, sqrt(a L))."""
    k = np.array([0.5, -2.0, 1.0])  # rad/m
    vmax, amax = np.array([1.0, 1.0, 3.0]), np.array([2.0, 4.0, 1.0])
    s, q, dq = _linear_nodes(k)
    ct = spline_cycle_time(s, q, dq, speed_limits=vmax, accel_limits=amax)
    v_star = float(np.min(vmax / np.abs(k)))  # 0.5 m/s, joint 2
    a_star = float(np.min(amax / np.abs(k)))  # 1.0 m/s^2, joint 3
    assert ct.constant_speed == pytest.approx(v_star, rel=1e-12)
    assert ct.constant_time == pytest.approx(2.0 / v_star, rel=1e-12)
    assert (ct.constant_limit.joint, ct.constant_limit.check) == (1, "speed")
    v = min(v_star, math.sqrt(a_star * 2.0))
    assert ct.trapezoid_speed == pytest.approx(v, rel=1e-9)
    assert ct.trapezoid_accel == pytest.approx(a_star, rel=1e-6)
    assert ct.trapezoid_time == pytest.approx(2.0 / v + v / a_star, rel=1e-9)
    assert ct.trapezoid_ramp == pytest.approx(v**2 / (2 * a_star), rel=1e-6)


def test_constant_curvature_binds_by_acceleration():
    """q = c s^2 / 2: q' = c s, q'' = c; v* = min(vmax / (|c| L), sqrt(amax / |c|)), here the
    acceleration binds (on the joint with the larger c)."""
    c, L = np.array([0.2, 1.5]), 1.0
    s = np.linspace(0.0, L, 4)
    q, dq = 0.5 * c * s[:, None] ** 2, c * s[:, None]
    vmax, amax = np.array([10.0, 10.0]), np.array([1.0, 0.6])
    ct = spline_cycle_time(s, q, dq, speed_limits=vmax, accel_limits=amax)
    expected = min(float(np.min(vmax / (np.abs(c) * L))), float(np.min(np.sqrt(amax / c))))
    assert expected == pytest.approx(math.sqrt(0.6 / 1.5))
    assert ct.constant_speed == pytest.approx(expected, rel=1e-12)
    assert (ct.constant_limit.joint, ct.constant_limit.check) == (1, "accel")


def test_the_interior_maximum_of_a_segment_is_found_with_one_sample():
    """One sample per segment (its two ends): |q'| peaks inside the single segment, at the
    vertex the module adds; a sampled-only bound would be 25 % too fast."""
    # q' = 1 - (2x - 1)^2 on [0, 1] (0 at both ends, 1 at x = 1/2) is the Hermite of
    # q(0) = 0, q(1) = 2/3 with q'(0) = q'(1) = 0.
    s, q, dq = np.array([0.0, 1.0]), np.array([[0.0], [2.0 / 3.0]]), np.zeros((2, 1))
    ct = spline_cycle_time(s, q, dq, speed_limits=np.array([1.0]), accel_limits=None,
                           samples_per_segment=1)  # fmt: skip
    assert ct.constant_speed == pytest.approx(1.0, rel=1e-12)
    assert ct.constant_limit.s == pytest.approx(0.5, rel=1e-12)
    assert not ct.accel_limited and ct.trapezoid_time == ct.constant_time


# --- the shipped placements: replays at the bound and 2 % above it -------------------------


@pytest.mark.parametrize("kind", ["constant", "trapezoid"])
def test_the_replay_at_the_bound_stays_within_the_limits_and_two_percent_faster_does_not(
    placed, kind
):
    scene, ev, ct = placed
    speed, accel = _worst(scene, ev.nodes, ct, kind)
    assert speed <= 1 + TOL and accel <= 1 + TOL
    assert max(speed, accel) > 1 - 1e-3  # the bound binds: it is the fastest
    speed, accel = _worst(scene, ev.nodes, ct, kind, scale=1.02)
    assert max(speed, accel) > 1.01


def test_the_limit_named_is_the_one_that_binds(placed):
    """At the joint and s the constant-speed limit names, that joint is at its limit (q''
    jumps at a node: the larger side)."""
    scene, ev, ct = placed
    lim = ct.constant_limit
    sides = np.array([lim.s, np.nextafter(lim.s, -np.inf)]) if lim.s > 0 else np.array([lim.s])
    d1, d2 = _derivatives(ev.nodes, sides)
    v = ct.constant_speed
    if lim.check == "speed":
        ratio = np.max(np.abs(d1[:, lim.joint])) * v / scene.robot.speed_limits[lim.joint]
    else:
        ratio = np.max(np.abs(d2[:, lim.joint])) * v**2 / joint_accel_limits(scene.robot)[lim.joint]
    assert ratio == pytest.approx(1.0, rel=1e-6)
    assert 0.0 <= ct.trapezoid_limit.s <= ct.length
    assert ct.trapezoid_limit.phase in ("up", "cruise", "down")


def test_finite_differences_of_the_replayed_spline_match_the_analytic_rates(placed):
    """q(t) of the spline replayed at v* (SplineTrajectory at s = v* t) and of the trapezoid
    (the Trapezoidal speed law of the CycleTime): central differences give q_dot and q_ddot
    = q'' s_dot^2 + q' s_ddot."""
    _, ev, ct = placed
    spline = SplineTrajectory(ev.nodes, ct.length, ct.constant_law())
    sn = np.array([n.s for n in ev.nodes])
    for law in (ct.constant_law(), ct.trapezoid_law()):
        T = law.duration(ct.length)
        trapezoid = law.to_dict()["type"] == "trapezoidal"
        expected = ct.trapezoid_time if trapezoid else ct.constant_time
        assert abs(T - expected) <= 1e-9 * expected
        h = 1e-4 * T
        t = np.linspace(0.02 * T, 0.98 * T, 301)
        s_mid = law.arc_length(t, ct.length)
        ramp_t = ct.trapezoid_speed / ct.trapezoid_accel
        # Away from the nodes and the phase switches, where q_ddot jumps.
        near = np.min(np.abs(s_mid[:, None] - sn[None, :]), axis=1) < 5 * h * ct.trapezoid_speed
        if trapezoid:
            near |= (np.abs(t - ramp_t) < 3 * h) | (np.abs(t - (T - ramp_t)) < 3 * h)
        t = t[~near]
        q = [spline.at_s(law.arc_length(tt, ct.length))[0] for tt in (t - h, t, t + h)]
        qdot_fd = (q[2] - q[0]) / (2 * h)
        qddot_fd = (q[2] - 2 * q[1] + q[0]) / h**2
        s = law.arc_length(t, ct.length)
        d1, d2 = _derivatives(ev.nodes, s)
        sdot = np.asarray(law.speed(s, ct.length))
        if trapezoid:
            a = ct.trapezoid_accel
            sddot = np.where(t < ramp_t, a, np.where(t > T - ramp_t, -a, 0.0))
        else:
            sddot = np.zeros(len(t))
        qdot = d1 * sdot[:, None]
        qddot = d2 * sdot[:, None] ** 2 + d1 * sddot[:, None]
        scale_v = np.max(np.abs(qdot))
        scale_a = np.max(np.abs(qddot))
        assert np.max(np.abs(qdot_fd - qdot)) <= 1e-6 * scale_v
        assert np.max(np.abs(qddot_fd - qddot)) <= 1e-4 * scale_a


def test_the_trapezoid_law_is_the_profile(placed):
    """The Trapezoidal speed law the CycleTime gives has its duration, cruise speed and
    acceleration."""
    _, _, ct = placed
    law = ct.trapezoid_law()
    assert isinstance(law, Trapezoidal)
    s = np.linspace(0, ct.length, 1001)
    assert float(np.max(law.speed(s, ct.length))) == pytest.approx(ct.trapezoid_speed, rel=1e-9)
    assert law.duration(ct.length) == pytest.approx(ct.trapezoid_time, rel=1e-12)
    t_ramp = ct.trapezoid_speed / ct.trapezoid_accel
    assert law.arc_length(t_ramp, ct.length) == pytest.approx(ct.trapezoid_ramp, rel=1e-9)


def test_denser_sampling_does_not_change_the_bounds(placed):
    """The maxima are exact (stationary points added): 4 or 256 samples per segment agree."""
    scene, ev, ct = placed
    coarse = cycle_time(scene, ev, samples_per_segment=4)
    fine = cycle_time(scene, ev, samples_per_segment=256)
    for c in (coarse, fine):
        assert c.constant_speed == pytest.approx(ct.constant_speed, rel=1e-9)
        assert c.trapezoid_time == pytest.approx(ct.trapezoid_time, rel=1e-3)


def test_the_cycle_time_is_json_ready_and_the_cell_sums_it(placed):
    _, _, ct = placed
    d = json.loads(json.dumps(json_ready(ct.to_dict()), allow_nan=False))
    assert d["constant"]["time"] == pytest.approx(ct.constant_time)
    assert d["trapezoid"]["limit"]["check"] in ("speed", "accel")
    cell = cell_cycle_time([ct, ct])
    assert cell.paths == 2
    assert cell.constant_time == pytest.approx(2 * ct.constant_time)
    assert cell.trapezoid_time == pytest.approx(2 * ct.trapezoid_time)


def test_a_two_path_placement_is_timed_path_by_path():
    """The shipped two-hole scene's placement: cycle_times gives one CycleTime per hole,
    each that of the hole's own evaluation, and the cell's total is their sum; cycle_time
    refuses the cell's evaluation."""
    from placement.api import evaluate, load_scene

    two = load_scene(ROOT / "scenes" / "cut_two_holes_puma560.yaml")
    ev = evaluate(two, dense=False)
    assert ev.feasible and len(ev.paths) == 2
    times = cycle_times(two, ev)
    assert len(times) == 2
    for t, e, p in zip(times, ev.paths, two.paths, strict=True):
        assert t.length == pytest.approx(p.path.length, rel=1e-9)
        assert t == cycle_time(p, e)
    cell = cell_cycle_time(times)
    assert cell.trapezoid_time == pytest.approx(sum(t.trapezoid_time for t in times))
    with_move = cell_cycle_time(times, moves=[1.5])
    assert with_move.constant_time == pytest.approx(cell.constant_time + 1.5)
    assert with_move.moves_time == 1.5 and cell.moves_time == 0.0
    with pytest.raises(OptionError, match=r"^evaluation: an evaluation of 2 paths; fix: "):
        cycle_time(two, ev)


# --- mistakes -----------------------------------------------------------------------------


@pytest.mark.parametrize("bad", [0, -3, 2.5, True, "32"])
def test_bad_samples_per_segment_is_an_option_error(placed, bad):
    scene, ev, _ = placed
    with pytest.raises(OptionError, match=r"^samples_per_segment: .*; fix: "):
        cycle_time(scene, ev, samples_per_segment=bad)


def test_an_infeasible_placement_has_no_cycle_time(placed):
    scene, ev, _ = placed
    bad = dataclasses.replace(ev, feasible=False, reason="joint 2 speed too high", nodes=[])
    with pytest.raises(NoTrajectoryError, match=r"infeasible .*joint 2 speed.*; fix: "):
        cycle_time(scene, bad)


def test_an_empty_cell_is_an_error():
    with pytest.raises(PlacementError, match=r"^times: empty; fix: "):
        cell_cycle_time([])
    with pytest.raises(PlacementError, match=r"^times\[0\]: "):
        cell_cycle_time([1.0])
    ct = spline_cycle_time(*_linear_nodes(np.ones(3)), speed_limits=np.ones(3),
                           accel_limits=np.ones(3))  # fmt: skip
    with pytest.raises(OptionError, match=r"^moves\[0\]: -1.0 is not a duration; fix: "):
        cell_cycle_time([ct], moves=[-1.0])


def test_the_commands_report_the_cycle_time(capsys, tmp_path):
    """evaluate --json, validate and the optimizer's result file carry the same figures as
    cycle_time() of the placement; a batch summary row carries the cell's trapezoid."""
    from placement import api
    from placement.cli.main import main
    from placement.fitness.evaluation import evaluate
    from placement.scene.scene import load_scene

    path = ROOT / "scenes" / "pipe_weld_puma560.yaml"
    scene = load_scene(path)
    ev = evaluate(scene, dense=False)
    want = cycle_time(scene, ev)
    assert main(["evaluate", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    got = out["cycle_time"]["paths"][0]
    assert got["trapezoid"]["time"] == pytest.approx(want.trapezoid_time, rel=1e-12)
    assert out["cycle_time"]["cell"]["trapezoid_time"] == pytest.approx(want.trapezoid_time)
    report = api.validate(scene)
    assert report.cycle_time.constant_time == pytest.approx(want.constant_time, rel=1e-12)
    assert report.to_dict()["cycle_time"]["trapezoid"]["time"] == pytest.approx(
        want.trapezoid_time, rel=1e-12
    )
    # The figures of the result file, not the tolerance or the replay: nominal, unvalidated.
    res = api.optimize(scene, samples=500, starts=2, seed=0, robust="none", validate=False)
    result = result_dict(res)
    best = cycle_time(scene, res.best.evaluation)
    assert result["cycle_time"]["cell"]["trapezoid_time"] == pytest.approx(best.trapezoid_time)
    from placement.runs.summary import trapezoid_time

    assert trapezoid_time(json.loads(json.dumps(json_ready(result)))) == pytest.approx(
        best.trapezoid_time
    )
