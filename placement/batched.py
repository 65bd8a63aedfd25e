"""The batched fitness evaluator: all candidates of a population advance together.

Same algorithm and same verdicts as the serial reference (:mod:`placement.approximation`,
run by :func:`placement.evaluation.evaluate_at`), reorganized for throughput:

- kinematics of every candidate's configurations in one vectorized call
  (:class:`placement.kinematics.ChainKinematics`, held to ``mj_jacSite`` by the tests);
- the closed-form IK (:class:`placement.ik.Puma560IK`) vectorized over candidates;
- the bisection runs level by level over a queue of segments of all candidates, instead
  of depth first per candidate. The final node set of a feasible candidate does not
  depend on the order (a segment's split depends only on its two end nodes), and every
  node created belongs to the final set, so the AMMVR is the minimum MVR over the nodes
  created. A candidate is infeasible iff some check fails or its final node count would
  exceed the cap, the serial rule too;
- the path is evaluated once per distinct arc length (all candidates share the dyadic
  grid of s values bisection produces) and cached across generations.

Scenes with ``ik: newton`` fall back to the serial reference per candidate.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from placement.approximation import MIN_SEGMENT, march_schedule
from placement.ik import Puma560IK
from placement.kinematics import ChainKinematics
from placement.mvr import mvr
from placement.pose import Pose
from placement.rotations import mat_angle, quat_to_mat
from placement.scene import Scene


class PathCache:
    """Poses and dX/ds of the path at arc lengths seen before (world frame)."""

    def __init__(self, path, speed_law):
        self.path, self.law = path, speed_law
        self._index: dict[float, int] = {}
        self._pos = np.zeros((0, 3))
        self._rot = np.zeros((0, 3, 3))
        self._dx = np.zeros((0, 6))
        self._speed = np.zeros(0)

    def lookup(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """pos (M, 3), rot (M, 3, 3), dX/ds (M, 6), s_dot (M,) at s (M,)."""
        uniq, inverse = np.unique(s, return_inverse=True)
        missing = [u for u in uniq.tolist() if u not in self._index]
        if missing:
            m = np.array(missing)
            pos, quat = self.path.pose(m)
            start = len(self._index)
            self._pos = np.concatenate([self._pos, pos])
            self._rot = np.concatenate([self._rot, quat_to_mat(quat)])
            self._dx = np.concatenate([self._dx, self.path.dpose_ds(m)])
            self._speed = np.concatenate([self._speed, self.law.speed(m, self.path.length)])
            for k, u in enumerate(missing):
                self._index[u] = start + k
        rows = np.array([self._index[u] for u in uniq.tolist()], dtype=int)[inverse]
        return self._pos[rows], self._rot[rows], self._dx[rows], self._speed[rows]


@dataclass
class BatchedResult:
    """Per-candidate outcome: fitness (Eq. 25), feasibility and node count."""

    fitness: np.ndarray
    feasible: np.ndarray
    nodes: np.ndarray


def _hermite(h, q0, q1, d0, d1, t):
    """Eq. (8)-(9) per segment (S, n) at fractions t (m,): q, dq/ds (S, m, n)."""
    dq = q1 - q0
    hh = h[:, None]
    qc = 3.0 * dq / hh**2 - (d1 + 2.0 * d0) / hh
    qd = -2.0 * dq / hh**3 + (d1 + d0) / hh**2
    x = (t[None, :] * h[:, None])[:, :, None]
    q = q0[:, None] + d0[:, None] * x + qc[:, None] * x**2 + qd[:, None] * x**3
    return q


class BatchedEvaluator:
    """Fitness of many candidates per call, for one scene (reuse it across generations).

    Args:
        scene: The scene (analytic IK); its path cache grows with use.
    """

    def __init__(self, scene: Scene):
        if scene.ik != "analytic":
            raise ValueError("the batched evaluator needs the closed-form IK (ik: analytic)")
        self.scene = scene
        self.robot = scene.robot
        self.kin = ChainKinematics(scene.robot)
        self.ik = Puma560IK.from_robot(scene.robot)
        self.opt = scene.options
        self.cache = PathCache(scene.path, scene.speed_law)
        self.is_node, self.s_march = march_schedule(scene.path, self.opt.march_samples)
        self.t_check = self.opt.check_points()
        self.length = scene.path.length

    def _targets(self, inv: Pose, s: np.ndarray) -> Pose:
        """Path poses X_d(s) in each candidate's base frame (inv: world -> base, (M,))."""
        pos, rot, _, _ = self.cache.lookup(s)
        return inv @ Pose(pos, rot)

    def _above_singularity(self, jac: np.ndarray) -> np.ndarray:
        """sigma_min(J) > threshold (Eq. 14), an SVD only where bounds cannot decide.

        With F = |J^-1|_Frobenius, 1/F <= sigma_min <= sqrt(n)/F: most nodes are far from
        the threshold, and one batched LU inverse decides them.
        """
        thr = self.opt.sigma_min
        with np.errstate(all="ignore"):
            try:
                frob = np.linalg.norm(np.linalg.inv(jac), axis=(1, 2))
            except np.linalg.LinAlgError:
                frob = np.full(len(jac), np.nan)
        lower, upper = 1.0 / frob, np.sqrt(jac.shape[-1]) / frob
        good = lower > thr
        unsure = ~good & ~(upper <= thr)
        if np.any(unsure):
            good[unsure] = np.linalg.svd(jac[unsure], compute_uv=False)[:, -1] > thr
        return good

    def _node_checks(self, q, s, base: Pose):
        """Eq. (14)-(16) for nodes (M,): ok (M,), MVR (M,) (0 where not ok), dq/ds."""
        r = self.robot
        ok = np.all((q >= r.lower) & (q <= r.upper), axis=1)
        rv = np.zeros(len(q))
        dq_ds = np.zeros_like(q)
        rows = np.nonzero(ok)[0]
        if not len(rows):
            return ok, rv, dq_ds
        _, jac = self.kin.forward_jacobian(q[rows], base[rows])
        good = self._above_singularity(jac)
        rows, jac = rows[good], jac[good]
        ok[:] = False
        _, _, dx, speed = self.cache.lookup(s[rows])
        d = np.linalg.solve(jac, dx[..., None])[..., 0]
        qdot = d * speed[:, None]
        fast = np.all(np.abs(qdot) <= r.speed_limits, axis=1)
        rows, jac, d, qdot, dx = rows[fast], jac[fast], d[fast], qdot[fast], dx[fast]
        ok[rows] = True
        dq_ds[rows] = d
        xdot = np.einsum("kij,kj->ki", jac, qdot)
        # Where s_dot = 0 (ends of a trapezoidal law) the direction is dX/ds: same MVR.
        xdot = np.where(np.linalg.norm(xdot, axis=1, keepdims=True) > 0, xdot, dx)
        rv[rows] = mvr(jac, xdot, self.scene.weights)
        return ok, rv, dq_ds

    def evaluate(self, q_start: np.ndarray, base: Pose | None = None) -> BatchedResult:
        """Runs the approximation for every candidate.

        Args:
            q_start: Start configurations (P, n) [rad].
            base: Base poses (P,), or None for the free base of Fig. 2.
        """
        q_start = np.atleast_2d(np.asarray(q_start, dtype=float))
        npop = len(q_start)
        if base is None:
            pos0, rot0, _, _ = self.cache.lookup(np.zeros(1))
            start = Pose(
                np.broadcast_to(pos0[0], (npop, 3)), np.broadcast_to(rot0[0], (npop, 3, 3))
            )
            base = start @ self.kin.forward(q_start).inverse()
        inv = base.inverse()
        branch = self.ik.branch_of(q_start)
        alive = np.ones(npop, dtype=bool)

        # Step 1: IK along the march by continuity, all candidates and samples at once.
        k = len(self.s_march) - 1
        pos, rot, _, _ = self.cache.lookup(self.s_march[1:])
        targets = inv[:, None] @ Pose(pos[None], rot[None])  # (P, K)
        qm, ok = self.ik.march(targets, branch, q_start)
        alive &= ok.all(axis=1)
        node_q = [q_start] + [qm[:, i] for i in range(k)]
        idx = np.nonzero(self.is_node)[0]
        s0 = self.s_march[idx]
        n0 = len(idx)
        q0 = np.stack([node_q[i] for i in idx], axis=1)  # (P, n0, n)

        # Step 2 at the initial nodes.
        cand = np.repeat(np.arange(npop), n0)
        s_flat = np.tile(s0, npop)
        ok, rv, dq = self._node_checks(q0.reshape(-1, q_start.shape[1]), s_flat, base[cand])
        alive &= ok.reshape(npop, n0).all(axis=1)
        ammvr = rv.reshape(npop, n0).min(axis=1)
        count = np.full(npop, n0)
        # Every node created belongs to the final set: keep them for the collision check.
        collide = self.scene.collisions is not None and self.scene.collisions.enabled
        kept = [(cand, s_flat, q0.reshape(-1, q_start.shape[1]), dq)] if collide else []
        dq = dq.reshape(npop, n0, -1)

        # Segment queue: candidate, s and (q, dq/ds) of both ends.
        c = np.repeat(np.arange(npop), n0 - 1)
        sa, sb = np.tile(s0[:-1], npop), np.tile(s0[1:], npop)
        qa, qb = q0[:, :-1].reshape(len(c), -1), q0[:, 1:].reshape(len(c), -1)
        da, db = dq[:, :-1].reshape(len(c), -1), dq[:, 1:].reshape(len(c), -1)
        keep = alive[c]
        c, sa, sb, qa, qb, da, db = (x[keep] for x in (c, sa, sb, qa, qb, da, db))
        tol = self.opt.tolerance
        t = self.t_check
        m = len(t)
        while len(c):
            h = sb - sa
            q = _hermite(h, qa, qb, da, db, t).reshape(len(c) * m, -1)
            cc = np.repeat(c, m)
            actual = self.kin.forward(q, base[cc])
            s_chk = (sa[:, None] + t[None, :] * h[:, None]).reshape(-1)
            pos, rot, _, _ = self.cache.lookup(s_chk)
            dp = np.linalg.norm(actual.pos - pos, axis=1).reshape(-1, m)
            do = mat_angle(rot, actual.rot).reshape(-1, m)
            split = ~(np.all(dp <= tol.position, axis=1) & np.all(do <= tol.orientation, axis=1))
            c, sa, sb, qa, qb, da, db, h = (x[split] for x in (c, sa, sb, qa, qb, da, db, h))
            if not len(c):
                break
            # Too fine a split means a jump; more nodes than the cap is infeasible.
            alive[c[h < MIN_SEGMENT * self.length]] = False
            count += np.bincount(c, minlength=npop)
            alive &= count <= self.opt.max_nodes
            live = alive[c]
            c, sa, sb, qa, qb, da, db, h = (x[live] for x in (c, sa, sb, qa, qb, da, db, h))
            if not len(c):
                break
            # Step 3: a new node at the midpoint, IK warm-started from the spline.
            sm = 0.5 * (sa + sb)
            q_pred = _hermite(h, qa, qb, da, db, np.array([0.5]))[:, 0]
            qm, ok = self.ik.solve(self._targets(inv[c], sm), branch[c], q_pred)
            okn, rvm, dm = self._node_checks(qm, sm, base[c])
            ok &= okn
            alive[c[~ok]] = False
            np.minimum.at(ammvr, c, np.where(ok, rvm, np.inf))
            if collide:
                kept.append((c[ok], sm[ok], qm[ok], dm[ok]))
            live = alive[c]
            c, sa, sb, qa, qb, da, db, sm, qm, dm = (
                x[live] for x in (c, sa, sb, qa, qb, da, db, sm, qm, dm)
            )
            c = np.concatenate([c, c])
            sa, sb = np.concatenate([sa, sm]), np.concatenate([sm, sb])
            qa, qb = np.concatenate([qa, qm]), np.concatenate([qm, qb])
            da, db = np.concatenate([da, dm]), np.concatenate([dm, db])
        if collide:
            self._reject_collisions(alive, base, kept)
        fitness = np.where(alive, ammvr, 0.0)
        return BatchedResult(fitness, alive, np.where(alive, count, 0))

    def _reject_collisions(self, alive: np.ndarray, base: Pose, kept: list) -> None:
        """Marks dead the feasible candidates whose spline touches the cell or itself."""
        from placement.collision import checker_for, spline_samples

        checker = checker_for(self.scene)
        c = np.concatenate([k[0] for k in kept])
        s = np.concatenate([k[1] for k in kept])
        q = np.concatenate([k[2] for k in kept])
        dq = np.concatenate([k[3] for k in kept])
        per = self.scene.collisions.samples_per_segment
        for i in np.nonzero(alive)[0]:
            rows = np.nonzero(c == i)[0]
            rows = rows[np.argsort(s[rows], kind="stable")]
            ss, qq = spline_samples(s[rows], q[rows], dq[rows], per)
            if checker.first_contact(base[i], qq, ss) is not None:
                alive[i] = False


class MemoizedFitness:
    """Remembers the fitness of candidates already scored (exact byte match of q_s, base).

    A GA re-submits many unchanged chromosomes (pairs not crossed, genes not mutated, the
    elite); those are looked up instead of re-run. Bounded: the oldest entries go first.

    Args:
        evaluate: Batch fitness callable (q_start (P, n), base | None) -> (P,).
        capacity: Entries kept.
    """

    def __init__(self, evaluate, capacity: int = 200_000):
        self.evaluate = evaluate
        self.capacity = capacity
        self._memo: dict[bytes, float] = {}
        self.hits = 0

    def __call__(self, q_start: np.ndarray, base: Pose | None = None) -> np.ndarray:
        q_start = np.ascontiguousarray(np.atleast_2d(q_start), dtype=float)
        keys = [
            q_start[i].tobytes()
            if base is None
            else q_start[i].tobytes() + base.pos[i].tobytes() + base.rot[i].tobytes()
            for i in range(len(q_start))
        ]
        out = np.empty(len(q_start))
        todo = []
        for i, k in enumerate(keys):
            v = self._memo.get(k)
            if v is None:
                todo.append(i)
            else:
                out[i] = v
        self.hits += len(q_start) - len(todo)
        if todo:
            idx = np.array(todo)
            out[idx] = self.evaluate(q_start[idx], None if base is None else base[idx])
            for i in todo:
                self._memo[keys[i]] = float(out[i])
            while len(self._memo) > self.capacity:
                self._memo.pop(next(iter(self._memo)))
        return out


_EVALUATORS: dict[int, tuple[Scene, MemoizedFitness]] = {}


def batched_fitness(scene: Scene, q_start: np.ndarray, base: Pose | None = None) -> np.ndarray:
    """Fitness (P,) of a population; one memoized evaluator (and path cache) per scene."""
    if scene.ik != "analytic":
        from placement.fitness import population_fitness

        return population_fitness(scene, q_start, base, evaluator="serial")
    entry = _EVALUATORS.get(id(scene))
    if entry is None or entry[0] is not scene:
        ev = BatchedEvaluator(scene)
        entry = _EVALUATORS[id(scene)] = (
            scene,
            MemoizedFitness(lambda q, b: ev.evaluate(q, b).fitness),
        )
    return entry[1](q_start, base)


_WORKER: BatchedEvaluator | None = None


def _worker_init(scene: Scene) -> None:
    global _WORKER
    _WORKER = BatchedEvaluator(scene)


def _worker_eval(args: tuple[np.ndarray, np.ndarray | None, np.ndarray | None]) -> np.ndarray:
    q, pos, rot = args
    return _WORKER.evaluate(q, None if pos is None else Pose(pos, rot)).fitness


class ParallelEvaluator:
    """The batched evaluator over a pool of worker processes, one chunk of the population each.

    Each worker keeps its own evaluator and path cache for the life of the pool. Results
    are those of :class:`BatchedEvaluator` exactly (the chunks are independent).

    Args:
        scene: The scene.
        workers: Worker processes (>= 2; use :class:`BatchedEvaluator` for one).
    """

    def __init__(self, scene: Scene, workers: int = 2):
        import multiprocessing as mp

        if workers < 2:
            raise ValueError(f"workers: must be >= 2, got {workers}; fix: use BatchedEvaluator")
        self.workers = workers
        # fork: the scene (compiled model, path) is inherited, not pickled.
        self._pool = mp.get_context("fork").Pool(workers, _worker_init, (scene,))

    def fitness(self, q_start: np.ndarray, base: Pose | None = None) -> np.ndarray:
        q_start = np.atleast_2d(q_start)
        chunks = np.array_split(np.arange(len(q_start)), self.workers)
        args = [
            (
                q_start[c],
                None if base is None else base.pos[c],
                None if base is None else base.rot[c],
            )
            for c in chunks
        ]
        return np.concatenate(self._pool.map(_worker_eval, args))

    def close(self) -> None:
        self._pool.close()
        self._pool.join()

    def __enter__(self) -> ParallelEvaluator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
