"""``placement optimize``: search, validate, then write back.

``placement optimize SCENE`` runs the library's workflow
(:func:`placement.workflow.solve.solve`: the search with the scene's settings and the
flags, `placement validate` on the best placement, the best placement of another basin
that passes when the best fails) and writes the scene, the placed MJCF and the result file
(:mod:`placement.scene.writeback`, which documents them); this module only prints and
writes. An infeasible run (every candidate scored 0) prints one line and exits 1; a run
whose placements all fail validation prints what binds, where, and what to change (the
diagnosis, :mod:`placement.workflow.diagnosis`) with the best placement found, writes
nothing and exits 1.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np

from placement.api import check_options
from placement.cli.outputs import check_optimize_outputs, default_result
from placement.cli.progress import Progress, estimate_search
from placement.errors import OptionError, UsageError
from placement.fitness.evaluators import EVALUATORS
from placement.scene.digest import scene_digest
from placement.scene.joint_margin import format_margin, smallest_margin
from placement.scene.scene import Scene, load_scene
from placement.scene.writeback import write_outputs
from placement.search.base_modes import MODES
from placement.search.config import METHODS, multistart_budget
from placement.search.engine import GenerationStats
from placement.search.optimize import SearchInterrupted
from placement.search.result import AGREEMENT, Candidate, OptimizationResult
from placement.workflow.diagnosis import problem_junctions
from placement.workflow.solve import RELAXED_LABEL, Verdict, solve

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

Validation: the best placement is replayed as `placement validate` does; when it fails,
the best placements of the other basins are tried in order and the first that passes is
written (the summary says which and why). When none passes, nothing is written (exit 1)
and the output says what binds, where on the path, and what to change: a longer
speed.duration (the fastest the best placement's spline allows within the joint limits),
or, where the path's orientation rate jumps (a tangent tool where a line meets an arc),
a blend at that junction, e.g. orientation: {type: tangent, blend_mm: 20}.

Written files (only when a feasible placement that passes validation is found; every
path is checked before the search starts, exit 2 when one cannot be written):
  scene      in place by default, or --output PATH (the original is left untouched).
             Only the top-level base: block is replaced (comments and every other byte
             are kept); the previous base: moves into a new history: entry. Free mode
             stores q_start in radians (exact round trip), floor mode pos/quat/branch.
             robot.model / workcell.model are rewritten if the scene moves folder.
             In place, a placement worse than the stored one (re-scored at write time;
             values within 1e-9 relative are equal) is not written: one line naming
             both values, exit 1, nothing written; --replace writes it anyway.
  MJCF       <scene stem>.placed.xml next to the written scene: the whole answer (the
             cell, the robot at its base, the path drawn, a start keyframe at q_start).
  result     results/<output stem>.json (the written scene's stem), or --result PATH
             (--json prints it); it names the scene relative to itself (and absolutely)
             with the digest of its problem.
  Refused before the search (exit 2): an output that names an input (the scene, unless
  in place; its robot or cell model) or another output; a read-only file, unless
  --force (the file's mode is kept). A symbolic link is written through to its target.

Concurrent runs on one scene: the write-back holds a lock file (.<scene>.lock, next to
it) and starts from the file as it is then, so a placement another run wrote meanwhile
moves into history: (or, if better, is kept: exit 1); an edit of the scene's problem
during the run, or a change of the file between read and rename by a program that takes
no lock, writes nothing (exit 1).

Progress (a bar) goes to stderr on a terminal; elsewhere at most a line every 10 s;
--quiet turns it off. Ctrl-C prints the best placement scored so far, writes nothing and
exits 130. Exit codes: 0 written, 1 nothing written (see above, or infeasible), 2 a
mistake in the scene, the flags or an output path.
"""

# --- the command -------------------------------------------------------------------------


def progress_status(st: GenerationStats) -> str:
    """The status text of a generation on the progress bar."""
    return (
        f"best {st.best_so_far:.6f}  mean {st.mean:.6f}  feasible "
        f"{100.0 * st.feasible_share:5.1f}%  evals {st.evaluations}"
    )


def deviation_line(position: float, orientation: float) -> str:
    """The summary's dense deviation line ('-' for a figure not evaluated)."""
    p = f"{position * 1e3:.4f} mm" if np.isfinite(position) else "- mm"
    o = f"{np.degrees(orientation):.5f} deg" if np.isfinite(orientation) else "- deg"
    return f"deviation   max {p}, {o} (dense)"


def _objective_lines(res: OptimizationResult) -> list[str]:
    """With objective cycle_time: the answer's time and AMMVR, and the AMMVR-optimal
    base's, so that the trade-off shows."""
    o = res.objective
    if not o:
        return []
    a = o["ammvr_optimal"]
    return [
        f"objective   cycle_time: time-optimal traversal {o['time_optimal_time']:.3f} s, "
        f"AMMVR {o['ammvr']:.6f} ({o['timed']} placements timed, {o['wall_time_s']:.1f} s)",
        f"            the AMMVR-optimal base: {a['time_optimal_time']:.3f} s, AMMVR "
        f"{a['ammvr']:.6f}, base pos [{', '.join(f'{v:.4f}' for v in a['pos'])}] m",
    ]


def _asked_margin(scene: Any) -> float:
    """The scene's ``checks.joint_margin`` [rad] (0: the paper's)."""
    full = getattr(scene, "full_robot", None)
    return 0.0 if full is None else float(np.max(scene.robot.lower - full.lower))


def format_summary(res: OptimizationResult, written: list[Path]) -> str:
    """The short final table printed on stdout."""
    ev, ini, cfg = res.best.evaluation, res.initial_best.evaluation, res.config
    st = res.best.stored
    if cfg.method == "multistart":
        budget = f"{res.samples} samples, {res.starts} local searches from the best of them"
        first = "best sample"
        asked = ""
    else:
        budget = f"population {res.population}"
        if res.population != cfg.population:
            budget += f" ({cfg.population} asked)"
        first = "best of generation 0"
        asked = f" of {cfg.generations}"
    lines = [
        f"scene       {res.scene.name} ({res.scene.file})",
        f"search      {cfg.method}, {cfg.mode} mode, seed {cfg.seed}, evaluator {res.evaluator}, "
        + budget,
        f"initial     AMMVR {ini.ammvr:.6f}  ({first}"
        + (")" if ini.feasible else ": no feasible candidate)"),
        f"final       AMMVR {ev.ammvr:.6f}  ratio "
        + (f"{res.ratio:.4f}" if np.isfinite(res.ratio) else "-")
        + f"  (best at generation {res.best_generation})",
        f"            over the nodes and check points; the paper's node value {ev.node_ammvr:.6f}, "
        f"the dense minimum {ev.dense_min_mvr:.6f}",
        *(res.robustness.summary_lines() if res.robustness is not None else []),
        f"nodes       {len(ev.nodes)}" + (f"  branch {st.branch}" if st.branch else ""),
        deviation_line(ev.max_position_deviation, ev.max_orientation_deviation),
        f"base pos    [{', '.join(f'{v:.4f}' for v in st.pos)}] m",
        f"base quat   [{', '.join(f'{v:.6f}' for v in st.quat)}] (w, x, y, z)",
        *_floor_line(st.pos, st.quat),
        f"q_start     [{', '.join(f'{v:.3f}' for v in np.degrees(ev.q_start))}] deg",
        *(
            [
                "tool axis   ["
                + "; ".join(", ".join(f"{v:.3f}" for v in np.degrees(p)) for p in st.axis_offset)
                + "] deg about the free tool z axis (base.axis_offset: knots along s)"
            ]
            if st.axis_offset is not None
            else []
        ),
        format_margin(smallest_margin(res.scene, ev), _asked_margin(res.scene)),
        *_objective_lines(res),
        f"budget      {res.generations}{asked} generations run (stop: {res.stop_reason}), "
        f"{res.evaluations} evaluations ({res.candidate_evaluations} candidates), "
        f"{res.wall_time_s:.2f} s",
    ]
    if isinstance(res.validation, Verdict):
        lines.append(f"validated   {res.validation.summary()}")
        note = res.validation.note()
        if note:
            lines.append(f"            {note}")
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


def _floor_line(pos: np.ndarray, quat: np.ndarray) -> list[str]:
    """``base x, y, z [m], yaw [deg]`` for an upright (floor) base, else nothing."""
    from placement.export.frames import BaseFrame

    yaw = BaseFrame.from_pos_quat(pos, quat).floor_yaw_deg
    if yaw is None:
        return []
    x, y, z = (float(v) for v in pos)
    return [f"floor base  x {x:.4f}, y {y:.4f}, z {z:.4f} m, yaw {yaw:.3f} deg"]


INT_FLAGS = ("population", "generations", "stall", "seed", "top", "samples", "starts")
FLOAT_FLAGS = ("crossover", "mutation", "min_distance")


def overrides(args: argparse.Namespace) -> dict[str, Any]:
    """The optimizer options given on the command line (numbers parsed, one-line errors)."""
    out: dict[str, Any] = {
        "method": args.method,
        "mode": args.mode,
        "elitism": args.elitism,
        "init": args.init,
        "objective": args.objective,
        "robust": robust_flag(args.robust),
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


def robust_flag(text: str | None) -> Any:
    """``--robust``: 'none', 'auto' or 'MM,DEG[,PART_MM]' (position [mm], yaw [deg], the
    part's offset on its fixture [mm]); None: unset."""
    if text is None or text in ("none", "auto"):
        return text
    try:
        values = [float(v) for v in text.split(",")]
        if len(values) not in (2, 3):
            raise ValueError
    except ValueError:
        raise UsageError(
            f"--robust: {text!r} is not none, auto or MM,DEG[,PART_MM]; fix: e.g. --robust "
            "5,0.5 or --robust 5,0.5,1"
        ) from None
    keys = ("position_mm", "yaw_deg", "path_tolerance_mm")
    return dict(zip(keys, values, strict=False))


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


def placement_lines(cand: Candidate) -> list[str]:
    """A placement in three lines: AMMVR, base pose, q_start (and branch)."""
    ev, st = cand.evaluation, cand.stored
    pos = ", ".join(f"{v:.4f}" for v in st.pos)
    quat = ", ".join(f"{v:.6f}" for v in st.quat)
    q = ", ".join(f"{v:.3f}" for v in np.degrees(ev.q_start))
    return [
        f"AMMVR {ev.ammvr:.6f}" + (f", branch {st.branch}" if st.branch else ""),
        f"base pos [{pos}] m, quat [{quat}] (w, x, y, z)",
        f"q_start [{q}] deg",
    ]


def refused_lines(scene: Scene, res: OptimizationResult) -> list[str]:
    """What a run prints when no placement passes validation: the error, the diagnosis
    (what binds, where, what to change) and the best placement under the search's checks."""
    verdict = res.validation
    assert isinstance(verdict, Verdict)
    tried = len(verdict.attempts)
    head = (
        f"placement: error: {scene.file}: no placement found passes `placement validate` "
        f"(the best fails {', '.join(verdict.attempts[0].failed)}"
        + (f"; {tried - 1} other basins fail too" if tried > 1 else "")
        + "); nothing written"
    )
    out = [head]
    if verdict.diagnosis is not None:
        out += [f"placement: {line}" for line in verdict.diagnosis.lines()]
    if verdict.attempts[0].label == RELAXED_LABEL:
        out.append(
            "placement: the best placement under the other checks (joint speed, acceleration "
            "and torque limits off):"
        )
    else:
        out.append("placement: the best placement found (it passes the search's checks):")
    out += [f"placement:   {line}" for line in placement_lines(res.best)]
    return out


def interrupted_lines(exc: SearchInterrupted) -> list[str]:
    """What an interrupted run prints: the best placement scored so far (one or two lines)."""
    head = f"placement: interrupted after {exc.evaluations} evaluations ({exc.elapsed_s:.1f} s)"
    best = exc.best
    if best is None or not best.evaluation.feasible:
        return [f"{head}, before any feasible placement was found; nothing written"]
    ev, st = best.evaluation, best.stored
    pos = ", ".join(f"{v:.4f}" for v in st.pos)
    quat = ", ".join(f"{v:.6f}" for v in st.quat)
    q = ", ".join(f"{v:.3f}" for v in np.degrees(ev.q_start))
    return [
        f"{head}; best so far: AMMVR {ev.ammvr:.6f} (not validated); nothing written",
        f"placement: best so far: base pos [{pos}] m, quat [{quat}], q_start [{q}] deg"
        + (f", branch {st.branch}" if st.branch else ""),
    ]


def check_outputs(scene: Scene, out: Path, result: Path, *, force: bool = False) -> None:
    """The scene, placed MJCF and result paths can be written (before the search): none
    names an input or another output, none is read-only unless ``force``
    (:func:`placement.cli.outputs.check_optimize_outputs`)."""
    check_optimize_outputs(scene, out, result, force=force)


def cmd_optimize(args: argparse.Namespace) -> int:
    """``placement optimize``: 0 when written, 1 when nothing was written (infeasible, no
    placement passes validation, a better stored placement kept, the scene changed),
    130 when interrupted."""
    scene = load_scene(args.scene)
    out = Path(args.output) if args.output else scene.file
    result = Path(args.result) if args.result else default_result(out)
    check_outputs(scene, out, result, force=args.force)
    digest = scene_digest(scene)  # the problem as the search sees it
    for note in scene.robot.notes:  # what the robot file needed to compile (inertias)
        print(f"placement: note: {note}", file=sys.stderr)
    if scene.collisions_disabled:
        print(
            f"placement: warning: {scene.file}: collisions: enabled: false, but the cell "
            f"{scene.workcell.model.name} has collision geometry: the search ignores it "
            "and the placement may hit the cell (`placement validate` will tell)",
            file=sys.stderr,
        )
    if not args.quiet:
        for j in problem_junctions(scene):  # told before a long search, not only after
            print(f"placement: warning: {scene.file}: {j.message()}", file=sys.stderr)
    opts = overrides(args)
    try:
        cfg = check_options(scene, evaluator=args.evaluator, **opts)
        total = cfg.generations
        if cfg.method == "multistart":
            genes = 3 if cfg.mode == "floor" else scene.robot.n
            total = multistart_budget(cfg, genes)[2] + 1
        est = estimate_search(scene, cfg, args.evaluator, quiet=args.quiet, yes=args.yes)
        seconds = est.seconds if est is not None else None
        with Progress(total, "gen", quiet=args.quiet, estimate=seconds) as bar:

            def progress(st: GenerationStats) -> None:
                bar.update(st.generation + 1, progress_status(st))

            res = solve(scene, cfg, evaluator=args.evaluator, progress=progress)
    except OptionError as exc:
        raise usage_error(exc) from None
    except SearchInterrupted as exc:
        for line in interrupted_lines(exc):
            print(line, file=sys.stderr)
        return 130
    if not args.quiet:
        for note in res.notes:
            print(f"placement: note: {note}", file=sys.stderr)
    if not res.feasible:
        print(f"placement: error: {infeasible_message(res)}", file=sys.stderr)
        return 1
    verdict = res.validation
    assert isinstance(verdict, Verdict)
    if not verdict.passed:
        for line in refused_lines(scene, res):
            print(line, file=sys.stderr)
        return 1
    note = verdict.note()
    if note and not args.quiet:
        print(f"placement: note: {note}", file=sys.stderr)
    done = write_outputs(
        scene, res, out, result, replace=args.replace, force=args.force, digest=digest
    )
    if done.refused:
        print(f"placement: {done.message}", file=sys.stderr)
        return 1
    if done.note:
        print(f"placement: warning: {done.note}", file=sys.stderr)
    if args.json:
        print(result.read_text(encoding="utf-8"), end="")
    else:
        print(format_summary(res, done.files))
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
    p.add_argument(
        "--result", metavar="PATH", help="result JSON (default results/<output stem>.json)"
    )
    p.add_argument("--json", action="store_true", help="print the result JSON instead of a table")
    p.add_argument(
        "--replace",
        action="store_true",
        help="in place: write the placement found even if the stored one scores better",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="replace read-only output files (their mode is kept)",
    )
    p.add_argument(
        "--yes",
        action="store_true",
        help="run a search estimated beyond an hour (the estimate is printed first)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress or notes on stderr")
    p.add_argument("--method", help=f"search: {' | '.join(METHODS)}")
    p.add_argument("--mode", help=f"base mode: {' | '.join(MODES)}")
    p.add_argument(
        "--objective",
        help="ammvr (the paper's, default) | cycle_time (the shortest time-optimal traversal)",
    )
    p.add_argument(
        "--robust",
        help="installation tolerance the search survives: MM,DEG[,PART_MM] (e.g. 5,0.5, or "
        "5,0.5,1 with 1 mm of part offset on its fixture), none (the nominal search) or auto "
        "(the default: 5,0.5 in floor mode, none in free mode)",
    )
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
