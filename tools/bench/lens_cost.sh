#!/usr/bin/env bash
# The cost of depth of field, motion blur and AOVs per frame, with the real binary: renders the
# same frames of the demo (scenes/demo.yaml along paths/waypoints.yaml) with the lens closed or
# open and the shutter closed or open, and prints flypath's own ms per frame for each.
#   tools/bench/lens_cost.sh [FRAMES] [SPP] [THREADS]    (defaults: 30,90,150  8  2)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
flypath=${FLYPATH:-$root/build/src/app/flypath}
frames=${1:-30,90,150}
spp=${2:-8}
threads=${3:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Variants of the bundled files: the aperture added to the path's camera, the shutter to the
# scene's render settings. The scene's copies sit beside links to its files (meshes/, ...).
for entry in "$root"/scenes/*; do ln -s "$entry" "$tmp/"; done
rm "$tmp/demo.yaml"
sed -E '/^ *shutter:/d' "$root/scenes/demo.yaml" > "$tmp/closed.yaml"
sed -E 's/seed_mode: animated/seed_mode: animated, shutter: 0.5/' "$tmp/closed.yaml" > "$tmp/open.yaml"
sed -E '/^  aperture:/d' "$root/paths/waypoints.yaml" > "$tmp/pinhole.yaml"
sed -E 's/^camera:/camera:\n  aperture: 0.06/' "$tmp/pinhole.yaml" > "$tmp/lens.yaml"
grep -q 'shutter: 0.5' "$tmp/open.yaml" && grep -q 'aperture: 0.06' "$tmp/lens.yaml"
run() {
  local name=$1 scene=$2 path=$3
  shift 3
  local line
  line=$("$flypath" render "$tmp/$scene" "$tmp/$path" -o "$tmp/$name/f_####.exr" \
    --frames "$frames" --spp "$spp" --threads "$threads" --exposure 0 "$@" 2>&1 |
    grep '^rendered')
  printf '%-28s %s\n' "$name" "$(echo "$line" | sed -E 's/.*: ([0-9]+) ms per frame.*/\1 ms per frame/')"
}
echo "frames $frames at the scene's size, $spp spp, $threads threads"
run pinhole-shutter-closed closed.yaml pinhole.yaml
run lens-0.06 closed.yaml lens.yaml
run shutter-0.5 open.yaml pinhole.yaml
run lens-and-shutter open.yaml lens.yaml
run lens-shutter-aovs open.yaml lens.yaml --aovs depth,normal,albedo
