"""The ``placement`` command line, one module per subcommand; :func:`main` runs it."""

from __future__ import annotations

from placement.cli.main import main

__all__ = ["main"]
