"""The robot: a MuJoCo model of a non-redundant serial arm and its limits."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from placement.errors import RobotModelError
from placement.robot.urdf import (
    SPEED_LIMITS_NUMERIC,
    ModelOptions,
    ToolFrame,
    is_urdf,
    mujoco_message,
    prepared_robot_spec,
    robot_spec,
    root_link,
)

__all__ = ["SPEED_LIMITS_NUMERIC", "ModelOptions", "Robot", "ToolFrame"]


@dataclass(frozen=True)
class Robot:
    """A serial arm loaded from MJCF or URDF, with the limits the placement checks use.

    The base body's pose in the file is ignored by the kinematics: poses are computed
    in the base frame and mapped to the world with the base pose under study.

    Attributes:
        model_path: The robot's MJCF file.
        site: Name of the tool-centre-point site.
        base_body: Name of the body whose pose is the robot's base pose.
        model: The compiled model, with the base body reset to the identity pose.
        joint_ids: MuJoCo ids of the arm's hinge joints, from base to tip.
        qpos_adr: qpos addresses of those joints.
        dof_adr: dof addresses of those joints (Jacobian columns).
        lower: Lower joint limits [rad].
        upper: Upper joint limits [rad].
        speed_limits: Joint-speed limits [rad/s] (Eq. 16), from the model's
            ``joint_speed_limits`` custom numeric.
        torque_limits: Symmetric joint-torque limits [N m] from ``actuatorfrcrange``
            (a URDF's ``effort``; inf where the model sets none).
        tool: The TCP the scene added as a site (None: the model's own site).
        options: ROS package folders and locked joints (:class:`ModelOptions`).
        notes: One-line notes of what was changed to compile the file (inertias balanced).
    """

    model_path: Path
    site: str
    base_body: str
    model: mujoco.MjModel = field(repr=False)
    joint_ids: np.ndarray = field(repr=False)
    qpos_adr: np.ndarray = field(repr=False)
    dof_adr: np.ndarray = field(repr=False)
    lower: np.ndarray = field(repr=False)
    upper: np.ndarray = field(repr=False)
    speed_limits: np.ndarray = field(repr=False)
    torque_limits: np.ndarray = field(repr=False)
    tool: ToolFrame | None = None
    options: ModelOptions | None = None
    notes: tuple[str, ...] = ()

    def spec(self) -> mujoco.MjSpec:
        """A fresh MjSpec of the robot as :meth:`load` compiled it (URDF completed, the
        scene's TCP site added, packages resolved, joints locked), for assembling it into a
        cell."""
        return robot_spec(self.model_path, self.tool, self.options)

    @property
    def n(self) -> int:
        """Number of arm joints."""
        return len(self.joint_ids)

    @property
    def site_id(self) -> int:
        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, self.site)

    @property
    def base_id(self) -> int:
        return mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, self.base_body)

    @property
    def joint_names(self) -> list[str]:
        return [mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in self.joint_ids]

    def numeric(self, name: str) -> np.ndarray | None:
        """Returns the model's custom numeric ``name``, or None."""
        nid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_NUMERIC, name)
        if nid < 0:
            return None
        adr, size = self.model.numeric_adr[nid], self.model.numeric_size[nid]
        return np.array(self.model.numeric_data[adr : adr + size])

    def within_limits(self, q: np.ndarray) -> np.ndarray:
        """True where every joint of q (..., n) is inside its range (Eq. 15)."""
        q = np.asarray(q)
        return np.all((q >= self.lower) & (q <= self.upper), axis=-1)

    def keyframe(self, name: str = "home") -> np.ndarray:
        """The arm's joint values in keyframe ``name`` [rad]."""
        kid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_KEY, name)
        if kid < 0:
            raise RobotModelError(f"{self.model_path}: no keyframe '{name}'")
        return np.array(self.model.key_qpos[kid][self.qpos_adr])

    @classmethod
    def load(
        cls,
        model_path: str | Path,
        site: str = "tcp",
        base_body: str | None = None,
        *,
        tool: ToolFrame | None = None,
        options: ModelOptions | None = None,
    ) -> Robot:
        """Loads an arm from MJCF or URDF (see :mod:`placement.robot.urdf`).

        Args:
            model_path: MJCF file of the robot (robot-only or a scene including it), or a
                URDF.
            site: TCP site name (the site ``tool`` creates, when given).
            base_body: Body whose pose is the base pose (default: ``base`` in MJCF, the
                root link in URDF).
            tool: A TCP to add as a site on a link (for models with no TCP site).
            options: ROS package folders (``package://`` URIs) and joints to lock.

        Raises:
            RobotModelError: With the file and the missing element named, or MuJoCo's
                whole message.
        """
        path = Path(model_path)
        if not path.is_file():
            raise RobotModelError(f"{path}: robot model file not found")
        if tool is not None:
            site = tool.site
        prepared = prepared_robot_spec(path, tool, options)
        spec = prepared.spec
        if base_body is None:
            base_body = (root_link(spec) or "base") if is_urdf(path) else "base"
        try:
            model = spec.compile()
        except Exception as exc:  # MuJoCo raises ValueError with a multi-line text
            raise RobotModelError(
                f"{path}: MuJoCo cannot compile it: {mujoco_message(exc)}"
            ) from None
        site_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site)
        if site_id < 0:
            fix = (
                "give robot.tcp: {link, pos, quat} in the scene"
                if is_urdf(path)
                else "set robot.site in the scene, or give robot.tcp: {link, pos, quat}"
            )
            raise RobotModelError(f"{path}: no site named '{site}'; fix: {fix}")
        base_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, base_body)
        if base_id < 0:
            raise RobotModelError(f"{path}: no body named '{base_body}' (the robot base)")
        # The arm's joints are the hinges on the chain from the base to the site's body.
        chain = []
        body = model.site_bodyid[site_id]
        while body != base_id:
            if body == 0:
                raise RobotModelError(f"{path}: site '{site}' is not below body '{base_body}'")
            chain.append(body)
            body = model.body_parentid[body]
        joint_ids = []
        for b in reversed(chain):
            for j in range(model.body_jntadr[b], model.body_jntadr[b] + model.body_jntnum[b]):
                if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                    raise RobotModelError(
                        f"{path}: joint {j} is not a hinge; only hinges are supported"
                    )
                joint_ids.append(j)
        joint_ids = np.array(joint_ids, dtype=int)
        if len(joint_ids) == 0:
            raise RobotModelError(f"{path}: no hinge joints between '{base_body}' and '{site}'")
        names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in joint_ids]
        unlimited = [
            nm for nm, j in zip(names, joint_ids, strict=False) if not model.jnt_limited[j]
        ]
        if unlimited:
            raise RobotModelError(f'{path}: joints {unlimited} have no range; add range="lo hi"')
        ranges = model.jnt_range[joint_ids]
        # Kinematics are computed in the base frame: put the base at the identity.
        model.body_pos[base_id] = 0.0
        model.body_quat[base_id] = (1.0, 0.0, 0.0, 0.0)
        robot = cls(
            model_path=path,
            site=site,
            base_body=base_body,
            model=model,
            joint_ids=joint_ids,
            qpos_adr=model.jnt_qposadr[joint_ids].copy(),
            dof_adr=model.jnt_dofadr[joint_ids].copy(),
            lower=ranges[:, 0].copy(),
            upper=ranges[:, 1].copy(),
            speed_limits=np.zeros(0),
            torque_limits=np.zeros(0),
            tool=tool,
            options=options,
            notes=prepared.notes,
        )
        speed = robot.numeric(SPEED_LIMITS_NUMERIC)
        if speed is None or speed.shape != (len(joint_ids),) or np.any(speed <= 0):
            raise RobotModelError(
                f"{path}: custom numeric '{SPEED_LIMITS_NUMERIC}' must hold "
                f"{len(joint_ids)} positive joint-speed limits [rad/s]"
            )
        frc = np.where(
            model.jnt_actfrclimited[joint_ids].astype(bool),
            np.abs(model.jnt_actfrcrange[joint_ids]).max(axis=1),
            np.inf,
        )
        object.__setattr__(robot, "speed_limits", speed)
        object.__setattr__(robot, "torque_limits", frc)
        return robot
