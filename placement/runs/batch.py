"""Batch runs: many optimizations (scenes x seeds x methods) on a pool of workers.

Each job is one :func:`placement.api.optimize` call (the workflow: search, validate, the best
passing placement of another basin when the best fails), deterministic per (scene, method,
seed), that writes its result file (the schema of :mod:`placement.scene.result`, with the
``validation`` verdict, plus ``reason`` and ``job_digest``) and returns a summary row whose
``validated`` and ``note`` columns carry validate's verdict (:mod:`placement.runs.summary`).
Where the jobs run:

- ``local`` (the default): a pool of worker processes on this machine, no server needed
  (:mod:`placement.runs.pool`);
- a Dask distributed scheduler address (``tcp://host:8786``): the jobs go to its workers,
  which need this package and the scene and model files at the same paths (a shared
  file system), as batch runs outgrow one machine;
- ``dask-local``: a Dask ``LocalCluster`` started for the run (to try the Dask path;
  both Dask paths are :mod:`placement.runs.dask_runner`).

Results are the same wherever a job runs.

The modules: :mod:`~placement.runs.settings` (the arguments, checked up front),
:mod:`~placement.runs.jobs` (a job, its digest, running it), the runners, the signals
(:mod:`~placement.runs.signals`) and :mod:`~placement.runs.summary`; this module runs a
batch and re-exports their public names.

Reliability:

- **Resume.** Each result file stores the job's digest (:func:`job_digest`: the scene's
  :func:`~placement.scene.digest.scene_digest`, the method, the evaluator and every
  optimizer setting, seed included). :func:`run_batch` skips a job whose result file
  exists, reads and carries exactly that digest (status ``skipped``); a job whose inputs
  changed, or whose file is unreadable, runs again. Result files are written atomically,
  so a killed batch leaves whole files or none, and a re-run resumes it.
- **Failures.** A job that raises becomes a ``failed`` row with a one-line reason and
  never stops the others; an infeasible job writes its result file (``feasible: false``
  and the evaluation's ``reason``), and so does a job none of whose placements passes
  validation (status ``rejected``, the verdict and its diagnosis in the file). A worker
  process that dies mid-job (killed, out of memory) loses only that attempt: the job
  runs again on another worker, up to :data:`LOST_WORKER_RETRIES` times (on Dask, the
  scheduler's ``allowed-failures``).
- **Interrupt.** Ctrl-C (SIGINT) cancels the queued jobs and stops the running ones
  (local and ``dask-local``: their worker processes are ended; on a given scheduler the
  tasks are cancelled, and one already running finishes on its worker and writes a whole
  result), then raises :class:`BatchInterrupted` with the rows so far. Workers never see
  the signal themselves (they start with SIGINT blocked), so nothing prints from them.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

from placement.runs.dask_runner import run_dask
from placement.runs.jobs import (
    Job,
    job_digest,
    job_row,
    make_jobs,
    remove_temp_files,
    run_job,
    stored_row,
    up_to_date,
)
from placement.runs.pool import LOST_WORKER_RETRIES, Runner, run_local
from placement.runs.settings import (
    DASK_PROTOCOLS,
    SCHEDULERS,
    check_out_dir,
    check_scheduler,
    check_workers,
    parse_seeds,
)
from placement.runs.signals import StopRequested, interrupt_flag
from placement.runs.summary import STATUSES, SUMMARY_FIELDS, SUMMARY_NAME, passed, write_summary

__all__ = [
    "DASK_PROTOCOLS",
    "LOST_WORKER_RETRIES",
    "SCHEDULERS",
    "STATUSES",
    "SUMMARY_FIELDS",
    "SUMMARY_NAME",
    "BatchInterrupted",
    "Job",
    "check_out_dir",
    "check_scheduler",
    "check_workers",
    "job_digest",
    "make_jobs",
    "parse_seeds",
    "passed",
    "run_batch",
    "run_job",
    "stored_row",
    "up_to_date",
    "write_summary",
]


class BatchInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped a batch; the workers are gone and no file is half written.

    Attributes:
        summaries: A row per job in job order; the jobs that did not finish are
            ``cancelled``.
    """

    def __init__(self, summaries: list[dict[str, Any]]) -> None:
        super().__init__("batch interrupted")
        self.summaries = summaries


def run_batch(
    jobs: Sequence[Job],
    *,
    scheduler: str = "local",
    workers: int = 2,
    skip: Mapping[int, dict[str, Any]] | None = None,
    on_done: Callable[[dict[str, Any]], None] | None = None,
    runner: Runner = run_job,
) -> list[dict[str, Any]]:
    """Runs the jobs that are not up to date; a summary row per job, in job order.

    Args:
        jobs: From :func:`make_jobs`.
        scheduler: 'local' (worker processes), 'dask-local' (a Dask LocalCluster) or the
            address of a Dask distributed scheduler.
        workers: Processes for 'local' and 'dask-local'.
        skip: {job index: row} of the jobs not to run (default :func:`up_to_date`; pass
            ``{}`` to run every job).
        on_done: Called with each row of a job that ran, as it completes (any order).
        runner: What runs each job in its worker (default :func:`run_job`; picklable: a
            test passes a wrapper that injects a fault).

    Raises:
        BatchInterrupted: Ctrl-C; its ``summaries`` hold the rows so far.
        BatchError: A bad scheduler or worker count, an unreachable Dask scheduler.
    """
    check_scheduler(scheduler)
    check_workers(workers)
    if skip is None:
        skip = up_to_date(jobs)
    rows: list[dict[str, Any] | None] = [skip.get(i) for i in range(len(jobs))]
    todo = [i for i in range(len(jobs)) if rows[i] is None]
    for i in todo:
        remove_temp_files(jobs[i])  # of a batch killed before

    def record(i: int, row: dict[str, Any]) -> None:
        rows[i] = row
        if on_done:
            on_done(row)

    if todo:
        with interrupt_flag() as stop:
            try:
                if scheduler == SCHEDULERS[0]:
                    run_local(jobs, todo, workers, record, stop, runner)
                else:
                    run_dask(jobs, todo, scheduler, workers, record, stop, runner)
            except StopRequested:
                for i in todo:
                    if rows[i] is None:
                        remove_temp_files(jobs[i])
                        # A job can finish between the signal and the stop of its worker.
                        done = stored_row(jobs[i], status=None)
                        rows[i] = (
                            job_row(jobs[i], "cancelled", reason="interrupted")
                            if done is None
                            else done
                        )
                raise BatchInterrupted(rows) from None  # type: ignore[arg-type]
    return rows  # type: ignore[return-value]
