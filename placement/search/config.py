"""The search settings: :class:`OptimizerConfig` (a scene's ``optimizer:`` section) and
:func:`with_options`, which applies keyword options to it.

The scene section (all keys optional; read by :mod:`placement.scene.optimizer_section`)::

    optimizer:
      method: multistart    # multistart (the default) | ga (the paper's) | de
      mode: free            # free (x = q_s, the paper's) | floor (x = u, v, yaw), see base_modes
      samples: 20000        # multistart: uniform samples of the box (default by dimension)
      starts: 20            # multistart: distinct best samples refined by local CMA-ES
      local_sigma: 0.03     # multistart: initial step, a fraction of each gene's range
      local_iterations: 80  # multistart: most iterations of each local search
      population: 200       # ga, de: chromosomes per generation
      generations: 500      # ga, de: maximum, generation 0 (the random initial one) included
      crossover: 0.7        # p_c per pair (ga only)
      mutation: 0.03        # p_m per gene (ga only)
      stall: 100            # ga, de: stop after this many generations without improvement
      seed: 0               # same seed -> bit-identical result
      elitism: true         # keep the best chromosome (ga only; the paper's GA has none)
      init: feasible        # ga, de: feasible: redraw infeasible members of generation 0 (up
                            # to init_rounds x population extra draws); random: the paper's
      init_rounds: 10
      top: 1                # how many distinct placements to report
      min_distance: 0.1     # [m] between the base positions of those placements
      objective: ammvr      # ammvr (the paper's) | cycle_time (placement.search.objectives)
      constraints: {base_z: [lo, hi], max_tilt_deg: 20}           # free mode
      floor: {height: 0.0, mount: floor, region: {box: {x: [lo, hi], y: [lo, hi]}},
              yaw_deg: [-180, 180]}                               # floor mode
      robust: auto          # {position_mm: 5, yaw_deg: 0.5}: maximize the worst AMMVR over
                            # that installation error (search.robust); none: the nominal
                            # search; auto (the default): 5 mm / 0.5 deg in floor mode,
                            # none in free mode (the paper's)

Errors in the section are :class:`~placement.errors.SceneError` naming ``optimizer.<field>``
(raised when the scene is read); bad keyword options are :class:`OptionError` naming the
keyword (the command line translates it to its flag).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from placement.checks import is_integer, is_real
from placement.errors import OptionError
from placement.search.base_modes import MODES, FloorSpec, FreeConstraints
from placement.search.ga import CODINGS, GaSettings
from placement.search.tolerance import DEFAULT as DEFAULT_ROBUST
from placement.search.tolerance import RobustTolerance

METHODS = ("multistart", "ga", "de")
"""multistart: the default, reliable search (:mod:`placement.search.multistart`); ga: the
paper's simple GA (Table 1); de: differential evolution."""
GA_ONLY = ("crossover", "mutation", "elitism", "coding")
MULTISTART_ONLY = ("samples", "starts", "local_sigma", "local_iterations")
POPULATION_METHODS = ("population", "generations", "stall", "init", "init_rounds")
"""Settings of the population searches (ga, de) that multistart does not use."""


@dataclass(frozen=True)
class OptimizerConfig:
    """The search settings (the GA's defaults: Table 1, simulation 1, with elitism).

    Attributes:
        method: 'multistart' (the default: uniform samples, then local CMA-ES searches
            from the distinct best of them), 'ga' (the paper's) or 'de'.
        mode: 'free' or 'floor'.
        population: Members per generation.
        generations: Maximum generations, generation 0 included.
        crossover: Crossover probability p_c (GA).
        mutation: Mutation probability p_m per gene (GA).
        stall: Generations without improvement before stopping.
        seed: Seed of the search's random generator.
        elitism: Keep the best chromosome from one generation to the next (GA).
        top: Number of distinct placements to report.
        min_distance: Least distance between their base positions [m].
        init: 'feasible' (redraw the infeasible members of generation 0, up to
            ``init_rounds`` rounds of ``population`` draws, evaluations counted) or
            'random' (the paper's plain random generation 0).
        init_rounds: Redraw rounds for init 'feasible'.
        coding: GA chromosome coding, 'real' or 'binary' (GA only).
        samples: Uniform samples of the box that seed the multistart search (None: by
            the mode's dimension, :func:`multistart_budget`).
        starts: Distinct best samples refined locally (multistart; None: by dimension).
        local_sigma: Initial step of each local search, a fraction of each gene's range
            (multistart).
        local_iterations: Most iterations of each local search (multistart; None: by
            dimension).
        constraints: Base constraints of the free mode.
        floor: Plane and region of the floor mode (required by mode 'floor').
        objective: 'ammvr' (the paper's, Eq. 24) or 'cycle_time' (the shortest
            time-optimal traversal, :mod:`placement.search.objectives`).
        robust: The installation tolerance the search maximizes the worst AMMVR over
            (:mod:`placement.search.robust`), None (the nominal search, Eq. 24) or
            'auto': :data:`~placement.search.tolerance.DEFAULT` in floor mode, None in
            free mode; :attr:`robust_tolerance` resolves it.
    """

    method: str = "multistart"
    mode: str = "free"
    population: int = GaSettings.population
    generations: int = GaSettings.generations
    crossover: float = GaSettings.crossover
    mutation: float = GaSettings.mutation
    stall: int = GaSettings.stall
    seed: int = GaSettings.seed
    elitism: bool = GaSettings.elitism
    top: int = 1
    min_distance: float = 0.1
    init: str = "feasible"
    init_rounds: int = 10
    coding: str = GaSettings.coding
    samples: int | None = None
    starts: int | None = None
    local_sigma: float = 0.03
    local_iterations: int | None = None
    constraints: FreeConstraints = field(default_factory=FreeConstraints)
    floor: FloorSpec | None = None
    objective: str = "ammvr"
    robust: RobustTolerance | str | None = "auto"

    @property
    def robust_tolerance(self) -> RobustTolerance | None:
        """The robust search's tolerance, 'auto' resolved; None: the nominal search."""
        if self.robust == "auto":
            return DEFAULT_ROBUST if self.mode == "floor" else None
        return self.robust


INITS = ("feasible", "random")
OPTIONS = tuple(
    f.name
    for f in dataclasses.fields(OptimizerConfig)
    if f.name not in ("constraints", "floor", "robust")
)
"""The settings a keyword option (or a command-line flag) may override."""


def option_problem(name: str, v: Any) -> tuple[str, str] | None:
    """(problem, fix) when ``v`` is not a valid value of setting ``name``, else None."""

    is_int, is_num = is_integer, is_real

    choices = {
        "method": METHODS,
        "mode": MODES,
        "init": INITS,
        "coding": CODINGS,
        "objective": ("ammvr", "cycle_time"),
    }
    minimum = {
        "population": 2,
        "generations": 1,
        "stall": 1,
        "seed": 0,
        "top": 1,
        "init_rounds": 0,
        "samples": 1,
        "starts": 1,
        "local_iterations": 1,
    }
    if name in choices and v not in choices[name]:
        return f"unknown {v!r}", f"use one of {list(choices[name])}"
    if name in minimum and (not is_int(v) or v < minimum[name]):
        return (
            f"must be an integer >= {minimum[name]}, got {v!r}",
            f"use an integer >= {minimum[name]}",
        )
    if name in ("crossover", "mutation") and (not is_num(v) or not 0.0 <= v <= 1.0):
        return f"must be a probability in [0, 1], got {v!r}", "use a value in [0, 1], e.g. 0.5"
    if name == "elitism" and not isinstance(v, (bool, np.bool_)):
        return f"must be true or false, got {v!r}", "write true or false"
    if name == "local_sigma" and (not is_num(v) or not 0.0 < v <= 1.0):
        return f"must be a fraction of the range in (0, 1], got {v!r}", "use e.g. 0.03"
    if name == "min_distance" and (not is_num(v) or v < 0):
        return f"must be a distance >= 0 [m], got {v!r}", "use e.g. 0.1"
    return None


def robust_option(v: Any) -> RobustTolerance | str | None:
    """The ``robust`` keyword option: 'auto', False or 'none' (the nominal search), a
    :class:`~placement.search.tolerance.RobustTolerance`, or {position_mm, yaw_deg,
    path_tolerance_mm} (a key left out: 0).

    Raises:
        OptionError: Any other value, or a negative or all-zero tolerance.
    """
    if v is False or (isinstance(v, str) and v.lower() == "none"):
        return None
    if v == "auto":
        return v
    if isinstance(v, dict) and set(v) <= {"position_mm", "yaw_deg", "path_tolerance_mm"}:
        try:
            # a key left out is 0 (not searched over), as in the scene section
            v = RobustTolerance(**{"position_mm": 0.0, "yaw_deg": 0.0, **v})
            v = RobustTolerance(float(v.position_mm), float(v.yaw_deg), float(v.path_tolerance_mm))
        except (TypeError, ValueError):
            v = None
    if isinstance(v, RobustTolerance):
        t = (v.position_mm, v.yaw_deg, v.path_tolerance_mm)
        if all(np.isfinite(t)) and min(t) >= 0 and max(t) > 0:
            return v
    raise OptionError(
        "robust",
        f"must be 'auto', 'none' or {{position_mm, yaw_deg, path_tolerance_mm}} >= 0 (not all "
        f"0), got {v!r}",
        "use robust={'position_mm': 5, 'yaw_deg': 0.5} or robust='none'",
    )


def with_options(config: OptimizerConfig, **options: Any) -> OptimizerConfig:
    """``config`` with keyword options applied (an option left at None keeps its value).

    ``robust`` (:func:`robust_option`) sets the installation tolerance of the robust search;
    ``robust='none'`` (or False) runs the nominal one.

    Raises:
        OptionError: An unknown option, a bad value, or a GA-only option with method 'de'.
    """
    robust = options.pop("robust", None)
    if robust is not None:  # False or 'none': the nominal search
        config = dataclasses.replace(config, robust=robust_option(robust))
    unknown = sorted(set(options) - set(OPTIONS))
    if unknown:
        raise OptionError(unknown[0], "not an option of optimize", "drop it")
    given = {k: v for k, v in options.items() if v is not None}
    for key, v in given.items():
        bad = option_problem(key, v)
        if bad:
            raise OptionError(key, *bad)
    method = given.get("method", config.method)
    ga_only = [k for k in GA_ONLY if k in given]
    if method != "ga" and ga_only:
        raise OptionError(ga_only[0], "applies to method 'ga' only", "drop it, or use method 'ga'")
    ms_only = [k for k in MULTISTART_ONLY if k in given]
    if method != "multistart" and ms_only:
        raise OptionError(
            ms_only[0], "applies to method 'multistart' only", "drop it, or use 'multistart'"
        )
    pop_only = [k for k in POPULATION_METHODS if k in given]
    if method == "multistart" and pop_only:
        raise OptionError(
            pop_only[0],
            "applies to methods 'ga' and 'de' only (multistart: samples, starts, local_iterations)",
            "drop it, or use method ga or de",
        )
    for key in ("min_distance", "local_sigma"):
        if key in given:
            given[key] = float(given[key])
    out = dataclasses.replace(config, **given)
    if out.mode == "floor" and out.floor is None:
        raise OptionError(
            "mode",
            "the floor mode needs the scene's optimizer.floor section (plane and region)",
            "add optimizer.floor: {height: 0.0, region: {box: {x: [lo, hi], y: [lo, hi]}}}",
        )
    return out


def multistart_budget(config: OptimizerConfig, dim: int) -> tuple[int, int, int]:
    """(samples, starts, local iterations) of a multistart run over ``dim`` genes: the
    config's where it sets them, else by dimension. A free base (6 genes): 20,000 samples,
    20 starts, 80 iterations (fewer samples or starts were not reliable on the paper
    scene; 80 iterations reach 99.99 % of the best known there). The 3 genes of the floor
    mode: 5,000 samples, 10 starts, 30 iterations (on the pipe scene 10 iterations already
    reach 99.9 %, and half the starts agree)."""
    small = dim <= 3
    return (
        config.samples if config.samples is not None else (5_000 if small else 20_000),
        config.starts if config.starts is not None else (10 if small else 20),
        config.local_iterations if config.local_iterations is not None else (30 if small else 80),
    )
