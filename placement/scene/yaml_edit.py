"""YAML surgery: editing one top-level block of a YAML text, every other byte kept.

The write-back changes a scene file's ``base:`` and ``history:`` blocks (and, when the
scene moves folder, a model path) by editing the text, not by re-dumping the parsed data,
so that comments, key order, flow style and number spellings elsewhere stay as written.
These helpers find a top-level block (:func:`top_level_block`), write floats that PyYAML
reads back bit for bit (:func:`yaml_float`) and append an entry to a top-level list
(:func:`append_list_entry`). They know nothing of scenes.
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np
import yaml

__all__ = ["append_list_entry", "flow_list", "top_level_block", "yaml_float"]


def yaml_float(x: float) -> str:
    """A float as YAML that PyYAML reads back bit-identically (repr, '1e-05' -> '1.0e-05')."""
    r = repr(float(x))
    if "." not in r and "e" in r:
        r = r.replace("e", ".0e", 1)
    return r


def flow_list(values: Any) -> str:
    """Numbers as a YAML flow list of :func:`yaml_float` values: ``[0.1, 2.0]``."""
    return "[" + ", ".join(yaml_float(v) for v in np.ravel(values)) + "]"


def top_level_block(lines: list[str], key: str) -> tuple[int, int] | None:
    """Lines [start, end) of the top-level ``key:`` block, or None.

    The block is the key's line and the indented (or column-0 ``- item``) lines after it;
    blank and comment lines in between belong to it, but those just before the next
    top-level key do not (they usually describe that key).
    """
    pat = re.compile(rf"^{re.escape(key)}\s*:(\s|$)")
    for i, line in enumerate(lines):
        if not pat.match(line):
            continue
        end = i + 1
        for j in range(i + 1, len(lines)):
            s = lines[j]
            if not s.strip() or s.startswith("#"):
                continue
            if s[0] in " \t" or (s[0] == "-" and s[1:2] in ("", " ", "\t", "\r", "\n")):
                end = j + 1
                continue
            break
        return i, end
    return None


def append_list_entry(
    lines: list[str], key: str, entry: list[str], raw_list: Any, nl: str, comment: str = ""
) -> None:
    """Appends ``entry`` (the lines of one ``- item``, unindented) to the top-level list
    ``key``, in place; the list is created at the end of the text when missing.

    Args:
        lines: The text's lines (with their line ends); edited in place.
        key: The top-level key of the list (``history``).
        entry: The new item's lines, written at column 0 (re-indented to the list's).
        raw_list: The list as parsed (re-dumped when the block is in flow style).
        nl: The text's line end.
        comment: A comment for the key's line when the list is created.
    """
    block = top_level_block(lines, key)
    if block is None:
        if lines and not lines[-1].endswith("\n"):
            lines[-1] += nl
        lines.append(f"{key}:{'  # ' + comment if comment else ''}{nl}")
        lines.extend(entry)
        return
    start, end = block
    inline = lines[start].split(":", 1)[1].split("#", 1)[0].strip()
    if inline:  # flow style or null: re-dump the whole list in block style
        new = [f"{key}:{nl}"]
        for item in list(raw_list or []):
            dumped = yaml.safe_dump([item], default_flow_style=False, sort_keys=False)
            new += [ln + nl for ln in dumped.splitlines()]
        lines[start:end] = new + entry
        return
    items = [ln for ln in lines[start + 1 : end] if ln.lstrip().startswith("-")]
    indent = items[0][: len(items[0]) - len(items[0].lstrip())] if items else ""
    if not lines[end - 1].endswith("\n"):
        lines[end - 1] += nl
    lines[end:end] = [indent + ln for ln in entry]
