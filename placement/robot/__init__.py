"""The robot layer: the arm's model, its kinematics and its inverse kinematics.

Holds :class:`~placement.robot.model.Robot` (an MJCF or a completed URDF,
:mod:`~placement.robot.urdf`: joints, ranges, speed limits, the TCP site), forward
kinematics and Jacobians (:mod:`~placement.robot.kinematics`), the closed-form IK families
(:mod:`~placement.robot.closed_form`, :mod:`~placement.robot.puma`,
:mod:`~placement.robot.opw`, :mod:`~placement.robot.ur`) and damped Newton IK, serial and
batched (:mod:`~placement.robot.ik`).

May import: ``errors``, ``files``, ``geometry``; never a layer above. Modules import the
submodules directly; this package re-exports nothing.
"""
