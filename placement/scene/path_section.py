"""The ``path:`` section of a scene file: a 6-D tool path, read into a :class:`ToolPath`.

Schema (YAML)::

    path:
      curve:                                   # one of the curve types below
        type: composite
        segments:                              # consecutive segments must meet (1e-9 m)
          - {type: line, start: [x, y, z], end: [x, y, z]}
          - {type: arc, center: [..], normal: [..], start: [..], angle_deg: 90}
      # curve types and their keys ([m] unless stated; *_mm keys give the same in mm):
      #   line:      start, end
      #   arc:       center, normal, start, angle | angle_deg   (right-handed about normal)
      #   helix:     center, axis, radius, pitch (per turn), turns,
      #              [start_angle | start_angle_deg], [reference]
      #   spline:    waypoints (list of >= 3 points), [closed: false]
      #   composite: segments (list of curves)
      orientation:                             # one of:
        {type: fixed, quat: [w, x, y, z]}
        {type: fixed, euler_deg: [a, b, c], convention: zyz}     # or euler: [rad]
        {type: euler, convention: zyz, start_deg: [..], end_deg: [..]}
        {type: euler, convention: zyz, coefficients_deg: [[c0..], [c1..], ...]}
                                               # angle(s) = sum_k c_k (s/L)^k, one row per k
        {type: slerp, convention: zyz,         # default convention of euler keys
         keys: [{at: 0.0, euler_deg: [..]}, {at: 0.5, quat: [..]}, {at: 1.0, euler: [..]}]}
        {type: tangent, reference_normal: [0, 0, 1], tilt_deg: 10, travel_deg: 5,
         use_frenet: false}
      # tangent and slerp also take blend | blend_mm: where the tool's rate jumps (a tangent
      # tool where a line meets an arc, a slerp key), the frame is blended C1 over that
      # length across the junction (placement.path.orientation.BlendedOrientation)
      # every type also takes free_axis: true (a round tool: the rotation about the tool z
      # axis is searched, placement.path.orientation.AxisOffset), free_axis_deg: [lo, hi]
      # (its range, default [-180, 180]) and free_axis_knots: K (1, the default: a constant
      # rotation; 2: linear along s; more: a natural cubic spline through K evenly spaced
      # knots; a law adds spin to the path, so its AMMVR is not comparable with the fixed
      # axis's, docs/method.md); the chosen rotation is stored in base.axis_offset
      speed_law: {type: constant, speed: 1.0}  # optional, see placement.scene.speed_section

    path:                                      # or: the poses of a CSV file (docs/inputs.md)
      poses: {file: seam.csv, convention: zyx, ignore_columns: [id]}
      orientation: {...}                       # only when the file has no orientation columns

``poses.file`` is relative to the scene's folder; its columns (``x y z`` | ``x_mm y_mm z_mm``,
``qw qx qy qz`` | ``a_deg b_deg c_deg`` with ``convention``, ``speed`` | ``speed_mm_s``) and
the interpolation are described in :mod:`placement.path.pose_file`.

Angles are radians unless the key ends in ``_deg``; lengths are metres unless the key ends
in ``_mm``; for each quantity give exactly one spelling. Unknown keys are errors (with a
``did you mean`` hint). Errors read
``path.curve.segments[1].angle: <what is wrong>; fix: <what to do>``. The curves, the
orientation laws and their math are in :mod:`placement.path`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from placement.geometry.rotations import EULER_CONVENTIONS, euler_to_mat, mat_to_quat
from placement.path.curves import (
    MIN_LENGTH,
    MIN_SWEEP,
    Arc,
    Composite,
    Curve,
    Helix,
    Line,
    SplineCurve,
    arc_radius,
)
from placement.path.orientation import (
    FREE_AXIS,
    AxisOffset,
    BlendedOrientation,
    EulerOrientation,
    FixedOrientation,
    OrientationLaw,
    SlerpOrientation,
    TangentOrientation,
)
from placement.path.path import ToolPath
from placement.path.pose_file import path_from_table, read_pose_file
from placement.path.speed_law import SpeedLaw
from placement.scene.fields import ANGLE, LENGTH, Fields, Units, bound_text, spellings
from placement.scene.speed_section import SPEED_EXAMPLE, speed_law_from_fields

__all__ = ["axis_offsets", "path_from_dict", "path_from_fields"]

PATH_EXAMPLE = "{curve: {type: line, ...}, orientation: {type: fixed, ...}}"
CURVE_EXAMPLE = "{type: line, start: [0, 0, 0], end: [0.5, 0, 0]}"
ORIENTATION_EXAMPLE = "{type: fixed, quat: [1, 0, 0, 0]}"
_KEY_EXAMPLE = "{at: 0.0, quat: [1, 0, 0, 0]}"

_ROTATION_KEYS = {"quat", *spellings("euler", ANGLE)}
TILT_LIMIT = np.pi / 2  # a plain tilt or travel [rad] beyond 90 deg is likely degrees

_CURVE_KEYS: dict[str, set[str]] = {
    "line": {*spellings("start", LENGTH), *spellings("end", LENGTH)},
    "arc": {
        *spellings("center", LENGTH),
        "normal",
        *spellings("start", LENGTH),
        *spellings("angle", ANGLE),
    },
    "helix": {
        *spellings("center", LENGTH),
        "axis",
        *spellings("radius", LENGTH),
        *spellings("pitch", LENGTH),
        "turns",
        *spellings("start_angle", ANGLE),
        "reference",
    },
    "spline": {*spellings("waypoints", LENGTH), "closed"},
    "composite": {"segments"},
}

_FREE_AXIS_KEYS = {"free_axis", "free_axis_deg", "free_axis_knots"}
MAX_KNOTS = 8
"""Most knots of a free tool axis law (each is a gene of the search)."""
_ORIENTATION_KEYS: dict[str, set[str]] = {
    "fixed": {"convention", *_ROTATION_KEYS},
    "euler": {
        "convention",
        *spellings("coefficients", ANGLE),
        *spellings("start", ANGLE),
        *spellings("end", ANGLE),
    },
    "slerp": {"convention", "keys", *spellings("blend", LENGTH)},
    "tangent": {
        "reference_normal",
        *spellings("tilt", ANGLE),
        *spellings("travel", ANGLE),
        "use_frenet",
        *spellings("blend", LENGTH),
    },
}
BLENDED = ("slerp", "tangent")
"""The orientation types whose rate can jump, and so take a ``blend`` length."""

_SLERP_KEY_KEYS = {"at", "convention", *_ROTATION_KEYS}
_POSES_KEYS = {"file", "convention", "ignore_columns"}
POSES_EXAMPLE = "{file: seam.csv, convention: zyx}"


def _typed(f: Fields, keys: dict[str, set[str]], extra: frozenset[str] = frozenset()) -> str:
    """The mapping's ``type`` (one of ``keys``), after checking its keys against that type
    (and the ``extra`` keys every type takes)."""
    kind = f.choice("type", tuple(keys))
    f.check_keys({"type", *keys[kind], *extra}, context=f"type {kind}")
    return kind


def _in_unit(f: Fields, key: str, units: Units, si: float) -> tuple[str, str]:
    """The key as written for ``key`` and the SI value ``si`` in its unit ('3 mm')."""
    k, factor, unit = f.spelling(key, units) or (key, 1.0, units[0][2])
    return k, f"{si / factor:.3g} {unit}".strip()


def _line(f: Fields) -> Line:
    start, end = f.array("start", units=LENGTH), f.array("end", units=LENGTH)
    length = float(np.linalg.norm(end - start))
    if length < MIN_LENGTH:
        k, shown = _in_unit(f, "end", LENGTH, length)
        bound = _in_unit(f, "end", LENGTH, MIN_LENGTH)[1]
        f.fail(
            k,
            f"{shown} from start: a degenerate line",
            f"remove the line or end it at least {bound} from start",
        )
    return f.construct(Line, start, end)


def _arc(f: Fields) -> Arc:
    center, normal = f.array("center", units=LENGTH), f.array("normal")
    start = f.array("start", units=LENGTH)
    angle = f.number("angle", units=ANGLE, required=True)
    radius = f.construct(arc_radius, center, normal, start)
    if radius < MIN_LENGTH:
        k, shown = _in_unit(f, "start", LENGTH, radius)
        f.fail(
            k,
            f"lies {shown} from the arc axis (a degenerate radius)",
            f"move start at least {_in_unit(f, 'start', LENGTH, MIN_LENGTH)[1]} off the axis "
            "through center along normal",
        )
    need = max(MIN_SWEEP, MIN_LENGTH / radius)
    if abs(angle) < need:
        k, factor, unit = f.spelling("angle", ANGLE)
        f.fail(
            k,
            f"{f.data[k]:.3g} {unit} is degenerate (arc length {radius * abs(angle):.3g} m)",
            f"remove the arc or give |{k}| >= {bound_text(need / factor)}",
        )
    return f.construct(Arc, center=center, normal=normal, start=start, angle=angle)


def _helix(f: Fields) -> Helix:
    center, axis = f.array("center", units=LENGTH), f.array("axis")
    radius = f.number("radius", units=LENGTH, required=True, positive=True)
    if radius < MIN_LENGTH:
        k, shown = _in_unit(f, "radius", LENGTH, radius)
        bound = _in_unit(f, "radius", LENGTH, MIN_LENGTH)[1]
        f.fail(k, f"{shown} is a degenerate radius", f"give a radius of at least {bound}")
    pitch = f.number("pitch", units=LENGTH, required=True)
    turns = f.number("turns", required=True, positive=True, fix="give a positive count")
    per_turn = math.hypot(2.0 * math.pi * radius, pitch)
    need = max(MIN_SWEEP / (2.0 * math.pi), MIN_LENGTH / per_turn)
    if turns < need:
        f.fail(
            "turns",
            f"{turns:.3g} is degenerate (helix length {turns * per_turn:.3g} m)",
            f"remove the helix or give turns >= {bound_text(need)}",
        )
    return f.construct(
        Helix,
        center=center,
        axis=axis,
        radius=radius,
        pitch=pitch,
        turns=turns,
        start_angle=f.number("start_angle", 0.0, units=ANGLE),
        reference=f.array("reference", required=False),
    )


def _spline(f: Fields) -> SplineCurve:
    pts = f.array("waypoints", (-1, 3), units=LENGTH)
    closed = f.boolean("closed", False)
    if len(pts) >= 2:
        chords = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        if np.any(chords < MIN_LENGTH):
            i = int(np.argmax(chords < MIN_LENGTH))
            k, shown = _in_unit(f, "waypoints", LENGTH, float(chords[i]))
            bound = _in_unit(f, "waypoints", LENGTH, MIN_LENGTH)[1]
            f.fail(
                f"{k}[{i + 1}]",
                f"{shown} from {k}[{i}] (coincident points)",
                f"remove one of them or keep consecutive points at least {bound} apart",
            )
    return f.construct(SplineCurve, pts, closed=closed)


def _curve(f: Fields) -> Curve:
    """The curve of mapping ``f`` (one of :data:`_CURVE_KEYS`)."""
    kind = _typed(f, _CURVE_KEYS)
    if kind == "line":
        return _line(f)
    if kind == "arc":
        return _arc(f)
    if kind == "helix":
        return _helix(f)
    if kind == "spline":
        return _spline(f)
    segments = f.sequence(
        "segments",
        what="curves",
        example="[{type: line, ...}, {type: arc, ...}]",
    )
    curves = [
        _curve(f.child(f"segments[{i}]", c, example=CURVE_EXAMPLE)) for i, c in enumerate(segments)
    ]
    return f.construct(Composite, curves)


def _rotation_spec(f: Fields, convention: str, required: bool = True) -> np.ndarray | None:
    """A quaternion from exactly one of quat / euler / euler_deg (+ convention)."""
    q = f.array("quat", (4,), required=False)
    e = f.array("euler", units=ANGLE, required=False)
    given = [k for k, v in (("quat", q), ("euler", e)) if v is not None]
    if len(given) > 1:
        f.fail("quat", "given together with euler angles", "keep only one of them")
    if not given:
        if required:
            f.fail(
                "quat",
                "missing orientation",
                "add 'quat: [w, x, y, z]' or 'euler_deg: [a, b, c]' (or 'euler' [rad])",
            )
        return None
    if q is not None:
        if np.linalg.norm(q) < 1e-12:
            f.fail("quat", "zero quaternion", "give a unit quaternion [w, x, y, z]")
        return q / np.linalg.norm(q)
    return mat_to_quat(euler_to_mat(e, convention))


def _orientation(f: Fields, length: float) -> OrientationLaw:
    """The orientation law of mapping ``f`` (one of :data:`_ORIENTATION_KEYS`) on a curve of
    ``length`` [m], blended where its ``blend`` length is given (:data:`BLENDED`)."""
    kind = _typed(f, _ORIENTATION_KEYS, frozenset(_FREE_AXIS_KEYS))
    law = _law(f, kind, length)
    if kind in BLENDED:
        law = _blended(f, law, length)
    return _free_axis(f, law)


def _free_axis(f: Fields, law: OrientationLaw) -> OrientationLaw:
    """``law`` with a free tool axis (offset 0, :class:`AxisOffset`) when ``free_axis: true``."""
    free = f.boolean("free_axis", False)
    span = f.array("free_axis_deg", (2,), required=False)
    for key in ("free_axis_deg", "free_axis_knots"):
        if key in f.data and not free:
            f.fail(key, "given without free_axis: true", "add free_axis: true")
    if not free:
        return law
    knots = f.data.get("free_axis_knots", 1)
    if isinstance(knots, bool) or not isinstance(knots, int) or not 1 <= knots <= MAX_KNOTS:
        f.fail(
            "free_axis_knots",
            f"must be a whole number from 1 to {MAX_KNOTS}, got {knots!r}",
            "give 1 (a constant rotation) or 2 (linear along the path)",
        )
    lo, hi = FREE_AXIS if span is None else np.radians(span)
    # A constant needs one turn at most; a law's knots may differ by turns (a spin undone).
    turns = 1 if knots == 1 else 4
    if not (lo < hi and hi - lo <= turns * 2.0 * np.pi + 1e-12):
        f.fail(
            "free_axis_deg",
            f"{np.degrees([lo, hi]).tolist()} is not a range lo < hi of at most {360 * turns} deg",
            "give e.g. [-180, 180]",
        )
    return f.construct(AxisOffset, law, np.zeros(knots), (float(lo), float(hi)))


def _blended(f: Fields, law: OrientationLaw, length: float) -> OrientationLaw:
    """``law`` blended over its ``blend`` length where given (:data:`BLENDED`)."""
    blend = f.number("blend", units=LENGTH, positive=True)
    if blend is None:
        return law
    if blend > length:
        k, shown = _in_unit(f, "blend", LENGTH, blend)
        f.fail(k, f"{shown} is longer than the path", "give a blend shorter than the path")
    return f.construct(BlendedOrientation, law, blend)


def _law(f: Fields, kind: str, length: float) -> OrientationLaw:
    """The unblended law of type ``kind`` of mapping ``f``."""
    if kind == "fixed":
        conv = f.choice("convention", EULER_CONVENTIONS, "zyz")
        return f.construct(FixedOrientation, _rotation_spec(f, conv))
    if kind == "euler":
        conv = f.choice("convention", EULER_CONVENTIONS, "zyz")
        C = f.array("coefficients", (-1, 3), units=ANGLE, required=False)
        a0 = f.array("start", units=ANGLE, required=C is None)
        a1 = f.array("end", units=ANGLE, required=C is None)
        if C is not None and (a0 is not None or a1 is not None):
            f.fail(
                "coefficients",
                "given together with start/end",
                "give either start and end, or coefficients",
            )
        if C is not None and C.shape[0] == 0:
            f.fail("coefficients", "empty", "give at least one row of 3 angles")
        return f.construct(EulerOrientation, a0, a1, conv, C)
    if kind == "slerp":
        conv = f.choice("convention", EULER_CONVENTIONS, "zyz")
        keys = f.sequence(
            "keys",
            min_size=2,
            what="keys",
            example="[{at: 0.0, quat: [1,0,0,0]}, {at: 1.0, euler_deg: [0,90,0]}]",
        )
        parsed = []
        for i, kd in enumerate(keys):
            kf = f.child(f"keys[{i}]", kd, _SLERP_KEY_KEYS, example=_KEY_EXAMPLE)
            kconv = kf.choice("convention", EULER_CONVENTIONS, conv)
            at = kf.number("at", required=True)
            q = _rotation_spec(kf, kconv)
            if not 0.0 <= at <= 1.0:
                kf.fail(
                    "at",
                    f"must lie in [0, 1] (a fraction of the length), got {at}",
                    "give the key's position as a fraction of the path length",
                )
            parsed.append((at, q))
        fr = [a for a, _ in parsed]
        if fr[0] != 0.0 or fr[-1] != 1.0:
            bad = 0 if fr[0] != 0.0 else len(fr) - 1
            f.fail(
                f"keys[{bad}].at",
                f"the first key must be at 0.0 and the last at 1.0, got {fr}",
                "add or move keys to the path ends",
            )
        for i in range(1, len(fr)):
            if fr[i] <= fr[i - 1]:
                f.fail(
                    f"keys[{i}].at",
                    f"{fr[i]} does not increase over {fr[i - 1]}",
                    "sort the keys by 'at', without repeats",
                )
            if (fr[i] - fr[i - 1]) * length < MIN_LENGTH:
                f.fail(
                    f"keys[{i}].at",
                    f"{fr[i]} is {(fr[i] - fr[i - 1]) * length:.3g} m along the path from "
                    f"keys[{i - 1}] (a degenerate turn)",
                    f"merge the two keys or keep them at least {MIN_LENGTH:g} m apart "
                    f"({bound_text(MIN_LENGTH / length)} of the path)",
                )
        return f.construct(SlerpOrientation, parsed)
    ref = f.array("reference_normal", required=False)
    tilt = f.number("tilt", 0.0, units=ANGLE, angle_limit=TILT_LIMIT)
    travel = f.number("travel", 0.0, units=ANGLE, angle_limit=TILT_LIMIT)
    frenet = f.boolean("use_frenet", False)
    ref = (0.0, 0.0, 1.0) if ref is None else ref
    return f.construct(TangentOrientation, ref, tilt, travel, frenet)


def _poses_path(f: Fields, speed_law: SpeedLaw | None, folder: Path | None) -> ToolPath:
    """The path through the poses of ``f``'s ``poses:`` file (:mod:`placement.path.pose_file`)."""
    if "curve" in f.data:
        f.fail("poses", "given together with curve", "keep one: curve or poses")
    pf = f.sub("poses", _POSES_KEYS, example=POSES_EXAMPLE)
    name = pf.data.get("file")
    if not isinstance(name, str) or not name:
        pf.fail("file", "missing", "name the CSV of poses, relative to the scene's folder")
    file = Path(name) if folder is None else folder / name
    conv = pf.choice("convention", EULER_CONVENTIONS, None) if "convention" in pf.data else None
    ignore = pf.data.get("ignore_columns", [])
    if not isinstance(ignore, list) or not all(isinstance(c, str) for c in ignore):
        pf.fail("ignore_columns", f"{ignore!r} is not a list of names", "give [id, label]")
    try:
        table = read_pose_file(file, conv, ignore)
    except ValueError as exc:
        problem, _, fix = str(exc).partition("; fix: ")
        pf.fail("file", problem, fix or "give a CSV of poses (docs/inputs.md)")
    orient = None
    if "orientation" in f.data:
        if table.quats is not None:
            f.fail(
                "orientation",
                f"given while {name} has orientation columns",
                "drop orientation: (the file's orientations are followed)",
            )
        chords = float(np.linalg.norm(np.diff(table.positions, axis=0), axis=1).sum())
        orient = _orientation(f.sub("orientation", example=ORIENTATION_EXAMPLE), chords)
    if table.speeds is not None and speed_law is not None:
        pf.fail(
            "file",
            f"{name} has a speed column and the scene a speed law too",
            "drop the file's speed column or the scene's speed:",
        )
    try:
        return path_from_table(table, orient, speed_law)
    except ValueError as exc:
        problem, _, fix = str(exc).partition("; fix: ")
        pf.fail("file", problem, fix or "give a CSV of poses (docs/inputs.md)")


def axis_offsets(f: Fields, paths: list[ToolPath]) -> list[ToolPath]:
    """The paths turned by ``base.axis_offset`` [rad] (or ``axis_offset_deg``): the rotation
    about each free tool axis that ``placement optimize`` chose and wrote.

    Per path a number (a constant rotation) or its law's knot values (a list of
    ``free_axis_knots`` numbers); for several paths, a list of one such entry per path
    (0 for a path whose axis is not free). Each value must lie in its path's
    ``free_axis_deg`` range.

    Args:
        f: The ``base:`` mapping.
        paths: The scene's paths, in order.
    """
    k = "axis_offset" if "axis_offset" in f.data else "axis_offset_deg"
    if k not in f.data:
        return paths
    scale = 1.0 if k == "axis_offset" else np.pi / 180.0
    v = f.data[k]
    entries = v if len(paths) > 1 and isinstance(v, list) else [v]
    if len(entries) != len(paths):
        f.fail(k, f"must hold one entry per path ({len(paths)}), got {v!r}", "give one each")
    out = []
    for i, (path, entry) in enumerate(zip(paths, entries, strict=True)):
        where = k if len(paths) == 1 else f"{k}[{i}]"
        values = entry if isinstance(entry, list) else [entry]
        if not values or not all(
            isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
            for x in values
        ):
            f.fail(where, f"must be a number or a list of numbers, got {entry!r}", "give angles")
        theta = np.array(values, dtype=float) * scale
        law = path.orientation
        if not np.any(theta) and not isinstance(law, AxisOffset):
            out.append(path)
            continue
        if not isinstance(law, AxisOffset) or law.free is None:
            f.fail(
                where, "the path's tool axis is not free", "add free_axis: true to its orientation"
            )
        if theta.size != law.offset.size:
            f.fail(
                where,
                f"{theta.size} values for a law of {law.offset.size} knots (free_axis_knots)",
                f"give {law.offset.size}, or re-run `placement optimize`",
            )
        lo, hi = law.free
        bad = (theta < lo - 1e-12) | (theta > hi + 1e-12)
        if np.any(bad):
            f.fail(
                where,
                f"{np.degrees(theta[bad][0]):.6g} deg is outside free_axis_deg "
                f"[{np.degrees(lo):g}, {np.degrees(hi):g}]",
                "give an offset inside the range, or widen it",
            )
        out.append(dataclasses.replace(path, orientation=law.with_offset(theta)))
    return out


def path_from_fields(
    f: Fields, speed_law: SpeedLaw | None = None, folder: Path | None = None
) -> ToolPath:
    """Builds a :class:`ToolPath` from the ``path:`` mapping ``f`` (schema in the module docstring).

    Args:
        f: The mapping, named and with the file and error type of the scene.
        speed_law: The path's default speed law when the scene gives it elsewhere; it is an
            error to give it both there and as ``speed_law`` in the mapping.
        folder: The scene's folder, which a relative ``poses.file`` is resolved from.

    Raises:
        ValueError: ``f.error``, one line ``<where>.<field>: <problem>; fix: <fix>``, for any
            invalid input, including unknown keys.
    """
    f.check_keys({"curve", "orientation", "speed_law", "poses"})
    if "poses" in f.data:
        if "speed_law" in f.data:
            if speed_law is not None:
                f.fail("speed_law", "given here and by the scene", "keep only one of the two")
            speed_law = speed_law_from_fields(f.sub("speed_law", example=SPEED_EXAMPLE))
        return _poses_path(f, speed_law, folder)
    curve = _curve(f.sub("curve", example=CURVE_EXAMPLE))
    orient = _orientation(f.sub("orientation", example=ORIENTATION_EXAMPLE), curve.length)
    if "speed_law" in f.data:
        if speed_law is not None:
            f.fail("speed_law", "given here and by the scene as well", "keep only one of the two")
        speed_law = speed_law_from_fields(f.sub("speed_law", example=SPEED_EXAMPLE))
    return f.construct(ToolPath, curve, orient, speed_law)


def path_from_dict(
    d: Mapping[str, Any],
    where: str = "path",
    speed_law: SpeedLaw | None = None,
    folder: Path | None = None,
) -> ToolPath:
    """Builds a :class:`ToolPath` from a scene-file mapping (schema in the module docstring).

    Args:
        d: Mapping with ``curve``, ``orientation`` and optionally ``speed_law``.
        where: Dotted name of the mapping in the scene, used in error messages.
        speed_law: The path's default speed law when the scene gives it elsewhere; it is an
            error to give it both here and as ``speed_law`` in ``d``.
        folder: The scene's folder, which a relative ``poses.file`` is resolved from (None:
            the working folder).

    Raises:
        SceneError: A ``ValueError``, ``"<where>.<field>: <problem>; fix: <fix>"`` (without
            the file, which the caller adds) for any invalid input, including unknown keys.
    """
    return path_from_fields(Fields(None, where, d, example=PATH_EXAMPLE), speed_law, folder)
