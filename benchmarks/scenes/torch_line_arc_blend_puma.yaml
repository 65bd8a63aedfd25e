# The seam of torch_line_arc_puma.yaml with the fix its diagnosis names: the torch's
# orientation is blended across the line-arc junction over 20 mm (orientation blend_mm,
# as a robot controller's zone blends the tool frame), so its rate no longer jumps.
name: torch_line_arc_blend_puma
robot:
  model: ../../models/puma560/puma560.xml
  site: tcp
  ik: analytic
path:
  curve:
    type: composite
    segments:
      - {type: line, start: [0.35, -0.25, 0.05], end: [0.35, 0.0, 0.05]}
      - {type: arc, center: [0.43, 0.0, 0.05], normal: [0.0, 0.0, -1.0],
         start: [0.35, 0.0, 0.05], angle_deg: 90.0}
  orientation: {type: tangent, reference_normal: [0.0, 0.0, 1.0], travel_deg: 10.0, blend_mm: 20}
speed: {type: constant, speed: 0.012}
tolerance: {position_mm: 0.1, orientation_deg: 0.1}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9}
# The base stands on the floor (z = -0.6 m, the plate on a 0.6 m table) beside the plate;
# no workcell: collisions of the robot with itself, its tool and the floor.
optimizer:
  method: multistart
  mode: floor
  seed: 0
  top: 3
  min_distance: 0.1
  floor: {height: -0.6, mount: floor, region: {box: {x: [-0.4, 0.2], y: [-0.6, 0.6]}},
          yaw_deg: [-180, 180]}
