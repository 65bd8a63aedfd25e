"""Workcell assembly: the robot at a base pose inside a cell, with the desired path drawn.

A scene may name an MJCF workcell (a top-level key of the scene file)::

    workcell:
      model: ../models/cells/pipe_cell.xml   # relative to the scene file
      frame: robot_mount                     # optional: a site or frame of the cell
      meshes:                                # optional: STL/OBJ fixtures (beside or
        - {file: fixture.stl, pos: [0.5, 0, 0], quat: [1, 0, 0, 0], scale: 0.001}
                                             # instead of model)

Mesh fixtures (:class:`MeshFixture`) are added to the cell (or to the default world) as
two geoms on the world each, sharing one mesh asset: a visual one (group 2, no contacts)
and a collision one (group 3, contype = conaffinity = 1), the classes the shipped cells
use (docs/cells.md). MuJoCo collides a mesh by its convex hull.

The robot's spec (:meth:`placement.robot.model.Robot.spec`: its MJCF, or its URDF completed,
with a scene-given TCP site) has its base body attached into the cell spec under a new frame
(names prefixed ``robot/``). With ``frame``, the robot hangs below the body that holds that
site or frame; otherwise below the world. Either way the attachment frame is chosen so that
the robot's base body ends exactly at the placement's base pose in the world, the frame of
the path. Without a ``workcell`` key a plain world is built (sky, ground plane, lights),
like the robot's sibling ``scene.xml``.

The desired path is drawn as visual-only geometry in a ``path`` body on the world: thin
capsules between consecutive samples of the path (contype = conaffinity = 0, group 1), and
the nodes, when given, as small spheres with a short stub along the desired approach axis
(the tool z axis), as in Fig. 10 of the paper; with ``path_sites``, sites at the desired
pose of the path's ends and nodes (the placed MJCF's, :mod:`placement.scene.placed_mjcf`).
"""

from __future__ import annotations

import numbers
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import mujoco
import numpy as np

from placement.checks import is_real
from placement.errors import ArgumentError, CellError, RobotModelError, one_line
from placement.geometry.pose import Pose, check_single_pose
from placement.geometry.rotations import mat_to_quat, quat_to_mat
from placement.path.path import ToolPath
from placement.robot.model import Robot

ROBOT_PREFIX = "robot/"
PATH_BODY = "path"
PATH_GROUP = 1
PATH_RGBA = (0.1, 0.75, 0.95, 1.0)
"""Colour of the desired path (cyan)."""
NODE_RGBA = (0.1, 0.1, 0.1, 1.0)
"""Colour of the node spheres (black, as in Fig. 10)."""
AXIS_RGBA = (0.95, 0.25, 0.6, 1.0)
"""Colour of the approach-axis stubs at the nodes (magenta)."""

_DEFAULT_WORLD = """<mujoco model="{name}">
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="135" elevation="-25"/>
    <map znear="0.01" zfar="{zfar:.6g}"/>
  </visual>
  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512"
      height="3072"/>
    <texture type="2d" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4"
      rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="5 5"
      reflectance="0.2"/>
  </asset>
  <worldbody>
    <light pos="0 0 {light_z:.6g}" dir="0 0 -1" directional="true"/>
    <light pos="{fill:.6g} {mfill:.6g} {light_z:.6g}" dir="-0.3 0.3 -1" diffuse="0.4 0.4 0.4"/>
    <geom name="floor" pos="0 0 {floor_z:.6g}" size="0 0 0.05" type="plane"
      material="groundplane"/>
  </worldbody>
</mujoco>
"""


MESH_SUFFIXES = (".stl", ".obj")
"""Mesh files a fixture may be (MuJoCo reads both)."""
MESH_PREFIX = "fixture_"
"""Prefix of the names of a mesh fixture's asset and geoms."""
MESH_RGBA = (0.55, 0.57, 0.6, 1.0)
"""Colour of a mesh fixture's visual geom (steel grey)."""
VISUAL_GROUP = 2
"""Geom group of drawn, non-colliding geometry (the shipped cells' ``visual`` class)."""
COLLISION_GROUP = 3
"""Geom group of collision geometry (the shipped cells' ``collision`` class)."""
BASE_FRAME = "placement_base"
"""Name of the frame the robot's base body is attached under."""
SITE_GROUP = 5
"""Group of the path's sites (hidden in MuJoCo's viewer until group 5 is shown)."""


@dataclass(frozen=True)
class MeshFixture:
    """One entry of ``workcell.meshes``: an STL or OBJ fixture fixed in the world.

    Attributes:
        file: The mesh file (absolute).
        pos: Position of the mesh's origin in the world [m] (3,).
        quat: Orientation of the mesh (w, x, y, z), unit (4,).
        scale: Scale of the file's coordinates to metres per axis (3,) (0.001 for a file
            in mm).
        name: Name of the fixture; its geoms are ``fixture_<name>`` (visual) and
            ``fixture_<name>_collision``.
    """

    file: Path
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    name: str = "mesh"

    @property
    def geom(self) -> str:
        """Name of the visual geom."""
        return MESH_PREFIX + self.name

    @property
    def collision_geom(self) -> str:
        """Name of the collision geom."""
        return MESH_PREFIX + self.name + "_collision"


@dataclass(frozen=True)
class WorkcellConfig:
    """The ``workcell:`` section of a scene.

    Attributes:
        model: The cell's MJCF file (absolute), or None for the plain default world.
        frame: Name of the site or frame of the cell that carries the robot, or None for
            the world.
        meshes: Mesh fixtures added to the cell (or to the default world).
    """

    model: Path | None = None
    frame: str | None = None
    meshes: tuple[MeshFixture, ...] = ()


def load_cell(config: WorkcellConfig) -> mujoco.MjSpec:
    """The cell MJCF as a spec (parsed, not compiled), checked for what assembly needs.

    Checks that MuJoCo can load the file, that ``frame`` (when given) is a site or frame of
    the cell, and that no body is named :data:`PATH_BODY` (the path drawing's).

    Raises:
        CellError: Naming the cell file, the field (``model`` or ``frame``) and the fix.
    """
    try:
        spec = mujoco.MjSpec.from_file(str(config.model))
    except Exception as exc:  # MuJoCo raises ValueError with a multi-line text
        raise CellError(
            "model",
            f"{config.model}: MuJoCo cannot load the workcell: {one_line(exc)}",
            "repair the MJCF there",
        ) from None
    if config.frame is not None:
        _mount_element(spec, config)
    if spec.body(PATH_BODY) is not None:
        raise CellError(
            "model",
            f"{config.model}: the cell already has a body named {PATH_BODY!r}",
            "rename it (the path drawing uses that name)",
        )
    _absolute_assets(spec, Path(config.model).parent)
    return spec


def _absolute_assets(spec: mujoco.MjSpec, folder: Path) -> None:
    """Makes the spec's mesh, height-field and texture files absolute (they resolve from
    ``folder``, the model file's, and the compiler's ``meshdir`` / ``texturedir``), so the
    assembled spec compiles and writes out (:mod:`placement.scene.placed_mjcf`) wherever
    it goes."""
    left = False  # a file not found there: keep the folders for MuJoCo's own error
    for assets, sub in (
        (spec.meshes, spec.compiler.meshdir),
        (spec.hfields, spec.compiler.meshdir),
        (spec.textures, spec.compiler.texturedir),
    ):
        for a in assets:
            if a.file and not Path(a.file).is_absolute():
                f = (folder / sub / a.file).resolve()
                if f.is_file():
                    a.file = str(f)
                else:
                    left = True
    if not left:
        spec.compiler.meshdir = ""
        spec.compiler.texturedir = ""


def check_mesh(fixture: MeshFixture) -> None:
    """MuJoCo can read the fixture's mesh file (a one-mesh model compiles).

    Raises:
        CellError: Field ``file``: naming the mesh file and the fix.
    """
    if Path(fixture.file).suffix.lower() not in MESH_SUFFIXES:
        raise CellError(
            "file",
            f"{fixture.file}: not a mesh file MuJoCo reads",
            f"give an {' or '.join(x[1:].upper() for x in MESH_SUFFIXES)} file",
        )
    spec = mujoco.MjSpec()
    spec.add_mesh(name="m", file=str(fixture.file), scale=list(fixture.scale))
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="m")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            spec.compile()
    except Exception as exc:
        raise CellError(
            "file",
            f"{fixture.file}: MuJoCo cannot read the mesh: {one_line(exc)}",
            "export it again as a binary or ASCII STL, or an OBJ, with at least one "
            "non-degenerate triangle",
        ) from None


def _add_meshes(cell: mujoco.MjSpec, config: WorkcellConfig) -> None:
    """Adds each mesh fixture: one mesh asset, a visual and a collision geom on the world."""
    for m in config.meshes:
        if cell.mesh(m.geom) is not None or cell.geom(m.geom) is not None:
            raise CellError(
                "meshes",
                f"{config.model}: the cell already has a mesh or geom named {m.geom!r}",
                f"give the entry of {m.file.name} another name: (name: ...)",
            )
        cell.add_mesh(name=m.geom, file=str(m.file), scale=list(m.scale))
        common = {
            "type": mujoco.mjtGeom.mjGEOM_MESH,
            "meshname": m.geom,
            "pos": list(m.pos),
            "quat": list(m.quat),
        }
        cell.worldbody.add_geom(
            name=m.geom, contype=0, conaffinity=0, group=VISUAL_GROUP, rgba=MESH_RGBA, **common
        )
        cell.worldbody.add_geom(
            name=m.collision_geom,
            contype=1,
            conaffinity=1,
            group=COLLISION_GROUP,
            rgba=(0.9, 0.4, 0.2, 0.4),
            **common,
        )


def has_collision_geometry(config: WorkcellConfig) -> bool:
    """Whether the cell has a geom that can collide (contype or conaffinity != 0).

    Parses the file alone (no compile); a mesh fixture always collides; the plain
    default world (``model`` None, no meshes) has none that the robot can hit but its
    ground plane, and counts as none.

    Raises:
        CellError: The cell cannot be loaded (:func:`load_cell`).
    """
    if config.meshes:
        return True
    if config.model is None:
        return False
    spec = load_cell(config)
    return any(g.contype != 0 or g.conaffinity != 0 for g in spec.geoms)


class CellProblem(Protocol):
    """What assembling a cell reads of a problem (:class:`placement.fitness.problem.Problem`
    has these attributes; the cell layer sits below it, so it names them here)."""

    name: str
    file: Path
    robot: Robot
    path: ToolPath
    workcell: WorkcellConfig


@dataclass
class Workcell:
    """A compiled workcell with the robot attached at a base pose and the path drawn.

    Attributes:
        spec: The assembled spec (``spec.to_xml()`` writes it out).
        model: The compiled model.
        qpos_adr: qpos addresses of the arm's joints in ``model``, base to tip.
        dof_adr: dof addresses of the arm's joints in ``model``.
        site_id: Id of the TCP site in ``model``.
        prefix: Name prefix of every robot element (``robot/``).
        joint_names: Names of the arm's joints in ``model``.
        site_name: Name of the TCP site in ``model``.
        base_body: Name of the robot's base body in ``model``.
        path_body: Name of the body holding the path drawing.
        path_geoms: Names of the path capsules.
        node_geoms: Names of the node spheres (one per node, in order).
        axis_geoms: Names of the approach-axis stubs at the nodes.
        cameras: Names of the cameras of the cell.
        cell_file: The cell MJCF, or None for the default world.
        mount: The site or frame the robot is attached to, or None (world).
        mount_offset: The robot base pose in the mount's frame (identity when the
            placement's base coincides with the mount) [m, rotation matrix].
        base: The robot base pose in the world [m, rotation matrix].
        path_radius: Radius of the path capsules [m].
    """

    spec: mujoco.MjSpec
    model: mujoco.MjModel
    qpos_adr: np.ndarray
    dof_adr: np.ndarray
    site_id: int
    prefix: str
    joint_names: list[str]
    site_name: str
    base_body: str
    path_body: str
    path_geoms: list[str]
    node_geoms: list[str]
    axis_geoms: list[str]
    cameras: list[str]
    cell_file: Path | None
    mount: str | None
    mount_offset: Pose
    base: Pose
    path_radius: float
    _data: mujoco.MjData | None = field(default=None, repr=False)

    def make_data(self, q: np.ndarray | None = None) -> mujoco.MjData:
        """A fresh ``MjData`` with the arm at q [rad] (default qpos0), kinematics done."""
        data = mujoco.MjData(self.model)
        if q is not None:
            self.set_q(data, q)
        else:
            _kinematics(self.model, data)
        return data

    def set_q(self, data: mujoco.MjData, q: np.ndarray) -> None:
        """Puts the arm at q (n,) [rad]; updates bodies, sites, cameras and lights."""
        data.qpos[self.qpos_adr] = np.asarray(q, dtype=float)
        _kinematics(self.model, data)

    def tcp(self, q: np.ndarray) -> Pose:
        """World pose of the TCP site at q (n,) [rad]."""
        if self._data is None:
            self._data = mujoco.MjData(self.model)
        self.set_q(self._data, q)
        return Pose(
            self._data.site_xpos[self.site_id].copy(),
            self._data.site_xmat[self.site_id].reshape(3, 3).copy(),
        )


def _kinematics(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Positions of bodies, sites, cameras and lights (``mj_kinematics`` alone leaves the
    cameras at the origin)."""
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)
    mujoco.mj_camlight(model, data)


def _node_arc_lengths(nodes: Sequence[Any] | None, length: float) -> np.ndarray:
    """Arc lengths of nodes given as NodeReport-like objects, dicts with 's', or numbers."""
    if nodes is None:
        return np.zeros(0)
    if isinstance(nodes, (str, bytes)) or not isinstance(nodes, Sequence):
        raise ArgumentError(
            f"nodes: must be a sequence of nodes, got {type(nodes).__name__}; "
            "fix: pass Evaluation.nodes or the result's 'nodes' list"
        )
    out = []
    for i, n in enumerate(nodes):
        if isinstance(n, dict):
            s = n.get("s")
        elif isinstance(n, numbers.Real):
            s = n
        else:
            s = getattr(n, "s", None)
        if not is_real(s):
            raise ArgumentError(
                f"nodes[{i}]: no finite arc length 's'; fix: pass the nodes as given"
            )
        out.append(float(s))
    return np.clip(np.array(out), 0.0, length)


def _check_options(base: Pose, path_samples: Any, path_radius: Any, prefix: Any) -> None:
    check_single_pose(base)
    if (
        isinstance(path_samples, bool)
        or not isinstance(path_samples, numbers.Integral)
        or path_samples < 2
    ):
        raise ArgumentError(f"path_samples: must be an integer >= 2, got {path_samples!r}")
    if path_radius is not None and (
        isinstance(path_radius, bool)
        or not isinstance(path_radius, numbers.Real)
        or not np.isfinite(path_radius)
        or path_radius <= 0
    ):
        raise ArgumentError(
            f"path_radius: must be a positive number [m] or None, got {path_radius!r}"
        )
    if not isinstance(prefix, str) or not prefix:
        raise ArgumentError(f"prefix: must be a non-empty string, got {prefix!r}")


def default_path_radius(scene: CellProblem, bases: Sequence[Pose]) -> float:
    """A path-capsule radius [m] visible at the scale of the path and the robot bases."""
    pts = scene.path.position(np.linspace(0.0, scene.path.length, 64))
    pts = np.vstack([pts, *[np.asarray(b.pos)[None] for b in bases]])
    extent = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
    return max(0.0025 * extent, 5e-4)


def _compile(spec: mujoco.MjSpec, scene: CellProblem) -> mujoco.MjModel:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # attach conflicts are reported by MuJoCo itself
            return spec.compile()
    except Exception as exc:
        cell = scene.workcell.model or "the default world"
        raise CellError(
            "model",
            f"{cell} with the robot attached does not compile: {one_line(exc)}",
            "check the cell MJCF and its element names (the robot's are prefixed)",
        ) from None


def _default_world(scene: CellProblem, base: Pose) -> mujoco.MjSpec:
    """Sky, a ground plane below the path and the base, and lights, sized to the scene."""
    pts = scene.path.position(np.linspace(0.0, scene.path.length, 64))
    pts = np.vstack([pts, base.pos[None]])
    extent = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
    size = max(extent, 1.0)
    low = float(pts[:, 2].min())
    floor_z = 0.0 if low >= 0.0 else low - 0.05 * size
    xml = _DEFAULT_WORLD.format(
        name=f"{scene.name} world",
        zfar=50.0 * size,
        light_z=max(float(pts[:, 2].max()), 0.0) + 2.0 * size,
        fill=size,
        mfill=-size,
        floor_z=floor_z,
    )
    return mujoco.MjSpec.from_string(xml)


def _body_world_pose(model: mujoco.MjModel, body_id: int) -> Pose:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return Pose(data.xpos[body_id].copy(), data.xmat[body_id].reshape(3, 3).copy())


def _mount_element(spec: mujoco.MjSpec, config: WorkcellConfig) -> tuple[Any, Any]:
    """The cell's site and frame named ``config.frame`` (one of them may be None).

    Raises:
        CellError: Neither exists; the message lists the names there are.
    """
    site, frame = spec.site(config.frame), spec.frame(config.frame)
    if site is None and frame is None:
        names = sorted(
            [s.name for s in spec.sites if s.name] + [f.name for f in spec.frames if f.name]
        )
        raise CellError(
            "frame",
            f"no site or frame named {config.frame!r} in {config.model}",
            f"use one of {names} or drop the key",
        )
    return site, frame


def _mount(
    cell: mujoco.MjSpec, config: WorkcellConfig, scene: CellProblem
) -> tuple[Any, Pose, Pose]:
    """The spec element to attach under, its world pose and the mount's world pose."""
    if config.frame is None:
        return cell.worldbody, Pose.identity(), Pose.identity()
    site, _ = _mount_element(cell, config)
    probe_spec = cell.copy()
    probe_name = "__placement_mount_probe__"
    if site is not None:
        probe_name = config.frame
    else:
        probe_spec.frame(config.frame).add_site(name=probe_name)
    model = _compile(probe_spec, scene)
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, probe_name)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    mount_pose = Pose(data.site_xpos[sid].copy(), data.site_xmat[sid].reshape(3, 3).copy())
    body_id = int(model.site_bodyid[sid])
    body_pose = _body_world_pose(model, body_id)
    body_name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body_id)
    parent = cell.worldbody if body_id == 0 else cell.body(body_name)
    return parent, body_pose, mount_pose


def _add_path(
    cell: mujoco.MjSpec,
    scene: CellProblem,
    node_s: np.ndarray,
    samples: int,
    radius: float,
    sites: bool = False,
) -> tuple[list[str], list[str], list[str]]:
    if cell.body(PATH_BODY) is not None:
        raise CellError(
            "model",
            f"{scene.workcell.model}: the cell already has a body named {PATH_BODY!r}",
            "rename it (the path drawing uses that name)",
        )
    body = cell.worldbody.add_body(name=PATH_BODY)
    common = {"contype": 0, "conaffinity": 0, "group": PATH_GROUP}
    path_geoms, node_geoms, axis_geoms = [], [], []
    # The path, and the other paths of a multi-path scene drawn the same way (their nodes
    # are not).
    others = getattr(scene, "other_paths", ())
    for prefix, p in [("path_seg", scene.path)] + [
        (f"path{k}_seg", o.path) for k, o in enumerate(others, start=2)
    ]:
        pts = p.position(np.linspace(0.0, p.length, samples))
        for i in range(samples - 1):
            a, b = pts[i], pts[i + 1]
            if np.linalg.norm(b - a) < 1e-12:
                continue
            name = f"{prefix}{i}"
            body.add_geom(
                name=name,
                type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                fromto=np.concatenate([a, b]),
                size=[radius, 0.0, 0.0],
                rgba=PATH_RGBA,
                **common,
            )
            path_geoms.append(name)
    if len(node_s):
        npos, nquat = scene.path.pose(node_s)
        zaxes = quat_to_mat(nquat)[..., :, 2]
        stub = 12.0 * radius
        for i, (p, z) in enumerate(zip(npos, zaxes, strict=True)):
            name = f"node{i}"
            body.add_geom(
                name=name,
                type=mujoco.mjtGeom.mjGEOM_SPHERE,
                pos=p,
                size=[2.6 * radius, 0.0, 0.0],
                rgba=NODE_RGBA,
                **common,
            )
            node_geoms.append(name)
            aname = f"node{i}_axis"
            body.add_geom(
                name=aname,
                type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                fromto=np.concatenate([p, p - stub * z]),
                size=[0.6 * radius, 0.0, 0.0],
                rgba=AXIS_RGBA,
                **common,
            )
            axis_geoms.append(aname)
    if sites:
        # The desired pose at the path's ends and at the nodes: frames a viewer shows
        # (site frames, group 5) and a script can read (site_xpos, site_xmat).
        ends = [0.0, scene.path.length]
        where = [("path_start", ends[0]), ("path_end", ends[1])]
        where += [(f"node{i}_pose", float(s)) for i, s in enumerate(node_s)]
        spos, squat = scene.path.pose(np.array([s for _, s in where]))
        for (name, _), p, q in zip(where, spos, squat, strict=True):
            body.add_site(
                name=name, pos=p, quat=q, size=[1.5 * radius, 0.0, 0.0], group=SITE_GROUP,
                rgba=PATH_RGBA,
            )  # fmt: skip
    return path_geoms, node_geoms, axis_geoms


def strip_visual(spec: mujoco.MjSpec) -> None:
    """Removes from a spec what cannot collide: the geoms with contype = conaffinity = 0
    (but those an explicit ``<pair>`` names), and every material and texture."""
    paired = {p.geomname1 for p in spec.pairs} | {p.geomname2 for p in spec.pairs}
    for g in list(spec.geoms):
        if g.contype == 0 and g.conaffinity == 0 and g.name not in paired:
            spec.delete(g)
    for g in spec.geoms:
        g.material = ""
    for x in list(spec.materials) + list(spec.textures):
        spec.delete(x)


def assemble(
    scene: CellProblem,
    base: Pose,
    *,
    nodes: Sequence[Any] | None = None,
    path_samples: int = 200,
    path_radius: float | None = None,
    prefix: str = ROBOT_PREFIX,
    collision_only: bool = False,
    path_sites: bool = False,
) -> Workcell:
    """Builds the workcell model: cell (or default world) + robot at ``base`` + path drawing.

    Args:
        scene: The scene (its ``workcell:`` section, robot and path are used).
        base: The robot base pose in the world [m, rotation matrix].
        nodes: Nodes to mark (NodeReport-like objects, dicts with ``s`` [m], or arc
            lengths [m]); None draws none.
        path_samples: Samples of the path; the path is drawn as ``path_samples - 1``
            capsules.
        path_radius: Radius of the path capsules [m] (node spheres are 2.6 times larger);
            default :func:`default_path_radius`.
        prefix: Prefix of the robot's element names.
        collision_only: Keep only what can collide (:func:`strip_visual`: no visual
            geoms, materials or textures) and draw no path: a model for contact checks
            that compiles in a fraction of the time.
        path_sites: Also mark the desired pose at the path's ends and at the nodes with
            sites (``path_start``, ``path_end``, ``node<i>_pose``; group
            :data:`SITE_GROUP`), as the placed MJCF does.

    Returns:
        The compiled workcell.

    Raises:
        CellError: A bad cell MJCF or mount frame (:func:`load_cell`), or a cell that
            does not compile with the robot attached.
        RobotModelError: The robot's joints or TCP site are missing after attaching it.
        ValueError, TypeError: Bad options, named.
    """
    _check_options(base, path_samples, path_radius, prefix)
    base = Pose(np.asarray(base.pos, dtype=float), np.asarray(base.rot, dtype=float))
    node_s = _node_arc_lengths(nodes, scene.path.length)
    radius = float(path_radius) if path_radius is not None else default_path_radius(scene, [base])
    config = scene.workcell
    cell = load_cell(config) if config.model is not None else _default_world(scene, base)
    _add_meshes(cell, config)

    robot_spec = scene.robot.spec()  # the spec Robot.load compiled (URDF completed, TCP site)
    _absolute_assets(robot_spec, Path(scene.robot.model_path).parent)
    if collision_only:
        strip_visual(cell)
        strip_visual(robot_spec)
    robot_base = robot_spec.body(scene.robot.base_body)
    # Robot.load computes kinematics with the base body at the identity: do the same here.
    robot_base.pos = [0.0, 0.0, 0.0]
    robot_base.quat = [1.0, 0.0, 0.0, 0.0]
    robot_base.alt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT
    cell.option.integrator = robot_spec.option.integrator
    cell.option.timestep = robot_spec.option.timestep

    parent, parent_pose, mount_pose = _mount(cell, config, scene)
    rel = parent_pose.inverse() @ base
    frame = parent.add_frame(name=BASE_FRAME, pos=rel.pos, quat=mat_to_quat(rel.rot))
    frame.attach_body(robot_base, prefix, "")

    path_geoms: list[str] = []
    node_geoms: list[str] = []
    axis_geoms: list[str] = []
    if not collision_only:
        path_geoms, node_geoms, axis_geoms = _add_path(
            cell, scene, node_s, path_samples, radius, sites=path_sites
        )

    if not np.all(np.isfinite(cell.stat.center)) or not np.isfinite(cell.stat.extent):
        pts = scene.path.position(np.linspace(0.0, scene.path.length, 64))
        pts = np.vstack([pts, base.pos[None]])
        cell.stat.center = 0.5 * (pts.max(axis=0) + pts.min(axis=0))
        cell.stat.extent = max(float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))), 0.5)

    model = _compile(cell, scene)
    joint_names = [prefix + n for n in scene.robot.joint_names]
    jids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in joint_names]
    site_name = prefix + scene.robot.site
    site_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site_name)
    if min(jids) < 0 or site_id < 0:
        raise RobotModelError(
            f"joints or site {scene.robot.site!r} missing after attaching the robot to the "
            "cell; fix: check the robot's site and base body names"
        )
    jids_arr = np.array(jids, dtype=int)
    cameras = [
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, i)
        for i in range(model.ncam)
        if mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, i)
    ]
    return Workcell(
        spec=cell,
        model=model,
        qpos_adr=model.jnt_qposadr[jids_arr].copy(),
        dof_adr=model.jnt_dofadr[jids_arr].copy(),
        site_id=int(site_id),
        prefix=prefix,
        joint_names=joint_names,
        site_name=site_name,
        base_body=prefix + scene.robot.base_body,
        path_body=PATH_BODY,
        path_geoms=path_geoms,
        node_geoms=node_geoms,
        axis_geoms=axis_geoms,
        cameras=cameras,
        cell_file=config.model,
        mount=config.frame,
        mount_offset=mount_pose.inverse() @ base,
        base=base,
        path_radius=radius,
    )
