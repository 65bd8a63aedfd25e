"""The scene layer: scene files read into objects, results and placements written back.

Holds :class:`~placement.scene.scene.Scene` (a ``Problem`` plus its ``optimizer:``
settings), the YAML 1.2 reader (:mod:`~placement.scene.yaml_file`), the field reader every
section uses (:mod:`~placement.scene.fields`), one module per section
(:mod:`~placement.scene.path_section`, :mod:`~placement.scene.speed_section`,
:mod:`~placement.scene.cell_section`, :mod:`~placement.scene.optimizer_section`), the
problem digest (:mod:`~placement.scene.digest`), result files
(:mod:`~placement.scene.result`) and the write-back (:mod:`~placement.scene.writeback`).

May import: ``errors``, ``files``, ``geometry``, ``robot``, ``path``, ``cell``,
``fitness``, ``search``; never ``sim``, ``api``, ``runs``, ``cli`` nor ``placement``
itself. Modules import the submodules directly; this package re-exports nothing.
"""
