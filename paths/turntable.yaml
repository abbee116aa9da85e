# Once around the model: a NURBS circle of radius 7 at height 3.5, looking at its middle.
fps: 24
duration: 4
curve:
  type: nurbs
  order: 3
  knots: [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
  points: [[7, 0, 3.5], [7, 7, 3.5], [0, 7, 3.5], [-7, 7, 3.5], [-7, 0, 3.5],
           [-7, -7, 3.5], [0, -7, 3.5], [7, -7, 3.5], [7, 0, 3.5]]
  weights: [1, 0.7071067811865476, 1, 0.7071067811865476, 1, 0.7071067811865476, 1,
            0.7071067811865476, 1]
camera: {fov: 40, look: {at: [0, 0, 1.4]}}
