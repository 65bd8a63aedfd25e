"""The compiled evaluator core (numba) against its numpy reference, to 1e-9.

Each kernel is held to the numpy code it replaces, and the whole batched evaluator's
verdicts, node counts and AMMVR to the numpy evaluator's, on search-like candidates
(`compiled=False` forces the numpy path in the same process).
"""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
import pytest
from test_batched import _candidates

from placement.fitness.batched import BatchedEvaluator
from placement.fitness.dynamics import InverseDynamics, base_gravity
from placement.geometry.pose import Pose
from placement.geometry.rotations import quat_to_mat
from placement.robot import jit
from placement.robot.kinematics import ChainKinematics
from placement.scene.scene import load_scene

from conftest import ROOT

pytestmark = pytest.mark.skipif(jit.numba is None, reason="numba is not installed")
ARMS = ["paper_puma560", "ur5e_dispense", "irb2400_frame_weld"]
TOL = 1e-9


@pytest.fixture(scope="module", params=ARMS)
def scene(request):
    return load_scene(ROOT / "scenes" / f"{request.param}.yaml").paths[0]


def _random_bases(rng, count: int) -> Pose:
    quat = rng.normal(size=(count, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    return Pose(rng.normal(size=(count, 3)), quat_to_mat(quat))


def test_switch_and_fallback(monkeypatch):
    """PLACEMENT_NUMBA=0 forces numpy; without numba the numpy path runs with one warning."""
    monkeypatch.setenv("PLACEMENT_NUMBA", "0")
    assert jit.use_compiled() is False
    assert jit.use_compiled(True) is True
    monkeypatch.setenv("PLACEMENT_NUMBA", "1")
    assert jit.use_compiled() is True
    monkeypatch.setattr(jit, "numba", None)
    monkeypatch.setattr(jit, "_warned", False)
    with pytest.warns(UserWarning, match="numba is not installed"):
        assert jit.use_compiled(True) is False
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # once only
        assert jit.use_compiled() is False


def test_chain_kinematics(scene):
    """FK and Jacobians, with and without base poses, single rows too."""
    rng = np.random.default_rng(1)
    robot = scene.robot
    q = rng.uniform(robot.lower, robot.upper, (2000, robot.n))
    base = _random_bases(rng, len(q))
    ref, fast = ChainKinematics(robot, compiled=False), ChainKinematics(robot, compiled=True)
    assert fast.compiled and not ref.compiled
    for b in (None, base):
        pa, ja = ref.forward_jacobian(q, b)
        pb, jb = fast.forward_jacobian(q, b)
        assert np.abs(pa.pos - pb.pos).max() < TOL
        assert np.abs(pa.rot - pb.rot).max() < TOL
        assert np.abs(ja - jb).max() < TOL
    one_a, one_b = ref.forward(q[3], base[3]), fast.forward(q[3], base[3])
    assert one_b.pos.shape == (3,)
    assert np.abs(one_a.pos - one_b.pos).max() < TOL


def test_closed_form_ik(scene):
    """Every branch of the compiled closed form equals numpy's, and the march's wraps."""
    ik = scene.closed_form
    rng = np.random.default_rng(2)
    robot = scene.robot
    q = rng.uniform(robot.lower, robot.upper, (600, robot.n))
    pose = ChainKinematics(robot, compiled=False).forward(q)
    branch = rng.integers(0, len(ik.branches), len(q))
    ref = q + rng.normal(scale=0.3, size=q.shape)
    qa, oka = ik.solve(pose, branch, ref, compiled=False)
    qb, okb = ik.solve(pose, branch, ref, compiled=True)
    assert np.array_equal(oka, okb) and oka.sum() > 100
    assert np.abs(qa - qb).max() < TOL
    # A march: 40 candidates x 15 poses each.
    poses = Pose(pose.pos[:600].reshape(40, 15, 3), pose.rot[:600].reshape(40, 15, 3, 3))
    ma, oa = ik.march(poses, branch[:40], q[:40], compiled=False)
    mb, ob = ik.march(poses, branch[:40], q[:40], compiled=True)
    assert np.array_equal(oa, ob)
    assert np.abs(ma - mb).max() < TOL


def test_ur_singular_wrist():
    """The compiled UR closed form at and near q5 = 0 and pi (q6 kept from the reference)
    equals numpy's, and the pose it reaches is the target's."""
    scene = load_scene(ROOT / "scenes" / "ur5e_dispense.yaml").paths[0]
    ik, robot = scene.closed_form, scene.robot
    rng = np.random.default_rng(9)
    q = rng.uniform(robot.lower, robot.upper, (300, robot.n))
    q[:100, 4] = 0.0
    q[100:150, 4] = np.pi
    q[150:200, 4] = rng.normal(scale=1e-13, size=50)
    kin = ChainKinematics(robot, compiled=False)
    pose = kin.forward(q)
    branch = ik.branch_of(q)
    qa, oka = ik.solve(pose, branch, q, compiled=False)
    qb, okb = ik.solve(pose, branch, q, compiled=True)
    assert np.array_equal(oka, okb) and oka.sum() >= 290
    assert np.abs(qa - qb).max() < TOL
    back = kin.forward(qb[okb])
    assert np.abs(back.pos - pose.pos[okb]).max() < 1e-9


def test_fused_kernels(scene):
    """within_mvr_segments equals the numpy deviation test and MVR on the same rows (one
    point per segment), stops a segment at its first failing point (three per segment);
    the pose products and the minimum equal numpy's."""
    from placement.fitness import kernels
    from placement.fitness.mvr import mvr
    from placement.geometry.rotations import mat_angle

    rng = np.random.default_rng(10)
    robot = scene.robot
    ref_kin = ChainKinematics(robot, compiled=False)
    ops = ChainKinematics(robot, compiled=True).ops
    q = rng.uniform(robot.lower, robot.upper, (400, robot.n))
    dq = rng.normal(size=q.shape)
    base = _random_bases(rng, 7)
    bidx = np.repeat(rng.integers(0, 7, len(q)), 3)[: len(q)]  # triples share a base
    bpos, brot = np.ascontiguousarray(base.pos), np.ascontiguousarray(base.rot)
    actual, jac = ref_kin.forward_jacobian(q, base[bidx])
    # Targets near the actual poses: some rows pass, some fail either test.
    tpos = actual.pos + rng.normal(scale=1e-3, size=(len(q), 3))
    turn = np.zeros((len(q), 4))
    turn[:, 0], turn[:, 3] = 1.0, rng.uniform(0.0, 1e-3, len(q))  # up to 2e-3 rad about z
    trot = np.ascontiguousarray(actual.rot @ quat_to_mat(turn))
    w = scene.weights
    sx, sq = np.sqrt(np.asarray(w.wx, float)), np.sqrt(np.asarray(w.wq, float))
    args = (1.2e-3, 1.5e-3, sx, sq, ops)
    ok, rv = kernels.within_mvr_segments(
        q[:, None], dq[:, None], bidx, bpos, brot, tpos[:, None], trot[:, None],
        np.zeros(1, dtype=np.int64), *args,
    )  # fmt: skip
    rv = rv[:, 0]
    ref_ok = (np.linalg.norm(actual.pos - tpos, axis=1) <= 1.2e-3) & (
        mat_angle(trot, actual.rot) <= 1.5e-3
    )
    ref_rv = mvr(jac, np.einsum("kij,kj->ki", jac, dq), w)
    assert np.array_equal(ok, ref_ok) and 50 < ok.sum() < 350
    assert np.abs(rv[ok] - ref_rv[ok]).max() < TOL and np.isnan(rv[~ok]).all()
    # Segments of 3 points (rows 3i, 3i + 1, 3i + 2), tested in the order 1, 0, 2.
    cut = 3 * (len(q) // 3)
    seg = np.arange(cut).reshape(-1, 3)
    order = np.array([1, 0, 2], dtype=np.int64)
    wide = (2.5e-3, 2.5e-3, sx, sq, ops)  # looser bounds: some segments pass whole
    sok, srv = kernels.within_mvr_segments(
        q[seg], dq[seg], bidx[seg[:, 0]], bpos, brot, tpos[seg], trot[seg], order, *wide
    )
    rows = seg.reshape(-1)
    a_ok, _ = kernels.within_mvr_segments(
        q[rows][:, None], dq[rows][:, None], bidx[rows], bpos, brot, tpos[rows][:, None],
        trot[rows][:, None], np.zeros(1, dtype=np.int64), *wide,
    )  # fmt: skip
    row_ok = a_ok.reshape(-1, 3)
    assert np.array_equal(sok, row_ok.all(axis=1)) and 0 < sok.sum() < len(seg)
    tested = 0
    for i in range(len(seg)):
        for k in order:  # passed points have their MVR, none after the first failure
            tested += 1
            if not row_ok[i, k]:
                assert np.isnan(srv[i, k])
                break
            assert np.isfinite(srv[i, k])
        else:
            assert np.isfinite(srv[i]).all()
    assert tested > len(seg)
    world = Pose(tpos, trot)
    p, r = kernels.relative_rows(bidx, bpos, brot, tpos, trot)
    ref = base[bidx] @ world
    assert np.abs(p - ref.pos).max() < TOL and np.abs(r - ref.rot).max() < TOL
    p, r = kernels.relative_grid(bpos, brot, tpos[:5], trot[:5])
    ref = base[:, None] @ Pose(tpos[None, :5], trot[None, :5])
    assert p.shape == (7, 5, 3)
    assert np.abs(p - ref.pos).max() < TOL and np.abs(r - ref.rot).max() < TOL
    out, ref_min = np.full(7, np.inf), np.full(7, np.inf)
    kernels.min_at(out, bidx, rv)
    np.minimum.at(ref_min, bidx[ok], rv[ok])
    assert np.array_equal(out, ref_min) and np.isfinite(out).sum() >= 5


def test_path_cache():
    """The path cache returns the path's own values at s, seen before or not, in any
    order and with repeats."""
    from placement.fitness.batched import PathCache

    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml").paths[0]
    cache = PathCache(scene.path, scene.speed_law)
    length = scene.path.length
    rng = np.random.default_rng(11)
    seen = 0
    for size in (5, 40, 40):
        s = rng.choice(np.linspace(0.0, length, 33), size)
        pos, rot, dx, speed = cache.lookup(s)
        p_ref, quat = scene.path.pose(s)
        assert np.abs(pos - p_ref).max() < 1e-12
        assert np.abs(rot - quat_to_mat(quat)).max() < 1e-12
        assert np.abs(dx - scene.path.dpose_ds(s)).max() < 1e-12
        assert np.abs(speed - scene.speed_law.speed(s, length)).max() < 1e-12
        seen += len(s)
    assert seen == 85 and len(cache._keys) == len(np.unique(cache._keys)) <= 33


def test_inverse_dynamics(scene):
    robot = scene.robot
    rng = np.random.default_rng(3)
    q = rng.uniform(robot.lower, robot.upper, (500, robot.n))
    qd, qdd = rng.normal(size=q.shape), rng.normal(scale=5.0, size=q.shape)
    gravity = base_gravity(robot, _random_bases(rng, len(q)).rot)
    ref, fast = InverseDynamics(robot, compiled=False), InverseDynamics(robot, compiled=True)
    assert ref.supported
    ta, tb = ref.torques(q, qd, qdd, gravity), fast.torques(q, qd, qdd, gravity)
    assert np.abs(ta).max() > 1.0
    assert np.abs(ta - tb).max() < TOL * max(1.0, np.abs(ta).max())


def _same_results(scene, count: int, seed: int) -> int:
    """The evaluator compiled and numpy on the same candidates; returns the feasible count."""
    q, base = _candidates(scene, count, seed)
    a = BatchedEvaluator(scene, compiled=False).evaluate(q, base)
    b = BatchedEvaluator(scene, compiled=True).evaluate(q, base)
    assert np.array_equal(a.feasible, b.feasible)
    assert np.array_equal(a.reason, b.reason)
    assert np.array_equal(a.nodes, b.nodes)
    assert np.abs(a.fitness - b.fitness).max() < TOL
    assert np.abs(a.node_ammvr - b.node_ammvr).max() < TOL
    assert np.allclose(a.s_fail, b.s_fail, atol=TOL, equal_nan=True)
    return int(a.feasible.sum())


def test_evaluator_equal(scene):
    """Verdicts, reasons, nodes and AMMVR equal (collision-blind: the screen is shared)."""
    blind = dataclasses.replace(scene, collisions=None)
    feasible = _same_results(blind, 120, 4)
    assert feasible >= 5  # the comparison covered whole approximations


@pytest.mark.slow
@pytest.mark.parametrize("seed", [5, 6])
def test_evaluator_equal_many(scene, seed):
    """As test_evaluator_equal on more candidates, collisions on as shipped."""
    assert _same_results(scene, 800, seed) >= 20


def test_tight_limits_equal():
    """With acceleration and torque limits cut, the spline checks bind: the compiled and
    numpy evaluators fail the same candidates for the same reason at the same s."""
    from placement.fitness.approximation import CHECKS

    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml").paths[0]
    blind = dataclasses.replace(scene, collisions=None)
    q, base = _candidates(blind, 150, 8)
    results = []
    for compiled in (False, True):
        ev = BatchedEvaluator(blind, compiled=compiled)
        lim = ev.limits
        ev.limits = dataclasses.replace(lim, accel=lim.accel * 0.5, torque=lim.torque * 0.25)
        results.append(ev.evaluate(q, base))
    a, b = results
    assert np.array_equal(a.reason, b.reason) and np.array_equal(a.feasible, b.feasible)
    assert np.allclose(a.s_fail, b.s_fail, atol=TOL, equal_nan=True)
    assert np.abs(a.fitness - b.fitness).max() < TOL
    named = {CHECKS[r] for r in a.reason}
    assert {"joint_acceleration", "joint_torque"} <= named  # both checks decided something


def _failure_fields(out):
    return (out.code, out.s, out.joint, out.value, out.limit)


@pytest.mark.parametrize("law", ["constant", "trapezoidal"])
def test_spline_limit_kernels(law):
    """check_splines and check_torques compiled (limit_kernels) against numpy on random
    splines of many candidates, with limits cut so that every check decides some: the
    same failures (check, s, joint, value, limit: the same messages) and torque rows."""
    from placement.fitness.approximation import CHECKS
    from placement.fitness.dynamics import Splines, check_splines, check_torques
    from placement.path.speed_law import ConstantSpeed, Trapezoidal

    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml").paths[0]
    robot, length = scene.robot, scene.path.length
    speed_law = ConstantSpeed(duration=6.0) if law == "constant" else Trapezoidal(6.0, 0.3)
    rng = np.random.default_rng(11)
    npop, n = 60, robot.n
    c, s = [], []
    for p in range(npop - 2):  # the last two candidates have no segment (they pass)
        k = int(rng.integers(2, 7))
        c += [p] * k
        s += [0.0, length, *rng.uniform(0.0, length, k - 2)]
    c, s = np.array(c), np.array(s)
    mid, half = 0.5 * (robot.lower + robot.upper), 0.5 * (robot.upper - robot.lower)
    q = mid + 0.3 * half * rng.uniform(-1.0, 1.0, (len(c), n))
    dq = rng.normal(size=(len(c), n)) * 1.5
    sp, _ = Splines.from_nodes(c, s, q, dq)
    dyn = InverseDynamics(robot, compiled=False)
    gravity = base_gravity(robot, _random_bases(rng, npop).rot)
    t_check = scene.options.check_points()
    base = dataclasses.replace(BatchedEvaluator(scene, compiled=False).limits, torque_margin=0.9)
    seen = {name: 0 for name in ("joint_limit", "joint_speed", "joint_acceleration",
                                 "joint_torque")}  # fmt: skip
    inf = np.full(n, np.inf)
    cuts = [  # each binds one check
        dict(lower=mid - 0.3 * half, upper=mid + 0.3 * half),
        dict(speed=base.speed * 0.1),
        dict(speed=inf, accel=base.accel * 0.02),
        dict(speed=inf, accel=inf, torque=base.torque * 0.02),
    ]
    for cut in cuts:
        lim = dataclasses.replace(base, **cut)
        alive = np.ones(npop, dtype=bool)
        alive[::7] = False  # the torques run on these only
        runs = []
        for compiled in (False, True):
            rows: list = []

            def torques(cand, qv, qd, qdd, rows=rows):
                rows.append((cand.copy(), qv.copy(), qd.copy(), qdd.copy()))
                return dyn.torques(qv, qd, qdd, gravity[cand])

            out, points = check_splines(sp, npop, speed_law, length, lim, compiled)
            kin = [a.copy() for a in _failure_fields(out)]
            check_torques(points, out, alive, lim, torques, t_check, compiled)
            runs.append((kin, _failure_fields(out), rows))
        (ka, fa, ra), (kb, fb, rb) = runs
        for x, y in [*zip(ka, kb, strict=True), *zip(fa, fb, strict=True)]:
            assert x.dtype.kind == y.dtype.kind
            np.testing.assert_allclose(x, y, rtol=1e-12, atol=TOL)
        assert len(ra) == len(rb)
        for x, y in zip(ra, rb, strict=True):
            assert np.array_equal(x[0], y[0])
            for u, v in zip(x[1:], y[1:], strict=True):
                np.testing.assert_allclose(u, v, rtol=1e-12, atol=TOL)
        for code in fa[0]:
            if code:
                seen[CHECKS[code]] += 1
    assert min(seen.values()) >= 3, seen  # every check decided candidates


def test_compile_time_counts_a_fresh_build_and_not_a_built_one():
    """The search's calibration leaves numba's one-time builds out of the cost per candidate
    (a fresh install once estimated 1.5 h for a 1-minute search): CompileTime sees a build
    and nothing for a call of a built kernel."""
    numba = pytest.importorskip("numba")

    @numba.njit  # not cached: its first call builds it
    def twice(x):
        return 2.0 * x

    with jit.CompileTime() as first:
        assert twice(1.5) == 3.0
    with jit.CompileTime() as again:
        assert twice(2.5) == 5.0
    assert first.seconds > 0.0
    assert again.seconds == 0.0
