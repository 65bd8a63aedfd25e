"""The search engines: the simple GA (placement.search.ga) and DE (placement.search.de)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from placement.search.de import de_population_size, run_de
from placement.search.engine import Archive, SearchHistory, SearchResult
from placement.search.ga import (
    BITS,
    GaSettings,
    crossover,
    decode,
    encode,
    flip_bits,
    initial_population,
    mutate,
    one_point_crossover,
    random_genomes,
    reflect,
    run_ga,
    select,
)

D = 6
LOWER, UPPER = np.full(D, -np.pi), np.full(D, np.pi)
CENTER = np.array([0.5, -1.0, 1.5, -2.0, 0.3, 2.2])


def gaussian(x: np.ndarray) -> np.ndarray:
    return np.exp(-np.sum((x - CENTER) ** 2, axis=1) / (2 * 0.3**2))


def half_infeasible(x: np.ndarray) -> np.ndarray:
    # Zero (infeasible, Eq. 25) for x0 <= 0; the peak sits 0.5 from that edge.
    return np.where(x[:, 0] > 0, gaussian(x), 0.0)


def assert_same(a: SearchResult, b: SearchResult) -> None:
    """Bit-identical in every field but the wall time."""
    for f in dataclasses.fields(SearchResult):
        if f.name == "wall_time_s":
            continue
        va, vb = getattr(a, f.name), getattr(b, f.name)
        if isinstance(va, SearchHistory):
            for h in dataclasses.fields(SearchHistory):
                x, y = getattr(va, h.name), getattr(vb, h.name)
                assert x.shape == y.shape and x.tobytes() == y.tobytes(), h.name
        elif isinstance(va, np.ndarray):
            assert va.shape == vb.shape and va.tobytes() == vb.tobytes(), f.name
        else:
            assert va == vb, f.name


# --- the GA finds maxima ------------------------------------------------------------------


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("fitness", [gaussian, half_infeasible])
def test_ga_finds_maximum(fitness, seed):
    r = run_ga(fitness, LOWER, UPPER, GaSettings(population=100, generations=200, seed=seed))
    assert np.all(np.abs(r.best_x - CENTER) < 0.05)
    assert r.best_fitness > 0.98
    assert r.best_fitness == pytest.approx(float(fitness(r.best_x[None])[0]), abs=0)
    assert r.initial_best_fitness <= r.best_fitness
    assert r.best_fitness == r.history.best[r.best_generation]
    assert np.all((r.best_x >= LOWER) & (r.best_x <= UPPER))


def test_ga_result_bookkeeping():
    s = GaSettings(population=31, generations=40, seed=3, stall=1000, archive=50)
    r = run_ga(gaussian, LOWER, UPPER, s)
    assert r.stop_reason == "max_generations"
    assert r.generations == 40 == len(r.history.best) == len(r.history.mean)
    assert len(r.history.feasible_share) == 40
    assert r.evaluations == 31 * 40
    assert r.history.best[0] == r.initial_best_fitness
    assert r.wall_time_s >= 0
    # Archive: best first, distinct, feasible, capped, led by the best.
    assert r.archive_x.shape == (50, D) and r.archive_fitness.shape == (50,)
    assert np.all(np.diff(r.archive_fitness) <= 0) and np.all(r.archive_fitness > 0)
    assert len(np.unique(r.archive_x, axis=0)) == 50
    assert r.archive_fitness[0] == r.best_fitness
    assert np.array_equal(r.archive_x[0], r.best_x)
    assert not r.best_x.flags.writeable


# --- determinism --------------------------------------------------------------------------


def test_ga_deterministic_per_seed():
    s = GaSettings(population=40, generations=60, seed=7)
    a = run_ga(half_infeasible, LOWER, UPPER, s)
    assert_same(a, run_ga(half_infeasible, LOWER, UPPER, s))
    c = run_ga(half_infeasible, LOWER, UPPER, dataclasses.replace(s, seed=8))
    assert not np.array_equal(a.initial_best_x, c.initial_best_x)
    assert not np.array_equal(a.history.mean, c.history.mean)


# --- operators ----------------------------------------------------------------------------


def test_select_proportional_to_fitness():
    f = np.array([1.0, 2.0, 3.0, 4.0, 0.0, 10.0])
    n = 200_000
    counts = np.bincount(select(f, np.random.default_rng(0), n), minlength=len(f))
    p = f / f.sum()
    # Binomial standard error per slot; 5 sigma keeps a seeded test far from flaky.
    assert np.all(np.abs(counts / n - p) <= 5 * np.sqrt(p * (1 - p) / n))
    assert counts[4] == 0  # zero fitness: zero probability to reproduce (Section 4)


def test_select_all_zero_is_uniform():
    n, k = 100_000, 8
    counts = np.bincount(select(np.zeros(k), np.random.default_rng(1), n), minlength=k)
    assert len(counts) == k
    assert np.all(np.abs(counts / n - 1 / k) <= 5 * np.sqrt((1 / k) * (1 - 1 / k) / n))


def test_select_default_size():
    idx = select(np.array([0.0, 1.0, 0.0]), np.random.default_rng(2))
    assert idx.shape == (3,) and np.all(idx == 1)


def test_crossover_blends_inside_hull_and_keeps_sum():
    rng = np.random.default_rng(3)
    pool = initial_population(LOWER, UPPER, 1001, rng)  # odd: last row has no mate
    kids = crossover(pool, rng, probability=1.0)
    x1, x2, c1, c2 = pool[0:1000:2], pool[1:1000:2], kids[0:1000:2], kids[1:1000:2]
    np.testing.assert_allclose(c1 + c2, x1 + x2, rtol=0, atol=1e-12)
    lo, hi = np.minimum(x1, x2), np.maximum(x1, x2)
    assert np.all((c1 >= lo) & (c1 <= hi) & (c2 >= lo) & (c2 <= hi))
    assert np.array_equal(kids[-1], pool[-1])
    assert np.all((kids >= LOWER) & (kids <= UPPER))
    assert not np.array_equal(kids, pool)
    assert np.array_equal(crossover(pool, rng, probability=0.0), pool)


def test_crossover_rate():
    rng = np.random.default_rng(4)
    pool = initial_population(LOWER, UPPER, 20_000, rng)
    kids = crossover(pool, rng, probability=0.7)
    mated = np.any(kids[0::2] != pool[0::2], axis=1)
    assert abs(mated.mean() - 0.7) < 5 * np.sqrt(0.7 * 0.3 / 10_000)


def test_mutation_rate_and_bounds():
    rng = np.random.default_rng(5)
    pop = initial_population(LOWER, UPPER, 20_000, rng)
    out = mutate(pop, rng, lower=LOWER, upper=UPPER, probability=0.03)
    changed = out != pop
    n = changed.size
    assert abs(changed.mean() - 0.03) < 5 * np.sqrt(0.03 * 0.97 / n)
    assert np.all((out >= LOWER) & (out <= UPPER))
    # sigma = 10 % of the range
    step = (out - pop)[changed]
    assert np.std(step) == pytest.approx(0.1 * 2 * np.pi, rel=0.1)
    # A huge sigma still lands inside the box (reflection).
    wild = mutate(pop, rng, lower=LOWER, upper=UPPER, probability=1.0, scale=50.0)
    assert np.all((wild >= LOWER) & (wild <= UPPER))


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(-1e6, 1e6), min_size=3, max_size=3),
    st.floats(-10, 10),
    st.floats(0, 10),
)
def test_reflect_lands_in_box(values, lo, width):
    lower, upper = np.full(3, lo), np.full(3, lo + width)
    x = np.array(values)
    y = reflect(x, lower, upper)
    assert np.all((y >= lower) & (y <= upper))
    inside = (x >= lower) & (x <= upper)
    assert np.array_equal(y[inside], x[inside])


def test_initial_population_uniform_and_seeded():
    rng = np.random.default_rng(6)
    pop = initial_population(LOWER, UPPER, 5000, rng)
    assert np.all((pop >= LOWER) & (pop <= UPPER))
    np.testing.assert_allclose(pop.mean(axis=0), 0.0, atol=0.15)
    seeds = np.zeros((2, D))
    seeded = initial_population(LOWER, UPPER, 10, np.random.default_rng(6), init=seeds)
    plain = initial_population(LOWER, UPPER, 10, np.random.default_rng(6))
    assert np.array_equal(seeded[:2], seeds) and np.array_equal(seeded[2:], plain[2:])


def test_archive_deduplicates_exactly():
    a = Archive(3, 2)
    x = np.array([[0.0, 1.0], [-0.0, 1.0], [0.0, 1.0 + 1e-15], [2.0, 2.0], [3.0, 3.0]])
    a.add(x, np.array([0.5, 0.5, 0.4, 0.0, 0.9]))
    ax, af = a.arrays()
    assert np.array_equal(af, [0.9, 0.5, 0.4])  # the -0.0 twin is the same vector
    a.add(np.array([[3.0, 3.0], [4.0, 4.0]]), np.array([0.9, 0.45]))
    ax, af = a.arrays()
    assert np.array_equal(af, [0.9, 0.5, 0.45])
    assert np.array_equal(ax[2], [4.0, 4.0])


# --- run_ga contract ----------------------------------------------------------------------


def test_fitness_called_once_per_generation_with_whole_population():
    shapes = []

    def fitness(x):
        shapes.append(x.shape)
        return gaussian(x)

    r = run_ga(fitness, LOWER, UPPER, GaSettings(population=25, generations=30, stall=1000))
    assert len(shapes) == r.generations == 30
    assert set(shapes) == {(25, D)}
    assert r.evaluations == 25 * 30


def test_progress_once_per_generation():
    stats = []
    r = run_ga(
        gaussian,
        LOWER,
        UPPER,
        GaSettings(population=10, generations=12, stall=1000),
        progress=stats.append,
    )
    assert [s.generation for s in stats] == list(range(12))
    assert [s.evaluations for s in stats] == [10 * (g + 1) for g in range(12)]
    assert np.array_equal([s.best for s in stats], r.history.best)
    assert stats[-1].best_so_far == r.best_fitness
    assert all(0 <= s.feasible_share <= 1 and s.elapsed_s >= 0 for s in stats)


def test_init_seeds_generation_zero():
    seen = []

    def fitness(x):
        seen.append(x)
        return gaussian(x)

    r = run_ga(fitness, LOWER, UPPER, GaSettings(population=10, generations=3), init=CENTER)
    assert np.array_equal(seen[0][0], CENTER)
    assert r.initial_best_fitness == 1.0 and np.array_equal(r.initial_best_x, CENTER)


def test_stall_stops_early_on_constant_function():
    r = run_ga(
        lambda x: np.ones(len(x)),
        LOWER,
        UPPER,
        GaSettings(population=20, generations=500, stall=15),
    )
    assert r.stop_reason == "stall"
    assert r.best_generation == 0
    assert r.generations == 16 == len(r.history.best)
    assert r.evaluations == 20 * 16


def test_all_infeasible_runs_and_reports_zero():
    r = run_ga(
        lambda x: np.zeros(len(x)),
        LOWER,
        UPPER,
        GaSettings(population=9, generations=5, stall=1000),
    )
    assert r.best_fitness == 0.0 and r.archive_x.shape == (0, D)
    assert r.stop_reason == "max_generations" and np.all(r.history.feasible_share == 0)


@pytest.mark.parametrize("elitism", [True, False])
def test_elitism(elitism):
    s = GaSettings(population=20, generations=80, mutation=0.3, elitism=elitism, seed=1, stall=1000)
    r = run_ga(half_infeasible, LOWER, UPPER, s)
    drops = int(np.count_nonzero(np.diff(r.history.best) < 0))
    if elitism:
        assert drops == 0, "the population best never decreases with elitism"
    else:
        # Without elitism the heavy mutation loses the best chromosome now and then; the
        # result still reports the best ever evaluated.
        assert drops > 0
    assert r.best_fitness == r.history.best.max() > 0


def test_fixed_gene_with_equal_bounds():
    lo, hi = LOWER.copy(), UPPER.copy()
    lo[2] = hi[2] = 1.5
    r = run_ga(gaussian, lo, hi, GaSettings(population=20, generations=20, mutation=0.5))
    assert np.all(r.archive_x[:, 2] == 1.5)


# --- validation ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("population", 1),
        ("population", 10.5),
        ("population", True),
        ("generations", 0),
        ("crossover", 1.2),
        ("crossover", -0.1),
        ("mutation", float("nan")),
        ("stall", 0),
        ("seed", -1),
        ("elitism", "yes"),
        ("archive", -1),
        ("mutation_scale", 0.0),
        ("coding", "gray"),
        ("bits", 0),
        ("bits", 53),
        ("bits", 8.0),
    ],
)
def test_settings_validation_names_field(field, value):
    with pytest.raises(ValueError, match=rf"^{field}:"):
        GaSettings(**{field: value})


@pytest.mark.parametrize(
    ("lower", "upper", "match"),
    [
        (np.zeros(3), np.ones(2), "lower/upper"),
        (np.ones(3), np.zeros(3), r"lower\[0\]"),
        (np.zeros(3), np.full(3, np.inf), "finite"),
    ],
)
def test_bounds_validation(lower, upper, match):
    with pytest.raises(ValueError, match=match):
        run_ga(lambda x: np.ones(len(x)), lower, upper, GaSettings(population=4, generations=2))


def test_fitness_and_init_validation():
    s = GaSettings(population=4, generations=2)
    with pytest.raises(ValueError, match="fitness: returned shape"):
        run_ga(lambda x: np.ones(len(x) + 1), LOWER, UPPER, s)
    with pytest.raises(ValueError, match="fitness: returned negative"):
        run_ga(lambda x: -np.ones(len(x)), LOWER, UPPER, s)
    with pytest.raises(ValueError, match="init:"):
        run_ga(gaussian, LOWER, UPPER, s, init=np.zeros((5, D)))
    with pytest.raises(ValueError, match="init:"):
        run_ga(gaussian, LOWER, UPPER, s, init=np.full(D, 4.0))


# --- binary coding ------------------------------------------------------------------------


def smooth(x: np.ndarray) -> np.ndarray:
    # A wide smooth bump (sigma 1.5 rad): the binary GA's test function.
    return np.exp(-np.sum((x - CENTER) ** 2, axis=1) / (2 * 1.5**2))


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(0, 1), min_size=4, max_size=4),
    st.floats(-10, 10),
    st.one_of(st.just(0.0), st.floats(1e-6, 10)),  # a fixed gene, or a real range
    st.integers(1, 52),
)
def test_encode_decode_round_trip_within_resolution(u, lo, width, bits):
    lower, upper = np.full(4, lo), np.full(4, lo + width)
    x = np.clip(lower + np.array(u) * width, lower, upper)
    g = encode(x, lower, upper, bits)
    assert g.shape == (4 * bits,) and g.dtype == np.uint8 and set(np.unique(g)) <= {0, 1}
    y = decode(g, lower, upper, bits)
    assert np.all((y >= lower) & (y <= upper))
    step = width / (2**bits - 1)
    ulp = np.spacing(abs(lo) + width)
    assert np.all(np.abs(y - x) <= step / 2 + 4 * ulp)
    if step > 1e3 * ulp:
        # Where float64 resolves the grid, the round trip is exact in the bits.
        assert np.array_equal(encode(y, lower, upper, bits), g)


def test_encode_layout_and_fixed_gene():
    lower, upper = np.array([0.0, 2.0, -1.0]), np.array([15.0, 2.0, 1.0])
    g = encode(np.array([[5.0, 2.0, 1.0]]), lower, upper, bits=4)
    # Gene 0: k = 5 = 0101, most significant bit first; fixed gene: 0000; upper: 1111.
    assert g.tolist() == [[0, 1, 0, 1, 0, 0, 0, 0, 1, 1, 1, 1]]
    assert decode(g, lower, upper, bits=4).tolist() == [[5.0, 2.0, 1.0]]
    ones = np.ones((2, 12), dtype=np.uint8)
    assert np.array_equal(decode(ones, lower, upper, bits=4), np.tile(upper, (2, 1)))
    assert np.array_equal(decode(0 * ones, lower, upper, bits=4), np.tile(lower, (2, 1)))


def test_one_point_crossover_keeps_bits_and_cuts_once():
    rng = np.random.default_rng(11)
    length = D * BITS
    pool = random_genomes(2001, length, rng)  # odd: the last row has no mate
    kids = one_point_crossover(pool, rng, probability=1.0)
    x1, x2, c1, c2 = pool[0:2000:2], pool[1:2000:2], kids[0:2000:2], kids[1:2000:2]
    # Per position the pair keeps its two bits (c1 + c2 = x1 + x2 and c1 is x1's or x2's).
    assert np.array_equal(c1.astype(int) + c2, x1.astype(int) + x2)
    assert np.all((c1 == x1) | (c1 == x2))
    cuts = []
    for a, b, c in zip(x1, x2, c1, strict=True):
        # c1 = a[:cut] + b[cut:], one cut in 1 .. L - 1: the positions where c1 differs
        # from a all lie at or after the first of them, and there c1 equals b.
        differ = np.flatnonzero(a != b)
        took_b = differ[c[differ] == b[differ]]
        took_a = differ[c[differ] == a[differ]]
        if took_b.size:
            assert took_a.size == 0 or took_a.max() < took_b.min()
            cuts.append(took_b.min())
    assert np.array_equal(kids[-1], pool[-1])
    cuts = np.array(cuts)
    assert cuts.min() >= 1 and cuts.max() <= length - 1
    # Cut points spread over the whole string, across gene borders.
    assert cuts.min() < length / 10 and cuts.max() > 0.9 * length
    assert np.array_equal(one_point_crossover(pool, rng, probability=0.0), pool)
    tiny = np.array([[0], [1]], dtype=np.uint8)  # L = 1: no cut point, copied
    assert np.array_equal(one_point_crossover(tiny, rng, probability=1.0), tiny)


def test_one_point_crossover_rate():
    rng = np.random.default_rng(12)
    pool = random_genomes(20_000, 96, rng)
    kids = one_point_crossover(pool, rng, probability=0.7)
    mated = np.any(kids[0::2] != pool[0::2], axis=1)
    # A mated pair whose tails happen to be equal looks unmated: P = 2**-(L - cut) summed
    # over the cuts, about 1 / 95 of the mated pairs here.
    expect = 0.7 * (1 - np.mean(2.0 ** -(96 - np.arange(1, 96))))
    assert abs(mated.mean() - expect) < 5 * np.sqrt(expect * (1 - expect) / 10_000)


def test_bit_flip_rate_is_per_bit():
    rng = np.random.default_rng(13)
    g = random_genomes(20_000, D * BITS, rng)
    out = flip_bits(g, rng, probability=0.03)
    flips = out != g
    n = flips.size
    assert abs(flips.mean() - 0.03) < 5 * np.sqrt(0.03 * 0.97 / n)
    # p_m read per bit: 6 genes x 16 bits at p_m 0.03 flip about 2.9 bits a chromosome
    # (binomial(96, 0.03): mean 2.88, sd 1.67).
    per = flips.sum(axis=1)
    assert per.mean() == pytest.approx(96 * 0.03, abs=5 * np.sqrt(96 * 0.03 * 0.97 / 20_000))
    assert per.var() == pytest.approx(96 * 0.03 * 0.97, rel=0.05)
    assert np.array_equal(flip_bits(g, rng, probability=0.0), g)
    assert np.array_equal(flip_bits(g, rng, probability=1.0), 1 - g)


def test_binary_ga_reads_p_m_per_bit():
    # No crossover, no selection pressure (constant fitness): every change between two
    # generations is a bit flip, so the Hamming distance of a child to its parent
    # averages p_m * L. With one chromosome the parent is known.
    seen = []

    def fitness(x):
        seen.append(x)
        return np.ones(len(x))

    s = GaSettings(
        population=2, generations=3001, crossover=0.0, mutation=0.03, stall=10_000,
        coding="binary", elitism=False, archive=0,
    )  # fmt: skip
    run_ga(fitness, LOWER, UPPER, s)
    genomes = np.array([encode(x, LOWER, UPPER) for x in seen])  # (G, 2, 96)
    # Each child has one of the two previous chromosomes as its parent: the closer one.
    dist = np.abs(genomes[1:, :, None, :].astype(int) - genomes[:-1, None, :, :]).sum(-1)
    flips = dist.min(axis=2)
    assert flips.mean() == pytest.approx(2.88, abs=0.15)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_binary_ga_finds_maximum(seed):
    # Plain binary has Hamming cliffs (0111... next to 1000...): on a narrow peak beside
    # one (gene 4: 0.3 near the mid-range 0) the GA may stall on the cliff. A wide bump and
    # about 2 flips per chromosome (p_m 0.02 x 96 bits) find the top on every seed tried.
    s = GaSettings(population=100, generations=300, mutation=0.02, seed=seed, coding="binary")
    r = run_ga(smooth, LOWER, UPPER, s)
    assert np.all(np.abs(r.best_x - CENTER) < 0.1)
    assert r.best_fitness > 0.997
    assert r.best_fitness == smooth(r.best_x[None])[0]
    assert r.best_fitness == r.history.best[r.best_generation]
    assert np.all(np.diff(r.history.best) >= 0)  # elitism by default
    # Every candidate is a decoded grid point.
    grid = decode(encode(r.archive_x, LOWER, UPPER), LOWER, UPPER)
    assert np.array_equal(grid, r.archive_x)


def test_binary_ga_deterministic_per_seed_and_bookkeeping():
    s = GaSettings(population=40, generations=60, seed=7, coding="binary", stall=1000)
    a = run_ga(half_infeasible, LOWER, UPPER, s)
    assert_same(a, run_ga(half_infeasible, LOWER, UPPER, s))
    c = run_ga(half_infeasible, LOWER, UPPER, dataclasses.replace(s, seed=8))
    assert not np.array_equal(a.initial_best_x, c.initial_best_x)
    assert not np.array_equal(a.history.mean, c.history.mean)
    # Not the real coding's run with the same seed.
    real = run_ga(half_infeasible, LOWER, UPPER, dataclasses.replace(s, coding="real"))
    assert not np.array_equal(a.history.mean, real.history.mean)
    assert a.generations == 60 == len(a.history.best) and a.evaluations == 40 * 60
    assert a.history.best[0] == a.initial_best_fitness
    assert a.archive_fitness[0] == a.best_fitness and np.array_equal(a.archive_x[0], a.best_x)


def test_binary_ga_contract():
    shapes = []

    def fitness(x):
        shapes.append(x.shape)
        return half_infeasible(x)

    lo, hi = LOWER.copy(), UPPER.copy()
    lo[2] = hi[2] = 1.5  # a fixed gene still works
    s = GaSettings(population=25, generations=30, stall=1000, coding="binary", mutation=0.2)
    r = run_ga(fitness, lo, hi, s, init=CENTER)
    assert len(shapes) == r.generations == 30 and set(shapes) == {(25, D)}
    assert np.all(r.archive_x[:, 2] == 1.5)
    assert np.all((r.archive_x >= lo) & (r.archive_x <= hi))
    # The seed vector is evaluated on its nearest grid point.
    assert np.all(np.abs(r.initial_best_x - CENTER) <= np.pi / (2**BITS - 1) + 1e-15)


@pytest.mark.parametrize("elitism", [True, False])
def test_binary_elitism(elitism):
    s = GaSettings(
        population=20, generations=80, mutation=0.05, elitism=elitism, seed=1, stall=1000,
        coding="binary",
    )  # fmt: skip
    r = run_ga(half_infeasible, LOWER, UPPER, s)
    drops = int(np.count_nonzero(np.diff(r.history.best) < 0))
    assert (drops == 0) if elitism else (drops > 0)
    assert r.best_fitness == r.history.best.max() > 0


# --- differential evolution ---------------------------------------------------------------


@pytest.mark.parametrize("fitness", [gaussian, half_infeasible])
def test_de_finds_maximum_within_budget(fitness):
    calls = []

    def counted(x):
        calls.append(x.shape)
        return fitness(x)

    r = run_de(counted, LOWER, UPPER, population=100, generations=200, seed=0)
    size = de_population_size(100, LOWER, UPPER)
    assert size == 102  # ceil(100 / 6) * 6
    assert np.all(np.abs(r.best_x - CENTER) < 0.05) and r.best_fitness > 0.98
    assert r.evaluations <= 100 * 200 + size
    assert abs(r.evaluations - 100 * 200) <= size / 2
    assert set(calls) == {(size, D)} and len(calls) == r.generations == len(r.history.best)
    assert r.evaluations == size * r.generations
    assert np.all(np.diff(r.history.best) >= 0)
    assert r.best_fitness == r.history.best[-1] == r.archive_fitness[0]
    assert r.initial_best_fitness == r.history.best[0]
    assert r.stop_reason == "max_generations"


def test_de_deterministic_and_stall():
    kw = {"population": 30, "generations": 40, "seed": 4}
    a = run_de(half_infeasible, LOWER, UPPER, **kw)
    assert_same(a, run_de(half_infeasible, LOWER, UPPER, **kw))
    b = run_de(half_infeasible, LOWER, UPPER, **{**kw, "seed": 5})
    assert not np.array_equal(a.history.mean, b.history.mean)
    c = run_de(lambda x: np.ones(len(x)), LOWER, UPPER, **kw, stall=5)
    assert c.stop_reason == "stall" and c.generations == 6


def test_de_init_and_all_infeasible():
    seen = []

    def fitness(x):
        seen.append(x)
        return np.zeros(len(x))

    r = run_de(fitness, LOWER, UPPER, population=12, generations=10, seed=0, init=CENTER)
    # scipy maps the box to [0, 1] and back, which may cost an ulp.
    np.testing.assert_allclose(seen[0][0], CENTER, rtol=0, atol=1e-12)
    # An all-zero population must not count as converged: the whole budget runs.
    assert r.generations == 10 and r.best_fitness == 0.0 and len(r.archive_fitness) == 0
