"""``placement batch``: optimize many scenes x seeds x methods, locally or on Dask."""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from typing import Any

from placement.runs.batch import make_jobs, parse_seeds, run_batch

HELP = """\
Runs `placement optimize` for every scene x method x seed and writes one result file per
run (OUT/<scene>.<method>.seed<N>.json); the scenes themselves are not modified. Jobs run
on a local process pool by default (no server); --scheduler tcp://HOST:8786 sends them to
a Dask distributed scheduler whose workers see the same files (pip install
'placement[dask]'); --scheduler dask-local starts a Dask LocalCluster for the run.
Results are the same wherever a job runs."""


def _summary_table(rows: list[dict[str, Any]]) -> str:
    lines = [
        f"{'scene':<22} {'method':<6} {'seed':>4} {'AMMVR':>10} {'initial':>10} "
        f"{'evals':>7} {'time s':>7}"
    ]
    for r in rows:
        lines.append(
            f"{r['scene']:<22} {r['method']:<6} {r['seed']:>4} "
            + (f"{r['ammvr']:>10.6f}" if r["feasible"] else f"{'infeasible':>10}")
            + f" {r['initial_ammvr']:>10.6f} {r['evaluations']:>7} {r['wall_time_s']:>7.1f}"
        )
    lines.append("")
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["scene"], r["method"]), []).append(r)
    for (scene, method), rs in groups.items():
        vals = [r["ammvr"] for r in rs]
        best = max(rs, key=lambda r: r["ammvr"])
        lines.append(
            f"{scene} {method}: best {max(vals):.6f} (seed {best['seed']}), median "
            f"{statistics.median(vals):.6f}, feasible {sum(r['feasible'] for r in rs)}/{len(rs)}"
            + (f", best result {best['result']}" if best["result"] else "")
        )
    return "\n".join(lines)


def cmd_batch(args: argparse.Namespace) -> int:
    overrides: dict[str, Any] = {"evaluator": args.evaluator}
    for key in ("population", "generations"):
        v = getattr(args, key)
        if v is not None:
            overrides[key] = v  # checked with the scene's settings by make_jobs
    jobs = make_jobs(
        args.scenes,
        seeds=parse_seeds(args.seeds),
        methods=args.method,
        out_dir=args.out,
        overrides=overrides,
    )
    done = []

    def report(summary: dict[str, Any]) -> None:
        done.append(summary)
        if not args.quiet and sys.stderr.isatty():
            print(
                f"[{len(done)}/{len(jobs)}] {summary['scene']} {summary['method']} "
                f"seed {summary['seed']}: {summary['ammvr']:.6f}",
                file=sys.stderr,
            )

    rows = run_batch(jobs, scheduler=args.scheduler, workers=args.workers, on_done=report)
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        print(_summary_table(rows))
    return 0 if all(r["feasible"] for r in rows) else 1


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "batch",
        help="optimize many scenes x seeds x methods (local or Dask)",
        description=HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scenes", nargs="+", help="scene YAML files")
    p.add_argument("--seeds", default="0", help="seeds: 0-4, 1,3,7 (default 0)")
    p.add_argument("--method", nargs="+", default=["ga"], help="ga and/or de (default ga)")
    p.add_argument("--population", type=int, help="override the scenes' population")
    p.add_argument("--generations", type=int, help="override the scenes' generations")
    p.add_argument("--evaluator", default="batched", help="batched | serial")
    p.add_argument("--out", default="results/batch", help="folder of the result files")
    p.add_argument(
        "--scheduler",
        default="local",
        help="local (process pool, default) | dask-local | tcp://HOST:PORT",
    )
    p.add_argument("--workers", type=int, default=2, help="processes for local / dask-local")
    p.add_argument("--json", action="store_true", help="print the summaries as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.set_defaults(func=cmd_batch)
