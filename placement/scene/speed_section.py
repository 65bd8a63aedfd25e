"""The ``speed:`` section of a scene file: how the path is traversed in time.

Schema (YAML), also accepted as ``path.speed_law``::

    speed: {type: constant, duration: 5.0}            # T [s], speed L/T
    speed: {type: constant, speed: 1.0}               # sdot [m/s], T = L/speed
    speed: {type: trapezoidal, duration: 6.0, accel_fraction: 0.2}

``constant`` takes exactly one of ``duration`` [s] and ``speed`` [m/s]; the paper's s(t) = t
is ``speed: 1.0``. ``trapezoidal`` accelerates uniformly over ``accel_fraction * duration``
[s], cruises, and decelerates symmetrically; accel_fraction in (0, 0.5], 0.5 being a
triangular profile. All numbers must be > 0. Unknown keys are errors (with a ``did you
mean`` hint). Errors read ``speed.duration: <what is wrong>; fix: <what to do>``. The laws
and their math are in :mod:`placement.path.speed_law`; :meth:`SpeedLaw.to_dict` writes the
mapping back.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from placement.path.speed_law import ConstantSpeed, SpeedLaw, Trapezoidal
from placement.scene.fields import Fields

__all__ = ["SPEED_EXAMPLE", "speed_law_from_dict", "speed_law_from_fields"]

SPEED_EXAMPLE = "{type: constant, duration: 5.0}"
"""A short example of the mapping, for messages."""

_FIELDS = {
    "constant": ("duration", "speed"),
    "trapezoidal": ("duration", "accel_fraction"),
}


def speed_law_from_fields(f: Fields) -> SpeedLaw:
    """Builds a speed law from the mapping ``f`` (schema in the module docstring).

    Args:
        f: The mapping, named and with the file and error type of the scene.

    Raises:
        ValueError: ``f.error``, one line naming the offending field, the problem and the fix.
    """
    kind = f.choice("type", tuple(_FIELDS))
    f.check_keys({"type", *_FIELDS[kind]}, context=f"type {kind}")
    if kind == "constant":
        given = [k for k in ("duration", "speed") if k in f.data]
        if len(given) != 1:
            f.fail(
                "",
                "type constant needs exactly one of duration [s] or speed [m/s], "
                f"got {given or 'neither'}",
                "keep one, e.g. speed: 1.0 (the paper's s(t)=t)",
            )
        key = given[0]
        fix = "give a positive number, duration in s, speed in m/s"
        value = f.number(key, positive=True, fix=fix)
        return f.construct(ConstantSpeed, **{key: value})
    for key in ("duration", "accel_fraction"):
        if key not in f.data:
            f.fail(
                key,
                "missing for type trapezoidal",
                "add it, e.g. {type: trapezoidal, duration: 6.0, accel_fraction: 0.2}",
            )
    duration = f.number("duration", positive=True, fix="give the traversal time in s, e.g. 6.0")
    frac = f.number("accel_fraction", positive=True, fix="give a value in (0, 0.5], e.g. 0.2")
    if frac > 0.5:
        f.fail(
            "accel_fraction",
            f"must be <= 0.5 (ramp up and down share the duration), got {frac}",
            "give a value in (0, 0.5], 0.5 being a triangular profile",
        )
    return f.construct(Trapezoidal, duration, frac)


def speed_law_from_dict(d: Mapping[str, Any], where: str = "speed_law") -> SpeedLaw:
    """Builds a speed law from a scene-file mapping (schema in the module docstring).

    Args:
        d: Mapping with ``type`` and the fields of that type.
        where: Dotted name of the mapping in the scene, used in error messages.

    Raises:
        SceneError: A ``ValueError``, ``"<where>.<field>: <problem>; fix: <fix>"`` (without
            the file, which the caller adds), naming the offending field, the problem and the fix.
    """
    return speed_law_from_fields(Fields(None, where, d, example=SPEED_EXAMPLE))
