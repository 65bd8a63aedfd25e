"""Figures of Section 6: each figure plots the evaluation's own data (its lines hold the
dense profile, the tolerances and the history), and its PNG shows the series' colours."""

from __future__ import annotations

from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pytest

from placement.cli.main import main
from placement.errors import ArgumentError
from placement.fitness.cycle_time import joint_accel_limits
from placement.fitness.evaluation import evaluate, evaluate_at
from placement.scene.result import save_result
from placement.scene.scene import load_scene
from placement.sim import plots
from placement.sim.plots import COLORS, plot_placements, plot_result, result_placements, slug

from conftest import ROOT

PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
DQ = np.array([0.0, 0.0, 0.0, 0.3, -0.2, 0.0])
EXPECTED = {
    "deviation.png",
    "mvr_initial_best.png",
    "mvr_optimum.png",
    "convergence.png",
    "joint_angles.png",
    "joint_speeds.png",
    "joint_accelerations.png",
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
    assert files
    for f in files:
        assert f.is_file() and f.stat().st_size > 0
        img = mpimg.imread(f)
        assert img.ndim == 3 and min(img.shape[:2]) > 100
        assert img[..., :3].std() > 0.01, f"{f.name} is blank"


def _colour_pixels(file: Path, colour: str) -> int:
    """Pixels of ``file`` within 8/255 of ``colour`` (a "#rrggbb" series colour)."""
    img = mpimg.imread(file)[..., :3]
    rgb = np.array([int(colour[i : i + 2], 16) for i in (1, 3, 5)]) / 255.0
    return int(np.count_nonzero(np.all(np.abs(img - rgb) < 8 / 255, axis=-1)))


def _ydata(ax) -> list[np.ndarray]:
    return [np.asarray(line.get_ydata(), dtype=float) for line in ax.get_lines()]


def _holds(series: list[np.ndarray], want: np.ndarray) -> bool:
    return any(s.shape == want.shape and np.allclose(s, want, rtol=1e-12) for s in series)


@pytest.fixture(scope="module")
def drawn(result, tmp_path_factory):
    """plot_result with each figure kept (name -> Figure) beside its file, and the dense
    evaluations of the result's two placements computed here, independently."""
    scene, res = result
    figures = {}
    save = plots._save

    def keep(fig, path):
        figures[path.name] = fig
        return save(fig, path)

    mp = pytest.MonkeyPatch()
    mp.setattr(plots, "_save", keep)
    try:
        files = plot_result(scene, res, tmp_path_factory.mktemp("figs"))
    finally:
        mp.undo()
    evals = {
        label: evaluate_at(scene, q, base, dense=True) for label, q, base in result_placements(res)
    }
    return scene, res, figures, {f.name: f for f in files}, evals


def test_the_joint_figures_plot_the_dense_profile_of_each_placement(drawn):
    """Fig. 11-12: joint j's panel holds each placement's dense q_j [deg] and qdot_j
    [deg/s]; fails if a panel plots another joint, another placement or radians."""
    scene, _, figures, _, evals = drawn
    checked = 0
    for name, key in (("joint_angles.png", "q"), ("joint_speeds.png", "qdot")):
        axes = [ax for ax in figures[name].axes if ax.get_visible()]
        assert len(axes) == scene.robot.n
        for j, ax in enumerate(axes):
            for ev in evals.values():
                assert _holds(_ydata(ax), np.degrees(getattr(ev.dense, key)[:, j])), (name, j)
                checked += 1
    assert checked == 2 * scene.robot.n * len(evals) == 24


def test_the_acceleration_figure_plots_the_derivative_of_the_speeds(drawn):
    """Joint j's acceleration panel holds d(qdot_j)/dt [deg/s^2] of the dense profile:
    compared with finite differences of the plotted speeds away from the nodes (where
    the C1 spline's acceleration jumps). Fails on another joint, radians or a lost s_dot."""
    scene, _, figures, _, evals = drawn
    axes = [ax for ax in figures["joint_accelerations.png"].axes if ax.get_visible()]
    checked = 0
    for ev in evals.values():
        d = ev.dense
        t = plots._time(scene, d.s)
        fd = np.degrees(np.gradient(d.qdot, t, axis=0))
        s_nodes = np.array([n.s for n in ev.nodes])
        far = np.min(np.abs(d.s[:, None] - s_nodes[None]), axis=1) > 3 * np.diff(d.s).max()
        far[[0, -1]] = False
        assert far.sum() > len(d.s) // 2
        for j, ax in enumerate(axes):
            (series,) = [
                y
                for y in _ydata(ax)
                if y.shape == d.s.shape
                and np.allclose(y[far], fd[far, j], rtol=1e-3, atol=1e-3 * np.abs(fd[:, j]).max())
            ]
            assert series.shape == d.s.shape
            checked += 1
    assert checked == len(evals) * scene.robot.n


def test_the_joint_figures_draw_the_limits_within_their_axes(drawn):
    """Fig. 11-12: each joint's range [deg] and its speed limit +-v_max [deg/s] as lines
    the axes show, named in the legend; fails if a limit is missing, in radians, or off
    the axes' range."""
    scene, _, figures, _, _ = drawn
    robot = scene.robot
    accel = joint_accel_limits(robot)
    assert accel is not None  # the shipped PUMA states them
    bounds = {
        "joint_angles.png": (robot.lower, robot.upper, "joint range"),
        "joint_speeds.png": (-robot.speed_limits, robot.speed_limits, "speed limit"),
        "joint_accelerations.png": (-accel, accel, "acceleration limit"),
    }
    checked = 0
    for name, (lower, upper, label) in bounds.items():
        axes = [ax for ax in figures[name].axes if ax.get_visible()]
        for j, ax in enumerate(axes):
            lo, hi = ax.get_ylim()
            for v in (np.degrees(lower[j]), np.degrees(upper[j])):
                assert _holds(_ydata(ax), np.full(2, v)), (name, j, v)
                assert lo <= v <= hi, (name, j, v)
                checked += 1
            texts = [t.get_text() for t in ax.get_legend().get_texts()]
            assert texts.count(label) == 1, (name, j, texts)
    assert checked == 3 * 2 * robot.n


def test_the_convergence_legend_names_the_feasible_share(drawn):
    """Fig. 9: the grey feasible share (on the twin axis) has its legend entry beside the
    best and mean AMMVR, in the one legend."""
    _, _, figures, _, _ = drawn
    ax, share = figures["convergence.png"].axes
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert texts == ["best AMMVR", "mean fitness", "feasible share (right axis)"]
    assert share.get_legend() is None


def test_the_deviation_and_mvr_figures_plot_the_checks(drawn):
    """Fig. 6-8: the deviations [mm, deg] under the scene's tolerance lines, the MVR along
    the spline and the AMMVR line at the evaluation's value; the optimum's MVR stays at or
    above its AMMVR line at the nodes. Fails if a unit or a line is off."""
    scene, _, figures, _, evals = drawn
    ax_p, ax_o = figures["deviation.png"].axes
    tol = scene.tolerance
    assert _holds(_ydata(ax_p), np.full(2, tol.position * 1e3))
    assert _holds(_ydata(ax_o), np.full(2, np.degrees(tol.orientation)))
    for ev in evals.values():
        d = ev.dense
        assert _holds(_ydata(ax_p), d.position_deviation * 1e3)
        assert _holds(_ydata(ax_o), np.degrees(d.orientation_deviation))
        assert np.max(d.position_deviation) <= tol.position * 1.0001  # feasible: under it
    ev = evals["optimum"]
    (ax,) = figures["mvr_optimum.png"].axes
    series = _ydata(ax)
    assert _holds(series, ev.dense.mvr) and _holds(series, np.full(2, ev.ammvr))
    nodes = np.array([n.mvr for n in ev.nodes])
    assert _holds(series, nodes) and nodes.min() == pytest.approx(ev.ammvr, rel=1e-9)


def test_the_convergence_figure_plots_the_history(drawn):
    """Fig. 9: the best and mean AMMVR per generation and the feasible share, as given."""
    _, res, figures, _, _ = drawn
    ax, share = figures["convergence.png"].axes
    h = res["history"]
    assert _holds(_ydata(ax), np.array(h["best"])) and _holds(_ydata(ax), np.array(h["mean"]))
    assert _holds(_ydata(share), np.array(h["feasible_share"]))
    assert share.get_ylim() == pytest.approx((0.0, 1.05))


def test_the_images_show_both_placements_in_their_colours(drawn):
    """The PNGs are not blank and draw the initial best (red) and the optimum (teal) in
    the figures that overlay them; the per-placement MVR figures each show one colour.
    Fails if a series is not drawn (e.g. off the axes' range) or the colours swap."""
    _, _, _, files, _ = drawn
    _assert_images(list(files.values()))
    red, teal = COLORS[0], COLORS[1]
    for name in ("deviation.png", "joint_angles.png", "joint_speeds.png", "tcp_speed.png"):
        assert _colour_pixels(files[name], red) > 200, name
        assert _colour_pixels(files[name], teal) > 200, name
    assert _colour_pixels(files["mvr_initial_best.png"], red) > 200
    assert _colour_pixels(files["mvr_initial_best.png"], teal) < 50
    assert _colour_pixels(files["mvr_optimum.png"], teal) > 200
    assert _colour_pixels(files["mvr_optimum.png"], red) < 50


def test_plot_result_writes_every_figure(drawn):
    """Every figure, one file each, no temporary file left beside them."""
    _, _, figures, files, _ = drawn
    assert set(files) == set(figures) == EXPECTED
    folder = next(iter(files.values())).parent
    assert sorted(p.name for p in folder.iterdir()) == sorted(EXPECTED)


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
    with pytest.raises(ArgumentError, match=r"^evaluations: none is feasible"):
        plot_placements(scene, {"zero": bad}, tmp_path)


def test_slug():
    assert slug("initial best") == "initial_best"
    assert slug("  GA (seed 3)!") == "ga_seed_3"


def test_cli_plot_scene_and_result(result, tmp_path, capsys):
    _, res = result
    out = tmp_path / "scene_figs"
    assert main(["plot", str(PIPE), "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert printed.count("wrote") == 8  # no history, one placement
    _assert_images(sorted(out.glob("*.png")))
    path = tmp_path / "res.json"
    save_result(path, res)
    assert main(["plot", str(path), "-o", str(tmp_path / "r")]) == 0
    assert {p.name for p in (tmp_path / "r").glob("*.png")} == EXPECTED
    assert main(["plot", str(tmp_path / "missing.json")]) == 2
    assert "not found" in capsys.readouterr().err


def test_a_replaced_figure_keeps_its_mode_and_a_new_one_gets_the_umask_s(tmp_path):
    """The figure writer chmod-ed every PNG to the umask's default after atomic_path had
    given it the replaced file's mode (a 0640 figure became 0644): now it keeps it."""
    import os
    import stat

    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(1, 1))
    try:
        old = tmp_path / "old.png"
        old.write_bytes(b"not yet a png")
        old.chmod(0o640)
        plots._save(fig, old)
        assert stat.S_IMODE(old.stat().st_mode) == 0o640
        assert old.read_bytes().startswith(b"\x89PNG")
        mask = os.umask(0o022)
        try:
            plots._save(fig, tmp_path / "new.png")
        finally:
            os.umask(mask)
        assert stat.S_IMODE((tmp_path / "new.png").stat().st_mode) == 0o644
        assert sorted(p.name for p in tmp_path.iterdir()) == ["new.png", "old.png"]
    finally:
        plt.close(fig)
