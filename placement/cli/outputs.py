"""Where ``placement optimize`` writes by default, and its output checks worded for flags.

The result file follows the written scene: ``results/<output stem>.json`` (``--output
b.yaml`` writes ``results/b.json``), so two runs of one scene written to two files keep
two results. The checks are :func:`placement.scene.writeback.check_write_back`'s, with
their roles named by the flags that set them.
"""

from __future__ import annotations

from pathlib import Path

from placement.errors import OutputError
from placement.scene.scene import Scene
from placement.scene.writeback import check_write_back

__all__ = ["RESULTS", "check_optimize_outputs", "default_result"]

RESULTS = Path("results")
"""The folder of the default result files (relative to the working folder)."""

_FLAGS = {"output": "--output", "result": "--result"}


def default_result(out: str | Path) -> Path:
    """The default result file of a run that writes the scene ``out``:
    ``results/<out stem>.json``."""
    return RESULTS / f"{Path(out).stem}.json"


def check_optimize_outputs(scene: Scene, out: Path, result: Path, *, force: bool) -> None:
    """:func:`check_write_back`, its messages naming ``--output``, ``--result`` and
    ``--force``.

    Raises:
        OutputError: One line naming the flag, the path and the fix.
    """
    try:
        check_write_back(scene, out, result, force=force)
    except OutputError as exc:
        text = str(exc)
        for role, flag in _FLAGS.items():
            if text.startswith(f"{role}: "):
                text = flag + text[len(role) :]
        text = text.replace("give the output another", "give --output another").replace(
            "give the result another", "give --result another"
        )
        raise OutputError(text.replace("pass force=True", "pass --force")) from None
