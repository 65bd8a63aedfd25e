"""The runs layer: many optimizations at once, each reading a scene file and writing results.

Holds :mod:`~placement.runs.batch` (scenes x methods x seeds on a local pool or Dask),
:mod:`~placement.runs.paper` (Table 1 of the paper re-run) and the placement map of a
floor-mode scene: :mod:`~placement.runs.placement_map` (the run), with its grid
(:mod:`~placement.runs.map_grid`), its lazy collision screen
(:mod:`~placement.runs.map_screen`) and its result file (:mod:`~placement.runs.map_result`).

May import: every layer up to ``api`` (``placement.api`` included); never ``cli``.
Modules import the submodules directly; this package re-exports nothing.
"""
