"""The command line: evaluate's output, JSON fields, exit codes, one-line user errors."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest
import yaml

from conftest import ROOT

PAPER = ROOT / "scenes" / "paper_puma560.yaml"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "placement.cli", *args], capture_output=True, text=True, cwd=ROOT
    )


def test_evaluate_prints_the_report():
    out = run("evaluate", str(PAPER))
    assert out.returncode == 0, out.stderr
    for word in ("AMMVR", "feasible   yes", "nodes", "deviation", "node    s [m]"):
        assert word in out.stdout


def test_evaluate_json_uses_the_public_field_names():
    out = run("evaluate", str(PAPER), "--json")
    d = json.loads(out.stdout)
    for key in ("feasible", "ammvr", "reason", "base_pos", "base_quat", "nodes"):
        assert key in d
    assert {"s", "q", "dq_ds", "qdot", "mvr"} <= set(d["nodes"][0])
    assert d["feasible"] and d["ammvr"] > 0 and len(d["base_quat"]) == 4


def test_infeasible_start_exits_1_with_the_reason():
    out = run("evaluate", str(PAPER), "--q-start", "0 0 0 0 0 0")
    assert out.returncode == 1
    assert "INFEASIBLE" in out.stdout


def test_user_mistakes_exit_2_with_one_line_and_no_traceback(tmp_path):
    bad = tmp_path / "bad.yaml"
    raw = yaml.safe_load(PAPER.read_text())
    raw["tolerance"] = {"position_mm": "one"}
    bad.write_text(yaml.safe_dump(raw))
    for args in (
        ("evaluate", str(bad)),
        ("evaluate", str(tmp_path / "missing.yaml")),
        ("evaluate", str(PAPER), "--q-start", "1 2"),
    ):
        out = run(*args)
        assert out.returncode == 2, args
        assert "Traceback" not in out.stderr
        assert len(out.stderr.strip().splitlines()) == 1
        assert out.stderr.startswith("placement: error:")


# --- one command's I/O (issue 11) ---------------------------------------------------------

ENV = {**os.environ, "PYTHONPATH": str(ROOT), "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}


def test_a_reader_closing_the_pipe_early_ends_the_command_quietly(tmp_path):
    # `placement evaluate SCENE --json | head`: the reader is gone before the JSON is out.
    p = subprocess.Popen(
        [sys.executable, "-m", "placement.cli", "evaluate", str(PAPER), "--json"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=tmp_path, env=ENV,
    )  # fmt: skip
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 141  # 128 + SIGPIPE, as a shell reports it
    assert err == ""  # no traceback, no "Exception ignored ... BrokenPipeError"


def test_an_unwritable_output_is_one_line_and_exit_2_in_a_real_process(tmp_path):
    (tmp_path / "file").write_text("a regular file\n")
    out = subprocess.run(
        [sys.executable, "-m", "placement.cli", "render", str(PAPER), "-o",
         str(tmp_path / "file" / "x.mp4")],
        capture_output=True, text=True, cwd=tmp_path, env=ENV,
    )  # fmt: skip
    assert out.returncode == 2 and out.stdout == ""
    assert "Traceback" not in out.stderr and len(out.stderr.strip().splitlines()) == 1
    assert "-o: " in out.stderr and "file is a file, not a folder" in out.stderr


def test_optimize_help_documents_write_back_locking_and_exit_codes(capsys):
    from placement.cli.main import main

    with pytest.raises(SystemExit):
        main(["optimize", "--help"])
    text = capsys.readouterr().out
    words = ("--replace", ".<scene>.lock", "1e-9", "exits 130", "digest", "--quiet")
    # ... and what it does when the best placement fails validation, or every one does.
    words += ("other basins", "speed.duration", "blend_mm: 20")
    for word in words:
        assert word in text, word


@pytest.mark.slow
def test_the_readme_first_command_does_not_warn(tmp_path):
    # `placement optimize scenes/paper_puma560.yaml --output results/paper_puma560.yaml`:
    # the search finds the stored placement again (to ~1e-15): no "better than" warning.
    out = run(
        "optimize", str(PAPER), "--output", str(tmp_path / "paper.yaml"),
        "--result", str(tmp_path / "paper.json"),
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    assert "warning" not in out.stderr and "better than" not in out.stderr
