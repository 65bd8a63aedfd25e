"""A robot given as URDF: what MuJoCo compiles, what placement adds, and a run end to end.

tests/data/ur5e.urdf is a UR5e written for these tests from UR's published DH; the scene
tests/data/ur5e_urdf_scene.yaml adds a TCP on its ``flange`` link.
"""

from __future__ import annotations

import os
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from placement import api
from placement.errors import RobotModelError, SceneError
from placement.fitness.evaluation import evaluate_with_base
from placement.geometry.pose import Pose
from placement.geometry.rotations import rot_z
from placement.robot.kinematics import ChainKinematics, MujocoKinematics
from placement.robot.model import Robot, ToolFrame
from placement.scene.scene import load_scene

from conftest import TETRA_OBJ

DATA = Path(__file__).resolve().parent / "data"
URDF = DATA / "ur5e.urdf"
SCENE = DATA / "ur5e_urdf_scene.yaml"
# UR5e DH rows (d [m], a [m], alpha [rad]), as the URDF's header says.
DH = [
    (0.1625, 0.0, np.pi / 2),
    (0.0, -0.425, 0.0),
    (0.0, -0.3922, 0.0),
    (0.1333, 0.0, np.pi / 2),
    (0.0997, 0.0, -np.pi / 2),
    (0.0996, 0.0, 0.0),
]
TOOL_Z = 0.12


def dh_forward(q: np.ndarray) -> np.ndarray:
    """Standard DH T = prod Rz(q) Tz(d) Tx(a) Rx(alpha), then the tool along z6 (4 x 4)."""
    t = np.eye(4)
    for qi, (d, a, al) in zip(q, DH, strict=True):
        c, s, ca, sa = np.cos(qi), np.sin(qi), np.cos(al), np.sin(al)
        t = t @ np.array(
            [[c, -s * ca, s * sa, a * c], [s, c * ca, -c * sa, a * s], [0, sa, ca, d], [0, 0, 0, 1]]
        )
    tool = np.eye(4)
    tool[2, 3] = TOOL_Z
    return t @ tool


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot.load(URDF, tool=ToolFrame("flange", np.array([0.0, 0.0, TOOL_Z])))


def test_the_urdf_kinematics_is_the_dh_chain(robot):
    q = np.random.default_rng(0).uniform(robot.lower, robot.upper, (200, 6))
    ref = MujocoKinematics(robot)
    chain = ChainKinematics(robot).forward(q)
    for i in range(len(q)):
        t = dh_forward(q[i])
        pose = ref.forward(q[i])
        np.testing.assert_allclose(pose.pos, t[:3, 3], atol=1e-9)
        np.testing.assert_allclose(pose.rot, t[:3, :3], atol=1e-9)
        np.testing.assert_allclose(chain.pos[i], t[:3, 3], atol=1e-9)
    assert robot.base_body == "base_link"  # the root link, by default


def test_limits_come_from_the_urdf(robot):
    np.testing.assert_allclose(robot.speed_limits, np.full(6, np.pi))
    np.testing.assert_allclose(robot.torque_limits, [150, 150, 150, 28, 28, 28])
    np.testing.assert_allclose(robot.lower[2], -np.pi)
    np.testing.assert_allclose(robot.upper[0], 2 * np.pi)
    np.testing.assert_array_equal(robot.keyframe("home"), np.zeros(6))


def test_the_completed_urdf_holds_home_without_warnings(robot):
    m = robot.model
    assert m.nu == 6 and m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    for _ in range(1000):
        mujoco.mj_step(m, d)
    assert all(w.number == 0 for w in d.warning)
    assert np.abs(d.qpos).max() < 0.01  # the servos hold home under gravity


def _edited(tmp_path: Path, old: str, new: str) -> Path:
    text = URDF.read_text()
    assert old in text
    out = tmp_path / "arm.urdf"
    out.write_text(text.replace(old, new, 1))
    return out


@pytest.mark.parametrize(
    ("old", "new", "words"),
    [
        ('effort="150" velocity="3.141592653589793"/>', 'effort="150"/>', "joint-speed limit"),
        ('type="revolute">', 'type="continuous">', "has no range"),
        ("<robot ", "<robot <", "cannot read"),
        ('velocity="3.141592653589793"', 'velocity="fast"', "not a number"),
    ],
)
def test_bad_urdf_gives_one_clear_line(tmp_path, old, new, words):
    with pytest.raises(RobotModelError) as err:
        Robot.load(_edited(tmp_path, old, new), tool=ToolFrame("flange"))
    msg = str(err.value)
    assert words in msg and "\n" not in msg and "arm.urdf" in msg


def test_a_missing_tcp_link_or_site_is_named(tmp_path):
    with pytest.raises(RobotModelError, match=r"no link named 'tool9'.*flange"):
        Robot.load(URDF, tool=ToolFrame("tool9"))
    with pytest.raises(RobotModelError, match=r"no site named 'tcp'.*robot.tcp"):
        Robot.load(URDF)


def test_the_scene_reads_robot_tcp(tmp_path):
    scene = load_scene(SCENE)
    assert scene.ik == "newton" and scene.closed_form is None
    assert scene.robot.tool is not None and scene.robot.tool.link == "flange"
    bad = tmp_path / "s.yaml"
    bad.write_text(
        SCENE.read_text()
        .replace("model: ur5e.urdf", f"model: {URDF}")
        .replace("tcp: {link: flange,", "tcp: {lnk: flange,")
    )
    with pytest.raises(SceneError, match=r"robot\.tcp\.lnk"):
        load_scene(bad)


def test_a_urdf_robot_evaluates_optimizes_and_validates(tmp_path):
    scene = load_scene(SCENE)
    # A hand-placed base 0.45 m from the circle's centre, then the default search.
    base = Pose(np.array([-0.45, 0.0, 0.0]), rot_z(0.0))
    ev = evaluate_with_base(scene, base)
    assert ev.feasible, ev.reason
    assert len(ev.nodes) >= 3
    assert ev.max_position_deviation <= scene.tolerance.position
    assert ev.max_orientation_deviation <= scene.tolerance.orientation
    res = api.optimize(scene, samples=600, starts=3, seed=0)
    assert res.best.evaluation.feasible
    assert res.best.evaluation.ammvr >= ev.ammvr  # the search does no worse than by hand
    report = api.validate(scene, res)
    assert report.passed, report


# ------------------------------------------------------- robot files as they come (issue 20)

ARM6 = DATA / "arm6.urdf"
LINK1_GEOMETRY = '<cylinder radius="0.05" length="0.12"/>'
PACKAGE_MESH = '<mesh filename="package://mydesc/meshes/tetra.obj"/>'
LINK7 = """
  <link name="link7">
    <inertial><mass value="0.05"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/><child link="link7"/>
    <origin xyz="0.05 0.01 0" rpy="0.1 0.2 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="5" velocity="2"/>
  </joint>
</robot>"""


def _arm6_with_package_mesh(urdf: Path, package: Path | None) -> Path:
    """arm6.urdf at ``urdf``, link1's collision a ``package://mydesc`` mesh, the package's
    mesh written under ``package`` (when given)."""
    text = ARM6.read_text()
    assert text.count(LINK1_GEOMETRY) == 1
    urdf.parent.mkdir(parents=True, exist_ok=True)
    urdf.write_text(text.replace(LINK1_GEOMETRY, PACKAGE_MESH))
    if package is not None:
        (package / "meshes").mkdir(parents=True, exist_ok=True)
        (package / "meshes" / "tetra.obj").write_text(TETRA_OBJ)
    return urdf


def _mesh_file(robot: Robot) -> Path:
    spec = robot.spec()
    files = [m.file for m in spec.meshes]
    assert len(files) == 1 and robot.model.nmesh == 1
    return Path(files[0])


@pytest.mark.parametrize(
    "layout",
    ["ros", "pybullet"],
)
def test_package_uris_resolve_beside_or_above_the_urdf(tmp_path, layout, monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    if layout == "ros":  # <ws>/src/mydesc/urdf/arm.urdf, the package holds the URDF
        package = tmp_path / "ws" / "src" / "mydesc"
        urdf = package / "urdf" / "arm.urdf"
    else:  # pybullet_data: arm.urdf beside mydesc/
        package = tmp_path / "data" / "mydesc"
        urdf = tmp_path / "data" / "arm.urdf"
    _arm6_with_package_mesh(urdf, package)
    robot = Robot.load(urdf, tool=ToolFrame("link6"))
    assert _mesh_file(robot) == package / "meshes" / "tetra.obj"
    assert robot.n == 6


def test_package_uris_resolve_from_ros_package_path_then_the_scene(tmp_path, monkeypatch):
    urdf = _arm6_with_package_mesh(tmp_path / "robot" / "arm.urdf", None)
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    with pytest.raises(RobotModelError) as err:
        Robot.load(urdf, tool=ToolFrame("link6"))
    msg = str(err.value)
    assert "'mydesc'" in msg and "robot.packages: {mydesc:" in msg and "ROS_PACKAGE_PATH" in msg
    assert "\n" not in msg
    # ROS_PACKAGE_PATH: a workspace with the package one level down.
    on_path = tmp_path / "ros" / "share" / "mydesc"
    _arm6_with_package_mesh(tmp_path / "unused.urdf", on_path)
    monkeypatch.setenv("ROS_PACKAGE_PATH", f"{tmp_path / 'nothing'}{os.pathsep}{tmp_path / 'ros'}")
    assert _mesh_file(Robot.load(urdf, tool=ToolFrame("link6"))).parent.parent == on_path
    # The scene's robot.packages (relative to the scene) wins, under any folder name.
    elsewhere = tmp_path / "vendor" / "desc_v2"
    _arm6_with_package_mesh(tmp_path / "unused.urdf", elsewhere)
    scene = tmp_path / "cell" / "s.yaml"
    raw = yaml.safe_load((DATA / "arm6_scene.yaml").read_text())
    raw["robot"]["model"] = "../robot/arm.urdf"
    raw["robot"]["packages"] = {"mydesc": "../vendor/desc_v2"}
    scene.parent.mkdir()
    scene.write_text(yaml.safe_dump(raw))
    loaded = load_scene(scene)
    assert _mesh_file(loaded.robot).parent.parent == elsewhere
    raw["robot"]["packages"] = {"mydesc": "../vendor/missing"}
    scene.write_text(yaml.safe_dump(raw))
    with pytest.raises(SceneError, match=r"robot\.model: .*robot\.packages\.mydesc: folder .*"):
        load_scene(scene)


def test_inertias_mujoco_refuses_are_balanced_with_a_note(tmp_path):
    text = ARM6.read_text()
    good = 'ixx="0.012775" ixy="0" ixz="0" iyy="0.012775" iyz="0" izz="0.0017212"'
    assert text.count(good) == 1
    bad = tmp_path / "arm.urdf"
    bad.write_text(text.replace(good, 'ixx="0.03" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"'))
    with pytest.raises(ValueError, match="balanceinertia"):
        mujoco.MjSpec.from_file(str(bad)).compile()  # what the file does to MuJoCo alone
    robot = Robot.load(bad, tool=ToolFrame("link6"))
    assert len(robot.notes) == 1 and "link2" in robot.notes[0] and "\n" not in robot.notes[0]
    assert "balanceinertia" in robot.notes[0] and "link1" not in robot.notes[0]
    body = mujoco.mj_name2id(robot.model, mujoco.mjtObj.mjOBJ_BODY, "link2")
    np.testing.assert_allclose(robot.model.body_inertia[body], (0.032 / 3) * np.ones(3))
    assert Robot.load(ARM6, tool=ToolFrame("link6")).notes == ()


def test_extra_joints_are_locked_at_their_value(tmp_path):
    from placement.robot.urdf import ModelOptions

    urdf7 = tmp_path / "arm7.urdf"
    urdf7.write_text(ARM6.read_text().replace("</robot>", LINK7))
    tool = ToolFrame("link7", np.array([0.05, 0.0, 0.02]))
    free = Robot.load(urdf7, tool=tool)
    assert free.n == 7
    locked = Robot.load(urdf7, tool=tool, options=ModelOptions.of(locked_joints={"joint7": 0.3}))
    assert locked.n == 6 and locked.joint_names == [f"joint{i}" for i in range(1, 7)]
    rng = np.random.default_rng(7)
    checked = 0
    for q in rng.uniform(locked.lower, locked.upper, size=(20, 6)) * 0.5:
        a = MujocoKinematics(free).forward(np.append(q, 0.3))
        b = MujocoKinematics(locked).forward(q)
        np.testing.assert_allclose(b.pos, a.pos, atol=1e-12)
        np.testing.assert_allclose(b.rot, a.rot, atol=1e-12)
        checked += 1
    assert checked == 20
    with pytest.raises(RobotModelError, match=r"locked_joints\.joint7: 1\.5 lies outside"):
        Robot.load(urdf7, tool=tool, options=ModelOptions.of(locked_joints={"joint7": 1.5}))
    with pytest.raises(RobotModelError, match=r"no joint named 'joint9'"):
        Robot.load(urdf7, tool=tool, options=ModelOptions.of(locked_joints={"joint9": 0.0}))
    # In a scene: 7 joints are refused with the fix; locked_joints makes it a 6-joint arm.
    raw = yaml.safe_load((DATA / "arm6_scene.yaml").read_text())
    raw["robot"] = {"model": str(urdf7), "ik": "newton", "tcp": {"link": "link7"}}
    scene = tmp_path / "s.yaml"
    scene.write_text(yaml.safe_dump(raw))
    with pytest.raises(SceneError, match=r"7 joints.*robot\.locked_joints: \{joint7: 0\.0\}"):
        load_scene(scene)
    raw["robot"]["locked_joints"] = {"joint7": 0.0}
    scene.write_text(yaml.safe_dump(raw))
    assert load_scene(scene).robot.n == 6


# --------------------------------------------- the xArm6 of pybullet's data, with no edits


def _xarm6_scene(tmp_path: Path) -> Path:
    """A scene on pybullet_data's xArm6 URDF as installed (no edits): a 270 deg circle of
    80 mm radius at 50 mm/s, the tool pointing down; floor search in front of it."""
    pybullet_data = pytest.importorskip("pybullet_data")
    urdf = Path(pybullet_data.getDataPath()) / "xarm" / "xarm6_robot.urdf"
    raw = yaml.safe_load((DATA / "arm6_scene.yaml").read_text())
    raw.pop("base")
    raw["name"] = "xarm6_pybullet"
    raw["robot"] = {
        "model": str(urdf),
        "ik": "newton",
        "tcp": {"link": "link6", "pos": [0, 0, 0.05]},
    }
    raw["optimizer"] = {
        "method": "multistart",
        "mode": "floor",
        "seed": 1,
        "floor": {"height": 0.0, "region": {"box": {"x": [-0.3, 0.1], "y": [-0.4, 0.4]}}},
    }
    out = tmp_path / "xarm6.yaml"
    out.write_text(yaml.safe_dump(raw, sort_keys=False))
    return out


def test_the_pybullet_xarm6_loads_as_installed(tmp_path):
    scene = load_scene(_xarm6_scene(tmp_path))
    assert scene.robot.n == 6 and scene.robot.model.nmesh == 7  # the collision hulls
    assert len(scene.robot.notes) == 1 and "link2" in scene.robot.notes[0]
    ev = evaluate_with_base(scene, Pose(np.array([-0.0179, -0.1286, 0.0]), rot_z(-1.64)))
    assert ev.feasible, ev.reason


@pytest.mark.slow
def test_the_pybullet_xarm6_optimizes_to_a_placement_that_validates(tmp_path):
    """``placement optimize`` on the unedited xArm6 writes a placement that ``placement
    validate`` passes (issue 16: every placement failed closed_loop; issue 20: the URDF
    did not compile)."""
    import subprocess
    import sys

    scene = _xarm6_scene(tmp_path)
    out = tmp_path / "xarm6_opt.yaml"
    root = Path(__file__).resolve().parents[1]
    run = subprocess.run(
        [sys.executable, "-m", "placement.cli", "optimize", str(scene), "--output", str(out),
         "--result", str(tmp_path / "r.json"), "--samples", "300", "--starts", "2", "--quiet"],
        cwd=root, capture_output=True, text=True, timeout=1200,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr[-2000:]
    assert "balanceinertia" in run.stderr
    check = subprocess.run(
        [sys.executable, "-m", "placement.cli", "validate", str(out)],
        cwd=root, capture_output=True, text=True, timeout=1200,
    )  # fmt: skip
    assert check.returncode == 0, check.stdout[-3000:]
    assert "closed_loop          pass" in check.stdout and check.stdout.rstrip().endswith("PASS")


def test_a_locked_joint_of_an_mjcf_leaves_its_keyframe_and_actuator(tmp_path):
    """In an MJCF, a locked joint's keyframe entries and actuator go with it."""
    from placement.robot.urdf import ModelOptions

    chain = "".join(
        f'<body name="l{i}" pos="0 0 0.1"><joint name="j{i}" axis="0 {i % 2} {1 - i % 2}" '
        f'range="-2 2"/><geom size="0.02" mass="0.1"/>'
        for i in range(1, 8)
    )
    motors = "".join(f'<motor name="m{i}" joint="j{i}"/>' for i in range(1, 8))
    xml = (
        '<mujoco><custom><numeric name="joint_speed_limits" data="1 1 1 1 1 1"/></custom>'
        f'<worldbody><body name="base">{chain}<site name="tcp" pos="0 0 0.05"/>'
        + "</body>"
        * 8
        + f"</worldbody><actuator>{motors}</actuator><keyframe>"
        '<key name="home" qpos="0 0.1 0.2 0.3 0.4 0.5 0.7" ctrl="1 2 3 4 5 6 7"/>'
        "</keyframe></mujoco>"
    )
    (tmp_path / "a7.xml").write_text(xml)
    robot = Robot.load(tmp_path / "a7.xml", options=ModelOptions.of(locked_joints={"j4": 0.3}))
    assert robot.joint_names == ["j1", "j2", "j3", "j5", "j6", "j7"]
    np.testing.assert_allclose(robot.keyframe(), [0.0, 0.1, 0.2, 0.4, 0.5, 0.7])
    names = [mujoco.mj_id2name(robot.model, mujoco.mjtObj.mjOBJ_ACTUATOR, i) for i in range(6)]
    assert names == ["m1", "m2", "m3", "m5", "m6", "m7"]
    np.testing.assert_allclose(robot.model.key_ctrl[0], [1, 2, 3, 5, 6, 7])
