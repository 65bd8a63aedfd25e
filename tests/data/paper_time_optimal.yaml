# The paper scene (scenes/paper_puma560.yaml, its optimized base) traversed as fast as the
# PUMA's joint speed, acceleration and torque limits allow, at most 1.5 m/s (issue 17).
name: paper_time_optimal
robot:
  model: ../../models/puma560_paper/puma560.xml
  site: tcp
  ik: analytic
path:
  curve: {type: helix, center: [0.0, 0.0, 1.0], axis: [0.0, 0.0, 1.0], radius: 1.5,
          pitch: 1.0, turns: 0.527}
  orientation: {type: euler, convention: zyz, start_deg: [0.0, 150.0, 0.0],
                end_deg: [60.0, 130.0, 30.0]}
speed: {type: time_optimal, max_speed_mm_s: 1500}
tolerance: {position_mm: 1.0, orientation_deg: 0.1}
mvr: {wx: [1, 1, 1, 1, 1, 1], wq: [1, 1, 1, 1, 1, 1]}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9}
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
