"""Evaluations per second by arm and IK family, measured side by side in one run.

For each floor-mode scene: uniform samples of its floor region and yaw range (seeded), every
IK branch's start configuration at each (what the default search screens), scored by the
batched evaluator in chunks of 400 candidates, and a subset by the serial reference. Each
scene is also solved by damped Newton (``ik: newton``), the path of an arm with no closed
form (the URDF UR5e of the tests has none). "blind/s" scores the same candidates with the
collision check off: the IK and the approximation alone, comparable across arms, where the
collision check's cost depends on the cell. Every rate is measured twice, side by side: the
numpy evaluator (``compiled=False``, the reference) and the compiled core (numba).

Run by hand (not a test):  python benchmarks/bench_arms.py [--samples N]
Its output is pasted into docs/performance.md.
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

from placement.fitness.batched import BatchedEvaluator  # noqa: E402
from placement.fitness.evaluation import evaluate_at  # noqa: E402
from placement.robot.kinematics import MujocoKinematics  # noqa: E402
from placement.scene.scene import load_scene  # noqa: E402
from placement.search.base_modes import make_mode  # noqa: E402

SCENES = [
    ("pipe_weld_puma560", "scenes/pipe_weld_puma560.yaml", False),
    ("pipe_weld_puma560 (newton)", "scenes/pipe_weld_puma560.yaml", True),
    ("ur5e_dispense", "scenes/ur5e_dispense.yaml", False),
    ("ur5e_dispense (newton)", "scenes/ur5e_dispense.yaml", True),
    ("irb2400_frame_weld", "scenes/irb2400_frame_weld.yaml", False),
    ("irb2400_frame_weld (newton)", "scenes/irb2400_frame_weld.yaml", True),
    ("ur5e URDF (tests/data)", "tests/data/ur5e_urdf_scene.yaml", False),
]
CHUNK = 400


def as_newton(scene):
    """The scene solved by damped Newton (no branch names: one branch by continuity)."""
    placement = dataclasses.replace(scene.placement, branch=None)
    others = tuple(
        dataclasses.replace(p, ik="newton", placement=dataclasses.replace(p.placement, branch=None))
        for p in scene.other_paths
    )
    return dataclasses.replace(scene, ik="newton", placement=placement, other_paths=others)


def candidates(scene, samples: int, seed: int):
    """Start configurations and bases of uniform floor samples (every branch)."""
    mode = make_mode(scene, "floor", floor=scene.optimizer.floor)
    rng = np.random.default_rng(seed)
    x = rng.uniform(mode.lower, mode.upper, (samples, len(mode.lower)))
    c = mode.candidates(x)
    return c.q_start, c.base


def batched_rate(scene, q, base, compiled: bool) -> tuple[float, int]:
    """Evaluations per CPU second of the batched evaluator, and the feasible count."""
    ev = BatchedEvaluator(scene, compiled=compiled)
    ev.evaluate(q[:50], base[:50])  # warm the path cache (and the kernels), as a search does
    t = time.process_time()
    feasible = 0
    for i in range(0, len(q), CHUNK):
        feasible += int(ev.evaluate(q[i : i + CHUNK], base[i : i + CHUNK]).feasible.sum())
    return len(q) / (time.process_time() - t), feasible


def measure(scene, q, base, serial: int) -> dict[str, float]:
    out: dict[str, float] = {}
    blind_scene = dataclasses.replace(scene, collisions=None)
    # Equal work per candidate: the collision-blind feasible ones only (a full
    # approximation each), and the nodes they need.
    res = BatchedEvaluator(blind_scene).evaluate(q, base)
    keep = np.flatnonzero(res.feasible)
    for tag, compiled in (("numpy", False), ("numba", True)):
        out[f"batched_{tag}"], feasible = batched_rate(scene, q, base, compiled)
        out[f"blind_{tag}"], _ = batched_rate(blind_scene, q, base, compiled)
        out[f"full_{tag}"] = (
            batched_rate(blind_scene, q[keep], base[keep], compiled)[0] if keep.size else np.nan
        )
    nodes = float(res.nodes[keep].mean()) if keep.size else np.nan
    kin = MujocoKinematics(scene.robot)
    idx = np.linspace(0, len(q) - 1, min(serial, len(q))).astype(int)
    t = time.process_time()
    for i in idx:
        evaluate_at(scene, q[i], base[i], kinematics=kin, dense=False)
    out["serial"] = len(idx) / (time.process_time() - t)
    out["nodes"], out["feasible"] = nodes, feasible / len(q)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=1500, help="floor samples per scene")
    parser.add_argument("--serial", type=int, default=60, help="serial evaluations per scene")
    parser.add_argument("--no-newton", action="store_true", help="skip the (newton) rows")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rows = []
    for name, rel, newton in SCENES:
        if newton and args.no_newton:
            continue
        path = ROOT / rel
        if not path.is_file():
            print(f"{name}: {rel} not found, skipped")
            continue
        scene = as_newton(load_scene(path)) if newton else load_scene(path)
        q, base = candidates(scene, args.samples, args.seed)
        r = measure(scene, q, base, args.serial)
        family = type(scene.closed_form).__name__ if scene.closed_form else "NewtonIK"
        rows.append((name, family, len(q), r))
    print("\nevaluations per CPU second; numpy = compiled=False (the reference), numba = the "
          "compiled core, x = numba / numpy")  # fmt: skip
    head = f"{'scene':30s} {'IK':10s} {'cands':>6s} {'feas':>5s}"
    for part in ("shipped", "blind", "feasible"):
        head += f" {part + ' numpy':>14s} {'numba':>7s} {'x':>5s}"
    print(head + f" {'nodes':>5s} {'serial/s':>9s}")
    for name, family, n, r in rows:
        line = f"{name:30s} {family:10s} {n:6d} {r['feasible']:5.0%}"
        for part in ("batched", "blind", "full"):
            a, b = r[f"{part}_numpy"], r[f"{part}_numba"]
            line += f" {a:14.0f} {b:7.0f} {b / a:5.2f}"
        print(line + f" {r['nodes']:5.1f} {r['serial']:9.1f}")


if __name__ == "__main__":
    main()
