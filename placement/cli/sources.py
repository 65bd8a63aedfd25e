"""Reading the placement a command shows: a result file or a scene's own placement.

``placement render``, ``plot`` and ``validate`` take RESULT.json or SCENE.yaml; this module
turns either into a :class:`Source` (the scene file, q_s, the base pose, the nodes).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from placement.errors import ResultError, UsageError

SCENE_SUFFIXES = (".yaml", ".yml")


@dataclass
class Source:
    """A placement to render or plot, read from a result file or a scene file."""

    label: str
    scene_file: Path
    q_start: np.ndarray
    base_pos: np.ndarray
    base_quat: np.ndarray
    nodes: list[dict[str, Any]] | None
    ammvr: float
    result: dict[str, Any] | None
    file: Path


def refuse_input_clashes(outputs: dict[str, str | Path], main: Source, scene: Any) -> None:
    """Refuses an output of a command over its source or any file the scene reads
    (:func:`placement.scene.inputs.scene_inputs`: models, meshes, pose files ...).

    Args:
        outputs: The files the command writes, by flag (``-o``).
        main: The source read (a result or the scene).
        scene: Its scene.

    Raises:
        OutputError: ``<flag>: <path> is also <role> (<path>)``, with the fix.
    """
    from placement.files import refuse_clashes
    from placement.scene.inputs import scene_inputs

    refuse_clashes(outputs, {"the source": main.file, **scene_inputs(scene)})


def warn(message: str) -> None:
    """One warning line on stderr."""
    print(f"placement: warning: {message}", file=sys.stderr)


def load_source(path_text: str, role: str, *, force: bool = False) -> tuple[Source, Any]:
    """Reads RESULT or SCENE; returns the source and the loaded scene.

    A result's scene is found relative to the result file, then by its absolute path
    (:func:`placement.scene.result.result_scene_file`). When the scene's problem changed
    since the result was written (its digest differs), the result is refused with one
    line naming the fix, unless ``force`` (then a warning); a result without a digest (an
    older file) loads with a warning.

    Raises:
        PlacementError: One line naming the file, the field and the fix.
    """
    from placement.fitness.evaluation import evaluate
    from placement.scene.digest import scene_digest
    from placement.scene.result import load_result, result_scene_file, staleness
    from placement.scene.scene import load_scene

    path = Path(path_text)
    if path.suffix.lower() in SCENE_SUFFIXES:
        scene = load_scene(path)
        scene.require_placement(role)
        ev = evaluate(scene, dense=False)
        if not ev.feasible:
            raise UsageError(f"{path}: base: the scene's placement is infeasible ({ev.reason})")
        src = Source(
            f"{scene.name}",
            path,
            ev.q_start,
            ev.base_pos,
            ev.base_quat,
            [n.to_dict() for n in ev.nodes],
            ev.ammvr,
            None,
            path,
        )
        return src, scene
    if path.suffix.lower() != ".json":
        raise UsageError(
            f"{path}: neither a result (.json) nor a scene (.yaml); "
            "fix: give the file `placement optimize` wrote, or a scene"
        )
    result = load_result(path)
    if not result.get("feasible"):
        raise UsageError(
            f"{path}: feasible: false, no placement to {role}; "
            "fix: re-run `placement optimize` with a larger budget"
        )
    scene_file = result_scene_file(path, result)
    scene = load_scene(scene_file)
    stale = staleness(path, result, scene_digest(scene))
    if stale is not None:
        kind, message = stale
        if kind == "changed" and not force:
            raise ResultError(message)
        warn(message if kind == "unknown" else f"--force: {message.split('; fix:')[0]}")
    q = result.start(scene.robot.n)  # the fields are read by scene.result alone
    pos, quat = result.base_pos_quat()
    nodes = result.get("nodes")
    if not isinstance(nodes, list):
        raise UsageError(f"{path}: nodes: must be a list; fix: re-run `placement optimize`")
    src = Source(
        "optimum",
        scene_file,
        q,
        pos,
        quat,
        nodes,
        float(result.get("ammvr") or 0.0),
        result,
        path,
    )
    return src, scene


def initial_source(main: Source, scene: Any) -> Source:
    """The best of generation 0 of a result, re-evaluated for its nodes."""
    from placement.fitness.evaluation import evaluate_at
    from placement.geometry.pose import Pose

    if main.result is None:
        raise UsageError(
            f"{main.file}: --compare initial needs a result file (its initial_best); "
            "fix: give the result JSON, or --compare OTHER.json"
        )
    init = main.result.get("initial_best")
    if not isinstance(init, dict) or init.get("q_start") is None or init.get("base") is None:
        raise UsageError(f"{main.file}: initial_best: missing; fix: re-run `placement optimize`")
    try:
        q = np.asarray(init["q_start"], dtype=float)
        pos = np.asarray(init["base"]["pos"], dtype=float)
        quat = np.asarray(init["base"]["quat"], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise UsageError(f"{main.file}: initial_best: malformed; fix: re-run optimize") from None
    quat = quat / np.linalg.norm(quat)
    ev = evaluate_at(scene, q, Pose.from_quat(pos, quat), dense=False)
    if not ev.feasible:
        raise UsageError(
            f"{main.file}: initial_best: infeasible (AMMVR 0: {ev.reason}), nothing to show; "
            "fix: compare with another result (--compare OTHER.json)"
        )
    return Source(
        "initial best",
        main.scene_file,
        q,
        pos,
        quat,
        [n.to_dict() for n in ev.nodes],
        ev.ammvr,
        None,
        main.file,
    )


def source_placements(source: Source, scene: Any) -> list[Any]:
    """The placement of every path of ``source`` (one for a single path), as ``Placed``:
    a result file's (:meth:`placement.scene.result.ResultFile.placements`: ``q_start``,
    ``nodes``, ``paths:`` for several paths), or the scene's own placement
    (:func:`placement.sim.validate.scene_placements`; its note is dropped).

    Raises:
        ResultError: A result that does not hold what its scene needs, named.
        NoTrajectoryError: The scene's own placement has no trajectory.
    """
    from placement.sim.validate import scene_placements

    if source.result is None:
        return scene_placements(scene)[0]
    return source.result.placements(scene, check=False)  # load_source checked the digest
