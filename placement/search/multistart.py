"""Multi-start local search: the default search for the best placement.

The fitness landscape of a placement is a patchwork: about 1 % of a free base's box is
feasible on the paper scene, the feasible set splits into basins (IK branches, wrist
flips, the q1 ridge), and the optimum is a max-min kink where several nodes tie. The
paper's simple GA (:mod:`placement.search.ga`) commits to the first good basin it finds
and stays there (73-96 % of the best known over ten seeds on the paper scene). This
search instead:

1. samples the decision box uniformly (``samples`` points, one batched fitness call per
   chunk), so every basin of a useful size is hit; when fewer than ``starts`` are
   feasible, up to :data:`MORE_SAMPLES` x ``samples`` more are drawn until enough are.
   With a ``screen`` (a cheaper fitness that is never below the real one: the
   collision-blind fitness of a collision-checked problem) the samples are scored by the
   screen;
2. keeps the best ``starts`` feasible samples that lie apart from each other
   (:func:`distinct`: a normalized distance of at least ``separation``), one per basin as
   far as the samples tell; with a screen, the candidates are scored by the real fitness
   before they become starts, and those it rejects are replaced by the next ones;
3. refines each start by a local CMA-ES (the ``cma`` package), step ``sigma`` (a fraction
   of each gene's range), all starts' candidates scored together in one fitness call per
   iteration, until each stops (``cma``'s own tests) or ``iterations`` run out.

Where the trajectory's limits bind (joint accelerations on most of the box), a duration
ladder (:mod:`placement.search.ladder`) grades the infeasible candidates: twice the
starts, the missing ones from the nearly feasible samples, and the local searches rank
their infeasible candidates by how much slower they would pass.

It reports every local run, so that :func:`placement.search.optimize.optimize` can say
how many independent starts agreed on the best value and which other basins come next.
Each local search has its own seeded generator: the same seed gives the same result.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass

import cma
import numpy as np

from placement.checks import integer, real
from placement.search.engine import (
    ARCHIVE,
    Fitness,
    GenerationStats,
    SearchRecord,
    SearchResult,
    check_bounds,
    checked_fitness,
)
from placement.search.ladder import Ladder, binds

SEPARATION = 0.1
"""Least distance between two starts, in the box scaled to [0, 1] per gene."""
CHUNK = 4000
"""Samples scored per fitness call in the sampling stage (memory, progress)."""
MORE_SAMPLES = 3
"""When fewer feasible samples than starts are found, up to this many times ``samples``
are drawn again (in chunks, until there are enough): where the joint accelerations bind
on most of the box (an S spline at 3.25 s on the paper PUMA: 5 feasible in 20,000), the
starts would otherwise be the few first found."""
GUIDED_STARTS = 2
"""Where the limits bind (:func:`placement.search.ladder.binds`), this many times the
starts: the feasible set is then many small pockets, and the best of them is found from
a start inside it (the S spline at 3.25 s, seed 0: 20 starts end at 1.2213, 40 at 1.2803)."""


@dataclass(frozen=True)
class LocalRun:
    """One local search from one start.

    Attributes:
        start: The start x0 (d,).
        start_fitness: Its fitness.
        x: The best point found (d,).
        fitness: Its fitness.
        evaluations: Fitness evaluations it spent.
        iterations: Its iterations.
        stop: Why it stopped (``cma``'s termination names, e.g. 'maxiter', 'tolfun').
    """

    start: np.ndarray
    start_fitness: float
    x: np.ndarray
    fitness: float
    evaluations: int
    iterations: int
    stop: str


@dataclass(frozen=True, eq=False)
class MultistartResult:
    """Outcome of :func:`run_multistart`.

    Attributes:
        search: The run as a :class:`~placement.search.engine.SearchResult`: generation 0 is
            the sampling stage, each further generation one iteration of all local
            searches; ``initial_best_x`` is the best sample.
        runs: The local runs, best final fitness first.
        samples: Samples drawn (more than asked when too few were feasible).
        feasible_samples: Samples with fitness > 0.
    """

    search: SearchResult
    runs: tuple[LocalRun, ...]
    samples: int
    feasible_samples: int

    def agreeing(self, tolerance: float = 1e-3) -> int:
        """How many local runs ended within ``tolerance`` (relative) of the best."""
        best = self.search.best_fitness
        if best <= 0:
            return 0
        return sum(r.fitness >= best * (1.0 - tolerance) for r in self.runs)


def distinct(
    x: np.ndarray,
    f: np.ndarray,
    count: int,
    lower: np.ndarray,
    upper: np.ndarray,
    separation: float = SEPARATION,
    avoid: np.ndarray | None = None,
) -> np.ndarray:
    """Indices of up to ``count`` feasible rows of x, best first, pairwise apart.

    Greedy: the best feasible row, then the next best whose distance to every one taken
    is at least ``separation`` in the box scaled to [0, 1] per gene (a fixed gene, lower
    = upper, does not count), and as far from every row of ``avoid`` (points (A, d)
    taken already, e.g. the seeded starts), when given.

    Args:
        x: Points (P, d).
        f: Their fitness (P,).
        count: Most rows to return.
        lower: Box lower bounds (d,).
        upper: Box upper bounds (d,).
        separation: Least scaled distance between two returned rows.
    """
    span = np.where(upper > lower, upper - lower, np.inf)
    z = (x - lower) / span
    near = np.zeros((0, z.shape[1])) if avoid is None else (np.atleast_2d(avoid) - lower) / span
    order = [i for i in np.argsort(-f, kind="stable") if f[i] > 0]
    taken: list[int] = []
    for i in order:
        if len(taken) == count:
            break
        seen = np.vstack([near, z[taken]])
        if not len(seen) or np.min(np.linalg.norm(seen - z[i], axis=1)) >= separation:
            taken.append(i)
    return np.array(taken, dtype=int)


def run_multistart(
    fitness: Fitness,
    lower: np.ndarray,
    upper: np.ndarray,
    *,
    samples: int,
    starts: int,
    sigma: float,
    iterations: int,
    seed: int,
    progress: Callable[[GenerationStats], None] | None = None,
    archive: int = ARCHIVE,
    screen: Fitness | None = None,
    ladder: Ladder | None = None,
    screen_ladder: Ladder | None = None,
    seeds: np.ndarray | None = None,
) -> MultistartResult:
    """Maximizes a non-negative batch fitness over a box by multi-start local CMA-ES.

    Args:
        fitness: Batch fitness, x (P, d) -> (P,) values >= 0 (0 = infeasible).
        lower: Lower bounds (d,).
        upper: Upper bounds (d,).
        samples: Uniform samples of the box (stage 1).
        starts: Most local searches (stage 2-3).
        sigma: Initial step of each local search, a fraction of each gene's range.
        iterations: Most iterations of each local search.
        seed: Seed of the samples and of every local search.
        progress: Called with :class:`GenerationStats` after the sampling stage and
            after every iteration of the local searches.
        archive: How many best distinct feasible candidates to keep.
        screen: A cheaper fitness with screen(x) >= fitness(x) everywhere, for the
            samples (None: the samples are scored by ``fitness``).
        ladder: The duration ladder of ``fitness`` (:mod:`placement.search.ladder`), or
            None. When the limits bind on the first batch of samples
            (:func:`~placement.search.ladder.binds`), the starts that the feasible
            samples do not give are the best-graded infeasible ones, and the local
            searches rank their infeasible candidates by the ladder.
        screen_ladder: The ladder of ``screen``, for the samples (None: ``ladder``).
        seeds: Points (A, d) that become starts before any sample (scored by ``fitness``;
            the feasible ones, pairwise apart, up to ``starts``): known good answers to
            refine, e.g. a fixed tool axis's answers in a free-axis search; the samples
            fill the remaining starts, apart from them.

    Returns:
        The runs and the record of the whole search.
    """
    integer("samples", samples, minimum=1, fix="give at least 1 sample")
    integer("starts", starts, minimum=1, fix="give at least 1 start")
    integer("iterations", iterations, minimum=1, fix="give at least 1 iteration")
    integer("seed", seed, minimum=0, fix="give a non-negative integer")
    real("sigma", sigma, above=0.0, maximum=1.0, fix="give a fraction of the range, e.g. 0.03")
    lo, hi = check_bounds(lower, upper)
    d = lo.size
    free = hi > lo
    span = np.where(free, hi - lo, 1.0)
    rec = SearchRecord(d, archive, progress)

    # Stage 1: uniform samples, in chunks (one fitness call each).
    rng = np.random.default_rng([seed, 0x5A3B])
    xs, fs = [], []
    for k in range(0, samples, CHUNK):
        x = rng.uniform(lo, hi, (min(CHUNK, samples - k), d))
        f = checked_fitness(fitness if screen is None else screen, x)
        rec.scored(x, f, archive=screen is None)
        xs.append(x)
        fs.append(f)
    # Whether the limits bind (on the first batch, as scored: by the screen if any): then
    # GUIDED_STARTS x the starts, the samples to give them and the ladder's guidance.
    graded = screen_ladder if screen_ladder is not None and screen is not None else ladder
    guided = graded is not None and binds(graded, xs[0], fs[0])
    if guided:
        starts *= GUIDED_STARTS
    # Stage 1b: a feasible set too small to give every start (accelerations that bind on
    # most of the box) gets more samples, up to MORE_SAMPLES x as many again, until it does.
    more = np.random.default_rng([seed, 0x5A3C])  # its own stream: stage 1 is unchanged
    drawn = samples
    while (
        sum(int(np.count_nonzero(f > 0)) for f in fs) < starts
        and drawn < (1 + MORE_SAMPLES) * samples
    ):
        x = more.uniform(lo, hi, (min(CHUNK, (1 + MORE_SAMPLES) * samples - drawn), d))
        f = checked_fitness(fitness if screen is None else screen, x)
        rec.scored(x, f, archive=screen is None)
        xs.append(x)
        fs.append(f)
        drawn += len(x)
    x_all, f_all = np.vstack(xs), np.concatenate(fs)
    feasible = int(np.count_nonzero(f_all > 0))

    # Stage 2: distinct starts (with a screen: confirmed by the real fitness, in rounds),
    # the seeds first.
    first = np.zeros(0, dtype=int)
    avoid = None
    if seeds is not None and len(seeds):
        sx = np.clip(np.atleast_2d(np.asarray(seeds, dtype=float)), lo, hi)
        sf = checked_fitness(fitness, sx)
        rec.scored(sx, sf)
        first = distinct(sx, sf, starts, lo, hi)
        avoid = sx[first]
        mask = np.concatenate([np.zeros(len(sx)), np.ones(len(f_all))])  # samples only
        x_all, f_all = np.vstack([sx, x_all]), np.concatenate([sf, f_all])
        rest = starts - first.size
    else:
        rest, mask = starts, np.ones(len(f_all))
    if screen is None:
        picks = distinct(x_all, f_all * mask, rest, lo, hi, avoid=avoid) if rest > 0 else first
    else:
        f_conf = _confirm(fitness, x_all, f_all * mask, rest, lo, hi, rec, avoid)
        f_all = np.where(mask > 0, f_conf, f_all)
        picks = distinct(x_all, f_conf, rest, lo, hi, avoid=avoid) if rest > 0 else first
    if first.size and rest > 0:
        picks = np.concatenate([first, picks])
    if guided and graded is not None and picks.size < starts:  # the nearest-feasible fill up
        picks = _nearly_feasible(x_all, f_all, graded, starts, lo, hi, picks)
    rec.improve(x_all, f_all, 0)
    rec.record(f_all, 0)
    if picks.size == 0:
        return MultistartResult(rec.result("no_feasible_sample"), (), drawn, feasible)

    # Stage 3: one CMA-ES per start in the box scaled to [0, 1]; a fixed gene stays put.
    def to_x(z: np.ndarray) -> np.ndarray:
        return np.where(free, lo + np.clip(z, 0.0, 1.0) * span, lo)

    searches = []
    for j, i in enumerate(picks):
        draws = np.random.default_rng([seed, 0xC3A, j])
        options = {
            "bounds": [0.0, 1.0],
            "maxiter": iterations,
            "tolfun": 1e-10,
            "tolx": 1e-9,
            "verbose": -9,
            "randn": lambda *shape, g=draws: g.standard_normal(shape),
        }
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # cma warns about its own option handling
            es = cma.CMAEvolutionStrategy((x_all[i] - lo) / span, sigma, options)
        searches.append([es, x_all[i].copy(), float(f_all[i]), 0, 0])

    generation = 0
    while True:
        active = [s for s in searches if not s[0].stop()]
        if not active:
            break
        generation += 1
        asked = [s[0].ask() for s in active]
        z = np.vstack([np.asarray(a) for a in asked])
        x = to_x(z)
        f = checked_fitness(fitness, x)
        rec.scored(x, f)
        # By (level, AMMVR) where the limits bind.
        told = ladder.rank(x, f, gate_first=False) if guided and ladder is not None else f
        at = 0
        for s, a in zip(active, asked, strict=True):
            part = f[at : at + len(a)]
            s[0].tell(a, (-told[at : at + len(a)]).tolist())
            k = int(np.argmax(part))
            if part[k] > s[2]:
                s[1], s[2] = x[at + k].copy(), float(part[k])
            s[3] += len(a)
            s[4] += 1
            at += len(a)
        rec.improve(x, f, generation)
        rec.record(f, generation)

    runs = []
    for (es, best_x, best_f, evaluations, its), i in zip(searches, picks, strict=True):
        stop = ",".join(sorted(es.stop()))
        runs.append(
            LocalRun(x_all[i].copy(), float(f_all[i]), best_x, best_f, evaluations, its, stop)
        )
    runs.sort(key=lambda r: -r.fitness)
    capped = any("maxiter" in r.stop for r in runs)
    return MultistartResult(
        rec.result("max_iterations" if capped else "converged"), tuple(runs), drawn, feasible
    )


def _nearly_feasible(
    x: np.ndarray,
    f: np.ndarray,
    ladder: Ladder,
    count: int,
    lower: np.ndarray,
    upper: np.ndarray,
    taken: np.ndarray,
) -> np.ndarray:
    """``taken`` and, up to ``count`` in all, the infeasible samples that are feasible at a
    level of the ladder: one per level in turn (from the fastest), each the highest AMMVR
    of its level apart from every one taken (:func:`distinct`'s ``separation``).

    Turn by turn, not level by level: the fastest level's samples are the nearest to
    feasible but not the best; a pocket of a higher AMMVR may show in the samples only at
    a slower level (the S spline at 3.25 s, seed 2: its best, 1.2792, grew from a start
    the ladder gave)."""
    level, value = ladder.grade(x, f)
    out = [int(i) for i in taken]
    span = np.where(upper > lower, upper - lower, np.inf)
    z = (x - lower) / span
    queues = []
    for k in range(1, ladder.none):
        rows = np.nonzero(level == k)[0]
        queues.append(list(rows[np.argsort(-value[rows], kind="stable")]))
    while len(out) < count and any(queues):
        for queue in queues:
            while queue and len(out) < count:
                i = queue.pop(0)
                if not out or np.min(np.linalg.norm(z[out] - z[i], axis=1)) >= SEPARATION:
                    out.append(int(i))
                    break
    return np.array(out, dtype=int)


def _confirm(
    fitness: Fitness,
    x: np.ndarray,
    screened: np.ndarray,
    starts: int,
    lower: np.ndarray,
    upper: np.ndarray,
    rec: SearchRecord,
    avoid: np.ndarray | None = None,
) -> np.ndarray:
    """The real fitness of the samples that would become starts, 0 for the rest.

    Rounds: the distinct best by the screened values (real ones where known) are scored
    by ``fitness`` in one call; a rejected one makes room for the next; it ends when
    every pick is confirmed. Only confirmed rows are > 0 in the result.
    """
    current = screened.copy()
    known = np.zeros(len(x), bool)
    while True:
        picks = distinct(x, current, starts, lower, upper, avoid=avoid) if starts > 0 else []
        picks = np.asarray(picks, dtype=int)
        todo = picks[~known[picks]]
        if todo.size == 0:
            break
        real = checked_fitness(fitness, x[todo])
        rec.scored(x[todo], real)
        current[todo], known[todo] = real, True
    return np.where(known, current, 0.0)
