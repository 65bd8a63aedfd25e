"""``placement optimize`` (and the ``paper`` subcommand's registration): search, then write back.

``placement optimize SCENE`` runs :func:`placement.search.optimize.optimize` and, when a feasible
placement was found, writes three files (each atomically, all checked before any is written):

1. the scene with the new ``base:`` block: the scene file itself by default, or ``--output
   PATH`` (the original is then left untouched). Only the top-level ``base:`` block changes
   (replaced textually, from its line to the next top-level key), so comments and every other
   byte of the file stay as they were; the previous ``base:`` values move into a new entry
   of the top-level ``history:`` list (appended; created at the end of the file if missing),
   so the old pose can be restored by copying it back. With ``--output`` in another folder,
   ``robot.model`` and ``workcell.model`` are rewritten relative to the new location.
   Free mode stores ``q_start`` in radians (repr of the float, so ``placement evaluate``
   reproduces the AMMVR exactly; degrees would not survive the conversion bit for bit)
   plus the base pose; floor mode stores the pose (``pos``, ``quat``) and ``branch``: q_s
   follows by IK, as the pose is what a designer installs (a stored q_s would make
   ``evaluate`` derive the base from it instead);
2. ``<scene stem>.placed.xml`` next to the written scene: the robot MJCF with the base body
   at the optimal pose (``mujoco.MjSpec``; MuJoCo loads it and puts the TCP on X_d(0) at q_s);
3. the result file ``results/<scene name>.json`` (or ``--result PATH``).

An infeasible run (every candidate scored 0) prints one line and exits 1, writing nothing.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import yaml

from placement.errors import UsageError
from placement.files import atomic_path
from placement.fitness.evaluation import evaluate
from placement.fitness.evaluators import EVALUATORS
from placement.geometry.rotations import mat_angle
from placement.robot.kinematics import MujocoKinematics
from placement.scene.result import json_ready
from placement.scene.scene import Scene, SceneError, load_scene, scene_from_dict
from placement.search.base_modes import MODES, Stored, stored_pose
from placement.search.ga import GenerationStats
from placement.search.optimize import (
    METHODS,
    OptimizationResult,
    OptionError,
    config_from_scene,
    optimize,
)

HELP = """\
Searches the base placement with the highest AMMVR (the worst manipulator velocity ratio
along the path) and writes it back. Settings come from the scene's optimizer: section;
the flags below override them.

Base modes (--mode):
  free   the paper's: the genes are the start configuration q_s, the base follows
         (T_base = T_d(0) FK(q_s)^-1); optional optimizer.constraints: base_z [m],
         max_tilt_deg.
  floor  upright on a plane (optimizer.floor: height [m], mount floor|wall|ceiling or
         mount_rpy_deg, region box or polygon [m], yaw_deg); the genes are x, y, yaw and
         q_s is IK at the path start on every branch (the best one is kept). On a PUMA,
         joint 1 turns about the base z axis, so yaw is nearly redundant with q1.

Written files (only when a feasible placement is found; exit 1 and nothing written
otherwise):
  scene      in place by default, or --output PATH (the original is left untouched).
             Only the top-level base: block is replaced (comments and every other byte
             are kept); the previous base: moves into a new history: entry. Free mode
             stores q_start in radians (exact round trip), floor mode pos/quat/branch.
             robot.model / workcell.model are rewritten if the scene moves folder.
  MJCF       <scene stem>.placed.xml next to the written scene: the robot with its base
             body at the optimal pose.
  result     results/<scene name>.json, or --result PATH (--json prints it).

Progress lines (one per generation) go to stderr only on a terminal and without --quiet.
"""

# A written scene's AMMVR under `placement evaluate` must match the optimizer's to this.
ROUND_TRIP_TOL = 1e-12
# The placed MJCF must put the TCP where the scene's kinematics do, to this [m, rad].
MJCF_TOL = 1e-9


# --- the scene text ----------------------------------------------------------------------


def yaml_float(x: float) -> str:
    """A float as YAML that PyYAML reads back bit-identically (repr, '1e-05' -> '1.0e-05')."""
    r = repr(float(x))
    if "." not in r and "e" in r:
        r = r.replace("e", ".0e", 1)
    return r


def _flow(values: np.ndarray) -> str:
    return "[" + ", ".join(yaml_float(v) for v in np.ravel(values)) + "]"


def top_level_block(lines: list[str], key: str) -> tuple[int, int] | None:
    """Lines [start, end) of the top-level ``key:`` block, or None.

    The block is the key's line and the indented (or column-0 ``- item``) lines after it;
    blank and comment lines in between belong to it, but those just before the next
    top-level key do not (they usually describe that key).
    """
    pat = re.compile(rf"^{re.escape(key)}\s*:(\s|$)")
    for i, line in enumerate(lines):
        if not pat.match(line):
            continue
        end = i + 1
        for j in range(i + 1, len(lines)):
            s = lines[j]
            if not s.strip() or s.startswith("#"):
                continue
            if s[0] in " \t" or (s[0] == "-" and s[1:2] in ("", " ", "\t", "\r", "\n")):
                end = j + 1
                continue
            break
        return i, end
    return None


def _base_lines(res: OptimizationResult, nl: str) -> list[str]:
    ev, st, cfg = res.best.evaluation, res.best.stored, res.config
    out = [f"base:  # written by `placement optimize` ({cfg.method}, {cfg.mode} mode){nl}"]
    deg = ", ".join(f"{v:.4f}" for v in np.degrees(ev.q_start))
    if st.q_start is not None:
        out.append(f"  # q_start in deg: [{deg}]; stored in rad, exact{nl}")
        out.append(f"  q_start: {_flow(st.q_start)}{nl}")
    else:
        out.append(f"  # q_start (IK at X_d(0) on the branch) in deg: [{deg}]{nl}")
    out += [f"  pos: {_flow(st.pos)}{nl}", f"  quat: {_flow(st.quat)}{nl}"]
    if st.branch is not None:
        out.append(f"  branch: {st.branch}{nl}")
    out += [
        f"  ammvr: {yaml_float(ev.ammvr)}{nl}",
        f"  method: {cfg.method}{nl}",
        f"  seed: {cfg.seed}{nl}",
        f"  date: '{res.date}'{nl}",
    ]
    return out


def _history_entry(old: Any, date: str, indent: str, nl: str) -> list[str]:
    dumped = yaml.safe_dump(old, default_flow_style=True, width=2**31, sort_keys=False).strip()
    return [f"{indent}- replaced: '{date}'{nl}", f"{indent}  base: {dumped}{nl}"]


def _append_history(lines: list[str], old: Any, raw_history: Any, date: str, nl: str) -> None:
    block = top_level_block(lines, "history")
    if block is None:
        if lines and not lines[-1].endswith("\n"):
            lines[-1] += nl
        lines.append(f"history:  # earlier base: sections, oldest first{nl}")
        lines.extend(_history_entry(old, date, "", nl))
        return
    start, end = block
    inline = lines[start].split(":", 1)[1].split("#", 1)[0].strip()
    if inline:  # flow style or null: re-dump the whole list in block style
        items = list(raw_history or [])
        new = [f"history:{nl}"]
        for item in items:
            dumped = yaml.safe_dump([item], default_flow_style=False, sort_keys=False)
            new += [ln + nl for ln in dumped.splitlines()]
        new += _history_entry(old, date, "", nl)
        lines[start:end] = new
        return
    items = [ln for ln in lines[start + 1 : end] if ln.lstrip().startswith("-")]
    indent = items[0][: len(items[0]) - len(items[0].lstrip())] if items else ""
    if not lines[end - 1].endswith("\n"):
        lines[end - 1] += nl
    lines[end:end] = _history_entry(old, date, indent, nl)


# Relative file paths a scene may hold, as (top-level section, key).
PATH_FIELDS = (("robot", "model"), ("workcell", "model"))


def _rewrite_paths(lines: list[str], scene: Scene, out: Path) -> None:
    """Makes the relative file paths of the scene relative to the written scene's folder."""
    here, there = scene.file.resolve().parent, out.resolve().parent
    if here == there:
        return
    for section, key in PATH_FIELDS:
        data = scene.raw.get(section)
        old = data.get(key) if isinstance(data, dict) else None
        if not isinstance(old, str) or Path(old).is_absolute():
            continue
        new = os.path.relpath(here / old, there)
        start, end = top_level_block(lines, section) or (0, 0)
        text = "".join(lines[start:end])
        pat = re.compile(rf"(\b{key}\s*:\s*)(['\"]?)" + re.escape(old) + r"\2")
        plain = re.fullmatch(r"[A-Za-z0-9_./-]+", new) is not None
        text, count = pat.subn(
            lambda m, v=new, p=plain: m.group(1) + (v if p else json.dumps(v)), text
        )
        if count != 1:
            raise SceneError(
                f"{scene.file}: {section}.{key}: cannot rewrite the relative path for {out}; "
                "fix: write the scene next to the original or make the path absolute"
            )
        lines[start:end] = text.splitlines(keepends=True)


def updated_scene_text(scene: Scene, res: OptimizationResult, out: Path) -> str:
    """The scene file's text with the new ``base:`` block and the old one in ``history:``.

    Raises:
        SceneError: The text cannot be edited in place (the check after the edit failed).
    """
    file = scene.file
    text = file.read_bytes().decode("utf-8")
    nl = "\r\n" if "\r\n" in text else "\n"
    lines = text.splitlines(keepends=True)
    old = scene.raw.get("base")
    block = top_level_block(lines, "base")
    new_base = _base_lines(res, nl)
    for key in ("base", "history"):
        if key in (scene.raw or {}) and top_level_block(lines, key) is None:
            raise SceneError(
                f"{file}: {key}: present but not as a plain `{key}:` line at column 0 (a "
                f"quoted key?); fix: write it as {key}: so that it can be rewritten in place"
            )
    if block is None:
        if lines and not lines[-1].endswith("\n"):
            lines[-1] += nl
        lines.extend(new_base)
    else:
        lines[block[0] : block[1]] = new_base
    if old is not None:
        _append_history(lines, old, scene.raw.get("history"), res.date, nl)
    _rewrite_paths(lines, scene, out)
    new_text = "".join(lines)
    _check_edit(scene, res, new_text, old, out)
    return new_text


def _check_edit(scene: Scene, res: OptimizationResult, text: str, old: Any, out: Path) -> None:
    fail = SceneError(
        f"{scene.file}: base: the block could not be rewritten in place; fix: write "
        "'base:' as a top-level block mapping (or remove it) and run again"
    )
    try:
        new = yaml.safe_load(text)
    except yaml.YAMLError:
        raise fail from None
    st = res.best.stored
    base = new.get("base") if isinstance(new, dict) else None
    if not isinstance(base, dict) or base.get("pos") != st.pos.tolist():
        raise fail
    if base.get("quat") != st.quat.tolist() or base.get("branch") != st.branch:
        raise fail
    if st.q_start is not None and base.get("q_start") != st.q_start.tolist():
        raise fail
    if old is not None and (new.get("history") or [{}])[-1].get("base") != old:
        raise fail
    moved = {s for s, _ in PATH_FIELDS}
    for key, value in scene.raw.items():
        if key not in ("base", "history", *moved) and new.get(key) != value:
            raise fail
    for section, key in PATH_FIELDS:
        a, b = scene.raw.get(section), new.get(section)
        if isinstance(a, dict) and isinstance(b, dict) and key in a:
            same = (scene.file.parent / str(a[key])).resolve() == (
                out.parent / str(b[key])
            ).resolve()
            rest = {k: v for k, v in a.items() if k != key} == {
                k: v for k, v in b.items() if k != key
            }
            if not (same and rest):
                raise fail
        elif a != b:
            raise fail


def round_trip_check(scene: Scene, res: OptimizationResult, text: str, out: Path) -> None:
    """``placement evaluate`` on the new text must give the optimizer's AMMVR (1e-12)."""
    again = evaluate(scene_from_dict(yaml.safe_load(text), out))
    a = res.best.evaluation.ammvr
    if not again.feasible or abs(again.ammvr - a) > ROUND_TRIP_TOL:
        raise RuntimeError(
            f"{out}: the written base gives AMMVR {again.ammvr!r} under `placement evaluate`, "
            f"the optimizer found {a!r}; this is a bug, please report it"
        )


# --- the placed MJCF ---------------------------------------------------------------------


def placed_mjcf(scene: Scene, stored: Stored, out_dir: Path) -> str:
    """The robot's MJCF with its base body at the stored pose, for a file in ``out_dir``."""
    model = scene.robot.model_path
    spec = mujoco.MjSpec.from_file(str(model))
    body = spec.body(scene.robot.base_body)
    body.alt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT
    body.pos = stored.pos
    body.quat = stored.quat
    has_files = any(a.file for a in [*spec.meshes, *spec.textures, *spec.hfields])
    if has_files and out_dir.resolve() != model.parent.resolve():
        # Asset files are found relative to the MJCF, which now lives elsewhere.
        for attr in ("meshdir", "texturedir"):
            d = model.parent / getattr(spec.compiler, attr)
            setattr(spec.compiler, attr, os.path.relpath(d, out_dir.resolve()))
    xml = spec.to_xml()
    # to_xml writes 6 significant digits: restore the full base pose, the file's purpose.
    name = re.escape(scene.robot.base_body)
    tag = re.search(rf'<body\b[^>]*\bname="{name}"[^>]*>', xml)
    if tag is None:
        raise RuntimeError(f"{model}: body '{scene.robot.base_body}' missing in MjSpec output")
    t = re.sub(r'\s(pos|quat|euler|axisangle|xyaxes|zaxis)="[^"]*"', "", tag.group(0))
    exact = f' pos="{" ".join(map(repr, map(float, stored.pos)))}"'
    exact += f' quat="{" ".join(map(repr, map(float, stored.quat)))}"'
    t = t.replace(f'name="{scene.robot.base_body}"', f'name="{scene.robot.base_body}"{exact}', 1)
    return xml[: tag.start()] + t + xml[tag.end() :]


def check_placed_mjcf(path: Path, scene: Scene, res: OptimizationResult) -> None:
    """MuJoCo loads the file, and the TCP at q_s and at every node is where it should be."""
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, scene.robot.site)
    joint = [
        mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in scene.robot.joint_names
    ]
    adr = model.jnt_qposadr[joint]
    kin = MujocoKinematics(scene.robot)
    base = stored_pose(res.best.stored.pos, res.best.stored.quat)
    ev = res.best.evaluation
    for q in [ev.q_start, *(n.q for n in ev.nodes)]:
        data.qpos[adr] = q
        mujoco.mj_kinematics(model, data)
        want = kin.forward(q, base)
        dp = float(np.linalg.norm(data.site_xpos[site] - want.pos))
        do = float(mat_angle(data.site_xmat[site].reshape(3, 3), want.rot))
        if dp > MJCF_TOL or do > MJCF_TOL:
            raise RuntimeError(f"{path}: the placed model's TCP is off by {dp:.3g} m, {do:.3g} rad")


def write_outputs(scene: Scene, res: OptimizationResult, out: Path, result: Path) -> list[Path]:
    """Writes the scene, the placed MJCF and the result file; checks everything first.

    Returns:
        The written files.
    """
    text = updated_scene_text(scene, res, out)
    round_trip_check(scene, res, text, out)
    mjcf = out.parent / f"{out.stem}.placed.xml"
    xml = placed_mjcf(scene, res.best.stored, out.parent)
    for p in (mjcf, result, out):
        if p.is_dir():
            raise UsageError(f"{p}: is a folder; fix: give a file path to --output / --result")
    payload = json.dumps(json_ready(res.to_result_dict()), indent=2) + "\n"
    # All three temporary files first; the renames only once every write succeeded, so a
    # failure leaves the old scene, MJCF and result as they were.
    try:
        with ExitStack() as stack:
            tmps = [stack.enter_context(atomic_path(p)) for p in (mjcf, result, out)]
            tmps[0].write_text(xml, encoding="utf-8")
            check_placed_mjcf(tmps[0], scene, res)
            tmps[1].write_text(payload, encoding="utf-8")
            tmps[2].write_text(text, encoding="utf-8")
    except (OSError, IsADirectoryError) as exc:
        target = next(
            (
                p
                for p in (mjcf, result, out)
                if exc.filename and Path(exc.filename).parent == p.parent and p.name in exc.filename
            ),
            out,
        )
        raise UsageError(
            f"{target}: cannot write: {exc.strerror}; fix: choose a writable --output / --result"
        ) from None
    return [out, mjcf, result]


# --- the command -------------------------------------------------------------------------


def _duration(seconds: float) -> str:
    m, s = divmod(round(seconds), 60)
    return f"{m // 60}:{m % 60:02d}:{s:02d}"


class Progress:
    """Prints one line per generation: generation, best, mean, feasible share, ETA.

    Args:
        total: Maximum generations (the ETA assumes the run goes the distance).
        stream: Where to print (stderr).
    """

    def __init__(self, total: int, stream: Any) -> None:
        self.total, self.stream = total, stream

    def __call__(self, st: GenerationStats) -> None:
        done = st.generation + 1
        eta = st.elapsed_s / done * max(self.total - done, 0)
        print(
            f"gen {st.generation:>4}/{self.total - 1}  best {st.best_so_far:.6f}  "
            f"mean {st.mean:.6f}  feasible {100.0 * st.feasible_share:5.1f}%  "
            f"evals {st.evaluations}  ETA {_duration(eta)}",
            file=self.stream,
            flush=True,
        )


def format_summary(res: OptimizationResult, written: list[Path]) -> str:
    """The short final table printed on stdout."""
    ev, ini, cfg = res.best.evaluation, res.initial_best.evaluation, res.config
    st = res.best.stored
    lines = [
        f"scene       {res.scene.name} ({res.scene.file})",
        f"search      {cfg.method}, {cfg.mode} mode, seed {cfg.seed}, evaluator {res.evaluator}, "
        f"population {cfg.population}",
        f"initial     AMMVR {ini.ammvr:.6f}  (best of generation 0"
        + (")" if ini.feasible else ": no feasible candidate)"),
        f"final       AMMVR {ev.ammvr:.6f}  ratio "
        + (f"{res.ratio:.4f}" if np.isfinite(res.ratio) else "-")
        + f"  (best at generation {res.best_generation})",
        f"nodes       {len(ev.nodes)}" + (f"  branch {st.branch}" if st.branch else ""),
        f"deviation   max {ev.max_position_deviation * 1e3:.4f} mm, "
        f"{np.degrees(ev.max_orientation_deviation):.5f} deg (dense)",
        f"base pos    [{', '.join(f'{v:.4f}' for v in st.pos)}] m",
        f"base quat   [{', '.join(f'{v:.6f}' for v in st.quat)}] (w, x, y, z)",
        f"q_start     [{', '.join(f'{v:.3f}' for v in np.degrees(ev.q_start))}] deg",
        f"budget      {res.generations} generations (stop: {res.stop_reason}), "
        f"{res.evaluations} evaluations ({res.candidate_evaluations} candidates), "
        f"{res.wall_time_s:.2f} s",
    ]
    if len(res.candidates) > 1:
        lines.append(
            f"candidates  {len(res.candidates)} placements >= {cfg.min_distance:g} m apart"
        )
        for i, c in enumerate(res.candidates):
            p = ", ".join(f"{v:.4f}" for v in c.stored.pos)
            lines.append(f"  {i + 1:>2}  AMMVR {c.evaluation.ammvr:.6f}  base pos [{p}] m")
    lines.append("wrote       " + ", ".join(str(p) for p in written))
    return "\n".join(lines)


INT_FLAGS = ("population", "generations", "stall", "seed", "top")
FLOAT_FLAGS = ("crossover", "mutation", "min_distance")


def overrides(args: argparse.Namespace) -> dict[str, Any]:
    """The optimizer options given on the command line (numbers parsed, one-line errors)."""
    out: dict[str, Any] = {
        "method": args.method,
        "mode": args.mode,
        "elitism": args.elitism,
        "init": args.init,
    }
    for key in INT_FLAGS + FLOAT_FLAGS:
        v = getattr(args, key)
        if v is None:
            continue
        flag = "--" + key.replace("_", "-")
        try:
            out[key] = int(v) if key in INT_FLAGS else float(v)
        except ValueError:
            kind = "an integer" if key in INT_FLAGS else "a number"
            raise UsageError(f"{flag}: {v!r} is not {kind}; fix: e.g. {flag} 10") from None
    return out


def usage_error(exc: OptionError) -> UsageError:
    """An option error, worded for the command line."""
    flag = "--" + exc.option.replace("_", "-")
    if exc.option == "elitism":
        flag = "--no-elitism"
    return UsageError(f"{flag}: {exc.problem}; fix: {exc.fix}")


def infeasible_message(res: OptimizationResult) -> str:
    """The one-line error of a run in which every candidate scored 0."""
    cfg, ev = res.config, res.best.evaluation
    fix = (
        "widen optimizer.floor.region, move the path into reach or raise the budget"
        if cfg.mode == "floor"
        else "loosen optimizer.constraints or the tolerances, or raise the budget"
    )
    return (
        f"{res.scene.file}: no feasible placement in {res.evaluations} evaluations "
        f"({cfg.method}, {cfg.mode} mode, seed {cfg.seed}); the best candidate fails: "
        f"{ev.reason}; fix: {fix}"
    )


def worse_than_current(scene: Scene, res: OptimizationResult) -> str | None:
    """A warning when the scene's current placement scores better than the result."""
    p = scene.placement
    if p.q_start is None and p.pos is None:
        return None
    current = evaluate(scene, dense=False)
    if not current.feasible or current.ammvr <= res.best.evaluation.ammvr:
        return None
    return (
        f"{scene.file}: base: the current placement scores AMMVR {current.ammvr:.6f}, better "
        f"than the {res.best.evaluation.ammvr:.6f} found; it is kept in history: (raise "
        "--population / --generations to do better)"
    )


def cmd_optimize(args: argparse.Namespace) -> int:
    """``placement optimize``: 0 when written, 1 when infeasible (nothing written)."""
    scene = load_scene(args.scene)
    opts = overrides(args)
    try:
        cfg = config_from_scene(scene)
        total = opts.get("generations") or cfg.generations
        show = not args.quiet and sys.stderr.isatty()
        progress = Progress(total, sys.stderr) if show else None
        res = optimize(scene, evaluator=args.evaluator, progress=progress, **opts)
    except OptionError as exc:
        raise usage_error(exc) from None
    if not args.quiet:
        for note in res.notes:
            print(f"placement: note: {note}", file=sys.stderr)
    if not res.feasible:
        print(f"placement: error: {infeasible_message(res)}", file=sys.stderr)
        return 1
    worse = worse_than_current(scene, res)
    if worse:
        print(f"placement: warning: {worse}", file=sys.stderr)
    out = Path(args.output) if args.output else scene.file
    result = Path(args.result) if args.result else Path("results") / f"{scene.name}.json"
    written = write_outputs(scene, res, out, result)
    if args.json:
        print(result.read_text(encoding="utf-8"), end="")
    else:
        print(format_summary(res, written))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``placement optimize`` to the command line."""
    p = sub.add_parser(
        "optimize",
        help="search the base placement with the highest AMMVR and write it back",
        description=HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scene", help="scene YAML file")
    p.add_argument(
        "--output", metavar="PATH", help="write the updated scene here (default: in place)"
    )
    p.add_argument("--result", metavar="PATH", help="result JSON (default results/<name>.json)")
    p.add_argument("--json", action="store_true", help="print the result JSON instead of a table")
    p.add_argument("--quiet", action="store_true", help="no progress lines or notes on stderr")
    p.add_argument("--method", help=f"search: {' | '.join(METHODS)}")
    p.add_argument("--mode", help=f"base mode: {' | '.join(MODES)}")
    p.add_argument(
        "--init",
        help="generation 0: feasible (redraw infeasible members; default) | random (the paper's)",
    )
    for key, what in (
        ("population", "members per generation"),
        ("generations", "maximum generations (generation 0 included)"),
        ("crossover", "crossover probability p_c (ga)"),
        ("mutation", "mutation probability p_m per gene (ga)"),
        ("stall", "stop after this many generations without improvement"),
        ("seed", "random seed (same seed, same result)"),
        ("top", "number of distinct placements to report"),
        ("min_distance", "least distance between their base positions [m]"),
    ):
        p.add_argument("--" + key.replace("_", "-"), dest=key, metavar="X", help=what)
    p.add_argument(
        "--evaluator",
        default="batched",
        help=f"fitness evaluator: {' | '.join(EVALUATORS)} (default batched; serial while "
        "placement.fitness.batched is missing)",
    )
    p.add_argument(
        "--no-elitism",
        dest="elitism",
        action="store_const",
        const=False,
        default=None,
        help="the paper's simple GA without elitism",
    )
    p.set_defaults(func=cmd_optimize)
