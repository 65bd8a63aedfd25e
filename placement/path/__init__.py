"""6-D tool paths X_d(s) and their timing: the path layer, above geometry and robot.

A :class:`ToolPath` joins a position curve (:mod:`placement.path.curves`: :class:`Line`,
:class:`Arc`, :class:`Helix`, :class:`SplineCurve`, :class:`Composite`), parametrized by arc
length s [m], with an orientation law (:mod:`placement.path.orientation`:
:class:`FixedOrientation`, :class:`EulerOrientation`, :class:`SlerpOrientation`,
:class:`TangentOrientation`) and optionally a speed law s(t) (:mod:`placement.path.speed_law`:
:class:`ConstantSpeed`, :class:`Trapezoidal`). This layer holds the math only: the scene
file's ``path:`` and ``speed:`` sections are read by the scene layer
(:mod:`placement.scene.path_section`, :mod:`placement.scene.speed_section`).

May import: ``errors``, ``files``, ``geometry``, ``robot``; never a layer above. Modules of
the package import the submodules directly, never this package, to keep imports acyclic;
this package re-exports the path types for a user.
"""

from __future__ import annotations

from placement.path.curves import Arc, Composite, Curve, Helix, Line, SplineCurve
from placement.path.orientation import (
    EulerOrientation,
    FixedOrientation,
    OrientationLaw,
    SlerpOrientation,
    TangentOrientation,
)
from placement.path.path import ToolPath
from placement.path.speed_law import ConstantSpeed, SpeedLaw, Trapezoidal

__all__ = [
    "Arc",
    "Composite",
    "ConstantSpeed",
    "Curve",
    "EulerOrientation",
    "FixedOrientation",
    "Helix",
    "Line",
    "OrientationLaw",
    "SlerpOrientation",
    "SpeedLaw",
    "SplineCurve",
    "TangentOrientation",
    "ToolPath",
    "Trapezoidal",
]
