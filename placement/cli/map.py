"""``placement map``: the best AMMVR over the floor region of a floor-mode scene, as a picture.

::

    placement map SCENE.yaml [-o renders/NAME_map.png] [--grid map.json] [--grid map.npz]
                  [--cells N | --cells NX NY] [--yaw-samples 24] [--region X0 X1 Y0 Y1]
                  [--value ammvr|robust|margin] [--quiet]

Scores a grid of base positions over the scene's ``optimizer.floor`` region (every yaw
sample and IK branch of each cell, :func:`placement.runs.placement_map.placement_map`),
draws the heat map with the reasons of the infeasible cells, and writes the grid as JSON
and NPZ (by default next to the PNG, same stem). Prints the best cell. ``--value robust``
draws the worst AMMVR within the scene's installation tolerance of each cell's best
candidate, ``--value margin`` its survivable base error [mm]
(:mod:`placement.runs.map_robust`); both print the most robust cell too. Exit code 0, 1 when
no cell is feasible (the files are written anyway), 2 on a usage mistake. See docs/map.md.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from placement.cli.progress import Progress
from placement.errors import OptionError, UsageError

FLAGS = {
    "cells": "--cells",
    "yaw_samples": "--yaw-samples",
    "region": "--region",
    "axis_samples": "--axis-samples",
}


def _outputs(args: argparse.Namespace, name: str) -> tuple[Path, list[Path]]:
    png = Path(args.output) if args.output else Path("renders") / f"{name}_map.png"
    if png.suffix.lower() != ".png":
        raise UsageError(f"-o: {png} is not a .png file; fix: name it NAME.png")
    grids = (
        [Path(g) for g in args.grid]
        if args.grid
        else [png.with_suffix(s) for s in (".json", ".npz")]
    )
    for g in grids:
        if g.suffix.lower() not in (".json", ".npz"):
            raise UsageError(
                f"--grid: {g} is neither .json nor .npz; fix: name it NAME.json or NAME.npz"
            )
    return png, grids


def _cells(values: list[int] | None) -> int | tuple[int, int] | None:
    if values is None:
        return None
    if len(values) > 2:
        raise UsageError(f"--cells: {len(values)} numbers; fix: give N or NX NY, e.g. --cells 50")
    return values[0] if len(values) == 1 else (values[0], values[1])


def cmd_map(args: argparse.Namespace) -> int:
    """``placement map``: compute, draw and write the placement map of a floor-mode scene."""
    from placement.runs.map_grid import (
        AXIS_SAMPLES,
        CELLS,
        YAW_SAMPLES,
        check_axis_samples,
        check_map_options,
        floor_spec,
    )
    from placement.runs.map_picture import write_map_png
    from placement.runs.placement_map import placement_map
    from placement.scene.scene import load_scene

    if args.region is not None and not all(math.isfinite(v) for v in args.region):
        raise UsageError("--region: not finite; fix: give X0 X1 Y0 Y1 in m")
    cells = _cells(args.cells)
    scene = load_scene(args.scene)
    png, grids = _outputs(args, scene.name)
    spec = floor_spec(scene)
    options = {
        "cells": CELLS if cells is None else cells,
        "yaw_samples": YAW_SAMPLES if args.yaw_samples is None else args.yaw_samples,
        "region": args.region,
    }
    axis_samples = AXIS_SAMPLES if args.axis_samples is None else args.axis_samples
    try:
        (nx, ny), _, _ = check_map_options(spec, **options)
        check_axis_samples(axis_samples)
    except OptionError as exc:
        raise UsageError(f"{FLAGS[exc.option]}: {exc.problem}; fix: {exc.fix}") from None
    t0 = time.perf_counter()
    with Progress(nx * ny, "cells", quiet=args.quiet) as bar:

        def progress(done: int, total: int) -> None:
            bar.total = total
            bar.update(done, f"{done / max(time.perf_counter() - t0, 1e-9):.0f} cells/s")

        pmap = placement_map(
            scene, progress=progress, value=args.value, axis_samples=axis_samples, **options
        )
    write_map_png(scene, pmap, png)
    for g in grids:
        pmap.save(g)
    nx, ny = len(pmap.x), len(pmap.y)
    counts = ", ".join(f"{k.replace('_', ' ')} {v}" for k, v in pmap.counts().items())
    print(f"scene       {scene.name} ({args.scene})")
    print(f"grid        {nx} x {ny} cells x {len(pmap.yaw)} yaws over x [{pmap.region[0]:g}, "
          f"{pmap.region[1]:g}] m, y [{pmap.region[2]:g}, {pmap.region[3]:g}] m")  # fmt: skip
    screen = f" ({pmap.screened} screened for collisions)" if pmap.screened else ""
    print(f"scored      {pmap.candidates} candidates{screen} in {pmap.seconds:.2f} s")
    print(f"cells       {counts}")
    best = pmap.best()
    if best is not None:
        print(
            f"best        AMMVR {best['ammvr']:.6f} at x {best['x']:.4f} m, y {best['y']:.4f} m, "
            f"yaw {math.degrees(best['yaw']):.1f} deg, branch {best['branch']}"
        )
        if best["axis_offset"] is not None:  # free tool axes: each path's chosen rotation
            turns = ", ".join(
                "fixed" if t is None else f"{math.degrees(t[0]):.1f}" for t in best["axis_offset"]
            )
            print(f"tool axis   rotation [{turns}] deg about the free tool z axis")
    rb = pmap.best_robust()
    if rb is not None:
        t = pmap.tolerance
        margin = "" if rb["margin_mm"] is None else f", survives {rb['margin_mm']:.2f} mm"
        print(
            f"most robust worst AMMVR {rb['robust']:.6f} within {t['position_mm']:g} mm / "
            f"{t['yaw_deg']:g} deg{margin} (AMMVR {rb['ammvr']:.6f}) at x {rb['x']:.4f} m, "
            f"y {rb['y']:.4f} m, yaw {math.degrees(rb['yaw']):.1f} deg"
        )
    elif pmap.robust is not None:
        print("most robust no cell's best candidate survives the whole tolerance")
    print(f"wrote       {', '.join(str(p) for p in [png, *grids])}")
    if best is None:
        print("no feasible cell: every base of the grid fails (see the reasons)")
        return 1
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``map`` to the ``placement`` command line."""
    p = sub.add_parser(
        "map",
        help="heat map of the best AMMVR over a floor-mode scene's region, with failure reasons",
        description="Scores a grid of base positions over the scene's optimizer.floor region "
        "(the best over yaw samples and IK branches per cell, collisions as the scene says), "
        "draws the AMMVR heat map with the reasons of the infeasible cells, and writes the "
        "grid as JSON and NPZ. See docs/map.md.",
    )
    p.add_argument("scene", help="scene YAML file (floor mode)")
    p.add_argument(
        "-o", "--output", metavar="PNG", help="the picture (default renders/NAME_map.png)"
    )
    p.add_argument(
        "--grid",
        action="append",
        metavar="PATH",
        help="grid file, .json or .npz (repeatable; default both, next to the PNG)",
    )
    p.add_argument(
        "--cells", type=int, nargs="+", metavar="N", help="cells per axis: N, or NX NY (default 50)"
    )
    p.add_argument("--yaw-samples", type=int, metavar="K", help="yaw samples per cell (default 24)")
    p.add_argument(
        "--axis-samples",
        type=int,
        metavar="K",
        help="rotations per cell about each free tool axis, 0 among them (default 4; "
        "scenes with orientation.free_axis only)",
    )
    p.add_argument(
        "--region",
        type=float,
        nargs=4,
        metavar=("X0", "X1", "Y0", "Y1"),
        help="map a sub-box of the scene's region [m]",
    )
    p.add_argument(
        "--value",
        choices=("ammvr", "robust", "margin"),
        default="ammvr",
        help="what to draw: the best AMMVR (default), the worst AMMVR within the scene's "
        "optimizer.robust tolerance of each cell's best candidate (robust), or its "
        "survivable base error in mm (margin)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=cmd_map)
