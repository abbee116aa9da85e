#!/usr/bin/env bash
# A flypath render as a Slurm job array: one array task per shard, every task the same
# command (--shard auto reads SLURM_ARRAY_TASK_ID / _COUNT / _MIN), all writing into one
# shared output folder. Submit from a folder every node sees:
#
#   sbatch --array=0-7 tools/renderfarm/slurm/flypath-array.sbatch scenes/demo.yaml \
#          paths/flythrough.yaml out/frames/frame_####.exr [more flypath render options]
#
# Resubmitting the same command finishes an interrupted job (--resume skips complete frames;
# the folder's .flypath-manifest.json refuses a resubmission with other settings).
#SBATCH --job-name=flypath
#SBATCH --cpus-per-task=2
#SBATCH --output=flypath-%A_%a.log
#SBATCH --signal=TERM@60
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=0-N flypath-array.sbatch SCENE PATH OUTPUT_PATTERN [options]" >&2
  exit 2
fi
scene=$1 path=$2 output=$3
shift 3
flypath=${FLYPATH:-flypath}
mkdir -p "$(dirname "$output")"
# Slurm sends SIGTERM at the time limit (and --signal=TERM@60 a minute before it): flypath
# finishes writing what is done, abandons the frame it renders and exits 143.
exec "$flypath" render "$scene" "$path" -o "$output" --shard auto --resume \
  --threads "${SLURM_CPUS_PER_TASK:-0}" "$@"
