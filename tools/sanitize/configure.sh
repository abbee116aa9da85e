#!/usr/bin/env bash
# Configures the one sanitizer build folder that tools/test.sh --sanitize[=quick] and
# tools/fuzz.sh share (default build-sanitize): clang 14, AddressSanitizer + UndefinedBehavior-
# Sanitizer, every library instrumented for libFuzzer (-fsanitize=fuzzer-no-link), the tests
# and the fuzz targets. The flags are OSS-Fuzz's (-O1 -gline-tables-only: stack traces with
# file:line, a fraction of full debug info's compile time); every target is a unity build
# (FLYPATH_UNITY) with or without ccache. The test sources are compiled at -O0
# (FLYPATH_TEST_OPTIMIZATION): at -O1 with the sanitizers clang took about 3 times as long
# on them (geometry_test's first batch: 29.6 against 10.9 CPU s), while what they check is
# the libraries' code, which keeps -O1, as do the fuzz targets. Sourced, or run as: tools/sanitize/configure.sh [DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
dir=${1:-${FLYPATH_SANITIZE_DIR:-$root/build-sanitize}}
command -v clang++-14 >/dev/null || {
  echo "flypath sanitize: clang++-14 is missing (apt-get install clang-14 libclang-rt-14-dev;" \
    "tools/setup.sh installs them)" >&2
  exit 1
}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Ninja for a new folder, as tools/setup.sh: the unity libraries no longer build one after
# the other (Make's order), the sanitized tests compile beside them.
generator=()
[ -f "$dir/CMakeCache.txt" ] || ! command -v ninja >/dev/null || generator=(-G Ninja)
cmake -S "$root" -B "$dir" "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DFLYPATH_SANITIZE=ON -DFLYPATH_FUZZ=ON -DFLYPATH_BUILD_TESTS=ON -DFLYPATH_BUILD_BENCHMARKS=OFF \
  -DFLYPATH_UNITY=ON -DFLYPATH_TEST_PCH=OFF -DFLYPATH_TEST_OPTIMIZATION=-O0 "${launcher[@]}" >/dev/null
