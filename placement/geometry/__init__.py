"""The geometry layer: rotations and rigid poses, batched over leading axes.

Holds :mod:`~placement.geometry.rotations` (quaternions w-first, rotation matrices,
rotation vectors, Euler sequences, slerp) and :class:`~placement.geometry.pose.Pose`.
The bottom layer above the leaves.

May import: numpy and ``placement.errors`` only. Modules import the submodules directly;
this package re-exports nothing.
"""
