"""The fitness of Eq. (25) for a population of candidates, in one call.

``population_fitness`` is what the optimizers call. Two evaluators share it:
``serial`` (the reference: :func:`placement.fitness.evaluation.evaluate_at` per candidate, MuJoCo
kinematics) and ``batched`` (all candidates advance together, see
:mod:`placement.fitness.batched`); a test holds them equal.
"""

from __future__ import annotations

import numpy as np

from placement.fitness.approximation import free_base
from placement.fitness.evaluation import evaluate_at
from placement.geometry.pose import Pose
from placement.robot.kinematics import MujocoKinematics
from placement.scene.scene import Scene

EVALUATORS = ("serial", "batched")


def population_fitness(
    scene: Scene,
    q_start: np.ndarray,
    base: Pose | None = None,
    *,
    evaluator: str = "batched",
) -> np.ndarray:
    """AMMVR, or 0 when infeasible, of each candidate (Eq. 25).

    Args:
        scene: The scene.
        q_start: Start configurations (P, n) [rad].
        base: Per-candidate base poses (pos (P, 3), rot (P, 3, 3)), or None for the free
            base of Fig. 2 (T_base = T_d(0) FK(q_s)^-1).
        evaluator: 'serial' or 'batched'.

    Returns:
        Fitness (P,).
    """
    if evaluator not in EVALUATORS:
        raise ValueError(f"evaluator: unknown {evaluator!r}; fix: use one of {EVALUATORS}")
    q_start = np.atleast_2d(np.asarray(q_start, dtype=float))
    if evaluator == "batched":
        from placement.fitness.batched import batched_fitness

        return batched_fitness(scene, q_start, base)
    kin = MujocoKinematics(scene.robot)
    out = np.zeros(len(q_start))
    for i, q in enumerate(q_start):
        b = free_base(scene.path, kin, q) if base is None else base[i]
        out[i] = evaluate_at(scene, q, b, kinematics=kin, dense=False).fitness
    return out
