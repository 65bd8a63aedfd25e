"""Files never lose data, and inputs that look wrong are questioned (issue 18, cases 1-8, 11).

Each test names the case it covers and the way it failed before: an output over an input,
a symbolic link replaced by a copy, a read-only file rewritten, a name used as a path, two
runs sharing one result file, equal placements in history, degrees in radian fields, a
self-intersecting region, a result used with another scene. Tiny budgets on the
floor-mode cutting scene (a GA of 10 x 2 finds a feasible placement in about a second).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import stat
from pathlib import Path

import numpy as np
import pytest
import yaml

import placement
from placement.cli.main import main
from placement.errors import OutputError, PlacementError, ResultError, SceneError
from placement.scene.scene import load_scene
from placement.scene.writeback import write_outputs

from conftest import TETRA_OBJ

ROOT = Path(__file__).resolve().parents[1]
CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"
FAST = ["--method", "ga", "--population", "10", "--generations", "2", "--init", "random"]
FAST += ["--quiet", "--seed", "1", "--robust", "none"]  # the files, not the tolerance
TINY = {"method": "ga", "population": 10, "generations": 2, "init": "random", "seed": 1}
TINY["robust"] = "none"


def cut_copy(folder: Path, name: str = "cut.yaml", models_from: Path | None = None) -> Path:
    """The shipped cutting scene in ``folder``; its model paths relative to
    ``models_from`` (a folder; default: absolute paths)."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    models = ROOT / "models"
    prefix = f"{os.path.relpath(models, models_from)}/" if models_from else f"{models}/"
    path.write_text(CUT.read_text().replace("../models/", prefix))
    return path


def run(argv: list, capsys: pytest.CaptureFixture) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def one_line(err: str) -> str:
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


# --- case 1: an output that names an input or another output -----------------------------


@pytest.mark.parametrize(
    ("flags", "role", "other"),
    [
        (["--result", "{scene}"], "--result", "the scene"),
        (["--result", "{robot}"], "--result", "the scene's robot.model"),
        (["--output", "{robot}"], "--output", "the scene's robot.model"),
        (["--output", "b.yaml", "--result", "b.placed.xml"], "--result", "placed MJCF"),
        (["--output", "{link}"], "--output", "the scene's robot.model"),
    ],
    ids=["result-is-scene", "result-is-robot", "output-is-robot", "result-is-mjcf", "via-link"],
)
def test_an_output_naming_an_input_or_another_output_is_refused_before_the_work(
    tmp_path, capsys, monkeypatch, flags, role, other
):
    """Case 1: `optimize r1.yaml --result r1.yaml` exited 0 with the scene overwritten by
    JSON. Every such collision (also through a symbolic link) is exit 2 and one line
    naming both files, before the search; nothing in the folder changes. (The models are
    copies: before the fix, `--output MODEL` overwrote the robot's MJCF.)"""
    shutil.copytree(ROOT / "models" / "puma560", tmp_path / "models" / "puma560")
    scene = cut_copy(tmp_path)
    scene.write_text(scene.read_text().replace(f"{ROOT}/models/puma560/", "models/puma560/"))
    robot = load_scene(scene).robot.model_path
    assert robot.is_relative_to(tmp_path)
    (tmp_path / "link.xml").symlink_to(robot)
    monkeypatch.chdir(tmp_path)
    names = {"scene": scene, "robot": robot, "link": tmp_path / "link.xml"}
    argv = [f.format(**names) for f in flags]
    before = snapshot(tmp_path)
    robot_before = robot.read_bytes()
    code, out, err = run(["optimize", scene, *argv, *FAST], capsys)
    line = one_line(err)
    assert code == 2 and out == ""
    assert line.startswith(f"placement: error: {role}: ") and f"is also {other}" in line
    assert "fix: give" in line
    assert snapshot(tmp_path) == before and robot.read_bytes() == robot_before


def test_in_place_is_not_a_collision(tmp_path):
    """The scene written over itself is the default, not a mistake (the counter-case)."""
    from placement.scene.writeback import check_write_back

    scene = load_scene(cut_copy(tmp_path))
    out, mjcf, result = check_write_back(scene, scene.file, tmp_path / "r.json")
    assert (out, mjcf.name, result.name) == (scene.file, "cut.placed.xml", "r.json")
    with pytest.raises(OutputError, match=r"result: .* is also the scene"):
        check_write_back(scene, scene.file, scene.file)


# --- case 2: a symbolic link is written through ------------------------------------------


def test_a_symlinked_scene_is_written_through_to_its_target(tmp_path, capsys):
    """Case 2: optimizing link.yaml -> ../x/target.yaml in place made the link a regular
    file (the target kept the old placement), and relative model paths were resolved
    from the link's folder. Now the target is rewritten, the link stays a link, and the
    models resolve from the target's folder (they would not be found from the link's)."""
    target = cut_copy(tmp_path / "x" / "deep", "target.yaml", models_from=tmp_path / "x" / "deep")
    (tmp_path / "y").mkdir()
    link = tmp_path / "y" / "link.yaml"
    link.symlink_to(os.path.relpath(target, link.parent))
    old = yaml.safe_load(target.read_text())
    code, _, err = run(
        ["optimize", link, "--replace", "--result", tmp_path / "r.json", *FAST], capsys
    )
    assert code == 0, err
    assert link.is_symlink() and link.resolve() == target.resolve()
    new = yaml.safe_load(target.read_text())
    result = json.loads((tmp_path / "r.json").read_text())
    assert new["base"]["pos"] == result["base"]["pos"] != old["base"]["pos"]
    assert new["history"][-1]["base"] == old["base"]
    assert new["robot"]["model"] == old["robot"]["model"]  # still relative to the target
    assert (target.parent / "target.placed.xml").is_file()
    assert not (link.parent / "link.placed.xml").exists()
    assert Path(result["scene_absolute"]) == target.resolve()


# --- case 3: a read-only file is kept unless forced ---------------------------------------


def test_a_read_only_scene_is_refused_and_forced_keeps_its_mode(tmp_path, capsys):
    """Case 3: a chmod 444 scene was rewritten in place (root ignores the bits). Now exit
    2 with one line before the work; with --force it is replaced and stays 0444."""
    scene = cut_copy(tmp_path)
    scene.chmod(0o444)
    before = scene.read_bytes()
    result = tmp_path / "r.json"
    code, out, err = run(["optimize", scene, "--replace", "--result", result, *FAST], capsys)
    line = one_line(err)
    assert code == 2 and out == ""
    assert f"--output: {scene}: is read-only (mode 0444)" in line and "--force" in line
    assert scene.read_bytes() == before and not result.exists()
    code, _, err = run(
        ["optimize", scene, "--replace", "--force", "--result", result, *FAST], capsys
    )
    assert code == 0, err
    assert scene.read_bytes() != before and stat.S_IMODE(scene.stat().st_mode) == 0o444


def test_a_read_only_result_is_refused_too(tmp_path, capsys):
    """Case 3, every replaced file: a read-only result file is not replaced either."""
    scene = cut_copy(tmp_path)
    result = tmp_path / "r.json"
    result.write_text("{}")
    result.chmod(0o400)
    code, _, err = run(["optimize", scene, "--result", result, *FAST], capsys)
    assert code == 2 and f"--result: {result}: is read-only (mode 0400)" in one_line(err)
    assert result.read_text() == "{}"


# --- case 4: a name is a name ---------------------------------------------------------------


@pytest.mark.parametrize("name", ["../../../escaped", "a/b", "..", "a\\\\b"])
def test_a_scene_name_with_a_path_in_it_is_refused(tmp_path, capsys, monkeypatch, name):
    """Case 4: `name: ../../../escaped` wrote the result outside results/. A name that
    holds a path separator or is `..` is an error naming the field, with a safe name."""
    scene = cut_copy(tmp_path)
    text = re.sub(r"(?m)^name: .*$", lambda _: f'name: "{name}"', scene.read_text(), count=1)
    assert f'name: "{name}"' in text
    scene.write_text(text)
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SceneError, match=r"cut\.yaml: name: .*a name is a name.*fix: write"):
        load_scene(scene)
    code, _, err = run(["optimize", scene, *FAST], capsys)
    assert code == 2 and "name:" in one_line(err)
    assert not (tmp_path / "results").exists() and not (tmp_path.parent / "escaped.json").exists()


def test_a_plain_name_still_loads():
    """The counter-case: the shipped scenes' names load unchanged."""
    assert load_scene(CUT).name == "cut_contour_puma560"


# --- case 5: the default result file follows the written scene --------------------------


def test_two_outputs_of_one_scene_keep_two_results(tmp_path, capsys, monkeypatch):
    """Case 5: `--output a.yaml` then `--output b.yaml` both wrote results/<scene
    name>.json, the first result lost. Now results/a.json and results/b.json, each
    naming its own written scene."""
    scene = cut_copy(tmp_path)
    monkeypatch.chdir(tmp_path)
    for name, method in (("a", "ga"), ("b", "de")):
        code, _, err = run(["optimize", scene, "--output", f"{name}.yaml", *FAST,
                            "--method", method], capsys)  # fmt: skip
        assert code == 0, err
    results = {n: json.loads((tmp_path / "results" / f"{n}.json").read_text()) for n in "ab"}
    assert [r["method"] for r in results.values()] == ["ga", "de"]
    assert [r["scene"] for r in results.values()] == ["../a.yaml", "../b.yaml"]
    assert sorted(p.name for p in (tmp_path / "results").iterdir()) == ["a.json", "b.json"]


# --- case 6: equal placements are not history ----------------------------------------------


def test_an_equal_placement_adds_no_history_entry(tmp_path):
    """Case 6: a re-run that found the stored placement again appended a history entry
    equal to the base (the shipped cutting scene carried one). Writing the same result
    twice in place leaves one entry for the first change and none for the second."""
    scene = load_scene(cut_copy(tmp_path))
    res = placement.optimize(scene, **TINY)
    old = yaml.safe_load(scene.file.read_text())
    first = write_outputs(scene, res, scene.file, tmp_path / "r.json", replace=True)
    assert first.refused is None
    once = yaml.safe_load(scene.file.read_text())
    assert len(once["history"]) == len(old.get("history") or []) + 1
    again = write_outputs(load_scene(scene.file), res, scene.file, tmp_path / "r.json")
    assert again.refused is None
    twice = yaml.safe_load(scene.file.read_text())
    assert twice["history"] == once["history"]
    assert twice["base"]["pos"] == res.best.stored.pos.tolist()


def test_the_shipped_scenes_carry_no_history_entry_equal_to_their_base():
    """Case 6, the shipped data: no scene's last history entry repeats its base."""
    checked = 0
    for path in sorted((ROOT / "scenes").glob("*.yaml")):
        raw = yaml.safe_load(path.read_text())
        for entry in raw.get("history") or []:
            old, base = entry["base"], raw["base"]
            same = all(old.get(k) == base.get(k) for k in ("q_start", "pos", "quat", "branch"))
            assert not same, f"{path.name}: a history entry equals the base"
            checked += 1
    assert checked >= 1


# --- case 7: degrees in radian fields, millimetres in metre fields ----------------------


def _edited(tmp_path: Path, old: str, new: str) -> Path:
    scene = cut_copy(tmp_path)
    text = scene.read_text()
    assert old in text
    scene.write_text(text.replace(old, new))
    return scene


@pytest.mark.parametrize(
    ("old", "new", "field", "fix"),
    [
        ("tilt_deg: 0.0,\n                travel_deg: 5.0", "tilt: 0.0, travel: 5.0",
         "path.orientation.travel: 5 rad (286.479 deg) is beyond 90 deg", "travel_deg: 5.0"),
        ("{type: tangent, reference_normal: [0.0, 0.0, 1.0], tilt_deg: 0.0,\n"
         "                travel_deg: 5.0}", "{type: fixed, euler: [0, 180, 0]}",
         "path.orientation.euler: 180 rad (10313.2 deg) is beyond 2 pi", "euler_deg: [0, 180, 0]"),
        ("angle_deg: 300.0", "angle: 300.0", "path.curve.angle: 300 rad", "angle_deg: 300.0"),
        ("pos: [-0.7222273842585758, 0.2752140483375384, 0.0]", "pos: [-722.2, 275.2, 0.0]",
         "base.pos: 773 m from the path start, over 100 x the robot's reach", "pos_mm: [-722.2"),
    ],
    ids=["travel", "euler", "arc-angle", "base-pos-mm"],
)  # fmt: skip
def test_a_likely_unit_mistake_is_an_error_with_the_fix(tmp_path, old, new, field, fix):
    """Case 7: euler: [0, 180, 0] optimized a tool 53 deg off straight down, travel: 5.0
    (5 rad) reported only `unreachable`, a base in mm loaded. Each is now an error
    naming the field, the value in both units and the two fixes."""
    with pytest.raises(SceneError) as err:
        load_scene(_edited(tmp_path, old, new))
    text = str(err.value)
    assert field in text and f"fix: use {fix}" in text
    assert "_rad:" in text or "pos_m:" in text  # the explicit opt-in is named


def test_the_explicit_spellings_take_the_value_as_written(tmp_path):
    """Case 7, the opt-in: `<key>_rad` (and `pos_m`) say "as written"; pos_mm is read
    in millimetres and gives the same scene as the metres it replaces."""
    scene = load_scene(_edited(tmp_path / "a", "tilt_deg: 0.0,\n                travel_deg: 5.0",
                               "tilt: 0.0, travel_rad: 5.0"))  # fmt: skip
    assert scene.path.orientation.travel == 5.0
    euler = load_scene(_edited(tmp_path / "b", "{type: tangent, reference_normal: [0.0, 0.0, "
                               "1.0], tilt_deg: 0.0,\n                travel_deg: 5.0}",
                               "{type: fixed, euler_rad: [0, 3.0, 0]}"))  # fmt: skip
    assert euler.path.orientation is not None
    pos = "pos: [-0.7222273842585758, 0.2752140483375384, 0.0]"
    mm = load_scene(
        _edited(tmp_path / "c", pos, "pos_mm: [-722.2273842585758, 275.2140483375384, 0]")
    )
    m = load_scene(
        _edited(tmp_path / "d", pos, "pos_m: [-0.7222273842585758, 0.2752140483375384, 0]")
    )
    np.testing.assert_allclose(mm.placement.pos, load_scene(CUT).placement.pos, atol=1e-12)
    assert m.placement.pos.tolist() == load_scene(CUT).placement.pos.tolist()


# --- case 8: a self-intersecting region ----------------------------------------------------


@pytest.mark.parametrize(
    ("polygon", "edges"),
    [
        ("[[-1.0, -0.6], [-0.25, 0.6], [-0.25, -0.6], [-1.0, 0.6]]", "edges 1 and 3 cross"),
        ("[[-1.0, -0.6], [-0.25, -0.6], [-1.0, 0.6], [-0.6, -0.9]]", "edges 1 and 3 cross"),
        ("[[-1.0, -0.6], [-0.25, -0.6], [-1.0, 0.6], [-0.25, 0.6]]", "edges 2 and 4 cross"),
    ],
    ids=["bow-tie", "asymmetric", "z-shape"],
)
def test_a_self_intersecting_region_polygon_is_refused_naming_the_edges(tmp_path, polygon, edges):
    """Case 8: a symmetric bow-tie was refused as `zero area`, an asymmetric one was
    accepted and optimized. Both now name the crossing edges and the fix."""
    old = "region: {box: {x: [-1.0, -0.25], y: [-0.6, 0.6]}}"
    with pytest.raises(SceneError) as err:
        load_scene(_edited(tmp_path, old, f"region: {{polygon: {polygon}}}"))
    text = str(err.value)
    assert f"optimizer.floor.region.polygon: {edges}" in text
    assert "zero area" not in text and "fix: list the corners in order" in text


def test_a_simple_polygon_still_loads(tmp_path):
    """The counter-case: a simple (non-convex) outline loads."""
    old = "region: {box: {x: [-1.0, -0.25], y: [-0.6, 0.6]}}"
    poly = "[[-1, -0.6], [-0.25, -0.6], [-0.6, 0.0], [-0.25, 0.6], [-1, 0.6]]"
    scene = load_scene(_edited(tmp_path, old, f"region: {{polygon: {poly}}}"))
    assert scene.optimizer.floor.polygon.shape == (5, 2)


# --- case 11: a result is bound to its scene -------------------------------------------------


@pytest.fixture(scope="module")
def two_scenes(tmp_path_factory):
    """The cutting scene (a) and one of another problem (b: a looser tolerance), and a
    tiny result of b, in memory and saved with placement.save_result."""
    folder = tmp_path_factory.mktemp("bound")
    a = load_scene(cut_copy(folder, "a.yaml"))
    b_file = cut_copy(folder, "b.yaml")
    b_file.write_text(b_file.read_text().replace("position_mm: 0.2", "position_mm: 0.3"))
    b = load_scene(b_file)
    res = placement.optimize(b, **TINY)
    saved = placement.save_result(folder / "b.json", res)
    return a, b, res, saved


def test_validate_refuses_the_result_of_another_scene(two_scenes):
    """Case 11: placement.validate(scene_a, result_of_scene_b) returned a report (or a
    bare ValueError). The result, in memory or loaded from its file, is refused with a
    PlacementError naming the mismatch; with its own scene it validates."""
    a, b, res, saved = two_scenes
    loaded = placement.load_result(saved)
    for given in (res, loaded):
        with pytest.raises(ResultError, match="fix: give"):
            placement.validate(a, given)
        with pytest.raises(PlacementError):
            placement.placed(a, given)
    report = placement.validate(b, loaded)
    assert report.passed in (True, False)  # a report, not an error
    assert placement.placed(b, loaded).q_start.tolist() == res.best.evaluation.q_start.tolist()


def test_a_result_file_round_trips_through_the_library(two_scenes, tmp_path):
    """Case 11, the library's result files: save_result writes the schema scene/result.py
    reads (bound to the scene by its digest), load_result reads it back to the same
    placement and nodes."""
    from placement.scene.digest import scene_digest
    from placement.scene.result import REQUIRED, result_dict

    _, b, res, saved = two_scenes
    loaded = placement.load_result(saved)
    assert isinstance(loaded, placement.ResultFile) and loaded.path == saved
    assert set(REQUIRED) <= set(loaded) and loaded["scene_digest"] == scene_digest(b)
    assert loaded["q_start"] == result_dict(res)["q_start"]
    p = placement.placed(b, loaded)
    assert len(p.nodes) == len(res.best.evaluation.nodes)
    np.testing.assert_array_equal(p.base.pos, res.best.stored.pos)
    with pytest.raises(PlacementError, match="expected an OptimizationResult or a dict"):
        placement.save_result(tmp_path / "x.json", 3)


# --- every file the scene reads is an input (meshes, pose files, URDF meshes) ------------

ARM6 = ROOT / "tests" / "data" / "arm6.urdf"


def poses_and_mesh_scene(folder: Path, many: bool = False) -> Path:
    """The cutting scene in ``folder`` with its contour given as a pose file (``seam.csv``,
    in ``paths: [..., ...]`` when ``many``) and a mesh fixture (``block.stl``) far away."""
    scene = load_scene(cut_copy(folder, "probe.yaml"))
    s = np.linspace(0.0, scene.path.length, 40)
    pos, quat = scene.path.pose(s)
    rows = [",".join(f"{v:.12g}" for v in r) for r in np.hstack([pos, quat])]
    (folder / "seam.csv").write_text("x,y,z,qw,qx,qy,qz\n" + "\n".join(rows) + "\n")
    shutil.copy(ROOT / "models" / "cells" / "riser_block.stl", folder / "block.stl")
    raw = yaml.safe_load((folder / "probe.yaml").read_text())
    raw.pop("history", None)
    raw["path"] = {"poses": {"file": "seam.csv"}}
    if many:
        raw["paths"] = [
            {"name": "a", **raw.pop("path")},
            {"name": "b", "poses": {"file": "seam.csv"}},
        ]
    raw["workcell"] = {"meshes": [{"file": "block.stl", "pos": [-1.5, 0.8, 0.0], "scale": 0.001}]}
    out = folder / "s.yaml"
    out.write_text(yaml.safe_dump(raw, sort_keys=False))
    return out


@pytest.mark.parametrize(
    ("flag", "target", "role"),
    [
        ("--output", "seam.csv", "the scene's path.poses.file"),
        ("--result", "seam.csv", "the scene's path.poses.file"),
        ("--result", "block.stl", "the scene's workcell.meshes[0].file"),
        ("--output", "block.stl", "the scene's workcell.meshes[0].file"),
    ],
    ids=["output-is-poses", "result-is-poses", "result-is-mesh", "output-is-mesh"],
)
def test_an_output_over_a_pose_file_or_a_mesh_fixture_is_refused(
    tmp_path, capsys, monkeypatch, flag, target, role
):
    """`optimize s.yaml --result seam.csv` overwrote the scene's pose file with JSON (the
    check listed only the scene and its two models): now exit 2, one line, nothing
    written."""
    scene = poses_and_mesh_scene(tmp_path)
    monkeypatch.chdir(tmp_path)
    before = snapshot(tmp_path)
    code, out, err = run(["optimize", scene, flag, target, *FAST], capsys)
    line = one_line(err)
    assert code == 2 and out == ""
    assert line.startswith(f"placement: error: {flag}: {target} is also {role} (")
    assert snapshot(tmp_path) == before


def test_every_file_a_scene_reads_is_an_input_and_in_its_digest(tmp_path):
    """The inputs list every file read: ``paths[i]`` pose files, mesh fixtures, a URDF's
    ``package://`` meshes, an MJCF's includes and meshes; each one's bytes change the
    digest (the mesh bytes were left out of it before), and none can be written over."""
    from placement.scene.digest import scene_digest
    from placement.scene.inputs import model_files, scene_inputs

    scene_file = poses_and_mesh_scene(tmp_path / "a", many=True)
    scene = load_scene(scene_file)
    inputs = scene_inputs(scene)
    folder = tmp_path / "a"
    assert inputs["the scene's paths[0].poses.file"] == folder / "seam.csv"
    assert inputs["the scene's paths[1].poses.file"] == folder / "seam.csv"
    assert inputs["the scene's workcell.meshes[0].file"] == folder / "block.stl"
    for name in ("block.stl", "seam.csv"):
        before = scene_digest(scene)
        with pytest.raises(OutputError, match=rf"result: .*{name} is also the scene's "):
            write_outputs(scene, None, tmp_path / "a" / "out.yaml", folder / name)
        data = (folder / name).read_bytes()
        (folder / name).write_bytes(data + b"\n")  # a changed mesh / pose file
        assert scene_digest(load_scene(scene_file)) != before
        (folder / name).write_bytes(data)
        assert scene_digest(load_scene(scene_file)) == before
    # A URDF robot whose link1 is a package:// mesh: the mesh is an input and in the digest.
    pkg = tmp_path / "ws" / "mydesc"
    (pkg / "meshes").mkdir(parents=True)
    (pkg / "meshes" / "tetra.obj").write_text(TETRA_OBJ)
    urdf = pkg / "urdf" / "arm.urdf"
    urdf.parent.mkdir()
    geometry = '<cylinder radius="0.05" length="0.12"/>'
    assert ARM6.read_text().count(geometry) == 1
    mesh = '<mesh filename="package://mydesc/meshes/tetra.obj"/>'
    urdf.write_text(ARM6.read_text().replace(geometry, mesh))
    raw = yaml.safe_load((ROOT / "tests" / "data" / "arm6_scene.yaml").read_text())
    raw["robot"]["model"] = str(urdf)
    (tmp_path / "u.yaml").write_text(yaml.safe_dump(raw))
    urdf_scene = load_scene(tmp_path / "u.yaml")
    found = {p: r for r, p in scene_inputs(urdf_scene).items()}
    obj = pkg / "meshes" / "tetra.obj"
    assert found[obj] == "the scene's robot.model (its file ../meshes/tetra.obj)"
    before = scene_digest(urdf_scene)
    obj.write_text(TETRA_OBJ.replace("0.02 0 0", "0.03 0 0"))
    assert scene_digest(load_scene(tmp_path / "u.yaml")) != before
    with pytest.raises(OutputError, match=r"output: .*tetra\.obj is also the scene's robot"):
        write_outputs(urdf_scene, None, obj, tmp_path / "r.json")
    # An MJCF: its includes (from the main file's folder) and meshdir meshes.
    (tmp_path / "m" / "parts").mkdir(parents=True)
    (tmp_path / "m" / "parts" / "tetra.obj").write_text(TETRA_OBJ)
    (tmp_path / "m" / "assets.xml").write_text(
        '<mujoco><asset><mesh name="t" file="tetra.obj"/></asset></mujoco>'
    )
    (tmp_path / "m" / "top.xml").write_text(
        '<mujoco><compiler meshdir="parts"/><include file="assets.xml"/>'
        '<worldbody><geom type="mesh" mesh="t"/></worldbody></mujoco>'
    )
    files = model_files(tmp_path / "m" / "top.xml")
    assert files == [tmp_path / "m" / n for n in ("top.xml", "assets.xml", "parts/tetra.obj")]


# --- an interrupted write leaves the old files -------------------------------------------


def test_an_exception_mid_write_leaves_the_old_scene_result_and_mjcf(tmp_path, monkeypatch):
    """A write-back that dies half-way through the scene's text, or while serialising the
    result, and a result file whose write dies half-way: the old scene, placed MJCF and
    result files are there byte for byte, and no temporary file is left behind."""
    from placement.scene import result as result_module
    from placement.scene import writeback

    scene = load_scene(cut_copy(tmp_path))
    res = placement.optimize(scene, **TINY, validate=False)  # the files, not the replay
    first = write_outputs(scene, res, scene.file, tmp_path / "r.json", replace=True)
    assert first.refused is None and len(first.files) == 3
    before = snapshot(tmp_path)
    assert len(before) == 3  # the scene, its placed MJCF, the result: nothing else

    def half_then_die(tmp: Path, text: str, final: Path) -> None:
        tmp.write_text(text[: len(text) // 2], encoding="utf-8")
        raise RuntimeError("killed mid-write")

    def no_result_text(payload: dict) -> str:
        raise RuntimeError("killed mid-serialisation")

    scene = load_scene(scene.file)
    for name, fake in (("_write", half_then_die), ("result_text", no_result_text)):
        with monkeypatch.context() as m:
            m.setattr(writeback, name, fake)
            with pytest.raises(RuntimeError, match="killed mid-"):
                write_outputs(scene, res, scene.file, tmp_path / "r.json", replace=True)
        assert snapshot(tmp_path) == before, name
    # save_result: the text written half, then the write fails.
    real = Path.write_text

    def half_write_text(self: Path, text: str, *args, **kwargs) -> int:
        real(self, text[: len(text) // 2], *args, **kwargs)
        raise OSError(28, "No space left on device")

    with monkeypatch.context() as m:
        m.setattr(Path, "write_text", half_write_text)
        with pytest.raises(OutputError, match=r"r\.json: cannot write: No space left"):
            result_module.save_result(tmp_path / "r.json", res)
    assert snapshot(tmp_path) == before
    # The same calls unpatched do write (the failures above were the faults, not the data).
    placement.save_result(tmp_path / "r.json", res)
    assert json.loads((tmp_path / "r.json").read_text())["scene"] == "cut.yaml"


def test_export_over_the_scene_s_pose_file_is_refused(tmp_path, capsys, monkeypatch):
    """`placement export s.yaml -o seam.csv` wrote the joint CSV over the scene's pose
    file (export listed only the scene and the robot): exit 2, one line, nothing written."""
    scene = poses_and_mesh_scene(tmp_path)
    monkeypatch.chdir(tmp_path)
    before = snapshot(tmp_path)
    code, out, err = run(["export", scene, "-o", "seam.csv"], capsys)
    line = one_line(err)
    assert code == 2 and out == ""
    assert line.startswith("placement: error: -o: seam.csv is also the scene's path.poses.file")
    assert snapshot(tmp_path) == before
