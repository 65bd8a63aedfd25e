# An acceleration-bound spline on the paper-dimension PUMA 560: a sealing robot lays an
# S-shaped bead (about 1.5 m of path, two opposite bends) over a horizontal panel in 3.25 s
# (0.48 m/s), the tool pointing down with a fixed orientation. The paper's joint
# acceleration limits (models/puma560_paper, numeric joint_accel_limits) bind: the
# kinematic optimum (highest AMMVR under the node checks only) needs more acceleration than
# the arm has, but placements that pass every check exist (benchmarks/best_known.json).
name: s_curve_paper_puma
robot:
  model: ../../models/puma560_paper/puma560.xml
  site: tcp
  ik: analytic
path:
  curve:
    type: spline
    waypoints: [[-0.55, 1.2, 0.8], [-0.25, 1.4, 0.8], [0.0, 1.1, 0.8], [0.25, 0.8, 0.8],
                [0.55, 1.0, 0.8]]
  orientation: {type: fixed, euler_deg: [0.0, 180.0, 0.0], convention: zyz}
speed: {type: constant, duration: 3.25}
tolerance: {position_mm: 1.0, orientation_deg: 0.1}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9}
# The paper's free base (genes q_s, the base follows), with the default multistart budget.
optimizer: {method: multistart, mode: free, seed: 0, top: 3, min_distance: 0.25}
