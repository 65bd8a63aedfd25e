"""The relative file paths a scene holds, rewritten when the scene is written elsewhere.

A scene names its robot and cell models, its cell's mesh fixtures
(``workcell.meshes[i].file``), its ROS package folders (``robot.packages``) and its pose
files (``path.poses.file``, ``paths[i].poses.file``) relative to its own folder.
When the write-back writes the scene into another folder (``output`` elsewhere),
:func:`rewrite_paths` edits those paths in the text so that they still name the same
files; :func:`same_files` checks the result. Paths are resolved from the folder of the file
itself (a symbolic link's target), as :func:`placement.scene.scene.load_scene` does.
"""

from __future__ import annotations

import copy
import json
import os
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from placement.errors import SceneError
from placement.scene.yaml_edit import top_level_block

__all__ = ["PATH_FIELDS", "rewrite_paths", "same_files"]

PATH_FIELDS = (
    ("robot", "model"),
    ("robot", "packages.*"),
    ("workcell", "model"),
    ("workcell", "meshes[*].file"),
    ("path", "poses.file"),
    ("paths", "[*].poses.file"),
)
"""Relative file paths a scene may hold, as (top-level section, key path below it): dotted
keys, ``*`` any key of a mapping, ``[*]`` any entry of a list."""


def _folder(file: Path) -> Path:
    """The folder relative paths of ``file`` are resolved from (a link's target's)."""
    return Path(os.path.realpath(file)).parent


def _parts(pattern: str) -> list[str]:
    """``[*].poses.file`` -> ``['[*]', 'poses', 'file']``."""
    return [p for p in pattern.replace("[*]", ".[*].").split(".") if p]


def _slots(node: Any, parts: list[str]) -> Iterator[tuple[Any, Any]]:
    """(container, key) of every value that ``parts`` reaches in ``node``."""
    if not parts:
        return
    head, rest = parts[0], parts[1:]
    if head == "[*]":
        keys = range(len(node)) if isinstance(node, list) else range(0)
    elif head == "*":
        keys = list(node) if isinstance(node, dict) else []
    else:
        keys = [head] if isinstance(node, dict) and head in node else []
    for k in keys:
        if rest:
            yield from _slots(node[k], rest)
        else:
            yield node, k


def _relative(raw: dict[str, Any]) -> Iterator[tuple[str, str, str]]:
    """(section, key as written in the text, path) of every relative path of the scene."""
    for section, pattern in PATH_FIELDS:
        for holder, key in _slots(raw.get(section), _parts(pattern)):
            value = holder[key]
            if isinstance(value, str) and not Path(value).is_absolute():
                yield section, str(key), value


def rewrite_paths(lines: list[str], raw: dict[str, Any], file: Path, out: Path) -> None:
    """Makes the relative file paths of the scene text ``lines`` relative to ``out``.

    Args:
        lines: The scene's text lines; edited in place.
        raw: The parsed scene (the paths as written).
        file: The scene file the text was read from.
        out: Where the text will be written.

    Raises:
        SceneError: A path cannot be found in the text to be rewritten.
    """
    here, there = _folder(file), _folder(out)
    if here == there:
        return
    wanted: dict[tuple[str, str, str], int] = {}
    for item in _relative(raw):
        wanted[item] = wanted.get(item, 0) + 1
    for (section, key, old), times in wanted.items():
        new = os.path.relpath(here / old, there)
        start, end = top_level_block(lines, section) or (0, 0)
        text = "".join(lines[start:end])
        pat = re.compile(rf"(\b{re.escape(key)}\s*:\s*)(['\"]?)" + re.escape(old) + r"\2")
        plain = re.fullmatch(r"[A-Za-z0-9_./-]+", new) is not None
        text, count = pat.subn(
            lambda m, v=new, p=plain: m.group(1) + (v if p else json.dumps(v)), text
        )
        if count != times:
            raise SceneError(
                f"{file}: {section}: {key}: cannot rewrite the relative path {old!r} for {out}; "
                "fix: write the scene next to the original or make the path absolute"
            )
        lines[start:end] = text.splitlines(keepends=True)


def _resolved(section: str, data: Any, file: Path) -> Any:
    """``data`` (a section) with each of its relative paths resolved from ``file``'s folder."""
    out = copy.deepcopy(data)
    for s, pattern in PATH_FIELDS:
        if s != section:
            continue
        for holder, key in _slots(out, _parts(pattern)):
            if isinstance(holder[key], str):
                holder[key] = str((_folder(file) / holder[key]).resolve())
    return out


def same_files(a: dict[str, Any], file_a: Path, b: dict[str, Any], file_b: Path) -> bool:
    """Whether the scenes ``a`` (read from ``file_a``) and ``b`` (for ``file_b``) name the
    same files and agree on every other key of the path-holding sections."""
    for section in dict.fromkeys(s for s, _ in PATH_FIELDS):
        if _resolved(section, a.get(section), file_a) != _resolved(section, b.get(section), file_b):
            return False
    return True
