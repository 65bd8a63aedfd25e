"""The closed-loop replay: a computed-torque controller drives the arm along the spline
under ``mj_step``, and the ``closed_loop`` check of what it achieves.

The controller is the tool's own, not the model's: it applies joint torques through
``data.qfrc_applied`` and never uses the model's actuators (their ``kp``/``kv`` play no
part; a model without actuators replays the same). At each step of the model's timestep h,
from the measured state (q, q_dot) and the desired motion of the spline at the step's start
(Eq. 8-9 under the speed law), the computed-torque law (inverse-dynamics control)::

    qacc_cmd = qacc_des + Kp (q_des - q) + Kd (q_dot_des - q_dot)
    tau      = mj_inverse(q, q_dot, qacc_cmd)
             = M(q) qacc_cmd + c(q, q_dot) + g(q) - passive forces + joint friction

feeds forward the inverse dynamics of the desired motion (at zero error ``tau`` is the
torque of ``joint_torques`` plus the joints' friction loss) and scales the PD gains by the
joint-space inertia at the configuration, so that every joint's error obeys
e'' + 2 zeta omega e' + omega^2 e = 0 whatever the arm, its inertias or its pose:
Kp = omega^2, Kd = 2 zeta omega with omega = :data:`OMEGA_DT` / h and zeta =
:data:`DAMPING_RATIO`. ``mj_inverse`` runs in discrete time (``invdiscrete``: it inverts
``mj_step`` at the model's integrator, implicit damping included) and qacc_des is the
spline's velocity change over the step, so that at zero error one step lands on the
spline's velocity. With the semi-implicit update of ``mj_step`` the error of one step maps
by a matrix of determinant 1 - 2 zeta omega h and trace 2 - (omega h)^2 - 2 zeta omega h:
omega h = 0.2, zeta = 1 gives two real eigenvalues, 0.69 and 0.87, for every model.

Torque limits are respected: the torque applied is the commanded one clipped to the joint
torque limits (``Robot.torque_limits``); a command beyond a limit is a saturation, and the
check fails for it. The simulation runs on a copy of the robot's model with the base at the
identity and gravity rotated into the base frame (RK4 replaced by ``implicitfast``, see
:func:`servo_model`); actuation and contacts are off (the robot against itself and the
cell is the ``collisions`` check, which excludes the pairs that touch by design, such as a
URDF's base and first link), joint limits and friction loss stay.

Imports from the fitness (the trajectory and tolerance), the robot and the geometry.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from placement.fitness.approximation import Tolerance
from placement.fitness.problem import Problem
from placement.fitness.trajectory import SplineTrajectory
from placement.geometry.pose import Pose
from placement.geometry.rotations import mat_angle
from placement.robot.kinematics import MujocoKinematics
from placement.robot.model import Robot
from placement.sim.checks import DEG, base_model
from placement.sim.report import CheckResult

OMEGA_DT = 0.2
"""Natural frequency of the joint error dynamics times the model's timestep, omega h."""
DAMPING_RATIO = 1.0
"""Damping ratio zeta of the joint error dynamics (critical)."""


def servo_model(robot: Robot, base: Pose) -> mujoco.MjModel:
    """The model the controller drives: :func:`~placement.sim.checks.base_model` with the
    model's actuators and contacts off and discrete-time inverse dynamics on.

    A model integrated by RK4 is replayed with ``implicitfast``: MuJoCo cannot invert RK4
    in discrete time, and RK4 integrates joint damping explicitly, which a light link
    (1 N m s/rad on 5e-5 kg m^2) makes unstable at a 2 ms step whatever the controller.
    Euler and the implicit integrators are kept.
    """
    model = base_model(robot, base)
    model.opt.disableflags |= (
        mujoco.mjtDisableBit.mjDSBL_ACTUATION | mujoco.mjtDisableBit.mjDSBL_CONTACT
    )
    if model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4:
        model.opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_INVDISCRETE
    return model


@dataclass(frozen=True)
class Gains:
    """PD gains per unit of joint-space inertia.

    Attributes:
        omega: Natural frequency [rad/s].
        zeta: Damping ratio.
    """

    omega: float
    zeta: float

    @classmethod
    def for_timestep(cls, h: float) -> Gains:
        """omega = :data:`OMEGA_DT` / h, zeta = :data:`DAMPING_RATIO` (stable, see module)."""
        return cls(OMEGA_DT / h, DAMPING_RATIO)

    @property
    def kp(self) -> float:
        """omega^2 [1/s^2]."""
        return self.omega**2

    @property
    def kd(self) -> float:
        """2 zeta omega [1/s]."""
        return 2.0 * self.zeta * self.omega

    def joint_gains(self, model: mujoco.MjModel, robot: Robot, q: np.ndarray) -> np.ndarray:
        """The joint stiffness and damping M_jj(q) Kp [N m/rad], M_jj(q) Kd [N m s/rad]
        (2, n) at configuration q: the diagonal of ``mj_fullM``, for the report."""
        data = mujoco.MjData(model)
        data.qpos[robot.qpos_adr] = q
        mujoco.mj_forward(model, data)
        full = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, full)
        inertia = np.diag(full)[robot.dof_adr]
        return np.stack([inertia * self.kp, inertia * self.kd])


@dataclass(frozen=True)
class Run:
    """A closed-loop simulation, step by step (k = 0..steps; arrays hold NaN after a
    non-finite state).

    Attributes:
        times: Step times [s] (steps + 1,).
        q_des: The spline at those times [rad] (steps + 1, n).
        q: The simulated joints [rad] (steps + 1, n).
        demand: Torque the controller commanded over step k [N m] (steps, n).
        applied: Torque applied, the demand clipped to the limits [N m] (steps, n).
        steps_done: Steps completed with a finite state.
        warnings: MuJoCo's warnings by name, with their counts.
    """

    times: np.ndarray
    q_des: np.ndarray
    q: np.ndarray
    demand: np.ndarray
    applied: np.ndarray
    steps_done: int
    warnings: dict[str, int]


def simulate(
    model: mujoco.MjModel,
    robot: Robot,
    traj: SplineTrajectory,
    gains: Gains,
    start: np.ndarray | None = None,
) -> Run:
    """Drives ``model`` (a :func:`servo_model`) along ``traj`` with the computed-torque law
    (see module) for the trajectory's duration.

    Args:
        model: The model to simulate (:func:`servo_model`).
        robot: The arm (joint addresses, torque limits).
        traj: The desired motion.
        gains: The PD gains per unit inertia.
        start: Initial joint values [rad] (n,); default the spline's q(0). The initial
            joint speeds are the spline's q_dot(0).
    """
    h = float(model.opt.timestep)
    steps = max(1, math.floor(traj.duration / h + 1e-9))
    ts = np.arange(steps + 1) * h
    qs, qds, _ = traj.at_time(ts)
    qacc_des = np.diff(qds, axis=0) / h  # the velocity change of each step (invdiscrete)
    qa, va = robot.qpos_adr, robot.dof_adr
    limit = robot.torque_limits
    data, inv = mujoco.MjData(model), mujoco.MjData(model)
    data.qpos[qa], data.qvel[va] = qs[0] if start is None else start, qds[0]
    q_sim = np.full_like(qs, np.nan)
    q_sim[0] = data.qpos[qa]
    demand, applied = np.zeros_like(qacc_des), np.zeros_like(qacc_des)
    done = steps
    for k in range(steps):
        inv.qpos[:], inv.qvel[:], inv.qacc[:] = data.qpos, data.qvel, 0.0
        e, e_dot = qs[k] - data.qpos[qa], qds[k] - data.qvel[va]
        inv.qacc[va] = qacc_des[k] + gains.kp * e + gains.kd * e_dot
        mujoco.mj_inverse(model, inv)
        tau = inv.qfrc_inverse.copy()  # other dofs (a gripper): held by their own torque
        demand[k] = tau[va]
        applied[k] = tau[va] = np.clip(tau[va], -limit, limit)
        data.qfrc_applied[:] = tau
        mujoco.mj_step(model, data)
        q_sim[k + 1] = data.qpos[qa]
        if not np.all(np.isfinite(q_sim[k + 1])):
            q_sim[k + 1] = np.nan
            done = k
            break
    warnings = {
        mujoco.mjtWarning(i).name: int(c) for i, c in enumerate(data.warning.number) if c > 0
    }
    return Run(ts, qs, q_sim, demand, applied, done, warnings)


def _tracking_figures(
    scene: Problem, kin: MujocoKinematics, base: Pose, run: Run
) -> dict[str, Any]:
    """The TCP of the run against X_d(s(t)) and against the commanded spline's TCP."""
    ok = slice(0, run.steps_done + 1)
    ts = run.times[ok]
    sim, commanded = kin.forward(run.q[ok], base), kin.forward(run.q_des[ok], base)
    pos, quat = scene.path.pose(scene.speed_law.arc_length(ts, scene.path.length))
    desired = Pose.from_quat(pos, quat)
    ep = np.linalg.norm(sim.pos - desired.pos, axis=-1)
    eo = mat_angle(desired.rot, sim.rot)
    ip, io = int(np.argmax(ep)), int(np.argmax(eo))
    return {
        "max_position_error": float(ep[ip]),
        "t_max_position_error": float(ts[ip]),
        "max_orientation_error": float(eo[io]),
        "t_max_orientation_error": float(ts[io]),
        "max_servo_position_error": float(np.linalg.norm(sim.pos - commanded.pos, axis=-1).max()),
        "max_servo_orientation_error": float(mat_angle(commanded.rot, sim.rot).max()),
        "max_joint_error": np.abs(run.q[ok] - run.q_des[ok]).max(axis=0),
    }


def _effort_figures(robot: Robot, run: Run) -> dict[str, Any]:
    """The torques of the run against the limits: peaks, and the first saturation."""
    n, limits, names = run.steps_done, robot.torque_limits, robot.joint_names
    demand = np.abs(run.demand[:n])
    peak = demand.max(axis=0) if n else np.zeros(robot.n)
    frac = np.where(np.isfinite(limits), peak / limits, 0.0)
    j = int(np.argmax(frac))
    over = demand > limits
    figures: dict[str, Any] = {
        "peak_torque": np.abs(run.applied[:n]).max(axis=0) if n else np.zeros(robot.n),
        "peak_demand": peak,
        "torque_limits": limits,
        "peak_effort": frac,
        "peak_effort_max": float(frac[j]),
        "worst_joint": names[j],
        "saturated_steps": over.sum(axis=0),
        "saturation": None,
    }
    if over.any():
        k = int(np.argmax(over.any(axis=1)))
        i = int(np.argmax(np.where(over[k], demand[k] / limits, 0.0)))
        figures["saturation"] = {
            "t": float(run.times[k]),
            "joint": names[i],
            "demand": float(run.demand[k, i]),
            "limit": float(limits[i]),
        }
    return figures


def closed_loop(
    scene: Problem,
    kin: MujocoKinematics,
    base: Pose,
    traj: SplineTrajectory,
    tracking: Tolerance,
) -> CheckResult:
    """The ``closed_loop`` check: the computed-torque replay (:func:`simulate`) against the
    path and the torque limits.

    Fails when the TCP leaves the tracking tolerance of X_d(s(t)), when a commanded torque
    exceeds a joint's limit (the drive saturates), or on a MuJoCo warning or a non-finite
    state.
    """
    robot = scene.robot
    model = servo_model(robot, base)
    gains = Gains.for_timestep(float(model.opt.timestep))
    run = simulate(model, robot, traj, gains)
    stiffness, damping = gains.joint_gains(model, robot, run.q_des[0])
    stable = run.steps_done == len(run.times) - 1 and not run.warnings
    figures = {
        "controller": "computed_torque",
        "timestep": float(model.opt.timestep),
        "steps": len(run.times) - 1,
        "steps_done": run.steps_done,
        "omega": gains.omega,
        "damping_ratio": gains.zeta,
        "kp": stiffness,
        "kv": damping,
        "position_tolerance": tracking.position,
        "orientation_tolerance": tracking.orientation,
        **_tracking_figures(scene, kin, base, run),
        **_effort_figures(robot, run),
        "warnings": run.warnings,
        "stable": stable,
    }
    tracked = (
        figures["max_position_error"] <= tracking.position
        and figures["max_orientation_error"] <= tracking.orientation
    )
    passed = bool(tracked and figures["saturation"] is None and stable)
    return CheckResult("closed_loop", passed, figures, _message(figures))


def _message(f: dict[str, Any]) -> str:
    """One line: the TCP error, the peak effort (or the saturation), MuJoCo's verdict."""
    parts = [
        f"TCP error {f['max_position_error'] * 1e3:.4f} mm of "
        f"{f['position_tolerance'] * 1e3:g} mm, {DEG * f['max_orientation_error']:.4f} deg "
        f"of {DEG * f['orientation_tolerance']:g} deg "
        f"(servo alone {f['max_servo_position_error'] * 1e3:.4f} mm)",
    ]
    sat = f["saturation"]
    if sat is not None:
        steps = int(np.sum(f["saturated_steps"]))
        parts.append(
            f"{sat['joint']} saturates at t={sat['t']:.3f} s: demands {abs(sat['demand']):.4g} "
            f"N m of {sat['limit']:.4g} ({100 * abs(sat['demand']) / sat['limit']:.1f} %), "
            f"clipped in {steps} joint-steps; peak effort {100 * f['peak_effort_max']:.1f} % "
            f"({f['worst_joint']})"
        )
    else:
        parts.append(f"peak effort {100 * f['peak_effort_max']:.1f} % ({f['worst_joint']})")
    if f["warnings"]:
        parts.append("MuJoCo warnings " + ", ".join(f"{k} x{v}" for k, v in f["warnings"].items()))
    elif f["steps_done"] < f["steps"]:
        parts.append(f"state not finite after {f['steps_done']} of {f['steps']} steps")
    else:
        parts.append("no MuJoCo warnings")
    return "; ".join(parts)
