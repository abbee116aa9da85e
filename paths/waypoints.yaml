# A timed waypoint flight over the demo scene (scenes/demo.yaml), planned the way a shot is:
# the camera passes through each waypoint at its time (a cubic through the points, the speed
# following the times) and watches a target that moves from the vase to the ring; it zooms in
# on the ring, flies through it while the target swings over to the ball, and ends circling
# the ball.
description: Timed waypoint flight over the demo scene
fps: 24
curve:
  type: interpolate
  parameterization: centripetal
  points:
    - [-13, -12, 4.5]   # high in the south-west, the vase ahead
    - [-4, -10, 2.6]    # past the vase
    - [6.5, -7, 2.8]    # swinging round to line up with the ring
    - [8.9, -2.5, 2.8]  # the ring ahead
    - [8.9, 2.0, 2.8]   # through the ring, heading +y
    - [5.5, 7.5, 3.2]   # out the other side
    - [-1, 9, 2.8]      # toward the ball
    - [-7, 4, 3.6]      # the ball passing on the left
  times: [0, 1.8, 3.4, 4.6, 5.4, 6.6, 8.0, 9.5]
camera:
  up: [0, 0, 1]
  # A thin lens 10 cm across; with no focus given it focuses on the look-at target, so focus
  # pulls from the vase to the ring to the ball as the target moves.
  aperture: 0.05
  fov: [{time: 0, value: 55}, {time: 3.0, value: 32, ease: in_out},
        {time: 4.0, value: 32}, {time: 5.0, value: 60, ease: in_out},
        {time: 9.5, value: 45}]
  look:
    curve:
      type: interpolate
      points:
        - [2.5, -5.2, 0.6]   # the vase
        - [8.9, 0.2, 2.8]    # the ring
        - [-1, 3.5, 1.6]     # the ball, as the camera goes through the ring
      times: [0, 4.0, 6.0]
