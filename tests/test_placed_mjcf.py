"""The placed MJCF is the whole answer (cell, robot at its base, path, ``start`` key) and
``placement view`` shows it (or says how to get a display)."""

from __future__ import annotations

import contextlib
import os
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from placement.cli.main import main
from placement.cli.view import has_display, play
from placement.files import write_text_atomic
from placement.fitness.evaluation import evaluate
from placement.fitness.trajectory import SplineTrajectory
from placement.geometry.rotations import mat_angle, quat_to_mat
from placement.scene.placed_mjcf import (
    START_KEY,
    check_placed_mjcf,
    placed_mjcf,
    placed_mjcf_path,
    placed_names,
)
from placement.scene.scene import load_scene, scene_from_dict
from placement.search.base_modes import Stored, stored_pose

ROOT = Path(__file__).resolve().parents[1]
PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
SHIPPED = sorted((ROOT / "scenes").glob("*.yaml"))


def _ids(model, kind, names):
    return [mujoco.mj_name2id(model, kind, n) for n in names]


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """The pipe scene with a mesh fixture beside its cell, its placed MJCF written into a
    results/ folder away from the scene and the models."""
    raw = yaml.safe_load(PIPE.read_text())
    riser = {"file": "../models/cells/riser_block.stl", "pos": [-1.5, 0.8, 0.0], "scale": 0.001}
    raw["workcell"]["meshes"] = [riser]
    scene = scene_from_dict(raw, PIPE)
    ev = evaluate(scene, dense=False)
    assert ev.feasible
    stored = Stored(ev.base_pos, ev.base_quat, ev.q_start, ev.branch)
    out = tmp_path_factory.mktemp("run") / "results" / "pipe.placed.xml"
    write_text_atomic(out, placed_mjcf(scene, stored, out.parent, ev))
    return scene, ev, stored, out


def test_it_compiles_standalone_from_its_folder(written, tmp_path, monkeypatch):
    scene, ev, stored, out = written
    files = [el.get("file") for el in ET.parse(out).iter("mesh")]
    assert files and not any(Path(f).is_absolute() for f in files)  # relative to results/
    assert [(out.parent / f).resolve() for f in files] == [ROOT / "models/cells/riser_block.stl"]
    monkeypatch.chdir(tmp_path)  # not the file's folder, nor the repository
    model = mujoco.MjModel.from_xml_path(str(out))
    mesh = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_MESH, "fixture_riser_block")
    assert mesh >= 0 and model.mesh_vertnum[mesh] == 8
    check_placed_mjcf(out, scene, stored, ev)  # TCP at q_s, at the key, at every node (1e-9)


def test_it_holds_the_cell_the_robot_at_its_base_and_the_start_key(written):
    scene, ev, stored, out = written
    model = mujoco.MjModel.from_xml_path(str(out))
    data = mujoco.MjData(model)
    # The cell's collision geometry and the fixture's, beside the robot's.
    geoms = ["pipe_collision", "wall_collision", "fixture_riser_block_collision"]
    assert min(_ids(model, mujoco.mjtObj.mjOBJ_GEOM, geoms)) >= 0
    # The start key is key 0 and puts the TCP on X_d(0).
    assert mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_KEY, 0) == START_KEY
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_kinematics(model, data)
    joints, site_name = placed_names(scene)
    adr = model.jnt_qposadr[_ids(model, mujoco.mjtObj.mjOBJ_JOINT, joints)]
    np.testing.assert_allclose(data.qpos[adr], ev.q_start, atol=1e-12)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site_name)
    pos, quat = scene.path.pose(0.0)
    assert np.linalg.norm(data.site_xpos[site] - pos) < 1e-6
    assert mat_angle(data.site_xmat[site].reshape(3, 3), quat_to_mat(quat)) < 1e-6
    base = stored_pose(stored.pos, stored.quat)
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "robot/" + scene.robot.base_body)
    np.testing.assert_allclose(data.xpos[body], base.pos, atol=1e-12)
    np.testing.assert_allclose(data.xmat[body].reshape(3, 3), base.rot, atol=1e-12)


def test_the_path_is_drawn_with_sites_and_visual_geoms_only(written):
    scene, ev, _, out = written
    model = mujoco.MjModel.from_xml_path(str(out))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    names = ["path_start", "path_end"] + [f"node{i}_pose" for i in range(len(ev.nodes))]
    sites = _ids(model, mujoco.mjtObj.mjOBJ_SITE, names)
    assert min(sites) >= 0 and len(ev.nodes) >= 2
    s = np.array([0.0, scene.path.length] + [n.s for n in ev.nodes])
    want_pos, want_quat = scene.path.pose(s)
    for sid, p, q in zip(sites, want_pos, want_quat, strict=True):
        assert np.linalg.norm(data.site_xpos[sid] - p) < 1e-6
        assert mat_angle(data.site_xmat[sid].reshape(3, 3), quat_to_mat(q)) < 1e-5
    path = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "path")
    drawn = np.flatnonzero(model.geom_bodyid == path)
    assert len(drawn) > 100  # 199 capsules, and a sphere and a stub per node
    assert not np.any(model.geom_contype[drawn]) and not np.any(model.geom_conaffinity[drawn])


@pytest.mark.parametrize("file", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_the_shipped_placed_mjcf_is_the_whole_answer(file):
    """Each shipped <scene>.placed.xml is the new writer's: the cell, the path, the key."""
    scene = load_scene(file)
    model = mujoco.MjModel.from_xml_path(str(placed_mjcf_path(file)))
    assert mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_KEY, 0) == START_KEY
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "path_start") >= 0
    if scene.workcell.model is None:  # the default world
        some = ["floor"]
    else:
        cell = mujoco.MjSpec.from_file(str(scene.workcell.model))
        some = [g.name for g in cell.geoms if g.name][:3]
        assert len(some) == 3
    assert min(_ids(model, mujoco.mjtObj.mjOBJ_GEOM, some)) >= 0
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_kinematics(model, data)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, placed_names(scene)[1])
    assert np.linalg.norm(data.site_xpos[site] - scene.path.pose(0.0)[0]) < 1e-6


def test_view_without_a_display_says_how_to_get_one(monkeypatch, capsys):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr("placement.cli.view.sys.platform", "linux")
    assert not has_display()
    code = main(["view", str(PIPE)])
    out, err = capsys.readouterr()
    assert code == 2 and out == ""
    assert err.count("\n") == 1, err
    assert "DISPLAY" in err and "xvfb-run -a placement view" in err and "fix: " in err
    assert "python -m mujoco.viewer --mjcf" in err and "pipe_weld_puma560.placed.xml" in err
    assert has_display({"WAYLAND_DISPLAY": "wayland-0"}, "linux")
    assert has_display({"DISPLAY": ":0"}, "linux") and not has_display({}, "linux")
    assert has_display({}, "darwin")


class _FakeViewer:
    """``mujoco.viewer`` stand-in: a passive handle that runs ``frames`` syncs."""

    def __init__(self, frames):
        self.frames, self.seen, self.model = frames, [], None

    def launch_passive(self, model, data):
        self.model, self.data = model, data
        viewer = self

        class Handle:
            def is_running(self):
                return len(viewer.seen) < viewer.frames

            def lock(self):
                return contextlib.nullcontext()

            def sync(self):
                viewer.seen.append(viewer.data.qpos.copy())

            def __enter__(self):
                return self

            def __exit__(self, *exc):
                return False

        return Handle()


def test_view_plays_the_trajectory_on_the_placed_model(written, monkeypatch):
    """The first frame is q_s (within the pause); the frames follow the spline."""
    scene, ev, _, out = written
    model = mujoco.MjModel.from_xml_path(str(out))
    traj = SplineTrajectory(ev.nodes, scene.path.length, scene.speed_law)
    fake = _FakeViewer(frames=4)
    joints, _ = placed_names(scene)
    assert play(model, joints, traj, 1.0, fake, sleep=lambda s: None) == 4
    adr = model.jnt_qposadr[_ids(model, mujoco.mjtObj.mjOBJ_JOINT, joints)]
    np.testing.assert_allclose(fake.seen[0][adr], ev.q_start, atol=1e-9)
    # Fast playback leaves the start: a frame away from q_s, still on the spline's range.
    fast = _FakeViewer(frames=3)
    clock = iter([0.0, 0.0, 3.0, 6.0]).__next__
    play(model, joints, traj, 1.0, fast, clock=clock, sleep=lambda s: None)
    q_mid = traj.at_time(np.array([2.0]))[0][0]
    np.testing.assert_allclose(fast.seen[1][adr], q_mid, atol=1e-9)  # t = 3 s - 1 s pause


def test_view_command_opens_the_shipped_placed_file(monkeypatch, capsys):
    monkeypatch.setenv("DISPLAY", ":99")
    fake = _FakeViewer(frames=1)
    import mujoco.viewer

    monkeypatch.setattr(mujoco.viewer, "launch_passive", fake.launch_passive)
    monkeypatch.setattr("placement.cli.view.FRAME", 0.0)
    assert main(["view", str(PIPE)]) == 0
    out = capsys.readouterr().out
    assert f"viewing {placed_mjcf_path(PIPE)}" in out, out
    assert fake.model.nkey >= 1 and len(fake.seen) == 1
    assert os.path.basename(str(placed_mjcf_path(PIPE))) == "pipe_weld_puma560.placed.xml"
