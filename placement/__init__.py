"""Optimal robot base placement for 6-D path following, after Nektarios & Aspragathos (2010).

The library API (:mod:`placement.api`)::

    import placement

    scene = placement.load_scene("scenes/paper_puma560.yaml")
    result = placement.optimize(scene, seed=1)
    print(result.best.evaluation.ammvr, placement.validate(scene, result).passed)

Names are loaded on first use, so ``import placement.geometry.rotations`` does not load
MuJoCo. Importing the package sets no environment variable: the command line chooses the
OpenGL backend (:mod:`placement.sim.gl`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from placement.api import (
        Evaluation,
        OptimizationResult,
        Placed,
        ResultFile,
        Scene,
        ValidationReport,
        check_options,
        evaluate,
        load_result,
        load_scene,
        optimize,
        placed,
        render,
        save_result,
        validate,
    )
    from placement.errors import PlacementError, SceneError

__all__ = [
    "Evaluation",
    "OptimizationResult",
    "Placed",
    "PlacementError",
    "ResultFile",
    "Scene",
    "SceneError",
    "ValidationReport",
    "check_options",
    "evaluate",
    "load_result",
    "load_scene",
    "optimize",
    "placed",
    "render",
    "save_result",
    "validate",
]


def __getattr__(name: str) -> Any:
    if name in __all__:
        import importlib

        home = "placement.errors" if name.endswith("Error") else "placement.api"
        return getattr(importlib.import_module(home), name)
    raise AttributeError(f"module 'placement' has no attribute {name!r}")
