"""The library API: what a script needs without the command line.

::

    import placement

    scene = placement.load_scene("scenes/paper_puma560.yaml")
    result = placement.optimize(scene, seed=1)
    report = placement.validate(scene, result)
    placement.render(scene, result, "renders/paper.mp4", duration=2.0)

Each function takes a :class:`~placement.scene.scene.Scene` (or any
:class:`~placement.fitness.problem.Problem`) and, where it needs one, a placement: the
scene's own (None), an :class:`~placement.search.optimize.OptimizationResult` (its best),
an :class:`~placement.fitness.evaluation.Evaluation`, or a
:class:`~placement.fitness.trajectory.Placed`. Mistakes raise
:class:`~placement.errors.PlacementError` subclasses with one-line messages.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from placement.errors import ArgumentError, NoTrajectoryError, OptionError, ResultError
from placement.fitness.evaluation import Evaluation, evaluate
from placement.fitness.evaluators import EVALUATORS
from placement.fitness.problem import Problem
from placement.fitness.trajectory import Placed
from placement.geometry.pose import Pose
from placement.scene.digest import scene_digest
from placement.scene.result import ResultFile, load_result, save_result
from placement.scene.scene import Scene, load_scene
from placement.search import optimize as search
from placement.search.engine import GenerationStats
from placement.search.optimize import OptimizationResult, OptimizerConfig, with_options
from placement.sim.render import render_poster, render_video
from placement.sim.validate import (
    CellReport,
    ValidationReport,
    scene_placement,
    scene_placements,
    validate_cell,
)
from placement.sim.validate import validate as replay

__all__ = [
    "CellReport",
    "Evaluation",
    "OptimizationResult",
    "Placed",
    "ResultFile",
    "Scene",
    "ValidationReport",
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

PlacementLike = OptimizationResult | ResultFile | Evaluation | Placed | None
"""What the functions below accept as a placement (None: the scene's own; a
:class:`ResultFile` is what :func:`load_result` reads)."""


def _check_bound(scene: Problem, placement: PlacementLike) -> None:
    """A result belongs to the scene it was computed for (the problem digests agree)."""
    other = placement.scene if isinstance(placement, OptimizationResult) else None
    both = isinstance(scene, Scene) and isinstance(other, Scene) and other is not scene
    if both and scene_digest(other) != scene_digest(scene):
        raise ResultError(
            f"placement: the result of {other.file} is not one of {scene.file} (the "
            "problems differ); fix: give this scene's result"
        )


def check_options(scene: Problem, *, evaluator: str = "batched", **options: Any) -> OptimizerConfig:
    """The settings :func:`optimize` would run with: the scene's ``optimizer:`` section
    (defaults for a bare problem) with ``options`` applied.

    Raises:
        OptionError: A keyword option or the evaluator is wrong.
    """
    if evaluator not in EVALUATORS:
        raise OptionError("evaluator", f"unknown {evaluator!r}", f"use one of {list(EVALUATORS)}")
    base = scene.optimizer if isinstance(scene, Scene) else OptimizerConfig()
    return with_options(base, **options)


def optimize(
    scene: Problem,
    *,
    evaluator: str = "batched",
    progress: Callable[[GenerationStats], None] | None = None,
    **options: Any,
) -> OptimizationResult:
    """Searches the base placement with the highest AMMVR (Eq. 24).

    Args:
        scene: The scene; its ``optimizer:`` section gives the settings.
        evaluator: 'batched' or 'serial' (the reference).
        progress: Called once per generation with the search's statistics.
        **options: Overrides of the section's settings, by the names of
            :class:`~placement.search.optimize.OptimizerConfig` (``method``, ``mode``,
            ``population``, ``generations``, ``seed``, ``top`` ...); None keeps a setting.

    Returns:
        The result; nothing is written (the command line's ``optimize`` writes back).

    Raises:
        OptionError: A bad option.
    """
    config = check_options(scene, evaluator=evaluator, **options)
    return search.optimize(scene, config, evaluator=evaluator, progress=progress)


def placed(scene: Problem, placement: PlacementLike = None) -> Placed:
    """The ``(q_start, base, nodes)`` triple of a placement (see the module docstring).

    Raises:
        NoTrajectoryError: The placement is infeasible before any spline exists.
        ValueError: The scene has no placement of its own and none is given.
    """
    if placement is None:
        return scene_placement(scene)[0]
    if isinstance(placement, Placed):
        return placement
    if isinstance(placement, ResultFile):
        return placement.placements(scene)[0]  # refuses another scene's result (digest)
    _check_bound(scene, placement)
    ev = placement.best.evaluation if isinstance(placement, OptimizationResult) else placement
    if not isinstance(ev, Evaluation):
        raise TypeError(
            f"placement: expected an OptimizationResult, an Evaluation, a Placed or None, got "
            f"{type(placement).__name__}"
        )
    if len(ev.q_start) != scene.robot.n:
        raise ArgumentError(
            "placement", f"holds {len(ev.q_start)} joints, the scene's robot {scene.robot.n}",
            "give a placement of this scene",
        )  # fmt: skip
    if not ev.feasible or len(ev.nodes) < 2:
        raise NoTrajectoryError(f"{scene.file}: the placement is infeasible: {ev.reason}")
    return Placed(ev.q_start, Pose.from_quat(ev.base_pos, ev.base_quat), ev.nodes)


def placed_paths(scene: Problem, placement: PlacementLike = None) -> list[Placed]:
    """:func:`placed` for every path of the scene (one base), in path order.

    Raises:
        NoTrajectoryError: A path is infeasible before any spline exists.
        ValueError: As :func:`placed`.
    """
    if not scene.other_paths:
        return [placed(scene, placement)]
    if placement is None:
        return scene_placements(scene)[0]
    if isinstance(placement, Placed):
        raise TypeError("placement: a Placed holds one path; give an OptimizationResult or None")
    if isinstance(placement, ResultFile):
        return placement.placements(scene)
    _check_bound(scene, placement)
    ev = placement.best.evaluation if isinstance(placement, OptimizationResult) else placement
    if not isinstance(ev, Evaluation) or len(ev.per_path) != len(scene.paths):
        raise TypeError("placement: expected the evaluation of every path of this scene")
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    out = []
    for k, e in enumerate(ev.per_path, 1):
        if not e.feasible or len(e.nodes) < 2:
            raise NoTrajectoryError(f"{scene.file}: path {k} is infeasible: {e.reason}")
        out.append(Placed(e.q_start, base, e.nodes))
    return out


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
    """
    if scene.other_paths:
        return validate_cell(scene, placed_paths(scene, placement), **options)
    p = placed(scene, placement)
    return replay(scene, p.q_start, p.base, p.nodes, **options)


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
    """
    side = placed_paths if scene.other_paths else placed  # several paths: all, in order
    sides: list[Any] = [side(scene, placement)]
    if compare is not None:
        sides.insert(0, side(scene, compare))
    video = render_video(scene, sides, out_path, **options) if out_path is not None else None
    if poster is not None:
        keep = ("width", "height", "camera", "captions")
        render_poster(scene, sides, poster, **{k: v for k, v in options.items() if k in keep})
    return video
