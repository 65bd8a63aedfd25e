# A slow fillet weld on the ABB IRB 2400/10 with its 22 deg bent MIG torch: the inside
# corner between a 10 mm gusset standing on a base plate, 300 mm straight, a 90 deg
# tangent arc of r = 60 mm round the gusset's rounded end, then 200 mm straight
# (line-arc-line). The torch bisects the corner (work angle 45 deg towards the gusset)
# and pushes 10 deg along the travel (tangent law); 6 mm/s (36 cm/min, a 5-6 mm leg),
# tolerance 0.5 mm / 1 deg. No workcell: the plate sits on a 0.5 m table in front of the
# robot, and the fitness checks the robot against itself, its torch and the floor; with
# the wrist free the bent torch can fold back onto the forearm.
name: irb2400_fillet_line_arc
robot:
  model: ../../models/abb_irb2400/irb2400.xml
  site: tcp
  ik: analytic
path:
  curve:
    type: composite
    segments:
      - {type: line, start: [0.8, -0.2, 0.5], end: [1.1, -0.2, 0.5]}
      - {type: arc, center: [1.1, -0.14, 0.5], normal: [0.0, 0.0, 1.0],
         start: [1.1, -0.2, 0.5], angle_deg: 90.0}
      - {type: line, start: [1.16, -0.14, 0.5], end: [1.16, 0.06, 0.5]}
  orientation: {type: tangent, reference_normal: [0.0, 0.0, 1.0], tilt_deg: 45.0,
                travel_deg: 10.0}
speed: {type: constant, speed: 0.006}
tolerance: {position_mm: 0.5, orientation_deg: 1.0}
checks: {sigma_min: 0.001, max_nodes: 128, deviation_checks: 5, deviation_margin: 0.9}
# The base stands on the floor on the weld's outer side of the table; genes x, y, yaw.
optimizer:
  method: multistart
  mode: floor
  seed: 0
  top: 3
  min_distance: 0.1
  floor: {height: 0.0, mount: floor, region: {box: {x: [-0.2, 0.6], y: [-0.8, 0.8]}},
          yaw_deg: [-180, 180]}
