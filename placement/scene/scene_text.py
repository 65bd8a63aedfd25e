"""The written scene's text: the new ``base:`` block, the old one moved to ``history:``.

:func:`updated_scene_text` edits the scene file's text (:mod:`placement.scene.yaml_edit`):
only the top-level ``base:`` block is replaced (from its line to the next top-level key), so
comments and every other byte stay as they were; the previous ``base:`` values move into a
new entry of the top-level ``history:`` list (appended; created at the end of the file if
missing), unless they hold the same placement as the new block (equal placements are not
history). Model paths are rewritten for another folder
(:mod:`placement.scene.relative_paths`). Free mode stores ``q_start`` in radians (repr of
the float, so ``placement evaluate`` reproduces the AMMVR exactly; degrees would not
survive the conversion bit for bit) plus the base pose; floor mode stores the pose
(``pos``, ``quat``) and ``branch``: q_s follows by IK, as the pose is what a designer
installs. :func:`round_trip_check` then loads the new text as a scene and re-scores it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from placement.errors import SceneError
from placement.fitness.evaluation import evaluate
from placement.scene.relative_paths import PATH_FIELDS, rewrite_paths, same_files
from placement.scene.scene import Scene, scene_from_dict
from placement.scene.yaml_edit import append_list_entry, flow_list, top_level_block, yaml_float
from placement.scene.yaml_file import parse_yaml
from placement.search.base_modes import Stored
from placement.search.optimize import OptimizationResult

__all__ = ["ROUND_TRIP_TOL", "round_trip_check", "same_placement", "updated_scene_text"]

ROUND_TRIP_TOL = 1e-12
"""A written scene's AMMVR under `placement evaluate` must match the optimizer's to this."""
SAME_PLACEMENT = 1e-12
"""Largest difference [rad, m] between two stored placements that count as one."""


def _base_lines(res: OptimizationResult, nl: str) -> list[str]:
    ev, st, cfg = res.best.evaluation, res.best.stored, res.config
    out = [f"base:  # written by `placement optimize` ({cfg.method}, {cfg.mode} mode){nl}"]
    deg = ", ".join(f"{v:.4f}" for v in np.degrees(ev.q_start))
    if st.q_start is not None:
        out.append(f"  # q_start in deg: [{deg}]; stored in rad, exact{nl}")
        out.append(f"  q_start: {flow_list(st.q_start)}{nl}")
    else:
        out.append(f"  # q_start (IK at X_d(0) on the branch) in deg: [{deg}]{nl}")
    out += [f"  pos: {flow_list(st.pos)}{nl}", f"  quat: {flow_list(st.quat)}{nl}"]
    if st.branch is not None:
        out.append(f"  branch: {st.branch}{nl}")
    if st.axis_offset is not None:  # the free tool axes' rotations, exact in rad
        shown = "; ".join(", ".join(f"{v:.4f}" for v in np.degrees(p)) for p in st.axis_offset)
        out.append(f"  # rotation about the free tool axis in deg: [{shown}]; stored in rad{nl}")
        parts = [yaml_float(p[0]) if len(p) == 1 else flow_list(p) for p in st.axis_offset]
        value = parts[0] if len(parts) == 1 else "[" + ", ".join(parts) + "]"
        out.append(f"  axis_offset: {value}{nl}")
    if st.path_branches:  # paths 2.. of a multi-path scene
        names = ", ".join("null" if b is None else b for b in st.path_branches)
        out.append(f"  path_branches: [{names}]{nl}")
        each = ", ".join(f"{e.ammvr:.6f}" for e in ev.per_path)
        out.append(f"  # AMMVR per path: [{each}]; the cell's is the smallest{nl}")
        for k, e in enumerate(ev.per_path[1:], start=2):
            deg_k = ", ".join(f"{v:.4f}" for v in np.degrees(e.q_start))
            out.append(
                f"  # path {k} q_start (IK at its start on its branch) in deg: [{deg_k}]{nl}"
            )
    out += [
        f"  ammvr: {yaml_float(ev.ammvr)}{nl}",
        f"  method: {cfg.method}{nl}",
        f"  seed: {cfg.seed}{nl}",
        f"  date: '{res.date}'{nl}",
    ]
    return out


def _history_entry(old: Any, date: str, nl: str) -> list[str]:
    dumped = yaml.safe_dump(old, default_flow_style=True, width=2**31, sort_keys=False).strip()
    return [f"- replaced: '{date}'{nl}", f"  base: {dumped}{nl}"]


def axis_value(axis: tuple[tuple[float, ...], ...] | None) -> Any:
    """``base.axis_offset`` as written for the stored rotations (None: no free axis): per
    path a number (a constant) or a list of knot values; a list of those for several."""
    if axis is None:
        return None
    parts = [p[0] if len(p) == 1 else list(p) for p in axis]
    return parts[0] if len(parts) == 1 else parts


def _close(a: Any, b: Any) -> bool:
    if a is None or b is None:
        return a is None and b is None
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= SAME_PLACEMENT))


def same_placement(scene: Scene, stored: Stored) -> bool:
    """Whether the scene's own ``base:`` holds the placement ``stored`` (q_start, pos,
    quat, branch and the branches of paths 2.., each to :data:`SAME_PLACEMENT`)."""
    p = scene.placement
    if p.q_start is None and p.pos is None:
        return False
    branches = tuple(q.placement.branch for q in scene.other_paths)
    axis = (scene.raw.get("base") or {}).get("axis_offset")
    return (
        axis == axis_value(stored.axis_offset)
        and _close(p.q_start, stored.q_start)
        and _close(p.pos, stored.pos)
        and _close(p.quat, stored.quat)
        and p.branch == stored.branch
        and branches == tuple(stored.path_branches or ())
    )


def updated_scene_text(
    scene: Scene, res: OptimizationResult, out: Path, text: str | None = None
) -> str:
    """The scene file's text with the new ``base:`` block and the old one in ``history:``.

    Args:
        scene: The scene (its ``raw`` must be the parse of ``text``).
        res: The result.
        out: Where the text goes (relative model paths are rewritten for it).
        text: The scene file's text (default: read now).

    Raises:
        SceneError: The text cannot be edited in place (the check after the edit failed).
    """
    file = scene.file
    if text is None:
        text = file.read_bytes().decode("utf-8")
    nl = "\r\n" if "\r\n" in text else "\n"
    lines = text.splitlines(keepends=True)
    old = scene.raw.get("base")
    block = top_level_block(lines, "base")
    new_base = _base_lines(res, nl)
    for key in ("base", "history"):
        if key in (scene.raw or {}) and top_level_block(lines, key) is None:
            raise SceneError(
                f"{file}: {key}: present but not as a plain `{key}:` line at column 0 (a "
                f"quoted key?); fix: write it as {key}: so that it can be rewritten in place"
            )
    if block is None:
        if lines and not lines[-1].endswith("\n"):
            lines[-1] += nl
        lines.extend(new_base)
    else:
        lines[block[0] : block[1]] = new_base
    moved = old is not None and not same_placement(scene, res.best.stored)
    if moved:
        entry = _history_entry(old, res.date, nl)
        raw_history = scene.raw.get("history")
        comment = "earlier base: sections, oldest first"
        append_list_entry(lines, "history", entry, raw_history, nl, comment)
    rewrite_paths(lines, scene.raw, file, out)
    new_text = "".join(lines)
    _check_edit(scene, res, new_text, old if moved else None, out)
    return new_text


def _check_edit(scene: Scene, res: OptimizationResult, text: str, old: Any, out: Path) -> None:
    """The edited text parses to the new base, the old one last in history (when ``old``
    is given) and every other section as it was."""
    fail = SceneError(
        f"{scene.file}: base: the block could not be rewritten in place; fix: write "
        "'base:' as a top-level block mapping (or remove it) and run again"
    )
    try:
        new = parse_yaml(text, out)
    except SceneError:
        raise fail from None
    st = res.best.stored
    base = new.get("base") if isinstance(new, dict) else None
    if not isinstance(base, dict) or base.get("pos") != st.pos.tolist():
        raise fail
    if base.get("quat") != st.quat.tolist() or base.get("branch") != st.branch:
        raise fail
    if st.q_start is not None and base.get("q_start") != st.q_start.tolist():
        raise fail
    if st.path_branches and base.get("path_branches") != list(st.path_branches):
        raise fail
    if base.get("axis_offset") != axis_value(st.axis_offset):
        raise fail
    if old is not None and (new.get("history") or [{}])[-1].get("base") != old:
        raise fail
    if old is None and new.get("history") != scene.raw.get("history"):
        raise fail
    moved = {s for s, _ in PATH_FIELDS}
    for key, value in scene.raw.items():
        if key not in ("base", "history", *moved) and new.get(key) != value:
            raise fail
    if not same_files(scene.raw, scene.file, new, out):
        raise fail


def round_trip_check(scene: Scene, res: OptimizationResult, text: str, out: Path) -> Scene:
    """``placement evaluate`` on the new text must give the optimizer's AMMVR (1e-12).

    Returns:
        The written scene, as ``placement`` will load it from ``out``.
    """
    written = scene_from_dict(parse_yaml(text, out), out)
    again = evaluate(written)
    a = res.best.evaluation.ammvr
    if not again.feasible or abs(again.ammvr - a) > ROUND_TRIP_TOL:
        raise RuntimeError(
            f"{out}: the written base gives AMMVR {again.ammvr!r} under `placement evaluate`, "
            f"the optimizer found {a!r}; this is a bug, please report it"
        )
    return written
