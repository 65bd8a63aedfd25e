"""The duration ladder (placement.search.ladder): a slower law's scaling, the grading of
infeasible candidates, and the multistart it guides into a small feasible pocket."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from placement.api import load_scene, optimize
from placement.path.speed_law import ConstantSpeed, Trapezoidal
from placement.search.config import with_options
from placement.search.ladder import FACTORS, LEVEL_STEP, Ladder, Slowed, binds, relievable
from placement.search.multistart import GUIDED_STARTS, run_multistart
from placement.search.optimize import optimize as search_optimize

from conftest import ROOT

S_CURVE = ROOT / "benchmarks" / "scenes" / "s_curve_paper_puma.yaml"
CENTER = np.array([0.7, 0.7])
RADIUS = 0.02
"""The toy's feasible disk at the scene's speed: radius RADIUS k^2 at a factor k."""


def _disk(factor: float, calls: list | None = None):
    """A toy fitness: 1 + x_0 inside a disk about CENTER that grows with the factor."""

    def fitness(x: np.ndarray) -> np.ndarray:
        if calls is not None:
            calls.append((factor, len(x)))
        inside = np.linalg.norm(x - CENTER, axis=1) <= RADIUS * factor**2
        return np.where(inside, 1.0 + x[:, 0], 0.0)

    return fitness


def test_a_slowed_law_scales_time_speed_and_acceleration():
    for law in (ConstantSpeed(duration=3.0), Trapezoidal(4.0, 0.2)):
        slow, length = Slowed(law, 1.5), 1.2
        s = np.linspace(0.0, length, 7)
        assert slow.duration(length) == pytest.approx(1.5 * law.duration(length))
        np.testing.assert_allclose(slow.speed(s, length), law.speed(s, length) / 1.5)
        np.testing.assert_allclose(slow.acceleration(s, length), law.acceleration(s, length) / 2.25)
        np.testing.assert_allclose(slow.time(s, length), 1.5 * law.time(s, length))
        t = slow.time(s, length)
        np.testing.assert_allclose(slow.arc_length(t, length), s, atol=1e-12)
        np.testing.assert_array_equal(slow.breakpoints(length), law.breakpoints(length))


def test_the_ladder_grades_by_the_first_factor_that_is_feasible():
    ladder = Ladder(_disk)
    d = np.array([0.0, 0.01, 0.025, 0.035, 0.06, 0.5])  # distance from CENTER
    x = CENTER + np.c_[d, np.zeros_like(d)]
    f = _disk(1.0)(x)
    level, value = ladder.grade(x, f)
    # RADIUS k^2 for k = 1, 1.1, 1.25, 1.5, 2: 0.02, 0.0242, 0.03125, 0.045, 0.08
    np.testing.assert_array_equal(level, [0, 0, 2, 3, 4, ladder.none])
    np.testing.assert_allclose(value[:-1], 1.0 + x[:-1, 0])
    again, _ = ladder.grade(x, f, gate_first=False)
    np.testing.assert_array_equal(again, level)
    rank = ladder.rank(x, f)
    assert np.all(np.diff(rank[1:]) < 0)  # nearer the pocket ranks higher
    assert rank[1] > 0 > rank[2] > -2 * LEVEL_STEP


def test_binds_only_where_the_gate_accepts_far_more():
    x = np.random.default_rng(0).uniform(0, 1, (2000, 2))
    assert binds(Ladder(_disk), x, _disk(1.0)(x))
    same = Ladder(lambda k: _disk(1.0))
    assert not binds(same, x, _disk(1.0)(x))


def test_the_ladder_leads_the_multistart_into_a_small_pocket():
    """Uniform samples rarely hit the disk (area 0.13 %): without the ladder the search
    finds it only by luck; with it, every seed ends on its best point (1 + 0.72)."""
    box = (np.zeros(2), np.ones(2))
    found_plain, found_guided, counted = 0, 0, 0
    for seed in range(3):
        kw = dict(samples=300, starts=4, sigma=0.05, iterations=60, seed=seed)
        plain = run_multistart(_disk(1.0), *box, **kw)
        calls: list = []
        ladder = Ladder(lambda k, c=calls: _disk(k, c))
        guided = run_multistart(_disk(1.0), *box, ladder=ladder, **kw)
        found_plain += plain.search.best_fitness > 0
        assert guided.search.best_fitness == pytest.approx(1.0 + CENTER[0] + RADIUS, abs=2e-3)
        found_guided += 1
        counted += sum(n for k, n in calls if k == FACTORS[-1])
    assert found_guided == 3 and found_plain < 3
    assert counted > 0  # the gate was scored


def test_relievable_follows_the_limits():
    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    assert relievable(scene)
    robot = dataclasses.replace(scene.robot, speed_limits=np.full(scene.robot.n, np.inf))
    options = dataclasses.replace(scene.options, spline_limits=False)
    assert not relievable(dataclasses.replace(scene, robot=robot, options=options))
    assert relievable(dataclasses.replace(scene, options=options))  # the speeds (Eq. 16)


def test_an_acceleration_bound_scene_is_searched_with_the_ladder():
    """The S spline at 3.25 s (benchmarks/scenes): the limits bind (1 feasible sample of
    4,000, 939 at the gate), so the search takes twice the starts (a small budget here;
    the slow test below validates the answer)."""
    scene = load_scene(S_CURVE)
    cfg = with_options(scene.optimizer, samples=800, starts=2, local_iterations=6)
    r = search_optimize(scene, cfg)
    assert r.starts == 2 * GUIDED_STARTS


def test_a_scene_whose_limits_bind_little_is_not_guided():
    """The pipe weld (449 feasible samples of 4,000, 505 at the gate): as before."""
    scene = load_scene(ROOT / "scenes" / "pipe_weld_puma560.yaml")
    cfg = with_options(scene.optimizer, samples=400, starts=2, local_iterations=3)
    r = search_optimize(scene, cfg)
    assert r.starts == 2


@pytest.mark.slow
def test_the_guided_search_finds_a_placement_that_passes():
    scene = load_scene(S_CURVE)
    r = optimize(scene, seed=0, samples=1500, starts=3, local_iterations=25)
    assert r.starts == 3 * GUIDED_STARTS
    assert r.feasible and r.validation is not None and r.validation.passed
    assert r.best.evaluation.ammvr > 1.0
