"""``placement evaluate``: the AMMVR, the checks and the nodes of a scene's placement."""

from __future__ import annotations

import argparse
import contextlib
import json
from typing import Any

import numpy as np

from placement.errors import NoTrajectoryError, UsageError
from placement.fitness.cycle_time import CycleTime, cell_cycle_time
from placement.fitness.evaluation import Evaluation, evaluate
from placement.fitness.time_optimal import (
    TimeOptimalSpeed,
    placements_of,
    resolve,
    timed_cycle_times,
)
from placement.geometry.pose import Pose
from placement.scene.scene import Scene, load_scene
from placement.search.tolerance import DEFAULT as DEFAULT_ROBUST
from placement.search.tolerance import Robustness, assess, kind_of


def _q_start(text: str | None, scene: Scene, degrees: bool) -> np.ndarray | None:
    if text is None:
        return None
    try:
        q = np.array([float(x) for x in text.replace(",", " ").split()])
    except ValueError:
        raise UsageError(
            f"--q-start: {text!r} is not a list of numbers; fix: e.g. "
            "--q-start '10 -20 30 0 45 0' (degrees)"
        ) from None
    if not np.all(np.isfinite(q)):
        raise UsageError(f"--q-start: {text!r} holds a non-finite value; fix: give 6 numbers")
    if q.shape != (scene.robot.n,):
        raise UsageError(f"--q-start: {len(q)} values given, the arm has {scene.robot.n} joints")
    return np.radians(q) if degrees else q


def cycle_line(ct: CycleTime) -> str:
    """One line: the fastest constant speed and trapezoid the spline allows."""
    c, t = ct.constant_limit, ct.trapezoid_limit
    accel = f"a {ct.trapezoid_accel:.4g} m/s^2, " if ct.accel_limited else ""
    return (
        f"cycle      constant {ct.constant_speed * 1e3:.4g} mm/s -> {ct.constant_time:.3f} s "
        f"(joint {c.joint + 1} {c.check}); trapezoid {ct.trapezoid_speed * 1e3:.4g} mm/s, "
        f"{accel}-> {ct.trapezoid_time:.3f} s (joint {t.joint + 1} {t.check})"
        + ("" if ct.time_optimal_time is None else f"; time-optimal {ct.time_optimal_time:.3f} s")
    )


def _duration(scene: Scene) -> str:
    """The speed law's traversal time, or what a time_optimal law without a placement is."""
    law = scene.speed_law
    if isinstance(law, TimeOptimalSpeed) and not law.resolved:
        return "duration: time-optimal (not timed: no feasible placement or no traversal)"
    return f"duration {law.duration(scene.path.length):.3f} s"


def format_evaluation(scene: Scene, ev: Evaluation) -> str:
    deg = np.degrees
    lines = [
        f"scene      {scene.name} ({scene.file})",
        f"robot      {scene.robot.model_path.name}  site={scene.robot.site}  ik={scene.ik}",
        f"path       length {scene.path.length:.4f} m, " + _duration(scene),
        f"tolerance  {scene.tolerance.position * 1e3:g} mm, "
        f"{deg(scene.tolerance.orientation):g} deg",
        f"q_start    [{', '.join(f'{x:.3f}' for x in deg(ev.q_start))}] deg"
        + (f"  branch {ev.branch}" if ev.branch else ""),
        f"base pos   [{', '.join(f'{x:.4f}' for x in ev.base_pos)}] m",
        f"base quat  [{', '.join(f'{x:.6f}' for x in ev.base_quat)}] (w, x, y, z)",
    ]
    if not ev.feasible:
        lines.append(f"INFEASIBLE ({ev.failure.check}): {ev.reason}")
        return "\n".join(lines)
    lines += [
        f"feasible   yes, {len(ev.nodes)} nodes",
        cycle_line(timed_cycle_times(scene, ev)[0]),
        f"AMMVR      {ev.ammvr:.6f}   (nodes and check points; the paper's node value "
        f"{ev.node_ammvr:.6f}, the dense minimum MVR along the spline {ev.dense_min_mvr:.6f})",
        f"deviation  max {ev.max_position_deviation * 1e3:.4f} mm, "
        f"{deg(ev.max_orientation_deviation):.5f} deg (dense)",
        "",
        f"{'node':>4} {'s [m]':>8} {'MVR':>9} {'manip':>9} {'cond':>8} {'max|qdot|/lim':>13}  "
        "q [deg]",
    ]
    for i, n in enumerate(ev.nodes):
        frac = np.max(np.abs(n.qdot) / scene.robot.speed_limits)
        lines.append(
            f"{i:>4} {n.s:>8.4f} {n.mvr:>9.5f} {n.manipulability:>9.4f} "
            f"{n.condition:>8.2f} {frac:>13.3f}  " + " ".join(f"{x:7.2f}" for x in deg(n.q))
        )
    return "\n".join(lines)


def cmd_evaluate(args: argparse.Namespace) -> int:
    scene = load_scene(args.scene)
    q = _q_start(args.q_start, scene, degrees=not args.radians)
    if q is None:
        scene.require_placement("evaluate", "--q-start")
    ev = evaluate(scene, q)
    if ev.feasible:  # a time_optimal speed law is timed for this placement
        with contextlib.suppress(NoTrajectoryError):  # none within the limits: it says so
            scene = resolve(scene, placements_of(scene, ev))
    robust = robustness_of(scene, ev) if ev.feasible else None
    if args.json:
        extra: dict[str, Any] = {"robustness": robust.to_dict() if robust else None}
        if ev.feasible:
            times = timed_cycle_times(scene, ev)
            extra["cycle_time"] = {
                "paths": [t.to_dict() for t in times],
                "cell": cell_cycle_time(times).to_dict(),
            }
        print(json.dumps({"scene": scene.name, **ev.to_dict(), **extra}, indent=2))
    elif ev.paths:  # several paths from one base: a block per path, then the cell
        blocks = [
            f"== path {k}: {p.label}\n{format_evaluation(p, e)}"
            for k, (p, e) in enumerate(zip(scene.paths, ev.paths, strict=True), 1)
        ]
        total = cell_cycle_time(timed_cycle_times(scene, ev)) if ev.feasible else None
        verdict = (
            f"cell       AMMVR {ev.ammvr:.6f} (the smallest of "
            + ", ".join(f"{e.ammvr:.6f}" for e in ev.paths)
            + f"); paths at the fastest trapezoids {total.trapezoid_time:.2f} s"
            + f", time-optimal {total.time_optimal_time:.2f} s"
            + " (the moves between them not counted)"
            if total is not None
            else f"cell       INFEASIBLE: {ev.reason}"
        )
        print("\n\n".join([*blocks, verdict]))
    else:
        print(format_evaluation(scene, ev))
    if robust is not None and not args.json:
        print(f"robustness {robust.summary()}")
    return 0 if ev.feasible else 1


def robustness_of(scene: Scene, ev: Evaluation) -> Robustness:
    """The installation error the placement survives (:func:`placement.search.tolerance.assess`),
    over the scene's ``optimizer.robust`` tolerance (the default one when none)."""
    return robustness_at(scene, Pose.from_quat(ev.base_pos, ev.base_quat), ev.q_start)


def robustness_at(scene: Scene, base: Pose, q_start: np.ndarray) -> Robustness:
    """:func:`robustness_of` for a base pose and start configuration [rad] (validate)."""
    cfg = scene.optimizer
    tol = cfg.robust_tolerance or DEFAULT_ROBUST
    return assess(scene, base, q_start, kind_of(cfg.mode), tol, seed=cfg.seed)


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``evaluate`` to the ``placement`` command line."""
    p = sub.add_parser("evaluate", help="score the scene's placement (AMMVR, checks, nodes)")
    p.add_argument("scene", help="scene YAML file")
    p.add_argument("--q-start", help="start configuration q_s, 6 numbers [deg]")
    p.add_argument("--radians", action="store_true", help="--q-start is in radians")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=cmd_evaluate)
