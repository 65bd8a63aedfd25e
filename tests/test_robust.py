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
    margins,
    offset_problem,
    project,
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


def check_shifts(k: int, count: int, seed: int = CHECK_SEED, path_dims: int = 0) -> np.ndarray:
    """``count`` normalized errors: half inside the unit ball, half on its surface (each
    block, base and path offset, on its own sphere or inside its own ball)."""
    rng = np.random.default_rng(seed)
    d = rng.standard_normal((count, k))
    inner = count // 2
    blocks = [(0, k)] if not path_dims else [(0, k - path_dims), (k - path_dims, k)]
    for lo, hi in blocks:
        d[:, lo:hi] /= np.linalg.norm(d[:, lo:hi], axis=1, keepdims=True)
        d[:inner, lo:hi] *= rng.uniform(0.0, 1.0, (inner, 1)) ** (1.0 / (hi - lo))
    return d


def independent_check(scene, ev, branch, mode, tolerance, count):
    """The serial reference (``evaluate_with_base``, hence ``evaluate_at`` on the written
    branch) at ``count`` shifts of the placement: (feasible count, worst, count); a part
    tolerance moves the paths (``offset_problem``: a new path, the cell unmoved)."""
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    scales = tolerance.scales(kind_of(mode))
    nb = len(scales) - tolerance.path_dims
    d = check_shifts(len(scales), count, path_dims=tolerance.path_dims)
    poses = shift_poses(base, d[:, :nb], scales[:nb])
    # paths 2.. on their best branch from the shifted base, as the search scores them
    free = tuple(dataclasses.replace(p, placement=type(p.placement)()) for p in scene.other_paths)
    scene = dataclasses.replace(scene, other_paths=free)
    values = []
    for i in range(count):
        moved = offset_problem(scene, d[i, nb:] * scales[nb:]) if nb < len(scales) else scene
        values.append(evaluate_with_base(moved, poses[i], branch=branch, dense=False).fitness)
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
    part = optimizer_from_dict({"robust": {"path_tolerance_mm": 1}}, f).robust
    assert part == RobustTolerance(0, 0, 1.0) and part.path_dims == 3
    np.testing.assert_allclose(part.scales("planar"), [0, 0, 0, 1e-3, 1e-3, 1e-3])
    assert RobustTolerance(5, 0.5).path_dims == 0 and len(DEFAULT.scales("full")) == 6
    for bad, field in [
        ({"position_mm": -1}, r"optimizer\.robust\.position_mm"),
        ({"position_mm": 0}, r"optimizer\.robust\.position_mm"),
        ({"path_tolerance_mm": -1}, r"optimizer\.robust\.path_tolerance_mm"),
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
    got = with_options(cfg, robust={"position_mm": 1, "path_tolerance_mm": 2}).robust
    assert got == RobustTolerance(1.0, 0.0, 2.0)
    assert with_options(cfg, robust=None).robust == "auto"  # None keeps the value
    assert with_options(cfg, robust="auto").robust == "auto"
    for bad in (
        {"position_mm": -1},
        {"mm": 1},
        5,
        {"position_mm": 0, "yaw_deg": 0},
        {"path_tolerance_mm": -1},
    ):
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
        "path_tolerance_mm": 0.0,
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
    # the margins of the runner-ups (up to 3), in the summary and in the result file
    others = [c for c in res.runner_ups[:3] if c.evaluation.feasible]
    assert len(r.runner_ups) == len(others)
    for m, c in zip(r.runner_ups, others, strict=True):
        assert m.nominal_ammvr == pytest.approx(c.evaluation.ammvr, rel=1e-9)
        assert 0.0 <= m.worst_ammvr_within <= m.nominal_ammvr and 0.0 <= m.scale <= 2.0
        assert (m.worst_ammvr_within > 0.0) == (m.scale >= 1.0)
    assert len(d["runner_ups"]) == len(others)
    if others:
        assert "margins     of the other basins" in text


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
    assert robust_flag("2,0.2,1") == {"position_mm": 2.0, "yaw_deg": 0.2, "path_tolerance_mm": 1}
    for bad, says in [
        ("5mm", "is not none, auto or MM,DEG"),
        ("1,2,3,4", "is not none, auto or MM,DEG"),
        ("-1,0", "must be 'auto', 'none'"),
    ]:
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


# --- the part tolerance (path_tolerance_mm) ---------------------------------------------


def test_a_part_offset_is_the_path_moved_with_the_cell_put(pipe):
    """The scorer's path offsets (scored at T(-v) T_base with the collision check moved
    back) equal the reference: a problem whose path is moved (offset_problem), scored
    serially at the unshifted base. The collision check tells them from a base shift of
    the opposite sign, which would carry the cell along."""
    ev = evaluate(pipe, dense=False)
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    tol = RobustTolerance(3.0, 0.3, 3.0)
    scales = tol.scales("planar")
    scorer = ShiftScorer(pipe, path_dims=3)
    d = np.random.default_rng(1).uniform(-0.6, 0.6, (6, 6))
    got = scorer.shifted(base, ev.q_start, d, scales)
    ref = []
    for row in d:
        b = shift_poses(base, row[None, :3], scales[:3])[0]
        moved = offset_problem(pipe, row[3:] * scales[3:])
        ref.append(evaluate_with_base(moved, b, branch=ev.branch, dense=False).fitness)
    np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-12)
    assert 0 < np.count_nonzero(got) < len(d)  # both verdicts occur
    # the kinematics are those of the base moved the other way (collision-blind)
    blind = dataclasses.replace(pipe, collisions=None)
    v = d[0, 3:] * scales[3:]
    a = evaluate_with_base(offset_problem(blind, v), base, branch=ev.branch, dense=False)
    b = evaluate_with_base(blind, Pose(base.pos - v, base.rot), branch=ev.branch, dense=False)
    assert a.fitness == pytest.approx(b.fitness, rel=1e-9)


def test_the_product_ball_keeps_each_block_within_its_own_ball():
    d = ball_points(6, 20, 10, seed=2, path_dims=3)
    base, path = np.linalg.norm(d[:, :3], axis=1), np.linalg.norm(d[:, 3:], axis=1)
    assert np.all(base <= 1 + 1e-12) and np.all(path <= 1 + 1e-12)
    np.testing.assert_allclose(base[12:32], 1.0)  # surface: both blocks on their spheres
    np.testing.assert_allclose(path[12:32], 1.0)
    p = project(np.array([[3.0, 0, 0, 0, 4.0, 0], [0.1, 0, 0, 0, 0, 0.2]]), 3)
    np.testing.assert_allclose(p, [[1, 0, 0, 0, 1, 0], [0.1, 0, 0, 0, 0, 0.2]])


@pytest.mark.slow
def test_assess_with_a_part_tolerance_reports_the_part_error(pipe):
    """The pipe placement is fragile: with 1 mm of part offset besides 1 mm / 0.1 deg it
    fails inside the tolerance, the worst shift found fails by the reference too, and the
    summary names the part error."""
    ev = evaluate(pipe, dense=False)
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    tol = RobustTolerance(1.0, 0.1, 1.0)
    r = assess(pipe, base, ev.q_start, "planar", tol)
    assert not r.survives and r.path_mm == pytest.approx(r.position_mm)
    assert len(r.worst_shift) == 6 and "mm of part offset" in r.summary()
    assert r.to_dict()["tolerance"]["path_tolerance_mm"] == 1.0
    w = r.worst_shift
    b = shift_poses(base, np.array([[w[0] * 1e-3, w[1] * 1e-3, np.radians(w[2])]]), np.ones(3))[0]
    moved = offset_problem(pipe, w[3:] * 1e-3)
    assert not evaluate_with_base(moved, b, branch=ev.branch, dense=False).feasible


@pytest.mark.slow
def test_a_robust_search_with_a_part_tolerance_survives_an_independent_check(pipe):
    """A small robust search over 3 mm / 0.3 deg of base error and 1 mm of part offset:
    its answer passes 64 independent installations (base shifts and part offsets), each
    scored by the serial reference on a moved path."""
    tol = RobustTolerance(3.0, 0.3, 1.0)
    cfg = with_options(pipe.optimizer, samples=300, starts=2, local_iterations=6, robust=tol)
    res = optimize(pipe, cfg)
    r = res.robustness
    assert res.feasible and r.robust_search and r.survives and r.path_mm >= 1.0
    ok, low, n = independent_check(
        pipe, res.best.evaluation, res.best.stored.branch, "floor", tol, 64
    )
    assert (ok, n) == (64, 64) and low > 0.0


# --- the reports --------------------------------------------------------------------------


@pytest.mark.slow
def test_validate_prints_and_writes_the_robustness(capsys):
    """validate reports the survivable tolerance (item 1: optimize, evaluate and
    validate); --no-robustness leaves it out."""
    import json

    from placement.cli.main import main

    code = main(["validate", str(PIPE), "--json", "--dt", "0.005"])
    d = json.loads(capsys.readouterr().out)
    assert code == 0 and d["robustness"]["kind"] == "planar"
    assert d["robustness"]["position_mm"] < 5.0 and not d["robustness"]["survives_tolerance"]
    main(["validate", str(PIPE), "--dt", "0.005", "--no-robustness"])
    assert "robustness" not in capsys.readouterr().out


def test_the_margins_of_placements_follow_their_assessment(pipe):
    """margins (the runner-ups' figure, a lighter adversary) agrees with assess on the
    fragile stored placement: it fails inside the tolerance; an infeasible candidate is
    left out."""
    ev = evaluate(pipe, dense=False)
    cand = type("C", (), {"evaluation": ev})
    infeasible = type("C", (), {"evaluation": dataclasses.replace(ev, feasible=False)})
    got = margins(ShiftScorer(pipe), [cand, infeasible], "planar", DEFAULT)
    assert len(got) == 1
    m = got[0]
    assert m.worst_ammvr_within == 0.0 and m.scale < 1.0
    assert m.nominal_ammvr == pytest.approx(ev.ammvr, rel=1e-9)
    assert m.to_dict()["position_mm"] == pytest.approx(m.scale * 5.0)
    assert "survives" in m.summary()


# --- scenes not in the repository -------------------------------------------------------


def moved_task(path: Path, tmp_path: Path, seed: int) -> Path:
    """A scene that is not in the repository: the shipped cut contour's hole moved and
    resized (seeded), the floor region and travel angle following, no stored base."""
    rng = np.random.default_rng([seed, 0xC0DE])
    raw = yaml.safe_load(path.read_text())
    raw["robot"]["model"] = str((path.parent / raw["robot"]["model"]).resolve())
    dx, dy = rng.uniform(-0.15, 0.15, 2)
    height = float(rng.uniform(0.3, 0.5))
    radius = float(rng.uniform(0.06, 0.12))
    c = raw["path"]["curve"]
    c["center"] = [float(dx), float(dy), height]
    c["start"] = [float(dx) + radius, float(dy), height]
    c["angle_deg"] = float(rng.uniform(200, 320))
    raw["path"]["orientation"]["travel_deg"] = float(rng.uniform(0, 10))
    box = raw["optimizer"]["floor"]["region"]["box"]
    box["x"] = [float(dx) - 1.0, float(dx) - 0.25]
    box["y"] = [float(dy) - 0.6, float(dy) + 0.6]
    raw.pop("base", None)
    raw["name"] = f"moved_cut_{seed}"
    out = tmp_path / f"moved_cut_{seed}.yaml"
    out.write_text(yaml.safe_dump(raw))
    return out


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_robust_answers_hold_on_scenes_not_in_the_repository(seed, tmp_path):
    """Seeded variants of a cutting task (hole position, size, height, arc, travel angle):
    the default robust search's answer (a reduced budget) passes 64 independent
    5 mm / 0.5 deg installations by the serial reference."""
    scene = load_scene(moved_task(ROOT / "scenes" / "cut_contour_puma560.yaml", tmp_path, seed))
    cfg = with_options(scene.optimizer, samples=400, starts=3, local_iterations=8)
    res = optimize(scene, cfg)
    assert res.feasible, f"variant {seed}: no feasible placement in the region"
    r = res.robustness
    assert r.robust_search and r.survives and r.position_mm >= 5.0
    ok, low, n = independent_check(
        scene, res.best.evaluation, res.best.stored.branch, "floor", DEFAULT, 64
    )
    assert (ok, n) == (64, 64) and low > 0.0


def test_a_moved_task_is_a_new_scene(tmp_path):
    """The generator of the scenes above: seeded, each a valid scene with its own path."""
    a = load_scene(moved_task(ROOT / "scenes" / "cut_contour_puma560.yaml", tmp_path, 1))
    b = load_scene(moved_task(ROOT / "scenes" / "cut_contour_puma560.yaml", tmp_path, 2))
    assert a.optimizer.mode == "floor" and not a.placement.given
    assert not np.allclose(a.path.position(0.0), b.path.position(0.0))
