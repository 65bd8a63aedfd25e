"""Collision-aware vs collision-blind cost per shipped scene, side by side in one run.

Run by hand (not a test):  python benchmarks/bench_collisions.py [--rows 300] [--repeats 2]
Its output is pasted into docs/performance.md (section "Collisions").

For each shipped scene (``scenes/*.yaml``): seeded decision vectors of the scene's own
search box (its base mode, floor region and yaw range, as ``placement optimize`` draws
them), turned into candidates (every IK branch that starts within the joint ranges) and
scored by :class:`placement.fitness.batched.BatchedEvaluator` in chunks of 400, three ways
on the same candidates:

- ``off``: collisions off (``collisions=None``);
- ``screened``: the default, :meth:`placement.fitness.collision.CollisionChecker.screen`
  (the clearance bound of :mod:`placement.fitness.clearance` first, MuJoCo where it
  cannot clear);
- ``exact``: the same screen with nothing certified (``CollisionChecker.exact``): MuJoCo
  at every configuration of the full check.

Each figure is the best of ``--repeats`` runs in CPU time of this process
(``time.process_time``: other processes on the machine barely move it), the three
interleaved. Also printed: the candidates that reach the screen, MuJoCo configurations
per screened candidate, and whether the three verdicts agree (screened and exact must;
off differs where a candidate collides). With ``--optimize`` also the wall and CPU time
of the default ``placement optimize`` of each scene (one run each, seed of the scene).
"""

from __future__ import annotations

import argparse
import dataclasses
import platform
import sys
import time
from pathlib import Path

import mujoco
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from placement.fitness.batched import BatchedEvaluator  # noqa: E402
from placement.fitness.collision import CollisionChecker  # noqa: E402
from placement.scene.scene import load_scene  # noqa: E402
from placement.search.base_modes import make_mode  # noqa: E402

CHUNK = 400
"""Candidates per evaluator call (a GA population's order of size)."""


def candidates(scene, rows: int, seed: int):
    """(q_start (C, n), base Pose (C,)) of ``rows`` seeded points of the scene's box."""
    config = scene.optimizer
    mode = make_mode(
        scene, config.mode, constraints=getattr(config, "constraints", None),
        floor=getattr(config, "floor", None),
    )  # fmt: skip
    rng = np.random.default_rng(seed)
    c = mode.candidates(rng.uniform(mode.lower, mode.upper, (rows, len(mode.lower))))
    return c.q_start, c.base


def score(evaluator: BatchedEvaluator, q, base) -> tuple[float, np.ndarray]:
    """CPU seconds and the feasibility of every candidate, in chunks of :data:`CHUNK`."""
    t = time.process_time()
    out = [
        evaluator.evaluate(q[i : i + CHUNK], base[i : i + CHUNK]).feasible
        for i in range(0, len(q), CHUNK)
    ]
    return time.process_time() - t, np.concatenate(out)


class Counter:
    """Candidates a checker screens (wraps its ``screen``)."""

    def __init__(self, checker: CollisionChecker):
        self.candidates = 0
        inner = checker.screen

        def screen(bases, s, q, dq, start, stop):
            self.candidates += len(start)
            return inner(bases, s, q, dq, start, stop)

        checker.screen = screen


def measure(path: Path, rows: int, repeats: int, seed: int, with_exact: bool) -> dict | None:
    scene = load_scene(path)
    q, base = candidates(scene, rows, seed)
    if not scene.collision_checked:
        print(f"{path.name}: collisions off in the scene: not measured")
        return None
    blind = dataclasses.replace(scene, collisions=None)
    screened, exact = BatchedEvaluator(scene), BatchedEvaluator(scene)
    exact.checker.exact = True
    counts = {"screened": Counter(screened.checker), "exact": Counter(exact.checker)}
    _ = screened.checker.clearance  # built (and the kernel compiled) before timing
    evaluators = {"off": BatchedEvaluator(blind), "screened": screened, "exact": exact}
    if not with_exact:
        del evaluators["exact"]
    best = {k: np.inf for k in evaluators}
    verdict = {}
    for _ in range(repeats):
        for k, ev in evaluators.items():
            dt, verdict[k] = score(ev, q, base)
            best[k] = min(best[k], dt)
    n = len(q)
    if not with_exact:
        best["exact"], verdict["exact"] = np.nan, verdict["screened"]
    per = {k: counts[k].candidates // repeats for k in counts}
    checkers = {"screened": screened.checker, "exact": exact.checker}
    configs = {k: checkers[k].exact_checks / max(counts[k].candidates, 1) for k in counts}
    same = np.array_equal(verdict["screened"], verdict["exact"])
    print(
        f"{path.name:28s} {n:6d} cands  screened {per['screened']:5d}"
        f"  off {best['off']:7.2f} s ({n / best['off']:6.0f}/s)"
        f"  screened {best['screened']:7.2f} s {best['screened'] / best['off']:5.2f}x"
        f" ({configs['screened']:6.1f} MuJoCo/cand)"
        f"  exact {best['exact']:7.2f} s {best['exact'] / best['off']:6.2f}x"
        f" ({configs['exact']:6.0f} MuJoCo/cand)"
        f"  verdicts screened {'==' if same else '!='} exact,"
        f" {int(np.count_nonzero(verdict['off'] & ~verdict['screened']))} collide"
    )
    return {"name": path.name, **best, "same": same}


def optimize_times(paths: list[Path]) -> None:
    """Wall and CPU time of the default ``placement optimize`` of each scene."""
    import subprocess
    import tempfile

    print("\n# default `placement optimize` (one run each, the scene's seed)")
    with tempfile.TemporaryDirectory() as tmp:
        for path in paths:
            cmd = [
                sys.executable, "-m", "placement.cli", "optimize", str(path),
                "--output", f"{tmp}/{path.stem}.yaml", "--result", f"{tmp}/{path.stem}.json",
            ]  # fmt: skip
            t0, c0 = time.perf_counter(), _child_cpu()
            subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True)
            wall, cpu = time.perf_counter() - t0, _child_cpu() - c0
            print(f"{path.name:28s} wall {wall:7.1f} s   CPU {cpu:7.1f} s")


def _child_cpu() -> float:
    import resource

    use = resource.getrusage(resource.RUSAGE_CHILDREN)
    return use.ru_utime + use.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=300, help="decision vectors per scene")
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--scenes", nargs="*", help="scene file names (default: all)")
    parser.add_argument("--optimize", action="store_true", help="also time `optimize`")
    parser.add_argument("--no-exact", action="store_true", help="skip the exact column")
    args = parser.parse_args()
    print(
        f"# bench_collisions: numpy {np.__version__}, mujoco {mujoco.__version__}, "
        f"python {platform.python_version()}, {args.rows} points per scene, seed "
        f"{args.seed}, best of {args.repeats}, CPU time"
    )
    paths = [
        p
        for p in sorted((ROOT / "scenes").glob("*.yaml"))
        if not args.scenes or p.name in args.scenes
    ]
    rows = [
        r for p in paths if (r := measure(p, args.rows, args.repeats, args.seed, not args.no_exact))
    ]
    print("\n# summary: collision-aware (screened) / off")
    for r in rows:
        ok = "<= 1.3x" if r["screened"] <= 1.3 * r["off"] else "> 1.3x"
        print(f"{r['name']:28s} {r['screened'] / r['off']:5.2f}x  ({ok})")
    if args.optimize:
        optimize_times(paths)


if __name__ == "__main__":
    main()
