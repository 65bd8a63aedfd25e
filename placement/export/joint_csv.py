"""The joint trajectory as a CSV at a controller's rate.

The samples come from the trajectory the replay and the render play
(:mod:`placement.fitness.trajectory`): the cubic Hermite spline through the nodes (Eq. 8-9)
timed by the scene's speed law, and for several paths every path in order with the moves
between (:class:`~placement.fitness.trajectory.CellTrajectory`). A ``time_optimal`` speed
law is first timed by the placement (:func:`placement.fitness.time_optimal.resolve`).
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from placement.checks import real
from placement.files import write_text_atomic
from placement.fitness.cycle_time import joint_accel_limits
from placement.fitness.problem import Problem
from placement.fitness.time_optimal import resolve
from placement.fitness.trajectory import CellTrajectory, Placed, SplineTrajectory

DEFAULT_RATE = 250.0
"""Samples per second [Hz] (a common robot controller's interpolation rate)."""


def trajectory_of(
    scene: Problem, placements: Sequence[Placed]
) -> SplineTrajectory | CellTrajectory:
    """The timed trajectory of a placement: one :class:`Placed` per path of ``scene``."""
    scene = resolve(scene, list(placements) if scene.other_paths else placements[0])
    if scene.other_paths:
        return CellTrajectory(scene.paths, placements, joint_accel_limits(scene.robot))
    return SplineTrajectory(list(placements[0].nodes), scene.path.length, scene.speed_law)


def sample(
    scene: Problem, placements: Sequence[Placed], rate: float = DEFAULT_RATE
) -> tuple[np.ndarray, np.ndarray]:
    """Times t_k = k / rate [s] from 0 to the first sample at or after the end, and q(t_k)
    [rad] (K, n); the last row holds the end configuration (the spline is clamped there).

    Raises:
        ArgumentError: ``rate`` not a positive finite number.
    """
    rate = real("rate", rate, above=0.0, fix="give samples per second, e.g. 250")
    traj = trajectory_of(scene, placements)
    count = math.ceil(traj.duration * rate - 1e-9) + 1
    t = np.arange(count) / rate
    q, _, _ = traj.at_time(t)
    return t, q


def csv_text(t: np.ndarray, q: np.ndarray, joint_names: Sequence[str], *, degrees: bool) -> str:
    """The CSV: header ``t`` and the joint names (``<name>_deg`` in degrees), one row a
    sample; t [s], q [rad] or [deg], 12 significant digits."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["t", *(f"{n}_deg" if degrees else n for n in joint_names)])
    values = np.degrees(q) if degrees else q
    for tk, row in zip(t, values, strict=True):
        w.writerow([f"{tk:.12g}", *(f"{v:.12g}" for v in row)])
    return out.getvalue()


def write_joint_csv(
    scene: Problem,
    placements: Sequence[Placed],
    out: str | Path,
    *,
    rate: float = DEFAULT_RATE,
    degrees: bool = False,
) -> tuple[Path, int, float]:
    """Writes the sampled joint trajectory to ``out`` atomically.

    Returns:
        The file, the number of samples and the duration [s].
    """
    t, q = sample(scene, placements, rate)
    write_text_atomic(out, csv_text(t, q, scene.robot.joint_names, degrees=degrees))
    return Path(out), len(t), float(t[-1])
