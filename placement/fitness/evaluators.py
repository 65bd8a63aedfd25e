"""The fitness of Eq. (25) for a population of candidates, in one call.

:class:`PopulationFitness` is what the search calls. It holds the caches of one run (the
batched evaluator's path cache, the memo of candidates already scored, the collision
checker's assembled cell) and is dropped with the run. Two evaluators stand behind it:

- ``serial``: the reference, :func:`placement.fitness.evaluation.evaluate_at` per
  candidate with MuJoCo kinematics;
- ``batched``: all candidates advance together (:mod:`placement.fitness.batched`); a test
  holds it equal to the serial one. It needs the closed-form IK; a problem with
  ``ik: newton`` is scored by the serial evaluator, and :attr:`PopulationFitness.kind`
  says so.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from placement.errors import ArgumentError
from placement.fitness.approximation import free_base
from placement.fitness.batched import BatchedEvaluator, MemoizedFitness
from placement.fitness.collision import CollisionChecker
from placement.fitness.evaluation import evaluate_at
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.path.orientation import AxisOffset
from placement.robot.kinematics import MujocoKinematics

EVALUATORS = ("serial", "batched")


class PopulationFitness:
    """AMMVR, or 0 when infeasible, of each candidate (Eq. 25), with one run's caches.

    The problem's first path only (:attr:`Problem.paths`): a multi-path search scores the
    others with a :class:`PopulationFitness` each (:mod:`placement.search.base_modes`).

    Args:
        problem: The problem.
        evaluator: 'batched' (the default; closed-form or batched Newton IK) or 'serial'
            (the reference, one candidate at a time).

    Attributes:
        problem: The problem.
        kind: The evaluator actually used ('serial' or 'batched').
    """

    def __init__(self, problem: Problem, evaluator: str = "batched") -> None:
        if evaluator not in EVALUATORS:
            raise ArgumentError(f"evaluator: unknown {evaluator!r}; fix: use one of {EVALUATORS}")
        self.problem = problem
        # One path: with several, the base modes score paths 2.. with their own instances.
        self._first = problem.paths[0]
        self.kind = evaluator
        self._checker: CollisionChecker | None = None
        self._kin = MujocoKinematics(problem.robot)
        self._batched: BatchedEvaluator | None = None
        self._score = self._serial
        if self.kind == "batched":
            self._batched = BatchedEvaluator(problem)
            batched = self._batched
            self._score = MemoizedFitness(lambda q, b, a=None: batched.evaluate(q, b, a).fitness)

    @property
    def checker(self) -> CollisionChecker | None:
        """The run's collision checker (None when the problem checks no collisions); the
        serial reference evaluations of the same run reuse it."""
        if not self.problem.collision_checked:
            return None
        if self._batched is not None:
            return self._batched.checker
        if self._checker is None:
            self._checker = CollisionChecker(self.problem)
        return self._checker

    def __call__(
        self, q_start: np.ndarray, base: Pose | None = None, axis: np.ndarray | None = None
    ) -> np.ndarray:
        """Fitness (P,) of candidates.

        Args:
            q_start: Start configurations (P, n) [rad].
            base: Per-candidate base poses (pos (P, 3), rot (P, 3, 3)), or None for the
                free base of Fig. 2 (T_base = T_d(0) FK(q_s)^-1).
            axis: Per-candidate rotation about the tool z axis on top of the path's
                orientation (a free tool axis): theta (P,) [rad] or the knot values (P, K)
                of a law (:class:`~placement.path.orientation.AxisOffset`), or None.
        """
        q = np.atleast_2d(np.asarray(q_start, dtype=float))
        return self._score(q, base) if axis is None else self._score(q, base, axis)

    def _serial(
        self, q_start: np.ndarray, base: Pose | None, axis: np.ndarray | None = None
    ) -> np.ndarray:
        out = np.zeros(len(q_start))
        for i, q in enumerate(q_start):
            first = self._first
            if axis is not None:  # the path's law turned by axis[i] about the tool z axis
                law, turn = first.path.orientation, np.atleast_1d(axis[i])
                if not isinstance(law, AxisOffset):
                    law = AxisOffset(law, np.zeros(turn.size), None)
                path = dataclasses.replace(
                    first.path, orientation=law.with_offset(law.offset + turn)
                )
                first = dataclasses.replace(first, path=path)
            b = free_base(first.path, self._kin, q) if base is None else base[i]
            ev = evaluate_at(first, q, b, kinematics=self._kin, dense=False, checker=self.checker)
            out[i] = ev.fitness
        return out


def population_fitness(
    problem: Problem,
    q_start: np.ndarray,
    base: Pose | None = None,
    *,
    evaluator: str = "batched",
) -> np.ndarray:
    """AMMVR, or 0 when infeasible, of each candidate (Eq. 25), in one call.

    A one-off: it builds a :class:`PopulationFitness` for this call alone. A search that
    scores many populations keeps one :class:`PopulationFitness` for the run instead.

    Args:
        problem: The problem.
        q_start: Start configurations (P, n) [rad].
        base: Per-candidate base poses, or None for the free base of Fig. 2.
        evaluator: 'serial' or 'batched'.

    Returns:
        Fitness (P,).
    """
    return PopulationFitness(problem, evaluator)(q_start, base)
