"""Figures of Section 6: files exist and are real, non-constant images."""

from __future__ import annotations

from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pytest

from placement.cli.main import main
from placement.fitness.evaluation import evaluate
from placement.scene.result import save_result
from placement.scene.scene import load_scene
from placement.sim.plots import plot_placements, plot_result, slug

ROOT = Path(__file__).resolve().parents[1]
PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
DQ = np.array([0.0, 0.0, 0.0, 0.3, -0.2, 0.0])
EXPECTED = {
    "deviation.png",
    "mvr_initial_best.png",
    "mvr_optimum.png",
    "convergence.png",
    "joint_angles.png",
    "joint_speeds.png",
    "max_min_variation.png",
    "tcp_speed.png",
    "twist.png",
}


@pytest.fixture(scope="module")
def result():
    scene = load_scene(PIPE)
    before = evaluate(scene, dense=False)
    after = evaluate(scene, before.q_start + DQ, dense=False)
    res = {
        "scene": str(PIPE),
        "method": "ga",
        "seed": 0,
        "feasible": True,
        "ammvr": after.ammvr,
        "q_start": after.q_start.tolist(),
        "base": {"pos": after.base_pos.tolist(), "quat": after.base_quat.tolist()},
        "nodes": [n.to_dict() for n in after.nodes],
        "initial_best": {
            "ammvr": before.ammvr,
            "q_start": before.q_start.tolist(),
            "base": {"pos": before.base_pos.tolist(), "quat": before.base_quat.tolist()},
        },
        "history": {
            "best": [before.ammvr, 0.42, after.ammvr],
            "mean": [0.1, 0.2, 0.3],
            "feasible_share": [0.2, 0.4, 0.5],
        },
    }
    return scene, res


def _assert_images(files: list[Path]) -> None:
    for f in files:
        assert f.is_file() and f.stat().st_size > 0
        img = mpimg.imread(f)
        assert img.ndim == 3 and min(img.shape[:2]) > 100
        assert img[..., :3].std() > 0.01, f"{f.name} is blank"


def test_plot_result_writes_every_figure(result, tmp_path):
    scene, res = result
    files = plot_result(scene, res, tmp_path / "figs")
    assert {f.name for f in files} == EXPECTED
    _assert_images(files)
    assert not [p for p in (tmp_path / "figs").iterdir() if p.name.startswith(".")]


def test_plot_without_history_or_initial_best(result, tmp_path):
    scene, res = result
    bare = {k: v for k, v in res.items() if k not in ("history", "initial_best")}
    files = plot_result(scene, bare, tmp_path)
    names = {f.name for f in files}
    assert "convergence.png" not in names and "mvr_initial_best.png" not in names
    assert "mvr_optimum.png" in names


def test_infeasible_evaluations_are_refused(result, tmp_path):
    scene, _ = result
    bad = evaluate(scene, np.zeros(6))
    with pytest.raises(ValueError, match="none is feasible"):
        plot_placements(scene, {"zero": bad}, tmp_path)


def test_slug():
    assert slug("initial best") == "initial_best"
    assert slug("  GA (seed 3)!") == "ga_seed_3"


def test_cli_plot_scene_and_result(result, tmp_path, capsys):
    _, res = result
    out = tmp_path / "scene_figs"
    assert main(["plot", str(PIPE), "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert printed.count("wrote") == 7  # no history, one placement
    _assert_images(sorted(out.glob("*.png")))
    path = tmp_path / "res.json"
    save_result(path, res)
    assert main(["plot", str(path), "-o", str(tmp_path / "r")]) == 0
    assert {p.name for p in (tmp_path / "r").glob("*.png")} == EXPECTED
    assert main(["plot", str(tmp_path / "missing.json")]) == 2
    assert "not found" in capsys.readouterr().err
