# The demo flythrough scene for paths/waypoints.yaml: NURBS patches (a grassy terrain, a gold
# torus the camera flies through, a checkered exact sphere), a mesh (meshes/vase.obj, written
# by `flypath tessellate`, glazed in stripes), and primitives (an exact sphere lamp, a sea
# plane), under flypath's own sky (an equirectangular EXR) and a sun. The sky
# and the textures are written by flypath itself: tools/demo_assets.sh.
description: Demo flythrough scene
render: {width: 640, height: 360, spp: 16, max_bounces: 3, seed: 1, seed_mode: animated,
         exposure: auto, shutter: 0.5}
environment: {file: sky.exr}
materials:
  grass: {color: {texture: textures/grass.png}, roughness: 0.9}
  sea: {color: [0.05, 0.15, 0.25], roughness: 0.15}
  gold: {color: [0.95, 0.75, 0.35], metallic: 1, roughness: 0.25}
  clay: {color: {texture: textures/checker.png}, roughness: 0.5}
  glaze: {color: {texture: textures/stripes.png}, roughness: 0.3}
  lamp: {color: [0, 0, 0], emission: [12, 10, 7]}
lights:
  - {type: sun, direction: [-1, -0.4, -1.2], color: [1, 0.96, 0.9], intensity: 3, angle: 0.5}
objects:
  - type: terrain
    name: hills
    origin: [-20, -20, 0]
    size: [40, 40]
    heights:
      - [-0.40, -0.39, -0.37, -0.30, -0.15, 0.04, 0.19, 0.17, 0.00]
      - [-0.07, -0.08, -0.12, -0.13, -0.05, 0.10, 0.19, 0.10, -0.16]
      - [0.16, 0.12, 0.03, -0.04, -0.04, 0.03, 0.06, -0.08, -0.37]
      - [0.19, 0.15, 0.05, -0.07, -0.13, -0.14, -0.17, -0.32, -0.54]
      - [0.02, -0.00, -0.08, -0.18, -0.25, -0.29, -0.34, -0.45, -0.58]
      - [-0.28, -0.29, -0.31, -0.33, -0.34, -0.34, -0.34, -0.37, -0.42]
      - [-0.63, -0.61, -0.56, -0.48, -0.38, -0.28, -0.20, -0.15, -0.14]
      - [-0.90, -0.86, -0.75, -0.59, -0.40, -0.20, -0.04, 0.07, 0.11]
      - [-1.00, -0.95, -0.82, -0.63, -0.40, -0.17, 0.03, 0.16, 0.20]
    tessellation: {tolerance: 0.01}
    material: grass
  - {type: plane, name: sea, point: [0, 0, -0.45], normal: [0, 0, 1], size: 200, material: sea}
  - type: nurbs_torus
    name: ring
    center: [0, 0, 0]
    major_radius: 2.2
    minor_radius: 0.35
    tessellation: {tolerance: 0.002}
    material: gold
    # The camera passes (8.9, 0.16, 2.8) heading +y: stand the ring up across its way.
    transform: {rotate: [90, 0, 0], translate: [8.9, 0.2, 2.8]}
  - {type: nurbs_sphere, name: ball, center: [-1, 3.5, 1.6], radius: 1.4, material: clay,
     tessellation: {tolerance: 0.002}}
  - {type: mesh, name: vase, file: meshes/vase.obj, material: glaze,
     transform: {translate: [2.5, -5.2, -0.3], scale: 0.8}}
  - {type: sphere, name: lamp, center: [-4.5, -5, 3.2], radius: 0.5, material: lamp}
