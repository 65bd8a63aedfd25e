"""The relative file paths a scene holds, rewritten when the scene is written elsewhere.

A scene names its robot and cell models relative to its own folder. When the write-back
writes the scene into another folder (``output`` elsewhere), :func:`rewrite_paths` edits
those paths in the text so that they still name the same files; :func:`same_files` checks
the result. Paths are resolved from the folder of the file itself (a symbolic link's
target), as :func:`placement.scene.scene.load_scene` does.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any

from placement.errors import SceneError
from placement.scene.yaml_edit import top_level_block

__all__ = ["PATH_FIELDS", "rewrite_paths", "same_files"]

PATH_FIELDS = (("robot", "model"), ("workcell", "model"))
"""Relative file paths a scene may hold, as (top-level section, key)."""


def _folder(file: Path) -> Path:
    """The folder relative paths of ``file`` are resolved from (a link's target's)."""
    return Path(os.path.realpath(file)).parent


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
    for section, key in PATH_FIELDS:
        data = raw.get(section)
        old = data.get(key) if isinstance(data, dict) else None
        if not isinstance(old, str) or Path(old).is_absolute():
            continue
        _rewrite(lines, section, key, old, os.path.relpath(here / old, there), 1, file, out)
    # The mesh fixtures' files (workcell.meshes[i].file), each value as often as written.
    olds = [f for f in _mesh_files(raw) if isinstance(f, str) and not Path(f).is_absolute()]
    for old in dict.fromkeys(olds):
        new = os.path.relpath(here / old, there)
        _rewrite(lines, "workcell", "file", old, new, olds.count(old), file, out)


def _mesh_files(raw: dict[str, Any]) -> list[Any]:
    """The ``file`` of every ``workcell.meshes`` entry, as written."""
    cell = raw.get("workcell")
    meshes = cell.get("meshes") if isinstance(cell, dict) else None
    if not isinstance(meshes, list):
        return []
    return [m.get("file") for m in meshes if isinstance(m, dict)]


def _rewrite(
    lines: list[str],
    section: str,
    key: str,
    old: str,
    new: str,
    count: int,
    file: Path,
    out: Path,
) -> None:
    """Replaces ``key: old`` by ``key: new`` in the top-level block ``section``, which must
    hold it ``count`` times."""
    start, end = top_level_block(lines, section) or (0, 0)
    text = "".join(lines[start:end])
    pat = re.compile(rf"(\b{key}\s*:\s*)(['\"]?)" + re.escape(old) + r"\2")
    plain = re.fullmatch(r"[A-Za-z0-9_./-]+", new) is not None
    text, found = pat.subn(lambda m, v=new, p=plain: m.group(1) + (v if p else json.dumps(v)), text)
    if found != count:
        name = f"{section}.meshes[].{key}" if key == "file" else f"{section}.{key}"
        raise SceneError(
            f"{file}: {name}: cannot rewrite the relative path for {out}; "
            "fix: write the scene next to the original or make the path absolute"
        )
    lines[start:end] = text.splitlines(keepends=True)


def same_files(a: dict[str, Any], file_a: Path, b: dict[str, Any], file_b: Path) -> bool:
    """Whether the scenes ``a`` (read from ``file_a``) and ``b`` (for ``file_b``) name the
    same model files and agree on every other key of the path-holding sections."""
    for section, key in PATH_FIELDS:
        sa, sb = a.get(section), b.get(section)
        if isinstance(sa, dict) and isinstance(sb, dict) and (key in sa or "meshes" in sa):
            same = (key in sa) == (key in sb) and (
                key not in sa
                or (_folder(file_a) / str(sa[key])).resolve()
                == (_folder(file_b) / str(sb.get(key))).resolve()
            )
            rest = {k: v for k, v in sa.items() if k not in (key, "meshes")} == {
                k: v for k, v in sb.items() if k not in (key, "meshes")
            }
            if not (same and rest and _same_meshes(sa, file_a, sb, file_b)):
                return False
        elif sa != sb:
            return False
    return True


def _same_meshes(a: dict[str, Any], file_a: Path, b: dict[str, Any], file_b: Path) -> bool:
    """Whether two ``workcell`` sections' ``meshes`` name the same files, all else equal."""
    ma, mb = a.get("meshes"), b.get("meshes")
    if not (isinstance(ma, list) and isinstance(mb, list)) or len(ma) != len(mb):
        return ma == mb
    for ea, eb in zip(ma, mb, strict=True):
        if not (isinstance(ea, dict) and isinstance(eb, dict)):
            return ea == eb
        fa, fb = (_folder(f) / str(e.get("file")) for f, e in ((file_a, ea), (file_b, eb)))
        rest = {k: v for k, v in ea.items() if k != "file"} == {
            k: v for k, v in eb.items() if k != "file"
        }
        if fa.resolve() != fb.resolve() or not rest:
            return False
    return True
