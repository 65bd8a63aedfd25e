"""Reading one mapping of a YAML file with one-line errors naming the file and the field.

Every section reader of the scene (``robot``, ``tolerance``, ``optimizer.floor`` ...) is a
:class:`Fields`; a mistake raises :class:`placement.scene.scene.SceneError`-style errors
``<file>: <section>.<key>: <what is wrong>; fix: <what to do>``.
"""

from __future__ import annotations

import numbers
from pathlib import Path as FilePath
from typing import Any, NoReturn

import numpy as np


class FieldError(ValueError):
    """A field of a YAML file is wrong; the message is one line with the fix."""


def _is_number(x: Any) -> bool:
    return not isinstance(x, bool) and isinstance(x, numbers.Real) and bool(np.isfinite(x))


class Fields:
    """The keys of one mapping, checked against the allowed ones.

    Args:
        file: The file, for messages.
        prefix: Dotted name of the mapping (``optimizer.floor``), '' for the top level.
        data: The parsed mapping.
        allowed: The keys it may hold (any other is a typo: an error).
        error: The exception type raised.
    """

    def __init__(
        self,
        file: FilePath,
        prefix: str,
        data: Any,
        allowed: set[str],
        error: type[ValueError] = FieldError,
    ) -> None:
        self.file, self.prefix, self.error = file, prefix, error
        if not isinstance(data, dict):
            self.fail("", f"must be a mapping, got {type(data).__name__}", "write key: value pairs")
        unknown = sorted(set(data) - allowed)
        if unknown:
            self.fail(unknown[0], "unknown key", f"use one of {sorted(allowed)}")
        self.data = data

    def fail(self, key: str, problem: str, fix: str) -> NoReturn:
        """Raises the one-line error for ``key`` ('' for the mapping itself)."""
        where = f"{self.prefix}.{key}" if self.prefix and key else (self.prefix or key)
        raise self.error(f"{self.file}: {where}: {problem}; fix: {fix}")

    def one_of(self, *keys: str) -> str | None:
        """The one of ``keys`` that is present (an error if several are), or None."""
        present = [k for k in keys if k in self.data]
        if len(present) > 1:
            self.fail(present[1], f"given together with '{present[0]}'", "keep one")
        return present[0] if present else None

    def number(
        self,
        key: str,
        default: float | None = None,
        *,
        positive: bool = False,
        minimum: float | None = None,
        scale: dict[str, float] | None = None,
    ) -> float | None:
        """A number under ``key`` or one of its unit-suffixed spellings.

        Args:
            key: The key.
            default: Returned when no spelling is present.
            positive: Require > 0.
            minimum: Require >= minimum.
            scale: Unit suffixes and their factors to SI, e.g. {'_mm': 1e-3}.
        """
        scale = scale or {}
        k = self.one_of(key, *(key + suffix for suffix in scale))
        if k is None:
            return default
        v = self.data[k]
        if not _is_number(v):
            self.fail(k, f"must be a number, got {v!r}", "write a plain number")
        if positive and v <= 0:
            self.fail(k, f"must be > 0, got {v}", "use a positive value")
        if minimum is not None and v < minimum:
            self.fail(k, f"must be >= {minimum:g}, got {v}", f"use a value >= {minimum:g}")
        return float(v) * scale.get(k[len(key) :], 1.0)

    def vector(
        self, key: str, size: int, *, scale: float = 1.0, positive: bool = False
    ) -> np.ndarray:
        """``size`` numbers under ``key``, times ``scale``."""
        v = self.data[key]
        ok = isinstance(v, (list, tuple)) and len(v) == size and all(_is_number(x) for x in v)
        if not ok:
            self.fail(key, f"must be a list of {size} numbers, got {v!r}", f"give {size} numbers")
        arr = np.array(v, dtype=float)
        if positive and np.any(arr <= 0):
            self.fail(key, "entries must be > 0", "use positive values")
        return arr * scale

    def integer(self, key: str, default: int, *, minimum: int = 1) -> int:
        """An integer >= minimum under ``key``, or ``default``."""
        v = self.data.get(key, default)
        if isinstance(v, bool) or not isinstance(v, numbers.Integral) or v < minimum:
            self.fail(key, f"must be an integer >= {minimum}, got {v!r}", "write e.g. 3")
        return int(v)

    def interval(self, key: str) -> tuple[float, float]:
        """[lo, hi] under ``key`` with lo <= hi."""
        lo, hi = self.vector(key, 2)
        if lo > hi:
            self.fail(key, f"lower bound {lo:g} > upper bound {hi:g}", "write [lo, hi]")
        return float(lo), float(hi)

    def _angle_key(self, key: str) -> tuple[str | None, float]:
        """The present spelling of ``key`` [rad] or ``key_deg`` [deg] and its scale to rad."""
        k = self.one_of(key, key + "_deg")
        return k, (np.pi / 180.0 if k and k.endswith("_deg") else 1.0)

    def angle(self, key: str) -> float | None:
        """An angle [rad] given as ``key`` [rad] or ``key_deg``, or None."""
        k, scale = self._angle_key(key)
        return None if k is None else self.number(k) * scale

    def angles(self, key: str, size: int) -> np.ndarray | None:
        """``size`` angles [rad] given as ``key`` [rad] or ``key_deg``, or None."""
        k, scale = self._angle_key(key)
        return None if k is None else self.vector(k, size) * scale

    def angle_interval(self, key: str) -> tuple[float, float] | None:
        """An interval [lo, hi] of angles [rad] given as ``key`` [rad] or ``key_deg``, or None."""
        k, scale = self._angle_key(key)
        if k is None:
            return None
        lo, hi = self.interval(k)
        return lo * scale, hi * scale
