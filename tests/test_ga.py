"""The search engines: the simple GA (placement.search.ga) and DE (placement.search.de)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from placement.search.de import de_population_size, run_de
from placement.search.engine import Archive, GaHistory, GaResult
from placement.search.ga import (
    GaSettings,
    crossover,
    initial_population,
    mutate,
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


def assert_same(a: GaResult, b: GaResult) -> None:
    """Bit-identical in every field but the wall time."""
    for f in dataclasses.fields(GaResult):
        if f.name == "wall_time_s":
            continue
        va, vb = getattr(a, f.name), getattr(b, f.name)
        if isinstance(va, GaHistory):
            for h in dataclasses.fields(GaHistory):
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
