# Your first flythrough: a model on a floor under a sun, exposed automatically.
description: A model on a turntable
render: {width: 640, height: 360, spp: 16, max_bounces: 3, exposure: auto}
materials:
  model: {color: [0.8, 0.6, 0.5], roughness: 0.5}
  floor: {color: [0.5, 0.5, 0.5], roughness: 0.9}
lights:
  - {type: sun, direction: [-1, -0.6, -1.5], intensity: 3, angle: 1}
objects:
  - {type: mesh, name: model, file: meshes/vase.obj, material: model}
  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], size: 40, material: floor}
