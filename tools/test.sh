#!/usr/bin/env bash
# Installs what is missing, builds flypath with its tests, and runs the whole suite (ctest).
#   tools/test.sh                    Release build (build/), every test
#   tools/test.sh --sanitize         clang ASan + UBSan build of everything (build-sanitize/,
#                                    tools/sanitize/configure.sh), every test one by one
#   tools/test.sh --sanitize=quick   the slice CI runs, in the same folder: the tests of core,
#                                    spline, path, geometry (mesh readers), sequence, parse and
#                                    image (through the OpenImageIO module), each executable as
#                                    one process, without the few that take seconds under ASan;
#                                    the fuzz replays; the sanitizer canaries (tests/sanitize)
#   tools/test.sh --fuzz SECONDS     every libFuzzer target for SECONDS each (tools/fuzz.sh, in
#                                    the same folder; FLYPATH_JOBS targets at a time)
#   tools/test.sh --farm             installs slurm-wlm, munge and GNU parallel, then runs the
#                                    real farm tests (tests/farm/): Slurm and GNU parallel
#   tools/test.sh --ci               what CI runs (.ci/run): the Release suite, --sanitize=quick
#                                    and --fuzz 20
# Flags combine; the Release suite runs unless only other flags are given.
# Environment: FLYPATH_BUILD_DIR (default build), FLYPATH_SANITIZE_DIR (default
# build-sanitize), FLYPATH_JOBS (default nproc).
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
    --ci) release=1 sanitize=quick fuzz=20 ;;
    -h | --help) sed -n '2,20p' "$0"; exit 0 ;;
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

san_dir=${FLYPATH_SANITIZE_DIR:-$root/build-sanitize}
if [ -n "$sanitize" ]; then
  # One clang ASan + UBSan build folder (tools/sanitize/configure.sh), shared with
  # tools/fuzz.sh. Every leak, overflow and undefined behaviour fails the test that triggers it;
  # the canaries (tests/sanitize) fail if the sanitizers are not on.
  step_start
  "$root/tools/sanitize/configure.sh" "$san_dir"
  # new_delete_type_mismatch=0: OpenImageIO 2.4.7's TextureSystem::destroy deletes its
  # TextureSystemImpl through a pointer of another type (sized delete of 1 byte for 184), in
  # every process that drops a TextureCache; flypath's own code has -Wdelete-non-virtual-dtor
  # (-Wall) for that mistake.
  # intercept_tls_get_addr=0: clang 14's runtime takes a dynamic TLS block whose address is 16
  # past a page boundary for one with glibc 2.19's header (sanitizer_tls_get_addr.cpp) and reads
  # a bogus range from the two words before it; LeakSanitizer's tracer then dies on SIGSEGV at
  # exit ("Tracer caught signal 11"), in about half the renders that dlopen the OpenImageIO
  # module (google/sanitizers#1322, fixed after LLVM 16). Heap reachable only from such blocks
  # is still found through the threads' static TLS and the module's globals.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:new_delete_type_mismatch=0:intercept_tls_get_addr=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # The suppressions are read by every sanitized process, also those the tests run as the user
  # nobody (setpriv): a copy any user can read, since the checkout may be in a private folder.
  lsan_supp=$(mktemp "${TMPDIR:-/tmp}/flypath-lsan-XXXXXX.supp")
  trap 'rm -f "$lsan_supp"' EXIT
  cp "$root/tools/sanitize/lsan.supp" "$lsan_supp"
  chmod 0644 "$lsan_supp"
  export LSAN_OPTIONS=suppressions=$lsan_supp:print_suppressions=0
  if [ "$sanitize" = quick ]; then
    suites=(core_test spline_test path_test geometry_test sequence_test parse_test image_test)
    targets=("${suites[@]}" sanitizer_canary_heap_overflow sanitizer_canary_signed_overflow)
    fuzz_all=(path_loader scene_loader mesh_obj mesh_ply mesh_gltf sequence)
    for t in "${fuzz_all[@]}"; do
      targets+=("fuzz_replay_$t")
      [ -n "$fuzz" ] && targets+=("fuzz_$t")  # built here, in the same build command
    done
    cmake --build "$san_dir" -j "$jobs" --target "${targets[@]}"
    step_end "sanitizer build ($sanitize)"
    step_start
    # Left out of the slice (the full run has them): the tests that take 3 s or more under
    # ASan at -O1 (tessellating at fine tolerances, arc lengths and timings over dense
    # samples, an image cut at every byte), about 90% of the slice's test time.
    slow=(
      SurfaceTessellator.DeviationStaysWithinToleranceOnRandomPatches
      SurfaceTessellator.FlatRegionsGetFewTrianglesCurvedRegionsMany
      SurfaceTessellator.TorusAndVaseAreClosedWhereTheyShouldBe
      SurfaceTessellator.TriangleCountFallsAsTheToleranceGrows
      SurfaceTessellator.SphereVerticesLieOnTheSphereAndNormalsPointOutward
      SurfaceTessellator.MultiPatchModelHasNoBoundaryEdgesWhereItsPatchesJoin
      SurfaceTessellator.SphereFromEightPatchesIsClosed
      SurfaceTessellator.RationalSphereGetsTheTrianglesItsShapeNeeds
      SurfaceTessellator.TextureCoordinatesAreTheNormalizedParameters
      SurfaceTessellatorThreads.TheSameMeshBitForBitWithOneTwoAndFourThreads
      SurfaceTessellatorThreads.TheSameMeshAsTheSerialLoopBefore
      SurfaceTessellatorThreads.BudgetErrorsNameThePatchAndTheBudgetItHadLeft
      SimplifyMeshes.KeepsTheBudgetAndTheSilhouette
      SimplifyMeshes.TheBudgetGoesWhereTheSurfaceIsCurved
      ArcLength.MonotoneInBothDirections
      ArcLength.ConstantCurveHasZeroLength
      FrameSampler.ParameterTimingMovesTUniformlyInTime
      FrameSampler.SpeedIsThePositionDerivativeInTime
      FrameSampler.ArcLengthTimingSpacesFramesEquallyByAnIndependentMeasure
      IsCompleteImage.RejectsSmallFilesCutAtEveryByte
    )
    filter=$(IFS=:; echo "${slow[*]}")
    slice_tests() {  # slice_tests JOBS
      GTEST_FILTER="-$filter" ctest --test-dir "$san_dir" --output-on-failure -j "$1" \
        -R "^($(IFS='|'; echo "${suites[*]}"))[.]whole\$|^fuzz_replay_|^sanitizer_canary[.]"
    }
    if [ -n "$fuzz" ] && [ "$jobs" -ge 2 ]; then
      # With fuzzing too (--ci): the slice's tests, one executable at a time, are one more job
      # beside the fuzz targets, $jobs jobs at a time (each fuzz target is one tools/fuzz.sh,
      # its output in build-sanitize/fuzz-TARGET.out, printed at the end), so both cores stay
      # busy: an odd number of targets two at a time leaves one idle for the last one's
      # SECONDS, and the tests' ctest run on its last long executables.
      rm -f "$san_dir/slice.status"
      (
        status=0
        slice_tests 1 || status=$?
        echo "$status" >"$san_dir/slice.status"
      ) &
      running=1
      for t in "${fuzz_all[@]}"; do
        if [ "$running" -ge "$jobs" ]; then
          wait -n || true
          running=$((running - 1))
        fi
        FLYPATH_FUZZ_DIR=$san_dir FLYPATH_FUZZ_NO_BUILD=1 FLYPATH_JOBS=1 "$root/tools/fuzz.sh" \
          "$fuzz" "$t" >"$san_dir/fuzz-$t.out" 2>&1 &
        running=$((running + 1))
      done
      wait
      fuzz_status=0
      for t in "${fuzz_all[@]}"; do
        cat "$san_dir/fuzz-$t.out"
        [ "$(cat "$san_dir/fuzz-$t.status" 2>/dev/null)" = 0 ] || fuzz_status=1
      done
      step_end "sanitizer suite ($sanitize) and fuzzing ($fuzz s per target), side by side"
      slice_status=$(cat "$san_dir/slice.status" 2>/dev/null || echo 1)
      [ "$slice_status" -eq 0 ] || exit "$slice_status"
      [ "$fuzz_status" -eq 0 ] || exit "$fuzz_status"
      fuzz=  # done
    else
      slice_tests "$jobs"
      step_end "sanitizer suite ($sanitize)"
    fi
  else
    cmake --build "$san_dir" -j "$jobs"
    step_end "sanitizer build ($sanitize)"
    step_start
    ctest --test-dir "$san_dir" --output-on-failure -j "$jobs" -E '[.]whole$'
    step_end "sanitizer suite ($sanitize)"
  fi
fi

if [ -n "$fuzz" ]; then
  step_start
  FLYPATH_FUZZ_DIR=$san_dir "$root/tools/fuzz.sh" "$fuzz"
  step_end "fuzzing ($fuzz s per target)"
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
