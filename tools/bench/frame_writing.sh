#!/usr/bin/env bash
# Benchmark (not a test): what writing the frames costs the real binary. The direct-light
# frames of issue 15's table (the embree-limit probe scene, 1280x720, 1 spp, max_bounces 0,
# 2 threads, 8 frames) rendered by `flypath render` into EXR with each compression and into
# PNG; the run with `--exr-compression none` is the baseline, so the difference in user CPU
# time is the encoders' share (zip/piz/... compression; the float to half conversion and the
# file writes are in the baseline too). Runs round-robin (every build and setting once per
# round) so that they share the machine's load; prints medians of user CPU seconds, wall
# seconds and ms per frame as flypath reports it, with the 1-minute load.
#
#   tools/bench/frame_writing.sh [--runs N] [--settings "exr:piz exr:zip png ..."] FLYPATH ...
#
# Each FLYPATH is a build folder (holding src/app/flypath) or a flypath binary (default:
# build). The probe scene comes from tools/bench/end_to_end.sh's cache ($FLYPATH_BENCH_DIR,
# default ${TMPDIR:-/tmp}/flypath-bench): run that once first.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=3
settings="exr:none exr:piz exr:zip exr:zips png"
binaries=()
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --settings) settings=$2; shift 2 ;;
    -h|--help) sed -n 2,16p "$0"; exit 0 ;;
    *) if [ -d "$1" ]; then binaries+=("$(cd "$1" && pwd)/src/app/flypath"); else binaries+=("$1"); fi; shift ;;
  esac
done
[ ${#binaries[@]} -gt 0 ] || binaries=("$root/build/src/app/flypath")
for b in "${binaries[@]}"; do [ -x "$b" ] || { echo "error: $b is not an executable" >&2; exit 1; }; done
work=${FLYPATH_BENCH_DIR:-${TMPDIR:-/tmp}/flypath-bench}
[ -s "$work/probe_ply.yaml" ] && [ -s "$work/limit-scene.ply" ] ||
  { echo "error: no probe scene in $work: run tools/bench/end_to_end.sh --rows 1 once" >&2; exit 1; }
out=$(mktemp -d "${TMPDIR:-/tmp}/flypath-frame-writing.XXXXXX")
trap 'rm -rf "$out"' EXIT
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "nan"; else print v[int((NR + 1) / 2)] }'; }
echo "# flypath frame writing, $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, $runs rounds, load $(cut -d' ' -f1 /proc/loadavg)"
declare -A user wall perframe
for r in $(seq "$runs"); do
  for k in "${!binaries[@]}"; do
    for s in $settings; do
      ext=${s%%:*}; compression=${s#*:}; extra=()
      [ "$ext" = exr ] && extra=(--exr-compression "$compression")
      /usr/bin/time -f "TIME %e %U" "${binaries[$k]}" render "$work/probe_ply.yaml" "$work/probe_path.yaml" \
        -o "$out/f_####.$ext" --frames 0-7 --spp 1 --bounces 0 --threads 2 --overwrite "${extra[@]}" \
        > /dev/null 2> "$out/log.txt" || { echo "error: ${binaries[$k]} failed:" >&2; tail -3 "$out/log.txt" >&2; exit 1; }
      read -r w u < <(awk '/^TIME/ { print $2, $3 }' "$out/log.txt")
      key="$k $s"
      user[$key]+="$u "; wall[$key]+="$w "
      perframe[$key]+="$(sed -n 's/.*: \([0-9.]*\) ms per frame.*/\1/p' "$out/log.txt" | tail -1) "
    done
  done
done
printf '%-4s %-10s %10s %10s %10s %16s  %s\n' "#" setting "user s" "wall s" "ms/frame" "encode ms/frame" binary
for k in "${!binaries[@]}"; do
  base=$(printf '%s\n' ${user["$k exr:none"]:-} | median)
  for s in $settings; do
    key="$k $s"
    u=$(printf '%s\n' ${user[$key]} | median)
    share=$(awk -v u="$u" -v b="$base" 'BEGIN { if (b == "nan") print "-"; else printf "%.0f", (u - b) / 8 * 1000 }')
    printf '%-4s %-10s %10s %10s %10s %16s  %s\n' "$k" "$s" "$u" "$(printf '%s\n' ${wall[$key]} | median)" \
      "$(printf '%s\n' ${perframe[$key]} | median)" "$share" "${binaries[$k]}"
  done
done
echo "# load now $(cut -d' ' -f1 /proc/loadavg); 'encode ms/frame' = (user s - user s of exr:none) / 8 frames"
