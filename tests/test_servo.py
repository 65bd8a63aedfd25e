"""The closed-loop replay's computed-torque controller (placement.sim.servo): it follows
every arm on a trajectory within the limits, and fails only where the trajectory is not."""

from __future__ import annotations

import importlib.util
import os
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from placement.fitness.trajectory import SplineTrajectory
from placement.scene.scene import load_scene
from placement.sim.servo import Gains, servo_model, simulate
from placement.sim.validate import CHECKS, scene_placement, validate

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"
SCENES = ROOT / "scenes"
SERVO_ERROR = 5e-5
"""Bound on the TCP error of the servo alone (simulated vs commanded spline) [m]: 50 um."""
EFFORT_GAP = 0.05
"""Bound on |servo effort - open-loop torque fraction| per joint: the applied torque is the
inverse dynamics of the spline plus the joints' friction loss (2 % of the limit on the URDF
arm), within 5 % of each limit."""
# Every shipped arm on a scene of its own; the IRB 2400's 62.5 s weld sped up to 10 s (its
# accelerations stay far inside the limits) to keep the test short.
ARMS = {
    "puma560": (SCENES / "pipe_weld_puma560.yaml", {}),
    "puma560_paper": (SCENES / "paper_puma560.yaml", {}),
    "ur5e": (SCENES / "ur5e_dispense.yaml", {}),
    "abb_irb2400": (SCENES / "irb2400_frame_weld.yaml", {"speed": {"speed": 0.05}}),
    "urdf_arm6": (DATA / "arm6_scene.yaml", {}),
}


def scene_copy(tmp_path: Path, src: Path, name: str, **changes) -> Path:
    """A copy of scene ``src`` in tmp_path (model paths made absolute), sections updated."""
    raw = yaml.safe_load(src.read_text())
    for section in ("robot", "workcell"):
        if raw.get(section) and "model" in raw[section]:
            raw[section]["model"] = str((src.parent / raw[section]["model"]).resolve())
    for key, value in changes.items():
        raw[key] = {**raw[key], **value} if isinstance(raw.get(key), dict) else value
    out = tmp_path / f"{name}.yaml"
    out.write_text(yaml.safe_dump(raw, sort_keys=False))
    return out


def replay(scene_path: Path, *, rejected: str | None = None):
    """The scene's placement replayed; the fitness accepts it, or (``rejected``) rejects
    it for a reason containing that text and it is replayed regardless."""
    scene = load_scene(scene_path)
    placed, note = scene_placement(scene)
    if rejected is None:
        assert note is None
    else:
        assert note is not None and rejected in note, note
    return scene, validate(scene, *placed, dt=0.005)


def assert_follows(report) -> dict:
    """Every check passes, and the closed loop's figures are within the stated bounds."""
    assert [c.name for c in report.checks] == list(CHECKS)
    assert report.failed == [], [(c.name, c.message) for c in report.checks if not c.passed]
    loop = report.check("closed_loop").figures
    assert loop["controller"] == "computed_torque"
    assert loop["steps_done"] == loop["steps"] > 0 and loop["warnings"] == {}
    assert loop["max_servo_position_error"] < SERVO_ERROR
    deviation = report.check("path_deviation").figures["max_position_deviation"]
    assert loop["max_position_error"] <= deviation + SERVO_ERROR
    assert loop["max_position_error"] < loop["position_tolerance"]
    torques = report.check("joint_torques").figures["fraction"]
    assert np.abs(loop["peak_effort"] - torques).max() < EFFORT_GAP
    assert 0.0 < loop["peak_effort_max"] < 1.0 and not np.any(loop["saturated_steps"])
    assert np.all(loop["peak_torque"] <= loop["torque_limits"])
    return loop


@pytest.mark.parametrize("arm", sorted(ARMS))
def test_every_shipped_arm_follows_a_trajectory_within_its_limits(arm, tmp_path):
    """Fails if the servo's own tuning makes a placement that passes every other check fail
    closed_loop (the former position servos: 78 mm and 2187 % effort on the URDF arm)."""
    src, changes = ARMS[arm]
    path = scene_copy(tmp_path, src, arm, **changes) if changes else src
    scene, report = replay(path)
    assert Path(scene.robot.model_path).parent.name == arm or arm == "urdf_arm6"
    loop = assert_follows(report)
    assert len(loop["kp"]) == scene.robot.n and np.all(loop["kp"] > 0.0)


@pytest.mark.parametrize("integrator", ["mjINT_EULER", "mjINT_RK4", "mjINT_IMPLICIT"])
def test_the_model_integrator_does_not_decide(integrator):
    """The URDF arm (its loader picks implicitfast) under the other integrators: the same
    verdict and figures (RK4 is replayed with implicitfast; under RK4 itself the arm's
    damped 0.1 kg flange is unstable at 2 ms whatever the controller)."""
    import mujoco

    scene = load_scene(DATA / "arm6_scene.yaml")
    placed, _ = scene_placement(scene)
    scene.robot.model.opt.integrator = getattr(mujoco.mjtIntegrator, integrator)
    loop = assert_follows(validate(scene, *placed, dt=0.005))
    assert loop["max_servo_position_error"] < 1e-5


def test_the_urdf_arm_has_what_defeated_the_former_servo():
    """The URDF arm is a fair test: its base and first link overlap (a contact at every
    joint angle that the collision check excludes and the replay must not simulate), its
    joints have friction loss, and the loader adds position actuators that the controller
    must not use (it disables them)."""
    import mujoco

    scene = load_scene(DATA / "arm6_scene.yaml")
    model = scene.robot.model
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    bodies = {
        tuple(sorted(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, model.geom_bodyid[g])
                     for g in (c.geom1, c.geom2)))
        for c in data.contact[: data.ncon]
    }  # fmt: skip
    assert ("link1", "link_base") in bodies
    assert np.all(model.dof_frictionloss[scene.robot.dof_adr] == 1.0)
    assert model.nu == 6
    sim = servo_model(scene.robot, scene_placement(scene)[0].base)
    assert sim.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_ACTUATION
    assert sim.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT


@pytest.mark.parametrize("src", [SCENES / "paper_puma560.yaml", DATA / "arm6_scene.yaml"])
def test_the_error_decays_alike_on_every_joint(src):
    """Started 1 mrad off the spline on every joint (against the run started on it), the
    error of a 1.5 t arm and of a 0.1 kg wrist decays alike, without overshoot (the gains
    scale with the inertia at the configuration): after 0.1 s (50 steps of 2 ms,
    omega h = 0.2) below 1 % of the start on every joint, within the torque limits.
    Uniform gains would leave the heavy joints lagging or the light ones unstable."""
    scene = load_scene(src)
    placed, _ = scene_placement(scene)
    traj = SplineTrajectory(placed.nodes, scene.path.length, scene.speed_law)
    model = servo_model(scene.robot, placed.base)
    h = float(model.opt.timestep)
    offset = 1e-3
    gains = Gains.for_timestep(h)
    run = simulate(model, scene.robot, traj, gains, start=placed.q_start + offset)
    nominal = simulate(model, scene.robot, traj, gains)
    assert run.steps_done == len(run.times) - 1 and run.warnings == {}
    assert np.all(np.abs(run.demand) <= scene.robot.torque_limits)  # the linear regime
    err = run.q - nominal.q  # the start's error alone (the nominal run tracks to ~1e-5 rad)
    k = round(0.1 / h)
    assert np.all(err[0] == pytest.approx(offset, abs=1e-12))
    assert np.all(np.abs(err[k:]) < 0.01 * offset), np.abs(err[k])
    assert np.all(err[:k] > -0.01 * offset)  # no overshoot (critically damped)


def test_torque_limit_below_the_trajectory_fails_closed_loop_for_saturation(tmp_path):
    """joint2 of the pipe weld needs 44.6 N m at the start; with a 40 N m limit the
    trajectory is infeasible: joint_torques and closed_loop fail, closed_loop naming the
    saturation of joint2 (the demand near the open-loop torque) and nothing else fails."""
    src = ROOT / "models" / "puma560" / "puma560.xml"
    text, count = re.subn(
        r'(name="joint2"[^>]*actuatorfrcrange=")[^"]*"', r'\g<1>-40 40"', src.read_text()
    )
    assert count == 1
    (tmp_path / "weak.xml").write_text(text)
    weak = scene_copy(
        tmp_path,
        SCENES / "pipe_weld_puma560.yaml",
        "weak",
        robot={"model": str(tmp_path / "weak.xml")},
    )
    scene, report = replay(weak, rejected="joint 2 torque")  # the fitness sees it too
    assert scene.robot.torque_limits[1] == 40.0
    assert report.failed == ["joint_torques", "closed_loop"]
    torques = report.check("joint_torques").figures
    loop = report.check("closed_loop")
    f = loop.figures
    sat = f["saturation"]
    assert sat["joint"] == "joint2" and sat["t"] == 0.0 and sat["limit"] == 40.0
    assert abs(sat["demand"]) == pytest.approx(torques["max_abs_tau"][1], rel=0.02)
    assert f["worst_joint"] == "joint2" and f["peak_effort_max"] > 1.0
    assert f["saturated_steps"][1] > 0 and f["saturated_steps"].sum() == f["saturated_steps"][1]
    assert f["peak_torque"][1] == pytest.approx(40.0)  # the applied torque is clipped
    assert "joint2 saturates at t=0.000 s" in loop.message


def _xarm6_urdf() -> Path | None:
    """The xArm6 URDF of pybullet's data (``XARM6_URDF``, else the installed
    ``pybullet_data`` package), or None."""
    if os.environ.get("XARM6_URDF"):
        return Path(os.environ["XARM6_URDF"])
    spec = importlib.util.find_spec("pybullet_data")
    if spec is None or spec.origin is None:
        return None
    path = Path(spec.origin).parent / "xarm" / "xarm6_robot.urdf"
    return path if path.is_file() else None


@pytest.mark.skipif(_xarm6_urdf() is None, reason="no xArm6 URDF (pip install pybullet)")
def test_third_party_xarm6_follows_its_trajectory(tmp_path):
    """The xArm6 of pybullet's data (UFACTORY's URDF), as installed (no edits: the loader
    resolves its ``package://`` meshes and balances link2's and link3's inertias), on a
    circle that passes every other check: the former position servo failed it (28 mm,
    1025 % effort on joint1: the base and link1 collision hulls overlap 1.3 mm and the
    simulated contact held joint 1; the replay now simulates no contacts, which the
    ``collisions`` check covers)."""
    raw = yaml.safe_load((DATA / "arm6_scene.yaml").read_text())
    raw["robot"] = {
        "model": str(_xarm6_urdf()),
        "ik": "newton",
        "tcp": {"link": "link6", "pos": [0, 0, 0.1]},
    }
    (tmp_path / "xarm.yaml").write_text(yaml.safe_dump(raw))
    scene, report = replay(tmp_path / "xarm.yaml")
    assert any("balanceinertia" in n for n in scene.robot.notes)
    assert_follows(report)
