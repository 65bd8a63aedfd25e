"""The optimal location search (Section 4), one call per problem: :func:`optimize`.

:func:`optimize` runs the search of an :class:`~placement.search.config.OptimizerConfig` (a
scene's ``optimizer:`` section, :mod:`placement.scene.optimizer_section`, with keyword
options applied by :func:`~placement.search.config.with_options`) over a base mode
(:mod:`placement.search.base_modes`) with the population fitness of Eq. (25). The method
is ``multistart`` by default (uniform samples of the box, the distinct best of them refined
by local CMA-ES searches, :mod:`placement.search.multistart`), or the paper's simple GA
(``ga``, :mod:`placement.search.ga`) or differential evolution (``de``). The best candidate
is re-evaluated with the serial reference (:func:`placement.fitness.evaluation.evaluate_at`,
dense), so the reported AMMVR, nodes and deviations are those ``placement evaluate``
reproduces from the written scene; the runner-ups of other basins are reference-evaluated
without the dense profile (:func:`reevaluate` adds it).

The settings live in :mod:`placement.search.config`, the result in
:mod:`placement.search.result`; both are re-exported here. This layer does not validate
(the replay is above it): :func:`placement.workflow.solve.solve` does.
"""

from __future__ import annotations

import dataclasses
import datetime
import time
from collections.abc import Callable

import numpy as np

from placement.errors import OptionError
from placement.fitness.evaluators import EVALUATORS, PopulationFitness
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.search.axis_search import fixed_axis, keep_best, turned_search
from placement.search.base_modes import BaseMode, make_mode, stored_problem
from placement.search.config import (
    GA_ONLY,
    INITS,
    METHODS,
    MULTISTART_ONLY,
    OPTIONS,
    POPULATION_METHODS,
    OptimizerConfig,
    multistart_budget,
    option_problem,
    with_options,
)
from placement.search.de import de_population_size, run_de
from placement.search.engine import ARCHIVE, GenerationStats, SearchResult
from placement.search.ga import GaSettings, run_ga
from placement.search.ladder import Ladder, relievable, slowed
from placement.search.multistart import LocalRun, MultistartResult, run_multistart
from placement.search.objectives import with_cycle_time
from placement.search.result import (
    AGREEMENT,
    RUNNER_UPS,
    Candidate,
    OptimizationResult,
    budget_dict,
    budget_note,
)
from placement.search.robust import RobustFitness, nominal_polish, verified_candidate
from placement.search.tolerance import DEFAULT as DEFAULT_ROBUST
from placement.search.tolerance import Robustness, ShiftScorer, assess, kind_of, margins

__all__ = [
    "AGREEMENT",
    "GA_ONLY",
    "INITS",
    "METHODS",
    "MULTISTART_ONLY",
    "OPTIONS",
    "POPULATION_METHODS",
    "RUNNER_UPS",
    "Candidate",
    "OptimizationResult",
    "OptimizerConfig",
    "SearchInterrupted",
    "budget_dict",
    "budget_note",
    "multistart_budget",
    "optimize",
    "option_problem",
    "reevaluate",
    "with_options",
]

REFERENCE_TRIES = 5
"""Archive entries re-evaluated with the reference if the search's best fails there."""


def _search(
    mode: BaseMode,
    cfg: OptimizerConfig,
    progress: Callable[[GenerationStats], None] | None,
    screen: BaseMode | None = None,
    fitness: Callable[[np.ndarray], np.ndarray] | None = None,
) -> SearchResult | MultistartResult:
    fitness = fitness if fitness is not None else mode.fitness
    if cfg.method == "multistart":
        samples, starts, iterations = multistart_budget(cfg, mode.lower.size)
        # The ladder grades by the nominal fitness, also under a robust search's (which is
        # 0 wherever the nominal one is).
        ladder = _ladder(mode, cfg)
        return run_multistart(
            fitness,
            mode.lower,
            mode.upper,
            samples=samples,
            starts=starts,
            sigma=cfg.local_sigma,
            iterations=iterations,
            seed=cfg.seed,
            progress=progress,
            screen=None if screen is None else screen.fitness,
            ladder=ladder,
            screen_ladder=None if screen is None or ladder is None else _ladder(screen, cfg),
        )
    init, extra = _initial_population(mode, cfg, fitness)
    if cfg.method == "de":
        res = run_de(
            fitness,
            mode.lower,
            mode.upper,
            population=cfg.population,
            generations=cfg.generations,
            seed=cfg.seed,
            progress=progress,
            stall=cfg.stall,
            archive=ARCHIVE,
            init=init,
        )
        return dataclasses.replace(res, evaluations=res.evaluations + extra)
    settings = GaSettings(
        population=cfg.population,
        generations=cfg.generations,
        crossover=cfg.crossover,
        mutation=cfg.mutation,
        stall=cfg.stall,
        seed=cfg.seed,
        elitism=cfg.elitism,
        archive=ARCHIVE,
        coding=cfg.coding,
    )
    res = run_ga(fitness, mode.lower, mode.upper, settings, progress=progress, init=init)
    return dataclasses.replace(res, evaluations=res.evaluations + extra)


def _ladder(mode: BaseMode, cfg: OptimizerConfig) -> Ladder | None:
    """The duration ladder of a base mode's problem (:mod:`placement.search.ladder`), or
    None when no limit it checks is relieved by a slower traversal."""
    if not relievable(mode.scene):
        return None
    kind = mode.score.kind

    def make(factor: float) -> Callable[[np.ndarray], np.ndarray]:
        slow = slowed(mode.scene, factor)
        return make_mode(
            slow, cfg.mode, constraints=cfg.constraints, floor=cfg.floor,
            score=PopulationFitness(slow, kind),
        ).fitness  # fmt: skip

    return Ladder(make)


def _initial_population(
    mode: BaseMode, cfg: OptimizerConfig, fitness: Callable[[np.ndarray], np.ndarray]
) -> tuple[np.ndarray | None, int]:
    """Generation 0 for init 'feasible': uniform draws, infeasible members redrawn.

    Where the feasible share of the box is small (about 1% for a free base on the paper
    scene), a plain random generation 0 often holds no feasible member, and roulette
    selection then collapses on the first one found. Returns (population or None, the
    evaluations spent beyond one generation).
    """
    if cfg.init == "random" or cfg.init_rounds == 0:
        return None, 0
    rng = np.random.default_rng([cfg.seed, 0x1A17])  # its own stream: the search's is untouched
    pop = rng.uniform(mode.lower, mode.upper, (cfg.population, len(mode.lower)))
    fit = fitness(pop)
    spent = 0
    for _ in range(cfg.init_rounds):
        bad = np.nonzero(fit <= 0)[0]
        if not len(bad):
            break
        draw = rng.uniform(mode.lower, mode.upper, (cfg.population, len(mode.lower)))
        f = fitness(draw)
        spent += cfg.population
        good = np.nonzero(f > 0)[0][: len(bad)]
        pop[bad[: len(good)]] = draw[good]
        fit[bad[: len(good)]] = f[good]
    # The search scores generation 0 again (a memo lookup with the batched evaluator) and
    # counts it; the first scoring and the redraws are the extra evaluations.
    return pop, spent + cfg.population


class _BestSoFar:
    """The search's fitness, passed through, remembering the best vector it scored (for
    a report when the search is interrupted)."""

    def __init__(self, fitness: Callable[[np.ndarray], np.ndarray]) -> None:
        self.fitness = fitness
        self.x: np.ndarray | None = None
        self.f = 0.0
        self.evaluations = 0

    def __call__(self, x: np.ndarray) -> np.ndarray:
        f = self.fitness(x)
        self.evaluations += len(f)
        if len(f):
            i = int(np.argmax(f))
            if f[i] > self.f:
                self.x, self.f = np.array(x[i], dtype=float), float(f[i])
        return f


class SearchInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`optimize`; carries the best placement scored so far.

    Attributes:
        best: The best feasible candidate scored so far (reference-evaluated, not dense),
            or None when none was.
        evaluations: Decision vectors scored before the interruption.
        elapsed_s: Wall time of the search until then [s].
    """

    def __init__(self, best: Candidate | None, evaluations: int, elapsed_s: float) -> None:
        super().__init__("interrupted")
        self.best, self.evaluations, self.elapsed_s = best, evaluations, elapsed_s


def _reference(mode: BaseMode, x: np.ndarray, *, dense: bool) -> Candidate:
    ev, stored = mode.reference(x, dense=dense)
    return Candidate(np.array(x), ev, stored)


def reevaluate(
    problem: Problem, config: OptimizerConfig, candidate: Candidate, *, dense: bool = True
) -> Candidate:
    """A reported candidate evaluated again with the serial reference, by default with the
    dense profile (deviations along the whole spline) that runner-ups are reported without.

    Args:
        problem: The problem the candidate was found for.
        config: The settings of that search (its base mode, constraints and floor).
        candidate: A candidate of its result (``best``, ``runner_ups``, ``candidates``).
        dense: Also the dense profile along the spline.

    Returns:
        The same placement (decision vector), freshly evaluated.
    """
    mode = make_mode(
        problem, config.mode, constraints=config.constraints, floor=config.floor,
        score=PopulationFitness(problem, "serial"),
    )  # fmt: skip
    return _reference(mode, candidate.x, dense=dense)


def _best(mode: BaseMode, res: SearchResult) -> Candidate:
    """The search's best, reference-evaluated; the next archive entries if it fails there."""
    first = _reference(mode, res.best_x, dense=True)
    if first.evaluation.feasible or res.best_fitness <= 0:
        return first
    for x in res.archive_x[:REFERENCE_TRIES]:
        if np.array_equal(x, res.best_x):
            continue
        c = _reference(mode, x, dense=True)
        if c.evaluation.feasible:
            return c
    return first


def _distinct(
    mode: BaseMode, xs: np.ndarray, best: Candidate, top: int, min_distance: float
) -> tuple[Candidate, ...]:
    """Greedy best-first placements among xs (best first) whose base positions are >=
    min_distance apart."""
    picked = [best]
    if top == 1 or not best.evaluation.feasible or len(xs) == 0:
        return tuple(picked)
    positions = mode.base_positions(xs)
    for x, p in zip(xs, positions, strict=True):
        if len(picked) == top:
            break
        if np.array_equal(x, best.x) or any(
            np.linalg.norm(p - c.stored.pos) < min_distance for c in picked
        ):
            continue
        c = _reference(mode, x, dense=False)
        if c.evaluation.feasible:
            picked.append(c)
    return tuple(picked)


def _shift_scorer(
    problem: Problem, robust: RobustFitness | None, score: PopulationFitness
) -> ShiftScorer:
    """The robust search's scorer, or one for the default tolerance (the batched fitness
    where the run's is serial: about 10^3 shifted candidates per assessment)."""
    if robust is not None:
        return robust.scorer
    return ShiftScorer(problem, score if score.kind == "batched" else None)


def _robustness(
    problem: Problem,
    cfg: OptimizerConfig,
    best: Candidate,
    robust: RobustFitness | None,
    score: PopulationFitness,
) -> Robustness:
    """The tolerance the best placement survives (issue 22): over the robust search's
    tolerance, or the default one for a nominal search."""
    ev = best.evaluation
    scorer = _shift_scorer(problem, robust, score)
    return assess(
        scorer.problem, Pose.from_quat(ev.base_pos, ev.base_quat), ev.q_start,
        kind_of(cfg.mode), cfg.robust_tolerance or DEFAULT_ROBUST, scorer=scorer, seed=cfg.seed,
        axis=best.stored.axis_offset,
    )  # fmt: skip


def _axis_note(fixed: OptimizationResult, best: Candidate, turned: bool) -> str:
    """One line on the free tool axis's two stages (search.axis_search)."""
    a, theta = fixed.best.evaluation.ammvr, best.stored.axis_offset
    deg = "; ".join(", ".join(f"{np.degrees(v):.2f}" for v in p) for p in theta or ())
    if not turned:
        return (
            f"free tool axis: the fixed-axis search (AMMVR {a:.6f}) first; the turned stage "
            "found nothing better, so its answer stands at theta = 0"
        )
    return (
        f"free tool axis: the fixed-axis search (AMMVR {a:.6f}) first, then the turned "
        f"stage from its answers: AMMVR {best.evaluation.ammvr:.6f} at theta {deg} deg"
    )


def optimize(
    problem: Problem,
    config: OptimizerConfig | None = None,
    *,
    evaluator: str = "batched",
    progress: Callable[[GenerationStats], None] | None = None,
) -> OptimizationResult:
    """Searches the base placement that maximizes the AMMVR (Eq. 24) of the problem's path.

    Args:
        problem: The problem.
        config: The search settings (default :class:`OptimizerConfig`); see
            :func:`with_options` to apply keyword options to a scene's section.
        evaluator: 'batched' (the default; problems with ``ik: newton`` are scored by the
            serial reference) or 'serial'.
        progress: Called once per generation with the search's statistics.

    Returns:
        The result; ``result.feasible`` is False when every candidate scored 0. The same
        seed gives a bit-identical result (wall time and date aside).

    Raises:
        OptionError: A bad evaluator, or mode 'floor' without a floor spec.
    """
    t0 = time.perf_counter()
    cfg = with_options(config if config is not None else OptimizerConfig())
    if evaluator not in EVALUATORS:
        raise OptionError("evaluator", f"unknown {evaluator!r}", f"use one of {list(EVALUATORS)}")
    score = PopulationFitness(problem, evaluator)
    notes = []
    if score.kind != evaluator:
        notes.append(f"ik: {problem.ik} has no batched evaluator yet: the serial one scored")
    base_mode = make_mode(
        problem, cfg.mode, constraints=cfg.constraints, floor=cfg.floor, score=score
    )
    screen = None
    if cfg.method == "multistart" and problem.collision_checked:
        blind = dataclasses.replace(problem, collisions=None)
        screen = make_mode(
            blind, cfg.mode, constraints=cfg.constraints, floor=cfg.floor,
            score=PopulationFitness(blind, evaluator),
        )  # fmt: skip
    tolerance = cfg.robust_tolerance
    fixed = None  # a free tool axis: the fixed axis's own search first (search.axis_search)
    fixed_problem = fixed_axis(problem) if base_mode.free_axis else None
    if fixed_problem is not None:
        fixed = optimize(
            fixed_problem, dataclasses.replace(cfg, objective="ammvr"), evaluator=evaluator,
            progress=progress,
        )  # fmt: skip
    robust = None if tolerance is None else RobustFitness(base_mode, tolerance, cfg.seed)
    tracked = _BestSoFar(base_mode.fitness if robust is None else robust)
    try:
        if fixed is None:
            found = _search(base_mode, cfg, progress, screen, tracked)
        else:
            found = turned_search(
                base_mode, cfg, tracked, fixed.best, fixed.runner_ups, progress=progress,
                screen=screen,
            )  # fmt: skip
        runs: tuple[LocalRun, ...] = ()
        if isinstance(found, MultistartResult):
            res, runs = found.search, found.runs
            pool = np.array([r.x for r in runs]) if runs else np.zeros((0, len(base_mode.lower)))
        else:
            res = found
            pool = res.archive_x
        worst, turned = None, True
        if robust is None:
            best = _best(base_mode, res)
        else:
            best, worst, tried = verified_candidate(robust, [res.best_x, *pool], cfg.seed)
            nominal_optimum = nominal_polish(robust, cfg.seed)
        if fixed is not None:  # the turned answer only where it is no worse
            fixed_worst = None
            if robust is not None and fixed.robustness is not None:
                fixed_worst = fixed.robustness.worst_ammvr_within
            best, turned = keep_best(
                base_mode, best, fixed.best, turned_worst=worst, fixed_worst=fixed_worst
            )
            notes.append(_axis_note(fixed, best, turned))
        robustness = None
        if fixed is not None and not turned and fixed.robustness is not None:
            robustness = fixed.robustness  # the same placement: theta = 0 is the fixed axis
        elif best.evaluation.feasible:
            robustness = _robustness(problem, cfg, best, robust, score)
        if robust is not None and robustness is not None:
            robustness = dataclasses.replace(
                robustness, robust_search=True, nominal_optimum=nominal_optimum
            )
            if not robustness.survives:
                notes.append(
                    f"none of the {tried} best robust answers survives the whole tolerance "
                    f"ball: {robustness.summary()}"
                )
        initial = _reference(base_mode, res.initial_best_x, dense=True)
        basins = _distinct(base_mode, pool, best, max(cfg.top, 1 + RUNNER_UPS), cfg.min_distance)
        if robustness is not None and robust is not None:  # the 3 runner-ups' margins
            others = margins(
                _shift_scorer(problem, robust, score), basins[1:4],
                robustness.kind, robustness.tolerance, cfg.seed,
            )  # fmt: skip
            robustness = dataclasses.replace(robustness, runner_ups=others)
    except KeyboardInterrupt:
        so_far = None
        if tracked.x is not None:
            so_far = _reference(base_mode, tracked.x, dense=False)
        raise SearchInterrupted(so_far, tracked.evaluations, time.perf_counter() - t0) from None
    candidates = basins[: cfg.top]
    agreeing = found.agreeing(AGREEMENT) if isinstance(found, MultistartResult) else 0
    if cfg.method == "multistart":
        unused = [k for k in POPULATION_METHODS if getattr(cfg, k) != getattr(OptimizerConfig(), k)]
        if unused:
            notes.append(
                f"{', '.join(unused)}: settings of the ga and de methods, unused by multistart "
                "(its budget: samples, starts, local_iterations)"
            )
    if best.evaluation.feasible and len(candidates) < cfg.top:
        notes.append(
            f"only {len(candidates)} of {cfg.top} placements are {cfg.min_distance:g} m apart "
            "among the feasible candidates seen; fix: lower min_distance or raise the budget"
        )
    if cfg.method == "de":
        population = de_population_size(cfg.population, base_mode.lower, base_mode.upper)
    else:
        population = 0 if cfg.method == "multistart" else cfg.population
    out = OptimizationResult(
        scene=problem,
        config=cfg,
        evaluator=score.kind,
        best=best,
        initial_best=initial,
        candidates=candidates,
        runner_ups=basins[1:],
        starts=len(runs) + (fixed.starts if fixed is not None else 0),
        agreeing=agreeing,
        history=res.history,
        best_generation=res.best_generation,
        generations=res.generations,
        evaluations=res.evaluations + (fixed.evaluations if fixed is not None else 0),
        candidate_evaluations=base_mode.candidate_evaluations
        + (fixed.candidate_evaluations if fixed is not None else 0),
        wall_time_s=time.perf_counter() - t0,
        stop_reason=res.stop_reason,
        date=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        notes=tuple(notes),
        population=population,
        samples=(found.samples if isinstance(found, MultistartResult) else 0)
        + (fixed.samples if fixed is not None else 0),
        robustness=robustness,
        fixed_axis=fixed,
    )
    note = budget_note(out, int(np.count_nonzero(base_mode.lower < base_mode.upper)))
    out = dataclasses.replace(out, notes=(*out.notes, note)) if note else out
    if cfg.objective == "cycle_time":  # beyond the paper: the fastest base, from this search
        out = with_cycle_time(problem, cfg, out, evaluator=score.kind)
    if out.best.stored.axis_offset is not None:  # free tool axes: the answer's rotations
        out = dataclasses.replace(out, scene=stored_problem(problem, out.best.stored))
    return out
