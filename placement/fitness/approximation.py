"""The bounded-deviation trajectory approximation of Sections 2.3-3 (Fig. 4).

From a start configuration q_s and a base pose, nodes are placed on the path until the
joint-space cubic Hermite spline between consecutive nodes (Eq. 8-9) keeps the TCP within
the position (Eq. 10/20) and orientation (Eq. 12/21) tolerances, each node passing the
checks of Step 2 (Eq. 14-16). This module is the serial reference; a batched evaluator
must reproduce its nodes exactly.

Departures from the paper's literal text (see docs/method.md):

- the deviation of a segment is tested at ``deviation_checks`` interior points
  (5 by default, at 90% of the tolerance) rather than only at the midpoint, and the initial nodes
  include the path's breakpoints (segment joins, spline inflections), so a symmetric
  S-shaped segment cannot pass with a straight-line spline;
- dO is the geodesic angle 2 acos(|<Q_d, Q_r>|), not the sign-sensitive acos(Q_d . Q_r);
- Eq. (14) is the smallest singular value of J above a threshold, not det J != 0;
- the wraps of the unbounded wrist joints (q4, q6, range beyond +-pi) are chosen by
  continuity along a coarse march over the path.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from placement.errors import InfeasibleError
from placement.fitness.mvr import MvrWeights, mvr
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_angle
from placement.path.path import ToolPath
from placement.path.speed_law import SpeedLaw
from placement.robot.ik import BranchSolver
from placement.robot.kinematics import Kinematics
from placement.robot.model import Robot


@dataclass(frozen=True)
class Tolerance:
    """Maximum allowed deviations of the approximated path.

    Attributes:
        position: Delta P_max [m].
        orientation: Delta O_max [rad] (geodesic angle).
    """

    position: float
    orientation: float


@dataclass(frozen=True)
class ApproximationOptions:
    """Settings of the trajectory approximation.

    Attributes:
        tolerance: Deviation bounds.
        sigma_min: Singularity threshold on the smallest singular value of J (Eq. 14).
        max_nodes: Cap on the node count; a candidate that needs more is infeasible.
        deviation_checks: Interior points per segment where deviations are tested
            (1 = the paper's midpoint only).
        deviation_margin: Fraction of the tolerances the check points must meet, so that
            the deviation between them stays within the full tolerance (1 = the paper's).
            Measured on 400 feasible candidates of the shipped scenes, the dense maximum
            of a segment exceeded its sampled maximum by up to 22% with 3 check points
            and 7% with 5; 5 points and 0.9 keep the dense deviation inside.
        march_samples: Samples of the coarse IK march that fixes wrist wraps and warm
            starts the Newton solver.
        mvr_tolerance: When set, a segment within the deviation bounds is still split if
            the MVR at its middle check point dips more than this fraction below the
            smaller MVR of its two end nodes, so that the node minimum (the AMMVR) follows the
            spline's true minimum; None is the paper's rule (deviations only).
        ammvr_check_points: The AMMVR is the minimum MVR over the nodes and the deviation
            check points of the final segments (True), or over the nodes only (False, the
            paper's Eq. 23, always kept as ``Evaluation.node_ammvr``).
        ammvr_tolerance: The stated bound on how far the AMMVR may lie above the dense
            minimum MVR along the spline (a fraction; measured on the shipped scenes with
            the defaults, docs/performance.md), reported with each evaluation.
        spline_limits: Also hold the spline between the nodes to the joint ranges, speeds,
            accelerations (the model's ``joint_accel_limits``) and torques
            (``actuatorfrcrange``), as ``placement validate`` does
            (:mod:`placement.fitness.dynamics`); False checks the nodes only (the paper).
        torque_margin: Share of the torque limits the evaluated points of the spline must
            meet, so that the torque between them stays within the limit. Measured on the
            feasible candidates of the shipped scenes, the dense maximum (1 ms) exceeded the
            evaluated one by at most 0.09 %; 0.995 leaves five times that.
    """

    tolerance: Tolerance
    sigma_min: float = 1e-3
    max_nodes: int = 128
    deviation_checks: int = 5
    deviation_margin: float = 0.9
    march_samples: int = 16
    mvr_tolerance: float | None = None
    ammvr_check_points: bool = True
    ammvr_tolerance: float = 0.01
    spline_limits: bool = True
    torque_margin: float = 0.995

    def mid_check(self) -> int:
        """Index of the check point nearest the segment's middle, where MVR dips are tested
        (testing every check point cost half again the run time for little gain)."""
        return int(np.argmin(np.abs(self.check_points() - 0.5)))

    def check_points(self) -> np.ndarray:
        k = self.deviation_checks
        return np.arange(1, k + 1) / (k + 1)


@dataclass(frozen=True)
class Node:
    """A node of the approximation.

    Attributes:
        s: Arc length [m].
        q: Joint values [rad].
        dq_ds: dq/ds = J^-1 dX_d/ds [rad/m].
        qdot: Joint speeds q_dot = dq/ds * s_dot [rad/s].
        jac: Geometric Jacobian (6, n), world frame.
        sigma_min: Smallest singular value of J.
    """

    s: float
    q: np.ndarray
    dq_ds: np.ndarray
    qdot: np.ndarray
    jac: np.ndarray = field(repr=False)
    sigma_min: float = 0.0


CHECKS: tuple[str, ...] = (
    "feasible",
    "unreachable",
    "joint_limit",
    "singular",
    "joint_speed",
    "discontinuity",
    "max_nodes",
    "collision",
    "base",
    "joint_acceleration",
    "joint_torque",
)
"""Failure kinds (:attr:`Infeasibility.check`); the batched evaluator reports their index
(append new kinds, never reorder)."""


@dataclass(frozen=True)
class Infeasibility:
    """Why a candidate fails (fitness 0 in Eq. 25).

    Attributes:
        check: One of :data:`CHECKS` but 'feasible'.
        s: Arc length where it failed [m] (nan when not tied to a point).
        joint: Offending joint index or -1.
        value: The offending value (joint angle [rad], speed [rad/s], sigma_min, ...).
        limit: The bound it violated.
        message: Human-readable one-line reason.
    """

    check: str
    s: float
    joint: int
    value: float
    limit: float
    message: str


@dataclass(frozen=True)
class Approximation:
    """Result of :func:`approximate`: nodes sorted by s, or the first failure."""

    nodes: list[Node]
    failure: Infeasibility | None

    @property
    def feasible(self) -> bool:
        return self.failure is None


def hermite_coefficients(
    h: np.ndarray, q0: np.ndarray, q1: np.ndarray, d0: np.ndarray, d1: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The cubic Hermite of Eq. (8)-(9) for S segments: q(x) = q_A + q_B x + q_C x^2 + q_D x^3.

    x = s - s0, h = s1 - s0, q_A = q0, q_B = dq/ds(s0),
    q_C = 3 (q1 - q0) / h^2 - (dq/ds(s1) + 2 dq/ds(s0)) / h,
    q_D = -2 (q1 - q0) / h^3 + (dq/ds(s1) + dq/ds(s0)) / h^2 (the paper writes s_f for h).
    The one source of the formula (the batched evaluator, the cycle time and the limits
    between the nodes use it).

    Args:
        h: Segment lengths (S,) [m].
        q0, q1: Joint values at both ends (S, n) [rad].
        d0, d1: dq/ds at both ends (S, n) [rad/m].

    Returns:
        q_A [rad], q_B [rad/m], q_C [rad/m^2], q_D [rad/m^3], each (S, n).
    """
    hh = np.asarray(h)[:, None]
    dq = q1 - q0
    qc = 3.0 * dq / hh**2 - (d1 + 2.0 * d0) / hh
    qd = -2.0 * dq / hh**3 + (d1 + d0) / hh**2
    return q0, d0, qc, qd


def hermite_segments(
    h: np.ndarray,
    q0: np.ndarray,
    q1: np.ndarray,
    d0: np.ndarray,
    d1: np.ndarray,
    t: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Hermite in joint space, Eq. (8)-(9) (:func:`hermite_coefficients`), for S
    segments at local fractions t.

    Args:
        h: Segment lengths (S,) [m].
        q0, q1: Joint values at both ends (S, n) [rad].
        d0, d1: dq/ds at both ends (S, n) [rad/m].
        t: Fractions (m,) in [0, 1], the same for every segment, or (S, m), per segment.

    Returns:
        q (S, m, n) [rad] and dq/ds (S, m, n) [rad/m].
    """
    _, _, qc, qd = hermite_coefficients(h, q0, q1, d0, d1)
    hh = np.asarray(h)[:, None]
    t = np.asarray(t)
    x = ((t[None, :] if t.ndim == 1 else t) * hh)[:, :, None]
    q = q0[:, None] + d0[:, None] * x + qc[:, None] * x**2 + qd[:, None] * x**3
    dqds = d0[:, None] + 2.0 * qc[:, None] * x + 3.0 * qd[:, None] * x**2
    return q, dqds


def hermite(
    s0: float,
    s1: float,
    q0: np.ndarray,
    q1: np.ndarray,
    d0: np.ndarray,
    d1: np.ndarray,
    t: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """One segment of :func:`hermite_segments`: q (M, n) [rad] and dq/ds (M, n) at s0 + t h."""
    q, dqds = hermite_segments(np.array([s1 - s0]), q0[None], q1[None], d0[None], d1[None], t)
    return q[0], dqds[0]


def node_mvr(node: Node, weights: MvrWeights) -> float:
    """Eq. (22) at a node. X_dot_r = J q_dot is taken as J dq/ds = dX_d/ds: the MVR
    depends on the direction only, and this one is defined where s_dot = 0 too."""
    return float(mvr(node.jac, node.jac @ node.dq_ds, weights))


def free_base(path: ToolPath, kinematics: Kinematics, q_start: np.ndarray) -> Pose:
    """The base pose that puts the TCP at X_d(0) in configuration q_s (Fig. 2).

    T_base = T_d(0) FK(q_s)^-1, FK in the base frame.
    """
    pos, quat = path.pose(0.0)
    return Pose.from_quat(pos, quat) @ kinematics.forward(q_start).inverse()


# Bisection deeper than 2^-24 of the path means the joint solution is discontinuous.
MIN_SEGMENT = 2.0**-24


def march_schedule(path: ToolPath, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """The s values of the coarse IK march and which of them are initial nodes.

    The initial nodes are the path's breakpoints (0, L, segment joins, inflections); the
    march adds ``samples`` equal steps so that IK follows the path by continuity.
    Breakpoints closer than 1e-9 L to each other or to a step are merged.

    Returns:
        (is_node (K,) bool, s (K,) [m]), sorted by s, s[0] = 0 and s[-1] = L.
    """
    length = path.length
    eps = 1e-9 * max(length, 1.0)
    grid = np.linspace(0.0, length, samples + 1)
    nodes = [0.0, length]
    for b in np.sort(np.asarray(path.breakpoints(), dtype=float)):
        if all(abs(b - n) > eps for n in nodes):
            nodes.append(float(b))
    nodes = np.sort(nodes)
    extra = [g for g in grid if np.all(np.abs(g - nodes) > eps)]
    s = np.union1d(nodes, extra)
    is_node = np.any(np.abs(s[:, None] - nodes[None, :]) <= eps, axis=1)
    return is_node, s


class _Approximator:
    """One run of Fig. 4 for one candidate (serial reference)."""

    def __init__(
        self,
        robot: Robot,
        kinematics: Kinematics,
        solver: BranchSolver,
        path: ToolPath,
        speed_law: SpeedLaw,
        base: Pose,
        options: ApproximationOptions,
        weights: MvrWeights,
    ):
        self.robot, self.kin, self.solver = robot, kinematics, solver
        self.path, self.law, self.base, self.opt = path, speed_law, base, options
        self.weights = weights
        self.base_inv = base.inverse()

    def target(self, s: np.ndarray) -> Pose:
        pos, quat = self.path.pose(s)
        return Pose.from_quat(pos, quat)

    def node(self, s: float, q: np.ndarray) -> Node:
        """Step 2: the node checks (Eq. 14-16); raises InfeasibleError."""
        r = self.robot
        below = q < r.lower
        outside = ~((q >= r.lower) & (q <= r.upper))  # NaN is outside too
        if np.any(outside):
            j = int(np.argmax(outside))
            lim = r.lower[j] if below[j] else r.upper[j]
            raise InfeasibleError(
                Infeasibility(
                    "joint_limit",
                    s,
                    j,
                    float(q[j]),
                    float(lim),
                    f"node at s={s:.4f} m: joint {j + 1} at {np.degrees(q[j]):.2f} deg is outside "
                    f"[{np.degrees(r.lower[j]):.1f}, {np.degrees(r.upper[j]):.1f}] deg (Eq. 15)",
                )
            )
        _, jac = self.kin.forward_jacobian(q, self.base)
        smin = float(np.linalg.svd(jac, compute_uv=False)[-1])
        if smin <= self.opt.sigma_min:
            raise InfeasibleError(
                Infeasibility(
                    "singular",
                    s,
                    -1,
                    smin,
                    self.opt.sigma_min,
                    f"node at s={s:.4f} m: smallest singular value of J {smin:.3g} <= "
                    f"{self.opt.sigma_min:.3g} (Eq. 14)",
                )
            )
        dx_ds = self.path.dpose_ds(s)
        dq_ds = np.linalg.solve(jac, dx_ds)
        qdot = dq_ds * float(self.law.speed(s, self.path.length))
        over = np.abs(qdot) > r.speed_limits
        if np.any(over):
            j = int(np.argmax(np.abs(qdot) / r.speed_limits))
            raise InfeasibleError(
                Infeasibility(
                    "joint_speed",
                    s,
                    j,
                    float(abs(qdot[j])),
                    float(r.speed_limits[j]),
                    f"node at s={s:.4f} m: joint {j + 1} speed "
                    f"{np.degrees(abs(qdot[j])):.2f} deg/s "
                    f"exceeds {np.degrees(r.speed_limits[j]):.1f} deg/s (Eq. 16)",
                )
            )
        return Node(float(s), q, dq_ds, qdot, jac, smin)

    def mvr_dips(self, a: Node, b: Node, q: np.ndarray, dq: np.ndarray) -> bool:
        """True when the MVR at the middle check point falls below ``mvr_tolerance`` of
        the smaller end-node MVR."""
        tol = self.opt.mvr_tolerance
        if tol is None:
            return False
        mid = self.opt.mid_check()
        _, jac = self.kin.forward_jacobian(q[mid], self.base)
        inner = float(mvr(jac, jac @ dq[mid], self.weights))
        ends = min(node_mvr(a, self.weights), node_mvr(b, self.weights))
        return inner < (1.0 - tol) * ends

    def solve(self, s: float, q_ref: np.ndarray) -> np.ndarray:
        q, ok = self.solver.solve(self.base_inv @ self.target(s), q_ref)
        if not bool(ok):
            raise InfeasibleError(
                Infeasibility(
                    "unreachable",
                    float(s),
                    -1,
                    float("nan"),
                    float("nan"),
                    f"s={float(s):.4f} m: the path pose is out of reach on this branch (Eq. 13)",
                )
            )
        return q

    def march(self, q_start: np.ndarray) -> list[tuple[float, np.ndarray]]:
        """IK at the breakpoints, by continuity over a coarse march from q_s (Step 1)."""
        is_node, samples = march_schedule(self.path, self.opt.march_samples)
        q, ok = self.solver.march(
            self.base_inv @ self.target(samples[1:]), q_start, exact=is_node[1:]
        )
        if not np.all(ok):
            s = float(samples[1:][np.argmin(ok)])
            raise InfeasibleError(
                Infeasibility(
                    "unreachable",
                    s,
                    -1,
                    float("nan"),
                    float("nan"),
                    f"s={s:.4f} m: the path pose is out of reach on this branch (Eq. 13)",
                )
            )
        return [(0.0, q_start)] + [
            (float(s), qi) for s, qi, node in zip(samples[1:], q, is_node[1:], strict=True) if node
        ]

    def run(self, q_start: np.ndarray) -> list[Node]:
        start = self.node(0.0, q_start)  # a bad q_s is named before the march runs
        first = self.march(q_start)
        if len(first) > self.opt.max_nodes:
            raise InfeasibleError(Infeasibility(
                "max_nodes", 0.0, -1, float(len(first)), float(self.opt.max_nodes),
                f"the path's {len(first)} breakpoints exceed the cap of "
                f"{self.opt.max_nodes} nodes; raise checks.max_nodes"))  # fmt: skip
        nodes = [start] + [self.node(s, q) for s, q in first[1:]]
        tol, t, margin = self.opt.tolerance, self.opt.check_points(), self.opt.deviation_margin
        stack = [(nodes[i], nodes[i + 1]) for i in reversed(range(len(nodes) - 1))]
        done: list[Node] = [nodes[0]]
        count = len(nodes)
        while stack:
            a, b = stack.pop()
            q, dq = hermite(a.s, b.s, a.q, b.q, a.dq_ds, b.dq_ds, t)
            actual = self.kin.forward(q, self.base)
            desired = self.target(a.s + t * (b.s - a.s))
            dp = np.linalg.norm(actual.pos - desired.pos, axis=-1)
            do = mat_angle(desired.rot, actual.rot)
            within = np.all(dp <= tol.position * margin) and np.all(
                do <= tol.orientation * margin
            )  # Step 5, at the check points, with the sampling margin
            if within and not self.mvr_dips(a, b, q, dq):
                done.append(b)
                continue
            if b.s - a.s < MIN_SEGMENT * self.path.length:
                raise InfeasibleError(
                    Infeasibility(
                        "discontinuity",
                        a.s,
                        -1,
                        float(b.s - a.s),
                        MIN_SEGMENT * self.path.length,
                        f"the spline cannot converge near s={a.s:.6f} m: the IK solution jumps "
                        "there (the path crosses a singularity or the branch boundary)",
                    )
                )
            if count >= self.opt.max_nodes:
                raise InfeasibleError(
                    Infeasibility(
                        "max_nodes",
                        a.s,
                        -1,
                        float(count),
                        float(self.opt.max_nodes),
                        f"more than {self.opt.max_nodes} nodes needed near s={a.s:.4f} m "
                        f"(deviation {dp.max() * 1e3:.3g} mm, {np.degrees(do.max()):.3g} deg)",
                    )
                )
            s_m = 0.5 * (a.s + b.s)
            q_pred, _ = hermite(a.s, b.s, a.q, b.q, a.dq_ds, b.dq_ds, np.array([0.5]))
            m = self.node(s_m, self.solve(s_m, q_pred[0]))  # Step 3 and a new node
            count += 1
            stack.append((m, b))
            stack.append((a, m))
        return done


def approximate(
    robot: Robot,
    kinematics: Kinematics,
    solver: BranchSolver,
    path: ToolPath,
    speed_law: SpeedLaw,
    base: Pose,
    q_start: np.ndarray,
    options: ApproximationOptions,
    weights: MvrWeights | None = None,
) -> Approximation:
    """Runs the trajectory approximation algorithm (Fig. 4) for one candidate.

    Args:
        robot: The arm and its limits.
        kinematics: Forward kinematics and Jacobians.
        solver: IK on the branch of q_s, base frame.
        path: The desired path X_d(s).
        speed_law: s(t), for the joint speeds of Eq. (16).
        base: Base pose in the world.
        q_start: Start configuration q_s [rad], with FK(q_s) = X_d(0) in the world.
        options: Tolerances and checks.
        weights: W_x, W_q of the MVR (for ``options.mvr_tolerance``); default identity.

    Returns:
        The nodes, sorted by s, or the first failed check.
    """
    weights = weights or MvrWeights.identity(robot.n)
    run = _Approximator(robot, kinematics, solver, path, speed_law, base, options, weights)
    try:
        return Approximation(run.run(np.asarray(q_start, dtype=float)), None)
    except InfeasibleError as exc:
        return Approximation([], exc.failure)
