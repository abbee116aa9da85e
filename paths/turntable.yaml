# Once around the model: an orbit of radius 7 at height 3.5, looking at its middle.
fps: 24
duration: 4
curve: {type: orbit, center: [0, 0, 3.5], radius: 7}
camera: {fov: 40, look: {at: [0, 0, 1.4]}}
