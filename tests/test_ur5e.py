"""The UR5e model (models/ur5e) and the closed-form UR IK (placement.robot.ur).

The model's forward kinematics must be UR's published DH product (written out here,
independently of the model and of the IK), its limits and inertials the documented
datasheet figures, and the IK must round-trip on all 8 branches, through the wrist
singularity and the shoulder singularity, and say "out of reach" where it is.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from placement.errors import RobotModelError
from placement.geometry.pose import Pose
from placement.robot.closed_form import FLANGE_SITE
from placement.robot.ik import analytic_ik
from placement.robot.kinematics import MujocoKinematics
from placement.robot.model import Robot
from placement.robot.ur import UR_BRANCHES, UrIK

from conftest import ROOT

MODEL = ROOT / "models" / "ur5e" / "ur5e.xml"
SCENE = ROOT / "models" / "ur5e" / "scene.xml"

# UR's published UR5e DH table (universal-robots.com, "DH parameters for calculations of
# kinematics and dynamics").
D = np.array([0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996])
A = np.array([0.0, -0.425, -0.3922, 0.0, 0.0, 0.0])
ALPHA = np.array([np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0])
TOOL_Z = 0.12  # the dispensing needle tip along z6 [m]
# Datasheet figures (see the model's header for the sources).
RANGE_DEG = np.array([360.0, 360.0, 180.0, 360.0, 360.0, 360.0])
SPEED_DEG = np.full(6, 180.0)
ACCEL_DEG = np.full(6, 180.0)
TORQUE = np.array([150.0, 150.0, 150.0, 28.0, 28.0, 28.0])
MASS = np.array([3.761, 8.058, 2.846, 1.37, 1.3, 0.365])
COM = np.array(
    [
        [0.0, -0.02561, 0.00193],
        [0.2125, 0.0, 0.11336],
        [0.15, 0.0, 0.0265],
        [0.0, -0.0018, 0.01634],
        [0.0, 0.0018, 0.01634],
        [0.0, 0.0, -0.001159],
    ]
)
# (ixx iyy izz ixy ixz iyz) about the CoM in DH frame i (UR ROS2 description).
TENSOR = np.array(
    [
        [0.00700210, 0.00648091, 0.00657286, 0.00000073, -0.00001053, 0.00049994],
        [0.01505885, 0.33388086, 0.33247207, -0.00005400, 0.00000563, -0.00000181],
        [0.00399632, 0.07879254, 0.07848510, -0.00001365, 0.00137272, -0.00000660],
        [0.00165491, 0.00135962, 0.00126279, -0.00000282, -0.00000438, 0.00010157],
        [0.00135617, 0.00127827, 0.00096614, -0.00000274, 0.00000444, -0.00005048],
        [0.00018694, 0.00018908, 0.00025756, 0.00000006, -0.00000017, -0.00000092],
    ]
)
BODIES = [
    "shoulder_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_1_link",
    "wrist_2_link",
    "wrist_3_link",
]
JOINTS = [
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
]


def _hom(rot: np.ndarray, pos) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = rot
    t[:3, 3] = pos
    return t


def _rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rx(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _dh_frames(q: np.ndarray) -> list[np.ndarray]:
    """DH frames 1..6: T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i), multiplied out."""
    t = np.eye(4)
    out = []
    for i in range(6):
        t = (
            t
            @ _hom(_rz(q[i]), [0.0, 0.0, 0.0])
            @ _hom(np.eye(3), [0.0, 0.0, D[i]])
            @ _hom(np.eye(3), [A[i], 0.0, 0.0])
            @ _hom(_rx(ALPHA[i]), [0.0, 0.0, 0.0])
        )
        out.append(t)
    return out


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot.load(MODEL)


@pytest.fixture(scope="module")
def ik(robot) -> UrIK:
    return analytic_ik(robot)


@pytest.fixture(scope="module")
def kin(robot) -> MujocoKinematics:
    return MujocoKinematics(robot)


def _random_q(robot: Robot, n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(robot.lower, robot.upper, (n, 6))


# ---------------------------------------------------------------------------------------
# The model
# ---------------------------------------------------------------------------------------


def test_attachment_site_is_dh_frame_6_and_tcp_is_the_nozzle_tip():
    """(a) MuJoCo's attachment_site = UR's DH product at 1e-9, 250 random configurations."""
    model = mujoco.MjModel.from_xml_path(str(MODEL))
    data = mujoco.MjData(model)
    flange, tcp = model.site("attachment_site").id, model.site("tcp").id
    hinges = [model.joint(n).id for n in JOINTS]
    lo, hi = model.jnt_range[hinges].T
    rng = np.random.default_rng(0)
    worst, checked = 0.0, 0
    for _ in range(250):
        q = rng.uniform(lo, hi)
        data.qpos[model.jnt_qposadr[hinges]] = q
        mujoco.mj_kinematics(model, data)
        t6 = _dh_frames(q)[-1]
        t_tcp = t6 @ _hom(np.eye(3), [0.0, 0.0, TOOL_Z])
        for sid, t in ((flange, t6), (tcp, t_tcp)):
            err = max(
                np.abs(data.site_xpos[sid] - t[:3, 3]).max(),
                np.abs(data.site_xmat[sid].reshape(3, 3) - t[:3, :3]).max(),
            )
            worst = max(worst, err)
            checked += 1
    assert checked == 500
    assert worst < 1e-9, worst


def test_the_dh_product_is_not_trivially_matched():
    """The FK check can fail: a 1 mm error in d4 is seen."""
    model = mujoco.MjModel.from_xml_path(str(MODEL))
    data = mujoco.MjData(model)
    q = np.array([0.3, -1.0, 1.2, -0.5, 0.8, 0.2])
    data.qpos[:6] = q
    model.body_pos[model.body("wrist_2_link").id, 2] += 1e-3
    mujoco.mj_kinematics(model, data)
    t6 = _dh_frames(q)[-1]
    assert np.abs(data.site_xpos[model.site("attachment_site").id] - t6[:3, 3]).max() > 5e-4


def test_ur_dh_numeric_and_link_offsets(robot):
    np.testing.assert_array_equal(
        robot.numeric("ur_dh"), [0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996]
    )
    m = robot.model
    assert robot.joint_names == JOINTS
    parents = ["base", *BODIES[:-1]]
    for i, name in enumerate(BODIES):
        body = m.body(name)
        assert m.body(int(body.parentid[0])).name == parents[i]
        prev = i - 1  # this body sits at the previous DH row's (a, 0, d), Rx(alpha)
        pos = [A[prev], 0.0, D[prev]] if i else [0.0, 0.0, 0.0]
        angle = ALPHA[prev] if i else 0.0
        quat = [np.cos(angle / 2), np.sin(angle / 2), 0.0, 0.0]
        np.testing.assert_allclose(body.pos, pos, rtol=0, atol=1e-15, err_msg=name)
        np.testing.assert_allclose(body.quat, quat, rtol=0, atol=1e-15, err_msg=name)
        joint = m.joint(JOINTS[i])
        assert int(joint.bodyid[0]) == body.id
        np.testing.assert_array_equal(joint.axis, [0, 0, 1])
        np.testing.assert_array_equal(joint.pos, [0, 0, 0])
    np.testing.assert_allclose(m.site("attachment_site").pos, [0, 0, D[5]], atol=1e-15)
    np.testing.assert_allclose(m.site("tcp").pos, [0, 0, D[5] + TOOL_Z], atol=1e-15)
    assert m.site("attachment_site").bodyid[0] == m.site("tcp").bodyid[0] == m.body(BODIES[5]).id


def test_limits_are_the_datasheet_figures(robot):
    m = robot.model
    np.testing.assert_allclose(robot.upper, np.radians(RANGE_DEG), rtol=0, atol=1e-15)
    np.testing.assert_allclose(robot.lower, -np.radians(RANGE_DEG), rtol=0, atol=1e-15)
    np.testing.assert_allclose(robot.speed_limits, np.radians(SPEED_DEG), rtol=0, atol=1e-15)
    np.testing.assert_allclose(
        robot.numeric("joint_accel_limits"), np.radians(ACCEL_DEG), rtol=0, atol=1e-15
    )
    np.testing.assert_array_equal(robot.torque_limits, TORQUE)
    assert np.all(m.dof_armature == 0.1) and np.all(m.dof_damping > 0)
    for j, name in enumerate(
        ("shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3")
    ):
        a = m.actuator(name)
        assert a.trnid[0] == robot.joint_ids[j]
        assert a.gainprm[0] > 0 and a.biasprm[1] == -a.gainprm[0] and a.biasprm[2] < 0
        np.testing.assert_array_equal(a.ctrlrange, m.jnt_range[robot.joint_ids[j]])


def test_inertials_are_the_published_ones():
    """World-frame CoM and inertia of every link = UR's table in the DH link frames."""
    model = mujoco.MjModel.from_xml_path(str(MODEL))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(3)
    checked = 0
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, 6)
        data.qpos[:6] = q
        mujoco.mj_kinematics(model, data)
        for i, frame in enumerate(_dh_frames(q)):
            b = model.body(BODIES[i]).id
            rot = frame[:3, :3]
            ixx, iyy, izz, ixy, ixz, iyz = TENSOR[i]
            tensor = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
            ximat = data.ximat[b].reshape(3, 3)
            got = ximat @ np.diag(model.body_inertia[b]) @ ximat.T
            assert model.body_mass[b] == pytest.approx(MASS[i], rel=1e-12)
            np.testing.assert_allclose(data.xipos[b], frame[:3, 3] + rot @ COM[i], atol=1e-9)
            np.testing.assert_allclose(got, rot @ tensor @ rot.T, rtol=0, atol=1e-9)
            checked += 1
    assert checked == 30


def test_scene_includes_the_robot_unchanged():
    scene = mujoco.MjModel.from_xml_path(str(SCENE))
    model = mujoco.MjModel.from_xml_path(str(MODEL))
    assert any(scene.geom_type == mujoco.mjtGeom.mjGEOM_PLANE) and scene.nlight > 0
    assert (scene.nq, scene.nu, scene.nbody) == (model.nq, model.nu, model.nbody)
    for attr in ("body_pos", "body_quat", "body_mass", "body_inertia", "jnt_range", "site_pos"):
        np.testing.assert_array_equal(getattr(scene, attr), getattr(model, attr), err_msg=attr)


# ---------------------------------------------------------------------------------------
# The IK
# ---------------------------------------------------------------------------------------


def test_analytic_ik_is_the_ur_family_with_the_model_tool(robot, ik):
    """(f) analytic_ik dispatches ur_dh to UrIK; the tool comes from the MJCF sites."""
    assert type(ik) is UrIK
    assert ik.branches == UR_BRANCHES and len(set(ik.branches)) == 8
    np.testing.assert_allclose(ik.tool_pos, [0.0, 0.0, TOOL_Z], atol=1e-15)
    np.testing.assert_allclose(ik.tool_rot, np.eye(3), atol=1e-15)
    assert (ik.d1, ik.a2, ik.a3, ik.d4, ik.d5, ik.d6) == (
        0.1625,
        -0.425,
        -0.3922,
        0.1333,
        0.0997,
        0.0996,
    )
    assert ik.branch_name(robot.keyframe()) == "left-up-down"


def test_round_trip_on_all_eight_branches(robot, ik, kin):
    """(b) For poses of random configurations, every branch that reaches the pose returns
    the pose at 1e-9 (position [m] and rotation matrix) and lies on that branch."""
    q = _random_q(robot, 200, seed=1)
    poses = kin.forward(q)
    solved = np.zeros(8, dtype=int)
    worst = 0.0
    for b in range(8):
        qs, ok = ik.solve(poses, b)
        assert np.all(np.isfinite(qs))
        assert np.all(ik.branch_of(qs[ok]) == b)
        back = kin.forward(qs[ok])
        worst = max(
            worst,
            np.abs(back.pos - poses.pos[ok]).max(),
            np.abs(back.rot - poses.rot[ok]).max(),
        )
        solved[b] = ok.sum()
    assert worst < 1e-9, worst
    # Most random poses are reachable on every branch; the own branch always is.
    assert np.all(solved >= 150), solved
    own = ik.branch_of(q)
    _, ok_own = ik.solve(poses, own, q_ref=q)
    assert ok_own.all()


def test_solve_reproduces_the_configuration(robot, ik, kin):
    """(d) solve(pose, branch_of(q), q_ref=q) returns q itself (away from singularities)."""
    q = _random_q(robot, 300, seed=2)
    regular = (np.abs(np.sin(q[:, 4])) > 1e-2) & (np.abs(np.sin(q[:, 2])) > 1e-2)
    q = q[regular]
    assert len(q) > 250
    qs, ok = ik.solve(kin.forward(q), ik.branch_of(q), q_ref=q)
    assert ok.all()
    np.testing.assert_allclose(qs, q, rtol=0, atol=1e-9)


@pytest.mark.parametrize("q5", [0.0, 1e-12, -1e-12, 1e-9, 1e-6, 1e-3, np.pi])
def test_near_singular_wrist_round_trips(robot, ik, kin, q5):
    """(c) q5 at or near 0 (and at pi): the pose round-trips at 1e-9; at the singularity
    q6 is the reference's."""
    q = _random_q(robot, 40, seed=4)
    q[:, 4] = q5
    poses = kin.forward(q)
    qs, ok = ik.solve(poses, ik.branch_of(q), q_ref=q)
    assert ok.all()
    back = kin.forward(qs)
    assert np.abs(back.pos - poses.pos).max() < 1e-9
    assert np.abs(back.rot - poses.rot).max() < 1e-9
    assert np.all(ik.branch_of(qs) == ik.branch_of(q))
    np.testing.assert_allclose(qs[:, 4], q[:, 4], rtol=0, atol=1e-9)
    if q5 in (0.0, np.pi):  # sin q5 = 0 (to rounding): q6 is kept from q_ref
        np.testing.assert_allclose(qs[:, 5], q[:, 5], rtol=0, atol=1e-12)
    # The reference decides q6 at the exact singularity: another reference, another split.
    if q5 == 0.0:
        other = q.copy()
        other[:, 5] += 0.5
        q_other, ok = ik.solve(poses, ik.branch_of(q), q_ref=other)
        np.testing.assert_allclose(q_other[:, 5], other[:, 5], rtol=0, atol=1e-12)
        # q2 + q3 + q4 moves by -0.5 with it, so the wrist-1 point moves and may leave the
        # arm's reach on this branch; where it does not, the pose is reached.
        assert ok.sum() >= 20
        back = kin.forward(q_other[ok])
        assert np.abs(back.pos - poses.pos[ok]).max() < 1e-9
        assert np.abs(back.rot - poses.rot[ok]).max() < 1e-9


def test_shoulder_singularity_gives_a_finite_solution(ik, kin):
    """The wrist point p05 on the d4 cylinder about the base axis (its x1 coordinate
    a2 c2 + a3 c23 + d5 sin(q2 + q3 + q4) = 0): both shoulder branches meet, and solve (ok)
    to the pose."""
    checked = 0
    for q3 in (0.6, 1.1, -1.4):
        # a2 c2 + a3 c23 = 0 at q2 = atan2(a2 + a3 c3, a3 s3); then q234 = 0.
        q2 = np.arctan2(A[1] + A[2] * np.cos(q3), A[2] * np.sin(q3))
        q = np.array([0.4, q2, q3, -q2 - q3, 0.9, -0.2])
        pose = kin.forward(q)
        assert abs(np.hypot(*(pose.pos - pose.rot[:, 2] * (D[5] + TOOL_Z))[:2]) - D[3]) < 1e-12
        for shoulder in (0, 4):  # right-up-up, left-up-up
            qs, ok = ik.solve(pose, shoulder)
            assert ok and np.all(np.isfinite(qs))
            back = kin.forward(qs)
            assert np.abs(back.pos - pose.pos).max() < 1e-9
            assert np.abs(back.rot - pose.rot).max() < 1e-9
            checked += 1
    assert checked == 6


def test_out_of_reach_is_not_ok_and_finite(ik):
    """(e) Poses beyond the reach, and one with the wrist point on the base axis."""
    far = Pose(np.array([[1.5, 0.2, 0.3], [0.0, 0.0, 1.4], [-0.9, -0.9, 0.1]]), np.eye(3))
    checked = 0
    for b in range(8):
        qs, ok = ik.solve(far, b)
        assert ok.shape == (3,) and not ok.any() and np.all(np.isfinite(qs))
        checked += ok.size
    # Tool pointing down with the wrist point p05 on the base axis (inside the d4 cylinder).
    axis = Pose(np.array([0.0, 0.0, 0.5 + D[5] + TOOL_Z]), np.diag([1.0, -1.0, -1.0]))
    qs, ok = ik.solve_all(axis)
    assert ok.shape == (8,) and not ok.any() and np.all(np.isfinite(qs))
    checked += ok.size
    assert checked == 8 * 3 + 8
    # The same solver does reach a pose near the last one (the test can fail).
    near = Pose(np.array([0.3, -0.2, 0.4]), np.diag([1.0, -1.0, -1.0]))
    assert ik.solve_all(near)[1].sum() >= 4


def test_vectorized_over_leading_shapes(robot, ik, kin):
    """Arbitrary batch shapes: (4, 5) poses with per-pose branches match one-by-one."""
    q = _random_q(robot, 20, seed=5)
    poses = kin.forward(q)
    branch = ik.branch_of(q)
    qs, ok = ik.solve(
        Pose(poses.pos.reshape(4, 5, 3), poses.rot.reshape(4, 5, 3, 3)),
        branch.reshape(4, 5),
        q_ref=q.reshape(4, 5, 6),
    )
    assert qs.shape == (4, 5, 6) and ok.shape == (4, 5)
    for i in range(20):
        qi, oki = ik.solve(poses[i], int(branch[i]), q_ref=q[i])
        np.testing.assert_array_equal(qs.reshape(20, 6)[i], qi)
        assert ok.reshape(20)[i] == oki


def test_malformed_ur_dh_names_the_file_and_the_fix(tmp_path):
    text = MODEL.read_text()
    for bad in (
        'data="0.1625 -0.425 -0.3922 0.1333 0.0997"',
        'data="0.1625 0 -0.3922 0.1333 0.0997 0.0996"',
    ):
        f = tmp_path / "ur5e_bad.xml"
        f.write_text(text.replace('data="0.1625 -0.425 -0.3922 0.1333 0.0997 0.0996"', bad, 1))
        with pytest.raises(RobotModelError) as exc:
            analytic_ik(Robot.load(f))
        assert str(f) in str(exc.value) and "ur_dh" in str(exc.value) and "fix" in str(exc.value)
    f = tmp_path / "ur5e_noflange.xml"
    f.write_text(text.replace(f'<site name="{FLANGE_SITE}"', '<site name="other"', 1))
    with pytest.raises(RobotModelError, match=FLANGE_SITE):
        analytic_ik(Robot.load(f))
