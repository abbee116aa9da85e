#!/usr/bin/env bash
# Benchmark (not a test): build and sample a timed path through 1,000 waypoints at 10,000
# frames with the real binary, three runs, wall time and peak memory of each.
#   tools/bench/timed_waypoints.sh [build-dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
flypath=${1:-$root/build}/src/app/flypath
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A smooth random walk of 1,000 waypoints (fixed seed), timed so that 24 fps gives frames
# 0 ... 9999.
awk 'BEGIN {
  srand(1); x = 0; y = 0; z = 5; hx = 1; hy = 0; hz = 0; T = 9999 / 24;
  print "fps: 24"; print "curve:"; print "  type: interpolate"; print "  points:";
  for (i = 0; i < 1000; i++) {
    printf "    - [%.6f, %.6f, %.6f]\n", x, y, z;
    hx += 0.4 * (2 * rand() - 1); hy += 0.4 * (2 * rand() - 1); hz += 0.1 * (2 * rand() - 1);
    n = sqrt(hx * hx + hy * hy + hz * hz); hx /= n; hy /= n; hz /= n;
    s = 0.5 + 2.5 * rand(); x += s * hx; y += s * hy; z += s * hz;
  }
  printf "  times: [";
  for (i = 0; i < 1000; i++) printf "%s%.17g", (i ? ", " : ""), i * T / 999;
  print "]";
}' > "$work/waypoints.yaml"
for run in 1 2 3; do
  /usr/bin/time -f "run $run: %e s wall, %M KB peak" "$flypath" sample "$work/waypoints.yaml" \
    -o "$work/frames.csv" -q
done
echo "frames: $(($(wc -l < "$work/frames.csv") - 1))"
