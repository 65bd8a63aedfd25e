"""How reliably each search method finds the best placement: methods x scenes x seeds.

    python benchmarks/search_reliability.py                 # the table (uses best_known.json)
    python benchmarks/search_reliability.py --best-known    # the long search behind it
    python benchmarks/search_reliability.py --verdict --seeds 3 --out v.jsonl  # per-seed verdicts

Each run is `placement.api.optimize(scene, method=M, seed=S)` with the scene's own settings
(multistart: the scene's section; ga and de: their defaults, population 200 and at most
``--generations`` generations, stall 100). The score of a run is the AMMVR of its best
placement (the serial reference, as `placement evaluate` gives it) over the best AMMVR
known for the scene. Printed per scene and method: the median and the worst of that
fraction over the seeds, how many seeds reached 99 %, the median evaluations and wall time.
For scenes that check collisions, the cost of the collision-aware multistart over the
blind one (same seed, collisions off) is printed too.

The best known value per scene (``benchmarks/best_known.json``) comes from ``--best-known``:
multistart runs with ``--factor`` x the default samples and starts and twice the local
iterations over ``--best-seeds`` (and one DE run of 200 x 500 with ``--de``), each through
the library's workflow (search, validate, fall back): only placements that pass
``placement validate`` count (the constrained best known, issue 16); every run, the
command and the earlier unconstrained value (``previous``) are stored.

``--verdict`` runs the command line, ``placement optimize SCENE --seed S`` with the scene's
own settings (written to a scratch folder, never in place), for the shipped scenes and the
benchmark scenes (``benchmarks/scenes/``): per run, the exit code (0 written, 1 not), the
AMMVR written (over the nodes and check points), its fraction of the constrained best
known, validate's verdict, the note when a runner-up was written, and the diagnosis when
nothing was; one JSON line per run in ``--out``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from placement.api import load_scene, optimize
from placement.search.config import OptimizerConfig, multistart_budget

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("paper_puma560", "pipe_weld_puma560", "cut_contour_puma560")
BENCH_SCENES = ROOT / "benchmarks" / "scenes"
BEST_KNOWN = ROOT / "benchmarks" / "best_known.json"
REACHED = 0.99


def one(scene, method: str, seed: int, generations: int) -> tuple[float, int, float]:
    """(AMMVR, evaluations, wall time [s]) of one run."""
    opts = {} if method == "multistart" else {"population": 200, "generations": generations}
    t0 = time.perf_counter()
    res = optimize(scene, method=method, seed=seed, **opts)
    return res.best.evaluation.ammvr, res.evaluations, time.perf_counter() - t0


def _budget(scene, factor: int) -> dict:
    """``factor`` x the default multistart budget of the scene's mode (samples, starts),
    twice its local iterations."""
    dim = 6 if scene.optimizer.mode == "free" else 3
    samples, starts, iterations = multistart_budget(OptimizerConfig(), dim)
    return {"samples": samples * factor, "starts": starts * factor,
            "local_iterations": 2 * iterations}  # fmt: skip


def _previous(entry: dict) -> dict:
    """The ``previous`` field of a rewritten entry: the old unconstrained entry itself, or
    the one a constrained entry carries already (kept, not dropped)."""
    if not entry:
        return {}
    if not entry.get("constrained"):
        return {"previous": entry}
    return {"previous": entry["previous"]} if "previous" in entry else {}


def best_known(names: list[str], factor: int, seeds: list[int], de: bool) -> None:
    """The long search: writes benchmarks/best_known.json.

    Every run is the library's workflow (search, validate, the best passing basin), so the
    value stored is the best AMMVR (over the nodes and check points, as reported) of a
    placement that passes ``placement validate``; a run whose placements all fail is
    recorded with ``passed: false`` and does not count. The best of the runs and of the
    values already stored that pass (a per-seed run of ``--verdict`` may be better) wins.
    """
    known = json.loads(BEST_KNOWN.read_text()) if BEST_KNOWN.is_file() else {}
    for name in names:
        scene = load_scene(scene_file(name))
        runs = []
        for seed in seeds:
            budget = _budget(scene, factor)
            r = optimize(scene, method="multistart", seed=seed, **budget)
            passed = bool(r.validation is not None and r.validation.passed)
            ev = r.best.evaluation
            verdict = r.validation.to_dict() if r.validation is not None else {}
            runs.append(
                {
                    "method": f"multistart x{factor}",
                    "seed": seed,
                    **budget,
                    "ammvr": ev.ammvr if r.feasible else None,
                    "node_ammvr": ev.node_ammvr if r.feasible else None,
                    "passed": passed,
                    "chosen": verdict.get("chosen"),
                    "base_pos": [float(v) for v in ev.base_pos] if r.feasible else None,
                }
            )
            print(f"{name}: multistart x{factor} seed {seed}: {runs[-1]['ammvr']} "
                  f"passed={passed}", flush=True)  # fmt: skip
        if de:
            r = optimize(scene, method="de", seed=seeds[0], population=200, generations=500)
            passed = bool(r.validation is not None and r.validation.passed)
            runs.append({"method": "de 200x500", "seed": seeds[0],
                         "ammvr": r.best.evaluation.ammvr if r.feasible else None,
                         "passed": passed})  # fmt: skip
        entry = known.get(name, {})
        old = [x for x in entry.get("runs", []) if x.get("passed") and x.get("ammvr")]
        good = [x for x in runs + old if x["passed"] and x["ammvr"] is not None]
        if not good:
            known[name] = {"ammvr": None, "found_by": "no run passes validate", "runs": runs}
        else:
            top = max(good, key=lambda x: x["ammvr"])
            known[name] = {
                "ammvr": top["ammvr"],
                "found_by": f"{top['method']}, seed {top['seed']}",
                "constrained": True,
                **_previous(entry),
                "runs": [*old, *runs],
                "command": f"python benchmarks/search_reliability.py --best-known --factor "
                f"{factor} --best-seeds {' '.join(map(str, seeds))} --scenes {name}",
            }
        BEST_KNOWN.write_text(json.dumps(known, indent=2) + "\n")


XARM6 = "xarm6_pybullet"
"""The third-party URDF arm: pybullet_data's xArm6 as installed (no edits), the circle of
tests/data/arm6_scene.yaml, floor mode (the scene of tests/test_urdf.py, seed 1 there)."""


def xarm6_scene() -> Path:
    """Writes the xArm6 scene (:data:`XARM6`) into the temporary folder (the URDF's path
    is this machine's) and returns it."""
    import yaml

    try:
        import pybullet_data
    except ImportError:
        raise SystemExit(f"--scenes {XARM6}: needs pybullet (pip install pybullet)") from None
    raw = yaml.safe_load((ROOT / "tests" / "data" / "arm6_scene.yaml").read_text())
    raw.pop("base")
    raw["name"] = XARM6
    urdf = Path(pybullet_data.getDataPath()) / "xarm" / "xarm6_robot.urdf"
    raw["robot"] = {
        "model": str(urdf),
        "ik": "newton",
        "tcp": {"link": "link6", "pos": [0, 0, 0.05]},
    }
    region = {"box": {"x": [-0.3, 0.1], "y": [-0.4, 0.4]}}
    raw["optimizer"] = {
        "method": "multistart",
        "mode": "floor",
        "seed": 0,
        "floor": {"height": 0.0, "region": region},
    }
    out = Path(tempfile.gettempdir()) / f"{XARM6}.yaml"
    out.write_text(yaml.safe_dump(raw, sort_keys=False))
    return out


def scene_file(name: str) -> Path:
    """A shipped scene (scenes/NAME.yaml), a benchmark scene (benchmarks/scenes/NAME.yaml)
    or the generated xArm6 scene (:data:`XARM6`)."""
    if name == XARM6:
        return xarm6_scene()
    for folder in (ROOT / "scenes", BENCH_SCENES):
        if (folder / f"{name}.yaml").is_file():
            return folder / f"{name}.yaml"
    raise SystemExit(f"--scenes: no scene {name!r} in scenes/ or benchmarks/scenes/")


def verdict_run(name: str, seed: int, work: Path) -> dict:
    """One default ``placement optimize`` run of a scene (written into ``work``)."""
    src = scene_file(name)
    out, result = work / f"{name}_s{seed}.yaml", work / f"{name}_s{seed}.json"
    cmd = [sys.executable, "-m", "placement.cli", "optimize", str(src), "--seed", str(seed),
           "--output", str(out), "--result", str(result), "--quiet"]  # fmt: skip
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
    row = {"scene": name, "seed": seed, "exit": proc.returncode,
           "wall_s": time.perf_counter() - t0, "written": out.is_file()}  # fmt: skip
    if result.is_file():
        res = json.loads(result.read_text())
        v = res.get("validation") or {}
        row.update(ammvr=res.get("ammvr"), passed=v.get("passed"), chosen=v.get("chosen"),
                   note=v.get("note"), failed=v.get("failed"),
                   diagnosis=(v.get("diagnosis") or {}).get("fixes"),
                   binds=(v.get("diagnosis") or {}).get("binds"))  # fmt: skip
    else:  # nothing written: the verdict and the diagnosis are on stderr
        lines = proc.stderr.splitlines()
        row["binds"] = next((ln.strip() for ln in lines if "binds:" in ln), None)
        row["diagnosis"] = [ln.strip() for ln in lines if "fix:" in ln]
    row["stdout"], row["stderr"] = proc.stdout, proc.stderr
    return row


def verdicts(names: list[str], seeds: list[int], out: Path) -> None:
    """The per-seed table of ``--verdict`` (one JSON line per run appended to ``out``)."""
    known = json.loads(BEST_KNOWN.read_text()) if BEST_KNOWN.is_file() else {}
    print("| scene | seed | exit | AMMVR | % of best known | verdict |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            for seed in seeds:
                row = verdict_run(name, seed, Path(tmp))
                with out.open("a") as f:
                    f.write(json.dumps(row) + "\n")
                best = known.get(name, {}).get("ammvr")
                frac = (
                    f"{100 * row['ammvr'] / best:.2f}"
                    if best and row.get("ammvr") and row["written"]
                    else "-"
                )
                ammvr = f"{row['ammvr']:.6f}" if row.get("ammvr") else "-"
                verdict = "passed" if row.get("passed") else f"failed ({row.get('binds')})"
                print(f"| {name} | {seed} | {row['exit']} | {ammvr} | {frac} | {verdict} |",
                      flush=True)  # fmt: skip


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenes", nargs="+", default=list(SCENES))
    p.add_argument("--methods", nargs="+", default=["multistart", "ga", "de"])
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--generations", type=int, default=170, help="ga/de budget (x 200)")
    p.add_argument("--best-known", action="store_true", help="run the long search instead")
    p.add_argument("--factor", type=int, default=5, help="--best-known's budget factor")
    p.add_argument("--best-seeds", type=int, nargs="+", default=[100, 101])
    p.add_argument("--de", action="store_true", help="--best-known: also one DE 200 x 500 run")
    p.add_argument("--verdict", action="store_true", help="per-seed `placement optimize` runs")
    p.add_argument("--seed-list", type=int, nargs="+", help="--verdict: these seeds")
    p.add_argument("--out", type=Path, default=Path("verdicts.jsonl"), help="--verdict's log")
    args = p.parse_args()
    if args.verdict:
        verdicts(args.scenes, args.seed_list or list(range(args.seeds)), args.out)
        return
    if args.best_known:
        best_known(args.scenes, args.factor, args.best_seeds, args.de)
        return
    known = json.loads(BEST_KNOWN.read_text())
    print(f"# search reliability: {args.seeds} seeds, fraction of the best AMMVR known")
    print()
    print("| scene | method | median | worst | seeds >= 99 % | evaluations | wall time [s] |")
    print("|---|---|---|---|---|---|---|")
    for name in args.scenes:
        scene = load_scene(ROOT / "scenes" / f"{name}.yaml")
        best = known[name]["ammvr"]
        for method in args.methods:
            runs = [one(scene, method, s, args.generations) for s in range(args.seeds)]
            frac = [a / best for a, _, _ in runs]
            print(
                f"| {name} | {method} | {statistics.median(frac):.4f} | {min(frac):.4f} | "
                f"{sum(f >= REACHED for f in frac)}/{len(frac)} | "
                f"{statistics.median(e for _, e, _ in runs):.0f} | "
                f"{statistics.median(t for _, _, t in runs):.2f} |",
                flush=True,
            )
    print()
    print("| scene | collision-aware multistart [s] | blind [s] | ratio |")
    print("|---|---|---|---|")
    for name in args.scenes:
        scene = load_scene(ROOT / "scenes" / f"{name}.yaml")
        if not scene.collision_checked:
            continue
        aware = statistics.median(one(scene, "multistart", s, 0)[2] for s in range(3))
        blind_scene = dataclasses.replace(scene, collisions=None)
        blind = statistics.median(one(blind_scene, "multistart", s, 0)[2] for s in range(3))
        print(f"| {name} | {aware:.2f} | {blind:.2f} | {aware / blind:.2f} |", flush=True)


if __name__ == "__main__":
    main()
