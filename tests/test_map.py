"""The placement map (placement.runs.placement_map, `placement map`): a coarse map of the
fastest floor-mode scene, held to serial evaluations cell by cell and to `optimize`."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from placement.cli.main import main
from placement.errors import OptionError, PlacementError, SceneError
from placement.fitness.approximation import CHECKS
from placement.fitness.evaluation import evaluate_at, start_configurations
from placement.fitness.problem import Placement
from placement.robot.kinematics import MujocoKinematics
from placement.runs.map_picture import write_map_png
from placement.runs.map_result import REASONS
from placement.runs.map_screen import (
    ALONG_PATH,
    COLLIDED,
    START_LIMIT,
    START_UNREACHABLE,
    FailureRecords,
)
from placement.runs.placement_map import placement_map
from placement.search.base_modes import FloorBase, stored_pose

from conftest import ROOT

CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"  # floor mode, no collisions: the fastest
GRID = {"cells": 6, "yaw_samples": 4}


@pytest.fixture(scope="module")
def scene():
    from placement.scene.scene import load_scene

    return load_scene(CUT)


@pytest.fixture(scope="module")
def coarse(scene):
    return placement_map(scene, **GRID)


def test_a_coarse_map_has_feasible_cells_and_at_least_two_reasons(coarse):
    assert coarse.shape == (6, 6) and len(coarse.yaw) == 4
    counts = coarse.counts()
    assert counts.get("feasible", 0) >= 3
    failures = set(counts) - {"feasible"}
    assert len(failures) >= 2, counts
    assert failures <= set(REASONS)
    ok = coarse.feasible
    assert np.all(np.isfinite(coarse.ammvr[ok])) and np.all(np.isnan(coarse.ammvr[~ok]))
    assert np.all(coarse.best_branch[ok] >= 0) and np.all(coarse.best_branch[~ok] == -1)
    # Cell centres of equal cells over the scene's box x [-1, -0.25], y [-0.6, 0.6] m.
    assert coarse.x == pytest.approx(-1.0 + 0.125 * (np.arange(6) + 0.5))
    assert coarse.y == pytest.approx(-0.6 + 0.2 * (np.arange(6) + 0.5))
    assert coarse.yaw == pytest.approx(-math.pi + 0.5 * math.pi * np.arange(4))


def _serial_cell(scene, mode, x, y, yaws):
    """Serial reference of one cell: each yaw's base (as the loader rebuilds it from the
    written pose), IK at X_d(0) on every branch, evaluate_at. Returns the feasible values
    {(yaw, branch): AMMVR}, or the map's documented reason (the candidate that got
    furthest) when there are none."""
    kin = MujocoKinematics(scene.robot)
    values, far, started = {}, None, False
    for yaw in yaws:
        pos, quat = (a[0] for a in mode.poses(np.array([x, y, yaw])))
        base = stored_pose(pos, quat)
        for b, q in start_configurations(scene, base, kin):
            started = True
            if not scene.robot.within_limits(q[None])[0]:
                continue  # not a candidate of the map (FloorBase.candidates)
            ev = evaluate_at(scene, q, base, kinematics=kin, branch=b, dense=False)
            if ev.feasible:
                values[float(yaw), scene.branches[b]] = ev.ammvr
                continue
            stage = 2 if ev.failure.check == "collision" else 1
            s = 0.0 if not np.isfinite(ev.failure.s) else ev.failure.s
            key = stage * (scene.path.length + 1.0) + s
            if far is None or key > far[0]:
                far = (key, ev.failure.check)
    if values:
        return values
    if far is not None:
        return far[1]
    return "joint_limit" if started else "unreachable"


def test_the_map_values_are_those_of_serial_evaluations(scene, coarse):
    """Brute force on every cell of the coarse map: the best value over yaws and branches,
    a yaw and branch that give it, or the reason of the candidate that got furthest."""
    mode = FloorBase(scene, scene.optimizer.floor)
    for iy, ix in np.ndindex(coarse.shape):
        want = _serial_cell(scene, mode, coarse.x[ix], coarse.y[iy], coarse.yaw)
        if isinstance(want, dict):
            value = coarse.ammvr[iy, ix]
            assert value == pytest.approx(max(want.values()), rel=1e-9, abs=1e-12)
            # The yaw and branch kept give that value (yaw ties: on a PUMA joint 1 undoes it).
            chosen = (float(coarse.best_yaw[iy, ix]), scene.branches[coarse.best_branch[iy, ix]])
            assert want[chosen] == pytest.approx(value, rel=1e-9, abs=1e-12)
        else:
            assert REASONS[coarse.reason[iy, ix]] == want, (iy, ix)


def test_the_reason_is_that_of_the_candidate_that_got_furthest():
    code = {name: REASONS.index(name) for name in REASONS}
    rec = FailureRecords(span=1.5)
    # cell 0: a collision early beats failures further along the same path
    rec.add([0, 0, 0], 0, [ALONG_PATH, ALONG_PATH, COLLIDED], [0.1, 0.3, 0.05],
            [code["joint_speed"], code["unreachable"], code["collision"]])  # fmt: skip
    # cell 1: along the path, the largest s; no point (NaN) counts as 0; a start comes last
    rec.add([1, 1, 1], 0, ALONG_PATH, [0.2, 0.1, np.nan],
            [code["singular"], code["joint_limit"], code["max_nodes"]])  # fmt: skip
    rec.add(1, 0, START_LIMIT, 0.0, code["joint_limit"])
    # cell 3: a start outside the ranges beats an unreachable one; a later path beats both
    rec.add([3, 3], 0, [START_UNREACHABLE, START_LIMIT], 0.0,
            [code["unreachable"], code["joint_limit"]])  # fmt: skip
    # cell 4: path 2's unreachable start beats path 1's collision
    rec.add(4, 0, COLLIDED, 1.2, code["collision"])
    rec.add(4, 1, START_UNREACHABLE, 0.0, code["unreachable"])
    reason, path = rec.pick(5)
    assert [REASONS[r] if r >= 0 else None for r in reason] == [
        "collision", "singular", None, "joint_limit", "unreachable"
    ]  # fmt: skip
    assert path.tolist() == [0, 0, -1, 0, 1]


def test_the_best_cell_agrees_with_optimize(scene):
    """`optimize` (a small multistart) finds an optimum; a map of an 11 x 11 grid of 1 cm
    cells centred on it, with 5 yaws 5 deg apart centred on its yaw, has the optimum as its
    centre point: the map's centre value is the optimum's, and its best cell is within one
    cell (diagonal included) of the centre, no more than 0.1 % better."""
    from placement.api import optimize

    res = optimize(scene, samples=2000, starts=4, seed=0, robust="none")  # the map is nominal
    ev = res.best.evaluation
    x, y = float(ev.base_pos[0]), float(ev.base_pos[1])
    w, _, _, z = ev.base_quat
    yaw = 2.0 * math.atan2(z, w)
    d = math.radians(10.0)
    floor = dataclasses.replace(scene.optimizer.floor, yaw=(yaw - d, yaw + d))
    pmap = placement_map(
        scene,
        floor=floor,
        cells=11,
        yaw_samples=5,
        region=(x - 0.055, x + 0.055, y - 0.055, y + 0.055),
    )
    assert pmap.x[5] == pytest.approx(x, abs=1e-12) and pmap.y[5] == pytest.approx(y, abs=1e-12)
    assert pmap.yaw[2] == pytest.approx(yaw, abs=1e-12)
    assert pmap.ammvr[5, 5] >= ev.ammvr - 1e-9
    iy, ix = pmap.best_cell
    assert abs(ix - 5) <= 1 and abs(iy - 5) <= 1, (ix, iy)
    assert np.nanmax(pmap.ammvr) <= ev.ammvr * (1 + 1e-3)


@pytest.mark.parametrize("name", ["irb2400_frame_weld", "cut_two_holes_puma560"])
def test_the_lazy_collision_screen_gives_the_full_screen_result(name, monkeypatch):
    """Collisions are screened only for the candidates that can set a cell's value; with
    every candidate screened (FULL_SCREEN_ROUND 0) the map is the same, bit for bit."""
    import placement.runs.map_screen as pm
    from placement.scene.scene import load_scene

    scene = load_scene(ROOT / "scenes" / f"{name}.yaml")
    assert scene.collision_checked
    lazy = placement_map(scene, cells=8, yaw_samples=6)
    monkeypatch.setattr(pm, "FULL_SCREEN_ROUND", 0)
    full = placement_map(scene, cells=8, yaw_samples=6)
    assert "collision" in lazy.counts() and lazy.feasible.any()
    assert lazy.screened < full.screened
    np.testing.assert_array_equal(lazy.reason, full.reason)
    np.testing.assert_array_equal(lazy.ammvr, full.ammvr)
    np.testing.assert_array_equal(lazy.best_yaw, full.best_yaw)
    np.testing.assert_array_equal(lazy.best_branch, full.best_branch)
    np.testing.assert_array_equal(lazy.failed_path, full.failed_path)


def test_collision_cells_are_those_of_serial_evaluations():
    """Brute force on the frame-weld cell (collisions on): a cell whose every candidate
    collides, and two feasible ones."""
    from placement.scene.scene import load_scene

    scene = load_scene(ROOT / "scenes" / "irb2400_frame_weld.yaml")
    pmap = placement_map(scene, cells=8, yaw_samples=4)
    mode = FloorBase(scene, scene.optimizer.floor)
    hit = [tuple(c) for c in np.argwhere(pmap.reason == REASONS.index("collision"))][:1]
    ok = [tuple(c) for c in np.argwhere(pmap.feasible)][:2]
    assert len(hit) == 1 and len(ok) == 2
    for iy, ix in hit + ok:
        want = _serial_cell(scene, mode, pmap.x[ix], pmap.y[iy], pmap.yaw)
        if isinstance(want, dict):
            assert pmap.ammvr[iy, ix] == pytest.approx(max(want.values()), rel=1e-9)
        else:
            assert want == "collision"


def test_a_polygon_region_masks_the_cells_outside(scene):
    """A quadrilateral (its bounding box is the grid's box, as the scene reader makes it):
    the cells whose centre lies above its slanted edge are 'outside_region'."""
    quad = np.array([[-1.0, -0.6], [-0.3, -0.6], [-0.3, -0.25], [-1.0, 0.5]])
    floor = dataclasses.replace(
        scene.optimizer.floor, polygon=quad, box=((-1.0, -0.3), (-0.6, 0.5))
    )
    pmap = placement_map(scene, floor=floor, **GRID)
    gx, gy = np.meshgrid(pmap.x, pmap.y)
    above = (gy + 0.25) + (0.75 / 0.7) * (gx + 0.3)  # > 0 above the edge (-0.3, -0.25)-(-1, 0.5)
    assert np.min(np.abs(above)) > 1e-3  # no centre on the edge
    outside = pmap.reason == REASONS.index("outside_region")
    assert np.array_equal(outside, above > 0.0) and 0 < outside.sum() < 36
    assert pmap.feasible.any() and np.all(np.isnan(pmap.ammvr[outside]))


def test_the_reason_codes_follow_the_evaluators():
    assert REASONS[0] == "feasible" and len(REASONS) == len(CHECKS)
    assert [r for r in REASONS if r != "outside_region"] == [c for c in CHECKS if c != "base"]


def test_a_two_path_map_takes_the_smaller_value_of_the_paths(tmp_path):
    """The shipped two-hole scene: a cell's value is the smallest AMMVR over the holes, as
    the serial reference of the same base gives it (evaluate_with_base on both paths), and
    some cells fail on the second hole only."""
    from placement.fitness.evaluation import evaluate_with_base
    from placement.scene.scene import load_scene

    two = load_scene(ROOT / "scenes" / "cut_two_holes_puma560.yaml")
    assert len(two.paths) == 2
    pmap = placement_map(two, cells=5, yaw_samples=3)
    assert pmap.paths == tuple(p.label for p in two.paths)
    assert (pmap.failed_path == 1).any() and pmap.feasible.any()
    mode = FloorBase(two, two.optimizer.floor)
    # The serial reference on every branch of each path (the map's rule and the search's),
    # not on the branches the scene's stored placement names.
    free = [dataclasses.replace(p, placement=Placement()) for p in two.other_paths]
    serial = dataclasses.replace(two, placement=Placement(), other_paths=tuple(free))
    checked, second_binds = 0, 0
    for iy, ix in np.argwhere(pmap.feasible):
        values, per_path = [], []
        for yaw in pmap.yaw:
            pos, quat = (a[0] for a in mode.poses(np.array([pmap.x[ix], pmap.y[iy], yaw])))
            ev = evaluate_with_base(serial, stored_pose(pos, quat), dense=False)
            values.append(ev.fitness)
            per_path.append([e.fitness for e in ev.per_path])
        assert pmap.ammvr[iy, ix] == pytest.approx(max(values), rel=1e-9)
        best = per_path[int(np.argmax(values))]
        second_binds += best[1] < best[0]
        checked += 1
        if checked >= 2 and second_binds:
            break
    assert checked >= 2 and second_binds, "no cell where the second hole sets the value"
    png = write_map_png(two, pmap, tmp_path / "two.png")
    assert png.stat().st_size > 10_000


# --- files and the command line -----------------------------------------------------------


def test_the_png_and_the_grid_files(scene, coarse, tmp_path):
    png = write_map_png(scene, coarse, tmp_path / "m.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    d = json.loads(coarse.save(tmp_path / "m.json").read_text())
    assert d["cells"] == [6, 6] and d["reason_names"] == list(REASONS)
    assert np.array_equal(np.array(d["reason"]), coarse.reason)
    assert d["best"]["ammvr"] == pytest.approx(np.nanmax(coarse.ammvr))
    with np.load(coarse.save(tmp_path / "m.npz")) as z:
        assert z["ammvr"].shape == (6, 6)
        assert np.array_equal(z["reason"], coarse.reason)
        assert list(z["reason_names"]) == list(REASONS)
        assert np.array_equal(np.isnan(z["ammvr"]), ~coarse.feasible)
    with pytest.raises(OptionError, match=r"^grid: .*; fix: "):
        coarse.save(tmp_path / "m.csv")
    assert not list(tmp_path.glob(".*"))  # no temporary files left


def test_the_command_writes_png_json_and_npz(tmp_path, capsys):
    out = tmp_path / "cut.png"
    rc = main(
        ["map", str(CUT), "-o", str(out), "--cells", "6", "5", "--yaw-samples", "4", "--quiet"]
    )
    assert rc == 0
    printed = capsys.readouterr()
    assert "best        AMMVR" in printed.out and printed.err == ""
    assert out.stat().st_size > 10_000
    d = json.loads(out.with_suffix(".json").read_text())
    assert d["cells"] == [6, 5] and np.array(d["ammvr"], dtype=float).shape == (5, 6)
    with np.load(out.with_suffix(".npz")) as z:
        assert z["reason"].shape == (5, 6)


def test_the_command_takes_grid_paths(tmp_path, capsys):
    grid = tmp_path / "g" / "grid.npz"
    rc = main(["map", str(CUT), "-o", str(tmp_path / "a.png"), "--grid", str(grid),
               "--cells", "3", "--yaw-samples", "2", "--quiet",
               "--region", "-0.8", "-0.5", "-0.3", "0.3"])  # fmt: skip
    assert rc == 0 and grid.is_file()
    assert not (tmp_path / "a.json").exists()
    assert "over x [-0.8, -0.5] m, y [-0.3, 0.3] m" in capsys.readouterr().out


def test_the_progress_bar_shows_on_a_terminal_only(tmp_path, capsys, monkeypatch):
    import io
    import sys

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    term = Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    argv = ["map", str(CUT), "-o", str(tmp_path / "t.png"), "--cells", "3", "--yaw-samples", "2"]
    assert main(argv) == 0
    assert "cells 9/9" in term.getvalue() and "cells/s" in term.getvalue()
    assert "cells" not in capsys.readouterr().err  # nothing on the real stderr
    quiet = Terminal()
    monkeypatch.setattr(sys, "stderr", quiet)
    assert main([*argv, "--quiet"]) == 0
    assert quiet.getvalue() == ""


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--cells", "0"], "--cells: must be an integer in [1, 1000], got 0; fix: "),
        (["--cells", "4", "4", "4"], "--cells: 3 numbers; fix: "),
        (["--yaw-samples", "0"], "--yaw-samples: must be an integer in [1, 720]"),
        (["--region", "-0.5", "-0.8", "0", "0.1"], "--region: empty box"),
        (["--region", "-2", "-0.5", "0", "0.1"], "--region: [-2.0, -0.5, 0.0, 0.1] is not within"),
        (["-o", "map.jpg"], "-o: map.jpg is not a .png file; fix: "),
        (["--grid", "map.csv"], "--grid: map.csv is neither .json nor .npz; fix: "),
    ],
)
def test_bad_options_are_one_line_errors(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["map", str(CUT), "--quiet", *argv]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert not list(tmp_path.iterdir())  # nothing written


def test_a_free_mode_scene_is_a_clear_error(capsys, tmp_path):
    paper = ROOT / "scenes" / "paper_puma560.yaml"
    assert main(["map", str(paper), "-o", str(tmp_path / "p.png")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert "paper_puma560.yaml: optimizer.floor: missing (mode 'free')" in err and "fix: " in err


def test_library_options_are_checked_up_front(scene):
    from placement.scene.scene import load_scene

    for kwargs, msg in (
        ({"cells": (6, 0)}, "cells: must be an integer"),
        ({"cells": "6"}, "cells: must be N or (nx, ny)"),
        ({"yaw_samples": 2.0}, "yaw_samples: must be an integer"),
        ({"region": (0, 1)}, "region: must be 4 numbers"),
    ):
        with pytest.raises(OptionError, match="^" + msg.replace("(", r"\(").replace(")", r"\)")):
            placement_map(scene, **kwargs)
    with pytest.raises(SceneError) as exc:
        placement_map(load_scene(ROOT / "scenes" / "paper_puma560.yaml"))
    assert isinstance(exc.value, PlacementError) and "\n" not in str(exc.value)


# --- the robust value and the margin per cell (issue 22, item 3) --------------------------


@pytest.fixture(scope="module")
def margin_map(scene):
    return placement_map(scene, value="margin", **GRID)


def test_the_margin_map_holds_the_robust_value_and_the_ladder(margin_map, coarse):
    """Each feasible cell's robust value is at most its AMMVR, > 0 exactly where its
    margin reaches the tolerance, and the margin is a step of the ladder [mm]; the
    AMMVR map under it is the plain one."""
    from placement.runs.map_robust import LADDER

    m = margin_map
    ok = m.feasible
    assert ok.sum() >= 2 and np.array_equal(m.ammvr, coarse.ammvr, equal_nan=True)
    assert np.all(np.isnan(m.robust[~ok])) and np.all(np.isnan(m.margin_mm[~ok]))
    assert np.all(m.robust[ok] <= m.ammvr[ok] + 1e-12) and np.all(m.robust[ok] >= 0.0)
    steps = {0.0, *(5.0 * s for s in LADDER)}
    assert set(np.round(m.margin_mm[ok], 9).tolist()) <= steps
    np.testing.assert_array_equal(m.robust[ok] > 0.0, m.margin_mm[ok] >= 5.0)
    assert m.tolerance == {"position_mm": 5.0, "yaw_deg": 0.5, "path_tolerance_mm": 0.0}
    assert np.array_equal(m.drawn, m.margin_mm, equal_nan=True)


def test_the_most_robust_cell_survives_independent_shifts(scene, margin_map):
    """The most robust cell's best candidate, scored by the serial reference (its branch)
    at 4 seeded installations within 5 mm / 0.5 deg (2 on the surface, 2 inside, a seed
    unlike the map's samples): all feasible, and none far above the cell's AMMVR."""
    from placement.fitness.evaluation import evaluate_with_base
    from placement.search.tolerance import DEFAULT, shift_poses

    rb = margin_map.best_robust()
    assert rb is not None and rb["robust"] > 0.0 and rb["margin_mm"] >= 5.0
    mode = FloorBase(scene, scene.optimizer.floor)
    base = mode.row_bases(np.array([[rb["x"], rb["y"], rb["yaw"]]]))[0]
    iy, ix = rb["cell"][1], rb["cell"][0]
    branch = scene.branches[int(margin_map.best_branch[iy, ix])]
    rng = np.random.default_rng(0x5EED)
    d = rng.standard_normal((4, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    d[:2] *= rng.uniform(0.0, 1.0, (2, 1)) ** (1 / 3)
    poses = shift_poses(base, d, DEFAULT.scales("planar"))
    values = [
        evaluate_with_base(scene, poses[i], branch=branch, dense=False).fitness for i in range(4)
    ]
    assert len(values) == 4 and min(values) > 0.0
    assert max(values) <= rb["ammvr"] * 1.05


def test_the_robust_map_files_and_picture(scene, margin_map, tmp_path):
    png = write_map_png(scene, margin_map, tmp_path / "m.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    d = json.loads(margin_map.save(tmp_path / "m.json").read_text())
    assert d["value"] == "margin" and d["best_robust"]["robust"] > 0.0
    got = np.array(d["margin_mm"], dtype=float)
    assert np.array_equal(got, margin_map.margin_mm, equal_nan=True)
    with np.load(margin_map.save(tmp_path / "m.npz")) as z:
        assert str(z["value"]) == "margin" and z["robust"].shape == (6, 6)
    with pytest.raises(OptionError, match=r"^value: .*; fix: use one of ammvr, robust, margin"):
        placement_map(scene, value="worst", **GRID)


def test_the_command_draws_the_robust_value(tmp_path, capsys):
    out = tmp_path / "r.png"
    rc = main(["map", str(CUT), "-o", str(out), "--cells", "3", "--yaw-samples", "2",
               "--value", "robust", "--quiet"])  # fmt: skip
    printed = capsys.readouterr().out
    assert rc == 0 and "most robust" in printed
    d = json.loads(out.with_suffix(".json").read_text())
    assert d["value"] == "robust" and d["margin_mm"] is None and d["robust"] is not None
