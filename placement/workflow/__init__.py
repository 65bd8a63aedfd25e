"""The workflow layer: search, then validate, then the best passing placement, in one place.

Above ``sim`` (it replays candidates with :func:`placement.sim.validate.validate`) and below
``api`` (:func:`placement.api.optimize` calls it, as do each batch job of
:mod:`placement.runs.batch` and ``placement optimize``). It may import every layer below it
(errors, geometry, robot, path, cell, fitness, search, scene, sim), never ``api``, ``runs``
or ``cli``.

- :mod:`placement.workflow.solve`: :func:`~placement.workflow.solve.solve` (search, then
  validate the best, then the best passing placement of another basin) and its
  :class:`~placement.workflow.solve.Verdict`;
- :mod:`placement.workflow.diagnosis`: when no placement passes, what binds, where on the
  path and what to change (a longer duration, or a blend at a junction where the path's
  rate jumps).
"""
