"""Write-back: an optimization result into the scene file, a placed MJCF and a result file.

:func:`write_outputs` writes three files (each atomically, all checked before any is
written):

1. the scene with the new ``base:`` block: the scene file itself by default, or ``--output
   PATH`` (the original is then left untouched). Only the top-level ``base:`` block changes
   (replaced textually, from its line to the next top-level key), so comments and every other
   byte of the file stay as they were; the previous ``base:`` values move into a new entry
   of the top-level ``history:`` list (appended; created at the end of the file if missing),
   so the old pose can be restored by copying it back. With ``--output`` in another folder,
   ``robot.model`` and ``workcell.model`` are rewritten relative to the new location.
   Free mode stores ``q_start`` in radians (repr of the float, so ``placement evaluate``
   reproduces the AMMVR exactly; degrees would not survive the conversion bit for bit)
   plus the base pose; floor mode stores the pose (``pos``, ``quat``) and ``branch``: q_s
   follows by IK, as the pose is what a designer installs (a stored q_s would make
   ``evaluate`` derive the base from it instead);
2. ``<scene stem>.placed.xml`` next to the written scene: the robot MJCF with the base body
   at the optimal pose (``mujoco.MjSpec``; MuJoCo loads it and puts the TCP on X_d(0) at q_s);
3. the result file ``results/<scene name>.json`` (or ``--result PATH``).
"""

from __future__ import annotations

import json
import os
import re
import socket
import time
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager, suppress
from dataclasses import dataclass
from pathlib import Path
from typing import Any

try:
    import fcntl
except ImportError:  # not POSIX: O_EXCL lock files with a PID check instead
    fcntl = None  # type: ignore[assignment]

import mujoco
import numpy as np
import yaml

from placement.errors import OutputError, PlacementError, SceneError
from placement.files import atomic_path, check_output_file
from placement.fitness.evaluation import evaluate
from placement.geometry.rotations import mat_angle
from placement.robot.kinematics import MujocoKinematics
from placement.robot.urdf import is_urdf
from placement.scene.digest import scene_digest
from placement.scene.result import result_text, scene_fields
from placement.scene.scene import Scene, scene_from_dict
from placement.scene.yaml_file import parse_yaml
from placement.search.base_modes import Stored, stored_pose
from placement.search.optimize import OptimizationResult, budget_dict
from placement.search.tolerance import kind_of, worst_ammvr_within

# A written scene's AMMVR under `placement evaluate` must match the optimizer's to this.
ROUND_TRIP_TOL = 1e-12
# The placed MJCF must put the TCP where the scene's kinematics do, to this [m, rad].
MJCF_TOL = 1e-9


# --- the scene text ----------------------------------------------------------------------


def yaml_float(x: float) -> str:
    """A float as YAML that PyYAML reads back bit-identically (repr, '1e-05' -> '1.0e-05')."""
    r = repr(float(x))
    if "." not in r and "e" in r:
        r = r.replace("e", ".0e", 1)
    return r


def _flow(values: np.ndarray) -> str:
    return "[" + ", ".join(yaml_float(v) for v in np.ravel(values)) + "]"


def top_level_block(lines: list[str], key: str) -> tuple[int, int] | None:
    """Lines [start, end) of the top-level ``key:`` block, or None.

    The block is the key's line and the indented (or column-0 ``- item``) lines after it;
    blank and comment lines in between belong to it, but those just before the next
    top-level key do not (they usually describe that key).
    """
    pat = re.compile(rf"^{re.escape(key)}\s*:(\s|$)")
    for i, line in enumerate(lines):
        if not pat.match(line):
            continue
        end = i + 1
        for j in range(i + 1, len(lines)):
            s = lines[j]
            if not s.strip() or s.startswith("#"):
                continue
            if s[0] in " \t" or (s[0] == "-" and s[1:2] in ("", " ", "\t", "\r", "\n")):
                end = j + 1
                continue
            break
        return i, end
    return None


def _base_lines(res: OptimizationResult, nl: str) -> list[str]:
    ev, st, cfg = res.best.evaluation, res.best.stored, res.config
    out = [f"base:  # written by `placement optimize` ({cfg.method}, {cfg.mode} mode){nl}"]
    deg = ", ".join(f"{v:.4f}" for v in np.degrees(ev.q_start))
    if st.q_start is not None:
        out.append(f"  # q_start in deg: [{deg}]; stored in rad, exact{nl}")
        out.append(f"  q_start: {_flow(st.q_start)}{nl}")
    else:
        out.append(f"  # q_start (IK at X_d(0) on the branch) in deg: [{deg}]{nl}")
    out += [f"  pos: {_flow(st.pos)}{nl}", f"  quat: {_flow(st.quat)}{nl}"]
    if st.branch is not None:
        out.append(f"  branch: {st.branch}{nl}")
    if st.path_branches:  # paths 2.. of a multi-path scene
        names = ", ".join("null" if b is None else b for b in st.path_branches)
        out.append(f"  path_branches: [{names}]{nl}")
        each = ", ".join(f"{e.ammvr:.6f}" for e in ev.per_path)
        out.append(f"  # AMMVR per path: [{each}]; the cell's is the smallest{nl}")
        for k, e in enumerate(ev.per_path[1:], start=2):
            deg_k = ", ".join(f"{v:.4f}" for v in np.degrees(e.q_start))
            out.append(
                f"  # path {k} q_start (IK at its start on its branch) in deg: [{deg_k}]{nl}"
            )
    out += [
        f"  ammvr: {yaml_float(ev.ammvr)}{nl}",
        f"  method: {cfg.method}{nl}",
        f"  seed: {cfg.seed}{nl}",
        f"  date: '{res.date}'{nl}",
    ]
    return out


def _history_entry(old: Any, date: str, indent: str, nl: str) -> list[str]:
    dumped = yaml.safe_dump(old, default_flow_style=True, width=2**31, sort_keys=False).strip()
    return [f"{indent}- replaced: '{date}'{nl}", f"{indent}  base: {dumped}{nl}"]


def _append_history(lines: list[str], old: Any, raw_history: Any, date: str, nl: str) -> None:
    block = top_level_block(lines, "history")
    if block is None:
        if lines and not lines[-1].endswith("\n"):
            lines[-1] += nl
        lines.append(f"history:  # earlier base: sections, oldest first{nl}")
        lines.extend(_history_entry(old, date, "", nl))
        return
    start, end = block
    inline = lines[start].split(":", 1)[1].split("#", 1)[0].strip()
    if inline:  # flow style or null: re-dump the whole list in block style
        items = list(raw_history or [])
        new = [f"history:{nl}"]
        for item in items:
            dumped = yaml.safe_dump([item], default_flow_style=False, sort_keys=False)
            new += [ln + nl for ln in dumped.splitlines()]
        new += _history_entry(old, date, "", nl)
        lines[start:end] = new
        return
    items = [ln for ln in lines[start + 1 : end] if ln.lstrip().startswith("-")]
    indent = items[0][: len(items[0]) - len(items[0].lstrip())] if items else ""
    if not lines[end - 1].endswith("\n"):
        lines[end - 1] += nl
    lines[end:end] = _history_entry(old, date, indent, nl)


# Relative file paths a scene may hold, as (top-level section, key).
PATH_FIELDS = (("robot", "model"), ("workcell", "model"))


def _rewrite_paths(lines: list[str], scene: Scene, out: Path) -> None:
    """Makes the relative file paths of the scene relative to the written scene's folder."""
    here, there = scene.file.resolve().parent, out.resolve().parent
    if here == there:
        return
    for section, key in PATH_FIELDS:
        data = scene.raw.get(section)
        old = data.get(key) if isinstance(data, dict) else None
        if not isinstance(old, str) or Path(old).is_absolute():
            continue
        new = os.path.relpath(here / old, there)
        start, end = top_level_block(lines, section) or (0, 0)
        text = "".join(lines[start:end])
        pat = re.compile(rf"(\b{key}\s*:\s*)(['\"]?)" + re.escape(old) + r"\2")
        plain = re.fullmatch(r"[A-Za-z0-9_./-]+", new) is not None
        text, count = pat.subn(
            lambda m, v=new, p=plain: m.group(1) + (v if p else json.dumps(v)), text
        )
        if count != 1:
            raise SceneError(
                f"{scene.file}: {section}.{key}: cannot rewrite the relative path for {out}; "
                "fix: write the scene next to the original or make the path absolute"
            )
        lines[start:end] = text.splitlines(keepends=True)


def updated_scene_text(
    scene: Scene, res: OptimizationResult, out: Path, text: str | None = None
) -> str:
    """The scene file's text with the new ``base:`` block and the old one in ``history:``.

    Args:
        scene: The scene (its ``raw`` must be the parse of ``text``).
        res: The result.
        out: Where the text goes (relative model paths are rewritten for it).
        text: The scene file's text (default: read now).

    Raises:
        SceneError: The text cannot be edited in place (the check after the edit failed).
    """
    file = scene.file
    if text is None:
        text = file.read_bytes().decode("utf-8")
    nl = "\r\n" if "\r\n" in text else "\n"
    lines = text.splitlines(keepends=True)
    old = scene.raw.get("base")
    block = top_level_block(lines, "base")
    new_base = _base_lines(res, nl)
    for key in ("base", "history"):
        if key in (scene.raw or {}) and top_level_block(lines, key) is None:
            raise SceneError(
                f"{file}: {key}: present but not as a plain `{key}:` line at column 0 (a "
                f"quoted key?); fix: write it as {key}: so that it can be rewritten in place"
            )
    if block is None:
        if lines and not lines[-1].endswith("\n"):
            lines[-1] += nl
        lines.extend(new_base)
    else:
        lines[block[0] : block[1]] = new_base
    if old is not None:
        _append_history(lines, old, scene.raw.get("history"), res.date, nl)
    _rewrite_paths(lines, scene, out)
    new_text = "".join(lines)
    _check_edit(scene, res, new_text, old, out)
    return new_text


def _check_edit(scene: Scene, res: OptimizationResult, text: str, old: Any, out: Path) -> None:
    fail = SceneError(
        f"{scene.file}: base: the block could not be rewritten in place; fix: write "
        "'base:' as a top-level block mapping (or remove it) and run again"
    )
    try:
        new = parse_yaml(text, out)
    except SceneError:
        raise fail from None
    st = res.best.stored
    base = new.get("base") if isinstance(new, dict) else None
    if not isinstance(base, dict) or base.get("pos") != st.pos.tolist():
        raise fail
    if base.get("quat") != st.quat.tolist() or base.get("branch") != st.branch:
        raise fail
    if st.q_start is not None and base.get("q_start") != st.q_start.tolist():
        raise fail
    if st.path_branches and base.get("path_branches") != list(st.path_branches):
        raise fail
    if old is not None and (new.get("history") or [{}])[-1].get("base") != old:
        raise fail
    moved = {s for s, _ in PATH_FIELDS}
    for key, value in scene.raw.items():
        if key not in ("base", "history", *moved) and new.get(key) != value:
            raise fail
    for section, key in PATH_FIELDS:
        a, b = scene.raw.get(section), new.get(section)
        if isinstance(a, dict) and isinstance(b, dict) and key in a:
            same = (scene.file.parent / str(a[key])).resolve() == (
                out.parent / str(b[key])
            ).resolve()
            rest = {k: v for k, v in a.items() if k != key} == {
                k: v for k, v in b.items() if k != key
            }
            if not (same and rest):
                raise fail
        elif a != b:
            raise fail


def round_trip_check(scene: Scene, res: OptimizationResult, text: str, out: Path) -> Scene:
    """``placement evaluate`` on the new text must give the optimizer's AMMVR (1e-12).

    Returns:
        The written scene, as ``placement`` will load it from ``out``.
    """
    written = scene_from_dict(parse_yaml(text, out), out)
    again = evaluate(written)
    a = res.best.evaluation.ammvr
    if not again.feasible or abs(again.ammvr - a) > ROUND_TRIP_TOL:
        raise RuntimeError(
            f"{out}: the written base gives AMMVR {again.ammvr!r} under `placement evaluate`, "
            f"the optimizer found {a!r}; this is a bug, please report it"
        )
    return written


# --- the placed MJCF ---------------------------------------------------------------------


def placed_mjcf(scene: Scene, stored: Stored, out_dir: Path) -> str:
    """The robot's MJCF with its base body at the stored pose, for a file in ``out_dir``."""
    model = scene.robot.model_path
    spec = scene.robot.spec()  # as loaded: a URDF completed, the scene's TCP site added
    text = model.read_text() if not is_urdf(model) and scene.robot.tool is None else ""
    has_files = any(a.file for a in [*spec.meshes, *spec.textures, *spec.hfields])
    if text and not has_files and "<include" not in text:
        # A self-contained MJCF as written: edit the base body's tag in its own text, so
        # every other number keeps its digits (MjSpec.to_xml writes 6 significant ones).
        return _with_base_pose(text, scene.robot.base_body, stored, model)
    body = spec.body(scene.robot.base_body)
    body.alt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT
    body.pos = stored.pos
    body.quat = stored.quat
    if has_files and out_dir.resolve() != model.parent.resolve():
        # Asset files are found relative to the MJCF, which now lives elsewhere.
        for attr in ("meshdir", "texturedir"):
            d = model.parent / getattr(spec.compiler, attr)
            setattr(spec.compiler, attr, os.path.relpath(d, out_dir.resolve()))
    # to_xml writes 6 significant digits: restore at least the full base pose.
    return _with_base_pose(spec.to_xml(), scene.robot.base_body, stored, model)


def _with_base_pose(xml: str, base_body: str, stored: Stored, model: Path) -> str:
    """``xml`` with the base body's pose attributes replaced by the stored pose, in full."""
    name = re.escape(base_body)
    tag = re.search(rf'<body\b[^>]*\bname="{name}"[^>]*>', xml)
    if tag is None:
        raise RuntimeError(f"{model}: body '{base_body}' missing in the MJCF")
    t = re.sub(r'\s(pos|quat|euler|axisangle|xyaxes|zaxis)="[^"]*"', "", tag.group(0))
    exact = f' pos="{" ".join(map(repr, map(float, stored.pos)))}"'
    exact += f' quat="{" ".join(map(repr, map(float, stored.quat)))}"'
    t = t.replace(f'name="{base_body}"', f'name="{base_body}"{exact}', 1)
    return xml[: tag.start()] + t + xml[tag.end() :]


def check_placed_mjcf(path: Path, scene: Scene, res: OptimizationResult) -> None:
    """MuJoCo loads the file, and the TCP at q_s and at every node is where it should be."""
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, scene.robot.site)
    joint = [
        mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in scene.robot.joint_names
    ]
    adr = model.jnt_qposadr[joint]
    kin = MujocoKinematics(scene.robot)
    base = stored_pose(res.best.stored.pos, res.best.stored.quat)
    ev = res.best.evaluation
    for q in [ev.q_start, *(n.q for n in ev.nodes)]:
        data.qpos[adr] = q
        mujoco.mj_kinematics(model, data)
        want = kin.forward(q, base)
        dp = float(np.linalg.norm(data.site_xpos[site] - want.pos))
        do = float(mat_angle(data.site_xmat[site].reshape(3, 3), want.rot))
        if dp > MJCF_TOL or do > MJCF_TOL:
            raise RuntimeError(f"{path}: the placed model's TCP is off by {dp:.3g} m, {do:.3g} rad")


# --- the lock and the write ---------------------------------------------------------------

LOCK_WAIT = 60.0
"""Seconds a write-back waits for another run's lock on the same scene before giving up
(a write-back holds it for about a second)."""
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


def lock_file(path: Path) -> Path:
    """The lock file of a scene file: ``.<name>.lock`` in the same folder."""
    return path.parent / f".{path.name}.lock"


def _holder(lock: Path) -> str:
    try:
        text = lock.read_text(encoding="utf-8").split()
    except (OSError, UnicodeDecodeError):
        return "another process"
    return f"PID {text[0]}" if text else "another process"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True  # exists (another user's), or cannot tell: assume alive
    return True


@contextmanager
def scene_lock(
    path: str | Path, wait: float = LOCK_WAIT, *, use_flock: bool = True
) -> Iterator[Path]:
    """Holds the exclusive lock of scene file ``path`` while the body runs.

    The lock is the file :func:`lock_file` ``(path)``, holding the owner's PID. With
    ``fcntl`` (POSIX) it is locked by ``flock``, which the kernel releases when the
    owner dies, so a lock file left behind by a killed run never blocks. Elsewhere
    (``use_flock=False``) it is created with ``O_EXCL``; a lock file whose PID is no
    longer running is stale and is taken over. The file is removed on release.

    Args:
        path: The scene file about to be rewritten.
        wait: Seconds to wait for a lock another live run holds.
        use_flock: Use ``flock`` where available (False: the ``O_EXCL`` fallback).

    Raises:
        OutputError: The lock cannot be created, or another run held it for ``wait`` s.
    """
    path = Path(path)
    lock = lock_file(path)
    deadline = time.monotonic() + wait
    use_flock = use_flock and fcntl is not None
    while True:
        fd = _try_lock(lock, use_flock)
        if fd is not None:
            break
        if time.monotonic() > deadline:
            raise OutputError(
                f"{lock}: {path} is locked by {_holder(lock)} (another `placement optimize` "
                f"writing it) for more than {wait:g} s; fix: wait for it to finish, or delete "
                "the lock file if no run is writing"
            )
        time.sleep(0.05)
    try:
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()} {socket.gethostname()}\n".encode())
        yield lock
    finally:
        with suppress(OSError):
            os.unlink(lock)
        os.close(fd)  # after the unlink: a waiter that then locks the old file retries


def _try_lock(lock: Path, use_flock: bool) -> int | None:
    """The locked file's descriptor, or None when another live run holds it."""
    try:
        lock.parent.mkdir(parents=True, exist_ok=True)
        return _try_flock(lock) if use_flock else _try_exclusive(lock)
    except OSError as exc:
        raise OutputError(
            f"{lock}: cannot create the lock file: {exc.strerror}; fix: make the scene's "
            "folder writable, or write elsewhere with --output"
        ) from None


def _try_flock(lock: Path) -> int | None:
    fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        return None
    # The previous owner may have removed the file between our open and our flock: the
    # lock is ours only if the path still names the file we locked.
    try:
        if os.path.samestat(os.fstat(fd), os.stat(lock)):
            return fd
    except FileNotFoundError:
        pass
    os.close(fd)
    return None


def _try_exclusive(lock: Path) -> int | None:
    try:
        return os.open(lock, os.O_RDWR | os.O_CREAT | os.O_EXCL, 0o644)
    except FileExistsError:
        pass
    holder = _holder(lock).split()
    if holder[0] == "PID" and holder[1].isdigit() and not _pid_alive(int(holder[1])):
        # Stale: its owner died. Rename it away (atomic) and retry the O_EXCL create on
        # the next round. (Two runs finding one stale lock at the same instant is a
        # narrow race this fallback does not close; flock has none.)
        stale = lock.with_name(f"{lock.name}.stale.{os.getpid()}")
        with suppress(FileNotFoundError):
            os.replace(lock, stale)
            os.unlink(stale)
    return None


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


def write_outputs(
    scene: Scene,
    res: OptimizationResult,
    out: Path,
    result: Path,
    *,
    replace: bool = False,
    digest: str | None = None,
    lock_wait: float = LOCK_WAIT,
) -> Written:
    """Writes the scene, the placed MJCF and the result file; checks everything first.

    Concurrent runs cannot lose an update: the read-modify-write of ``out`` holds its
    lock (:func:`scene_lock`) and starts from the scene file as it is then, not as it was
    when the search began, so a placement another run wrote meanwhile moves into
    ``history:`` like any other; and the file must be unchanged (bytes, size, mtime,
    inode) just before the rename, or nothing is written.

    In place (``out`` is the scene file), a placement found worse than the stored one
    (re-evaluated now; equal within :data:`SAME_VALUE` counts as equal) is not written
    unless ``replace`` (refused: 'kept'). With ``out`` elsewhere it is written and
    :attr:`Written.note` says so.

    Args:
        scene: The scene as loaded when the search began.
        res: The result (its best placement is written).
        out: The scene file to write (the scene itself: in place).
        result: The result file.
        replace: Write even a worse placement in place.
        digest: The scene's :func:`scene_digest` when the search began (default: of
            ``scene`` now).
        lock_wait: Seconds to wait for another run's lock.

    Returns:
        What was written, or why nothing was (:attr:`Written.refused`: nothing written,
        on purpose; ``placement optimize`` exits 1).

    Raises:
        OutputError: A file cannot be written (nothing was renamed into place).
        SceneError: The scene's text cannot be edited in place.
    """
    mjcf = out.parent / f"{out.stem}.placed.xml"
    for p, what in ((out, "--output"), (mjcf, "placed MJCF"), (result, "--result")):
        check_output_file(p, what)
    digest = digest if digest is not None else scene_digest(scene)
    try:
        return _write_locked(scene, res, out, result, mjcf, replace, digest, lock_wait)
    except _Refused as why:
        return Written([], refused=why.kind, message=why.message)


def _write_locked(
    scene: Scene,
    res: OptimizationResult,
    out: Path,
    result: Path,
    mjcf: Path,
    replace: bool,
    digest: str,
    lock_wait: float,
) -> Written:
    in_place = out.resolve() == scene.file.resolve()
    with scene_lock(out, lock_wait):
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
        xml = placed_mjcf(current, res.best.stored, out.parent)
        payload = {
            **res.to_result_dict(),
            **scene_fields(result, out, scene_digest(written)),
            "budget": budget_dict(res),
        }
        # All three temporary files first; the renames only once every write succeeded
        # and the scene file is as it was read, so a failure or a concurrent edit leaves
        # the old scene, MJCF and result as they were.
        with ExitStack() as stack:
            tmps = [stack.enter_context(atomic_path(p)) for p in (mjcf, result, out)]
            _write(tmps[0], xml, mjcf)
            check_placed_mjcf(tmps[0], current, res)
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
            f"{final}: cannot write: {exc.strerror}; fix: choose a writable --output / --result"
        ) from None
