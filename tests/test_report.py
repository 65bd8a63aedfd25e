"""``placement report``: one self-contained page, checked as HTML and in a real browser.

The page is parsed for what it must hold (the base in every form, validate's checks, the
runner-ups, the figures, the stills, the map), every image is a ``data:`` URI that
decodes, and headless Chromium renders it with every image loaded (the page's marker
``data-images-loaded="k/n"`` in the DOM dump) and no console message. A broken page
(a bad image, a console error) shows both failures, so the browser check can fail.
"""

from __future__ import annotations

import base64
import io
import json
import os
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from PIL import Image

from placement.api import validate
from placement.cli.main import main
from placement.errors import RenderError
from placement.export import page as page_module
from placement.export.frames import BaseFrame
from placement.fitness.evaluation import evaluate
from placement.fitness.trajectory import Placed
from placement.geometry.pose import Pose
from placement.scene.result import save_result
from placement.scene.scene import load_scene

from conftest import ROOT

PIPE = ROOT / "scenes" / "pipe_weld_puma560.yaml"
DQ = np.array([0.0, 0.0, 0.0, 0.3, -0.2, 0.0])
CHROMIUM = "/usr/bin/chromium"
FIGURES = 9  # deviation, MVR, convergence, joint q, qdot, qddot, variation, TCP, twist
STILLS = len(page_module.STILLS)
SMALL = (160, 120)


class _Images(HTMLParser):
    """The page's <img> sources and <a> targets."""

    def __init__(self) -> None:
        super().__init__()
        self.images: list[str] = []
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.images.append(a.get("src") or "")
        if tag == "a":
            self.links.append(a.get("href") or "")


def _parse(text: str) -> _Images:
    p = _Images()
    p.feed(text)
    return p


def _text(html_text: str) -> str:
    """The page's text, tags dropped and whitespace collapsed."""
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", " ", html_text))


@pytest.fixture(scope="module")
def reported(tmp_path_factory):
    """A result of the pipe scene (its own floor base, a runner-up, a history), a map
    picture, and the page ``placement report`` writes of them."""
    folder = tmp_path_factory.mktemp("report")
    scene = load_scene(PIPE)
    ev = evaluate(scene, dense=False)
    assert ev.feasible
    # A runner-up as a result stores it: another base 2 cm off, a lower AMMVR.
    other = SimpleNamespace(
        ammvr=0.9 * ev.ammvr,
        q_start=ev.q_start + DQ,
        base_pos=ev.base_pos + np.array([0.02, 0.0, 0.0]),
        base_quat=ev.base_quat,
    )
    res = {
        "scene": str(PIPE),
        "method": "multistart",
        "mode": "floor",
        "seed": 0,
        "feasible": True,
        "ammvr": ev.ammvr,
        "q_start": ev.q_start.tolist(),
        "base": {"pos": ev.base_pos.tolist(), "quat": ev.base_quat.tolist()},
        "nodes": [n.to_dict() for n in ev.nodes],
        "history": {
            "best": [0.3, 0.4, ev.ammvr],
            "mean": [0.1, 0.2, 0.3],
            "feasible_share": [0.2, 0.5, 0.9],
        },
        "runner_ups": [
            {
                "ammvr": other.ammvr,
                "q_start": other.q_start.tolist(),
                "base": {"pos": other.base_pos.tolist(), "quat": other.base_quat.tolist()},
                "branch": "left-up-noflip",
            }
        ],
    }
    placed = Placed(ev.q_start, Pose.from_quat(ev.base_pos, ev.base_quat), ev.nodes)
    report = validate(scene, placed).to_dict()
    res["validation"] = {"passed": report["passed"], "report": report}
    result = save_result(folder / "pipe.json", res)
    map_png = folder / "pipe_map.png"
    Image.new("RGB", (40, 30), (200, 30, 30)).save(map_png)
    out = folder / "report.html"
    mp = pytest.MonkeyPatch()
    mp.setattr(page_module, "STILL_SIZE", SMALL)  # small stills: the same code, less CPU
    try:
        assert main(["report", str(result), "-o", str(out), "--map", str(map_png)]) == 0
    finally:
        mp.undo()
    return scene, ev, other, result, out, report


def test_the_page_holds_the_answer_checks_runner_ups_figures_stills_and_map(reported):
    _, ev, other, _, out, report = reported
    html_text = out.read_text()
    text = _text(html_text)
    frame = BaseFrame.from_pos_quat(ev.base_pos, ev.base_quat)
    yaw = np.degrees(np.arctan2(frame.rot[1, 0], frame.rot[0, 0]))  # an upright base
    assert abs(frame.rot[2, 2] - 1) < 1e-12
    assert f"yaw {yaw:.3f}" in text
    assert ", ".join(f"{v:.9f}" for v in frame.quat) in text
    assert ", ".join(f"{v:.3f}" for v in ev.base_pos * 1e3) in text
    assert f"{yaw:.4f}, 0.0000, 0.0000" in text  # Euler ZYX [deg]: the yaw alone
    assert f'xyz="{" ".join(repr(float(v)) for v in ev.base_pos)}"' in html_text
    assert ", ".join(f"{v:.3f}" for v in np.degrees(ev.q_start)) in text
    # validate's checks, each with its verdict, as the result stores them.
    checks = report["checks"]
    assert len(checks) >= 6
    for name, c in checks.items():
        verdict = "passed" if c["passed"] else "failed"
        assert f"{name} {verdict} {c['message']}" in text, name
    assert "stored in the result" in text
    assert f"{other.ammvr:.6f} {other.ammvr / ev.ammvr:.1%}" in text  # the runner-up
    assert "left-up-noflip" in text
    assert "The placement map" in text and "The replay" in text


def test_every_image_is_embedded_and_decodes(reported):
    *_, out, _ = reported
    html_text = out.read_text()
    parsed = _parse(html_text)
    assert len(parsed.images) == FIGURES + STILLS + 1  # and the map
    sizes = []
    for src in parsed.images:
        assert src.startswith("data:image/png;base64,")
        img = Image.open(io.BytesIO(base64.b64decode(src.split(",", 1)[1])))
        sizes.append(img.size)
    assert (40, 30) in sizes and sizes.count(SMALL) == STILLS
    assert not re.search(r"""(src|href)=["']?(https?:|file:|//)""", html_text)  # self-contained


def _chromium(page: Path, profile: Path) -> tuple[str, list[str]]:
    """Headless Chromium's DOM dump of ``page`` and the console lines of its log."""
    run = subprocess.run(
        [
            CHROMIUM,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            f"--user-data-dir={profile}",
            "--enable-logging=stderr",
            "--v=1",
            "--dump-dom",
            page.as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert run.returncode == 0, run.stderr[-2000:]
    console = [line for line in run.stderr.splitlines() if ":CONSOLE" in line]
    return run.stdout, console


def _loaded(dom: str) -> str | None:
    m = re.search(r'data-images-loaded="(\d+/\d+)"', dom)
    return None if m is None else m.group(1)


@pytest.mark.skipif(
    not os.access(CHROMIUM, os.X_OK) and not os.environ.get("CI"),
    reason="no /usr/bin/chromium (apt-get install chromium; .ci/run installs it)",
)
def test_the_page_renders_in_headless_chromium_with_every_image_and_no_console_error(
    reported, tmp_path
):
    *_, out, _ = reported
    n = FIGURES + STILLS + 1
    dom, console = _chromium(out, tmp_path / "profile")
    assert "<h1>Base placement: pipe_weld_puma560</h1>" in dom
    assert _loaded(dom) == f"{n}/{n}"
    assert console == []
    # The same check on a broken copy: one image that does not decode, one console error.
    broken = tmp_path / "broken.html"
    text = out.read_text()
    first = text.index('src="data:image/png;base64,') + len('src="data:image/png;base64,')
    text = text[:first] + "AAAA" + text[text.index('"', first) :]
    broken.write_text(text.replace("</body>", '<script>console.error("boom")</script></body>'))
    dom, console = _chromium(broken, tmp_path / "profile2")
    assert _loaded(dom) == f"{n - 1}/{n}"
    assert len(console) == 1 and "boom" in console[0]


def test_a_batch_folder_gives_a_table_of_its_jobs_with_links(reported, tmp_path, capsys):
    *_, result, _, _ = reported
    batch = tmp_path / "batch"
    batch.mkdir()
    shutil.copy(result, batch / "pipe.multistart.seed0.json")
    rows = [
        {
            "scene": "pipe_weld_puma560",
            "method": "multistart",
            "seed": 0,
            "status": "ok",
            "feasible": True,
            "validated": "passed",
            "ammvr": 0.4354,
            "cycle_time_s": 3.2,
            "wall_time_s": 12.0,
            "reason": None,
            "note": None,
            "result": "pipe.multistart.seed0.json",
        },
        {
            "scene": "pipe_weld_puma560",
            "method": "ga",
            "seed": 1,
            "status": "failed",
            "feasible": False,
            "validated": None,
            "ammvr": None,
            "cycle_time_s": None,
            "wall_time_s": 0.1,
            "reason": "boom: the worker died",
            "note": None,
            "result": None,
        },
    ]
    (batch / "summary.json").write_text(json.dumps(rows))
    out = tmp_path / "pages" / "batch.html"
    assert main(["report", str(batch), "-o", str(out)]) == 0
    html_text = out.read_text()
    body = html_text[html_text.index("<tbody>") : html_text.index("</tbody>")]
    assert body.count("<tr>") == 2
    assert "boom: the worker died" in body and "0.435400" in body and "3.200" in body
    (link,) = _parse(html_text).links
    assert (out.parent / link).resolve() == (batch / "pipe.multistart.seed0.json").resolve()
    assert "2 jobs, 1 ok" in _text(html_text)
    capsys.readouterr()
    assert main(["report", str(tmp_path), "-o", str(tmp_path / "x.html")]) == 2
    err = capsys.readouterr().err
    assert "summary.json: cannot read the batch summary" in err and err.count("\n") == 1


@pytest.mark.slow
def test_a_batch_folder_with_jobs_links_a_page_per_job(reported, tmp_path):
    *_, result, _, _ = reported
    batch = tmp_path / "batch"
    batch.mkdir()
    shutil.copy(result, batch / "job.json")
    row = {
        "scene": "pipe",
        "method": "ga",
        "seed": 0,
        "status": "ok",
        "feasible": True,
        "result": "job.json",
    }
    (batch / "summary.json").write_text(json.dumps([row]))
    out = tmp_path / "batch.html"
    assert main(["report", str(batch), "-o", str(out), "--jobs"]) == 0
    links = _parse(out.read_text()).links
    assert links == ["batch/job.json", "batch_jobs/job.html"]
    job = (tmp_path / links[1]).read_text()
    assert len(_parse(job).images) == FIGURES and "Validation:" in job
    assert "stored in the result" in job


def test_stills_that_cannot_render_leave_a_note(reported, monkeypatch, tmp_path):
    scene, ev, *_ = reported
    from placement.sim import render

    def no_gl(*args, **kwargs):
        raise RenderError("offscreen OpenGL: no EGL; fix: install libegl1")

    monkeypatch.setattr(render, "render_stills", no_gl)
    placed = Placed(ev.q_start, Pose.from_quat(ev.base_pos, ev.base_quat), ev.nodes)
    html_text = page_module.stills_section(scene, [placed], tmp_path, (32, 24))
    assert "No stills: offscreen OpenGL: no EGL; fix: install libegl1" in html_text
    assert "<img" not in html_text


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["-o", "r.txt"], "is not an .html file"),
        (["--jobs"], "--jobs: for a batch folder"),
    ],
)
def test_usage_errors_are_one_line(reported, argv, fragment, capsys):
    *_, result, _, _ = reported
    assert main(["report", str(result), *argv]) == 2
    err = capsys.readouterr().err
    assert fragment in err and err.count("\n") == 1
