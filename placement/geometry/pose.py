"""Rigid poses: a position and a rotation, composed and inverted in batches."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from placement.errors import ArgumentError
from placement.geometry.rotations import mat_to_quat, quat_to_mat


@dataclass(frozen=True)
class Pose:
    """A rigid transform from a child frame to a parent frame.

    Attributes:
        pos: Origin of the child frame in the parent frame [m], shape (..., 3).
        rot: Rotation matrix of the child frame in the parent frame, shape (..., 3, 3).
    """

    pos: np.ndarray
    rot: np.ndarray

    @classmethod
    def identity(cls) -> Pose:
        return cls(np.zeros(3), np.eye(3))

    @classmethod
    def from_quat(cls, pos: np.ndarray, quat: np.ndarray) -> Pose:
        """From a position [m] and a unit quaternion (w, x, y, z)."""
        return cls(np.asarray(pos, dtype=float), quat_to_mat(np.asarray(quat, dtype=float)))

    @property
    def quat(self) -> np.ndarray:
        """Unit quaternion (w, x, y, z) with w >= 0."""
        return mat_to_quat(self.rot)

    def __matmul__(self, other: Pose) -> Pose:
        """Composition self * other (other expressed in self's child frame)."""
        return Pose(
            self.pos + np.einsum("...ij,...j->...i", self.rot, other.pos),
            self.rot @ other.rot,
        )

    def inverse(self) -> Pose:
        rt = np.swapaxes(self.rot, -1, -2)
        return Pose(-np.einsum("...ij,...j->...i", rt, self.pos), rt)

    def apply(self, points: np.ndarray) -> np.ndarray:
        """Maps points (..., 3) from the child frame to the parent frame."""
        return self.pos + np.einsum("...ij,...j->...i", self.rot, points)

    def __getitem__(self, index: int | slice | np.ndarray) -> Pose:
        return Pose(self.pos[index], self.rot[index])


def check_single_pose(base: object, name: str = "base") -> None:
    """Raises an :class:`~placement.errors.ArgumentError` naming ``name`` unless ``base``
    is one finite :class:`Pose` (pos (3,), rot (3, 3)), as the assembly, the replay and the
    renderer take."""
    if not isinstance(base, Pose):
        raise ArgumentError(
            name,
            f"must be a placement.geometry.pose.Pose, got {type(base).__name__}",
            "give Pose(pos, rot) or Pose.from_quat(pos, quat)",
        )
    if np.shape(base.pos) != (3,) or np.shape(base.rot) != (3, 3):
        raise ArgumentError(name, "must be a single pose (pos (3,), rot (3, 3))", "index it")
    if not (np.all(np.isfinite(base.pos)) and np.all(np.isfinite(base.rot))):
        raise ArgumentError(name, "pose is not finite", "check the placement")
