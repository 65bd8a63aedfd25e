"""The time-optimal traversal of a placement's spline (beyond the paper), by ``toppra``.

A feasible placement fixes the joint spline q(s) (the cubic Hermite of Eq. 8-9 through its
nodes, in arc length s [m]); this module finds the fastest s(t) along it within the joint
speed limits (``Robot.speed_limits``, Eq. 16), the joint acceleration limits
(:func:`placement.fitness.cycle_time.joint_accel_limits`, when the model gives them), the
joint torque limits (finite ``Robot.torque_limits``: inverse dynamics by ``mj_inverse``
with the base-frame gravity ``base.rot.T g``, as the validation's replay) and an optional
bound on the path speed s_dot [m/s]. The time-optimal path
parameterization is toppra's (reachability analysis, Pham & Pham 2018), on a grid of
:data:`GRID_PER_SEGMENT` intervals per spline segment (at least :data:`GRID_POINTS` in
all) with a point just before every
interior node (q'' jumps there: both sides are constrained).

The ends: as the paper's constant law (and ``cycle_time``'s constant profile), the start
and the stop are taken as instantaneous by default: the speed at s = 0 and s = L is free
within the limits there (toppra's controllable sets are computed towards any end speed
the limits allow, and the profile starts at the largest controllable one), so the
traversal is never slower than the fastest constant speed nor than the fastest
trapezoid. ``rest=True`` starts and stops at rest (never slower than the trapezoid).

toppra's answer has a constant path acceleration u_i on each grid interval, so
s_dot^2 is linear in s there and the law is exact in closed form
(:class:`TimeOptimalSpeed`). Between grid points the limits are not constrained; the
profile is then checked at :data:`CHECK_POINTS` points inside every interval and slowed
by time scaling (s_dot -> k s_dot, s_ddot -> k^2 s_ddot: q_dot scales by k, q_ddot by k^2)
until every speed, acceleration and torque ratio is <= 1 + :data:`TOLERANCE` there
(:func:`traversal`). The replay of ``placement validate`` then passes its speed,
acceleration and torque checks by construction.

In a scene, ``speed: {type: time_optimal}`` gives the *marker* law
(``TimeOptimalSpeed()`` without a profile): the profile depends on the placement, so the
fitness, which searches the placement, skips the joint-speed check (the marker's s_dot is
0, as at the ends of a trapezoid: the MVR uses dX/ds) and the placement is timed after
the search; :func:`resolve` replaces the marker of every path by its profile, given the
placement (``evaluate``, ``validate``, ``render`` and the workflow's replay call it).
"""

from __future__ import annotations

import copy
import dataclasses
import itertools
import logging
import math
import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicHermiteSpline

from placement.errors import NoTrajectoryError, OptionError
from placement.fitness.cycle_time import CycleTime, cycle_times, joint_accel_limits
from placement.fitness.problem import Problem
from placement.fitness.trajectory import Placed, nodes_from_dicts
from placement.geometry.pose import Pose
from placement.path.speed_law import SpeedLaw
from placement.robot.model import Robot

__all__ = [
    "TimeOptimalSpeed",
    "Traversal",
    "placements_of",
    "resolve",
    "spline_traversal",
    "time_optimal_times",
    "timed_cycle_times",
    "traversal",
]

GRID_PER_SEGMENT = 4
"""toppra grid intervals per spline segment (besides the point just before each node)."""
GRID_POINTS = 200
"""Least number of toppra grid intervals over the whole path (besides the node points)."""
CHECK_POINTS = 4
"""Points inside each grid interval where the profile is checked after toppra."""
TOLERANCE = 1e-6
"""Relative excess over a limit the profile may keep at the check points."""
SAFETY = 1.0 - 1e-4
"""Limits handed to toppra are this fraction of the true ones (its solver's rounding)."""
MAX_SCALINGS = 8
"""Time-scaling passes of the post-check (torques do not scale exactly: gravity stays)."""
_NODE_GAP = 1e-4
"""The grid point before an interior node, as a fraction of its segment's length."""


class TimeOptimalSpeed(SpeedLaw):
    """The time-optimal s(t) of one placement's spline, or the scene's marker for it.

    Without a profile (``TimeOptimalSpeed()``, the scene's ``speed: {type: time_optimal}``)
    it only says that the path is to be traversed as fast as the limits allow: its
    s_dot is 0 (the fitness's joint-speed check, Eq. 16, holds by construction) and it has
    no time: ``duration``, ``time`` and ``arc_length`` raise until :func:`resolve` gives it
    the profile of a placement.

    With a profile (grid s_i [m], speeds s_dot_i [m/s], toppra's constant accelerations
    per interval): s_dot(s)^2 = s_dot_i^2 + 2 u_i (s - s_i) on [s_i, s_i+1], the time
    spent there 2 h_i / (s_dot_i + s_dot_i+1), and s(t) = s_i + s_dot_i tau + u_i tau^2 / 2.

    Args:
        max_speed: Bound on the path speed [m/s] (None: the joint limits alone).
        grid: Arc lengths s_i [m] (K,), increasing from 0 to L; with ``sdot``.
        sdot: Path speeds s_dot_i [m/s] (K,) >= 0.
        rest: Start and stop at rest (else the end speeds are free within the limits).
    """

    def __init__(
        self,
        max_speed: float | None = None,
        grid: ArrayLike | None = None,
        sdot: ArrayLike | None = None,
        *,
        rest: bool = False,
    ) -> None:
        self.rest = bool(rest)
        if max_speed is not None and not (math.isfinite(max_speed) and max_speed > 0.0):
            raise OptionError(
                "max_speed", f"must be a number > 0 [m/s], got {max_speed}", "e.g. 0.5"
            )
        self.max_speed = None if max_speed is None else float(max_speed)
        if (grid is None) != (sdot is None):
            raise OptionError("grid, sdot", "give both or neither", "pass toppra's grid and speeds")
        self._s = None if grid is None else np.asarray(grid, dtype=float)
        if self._s is None:
            return
        v = np.maximum(np.asarray(sdot, dtype=float), 0.0)
        if self._s.ndim != 1 or v.shape != self._s.shape or len(v) < 2:
            raise OptionError("grid, sdot", "need two arrays (K,) with K >= 2", "check them")
        h = np.diff(self._s)
        if not np.all(h > 0.0) or not np.all(np.isfinite(v)):
            raise OptionError("grid", "must increase, speeds be finite", "check toppra's output")
        if np.any(v[:-1] + v[1:] <= 0.0):
            raise OptionError("sdot", "an interval at rest", "the profile must move")
        self._v = v
        self._u = (v[1:] ** 2 - v[:-1] ** 2) / (2.0 * h)
        self._dt = 2.0 * h / (v[:-1] + v[1:])
        self._t = np.concatenate([[0.0], np.cumsum(self._dt)])

    @property
    def resolved(self) -> bool:
        """Whether it holds a placement's profile (else it is the scene's marker)."""
        return self._s is not None

    @property
    def grid(self) -> np.ndarray:
        """The grid s_i [m] (K,) of the profile."""
        return self._need().copy()

    @property
    def grid_speeds(self) -> np.ndarray:
        """s_dot_i [m/s] (K,) at the grid points."""
        self._need()
        return self._v.copy()

    def __repr__(self) -> str:
        state = f"T={self._t[-1]:.4g} s" if self.resolved else "marker"
        return f"TimeOptimalSpeed(max_speed={self.max_speed}, {state})"

    def _need(self) -> np.ndarray:
        if self._s is None:
            raise NoTrajectoryError(
                "speed: type time_optimal has no timing before a placement is given; fix: "
                "time it with placement.fitness.time_optimal.resolve(problem, placements)"
            )
        return self._s

    def _locate(self, s: ArrayLike, length: float) -> tuple[np.ndarray, np.ndarray]:
        grid = self._need()
        if abs(float(length) - grid[-1]) > 1e-9 * max(1.0, grid[-1]):
            raise OptionError(
                "length", f"{length} m, the profile's path is {grid[-1]} m", "time this path"
            )
        s = np.clip(np.asarray(s, dtype=float), 0.0, grid[-1])
        i = np.clip(np.searchsorted(grid, s, side="right") - 1, 0, len(grid) - 2)
        return i, s - grid[i]

    def breakpoints(self, length: float) -> np.ndarray:
        """The profile's interior grid points [m], where toppra's constant s_ddot changes
        (none for the marker, whose s_dot is 0 everywhere)."""
        if self._s is None:
            return np.zeros(0)
        self._locate(0.0, length)
        return self._s[1:-1].copy()

    def duration(self, length: float) -> float:
        self._locate(0.0, length)
        return float(self._t[-1])

    def speed(self, s: ArrayLike, length: float) -> np.ndarray:
        if not self.resolved:
            return _out(np.zeros(np.shape(s)))
        i, x = self._locate(s, length)
        return _out(np.sqrt(np.maximum(self._v[i] ** 2 + 2.0 * self._u[i] * x, 0.0)))

    def acceleration(self, s: ArrayLike, length: float) -> np.ndarray:
        """Path acceleration s_ddot [m/s^2] at ``s`` [m]: toppra's u_i of the interval
        (the marker's is 0)."""
        if not self.resolved:
            return _out(np.zeros(np.shape(s)))
        i, _ = self._locate(s, length)
        return _out(self._u[i].astype(float))

    def time(self, s: ArrayLike, length: float) -> np.ndarray:
        i, x = self._locate(s, length)
        v = np.sqrt(np.maximum(self._v[i] ** 2 + 2.0 * self._u[i] * x, 0.0))
        with np.errstate(invalid="ignore", divide="ignore"):
            dt = np.where(x > 0.0, 2.0 * x / (self._v[i] + v), 0.0)
        return _out(self._t[i] + dt)

    def arc_length(self, t: ArrayLike, length: float) -> np.ndarray:
        self._locate(0.0, length)
        t = np.clip(np.asarray(t, dtype=float), 0.0, self._t[-1])
        i = np.clip(np.searchsorted(self._t, t, side="right") - 1, 0, len(self._t) - 2)
        tau = np.minimum(t - self._t[i], self._dt[i])
        s = self._s[i] + self._v[i] * tau + 0.5 * self._u[i] * tau**2
        return _out(np.clip(s, self._s[i], self._s[i + 1]))

    def to_dict(self) -> dict[str, Any]:
        """The scene mapping (the marker's: the profile is the placement's, not the scene's)."""
        out: dict[str, Any] = {"type": "time_optimal"}
        if self.max_speed is not None:
            out["max_speed"] = self.max_speed
        if self.rest:
            out["rest"] = True
        return out

    def scaled(self, k: float) -> TimeOptimalSpeed:
        """The same profile k times as fast (0 < k): s_dot -> k s_dot, time -> time / k."""
        return TimeOptimalSpeed(self.max_speed, self._need(), self._v * float(k), rest=self.rest)


def _out(x: np.ndarray) -> np.ndarray:
    return x[()] if np.ndim(x) == 0 else x


@dataclass(frozen=True)
class Traversal:
    """The time-optimal traversal of one spline.

    Attributes:
        law: The profile (:class:`TimeOptimalSpeed`, resolved).
        time: Its duration T [s].
        ratios: Largest |value| / limit at the check points, per check ('speed',
            'accel', 'torque', 'path_speed'; those with limits only).
        binding: The check whose limit binds most (largest ratio).
        scalings: Time-scaling passes the post-check made (0: toppra's profile as is).
    """

    law: TimeOptimalSpeed
    time: float
    ratios: dict[str, float]
    binding: str
    scalings: int

    def to_dict(self) -> dict[str, Any]:
        return {"time": self.time, "ratios": dict(self.ratios), "binding": self.binding}


class _HermitePath:
    """The Hermite spline q(s) of Eq. 8-9 as a toppra geometric path (parameter s [m]),
    with the path speed appended as a last coordinate when it is bounded (q' = 1)."""

    def __init__(self, spline: CubicHermiteSpline, length: float, with_s: bool):
        self.spline, self.length, self.with_s = spline, float(length), with_s
        self._n = spline.c.shape[-1]

    def __call__(self, s, order: int = 0) -> np.ndarray:
        x = np.asarray(s, dtype=float)
        out = self.spline(x, order)
        if not self.with_s:
            return out
        extra = x if order == 0 else np.full(x.shape, 1.0 if order == 1 else 0.0)
        return np.concatenate([np.atleast_2d(out), np.atleast_1d(extra)[:, None]], axis=1)[
            0 if x.ndim == 0 else slice(None)
        ]

    def eval(self, s):
        return self(s, 0)

    def evald(self, s):
        return self(s, 1)

    def evaldd(self, s):
        return self(s, 2)

    @property
    def dof(self) -> int:
        return self._n + (1 if self.with_s else 0)

    @property
    def path_interval(self) -> np.ndarray:
        return np.array([0.0, self.length])

    @property
    def waypoints(self):
        return None


def _grid(s_nodes: np.ndarray, per_segment: int) -> np.ndarray:
    """toppra's grid: at least ``per_segment`` intervals per segment, and at least
    :data:`GRID_POINTS` in all (spread by length), and a point just before every interior
    node (the left side of q''s jump is constrained there)."""
    parts = [s_nodes[:1]]
    length = s_nodes[-1] - s_nodes[0]
    for a, b in itertools.pairwise(s_nodes):
        count = max(per_segment, math.ceil(GRID_POINTS * (b - a) / length))
        inner = np.linspace(a, b, count + 1)[1:]
        parts.append(inner[:-1])
        if b < s_nodes[-1]:
            parts.append([b - _NODE_GAP * (b - a)])
        parts.append([b])
    return np.unique(np.concatenate(parts))


def _inverse_dynamics(robot: Robot, base: Pose) -> Callable[..., np.ndarray]:
    """tau(q, q_dot, q_ddot) [N m] by ``mj_inverse`` on the robot's model with the gravity
    in the base frame (``base.rot.T g``) and constraints off, as the validation's replay."""
    model = copy.copy(robot.model)
    model.opt.gravity[:] = np.asarray(base.rot).T @ np.asarray(robot.model.opt.gravity)
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    data = mujoco.MjData(model)
    n = robot.n

    def inv_dyn(q, qd, qdd) -> np.ndarray:
        data.qpos[robot.qpos_adr] = q[:n]
        data.qvel[robot.dof_adr] = qd[:n]
        data.qacc[robot.dof_adr] = qdd[:n]
        mujoco.mj_inverse(model, data)
        return data.qfrc_inverse[robot.dof_adr].copy()

    return inv_dyn


def _check_points(grid: np.ndarray) -> np.ndarray:
    """CHECK_POINTS points strictly inside every grid interval (the spline piece and u_i of
    that interval), plus both ends nudged inward."""
    f = np.concatenate([[1e-9], np.arange(1, CHECK_POINTS + 1) / (CHECK_POINTS + 1), [1 - 1e-9]])
    h = np.diff(grid)
    return (grid[:-1, None] + h[:, None] * f[None, :]).reshape(-1)


def _ratios(
    law: TimeOptimalSpeed,
    spline: CubicHermiteSpline,
    length: float,
    s: np.ndarray,
    limits: dict[str, np.ndarray | float],
    inv_dyn: Callable[..., np.ndarray] | None,
) -> dict[str, float]:
    """Largest |value| / limit at arc lengths s per check (the exact spline and profile)."""
    sd = np.asarray(law.speed(s, length))
    sdd = np.asarray(law.acceleration(s, length))
    q, d1, d2 = spline(s), spline(s, 1), spline(s, 2)
    qd = d1 * sd[:, None]
    qdd = d2 * (sd**2)[:, None] + d1 * sdd[:, None]
    out = {"speed": float(np.max(np.abs(qd) / limits["speed"]))}
    if "accel" in limits:
        out["accel"] = float(np.max(np.abs(qdd) / limits["accel"]))
    if inv_dyn is not None:
        tau = np.array([inv_dyn(a, b, c) for a, b, c in zip(q, qd, qdd, strict=True)])
        lim = limits["torque"]
        finite = np.isfinite(lim)
        out["torque"] = float(np.max(np.abs(tau[:, finite]) / lim[finite]))
    if "path_speed" in limits:
        out["path_speed"] = float(np.max(sd) / limits["path_speed"])
    return out


def spline_traversal(
    s: ArrayLike,
    q: ArrayLike,
    dq_ds: ArrayLike,
    *,
    speed_limits: ArrayLike,
    accel_limits: ArrayLike | None = None,
    torque_limits: ArrayLike | None = None,
    inverse_dynamics: Callable[..., np.ndarray] | None = None,
    max_speed: float | None = None,
    rest: bool = False,
    grid_per_segment: int = GRID_PER_SEGMENT,
) -> Traversal:
    """The fastest s(t) along the Hermite spline through (s, q, dq/ds) (module docstring).

    Args:
        s: Node arc lengths (N,) [m], increasing from 0 to L.
        q: Node joint values (N, n) [rad].
        dq_ds: Node dq/ds (N, n) [rad/m] (Eq. 8-9).
        speed_limits: Joint-speed limits (n,) [rad/s].
        accel_limits: Joint-acceleration limits (n,) [rad/s^2], or None.
        torque_limits: Joint-torque limits (n,) [N m] (inf: none), or None; used with
            ``inverse_dynamics``.
        inverse_dynamics: tau(q, q_dot, q_ddot) [N m], or None (no torque limits).
        max_speed: Bound on the path speed s_dot [m/s], or None.
        rest: Start and stop at rest (default: the end speeds free within the limits).
        grid_per_segment: toppra grid intervals per spline segment (>= 1).

    Raises:
        OptionError: Malformed nodes or options.
        NoTrajectoryError: toppra finds no feasible parameterization (e.g. gravity alone
            exceeds a torque limit somewhere along the path).
    """
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    logging.getLogger("toppra").setLevel(logging.ERROR)  # its retries are expected
    s = np.asarray(s, dtype=float)
    q, dq = np.atleast_2d(np.asarray(q, dtype=float)), np.atleast_2d(np.asarray(dq_ds, float))
    if s.ndim != 1 or len(s) < 2 or q.shape != (len(s), q.shape[1]) or dq.shape != q.shape:
        raise OptionError("nodes", "need >= 2 nodes with s (N,), q and dq/ds (N, n)", "check them")
    if abs(s[0]) > 1e-12 or not np.all(np.diff(s) > 0.0):
        raise OptionError("nodes", "s must start at 0 and increase", "check the nodes")
    if (
        isinstance(grid_per_segment, bool)
        or not isinstance(grid_per_segment, numbers.Integral)
        or grid_per_segment < 1
    ):
        raise OptionError("grid_per_segment", f"{grid_per_segment!r}", "give an integer >= 1")
    length = float(s[-1])
    spline = CubicHermiteSpline(s, q, dq)
    with_s = max_speed is not None
    path = _HermitePath(spline, length, with_s)
    big = 1e12  # "no limit" for the appended path-speed coordinate and unlimited joints
    vmax = np.asarray(speed_limits, dtype=float)
    limits: dict[str, Any] = {"speed": vmax}
    v_all = np.append(vmax, max_speed) if with_s else vmax
    cons = [constraint.JointVelocityConstraint(SAFETY * np.column_stack([-v_all, v_all]))]
    if accel_limits is not None:
        amax = np.asarray(accel_limits, dtype=float)
        limits["accel"] = amax
        a_all = np.append(amax, big) if with_s else amax
        cons.append(
            constraint.JointAccelerationConstraint(
                SAFETY * np.column_stack([-a_all, a_all]),
                discretization_scheme=constraint.DiscretizationType.Interpolation,
            )
        )
    inv_dyn = None
    if inverse_dynamics is not None and torque_limits is not None:
        tmax = np.asarray(torque_limits, dtype=float)
        if np.any(np.isfinite(tmax)):
            inv_dyn = inverse_dynamics
            limits["torque"] = tmax
            t_all = np.where(np.isfinite(tmax), SAFETY * tmax, big)
            if with_s:
                t_all = np.append(t_all, big)

                def tau_of(qq, qd, qdd):
                    return np.append(inverse_dynamics(qq, qd, qdd), 0.0)
            else:
                tau_of = inverse_dynamics
            cons.append(
                constraint.JointTorqueConstraint(
                    tau_of, np.column_stack([-t_all, t_all]), np.zeros(len(t_all)),
                    discretization_scheme=constraint.DiscretizationType.Interpolation,
                )
            )  # fmt: skip
    if with_s:
        limits["path_speed"] = float(max_speed)
    grid = _grid(s, int(grid_per_segment))
    solver = algo.TOPPRA(cons, path, gridpoints=grid, solver_wrapper="seidel")
    sd_vec = None
    try:
        if rest:
            _, sd_vec, _ = solver.compute_parameterization(0.0, 0.0)
        else:
            # Free ends: the controllable sets towards any feasible end speed (toppra's own
            # routine, called with the end range instead of one end speed), then the
            # forward pass from the largest controllable start speed.
            x_end = float(solver.compute_feasible_sets()[-1, 1])
            own = solver.compute_controllable_sets
            k0 = own(0.0, math.sqrt(max(x_end, 0.0)))
            solver.compute_controllable_sets = lambda lo, hi: k0
            x0 = max(0.9999 * k0[0, 1], 0.0)  # just inside: the forward pass then needs no retry
            _, sd_vec, _ = solver.compute_parameterization(math.sqrt(x0), 0.0)
    except Exception:  # toppra raises bare errors from its solvers: report as infeasible
        sd_vec = None
    if sd_vec is None or not np.all(np.isfinite(sd_vec)):
        raise NoTrajectoryError(
            "time_optimal: toppra finds no traversal of the spline within the limits (a "
            "torque limit exceeded at rest?); fix: check the robot's limits or the placement"
        )
    law = TimeOptimalSpeed(max_speed, grid, np.maximum(sd_vec, 0.0), rest=rest)  # s_dot
    points = _check_points(grid)
    scalings = 0
    ratios = _ratios(law, spline, length, points, limits, inv_dyn)
    while scalings < MAX_SCALINGS and max(ratios.values()) > 1.0 + TOLERANCE:
        # Speeds scale by k, accelerations by k^2; torques at most like accelerations
        # (gravity stays), so the square root is a lower bound on the slow-down needed.
        k = 1.0
        for name, r in ratios.items():
            if r > 1.0:
                k = min(k, 1.0 / r if name in ("speed", "path_speed") else 1.0 / math.sqrt(r))
        law = law.scaled(k * (1.0 - 1e-9))
        ratios = _ratios(law, spline, length, points, limits, inv_dyn)
        scalings += 1
    if max(ratios.values()) > 1.0 + TOLERANCE:
        raise NoTrajectoryError(
            f"time_optimal: the profile keeps exceeding a limit ({ratios}); fix: give a finer "
            "grid (grid_per_segment) or check the torque limits"
        )
    binding = max(ratios, key=ratios.get)
    return Traversal(law, float(law.duration(length)), ratios, binding, scalings)


def traversal(
    problem: Problem, placed: Placed, *, grid_per_segment: int = GRID_PER_SEGMENT
) -> Traversal:
    """The time-optimal traversal of one path's placement (:func:`spline_traversal` with the
    problem's robot limits, the base-frame gravity of ``placed.base`` and, for a
    ``time_optimal`` speed law, its ``max_speed`` and ``rest``; else free ends).

    Args:
        problem: A single-path problem (one of ``problem.paths``).
        placed: Its placement: q_start, base pose, the nodes (s [m], q [rad], dq_ds [rad/m]).
        grid_per_segment: As :func:`spline_traversal`.
    """
    robot = problem.robot
    law = problem.speed_law if isinstance(problem.speed_law, TimeOptimalSpeed) else None
    nodes = list(placed.nodes)
    if len(nodes) < 2:
        raise NoTrajectoryError(f"{problem.file}: the placement has no spline to time")
    nodes = nodes_from_dicts(nodes)
    s = np.array([n.s for n in nodes])
    q, dq = np.array([n.q for n in nodes]), np.array([n.dq_ds for n in nodes])
    return spline_traversal(
        s,
        q,
        dq,
        speed_limits=robot.speed_limits,
        accel_limits=joint_accel_limits(robot),
        torque_limits=robot.torque_limits,
        inverse_dynamics=_inverse_dynamics(robot, placed.base),
        max_speed=None if law is None else law.max_speed,
        rest=False if law is None else law.rest,
        grid_per_segment=grid_per_segment,
    )


def _placed_list(problem: Problem, placements: Placed | Sequence[Placed]) -> list[Placed]:
    items = [placements] if isinstance(placements, Placed) else list(placements)
    if len(items) != len(problem.paths):
        raise OptionError(
            "placements", f"{len(items)} for {len(problem.paths)} paths", "give one per path"
        )
    return items


def resolve(problem: Problem, placements: Placed | Sequence[Placed]) -> Problem:
    """The problem with every ``time_optimal`` marker law replaced by the profile of its
    path's placement (other laws, and problems without a marker, are returned as they are).

    Args:
        problem: The problem (multi-path: ``problem.paths`` in order).
        placements: One :class:`Placed` per path (a single one for one path).
    """
    paths = problem.paths
    if not any(isinstance(p.speed_law, TimeOptimalSpeed) for p in paths):
        return problem
    items = _placed_list(problem, placements)

    def timed(p: Problem, placed: Placed) -> Problem:
        if not isinstance(p.speed_law, TimeOptimalSpeed):
            return p
        return dataclasses.replace(p, speed_law=traversal(p, placed).law, other_paths=())

    first = timed(paths[0], items[0])
    others = tuple(timed(p, x) for p, x in zip(paths[1:], items[1:], strict=True))
    return dataclasses.replace(problem, speed_law=first.speed_law, other_paths=others)


def time_optimal_times(
    problem: Problem,
    placements: Placed | Sequence[Placed],
    times: Sequence[CycleTime],
) -> tuple[CycleTime, ...]:
    """``times`` (:func:`placement.fitness.cycle_time.cycle_times`, one per path) with their
    ``time_optimal_time`` filled in by :func:`traversal` of each path's placement (None
    where toppra finds no traversal within the limits, e.g. gravity alone beyond a torque
    limit)."""
    items = _placed_list(problem, placements)
    return tuple(
        dataclasses.replace(t, time_optimal_time=_time_or_none(p, x))
        for p, x, t in zip(problem.paths, items, times, strict=True)
    )


def _time_or_none(problem: Problem, placed: Placed) -> float | None:
    try:
        return traversal(problem, placed).time
    except NoTrajectoryError:
        return None


def placements_of(problem: Problem, evaluation: Any) -> list[Placed]:
    """The :class:`Placed` of every path of a feasible evaluation (one base), in path order.

    Raises:
        NoTrajectoryError: The evaluation (or one of its paths) is infeasible.
    """
    if not getattr(evaluation, "feasible", False):
        reason = getattr(evaluation, "reason", None) or "infeasible"
        raise NoTrajectoryError(
            f"{problem.file}: no spline to time ({reason}); fix: time a feasible placement"
        )
    base = Pose.from_quat(evaluation.base_pos, evaluation.base_quat)
    per_path = getattr(evaluation, "per_path", (evaluation,))
    return [Placed(e.q_start, base, e.nodes) for e in per_path]


def timed_cycle_times(problem: Problem, evaluation: Any) -> tuple[CycleTime, ...]:
    """:func:`placement.fitness.cycle_time.cycle_times` of a feasible evaluation with the
    time-optimal traversal of every path filled in (``time_optimal_time``)."""
    times = cycle_times(problem, evaluation)
    return time_optimal_times(problem, placements_of(problem, evaluation), times)
