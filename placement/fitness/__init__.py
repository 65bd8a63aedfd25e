"""The fitness layer: what a base placement is scored on and how (Sections 2.3-3, Eq. 3-25).

Holds the :class:`~placement.fitness.problem.Problem` (robot, path, speed law, tolerances,
weights, collision and workcell settings, a stored placement), the bounded-deviation
approximation of Fig. 4 (:mod:`~placement.fitness.approximation`, Eq. 8-16), the MVR and
AMMVR (:mod:`~placement.fitness.mvr`, Eq. 22-23), the serial reference evaluation
(:mod:`~placement.fitness.evaluation`) and its batched twin (:mod:`~placement.fitness.batched`),
the population fitness of Eq. 25 (:mod:`~placement.fitness.evaluators`), collisions along
the motion (:mod:`~placement.fitness.collision`), the spline in time and the moves between
paths (:mod:`~placement.fitness.trajectory`) and the cycle time
(:mod:`~placement.fitness.cycle_time`).

May import: ``errors``, ``files``, ``geometry``, ``robot``, ``path``, ``cell``; never the
search, scene, sim, api, runs or cli layers, nor ``placement`` itself. Modules import the
submodules directly; this package re-exports nothing.
"""
