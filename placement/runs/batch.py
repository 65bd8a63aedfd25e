"""Batch runs: many optimizations (scenes x seeds x methods) on a pool of workers.

Each job is one :func:`placement.search.optimize.optimize` call, deterministic per (scene, method,
seed), that writes its result file (the schema of :mod:`placement.scene.result`) and returns a
summary. Where the jobs run:

- ``local`` (the default): a process pool on this machine, no server needed;
- a Dask distributed scheduler address (``tcp://host:8786``): the jobs go to its workers,
  which need this package and the scene and model files at the same paths (a shared
  file system), as batch runs outgrow one machine;
- ``dask-local``: a Dask ``LocalCluster`` started for the run (to try the Dask path).

Results are the same wherever a job runs.
"""

from __future__ import annotations

import concurrent.futures as cf
import itertools
import multiprocessing as mp
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from placement.api import check_options, load_scene, optimize
from placement.errors import BatchError, OptionError, SceneError
from placement.scene.result import save_result
from placement.search.optimize import METHODS


@dataclass(frozen=True)
class Job:
    """One optimization of a batch.

    Attributes:
        scene: The scene file (absolute).
        method: 'ga' or 'de'.
        seed: The search's seed.
        out: The result file to write.
        overrides: Further :func:`placement.search.optimize.optimize` keyword options.
    """

    scene: Path
    method: str
    seed: int
    out: Path
    overrides: tuple[tuple[str, Any], ...] = ()


def make_jobs(
    scenes: Sequence[str | Path],
    *,
    seeds: Iterable[int],
    methods: Sequence[str] = ("ga",),
    out_dir: str | Path,
    overrides: dict[str, Any] | None = None,
) -> list[Job]:
    """The jobs of a batch: every scene x method x seed.

    Raises:
        BatchError: A missing scene, an unknown method, no seeds.
    """
    seeds = list(seeds)
    if not seeds:
        raise BatchError("--seeds: no seed given; fix: e.g. --seeds 0-4")
    for m in methods:
        if m not in METHODS:
            raise BatchError(f"--method: unknown {m!r}; fix: use one of {list(METHODS)}")
    paths = [Path(s).resolve() for s in scenes]
    for p in paths:
        if not p.is_file():
            raise BatchError(f"{p}: scene file not found; fix: check the path")
    stems = [p.stem for p in paths]
    if len(set(stems)) != len(stems):
        raise BatchError("scenes: two scene files share a name; fix: rename one")
    out = Path(out_dir)
    extra = tuple(sorted((overrides or {}).items()))
    # Check every scene and option here, where an error is one line, not in a worker.
    for p in paths:
        for m in methods:
            try:
                check_options(load_scene(p), method=m, **dict(extra))
            except (OptionError, SceneError) as exc:
                raise BatchError(str(exc)) from None
    return [
        Job(p, m, s, out / f"{p.stem}.{m}.seed{s}.json", extra)
        for p, m, s in itertools.product(paths, methods, seeds)
    ]


def run_job(job: Job) -> dict[str, Any]:
    """Runs one job (in a worker): optimize, write the result file, return a summary."""
    res = optimize(load_scene(job.scene), method=job.method, seed=job.seed, **dict(job.overrides))
    result = {**res.to_result_dict(), "scene": str(job.scene)}
    if res.feasible:
        save_result(job.out, result)
    else:
        job.out.unlink(missing_ok=True)  # no stale result of an earlier run at this path
    return {
        "scene": job.scene.stem,
        "method": job.method,
        "seed": job.seed,
        "feasible": res.feasible,
        "ammvr": result["ammvr"] if res.feasible else 0.0,
        "initial_ammvr": result["initial_best"]["ammvr"],
        "evaluations": result["evaluations"],
        "wall_time_s": result["wall_time_s"],
        "result": str(job.out) if res.feasible else None,
    }


def run_batch(
    jobs: Sequence[Job],
    *,
    scheduler: str = "local",
    workers: int = 2,
    on_done: Callable[[dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Runs the jobs; summaries in job order.

    Args:
        jobs: From :func:`make_jobs`.
        scheduler: 'local' (process pool), 'dask-local' (a Dask LocalCluster) or the
            address of a Dask distributed scheduler.
        workers: Processes for 'local' and 'dask-local'.
        on_done: Called with each summary as it completes (any order).
    """
    if workers < 1:
        raise BatchError(f"--workers: must be >= 1, got {workers}; fix: e.g. --workers 2")
    if scheduler == "local":
        summaries: list[dict[str, Any] | None] = [None] * len(jobs)
        ctx = mp.get_context("spawn")  # a clean MuJoCo/OpenGL state in each worker
        with cf.ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
            futures = {pool.submit(run_job, j): i for i, j in enumerate(jobs)}
            for fut in cf.as_completed(futures):
                summaries[futures[fut]] = fut.result()
                if on_done:
                    on_done(summaries[futures[fut]])
        return summaries  # type: ignore[return-value]
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise BatchError(
            f"--scheduler {scheduler}: Dask is not installed; fix: pip install "
            "'placement[dask]', or use --scheduler local"
        ) from None
    cluster = None
    try:
        if scheduler == "dask-local":
            cluster = LocalCluster(
                n_workers=workers, threads_per_worker=1, dashboard_address=None, processes=True
            )
            client = Client(cluster)
        else:
            try:
                client = Client(scheduler, timeout="5s")
            except (OSError, TimeoutError) as exc:
                raise BatchError(
                    f"--scheduler {scheduler}: cannot reach the Dask scheduler ({exc}); fix: "
                    "start one (dask scheduler) or use --scheduler local"
                ) from None
        with client:
            futures = client.map(run_job, list(jobs), pure=False)
            index = {f.key: i for i, f in enumerate(futures)}
            out: list[dict[str, Any] | None] = [None] * len(jobs)
            for fut in as_completed(futures):
                out[index[fut.key]] = fut.result()
                if on_done:
                    on_done(out[index[fut.key]])
            return out  # type: ignore[return-value]
    finally:
        if cluster is not None:
            cluster.close()


def parse_seeds(text: str) -> list[int]:
    """'0-4' or '1,3,7' or '5' -> seeds."""
    seeds: list[int] = []
    try:
        for part in text.split(","):
            if "-" in part.strip()[1:]:
                lo, hi = part.split("-", 1)
                seeds.extend(range(int(lo), int(hi) + 1))
            else:
                seeds.append(int(part))
    except ValueError:
        raise BatchError(f"--seeds: {text!r} is not a seed list; fix: e.g. 0-4 or 1,3,7") from None
    if any(s < 0 for s in seeds):
        raise BatchError("--seeds: seeds must be >= 0; fix: e.g. 0-4")
    return seeds
