"""Several paths for one base: the fitness is the smallest AMMVR over the paths.

Built in code from the laser-cutting scene: its hole, and a second hole cut from the same
base (another arc on the sheet). Checked against the per-path serial evaluations and a
brute-force grid of floor placements.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from placement import api
from placement.errors import SceneError
from placement.fitness.evaluation import evaluate_with_base
from placement.fitness.problem import Placement
from placement.fitness.trajectory import JointMove, Placed
from placement.geometry.pose import Pose
from placement.scene.scene import load_scene
from placement.search.base_modes import make_mode
from placement.sim.validate import validate_cell

from conftest import ROOT, scene_copy

SCENE = ROOT / "scenes" / "cut_contour_puma560.yaml"


@pytest.fixture(scope="module")
def cell(tmp_path_factory):
    """The cutting scene with a second hole: 120 mm diameter, 0.3 m along +y."""
    first = load_scene(SCENE)
    text = SCENE.read_text().replace("model: ../", f"model: {ROOT}/")
    text = text.replace(
        "curve: {type: arc, center: [0.0, 0.0, 0.4], normal: [0.0, 0.0, 1.0], "
        "start: [0.1, 0.0, 0.4],",
        "curve: {type: arc, center: [0.05, 0.3, 0.4], normal: [0.0, 0.0, 1.0], "
        "start: [0.11, 0.3, 0.4],",
    )
    folder = tmp_path_factory.mktemp("second")
    (folder / "hole2.yaml").write_text(text)
    second = load_scene(folder / "hole2.yaml")
    assert not np.allclose(second.path.pose(0.0)[0], first.path.pose(0.0)[0])
    hole2 = dataclasses.replace(
        first, name="hole2", path=second.path, speed_law=second.speed_law, placement=Placement()
    )
    return dataclasses.replace(first, other_paths=(hole2,))


def _grid(mode, n: int) -> np.ndarray:
    axes = [np.linspace(lo, hi, n) for lo, hi in zip(mode.lower, mode.upper, strict=True)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(axes))


@pytest.mark.slow  # the same path, one candidate: test_the_reference_combines_the_paths
def test_the_batched_fitness_is_the_minimum_of_the_per_path_evaluations(cell):
    mode = make_mode(cell, "floor", floor=cell.optimizer.floor)
    x = _grid(mode, 5)
    fit = mode.fitness(x)
    singles = cell.paths
    assert len(singles) == 2 and not singles[0].other_paths
    feasible = one_path_only = 0
    for i in range(len(x)):
        base = mode.row_bases(x[i : i + 1])[0]
        per = [evaluate_with_base(p, base, dense=False).fitness for p in singles]
        assert fit[i] == pytest.approx(min(per), abs=1e-9), (i, per)
        feasible += fit[i] > 0
        one_path_only += (max(per) > 0) and (min(per) == 0)
    assert feasible >= 5  # some bases serve both holes
    assert one_path_only >= 5  # and some only one: the minimum decides


def test_the_reference_combines_the_paths(cell):
    mode = make_mode(cell, "floor", floor=cell.optimizer.floor)
    x = _grid(mode, 5)
    fit = mode.fitness(x)
    i = int(np.argmax(fit))
    ev, stored = mode.reference(x[i])
    assert ev.feasible and len(ev.paths) == 2
    assert ev.ammvr == pytest.approx(fit[i], abs=1e-9)
    assert ev.ammvr == pytest.approx(min(e.ammvr for e in ev.paths), abs=0)
    assert stored.path_branches == (ev.paths[1].branch,)
    assert ev.to_dict()["paths"][1]["node_count"] == len(ev.paths[1].nodes)
    j = int(np.flatnonzero(fit == 0)[0])
    bad, _ = mode.reference(x[j])
    assert not bad.feasible and bad.reason.startswith("path ")


def test_the_search_beats_a_brute_force_grid(cell):
    mode = make_mode(cell, "floor", floor=cell.optimizer.floor)
    grid_best = float(mode.fitness(_grid(mode, 9)).max())
    assert grid_best > 0
    # The nominal search against the grid (no replay: the search is what is compared).
    res = api.optimize(cell, samples=1500, starts=4, seed=0, robust="none", validate=False)
    best = res.best.evaluation
    assert best.feasible and len(best.paths) == 2
    assert best.ammvr >= grid_best - 1e-9
    assert best.ammvr == pytest.approx(min(e.ammvr for e in best.paths), abs=0)


def test_a_joint_move_is_as_fast_as_the_limits_allow():
    rng = np.random.default_rng(5)
    v = np.array([1.0, 1.2, 0.8, 2.0, 2.5, 3.0])
    a = np.array([0.5, 0.6, 1.0, 2.0, 3.0, 4.0])
    checked = 0
    for _ in range(20):
        qa, qb = rng.uniform(-3, 3, (2, 6))
        move = JointMove(qa, qb, v, a)
        t = np.linspace(0.0, move.duration, 20001)
        q, qd, qdd = move.at_time(t)
        np.testing.assert_allclose(q[0], qa, atol=1e-12)
        np.testing.assert_allclose(q[-1], qb, atol=1e-12)
        assert np.abs(qd[[0, -1]]).max() < 1e-12 and np.abs(qdd[[0, -1]]).max() < 1e-9
        used = np.maximum(np.abs(qd).max(axis=0) / v, np.abs(qdd).max(axis=0) / a)
        assert used.max() <= 1.0 + 1e-6
        assert used.max() >= 1.0 - 1e-4  # one joint binds: no faster move stays in limits
        np.testing.assert_allclose(np.diff(q, axis=0) / np.diff(t)[:, None], qd[1:], atol=1e-3)
        checked += 1
    assert checked == 20


def test_the_cell_validates_path_by_path_and_the_moves(cell):
    res = api.optimize(cell, samples=1500, starts=4, seed=0)
    ev = res.best.evaluation
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    report = validate_cell(cell, [Placed(e.q_start, base, e.nodes) for e in ev.per_path])
    assert report.passed, report.failed
    assert len(report.reports) == 2 and len(report.moves) == 1
    move = report.moves[0].figures
    assert move["samples"] >= 2 and move["duration"] > 0
    assert report.duration == pytest.approx(
        report.reports[0].duration + report.reports[1].duration + move["duration"]
    )
    assert report.to_dict()["paths"][1]["name"] == "hole2"
    with pytest.raises(ValueError, match="one per path"):
        validate_cell(cell, [Placed(ev.q_start, base, ev.nodes)])


def test_plots_per_path(cell, tmp_path):
    from placement.sim.plots import plot_placements

    mode = make_mode(cell, "floor", floor=cell.optimizer.floor)
    x = _grid(mode, 5)
    best = x[int(np.argmax(mode.fitness(x)))]
    ev, _ = mode.reference(best, dense=True)
    files = plot_placements(cell, {"best": ev}, tmp_path)
    folders = sorted({f.parent.name for f in files})
    assert folders == ["path1_cut_contour_puma560", "path2_hole2"]
    assert all(f.stat().st_size > 1000 for f in files)


TWO_HOLES = ROOT / "scenes" / "cut_two_holes_puma560.yaml"


def _variant(tmp_path: Path, old: str, new: str) -> Path:
    return scene_copy(tmp_path, TWO_HOLES, "variant", replace=[(old, new)])


def test_a_scene_with_paths_reads_every_path():
    scene = load_scene(TWO_HOLES)
    assert [p.label for p in scene.paths] == ["hole_200", "hole_120"]
    assert scene.path_name == "hole_200" and len(scene.other_paths) == 1
    second = scene.other_paths[0]
    assert second.path.length == pytest.approx(0.06 * np.radians(270.0), rel=1e-9)
    assert second.tolerance == scene.tolerance and second.robot is scene.robot


def test_a_path_may_bring_its_own_speed_and_tolerance(tmp_path):
    path = _variant(
        tmp_path,
        "  - name: hole_120\n",
        "  - name: hole_120\n    speed: {type: constant, speed: 0.01}\n"
        "    tolerance: {position_mm: 0.5, orientation_deg: 0.1}\n",
    )
    second = load_scene(path).other_paths[0]
    assert second.speed_law.duration(second.path.length) == pytest.approx(second.path.length / 0.01)
    assert second.tolerance.position == pytest.approx(5e-4)


@pytest.mark.parametrize(
    ("old", "new", "words"),
    [
        ("name: hole_120", "name: hole_200", r"paths\[1\]\.name: 'hole_200' names two paths"),
        ("paths:\n", "path: {curve: {type: line}}\npaths:\n", "given together with 'path'"),
        ("  - name: hole_120\n", "  - 7\n  - name: hole_120\n", r"paths\[1\]: must be a mapping"),
        ("type: arc, center: [0.05", "type: arch, center: [0.05", r"paths\[1\]\.curve"),
    ],
)
def test_bad_paths_are_named(tmp_path, old, new, words):
    with pytest.raises(SceneError, match=words):
        load_scene(_variant(tmp_path, old, new))


def test_the_branches_of_the_other_paths_are_read_and_checked(tmp_path):
    base = (
        "base: {pos: [-0.6, 0.2, 0.0], quat: [1.0, 0.0, 0.0, 0.0], branch: left-up-flip,"
        " path_branches: [right-up-noflip]}\n"
    )
    scene = load_scene(_with_base(tmp_path, base))
    assert scene.other_paths[0].placement.branch == "right-up-noflip"
    bad = base.replace("[right-up-noflip]", "[right-up-noflip, left-up-flip]")
    words = r"base\.path_branches: must list the branches of paths 2..2"
    with pytest.raises(SceneError, match=words):
        load_scene(_with_base(tmp_path, bad))


def _with_base(tmp_path: Path, base: str) -> Path:
    """The two-hole scene with its written-back base: section replaced by ``base``."""
    text = TWO_HOLES.read_text().replace("model: ../", f"model: {ROOT}/")
    head = text.split("\nbase:")[0]
    out = tmp_path / "based.yaml"
    out.write_text(head + "\n" + base)
    return out


def test_a_multi_path_scene_renders_every_path_in_order(tmp_path):
    from placement.fitness.trajectory import CellTrajectory

    scene = load_scene(TWO_HOLES)
    sides = api.placed_paths(scene)
    traj = CellTrajectory(scene.paths, sides)
    durations = [p.duration for p in traj.parts]
    assert len(durations) == 3  # hole, move, hole
    assert traj.duration == pytest.approx(sum(durations))
    assert traj.where(0.5 * durations[0]).startswith("path 1")
    assert traj.where(durations[0] + 0.5 * durations[1]) == "move 1-2"
    assert traj.where(traj.duration - 1e-6).startswith("path 2")
    q, _, _ = traj.at_time(np.array([durations[0] + durations[1] + 1e-9]))
    np.testing.assert_allclose(q[0], sides[1].q_start, atol=1e-6)
    poster = tmp_path / "two.png"
    api.render(scene, None, None, poster=poster, width=96, height=72)
    assert poster.stat().st_size > 1000


@pytest.mark.parametrize(
    ("method", "options"),
    [
        ("multistart", {"samples": 3000, "starts": 3}),
        ("ga", {"population": 30, "generations": 8}),
        ("de", {"population": 10, "generations": 6}),
    ],
)
def test_every_method_in_free_mode_serves_both_paths(cell, method, options):
    res = api.optimize(cell, method=method, mode="free", seed=0, **options)
    best = res.best.evaluation
    assert best.feasible, best.reason
    assert len(best.paths) == 2
    assert best.ammvr == pytest.approx(min(e.ammvr for e in best.paths), abs=0)
    # Free mode: path 1's q_s is the decision, path 2 starts by IK from the same base.
    again = evaluate_with_base(cell, Pose.from_quat(best.base_pos, best.base_quat), dense=False)
    assert again.feasible and again.ammvr >= best.ammvr - 1e-9  # path 1 may take a better branch
    assert res.best.stored.q_start is not None and len(res.best.stored.path_branches) == 1
