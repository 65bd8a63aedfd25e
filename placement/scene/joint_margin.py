"""A designer's joint margin (beyond the paper): ``checks: {joint_margin_deg: 2}``.

The paper's joint-limit check (Eq. 15) accepts a placement whose spline passes 0.5 deg from
a limit, which the real cell (calibration, tool changes, a following error) does not
forgive. ``checks.joint_margin_deg`` (or ``joint_margin`` [rad]; default 0, the paper's)
keeps every joint that far from both ends of its range along the whole path.

It is applied in one place: the scene's robot is narrowed when the scene is read
(:func:`narrowed`: ``lower + m``, ``upper - m``), so every check that reads the robot's
range (the serial and batched fitness, the IK branches, the spline's limits between the
nodes) applies it without knowing of it. The scene keeps the true robot
(``Scene.full_robot``): :func:`true_limits` gives the problem back with it, for the
validation (whose ``range margin`` figures are then the true distances to the limits),
and :func:`smallest_margin` measures the answer's distance to the true limits from its
dense profile (``Evaluation.dense.q``), for the optimize summary.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from placement.errors import RobotModelError
from placement.fitness.problem import Problem
from placement.robot.model import Robot

__all__ = ["Margin", "format_margin", "narrowed", "smallest_margin", "true_limits"]


def narrowed(robot: Robot, margin: float) -> Robot:
    """The robot with every joint range narrowed by ``margin`` [rad] at both ends.

    Raises:
        RobotModelError: A range would be empty (``margin`` >= half of it).
    """
    if margin <= 0.0:
        return robot
    lower, upper = robot.lower + margin, robot.upper - margin
    bad = np.flatnonzero(lower >= upper)
    if bad.size:
        j = int(bad[0])
        half = math.degrees(0.5 * (robot.upper[j] - robot.lower[j]))
        raise RobotModelError(
            f"checks.joint_margin_deg: {math.degrees(margin):g} deg leaves no range for joint "
            f"{j + 1} (half its range is {half:.3g} deg); fix: give a smaller margin"
        )
    return dataclasses.replace(robot, lower=lower, upper=upper)


def true_limits(problem: Problem) -> Problem:
    """The problem with the robot's true joint ranges (a scene's ``full_robot``), every
    path's; the problem itself when it has no margin."""
    full = getattr(problem, "full_robot", None)
    if full is None or full is problem.robot:
        return problem
    others = tuple(dataclasses.replace(p, robot=full) for p in problem.other_paths)
    return dataclasses.replace(problem, robot=full, other_paths=others)


@dataclass(frozen=True)
class Margin:
    """The smallest distance of a motion to a joint limit.

    Attributes:
        margin: The distance [rad] (negative: outside the range).
        joint: The joint (0-based).
        s: Arc length where it is smallest [m].
        path: Index of the path (0 for a single path).
    """

    margin: float
    joint: int
    s: float
    path: int = 0

    def to_dict(self) -> dict[str, Any]:
        return {"margin": self.margin, "joint": self.joint, "s": self.s, "path": self.path}


def smallest_margin(problem: Problem, evaluation: Any) -> Margin | None:
    """The smallest distance to the true joint limits along the dense profile of every
    path of a feasible evaluation (``evaluation.dense``), None without one."""
    robot = getattr(problem, "full_robot", None) or problem.robot
    best: Margin | None = None
    for k, e in enumerate(getattr(evaluation, "per_path", (evaluation,))):
        dense = getattr(e, "dense", None)
        if not getattr(e, "feasible", False) or dense is None or not len(dense.s):
            return None
        m = np.minimum(dense.q - robot.lower, robot.upper - dense.q)
        i, j = np.unravel_index(int(np.argmin(m)), m.shape)
        if best is None or m[i, j] < best.margin:
            best = Margin(float(m[i, j]), int(j), float(dense.s[i]), k)
    return best


def format_margin(margin: Margin | None, asked: float = 0.0) -> str:
    """One line: the smallest joint margin [deg], where, and the scene's margin."""
    if margin is None:
        return "margin      - (no dense profile)"
    where = f"joint {margin.joint + 1} at s = {margin.s:.3f} m"
    if margin.path:
        where += f" of path {margin.path + 1}"
    return (
        f"margin      {math.degrees(margin.margin):.2f} deg to the nearest joint limit ({where}); "
        f"checks.joint_margin_deg {math.degrees(asked):g}"
    )
