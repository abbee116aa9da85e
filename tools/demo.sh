#!/usr/bin/env bash
# Installs what is missing, builds flypath, and runs the main job: renders a short flythrough
# of the bundled scene along the bundled path (every second frame at 640x360, about a minute
# on 2 cores), after validating the path and writing its per-frame cameras.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${FLYPATH_BUILD_DIR:-$root/build}
out=${FLYPATH_DEMO_OUT:-$root/out/demo}
"$root/tools/setup.sh" "$build_dir"

flypath="$build_dir/src/app/flypath"
path="$root/paths/flythrough.yaml"
scene="$root/scenes/demo.yaml"
mkdir -p "$out/frames"
"$flypath" check "$path"
"$flypath" sample "$path" -o "$out/flythrough.csv"
"$flypath" render "$scene" "$path" -o "$out/frames/frame_####.png" --frames 0-144x2 --spp 8 \
  --overwrite
echo
echo "demo: written to $out:"
echo "  frames/frame_0000.png ... frame_0144.png  every second frame of the flythrough"
echo "  flythrough.csv  per-frame cameras (frame,time,t,s,x,y,z,gx,gy,gz,ux,uy,uz,speed)"
if command -v ffmpeg >/dev/null 2>&1; then
  ffmpeg -loglevel error -y -framerate 12 -pattern_type glob -i "$out/frames/frame_*.png" \
    -pix_fmt yuv420p "$out/flythrough.mp4"
  echo "  flythrough.mp4  the frames as a video (12 fps: every second frame of 24 fps)"
fi
