# Shared by the farm tests: a 24-frame sequence of a tiny scene, and its reference frames
# from one local run. Sourced; sets $work, $flypath, $scene, $path, $reference.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
flypath=${FLYPATH:-$root/build/src/app/flypath}
[ -x "$flypath" ] || { echo "farm test: $flypath is not built" >&2; exit 1; }
work=${FLYPATH_FARM_DIR:-$(mktemp -d /tmp/flypath-farm.XXXXXX)}
chmod 755 "$work"
scene=$work/scene.yaml
path=$work/path.yaml
cat >"$scene" <<'YAML'
render: {width: 64, height: 36, spp: 4, max_bounces: 2, background: [0.5, 0.6, 0.8]}
materials:
  clay: {color: [0.8, 0.5, 0.3], roughness: 0.6}
lights:
  - {type: sun, direction: [-1, -0.5, -2], intensity: 3}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: clay}
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], size: 40}
YAML
cat >"$path" <<'YAML'
fps: 24
frames: 24
curve: {type: bezier, points: [[-8, -6, 2], [-2, -8, 2], [4, -6, 2.5]]}
camera: {look: {at: [0, 0, 1]}}
YAML
reference=$work/reference
if [ ! -d "$reference" ]; then
  mkdir -p "$reference"
  "$flypath" render "$scene" "$path" -o "$reference/frame_####.exr" -q
fi

# compare_frames DIR: every frame of the reference is in DIR with the same bytes, and DIR has
# no other frame. Prints the result; returns non-zero on a difference.
compare_frames() {
  local dir=$1 bad=0 count=0
  for f in "$reference"/frame_*.exr; do
    count=$((count + 1))
    if ! cmp -s "$f" "$dir/$(basename "$f")"; then
      echo "farm test: $(basename "$f") differs or is missing in $dir" >&2
      bad=1
    fi
  done
  local extra
  extra=$(find "$dir" -maxdepth 1 -name 'frame_*' | wc -l)
  if [ "$extra" -ne "$count" ]; then
    echo "farm test: $dir has $extra frames, the reference $count" >&2
    bad=1
  fi
  [ $bad -eq 0 ] && echo "farm test: $count frames byte-identical to the local run"
  return $bad
}
