#!/usr/bin/env bash
# Installs what flypath needs from Debian 12's packages (only what is missing), then
# configures and builds it in Release. Sourced by demo.sh and test.sh; usable alone:
#   tools/setup.sh [build-dir]
# Environment: FLYPATH_BUILD_DIR (default: build), FLYPATH_JOBS (default: nproc).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-${FLYPATH_BUILD_DIR:-$root/build}}
jobs=${FLYPATH_JOBS:-$(nproc)}

# The packages of the README's dependency list.
packages=(
  cmake g++ make ninja-build pkg-config
  libglm-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libembree-dev libtbb-dev libopenimageio-dev libopenexr-dev libassimp-dev libcairo2-dev
  fonts-dejavu-core
  libjs-three libmeshoptimizer-dev
  libgtest-dev libbenchmark-dev libexpat1-dev libpng-dev
  clang-14 libclang-rt-14-dev
  ffmpeg
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "flypath setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "flypath setup: these Debian packages are missing and installing them needs root" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# A new build folder uses Ninja (ninja-build): it compiles a target's sources while the
# libraries it links are still being built, where Make waits for each library first, so both
# cores stay busy to the end (README "Tests and benchmarks"). A folder configured before keeps
# its generator (CMake refuses to switch one).
generator=()
[ -f "$build_dir/CMakeCache.txt" ] || ! command -v ninja >/dev/null || generator=(-G Ninja)
cmake -S "$root" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j "$jobs"
