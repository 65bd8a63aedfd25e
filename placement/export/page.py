"""``placement report``: one self-contained HTML page of a placement, or of a batch folder.

A placement's page holds the answer (the base frame in every form of
:mod:`placement.export.frames`, the URDF origin, q_start), validate's checks table (the
verdict a result file stores, else a replay now, :func:`placement.api.validate`), the
runner-ups of other basins, the paper's figures (:mod:`placement.sim.plots`), stills of
the replay (:func:`placement.sim.render.render_poster`, offscreen) and the placement map
when one is given or found. Every image is embedded as a ``data:`` URI: the file can be
mailed alone. A batch folder's page is a table of its jobs (``summary.json``), each
linked to its result file, and, with ``jobs``, to a page of its own.

The page carries one small inline script: once loaded, it records how many of its images
decoded (``<html data-images-loaded="k/n">``), which a headless browser's DOM dump shows.
"""

from __future__ import annotations

import base64
import html
import json
import math
import os
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from placement.errors import PlacementError, ResultError, UsageError, one_line
from placement.export.frames import CONVENTION, BaseFrame
from placement.files import write_text_atomic
from placement.fitness.problem import Problem
from placement.fitness.trajectory import Placed

STILLS = ((0.0, "start"), (0.5, "mid-trajectory (the poster)"), (1.0, "end"))
"""The replay's stills: fraction of the duration, caption."""
STILL_SIZE = (640, 480)
"""Width and height of a still [px]."""
SUMMARY = "summary.json"
"""A batch folder's table (:mod:`placement.runs.summary`)."""

CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;margin:2em auto;max-width:72em;
padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:2em}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:.2em .6em;
text-align:left;vertical-align:top}th{background:#f3f3f3}
td.num{text-align:right;font-variant-numeric:tabular-nums;font-family:ui-monospace,monospace}
.pass{color:#1a7f37;font-weight:600}.fail{color:#c62828;font-weight:600}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}
figcaption{font-size:.9em;color:#555}.note{color:#555;font-size:.9em}
code{font-family:ui-monospace,monospace;font-size:.95em}
"""
SCRIPT = """
window.addEventListener("load", function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; i++) { if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++; }
  document.documentElement.setAttribute("data-images-loaded", ok + "/" + imgs.length);
});
"""


def _e(x: Any) -> str:
    return html.escape(str(x), quote=True)


def _num(v: Any, fmt: str = ".6f") -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    text = format(float(v), fmt)
    return text[1:] if text.startswith("-") and float(text) == 0 else text  # no "-0.000"


def _vec(values: Sequence[float], fmt: str = ".6f") -> str:
    return ", ".join(_num(v, fmt) for v in values)


def _table(header: Sequence[str], rows: Sequence[Sequence[str]], num: Sequence[int] = ()) -> str:
    """An HTML table; cells are HTML already (escape what is text)."""
    head = "".join(f"<th>{_e(h)}</th>" for h in header)
    thead = f"<thead><tr>{head}</tr></thead>" if any(header) else ""
    body = "".join(
        "<tr>"
        + "".join(
            f'<td class="num">{c}</td>' if j in num else f"<td>{c}</td>" for j, c in enumerate(r)
        )
        + "</tr>"
        for r in rows
    )
    return f"<table>{thead}<tbody>{body}</tbody></table>"


def _verdict(passed: Any) -> str:
    if passed is None:
        return "-"
    return '<span class="pass">passed</span>' if passed else '<span class="fail">failed</span>'


def data_uri(png: str | Path) -> str:
    """The PNG file as a ``data:image/png;base64,...`` URI."""
    return "data:image/png;base64," + base64.b64encode(Path(png).read_bytes()).decode("ascii")


def _figure(png: Path, caption: str, alt: str) -> str:
    return (
        f'<figure><img src="{data_uri(png)}" alt="{_e(alt)}">'
        f"<figcaption>{_e(caption)}</figcaption></figure>"
    )


def _page(title: str, body: str) -> str:
    return (
        '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{_e(title)}</title>\n<style>{CSS}</style>\n"
        f"<script>{SCRIPT}</script>\n</head>\n<body>\n{body}\n</body>\n</html>\n"
    )


# ----------------------------------------------------------------------------- sections


def answer_section(scene: Problem, placements: Sequence[Placed], ammvr: float | None) -> str:
    """The base frame in every form, the URDF origin and q_start."""
    from placement.export.ros import origin_attributes

    frame = BaseFrame.from_pose(placements[0].base)
    a, b, c = frame.euler_zyx_deg
    o = origin_attributes(frame)
    rows = [
        ("AMMVR (Eq. 23)", _num(ammvr)),
        ("position [m]", _vec(frame.pos)),
        ("quaternion (w, x, y, z)", _vec(frame.quat, ".9f")),
        ("xyz [mm]", _vec(frame.xyz_mm, ".3f")),
        ("Euler ZYX [deg] (A, B, C)", _vec((a, b, c), ".4f")),
    ]
    yaw = frame.floor_yaw_deg
    if yaw is not None:
        rows.insert(
            1, ("floor base: x, y, z [m], yaw [deg]", f"{_vec(frame.pos, '.4f')}; yaw {yaw:.3f}")
        )
    rows += [
        ("URDF origin", f'<code>xyz="{_e(o["xyz"])}" rpy="{_e(o["rpy"])}"</code>'),
        (f"base link ({_e(scene.robot.model_path.name)})", _e(scene.robot.base_body)),
    ]
    for k, p in enumerate(placements):
        name = "q_start [deg]" if len(placements) == 1 else f"q_start, path {k + 1} [deg]"
        rows.append((name, _vec(np.degrees(p.q_start), ".3f")))
    matrix = "<br>".join(_vec(r, ".9f") for r in frame.matrix)
    rows.append(("4x4 matrix (base -> world)", matrix))
    table = _table(("", "value"), [(_e(k), v) for k, v in rows], num=(1,))
    return (
        f"<h2>The answer</h2>{table}"
        f'<p class="note">Conventions: {_e(CONVENTION)}. '
        "<code>placement export RESULT -o base.json|base.urdf|base.xacro|joints.csv</code> "
        "writes these forms, and the joint trajectory, as files.</p>"
    )


def _check_rows(report: Mapping[str, Any]) -> list[tuple[str, str, str]]:
    checks = report.get("checks")
    if not isinstance(checks, Mapping):
        return []
    return [
        (_e(name), _verdict(c.get("passed")), _e(c.get("message") or ""))
        for name, c in checks.items()
        if isinstance(c, Mapping)
    ]


def checks_section(report: Mapping[str, Any], where: str) -> str:
    """validate's checks table: one per path for a cell, and its moves."""
    parts = [f"<h2>Validation: {_verdict(report.get('passed'))}</h2>"]
    parts.append(f'<p class="note">{_e(where)}</p>')
    header = ("check", "verdict", "figures")
    if isinstance(report.get("paths"), list):
        for k, p in enumerate(report["paths"]):
            if isinstance(p, Mapping):
                parts.append(f"<h3>path {k + 1}: {_e(p.get('name', ''))}</h3>")
                parts.append(_table(header, _check_rows(p)))
        moves = [m for m in report.get("moves") or [] if isinstance(m, Mapping)]
        if moves:
            parts.append("<h3>the moves between paths</h3>")
            parts.append(
                _table(
                    ("move", "verdict", "figures"),
                    [
                        (str(i + 1), _verdict(m.get("passed")), _e(m.get("message") or ""))
                        for i, m in enumerate(moves)
                    ],
                )
            )
    else:
        parts.append(_table(header, _check_rows(report)))
    return "".join(parts)


def runner_ups_section(result: Mapping[str, Any] | None) -> str:
    """The best placements of other basins (a result's ``runner_ups``)."""
    if result is None:
        return "<h2>Runner-ups</h2><p>None: a scene's own placement (no search was run).</p>"
    ups = [u for u in result.get("runner_ups") or [] if u]
    if not ups:
        return "<h2>Runner-ups</h2><p>None: the search found no other basin.</p>"
    best = float(result.get("ammvr") or 0.0)
    rows = []
    for i, u in enumerate(ups):
        try:
            f = BaseFrame.from_pos_quat(u["base"]["pos"], u["base"]["quat"])
            value = float(u["ammvr"])
        except (KeyError, TypeError, ValueError):
            raise ResultError(f"runner_ups[{i}]: malformed; fix: re-run optimize") from None
        yaw = f.floor_yaw_deg
        rows.append(
            (
                str(i + 1),
                _num(value),
                f"{value / best:.1%}" if best > 0 else "-",
                _vec(f.pos, ".4f"),
                _num(yaw, ".3f") if yaw is not None else _vec(f.euler_zyx_deg, ".3f"),
                _e(u.get("branch") or "-"),
            )
        )
    header = ("#", "AMMVR", "of the best", "base pos [m]", "yaw / Euler ZYX [deg]", "branch")
    return "<h2>Runner-ups (other basins, best first)</h2>" + _table(header, rows, (1, 2, 3, 4))


def _plots(scene: Problem, result: Mapping[str, Any] | None, folder: Path) -> list[Path]:
    from placement.sim.plots import plot_result, plot_scene

    files = plot_result(scene, result, folder) if result is not None else plot_scene(scene, folder)
    return [Path(f) for f in files]


def figures_section(scene: Problem, result: Mapping[str, Any] | None, folder: Path) -> str:
    """The paper's figures (Figs. 6-9, 11-15), embedded."""
    files = _plots(scene, result, folder / "plots")
    parts = ["<h2>The paper's figures</h2>"]
    for f in files:
        rel = f.relative_to(folder / "plots")
        parts.append(_figure(f, str(rel.with_suffix("")), f"figure {rel}"))
    return "".join(parts)


def stills_section(
    scene: Problem, placements: Sequence[Placed], folder: Path, size: tuple[int, int]
) -> str:
    """Stills of the replay (offscreen); a note instead where rendering is unavailable."""
    from placement.fitness.time_optimal import resolve
    from placement.sim.render import render_stills

    multi = bool(scene.other_paths)
    side: Any = [list(placements)] if multi else [placements[0]]
    timed = resolve(scene, list(placements) if multi else placements[0])
    pngs = [(at, folder / f"still_{at:.2f}.png") for at, _ in STILLS]
    head = "<h2>The replay</h2>"
    try:
        render_stills(timed, side, pngs, width=size[0], height=size[1])
    except PlacementError as exc:
        return head + f'<p class="note">No stills: {_e(one_line(str(exc)))}</p>'
    figures = [
        _figure(png, caption, f"the robot at {caption}")
        for (_, png), (_, caption) in zip(pngs, STILLS, strict=True)
    ]
    return head + "".join(figures)


def map_section(map_png: Path | None) -> str:
    """The placement map's picture, when there is one."""
    if map_png is None:
        return ""
    return "<h2>The placement map</h2>" + _figure(map_png, str(map_png.name), "placement map")


def _validation(
    scene: Problem, result: Mapping[str, Any] | None, placements: Sequence[Placed]
) -> tuple[Mapping[str, Any], str]:
    """The stored verdict of a result, else a replay now."""
    stored = None if result is None else result.get("validation")
    if isinstance(stored, Mapping) and isinstance(stored.get("report"), Mapping):
        return stored["report"], "as `placement optimize` validated it (stored in the result)"
    from placement.api import validate

    placement: Any = result if result is not None else None
    if result is None and not scene.other_paths:
        placement = placements[0]
    return validate(scene, placement).to_dict(), "replayed now (`placement validate`)"


def placement_page(
    scene: Problem,
    placements: Sequence[Placed],
    *,
    source: str | Path,
    result: Mapping[str, Any] | None = None,
    ammvr: float | None = None,
    map_png: str | Path | None = None,
    stills: bool = True,
    still_size: tuple[int, int] | None = None,
) -> str:
    """The HTML of one placement's page.

    Args:
        scene: The placement's scene.
        placements: One :class:`Placed` per path.
        source: The result or scene file it comes from (named in the page).
        result: The result file's fields (runner-ups, history, stored verdict), or None
            for a scene's own placement.
        ammvr: The placement's AMMVR.
        map_png: A placement map picture to include, or None.
        stills: Render stills of the replay (offscreen OpenGL).
        still_size: Their width and height [px] (default :data:`STILL_SIZE`).
    """
    report, where = _validation(scene, result, placements)
    with tempfile.TemporaryDirectory(prefix="placement-report-") as tmp:
        folder = Path(tmp)
        meta = [
            ("scene", f"{_e(scene.name)} (<code>{_e(scene.file)}</code>)"),
            ("source", f"<code>{_e(source)}</code>"),
        ]
        if result is not None:
            meta += [
                (k, _e(result.get(k)))
                for k in ("method", "mode", "seed", "date")
                if result.get(k) is not None
            ]
        body = [
            f"<h1>Base placement: {_e(scene.name)}</h1>",
            _table(("", ""), meta),
            answer_section(scene, placements, ammvr),
            checks_section(report, where),
            runner_ups_section(result),
            figures_section(scene, result, folder),
            stills_section(scene, placements, folder, still_size or STILL_SIZE) if stills else "",
            map_section(None if map_png is None else Path(map_png)),
        ]
        return _page(f"placement: {scene.name}", "\n".join(body))


def write_placement_report(out: str | Path, **kwargs: Any) -> Path:
    """Writes :func:`placement_page` (same keywords) to ``out`` atomically."""
    write_text_atomic(out, placement_page(**kwargs))
    return Path(out)


# ----------------------------------------------------------------------------- batches


def _row_result(folder: Path, text: Any) -> Path | None:
    if not text:
        return None
    p = Path(str(text))
    for candidate in (p, folder / p, folder / p.name):
        if candidate.is_file():
            return candidate
    return None


def _job_page(result_file: Path, out: Path) -> str | None:
    """Writes a job's page; None, or one line why not."""
    from placement.scene.result import load_result, result_scene_file
    from placement.scene.scene import load_scene

    try:
        result = load_result(result_file)
        scene = load_scene(result_scene_file(result_file, result))
        placements = result.placements(scene)
        write_placement_report(
            out,
            scene=scene,
            placements=placements,
            source=result_file,
            result=result,
            ammvr=float(result.get("ammvr") or 0.0),
            stills=False,
        )
    except PlacementError as exc:
        return one_line(str(exc))
    return None


def batch_page(folder: str | Path, out: str | Path, *, jobs: bool = False) -> str:
    """The HTML of a batch folder's page: a table of its jobs with links.

    Args:
        folder: The batch's output folder (holding ``summary.json``).
        out: Where the page will be written (links are relative to its folder).
        jobs: Also write a page per feasible job, ``<out stem>_jobs/<result stem>.html``
            (without stills), and link it.

    Raises:
        UsageError: No readable ``summary.json`` in ``folder``.
    """
    folder, out = Path(folder), Path(out)
    summary = folder / SUMMARY
    try:
        rows = json.loads(summary.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise UsageError(
            f"{summary}: cannot read the batch summary ({exc}); fix: give the folder "
            "`placement batch` wrote"
        ) from None
    if not isinstance(rows, list):
        raise UsageError(f"{summary}: not a list of rows; fix: re-run `placement batch`")
    table = []
    for r in rows:
        if not isinstance(r, Mapping):
            continue
        res = _row_result(folder, r.get("result"))
        links = []
        if res is not None:
            links.append(f'<a href="{_e(os.path.relpath(res, out.parent))}">result</a>')
            if jobs and r.get("feasible"):
                page = out.parent / f"{out.stem}_jobs" / f"{res.stem}.html"
                why = _job_page(res, page)
                if why is None:
                    links.append(f'<a href="{_e(os.path.relpath(page, out.parent))}">report</a>')
                else:
                    links.append(f'<span class="note">no report: {_e(why)}</span>')
        status = str(r.get("status") or "")
        cls = "pass" if status == "ok" else ("fail" if status in ("failed", "rejected") else "")
        table.append(
            (
                _e(r.get("scene") or ""),
                _e(r.get("method") or ""),
                _e(r.get("seed") if r.get("seed") is not None else ""),
                f'<span class="{cls}">{_e(status)}</span>',
                _e(r.get("validated") or "-"),
                _num(r.get("ammvr")),
                _num(r.get("cycle_time_s"), ".3f"),
                _num(r.get("wall_time_s"), ".1f"),
                _e(r.get("reason") or r.get("note") or ""),
                " ".join(links) or "-",
            )
        )
    header = (
        "scene",
        "method",
        "seed",
        "status",
        "validated",
        "AMMVR",
        "cycle time [s]",
        "wall [s]",
        "reason / note",
        "files",
    )
    ok = sum(1 for r in rows if isinstance(r, Mapping) and r.get("status") == "ok")
    body = (
        f"<h1>Batch: {_e(folder)}</h1>"
        f"<p>{len(table)} jobs, {ok} ok. <code>placement report RESULT</code> gives a job's "
        "full page (with the replay's stills).</p>" + _table(header, table, (2, 5, 6, 7))
    )
    return _page(f"placement batch: {folder.name}", body)


def write_batch_report(folder: str | Path, out: str | Path, *, jobs: bool = False) -> Path:
    """Writes :func:`batch_page` to ``out`` atomically."""
    write_text_atomic(out, batch_page(folder, out, jobs=jobs))
    return Path(out)
