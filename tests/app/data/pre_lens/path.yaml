# The path of RenderLens.ShutterZeroAndPinholeFramesAreTodaysByteForByte (see scene.yaml).
fps: 10
frames: 6
curve:
  type: bezier
  points: [[-8, -6, 2], [-2, -8, 2], [4, -6, 2.5]]
camera: {fov: [{time: 0, value: 45}, {time: 0.5, value: 35}], look: {at: [0, 0, 1]}}
