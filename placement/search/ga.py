"""The optimal location search of Section 4: Goldberg's simple genetic algorithm, in two
codings.

A chromosome is a box-bounded real vector x (in the main use the start configuration
q(s_s), 6 joint angles within their limits, but nothing here assumes d = 6). The fitness
is a *batch* callable ``fitness(x (P, d)) -> (P,)`` with values >= 0, 0 marking an
infeasible candidate (Eq. 25); each generation is evaluated in exactly one call, so a
vectorised evaluator drops in unchanged.

Reproduction is the same in both codings: fitness-proportional (roulette-wheel)
selection by stochastic sampling with replacement; a zero-fitness chromosome is never
chosen (it "has zero probability to survive", Section 4), unless the whole population is
zero, then selection is uniform.

``coding='real'`` (the default of :class:`GaSettings`), the genes are the reals:

- crossover: each consecutive pair of the mating pool, with probability p_c, is blended
  gene by gene, x1' = a x1 + (1 - a) x2, x2' = (1 - a) x1 + a x2, a fresh a ~ U(0, 1) per
  gene, so children stay in the parents' hull (hence in the box) and keep the pair's sum;
- mutation: each gene, with probability p_m, gets Gaussian noise of sigma = 10 % of its
  range, reflected back into the box.

``coding='binary'``, Goldberg's (1989) simple GA as the paper cites it: the chromosome is
one bit string, each gene an unsigned ``bits``-bit integer k (plain binary, most
significant bit first) mapped linearly onto its range, x = lower + k (upper - lower) /
(2**bits - 1) (Goldberg's "multiparameter mapped fixed-point coding"; Gray coding would
remove the Hamming cliffs but is not the simple GA the paper cites):

- crossover: each consecutive pair, with probability p_c, is cut at one point c drawn
  uniformly from 1 .. L - 1 (L = d * bits, the whole string, across gene borders) and the
  tails beyond c are swapped;
- mutation: each *bit*, with probability p_m, is flipped; so p_m = 0.03 on 6 genes of 16
  bits flips about 2.9 bits of a chromosome, where the real coding mutates about 0.18
  genes.

The generation-0 population of the binary coding is a uniform random bit string per
chromosome (so uniform on the grid of the box); seed vectors (``init``) are encoded on the
nearest grid point, so the fitness sees them within half a resolution step.

Departure from the paper: optional elitism (on by default), see :class:`GaSettings`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from placement.checks import choice, integer, probability, real
from placement.errors import ArgumentError, OptionError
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

CODINGS = ("real", "binary")
"""Chromosome codings of the GA."""

BITS = 16
"""Default bits per gene of the binary coding: 65,536 levels per gene, a resolution of
(upper - lower) / 65,535, about 1.4e-4 rad (0.008 deg) on a 9.3 rad joint range."""

MAX_BITS = 52
"""Most bits per gene: the integer k and the decoded value stay exact in a float64."""


@dataclass(frozen=True)
class GaSettings:
    """Control parameters of the GA (Table 1 defaults: simulation 1).

    Attributes:
        population: Chromosomes per generation (odd sizes are fine: the last one of the
            mating pool then has no partner and is copied).
        generations: Maximum number of generations, generation 0 (the random initial
            population) included, so at most ``population * generations`` evaluations.
        crossover: Crossover probability p_c per pair.
        mutation: Mutation probability p_m per gene (real coding) or per bit (binary
            coding).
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
        coding: 'real' (blend crossover, Gaussian mutation) or 'binary' (Goldberg's bit
            strings: one-point crossover, bit-flip mutation with p_m per bit).
        bits: Bits per gene of the binary coding (1 .. 52), plain binary; the
            resolution of a gene is (upper - lower) / (2**bits - 1). Unused by the real
            coding.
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
    coding: str = "real"
    bits: int = BITS

    def __post_init__(self) -> None:
        counts = (
            ("population", self.population, 2, "give at least 2 chromosomes"),
            ("generations", self.generations, 1, "give at least 1 (the initial one)"),
            ("stall", self.stall, 1, "give >= 1; stall >= generations disables it"),
            ("seed", self.seed, 0, "give a non-negative integer"),
            ("archive", self.archive, 0, "give a count >= 0 (0 keeps none)"),
        )
        for name, value, least, fix in counts:
            integer(name, value, minimum=least, fix=fix, error=OptionError)
        probability("crossover", self.crossover, error=OptionError)
        probability("mutation", self.mutation, error=OptionError)
        if not isinstance(self.elitism, (bool, np.bool_)):
            raise OptionError(
                "elitism", f"must be True or False, got {self.elitism!r}", "give True or False"
            )
        choice("coding", self.coding, CODINGS, error=OptionError)
        bits = f"give 1 .. {MAX_BITS} bits per gene, e.g. bits={BITS}"
        integer("bits", self.bits, minimum=1, maximum=MAX_BITS, fix=bits, error=OptionError)
        real(
            "mutation_scale",
            self.mutation_scale,
            above=0.0,
            maximum=1e6,
            fix="give a positive fraction of the range, e.g. mutation_scale=0.1",
            error=OptionError,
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


# --- binary coding (pure: inputs are not modified) ----------------------------------------


def encode(x: np.ndarray, lower: np.ndarray, upper: np.ndarray, bits: int = BITS) -> np.ndarray:
    """Bit strings of real vectors: each gene the nearest of 2**bits grid levels.

    Gene j of x becomes the unsigned integer k = round((x_j - lower_j) / (upper_j -
    lower_j) * (2**bits - 1)), written in plain binary, most significant bit first; gene
    0 takes bits 0 .. bits - 1 of the string, gene 1 the next ``bits``, and so on. A fixed
    gene (lower == upper) encodes as k = 0.

    Args:
        x: Values (..., d) inside [lower, upper].
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).
        bits: Bits per gene.

    Returns:
        Bits (..., d * bits), dtype uint8, values 0 or 1.
    """
    levels = float(2**bits - 1)
    width = upper - lower
    u = np.divide(x - lower, width, out=np.zeros(np.shape(x)), where=width > 0)
    k = np.rint(np.clip(u, 0.0, 1.0) * levels).astype(np.uint64)
    shifts = np.arange(bits - 1, -1, -1, dtype=np.uint64)
    out = (k[..., None] >> shifts) & np.uint64(1)
    return out.astype(np.uint8).reshape(*np.shape(x)[:-1], lower.size * bits)


def decode(
    genome: np.ndarray, lower: np.ndarray, upper: np.ndarray, bits: int = BITS
) -> np.ndarray:
    """Real vectors of bit strings, the inverse of :func:`encode` on the grid.

    Gene j = lower_j + k_j (upper_j - lower_j) / (2**bits - 1), k_j the unsigned integer of
    its ``bits`` bits (most significant first); so all-zero bits give lower, all-one bits
    upper, and ``decode(encode(x))`` is within half a step (upper - lower) / (2 (2**bits -
    1)) of x.

    Args:
        genome: Bits (..., d * bits), values 0 or 1.
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).
        bits: Bits per gene.

    Returns:
        Values (..., d) inside [lower, upper].
    """
    g = np.asarray(genome).reshape(*np.shape(genome)[:-1], lower.size, bits)
    weights = 2.0 ** np.arange(bits - 1, -1, -1)
    k = g @ weights  # exact: an integer below 2**52
    # Rounding of lower + k * step can land one ulp outside.
    return np.clip(lower + k * ((upper - lower) / float(2**bits - 1)), lower, upper)


def random_genomes(size: int, length: int, rng: np.random.Generator) -> np.ndarray:
    """Uniform random bit strings, each bit 0 or 1 with probability 1/2.

    Args:
        size: Number of chromosomes P.
        length: Bits per chromosome L.
        rng: Random generator.

    Returns:
        Bits (P, L), dtype uint8.
    """
    return rng.integers(0, 2, (size, length), dtype=np.uint8)


def one_point_crossover(
    pool: np.ndarray, rng: np.random.Generator, *, probability: float
) -> np.ndarray:
    """Goldberg's one-point crossover of consecutive pairs of bit strings (rows 0-1, 2-3, ...).

    With probability ``probability`` a pair is cut at one point c, uniform in 1 .. L - 1
    (the whole string, gene borders ignored), and the two tails (bits c .. L - 1) are
    swapped; otherwise it is copied. An odd last row is copied, and so is every pair when
    L = 1 (no cut point). At every position the pair keeps its two bits.

    Args:
        pool: Mating pool of bit strings (P, L).
        rng: Random generator.
        probability: Crossover probability p_c per pair.

    Returns:
        Offspring (P, L).
    """
    out = pool.copy()
    m, length = len(pool) // 2, pool.shape[1]
    x1, x2 = pool[0 : 2 * m : 2], pool[1 : 2 * m : 2]
    mate = rng.random(m) < probability
    cut = rng.integers(1, max(length, 2), m)
    swap = mate[:, None] & (np.arange(length) >= cut[:, None]) & (length > 1)
    out[0 : 2 * m : 2] = np.where(swap, x2, x1)
    out[1 : 2 * m : 2] = np.where(swap, x1, x2)
    return out


def flip_bits(genome: np.ndarray, rng: np.random.Generator, *, probability: float) -> np.ndarray:
    """Bit-flip mutation: each bit, independently with probability ``probability``, flips.

    Args:
        genome: Bit strings (P, L).
        rng: Random generator.
        probability: Mutation probability p_m per bit.

    Returns:
        Mutated bit strings (P, L).
    """
    return genome ^ (rng.random(genome.shape) < probability).astype(genome.dtype)


# --- the search ---------------------------------------------------------------------------


def run_ga(
    fitness: Fitness,
    lower: np.ndarray,
    upper: np.ndarray,
    settings: GaSettings | None = None,
    *,
    progress: Callable[[GenerationStats], None] | None = None,
    init: np.ndarray | None = None,
) -> SearchResult:
    """Maximise a non-negative batch fitness over a box with the simple GA.

    Generation 0 is the random initial population; each further generation is
    selection -> crossover -> mutation -> one fitness call on the whole new population
    -> elitism (optional). The run stops after ``settings.generations`` generations or
    when the best has not improved for ``settings.stall`` generations. The operators are
    those of ``settings.coding`` (see the module docstring); the binary coding evaluates,
    records and archives the decoded real vectors, so the result reads the same.

    Args:
        fitness: Batch fitness, x (P, d) -> (P,) values >= 0 (0 = infeasible). Called
            exactly once per generation with the whole population.
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).
        settings: GA parameters (default :class:`GaSettings`).
        progress: Called with :class:`GenerationStats` after each generation; the GA
            itself prints nothing.
        init: Optional (k, d) or (d,) vectors seeding the first k chromosomes of the
            initial population, k <= population (binary coding: on the nearest grid
            point).

    Returns:
        The result; all arrays are read-only.
    """
    s = GaSettings() if settings is None else settings
    if not isinstance(s, GaSettings):
        raise ArgumentError(
            "settings", f"expected GaSettings, got {type(s).__name__}", "give GaSettings(...)"
        )
    lo, hi = check_bounds(lower, upper)
    seeds = check_init(init, lo, hi, s.population)
    rng = np.random.default_rng(s.seed)
    rec = SearchRecord(lo.size, s.archive, progress)
    binary = s.coding == "binary"

    if binary:
        # The genotype is the bit string; the population is its decoding.
        genes = random_genomes(s.population, lo.size * s.bits, rng)
        if seeds is not None:
            genes[: len(seeds)] = encode(seeds, lo, hi, s.bits)
        pop = decode(genes, lo, hi, s.bits)
    else:
        genes = pop = initial_population(lo, hi, s.population, rng, init=seeds)
    f = checked_fitness(fitness, pop)
    rec.scored(pop, f)
    rec.improve(pop, f, 0)
    rec.record(f, 0)
    stop_reason, g = "max_generations", 0
    while g + 1 < s.generations:
        if g - rec.best_generation >= s.stall:
            stop_reason = "stall"
            break
        g += 1
        pool = genes[select(f, rng)]
        if binary:
            child_genes = one_point_crossover(pool, rng, probability=s.crossover)
            child_genes = flip_bits(child_genes, rng, probability=s.mutation)
            child = decode(child_genes, lo, hi, s.bits)
        else:
            child = crossover(pool, rng, probability=s.crossover)
            child = child_genes = mutate(
                child, rng, lower=lo, upper=hi, probability=s.mutation, scale=s.mutation_scale
            )
        fc = checked_fitness(fitness, child)
        rec.scored(child, fc)
        if s.elitism:
            # Keep the previous best; its fitness is known, so no extra evaluation.
            e, w = int(np.argmax(f)), int(np.argmin(fc))
            child[w], fc[w] = pop[e], f[e]
            if binary:
                child_genes[w] = genes[e]
        genes, pop, f = child_genes, child, fc
        rec.improve(pop, f, g)
        rec.record(f, g)
    return rec.result(stop_reason)
