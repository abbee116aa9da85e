# An exact torus: a rational quadratic circle (the tube) revolved about z by another, 9 x 9
# rational control points, made by flypath from two radii. Tessellated adaptively: the inner
# side, more curved, gets more triangles than the outer.
description: Exact rational NURBS torus
render: {width: 640, height: 360, spp: 16, max_bounces: 4, background: [0.6, 0.7, 0.9],
         exposure: auto}
materials:
  gold: {color: [0.95, 0.75, 0.35], metallic: 1, roughness: 0.25}
  ground: {color: [0.5, 0.5, 0.5], roughness: 0.9}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3, angle: 0.5}
objects:
  - type: nurbs_torus
    name: torus
    center: [0, 0, 1]
    major_radius: 2
    minor_radius: 0.7
    tessellation: {tolerance: 0.002}
    material: gold
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 40, material: ground}
