"""``placement report``: one self-contained HTML page of a placement or a batch folder.

::

    placement report RESULT.json|SCENE.yaml [-o report.html] [--map MAP.png] [--no-stills]
    placement report BATCH_FOLDER [-o report.html] [--jobs]

The page (:mod:`placement.export.page`) embeds every image; the stills render offscreen
(MUJOCO_GL=egl). The placement map is ``--map``, else ``renders/<scene>_map.png`` (where
``placement map`` writes it) when that file exists.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from placement.cli.sources import load_source, refuse_input_clashes, source_placements
from placement.errors import UsageError
from placement.files import check_output_file


def _map_png(args: argparse.Namespace, scene_name: str) -> Path | None:
    if args.map is not None:
        png = Path(args.map)
        if not png.is_file() or png.suffix.lower() != ".png":
            raise UsageError(
                f"--map: {png}: no such PNG; fix: give the picture `placement map` wrote"
            )
        return png
    found = Path("renders") / f"{scene_name}_map.png"
    return found if found.is_file() else None


def cmd_report(args: argparse.Namespace) -> int:
    """``placement report``: writes the page and prints one line."""
    from placement.export.page import write_batch_report, write_placement_report

    src = Path(args.source)
    default = src.with_suffix(".html") if src.is_file() else src / "report.html"
    out = Path(args.output) if args.output else default
    if out.suffix.lower() not in (".html", ".htm"):
        raise UsageError(f"-o: {out} is not an .html file; fix: name it NAME.html")
    check_output_file(out, "-o")
    if src.is_dir():
        if args.map is not None or args.no_stills:
            raise UsageError(
                "--map/--no-stills: for one placement; fix: drop them for a batch folder"
            )
        write_batch_report(src, out, jobs=args.jobs)
        print(f"wrote {out}")
        return 0
    if args.jobs:
        raise UsageError("--jobs: for a batch folder; fix: drop it, or give the folder")
    main, scene = load_source(args.source, "report", force=args.force)
    refuse_input_clashes({"-o": out}, main, scene)
    write_placement_report(
        out,
        scene=scene,
        placements=source_placements(main, scene),
        source=main.file,
        result=main.result,
        ammvr=main.ammvr,
        map_png=_map_png(args, scene.name),
        stills=not args.no_stills,
    )
    print(f"wrote {out}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``report`` to the ``placement`` command line."""
    p = sub.add_parser(
        "report",
        help="one self-contained HTML page of a result (or a batch folder)",
        description="Writes one HTML page with every image embedded: the base frame in every "
        "form (pos + quaternion, xyz [mm] + Euler ZYX [deg], URDF origin, 4x4 matrix), "
        "validate's checks, the runner-ups, the paper's figures, stills of the replay and "
        "the placement map when one exists; for a batch folder, a table of its jobs.",
    )
    p.add_argument(
        "source", metavar="RESULT|SCENE|FOLDER", help="result JSON, scene YAML or a batch folder"
    )
    p.add_argument("-o", "--output", help="the page (default RESULT.html, FOLDER/report.html)")
    p.add_argument("--map", metavar="PNG", help="the placement map picture to include")
    p.add_argument("--no-stills", action="store_true", help="no rendered stills (no OpenGL needed)")
    p.add_argument("--jobs", action="store_true", help="batch folder: a page per feasible job too")
    p.add_argument(
        "--force",
        action="store_true",
        help="use a result even though its scene changed since (a warning instead of exit 2)",
    )
    p.set_defaults(func=cmd_report)
