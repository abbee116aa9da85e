#!/usr/bin/env bash
# Prints the determinism table of README ("Determinism across machines"): a few frames of a
# scene rendered with each of Embree's kernels (--isa) and several thread counts, each run
# compared byte for byte with the default (automatic kernels, all threads).
#   tools/determinism_table.sh [SCENE PATH] [flypath render options]
# Default: scenes/demo.yaml along paths/flythrough.yaml, frames 0-240x60 at 320x180, 8 spp.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
flypath=${FLYPATH:-$root/build/src/app/flypath}
scene=${1:-$root/scenes/demo.yaml}
path=${2:-$root/paths/flythrough.yaml}
shift 2 2>/dev/null || true
options=("$@")
[ ${#options[@]} -gt 0 ] || options=(--frames 0-240x60 --size 320x180 --spp 8)
work=$(mktemp -d /tmp/flypath-determinism.XXXXXX)
trap 'rm -rf "$work"' EXIT

"$flypath" render "$scene" "$path" -o "$work/reference/f_####.exr" -q "${options[@]}"
printf '| kernels | threads 1 | threads 2 | threads 8 |\n|---|---|---|---|\n'
for isa in default sse4.2 avx2 avx512; do
  row="| $isa |"
  for threads in 1 2 8; do
    out=$work/$isa-$threads
    isa_option=()
    [ "$isa" = default ] || isa_option=(--isa "$isa")
    if ! "$flypath" render "$scene" "$path" -o "$out/f_####.exr" -q --threads "$threads" \
      "${isa_option[@]}" "${options[@]}" 2>"$work/err"; then
      row="$row not available on this CPU |"
      continue
    fi
    if diff -rq -x .flypath-manifest.json "$work/reference" "$out" >/dev/null; then
      row="$row identical |"
    else
      row="$row DIFFERENT |"
    fi
  done
  echo "$row"
done
grep -m1 'model name' /proc/cpuinfo | sed 's/^model name\s*: /CPU: /'
