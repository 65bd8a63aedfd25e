"""The robot: a MuJoCo model of a non-redundant serial arm and its limits."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from placement.errors import RobotModelError

SPEED_LIMITS_NUMERIC = "joint_speed_limits"


@dataclass(frozen=True)
class Robot:
    """A serial arm loaded from MJCF, with the limits the placement checks use.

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
            (inf where the model sets none).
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
    def load(cls, model_path: str | Path, site: str = "tcp", base_body: str = "base") -> Robot:
        """Loads an arm from MJCF.

        Args:
            model_path: MJCF file of the robot (robot-only or a scene including it).
            site: TCP site name.
            base_body: Body whose pose is the base pose.

        Raises:
            RobotModelError: With the file and the missing element named.
        """
        path = Path(model_path)
        if not path.is_file():
            raise RobotModelError(f"{path}: robot model file not found")
        try:
            model = mujoco.MjModel.from_xml_path(str(path))
        except ValueError as exc:
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else "unknown error"
            raise RobotModelError(f"{path}: MuJoCo cannot compile it: {first}") from None
        site_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site)
        if site_id < 0:
            raise RobotModelError(f"{path}: no site named '{site}'; set robot.site in the scene")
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
