"""Table 1 of the paper, re-run: ten GA parameter sets on the paper scene, side by side.

``placement paper`` runs the ten simulations of Table 1 on ``scenes/paper_puma560.yaml``,
free base (the paper's mode, no constraints), seed = row number, with each row's
tolerances (1 mm / 0.1 deg or 0.1 mm / 0.001 deg, set on ``scene.tolerance`` and
``scene.options``). Budgets, read from Sections 5-6:

- the paper's "number of generations" is the generation at termination, so it is compared
  with our generations run (generation 0 counted, as in :class:`placement.search.ga.SearchResult`);
- maximum generations 500, or 1000 for rows 8 and 10 (which ran past 500);
- stall limit 100 generations ("the best solution being constantly the same for more than
  100 generations", simulation 4), 250 for row 8 ("no better solution was produced for 250
  generations").

The GA runs with the paper's settings by default (:data:`PAPER_SETTINGS`): the coding of
:data:`PAPER_CODING`, a plain random initial population (``init: random``) and no
elitism. A random generation 0 holds a feasible chromosome with probability
1 - 0.989**P only (about 1.1 % of random q_s are feasible on our path, collisions with
the cell checked), and a simple GA whose generation 0 scores 0 everywhere has nothing to
select from; every row of the paper reports an initial solution, so such a generation is
drawn again: generation 0 alone is run with seed row + 100 k (k = 0, 1, ...; at most
:data:`REDRAWS` redraws) until it holds a feasible chromosome, and the row then runs on
that seed (the table shows it). ``redraw=False`` keeps the empty start.

``--quick`` runs a much smaller budget (population 30, 15 generations, no stall stop) for
tests and smoke runs; its table is labelled as such. The absolute AMMVRs cannot match the
paper's (its path, Fig. 5 geometry and weights are not published; ours is a stand-in of the
same size), so compare the ratios final / initial and the trends, and the finals with the
best known AMMVR of our scene (:data:`BEST_KNOWN`).
"""

from __future__ import annotations

import dataclasses
import datetime
import functools
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from placement.api import optimize
from placement.checks import is_integer
from placement.errors import OptionError
from placement.fitness.approximation import Tolerance
from placement.fitness.evaluation import Evaluation
from placement.scene.scene import Scene
from placement.search.engine import GenerationStats
from placement.search.ga import BITS, CODINGS
from placement.search.optimize import INITS, OptimizationResult, OptimizerConfig

PAPER_SCENE = Path(__file__).resolve().parents[2] / "scenes" / "paper_puma560.yaml"
QUICK_POPULATION = 30
QUICK_GENERATIONS = 15

PAPER_CODING = "real"
"""The coding of ``placement paper``: the one whose ratios final / initial and termination
generations come closer to the paper's (real: in 4 of 5 repeats of the table for each
measure, and over all 50 runs; docs/paper.md has the comparison). ``--coding binary``
runs Goldberg's bit strings."""

REDRAWS = 50
"""Most restarts of a row whose random generation 0 holds no feasible chromosome."""
SEED_STEP = 100
"""Restart k of row r runs with seed r + SEED_STEP * k."""

BEST_KNOWN = {(1.0, 0.1): 1.798282, (0.1, 0.001): 1.797541}
"""Best AMMVR known on ``scenes/paper_puma560.yaml`` (free base), by the rows' tolerances
(position [mm], orientation [deg]); docs/paper.md gives the searches behind them."""


@dataclass(frozen=True)
class GaChoice:
    """How the GA of Table 1 runs.

    Attributes:
        coding: 'binary' or 'real' (:data:`placement.search.ga.CODINGS`).
        init: 'random' (the paper's plain random generation 0) or 'feasible' (ours:
            infeasible members redrawn).
        elitism: Keep the best chromosome (ours; the paper's simple GA has none).
        redraw: Restart a row whose generation 0 holds no feasible chromosome.
    """

    coding: str = PAPER_CODING
    init: str = "random"
    elitism: bool = False
    redraw: bool = True

    def describe(self) -> str:
        """One line for the table's header."""
        coding = (
            f"binary coding ({BITS} bits per gene, plain binary, one-point crossover, "
            "bit-flip mutation with p_m per bit)"
            if self.coding == "binary"
            else "real coding (blend crossover, Gaussian mutation with p_m per gene)"
        )
        init = (
            "random initial population"
            + (" (drawn again while it holds no feasible chromosome)" if self.redraw else "")
            if self.init == "random"
            else "feasible-redrawn initial population (`init: feasible`)"
        )
        elitism = "elitism" if self.elitism else "no elitism"
        paper = " (the paper's settings)" if self.is_paper else ""
        return f"{coding}, {init}, {elitism}{paper}"

    @property
    def is_paper(self) -> bool:
        """Random initial population, no elitism: the paper's simple GA."""
        return self.init == "random" and not self.elitism


PAPER_SETTINGS = GaChoice()
"""The paper's GA: :data:`PAPER_CODING`, random generation 0, no elitism."""


@dataclass(frozen=True)
class PaperRow:
    """One row of the paper's Table 1.

    Attributes:
        number: Simulation number (our seed).
        generations: Generation at termination.
        population: Population size.
        crossover: p_c.
        mutation: p_m.
        position_mm: Maximum position deviation [mm].
        orientation_deg: Maximum orientation deviation [deg].
        initial: Best AMMVR of the initial generation.
        final: Sub/optimal AMMVR.
    """

    number: int
    generations: int
    population: int
    crossover: float
    mutation: float
    position_mm: float
    orientation_deg: float
    initial: float
    final: float

    @property
    def max_generations(self) -> int:
        """Our generation cap: 1000 for the rows that ran past 500 (8 and 10), else 500."""
        return 1000 if self.generations > 500 else 500

    @property
    def stall(self) -> int:
        """Our stall limit: 250 for row 8 (as the text says), else 100."""
        return 250 if self.number == 8 else 100


PAPER_ROWS = (
    PaperRow(1, 500, 200, 0.7, 0.03, 0.1, 0.001, 0.15986, 0.24075),
    PaperRow(2, 500, 200, 0.6, 0.10, 1.0, 0.1, 0.16480, 0.26120),
    PaperRow(3, 500, 200, 0.7, 0.05, 0.1, 0.001, 0.16136, 0.26107),
    PaperRow(4, 329, 100, 0.9, 0.10, 1.0, 0.1, 0.15933, 0.26392),
    PaperRow(5, 367, 150, 0.7, 0.01, 1.0, 0.1, 0.18465, 0.23554),
    PaperRow(6, 500, 200, 0.9, 0.03, 0.1, 0.001, 0.17774, 0.26205),
    PaperRow(7, 500, 100, 0.9, 0.10, 0.1, 0.001, 0.13213, 0.23866),
    PaperRow(8, 1000, 200, 0.7, 0.05, 1.0, 0.1, 0.16015, 0.26051),
    PaperRow(9, 170, 200, 0.8, 0.10, 1.0, 0.1, 0.15627, 0.23188),
    PaperRow(10, 945, 150, 0.8, 0.05, 1.0, 0.1, 0.16252, 0.27441),
)


@dataclass(frozen=True)
class RowResult:
    """Our run of one row.

    Attributes:
        paper: The paper's row.
        population: Population used.
        max_generations: Generation cap used.
        stall: Stall limit used.
        result: The optimization.
        seed: Seed of the run kept (the row number unless generation 0 was drawn again).
        redraws: Seeds skipped because their generation 0 held no feasible chromosome
            (each cost one generation of evaluations).
        best_known: Best AMMVR known for the row's tolerances on this scene, or nan.
    """

    paper: PaperRow
    population: int
    max_generations: int
    stall: int
    result: OptimizationResult
    seed: int = 0
    redraws: int = 0
    best_known: float = float("nan")

    @property
    def of_best_known(self) -> float:
        """Final AMMVR as a fraction of the best known (nan if none is known)."""
        return self.result.best.evaluation.ammvr / self.best_known


def row_scene(scene: Scene, row: PaperRow) -> Scene:
    """The scene with the row's tolerances and no optimizer section (free, unconstrained)."""
    tol = Tolerance(row.position_mm * 1e-3, np.radians(row.orientation_deg))
    options = dataclasses.replace(scene.options, tolerance=tol)
    return dataclasses.replace(scene, options=options, optimizer=OptimizerConfig())


def budget(row: PaperRow, *, quick: bool, scale: float) -> tuple[int, int, int]:
    """(population, max generations, stall) for a row."""
    if quick:
        pop = max(2, round(QUICK_POPULATION * scale))
        gens = max(2, round(QUICK_GENERATIONS * scale))
        return pop, gens, gens  # stall = budget: the quick run always goes the distance
    return row.population, row.max_generations, row.stall


def best_known(scene: Scene, row: PaperRow) -> float:
    """Best AMMVR known for the row's tolerances, nan unless the scene is the paper's."""
    if scene.file is None or Path(scene.file).resolve() != PAPER_SCENE:
        return float("nan")
    return BEST_KNOWN.get((row.position_mm, row.orientation_deg), float("nan"))


def run_table1(
    scene: Scene,
    *,
    quick: bool = False,
    budget_scale: float = 1.0,
    evaluator: str = "batched",
    rows: tuple[int, ...] | None = None,
    ga: GaChoice = PAPER_SETTINGS,
    seed_offset: int = 0,
    progress: Callable[[RowResult], None] | None = None,
    step: Callable[[int, GenerationStats], None] | None = None,
) -> list[RowResult]:
    """Runs the rows of Table 1 (all by default).

    Args:
        scene: The paper scene.
        quick: Small budget (see the module docstring).
        budget_scale: Scales the quick budget (tests); must be > 0.
        evaluator: 'batched' or 'serial'.
        rows: Row numbers to run (1-10), default all.
        ga: Coding, initial population, elitism and redraw rule (default: the paper's).
        seed_offset: Row r runs with seed r + seed_offset (repeats of the table with other
            seeds; docs/paper.md uses 1000 j); a redraw adds SEED_STEP * k.
        progress: Called after each row.
        step: Called as ``step(row number, stats)`` after each generation of a row's run.

    Returns:
        One result per row, in row order.

    Raises:
        OptionError: A bad budget scale, row, coding or init.
    """
    if not budget_scale > 0:
        raise OptionError("budget_scale", f"must be > 0, got {budget_scale!r}", "use e.g. 0.5")
    if ga.coding not in CODINGS:
        raise OptionError("coding", f"unknown {ga.coding!r}", f"use one of {list(CODINGS)}")
    if not is_integer(seed_offset) or seed_offset < 0:
        raise OptionError(
            "seed_offset", f"must be an integer >= 0, got {seed_offset!r}", "use e.g. 1000"
        )
    if ga.init not in INITS:
        raise OptionError("init", f"unknown {ga.init!r}", f"use one of {list(INITS)}")
    numbers = tuple(r.number for r in PAPER_ROWS)
    chosen = numbers if rows is None else rows
    bad = [r for r in chosen if r not in numbers]
    if bad:
        raise OptionError("rows", f"no row {bad[0]} in Table 1", "give row numbers 1-10")
    out = []
    for row in PAPER_ROWS:
        if row.number not in chosen:
            continue
        pop, gens, stall = budget(row, quick=quick, scale=budget_scale)
        problem = row_scene(scene, row)
        settings: dict[str, Any] = {
            "method": "ga",
            "mode": "free",
            "population": pop,
            "crossover": row.crossover,
            "mutation": row.mutation,
            "elitism": ga.elitism,
            "coding": ga.coding,
            "init": ga.init,
            "evaluator": evaluator,
            "top": 1,
            "validate": False,  # Table 1 is the GA's own best, as in the paper
        }
        on_generation = None if step is None else functools.partial(step, row.number)
        for k in range(REDRAWS + 1):
            seed = row.number + seed_offset + SEED_STEP * k
            # Generation 0 alone (the same draw as the full run's): is it empty?
            if ga.redraw and k < REDRAWS:
                probe = optimize(problem, generations=1, stall=1, seed=seed, **settings)
                if probe.history.feasible_share[0] == 0:
                    continue
            res = optimize(
                problem,
                generations=gens,
                stall=stall,
                seed=seed,
                progress=on_generation,
                **settings,
            )
            break
        out.append(RowResult(row, pop, gens, stall, res, seed, k, best_known(scene, row)))
        if progress is not None:
            progress(out[-1])
    return out


def max_joint_speed(ev: Evaluation) -> float:
    """Largest |q_dot| over the joints and the dense spline [rad/s] (nan if infeasible)."""
    if not ev.feasible or ev.dense is None:
        return float("nan")
    return float(np.abs(ev.dense.qdot).max())


COLUMNS = (
    "#",
    "gens (ours / paper)",
    "pop",
    "pc",
    "pm",
    "tol [mm / deg]",
    "initial AMMVR (ours / paper)",
    "final AMMVR (ours / paper)",
    "ratio (ours / paper)",
    "final / best known",
    "nodes",
    "max dev [mm / deg]",
    "max abs qdot initial / opt [deg/s]",
    "time [s]",
    "seed",
)


def _f(x: float, fmt: str) -> str:
    return format(x, fmt) if np.isfinite(x) else "-"


def table_rows(results: list[RowResult]) -> list[list[str]]:
    """The cells of the table, one list per row."""
    out = []
    for r in results:
        p, res = r.paper, r.result
        ev, ini = res.best.evaluation, res.initial_best.evaluation
        dev_mm = ev.max_position_deviation * 1e3
        dev_deg = np.degrees(ev.max_orientation_deviation)
        out.append(
            [
                str(p.number),
                f"{res.generations} / {p.generations}",
                str(r.population),
                f"{p.crossover:g}",
                f"{p.mutation:g}",
                f"{p.position_mm:g} / {p.orientation_deg:g}",
                f"{ini.ammvr:.5f} / {p.initial:.5f}",
                f"{ev.ammvr:.5f} / {p.final:.5f}",
                f"{_f(res.ratio, '.3f')} / {p.final / p.initial:.3f}",
                _f(100 * r.of_best_known, ".1f") + (" %" if np.isfinite(r.best_known) else ""),
                str(len(ev.nodes)),
                f"{_f(dev_mm, '.4f')} / {_f(dev_deg, '.5f')}",
                f"{_f(np.degrees(max_joint_speed(ini)), '.1f')} / "
                f"{_f(np.degrees(max_joint_speed(ev)), '.1f')}",
                f"{res.wall_time_s:.1f}",
                str(r.seed) + (f" ({r.redraws} redrawn)" if r.redraws else ""),
            ]
        )
    return out


@dataclass(frozen=True)
class Closeness:
    """How close a table comes to the paper's, over the rows with a defined ratio.

    Attributes:
        rows: Rows compared (those with a feasible generation 0).
        ratios_at_least: Rows whose final / initial is >= :data:`RATIO_TARGET`.
        ratio_log_error: Mean |ln(our ratio / paper's ratio)| (0 = equal; 0.1 = about 10 %
            apart).
        generations_log_error: Mean |ln(our generations / paper's)| over all rows run.
    """

    rows: int
    ratios_at_least: int
    ratio_log_error: float
    generations_log_error: float


RATIO_TARGET = 1.25
"""The issue's bar for final / initial (the paper's ratios are 1.28-1.81)."""


def closeness(results: list[RowResult]) -> Closeness:
    """Ratios and termination generations against the paper's (see :class:`Closeness`)."""
    ratios = [(r.result.ratio, r.paper.final / r.paper.initial) for r in results]
    ratios = [(a, b) for a, b in ratios if np.isfinite(a) and a > 0]
    gens = [np.log(r.result.generations / r.paper.generations) for r in results]
    return Closeness(
        rows=len(ratios),
        ratios_at_least=sum(a >= RATIO_TARGET for a, _ in ratios),
        ratio_log_error=float(np.mean([abs(np.log(a / b)) for a, b in ratios]))
        if ratios
        else float("nan"),
        generations_log_error=float(np.mean(np.abs(gens))) if gens else float("nan"),
    )


def markdown(
    results: list[RowResult],
    *,
    command: str,
    quick: bool,
    scene: Scene,
    ga: GaChoice = PAPER_SETTINGS,
    offset: int = 0,
) -> str:
    """The report: heading, the exact command, the table and the reading notes.

    Args:
        results: The rows run.
        command: The command line that produced them (shown verbatim).
        quick: Whether the quick budget ran (the table is then labelled).
        scene: The scene run.
        ga: The GA settings run.
        offset: The seed offset run (seed = row number + offset).

    Returns:
        Markdown text, newline-terminated.
    """
    evaluator = results[0].result.evaluator if results else "-"
    total = sum(r.result.wall_time_s for r in results)
    date = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    head = ["# Table 1 of Nektarios & Aspragathos (2010), re-run", ""]
    if quick:
        pop = results[0].population if results else "-"
        gens = results[0].max_generations if results else "-"
        head += [
            f"**QUICK RUN: a smoke-test budget (population {pop}, {gens} generations, no stall "
            "stop), NOT "
            "the paper's budget. The full table comes from the same command without `--quick`.**",
            "",
        ]
    head += [
        f"Command: `{command}`",
        "",
        f"Scene `{scene.file.name}` ({scene.name}), free base, GA with seed = row number"
        f"{f' + {offset}' if offset else ''} (column *seed*), evaluator `{evaluator}`, {date}, "
        f"total wall time {total:.1f} s.",
        "",
        f"GA: {ga.describe()}.",
        "",
        "| " + " | ".join(COLUMNS) + " |",
        "|" + "|".join("---" for _ in COLUMNS) + "|",
    ]
    body = ["| " + " | ".join(cells) + " |" for cells in table_rows(results)]
    c = closeness(results)
    summary = [
        "",
        f"Ratio final / initial >= {RATIO_TARGET:g} in {c.ratios_at_least} of {len(results)} "
        f"rows ({len(results) - c.rows} without a feasible generation 0); mean |ln(ours / "
        f"paper)|: ratios {_f(c.ratio_log_error, '.3f')}, generations "
        f"{_f(c.generations_log_error, '.3f')} (0 = the paper's).",
    ]
    if ga.init == "random":
        initial = (
            "uniform random q_s (the paper's random initial population: about 1.2 % of it is "
            "feasible on our path)"
            + (
                "; a generation 0 without a feasible chromosome is drawn again by restarting "
                f"the row with seed row + {SEED_STEP} k (column *seed*)"
                if ga.redraw
                else "; a generation 0 without a feasible chromosome is kept (ratio -)"
            )
        )
    else:
        initial = (
            "uniform random q_s with the infeasible members redrawn, up to 10 rounds "
            "(`init: feasible`, ours; the paper draws it plainly at random)"
        )
    notes = [
        "",
        "Reading the columns:",
        "",
        "- *gens*: generations run, generation 0 included, against the paper's generation at "
        "termination. Budget: at most 500 generations (1000 for rows 8 and 10), stop after 100 "
        "generations without improvement of the best ever found (250 for row 8, as Section 6 "
        "says).",
        f"- *initial*: best AMMVR of generation 0, {initial}; *final*: the best found, "
        "re-evaluated with the serial reference; *ratio* = final / initial.",
        "- *final / best known*: the final as a percentage of the best AMMVR known on this "
        "scene for the row's tolerances (`placement.runs.paper.BEST_KNOWN`; the searches "
        "behind it are in docs/paper.md).",
        "- The absolute AMMVRs differ from the paper's: its path, robot figure and weights are "
        "not published and our path is a stand-in of the same size. Compare ratios and trends.",
        "- *nodes*, *max dev*: node count and the largest deviations along the dense spline at "
        "the optimum; *max abs qdot*: largest joint speed along the dense spline at the initial "
        "best and at the optimum.",
        "- "
        + (
            "Elitism on (ours): the best chromosome is kept; the paper's simple GA has none."
            if ga.elitism
            else "No elitism (the paper's simple GA): the population best may drop; *final* is "
            "the best ever evaluated."
        ),
    ]
    return "\n".join(head + body + summary + notes) + "\n"
