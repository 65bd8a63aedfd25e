"""The verdicts of a validation: one check's result, one path's report, a cell's report,
and the tables that print them.

:class:`CheckResult` (one check), :class:`ValidationReport` (every check of one path, in
the order of :data:`CHECKS`) and :class:`CellReport` (every path of a multi-path scene and
the moves between them) are frozen dataclasses with SI figures and ``to_dict`` for JSON;
:func:`format_report` and :func:`format_cell_report` print them for people (mm, deg).

Imports from the fitness (the tolerance and cycle-time types) and :mod:`placement.files`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from placement.files import json_ready
from placement.fitness.approximation import Tolerance
from placement.fitness.cycle_time import CellCycleTime, CycleTime, cell_cycle_time

CHECKS = (
    "path_deviation",
    "joint_limits",
    "joint_speed",
    "joint_acceleration",
    "collisions",
    "joint_torques",
    "closed_loop",
)
"""The checks of a report, in order."""


@dataclass(frozen=True)
class CheckResult:
    """The outcome of one check.

    Attributes:
        name: One of :data:`CHECKS`.
        passed: The check holds.
        figures: Its figures in SI units (m, rad, s, N m; per-joint lists in joint order).
        message: One line for people (mm, deg), with the figures that decide.
    """

    name: str
    passed: bool
    figures: dict[str, Any]
    message: str

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (non-finite numbers as None)."""
        return {
            "name": self.name,
            "passed": self.passed,
            "message": self.message,
            "figures": json_ready(self.figures),
        }


@dataclass(frozen=True)
class ValidationReport:
    """All checks of one placement.

    Attributes:
        scene: The scene's name.
        scene_file: The scene file.
        joint_names: The arm's joints, in the order of the per-joint figures.
        duration: Traversal time T [s].
        dt: Spacing of the replay samples [s] (at most the requested dt).
        samples: Number of replay samples (both ends included).
        tracking_tolerance: Position [m] and orientation [rad] tolerance of the closed loop.
        checks: One result per check, in the order of :data:`CHECKS`.
        cycle_time: The fastest constant speed and trapezoid the spline allows within the
            joint limits (:func:`placement.fitness.cycle_time.spline_cycle_time`), the
            figure to compare placements by beside the AMMVR.
    """

    scene: str
    scene_file: str
    joint_names: tuple[str, ...]
    duration: float
    dt: float
    samples: int
    tracking_tolerance: Tolerance
    checks: tuple[CheckResult, ...]
    cycle_time: CycleTime | None = None

    @property
    def passed(self) -> bool:
        """Every check passed."""
        return all(c.passed for c in self.checks)

    @property
    def failed(self) -> list[str]:
        """Names of the failed checks."""
        return [c.name for c in self.checks if not c.passed]

    def check(self, name: str) -> CheckResult:
        """The result of check ``name``.

        Raises:
            KeyError: No such check.
        """
        for c in self.checks:
            if c.name == name:
                return c
        raise KeyError(f"no check {name!r}; the checks are {list(CHECKS)}")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields, SI units; ``checks`` maps each name to its result."""
        return {
            "scene": self.scene,
            "scene_file": self.scene_file,
            "passed": self.passed,
            "failed": self.failed,
            "joint_names": list(self.joint_names),
            "duration": self.duration,
            "dt": self.dt,
            "samples": self.samples,
            "tracking_tolerance": {
                "position": self.tracking_tolerance.position,
                "orientation": self.tracking_tolerance.orientation,
            },
            "checks": {c.name: c.to_dict() for c in self.checks},
            "cycle_time": None if self.cycle_time is None else self.cycle_time.to_dict(),
        }


@dataclass(frozen=True)
class CellReport:
    """The validation of a multi-path scene: each path replayed, and the moves between
    consecutive paths (:class:`~placement.fitness.trajectory.Transition`: back off along
    the tool axis, a joint move, approach; rest to rest within the speed and acceleration
    limits) checked for contacts.

    Attributes:
        scene: The scene's name.
        scene_file: The scene file.
        names: The paths' names, in order.
        reports: One report per path.
        moves: One ``collisions`` result per move (path k to k + 1), with its duration.
    """

    scene: str
    scene_file: str
    names: tuple[str, ...]
    reports: tuple[ValidationReport, ...]
    moves: tuple[CheckResult, ...]

    @property
    def passed(self) -> bool:
        """Every path and every move passed."""
        return all(r.passed for r in self.reports) and all(m.passed for m in self.moves)

    @property
    def failed(self) -> list[str]:
        """'path k: check' and 'move k-(k+1): collisions' entries."""
        out = [f"path {k}: {c}" for k, r in enumerate(self.reports, 1) for c in r.failed]
        return out + [f"move {k}-{k + 1}" for k, m in enumerate(self.moves, 1) if not m.passed]

    @property
    def cycle_time(self) -> CellCycleTime | None:
        """The cell at the joint limits: every path's fastest profile plus the moves."""
        times = [r.cycle_time for r in self.reports]
        if any(t is None for t in times):
            return None
        return cell_cycle_time(times, moves=[m.figures["duration"] for m in self.moves])

    @property
    def duration(self) -> float:
        """The cell's motion time: every path at its speed law and every move [s]."""
        return sum(r.duration for r in self.reports) + sum(
            m.figures["duration"] for m in self.moves
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields, SI units; each path's report under ``paths``."""
        return {
            "scene": self.scene,
            "scene_file": self.scene_file,
            "passed": self.passed,
            "failed": self.failed,
            "duration": self.duration,
            "paths": [
                {"name": n, **r.to_dict()} for n, r in zip(self.names, self.reports, strict=True)
            ],
            "moves": [m.to_dict() for m in self.moves],
            "cycle_time": None if self.cycle_time is None else self.cycle_time.to_dict(),
        }


def _row(label: str, values: Sequence[float], fmt: str) -> str:
    cells = [format(v, fmt) if v is not None and math.isfinite(v) else "-" for v in values]
    return f"{label:<22} " + " ".join(f"{c:>8}" for c in cells)


def format_report(report: ValidationReport) -> str:
    """A readable table: one line per check (result and figures), then per-joint figures."""
    c = {r.name: r for r in report.checks}
    lines = [
        f"validate   {report.scene} ({report.scene_file})",
        f"replay     {report.duration:.3f} s, {report.samples} samples every "
        f"{report.dt * 1e3:.3g} ms; collisions every "
        f"{c['collisions'].figures['step'] * 1e3:.3g} ms",
    ]
    loop = c["closed_loop"].figures
    if "timestep" in loop:
        lines.append(
            f"servo      {loop['steps']} steps of {loop['timestep'] * 1e3:.3g} ms (mj_step), "
            f"computed torque, omega {loop['omega']:.4g} rad/s, zeta {loop['damping_ratio']:g}, "
            "torques clipped to the limits"
        )
    if report.cycle_time is not None:
        ct = report.cycle_time
        lines.append(
            f"cycle      at the joint limits: constant {ct.constant_speed * 1e3:.4g} mm/s -> "
            f"{ct.constant_time:.3f} s, trapezoid {ct.trapezoid_speed * 1e3:.4g} mm/s -> "
            f"{ct.trapezoid_time:.3f} s (the scene's speed law: {report.duration:.3f} s)"
        )
    lines += ["", f"{'check':<20} {'result':<6} figures"]
    for r in report.checks:
        lines.append(f"{r.name:<20} {'pass' if r.passed else 'FAIL':<6} {r.message}")
    lines += ["", f"{'per joint':<22} " + " ".join(f"{n:>8}" for n in report.joint_names)]
    deg = 180.0 / math.pi
    accel = c["joint_acceleration"].figures
    rows = [
        ("|q_dot| / limit", c["joint_speed"].figures["fraction"], 1.0, ".3f"),
        ("|q_ddot| / limit", accel["fraction"], 1.0, ".3f"),
        ("|tau| / limit", c["joint_torques"].figures["fraction"], 1.0, ".3f"),
        ("servo effort / limit", loop.get("peak_effort"), 1.0, ".3f"),
        ("servo |tau| [N m]", loop.get("peak_torque"), 1.0, ".4g"),
        ("max |tau| [N m]", c["joint_torques"].figures["max_abs_tau"], 1.0, ".4g"),
        ("range margin [deg]", c["joint_limits"].figures["min_margin"], deg, ".2f"),
        ("servo error [deg]", loop.get("max_joint_error"), deg, ".2g"),
    ]
    if accel["fraction"] is None:
        rows[1] = ("|q_ddot| [deg/s^2]", accel["max_abs_qddot"], deg, ".4g")
    for label, values, scale, fmt in rows:
        if values is not None:
            lines.append(_row(label, [scale * float(v) for v in values], fmt))
    lines += ["", "PASS" if report.passed else f"FAIL: {', '.join(report.failed)}"]
    return "\n".join(lines)


def format_cell_report(report: CellReport) -> str:
    """Each path's table (:func:`format_report`), then the moves and the cell's verdict."""
    parts = []
    for k, (name, r) in enumerate(zip(report.names, report.reports, strict=True), 1):
        parts.append(f"== path {k}: {name}")
        parts.append(format_report(r))
    lines = ["== moves between paths"]
    lines += [f"{'pass' if m.passed else 'FAIL':<6} {m.message}" for m in report.moves]
    lines += [
        f"cell motion time {report.duration:.3f} s (paths at their speed laws, moves at the "
        "joint limits)",
        *(
            [
                f"cell cycle time at the joint limits {report.cycle_time.trapezoid_time:.3f} s "
                "(each path's fastest trapezoid, and the moves)"
            ]
            if report.cycle_time is not None
            else []
        ),
        "",
        "PASS" if report.passed else f"FAIL: {', '.join(report.failed)}",
    ]
    return "\n".join([*parts, *lines])
