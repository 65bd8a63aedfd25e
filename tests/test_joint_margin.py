"""checks.joint_margin_deg (issue 17 item 4): the fitness keeps off the joint limits, the
validation and the summary report the true distances."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from placement.errors import SceneError
from placement.fitness.batched import BatchedEvaluator
from placement.fitness.evaluation import evaluate
from placement.geometry.pose import Pose
from placement.scene.joint_margin import format_margin, smallest_margin, true_limits
from placement.scene.scene import load_scene

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "scenes" / "paper_puma560.yaml"
PAPER_MARGIN_DEG = 3.45
"""The shipped paper placement's smallest distance to a joint limit (joint 5 at s = L)."""


def _scene(tmp_path: Path, margin_deg: float | str, name: str = "m.yaml") -> Path:
    text = PAPER.read_text().replace("../models/", f"{ROOT}/models/")
    text = text.replace(
        "deviation_margin: 0.9}", f"deviation_margin: 0.9, joint_margin_deg: {margin_deg}}}"
    )
    text = "\n".join(line for line in text.splitlines() if not line.startswith("workcell"))
    out = tmp_path / name
    out.write_text(text)
    return out


def _batched_feasible(scene) -> bool:
    ev = evaluate(scene)
    base = Pose.from_quat(ev.base_pos, ev.base_quat)
    res = BatchedEvaluator(scene).evaluate(
        ev.q_start[None, :], Pose(base.pos[None], base.rot[None])
    )
    return bool(res.feasible[0])


def test_margin_narrows_the_fitness_in_both_evaluators(tmp_path):
    paper = load_scene(PAPER)
    m = smallest_margin(paper, evaluate(paper))
    assert math.degrees(m.margin) == pytest.approx(PAPER_MARGIN_DEG, abs=0.01)
    assert m.joint == 4 and m.s == pytest.approx(paper.path.length)
    verdicts = {}
    for deg in (3.0, 4.0):
        scene = load_scene(_scene(tmp_path, deg, f"m{deg}.yaml"))
        np.testing.assert_allclose(scene.robot.lower, paper.robot.lower + math.radians(deg))
        np.testing.assert_allclose(scene.robot.upper, paper.robot.upper - math.radians(deg))
        np.testing.assert_array_equal(scene.full_robot.lower, paper.robot.lower)
        ev = evaluate(scene)
        verdicts[deg] = (ev.feasible, _batched_feasible(scene))
        if not ev.feasible:
            assert ev.failure.check == "joint_limit"
        # The true distance is reported whatever the margin.
        assert math.degrees(smallest_margin(scene, evaluate(paper)).margin) == pytest.approx(
            PAPER_MARGIN_DEG, abs=0.01
        )
    assert verdicts == {3.0: (True, True), 4.0: (False, False)}


def test_true_limits_and_errors(tmp_path):
    scene = load_scene(_scene(tmp_path, 4))
    full = true_limits(scene)
    np.testing.assert_array_equal(full.robot.lower, scene.full_robot.lower)
    paper = load_scene(PAPER)
    assert true_limits(paper) is paper  # no margin: the same problem
    with pytest.raises(SceneError, match=r"joint_margin_deg.*no range for joint"):
        load_scene(_scene(tmp_path, 200, "big.yaml"))
    with pytest.raises(SceneError, match="joint_margin"):
        load_scene(_scene(tmp_path, -1, "neg.yaml"))
    line = format_margin(smallest_margin(paper, evaluate(paper)), math.radians(2))
    assert line.startswith("margin      3.45 deg") and "joint 5" in line and "s = 4.995" in line


@pytest.mark.slow
def test_optimize_keeps_the_margin_and_prints_it(tmp_path):
    src = _scene(tmp_path, 5)
    out = subprocess.run(
        [sys.executable, "-m", "placement.cli", "optimize", str(src), "--samples", "2000",
         "--starts", "3", "--output", str(tmp_path / "o.yaml"), "--result",
         str(tmp_path / "o.json"), "--quiet"],
        cwd=ROOT, capture_output=True, text=True, timeout=900,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    line = next(x for x in out.stdout.splitlines() if x.startswith("margin"))
    assert float(line.split()[1]) >= 5.0 - 1e-6
    assert "checks.joint_margin_deg 5" in line
