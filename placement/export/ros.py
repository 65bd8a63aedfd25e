"""The base for ROS: a fixed joint from ``world`` to the robot's base link.

``.urdf``: when the robot was loaded from a URDF, that URDF with a ``world`` link and the
fixed joint added (its root link the child), a complete description; for an MJCF robot,
the joint with ``world`` and the base link as bare links (merge it into the robot's
description). ``.xacro``: a macro ``placement_base`` with the origin as properties, for a
``robot_description`` that includes it. The origin is the URDF's: ``xyz`` [m], ``rpy``
[rad] about the fixed x, y, z axes (R = Rz(yaw) Ry(pitch) Rx(roll)), printed with
``repr``'s 17 digits, so the base pose round-trips exactly.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable
from pathlib import Path
from xml.sax.saxutils import quoteattr

from placement.errors import RobotModelError
from placement.export.frames import BaseFrame

WORLD = "world"
"""The parent link, as ROS names the fixed frame."""
MACRO = "placement_base"
"""The xacro macro's name."""


def _numbers(values: Iterable[float]) -> str:
    return " ".join(repr(float(v)) for v in values)


def origin_attributes(frame: BaseFrame) -> dict[str, str]:
    """``xyz`` and ``rpy`` of the ``<origin>`` element."""
    return {"xyz": _numbers(frame.pos), "rpy": _numbers(frame.rpy)}


def urdf_root_link(urdf: str | Path) -> str:
    """The root link of a URDF: the link that is no joint's child.

    Raises:
        RobotModelError: The file is no URDF with exactly one root link.
    """
    try:
        root = ET.parse(urdf).getroot()
    except (OSError, ET.ParseError) as exc:
        raise RobotModelError(f"{urdf}: cannot read the URDF ({exc})") from None
    links = [e.get("name") for e in root.findall("link")]
    children = {c.get("link") for c in root.findall("joint/child")}
    roots = [n for n in links if n not in children]
    if len(roots) != 1:
        raise RobotModelError(
            f"{urdf}: {len(roots)} root links {roots}; fix: give a URDF of one tree"
        )
    return str(roots[0])


def _joint(frame: BaseFrame, child: str, comment: str) -> str:
    o = origin_attributes(frame)
    return (
        f"  <!-- {comment} -->\n"
        f'  <joint name={quoteattr(f"{WORLD}_to_{child}")} type="fixed">\n'
        f'    <parent link="{WORLD}"/>\n'
        f"    <child link={quoteattr(child)}/>\n"
        f'    <origin xyz="{o["xyz"]}" rpy="{o["rpy"]}"/>\n'
        "  </joint>\n"
    )


def urdf_text(
    frame: BaseFrame, base_link: str, name: str, comment: str, robot_urdf: str | Path | None = None
) -> str:
    """The ``.urdf`` export.

    Args:
        frame: The base frame.
        base_link: The robot's base link (the joint's child).
        name: The ``<robot name>``.
        comment: One line saying where the placement comes from (no ``--``).
        robot_urdf: The robot's own URDF to complete (its root link is then the child),
            or None for the joint alone.
    """
    comment = comment.replace("--", "- -")
    if robot_urdf is not None:
        text = Path(robot_urdf).read_text(encoding="utf-8")
        child = urdf_root_link(robot_urdf)
        start = text.index(">", text.index("<robot")) + 1  # after the <robot ...> tag
        added = f'\n  <link name="{WORLD}"/>\n' + _joint(frame, child, comment)
        return text[:start] + added + text[start:]
    return (
        '<?xml version="1.0"?>\n'
        f"<robot name={quoteattr(name)}>\n"
        f"  <!-- the base of {base_link} in {WORLD}: merge into the robot's description "
        f"(drop the bare link {base_link}) -->\n"
        f'  <link name="{WORLD}"/>\n'
        f"  <link name={quoteattr(base_link)}/>\n"
        + _joint(frame, base_link, comment)
        + "</robot>\n"
    )


def xacro_text(frame: BaseFrame, base_link: str, comment: str) -> str:
    """The ``.xacro`` export: ``<xacro:placement_base parent="world" child="..."/>`` places
    the child at the optimal pose (the origin also as ``placement_base_xyz`` / ``_rpy``)."""
    comment = comment.replace("--", "- -")
    o = origin_attributes(frame)
    return (
        '<?xml version="1.0"?>\n'
        '<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        f"  <!-- {comment} -->\n"
        f'  <xacro:property name="{MACRO}_xyz" value="{o["xyz"]}"/>\n'
        f'  <xacro:property name="{MACRO}_rpy" value="{o["rpy"]}"/>\n'
        f'  <xacro:macro name="{MACRO}" params="parent:={WORLD} child:={base_link}">\n'
        '    <joint name="${parent}_to_${child}" type="fixed">\n'
        '      <parent link="${parent}"/>\n'
        '      <child link="${child}"/>\n'
        f'      <origin xyz="${{{MACRO}_xyz}}" rpy="${{{MACRO}_rpy}}"/>\n'
        "    </joint>\n"
        "  </xacro:macro>\n"
        "</robot>\n"
    )
