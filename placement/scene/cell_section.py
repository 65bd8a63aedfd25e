"""The ``workcell:`` section of a scene file.

::

    workcell:
      model: ../models/cells/pipe_cell.xml   # relative to the scene file
      frame: robot_mount                     # optional: a site or frame of the cell
      meshes:                                # optional: STL/OBJ fixtures
        - file: ../models/cells/riser_block.stl   # relative to the scene file
          pos: [0.6, 0.0, 0.0]               # [m], world (default 0 0 0)
          quat: [1, 0, 0, 0]                 # (w, x, y, z) (default identity)
          scale: 0.001                       # file units to m: one number or three
          name: riser                        # optional (default: the file's stem)

Without the section the robot stands in a plain world (sky, ground plane, lights);
``meshes`` alone adds the fixtures to that world, beside ``model`` to the cell. The cell
is parsed when the scene is read (:func:`placement.cell.workcell.load_cell`: MuJoCo can
load it, the frame is one of its sites or frames) and every mesh file read
(:func:`placement.cell.workcell.check_mesh`); a cell error is reported here as a scene
error naming ``workcell.model``, ``workcell.frame`` or ``workcell.meshes[i].<field>``.
See docs/cells.md.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np

from placement.cell.workcell import (
    MESH_SUFFIXES,
    MeshFixture,
    WorkcellConfig,
    check_mesh,
    load_cell,
)
from placement.errors import CellError, SceneError
from placement.scene.fields import Fields, show

WORKCELL_KEYS = {"model", "frame", "meshes"}
MESH_KEYS = {"file", "pos", "quat", "scale", "name"}
MESH_EXAMPLE = "{file: fixture.stl, pos: [0.5, 0, 0], quat: [1, 0, 0, 0], scale: 0.001}"


def workcell_from_dict(data: Any, file: Path) -> WorkcellConfig:
    """Reads and validates the ``workcell:`` section (None: the plain default world).

    Args:
        data: The parsed section, or None.
        file: The scene file (relative paths, messages).

    Raises:
        SceneError: One line naming the scene file, the field and the fix.
    """
    if data is None:
        return WorkcellConfig()
    wf = Fields(file, "workcell", data, WORKCELL_KEYS, error=SceneError)
    if "model" not in wf.data and "meshes" not in wf.data:
        wf.fail(
            "model",
            "missing",
            "give the cell's MJCF file, relative to the scene file, or mesh fixtures "
            f"(meshes: [{MESH_EXAMPLE}])",
        )
    model = None
    if "model" in wf.data:
        name = wf.data["model"]
        if not isinstance(name, str) or not name.strip():
            wf.fail(
                "model",
                f"must be a file name, got {name!r}",
                "e.g. model: ../models/cells/pipe_cell.xml",
            )
        model = (file.parent / name).resolve()
        if not model.is_file():
            wf.fail("model", f"file {model} not found", "give the path relative to the scene")
    frame = wf.data.get("frame")
    if frame is not None and model is None:
        wf.fail("frame", "given without model", "give the cell's model, or drop frame")
    if frame is not None and (not isinstance(frame, str) or not frame.strip()):
        wf.fail(
            "frame",
            f"must be the name of a site or frame of the cell, got {frame!r}",
            "e.g. frame: robot_mount, or drop the key to attach at the world origin",
        )
    meshes = _meshes(wf, file)
    config = WorkcellConfig(model, frame, meshes)
    if model is not None:
        try:
            load_cell(config)
        except CellError as exc:
            wf.fail(exc.field, exc.problem, exc.fix)
    return config


def _meshes(wf: Fields, file: Path) -> tuple[MeshFixture, ...]:
    """The ``workcell.meshes`` entries, each checked (MuJoCo reads its file)."""
    entries = wf.data.get("meshes")
    if entries is None:
        return ()
    if not isinstance(entries, list) or not entries:
        wf.fail("meshes", f"must be a list of mesh entries, got {show(entries)}",
                f"e.g. meshes: [{MESH_EXAMPLE}]")  # fmt: skip
    out: list[MeshFixture] = []
    for i, entry in enumerate(entries):
        out.append(_mesh(Fields(file, f"workcell.meshes[{i}]", entry, MESH_KEYS,
                                error=SceneError, example=MESH_EXAMPLE), file))  # fmt: skip
    names = [m.name for m in out]
    for i, n in enumerate(names):
        if n in names[:i]:
            wf.fail(f"meshes[{i}].name", f"{n!r} is used by entry {names.index(n)} too",
                    "give each entry its own name:")  # fmt: skip
    return tuple(out)


def _mesh(mf: Fields, file: Path) -> MeshFixture:
    if "file" not in mf.data:
        mf.fail("file", "missing", "give the STL or OBJ file, relative to the scene file")
    name = mf.data["file"]
    if not isinstance(name, str) or not name.strip():
        mf.fail("file", f"must be a file name, got {show(name)}", "e.g. file: fixture.stl")
    path = (file.parent / name).resolve()
    if path.suffix.lower() not in MESH_SUFFIXES:
        mf.fail("file", f"{path}: not an STL or OBJ file", "give a .stl or .obj file")
    if not path.is_file():
        mf.fail("file", f"file {path} not found", "give the path relative to the scene")
    pos = mf.vector("pos", 3) if "pos" in mf.data else np.zeros(3)
    quat = mf.vector("quat", 4) if "quat" in mf.data else np.array([1.0, 0.0, 0.0, 0.0])
    norm = float(np.linalg.norm(quat))
    if norm < 1e-9:
        mf.fail("quat", f"{show(mf.data['quat'])} is not a rotation",
                "give a unit quaternion (w, x, y, z), e.g. [1, 0, 0, 0]")  # fmt: skip
    scale = np.ones(3)
    if "scale" in mf.data:
        v = mf.data["scale"]
        if isinstance(v, list):
            scale = mf.vector("scale", 3, positive=True)
        else:
            scale = np.full(3, mf.number("scale", positive=True, required=True))
    label = mf.data.get("name", path.stem)
    if not isinstance(label, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", label):
        mf.fail("name", f"must be a name of letters, digits, '_', '.', '-', got {show(label)}",
                "e.g. name: riser")  # fmt: skip
    fixture = MeshFixture(
        path,
        tuple(map(float, pos)),
        tuple(map(float, quat / norm)),
        tuple(map(float, scale)),
        label,
    )
    try:
        check_mesh(fixture)
    except CellError as exc:
        mf.fail(exc.field, exc.problem, exc.fix)
    return fixture
