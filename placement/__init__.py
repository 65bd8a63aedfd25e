"""Optimal robot base placement for 6-D path following, after Nektarios & Aspragathos (2010).

The library API (:mod:`placement.api`; its ``__all__`` is the one list of what this package
exports)::

    import placement

    scene = placement.load_scene("scenes/paper_puma560.yaml")
    result = placement.optimize(scene, seed=1)  # the search, then validation
    print(result.best.evaluation.ammvr, result.validation.passed)

Names are loaded on first use, so ``import placement.geometry.rotations`` does not load
MuJoCo. Importing the package sets no environment variable: the command line chooses the
OpenGL backend (:mod:`placement.sim.gl`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from placement.api import *  # noqa: F403 (the names of placement.api.__all__)


def __getattr__(name: str) -> Any:
    if name.startswith("__") and name != "__all__":
        raise AttributeError(f"module 'placement' has no attribute {name!r}")
    import placement.api as api

    if name == "__all__":
        return list(api.__all__)
    if name in api.__all__:
        return getattr(api, name)
    raise AttributeError(f"module 'placement' has no attribute {name!r}")


def __dir__() -> list[str]:
    import placement.api as api

    return sorted({*globals(), *api.__all__})
