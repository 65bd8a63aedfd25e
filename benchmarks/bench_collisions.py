"""Collision-aware vs collision-blind cost, measured side by side in one run.

Run by hand (not a test):  python benchmarks/bench_collisions.py [--repeats 3]
Its output is pasted into docs/performance.md.

For each shipped scene whose fitness checks collisions:

- (a) evaluations per second of :class:`placement.fitness.evaluators.PopulationFitness`
  (batched evaluator and memo, as a search uses it) on a fixed seeded population: the
  candidate batches a seeded collision-blind GA run submits, replayed into a fresh
  evaluator of the blind problem (``collisions=None``) and of the scene as loaded;
- (b) a whole seeded GA run, ``placement.api.optimize(scene, method="ga", ...)``, blind
  vs aware, with explicit budgets;
- the screen's work: candidates screened, MuJoCo configurations per candidate;
- (a) also per screen of :class:`placement.fitness.collision.CollisionChecker`, side by
  side: ``mujoco`` (bisection with MuJoCo alone, the default), ``prefilter`` (the sphere
  bound of :mod:`placement.fitness.clearance` skips MuJoCo where it clears the margin)
  and ``bounded`` (pieces of motion certified by the bound, MuJoCo on the rest), with
  whether their verdicts agree.

Each figure is the best of ``--repeats`` runs, blind and aware interleaved, in CPU time of
this process (``time.process_time``: other processes on the machine barely move it).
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

from placement.api import optimize  # noqa: E402
from placement.fitness import collision  # noqa: E402
from placement.fitness.evaluators import PopulationFitness  # noqa: E402
from placement.scene.scene import load_scene  # noqa: E402

# Scene, GA budget (population, generations, seed).
RUNS = (
    ("paper_puma560.yaml", 60, 30, 5),
    ("paper_puma560.yaml", 200, 100, 1),
    ("pipe_weld_puma560.yaml", 60, 60, 0),
    ("ur5e_dispense.yaml", 60, 30, 0),
    ("irb2400_frame_weld.yaml", 60, 30, 0),
)
SCREENS = {"mujoco": (False, False), "prefilter": (True, False), "bounded": (False, True)}
"""CollisionChecker (prefilter, bounded) of each screen measured in (a)."""


def recorded_batches(scene, population: int, generations: int, seed: int) -> list:
    """The (q_start, base) batches a seeded blind GA run hands to its PopulationFitness."""
    batches = []
    original = PopulationFitness.__call__

    def record(self, q_start, base=None):
        batches.append((np.array(q_start, copy=True), base))
        return original(self, q_start, base)

    PopulationFitness.__call__ = record
    try:
        optimize(
            dataclasses.replace(scene, collisions=None), method="ga", population=population,
            generations=generations, seed=seed, stall=10**6,
        )  # fmt: skip
    finally:
        PopulationFitness.__call__ = original
    return batches


def replay_rate(problem, batches, screen: str = "mujoco") -> tuple[float, float, np.ndarray]:
    """Evaluations per CPU second, CPU seconds and the fitness values of a fresh
    PopulationFitness (its collision checker and clearance bound built beforehand) over
    the batches, with the given screen."""
    cls = collision.CollisionChecker
    saved = (cls.prefilter, cls.bounded)
    cls.prefilter, cls.bounded = SCREENS[screen]
    try:
        score = PopulationFitness(problem)
        if score.checker is not None:
            _ = score.checker.clearance
        t = time.process_time()
        n, out = 0, []
        for q, base in batches:
            out.append(np.asarray(score(q, base), dtype=float).ravel())
            n += len(q)
        dt = time.process_time() - t
    finally:
        cls.prefilter, cls.bounded = saved
    return n / dt, dt, np.concatenate(out)


class ScreenCount:
    """Counts the candidates screened and the configurations MuJoCo checked."""

    def __init__(self):
        self.candidates = self.configurations = 0
        self._screen = collision.CollisionChecker.screen
        self._points = collision.CollisionChecker._screen_points

    def __enter__(self):
        count = self

        def screen(checker, bases, s, q, dq, start, stop):
            count.candidates += len(start)
            return count._screen(checker, bases, s, q, dq, start, stop)

        def points(checker, cand, *rest):
            count.configurations += len(cand)
            return count._points(checker, cand, *rest)

        collision.CollisionChecker.screen = screen
        collision.CollisionChecker._screen_points = points
        return self

    def __exit__(self, *exc):
        collision.CollisionChecker.screen = self._screen
        collision.CollisionChecker._screen_points = self._points


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--scenes", nargs="*", help="scene file names (default: all of RUNS)")
    parser.add_argument("--no-ga", action="store_true", help="only (a), not the GA runs (b)")
    args = parser.parse_args()
    print(
        f"# bench_collisions: numpy {np.__version__}, mujoco {mujoco.__version__}, "
        f"python {platform.python_version()}, best of {args.repeats}"
    )
    for path in sorted((ROOT / "scenes").glob("*.yaml")):
        if not load_scene(path).collision_checked:
            print(f"{path.name}: collision-blind (no cell with collision geometry): not measured")
    seen = set()
    rows = []
    for name, population, generations, seed in RUNS:
        if args.scenes and name not in args.scenes:
            continue
        scene = load_scene(ROOT / "scenes" / name)
        if not scene.collision_checked:
            continue
        blind = dataclasses.replace(scene, collisions=None)
        opts = scene.collisions
        print(
            f"\n## {name}: collisions {opts.samples_per_segment} samples/segment + every "
            f"{collision.REPLAY_STEP * 1e3:g} ms, screen ratio {opts.screen_ratio:g}"
        )
        if name not in seen:
            seen.add(name)
            batches = recorded_batches(scene, population, generations, seed)
            total = sum(len(q) for q, _ in batches)
            rate = {"blind": [], **{k: [] for k in SCREENS}}
            fit = {}
            for _ in range(args.repeats):
                r, _, fit["blind"] = replay_rate(blind, batches)
                rate["blind"].append(r)
                for k in SCREENS:
                    r, _, fit[k] = replay_rate(scene, batches, k)
                    rate[k].append(r)
            b = max(rate["blind"])
            print(
                f"(a) PopulationFitness, {len(batches)} batches / {total} candidates of a blind "
                f"GA run ({population} x {generations}, seed {seed})"
            )
            print(f"    blind                {b:9.0f} evals/s")
            for k in SCREENS:
                a = max(rate[k])
                same = np.array_equal(fit[k] > 0, fit["mujoco"] > 0)
                print(
                    f"    aware, {k:13s} {a:9.0f} evals/s   cost ratio aware/blind {b / a:5.2f}"
                    f"   verdicts {'=' if same else '!='} mujoco's"
                )
        if args.no_ga:
            continue
        wall = {"blind": [], "aware": []}
        best = {}
        with ScreenCount() as count:
            for _ in range(args.repeats):
                for label, problem in (("blind", blind), ("aware", scene)):
                    t = time.process_time()
                    res = optimize(
                        problem, method="ga", population=population, generations=generations,
                        seed=seed,
                    )  # fmt: skip
                    wall[label].append(time.process_time() - t)
                    best[label] = res
        b, a = min(wall["blind"]), min(wall["aware"])
        per = count.configurations / max(count.candidates, 1)
        print(
            f"(b) GA run {population} x {generations}, seed {seed} "
            f"({best['aware'].evaluations} evaluations), CPU time of the whole run"
        )
        for label, t in (("blind", b), ("collision-aware", a)):
            ev = best["blind" if label == "blind" else "aware"].best.evaluation
            print(f"    {label:20s} {t:7.2f} s   best AMMVR {ev.fitness:.6f}")
        print(f"    cost ratio aware/blind {a / b:7.2f}")
        print(
            f"    screened {count.candidates // args.repeats} candidates per run, "
            f"{per:.1f} MuJoCo configurations each"
        )
        rows.append((name, population, generations, seed, b, a))
    print("\n## summary: whole GA runs, collision-aware / blind")
    for name, population, generations, seed, b, a in rows:
        print(f"{name:24s} {population:4d} x {generations:<4d} seed {seed}: {a / b:5.2f} x")


if __name__ == "__main__":
    main()
