"""Scene files: the public contract, and one-line errors naming the file, field and fix."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from placement import load_scene
from placement.errors import SceneError

from conftest import ROOT, SCENES


@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_the_public_contract(path):
    scene = load_scene(path)
    assert scene.path.length > 0
    pos, quat = scene.path.pose(0.5 * scene.path.length)
    assert pos.shape == (3,) and quat.shape == (4,)
    assert abs(np.linalg.norm(quat) - 1.0) < 1e-12
    assert scene.path.twist(0.1).shape == (6,)
    assert scene.robot.model_path.is_file() and scene.robot.site == "tcp"
    assert 0 < scene.tolerance.position < 0.01 and 0 < scene.tolerance.orientation < 0.1


def test_paper_scene_is_the_paper_experiment():
    scene = load_scene(ROOT / "scenes" / "paper_puma560.yaml")
    assert abs(scene.path.length - 5.0) < 0.05  # about 5 m
    assert scene.speed_law.duration(scene.path.length) == pytest.approx(5.0)  # in 5 s
    assert scene.tolerance.position == pytest.approx(1e-3)
    assert scene.tolerance.orientation == pytest.approx(np.radians(0.1))
    r0, r1 = scene.path.rotation(0.0), scene.path.rotation(scene.path.length)
    assert np.degrees(np.arccos((np.trace(r0.T @ r1) - 1) / 2)) > 10  # orientation changes


def _write(tmp_path, raw) -> str:
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(raw))
    return p


def _base_raw():
    raw = yaml.safe_load((ROOT / "scenes" / "paper_puma560.yaml").read_text())
    raw["robot"]["model"] = str(ROOT / "models" / "puma560_paper" / "puma560.xml")
    raw.pop("workcell", None)
    return raw


CASES = [
    (lambda r: r.pop("robot"), "robot: missing"),
    (lambda r: r.update(tolerence={}), "tolerence: unknown key"),
    (lambda r: r["tolerance"].update(position_mm=-1), "tolerance.position_mm: must be > 0"),
    (lambda r: r["tolerance"].update(position=0.001), "given together"),
    (lambda r: r["robot"].update(model="nope.xml"), "robot.model: file"),
    (lambda r: r["robot"].update(site="flange2"), "no site named 'flange2'"),
    (lambda r: r["robot"].update(ik="magic"), "robot.ik: unknown solver"),
    (lambda r: r.update(base={"q_start_deg": [1, 2, 3]}), "base.q_start_deg: must be a list of 6"),
    (lambda r: r["base"].update(branch="up-up-up"), "base.branch: unknown branch"),
    (lambda r: r["mvr"].update(wx=[1, 1, 1, 1, 1, 0]), "mvr.wx: entries must be > 0"),
    (lambda r: r["checks"].update(max_nodes=0), "checks.max_nodes: must be an integer"),
    (lambda r: r["speed"].update(duration=-5), "speed"),
    (lambda r: r["path"]["curve"].update(radius="big"), "path.curve.radius"),
]


@pytest.mark.parametrize(("edit", "fragment"), CASES, ids=[c[1] for c in CASES])
def test_bad_scenes_give_one_line_naming_file_field_and_fix(tmp_path, edit, fragment):
    raw = _base_raw()
    edit(raw)
    path = _write(tmp_path, raw)
    with pytest.raises(SceneError) as info:
        load_scene(path)
    msg = str(info.value)
    assert fragment in msg
    assert str(path) in msg and "fix:" in msg and "\n" not in msg


def test_invalid_yaml_and_missing_file(tmp_path):
    p = tmp_path / "broken.yaml"
    p.write_text("robot: [unclosed\n")
    with pytest.raises(SceneError, match=r"broken\.yaml: line \d+: not valid YAML"):
        load_scene(p)
    with pytest.raises(SceneError, match="scene file not found"):
        load_scene(tmp_path / "missing.yaml")


@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_shipped_placed_mjcf_matches_the_scene_placement(path):
    """`placement optimize` wrote <scene>.placed.xml beside each shipped scene."""
    import mujoco

    from placement import evaluate
    from placement.scene.placed_mjcf import placed_names

    placed = path.with_name(path.stem + ".placed.xml")
    assert placed.is_file()
    scene = load_scene(path)
    ev = evaluate(scene)
    model = mujoco.MjModel.from_xml_path(str(placed))
    data = mujoco.MjData(model)
    joints, site_name = placed_names(scene)  # the robot's names, prefixed in the cell
    jid = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in joints]
    data.qpos[model.jnt_qposadr[jid]] = ev.q_start
    mujoco.mj_kinematics(model, data)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site_name)
    pos, quat = scene.path.pose(0.0)
    np.testing.assert_allclose(data.site_xpos[site], pos, atol=1e-9)
    rot = data.site_xmat[site].reshape(3, 3)
    from placement.geometry.rotations import quat_to_mat

    np.testing.assert_allclose(rot, quat_to_mat(quat), atol=1e-9)
