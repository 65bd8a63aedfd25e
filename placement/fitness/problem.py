"""The path-following problem a base placement is scored on.

A :class:`Problem` gathers what the fitness of Eq. (25) needs: the robot and its IK, the
6-D path X_d(s) with its speed law s(t), the tolerances and checks of the approximation
(Fig. 4, Eq. 10-16), the MVR weights (Eq. 22), the collision settings and the workcell the
robot stands in, and the placement under study. The scene file is one way to build it
(:class:`placement.scene.scene.Scene` extends it with the file's other sections); scripts
may build one directly. Everything in the fitness, search and simulation layers reads a
problem, never a file.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from placement.cell.workcell import WorkcellConfig, has_collision_geometry
from placement.errors import NoPlacementError
from placement.fitness.approximation import ApproximationOptions, Tolerance
from placement.fitness.mvr import MvrWeights
from placement.path.path import ToolPath
from placement.path.speed_law import SpeedLaw
from placement.robot.ik import ClosedFormIK, analytic_ik
from placement.robot.model import Robot

IK_SOLVERS = ("analytic", "newton")
"""``analytic``: the closed form of the arm's family; ``newton``: damped Newton, any arm."""


@dataclass(frozen=True)
class Placement:
    """A base placement under study.

    Attributes:
        q_start: Start configuration q_s [rad] (the free base of Fig. 2 follows), or None.
        pos: Base position [m], or None.
        quat: Base orientation (w, x, y, z), or None.
        branch: IK branch name used with a pose and no q_s, or None for the best.
    """

    q_start: np.ndarray | None = None
    pos: np.ndarray | None = None
    quat: np.ndarray | None = None
    branch: str | None = None

    @property
    def given(self) -> bool:
        """Whether a q_s or a base pose is set."""
        return self.q_start is not None or self.pos is not None


@dataclass(frozen=True)
class CollisionOptions:
    """How the motion is checked for contacts (robot vs cell, robot vs itself, robot vs floor).

    These are the defaults of the scene's ``collisions:`` section (one source: the scene
    reader takes every default from here). Contacts are checked by default, with or
    without a workcell: the robot against itself and its tool, against the floor it
    stands on (without a workcell: the plane under its base, see
    :mod:`placement.fitness.collision`) and against the cell's collision geoms.

    The verdict is that of the full check of :mod:`placement.fitness.collision`: the
    nodes, ``samples_per_segment - 1`` spline points between each pair, and the spline at
    every instant the validation replays collisions (every 5 ms); the fitness reaches it
    by a screen that clears a configuration only by a lower bound of its clearance and
    sends every other to MuJoCo (:mod:`placement.fitness.collision_screen`).

    Attributes:
        enabled: Reject placements whose motion touches the cell, the floor or the robot
            itself (False: collision-blind, as in the paper).
        samples_per_segment: Spline points per segment in the full check (nodes
            included), besides the replay instants.
        margin: Penetration depth tolerated [m] (0: any touching contact counts).
    """

    enabled: bool = True
    samples_per_segment: int = 8
    margin: float = 0.0


@dataclass(frozen=True)
class Problem:
    """A robot, a path and the rules its placement is scored by.

    Attributes:
        name: A short name (reports, file names).
        file: The file it was read from (messages; relative paths), or a stand-in.
        robot: The arm.
        ik: 'analytic' or 'newton' (:data:`IK_SOLVERS`).
        path: The desired 6-D path X_d(s).
        speed_law: s(t) along the path.
        weights: W_x and W_q of the MVR (Eq. 22).
        options: The approximation's tolerances and checks; ``options.tolerance`` is the
            one tolerance of the problem.
        placement: The placement under study (may be empty).
        collisions: Collision settings (default :class:`CollisionOptions`: checked), or
            None (collision-blind, as in the paper).
        workcell: The cell the robot stands in (default: a plain world).
        other_paths: Further paths the same base serves, each a single-path problem (same
            robot, weights, collisions and cell; its own path, speed law, options, name and
            placement branch). The fitness of a base is then the smallest AMMVR over all
            paths, each on its best branch, and 0 if any path is infeasible.
        path_name: The name of this problem's path in a multi-path scene (else None).
    """

    name: str
    file: Path
    robot: Robot
    ik: str
    path: ToolPath
    speed_law: SpeedLaw
    weights: MvrWeights
    options: ApproximationOptions
    placement: Placement = field(default_factory=Placement)
    collisions: CollisionOptions | None = field(default_factory=CollisionOptions)
    workcell: WorkcellConfig = field(default_factory=WorkcellConfig)
    other_paths: tuple[Problem, ...] = ()
    path_name: str | None = None

    def require_placement(self, role: str = "evaluate", alternative: str = "a result file") -> None:
        """Raises when the problem has no placement (the one check and message).

        Args:
            role: What the placement is needed for ('evaluate', 'validate', 'render').
            alternative: The other way to give one (a result file, a q_start argument).

        Raises:
            NoPlacementError: Neither a q_s nor a base pose is set.
        """
        if not self.placement.given:
            raise NoPlacementError(
                f"{self.file}: base: the scene has no placement to {role}; fix: add base: "
                f"q_start_deg (or pos and quat), or give {alternative}"
            )

    @property
    def label(self) -> str:
        """The path's name in a multi-path scene, else the problem's name."""
        return self.path_name or self.name

    @cached_property
    def paths(self) -> tuple[Problem, ...]:
        """Every path the base serves, as single-path problems, this one's first."""
        if not self.other_paths:
            return (self,)
        return (dataclasses.replace(self, other_paths=()), *self.other_paths)

    @cached_property
    def closed_form(self) -> ClosedFormIK | None:
        """The arm's closed-form IK when ``ik`` is 'analytic', else None."""
        return analytic_ik(self.robot) if self.ik == "analytic" else None

    @property
    def branches(self) -> tuple[str, ...]:
        """Names of the closed-form branches (empty for Newton: one branch by continuity)."""
        ik = self.closed_form
        return () if ik is None else ik.branches

    @property
    def tolerance(self) -> Tolerance:
        """Delta P_max [m] and Delta O_max [rad] (Eq. 10-12), i.e. ``options.tolerance``."""
        return self.options.tolerance

    @property
    def collision_checked(self) -> bool:
        """Whether the fitness checks contacts."""
        return self.collisions is not None and self.collisions.enabled

    @property
    def collisions_disabled(self) -> bool:
        """Whether contacts are switched off explicitly (``collisions: {enabled: false}``)
        although the workcell has collision geometry: the fitness ignores a cell the
        robot can hit (worth one warning). Reads the cell MJCF when collisions are off
        and a cell is given (a few ms)."""
        if self.collisions is None or self.collisions.enabled or self.workcell.model is None:
            return False
        return has_collision_geometry(self.workcell)
