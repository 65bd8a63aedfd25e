# An acceleration-bound spline of our own, beside s_curve_paper_puma (another arm, curve,
# base mode and duration): a UR5e on the floor glues a wavy bead (5 waypoints, three
# bends, rising and falling by 50 mm) over a low fixture, 0.2-0.25 m above the floor, the
# nozzle pointing down with a fixed orientation. Written before any search ran on it; the
# duration was then set once from a probe of the limits (docs/search.md): the UR5e's joint
# accelerations (180 deg/s^2, models/ur5e joint_accel_limits) bind on most placements.
name: s_wave_ur5e
robot:
  model: ../../models/ur5e/ur5e.xml
  site: tcp
  ik: analytic
path:
  curve:
    type: spline
    waypoints: [[0.25, -0.35, 0.2], [0.45, -0.2, 0.25], [0.3, 0.0, 0.2], [0.5, 0.15, 0.25],
                [0.35, 0.35, 0.2]]
  orientation: {type: fixed, quat: [0.0, 1.0, 0.0, 0.0]}
speed: {type: constant, duration: 5.0}
tolerance: {position_mm: 0.5, orientation_deg: 0.2}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9}
# The base stands on the floor (z = 0) behind the bead; genes x, y, yaw.
optimizer:
  method: multistart
  mode: floor
  seed: 0
  top: 3
  min_distance: 0.1
  floor: {height: 0.0, mount: floor, region: {box: {x: [-0.4, 0.1], y: [-0.4, 0.4]}},
          yaw_deg: [-180, 180]}
