"""The jobs of a batch: one optimization each, its digest, and running it.

Each :class:`Job` is one :func:`placement.api.optimize` call (the workflow of
:func:`placement.workflow.solve.solve`: the search, validation of the best placement, the
best passing placement of another basin when the best fails), deterministic per (scene,
method, seed). :func:`run_job` writes its result file (the schema of
:mod:`placement.scene.result`, its ``validation`` verdict included, plus ``reason`` and
``job_digest``) and returns its summary row (:mod:`placement.runs.summary`).
:func:`job_digest` is what a result file must carry to count as up to date.
"""

from __future__ import annotations

import contextlib
import dataclasses
import glob
import hashlib
import json
import os
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from placement.api import check_options, load_scene, optimize
from placement.errors import BatchError, OptionError, PlacementError, SceneError, one_line
from placement.files import json_ready
from placement.runs.settings import check_out_dir, check_seeds, first_duplicate, setting_error
from placement.runs.summary import result_row, row
from placement.scene.digest import scene_digest
from placement.scene.result import load_result, result_dict, save_result
from placement.search.config import METHODS

__all__ = [
    "WORKFLOW",
    "Job",
    "failure_reason",
    "job_digest",
    "job_row",
    "make_jobs",
    "remove_temp_files",
    "run_job",
    "stored_row",
    "up_to_date",
]

WORKFLOW = "search+validate"
"""What a job runs, in its digest: result files of an earlier workflow (the search alone,
without a verdict) are out of date."""


@dataclass(frozen=True)
class Job:
    """One optimization of a batch.

    Attributes:
        scene: The scene file (absolute).
        method: 'multistart', 'ga' or 'de'.
        seed: The search's seed.
        out: The result file to write.
        overrides: Further :func:`placement.api.optimize` keyword options.
        digest: :func:`job_digest` of the job's inputs, stored in the result file.
    """

    scene: Path
    method: str
    seed: int
    out: Path
    overrides: tuple[tuple[str, Any], ...] = ()
    digest: str = ""


def job_digest(scene_dig: str, config: Any, evaluator: str) -> str:
    """SHA-256 (hex) of what a job's result depends on.

    Args:
        scene_dig: :func:`~placement.scene.digest.scene_digest` of the scene.
        config: The job's :class:`~placement.search.config.OptimizerConfig` (method,
            seed and every setting, the scene's section with the options applied).
        evaluator: 'batched' or 'serial'.
    """
    payload = {
        "scene": scene_dig,
        "method": config.method,
        "seed": config.seed,
        "evaluator": evaluator,
        "config": json_ready(dataclasses.asdict(config)),
        "workflow": WORKFLOW,
    }
    return hashlib.sha256(json.dumps(payload, sort_keys=True, default=str).encode()).hexdigest()


def make_jobs(
    scenes: Sequence[str | Path],
    *,
    seeds: Iterable[int],
    methods: Sequence[str] = ("ga",),
    out_dir: str | Path,
    overrides: dict[str, Any] | None = None,
) -> list[Job]:
    """The jobs of a batch: every scene x method x seed, each with its digest.

    Checks everything a job could fail on for the user's setup before any job runs: the
    seeds, the methods, the scene files, the options and the output folder (created).

    Raises:
        BatchError: A missing scene, an unknown method, no seeds, a seed twice, a bad option
            (naming the argument: ``seeds``, ``methods``, ``scenes`` or the option).
        OutputError: The output folder cannot be created or written.
    """
    seeds = list(seeds)
    check_seeds(seeds)
    for m in methods:
        if m not in METHODS:
            raise setting_error("methods", f"unknown {m!r}", f"use one of {list(METHODS)}")
    dup = first_duplicate(methods)
    if dup is not None:
        raise setting_error("methods", f"{dup!r} is given twice", "list each method once")
    paths = [Path(s).resolve() for s in scenes]
    for p in paths:
        if not p.is_file():
            raise BatchError(f"{p}: scene file not found; fix: check the path")
    stems = [p.stem for p in paths]
    if len(set(stems)) != len(stems):
        raise setting_error("scenes", "two scene files share a name", "rename one")
    out = check_out_dir(out_dir)
    extra = dict(overrides or {})
    evaluator = extra.get("evaluator", "batched")
    frozen = tuple(sorted(extra.items()))
    jobs = []
    # Check every scene and option here, where an error is one line, not in a worker.
    for p in paths:
        try:
            scene = load_scene(p)
            dig = scene_digest(scene)
            for m in methods:
                for s in seeds:
                    config = check_options(scene, method=m, seed=s, **extra)
                    out_file = out / f"{p.stem}.{m}.seed{s}.json"
                    jobs.append(Job(p, m, s, out_file, frozen, job_digest(dig, config, evaluator)))
        except OptionError as exc:
            raise setting_error(exc.option, exc.problem, exc.fix) from None
        except SceneError as exc:
            raise BatchError(str(exc)) from None
    return jobs  # in the order of itertools.product(scenes, methods, seeds)


def failure_reason(exc: BaseException) -> str:
    """A job's failure in one line (:func:`placement.errors.one_line`; an error that is not
    a PlacementError gets its type in front), at most 300 characters."""
    text = one_line(exc)
    if text == type(exc).__name__:
        return text
    if not isinstance(exc, PlacementError):
        text = f"{type(exc).__name__}: {text}" if text else type(exc).__name__
    return text if len(text) <= 300 else text[:297] + "..."


def job_row(job: Job, status: str, **values: Any) -> dict[str, Any]:
    """A summary row of ``job`` (:func:`placement.runs.summary.row`)."""
    return row(job.scene, job.method, job.seed, status, **values)


def run_job(job: Job) -> dict[str, Any]:
    """Runs one job (in a worker): the workflow, the result file, its summary row.

    Never raises for the job's own errors: they become a ``failed`` row with a one-line
    reason (and any older result file at the job's path is removed). A run of the job
    whose worker died before (a Dask retry) left temporary files: they go first.
    """
    t0 = time.perf_counter()
    remove_temp_files(job)
    try:
        res = optimize(
            load_scene(job.scene), method=job.method, seed=job.seed, **dict(job.overrides)
        )
        reason = res.best.evaluation.reason
        if not res.feasible and not reason:
            reason = "no feasible placement found"
        result = {
            **result_dict(res),
            "scene": str(job.scene),
            "reason": None if res.feasible else reason,
            "job_digest": job.digest,
        }
        save_result(job.out, result)
        return result_row(job.scene, job.method, job.seed, result, job.out, None)
    except Exception as exc:
        with contextlib.suppress(OSError):
            job.out.unlink(missing_ok=True)  # no result of other inputs left at this path
        elapsed = time.perf_counter() - t0
        return job_row(job, "failed", wall_time_s=elapsed, reason=failure_reason(exc))


def stored_row(job: Job, status: str | None = "skipped") -> dict[str, Any] | None:
    """The row of a job whose result file is up to date (status ``skipped`` unless
    given; None: as the result says), else None.

    Up to date: the file exists, reads as a result, and its ``job_digest`` is the job's.
    """
    if not job.digest or not job.out.is_file():
        return None
    try:
        data = load_result(job.out)
        if data.get("job_digest") != job.digest:
            return None
        return result_row(job.scene, job.method, job.seed, data, job.out, status)
    except (PlacementError, OSError, ValueError, KeyError, TypeError):
        return None


def up_to_date(jobs: Sequence[Job]) -> dict[int, dict[str, Any]]:
    """{job index: its ``skipped`` row} for the jobs whose result files are up to date."""
    rows = {i: stored_row(j) for i, j in enumerate(jobs)}
    return {i: r for i, r in rows.items() if r is not None}


def remove_temp_files(job: Job) -> None:
    """Removes the temporary files of an atomic write of the job's result that a killed
    worker left (``.<name>.*``, see :func:`placement.files.atomic_path`)."""
    pattern = str(job.out.parent / f".{glob.escape(job.out.name)}.*")
    for f in glob.glob(pattern):
        with contextlib.suppress(OSError):
            os.unlink(f)
