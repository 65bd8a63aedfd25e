# The paper-style experiment (Nektarios & Aspragathos 2010, Section 5): the paper-dimension
# PUMA 560 follows a convex 3-D curved path of about 5 m in 5 s (s(t) = t) while the tool
# orientation changes along it. The paper's exact path and weights are not published; this
# helix segment is our stand-in of the same size and kind.
name: paper_puma560
robot:
  model: ../models/puma560_paper/puma560.xml
  site: tcp
  ik: analytic
path:
  curve: {type: helix, center: [0.0, 0.0, 1.0], axis: [0.0, 0.0, 1.0], radius: 1.5,
          pitch: 1.0, turns: 0.527}
  orientation: {type: euler, convention: zyz, start_deg: [0.0, 150.0, 0.0],
                end_deg: [60.0, 130.0, 30.0]}
speed: {type: constant, duration: 5.0}
tolerance: {position_mm: 1.0, orientation_deg: 0.1}
mvr: {wx: [1, 1, 1, 1, 1, 1], wq: [1, 1, 1, 1, 1, 1]}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 3}
# A feasible placement picked by hand from a coarse seeded random search (3,000 candidates);
# `placement optimize` improves on it.
base:
  q_start_deg: [92.979, 114.356, -18.319, 177.452, 50.372, -51.402]
# The open cell for renders: sky, lights, a ground plane far below and a fixture under the
# path (no floor to collide with: the free base may float anywhere).
workcell: {model: ../models/cells/paper_cell.xml}
# `placement optimize` settings: Table 1, simulation 1 (GA, the paper's free base: the genes
# are q_s, the base follows). 200 x 500 = 100,000 fitness evaluations at most.
optimizer: {method: ga, mode: free, population: 200, generations: 500, crossover: 0.7,
            mutation: 0.03, stall: 100, seed: 1, top: 3, min_distance: 0.25}
