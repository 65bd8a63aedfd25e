"""Default ``placement optimize`` of every shipped scene, timed side by side in one run.

Each scene (scenes/*.yaml) is optimized by the command line with its default settings and
seed 0, written to a temporary directory (the repository is not touched), in a fresh
process; wall and CPU time (user + sys of the child) are printed relative to the paper
scene's. ``--numpy`` runs every scene a second time with ``PLACEMENT_NUMBA=0`` (the numpy
evaluator), beside the compiled one.

Run by hand (not a test):  python benchmarks/bench_scenes.py [--numpy] [--scenes A.yaml ...]
Its output is pasted into docs/performance.md.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAPER = "paper_puma560.yaml"


def run(scene: Path, folder: Path, numba: bool, seed: int) -> tuple[float, float, int]:
    """Wall [s], child CPU [s] and exit code of one default optimize of scene."""
    env = {**os.environ, "PLACEMENT_NUMBA": "1" if numba else "0"}
    out = folder / f"{scene.stem}.{'numba' if numba else 'numpy'}.yaml"
    cmd = [sys.executable, "-m", "placement.cli", "optimize", str(scene), "--output", str(out),
           "--result", str(out.with_suffix(".json")), "--quiet", "--seed", str(seed)]  # fmt: skip
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, proc.returncode


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--numpy", action="store_true", help="also run each scene on numpy")
    ap.add_argument("--scenes", nargs="*", help="scene file names (default: all shipped)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    names = args.scenes or sorted(p.name for p in (ROOT / "scenes").glob("*.yaml"))
    if PAPER not in names:
        names.insert(0, PAPER)
    names.sort(key=lambda n: n != PAPER)  # the paper scene first: the reference
    modes = [True, False] if args.numpy else [True]
    print(f"# bench_scenes: default placement optimize, seed {args.seed}, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.1f} at start")  # fmt: skip
    head = f"{'scene':32s}"
    for numba in modes:
        tag = "numba" if numba else "numpy"
        head += f" {tag + ' wall':>11s} {'x paper':>7s} {tag + ' CPU':>10s} {'x paper':>7s}"
        head += f" {'exit':>4s}"
    print(head)
    ref: dict[bool, tuple[float, float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            line = f"{name:32s}"
            for numba in modes:
                wall, cpu, code = run(ROOT / "scenes" / name, Path(tmp), numba, args.seed)
                ref.setdefault(numba, (wall, cpu))
                w0, c0 = ref[numba]
                line += f" {wall:9.1f} s {wall / w0:7.2f} {cpu:8.1f} s {cpu / c0:7.2f} {code:4d}"
            print(line, flush=True)


if __name__ == "__main__":
    main()
