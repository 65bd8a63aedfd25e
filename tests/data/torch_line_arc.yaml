# A torch along a line that runs into a tangent arc (r = 100 mm), the tool following the
# seam (tangent law): at the join the orientation's rate jumps from 0 to 1/r, which no
# placement can follow at constant speed (tests/test_workflow.py). Add blend_mm to the
# orientation to blend the turn over that length.
name: torch_line_arc
robot:
  model: ../../models/puma560/puma560.xml
  site: tcp
  ik: analytic
path:
  curve:
    type: composite
    segments:
      - {type: line, start: [0.0, 0.2, 0.4], end: [0.15, 0.2, 0.4]}
      - {type: arc, center: [0.15, 0.1, 0.4], normal: [0.0, 0.0, -1.0],
         start: [0.15, 0.2, 0.4], angle_deg: 90.0}
  orientation: {type: tangent, reference_normal: [0.0, 0.0, 1.0], travel_deg: 10.0}
speed: {type: constant, duration: 4.0}
tolerance: {position_mm: 0.1, orientation_deg: 0.1}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9}
optimizer:
  method: multistart
  mode: floor
  seed: 0
  samples: 1500
  starts: 4
  floor: {height: 0.0, mount: floor, region: {box: {x: [-0.9, -0.2], y: [-0.6, 0.6]}},
          yaw_deg: [-180, 180]}
