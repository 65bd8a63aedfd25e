"""A digest of what a scene's result depends on, to tell when a result is stale.

The digest covers the scene's problem: every YAML section except the placement under
study (``base:``, ``history:``: a write-back changes them, not the problem), and the bytes
of every other file the scene reads (:func:`placement.scene.inputs.scene_inputs`: the
robot's MJCF or URDF and the cell's, the files they ``<include>``, their meshes and
textures, the mesh fixtures of ``workcell.meshes`` and the paths' pose files). Two scenes
with one digest pose the same problem; a result whose stored digest differs was computed for another
problem.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

from placement.scene.inputs import SCENE_ROLE, scene_inputs

PLACEMENT_KEYS = ("base", "history")


def problem_digest(raw: dict[str, Any], files: list[Path]) -> str:
    """SHA-256 (hex) of the problem sections of ``raw`` and the bytes of ``files``.

    Args:
        raw: The parsed scene YAML.
        files: The files the scene reads besides itself (:func:`scene_inputs`); a file
            named twice counts once.
    """
    h = hashlib.sha256()
    problem = {k: v for k, v in raw.items() if k not in PLACEMENT_KEYS}
    h.update(json.dumps(problem, sort_keys=True, default=str).encode())
    for f in sorted({Path(f).resolve() for f in files}):
        h.update(f.name.encode())
        h.update(hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()


def scene_digest(scene: Any) -> str:
    """The :func:`problem_digest` of a loaded :class:`placement.scene.scene.Scene` over every
    file it reads (:func:`scene_inputs`) but its own."""
    files = [f for role, f in scene_inputs(scene).items() if role != SCENE_ROLE]
    return problem_digest(scene.raw, files)
