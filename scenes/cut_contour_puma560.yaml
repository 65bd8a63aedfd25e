# A laser-cutting contour (a scene of our own, for the search benchmark): the real PUMA 560,
# upright on the floor, cuts a round hole of 200 mm in a sheet on a table 0.4 m high, 300 deg
# of it in one pass at 30 mm/s, the beam down the tool z axis with a 5 deg travel angle,
# 0.2 mm / 0.05 deg. No cell: the plain world of the replay (ground plane).
name: cut_contour_puma560
robot:
  model: ../models/puma560/puma560.xml
  site: tcp
  ik: analytic
path:
  curve: {type: arc, center: [0.0, 0.0, 0.4], normal: [0.0, 0.0, 1.0], start: [0.1, 0.0, 0.4],
          angle_deg: 300.0}
  orientation: {type: tangent, reference_normal: [0.0, 0.0, 1.0], tilt_deg: 0.0,
                travel_deg: 5.0}
speed: {type: constant, speed: 0.03}
tolerance: {position_mm: 0.2, orientation_deg: 0.05}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9,
         mvr_tolerance: 0.01}
# The base stands on the floor within 1 m of the hole, on the side away from the table's
# far edge (x < -0.25 m); genes x, y, yaw.
optimizer:
  method: multistart
  mode: floor
  seed: 0
  top: 3
  min_distance: 0.1
  floor: {height: 0.0, mount: floor, region: {box: {x: [-1.0, -0.25], y: [-0.6, 0.6]}},
          yaw_deg: [-180, 180]}
base:  # written by `placement optimize` (multistart, floor mode)
  # q_start (IK at X_d(0) on the branch) in deg: [18.7669, 180.9453, -80.3808, -175.6069, -81.9276, 59.7652]
  pos: [-0.7222273842585758, 0.2752140483375384, 0.0]
  quat: [0.4090465432643451, 0.0, 0.0, 0.9125135206907842]
  branch: left-up-flip
  ammvr: 0.8140459697971324
  method: multistart
  seed: 0
  date: '2026-12-15T20:42:59+00:00'
