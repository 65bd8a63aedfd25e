"""When no placement passes validation: what binds, where on the path, and what to change.

Two causes are told apart.

The path itself demands unbounded accelerations
    where the desired velocity per unit arc length, dX_d/ds = [dp/ds; omega_s]
    (:meth:`placement.path.path.ToolPath.dpose_ds`), jumps: a corner of the position curve (the
    tangent turns at once) or a jump of the tool orientation's rate (a tangent tool where a
    line meets an arc: omega_s goes from 0 to 1/r at the join; a slerp key). At any path
    speed v > 0 the tool's angular velocity would jump by v |d omega_s| in no time; the
    joint spline through the nodes turns it over the node spacing, so the joint
    accelerations grow as the tolerance tightens and no placement passes at a useful
    speed. :func:`junctions` finds them from the path alone (the joins of the composite
    curve and every breakpoint, :meth:`ToolPath.breakpoints`, with the rate evaluated on both
    sides). The fix: blend the orientation over a length across the junction
    (``orientation: {..., blend_mm: 20}``, :class:`placement.path.orientation.BlendedOrientation`),
    or round a corner of the curve with an arc.
The speed law is too fast for the best placement
    the replay's joint speeds or accelerations exceed their limits, and the fastest
    traversal the best placement's spline allows within them
    (:func:`placement.fitness.cycle_time.spline_cycle_time`, the validation report's
    ``cycle_time``) is longer than the speed law's: ``speed.duration >= T`` (T of the
    constant speed, or of the trapezoid for a trapezoidal law).

:func:`diagnose` combines both with the report of the best placement into a
:class:`Diagnosis` whose :meth:`Diagnosis.lines` say it in a few lines.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from placement.fitness.problem import Problem
from placement.path.curves import Composite, Curve
from placement.path.orientation import BlendedOrientation, SlerpOrientation
from placement.path.path import ToolPath
from placement.path.speed_law import ConstantSpeed, Trapezoidal
from placement.sim.validate import CellReport, ValidationReport

__all__ = ["Diagnosis", "Junction", "diagnose", "junctions", "problem_junctions"]

RATE_JUMP = 1e-3
"""Smallest jump of the orientation rate |d omega_s| reported as a junction [rad/m]."""
TANGENT_JUMP = 1e-6
"""Smallest turn of the curve's tangent reported as a corner [rad]."""
BLEND_SUGGESTED = 0.02
"""Blend length suggested at a junction [m], at most half its shorter neighbouring piece."""
DURATION_CHECKS = ("joint_speed", "joint_acceleration", "joint_torques", "closed_loop")
"""Checks that a slower traversal relieves."""
_KINDS = {"Line": "line", "Arc": "arc", "Helix": "helix", "SplineCurve": "spline"}


@dataclass(frozen=True)
class Junction:
    """A point of the path where its velocity per unit arc length dX_d/ds jumps.

    Attributes:
        path: The path's label (its name in a multi-path scene).
        s: Arc length of the junction [m].
        where: Which pieces meet, as a reader of the scene finds them
            (``path.curve.segments[0] (line) -> segments[1] (arc)``).
        rate_jump: |omega_s(s+) - omega_s(s-)| [rad/m], the orientation rate's jump.
        tangent_jump: Angle between the tangents on both sides [rad] (a corner).
        blend: The suggested blend length [m].
        orientation: The orientation law's ``type`` key ('tangent', 'slerp', ...).
    """

    path: str
    s: float
    where: str
    rate_jump: float
    tangent_jump: float
    blend: float
    orientation: str

    def message(self) -> str:
        """One line: where, what jumps, and the fix."""
        parts = []
        if self.rate_jump >= RATE_JUMP:
            parts.append(
                f"the tool orientation's rate jumps by {math.degrees(self.rate_jump):.4g} deg/m "
                f"({self.rate_jump:.4g} 1/m)"
            )
        if self.tangent_jump >= TANGENT_JUMP:
            parts.append(f"the path turns a corner of {math.degrees(self.tangent_jump):.3g} deg")
        fixes = []
        if self.rate_jump >= RATE_JUMP:
            fixes.append(
                f"blend the orientation across it, orientation: {{type: {self.orientation}, "
                f"..., blend_mm: {self.blend * 1e3:.3g}}}"
            )
        if self.tangent_jump >= TANGENT_JUMP:
            fixes.append("round the corner with an arc segment")
        return (
            f"{self.where} at s = {self.s:.4f} m: {' and '.join(parts)}; at any speed the "
            f"joint accelerations there are unbounded; fix: {' and '.join(fixes)}"
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "path": self.path,
            "s": self.s,
            "where": self.where,
            "rate_jump": self.rate_jump,
            "tangent_jump": self.tangent_jump,
            "blend": self.blend,
            "message": self.message(),
        }


def _segment_of(curve: Curve, s: float) -> tuple[int, float, float] | None:
    """(index of the composite segment that starts at s, its start, its end) or None."""
    if not isinstance(curve, Composite):
        return None
    ends = np.concatenate([[0.0], np.cumsum([c.length for c in curve.curves])])
    k = int(np.argmin(np.abs(ends - s)))
    if 0 < k < len(curve.curves) and abs(ends[k] - s) <= 1e-9 * max(curve.length, 1.0):
        return k, float(ends[k - 1]), float(ends[k + 1])
    return None


def _where(path: ToolPath, s: float, prefix: str) -> tuple[str, float]:
    """The name of the pieces meeting at s and the length of the shorter one [m]."""
    curve, law = path.curve, path.orientation
    inner = law.inner if isinstance(law, BlendedOrientation) else law
    seg = _segment_of(curve, s)
    if seg is not None:
        k, a, b = seg
        kinds = [_KINDS.get(type(curve.curves[i]).__name__, "curve") for i in (k - 1, k)]
        return (
            f"{prefix}.curve.segments[{k - 1}] ({kinds[0]}) -> segments[{k}] ({kinds[1]})",
            min(s - a, b - s),
        )
    if isinstance(inner, SlerpOrientation):
        keys = inner.fractions * path.length
        k = int(np.argmin(np.abs(keys - s)))
        if abs(keys[k] - s) <= 1e-9 * max(path.length, 1.0):
            return f"{prefix}.orientation.keys[{k}]", float(min(s - keys[k - 1], keys[k + 1] - s))
    return f"{prefix}.curve", path.length / 2.0


def _orientation_type(path: ToolPath) -> str:
    law = path.orientation
    inner = law.inner if isinstance(law, BlendedOrientation) else law
    name = type(inner).__name__.removesuffix("Orientation").lower()
    return name or "tangent"


def junctions(path: ToolPath, *, label: str = "path", prefix: str = "path") -> list[Junction]:
    """The points of ``path`` where dX_d/ds jumps (orientation rate or tangent), in s order.

    Every internal breakpoint (composite joins, spline inflections, slerp keys, blend
    zone ends) is checked: the rate is evaluated just before it (s - 1e-7 L, analytic
    laws are exact to that) and at it (the later piece).

    Args:
        path: The path.
        label: The path's name in messages.
        prefix: The path's key in the scene file (``path``, ``paths[1]``).
    """
    L = path.length
    eps = 1e-7 * L
    out = []
    for s in path.breakpoints()[1:-1]:
        before, after = path.dpose_ds(np.array([s - eps, s]))
        seg = _segment_of(path.curve, float(s))
        if seg is not None:  # a join: the earlier segment's own end, exactly
            prev = path.curve.curves[seg[0] - 1]  # type: ignore[attr-defined]
            t0 = prev.tangent(prev.length)
        else:  # first order across eps: the curvature turns the tangent by |k| eps
            t0 = before[:3] + eps * path.curve.curvature_vector(s - eps)
        t1 = after[:3]
        turn = float(np.arctan2(np.linalg.norm(np.cross(t0, t1)), float(np.dot(t0, t1))))
        rate = float(np.linalg.norm(after[3:] - before[3:]))
        if rate < RATE_JUMP and turn < TANGENT_JUMP:
            continue
        where, room = _where(path, float(s), prefix)
        blend = min(BLEND_SUGGESTED, room)
        blend = math.floor(blend * 1e4) / 1e4 if blend >= 1e-4 else blend
        out.append(Junction(label, float(s), where, rate, turn, blend, _orientation_type(path)))
    return out


@dataclass(frozen=True)
class Diagnosis:
    """Why the best placement fails and what to change.

    Attributes:
        binds: The first failed check of the best placement (``path k:`` in a cell).
        message: That check's message.
        s: Arc length where it binds [m] (None when the report names no time).
        junctions: The junctions of the path(s) where dX_d/ds jumps.
        duration: The speed law's traversal time [s].
        min_duration: The shortest traversal within the joint speed and acceleration
            limits that the best placement's spline allows [s] (None without a report of
            it); a longer one than ``duration`` is the fix ``speed.duration >= ...``.
        speed_key: The speed law's key to change (``speed.duration``; ``speed.speed``
            for a constant law given by its speed, the fix then ``speed.speed <= v``).
        length: The path's length [m] (to turn a duration into a speed).
    """

    binds: str
    message: str
    s: float | None
    junctions: tuple[Junction, ...]
    duration: float
    min_duration: float | None
    speed_key: str = "speed.duration"
    length: float | None = None

    @property
    def needs_duration(self) -> bool:
        """A slower traversal is what the limits ask for (and no junction prevents it)."""
        check = self.binds.rpartition(": ")[2]
        return (
            check in DURATION_CHECKS
            and self.min_duration is not None
            and self.min_duration > self.duration * (1.0 + 1e-9)
        )

    def fixes(self) -> list[str]:
        """What to change, most effective first."""
        out = [j.message() for j in self.junctions]
        if self.needs_duration and self.min_duration is not None:
            slowest = math.ceil(self.min_duration * 100.0) / 100.0
            head = "or slow down: the" if self.junctions else "the"
            fix = f"{self.speed_key} >= {slowest:.2f} s"
            if self.speed_key.endswith(".speed") and self.length:
                # the speed at that duration, rounded down to 4 significant digits
                v = self.length / self.min_duration
                digits = 3 - math.floor(math.log10(v))
                fix = f"{self.speed_key} <= {math.floor(v * 10**digits) / 10**digits:.4g} m/s"
            out.append(
                f"{head} best placement's spline keeps within the joint speed and acceleration "
                f"limits from a duration of {self.min_duration:.2f} s (now "
                f"{self.duration:.2f} s); fix: {fix}"
            )
        if not out and self.binds != "nothing":
            out.append(
                f"{self.binds} is not relieved by a slower traversal; fix: check the cell, "
                "the limits and the tolerances, or raise the search's budget"
            )
        return out

    def lines(self) -> list[str]:
        """The diagnosis for people: what binds, where, then one line per fix."""
        where = "" if self.s is None else f" (s = {self.s:.4f} m)"
        return [f"binds: {self.binds}{where}: {self.message}", *self.fixes()]

    def to_dict(self) -> dict[str, Any]:
        return {
            "binds": self.binds,
            "message": self.message,
            "s": self.s,
            "junctions": [j.to_dict() for j in self.junctions],
            "duration": self.duration,
            "min_duration": self.min_duration,
            "fixes": self.fixes(),
        }


def _first_failure(report: ValidationReport) -> tuple[str, str, float | None]:
    for c in report.checks:
        if not c.passed:
            t = c.figures.get("t_at_max")
            worst = c.figures.get("worst_joint")
            if t is not None and worst in report.joint_names:
                t = float(np.asarray(t)[list(report.joint_names).index(worst)])
            elif c.name == "collisions" and c.figures.get("contact"):
                t = c.figures["contact"].get("t")
            elif c.name == "path_deviation":
                t = c.figures.get("t_max_position_deviation")
            elif c.name == "joint_limits":
                t = c.figures.get("t_worst")
            else:
                t = None
            return c.name, c.message, None if t is None else float(t)
    return "", "", None


def _min_duration(problem: Problem, report: ValidationReport) -> float | None:
    ct = report.cycle_time
    if ct is None:
        return None
    if isinstance(problem.speed_law, Trapezoidal):
        return float(ct.trapezoid_time)
    return float(ct.constant_time)


def _by_speed(law: object) -> bool:
    """The law is a constant speed given by its speed (``speed: {type: constant, speed:}``)."""
    return isinstance(law, ConstantSpeed) and "speed" in law.to_dict()


def problem_junctions(problem: Problem) -> list[Junction]:
    """:func:`junctions` of every path of the problem, named by their keys in the scene
    (``path``, or ``paths[k]``); cheap, so a caller may warn before the search."""
    paths = problem.paths
    found: list[Junction] = []
    for k, p in enumerate(paths):
        prefix = "path" if len(paths) == 1 else f"paths[{k}]"
        found += junctions(p.path, label=p.label, prefix=prefix)
    return found


def diagnose(problem: Problem, report: ValidationReport | CellReport) -> Diagnosis:
    """What binds in the best placement's report, where, and what to change (see the
    module docstring); in a cell, the first path that fails (its junctions included with
    those of every other path)."""
    paths = problem.paths
    found = problem_junctions(problem)
    reports = report.reports if isinstance(report, CellReport) else (report,)
    index = next((k for k, r in enumerate(reports) if not r.passed), 0)
    r, p = reports[index], paths[index]
    name, message, t = _first_failure(r)
    if not name and isinstance(report, CellReport):
        move = next((m for m in report.moves if not m.passed), None)
        if move is not None:
            name, message = (
                f"move {move.figures['from_path']}-{move.figures['to_path']}",
                move.message,
            )
    elif name and len(paths) > 1:
        name = f"path {index + 1}: {name}"
    if not name:
        name, message = "nothing", "every check passes"
    s = None if t is None else float(p.speed_law.arc_length(t, p.path.length))
    return Diagnosis(
        binds=name,
        message=message,
        s=s,
        junctions=tuple(found),
        duration=float(r.duration),
        min_duration=_min_duration(p, r),
        speed_key=("speed" if len(paths) == 1 else f"paths[{index}].speed")
        + (".speed" if _by_speed(p.speed_law) else ".duration"),
        length=float(p.path.length),
    )
