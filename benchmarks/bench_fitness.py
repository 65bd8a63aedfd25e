"""Fitness-evaluation benchmark: serial reference vs batched, measured side by side.

Run by hand (not a test):  python benchmarks/bench_fitness.py [--quick] [--paper-checks]
[--compare]. Its output is pasted into docs/performance.md. Section (a) prints the numpy
evaluator (the reference, ``compiled=False``) and the compiled core (numba) side by side, on
GA populations and on their feasible candidates; section (e) the cost of the checks beyond
the paper (the limits between the nodes with the acceleration and torque checks, the AMMVR
over the check points) on every shipped scene, on and off side by side, numpy and compiled;
section (f) numpy vs compiled per arm (PUMA, UR5e, IRB 2400) on all and on feasible
candidates; ``--paper-checks`` runs (a)-(d) with them off; ``--compare`` runs (a), (e) and
(f) only, ``--only-arms`` (f) alone.
"""

from __future__ import annotations

import argparse
import cProfile
import dataclasses
import pstats
import resource
import sys
import time
from pathlib import Path

import mujoco
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from placement.fitness.approximation import Tolerance  # noqa: E402
from placement.fitness.batched import BatchedEvaluator, MemoizedFitness, ParallelEvaluator  # noqa: E402
from placement.fitness.evaluators import population_fitness  # noqa: E402
from placement.robot.kinematics import ChainKinematics  # noqa: E402
from placement.scene.scene import load_scene  # noqa: E402
from placement.search.ga import GaSettings, run_ga  # noqa: E402

SCENE = ROOT / "scenes" / "paper_puma560.yaml"
PAPER_CHECKS = {"spline_limits": False, "ammvr_check_points": False}
"""The options that turn the checks beyond the paper off (the node checks of Eq. 14-16)."""


def with_options(scene, **options):
    return dataclasses.replace(scene, options=dataclasses.replace(scene.options, **options))


def search_samples(scene, count: int, seed: int):
    """Candidates as the search draws them: genes of the scene's optimizer mode, a quarter
    uniform over its box, the rest near the stored placement (q_start (M, n), base (M,))."""
    from placement.fitness.approximation import free_base
    from placement.geometry.pose import Pose
    from placement.robot.kinematics import MujocoKinematics
    from placement.search.base_modes import make_mode

    rng = np.random.default_rng(seed)
    cfg, p = scene.optimizer, scene.placement
    mode = make_mode(scene, cfg.mode, constraints=cfg.constraints, floor=cfg.floor)
    if cfg.mode == "free":
        x0 = np.asarray(p.q_start, dtype=float)
    else:
        uv = mode.spec.mount.T @ (np.asarray(p.pos) - np.array([0.0, 0.0, mode.spec.height]))
        x0 = np.array([uv[0], uv[1], 2.0 * np.arctan2(p.quat[3], p.quat[0])])
    span = mode.upper - mode.lower
    x = rng.uniform(mode.lower, mode.upper, (count, len(x0)))
    near = count - count // 4
    scale = rng.choice([0.005, 0.02, 0.08], size=(near, 1))
    x[:near] = np.clip(x0 + scale * span * rng.normal(size=(near, len(x0))), mode.lower, mode.upper)
    if cfg.mode == "free":
        kin = MujocoKinematics(scene.robot)
        bases = [free_base(scene.path, kin, xi) for xi in x]
        return x, Pose(np.array([b.pos for b in bases]), np.array([b.rot for b in bases]))
    cand = mode.candidates(x)
    return cand.q_start, cand.base


def new_checks_cost(quick: bool) -> None:
    """(e): CPU time of the batched evaluator per population, the new checks off / on,
    numpy and compiled side by side (collision-blind: the screen is the same either way)."""
    count = 200 if quick else 1000
    print(
        f"\n## (e) the checks beyond the paper, batched, {count} search-drawn candidates per "
        "scene, collision-blind, CPU time per call (best of 3)"
    )
    print(
        f"{'scene':>24} {'path':>5} {'feasible':>9} {'paper':>9} {'+limits':>9} {'+ammvr cp':>10} "
        f"{'limits x':>9} {'both x':>7}"
    )
    for path in sorted((ROOT / "scenes").glob("*.yaml")):
        scene = dataclasses.replace(load_scene(path).paths[0], collisions=None)
        q, base = search_samples(scene, count, 7)
        for tag, compiled in (("numpy", False), ("numba", True)):
            times, feasible = [], 0.0
            for opts in (PAPER_CHECKS, {"ammvr_check_points": False}, {}):
                ev = BatchedEvaluator(with_options(scene, **opts), compiled=compiled)
                ev.evaluate(q[:50], base[:50])  # warm the path cache
                best = np.inf
                for _ in range(3):
                    t = time.process_time()
                    out = ev.evaluate(q, base)
                    best = min(best, time.process_time() - t)
                times.append(best)
                feasible = out.feasible.mean()
            print(
                f"{path.stem:>24} {tag:>5} {100 * feasible:>8.1f}% {1e3 * times[0]:>7.0f}ms "
                f"{1e3 * times[1]:>7.0f}ms {1e3 * times[2]:>8.0f}ms "
                f"{times[1] / times[0]:>9.2f} {times[2] / times[0]:>7.2f}",
                flush=True,
            )


def compare_scenes(count: int) -> None:
    """(f): numpy vs compiled per arm on search-drawn candidates (collision-blind), all of
    them and the feasible ones only, CPU time, with the largest difference of the results."""
    print(
        f"\n## (f) numpy vs compiled, {count} search-drawn candidates per scene (all branches "
        "of fixed-base scenes), collision-blind, evaluations per CPU second"
    )
    print(
        f"{'scene':>20} {'cands':>6} {'feas':>5} {'all numpy':>10} {'numba':>7} {'x':>5} "
        f"{'feasible numpy':>15} {'numba':>7} {'x':>5} {'max |diff|':>10} {'verdicts':>8}"
    )
    for name in ("paper_puma560", "ur5e_dispense", "irb2400_frame_weld"):
        scene = dataclasses.replace(load_scene(ROOT / "scenes" / f"{name}.yaml").paths[0],
                                    collisions=None)  # fmt: skip
        q, base = search_samples(scene, count, 7)
        evs = [BatchedEvaluator(scene, compiled=c) for c in (False, True)]
        for ev in evs:
            ev.evaluate(q[:50], base[:50])  # warm the path cache and the kernels
        line, results = f"{name:>20} {len(q):>6}", []
        keep = None
        for rows in ("all", "feasible"):
            sel = np.arange(len(q)) if keep is None else keep
            rates = []
            for ev in evs:
                t = time.process_time()
                out = ev.evaluate(q[sel], base[sel])
                rates.append(len(sel) / (time.process_time() - t))
                results.append(out)
            if keep is None:
                keep = np.flatnonzero(results[0].feasible)
                line += f" {len(keep) / len(q):5.0%}"
            width = 10 if rows == "all" else 15
            line += f" {rates[0]:>{width}.0f} {rates[1]:7.0f} {rates[1] / rates[0]:5.2f}"
        a, b = results[0], results[1]
        diff = max(np.abs(a.fitness - b.fitness).max(), np.abs(a.node_ammvr - b.node_ammvr).max())
        same = np.array_equal(a.feasible, b.feasible) and np.array_equal(a.reason, b.reason)
        same = same and np.array_equal(a.nodes, b.nodes)
        print(line + f" {diff:10.1e} {'equal' if same else 'DIFFER':>8}", flush=True)


def compare_paths(scene, pops: np.ndarray) -> None:
    """(a'): numpy vs compiled, evaluations per CPU second, on GA populations and on the
    feasible candidates of the same populations (a whole approximation each)."""
    flat = pops.reshape(-1, pops.shape[-1])
    feas = BatchedEvaluator(scene, compiled=False).evaluate(flat).feasible
    sets = {"GA populations": list(pops), "feasible only": [flat[feas]]}
    print(f"{'':22s} {'numpy /s':>10s} {'numba /s':>10s} {'x':>6s}")
    for label, batches in sets.items():
        rates = []
        for compiled in (False, True):
            ev = BatchedEvaluator(scene, compiled=compiled)
            ev.evaluate(batches[0][:50])  # warm the path cache and the kernels
            t = time.process_time()
            n = sum(len(ev.evaluate(b).fitness) for b in batches)
            rates.append(n / (time.process_time() - t))
        print(f"{label:22s} {rates[0]:10.0f} {rates[1]:10.0f} {rates[1] / rates[0]:6.2f}")


def with_tolerance(scene, position: float, orientation: float):
    tol = Tolerance(position, orientation)
    return dataclasses.replace(scene, options=dataclasses.replace(scene.options, tolerance=tol))


def recorded_populations(scene, population: int, generations: int, seed: int) -> np.ndarray:
    """The populations an actual GA run submits (a realistic feasible/infeasible mix)."""
    ev = BatchedEvaluator(scene)
    seen: list[np.ndarray] = []

    def fitness(x: np.ndarray) -> np.ndarray:
        seen.append(x.copy())
        return ev.evaluate(x).fitness

    settings = GaSettings(
        population=population, generations=generations, seed=seed, mutation=0.1, stall=10**6
    )
    run_ga(fitness, scene.robot.lower, scene.robot.upper, settings)
    return np.stack(seen)  # (G, P, n)


def rate(fn, batches) -> tuple[float, float]:
    """Evaluations per second and the total time of fn over the batches."""
    t = time.perf_counter()
    n = 0
    for b in batches:
        fn(b)
        n += len(b)
    dt = time.perf_counter() - t
    return n / dt, dt


def ga_run(scene, fitness, generations=500, mutation=None):
    """A GA run with the scene's optimizer settings (Table 1, simulation 1), no stall stop."""
    cfg = scene.optimizer
    settings = GaSettings(
        population=cfg.population,
        generations=generations,
        crossover=cfg.crossover,
        mutation=mutation or cfg.mutation,
        seed=cfg.seed,
        stall=10**6,
    )
    t = time.perf_counter()
    res = run_ga(fitness, scene.robot.lower, scene.robot.upper, settings)
    return time.perf_counter() - t, res


def c_level_cost(scene, rows: int = 20000) -> tuple[float, float]:
    """Seconds per mj_kinematics + mj_comPos + mj_jacSite: a plain loop and MuJoCo batch."""
    robot = scene.robot
    m, d = robot.model, mujoco.MjData(robot.model)
    q = np.random.default_rng(0).uniform(robot.lower, robot.upper, (rows, robot.n))
    jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    t = time.perf_counter()
    for qi in q[:5000]:
        d.qpos[robot.qpos_adr] = qi
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_jacSite(m, d, jp, jr, robot.site_id)
    loop = (time.perf_counter() - t) / 5000
    import mujoco.batch as mb

    out = {}
    for nthread in (1, 2):
        b = mb.Batch(m, rows, nthread=nthread)
        b.forward(stage=0)
        qpos = b.bind("qpos")
        qpos[:, robot.qpos_adr] = q
        t = time.perf_counter()
        for _ in range(5):
            b.forward(stage=0)
            pts = b.bind("site_xpos")[:, robot.site_id]
            b.jac(m.site_bodyid[robot.site_id], pts)
        out[nthread] = (time.perf_counter() - t) / (5 * rows)
    return loop, out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="small sizes, for a smoke run")
    ap.add_argument(
        "--paper-checks", action="store_true",
        help="(a)-(d) with the node checks alone (no limits between the nodes, AMMVR at the nodes)",
    )  # fmt: skip
    ap.add_argument("--only-new-checks", action="store_true", help="section (e) alone")
    ap.add_argument("--compare", action="store_true", help="sections (a), (e) and (f) only")
    ap.add_argument("--only-arms", action="store_true", help="section (f) alone")
    ap.add_argument("--only-ga", action="store_true", help="section (a') alone")
    args = ap.parse_args()
    if args.only_ga:
        scene = load_scene(SCENE)
        pops = recorded_populations(scene, 200, 10 if args.quick else 60, seed=7)
        picks = pops[np.random.default_rng(0).choice(len(pops), size=5 if args.quick else 10,
                                                     replace=False)]  # fmt: skip
        print(f"## (a') numpy vs compiled core, {len(picks)} GA-run populations of 200, "
              f"{SCENE.name}, CPU time")  # fmt: skip
        compare_paths(scene, picks)
        return
    if args.only_arms:
        compare_scenes(300 if args.quick else 1000)
        return
    if args.only_new_checks:
        new_checks_cost(args.quick)
        return
    gens = 20 if args.quick else 500
    scene = load_scene(SCENE)
    if args.paper_checks:
        scene = with_options(scene, **PAPER_CHECKS)
    print(
        f"# bench_fitness on {SCENE.name}: tolerance {scene.tolerance.position * 1e3:g} mm / "
        f"{np.degrees(scene.tolerance.orientation):g} deg, numpy {np.__version__}, "
        f"mujoco {mujoco.__version__}"
    )

    # (a) serial vs batched on the populations of a real GA run.
    pops = recorded_populations(scene, 200, 10 if args.quick else 60, seed=7)
    rng = np.random.default_rng(0)
    picks = pops[rng.choice(len(pops), size=5 if args.quick else 10, replace=False)]
    feas = np.mean(population_fitness(scene, picks.reshape(-1, 6), evaluator="batched") > 0)
    serial_rate, _ = rate(lambda b: population_fitness(scene, b, evaluator="serial"), picks)
    ev = BatchedEvaluator(scene)
    ev.evaluate(picks[0])  # warm the path cache as a GA run would
    batched_rate, _ = rate(lambda b: ev.evaluate(b), picks)
    print(
        "\n## (a) evaluations per second, GA-run populations of 200 "
        f"({len(picks)} generations sampled, {100 * feas:.1f}% feasible)"
    )
    print(f"serial (mj_jacSite per call)   {serial_rate:10.0f} /s")
    print(f"batched (one call per pop.)    {batched_rate:10.0f} /s")
    print(f"ratio batched / serial         {batched_rate / serial_rate:10.1f} x")
    print("\n## (a') numpy vs compiled core, the same populations, CPU time")
    compare_paths(scene, picks)
    if args.compare:
        new_checks_cost(args.quick)
        compare_scenes(300 if args.quick else 1000)
        return

    # (b) a full 200 x 500 GA run, three ways, and the peak memory.
    cfg = scene.optimizer
    print(
        f"\n## (b) full GA run {cfg.population} x {gens}, the scene's settings (p_c "
        f"{cfg.crossover}, p_m {cfg.mutation}, seed {cfg.seed}, no stall stop), wall time"
    )
    ev = BatchedEvaluator(scene)
    t_plain, res = ga_run(scene, lambda x: ev.evaluate(x).fitness, generations=gens)
    print(f"batched                        {t_plain:8.2f} s   best AMMVR {res.best_fitness:.6f}")
    ev = BatchedEvaluator(scene)
    memo = MemoizedFitness(lambda q, b: ev.evaluate(q, b).fitness)
    t_memo, res_m = ga_run(scene, memo, generations=gens)
    print(
        f"batched + memo                 {t_memo:8.2f} s   best AMMVR {res_m.best_fitness:.6f}"
        f"   ({memo.hits} of {res_m.evaluations} looked up)"
    )
    with ParallelEvaluator(scene, 2) as par:
        memo2 = MemoizedFitness(par.fitness)
        t_par, res_p = ga_run(scene, memo2, generations=gens)
    print(f"batched + memo, 2 processes    {t_par:8.2f} s   best AMMVR {res_p.best_fitness:.6f}")
    same = res.best_fitness == res_m.best_fitness == res_p.best_fitness
    print(f"same result all three ways     {same}")
    ev = BatchedEvaluator(scene)
    memo = MemoizedFitness(lambda q, b: ev.evaluate(q, b).fitness)
    t_hi, res_hi = ga_run(scene, memo, generations=gens, mutation=0.1)
    print(
        f"batched + memo, p_m 0.1        {t_hi:8.2f} s   best AMMVR {res_hi.best_fitness:.6f}"
        "   (more feasible members: more nodes to place)"
    )
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak RSS                       {rss:8.0f} MiB")

    # (c) cost vs tolerance, and vs population size.
    print("\n## (c1) cost vs tolerance (the populations of (a), batched)")
    print(f"{'tolerance':>22} {'nodes/eval (feasible)':>22} {'evals/s':>10} {'feasible':>9}")
    flat = picks.reshape(-1, 6)
    for pos_mm, ori_deg in ((1.0, 0.1), (0.1, 0.01), (0.01, 0.001)):
        sc = with_tolerance(scene, pos_mm * 1e-3, np.radians(ori_deg))
        ev = BatchedEvaluator(sc)
        ev.evaluate(flat[:200])
        t = time.perf_counter()
        out = ev.evaluate(flat)
        r = len(flat) / (time.perf_counter() - t)
        nodes = out.nodes[out.feasible].mean() if out.feasible.any() else float("nan")
        print(
            f"{pos_mm:>8g} mm / {ori_deg:<6g} deg {nodes:>22.1f} {r:>10.0f} "
            f"{100 * out.feasible.mean():>8.1f}%"
        )
    print("\n## (c2) cost vs population size (batched, random mix from (a))")
    ev = BatchedEvaluator(scene)
    ev.evaluate(flat[:200])
    for size in (50, 100, 200, 500, 1000, 2000):
        batch = flat[rng.choice(len(flat), size=size, replace=size > len(flat))]
        reps = max(1, 2000 // size)
        t = time.perf_counter()
        for _ in range(reps):
            ev.evaluate(batch)
        r = size * reps / (time.perf_counter() - t)
        print(f"population {size:>5}: {r:10.0f} evals/s")

    # (d) where the time goes, and the floor.
    print("\n## (d) profile of the batched evaluator (GA-run populations)")
    ev = BatchedEvaluator(scene)
    ev.evaluate(flat[:200])
    rows = {"n": 0, "calls": 0}
    run = ev.kin._run

    def counted(q, with_jac):
        rows["n"] += len(q)
        rows["calls"] += 1
        return run(q, with_jac)

    ev.kin._run = counted
    prof = cProfile.Profile()
    prof.enable()
    for b in picks:
        ev.evaluate(b)
    prof.disable()
    stats = pstats.Stats(prof)
    total = sum(v[2] for v in stats.stats.values() if v[2] == v[2])  # tottime
    kin = sum(v[2] for k, v in stats.stats.items() if k[2] in ("_run", "counted"))
    lin = sum(v[2] for k, v in stats.stats.items() if k[2] in ("svd", "inv", "solve"))
    ik = sum(v[2] for k, v in stats.stats.items() if k[0].endswith("ik.py"))
    print(f"kinematics (chain FK/J)        {100 * kin / total:5.1f}% of the time")
    print(f"linear algebra (inv/solve/svd) {100 * lin / total:5.1f}%")
    print(f"closed-form IK                 {100 * ik / total:5.1f}%")
    print(f"the rest (numpy glue, Python)  {100 * (total - kin - lin - ik) / total:5.1f}%")
    n_eval = picks.shape[0] * picks.shape[1]
    per_eval = rows["n"] / n_eval
    loop, batch = c_level_cost(scene)
    print(
        f"kinematic rows per evaluation  {per_eval:8.1f} ({rows['calls'] / len(picks):.1f} "
        "vectorized calls per population)"
    )
    print(f"mj_kinematics+mj_jacSite, Python loop    {loop * 1e6:6.2f} us/row")
    print(f"mujoco.batch forward+jac, 1 thread       {batch[1] * 1e6:6.2f} us/row")
    print(f"mujoco.batch forward+jac, 2 threads      {batch[2] * 1e6:6.2f} us/row")
    chain = ChainKinematics(scene.robot)
    q = rng.uniform(scene.robot.lower, scene.robot.upper, (5000, 6))
    t = time.perf_counter()
    for _ in range(10):
        chain.forward_jacobian(q)
    chain_row = (time.perf_counter() - t) / 50000
    print(f"numpy chain FK+J (5000 rows)             {chain_row * 1e6:6.2f} us/row")
    print(
        f"floor at the batch C cost: {per_eval * batch[1] * 1e6:.0f} us/eval "
        f"= {1 / (per_eval * batch[1]):.0f} evals/s on one core; measured {batched_rate:.0f}"
    )
    new_checks_cost(args.quick)
    compare_scenes(300 if args.quick else 1000)


if __name__ == "__main__":
    main()
