"""The ``placement`` command line: the parser and the one place errors become exit codes.

Each subcommand lives in its own module of :mod:`placement.cli` with a ``register(sub)``
that adds its parser. Every :class:`~placement.errors.PlacementError` (a user mistake)
becomes one line on stderr and exit code 2 here, and nowhere else; an infeasible
placement or a failed check is the subcommand's exit code 1; Ctrl-C exits 130. When the
reader of stdout goes away (``placement evaluate SCENE --json | head``), the command stops
quietly with exit code 141 (128 + SIGPIPE, as a shell reports a command killed by it): no
traceback, no "Exception ignored" message.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from placement.cli import batch, evaluate, optimize, paper, plot, render, validate, view
from placement.cli import map as map_  # not `map`: the builtin stays usable here
from placement.errors import PlacementError

SUBCOMMANDS = (evaluate, optimize, paper, render, plot, validate, batch, map_, view)
"""The subcommand modules, in the order ``placement --help`` lists them."""
BROKEN_PIPE = 141
"""Exit code when stdout's reader closed the pipe early (128 + SIGPIPE)."""


def build_parser() -> argparse.ArgumentParser:
    """The ``placement`` parser with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="placement",
        description="Optimal robot base placement for 6-D path following (AMMVR).",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for module in SUBCOMMANDS:
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Runs ``placement ARGS``; returns the exit code (0 ok, 1 infeasible/failed, 2 usage)."""
    args = build_parser().parse_args(argv)
    try:
        code = int(args.func(args))
        sys.stdout.flush()  # a closed pipe shows here, not at the interpreter's exit
        return code
    except BrokenPipeError:
        _stdout_to_devnull()
        return BROKEN_PIPE
    except PlacementError as exc:
        print(f"placement: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("placement: interrupted", file=sys.stderr)
        return 130


def _stdout_to_devnull() -> None:
    """Points stdout at /dev/null, so the interpreter's final flush of what is left in
    its buffer cannot fail again (the Python documentation's recipe for SIGPIPE)."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass  # stdout is not a file descriptor (tests capture it)
