"""The approximated trajectory: a placement with its spline nodes, and the node splines in
time under s(t)."""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from placement.errors import ArgumentError
from placement.fitness.approximation import hermite
from placement.fitness.evaluation import NodeReport, make_solver
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.path.speed_law import SpeedLaw
from placement.robot.kinematics import MujocoKinematics


class Placed(NamedTuple):
    """One placement to render.

    Attributes:
        q_start: Start configuration q_s [rad] (n,).
        base: Base pose in the world [m, rotation matrix].
        nodes: The trajectory's nodes, sorted by s (NodeReport, or dicts as in a result
            file), at least two.
    """

    q_start: np.ndarray
    base: Pose
    nodes: Sequence[Any]


def nodes_from_dicts(nodes: Sequence[dict[str, Any]], *, where: str = "nodes") -> list[NodeReport]:
    """Nodes of a result file (``{s, q, dq_ds, qdot, mvr, ...}``) as NodeReport objects.

    Raises:
        ArgumentError: Naming the node and the missing or malformed field.
    """
    out = []
    for i, d in enumerate(nodes):
        if isinstance(d, NodeReport):
            out.append(d)
            continue
        if not isinstance(d, dict):
            raise ArgumentError(
                f"{where}[{i}]",
                f"must be a mapping, got {type(d).__name__}",
                "give the nodes of an Evaluation or of a result file",
            )
        try:
            out.append(
                NodeReport(
                    s=float(d["s"]),
                    q=np.asarray(d["q"], dtype=float),
                    dq_ds=np.asarray(d["dq_ds"], dtype=float),
                    qdot=np.asarray(d.get("qdot", np.zeros_like(d["q"])), dtype=float),
                    mvr=float(d["mvr"]) if d.get("mvr") is not None else float("nan"),
                    manipulability=float(d.get("manipulability") or float("nan")),
                    condition=float(d.get("condition") or float("nan")),
                    sigma_min=float(d.get("sigma_min") or float("nan")),
                )
            )
        except KeyError as exc:
            raise ArgumentError(
                f"{where}[{i}].{exc.args[0]}", "missing", "give s, q and dq_ds for every node"
            ) from None
        except (TypeError, ValueError):
            raise ArgumentError(
                f"{where}[{i}]", "malformed numbers", "give s as a number, q and dq_ds as lists"
            ) from None
    return out


def ammvr_of(nodes: Sequence[NodeReport]) -> float:
    """min of the node MVRs (Eq. 23), NaN when the nodes carry none."""
    values = [n.mvr for n in nodes if np.isfinite(n.mvr)]
    return float(min(values)) if values else float("nan")


class SplineTrajectory:
    """Joint-space cubic Hermite spline through the nodes (Eq. 8-9), timed by a speed law.

    Args:
        nodes: Nodes sorted by s, each with ``s`` [m], ``q`` [rad] and ``dq_ds`` [rad/m].
        length: Path length L [m].
        speed_law: s(t) of the scene.
    """

    def __init__(self, nodes: Sequence[NodeReport], length: float, speed_law: SpeedLaw):
        if len(nodes) < 2:
            raise ArgumentError(
                "nodes",
                f"a trajectory needs at least two nodes, got {len(nodes)}",
                "give the nodes of a feasible placement",
            )
        self.s_nodes = np.array([n.s for n in nodes])
        self.q_nodes = np.array([n.q for n in nodes])
        self.dq_nodes = np.array([n.dq_ds for n in nodes])
        self.length = float(length)
        self.speed_law = speed_law

    @property
    def duration(self) -> float:
        """Traversal time [s]."""
        return float(self.speed_law.duration(self.length))

    def at_s(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """q (M, n) [rad] and dq/ds (M, n) [rad/m] at arc lengths s (M,)."""
        s = np.clip(np.atleast_1d(np.asarray(s, dtype=float)), 0.0, self.length)
        seg = np.clip(np.searchsorted(self.s_nodes, s, side="right") - 1, 0, len(self.s_nodes) - 2)
        q = np.empty((len(s), self.q_nodes.shape[1]))
        dq = np.empty_like(q)
        for k in np.unique(seg):
            idx = np.nonzero(seg == k)[0]
            s0, s1 = self.s_nodes[k], self.s_nodes[k + 1]
            q[idx], dq[idx] = hermite(
                s0,
                s1,
                self.q_nodes[k],
                self.q_nodes[k + 1],
                self.dq_nodes[k],
                self.dq_nodes[k + 1],
                (s[idx] - s0) / (s1 - s0),
            )
        return q, dq

    def at_time(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q [rad], q_dot [rad/s] and q_ddot [rad/s^2] (M, n) at times t (M,) [s].

        q_ddot = d2q/ds2 s_dot^2 + dq/ds s_ddot, both terms by central differences of the
        spline in s and of the speed law in t (the spline is C1 at nodes: the acceleration
        jumps there, as the paper notes for cubic splines).
        """
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        s = self.speed_law.arc_length(t, self.length)
        q, dq = self.at_s(s)
        sdot = np.asarray(self.speed_law.speed(s, self.length), dtype=float)
        h = 1e-6 * self.duration
        tp, tm = np.minimum(t + h, self.duration), np.maximum(t - h, 0.0)
        sp = self.speed_law.arc_length(tp, self.length)
        sm = self.speed_law.arc_length(tm, self.length)
        _, dqp = self.at_s(sp)
        _, dqm = self.at_s(sm)
        vp = dqp * np.asarray(self.speed_law.speed(sp, self.length))[:, None]
        vm = dqm * np.asarray(self.speed_law.speed(sm, self.length))[:, None]
        qddot = (vp - vm) / (tp - tm)[:, None]
        return q, dq * sdot[:, None], qddot


QUINTIC_PEAK_SPEED = 1.875
"""max h'(tau) of the quintic blend h = 10 tau^3 - 15 tau^4 + 6 tau^5."""
QUINTIC_PEAK_ACCEL = 10.0 / np.sqrt(3.0)
"""max |h''(tau)| of the same blend (at tau = 1/2 -+ sqrt(3)/6)."""


class JointMove:
    """A rest-to-rest joint move between two paths: q(t) = q_a + (q_b - q_a) h(t / T).

    h is the quintic blend (zero speed and acceleration at both ends); T is the shortest
    time in which every joint keeps within its speed and acceleration limits:
    T = max_j max(1.875 |dq_j| / v_j, sqrt(5.7735 |dq_j| / a_j)). Joints move straight in
    joint space, so a move between in-range configurations stays in range.

    Args:
        q_a: Start configuration (n,) [rad] (the end of one path).
        q_b: End configuration (n,) [rad] (the start of the next).
        speed_limits: Joint-speed limits (n,) [rad/s].
        accel_limits: Joint-acceleration limits (n,) [rad/s^2], or None (speed alone).
    """

    def __init__(
        self,
        q_a: np.ndarray,
        q_b: np.ndarray,
        speed_limits: np.ndarray,
        accel_limits: np.ndarray | None = None,
    ):
        self.q_a = np.asarray(q_a, dtype=float)
        self.q_b = np.asarray(q_b, dtype=float)
        delta = np.abs(self.q_b - self.q_a)
        t = QUINTIC_PEAK_SPEED * delta / np.asarray(speed_limits, dtype=float)
        if accel_limits is not None:
            t = np.maximum(t, np.sqrt(QUINTIC_PEAK_ACCEL * delta / np.asarray(accel_limits)))
        self.duration = float(t.max()) if t.size else 0.0

    def at_time(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q [rad], q_dot [rad/s], q_ddot [rad/s^2] (M, n) at times t (M,) [s]."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        d = self.q_b - self.q_a
        if self.duration <= 0.0:
            z = np.zeros((len(t), len(d)))
            return self.q_a + z, z, z
        u = np.clip(t / self.duration, 0.0, 1.0)[:, None]
        h = u**3 * (10.0 - 15.0 * u + 6.0 * u**2)
        dh = 30.0 * u**2 * (1.0 - u) ** 2 / self.duration
        ddh = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / self.duration**2
        return self.q_a + d * h, d * dh, d * ddh


RETRACT = 0.05
"""Clearance of a move between paths [m]: the tool backs off this far along its approach
axis (-z of the TCP frame) at the end of a path, and approaches the next path's start
from as far."""


class Transition:
    """The motion from the end of one path to the start of the next, from one base.

    Three rest-to-rest :class:`JointMove` s: the tool backs off by ``clearance`` (IK on
    the branch of the path's end), moves in joint space to the point as far off the next
    path's start (IK on the branch of that start), and approaches it. The tool backs off
    along its approach axis (-z of the TCP frame), or straight up (world +z) where that
    leaves a joint range; where neither is in range, that part is dropped (a direct move).

    Args:
        first, second: The two paths' problems (same robot).
        base: The base pose in the world (for "up").
        q_end: The configuration at the end of ``first`` (n,) [rad].
        q_next: The start configuration of ``second`` (n,) [rad].
        accel_limits: Joint-acceleration limits (n,) [rad/s^2], or None.
        clearance: Back-off distance [m].
    """

    def __init__(
        self,
        first: Problem,
        second: Problem,
        base: Pose,
        q_end: np.ndarray,
        q_next: np.ndarray,
        accel_limits: np.ndarray | None = None,
        clearance: float = RETRACT,
    ):
        robot = first.robot
        kin = MujocoKinematics(robot)
        up = np.asarray(base.rot).T @ np.array([0.0, 0.0, clearance])  # world +z, base frame

        def backed_off(problem: Problem, q: np.ndarray) -> np.ndarray | None:
            branch = None if problem.closed_form is None else int(problem.closed_form.branch_of(q))
            solver = make_solver(problem, kin, branch)
            tcp = kin.forward(q)
            for target in (
                tcp @ Pose(np.array([0.0, 0.0, -clearance]), np.eye(3)),
                Pose(tcp.pos + up, tcp.rot),
            ):
                q_off, ok = solver.solve(target, q)
                if bool(ok) and bool(robot.within_limits(q_off)):
                    return np.asarray(q_off, dtype=float)
            return None

        waypoints = [np.asarray(q_end, dtype=float)]
        for q_off in (backed_off(first, q_end), backed_off(second, q_next)):
            if q_off is not None:
                waypoints.append(q_off)
        waypoints.append(np.asarray(q_next, dtype=float))
        self.waypoints = waypoints
        self.moves = [
            JointMove(a, b, robot.speed_limits, accel_limits)
            for a, b in itertools.pairwise(waypoints)
        ]
        self.starts = np.concatenate([[0.0], np.cumsum([m.duration for m in self.moves])])

    @property
    def duration(self) -> float:
        """Total time [s]."""
        return float(self.starts[-1])

    def at_time(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q [rad], q_dot [rad/s], q_ddot [rad/s^2] (M, n) at times t (M,) [s]."""
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        k = np.clip(np.searchsorted(self.starts, t, side="right") - 1, 0, len(self.moves) - 1)
        n = len(self.waypoints[0])
        out = [np.empty((len(t), n)) for _ in range(3)]
        for i, move in enumerate(self.moves):
            rows = np.flatnonzero(k == i)
            if rows.size:
                for dst, src in zip(out, move.at_time(t[rows] - self.starts[i]), strict=True):
                    dst[rows] = src
        return out[0], out[1], out[2]


class CellTrajectory:
    """Every path of a multi-path scene in order, with the moves between (one timeline).

    Path k's spline (:class:`SplineTrajectory`, under its speed law), then the
    :class:`Transition` to path k + 1, and so on.

    Args:
        problems: The paths' problems (``scene.paths``).
        placements: One placement per path (the same base).
        accel_limits: Joint-acceleration limits for the moves [rad/s^2], or None.
    """

    def __init__(
        self,
        problems: Sequence[Problem],
        placements: Sequence[Placed],
        accel_limits: np.ndarray | None = None,
    ):
        if len(problems) != len(placements):
            raise ArgumentError(
                "placements",
                f"{len(placements)} for {len(problems)} paths",
                "give one placement per path",
            )
        self.parts: list[SplineTrajectory | Transition] = []
        for k, (problem, placed) in enumerate(zip(problems, placements, strict=True)):
            spline = SplineTrajectory(list(placed.nodes), problem.path.length, problem.speed_law)
            self.parts.append(spline)
            if k + 1 < len(problems):
                q_end = spline.q_nodes[-1]
                nxt = placements[k + 1]
                self.parts.append(
                    Transition(
                        problem, problems[k + 1], placed.base, q_end, nxt.q_start, accel_limits
                    )
                )
        self.starts = np.concatenate([[0.0], np.cumsum([p.duration for p in self.parts])])

    @property
    def duration(self) -> float:
        """Total time [s]."""
        return float(self.starts[-1])

    def where(self, t: float) -> str:
        """What happens at time t [s]: 'path k, s = ... m' or 'move k-(k+1)'."""
        i = int(np.clip(np.searchsorted(self.starts, t, side="right") - 1, 0, len(self.parts) - 1))
        part = self.parts[i]
        if isinstance(part, Transition):
            return f"move {i // 2 + 1}-{i // 2 + 2}"
        s = float(part.speed_law.arc_length(np.array([t - self.starts[i]]), part.length)[0])
        return f"path {i // 2 + 1}, s = {s:.3f} m"

    def at_time(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q [rad], q_dot [rad/s], q_ddot [rad/s^2] (M, n) at times t (M,) [s]."""
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        k = np.clip(np.searchsorted(self.starts, t, side="right") - 1, 0, len(self.parts) - 1)
        out: list[np.ndarray] | None = None
        for i, part in enumerate(self.parts):
            rows = np.flatnonzero(k == i)
            if not rows.size:
                continue
            res = part.at_time(t[rows] - self.starts[i])
            if out is None:
                out = [np.empty((len(t), res[0].shape[1])) for _ in range(3)]
            for dst, src in zip(out, res, strict=True):
                dst[rows] = src
        assert out is not None
        return out[0], out[1], out[2]
