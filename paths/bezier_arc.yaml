# A single cubic Bezier curve (degree = number of points - 1 = 3), timed uniformly in its
# parameter t: the camera moves faster where the control points are further apart.
description: Cubic Bezier sweep, parameter timing
fps: 24
frames: 96
curve:
  type: bezier
  points:
    - [-12, -8, 1.5]
    - [-4, 10, 3]
    - [6, -10, 5]
    - [12, 6, 2]
timing: parameter
camera:
  fov: 45
