# A vertical loop, like a roller coaster's: the camera flies along +x, pulls up through the
# vertical, passes inverted over the top and comes out sideways offset. The up vector is
# carried along the loop (rotation-minimizing), so it never flips where the gaze is vertical.
description: Vertical loop with a sideways exit
fps: 30
duration: 8
curve:
  type: bspline
  order: 4
  points:
    - [-30, 0, 3]
    - [-15, 0, 3]
    - [0, 0, 3]
    - [10, 0, 6]
    - [12, 1, 16]
    - [0, 2, 24]
    - [-12, 3, 16]
    - [-10, 4, 6]
    - [0, 5, 3]
    - [15, 6, 3]
    - [30, 6, 3]
timing: arclength
camera:
  fov: 60
  up: [0, 0, 1]
