# The scene of RenderLens.ShutterZeroAndPinholeFramesAreTodaysByteForByte: rendered by flypath
# before depth of field and motion blur existed (commit fd8f34f) into f_###.exr (generate.sh).
render: {width: 48, height: 27, spp: 4, max_bounces: 2, background: [0.5, 0.6, 0.8], seed: 3}
materials:
  clay: {color: [0.8, 0.5, 0.3], roughness: 0.6}
  gold: {color: [0.95, 0.75, 0.35], metallic: 1, roughness: 0.25}
  lamp: {color: [0, 0, 0], emission: [6, 5, 4]}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: clay}
  - {type: sphere, center: [2, 1, 0.5], radius: 0.5, material: gold}
  - {type: sphere, center: [-1.5, 1.5, 0.4], radius: 0.4, material: lamp}
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 40}
