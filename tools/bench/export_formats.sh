#!/usr/bin/env bash
# Benchmark (not a test): `flypath export` of 10,000 frames in each of the six formats with the
# real binary, three runs each: wall time, peak memory and the size of what was written. The
# path is a B-spline with keyed fov and roll looking at a moving target (every per-frame field
# is different), at 24 fps, frames 0 ... 9999.
#   tools/bench/export_formats.sh [build-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
flypath=${1:-$root/build}/src/app/flypath
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/path.yaml" <<'EOF'
fps: 24
frames: 10000
curve:
  type: bspline
  points: [[0, 0, 2], [40, -10, 3], [60, 30, 8], [20, 60, 4], [-30, 40, 6], [-50, 0, 3], [-10, -30, 2]]
camera:
  fov: [{time: 0, value: 50}, {time: 200, value: 30, ease: in_out}, {time: 416, value: 60}]
  roll: [{time: 0, value: 0}, {time: 416, value: 15}]
  look:
    curve:
      type: interpolate
      points: [[0, 20, 1], [20, 20, 2], [10, 40, 1], [-20, 10, 2]]
      times: [0, 100, 300, 416.625]
EOF
"$flypath" check "$work/path.yaml" >/dev/null
# The baseline: loading and sampling the path, written as flypath's own CSV.
/usr/bin/time -o "$work/time" -f "%e %M" "$flypath" sample "$work/path.yaml" -o "$work/frames.csv" -q
read -r seconds kb < "$work/time"
echo "baseline: flypath sample -o frames.csv: $seconds s, $kb KB peak"
printf '%-11s %-17s %9s %9s %9s %10s %12s\n' format file "run 1 s" "run 2 s" "run 3 s" "peak KB" "bytes"
for spec in blender:cams.py gltf:cams.gltf chan:cams.chan nerfstudio:camera_path.json \
  transforms:transforms.json colmap:sparse/; do
  format=${spec%%:*}
  file=${spec#*:}
  times=()
  peak=0
  for run in 1 2 3; do
    rm -rf "${work:?}/out"
    /usr/bin/time -o "$work/time" -f "%e %M" "$flypath" export "$work/path.yaml" \
      -o "$work/out/$file" --size 1920x1080 -q
    read -r seconds kb < "$work/time"
    times+=("$seconds")
    ((kb > peak)) && peak=$kb
  done
  bytes=$(du -sb "$work/out/$file" | cut -f1)
  printf '%-11s %-17s %9s %9s %9s %10s %12s\n' "$format" "$file" "${times[@]}" "$peak" "$bytes"
done
