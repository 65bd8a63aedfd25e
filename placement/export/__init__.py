"""Exports and the report: the answer in the forms a controller, ROS and a colleague take.

The base frame as pos + quaternion, xyz [mm] + Euler ZYX [deg] and a 4x4 matrix
(:mod:`~placement.export.frames`), the joint trajectory as CSV at a controller's rate
(:mod:`~placement.export.joint_csv`), a fixed joint from ``world`` for ROS
(:mod:`~placement.export.ros`), each by the output's suffix
(:mod:`~placement.export.formats`), and the self-contained HTML report
(:mod:`~placement.export.page`). The layer sits above ``runs`` (the report of a batch
folder reads its summary) and below ``cli``.
"""
