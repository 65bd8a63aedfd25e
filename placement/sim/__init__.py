"""The simulation layer: placements replayed, checked, rendered and drawn in MuJoCo.

Holds the validation (:mod:`~placement.sim.validate`: the spline replayed and servoed, its
checks, one path or a cell of several), offscreen videos and posters
(:mod:`~placement.sim.render`, with the OpenGL backend chosen in :mod:`~placement.sim.gl`),
the paper's figures (:mod:`~placement.sim.plots`) and the placement-map figure
(:mod:`~placement.sim.map_plot`).

May import: every layer up to ``scene``; never ``api``, ``runs``, ``cli`` nor
``placement`` itself. Modules import the submodules directly; this package re-exports
nothing.
"""
