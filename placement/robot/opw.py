"""Closed-form IK of ortho-parallel arms with a spherical wrist (the OPW family).

Brandstoetter, Angerer and Hofbaur, "An analytical solution of the inverse kinematics
problem of industrial serial manipulators with an ortho-parallel basis and a spherical
wrist", Austrian Robotics Workshop 2014; its parametrization as implemented in
ros-industrial/opw_kinematics (``opw_kinematics_impl.h``, ``opw_parameters_examples.h``).
The paper's text was not at hand here to check its equation and section numbers, so the
steps below are cited by the paper's symbols (C, n_x1, s1, s2, kappa, psi3, R_0^c, R_c^e)
and by its parts (forward kinematics; inverse position part; inverse orientation part),
not by number.

The paper's arm (its kinematic parameters): at zero every link stands
vertical. Seven lengths [m]: a1 (shoulder offset along x), a2 (elbow offset, the forearm's
lateral step), b (lateral offset of the arm plane along y), c1 (shoulder height), c2
(upper arm), c3 (forearm, elbow to wrist centre), c4 (wrist centre to flange). Its forward
kinematics, with paper angles theta_i:

- wrist centre C = c1 e_z + Rz(theta1) (c2 sin theta2 + kappa sin(theta2 + theta3 + psi3)
  + a1, b, c2 cos theta2 + kappa cos(theta2 + theta3 + psi3)), with kappa = |(a2, c3)|
  and psi3 = atan2(a2, c3);
- R_0^c = Rz(theta1) Ry(theta2 + theta3), R_c^e = Rz(theta4) Ry(theta5) Rz(theta6),
  R_0^e = R_0^c R_c^e;
- flange origin U = C + c4 R_0^e e_z (frame 6, z out of the flange).

A manufacturer's joint value q_i maps to the paper's angle by the offsets o_i and sign
corrections s_i of opw_kinematics: theta_i = s_i q_i - o_i, i.e. q_i = s_i (theta_i + o_i).

Branches, named ``<arm>-<elbow>-<wrist>`` (index = 4 back + 2 down + flip):

- arm ``front`` when the wrist centre lies on the +x side of axis 1 in the rotated arm
  plane (the arm reaches forward over its shoulder, x' = +n_x1 + a1 below), ``back`` when
  it reaches over its back (x' < 0: axis 1 turned half a turn, the upper arm leaning
  backwards);
- elbow ``up`` when the elbow lies above the shoulder-wrist line seen from the side the
  arm reaches to (forearm bent towards the reach, gamma = theta3 + psi3 of the reach's
  sign), ``down`` otherwise;
- wrist ``noflip`` when the paper's theta5 >= 0 (for the IRB 2400, whose s5 = 1 and
  o5 = 0, when q5 >= 0), ``flip`` otherwise (the wrist turned over: q4 +- pi, q6 +- pi).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import ClassVar

import mujoco
import numpy as np

from placement.errors import RobotModelError
from placement.geometry.pose import Pose
from placement.robot import ik_kernels
from placement.robot.closed_form import FLANGE_SITE, ClosedFormIK, site_offset, wrap, zyz_wrist
from placement.robot.jit import contiguous
from placement.robot.model import Robot

OPW_BRANCHES: tuple[str, ...] = tuple(
    f"{a}-{e}-{w}"
    for a, e, w in itertools.product(("front", "back"), ("up", "down"), ("noflip", "flip"))
)
_SIGNS = np.array(
    [
        (1 if a == "front" else -1, 1 if e == "up" else -1, 1 if w == "noflip" else -1)
        for a, e, w in (b.split("-") for b in OPW_BRANCHES)
    ]
)
_CHECK_Q = np.array(
    [[0.3, -0.4, 0.5, 0.7, -0.6, 0.9], [-2.1, 0.8, -0.3, -1.9, 1.2, -2.7]]
)  # configurations at which the model's chain is held to its numerics


@dataclass(frozen=True)
class OpwParameters:
    """The paper's seven lengths with opw_kinematics's joint offsets and sign corrections.

    Attributes:
        a1, a2, b, c1, c2, c3, c4: Lengths [m] (module docstring).
        offsets: o_i (6,) [rad]: theta_i = s_i q_i - o_i.
        signs: s_i (6,), each +1 or -1.
    """

    a1: float
    a2: float
    b: float
    c1: float
    c2: float
    c3: float
    c4: float
    offsets: np.ndarray = field(default_factory=lambda: np.zeros(6))
    signs: np.ndarray = field(default_factory=lambda: np.ones(6))

    def to_paper(self, q: np.ndarray) -> np.ndarray:
        """Paper angles theta (..., 6) of joint values q (..., 6) [rad]."""
        return self.signs * np.asarray(q, dtype=float) - self.offsets

    def from_paper(self, theta: np.ndarray) -> np.ndarray:
        """Joint values q (..., 6) of paper angles theta (..., 6) [rad]."""
        return self.signs * (np.asarray(theta, dtype=float) + self.offsets)


def opw_forward(params: OpwParameters, q: np.ndarray) -> Pose:
    """The paper's forward kinematics: the pose of frame 6 in the base frame.

    Written from the paper's formulas (module docstring) and nothing else, so the tests use
    it as the reference that is independent of any MJCF.

    Args:
        params: The arm.
        q: Joint values (..., 6) [rad] in the manufacturer's convention.

    Returns:
        Frame 6 (the flange, z out of it): pos (..., 3) [m], rot (..., 3, 3).
    """
    t = params.to_paper(q)
    t1, t2, t3, t4, t5, t6 = (t[..., i] for i in range(6))
    kappa = np.hypot(params.a2, params.c3)
    psi3 = np.arctan2(params.a2, params.c3)
    x1 = params.c2 * np.sin(t2) + kappa * np.sin(t2 + t3 + psi3) + params.a1
    z1 = params.c2 * np.cos(t2) + kappa * np.cos(t2 + t3 + psi3)
    c1, s1 = np.cos(t1), np.sin(t1)
    centre = np.stack([c1 * x1 - s1 * params.b, s1 * x1 + c1 * params.b, z1 + params.c1], -1)
    r0c = _rz(t1) @ _ry(t2 + t3)
    rce = _rz(t4) @ _ry(t5) @ _rz(t6)
    rot = r0c @ rce
    return Pose(centre + params.c4 * rot[..., :, 2], rot)


def _rz(a: np.ndarray) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(c), np.zeros_like(c)
    return np.stack(
        [np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2
    )


def _ry(a: np.ndarray) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    o, z = np.ones_like(c), np.zeros_like(c)
    return np.stack(
        [np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1)], -2
    )


@dataclass(frozen=True)
class OpwIK(ClosedFormIK):
    """Closed-form OPW inverse kinematics in the robot's base frame; 8 branches.

    Attributes:
        params: The arm's lengths, offsets and sign corrections.
        tool: The TCP in frame 6 of :func:`opw_forward` (pos [m], rot).
        lower, upper: Joint limits (6,) [rad], used to choose among 2 pi wraps.
    """

    branches: ClassVar[tuple[str, ...]] = OPW_BRANCHES

    params: OpwParameters
    tool: Pose
    lower: np.ndarray
    upper: np.ndarray

    @classmethod
    def from_robot(cls, robot: Robot) -> OpwIK:
        """The solver of a model that declares the OPW numerics.

        Reads the custom numerics ``opw_parameters`` (a1 a2 b c1 c2 c3 c4 [m]),
        ``opw_offsets`` (6 values [rad]) and ``opw_signs`` (6 values +-1). The fixed frame
        from frame 6 to the site ``attachment_site`` is computed from the compiled model at
        q = 0 and checked at two more configurations; the TCP offset is the model's
        ``attachment_site`` -> TCP site transform (:func:`closed_form.site_offset`).

        Raises:
            RobotModelError: With the file and the fix, when a numeric is missing or
                malformed, the arm has not 6 joints, or the numerics do not describe the
                model's chain.
        """
        path = robot.model_path
        raw = robot.numeric("opw_parameters")
        offsets = robot.numeric("opw_offsets")
        signs = robot.numeric("opw_signs")
        if raw is None or raw.shape != (7,) or not np.all(np.isfinite(raw)):
            raise RobotModelError(
                f"{path}: the OPW IK needs a custom numeric 'opw_parameters' with 7 lengths "
                "'a1 a2 b c1 c2 c3 c4' [m]; add it or use ik: newton"
            )
        if offsets is None or offsets.shape != (6,) or not np.all(np.isfinite(offsets)):
            raise RobotModelError(
                f"{path}: the OPW IK needs a custom numeric 'opw_offsets' with 6 joint "
                "offsets [rad] (theta = sign q - offset); add it"
            )
        if signs is None or signs.shape != (6,) or not np.all(np.abs(signs) == 1.0):
            raise RobotModelError(
                f"{path}: the OPW IK needs a custom numeric 'opw_signs' with 6 values, each "
                "1 or -1 (the joint's sign correction); add it"
            )
        if robot.n != 6:
            raise RobotModelError(f"{path}: the OPW IK needs 6 joints, the arm has {robot.n}")
        params = OpwParameters(*(float(x) for x in raw), offsets=offsets, signs=signs)
        fixed = _flange_frame(robot, params)
        return cls(params, fixed @ site_offset(robot, FLANGE_SITE), robot.lower, robot.upper)

    @classmethod
    def from_parameters(
        cls,
        params: OpwParameters,
        tool: Pose | None = None,
        lower: np.ndarray | None = None,
        upper: np.ndarray | None = None,
    ) -> OpwIK:
        """A solver without a model: TCP = frame 6 unless ``tool`` is given, limits +-pi."""
        return cls(
            params,
            Pose.identity() if tool is None else tool,
            np.full(6, -np.pi) if lower is None else np.asarray(lower, dtype=float),
            np.full(6, np.pi) if upper is None else np.asarray(upper, dtype=float),
        )

    _SIGNS: ClassVar[np.ndarray] = _SIGNS

    def solve_rows_compiled(self, pos, rot, signs, q_ref4):
        """:meth:`solve_wrapped` by :func:`placement.robot.ik_kernels.opw_rows`."""
        p = self.params
        lengths = np.array([p.a1, p.a2, p.b, p.c1, p.c2, p.c3, p.c4], dtype=float)
        return ik_kernels.opw_rows(
            pos, rot, signs, q_ref4,
            contiguous(self.tool.pos, dtype=float),
            contiguous(self.tool.rot, dtype=float),
            lengths, np.asarray(p.offsets, dtype=float), np.asarray(p.signs, dtype=float),
        )  # fmt: skip

    def wrist_geometry(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Reach x' [m] (wrist centre along the rotated arm plane's x), the elbow angle
        gamma = theta3 + psi3 wrapped to (-pi, pi] [rad] and theta5 [rad], per q (..., 6)."""
        p = self.params
        t = p.to_paper(q)
        kappa = np.hypot(p.a2, p.c3)
        psi3 = np.arctan2(p.a2, p.c3)
        reach = p.c2 * np.sin(t[..., 1]) + kappa * np.sin(t[..., 1] + t[..., 2] + psi3) + p.a1
        return reach, wrap(t[..., 2] + psi3), wrap(t[..., 4])

    def branch_signs(self, q: np.ndarray) -> np.ndarray:
        """(arm, elbow, wrist) signs (..., 3) of configurations q (..., 6)."""
        reach, gamma, t5 = self.wrist_geometry(q)
        arm = np.where(reach >= 0.0, 1, -1)
        elbow = np.where(gamma * arm >= 0.0, 1, -1)
        wrist = np.where(t5 >= 0.0, 1, -1)
        return np.stack([arm, elbow, wrist], axis=-1)

    def solve_wrapped(
        self, pos: np.ndarray, rot: np.ndarray, branch: np.ndarray, q_ref: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        p = self.params
        signs = _SIGNS[branch]
        s_arm, s_elbow, s_wrist = signs[..., 0], signs[..., 1], signs[..., 2]
        # Frame 6 from the TCP: R6 = R Rt^T, U = x - R6 pt.
        r6 = rot @ np.swapaxes(self.tool.rot, -1, -2)
        u = pos - np.einsum("...ij,j->...i", r6, self.tool.pos)
        # Inverse, position part: wrist centre C = U - c4 R_0^e e_z.
        c = u - p.c4 * r6[..., :, 2]
        cx, cy, cz = c[..., 0], c[..., 1], c[..., 2]
        n2 = cx * cx + cy * cy - p.b * p.b
        ok = n2 >= 0.0
        n = np.sqrt(np.maximum(n2, 0.0))  # the paper's n_x1 + a1
        # theta1: turn the arm plane so that C sits at (s_arm n, b) in it.
        t1 = np.arctan2(cy, cx) - np.arctan2(p.b, s_arm * n)
        # Shoulder-to-wrist-centre vector in the arm plane (the paper's s1 / s2 triangles).
        h = s_arm * n - p.a1
        v = cz - p.c1
        kappa2 = p.a2 * p.a2 + p.c3 * p.c3
        kappa = np.sqrt(kappa2)
        cos_g = (h * h + v * v - p.c2 * p.c2 - kappa2) / (2.0 * p.c2 * kappa)
        ok &= np.abs(cos_g) <= 1.0
        cos_g = np.clip(cos_g, -1.0, 1.0)
        sin_g = s_arm * s_elbow * np.sqrt(1.0 - cos_g * cos_g)
        gamma = np.arctan2(sin_g, cos_g)  # theta3 + psi3, the elbow angle
        t3 = gamma - np.arctan2(p.a2, p.c3)
        t2 = np.arctan2(h, v) - np.arctan2(kappa * sin_g, p.c2 + kappa * cos_g)
        # Inverse, orientation part: R_c^e = (R_0^c)^T R_0^e = Ry(-t23) Rz(-t1) R_0^e,
        # written out row by row (no 3x3 products).
        c1, s1 = np.cos(t1)[..., None], np.sin(t1)[..., None]
        c23, s23 = np.cos(t2 + t3)[..., None], np.sin(t2 + t3)[..., None]
        m0 = c1 * r6[..., 0, :] + s1 * r6[..., 1, :]
        m1 = c1 * r6[..., 1, :] - s1 * r6[..., 0, :]
        m2 = r6[..., 2, :]
        rce = np.stack([c23 * m0 - s23 * m2, m1, s23 * m0 + c23 * m2], axis=-2)
        # R_c^e = Rz(t4) Ry(t5) Rz(t6): t6 from t4, accurate as t5 -> 0; at t5 = 0 exactly
        # t4 keeps its reference.
        t4_ref = p.signs[3] * q_ref[..., 3] - p.offsets[3]
        t4, t5, t6 = zyz_wrist(rce, s_wrist, t4_ref)
        theta = np.stack([t1, t2, t3, t4, t5, t6], axis=-1)
        return wrap(p.from_paper(theta)), ok


def _flange_frame(robot: Robot, params: OpwParameters) -> Pose:
    """The fixed frame of ``attachment_site`` in frame 6, from the compiled model.

    Computed at q = 0 and held at the configurations ``_CHECK_Q`` to 1e-9 (rotation) and
    1e-9 m: the model's chain must be the one its numerics declare.

    Raises:
        RobotModelError: When the site is missing or the chain differs from the numerics.
    """
    m = robot.model
    sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, FLANGE_SITE)
    if sid < 0:
        raise RobotModelError(
            f"{robot.model_path}: the OPW IK needs a site '{FLANGE_SITE}' at the flange; "
            "add it to the last link"
        )
    data = mujoco.MjData(m)

    def site_pose(q: np.ndarray) -> Pose:
        data.qpos[robot.qpos_adr] = q
        mujoco.mj_kinematics(m, data)
        return Pose(data.site_xpos[sid].copy(), data.site_xmat[sid].reshape(3, 3).copy())

    fixed = opw_forward(params, np.zeros(6)).inverse() @ site_pose(np.zeros(6))
    for q in _CHECK_Q:
        want, got = site_pose(q), opw_forward(params, q) @ fixed
        if not (
            np.allclose(want.pos, got.pos, rtol=0, atol=1e-9)
            and np.allclose(want.rot, got.rot, rtol=0, atol=1e-9)
        ):
            raise RobotModelError(
                f"{robot.model_path}: the custom numerics 'opw_parameters', 'opw_offsets' and "
                f"'opw_signs' do not describe the model's chain (at q = {q.tolist()} the "
                f"'{FLANGE_SITE}' site is {np.linalg.norm(want.pos - got.pos):.3g} m off); fix "
                "the numerics or the link offsets"
            )
    return fixed
