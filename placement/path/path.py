"""6-D tool paths X_d(s) (Eq. 1 of the paper), parametrized by arc length s in [0, L] [m].

A :class:`ToolPath` is a position curve (:mod:`placement.path.curves`) plus an orientation law
(:mod:`placement.path.orientation`), both in the world frame. Every method takes a scalar s
or an array of s and returns batched results: positions (..., 3), rotations (..., 3, 3),
quaternions (w, x, y, z) (..., 4), twists (..., 6). s outside [0, L] by more than
1e-9 * max(L, 1 m) is an error; tiny excursions are clipped.

Angular velocity is never an Euler-angle rate: ``omega_s`` is the world-frame angular
velocity per unit arc length, dR/ds = skew(omega_s) R, and the twist is
sdot * [dp/ds; omega_s] [m/s, rad/s].

Scene files describe a path in their ``path:`` section, read by
:func:`placement.scene.path_section.path_from_dict` (the schema is documented there).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from placement.errors import ArgumentError
from placement.geometry.rotations import mat_to_quat
from placement.path.curves import MIN_LENGTH, Curve, _merge
from placement.path.orientation import OrientationLaw
from placement.path.speed_law import ConstantSpeed, SpeedLaw

__all__ = ["ToolPath"]


@dataclass(frozen=True)
class ToolPath:
    """A 6-D tool path X_d(s): a curve and an orientation law, world frame.

    Attributes:
        curve: Position curve, arc-length parametrized.
        orientation: Orientation law.
        speed_law: Default speed law for ``twist``; None means ConstantSpeed(speed=1.0),
            the paper's s(t) = t.

    Calls with a scalar s are memoized (position, rotation, pose, dpose_ds), since the
    trajectory approximation asks for the same node s for every GA candidate; the results
    are returned as copies.
    """

    curve: Curve
    orientation: OrientationLaw
    speed_law: SpeedLaw | None = None
    _memo: dict[tuple[str, float], Any] = field(
        default_factory=dict, init=False, repr=False, compare=False
    )

    _MEMO_SIZE = 16384

    def __post_init__(self) -> None:
        for name, value, kind in (
            ("curve", self.curve, Curve),
            ("orientation", self.orientation, OrientationLaw),
        ):
            if not isinstance(value, kind):
                raise ArgumentError(
                    name,
                    f"expected a {kind.__name__}, got {type(value).__name__}",
                    f"give one of placement.path's {kind.__name__} types",
                )
        if self.speed_law is not None and not isinstance(self.speed_law, SpeedLaw):
            raise ArgumentError(
                "speed_law",
                f"expected a SpeedLaw or None, got {type(self.speed_law).__name__}",
                "give ConstantSpeed(...), Trapezoidal(...) or None",
            )
        L = self.curve.length
        if not (np.isfinite(L) and L >= MIN_LENGTH):
            raise ArgumentError(
                "curve",
                f"the path is {L:.3g} m long, which is degenerate",
                f"give a path at least {MIN_LENGTH:g} m long",
            )
        # Fail at load time, not in the middle of a GA run, if the frame is undefined.
        s = _merge(
            np.concatenate([np.linspace(0.0, self.length, 257), self.breakpoints()]), self.length
        )
        self.orientation.rotation(s, self.curve)

    def _scalar(self, name: str, s: ArrayLike, fn: Callable[[ArrayLike], Any]) -> Any:
        """Memoizes scalar-s calls: a GA asks for the same node s for every candidate."""
        if np.ndim(s) != 0:
            return fn(s)
        key = (name, float(s))
        hit = self._memo.get(key)
        if hit is None:
            if len(self._memo) >= self._MEMO_SIZE:
                self._memo.clear()
            hit = fn(s)
            self._memo[key] = hit
        # Copies, so that callers may modify the results in place.
        return tuple(a.copy() for a in hit) if isinstance(hit, tuple) else hit.copy()

    @property
    def length(self) -> float:
        """Arc length L [m]."""
        return self.curve.length

    def position(self, s: ArrayLike) -> np.ndarray:
        """Tool positions [m], shape s.shape + (3,)."""
        return self._scalar("p", s, self.curve.position)

    def rotation(self, s: ArrayLike) -> np.ndarray:
        """Tool rotation matrices (tool axes in world), shape s.shape + (3, 3)."""
        return self._scalar("R", s, lambda x: self.orientation.rotation(x, self.curve))

    def pose(self, s: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Positions [m] (..., 3) and quaternions (w, x, y, z) with w >= 0 (..., 4)."""
        return self._scalar(
            "pose",
            s,
            lambda x: (
                self.curve.position(x),
                mat_to_quat(self.orientation.rotation(x, self.curve)),
            ),
        )

    def transform(self, s: ArrayLike) -> np.ndarray:
        """Homogeneous transforms tool -> world, shape s.shape + (4, 4)."""
        p, R = self.position(s), self.rotation(s)
        T = np.zeros((*p.shape[:-1], 4, 4))
        T[..., :3, :3], T[..., :3, 3], T[..., 3, 3] = R, p, 1.0
        return T

    def dpose_ds(self, s: ArrayLike) -> np.ndarray:
        """[dp/ds; omega_s] [1, rad/m], world frame, shape s.shape + (6,)."""
        return self._scalar(
            "d",
            s,
            lambda x: np.concatenate(
                [self.curve.tangent(x), self.orientation.omega_s(x, self.curve)], axis=-1
            ),
        )

    def _law(self, speed_law: SpeedLaw | None) -> SpeedLaw:
        if speed_law is not None:
            return speed_law
        return self.speed_law if self.speed_law is not None else ConstantSpeed(speed=1.0)

    def twist(self, s: ArrayLike, speed_law: SpeedLaw | None = None) -> np.ndarray:
        """Desired twist sdot * [dp/ds; omega_s] [m/s, rad/s], world frame, (..., 6).

        Args:
            s: Arc lengths [m].
            speed_law: Overrides ``self.speed_law`` (default ConstantSpeed(speed=1.0)).
        """
        sdot = np.asarray(self._law(speed_law).speed(s, self.length))
        return sdot[..., None] * self.dpose_ds(s)

    def duration(self, speed_law: SpeedLaw | None = None) -> float:
        """Traversal time [s] under ``speed_law`` (or the default, as in ``twist``)."""
        return self._law(speed_law).duration(self.length)

    def breakpoints(self) -> np.ndarray:
        """Sorted s [m]: 0, L, curve joins and inflections, orientation key points."""
        return _merge(
            np.concatenate([self.curve.breakpoints(), self.orientation.breakpoints(self.curve)]),
            self.length,
        )
