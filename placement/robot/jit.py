"""The optional compiled path: numba's ``njit`` cached to disk, and the switch that picks it.

The compiled kernels (:mod:`placement.robot.chain_kernels`,
:mod:`placement.fitness.kernels`) reproduce the numpy code they replace (the reference,
held to it at 1e-9 by tests/test_compiled.py). They run when numba imports and the
environment variable ``PLACEMENT_NUMBA`` is not ``0``; otherwise the numpy path runs, and
where numba is missing one warning says so. ``cache=True`` writes each build next to its
module (``__pycache__``), so a fresh install compiles once.
"""

from __future__ import annotations

import os
import warnings

import numpy as np

try:
    import numba
except ImportError:  # pragma: no cover - numba has wheels for the supported platforms
    numba = None

_warned = False


def njit(**options):
    """``numba.njit(cache=True, **options)``, or a decorator returning None without numba."""
    if numba is None:
        return lambda f: None
    return numba.njit(cache=True, nogil=True, **options)


def contiguous(a, dtype=None) -> np.ndarray:
    """``a`` as a C-contiguous, writeable array (a copy only where needed): the kernels'
    builds are for such arrays, and a read-only one (a broadcast, say) would make numba
    compile a second build of the kernel in the middle of a run."""
    a = np.asarray(a, dtype=dtype)
    flags = a.flags
    if flags.c_contiguous and flags.writeable:
        return a
    return np.array(a, order="C")  # np.require costs ~20 us a call: this ~1 us


class CompileTime:
    """Seconds numba spends compiling kernels (cache misses only) inside a ``with`` block.

    A fresh install compiles each kernel once, on its first call (about a minute of CPU in
    all); a timing of the kernels' speed (the search's calibration) must leave that out,
    or it mistakes a one-time cost for the cost of every candidate. 0 without numba.

    Attributes:
        seconds: The compile time [s] measured so far (read it after the block).
    """

    def __init__(self) -> None:
        self.seconds = 0.0
        self._listener = None

    def __enter__(self) -> CompileTime:
        if numba is not None:
            from numba.core import event

            self._listener = event.TimingListener()
            event.register("numba:compile", self._listener)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._listener is not None:
            from numba.core import event

            event.unregister("numba:compile", self._listener)
            if self._listener.done:
                self.seconds = float(self._listener.duration)
            self._listener = None


def use_compiled(requested: bool | None = None) -> bool:
    """Whether to run the compiled kernels.

    Args:
        requested: True/False to choose; None: compiled unless ``PLACEMENT_NUMBA=0``.

    Returns:
        False where numba is missing (with a one-time warning when it was asked for).
    """
    global _warned
    if requested is None:
        requested = os.environ.get("PLACEMENT_NUMBA", "1").strip() not in ("0", "false", "no")
    if requested and numba is None:
        if not _warned:
            warnings.warn(
                "numba is not installed: the numpy evaluator runs (slower); fix: pip install numba",
                stacklevel=2,
            )
            _warned = True
        return False
    return bool(requested)
