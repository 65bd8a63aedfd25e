"""The robust search's fitness (issue 22, item 2): the worst AMMVR over an installation
tolerance, and the verified choice of the robust answer.

With ``optimizer.robust: {position_mm: 5, yaw_deg: 0.5}`` the search maximizes, instead of
the fitness of Eq. (25) at x, its minimum over a fixed, seeded set of base errors in the
tolerance ball (:func:`robust_points`: the axis extremes, directions on the surface and
points inside), each scored on the candidate's IK branch
(:class:`~placement.search.tolerance.ShiftScorer`): every check must hold for every
sampled installation. :class:`RobustFitness` spends the ball only where it can matter:

1. the nominal fitness of every candidate (one batched call, memoized) bounds its robust
   value from above (the nominal base is a sample of the ball);
2. candidates are taken in decreasing nominal order, in chunks; a chunk whose nominal
   values cannot beat the best robust value found so far ends the batch (those
   candidates keep their nominal value, an upper bound below the best);
3. with a collision check, the ball is first scored collision-blind (never below the
   real fitness, and much cheaper where the motion is collision-free: the check is most of
   the cost of a feasible candidate); only candidates whose blind worst still beats the
   best are checked for collisions;
4. in each of those stages the ball's samples go :data:`GROUP` at a time, those that most
   often dropped a candidate below the best so far first (near an optimum one side of the
   ball binds: its samples decide most candidates alone), and a candidate leaves at the
   first group that drops it.

The answer is then checked by the adversarial search of
:func:`placement.search.tolerance.worst_within` (:func:`verified_candidate`), and the next
local run's answer is taken when it fails.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from placement.fitness.evaluation import evaluate_with_base
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.search.base_modes import BaseMode, FloorBase, Stored
from placement.search.multistart import run_multistart
from placement.search.result import Candidate
from placement.search.tolerance import (
    RobustTolerance,
    ShiftScorer,
    ball_points,
    kind_of,
    worst_within,
)

CHUNK = 32
"""Candidates whose ball is scored in one call."""
GROUP = 3
"""Ball samples per call of a stage: a candidate that one group drops below the best robust
value so far is not scored on the others."""
SURFACE = {3: 8, 6: 12}
"""Seeded surface directions of the search's ball beside the axis extremes, by dimension
(3: a floor base; 6: a free one)."""
INTERIOR = 4
"""Seeded inner points of the search's ball."""
INFLATE = 1.1
"""The search's samples lie on a ball this much larger than the tolerance, so that the
directions between them are covered at the tolerance itself (the adversarial check of the
answer is at the tolerance)."""
POLISH_BOX = 0.05
"""Half-width of the box of the nominal polish around the best nominal x seen, a fraction
of each gene's range."""
POLISH_SAMPLES = 12
"""Uniform samples of the nominal polish (one local search of 10 iterations follows)."""
VERIFY_TRIES = 6
"""Answers tried, best robust value first, until one passes the adversarial check."""


def robust_points(k: int, seed: int, path_dims: int = 0) -> np.ndarray:
    """The search's fixed normalized ball samples (S, k): the axis extremes first (with a
    part tolerance, the last ``path_dims`` coordinates are the path offset's)."""
    surface = SURFACE.get(k - path_dims, 2 * k) + 4 * path_dims
    return INFLATE * ball_points(k, surface, INTERIOR, seed, path_dims)


class RobustFitness:
    """x (P, d) -> the worst fitness over the tolerance ball of each row's best branch.

    Args:
        mode: The search's base mode (its candidates and population fitness).
        tolerance: The installation tolerance.
        seed: Seed of the ball samples (the search's seed).

    Attributes:
        best: The best robust value scored so far.
        nominal_best: The best nominal fitness scored so far, and its x.
        ball_candidates: Candidates whose ball was scored (at least its axis extremes).
    """

    def __init__(self, mode: BaseMode, tolerance: RobustTolerance, seed: int) -> None:
        self.mode = mode
        self.kind = kind_of(mode.name)
        self.scales = tolerance.scales(self.kind)
        dims = tolerance.path_dims
        self.points = robust_points(len(self.scales), seed, dims)
        self.scorer = ShiftScorer(mode.scene, mode.score, dims)
        # The collision-blind fitness is never below the real one: a cheap bound first.
        self.blind = None
        if mode.scene.collision_checked:
            self.blind = ShiftScorer(_blind(mode.scene), path_dims=dims)
        self.kills = np.zeros(len(self.points))
        self.blind_kills = np.zeros(len(self.points))
        self.best = 0.0
        self.nominal_best: tuple[float, np.ndarray | None] = (0.0, None)
        self.ball_candidates = 0

    def candidate_values(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per candidate of x: (robust value or its upper bound, owner row, q_start); a
        free tool axis at each candidate's own rotation (its theta genes)."""
        x = np.atleast_2d(x)
        c = self.mode.candidates(x)
        axis = self.mode.axes(x[c.owner])
        nominal = self.scorer(c.base, c.q_start, axis=axis)
        self.mode.candidate_evaluations += len(c.owner)
        if len(nominal):
            i = int(np.argmax(nominal))
            if nominal[i] > self.nominal_best[0]:
                self.nominal_best = (float(nominal[i]), np.array(x[c.owner[i]]))
        value = nominal.copy()
        order = np.argsort(-nominal, kind="stable")
        for at in range(0, len(order), CHUNK):
            rows = order[at : at + CHUNK]
            rows = rows[nominal[rows] > self.best]
            if not rows.size:
                break  # sorted: no later candidate can beat the best either
            self.ball_candidates += rows.size
            stages = [(self.scorer, self.kills)]
            if self.blind is not None:
                stages.insert(0, (self.blind, self.blind_kills))
            for scorer, kills in stages:
                rows = self._stage(scorer, kills, c.base, c.q_start, rows, value, axis)
                if not rows.size:
                    break
            if rows.size:
                self.best = max(self.best, float(value[rows].max()))
        return value, c.owner, c.q_start

    def _stage(
        self,
        scorer: ShiftScorer,
        kills: np.ndarray,
        base: Pose,
        q: np.ndarray,
        rows: np.ndarray,
        value: np.ndarray,
        axis: tuple[np.ndarray | None, ...] | None = None,
    ) -> np.ndarray:
        """Lowers ``value[rows]`` to the worst over the ball by ``scorer``, :data:`GROUP`
        samples at a time, the samples that most often dropped a candidate to the best so
        far first (``kills``, counted per sample over the run; the axis extremes first at
        the start); a candidate stops at the first group that drops it there. ``axis``:
        the candidates' free tool axes (per path (M, K) [rad], absolute), or None.

        Returns:
            The rows still above the best.
        """
        order = np.argsort(-kills, kind="stable")
        for at in range(0, len(order), GROUP):
            part = order[at : at + GROUP]
            at_rows = None if axis is None else tuple(None if a is None else a[rows] for a in axis)
            f = scorer.ball(base[rows], q[rows], self.points[part], self.scales, at_rows)
            value[rows] = np.minimum(value[rows], f.min(axis=1))
            dropped = value[rows] <= self.best
            np.add.at(kills, part[np.argmin(f[dropped], axis=1)], 1)
            rows = rows[~dropped]
            if not rows.size:
                break
        return rows

    def learn(self, d: np.ndarray) -> None:
        """Adds a normalized error d (k,) to the ball samples (one the adversary found
        failing), at the samples' inflated radius, first in the order of the stages."""
        self.points = np.vstack([self.points, INFLATE * np.asarray(d, dtype=float)])
        top = max(self.kills.max(initial=0.0), self.blind_kills.max(initial=0.0)) + 1.0
        self.kills = np.append(self.kills, top)
        self.blind_kills = np.append(self.blind_kills, top)

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """Eq. (25) taken at the worst sampled installation, per row of x (P, d)."""
        x = np.atleast_2d(np.asarray(x, dtype=float))
        out = np.zeros(len(x))
        value, owner, _ = self.candidate_values(x)
        if len(owner):
            np.maximum.at(out, owner, value)
        return out


def _blind(problem: Problem) -> Problem:
    """The problem with its collision check off, on every path."""
    others = tuple(dataclasses.replace(p, collisions=None) for p in problem.other_paths)
    return dataclasses.replace(problem, collisions=None, other_paths=others)


def robust_candidate(fitness: RobustFitness, x: np.ndarray, *, dense: bool) -> Candidate:
    """The reference evaluation of x on its most robust branch (the floor mode's
    reference would take the branch of the best nominal AMMVR)."""
    mode = fitness.mode
    if not isinstance(mode, FloorBase):
        ev, stored = mode.reference(x, dense=dense)
        return Candidate(np.array(x), ev, stored)
    saved = fitness.best
    fitness.best = 0.0  # score every branch's ball, not only those beating the best
    value, _, q = fitness.candidate_values(np.atleast_2d(x))
    fitness.best = saved
    ev, stored = mode.reference(x, dense=dense)
    ik = mode.scene.closed_form
    if not len(value) or ik is None or value.max() <= 0.0:  # no branch survives: nominal
        return Candidate(np.array(x), ev, stored)
    branch = ik.branch_name(q[int(np.argmax(value))])
    if branch == stored.branch:
        return Candidate(np.array(x), ev, stored)
    base = Pose.from_quat(stored.pos, stored.quat)
    ev = evaluate_with_base(
        mode.turned(x), base, branch=branch, dense=dense, checker=mode.score.checker
    )
    paths = tuple(e.branch for e in ev.paths[1:])
    stored = Stored(stored.pos, stored.quat, None, branch, paths, stored.axis_offset)
    return Candidate(np.array(x), ev, stored)


def verified_candidate(
    fitness: RobustFitness, xs: list[np.ndarray], seed: int
) -> tuple[Candidate, float, int]:
    """The first of ``xs`` (best robust value first) whose reference evaluation is
    feasible and whose adversarial worst within the tolerance is > 0.

    When the adversary finds an installation that fails a tried answer, that error joins
    the fitness's ball samples (:meth:`RobustFitness.learn`) and the answers not tried yet
    are ranked again by their robust value over the enlarged ball (the search's values
    missed that direction, so their order may be wrong too).

    Returns:
        (the candidate, evaluated dense; its worst fitness within the tolerance; how many
        were tried). When none passes: the first feasible one tried (worst 0), or when
        none is feasible, the best nominal placement the search scored.
    """
    first: tuple[Candidate, float] | None = None
    tried = 0
    unique = [x for i, x in enumerate(xs) if not any(np.array_equal(x, y) for y in xs[:i])]
    todo = unique[:VERIFY_TRIES]
    while todo:
        x = todo.pop(0)
        tried += 1
        c = robust_candidate(fitness, x, dense=True)
        if not c.evaluation.feasible:
            continue
        base = Pose.from_quat(c.evaluation.base_pos, c.evaluation.base_quat)
        worst, d = worst_within(
            fitness.scorer, base, c.evaluation.q_start, fitness.scales, seed=seed,
            axis=c.stored.axis_offset,
        )  # fmt: skip
        if first is None:
            first = (c, worst)
        if worst > 0.0:
            return c, worst, tried
        if todo:  # a direction the samples missed: rank the rest over the enlarged ball
            fitness.learn(d)
            saved = fitness.best
            fitness.best = 0.0  # exact values, not bounds
            values = fitness(np.array(todo))
            fitness.best = saved
            todo = [todo[i] for i in np.argsort(-values, kind="stable")]
    if first is None and fitness.nominal_best[1] is not None:
        # nothing tried is feasible even nominally: the best nominal placement scored
        return robust_candidate(fitness, fitness.nominal_best[1], dense=True), 0.0, tried
    if first is None:
        return robust_candidate(fitness, xs[0], dense=True), 0.0, tried
    return first[0], first[1], tried


def nominal_polish(fitness: RobustFitness, seed: int) -> float:
    """The nominal optimum, for the price of robustness: the best nominal fitness the
    robust search scored, refined by a small multistart (:data:`POLISH_SAMPLES` samples, one
    local search) in a box of :data:`POLISH_BOX` around it."""
    f0, x0 = fitness.nominal_best
    if x0 is None:
        return 0.0
    mode = fitness.mode
    half = POLISH_BOX * (mode.upper - mode.lower)
    lo, hi = np.maximum(mode.lower, x0 - half), np.minimum(mode.upper, x0 + half)
    res = run_multistart(
        mode.fitness, lo, hi, samples=POLISH_SAMPLES, starts=1, sigma=0.2, iterations=10,
        seed=seed,
    )  # fmt: skip
    return max(f0, res.search.best_fitness)
