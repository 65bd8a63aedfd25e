# A MIG torch on the PUMA 560 welds a lap seam on a flat plate that runs straight for
# 250 mm, then turns 90 deg on a tangent arc of r = 80 mm (a rounded corner of a bracket).
# The torch follows the seam (tangent law): 10 deg push angle along the travel, tool z
# into the plate. 12 mm/s, tolerance 0.1 mm / 0.1 deg. Where the line meets the arc the
# tangent law turns the tool's rate from 0 to 1/r at once, so no placement can follow it
# at constant speed: `placement optimize` exits 1 and names the junction and the fix
# (torch_line_arc_blend_puma.yaml is the same seam with that fix).
name: torch_line_arc_puma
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
  orientation: {type: tangent, reference_normal: [0.0, 0.0, 1.0], travel_deg: 10.0}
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
