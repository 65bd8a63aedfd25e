"""Optimal robot base placement for 6-D path following, after Nektarios & Aspragathos (2010).

The public entry points: :func:`load_scene` and :func:`evaluate`.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

# MuJoCo picks its OpenGL backend at its first import: offscreen EGL unless the user chose.
os.environ.setdefault("MUJOCO_GL", "egl")

if TYPE_CHECKING:
    from placement.evaluation import Evaluation, evaluate
    from placement.scene import Scene, SceneError, load_scene

__all__ = ["Evaluation", "Scene", "SceneError", "evaluate", "load_scene"]

_HOME = {
    "Evaluation": "placement.evaluation",
    "evaluate": "placement.evaluation",
    "Scene": "placement.scene",
    "SceneError": "placement.scene",
    "load_scene": "placement.scene",
}


def __getattr__(name: str) -> Any:
    # Lazy, so that `import placement.rotations` does not load MuJoCo and every module.
    if name in _HOME:
        import importlib

        return getattr(importlib.import_module(_HOME[name]), name)
    raise AttributeError(f"module 'placement' has no attribute {name!r}")
