"""Offscreen videos and posters (Mesa EGL on the CPU; small sizes keep this fast)."""

from __future__ import annotations

import json
from pathlib import Path

import imageio_ffmpeg
import matplotlib.image as mpimg
import numpy as np
import pytest

from placement.cli.main import main
from placement.fitness.evaluation import evaluate
from placement.geometry.pose import Pose
from placement.scene.result import save_result
from placement.scene.scene import load_scene
from placement.sim.render import (
    Placed,
    RenderError,
    make_renderer,
    nodes_from_dicts,
    render_poster,
    render_video,
)

from conftest import ROOT

PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
# A second feasible placement of the pipe scene (a wrist-perturbed start): other base, other AMMVR.
DQ = np.array([0.0, 0.0, 0.0, 0.3, -0.2, 0.0])


@pytest.fixture(scope="module")
def pipe():
    scene = load_scene(PIPE)
    before = evaluate(scene, dense=False)
    after = evaluate(scene, before.q_start + DQ, dense=False)
    assert before.feasible and after.feasible
    assert not np.allclose(before.base_pos, after.base_pos)
    return scene, before, after


def _placed(ev) -> Placed:
    return Placed(ev.q_start, Pose.from_quat(ev.base_pos, ev.base_quat), ev.nodes)


def _video_meta(path: Path) -> tuple[int, float, tuple[int, int], list[np.ndarray]]:
    frames, secs = imageio_ffmpeg.count_frames_and_secs(str(path))
    gen = imageio_ffmpeg.read_frames(str(path))
    meta = next(gen)
    w, h = meta["size"]
    images = [np.frombuffer(f, dtype=np.uint8).reshape(h, w, 3) for f in gen]
    return frames, secs, (w, h), images


def test_compare_video_matches_the_request_and_shows_motion(pipe, tmp_path):
    scene, before, after = pipe
    out = tmp_path / "cmp.mp4"
    render_video(
        scene,
        [_placed(before), _placed(after)],
        out,
        width=96,
        height=72,
        fps=8,
        duration=1.0,
        quality="draft",
    )
    frames, secs, size, images = _video_meta(out)
    assert (frames, size) == (8, (96, 72))
    assert secs == pytest.approx(1.0, abs=1e-6)
    assert len(images) == 8
    assert not list(tmp_path.glob(".cmp.mp4*")), "no temporary file left behind"
    for image in images:
        assert image.astype(float).std() > 10.0, "frame is blank"
    first, last = images[0].astype(float), images[-1].astype(float)
    for pane in (slice(0, 48), slice(48, 96)):  # both robots move
        assert np.abs(first[:, pane] - last[:, pane]).mean() > 1.0


def test_single_video_default_duration_is_real_time(pipe, tmp_path):
    scene, before, _ = pipe
    out = render_video(scene, _placed(before), tmp_path / "one.mp4", width=64, height=48, fps=1)
    frames, secs, size, _ = _video_meta(out)
    assert size == (64, 48)
    assert frames == round(scene.speed_law.duration(scene.path.length))  # 10 s at 1 fps
    assert secs == pytest.approx(frames, abs=1e-6)


def test_poster_is_a_non_blank_png(pipe, tmp_path):
    scene, before, after = pipe
    out = render_poster(
        scene,
        [_placed(before), _placed(after)],
        tmp_path / "p.png",
        width=120,
        height=90,
        camera="front",
        captions=["before", "after"],
    )
    img = mpimg.imread(out)
    assert img.shape[:2] == (90, 120)
    assert img[..., :3].std() > 0.05


def test_options_are_validated_up_front(pipe, tmp_path):
    scene, before, _ = pipe
    p = _placed(before)
    with pytest.raises(ValueError, match="width: must be even"):
        render_video(scene, p, tmp_path / "x.mp4", width=95)
    with pytest.raises(ValueError, match="fps"):
        render_video(scene, p, tmp_path / "x.mp4", fps=0)
    with pytest.raises(ValueError, match=r"\.mp4"):
        render_video(scene, p, tmp_path / "x.avi")
    with pytest.raises(ValueError, match="quality"):
        render_video(scene, p, tmp_path / "x.mp4", quality="ultra")
    with pytest.raises(ValueError, match="one or two"):
        render_video(scene, [p, p, p], tmp_path / "x.mp4")
    with pytest.raises(ValueError, match="captions"):
        render_poster(scene, p, tmp_path / "x.png", captions=["a", "b"])
    with pytest.raises(RenderError, match="no such camera"):
        render_poster(scene, p, tmp_path / "x.png", camera="nope", width=32, height=24)
    assert not list(tmp_path.iterdir())


def test_missing_egl_names_the_remedy(monkeypatch):
    import mujoco

    def broken(*args, **kwargs):
        raise mujoco.FatalError("gladLoadGL error")

    monkeypatch.setattr(mujoco, "Renderer", broken)
    model = mujoco.MjModel.from_xml_string("<mujoco/>")
    with pytest.raises(RenderError, match="libegl1") as info:
        make_renderer(model, 32, 24)
    assert "MUJOCO_GL=osmesa" in str(info.value)


def _result_file(tmp_path: Path, scene, before, after) -> Path:
    res = {
        "scene": str(PIPE),
        "scene_name": scene.name,
        "method": "ga",
        "seed": 0,
        "mode": "free",
        "feasible": True,
        "ammvr": after.ammvr,
        "q_start": after.q_start,
        "base": {"pos": after.base_pos, "quat": after.base_quat},
        "nodes": [n.to_dict() for n in after.nodes],
        "initial_best": {
            "ammvr": before.ammvr,
            "q_start": before.q_start,
            "base": {"pos": before.base_pos, "quat": before.base_quat},
        },
        "history": {"best": [before.ammvr, after.ammvr], "mean": [0.1, 0.2]},
    }
    path = tmp_path / "res.json"
    save_result(path, res)
    return path


def test_cli_render_compare_initial_and_poster(pipe, tmp_path, capsys):
    scene, before, after = pipe
    res = _result_file(tmp_path, scene, before, after)
    out, poster = tmp_path / "v.mp4", tmp_path / "v.png"
    code = main(
        [
            "render",
            str(res),
            "--compare",
            "initial",
            "-o",
            str(out),
            "--width",
            "64",
            "--height",
            "48",
            "--fps",
            "4",
            "--duration",
            "1",
            "--quality",
            "draft",
            "--poster",
            str(poster),
        ]
    )
    assert code == 0
    assert "frames/s" in capsys.readouterr().out
    frames, _, size, _ = _video_meta(out)
    assert (frames, size) == (4, (64, 48))
    assert mpimg.imread(poster).shape[:2] == (48, 64)
    # The result's nodes are those the renderer replays.
    assert len(nodes_from_dicts(json.loads(res.read_text())["nodes"])) == len(after.nodes)


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["--width", "63"], "--width"),
        (["--compare", "initial"], "initial_best: infeasible"),
        (["-o", "x.avi"], "-o"),
    ],
)
def test_cli_render_errors_are_one_line(pipe, tmp_path, capsys, argv, fragment):
    scene, before, after = pipe
    res = _result_file(tmp_path, scene, before, after)
    data = json.loads(res.read_text())
    data["initial_best"]["q_start"] = (before.q_start + np.array([0, 0.2, -0.2, 0, 0, 0])).tolist()
    res.write_text(json.dumps(data))
    assert main(["render", str(res), "--no-video", "--poster", str(tmp_path / "p.png"), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert fragment in err and err.count("\n") == 0


def test_cli_render_missing_result(tmp_path, capsys):
    assert main(["render", str(tmp_path / "none.json")]) == 2
    assert "result file not found" in capsys.readouterr().err


def test_cli_names_the_flag_of_a_renderer_error():
    """The renderer speaks of arguments (``camera``); the command line of flags."""
    from placement.cli.render import _as_flag
    from placement.errors import ArgumentError, RenderError, UsageError

    e = _as_flag(ArgumentError("fps", "must be > 0, got -1", "give a positive rate"))
    assert (
        isinstance(e, UsageError)
        and str(e) == "--fps: must be > 0, got -1; fix: give a positive rate"
    )
    e = _as_flag(
        RenderError(
            "camera: no such camera 'x' in c.xml; fix: use one of ['a'], or None for a free camera"
        )
    )
    assert isinstance(e, RenderError)
    assert str(e) == (
        "--camera: no such camera 'x' in c.xml; fix: use one of ['a'], "
        "or leave --camera out for a free camera"
    )
    other = ArgumentError("placements", "got int", "use placement.placed")
    assert _as_flag(other) is other


def _ink_columns(text: str, font) -> np.ndarray:
    """Which pixel columns of ``text`` drawn with ``font`` hold ink."""
    from PIL import Image, ImageDraw

    img = Image.new("L", (600, 60), 0)
    ImageDraw.Draw(img).text((0, 0), text, font=font, fill=255)
    return (np.asarray(img) > 64).any(axis=0)


def _blank_runs(cols: np.ndarray) -> list[tuple[int, int]]:
    """(start, length) of the blank runs between the first and last inked column."""
    ink = np.flatnonzero(cols)
    runs, start = [], None
    for x in range(ink[0], ink[-1] + 1):
        if not cols[x] and start is None:
            start = x
        elif cols[x] and start is not None:
            runs.append((start, x - start))
            start = None
    return runs


def test_the_caption_at_320x240_shows_its_space():
    """At 320x240 the caption ``AMMVR 0.4338`` keeps a gap at its space clearly wider
    than any gap between two letters (Pillow's default font at 10 px drew both 2 px
    wide: ``AMMVR0.4338``)."""
    from placement.sim.render import _font

    font = _font(240)
    runs = _blank_runs(_ink_columns("AMMVR 0.4338", font))
    end_of_word = np.flatnonzero(_ink_columns("AMMVR", font))[-1]
    (space,) = [r for r in runs if r[0] == end_of_word + 1]
    letters = [length for r in runs if r != space for length in [r[1]]]
    assert space[1] >= 4 and space[1] >= max(letters) + 2, (space, letters)


def test_a_long_pane_caption_is_wrapped_then_shortened_to_the_pane():
    """The --compare caption of a 320x240 frame (two 160 px panes): broken after its
    label, the label cut in the middle, every line within the pane by its text extent."""
    from PIL import Image, ImageDraw

    from placement.cli.render import _pane_label
    from placement.sim.render import _font, fit_caption

    font = _font(240)
    draw = ImageDraw.Draw(Image.new("L", (1, 1)))
    room = 160 - 3 * max(2, 240 // 120)
    text = "pipe_weld_puma560.ga.seed0: AMMVR 0.4338"
    assert draw.textlength(text, font=font) > room  # the case to fix
    lines = fit_caption(text, font, room)
    assert len(lines) == 2 and lines[1] == "AMMVR 0.4338"
    assert lines[0].startswith("pipe_") and lines[0].endswith("seed0:") and "\u2026" in lines[0]
    assert all(draw.textlength(line, font=font) <= room for line in lines)
    assert fit_caption("before: AMMVR 0.4338", font, room) == ["before: AMMVR 0.4338"]
    short = f"{_pane_label('pipe_weld_puma560.ga.seed0', 'pipe_weld_puma560')}: AMMVR 0.4338"
    assert short == "ga.seed0: AMMVR 0.4338"
    assert all(draw.textlength(line, font=font) <= room for line in fit_caption(short, font, room))
    assert _pane_label("other_scene.ga.seed0", "pipe_weld_puma560") == "other_scene.ga.seed0"
