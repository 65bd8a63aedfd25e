"""The ``placement render`` and ``placement plot`` subcommands.

::

    placement render RESULT.json [--compare initial|OTHER.json] [-o renders/NAME.mp4]
                     [--width 640] [--height 480] [--fps 30] [--duration S]
                     [--camera NAME] [--quality draft|standard|high]
                     [--poster renders/NAME.png] [--no-video]
    placement render SCENE.yaml ...          # the scene's own placement (evaluate)
    placement plot RESULT.json|SCENE.yaml [-o renders/NAME/]

``--compare initial`` puts the best of the GA's first generation (left) beside the optimum
(right); ``--compare OTHER.json`` puts OTHER's placement on the left. The heavy modules
(rendering, matplotlib) are imported only when a command runs.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

SCENE_SUFFIXES = (".yaml", ".yml")


def _usage(message: str) -> Exception:
    from placement.cli.main import UsageError

    return UsageError(message)


@dataclass
class _Source:
    """A placement to render or plot, read from a result file or a scene file."""

    label: str
    scene_file: Path
    q_start: np.ndarray
    base_pos: np.ndarray
    base_quat: np.ndarray
    nodes: list[dict[str, Any]] | None
    ammvr: float
    result: dict[str, Any] | None
    file: Path


def _scene_file(result_file: Path, field: Any) -> Path:
    if not isinstance(field, str) or not field:
        raise _usage(f"{result_file}: scene: missing or not a path; fix: re-run optimize")
    given = Path(field)
    tries = [given] if given.is_absolute() else [given, result_file.parent / given]
    for p in tries:
        if p.is_file():
            return p
    raise _usage(
        f"{result_file}: scene: {field} not found (tried relative to the working directory "
        "and to the result file); fix: run from the folder `placement optimize` ran in"
    )


def _load_source(path_text: str, role: str) -> tuple[_Source, Any]:
    """Reads RESULT or SCENE; returns the source and the loaded scene."""
    from placement.fitness.evaluation import evaluate
    from placement.scene.result import ResultError, load_result
    from placement.scene.scene import load_scene

    path = Path(path_text)
    if path.suffix.lower() in SCENE_SUFFIXES:
        scene = load_scene(path)
        if scene.placement.q_start is None and scene.placement.pos is None:
            raise _usage(
                f"{path}: base: the scene has no placement to {role}; fix: add base: "
                "q_start_deg, or give a result file"
            )
        ev = evaluate(scene, dense=False)
        if not ev.feasible:
            raise _usage(f"{path}: base: the scene's placement is infeasible ({ev.reason})")
        src = _Source(
            f"{scene.name}",
            path,
            ev.q_start,
            ev.base_pos,
            ev.base_quat,
            [n.to_dict() for n in ev.nodes],
            ev.ammvr,
            None,
            path,
        )
        return src, scene
    if path.suffix.lower() != ".json":
        raise _usage(
            f"{path}: neither a result (.json) nor a scene (.yaml); "
            "fix: give the file `placement optimize` wrote, or a scene"
        )
    try:
        result = load_result(path)
    except ResultError as exc:
        raise _usage(str(exc)) from None
    if not result.get("feasible"):
        raise _usage(
            f"{path}: feasible: false, no placement to {role}; "
            "fix: re-run `placement optimize` with a larger budget"
        )
    scene_file = _scene_file(path, result.get("scene"))
    scene = load_scene(scene_file)
    try:
        q = np.asarray(result["q_start"], dtype=float)
        pos = np.asarray(result["base"]["pos"], dtype=float)
        quat = np.asarray(result["base"]["quat"], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise _usage(
            f"{path}: q_start/base: malformed (need q_start [n], base {{pos [3], quat [4]}}); "
            "fix: re-run `placement optimize`"
        ) from None
    if q.shape != (scene.robot.n,) or pos.shape != (3,) or quat.shape != (4,):
        raise _usage(
            f"{path}: q_start/base: wrong sizes for {scene.robot.n} joints; "
            "fix: re-run `placement optimize`"
        )
    nodes = result.get("nodes")
    if not isinstance(nodes, list):
        raise _usage(f"{path}: nodes: must be a list; fix: re-run `placement optimize`")
    src = _Source(
        "optimum",
        scene_file,
        q,
        pos,
        quat / np.linalg.norm(quat),
        nodes,
        float(result.get("ammvr") or 0.0),
        result,
        path,
    )
    return src, scene


def _initial_source(main: _Source, scene: Any) -> _Source:
    """The best of generation 0 of a result, re-evaluated for its nodes."""
    from placement.fitness.evaluation import evaluate_at
    from placement.geometry.pose import Pose

    if main.result is None:
        raise _usage(
            f"{main.file}: --compare initial needs a result file (its initial_best); "
            "fix: give the result JSON, or --compare OTHER.json"
        )
    init = main.result.get("initial_best")
    if not isinstance(init, dict) or init.get("q_start") is None or init.get("base") is None:
        raise _usage(f"{main.file}: initial_best: missing; fix: re-run `placement optimize`")
    try:
        q = np.asarray(init["q_start"], dtype=float)
        pos = np.asarray(init["base"]["pos"], dtype=float)
        quat = np.asarray(init["base"]["quat"], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise _usage(f"{main.file}: initial_best: malformed; fix: re-run optimize") from None
    quat = quat / np.linalg.norm(quat)
    ev = evaluate_at(scene, q, Pose.from_quat(pos, quat), dense=False)
    if not ev.feasible:
        raise _usage(
            f"{main.file}: initial_best: infeasible (AMMVR 0: {ev.reason}), nothing to show; "
            "fix: compare with another result (--compare OTHER.json)"
        )
    return _Source(
        "initial best",
        main.scene_file,
        q,
        pos,
        quat,
        [n.to_dict() for n in ev.nodes],
        ev.ammvr,
        None,
        main.file,
    )


def _check_size(args: argparse.Namespace) -> None:
    for name in ("width", "height"):
        v = getattr(args, name)
        if v < 16 or v % 2:
            raise _usage(f"--{name}: {v}; fix: give an even number of pixels >= 16")
    if not np.isfinite(args.fps) or args.fps <= 0:
        raise _usage(f"--fps: {args.fps}; fix: give a positive frame rate, e.g. 30")
    if args.duration is not None and (not np.isfinite(args.duration) or args.duration <= 0):
        raise _usage(f"--duration: {args.duration}; fix: give the video length in seconds")
    if args.output is not None and Path(args.output).suffix.lower() != ".mp4":
        raise _usage(f"-o: {args.output} is not an .mp4 file; fix: name it NAME.mp4")
    if args.poster is not None and Path(args.poster).suffix.lower() != ".png":
        raise _usage(f"--poster: {args.poster} is not a .png file; fix: name it NAME.png")
    if args.no_video and args.poster is None:
        raise _usage("--no-video: nothing left to render; fix: add --poster NAME.png")


def cmd_render(args: argparse.Namespace) -> int:
    """``placement render``: an MP4 (and optionally a PNG poster) of a placement."""
    from placement.geometry.pose import Pose
    from placement.sim.render import Placed, RenderError, render_poster, render_video
    from placement.robot.model import RobotModelError
    from placement.scene.scene import SceneError

    _check_size(args)
    main, scene = _load_source(args.source, "render")
    sources = [main]
    if args.compare is not None:
        if args.compare == "initial":
            other = _initial_source(main, scene)
        else:
            other, other_scene = _load_source(args.compare, "compare")
            if other_scene.file.resolve() != scene.file.resolve():
                raise _usage(
                    f"--compare: {args.compare} is for scene {other_scene.file}, not "
                    f"{scene.file}; fix: compare placements of the same scene"
                )
            if other.label == "optimum":
                other.label = Path(args.compare).stem
            if main.label == "optimum":
                main.label = Path(args.source).stem
        sources = [other, main]
    placements = [
        Placed(s.q_start, Pose.from_quat(s.base_pos, s.base_quat), s.nodes or []) for s in sources
    ]
    captions = [f"{s.label}: AMMVR {s.ammvr:.4f}" for s in sources]
    stem = Path(args.source).stem + ("_compare" if args.compare is not None else "")
    out = Path(args.output) if args.output else Path("renders") / f"{stem}.mp4"
    options = {"width": args.width, "height": args.height, "camera": args.camera}
    try:
        if args.poster is not None:
            t0 = time.perf_counter()
            render_poster(scene, placements, args.poster, captions=captions, **options)
            print(f"wrote {args.poster} ({time.perf_counter() - t0:.1f} s)")
        if not args.no_video:
            t0 = time.perf_counter()
            render_video(
                scene,
                placements,
                out,
                fps=args.fps,
                duration=args.duration,
                captions=captions,
                quality=args.quality,
                **options,
            )
            wall = time.perf_counter() - t0
            length = args.duration or float(scene.speed_law.duration(scene.path.length))
            frames = max(2, round(length * args.fps))
            print(
                f"wrote {out} ({frames} frames, {args.width}x{args.height}, {args.fps:g} fps, "
                f"{wall:.1f} s, {frames / wall:.1f} frames/s)"
            )
    except (SceneError, RobotModelError):
        raise
    except (RenderError, ValueError) as exc:
        raise _usage(str(exc)) from None
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    """``placement plot``: the figures of Section 6 for a result or a scene's placement."""
    from placement.sim.plots import plot_result, plot_scene
    from placement.robot.model import RobotModelError
    from placement.scene.scene import SceneError

    main, scene = _load_source(args.source, "plot")
    out = Path(args.output) if args.output else Path("renders") / Path(args.source).stem
    if out.suffix:
        raise _usage(f"-o: {out} looks like a file; fix: give a folder, e.g. renders/NAME/")
    try:
        if main.result is not None:
            files = plot_result(scene, main.result, out)
        else:
            files = plot_scene(scene, out)
    except (SceneError, RobotModelError):
        raise
    except ValueError as exc:
        raise _usage(f"{args.source}: {exc}") from None
    for f in files:
        print(f"wrote {f}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``render`` and ``plot`` to the ``placement`` command line."""
    p = sub.add_parser(
        "render",
        help="MP4 video (and PNG poster) of a placement, or two side by side",
        description="Replays the spline trajectory of a result (or a scene's placement) "
        "in its workcell, offscreen (MUJOCO_GL=egl), and writes an H.264 MP4.",
    )
    p.add_argument("source", metavar="RESULT|SCENE", help="result JSON or scene YAML")
    p.add_argument(
        "--compare",
        metavar="initial|PATH",
        help="side by side: 'initial' (the GA's generation-0 best) or another result/scene "
        "(shown on the left)",
    )
    p.add_argument("-o", "--output", help="video file (default renders/NAME.mp4)")
    p.add_argument("--width", type=int, default=640, help="frame width [px] (default 640)")
    p.add_argument("--height", type=int, default=480, help="frame height [px] (default 480)")
    p.add_argument("--fps", type=float, default=30.0, help="frames per second (default 30)")
    p.add_argument(
        "--duration",
        type=float,
        help="video length [s]; the trajectory is time-scaled into it (default: real time)",
    )
    p.add_argument("--camera", help="a named camera of the workcell (default: a free camera)")
    p.add_argument(
        "--quality",
        choices=("draft", "standard", "high"),
        default="standard",
        help="video render preset: draft (fastest), standard (shadows), high (the model's "
        "multisampling and reflections); the poster always renders high",
    )
    p.add_argument("--poster", metavar="PATH", help="also write a PNG of mid-trajectory")
    p.add_argument("--no-video", action="store_true", help="only the poster")
    p.set_defaults(func=cmd_render)

    q = sub.add_parser(
        "plot",
        help="figures of a result or a scene's placement (MVR, deviations, joints, TCP)",
        description="Writes the PNG figures of the paper's Section 6 (Figs. 6-9, 11-15).",
    )
    q.add_argument("source", metavar="RESULT|SCENE", help="result JSON or scene YAML")
    q.add_argument("-o", "--output", help="output folder (default renders/NAME/)")
    q.set_defaults(func=cmd_plot)
