"""The optimal location search of Section 4: a simple real-coded genetic algorithm.

A chromosome is a box-bounded real vector x (in the main use the start configuration
q(s_s), 6 joint angles within their limits, but nothing here assumes d = 6). The fitness
is a *batch* callable ``fitness(x (P, d)) -> (P,)`` with values >= 0, 0 marking an
infeasible candidate (Eq. 25); each generation is evaluated in exactly one call, so a
vectorised evaluator drops in unchanged.

The operators follow Goldberg's simple GA, real-coded:

- reproduction: fitness-proportional (roulette-wheel) selection by stochastic sampling
  with replacement; a zero-fitness chromosome is never chosen (it "has zero probability
  to survive", Section 4), unless the whole population is zero, then selection is uniform;
- crossover: each consecutive pair of the mating pool, with probability p_c, is blended
  gene by gene, x1' = a x1 + (1 - a) x2, x2' = (1 - a) x1 + a x2, a fresh a ~ U(0, 1) per
  gene, so children stay in the parents' hull (hence in the box) and keep the pair's sum;
- mutation: each gene, with probability p_m, gets Gaussian noise of sigma = 10 % of its
  range, reflected back into the box.

Departure from the paper: optional elitism (on by default), see :class:`GaSettings`.
"""

from __future__ import annotations

import numbers
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from placement.search.engine import (
    ARCHIVE,
    Fitness,
    GaResult,
    GenerationStats,
    SearchRecord,
    _check_bounds,
    _check_init,
    _check_int,
    _check_probability,
    _evaluate,
)


@dataclass(frozen=True)
class GaSettings:
    """Control parameters of the GA (Table 1 defaults: simulation 1).

    Attributes:
        population: Chromosomes per generation (odd sizes are fine: the last one of the
            mating pool then has no partner and is copied).
        generations: Maximum number of generations, generation 0 (the random initial
            population) included, so at most ``population * generations`` evaluations.
        crossover: Crossover probability p_c per pair.
        mutation: Mutation probability p_m per gene.
        stall: Stop when the best fitness has not improved for this many generations
            (the paper's "same solution for enough consecutive generations").
        seed: Seed of the single random generator; same seed and fitness give a
            bit-identical result.
        elitism: The best chromosome of the previous generation replaces the worst of the
            new one, so the population best never decreases. The paper's simple GA has no
            elitism; set False to reproduce it (the best ever seen is still reported).
        archive: How many best distinct feasible candidates to remember (top-K
            placements); 0 keeps none.
        mutation_scale: Mutation sigma as a fraction of each gene's range (upper - lower).
    """

    population: int = 200
    generations: int = 500
    crossover: float = 0.7
    mutation: float = 0.03
    stall: int = 100
    seed: int = 0
    elitism: bool = True
    archive: int = ARCHIVE
    mutation_scale: float = 0.1

    def __post_init__(self) -> None:
        _check_int("population", self.population, 2, "give at least 2 chromosomes")
        _check_int("generations", self.generations, 1, "give at least 1 (the initial one)")
        _check_probability("crossover", self.crossover)
        _check_probability("mutation", self.mutation)
        _check_int("stall", self.stall, 1, "give >= 1; stall >= generations disables it")
        _check_int("seed", self.seed, 0, "give a non-negative integer")
        if not isinstance(self.elitism, (bool, np.bool_)):
            raise ValueError(f"elitism: must be True or False, got {self.elitism!r}")
        _check_int("archive", self.archive, 0, "give a count >= 0 (0 keeps none)")
        s = self.mutation_scale
        if isinstance(s, bool) or not isinstance(s, numbers.Real) or not 0.0 < float(s) < 1e6:
            raise ValueError(
                f"mutation_scale: must be a positive fraction of the range, got {s!r}; "
                "fix: e.g. mutation_scale=0.1"
            )


# --- operators (pure: inputs are not modified) -------------------------------------------


def initial_population(
    lower: np.ndarray,
    upper: np.ndarray,
    size: int,
    rng: np.random.Generator,
    *,
    init: np.ndarray | None = None,
) -> np.ndarray:
    """Uniform random population in the box, optionally seeded.

    Args:
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).
        size: Number of chromosomes P.
        rng: Random generator.
        init: Optional (k, d) chromosomes, k <= P, placed in the first k rows. The
            uniform draw is made for all P rows regardless, so the other rows do not
            depend on k.

    Returns:
        Population (P, d).
    """
    pop = lower + rng.random((size, lower.size)) * (upper - lower)
    # Rounding of lower + u*(upper - lower) can land one ulp outside.
    pop = np.clip(pop, lower, upper)
    if init is not None:
        pop[: len(init)] = init
    return pop


def select(fitness: np.ndarray, rng: np.random.Generator, size: int | None = None) -> np.ndarray:
    """Roulette-wheel selection by stochastic sampling with replacement.

    Each of ``size`` independent spins picks i with probability f_i / sum(f); a zero
    fitness has a zero-width slot and is never picked. If all fitnesses are 0 the pick is
    uniform.

    Args:
        fitness: Fitness values (P,), >= 0.
        rng: Random generator.
        size: Number of picks (default P).

    Returns:
        Indices into the population (size,).
    """
    n = len(fitness) if size is None else size
    cum = np.cumsum(fitness, dtype=float)
    total = cum[-1]
    u = rng.random(n)
    if not total > 0:
        return np.minimum((u * len(fitness)).astype(np.intp), len(fitness) - 1)
    # side='right' skips zero-width slots; u < 1 keeps the index below P.
    return np.searchsorted(cum, u * total, side="right")


def crossover(pool: np.ndarray, rng: np.random.Generator, *, probability: float) -> np.ndarray:
    """Per-gene arithmetic blend of consecutive pairs (rows 0-1, 2-3, ...).

    With probability ``probability`` a pair (x1, x2) becomes
    x1' = a x1 + (1 - a) x2, x2' = (1 - a) x1 + a x2, one a ~ U(0, 1) per gene; otherwise
    it is copied. An odd last row is copied. Children lie in the parents' hull per gene
    and x1' + x2' = x1 + x2 (up to rounding).

    Args:
        pool: Mating pool (P, d).
        rng: Random generator.
        probability: Crossover probability p_c per pair.

    Returns:
        Offspring (P, d).
    """
    out = pool.copy()
    m = len(pool) // 2
    x1, x2 = pool[0 : 2 * m : 2], pool[1 : 2 * m : 2]
    mate = rng.random(m) < probability
    a = rng.random((m, pool.shape[1]))
    lo, hi = np.minimum(x1, x2), np.maximum(x1, x2)
    # Clip to the hull: a x1 + (1-a) x2 can round one ulp past the parents (and the box).
    c1 = np.clip(a * x1 + (1.0 - a) * x2, lo, hi)
    c2 = np.clip((1.0 - a) * x1 + a * x2, lo, hi)
    out[0 : 2 * m : 2] = np.where(mate[:, None], c1, x1)
    out[1 : 2 * m : 2] = np.where(mate[:, None], c2, x2)
    return out


def reflect(x: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Fold values back into [lower, upper] by mirror reflection at the bounds.

    Values already inside are returned bit-unchanged; genes with lower == upper are set
    to the bound.

    Args:
        x: Values (..., d).
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).

    Returns:
        Values inside the box, same shape.
    """
    width = upper - lower
    span = np.where(width > 0, 2.0 * width, 1.0)
    y = np.mod(x - lower, span)
    y = np.where(y > width, span - y, y)
    folded = np.clip(lower + y, lower, upper)
    return np.where((x < lower) | (x > upper), folded, x)


def mutate(
    pop: np.ndarray,
    rng: np.random.Generator,
    *,
    lower: np.ndarray,
    upper: np.ndarray,
    probability: float,
    scale: float = 0.1,
) -> np.ndarray:
    """Gaussian mutation of each gene with probability ``probability``.

    Args:
        pop: Population (P, d), inside the box.
        rng: Random generator.
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).
        probability: Mutation probability p_m per gene.
        scale: Sigma as a fraction of (upper - lower).

    Returns:
        Mutated population (P, d), reflected into the box.
    """
    hit = rng.random(pop.shape) < probability
    noise = rng.standard_normal(pop.shape) * (scale * (upper - lower))
    return reflect(np.where(hit, pop + noise, pop), lower, upper)


# --- shared with placement.search.de ------------------------------------------------------------


# --- the search ---------------------------------------------------------------------------


def run_ga(
    fitness: Fitness,
    lower: np.ndarray,
    upper: np.ndarray,
    settings: GaSettings | None = None,
    *,
    progress: Callable[[GenerationStats], None] | None = None,
    init: np.ndarray | None = None,
) -> GaResult:
    """Maximise a non-negative batch fitness over a box with the simple GA.

    Generation 0 is the random initial population; each further generation is
    selection -> crossover -> mutation -> one fitness call on the whole new population
    -> elitism (optional). The run stops after ``settings.generations`` generations or
    when the best has not improved for ``settings.stall`` generations.

    Args:
        fitness: Batch fitness, x (P, d) -> (P,) values >= 0 (0 = infeasible). Called
            exactly once per generation with the whole population.
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).
        settings: GA parameters (default :class:`GaSettings`).
        progress: Called with :class:`GenerationStats` after each generation; the GA
            itself prints nothing.
        init: Optional (k, d) or (d,) vectors seeding the first k chromosomes of the
            initial population, k <= population.

    Returns:
        The result; all arrays are read-only.
    """
    s = GaSettings() if settings is None else settings
    if not isinstance(s, GaSettings):
        raise ValueError(f"settings: expected GaSettings, got {type(s).__name__}")
    lo, hi = _check_bounds(lower, upper)
    seeds = _check_init(init, lo, hi, s.population)
    rng = np.random.default_rng(s.seed)
    rec = SearchRecord(lo.size, s.archive, progress)

    pop = initial_population(lo, hi, s.population, rng, init=seeds)
    f = _evaluate(fitness, pop)
    rec.scored(pop, f)
    rec.improve(pop, f, 0)
    rec.record(f, 0)
    stop_reason, g = "max_generations", 0
    while g + 1 < s.generations:
        if g - rec.best_generation >= s.stall:
            stop_reason = "stall"
            break
        g += 1
        pool = pop[select(f, rng)]
        child = crossover(pool, rng, probability=s.crossover)
        child = mutate(
            child, rng, lower=lo, upper=hi, probability=s.mutation, scale=s.mutation_scale
        )
        fc = _evaluate(fitness, child)
        rec.scored(child, fc)
        if s.elitism:
            # Keep the previous best; its fitness is known, so no extra evaluation.
            e, w = int(np.argmax(f)), int(np.argmin(fc))
            child[w], fc[w] = pop[e], f[e]
        pop, f = child, fc
        rec.improve(pop, f, g)
        rec.record(f, g)
    return rec.result(stop_reason)
