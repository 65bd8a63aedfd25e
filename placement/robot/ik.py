"""Inverse kinematics: closed form for the PUMA 560, damped Newton for any 6-joint arm.

The closed form follows Paul & Zhang (1986) for the standard-DH PUMA (Corke's table):
T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) with (d, a, alpha) = (d1, 0, 90deg),
(0, a2, 0), (d3, a3, -90deg), (d4, 0, 90deg), (0, 0, -90deg), (0, 0, 0), and a tool
offset (tool_x, 0, tool_z) in frame 6. The model file carries these numbers in its
``puma_dh`` and ``tool`` custom numerics, and a test holds them to the compiled model.

Branches (the configuration the arm keeps along a path) are named
``<arm>-<elbow>-<wrist>``:

- arm ``right`` when the wrist centre lies in front of the shoulder in the arm plane
  (X >= 0 below), ``left`` otherwise;
- elbow ``up`` when the elbow lies above the shoulder-wrist line (seen from the side
  the arm reaches to), ``down`` otherwise;
- wrist ``noflip`` when q5 >= 0, ``flip`` otherwise.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from placement.errors import RobotModelError
from placement.geometry.pose import Pose
from placement.geometry.rotations import so3_log
from placement.robot.kinematics import Kinematics
from placement.robot.model import Robot

BRANCHES: tuple[str, ...] = tuple(
    f"{a}-{e}-{w}"
    for a, e, w in itertools.product(("right", "left"), ("up", "down"), ("noflip", "flip"))
)
_SIGNS = np.array(
    [
        (1 if a == "right" else -1, 1 if e == "up" else -1, 1 if w == "noflip" else -1)
        for a, e, w in (b.split("-") for b in BRANCHES)
    ]
)


def _wrap(angle: np.ndarray) -> np.ndarray:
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


@dataclass(frozen=True)
class Puma560IK:
    """Closed-form PUMA 560 inverse kinematics in the robot's base frame.

    Attributes:
        d1, a2, a3, d3, d4: Standard-DH dimensions [m].
        tool: TCP offset (x, y, z) in frame 6 [m].
        lower, upper: Joint limits [rad], used to choose among 2 pi wraps of q4 and q6.
    """

    d1: float
    a2: float
    a3: float
    d3: float
    d4: float
    tool: np.ndarray
    lower: np.ndarray
    upper: np.ndarray

    @classmethod
    def from_robot(cls, robot: Robot) -> Puma560IK:
        dh = robot.numeric("puma_dh")
        tool = robot.numeric("tool")
        if dh is None or tool is None or dh.shape != (5,) or tool.shape != (3,):
            raise RobotModelError(
                f"{robot.model_path}: the analytic PUMA IK needs custom numerics 'puma_dh' "
                "(d1 a2 a3 d3 d4) and 'tool' (d6 tool_x tool_z); use ik: newton for other arms"
            )
        d1, a2, a3, d3, d4 = (float(x) for x in dh)
        return cls(d1, a2, a3, d3, d4, np.array([tool[1], 0.0, tool[2]]), robot.lower, robot.upper)

    def branch_signs(self, q: np.ndarray) -> np.ndarray:
        """(arm, elbow, wrist) signs of configurations q (..., 6)."""
        q = np.asarray(q, dtype=float)
        q2, q3, q5 = q[..., 1], q[..., 2], q[..., 4]
        x = self.a2 * np.cos(q2) + self.a3 * np.cos(q2 + q3) - self.d4 * np.sin(q2 + q3)
        arm = np.where(x >= 0.0, 1, -1)
        phi = np.arctan2(self.d4, self.a3)
        elbow = np.where(-np.sin(q3 + phi) * arm >= 0.0, 1, -1)
        wrist = np.where(q5 >= 0.0, 1, -1)
        return np.stack([arm, elbow, wrist], axis=-1)

    def branch_of(self, q: np.ndarray) -> np.ndarray:
        """Index into :data:`BRANCHES` of configurations q (..., 6)."""
        s = self.branch_signs(q)
        return (s[..., 0] < 0) * 4 + (s[..., 1] < 0) * 2 + (s[..., 2] < 0)

    def solve(
        self,
        pose: Pose,
        branch: int | np.ndarray,
        q_ref: np.ndarray | None = None,
        *,
        wrapped_only: bool = False,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Solves for the joint values of one branch, vectorized over poses.

        Args:
            pose: TCP pose(s) in the base frame, pos (..., 3), rot (..., 3, 3).
            branch: Branch index (scalar or per pose), see :data:`BRANCHES`.
            q_ref: Reference configuration(s) (..., 6) [rad]: each joint takes the 2 pi wrap
                nearest it (continuity), and the wrist split at q5 = 0 keeps its q4. None
                (a start configuration): the in-range wrap nearest zero.
            wrapped_only: Return the angles wrapped to (-pi, pi] without choosing wraps.

        Returns:
            q (..., 6) [rad] and ok (...): False where the pose is out of reach.
            Joint limits are not checked here (that is the caller's check, Eq. 15).
        """
        pos, rot = np.asarray(pose.pos, dtype=float), np.asarray(pose.rot, dtype=float)
        shape = pos.shape[:-1]
        signs = _SIGNS[np.broadcast_to(np.asarray(branch), shape)]
        s_arm, s_elbow, s_wrist = signs[..., 0], signs[..., 1], signs[..., 2]
        q_given = q_ref
        q_ref = np.zeros((*shape, 6)) if q_ref is None else np.broadcast_to(q_ref, (*shape, 6))
        # Wrist centre: back off the tool offset along the TCP frame.
        w = pos - np.einsum("...ij,j->...i", rot, self.tool)
        px, py, pz = w[..., 0], w[..., 1], w[..., 2] - self.d1
        r2 = px * px + py * py
        ok = r2 >= self.d3**2
        xx = s_arm * np.sqrt(np.maximum(r2 - self.d3**2, 0.0))
        q1 = np.arctan2(py, px) - np.arctan2(-self.d3, xx)
        l3 = np.hypot(self.a3, self.d4)
        phi = np.arctan2(self.d4, self.a3)
        k = (xx * xx + pz * pz - self.a2**2 - l3**2) / (2.0 * self.a2 * l3)
        ok &= np.abs(k) <= 1.0
        q3 = -phi - s_elbow * s_arm * np.arccos(np.clip(k, -1.0, 1.0))
        c3, s3 = np.cos(q3), np.sin(q3)
        big_a = self.a2 + self.a3 * c3 - self.d4 * s3
        big_b = self.a3 * s3 + self.d4 * c3
        q2 = np.arctan2(pz, xx) - np.arctan2(big_b, big_a)
        # Wrist: R36 = R03^T R06 = Rz(q4) Ry(-q5) Rz(q6), with R03 = Rz(q1) Ry(-(q2+q3)),
        # so R36 = Ry(q23) Rz(-q1) R06, written out row by row (no 3x3 products).
        c1, s1 = np.cos(q1)[..., None], np.sin(q1)[..., None]
        c23, s23 = np.cos(q2 + q3)[..., None], np.sin(q2 + q3)[..., None]
        m0 = c1 * rot[..., 0, :] + s1 * rot[..., 1, :]
        m1 = c1 * rot[..., 1, :] - s1 * rot[..., 0, :]
        m2 = rot[..., 2, :]
        r36 = np.stack([c23 * m0 + s23 * m2, m1, c23 * m2 - s23 * m0], axis=-2)
        sb = np.hypot(r36[..., 0, 2], r36[..., 1, 2])
        b = -s_wrist * np.arctan2(sb, r36[..., 2, 2])  # b = -q5
        sgn = np.where(b >= 0.0, 1.0, -1.0)
        a = np.arctan2(sgn * r36[..., 1, 2], sgn * r36[..., 0, 2])
        c = np.arctan2(sgn * r36[..., 2, 1], -sgn * r36[..., 2, 0])
        # At q5 = 0 only q4 + q6 is defined: keep q4 of the reference.
        degenerate = sb < 1e-12
        a = np.where(degenerate, q_ref[..., 3], a)
        c = np.where(degenerate, np.arctan2(r36[..., 1, 0], r36[..., 0, 0]) - a, c)
        raw = _wrap(np.stack([q1, q2, q3, a, -b, c], axis=-1))
        if wrapped_only:
            return raw, ok
        if q_given is None:  # a start: the in-range wrap nearest zero
            return wrap_into(raw, q_ref, self.lower, self.upper), ok
        # Continuing from q_ref: the wrap nearest it, in range or not; a joint that runs
        # out of its range is then named by the limit check (Eq. 15), not hidden by a jump.
        return wrap_nearest(raw, q_ref), ok

    def march(
        self, poses: Pose, branch: int | np.ndarray, q_start: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """IK along a sequence of poses by continuity from q_start.

        Args:
            poses: K poses along the path per candidate: pos (..., K, 3), rot (..., K, 3, 3).
            branch: Branch per candidate (...).
            q_start: Start configuration per candidate (..., 6).

        Returns:
            q (..., K, 6), each sample the wrap nearest the previous one, and ok (..., K).
        """
        k = poses.pos.shape[-2]
        br = np.broadcast_to(np.asarray(branch)[..., None], poses.pos.shape[:-1])
        raw, ok = self.solve(poses, br, wrapped_only=True)  # one vectorized solve
        q = np.empty_like(raw)
        prev = np.asarray(q_start, dtype=float)
        for i in range(k):
            prev = q[..., i, :] = wrap_nearest(raw[..., i, :], prev)
        return q, ok

    def solve_all(self, pose: Pose, q_ref: np.ndarray | None = None):
        """All 8 branches for one pose: q (8, 6) and ok (8,), in :data:`BRANCHES` order."""
        poses = Pose(np.broadcast_to(pose.pos, (8, 3)), np.broadcast_to(pose.rot, (8, 3, 3)))
        return self.solve(poses, np.arange(8), q_ref)


def pose_error(target: Pose, actual: Pose) -> np.ndarray:
    """6-D error [dp; dr] (..., 6): position [m] and rotation vector [rad], world frame."""
    dr = so3_log(target.rot @ np.swapaxes(actual.rot, -1, -2))
    return np.concatenate([target.pos - actual.pos, dr], axis=-1)


@dataclass(frozen=True)
class NewtonResult:
    q: np.ndarray
    success: bool
    iterations: int
    error: float


def solve_newton(
    kinematics: Kinematics,
    target: Pose,
    q0: np.ndarray,
    *,
    base: Pose | None = None,
    tol_pos: float = 1e-10,
    tol_rot: float = 1e-10,
    max_iter: int = 100,
    damping: float = 1e-6,
) -> NewtonResult:
    """Damped Newton (Levenberg-Marquardt) IK on the geometric Jacobian, any 6-joint arm.

    Steps dq = J^T (J J^T + lambda^2 I)^-1 e with the 6-D pose error e, halving the step
    while it does not reduce |e|, and growing lambda when no step helps. Joint limits are
    not imposed (the caller checks them); the solver stays on the branch of q0 by taking
    small steps from a warm start.

    Args:
        kinematics: Forward kinematics with Jacobian.
        target: Desired TCP pose (world frame if ``base`` is given, else base frame).
        q0: Warm start (n,) [rad].
        base: Base pose, or None for the base frame.
        tol_pos: Position tolerance [m].
        tol_rot: Orientation tolerance [rad].
        max_iter: Iteration cap.
        damping: Initial lambda.

    Returns:
        The solution, whether it met both tolerances, iterations and final |e|.
    """
    q = np.array(q0, dtype=float)
    lam = damping
    pose, jac = kinematics.forward_jacobian(q, base)
    err = pose_error(target, pose)
    for it in range(max_iter):
        if np.linalg.norm(err[:3]) <= tol_pos and np.linalg.norm(err[3:]) <= tol_rot:
            return NewtonResult(q, True, it, float(np.linalg.norm(err)))
        norm = np.linalg.norm(err)
        jjt = jac @ jac.T
        improved = False
        for _ in range(30):
            dq = jac.T @ np.linalg.solve(jjt + lam**2 * np.eye(6), err)
            q_new = q + dq
            pose_new, jac_new = kinematics.forward_jacobian(q_new, base)
            err_new = pose_error(target, pose_new)
            if np.linalg.norm(err_new) < norm:
                q, jac, err, improved = q_new, jac_new, err_new, True
                lam = max(lam / 10.0, 1e-12)
                break
            lam = max(lam * 10.0, 1e-6)
        if not improved:
            break
    ok = np.linalg.norm(err[:3]) <= tol_pos and np.linalg.norm(err[3:]) <= tol_rot
    return NewtonResult(q, bool(ok), it + 1, float(np.linalg.norm(err)))


class BranchSolver(Protocol):
    """IK on one fixed branch, in the base frame, vectorized over poses."""

    def solve(self, pose: Pose, q_ref: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...

    def march(self, poses: Pose, q_start: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """IK at K poses (K, ...) by continuity from q_start: q (K, n), ok (K,)."""
        ...


@dataclass(frozen=True)
class AnalyticBranch:
    """The closed-form PUMA solution restricted to one branch."""

    ik: Puma560IK
    branch: int

    def solve(self, pose: Pose, q_ref: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.ik.solve(pose, self.branch, q_ref)

    def march(self, poses: Pose, q_start: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.ik.march(poses, self.branch, q_start)


@dataclass(frozen=True)
class NewtonBranch:
    """Damped Newton from the reference configuration; stays on its branch by continuity."""

    kinematics: Kinematics

    def solve(self, pose: Pose, q_ref: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        pos = np.asarray(pose.pos)
        if pos.ndim == 1:
            res = solve_newton(self.kinematics, pose, q_ref)
            return wrap_nearest(res.q, q_ref), np.bool_(res.success)
        q_ref = np.broadcast_to(
            q_ref, (*pos.shape[:-1], len(q_ref[-1]) if np.ndim(q_ref) > 1 else len(q_ref))
        )
        out = [solve_newton(self.kinematics, pose[i], q_ref[i]) for i in range(pos.shape[0])]
        q = np.array([r.q for r in out])
        return wrap_nearest(q, q_ref), np.array([r.success for r in out])

    def march(self, poses: Pose, q_start: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        qs, oks = [], []
        prev = np.asarray(q_start, dtype=float)
        for i in range(len(poses.pos)):
            res = solve_newton(self.kinematics, poses[i], prev)
            res = dataclasses.replace(res, q=wrap_nearest(res.q, prev))
            if not res.success:  # later samples would start from a failed solve
                n = len(poses.pos) - i
                return (
                    np.vstack([*qs, np.tile(res.q, (n, 1))]) if qs else np.tile(res.q, (n, 1)),
                    np.array([*oks, *([False] * n)]),
                )
            prev = res.q
            qs.append(res.q)
            oks.append(True)
        return np.array(qs), np.array(oks)
