# A surface of revolution: a vase, its profile a clamped cubic B-spline in the (r, z) plane
# (r the distance from the z axis) revolved about z. The first profile point lies on the axis
# and closes the base.
description: Surface of revolution (a vase)
render: {width: 640, height: 360, spp: 16, max_bounces: 4, background: [0.6, 0.7, 0.9],
         exposure: auto}
materials:
  glaze: {color: [0.2, 0.35, 0.7], roughness: 0.3}
  ground: {color: [0.5, 0.5, 0.5], roughness: 0.9}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3, angle: 0.5}
objects:
  - type: revolution
    name: vase
    profile:
      order: 4
      knots: standard
      points: [[0, 0], [0.6, 0], [0.9, 0.1], [1.2, 0.7], [1.1, 1.6], [0.5, 2.2], [0.55, 2.8], [0.8, 3.1]]
    tessellation: {tolerance: 0.002}
    material: glaze
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 40, material: ground}
