"""``placement export``: each format round-trips the placement it was written from.

The CSV at t = 0 is q_start and follows the spline at the requested rate; the URDF's and
the xacro's origins rebuild the base pose to 1e-9; the JSON's Euler angles rebuild its
quaternion (scipy's independent ``from_euler``); an unknown suffix is one line naming the
supported ones.
"""

from __future__ import annotations

import csv
import json
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from placement.cli.main import main
from placement.cli.optimize import _floor_line
from placement.export.formats import export
from placement.export.frames import BaseFrame, euler_zyx, quat_from_euler_zyx_deg
from placement.export.joint_csv import sample
from placement.export.ros import urdf_root_link
from placement.fitness.evaluation import evaluate
from placement.fitness.trajectory import Placed
from placement.geometry.pose import Pose
from placement.geometry.rotations import euler_to_mat, quat_to_mat
from placement.scene.result import save_result
from placement.scene.scene import load_scene

from conftest import ROOT

PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
UR5E_URDF = ROOT / "tests" / "data" / "ur5e_urdf_scene.yaml"
DQ = np.array([0.0, 0.0, 0.0, 0.3, -0.2, 0.0])


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    """A result file of the pipe scene (a wrist-perturbed start: a tilted free base)."""
    scene = load_scene(PIPE)
    ev = evaluate(scene, evaluate(scene, dense=False).q_start + DQ, dense=False)
    assert ev.feasible
    res = {
        "scene": str(PIPE),
        "method": "ga",
        "seed": 0,
        "feasible": True,
        "ammvr": ev.ammvr,
        "q_start": ev.q_start.tolist(),
        "base": {"pos": ev.base_pos.tolist(), "quat": ev.base_quat.tolist()},
        "nodes": [n.to_dict() for n in ev.nodes],
    }
    path = save_result(tmp_path_factory.mktemp("export") / "pipe.json", res)
    return scene, ev, path


def _rpy_pose(xyz: str, rpy: str) -> tuple[np.ndarray, np.ndarray]:
    """A URDF origin as (pos, R): R = Rz(yaw) Ry(pitch) Rx(roll), by scipy (extrinsic xyz)."""
    pos = np.array([float(v) for v in xyz.split()])
    rot = Rotation.from_euler("xyz", [float(v) for v in rpy.split()]).as_matrix()
    return pos, rot


def test_csv_starts_at_q_start_and_samples_the_spline_at_the_rate(saved, tmp_path, capsys):
    scene, ev, path = saved
    out = tmp_path / "joints.csv"
    assert main(["export", str(path), "-o", str(out)]) == 0
    assert "2501 samples at 250 Hz over 10.000 s [rad]" in capsys.readouterr().out
    with out.open() as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["t", *scene.robot.joint_names]
    data = np.array(rows[1:], dtype=float)
    t, q = data[:, 0], data[:, 1:]
    assert np.allclose(np.diff(t), 1 / 250, atol=1e-12) and t[0] == 0.0
    assert t[-1] == pytest.approx(scene.speed_law.duration(scene.path.length))
    assert np.allclose(q[0], ev.q_start, atol=1e-9)  # the spline starts at q_s
    assert np.allclose(q[-1], ev.nodes[-1].q, atol=1e-9)  # and ends on the last node
    # Between: the spline passes through each node at its time (the nearest sample).
    times = scene.speed_law.time(np.array([n.s for n in ev.nodes]), scene.path.length)
    for n, tn in zip(ev.nodes, times, strict=True):
        k = round(float(tn) * 250)
        assert np.abs(q[k] - n.q).max() < 2e-3, n.s  # 2 ms from the node at most
    # Degrees at 125 Hz: every second row of the radians, in degrees.
    deg = tmp_path / "joints_deg.csv"
    assert main(["export", str(path), "-o", str(deg), "--rate", "125", "--degrees"]) == 0
    with deg.open() as f:
        rows_d = list(csv.reader(f))
    assert rows_d[0] == ["t", *(f"{n}_deg" for n in scene.robot.joint_names)]
    d = np.array(rows_d[1:], dtype=float)
    assert np.allclose(d[:, 0], t[::2]) and np.allclose(d[:, 1:], np.degrees(q[::2]), atol=1e-8)


def test_a_rate_that_is_no_multiple_ends_on_the_last_configuration(saved):
    scene, ev, _ = saved
    placed = Placed(ev.q_start, Pose.from_quat(ev.base_pos, ev.base_quat), ev.nodes)
    t, q = sample(scene, [placed], rate=3.0)  # 10 s: samples 0 .. 10 s every 1/3 s
    assert len(t) == 31 and t[-1] == pytest.approx(10.0)
    t, q = sample(scene, [placed], rate=0.75)  # 10 s is no multiple of 1/0.75 s
    assert len(t) == 9 and t[-1] >= 10.0 and np.allclose(q[-1], ev.nodes[-1].q)
    assert main(["export", "x.json", "-o", "x.csv", "--rate", "0"]) == 2


def test_urdf_origin_reproduces_the_base_pose(saved, tmp_path):
    scene, ev, path = saved
    out = tmp_path / "base.urdf"
    assert main(["export", str(path), "-o", str(out)]) == 0
    root = ET.parse(out).getroot()
    (joint,) = root.findall("joint")
    assert joint.get("type") == "fixed"
    assert joint.find("parent").get("link") == "world"
    assert joint.find("child").get("link") == scene.robot.base_body
    assert {e.get("name") for e in root.findall("link")} == {"world", scene.robot.base_body}
    o = joint.find("origin")
    pos, rot = _rpy_pose(o.get("xyz"), o.get("rpy"))
    assert np.abs(pos - ev.base_pos).max() < 1e-9
    assert np.abs(rot - quat_to_mat(ev.base_quat)).max() < 1e-9
    assert abs(quat_to_mat(ev.base_quat)[2, 2] - 1) > 1e-3  # a tilted base: all three angles


def test_xacro_macro_holds_the_origin(saved, tmp_path):
    scene, ev, path = saved
    out = tmp_path / "base.xacro"
    assert main(["export", str(path), "-o", str(out)]) == 0
    ns = {"xacro": "http://www.ros.org/wiki/xacro"}
    root = ET.parse(out).getroot()
    props = {p.get("name"): p.get("value") for p in root.findall("xacro:property", ns)}
    (macro,) = root.findall("xacro:macro", ns)
    assert macro.get("name") == "placement_base"
    assert f"child:={scene.robot.base_body}" in macro.get("params")
    origin = macro.find("joint/origin")
    assert origin.get("xyz") == "${placement_base_xyz}"
    assert origin.get("rpy") == "${placement_base_rpy}"
    pos, rot = _rpy_pose(props["placement_base_xyz"], props["placement_base_rpy"])
    assert np.abs(pos - ev.base_pos).max() < 1e-9
    assert np.abs(rot - quat_to_mat(ev.base_quat)).max() < 1e-9


def test_json_euler_angles_rebuild_the_quaternion(saved, tmp_path):
    scene, ev, path = saved
    out = tmp_path / "base.json"
    assert main(["export", str(path), "-o", str(out)]) == 0
    d = json.loads(out.read_text())
    b = d["base"]
    assert "Z-Y'-X''" in b["convention"] and "(w, x, y, z)" in b["convention"]
    assert d["base_link"] == scene.robot.base_body
    e = b["euler_zyx_deg"]
    xyzw = Rotation.from_euler("ZYX", [e["a_z"], e["b_y"], e["c_x"]], degrees=True).as_quat()
    wxyz = np.roll(xyzw, 1)
    q = np.array(b["quat_wxyz"])
    assert min(np.abs(wxyz - q).max(), np.abs(wxyz + q).max()) < 1e-9
    assert np.allclose(q, ev.base_quat * np.sign(ev.base_quat[0]), atol=1e-12)
    assert np.allclose(b["xyz_mm"], ev.base_pos * 1e3, atol=1e-9)
    m = np.array(b["matrix"])
    assert np.allclose(m[:3, :3], quat_to_mat(q), atol=1e-12) and np.allclose(m[:3, 3], b["pos_m"])
    assert np.allclose(m[3], [0, 0, 0, 1])
    assert "floor" not in b  # a tilted base has no floor yaw


def test_euler_zyx_inverts_the_zyx_convention_including_gimbal_lock():
    rng = np.random.default_rng(0)
    angles = rng.uniform([-np.pi, -np.pi / 2, -np.pi], [np.pi, np.pi / 2, np.pi], (200, 3))
    angles[:3, 1] = [np.pi / 2, -np.pi / 2, np.pi / 2 - 1e-13]  # at and next to the lock
    for a in angles:
        r = euler_to_mat(a, "zyx")
        assert np.abs(euler_to_mat(euler_zyx(r), "zyx") - r).max() < 1e-9, a
    q = BaseFrame.from_pose(Pose(np.zeros(3), euler_to_mat(angles[5], "zyx"))).quat
    assert np.allclose(quat_from_euler_zyx_deg(np.degrees(angles[5])), q, atol=1e-12)


def test_floor_base_yaw_and_the_optimize_summary_line():
    yaw = np.radians(-6.25)
    quat = np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])
    frame = BaseFrame.from_pos_quat(np.array([0.1, -0.6, 0.0]), quat)
    assert frame.floor_yaw_deg == pytest.approx(-6.25, abs=1e-12)
    assert frame.to_dict()["floor"]["yaw_deg"] == pytest.approx(-6.25, abs=1e-12)
    (line,) = _floor_line(frame.pos, quat)
    assert line == "floor base  x 0.1000, y -0.6000, z 0.0000 m, yaw -6.250 deg"
    tilted = np.array([np.cos(0.1), np.sin(0.1), 0.0, 0.0])
    assert _floor_line(frame.pos, tilted) == []


def test_unknown_suffix_lists_the_supported_ones(saved, tmp_path, capsys):
    _, _, path = saved
    assert main(["export", str(path), "-o", str(tmp_path / "base.txt")]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and err.startswith("placement: error: -o:")
    assert ".csv, .urdf, .xacro, .json" in err
    assert not (tmp_path / "base.txt").exists()


def test_urdf_of_a_urdf_robot_is_its_description_with_the_world_joint(tmp_path):
    scene = load_scene(UR5E_URDF)
    base = Pose(np.array([-0.4, 0.1, 0.02]), euler_to_mat(np.array([0.7, 0.05, -0.1]), "zyx"))
    out, what = export(scene, [Placed(np.zeros(6), base, [])], tmp_path / "placed.urdf", source="t")
    assert what == "ur5e.urdf with a fixed joint world -> base_link"
    own = ET.parse(scene.robot.model_path).getroot()
    root = ET.parse(out).getroot()
    links = [e.get("name") for e in root.findall("link")]
    assert links == ["world", *(e.get("name") for e in own.findall("link"))]
    assert len(root.findall("joint")) == len(own.findall("joint")) + 1
    assert urdf_root_link(out) == "world"
    joint = root.find("joint")
    assert joint.find("child").get("link") == urdf_root_link(scene.robot.model_path)
    pos, rot = _rpy_pose(joint.find("origin").get("xyz"), joint.find("origin").get("rpy"))
    assert np.abs(pos - base.pos).max() < 1e-9 and np.abs(rot - base.rot).max() < 1e-9
