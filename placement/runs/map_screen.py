"""The lazy collision screen of a placement map: a batch of floor bases (cells x yaws)
scored on every path, collision-blind first and with collisions only for the candidates
that can set a cell's value, and each infeasible cell's reason (:class:`FailureRecords`).

The values and verdicts are those of scoring every candidate with collisions
(:func:`score_batch`; ``tests/test_map.py`` checks it against the full screen).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from placement.fitness.approximation import CHECKS
from placement.fitness.batched import BatchedEvaluator
from placement.fitness.problem import Problem
from placement.geometry.pose import Pose
from placement.robot.ik import solve_newton_batch
from placement.robot.kinematics import ChainKinematics
from placement.runs.map_result import FEASIBLE, REASONS
from placement.search.base_modes import start_candidates

START_UNREACHABLE, START_LIMIT, ALONG_PATH, COLLIDED = range(4)
"""How far a failing candidate got, in order: no branch reaches the path start, a branch
reaches it outside the joint ranges, a check failed at some s along the path, the whole
path was approximated and the motion collides."""


class FailureRecords:
    """The failures of a batch, to name each infeasible cell's reason (the module's rule).

    A record is (cell, path index, stage, s, reason code); the furthest record of a cell
    is the one of the latest path, then the latest stage (:data:`COLLIDED` ...), then the
    largest s (NaN, a failure tied to no point, as 0); the first among ties.

    Args:
        span: More than the longest path [m] (separates the paths and stages).
    """

    def __init__(self, span: float) -> None:
        self.span = float(span)
        self._cell: list[np.ndarray] = []
        self._key: list[np.ndarray] = []
        self._reason: list[np.ndarray] = []
        self._path: list[np.ndarray] = []

    def add(self, cell, path: int, stage, s, reason) -> None:
        """Adds records (arrays of one length, or scalars broadcast to ``cell``'s)."""
        cell = np.atleast_1d(np.asarray(cell, dtype=int))
        shape = cell.shape
        s = np.nan_to_num(np.broadcast_to(np.asarray(s, float), shape), nan=0.0)
        stage = np.broadcast_to(np.asarray(stage, float), shape)
        self._cell.append(cell)
        self._key.append((path * 4.0 + stage) * self.span + s)
        self._reason.append(np.broadcast_to(np.asarray(reason, int), shape))
        self._path.append(np.full(shape, path))

    def pick(self, cells: int) -> tuple[np.ndarray, np.ndarray]:
        """Reason code and path index of each cell's furthest record, -1 where none."""
        if not self._cell:
            return np.full(cells, -1), np.full(cells, -1)
        cell = np.concatenate(self._cell)
        top = _first_max(cell, np.concatenate(self._key), cells)
        reason, path = np.full(cells, -1), np.full(cells, -1)
        has = top >= 0
        reason[has] = np.concatenate(self._reason)[top[has]]
        path[has] = np.concatenate(self._path)[top[has]]
        return reason, path


def _start_codes(problem: Problem, base: Pose, chain: ChainKinematics) -> np.ndarray:
    """For bases with no candidate: 'joint_limit' where IK reaches the path start X_d(0)
    (on some branch) outside the joint ranges, else 'unreachable' (codes (P,))."""
    pos, quat = problem.path.pose(0.0)
    target = base.inverse() @ Pose.from_quat(pos, quat)
    ik = problem.closed_form
    if ik is None:
        home = problem.robot.keyframe("home")
        _, reached = solve_newton_batch(
            chain, target, np.broadcast_to(home, (len(base.pos), len(home)))
        )
    else:
        p, nb = len(base.pos), len(ik.branches)
        poses = Pose(
            np.broadcast_to(target.pos[:, None], (p, nb, 3)),
            np.broadcast_to(target.rot[:, None], (p, nb, 3, 3)),
        )
        _, ok = ik.solve(poses, np.broadcast_to(np.arange(nb), (p, nb)))
        reached = ok.any(axis=1)
    return np.where(reached, REASONS.index("joint_limit"), REASONS.index("unreachable"))


@dataclass
class _Batch:
    """The outcome of one batch of cells: per cell the best value, its pose and path-1
    branch, or the reason (and the path it concerns); candidates scored, and how many of
    them were screened for collisions."""

    value: np.ndarray
    pose: np.ndarray
    branch: np.ndarray
    reason: np.ndarray
    path: np.ndarray
    candidates: int
    screened: int
    axis: np.ndarray | None = None  # per cell and path, the best's first knot [rad] (rel.)


UNKNOWN, CLEAR, DEAD = range(3)
"""A candidate's collision status: feasible collision-blind and not screened yet; feasible
(screened, or no collisions checked); infeasible."""
FULL_SCREEN_ROUND = 12
"""From this round of the lazy screen on, a cell still unresolved has all its candidates
screened at once; before, round r screens the heads of its best pose and its 2^r - 1 best
unknown candidates (a cell whose best candidates keep colliding gets more each round)."""


@dataclass
class _PathCandidates:
    """The candidates of one path in a batch, scored collision-blind."""

    owner: np.ndarray  # the pose
    q: np.ndarray
    base: Pose
    value: np.ndarray  # blind AMMVR, -inf where infeasible
    status: np.ndarray
    s_hit: np.ndarray  # where a screened candidate collides [m]
    axis: np.ndarray | None = None  # the free tool axis's rotation (relative), (M, K) [rad]


class PathScorer:
    """One path: its problem, the collision-blind evaluator, and the full one (None when
    the path checks no collisions)."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        aware = problem.collision_checked
        blind = dataclasses.replace(problem, collisions=None) if aware else problem
        self.blind = BatchedEvaluator(blind)
        self.aware = BatchedEvaluator(problem) if aware else None


def _blind(
    paths: Sequence[PathScorer],
    bases: Pose,
    chain: ChainKinematics,
    records: list[tuple],
    axes: Sequence[np.ndarray | None] | None = None,
) -> tuple[list[_PathCandidates], int]:
    """Each path's candidates, from the poses that passed the paths before it, scored
    collision-blind; the failures go to ``records`` (pose, path, stage, s, reason). Also
    the count of candidates. A path with a free tool axis (``axes[i]``: its rotations
    (A, K) [rad], relative to the path's own law) has every branch at every rotation, as
    it has every branch: the pose's best is taken over both."""
    npose = len(bases.pos)
    alive = np.ones(npose, bool)
    per_path: list[_PathCandidates] = []
    total = 0
    for i, scorer in enumerate(paths):
        rows = np.flatnonzero(alive)
        turns = None if axes is None else axes[i]
        if turns is None:
            c = start_candidates(scorer.problem, bases[rows], rows, chain)
        else:
            rep = np.repeat(rows, len(turns))
            axis = np.tile(turns, (len(rows), 1))
            c = start_candidates(scorer.problem, bases[rep], rep, chain, axis)
        total += len(c.owner)
        started = np.zeros(npose, bool)
        started[c.owner] = True
        lost = rows[~started[rows]]
        if lost.size:
            codes = _start_codes(scorer.problem, bases[lost], chain)
            stage = np.where(codes == REASONS.index("joint_limit"), START_LIMIT, START_UNREACHABLE)
            records.append((lost, i, stage, np.zeros(lost.size), codes))
        value = np.full(len(c.owner), -np.inf)
        status = np.full(len(c.owner), DEAD)
        if len(c.owner):
            r = scorer.blind.evaluate(c.q_start, c.base, c.axis)
            value[r.feasible] = r.fitness[r.feasible]
            status[r.feasible] = UNKNOWN if scorer.aware is not None else CLEAR
            bad = np.flatnonzero(~r.feasible)
            stage = np.where(r.reason[bad] == CHECKS.index("collision"), COLLIDED, ALONG_PATH)
            records.append((c.owner[bad], i, stage, r.s_fail[bad], r.reason[bad]))
        s_hit = np.full(len(value), np.nan)
        pc = _PathCandidates(c.owner, c.q_start, c.base, value, status, s_hit, c.axis)
        per_path.append(pc)
        best = np.full(npose, -np.inf)
        np.maximum.at(best, pc.owner, pc.value)
        alive &= best > -np.inf
    return per_path, total


class _LazyScreen:
    """The collision screen of one batch: which candidates to score with collisions, round
    by round, until every cell's best pose has only clear candidates at its head.

    Args:
        paths: The paths' scorers.
        per_path: Their candidates, scored collision-blind (statuses updated here).
        cell_of: The cell of each pose (npose,).
        ncell: The cells of the batch.
    """

    def __init__(
        self,
        paths: Sequence[PathScorer],
        per_path: list[_PathCandidates],
        cell_of: np.ndarray,
        ncell: int,
    ) -> None:
        self.paths, self.per_path = paths, per_path
        self.cell_of, self.ncell, self.npose = cell_of, ncell, len(cell_of)
        self.screened = 0

    def bounds(self) -> tuple[np.ndarray, list[np.ndarray]]:
        """Per pose the bound (-inf: dead) and, per path, its top live candidate (-1)."""
        bound = np.full(self.npose, np.inf)
        tops = []
        for pc in self.per_path:
            live = np.where(pc.status != DEAD, pc.value, -np.inf)
            top = _first_max(pc.owner, live, self.npose)
            b = np.full(self.npose, -np.inf)
            b[top >= 0] = live[top[top >= 0]]
            bound = np.minimum(bound, b)
            tops.append(top)
        if not self.per_path:
            bound[:] = -np.inf
        return bound, tops

    def screen(self, path: int, idx: np.ndarray) -> None:
        """Scores the unknown candidates ``idx`` of ``path`` with collisions."""
        pc = self.per_path[path]
        idx = idx[pc.status[idx] == UNKNOWN]
        if not idx.size:
            return
        axis = None if pc.axis is None else pc.axis[idx]
        r = self.paths[path].aware.evaluate(pc.q[idx], pc.base[idx], axis)
        self.screened += len(idx)
        pc.status[idx] = np.where(r.feasible, CLEAR, DEAD)
        pc.s_hit[idx] = r.s_fail

    def _round(self, unresolved: np.ndarray, heads: list[np.ndarray], rounds: np.ndarray) -> None:
        """One round: the heads of each unresolved cell's best pose, and its 2^round - 1
        best unknown candidates (all of them from FULL_SCREEN_ROUND on)."""
        full = unresolved & (rounds >= FULL_SCREEN_ROUND)
        for i, pc in enumerate(self.per_path):
            cells = self.cell_of[pc.owner]
            idx = np.flatnonzero(unresolved[cells] & (pc.status == UNKNOWN))
            order = idx[np.lexsort((-pc.value[idx], cells[idx]))]
            g = cells[order]
            rank = np.arange(len(order)) - np.searchsorted(g, g, side="left")
            budget = np.where(full, len(pc.owner), 2**rounds - 1)[g]
            self.screen(i, np.union1d(heads[i], order[rank < budget]).astype(int))

    def run(self) -> tuple[np.ndarray, list[np.ndarray], np.ndarray]:
        """Screens until resolved; the bounds, the tops and each cell's best pose (-1)."""
        rounds = np.zeros(self.ncell, int)
        while True:
            bound, tops = self.bounds()
            top_pose = _first_max(self.cell_of, bound, self.ncell)
            open_cells = np.flatnonzero(top_pose >= 0)
            unresolved = np.zeros(self.ncell, bool)
            heads = []
            for i, pc in enumerate(self.per_path):
                head = tops[i][top_pose[open_cells]]  # >= 0: a finite bound has every path
                unknown = pc.status[head] == UNKNOWN
                unresolved[open_cells[unknown]] = True
                heads.append(head[unknown])
            if not unresolved.any():
                return bound, tops, top_pose
            self._round(unresolved, heads, rounds)
            rounds[unresolved] += 1

    def complete(self, good: np.ndarray) -> None:
        """Screens what is left of the cells left infeasible, so that their records (the
        reason of a later path) are complete."""
        if len(self.per_path) > 1 and (~good).any():
            for i, pc in enumerate(self.per_path):
                if self.paths[i].aware is not None:
                    left = ~good[self.cell_of[pc.owner]] & (pc.status == UNKNOWN)
                    self.screen(i, np.flatnonzero(left))


def _failures(
    per_path: list[_PathCandidates], records: list[tuple], cell_of: np.ndarray, span: float
) -> FailureRecords:
    """The collisions found, then the records of each path where the pose passed the paths
    before it (the full evaluation scores a path only from those), by cell."""
    npose = len(cell_of)
    for i, pc in enumerate(per_path):
        hit = np.flatnonzero(np.isfinite(pc.value) & (pc.status == DEAD))
        records.append((pc.owner[hit], i, COLLIDED, pc.s_hit[hit], CHECKS.index("collision")))
    passed = [np.ones(npose, bool)]
    for pc in per_path[:-1]:
        clear = np.zeros(npose, bool)
        clear[pc.owner[pc.status == CLEAR]] = True
        passed.append(passed[-1] & clear)
    fails = FailureRecords(span)
    for pose, i, stage, s, code in records:
        pose = np.asarray(pose, dtype=int)
        keep = passed[i][pose]
        shape = pose.shape
        stage, s = np.broadcast_to(stage, shape)[keep], np.broadcast_to(s, shape)[keep]
        fails.add(cell_of[pose[keep]], i, stage, s, np.broadcast_to(code, shape)[keep])
    return fails


def score_batch(
    paths: Sequence[PathScorer],
    bases: Pose,
    nyaw: int,
    chain: ChainKinematics,
    span: float,
    axes: Sequence[np.ndarray | None] | None = None,
) -> _Batch:
    """Scores the bases (cells x yaws, cell-major) on every path (each path from the bases
    that passed the paths before it: the smallest AMMVR over the paths, each on its best
    branch and, with a free tool axis, at its best of the rotations ``axes[i]`` (A, K)
    [rad], relative to the path's own law), collisions screened lazily.

    Every candidate is scored collision-blind first (a collision only removes candidates:
    a clear candidate's AMMVR is its blind one). Then, per cell, the pose with the highest
    blind bound (the smallest over the paths of the best branch not known to collide) has
    the branches that set its bound screened; when they are all clear, that pose is the
    cell's best, else the next round tries again with twice as many of the cell's best
    unknown candidates besides (see :data:`FULL_SCREEN_ROUND`). Values and verdicts are
    those of scoring every candidate with collisions; a cell left infeasible has every
    candidate screened, so that its reason is too.
    """
    npose = len(bases.pos)
    ncell = npose // nyaw
    cell_of = np.arange(npose) // nyaw
    records: list[tuple] = []  # (pose, path, stage, s, reason), filtered at the end
    per_path, total = _blind(paths, bases, chain, records, axes)
    lazy = _LazyScreen(paths, per_path, cell_of, ncell)
    bound, tops, top_pose = lazy.run()
    good = top_pose >= 0
    lazy.complete(good)
    fails = _failures(per_path, records, cell_of, span)
    out_value = np.full(ncell, np.nan)
    out_value[good] = bound[top_pose[good]]
    out_branch = np.full(ncell, -1)
    ik = paths[0].problem.closed_form
    if ik is not None and good.any():
        j = tops[0][top_pose[good]]
        out_branch[good] = ik.branch_of(per_path[0].q[j])
    reason, path = fails.pick(ncell)
    reason[good], path[good] = FEASIBLE, -1
    out_axis = None
    if axes is not None:  # each path's rotation at the cell's best pose
        out_axis = np.full((ncell, len(per_path)), np.nan)
        for i, pc in enumerate(per_path):
            if pc.axis is not None and good.any():
                out_axis[good, i] = pc.axis[tops[i][top_pose[good]], 0]
    return _Batch(out_value, top_pose, out_branch, reason, path, total, lazy.screened, out_axis)


def _first_max(group: np.ndarray, value: np.ndarray, groups: int) -> np.ndarray:
    """Per group, the index of its largest value (the first among ties; -inf values count
    as absent); -1 for a group with none."""
    out = np.full(groups, -1)
    keep = np.flatnonzero(value > -np.inf)
    if not keep.size:
        return out
    order = keep[np.lexsort((-value[keep], group[keep]))]
    g = group[order]
    first = np.ones(len(order), bool)
    first[1:] = g[1:] != g[:-1]
    out[g[first]] = order[first]
    return out
