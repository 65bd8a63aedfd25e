"""The command line: evaluate's output, JSON fields, exit codes, one-line user errors."""

from __future__ import annotations

import json
import subprocess
import sys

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
