"""The ``workcell:`` section of a scene file.

::

    workcell:
      model: ../models/cells/pipe_cell.xml   # relative to the scene file
      frame: robot_mount                     # optional: a site or frame of the cell

Without the section the robot stands in a plain world (sky, ground plane, lights). The
cell is parsed when the scene is read (:func:`placement.cell.workcell.load_cell`: MuJoCo
can load it, the frame is one of its sites or frames); a cell error is reported here as a
scene error naming ``workcell.model`` or ``workcell.frame``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from placement.cell.workcell import WorkcellConfig, load_cell
from placement.errors import CellError, SceneError
from placement.scene.fields import Fields

WORKCELL_KEYS = {"model", "frame"}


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
    if "model" not in wf.data:
        wf.fail("model", "missing", "give the cell's MJCF file, relative to the scene file")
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
    if frame is not None and (not isinstance(frame, str) or not frame.strip()):
        wf.fail(
            "frame",
            f"must be the name of a site or frame of the cell, got {frame!r}",
            "e.g. frame: robot_mount, or drop the key to attach at the world origin",
        )
    config = WorkcellConfig(model, frame)
    try:
        load_cell(config)
    except CellError as exc:
        wf.fail(exc.field, exc.problem, exc.fix)
    return config
