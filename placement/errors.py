"""The exceptions of the package: one base, :class:`PlacementError`, and its kinds.

Every error a user can cause (a wrong scene, model, option, result file, output path or
command line) is a :class:`PlacementError` whose message is one line
``<file or flag>: <field>: <what is wrong>; fix: <what to do>``. The command line maps the
whole family to that line on stderr and exit code 2 in one place
(:func:`placement.cli.main.main`); a library user catches :class:`PlacementError`.

The kinds that existed as ``ValueError`` subclasses stay ``ValueError`` too, so that code
catching ``ValueError`` keeps working.

This module is a leaf: it imports nothing from the package.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    "ArgumentError",
    "BatchError",
    "CellError",
    "InfeasibleError",
    "NoPlacementError",
    "NoTrajectoryError",
    "OptionError",
    "OutputError",
    "PlacementError",
    "RenderError",
    "ResultError",
    "RobotModelError",
    "SceneError",
    "UsageError",
    "one_line",
]


def one_line(exc: BaseException | str) -> str:
    """The whole text of an error (or a string) on one line, for a one-line message.

    Each line is stripped, blank lines are dropped, and the rest are joined with ``" | "``,
    so that MuJoCo's multi-line messages keep their context::

        "XML Error: Schema violation: unrecognized element\nElement 'bodyy', line 3\n"
        -> "XML Error: Schema violation: unrecognized element | Element 'bodyy', line 3"

    An exception without text gives its type name (``"KeyError"``).
    """
    text = exc if isinstance(exc, str) else str(exc)
    lines = [line.strip() for line in text.splitlines()]
    joined = " | ".join(line for line in lines if line)
    if not joined and not isinstance(exc, str):
        return type(exc).__name__
    return joined


class PlacementError(Exception):
    """Base of every error of the package; the message is one line with the fix."""


class SceneError(PlacementError, ValueError):
    """A scene file is wrong; the message names the file, the dotted field and the fix."""


class NoPlacementError(SceneError):
    """A problem has no placement (no ``base:``) where one is needed: the one message
    (:meth:`placement.fitness.problem.Problem.require_placement`)."""


class RobotModelError(PlacementError, ValueError):
    """A robot model lacks what the tool needs (a site, a body, joint ranges...)."""


class CellError(PlacementError, ValueError):
    """A workcell (its MJCF, its mount frame, or the robot assembled into it) is wrong.

    Raised by the cell layer, which knows no scene file: the message names the cell file
    and the problem; the scene layer names the scene field (``workcell.<field>``).

    Attributes:
        field: What is wrong: ``model`` (the cell MJCF) or ``frame`` (the mount).
        problem: What is wrong (names the cell file).
        fix: What to do.
    """

    def __init__(self, field: str, problem: str, fix: str) -> None:
        super().__init__(f"{problem}; fix: {fix}")
        self.field, self.problem, self.fix = field, problem, fix

    def __reduce__(self):  # picklable across worker processes
        return (type(self), (self.field, self.problem, self.fix))


class OptionError(PlacementError, ValueError):
    """An optimizer option (scene ``optimizer:`` section or a command-line flag) is wrong.

    Attributes:
        option: The option's name (``population``), for the flag or the scene key.
        problem: What is wrong.
        fix: What to do.
    """

    def __init__(self, option: str, problem: str, fix: str) -> None:
        super().__init__(f"{option}: {problem}; fix: {fix}")
        self.option, self.problem, self.fix = option, problem, fix

    def __reduce__(self):  # picklable across worker processes (three arguments, not one)
        return (type(self), (self.option, self.problem, self.fix))


class ArgumentError(PlacementError, ValueError, TypeError):
    """A library function got a bad argument; the message names the argument and the fix.

    Also a ``ValueError`` and a ``TypeError``, so that code catching either keeps working.
    """

    def __init__(self, argument: str, problem: str | None = None, fix: str | None = None) -> None:
        # One argument: a message already worded "argument: problem; fix: ...".
        text = argument if problem is None else f"{argument}: {problem}; fix: {fix}"
        super().__init__(text)
        self.argument, self.problem, self.fix = argument, problem, fix

    def __reduce__(self):  # picklable across worker processes
        return (type(self), (self.argument, self.problem, self.fix))


class ResultError(PlacementError, ValueError):
    """A result file cannot be read or is not one `placement optimize` wrote."""


class RenderError(PlacementError, ValueError):
    """Rendering cannot run (no OpenGL context, bad video options)."""


class NoTrajectoryError(PlacementError, ValueError):
    """A scene's placement gives no trajectory to replay (infeasible before the spline)."""


class BatchError(PlacementError, ValueError):
    """A batch run is set up wrongly (no scene, bad seeds, unknown scheduler)."""


class OutputError(PlacementError, OSError):
    """An output file or folder cannot be written."""


class UsageError(PlacementError):
    """A command-line argument is wrong."""


class InfeasibleError(PlacementError):
    """A candidate fails a check of the approximation (Eq. 14-16, reach, deviation).

    Internal control flow of :mod:`placement.fitness.approximation`: it never escapes
    :func:`~placement.fitness.approximation.approximate`, which turns it into an
    :class:`~placement.fitness.approximation.Infeasibility` verdict.

    Attributes:
        failure: The :class:`~placement.fitness.approximation.Infeasibility` verdict.
    """

    def __init__(self, failure: Any) -> None:
        super().__init__(failure.message)
        self.failure = failure
