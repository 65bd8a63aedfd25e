"""``placement export``: a placement in a controller's, ROS's or a work object's form.

::

    placement export RESULT.json|SCENE.yaml -o FILE.csv|.urdf|.xacro|.json
                     [--rate 250] [--degrees] [--force]

The format is the output's suffix (:mod:`placement.export.formats`).
"""

from __future__ import annotations

import argparse

from placement.cli.sources import load_source, refuse_input_clashes, source_placements
from placement.errors import ArgumentError, UsageError
from placement.files import check_output_file


def cmd_export(args: argparse.Namespace) -> int:
    """``placement export``: writes the file and prints one line."""
    from placement.export.formats import check_suffix, export

    try:
        check_suffix(args.output, "-o")
    except ArgumentError as exc:
        raise UsageError(f"-o: {exc.problem}; fix: {exc.fix}") from None
    check_output_file(args.output, "-o")
    main, scene = load_source(args.source, "export", force=args.force)
    refuse_input_clashes({"-o": args.output}, main, scene)
    placements = source_placements(main, scene)
    try:
        path, what = export(
            scene,
            placements,
            args.output,
            source=str(main.file),
            ammvr=main.ammvr,
            rate=args.rate,
            degrees=args.degrees,
        )
    except ArgumentError as exc:
        flag = {"rate": "--rate"}.get(exc.argument, exc.argument)
        raise UsageError(f"{flag}: {exc.problem}; fix: {exc.fix}") from None
    print(f"wrote {path}: {what}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``export`` to the ``placement`` command line."""
    p = sub.add_parser(
        "export",
        help="the placement as a joint CSV, a ROS URDF/xacro or a base-frame JSON",
        description="Writes the placement of a result (or a scene) in the format the "
        "output's suffix names: .csv the joint trajectory at --rate (header t and the joint "
        "names; radians, or --degrees); .urdf / .xacro a fixed joint from world to the "
        "robot's base link at the optimal pose; .json the base frame as pos + quaternion "
        "(w, x, y, z), xyz [mm] + Euler ZYX [deg] (ABB/KUKA work-object style) and the 4x4 "
        "matrix.",
    )
    p.add_argument("source", metavar="RESULT|SCENE", help="result JSON or scene YAML")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="the file to write")
    p.add_argument(
        "--rate", type=float, default=250.0, help="CSV samples per second [Hz] (default 250)"
    )
    p.add_argument("--degrees", action="store_true", help="CSV joint values in degrees")
    p.add_argument(
        "--force",
        action="store_true",
        help="use a result even though its scene changed since (a warning instead of exit 2)",
    )
    p.set_defaults(func=cmd_export)
