#!/usr/bin/env bash
# GNU parallel: the recipe tools/renderfarm/parallel/render-parallel.sh renders a 24-frame
# sequence in 4 shards, 2 at a time; the frames must equal one local run byte for byte.
# Skips (exit 77) where GNU parallel is missing.
source "$(dirname "$0")/farm_common.sh"
command -v parallel >/dev/null || { echo "SKIPPED: GNU parallel is not installed" >&2; exit 77; }
out=$work/parallel
rm -rf "$out"
start=$(date +%s.%N)
FLYPATH=$flypath PARALLEL_OPTS="-j 2" "$root/tools/renderfarm/parallel/render-parallel.sh" 4 \
  "$scene" "$path" "$out/frame_####.exr" -q --threads 1
end=$(date +%s.%N)
compare_frames "$out"
printf 'farm test: GNU parallel, 4 shards: %.1f s\n' "$(echo "$end - $start" | bc)"
