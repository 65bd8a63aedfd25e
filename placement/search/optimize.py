"""The optimal location search (Section 4): a GA (or DE) over a base mode, one call per problem.

:func:`optimize` runs the search of an :class:`OptimizerConfig` (a scene's ``optimizer:``
section, :mod:`placement.scene.optimizer_section`, with keyword options applied by
:func:`with_options`) with the population fitness of Eq. (25) and re-evaluates the best candidate
with the serial reference (:func:`placement.fitness.evaluation.evaluate_at`, dense), so the reported
AMMVR, nodes and deviations are those ``placement evaluate`` reproduces from the written
scene. The scene section (all keys optional)::

    optimizer:
      method: ga            # ga | de
      mode: free            # free (x = q_s, the paper's) | floor (x = u, v, yaw), see base_modes
      population: 200       # chromosomes per generation
      generations: 500      # maximum, generation 0 (the random initial one) included
      crossover: 0.7        # p_c per pair (ga only)
      mutation: 0.03        # p_m per gene (ga only)
      stall: 100            # stop after this many generations without improvement
      seed: 0               # same seed -> bit-identical result
      elitism: true         # keep the best chromosome (ga only; the paper's GA has none)
      init: feasible        # feasible: redraw infeasible members of generation 0 (up to
                            # init_rounds x population extra draws); random: the paper's
      init_rounds: 10
      top: 1                # how many distinct placements to report
      min_distance: 0.1     # [m] between the base positions of those placements
      constraints: {base_z: [lo, hi], max_tilt_deg: 20}           # free mode
      floor: {height: 0.0, mount: floor, region: {box: {x: [lo, hi], y: [lo, hi]}},
              yaw_deg: [-180, 180]}                               # floor mode

Errors in the section are :class:`~placement.errors.SceneError` naming ``optimizer.<field>``
(raised when the scene is read); bad keyword options are :class:`OptionError` naming the
keyword.
"""

from __future__ import annotations

import dataclasses
import datetime
import numbers
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from placement.errors import OptionError
from placement.fitness.cycle_time import cell_cycle_time, cycle_times
from placement.fitness.evaluation import Evaluation
from placement.fitness.evaluators import EVALUATORS, PopulationFitness
from placement.fitness.problem import Problem
from placement.search.base_modes import (
    MODES,
    BaseMode,
    FloorSpec,
    FreeConstraints,
    Stored,
    make_mode,
)
from placement.search.de import de_population_size, run_de
from placement.search.engine import ARCHIVE, GaHistory, GaResult, GenerationStats
from placement.search.ga import CODINGS, GaSettings, run_ga
from placement.search.multistart import LocalRun, MultistartResult, run_multistart

METHODS = ("multistart", "ga", "de")
"""multistart: the default, reliable search (:mod:`placement.search.multistart`); ga: the
paper's simple GA (Table 1); de: differential evolution."""
GA_ONLY = ("crossover", "mutation", "elitism", "coding")
MULTISTART_ONLY = ("samples", "starts", "local_sigma", "local_iterations")
POPULATION_METHODS = ("population", "generations", "stall", "init", "init_rounds")
"""Settings of the population searches (ga, de) that multistart does not use."""
# Archive entries re-evaluated with the reference if the search's best fails there.
REFERENCE_TRIES = 5
AGREEMENT = 1e-3
"""Relative distance from the best value within which a local search agrees with it."""
RUNNER_UPS = 5
"""Most placements of other basins reported beside the best."""


@dataclass(frozen=True)
class OptimizerConfig:
    """The search settings (defaults: Table 1, simulation 1, with elitism).

    Attributes:
        method: 'ga' or 'de'.
        mode: 'free' or 'floor'.
        population: Members per generation.
        generations: Maximum generations, generation 0 included.
        crossover: Crossover probability p_c (GA).
        mutation: Mutation probability p_m per gene (GA).
        stall: Generations without improvement before stopping.
        seed: Seed of the search's random generator.
        elitism: Keep the best chromosome from one generation to the next (GA).
        top: Number of distinct placements to report.
        min_distance: Least distance between their base positions [m].
        init: 'feasible' (redraw the infeasible members of generation 0, up to
            ``init_rounds`` rounds of ``population`` draws, evaluations counted) or
            'random' (the paper's plain random generation 0).
        init_rounds: Redraw rounds for init 'feasible'.
        coding: GA chromosome coding, 'real' or 'binary' (GA only).
        samples: Uniform samples of the box that seed the multistart search (None: by
            the mode's dimension, :func:`multistart_budget`).
        starts: Distinct best samples refined locally (multistart; None: by dimension).
        local_sigma: Initial step of each local search, a fraction of each gene's range
            (multistart).
        local_iterations: Most iterations of each local search (multistart; None: by
            dimension).
        constraints: Base constraints of the free mode.
        floor: Plane and region of the floor mode (required by mode 'floor').
    """

    method: str = "multistart"
    mode: str = "free"
    population: int = GaSettings.population
    generations: int = GaSettings.generations
    crossover: float = GaSettings.crossover
    mutation: float = GaSettings.mutation
    stall: int = GaSettings.stall
    seed: int = GaSettings.seed
    elitism: bool = GaSettings.elitism
    top: int = 1
    min_distance: float = 0.1
    init: str = "feasible"
    init_rounds: int = 10
    coding: str = GaSettings.coding
    samples: int | None = None
    starts: int | None = None
    local_sigma: float = 0.03
    local_iterations: int | None = None
    constraints: FreeConstraints = field(default_factory=FreeConstraints)
    floor: FloorSpec | None = None


INITS = ("feasible", "random")
OPTIONS = tuple(
    f.name for f in dataclasses.fields(OptimizerConfig) if f.name not in ("constraints", "floor")
)
"""The settings a keyword option (or a command-line flag) may override."""


def option_problem(name: str, v: Any) -> tuple[str, str] | None:
    """(problem, fix) when ``v`` is not a valid value of setting ``name``, else None."""

    def is_int(x: Any) -> bool:
        return not isinstance(x, bool) and isinstance(x, numbers.Integral)

    def is_num(x: Any) -> bool:
        return not isinstance(x, bool) and isinstance(x, numbers.Real) and bool(np.isfinite(x))

    choices = {"method": METHODS, "mode": MODES, "init": INITS, "coding": CODINGS}
    minimum = {
        "population": 2,
        "generations": 1,
        "stall": 1,
        "seed": 0,
        "top": 1,
        "init_rounds": 0,
        "samples": 1,
        "starts": 1,
        "local_iterations": 1,
    }
    if name in choices and v not in choices[name]:
        return f"unknown {v!r}", f"use one of {list(choices[name])}"
    if name in minimum and (not is_int(v) or v < minimum[name]):
        return (
            f"must be an integer >= {minimum[name]}, got {v!r}",
            f"use an integer >= {minimum[name]}",
        )
    if name in ("crossover", "mutation") and (not is_num(v) or not 0.0 <= v <= 1.0):
        return f"must be a probability in [0, 1], got {v!r}", "use a value in [0, 1], e.g. 0.5"
    if name == "elitism" and not isinstance(v, (bool, np.bool_)):
        return f"must be true or false, got {v!r}", "write true or false"
    if name == "local_sigma" and (not is_num(v) or not 0.0 < v <= 1.0):
        return f"must be a fraction of the range in (0, 1], got {v!r}", "use e.g. 0.03"
    if name == "min_distance" and (not is_num(v) or v < 0):
        return f"must be a distance >= 0 [m], got {v!r}", "use e.g. 0.1"
    return None


@dataclass(frozen=True)
class Candidate:
    """A reported placement.

    Attributes:
        x: Its decision vector in the mode's box.
        evaluation: Serial reference evaluation.
        stored: The values written back to a scene for it.
    """

    x: np.ndarray
    evaluation: Evaluation = field(repr=False)
    stored: Stored

    def to_dict(self) -> dict[str, Any]:
        """{ammvr, q_start [rad], base: {pos [m], quat (w, x, y, z)}} for the result file."""
        return {
            "ammvr": self.evaluation.ammvr,
            "q_start": self.evaluation.q_start.tolist(),
            "base": {"pos": self.stored.pos.tolist(), "quat": self.stored.quat.tolist()},
            "branch": self.stored.branch,
        }


@dataclass(frozen=True, eq=False)
class OptimizationResult:
    """Outcome of :func:`optimize`.

    Attributes:
        scene: The problem optimized (a :class:`~placement.scene.scene.Scene` from a file).
        config: The settings used (scene section merged with the keyword options).
        evaluator: The evaluator actually used.
        best: The best placement (first of ``candidates``), reference-evaluated (dense).
        initial_best: Best of generation 0, reference-evaluated (dense).
        candidates: Up to ``config.top`` placements, best first, base positions at least
            ``config.min_distance`` apart (multistart: the finals of distinct basins).
        runner_ups: The best placements of other basins than the best's, best first (up
            to :data:`RUNNER_UPS`), apart as the candidates are.
        starts: Independent local searches run (multistart; 0 for ga and de).
        agreeing: How many of them ended within :data:`AGREEMENT` of the best value.
        history: Per-generation best, mean and feasible share of the search's fitness.
        best_generation: Generation in which the search's best was first reached.
        generations: Generations run, generation 0 included.
        evaluations: Decision vectors scored.
        candidate_evaluations: (q_s, base) candidates scored (floor mode: up to 8 IK
            branches per vector; fewer when a base check or IK rules them out).
        wall_time_s: Wall time of the whole call [s].
        stop_reason: 'max_generations' or 'stall'.
        date: ISO 8601 time of the run (UTC).
        notes: One-line remarks for the user (evaluator fallback, fewer distinct placements,
            a budget that ran otherwise than asked).
        population: Members per generation that ran (ga: as asked; de: scipy's count,
            :func:`~placement.search.de.de_population_size`; multistart: 0).
        samples: Uniform samples drawn (multistart; 0 for ga and de).
    """

    scene: Problem = field(repr=False)
    config: OptimizerConfig
    evaluator: str
    best: Candidate
    initial_best: Candidate
    candidates: tuple[Candidate, ...]
    runner_ups: tuple[Candidate, ...]
    starts: int
    agreeing: int
    history: GaHistory = field(repr=False)
    best_generation: int
    generations: int
    evaluations: int
    candidate_evaluations: int
    wall_time_s: float
    stop_reason: str
    date: str
    notes: tuple[str, ...] = ()
    population: int = 0
    samples: int = 0

    @property
    def feasible(self) -> bool:
        """Whether any feasible placement was found."""
        return self.best.evaluation.feasible

    @property
    def ratio(self) -> float:
        """Final AMMVR over the initial generation's best (nan when that was 0)."""
        a0 = self.initial_best.evaluation.ammvr
        return self.best.evaluation.ammvr / a0 if a0 > 0 else float("nan")

    def to_result_dict(self) -> dict[str, Any]:
        """The result file's fields (schema in :mod:`placement.scene.result`)."""
        ev, st = self.best.evaluation, self.best.stored
        return {
            "scene": str(self.scene.file),
            "scene_name": self.scene.name,
            "method": self.config.method,
            "seed": self.config.seed,
            "mode": self.config.mode,
            "evaluator": self.evaluator,
            "feasible": ev.feasible,
            "ammvr": ev.ammvr,
            "q_start": ev.q_start.tolist(),
            "base": {"pos": st.pos.tolist(), "quat": st.quat.tolist()},
            "branch": st.branch,
            "nodes": [n.to_dict() for n in ev.nodes],
            # A multi-path scene: each path's start, branch, AMMVR and nodes (path 1 first).
            **(
                {
                    "paths": [
                        {
                            "name": p.label,
                            "feasible": e.feasible,
                            "ammvr": e.ammvr,
                            "branch": e.branch,
                            "q_start": e.q_start.tolist(),
                            "nodes": [n.to_dict() for n in e.nodes],
                        }
                        for p, e in zip(self.scene.paths, ev.per_path, strict=False)
                    ]
                }
                if ev.paths
                else {}
            ),
            "cycle_time": _cycle_time_dict(self.scene, ev),
            "initial_best": self.initial_best.to_dict(),
            "history": {
                "best": self.history.best.tolist(),
                "mean": self.history.mean.tolist(),
                "feasible_share": self.history.feasible_share.tolist(),
            },
            "best_generation": self.best_generation,
            "generations": self.generations,
            "evaluations": self.evaluations,
            "wall_time_s": self.wall_time_s,
            "stop_reason": self.stop_reason,
            "max_position_deviation": _finite_or_none(ev.max_position_deviation),
            "max_orientation_deviation": _finite_or_none(ev.max_orientation_deviation),
            "candidates": [c.to_dict() for c in self.candidates],
            "search": {
                "starts": self.starts,
                "agreeing": self.agreeing,
                "agreement_tolerance": AGREEMENT,
            },
            "runner_ups": [c.to_dict() for c in self.runner_ups],
            "date": self.date,
        }


def budget_dict(res: OptimizationResult) -> dict[str, Any]:
    """What ran beside what was asked, for the result file's ``budget`` field."""
    cfg = res.config
    if cfg.method == "multistart":
        return {"samples": res.samples, "starts": res.starts, "generations": res.generations}
    return {
        "population": res.population,
        "population_asked": cfg.population,
        "generations": res.generations,
        "generations_asked": cfg.generations,
    }


def budget_note(res: OptimizationResult, genes: int) -> str | None:
    """One line when a population search ran another budget than the one asked for (not
    counting a stall stop, which the stop reason reports), else None."""
    cfg = res.config
    if cfg.method != "de":
        return None
    parts = []
    if res.population != cfg.population:
        parts.append(
            f"{res.population} members per generation, not {cfg.population} (scipy's "
            f"population is a multiple of the {genes} genes)"
        )
    if res.stop_reason == "max_generations" and res.generations != cfg.generations:
        parts.append(
            f"{res.generations} generations, not {cfg.generations} (the budget of "
            f"{cfg.population} x {cfg.generations} = {cfg.population * cfg.generations} "
            "evaluations in whole generations)"
        )
    if not parts:
        return None
    return "de ran " + " and ".join(parts)


def _cycle_time_dict(scene: Problem, ev: Evaluation) -> dict[str, Any] | None:
    """The fastest traversals the placement's splines allow (fitness.cycle_time): per path,
    and the cell's sum (the moves between paths not included); None when infeasible."""
    if not ev.feasible:
        return None
    times = cycle_times(scene, ev)
    return {
        "paths": [t.to_dict() for t in times],
        "cell": cell_cycle_time(times).to_dict(),
    }


def _finite_or_none(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def with_options(config: OptimizerConfig, **options: Any) -> OptimizerConfig:
    """``config`` with keyword options applied (an option left at None keeps its value).

    Raises:
        OptionError: An unknown option, a bad value, or a GA-only option with method 'de'.
    """
    unknown = sorted(set(options) - set(OPTIONS))
    if unknown:
        raise OptionError(unknown[0], "not an option of optimize", "drop it")
    given = {k: v for k, v in options.items() if v is not None}
    for key, v in given.items():
        bad = option_problem(key, v)
        if bad:
            raise OptionError(key, *bad)
    method = given.get("method", config.method)
    ga_only = [k for k in GA_ONLY if k in given]
    if method != "ga" and ga_only:
        raise OptionError(ga_only[0], "applies to method 'ga' only", "drop it, or use method 'ga'")
    ms_only = [k for k in MULTISTART_ONLY if k in given]
    if method != "multistart" and ms_only:
        raise OptionError(
            ms_only[0], "applies to method 'multistart' only", "drop it, or use 'multistart'"
        )
    pop_only = [k for k in POPULATION_METHODS if k in given]
    if method == "multistart" and pop_only:
        raise OptionError(
            pop_only[0],
            "applies to methods 'ga' and 'de' only (multistart: samples, starts, local_iterations)",
            "drop it, or use method ga or de",
        )
    for key in ("min_distance", "local_sigma"):
        if key in given:
            given[key] = float(given[key])
    out = dataclasses.replace(config, **given)
    if out.mode == "floor" and out.floor is None:
        raise OptionError(
            "mode",
            "the floor mode needs the scene's optimizer.floor section (plane and region)",
            "add optimizer.floor: {height: 0.0, region: {box: {x: [lo, hi], y: [lo, hi]}}}",
        )
    return out


def _search(
    mode: BaseMode,
    cfg: OptimizerConfig,
    progress: Callable[[GenerationStats], None] | None,
    screen: BaseMode | None = None,
    fitness: Callable[[np.ndarray], np.ndarray] | None = None,
) -> GaResult | MultistartResult:
    fitness = fitness if fitness is not None else mode.fitness
    if cfg.method == "multistart":
        samples, starts, iterations = multistart_budget(cfg, mode.lower.size)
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


def _best(mode: BaseMode, res: GaResult) -> Candidate:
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


def multistart_budget(config: OptimizerConfig, dim: int) -> tuple[int, int, int]:
    """(samples, starts, local iterations) of a multistart run over ``dim`` genes: the
    config's where it sets them, else by dimension. A free base (6 genes): 20,000 samples,
    20 starts, 80 iterations (fewer samples or starts were not reliable on the paper
    scene; 80 iterations reach 99.99 % of the best known there). The 3 genes of the floor
    mode: 5,000 samples, 10 starts, 30 iterations (on the pipe scene 10 iterations already
    reach 99.9 %, and half the starts agree)."""
    small = dim <= 3
    return (
        config.samples if config.samples is not None else (5_000 if small else 20_000),
        config.starts if config.starts is not None else (10 if small else 20),
        config.local_iterations if config.local_iterations is not None else (30 if small else 80),
    )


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
    tracked = _BestSoFar(base_mode.fitness)
    try:
        found = _search(base_mode, cfg, progress, screen, tracked)
        runs: tuple[LocalRun, ...] = ()
        if isinstance(found, MultistartResult):
            res, runs = found.search, found.runs
            pool = np.array([r.x for r in runs]) if runs else np.zeros((0, len(base_mode.lower)))
        else:
            res = found
            pool = res.archive_x
        best = _best(base_mode, res)
        initial = _reference(base_mode, res.initial_best_x, dense=True)
        basins = _distinct(base_mode, pool, best, max(cfg.top, 1 + RUNNER_UPS), cfg.min_distance)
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
            "among the feasible candidates seen; fix: lower --min-distance or raise the budget"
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
        starts=len(runs),
        agreeing=agreeing,
        history=res.history,
        best_generation=res.best_generation,
        generations=res.generations,
        evaluations=res.evaluations,
        candidate_evaluations=base_mode.candidate_evaluations,
        wall_time_s=time.perf_counter() - t0,
        stop_reason=res.stop_reason,
        date=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        notes=tuple(notes),
        population=population,
        samples=found.samples if isinstance(found, MultistartResult) else 0,
    )
    note = budget_note(out, int(np.count_nonzero(base_mode.lower < base_mode.upper)))
    return dataclasses.replace(out, notes=(*out.notes, note)) if note else out
