"""Batch runs: a local process pool and Dask give the results of single optimize runs."""

from __future__ import annotations

import csv
import functools
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from fault_jobs import die_once

from placement.api import optimize
from placement.cli.main import main as cli_main
from placement.errors import BatchError, OutputError
from placement.runs.batch import (
    SCHEDULERS,
    SUMMARY_FIELDS,
    check_out_dir,
    check_scheduler,
    make_jobs,
    parse_seeds,
    passed,
    run_batch,
    run_job,
    stored_row,
    up_to_date,
    write_summary,
)
from placement.scene.result import result_dict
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
        assert saved["q_start"] == result_dict(single)["q_start"]
        assert (
            row["validated"]
            == single.validation.summary()
            == (
                "passed"
                if saved["validation"]["passed"]
                else "failed: " + ", ".join(saved["validation"]["failed"])
            )
        )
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


def test_batch_errors_are_one_line(tmp_path, capsys):
    """One real process (what a shell sees), then the other mistakes in-process (the same
    main, without a Python start-up each)."""
    out = _cli("missing.yaml")
    assert out.returncode == 2, out.stderr
    assert out.stderr.startswith("placement: error:") and "Traceback" not in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1, out.stderr
    checked = 0
    for args in (
        (str(PAPER), "--seeds", "a-b"),
        (str(PAPER), "--method", "pso"),
        (str(PAPER), "--scheduler", "tcp://127.0.0.1:9", "--out", str(tmp_path)),
        (str(PAPER), "--scheduler", "foo", "--out", str(tmp_path)),
    ):
        assert cli_main(["batch", *args]) == 2, args
        err = capsys.readouterr().err
        assert err.startswith("placement: error:") and "Traceback" not in err, err
        assert len(err.strip().splitlines()) == 1, err
        checked += 1
    assert checked == 4


# ---------------------------------------------------------------- the checks before any work

PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
TINY = {"population": 10, "generations": 3, "evaluator": "batched", "robust": "none"}


def scene_copy(folder, name="weld", src=PIPE, **changes):
    """A copy of a shipped scene in ``folder`` (model paths made absolute), with changes."""
    raw = yaml.safe_load(src.read_text())
    raw["robot"]["model"] = str((src.parent / raw["robot"]["model"]).resolve())
    if raw.get("workcell", {}).get("model"):
        raw["workcell"]["model"] = str((src.parent / raw["workcell"]["model"]).resolve())
    raw.update(changes)
    path = folder / f"{name}.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


@pytest.mark.parametrize(
    ("text", "seeds"),
    [("0-4", [0, 1, 2, 3, 4]), ("1,3,7", [1, 3, 7]), ("0-2, 8", [0, 1, 2, 8]), ("5", [5])],
)
def test_seed_lists(text, seeds):
    assert parse_seeds(text) == seeds


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("5-1", ("runs backwards", "1-5")),
        ("0,0", ("seed 0 is given twice", "fix:")),
        ("0-3,2", ("seed 2 is given twice", "0-3")),
        ("a-b", ("not a seed list",)),
        ("1.5", ("not a seed list",)),
        ("0,,1", ("not a seed list",)),
        ("", ("not a seed list",)),
        ("-1", (">= 0",)),
    ],
)
def test_bad_seeds_are_one_line_errors_naming_the_argument(text, words):
    """The library names its argument (seeds), never the command line's flag."""
    with pytest.raises(BatchError) as err:
        parse_seeds(text)
    msg = str(err.value)
    assert msg.startswith("seeds:") and "fix:" in msg and "\n" not in msg, msg
    assert err.value.argument == "seeds" and "--" not in msg, msg
    for w in words:
        assert w in msg, msg


def test_make_jobs_refuses_duplicate_seeds(tmp_path):
    with pytest.raises(BatchError, match="seed 3 is given twice"):
        make_jobs([PIPE], seeds=[3, 3], out_dir=tmp_path, overrides=TINY)


@pytest.mark.parametrize("name", [*SCHEDULERS, "tcp://10.0.0.1:8786", "node7:8786"])
def test_schedulers_accepted(name):
    """The named schedulers and Dask addresses pass the check (it raises otherwise)."""
    assert check_scheduler(name) is None


@pytest.mark.parametrize("name", ["foo", "tcp:/x", "dask", "local2", ""])
def test_unknown_scheduler_lists_the_choices(name):
    with pytest.raises(BatchError) as err:
        check_scheduler(name)
    msg = str(err.value)
    assert msg.startswith("scheduler:") and ", ".join(SCHEDULERS) in msg and "tcp://" in msg


def test_out_dir_is_created_and_checked(tmp_path):
    assert check_out_dir(tmp_path / "a" / "b").is_dir()
    afile = tmp_path / "file"
    afile.write_text("x")
    for bad in (afile, afile / "sub", afile / "sub" / "deeper"):
        with pytest.raises(OutputError) as err:
            check_out_dir(bad)
        assert str(err.value).startswith(f"out_dir: {bad}:") and "is a file, not a folder" in str(
            err.value
        )
    assert not (afile.parent / "sub").exists()


def test_unwritable_out_dir(tmp_path):
    if os.access("/sys", os.W_OK) and not Path("/sys/placement-b").exists():
        try:
            Path("/sys/placement-b").mkdir()
        except OSError:
            pass
        else:
            Path("/sys/placement-b").rmdir()
            pytest.skip("/sys is writable here")
    with pytest.raises(OutputError) as err:
        check_out_dir("/sys/placement-b")
    assert str(err.value).startswith("out_dir: /sys/placement-b: cannot create the folder")


def test_cli_setup_errors_exit_2_before_any_job(tmp_path, capsys):
    afile = tmp_path / "file"
    afile.write_text("x")
    out = tmp_path / "out"
    for args, words in (
        (["--seeds", "5-1"], "--seeds: range 5-1"),
        (["--seeds", "0,0"], "--seeds: seed 0 is given twice"),
        (["--seeds", "x"], "--seeds:"),
        (["--scheduler", "foo"], "--scheduler: unknown 'foo'"),
        (["--workers", "0"], "--workers:"),
        (["--out", str(afile / "sub")], "is a file, not a folder"),
        (["--method", "ga", "ga"], "--method: 'ga' is given twice"),
    ):
        argv = ["batch", str(PIPE), "--population", "10", "--generations", "3"]
        argv += ["--out", str(out), *args] if "--out" not in args else args
        assert cli_main(argv) == 2, args
        err = capsys.readouterr().err
        assert err.startswith("placement: error: ") and words in err, (args, err)
        assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
        assert not list(tmp_path.rglob("*.seed*.json")), "no job ran"


# ---------------------------------------------------------------- reasons, failures, resume


def test_a_job_too_fast_for_any_placement_reports_the_fix_in_json_and_result(tmp_path, capsys):
    """A duration no placement can keep (0.05 s for the seam): the search under every
    limit finds nothing, the one searched again without the speed limits finds the best
    placement under the other checks, and the row says rejected, why, and the duration to
    set; the result file says the same."""
    scene = scene_copy(tmp_path, "rush", speed={"type": "constant", "duration": 0.05})
    out = tmp_path / "out"
    argv = ["batch", str(scene), "--seeds", "0", "--out", str(out), "--json"]
    assert cli_main([*argv, "--population", "10", "--generations", "3"]) == 1
    (row,) = json.loads(capsys.readouterr().out)
    assert row["status"] == "rejected" and row["validated"].startswith("failed: joint_speed")
    assert row["reason"] and "\n" not in row["reason"]
    assert "fix: speed.duration >=" in row["note"] and "(now 0.05 s)" in row["note"]
    saved = json.loads((out / "rush.ga.seed0.json").read_text())
    assert saved["validation"]["passed"] is False
    assert row["result"] == str(out / "rush.ga.seed0.json")
    summary = json.loads((out / "summary.json").read_text())
    assert summary == [row]
    with (out / "summary.csv").open() as f:
        (csv_row,) = list(csv.DictReader(f))
    assert csv_row["status"] == "rejected" and csv_row["reason"] == row["reason"]
    assert list(csv_row) == list(SUMMARY_FIELDS)


def test_failed_jobs_and_a_dying_worker_do_not_stop_the_others(tmp_path):
    good = scene_copy(tmp_path, "good")
    gone = scene_copy(tmp_path, "gone")
    markers = tmp_path / "markers"
    markers.mkdir()
    (markers / "good.ga.seed1.json.died").touch()  # this one has died already
    jobs = make_jobs([good, gone], seeds=[0, 1], out_dir=tmp_path / "out", overrides=TINY)
    gone.unlink()  # after the checks: each of its jobs fails in its worker
    # good seed 0 ends its worker once, its result half written
    rows = run_batch(jobs, workers=1, runner=functools.partial(die_once, str(markers)))
    assert [r["status"] for r in rows] == ["ok", "ok", "failed", "failed"]
    for r in rows[2:]:
        assert "gone.yaml" in r["reason"] and "\n" not in r["reason"], r["reason"]
        assert "Traceback" not in r["reason"] and r["result"] is None
    assert sorted(p.name for p in markers.iterdir()) == [
        "good.ga.seed0.json.died",
        "good.ga.seed1.json.died",
    ], "good seed 0 lost its first worker"
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "good.ga.seed0.json",
        "good.ga.seed1.json",
    ], "no temporary file left by the dead workers"
    scene = load_scene(good)
    for job, row in zip(jobs[:2], rows, strict=False):
        single = optimize(scene, method="ga", seed=job.seed, **TINY)
        assert (
            row["ammvr"] == single.best.evaluation.ammvr == json.loads(job.out.read_text())["ammvr"]
        )


def test_resume_skips_exactly_the_up_to_date_jobs(tmp_path):
    weld, other = scene_copy(tmp_path, "weld"), scene_copy(tmp_path, "other")
    out = tmp_path / "out"

    def jobs_of(scenes=(weld, other), **opts):
        return make_jobs(list(scenes), seeds=[0, 1], out_dir=out, overrides={**TINY, **opts})

    jobs = jobs_of()
    first = run_batch(jobs, workers=1)
    assert [r["status"] for r in first] == ["ok"] * 4
    for job in jobs:
        assert json.loads(job.out.read_text())["job_digest"] == job.digest
    again = run_batch(jobs, workers=1)  # nothing left to run: no worker starts
    assert [r["status"] for r in again] == ["skipped"] * 4
    assert [r["ammvr"] for r in again] == [r["ammvr"] for r in first]

    # The inputs that change a result: an option, the evaluator, the scene's problem ...
    assert up_to_date(jobs_of(population=12)) == {}
    assert up_to_date(jobs_of(evaluator="serial")) == {}
    raw = yaml.safe_load(other.read_text())
    other.write_text(
        yaml.safe_dump({**raw, "base": {"pos": [0.0, -0.6, 0.0], "quat": [1.0, 0.0, 0.0, 0.0]}})
    )
    assert sorted(up_to_date(jobs_of())) == [0, 1, 2, 3], "base: is not the problem"
    raw["path"]["curve"]["angle_deg"] = 100.0
    other.write_text(yaml.safe_dump(raw))
    assert sorted(up_to_date(jobs_of())) == [0, 1]

    # ... and a corrupt result file runs again; the up-to-date one is kept as it is.
    jobs[0].out.write_text('{"scene": "x", "method": ')
    kept = jobs[1].out.read_bytes()
    changed = jobs_of()
    rows = run_batch(changed, workers=1)
    assert [r["status"] for r in rows] == ["ok", "skipped", "ok", "ok"]
    assert rows[0]["ammvr"] == first[0]["ammvr"]
    assert jobs[1].out.read_bytes() == kept
    for job in changed:
        assert json.loads(job.out.read_text())["job_digest"] == job.digest
    assert changed[2].digest != jobs[2].digest


def test_a_job_none_of_whose_placements_passes_is_rejected_with_the_fix(tmp_path):
    """A batch job runs the workflow: on the S-curve too fast for the accelerations it
    writes its result with the verdict and the diagnosis, and its row says rejected, the
    checks that failed, and the duration to set (the CSV too)."""
    s_curve = ROOT / "tests" / "data" / "s_curve_fast.yaml"
    (job,) = make_jobs([s_curve], seeds=[0], methods=["multistart"], out_dir=tmp_path)
    row = run_job(job)
    assert row["status"] == "rejected" and row["feasible"] is True, row
    assert row["validated"].startswith("failed: joint_acceleration")
    assert "speed.duration >=" in row["note"] and "no placement found passes" in row["reason"]
    saved = json.loads(job.out.read_text())
    assert saved["validation"]["passed"] is False
    assert saved["validation"]["diagnosis"]["fixes"] == row["note"].split(" | ")
    assert stored_row(job)["validated"] == row["validated"], "a resumed row keeps the verdict"
    write_summary(tmp_path, [row])
    with (tmp_path / "summary.csv").open() as f:
        (csv_row,) = list(csv.DictReader(f))
    assert csv_row["validated"] == row["validated"] and csv_row["note"] == row["note"]
    assert not passed(row)
