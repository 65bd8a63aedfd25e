"""What every closed-form IK family shares: branches, 2 pi wraps, marching along a path.

A family (:mod:`placement.robot.puma`, :mod:`placement.robot.opw`, :mod:`placement.robot.ur`)
implements two methods on batches: :meth:`ClosedFormIK.solve_wrapped` (the joint angles of one
branch per pose, wrapped to (-pi, pi]) and :meth:`ClosedFormIK.branch_signs` (the signs of
the branch a configuration lies on). The wraps a start or a path needs, the march by
continuity, the branch index and the all-branches solve are written once, here.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import ClassVar

import mujoco
import numpy as np

from placement.errors import RobotModelError
from placement.geometry.pose import Pose
from placement.robot import ik_kernels
from placement.robot.jit import contiguous, use_compiled
from placement.robot.model import Robot

FLANGE_SITE = "attachment_site"


def wrap(angle: np.ndarray) -> np.ndarray:
    """Wraps angles to (-pi, pi]."""
    return np.pi - np.mod(np.pi - angle, 2.0 * np.pi)


def wrap_nearest(angle: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """The wrap angle + 2 pi k nearest ref (continuity: the joint does not jump a turn)."""
    two_pi = 2.0 * np.pi
    return angle + two_pi * np.round((ref - angle) / two_pi)


def wrap_into(angle: np.ndarray, ref: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """The wrap nearest ref, moved one turn inward if it leaves [lo, hi] (for a start).

    Falls back to ``angle`` when no wrap fits (the caller's limit check then fails).
    """
    two_pi = 2.0 * np.pi
    cand = wrap_nearest(angle, ref)
    cand = np.where(cand > hi + 1e-12, cand - two_pi, cand)
    cand = np.where(cand < lo - 1e-12, cand + two_pi, cand)
    inside = (cand >= lo - 1e-12) & (cand <= hi + 1e-12)
    return np.where(inside, cand, angle)


def zyz_wrist(r: np.ndarray, s_wrist: np.ndarray, a_ref: np.ndarray):
    """Angles (a, b, c) with r = Rz(a) Ry(b) Rz(c) on the wrist branch sign(b) = s_wrist.

    c is derived from a (as spatialmath's tr2eul does), not from the O(sin b) entries of
    the last row, so the solution keeps full accuracy as b -> 0. At b = 0 only a + c is
    defined: a keeps the reference a_ref.

    Args:
        r: Rotations (..., 3, 3).
        s_wrist: +1 or -1 per rotation (...).
        a_ref: Reference a (...) [rad] for the degenerate wrist.

    Returns:
        a, b, c (each (...)) [rad].
    """
    sb = np.hypot(r[..., 0, 2], r[..., 1, 2])
    degenerate = sb < 1e-12
    a = np.arctan2(s_wrist * r[..., 1, 2], s_wrist * r[..., 0, 2])
    a = np.where(degenerate, a_ref, a)
    ca, sa = np.cos(a), np.sin(a)
    # Rz(-a) r = Ry(b) Rz(c): read b from its first and last rows, c from its second row.
    b = np.arctan2(ca * r[..., 0, 2] + sa * r[..., 1, 2], r[..., 2, 2])
    b = np.where(degenerate, s_wrist * np.abs(b), b)
    c = np.arctan2(ca * r[..., 1, 0] - sa * r[..., 0, 0], ca * r[..., 1, 1] - sa * r[..., 0, 1])
    return a, b, c


def site_offset(robot: Robot, site: str) -> Pose:
    """The pose of the TCP site in the frame of ``site`` (both on one body).

    Raises:
        RobotModelError: When the model has no such site, or the two sites sit on
            different bodies (no fixed offset).
    """
    m = robot.model
    sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, site)
    if sid < 0:
        raise RobotModelError(
            f"{robot.model_path}: the closed-form IK needs a site '{site}' at the flange; "
            "add it to the last link"
        )
    tcp = robot.site_id
    if m.site_bodyid[sid] != m.site_bodyid[tcp]:
        raise RobotModelError(
            f"{robot.model_path}: sites '{site}' and '{robot.site}' must be on the same body "
            "(the tool is rigid on the flange)"
        )

    def local(i: int) -> Pose:
        return Pose.from_quat(m.site_pos[i].copy(), m.site_quat[i].copy())

    return local(sid).inverse() @ local(tcp)


class ClosedFormIK(ABC):
    """A closed-form IK family on an arm's base frame; vectorized over poses.

    Subclasses set :attr:`branches` (readable names, index = branch id) and the joint
    ranges ``lower``/``upper`` [rad], and implement :meth:`solve_wrapped` and
    :meth:`branch_signs`.
    """

    branches: ClassVar[tuple[str, ...]]
    lower: np.ndarray
    upper: np.ndarray
    _REF_JOINT: ClassVar[int] = 3
    """The joint a degenerate wrist keeps from the reference (passed to the kernel)."""

    @abstractmethod
    def solve_wrapped(
        self, pos: np.ndarray, rot: np.ndarray, branch: np.ndarray, q_ref: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles of one branch per TCP pose, each wrapped to (-pi, pi].

        Args:
            pos: TCP positions (..., 3) [m] in the base frame.
            rot: TCP rotations (..., 3, 3).
            branch: Branch index per pose (...).
            q_ref: Reference configurations (..., n) [rad]: a degenerate wrist keeps its
                first wrist joint from here.

        Returns:
            q (..., n) [rad] and ok (...): False where the pose is out of reach (the
            angles are finite there).
        """

    @abstractmethod
    def branch_signs(self, q: np.ndarray) -> np.ndarray:
        """The three +-1 signs (arm, elbow, wrist) of configurations q (..., n) -> (..., 3)."""

    def solve_rows_compiled(
        self, pos: np.ndarray, rot: np.ndarray, signs: np.ndarray, q_ref4: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray] | None:
        """:meth:`solve_wrapped` of rows pos (M, 3), rot (M, 3, 3), branch signs (M, 3),
        the reference of the joint :attr:`_REF_JOINT` (M,) by a compiled kernel
        (:mod:`placement.robot.ik_kernels`), or None where the family has none (the numpy
        code runs)."""
        return None

    def _solve_raw(self, pos, rot, br, ref, compiled: bool | None):
        """:meth:`solve_wrapped`, by the compiled kernel where there is one and it is on."""
        if use_compiled(compiled) and hasattr(self, "_SIGNS"):
            shape = pos.shape[:-1]
            signs = self._SIGNS[np.asarray(br).reshape(-1)].astype(float)
            rows = self.solve_rows_compiled(
                contiguous(pos.reshape(-1, 3)),
                contiguous(rot.reshape(-1, 3, 3)),
                signs,
                contiguous(ref[..., self._REF_JOINT].reshape(-1), dtype=float),
            )
            if rows is not None:
                return rows[0].reshape(*shape, -1), rows[1].reshape(shape)
        return self.solve_wrapped(pos, rot, br, ref)

    def branch_of(self, q: np.ndarray) -> np.ndarray:
        """Index into :attr:`branches` of configurations q (..., n): the signs read as bits
        (a negative arm 4, elbow 2, wrist 1), the order every family lists its names in."""
        s = self.branch_signs(q)
        return (s[..., 0] < 0) * 4 + (s[..., 1] < 0) * 2 + (s[..., 2] < 0)

    def solve(
        self,
        pose: Pose,
        branch: int | np.ndarray,
        q_ref: np.ndarray | None = None,
        *,
        wrapped_only: bool = False,
        compiled: bool | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Solves for the joint values of one branch, vectorized over poses.

        Args:
            pose: TCP pose(s) in the base frame, pos (..., 3), rot (..., 3, 3).
            branch: Branch index (scalar or per pose), see :attr:`branches`.
            q_ref: Reference configuration(s) (..., n) [rad]: each joint takes the 2 pi wrap
                nearest it (continuity), and a degenerate wrist keeps its first joint. None
                (a start configuration): the in-range wrap nearest zero.
            wrapped_only: Return the angles wrapped to (-pi, pi] without choosing wraps.
            compiled: Use the compiled kernel (True), numpy (False), or
                :func:`placement.robot.jit.use_compiled` (None).

        Returns:
            q (..., n) [rad] and ok (...): False where the pose is out of reach.
            Joint limits are not checked here (that is the caller's check, Eq. 15).
        """
        pos, rot = np.asarray(pose.pos, dtype=float), np.asarray(pose.rot, dtype=float)
        shape = pos.shape[:-1]
        n = len(self.lower)
        br = np.broadcast_to(np.asarray(branch), shape)
        ref = np.zeros((*shape, n)) if q_ref is None else np.broadcast_to(q_ref, (*shape, n))
        raw, ok = self._solve_raw(pos, rot, br, ref, compiled)
        if wrapped_only:
            return raw, ok
        if q_ref is None:  # a start: the in-range wrap nearest zero
            return wrap_into(raw, ref, self.lower, self.upper), ok
        # Continuing from q_ref: the wrap nearest it, in range or not; a joint that runs
        # out of its range is then named by the limit check (Eq. 15), not hidden by a jump.
        return wrap_nearest(raw, ref), ok

    def march(
        self,
        poses: Pose,
        branch: int | np.ndarray,
        q_start: np.ndarray,
        compiled: bool | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """IK along a sequence of poses by continuity from q_start.

        Args:
            poses: K poses along the path per candidate: pos (..., K, 3), rot (..., K, 3, 3).
            branch: Branch per candidate (...).
            q_start: Start configuration per candidate (..., n).
            compiled: As :meth:`solve`.

        Returns:
            q (..., K, n), each sample the wrap nearest the previous one, and ok (..., K).
        """
        k = poses.pos.shape[-2]
        br = np.broadcast_to(np.asarray(branch)[..., None], poses.pos.shape[:-1])
        prev = np.asarray(q_start, dtype=float)
        # The reference of a degenerate wrist is the start (the march is coarse anyway).
        ref = np.broadcast_to(prev[..., None, :], (*poses.pos.shape[:-1], prev.shape[-1]))
        raw, ok = self._solve_raw(
            np.asarray(poses.pos, dtype=float), np.asarray(poses.rot, dtype=float), br, ref,
            compiled,
        )  # fmt: skip
        if use_compiled(compiled) and raw.ndim == 3:
            return ik_kernels.march_wraps(contiguous(raw), contiguous(prev)), ok
        q = np.empty_like(raw)
        for i in range(k):
            prev = q[..., i, :] = wrap_nearest(raw[..., i, :], prev)
        return q, ok

    def solve_all(
        self, pose: Pose, q_ref: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Every branch for one pose: q (B, n) and ok (B,), in :attr:`branches` order."""
        nb = len(self.branches)
        poses = Pose(np.broadcast_to(pose.pos, (nb, 3)), np.broadcast_to(pose.rot, (nb, 3, 3)))
        return self.solve(poses, np.arange(nb), q_ref)

    def branch_name(self, q: np.ndarray) -> str:
        """The name of the branch of one configuration q (n,)."""
        return self.branches[int(self.branch_of(q))]
