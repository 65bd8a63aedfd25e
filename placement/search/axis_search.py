"""The free tool axis's search (issue 17 item 3, beyond the paper): never below the fixed
axis's answer on the same scene and seed.

A free-axis scene's box holds the mode's own genes and theta (one per knot of each free
path, :class:`~placement.search.base_modes.BaseMode`). Searched from scratch, that box is
one gene more of search noise: the default free-axis search of cut_contour_puma560 ended
at 0.8066 against the fixed axis's 0.8068. theta = 0 is the fixed-axis problem itself
(the path's own law R_d(s)), so :func:`placement.search.optimize.optimize` searches a
free-axis scene in three steps:

1. the fixed-axis search (:func:`fixed_axis`: every free law replaced by its own law),
   exactly as the same scene without ``free_axis`` runs it (method, budget and seed: the
   same answer);
2. a turned stage (:func:`turned_search`): a multistart over the whole box whose first
   starts are the fixed answer and its runner-ups at theta = 0 (:func:`lifted`), the rest
   the distinct best of a quarter of the fixed stage's samples (:func:`turned_budget`),
   each refined by a local CMA-ES in all genes at once (the base and theta);
3. the turned answer replaces the fixed one only when it is no worse on the nominal AMMVR
   and, for a robust search, on the worst AMMVR within the tolerance (:func:`keep_best`);
   else the fixed answer stands, written with theta = 0 (:func:`fixed_as_free`).

The free axis's AMMVR is then never below the fixed axis's (to the 1e-12 of the embedded
theta = 0), whatever the turned stage finds.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from placement.fitness.evaluation import evaluate_with_base
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.path.orientation import AxisOffset, free_axis
from placement.search.base_modes import BaseMode, FreeBase, Stored
from placement.search.config import OptimizerConfig, multistart_budget
from placement.search.engine import GenerationStats
from placement.search.multistart import MultistartResult, run_multistart
from placement.search.result import Candidate

SAMPLE_SHARE = 4
"""The turned stage draws 1/SAMPLE_SHARE of the fixed stage's samples (the fixed answers
are its first starts; the samples only look for other rotations' basins)."""
START_SHARE = 2
"""... and 1/START_SHARE of its starts (at least the fixed answers), as many iterations."""


def fixed_axis(problem: Problem) -> Problem | None:
    """The fixed-axis problem of a free-axis one: each free law replaced by the law it
    turns (theta = 0, the paper's orientation R_d(s)); None when some free range
    (``free_axis_deg``) excludes 0, where the fixed axis is not a choice of the free one."""

    def own(p: Problem) -> Problem | None:
        law = p.path.orientation
        span = free_axis(law)
        if span is None:
            return p
        if not span[0] <= 0.0 <= span[1]:
            return None
        assert isinstance(law, AxisOffset)
        return dataclasses.replace(p, path=dataclasses.replace(p.path, orientation=law.inner))

    paths = [own(p) for p in problem.paths]
    if any(p is None for p in paths):
        return None
    first = paths[0]
    if not problem.other_paths:
        return first
    return dataclasses.replace(first, other_paths=tuple(paths[1:]))


def lifted(mode: BaseMode, xs: np.ndarray) -> np.ndarray:
    """Decision vectors of the fixed-axis mode (P, base genes) as rows of the free-axis
    mode's box (P, d): theta = 0 on every knot of every free path."""
    xs = np.atleast_2d(np.asarray(xs, dtype=float))
    return np.hstack([xs, np.zeros((len(xs), len(mode.lower) - mode.base_genes))])


def turned_budget(config: OptimizerConfig, base_genes: int, seeds: int) -> tuple[int, int, int]:
    """(samples, starts, iterations) of the turned stage: a quarter of the fixed stage's
    samples, half its starts (at least ``seeds``, the fixed answers), its iterations."""
    samples, starts, iterations = multistart_budget(config, base_genes)
    return (
        max(1, samples // SAMPLE_SHARE),
        max(seeds, starts // START_SHARE, 1),
        iterations,
    )


def turned_search(
    mode: BaseMode,
    config: OptimizerConfig,
    fitness: Callable[[np.ndarray], np.ndarray],
    fixed: Candidate,
    runner_ups: tuple[Candidate, ...],
    *,
    progress: Callable[[GenerationStats], None] | None = None,
    screen: BaseMode | None = None,
) -> MultistartResult:
    """Step 2: the multistart over the whole box, the fixed answers (``fixed``, then its
    ``runner_ups``) lifted to theta = 0 as its first starts.

    Args:
        mode: The free-axis base mode.
        config: The search settings (the fixed stage's budget, :func:`turned_budget`).
        fitness: The search's fitness over the whole box (nominal or robust).
        fixed: The fixed-axis search's answer.
        runner_ups: Its runner-ups (other basins).
        progress: Called once per generation.
        screen: The collision-blind mode for the samples (collision-checked scenes).
    """
    seeds = lifted(mode, np.array([c.x for c in (fixed, *runner_ups)]))
    samples, starts, iterations = turned_budget(config, mode.base_genes, len(seeds))
    return run_multistart(
        fitness,
        mode.lower,
        mode.upper,
        samples=samples,
        starts=starts,
        sigma=config.local_sigma,
        iterations=iterations,
        seed=config.seed,
        progress=progress,
        screen=None if screen is None else screen.fitness,
        seeds=seeds,
    )


def fixed_as_free(mode: BaseMode, fixed: Candidate, *, dense: bool = True) -> Candidate:
    """The fixed-axis answer as a free-axis candidate: its decision vector at theta = 0,
    evaluated by the serial reference on the free problem at that rotation, on the branch
    the fixed search chose (a robust search's most robust one), with theta = 0 stored."""
    x = lifted(mode, fixed.x)[0]
    ev, stored = mode.reference(x, dense=dense)
    if isinstance(mode, FreeBase) or stored.branch == fixed.stored.branch:
        return Candidate(x, ev, stored)
    base = Pose.from_quat(stored.pos, stored.quat)
    ev = evaluate_with_base(
        mode.turned(x), base, branch=fixed.stored.branch, dense=dense, checker=mode.score.checker
    )
    paths = tuple(e.branch for e in ev.paths[1:])
    axis = stored.axis_offset
    return Candidate(x, ev, Stored(stored.pos, stored.quat, None, fixed.stored.branch, paths, axis))


def keep_best(
    mode: BaseMode,
    turned: Candidate,
    fixed: Candidate,
    *,
    turned_worst: float | None = None,
    fixed_worst: float | None = None,
) -> tuple[Candidate, bool]:
    """Step 3: the turned answer when it is no worse than the fixed one, else the fixed
    answer at theta = 0 (:func:`fixed_as_free`).

    No worse: feasible where the fixed answer is, a nominal AMMVR >= the fixed one's and,
    for a robust search (``turned_worst``, ``fixed_worst`` given: the adversarial worst
    AMMVR within the tolerance), a worst >= the fixed one's.

    Returns:
        (the answer, True when it is the turned one).
    """
    a, b = turned.evaluation, fixed.evaluation
    better = a.feasible and a.ammvr >= b.ammvr if b.feasible else True
    if better and turned_worst is not None and fixed_worst is not None:
        better = turned_worst >= fixed_worst
    if better:
        return turned, True
    return fixed_as_free(mode, fixed), False
