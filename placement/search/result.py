"""What a search returns: :class:`Candidate` (a reported placement) and
:class:`OptimizationResult`. Its result file is written by
:func:`placement.scene.result.result_dict`, the one writer (and reader) of the schema.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from placement.fitness.evaluation import Evaluation, with_axis
from placement.fitness.problem import Problem
from placement.search.base_modes import Stored
from placement.search.config import OptimizerConfig
from placement.search.engine import SearchHistory

AGREEMENT = 1e-3
"""Relative distance from the best value within which a local search agrees with it."""
RUNNER_UPS = 5
"""Most placements of other basins reported beside the best."""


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
        """{ammvr, q_start [rad], base: {pos [m], quat (w, x, y, z)}, branch} for the result
        file; with several paths also ``path_branches`` (paths 2..), and with a free tool
        axis ``axis_offset`` (per path, the knot values [rad] of its rotation), so that
        the placement can be re-evaluated exactly (:func:`candidate_problem`)."""
        out = {
            "ammvr": self.evaluation.ammvr,
            "q_start": self.evaluation.q_start.tolist(),
            "base": {"pos": self.stored.pos.tolist(), "quat": self.stored.quat.tolist()},
            "branch": self.stored.branch,
        }
        if self.stored.path_branches:
            out["path_branches"] = list(self.stored.path_branches)
        if self.stored.axis_offset is not None:
            out["axis_offset"] = [list(p) for p in self.stored.axis_offset]
        return out


def candidate_problem(problem: Problem, entry: dict[str, Any]) -> Problem:
    """The problem a reported placement (a :meth:`Candidate.to_dict` entry, e.g. a
    runner-up of the result file) was scored on: its free tool axes at the entry's
    ``axis_offset`` (the problem itself without one)."""
    axis = entry.get("axis_offset")
    return problem if axis is None else with_axis(problem, list(axis))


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
        validation: The verdict of the replay in simulation on the placement reported as
            ``best`` (:class:`placement.workflow.solve.Verdict`, set by the workflow above
            this layer; None when the result was not validated). Anything with a
            ``to_dict()`` method is written to the result file's ``validation`` field.
        objective: With ``optimizer.objective: cycle_time``, the outcome of that objective
            (:meth:`placement.search.objectives.CycleTimeOutcome.to_dict`: the answer's
            time-optimal time and the AMMVR-optimal base's), else None.
        robustness: The installation tolerance ``best`` survives and its worst AMMVR
            within the tolerance (:class:`placement.search.tolerance.Robustness`; None
            when not assessed). Written to the result file's ``robustness`` field.
        fixed_axis: A free-axis scene's fixed-axis search (the same search on the scene
            with each free law at theta = 0, :mod:`placement.search.axis_search`: its
            first stage, whose answer ``best`` is never below), else None.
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
    history: SearchHistory = field(repr=False)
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
    validation: Any = field(default=None, repr=False)
    objective: dict[str, Any] | None = None
    robustness: Any = field(default=None, repr=False)
    fixed_axis: OptimizationResult | None = field(default=None, repr=False)

    @property
    def feasible(self) -> bool:
        """Whether any feasible placement was found."""
        return self.best.evaluation.feasible

    @property
    def ratio(self) -> float:
        """Final AMMVR over the initial generation's best (nan when that was 0)."""
        a0 = self.initial_best.evaluation.ammvr
        return self.best.evaluation.ammvr / a0 if a0 > 0 else float("nan")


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
