#!/usr/bin/env bash
# Benchmark (not a test): what a flypath process costs before it does its work, the real binary
# end to end. `flypath --version`, `flypath check paths/waypoints.yaml` and a one-frame render
# of the bundled turntable (scenes/turntable.yaml, 160x90, 1 spp, no bounces, fixed exposure: the frame itself
# takes milliseconds, so the run's wall time is the time to the first frame on disk: reading
# the vase, the BVH and, where flypath loads it, OpenImageIO). Runs round-robin (every binary
# and command once per round) so that they share the machine's load, and prints the medians of
# wall seconds, CPU seconds (user + system) and peak RSS (MB) from /usr/bin/time, with the
# 1-minute load.
#
#   tools/bench/startup.sh [--runs N] FLYPATH ...
#
# Each FLYPATH is a build folder (holding src/app/flypath) or a flypath binary (default: build).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=5
binaries=()
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    -h|--help) sed -n 2,13p "$0"; exit 0 ;;
    *) if [ -d "$1" ]; then binaries+=("$(cd "$1" && pwd)/src/app/flypath"); else binaries+=("$1"); fi; shift ;;
  esac
done
[ ${#binaries[@]} -gt 0 ] || binaries=("$root/build/src/app/flypath")
for b in "${binaries[@]}"; do [ -x "$b" ] || { echo "error: $b is not an executable" >&2; exit 1; }; done
[ -x /usr/bin/time ] || { echo "error: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
out=$(mktemp -d "${TMPDIR:-/tmp}/flypath-startup.XXXXXX")
trap 'rm -rf "$out"' EXIT
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "nan"; else print v[int((NR + 1) / 2)] }'; }
commands=(version check render)
run() {  # binary command round -> "wall cpu rss_kb"
  local b=$1 c=$2 r=$3 args
  case $c in
    version) args=(--version) ;;
    check) args=(check "$root/paths/waypoints.yaml") ;;
    render) args=(render "$root/scenes/turntable.yaml" "$root/paths/turntable.yaml" --frames 0
                  --size 160x90 --spp 1 --bounces 0 --exposure 0 -q -o "$out/$r-$RANDOM/f.png") ;;
  esac
  /usr/bin/time -f "%e %U %S %M" -o "$out/time" "$b" "${args[@]}" >/dev/null 2>"$out/err" ||
    { echo "error: $b ${args[*]} failed:" >&2; cat "$out/err" >&2; exit 1; }
  awk '{ printf "%s %.2f %s\n", $1, $2 + $3, $4 }' "$out/time"
}
echo "# flypath start-up, $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, $runs rounds, load $(cut -d' ' -f1 /proc/loadavg)"
declare -A wall cpu rss
for r in $(seq "$runs"); do
  for k in "${!binaries[@]}"; do
    for c in "${commands[@]}"; do
      read -r w u m < <(run "${binaries[$k]}" "$c" "$r")
      wall[$k,$c]+="$w "; cpu[$k,$c]+="$u "; rss[$k,$c]+="$m "
    done
  done
done
printf '%-8s %-50s %10s %10s %10s\n' command flypath "wall s" "CPU s" "RSS MB"
for c in "${commands[@]}"; do
  for k in "${!binaries[@]}"; do
    printf '%-8s %-50s %10s %10s %10.0f\n' "$c" "${binaries[$k]}" \
      "$(tr ' ' '\n' <<<"${wall[$k,$c]}" | grep . | median)" \
      "$(tr ' ' '\n' <<<"${cpu[$k,$c]}" | grep . | median)" \
      "$(tr ' ' '\n' <<<"${rss[$k,$c]}" | grep . | median | awk '{ print $1 / 1024 }')"
  done
done
echo "# load at the end $(cut -d' ' -f1 /proc/loadavg)"
