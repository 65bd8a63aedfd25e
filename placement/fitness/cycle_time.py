"""The cycle time a placement allows: the fastest traversal of its spline within the joint limits.

A feasible placement fixes the joint-space spline q(s) through its nodes (the cubic Hermite
of Eq. 8-9, in arc length s [m]); a speed law s(t) only times it. Along the spline

    q_dot = q'(s) s_dot,        q_ddot = q''(s) s_dot^2 + q'(s) s_ddot,

with q' = dq/ds [rad/m] (quadratic on each segment, continuous at the nodes) and
q'' = d2q/ds2 [rad/m^2] (linear on each segment, it jumps at the nodes: both sides count).
The limits are the robot's joint speeds (``Robot.speed_limits`` [rad/s], Eq. 16) and the
model's ``joint_accel_limits`` custom numeric [rad/s^2] (the numeric the replay of
:mod:`placement.sim.validate` checks; :func:`joint_accel_limits` reads it).

Two profiles are timed, both symmetric and exact to rounding:

constant speed (s_dot = v, the paper's kind of speed law; the start and the stop are
    taken as instantaneous, as the scene's constant law does)::

        v* = min_j min( vmax_j / max_s |q'_j| , sqrt(amax_j / max_s |q''_j|) ),  T = L / v*

trapezoid (from rest at constant s_ddot = a up to v, cruise, down at -a to rest).
    The two-parameter search over (a, v) is reduced to one parameter by time scaling:
    (a, v) -> (k^2 a, k v) keeps the ramp length s_a = v^2 / (2 a) (the shape of s_dot(s))
    and scales q_dot by k and q_ddot by k^2. So for each ramp length the largest feasible
    (a, v) is in closed form: with g(s) = s_dot / v (sqrt(s / s_a) up, 1 cruising,
    sqrt((L - s) / s_a) down) and the accelerations per v^2 (q'' s / s_a + q' / (2 s_a) up,
    q'' cruising, q'' (L - s) / s_a - q' / (2 s_a) down)::

        v(s_a) = min_j min( vmax_j / max_s |q'_j g| , sqrt(amax_j / max_s |q_ddot_j / v^2|) )
        a = v^2 / (2 s_a),   T(s_a) = L / v + v / a = (L + 2 s_a) / v(s_a)

    T is minimized over s_a in (0, L/2] (L/2: a triangle, no cruise). T(s_a) is piecewise
    smooth with kinks where a phase switch crosses a node (q'' jumps there) and several
    local minima, so: a grid of ramp lengths (:data:`RAMP_GRID`: geometric near 0, uniform
    up to L/2, plus the node kinks), then golden-section refinement on log s_a between the
    neighbours of the :data:`REFINED` best local minima of the grid. This is the "for each
    v, the largest feasible a" search, solved exactly per ramp length instead of by
    bisection, so every profile tried is feasible by construction; the minimum is the best
    found (on the shipped scenes within 1e-4 of a 20,000-point scan, and below it).

The maxima over s are exact: on each piece (a segment within one phase) every term is a
polynomial of degree <= 2 in s (|q'|, |q''|, the ramp accelerations), or s q'^2 and
(L - s) q'^2 (the squared ramp speeds), whose stationary points are the roots of the ramp
accelerations, themselves quadratics. Those stationary points, the segment ends (both
sides), the phase switches s_a and L - s_a (both phases) and ``samples_per_segment``
uniform samples of each segment are where the limits are evaluated.

:func:`cycle_time` gives both profiles for a placement of one path, :func:`cycle_times`
for each path of a multi-path placement; :func:`cell_cycle_time` sums the times of the
paths of one cell (the moves between the paths are not counted).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from placement.checks import is_integer, is_real
from placement.errors import NoTrajectoryError, OptionError, RobotModelError
from placement.fitness.approximation import hermite_coefficients
from placement.fitness.problem import Problem
from placement.path.speed_law import ConstantSpeed, SpeedLaw, Trapezoidal
from placement.robot.model import Robot

ACCEL_LIMITS_NUMERIC = "joint_accel_limits"
"""Custom numeric of the robot model with joint-acceleration limits [rad/s^2] (the one
source: the replay of :mod:`placement.sim.validate` reads it through
:func:`joint_accel_limits` too)."""
SAMPLES_PER_SEGMENT = 32
"""Default uniform samples per spline segment (besides the exact stationary points)."""
RAMP_GRID = (32, 224)
"""Ramp lengths of the trapezoid's grid: geometric over 1e-6 L .. 0.01 L, then uniform up to
L/2 (the node positions s and L - s below L/2 are added: T(s_a) has kinks there)."""
REFINED = 3
"""Local minima of the grid refined by golden-section search, best first."""
GOLDEN_STEPS = 40
"""Golden-section steps of each refinement (the bracket shrinks by 0.618 per step)."""
CHECKS = ("speed", "accel")
"""What binds: a joint-speed limit or a joint-acceleration limit."""


def joint_accel_limits(robot: Robot) -> np.ndarray | None:
    """The model's ``joint_accel_limits`` [rad/s^2] (n,), or None when it has none.

    Raises:
        RobotModelError: The numeric exists but does not hold n positive numbers.
    """
    a = robot.numeric(ACCEL_LIMITS_NUMERIC)
    if a is None:
        return None
    if a.shape != (robot.n,) or not np.all(np.isfinite(a)) or np.any(a <= 0):
        raise RobotModelError(
            f"{robot.model_path}: custom numeric '{ACCEL_LIMITS_NUMERIC}' must hold "
            f"{robot.n} positive joint-acceleration limits [rad/s^2]; fix: correct its data"
        )
    return a


@dataclass(frozen=True)
class Limit:
    """Where a profile's limit binds.

    Attributes:
        joint: Joint index (0-based, as :attr:`Infeasibility.joint`).
        check: 'speed' or 'accel' (:data:`CHECKS`).
        s: Arc length [m] where it binds.
        phase: 'constant', or the trapezoid's 'up', 'cruise' or 'down'.
    """

    joint: int
    check: str
    s: float
    phase: str

    def to_dict(self) -> dict[str, Any]:
        return {"joint": self.joint, "check": self.check, "s": self.s, "phase": self.phase}


@dataclass(frozen=True)
class CycleTime:
    """The fastest traversals of a placement's spline within the joint limits.

    Attributes:
        length: Path length L [m].
        constant_speed: Fastest constant path speed v* [m/s].
        constant_time: L / v* [s].
        constant_limit: What binds at v*.
        trapezoid_speed: Cruise speed v of the fastest trapezoid [m/s] (its peak).
        trapezoid_accel: Its path acceleration a [m/s^2] (inf without acceleration limits).
        trapezoid_time: Its duration L / v + v / a [s].
        trapezoid_ramp: Arc length of each ramp, v^2 / (2 a) [m].
        trapezoid_limit: What binds in it.
        accel_limited: Whether the model gives acceleration limits (without them only the
            joint speeds bind and the trapezoid is the constant speed, a = inf).
        time_optimal_time: The time-optimal traversal [s] (toppra, with the torques:
            :mod:`placement.fitness.time_optimal` fills it in), or None when not computed.
    """

    length: float
    constant_speed: float
    constant_time: float
    constant_limit: Limit
    trapezoid_speed: float
    trapezoid_accel: float
    trapezoid_time: float
    trapezoid_ramp: float
    trapezoid_limit: Limit
    accel_limited: bool = True
    time_optimal_time: float | None = None

    def constant_law(self) -> SpeedLaw:
        """The constant-speed profile as a scene speed law (s_dot = v*)."""
        return ConstantSpeed(speed=self.constant_speed)

    def trapezoid_law(self) -> SpeedLaw:
        """The trapezoid as a scene speed law (:class:`Trapezoidal`: duration and ramp
        fraction v / a / T); the constant law when there is no acceleration limit."""
        if not math.isfinite(self.trapezoid_accel):
            return self.constant_law()
        ramp_time = self.trapezoid_speed / self.trapezoid_accel
        fraction = min(ramp_time / self.trapezoid_time, 0.5)
        return Trapezoidal(self.trapezoid_time, fraction)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (SI units; an infinite acceleration is None)."""
        return {
            "length": self.length,
            "accel_limited": self.accel_limited,
            "constant": {
                "speed": self.constant_speed,
                "time": self.constant_time,
                "limit": self.constant_limit.to_dict(),
            },
            "trapezoid": {
                "speed": self.trapezoid_speed,
                "accel": self.trapezoid_accel if math.isfinite(self.trapezoid_accel) else None,
                "time": self.trapezoid_time,
                "ramp": self.trapezoid_ramp,
                "limit": self.trapezoid_limit.to_dict(),
            },
            "time_optimal": None
            if self.time_optimal_time is None
            else {"time": self.time_optimal_time},
        }


@dataclass(frozen=True)
class CellCycleTime:
    """The cycle time of a cell that follows several paths one after the other.

    Attributes:
        constant_time: Sum of the paths' constant-speed times and the moves [s].
        trapezoid_time: Sum of the paths' trapezoid times and the moves [s].
        moves_time: The moves between the paths included in both [s] (0: not counted).
        paths: Number of paths.
        time_optimal_time: Sum of the paths' time-optimal times and the moves [s], None
            unless every path has one.
    """

    constant_time: float
    trapezoid_time: float
    moves_time: float
    paths: int
    time_optimal_time: float | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "constant_time": self.constant_time,
            "trapezoid_time": self.trapezoid_time,
            "time_optimal_time": self.time_optimal_time,
            "moves_time": self.moves_time,
            "paths": self.paths,
        }


def cell_cycle_time(times: Sequence[CycleTime], *, moves: Sequence[float] = ()) -> CellCycleTime:
    """The cell total: the sum of the per-path times, plus the moves between the paths.

    Args:
        times: The CycleTime of every path (:func:`cycle_times`).
        moves: Durations of the moves between consecutive paths [s] (e.g. the
            ``duration`` of the validation's moves, ``CellReport.moves``); none by default.

    Raises:
        OptionError: ``times`` is empty or holds something else than CycleTime, or a move
            duration is not a finite number >= 0.
    """
    times = list(times)
    if not times:
        raise OptionError("times", "empty", "give the CycleTime of every path of the cell")
    for i, t in enumerate(times):
        if not isinstance(t, CycleTime):
            raise OptionError(
                f"times[{i}]", f"a {type(t).__name__}, not a CycleTime", "pass cycle_time(...)"
            )
    extra = 0.0
    for i, m in enumerate(moves):
        if not is_real(m) or m < 0.0:
            raise OptionError(f"moves[{i}]", f"{m!r} is not a duration", "give seconds >= 0")
        extra += float(m)
    return CellCycleTime(
        float(sum(t.constant_time for t in times)) + extra,
        float(sum(t.trapezoid_time for t in times)) + extra,
        extra,
        len(times),
        None
        if any(t.time_optimal_time is None for t in times)
        else float(sum(t.time_optimal_time for t in times)) + extra,
    )


# --- the spline's derivatives ------------------------------------------------------------


@dataclass(frozen=True)
class _Spline:
    """Per-segment coefficients: q'(x) = B + 2 C x + 3 D x^2, q''(x) = 2 C + 6 D x, x = s - s0."""

    s0: np.ndarray  # (S,)
    h: np.ndarray  # (S,)
    b: np.ndarray  # (S, n)
    c: np.ndarray
    d: np.ndarray

    @classmethod
    def of(cls, s: np.ndarray, q: np.ndarray, dq: np.ndarray) -> _Spline:
        h = np.diff(s)
        _, b, c, d = hermite_coefficients(h, q[:-1], q[1:], dq[:-1], dq[1:])
        return cls(s[:-1], h, b, c, d)

    def derivatives(self, k: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """q' (P, n) and q'' (P, n) at local offsets x (P,) [m] of segments k (P,)."""
        xx = x[:, None]
        b, c, d = self.b[k], self.c[k], self.d[k]
        return b + 2.0 * c * xx + 3.0 * d * xx**2, 2.0 * c + 6.0 * d * xx

    def locate(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Segment index and local offset of arc lengths s (inside [0, L])."""
        k = np.clip(np.searchsorted(self.s0, s, side="right") - 1, 0, len(self.s0) - 1)
        return k, np.clip(s - self.s0[k], 0.0, self.h[k])


def quadratic_roots(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> list[np.ndarray]:
    """Real roots of a x^2 + b x + c (NaN where none), the linear case included."""
    with np.errstate(all="ignore"):
        disc = b * b - 4.0 * a * c
        sq = np.sqrt(np.where(disc >= 0.0, disc, np.nan))
        qq = -0.5 * (b + np.copysign(sq, b))  # the stable form
        r1, r2 = qq / a, c / qq
        linear = np.abs(a) <= 1e-12 * (np.abs(b) + np.abs(c) + 1e-300)
        r1 = np.where(linear, -c / b, r1)
        r2 = np.where(linear, np.nan, r2)
        vertex = np.where(np.abs(a) > 0.0, -b / (2.0 * a), np.nan)
    return [r1, r2, vertex]


def _points(sp: _Spline, length: float, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """The evaluation points (segment, local offset): uniform samples with both ends, and
    the stationary points of every term of every joint inside each segment."""
    nseg, n = sp.b.shape
    t = np.linspace(0.0, 1.0, samples + 1)
    ks = [np.repeat(np.arange(nseg), len(t))]
    xs = [(t[None, :] * sp.h[:, None]).reshape(-1)]
    s0 = sp.s0[:, None]
    rem = length - s0
    b, c, d = sp.b, sp.c, sp.d
    with np.errstate(all="ignore"):
        cands = [np.where(np.abs(d) > 0.0, -c / (3.0 * d), np.nan)]  # vertex of q'
    # Up ramp: f = q' + 2 s q'' = (B + 4 C s0) + (6 C + 12 D s0) x + 15 D x^2.
    cands += quadratic_roots(15.0 * d, 6.0 * c + 12.0 * d * s0, b + 4.0 * c * s0)
    # Down ramp: g = 2 (L - s) q'' - q' = (4 C R - B) + (12 D R - 6 C) x - 15 D x^2.
    cands += quadratic_roots(-15.0 * d, 12.0 * d * rem - 6.0 * c, 4.0 * c * rem - b)
    x = np.concatenate([np.broadcast_to(v, (nseg, n)) for v in cands], axis=1)  # (S, 7 n)
    inside = np.isfinite(x) & (x > 0.0) & (x < sp.h[:, None])
    rows, cols = np.nonzero(inside)
    ks.append(rows)
    xs.append(x[rows, cols])
    return np.concatenate(ks), np.concatenate(xs)


@dataclass(frozen=True)
class _Samples:
    s: np.ndarray  # (P,)
    d1: np.ndarray  # q' (P, n)
    d2: np.ndarray  # q'' (P, n)


def _smallest_ratio(values: np.ndarray, limits: np.ndarray) -> tuple[float, int, int]:
    """min over points and joints of limit_j / |value_ij|: (ratio, point, joint)."""
    with np.errstate(divide="ignore"):
        r = limits / np.abs(values)
    i, j = np.unravel_index(int(np.argmin(r)), r.shape)
    return float(r[i, j]), int(i), int(j)


class _Timer:
    """The bounds of the two profiles for one spline."""

    def __init__(self, sp: _Spline, length: float, samples: int, vmax, amax):
        self.sp, self.length, self.vmax, self.amax = sp, float(length), vmax, amax
        k, x = _points(sp, self.length, samples)
        d1, d2 = sp.derivatives(k, x)
        self.base = _Samples(sp.s0[k] + x, d1, d2)

    def constant(self) -> tuple[float, Limit]:
        """v* (q_dot = q' v, q_ddot = q'' v^2) and what binds."""
        p = self.base
        v, i, j = _smallest_ratio(p.d1, self.vmax)
        check = "speed"
        if self.amax is not None:
            v2, ia, ja = _smallest_ratio(p.d2, self.amax)
            if math.sqrt(v2) < v:
                v, i, j, check = math.sqrt(v2), ia, ja, "accel"
        return v, Limit(j, check, float(p.s[i]), "constant")

    def _at(self, s: np.ndarray) -> _Samples:
        k, x = self.sp.locate(s)
        d1, d2 = self.sp.derivatives(k, x)
        return _Samples(s, d1, d2)

    def trapezoid(self, ramp: float) -> tuple[float, Limit]:
        """The largest cruise speed with ramps of length ``ramp`` [m] (0 < ramp <= L/2)."""
        L = self.length
        # The phase switches, evaluated in both adjacent phases.
        sw = self._at(np.array([ramp, L - ramp]))
        p = _Samples(
            np.concatenate([self.base.s, sw.s]),
            np.concatenate([self.base.d1, sw.d1]),
            np.concatenate([self.base.d2, sw.d2]),
        )
        s = p.s
        m = len(self.base.s)
        up = s <= ramp
        down = s >= L - ramp
        cruise = ~up & ~down
        up[m] = down[m + 1] = True  # the switch points belong to both of their phases
        cruise[m:] = ramp < 0.5 * L
        g = np.sqrt(np.clip(np.minimum(np.minimum(s, L - s) / ramp, 1.0), 0.0, 1.0))
        speed = p.d1 * g[:, None]
        v, i, j = _smallest_ratio(speed, self.vmax)
        check, phase = "speed", "up" if s[i] <= ramp else "down" if s[i] >= L - ramp else "cruise"
        if self.amax is None:
            return v, Limit(j, check, float(s[i]), phase)
        for name, mask, acc in (
            ("up", up, p.d2 * (s / ramp)[:, None] + p.d1 / (2.0 * ramp)),
            ("cruise", cruise, p.d2),
            ("down", down, p.d2 * ((L - s) / ramp)[:, None] - p.d1 / (2.0 * ramp)),
        ):
            if not np.any(mask):
                continue
            v2, ia, ja = _smallest_ratio(np.where(mask[:, None], acc, 0.0), self.amax)
            if math.sqrt(v2) < v:
                v, i, j, check, phase = math.sqrt(v2), ia, ja, "accel", name
        return v, Limit(j, check, float(s[i]), phase)


def _ramp_grid(s: np.ndarray, length: float) -> np.ndarray:
    """Ramp lengths to try (sorted, in (0, L/2]): :data:`RAMP_GRID` and the node kinks."""
    geo, lin = RAMP_GRID
    half = 0.5 * length
    kinks = np.concatenate([s, length - s])
    grid = np.concatenate([
        np.geomspace(1e-6 * length, 1e-2 * length, geo, endpoint=False),
        np.linspace(1e-2 * length, half, lin),
        kinks[(kinks > 1e-2 * length) & (kinks < half)],
    ])  # fmt: skip
    return np.unique(grid)


def _golden(f, lo: float, hi: float, steps: int) -> tuple[float, float]:
    """Minimum of f on [lo, hi] by golden-section search: (x, f(x))."""
    r = (math.sqrt(5.0) - 1.0) / 2.0
    a, b = lo, hi
    x1, x2 = b - r * (b - a), a + r * (b - a)
    f1, f2 = f(x1), f(x2)
    for _ in range(steps):
        if f1 <= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - r * (b - a)
            f1 = f(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + r * (b - a)
            f2 = f(x2)
    return (x1, f1) if f1 <= f2 else (x2, f2)


def spline_cycle_time(
    s: np.ndarray,
    q: np.ndarray,
    dq_ds: np.ndarray,
    *,
    speed_limits: np.ndarray,
    accel_limits: np.ndarray | None,
    samples_per_segment: int = SAMPLES_PER_SEGMENT,
) -> CycleTime:
    """Both profiles for the Hermite spline through nodes (s, q, dq/ds) (the module's method).

    Args:
        s: Node arc lengths (N,) [m], increasing, s[0] = 0 and s[-1] = L.
        q: Node joint values (N, n) [rad].
        dq_ds: Node dq/ds (N, n) [rad/m].
        speed_limits: Joint-speed limits (n,) [rad/s].
        accel_limits: Joint-acceleration limits (n,) [rad/s^2], or None for none.
        samples_per_segment: Uniform samples per segment (>= 1) besides the exact
            stationary points.

    Raises:
        OptionError: A bad option or malformed nodes.
    """
    _check_samples(samples_per_segment)
    s = np.asarray(s, dtype=float)
    q, dq = np.atleast_2d(np.asarray(q, dtype=float)), np.atleast_2d(np.asarray(dq_ds, float))
    if s.ndim != 1 or len(s) < 2 or q.shape != (len(s), q.shape[1]) or dq.shape != q.shape:
        raise OptionError("nodes", "need >= 2 nodes with s (N,), q and dq/ds (N, n)", "check them")
    if not np.all(np.diff(s) > 0.0) or not (np.all(np.isfinite(q)) and np.all(np.isfinite(dq))):
        raise OptionError("nodes", "s must increase and q, dq/ds be finite", "check the nodes")
    vmax = np.asarray(speed_limits, dtype=float)
    amax = None if accel_limits is None else np.asarray(accel_limits, dtype=float)
    length = float(s[-1] - s[0])
    sp = _Spline.of(s - s[0], q, dq)
    timer = _Timer(sp, length, int(samples_per_segment), vmax, amax)
    v_c, lim_c = timer.constant()
    lim_c = Limit(lim_c.joint, lim_c.check, lim_c.s + float(s[0]), lim_c.phase)
    if amax is None:
        return CycleTime(length, v_c, length / v_c, lim_c, v_c, math.inf, length / v_c, 0.0,
                         lim_c, accel_limited=False)  # fmt: skip

    def duration(log_ramp: float) -> float:
        ramp = min(math.exp(log_ramp), 0.5 * length)
        return (length + 2.0 * ramp) / timer.trapezoid(ramp)[0]

    grid = np.log(_ramp_grid(s - s[0], length))
    times = np.array([duration(g) for g in grid])
    x, t = float(grid[int(np.argmin(times))]), float(times.min())
    inner = np.nonzero((times[1:-1] <= times[:-2]) & (times[1:-1] <= times[2:]))[0] + 1
    for i in inner[np.argsort(times[inner])][:REFINED]:
        xi, ti = _golden(duration, grid[i - 1], grid[i + 1], GOLDEN_STEPS)
        if ti < t:
            x, t = xi, ti
    ramp = min(math.exp(x), 0.5 * length)
    v_t, lim_t = timer.trapezoid(ramp)
    lim_t = Limit(lim_t.joint, lim_t.check, lim_t.s + float(s[0]), lim_t.phase)
    a_t = v_t**2 / (2.0 * ramp)
    return CycleTime(
        length, v_c, length / v_c, lim_c, v_t, a_t, length / v_t + v_t / a_t, ramp, lim_t
    )


def _check_samples(n: Any) -> None:
    if not is_integer(n) or n < 1:
        raise OptionError("samples_per_segment", f"must be an integer >= 1, got {n!r}", "e.g. 32")


def _nodes_of(problem: Problem, evaluation: Any) -> Sequence[Any]:
    nodes = getattr(evaluation, "nodes", None)
    if getattr(evaluation, "feasible", True) is False or nodes is None or len(nodes) < 2:
        reason = getattr(evaluation, "reason", None) or "fewer than two nodes"
        raise NoTrajectoryError(
            f"{problem.file}: the placement is infeasible ({reason}); fix: time a feasible "
            "placement"
        )
    return nodes


def _time_nodes(robot: Robot, nodes: Sequence[Any], samples_per_segment: int) -> CycleTime:
    return spline_cycle_time(
        np.array([n.s for n in nodes]),
        np.array([n.q for n in nodes]),
        np.array([n.dq_ds for n in nodes]),
        speed_limits=robot.speed_limits,
        accel_limits=joint_accel_limits(robot),
        samples_per_segment=samples_per_segment,
    )


def cycle_time(
    problem: Problem, evaluation: Any, *, samples_per_segment: int = SAMPLES_PER_SEGMENT
) -> CycleTime:
    """The cycle time a feasible placement of one path allows (both profiles of the module
    docstring).

    Args:
        problem: The problem (robot limits; the path length is the nodes' last s).
        evaluation: A feasible :class:`~placement.fitness.evaluation.Evaluation` of one path
            (or anything with ``nodes`` of s [m], q [rad], dq_ds [rad/m], such as a
            ``Placed``); a multi-path evaluation goes to :func:`cycle_times`.
        samples_per_segment: Uniform samples per spline segment (>= 1) besides the exact
            stationary points.

    Returns:
        The :class:`CycleTime`.

    Raises:
        OptionError: ``samples_per_segment`` is not an integer >= 1, or the evaluation has
            several paths.
        NoTrajectoryError: The placement is infeasible (no spline to time).
        RobotModelError: The model's ``joint_accel_limits`` numeric is malformed.
    """
    _check_samples(samples_per_segment)
    paths = getattr(evaluation, "paths", ())
    if len(paths) > 1:
        raise OptionError(
            "evaluation",
            f"an evaluation of {len(paths)} paths",
            "use cycle_times(problem, evaluation) and cell_cycle_time(...) for the cell",
        )
    return _time_nodes(problem.robot, _nodes_of(problem, evaluation), samples_per_segment)


def cycle_times(
    problem: Problem, evaluation: Any, *, samples_per_segment: int = SAMPLES_PER_SEGMENT
) -> tuple[CycleTime, ...]:
    """The cycle time of each path of a feasible placement (one for a single path), in the
    order of ``problem.paths``; :func:`cell_cycle_time` sums them.

    Args:
        problem: The problem.
        evaluation: A feasible evaluation (``evaluation.per_path``: each path's own).
        samples_per_segment: As :func:`cycle_time`.

    Raises:
        As :func:`cycle_time`.
    """
    _check_samples(samples_per_segment)
    _nodes_of(problem, evaluation)  # the cell is feasible
    per_path = getattr(evaluation, "per_path", (evaluation,))
    return tuple(
        _time_nodes(problem.robot, _nodes_of(problem, e), samples_per_segment) for e in per_path
    )
