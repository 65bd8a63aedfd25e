"""Job runners that inject faults into a batch (passed as ``run_batch(..., runner=...)``).

A module of its own, so that spawned worker processes (local pool and Dask) import the
runner by name.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import Any

from placement.runs.batch import Job, run_job


def die_once(markers: str, job: Job) -> dict[str, Any]:
    """Runs the job; the first time a job succeeds (no marker file in ``markers`` yet) its
    worker process ends (``os._exit``) after the search, with its result half written: a
    temporary file beside the result that the batch must remove. A job that fails
    returns its row."""
    marker = Path(markers) / f"{job.out.name}.died"
    if marker.exists():
        return run_job(job)
    row = run_job(dataclasses.replace(job, out=job.out.with_name(f".{job.out.name}.partial")))
    if row["status"] == "failed":
        return row
    marker.touch()
    os._exit(3)
