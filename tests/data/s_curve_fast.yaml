# An S-shaped spline at a speed the joint accelerations cannot follow from any placement
# of the floor region (tests/test_workflow.py): the diagnosis gives the duration that the
# best placement's spline allows, and at that duration a placement passes.
name: s_curve_fast
robot:
  model: ../../models/puma560/puma560.xml
  site: tcp
  ik: analytic
path:
  curve:
    type: spline
    waypoints: [[0.0, 0.25, 0.35], [0.1, 0.3, 0.35], [0.15, 0.2, 0.35], [0.2, 0.1, 0.35],
                [0.3, 0.15, 0.35]]
  orientation: {type: fixed, euler_deg: [0.0, 180.0, 0.0], convention: zyz}
speed: {type: constant, duration: 1.5}
tolerance: {position_mm: 0.2, orientation_deg: 0.1}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9}
optimizer:
  method: multistart
  mode: floor
  seed: 0
  samples: 1500
  starts: 4
  floor: {height: 0.0, mount: floor, region: {box: {x: [-0.9, -0.2], y: [-0.6, 0.6]}},
          yaw_deg: [-180, 180]}
