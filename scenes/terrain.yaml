# A NURBS terrain: a bicubic B-spline patch over a 40 x 40 square whose control points sit on
# a regular grid at the given heights (rows along x, heights along y). The surface
# approximates the heights smoothly; flat parts get few triangles, hills many.
description: Bicubic NURBS terrain
render: {width: 640, height: 360, spp: 16, max_bounces: 4, background: [0.6, 0.7, 0.9],
         exposure: auto}
materials:
  grass: {color: [0.3, 0.5, 0.2], roughness: 0.9}
lights:
  - {type: sun, direction: [-1, -0.3, -1.2], intensity: 3, angle: 0.5}
objects:
  - type: terrain
    name: hills
    origin: [-20, -20, 0]
    size: [40, 40]
    heights:
      - [-0.50, -0.50, -0.49, -0.49, -0.50, -0.50, -0.50, -0.50, -0.50]
      - [0.35, 0.30, 0.13, -0.14, -0.47, -0.81, -1.09, -1.27, -1.33]
      - [0.96, 0.93, 0.68, 0.23, -0.37, -0.97, -1.46, -1.78, -1.89]
      - [1.20, 1.33, 1.20, 0.69, -0.08, -0.87, -1.48, -1.85, -1.97]
      - [1.06, 1.51, 1.69, 1.29, 0.42, -0.49, -1.12, -1.45, -1.56]
      - [0.55, 1.32, 1.88, 1.71, 0.89, 0.02, -0.51, -0.73, -0.79]
      - [-0.28, 0.58, 1.35, 1.46, 0.94, 0.38, 0.11, 0.07, 0.08]
      - [-1.18, -0.50, 0.23, 0.58, 0.53, 0.45, 0.53, 0.68, 0.75]
      - [-1.72, -1.32, -0.77, -0.31, 0.00, 0.30, 0.63, 0.90, 1.00]
    tessellation: {tolerance: 0.01}
    material: grass
