"""The ``placement`` command line, one module per subcommand; :func:`main` runs it."""

from __future__ import annotations

from placement.sim.gl import choose_backend

# Before MuJoCo's first import (placement.cli.main imports it): MUJOCO_GL=egl on Linux when
# unset, so that the command renders offscreen; a MUJOCO_GL the user set is kept.
choose_backend()

from placement.cli.main import main  # noqa: E402

__all__ = ["main"]
