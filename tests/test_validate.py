"""`placement validate`: the shipped placements pass; deliberately bad ones fail by name."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from placement.cli.main import main
from placement.errors import ArgumentError, PlacementError, SceneError
from placement.fitness.approximation import Tolerance
from placement.scene.result import save_result
from placement.scene.scene import load_scene
from placement.sim.validate import CHECKS, format_report, scene_placement, validate, validate_cell

ROOT = Path(__file__).resolve().parents[1]
PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
PAPER = ROOT / "scenes" / "paper_puma560.yaml"
# A base 0.1 m nearer the fixture than the shipped one (same yaw): feasible for the fitness
# without collisions, but the forearm hits the toggle clamp's handle (found with the checker).
COLLIDING_BASE = [0.1, -0.7, 0.0]


def run(argv: list, capsys: pytest.CaptureFixture) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def scene_copy(tmp_path: Path, src: Path, name: str, **changes) -> Path:
    """A copy of scene ``src`` in tmp_path (model paths made absolute), keys replaced."""
    raw = yaml.safe_load(src.read_text())
    raw["robot"]["model"] = str((src.parent / raw["robot"]["model"]).resolve())
    if raw.get("workcell"):
        raw["workcell"]["model"] = str((src.parent / raw["workcell"]["model"]).resolve())
    for key, value in changes.items():
        if isinstance(value, dict) and isinstance(raw.get(key), dict):
            raw[key] = {**raw[key], **value}
        else:
            raw[key] = value
    out = tmp_path / f"{name}.yaml"
    out.write_text(yaml.safe_dump(raw, sort_keys=False))
    return out


@pytest.fixture(scope="module", params=[PIPE, PAPER], ids=["pipe", "paper"])
def shipped(request):
    scene = load_scene(request.param)
    placed, note = scene_placement(scene)
    gravity = scene.robot.model.opt.gravity.copy()
    report = validate(scene, placed.q_start, placed.base, placed.nodes)
    assert np.array_equal(scene.robot.model.opt.gravity, gravity)  # the shared model is intact
    assert scene.robot.model.jnt_actfrclimited[scene.robot.joint_ids].all()
    return scene, placed, note, report


def test_shipped_placements_pass_every_check(shipped):
    scene, _, note, report = shipped
    assert note is None
    assert [c.name for c in report.checks] == list(CHECKS)
    assert report.passed, [(c.name, c.message) for c in report.checks if not c.passed]
    assert report.samples == round(report.duration / 0.001) + 1
    dev = report.check("path_deviation").figures
    assert dev["max_position_deviation"] <= scene.tolerance.position
    loop = report.check("closed_loop").figures
    assert loop["steps_done"] == loop["steps"] and loop["warnings"] == {}
    # The feedforward servo follows the spline far inside its tolerance.
    assert loop["max_servo_position_error"] < 0.1 * loop["position_tolerance"]
    assert 0.0 < loop["peak_effort_max"] < 1.0
    assert report.check("joint_acceleration").figures["max_fraction"] < 1.0
    assert report.check("collisions").figures["contact"] is None


def test_report_is_json_ready_in_si_units(shipped):
    scene, _, _, report = shipped
    d = json.loads(json.dumps(report.to_dict(), allow_nan=False))
    assert set(d["checks"]) == set(CHECKS) and d["passed"] is True and d["failed"] == []
    torques = d["checks"]["joint_torques"]["figures"]
    assert torques["limits"] == pytest.approx(scene.robot.torque_limits.tolist())
    tol = d["tracking_tolerance"]
    assert tol["position"] == pytest.approx(max(10 * scene.tolerance.position, 1e-3))
    assert tol["orientation"] == pytest.approx(
        max(10 * scene.tolerance.orientation, np.radians(0.5))
    )


def test_cli_table_and_json_of_a_scene(capsys):
    code, out, _ = run(["validate", PIPE], capsys)
    assert code == 0
    for name in CHECKS:
        assert re.search(rf"^{name}\s+pass\s", out, re.M), name
    assert out.rstrip().endswith("PASS")
    code, out, _ = run(["validate", PIPE, "--json", "--dt", "0.002"], capsys)
    assert code == 0
    d = json.loads(out)
    assert set(d["checks"]) == set(CHECKS) and d["passed"] is True
    assert d["dt"] == pytest.approx(0.002) and d["samples"] == 5001
    assert d["source"] == str(PIPE) and d["placement"]["node_count"] >= 2


def test_cli_reads_a_result_file(tmp_path, capsys):
    scene = load_scene(PAPER)
    placed, _ = scene_placement(scene)
    result = {
        "scene": str(PAPER),
        "method": "ga",
        "seed": 0,
        "feasible": True,
        "ammvr": 1.0,
        "q_start": placed.q_start,
        "base": {"pos": placed.base.pos, "quat": placed.base.quat},
        "nodes": [n.to_dict() for n in placed.nodes],
    }
    save_result(tmp_path / "r.json", result)
    code, out, _ = run(["validate", tmp_path / "r.json", "--json"], capsys)
    assert code == 0
    assert json.loads(out)["scene"] == "paper_puma560"
    # The same result naming a scene that is not there: one line, exit 2.
    save_result(tmp_path / "lost.json", {**result, "scene": str(tmp_path / "gone.yaml")})
    code, out, err = run(["validate", tmp_path / "lost.json"], capsys)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "scene:" in err and "gone.yaml" in err


def test_ten_times_faster_speed_law_fails_joint_speed(tmp_path, capsys):
    fast = scene_copy(tmp_path, PIPE, "fast", speed={"type": "constant", "duration": 1.0})
    code, out, _ = run(["validate", fast, "--json"], capsys)
    assert code == 1
    d = json.loads(out)
    speed = d["checks"]["joint_speed"]
    assert not speed["passed"] and speed["figures"]["max_fraction"] > 1.0
    assert "joint_speed" in d["failed"] and d["checks"]["path_deviation"]["passed"]
    assert "fitness rejects" in d["note"]
    code, out, _ = run(["validate", fast], capsys)
    assert code == 1 and re.search(r"^joint_speed\s+FAIL\s", out, re.M)


def test_colliding_base_fails_collisions_and_names_the_contact(tmp_path, capsys):
    bad = scene_copy(tmp_path, PIPE, "collide", base={"pos": COLLIDING_BASE})
    code, out, _ = run(["validate", bad, "--json"], capsys)
    assert code == 1
    d = json.loads(out)
    check = d["checks"]["collisions"]
    assert not check["passed"] and d["failed"] == ["collisions"]
    contact = check["figures"]["contact"]
    assert contact["geom1"].startswith("robot/") and not contact["geom2"].startswith("robot/")
    assert 0.0 <= contact["t"] <= d["duration"] and contact["depth"] > 0.0
    assert contact["geom2"] in check["message"]


def test_tiny_torque_limits_fail_joint_torques(tmp_path, capsys):
    src = ROOT / "models" / "puma560" / "puma560.xml"

    def shrink(m: re.Match) -> str:
        a = 0.01 * float(m.group(2))
        return f'actuatorfrcrange="-{a:g} {a:g}"'

    text, count = re.subn(r'actuatorfrcrange="(-?[\d.]+) ([\d.]+)"', shrink, src.read_text())
    assert count == 6
    (tmp_path / "weak.xml").write_text(text)
    bad = scene_copy(tmp_path, PIPE, "weak", robot={"model": str(tmp_path / "weak.xml")})
    code, out, _ = run(["validate", bad, "--json"], capsys)
    assert code == 1
    d = json.loads(out)
    torques = d["checks"]["joint_torques"]
    assert not torques["passed"] and torques["figures"]["max_fraction"] > 1.0
    assert not d["checks"]["closed_loop"]["passed"]  # the servos need the same torques
    assert d["checks"]["closed_loop"]["figures"]["peak_effort_max"] > 1.0
    assert d["checks"]["joint_speed"]["passed"] and d["checks"]["collisions"]["passed"]


def test_model_without_accel_limits_or_actuators(tmp_path):
    """A model without the acceleration numeric or any actuator: the acceleration check
    reports without a limit, and the closed loop, which never uses the model's actuators,
    follows the spline as it does with them (fails if the servo depended on them)."""
    src = ROOT / "models" / "puma560" / "puma560.xml"
    text, count = re.subn(r'\s*<numeric name="joint_accel_limits"[^>]*/>', "", src.read_text())
    text, count2 = re.subn(r"<actuator>.*</actuator>", "", text, flags=re.S)
    text, count3 = re.subn(r'\s+ctrl="[^"]*"', "", text)  # the keyframe's servo targets
    assert count == 1 and count2 == 1 and count3 == 1
    (tmp_path / "bare.xml").write_text(text)
    copy = scene_copy(tmp_path, PIPE, "bare", robot={"model": str(tmp_path / "bare.xml")})
    scene = load_scene(copy)
    assert scene.robot.model.nu == 0
    placed, _ = scene_placement(scene)
    report = validate(scene, *placed, dt=0.005)
    accel = report.check("joint_acceleration")
    assert accel.passed and "no limit given" in accel.message
    assert accel.figures["max_fraction"] is None and max(accel.figures["max_abs_qddot"]) > 0.0
    loop = report.check("closed_loop")
    assert loop.passed, loop.message
    assert loop.figures["max_servo_position_error"] < 1e-5  # 10 um
    assert report.failed == []
    table = format_report(report)
    assert "|q_ddot| [deg/s^2]" in table and table.endswith("PASS")


def test_tight_tracking_tolerance_fails_closed_loop(capsys):
    code, out, _ = run(
        ["validate", PIPE, "--json", "--dt", "0.005", "--tracking-tolerance", "0.01"], capsys
    )
    assert code == 1
    d = json.loads(out)
    assert d["failed"] == ["closed_loop"]
    assert d["checks"]["closed_loop"]["figures"]["position_tolerance"] == pytest.approx(1e-5)


def test_unreachable_placement_has_no_trajectory(tmp_path, capsys):
    far = scene_copy(tmp_path, PIPE, "far", base={"pos": [3.0, 3.0, 0.0]})
    code, out, _ = run(["validate", far], capsys)
    assert code == 1 and out.startswith("FAIL:") and "no trajectory" in out
    code, out, _ = run(["validate", far, "--json"], capsys)
    assert code == 1 and json.loads(out)["passed"] is False


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["validate", "nowhere.yaml"], "not found"),
        (["validate", "nowhere.json"], "not found"),
        (["validate", "notes.txt"], "neither a result"),
        (["validate", PIPE, "--dt", "0"], "--dt"),
        (["validate", PIPE, "--dt", "0.05"], "--dt"),
        (["validate", PIPE, "--tracking-tolerance", "-1"], "--tracking-tolerance"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(argv, needle, capsys):
    code, out, err = run(argv, capsys)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and needle in err


def test_scene_without_placement_is_a_usage_error(tmp_path, capsys):
    bare = scene_copy(tmp_path, PIPE, "bare", base=None)
    code, _, err = run(["validate", bare], capsys)
    assert code == 2 and "base:" in err and len(err.strip().splitlines()) == 1


def test_api_options_are_checked_up_front(shipped):
    """Every bad argument raises an ArgumentError (a PlacementError, also a ValueError and
    a TypeError) naming the argument in library terms, never a command-line flag."""
    scene, placed, _, _ = shipped
    q, base, nodes = placed
    bad = [
        ({"dt": 0.0}, "dt"),
        ({"dt": True}, "dt"),
        ({"dt": 0.05}, "dt"),
        ({"tracking_tolerance": -1e-3}, "tracking_tolerance"),
        ({"tracking_tolerance": Tolerance(1e-3, 0.0)}, "tracking_tolerance"),
        ({"tracking_tolerance": "1 mm"}, "tracking_tolerance"),
        ({"bogus": 1}, "bogus"),
    ]
    for options, argument in bad:
        with pytest.raises(ArgumentError) as info:
            validate(scene, q, base, nodes, **options)
        assert info.value.argument == argument, options
        assert isinstance(info.value, PlacementError) and "--" not in str(info.value)
    calls = [
        ((scene, q, base, nodes[:1]), "nodes"),
        ((scene, q, base, nodes[:-1]), "nodes"),  # stops short of the path's end
        ((scene, q, base, nodes[::-1]), "nodes"),
        ((scene, q, base, "nodes"), "nodes"),
        ((scene, q, base, [{"s": 0.0}] * 2), "nodes"),
        ((scene, q + 0.1, base, nodes), "q_start"),
        ((scene, q[:3], base, nodes), "q_start"),
        ((scene, q, (base.pos, base.rot), nodes), "base"),
        (("scene.yaml", q, base, nodes), "scene"),
    ]
    for args, argument in calls:
        with pytest.raises(ArgumentError) as info:
            validate(*args)
        assert info.value.argument == argument, argument
    # The ArgumentError is a ValueError and a TypeError, as the bare ones were.
    with pytest.raises(ValueError, match="dt"):
        validate(scene, q, base, nodes, dt=0.0)
    with pytest.raises(TypeError, match="base"):
        validate(scene, q, (base.pos, base.rot), nodes)
    # Result-style dicts work as nodes.
    report = validate(scene, q, base, [n.to_dict() for n in nodes], dt=0.01)
    assert report.passed and report.dt <= 0.01


def test_cell_and_placement_arguments_are_placement_errors(shipped):
    scene, placed, _, _ = shipped
    for placements, options, argument in [
        ([placed, placed], {}, "placements"),
        ([placed.base], {}, "placements[0]"),
        ("placed", {}, "placements"),
        ([placed], {"dt": -1.0}, "dt"),
        ([placed], {"colour": "red"}, "colour"),
    ]:
        with pytest.raises(ArgumentError) as info:
            validate_cell(scene, placements, **options)
        assert info.value.argument == argument
    bare = dataclasses.replace(
        scene, placement=dataclasses.replace(scene.placement, q_start=None, pos=None)
    )
    with pytest.raises(SceneError, match="base: the scene has no placement"):
        scene_placement(bare)
