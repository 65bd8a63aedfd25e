"""Result files: what `placement optimize` writes and the renderer and plots read.

JSON, angles in rad, lengths in m. Fields::

    scene            path of the scene file, relative to the result file's folder (so the
                     pair can be moved or read from any working folder together)
    scene_absolute   the same scene as an absolute path: the fallback when only the result
                     file moved
    scene_digest     :func:`placement.scene.digest.scene_digest` of that scene when the
                     result was written: a reader refuses the result when the scene's
                     problem (path, robot, tolerances, ... : all but base: and history:)
                     changed since
    scene_name       the scene's name
    method           'multistart' | 'ga' | 'de'
    seed             int
    mode             'free' | 'floor'
    evaluator        'serial' | 'batched'
    feasible         bool
    ammvr            float
    q_start          [n]
    base             {pos: [3], quat: [4] (w, x, y, z)}
    branch           IK branch name or null
    axis_offset      (free tool axes) per path, the knot values [rad] of the rotation
                     about its tool z axis (one: a constant)
    nodes            [{s, q, dq_ds, qdot, mvr, manipulability, condition, sigma_min}]
    initial_best     {ammvr, q_start, base: {pos, quat}}   best of generation 0
    history          {best: [G], mean: [G], feasible_share: [G]}
    best_generation  int
    generations      int   generations run, generation 0 included
    evaluations      int   decision vectors scored
    budget           what ran beside what was asked (written by `placement optimize`):
                     {population, population_asked, generations_asked, samples, starts}
    wall_time_s      float
    stop_reason      'max_generations' | 'stall'
    max_position_deviation     float, dense along the spline [m]
    max_orientation_deviation  float, dense [rad]
    cycle_time       {paths: [{length, accel_limited, constant: {speed, time, limit},
                     trapezoid: {speed, accel, time, ramp, limit}}], cell: {constant_time,
                     trapezoid_time, moves_time, paths}}: the fastest traversals the
                     splines allow within the joint limits (fitness.cycle_time); null when
                     infeasible
    paths            (several paths) [{name, feasible, ammvr, branch, q_start, nodes}]
    reason, job_digest   (batch) the infeasibility reason; the job's inputs' digest
    candidates       [{ammvr, q_start, base, branch}]  the --top K placements, best first
    search           {starts, agreeing, agreement_tolerance}: independent local searches
                     (multistart) and how many ended within the tolerance of the best
    runner_ups       [{ammvr, q_start, base, branch}]  best placements of other basins
    date             ISO 8601
    validation       (when validated) the verdict: {passed, chosen, failed, note, tried,
                     diagnosis, report}

This module is the one reader and writer of the schema: :func:`result_dict` builds the
fields from an :class:`~placement.search.optimize.OptimizationResult`, :func:`save_result`
writes them (atomically), :func:`load_result` reads and checks them into a
:class:`ResultFile` (a dict of the fields that knows its file), whose
:meth:`ResultFile.placements` gives the placements for the scene the result belongs to,
refusing another scene (the digests differ).

Files written before ``scene_absolute`` existed name the scene as given on the command
line (relative to the folder `placement optimize` ran in); they still load (that folder,
then the result's folder, are tried), and without ``scene_digest`` with a warning.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from placement.errors import ArgumentError, PlacementError, ResultError
from placement.files import json_ready, write_text_atomic
from placement.fitness.cycle_time import cell_cycle_time
from placement.fitness.evaluation import Evaluation, axis_offsets
from placement.fitness.problem import Problem
from placement.fitness.time_optimal import timed_cycle_times
from placement.fitness.trajectory import Placed, nodes_from_dicts
from placement.geometry.pose import Pose
from placement.scene.digest import scene_digest
from placement.scene.scene import load_scene
from placement.search.optimize import AGREEMENT, OptimizationResult, budget_dict

__all__ = [
    "REQUIRED",
    "ResultFile",
    "load_result",
    "result_dict",
    "result_scene_file",
    "result_text",
    "save_result",
    "scene_fields",
    "staleness",
]

REQUIRED = ("scene", "method", "seed", "feasible", "ammvr", "q_start", "base", "nodes")


class ResultFile(dict):
    """The fields of a result file (a dict, as in the JSON), and the file they came from.

    Attributes:
        path: The result file (None for fields not read from a file).
    """

    def __init__(self, data: dict[str, Any], path: str | Path | None = None) -> None:
        super().__init__(data)
        self.path = None if path is None else Path(path)

    def check_scene(self, scene: Problem) -> None:
        """Refuses a scene this result was not computed for.

        Raises:
            ResultError: The stored ``scene_digest`` differs from ``scene``'s (another
                problem), or is missing (an older file: it cannot be told).
        """
        stale = staleness(self.path or "result", self, scene_digest(scene))
        if stale is not None:
            message = stale[1].split("; fix:")[0]
            raise ResultError(
                f"{message}; fix: give the result of this scene, or re-run optimize on it"
            )

    def placements(self, scene: Problem, *, check: bool = True) -> list[Placed]:
        """The placement of every path (one for a single path), as :class:`Placed`.

        Args:
            scene: The scene the result was computed for.
            check: Refuse another scene (:meth:`check_scene`).

        Raises:
            ResultError: Another scene, infeasible, or fields that do not fit the scene.
        """
        where = self.path or "result"
        if check:
            self.check_scene(scene)
        if not self.get("feasible"):
            raise ResultError(f"{where}: feasible: false, no placement; fix: re-run optimize")
        own = [[0.0] if o is None else o.tolist() for o in axis_offsets(scene)]
        turned = self.get("axis_offset")
        if turned is not None and turned != own:
            raise ResultError(
                f"{where}: axis_offset: the result turns the free tool axis by {turned} rad, "
                f"the scene by {own} rad; fix: use the scene the optimizer wrote (its "
                "base.axis_offset)"
            )
        q, base = self.start(scene.robot.n), self.base()
        if not scene.other_paths:
            return [Placed(q, base, self._nodes(self.get("nodes"), "nodes"))]
        paths = self.get("paths")
        if not isinstance(paths, list) or len(paths) != len(scene.paths):
            raise ResultError(
                f"{where}: paths: the result does not hold the {len(scene.paths)} paths of "
                "its scene; fix: re-run `placement optimize`"
            )
        out = []
        for k, entry in enumerate(paths):
            try:
                qk = np.asarray(entry["q_start"], dtype=float)
                nodes = entry.get("nodes")
            except (AttributeError, KeyError, TypeError, ValueError) as exc:
                raise ResultError(
                    f"{where}: paths[{k}]: {exc}; fix: re-run `placement optimize`"
                ) from None
            out.append(Placed(qk, base, self._nodes(nodes, f"paths[{k}].nodes")))
        return out

    def start(self, n: int) -> np.ndarray:
        """``q_start`` [rad] of ``n`` joints.

        Raises:
            ResultError: Missing, malformed or of another size.
        """
        try:
            q = np.asarray(self["q_start"], dtype=float)
        except (KeyError, TypeError, ValueError):
            q = None
        if q is None or q.shape != (n,):
            raise ResultError(
                f"{self.path or 'result'}: q_start: not {n} joint angles; fix: re-run "
                "`placement optimize` for this scene"
            )
        return q

    def base(self) -> Pose:
        """The base pose (``base: {pos, quat}``).

        Raises:
            ResultError: Missing or malformed.
        """
        return Pose.from_quat(*self.base_pos_quat())

    def base_pos_quat(self) -> tuple[np.ndarray, np.ndarray]:
        """The base position [m] and unit quaternion (w, x, y, z) (normalized here).

        Raises:
            ResultError: Missing or malformed.
        """
        try:
            pos = np.asarray(self["base"]["pos"], dtype=float)
            quat = np.asarray(self["base"]["quat"], dtype=float)
            ok = pos.shape == (3,) and quat.shape == (4,) and np.linalg.norm(quat) > 0
        except (KeyError, TypeError, ValueError):
            ok = False
        if not ok:
            raise ResultError(
                f"{self.path or 'result'}: base: malformed (need {{pos [3], quat [4]}}); "
                "fix: re-run `placement optimize`"
            )
        return pos, quat / np.linalg.norm(quat)

    def _nodes(self, nodes: Any, key: str) -> list[Any]:
        where = f"{self.path or 'result'}: {key}"
        if not isinstance(nodes, list):
            raise ResultError(f"{where}: must be a list; fix: re-run `placement optimize`")
        try:
            return nodes_from_dicts(nodes, where=where)
        except ValueError as exc:
            raise ResultError(f"{exc}; fix: re-run `placement optimize`") from None


def result_dict(
    res: OptimizationResult,
    path: str | Path | None = None,
    scene_file: str | Path | None = None,
    digest: str | None = None,
) -> dict[str, Any]:
    """The result file's fields for ``res`` (the schema above).

    Args:
        res: The result.
        path: The result file the fields are for (the scene is named relative to it);
            None: ``scene`` is the scene file as the result's scene names it.
        scene_file: The scene file the result belongs to (default: ``res.scene.file``; the
            write-back gives the written scene).
        digest: That scene's :func:`scene_digest` (default: of ``res.scene``).
    """
    ev, st = res.best.evaluation, res.best.stored
    scene_file = res.scene.file if scene_file is None else scene_file
    out: dict[str, Any] = {
        "scene": str(scene_file),
        "scene_name": res.scene.name,
        "method": res.config.method,
        "seed": res.config.seed,
        "mode": res.config.mode,
        "evaluator": res.evaluator,
        "feasible": ev.feasible,
        "ammvr": ev.ammvr,
        "q_start": ev.q_start.tolist(),
        "base": {"pos": st.pos.tolist(), "quat": st.quat.tolist()},
        "branch": st.branch,
        "nodes": [n.to_dict() for n in ev.nodes],
    }
    if st.axis_offset is not None:  # free tool axes (beyond the paper)
        out["axis_offset"] = [list(p) for p in st.axis_offset]
    if ev.paths:  # a multi-path scene: each path's start, branch, AMMVR and nodes
        out["paths"] = [
            {
                "name": p.label,
                "feasible": e.feasible,
                "ammvr": e.ammvr,
                "branch": e.branch,
                "q_start": e.q_start.tolist(),
                "nodes": [n.to_dict() for n in e.nodes],
            }
            for p, e in zip(res.scene.paths, ev.per_path, strict=False)
        ]
    out |= {
        "cycle_time": _cycle_time(res.scene, ev),
        "initial_best": res.initial_best.to_dict(),
        "history": {
            "best": res.history.best.tolist(),
            "mean": res.history.mean.tolist(),
            "feasible_share": res.history.feasible_share.tolist(),
        },
        "best_generation": res.best_generation,
        "generations": res.generations,
        "evaluations": res.evaluations,
        "budget": budget_dict(res),
        "wall_time_s": res.wall_time_s,
        "stop_reason": res.stop_reason,
        "max_position_deviation": _finite(ev.max_position_deviation),
        "max_orientation_deviation": _finite(ev.max_orientation_deviation),
        "candidates": [c.to_dict() for c in res.candidates],
        "search": {
            "starts": res.starts,
            "agreeing": res.agreeing,
            "agreement_tolerance": AGREEMENT,
        },
        "runner_ups": [c.to_dict() for c in res.runner_ups],
        "date": res.date,
    }
    if res.validation is not None:  # the verdict of the replay (placement.workflow)
        out["validation"] = res.validation.to_dict()
    if res.objective is not None:  # optimizer.objective: cycle_time
        out["objective"] = res.objective
    if res.robustness is not None:  # the installation tolerance the placement survives
        out["robustness"] = res.robustness.to_dict()
    if path is not None:
        if digest is None:
            digest = scene_digest(res.scene)
        out |= scene_fields(path, scene_file, digest)
    return out


def _cycle_time(scene: Problem, ev: Evaluation) -> dict[str, Any] | None:
    """The fastest traversals the placement's splines allow (fitness.cycle_time, and the
    time-optimal one of fitness.time_optimal): per path, and the cell's sum (the moves
    between paths not included); None when infeasible."""
    if not ev.feasible:
        return None
    times = timed_cycle_times(scene, ev)
    return {"paths": [t.to_dict() for t in times], "cell": cell_cycle_time(times).to_dict()}


def _finite(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def scene_fields(result_path: str | Path, scene_file: str | Path, digest: str | None) -> dict:
    """The ``scene``, ``scene_absolute`` (and ``scene_digest``) fields of a result file at
    ``result_path`` for the scene file ``scene_file``."""
    absolute = Path(os.path.abspath(scene_file))
    folder = Path(os.path.abspath(Path(result_path).parent))
    try:
        relative = os.path.relpath(absolute, folder)
    except ValueError:  # another drive (Windows): no relative path
        relative = str(absolute)
    out: dict[str, Any] = {"scene": Path(relative).as_posix(), "scene_absolute": str(absolute)}
    if digest is not None:
        out["scene_digest"] = digest
    return out


def result_text(result: dict[str, Any]) -> str:
    """The JSON text of a result file."""
    return json.dumps(json_ready(result), indent=2) + "\n"


def save_result(
    path: str | Path,
    result: OptimizationResult | dict[str, Any],
    *,
    digest: str | None = None,
    force: bool = False,
) -> Path:
    """Writes a result (an :class:`OptimizationResult`, or the fields of one) as JSON,
    atomically.

    An :class:`OptimizationResult` is written with :func:`result_dict`, bound to its
    scene (``res.scene.file`` and its digest). For a dict: when ``result['scene']`` names
    an existing scene file (relative to the working folder, or absolute) and no
    ``scene_absolute`` is set, the scene is stored relative to the result file with the
    absolute fallback (:func:`scene_fields`), and with the scene's digest: ``digest``, or
    that of the scene file as it is now (none if it does not load).

    Args:
        path: The JSON file.
        result: The result.
        digest: The scene's digest (default: computed).
        force: Replace a read-only file.

    Returns:
        ``path``.

    Raises:
        ArgumentError: A dict lacking required fields, or neither a dict nor a result.
        OutputError: The file cannot be written.
    """
    _check_path(path)
    if isinstance(result, OptimizationResult):
        result = result_dict(result, path, digest=digest)
    if not isinstance(result, dict):
        raise ArgumentError(
            "result",
            f"expected an OptimizationResult or a dict, got {type(result).__name__}",
            "give the result of placement.optimize",
        )
    missing = [k for k in REQUIRED if k not in result]
    if missing:
        raise ArgumentError("result", f"lacks fields {missing}", "give a whole result")
    scene = result.get("scene")
    if "scene_absolute" not in result and isinstance(scene, str) and Path(scene).is_file():
        if digest is None:
            digest = _digest_of(Path(scene))
        result = {**result, **scene_fields(path, scene, digest)}
    write_text_atomic(path, result_text(result), force=force)
    return Path(path)


def _digest_of(scene_file: Path) -> str | None:
    try:
        return scene_digest(load_scene(scene_file))
    except (PlacementError, OSError, ValueError):
        return None


def _check_path(path: Any) -> None:
    if not isinstance(path, (str, os.PathLike)) or not str(path):
        raise ArgumentError(
            "path", f"expected a file path, got {type(path).__name__}", "give e.g. 'r.json'"
        )


def load_result(path: str | Path) -> ResultFile:
    """Reads and checks a result file (its fields; :meth:`ResultFile.placements` gives
    its placements for its scene).

    Raises:
        ArgumentError: ``path`` is not a path.
        ResultError: One line naming the file, the field and the fix.
    """
    _check_path(path)
    path = Path(path)
    if not path.is_file():
        raise ResultError(f"{path}: result file not found; fix: run `placement optimize` first")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        where = f"line {exc.lineno}: " if isinstance(exc, json.JSONDecodeError) else ""
        raise ResultError(f"{path}: {where}not valid JSON; fix: re-run optimize") from None
    except OSError as exc:
        raise ResultError(f"{path}: cannot read: {exc.strerror}; fix: check the file") from None
    if not isinstance(data, dict):
        raise ResultError(f"{path}: not a result object; fix: re-run optimize")
    for key in REQUIRED:
        if key not in data:
            raise ResultError(f"{path}: {key}: missing; fix: re-run `placement optimize`")
    return ResultFile(data, path)


def result_scene_file(result_path: str | Path, data: dict[str, Any]) -> Path:
    """The scene file a result names: ``scene`` relative to the result's folder, then
    ``scene_absolute``; for files without ``scene_absolute`` (older ones), ``scene`` as
    given (relative to the working folder), then relative to the result's folder.

    Raises:
        ResultError: One line naming the paths tried.
    """
    result_path = Path(result_path)
    field = data.get("scene")
    if not isinstance(field, str) or not field:
        raise ResultError(f"{result_path}: scene: missing or not a path; fix: re-run optimize")
    given = Path(field)
    beside = result_path.parent / given
    if "scene_absolute" in data:
        tries = [given] if given.is_absolute() else [beside]
        absolute = data.get("scene_absolute")
        if isinstance(absolute, str) and absolute:
            tries.append(Path(absolute))
    else:
        tries = [given] if given.is_absolute() else [given, beside]
    for p in tries:
        if p.is_file():
            return p
    raise ResultError(
        f"{result_path}: scene: {field} not found (tried {', '.join(map(str, tries))}); "
        "fix: keep the scene where `placement optimize` wrote the result, or re-run it"
    )


def staleness(result_path: str | Path, data: dict[str, Any], digest: str) -> tuple[str, str] | None:
    """Whether the result belongs to the scene whose :func:`scene_digest` is ``digest``.

    Returns:
        None when the stored digest matches; else ``(kind, message)``, kind 'changed'
        (the digests differ: the result was computed for another problem) or 'unknown'
        (an older result file without a digest), the message one line with the fix.
    """
    stored = data.get("scene_digest")
    scene = data.get("scene")
    if stored is None:
        return "unknown", (
            f"{result_path}: scene_digest: missing (an older result file), so a change to "
            f"the scene {scene} since it was written cannot be detected; fix: re-run "
            "`placement optimize` to record it"
        )
    if stored != digest:
        return "changed", (
            f"{result_path}: scene_digest: the scene {scene} changed since the result was "
            "written (a section other than base:/history:, or a model file, differs); fix: "
            "re-run `placement optimize`, or pass --force to use the result anyway"
        )
    return None
