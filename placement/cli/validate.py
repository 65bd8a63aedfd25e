"""The ``placement validate`` subcommand.

::

    placement validate SCENE.yaml|RESULT.json [--json] [--dt 0.001] [--tracking-tolerance MM]

Replays the placement's spline trajectory (a scene's own placement, or a result file's
``q_start``, ``base`` and ``nodes``, its ``scene`` field naming the scene relative to the
result file; a result whose scene's problem changed since is refused, exit 2, unless
``--force``) and prints one line per check with pass/fail and figures
(:func:`placement.sim.validate.format_report`), or with ``--json`` the report in SI units.
Exit code 0 when every check passes, 1 when one fails (or the placement has no trajectory
at all), 2 on a usage mistake.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np


def _usage(message: str) -> Exception:
    from placement.errors import UsageError

    return UsageError(message)


def _check_options(args: argparse.Namespace) -> None:
    from placement.sim.validate import MAX_DT

    if not math.isfinite(args.dt) or not 0.0 < args.dt <= MAX_DT:
        raise _usage(f"--dt: {args.dt:g}; fix: give a time step in (0, {MAX_DT:g}] s, e.g. 0.001")
    tol = args.tracking_tolerance
    if tol is not None and (not math.isfinite(tol) or tol <= 0.0):
        raise _usage(f"--tracking-tolerance: {tol:g}; fix: give a positive TCP error in mm, e.g. 1")


def _load(path_text: str, force: bool = False) -> tuple[Any, Any, str | None]:
    """The scene, the placement of each of its paths (``Placed``) and a note, from a scene
    or a result file (its scene found and checked for changes, as render reads it).

    Returns None for the placements when the scene's placement has no trajectory; the
    note then says why.
    """
    from placement.cli.sources import SCENE_SUFFIXES, load_source, source_placements
    from placement.errors import NoTrajectoryError
    from placement.scene.scene import load_scene
    from placement.sim.validate import scene_placements

    if Path(path_text).suffix.lower() in SCENE_SUFFIXES:
        scene = load_scene(path_text)
        for robot_note in scene.robot.notes:  # what the robot file needed to compile
            print(f"placement: note: {robot_note}", file=sys.stderr)
        try:
            placements, note = scene_placements(scene)
        except NoTrajectoryError as exc:
            return scene, None, str(exc)
        except ValueError as exc:
            raise _usage(str(exc)) from None
        return scene, placements, note
    source, scene = load_source(path_text, "validate", force=force)
    return scene, source_placements(source, scene), None


def _time_optimal(scene: Any, placements: list[Any]) -> tuple[Any, Any]:
    """The scene with a ``time_optimal`` speed law timed for its placements (the replay
    follows that profile), and a function that adds every path's time-optimal traversal
    time to a report's ``cycle_time`` (:mod:`placement.fitness.time_optimal`)."""
    import dataclasses

    from placement.errors import NoTrajectoryError
    from placement.fitness.time_optimal import resolve, traversal

    resolved = resolve(scene, placements)  # NoTrajectoryError: no traversal of its law
    times = []
    for p, x in zip(scene.paths, placements, strict=True):
        try:
            times.append(traversal(p, x).time)
        except NoTrajectoryError:
            times.append(None)  # not within the limits at all: the checks will say which

    def one(r: Any, t: float) -> Any:
        if r.cycle_time is None:
            return r
        return dataclasses.replace(
            r, cycle_time=dataclasses.replace(r.cycle_time, time_optimal_time=t)
        )

    def add(report: Any) -> Any:
        if hasattr(report, "reports"):  # a cell
            reports = tuple(one(r, t) for r, t in zip(report.reports, times, strict=True))
            return dataclasses.replace(report, reports=reports)
        return one(report, times[0])

    return resolved, add


def cmd_validate(args: argparse.Namespace) -> int:
    """``placement validate``: replay and check a placement (every path of a multi-path
    scene, and the moves between); exit 1 when a check fails."""
    from placement.sim.validate import format_cell_report, format_report, validate, validate_cell

    _check_options(args)
    scene, placements, note = _load(args.source, args.force)
    robust = None  # the installation tolerance the placement survives (issue 22)
    if placements is not None and getattr(args, "robustness", True):
        from placement.cli.evaluate import robustness_at

        robust = robustness_at(scene, placements[0].base, np.asarray(placements[0].q_start))
    if placements is None:
        if args.json:
            print(json.dumps({"source": args.source, "passed": False, "error": note}, indent=2))
        else:
            print(f"FAIL: {note}")
        return 1
    from placement.errors import NoTrajectoryError
    from placement.scene.joint_margin import true_limits

    try:
        scene, report_times = _time_optimal(true_limits(scene), placements)
    except NoTrajectoryError as exc:  # a time_optimal law with no traversal to replay
        if args.json:
            print(json.dumps({"source": args.source, "passed": False, "error": str(exc)}))
        else:
            print(f"FAIL: {exc}")
        return 1
    tracking = None if args.tracking_tolerance is None else args.tracking_tolerance * 1e-3
    placed = placements[0]
    try:
        if scene.other_paths:
            report = validate_cell(scene, placements, dt=args.dt, tracking_tolerance=tracking)
        else:
            report = validate(
                scene, placed.q_start, placed.base, placed.nodes, dt=args.dt,
                tracking_tolerance=tracking,
            )  # fmt: skip
    except (TypeError, ValueError) as exc:
        raise _usage(f"{args.source}: {exc}") from None
    report = report_times(report)
    if args.json:
        out: dict[str, Any] = {"source": args.source, "note": note}
        if not scene.other_paths:
            out["placement"] = {
                "q_start": np.asarray(placed.q_start).tolist(),
                "base": {"pos": placed.base.pos.tolist(), "quat": placed.base.quat.tolist()},
                "node_count": len(placed.nodes),
            }
        out["robustness"] = robust.to_dict() if robust is not None else None
        print(json.dumps({**out, **report.to_dict()}, indent=2, allow_nan=False))
    else:
        cts = [r.cycle_time for r in getattr(report, "reports", (report,))]
        if all(c is not None and c.time_optimal_time is not None for c in cts):
            law = type(scene.speed_law).__name__  # first: the report ends with its verdict
            print(
                "time-optimal traversal (toppra: joint speeds, accelerations, torques) "
                + " + ".join(f"{c.time_optimal_time:.3f}" for c in cts)
                + f" s; replayed under {law}"
            )
        if robust is not None:  # before the report, which ends with its verdict
            print(f"robustness {robust.summary()}")
        print(format_cell_report(report) if scene.other_paths else format_report(report))
        if note:
            print(f"note: {note}")
    return 0 if report.passed else 1


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``validate`` to the ``placement`` command line."""
    p = sub.add_parser(
        "validate",
        help="replay a placement in MuJoCo: deviation, limits, collisions, torques, servos",
        description="Replays the spline trajectory of a scene's placement (or a result file) "
        "at a fine time step and checks it: TCP deviation, joint limits, speeds and "
        "accelerations, collisions with the workcell, inverse-dynamics torques, and "
        "closed-loop tracking by a computed-torque controller under mj_step. Exit code 1 "
        "when a check fails. See docs/validation.md.",
    )
    p.add_argument("source", metavar="SCENE|RESULT", help="scene YAML or result JSON")
    p.add_argument("--json", action="store_true", help="machine-readable report (SI units)")
    p.add_argument(
        "--no-robustness",
        dest="robustness",
        action="store_false",
        help="skip the installation tolerance the placement survives (a few seconds to "
        "minutes: an adversarial search over the optimizer.robust tolerance)",
    )
    p.add_argument(
        "--dt", type=float, default=0.001, help="replay time step [s] (default 0.001, max 0.01)"
    )
    p.add_argument(
        "--tracking-tolerance",
        type=float,
        metavar="MM",
        help="closed-loop TCP position tolerance [mm] (default 10x the scene's, at least 1 mm)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="use a result even though its scene changed since (a warning instead of exit 2)",
    )
    p.set_defaults(func=cmd_validate)
