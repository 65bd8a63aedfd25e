"""An exclusive lock on a file about to be rewritten, that a dead owner never keeps.

:func:`file_lock` holds ``.<name>.lock`` next to the file while a read-modify-write runs
(``placement optimize`` writing a scene back). With ``fcntl`` (POSIX) the lock file is
locked by ``flock``, which the kernel releases when the owner dies, so a lock file left by
a killed run never blocks; elsewhere it is created with ``O_EXCL`` and holds the owner's
PID, and a lock file whose PID no longer runs is stale and taken over. A leaf module: it
imports only :mod:`placement.errors`.
"""

from __future__ import annotations

import os
import socket
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

try:
    import fcntl
except ImportError:  # not POSIX: O_EXCL lock files with a PID check instead
    fcntl = None  # type: ignore[assignment]

from placement.errors import OutputError

__all__ = ["LOCK_WAIT", "file_lock", "lock_file"]

LOCK_WAIT = 60.0
"""Seconds a writer waits for another run's lock on the same file before giving up
(a write-back holds it for about a second)."""


def lock_file(path: str | Path) -> Path:
    """The lock file of ``path``: ``.<name>.lock`` in the folder of the file it names.

    A symbolic link is followed, so every link to one file shares the target's lock.
    """
    path = Path(os.path.realpath(path))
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
def file_lock(
    path: str | Path, wait: float = LOCK_WAIT, *, use_flock: bool = True
) -> Iterator[Path]:
    """Holds the exclusive lock of the file ``path`` while the body runs.

    The lock is the file :func:`lock_file` ``(path)``, holding the owner's PID. With
    ``fcntl`` (POSIX) it is locked by ``flock``, which the kernel releases when the
    owner dies, so a lock file left behind by a killed run never blocks. Elsewhere
    (``use_flock=False``) it is created with ``O_EXCL``; a lock file whose PID is no
    longer running is stale and is taken over. The file is removed on release.

    Args:
        path: The file about to be rewritten (a scene, for the write-back).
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
                f"{lock}: {path} is locked by {_holder(lock)} (another run writing it) for "
                f"more than {wait:g} s; fix: wait for it to finish, or delete the lock file "
                "if no run is writing"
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
            f"{lock}: cannot create the lock file: {exc.strerror}; fix: make the folder "
            "writable, or write the file elsewhere"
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
