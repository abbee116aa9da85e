# An exact circular orbit of radius 12 at height 4 around the origin: a rational quadratic
# NURBS circle (nine control points at the corners and edge midpoints of a square, the corners
# weighted sqrt(2)/2, double interior knots), with the camera looking at the centre. Arc-length
# timing makes the orbit constant-speed.
description: NURBS circle orbit looking at the centre
fps: 24
duration: 8
curve:
  type: nurbs
  order: 3
  knots: [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
  points:
    - [12, 0, 4]
    - [12, 12, 4]
    - [0, 12, 4]
    - [-12, 12, 4]
    - [-12, 0, 4]
    - [-12, -12, 4]
    - [0, -12, 4]
    - [12, -12, 4]
    - [12, 0, 4]
  weights: [1, 0.70710678118654757, 1, 0.70710678118654757, 1, 0.70710678118654757, 1, 0.70710678118654757, 1]
timing: arclength
camera:
  fov: 40
  look: {at: [0, 0, 1]}
