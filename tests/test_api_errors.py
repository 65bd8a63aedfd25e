"""The library's error promise: every mistake a caller of ``placement`` can make raises a
:class:`~placement.errors.PlacementError` kind whose message is one line naming the
argument (or option) and the fix, before any work starts.

Each public function of ``placement.__all__`` is probed with wrong types, bad numbers,
unknown keywords and wrong placement objects; a probe fails if a bare ``ValueError`` or
``TypeError`` escapes, if the message spans lines, or if it names another argument.
"""

from __future__ import annotations

import inspect

import numpy as np
import pytest

import placement
from placement.errors import PlacementError

from conftest import ROOT

PAPER = ROOT / "scenes" / "paper_puma560.yaml"
CELL = ROOT / "scenes" / "cut_two_holes_puma560.yaml"


@pytest.fixture(scope="module")
def scene():
    return placement.load_scene(PAPER)


@pytest.fixture(scope="module")
def cell():
    return placement.load_scene(CELL)


def _placed(scene):
    return placement.placed(scene)


# (function, (positional, keyword) arguments from the scene and tmp_path, the name the
# message starts with)
PROBES = [
    ("load_scene", lambda s, tmp: ((3,), {}), "path"),
    ("load_scene", lambda s, tmp: ((None,), {}), "path"),
    ("load_scene", lambda s, tmp: ((tmp / "missing.yaml",), {}), "<tmp>"),  # the file's name
    ("evaluate", lambda s, tmp: (("scene.yaml",), {}), "scene"),
    ("evaluate", lambda s, tmp: ((s, "abc"), {}), "q_start"),
    ("evaluate", lambda s, tmp: ((s, [0.1, 0.2]), {}), "q_start"),
    ("evaluate", lambda s, tmp: ((s, [np.nan] * 6), {}), "q_start"),
    ("check_options", lambda s, tmp: ((3,), {}), "scene"),
    ("check_options", lambda s, tmp: ((s,), {"population": 0}), "population"),
    ("check_options", lambda s, tmp: ((s,), {"bogus": 1}), "bogus"),
    ("check_options", lambda s, tmp: ((s,), {"evaluator": "gpu"}), "evaluator"),
    ("optimize", lambda s, tmp: ((None,), {}), "scene"),
    ("optimize", lambda s, tmp: ((s,), {"population": -1}), "population"),
    ("optimize", lambda s, tmp: ((s,), {"generations": 0.5}), "generations"),
    ("optimize", lambda s, tmp: ((s,), {"seed": "one"}), "seed"),
    ("optimize", lambda s, tmp: ((s,), {"bogus": 1}), "bogus"),
    ("optimize", lambda s, tmp: ((s,), {"progress": 3}), "progress"),
    ("placed", lambda s, tmp: ((s, 3), {}), "placement"),
    ("placed", lambda s, tmp: ((s, "result.json"), {}), "placement"),
    ("placed", lambda s, tmp: ((3,), {}), "scene"),
    ("placed_paths", lambda s, tmp: ((s, 3), {}), "placement"),
    ("placed_paths", lambda s, tmp: (({},), {}), "scene"),
    ("validate", lambda s, tmp: ((s, 3), {}), "placement"),
    ("validate", lambda s, tmp: ((3,), {}), "scene"),
    ("validate", lambda s, tmp: ((s,), {"bogus": 1}), "bogus"),
    ("validate", lambda s, tmp: ((s,), {"dt": 0}), "dt"),
    ("validate", lambda s, tmp: ((s,), {"dt": "fast"}), "dt"),
    ("validate", lambda s, tmp: ((s,), {"tracking_tolerance": "tight"}), "tracking_tolerance"),
    ("render", lambda s, tmp: ((s, None, None), {"fps": -1}), "out_path"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"fps": -1}), "fps"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"fps": 0}), "fps"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"colour": "red"}), "colour"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"width": 641}), "width"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"height": 0}), "height"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"duration": -2.0}), "duration"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"quality": "ultra"}), "quality"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"camera": 3}), "camera"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"captions": 3}), "captions"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"crf": "high"}), "crf"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.avi"), {}), "out_path"),
    ("render", lambda s, tmp: ((s, None, 3), {}), "out_path"),
    ("render", lambda s, tmp: ((s, 3, tmp / "v.mp4"), {}), "placement"),
    ("render", lambda s, tmp: ((s, None, tmp / "v.mp4"), {"compare": "initial"}), "compare"),
    ("render", lambda s, tmp: ((s, None, None), {"poster": tmp / "p.jpg"}), "poster"),
    ("render", lambda s, tmp: ((s, None, None), {"poster": tmp / "p.png", "fps": 30}), "fps"),
    ("render", lambda s, tmp: ((s, None, None), {"poster": tmp / "p.png", "width": 0}), "width"),
    ("render", lambda s, tmp: (("scene",), {}), "scene"),
    ("load_result", lambda s, tmp: ((3,), {}), "path"),
    ("load_result", lambda s, tmp: ((tmp / "missing.json",), {}), "<tmp>"),  # the file's name
    ("save_result", lambda s, tmp: ((tmp / "r.json", 3), {}), "result"),
    ("save_result", lambda s, tmp: ((tmp / "r.json", {"scene": "x"}), {}), "result"),
    ("save_result", lambda s, tmp: ((None, {}), {}), "path"),
]
"""Every probe: the function, its arguments, and the argument its message must name first."""


@pytest.mark.parametrize(("function", "call", "named"), PROBES)
def test_a_bad_argument_is_a_one_line_placement_error(scene, tmp_path, function, call, named):
    fn = getattr(placement, function)
    args, kwargs = call(scene, tmp_path)
    with pytest.raises(Exception) as info:
        fn(*args, **kwargs)
    exc = info.value
    assert isinstance(exc, PlacementError), f"{type(exc).__name__}: {exc}"
    text = str(exc)
    assert "\n" not in text and text.strip() == text, text
    assert text.startswith(str(tmp_path) if named == "<tmp>" else f"{named}: "), text
    assert "fix: " in text, text
    assert not list(tmp_path.iterdir()), "an error must come before any file is written"


def test_every_public_function_is_probed():
    """A function added to the root without a probe here fails this test."""
    functions = {n for n in placement.__all__ if inspect.isfunction(getattr(placement, n))}
    probed = {p.values[0] if hasattr(p, "values") else p[0] for p in PROBES}
    assert functions == probed, functions ^ probed
    assert len(functions) == 10


def test_a_placed_is_refused_for_a_scene_of_several_paths(cell, scene):
    """A cell of two paths takes the placement of both; one path's Placed is named."""
    one = _placed(scene)
    for fn in (placement.placed_paths, placement.validate):
        with pytest.raises(PlacementError, match=r"^placement: a Placed holds one path"):
            fn(cell, one)
    result_of_one = placement.evaluate(scene)
    with pytest.raises(PlacementError, match=r"^placement: evaluates 1 path\(s\), the scene has 2"):
        placement.placed_paths(cell, result_of_one)


def test_the_argument_error_is_a_value_and_type_error(scene):
    """Code written against the bare errors keeps catching them."""
    for kind in (ValueError, TypeError):
        with pytest.raises(kind, match=r"^placement: expected an OptimizationResult"):
            placement.placed(scene, 3)


def test_good_options_pass_the_checks(scene, tmp_path, monkeypatch):
    """The checks refuse only mistakes: valid options reach the renderer unchanged (the
    renderer replaced by a recorder, so no OpenGL is needed)."""
    from placement import api

    calls = []
    monkeypatch.setattr(api, "render_video", lambda *a, **k: calls.append(("video", k)) or a[2])
    monkeypatch.setattr(api, "render_poster", lambda *a, **k: calls.append(("poster", k)))
    options = {"width": 320, "height": 240, "fps": 12, "quality": "draft", "duration": 1.0}
    video = tmp_path / "v.mp4"
    assert placement.render(scene, None, video, poster=tmp_path / "p.png", **options) == video
    assert calls[0] == ("video", options)
    assert calls[1] == ("poster", {"width": 320, "height": 240, "quality": "draft"})
    assert placement.render(scene, None, None, poster=tmp_path / "p.png", width=100) is None
    assert calls[2] == ("poster", {"width": 100})
    assert len(calls) == 3
