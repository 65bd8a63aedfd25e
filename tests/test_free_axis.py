"""The free tool axis (issue 17 item 3): the rotation about a round tool's z axis is part
of the search, a constant or a smooth law through a few knots along s; the written scene
stores it and reproduces the AMMVR exactly."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest

from placement.errors import SceneError
from placement.fitness.evaluation import axis_offsets, evaluate, with_axis
from placement.geometry.rotations import quat_to_mat, rot_z
from placement.path.orientation import AxisOffset, OrientationLaw, axis_basis, free_axis
from placement.scene.scene import load_scene, scene_from_dict
from placement.scene.scene_text import round_trip_check, updated_scene_text
from placement.scene.yaml_file import read_yaml
from placement.search.base_modes import make_mode, stored_problem
from placement.search.objectives import cycle_time_of
from placement.search.optimize import optimize, with_options

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / "scenes").glob("*.yaml"))
CUT = ROOT / "scenes" / "cut_contour_puma560.yaml"
SAME = 1e-12
"""The embedded fixed axis (theta = 0) must give the fixed-axis AMMVR to this."""


def _raw(path: Path, knots: int | None = 1, **orientation) -> dict:
    """The scene's YAML data with every path's tool axis free (``knots`` None: as is)."""
    raw = copy.deepcopy(read_yaml(path))
    if knots is not None:
        for p in raw.get("paths", [raw.get("path")]):
            p["orientation"] |= {"free_axis": True, "free_axis_knots": knots, **orientation}
    return raw


def _scene(path: Path, knots: int | None = 1, base: dict | None = None, **orientation):
    raw = _raw(path, knots, **orientation)
    if base is not None:
        raw["base"] = base
    return scene_from_dict(raw, path)


def _mode(scene):
    cfg = scene.optimizer
    return make_mode(scene, cfg.mode, constraints=cfg.constraints, floor=cfg.floor)


def _base_genes(scene) -> np.ndarray:
    """The decision vector of the scene's stored placement (free: q_s; floor: u, v, yaw)."""
    cfg, p = scene.optimizer, scene.placement
    if cfg.mode == "free":
        return np.asarray(p.q_start)
    m = cfg.floor.mount
    r = m.T @ quat_to_mat(p.quat)
    uv = m.T @ (p.pos - np.array([0.0, 0.0, cfg.floor.height]))
    return np.array([uv[0], uv[1], np.arctan2(r[1, 0], r[0, 0])])


# --- the law --------------------------------------------------------------------------


def test_law_turns_about_the_tool_axis_and_its_rate_matches_finite_differences():
    scene = _scene(CUT, None)
    inner, curve = scene.path.orientation, scene.path.curve
    s = np.linspace(0.0, curve.length, 41)
    const = AxisOffset(inner, 0.7)
    assert np.allclose(const.rotation(s, curve), inner.rotation(s, curve) @ rot_z(0.7))
    assert np.array_equal(const.omega_s(s, curve), inner.omega_s(s, curve))
    checked = 0
    for knots in ([0.3, -1.2], [0.3, 2.0, -0.5, 1.0]):
        law = AxisOffset(inner, knots)
        theta, _ = law.theta(np.linspace(0.0, curve.length, len(knots)), curve)
        assert np.allclose(theta, knots)  # the law passes through its knots
        R = law.rotation(s, curve)
        z = R[..., :, 2]
        assert np.allclose(z, inner.rotation(s, curve)[..., :, 2])  # the tool axis stays
        fd = OrientationLaw.omega_s(law, s[1:-1], curve)  # the default: finite differences
        assert np.allclose(law.omega_s(s[1:-1], curve), fd, atol=1e-6)
        checked += len(fd)
    assert checked == 78
    B, dB = axis_basis([0.0, 1.0, 2.0], 2.0, 2)  # two knots: the line between the ends
    assert np.allclose(B, [[1, 0], [0.5, 0.5], [0, 1]]) and np.allclose(dB, [[-0.5, 0.5]] * 3)


def test_scene_keys_and_their_errors():
    scene = _scene(CUT, 2, free_axis_deg=[-90, 90])
    law = scene.path.orientation
    assert free_axis(law) == pytest.approx((-np.pi / 2, np.pi / 2))
    assert law.offset.tolist() == [0.0, 0.0]
    assert free_axis(_scene(CUT, None).path.orientation) is None
    raw = _raw(CUT, None)
    raw["path"]["orientation"]["free_axis_deg"] = [-90, 90]
    with pytest.raises(SceneError, match=r"orientation\.free_axis_deg.*free_axis: true"):
        scene_from_dict(raw, CUT)
    for bad, word in (({"free_axis_knots": 0}, "free_axis_knots"),
                      ({"free_axis_deg": [90, -90]}, "free_axis_deg")):  # fmt: skip
        with pytest.raises(SceneError, match=rf"path\.orientation\.{word}"):
            scene_from_dict(_raw(CUT, 1, **bad), CUT)
    base = dict(read_yaml(CUT)["base"])
    for value, knots, word in (
        (0.5, None, "not free"),
        ([0.1, 0.2, 0.3], 2, "3 values for a law of 2 knots"),
        (2.0, 1, "outside free_axis_deg"),
    ):
        with pytest.raises(SceneError, match=rf"base\.axis_offset: .*{word}"):
            _scene(CUT, knots, base | {"axis_offset": value}, free_axis_deg=[-90, 90])
    turned = _scene(CUT, 1, base | {"axis_offset_deg": 30.0})
    assert turned.path.orientation.offset == pytest.approx([np.radians(30.0)])


# --- the search's evaluators ------------------------------------------------------------


@pytest.mark.parametrize("knots", [pytest.param(1, marks=pytest.mark.slow), 2])
def test_batched_fitness_equals_the_serial_reference(knots):
    scene = _scene(CUT, knots)
    mode = _mode(scene)
    assert mode.genes[3:] == (
        ("theta [rad]",) if knots == 1 else ("theta.0 [rad]", "theta.1 [rad]")
    )
    rng = np.random.default_rng(3)
    x = rng.uniform(mode.lower, mode.upper, (40, len(mode.lower)))
    f = mode.fitness(x)
    feasible = np.flatnonzero(f > 0)
    picked = np.concatenate([feasible[:3], np.flatnonzero(f == 0)[:1]])
    assert len(feasible) >= 3 and len(picked) == 4
    for i in picked:
        ev, stored = mode.reference(x[i], dense=False)
        assert ev.fitness == pytest.approx(f[i], abs=1e-9)
        assert stored.axis_offset == (tuple(x[i, 3:]),)


# --- the written scene ------------------------------------------------------------------


def test_written_scene_stores_the_rotation_and_reproduces_the_ammvr(tmp_path):
    text = CUT.read_text().replace(
        "travel_deg: 5.0}", "travel_deg: 5.0, free_axis: true,\n                free_axis_knots: 2}"
    )
    text = text.replace("../models/", f"{ROOT / 'models'}/")
    assert "free_axis_knots: 2" in text
    (tmp_path / "in.yaml").write_text(text)
    scene = load_scene(tmp_path / "in.yaml")
    cfg = with_options(scene.optimizer, samples=60, starts=1, local_iterations=2, robust="none")
    res = optimize(scene, cfg)
    assert res.feasible
    knots = res.best.stored.axis_offset[0]
    assert len(knots) == 2 and res.scene.path.orientation.offset.tolist() == list(knots)
    out = tmp_path / "cut.yaml"
    text = updated_scene_text(scene, res, out)
    assert "axis_offset: [" in text
    written = round_trip_check(scene, res, text, out)  # raises unless exact to 1e-12
    assert written.path.orientation.offset.tolist() == list(knots)
    assert axis_offsets(written)[0].tolist() == list(knots)
    again = evaluate(written, dense=False)
    assert abs(again.ammvr - res.best.evaluation.ammvr) <= 1e-12
    # The serial reference of the stored placement is the plain one on the turned problem.
    assert stored_problem(scene, res.best.stored).path.orientation.offset.tolist() == list(knots)
    plain = with_axis(scene, [None])
    assert plain is scene or plain.path.orientation.offset.tolist() == [0.0, 0.0]


# --- AMMVR >= the fixed axis's on every shipped scene -------------------------------------


def _never_below_fixed(path: Path) -> tuple[float, float]:
    """(fixed, free) AMMVR at the scene's stored base: the fixed axis, and the best of a
    constant rotation grid and the embedded theta = 0 (which must equal the fixed one)."""
    fixed = evaluate(_scene(path, None), dense=False).fitness
    scene = _scene(path, 1)
    mode = _mode(scene)
    xb = _base_genes(scene)
    k = len(mode.lower) - mode.base_genes
    theta = np.linspace(-np.pi, np.pi, 12, endpoint=False)
    grid = np.column_stack([np.tile(xb, (len(theta), 1)), np.repeat(theta[:, None], k, axis=1)])
    f = mode.fitness(grid)
    ev, _ = mode.reference(np.append(xb, np.zeros(k)), dense=False)
    assert abs(ev.fitness - fixed) <= SAME, (ev.fitness, fixed)
    best = int(np.argmax(f))
    ref, _ = mode.reference(grid[best], dense=False)
    assert ref.fitness == pytest.approx(f[best], abs=1e-9)
    return fixed, max(ref.fitness, ev.fitness)


def test_free_axis_never_below_the_fixed_axis_small():
    fixed, free = _never_below_fixed(CUT)
    assert fixed > 0.5 and free >= fixed - SAME


@pytest.mark.slow
@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_free_axis_never_below_the_fixed_axis_on_every_shipped_scene(path):
    fixed, free = _never_below_fixed(path)
    assert fixed > 0.0 and free >= fixed - SAME


@pytest.mark.slow
def test_a_law_raises_the_ammvr_by_spin_and_runs_slower():
    """On the frame weld a linear law (2 knots) raises the AMMVR far beyond search noise,
    yet its answer runs slower: the MVR rewards the spin about the tool axis that joint 6
    alone serves (docs/method.md), so the law stays opt-in."""
    path = ROOT / "scenes" / "irb2400_frame_weld.yaml"
    raw = _raw(path, None)
    raw.pop("base")
    fixed_scene = scene_from_dict(raw, path)
    free_scene = scene_from_dict(_raw(path, 2) | {"base": None}, path)
    opts = {"samples": 500, "starts": 2, "robust": "none", "seed": 0}
    fixed = optimize(fixed_scene, with_options(fixed_scene.optimizer, **opts))
    free = optimize(free_scene, with_options(free_scene.optimizer, **opts))
    assert free.best.evaluation.ammvr >= 1.2 * fixed.best.evaluation.ammvr
    assert len(free.best.stored.axis_offset[0]) == 2
    t_fixed = cycle_time_of(fixed.scene, fixed.best.evaluation)
    t_free = cycle_time_of(free.scene, free.best.evaluation)
    assert t_free > t_fixed
