"""Checks of a library function's arguments, each raising one line that names the argument.

The one definition of "a number", "a count", "a probability", "one of these" and "no
unknown keyword" for every layer: a failed check raises
:class:`~placement.errors.ArgumentError` (or the kind given as ``error``, e.g.
:class:`~placement.errors.OptionError` for a search setting) with the message
``<argument>: <what is wrong>; fix: <what to do>``.

This module is a leaf beside :mod:`placement.errors`: it imports nothing else of the package.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Collection, Mapping
from typing import Any

from placement.errors import ArgumentError

__all__ = [
    "choice",
    "integer",
    "is_integer",
    "is_real",
    "keywords",
    "probability",
    "real",
]

ErrorKind = Callable[[str, str, str], Exception]
"""An error class taking ``(argument, problem, fix)``: ArgumentError or OptionError."""


def is_real(value: Any) -> bool:
    """Whether ``value`` is a finite real number (a bool is not one)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:  # an int beyond float range is finite but not a float
        return True


def is_integer(value: Any) -> bool:
    """Whether ``value`` is an integer (numpy's included; a bool is not one)."""
    return not isinstance(value, bool) and isinstance(value, numbers.Integral)


def _bounds(minimum: float | None, maximum: float | None, above: float | None) -> str:
    """``in [a, b]``, ``in (a, b]``, ``>= a``, ``> a``, ``<= b`` or nothing."""
    low = f"[{minimum:g}" if minimum is not None else (f"({above:g}" if above is not None else "")
    if low and maximum is not None:
        return f"in {low}, {maximum:g}]"
    if low:
        return f"{'>=' if low[0] == '[' else '>'} {low[1:]}"
    return f"<= {maximum:g}" if maximum is not None else ""


def real(
    argument: str,
    value: Any,
    *,
    minimum: float | None = None,
    maximum: float | None = None,
    above: float | None = None,
    fix: str | None = None,
    error: ErrorKind = ArgumentError,
) -> float:
    """``value`` as a float, checked to be a finite number within the bounds.

    Args:
        argument: The argument's name, for the message.
        value: What was given.
        minimum: The least value allowed (inclusive).
        maximum: The largest value allowed (inclusive).
        above: A strict lower bound (``above=0``: positive).
        fix: The fix to print; by default, the bounds.
        error: The kind to raise.

    Raises:
        ArgumentError: (or ``error``) ``value`` is no finite number or out of bounds.
    """
    bounds = _bounds(minimum, maximum, above)
    want = f"a finite number {bounds}".rstrip()
    hint = fix or f"give {want}"
    if not is_real(value):
        raise error(argument, f"must be {want}, got {value!r}", hint)
    v = float(value)
    if (
        (above is not None and not v > above)
        or (minimum is not None and v < minimum)
        or (maximum is not None and v > maximum)
    ):
        raise error(argument, f"must be {want}, got {value!r}", hint)
    return v


def integer(
    argument: str,
    value: Any,
    *,
    minimum: int | None = None,
    maximum: int | None = None,
    fix: str | None = None,
    error: ErrorKind = ArgumentError,
) -> int:
    """``value`` as an int, checked to be an integer within the bounds.

    Raises:
        ArgumentError: (or ``error``) ``value`` is no integer or out of bounds.
    """
    bounds = _bounds(minimum, maximum, None)
    want = f"an integer {bounds}".rstrip()
    hint = fix or f"give {want}"
    if not is_integer(value):
        raise error(argument, f"must be {want}, got {value!r}", hint)
    if (minimum is not None and value < minimum) or (maximum is not None and value > maximum):
        raise error(argument, f"must be {want}, got {value!r}", hint)
    return int(value)


def probability(argument: str, value: Any, *, error: ErrorKind = ArgumentError) -> float:
    """``value`` as a float in [0, 1].

    Raises:
        ArgumentError: (or ``error``) ``value`` is no probability.
    """
    return real(argument, value, minimum=0.0, maximum=1.0, fix=f"e.g. {argument}=0.5", error=error)


def choice(
    argument: str, value: Any, choices: Collection[Any], *, error: ErrorKind = ArgumentError
) -> Any:
    """``value``, checked to be one of ``choices``.

    Raises:
        ArgumentError: (or ``error``) ``value`` is none of them.
    """
    try:
        known = value in choices
    except TypeError:  # unhashable
        known = False
    if not known:
        raise error(argument, f"unknown {value!r}", f"use one of {sorted(map(str, choices))}")
    return value


def keywords(function: str, given: Mapping[str, Any], allowed: Collection[str]) -> None:
    """Refuses a keyword argument ``function`` does not take (the first, by name).

    Raises:
        ArgumentError: A keyword of ``given`` is not in ``allowed``.
    """
    unknown = sorted(set(given) - set(allowed))
    if unknown:
        raise ArgumentError(
            unknown[0],
            f"{function}() takes no keyword {unknown[0]!r}",
            f"use one of {sorted(allowed)}",
        )
