"""Table 1 of the paper, re-run: ten GA parameter sets on the paper scene, side by side.

``placement paper`` runs the ten simulations of Table 1 on ``scenes/paper_puma560.yaml``,
free base (the paper's mode, no constraints), seed = row number, with each row's
tolerances (1 mm / 0.1 deg or 0.1 mm / 0.001 deg, set on ``scene.tolerance`` and
``scene.options``). Budgets, read from Sections 5-6:

- the paper's "number of generations" is the generation at termination, so it is compared
  with our generations run (generation 0 counted, as in :class:`placement.search.ga.GaResult`);
- maximum generations 500, or 1000 for rows 8 and 10 (which ran past 500);
- stall limit 100 generations ("the best solution being constantly the same for more than
  100 generations", simulation 4), 250 for row 8 ("no better solution was produced for 250
  generations").

``--quick`` runs a much smaller budget (population 30, 15 generations, no stall stop) for
tests and smoke runs; its table is labelled as such. The absolute AMMVRs cannot match the
paper's (its path, Fig. 5 geometry and weights are not published; ours is a stand-in of the
same size), so compare the ratios final / initial and the trends.
"""

from __future__ import annotations

import dataclasses
import datetime
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from placement.api import optimize
from placement.errors import OptionError
from placement.fitness.approximation import Tolerance
from placement.fitness.evaluation import Evaluation
from placement.scene.scene import Scene
from placement.search.optimize import OptimizationResult, OptimizerConfig

PAPER_SCENE = Path(__file__).resolve().parents[2] / "scenes" / "paper_puma560.yaml"
QUICK_POPULATION = 30
QUICK_GENERATIONS = 15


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
    """

    paper: PaperRow
    population: int
    max_generations: int
    stall: int
    result: OptimizationResult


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


def run_table1(
    scene: Scene,
    *,
    quick: bool = False,
    budget_scale: float = 1.0,
    evaluator: str = "batched",
    rows: tuple[int, ...] | None = None,
    elitism: bool = True,
    progress: Callable[[RowResult], None] | None = None,
) -> list[RowResult]:
    """Runs the rows of Table 1 (all by default).

    Args:
        scene: The paper scene.
        quick: Small budget (see the module docstring).
        budget_scale: Scales the quick budget (tests); must be > 0.
        evaluator: 'batched' or 'serial'.
        rows: Row numbers to run (1-10), default all.
        elitism: GA elitism (our default; the paper's simple GA has none).
        progress: Called after each row.

    Returns:
        One result per row, in row order.
    """
    if not budget_scale > 0:
        raise OptionError("budget_scale", f"must be > 0, got {budget_scale!r}", "use e.g. 0.5")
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
        res = optimize(
            row_scene(scene, row),
            method="ga",
            mode="free",
            population=pop,
            generations=gens,
            crossover=row.crossover,
            mutation=row.mutation,
            stall=stall,
            seed=row.number,
            elitism=elitism,
            evaluator=evaluator,
            top=1,
        )
        out.append(RowResult(row, pop, gens, stall, res))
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
    "nodes",
    "max dev [mm / deg]",
    "max abs qdot initial / opt [deg/s]",
    "time [s]",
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
                str(len(ev.nodes)),
                f"{_f(dev_mm, '.4f')} / {_f(dev_deg, '.5f')}",
                f"{_f(np.degrees(max_joint_speed(ini)), '.1f')} / "
                f"{_f(np.degrees(max_joint_speed(ev)), '.1f')}",
                f"{res.wall_time_s:.1f}",
            ]
        )
    return out


def markdown(results: list[RowResult], *, command: str, quick: bool, scene: Scene) -> str:
    """The report: heading, the exact command, the table and the reading notes."""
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
        f"Scene `{scene.file.name}` ({scene.name}), free base, GA with seed = row number, "
        f"evaluator `{evaluator}`, {date}, total wall time {total:.1f} s.",
        "",
        "| " + " | ".join(COLUMNS) + " |",
        "|" + "|".join("---" for _ in COLUMNS) + "|",
    ]
    body = ["| " + " | ".join(cells) + " |" for cells in table_rows(results)]
    notes = [
        "",
        "Reading the columns:",
        "",
        "- *gens*: generations run, generation 0 included, against the paper's generation at "
        "termination. Budget: at most 500 generations (1000 for rows 8 and 10), stop after 100 "
        "generations without improvement (250 for row 8, as Section 6 says).",
        "- *initial*: best AMMVR of generation 0 (uniform random q_s with the infeasible "
        "members redrawn, up to 10 rounds: `init: feasible`; the paper draws it plainly at "
        "random, but only about 1% of random starts are feasible on our path); *final*: the best "
        "found, re-evaluated with the serial reference; *ratio* = final / initial.",
        "- The absolute AMMVRs differ from the paper's: its path, robot figure and weights are "
        "not published and our path is a stand-in of the same size. Compare ratios and trends.",
        "- *nodes*, *max dev*: node count and the largest deviations along the dense spline at "
        "the optimum; *max abs qdot*: largest joint speed along the dense spline at the initial "
        "best and at the optimum.",
        "- Our GA keeps the best chromosome (elitism); the paper's simple GA has none.",
    ]
    return "\n".join(head + body + notes) + "\n"
