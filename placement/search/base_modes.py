"""Base modes: how a decision vector x of the search becomes base poses and start configurations.

Each mode maps a population x (P, d) to candidates (q_start (M, 6), base Pose (M,)),
scores all of them in ONE fitness call, and folds the scores back to one fitness per x
(Eq. 25: 0 when infeasible).

- :class:`FreeBase` (the paper's, Fig. 2): x = q_s within the joint limits; the base follows,
  T_base = T_d(0) FK(q_s)^-1. Optional constraints from the scene's ``optimizer:`` section,
  ``constraints: {base_z: [lo, hi] [m], max_tilt_deg: 20}`` (tilt = angle between the base
  z axis and the world z axis); a violating candidate gets fitness 0 (check 'base').
- :class:`FloorBase` (a workcell designer's): the base stands upright on a mounting plane,
  x = (u, v, yaw) [m, m, rad]. The plane frame has its origin at (0, 0, height) in the world
  and the rotation R_m of ``mount`` (floor: identity; ceiling: Rx(180 deg), so u = world x,
  v = -world y; wall: Rx(90 deg), the plane y = 0 with u = world x, v = world z - height and
  the base z axis along -y) or of ``mount_rpy_deg`` (roll-pitch-yaw, R = Rz Ry Rx). The base
  pose is T_base = [R_m, (0, 0, height)] Trans(u, v, 0) Rz(yaw). The position lies in
  ``region`` (a box, or a polygon whose bounding box is the search box; points outside get
  fitness 0, check 'base'); yaw is free or bounded by ``yaw_deg``. q_s is IK at X_d(0) on
  every branch (analytic IK) or by Newton from the home keyframe, all branches are scored
  in the same call and the best feasible one is kept.

  For a PUMA-type arm, joint 1 turns about the base z axis, so yaw is nearly redundant with
  q1: a yaw change is undone by q1 unless the q1 range (+-160 deg) or the speed of joint 1
  binds. Yaw stays a gene anyway (it matters near the q1 limits and for other arms).

A free tool axis (beyond the paper: ``orientation: {..., free_axis: true}``, a round tool)
adds one gene per such path, theta [rad] in its ``free_axis_deg`` range, after the mode's
own: the path's orientation becomes R_d(s) Rz(theta), a constant offset per candidate
(:class:`placement.path.orientation.AxisOffset`). The free base follows from the turned
start, T_base = T_d(0) Rz(theta) FK(q_s)^-1; the floor mode's IK aims at X_d(0) Rz(theta).

Every mode also gives the *serial reference* evaluation of one x (:meth:`BaseMode.reference`),
computed exactly as ``placement evaluate`` will compute it from the values written back into
the scene (:attr:`Stored`), so the round trip reproduces the AMMVR bit for bit.
"""

from __future__ import annotations

import dataclasses
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from placement.errors import OptionError
from placement.fitness.approximation import Infeasibility, free_base
from placement.fitness.evaluation import (
    Evaluation,
    axis_offsets,
    evaluate_at,
    evaluate_with_base,
    with_axis,
)
from placement.fitness.evaluators import PopulationFitness
from placement.fitness.problem import Placement, Problem
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_to_quat, quat_mul, quat_to_mat, rot_z
from placement.path.orientation import free_axis
from placement.robot.ik import solve_newton_batch, wrap_into
from placement.robot.kinematics import ChainKinematics, MujocoKinematics

MODES = ("free", "floor")
MOUNTS = {
    "floor": np.eye(3),
    "ceiling": np.diag([1.0, -1.0, -1.0]),
    "wall": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]),
}


@dataclass(frozen=True)
class FreeConstraints:
    """Base constraints of the free mode.

    Attributes:
        base_z: Allowed base height [lo, hi] [m], or None.
        max_tilt: Largest angle between the base z axis and the world z axis [rad], or None.
    """

    base_z: tuple[float, float] | None = None
    max_tilt: float | None = None


@dataclass(frozen=True)
class FloorSpec:
    """The mounting plane and region of the floor mode.

    Attributes:
        height: World z of the plane frame's origin [m].
        mount: Rotation R_m of the plane frame in the world (3, 3).
        mount_name: 'floor', 'wall', 'ceiling' or 'rpy'.
        box: Search box ((u_lo, u_hi), (v_lo, v_hi)) [m] in plane coordinates.
        polygon: Region polygon (K, 2) [m] in plane coordinates, or None for the box.
        yaw: Yaw bounds (lo, hi) [rad] about the plane normal.
    """

    height: float
    mount: np.ndarray
    mount_name: str
    box: tuple[tuple[float, float], tuple[float, float]]
    polygon: np.ndarray | None
    yaw: tuple[float, float]


def inside_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Even-odd rule: True where points (P, 2) lie inside ``polygon`` (K, 2)."""
    x, y = points[:, 0:1], points[:, 1:2]
    x0, y0 = polygon[:, 0], polygon[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return np.count_nonzero(crosses & (x < xc), axis=1) % 2 == 1


# --- the modes ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Candidates:
    """Start configurations and base poses to score, each owned by one row of x.

    Attributes:
        q_start: (M, n) [rad].
        base: Base poses (M,).
        owner: Row of x each candidate belongs to (M,).
        axis: Rotation about the free tool axis, knot values (M, K) [rad] relative to the
            scored problem's path, or None (no free axis).
    """

    q_start: np.ndarray
    base: Pose
    owner: np.ndarray
    axis: np.ndarray | None = None


@dataclass(frozen=True)
class Stored:
    """What ``placement optimize`` writes into the scene's ``base:`` section.

    Attributes:
        pos: Base position [m].
        quat: Base orientation (w, x, y, z), exactly as written.
        q_start: Start configuration [rad]; written (the free mode's decision) or None
            (floor mode: the pose is the truth and q_s follows by IK on ``branch``).
        branch: IK branch name, or None.
        path_branches: The branches of paths 2.. of a multi-path scene (each from IK at
            its own start), in order; empty for one path.
        axis_offset: The rotation about each path's free tool axis: its knot values
            [rad] (one: a constant; (0.0,) for a path whose axis is not free), or None
            when no path has a free axis; written as ``base.axis_offset`` (repr of the
            floats, so ``evaluate`` reproduces it).
    """

    pos: np.ndarray
    quat: np.ndarray
    q_start: np.ndarray | None
    branch: str | None
    path_branches: tuple[str | None, ...] = ()
    axis_offset: tuple[tuple[float, ...], ...] | None = None


def stored_problem(problem: Problem, stored: Stored) -> Problem:
    """The problem a stored placement was scored on: its free tool axes at the stored
    ``axis_offset`` (the problem itself without a free axis)."""
    if stored.axis_offset is None:
        return problem
    return with_axis(problem, stored.axis_offset)


def stored_pose(pos: np.ndarray, quat: np.ndarray) -> Pose:
    """The base pose the scene loader builds from written pos/quat (it normalizes quat)."""
    quat = np.asarray(quat, dtype=float)
    return Pose.from_quat(np.asarray(pos, dtype=float), quat / np.linalg.norm(quat))


def _empty(n: int) -> Candidates:
    return Candidates(
        np.zeros((0, n)), Pose(np.zeros((0, 3)), np.zeros((0, 3, 3))), np.zeros(0, int)
    )


def _base_failure(message: str, value: float, limit: float) -> Infeasibility:
    return Infeasibility("base", float("nan"), -1, float(value), float(limit), message)


def _path_branches(ev: Evaluation) -> tuple[str | None, ...]:
    return tuple(e.branch for e in ev.paths[1:])


def _infeasible(fail: Infeasibility, base: Pose, q_start: np.ndarray) -> Evaluation:
    return Evaluation(False, 0.0, fail.message, fail, base.pos, base.quat, q_start, None, [])


def start_candidates(
    problem: Problem,
    base: Pose,
    owner: np.ndarray,
    chain: ChainKinematics,
    axis: np.ndarray | None = None,
) -> Candidates:
    """q_s at the path start X_d(0) from fixed bases, on every branch.

    Closed-form IK on every branch of the arm's family, or (no closed form) damped Newton
    from the home keyframe, all bases in one batch: the same solves and wraps as
    :func:`placement.fitness.evaluation.start_configurations`. Starts outside the joint
    limits are dropped (they fail at node 0 anyway).

    Args:
        problem: The problem (its path's start is used).
        base: Base poses (P,).
        owner: Row of x each base belongs to (P,).
        chain: Batched kinematics of the arm.
        axis: Rotation about the tool z axis (a free tool axis), knot values (P, K)
            [rad] (theta(0) is the first), or None; kept in the candidates for the fitness.
    """
    robot = problem.robot
    if len(owner) == 0:
        return _empty(robot.n)
    pos, quat = problem.path.pose(0.0)
    start = Pose.from_quat(pos, quat)
    if axis is not None:
        start = Pose(np.broadcast_to(start.pos, (len(owner), 3)), start.rot @ rot_z(axis[:, 0]))
    target = base.inverse() @ start
    ik = problem.closed_form
    if ik is None:
        home = robot.keyframe("home")
        q, ok = solve_newton_batch(chain, target, np.broadcast_to(home, (len(owner), robot.n)))
        q = wrap_into(q, home, robot.lower, robot.upper)
        rows = np.flatnonzero(ok & robot.within_limits(q))
        return Candidates(q[rows], base[rows], owner[rows], None if axis is None else axis[rows])
    p, nb = len(owner), len(ik.branches)
    poses = Pose(
        np.broadcast_to(target.pos[:, None], (p, nb, 3)),
        np.broadcast_to(target.rot[:, None], (p, nb, 3, 3)),
    )
    q, ok = ik.solve(poses, np.broadcast_to(np.arange(nb), (p, nb)))
    ok &= robot.within_limits(q)
    rows, br = np.nonzero(ok)
    return Candidates(q[rows, br], base[rows], owner[rows], None if axis is None else axis[rows])


class BaseMode(ABC):
    """A decision space for the search: a box, candidates, a reference evaluation."""

    name: ClassVar[str]
    genes: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray

    def __init__(self, scene: Problem, score: PopulationFitness | None = None) -> None:
        if scene.other_paths:  # the search tries every branch of every path, as the
            # batched scores do, whatever branches the scene's stored placement names
            free = tuple(dataclasses.replace(p, placement=Placement()) for p in scene.other_paths)
            scene = dataclasses.replace(scene, other_paths=free)
        self.scene = scene
        self.score = score if score is not None else PopulationFitness(scene)
        self.candidate_evaluations = 0
        self._chain = ChainKinematics(scene.robot)
        # Paths 2.. of a multi-path scene: each scored from the bases of path 1's survivors.
        self._followers = [
            PopulationFitness(p, evaluator=self.score.kind) for p in scene.other_paths
        ]
        # Free tool axes: K genes (the knot values of theta, one for a constant) per such
        # path, after the mode's own genes; the scorers' paths stand at the scene's
        # rotations, and the candidates' rotations are given relative to them.
        self._free = [free_axis(p.path.orientation) for p in scene.paths]
        self._offset0 = [np.zeros(1) if o is None else o for o in axis_offsets(scene)]
        self._scored0 = [np.zeros(1) if o is None else o for o in axis_offsets(self.score.problem)]

    def _add_axis_genes(self) -> None:
        """Appends the free tool axes' genes to the mode's box (called by each mode)."""
        self.base_genes = len(self.lower)
        genes, lower, upper = list(self.genes), [self.lower], [self.upper]
        self._axis_cols: dict[int, slice] = {}
        col = self.base_genes
        for k, span in enumerate(self._free):
            if span is None:
                continue
            n = self._offset0[k].size
            name = "theta" if len(self._free) == 1 else f"theta{k + 1}"
            genes += [f"{name} [rad]"] if n == 1 else [f"{name}.{j} [rad]" for j in range(n)]
            lower.append(np.full(n, span[0]))
            upper.append(np.full(n, span[1]))
            self._axis_cols[k] = slice(col, col + n)
            col += n
        self.genes = tuple(genes)
        self.lower, self.upper = np.concatenate(lower), np.concatenate(upper)

    @property
    def free_axis(self) -> bool:
        """Whether some path's tool axis is free (the box then holds its theta genes)."""
        return bool(self._axis_cols)

    def axis_of(self, x: np.ndarray, k: int = 0) -> np.ndarray | None:
        """Absolute knot values (P, K) [rad] of path k's free tool axis in rows x (P, d),
        or None (its axis is not free)."""
        cols = self._axis_cols.get(k)
        return None if cols is None else np.atleast_2d(x)[:, cols]

    def axes(self, x: np.ndarray) -> tuple[np.ndarray | None, ...] | None:
        """Each path's absolute knot values (P, K) [rad] in rows x (P, d) (None where its
        axis is not free), or None when no axis is free: the ``axis`` of
        :class:`~placement.search.tolerance.ShiftScorer`."""
        if not self.free_axis:
            return None
        return tuple(self.axis_of(x, k) for k in range(len(self._free)))

    def _relative(self, x: np.ndarray, k: int, scored: list[np.ndarray]) -> np.ndarray | None:
        theta = self.axis_of(x, k)
        return None if theta is None else theta - scored[k]

    def turned(self, x: np.ndarray) -> Problem:
        """The scene with each free tool axis at x's rotation (the reference's problem)."""
        if not self.free_axis:
            return self.scene
        x = np.asarray(x, dtype=float)
        offsets = [
            None if (t := self.axis_of(x, k)) is None else t[0] for k in range(len(self._free))
        ]
        return with_axis(self.scene, offsets)

    def _stored_axis(self, x: np.ndarray) -> tuple[tuple[float, ...], ...] | None:
        if not self.free_axis:
            return None
        x = np.asarray(x, dtype=float)
        out = []
        for k in range(len(self._free)):
            t = self.axis_of(x, k)
            out.append(tuple(float(v) for v in (self._offset0[k] if t is None else t[0])))
        return tuple(out)

    @abstractmethod
    def row_bases(self, x: np.ndarray) -> Pose:
        """Base poses (P,) of x (P, d)."""

    @abstractmethod
    def base_positions(self, x: np.ndarray) -> np.ndarray:
        """Base positions (P, 3) [m] of x (P, d), for the distinct top-K placements."""

    @abstractmethod
    def candidates(self, x: np.ndarray) -> Candidates:
        """The candidates worth scoring (base checks passed, IK reached X_d(0))."""

    @abstractmethod
    def base_reason(self, x: np.ndarray) -> Infeasibility | None:
        """The base check (check 'base') of one x (d,), or None when it passes."""

    @abstractmethod
    def reference(self, x: np.ndarray, *, dense: bool = True) -> tuple[Evaluation, Stored]:
        """Serial reference evaluation of one x (d,) and the values to write back."""

    def fitness(self, x: np.ndarray) -> np.ndarray:
        """Eq. (25) per row of x (P, d): the best candidate's AMMVR, 0 if none is feasible."""
        x = np.atleast_2d(np.asarray(x, dtype=float))
        out = np.zeros(len(x))
        c = self.candidates(x)
        if len(c.owner):
            f = self.score(c.q_start, c.base, c.axis)
            self.candidate_evaluations += len(c.owner)
            np.maximum.at(out, c.owner, f)
        if self._followers:
            self._follow(x, out)
        return out

    def _follow(self, x: np.ndarray, out: np.ndarray) -> None:
        """The other paths of a multi-path scene: ``out`` becomes the smallest AMMVR over
        the paths, each path on its best branch from the same base (0 if any fails)."""
        rows = np.flatnonzero(out > 0.0)
        others = zip(self.scene.other_paths, self._followers, strict=True)
        for k, (problem, score) in enumerate(others, start=1):
            if not rows.size:
                return
            base = self.row_bases(x[rows])
            axis = self._relative(x[rows], k, self._offset0)
            c = start_candidates(problem, base, np.arange(len(rows)), self._chain, axis)
            best = np.zeros(len(rows))
            if len(c.owner):
                np.maximum.at(best, c.owner, score(c.q_start, c.base, c.axis))
                self.candidate_evaluations += len(c.owner)
            out[rows] = np.minimum(out[rows], best)
            rows = rows[best > 0.0]


class FreeBase(BaseMode):
    """The paper's mode: x = q_s, base = T_d(0) FK(q_s)^-1 (Fig. 2)."""

    name = "free"

    def __init__(
        self,
        scene: Problem,
        constraints: FreeConstraints | None = None,
        score: PopulationFitness | None = None,
    ) -> None:
        super().__init__(scene, score)
        self.constraints = constraints or FreeConstraints()
        self.genes = tuple(f"q{i + 1} [rad]" for i in range(scene.robot.n))
        self.lower, self.upper = scene.robot.lower.copy(), scene.robot.upper.copy()
        self._add_axis_genes()
        pos, quat = scene.path.pose(0.0)
        self._start = Pose.from_quat(pos, quat)

    def bases(self, x: np.ndarray) -> Pose:
        """Free bases (P,) of rows x (P, d) (q_s, then theta), vectorized (ChainKinematics):
        T_d(0) Rz(theta) FK(q_s)^-1."""
        x = np.atleast_2d(x)
        fk = self._chain.forward(x[:, : self.base_genes])
        inv = fk.inverse()
        rot = np.broadcast_to(self._start.rot, (len(x), 3, 3))
        theta = self._relative(x, 0, self._offset0)
        if theta is not None:  # theta(0): the first knot
            rot = rot @ rot_z(theta[:, 0])
        return Pose(
            self._start.pos + np.einsum("pij,pj->pi", rot, inv.pos),
            np.einsum("pij,pjk->pik", rot, inv.rot),
        )

    def row_bases(self, x: np.ndarray) -> Pose:
        return self.bases(x)

    def base_positions(self, x: np.ndarray) -> np.ndarray:
        return self.bases(x).pos

    def _tilt(self, base: Pose) -> np.ndarray:
        """Angle between the base z axis and the world z axis (P,) [rad]."""
        return np.arccos(np.clip(base.rot.reshape(-1, 3, 3)[:, 2, 2], -1.0, 1.0))

    def _allowed(self, base: Pose) -> np.ndarray:
        c, z = self.constraints, np.atleast_2d(base.pos)[:, 2]
        ok = np.ones(len(z), bool)
        if c.base_z is not None:
            ok &= (z >= c.base_z[0]) & (z <= c.base_z[1])
        if c.max_tilt is not None:
            ok &= self._tilt(base) <= c.max_tilt
        return ok

    def candidates(self, x: np.ndarray) -> Candidates:
        x = np.atleast_2d(x)
        base = self.bases(x)
        idx = np.flatnonzero(self._allowed(base))
        axis = self._relative(x[idx], 0, self._scored0)
        return Candidates(x[idx, : self.base_genes], base[idx], idx, axis)

    def base_reason(self, x: np.ndarray, base: Pose | None = None) -> Infeasibility | None:
        if base is None:
            base = self.bases(np.atleast_2d(x))[0]
        c, z = self.constraints, float(np.ravel(base.pos)[2])
        if c.base_z is not None and not c.base_z[0] <= z <= c.base_z[1]:
            lo, hi = c.base_z
            msg = f"base z {z:.4f} m is outside optimizer.constraints.base_z [{lo:g}, {hi:g}] m"
            return _base_failure(msg, z, lo if z < lo else hi)
        tilt = float(self._tilt(base)[0])
        if c.max_tilt is not None and tilt > c.max_tilt:
            msg = (
                f"base tilt {np.degrees(tilt):.2f} deg exceeds optimizer.constraints.max_tilt "
                f"{np.degrees(c.max_tilt):g} deg"
            )
            return _base_failure(msg, tilt, c.max_tilt)
        return None

    def reference(self, x: np.ndarray, *, dense: bool = True) -> tuple[Evaluation, Stored]:
        x = np.array(x, dtype=float)
        q = x[: self.base_genes].copy()
        scene = self.turned(x)
        kin = MujocoKinematics(scene.robot)
        # Same base as `placement evaluate` derives from a stored q_start (and axis_offset).
        base = free_base(scene.path, kin, q)
        fail = self.base_reason(q, base)
        if fail is not None:
            ev = _infeasible(fail, base, q)
        else:
            ev = evaluate_at(
                scene, q, base, kinematics=kin, dense=dense, checker=self.score.checker
            )
        branch = ev.branch
        ik = scene.closed_form
        if branch is None and ik is not None:
            branch = ik.branch_name(q)
        axis = self._stored_axis(x)
        return ev, Stored(base.pos, base.quat, q, branch, _path_branches(ev), axis)


class FloorBase(BaseMode):
    """Upright on a mounting plane: x = (u [m], v [m], yaw [rad]), q_s by IK on all branches."""

    name = "floor"

    def __init__(
        self, scene: Problem, spec: FloorSpec, score: PopulationFitness | None = None
    ) -> None:
        super().__init__(scene, score)
        self.spec = spec
        self.genes = ("u [m]", "v [m]", "yaw [rad]")
        (u0, u1), (v0, v1) = spec.box
        self.lower = np.array([u0, v0, spec.yaw[0]])
        self.upper = np.array([u1, v1, spec.yaw[1]])
        self._add_axis_genes()
        self._mount_quat = mat_to_quat(spec.mount)
        self._origin = np.array([0.0, 0.0, spec.height])

    def poses(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Base positions (P, 3) [m] and quaternions (P, 4) of rows x (P, 3)."""
        x = np.atleast_2d(x)
        uv0 = np.column_stack([x[:, 0], x[:, 1], np.zeros(len(x))])
        pos = self._origin + uv0 @ self.spec.mount.T
        half = 0.5 * x[:, 2]
        zero = np.zeros(len(x))
        yaw = np.column_stack([np.cos(half), zero, zero, np.sin(half)])
        return pos, quat_mul(self._mount_quat, yaw)

    def row_bases(self, x: np.ndarray) -> Pose:
        pos, quat = self.poses(x)
        return Pose(pos, quat_to_mat(quat / np.linalg.norm(quat, axis=-1, keepdims=True)))

    def base_positions(self, x: np.ndarray) -> np.ndarray:
        return self.poses(x)[0]

    def inside(self, x: np.ndarray) -> np.ndarray:
        """True where the rows of x lie in the region (always, for a box region)."""
        x = np.atleast_2d(x)
        if self.spec.polygon is None:
            return np.ones(len(x), bool)
        return inside_polygon(x[:, :2], self.spec.polygon)

    def candidates(self, x: np.ndarray) -> Candidates:
        x = np.atleast_2d(x)
        keep = np.flatnonzero(self.inside(x))
        if keep.size == 0:
            return _empty(self.scene.robot.n)
        c = start_candidates(
            self.scene, self.row_bases(x[keep]), keep, self._chain,
            self._relative(x[keep], 0, self._offset0),
        )  # fmt: skip
        if c.axis is None:
            return c
        return dataclasses.replace(c, axis=self._relative(x[c.owner], 0, self._scored0))

    def base_reason(self, x: np.ndarray) -> Infeasibility | None:
        x = np.asarray(x, dtype=float)
        if bool(self.inside(x)[0]):
            return None
        msg = f"base position ({x[0]:.4f}, {x[1]:.4f}) m is outside optimizer.floor.region"
        return _base_failure(msg, float("nan"), float("nan"))

    def reference(self, x: np.ndarray, *, dense: bool = True) -> tuple[Evaluation, Stored]:
        x = np.asarray(x, dtype=float)
        pos, quat = (a[0] for a in self.poses(x))
        base = stored_pose(pos, quat)  # exactly what the loader rebuilds from the scene
        fail = self.base_reason(x)
        if fail is not None:
            ev = _infeasible(fail, base, np.zeros(self.scene.robot.n))
        else:
            scene = self.turned(x)
            ev = evaluate_with_base(scene, base, dense=dense, checker=self.score.checker)
        branch = ev.per_path[0].branch
        axis = self._stored_axis(x)
        return ev, Stored(pos, quat, None, branch, _path_branches(ev), axis)


def make_mode(
    scene: Problem,
    mode: str,
    *,
    constraints: FreeConstraints | None = None,
    floor: FloorSpec | None = None,
    score: PopulationFitness | None = None,
) -> BaseMode:
    """The base mode ``mode``.

    Args:
        scene: The problem.
        mode: 'free' or 'floor'.
        constraints: The free mode's base constraints (default none).
        floor: The floor mode's plane and region (required for 'floor').
        score: The run's population fitness (default: a batched one of its own).
    """
    if mode == "free":
        return FreeBase(scene, constraints, score)
    if mode == "floor":
        if floor is None:
            raise OptionError(
                "floor", "the floor mode needs a FloorSpec", "give optimizer.floor in the scene"
            )
        return FloorBase(scene, floor, score)
    raise OptionError("mode", f"unknown {mode!r}", f"use one of {list(MODES)}")
