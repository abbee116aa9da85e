#!/usr/bin/env bash
# A flypath render split over GNU parallel jobs: on this machine, or on others over ssh.
#   tools/renderfarm/parallel/render-parallel.sh SHARDS SCENE PATH OUTPUT_PATTERN [options]
# Environment: PARALLEL_OPTS (extra options for parallel, e.g. "-j 2" or
# "--sshloginfile nodes.txt"), FLYPATH (the flypath binary; on remote nodes, its path there).
# Each job runs `flypath render ... --shard auto --shard-count SHARDS`; flypath reads its
# shard from PARALLEL_SEQ (1 ... SHARDS).
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: render-parallel.sh SHARDS SCENE PATH OUTPUT_PATTERN [flypath render options]" >&2
  exit 2
fi
shards=$1 scene=$2 path=$3 output=$4
shift 4
flypath=${FLYPATH:-flypath}
mkdir -p "$(dirname "$output")"
# shellcheck disable=SC2086
seq "$shards" | parallel --halt now,fail=1 --line-buffer ${PARALLEL_OPTS:-} \
  "$flypath" render "$scene" "$path" -o "$output" --shard auto --shard-count "$shards" \
  --resume "$@" '# shard {}'
