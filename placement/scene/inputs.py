"""Every file a scene reads: the one list behind the write checks and the scene digest.

A scene reads its own file, the robot's model (MJCF or URDF) and the cell's, the files an
MJCF ``<include>``\\ s, every asset file these models name (meshes, height fields,
textures, skins; a URDF's ``package://`` meshes resolved as the robot loader resolves
them), the mesh fixtures of ``workcell.meshes`` and the pose files of ``path.poses`` /
``paths[i].poses``. :func:`scene_inputs` names each by its role (``the scene's
workcell.meshes[0].file``), so that :func:`placement.scene.writeback.check_write_back`
and ``placement export`` refuse an output over any of them, and
:func:`placement.scene.digest.scene_digest` hashes the bytes of all of them but the scene
file itself (whose problem sections it hashes instead).
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

import mujoco

from placement.path.pose_file import given_poses

__all__ = ["SCENE_ROLE", "model_files", "scene_inputs"]

SCENE_ROLE = "the scene"
"""The role of the scene file itself among :func:`scene_inputs`."""

_INCLUDE = re.compile(rb"<include\s+file\s*=\s*[\"']([^\"']+)[\"']")


def _includes(path: Path, top: Path, seen: dict[Path, None]) -> None:
    """``path`` and the files it includes, recursively (each once, in reading order).

    An include resolves from the main model's folder (MuJoCo's rule); the including file's
    folder is tried too, for a nested include written relative to its own file.
    """
    path = path.resolve()
    if path in seen or not path.is_file():
        return
    seen[path] = None
    for match in _INCLUDE.finditer(path.read_bytes()):
        name = match.group(1).decode()
        for folder in dict.fromkeys((top, path.parent)):
            _includes(folder / name, top, seen)


def _asset_files(spec: mujoco.MjSpec, folder: Path) -> list[Path]:
    """The existing files the spec's assets name, resolved as MuJoCo resolves them (from
    ``folder`` and the compiler's ``meshdir`` / ``texturedir``; a URDF's stripped path
    by its name alone)."""
    out = []
    mesh_dir, texture_dir = spec.compiler.meshdir or "", spec.compiler.texturedir or ""
    named = [(a.file, mesh_dir) for a in [*spec.meshes, *spec.hfields, *spec.skins]]
    for t in spec.textures:
        named += [(f, texture_dir) for f in [t.file, *t.cubefiles]]
    for name, sub in named:
        if not name:
            continue
        file = Path(name)
        tries = [file] if file.is_absolute() else [folder / sub / file, folder / sub / file.name]
        found = next((f for f in tries if f.is_file()), None)
        if found is not None:
            out.append(found.resolve())
    return out


def model_files(path: str | Path, spec: mujoco.MjSpec | None = None) -> list[Path]:
    """A model file, the files it includes and the asset files it names (each once).

    Args:
        path: The MJCF or URDF file.
        spec: Its parsed spec (the robot's, with ``package://`` URIs resolved), or None:
            parsed here. A file MuJoCo cannot parse gives its includes alone (loading the
            scene reports it).
    """
    path = Path(path)
    seen: dict[Path, None] = {}
    _includes(path, path.resolve().parent, seen)
    if spec is None:
        try:
            spec = mujoco.MjSpec.from_file(str(path))
        except Exception:  # MuJoCo raises ValueError with a multi-line text
            spec = None
    if spec is not None:
        for f in _asset_files(spec, path.resolve().parent):
            seen.setdefault(f, None)
    return list(seen)


def scene_inputs(scene: Any) -> dict[str, Path]:
    """Every file ``scene`` reads, by role (see module), the scene file first.

    Args:
        scene: A loaded :class:`placement.scene.scene.Scene`.

    Returns:
        Role -> file; the roles read ``the scene``, ``the scene's robot.model``, ``the
        scene's robot.model (its file meshes/link1.stl)``, ``the scene's
        workcell.meshes[0].file``, ``the scene's paths[1].poses.file`` and the like.
    """
    out: dict[str, Path] = {SCENE_ROLE: Path(scene.file)}
    models = [("robot.model", Path(scene.robot.model_path), scene.robot.spec())]
    if scene.workcell.model is not None:
        models.append(("workcell.model", Path(scene.workcell.model), None))
    for field, path, spec in models:
        out[f"the scene's {field}"] = path
        for f in model_files(path, spec):
            if f != path.resolve():
                name = os.path.relpath(f, path.resolve().parent)
                out[f"the scene's {field} (its file {name})"] = f
    for i, mesh in enumerate(scene.workcell.meshes):
        out[f"the scene's workcell.meshes[{i}].file"] = Path(mesh.file)
    problems = (scene, *scene.other_paths)
    many = "paths" in scene.raw
    for i, problem in enumerate(problems):
        poses = given_poses(problem.path)
        if poses is not None:
            where = f"paths[{i}]" if many else "path"
            out[f"the scene's {where}.poses.file"] = Path(poses.file)
    return out
