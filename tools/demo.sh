#!/usr/bin/env bash
# Installs what is missing, builds flypath, and runs the main job on the bundled scene and path.
# The renderer is not wired up yet (see the README's status), so for now the demo validates
# and samples the bundled flythrough path and tessellates the bundled scene; it renders nothing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${FLYPATH_BUILD_DIR:-$root/build}
out=${FLYPATH_DEMO_OUT:-$root/out/demo}
"$root/tools/setup.sh" "$build_dir"

flypath="$build_dir/src/app/flypath"
path="$root/paths/flythrough.yaml"
scene="$root/scenes/demo.yaml"
mkdir -p "$out"
"$flypath" check "$path"
"$flypath" sample "$path" -o "$out/flythrough.csv"
"$flypath" sample "$path" -o "$out/flythrough.json"
"$flypath" tessellate "$scene" -o "$out/demo_scene.obj"
echo
echo "demo: written to $out:"
echo "  flythrough.csv   per-frame cameras of $path (frame,time,t,s,x,y,z,gx,gy,gz,ux,uy,uz,speed)"
echo "  flythrough.json  the same plus the path's summary"
echo "  demo_scene.obj   every object of $scene as triangles (open it in any mesh viewer)"
echo "demo: rendering is not wired up yet; no frames were rendered."
