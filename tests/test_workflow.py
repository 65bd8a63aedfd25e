"""The one workflow (search, validate, fall back) and the diagnosis when nothing passes.

Scenes built for these tests (tests/data): a torch along a line that runs into a tangent
arc with a tangent tool (the orientation's rate jumps at the join), and an S-shaped
spline too fast for the joint accelerations.
"""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
import yaml

from placement.cli.main import main as cli_main
from placement.errors import SceneError
from placement.geometry.rotations import mat_angle, so3_log
from placement.path.curves import Arc, Composite, Line
from placement.path.orientation import BlendedOrientation, SlerpOrientation, TangentOrientation
from placement.path.path import ToolPath
from placement.path.speed_law import ConstantSpeed
from placement.scene.path_section import path_from_dict
from placement.scene.result import result_dict
from placement.scene.scene import load_scene
from placement.workflow.diagnosis import Diagnosis, _by_speed, junctions, problem_junctions
from placement.workflow.solve import Verdict, solve

from conftest import ROOT

DATA = ROOT / "tests" / "data"
TORCH = DATA / "torch_line_arc.yaml"
S_CURVE = DATA / "s_curve_fast.yaml"
PAPER = ROOT / "scenes" / "paper_puma560.yaml"
RADIUS = 0.1  # of the torch scene's arc [m]


def _line_arc(radius: float = RADIUS) -> Composite:
    """A 0.15 m line along +x into a tangent quarter arc of ``radius``, in the plane z = 0.4."""
    return Composite(
        [
            Line([0.0, 0.2, 0.4], [0.15, 0.2, 0.4]),
            Arc(
                center=[0.15, 0.2 - radius, 0.4],
                normal=[0.0, 0.0, -1.0],
                start=[0.15, 0.2, 0.4],
                angle=math.pi / 2,
            ),
        ]
    )


def _scene_copy(tmp_path, src, name, edit):
    """A copy of a test scene (model path absolute) with ``edit(raw)`` applied."""
    raw = yaml.safe_load(src.read_text())
    raw["robot"]["model"] = str((src.parent / raw["robot"]["model"]).resolve())
    raw["name"] = name
    edit(raw)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


# ---------------------------------------------------------------- the blend


@pytest.mark.parametrize("blend", [0.02, 0.005])
def test_blended_tangent_rate_is_continuous_and_its_deviation_bounded(blend):
    """The tangent law's rate jumps by 1/r where the line meets the arc; blended, it is
    continuous (no step between samples 1 um apart beyond the slope's share), the frame
    equals the law outside the zone, and inside it leaves the law by at most the angle the
    law turns over half the zone (h / r), and by a visible amount (it does blend)."""
    curve = _line_arc()
    law = TangentOrientation(travel=math.radians(10.0))
    blended = BlendedOrientation(law, blend)
    (zone,) = blended.zones(curve)
    h = blend / 2
    assert zone == pytest.approx([0.15 - h, 0.15 + h], abs=1e-12)
    s = np.linspace(0.0, curve.length, 400_001)
    step = float(s[1] - s[0])
    w, w0 = blended.omega_s(s, curve), law.omega_s(s, curve)
    jump0 = np.linalg.norm(np.diff(w0, axis=0), axis=1).max()
    assert jump0 == pytest.approx(1.0 / RADIUS, rel=1e-9), "the unblended rate jumps by 1/r"
    # The blend's slope is about (1/r) / blend, so a step of `step` changes it that much.
    slope = np.linalg.norm(np.diff(w, axis=0), axis=1).max() / step
    assert slope < 3.0 / (RADIUS * blend), slope
    for edge in zone:
        a, b = blended.omega_s(np.array([edge - 1e-9, edge + 1e-9]), curve)
        assert np.linalg.norm(a - b) < 1e-5, (edge, a, b)
    outside = (s < zone[0]) | (s > zone[1])
    R, R0 = blended.rotation(s, curve), law.rotation(s, curve)
    assert np.array_equal(R[outside], R0[outside])
    dev = mat_angle(R, R0)
    assert 0.05 * h / RADIUS < dev.max() <= h / RADIUS, dev.max()
    # omega_s is the derivative of the rotation (dR/ds = skew(omega) R) inside the zone.
    x = np.linspace(zone[0] + 1e-4, zone[1] - 1e-4, 41)
    d = 1e-7
    fd = so3_log(
        blended.rotation(x + d, curve) @ np.swapaxes(blended.rotation(x - d, curve), -1, -2)
    )
    assert np.abs(fd / (2 * d) - blended.omega_s(x, curve)).max() < 1e-4 / RADIUS


def test_blended_slerp_key_is_continuous():
    """A slerp key is a rate jump too; the blend makes it continuous at the key."""
    curve = Line([0.0, 0.0, 0.0], [0.5, 0.0, 0.0])
    law = SlerpOrientation(
        [(0.0, [1, 0, 0, 0]), (0.5, [0.9239, 0.3827, 0, 0]), (1.0, [1, 0, 0, 0])]
    )
    key = 0.25
    before, after = law.omega_s(np.array([key - 1e-9, key]), curve)
    assert np.linalg.norm(after - before) > 1.0
    blended = BlendedOrientation(law, 0.04)
    before, after = blended.omega_s(np.array([key - 1e-9, key]), curve)
    assert np.linalg.norm(after - before) < 1e-6
    assert len(blended.zones(curve)) == 1


def test_the_scene_reads_blend_mm():
    """blend_mm (or blend [m]) on a tangent or slerp law wraps it; elsewhere, or longer
    than the path, it is a one-line scene error."""
    base = {
        "curve": {
            "type": "composite",
            "segments": [
                {"type": "line", "start": [0, 0.2, 0.4], "end": [0.15, 0.2, 0.4]},
                {
                    "type": "arc",
                    "center": [0.15, 0.1, 0.4],
                    "normal": [0, 0, -1],
                    "start": [0.15, 0.2, 0.4],
                    "angle_deg": 90,
                },
            ],
        },
        "orientation": {"type": "tangent", "blend_mm": 20},
    }
    path = path_from_dict(base)
    assert isinstance(path.orientation, BlendedOrientation)
    assert path.orientation.blend == pytest.approx(0.02)
    assert isinstance(path.orientation.inner, TangentOrientation)
    bad = [
        ({"type": "fixed", "quat": [1, 0, 0, 0], "blend_mm": 20}, "blend_mm"),
        ({"type": "tangent", "blend_mm": 0}, "path.orientation.blend_mm"),
        ({"type": "tangent", "blend": 2.0}, "longer than the path"),
    ]
    for orientation, words in bad:
        with pytest.raises((SceneError, ValueError)) as err:
            path_from_dict({**base, "orientation": orientation})
        assert words in str(err.value) and "\n" not in str(err.value), str(err.value)


# ---------------------------------------------------------------- junctions


def test_junctions_are_found_from_the_path():
    """The line-arc join of the tangent tool: named by segment kinds, at s = 0.15 m, the
    rate jumping by 1/r; a corner of two lines: its tangent turns 90 deg; none with a
    blend or a fixed tool on a smooth curve."""
    tangent = ToolPath(_line_arc(), TangentOrientation())
    (j,) = junctions(tangent)
    assert j.s == pytest.approx(0.15)
    assert j.where == "path.curve.segments[0] (line) -> segments[1] (arc)"
    assert j.rate_jump == pytest.approx(1.0 / RADIUS, rel=1e-5)
    assert j.tangent_jump < 1e-6
    assert "blend_mm: 20" in j.message() and "573 deg/m" in j.message()
    assert junctions(ToolPath(_line_arc(), BlendedOrientation(TangentOrientation(), 0.02))) == []
    corner = Composite([Line([0, 0, 0], [0.2, 0, 0]), Line([0.2, 0, 0], [0.2, 0.2, 0])])
    fixed = load_scene(PAPER).path.orientation
    (c,) = junctions(ToolPath(corner, fixed))
    assert math.degrees(c.tangent_jump) == pytest.approx(90.0)
    assert "round the corner" in c.message()
    assert junctions(load_scene(PAPER).path) == [], "a helix with an Euler law is smooth"


# ---------------------------------------------------------------- the workflow


def _torch(tmp_path, **orientation):
    def edit(raw):
        raw["path"]["orientation"].update(orientation)

    return load_scene(_scene_copy(tmp_path, TORCH, "torch", edit))


def test_the_torch_junction_is_diagnosed_and_nothing_passes(tmp_path):
    """At 4 s no placement follows the tangent tool's turn at the join: the verdict fails
    and its diagnosis names the junction and the blend, and the slower duration."""
    scene = _torch(tmp_path)
    res = solve(scene, scene.optimizer)
    v = res.validation
    assert isinstance(v, Verdict) and res.feasible and not v.passed
    assert "joint_acceleration" in v.failed
    d = v.diagnosis
    assert d is not None and d.binds == "joint_acceleration"
    assert d.s == pytest.approx(0.15, abs=0.005), "it binds at the join"
    (j,) = d.junctions
    assert j.s == pytest.approx(0.15)
    text = "\n".join(d.lines())
    assert "segments[0] (line) -> segments[1] (arc)" in text and "blend_mm: 20" in text
    assert d.min_duration is not None and d.min_duration > 10 * d.duration
    assert f"speed.duration >= {math.ceil(d.min_duration * 100) / 100:.2f} s" in text
    saved = result_dict(res)["validation"]
    assert saved["passed"] is False and saved["diagnosis"]["junctions"][0]["s"] == j.s


@pytest.mark.slow
def test_the_blend_turns_the_junction_into_a_duration(tmp_path):
    """With blend_mm: 20 the junction is gone; what binds then is the speed, and the
    diagnosis's duration is within 2x of 4 s, not the unblended ~70 s."""
    scene = _torch(tmp_path, blend_mm=20)
    res = solve(scene, scene.optimizer)
    d = res.validation.diagnosis
    if res.validation.passed:  # a placement passes at 4 s: the blend alone was enough
        assert d is None
        return
    assert d is not None and d.junctions == ()
    assert d.needs_duration and 4.0 < d.min_duration < 8.0, d.min_duration
    assert "speed.duration >=" in d.lines()[-1]


def test_an_acceleration_bound_spline_gets_its_duration(tmp_path):
    """The S-curve at 1.5 s: joint accelerations bind, no junction; the message gives the
    duration of the best placement's spline, and at that duration a placement passes."""
    scene = load_scene(S_CURVE)
    res = solve(scene, scene.optimizer)
    d = res.validation.diagnosis
    assert not res.validation.passed and d is not None
    assert d.binds == "joint_acceleration" and d.junctions == ()
    assert 1.5 < d.min_duration < 10.0
    slowest = math.ceil(d.min_duration * 100) / 100
    assert d.fixes() == [
        f"the best placement's spline keeps within the joint speed and acceleration limits "
        f"from a duration of {d.min_duration:.2f} s (now 1.50 s); fix: speed.duration >= "
        f"{slowest:.2f} s"
    ]
    slower = dataclasses.replace(scene, speed_law=ConstantSpeed(duration=slowest))
    again = solve(slower, slower.optimizer)
    assert again.validation.passed, again.validation.failed
    acc = again.validation.report.check("joint_acceleration").figures["max_fraction"]
    assert 0.5 < acc <= 1.0, "the duration given is about the slowest that passes"


def test_a_failing_best_falls_back_to_a_passing_basin_with_a_dense_evaluation():
    """The paper scene searched under the paper's node checks only (``checks:
    spline_limits: false``) with a short search: the best placement (AMMVR ~1.74) fails
    the joint accelerations the replay checks; the best passing other basin is reported,
    densely evaluated (no NaN deviation), with a note saying why, and the failed one is
    not a runner-up."""
    paper = load_scene(PAPER)
    scene = dataclasses.replace(
        paper, options=dataclasses.replace(paper.options, spline_limits=False)
    )
    res = solve(scene, dataclasses.replace(scene.optimizer, samples=3000, starts=3))
    v = res.validation
    assert v.passed and v.fallback, [a.why() for a in v.attempts]
    first, chosen = v.attempts[0], v.attempts[v.chosen]
    assert not first.passed and first.ammvr > chosen.ammvr == res.best.evaluation.ammvr
    ev = res.best.evaluation
    assert np.isfinite(ev.max_position_deviation) and np.isfinite(ev.max_orientation_deviation)
    assert ev.max_position_deviation <= scene.tolerance.position
    note = v.note()
    assert note.startswith(f"the best (AMMVR {first.ammvr:.4f}) fails {first.why()}")
    assert f"wrote the best that passes, AMMVR {chosen.ammvr:.4f} ({chosen.label})" in note
    assert first.why().startswith(first.failed[0] + " at t=")
    assert all(c.evaluation.ammvr != first.ammvr for c in res.runner_ups)
    assert res.candidates[0] is res.best
    saved = json.loads(json.dumps(result_dict(res)["validation"]))
    assert saved["chosen"] == chosen.label and saved["note"] == note
    assert [t["passed"] for t in saved["tried"]] == [a.passed for a in v.attempts]


def test_the_command_line_writes_nothing_and_prints_the_diagnosis(tmp_path, capsys):
    """`placement optimize` on the torch: exit 1, no file, the fix and the best placement."""
    scene = _scene_copy(tmp_path, TORCH, "torch", lambda raw: None)
    before = sorted(p.name for p in tmp_path.iterdir())
    result = tmp_path / "torch.json"
    assert cli_main(["optimize", str(scene), "--quiet", "--result", str(result)]) == 1
    err = capsys.readouterr().err
    assert "no placement found passes `placement validate`" in err and "nothing written" in err
    assert "blend_mm: 20" in err and "speed.duration >=" in err
    assert (
        "the best placement under the other checks" in err
        and "base pos [" in err
        and "q_start [" in err
    )
    assert "nan" not in err.lower()
    assert sorted(p.name for p in tmp_path.iterdir()) == before


@pytest.mark.parametrize("path", sorted((ROOT / "scenes").glob("*.yaml")), ids=lambda p: p.stem)
def test_no_shipped_scene_has_a_junction(path):
    """The shipped paths are smooth where it matters (the UR5e bead's line-arc joins are
    tangent and its nozzle fixed), so `placement optimize` warns of none before the
    search; the tangent check is exact at a join, not off by the arc's curvature."""
    scene = load_scene(path)
    assert problem_junctions(scene) == []
    joins = [p.path.curve for p in scene.paths if hasattr(p.path.curve, "joins")]
    if path.stem == "ur5e_dispense":
        assert joins and len(joins[0].joins) >= 4, "the bead has joins to check"


# ---------------------------------------------------------------- the benchmark scenes

BENCH = sorted((ROOT / "benchmarks" / "scenes").glob("*.yaml"))
"""The scenes of issue 16's kinds (docs/search.md, "One verdict: constrained best known")."""


@pytest.mark.parametrize("path", BENCH, ids=lambda p: p.stem)
def test_the_benchmark_scenes_load_and_only_the_unblended_torch_has_a_junction(path):
    """Each benchmark scene loads from its folder (models by relative path); the torch seam
    without a blend has exactly its line-arc join, the blended one none; the IRB fillet's
    two tangent-law joins are found as well (its slow speed is what lets it pass)."""
    scene = load_scene(path)
    found = problem_junctions(scene)
    expected = {"torch_line_arc_puma": 1, "irb2400_fillet_line_arc": 2}.get(path.stem, 0)
    assert len(found) == expected, [j.message() for j in found]
    for j in found:
        assert "blend_mm" in j.message() and j.rate_jump > 1.0
    assert len(BENCH) >= 4


def test_a_scene_given_by_speed_is_told_a_speed():
    """A constant law given by its speed (``speed: {type: constant, speed: 0.012}``) gets
    its fix as a speed (the path's length over the slowest duration, rounded down), the
    same diagnosis by duration as a duration (rounded up)."""
    by_speed = Diagnosis("joint_acceleration", "m", 0.25, (), 31.31, 99.81, "speed.speed", 0.37566)
    (fix,) = by_speed.fixes()
    assert fix.endswith("fix: speed.speed <= 0.003763 m/s"), fix
    assert 0.37566 / 0.003763 >= 99.81
    (fix,) = Diagnosis("joint_acceleration", "m", 0.25, (), 31.31, 99.811).fixes()
    assert fix.endswith("fix: speed.duration >= 99.82 s"), fix
    scene = load_scene(ROOT / "benchmarks" / "scenes" / "torch_line_arc_puma.yaml")
    assert _by_speed(scene.speed_law) and not _by_speed(load_scene(PAPER).speed_law)


# ---------------------------------------------------------------- a small feasible set


def test_a_small_feasible_set_gets_more_samples_until_every_start_has_one():
    """Where the limits leave a tiny feasible set (a ball holding ~0.4 % of the box), the
    multistart draws more samples (at most MORE_SAMPLES x as many again) until it has a
    feasible sample per start; where the set is large it draws exactly the samples asked,
    and where nothing is feasible it stops at the cap."""
    from placement.search.multistart import MORE_SAMPLES, run_multistart

    lo, hi = np.zeros(3), np.ones(3)
    centres = np.array([[0.2, 0.2, 0.2], [0.8, 0.2, 0.5], [0.3, 0.8, 0.7], [0.7, 0.7, 0.2]])

    def balls(x, radius):
        d = np.linalg.norm(x[:, None, :] - centres[None], axis=-1).min(axis=1)
        return np.clip(1.0 - d / radius, 0.0, None)

    kw = {"samples": 500, "starts": 8, "sigma": 0.05, "iterations": 3, "seed": 0}
    small = run_multistart(lambda x: balls(x, 0.06), lo, hi, **kw)
    assert small.samples > 500 and small.samples <= (1 + MORE_SAMPLES) * 500
    assert small.feasible_samples >= 8 or small.samples == (1 + MORE_SAMPLES) * 500
    assert len(small.runs) >= 4, "a start in each ball"
    large = run_multistart(lambda x: balls(x, 0.4), lo, hi, **kw)
    assert large.samples == 500 and large.feasible_samples >= 8
    none = run_multistart(lambda x: np.zeros(len(x)), lo, hi, **kw)
    assert none.samples == (1 + MORE_SAMPLES) * 500 and none.runs == ()
