"""The cli layer: the ``placement`` command line, one module per subcommand; :func:`main` runs it.

Holds one module per subcommand (each with ``register(sub)``), the shared readers of the
command line (:mod:`~placement.cli.sources`), the progress display
(:mod:`~placement.cli.progress`) and :mod:`~placement.cli.main`, the one place a
:class:`~placement.errors.PlacementError` becomes one line on stderr and exit code 2 (and
where library argument names become flags).

May import: every layer (the top one).
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

from placement.sim.gl import choose_backend

# Before MuJoCo's first import (placement.cli.main imports it): MUJOCO_GL=egl on Linux when
# unset, so that the command renders offscreen; a MUJOCO_GL the user set is kept.
choose_backend()

__all__ = ["main"]


def main(argv: Sequence[str] | None = None) -> int:
    """Runs ``placement ARGS`` (:func:`placement.cli.main.main`); a Ctrl-C while the
    package is still importing is one line and exit 130 too, not a traceback."""
    try:
        from placement.cli.main import main as run
    except KeyboardInterrupt:
        print("placement: interrupted", file=sys.stderr)
        return 130
    return run(argv)
