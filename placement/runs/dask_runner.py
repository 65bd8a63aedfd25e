"""The Dask runner of a batch: a given distributed scheduler, or a LocalCluster for the run.

The jobs go to the scheduler's workers, which need this package and the scene and model
files at the same paths (a shared file system). A worker that dies mid-job is the
scheduler's to retry (``allowed-failures``, :data:`~placement.runs.pool.LOST_WORKER_RETRIES`
on a LocalCluster). On Ctrl-C the tasks are cancelled; a LocalCluster's workers are killed,
while a given scheduler's worker finishes the task it runs (a whole result file).
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

from placement.runs.jobs import Job, failure_reason, job_row, run_job
from placement.runs.pool import LOST_WORKER_RETRIES, POLL_S, STOP_WAIT_S, Runner
from placement.runs.settings import setting_error
from placement.runs.signals import StopRequested, quiet_loggers, sigint_blocked

__all__ = ["kill_cluster_workers", "run_dask"]


def run_dask(
    jobs: Sequence[Job],
    todo: Sequence[int],
    scheduler: str,
    workers: int,
    record: Callable[[int, dict[str, Any]], None],
    stop: threading.Event,
    runner: Runner = run_job,
) -> None:
    """Runs the jobs ``todo`` on Dask: a LocalCluster of ``workers`` processes for
    scheduler 'dask-local', else the scheduler at that address (see
    :func:`placement.runs.pool.run_local` for the other arguments).

    Raises:
        BatchError: The scheduler cannot be reached (naming ``scheduler``).
        StopRequested: ``stop`` was set.
    """
    import dask
    from distributed import Client, LocalCluster

    cluster = client = None
    futures: dict[Any, int] = {}
    pending: set[Any] = set()
    clean = False
    try:
        if scheduler == "dask-local":
            settings = {"distributed.scheduler.allowed-failures": LOST_WORKER_RETRIES}
            # The cluster's event-loop thread, and so every worker process it starts
            # (restarts included), inherits the blocked SIGINT.
            with sigint_blocked(), dask.config.set(settings):
                cluster = LocalCluster(
                    n_workers=min(workers, len(todo)),
                    threads_per_worker=1,
                    dashboard_address=":0",  # no fixed port: another cluster may hold 8787
                    processes=True,
                    silence_logs=logging.ERROR,
                )
                client = Client(cluster)
        else:
            try:
                client = Client(scheduler, timeout="5s")
            except Exception as exc:  # refused, timed out, a malformed address
                raise setting_error(
                    "scheduler",
                    f"{scheduler}: cannot reach the Dask scheduler ({failure_reason(exc)})",
                    "start one (dask scheduler) or use the scheduler local",
                ) from None
        for i in todo:
            futures[client.submit(runner, jobs[i], pure=False)] = i
        pending = set(futures)
        while pending:
            if stop.is_set():
                raise StopRequested
            done = [f for f in pending if f.done()]
            if not done:
                time.sleep(POLL_S)
                continue
            for f in done:
                pending.discard(f)
                i = futures[f]
                if f.status == "finished":
                    record(i, f.result())
                    continue
                exc = f.exception() if f.status == "error" else None
                if exc is None:
                    reason = f"the Dask task was {f.status}"
                elif type(exc).__name__ == "KilledWorker":
                    reason = (
                        f"its Dask worker died {LOST_WORKER_RETRIES + 1} times "
                        f"({failure_reason(exc)})"
                    )
                else:
                    reason = f"on the Dask worker: {failure_reason(exc)}"
                record(i, job_row(jobs[i], "failed", reason=reason))
        clean = True
    finally:
        with quiet_loggers():
            if client is not None:
                if pending:
                    with contextlib.suppress(Exception):
                        client.cancel(list(pending), force=True)
                with contextlib.suppress(Exception):
                    client.close(timeout=STOP_WAIT_S if clean else 1.0)
            if cluster is not None:
                if not clean:  # a running task would hold its worker's close for long
                    kill_cluster_workers(cluster)
                with contextlib.suppress(Exception):
                    cluster.close(timeout=STOP_WAIT_S)


def kill_cluster_workers(cluster: Any) -> None:
    """Ends the worker processes of a LocalCluster at once (their nannies do not restart
    them); the jobs they ran leave whole result files or none."""
    for nanny in list(cluster.workers.values()):
        with contextlib.suppress(Exception):
            nanny.close_gracefully(reason="placement batch interrupted")
            if nanny.pid:
                os.kill(nanny.pid, signal.SIGKILL)
