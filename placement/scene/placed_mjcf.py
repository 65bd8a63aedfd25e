"""The placed MJCF: the robot's model with its base body at the optimal pose.

The write-back writes ``<scene stem>.placed.xml`` next to the written scene
(:func:`placed_mjcf`); MuJoCo loads it and puts the TCP on X_d(0) at q_s, which
:func:`check_placed_mjcf` verifies at q_s and at every node before the file is renamed
into place.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import mujoco
import numpy as np

from placement.fitness.evaluation import Evaluation
from placement.geometry.rotations import mat_angle
from placement.robot.kinematics import MujocoKinematics
from placement.robot.urdf import is_urdf
from placement.scene.scene import Scene
from placement.search.base_modes import Stored, stored_pose

__all__ = ["MJCF_TOL", "check_placed_mjcf", "placed_mjcf", "placed_mjcf_path"]

MJCF_TOL = 1e-9
"""The placed MJCF must put the TCP where the scene's kinematics do, to this [m, rad]."""


def placed_mjcf_path(scene_out: str | Path) -> Path:
    """The placed MJCF written beside the scene file ``scene_out``: ``<stem>.placed.xml``."""
    scene_out = Path(scene_out)
    return scene_out.parent / f"{scene_out.stem}.placed.xml"


def placed_mjcf(scene: Scene, stored: Stored, out_dir: Path) -> str:
    """The robot's MJCF with its base body at the stored pose, for a file in ``out_dir``."""
    model = scene.robot.model_path
    spec = scene.robot.spec()  # as loaded: a URDF completed, the scene's TCP site added
    text = model.read_text() if not is_urdf(model) and scene.robot.tool is None else ""
    has_files = any(a.file for a in [*spec.meshes, *spec.textures, *spec.hfields])
    if text and not has_files and "<include" not in text:
        # A self-contained MJCF as written: edit the base body's tag in its own text, so
        # every other number keeps its digits (MjSpec.to_xml writes 6 significant ones).
        return _with_base_pose(text, scene.robot.base_body, stored, model)
    body = spec.body(scene.robot.base_body)
    body.alt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT
    body.pos = stored.pos
    body.quat = stored.quat
    if has_files and out_dir.resolve() != model.parent.resolve():
        # Asset files are found relative to the MJCF, which now lives elsewhere.
        for attr in ("meshdir", "texturedir"):
            d = model.parent / getattr(spec.compiler, attr)
            setattr(spec.compiler, attr, os.path.relpath(d, out_dir.resolve()))
    # to_xml writes 6 significant digits: restore the frames of the chain in full (a URDF's
    # rpy="-1.5708" is off by 1e-6 rad at 6 digits), and the base pose.
    xml = _exact_frames(spec.to_xml(), spec)
    return _with_base_pose(xml, scene.robot.base_body, stored, model)


def _exact_frames(xml: str, spec: mujoco.MjSpec) -> str:
    """``xml`` with the pos/quat of each named body and site in full precision (from
    ``spec``, whose frames are quaternions after a URDF's or to_xml's parse)."""
    for kind, items in (("body", spec.bodies), ("site", spec.sites)):
        for item in items:
            if not item.name or item.name == "world":
                continue
            if getattr(item, "alt", None) is not None and (
                item.alt.type != mujoco.mjtOrientation.mjORIENTATION_QUAT
            ):
                continue  # an euler/axisangle frame: to_xml wrote it as given
            tag = re.search(rf'<{kind}\b[^>]*\bname="{re.escape(item.name)}"[^>]*?/?>', xml)
            if tag is None:
                continue
            t = re.sub(r'\s(pos|quat)="[^"]*"', "", tag.group(0))
            exact = f' pos="{" ".join(map(repr, map(float, item.pos)))}"'
            exact += f' quat="{" ".join(map(repr, map(float, item.quat)))}"'
            t = t.replace(f'name="{item.name}"', f'name="{item.name}"{exact}', 1)
            xml = xml[: tag.start()] + t + xml[tag.end() :]
    return xml


def _with_base_pose(xml: str, base_body: str, stored: Stored, model: Path) -> str:
    """``xml`` with the base body's pose attributes replaced by the stored pose, in full."""
    name = re.escape(base_body)
    tag = re.search(rf'<body\b[^>]*\bname="{name}"[^>]*>', xml)
    if tag is None:
        raise RuntimeError(f"{model}: body '{base_body}' missing in the MJCF")
    t = re.sub(r'\s(pos|quat|euler|axisangle|xyaxes|zaxis)="[^"]*"', "", tag.group(0))
    exact = f' pos="{" ".join(map(repr, map(float, stored.pos)))}"'
    exact += f' quat="{" ".join(map(repr, map(float, stored.quat)))}"'
    t = t.replace(f'name="{base_body}"', f'name="{base_body}"{exact}', 1)
    return xml[: tag.start()] + t + xml[tag.end() :]


def check_placed_mjcf(path: Path, scene: Scene, stored: Stored, ev: Evaluation) -> None:
    """MuJoCo loads the file, and the TCP at q_s and at every node is where it should be.

    Args:
        path: The MJCF file written.
        scene: The scene.
        stored: The placement written (its base pose).
        ev: Its evaluation (q_s and the nodes).

    Raises:
        RuntimeError: The TCP is off by more than :data:`MJCF_TOL` (a bug).
    """
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, scene.robot.site)
    joint = [
        mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in scene.robot.joint_names
    ]
    adr = model.jnt_qposadr[joint]
    kin = MujocoKinematics(scene.robot)
    base = stored_pose(stored.pos, stored.quat)
    for q in [ev.q_start, *(n.q for n in ev.nodes)]:
        data.qpos[adr] = q
        mujoco.mj_kinematics(model, data)
        want = kin.forward(q, base)
        dp = float(np.linalg.norm(data.site_xpos[site] - want.pos))
        do = float(mat_angle(data.site_xmat[site].reshape(3, 3), want.rot))
        if dp > MJCF_TOL or do > MJCF_TOL:
            raise RuntimeError(f"{path}: the placed model's TCP is off by {dp:.3g} m, {do:.3g} rad")
