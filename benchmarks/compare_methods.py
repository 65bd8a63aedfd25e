"""GA vs DE on the paper scene at equal budget, over N seeds each (run by hand).

    /tmp/venv/bin/python benchmarks/compare_methods.py --seeds 5 --population 100 \\
        --generations 50 --evaluator batched

Each run gets the same budget, population x generations fitness evaluations (DE rounds its
population up to a multiple of the dimension and adjusts its iterations to stay within half
a population of it; the evaluations actually used are printed). The stall stop is off, so
no method ends early. Prints one line per run and, per method, the best and median AMMVR,
the feasible runs and the mean evaluations and wall time.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from collections.abc import Sequence
from pathlib import Path

from placement.api import optimize
from placement.scene.scene import load_scene
from placement.search.optimize import OptimizationResult

ROOT = Path(__file__).resolve().parents[1]


def run(
    scene_path: Path,
    *,
    seeds: int,
    population: int,
    generations: int,
    evaluator: str,
    mode: str | None,
) -> dict[str, list[OptimizationResult]]:
    """All runs: {method: [result per seed]}."""
    scene = load_scene(scene_path)
    out: dict[str, list[OptimizationResult]] = {"ga": [], "de": []}
    for method, results in out.items():
        for seed in range(seeds):
            res = optimize(
                scene,
                method=method,
                mode=mode,
                population=population,
                generations=generations,
                stall=generations,  # equal budgets: no early stop
                seed=seed,
                evaluator=evaluator,
                top=1,
            )
            results.append(res)
            print(
                f"{method} seed {seed}: AMMVR {res.best.evaluation.ammvr:.6f} "
                f"(initial {res.initial_best.evaluation.ammvr:.6f}), "
                f"{res.evaluations} evaluations, {res.wall_time_s:.1f} s",
                flush=True,
            )
    return out


def summary(out: dict[str, list[OptimizationResult]]) -> str:
    """Per-method best / median AMMVR, feasible runs, mean evaluations and wall time."""
    lines = [f"{'method':<6} {'best':>9} {'median':>9} {'feasible':>9} {'evals':>8} {'time s':>7}"]
    for method, results in out.items():
        a = [r.best.evaluation.ammvr for r in results]
        ev = statistics.mean(r.evaluations for r in results)
        t = statistics.mean(r.wall_time_s for r in results)
        feasible = sum(r.feasible for r in results)
        lines.append(
            f"{method:<6} {max(a):>9.6f} {statistics.median(a):>9.6f} "
            f"{feasible:>4}/{len(results):<4} {ev:>8.0f} {t:>7.1f}"
        )
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scene", type=Path, default=ROOT / "scenes" / "paper_puma560.yaml")
    p.add_argument("--seeds", type=int, default=5, help="runs per method (seeds 0..N-1)")
    p.add_argument("--population", type=int, default=100)
    p.add_argument("--generations", type=int, default=50)
    p.add_argument("--evaluator", default="batched", help="serial | batched")
    p.add_argument("--mode", default=None, help="free | floor (default: the scene's)")
    args = p.parse_args(argv)
    out = run(
        args.scene,
        seeds=args.seeds,
        population=args.population,
        generations=args.generations,
        evaluator=args.evaluator,
        mode=args.mode,
    )
    print()
    print(summary(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
