"""``placement optimize``: search, validate, then write back.

``placement optimize SCENE`` runs :func:`placement.search.optimize.optimize` with the
scene's settings and the flags, checks the best placement with `placement validate`
(falling back to the best placement of another basin that passes), and writes the scene,
the placed MJCF and the result file (:mod:`placement.scene.writeback`, which documents
them). An infeasible run (every candidate scored 0), or one whose placements all fail
validation, prints one line and exits 1, writing nothing.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path
from typing import Any

import numpy as np

from placement.api import check_options, validate
from placement.errors import OptionError, UsageError
from placement.fitness.evaluation import evaluate
from placement.fitness.evaluators import EVALUATORS
from placement.scene.scene import Scene, load_scene
from placement.scene.writeback import write_outputs
from placement.search import optimize as search
from placement.search.base_modes import MODES
from placement.search.engine import GenerationStats
from placement.search.optimize import AGREEMENT, METHODS, OptimizationResult, multistart_budget

HELP = """\
Searches the base placement with the highest AMMVR (the worst manipulator velocity ratio
along the path) and writes it back. Settings come from the scene's optimizer: section;
the flags below override them.

Methods (--method):
  multistart  the default: uniform samples of the box, the distinct best of them refined
              by local CMA-ES searches scored together; reports how many searches agreed
              on the best value and the best placements of other basins.
  ga          the paper's simple GA (Table 1; `placement paper` re-runs it).
  de          differential evolution (scipy).

Base modes (--mode):
  free   the paper's: the genes are the start configuration q_s, the base follows
         (T_base = T_d(0) FK(q_s)^-1); optional optimizer.constraints: base_z [m],
         max_tilt_deg.
  floor  upright on a plane (optimizer.floor: height [m], mount floor|wall|ceiling or
         mount_rpy_deg, region box or polygon [m], yaw_deg); the genes are x, y, yaw and
         q_s is IK at the path start on every branch (the best one is kept). On a PUMA,
         joint 1 turns about the base z axis, so yaw is nearly redundant with q1.

Written files (only when a feasible placement is found; exit 1 and nothing written
otherwise):
  scene      in place by default, or --output PATH (the original is left untouched).
             Only the top-level base: block is replaced (comments and every other byte
             are kept); the previous base: moves into a new history: entry. Free mode
             stores q_start in radians (exact round trip), floor mode pos/quat/branch.
             robot.model / workcell.model are rewritten if the scene moves folder.
  MJCF       <scene stem>.placed.xml next to the written scene: the robot with its base
             body at the optimal pose.
  result     results/<scene name>.json, or --result PATH (--json prints it).

Progress lines (one per generation) go to stderr only on a terminal and without --quiet.
"""

# --- the command -------------------------------------------------------------------------


def _duration(seconds: float) -> str:
    m, s = divmod(round(seconds), 60)
    return f"{m // 60}:{m % 60:02d}:{s:02d}"


class Progress:
    """Prints one line per generation: generation, best, mean, feasible share, ETA.

    Args:
        total: Maximum generations (the ETA assumes the run goes the distance).
        stream: Where to print (stderr).
    """

    def __init__(self, total: int, stream: Any) -> None:
        self.total, self.stream = total, stream

    def __call__(self, st: GenerationStats) -> None:
        done = st.generation + 1
        eta = st.elapsed_s / done * max(self.total - done, 0)
        print(
            f"gen {st.generation:>4}/{self.total - 1}  best {st.best_so_far:.6f}  "
            f"mean {st.mean:.6f}  feasible {100.0 * st.feasible_share:5.1f}%  "
            f"evals {st.evaluations}  ETA {_duration(eta)}",
            file=self.stream,
            flush=True,
        )


def format_summary(res: OptimizationResult, written: list[Path]) -> str:
    """The short final table printed on stdout."""
    ev, ini, cfg = res.best.evaluation, res.initial_best.evaluation, res.config
    st = res.best.stored
    if cfg.method == "multistart":
        budget = f"{res.starts} local searches from the best of the samples"
        first = "best sample"
    else:
        budget = f"population {cfg.population}"
        first = "best of generation 0"
    lines = [
        f"scene       {res.scene.name} ({res.scene.file})",
        f"search      {cfg.method}, {cfg.mode} mode, seed {cfg.seed}, evaluator {res.evaluator}, "
        + budget,
        f"initial     AMMVR {ini.ammvr:.6f}  ({first}"
        + (")" if ini.feasible else ": no feasible candidate)"),
        f"final       AMMVR {ev.ammvr:.6f}  ratio "
        + (f"{res.ratio:.4f}" if np.isfinite(res.ratio) else "-")
        + f"  (best at generation {res.best_generation})",
        f"nodes       {len(ev.nodes)}" + (f"  branch {st.branch}" if st.branch else ""),
        f"deviation   max {ev.max_position_deviation * 1e3:.4f} mm, "
        f"{np.degrees(ev.max_orientation_deviation):.5f} deg (dense)",
        f"base pos    [{', '.join(f'{v:.4f}' for v in st.pos)}] m",
        f"base quat   [{', '.join(f'{v:.6f}' for v in st.quat)}] (w, x, y, z)",
        f"q_start     [{', '.join(f'{v:.3f}' for v in np.degrees(ev.q_start))}] deg",
        f"budget      {res.generations} generations (stop: {res.stop_reason}), "
        f"{res.evaluations} evaluations ({res.candidate_evaluations} candidates), "
        f"{res.wall_time_s:.2f} s",
    ]
    if res.starts:
        lines.append(
            f"agreement   {res.agreeing} of {res.starts} local searches ended within "
            f"{AGREEMENT:.1%} of the best"
        )
    if res.runner_ups:
        lines.append("other basins (best first):")
        for c in res.runner_ups[:3]:
            p = ", ".join(f"{v:.4f}" for v in c.stored.pos)
            share = c.evaluation.ammvr / ev.ammvr if ev.ammvr > 0 else float("nan")
            lines.append(
                f"      AMMVR {c.evaluation.ammvr:.6f} ({share:.1%})  base pos [{p}] m"
                + (f"  branch {c.stored.branch}" if c.stored.branch else "")
            )
    if len(res.candidates) > 1:
        lines.append(
            f"candidates  {len(res.candidates)} placements >= {cfg.min_distance:g} m apart"
        )
        for i, c in enumerate(res.candidates):
            p = ", ".join(f"{v:.4f}" for v in c.stored.pos)
            lines.append(f"  {i + 1:>2}  AMMVR {c.evaluation.ammvr:.6f}  base pos [{p}] m")
    lines.append("wrote       " + ", ".join(str(p) for p in written))
    return "\n".join(lines)


INT_FLAGS = ("population", "generations", "stall", "seed", "top", "samples", "starts")
FLOAT_FLAGS = ("crossover", "mutation", "min_distance")


def overrides(args: argparse.Namespace) -> dict[str, Any]:
    """The optimizer options given on the command line (numbers parsed, one-line errors)."""
    out: dict[str, Any] = {
        "method": args.method,
        "mode": args.mode,
        "elitism": args.elitism,
        "init": args.init,
    }
    for key in INT_FLAGS + FLOAT_FLAGS:
        v = getattr(args, key)
        if v is None:
            continue
        flag = "--" + key.replace("_", "-")
        try:
            out[key] = int(v) if key in INT_FLAGS else float(v)
        except ValueError:
            kind = "an integer" if key in INT_FLAGS else "a number"
            raise UsageError(f"{flag}: {v!r} is not {kind}; fix: e.g. {flag} 10") from None
    return out


def usage_error(exc: OptionError) -> UsageError:
    """An option error, worded for the command line."""
    flag = "--" + exc.option.replace("_", "-")
    if exc.option == "elitism":
        flag = "--no-elitism"
    return UsageError(f"{flag}: {exc.problem}; fix: {exc.fix}")


def infeasible_message(res: OptimizationResult) -> str:
    """The one-line error of a run in which every candidate scored 0."""
    cfg, ev = res.config, res.best.evaluation
    fix = (
        "widen optimizer.floor.region, move the path into reach or raise the budget"
        if cfg.mode == "floor"
        else "loosen optimizer.constraints or the tolerances, or raise the budget"
    )
    return (
        f"{res.scene.file}: no feasible placement in {res.evaluations} evaluations "
        f"({cfg.method}, {cfg.mode} mode, seed {cfg.seed}); the best candidate fails: "
        f"{ev.reason}; fix: {fix}"
    )


def worse_than_current(scene: Scene, res: OptimizationResult) -> str | None:
    """A warning when the scene's current placement scores better than the result."""
    p = scene.placement
    if p.q_start is None and p.pos is None:
        return None
    current = evaluate(scene, dense=False)
    if not current.feasible or current.ammvr <= res.best.evaluation.ammvr:
        return None
    return (
        f"{scene.file}: base: the current placement scores AMMVR {current.ammvr:.6f}, better "
        f"than the {res.best.evaluation.ammvr:.6f} found; it is kept in history: (raise "
        "--population / --generations to do better)"
    )


def validated(scene: Scene, res: OptimizationResult, *, quiet: bool) -> OptimizationResult | None:
    """The result whose best placement passes `placement validate`: the search's best, or
    else the best of the other basins that passes (it then becomes the result's best);
    None, after one line on stderr, when none does (nothing may be written then)."""
    tried = []
    for cand in (res.best, *res.runner_ups):
        report = validate(scene, cand.evaluation)
        if report.passed:
            if cand is not res.best and not quiet:
                print(
                    f"placement: note: the best placement found (AMMVR "
                    f"{res.best.evaluation.ammvr:.6f}) fails `placement validate` "
                    f"({', '.join(tried[0])}); writing the best one that passes, AMMVR "
                    f"{cand.evaluation.ammvr:.6f}",
                    file=sys.stderr,
                )
            return res if cand is res.best else dataclasses.replace(res, best=cand)
        tried.append(report.failed)
    print(
        f"placement: error: {scene.file}: no placement found passes `placement validate` "
        f"(the best fails {', '.join(tried[0])}); nothing written; fix: check the cell and "
        "the limits, or raise the budget",
        file=sys.stderr,
    )
    return None


def cmd_optimize(args: argparse.Namespace) -> int:
    """``placement optimize``: 0 when written, 1 when infeasible (nothing written)."""
    scene = load_scene(args.scene)
    if scene.collisions_disabled:
        print(
            f"placement: warning: {scene.file}: collisions: enabled: false, but the cell "
            f"{scene.workcell.model.name} has collision geometry: the search ignores it "
            "and the placement may hit the cell (`placement validate` will tell)",
            file=sys.stderr,
        )
    opts = overrides(args)
    try:
        cfg = check_options(scene, evaluator=args.evaluator, **opts)
        show = not args.quiet and sys.stderr.isatty()
        total = cfg.generations
        if cfg.method == "multistart":
            genes = 3 if cfg.mode == "floor" else scene.robot.n
            total = multistart_budget(cfg, genes)[2] + 1
        progress = Progress(total, sys.stderr) if show else None
        res = search.optimize(scene, cfg, evaluator=args.evaluator, progress=progress)
    except OptionError as exc:
        raise usage_error(exc) from None
    if not args.quiet:
        for note in res.notes:
            print(f"placement: note: {note}", file=sys.stderr)
    if not res.feasible:
        print(f"placement: error: {infeasible_message(res)}", file=sys.stderr)
        return 1
    res = validated(scene, res, quiet=args.quiet)
    if res is None:
        return 1
    worse = worse_than_current(scene, res)
    if worse:
        print(f"placement: warning: {worse}", file=sys.stderr)
    out = Path(args.output) if args.output else scene.file
    result = Path(args.result) if args.result else Path("results") / f"{scene.name}.json"
    written = write_outputs(scene, res, out, result)
    if args.json:
        print(result.read_text(encoding="utf-8"), end="")
    else:
        print(format_summary(res, written))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``placement optimize`` to the command line."""
    p = sub.add_parser(
        "optimize",
        help="search the base placement with the highest AMMVR and write it back",
        description=HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scene", help="scene YAML file")
    p.add_argument(
        "--output", metavar="PATH", help="write the updated scene here (default: in place)"
    )
    p.add_argument("--result", metavar="PATH", help="result JSON (default results/<name>.json)")
    p.add_argument("--json", action="store_true", help="print the result JSON instead of a table")
    p.add_argument("--quiet", action="store_true", help="no progress lines or notes on stderr")
    p.add_argument("--method", help=f"search: {' | '.join(METHODS)}")
    p.add_argument("--mode", help=f"base mode: {' | '.join(MODES)}")
    p.add_argument(
        "--init",
        help="generation 0: feasible (redraw infeasible members; default) | random (the paper's)",
    )
    for key, what in (
        ("samples", "uniform samples that seed the local searches (multistart)"),
        ("starts", "distinct best samples refined by local CMA-ES (multistart)"),
        ("population", "members per generation (ga, de)"),
        ("generations", "maximum generations, generation 0 included (ga, de)"),
        ("crossover", "crossover probability p_c (ga)"),
        ("mutation", "mutation probability p_m per gene (ga)"),
        ("stall", "stop after this many generations without improvement (ga, de)"),
        ("seed", "random seed (same seed, same result)"),
        ("top", "number of distinct placements to report"),
        ("min_distance", "least distance between their base positions [m]"),
    ):
        p.add_argument("--" + key.replace("_", "-"), dest=key, metavar="X", help=what)
    p.add_argument(
        "--evaluator",
        default="batched",
        help=f"fitness evaluator: {' | '.join(EVALUATORS)} (default batched; the serial "
        "reference scores arms without a closed-form IK)",
    )
    p.add_argument(
        "--no-elitism",
        dest="elitism",
        action="store_const",
        const=False,
        default=None,
        help="the paper's simple GA without elitism",
    )
    p.set_defaults(func=cmd_optimize)
