"""`placement map` of a free-axis scene (issue 17 item 3): each cell's value is the best
over yaws, branches and a grid of tool-axis rotations (0 among them), held to serial
evaluations, never below the fixed axis's map, and the map's file says so."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest

from placement.cli.main import main
from placement.errors import OptionError
from placement.fitness.evaluation import evaluate_at, start_configurations, with_axis
from placement.robot.kinematics import MujocoKinematics
from placement.runs.map_grid import axis_grid
from placement.runs.placement_map import placement_map
from placement.scene.scene import load_scene, scene_from_dict
from placement.scene.yaml_file import read_yaml
from placement.search.base_modes import FloorBase, stored_pose

from conftest import scene_copy

ROOT = Path(__file__).resolve().parents[1]
CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"
GRID = {"cells": 5, "yaw_samples": 2, "axis_samples": 4}


@pytest.fixture(scope="module")
def maps():
    raw = copy.deepcopy(read_yaml(CUT))
    raw["path"]["orientation"] |= {"free_axis": True}
    free = scene_from_dict(raw, CUT)
    fixed = load_scene(CUT)
    grid = {k: v for k, v in GRID.items() if k != "axis_samples"}
    return free, placement_map(fixed, **grid), placement_map(free, **GRID)


def test_the_axis_grid_holds_zero_and_stays_in_range():
    full = axis_grid((-np.pi, np.pi), 4)
    assert full.tolist() == pytest.approx([-np.pi, -np.pi / 2, 0.0, np.pi / 2])
    assert axis_grid((-np.pi, np.pi), 3).tolist() == pytest.approx(
        [-2 * np.pi / 3, 0, 2 * np.pi / 3]
    )
    part = axis_grid((-0.5, 1.0), 2)
    assert part.tolist() == pytest.approx([-0.5, 0.0, 1.0])
    assert axis_grid((0.2, 1.0), 3).tolist() == pytest.approx([0.2, 0.6, 1.0])  # 0 not in range


def test_a_free_axis_map_is_never_below_the_fixed_axis_map_and_says_so(maps, tmp_path):
    _, fixed_map, free_map = maps
    assert not fixed_map.free_axis and fixed_map.best_axis is None
    assert free_map.free_axis and free_map.axis[0].size == 4
    ok = fixed_map.feasible
    assert ok.sum() >= 5 and np.all(free_map.feasible[ok])
    assert np.all(free_map.ammvr[ok] >= fixed_map.ammvr[ok] - 1e-12)
    theta = free_map.best_axis[..., 0]
    assert np.all(np.isfinite(theta[free_map.feasible])) and np.all(
        np.isnan(theta[~free_map.feasible])
    )
    d = json.loads(free_map.save(tmp_path / "m.json").read_text())
    assert d["free_axis"] is True and d["axis_samples"] == 4 and len(d["axis"][0]) == 4
    assert d["best"]["axis_offset"] == [[pytest.approx(theta[tuple(free_map.best_cell)])]]
    npz = np.load(free_map.save(tmp_path / "m.npz"))
    assert npz["best_axis"].shape == (5, 5, 1) and bool(npz["free_axis"])


def _check_cells(maps, cells) -> int:
    """Brute force on the given cells: the best over yaws, rotations and branches by the
    serial reference, and the yaw, rotation and branch kept give it."""
    free, _, free_map = maps
    mode = FloorBase(free, free.optimizer.floor)
    kin = MujocoKinematics(free.robot)
    checked = 0
    for iy, ix in cells:
        values = {}
        for yaw in free_map.yaw:
            pos, quat = (a[0] for a in mode.poses(np.array([free_map.x[ix], free_map.y[iy], yaw])))
            base = stored_pose(pos, quat)
            for theta in free_map.axis[0]:
                turned = with_axis(free, [theta])
                for b, q in start_configurations(turned, base, kin):
                    if not free.robot.within_limits(q[None])[0]:
                        continue
                    ev = evaluate_at(turned, q, base, kinematics=kin, branch=b, dense=False)
                    if ev.feasible:
                        values[float(yaw), float(theta), free.branches[b]] = ev.ammvr
        value = free_map.ammvr[iy, ix]
        assert value == pytest.approx(max(values.values()), rel=1e-9, abs=1e-12)
        chosen = (
            float(free_map.best_yaw[iy, ix]),
            float(free_map.best_axis[iy, ix, 0]),
            free.branches[free_map.best_branch[iy, ix]],
        )
        assert values[chosen] == pytest.approx(value, rel=1e-9, abs=1e-12)
        checked += 1
    return checked


def test_the_best_cell_of_a_free_axis_map_is_that_of_serial_evaluations(maps):
    assert _check_cells(maps, [maps[2].best_cell]) == 1


@pytest.mark.slow
def test_the_free_axis_map_values_are_those_of_serial_evaluations(maps):
    feasible = list(zip(*np.nonzero(maps[2].feasible), strict=True))
    assert _check_cells(maps, feasible) == len(feasible) >= 5


def test_axis_samples_is_checked(maps):
    free, _, _ = maps
    with pytest.raises(OptionError, match="axis_samples"):
        placement_map(free, cells=2, yaw_samples=1, axis_samples=0)


def test_the_map_command_takes_axis_samples_and_prints_the_rotation(tmp_path, capsys):
    orientation = read_yaml(CUT)["path"]["orientation"] | {"free_axis": True}
    path = read_yaml(CUT)["path"] | {"orientation": orientation}
    scene = scene_copy(tmp_path, CUT, "cut_free", path=path)
    png = tmp_path / "m.png"
    bad = main(["map", str(scene), "-o", str(png), "--cells", "2", "--axis-samples", "0"])
    err = capsys.readouterr().err.strip().splitlines()
    assert bad == 2 and len(err) == 1 and "--axis-samples" in err[0], err
    assert not png.exists()
    args = ["map", str(scene), "-o", str(png), "--cells", "3", "--yaw-samples", "2"]
    code = main([*args, "--axis-samples", "2", "--quiet"])
    out = capsys.readouterr().out
    assert code == 0 and png.exists()
    (line,) = [ln for ln in out.splitlines() if ln.startswith("tool axis")]
    assert "deg about the free tool z axis" in line
    saved = json.loads(png.with_suffix(".json").read_text())
    assert saved["axis_samples"] == 2
