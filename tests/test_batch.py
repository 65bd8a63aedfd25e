"""Batch runs: a local process pool and Dask give the results of single optimize runs."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from placement.api import optimize
from placement.runs.batch import make_jobs, run_batch
from placement.scene.scene import load_scene

from conftest import ROOT

PAPER = ROOT / "scenes" / "paper_puma560.yaml"
SMALL = {"population": 16, "generations": 4, "evaluator": "batched"}


@pytest.fixture(scope="module")
def local(tmp_path_factory):
    out = tmp_path_factory.mktemp("batch")
    jobs = make_jobs([PAPER], seeds=[2, 4], methods=["ga", "de"], out_dir=out, overrides=SMALL)
    return jobs, run_batch(jobs, scheduler="local", workers=2)


def test_local_batch_equals_single_runs(local):
    jobs, rows = local
    assert [(r["method"], r["seed"]) for r in rows] == [("ga", 2), ("ga", 4), ("de", 2), ("de", 4)]
    scene = load_scene(PAPER)
    compared = 0
    for job, row in zip(jobs, rows, strict=True):
        single = optimize(scene, method=job.method, seed=job.seed, **SMALL)
        assert row["feasible"] and single.feasible, "every job of this budget finds a placement"
        saved = json.loads(job.out.read_text())
        assert saved["ammvr"] == row["ammvr"] == single.best.evaluation.ammvr > 0
        assert saved["q_start"] == single.to_result_dict()["q_start"]
        compared += 1
    assert compared == 4


def test_dask_local_cluster_gives_the_same_results(local, tmp_path):
    pytest.importorskip("dask.distributed")
    _jobs, rows = local
    again = make_jobs(
        [PAPER], seeds=[2, 4], methods=["ga", "de"], out_dir=tmp_path, overrides=SMALL
    )
    dask_rows = run_batch(again, scheduler="dask-local", workers=2)
    for a, b in zip(rows, dask_rows, strict=True):
        assert (a["method"], a["seed"], a["ammvr"]) == (b["method"], b["seed"], b["ammvr"])


def _cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "placement.cli", "batch", *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )


def test_batch_errors_are_one_line(tmp_path):
    for args in (
        ("missing.yaml",),
        (str(PAPER), "--seeds", "a-b"),
        (str(PAPER), "--method", "pso"),
        (str(PAPER), "--scheduler", "tcp://127.0.0.1:9", "--out", str(tmp_path)),
    ):
        out = _cli(*args)
        assert out.returncode == 2, (args, out.stderr)
        assert out.stderr.startswith("placement: error:") and "Traceback" not in out.stderr
        assert len(out.stderr.strip().splitlines()) == 1, out.stderr
