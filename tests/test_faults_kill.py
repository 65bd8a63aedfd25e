"""Every file the tool writes survives its writer being killed (issue 18, fault injection).

For each writer (the scene write-back with its placed MJCF and result file, a result file,
the batch summary, a video, a poster, a plot, a placement map's grids and PNG),
tests/fault_writer.py forks writes of two versions and SIGKILLs them at random (seeded)
points: anywhere in the write, or while a temporary file is being written. After every
kill each file must hold the old bytes or a whole new version (never a torn or mixed
file), and the scene's lock must be free at once (the kernel releases a dead process's
flock). The default run kills a few writes per writer; the slow run at least 50.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HARNESS = ROOT / "tests" / "fault_writer.py"
ENV = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
WRITERS = ("scene", "result", "batch", "poster", "plot", "map", "render")
DEFAULT = ("scene", "batch")  # the scene's write-back writes a result and an MJCF too


def kill_writes(writer: str, folder: Path, kills: int, seed: int) -> dict:
    proc = subprocess.run(
        [sys.executable, str(HARNESS), writer, str(folder), str(seed), str(kills)],
        cwd=ROOT, env=ENV, capture_output=True, text=True, timeout=3600,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def check(report: dict, kills: int, files: int) -> None:
    assert report["torn"] == 0, report["problems"]
    assert report["kills"] == kills, report
    assert report["checked"] == report["attempts"] * files  # every file after every write
    if report["writer"] == "scene":
        assert report["lock"] == report["attempts"]  # taken at once after every kill


pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="the harness forks (POSIX)")

FILES = {"scene": 3, "result": 1, "batch": 2, "poster": 1, "plot": 1, "map": 3, "render": 1}


@pytest.mark.parametrize("writer", DEFAULT)
def test_a_killed_writer_leaves_the_old_file_or_the_whole_new_one(tmp_path, writer):
    """A few kills of the write-back (scene, placed MJCF, result file) and of the batch
    summary (the slow run below: 50 of each writer)."""
    report = kill_writes(writer, tmp_path / writer, kills=3, seed=18)
    check(report, 3, FILES[writer])


@pytest.mark.slow
@pytest.mark.parametrize("writer", WRITERS)
def test_fifty_kills_per_writer(tmp_path, writer):
    """At least 50 kills per writer, a good share of them while a temporary file is
    being written (the rest anywhere: while computing, between renames)."""
    report = kill_writes(writer, tmp_path / writer, kills=50, seed=1018)
    check(report, 50, FILES[writer])
    assert report["mid_write"] >= 10, report
