"""Offscreen videos and posters of placements: the spline trajectory replayed in MuJoCo.

Each placement is a ``(q_start, base, nodes)`` triple (:class:`Placed`): the robot is
attached at ``base`` in the scene's workcell (:func:`placement.cell.workcell.assemble`), the
desired path and the nodes are drawn, and the joint-space spline through the nodes
(:class:`placement.fitness.trajectory.SplineTrajectory`) is played under the scene's speed law.
A TCP trace grows behind the tool. With two placements the two views are rendered side by
side into one frame (each with its own model and renderer), e.g. the best of the GA's
first generation against the optimum, each captioned with its AMMVR.

Rendering is offscreen through ``mujoco.Renderer``, by default with EGL on Linux (Mesa's EGL
runs on the CPU; no GPU or display needed); a ``MUJOCO_GL`` you set wins, and importing this
module changes no environment variable (:mod:`placement.sim.gl` chooses the backend). Videos
are H.264 MP4 written by ``mediapy`` with the ffmpeg of the ``imageio-ffmpeg`` wheel; frames
are streamed, so memory stays flat with the video's length. Files are written to a temporary
name and renamed.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from placement.cell.workcell import Workcell, assemble, default_path_radius
from placement.checks import choice, integer, keywords, real
from placement.errors import ArgumentError, RenderError, one_line
from placement.files import atomic_path
from placement.fitness.cycle_time import joint_accel_limits
from placement.fitness.problem import Problem
from placement.fitness.trajectory import (
    CellTrajectory,
    Placed,
    SplineTrajectory,
    ammvr_of,
    nodes_from_dicts,
)
from placement.geometry.pose import Pose
from placement.sim import gl
from placement.sim.arguments import check_q_start

TRACE_RGBA = (1.0, 0.45, 0.05, 1.0)
"""Colour of the TCP trace (orange)."""
MAX_TRACE_SEGMENTS = 240
FREE_CAMERA_ELEVATION = -20.0
"""Elevation of the default free camera [deg] (negative: looking down)."""
QUALITY = {
    # name: (multisamples or None for the model's, shadows, reflections)
    "draft": (0, False, False),
    "standard": (0, True, False),
    "high": (None, True, True),
}
"""Render presets. On Mesa's CPU rasterizer (640x480, 2 cores) a frame takes about 30 ms
with neither shadows nor multisampling (draft), 100 ms with shadows (standard) and 300 ms
or more with the model's multisampling and floor reflections too (high)."""


# ----------------------------------------------------------------------------- validation


def _size(name: str, value: Any, *, even: bool = False) -> int:
    """A frame size [px]: an integer >= 1 (>= 2 and even for H.264 with yuv420p)."""
    v = integer(name, value, minimum=2 if even else 1)
    if even and v % 2:
        raise ArgumentError(name, f"must be even for H.264 (yuv420p), got {v}", f"use {v + 1}")
    return v


def _check_camera(camera: Any) -> str | None:
    if camera is not None and (not isinstance(camera, str) or not camera):
        raise ArgumentError(
            "camera",
            f"must be a camera name of the cell or None, got {camera!r}",
            "give a camera of the workcell, or None for a free camera",
        )
    return camera


def _check_quality(quality: Any) -> str:
    return choice("quality", quality, QUALITY)


VIDEO_OPTIONS = (
    "width",
    "height",
    "fps",
    "camera",
    "duration",
    "captions",
    "quality",
    "crf",
    "progress",
)
"""The options of :func:`render_video` besides the scene, placements and file."""
POSTER_OPTIONS = ("width", "height", "camera", "captions", "at", "quality")
"""The options of :func:`render_poster` besides the scene, placements and file."""


def check_options(
    *, video: bool = True, function: str | None = None, **options: Any
) -> dict[str, Any]:
    """The render options, checked as :func:`render_video` (``video``) or
    :func:`render_poster` checks them, before any model is built: unknown names, wrong
    types, non-positive sizes and rates, odd video sizes, unknown presets. ``function``
    names the caller in the message of an unknown keyword.

    Returns:
        The options, normalized (ints, floats).

    Raises:
        ArgumentError: Naming the option and the fix.
    """
    function = function or ("render_video" if video else "render_poster")
    keywords(function, options, VIDEO_OPTIONS if video else POSTER_OPTIONS)
    out = dict(options)
    for name in ("width", "height"):
        if name in out:
            out[name] = _size(name, out[name], even=video)
    for name in ("fps", "crf"):
        if name in out:
            out[name] = real(name, out[name], above=0.0)
    if out.get("duration") is not None:
        out["duration"] = real("duration", out["duration"], above=0.0, fix="give seconds > 0")
    if "at" in out:
        out["at"] = real("at", out["at"], minimum=0.0, maximum=1.0, fix="give a fraction")
    if "camera" in out:
        out["camera"] = _check_camera(out["camera"])
    if "quality" in out:
        out["quality"] = _check_quality(out["quality"])
    if out.get("progress") is not None and not callable(out["progress"]):
        raise ArgumentError(
            "progress", "must be callable or None", "give a function of (done, total)"
        )
    captions = out.get("captions")
    if captions is not None and not (
        isinstance(captions, str)
        or (isinstance(captions, Sequence) and all(isinstance(c, str) for c in captions))
    ):
        raise ArgumentError(
            "captions", f"must be a string or strings, got {captions!r}", "give one per side"
        )
    return out


def check_output(argument: str, out_path: Any, suffix: str) -> Path:
    """The output file ``argument``, of type ``suffix`` (``.mp4``, ``.png``).

    Raises:
        ArgumentError: Not a file name, or not of that type.
    """
    if not isinstance(out_path, (str, os.PathLike)):
        raise ArgumentError(
            argument,
            f"must be a file name, got {type(out_path).__name__}",
            f"give NAME{suffix}",
        )
    out = Path(out_path)
    if out.suffix.lower() != suffix:
        raise ArgumentError(argument, f"{out} is not a {suffix} file", f"name it NAME{suffix}")
    return out


def _check_placements(scene: Problem, placements: Any) -> list[Any]:
    """The sides to render: Placed triples, or with several paths a list of one Placed per
    path for each side."""
    if scene.other_paths:
        if not isinstance(placements, Sequence) or not placements:
            raise ArgumentError(
                "placements",
                "give one list of per-path placements per side",
                "use placement.placed_paths(scene, ...)",
            )
        if isinstance(placements[0], Placed):
            placements = [placements]  # one side
        if not 1 <= len(placements) <= 2:
            raise ArgumentError(
                "placements", f"one or two sides, got {len(placements)}", "give one or two"
            )
        sides = []
        for i, side in enumerate(placements):
            if not isinstance(side, Sequence) or len(side) != len(scene.paths):
                raise ArgumentError(
                    f"placements[{i}]",
                    f"not one placement per path ({len(scene.paths)})",
                    "use placement.placed_paths(scene, ...)",
                )
            sides.append(
                [_check_placements(p, [pl])[0] for p, pl in zip(scene.paths, side, strict=True)]
            )
        return sides
    if isinstance(placements, Placed) or (
        isinstance(placements, tuple) and len(placements) == 3 and isinstance(placements[1], Pose)
    ):
        placements = [placements]
    if not isinstance(placements, Sequence) or not 1 <= len(placements) <= 2:
        raise ArgumentError(
            "placements",
            f"got {type(placements).__name__}"
            + (f" of length {len(placements)}" if isinstance(placements, Sequence) else ""),
            "give one or two (q_start, base, nodes) triples (placement.placed)",
        )
    out = []
    for i, p in enumerate(placements):
        if not isinstance(p, tuple) or len(p) != 3:
            raise ArgumentError(
                f"placements[{i}]", "not a (q_start, base, nodes) triple", "use placement.placed"
            )
        q, base, nodes = p
        q = check_q_start(scene, q, f"placements[{i}].q_start")
        if not isinstance(base, Pose):
            raise ArgumentError(
                f"placements[{i}].base",
                f"must be a placement.geometry.pose.Pose, got {type(base).__name__}",
                "give Pose(pos, rot)",
            )
        nodes = nodes_from_dicts(list(nodes), where=f"placements[{i}].nodes")
        if len(nodes) < 2:
            raise ArgumentError(
                f"placements[{i}].nodes",
                f"a trajectory needs >= 2 nodes, got {len(nodes)}",
                "evaluate the placement (evaluate_at) to get its nodes",
            )
        out.append(Placed(q, base, nodes))
    return out


def _check_captions(captions: Any, count: int) -> list[str] | None:
    if captions is None:
        return None
    if isinstance(captions, str):
        captions = [captions]
    if not isinstance(captions, Sequence) or len(captions) != count:
        raise ArgumentError(
            "captions", f"{captions!r} for {count} placements", f"give {count} strings"
        )
    if not all(isinstance(c, str) for c in captions):
        raise ArgumentError("captions", "every caption must be a string", "give strings")
    return list(captions)


# ------------------------------------------------------------------------------ rendering


def make_renderer(
    model: mujoco.MjModel, width: int, height: int, quality: str = "standard"
) -> mujoco.Renderer:
    """An offscreen renderer for ``model`` of ``width`` x ``height`` pixels.

    The model's offscreen buffer is enlarged to fit, and its multisampling set by
    ``quality`` (see :data:`QUALITY`).

    The OpenGL backend is :func:`placement.sim.gl.requested_backend`: ``MUJOCO_GL`` if set,
    else EGL on Linux (MuJoCo's default elsewhere), even if MuJoCo was imported first.

    Raises:
        RenderError: When no offscreen OpenGL context can be made (names the remedy).
    """
    samples = QUALITY[_check_quality(quality)][0]
    if samples is not None:
        model.vis.quality.offsamples = samples
    backend = gl.requested_backend()
    if backend is not None:
        gl.use_renderer_backend(backend)
    model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), width)
    model.vis.global_.offheight = max(int(model.vis.global_.offheight), height)
    try:
        return mujoco.Renderer(model, height=height, width=width, max_geom=20000)
    except Exception as exc:
        raise gl.context_error(backend, one_line(exc)) from None


@dataclass
class _Side:
    """One placement being rendered: its workcell, data, renderer and trajectory."""

    cell: Workcell
    data: mujoco.MjData
    renderer: mujoco.Renderer
    trajectory: SplineTrajectory | CellTrajectory
    caption: str
    ammvr: float


def _free_camera(
    sides: Sequence[_Side], scene: Problem, width: int, height: int
) -> mujoco.MjvCamera:
    """A free camera that frames the path and the robot over the whole trajectory.

    The camera looks at the centre of the bounding box of the path and of the robot's
    bodies over the trajectory, across the line from the base to the path (base on the
    right, or on the left when cell geometry blocks that view), from
    ``FREE_CAMERA_ELEVATION``, at the smallest distance that keeps every point in view.
    """
    pts = [scene.path.position(np.linspace(0.0, scene.path.length, 64))]
    corners = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).T.reshape(-1, 3)
    for side in sides:
        model, data = side.cell.model, mujoco.MjData(side.cell.model)
        robot_geoms = [
            g
            for g in range(model.ngeom)
            if model.geom_group[g] <= 2
            and (
                mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, model.geom_bodyid[g]) or ""
            ).startswith(side.cell.prefix)
        ]
        # A geom's bounding sphere, boxed: 8 corners of xpos +- rbound per geom.
        rbound = model.geom_rbound[robot_geoms][:, None, None]
        qs, _, _ = side.trajectory.at_time(np.linspace(0.0, side.trajectory.duration, 17))
        for q in qs:
            side.cell.set_q(data, q)
            pts.append((data.geom_xpos[robot_geoms][:, None, :] + rbound * corners).reshape(-1, 3))
    pts = np.vstack(pts)
    lookat = 0.5 * (pts.max(axis=0) + pts.min(axis=0))
    path_mid = scene.path.position(0.5 * scene.path.length)
    d = path_mid - np.mean([s.cell.base.pos for s in sides], axis=0)
    across = np.degrees(np.arctan2(-d[0], d[1])) if np.hypot(d[0], d[1]) > 1e-9 else 135.0
    fovy = np.radians(float(sides[0].cell.model.vis.global_.fovy))
    extent = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
    best: tuple[float, float, float] | None = None
    # Either side of the base-to-path line (base on the right first), from above; the
    # first view not blocked by the cell (a wall, say) wins.
    for az in (across, across + 180.0, across + 90.0, across - 90.0):
        dist = _framing_distance(pts, lookat, az, FREE_CAMERA_ELEVATION, fovy, width / height)
        dist = max(dist, 0.1 * extent, 0.05)
        if best is None:
            best = (az, FREE_CAMERA_ELEVATION, dist)
        if not _view_blocked(sides[0].cell, lookat, az, FREE_CAMERA_ELEVATION, dist):
            best = (az, FREE_CAMERA_ELEVATION, dist)
            break
    az, el, dist = best
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = lookat
    cam.distance = dist
    cam.azimuth = az
    cam.elevation = el
    return cam


def _camera_axes(az: float, el: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Forward, right and up unit vectors of a free camera at azimuth, elevation [deg]."""
    a, e = np.radians(az), np.radians(el)
    forward = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    return forward, right, np.cross(right, forward)


def _framing_distance(
    pts: np.ndarray, lookat: np.ndarray, az: float, el: float, fovy: float, aspect: float
) -> float:
    """The smallest camera distance [m] that keeps every point inside the view frustum."""
    forward, right, up = _camera_axes(az, el)
    ty = np.tan(fovy / 2.0)
    tx = ty * aspect
    rel = pts - lookat
    need = np.maximum(np.abs(rel @ right) / tx, np.abs(rel @ up) / ty) - rel @ forward
    return 1.08 * float(need.max())


def _view_blocked(cell: Workcell, lookat: np.ndarray, az: float, el: float, dist: float) -> bool:
    """True when cell geometry (not the robot, not the path) lies between camera and lookat."""
    model = cell.model
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    forward, _, _ = _camera_axes(az, el)
    start, direction = np.array(lookat, dtype=float), -forward
    own = {
        b
        for b in range(model.nbody)
        if (mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or "").startswith(cell.prefix)
        or mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) == cell.path_body
    }
    groups = np.array([1, 1, 1, 0, 0, 0], dtype=np.uint8)  # drawn groups only
    geomid = np.zeros(1, dtype=np.int32)
    travelled = 0.0
    for _ in range(64):
        hit = mujoco.mj_ray(model, data, start, direction, groups, 1, -1, geomid)
        if hit < 0 or travelled + hit >= dist:
            return False
        if int(model.geom_bodyid[geomid[0]]) not in own:
            return True
        step = hit + 1e-6
        start = start + step * direction
        travelled += step
    return False


MIN_FONT_PX = 12
"""The smallest caption font [px]: below it a space is as narrow as the gap between two
letters, and ``AMMVR 0.4338`` reads ``AMMVR0.4338``."""
ELLIPSIS = "\u2026"


def _font_file() -> str | None:
    """DejaVu Sans, the font matplotlib ships (found without importing matplotlib)."""
    import importlib.util

    spec = importlib.util.find_spec("matplotlib")
    if spec is None or spec.origin is None:
        return None
    path = Path(spec.origin).parent / "mpl-data" / "fonts" / "ttf" / "DejaVuSans.ttf"
    return str(path) if path.is_file() else None


def _font(height: int) -> Any:
    """The caption font for frames ``height`` px high: DejaVu Sans (a clear space and
    digits at small sizes), else Pillow's default, at least :data:`MIN_FONT_PX`."""
    from PIL import ImageFont

    size = max(MIN_FONT_PX, round(height / 24))
    file = _font_file()
    try:
        if file is not None:
            return ImageFont.truetype(file, size)
        return ImageFont.load_default(size=size)
    except (TypeError, OSError):  # Pillow < 10.1 or no FreeType: the fixed bitmap font
        return ImageFont.load_default()


def _shorten(text: str, font: Any, width: float) -> str:
    """``text`` cut in the middle (an ellipsis there) until it is ``width`` px wide."""
    from PIL import Image, ImageDraw

    draw = ImageDraw.Draw(Image.new("L", (1, 1)))
    if draw.textlength(text, font=font) <= width:
        return text
    head, tail = len(text) // 2, len(text) - len(text) // 2
    while head + tail > 1:
        if head >= tail:
            head -= 1
        else:
            tail -= 1
        cut = text[:head] + ELLIPSIS + text[len(text) - tail :]
        if draw.textlength(cut, font=font) <= width:
            return cut
    return text[:1] + ELLIPSIS


def fit_caption(text: str, font: Any, width: float) -> list[str]:
    """The lines of a caption within ``width`` px: as it is when it fits; else broken
    after its label (``NAME: AMMVR 0.4338`` -> ``NAME:``, ``AMMVR 0.4338``); a line still
    too wide is cut in the middle (an ellipsis there), by the font's text extent."""
    from PIL import Image, ImageDraw

    draw = ImageDraw.Draw(Image.new("L", (1, 1)))
    if not text or draw.textlength(text, font=font) <= width:
        return [text] if text else []
    head, sep, tail = text.rpartition(": ")
    parts = [head + ":", tail] if sep else [text]
    return [_shorten(p, font, width) for p in parts]


def _annotate(image: np.ndarray, lines: Sequence[str], footer: str, font: Any) -> np.ndarray:
    """Draws caption lines at the top left and a footer at the bottom left (Pillow); a
    caption too wide for the pane is wrapped or shortened (:func:`fit_caption`)."""
    from PIL import Image, ImageDraw

    img = Image.fromarray(image).convert("RGBA")
    overlay = Image.new("RGBA", img.size, (0, 0, 0, 0))
    draw = ImageDraw.Draw(overlay)
    pad = max(2, img.height // 120)
    y = pad
    room = img.width - 3 * pad  # the text's box reaches pad beyond the text on the right
    fitted = [part for t in lines if t for part in fit_caption(t, font, room)]
    for text in fitted:
        box = draw.textbbox((pad, y), text, font=font)
        draw.rectangle(
            (box[0] - pad, box[1] - pad, box[2] + pad, box[3] + pad), fill=(0, 0, 0, 150)
        )
        draw.text((pad, y), text, font=font, fill=(255, 255, 255, 255))
        y = box[3] + 2 * pad
    if footer:
        box = draw.textbbox((0, 0), footer, font=font)
        fy = img.height - (box[3] - box[1]) - 3 * pad
        box = draw.textbbox((pad, fy), footer, font=font)
        draw.rectangle(
            (box[0] - pad, box[1] - pad, box[2] + pad, box[3] + pad), fill=(0, 0, 0, 150)
        )
        draw.text((pad, fy), footer, font=font, fill=(230, 230, 230, 255))
    return np.asarray(Image.alpha_composite(img, overlay).convert("RGB"))


class _Stage:
    """The panes of one render: one side per placement, a shared camera and timeline."""

    def __init__(
        self,
        scene: Problem,
        placements: list[Any],
        width: int,
        height: int,
        camera: str | None,
        captions: list[str] | None,
        quality: str = "standard",
        path_samples: int = 200,
    ):
        self.scene = scene
        self.quality = QUALITY[quality]
        self.width, self.height = width, height
        n = len(placements)
        self.pane_widths = [width // n] * n
        self.pane_widths[-1] = width - sum(self.pane_widths[:-1])
        bases = [(p[0] if isinstance(p, list) else p).base for p in placements]
        radius = default_path_radius(scene, bases)
        self.sides: list[_Side] = []
        for i, side in enumerate(placements):
            # Several paths: the side is one placement per path, played in order.
            multi = isinstance(side, list)
            p = side[0] if multi else side
            cell = assemble(
                scene, p.base, nodes=p.nodes, path_samples=path_samples, path_radius=radius
            )
            if camera is not None and camera not in cell.cameras:
                where = cell.cell_file or "the default world"
                raise RenderError(
                    f"camera: no such camera {camera!r} in {where}; "
                    f"fix: use one of {cell.cameras}, or None for a free camera"
                )
            if multi:
                traj = CellTrajectory(scene.paths, side, joint_accel_limits(scene.robot))
                ammvr = min(ammvr_of(x.nodes) for x in side)
            else:
                traj = SplineTrajectory(p.nodes, scene.path.length, scene.speed_law)
                ammvr = ammvr_of(p.nodes)
            if captions is not None:
                caption = captions[i]
            else:
                label = ("before: ", "after: ")[i] if n == 2 else ""
                caption = f"{label}AMMVR {ammvr:.4f}"
            renderer = make_renderer(cell.model, self.pane_widths[i], height, quality)
            self.sides.append(
                _Side(cell, cell.make_data(p.q_start), renderer, traj, caption, ammvr)
            )
        self.radius = radius
        self.camera: str | mujoco.MjvCamera = (
            camera
            if camera is not None
            else _free_camera(self.sides, scene, self.pane_widths[0], height)
        )
        self.option = mujoco.MjvOption()
        self.font = _font(height)
        self.duration = max(s.trajectory.duration for s in self.sides)
        self.traces = {id(s): self._trace_samples(s) for s in self.sides}

    def close(self) -> None:
        for side in self.sides:
            side.renderer.close()

    @staticmethod
    def _trace_samples(side: _Side) -> tuple[np.ndarray, np.ndarray]:
        """TCP positions [m] at MAX_TRACE_SEGMENTS + 1 times [s] over the trajectory."""
        t = np.linspace(0.0, side.trajectory.duration, MAX_TRACE_SEGMENTS + 1)
        q, _, _ = side.trajectory.at_time(t)
        data = mujoco.MjData(side.cell.model)
        pts = np.empty((len(q), 3))
        for k, qk in enumerate(q):
            side.cell.set_q(data, qk)
            pts[k] = data.site_xpos[side.cell.site_id]
        return t, pts

    def frame(self, t: float) -> np.ndarray:
        """The frame at trajectory time t [s]: panes side by side, captions drawn."""
        panes = []
        for side in self.sides:
            t_side = min(t, side.trajectory.duration)
            q, _, _ = side.trajectory.at_time(np.array([t_side]))
            side.cell.set_q(side.data, q[0])
            r = side.renderer
            r.update_scene(side.data, camera=self.camera, scene_option=self.option)
            _, shadows, reflections = self.quality
            r.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = shadows
            r.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = reflections
            tt, pts = self.traces[id(side)]
            now = side.data.site_xpos[side.cell.site_id][None]
            self._add_trace(r.scene, np.vstack([pts[tt < t_side], now]))
            image = r.render()
            traj = side.trajectory
            if isinstance(traj, CellTrajectory):
                footer = f"t = {t_side:5.2f} s   {traj.where(t_side)}"
            else:
                s_now = float(traj.speed_law.arc_length(np.array([t_side]), traj.length)[0])
                footer = f"t = {t_side:5.2f} s   s = {s_now:.3f} m"
            panes.append(_annotate(image, [side.caption], footer, self.font))
        out = np.concatenate(panes, axis=1)
        if len(panes) == 2:
            x = self.pane_widths[0]
            out[:, max(x - 1, 0) : x + 1] = 255
        return out

    def _add_trace(self, scn: mujoco.MjvScene, pts: np.ndarray) -> None:
        width = 1.6 * self.radius
        eye = np.eye(3).flatten()
        for a, b in itertools.pairwise(pts):
            if scn.ngeom >= scn.maxgeom:
                break
            if np.linalg.norm(b - a) < 1e-9:
                continue
            g = scn.geoms[scn.ngeom]
            mujoco.mjv_initGeom(
                g,
                mujoco.mjtGeom.mjGEOM_CAPSULE,
                np.zeros(3),
                np.zeros(3),
                eye,
                np.array(TRACE_RGBA, dtype=np.float32),
            )
            mujoco.mjv_connector(g, mujoco.mjtGeom.mjGEOM_CAPSULE, width, a, b)
            g.category = mujoco.mjtCatBit.mjCAT_DECOR
            scn.ngeom += 1


def _times(duration_video: float, fps: float, duration_traj: float) -> np.ndarray:
    count = max(2, round(duration_video * fps))
    return np.linspace(0.0, duration_traj, count)


def iter_frames(
    scene: Problem,
    placements: Sequence[Placed] | Placed,
    *,
    width: int = 640,
    height: int = 480,
    fps: float = 30.0,
    camera: str | None = None,
    duration: float | None = None,
    captions: Sequence[str] | None = None,
    quality: str = "standard",
    progress: Callable[[int, int], None] | None = None,
) -> Iterator[np.ndarray]:
    """The frames of :func:`render_video` as (height, width, 3) uint8 arrays, one at a time.

    Args: as :func:`render_video`.
    """
    o = check_options(
        video=False, width=width, height=height, camera=camera, captions=captions
    ) | check_options(fps=fps, duration=duration, quality=quality)
    width, height, fps, camera, duration = (
        o[k] for k in ("width", "height", "fps", "camera", "duration")
    )
    placed = _check_placements(scene, placements)
    caps = _check_captions(captions, len(placed))
    stage = _Stage(scene, placed, width, height, camera, caps, quality)
    try:
        times = _times(duration or stage.duration, fps, stage.duration)
        for k, t in enumerate(times):
            yield stage.frame(float(t))
            if progress is not None:  # the consumer has taken frame k
                progress(k + 1, len(times))
    finally:
        stage.close()


def render_video(
    scene: Problem,
    placements: Sequence[Placed] | Placed,
    out_path: str | Path,
    *,
    width: int = 640,
    height: int = 480,
    fps: float = 30.0,
    camera: str | None = None,
    duration: float | None = None,
    captions: Sequence[str] | None = None,
    quality: str = "standard",
    crf: float = 20.0,
    progress: Callable[[int, int], None] | None = None,
) -> Path:
    """Renders the trajectory of one placement, or two side by side, to an H.264 MP4.

    Args:
        scene: The scene (robot, path, speed law, workcell).
        placements: One or two ``(q_start, base, nodes)`` triples (:class:`Placed`); with
            two, each gets half the frame width, left and right.
        out_path: The ``.mp4`` file (written atomically).
        width: Frame width [px] (even: H.264 with yuv420p).
        height: Frame height [px] (even).
        fps: Frames per second [1/s].
        camera: A named camera of the workcell, or None for a free camera that frames
            the path and the robot.
        duration: Length of the video [s]; the whole trajectory is time-scaled into it.
            Default: the trajectory's own duration (real time). The video has
            ``max(2, round(duration * fps))`` frames.
        captions: One caption per placement, drawn at the top left of its pane; default
            ``AMMVR <value>`` (``before:`` / ``after:`` with two).
        quality: Render preset, ``draft`` | ``standard`` | ``high`` (:data:`QUALITY`).
        crf: H.264 constant rate factor (lower: better quality, bigger file).
        progress: Called as ``progress(done, total)`` after each frame is written.

    Returns:
        The written file.

    Raises:
        ArgumentError: A bad option, named, before any rendering.
        RenderError: No offscreen OpenGL, or an unknown camera (one line with the fix).
    """
    o = check_options(
        width=width,
        height=height,
        fps=fps,
        camera=camera,
        duration=duration,
        captions=captions,
        quality=quality,
        crf=crf,
    )
    width, height, fps, crf = o["width"], o["height"], o["fps"], o["crf"]
    out = check_output("out_path", out_path, ".mp4")
    frames = iter_frames(
        scene,
        placements,
        width=width,
        height=height,
        fps=fps,
        camera=camera,
        duration=duration,
        captions=captions,
        quality=quality,
        progress=progress,
    )
    first = next(frames)  # validates and builds everything before ffmpeg starts
    import imageio_ffmpeg
    import mediapy

    mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())
    with (
        atomic_path(out, suffix=".mp4") as tmp,
        mediapy.VideoWriter(tmp, shape=(height, width), fps=fps, codec="h264", crf=crf) as w,
    ):
        w.add_image(first)
        for image in frames:
            w.add_image(image)
        w.close()
    return out


def render_poster(
    scene: Problem,
    placements: Sequence[Placed] | Placed,
    out_path: str | Path,
    *,
    width: int = 640,
    height: int = 480,
    camera: str | None = None,
    captions: Sequence[str] | None = None,
    at: float = 0.5,
    quality: str = "high",
) -> Path:
    """Renders one PNG frame: the robot at mid-trajectory, the full path and the nodes.

    Args:
        scene: The scene.
        placements: One or two ``(q_start, base, nodes)`` triples, as for
            :func:`render_video`.
        out_path: The ``.png`` file (written atomically).
        width: Image width [px].
        height: Image height [px].
        camera: A named camera of the workcell, or None for the framing free camera.
        captions: One caption per placement (default ``AMMVR <value>``).
        at: Fraction of the trajectory's duration at which the robot is shown, in [0, 1].
        quality: Render preset (default ``high``: one frame is cheap).

    Returns:
        The written file.

    Raises:
        ArgumentError: A bad option, named, before any rendering.
        RenderError: No offscreen OpenGL, or an unknown camera (one line with the fix).
    """
    return render_stills(
        scene,
        placements,
        [(at, out_path)],
        width=width,
        height=height,
        camera=camera,
        captions=captions,
        quality=quality,
    )[0]


def render_stills(
    scene: Problem,
    placements: Sequence[Placed] | Placed,
    stills: Sequence[tuple[float, str | Path]],
    *,
    width: int = 640,
    height: int = 480,
    camera: str | None = None,
    captions: Sequence[str] | None = None,
    quality: str = "high",
) -> list[Path]:
    """:func:`render_poster` at several fractions of the trajectory, from one assembled
    stage (the cell is assembled and the renderers made once).

    Args:
        stills: (fraction of the duration in [0, 1], ``.png`` file) per still.
        (the others): As for :func:`render_poster`.

    Returns:
        The written files, in order.

    Raises:
        ArgumentError: A bad option or fraction, named, before any rendering.
        RenderError: No offscreen OpenGL, or an unknown camera (one line with the fix).
    """
    checked = []
    for at, out_path in stills:
        o = check_options(
            video=False,
            width=width,
            height=height,
            camera=camera,
            captions=captions,
            at=at,
            quality=quality,
        )
        checked.append((o["at"], check_output("out_path", out_path, ".png")))
    width, height, camera, quality = (o[k] for k in ("width", "height", "camera", "quality"))
    placed = _check_placements(scene, placements)
    caps = _check_captions(captions, len(placed))
    stage = _Stage(scene, placed, width, height, camera, caps, quality)
    import mediapy

    written = []
    try:
        for at, out in checked:
            image = stage.frame(float(at) * stage.duration)
            with atomic_path(out, suffix=".png") as tmp:
                mediapy.write_image(tmp, image)  # the mode atomic_path gave tmp is kept
            written.append(out)
    finally:
        stage.close()
    return written
