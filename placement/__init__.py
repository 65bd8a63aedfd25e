"""Optimal robot base placement for 6-D path following, after Nektarios & Aspragathos (2010).

The public entry points: :func:`load_scene` and :func:`evaluate`.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

# MuJoCo picks its OpenGL backend at its first import: offscreen EGL unless the user chose.
os.environ.setdefault("MUJOCO_GL", "egl")

if TYPE_CHECKING:
    from placement.fitness.evaluation import Evaluation, evaluate
    from placement.scene.scene import Scene, SceneError, load_scene

__all__ = ["Evaluation", "Scene", "SceneError", "evaluate", "load_scene"]

_HOME = {
    "Evaluation": "placement.fitness.evaluation",
    "evaluate": "placement.fitness.evaluation",
    "Scene": "placement.scene.scene",
    "SceneError": "placement.scene.scene",
    "load_scene": "placement.scene.scene",
}


def __getattr__(name: str) -> Any:
    # Lazy, so that `import placement.geometry.rotations` does not load MuJoCo and every module.
    if name in _HOME:
        import importlib

        return getattr(importlib.import_module(_HOME[name]), name)
    raise AttributeError(f"module 'placement' has no attribute {name!r}")
