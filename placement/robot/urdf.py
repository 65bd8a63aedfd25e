"""Robot files in: MJCF as written, URDF completed to what the placement needs.

MuJoCo compiles URDF itself; what a URDF does not say the way the placement code reads
it is added here, from the URDF's own data:

- the joint-speed limits (Eq. 16) from each joint's ``<limit velocity>`` [rad/s], as the
  ``joint_speed_limits`` custom numeric (MuJoCo keeps ``effort`` as the joint's
  ``actuatorfrcrange`` but drops ``velocity``);
- position servos on the arm's joints, for a user driving the model in MuJoCo (the replay
  of :mod:`placement.sim.servo` applies its own computed-torque control and ignores them):
  kp = 100 effort [N m/rad] (the full effort at a 10 mrad error), capped so the servo's
  natural frequency on the joint's inertia at home stays below 0.5 / timestep (a URDF has
  no motor armature, and a light wrist would make a stiffer servo unstable), critically
  damped; the ``implicitfast`` integrator, as in the shipped models. The replay adds the
  inverse-dynamics feedforward, so the servos only correct drift;
- a ``home`` keyframe at the in-range joint values nearest zero;
- links joined by fixed joints stay bodies (``fusestatic`` off), so a tool frame such as
  ``tool0`` can carry the TCP.

A TCP given in the scene (``robot.tcp: {link, pos, quat}``, :class:`ToolFrame`) becomes a
site on that body, for URDF and MJCF alike.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from placement.errors import RobotModelError, one_line

SPEED_LIMITS_NUMERIC = "joint_speed_limits"
URDF_SUFFIXES = (".urdf",)
SERVO_KP_PER_EFFORT = 100.0  # [1/rad]: the full effort at a 10 mrad error
SERVO_OMEGA_DT = 0.5  # servo natural frequency x timestep, at most


@dataclass(frozen=True)
class ToolFrame:
    """A TCP on a link: the site the path is followed with.

    Attributes:
        link: Body (URDF link) the tool is mounted on.
        pos: TCP position in the link frame [m].
        quat: TCP orientation in the link frame (w, x, y, z).
        site: Name of the site created.
    """

    link: str
    pos: np.ndarray = field(default_factory=lambda: np.zeros(3))
    quat: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0, 0.0]))
    site: str = "tcp"


def is_urdf(path: str | Path) -> bool:
    return Path(path).suffix.lower() in URDF_SUFFIXES


def mujoco_message(exc: BaseException) -> str:
    """MuJoCo's whole compile/parse message on one line (it spans several, and the
    element and line number it names are on the later ones): :func:`errors.one_line`."""
    return one_line(exc)


@dataclass(frozen=True)
class UrdfJoint:
    """What a URDF says of one movable joint (limits [rad], [rad/s], [N m])."""

    name: str
    kind: str
    lower: float | None
    upper: float | None
    velocity: float | None
    effort: float | None


def urdf_joints(path: Path) -> dict[str, UrdfJoint]:
    """The revolute/continuous/prismatic joints of a URDF by name, with their limits.

    Raises:
        RobotModelError: When the file is not well-formed XML.
    """
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise RobotModelError(f"{path}: not a readable URDF: {exc}") from None

    def number(limit: ET.Element | None, key: str) -> float | None:
        if limit is None or limit.get(key) is None:
            return None
        try:
            return float(limit.get(key))
        except ValueError:
            raise RobotModelError(
                f"{path}: joint limit {key}={limit.get(key)!r} is not a number"
            ) from None

    out = {}
    for j in root.iter("joint"):
        kind = j.get("type", "")
        if kind not in ("revolute", "continuous", "prismatic"):
            continue
        limit = j.find("limit")
        out[j.get("name", "")] = UrdfJoint(
            j.get("name", ""),
            kind,
            number(limit, "lower"),
            number(limit, "upper"),
            number(limit, "velocity"),
            number(limit, "effort"),
        )
    return out


def _complete_urdf(spec: mujoco.MjSpec, path: Path) -> None:
    """Adds the speed numeric, servos and home keyframe a URDF arm needs (see module)."""
    joints = urdf_joints(path)
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    hinges = [j for j in spec.joints if j.type == mujoco.mjtJoint.mjJNT_HINGE]
    speeds, home = [], []
    for j in hinges:
        info = joints.get(j.name)
        if info is None or info.kind == "continuous" or info.lower is None:
            raise RobotModelError(
                f"{path}: joint '{j.name}' has no range; fix: make it revolute with "
                '<limit lower="..." upper="..."/>'
            )
        if info.velocity is None or info.velocity <= 0:
            raise RobotModelError(
                f"{path}: joint '{j.name}' has no joint-speed limit; fix: give "
                '<limit velocity="..."/> [rad/s]'
            )
        speeds.append(info.velocity)
        home.append(float(np.clip(0.0, info.lower, info.upper)))
    spec.add_numeric(name=SPEED_LIMITS_NUMERIC, data=speeds)
    if len(home) != len(spec.joints):
        return  # not a plain arm of hinges: no servos or keyframe (the loader says why)
    # The joint inertias at home size the servos (compiled from a second parse: a spec
    # compiled once no longer carries elements added afterwards into an attach).
    try:
        probe = mujoco.MjSpec.from_file(str(path))
        probe.compiler.fusestatic = False
        model = probe.compile()
    except Exception as exc:
        raise RobotModelError(f"{path}: MuJoCo cannot compile it: {mujoco_message(exc)}") from None
    data = mujoco.MjData(model)
    data.qpos[:] = home
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    try:
        mujoco.mj_fullM(model, data, full)  # MuJoCo >= 3.4: (m, d, dst)
    except TypeError:
        mujoco.mj_fullM(model, full, data.qM)  # earlier: (m, dst, M)
    omega_max = SERVO_OMEGA_DT / model.opt.timestep
    ctrl = []
    for j in hinges:
        info = joints[j.name]
        if info.effort is None or info.effort <= 0:
            continue
        dof = model.jnt_dofadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j.name)]
        inertia = float(full[dof, dof])
        kp = min(SERVO_KP_PER_EFFORT * info.effort, inertia * omega_max**2)
        act = spec.add_actuator(name=f"servo_{j.name}", target=j.name)
        act.trntype = mujoco.mjtTrn.mjTRN_JOINT
        act.set_to_position(kp=kp, kv=2.0 * np.sqrt(kp * inertia))
        act.ctrlrange = [info.lower, info.upper]
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        ctrl.append(home[hinges.index(j)])
    spec.add_key(name="home", qpos=home, ctrl=ctrl if len(ctrl) == len(spec.actuators) else [])


def robot_spec(path: str | Path, tool: ToolFrame | None = None) -> mujoco.MjSpec:
    """The robot's MjSpec: the MJCF as written, or the URDF completed (see module), with
    the scene's TCP site added when ``tool`` is given.

    Raises:
        RobotModelError: With the file and MuJoCo's whole message, or the missing part.
    """
    path = Path(path)
    urdf = is_urdf(path)
    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except Exception as exc:  # MuJoCo raises ValueError with a multi-line text
        kind = "URDF" if urdf else "MJCF"
        raise RobotModelError(
            f"{path}: MuJoCo cannot read the {kind}: {mujoco_message(exc)}"
        ) from None
    if urdf:
        spec.compiler.fusestatic = False
        _complete_urdf(spec, path)
    if tool is not None:
        body = spec.body(tool.link)
        if body is None:
            names = [b.name for b in spec.bodies if b.name and b.name != "world"]
            raise RobotModelError(
                f"{path}: robot.tcp.link: no link named '{tool.link}'; fix: use one of {names}"
            )
        if spec.site(tool.site) is not None:
            raise RobotModelError(
                f"{path}: robot.tcp: the model already has a site '{tool.site}'; fix: drop "
                "robot.tcp, or name another site in robot.site"
            )
        body.add_site(name=tool.site, pos=list(tool.pos), quat=list(tool.quat))
    return spec


def root_link(spec: mujoco.MjSpec) -> str | None:
    """The first body below the world (a URDF's root link), or None."""
    for body in spec.worldbody.bodies:
        return body.name
    return None
