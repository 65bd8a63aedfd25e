# A realistic cell: the real PUMA 560 with a 150 mm torch welds the upper third of a
# circumferential seam (120 deg) around a horizontal 4" pipe (OD 114.3 mm, axis along y),
# at 12 mm/s, tolerance 0.1 mm / 0.1 deg. The torch points at the pipe axis with a
# 10 deg push angle. The full 360 deg seam is out of the wrist's range (q5 +-100 deg)
# from any fixed base: real cells weld it in segments or turn the pipe on a positioner.
name: pipe_weld_puma560
robot:
  model: ../models/puma560/puma560.xml
  site: tcp
  ik: analytic
path:
  curve: {type: arc, center: [0.55, 0.0, 0.30], normal: [0.0, -1.0, 0.0],
          start: [0.55, 0.0, 0.35715], angle_deg: 120.0}
  # Frenet normal points at the pipe axis; tool z = -n, so tilt 180 deg aims it inward.
  orientation: {type: tangent, use_frenet: true, tilt_deg: 180.0, travel_deg: 10.0}
speed: {type: constant, duration: 10.0}
tolerance: {position_mm: 0.1, orientation_deg: 0.1}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9,
         mvr_tolerance: 0.01}
base:  # written by `placement optimize` (multistart, floor mode)
  # q_start (IK at X_d(0) on the branch) in deg: [-103.2855, 8.7622, -120.2866, 8.9702, -73.7711, 56.6466]
  pos: [0.040468827726732215, -0.6317851602609242, 0.0]
  quat: [0.14916709316161927, 0.0, 0.0, 0.9888120035263087]
  branch: right-up-flip
  ammvr: 0.44207342457875803
  method: multistart
  seed: 0
  date: '2026-12-15T20:42:55+00:00'
# The welding cell for renders (pipe, stands, clamps, wall, cameras); the robot hangs
# below the cell's robot_mount site, at the base pose above.
workcell: {model: ../models/cells/pipe_cell.xml, frame: robot_mount}
# Collision-aware fitness: a placement whose motion (nodes and 8 points per segment) touches
# the cell (pipe, stands, toggle clamp, wall, floor) or the robot itself is infeasible.
collisions: {enabled: true, samples_per_segment: 8, margin: 0.0}
# `placement optimize`: the base stands upright on the floor (z = 0) in front of the pipe,
# clear of the fixture plate (x 0.41..0.69 m) and the wall (x >= 0.76 m); genes x, y, yaw.
optimizer:
  method: multistart
  mode: floor
  seed: 0
  top: 3
  min_distance: 0.1
  floor: {height: 0.0, mount: floor, region: {box: {x: [-0.5, 0.3], y: [-0.9, -0.3]}},
          yaw_deg: [-180, 180]}
history:  # earlier base: sections, oldest first
- replaced: '2026-12-12T08:23:35+00:00'
  base: {pos: [0.0, -0.6, 0.0], quat: [0.9238795325112867, 0.0, 0.0, 0.3826834323650898]}
- replaced: '2026-12-15T20:42:55+00:00'
  base: {pos: [0.03435225049353638, -0.6273096156799376, 0.0], quat: [0.7717665919425871, 0.0, 0.0, 0.635905910934412], branch: right-up-flip, ammvr: 0.43629892224173406, method: ga, seed: 0, date: '2026-12-12T08:23:35+00:00'}
