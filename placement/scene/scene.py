"""Scene files: the robot, the path, the speed law, tolerances, weights, a placement.

A scene is a YAML file (keys below; lengths in m, angles in rad unless a key ends in
``_mm`` or ``_deg``, which the loader converts here and nowhere else)::

    name: paper_puma560                     # optional, default: the file stem
    robot:
      model: ../models/puma560_paper/puma560.xml   # relative to the scene file
      site: tcp                             # TCP site (default tcp)
      base_body: base                       # body whose pose is the base (default base)
      ik: analytic                          # analytic (a closed-form family) | newton (any arm)
      tcp: {link: tool0, pos: [0, 0, 0.1]}  # a TCP site on a link (URDF, or no tcp site)
      packages: {xarm_description: ../ros/xarm_description}  # package:// folders (URDF)
      locked_joints: {joint7: 0.0}          # extra joints fixed [rad] (docs/inputs.md)
    path: {curve: {...}, orientation: {...}}    # see placement.scene.path_section
    speed: {type: constant, duration: 5.0}      # see placement.scene.speed_section
    tolerance: {position_mm: 1.0, orientation_deg: 0.1}
    mvr: {wx: [1, 1, 1, 1, 1, 1], wq: [1, 1, 1, 1, 1, 1]}   # diagonal W_x, W_q
    checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9,
             march_samples: 16,
             mvr_tolerance: 0.01,               # split where the MVR dips (default off)
             ammvr_check_points: true,          # AMMVR over the check points too
             spline_limits: true,               # limits between the nodes, torques too
             torque_margin: 0.995,              # defaults: ApproximationOptions
             joint_margin_deg: 0}               # off the limits: placement.scene.joint_margin
    base:                                   # the placement under study (optional)
      q_start_deg: [...]                    # start configuration q_s (free base, Fig. 2)
      pos: [x, y, z]                        # and/or a base pose; with a pose and no q_s,
      quat: [w, x, y, z]                    # q_s is IK at X_d(0) on `branch` (or the best)
      branch: right-up-noflip
      axis_offset: 0.65                     # rotation about a free tool axis [rad] (per path)
    optimizer: {...}                        # read by `placement optimize`
    workcell: {model: ../models/cells/x.xml, frame: robot_mount}
    collisions: {enabled: true, samples_per_segment: 8, margin: 0.0}

Collisions are checked by default, with or without a ``workcell:``: the robot against
itself and its tool, the floor it stands on, and the cell's collision geometry; the keys
left out take the defaults of :class:`~placement.fitness.problem.CollisionOptions`.
``collisions: {enabled: false}`` makes the fitness collision-blind, as in the paper
(:attr:`~placement.fitness.problem.Problem.collisions_disabled` then holds when the cell
has collision geometry, worth a warning); ``placement validate`` checks contacts anyway.

The file is read by :func:`placement.scene.yaml_file.read_yaml`: YAML with the numbers and
booleans of YAML 1.2 (``1e-3`` is a number; ``yes`` is text, write ``true``), and no key
given twice. Errors are :class:`SceneError` with one line naming the file, the dotted field
(or the line) and the fix.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from placement.errors import RobotModelError, SceneError, one_line
from placement.fitness.approximation import ApproximationOptions, Tolerance
from placement.fitness.mvr import MvrWeights
from placement.fitness.problem import IK_SOLVERS, CollisionOptions, Placement, Problem
from placement.path.path import ToolPath
from placement.path.speed_law import SpeedLaw
from placement.robot.ik import FAMILY_NUMERICS, analytic_ik, ik_family
from placement.robot.model import Robot
from placement.robot.urdf import ModelOptions, ToolFrame
from placement.scene.cell_section import workcell_from_dict
from placement.scene.fields import ANGLE, LENGTH, Fields, show, spellings
from placement.scene.joint_margin import narrowed
from placement.scene.optimizer_section import optimizer_from_dict
from placement.scene.path_section import axis_offsets, path_from_dict
from placement.scene.speed_section import check_timing, speed_law_from_dict
from placement.scene.yaml_file import read_yaml
from placement.search.optimize import OptimizerConfig

TOP_KEYS = {
    "name",
    "robot",
    "path",
    "paths",
    "speed",
    "tolerance",
    "mvr",
    "checks",
    "base",
    "optimizer",
    "history",
    "workcell",
    "collisions",
}


@dataclass(frozen=True)
class Scene(Problem):
    """A loaded, validated scene file: the :class:`~placement.fitness.problem.Problem` it
    describes, plus the sections only the tool's commands read.

    Attributes:
        optimizer: The search settings of the ``optimizer:`` section (defaults where the
            section is silent).
        raw: The parsed YAML (the write-back edits the file's text, not this).
        full_robot: The robot with its true joint ranges; ``robot`` is it narrowed by
            ``checks.joint_margin_deg`` (:mod:`placement.scene.joint_margin`).
    """

    optimizer: OptimizerConfig = field(default_factory=OptimizerConfig)
    raw: dict[str, Any] = field(default_factory=dict, repr=False)
    full_robot: Robot | None = field(default=None, repr=False)


def _fields(file: Path, prefix: str, data: Any, allowed: set[str] | None) -> Fields:
    return Fields(file, prefix, data, allowed, error=SceneError)


def _collisions(file: Path, data: Any) -> CollisionOptions:
    """The ``collisions:`` section; every key left out (or the whole section) takes the
    default of :class:`~placement.fitness.problem.CollisionOptions` (checked)."""
    default = CollisionOptions()
    if data is None:
        return default
    keys = {"enabled", "samples_per_segment", "margin", "margin_mm"}
    kf = _fields(file, "collisions", data, keys)
    return CollisionOptions(
        enabled=kf.boolean("enabled", default.enabled),
        samples_per_segment=kf.integer(
            "samples_per_segment", default.samples_per_segment, maximum=1000
        ),
        margin=kf.number("margin", default.margin, minimum=0.0, scale={"_mm": 1e-3}),
    )


@dataclass(frozen=True)
class _PathEntry:
    """One path of the scene as read: its name, curve and orientation, speed law and
    tolerance (the scene's ``speed:`` and ``tolerance:`` unless the entry gives its own)."""

    name: str
    path: ToolPath
    speed_law: SpeedLaw
    tolerance: Tolerance


def _tolerance(file: Path, where: str, data: Any) -> Tolerance:
    tf = _fields(file, where, data, {"position", "position_mm", "orientation", "orientation_deg"})
    pos_tol = tf.number("position", positive=True, scale={"_mm": 1e-3})
    ori_tol = tf.number("orientation", positive=True, scale={"_deg": np.pi / 180.0})
    if pos_tol is None or ori_tol is None:
        tf.fail(
            "position" if pos_tol is None else "orientation",
            "missing",
            "give position_mm and orientation_deg",
        )
    return Tolerance(pos_tol, ori_tol)


def _path_entries(file: Path, raw: dict[str, Any], top: Fields) -> list[_PathEntry]:
    """The scene's paths: ``path:`` (one) or ``paths:`` (a list; one base serves them all)."""
    if "paths" in raw:
        items = top.sequence(
            "paths", what="paths", example="[{name: seam_1, curve: ..., orientation: ...}]"
        )
        wheres = [f"paths[{i}]" for i in range(len(items))]
    else:
        items, wheres = [raw["path"]], ["path"]
    out: list[_PathEntry] = []
    for i, (item, where) in enumerate(zip(items, wheres, strict=True)):
        if not isinstance(item, dict):
            top.fail(where, f"must be a mapping, got {item!r}", "give curve: and orientation:")
        own = {k: item[k] for k in ("name", "speed", "tolerance") if k in item and where != "path"}
        core = {k: v for k, v in item.items() if k not in own}
        for key in ("speed", "tolerance"):
            # A pose file's speed column may stand for the speed: section (checked below).
            if key not in own and key not in raw and not (key == "speed" and "poses" in core):
                alt = "" if where == "path" else f", or give {where}.{key}"
                top.fail(key, "missing", f"add a '{key}:' section{alt}")
        speed_where = f"{where}.speed" if "speed" in own else "speed"
        speed_data = own.get("speed", raw.get("speed"))
        try:
            speed_law = None if speed_data is None else speed_law_from_dict(speed_data, speed_where)
        except (ValueError, TypeError, KeyError) as exc:
            raise SceneError(f"{file}: {one_line(exc)}") from None
        try:
            path = path_from_dict(core, where=where, speed_law=speed_law, folder=file.parent)
        except (ValueError, TypeError, KeyError) as exc:
            raise SceneError(f"{file}: {one_line(exc)}") from None
        if speed_law is None:
            if path.speed_law is None:
                top.fail(
                    "speed",
                    "missing",
                    f"add a 'speed:' section, or a speed column to {where}.poses.file",
                )
            speed_law, speed_data = path.speed_law, {}
        check_timing(_fields(file, speed_where, speed_data, None), path.speed_law, path.length)
        if "tolerance" in own:
            tolerance = _tolerance(file, f"{where}.tolerance", own["tolerance"])
        else:
            tolerance = _tolerance(file, "tolerance", raw["tolerance"])
        name = str(own.get("name", f"path{i + 1}"))
        if any(e.name == name for e in out):
            top.fail(f"{where}.name", f"{name!r} names two paths", "give each path its own name")
        out.append(_PathEntry(name, path, speed_law, tolerance))
    return out


BASE_POS = (("", 1.0, "m"), ("_mm", 1e-3, "mm"), ("_m", 1.0, "m"))
"""Spellings of ``base.pos``: [m], [mm], or ``pos_m`` [m] given on purpose (no distance
check)."""
REACH_FACTOR = 100.0
"""A base farther than this many reaches from the path start is taken for millimetres."""


def _reach(robot: Robot) -> float:
    """An upper bound of the robot's reach [m]: the lengths of the body offsets from the
    base body to the TCP site, summed."""
    m = robot.model
    total = float(np.linalg.norm(m.site_pos[robot.site_id]))
    body = int(m.site_bodyid[robot.site_id])
    while body not in (robot.base_id, 0):
        total += float(np.linalg.norm(m.body_pos[body]))
        body = int(m.body_parentid[body])
    return total


def _check_base_distance(bf: Fields, pos: np.ndarray | None, robot: Robot, path: Any) -> None:
    """Refuses a plain ``base.pos`` [m] more than :data:`REACH_FACTOR` reaches from the
    path start (a position in mm); ``pos_mm`` and ``pos_m`` are taken as written."""
    if pos is None or "pos" not in bf.data:
        return
    reach = _reach(robot)
    far = float(np.linalg.norm(pos - path.position(0.0)))
    if reach > 0 and far > REACH_FACTOR * reach:
        written = show(bf.data["pos"])
        bf.fail(
            "pos",
            f"{far:.3g} m from the path start, over {REACH_FACTOR:g} x the robot's reach "
            f"({reach:.2g} m): likely millimetres",
            f"use pos_mm: {written} for millimetres, or pos_m: {written} if you mean metres",
        )


def _model_options(rf: Fields, file: Path) -> ModelOptions | None:
    """``robot.packages`` (ROS package folders, relative to the scene) and
    ``robot.locked_joints`` (joint values [rad]), see :mod:`placement.robot.urdf`."""
    packages, locked = {}, {}
    if "packages" in rf.data:
        pf = rf.sub("packages", example="{xarm_description: ../ros/xarm_description}")
        for name, folder in pf.data.items():
            if not isinstance(folder, str) or not folder:
                pf.fail(str(name), f"{folder!r} is not a folder name", "give the package folder")
            packages[str(name)] = (file.parent / folder).resolve()
    if "locked_joints" in rf.data:
        lf = rf.sub("locked_joints", example="{joint7: 0.0}")
        for name in lf.data:
            locked[str(name)] = lf.number(str(name), required=True)
    return ModelOptions.of(packages, locked) if packages or locked else None


def load_scene(path: str | Path) -> Scene:
    """Loads and validates a scene file.

    Args:
        path: The YAML file.

    Raises:
        SceneError: One line naming the file, the field and the fix.
    """
    file = Path(path)
    if file.is_symlink():  # the target is the scene: written through, paths from its folder
        file = Path(os.path.realpath(file))
    return scene_from_dict(read_yaml(file), file)


def scene_from_dict(raw: Any, file: Path) -> Scene:
    """Builds a scene from its parsed YAML; ``file`` anchors relative paths and errors."""
    if raw is None:
        raise SceneError(
            f"{file}: the file is empty; fix: write the robot:, path:, speed: and tolerance: "
            "sections (see placement/scene/scene.py)"
        )
    top = _fields(file, "", raw, TOP_KEYS)
    if "path" in raw and "paths" in raw:
        top.fail("paths", "given together with 'path'", "keep one: path (one) or paths (a list)")
    for key in ("robot", "path"):
        if key not in raw and not (key == "path" and "paths" in raw):
            top.fail(key, "missing", f"add a '{key}:' section (see placement/scene/scene.py)")

    rf = _fields(
        file,
        "robot",
        raw["robot"],
        {"model", "site", "base_body", "ik", "tcp", "packages", "locked_joints"},
    )
    if "model" not in rf.data:
        rf.fail("model", "missing", "give the robot's MJCF or URDF file, relative to the scene")
    model_path = (file.parent / str(rf.data["model"])).resolve()
    if not model_path.is_file():
        rf.fail("model", f"file {model_path} not found", "give the path relative to the scene")
    tool = None
    if "tcp" in rf.data:
        tf = rf.sub(
            "tcp", {"link", "pos", "quat", "site"}, example="{link: tool0, pos: [0, 0, 0.1]}"
        )
        if "link" not in tf.data:
            tf.fail("link", "missing", "name the link (body) the tool is mounted on")
        quat = tf.array("quat", (4,), required=False)
        if quat is not None and abs(np.linalg.norm(quat) - 1.0) > 1e-6:
            tf.fail(
                "quat", f"not a unit quaternion (norm {np.linalg.norm(quat):.6g})", "normalize it"
            )
        pos = tf.array("pos", (3,), units=LENGTH, required=False)
        tool = ToolFrame(
            str(tf.data["link"]),
            pos=np.zeros(3) if pos is None else pos,
            quat=np.array([1.0, 0.0, 0.0, 0.0]) if quat is None else quat,
            site=str(tf.data.get("site", "tcp")),
        )
        if "site" in rf.data and str(rf.data["site"]) != tool.site:
            rf.fail(
                "site", "differs from robot.tcp.site", "drop robot.site (robot.tcp names the site)"
            )
    options = _model_options(rf, file)
    try:
        robot = Robot.load(
            model_path,
            site=str(rf.data.get("site", "tcp")),
            base_body=str(rf.data["base_body"]) if "base_body" in rf.data else None,
            tool=tool,
            options=options,
        )
    except RobotModelError as exc:
        problem, _, fix = str(exc).partition("; fix: ")  # the loader's own fix, when it has one
        rf.fail(
            "model",
            problem,
            fix or "fix the model or the robot.site / robot.base_body / robot.tcp keys",
        )
    ik = str(rf.data.get("ik", "analytic" if ik_family(robot) is not None else "newton"))
    if ik not in IK_SOLVERS:
        rf.fail("ik", f"unknown solver {ik!r}", f"use one of {list(IK_SOLVERS)}")
    branches: tuple[str, ...] = ()
    if ik == "analytic":
        if ik_family(robot) is None:
            rf.fail(
                "ik",
                "analytic IK needs a closed-form family declared in the model (custom numeric "
                f"{' / '.join(repr(k) for k in FAMILY_NUMERICS)})",
                "use ik: newton",
            )
        try:
            branches = analytic_ik(robot).branches
        except RobotModelError as exc:
            rf.fail("ik", str(exc), "fix the model's IK numerics or use ik: newton")
    if robot.n != 6:
        extra = ", ".join(f"{nm}: 0.0" for nm in robot.joint_names[6:])
        rf.fail(
            "model",
            f"the arm has {robot.n} joints",
            "use a non-redundant 6-joint arm"
            + (f", or fix the extra ones with robot.locked_joints: {{{extra}}}" if extra else ""),
        )

    entries = _path_entries(file, raw, top)
    first = entries[0]
    speed_law, path, tolerance = first.speed_law, first.path, first.tolerance

    weights = MvrWeights.identity(robot.n)
    if "mvr" in raw:
        mf = _fields(file, "mvr", raw["mvr"], {"wx", "wq"})
        weights = MvrWeights(
            mf.vector("wx", 6, positive=True) if "wx" in mf.data else weights.wx,
            mf.vector("wq", robot.n, positive=True) if "wq" in mf.data else weights.wq,
        )

    cf = _fields(
        file,
        "checks",
        raw.get("checks", {}) or {},
        {
            "sigma_min",
            "max_nodes",
            "deviation_checks",
            "deviation_margin",
            "march_samples",
            "mvr_tolerance",
            "ammvr_check_points",
            "spline_limits",
            "torque_margin",
            "joint_margin",
            "joint_margin_deg",
        },
    )
    full_robot = robot
    margin = cf.number("joint_margin", 0.0, minimum=0.0, units=ANGLE)
    try:
        robot = narrowed(robot, margin)
    except RobotModelError as exc:
        raise SceneError(f"{file}: {exc}") from None
    d = ApproximationOptions(tolerance=tolerance)  # the defaults, defined there only
    mvr_tol = d.mvr_tolerance
    if cf.data.get("mvr_tolerance") is False:
        mvr_tol = None  # the paper's rule: split on deviations only
    else:
        mvr_tol = cf.number("mvr_tolerance", mvr_tol, positive=True)
    options = ApproximationOptions(
        tolerance=tolerance,
        sigma_min=cf.number("sigma_min", d.sigma_min, positive=True),
        max_nodes=cf.integer("max_nodes", d.max_nodes, maximum=100_000),
        deviation_checks=cf.integer("deviation_checks", d.deviation_checks, maximum=1000),
        deviation_margin=cf.number("deviation_margin", d.deviation_margin, positive=True),
        march_samples=cf.integer("march_samples", d.march_samples),
        mvr_tolerance=mvr_tol,
        ammvr_check_points=cf.boolean("ammvr_check_points", d.ammvr_check_points),
        spline_limits=cf.boolean("spline_limits", d.spline_limits),
        torque_margin=cf.number("torque_margin", d.torque_margin, positive=True),
    )
    if not 0.0 < options.torque_margin <= 1.0:
        cf.fail(
            "torque_margin",
            f"must be in (0, 1], got {options.torque_margin:g}",
            "use e.g. 0.98: the share of the torque limits the evaluated points must meet",
        )
    if not 0.0 < options.deviation_margin <= 1.0:
        cf.fail(
            "deviation_margin",
            f"must be in (0, 1], got {options.deviation_margin:g}",
            "use e.g. 0.9: the share of the tolerance the check points must meet",
        )
    if options.march_samples > 10_000:
        cf.fail(
            "march_samples",
            f"{options.march_samples} is far more than needed",
            "use e.g. 16 (at most 10000)",
        )

    placement = Placement()
    path_branches: tuple[str | None, ...] = (None,) * (len(entries) - 1)
    if raw.get("base") is not None:
        bf = _fields(
            file,
            "base",
            raw["base"],
            {
                "q_start",
                "q_start_deg",
                *spellings("pos", BASE_POS),
                "quat",
                "branch",
                "path_branches",
                "axis_offset",
                "axis_offset_deg",
                "ammvr",
                "date",
                "method",
                "seed",
            },
        )
        q_start = bf.angles("q_start", robot.n)
        turned = axis_offsets(bf, [e.path for e in entries])  # free tool axes' rotations
        entries = [dataclasses.replace(e, path=p) for e, p in zip(entries, turned, strict=True)]
        first, path = entries[0], entries[0].path
        pos = bf.array("pos", (3,), units=BASE_POS, required=False)
        _check_base_distance(bf, pos, robot, first.path)
        quat = bf.vector("quat", 4) if "quat" in bf.data else None
        if (pos is None) != (quat is None):
            bf.fail("quat" if quat is None else "pos", "missing", "give both pos and quat")
        if quat is not None:
            if abs(np.linalg.norm(quat) - 1.0) > 1e-6:
                bf.fail(
                    "quat",
                    f"not a unit quaternion (norm {np.linalg.norm(quat):.6g})",
                    "normalize it (w, x, y, z)",
                )
            quat = quat / np.linalg.norm(quat)
        branch = bf.data.get("branch")
        if branch is not None and branch not in branches:
            fix = f"use one of {list(branches)}" if branches else "remove it (ik: newton)"
            bf.fail("branch", f"unknown branch {branch!r}", fix)
        if q_start is None and pos is None:
            bf.fail("q_start_deg", "missing", "give q_start_deg or pos and quat")
        placement = Placement(q_start, pos, quat, branch)
        given = bf.data.get("path_branches")
        if given is not None:
            if not isinstance(given, list) or len(given) != len(entries) - 1:
                bf.fail(
                    "path_branches",
                    f"must list the branches of paths 2..{len(entries)}, got {given!r}",
                    f"give {len(entries) - 1} branch names (or null), or drop it",
                )
            for k, b in enumerate(given):
                if b is not None and b not in branches:
                    bf.fail(
                        f"path_branches[{k}]",
                        f"unknown branch {b!r}",
                        f"use one of {list(branches)}",
                    )
            path_branches = tuple(given)

    if raw.get("history") is not None and not isinstance(raw["history"], list):
        top.fail(
            "history",
            "must be a list of earlier base: sections",
            "leave it to `placement optimize`, or write - {base: {...}} entries",
        )
    optimizer = optimizer_from_dict(raw.get("optimizer"), file)
    workcell = workcell_from_dict(raw.get("workcell"), file)
    collisions = _collisions(file, raw.get("collisions"))

    other_paths = tuple(
        Problem(
            name=e.name,
            file=file,
            robot=robot,
            ik=ik,
            path=e.path,
            speed_law=e.speed_law,
            weights=weights,
            options=dataclasses.replace(options, tolerance=e.tolerance),
            placement=Placement(branch=b),
            collisions=collisions,
            workcell=workcell,
            path_name=e.name,
        )
        for e, b in zip(entries[1:], path_branches, strict=True)
    )
    return Scene(
        name=top.name("name", file.stem),
        other_paths=other_paths,
        path_name=first.name if len(entries) > 1 else None,
        file=file,
        robot=robot,
        ik=ik,
        path=path,
        speed_law=speed_law,
        weights=weights,
        options=options,
        placement=placement,
        collisions=collisions,
        workcell=workcell,
        optimizer=optimizer,
        raw=raw,
        full_robot=full_robot,
    )
