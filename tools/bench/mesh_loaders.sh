#!/usr/bin/env bash
# Benchmark (not a test): flypath's OBJ/PLY readers against Assimp and Debian's tinyobjloader
# (libtinyobjloader-dev, needed only here) and against reading the bytes, on the given files
# (default: the shared bunny and, if built, the embree-limit probe scene).
#   tools/bench/mesh_loaders.sh [build-dir] [FILE...]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}; shift || true
work=${TMPDIR:-/tmp}/flypath-bench-loaders
mkdir -p "$work"
g++ -O2 -std=c++20 -DGLM_FORCE_EXPLICIT_CTOR -DGLM_FORCE_XYZW_ONLY -I"$root/src" \
  "$root/tools/bench/mesh_loaders.cpp" "$build/src/geometry/libflypath_geometry.a" \
  "$build/src/spline/libflypath_spline.a" "$build/src/core/libflypath_core.a" \
  -lassimp -ltinyobjloader_double -lmeshoptimizer -lfmt -pthread -o "$work/mesh_loaders"
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  shared=$root/../shared/data/meshes
  [ -d "$shared" ] && files+=("$shared/stanford-bunny.obj" "$shared/bun_zipper.ply")
  for f in "$work"/../flypath-bench/limit-scene.obj "$work"/../flypath-bench/limit-scene.ply; do
    [ -f "$f" ] && files+=("$f")
  done
fi
echo "load: $(uptime | sed 's/.*load average/load average/') on $(nproc) cores"
"$work/mesh_loaders" "${files[@]}"
