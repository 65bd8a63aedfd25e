"""The search layer: the optimal location search of Section 4 over a base mode.

Holds the base modes (:mod:`~placement.search.base_modes`: how a decision vector becomes
base poses and start configurations), the engines (:mod:`~placement.search.multistart`,
the default; Goldberg's GA, :mod:`~placement.search.ga`; differential evolution,
:mod:`~placement.search.de`), what they share (:mod:`~placement.search.engine`: the
checked fitness call, the record of a run, :class:`~placement.search.engine.SearchResult`)
and :func:`~placement.search.optimize.optimize` with its settings.

May import: ``errors``, ``files``, ``geometry``, ``robot``, ``path``, ``cell``,
``fitness``; never ``scene`` (the search knows no files), ``sim``, ``api``, ``runs``,
``cli`` nor ``placement`` itself. Modules import the submodules directly; this package
re-exports nothing.
"""
