"""The installation tolerance a placement survives (issue 22, item 1).

A robot is installed a few millimetres and a fraction of a degree off the pose the search
wrote. A max-min optimum (Eq. 24) sits on the boundary of the feasible set, so such an
error can make every check of Eq. (25) fail. This module measures, for one placement (a
base pose and the IK branch of its start configuration):

- :func:`worst_within`: the worst fitness (Eq. 25: the AMMVR, 0 when a check fails) over
  every base error inside a tolerance ball, by an adversarial search: many seeded
  directions on the ball's surface and inside it, the axis extremes included, then the
  worst of them refined by a local random search over directions (the worst direction,
  not a few fixed samples);
- :func:`survivable_scale`: the largest multiple of a tolerance within which every check
  still passes, by bisection on the radius with :func:`worst_within` at each radius;
- :func:`assess`: both, as a :class:`Robustness` (written to the result file's
  ``robustness`` field and printed by ``placement optimize`` and ``placement evaluate``).

The errors are taken in the base's own frame, T = T_base Delta (right-multiplied):

- ``planar`` (a floor, wall or ceiling base, whose z axis is the mount normal): Delta is
  (dx, dy) in the mount plane and a yaw about the normal; 3 coordinates;
- ``full`` (a free base): Delta is a position (dx, dy, dz) and a rotation vector whose
  angle is bounded by ``yaw_deg`` about any axis; 6 coordinates.

A ball is the unit ball of normalized coordinates d (||d|| <= 1); a shift is
d * (position [m], ..., angle [rad]) per coordinate, so a tolerance of 5 mm and 0.5 deg
is an ellipsoid whose position and angle semi-axes are 5 mm and 0.5 deg.

With a part tolerance (``path_tolerance_mm``: the part moves on its fixture, not the
base), three more coordinates offset every path by (dx, dy, dz) in the world frame, the
base and the cell staying put: the kinematic checks see the path moved, the collision
check the robot where it stands in the unmoved cell (so it is not a base shift of the
opposite sign, which would carry the cell along, and a floor base has no dz). The two
errors are independent, so the ball is the product of the base ellipsoid and the path
ball, each block's normalized coordinates of norm <= 1 (:func:`project`). The start
configuration at a shifted base is the IK at X_d(0) on the placement's branch (the
installed robot runs the program it was given); paths 2.. of a multi-path scene take
their best branch from the shifted base, as the search scores them. The region of the
floor mode and the free mode's base constraints are design limits of the nominal pose,
not checked for the shifted ones (the installed robot stands where it stands).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from placement.errors import ArgumentError
from placement.fitness.batched import BatchedEvaluator
from placement.fitness.evaluation import axis_offsets
from placement.fitness.evaluators import PopulationFitness
from placement.fitness.problem import Placement, Problem
from placement.geometry.pose import Pose
from placement.geometry.rotations import rot_z, so3_exp
from placement.path.curves import Curve
from placement.path.path import ToolPath
from placement.robot.ik import solve_newton_batch, wrap_into
from placement.robot.kinematics import ChainKinematics
from placement.search.base_modes import start_candidates

Axes = Sequence[Any]
"""Free tool axes of placements: per path of the problem, absolute knot values [rad] ((K,)
for one placement, (M, K) for M) or None (that path's own rotation)."""
KINDS = ("planar", "full")
"""planar: (dx, dy, yaw) of a base on a mounting plane; full: the whole pose (free base)."""
MAX_SCALE = 2.0
"""Largest multiple of the tolerance :func:`survivable_scale` looks for."""
MIN_SCALE = 1.0 / 64.0
"""Smallest multiple of the tolerance :func:`survivable_scale` resolves (a survivable scale
below it is reported as 0)."""
BISECTIONS = 4
"""Bisection steps of :func:`survivable_scale` (the scale to 1/16 of its bracket: 0.3 mm
of a 5 mm tolerance)."""
BISECTION_BUDGET = {"surface": 16, "interior": 4, "rounds": 3, "keep": 3, "proposals": 6}
"""The adversary of each bisection step (80 shifts; :func:`worst_within`'s defaults at the
tolerance itself: 48 surface directions, 16 inner points, 6 rounds from the 4 worst, 268
shifts)."""


@dataclass(frozen=True)
class RobustTolerance:
    """An installation tolerance (the ``optimizer.robust`` section).

    Attributes:
        position_mm: Largest base position error [mm] (in the mount plane for a floor base).
        yaw_deg: Largest base angle error [deg] (about the mount normal for a floor base,
            about any axis for a free base).
        path_tolerance_mm: Largest offset of the part, hence of every path, on its
            fixture [mm] (world frame, any direction; the base and the cell stay put);
            0: the part sits exactly where the path says.
    """

    position_mm: float = 5.0
    yaw_deg: float = 0.5
    path_tolerance_mm: float = 0.0

    @property
    def path_dims(self) -> int:
        """Coordinates of the path offset in the ball: 3 with a part tolerance, else 0."""
        return 3 if self.path_tolerance_mm > 0.0 else 0

    def scales(self, kind: str) -> np.ndarray:
        """Per-coordinate semi-axes of the ball: [m] for positions, [rad] for angles; the
        base's coordinates first, then the path offset's (with a part tolerance)."""
        p, a = self.position_mm * 1e-3, np.radians(self.yaw_deg)
        out = np.array([p, p, a]) if kind == "planar" else np.array([p, p, p, a, a, a])
        return np.concatenate([out, np.full(self.path_dims, self.path_tolerance_mm * 1e-3)])

    def to_dict(self) -> dict[str, float]:
        return {
            "position_mm": self.position_mm,
            "yaw_deg": self.yaw_deg,
            "path_tolerance_mm": self.path_tolerance_mm,
        }


DEFAULT = RobustTolerance()
"""5 mm and 0.5 deg: a base set on a floor by a fitter with a tape and a level (issue 22)."""


def shift_poses(base: Pose, d: np.ndarray, scales: np.ndarray) -> Pose:
    """Base poses T_base Delta(d) for normalized shifts d (S, k) of one or many bases.

    Args:
        base: One base pose, or M poses (pos (M, 3)).
        d: Normalized shifts (S, k); k = 3 (planar) or 6 (full).
        scales: Per-coordinate semi-axes (k,) [m, rad].

    Returns:
        Poses (S,) for one base, (M * S,) for M bases (base-major).
    """
    d = np.atleast_2d(d) * scales
    if d.shape[1] == 3:
        dpos = np.column_stack([d[:, 0], d[:, 1], np.zeros(len(d))])
        drot = rot_z(d[:, 2])
    else:
        dpos, drot = d[:, :3], so3_exp(d[:, 3:])
    pos, rot = np.asarray(base.pos), np.asarray(base.rot)
    if pos.ndim == 1:
        return Pose(pos + dpos @ rot.T, rot @ drot)
    p = pos[:, None] + np.einsum("mij,sj->msi", rot, dpos)
    r = np.einsum("mij,sjk->msik", rot, drot)
    return Pose(p.reshape(-1, 3), r.reshape(-1, 3, 3))


def _blocks(k: int, path_dims: int) -> list[slice]:
    """The independent blocks of the ball's coordinates: the base's, then the path's."""
    return [slice(0, k)] if not path_dims else [slice(0, k - path_dims), slice(k - path_dims, k)]


def project(d: np.ndarray, path_dims: int = 0) -> np.ndarray:
    """Normalized shifts (S, k) scaled into the ball: each block to norm <= 1."""
    d = np.array(d, dtype=float)
    for b in _blocks(d.shape[1], path_dims):
        d[:, b] /= np.maximum(1.0, np.linalg.norm(d[:, b], axis=1, keepdims=True))
    return d


def ball_points(k: int, surface: int, interior: int, seed: int, path_dims: int = 0) -> np.ndarray:
    """Normalized shifts in the unit ball: the 2k axis extremes, ``surface`` seeded
    directions on the sphere and ``interior`` seeded points inside (uniform in volume).

    With ``path_dims`` (a part tolerance) the ball is the product of the base block and the
    path block: a surface point has both blocks on their unit spheres, an inner point both
    inside."""
    rng = np.random.default_rng([seed, 0x70B])
    axes = np.vstack([np.eye(k), -np.eye(k)])
    s = rng.standard_normal((surface, k))
    v = rng.standard_normal((interior, k))
    for b in _blocks(k, path_dims):
        n = b.stop - b.start
        s[:, b] /= np.linalg.norm(s[:, b], axis=1, keepdims=True)
        radius = rng.uniform(size=(interior, 1)) ** (1.0 / n)
        v[:, b] *= radius / np.linalg.norm(v[:, b], axis=1, keepdims=True)
    return np.vstack([axes, s, v])


class ShiftedCurve(Curve):
    """A position curve moved by a constant world offset (the part off its nominal place).

    Args:
        inner: The nominal curve.
        offset: The offset [m] (3,).
    """

    def __init__(self, inner: Curve, offset: np.ndarray) -> None:
        self.inner = inner
        self.offset = np.asarray(offset, dtype=float).reshape(3)

    @property
    def length(self) -> float:
        return self.inner.length

    def position(self, s):
        return self.inner.position(s) + self.offset

    def tangent(self, s):
        return self.inner.tangent(s)

    def curvature_vector(self, s):
        return self.inner.curvature_vector(s)

    def breakpoints(self) -> np.ndarray:
        return self.inner.breakpoints()


def offset_problem(problem: Problem, offset: np.ndarray) -> Problem:
    """The problem with every path moved by ``offset`` [m] (world frame); the base, the cell
    and every other setting unchanged. The orientation laws depend on the curve's tangent
    and curvature only, so the tool's orientation along the path is the nominal one."""

    def moved(p: ToolPath) -> ToolPath:
        return ToolPath(ShiftedCurve(p.curve, offset), p.orientation, p.speed_law)

    others = tuple(dataclasses.replace(o, path=moved(o.path)) for o in problem.other_paths)
    return dataclasses.replace(problem, path=moved(problem.path), other_paths=others)


class _MovedPart:
    """A collision checker that checks the robot where it stands while the part moved.

    A path offset v is scored at the base T(-v) T_base (the same path in the base frame,
    so the same joint motion: IK, limits, MVR, deviations); the collision check alone must
    see the robot at T_base in the unmoved cell, so this proxy moves each base it is
    given back by its v (looked up by the exact pose, registered by the scorer before the
    call). Every other attribute is the wrapped checker's.
    """

    def __init__(self, checker: Any, moves: dict[bytes, np.ndarray]) -> None:
        self._checker = checker
        self._moves = moves

    def _back(self, bases: Pose) -> Pose:
        pos = np.array(bases.pos, dtype=float)
        rot = np.asarray(bases.rot)
        flat, rots = pos.reshape(-1, 3), rot.reshape(-1, 3, 3)
        for i in range(len(flat)):
            flat[i] += self._moves.get(_key(flat[i], rots[i]), 0.0)
        return Pose(flat.reshape(pos.shape), rot)

    def screen(self, bases: Pose, *args: Any, **kwargs: Any) -> Any:
        return self._checker.screen(self._back(bases), *args, **kwargs)

    def check_nodes(self, base: Pose, nodes: Any) -> Any:
        return self._checker.check_nodes(self._back(base), nodes)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._checker, name)


def _key(pos: np.ndarray, rot: np.ndarray) -> bytes:
    """The exact pose as a dictionary key."""
    return (
        np.ascontiguousarray(pos, dtype=float).tobytes()
        + np.ascontiguousarray(rot, dtype=float).tobytes()
    )


class ShiftScorer:
    """The fitness (Eq. 25) of a placement's branch at given base poses (and path offsets).

    Path 1 starts at the IK of X_d(0) on the branch of its reference start configuration
    (closed form), or by damped Newton from it (``ik: newton``: the branch by continuity);
    paths 2.. of a multi-path scene take their best branch. One scorer per run: it
    reuses the run's :class:`PopulationFitness` (its memo and collision checker).

    A path offset v (a part tolerance; world frame) is scored at the base T(-v) T_base,
    which gives the path the same pose in the base frame (the same joint motion), by
    evaluators without a memo whose collision check (:class:`_MovedPart`) puts the robot
    back at T_base in the unmoved cell: the part moved, not the base or the cell.
    :func:`offset_problem` is the reference definition (tests hold the two equal).

    Args:
        problem: The problem.
        score: The run's population fitness of the problem (default: a batched one).
        path_dims: Coordinates of the path offset at the end of the shifts this scorer is
            given (:attr:`RobustTolerance.path_dims`: 3 with a part tolerance, else 0).

    Attributes:
        evaluations: Shifted candidates scored.
    """

    def __init__(
        self, problem: Problem, score: PopulationFitness | None = None, path_dims: int = 0
    ) -> None:
        self.problem = problem
        self.score = score if score is not None else PopulationFitness(problem)
        self.path_dims = path_dims
        self.chain = ChainKinematics(problem.robot)
        # The other paths on any branch, as the search scores them (base_modes.BaseMode).
        self.others = tuple(
            dataclasses.replace(p, placement=Placement()) for p in problem.other_paths
        )
        self.follow = [PopulationFitness(p, self.score.kind) for p in self.others]
        pos, quat = problem.path.pose(0.0)
        self.start = Pose.from_quat(pos, quat)
        self.own = axis_offsets(problem)  # the paths' own free-axis rotations [rad]
        self.evaluations = 0
        self._moves: dict[bytes, np.ndarray] = {}
        self._moved: tuple[Any, list[Any]] | None = None

    def relative(self, axis: Axes | None, m: int) -> tuple[np.ndarray | None, ...] | None:
        """Absolute free-axis knot values per path (each (M, K) or (K,) [rad], or None) as
        rotations (M, K) relative to this scorer's paths (what the evaluators add on top of
        a path's own law); None when no path is turned."""
        if axis is None:
            return None
        if len(axis) != len(self.own):
            raise ArgumentError(
                f"axis: {len(axis)} entries for {len(self.own)} paths; fix: give one per path"
            )
        out = []
        for a, own in zip(axis, self.own, strict=True):
            if a is None:
                out.append(None)
                continue
            a = np.asarray(a, dtype=float)
            a = np.broadcast_to(a.reshape(1, -1) if a.ndim < 2 else a, (m, a.shape[-1]))
            out.append(a - (0.0 if own is None else own))
        return None if all(a is None or not np.any(a) for a in out) else tuple(out)

    def __call__(
        self,
        base: Pose,
        q_ref: np.ndarray,
        offsets: np.ndarray | None = None,
        axis: Axes | None = None,
    ) -> np.ndarray:
        """Fitness (M,) at base poses (M,), path 1 on the branch of q_ref (M, n) [rad],
        every path moved by ``offsets`` (M, 3) [m] (world frame; None: not moved), each
        free tool axis at ``axis`` (per path, absolute knot values (M, K) [rad], as
        :attr:`~placement.search.base_modes.Stored.axis_offset`; None: the scorer's own)."""
        q_ref = np.atleast_2d(q_ref)
        rel = self.relative(axis, len(q_ref))
        if offsets is None or not np.any(offsets):
            return self._here(base, q_ref, self.score, self.follow, rel)
        out = np.zeros(len(q_ref))
        moved = np.flatnonzero(np.any(offsets != 0.0, axis=1))
        still = np.setdiff1d(np.arange(len(q_ref)), moved)
        if still.size:
            out[still] = self._here(
                base[still], q_ref[still], self.score, self.follow, _rows(rel, still)
            )
        pos = np.asarray(base.pos)[moved] - offsets[moved]
        rot = np.asarray(base.rot)[moved]
        score, follow = self._moved_evaluators()
        todo = np.arange(moved.size)
        while todo.size:  # one call per set of distinct shifted poses (in practice one)
            self._moves.clear()
            now = []
            for i in todo:
                k = _key(pos[i], rot[i])
                if k not in self._moves:
                    self._moves[k] = offsets[moved[i]]
                    now.append(i)
            now = np.array(now, dtype=int)
            out[moved[now]] = self._here(
                Pose(pos[now], rot[now]), q_ref[moved[now]], score, follow,
                _rows(rel, moved[now]),
            )  # fmt: skip
            todo = np.setdiff1d(todo, now)
        self._moves.clear()
        return out

    def _moved_evaluators(self) -> tuple[Any, list[Any]]:
        """Fitness callables of path 1 and paths 2.. for moved parts (built once)."""
        if self._moved is None:
            if not self.problem.collision_checked:  # no cell to tell apart: the memo is right
                self._moved = (self.score, self.follow)
            else:

                def moved(problem: Problem, score: PopulationFitness) -> Any:
                    ev = BatchedEvaluator(problem, _MovedPart(score.checker, self._moves))
                    return lambda q, b, a=None: ev.evaluate(q, b, a).fitness

                self._moved = (
                    moved(self.problem.paths[0], self.score),
                    [moved(p, f) for p, f in zip(self.others, self.follow, strict=True)],
                )
        return self._moved

    def _here(
        self,
        base: Pose,
        q_ref: np.ndarray,
        score: Any,
        follow: list[Any],
        rel: tuple[np.ndarray | None, ...] | None = None,
    ) -> np.ndarray:
        """Fitness (M,) at base poses (M,) on the branch of q_ref (M, n), path 1 scored by
        ``score`` and paths 2.. by ``follow``, the free tool axes turned by ``rel`` (per
        path (M, K) [rad] relative to the scorer's paths, :meth:`relative`)."""
        robot, ik = self.problem.robot, self.problem.closed_form
        m = len(q_ref)
        out = np.zeros(m)
        if m == 0:
            return out
        a0 = None if rel is None else rel[0]
        start = self.start
        if a0 is not None:  # the turned start X_d(0) Rz(theta(0)), as the search aims at it
            start = Pose(np.broadcast_to(start.pos, (m, 3)), start.rot @ rot_z(a0[:, 0]))
        target = base.inverse() @ start
        if ik is not None:
            # the wrap nearest q_ref: a free base's q_s may be a turn off the wrap nearest 0
            q, ok = ik.solve(target, ik.branch_of(q_ref), q_ref)
        else:
            q, ok = solve_newton_batch(self.chain, target, q_ref)
            q = wrap_into(q, q_ref, robot.lower, robot.upper)
        rows = np.flatnonzero(ok & robot.within_limits(q))
        if rows.size:
            out[rows] = (
                score(q[rows], base[rows]) if a0 is None else score(q[rows], base[rows], a0[rows])
            )
            self.evaluations += rows.size
        rows = rows[out[rows] > 0.0]
        for k, (problem, score) in enumerate(zip(self.others, follow, strict=True), start=1):
            if not rows.size:
                break
            ak = None if rel is None or rel[k] is None else rel[k][rows]
            c = start_candidates(problem, base[rows], np.arange(rows.size), self.chain, ak)
            best = np.zeros(rows.size)
            if len(c.owner):
                f = score(c.q_start, c.base) if c.axis is None else score(c.q_start, c.base, c.axis)
                np.maximum.at(best, c.owner, f)
                self.evaluations += len(c.owner)
            out[rows] = np.minimum(out[rows], best)
            rows = rows[best > 0.0]
        return out

    def ball(
        self,
        base: Pose,
        q_ref: np.ndarray,
        d: np.ndarray,
        scales: np.ndarray,
        axis: Axes | None = None,
    ) -> np.ndarray:
        """Fitness (M, S) of M placements (base (M,), q_ref (M, n), free tool axes ``axis``
        per path (M, K) absolute [rad] or None) at normalized shifts d (S, k), the path
        offset in the last :attr:`path_dims` coordinates."""
        d = np.atleast_2d(d)
        nb = d.shape[1] - self.path_dims
        q_ref = np.atleast_2d(q_ref)
        m = len(q_ref)
        single = np.asarray(base.pos).ndim == 1
        poses = shift_poses(base, d[:, :nb], scales[:nb])
        offsets = None
        if self.path_dims:
            offsets = np.tile(d[:, nb:] * scales[nb:], (m, 1))
        if axis is not None:  # each placement's rotation for each of its shifts
            axis = tuple(
                None if a is None else np.repeat(_knots(a, m), len(d), axis=0) for a in axis
            )
        f = self(poses, np.repeat(q_ref, len(d), axis=0), offsets, axis)
        return f.reshape(1 if single else m, len(d))

    def shifted(
        self,
        base: Pose,
        q_ref: np.ndarray,
        d: np.ndarray,
        scales: np.ndarray,
        axis: Axes | None = None,
    ):
        """Fitness (S,) of one placement (base, q_ref (n,), its free tool axes ``axis``:
        per path the knot values (K,) [rad] as ``Stored.axis_offset``, or None) at
        normalized shifts d (S, k)."""
        return self.ball(base, np.asarray(q_ref)[None], d, scales, axis)[0]


def _knots(a: Any, m: int) -> np.ndarray:
    """Knot values as (m, K) rows (one row (K,) repeated)."""
    a = np.asarray(a, dtype=float)
    return np.broadcast_to(a.reshape(1, -1), (m, a.size)) if a.ndim < 2 else a


def _rows(
    rel: tuple[np.ndarray | None, ...] | None, rows: np.ndarray
) -> tuple[np.ndarray | None, ...] | None:
    return None if rel is None else tuple(None if a is None else a[rows] for a in rel)


def worst_within(
    scorer: ShiftScorer,
    base: Pose,
    q_ref: np.ndarray,
    scales: np.ndarray,
    *,
    seed: int = 0,
    surface: int = 48,
    interior: int = 16,
    rounds: int = 6,
    keep: int = 4,
    proposals: int = 8,
    axis: Axes | None = None,
) -> tuple[float, np.ndarray]:
    """The worst fitness over the ball of semi-axes ``scales`` around one placement.

    Adversarial: the axis extremes, ``surface`` seeded directions and ``interior`` seeded
    inner points, then ``rounds`` rounds of a local random search from the ``keep`` worst
    (``proposals`` Gaussian steps each, shrinking by 0.6 a round, projected into the
    ball, each block on its own with a part tolerance). Stops at the first shift that
    fails a check.

    Args:
        scorer: The run's scorer.
        base: The placement's base pose.
        q_ref: Its start configuration (n,) [rad] (its branch is kept).
        scales: Semi-axes of the ball (k,) [m, rad] (:meth:`RobustTolerance.scales`).
        seed: Seed of the directions and the local search.
        axis: Its free tool axes (per path, knot values [rad] as ``Stored.axis_offset``),
            or None (the scorer's paths as they are).

    Returns:
        (worst fitness, 0 when some shift fails; its normalized shift (k,)).
    """
    k = len(scales)
    rng = np.random.default_rng([seed, 0xAD5])
    d = ball_points(k, surface, interior, seed, scorer.path_dims)
    f = scorer.shifted(base, q_ref, d, scales, axis)
    step = 0.5
    for _ in range(rounds):
        if f.min() <= 0.0:
            break
        worst = d[np.argsort(f)[:keep]]
        trial = np.repeat(worst, proposals, axis=0)
        trial = trial + step * rng.standard_normal(trial.shape)
        trial = project(trial, scorer.path_dims)
        ft = scorer.shifted(base, q_ref, trial, scales, axis)
        d, f = np.vstack([d, trial]), np.concatenate([f, ft])
        step *= 0.6
    i = int(np.argmin(f))
    return float(f[i]), d[i]


def survivable_scale(
    scorer: ShiftScorer,
    base: Pose,
    q_ref: np.ndarray,
    scales: np.ndarray,
    *,
    seed: int = 0,
    at_one: float | None = None,
    bisections: int = BISECTIONS,
    budget: dict[str, int] | None = None,
    axis: Axes | None = None,
) -> float:
    """The largest multiple s of the ball (up to :data:`MAX_SCALE`) within which every
    check passes: doubling from 1 (or halving, down to :data:`MIN_SCALE`, when the unit
    ball fails), then bisection on s, :func:`worst_within` at each radius.

    Args:
        scorer: The run's scorer.
        base: The placement's base pose.
        q_ref: Its start configuration (n,) [rad].
        scales: Semi-axes of the unit ball (k,) [m, rad].
        seed: Seed of the adversarial searches.
        at_one: The worst fitness within the unit ball when known (saves a search).
        bisections: Bisection steps (each halves the bracket).
        budget: The adversary of every radius but the unit one (default
            :data:`BISECTION_BUDGET`).
        axis: Its free tool axes (:func:`worst_within`).

    Returns:
        s >= 0; 0 when the nominal placement itself fails.
    """
    if scorer.shifted(base, q_ref, np.zeros((1, len(scales))), scales, axis)[0] <= 0.0:
        return 0.0
    light = BISECTION_BUDGET if budget is None else budget

    def holds(s: float) -> bool:  # a lighter adversary than at the tolerance itself
        worst = worst_within(scorer, base, q_ref, s * scales, seed=seed, axis=axis, **light)
        return worst[0] > 0.0

    one = at_one
    if one is None:
        one = worst_within(scorer, base, q_ref, scales, seed=seed, axis=axis)[0]
    lo, hi = (1.0, None) if one > 0.0 else (0.0, 1.0)
    while lo == 0.0 and hi > MIN_SCALE:  # a fragile placement: halve down to the floor
        if holds(0.5 * hi):
            lo = 0.5 * hi
        else:
            hi *= 0.5
    if lo == 0.0:
        return 0.0
    while hi is None:  # grow by doubling to the cap
        if lo >= MAX_SCALE:
            return MAX_SCALE
        s = min(2.0 * lo, MAX_SCALE)
        if holds(s):
            lo = s
        else:
            hi = s
    for _ in range(bisections):
        mid = 0.5 * (lo + hi)
        if holds(mid):
            lo = mid
        else:
            hi = mid
    return lo


@dataclass(frozen=True)
class Robustness:
    """How much installation error a placement survives (the result's ``robustness``).

    Attributes:
        kind: 'planar' (x, y in the mount plane, yaw about its normal) or 'full'.
        tolerance: The tolerance the worst value is taken over.
        scale: The survivable multiple of that tolerance (up to :data:`MAX_SCALE`).
        worst_ammvr_within: Worst fitness (Eq. 25) within the tolerance; 0 when some
            installation inside it fails a check.
        worst_shift: That worst error, [dx, dy(, dz)] [mm] and angles [deg] (then the
            path offset [dx, dy, dz] [mm], with a part tolerance).
        nominal_ammvr: The placement's own AMMVR.
        robust_search: Whether the search maximized the worst value (``optimizer.robust``).
        nominal_optimum: The best nominal AMMVR the search found (robust search only).
        evaluations: Shifted candidates scored for this assessment.
        runner_ups: The margins of the search's runner-ups (:func:`margins`), best first,
            so the user can trade AMMVR for margin.
    """

    kind: str
    tolerance: RobustTolerance
    scale: float
    worst_ammvr_within: float
    worst_shift: np.ndarray
    nominal_ammvr: float
    robust_search: bool = False
    nominal_optimum: float | None = None
    evaluations: int = 0
    runner_ups: tuple[Margin, ...] = ()

    @property
    def path_mm(self) -> float:
        """Survivable part (path offset) error [mm]; 0 without a part tolerance."""
        return self.scale * self.tolerance.path_tolerance_mm

    @property
    def position_mm(self) -> float:
        """Survivable position error [mm] (with :attr:`yaw_deg`, one ellipsoid)."""
        return self.scale * self.tolerance.position_mm

    @property
    def yaw_deg(self) -> float:
        """Survivable angle error [deg]."""
        return self.scale * self.tolerance.yaw_deg

    @property
    def survives(self) -> bool:
        """Whether every installation within the tolerance passes every check."""
        return self.worst_ammvr_within > 0.0

    @property
    def price_pct(self) -> float | None:
        """AMMVR given up for robustness, % of the nominal optimum (robust search only)."""
        if not self.nominal_optimum:
            return None
        return 100.0 * (1.0 - self.nominal_ammvr / self.nominal_optimum)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (lengths in mm, angles in deg)."""
        return {
            "kind": self.kind,
            "tolerance": self.tolerance.to_dict(),
            "position_mm": self.position_mm,
            "yaw_deg": self.yaw_deg,
            "scale": self.scale,
            "max_scale": MAX_SCALE,
            "survives_tolerance": self.survives,
            "worst_ammvr_within": self.worst_ammvr_within,
            "worst_shift": self.worst_shift.tolist(),
            "nominal_ammvr": self.nominal_ammvr,
            "robust_search": self.robust_search,
            "nominal_optimum": self.nominal_optimum,
            "price_pct": self.price_pct,
            "evaluations": self.evaluations,
            "path_mm": self.path_mm,
            "runner_ups": [m.to_dict() for m in self.runner_ups],
        }

    def summary(self) -> str:
        """One line: the survivable error and the worst AMMVR within the tolerance."""
        t = self.tolerance
        cap = ">= " if self.scale >= MAX_SCALE else ""
        pos, yaw = self.position_mm, self.yaw_deg
        if self.scale == 0.0:  # below the resolution
            cap, pos, yaw = "< ", MIN_SCALE * t.position_mm, MIN_SCALE * t.yaw_deg
        angle = "yaw" if self.kind == "planar" else "angle"
        part, within = "", f"{t.position_mm:g} mm / {t.yaw_deg:g} deg"
        if t.path_tolerance_mm > 0.0:
            path = MIN_SCALE * t.path_tolerance_mm if self.scale == 0.0 else self.path_mm
            part = f" and {cap}{path:.2f} mm of part offset"
            within += f" / {t.path_tolerance_mm:g} mm part"
        return (
            f"survives {cap}{pos:.2f} mm / {cap}{yaw:.3f} deg {angle} "
            f"of base error{part}; worst AMMVR within {within}: "
            f"{self.worst_ammvr_within:.4f}"
            + ("" if self.survives else " (some installation inside fails a check)")
        )

    def summary_lines(self) -> list[str]:
        """The summary's lines: the survivable error, and for a robust search the
        answer's nominal AMMVR beside the nominal optimum (the price of robustness)."""
        lines = [f"robustness  {self.summary()}"]
        if self.robust_search and self.nominal_optimum is not None:
            lines.append(
                f"price       nominal AMMVR {self.nominal_ammvr:.6f} of the robust answer, "
                f"nominal optimum {self.nominal_optimum:.6f}: {self.price_pct:.2f} % for "
                "robustness (optimizer.robust: none for the nominal search)"
            )
        if self.runner_ups:
            lines.append("margins     of the other basins (AMMVR, survivable error, worst within):")
            lines.extend(f"            {m.summary()}" for m in self.runner_ups)
        return lines


@dataclass(frozen=True)
class Margin:
    """The installation margin of one placement, by a lighter adversary (:func:`margins`).

    Attributes:
        pos: Base position [m].
        nominal_ammvr: Its AMMVR.
        scale: Survivable multiple of the tolerance.
        worst_ammvr_within: Worst fitness within the tolerance (0: some shift fails).
        tolerance: The tolerance.
    """

    pos: np.ndarray
    nominal_ammvr: float
    scale: float
    worst_ammvr_within: float
    tolerance: RobustTolerance

    def to_dict(self) -> dict[str, Any]:
        t = self.tolerance
        return {
            "pos": np.asarray(self.pos).tolist(),
            "nominal_ammvr": self.nominal_ammvr,
            "scale": self.scale,
            "position_mm": self.scale * t.position_mm,
            "yaw_deg": self.scale * t.yaw_deg,
            "path_mm": self.scale * t.path_tolerance_mm,
            "worst_ammvr_within": self.worst_ammvr_within,
        }

    def summary(self) -> str:
        p = ", ".join(f"{v:.4f}" for v in self.pos)
        cap = ">= " if self.scale >= MAX_SCALE else ("< " if self.scale == 0.0 else "")
        mm = (MIN_SCALE if self.scale == 0.0 else self.scale) * self.tolerance.position_mm
        return (
            f"AMMVR {self.nominal_ammvr:.6f}  survives {cap}{mm:.2f} mm  "
            f"worst {self.worst_ammvr_within:.4f}  base pos [{p}] m"
        )


def margin_of(
    scorer: ShiftScorer,
    base: Pose,
    q_start: np.ndarray,
    kind: str,
    tolerance: RobustTolerance,
    seed: int = 0,
    axis: Axes | None = None,
) -> Margin:
    """The margin of one placement: the worst fitness within the tolerance by the same
    adversary as the answer's (:func:`worst_within`'s defaults: a runner-up that only a
    strong adversary breaks is not shown as surviving), then the survivable error by the
    lighter adversary of the bisection (:data:`BISECTION_BUDGET`) in 2 bisection steps
    (to 1/4 of its bracket instead of 1/16): a runner-up's figure, about half the cost of
    :func:`assess`. ``axis``: its free tool axes (:func:`worst_within`)."""
    scales = tolerance.scales(kind)
    q = np.asarray(q_start, dtype=float)
    nominal = float(scorer.shifted(base, q, np.zeros((1, len(scales))), scales, axis)[0])
    worst = worst_within(scorer, base, q, scales, seed=seed, axis=axis)[0]
    worst = min(worst, nominal)
    scale = survivable_scale(
        scorer, base, q, scales, seed=seed, at_one=worst, bisections=2, axis=axis
    )
    return Margin(np.asarray(base.pos, dtype=float), nominal, scale, worst, tolerance)


def margins(
    scorer: ShiftScorer, candidates: Any, kind: str, tolerance: RobustTolerance, seed: int = 0
) -> tuple[Margin, ...]:
    """:func:`margin_of` for each feasible search candidate (a
    :class:`~placement.search.result.Candidate`: its evaluation's base and start, and its
    free tool axes, ``stored.axis_offset``)."""
    out = []
    for c in candidates:
        ev = c.evaluation
        if ev.feasible:
            base = Pose.from_quat(ev.base_pos, ev.base_quat)
            axis = getattr(getattr(c, "stored", None), "axis_offset", None)
            out.append(margin_of(scorer, base, ev.q_start, kind, tolerance, seed, axis))
    return tuple(out)


def kind_of(mode: str) -> str:
    """The error kind of a base mode: 'planar' for 'floor', 'full' for 'free'."""
    return "planar" if mode == "floor" else "full"


def assess(
    problem: Problem,
    base: Pose,
    q_start: np.ndarray,
    kind: str,
    tolerance: RobustTolerance = DEFAULT,
    *,
    scorer: ShiftScorer | None = None,
    seed: int = 0,
    axis: Axes | None = None,
) -> Robustness:
    """The survivable tolerance and the worst AMMVR within ``tolerance`` of a placement.

    Args:
        problem: The problem.
        base: The placement's base pose.
        q_start: Its start configuration [rad] (its IK branch is kept under the errors).
        kind: 'planar' or 'full' (:func:`kind_of`).
        tolerance: The ball the worst value is taken over.
        scorer: The run's scorer (default: one with a batched fitness of its own).
        seed: Seed of the adversarial searches.
        axis: The placement's free tool axes (per path, knot values [rad] as
            ``Stored.axis_offset``), or None (the problem's own rotations).

    Returns:
        The assessment (``robust_search`` False; the search sets it).
    """
    if kind not in KINDS:
        raise ArgumentError(f"kind: unknown {kind!r}; fix: use one of {KINDS}")
    if scorer is None:
        scorer = ShiftScorer(problem, path_dims=tolerance.path_dims)
    if scorer.path_dims != tolerance.path_dims:
        raise ArgumentError(
            f"scorer: takes {scorer.path_dims} path coordinates, the tolerance "
            f"{tolerance.path_dims}; fix: build it with path_dims=tolerance.path_dims"
        )
    start = scorer.evaluations
    scales = tolerance.scales(kind)
    q = np.asarray(q_start, dtype=float)
    nominal = float(scorer.shifted(base, q, np.zeros((1, len(scales))), scales, axis)[0])
    worst, d = worst_within(scorer, base, q, scales, seed=seed, axis=axis)
    scale = survivable_scale(scorer, base, q, scales, seed=seed, at_one=worst, axis=axis)
    shift = d * scales
    npos, nb = (2, 3) if kind == "planar" else (3, 6)
    shown = np.concatenate(
        [shift[:npos] * 1e3, np.degrees(shift[npos:nb]), shift[nb:] * 1e3]
    )  # the path offset [mm] last, with a part tolerance
    return Robustness(
        kind, tolerance, scale, worst, shown, nominal, evaluations=scorer.evaluations - start
    )


def worst_ammvr_within(
    problem: Problem, evaluation: Any, kind: str, tolerance: RobustTolerance, seed: int = 0
) -> float:
    """The adversarial worst fitness within ``tolerance`` of an evaluated placement (an
    :class:`~placement.fitness.evaluation.Evaluation`; 0 when infeasible): what the
    write-back compares a robust search's answer with the stored placement by."""
    if not evaluation.feasible:
        return 0.0
    base = Pose.from_quat(evaluation.base_pos, evaluation.base_quat)
    scorer = ShiftScorer(problem, path_dims=tolerance.path_dims)
    return worst_within(scorer, base, evaluation.q_start, tolerance.scales(kind), seed=seed)[0]
