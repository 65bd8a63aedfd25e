"""The robust search's cost beside the nominal search's (issue 22, item 4), in one run.

For each shipped scene (or the ones named): ``optimize`` with ``robust: none`` and with the
scene's robust setting (the default 5 mm / 0.5 deg unless the scene says otherwise), the
same seed and budget. Prints per scene the wall times and their ratio, the nominal AMMVR
of each answer, the robust answer's worst AMMVR within the tolerance and its survivable
error, and an independent check of the robust answer: ``--shifts`` installation errors
(half on the tolerance ball's surface, half inside, a seed unlike the search's) scored
by the serial reference (``evaluate_with_base`` on the written branch).

Run by hand (not a test):  python benchmarks/bench_robust.py [scene.yaml ...] [--shifts N]
Its output is pasted into docs/robust.md.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from placement.fitness.evaluation import evaluate_with_base  # noqa: E402
from placement.geometry.pose import Pose  # noqa: E402
from placement.scene.scene import load_scene  # noqa: E402
from placement.search.optimize import optimize  # noqa: E402
from placement.search.tolerance import (  # noqa: E402
    DEFAULT,
    RobustTolerance,
    kind_of,
    shift_poses,
)

CHECK_SEED = 0x5EED
"""The independent check's seed (the search's ball samples use the scene's seed)."""


def check_shifts(k: int, count: int, seed: int = CHECK_SEED) -> np.ndarray:
    """``count`` normalized errors: half on the unit sphere, half inside it, seeded."""
    rng = np.random.default_rng(seed)
    d = rng.standard_normal((count, k))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    inner = count // 2
    d[:inner] *= rng.uniform(0.0, 1.0, (inner, 1)) ** (1.0 / k)
    return d


def independent_check(scene, res, tolerance: RobustTolerance, count: int) -> tuple[int, float]:
    """(feasible shifts of ``count``, worst AMMVR) of the result's best, serial reference."""
    ev, branch = res.best.evaluation, res.best.stored.branch
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    scales = tolerance.scales(kind_of(res.config.mode))
    poses = shift_poses(base, check_shifts(len(scales), count), scales)
    ok, worst = 0, np.inf
    for i in range(count):
        e = evaluate_with_base(scene, poses[i], branch=branch, dense=False)
        ok += e.feasible
        worst = min(worst, e.fitness)
    return ok, float(worst)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenes", nargs="*", help="scene files (default: scenes/*.yaml)")
    ap.add_argument("--shifts", type=int, default=64, help="independent check's errors")
    ap.add_argument("--samples", type=int, help="multistart samples (default: the scene's)")
    ap.add_argument("--starts", type=int, help="multistart local searches")
    ap.add_argument("--iterations", type=int, help="iterations of each local search")
    args = ap.parse_args()
    files = [Path(f) for f in args.scenes] or sorted((ROOT / "scenes").glob("*.yaml"))
    print(
        f"{'scene':<24} {'mode':<5} {'t_nom':>6} {'t_rob':>6} {'ratio':>5} {'AMMVR_nom':>9} "
        f"{'AMMVR_rob':>9} {'price%':>6} {'worst_in':>8} {'survives':>15} {'check':>7}"
    )
    for f in files:
        scene = load_scene(f)
        cfg = scene.optimizer
        budget = {"samples": args.samples, "starts": args.starts}
        budget["local_iterations"] = args.iterations
        cfg = dataclasses.replace(cfg, **{k: v for k, v in budget.items() if v is not None})
        tol = cfg.robust_tolerance or DEFAULT
        # Warm-up (model loads, compiled kernels) so that neither timing pays for it.
        optimize(
            scene,
            dataclasses.replace(
                cfg, robust=None, method="multistart", samples=50, starts=1, local_iterations=2
            ),
        )
        t = time.perf_counter()
        nom = optimize(scene, dataclasses.replace(cfg, robust=None))
        t_nom = time.perf_counter() - t
        t = time.perf_counter()
        rob = optimize(scene, dataclasses.replace(cfg, robust=tol))
        t_rob = time.perf_counter() - t
        r = rob.robustness
        ok, _ = independent_check(scene, rob, tol, args.shifts)
        print(
            f"{scene.name:<24} {cfg.mode:<5} {t_nom:6.1f} {t_rob:6.1f} {t_rob / t_nom:5.2f} "
            f"{nom.best.evaluation.ammvr:9.4f} {rob.best.evaluation.ammvr:9.4f} "
            f"{r.price_pct:6.2f} {r.worst_ammvr_within:8.4f} "
            f"{r.position_mm:5.2f}mm/{r.yaw_deg:5.3f}d {ok:>3}/{args.shifts}",
            flush=True,
        )
        n = nom.robustness
        print(
            f"{'':<24} nominal answer: survives {n.position_mm:.2f} mm / {n.yaw_deg:.3f} deg, "
            f"worst within {n.worst_ammvr_within:.4f}",
            flush=True,
        )


if __name__ == "__main__":
    main()
