"""The summary of a batch: one row per job (its status, value and verdict), as JSON and CSV.

A row holds :data:`SUMMARY_FIELDS`. ``validated`` is validate's verdict on the placement
the job wrote ('passed', or 'failed: <checks>' when no placement passes), ``note`` says
when and why a runner-up was written instead of the best, or, when none passes, what to
change (the diagnosis of :mod:`placement.workflow.diagnosis`).
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from placement.errors import ArgumentError, OutputError
from placement.files import json_ready, write_text_atomic
from placement.runs.settings import setting_error

__all__ = [
    "STATUSES",
    "SUMMARY_FIELDS",
    "SUMMARY_NAME",
    "passed",
    "result_row",
    "row",
    "trapezoid_time",
    "write_summary",
]

STATUSES = ("ok", "rejected", "infeasible", "failed", "skipped", "cancelled")
"""A row's status: ok (a placement that passes validation, written), rejected (feasible,
but no placement passes validation; the result file holds the verdict and the diagnosis),
infeasible (result file written with the reason), failed (an error, no result file),
skipped (an up-to-date result file; ``validated`` tells its verdict), cancelled
(interrupted)."""
SUMMARY_FIELDS = (
    "scene",
    "method",
    "seed",
    "status",
    "feasible",
    "validated",
    "ammvr",
    "cycle_time_s",
    "initial_ammvr",
    "evaluations",
    "wall_time_s",
    "reason",
    "note",
    "result",
    "scene_file",
)
"""The columns of a summary row (the JSON output, ``summary.json`` and ``summary.csv``)."""
SUMMARY_NAME = "summary"
"""``OUT/summary.json`` and ``OUT/summary.csv`` (result files always hold two dots)."""


def row(scene: Path, method: str, seed: int, status: str, **values: Any) -> dict[str, Any]:
    """A summary row of a job: every field of :data:`SUMMARY_FIELDS`, None unless given.

    Raises:
        ValueError: ``status`` is not one of :data:`STATUSES` (a bug, not a user's mistake).
    """
    if status not in STATUSES:
        raise ArgumentError(f"status: unknown {status!r}; fix: use one of {list(STATUSES)}")
    out: dict[str, Any] = dict.fromkeys(SUMMARY_FIELDS)
    out.update(
        scene=scene.stem,
        method=method,
        seed=seed,
        status=status,
        feasible=False,
        scene_file=str(scene),
    )
    out.update(values)
    return out


def passed(r: dict[str, Any]) -> bool:
    """The row's job wrote a placement that passes validation (ran now or before)."""
    return bool(r["feasible"]) and r.get("validated") == "passed"


def trapezoid_time(result: dict[str, Any]) -> float | None:
    """The cell's fastest trapezoid traversal [s] (result ``cycle_time``), or None."""
    ct = result.get("cycle_time")
    try:
        return float(ct["cell"]["trapezoid_time"]) if ct else None
    except (KeyError, TypeError, ValueError):
        return None


def _verdict(result: dict[str, Any]) -> tuple[str | None, str | None]:
    """(validated, note) of a result dict's ``validation`` field."""
    v = result.get("validation")
    if not isinstance(v, dict):
        return None, None
    if v.get("passed"):
        return "passed", v.get("note")
    fixes = (v.get("diagnosis") or {}).get("fixes") or []
    return "failed: " + ", ".join(v.get("failed") or []), " | ".join(fixes) or None


def result_row(
    scene: Path, method: str, seed: int, result: dict[str, Any], path: Path, status: str | None
) -> dict[str, Any]:
    """The summary row of a job from its result dict (as written at ``path``); the status
    follows from the result unless given ('skipped').

    Raises:
        TypeError, KeyError, ValueError: The dict is not a whole result.
    """
    feasible = result["feasible"]
    if not isinstance(feasible, bool):
        raise ArgumentError("feasible is not a bool")
    validated, note = _verdict(result)
    if status is None:
        status = "infeasible" if not feasible else "ok" if validated == "passed" else "rejected"
    reason = None
    if not feasible:
        reason = str(result.get("reason") or "no feasible placement found")
    elif validated and validated != "passed":
        reason = f"no placement found passes validation (the best {validated})"
    return row(
        scene,
        method,
        seed,
        status,
        feasible=feasible,
        validated=validated,
        ammvr=float(result["ammvr"]) if feasible else 0.0,
        cycle_time_s=trapezoid_time(result),
        initial_ammvr=float(result["initial_best"]["ammvr"]),
        evaluations=int(result["evaluations"]),
        wall_time_s=float(result["wall_time_s"]),
        reason=reason,
        note=note,
        result=str(path),
    )


def write_summary(out_dir: str | Path, rows: Sequence[dict[str, Any]]) -> tuple[Path, Path]:
    """Writes ``summary.json`` (the rows) and ``summary.csv`` into ``out_dir``, atomically.

    Raises:
        OutputError: A file cannot be written (naming ``out_dir``).
    """
    out = Path(out_dir)
    paths = (out / f"{SUMMARY_NAME}.json", out / f"{SUMMARY_NAME}.csv")
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=SUMMARY_FIELDS, extrasaction="ignore")
    writer.writeheader()
    for r in json_ready(list(rows)):
        writer.writerow({k: "" if v is None else v for k, v in r.items()})
    try:
        write_text_atomic(paths[0], json.dumps(json_ready(list(rows)), indent=2) + "\n")
        write_text_atomic(paths[1], text.getvalue())
    except OSError as exc:
        raise setting_error(
            "out_dir",
            f"{out}: cannot write the summary ({exc.strerror or exc})",
            "free the disk or choose another folder",
            OutputError,
        ) from None
    return paths
