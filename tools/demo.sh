#!/usr/bin/env bash
# Installs what is missing, builds flypath, and runs the main job: renders a short flythrough
# of the bundled scene (flypath's own sky and textures) along the bundled timed waypoint path,
# with depth of field and motion blur (every fourth frame at 512x288 and 6 spp, under a minute
# of rendering on 2 idle cores; the render's time is printed), after validating the path and
# writing its per-frame cameras; then
# writes the path's plot and a contact sheet beside the frames, and an MP4 where ffmpeg is
# installed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${FLYPATH_BUILD_DIR:-$root/build}
out=${FLYPATH_DEMO_OUT:-$root/out/demo}
"$root/tools/setup.sh" "$build_dir"

flypath="$build_dir/src/app/flypath"
path="$root/paths/waypoints.yaml"
scene="$root/scenes/demo.yaml"
"$flypath" check "$path"
"$flypath" sample "$path" -o "$out/flythrough.csv"
# The render's wall and CPU time (bash's `time`, children included: ffmpeg too). On a shared
# machine the CPU seconds / cores estimate the wall time on idle cores.
TIMEFORMAT="demo: rendering took %R s wall, %U s user + %S s system CPU on $(nproc) cores"
if command -v ffmpeg >/dev/null 2>&1; then
  # The video and its frames in one render: every fourth frame plays at 6 fps, in real time.
  time "$flypath" render "$scene" "$path" -o "$out/flythrough.mp4" --keep-frames "$out/frames" \
    --frames 0-228x4 --fps 6 --size 512x288 --spp 6 --overwrite
else
  time "$flypath" render "$scene" "$path" -o "$out/frames/frame_####.png" --frames 0-228x4 \
    --size 512x288 --spp 6 --overwrite
fi
echo "demo: load average $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 minutes) after rendering"
"$flypath" plot "$path" --scene "$scene" -o "$out/flythrough-plot.png"
"$flypath" plot "$path" --scene "$scene" -o "$out/flythrough-view.html"
"$flypath" preview "$scene" "$path" -o "$out/flythrough-sheet.png"
"$flypath" export "$path" --scene "$scene" -o "$out/flythrough-cams.py"
"$flypath" export "$path" --scene "$scene" -o "$out/flythrough-cams.gltf"
echo
echo "demo: written to $out:"
echo "  frames/frame_0000.png ... frame_0228.png  every fourth frame of the flythrough (paths/waypoints.yaml)"
echo "  flythrough.csv  per-frame cameras (frame,time,t,s,x,y,z,gx,gy,gz,ux,uy,uz,speed,fov)"
echo "  flythrough-plot.png   the path: views, speed, gaze, frustums, scene, speed and curvature charts"
echo "  flythrough-sheet.png  contact sheet: 12 evenly spaced frames, fast preview renders"
echo "  flythrough-view.html  the path in 3D in a browser (open it; #frame=40&view=camera looks through the camera)"
echo "  flythrough-cams.py    the cameras for Blender (blender -b --python flythrough-cams.py)"
echo "  flythrough-cams.gltf  the cameras as an animated glTF camera"
if command -v ffmpeg >/dev/null 2>&1; then
  echo "  flythrough.mp4  the frames as a video, H.264 (6 fps: every fourth frame of 24 fps)"
else
  echo "  (no flythrough.mp4: ffmpeg is not installed; apt-get install ffmpeg to get one)"
fi
