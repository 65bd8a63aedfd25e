"""Mesh fixtures (``workcell.meshes``): read from STL, added as collision geometry, seen by
the collision check; docs/cells.md's worked example loads."""

from __future__ import annotations

import re
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from placement.cell.workcell import (
    COLLISION_GROUP,
    VISUAL_GROUP,
    MeshFixture,
    WorkcellConfig,
    assemble,
    check_mesh,
    has_collision_geometry,
)
from placement.errors import CellError, SceneError
from placement.fitness.evaluation import evaluate
from placement.geometry.pose import Pose
from placement.scene.scene import scene_from_dict

ROOT = Path(__file__).resolve().parents[1]
STL = ROOT / "models" / "cells" / "riser_block.stl"
PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
CELL = {"model": "../models/cells/pipe_cell.xml", "frame": "robot_mount"}
# The riser block (foot 200 x 160 mm, 250 mm tall, in mm) across the PUMA's upper arm at the
# pipe scene's stored placement (its collision box is centred at (0.364, -0.575, 0.705) at
# q_s), and far from anything.
IN_THE_WAY = [0.36, -0.57, 0.58]
FAR = [-1.5, 0.8, 0.0]


def _pipe_scene(meshes, cell=CELL):
    """The shipped pipe scene (collisions on) with ``workcell`` = cell + meshes."""
    raw = yaml.safe_load(PIPE.read_text())
    raw["workcell"] = {**(cell or {}), "meshes": meshes}
    return scene_from_dict(raw, PIPE)


def _block(pos, **extra):
    return {"file": "../models/cells/riser_block.stl", "pos": pos, "scale": 0.001, **extra}


def test_the_shipped_stl_is_the_generator_s_block():
    """The STL (binary, mm) is the frustum make_fixture_stl.py writes: 12 triangles."""
    data = STL.read_bytes()
    assert int.from_bytes(data[80:84], "little") == 12 and len(data) == 84 + 12 * 50
    spec = mujoco.MjSpec()
    spec.add_mesh(name="m", file=str(STL), scale=[0.001] * 3)
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="m")
    m = spec.compile()
    # Vertices in the file's frame (MuJoCo moves them to the mesh's inertial frame).
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, m.mesh_quat[0])
    v = m.mesh_pos[0] + m.mesh_vert @ rot.reshape(3, 3).T
    np.testing.assert_allclose(v.min(axis=0), [-0.1, -0.08, 0.0], atol=1e-7)  # float32
    np.testing.assert_allclose(v.max(axis=0), [0.1, 0.08, 0.25], atol=1e-7)


def test_a_scene_s_meshes_resolve_from_its_folder_and_read_as_given():
    scene = _pipe_scene([_block([0.1, 0.2, 0.0], quat=[2, 0, 0, 0], name="riser")])
    (m,) = scene.workcell.meshes
    assert m.file == STL and m.name == "riser"
    assert m.pos == (0.1, 0.2, 0.0) and m.quat == (1.0, 0.0, 0.0, 0.0)
    assert m.scale == (0.001, 0.001, 0.001)
    assert has_collision_geometry(scene.workcell)
    default = _pipe_scene([{"file": "../models/cells/riser_block.stl", "scale": [1, 2, 3]}])
    assert default.workcell.meshes[0].name == "riser_block"
    assert default.workcell.meshes[0].scale == (1.0, 2.0, 3.0)


@pytest.mark.parametrize(
    "entry, field, fix",
    [
        ({"pos": [0, 0, 0]}, "file: missing", "give the STL or OBJ file"),
        ({"file": "nowhere.stl"}, "file: file .*nowhere.stl not found", "relative to the scene"),
        ({"file": "pipe_weld_puma560.yaml"}, "file: .*not an STL or OBJ", r"\.stl or \.obj"),
        (_block([0, 0]), r"pos: must be a list of 3 numbers", "give 3 numbers"),
        (_block([0, 0, 0], quat=[0, 0, 0, 0]), "quat: .*not a rotation", "unit quaternion"),
        (_block([0, 0, 0], scale=-1), "scale: ", "> 0|positive"),
        (_block([0, 0, 0], colour="red"), "colour: unknown key", "valid keys"),
        (_block([0, 0, 0], name="a b"), "name: must be a name", "e.g. name: riser"),
    ],
)
def test_a_bad_mesh_entry_names_the_scene_the_field_and_the_fix(entry, field, fix):
    with pytest.raises(SceneError) as info:
        _pipe_scene([entry])
    text = str(info.value)
    assert "\n" not in text and text.startswith(str(PIPE))
    assert re.search(rf"workcell\.meshes\[0\]\.{field}", text), text
    assert re.search(fix, text.split("; fix: ")[1]), text


def test_two_entries_of_one_name_and_an_unreadable_mesh_are_refused(tmp_path):
    with pytest.raises(SceneError, match=r"workcell\.meshes\[1\]\.name: 'r' is used by entry 0"):
        _pipe_scene([_block([0, 0, 0], name="r"), _block([1, 0, 0], name="r")])
    bad = tmp_path / "broken.stl"
    bad.write_bytes(b"solid nothing\nendsolid nothing\n")
    with pytest.raises(CellError, match=r"broken\.stl: MuJoCo cannot read the mesh") as info:
        check_mesh(MeshFixture(bad))
    assert info.value.field == "file"
    with pytest.raises(SceneError, match=r"workcell\.meshes: must be a list"):
        _pipe_scene({"file": "x.stl"})


def test_assembly_adds_a_visual_and_a_collision_geom_where_the_entry_says():
    quat = [np.cos(np.pi / 4), np.sin(np.pi / 4), 0.0, 0.0]  # 90 deg about x: z -> -y
    scene = _pipe_scene([_block(FAR, quat=quat, name="riser")])
    wc = assemble(scene, Pose.identity(), path_samples=2)
    m, d = wc.model, wc.make_data()
    vis = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "fixture_riser")
    col = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "fixture_riser_collision")
    assert vis >= 0 and col >= 0
    assert (m.geom_contype[vis], m.geom_conaffinity[vis], m.geom_group[vis]) == (0, 0, VISUAL_GROUP)
    assert (m.geom_contype[col], m.geom_conaffinity[col], m.geom_group[col]) == (
        1,
        1,
        COLLISION_GROUP,
    )
    mesh = m.geom_dataid[col]
    start, count = m.mesh_vertadr[mesh], m.mesh_vertnum[mesh]
    verts = m.mesh_vert[start : start + count]
    world = d.geom_xpos[col] + verts @ d.geom_xmat[col].reshape(3, 3).T
    # The block's 250 mm height now runs along -y from the entry's position.
    np.testing.assert_allclose(world.min(axis=0), [FAR[0] - 0.1, FAR[1] - 0.25, -0.08], atol=1e-7)
    np.testing.assert_allclose(world.max(axis=0), [FAR[0] + 0.1, FAR[1], 0.08], atol=1e-7)
    # Only what collides is kept for the collision model: the mesh's collision geom.
    coll = assemble(scene, Pose.identity(), collision_only=True)
    assert mujoco.mj_name2id(coll.model, mujoco.mjtObj.mjOBJ_GEOM, "fixture_riser") < 0
    assert mujoco.mj_name2id(coll.model, mujoco.mjtObj.mjOBJ_GEOM, "fixture_riser_collision") >= 0


def test_a_mesh_in_the_robot_s_way_makes_the_placement_collide():
    """The stored pipe placement is feasible with the block far away and collides with the
    block across its upper arm, the contact naming the fixture."""
    clear = evaluate(_pipe_scene([_block(FAR)]), dense=False)
    assert clear.feasible, clear.reason
    hit = evaluate(_pipe_scene([_block(IN_THE_WAY)]), dense=False)
    assert not hit.feasible
    assert "fixture_riser_block_collision" in hit.reason, hit.reason


def test_meshes_alone_stand_in_the_default_world():
    """``meshes`` without ``model``: the default world (its floor) and the fixture."""
    scene = _pipe_scene([_block(FAR)], cell=None)
    assert scene.workcell.model is None and len(scene.workcell.meshes) == 1
    wc = assemble(scene, Pose.identity(), path_samples=2)
    m = wc.model
    names = {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(m.ngeom)}
    assert {"floor", "fixture_riser_block", "fixture_riser_block_collision"} <= names
    with pytest.raises(SceneError, match=r"workcell\.frame: given without model"):
        _pipe_scene([_block(FAR)], cell={"frame": "robot_mount"})


def test_the_worked_example_of_docs_cells_md_loads():
    """The YAML of docs/cells.md's worked example is a valid scene (anchored in scenes/)."""
    text = (ROOT / "docs" / "cells.md").read_text()
    blocks = re.findall(r"```yaml\n(.*?)```", text, flags=re.S)
    example = [b for b in blocks if "meshes:" in b and "robot:" in b]
    assert len(example) == 1
    raw = yaml.safe_load(PIPE.read_text())
    raw.update(yaml.safe_load(example[0]))
    scene = scene_from_dict(raw, PIPE)
    assert [m.file for m in scene.workcell.meshes] == [STL]
    assert scene.workcell.model == (ROOT / "models" / "cells" / "pipe_cell.xml")
    assert isinstance(scene.workcell, WorkcellConfig)


def test_a_scene_written_elsewhere_keeps_naming_its_mesh_files(tmp_path):
    """The write-back's path rewrite (``--output`` in another folder) covers the meshes."""
    from placement.scene.relative_paths import rewrite_paths, same_files

    scene_dir = tmp_path / "cell"
    scene_dir.mkdir()
    (scene_dir / "block.stl").write_bytes(STL.read_bytes())
    raw = yaml.safe_load(PIPE.read_text())
    raw["robot"]["model"] = str(ROOT / "models/puma560/puma560.xml")
    raw["workcell"] = {"meshes": [{"file": "block.stl", "name": "a"}, _block(FAR, name="b")]}
    raw["workcell"]["meshes"][1]["file"] = "block.stl"  # the same file twice
    file = scene_dir / "s.yaml"
    file.write_text(yaml.safe_dump(raw, sort_keys=False))
    out = tmp_path / "results" / "s.yaml"
    out.parent.mkdir()
    lines = file.read_text().splitlines(keepends=True)
    rewrite_paths(lines, raw, file, out)
    out.write_text("".join(lines))
    written = yaml.safe_load(out.read_text())
    assert [m["file"] for m in written["workcell"]["meshes"]] == ["../cell/block.stl"] * 2
    assert same_files(raw, file, written, out)
    written["workcell"]["meshes"][1]["pos"] = [0.0, 0.0, 0.0]
    assert not same_files(raw, file, written, out)
    scene = scene_from_dict(yaml.safe_load(out.read_text()), out)
    assert [m.file for m in scene.workcell.meshes] == [scene_dir / "block.stl"] * 2
