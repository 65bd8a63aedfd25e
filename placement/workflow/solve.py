"""One workflow from a problem to a placement that passes validation: :func:`solve`.

1. Search (:func:`placement.search.optimize.optimize`): the best placement by AMMVR
   (Eq. 24) under the fitness's checks, and the best placements of other basins.
2. Validate the best (:func:`placement.sim.validate.validate`, or ``validate_cell`` for a
   scene of several paths): the replay in MuJoCo checks what the fitness may not
   (joint accelerations, torques, the closed loop, collisions along the whole motion).
3. When it fails, validate the other basins' best placements in AMMVR order and take the
   first that passes; it is evaluated again with the dense profile
   (:func:`placement.search.optimize.reevaluate`), so its reported deviations are finite.

4. When the search finds nothing feasible, search again with the limits that a slower
   traversal relieves (joint speeds, accelerations, torques) off; if that finds one:
   the best placement under every other check, validated, gives the diagnosis (what
   binds, where, the slowest admissible duration, a junction to blend); it becomes the
   result's ``best``, which the verdict marks failed (nothing may be written).

The result is the search's :class:`~placement.search.result.OptimizationResult` with
``best`` the chosen placement and ``validation`` a :class:`Verdict`: the report of the
chosen placement, why each candidate tried before it failed, and, when none passes, a
:class:`~placement.workflow.diagnosis.Diagnosis` (what binds, where, what to change).
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from placement.errors import NoTrajectoryError, OptionError
from placement.fitness.evaluation import Evaluation
from placement.fitness.evaluators import PopulationFitness
from placement.fitness.problem import Problem
from placement.fitness.time_optimal import resolve
from placement.fitness.trajectory import Placed
from placement.geometry.pose import Pose
from placement.scene.joint_margin import true_limits
from placement.search import optimize as search
from placement.search.base_modes import stored_problem
from placement.search.config import OptimizerConfig
from placement.search.engine import GenerationStats
from placement.search.result import Candidate, OptimizationResult
from placement.sim.validate import CellReport, ValidationReport, validate_cell
from placement.sim.validate import validate as validate_path
from placement.workflow.diagnosis import Diagnosis, diagnose

__all__ = [
    "Attempt",
    "Verdict",
    "diagnosed",
    "placed_of",
    "placed_paths_of",
    "relaxed",
    "solve",
    "validated",
]

Report = ValidationReport | CellReport
RELIEVED = ("joint_speed", "joint_acceleration", "joint_torque")
"""Fitness failures that a slower traversal (or a smoother path) can relieve."""
RELAXED_LABEL = "best under the other checks"
"""The attempt's label of the best placement with the speed, acceleration and torque
limits off (step 4 of the module docstring)."""
_TIME = re.compile(r"t\s*=\s*(-?[\d.]+)\s*s")


def placed_of(problem: Problem, evaluation: Evaluation) -> Placed:
    """The ``(q_start, base, nodes)`` triple that the replay takes, of a path's evaluation.

    Raises:
        NoTrajectoryError: The evaluation is infeasible before any spline exists.
    """
    if not evaluation.feasible or len(evaluation.nodes) < 2:
        raise NoTrajectoryError(f"{problem.file}: the placement is infeasible: {evaluation.reason}")
    base = Pose.from_quat(evaluation.base_pos, evaluation.base_quat)
    return Placed(evaluation.q_start, base, evaluation.nodes)


def placed_paths_of(problem: Problem, evaluation: Evaluation) -> list[Placed]:
    """:func:`placed_of` for every path of the problem (one base), in path order.

    Raises:
        OptionError: The evaluation is not of every path of this problem.
        NoTrajectoryError: A path is infeasible before any spline exists.
    """
    if not problem.other_paths:
        return [placed_of(problem, evaluation)]
    if len(evaluation.per_path) != len(problem.paths):
        raise OptionError(
            "placement",
            f"holds {len(evaluation.per_path)} paths, the scene {len(problem.paths)}",
            "give the evaluation of every path of this scene",
        )
    base = Pose.from_quat(evaluation.base_pos, evaluation.base_quat)
    out = []
    for k, e in enumerate(evaluation.per_path, 1):
        if not e.feasible or len(e.nodes) < 2:
            raise NoTrajectoryError(f"{problem.file}: path {k} is infeasible: {e.reason}")
        out.append(Placed(e.q_start, base, e.nodes))
    return out


def replay(problem: Problem, evaluation: Evaluation, **options: Any) -> Report:
    """Validates one evaluated placement (every path of a multi-path problem; a
    ``time_optimal`` speed law replayed as timed for this placement)."""
    problem = true_limits(problem)  # a joint margin narrows the search, not the replay
    if problem.other_paths:
        placed = placed_paths_of(problem, evaluation)
        return validate_cell(resolve(problem, placed), placed, **options)
    p = placed_of(problem, evaluation)
    return validate_path(resolve(problem, p), p.q_start, p.base, p.nodes, **options)


def first_failure(report: Report) -> tuple[str, str]:
    """(check, one-line message) of the first failed check of a report ('', '' if none);
    in a cell, the check is prefixed ``path k:`` or names the move."""
    if isinstance(report, CellReport):
        for k, r in enumerate(report.reports, 1):
            name, message = first_failure(r)
            if name:
                return f"path {k}: {name}", message
        for k, m in enumerate(report.moves, 1):
            if not m.passed:
                return f"move {k}-{k + 1}: collisions", m.message
        return "", ""
    for c in report.checks:
        if not c.passed:
            return c.name, c.message
    return "", ""


def failure_time(message: str) -> float | None:
    """The first ``t=... s`` of a check's message [s], or None."""
    m = _TIME.search(message)
    return float(m.group(1)) if m else None


@dataclass(frozen=True)
class Attempt:
    """One placement validated.

    Attributes:
        label: 'best', or 'other basin k' (the k-th runner-up, 1-based, best first).
        ammvr: Its AMMVR.
        report: Its validation report.
    """

    label: str
    ammvr: float
    report: Report

    @property
    def passed(self) -> bool:
        return self.report.passed

    @property
    def failed(self) -> list[str]:
        """Names of the failed checks."""
        return list(self.report.failed)

    def why(self) -> str:
        """Its first failure in a few words: ``joint_acceleration at t=0.41 s``."""
        name, message = first_failure(self.report)
        if not name:
            return "passes"
        t = failure_time(message)
        return name if t is None else f"{name} at t={t:.2f} s"

    def to_dict(self) -> dict[str, Any]:
        _, message = first_failure(self.report)
        return {
            "candidate": self.label,
            "ammvr": self.ammvr,
            "passed": self.passed,
            "failed": self.failed,
            "why": None if self.passed else self.why(),
            "message": message or None,
        }


@dataclass(frozen=True)
class Verdict:
    """What validation said about a search's placements.

    Attributes:
        attempts: The placements validated, in the order tried (the best first, then the
            other basins by AMMVR), up to and including the first that passes.
        chosen: Index in ``attempts`` of the placement reported (the first that passes),
            None when none passes.
        diagnosis: When none passes: what binds and what to change; else None.
    """

    attempts: tuple[Attempt, ...]
    chosen: int | None
    diagnosis: Diagnosis | None = None

    @property
    def passed(self) -> bool:
        """The reported placement passes every check."""
        return self.chosen is not None

    @property
    def report(self) -> Report:
        """The report of the chosen placement (of the best when none passes)."""
        return self.attempts[0 if self.chosen is None else self.chosen].report

    @property
    def failed(self) -> list[str]:
        """The failed checks of the chosen placement (of the best when none passes)."""
        return list(self.report.failed)

    @property
    def fallback(self) -> bool:
        """A placement of another basin was chosen because the best fails."""
        return bool(self.chosen)

    def note(self) -> str | None:
        """One line when a runner-up was chosen (why, and which), else None."""
        if not self.fallback:
            return None
        best, pick = self.attempts[0], self.attempts[self.chosen or 0]
        between = [a.why() for a in self.attempts[1 : self.chosen]]
        skipped = f"; {len(between)} more fail ({', '.join(between)})" if between else ""
        return (
            f"the best (AMMVR {best.ammvr:.4f}) fails {best.why()}{skipped}; wrote the best "
            f"that passes, AMMVR {pick.ammvr:.4f} ({pick.label})"
        )

    def summary(self) -> str:
        """'passed', or 'failed: <checks>' (the chosen's, or the best's)."""
        return "passed" if self.passed else "failed: " + ", ".join(self.failed)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``passed``, ``chosen`` (a label or None), ``failed``, ``note``,
        ``tried`` (each attempt), ``diagnosis`` and the chosen's ``report``."""
        return {
            "passed": self.passed,
            "chosen": None if self.chosen is None else self.attempts[self.chosen].label,
            "failed": self.failed,
            "note": self.note(),
            "tried": [a.to_dict() for a in self.attempts],
            "diagnosis": None if self.diagnosis is None else self.diagnosis.to_dict(),
            "report": self.report.to_dict(),
        }


def validated(problem: Problem, result: OptimizationResult, **options: Any) -> OptimizationResult:
    """The result with ``best`` the first of its best and its runner-ups that passes
    validation, and ``validation`` the :class:`Verdict`.

    A runner-up that is chosen is evaluated again with the dense profile; it also leads
    ``candidates``, from which the placements that failed are dropped, and its robustness
    (the tolerance it survives) replaces the failed best's. When none passes,
    ``best`` stays the search's and the verdict carries a diagnosis.

    Args:
        problem: The problem searched.
        result: A feasible search result.
        **options: ``dt`` and ``tracking_tolerance`` of the replay.
    """
    pool = (result.best, *result.runner_ups)
    labels = ["best"] + [f"other basin {k}" for k in range(1, len(pool))]
    attempts: list[Attempt] = []
    chosen: int | None = None
    for k, cand in enumerate(pool):
        report = replay(stored_problem(problem, cand.stored), cand.evaluation, **options)
        attempts.append(Attempt(labels[k], cand.evaluation.ammvr, report))
        if report.passed:
            chosen = k
            break
    if chosen is None:
        verdict = Verdict(tuple(attempts), None, diagnose(problem, attempts[0].report))
        return dataclasses.replace(result, validation=verdict)
    verdict = Verdict(tuple(attempts), chosen)
    if chosen == 0:
        return dataclasses.replace(result, validation=verdict)
    pick = search.reevaluate(problem, result.config, pool[chosen])
    failed = [c.x for c in pool[:chosen]]

    def kept(c: Candidate) -> bool:
        return not any(np.array_equal(c.x, x) for x in [*failed, pick.x])

    # The robustness reported is of the placement written, not of the best that failed.
    robustness = result.robustness
    if robustness is not None and pick.evaluation.feasible:
        score = PopulationFitness(problem, result.evaluator)
        robustness = search._robustness(problem, result.config, pick, None, score)
    return dataclasses.replace(
        result,
        scene=stored_problem(problem, pick.stored),  # free tool axes at the pick's rotation
        best=pick,
        candidates=(pick, *[c for c in result.candidates if kept(c)])[: result.config.top],
        runner_ups=tuple(c for c in result.runner_ups if kept(c)),
        validation=verdict,
        robustness=robustness,
    )


def relaxed(problem: Problem) -> Problem:
    """The problem without the limits a slower traversal relieves: no joint-speed limits
    (Eq. 16) and no limits between the nodes (ranges, speeds, accelerations, torques),
    on every path; every other check (reach, singularities, ranges at the nodes,
    deviations, collisions) kept."""

    def one(p: Problem) -> Problem:
        robot = dataclasses.replace(p.robot, speed_limits=np.full(p.robot.n, np.inf))
        options = dataclasses.replace(p.options, spline_limits=False)
        return dataclasses.replace(p, robot=robot, options=options)

    out = one(problem)
    if problem.other_paths:
        out = dataclasses.replace(out, other_paths=tuple(one(p) for p in problem.other_paths))
    return out


def diagnosed(
    problem: Problem,
    result: OptimizationResult,
    config: OptimizerConfig | None,
    evaluator: str,
    **options: Any,
) -> OptimizationResult:
    """Step 4: an infeasible search is searched again without the limits of
    :data:`RELIEVED`; when that finds a placement, it becomes the ``best`` with a failed
    :class:`Verdict` and the diagnosis; else the result is returned as it is.

    Whether the limits were what bound is told by the second search, not by the first
    one's ``best``: when nothing was feasible that is an arbitrary zero-fitness sample,
    whose failure (often a joint range at a node, where the samples that reach the path
    all fail at a line-arc junction) says nothing of the others."""
    other = search.optimize(relaxed(problem), config, evaluator=evaluator)
    if not other.feasible:
        return result
    report = replay(stored_problem(problem, other.best.stored), other.best.evaluation, **options)
    attempt = Attempt(RELAXED_LABEL, other.best.evaluation.ammvr, report)
    verdict = Verdict((attempt,), None, diagnose(problem, report))
    return dataclasses.replace(
        result, best=other.best, candidates=(other.best,), runner_ups=(), validation=verdict
    )


def solve(
    problem: Problem,
    config: OptimizerConfig | None = None,
    *,
    evaluator: str = "batched",
    progress: Callable[[GenerationStats], None] | None = None,
    validate: bool = True,
    **validation: Any,
) -> OptimizationResult:
    """Searches the best placement, validates it, and falls back on the best placement of
    another basin that passes (see the module docstring).

    Args:
        problem: The problem (a scene).
        config: The search settings (default :class:`OptimizerConfig`).
        evaluator: 'batched' or 'serial' (the reference).
        progress: Called once per generation with the search's statistics.
        validate: False: the search's result as is (``validation`` None).
        **validation: ``dt`` [s] and ``tracking_tolerance`` of the replay.

    Returns:
        The result; ``result.validation.passed`` says whether ``result.best`` passes
        every check (``validation`` is None when ``validate`` is False, or when the search
        found nothing feasible for another reason than the limits of :data:`RELIEVED`).

    Raises:
        OptionError: A bad setting or evaluator.
        SearchInterrupted: Ctrl-C during the search.
    """
    res = search.optimize(problem, config, evaluator=evaluator, progress=progress)
    if not validate:
        return res
    if not res.feasible:
        return diagnosed(problem, res, config, evaluator, **validation)
    return validated(problem, res, **validation)
