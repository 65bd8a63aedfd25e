"""The cell layer: the workcell model a placement is checked and shown in.

Holds :class:`~placement.cell.workcell.WorkcellConfig` and
:func:`~placement.cell.workcell.assemble`: a cell MJCF (or a plain world) with the robot
attached at a base pose and the desired path drawn. The collision checks of the fitness
and the simulation (replay, rendering) both build on it.

May import: ``errors``, ``files``, ``geometry``, ``robot``, ``path``; never a layer above.
"""
