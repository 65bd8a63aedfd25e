"""Reading one mapping of a YAML file with one-line errors naming the file and the field.

Every section reader of the scene (``robot``, ``path``, ``speed``, ``tolerance``,
``optimizer.floor`` ...) is a :class:`Fields`; a mistake raises an error (by default
:class:`~placement.errors.SceneError`, a ``ValueError``) whose message is one line
``<file>: <section>.<key>: <what is wrong>; fix: <what to do>``. With ``file=None`` the
message starts at the dotted field, for a caller that adds the file itself.

A quantity may have unit-suffixed spellings (:data:`LENGTH`: ``start`` [m] or ``start_mm``
[mm]; :data:`ANGLE`: ``angle`` [rad] or ``angle_deg`` [deg]); exactly one spelling may be
given, and the readers return SI values. A plain angle key [rad] whose value is beyond
:data:`RADIAN_LIMIT` (2 pi; a tighter limit where the quantity asks for it) is taken for
degrees written without ``_deg``, an error naming both fixes; the explicit spelling
``angle_rad`` says "radians, as written" and takes any value (:data:`EXPLICIT_RAD`). An
unknown key is an error with a ``did you mean`` hint when it is close to an allowed one.
"""

from __future__ import annotations

import difflib
import math
import numbers
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, NoReturn, TypeVar

import numpy as np

from placement.errors import SceneError

__all__ = [
    "ANGLE",
    "EXPLICIT_RAD",
    "LARGEST",
    "LENGTH",
    "PLAIN",
    "RADIAN_LIMIT",
    "Fields",
    "Units",
    "all_numbers",
    "as_integer",
    "boolean_problem",
    "bound_text",
    "number_problem",
    "show",
    "spellings",
]

T = TypeVar("T")

Units = tuple[tuple[str, float, str], ...]
"""Spellings of one quantity: (key suffix, factor to SI, unit name) for each."""

PLAIN: Units = (("", 1.0, ""),)
"""A key without unit spellings."""

LENGTH: Units = (("", 1.0, "m"), ("_mm", 1e-3, "mm"))
"""A length: ``key`` [m] or ``key_mm`` [mm]."""

EXPLICIT_RAD = "_rad"
"""The suffix of an angle in radians given on purpose: ``travel_rad: 5.0`` is 5 rad,
checked against no limit (the plain ``travel: 5.0`` is refused as likely degrees)."""

ANGLE: Units = (("", 1.0, "rad"), ("_deg", math.pi / 180.0, "deg"), (EXPLICIT_RAD, 1.0, "rad"))
"""An angle: ``key`` [rad], ``key_deg`` [deg] or ``key_rad`` [rad, any size]."""

RADIAN_LIMIT = 2.0 * math.pi
"""Largest magnitude of a plain angle key [rad] (a full turn): beyond it the value is
most likely in degrees. The stored q_start of a joint with a +-2 pi range stays within."""
_LIMIT_SLACK = 1e-9  # relative: a value a rounding above 2 pi is 2 pi


LARGEST = 1e9
"""Largest magnitude of a number in a scene (in the unit written): beyond it (1e300, a
40-digit integer) a value is a typo, and its squares would overflow."""

_LARGEST = "1e9"  # LARGEST, for messages


def show(v: Any, limit: int = 60) -> str:
    """``repr(v)`` cut to ``limit`` characters, for messages (a huge list, a 5000-digit int)."""
    try:
        text = repr(v)
    except ValueError:  # an int beyond Python's digit limit for str()
        text = f"<an integer of about {v.bit_length() * 0.30103:.0f} digits>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def bound_text(x: float, up: bool = True) -> str:
    """``x`` to two significant digits, rounded up (a lower bound in a fix) or down (an
    upper bound), so that the value shown is still within the bound: 5.73e-4 -> '0.00058'."""
    if x <= 0 or not math.isfinite(x):
        return f"{x:g}"
    scale = 10.0 ** (math.floor(math.log10(x)) - 1)
    digits = math.ceil(x / scale - 1e-9) if up else math.floor(x / scale + 1e-9)
    return f"{digits * scale:.6g}"


def number_problem(x: Any) -> str | None:
    """What is wrong with ``x`` as a scene number (None: a finite real of magnitude at
    most :data:`LARGEST`, not a boolean)."""
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        return f"must be a number, got {show(x)}"
    try:
        f = float(x)
    except (OverflowError, ValueError):
        f = math.inf
    if not math.isfinite(f):
        return f"must be a finite number, got {show(x)}"
    if abs(f) > LARGEST:
        return f"{f:g} is out of range (|value| <= {_LARGEST})"
    return None


def all_numbers(v: Any) -> bool:
    """Whether ``v`` is a number or nested lists of numbers (no text, no booleans)."""
    if isinstance(v, (list, tuple)):
        return all(all_numbers(x) for x in v)
    return not isinstance(v, bool) and isinstance(v, numbers.Real)


_YAML11_BOOLS = {
    "yes": "true",
    "on": "true",
    "y": "true",
    "no": "false",
    "off": "false",
    "n": "false",
}


def as_integer(v: Any) -> Any:
    """``v`` as an int when it is one, or a finite float with an integer value below 2**53
    (``1e3``: YAML 1.2 reads it as a float); else ``v`` unchanged (for the message)."""
    if isinstance(v, bool):
        return v
    if isinstance(v, numbers.Integral):
        return int(v)
    real = isinstance(v, numbers.Real) and math.isfinite(v)
    if real and float(v).is_integer() and abs(v) <= 2**53:
        return int(v)
    return v


def boolean_problem(v: Any) -> tuple[str, str]:
    """(problem, fix) for a value that is not true or false (YAML 1.1's yes/no/on/off are
    text under the scene's YAML 1.2 rules: the fix says which boolean to write)."""
    word = _YAML11_BOOLS.get(v.lower()) if isinstance(v, str) else None
    if word is not None:
        return (
            f"must be true or false, got {v!r} (text in YAML 1.2)",
            f"write {word}",
        )
    return f"must be true or false, got {show(v)}", "write true or false"


def spellings(key: str, units: Units = PLAIN) -> list[str]:
    """The keys that spell ``key`` in ``units`` (``['start', 'start_mm']`` for LENGTH)."""
    return [key + suffix for suffix, _, _ in units]


class Fields:
    """The keys of one mapping, checked against the allowed ones.

    Args:
        file: The file, for messages; None leaves it out (the caller adds it).
        prefix: Dotted name of the mapping (``optimizer.floor``), '' for the top level.
        data: The parsed mapping.
        allowed: The keys it may hold (any other is a typo: an error). None defers the
            check to :meth:`check_keys`, for mappings whose keys depend on a ``type``.
        error: The exception type raised.
        example: A short example of the mapping, for the fix when it is not a mapping.
    """

    def __init__(
        self,
        file: Path | None,
        prefix: str,
        data: Any,
        allowed: Iterable[str] | None = None,
        error: type[ValueError] = SceneError,
        *,
        example: str | None = None,
    ) -> None:
        self.file, self.prefix, self.error = file, prefix, error
        self.example = example
        self.allowed: set[str] | None = None
        if not isinstance(data, Mapping):
            fix = "write key: value pairs" + (f", e.g. {example}" if example else "")
            self.fail("", f"must be a mapping, got {type(data).__name__}", fix)
        self.data = data
        if allowed is not None:
            self.check_keys(allowed)

    # ----------------------------------------------------------------------- messages

    def where(self, key: str = "") -> str:
        """The dotted name of ``key`` ('' for the mapping itself)."""
        return f"{self.prefix}.{key}" if self.prefix and key else (self.prefix or key)

    def _raise(self, message: str) -> NoReturn:
        raise self.error(message if self.file is None else f"{self.file}: {message}")

    def fail(self, key: str, problem: str, fix: str) -> NoReturn:
        """Raises the one-line error for ``key`` ('' for the mapping itself)."""
        where = self.where(key)
        self._raise(f"{where}: {problem}; fix: {fix}" if where else f"{problem}; fix: {fix}")

    def construct(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """``fn(*args, **kwargs)``, its ValueError re-raised under this mapping's name.

        The constructors of the package word their errors ``<parameter>: <problem>; fix:
        ...``; this prefixes the dotted name, giving ``path.curve.radius: must be > 0 ...``.
        """
        try:
            return fn(*args, **kwargs)
        except ValueError as exc:
            message = f"{self.prefix}.{exc}" if self.prefix else str(exc)
        self._raise(message)

    # --------------------------------------------------------------------------- keys

    def check_keys(self, allowed: Iterable[str], *, context: str = "") -> None:
        """Fails on the first key (sorted) not in ``allowed``, suggesting the closest one.

        Args:
            allowed: The keys the mapping may hold.
            context: What decides the keys, for the message (``type line``).
        """
        self.allowed = set(allowed)
        unknown = sorted((k for k in self.data if k not in self.allowed), key=str)
        if not unknown:
            return
        key, valid = str(unknown[0]), sorted(self.allowed)
        close = difflib.get_close_matches(key, valid, n=1)
        hint = f"did you mean '{close[0]}'?" if close else "remove it"
        problem = f"unknown key for {context}" if context else "unknown key"
        self.fail(key, problem, f"{hint} (valid keys: {', '.join(valid)})")

    def one_of(self, *keys: str) -> str | None:
        """The one of ``keys`` that is present (an error if several are), or None."""
        present = [k for k in keys if k in self.data]
        if len(present) > 1:
            self.fail(present[1], f"given together with '{present[0]}'", "keep one")
        return present[0] if present else None

    def _spelling(self, key: str, units: Units, required: bool) -> tuple[str | None, float]:
        """The present spelling of ``key`` in ``units`` and its factor to SI, or (None, 1)."""
        names = " or ".join(
            f"'{key + s}' [{u}]" if u else f"'{key + s}'" for s, _, u in units if s != EXPLICIT_RAD
        )
        present = [k for k in spellings(key, units) if k in self.data]
        if len(present) > 1:
            self.fail(present[1], f"given together with '{present[0]}'", f"keep one: {names}")
        if not present:
            if required:
                self.fail(key, "missing", f"add {names}")
            return None, 1.0
        return present[0], next(f for s, f, _ in units if key + s == present[0])

    def spelling(self, key: str, units: Units) -> tuple[str, float, str] | None:
        """The present spelling of ``key`` in ``units``: (the key as written, its factor to
        SI, its unit name), or None when none is present (an error if several are)."""
        k, factor = self._spelling(key, units, required=False)
        if k is None:
            return None
        return k, factor, next(u for s, _, u in units if key + s == k)

    # ------------------------------------------------------------------------- values

    def number(
        self,
        key: str,
        default: float | None = None,
        *,
        positive: bool = False,
        minimum: float | None = None,
        scale: dict[str, float] | None = None,
        units: Units | None = None,
        required: bool = False,
        fix: str | None = None,
        angle_limit: float = RADIAN_LIMIT,
    ) -> float | None:
        """A number under ``key`` or one of its unit-suffixed spellings, in SI units.

        Args:
            key: The key.
            default: Returned when no spelling is present (and not ``required``).
            positive: Require > 0.
            minimum: Require >= minimum.
            scale: Unit suffixes and their factors to SI, e.g. {'_mm': 1e-3}.
            units: The spellings instead of ``scale``, e.g. :data:`LENGTH`.
            required: Fail when no spelling is present.
            fix: The fix for a wrong value, instead of the generic one.
            angle_limit: For an angle (``units`` :data:`ANGLE`): the largest magnitude
                [rad] of the plain key (:meth:`check_radians`).
        """
        if units is None:
            units = PLAIN + tuple((suffix, f, "") for suffix, f in (scale or {}).items())
        elif scale is not None:
            raise TypeError("Fields.number: give units or scale, not both")
        k, factor = self._spelling(key, units, required)
        if k is None:
            return default
        v = self.data[k]
        problem = number_problem(v)
        if problem is not None:
            if "out of range" in problem:
                fix = f"give a value of realistic size (|value| <= {_LARGEST})"
            self.fail(k, problem, fix or "write a plain number")
        if positive and v <= 0:
            self.fail(k, f"must be > 0, got {v}", fix or "use a positive value")
        if minimum is not None and v < minimum:
            self.fail(k, f"must be >= {minimum:g}, got {v}", fix or f"use a value >= {minimum:g}")
        if units is ANGLE:
            self.check_radians(key, k, v, angle_limit)
        return float(v) * factor

    def vector(
        self, key: str, size: int, *, scale: float = 1.0, positive: bool = False
    ) -> np.ndarray:
        """``size`` numbers under ``key``, times ``scale``."""
        v = self.data[key]
        if not isinstance(v, (list, tuple)) or len(v) != size:
            problem = f"must be a list of {size} numbers, got {show(v)}"
            self.fail(key, problem, f"give {size} numbers")
        for i, x in enumerate(v):
            problem = number_problem(x)
            if problem is not None:
                self.fail(f"{key}[{i}]", problem, f"give {size} finite numbers of realistic size")
        arr = np.array(v, dtype=float)
        if positive and np.any(arr <= 0):
            self.fail(key, "entries must be > 0", "use positive values")
        return arr * scale

    def array(
        self,
        key: str,
        shape: tuple[int, ...] = (3,),
        *,
        units: Units = PLAIN,
        required: bool = True,
    ) -> np.ndarray | None:
        """An array of finite numbers under ``key`` or a unit-suffixed spelling, in SI units.

        Args:
            key: The key.
            shape: The shape; -1 lets that axis have any length (``(-1, 3)``: points).
            units: The spellings, e.g. :data:`LENGTH`.
            required: Fail when no spelling is present; else None is returned.
        """
        k, factor = self._spelling(key, units, required)
        if k is None:
            return None
        v = self.data[k]
        want = {
            (3,): "[x, y, z]",
            (4,): "[w, x, y, z]",
            (-1, 3): "a list of [x, y, z]",
            (-1, 2): "a list of [x, y]",
        }
        hint = want.get(shape, f"an array of shape {shape}")
        a = None
        if all_numbers(v):
            try:
                a = np.asarray(v, dtype=float)
            except (TypeError, ValueError, OverflowError):  # ragged nesting, a huge int
                a = None
        if a is None:
            self.fail(k, f"must be numbers, got {show(v)}", f"give {hint}")
        ok = a.ndim == len(shape) and all(
            w in (-1, n) for w, n in zip(shape, a.shape, strict=False)
        )
        if not ok or not np.all(np.isfinite(a)):
            self.fail(k, f"must be {hint} of finite numbers, got {show(v)}", f"give {hint}")
        if np.any(np.abs(a) > LARGEST):
            self.fail(
                k,
                f"{float(np.max(np.abs(a))):g} is out of range (|value| <= {_LARGEST})",
                f"give {hint} of realistic size",
            )
        if units is ANGLE:
            self.check_radians(key, k, a)
        return a * factor

    def integer(
        self, key: str, default: int, *, minimum: int = 1, maximum: int | None = None
    ) -> int:
        """An integer in [minimum, maximum] under ``key``, or ``default``.

        A float with an integer value (``1e3``, which YAML 1.2 reads as a float) counts.
        """
        v = as_integer(self.data.get(key, default))
        if not isinstance(v, int) or v < minimum:
            self.fail(key, f"must be an integer >= {minimum}, got {show(v)}", "write e.g. 3")
        if maximum is not None and v > maximum:
            self.fail(key, f"{v} is far more than needed", f"use at most {maximum}")
        return v

    def boolean(self, key: str, default: bool) -> bool:
        """true or false under ``key``, or ``default``."""
        v = self.data.get(key, default)
        if not isinstance(v, bool):
            self.fail(key, *boolean_problem(v))
        return v

    def name(self, key: str, default: str) -> str:
        """A name under ``key`` (or ``default``) that is safe as a file name.

        Names become file names (``renders/<name>_map.png``): a name with a path
        separator, a NUL or that is ``.`` or ``..`` would write elsewhere, so it is an
        error. A number is taken as its text (``name: 7``).
        """
        v = self.data.get(key, default)
        if isinstance(v, bool) or not isinstance(v, (str, int)):
            self.fail(key, f"must be text, got {show(v)}", "write e.g. name: my_cell")
        text = str(v)
        bad = [c for c in ("/", "\\", "\0") if c in text]
        if not text.strip() or text in (".", "..") or bad:
            why = f"holds {bad[0]!r}" if bad else f"{text!r} is not a name"
            safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in text).strip("._")
            self.fail(
                key,
                f"{why}: a name is a name, not a path (it names output files)",
                f"write e.g. name: {safe or 'my_cell'}",
            )
        return text

    def choice(self, key: str, choices: Sequence[str], default: str | None = None) -> str:
        """One of ``choices`` under ``key``, or ``default`` (None: the key is required)."""
        v = self.data.get(key, default)
        if v not in choices:
            valid = f"use one of {', '.join(choices)}"
            if v is None:
                self.fail(key, "missing", valid)
            close = difflib.get_close_matches(
                v if isinstance(v, str) else show(v), list(choices), n=1
            )
            self.fail(
                key,
                f"unknown value {show(v)}",
                f"did you mean '{close[0]}'? ({valid})" if close else valid,
            )
        return v

    def interval(self, key: str) -> tuple[float, float]:
        """[lo, hi] under ``key`` with lo <= hi."""
        lo, hi = self.vector(key, 2)
        if lo > hi:
            self.fail(key, f"lower bound {lo:g} > upper bound {hi:g}", "write [lo, hi]")
        return float(lo), float(hi)

    def check_radians(self, key: str, given: str, value: Any, limit: float = RADIAN_LIMIT) -> None:
        """Fails when the plain angle key ``key`` [rad] holds a value beyond ``limit``.

        Such a value is most likely in degrees (``euler: [0, 180, 0]``); the fix names
        ``<key>_deg`` and the explicit ``<key>_rad``, which takes any value.

        Args:
            key: The quantity's key (``euler``).
            given: The spelling present (only ``key`` itself is checked).
            value: The value(s) as written.
            limit: The largest magnitude [rad].
        """
        if given != key:
            return
        worst = float(np.max(np.abs(np.asarray(value, dtype=float)), initial=0.0))
        if worst <= limit * (1.0 + _LIMIT_SLACK):
            return
        written = show(self.data.get(given, value))
        bound = "2 pi" if limit == RADIAN_LIMIT else f"{math.degrees(limit):g} deg"
        self.fail(
            key,
            f"{worst:g} rad ({math.degrees(worst):g} deg) is beyond {bound}: likely degrees "
            "written in a radian field",
            f"use {key}_deg: {written} for degrees, or {key}{EXPLICIT_RAD}: {written} if "
            "you mean radians",
        )

    def _angle_key(self, key: str) -> tuple[str | None, float]:
        """The present spelling of ``key`` [rad] or ``key_deg`` [deg] and its scale to rad."""
        return self._spelling(key, ANGLE, required=False)

    def angle(self, key: str) -> float | None:
        """An angle [rad] given as ``key`` [rad] or ``key_deg``, or None."""
        k, scale = self._angle_key(key)
        if k is None:
            return None
        v = self.number(k)
        self.check_radians(key, k, v)
        return v * scale

    def angles(self, key: str, size: int) -> np.ndarray | None:
        """``size`` angles [rad] given as ``key`` [rad] or ``key_deg``, or None."""
        k, scale = self._angle_key(key)
        if k is None:
            return None
        v = self.vector(k, size)
        self.check_radians(key, k, v)
        return v * scale

    def angle_interval(self, key: str) -> tuple[float, float] | None:
        """An interval [lo, hi] of angles [rad] given as ``key`` [rad] or ``key_deg``, or None."""
        k, scale = self._angle_key(key)
        if k is None:
            return None
        lo, hi = self.interval(k)
        self.check_radians(key, k, [lo, hi])
        return lo * scale, hi * scale

    # -------------------------------------------------------------------- sub-mappings

    def child(
        self,
        key: str,
        data: Any,
        allowed: Iterable[str] | None = None,
        *,
        example: str | None = None,
    ) -> Fields:
        """A :class:`Fields` for ``data``, nested under ``key`` (same file and error)."""
        return Fields(self.file, self.where(key), data, allowed, self.error, example=example)

    def sub(
        self, key: str, allowed: Iterable[str] | None = None, *, example: str | None = None
    ) -> Fields:
        """The mapping under ``key`` (required), as a :class:`Fields`; see :meth:`child`."""
        if key not in self.data:
            self.fail(key, "missing", f"add '{key}'" + (f", e.g. {example}" if example else ""))
        return self.child(key, self.data[key], allowed, example=example)

    def sequence(self, key: str, *, min_size: int = 1, what: str, example: str) -> list[Any]:
        """The list under ``key`` (required), of at least ``min_size`` entries.

        Args:
            key: The key.
            min_size: Fewest entries.
            what: What the entries are, for the message (``curves``).
            example: A short example list, for the fix.
        """
        if key not in self.data:
            self.fail(key, "missing", f"add '{key}', e.g. {example}")
        v = self.data[key]
        if not isinstance(v, (list, tuple)) or len(v) < min_size:
            size = "a non-empty list of" if min_size == 1 else f"a list of at least {min_size}"
            self.fail(key, f"must be {size} {what}, got {show(v)}", f"give e.g. {example}")
        return list(v)
