"""Scene assembly: the robot attached in the workcell at the base pose, the path drawn."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from placement.cell.workcell import PATH_GROUP, WorkcellConfig, assemble, load_cell
from placement.errors import CellError, SceneError
from placement.fitness.evaluation import evaluate
from placement.geometry.pose import Pose
from placement.geometry.rotations import quat_to_mat
from placement.scene.scene import load_scene, scene_from_dict

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ["pipe_weld_puma560.yaml", "paper_puma560.yaml"]


def _placement(scene):
    ev = evaluate(scene, dense=False)
    assert ev.feasible
    return ev, Pose.from_quat(ev.base_pos, ev.base_quat)


def _scene_with(name: str, tmp_path: Path, **changes):
    """A shipped scene with top-level keys changed (None deletes), anchored in scenes/."""
    file = ROOT / "scenes" / name
    raw = yaml.safe_load(file.read_text())
    for k, v in changes.items():
        if v is None:
            raw.pop(k, None)
        else:
            raw[k] = v
    return scene_from_dict(raw, file)


def _assert_tcp_on_path_start(scene, cell, q_start):
    tcp = cell.tcp(q_start)
    pos, quat = scene.path.pose(0.0)
    np.testing.assert_allclose(tcp.pos, pos, atol=1e-9)
    np.testing.assert_allclose(tcp.rot, quat_to_mat(quat), atol=1e-9)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_cells_compile_and_tcp_starts_on_the_path(name):
    scene = load_scene(ROOT / "scenes" / name)
    assert scene.workcell.model is not None, "shipped scenes name their workcell"
    ev, base = _placement(scene)
    cell = assemble(scene, base, nodes=ev.nodes)
    assert cell.model.nq == scene.robot.n  # the cell itself has no joints
    assert {"front", "overview"} <= set(cell.cameras)
    _assert_tcp_on_path_start(scene, cell, ev.q_start)
    # The base body sits at the base pose in the world.
    data = cell.make_data(ev.q_start)
    bid = mujoco.mj_name2id(cell.model, mujoco.mjtObj.mjOBJ_BODY, cell.base_body)
    np.testing.assert_allclose(data.xpos[bid], base.pos, atol=1e-12)
    np.testing.assert_allclose(data.xmat[bid].reshape(3, 3), base.rot, atol=1e-12)
    # The assembled spec round-trips through XML.
    assert "robot/" in cell.spec.to_xml()


def test_pipe_cell_geometry_and_mount():
    scene = load_scene(ROOT / "scenes" / "pipe_weld_puma560.yaml")
    _, base = _placement(scene)
    cell = assemble(scene, base)
    m = cell.model
    pipe = m.geom("pipe_collision")
    assert pipe.size[0] == pytest.approx(0.05715)
    data = cell.make_data()
    np.testing.assert_allclose(data.geom_xpos[pipe.id], [0.55, 0.0, 0.30], atol=1e-12)
    axis = data.geom_xmat[pipe.id].reshape(3, 3)[:, 2]
    np.testing.assert_allclose(np.abs(axis), [0.0, 1.0, 0.0], atol=1e-12)
    # The seam lies on the pipe surface.
    pts = scene.path.position(np.linspace(0.0, scene.path.length, 20))
    r = np.hypot(pts[:, 0] - 0.55, pts[:, 2] - 0.30)
    np.testing.assert_allclose(r, 0.05715, atol=1e-9)
    # Visual and collision classes as in the robot.
    assert m.geom("wall").contype == 0 and m.geom("wall").conaffinity == 0
    assert m.geom("wall_collision").contype == 1 and m.geom("wall_collision").group == 3
    # The robot hangs from the cell's mount, its base body at the placement's base pose.
    assert cell.mount == "robot_mount"
    bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, cell.base_body)
    np.testing.assert_allclose(data.xpos[bid], base.pos, atol=1e-12)
    np.testing.assert_allclose(data.xmat[bid].reshape(3, 3), base.rot, atol=1e-12)


def test_path_is_visual_only_and_nodes_are_marked():
    scene = load_scene(ROOT / "scenes" / "pipe_weld_puma560.yaml")
    ev, base = _placement(scene)
    cell = assemble(scene, base, nodes=ev.nodes, path_samples=50)
    m = cell.model
    body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, cell.path_body)
    assert m.body_parentid[body] == 0
    geoms = np.nonzero(m.geom_bodyid == body)[0]
    assert len(geoms) == 49 + 2 * len(ev.nodes)
    assert np.all(m.geom_contype[geoms] == 0) and np.all(m.geom_conaffinity[geoms] == 0)
    assert np.all(m.geom_group[geoms] == PATH_GROUP)
    assert len(cell.path_geoms) == 49
    assert len(cell.node_geoms) == len(ev.nodes)
    data = cell.make_data()
    for name, node in zip(cell.node_geoms, ev.nodes, strict=True):
        np.testing.assert_allclose(
            data.geom_xpos[m.geom(name).id], scene.path.position(node.s), atol=1e-12
        )
    # The path colour differs from every robot and cell geom.
    path_rgba = m.geom_rgba[m.geom(cell.path_geoms[0]).id]
    others = [g for g in range(m.ngeom) if m.geom_bodyid[g] != body]
    assert not any(np.allclose(m.geom_rgba[g], path_rgba) for g in others)
    # Without nodes: no spheres.
    assert assemble(scene, base).node_geoms == []


def test_default_world_without_workcell(tmp_path):
    scene = _scene_with("paper_puma560.yaml", tmp_path, workcell=None)
    assert scene.workcell.model is None
    ev, base = _placement(scene)
    cell = assemble(scene, base, nodes=ev.nodes)
    assert cell.cell_file is None and cell.cameras == []
    assert cell.model.geom("floor").type == mujoco.mjtGeom.mjGEOM_PLANE
    _assert_tcp_on_path_start(scene, cell, ev.q_start)


def test_mount_on_a_moved_body_composes_to_the_world_base_pose(tmp_path):
    cell_xml = tmp_path / "cell.xml"
    cell_xml.write_text(
        '<mujoco><compiler angle="degree"/><worldbody>'
        '<body name="stand" pos="1 2 0.3" euler="10 20 30">'
        '<geom type="box" size="0.1 0.1 0.1" contype="0" conaffinity="0"/>'
        '<site name="mount" pos="0 0 0.5" euler="0 0 45"/>'
        '<frame name="plate" pos="0.2 0 0" euler="0 0 -30"/>'
        "</body></worldbody></mujoco>"
    )
    for frame in ("mount", "plate"):
        scene = _scene_with(
            "pipe_weld_puma560.yaml", tmp_path, workcell={"model": str(cell_xml), "frame": frame}
        )
        ev, base = _placement(scene)
        cell = assemble(scene, base, nodes=ev.nodes)
        _assert_tcp_on_path_start(scene, cell, ev.q_start)
        bid = mujoco.mj_name2id(cell.model, mujoco.mjtObj.mjOBJ_BODY, cell.base_body)
        assert cell.model.body_parentid[bid] == cell.model.body("stand").id
        assert not np.allclose(cell.mount_offset.pos, 0.0)


@pytest.mark.parametrize(
    ("section", "fragment"),
    [
        ({"model": "../models/cells/pipe_cell.xml", "colour": 1}, "workcell.colour: unknown key"),
        ({"frame": "robot_mount"}, "workcell.model: missing"),
        ({"model": "../models/cells/nope.xml"}, "workcell.model: file"),
        ({"model": "../models/cells/pipe_cell.xml", "frame": "nope"}, "workcell.frame: no site"),
        ({"model": "../models/cells/pipe_cell.xml", "frame": 3}, "workcell.frame: must be"),
        ("pipe_cell.xml", "workcell: must be a mapping"),
        ({"model": "paper_puma560.yaml"}, "workcell.model: /"),
        ({"model": "paper_puma560.yaml"}, "MuJoCo cannot load the workcell"),
    ],
)
def test_bad_workcell_sections_name_the_field(tmp_path, section, fragment):
    # Loading checks the section and parses the cell (a frame that is not in it, a file
    # MuJoCo rejects): the scene layer names the field of the cell layer's error.
    with pytest.raises(SceneError, match="fix:") as info:
        _scene_with("pipe_weld_puma560.yaml", tmp_path, workcell=section)
    assert fragment in str(info.value)
    assert "pipe_weld_puma560.yaml" in str(info.value)
    assert "\n" not in str(info.value)


def test_the_cell_layer_raises_cell_errors_that_name_the_cell_file(tmp_path):
    """Below the scene layer: a CellError naming the cell file and the field, no scene."""
    import pickle

    cell = ROOT / "models" / "cells" / "pipe_cell.xml"
    with pytest.raises(CellError) as info:
        load_cell(WorkcellConfig(cell, "nope"))
    assert not isinstance(info.value, SceneError)
    assert info.value.field == "frame" and str(cell) in str(info.value)
    assert "robot_mount" in info.value.fix
    again = pickle.loads(pickle.dumps(info.value))
    assert (again.field, str(again)) == ("frame", str(info.value))
    broken = tmp_path / "broken.xml"
    broken.write_text("<mujoco><worldbody><bodyy/></worldbody></mujoco>")
    with pytest.raises(CellError, match="MuJoCo cannot load the workcell") as info:
        load_cell(WorkcellConfig(broken))
    assert info.value.field == "model" and "\n" not in str(info.value)
    named = tmp_path / "named.xml"
    named.write_text('<mujoco><worldbody><body name="path"/></worldbody></mujoco>')
    with pytest.raises(CellError, match="already has a body named 'path'"):
        load_cell(WorkcellConfig(named))
    assert load_cell(WorkcellConfig(cell, "robot_mount")).site("robot_mount") is not None


def test_bad_options_are_named():
    scene = load_scene(ROOT / "scenes" / "pipe_weld_puma560.yaml")
    _, base = _placement(scene)
    with pytest.raises(ValueError, match="path_samples"):
        assemble(scene, base, path_samples=1)
    with pytest.raises(ValueError, match="path_radius"):
        assemble(scene, base, path_radius=-1.0)
    with pytest.raises(TypeError, match="base"):
        assemble(scene, (np.zeros(3), np.eye(3)))
