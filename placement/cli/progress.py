"""Progress of long work on stderr: a tqdm bar on a terminal, sparse lines elsewhere.

:class:`Progress` is what ``optimize``, ``render`` and ``paper`` show while they work. On a
terminal (stderr a TTY) it is a tqdm bar, redrawn in place; when stderr is a file or a
pipe (a log, CI) it prints at most one plain line every :data:`LOG_INTERVAL` seconds, the
first only after that long, so short runs print nothing; ``--quiet`` turns it off. It
never writes to stdout, so ``--json`` and other machine-readable output stay as they are.

The ETA is the time per step of the steps after the first (the first holds the set-up, and
for a multi-start search the whole sampling stage) times the steps left; before a second
step it is what remains of an up-front estimate, when one is given.
:func:`estimate_search` makes that estimate for ``placement optimize`` from a short
calibration (the set-up and the cost of scoring candidates, measured on this machine),
prints it (when it is at least :data:`LOG_INTERVAL`), and refuses a search estimated
beyond :data:`ASK_BEYOND` unless confirmed.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass
from typing import Any, TextIO

import numpy as np

from placement.errors import UsageError

LOG_INTERVAL = 10.0
"""Least seconds between two progress lines when stderr is not a terminal."""
REDRAW = 0.2
"""Least seconds between two redraws of the bar when only its status text changed."""
ASK_BEYOND = 3600.0
"""Seconds of estimated search beyond which ``placement optimize`` asks for ``--yes``."""
PLAUSIBLE_COST = 0.1
"""Seconds per scored candidate that no evaluator exceeds on the shipped scenes (about
10 x the slowest measured): a quiet run whose budget times this is under
:data:`ASK_BEYOND` skips the calibration."""
CALIBRATION = 64
"""Candidates scored per calibration batch (random ones, then ones near the best)."""


class Progress:
    """A progress display over ``total`` steps.

    Args:
        total: Steps expected (the bar's length; a run may stop earlier).
        desc: What is counted, leading the line (``gen``, ``frame``, ``row``).
        quiet: Show nothing.
        stream: Where to show it (default stderr).
        interval: Seconds between lines off a terminal.
        estimate: The expected seconds of the whole work (:func:`estimate_search`), the
            ETA until a second step has been timed; None: from the first step.
    """

    def __init__(
        self,
        total: int,
        desc: str,
        *,
        quiet: bool = False,
        stream: TextIO | None = None,
        interval: float = LOG_INTERVAL,
        estimate: float | None = None,
    ) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.estimate = estimate
        self.first: tuple[int, float] | None = None  # (steps, time) at the first update
        self.total, self.desc, self.interval = int(total), desc, interval
        self.quiet = quiet
        self.tty = not quiet and _isatty(self.stream)
        self.n = 0
        self.info = ""
        self.t0 = self.last = self.drawn = time.monotonic()
        self.bar: Any = None

    def eta(self, now: float | None = None) -> float | None:
        """Seconds left: the rate of the steps after the first times the steps left, or
        what remains of the estimate before a second step (None: nothing to go on)."""
        now = time.monotonic() if now is None else now
        left = max(self.total - self.n, 0)
        if self.first is not None and self.n > self.first[0]:
            rate = (now - self.first[1]) / (self.n - self.first[0])
            return rate * left
        if self.estimate is not None:
            return max(self.estimate - (now - self.t0), 0.0)
        if self.n > 0:
            return (now - self.t0) / self.n * left
        return None

    def update(self, n: int, info: str = "") -> None:
        """Sets the steps done to ``n``, with a short status text."""
        self.n, self.info = n, info
        if self.first is None:
            self.first = (n, time.monotonic())
        if self.quiet:
            return
        if self.tty:
            self._update_bar()
            return
        now = time.monotonic()
        if now - self.last >= self.interval:
            self.last = now
            eta = self.eta(now) or 0.0
            status = f"  {info}" if info else ""
            print(
                f"{self.desc} {n}/{self.total}{status}  ETA {_duration(eta)}",
                file=self.stream,
                flush=True,
            )

    def _update_bar(self) -> None:
        if self.bar is None:
            from tqdm import tqdm

            # Created at the first update, so the first drawing already shows one step.
            self.bar = tqdm(
                total=self.total,
                initial=self.n,
                file=self.stream,
                bar_format=f"{self.desc} {{n}}/{{total}} |{{bar:16}}| {{desc}}",
                mininterval=0,
                miniters=1,
                leave=False,
                dynamic_ncols=False,
                ncols=120,
                desc=self._status(),
            )
            return
        self.bar.set_description_str(self._status(), refresh=False)
        if self.n != self.bar.n:
            self.bar.update(self.n - self.bar.n)  # redraws (one line per step)
            self.drawn = time.monotonic()
        elif time.monotonic() - self.drawn >= REDRAW:
            self.bar.refresh()  # only the status changed: at most every REDRAW s
            self.drawn = time.monotonic()

    def _status(self) -> str:
        eta = self.eta()
        return f"{self.info}  ETA {'?' if eta is None else _duration(eta)}"

    def write(self, line: str) -> None:
        """A message line on the stream, above the bar on a terminal (not quiet only)."""
        if self.quiet:
            return
        if self.bar is not None:
            self.bar.write(line, file=self.stream)
        else:
            print(line, file=self.stream, flush=True)

    def close(self) -> None:
        """Removes the bar (the command's own output follows)."""
        if self.bar is not None:
            self.bar.close()
            self.bar = None

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _isatty(stream: Any) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def _duration(seconds: float) -> str:
    m, s = divmod(round(seconds), 60)
    return f"{m // 60}:{m % 60:02d}:{s:02d}"


@dataclass(frozen=True)
class SearchEstimate:
    """What a search is expected to cost, from :func:`estimate_search`'s calibration.

    Attributes:
        seconds: Expected wall time of the whole search [s].
        setup: Set-up measured (the first scoring of a few candidates) [s].
        samples: Candidates scored in bulk (multistart samples, or every GA/DE member).
        sample_cost: Seconds per such candidate.
        refined: Candidates scored by the local searches (multistart; most).
        refined_cost: Seconds per such candidate (near a feasible one: dearer).
        calibration: Seconds the calibration took.
    """

    seconds: float
    setup: float
    samples: int
    sample_cost: float
    refined: int
    refined_cost: float
    calibration: float

    def line(self) -> str:
        """The one line printed before the search."""
        parts = [f"{self.samples:,} candidates at {self.sample_cost * 1e3:.2g} ms"]
        if self.refined:
            parts.append(f"{self.refined:,} local ones at {self.refined_cost * 1e3:.2g} ms")
        return (
            f"estimate: the search about {_duration(self.seconds)} ({', '.join(parts)}; at "
            f"most, from a {self.calibration:.1f} s calibration; validation follows)"
        )


def search_budget(cfg: Any, genes: int) -> tuple[int, int]:
    """(bulk, local) candidates a search of ``cfg`` scores at most over ``genes`` genes:
    multistart samples and its CMA-ES candidates (starts x iterations x the default
    population 4 + 3 ln d); every member of a GA or DE."""
    from placement.search.optimize import multistart_budget

    if cfg.method == "multistart":
        samples, starts, iterations = multistart_budget(cfg, genes)
        return samples, starts * iterations * (4 + int(3 * math.log(genes)))
    return cfg.population * cfg.generations, 0


def estimate_search(
    scene: Any,
    cfg: Any,
    evaluator: str,
    *,
    quiet: bool = False,
    yes: bool = False,
    stream: TextIO | None = None,
    print_from: float = LOG_INTERVAL,
) -> SearchEstimate | None:
    """Estimates a search before it starts; prints the estimate; refuses a long one.

    The calibration builds the search's fitness (the set-up, timed) and scores
    :data:`CALIBRATION` random candidates of the box (the bulk cost), then as many near
    the best of them (the local cost: feasible neighbourhoods score the whole path). The
    estimate is set-up + bulk x its cost + local x its cost (:func:`search_budget`; the
    local searches may stop earlier). A quiet run whose budget cannot reach
    :data:`ASK_BEYOND` at :data:`PLAUSIBLE_COST` per candidate is not calibrated (None).

    Args:
        scene: The scene.
        cfg: The search settings (:class:`placement.search.optimize.OptimizerConfig`).
        evaluator: 'batched' or 'serial'.
        quiet: Print nothing.
        yes: Run a search estimated beyond :data:`ASK_BEYOND` (else refused).
        stream: Where the line goes (default stderr).
        print_from: Least estimate [s] that is printed (short runs print nothing, like
            the progress lines).

    Returns:
        The estimate, or None when not calibrated.

    Raises:
        UsageError: The estimate is beyond :data:`ASK_BEYOND` and ``yes`` is False.
    """
    genes = 3 if cfg.mode == "floor" else scene.robot.n
    bulk, local = search_budget(cfg, genes)
    if quiet and (bulk + local) * PLAUSIBLE_COST < ASK_BEYOND:
        return None
    est = _calibrate(scene, cfg, evaluator, bulk, local)
    if not quiet and est.seconds >= print_from:
        print(f"placement: {est.line()}", file=stream or sys.stderr, flush=True)
    if est.seconds > ASK_BEYOND and not yes:
        what = "--samples / --starts" if cfg.method == "multistart" else "--population"
        raise UsageError(
            f"{scene.file}: the search is estimated at {_duration(est.seconds)} (h:mm:ss), "
            f"beyond {ASK_BEYOND / 3600:g} h; fix: pass --yes to run it, or lower {what}"
        )
    return est


def _calibrate(scene: Any, cfg: Any, evaluator: str, bulk: int, local: int) -> SearchEstimate:
    from placement.fitness.evaluators import PopulationFitness
    from placement.robot.jit import CompileTime
    from placement.search.base_modes import make_mode

    t0 = time.perf_counter()
    kw = {"constraints": cfg.constraints, "floor": cfg.floor}
    mode = make_mode(scene, cfg.mode, score=PopulationFitness(scene, evaluator), **kw)
    blind = mode
    if cfg.method == "multistart" and scene.collision_checked:  # the samples skip collisions
        import dataclasses

        free = dataclasses.replace(scene, collisions=None)
        blind = make_mode(free, cfg.mode, score=PopulationFitness(free, evaluator), **kw)
    rng = np.random.default_rng(0)
    lo, hi = mode.lower, mode.upper
    blind.fitness(rng.uniform(lo, hi, (4, lo.size)))  # compiles and fills the caches
    mode.fitness(rng.uniform(lo, hi, (4, lo.size)))
    setup = time.perf_counter() - t0
    x = rng.uniform(lo, hi, (CALIBRATION, lo.size))
    # A kernel the warm-up did not reach compiles inside a timed batch on a fresh install:
    # that is set-up (once), not the cost of each candidate.
    t = time.perf_counter()
    with CompileTime() as compiled:
        f = np.asarray(blind.fitness(x))
    setup += compiled.seconds
    sample_cost = max(time.perf_counter() - t - compiled.seconds, 0.0) / CALIBRATION
    refined_cost = sample_cost
    if local:
        best = x[int(np.argmax(f))]
        near = np.clip(best + rng.normal(0.0, 0.03, x.shape) * (hi - lo), lo, hi)
        t = time.perf_counter()
        with CompileTime() as compiled:
            mode.fitness(near)
        setup += compiled.seconds
        refined_cost = max(time.perf_counter() - t - compiled.seconds, 0.0) / CALIBRATION
    seconds = setup + bulk * sample_cost + local * refined_cost
    calibration = time.perf_counter() - t0
    return SearchEstimate(seconds, setup, bulk, sample_cost, local, refined_cost, calibration)
