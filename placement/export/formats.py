"""``placement export``: a placement written in the format its file's suffix names.

================  ==================================================================
suffix            content
================  ==================================================================
``.csv``          the joint trajectory at ``rate`` [Hz] (:mod:`~placement.export.joint_csv`)
``.urdf``         a fixed joint ``world`` -> the robot's base link (:mod:`~placement.export.ros`)
``.xacro``        the same joint as a xacro macro with the origin as properties
``.json``         the base frame: pos + quaternion, xyz [mm] + Euler ZYX [deg], 4x4 matrix
================  ==================================================================

Every file is written atomically (:mod:`placement.files`).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from placement.errors import ArgumentError
from placement.export.frames import BaseFrame
from placement.export.joint_csv import DEFAULT_RATE, write_joint_csv
from placement.export.ros import urdf_root_link, urdf_text, xacro_text
from placement.files import json_ready, write_text_atomic
from placement.fitness.problem import Problem
from placement.fitness.trajectory import Placed

SUFFIXES = (".csv", ".urdf", ".xacro", ".json")
"""The formats, by the output's suffix."""


def check_suffix(out: str | Path, argument: str = "out") -> str:
    """The output's suffix, lower case.

    Raises:
        ArgumentError: A suffix that names no format (one line listing the supported ones).
    """
    suffix = Path(out).suffix.lower()
    if suffix not in SUFFIXES:
        raise ArgumentError(
            argument,
            f"{out}: unknown format {suffix or '(no suffix)'!r}",
            f"name the file with one of {', '.join(SUFFIXES)}",
        )
    return suffix


def base_frame_dict(
    scene: Problem, frame: BaseFrame, *, source: str, ammvr: float | None
) -> dict[str, Any]:
    """The ``.json`` export: the scene, the robot's base body and every spelling."""
    return {
        "scene": scene.name,
        "source": source,
        "robot": str(scene.robot.model_path.name),
        "base_link": scene.robot.base_body,
        "ammvr": ammvr,
        "base": frame.to_dict(),
    }


def export(
    scene: Problem,
    placements: Sequence[Placed],
    out: str | Path,
    *,
    source: str,
    ammvr: float | None = None,
    rate: float = DEFAULT_RATE,
    degrees: bool = False,
) -> tuple[Path, str]:
    """Writes the placement to ``out`` in the format of its suffix.

    Args:
        scene: The placement's scene.
        placements: One :class:`Placed` per path (the same base).
        out: The file (``.csv``, ``.urdf``, ``.xacro`` or ``.json``).
        source: Where the placement comes from (a result or scene file), for the files'
            comments.
        ammvr: The placement's AMMVR, recorded in the files, or None.
        rate: CSV samples per second [Hz].
        degrees: CSV joint values in degrees (else radians).

    Returns:
        The file and one line saying what it holds.

    Raises:
        ArgumentError: An unknown suffix or a bad rate.
        OutputError: The file cannot be written.
    """
    suffix = check_suffix(out)
    out = Path(out)
    frame = BaseFrame.from_pose(placements[0].base)
    link = scene.robot.base_body
    value = "" if ammvr is None else f", AMMVR {ammvr:.6f}"
    comment = f"placement: the base of {scene.name}{value}, from {source}"
    if suffix == ".csv":
        path, count, duration = write_joint_csv(scene, placements, out, rate=rate, degrees=degrees)
        unit = "deg" if degrees else "rad"
        return path, f"{count} samples at {rate:g} Hz over {duration:.3f} s [{unit}]"
    if suffix == ".json":
        d = base_frame_dict(scene, frame, source=source, ammvr=ammvr)
        write_text_atomic(out, json.dumps(json_ready(d), indent=2) + "\n")
        return out, "the base frame: pos + quaternion, xyz [mm] + Euler ZYX [deg], 4x4 matrix"
    if suffix == ".xacro":
        write_text_atomic(out, xacro_text(frame, link, comment))
        return out, f"xacro macro placement_base: world -> {link}"
    model = Path(scene.robot.model_path)
    complete = model.suffix.lower() == ".urdf" and urdf_root_link(model) == link
    text = urdf_text(frame, link, f"{scene.name}_placed", comment, model if complete else None)
    write_text_atomic(out, text)
    if complete:
        return out, f"{model.name} with a fixed joint world -> {link}"
    return out, f"a fixed joint world -> {link} (merge it into the robot's description)"
