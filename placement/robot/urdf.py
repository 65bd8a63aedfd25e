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

Robot files as they come (:class:`ModelOptions`, docs/inputs.md):

- ``package://NAME/rest`` mesh URIs (ROS) resolve to a folder NAME: first a
  ``robot.packages: {NAME: folder}`` entry of the scene, else the nearest folder named NAME
  beside or above the URDF (ROS's ``NAME/urdf/x.urdf`` and pybullet's ``x.urdf`` beside
  ``NAME/``), else a folder NAME on ``ROS_PACKAGE_PATH`` (:func:`resolve_package`);
- inertias MuJoCo refuses (``A + B >= C``, CAD rounding) are balanced by MuJoCo's
  ``balanceinertia`` and a one-line note says so (:attr:`PreparedSpec.notes`);
- joints beyond the 6 of a non-redundant arm may be locked at a value
  (``robot.locked_joints: {joint7: 0.0}`` [rad]): the joint is removed and its rotation at
  that value folded into its body's frame.
"""

from __future__ import annotations

import math
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping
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


@dataclass(frozen=True)
class ModelOptions:
    """What the scene says of the robot file beyond its name.

    Attributes:
        packages: ROS package folders by package name, for ``package://NAME/...`` URIs
            (absolute paths; they take precedence over the folders found by search).
        locked_joints: Joints fixed at a value [rad] (hinges) or [m] (slides), by name.
    """

    packages: tuple[tuple[str, Path], ...] = ()
    locked_joints: tuple[tuple[str, float], ...] = ()

    @classmethod
    def of(
        cls,
        packages: Mapping[str, str | Path] | None = None,
        locked_joints: Mapping[str, float] | None = None,
    ) -> ModelOptions:
        """The options from plain mappings (sorted, so equal inputs compare equal)."""
        return cls(
            tuple(sorted((str(k), Path(v)) for k, v in (packages or {}).items())),
            tuple(sorted((str(k), float(v)) for k, v in (locked_joints or {}).items())),
        )


PACKAGE_URI = re.compile(r"^package:/+([^/]+)/(.*)$")
"""A ROS package URI as MuJoCo keeps it (``package://NAME/rest``, or with one slash)."""


def _package_dirs(start: Path, name: str) -> list[Path]:
    """Folders named ``name`` at ``start`` or one of its ancestors, or beside them, nearest
    first: a ROS package holding the URDF (``name/urdf/x.urdf``) or pybullet's layout
    (``x.urdf`` beside ``name/``)."""
    out = []
    for folder in (start, *start.parents):
        if folder.name == name:
            out.append(folder)
        if (folder / name).is_dir():
            out.append(folder / name)
    return out


def _ros_package_path(name: str) -> list[Path]:
    """Folders named ``name`` on ``ROS_PACKAGE_PATH`` (each entry: the package, a folder of
    packages, or a workspace with packages up to 3 levels down), in the variable's order."""
    out = []
    for entry in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep):
        if not entry:
            continue
        root = Path(entry)
        if root.name == name and root.is_dir():
            out.append(root)
            continue
        for folder, dirs, _ in os.walk(root):
            depth = len(Path(folder).relative_to(root).parts)
            if name in dirs:
                out.append(Path(folder) / name)
                break
            if depth >= 2:
                dirs[:] = []
    return out


def resolve_package(name: str, urdf: Path, options: ModelOptions | None = None) -> Path:
    """The folder of ROS package ``name`` for a URDF (see module: the scene's
    ``robot.packages``, then beside or above the URDF, then ``ROS_PACKAGE_PATH``).

    Raises:
        RobotModelError: One line naming the package and the fix.
    """
    given = dict(options.packages) if options is not None else {}
    if name in given:
        if not given[name].is_dir():
            raise RobotModelError(
                f"{urdf}: robot.packages.{name}: folder {given[name]} not found; fix: give the "
                f"folder of the ROS package '{name}' (relative to the scene)"
            )
        return given[name]
    found = _package_dirs(Path(os.path.realpath(urdf)).parent, name) + _ros_package_path(name)
    if not found:
        raise RobotModelError(
            f"{urdf}: ROS package '{name}' (package://{name}/...) not found beside or above the "
            f"URDF nor on ROS_PACKAGE_PATH; fix: give robot.packages: {{{name}: <its folder>}} "
            "in the scene, or add its parent folder to ROS_PACKAGE_PATH"
        )
    return found[0]


def _resolve_meshes(spec: mujoco.MjSpec, path: Path, options: ModelOptions | None) -> None:
    """Rewrites the ``package://`` mesh (and texture) files of ``spec`` to absolute paths."""
    cache: dict[str, Path] = {}
    for item in [*spec.meshes, *spec.textures]:
        m = PACKAGE_URI.match(item.file or "")
        if m is None:
            continue
        name, rest = m.group(1), m.group(2)
        if name not in cache:
            cache[name] = resolve_package(name, path, options)
        file = cache[name] / rest
        if not file.is_file():
            raise RobotModelError(
                f"{path}: {item.file}: no file {file} in package '{name}' ({cache[name]}); "
                f"fix: give robot.packages: {{{name}: <the package folder>}} in the scene"
            )
        item.file = str(file)


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of quaternions (w, x, y, z)."""
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def _lock_joints(spec: mujoco.MjSpec, path: Path, options: ModelOptions | None) -> None:
    """Removes each locked joint, folding its motion at the locked value into its body's
    frame: T_body <- T_body Trans(p) Rot(axis, value) Trans(-p) for a hinge at p, T_body
    Trans(value axis) for a slide."""
    if options is None:
        return
    for name, value in options.locked_joints:
        joint = spec.joint(name)
        if joint is None:
            names = [j.name for j in spec.joints]
            raise RobotModelError(
                f"{path}: robot.locked_joints: no joint named '{name}'; fix: use one of {names}"
            )
        if joint.type not in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE):
            raise RobotModelError(
                f"{path}: robot.locked_joints.{name}: not a hinge or slide joint; fix: lock only "
                "the arm's extra joints"
            )
        lo, hi = joint.range
        if joint.limited != mujoco.mjtLimited.mjLIMITED_FALSE and lo < hi and not lo <= value <= hi:
            raise RobotModelError(
                f"{path}: robot.locked_joints.{name}: {value:g} lies outside the joint's range "
                f"[{lo:g}, {hi:g}]; fix: lock it at a value inside the range"
            )
        _drop_from_keys_and_actuators(spec, joint)
        body = joint.parent
        axis = np.asarray(joint.axis, dtype=float)
        axis = axis / np.linalg.norm(axis)
        pos, quat = np.asarray(body.pos, dtype=float), np.asarray(body.quat, dtype=float)
        quat = quat / np.linalg.norm(quat)
        rb = np.zeros(9)
        mujoco.mju_quat2Mat(rb, quat)
        rb = rb.reshape(3, 3)
        if joint.type == mujoco.mjtJoint.mjJNT_SLIDE:
            body.pos = pos + rb @ (value * axis)
        else:
            p = np.asarray(joint.pos, dtype=float)
            dq = np.array([math.cos(value / 2), *(math.sin(value / 2) * axis)])
            rj = np.zeros(9)
            mujoco.mju_quat2Mat(rj, dq)
            body.pos = pos + rb @ (p - rj.reshape(3, 3) @ p)
            body.quat = _quat_mul(quat, dq)
        spec.delete(joint)


def _unbalanced_links(path: Path) -> list[str]:
    """The URDF's links whose principal moments of inertia fail A + B >= C (1e-9 relative)."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError:
        return []
    out = []
    for link in root.iter("link"):
        inertia = link.find("inertial/inertia")
        if inertia is None:
            continue
        try:
            v = {k: float(inertia.get(k, "0")) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
        except ValueError:
            continue
        full = np.array(
            [
                [v["ixx"], v["ixy"], v["ixz"]],
                [v["ixy"], v["iyy"], v["iyz"]],
                [v["ixz"], v["iyz"], v["izz"]],
            ]
        )
        a, b, c = np.linalg.eigvalsh(full)
        if a + b < c * (1.0 - 1e-9):
            out.append(link.get("name", "?"))
    return out


def _drop_from_keys_and_actuators(spec: mujoco.MjSpec, joint: mujoco.MjsJoint) -> None:
    """Removes a joint about to be deleted from the keyframes (its qpos and qvel entries)
    and deletes the actuators driving it (with their ctrl entries), so an MJCF still
    compiles without it."""
    driven = [a for a in spec.actuators if a.target == joint.name]
    if not spec.keys and not driven:
        return
    model = spec.copy().compile()
    jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, joint.name)
    qadr, vadr = int(model.jnt_qposadr[jid]), int(model.jnt_dofadr[jid])
    uids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, a.name) for a in driven]
    for key in spec.keys:
        if len(key.qpos) == model.nq:
            key.qpos = np.delete(np.asarray(key.qpos), qadr)
        if len(key.qvel) == model.nv:
            key.qvel = np.delete(np.asarray(key.qvel), vadr)
        if len(key.ctrl) == model.nu and uids:
            key.ctrl = np.delete(np.asarray(key.ctrl), uids)
    for act in driven:
        spec.delete(act)


def _balanced(spec: mujoco.MjSpec, path: Path) -> str | None:
    """Turns MuJoCo's ``balanceinertia`` on when the file's inertias fail its triangle
    inequality (A + B >= C), and says so in one line; None when they compile as written.
    A copy is compiled: a compiled spec no longer carries elements added afterwards into an
    attach (the cell's assembly)."""
    try:
        spec.copy().compile()
    except Exception as exc:
        message = mujoco_message(exc)
        if "balanceinertia" not in message:
            return None  # another error: robot_spec's caller reports it
        spec.compiler.balanceinertia = True
        links = _unbalanced_links(path)
        if not links:
            body = re.search(r"Element name '([^']*)'", message)
            links = [body.group(1)] if body else ["?"]
        return (
            f"{path.name}: the inertias of links {', '.join(links)} fail A + B >= C; MuJoCo's "
            "balanceinertia replaced each by the mean of its principal moments (fix the "
            "URDF's <inertia> to keep the file's values)"
        )
    return None


@dataclass
class PreparedSpec:
    """A robot file parsed and made compilable (packages resolved, joints locked, inertias
    balanced), with the notes of what was changed."""

    spec: mujoco.MjSpec
    notes: tuple[str, ...] = ()


def _prepared(path: Path, options: ModelOptions | None) -> PreparedSpec:
    """The file parsed by MuJoCo, with the changes of :class:`ModelOptions` applied."""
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
    _resolve_meshes(spec, path, options)
    note = _balanced(spec, path) if urdf else None  # before a lock's compile of a copy
    _lock_joints(spec, path, options)
    return PreparedSpec(spec, (note,) if note else ())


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


def _complete_urdf(spec: mujoco.MjSpec, path: Path, options: ModelOptions | None) -> None:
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
        model = _prepared(path, options).spec.compile()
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


def robot_spec(
    path: str | Path, tool: ToolFrame | None = None, options: ModelOptions | None = None
) -> mujoco.MjSpec:
    """The robot's MjSpec: the MJCF as written, or the URDF completed (see module), with
    the scene's TCP site added when ``tool`` is given (notes: :func:`prepared_robot_spec`).

    Raises:
        RobotModelError: With the file and MuJoCo's whole message, or the missing part.
    """
    return prepared_robot_spec(path, tool, options).spec


def prepared_robot_spec(
    path: str | Path, tool: ToolFrame | None = None, options: ModelOptions | None = None
) -> PreparedSpec:
    """:func:`robot_spec` with the one-line notes of what was changed to compile the file."""
    path = Path(path)
    prepared = _prepared(path, options)
    spec = prepared.spec
    if is_urdf(path):
        _complete_urdf(spec, path, options)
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
    return prepared


def root_link(spec: mujoco.MjSpec) -> str | None:
    """The first body below the world (a URDF's root link), or None."""
    for body in spec.worldbody.bodies:
        return body.name
    return None
