"""``placement batch``: optimize many scenes x seeds x methods, locally or on Dask.

The jobs, their runners and the summary are :mod:`placement.runs.batch`'s; this module
parses the flags, names them in the library's errors (:func:`flag_error`) and prints.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path
from typing import Any

from tqdm import tqdm

from placement.errors import BatchError, OutputError, PlacementError
from placement.runs.batch import (
    BatchInterrupted,
    check_out_dir,
    check_scheduler,
    check_workers,
    make_jobs,
    parse_seeds,
    passed,
    run_batch,
    up_to_date,
    write_summary,
)

FLAGS = {
    "seeds": "--seeds",
    "scheduler": "--scheduler",
    "workers": "--workers",
    "out_dir": "--out",
    "methods": "--method",
    "population": "--population",
    "generations": "--generations",
    "evaluator": "--evaluator",
}
"""The flag of each argument of the library's batch functions."""

HELP = """\
Runs `placement optimize` for every scene x method x seed and writes one result file per
run (OUT/<scene>.<method>.seed<N>.json, infeasible runs too, with the reason) and a
summary of all runs (OUT/summary.json, OUT/summary.csv); the scenes themselves are not
modified. Each job is `placement optimize`'s workflow: the search, `placement validate` on
the best placement, the best passing placement of another basin when the best fails; the
summary's validated column gives the verdict and its note says when a runner-up was
written and why (or, when none passes, status rejected, what to change). A re-run skips
every job whose result file is up to date (same scene problem,
model files, method, settings and seed) and runs the rest, so a killed or interrupted
batch resumes where it stopped; --force runs every job. Ctrl-C cancels the queued jobs,
stops the running ones and exits 130. Jobs run on local worker processes by default (no
server); --scheduler tcp://HOST:8786 sends them to a Dask distributed scheduler whose
workers see the same files (pip install 'placement[dask]'); --scheduler dask-local starts
a Dask LocalCluster for the run. Results are the same wherever a job runs. Exit code 0
when every job wrote a placement that passes validation, 1 when one is infeasible,
rejected or failed."""


def flag_error(exc: PlacementError) -> PlacementError:
    """A library error that names an argument (``exc.argument``), worded with its flag."""
    flag = FLAGS.get(getattr(exc, "argument", ""))
    if flag is None:
        return exc
    return type(exc)(f"{flag}: {exc.problem}; fix: {exc.fix}")  # type: ignore[attr-defined]


def _num(v: Any, fmt: str, width: int) -> str:
    return f"{'-':>{width}}" if v is None else f"{v:>{width}{fmt}}"


def _summary_table(rows: list[dict[str, Any]], files: tuple[Path, Path]) -> str:
    lines = [
        f"{'scene':<22} {'method':<10} {'seed':>4} {'status':<10} {'AMMVR':>10} {'cycle s':>8} "
        f"{'initial':>10} {'evals':>7} {'time s':>7}  validated / reason"
    ]
    for r in rows:
        ammvr = r["ammvr"] if r["feasible"] else None
        said = r["reason"] or r.get("validated")
        lines.append(
            f"{r['scene']:<22} {r['method']:<10} {r['seed']:>4} {r['status']:<10} "
            f"{_num(ammvr, '.6f', 10)} {_num(r.get('cycle_time_s'), '.2f', 8)} "
            f"{_num(r['initial_ammvr'], '.6f', 10)} "
            f"{_num(r['evaluations'], 'd', 7)} {_num(r['wall_time_s'], '.1f', 7)}"
            + (f"  {said}" if said else "")
        )
        if r.get("note"):
            lines.append(f"{'':<22}   note: {r['note']}")
    lines.append("")
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["scene"], r["method"]), []).append(r)
    for (scene, method), rs in groups.items():
        ok = [r for r in rs if passed(r)]
        head = (
            f"{scene} {method}: validated {len(ok)}/{len(rs)} (feasible "
            f"{sum(bool(r['feasible']) for r in rs)})"
        )
        if ok:
            best = max(ok, key=lambda r: r["ammvr"])
            head += (
                f", best {best['ammvr']:.6f} (seed {best['seed']}), median "
                f"{statistics.median(r['ammvr'] for r in ok):.6f}, best result {best['result']}"
            )
        lines.append(head)
    counts = {
        s: sum(r["status"] == s for r in rows)
        for s in ("ok", "rejected", "infeasible", "failed", "skipped")
    }
    lines.append(
        f"jobs: {len(rows)} ({counts['ok']} ok, {counts['rejected']} rejected by validation, "
        f"{counts['infeasible']} infeasible, {counts['failed']} failed, {counts['skipped']} "
        f"skipped as up to date); summary {files[0]}, {files[1]}"
    )
    return "\n".join(lines)


def cmd_batch(args: argparse.Namespace) -> int:
    """``placement batch``: 0 when every job wrote a placement that passes validation."""
    try:
        return _batch(args)
    except (BatchError, OutputError) as exc:
        raise flag_error(exc) from None


def _batch(args: argparse.Namespace) -> int:
    # Everything the user set is checked before any job runs.
    seeds = parse_seeds(args.seeds)
    check_scheduler(args.scheduler)
    check_workers(args.workers)
    out = check_out_dir(args.out)
    overrides: dict[str, Any] = {"evaluator": args.evaluator}
    for key in ("population", "generations"):
        v = getattr(args, key)
        if v is not None:
            overrides[key] = v  # checked with the scene's settings by make_jobs
    jobs = make_jobs(
        args.scenes, seeds=seeds, methods=args.method, out_dir=out, overrides=overrides
    )
    skip = {} if args.force else up_to_date(jobs)
    if skip and not args.quiet:
        print(
            f"placement: batch: skipping {len(skip)} of {len(jobs)} jobs, their results in {out} "
            "are up to date (--force runs them again)",
            file=sys.stderr,
        )
    show = not args.quiet and not args.json and sys.stderr.isatty()
    bar = tqdm(
        total=len(jobs),
        initial=len(skip),
        unit="job",
        desc="batch",
        file=sys.stderr,
        disable=not show,
        dynamic_ncols=True,
    )

    def report(row: dict[str, Any]) -> None:
        bar.update(1)
        value = f"{row['ammvr']:.6f}" if passed(row) else row["status"]
        bar.set_postfix_str(f"{row['scene']} {row['method']} seed {row['seed']}: {value}")

    try:
        rows = run_batch(
            jobs, scheduler=args.scheduler, workers=args.workers, skip=skip, on_done=report
        )
    except BatchInterrupted as stop:
        bar.close()
        rows = stop.summaries
        files = write_summary(out, rows)
        cancelled = sum(r["status"] == "cancelled" for r in rows)
        print(
            f"placement: interrupted: {len(rows) - cancelled} of {len(rows)} jobs done, "
            f"{cancelled} cancelled (summary {files[0]}); run the same command again to resume",
            file=sys.stderr,
        )
        return 130
    finally:
        bar.close()
    files = write_summary(out, rows)
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        print(_summary_table(rows, files))
    return 0 if all(passed(r) for r in rows) else 1


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "batch",
        help="optimize many scenes x seeds x methods (local or Dask), resumable",
        description=HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scenes", nargs="+", help="scene YAML files")
    p.add_argument("--seeds", default="0", help="seeds, each once: 0-4, 1,3,7 or 0-3,8 (default 0)")
    p.add_argument("--method", nargs="+", default=["ga"], help="ga, de, multistart (default ga)")
    p.add_argument("--population", type=int, help="override the scenes' population")
    p.add_argument("--generations", type=int, help="override the scenes' generations")
    p.add_argument("--evaluator", default="batched", help="batched | serial")
    p.add_argument("--out", default="results/batch", help="folder of the result files")
    p.add_argument(
        "--scheduler",
        default="local",
        help="local (worker processes, default) | dask-local | tcp://HOST:PORT",
    )
    p.add_argument("--workers", type=int, default=2, help="processes for local / dask-local")
    p.add_argument(
        "--force", action="store_true", help="run every job, even those with up-to-date results"
    )
    p.add_argument("--json", action="store_true", help="print the summary rows as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no skip note")
    p.set_defaults(func=cmd_batch)
