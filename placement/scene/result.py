"""Result files: what `placement optimize` writes and the renderer and plots read.

JSON, angles in rad, lengths in m. Fields::

    scene            path of the scene file (as given on the command line, or absolute)
    scene_name       the scene's name
    method           'ga' | 'de'
    seed             int
    mode             'free' | 'floor'
    evaluator        'serial' | 'batched'
    feasible         bool
    ammvr            float
    q_start          [n]
    base             {pos: [3], quat: [4] (w, x, y, z)}
    branch           IK branch name or null
    nodes            [{s, q, dq_ds, qdot, mvr, manipulability, condition, sigma_min}]
    initial_best     {ammvr, q_start, base: {pos, quat}}   best of generation 0
    history          {best: [G], mean: [G], feasible_share: [G]}
    best_generation  int
    generations      int
    evaluations      int
    wall_time_s      float
    stop_reason      'max_generations' | 'stall'
    max_position_deviation     float, dense along the spline [m]
    max_orientation_deviation  float, dense [rad]
    candidates       [{ammvr, q_start, base, branch}]  the --top K placements, best first
    search           {starts, agreeing, agreement_tolerance}: independent local searches
                     (multistart) and how many ended within the tolerance of the best
    runner_ups       [{ammvr, q_start, base, branch}]  best placements of other basins
    date             ISO 8601
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from placement.errors import ResultError
from placement.files import json_ready, write_text_atomic

REQUIRED = ("scene", "method", "seed", "feasible", "ammvr", "q_start", "base", "nodes")


def save_result(path: str | Path, result: dict[str, Any]) -> None:
    """Writes a result dict as JSON, atomically."""
    missing = [k for k in REQUIRED if k not in result]
    if missing:
        raise ValueError(f"result lacks fields {missing}")
    write_text_atomic(path, json.dumps(json_ready(result), indent=2) + "\n")


def load_result(path: str | Path) -> dict[str, Any]:
    """Reads and checks a result file.

    Raises:
        ResultError: One line naming the file, the field and the fix.
    """
    path = Path(path)
    if not path.is_file():
        raise ResultError(f"{path}: result file not found; fix: run `placement optimize` first")
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ResultError(
            f"{path}: line {exc.lineno}: not valid JSON; fix: re-run optimize"
        ) from None
    if not isinstance(data, dict):
        raise ResultError(f"{path}: not a result object; fix: re-run optimize")
    for key in REQUIRED:
        if key not in data:
            raise ResultError(f"{path}: {key}: missing; fix: re-run `placement optimize`")
    return data
