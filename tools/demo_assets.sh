#!/usr/bin/env bash
# Writes the demo scene's sky and textures (scenes/sky.exr, scenes/textures/*.png) with flypath
# itself: nothing is downloaded. The files are committed; this regenerates them byte for byte
# (tests/app/asset_commands_test.cpp runs it into a temporary folder and compares).
#   tools/demo_assets.sh [FOLDER]     default: scenes/ of this checkout
# Environment: FLYPATH (default build/src/app/flypath).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
flypath=${FLYPATH:-$root/build/src/app/flypath}
out=${1:-$root/scenes}
# The sun of scenes/demo.yaml shines along [-1, -0.4, -1.2]: toward the sun is elevation
# atan(1.2 / sqrt(1.16)) = 48.09 degrees, azimuth atan2(0.4, 1) = 21.80 degrees.
"$flypath" sky -o "$out/sky.exr" --width 512 --sun-elevation 48.09 --sun-azimuth 21.80 --glow 2 \
  --zenith 0.1,0.25,0.75 --horizon 0.5,0.66,0.95 --ground 0.25,0.36,0.55 -q
# Albedos (linear): a meadow's greens, a terracotta-and-cream checker, a cream-and-cobalt glaze.
"$flypath" texture grass -o "$out/textures/grass.png" --size 512 --cells 8 \
  --color-a 0.2,0.36,0.1 --color-b 0.42,0.55,0.22 --seed 7 -q
"$flypath" texture checker -o "$out/textures/checker.png" --size 256 --cells 8 \
  --color-a 0.85,0.55,0.35 --color-b 0.45,0.2,0.12 -q
"$flypath" texture stripes -o "$out/textures/stripes.png" --size 256 --cells 6 \
  --color-a 0.85,0.85,0.8 --color-b 0.15,0.3,0.65 -q
