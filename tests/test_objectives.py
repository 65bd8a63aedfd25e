"""optimizer.objective: cycle_time (issue 17 item 2): the fastest base, beside the
AMMVR-optimal one."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from placement.errors import OptionError, SceneError
from placement.fitness.evaluation import evaluate
from placement.fitness.time_optimal import placements_of, traversal
from placement.scene.optimizer_section import optimizer_from_dict
from placement.scene.result import result_dict
from placement.scene.scene import load_scene
from placement.search import objectives
from placement.search.objectives import cycle_time_of
from placement.search.optimize import optimize, with_options

ROOT = Path(__file__).resolve().parents[1]
CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"
LONG_BEST = 2.7050
"""T [s] of the best base a long search found on the cut scene (objective cycle_time,
samples 5000, starts 10, local_iterations 40, seed 0: 882 placements timed, 511 s; measured
once, docs/method.md). The test's budget (500 samples, 3 starts) found 2.7123 s."""


def test_objective_setting():
    cfg = optimizer_from_dict({"objective": "cycle_time"}, Path("s.yaml"))
    assert cfg.objective == "cycle_time"
    assert optimizer_from_dict({}, Path("s.yaml")).objective == "ammvr"  # the paper's
    with pytest.raises(SceneError, match=r"optimizer\.objective.*cycle_time"):
        optimizer_from_dict({"objective": "speed"}, Path("s.yaml"))
    with pytest.raises(OptionError, match="objective"):
        with_options(cfg, objective="fast")


def test_cycle_time_of_sums_the_paths_and_is_inf_when_infeasible():
    scene = load_scene(ROOT / "scenes" / "cut_two_holes_puma560.yaml")
    ev = evaluate(scene)
    parts = [
        traversal(p, x).time for p, x in zip(scene.paths, placements_of(scene, ev), strict=True)
    ]
    assert len(parts) == 2
    assert cycle_time_of(scene, ev) == pytest.approx(sum(parts))
    bad = evaluate(scene, np.zeros(scene.robot.n))
    assert not bad.feasible and cycle_time_of(scene, bad) == math.inf


def test_small_search_is_never_slower_than_the_ammvr_answer(monkeypatch):
    monkeypatch.setattr(objectives, "FINALISTS", 1)
    scene = load_scene(CUT)
    cfg = with_options(
        scene.optimizer, objective="cycle_time", samples=200, starts=2, local_iterations=2
    )
    res = optimize(scene, cfg)
    o = res.objective
    assert o["objective"] == "cycle_time" and o["timed"] >= 3
    assert o["time_optimal_time"] <= o["ammvr_optimal"]["time_optimal_time"]
    # The answer is what the result says it is: its own T and AMMVR.
    assert cycle_time_of(scene, res.best.evaluation) == pytest.approx(o["time_optimal_time"])
    assert res.best.evaluation.ammvr == pytest.approx(o["ammvr"])
    assert result_dict(res)["objective"] == o
    # The paper's objective leaves the result as it was.
    plain = optimize(
        scene, with_options(scene.optimizer, samples=200, starts=2, local_iterations=2)
    )
    assert plain.objective is None
    assert o["ammvr_optimal"]["ammvr"] == pytest.approx(plain.best.evaluation.ammvr)


@pytest.mark.slow
def test_cli_cycle_time_objective_on_a_scene_where_the_optima_differ(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "placement.cli", "optimize", str(CUT), "--objective",
         "cycle_time", "--samples", "500", "--starts", "3", "--output",
         str(tmp_path / "o.yaml"), "--result", str(tmp_path / "o.json"), "--quiet"],
        cwd=ROOT, capture_output=True, text=True, timeout=1800,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    o = json.loads((tmp_path / "o.json").read_text())["objective"]
    t, t_ammvr = o["time_optimal_time"], o["ammvr_optimal"]["time_optimal_time"]
    assert t <= 0.9 * t_ammvr  # the optima differ: the AMMVR base is >10 % slower
    assert o["ammvr"] < o["ammvr_optimal"]["ammvr"]  # and the fast base has a lower AMMVR
    assert t <= LONG_BEST / 0.99  # >= 99 % as good as the long search's best
    lines = [
        x for x in out.stdout.splitlines() if x.lstrip().startswith(("objective", "the AMMVR"))
    ]
    assert len(lines) == 2 and f"{t:.3f} s" in lines[0] and f"{t_ammvr:.3f} s" in lines[1]
    # The written scene reproduces the answer's time.
    ev = evaluate(load_scene(tmp_path / "o.yaml"))
    assert cycle_time_of(load_scene(tmp_path / "o.yaml"), ev) == pytest.approx(t, rel=1e-6)
