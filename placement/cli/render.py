"""``placement render``: MP4 videos and PNG posters of placements.

::

    placement render RESULT.json [--compare initial|OTHER.json] [-o renders/NAME.mp4]
                     [--width 640] [--height 480] [--fps 30] [--duration S]
                     [--camera NAME] [--quality draft|standard|high]
                     [--poster renders/NAME.png] [--no-video]
    placement render SCENE.yaml ...          # the scene's own placement (evaluate)

``--compare initial`` puts the best of the GA's first generation (left) beside the optimum
(right); ``--compare OTHER.json`` puts OTHER's placement on the left. The rendering modules
are imported only when the command runs.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import numpy as np

from placement.cli.progress import Progress
from placement.cli.sources import (
    initial_source,
    load_source,
    refuse_input_clashes,
    source_placements,
)
from placement.errors import ArgumentError, PlacementError, UsageError
from placement.files import check_output_file

FLAGS = {
    "width": "--width",
    "height": "--height",
    "fps": "--fps",
    "duration": "--duration",
    "camera": "--camera",
    "quality": "--quality",
    "out_path": "-o",
    "poster": "--poster",
}
"""The renderer's argument names and the flags that give them."""


def _as_flag(exc: PlacementError) -> PlacementError:
    """A renderer's error in the command line's words: the flag for the argument."""
    text = str(exc)
    if isinstance(exc, ArgumentError) and exc.argument in FLAGS:
        return UsageError(f"{FLAGS[exc.argument]}: {exc.problem}; fix: {exc.fix}")
    if text.startswith("camera: "):  # an unknown camera (RenderError): None is the flag left out
        text = text.replace("or None for a free camera", "or leave --camera out for a free camera")
        return type(exc)(f"--camera: {text.removeprefix('camera: ')}")
    return exc


def _pane_label(stem: str, scene_name: str) -> str:
    """A result's pane label: its file stem without the scene's name both panes share
    (``pipe_weld_puma560.ga.seed0`` -> ``ga.seed0``)."""
    for sep in (".", "_", "-"):
        if stem.startswith(scene_name + sep) and len(stem) > len(scene_name) + 1:
            return stem[len(scene_name) + 1 :]
    return stem


def _check_size(args: argparse.Namespace) -> None:
    for name in ("width", "height"):
        v = getattr(args, name)
        if v < 16 or v % 2:
            raise UsageError(f"--{name}: {v}; fix: give an even number of pixels >= 16")
    if not np.isfinite(args.fps) or args.fps <= 0:
        raise UsageError(f"--fps: {args.fps}; fix: give a positive frame rate, e.g. 30")
    if args.duration is not None and (not np.isfinite(args.duration) or args.duration <= 0):
        raise UsageError(f"--duration: {args.duration}; fix: give the video length in seconds")
    if args.output is not None and Path(args.output).suffix.lower() != ".mp4":
        raise UsageError(f"-o: {args.output} is not an .mp4 file; fix: name it NAME.mp4")
    if args.poster is not None and Path(args.poster).suffix.lower() != ".png":
        raise UsageError(f"--poster: {args.poster} is not a .png file; fix: name it NAME.png")
    if args.no_video and args.poster is None:
        raise UsageError("--no-video: nothing left to render; fix: add --poster NAME.png")


def cmd_render(args: argparse.Namespace) -> int:
    """``placement render``: an MP4 (and optionally a PNG poster) of a placement."""
    from placement.fitness.trajectory import Placed
    from placement.geometry.pose import Pose
    from placement.sim.render import render_poster, render_video

    _check_size(args)
    stem = Path(args.source).stem + ("_compare" if args.compare is not None else "")
    out = Path(args.output) if args.output else Path("renders") / f"{stem}.mp4"
    if not args.no_video:
        check_output_file(out, "-o")
    if args.poster is not None:
        check_output_file(args.poster, "--poster")
    main, scene = load_source(args.source, "render", force=args.force)
    written = {} if args.no_video else {"-o": out}
    refuse_input_clashes(
        written | ({} if args.poster is None else {"--poster": args.poster}), main, scene
    )
    sources = [main]
    if args.compare is not None:
        if args.compare == "initial":
            other = initial_source(main, scene)
        else:
            other, other_scene = load_source(args.compare, "compare", force=args.force)
            if other_scene.file.resolve() != scene.file.resolve():
                raise UsageError(
                    f"--compare: {args.compare} is for scene {other_scene.file}, not "
                    f"{scene.file}; fix: compare placements of the same scene"
                )
            if other.label == "optimum":
                other.label = _pane_label(Path(args.compare).stem, scene.name)
            if main.label == "optimum":
                main.label = _pane_label(Path(args.source).stem, scene.name)
        sources = [other, main]
    placements: list[Any] = [
        Placed(s.q_start, Pose.from_quat(s.base_pos, s.base_quat), s.nodes or []) for s in sources
    ]
    if scene.other_paths:  # several paths: one side, every path in order
        if args.compare is not None:
            raise UsageError(
                "--compare: not for a scene with several paths; fix: render each on its own"
            )
        placements = [source_placements(main, scene)]
    from placement.fitness.time_optimal import resolve

    # A time_optimal speed law is timed by the main placement (a --compare side follows it).
    scene = resolve(scene, placements[0] if scene.other_paths else placements[-1])
    captions = [f"{s.label}: AMMVR {s.ammvr:.4f}" for s in sources]
    options = {"width": args.width, "height": args.height, "camera": args.camera}
    try:
        if args.poster is not None:
            t0 = time.perf_counter()
            render_poster(scene, placements, args.poster, captions=captions, **options)
            print(f"wrote {args.poster} ({time.perf_counter() - t0:.1f} s)")
        if not args.no_video:
            t0 = time.perf_counter()
            length = args.duration or float(scene.speed_law.duration(scene.path.length))
            frames = max(2, round(length * args.fps))
            with Progress(frames, "frame", quiet=args.quiet) as bar:

                def progress(done: int, total: int) -> None:
                    nonlocal frames
                    frames = bar.total = total
                    rate = done / max(time.perf_counter() - t0, 1e-9)
                    bar.update(done, f"{rate:.1f} frames/s")

                render_video(
                    scene,
                    placements,
                    out,
                    fps=args.fps,
                    duration=args.duration,
                    captions=captions,
                    quality=args.quality,
                    progress=progress,
                    **options,
                )
            wall = time.perf_counter() - t0
            print(
                f"wrote {out} ({frames} frames, {args.width}x{args.height}, {args.fps:g} fps, "
                f"{wall:.1f} s, {frames / wall:.1f} frames/s)"
            )
    except PlacementError as exc:
        raise _as_flag(exc) from None
    except ValueError as exc:  # a bad render option, named by the renderer
        raise UsageError(str(exc)) from None
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``render`` to the ``placement`` command line."""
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
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.add_argument(
        "--force",
        action="store_true",
        help="use a result even though its scene changed since (a warning instead of exit 2)",
    )
    p.set_defaults(func=cmd_render)
