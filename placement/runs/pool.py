"""The local pool of a batch: worker processes on this machine, a job at a time each.

Hand-built rather than ``multiprocessing.Pool`` or ``concurrent.futures``, for two things
those do not give: a worker process that dies mid-job (killed, out of memory) loses only
that attempt, the job runs again on a new worker up to :data:`LOST_WORKER_RETRIES` times;
and Ctrl-C ends the workers at once (they start with SIGINT blocked and ignore it, and end
themselves when the batch process is gone). Workers are spawned, for a clean MuJoCo/OpenGL
state in each.
"""

from __future__ import annotations

import collections
import contextlib
import multiprocessing as mp
import multiprocessing.connection as mpc
import os
import signal
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

from placement.runs.jobs import Job, job_row, remove_temp_files, run_job
from placement.runs.signals import StopRequested, sigint_blocked

__all__ = ["LOST_WORKER_RETRIES", "POLL_S", "STOP_WAIT_S", "Runner", "run_local"]

Runner = Callable[[Job], dict[str, Any]]
"""What runs one job and returns its summary row (:func:`~placement.runs.jobs.run_job`)."""
LOST_WORKER_RETRIES = 3
"""Runs of a job after the first when its worker process dies (Dask: allowed-failures)."""
STOP_WAIT_S = 3.0
"""How long an ended worker process gets before it is killed."""
POLL_S = 0.1


def _exit_with_parent(parent: int) -> None:
    while True:
        time.sleep(0.2)
        if os.getppid() != parent:
            os._exit(1)  # the batch is gone (killed): do not run on as an orphan


def _local_worker(conn: mpc.Connection, parent: int, runner: Runner) -> None:
    """A local worker process: runs the jobs it receives, one at a time, until None."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=_exit_with_parent, args=(parent,), daemon=True).start()
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return
        if job is None:
            return
        try:
            conn.send(runner(job))
        except OSError:
            return


class _Worker:
    """A local worker process and the job it runs (an index, or None when idle)."""

    def __init__(self, ctx: Any, runner: Runner) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(
            target=_local_worker,
            args=(child, os.getpid(), runner),
            daemon=True,
            name="placement-batch-worker",
        )
        with sigint_blocked():
            self.proc.start()
        child.close()
        self.job: int | None = None

    def stop(self, graceful: bool) -> None:
        if graceful and self.proc.is_alive():
            with contextlib.suppress(OSError):
                self.conn.send(None)
        else:
            self.proc.terminate()

    def reap(self) -> None:
        self.proc.join(STOP_WAIT_S)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join()
        self.conn.close()


def run_local(
    jobs: Sequence[Job],
    todo: Sequence[int],
    workers: int,
    record: Callable[[int, dict[str, Any]], None],
    stop: threading.Event,
    runner: Runner = run_job,
) -> None:
    """Runs the jobs ``todo`` (indices into ``jobs``) on ``workers`` local processes.

    Args:
        jobs: The batch's jobs.
        todo: The indices of those to run, in order.
        workers: Most worker processes.
        record: Called with (index, row) as each job completes.
        stop: Set by Ctrl-C: the loop ends the workers and raises StopRequested.
        runner: What a worker runs per job (picklable; tests pass a wrapper of
            :func:`~placement.runs.jobs.run_job` that injects faults).
    """
    ctx = mp.get_context("spawn")  # a clean MuJoCo/OpenGL state in each worker
    queue = collections.deque(todo)
    lost: collections.Counter[int] = collections.Counter()
    pool: list[_Worker] = []
    clean = False
    try:
        pool = [_Worker(ctx, runner) for _ in range(min(workers, len(queue)))]
        while queue or any(w.job is not None for w in pool):
            if stop.is_set():
                raise StopRequested
            for w in pool:
                if w.job is None and queue:
                    w.job = queue.popleft()
                    with contextlib.suppress(OSError):  # a dead worker is found below
                        w.conn.send(jobs[w.job])
            busy = [w for w in pool if w.job is not None]
            mpc.wait([w.conn for w in busy] + [w.proc.sentinel for w in busy], timeout=POLL_S)
            for k, w in enumerate(pool):
                if w.job is None:
                    continue
                i = w.job
                if w.conn.poll():
                    try:
                        row = w.conn.recv()
                    except (EOFError, OSError):
                        pass  # the worker died: below
                    else:
                        w.job = None
                        record(i, row)
                        continue
                if w.proc.is_alive():
                    continue
                # The worker process died mid-job: run the job again on a new one.
                code = w.proc.exitcode
                lost[i] += 1
                w.job = None
                w.reap()
                remove_temp_files(jobs[i])
                if lost[i] > LOST_WORKER_RETRIES:
                    record(
                        i,
                        job_row(
                            jobs[i],
                            "failed",
                            reason=f"its worker process died {lost[i]} times (exit code "
                            f"{code}); fix: check the worker's memory and the job's log",
                        ),
                    )
                else:
                    queue.appendleft(i)
                pool[k] = _Worker(ctx, runner)
        clean = True
    finally:
        for w in pool:
            w.stop(graceful=clean)
        for w in pool:
            w.reap()
