# The hand-written URDF arm of tests/data/arm6.urdf (solved by damped Newton), a 100 mm
# tool on the flange pointing along the flange's x axis. It traces a circle of 80 mm
# radius 0.15 m above its base plane at 50 mm/s, the tool pointing down.
name: arm6_urdf
robot:
  model: arm6.urdf
  ik: newton
  tcp: {link: link6, pos: [0.1, 0.0, 0.0], quat: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
path:
  curve: {type: arc, center: [0.35, 0.0, 0.15], normal: [0.0, 0.0, 1.0], start: [0.43, 0.0, 0.15],
          angle_deg: 270.0}
  orientation: {type: fixed, quat: [0.0, 1.0, 0.0, 0.0]}
speed: {type: constant, speed: 0.05}
tolerance: {position_mm: 0.5, orientation_deg: 0.2}
base: {pos: [0.0, 0.0, 0.0], quat: [1.0, 0.0, 0.0, 0.0]}
