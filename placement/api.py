"""The library API: what a script needs without the command line.

::

    import placement

    scene = placement.load_scene("scenes/paper_puma560.yaml")
    result = placement.optimize(scene, seed=1)   # searched, then validated
    print(result.best.evaluation.ammvr, result.validation.summary())
    report = placement.validate(scene, result)
    placement.render(scene, result, "renders/paper.mp4", duration=2.0)

:func:`optimize` is the command line's workflow (:func:`placement.workflow.solve.solve`):
the search, then validation of the best placement, then the best passing placement of
another basin when the best fails; ``result.validation`` holds the verdict (and, when
nothing passes, a diagnosis of what to change).

Each function takes a :class:`~placement.scene.scene.Scene` (or any
:class:`~placement.fitness.problem.Problem`) and, where it needs one, a placement: the
scene's own (None), an :class:`~placement.search.result.OptimizationResult` (its best),
an :class:`~placement.fitness.evaluation.Evaluation`, or a
:class:`~placement.fitness.trajectory.Placed`. Mistakes raise
:class:`~placement.errors.PlacementError` subclasses with one-line messages.
"""

from __future__ import annotations

import inspect
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from placement.checks import keywords
from placement.errors import ArgumentError, OptionError, PlacementError, ResultError, SceneError
from placement.fitness import evaluation as _evaluation
from placement.fitness.evaluation import Evaluation
from placement.fitness.evaluators import EVALUATORS
from placement.fitness.problem import Problem
from placement.fitness.time_optimal import resolve
from placement.fitness.trajectory import Placed
from placement.scene import scene as _scene
from placement.scene.digest import scene_digest
from placement.scene.joint_margin import true_limits
from placement.scene.result import ResultFile, load_result, save_result
from placement.scene.scene import Scene
from placement.search.config import OptimizerConfig, with_options
from placement.search.engine import GenerationStats
from placement.search.result import OptimizationResult
from placement.sim import render as _render
from placement.sim.render import render_poster, render_video
from placement.sim.validate import (
    CellReport,
    ValidationReport,
    scene_placement,
    scene_placements,
    validate_cell,
)
from placement.sim.validate import validate as validate_path
from placement.workflow.solve import Verdict, placed_of, placed_paths_of, solve

__all__ = [
    "ArgumentError",
    "CellReport",
    "Evaluation",
    "OptimizationResult",
    "Placed",
    "PlacementError",
    "ResultFile",
    "Scene",
    "SceneError",
    "ValidationReport",
    "Verdict",
    "check_options",
    "evaluate",
    "load_result",
    "load_scene",
    "optimize",
    "placed",
    "placed_paths",
    "render",
    "save_result",
    "validate",
]
"""The public API, the one list: ``placement`` exports exactly these names (lazily)."""

PlacementLike = OptimizationResult | ResultFile | Evaluation | Placed | None
"""What the functions below accept as a placement (None: the scene's own; a
:class:`ResultFile` is what :func:`load_result` reads)."""


def _check_bound(scene: Problem, placement: Any) -> None:
    """A result belongs to the scene it was computed for (the problem digests agree);
    a loaded result file checks its stored digest (:meth:`ResultFile.check_scene`)."""
    if isinstance(placement, ResultFile):
        placement.check_scene(scene)
        return
    other = placement.scene if isinstance(placement, OptimizationResult) else None
    both = isinstance(scene, Scene) and isinstance(other, Scene) and other is not scene
    if both and scene_digest(other) != scene_digest(scene):
        raise ResultError(
            f"placement: the result of {other.file} is not one of {scene.file} (the "
            "problems differ); fix: give this scene's result"
        )


# --- argument checks: each function below calls one of these first ------------------------
# Every mistake is an ArgumentError naming the argument, raised before any work starts.


def _check_scene(scene: Any) -> None:
    if not isinstance(scene, Problem):
        raise ArgumentError(
            "scene",
            f"expected a Scene, got {type(scene).__name__}",
            "give placement.load_scene(FILE)",
        )


def _check_placement(scene: Problem, placement: Any, name: str = "placement") -> None:
    """``placement`` is one of :data:`PlacementLike` and, for a scene of several paths,
    holds every path (a :class:`Placed` holds one)."""
    if placement is not None and not isinstance(
        placement, (OptimizationResult, ResultFile, Evaluation, Placed)
    ):
        raise ArgumentError(
            name,
            "expected an OptimizationResult, a ResultFile, an Evaluation, a Placed or None, "
            f"got {type(placement).__name__}",
            "give the result of placement.optimize or placement.load_result, an Evaluation, "
            "placement.placed(...) or None (the scene's own)",
        )
    if placement is not None and not isinstance(placement, Placed):
        _check_bound(scene, placement)
    if isinstance(placement, ResultFile):
        return  # its placements() checks the paths it holds
    if scene.other_paths and placement is not None:
        if isinstance(placement, Placed):
            raise ArgumentError(
                name,
                f"a Placed holds one path, the scene has {len(scene.paths)}",
                "give an OptimizationResult, an Evaluation of every path, or None",
            )
        ev = placement.best.evaluation if isinstance(placement, OptimizationResult) else placement
        if len(ev.per_path) != len(scene.paths):
            raise ArgumentError(
                name,
                f"evaluates {len(ev.per_path)} path(s), the scene has {len(scene.paths)}",
                "give the evaluation of every path of this scene",
            )


def _keyword_options(*functions: Callable[..., Any]) -> set[str]:
    """The keyword-only parameters of ``functions``: the options they take."""
    return {
        name
        for f in functions
        for name, p in inspect.signature(f).parameters.items()
        if p.kind is inspect.Parameter.KEYWORD_ONLY
    }


def _check_q_start(scene: Problem, q_start: Any) -> None:
    if q_start is None:
        return
    try:
        q = np.asarray(q_start, dtype=float)
    except (TypeError, ValueError):
        q = np.full(0, np.nan)
    if q.shape != (scene.robot.n,) or not np.all(np.isfinite(q)):
        raise ArgumentError(
            "q_start",
            f"expected {scene.robot.n} finite joint values [rad], got {q_start!r}",
            f"give a sequence of {scene.robot.n} numbers, or None for the scene's placement",
        )


def _check_progress(progress: Any) -> None:
    if progress is not None and not callable(progress):
        raise ArgumentError(
            "progress",
            f"must be callable or None, got {type(progress).__name__}",
            "give a function of one GenerationStats",
        )


def _check_render(
    scene: Any,
    placement: Any,
    out_path: Any,
    compare: Any,
    poster: Any,
    options: dict[str, Any],
) -> None:
    """The arguments of :func:`render`, all checked before any model is built."""
    _check_scene(scene)
    _check_placement(scene, placement)
    _check_placement(scene, compare, "compare")
    if out_path is None and poster is None:
        raise ArgumentError(
            "out_path", "None and no poster: nothing to render", "give out_path or poster"
        )
    if out_path is not None:
        _render.check_output("out_path", out_path, ".mp4")
        _render.check_options(function="render", **options)
    else:  # a poster only: a video option would be dropped silently
        poster_only = set(_render.POSTER_OPTIONS) - {"at"}
        for name in options:
            if name in _render.VIDEO_OPTIONS and name not in poster_only:
                raise ArgumentError(
                    name, "applies to the video only (out_path is None)", "give out_path or drop it"
                )
        keywords("render", options, poster_only)
        _render.check_options(video=False, function="render", **options)
    if poster is not None:
        _render.check_output("poster", poster, ".png")


def load_scene(path: str | os.PathLike[str]) -> Scene:
    """Loads and validates a scene file (:func:`placement.scene.scene.load_scene`).

    Raises:
        ArgumentError: ``path`` is not a file name.
        SceneError: One line naming the file, the field and the fix.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise ArgumentError(
            "path", f"must be a file name, got {type(path).__name__}", "give the scene's YAML file"
        )
    return _scene.load_scene(path)


def check_options(scene: Problem, *, evaluator: str = "batched", **options: Any) -> OptimizerConfig:
    """The settings :func:`optimize` would run with: the scene's ``optimizer:`` section
    (defaults for a bare problem) with ``options`` applied.

    Raises:
        OptionError: A keyword option or the evaluator is wrong.
    """
    _check_scene(scene)
    if evaluator not in EVALUATORS:
        raise OptionError("evaluator", f"unknown {evaluator!r}", f"use one of {list(EVALUATORS)}")
    base = scene.optimizer if isinstance(scene, Scene) else OptimizerConfig()
    return with_options(base, **options)


def optimize(
    scene: Problem,
    *,
    evaluator: str = "batched",
    progress: Callable[[GenerationStats], None] | None = None,
    validate: bool = True,
    **options: Any,
) -> OptimizationResult:
    """Searches the base placement with the highest AMMVR (Eq. 24) that passes validation.

    The search, then :func:`validate` of its best placement, then the best placement of
    another basin that passes when the best fails (:func:`placement.workflow.solve.solve`,
    the workflow of ``placement optimize`` and of each batch job).

    Args:
        scene: The scene; its ``optimizer:`` section gives the settings.
        evaluator: 'batched' or 'serial' (the reference).
        progress: Called once per generation with the search's statistics.
        validate: False: the search's result only (``result.validation`` None).
        **options: Overrides of the section's settings, by the names of
            :class:`~placement.search.config.OptimizerConfig` (``method``, ``mode``,
            ``population``, ``generations``, ``seed``, ``top`` ...); None keeps a setting.

    Returns:
        The result, ``result.best`` the placement chosen; ``result.validation`` the
        :class:`~placement.workflow.solve.Verdict` (``.passed``; when False, ``.diagnosis``
        says what to change), None when nothing feasible was found. Nothing is written
        (the command line's ``optimize`` writes back).

    Raises:
        OptionError: A bad option.
        ArgumentError: A bad scene or progress callback.
    """
    _check_scene(scene)
    _check_progress(progress)
    config = check_options(scene, evaluator=evaluator, **options)
    return solve(scene, config, evaluator=evaluator, progress=progress, validate=validate)


def evaluate(
    scene: Problem,
    q_start: Any = None,
    *,
    kinematics: Any = None,
    dense: bool = True,
    checker: Any = None,
) -> Evaluation:
    """Evaluates the scene's placement, or the free-base placement of ``q_start``
    (:func:`placement.fitness.evaluation.evaluate`): the AMMVR (Eq. 23) under the checks
    of Eq. 25.

    Args:
        scene: The scene.
        q_start: Start configuration q_s [rad] (n,); None: the scene's placement.
        kinematics: Kinematics to use (default: the MuJoCo reference).
        dense: Also sample the spline densely (max deviations, dense MVR).
        checker: A collision checker to reuse.

    Raises:
        ArgumentError: A bad scene or ``q_start``.
    """
    _check_scene(scene)
    _check_q_start(scene, q_start)
    return _evaluation.evaluate(scene, q_start, kinematics=kinematics, dense=dense, checker=checker)


def placed(scene: Problem, placement: PlacementLike = None) -> Placed:
    """The ``(q_start, base, nodes)`` triple of a placement (see the module docstring).

    Raises:
        NoTrajectoryError: The placement is infeasible before any spline exists.
        ValueError: The scene has no placement of its own and none is given.
        ArgumentError: ``scene`` or ``placement`` is of a wrong type.
    """
    _check_scene(scene)
    _check_placement(scene, placement)
    if placement is None:
        return scene_placement(scene)[0]
    if isinstance(placement, Placed):
        return placement
    if isinstance(placement, ResultFile):
        return placement.placements(scene, check=False)[0]  # checked by _check_placement
    ev = placement.best.evaluation if isinstance(placement, OptimizationResult) else placement
    if len(ev.q_start) != scene.robot.n:
        raise ArgumentError(
            "placement", f"holds {len(ev.q_start)} joints, the scene's robot {scene.robot.n}",
            "give a placement of this scene",
        )  # fmt: skip
    if not isinstance(ev, Evaluation):
        raise ArgumentError(  # unreachable after _check_placement; kept as the invariant
            "placement", f"got {type(placement).__name__}", "give an OptimizationResult"
        )
    return placed_of(scene, ev)


def placed_paths(scene: Problem, placement: PlacementLike = None) -> list[Placed]:
    """:func:`placed` for every path of the scene (one base), in path order.

    Raises:
        NoTrajectoryError: A path is infeasible before any spline exists.
        ValueError: As :func:`placed`.
        ArgumentError: As :func:`placed`; also a :class:`Placed` for several paths.
    """
    _check_scene(scene)
    _check_placement(scene, placement)
    if not scene.other_paths:
        return [placed(scene, placement)]
    if placement is None:
        return scene_placements(scene)[0]
    if isinstance(placement, Placed):
        raise ArgumentError(  # unreachable after _check_placement; kept as the invariant
            "placement", "a Placed holds one path", "give an OptimizationResult or None"
        )
    if isinstance(placement, ResultFile):
        return placement.placements(scene, check=False)  # checked by _check_placement
    ev = placement.best.evaluation if isinstance(placement, OptimizationResult) else placement
    if not isinstance(ev, Evaluation) or len(ev.per_path) != len(scene.paths):
        raise ArgumentError(  # unreachable after _check_placement; kept as the invariant
            "placement", "not the evaluation of every path", "give an OptimizationResult"
        )
    return placed_paths_of(scene, ev)


def validate(
    scene: Problem, placement: PlacementLike = None, **options: Any
) -> ValidationReport | CellReport:
    """Replays a placement's spline in MuJoCo and checks it (deviation, joint limits,
    speeds and accelerations, collisions, torques, closed-loop tracking).

    Args:
        scene: The scene.
        placement: The placement (default: the scene's own).
        **options: ``dt`` [s] and ``tracking_tolerance`` of
            :func:`placement.sim.validate.validate`.

    Returns:
        The report; ``report.passed`` says whether every check passed. A scene with
        several paths gives a :class:`~placement.sim.validate.CellReport` (each path, and
        the joint moves between them).

    Raises:
        ArgumentError: A bad scene, placement or unknown option.
    """
    _check_scene(scene)
    _check_placement(scene, placement)
    keywords("validate", options, _keyword_options(validate_path, validate_cell))
    scene = true_limits(scene)  # a joint margin narrows the search, not the replay
    if scene.other_paths:
        sides = placed_paths(scene, placement)
        return validate_cell(resolve(scene, sides), sides, **options)
    p = placed(scene, placement)
    return validate_path(resolve(scene, p), p.q_start, p.base, p.nodes, **options)


def render(
    scene: Problem,
    placement: PlacementLike = None,
    out_path: str | Path | None = None,
    *,
    compare: PlacementLike = None,
    poster: str | Path | None = None,
    **options: Any,
) -> Path | None:
    """Renders a placement's trajectory offscreen to an MP4 (and a PNG poster).

    Args:
        scene: The scene.
        placement: The placement (default: the scene's own).
        out_path: The ``.mp4`` file; None writes only the poster.
        compare: Another placement shown on the left, side by side.
        poster: Also write a PNG of mid-trajectory here.
        **options: ``width``, ``height``, ``fps``, ``duration``, ``camera``, ``captions``,
            ``quality`` of :func:`placement.sim.render.render_video`.

    Returns:
        The video file, or None without one.

    Raises:
        ArgumentError: A bad argument or option (checked before anything is rendered);
            with ``poster`` only, a video-only option.
    """
    _check_render(scene, placement, out_path, compare, poster, options)
    side = placed_paths if scene.other_paths else placed  # several paths: all, in order
    sides: list[Any] = [side(scene, placement)]
    if compare is not None:
        sides.insert(0, side(scene, compare))
    scene = resolve(scene, sides[-1])  # a time_optimal law: timed by the main placement
    video = render_video(scene, sides, out_path, **options) if out_path is not None else None
    if poster is not None:
        keep = ("width", "height", "camera", "captions", "quality")
        render_poster(scene, sides, poster, **{k: v for k, v in options.items() if k in keep})
    return video
