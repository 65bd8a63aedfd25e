"""The settings of a batch, checked before any job runs: seeds, scheduler, workers, folder.

Errors name the library's argument (``seeds``, ``scheduler``, ``workers``, ``out_dir``,
``methods``) and carry it as ``exc.argument`` (with ``exc.problem`` and ``exc.fix``), so
that the command line can name its flag instead (:mod:`placement.cli.batch`).
"""

from __future__ import annotations

import importlib.util
import itertools
import os
import re
import tempfile
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from placement.checks import is_integer
from placement.errors import BatchError, OutputError

__all__ = [
    "DASK_PROTOCOLS",
    "SCHEDULERS",
    "check_out_dir",
    "check_scheduler",
    "check_seeds",
    "check_workers",
    "first_duplicate",
    "parse_seeds",
    "setting_error",
]

SCHEDULERS = ("local", "dask-local")
"""The named schedulers (local worker processes; a Dask LocalCluster); anything else must
be a Dask scheduler address."""
DASK_PROTOCOLS = ("tcp", "tls", "ws", "wss", "ucx", "inproc")
_ADDRESS = re.compile(rf"^(?:(?:{'|'.join(DASK_PROTOCOLS)})://\S+|[\w.\-]+:\d+)$")


def setting_error(
    argument: str, problem: str, fix: str, kind: type[BatchError] | type[OutputError] = BatchError
) -> BatchError | OutputError:
    """A one-line error ``<argument>: <problem>; fix: <fix>`` that carries its parts."""
    exc = kind(f"{argument}: {problem}; fix: {fix}")
    exc.argument, exc.problem, exc.fix = argument, problem, fix  # type: ignore[union-attr]
    return exc


def first_duplicate(values: Iterable[Any]) -> Any:
    """The first value seen twice, or None."""
    seen: set[Any] = set()
    for v in values:
        if v in seen:
            return v
        seen.add(v)
    return None


def _compact(seeds: list[int]) -> str:
    """Sorted distinct seeds as ranges: [0, 1, 2, 5] -> '0-2,5'."""
    parts = []
    for _, run in itertools.groupby(enumerate(seeds), lambda p: p[1] - p[0]):
        vals = [v for _, v in run]
        parts.append(str(vals[0]) if len(vals) == 1 else f"{vals[0]}-{vals[-1]}")
    return ",".join(parts)


def parse_seeds(text: str) -> list[int]:
    """'0-4' or '1,3,7' or '0-3,8' or '5' -> seeds, each once, in the order given.

    Raises:
        BatchError: Not integers, a backward range (5-1), a negative seed, or a seed given
            twice (0,0 or 0-3,2), naming ``seeds`` and the fix.
    """
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        try:
            if "-" in part[1:]:
                lo_text, hi_text = part.split("-", 1)
                lo, hi = int(lo_text), int(hi_text)
            else:
                lo = hi = int(part)
        except ValueError:
            raise setting_error(
                "seeds",
                f"{text!r} is not a seed list ({part!r} is not an integer or a range)",
                "e.g. 0-4 or 1,3,7",
            ) from None
        if lo > hi:
            raise setting_error(
                "seeds", f"range {part} runs backwards", f"write the smaller seed first, {hi}-{lo}"
            )
        seeds.extend(range(lo, hi + 1))
    if any(s < 0 for s in seeds):
        raise setting_error("seeds", "seeds must be >= 0", "e.g. 0-4")
    dup = first_duplicate(seeds)
    if dup is not None:
        raise setting_error(
            "seeds",
            f"seed {dup} is given twice in {text!r}",
            f"list each seed once, e.g. {_compact(sorted(set(seeds)))}",
        )
    return seeds


def check_seeds(seeds: list[int]) -> None:
    """Raises BatchError unless ``seeds`` holds at least one seed, each once."""
    if not seeds:
        raise setting_error("seeds", "no seed given", "give at least one, e.g. 0-4")
    dup = first_duplicate(seeds)
    if dup is not None:
        raise setting_error("seeds", f"seed {dup} is given twice", "list each seed once")


def check_scheduler(scheduler: str) -> None:
    """Raises BatchError unless ``scheduler`` is one of :data:`SCHEDULERS` or a Dask
    address (and Dask is installed for all but 'local')."""
    if scheduler == SCHEDULERS[0]:
        return
    if scheduler not in SCHEDULERS and not _ADDRESS.match(scheduler):
        raise setting_error(
            "scheduler",
            f"unknown {scheduler!r}",
            f"use one of {', '.join(SCHEDULERS)} or the address of a Dask scheduler, "
            "tcp://HOST:PORT",
        )
    if importlib.util.find_spec("distributed") is None:
        raise setting_error(
            "scheduler",
            f"{scheduler}: Dask is not installed",
            f"pip install 'placement[dask]', or use the scheduler {SCHEDULERS[0]}",
        )


def check_workers(workers: int) -> None:
    """Raises BatchError unless ``workers`` is an integer >= 1."""
    if not is_integer(workers) or workers < 1:
        raise setting_error("workers", f"must be >= 1, got {workers}", "e.g. 2")


def check_out_dir(out_dir: str | Path) -> Path:
    """Creates the output folder and checks that a file can be written in it.

    Raises:
        OutputError: Naming ``out_dir`` (and the folder), what is wrong and the fix.
    """
    out = Path(out_dir)
    fix = "choose a folder you can write, e.g. results/batch"
    for p in (out, *out.parents):
        if p.exists() and not p.is_dir():
            raise setting_error("out_dir", f"{out}: {p} is a file, not a folder", fix, OutputError)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise setting_error(
            "out_dir", f"{out}: cannot create the folder ({exc.strerror or exc})", fix, OutputError
        ) from None
    try:
        fd, tmp = tempfile.mkstemp(dir=out, prefix=".placement-write-check.")
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise setting_error(
            "out_dir",
            f"{out}: cannot write in the folder ({exc.strerror or exc})",
            fix,
            OutputError,
        ) from None
    return out
