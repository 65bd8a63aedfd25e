"""What the search engines share: the checked fitness call, the record of a run (best,
archive, per-generation statistics, progress) and its result.

Both :func:`placement.search.ga.run_ga` and :func:`placement.search.de.run_de` keep a
:class:`SearchRecord` and return its :class:`SearchResult`, so a result means the same
whichever engine produced it.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from placement.errors import ArgumentError

ARCHIVE = 2000
"""Default count of best distinct feasible candidates a run keeps (top-K placements)."""

Fitness = Callable[[np.ndarray], np.ndarray]
"""Batch fitness: x (P, d) -> values (P,), >= 0, 0 = infeasible."""


@dataclass(frozen=True)
class GenerationStats:
    """Progress report passed to the ``progress`` callback once per generation.

    Attributes:
        generation: Generation index (0 = the random initial population).
        best: Best fitness in this generation's population.
        best_so_far: Best fitness ever evaluated.
        mean: Mean fitness of this generation's population.
        feasible_share: Share of the population with fitness > 0, in [0, 1].
        evaluations: Fitness evaluations so far.
        elapsed_s: Wall time since the start [s].
    """

    generation: int
    best: float
    best_so_far: float
    mean: float
    feasible_share: float
    evaluations: int
    elapsed_s: float


@dataclass(frozen=True, eq=False)
class SearchHistory:
    """Per-generation population statistics, index = generation (0 = initial).

    Attributes:
        best: Best fitness of each generation's population (G,).
        mean: Mean fitness (G,).
        feasible_share: Share with fitness > 0 (G,).
    """

    best: np.ndarray
    mean: np.ndarray
    feasible_share: np.ndarray


@dataclass(frozen=True, eq=False)
class SearchResult:
    """Outcome of :func:`run_ga` (or :func:`placement.search.de.run_de`).

    Attributes:
        best_x: Best candidate ever evaluated (d,); when nothing was feasible, a
            zero-fitness member of the initial population.
        best_fitness: Its fitness.
        initial_best_x: Best of generation 0, the paper's "initial solution" (d,).
        initial_best_fitness: Its fitness.
        best_generation: Generation in which ``best_fitness`` was first reached.
        generations: Generations actually run, generation 0 (the initial population)
            counted, so it equals ``len(history.best)``; Table 1's "number of generations".
        evaluations: Total fitness evaluations (candidates, not calls).
        wall_time_s: Wall time of the whole run [s]; the only non-deterministic field.
        history: Per-generation statistics.
        stop_reason: 'max_generations' or 'stall'.
        archive_x: Best distinct feasible candidates ever evaluated (K, d), best first;
            exactly equal vectors are kept once.
        archive_fitness: Their fitness (K,), non-increasing, all > 0.
    """

    best_x: np.ndarray
    best_fitness: float
    initial_best_x: np.ndarray
    initial_best_fitness: float
    best_generation: int
    generations: int
    evaluations: int
    wall_time_s: float
    history: SearchHistory
    stop_reason: str
    archive_x: np.ndarray
    archive_fitness: np.ndarray


class Archive:
    """The best distinct feasible candidates seen, capped at ``capacity``.

    Exactly equal vectors are kept once (with the fitness first seen). Order is by
    fitness descending; equal fitnesses keep their arrival order, so a seeded run gives
    the same archive every time.
    """

    def __init__(self, capacity: int, dim: int) -> None:
        self.capacity = capacity
        self.x = np.empty((0, dim))
        self.f = np.empty(0)
        self._keys: set[bytes] = set()

    def add(self, x: np.ndarray, f: np.ndarray) -> None:
        """Merge candidates x (n, d) with fitness f (n,); only f > 0 is kept."""
        if self.capacity == 0:
            return
        keep = f > 0
        if len(self.f) == self.capacity:
            # Not above the current K-th: it would sort after it and be cut anyway.
            keep &= f > self.f[-1]
        idx = np.flatnonzero(keep)
        if idx.size == 0:
            return
        # + 0.0 turns -0.0 into 0.0, so the byte keys compare values exactly.
        rows = x[idx] + 0.0
        fresh = []
        for j, row in enumerate(rows):
            key = row.tobytes()
            if key not in self._keys:
                self._keys.add(key)
                fresh.append(j)
        if not fresh:
            return
        xs = np.concatenate([self.x, rows[fresh]])
        fs = np.concatenate([self.f, f[idx[fresh]]])
        order = np.argsort(-fs, kind="stable")
        for row in xs[order[self.capacity :]]:
            self._keys.discard(row.tobytes())
        order = order[: self.capacity]
        self.x, self.f = xs[order], fs[order]

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Read-only copies (K, d) and (K,)."""
        return _frozen(self.x), _frozen(self.f)


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, copy=True)
    a.flags.writeable = False
    return a


def check_bounds(lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The box [lower, upper] as float arrays (d,), checked finite, d >= 1, lower <= upper.

    Raises:
        ArgumentError: Naming ``lower/upper``.
    """
    try:
        lo = np.asarray(lower, dtype=float)
        hi = np.asarray(upper, dtype=float)
    except (TypeError, ValueError):
        raise ArgumentError(
            "lower/upper", "not arrays of numbers", "give one bound per decision variable"
        ) from None
    if lo.ndim != 1 or lo.size == 0 or lo.shape != hi.shape:
        raise ArgumentError(
            "lower/upper",
            f"expected two 1-D arrays of equal length d >= 1, got shapes {lo.shape} and {hi.shape}",
            "give one bound per decision variable",
        )
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        raise ArgumentError("lower/upper", "bounds must be finite", "give a closed box")
    if np.any(lo > hi):
        j = int(np.argmax(lo > hi))
        raise ArgumentError(
            "lower/upper",
            f"lower[{j}] = {lo[j]:.6g} > upper[{j}] = {hi[j]:.6g}",
            "swap or correct the bounds",
        )
    return lo, hi


def check_init(
    init: np.ndarray | None, lower: np.ndarray, upper: np.ndarray, population: int
) -> np.ndarray | None:
    """The seed vectors ``init`` as a (k, d) array inside the box, k <= ``population``.

    Raises:
        ArgumentError: Naming ``init``.
    """
    if init is None:
        return None
    try:
        a = np.atleast_2d(np.asarray(init, dtype=float))
    except (TypeError, ValueError):
        a = np.full((0, 0, 0), np.nan)  # refused below
    if a.ndim != 2 or a.shape[1] != lower.size or len(a) > population:
        raise ArgumentError(
            "init",
            f"expected (k, {lower.size}) with k <= population = {population}, got shape "
            f"{np.shape(init)}",
            "give at most `population` seed vectors",
        )
    if not np.all(np.isfinite(a)) or np.any(a < lower) or np.any(a > upper):
        raise ArgumentError(
            "init",
            "seed vectors must be finite and inside [lower, upper]",
            "clip them to the bounds",
        )
    return a


def checked_fitness(fitness: Fitness, x: np.ndarray) -> np.ndarray:
    """``fitness(x)`` (a copy of x, so that an evaluator that writes into its input cannot
    corrupt the population), checked to be (P,) values >= 0.

    Raises:
        ArgumentError: Naming ``fitness``: a wrong shape or a negative or non-finite value.
    """
    f = np.asarray(fitness(x.copy()), dtype=float)
    if f.shape != (len(x),):
        raise ArgumentError(
            "fitness",
            f"returned shape {f.shape} for a batch of {len(x)}",
            "return one value per row, shape (P,)",
        )
    if not np.all(np.isfinite(f)) or np.any(f < 0):
        raise ArgumentError(
            "fitness",
            "returned negative or non-finite values",
            "return values >= 0, 0 for infeasible candidates (Eq. 25)",
        )
    return f


class SearchRecord:
    """The running record of one search: evaluations, best, archive, history, progress.

    An engine calls :meth:`scored` after each fitness call, :meth:`improve` with the
    population it keeps, :meth:`record` once per generation, and :meth:`result` at the end.

    Args:
        dim: Number of decision variables d.
        archive: How many best distinct feasible candidates to keep (0: none).
        progress: Called with :class:`GenerationStats` once per generation, or None.
    """

    def __init__(
        self,
        dim: int,
        archive: int,
        progress: Callable[[GenerationStats], None] | None = None,
    ) -> None:
        self.t0 = time.perf_counter()
        self.archive = Archive(archive, dim)
        self.progress = progress
        self.evaluations = 0
        self.best_x, self.best_f, self.best_generation = np.empty(dim), -1.0, 0
        self.initial: tuple[np.ndarray, float] | None = None
        self.best: list[float] = []
        self.mean: list[float] = []
        self.feasible_share: list[float] = []

    def scored(self, x: np.ndarray, f: np.ndarray, *, archive: bool = True) -> None:
        """Counts a fitness call on x (P, d) with values f (P,) and archives it (not a
        screening call, whose values are not the fitness: ``archive=False``)."""
        self.evaluations += len(f)
        if archive:
            self.archive.add(x, f)

    def improve(self, x: np.ndarray, f: np.ndarray, generation: int) -> None:
        """Takes the best of x (P, d) if it beats the best so far; the first call's best
        is the initial solution (the paper's "initial solution")."""
        i = int(np.argmax(f))
        if f[i] > self.best_f:
            self.best_x, self.best_f, self.best_generation = x[i].copy(), float(f[i]), generation
        if self.initial is None:
            self.initial = (x[i].copy(), float(f[i]))

    def record(self, f: np.ndarray, generation: int) -> None:
        """Appends the statistics of a generation's population fitness f (P,)."""
        self.best.append(float(f.max()))
        self.mean.append(float(f.mean()))
        self.feasible_share.append(float(np.count_nonzero(f > 0)) / len(f))
        if self.progress is not None:
            self.progress(
                GenerationStats(
                    generation,
                    self.best[-1],
                    self.best_f,
                    self.mean[-1],
                    self.feasible_share[-1],
                    self.evaluations,
                    time.perf_counter() - self.t0,
                )
            )

    def result(self, stop_reason: str) -> SearchResult:
        """The run's result; ``generations`` is the number of generations recorded."""
        assert self.initial is not None, "improve() was never called"
        ax, af = self.archive.arrays()
        return SearchResult(
            best_x=_frozen(self.best_x),
            best_fitness=self.best_f,
            initial_best_x=_frozen(self.initial[0]),
            initial_best_fitness=self.initial[1],
            best_generation=self.best_generation,
            generations=len(self.best),
            evaluations=self.evaluations,
            wall_time_s=time.perf_counter() - self.t0,
            history=SearchHistory(
                _frozen(np.array(self.best)),
                _frozen(np.array(self.mean)),
                _frozen(np.array(self.feasible_share)),
            ),
            stop_reason=stop_reason,
            archive_x=ax,
            archive_fitness=af,
        )
