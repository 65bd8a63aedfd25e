"""The placed MJCF: the whole answer in one file MuJoCo's viewer opens.

The write-back writes ``<scene stem>.placed.xml`` next to the written scene
(:func:`placed_mjcf`): the scene's cell (its ``workcell:`` MJCF and mesh fixtures, or the
default world) with the robot attached at the optimal base pose and the desired path
drawn, all from the one assembly :func:`placement.cell.workcell.assemble` (the robot's
names prefixed :data:`~placement.cell.workcell.ROBOT_PREFIX`); the path as visual-only
capsules, the nodes as spheres with an approach-axis stub, and sites at the desired pose
of the path's ends and nodes (``path_start``, ``path_end``, ``node<i>_pose``; group 5);
and a keyframe :data:`START_KEY` at q_s. So::

    python -m mujoco.viewer --mjcf results/X.placed.xml

shows the answer (load the ``start`` key). Mesh and texture files are written relative
to the file's folder, so it compiles standalone from there. MuJoCo's XML writer keeps 6
significant digits; the poses of the named bodies, frames, sites and joints (the
robot's kinematic chain, its attachment frame, the TCP) and the ``start`` key are
rewritten in full, so the TCP at q_s is on X_d(0) to rounding, which
:func:`check_placed_mjcf` verifies at q_s, at the key and at every node before the file
is renamed into place.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from placement.cell.workcell import ROBOT_PREFIX, Workcell, assemble
from placement.fitness.evaluation import Evaluation
from placement.geometry.rotations import mat_angle
from placement.robot.kinematics import MujocoKinematics
from placement.scene.scene import Scene
from placement.search.base_modes import Stored, stored_pose

__all__ = [
    "MJCF_TOL",
    "START_KEY",
    "check_placed_mjcf",
    "placed_mjcf",
    "placed_mjcf_path",
    "placed_names",
]

MJCF_TOL = 1e-9
"""The placed MJCF must put the TCP where the scene's kinematics do, to this [m, rad]."""
START_KEY = "start"
"""Name of the keyframe at the start configuration q_s."""
_ASSET_TAGS = ("mesh", "hfield", "texture", "skin")


def placed_mjcf_path(scene_out: str | Path) -> Path:
    """The placed MJCF written beside the scene file ``scene_out``: ``<stem>.placed.xml``."""
    scene_out = Path(scene_out)
    return scene_out.parent / f"{scene_out.stem}.placed.xml"


def placed_names(scene: Scene, prefix: str = ROBOT_PREFIX) -> tuple[list[str], str]:
    """The arm's joint names and the TCP site's name in the placed MJCF."""
    return [prefix + n for n in scene.robot.joint_names], prefix + scene.robot.site


def placed_workcell(scene: Scene, stored: Stored, ev: Evaluation) -> Workcell:
    """The assembled cell of the placed MJCF (robot at the stored base, path, sites) with
    the :data:`START_KEY` keyframe added (its spec compiled again)."""
    wc = assemble(scene, stored_pose(stored.pos, stored.quat), nodes=ev.nodes, path_sites=True)
    wc.spec.modelname = f"{scene.name} placed"
    qpos = wc.model.qpos0.copy()
    qpos[wc.qpos_adr] = ev.q_start
    # Position servos on the arm's joints hold q_s when the key is loaded and simulated.
    ctrl = np.zeros(wc.model.nu)
    jnt = {int(j): i for i, j in enumerate(_joint_ids(wc))}
    for a in range(wc.model.nu):
        j = int(wc.model.actuator_trnid[a, 0])
        servo = wc.model.actuator_biastype[a] == mujoco.mjtBias.mjBIAS_AFFINE
        if wc.model.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT and servo and j in jnt:
            ctrl[a] = ev.q_start[jnt[j]]
    wc.spec.add_key(name=START_KEY, qpos=qpos, ctrl=ctrl)
    wc.model = wc.spec.compile()
    return wc


def _joint_ids(wc: Workcell) -> list[int]:
    return [mujoco.mj_name2id(wc.model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in wc.joint_names]


def placed_mjcf(scene: Scene, stored: Stored, out_dir: Path | None, ev: Evaluation) -> str:
    """The placed MJCF's text for a file in ``out_dir``.

    Args:
        scene: The scene (its cell, robot and path).
        stored: The placement written (its base pose).
        out_dir: The folder of the file (asset files are written relative to it), or
            None for absolute asset paths (a model compiled from the string).
        ev: Its evaluation (q_s for the key, the nodes drawn).

    Returns:
        The MJCF text.
    """
    wc = placed_workcell(scene, stored, ev)
    root = ET.fromstring(wc.spec.to_xml())
    _full_precision(root, wc.spec)
    if out_dir is not None:
        _relative_assets(root, Path(out_dir))
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


def _numbers(values: Any) -> str:
    return " ".join(repr(float(x)) for x in np.asarray(values, dtype=float).ravel())


def _full_quat(element: Any, spec: mujoco.MjSpec) -> np.ndarray | None:
    """The element's orientation as a quaternion in full precision, where it was given as
    a quaternion or Euler angles (None otherwise: the writer's digits stay)."""
    kind = element.alt.type
    if kind == mujoco.mjtOrientation.mjORIENTATION_QUAT:
        return np.asarray(element.quat, dtype=float)
    if kind == mujoco.mjtOrientation.mjORIENTATION_EULER:
        euler = np.asarray(element.alt.euler, dtype=float)
        if spec.compiler.degree:
            euler = euler * (math.pi / 180.0)
        quat = np.zeros(4)
        seq = spec.compiler.eulerseq
        seq = seq if isinstance(seq, str) else "".join(map(str, seq))
        mujoco.mju_euler2Quat(quat, euler, seq)
        return quat
    return None


def _full_precision(root: ET.Element, spec: mujoco.MjSpec) -> None:
    """Rewrites, in full precision, the pose attributes the writer gave of the named
    bodies, frames, sites and joints, and the :data:`START_KEY` keyframe's qpos."""
    find = {"body": spec.body, "frame": spec.frame, "site": spec.site, "joint": spec.joint}
    world = root.find("worldbody")
    for el in world.iter() if world is not None else ():
        name = el.get("name")
        if el.tag not in find or not name:
            continue
        obj = find[el.tag](name)
        if obj is None:
            continue
        if "pos" in el.attrib:
            el.set("pos", _numbers(obj.pos))
        if el.tag == "joint":
            if "axis" in el.attrib:
                el.set("axis", _numbers(obj.axis))
            continue
        if "quat" in el.attrib:
            quat = _full_quat(obj, spec)
            if quat is not None:
                el.set("quat", _numbers(quat))
    for keyframe in root.iter("keyframe"):
        for key in list(keyframe):
            if key.get("name") == START_KEY:
                k = spec.key(START_KEY)
                key.set("qpos", _numbers(k.qpos))
                if "ctrl" in key.attrib:
                    key.set("ctrl", _numbers(k.ctrl))
                # Key 0: the one MuJoCo's viewer loads first (Simulation > Key).
                keyframe.remove(key)
                keyframe.insert(0, key)


def _relative_assets(root: ET.Element, out_dir: Path) -> None:
    """Asset files (absolute after assembly) relative to ``out_dir``, the file's folder."""
    out = out_dir.resolve()
    for tag in _ASSET_TAGS:
        for el in root.iter(tag):
            f = el.get("file")
            if f and Path(f).is_absolute():
                el.set("file", Path(os.path.relpath(f, out)).as_posix())
    for compiler in root.iter("compiler"):
        for attr in ("meshdir", "texturedir", "assetdir"):
            compiler.attrib.pop(attr, None)


def check_placed_mjcf(path: Path, scene: Scene, stored: Stored, ev: Evaluation) -> None:
    """MuJoCo loads the file; the TCP at q_s, at the :data:`START_KEY` key and at every
    node is where the scene's kinematics put it.

    Args:
        path: The MJCF file written.
        scene: The scene.
        stored: The placement written (its base pose).
        ev: Its evaluation (q_s and the nodes).

    Raises:
        RuntimeError: The file does not load, or the TCP is off by more than
            :data:`MJCF_TOL` (a bug).
    """
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    joints, site_name = placed_names(scene)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site_name)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, START_KEY)
    jid = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in joints]
    if site < 0 or key < 0 or min(jid) < 0:
        raise RuntimeError(f"{path}: the placed model lacks the TCP site, a joint or its key")
    adr = model.jnt_qposadr[jid]
    kin = MujocoKinematics(scene.robot)
    base = stored_pose(stored.pos, stored.quat)
    key_q = model.key_qpos[key][adr]
    for q in [ev.q_start, key_q, *(n.q for n in ev.nodes)]:
        data.qpos[adr] = q
        mujoco.mj_kinematics(model, data)
        want = kin.forward(q, base)
        dp = float(np.linalg.norm(data.site_xpos[site] - want.pos))
        do = float(mat_angle(data.site_xmat[site].reshape(3, 3), want.rot))
        if dp > MJCF_TOL or do > MJCF_TOL:
            raise RuntimeError(f"{path}: the placed model's TCP is off by {dp:.3g} m, {do:.3g} rad")
    if float(np.max(np.abs(key_q - ev.q_start), initial=0.0)) > MJCF_TOL:
        raise RuntimeError(f"{path}: the {START_KEY!r} key is not at q_s")
