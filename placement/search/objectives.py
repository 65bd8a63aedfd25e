"""The cycle-time objective (beyond the paper): ``optimizer.objective: cycle_time``.

The paper maximizes the AMMVR (Eq. 24); a cell designer often wants the base from which
the cell runs fastest. With ``objective: cycle_time`` the search minimizes the
time-optimal traversal T (:mod:`placement.fitness.time_optimal`: toppra within the joint
speed, acceleration and torque limits; a multi-path cell: the sum over its paths, the
moves between them not counted, as :func:`placement.fitness.cycle_time.cell_cycle_time`)
under every other check of the scene (a candidate is feasible as for the AMMVR).

T needs the candidate's spline (its nodes), which the batched evaluator does not return,
so it is not a population fitness: the search runs in three stages on top of the AMMVR
search (:func:`placement.search.optimize.optimize`, which also gives the AMMVR-optimal
base to compare with):

1. screen: ``samples`` uniform draws of the box scored by the batched fitness;
   :data:`SCREEN_FACTOR` x ``starts`` feasible draws spread over the feasible set (a
   seeded random order, pairwise apart: :func:`placement.search.multistart.distinct`),
   with the AMMVR search's answer and its other basins, are evaluated by the serial
   reference and timed by toppra. The AMMVR does not rank them: on the cut scene the
   fastest base has AMMVR 0.725 where the best is 0.814, and two mirror bases of equal
   AMMVR run in 2.80 s and 3.81 s (the path's direction matters to the time, not to
   the velocity ratio);
2. refine: the :data:`FINALISTS` fastest are refined by a local CMA-ES on T itself
   (serial reference and toppra per candidate; infeasible candidates are penalized),
   ``local_iterations`` iterations each (when not set: the AMMVR search's, at most
   :data:`MAX_LOCAL_ITERATIONS`);
3. the fastest placement seen is the answer (dense reference evaluation).

Measured on ``scenes/cut_contour_puma560.yaml`` (docs/method.md): the serial reference
costs about 0.3 s per floor-mode candidate (it tries every IK branch) and toppra 0.25 s.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from typing import Any

import cma
import numpy as np

from placement.errors import PlacementError
from placement.fitness.evaluators import PopulationFitness
from placement.fitness.problem import Problem
from placement.fitness.time_optimal import placements_of, traversal
from placement.search.base_modes import BaseMode, make_mode, stored_problem
from placement.search.config import OptimizerConfig, multistart_budget
from placement.search.multistart import distinct
from placement.search.result import Candidate, OptimizationResult

__all__ = [
    "FINALISTS",
    "MAX_LOCAL_ITERATIONS",
    "OBJECTIVES",
    "SCREEN_FACTOR",
    "CycleTimeOutcome",
    "cycle_time_of",
    "cycle_time_search",
]

OBJECTIVES = ("ammvr", "cycle_time")
"""ammvr: the paper's (Eq. 24); cycle_time: the shortest time-optimal traversal."""
SCREEN_FACTOR = 4
"""Screened draws per local search of the AMMVR search's budget (``starts``)."""
FINALISTS = 3
"""Screened placements refined by a local search on T."""
MAX_LOCAL_ITERATIONS = 12
"""Most CMA-ES iterations of each refinement (each candidate costs about 0.5 s)."""
LOCAL_SIGMA = 0.05
"""Initial CMA-ES step, a fraction of each gene's range."""


def cycle_time_of(problem: Problem, evaluation: Any) -> float:
    """The time-optimal traversal time T [s] of a feasible evaluation: the sum over the
    problem's paths (the moves between them not counted); inf when infeasible or when
    toppra finds no traversal."""
    if not getattr(evaluation, "feasible", False):
        return math.inf
    try:
        placed = placements_of(problem, evaluation)
        return float(sum(traversal(p, x).time for p, x in zip(problem.paths, placed, strict=True)))
    except PlacementError:
        return math.inf


@dataclass(frozen=True)
class CycleTimeOutcome:
    """What the cycle-time objective found, beside the AMMVR search's answer.

    Attributes:
        best: The fastest placement (dense reference evaluation).
        time: Its time-optimal traversal T [s].
        ammvr_best: The AMMVR search's answer.
        ammvr_best_time: Its T [s].
        timed: Placements timed by toppra (screen and refinement).
        wall_time_s: Time spent on the objective beyond the AMMVR search [s].
    """

    best: Candidate
    time: float
    ammvr_best: Candidate
    ammvr_best_time: float
    timed: int
    wall_time_s: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "objective": "cycle_time",
            "time_optimal_time": self.time,
            "ammvr": self.best.evaluation.ammvr,
            "ammvr_optimal": {
                "time_optimal_time": self.ammvr_best_time,
                "ammvr": self.ammvr_best.evaluation.ammvr,
                "pos": [float(v) for v in self.ammvr_best.stored.pos],
            },
            "timed": self.timed,
            "wall_time_s": self.wall_time_s,
        }


class _Timer:
    """T of decision vectors by the serial reference and toppra, memoized, with the
    fastest seen."""

    def __init__(self, problem: Problem, mode: BaseMode) -> None:
        self.problem, self.mode = problem, mode
        self.memo: dict[bytes, tuple[float, Candidate]] = {}
        self.best: tuple[float, np.ndarray] | None = None

    def __call__(self, x: np.ndarray) -> float:
        x = np.asarray(x, dtype=float)
        key = x.tobytes()
        if key not in self.memo:
            ev, stored = self.mode.reference(x, dense=False)
            t = cycle_time_of(stored_problem(self.problem, stored), ev)
            self.memo[key] = (t, Candidate(x.copy(), ev, stored))
            if math.isfinite(t) and (self.best is None or t < self.best[0]):
                self.best = (t, x.copy())
        return self.memo[key][0]


def _refine(timer: _Timer, x0: np.ndarray, lower, upper, iterations: int, seed: int) -> None:
    """A local CMA-ES on T from x0 in the box scaled to [0, 1] (fixed genes kept)."""
    free = upper > lower
    if not np.any(free) or iterations < 1:
        return
    span = np.where(free, upper - lower, 1.0)
    z0 = ((x0 - lower) / span)[free]

    def x_of(z: np.ndarray) -> np.ndarray:
        x = x0.copy()
        x[free] = lower[free] + np.clip(z, 0.0, 1.0) * span[free]
        return x

    if z0.size == 1:  # cma needs two dimensions or more: a coarse golden line search
        for z in np.clip(z0[0] + LOCAL_SIGMA * np.linspace(-2, 2, 2 * iterations + 1), 0, 1):
            timer(x_of(np.array([z])))
        return
    es = cma.CMAEvolutionStrategy(
        z0, LOCAL_SIGMA,
        {"bounds": [0.0, 1.0], "maxiter": iterations, "seed": seed + 1, "verbose": -9},
    )  # fmt: skip
    while not es.stop():
        zs = es.ask()
        ts = [timer(x_of(np.asarray(z))) for z in zs]
        finite = [t for t in ts if math.isfinite(t)]
        worst = max(finite) if finite else 1.0
        es.tell(zs, [t if math.isfinite(t) else 10.0 * worst + 1.0 for t in ts])


def cycle_time_search(
    problem: Problem,
    config: OptimizerConfig,
    ammvr_result: OptimizationResult,
    *,
    evaluator: str = "batched",
) -> CycleTimeOutcome:
    """The base with the shortest time-optimal traversal (the module's three stages).

    Args:
        problem: The problem.
        config: The search settings (mode, budget: ``samples``, ``starts``,
            ``local_iterations``, ``seed``).
        ammvr_result: The AMMVR search's result for the same problem and settings.
        evaluator: The population evaluator of the screen ('batched' or 'serial').

    Returns:
        The outcome; its ``best`` is the AMMVR answer when nothing faster is feasible.
    """
    t0 = time.perf_counter()
    mode = make_mode(
        problem, config.mode, constraints=config.constraints, floor=config.floor,
        score=PopulationFitness(problem, evaluator),
    )  # fmt: skip
    lower, upper = mode.lower, mode.upper
    samples, starts, iterations = multistart_budget(config, lower.size)
    rng = np.random.default_rng([config.seed, 0xC7C1E])
    x = rng.uniform(lower, upper, (samples, lower.size))
    f = np.concatenate([mode.fitness(x[i : i + 4000]) for i in range(0, samples, 4000)])
    pool = [c.x for c in (ammvr_result.best, *ammvr_result.runner_ups) if c.evaluation.feasible]
    # Spread over the feasible set (a seeded random priority, not the AMMVR: a fast base
    # may have a low AMMVR, and the AMMVR search's basins are in the pool already).
    priority = np.where(f > 0, rng.uniform(0.5, 1.0, len(f)), 0.0)
    pool += [x[i] for i in distinct(x, priority, SCREEN_FACTOR * starts, lower, upper)]
    timer = _Timer(problem, mode)
    for p in pool:
        timer(p)
    ammvr_time = timer(ammvr_result.best.x) if ammvr_result.best.evaluation.feasible else math.inf
    ranked = sorted((v for v in timer.memo.values() if math.isfinite(v[0])), key=lambda v: v[0])
    # local_iterations as given, else the AMMVR search's capped (each candidate ~0.5 s).
    its = config.local_iterations or min(iterations, MAX_LOCAL_ITERATIONS)
    for k, (_, cand) in enumerate(ranked[:FINALISTS]):
        _refine(timer, cand.x, lower, upper, its, config.seed + k)
    if timer.best is None:
        best, t_best = ammvr_result.best, ammvr_time
    else:
        t_best, xb = timer.best
        ev, stored = mode.reference(xb, dense=True)
        best = Candidate(np.array(xb), ev, stored)
    return CycleTimeOutcome(
        best, t_best, ammvr_result.best, ammvr_time, len(timer.memo), time.perf_counter() - t0
    )


def with_cycle_time(
    problem: Problem,
    config: OptimizerConfig,
    result: OptimizationResult,
    *,
    evaluator: str = "batched",
) -> OptimizationResult:
    """The AMMVR search's ``result`` with its answer replaced by the fastest placement
    (:func:`cycle_time_search`; the AMMVR answer becomes the first other candidate) and the
    outcome in ``result.objective``."""
    if not result.best.evaluation.feasible:
        return result
    out = cycle_time_search(problem, config, result, evaluator=evaluator)
    others = tuple(c for c in result.candidates if not np.array_equal(c.x, out.best.x))
    runner_ups = tuple(c for c in result.runner_ups if not np.array_equal(c.x, out.best.x))
    if not np.array_equal(out.best.x, result.best.x):
        runner_ups = (result.best, *runner_ups)
    return dataclasses.replace(
        result,
        best=out.best,
        candidates=(out.best, *others)[: max(config.top, 1)],
        runner_ups=runner_ups,
        wall_time_s=result.wall_time_s + out.wall_time_s,
        objective=out.to_dict(),
    )
