fps: 24
frames: 10
curve: {type: bspline, order: 0, knots: [0, 1], points: [[x]]}
