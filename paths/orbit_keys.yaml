# An orbit preset over the demo scene (scenes/demo.yaml): one exact circle around the ball
# (a closed loop: 8 s, 192 frames, frame 192 would be frame 0 again), looking at a target
# that drifts between the ball and the ring and back, with a slow zoom in and out.
description: Orbit around the ball with a moving target
fps: 24
duration: 8
curve: {type: orbit, center: [-1, 3.5, 3.5], radius: 9, axis: [0, 0, 1], turns: 1,
        start_angle: -90}
camera:
  fov: [{time: 0, value: 50}, {time: 4, value: 35, ease: in_out}, {time: 8, value: 50, ease: in_out}]
  look:
    curve:
      type: interpolate
      closed: true
      points: [[-1, 3.5, 1.6], [4, 1.5, 2.2], [8.9, 0.2, 2.8], [3, 3, 1.8]]
      times: [0, 2, 4, 6, 8]
