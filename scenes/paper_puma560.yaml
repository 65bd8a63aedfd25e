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
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9}
# A feasible placement picked by hand from a coarse seeded random search (3,000 candidates);
# `placement optimize` improves on it.
base:  # written by `placement optimize` (multistart, free mode)
  # q_start in deg: [120.5762, 111.3704, -31.5204, 162.4815, 45.7619, -46.0047]; stored in rad, exact
  q_start: [2.104451949569572, 1.9437797490523332, -0.5501340245358026, 2.8358369040680547, 0.798695916513062, -0.8029332558939828]
  pos: [-0.8256718349993011, 0.20830516405869304, 5.4412959021908485]
  quat: [0.4270119176030593, 0.7929707933487314, 0.4208806690776559, 0.1082478892061481]
  branch: left-up-noflip
  ammvr: 1.797714723239301
  method: multistart
  seed: 1
  date: '2026-12-15T20:42:51+00:00'
# The open cell for renders: sky, lights, a ground plane far below and a fixture under the
# path (no floor to collide with: the free base may float anywhere).
workcell: {model: ../models/cells/paper_cell.xml}
# `placement optimize` settings: the default multistart search over the paper's free base
# (the genes are q_s, the base follows): 20,000 samples, 20 local CMA-ES runs of at most 80
# iterations (about 34,000 evaluations, the defaults for 6 genes). The paper's GA: `placement paper` (Table 1), or
# method: ga here.
optimizer: {method: multistart, mode: free, seed: 1, top: 3, min_distance: 0.25}
history:  # earlier base: sections, oldest first
- replaced: '2026-12-12T08:23:14+00:00'
  base: {q_start_deg: [92.979, 114.356, -18.319, 177.452, 50.372, -51.402]}
- replaced: '2026-12-15T20:42:51+00:00'
  base: {q_start: [-0.6933568367410535, 1.3985426059970525, -2.6952749635580053, -3.058198277833308, -0.8180421876930716, 1.5699657216397047], pos: [-0.7730278498971312, -0.021365029091132914, 5.499583395947849], quat: [0.3334117971110717, 0.8581129052479949, 0.3563348971977545, 0.1597005210795411], branch: right-up-flip, ammvr: 1.6817790843354918, method: ga, seed: 1, date: '2026-12-12T08:23:14+00:00'}
