"""The ``speed:`` section of a scene file: how the path is traversed in time.

Schema (YAML), also accepted as ``path.speed_law``::

    speed: {type: constant, duration: 5.0}            # T [s], speed L/T
    speed: {type: constant, speed: 1.0}               # sdot [m/s], T = L/speed
    speed: {type: trapezoidal, duration: 6.0, accel_fraction: 0.2}
    speed: {type: time_optimal}                       # as fast as the limits allow
    speed: {type: time_optimal, max_speed_mm_s: 200, rest: true}
    speed: {type: poses, s: [0, 0.1, 0.3], speeds: [0.1, 0.2, 0.1]}   # [m], [m/s]

``constant`` takes exactly one of ``duration`` [s] and ``speed`` [m/s]; the paper's s(t) = t
is ``speed: 1.0``. ``trapezoidal`` accelerates uniformly over ``accel_fraction * duration``
[s], cruises, and decelerates symmetrically; accel_fraction in (0, 0.5], 0.5 being a
triangular profile. ``time_optimal`` (beyond the paper) is the fastest traversal of the
placement's spline within the joint speed, acceleration and torque limits, by toppra
(:mod:`placement.fitness.time_optimal`); optional ``max_speed`` [m/s] (or
``max_speed_mm_s``) bounds the path speed, and ``rest: true`` starts and stops at rest
(default false: the end speeds are free within the limits, as the constant law's). Its
timing depends on the placement, so the scene holds a marker law that the search scores
without the joint-speed check and that ``evaluate``, ``validate`` and ``render`` time for
the placement at hand. ``poses`` is the law of a pose file's speed column
(:class:`placement.path.pose_file.PoseSpeed`, what its ``to_dict`` writes): the speeds
[m/s] at the arc lengths ``s`` [m] (from 0 to the path's length, strictly increasing),
s_dot^2 linear in s between them. All numbers must be > 0; over the scene's path the
traversal must take from :data:`MIN_DURATION` to :data:`MAX_DURATION` (1 ms to 1 h: the
replay of ``placement validate`` samples every millisecond), and accel_fraction must be at
least :data:`MIN_ACCEL_FRACTION`. Unknown keys are errors (with a ``did you mean`` hint). Errors
read ``speed.duration: <what is wrong>; fix: <what to do>``. The laws and their math are in
:mod:`placement.path.speed_law`; :meth:`SpeedLaw.to_dict` writes the mapping back.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from placement.fitness.time_optimal import TimeOptimalSpeed
from placement.path.pose_file import PoseSpeed
from placement.path.speed_law import ConstantSpeed, SpeedLaw, Trapezoidal
from placement.scene.fields import Fields, bound_text

__all__ = [
    "MAX_DURATION",
    "MIN_ACCEL_FRACTION",
    "MIN_DURATION",
    "SPEED_EXAMPLE",
    "check_timing",
    "speed_law_from_dict",
    "speed_law_from_fields",
]

MIN_DURATION = 1e-3
"""Shortest traversal of a path [s]."""

MAX_DURATION = 3600.0
"""Longest traversal of a path [s] (the collision replay samples it every millisecond)."""

MIN_ACCEL_FRACTION = 1e-3
"""Shortest ramp of a trapezoidal law, as a fraction of its duration."""

SPEED_EXAMPLE = "{type: constant, duration: 5.0}"
"""A short example of the mapping, for messages."""

_FIELDS = {
    "constant": ("duration", "speed"),
    "trapezoidal": ("duration", "accel_fraction"),
    "time_optimal": ("max_speed", "max_speed_mm_s", "rest"),
    "poses": ("s", "speeds"),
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
    if kind == "time_optimal":
        top = f.number(
            "max_speed",
            scale={"_mm_s": 1e-3},
            positive=True,
            fix="give the largest path speed, e.g. max_speed_mm_s: 200",
        )
        return f.construct(TimeOptimalSpeed, top, rest=f.boolean("rest", False))
    if kind == "poses":
        s, v = f.array("s", (-1,)), f.array("speeds", (-1,))
        if len(s) != len(v) or len(s) < 2 or s[0] != 0.0 or np.any(np.diff(s) <= 0.0):
            f.fail(
                "s",
                f"must be >= 2 arc lengths from 0, strictly increasing, one per speed "
                f"({len(v)} speeds), got {len(s)}",
                "give e.g. {type: poses, s: [0, 0.1, 0.3], speeds: [0.1, 0.2, 0.1]}",
            )
        return f.construct(PoseSpeed, s, v)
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
    if frac < MIN_ACCEL_FRACTION:
        f.fail(
            "accel_fraction",
            f"{frac:.3g} is degenerate (a ramp of {frac * duration:.3g} s)",
            f"give a value in [{MIN_ACCEL_FRACTION:g}, 0.5], e.g. 0.2",
        )
    if frac > 0.5:
        f.fail(
            "accel_fraction",
            f"must be <= 0.5 (ramp up and down share the duration), got {frac}",
            "give a value in (0, 0.5], 0.5 being a triangular profile",
        )
    return f.construct(Trapezoidal, duration, frac)


def check_timing(f: Fields, law: SpeedLaw | None, length: float) -> None:
    """Fails unless ``law`` traverses a path of ``length`` [m] in [MIN_DURATION, MAX_DURATION].

    Args:
        f: The speed law's mapping (its ``speed`` or ``duration`` key is named).
        law: The law read from ``f``; None checks nothing.
        length: The path's length [m].
    """
    if law is None or (isinstance(law, TimeOptimalSpeed) and not law.resolved):
        return  # timed per placement
    if isinstance(law, PoseSpeed) and abs(law.key_s[-1] - length) > 1e-9 * max(length, 1.0):
        f.fail(
            "s",
            f"ends at {law.key_s[-1]:.9g} m, not at the path's length {length:.9g} m",
            "give the arc lengths of the path's poses, the last one its length",
        )
    duration = law.duration(length)
    if MIN_DURATION <= duration <= MAX_DURATION:
        return
    span = f"{MIN_DURATION:g} to {MAX_DURATION:g} s"
    if "speed" in f.data:
        lo, hi = length / MAX_DURATION, length / MIN_DURATION
        f.fail(
            "speed",
            f"{f.data['speed']:g} m/s gives a duration of {duration:.3g} s over the path's "
            f"{length:.4g} m, outside {span}",
            f"give a speed in [{bound_text(lo)}, {bound_text(hi, up=False)}] m/s, "
            "or split the path",
        )
    f.fail(
        "duration",
        f"{duration:g} s is outside {span} for a traversal of the path",
        f"give a duration in [{MIN_DURATION:g}, {MAX_DURATION:g}] s, or split the path",
    )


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
