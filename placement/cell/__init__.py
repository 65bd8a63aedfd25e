"""The workcell model: a cell MJCF (or a plain world) with the robot attached at a base pose
and the desired path drawn. The collision checks of the fitness and the simulation (replay,
rendering) both build on :func:`placement.cell.workcell.assemble`."""
