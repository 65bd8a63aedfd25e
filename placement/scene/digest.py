"""A digest of what a scene's result depends on, to tell when a result is stale.

The digest covers the scene's problem: every YAML section except the placement under
study (``base:``, ``history:``: a write-back changes them, not the problem), and the bytes
of the model files it names (the robot's MJCF or URDF and the cell's, with the files they
``<include>``, meshes left out) and of the paths' pose files. Two scenes with one digest
pose the same problem; a result whose stored digest differs was computed for another
problem.
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path
from typing import Any

from placement.path.pose_file import given_poses

PLACEMENT_KEYS = ("base", "history")
_INCLUDE = re.compile(rb"<include\s+file\s*=\s*[\"']([^\"']+)[\"']")


def _model_files(path: Path, seen: set[Path]) -> None:
    """``path`` and the files it includes, recursively (each once)."""
    path = path.resolve()
    if path in seen or not path.is_file():
        return
    seen.add(path)
    for match in _INCLUDE.finditer(path.read_bytes()):
        _model_files(path.parent / match.group(1).decode(), seen)


def problem_digest(raw: dict[str, Any], model_files: list[Path]) -> str:
    """SHA-256 (hex) of the problem sections of ``raw`` and the bytes of the model files.

    Args:
        raw: The parsed scene YAML.
        model_files: The model files the scene names (robot, cell); their includes are
            followed.
    """
    h = hashlib.sha256()
    problem = {k: v for k, v in raw.items() if k not in PLACEMENT_KEYS}
    h.update(json.dumps(problem, sort_keys=True, default=str).encode())
    files: set[Path] = set()
    for f in model_files:
        _model_files(Path(f), files)
    for f in sorted(files):
        h.update(f.name.encode())
        h.update(hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()


def scene_digest(scene: Any) -> str:
    """The :func:`problem_digest` of a loaded :class:`placement.scene.scene.Scene`."""
    files = [Path(scene.robot.model_path)]
    if scene.workcell.model is not None:
        files.append(Path(scene.workcell.model))
    for problem in (scene, *scene.other_paths):  # the paths' pose files
        poses = given_poses(problem.path)
        if poses is not None:
            files.append(poses.file)
    return problem_digest(scene.raw, files)
