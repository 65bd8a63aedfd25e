"""Paths from pose files (placement.path.pose_file, the ``path: {poses: ...}`` entry): the
CSV read in its spellings, interpolated through every pose, the same AMMVR as the curve it
was sampled from, one clear line for each kind of bad file, and the file's path rewritten
when the scene is written to another folder."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

from placement.errors import SceneError
from placement.fitness.evaluation import evaluate
from placement.geometry.rotations import mat_angle, quat_to_mat
from placement.path.pose_file import PoseSpeed, given_poses, read_pose_file
from placement.scene.relative_paths import rewrite_paths, same_files
from placement.scene.scene import load_scene
from placement.scene.yaml_file import read_yaml

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "scenes" / "paper_puma560.yaml"
ARM6 = ROOT / "tests" / "data" / "arm6_scene.yaml"
N_POSES = 50
"""Poses sampled from the paper's helix: 0.001 mm and 0.0013 deg from it (measured)."""


def write_csv(file: Path, header: list[str], rows: np.ndarray, fmt: str = "{:.9f}") -> Path:
    lines = [",".join(header)] + [",".join(fmt.format(v) for v in r) for r in rows]
    file.write_text("\n".join(lines) + "\n")
    return file


def scene_with_poses(
    tmp_path: Path, src: Path, poses: dict, name: str = "s", folder: str = "."
) -> Path:
    """A copy of ``src`` (model paths absolute, no history) with ``path: {poses: ...}``."""
    raw = yaml.safe_load(src.read_text())
    for section in ("robot", "workcell"):
        if raw.get(section) and "model" in raw[section]:
            raw[section]["model"] = str((src.parent / raw[section]["model"]).resolve())
    raw.pop("history", None)
    raw["path"] = {"poses": poses}
    out = tmp_path / folder / f"{name}.yaml"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(yaml.safe_dump(raw, sort_keys=False))
    return out


@pytest.fixture(scope="module")
def paper():
    return load_scene(PAPER)


@pytest.fixture(scope="module")
def sampled(paper, tmp_path_factory):
    """The paper scene with its helix given as 50 poses in mm and quaternions."""
    tmp = tmp_path_factory.mktemp("poses")
    s = np.linspace(0.0, paper.path.length, N_POSES)
    pos, quat = paper.path.pose(s)
    write_csv(
        tmp / "seam.csv",
        ["x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz"],
        np.hstack([pos * 1e3, quat]),
    )
    return load_scene(scene_with_poses(tmp, PAPER, {"file": "seam.csv"})), pos, quat


def test_a_sampled_curve_gives_the_curve_s_ammvr_within_1_percent(paper, sampled):
    scene, pos, quat = sampled
    # The path passes through every pose, at the arc length of its point.
    g = given_poses(scene.path)
    assert g is not None and len(g.s) == N_POSES and g.rows.tolist() == list(range(2, 52))
    np.testing.assert_allclose(scene.path.position(g.s), pos, atol=1e-9)
    assert mat_angle(scene.path.rotation(g.s), quat_to_mat(quat)).max() < 1e-8
    # ... and stays on the curve between them.
    s = np.linspace(0.0, 1.0, 997)
    dp = np.linalg.norm(
        scene.path.position(s * scene.path.length) - paper.path.position(s * paper.path.length),
        axis=-1,
    )
    assert dp.max() < 1e-5 and abs(scene.path.length / paper.path.length - 1.0) < 1e-6
    a, b = evaluate(paper), evaluate(scene)
    assert a.feasible and b.feasible, (a.reason, b.reason)
    assert abs(b.ammvr / a.ammvr - 1.0) < 0.01, (a.ammvr, b.ammvr)


def test_the_deviation_at_the_given_poses_is_reported(sampled):
    from placement.fitness.trajectory import SplineTrajectory
    from placement.robot.kinematics import MujocoKinematics
    from placement.sim.checks import path_deviation
    from placement.sim.placements import scene_placement

    scene = sampled[0]
    placed, note = scene_placement(scene)
    assert note is None
    traj = SplineTrajectory(placed.nodes, scene.path.length, scene.speed_law)
    times = np.linspace(0.0, traj.duration, 400)
    q = traj.at_time(times)[0]
    check = path_deviation(scene, MujocoKinematics(scene.robot), placed.base, times, q, traj)
    given = check.figures["given_poses"]
    assert given["poses"] == N_POSES and Path(given["file"]).name == "seam.csv"
    assert 0.0 < given["max_position_deviation"] <= check.figures["max_position_deviation"] + 1e-6
    assert given["max_position_deviation"] < scene.tolerance.position
    assert 2 <= given["row_max_position_deviation"] <= N_POSES + 1
    assert "at the 50 poses of seam.csv" in check.message and check.passed


def test_euler_columns_follow_the_named_convention(tmp_path):
    """a_deg b_deg c_deg with convention zyx: intrinsic z-y'-x'' (KUKA A B C), scipy 'ZYX'."""
    rng = np.random.default_rng(3)
    abc = rng.uniform(-170, 170, size=(6, 3))
    xyz = np.column_stack([np.linspace(0, 500, 6), 10 * np.sin(np.arange(6)), np.zeros(6)])
    f = write_csv(tmp_path / "p.csv", ["x_mm", "y_mm", "z_mm", "a_deg", "b_deg", "c_deg"],
                  np.hstack([xyz, abc]))  # fmt: skip
    table = read_pose_file(f, "zyx")
    want = Rotation.from_euler("ZYX", abc, degrees=True).as_matrix()
    assert mat_angle(quat_to_mat(table.quats), want).max() < 1e-9
    np.testing.assert_allclose(table.positions, xyz * 1e-3)
    other = read_pose_file(f, "xyz")  # extrinsic x-y-z: another rotation
    assert mat_angle(quat_to_mat(other.quats), want).max() > 0.1


def test_positions_only_take_the_scene_s_orientation_and_speed_columns(tmp_path):
    """A file of positions and speeds: the scene's orientation law, the file's speeds
    (s_dot^2 linear in s between the poses) standing in for the speed: section."""
    raw = yaml.safe_load(ARM6.read_text())
    ang = np.linspace(0.0, 1.5 * np.pi, 30)
    pts = np.column_stack([0.35 + 0.08 * np.cos(ang), 0.08 * np.sin(ang), np.full(30, 0.15)])
    speeds = np.linspace(40.0, 60.0, 30)
    write_csv(
        tmp_path / "arc.csv",
        ["x", "y", "z", "speed_mm_s"],
        np.column_stack([pts, speeds]),
        "{:.17g}",
    )
    raw["robot"]["model"] = str(ARM6.parent / raw["robot"]["model"])
    raw["path"] = {"poses": {"file": "arc.csv"}, "orientation": raw["path"]["orientation"]}
    raw.pop("speed")
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(raw))
    scene = load_scene(tmp_path / "s.yaml")
    law = scene.speed_law
    assert isinstance(law, PoseSpeed) and scene.path.speed_law is law
    g = given_poses(scene.path)
    L = scene.path.length
    np.testing.assert_allclose(law.speed(g.s, L), speeds * 1e-3, rtol=1e-12)
    s = np.linspace(0.0, L, 201)
    np.testing.assert_allclose(law.arc_length(law.time(s, L), L), s, atol=1e-12)
    # Constant s_ddot between poses: s_dot^2 affine there (the fitness's limits rely on it).
    mid = 0.5 * (g.s[:-1] + g.s[1:])
    v2 = law.speed(np.stack([g.s[:-1], mid, g.s[1:]]), L) ** 2
    np.testing.assert_allclose(v2[1], 0.5 * (v2[0] + v2[2]), rtol=1e-12)
    ds = np.diff(g.s)  # the arc length between poses (just above the chords)
    assert np.all(ds > np.linalg.norm(np.diff(pts, axis=0), axis=1))
    assert abs(law.duration(L) - np.sum(2e3 * ds / (speeds[:-1] + speeds[1:]))) < 1e-12
    assert evaluate(scene).feasible
    # Both the file and the scene giving the speed is an error.
    raw["speed"] = {"type": "constant", "speed": 0.05}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(SceneError, match=r"path\.poses\.file: arc\.csv has a speed column"):
        load_scene(tmp_path / "s.yaml")


BAD_FILES = [
    ("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0.1,0,0,1,0,0,0\n0.2,oops,0,1,0,0,0\n",
     {}, r"row 4, column 2 \('y'\): 'oops' is not a finite number; fix: write a number"),
    ("x,y,qw,qx,qy,qz\n0,0,1,0,0,0\n",
     {}, r"row 1: the position columns are incomplete .*fix: give the header x y z or x_mm"),
    ("x,y,z,speed_kmh\n0,0,0,1\n",
     {}, r"row 1, column 4 \('speed_kmh'\): is not a pose column.*ignore_columns"),
    ("# seam 7\nx,y,z,a_deg,b_deg,c_deg\n0,0,0,0,0,0\n",
     {}, r"row 2: Euler angle columns need a convention; fix: give poses.convention: zyx"),
    ("x,y,z\n0,0,0\n0.1,0,0\n0.1,0,0\n0.3,0,0\n",
     {"orientation": {"type": "fixed", "quat": [0, 1, 0, 0]}},
     r"row 4, column 1 \('x'\): the point is 0 m from the one of row 3"),
    ("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0.1,0,0,2,0,0,0\n0.2,0,0,1,0,0,0\n",
     {}, r"row 3, column 4 \('qw'\): the quaternion has norm 2"),
    ("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0.1,0,0,1,0,0\n",
     {}, r"row 3: 6 values under a header of 7 columns"),
    ("x,y,z\n0,0,0\n0.1,0,0\n0.2,0.1,0\n",
     {}, r"has no orientation columns and the scene no orientation law"),
]  # fmt: skip


@pytest.mark.parametrize(("text", "extra", "words"), BAD_FILES)
def test_a_bad_file_gives_one_line_naming_the_row_and_column(tmp_path, text, extra, words):
    (tmp_path / "seam.csv").write_text(text)
    raw = yaml.safe_load(ARM6.read_text())
    raw["robot"]["model"] = str(ARM6.parent / raw["robot"]["model"])
    raw["path"] = {"poses": {"file": "seam.csv"}, **extra}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(SceneError) as err:
        load_scene(tmp_path / "s.yaml")
    msg = str(err.value)
    assert "\n" not in msg and "path.poses.file" in msg and "seam.csv" in msg, msg
    assert "fix:" in msg
    assert __import__("re").search(words, msg), msg


def test_a_missing_file_and_ignored_columns(tmp_path):
    raw = yaml.safe_load(ARM6.read_text())
    raw["robot"]["model"] = str(ARM6.parent / raw["robot"]["model"])
    raw["path"] = {"poses": {"file": "none.csv"}, "orientation": raw["path"]["orientation"]}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(SceneError, match=r"path\.poses\.file: .*none\.csv: cannot be read"):
        load_scene(tmp_path / "s.yaml")
    (tmp_path / "none.csv").write_text(
        "id;X_MM;Y_MM;Z_MM\n1;350;0;150\n2;380;40;150\n3;330;80;150\n"
    )
    raw["path"]["poses"]["ignore_columns"] = ["id"]
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(raw))
    scene = load_scene(tmp_path / "s.yaml")  # semicolons, upper-case names, an id column
    np.testing.assert_allclose(scene.path.position(0.0), [0.35, 0.0, 0.15])


def test_the_write_back_rewrites_the_pose_file_for_another_folder(tmp_path, sampled):
    src = scene_with_poses(tmp_path, PAPER, {"file": "data/seam.csv"}, folder="a")
    (tmp_path / "a" / "data").mkdir()
    (tmp_path / "a" / "data" / "seam.csv").write_text(sampled[0].path.curve.table.file.read_text())
    text = src.read_text()
    out = tmp_path / "b" / "c" / "out.yaml"
    out.parent.mkdir(parents=True)
    lines = text.splitlines(keepends=True)
    raw = read_yaml(src)
    rewrite_paths(lines, raw, src, out)
    out.write_text("".join(lines))
    moved = read_yaml(out)
    assert moved["path"]["poses"]["file"] == "../../a/data/seam.csv"
    assert same_files(raw, src, moved, out) and not same_files(raw, src, raw, out)
    a, b = load_scene(src), load_scene(out)
    np.testing.assert_array_equal(a.path.position(a.path.length), b.path.position(b.path.length))


def test_paths_entries_take_pose_files_and_the_digest_covers_them(tmp_path):
    """Two ``paths:`` entries on one pose file: both read, both rewritten on write-back,
    and the scene's digest changes with the file's bytes."""
    from placement.scene.digest import scene_digest

    raw = yaml.safe_load(ARM6.read_text())
    raw["robot"]["model"] = str(ARM6.parent / raw["robot"]["model"])
    ang = np.linspace(0.0, 1.5 * np.pi, 20)
    pts = np.column_stack([0.35 + 0.08 * np.cos(ang), 0.08 * np.sin(ang), np.full(20, 0.15)])
    (tmp_path / "a").mkdir()
    write_csv(tmp_path / "a" / "arc.csv", ["x", "y", "z"], pts)
    orientation = raw["path"].pop("orientation")
    raw.pop("path")
    raw["paths"] = [
        {"name": "first", "poses": {"file": "arc.csv"}, "orientation": orientation},
        {"name": "again", "poses": {"file": "arc.csv"}, "orientation": orientation},
    ]
    src = tmp_path / "a" / "s.yaml"
    src.write_text(yaml.safe_dump(raw, sort_keys=False))
    scene = load_scene(src)
    assert len(scene.other_paths) == 1
    assert given_poses(scene.other_paths[0].path).file == tmp_path / "a" / "arc.csv"
    out = tmp_path / "b" / "s.yaml"
    out.parent.mkdir()
    lines = src.read_text().splitlines(keepends=True)
    rewrite_paths(lines, read_yaml(src), src, out)
    out.write_text("".join(lines))
    assert [p["poses"]["file"] for p in read_yaml(out)["paths"]] == ["../a/arc.csv"] * 2
    before = scene_digest(scene)
    assert scene_digest(load_scene(src)) == before  # the same bytes: the same digest
    write_csv(tmp_path / "a" / "arc.csv", ["x", "y", "z"], pts + np.array([0.0, 0.0, 0.001]))
    assert scene_digest(load_scene(src)) != before


def test_a_pose_speed_law_round_trips_through_the_scene_s_speed_reader(tmp_path):
    """``PoseSpeed.to_dict`` wrote ``{type: poses, speeds}``, which the ``speed:`` reader
    refused (no such type, and no arc lengths): now the mapping reads back into the same
    law, in a scene too, and a mapping for another path length is a one-line error."""
    from placement.scene.speed_section import speed_law_from_dict

    law = PoseSpeed([0.0, 0.1, 0.25, 0.3], [0.05, 0.08, 0.06, 0.04])
    back = speed_law_from_dict(law.to_dict(), "speed")
    assert isinstance(back, PoseSpeed) and back.to_dict() == law.to_dict()
    s = np.linspace(0.0, 0.3, 31)
    np.testing.assert_array_equal(back.time(s, 0.3), law.time(s, 0.3))
    with pytest.raises(SceneError, match=r"^speed\.s: must be >= 2 arc lengths"):
        speed_law_from_dict({"type": "poses", "s": [0.0, 0.1], "speeds": [0.1]}, "speed")
    # In a scene: the arm6 path's law replaced by the pose law over its length.
    raw = yaml.safe_load(ARM6.read_text())
    raw["robot"]["model"] = str(ARM6.parent / raw["robot"]["model"])
    (tmp_path / "probe.yaml").write_text(yaml.safe_dump(raw))
    length = load_scene(tmp_path / "probe.yaml").path.length
    raw["speed"] = PoseSpeed([0.0, length / 2, length], [0.05, 0.08, 0.05]).to_dict()
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(raw))
    scene = load_scene(tmp_path / "s.yaml")
    assert isinstance(scene.speed_law, PoseSpeed)
    assert scene.speed_law.to_dict() == raw["speed"]
    raw["speed"]["s"] = [0.0, length / 2, 2 * length]
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(SceneError, match=r"speed\.s: ends at .* not at the path's length"):
        load_scene(tmp_path / "s.yaml")
