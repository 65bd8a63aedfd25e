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
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

Fitness = Callable[[np.ndarray], np.ndarray]
"""Batch fitness: x (P, d) -> values (P,), >= 0, 0 = infeasible."""


def _check_int(name: str, value: object, minimum: int, fix: str) -> None:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name}: must be an integer, got {value!r}; fix: {fix}")
    if value < minimum:
        raise ValueError(f"{name}: must be >= {minimum}, got {value}; fix: {fix}")


def _check_probability(name: str, value: object) -> None:
    if (
        isinstance(value, bool)
        or not isinstance(value, numbers.Real)
        or not 0.0 <= float(value) <= 1.0
    ):
        raise ValueError(
            f"{name}: must be a probability in [0, 1], got {value!r}; fix: e.g. {name}=0.5"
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
    archive: int = 2000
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
class GaHistory:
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
class GaResult:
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
    history: GaHistory
    stop_reason: str
    archive_x: np.ndarray
    archive_fitness: np.ndarray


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


def _check_bounds(lower: np.ndarray, upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    lo = np.asarray(lower, dtype=float)
    hi = np.asarray(upper, dtype=float)
    if lo.ndim != 1 or lo.size == 0 or lo.shape != hi.shape:
        raise ValueError(
            f"lower/upper: expected two 1-D arrays of equal length d >= 1, got shapes "
            f"{lo.shape} and {hi.shape}; fix: give one bound per decision variable"
        )
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        raise ValueError("lower/upper: bounds must be finite; fix: give a closed box")
    if np.any(lo > hi):
        j = int(np.argmax(lo > hi))
        raise ValueError(
            f"lower/upper: lower[{j}] = {lo[j]:.6g} > upper[{j}] = {hi[j]:.6g}; "
            "fix: swap or correct the bounds"
        )
    return lo, hi


def _check_init(
    init: np.ndarray | None, lower: np.ndarray, upper: np.ndarray, population: int
) -> np.ndarray | None:
    if init is None:
        return None
    a = np.atleast_2d(np.asarray(init, dtype=float))
    if a.ndim != 2 or a.shape[1] != lower.size or len(a) > population:
        raise ValueError(
            f"init: expected (k, {lower.size}) with k <= population = {population}, got "
            f"shape {np.shape(init)}; fix: give at most `population` seed vectors"
        )
    if not np.all(np.isfinite(a)) or np.any(a < lower) or np.any(a > upper):
        raise ValueError(
            "init: seed vectors must be finite and inside [lower, upper]; "
            "fix: clip them to the bounds"
        )
    return a


def _evaluate(fitness: Fitness, x: np.ndarray) -> np.ndarray:
    # A copy, so an evaluator that writes into its input cannot corrupt the population.
    f = np.asarray(fitness(x.copy()), dtype=float)
    if f.shape != (len(x),):
        raise ValueError(
            f"fitness: returned shape {f.shape} for a batch of {len(x)}; fix: return one "
            "value per row, shape (P,)"
        )
    if not np.all(np.isfinite(f)) or np.any(f < 0):
        raise ValueError(
            "fitness: returned negative or non-finite values; fix: return values >= 0, "
            "0 for infeasible candidates (Eq. 25)"
        )
    return f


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
    t0 = time.perf_counter()

    pop = initial_population(lo, hi, s.population, rng, init=seeds)
    f = _evaluate(fitness, pop)
    evaluations = len(pop)
    archive = Archive(s.archive, lo.size)
    archive.add(pop, f)
    i = int(np.argmax(f))
    best_x, best_f, best_gen = pop[i].copy(), float(f[i]), 0
    initial_x, initial_f = best_x.copy(), best_f
    hist_best, hist_mean, hist_feas = [], [], []

    def record(g: int) -> None:
        hist_best.append(float(f.max()))
        hist_mean.append(float(f.mean()))
        hist_feas.append(float(np.count_nonzero(f > 0)) / len(f))
        if progress is not None:
            progress(
                GenerationStats(
                    g,
                    hist_best[-1],
                    best_f,
                    hist_mean[-1],
                    hist_feas[-1],
                    evaluations,
                    time.perf_counter() - t0,
                )
            )

    record(0)
    stop_reason, g = "max_generations", 0
    while g + 1 < s.generations:
        if g - best_gen >= s.stall:
            stop_reason = "stall"
            break
        g += 1
        pool = pop[select(f, rng)]
        child = crossover(pool, rng, probability=s.crossover)
        child = mutate(
            child, rng, lower=lo, upper=hi, probability=s.mutation, scale=s.mutation_scale
        )
        fc = _evaluate(fitness, child)
        evaluations += len(child)
        archive.add(child, fc)
        if s.elitism:
            # Keep the previous best; its fitness is known, so no extra evaluation.
            e, w = int(np.argmax(f)), int(np.argmin(fc))
            child[w], fc[w] = pop[e], f[e]
        pop, f = child, fc
        i = int(np.argmax(f))
        if f[i] > best_f:
            best_x, best_f, best_gen = pop[i].copy(), float(f[i]), g
        record(g)

    ax, af = archive.arrays()
    return GaResult(
        best_x=_frozen(best_x),
        best_fitness=best_f,
        initial_best_x=_frozen(initial_x),
        initial_best_fitness=initial_f,
        best_generation=best_gen,
        generations=g + 1,
        evaluations=evaluations,
        wall_time_s=time.perf_counter() - t0,
        history=GaHistory(
            _frozen(np.array(hist_best)), _frozen(np.array(hist_mean)), _frozen(np.array(hist_feas))
        ),
        stop_reason=stop_reason,
        archive_x=ax,
        archive_fitness=af,
    )
