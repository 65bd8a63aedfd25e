"""A guide for the search where the trajectory's limits bind: the duration ladder.

Where the joint accelerations (or torques, speeds) bind on most of the box, the feasible
set is a few scattered pockets (the S spline of ``benchmarks/scenes/s_curve_paper_puma.yaml``
at 3.25 s: 5 feasible samples in 20,000), and the fitness (Eq. 25: 0 when infeasible) is
flat outside them: a local search that starts outside sees nothing, one inside sees a
cliff. The constrained optimum lies on that cliff, where the fastest joint reaches its
limit.

The ladder grades the infeasible side. Traversing the same path more slowly (time scaled
by a factor k: s(t) -> s(t / k)) divides the joint speeds by k and the accelerations by
k^2 (q_dot = q' s_dot, q_ddot = q'' s_dot^2 + q' s_ddot) and lowers the torques' inertial
part, while the nodes, the AMMVR (Eq. 24, a ratio of velocities) and every other check
stay the same. So a candidate's *level* is the smallest factor of :data:`FACTORS` at which
it is feasible (0: at the scene's own speed; ``len(FACTORS) + 1``: at none), and the
search ranks candidates by (level, -AMMVR): a local search outside a pocket climbs down
the levels into it, one on its edge is told which infeasible neighbours are nearly
feasible. Only the levels' ranking is used; the fitness, the best and every result stay
those of the scene's own speed.

Cost: one fitness call at the slowest factor (the gate) for every infeasible candidate,
and the intermediate factors only for those the gate accepts. :func:`binds` decides on a
first batch of samples whether the ladder is worth it (the limits must reject most of
what the slowest factor accepts), so a scene whose limits do not bind pays for one batch.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from placement.fitness.cycle_time import joint_accel_limits
from placement.fitness.problem import Problem
from placement.path.speed_law import SpeedLaw

__all__ = ["BIND_RATIO", "FACTORS", "Ladder", "Slowed", "binds", "relievable", "slowed"]

FACTORS = (1.1, 1.25, 1.5, 2.0)
"""Time-scale factors of the ladder's levels 1..4 (accelerations at 83, 64, 44, 25 % of
the scene's); the last is the gate."""
BIND_RATIO = 5.0
"""The ladder is used when the gate accepts at least this many times as many samples as
the scene's own speed (and at least :data:`BIND_LEAST`). Below, the plain multistart
suffices and costs a third to a half: on the paper scene (14-26 feasible samples of the
first 4,000 on seeds 0-3, 40-47 at the gate: 1.8-3.4x) it reaches 99.98-100 % of its best
known unguided; the S spline at 3.25 s (1 and 939) does not (99.05 %), the UR5e wave of
``benchmarks/scenes/s_wave_ur5e.yaml`` has 193 of 3,755 (19x)."""
BIND_LEAST = 3
"""Least samples the gate must accept beyond the scene's own speed to use the ladder."""
LEVEL_STEP = 1e6
"""Rank offset between two levels (above any AMMVR)."""

Fitness = Callable[[np.ndarray], np.ndarray]


class Slowed(SpeedLaw):
    """A speed law traversed ``factor`` times more slowly: s(t) = law.s(t / factor).

    Args:
        law: The scene's law.
        factor: Time-scale factor k > 0 (speeds / k, accelerations / k^2).
    """

    def __init__(self, law: SpeedLaw, factor: float) -> None:
        if not factor > 0:
            raise ValueError(f"factor: must be > 0, got {factor}")
        self.law, self.factor = law, float(factor)

    def __repr__(self) -> str:
        return f"Slowed({self.law!r}, {self.factor})"

    def duration(self, length: float) -> float:
        return self.factor * self.law.duration(length)

    def speed(self, s: ArrayLike, length: float) -> np.ndarray:
        return np.asarray(self.law.speed(s, length)) / self.factor

    def acceleration(self, s: ArrayLike, length: float) -> np.ndarray:
        return np.asarray(self.law.acceleration(s, length)) / self.factor**2

    def breakpoints(self, length: float) -> np.ndarray:
        return self.law.breakpoints(length)

    def time(self, s: ArrayLike, length: float) -> np.ndarray:
        return self.factor * np.asarray(self.law.time(s, length))

    def arc_length(self, t: ArrayLike, length: float) -> np.ndarray:
        return self.law.arc_length(np.asarray(t, dtype=float) / self.factor, length)

    def to_dict(self) -> dict[str, Any]:
        return {"type": "slowed", "factor": self.factor, "law": self.law.to_dict()}


def slowed(problem: Problem, factor: float) -> Problem:
    """The problem with every path traversed ``factor`` times more slowly."""

    def one(p: Problem) -> Problem:
        return dataclasses.replace(p, speed_law=Slowed(p.speed_law, factor))

    out = one(problem)
    if problem.other_paths:
        out = dataclasses.replace(out, other_paths=tuple(one(p) for p in problem.other_paths))
    return out


def relievable(problem: Problem) -> bool:
    """Whether a slower traversal can relieve a limit the fitness checks: joint speeds
    (Eq. 16) or, with the limits between the nodes on, accelerations or torques."""
    for p in problem.paths:
        robot = p.robot
        if np.any(np.isfinite(robot.speed_limits)):
            return True
        if p.options.spline_limits and (
            joint_accel_limits(robot) is not None or np.any(np.isfinite(robot.torque_limits))
        ):
            return True
    return False


class Ladder:
    """The level and AMMVR of candidates (the module docstring), from the fitness at each
    factor of :data:`FACTORS` (the base mode's fitness of a :func:`slowed` problem).

    Args:
        make: The fitness of the problem slowed by a factor (built on first use).
        factors: The levels' factors, increasing (the last is the gate).
    """

    def __init__(
        self, make: Callable[[float], Fitness], factors: Sequence[float] = FACTORS
    ) -> None:
        if not factors or list(factors) != sorted(factors) or factors[0] <= 1.0:
            raise ValueError(f"factors: give increasing factors > 1, got {factors}")
        self.make, self.factors = make, tuple(float(k) for k in factors)
        self._fitness: dict[int, Fitness] = {}
        self.evaluations = 0

    @property
    def none(self) -> int:
        """The level of a candidate feasible at no factor."""
        return len(self.factors) + 1

    def fitness(self, level: int, x: np.ndarray) -> np.ndarray:
        """Fitness (P,) of x at a level (1 .. len(factors))."""
        if level not in self._fitness:
            self._fitness[level] = self.make(self.factors[level - 1])
        self.evaluations += len(x)
        return np.asarray(self._fitness[level](x), dtype=float)

    def gate(self, x: np.ndarray) -> np.ndarray:
        """Fitness (P,) of x at the slowest factor."""
        return self.fitness(len(self.factors), x)

    def grade(
        self, x: np.ndarray, f: np.ndarray, *, gate_first: bool = True
    ) -> tuple[np.ndarray, np.ndarray]:
        """(level (P,), AMMVR (P,)) of candidates x whose fitness at the scene's speed is f:
        level 0 where f > 0, else the first factor at which the candidate is feasible.

        Args:
            x: Candidates (P, d).
            f: Their fitness at the scene's speed (P,).
            gate_first: Score the gate first, the other factors only where it accepts
                (cheaper where most candidates are far from feasible: uniform samples);
                else the factors from the fastest up, each where the faster ones reject
                (cheaper near a feasible pocket: a local search's candidates).
        """
        x, f = np.asarray(x, dtype=float), np.asarray(f, dtype=float)
        level = np.where(f > 0, 0, self.none)
        value = np.where(f > 0, f, 0.0)
        todo = np.nonzero(f <= 0)[0]
        order = list(range(1, len(self.factors) + 1))
        if gate_first and todo.size:
            g = self.gate(x[todo])
            ok = g > 0
            level[todo[ok]], value[todo[ok]] = len(self.factors), g[ok]
            todo, order = todo[ok], order[:-1]
        for k in order:  # faster first: the smallest level
            if todo.size == 0:
                break
            v = self.fitness(k, x[todo])
            hit = v > 0
            level[todo[hit]], value[todo[hit]] = k, v[hit]
            todo = todo[~hit]
        return level, value

    def rank(self, x: np.ndarray, f: np.ndarray, *, gate_first: bool = True) -> np.ndarray:
        """A value to maximize (P,): f where f > 0, else below every feasible value, higher
        for a lower level, then for a higher AMMVR (``gate_first`` as :meth:`grade`)."""
        level, value = self.grade(x, f, gate_first=gate_first)
        return np.where(level == 0, f, -LEVEL_STEP * level + value)


def binds(ladder: Ladder, x: np.ndarray, f: np.ndarray) -> bool:
    """Whether the limits a slower traversal relieves reject most of what the gate accepts
    on samples x whose fitness is f (:data:`BIND_RATIO`, :data:`BIND_LEAST`)."""
    feasible = int(np.count_nonzero(f > 0))
    rest = np.nonzero(f <= 0)[0]
    gated = feasible + int(np.count_nonzero(ladder.gate(x[rest]) > 0)) if rest.size else feasible
    return gated - feasible >= BIND_LEAST and gated >= BIND_RATIO * feasible
