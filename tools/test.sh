#!/usr/bin/env bash
# Installs what is missing, builds flypath with its tests, and runs the whole suite (ctest).
#   tools/test.sh                    Release build (build/), every test
#   tools/test.sh --sanitize         ASan + UBSan build of everything (build-sanitize/), every test
#   tools/test.sh --sanitize=quick   the same for the libraries below the renderer: spline, path,
#                                    geometry, sequence and parse tests and the fuzz replays
#   tools/test.sh --fuzz SECONDS     every libFuzzer target for SECONDS each (tools/fuzz.sh)
#   tools/test.sh --farm             installs slurm-wlm, munge and GNU parallel, then runs the
#                                    real farm tests (tests/farm/): Slurm and GNU parallel
#   tools/test.sh --ci               what CI runs (.ci/run): the Release suite, --sanitize=quick
#                                    and --fuzz 10
# Flags combine; the Release suite runs unless only other flags are given.
# Environment: FLYPATH_BUILD_DIR (default build), FLYPATH_JOBS (default nproc).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${FLYPATH_BUILD_DIR:-$root/build}
jobs=${FLYPATH_JOBS:-$(nproc)}

release=1 sanitize= fuzz= farm=0
while [ $# -gt 0 ]; do
  case $1 in
    --sanitize | --sanitize=full) sanitize=full release=0 ;;
    --sanitize=quick) sanitize=quick release=0 ;;
    --fuzz) fuzz=${2:?--fuzz needs SECONDS}; shift; release=0 ;;
    --fuzz=*) fuzz=${1#--fuzz=} release=0 ;;
    --farm) farm=1 release=0 ;;
    --ci) release=1 sanitize=quick fuzz=10 ;;
    -h | --help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "tools/test.sh: unknown option '$1' (see tools/test.sh --help)" >&2; exit 2 ;;
  esac
  shift
done

# Each step prints its wall time and CPU time (user + system of every process it ran), the
# figures README's "Tests and benchmarks" gives for CI.
clock_ticks=$(getconf CLK_TCK)
children_cpu() { awk -v t="$clock_ticks" '{printf "%.0f", ($16 + $17) / t}' "/proc/$$/stat"; }
step_start() { step_wall=$(date +%s) step_cpu=$(children_cpu); }
step_end() {
  echo "tools/test.sh: $1: $(($(date +%s) - step_wall)) s wall, $(($(children_cpu) - step_cpu)) s CPU" >&2
}

step_start
"$root/tools/setup.sh" "$build_dir"
step_end "setup and Release build"
if [ $release -eq 1 ]; then
  step_start
  ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
  step_end "Release suite"
fi

if [ -n "$sanitize" ]; then
  # Every leak, overflow and undefined behaviour fails the test that triggers it.
  san_dir=$root/build-sanitize
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$root" -B "$san_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLYPATH_SANITIZE=ON \
    -DFLYPATH_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$root/tools/sanitize/lsan.supp:print_suppressions=0
  start=$(date +%s)
  if [ "$sanitize" = quick ]; then
    targets=(spline_test path_test geometry_test sequence_test parse_test fuzz_replay_path_loader
      fuzz_replay_scene_loader fuzz_replay_mesh_obj fuzz_replay_mesh_ply fuzz_replay_sequence)
    cmake --build "$san_dir" -j "$jobs" --target "${targets[@]}"
    ctest --test-dir "$san_dir" --output-on-failure -j "$jobs" \
      -R '^(spline_test|path_test|geometry_test|sequence_test|parse_test|fuzz_replay_)'
  else
    cmake --build "$san_dir" -j "$jobs"
    ctest --test-dir "$san_dir" --output-on-failure -j "$jobs"
  fi
  echo "tools/test.sh: sanitizer run ($sanitize) took $(($(date +%s) - start)) s" >&2
fi

if [ -n "$fuzz" ]; then
  "$root/tools/fuzz.sh" "$fuzz"
fi

if [ $farm -eq 1 ]; then
  missing=()
  for p in slurm-wlm munge parallel bc; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "tools/test.sh --farm: installing ${missing[*]}" >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
  status=0
  for test in "$root"/tests/farm/*_farm_test.sh; do
    echo "== $(basename "$test")" >&2
    FLYPATH="$build_dir/src/app/flypath" "$test" || { rc=$?; [ $rc -eq 77 ] || status=$rc; }
  done
  exit $status
fi
