"""Closed-form inverse kinematics of the PUMA 560 (standard DH, Paul & Zhang 1986).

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

import itertools
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from placement.errors import RobotModelError
from placement.robot import ik_kernels
from placement.robot.closed_form import ClosedFormIK, wrap, zyz_wrist
from placement.robot.model import Robot

PUMA_BRANCHES: tuple[str, ...] = tuple(
    f"{a}-{e}-{w}"
    for a, e, w in itertools.product(("right", "left"), ("up", "down"), ("noflip", "flip"))
)
_SIGNS = np.array(
    [
        (1 if a == "right" else -1, 1 if e == "up" else -1, 1 if w == "noflip" else -1)
        for a, e, w in (b.split("-") for b in PUMA_BRANCHES)
    ]
)


@dataclass(frozen=True)
class Puma560IK(ClosedFormIK):
    """Closed-form PUMA 560 inverse kinematics in the robot's base frame.

    Attributes:
        d1, a2, a3, d3, d4: Standard-DH dimensions [m].
        tool: TCP offset (x, y, z) in frame 6 [m].
        lower, upper: Joint limits [rad], used to choose among 2 pi wraps of q4 and q6.
    """

    branches: ClassVar[tuple[str, ...]] = PUMA_BRANCHES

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

    _SIGNS: ClassVar[np.ndarray] = _SIGNS

    def solve_rows_compiled(self, pos, rot, signs, q_ref4):
        """:meth:`solve_wrapped` by :func:`placement.robot.ik_kernels.puma_rows`."""
        return ik_kernels.puma_rows(
            pos, rot, signs, q_ref4, np.asarray(self.tool, dtype=float),
            self.d1, self.a2, self.a3, self.d3, self.d4,
        )  # fmt: skip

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

    def solve_wrapped(
        self, pos: np.ndarray, rot: np.ndarray, branch: np.ndarray, q_ref: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        signs = _SIGNS[branch]
        s_arm, s_elbow, s_wrist = signs[..., 0], signs[..., 1], signs[..., 2]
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
        # b = -q5, so the "noflip" wrist (q5 >= 0) has b <= 0.
        a, b, c = zyz_wrist(r36, -s_wrist, q_ref[..., 3])
        return wrap(np.stack([q1, q2, q3, a, -b, c], axis=-1)), ok
