"""The default search: multi-start local CMA-ES (placement.search.multistart)."""

from __future__ import annotations

import numpy as np
import pytest

from placement.api import optimize
from placement.errors import OptionError
from placement.scene.result import result_dict
from placement.scene.scene import load_scene
from placement.search.multistart import distinct, run_multistart

from conftest import ROOT

LOWER, UPPER = np.zeros(3), np.ones(3)
PEAKS = np.array([[0.2, 0.2, 0.2], [0.8, 0.7, 0.6]])
HEIGHTS = np.array([1.0, 2.0])  # the global peak is the second, in the smaller basin


def two_peaks(x: np.ndarray) -> np.ndarray:
    """Two cones cut at 0 (infeasible outside both), the higher one narrower."""
    d = np.linalg.norm(x[:, None, :] - PEAKS[None], axis=-1)
    width = np.array([0.35, 0.25])
    return np.clip(HEIGHTS * (1.0 - d / width), 0.0, None).max(axis=1)


def test_distinct_keeps_the_best_first_and_apart():
    rng = np.random.default_rng(0)
    x = rng.random((500, 3))
    f = two_peaks(x)
    picks = distinct(x, f, 10, LOWER, UPPER, separation=0.2)
    assert 2 <= len(picks) <= 10
    assert picks[0] == int(np.argmax(f))
    assert np.all(f[picks] > 0) and np.all(np.diff(f[picks]) <= 0)
    gaps = [np.linalg.norm(x[a] - x[b]) for i, a in enumerate(picks) for b in picks[:i]]
    assert min(gaps) >= 0.2


def test_finds_the_global_peak_and_counts_agreement():
    r = run_multistart(
        two_peaks, LOWER, UPPER, samples=2000, starts=40, sigma=0.05, iterations=60, seed=3
    )
    assert r.search.best_fitness == pytest.approx(2.0, abs=1e-3)
    assert np.linalg.norm(r.search.best_x - PEAKS[1]) < 1e-3
    assert r.runs[0].fitness == r.search.best_fitness
    # Every run ends on a peak; those in the lower basin stay there and do not agree.
    ends = [int(np.argmin(np.linalg.norm(run.x - PEAKS, axis=1))) for run in r.runs]
    assert all(np.linalg.norm(run.x - PEAKS[e]) < 0.01 for run, e in zip(r.runs, ends, strict=True))
    assert 0 < ends.count(0) < len(r.runs) <= 40
    assert r.agreeing() == ends.count(1)
    assert r.search.evaluations == 2000 + sum(run.evaluations for run in r.runs)


def test_same_seed_same_result_other_seed_other_samples():
    kw = {"samples": 300, "starts": 4, "sigma": 0.05, "iterations": 20}
    a = run_multistart(two_peaks, LOWER, UPPER, seed=5, **kw)
    b = run_multistart(two_peaks, LOWER, UPPER, seed=5, **kw)
    c = run_multistart(two_peaks, LOWER, UPPER, seed=6, **kw)
    assert np.array_equal(a.search.best_x, b.search.best_x)
    assert [r.fitness for r in a.runs] == [r.fitness for r in b.runs]
    assert not np.array_equal(a.runs[0].start, c.runs[0].start)


def test_a_screen_scores_the_samples_and_starts_are_confirmed():
    """The screen (an upper bound) scores the samples; no start rests on a screened value."""
    calls = []

    def real(x: np.ndarray) -> np.ndarray:
        calls.append(len(x))
        f = two_peaks(x)
        return np.where(x[:, 0] > 0.75, 0.0, f)  # "collisions" cut off part of the top

    r = run_multistart(
        real, LOWER, UPPER, samples=400, starts=5, sigma=0.05, iterations=30, seed=1,
        screen=two_peaks,
    )  # fmt: skip
    assert all(run.start_fitness == pytest.approx(real(run.start[None])[0]) for run in r.runs)
    assert all(run.start_fitness > 0 for run in r.runs)
    assert sum(calls[: -sum(run.iterations for run in r.runs) or None]) < 400
    assert np.all(r.search.archive_fitness == real(r.search.archive_x))
    assert r.search.best_x[0] <= 0.75


def test_no_feasible_sample_is_an_empty_result():
    r = run_multistart(
        lambda x: np.zeros(len(x)), LOWER, UPPER, samples=50, starts=3, sigma=0.1,
        iterations=5, seed=0,
    )  # fmt: skip
    assert r.runs == () and r.search.best_fitness == 0.0 and r.agreeing() == 0


SMALL = {"samples": 3000, "starts": 4, "local_iterations": 15}


def test_optimize_multistart_is_deterministic_and_reports_agreement():
    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    a = optimize(scene, seed=2, **SMALL)
    b = optimize(scene, seed=2, **SMALL)
    assert a.config.method == "multistart" and a.feasible
    assert a.best.evaluation.ammvr == b.best.evaluation.ammvr
    assert np.array_equal(a.best.evaluation.q_start, b.best.evaluation.q_start)
    assert a.starts == 4 and 1 <= a.agreeing <= 4
    d = result_dict(a)
    assert d["search"] == {"starts": 4, "agreeing": a.agreeing, "agreement_tolerance": 1e-3}
    for c in a.runner_ups:
        assert c.evaluation.ammvr <= a.best.evaluation.ammvr
        assert np.linalg.norm(c.stored.pos - a.best.stored.pos) >= a.config.min_distance
    assert len(d["runner_ups"]) == len(a.runner_ups)


def test_population_flags_do_not_apply_to_multistart():
    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    with pytest.raises(OptionError, match="population: applies to methods 'ga' and 'de'"):
        optimize(scene, population=10)
    with pytest.raises(OptionError, match="starts: applies to method 'multistart'"):
        optimize(scene, method="ga", starts=3)
