"""Signals of a batch: Ctrl-C as a flag the runners poll, SIGINT kept from the workers.

Workers never see a Ctrl-C themselves (they start with SIGINT blocked, or ignore it), so
nothing prints from them; the batch stops them (:mod:`placement.runs.pool`,
:mod:`placement.runs.dask_runner`).
"""

from __future__ import annotations

import contextlib
import logging
import signal
import threading
from collections.abc import Iterator, Sequence

__all__ = ["StopRequested", "interrupt_flag", "quiet_loggers", "sigint_blocked"]


class StopRequested(Exception):  # noqa: N818 (not an error: control flow)
    """The interrupt flag was seen by a runner's loop."""


@contextlib.contextmanager
def interrupt_flag() -> Iterator[threading.Event]:
    """While inside, SIGINT sets the yielded event instead of raising KeyboardInterrupt
    (only in the main thread, and not where SIGINT is ignored)."""
    stop = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return
    previous = signal.getsignal(signal.SIGINT)
    if previous == signal.SIG_IGN:
        yield stop
        return
    signal.signal(signal.SIGINT, lambda _sig, _frame: stop.set())
    try:
        yield stop
    finally:
        signal.signal(signal.SIGINT, previous)


@contextlib.contextmanager
def sigint_blocked() -> Iterator[None]:
    """Blocks SIGINT in this thread; processes and threads started inside inherit the
    block, so a Ctrl-C reaches only this process (it is delivered when the block ends)."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    # The first spawn starts multiprocessing's resource tracker, which unblocks SIGINT in
    # the calling thread when it is up: start it before blocking.
    with contextlib.suppress(ImportError, OSError):
        from multiprocessing import resource_tracker

        resource_tracker.ensure_running()
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


@contextlib.contextmanager
def quiet_loggers(names: Sequence[str] = ("distributed", "tornado", "asyncio")) -> Iterator[None]:
    """Silences these loggers (a shutdown's connection warnings and cancelled callbacks)."""
    loggers = [logging.getLogger(n) for n in names]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.CRITICAL + 1)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels, strict=True):
            lg.setLevel(level)
