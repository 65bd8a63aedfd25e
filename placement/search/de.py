"""Differential evolution as an alternative search, same contract as :func:`run_ga`.

A thin wrapper over :func:`scipy.optimize.differential_evolution` (minimising -fitness)
that keeps the batch contract: ``vectorized=True`` with ``updating='deferred'`` hands a
whole generation to one fitness call. Not part of the paper; it is here to check the GA.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable

import numpy as np
from scipy.optimize import OptimizeResult, differential_evolution

from placement.checks import integer
from placement.search.engine import (
    ARCHIVE,
    Fitness,
    GenerationStats,
    SearchRecord,
    SearchResult,
    check_bounds,
    check_init,
    checked_fitness,
)

# scipy >= 1.15 names the seed `rng`; older releases only know `seed`.
_SEED_KEYWORD = "rng" if "rng" in inspect.signature(differential_evolution).parameters else "seed"


def de_population_size(population: int, lower: np.ndarray, upper: np.ndarray) -> int:
    """The members per generation scipy will use for a requested ``population``.

    scipy's ``popsize`` multiplies the number of free variables n (those with
    lower < upper, at least 1), with a floor of 5, so the count is
    max(5, ceil(population / n) * n) >= population.

    Args:
        population: Requested members per generation.
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).

    Returns:
        The actual members per generation.
    """
    n = max(1, int(np.count_nonzero(np.asarray(lower) < np.asarray(upper))))
    return max(5, math.ceil(population / n) * n)


def run_de(
    fitness: Fitness,
    lower: np.ndarray,
    upper: np.ndarray,
    *,
    population: int,
    generations: int,
    seed: int,
    progress: Callable[[GenerationStats], None] | None = None,
    init: np.ndarray | None = None,
    stall: int | None = None,
    archive: int = ARCHIVE,
) -> SearchResult:
    """Maximise a non-negative batch fitness over a box by differential evolution.

    Budget: generation 0 evaluates the initial population, each iteration one trial
    population, S members each (S = :func:`de_population_size`, the smallest multiple
    of the free dimension >= ``population``). ``maxiter`` is chosen so that the total
    S * (maxiter + 1) is the closest to ``population * generations``, i.e. within S/2.
    scipy's spread test is switched off (``tol=0`` and a negative ``atol``): otherwise a
    population that is all infeasible (all energies 0) would count as converged at once.
    No polishing (the fitness is not smooth).

    History entries are statistics of the DE population after each generation's
    selection (one-to-one trial vs. member), so ``history.best`` never decreases.

    Args:
        fitness: Batch fitness, x (P, d) -> (P,) values >= 0 (0 = infeasible); called
            once per generation with all S members.
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).
        population: Requested members per generation (rounded up, see above).
        generations: Generation budget, generation 0 included.
        seed: Seed; the same seed and fitness give a bit-identical result.
        progress: Called with :class:`GenerationStats` once per generation.
        init: Optional (k, d) or (d,) vectors seeding the first k members (k <= S); the
            other members are then uniform random instead of scipy's Latin hypercube
            (scipy maps the box to [0, 1] and back, so seeds may move by an ulp).
        stall: Stop when the best has not improved for this many generations
            (None: run the whole budget).
        archive: How many best distinct feasible candidates to keep (0: none).

    Returns:
        A :class:`SearchResult`; ``stop_reason`` is 'max_generations' or 'stall'.
    """
    integer("population", population, minimum=1, fix="give at least 1 member per generation")
    integer("generations", generations, minimum=1, fix="give at least 1 (the initial one)")
    integer("seed", seed, minimum=0, fix="give a non-negative integer")
    if stall is not None:
        integer("stall", stall, minimum=1, fix="give >= 1, or None to run the whole budget")
    integer("archive", archive, minimum=0, fix="give a count >= 0 (0 keeps none)")
    lo, hi = check_bounds(lower, upper)
    size = de_population_size(population, lo, hi)
    seeds = check_init(init, lo, hi, size)
    n_free = max(1, int(np.count_nonzero(lo < hi)))
    maxiter = max(0, round(population * generations / size) - 1)

    if seeds is None:
        start: str | np.ndarray = "latinhypercube"
    else:
        rng = np.random.default_rng(seed)
        start = np.clip(lo + rng.random((size, lo.size)) * (hi - lo), lo, hi)
        start[: len(seeds)] = seeds

    rec = SearchRecord(lo.size, archive, progress)
    generation, stop_reason = 0, "max_generations"

    def energy(xT: np.ndarray) -> np.ndarray:
        # scipy's vectorised call passes the batch as columns, (d, S).
        x = np.ascontiguousarray(xT.T)
        f = checked_fitness(fitness, x)
        first = rec.initial is None
        rec.scored(x, f)
        rec.improve(x, f, generation)
        if first:
            # The first call is the initial population, generation 0; later generations
            # are recorded after scipy's selection, in the callback.
            rec.record(f, generation)
        return -f

    def callback(intermediate_result: OptimizeResult) -> None:
        nonlocal generation, stop_reason
        generation += 1
        rec.record(-np.asarray(intermediate_result.population_energies), generation)
        # As in run_ga, the generation budget wins a tie with the stall test.
        if stall is not None and generation < maxiter and generation - rec.best_generation >= stall:
            stop_reason = "stall"
            raise StopIteration

    differential_evolution(
        energy,
        np.column_stack([lo, hi]),
        maxiter=maxiter,
        popsize=math.ceil(population / n_free),
        tol=0.0,
        atol=-1.0,
        polish=False,
        init=start,
        updating="deferred",
        vectorized=True,
        callback=callback,
        **{_SEED_KEYWORD: seed},
    )

    return rec.result(stop_reason)
