# A cubic open B-spline flythrough: the standard knot vector makes the camera start at the
# first control point and end at the last; it eases in and out along the curve and looks
# along its velocity. Over the demo scene it passes the vase, flies through the ring heading
# +y, comes back past the ball and ends heading for the lamp.
description: Cubic B-spline flythrough over the demo scene
fps: 24
duration: 6
curve:
  type: bspline
  order: 4
  knots: standard
  points:
    - [-14, -10, 3]
    - [-6, -12, 2.5]
    - [4, -9, 2]
    - [10, -2, 2.5]
    - [8, 6, 3.5]
    - [0.5, 8, 3.6]
    - [-5, -1, 3]
timing: arclength
easing: in_out
camera:
  fov: 50
  up: [0, 0, 1]
  look: velocity
