"""Scoring one placement: the AMMVR (Eq. 7, 23) under the checks of Eq. (25).

``evaluate(problem, q_start)`` is the serial reference of the fitness function; the
search scores whole populations through :mod:`placement.fitness.evaluators`.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from placement.fitness.approximation import (
    Approximation,
    Infeasibility,
    Node,
    approximate,
    free_base,
    hermite,
    hermite_segments,
    node_mvr,
)
from placement.fitness.collision import CollisionChecker
from placement.fitness.dynamics import (
    SplineLimits,
    Splines,
    base_gravity,
    check_splines,
    check_torques,
    mj_inverse_torques,
)
from placement.fitness.mvr import condition_number, manipulability, mvr
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_angle
from placement.path.orientation import AxisOffset, free_axis
from placement.robot.ik import AnalyticBranch, BranchSolver, NewtonBranch, wrap_into
from placement.robot.kinematics import Kinematics, MujocoKinematics


@dataclass(frozen=True)
class NodeReport:
    """A node with its indices, as reported and written to JSON.

    Attributes:
        s: Arc length [m].
        q: Joint values [rad].
        dq_ds: dq/ds [rad/m].
        qdot: Joint speeds [rad/s].
        mvr: Manipulator velocity ratio, Eq. (22).
        manipulability: Yoshikawa's sqrt(det(J J^T)).
        condition: Condition number of J.
        sigma_min: Smallest singular value of J.
    """

    s: float
    q: np.ndarray
    dq_ds: np.ndarray
    qdot: np.ndarray
    mvr: float
    manipulability: float
    condition: float
    sigma_min: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "s": self.s,
            "q": self.q.tolist(),
            "dq_ds": self.dq_ds.tolist(),
            "qdot": self.qdot.tolist(),
            "mvr": self.mvr,
            "manipulability": self.manipulability,
            "condition": self.condition,
            "sigma_min": self.sigma_min,
        }


@dataclass(frozen=True)
class DenseProfile:
    """The approximated trajectory sampled densely along the whole spline.

    Attributes:
        s: Arc lengths [m] (M,).
        q: Joint values (M, n) [rad].
        qdot: Joint speeds (M, n) [rad/s].
        position_deviation: Delta P (M,) [m], Eq. (10).
        orientation_deviation: Delta O (M,) [rad], geodesic.
        mvr: MVR along the spline (M,), with Xdot_r = J(q(s)) q_dot(s).
        twist: Actual TCP twist J q_dot (M, 6) [m/s, rad/s].
    """

    s: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    position_deviation: np.ndarray
    orientation_deviation: np.ndarray
    mvr: np.ndarray
    twist: np.ndarray


@dataclass(frozen=True)
class Evaluation:
    """The score of one placement.

    Attributes:
        feasible: All node checks passed and the tolerances were met.
        ammvr: The minimum MVR along the spline: over the nodes (Eq. 23) and, by default
            (``ApproximationOptions.ammvr_check_points``), the deviation check points of
            every segment too; 0 when infeasible (Eq. 25).
        reason: One-line reason when infeasible, else None.
        failure: The structured failure, else None.
        base_pos: Base position [m].
        base_quat: Base orientation (w, x, y, z).
        q_start: Start configuration [rad].
        branch: IK branch name (analytic IK), else None.
        nodes: The nodes with their indices.
        dense: Dense profile of the spline (when asked for and feasible).
        paths: With several paths (:attr:`Problem.other_paths`): each path's own
            evaluation, the first path's first; the fields above are then the first
            path's, but ``feasible``, ``ammvr``, ``reason`` and ``failure`` are the cell's
            (:func:`combine`). Empty for one path.
        node_ammvr: The paper's AMMVR, the minimum MVR at the nodes only (Eq. 23); 0
            when infeasible.
        ammvr_tolerance: How far ``ammvr`` may lie above the dense minimum MVR of the
            spline (a fraction, ``ApproximationOptions.ammvr_tolerance``); None where the
            AMMVR is the node minimum alone.
    """

    feasible: bool
    ammvr: float
    reason: str | None
    failure: Infeasibility | None
    base_pos: np.ndarray
    base_quat: np.ndarray
    q_start: np.ndarray
    branch: str | None
    nodes: list[NodeReport]
    dense: DenseProfile | None = field(default=None, repr=False)
    paths: tuple[Evaluation, ...] = field(default=(), repr=False)
    node_ammvr: float = 0.0
    ammvr_tolerance: float | None = None

    @property
    def per_path(self) -> tuple[Evaluation, ...]:
        """Each path's own evaluation (one for a single path)."""
        return self.paths or (self,)

    @property
    def fitness(self) -> float:
        """Eq. (25): the AMMVR, or 0 when any check fails."""
        return self.ammvr if self.feasible else 0.0

    @property
    def max_position_deviation(self) -> float:
        return float(self.dense.position_deviation.max()) if self.dense else float("nan")

    @property
    def max_orientation_deviation(self) -> float:
        return float(self.dense.orientation_deviation.max()) if self.dense else float("nan")

    @property
    def dense_min_mvr(self) -> float:
        return float(self.dense.mvr.min()) if self.dense else float("nan")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (angles in rad, lengths in m)."""
        return {
            "feasible": self.feasible,
            "ammvr": self.ammvr,
            "node_ammvr": self.node_ammvr,
            "ammvr_tolerance": self.ammvr_tolerance,
            "reason": self.reason,
            "failed_check": self.failure.check if self.failure else None,
            "base": {"pos": self.base_pos.tolist(), "quat": self.base_quat.tolist()},
            "base_pos": self.base_pos.tolist(),
            "base_quat": self.base_quat.tolist(),
            "q_start": self.q_start.tolist(),
            "branch": self.branch,
            "node_count": len(self.nodes),
            "nodes": [n.to_dict() for n in self.nodes],
            "max_position_deviation": _finite_or_none(self.max_position_deviation),
            "max_orientation_deviation": _finite_or_none(self.max_orientation_deviation),
            "dense_min_mvr": _finite_or_none(self.dense_min_mvr),
            **({"paths": [e.to_dict() for e in self.paths]} if self.paths else {}),
        }


def _finite_or_none(x: float) -> float | None:
    return x if np.isfinite(x) else None


def combine(scene: Problem, evaluations: list[Evaluation]) -> Evaluation:
    """The cell's evaluation from each path's (one base serves them all).

    Feasible when every path is; the AMMVR is the smallest over the paths (Eq. 23 taken
    over all of them), 0 when any is infeasible (Eq. 25); the reason and failure are
    those of the first infeasible path, its name in front.
    """
    if len(evaluations) == 1:
        return evaluations[0]
    first = evaluations[0]
    bad = next((i for i, e in enumerate(evaluations) if not e.feasible), None)
    if bad is None:
        ammvr = min(e.ammvr for e in evaluations)
        node = min(e.node_ammvr for e in evaluations)
        return dataclasses.replace(first, ammvr=ammvr, node_ammvr=node, paths=tuple(evaluations))
    name = scene.paths[bad].label
    e = evaluations[bad]
    return dataclasses.replace(
        first,
        feasible=False,
        ammvr=0.0,
        node_ammvr=0.0,
        reason=f"path {bad + 1} ({name}): {e.reason}",
        failure=e.failure,
        paths=tuple(evaluations),
    )


def _other_paths(
    scene: Problem,
    first: Evaluation,
    kin: Kinematics,
    dense: bool,
    checker: CollisionChecker | None,
) -> Evaluation:
    """``first`` (path 1) combined with the other paths from its base (each on its best
    branch, or the branch its placement names)."""
    if not scene.other_paths:
        return first
    base = Pose.from_quat(first.base_pos, first.base_quat)
    others = [
        evaluate_with_base(p, base, kinematics=kin, branch=p.placement.branch, dense=dense)
        for p in scene.other_paths
    ]
    return combine(scene, [first, *others])


def make_solver(scene: Problem, kinematics: Kinematics, branch: int | None) -> BranchSolver:
    """The IK the scene asks for, on ``branch`` (analytic) or by continuity (Newton)."""
    if scene.closed_form is not None:
        return AnalyticBranch(scene.closed_form, int(branch or 0))
    return NewtonBranch(kinematics)


def node_reports(scene: Problem, nodes: list[Node]) -> list[NodeReport]:
    """MVR (Eq. 22, see :func:`placement.fitness.approximation.node_mvr`), manipulability and
    condition number at each node."""
    if not nodes:
        return []
    jac = np.array([n.jac for n in nodes])
    mm, cn = manipulability(jac), condition_number(jac)
    return [
        NodeReport(
            n.s,
            n.q,
            n.dq_ds,
            n.qdot,
            node_mvr(n, scene.weights),
            float(mm[i]),
            float(cn[i]),
            n.sigma_min,
        )
        for i, n in enumerate(nodes)
    ]


def spline_failure(
    scene: Problem, base: Pose, nodes: list[Node], *, torques: bool = True
) -> Infeasibility | None:
    """The first limit the spline between the nodes breaks, or None: the joint ranges,
    speeds and accelerations (exact), then with ``torques`` the torques by ``mj_inverse``
    (:mod:`placement.fitness.dynamics`)."""
    opt = scene.options
    c = np.zeros(len(nodes), dtype=int)
    sp, _ = Splines.from_nodes(
        c, np.array([n.s for n in nodes]), np.array([n.q for n in nodes]),
        np.array([n.dq_ds for n in nodes]),
    )  # fmt: skip
    limits = SplineLimits.of(scene.robot, opt.torque_margin)
    out, points = check_splines(sp, 1, scene.speed_law, scene.path.length, limits)
    if out.code[0] == 0 and torques:
        gravity = base_gravity(scene.robot, base.rot)

        def tau(cand, q, qd, qdd):
            g = np.broadcast_to(gravity, (len(q), 3))
            return mj_inverse_torques(scene.robot, q, qd, qdd, g)

        check_torques(points, out, np.ones(1, dtype=bool), limits, tau, opt.check_points())
    return out.infeasibility(0)


def check_point_mvr(scene: Problem, kinematics: Kinematics, base: Pose, nodes: list[Node]) -> float:
    """The smallest MVR (Eq. 22, along dX/ds as :func:`node_mvr`) at the deviation check
    points of the segments between the nodes."""
    if len(nodes) < 2:
        return float("inf")
    s = np.array([n.s for n in nodes])
    q0 = np.array([n.q for n in nodes])
    d0 = np.array([n.dq_ds for n in nodes])
    q, dq = hermite_segments(
        np.diff(s), q0[:-1], q0[1:], d0[:-1], d0[1:], scene.options.check_points()
    )
    n = q0.shape[1]
    _, jac = kinematics.forward_jacobian(q.reshape(-1, n), base)
    direction = np.einsum("kij,kj->ki", jac, dq.reshape(-1, n))
    return float(np.min(mvr(jac, direction, scene.weights)))


def dense_profile(
    scene: Problem,
    kinematics: Kinematics,
    base: Pose,
    nodes: list[Node] | list[NodeReport],
    samples_per_segment: int = 50,
) -> DenseProfile:
    """Samples the joint-space spline densely (both ends of each segment included)."""
    t = np.linspace(0.0, 1.0, samples_per_segment + 1)
    s_all, q_all, dq_all = [], [], []
    for i, (a, b) in enumerate(itertools.pairwise(nodes)):
        tt = t if i == 0 else t[1:]
        q, dq = hermite(a.s, b.s, a.q, b.q, a.dq_ds, b.dq_ds, tt)
        s_all.append(a.s + tt * (b.s - a.s))
        q_all.append(q)
        dq_all.append(dq)
    s = np.concatenate(s_all)
    q, dq = np.vstack(q_all), np.vstack(dq_all)
    qdot = dq * scene.speed_law.speed(s, scene.path.length)[:, None]
    actual, jac = kinematics.forward_jacobian(q, base)
    pos, quat = scene.path.pose(s)
    desired = Pose.from_quat(pos, quat)
    dp = np.linalg.norm(actual.pos - desired.pos, axis=-1)
    do = mat_angle(desired.rot, actual.rot)
    twist = np.einsum("kij,kj->ki", jac, qdot)
    # The MVR depends on the direction only; use dX/ds where s_dot vanishes (speed-law ends).
    direction = np.einsum("kij,kj->ki", jac, dq)
    return DenseProfile(s, q, qdot, dp, do, mvr(jac, direction, scene.weights), twist)


def axis_offsets(problem: Problem) -> tuple[np.ndarray | None, ...]:
    """Each path's rotation about its free tool axis: its knot values (K,) [rad] (one: a
    constant), or None where the axis is not free."""
    return tuple(
        p.path.orientation.offset if free_axis(p.path.orientation) else None for p in problem.paths
    )


def with_axis(problem: Problem, offsets: Sequence[Any]) -> Problem:
    """The problem with each free tool axis turned to ``offsets[k]`` [rad] (beyond the
    paper: a round tool's rotation about its z axis, :class:`AxisOffset`), None leaving
    path k as it is. The serial reference of a free-axis candidate is the plain reference
    on this problem, exactly as ``placement evaluate`` scores the written scene.

    Args:
        problem: The problem (multi-path: one offset per path of ``problem.paths``).
        offsets: Absolute rotations [rad] or None, one per path: a number (a constant) or
            the knot values of the path's law.
    """
    paths = problem.paths
    if len(offsets) != len(paths):
        raise ValueError(f"offsets: {len(offsets)} for {len(paths)} paths; give one per path")

    def turned(p: Problem, theta: Any) -> Problem:
        law = p.path.orientation
        if theta is None or not isinstance(law, AxisOffset):
            return p
        theta = np.atleast_1d(np.asarray(theta, dtype=float))
        if np.array_equal(theta, law.offset):
            return p
        path = dataclasses.replace(p.path, orientation=law.with_offset(theta))
        return dataclasses.replace(p, path=path)

    first = turned(paths[0], offsets[0])
    if not problem.other_paths:
        return first
    others = tuple(turned(p, t) for p, t in zip(paths[1:], offsets[1:], strict=True))
    return dataclasses.replace(first, other_paths=others)


def evaluate_at(
    scene: Problem,
    q_start: np.ndarray,
    base: Pose,
    *,
    kinematics: Kinematics | None = None,
    branch: int | None = None,
    dense: bool = True,
    checker: CollisionChecker | None = None,
) -> Evaluation:
    """Evaluates one candidate given its start configuration and base pose.

    Args:
        scene: The problem.
        q_start: Start configuration q_s [rad].
        base: Base pose in the world.
        kinematics: Kinematics to use (default: the MuJoCo reference).
        branch: Analytic IK branch index (default: the branch of q_s).
        dense: Also sample the spline densely (max deviations, dense MVR).
        checker: The collision checker to reuse when the problem checks collisions
            (default: one is built for this call).
    """
    kin = kinematics or MujocoKinematics(scene.robot)
    if scene.other_paths:
        first = evaluate_at(
            scene.paths[0], q_start, base, kinematics=kin, branch=branch, dense=dense,
            checker=checker,
        )  # fmt: skip
        return _other_paths(scene, first, kin, dense, checker)
    q_start = np.asarray(q_start, dtype=float)
    if scene.closed_form is not None and branch is None:
        branch = int(scene.closed_form.branch_of(q_start))
    solver = make_solver(scene, kin, branch)
    approx: Approximation = approximate(
        scene.robot, kin, solver, scene.path, scene.speed_law, base, q_start, scene.options,
        scene.weights,
    )  # fmt: skip
    name = scene.branches[branch] if branch is not None and scene.branches else None
    if not approx.feasible:
        f = approx.failure
        return Evaluation(False, 0.0, f.message, f, base.pos, base.quat, q_start, name, [])
    # The limits between the nodes, the torques last: after the collisions, as the
    # batched evaluator (the costliest check on the fewest candidates).
    if scene.options.spline_limits:
        f = spline_failure(scene, base, approx.nodes, torques=False)
        if f is not None:
            return Evaluation(False, 0.0, f.message, f, base.pos, base.quat, q_start, name, [])
    if scene.collision_checked:
        contact = (checker or CollisionChecker(scene)).check_nodes(base, approx.nodes)
        if contact is not None:
            f = Infeasibility(
                "collision", contact.s, -1, contact.depth, scene.collisions.margin,
                f"collision at {contact.message}",
            )  # fmt: skip
            return Evaluation(False, 0.0, f.message, f, base.pos, base.quat, q_start, name, [])
    if scene.options.spline_limits:
        f = spline_failure(scene, base, approx.nodes)
        if f is not None:
            return Evaluation(False, 0.0, f.message, f, base.pos, base.quat, q_start, name, [])
    reports = node_reports(scene, approx.nodes)
    profile = dense_profile(scene, kin, base, approx.nodes) if dense else None
    node_ammvr = min(r.mvr for r in reports)  # Eq. (23)
    ammvr, tol = node_ammvr, None
    if scene.options.ammvr_check_points:
        ammvr = min(node_ammvr, check_point_mvr(scene, kin, base, approx.nodes))
        tol = scene.options.ammvr_tolerance
    return Evaluation(
        True, float(ammvr), None, None, base.pos, base.quat, q_start, name, reports, profile,
        node_ammvr=float(node_ammvr), ammvr_tolerance=tol,
    )  # fmt: skip


def evaluate(
    scene: Problem,
    q_start: np.ndarray | None = None,
    *,
    kinematics: Kinematics | None = None,
    dense: bool = True,
    checker: CollisionChecker | None = None,
) -> Evaluation:
    """Evaluates the problem's placement, or the free-base placement of ``q_start``.

    With ``q_start`` (or the scene's ``base.q_start``) the base follows from Fig. 2. With
    only a base pose in the scene, q_s is IK at X_d(0) on the scene's branch, or on every
    branch with the best feasible one kept.

    Args:
        scene: The scene.
        q_start: Start configuration q_s [rad]; overrides the scene's placement.
        kinematics: Kinematics to use (default: the MuJoCo reference).
        dense: Also sample the spline densely (max deviations, dense MVR).
        checker: Collision checker to reuse (see :func:`evaluate_at`).

    Returns:
        The evaluation.

    Raises:
        NoPlacementError: No ``q_start`` and the problem has no placement.
    """
    kin = kinematics or MujocoKinematics(scene.robot)
    p = scene.placement
    if q_start is None and p.q_start is not None:
        q_start = p.q_start
    if q_start is not None:
        q_start = np.asarray(q_start, dtype=float)
        base = free_base(scene.path, kin, q_start)
        return evaluate_at(scene, q_start, base, kinematics=kin, dense=dense, checker=checker)
    if p.pos is None:
        scene.require_placement("evaluate", "a q_start argument")
    base = Pose.from_quat(p.pos, p.quat)
    return evaluate_with_base(
        scene, base, kinematics=kin, branch=p.branch, dense=dense, checker=checker
    )


def start_configurations(
    scene: Problem, base: Pose, kinematics: Kinematics, branch: str | None = None
) -> list[tuple[int | None, np.ndarray]]:
    """q_s candidates for a fixed base: IK at X_d(0) on one or all branches."""
    pos, quat = scene.path.pose(0.0)
    target = base.inverse() @ Pose.from_quat(pos, quat)
    ik = scene.closed_form
    if ik is not None:
        qs, ok = ik.solve_all(target)
        ids = range(len(ik.branches)) if branch is None else [ik.branches.index(branch)]
        return [(i, qs[i]) for i in ids if ok[i]]
    home = scene.robot.keyframe("home")
    q, ok = NewtonBranch(kinematics).solve(target, home)
    # A start: the in-range wrap nearest home (Newton's own may be a turn off).
    q = wrap_into(q, home, scene.robot.lower, scene.robot.upper)
    return [(None, q)] if bool(ok) else []


def evaluate_with_base(
    scene: Problem,
    base: Pose,
    *,
    kinematics: Kinematics | None = None,
    branch: str | None = None,
    dense: bool = True,
    checker: CollisionChecker | None = None,
) -> Evaluation:
    """Evaluates a fixed base pose: the best feasible IK branch at the path start (for
    every path, with several)."""
    kin = kinematics or MujocoKinematics(scene.robot)
    if scene.other_paths:
        first = evaluate_with_base(
            scene.paths[0], base, kinematics=kin, branch=branch, dense=dense, checker=checker
        )
        return _other_paths(scene, first, kin, dense, checker)
    if checker is None and scene.collision_checked:
        checker = CollisionChecker(scene)  # one for all branches
    best: Evaluation | None = None
    for b, q in start_configurations(scene, base, kin, branch):
        ev = evaluate_at(scene, q, base, kinematics=kin, branch=b, dense=dense, checker=checker)
        if best is None or ev.fitness > best.fitness or (not best.feasible and ev.feasible):
            best = ev
    if best is None:
        msg = "the path start X_d(0) is out of reach from this base on every branch"
        f = Infeasibility("unreachable", 0.0, -1, float("nan"), float("nan"), msg)
        return Evaluation(
            False, 0.0, msg, f, base.pos, base.quat, np.zeros(scene.robot.n), branch, []
        )
    return best
