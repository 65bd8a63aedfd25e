"""The free tool axis beside the fixed one, search against search (issue 17, item 3).

For each shipped scene (or the ones named): ``optimize`` of the scene as shipped (the fixed
axis) and of a copy with ``free_axis: true`` on every path (the constant rotation, range
[-180, 180] deg), default settings (the scene's optimizer section: the robust search in
floor mode), the same seed. Prints per scene the AMMVR of each answer, the free answer's
rotation, the wall times, and the time-optimal traversal T of each answer
(``placement.search.objectives.cycle_time_of``: toppra within the joint speed and
acceleration limits, the sum over the paths).

With ``--map N``: instead, for each floor-mode scene, ``placement_map`` of N x N cells (12
yaws) with the fixed axis and with the free one (its default 4 rotations per cell): the
feasible cells and the best cell's AMMVR of each.

Run by hand (not a test):  python benchmarks/bench_free_axis.py [scene.yaml ...] [--seeds 0 1 2]
[--map 20]. Its output is pasted into docs/method.md (the free tool axis).
"""

from __future__ import annotations

import argparse
import copy
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from placement.runs.placement_map import placement_map  # noqa: E402
from placement.scene.scene import scene_from_dict  # noqa: E402
from placement.scene.yaml_file import read_yaml  # noqa: E402
from placement.search.objectives import cycle_time_of  # noqa: E402
from placement.search.optimize import optimize, with_options  # noqa: E402


def scene_of(path: Path, free: bool):
    """The scene without its stored base, the tool axis free on every path or as shipped."""
    raw = copy.deepcopy(read_yaml(path))
    raw.pop("base", None)
    if free:
        for p in raw.get("paths", [raw.get("path")]):
            p["orientation"] |= {"free_axis": True}
    return scene_from_dict(raw, path)


def run(path: Path, free: bool, seed: int) -> tuple[float, float, float, str]:
    """(AMMVR, wall time [s], time-optimal T [s], rotation [deg]) of one default search."""
    scene = scene_of(path, free)
    t0 = time.perf_counter()
    res = optimize(scene, with_options(scene.optimizer, seed=seed))
    wall = time.perf_counter() - t0
    theta = res.best.stored.axis_offset
    deg = "-" if theta is None else "/".join(f"{np.degrees(p[0]):.1f}" for p in theta)
    return res.best.evaluation.ammvr, wall, cycle_time_of(res.scene, res.best.evaluation), deg


def maps(scenes: list[Path], cells: int) -> None:
    """The feasible cells and the best AMMVR of the fixed and the free axis's maps."""
    print("| scene | cells | fixed feasible | free feasible | fixed best | free best | free [s] |")
    print("|---|---|---|---|---|---|---|")
    for path in scenes:
        if (read_yaml(path).get("optimizer") or {}).get("mode") != "floor":
            continue
        out = []
        for free in (False, True):
            scene = scene_of(path, free)
            m = placement_map(scene, cells=cells, yaw_samples=12)
            out.append((int(m.feasible.sum()), float(np.nanmax(m.ammvr)), m.seconds))
        (na, ba, _), (nb, bb, sb) = out
        print(
            f"| {path.stem} | {cells * cells} | {na} | {nb} | {ba:.6f} | {bb:.6f} | {sb:.1f} |",
            flush=True,
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenes", nargs="*", type=Path)
    ap.add_argument("--seeds", nargs="+", type=int, default=[0])
    ap.add_argument("--map", type=int, default=0, metavar="N", help="maps of N x N cells")
    args = ap.parse_args()
    scenes = args.scenes or sorted((ROOT / "scenes").glob("*.yaml"))
    if args.map:
        maps(scenes, args.map)
        return
    print(
        "| scene | seed | fixed AMMVR | free AMMVR | theta [deg] | fixed time [s] | "
        "free time [s] | fixed T [s] | free T [s] |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for path in scenes:
        for seed in args.seeds:
            a, ta, ca, _ = run(path, False, seed)
            b, tb, cb, deg = run(path, True, seed)
            assert b >= a * (1.0 - 1e-9), (path.stem, seed, a, b)
            print(
                f"| {path.stem} | {seed} | {a:.6f} | {b:.6f} | {deg} | {ta:.1f} | {tb:.1f} | "
                f"{ca:.3f} | {cb:.3f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
