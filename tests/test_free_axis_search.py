"""The free tool axis's search (issue 17 item 3): never below the fixed axis's search on
the same scene and seed (search.axis_search), the robust search turning the axis
(ShiftScorer with each candidate's theta), and runner-ups that carry their rotation.
"""

from __future__ import annotations

import copy
import dataclasses
from pathlib import Path

import numpy as np
import pytest

from placement.fitness.approximation import free_base
from placement.fitness.evaluation import evaluate, evaluate_at, evaluate_with_base, with_axis
from placement.geometry.pose import Pose
from placement.robot.kinematics import MujocoKinematics
from placement.scene.result import result_dict
from placement.scene.scene import scene_from_dict
from placement.scene.yaml_file import read_yaml
from placement.search.axis_search import fixed_axis, keep_best, lifted
from placement.search.base_modes import make_mode
from placement.search.optimize import optimize, with_options
from placement.search.result import candidate_problem
from placement.search.tolerance import (
    RobustTolerance,
    ShiftScorer,
    assess,
    offset_problem,
    shift_poses,
)

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / "scenes").glob("*.yaml"))
CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"
PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
REL = 1e-9
"""The free axis's AMMVR is >= the fixed axis's to this (relative)."""


def _raw(path: Path, free: bool, keep_base: bool = True, knots: int = 1) -> dict:
    raw = copy.deepcopy(read_yaml(path))
    if free:
        for p in raw.get("paths", [raw.get("path")]):
            p["orientation"] |= {"free_axis": True, "free_axis_knots": knots}
    if not keep_base:
        raw.pop("base", None)
    return raw


def _scene(path: Path, free: bool, keep_base: bool = True):
    return scene_from_dict(_raw(path, free, keep_base), path)


def _pair(path: Path, **options):
    """(fixed-axis result, free-axis result) of the same search settings on one scene."""
    fixed, free = _scene(path, False, False), _scene(path, True, False)
    a = optimize(fixed, with_options(fixed.optimizer, **options))
    b = optimize(free, with_options(free.optimizer, **options))
    return a, b


def _again(res, entry: dict) -> float:
    """The AMMVR of a reported placement (a ``Candidate.to_dict`` entry) evaluated anew from
    the entry alone (its base, branch, q_start and rotation), as ``evaluate`` would."""
    problem = candidate_problem(res.scene, entry)
    if res.config.mode == "free":
        kin = MujocoKinematics(problem.robot)
        q = np.array(entry["q_start"])
        base = free_base(problem.path, kin, q)
        assert np.allclose(base.pos, entry["base"]["pos"], atol=1e-12)
        return evaluate_at(problem, q, base, kinematics=kin, dense=False).ammvr
    base = Pose.from_quat(np.array(entry["base"]["pos"]), np.array(entry["base"]["quat"]))
    return evaluate_with_base(problem, base, branch=entry["branch"], dense=False).ammvr


def _never_below(a, b) -> None:
    fa, fb = a.best.evaluation.ammvr, b.best.evaluation.ammvr
    assert a.feasible and b.feasible
    assert fb >= fa * (1.0 - REL), (fa, fb)
    assert b.best.stored.axis_offset is not None and a.best.stored.axis_offset is None
    assert any(n.startswith("free tool axis: the fixed-axis search") for n in b.notes)
    # the answer's rotation, as written, reproduces its AMMVR
    assert _again(b, b.best.to_dict()) == pytest.approx(fb, rel=1e-12)


# --- the fixed-axis problem inside the free one -------------------------------------------


def test_the_fixed_axis_problem_is_the_scene_without_free_axis():
    free, plain = _scene(CUT, True), _scene(CUT, False)
    fixed = fixed_axis(free)
    assert type(fixed.path.orientation) is type(plain.path.orientation)
    assert evaluate(fixed, dense=False).ammvr == evaluate(plain, dense=False).ammvr
    raw = _raw(CUT, True)
    raw["path"]["orientation"]["free_axis_deg"] = [10, 90]
    raw.pop("base")
    narrow = scene_from_dict(raw, CUT)
    assert fixed_axis(narrow) is None  # 0 is no rotation of the free range
    mode = make_mode(free, "floor", floor=free.optimizer.floor)
    x = lifted(mode, np.array([[0.1, 0.2, 0.3]]))
    assert x.shape == (1, 4) and x[0, 3] == 0.0


# --- item 1/2: never below the fixed axis's search --------------------------------------


@pytest.mark.parametrize("robust", ["none", pytest.param("auto", marks=pytest.mark.slow)])
def test_a_small_free_axis_search_is_never_below_the_fixed_axis_search(robust):
    """The default-run case of the slow every-scene test: a tiny budget on the floor
    scene, seed 0; nominal in the default run, the default robust search slow."""
    scene = _scene(CUT, True, False)
    opts = {"samples": 60, "starts": 2, "local_iterations": 2, "robust": robust}
    b = optimize(scene, with_options(scene.optimizer, **opts))
    a = b.fixed_axis  # the fixed-axis search itself (the slow test holds it so)
    _never_below(a, b)
    r = b.robustness  # robust: the robust search ran, turning the axis (no nominal fallback)
    assert r is not None and r.robust_search == (robust == "auto")
    # the runner-ups carry their rotation: re-evaluated from the result file's entries
    d = result_dict(b)
    checked = 0
    for entry in d["runner_ups"]:
        assert len(entry["axis_offset"]) == 1
        assert _again(b, entry) == pytest.approx(entry["ammvr"], rel=REL)
        checked += 1
    assert checked == len(b.runner_ups) >= 1
    # step 3's rule: a turned answer worse on either figure gives way to the fixed one
    mode = make_mode(scene, "floor", floor=scene.optimizer.floor)
    low = dataclasses.replace(b.best.evaluation, ammvr=0.9 * a.best.evaluation.ammvr)
    worse = dataclasses.replace(b.best, evaluation=low)
    for turned, worst, fixed_worst in ((worse, None, None), (b.best, 0.1, 0.2)):
        kept, is_turned = keep_best(
            mode, turned, a.best, turned_worst=worst, fixed_worst=fixed_worst
        )
        assert not is_turned and kept.stored.axis_offset == ((0.0,),) and kept.x[-1] == 0.0
        assert kept.evaluation.ammvr == pytest.approx(a.best.evaluation.ammvr, rel=1e-12)
        assert kept.stored.branch == a.best.stored.branch
    assert keep_best(mode, b.best, a.best, turned_worst=0.2, fixed_worst=0.2)[1] is (
        b.best.evaluation.ammvr >= a.best.evaluation.ammvr
    )


@pytest.mark.slow
@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_the_free_axis_search_is_never_below_the_fixed_axis_search_on_every_scene(path):
    """Search against search, default settings and seed 0 (the scene's optimizer
    section; seed 0 forced), every shipped scene with free_axis: true in a copy."""
    a, b = _pair(path, seed=0)
    _never_below(a, b)
    # the free search's first stage is the fixed-axis search, answer for answer
    assert b.fixed_axis.best.evaluation.ammvr == a.best.evaluation.ammvr
    assert np.array_equal(b.fixed_axis.best.x, a.best.x)


# --- item 4: runner-ups carry theta --------------------------------------------------------


@pytest.mark.slow
def test_a_free_mode_runner_up_reevaluates_exactly_from_its_dict():
    """The paper scene (free mode, theta after q_s): a runner-up's dict holds q_start and
    its rotation, and the free base rebuilt from them gives its AMMVR."""
    path = ROOT / "scenes" / "paper_puma560.yaml"
    scene = _scene(path, True, False)
    res = optimize(scene, with_options(scene.optimizer, samples=400, starts=3, local_iterations=3))
    entries = result_dict(res)["runner_ups"]
    assert res.feasible and entries
    for entry in entries:
        assert len(entry["axis_offset"]) == 1
        assert _again(res, entry) == pytest.approx(entry["ammvr"], rel=REL)


# --- item 5: the robust search turns the axis --------------------------------------------


@pytest.fixture(scope="module")
def pipe_free():
    return _scene(PIPE, True)


def test_the_shift_scorer_turns_the_axis_as_the_moved_turned_path_scored_serially():
    """ShiftScorer with a candidate's rotation != 0 (and a part offset) equals the
    reference: the problem turned by it and moved by the offset, scored serially at the
    shifted base on the same branch. A law of 2 knots (a spin along s), since on these
    wrists a constant is undone by the last joint and would leave the values as they were."""
    law = scene_from_dict(_raw(PIPE, True, knots=2), PIPE)
    ev = evaluate(law, dense=False)
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    tol = RobustTolerance(3.0, 0.3, 3.0)
    scales = tol.scales("planar")
    scorer = ShiftScorer(law, path_dims=3)
    theta = (0.3, 0.9)
    turned = with_axis(law, [theta])
    q0 = evaluate(turned, dense=False)
    assert q0.feasible and abs(q0.ammvr - ev.ammvr) > 1e-3  # the spin changes the AMMVR
    d = np.random.default_rng(2).uniform(-0.6, 0.6, (4, 6))
    got = scorer.shifted(base, q0.q_start, d, scales, axis=(theta,))
    ref = []
    for row in d:
        b = shift_poses(base, row[None, :3], scales[:3])[0]
        moved = offset_problem(turned, row[3:] * scales[3:])
        ref.append(evaluate_with_base(moved, b, branch=q0.branch, dense=False).fitness)
    np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-12)
    assert np.count_nonzero(got) >= 2
    # a batch of placements at different rotations: each its own
    knots = np.array([[0.0, 0.0], theta])
    both = scorer.ball(
        Pose(np.stack([base.pos] * 2), np.stack([base.rot] * 2)),
        np.stack([ev.q_start, q0.q_start]), d[:2], scales, axis=(knots,),
    )  # fmt: skip
    np.testing.assert_allclose(both[1], got[:2], rtol=1e-12)
    plain = scorer.shifted(base, ev.q_start, d[:2], scales)
    np.testing.assert_allclose(both[0], plain, rtol=1e-12)
    assert not np.allclose(both[0], both[1])


@pytest.mark.slow
def test_a_robust_free_axis_search_runs_robust_and_its_answer_holds_at_its_rotation(pipe_free):
    scene = dataclasses.replace(pipe_free)
    res = optimize(scene, with_options(scene.optimizer, samples=120, starts=2, local_iterations=3))
    r = res.robustness
    assert res.feasible and r.robust_search
    assert not any("nominal search ran" in n for n in res.notes)
    # the robustness is that of the answer at its own rotation
    turned = with_axis(pipe_free, [res.best.stored.axis_offset[0]])
    ev = res.best.evaluation
    again = assess(
        turned, Pose.from_quat(ev.base_pos, ev.base_quat), ev.q_start, "planar", r.tolerance
    )
    assert again.worst_ammvr_within == pytest.approx(r.worst_ammvr_within, rel=1e-9, abs=1e-12)
