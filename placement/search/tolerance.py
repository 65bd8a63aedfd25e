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
is an ellipsoid whose position and angle semi-axes are 5 mm and 0.5 deg. The start
configuration at a shifted base is the IK at X_d(0) on the placement's branch (the
installed robot runs the program it was given); paths 2.. of a multi-path scene take
their best branch from the shifted base, as the search scores them. The region of the
floor mode and the free mode's base constraints are design limits of the nominal pose,
not checked for the shifted ones (the installed robot stands where it stands).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import numpy as np

from placement.errors import ArgumentError
from placement.fitness.evaluators import PopulationFitness
from placement.fitness.problem import Placement, Problem
from placement.geometry.pose import Pose
from placement.geometry.rotations import rot_z, so3_exp
from placement.robot.ik import solve_newton_batch, wrap_into
from placement.robot.kinematics import ChainKinematics
from placement.search.base_modes import start_candidates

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
    """

    position_mm: float = 5.0
    yaw_deg: float = 0.5

    def scales(self, kind: str) -> np.ndarray:
        """Per-coordinate semi-axes of the ball: [m] for positions, [rad] for angles."""
        p, a = self.position_mm * 1e-3, np.radians(self.yaw_deg)
        return np.array([p, p, a]) if kind == "planar" else np.array([p, p, p, a, a, a])

    def to_dict(self) -> dict[str, float]:
        return {"position_mm": self.position_mm, "yaw_deg": self.yaw_deg}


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


def ball_points(k: int, surface: int, interior: int, seed: int) -> np.ndarray:
    """Normalized shifts in the unit ball: the 2k axis extremes, ``surface`` seeded
    directions on the sphere and ``interior`` seeded points inside (uniform in volume)."""
    rng = np.random.default_rng([seed, 0x70B])
    axes = np.vstack([np.eye(k), -np.eye(k)])
    s = rng.standard_normal((surface, k))
    s /= np.linalg.norm(s, axis=1, keepdims=True)
    v = rng.standard_normal((interior, k))
    v *= (rng.uniform(size=(interior, 1)) ** (1.0 / k)) / np.linalg.norm(v, axis=1, keepdims=True)
    return np.vstack([axes, s, v])


class ShiftScorer:
    """The fitness (Eq. 25) of a placement's branch at given base poses.

    Path 1 starts at the IK of X_d(0) on the branch of its reference start configuration
    (closed form), or by damped Newton from it (``ik: newton``: the branch by continuity);
    paths 2.. of a multi-path scene take their best branch. One scorer per run: it
    reuses the run's :class:`PopulationFitness` (its memo and collision checker).

    Args:
        problem: The problem.
        score: The run's population fitness of the problem (default: a batched one).

    Attributes:
        evaluations: Shifted candidates scored.
    """

    def __init__(self, problem: Problem, score: PopulationFitness | None = None) -> None:
        self.problem = problem
        self.score = score if score is not None else PopulationFitness(problem)
        self.chain = ChainKinematics(problem.robot)
        # The other paths on any branch, as the search scores them (base_modes.BaseMode).
        self.others = tuple(
            dataclasses.replace(p, placement=Placement()) for p in problem.other_paths
        )
        self.follow = [PopulationFitness(p, self.score.kind) for p in self.others]
        pos, quat = problem.path.pose(0.0)
        self.start = Pose.from_quat(pos, quat)
        self.evaluations = 0

    def __call__(self, base: Pose, q_ref: np.ndarray) -> np.ndarray:
        """Fitness (M,) at base poses (M,), path 1 on the branch of q_ref (M, n) [rad]."""
        robot, ik = self.problem.robot, self.problem.closed_form
        q_ref = np.atleast_2d(q_ref)
        m = len(q_ref)
        out = np.zeros(m)
        if m == 0:
            return out
        target = base.inverse() @ self.start
        if ik is not None:
            # the wrap nearest q_ref: a free base's q_s may be a turn off the wrap nearest 0
            q, ok = ik.solve(target, ik.branch_of(q_ref), q_ref)
        else:
            q, ok = solve_newton_batch(self.chain, target, q_ref)
            q = wrap_into(q, q_ref, robot.lower, robot.upper)
        rows = np.flatnonzero(ok & robot.within_limits(q))
        if rows.size:
            out[rows] = self.score(q[rows], base[rows])
            self.evaluations += rows.size
        rows = rows[out[rows] > 0.0]
        for problem, score in zip(self.others, self.follow, strict=True):
            if not rows.size:
                break
            c = start_candidates(problem, base[rows], np.arange(rows.size), self.chain)
            best = np.zeros(rows.size)
            if len(c.owner):
                np.maximum.at(best, c.owner, score(c.q_start, c.base))
                self.evaluations += len(c.owner)
            out[rows] = np.minimum(out[rows], best)
            rows = rows[best > 0.0]
        return out

    def shifted(self, base: Pose, q_ref: np.ndarray, d: np.ndarray, scales: np.ndarray):
        """Fitness (S,) of one placement (base, q_ref (n,)) at normalized shifts d (S, k)."""
        poses = shift_poses(base, d, scales)
        return self(poses, np.broadcast_to(q_ref, (len(d), len(q_ref))))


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
) -> tuple[float, np.ndarray]:
    """The worst fitness over the ball of semi-axes ``scales`` around one placement.

    Adversarial: the axis extremes, ``surface`` seeded directions and ``interior`` seeded
    inner points, then ``rounds`` rounds of a local random search from the ``keep`` worst
    (``proposals`` Gaussian steps each, shrinking by 0.6 a round, projected into the
    ball). Stops at the first shift that fails a check.

    Args:
        scorer: The run's scorer.
        base: The placement's base pose.
        q_ref: Its start configuration (n,) [rad] (its branch is kept).
        scales: Semi-axes of the ball (k,) [m, rad] (:meth:`RobustTolerance.scales`).
        seed: Seed of the directions and the local search.

    Returns:
        (worst fitness, 0 when some shift fails; its normalized shift (k,)).
    """
    k = len(scales)
    rng = np.random.default_rng([seed, 0xAD5])
    d = ball_points(k, surface, interior, seed)
    f = scorer.shifted(base, q_ref, d, scales)
    step = 0.5
    for _ in range(rounds):
        if f.min() <= 0.0:
            break
        worst = d[np.argsort(f)[:keep]]
        trial = np.repeat(worst, proposals, axis=0)
        trial = trial + step * rng.standard_normal(trial.shape)
        trial /= np.maximum(1.0, np.linalg.norm(trial, axis=1, keepdims=True))
        ft = scorer.shifted(base, q_ref, trial, scales)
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

    Returns:
        s >= 0; 0 when the nominal placement itself fails.
    """
    if scorer.shifted(base, q_ref, np.zeros((1, len(scales))), scales)[0] <= 0.0:
        return 0.0

    def holds(s: float) -> bool:  # a lighter adversary than at the tolerance itself
        worst = worst_within(scorer, base, q_ref, s * scales, seed=seed, **BISECTION_BUDGET)
        return worst[0] > 0.0

    one = at_one if at_one is not None else worst_within(scorer, base, q_ref, scales, seed=seed)[0]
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
    for _ in range(BISECTIONS):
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
        worst_shift: That worst error, [dx, dy(, dz)] [mm] and angles [deg].
        nominal_ammvr: The placement's own AMMVR.
        robust_search: Whether the search maximized the worst value (``optimizer.robust``).
        nominal_optimum: The best nominal AMMVR the search found (robust search only).
        evaluations: Shifted candidates scored for this assessment.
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
        }

    def summary(self) -> str:
        """One line: the survivable error and the worst AMMVR within the tolerance."""
        t = self.tolerance
        cap = ">= " if self.scale >= MAX_SCALE else ""
        pos, yaw = self.position_mm, self.yaw_deg
        if self.scale == 0.0:  # below the resolution
            cap, pos, yaw = "< ", MIN_SCALE * t.position_mm, MIN_SCALE * t.yaw_deg
        angle = "yaw" if self.kind == "planar" else "angle"
        return (
            f"survives {cap}{pos:.2f} mm / {cap}{yaw:.3f} deg {angle} "
            f"of base error; worst AMMVR within {t.position_mm:g} mm / {t.yaw_deg:g} deg: "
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
        return lines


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

    Returns:
        The assessment (``robust_search`` False; the search sets it).
    """
    if kind not in KINDS:
        raise ArgumentError(f"kind: unknown {kind!r}; fix: use one of {KINDS}")
    scorer = scorer if scorer is not None else ShiftScorer(problem)
    start = scorer.evaluations
    scales = tolerance.scales(kind)
    q = np.asarray(q_start, dtype=float)
    nominal = float(scorer.shifted(base, q, np.zeros((1, len(scales))), scales)[0])
    worst, d = worst_within(scorer, base, q, scales, seed=seed)
    scale = survivable_scale(scorer, base, q, scales, seed=seed, at_one=worst)
    shift = d * scales
    npos = 2 if kind == "planar" else 3
    shown = np.concatenate([shift[:npos] * 1e3, np.degrees(shift[npos:])])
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
    scorer = ShiftScorer(problem)
    return worst_within(scorer, base, evaluation.q_start, tolerance.scales(kind), seed=seed)[0]
