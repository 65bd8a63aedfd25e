"""The base frame in the forms robot controllers and ROS take.

One rotation, four spellings: the unit quaternion (w, x, y, z) of the result file, the
Euler angles Z-Y'-X'' in degrees with the position in millimetres (the ABB / KUKA habit
for a work object or base frame: KUKA's A, B, C; ABB RobotStudio's Z, Y, X), the URDF's
fixed-axis roll-pitch-yaw (the same rotation, the angles listed in the other order), and
the 4x4 homogeneous matrix.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from placement.geometry.pose import Pose
from placement.geometry.rotations import euler_to_mat, mat_to_quat, quat_to_mat

CONVENTION = (
    "Euler Z-Y'-X'' intrinsic (KUKA A, B, C; ABB Z, Y, X): R = Rz(a) Ry(b) Rx(c), "
    "angles [a, b, c] in deg; the same rotation as fixed-axis roll-pitch-yaw "
    "(URDF rpy = [c, b, a]); quaternion (w, x, y, z), w >= 0; matrix maps base-frame "
    "coordinates to world coordinates [m]"
)
"""The conventions, as the JSON export states them."""
UPRIGHT_TOL = 1e-9
"""How far from 1 the z-z entry of an upright (floor) base's rotation may be."""


def euler_zyx(rot: np.ndarray) -> np.ndarray:
    """Euler angles [a, b, c] [rad] of R = Rz(a) Ry(b) Rx(c) (intrinsic Z-Y'-X'').

    b in [-pi/2, pi/2]; at the singularity |b| = pi/2 (gimbal lock) c is set to 0 and a
    carries the whole turn about z, so the angles still rebuild R.

    Args:
        rot: Rotation matrix (3, 3).
    """
    r = np.asarray(rot, dtype=float)
    sb = -r[2, 0]
    b = float(np.arcsin(np.clip(sb, -1.0, 1.0)))
    if abs(sb) < 1.0 - 1e-12:
        a = float(np.arctan2(r[1, 0], r[0, 0]))
        c = float(np.arctan2(r[2, 1], r[2, 2]))
    else:  # gimbal lock: only a - c (b = +90 deg) or a + c (b = -90 deg) is defined
        a = float(np.arctan2(-r[0, 1], r[1, 1]))
        c = 0.0
    return np.array([a, b, c])


@dataclass(frozen=True)
class BaseFrame:
    """The robot's base in the world, and its spellings.

    Attributes:
        pos: Position [m] (3,).
        quat: Unit quaternion (w, x, y, z), w >= 0 (4,).
    """

    pos: np.ndarray
    quat: np.ndarray

    @classmethod
    def from_pose(cls, base: Pose) -> BaseFrame:
        """From a :class:`Pose` (the rotation normalized through its quaternion)."""
        return cls(np.asarray(base.pos, dtype=float).copy(), mat_to_quat(base.rot))

    @classmethod
    def from_pos_quat(cls, pos: np.ndarray, quat: np.ndarray) -> BaseFrame:
        """From a position [m] and a quaternion (w, x, y, z), normalized, w >= 0."""
        q = np.asarray(quat, dtype=float)
        q = q / np.linalg.norm(q)
        return cls(np.asarray(pos, dtype=float).copy(), q if q[0] >= 0 else -q)

    @property
    def rot(self) -> np.ndarray:
        """Rotation matrix (3, 3)."""
        return quat_to_mat(self.quat)

    @property
    def matrix(self) -> np.ndarray:
        """The 4x4 homogeneous transform, base frame -> world [m]."""
        m = np.eye(4)
        m[:3, :3] = self.rot
        m[:3, 3] = self.pos
        return m

    @property
    def xyz_mm(self) -> np.ndarray:
        """Position [mm] (3,)."""
        return self.pos * 1e3

    @property
    def euler_zyx_deg(self) -> np.ndarray:
        """[a, b, c] [deg] of R = Rz(a) Ry(b) Rx(c) (:func:`euler_zyx`)."""
        return np.degrees(euler_zyx(self.rot))

    @property
    def rpy(self) -> np.ndarray:
        """URDF ``rpy`` [rad]: roll, pitch, yaw about the fixed x, y, z axes."""
        return euler_zyx(self.rot)[::-1].copy()

    @property
    def floor_yaw_deg(self) -> float | None:
        """The yaw [deg] of an upright base (its z axis the world's +z), else None."""
        r = self.rot
        if abs(r[2, 2] - 1.0) > UPRIGHT_TOL:
            return None
        return float(np.degrees(np.arctan2(r[1, 0], r[0, 0])))

    def to_dict(self) -> dict[str, Any]:
        """Every spelling, JSON-ready, with the conventions stated."""
        a, b, c = (float(v) for v in self.euler_zyx_deg)
        out: dict[str, Any] = {
            "convention": CONVENTION,
            "pos_m": self.pos.tolist(),
            "quat_wxyz": self.quat.tolist(),
            "xyz_mm": self.xyz_mm.tolist(),
            "euler_zyx_deg": {"a_z": a, "b_y": b, "c_x": c},
            "matrix": self.matrix.tolist(),
        }
        yaw = self.floor_yaw_deg
        if yaw is not None:
            out["floor"] = {
                "x_m": float(self.pos[0]),
                "y_m": float(self.pos[1]),
                "z_m": float(self.pos[2]),
                "yaw_deg": yaw,
            }
        return out


def quat_from_euler_zyx_deg(angles_deg: np.ndarray) -> np.ndarray:
    """The quaternion (w, x, y, z), w >= 0, of Euler Z-Y'-X'' angles [deg] (the inverse
    of :attr:`BaseFrame.euler_zyx_deg`)."""
    return mat_to_quat(euler_to_mat(np.radians(np.asarray(angles_deg, dtype=float)), "zyx"))
