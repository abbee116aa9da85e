#!/usr/bin/env bash
# Benchmark (not a test): the cost of textures and importance-sampled HDRI lighting. Renders
# frame 0 of a 524k-triangle textured glTF scene (tools/bench/gltf_scene.py: base colour,
# metallic-roughness and normal maps, 24 column nodes) under a 1024 x 512 HDRI with a sun,
# beside the same glTF in one untextured material under a constant sky, at 1280x720, 16 spp,
# 4 bounces, with the real binary; prints each render's summary (time per frame, rays, the
# TextureSystem's tile-cache hit rate and memory).
#   tools/bench/gltf_textures.sh [build-dir] [keep-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
flypath=${1:-$root/build}/src/app/flypath
work=${2:-$(mktemp -d)}
[ -n "${2:-}" ] || trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$root/tools/bench/gltf_scene.py" "$work"
for scene in textured untextured; do
  echo "== $scene"
  /usr/bin/time -f "$scene: %e s wall (scene build and render), %M KB peak" \
    "$flypath" render "$work/$scene.yaml" "$work/path.yaml" -o "$work/$scene/frame_####.png" \
    --frames 0 --overwrite 2>&1 | grep -v "^created the folder" || true
done
echo "frames in $work/textured and $work/untextured"
