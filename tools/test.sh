#!/usr/bin/env bash
# Installs what is missing, builds flypath with its tests, and runs the whole suite (ctest).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${FLYPATH_BUILD_DIR:-$root/build}
"$root/tools/setup.sh" "$build_dir"
ctest --test-dir "$build_dir" --output-on-failure -j "${FLYPATH_JOBS:-$(nproc)}"
