"""Robust placement (issue 22): the tolerance a placement survives, the robust search, and
the independent check of its answer.

The independent check scores installation errors drawn with another seed than the
search's (half on the tolerance ball's surface, half inside) by the serial reference
(``evaluate_with_base`` on the written branch), not by the search's batched fitness.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml

from placement.errors import OptionError, SceneError
from placement.fitness.evaluation import evaluate, evaluate_with_base
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_angle, rot_z
from placement.scene.optimizer_section import optimizer_from_dict
from placement.scene.result import result_dict
from placement.scene.scene import load_scene
from placement.search.config import OptimizerConfig, with_options
from placement.search.optimize import optimize
from placement.search.tolerance import (
    DEFAULT,
    RobustTolerance,
    ShiftScorer,
    assess,
    ball_points,
    kind_of,
    shift_poses,
    worst_within,
)

ROOT = Path(__file__).resolve().parents[1]
PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
CHECK_SEED = 0x5EED  # unlike the search's (the scene seed) and the adversary's streams


def floor_scenes() -> list[Path]:
    """The shipped scenes whose optimizer section asks for the floor mode."""
    out = []
    for f in sorted((ROOT / "scenes").glob("*.yaml")):
        raw = yaml.safe_load(f.read_text())
        if (raw.get("optimizer") or {}).get("mode") == "floor":
            out.append(f)
    return out


def check_shifts(k: int, count: int, seed: int = CHECK_SEED) -> np.ndarray:
    """``count`` normalized errors: half inside the unit ball, half on its surface."""
    rng = np.random.default_rng(seed)
    d = rng.standard_normal((count, k))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    inner = count // 2
    d[:inner] *= rng.uniform(0.0, 1.0, (inner, 1)) ** (1.0 / k)
    return d


def independent_check(scene, ev, branch, mode, tolerance, count):
    """The serial reference at ``count`` shifts of the placement: (feasible count, worst)."""
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    scales = tolerance.scales(kind_of(mode))
    poses = shift_poses(base, check_shifts(len(scales), count), scales)
    # paths 2.. on their best branch from the shifted base, as the search scores them
    free = tuple(dataclasses.replace(p, placement=type(p.placement)()) for p in scene.other_paths)
    scene = dataclasses.replace(scene, other_paths=free)
    values = [
        evaluate_with_base(scene, poses[i], branch=branch, dense=False).fitness
        for i in range(count)
    ]
    return int(np.count_nonzero(np.array(values) > 0)), float(min(values)), len(values)


@pytest.fixture(scope="module")
def pipe():
    return load_scene(PIPE)


# --- the ball and the shifts ------------------------------------------------------------


def test_planar_shifts_are_in_the_base_frame():
    """x, y in the mount plane along the base's own axes, yaw about its normal."""
    yaw = np.radians(30.0)
    base = Pose(np.array([1.0, 2.0, 0.5]), rot_z(yaw))
    tol = RobustTolerance(5.0, 0.5)
    p = shift_poses(base, np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]), tol.scales("planar"))
    np.testing.assert_allclose(p.pos[0] - base.pos, 5e-3 * np.array([np.cos(yaw), np.sin(yaw), 0]))
    np.testing.assert_allclose(
        p.pos[1] - base.pos, 5e-3 * np.array([-np.sin(yaw), np.cos(yaw), 0]), atol=1e-15
    )
    np.testing.assert_allclose(p.pos[2], base.pos)
    np.testing.assert_allclose(p.rot[2], rot_z(yaw + np.radians(0.5)), atol=1e-15)
    assert float(mat_angle(p.rot[0], base.rot)) == pytest.approx(0.0, abs=1e-12)


def test_full_shifts_bound_position_and_angle():
    base = Pose(np.zeros(3), rot_z(0.3))
    tol = RobustTolerance(2.0, 1.0)
    d = ball_points(6, 20, 10, seed=1)
    p = shift_poses(base, d, tol.scales("full"))
    assert np.all(np.linalg.norm(p.pos, axis=1) <= 2e-3 + 1e-12)
    assert np.all(mat_angle(p.rot, base.rot) <= np.radians(1.0) + 1e-12)
    # several bases at once: base-major, the same shifts
    many = shift_poses(
        Pose(np.stack([base.pos] * 2), np.stack([base.rot] * 2)), d, tol.scales("full")
    )
    np.testing.assert_allclose(many.pos[len(d) :], p.pos)


def test_ball_points_hold_the_axis_extremes_and_are_seeded():
    d = ball_points(3, 8, 4, seed=0)
    assert d.shape == (6 + 8 + 4, 3)
    np.testing.assert_array_equal(d[:6], np.vstack([np.eye(3), -np.eye(3)]))
    r = np.linalg.norm(d, axis=1)
    np.testing.assert_allclose(r[:14], 1.0)
    assert np.all(r[14:] < 1.0)
    np.testing.assert_array_equal(d, ball_points(3, 8, 4, seed=0))
    assert not np.array_equal(d, ball_points(3, 8, 4, seed=1))


# --- the settings -----------------------------------------------------------------------


def test_the_robust_section(tmp_path):
    f = tmp_path / "s.yaml"
    assert OptimizerConfig().robust == "auto" and OptimizerConfig().robust_tolerance is None
    assert OptimizerConfig(mode="floor").robust_tolerance == DEFAULT == RobustTolerance(5, 0.5)
    assert optimizer_from_dict({}, f).robust == "auto"
    assert optimizer_from_dict({"robust": "auto"}, f).robust == "auto"
    assert optimizer_from_dict({"robust": "none"}, f).robust is None
    assert optimizer_from_dict({"robust": None}, f).robust is None
    got = optimizer_from_dict({"robust": {"position_mm": 2, "yaw_deg": 0.2}}, f).robust
    assert got == RobustTolerance(2.0, 0.2)
    assert optimizer_from_dict({"robust": {"position_mm": 3}}, f).robust == RobustTolerance(3, 0)
    for bad, field in [
        ({"position_mm": -1}, r"optimizer\.robust\.position_mm"),
        ({"position_mm": 0}, r"optimizer\.robust\.position_mm"),
        ({"path_mm": 1}, r"optimizer\.robust.*path_mm"),
        ("5 mm", r"optimizer\.robust: must be auto, none or a mapping"),
    ]:
        with pytest.raises(SceneError, match=field):
            optimizer_from_dict({"robust": bad}, f)


def test_the_robust_option():
    cfg = OptimizerConfig()
    assert with_options(cfg, robust="none").robust is None
    assert with_options(cfg, robust=False).robust is None
    assert with_options(cfg, robust={"position_mm": 1}).robust == RobustTolerance(1.0, 0.0)
    assert with_options(cfg, robust=None).robust == "auto"  # None keeps the value
    assert with_options(cfg, robust="auto").robust == "auto"
    for bad in ({"position_mm": -1}, {"mm": 1}, 5, {"position_mm": 0, "yaw_deg": 0}):
        with pytest.raises(OptionError, match="robust"):
            with_options(cfg, robust=bad)


# --- the tolerance a placement survives (item 1) ----------------------------------------


def test_the_shipped_pipe_placement_is_fragile_and_the_adversary_shows_where(pipe):
    """The issue's finding (4 of 8 shifts of 5 mm fail): the adversary finds a failing
    installation inside 5 mm / 0.5 deg, and the serial reference agrees it fails; at the
    survivable error it reports, the reference passes every independent shift."""
    ev = evaluate(pipe, dense=False)
    assert ev.feasible
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    r = assess(pipe, base, ev.q_start, "planar")
    assert r.worst_ammvr_within == 0.0 and not r.survives
    assert 0.0 < r.position_mm < 5.0 and r.yaw_deg == pytest.approx(r.position_mm / 10)
    assert r.nominal_ammvr == pytest.approx(ev.ammvr, rel=1e-9)
    # the worst shift found fails by the reference too
    d = np.concatenate([r.worst_shift[:2] * 1e-3, np.radians(r.worst_shift[2:])])
    worst = shift_poses(base, d / DEFAULT.scales("planar"), DEFAULT.scales("planar"))[0]
    assert not evaluate_with_base(pipe, worst, branch=ev.branch, dense=False).feasible
    # inside the survivable error, every independent shift passes
    inside = RobustTolerance(r.position_mm, r.yaw_deg)
    ok, low, n = independent_check(pipe, ev, ev.branch, "floor", inside, 8)
    assert n == 8 and ok == 8 and low > 0.0
    d = r.to_dict()
    assert d["position_mm"] == r.position_mm and d["tolerance"] == {
        "position_mm": 5.0,
        "yaw_deg": 0.5,
    }
    assert "survives" in r.summary() and "fails a check" in r.summary()


def test_the_adversary_beats_the_axis_samples(pipe):
    """The refined worst is at most the worst of the axis extremes and the seeded
    directions it starts from."""
    ev = evaluate(pipe, dense=False)
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    scorer = ShiftScorer(pipe)
    scales = DEFAULT.scales("planar") * 0.01  # small: everything passes, the value is graded
    start = ball_points(3, 48, 16, seed=0)
    f0 = scorer.shifted(base, ev.q_start, start, scales)
    assert np.all(f0 > 0)
    worst, d = worst_within(scorer, base, ev.q_start, scales, seed=0)
    assert 0.0 < worst <= f0.min() and np.linalg.norm(d) <= 1.0 + 1e-12


# --- the robust search (item 2) ---------------------------------------------------------


def test_a_small_robust_search_survives_an_independent_check(pipe):
    """The default-run case of the done-when check: a small multistart on the pipe scene
    (a reduced budget) with the default tolerance; its answer passes 16 independent
    shifts, reports its survivable error, and prints its price beside the nominal optimum."""
    from placement.cli.optimize import format_summary

    cfg = with_options(pipe.optimizer, samples=300, starts=2, local_iterations=6)
    res = optimize(pipe, cfg)
    r = res.robustness
    assert res.feasible and r.robust_search and r.survives
    assert r.position_mm >= 5.0 and r.worst_ammvr_within > 0.0
    assert r.nominal_optimum >= res.best.evaluation.ammvr and r.price_pct >= 0.0
    ok, low, n = independent_check(
        pipe, res.best.evaluation, res.best.stored.branch, "floor", DEFAULT, 16
    )
    assert (ok, n) == (16, 16) and low > 0.0
    d = result_dict(res)["robustness"]
    assert d["robust_search"] and d["survives_tolerance"] and d["price_pct"] == r.price_pct
    text = format_summary(res, [])
    assert "robustness  survives" in text and "for robustness" in text


def test_robust_none_is_the_nominal_search(pipe):
    """robust: none runs the nominal search and still reports its survivable error."""
    cfg = with_options(pipe.optimizer, samples=200, starts=1, local_iterations=3, robust="none")
    res = optimize(pipe, cfg)
    assert res.config.robust is None
    r = res.robustness
    assert not r.robust_search and r.nominal_optimum is None and r.price_pct is None
    assert r.nominal_ammvr == pytest.approx(res.best.evaluation.ammvr, rel=1e-9)
    assert "for robustness" not in "\n".join(r.summary_lines())


def test_evaluate_prints_and_writes_the_robustness(capsys):
    import json

    from placement.cli.main import main

    main(["evaluate", str(PIPE), "--json"])
    d = json.loads(capsys.readouterr().out)
    assert d["robustness"]["kind"] == "planar" and d["robustness"]["position_mm"] < 5.0
    main(["evaluate", str(PIPE)])
    assert "robustness survives" in capsys.readouterr().out


@pytest.mark.slow
@pytest.mark.parametrize("path", floor_scenes(), ids=lambda p: p.stem)
def test_every_floor_scene_default_optimize_survives_64_shifts(path):
    """The done-when check: the default optimize of every shipped floor-mode scene writes
    a placement feasible under 64 independent 5 mm / 0.5 deg errors (32 on the ball's
    surface, 32 inside), reporting its survivable error and its price."""
    scene = load_scene(path)
    assert scene.optimizer.mode == "floor" and scene.optimizer.robust_tolerance == DEFAULT
    res = optimize(scene, scene.optimizer)
    r = res.robustness
    assert r.robust_search and r.survives and r.position_mm >= 5.0
    assert r.price_pct is not None and r.price_pct >= -1e-9
    ok, low, n = independent_check(
        scene, res.best.evaluation, res.best.stored.branch, "floor", DEFAULT, 64
    )
    assert (ok, n) == (64, 64) and low > 0.0


def test_the_floor_scenes_are_found():
    assert {p.stem for p in floor_scenes()} >= {"pipe_weld_puma560", "cut_contour_puma560"}


def test_the_robust_flag(capsys):
    from placement.cli.main import main
    from placement.cli.optimize import robust_flag

    assert robust_flag(None) is None and robust_flag("none") == "none"
    assert robust_flag("2,0.2") == {"position_mm": 2.0, "yaw_deg": 0.2}
    for bad, says in [("5mm", "is not none, auto or MM,DEG"), ("-1,0", "must be 'auto', 'none'")]:
        code = main(["optimize", str(PIPE), f"--robust={bad}", "--output", "/dev/null"])
        err = capsys.readouterr().err
        assert code == 2 and "--robust" in err and says in err, err


@pytest.mark.slow
def test_optimize_in_place_writes_the_robust_answer_over_a_fragile_stored_one(tmp_path, capsys):
    """The stored pipe placement has the better nominal AMMVR but fails inside 5 mm: the
    write-back compares worst values within the tolerance, so the robust answer is written
    (not 'kept the stored placement'), with its robustness in the result file."""
    import json

    from placement.cli.main import main

    text = PIPE.read_text().replace("../models/", f"{ROOT}/models/")
    scene = tmp_path / "pipe.yaml"
    scene.write_text(text)
    result = tmp_path / "r.json"
    argv = ["optimize", str(scene), "--samples", "300", "--starts", "2", "--result", str(result)]
    code = main([*argv, "--quiet"])
    out, err = capsys.readouterr()
    assert "kept the stored placement" not in err, err
    assert "for robustness" in out and "robustness  survives" in out
    d = json.loads(result.read_text())
    assert d["robustness"]["robust_search"] and d["robustness"]["survives_tolerance"]
    assert load_scene(scene).placement.pos.tolist() == d["base"]["pos"]
    assert code in (0, 1) and ("FAIL" in out + err) == (code == 1)
