"""``placement view``: the placed MJCF in MuJoCo's viewer, playing the trajectory.

::

    placement view RESULT.json [--speed 1.0] [--force]
    placement view SCENE.yaml ...            # the scene's own placement

Opens ``<scene stem>.placed.xml`` (beside the scene the result names, see
:mod:`placement.scene.placed_mjcf`: the cell, the robot at its base, the path drawn, the
``start`` key) in MuJoCo's passive viewer and plays the joint-space spline of the
placement under the scene's speed law, in a loop (a pause at each end), until the window
is closed. When that file is missing or holds another placement (the scene was optimized
again since the result), the same model is built in memory from the placement shown.

A viewer needs a display: without one (neither ``DISPLAY`` nor ``WAYLAND_DISPLAY`` set)
the command says in one line how to get one and exits 2, before reading anything heavy.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from placement.errors import RenderError

PAUSE = 1.0
"""Seconds the viewer holds each end of the trajectory before playing it again."""
FRAME = 1.0 / 60.0
"""Seconds between viewer updates."""


def has_display(env: Mapping[str, str] | None = None, platform: str | None = None) -> bool:
    """Whether a window can open: an X11 (``DISPLAY``) or Wayland display is set (macOS
    and Windows always have their window system)."""
    env = os.environ if env is None else env
    platform = sys.platform if platform is None else platform
    if platform == "darwin" or platform.startswith("win"):
        return True
    return bool(env.get("DISPLAY") or env.get("WAYLAND_DISPLAY"))


def _placed_file_of(source: str) -> Path | None:
    """The placed MJCF a source names, found cheaply (no scene loaded), or None."""
    from placement.scene.placed_mjcf import placed_mjcf_path
    from placement.scene.result import load_result, result_scene_file

    path = Path(source)
    try:
        if path.suffix.lower() in (".yaml", ".yml"):
            return placed_mjcf_path(path)
        return placed_mjcf_path(result_scene_file(path, load_result(path)))
    except Exception:  # the full load reports a bad source; this only words the hint
        return None


def no_display_message(source: str) -> str:
    """The one line that says how to get a display (and names the file to open later)."""
    placed = _placed_file_of(source)
    later = f"; or open {placed} later with `python -m mujoco.viewer --mjcf {placed}`"
    return (
        "no display for MuJoCo's viewer (DISPLAY and WAYLAND_DISPLAY are unset); fix: run "
        "it in a desktop session, over `ssh -X` / `ssh -Y`, or under a virtual display "
        f"(`xvfb-run -a placement view {source}`)" + (later if placed is not None else "")
    )


def view_model(scene: Any, placed: Any, base_pos: Any, base_quat: Any) -> tuple[Any, str]:
    """The model to show: the placed MJCF beside the scene when it holds this placement,
    else the same model built in memory. Returns it and where it came from.

    Args:
        scene: The scene.
        placed: The placement of the first path (``q_start``, ``nodes`` with ``s``, ``q``).
        base_pos: The base position [m].
        base_quat: The base orientation (w, x, y, z).
    """
    import mujoco

    from placement.scene.placed_mjcf import check_placed_mjcf, placed_mjcf, placed_mjcf_path
    from placement.search.base_modes import Stored

    stored = Stored(base_pos, base_quat, placed.q_start, None)
    file = placed_mjcf_path(scene.file)
    if file.is_file():
        try:
            check_placed_mjcf(file, scene, stored, placed)
            return mujoco.MjModel.from_xml_path(str(file)), str(file)
        except Exception:  # another placement, or an older writer's file
            pass
    xml = placed_mjcf(scene, stored, None, placed)  # absolute asset paths
    return mujoco.MjModel.from_xml_string(xml), f"{scene.name} (built in memory: {file} " + (
        "holds another placement)" if file.is_file() else "is missing)"
    )


def play(
    model: Any,
    joint_names: list[str],
    trajectory: Any,
    speed: float,
    viewer: Any,
    clock: Callable[[], float] = time.perf_counter,
    sleep: Callable[[float], None] = time.sleep,
) -> int:
    """Plays ``trajectory`` (``at_time``, ``duration``) on the arm's joints in a passive
    viewer until it is closed; returns the number of frames shown.

    Args:
        model: The placed model (its ``start`` key is loaded first).
        joint_names: The arm's joints in ``model``.
        trajectory: A :class:`~placement.fitness.trajectory.SplineTrajectory` or
            :class:`~placement.fitness.trajectory.CellTrajectory`.
        speed: Playback rate (1: real time).
        viewer: ``mujoco.viewer`` (its ``launch_passive``).
        clock: Seconds, monotonic (the playback time).
        sleep: Waits between frames.
    """
    import mujoco
    import numpy as np

    from placement.scene.placed_mjcf import START_KEY

    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, START_KEY)
    if key >= 0:
        mujoco.mj_resetDataKeyframe(model, data, key)
    jid = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in joint_names]
    adr = model.jnt_qposadr[np.array(jid)]
    mujoco.mj_forward(model, data)
    period = trajectory.duration + 2.0 * PAUSE
    frames = 0
    with viewer.launch_passive(model, data) as handle:
        t0 = clock()
        while handle.is_running():
            t = ((clock() - t0) * speed) % period
            t = min(max(t - PAUSE, 0.0), trajectory.duration)
            q = trajectory.at_time(np.array([t]))[0][0]
            with handle.lock():
                data.qpos[adr] = q
                data.qvel[:] = 0.0
                mujoco.mj_forward(model, data)
            handle.sync()
            frames += 1
            sleep(FRAME)
    return frames


def _trajectory(scene: Any, placements: list[Any]) -> Any:
    from placement.fitness.cycle_time import joint_accel_limits
    from placement.fitness.time_optimal import resolve
    from placement.fitness.trajectory import CellTrajectory, SplineTrajectory

    if scene.other_paths:
        scene = resolve(scene, placements)
        return CellTrajectory(scene.paths, placements, joint_accel_limits(scene.robot))
    scene = resolve(scene, placements[0])
    return SplineTrajectory(list(placements[0].nodes), scene.path.length, scene.speed_law)


def cmd_view(args: argparse.Namespace) -> int:
    """``placement view``: opens the placed MJCF in MuJoCo's viewer and plays the motion."""
    if not has_display():
        raise RenderError(no_display_message(args.source))
    if not args.speed > 0:
        from placement.errors import UsageError

        raise UsageError(f"--speed: {args.speed}; fix: give a positive playback rate, e.g. 1")
    from placement.cli.sources import load_source, source_placements
    from placement.scene.placed_mjcf import placed_names

    main, scene = load_source(args.source, "view", force=args.force)
    placements = source_placements(main, scene)
    model, where = view_model(scene, placements[0], main.base_pos, main.base_quat)
    trajectory = _trajectory(scene, placements)
    print(
        f"viewing {where}: {trajectory.duration:.2f} s of motion, looped; close the window to end"
    )
    import mujoco.viewer

    play(model, placed_names(scene)[0], trajectory, args.speed, mujoco.viewer)
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``view`` to the ``placement`` command line."""
    p = sub.add_parser(
        "view",
        help="open the placed MJCF in MuJoCo's viewer, playing the trajectory",
        description="Opens <scene>.placed.xml (the cell, the robot at its base, the path, "
        "the start key) in MuJoCo's passive viewer and plays the placement's motion in a "
        "loop. Needs a display (DISPLAY or WAYLAND_DISPLAY).",
    )
    p.add_argument("source", metavar="RESULT|SCENE", help="result JSON or scene YAML")
    p.add_argument("--speed", type=float, default=1.0, help="playback rate (default 1)")
    p.add_argument(
        "--force",
        action="store_true",
        help="use a result even though its scene changed since (a warning instead of exit 2)",
    )
    p.set_defaults(func=cmd_view)
