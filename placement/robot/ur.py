"""Closed-form inverse kinematics of the Universal Robots arms (UR3/5/10/16, CB3 and e-Series).

Standard DH, T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i), with UR's zeros and directions:
(d, a, alpha) = (d1, 0, 90deg), (0, a2, 0), (0, a3, 0), (d4, 0, 90deg), (d5, 0, -90deg),
(d6, 0, 0); a2, a3 < 0 as UR publishes them. The model carries "d1 a2 a3 d4 d5 d6" in its
``ur_dh`` custom numeric; the tool is the fixed offset of the TCP site from the flange site
``attachment_site`` (DH frame 6), read from the MJCF (:func:`closed_form.site_offset`).

The solution follows Hawkins (2013), "Analytic inverse kinematics for the Universal Robots
UR-5/UR-10 arms" (Georgia Tech; the ``ur_kinematics`` package implements it), step by step:
theta1 from the wrist point p05 = p06 - d6 z6 and the offset d4 (his "theta1" step),
theta5 from the approach axis against the joint-2 axis (his "theta5"), theta6 from the
same axis seen in the flange frame (his "theta6"), theta3 by the law of cosines in the
arm plane (his "theta3"), then theta2 and theta4 (his "theta2" and "theta4"). Two changes
for accuracy: cos/sin of theta5 are read from the rotation (z1 . z6 and |z1 x z6|) rather
than acos of a position difference, and theta2 + theta3 + theta4 is read from the rotation
after theta6 (as :func:`closed_form.zyz_wrist` does for a spherical wrist: the frame
R_1^6 = Rz(q2 + q3 + q4) Ry(-q5) Rz(q6) is a ZYZ product), so the pose round-trips at full
accuracy as q5 -> 0.

Branches ``<shoulder>-<elbow>-<wrist>`` (:data:`UR_BRANCHES`, 8 of them):

- shoulder ``right`` when the wrist point p05 lies on the +x1 side of the base axis
  (x1 = (cos q1, sin q1, 0); at q2 = 0 the upper arm points along -x1), i.e. seen from
  above, looking from the base axis to the wrist, the arm's links (offset d4 from the
  base axis along z1) run on the right of that line, as a human right arm does; ``left``
  otherwise. At UR's usual tool-down pose (0, -90, 90, -90, -90, 0) deg the arm is
  ``left``;
- elbow ``up`` when the elbow lies above the line from the shoulder to the wrist-1 joint,
  seen from the side the arm reaches to (sin q3 of the opposite sign to the shoulder's
  +1/-1), ``down`` otherwise;
- wrist ``up`` when sin q5 >= 0, ``down`` otherwise (the usual tool-down poses have
  q5 = -90 deg: ``down``).

Singular cases:

- wrist (sin q5 = 0: joints 2, 3, 4 and 6 parallel): only q2 + q3 + q4 + q6 is defined; q6
  keeps the reference q6 and q4 follows. Near it, q6 (and so q4) is as sensitive to the
  pose as the kinematics makes it, but the pose the solution reaches is exact to rounding;
- shoulder (the wrist point on the cylinder of radius d4 about the base axis, i.e. in the
  arm plane above or below the base axis): the two shoulder branches meet; a finite
  solution is returned (ok), the joint-1 rate needed to pass it is unbounded. Inside that
  cylinder (the wrist point on the base axis included) the pose is out of reach: ok False;
- elbow (arm stretched or folded): the two elbow branches meet at |cos q3| = 1; beyond it
  the pose is out of reach (ok False).

Reach tests allow a relative slack of 1e-12, so that poses computed by forward kinematics
at a boundary (q3 = 0, the shoulder cylinder) solve; the clipped solution is off by no
more than that.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from placement.errors import RobotModelError
from placement.robot import ik_kernels
from placement.robot.closed_form import FLANGE_SITE, ClosedFormIK, site_offset, wrap
from placement.robot.jit import contiguous
from placement.robot.model import Robot

UR_DH_NUMERIC = "ur_dh"
"""The custom numeric of the model with UR's DH lengths d1 a2 a3 d4 d5 d6 [m]."""

UR_BRANCHES: tuple[str, ...] = tuple(
    f"{s}-{e}-{w}"
    for s, e, w in itertools.product(("right", "left"), ("up", "down"), ("up", "down"))
)
_SIGNS = np.array(
    [
        (1 if s == "right" else -1, 1 if e == "up" else -1, 1 if w == "up" else -1)
        for s, e, w in (b.split("-") for b in UR_BRANCHES)
    ]
)
_SLACK = 1e-12
"""Relative slack of the reach tests (see the module docstring)."""
_DEGENERATE = 1e-12
"""|sin q5| below which the wrist counts as singular (q6 kept from the reference)."""


@dataclass(frozen=True)
class UrIK(ClosedFormIK):
    """Closed-form Universal Robots inverse kinematics in the robot's base frame.

    Attributes:
        d1, a2, a3, d4, d5, d6: UR's DH lengths [m] (a2, a3 negative for UR's zeros).
        tool_pos: TCP position in the flange frame (DH frame 6) [m].
        tool_rot: TCP rotation in the flange frame (3, 3).
        lower, upper: Joint limits [rad] (used to choose among 2 pi wraps).
    """

    branches: ClassVar[tuple[str, ...]] = UR_BRANCHES

    d1: float
    a2: float
    a3: float
    d4: float
    d5: float
    d6: float
    tool_pos: np.ndarray
    tool_rot: np.ndarray
    lower: np.ndarray
    upper: np.ndarray

    @classmethod
    def from_robot(cls, robot: Robot) -> UrIK:
        """The solver of a model that declares ``ur_dh`` and has an ``attachment_site``.

        Raises:
            RobotModelError: When ``ur_dh`` is not 6 finite numbers with a2, a3 != 0 and
                d4, d6 >= 0, the arm has not 6 joints, or the flange site is missing or
                not on the TCP's body; the message names the file and the fix.
        """
        dh = robot.numeric(UR_DH_NUMERIC)
        bad = (
            dh is None
            or dh.shape != (6,)
            or not np.all(np.isfinite(dh))
            or dh[1] == 0.0
            or dh[2] == 0.0
            or dh[3] < 0.0
            or dh[5] < 0.0
        )
        if bad:
            got = "missing" if dh is None else f"got {dh.tolist()}"
            raise RobotModelError(
                f"{robot.model_path}: the analytic UR IK needs custom numeric '{UR_DH_NUMERIC}' "
                f"= 6 numbers d1 a2 a3 d4 d5 d6 [m] with a2, a3 != 0 and d4, d6 >= 0 ({got}); "
                'fix: <numeric name="ur_dh" data="0.1625 -0.425 -0.3922 0.1333 0.0997 0.0996"/> '
                "(the UR5e), or use ik: newton"
            )
        if robot.n != 6:
            raise RobotModelError(
                f"{robot.model_path}: the analytic UR IK needs 6 joints, the model has "
                f"{robot.n}; fix: use ik: newton"
            )
        tool = site_offset(robot, FLANGE_SITE)
        d1, a2, a3, d4, d5, d6 = (float(x) for x in dh)
        return cls(
            d1,
            a2,
            a3,
            d4,
            d5,
            d6,
            np.array(tool.pos, dtype=float),
            np.array(tool.rot, dtype=float),
            robot.lower,
            robot.upper,
        )

    _SIGNS: ClassVar[np.ndarray] = _SIGNS
    _REF_JOINT: ClassVar[int] = 5  # a singular wrist keeps q6

    def solve_rows_compiled(self, pos, rot, signs, q_ref4):
        """:meth:`solve_wrapped` by :func:`placement.robot.ik_kernels.ur_rows` (q_ref4: the
        reference q6 here, see ``_REF_JOINT``)."""
        dh = np.array([self.d1, self.a2, self.a3, self.d4, self.d5, self.d6], dtype=float)
        return ik_kernels.ur_rows(
            pos, rot, signs, q_ref4,
            contiguous(self.tool_pos, dtype=float),
            contiguous(self.tool_rot, dtype=float),
            dh, _SLACK, _DEGENERATE,
        )  # fmt: skip

    def branch_signs(self, q: np.ndarray) -> np.ndarray:
        """(shoulder, elbow, wrist) signs (+1 right/up/up, -1 left/down/down) of q (..., 6)."""
        q = np.asarray(q, dtype=float)
        q2, q3 = q[..., 1], q[..., 2]
        q234 = q2 + q3 + q[..., 3]
        # x1 coordinate of the wrist point p05 (Hawkins' theta1 geometry, forward).
        x5 = self.a2 * np.cos(q2) + self.a3 * np.cos(q2 + q3) + self.d5 * np.sin(q234)
        shoulder = np.where(x5 >= 0.0, 1, -1)
        elbow = np.where(np.sin(q3) >= 0.0, -shoulder, shoulder)
        wrist = np.where(np.sin(q[..., 4]) >= 0.0, 1, -1)
        return np.stack([shoulder, elbow, wrist], axis=-1)

    def solve_wrapped(
        self, pos: np.ndarray, rot: np.ndarray, branch: np.ndarray, q_ref: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles of one branch per TCP pose, each wrapped to (-pi, pi].

        Args:
            pos: TCP positions (..., 3) [m] in the base frame.
            rot: TCP rotations (..., 3, 3).
            branch: Branch index per pose (...), see :data:`UR_BRANCHES`.
            q_ref: Reference configurations (..., 6) [rad]: a singular wrist keeps q6 from
                here.

        Returns:
            q (..., 6) [rad] and ok (...): False where the pose is out of reach (finite
            angles there).
        """
        signs = _SIGNS[np.asarray(branch)]
        s_sh, s_el, s_wr = signs[..., 0], signs[..., 1], signs[..., 2]
        # Flange pose T06 = T_tcp T_tool^-1.
        r06 = np.einsum("...ij,kj->...ik", rot, self.tool_rot)
        p06 = pos - np.einsum("...ij,j->...i", r06, self.tool_pos)
        z6 = r06[..., :, 2]
        # theta1 (Hawkins): the wrist point p05 lies at d4 along z1 = (s1, -c1, 0) from the
        # base axis: r sin(q1 - psi) = d4, so q1 = psi + atan2(d4, +-sqrt(r^2 - d4^2)).
        p05 = p06 - self.d6 * z6
        px, py = p05[..., 0], p05[..., 1]
        r = np.hypot(px, py)
        ok = r >= self.d4 * (1.0 - _SLACK)
        h = np.sqrt(np.maximum((r - self.d4) * (r + self.d4), 0.0))
        q1 = np.arctan2(py, px) + np.arctan2(self.d4, s_sh * h)
        c1, s1 = np.cos(q1), np.sin(q1)
        # R16 = R01^T R06 with R01 = [x1 y1 z1] = [(c1, s1, 0), (0, 0, 1), (s1, -c1, 0)]:
        # R16 = Rz(q234) Ry(-q5) Rz(q6), a ZYZ product with b = -q5.
        row0 = c1[..., None] * r06[..., 0, :] + s1[..., None] * r06[..., 1, :]
        row1 = r06[..., 2, :]
        row2 = s1[..., None] * r06[..., 0, :] - c1[..., None] * r06[..., 1, :]
        # theta6 (Hawkins): z1 in the flange frame is (c6 s5, -s6 s5, c5), the last row.
        s_b = -s_wr  # the sign of b = -q5
        sin5 = np.hypot(row2[..., 0], row2[..., 1])
        degenerate = sin5 < _DEGENERATE
        q6 = np.arctan2(s_b * row2[..., 1], -s_b * row2[..., 0])
        q6 = np.where(degenerate, q_ref[..., 5], q6)
        c6, s6 = np.cos(q6), np.sin(q6)
        # M = R16 Rz(-q6) = Rz(q234) Ry(b): q234 from its second column (-s234, c234, 0),
        # b from its last row (-sb, 0, cb): both well conditioned (full-size entries).
        m01 = row0[..., 0] * s6 + row0[..., 1] * c6
        m11 = row1[..., 0] * s6 + row1[..., 1] * c6
        m20 = row2[..., 0] * c6 - row2[..., 1] * s6
        q234 = np.arctan2(-m01, m11)
        b = np.arctan2(-m20, row2[..., 2])
        b = np.where(degenerate, s_b * np.abs(b), b)
        q5 = -b
        # theta3 (Hawkins): the wrist-1 point p03 = p05 - d5 z4 - d4 z1 in the arm plane,
        # z4 = s234 x1 - c234 y1; (X, Y) its coordinates along x1 and y1 = z0 from the
        # shoulder, X + iY = e^{i q2} (a2 + a3 e^{i q3}).
        s234, c234 = np.sin(q234), np.cos(q234)
        x = c1 * px + s1 * py - self.d5 * s234
        y = p05[..., 2] - self.d1 + self.d5 * c234
        k = (x * x + y * y - self.a2**2 - self.a3**2) / (2.0 * self.a2 * self.a3)
        ok &= np.abs(k) <= 1.0 + _SLACK
        q3 = -s_el * s_sh * np.arccos(np.clip(k, -1.0, 1.0))
        # theta2 and theta4 (Hawkins).
        q2 = np.arctan2(y, x) - np.arctan2(self.a3 * np.sin(q3), self.a2 + self.a3 * np.cos(q3))
        q4 = q234 - q2 - q3
        return wrap(np.stack([q1, q2, q3, q4, q5, q6], axis=-1)), ok
