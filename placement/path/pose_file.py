"""Tool paths from pose files: a CSV of poses (CAM output, a teach pendant's points).

A pose file is a table with a header naming its columns (comma, semicolon, tab or
whitespace separated; blank lines and lines starting with ``#`` are skipped):

- position: ``x y z`` [m] or ``x_mm y_mm z_mm`` [mm] (required);
- orientation (optional: without it the scene's ``orientation:`` law applies): a unit
  quaternion ``qw qx qy qz`` (normalized here), or Euler angles ``a_deg b_deg c_deg`` [deg]
  (``a b c`` [rad]) in the convention the scene names (``convention: zyx``: intrinsic
  z-y'-x'', R = Rz(a) Ry(b) Rx(c), KUKA's A B C and ABB's EulerZYX; see
  :func:`placement.geometry.rotations.euler_to_mat` for ``zyz`` and ``xyz``);
- speed (optional): ``speed`` [m/s] or ``speed_mm_s`` [mm/s], the path speed at the pose.

Positions are joined by :class:`~placement.path.curves.SplineCurve` (a C2 cubic spline on
the chord length with not-a-knot ends, re-parametrized exactly by arc length s), orientations by
:class:`PoseSplineOrientation` (scipy's ``RotationSpline``: C2 in rotation, through every
given orientation at the arc length of its point), speeds by :class:`PoseSpeed` (s_dot^2
piecewise linear in s). The path passes through every pose of the file; the deviations the
approximation and ``placement validate`` measure are against this interpolated path, and
:func:`given_poses` gives the file's poses back for validate's deviation at them.

Errors are :class:`~placement.errors.ArgumentError` kinds, one line naming the file, the row
(1-based line of the file) and the column, and the fix.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation, RotationSpline

from placement.errors import ArgumentError
from placement.geometry.rotations import EULER_CONVENTIONS, euler_to_mat, mat_to_quat
from placement.path.curves import MIN_LENGTH, Curve, SplineCurve
from placement.path.orientation import OrientationLaw
from placement.path.path import ToolPath
from placement.path.speed_law import SpeedLaw, _check_length, _out

__all__ = [
    "GivenPoses",
    "PoseSpeed",
    "PoseSplineOrientation",
    "PoseTable",
    "given_poses",
    "path_from_table",
    "read_pose_file",
]

_POSITION = {"x": 1.0, "y": 1.0, "z": 1.0, "x_mm": 1e-3, "y_mm": 1e-3, "z_mm": 1e-3}
_QUAT = ("qw", "qx", "qy", "qz")
_EULER = {"a": 1.0, "b": 1.0, "c": 1.0, "a_deg": math.pi / 180, "b_deg": math.pi / 180}
_EULER["c_deg"] = math.pi / 180
_SPEED = {"speed": 1.0, "speed_mm_s": 1e-3}
KNOWN_COLUMNS = (*_POSITION, *_QUAT, *_EULER, *_SPEED)
"""The column names a pose file may hold (case-insensitive)."""


@dataclass(frozen=True)
class PoseTable:
    """The poses of a file, in SI units.

    Attributes:
        file: The file read.
        rows: The 1-based line of each pose in the file (n,).
        positions: Points [m] (n, 3).
        quats: Orientations (w, x, y, z) (n, 4), or None when the file gives none.
        speeds: Path speeds [m/s] (n,), or None.
    """

    file: Path
    rows: np.ndarray
    positions: np.ndarray
    quats: np.ndarray | None = None
    speeds: np.ndarray | None = None


def _fail(file: Path, where: str, problem: str, fix: str) -> ArgumentError:
    return ArgumentError(f"{file}: {where}" if where else str(file), problem, fix)


def _columns(file: Path, names: list[str], ignore: set[str], row: int) -> dict[str, int]:
    """Column index by (lower-case) name, after checking the header's names and groups."""
    index: dict[str, int] = {}
    for i, raw in enumerate(names):
        name = raw.strip().lower()
        if name in ignore:
            continue
        if name not in KNOWN_COLUMNS:
            raise _fail(
                file,
                f"row {row}, column {i + 1} ({raw.strip()!r})",
                "is not a pose column",
                f"name the columns from {list(KNOWN_COLUMNS)}, or list it in the scene's "
                "poses.ignore_columns",
            )
        if name in index:
            raise _fail(file, f"row {row}, column {i + 1} ({name!r})", "given twice", "keep one")
        index[name] = i

    def group(options: list[tuple[str, ...]], what: str, required: bool) -> tuple[str, ...]:
        full = [g for g in options if all(c in index for c in g)]
        some = [c for g in options for c in g if c in index]
        if len(full) > 1 or (full and len(some) > len(full[0])):
            raise _fail(
                file, f"row {row}", f"the {what} is given twice ({some})", "keep one spelling"
            )
        if not full:
            if some or required:
                want = " or ".join(" ".join(g) for g in options)
                raise _fail(
                    file,
                    f"row {row}",
                    f"the {what} columns are incomplete (found {some})",
                    f"give the header {want}",
                )
            return ()
        return full[0]

    found = {
        "position": group([("x", "y", "z"), ("x_mm", "y_mm", "z_mm")], "position", True),
        "quat": (),
        "euler": (),
    }
    rot = group([_QUAT, ("a", "b", "c"), ("a_deg", "b_deg", "c_deg")], "orientation", False)
    found["quat" if rot == _QUAT else "euler"] = rot
    speed = group([("speed",), ("speed_mm_s",)], "speed", False)
    out = {c: index[c] for g in (*found.values(), speed) for c in g}
    return out


def _split(line: str, delimiter: str | None) -> list[str]:
    if delimiter is None:
        return line.split()
    return next(csv.reader(io.StringIO(line), delimiter=delimiter))


def read_pose_file(
    file: str | Path, convention: str | None = None, ignore_columns: ArrayLike = ()
) -> PoseTable:
    """Reads a pose file (format in the module docstring).

    Args:
        file: The CSV file.
        convention: The Euler convention of ``a b c`` columns ('zyx', 'zyz' or 'xyz');
            required when the file has them.
        ignore_columns: Column names to skip (an index, a label).

    Raises:
        ArgumentError: One line naming the file, the row and the column, and the fix.
    """
    file = Path(file)
    try:
        text = file.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise _fail(file, "", f"cannot be read ({exc.strerror})", "give an existing file") from None
    except UnicodeDecodeError:
        raise _fail(file, "", "is not a text file", "give a CSV of poses") from None
    lines = [(i + 1, ln) for i, ln in enumerate(text.splitlines()) if ln.strip() and ln[:1] != "#"]
    if not lines:
        raise _fail(file, "", "holds no header and no poses", "write a header, e.g. x_mm,y_mm,z_mm")
    head_row, head = lines[0]
    delimiter = next((d for d in (",", ";", "\t") if d in head), None)
    ignore = {str(c).strip().lower() for c in np.atleast_1d(ignore_columns) if str(c)}
    names = _split(head, delimiter)
    index = _columns(file, names, ignore, head_row)
    euler = [c for c in ("a", "b", "c", "a_deg", "b_deg", "c_deg") if c in index]
    if euler and convention is None:
        raise _fail(
            file,
            f"row {head_row}",
            "Euler angle columns need a convention",
            "give poses.convention: zyx (intrinsic z-y'-x'', KUKA A B C) or zyz / xyz",
        )
    if euler and convention not in EULER_CONVENTIONS:
        raise ArgumentError(
            "convention", f"unknown Euler convention {convention!r}", f"use {EULER_CONVENTIONS}"
        )
    values = {c: np.empty(len(lines) - 1) for c in index}
    rows = np.array([r for r, _ in lines[1:]], dtype=int)
    for k, (row, line) in enumerate(lines[1:]):
        cells = _split(line, delimiter)
        if len(cells) != len(names):
            raise _fail(
                file,
                f"row {row}",
                f"{len(cells)} values under a header of {len(names)} columns",
                "give one value per column",
            )
        for c, i in index.items():
            cell = cells[i].strip()
            try:
                x = float(cell)
            except ValueError:
                x = math.nan
            if not math.isfinite(x):
                raise _fail(
                    file,
                    f"row {row}, column {i + 1} ({c!r})",
                    f"{cell!r} is not a finite number",
                    "write a number",
                )
            values[c][k] = x
    if len(rows) < 3:
        raise _fail(file, "", f"holds {len(rows)} poses", "give at least 3 poses (a spline)")
    pos_cols = [c for c in _POSITION if c in index]
    positions = np.stack([values[c] * _POSITION[c] for c in pos_cols], axis=-1)
    chords = np.linalg.norm(np.diff(positions, axis=0), axis=1)
    if np.any(chords < MIN_LENGTH):
        k = int(np.argmax(chords < MIN_LENGTH))
        raise _fail(
            file,
            f"row {rows[k + 1]}, column {index[pos_cols[0]] + 1} ({pos_cols[0]!r})",
            f"the point is {chords[k]:.3g} m from the one of row {rows[k]} (a repeated point)",
            f"remove one of them or keep consecutive points at least {MIN_LENGTH:g} m apart",
        )
    quats = None
    if "qw" in index:
        q = np.stack([values[c] for c in _QUAT], axis=-1)
        norm = np.linalg.norm(q, axis=-1)
        bad = np.abs(norm - 1.0) > 1e-3
        if np.any(bad):
            k = int(np.argmax(bad))
            raise _fail(
                file,
                f"row {rows[k]}, column {index['qw'] + 1} ('qw')",
                f"the quaternion has norm {norm[k]:.6g}",
                "give a unit quaternion qw qx qy qz (scalar first)",
            )
        quats = q / norm[:, None]
    elif euler:
        ang = np.stack([values[c] * _EULER[c] for c in euler], axis=-1)
        quats = mat_to_quat(euler_to_mat(ang, str(convention)))
    speeds = None
    speed_col = next((c for c in _SPEED if c in index), None)
    if speed_col is not None:
        speeds = values[speed_col] * _SPEED[speed_col]
        if np.any(speeds <= 0):
            k = int(np.argmax(speeds <= 0))
            raise _fail(
                file,
                f"row {rows[k]}, column {index[speed_col] + 1} ({speed_col!r})",
                f"{values[speed_col][k]:g} is not a positive speed",
                "give every pose a path speed > 0",
            )
    return PoseTable(file, rows, positions, quats, speeds)


class PoseSplineOrientation(OrientationLaw):
    """The orientations of a pose file, joined by scipy's ``RotationSpline`` over arc length.

    The spline is C2 in rotation (continuous angular velocity and acceleration) and passes
    through each key orientation at its arc length ``key_s``. Its angular rate is returned
    in the tool frame; omega_s = R(s) w_body(s) is the world-frame rate [rad/m].

    Args:
        key_s: Strictly increasing arc lengths of the keys [m] (n,), from 0 to L.
        quats: Key orientations (w, x, y, z) (n, 4).
    """

    def __init__(self, key_s: ArrayLike, quats: ArrayLike) -> None:
        s = np.asarray(key_s, dtype=float)
        q = np.asarray(quats, dtype=float)
        if s.ndim != 1 or q.shape != (len(s), 4) or len(s) < 2 or np.any(np.diff(s) <= 0):
            raise ArgumentError(
                "key_s",
                f"expected n >= 2 increasing arc lengths and (n, 4) quaternions, got "
                f"{s.shape} and {q.shape}",
                "give one quaternion per key",
            )
        self.key_s, self.quats = s.copy(), q / np.linalg.norm(q, axis=-1, keepdims=True)
        self._spline = RotationSpline(s, Rotation.from_quat(self.quats[:, [1, 2, 3, 0]]))

    def __repr__(self) -> str:
        return f"PoseSplineOrientation(<{len(self.key_s)} keys>)"

    def _at(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        s = curve._s(s)
        return np.clip(s, self.key_s[0], self.key_s[-1])

    def rotation(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        x = self._at(s, curve)
        return self._spline(x.ravel()).as_matrix().reshape(*x.shape, 3, 3)

    def omega_s(self, s: ArrayLike, curve: Curve) -> np.ndarray:
        x = self._at(s, curve).ravel()
        R = self._spline(x).as_matrix()
        w = np.asarray(self._spline(x, 1)).reshape(-1, 3)
        return np.einsum("...ij,...j->...i", R, w).reshape(*np.shape(self._at(s, curve)), 3)


class PoseSpeed(SpeedLaw):
    """The per-pose path speeds of a file: s_dot^2 linear in s between the poses.

    Between poses i and i+1 the path acceleration is constant, s_ddot = (v_{i+1}^2 -
    v_i^2) / (2 (s_{i+1} - s_i)) (so the law meets :meth:`SpeedLaw.acceleration`'s
    contract, the poses being its breakpoints), and the time over the segment is
    2 (s_{i+1} - s_i) / (v_i + v_{i+1}).

    Args:
        key_s: Strictly increasing arc lengths of the poses [m] (n,), from 0 to L.
        speeds: Path speeds there [m/s] (n,), > 0.
    """

    def __init__(self, key_s: ArrayLike, speeds: ArrayLike) -> None:
        s, v = np.asarray(key_s, dtype=float), np.asarray(speeds, dtype=float)
        if s.shape != v.shape or s.ndim != 1 or len(s) < 2 or np.any(np.diff(s) <= 0):
            raise ArgumentError("speeds", "expected one speed per pose", "give n speeds")
        if not np.all(np.isfinite(v) & (v > 0)):
            raise ArgumentError("speeds", "must be finite and > 0 [m/s]", "give positive speeds")
        self.key_s, self.speeds = s.copy(), v.copy()
        ds = np.diff(s)
        self._acc = (v[1:] ** 2 - v[:-1] ** 2) / (2.0 * ds)
        self._t = np.concatenate([[0.0], np.cumsum(2.0 * ds / (v[:-1] + v[1:]))])

    def __repr__(self) -> str:
        return f"PoseSpeed(<{len(self.key_s)} poses>)"

    def _check(self, length: float) -> float:
        length = _check_length(length)
        if abs(length - self.key_s[-1]) > 1e-9 * max(length, 1.0):
            raise ArgumentError(
                "length",
                f"the speeds are for a {self.key_s[-1]:.9g} m path, not {length:.9g} m",
                "use the law on the pose file's path",
            )
        return length

    def _seg(self, s: ArrayLike, length: float) -> tuple[np.ndarray, np.ndarray]:
        x = np.clip(np.asarray(s, dtype=float), 0.0, self._check(length))
        i = np.clip(np.searchsorted(self.key_s, x, side="right") - 1, 0, len(self.key_s) - 2)
        return x, i

    def duration(self, length: float) -> float:
        self._check(length)
        return float(self._t[-1])

    def speed(self, s: ArrayLike, length: float) -> np.ndarray:
        x, i = self._seg(s, length)
        v2 = self.speeds[i] ** 2 + 2.0 * self._acc[i] * (x - self.key_s[i])
        return _out(np.sqrt(np.maximum(v2, 0.0)))

    def acceleration(self, s: ArrayLike, length: float) -> np.ndarray:
        _, i = self._seg(s, length)
        return _out(self._acc[i])

    def breakpoints(self, length: float) -> np.ndarray:
        self._check(length)
        return self.key_s[1:-1].copy()

    def time(self, s: ArrayLike, length: float) -> np.ndarray:
        x, i = self._seg(s, length)
        v = np.asarray(self.speed(x, length))
        return _out(self._t[i] + 2.0 * (x - self.key_s[i]) / (self.speeds[i] + v))

    def arc_length(self, t: ArrayLike, length: float) -> np.ndarray:
        self._check(length)
        tt = np.clip(np.asarray(t, dtype=float), 0.0, self._t[-1])
        i = np.clip(np.searchsorted(self._t, tt, side="right") - 1, 0, len(self.key_s) - 2)
        dt = tt - self._t[i]
        x = self.key_s[i] + self.speeds[i] * dt + 0.5 * self._acc[i] * dt * dt
        return _out(np.clip(x, self.key_s[i], self.key_s[i + 1]))

    def to_dict(self) -> dict[str, object]:
        """``{type: poses, s: [...], speeds: [...]}``: the arc lengths [m] and the speeds
        [m/s], which the scene's ``speed:`` reader turns back into this law."""
        return {"type": "poses", "s": self.key_s.tolist(), "speeds": self.speeds.tolist()}


@dataclass(frozen=True)
class GivenPoses:
    """The poses of a pose file on its path, for the deviation at them.

    Attributes:
        file: The pose file.
        rows: The 1-based line of each pose in the file (n,).
        s: Their arc lengths on the path [m] (n,).
        positions: The points as given [m] (n, 3).
        quats: The orientations as given (w, x, y, z) (n, 4), or None (the scene's law).
    """

    file: Path
    rows: np.ndarray
    s: np.ndarray
    positions: np.ndarray
    quats: np.ndarray | None


class _PoseFileCurve(SplineCurve):
    """A :class:`SplineCurve` that remembers the pose table it was read from."""

    def __init__(self, table: PoseTable) -> None:
        super().__init__(table.positions, end_conditions="not-a-knot")
        self.table = table

    def __repr__(self) -> str:
        return f"SplineCurve(<{len(self.table.rows)} poses of {self.table.file.name}>)"


def path_from_table(
    table: PoseTable,
    orientation: OrientationLaw | None = None,
    speed_law: SpeedLaw | None = None,
) -> ToolPath:
    """The :class:`ToolPath` through the poses of ``table`` (see module).

    Args:
        table: The poses.
        orientation: The orientation law when the table has no orientation columns.
        speed_law: The path's speed law when the table has no speed column.

    Raises:
        ArgumentError: Orientation or speed given both by the table and the arguments, or by
            neither (orientation).
    """
    curve = _PoseFileCurve(table)
    key_s = curve.waypoint_s
    if table.quats is not None:
        if orientation is not None:
            raise _fail(
                table.file, "", "gives orientations and the scene an orientation law too",
                "drop the scene's orientation: or the file's orientation columns",
            )  # fmt: skip
        orientation = PoseSplineOrientation(key_s, table.quats)
    elif orientation is None:
        raise _fail(
            table.file, "", "has no orientation columns and the scene no orientation law",
            "add qw qx qy qz (or a_deg b_deg c_deg) columns, or an orientation: to the path",
        )  # fmt: skip
    if table.speeds is not None:
        speed_law = PoseSpeed(key_s, table.speeds)
    return ToolPath(curve, orientation, speed_law)


def given_poses(path: ToolPath) -> GivenPoses | None:
    """The poses of the file ``path`` was made from (:func:`path_from_table`), or None."""
    curve = path.curve
    if not isinstance(curve, _PoseFileCurve):
        return None
    t = curve.table
    return GivenPoses(t.file, t.rows, curve.waypoint_s, t.positions, t.quats)
