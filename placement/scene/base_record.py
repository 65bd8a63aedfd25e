"""What a scene file records of its bases: the ``base:`` section's stored AMMVR and method,
and the ``history:`` of earlier ``base:`` sections that ``placement optimize`` moved there.

The one reader of those fields for the layers above (the placement map marks them), so
that no layer above the scene reads the YAML. The scene loader
(:func:`placement.scene.scene.scene_from_dict`) has already checked the ``base:`` section
and that ``history:`` is a list; an entry of the history without a numeric ``ammvr`` or a
pose was not written by ``placement optimize`` and is skipped.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from placement.checks import is_real
from placement.scene.scene import Scene

__all__ = ["BaseRecord", "base_record", "last_optimum"]


@dataclass(frozen=True)
class BaseRecord:
    """A base as a scene file records it.

    Attributes:
        pos: Base position [m], or None (a ``q_start``-only base).
        quat: Base orientation (w, x, y, z), or None.
        ammvr: The AMMVR ``placement optimize`` stored with it, or None (written by hand).
        method: The search method stored with it, or None.
    """

    pos: np.ndarray | None
    quat: np.ndarray | None
    ammvr: float | None
    method: str | None


def _record(data: Any) -> BaseRecord | None:
    if not isinstance(data, dict):
        return None
    try:
        pos = None if data.get("pos") is None else np.asarray(data["pos"], dtype=float)
        quat = None if data.get("quat") is None else np.asarray(data["quat"], dtype=float)
    except (TypeError, ValueError):
        return None
    if (pos is not None and pos.shape != (3,)) or (quat is not None and quat.shape != (4,)):
        return None
    ammvr = float(data["ammvr"]) if is_real(data.get("ammvr")) else None
    method = data.get("method") if isinstance(data.get("method"), str) else None
    return BaseRecord(pos, quat, ammvr, method)


def base_record(scene: Scene) -> BaseRecord | None:
    """The scene's ``base:`` section as recorded, or None without one (or for a bare
    :class:`~placement.fitness.problem.Problem`)."""
    return _record((getattr(scene, "raw", None) or {}).get("base"))


def last_optimum(scene: Scene) -> BaseRecord | None:
    """The newest ``history:`` entry written by ``placement optimize`` (a pose and a
    numeric AMMVR), or None."""
    history = (getattr(scene, "raw", None) or {}).get("history") or []
    for entry in reversed(history):
        record = _record(entry.get("base") if isinstance(entry, dict) else None)
        posed = record is not None and record.pos is not None and record.quat is not None
        if posed and record.ammvr is not None:
            return record
    return None
