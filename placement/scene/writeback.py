"""Write-back: an optimization result into the scene file, a placed MJCF and a result file.

:func:`write_outputs` writes three files, each atomically (a temporary file beside the
final one, renamed over it only once all three are written and checked):

1. the scene with the new ``base:`` block (:mod:`placement.scene.scene_text`): the scene
   file itself (in place), or another file (the original is then left untouched; model
   paths are rewritten for its folder). A symbolic link is written through: its target
   is replaced, the link stays;
2. ``<scene stem>.placed.xml`` next to the written scene (:mod:`placement.scene.placed_mjcf`);
3. the result file (:mod:`placement.scene.result`).

:func:`check_write_back` refuses, before any work, an output that names an input of the
run (the scene, when not written in place, or any file it reads:
:func:`placement.scene.inputs.scene_inputs`) or another output,
and a read-only file unless forced. The read-modify-write holds the scene's lock
(:func:`placement.lock.file_lock`).
"""

from __future__ import annotations

import os
from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path

from placement.errors import OutputError, PlacementError, SceneError
from placement.files import atomic_path, check_output_file, refuse_clashes, written_path
from placement.fitness.evaluation import evaluate
from placement.lock import LOCK_WAIT, file_lock
from placement.scene.digest import scene_digest
from placement.scene.inputs import SCENE_ROLE, scene_inputs
from placement.scene.placed_mjcf import check_placed_mjcf, placed_mjcf, placed_mjcf_path
from placement.scene.result import result_dict, result_text
from placement.scene.scene import Scene, scene_from_dict
from placement.scene.scene_text import round_trip_check, updated_scene_text
from placement.scene.yaml_file import parse_yaml
from placement.search.optimize import OptimizationResult
from placement.search.tolerance import kind_of, worst_ammvr_within

__all__ = [
    "LOCK_WAIT",
    "SAME_VALUE",
    "Written",
    "check_write_back",
    "same_value",
    "two_values",
    "write_outputs",
]

SAME_VALUE = 1e-9
"""Relative difference under which two AMMVR values count as equal."""


class _Refused(Exception):  # noqa: N818 (control flow inside write_outputs, not an error)
    """Nothing is to be written, on purpose: unwinds the temporary files unrenamed."""

    def __init__(self, kind: str, message: str) -> None:
        super().__init__(message)
        self.kind, self.message = kind, message


@dataclass(frozen=True)
class Written:
    """Outcome of :func:`write_outputs`.

    Attributes:
        files: The written files (scene, placed MJCF, result); empty when refused.
        note: A one-line warning for the user, or None (the stored placement is better
            than the one written, with ``--replace`` or to ``--output``).
        refused: Why nothing was written, on purpose, or None: 'kept' (in place, the
            stored placement is better than the one found) or 'changed' (the scene's
            problem, or the file, changed while the run went on).
        message: The one-line explanation of a refusal (with the fix).
    """

    files: list[Path]
    note: str | None = None
    refused: str | None = None
    message: str | None = None


def two_values(a: float, b: float) -> tuple[str, str]:
    """``a`` and ``b`` formatted with the fewest significant digits (at least 6) that tell
    them apart."""
    for digits in range(6, 18):
        fa, fb = f"{a:.{digits}g}", f"{b:.{digits}g}"
        if fa != fb:
            break
    return fa, fb


def same_value(a: float, b: float) -> bool:
    """Whether two AMMVR values are equal to :data:`SAME_VALUE` (relative)."""
    return abs(a - b) <= SAME_VALUE * max(abs(a), abs(b))


def _snapshot(path: Path) -> tuple[bytes, os.stat_result] | None:
    try:
        return path.read_bytes(), path.stat()
    except FileNotFoundError:
        return None
    except OSError as exc:
        raise OutputError(f"{path}: cannot read: {exc.strerror}; fix: check the file") from None


def _unchanged(a: tuple[bytes, os.stat_result] | None, path: Path) -> bool:
    b = _snapshot(path)
    if a is None or b is None:
        return a is None and b is None
    sa, sb = a[1], b[1]
    return a[0] == b[0] and (sa.st_ino, sa.st_size, sa.st_mtime_ns) == (
        sb.st_ino,
        sb.st_size,
        sb.st_mtime_ns,
    )


def _stored_ammvr(scene: Scene) -> float | None:
    """AMMVR of the scene's stored placement (None when it has none or it is infeasible)."""
    p = scene.placement
    if p.q_start is None and p.pos is None:
        return None
    try:
        ev = evaluate(scene, dense=False)
    except (ValueError, PlacementError):
        return None
    return ev.ammvr if ev.feasible else None


def _current(scene: Scene, text: bytes, digest: str) -> Scene:
    """The scene as the file holds it now; refused when its problem changed since."""
    try:
        raw = parse_yaml(text.decode("utf-8"), scene.file)
    except (SceneError, UnicodeDecodeError):
        raw = None
    changed = _Refused(
        "changed",
        f"{scene.file}: the scene's problem changed while optimize ran (a section other "
        "than base:/history:, or a model file, was edited); nothing written; fix: run "
        "`placement optimize` again",
    )
    if not isinstance(raw, dict):
        raise changed
    try:
        now = scene_from_dict(raw, scene.file)
    except PlacementError:
        raise changed from None
    if scene_digest(now) != digest:
        raise changed
    return now


def check_write_back(
    scene: Scene, out: str | Path, result: str | Path, *, force: bool = False
) -> tuple[Path, Path, Path]:
    """Checks, before the work, that the write-back of ``scene`` may write its files.

    The written scene ``out`` may be the scene file itself (in place) but no other input
    (:func:`~placement.scene.inputs.scene_inputs`: the models, the files they include and
    their meshes, the mesh fixtures, the pose files); the placed MJCF and the result file
    may name no input at all; no two of the three outputs may be one file (a symbolic link
    counts as its target). Each must be writable (:func:`placement.files.check_output_file`); an
    existing read-only one is refused unless ``force``.

    Args:
        scene: The scene being optimized.
        out: The scene file to write.
        result: The result file to write.
        force: Replace read-only files (their mode is kept).

    Returns:
        The three outputs: the scene, the placed MJCF, the result file.

    Raises:
        OutputError: One line naming the output, the file it collides with and the fix.
    """
    out, result = Path(out), Path(result)
    mjcf = placed_mjcf_path(written_path(out))  # beside the file written (a link's target)
    inputs = scene_inputs(scene)  # every file the scene reads, meshes and pose files too
    outputs = {"output": out, "placed MJCF": mjcf, "result": result}
    allowed = {("output", SCENE_ROLE)}  # in place
    refuse_clashes(outputs, inputs, allowed=allowed)
    for path, what in ((out, "output"), (mjcf, "placed MJCF"), (result, "result")):
        check_output_file(path, what, force=force, force_name="force=True")
    return out, mjcf, result


def write_outputs(
    scene: Scene,
    res: OptimizationResult,
    out: Path,
    result: Path,
    *,
    replace: bool = False,
    force: bool = False,
    digest: str | None = None,
    lock_wait: float = LOCK_WAIT,
) -> Written:
    """Writes the scene, the placed MJCF and the result file; checks everything first.

    Concurrent runs cannot lose an update: the read-modify-write of ``out`` holds its
    lock (:func:`placement.lock.file_lock`) and starts from the scene file as it is then,
    not as it was when the search began, so a placement another run wrote meanwhile
    moves into ``history:`` like any other; and the file must be unchanged (bytes, size,
    mtime, inode) just before the rename, or nothing is written.

    In place (``out`` is the scene file), a placement found worse than the stored one
    (re-evaluated now; equal within :data:`SAME_VALUE` counts as equal) is not written
    unless ``replace`` (refused: 'kept'). With ``out`` elsewhere it is written and
    :attr:`Written.note` says so.

    Args:
        scene: The scene as loaded when the search began.
        res: The result (its best placement is written).
        out: The scene file to write (the scene itself: in place; a symbolic link: its
            target).
        result: The result file.
        replace: Write even a worse placement in place.
        force: Replace read-only files (see :func:`check_write_back`).
        digest: The scene's :func:`scene_digest` when the search began (default: of
            ``scene`` now).
        lock_wait: Seconds to wait for another run's lock.

    Returns:
        What was written, or why nothing was (:attr:`Written.refused`: nothing written,
        on purpose; ``placement optimize`` exits 1).

    Raises:
        OutputError: A file cannot be written, or may not be (see
            :func:`check_write_back`); nothing was renamed into place.
        SceneError: The scene's text cannot be edited in place.
    """
    out = written_path(out)  # a link: its target is the scene written (MJCF beside it)
    out, mjcf, result = check_write_back(scene, out, result, force=force)
    digest = digest if digest is not None else scene_digest(scene)
    try:
        return _write_locked(scene, res, out, result, mjcf, replace, force, digest, lock_wait)
    except _Refused as why:
        return Written([], refused=why.kind, message=why.message)


def _write_locked(
    scene: Scene,
    res: OptimizationResult,
    out: Path,
    result: Path,
    mjcf: Path,
    replace: bool,
    force: bool,
    digest: str,
    lock_wait: float,
) -> Written:
    in_place = os.path.realpath(out) == os.path.realpath(scene.file)
    with file_lock(out, lock_wait):
        source = _snapshot(scene.file)
        if source is None:
            raise _Refused("changed", f"{scene.file}: removed while optimize ran; nothing written")
        before = source if in_place else _snapshot(out)
        current = _current(scene, source[0], digest)
        text = updated_scene_text(current, res, out, text=source[0].decode("utf-8"))
        found = res.best.evaluation.ammvr
        stored = _stored_ammvr(current)
        rob = res.robustness
        if stored is not None and rob is not None and rob.robust_search:  # robust values
            ev, kind = evaluate(current, dense=False), kind_of(res.config.mode)
            worst = worst_ammvr_within(current, ev, kind, rob.tolerance, res.config.seed)
            if max(worst, rob.worst_ammvr_within) > 0.0:  # both fragile: the nominal AMMVR
                stored, found = worst, rob.worst_ammvr_within
        note = None
        if stored is not None and stored > found and not same_value(stored, found):
            a, b = two_values(stored, found)
            if in_place and not replace:
                raise _Refused(
                    "kept",
                    f"{scene.file}: base: kept the stored placement, AMMVR {a}, better than "
                    f"the {b} found (by {stored - found:.3g}); nothing written; fix: raise "
                    "the budget, or pass --replace to write the new one anyway",
                )
            note = (
                f"{scene.file}: base: the stored placement scores AMMVR {a}, better than the "
                f"{b} found (by {stored - found:.3g}); "
                + ("replaced (--replace), it moves to history:" if in_place
                   else f"written to {out} anyway (it moves to history: there)")
            )  # fmt: skip
        written = round_trip_check(current, res, text, out)
        xml = placed_mjcf(current, res.best.stored, out.parent, res.best.evaluation)
        payload = result_dict(res, result, out, scene_digest(written))
        # All three temporary files first; the renames only once every write succeeded
        # and the scene file is as it was read, so a failure or a concurrent edit leaves
        # the old scene, MJCF and result as they were.
        with ExitStack() as stack:
            tmps = [stack.enter_context(atomic_path(p, force=force)) for p in (mjcf, result, out)]
            _write(tmps[0], xml, mjcf)
            check_placed_mjcf(tmps[0], current, res.best.stored, res.best.evaluation)
            _write(tmps[1], result_text(payload), result)
            _write(tmps[2], text, out)
            if not _unchanged(before, out):
                raise _Refused(
                    "changed",
                    f"{out}: changed by another program while optimize wrote it; nothing "
                    "written; fix: run `placement optimize` again",
                )
    return Written([out, mjcf, result], note)


def _write(tmp: Path, text: str, final: Path) -> None:
    try:
        tmp.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise OutputError(
            f"{final}: cannot write: {exc.strerror}; fix: choose a writable output / result"
        ) from None
