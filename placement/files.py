"""Output files: atomic writes (a temporary file in the same folder, then a rename), the
checks of an output path before the work starts, and the one conversion of values to JSON.

A reader never sees a half-written scene, result or video, even if the writer dies: the
old file or the whole new one is there. A symbolic link is written through (its target is
replaced, the link stays); a replaced file keeps its mode, and a read-only one is not
replaced unless forced. An output that names an input of the same run, or another output,
is refused before the work (:func:`refuse_clashes`). Every failure to write is an
:class:`~placement.errors.OutputError` naming the path (one line; the command line turns
it into exit code 2). This module is a leaf: it imports only :mod:`placement.errors`.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from placement.errors import OutputError


def _reason(exc: OSError) -> str:
    return exc.strerror or exc.__class__.__name__


def _first_existing(path: Path) -> Path:
    """``path`` or its nearest ancestor that exists (the current folder at worst)."""
    p = path
    while not p.exists() and p != p.parent:
        p = p.parent
    return p


def _probe(folder: Path) -> str | None:
    """Why a file cannot be created in ``folder`` (an existing folder), or None.

    Creates and removes a temporary file: ``os.access`` is no answer for root (it ignores
    the permission bits) nor for read-only or virtual file systems.
    """
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".placement-probe-")
    except OSError as exc:
        return _reason(exc)
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(tmp)
    return None


def written_path(path: str | Path) -> Path:
    """The file a write to ``path`` replaces: a symbolic link's target (followed to the
    end), else ``path`` itself."""
    path = Path(path)
    return Path(os.path.realpath(path)) if path.is_symlink() else path


def read_only(path: str | Path) -> bool:
    """Whether the existing file ``path`` has no write permission bit set (``chmod 444``).

    The mode bits, not ``os.access``: root may write any file, but a read-only mode says
    the owner wants it kept.
    """
    try:
        return os.stat(path).st_mode & 0o222 == 0
    except OSError:
        return False


def _read_only_error(path: Path, what: str | None, force_name: str | None) -> OutputError:
    mode = os.stat(path).st_mode & 0o7777
    where = f"{what}: {path}" if what else str(path)
    forced = f", or pass {force_name} to replace it (its mode is kept)" if force_name else ""
    return OutputError(
        f"{where}: is read-only (mode {mode:04o}); fix: make it writable (chmod u+w) or "
        f"choose another path{forced}"
    )


def check_output_file(
    path: str | Path, what: str, *, force: bool = False, force_name: str | None = None
) -> Path:
    """Checks, before any work, that ``path`` can be written as a file.

    The path must not be a folder; its folder must exist or be creatable (its nearest
    existing ancestor a folder) and writable; an existing read-only file (no write bit,
    :func:`read_only`) is refused unless ``force``. A symbolic link is checked as its
    target. Nothing is created.

    Args:
        path: The file to be written.
        what: The argument, flag or role for the message, e.g. ``output`` or ``-o``.
        force: Accept a read-only file (it will be replaced, its mode kept).
        force_name: How the caller's user forces it, for the fix (``--force``); None:
            the caller cannot (the fix names only the other remedies).

    Returns:
        ``path`` as a :class:`Path`.

    Raises:
        OutputError: One line naming the path, what is wrong and the fix.
    """
    path = Path(path)
    target = written_path(path)
    if target.is_dir():
        raise OutputError(f"{what}: {path}: is a folder; fix: give a file path to {what}")
    if not force and target.exists() and read_only(target):
        raise _read_only_error(target, what, force_name)
    _check_folder(target.parent, what, path)
    return path


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:  # one does not exist (yet): compare the resolved names
        return os.path.realpath(a) == os.path.realpath(b)


def refuse_clashes(
    outputs: dict[str, str | Path],
    inputs: dict[str, str | Path],
    *,
    allowed: frozenset[tuple[str, str]] | set[tuple[str, str]] = frozenset(),
) -> None:
    """Refuses, before the work, an output that names an input or another output.

    Files are compared as the file system sees them (symbolic and hard links, ``..``
    and relative spellings resolved).

    Args:
        outputs: The files a run will write, by role (``result``), in order.
        inputs: The files it reads, by role (``the scene``).
        allowed: (output role, input role) pairs that may be one file (a scene written
            in place).

    Raises:
        OutputError: ``<role>: <path> is also <other role> (<path>)``, with the fix.
    """
    named = list(outputs.items())
    for i, (role, path) in enumerate(named):
        for other, opath in [*inputs.items(), *named[:i]]:
            if (role, other) in allowed or not _same_file(Path(path), Path(opath)):
                continue
            kind = "an input" if other in inputs else "another output"
            raise OutputError(
                f"{role}: {path} is also {other} ({opath}), {kind} of this run; nothing "
                f"written; fix: give the {role} another file name"
            )


def check_output_folder(path: str | Path, what: str) -> Path:
    """Checks, before any work, that files can be written into the folder ``path``.

    The folder must exist or be creatable (its nearest existing ancestor a folder) and be
    writable. Nothing is created.

    Raises:
        OutputError: One line naming the path, what is wrong and the fix.
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputError(f"{what}: {path}: is a file, not a folder; fix: give a folder")
    _check_folder(path, what, path)
    return path


def _check_folder(folder: Path, what: str, target: Path) -> None:
    existing = _first_existing(folder)
    if not existing.is_dir():
        raise OutputError(
            f"{what}: {target}: {existing} is a file, not a folder; fix: choose another path"
        )
    why = _probe(existing)
    if why is None:
        return
    if existing == folder:
        problem = f"cannot write into {folder}: {why}"
    else:
        problem = f"cannot create {folder} in {existing}: {why}"
    raise OutputError(f"{what}: {target}: {problem}; fix: choose a writable folder")


@contextlib.contextmanager
def atomic_path(
    path: str | Path, suffix: str | None = None, *, force: bool = False
) -> Iterator[Path]:
    """Yields a temporary path next to ``path``; renames it onto ``path`` on success.

    The new file gets the mode of the file it replaces (else the umask's default). A
    symbolic link is written through: the temporary file is made beside its target and
    renamed onto it, so the link stays a link.

    Args:
        path: The final file.
        suffix: Suffix of the temporary file (default: that of ``path``, so tools that
            pick a format by extension, such as ffmpeg, still work).
        force: Replace a read-only file (else refused before anything is written).

    Raises:
        OutputError: ``path`` is read-only (without ``force``), the folder cannot be
            created, the file cannot be written or renamed (an ``OSError`` while the
            body writes the temporary file included); the temporary file is removed and
            ``path`` is left as it was.
    """
    path = written_path(path)
    if not force and path.exists() and read_only(path):
        raise _read_only_error(path, None, "force=True")
    tmp: str | None = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(
            dir=path.parent,
            prefix=f".{path.name}.",
            suffix=suffix if suffix is not None else path.suffix,
        )
        os.close(fd)
        # mkstemp makes the file 0600: give it the target's mode, or the umask's default.
        if path.exists():
            os.chmod(tmp, path.stat().st_mode & 0o7777)
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        yield Path(tmp)
        os.replace(tmp, path)
    except OutputError:
        raise
    except OSError as exc:
        raise OutputError(
            f"{path}: cannot write: {_reason(exc)}; fix: choose a writable path"
        ) from None
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)


def write_text_atomic(path: str | Path, text: str, *, force: bool = False) -> None:
    """Writes ``text`` to ``path`` atomically (UTF-8); :class:`OutputError` on failure
    (``force``: replace a read-only file, see :func:`atomic_path`)."""
    with atomic_path(path, force=force) as tmp:
        tmp.write_text(text, encoding="utf-8")


def json_ready(x: Any) -> Any:
    """numpy values to JSON-ready Python values; NaN and inf become None."""
    if isinstance(x, dict):
        return {str(k): json_ready(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [json_ready(v) for v in x]
    if isinstance(x, np.ndarray):
        return json_ready(x.tolist())
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float) and not np.isfinite(x):
        return None  # JSON has no inf / nan
    return x
