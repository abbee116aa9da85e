# An exact sphere of radius 1 as one rational NURBS patch: a rational quadratic semicircle
# (5 points, from the south pole to the north pole) revolved about z by the rational quadratic
# full circle (9 points). Every point of the surface lies on the sphere; the patch degenerates
# at the poles, where flypath takes the normal's limit from inside the patch.
description: Exact rational NURBS sphere on a ground plane
render: {width: 640, height: 360, spp: 16, max_bounces: 4, background: [0.6, 0.7, 0.9],
         exposure: auto}
materials:
  clay: {color: [0.8, 0.45, 0.3], roughness: 0.5}
  ground: {color: [0.5, 0.5, 0.5], roughness: 0.9}
lights:
  - {type: sun, direction: [-1, -0.5, -2], color: [1, 0.97, 0.9], intensity: 3, angle: 0.5}
objects:
  - type: nurbs_patch
    name: sphere
    order: [3, 3]             # quadratic around (u) and along the meridian (v)
    knots_u: [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
    knots_v: [0, 0, 0, 1, 1, 2, 2, 2]
    points:                   # 9 rows along u (around z), 5 points each along v (pole to pole)
      - [[0, 0, -1], [1, 0, -1], [1, 0, 0], [1, 0, 1], [0, 0, 1]]
      - [[0, 0, -1], [1, 1, -1], [1, 1, 0], [1, 1, 1], [0, 0, 1]]
      - [[0, 0, -1], [0, 1, -1], [0, 1, 0], [0, 1, 1], [0, 0, 1]]
      - [[0, 0, -1], [-1, 1, -1], [-1, 1, 0], [-1, 1, 1], [0, 0, 1]]
      - [[0, 0, -1], [-1, 0, -1], [-1, 0, 0], [-1, 0, 1], [0, 0, 1]]
      - [[0, 0, -1], [-1, -1, -1], [-1, -1, 0], [-1, -1, 1], [0, 0, 1]]
      - [[0, 0, -1], [0, -1, -1], [0, -1, 0], [0, -1, 1], [0, 0, 1]]
      - [[0, 0, -1], [1, -1, -1], [1, -1, 0], [1, -1, 1], [0, 0, 1]]
      - [[0, 0, -1], [1, 0, -1], [1, 0, 0], [1, 0, 1], [0, 0, 1]]
    weights:
      - [1, 0.7071067811865476, 1, 0.7071067811865476, 1]
      - [0.7071067811865476, 0.5, 0.7071067811865476, 0.5, 0.7071067811865476]
      - [1, 0.7071067811865476, 1, 0.7071067811865476, 1]
      - [0.7071067811865476, 0.5, 0.7071067811865476, 0.5, 0.7071067811865476]
      - [1, 0.7071067811865476, 1, 0.7071067811865476, 1]
      - [0.7071067811865476, 0.5, 0.7071067811865476, 0.5, 0.7071067811865476]
      - [1, 0.7071067811865476, 1, 0.7071067811865476, 1]
      - [0.7071067811865476, 0.5, 0.7071067811865476, 0.5, 0.7071067811865476]
      - [1, 0.7071067811865476, 1, 0.7071067811865476, 1]
    tessellation: {tolerance: 0.001}
    material: clay
    transform: {translate: [0, 0, 1]}
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 40, material: ground}
