"""Forward kinematics and geometric Jacobians of the arm, for one or many configurations.

Two implementations with one interface:

- :class:`MujocoKinematics` is the reference: ``mj_kinematics`` + ``mj_comPos`` +
  ``mj_jacSite`` on one ``MjData``, one configuration at a time.
- :class:`ChainKinematics` evaluates the same kinematic chain, read from the compiled
  ``MjModel`` (body offsets, joint anchors and axes, the site offset), vectorized over a
  batch in numpy, or by the compiled kernel of :mod:`placement.robot.chain_kernels`
  (numba, where available; :func:`placement.robot.jit.use_compiled`). Tests hold it to the
  reference at 1e-12, and the kernel to the numpy path at 1e-9.

Both return poses of the TCP site and Jacobians J = [J_v; J_w] (6 x n) such that the
twist [v; omega] = J q_dot (v of the site point, omega angular, both in the world frame
when a base pose is given, else in the base frame).
"""

from __future__ import annotations

from typing import Protocol

import mujoco
import numpy as np

from placement.geometry.pose import Pose
from placement.geometry.rotations import quat_to_mat
from placement.robot import chain_kernels
from placement.robot.jit import contiguous, use_compiled
from placement.robot.model import Robot


class Kinematics(Protocol):
    robot: Robot

    def forward(self, q: np.ndarray, base: Pose | None = None) -> Pose: ...

    def forward_jacobian(
        self, q: np.ndarray, base: Pose | None = None
    ) -> tuple[Pose, np.ndarray]: ...


def _to_world(pose: Pose, jac: np.ndarray | None, base: Pose | None):
    """Maps base-frame results to the world frame of ``base`` (per batch row if batched)."""
    if base is None:
        return pose, jac
    world = base @ pose
    if jac is not None:
        r = base.rot if base.rot.ndim == 3 else base.rot[None]
        jac = np.concatenate([r @ jac[:, :3], r @ jac[:, 3:]], axis=1)
    return world, jac


def _base_rows(base: Pose | None, nrow: int) -> tuple[np.ndarray, np.ndarray]:
    """Base positions (N, 3) and rotations (N, 3, 3), contiguous (identity for None)."""
    if base is None:
        return np.zeros((nrow, 3)), np.broadcast_to(np.eye(3), (nrow, 3, 3)).copy()
    pos = contiguous(np.broadcast_to(base.pos, (nrow, 3)), dtype=float)
    rot = contiguous(np.broadcast_to(base.rot, (nrow, 3, 3)), dtype=float)
    return pos, rot


class _Batched:
    """The shared interface: one configuration (n,) or a batch (N, n), optional base."""

    def _run(self, q: np.ndarray, with_jac: bool) -> tuple[Pose, np.ndarray | None]:
        """Base-frame pose (N,) and Jacobians (N, 6, n) of a batch q (N, n)."""
        raise NotImplementedError

    def _batch(self, q: np.ndarray, base: Pose | None, with_jac: bool):
        q = np.asarray(q, dtype=float)
        single = q.ndim == 1
        pose, jac = self._run(q[None] if single else q, with_jac)
        pose, jac = _to_world(pose, jac, base)
        if single:
            pose = pose[0]
            jac = None if jac is None else jac[0]
        return pose, jac

    def forward(self, q: np.ndarray, base: Pose | None = None) -> Pose:
        """TCP pose for q (n,) or (N, n) [rad]."""
        return self._batch(q, base, with_jac=False)[0]

    def forward_jacobian(self, q: np.ndarray, base: Pose | None = None) -> tuple[Pose, np.ndarray]:
        """TCP pose and geometric Jacobian [v; omega] (6, n) or (N, 6, n)."""
        return self._batch(q, base, with_jac=True)


class MujocoKinematics(_Batched):
    """Reference kinematics: MuJoCo calls, one configuration at a time.

    Args:
        robot: The arm.
    """

    def __init__(self, robot: Robot):
        self.robot = robot
        self.data = mujoco.MjData(robot.model)
        self._jacp = np.zeros((3, robot.model.nv))
        self._jacr = np.zeros((3, robot.model.nv))

    def _one(self, q: np.ndarray, with_jac: bool):
        r, d = self.robot, self.data
        d.qpos[r.qpos_adr] = q
        mujoco.mj_kinematics(r.model, d)
        pos = d.site_xpos[r.site_id].copy()
        rot = d.site_xmat[r.site_id].reshape(3, 3).copy()
        if not with_jac:
            return pos, rot, None
        mujoco.mj_comPos(r.model, d)
        mujoco.mj_jacSite(r.model, d, self._jacp, self._jacr, r.site_id)
        jac = np.vstack([self._jacp[:, r.dof_adr], self._jacr[:, r.dof_adr]])
        return pos, rot, jac

    def _run(self, q: np.ndarray, with_jac: bool) -> tuple[Pose, np.ndarray | None]:
        out = [self._one(qi, with_jac) for qi in q]
        pose = Pose(np.array([o[0] for o in out]), np.array([o[1] for o in out]))
        return pose, (np.array([o[2] for o in out]) if with_jac else None)


def _axis_angle_mats(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) about a fixed unit axis by angles (...) [rad]."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    s, c = np.sin(angle)[..., None, None], np.cos(angle)[..., None, None]
    return np.eye(3) + s * k + (1.0 - c) * (k @ k)


class ChainKinematics(_Batched):
    """Vectorized kinematics of the compiled model's serial chain (hinges only).

    Args:
        robot: The arm; its chain of bodies from the base to the TCP site is read once
            from ``robot.model`` (body_pos, body_quat, jnt_pos, jnt_axis, site_pos,
            site_quat), so any edit of the model must be followed by a new instance.
        compiled: Run the compiled kernel (True), the numpy code (False), or choose by
            :func:`placement.robot.jit.use_compiled` (None).
    """

    def __init__(self, robot: Robot, compiled: bool | None = None):
        self.robot = robot
        self.compiled = use_compiled(compiled)
        m = robot.model
        site_body = m.site_bodyid[robot.site_id]
        chain = []
        b = site_body
        while b != robot.base_id:
            chain.append(b)
            b = m.body_parentid[b]
        # Steps: (fixed offset pos, fixed rot, joint index in q or -1, anchor, axis).
        self._steps: list[tuple[np.ndarray, np.ndarray, list[tuple[int, np.ndarray, np.ndarray]]]]
        self._steps = []
        jindex = {int(j): i for i, j in enumerate(robot.joint_ids)}
        for b in reversed(chain):
            joints = [
                (jindex[j], m.jnt_pos[j].copy(), m.jnt_axis[j].copy())
                for j in range(m.body_jntadr[b], m.body_jntadr[b] + m.body_jntnum[b])
            ]
            self._steps.append((m.body_pos[b].copy(), quat_to_mat(m.body_quat[b].copy()), joints))
        # Joints about a body axis through the body origin take the fast path: the index
        # of that axis (0 x, 1 y, 2 z) and its sign, or -1 for a general axis.
        axes = {i: ax for _, _, joints in self._steps for i, _, ax in joints}
        self._axis_index = np.full(len(robot.joint_ids), -1)
        self._axis_sign = np.zeros(len(robot.joint_ids))
        for i in range(len(robot.joint_ids)):
            k = int(np.argmax(np.abs(axes[i])))
            if np.allclose(np.abs(axes[i]), np.eye(3)[k]):
                self._axis_index[i], self._axis_sign[i] = k, float(np.sign(axes[i][k]))
        self._site_pos = m.site_pos[robot.site_id].copy()
        self._site_rot = quat_to_mat(m.site_quat[robot.site_id].copy())
        self.ops = self._chain_ops()

    def _chain_ops(self) -> chain_kernels.ChainOps:
        """The chain as the compiled kernel's ops (the same steps as :meth:`_run`)."""
        kind, vec, mat, axis, joint, kk, sign = [], [], [], [], [], [], []
        for off_pos, off_rot, joints in self._steps:
            pure = np.array_equal(off_rot, np.eye(3))  # R I = R exactly: skip the product
            kind.append(chain_kernels.TRANSLATE if pure else chain_kernels.FIXED)
            vec.append(off_pos), mat.append(off_rot), axis.append(np.zeros(3))
            joint.append(-1), kk.append(0), sign.append(0.0)
            for i, anchor, ax in joints:
                k = int(self._axis_index[i])
                fast = k >= 0 and not np.any(anchor)
                kind.append(chain_kernels.FAST if fast else chain_kernels.GENERAL)
                cross = np.array([[0.0, -ax[2], ax[1]], [ax[2], 0.0, -ax[0]], [-ax[1], ax[0], 0.0]])
                vec.append(anchor), mat.append(cross), axis.append(ax)
                joint.append(i), kk.append(max(k, 0)), sign.append(float(self._axis_sign[i]))
        return chain_kernels.ChainOps(
            np.array(kind, dtype=np.int64),
            np.array(vec, dtype=float).reshape(-1, 3),
            np.array(mat, dtype=float).reshape(-1, 3, 3),
            np.array(axis, dtype=float).reshape(-1, 3),
            np.array(joint, dtype=np.int64),
            np.array(kk, dtype=np.int64),
            np.array(sign, dtype=float),
            contiguous(self._site_pos, dtype=float),
            contiguous(self._site_rot, dtype=float),
        )

    def _batch(self, q: np.ndarray, base: Pose | None, with_jac: bool):
        q = np.asarray(q, dtype=float)
        single = q.ndim == 1
        rows = 1 if single else len(q)
        if (
            not self.compiled
            or q.ndim > 2
            or (base is not None and base.pos.size not in (3, 3 * rows))
        ):
            return super()._batch(q, base, with_jac)  # numpy broadcasts the other shapes
        qq = contiguous(q[None] if single else q)
        bpos, brot = _base_rows(base, len(qq))
        pos, rot, jac = chain_kernels.fk_batch(qq, bpos, brot, self.ops, with_jac)
        if single:
            return Pose(pos[0], rot[0]), (jac[0] if with_jac else None)
        return Pose(pos, rot), (jac if with_jac else None)

    def _run(self, q: np.ndarray, with_jac: bool):
        nb = q.shape[0]
        pos = np.zeros((nb, 3))
        rot = np.broadcast_to(np.eye(3), (nb, 3, 3)).copy()
        anchors, axes = [], []
        for off_pos, off_rot, joints in self._steps:
            # One GEMM/GEMV for the whole batch: (N*3, 3) @ (3, 3) and (N*3, 3) @ (3,).
            pos = pos + (rot.reshape(-1, 3) @ off_pos).reshape(nb, 3)
            rot = (rot.reshape(-1, 3) @ off_rot).reshape(nb, 3, 3)
            for i, anchor, axis in joints:
                k = int(self._axis_index[i])
                fast = k >= 0 and not np.any(anchor)
                if with_jac:
                    anchors.append(pos if fast else pos + rot @ anchor)
                    axes.append(rot[:, :, k] * self._axis_sign[i] if fast else rot @ axis)
                if fast:
                    # Rotation about a local axis k through the origin: R Rot_k(angle) mixes
                    # the other two columns (a, b) = (k+1, k+2) cyclically.
                    angle = q[:, i] * self._axis_sign[i]
                    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
                    a, b = (k + 1) % 3, (k + 2) % 3
                    col_a, col_b = rot[:, :, a], rot[:, :, b]
                    new = np.empty_like(rot)
                    new[:, :, a] = c * col_a + s * col_b
                    new[:, :, b] = c * col_b - s * col_a
                    new[:, :, k] = rot[:, :, k]
                    rot = new
                    continue
                a_world = pos + rot @ anchor
                rj = _axis_angle_mats(axis, q[:, i])
                # Rotation about the anchor: p' = a + R R_j (-a), in the body frame.
                pos = a_world + (rot @ rj) @ (-anchor)
                rot = rot @ rj
        tcp = pos + (rot.reshape(-1, 3) @ self._site_pos).reshape(nb, 3)
        tcp_rot = (rot.reshape(-1, 3) @ self._site_rot).reshape(nb, 3, 3)
        if not with_jac:
            return Pose(tcp, tcp_rot), None
        z = np.stack(axes, axis=2)  # (N, 3, n)
        p = np.stack(anchors, axis=2)
        jv = np.cross(z, tcp[:, :, None] - p, axis=1)
        return Pose(tcp, tcp_rot), np.concatenate([jv, z], axis=1)
