"""Speed laws s(t): how the path is traversed in time.

A speed law maps time t in [0, T] [s] to arc length s in [0, L] [m]. The joint-speed check
(Eq. 16 of the paper) needs sdot(s) = ds/dt at the nodes, since q_dot = dq/ds * sdot.

The paper uses s(t) = t over 5 s, i.e. ``ConstantSpeed(speed=1.0)``. :class:`ConstantSpeed`
is given either as a duration T [s] (speed L/T) or as a speed sdot [m/s] (T = L/speed).
:class:`Trapezoidal` accelerates uniformly over ``accel_fraction * duration``, cruises, and
decelerates symmetrically; accel_fraction in (0, 0.5], 0.5 being a triangular profile.
Note that its speed is 0 at s=0 and s=L, so the twist vanishes at both ends: use
``ToolPath.dpose_ds`` (not the twist) where a direction of motion is needed, e.g. for the MVR.

Scene files give a law as a mapping in their ``speed:`` section, read by
:func:`placement.scene.speed_section.speed_law_from_dict` (the schema is documented there);
:meth:`SpeedLaw.to_dict` writes that mapping back.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from placement.errors import ArgumentError

__all__ = ["ConstantSpeed", "SpeedLaw", "Trapezoidal"]


def _out(x: np.ndarray) -> np.ndarray:
    # 0-d arrays become numpy scalars so that scalar input gives scalar output.
    return x[()] if x.ndim == 0 else x


def _check_length(length: float) -> float:
    length = float(length)
    if not (math.isfinite(length) and length > 0.0):
        raise ArgumentError(f"length: must be a finite number > 0 [m], got {length}")
    return length


class SpeedLaw(ABC):
    """How a path of length L [m] is traversed in time; all methods are vectorized."""

    @abstractmethod
    def duration(self, length: float) -> float:
        """Traversal time T [s] of a path of ``length`` [m]."""

    @abstractmethod
    def speed(self, s: ArrayLike, length: float) -> np.ndarray:
        """Path speed sdot = ds/dt [m/s] at arc lengths ``s`` [m] (clipped to [0, L])."""

    @abstractmethod
    def acceleration(self, s: ArrayLike, length: float) -> np.ndarray:
        """Path acceleration s_ddot = d^2 s / dt^2 [m/s^2] at arc lengths ``s`` [m].

        A law keeps s_ddot constant between its :meth:`breakpoints`, so that s_dot^2 is
        affine in s there (d(s_dot^2)/ds = 2 s_ddot): the limits between the nodes
        (:mod:`placement.fitness.dynamics`) rest on it. At a breakpoint either side's value.
        """

    @abstractmethod
    def breakpoints(self, length: float) -> np.ndarray:
        """Arc lengths [m] inside (0, L) where s_ddot jumps, sorted (may be empty)."""

    @abstractmethod
    def time(self, s: ArrayLike, length: float) -> np.ndarray:
        """Time t [s] at which arc length ``s`` [m] (clipped to [0, L]) is reached."""

    @abstractmethod
    def arc_length(self, t: ArrayLike, length: float) -> np.ndarray:
        """Arc length s [m] at times ``t`` [s] (clipped to [0, T]); inverse of ``time``."""

    @abstractmethod
    def to_dict(self) -> dict[str, Any]:
        """The scene-file mapping that the scene's ``speed:`` reader turns back into this law."""


class ConstantSpeed(SpeedLaw):
    """Constant path speed, given either as a total duration or as a speed.

    Args:
        duration: Traversal time T [s]; the speed is then L/T.
        speed: Path speed [m/s]; the duration is then L/speed. Exactly one of the two.
    """

    def __init__(self, duration: float | None = None, speed: float | None = None) -> None:
        if (duration is None) == (speed is None):
            raise ArgumentError(
                "ConstantSpeed: give exactly one of duration [s] or speed [m/s]; "
                "fix: e.g. ConstantSpeed(speed=1.0) for the paper's s(t) = t"
            )
        for name, v in (("duration", duration), ("speed", speed)):
            if v is not None and not (math.isfinite(v) and v > 0.0):
                raise ArgumentError(f"{name}: must be a finite number > 0, got {v}")
        self._duration = None if duration is None else float(duration)
        self._speed = None if speed is None else float(speed)

    def __repr__(self) -> str:
        if self._duration is not None:
            return f"ConstantSpeed(duration={self._duration})"
        return f"ConstantSpeed(speed={self._speed})"

    def _v(self, length: float) -> float:
        length = _check_length(length)
        return self._speed if self._speed is not None else length / self._duration

    def duration(self, length: float) -> float:
        length = _check_length(length)
        return self._duration if self._duration is not None else length / self._speed

    def speed(self, s: ArrayLike, length: float) -> np.ndarray:
        return _out(np.full(np.shape(s), self._v(length)))

    def acceleration(self, s: ArrayLike, length: float) -> np.ndarray:
        _check_length(length)
        return _out(np.zeros(np.shape(s)))

    def breakpoints(self, length: float) -> np.ndarray:
        _check_length(length)
        return np.zeros(0)

    def time(self, s: ArrayLike, length: float) -> np.ndarray:
        return _out(np.clip(np.asarray(s, dtype=float), 0.0, length) / self._v(length))

    def arc_length(self, t: ArrayLike, length: float) -> np.ndarray:
        return _out(np.clip(np.asarray(t, dtype=float) * self._v(length), 0.0, length))

    def to_dict(self) -> dict[str, Any]:
        if self._duration is not None:
            return {"type": "constant", "duration": self._duration}
        return {"type": "constant", "speed": self._speed}


class Trapezoidal(SpeedLaw):
    """Trapezoidal speed profile: uniform acceleration, cruise, uniform deceleration.

    With T the duration and Ta = accel_fraction * T the ramp time, the cruise speed is
    v = L / (T - Ta) and the acceleration a = v / Ta. sdot > 0 strictly inside (0, L) and
    sdot = 0 at s = 0 and s = L.

    Args:
        duration: Traversal time T [s], > 0.
        accel_fraction: Ramp time as a fraction of T, in (0, 0.5]; 0.5 has no cruise.
    """

    def __init__(self, duration: float, accel_fraction: float) -> None:
        if not (math.isfinite(duration) and duration > 0.0):
            raise ArgumentError(f"duration: must be a finite number > 0 [s], got {duration}")
        if not (math.isfinite(accel_fraction) and 0.0 < accel_fraction <= 0.5):
            raise ArgumentError(f"accel_fraction: must be in (0, 0.5], got {accel_fraction}")
        self._T = float(duration)
        self._f = float(accel_fraction)

    def __repr__(self) -> str:
        return f"Trapezoidal(duration={self._T}, accel_fraction={self._f})"

    def _params(self, length: float) -> tuple[float, float, float, float]:
        length = _check_length(length)
        ta = self._f * self._T
        v = length / (self._T - ta)
        return length, ta, v, v / ta  # L, ramp time, cruise speed, acceleration

    def duration(self, length: float) -> float:
        _check_length(length)
        return self._T

    def speed(self, s: ArrayLike, length: float) -> np.ndarray:
        L, _, v, a = self._params(length)
        s = np.clip(np.asarray(s, dtype=float), 0.0, L)
        # sdot^2 = 2 a s on the ramps; the cap at v is the cruise.
        return _out(np.minimum(np.sqrt(2.0 * a * np.minimum(s, L - s)), v))

    def acceleration(self, s: ArrayLike, length: float) -> np.ndarray:
        L, ta, v, a = self._params(length)
        s = np.asarray(s, dtype=float)
        ramp = 0.5 * v * ta
        # +a while speeding up, -a while slowing down (the triangle's apex: the descent).
        return _out(np.where(s < ramp, a, np.where(s >= L - ramp, -a, 0.0)))

    def breakpoints(self, length: float) -> np.ndarray:
        L, ta, v, _ = self._params(length)
        ramp = 0.5 * v * ta
        return np.unique([ramp, L - ramp])

    def time(self, s: ArrayLike, length: float) -> np.ndarray:
        L, ta, v, a = self._params(length)
        s = np.clip(np.asarray(s, dtype=float), 0.0, L)
        s_ramp = 0.5 * v * ta
        t_up = np.sqrt(2.0 * s / a)
        t_cruise = ta + (s - s_ramp) / v
        t_down = self._T - np.sqrt(2.0 * np.maximum(L - s, 0.0) / a)
        t = np.where(s < s_ramp, t_up, np.where(s > L - s_ramp, t_down, t_cruise))
        return _out(t)

    def arc_length(self, t: ArrayLike, length: float) -> np.ndarray:
        L, ta, v, a = self._params(length)
        t = np.clip(np.asarray(t, dtype=float), 0.0, self._T)
        s_up = 0.5 * a * t**2
        s_cruise = 0.5 * v * ta + v * (t - ta)
        s_down = L - 0.5 * a * (self._T - t) ** 2
        s = np.where(t < ta, s_up, np.where(t > self._T - ta, s_down, s_cruise))
        return _out(np.clip(s, 0.0, L))

    def to_dict(self) -> dict[str, Any]:
        return {"type": "trapezoidal", "duration": self._T, "accel_fraction": self._f}
