"""Faults of a batch: Ctrl-C, a killed batch resumed, a Dask worker dying mid-job.

The command line runs in its own session (process group), as under a terminal, so a
Ctrl-C (SIGINT to the group) reaches the workers too.
"""

from __future__ import annotations

import functools
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from fault_jobs import die_once

from placement.api import optimize
from placement.runs.batch import make_jobs, run_batch
from placement.scene.scene import load_scene

from conftest import ROOT

PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
# Jobs of about a second each, so that a batch is still running at its first result.
SLOW = ("--population", "20", "--generations", "10")
TINY = {"population": 10, "generations": 3, "evaluator": "batched", "robust": "none"}

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")


def _start(out: Path, *args: str) -> subprocess.Popen:
    cmd = [sys.executable, "-m", "placement.cli", "batch", str(PIPE), "--out", str(out), *args]
    return subprocess.Popen(
        cmd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
        start_new_session=True,
        # a terminal's Ctrl-C must reach it even if this test runs with SIGINT ignored
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )


def _results(out: Path) -> list[Path]:
    return sorted(out.glob("*.seed*.json")) if out.is_dir() else []


def _wait_for_result(proc: subprocess.Popen, out: Path, timeout: float = 180.0) -> None:
    end = time.monotonic() + timeout
    while not _results(out):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < end, "no result appeared"
        time.sleep(0.05)


def _group(pgid: int) -> list[int]:
    """Live (not zombie) processes of a process group."""
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z" and int(fields[2]) == pgid:
            pids.append(int(stat.parent.name))
    return pids


def _wait_group_gone(pgid: int, timeout: float = 15.0) -> None:
    end = time.monotonic() + timeout
    while _group(pgid):
        if time.monotonic() > end:
            left = _group(pgid)
            for pid in left:  # do not leave them running after a failed test
                os.kill(pid, signal.SIGKILL)
            pytest.fail(f"stray processes of the batch left: {left}")
        time.sleep(0.1)


def _check_files(out: Path) -> dict[str, dict]:
    """No temporary file, every result whole; {name: result}."""
    assert not [p.name for p in out.iterdir() if p.name.startswith(".")], "half-written files"
    results = {p.name: json.loads(p.read_text()) for p in _results(out)}
    for name, r in results.items():
        assert r["job_digest"] and "ammvr" in r, name
    return results


def _interrupt(out: Path, *args: str, workers: int = 2, may_finish: int = 0) -> None:
    """Ctrl-C at the first result; ``may_finish``: jobs that may still finish after the
    exit (a given scheduler's workers finish the task they run)."""
    proc = _start(out, "--seeds", "0-9", "--workers", str(workers), *SLOW, *args)
    try:
        _wait_for_result(proc, out)
        os.killpg(proc.pid, signal.SIGINT)
        t0 = time.monotonic()
        _, err = proc.communicate(timeout=60)
        took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == 130, err
    assert took < 15.0, f"took {took:.1f} s to stop"
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("placement: interrupted: "), err
    _wait_group_gone(proc.pid)
    before = sorted(p.name for p in out.iterdir())
    results = _check_files(out)
    summary = json.loads((out / "summary.json").read_text())
    assert [r["seed"] for r in summary] == list(range(10))
    done = {Path(r["result"]).name for r in summary if r["status"] == "ok"}
    assert done <= set(results) and len(set(results) - done) <= may_finish
    assert any(r["status"] == "cancelled" for r in summary), "queued jobs were cancelled"
    time.sleep(1.0 + 3 * may_finish)
    after = sorted(p.name for p in out.iterdir())
    assert set(before) <= set(after) and len(after) - len(before) <= may_finish, (before, after)
    _check_files(out)


def test_ctrl_c_stops_a_local_batch(tmp_path):
    _interrupt(tmp_path / "out")


def test_ctrl_c_stops_a_dask_local_batch(tmp_path):
    pytest.importorskip("distributed")
    _interrupt(tmp_path / "out", "--scheduler", "dask-local", workers=1)


@pytest.mark.slow
def test_ctrl_c_stops_a_batch_on_a_given_scheduler(tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, dashboard_address=":0", processes=True
    ) as cluster:
        _interrupt(tmp_path / "out", "--scheduler", cluster.scheduler_address, may_finish=2)


def test_killed_batch_resumes_without_losing_or_repeating_a_job(tmp_path):
    out = tmp_path / "out"
    args = ("--seeds", "0-3", "--workers", "1", *SLOW, "--json")
    proc = _start(out, *args)
    try:
        _wait_for_result(proc, out)
        os.kill(proc.pid, signal.SIGKILL)  # the batch only: its workers must follow
        proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    _wait_group_gone(proc.pid)
    finished = {p.name: p.read_bytes() for p in _results(out)}
    assert 1 <= len(finished) < 4, "killed mid-way"

    again = _start(out, *args)
    stdout, err = again.communicate(timeout=300)
    assert again.returncode == 0, err
    assert f"skipping {len(finished)} of 4 jobs" in err
    rows = json.loads(stdout)
    assert sorted(r["seed"] for r in rows) == list(range(4)), "each job once"
    for r in rows:
        name = Path(r["result"]).name
        assert r["status"] == ("skipped" if name in finished else "ok"), r
    assert json.loads((out / "summary.json").read_text()) == rows
    results = _check_files(out)
    assert len(results) == 4
    for name, data in finished.items():
        assert (out / name).read_bytes() == data, f"{name} was run again"


def test_dask_worker_that_dies_mid_job_is_retried(tmp_path):
    pytest.importorskip("distributed")
    markers = tmp_path / "markers"
    markers.mkdir()
    jobs = make_jobs([PIPE], seeds=[3], out_dir=tmp_path / "out", overrides=TINY)
    runner = functools.partial(die_once, str(markers))
    (row,) = run_batch(jobs, scheduler="dask-local", workers=1, runner=runner)
    assert (markers / "pipe_weld_puma560.ga.seed3.json.died").exists(), "the worker died"
    assert [p.name for p in (tmp_path / "out").iterdir()] == [jobs[0].out.name]
    single = optimize(load_scene(PIPE), method="ga", seed=3, **TINY)
    assert row["status"] == "ok", row
    assert row["ammvr"] == single.best.evaluation.ammvr
    assert json.loads(jobs[0].out.read_text())["ammvr"] == row["ammvr"]
