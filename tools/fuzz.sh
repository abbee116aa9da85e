#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan, in the sanitizer build folder that
# tools/test.sh --sanitize shares: tools/sanitize/configure.sh) and runs each for SECONDS
# (default 60), FLYPATH_JOBS (default nproc) at a time, each on one core.
#   tools/fuzz.sh [SECONDS] [TARGET...]     targets: path_loader scene_loader mesh_obj mesh_ply mesh_gltf sequence
# The working corpus grows in build-sanitize/corpus/TARGET (seeded from paths/, scenes/,
# ../shared/data and tests/fuzz/seeds); a crash, hang (> 10 s for one input) or leak is
# written to build-sanitize/artifacts/TARGET/ and fails the run. Copy it into
# tests/fuzz/regressions/TARGET/ with the fix: ctest replays those (fuzz_replay_TARGET).
# Prints executions, coverage and crashes per target. Environment: FLYPATH_FUZZ_DIR (default
# build-sanitize), FLYPATH_FUZZ_NO_BUILD=1 (run the targets as built), FLYPATH_FUZZ_KEEP_GOING=1
# (record crashes and carry on).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(path_loader scene_loader mesh_obj mesh_ply mesh_gltf sequence)
build_dir=${FLYPATH_FUZZ_DIR:-${FLYPATH_SANITIZE_DIR:-$root/build-sanitize}}
jobs=${FLYPATH_JOBS:-$(nproc)}
shared=$root/../shared/data

# FLYPATH_FUZZ_NO_BUILD=1 runs the targets as built (a long campaign while sources change).
if [ -z "${FLYPATH_FUZZ_NO_BUILD:-}" ]; then
  "$root/tools/sanitize/configure.sh" "$build_dir"
  cmake --build "$build_dir" -j "$jobs" --target "${targets[@]/#/fuzz_}"
fi

seed() {  # seed TARGET: copies the seed files of TARGET into its corpus
  local corpus=$build_dir/corpus/$1
  mkdir -p "$corpus"
  case $1 in
    path_loader) cp "$root"/paths/*.yaml "$corpus"/ ;;
    scene_loader) cp "$root"/scenes/*.yaml "$corpus"/ ;;
    mesh_obj)
      cp "$root"/scenes/meshes/*.obj "$corpus"/
      [ -d "$shared" ] && cp "$shared"/edge_cases/obj/*.obj "$shared"/cornell/*.obj "$corpus"/ ;;
    mesh_ply) [ -d "$shared" ] && cp "$shared"/edge_cases/ply/*.ply "$corpus"/ ;;
    mesh_gltf) cp "$root"/tests/fuzz/seeds/mesh_gltf/*.gltf "$root"/tests/fuzz/seeds/mesh_gltf/*.glb "$corpus"/ ;;
    sequence) cp "$root"/tests/fuzz/seeds/sequence/* "$corpus"/ ;;
  esac
  cp "$root"/tests/fuzz/regressions/"$1"/* "$corpus"/ 2>/dev/null || true
}

# fuzz TARGET: runs one target for $seconds; its summary line goes to fuzz-TARGET.summary and
# its status to fuzz-TARGET.status.
fuzz() {
  local target=$1
  local artifacts=$build_dir/artifacts/$target
  mkdir -p "$artifacts"
  local log=$build_dir/fuzz-$target.log
  # FLYPATH_FUZZ_KEEP_GOING=1: fork mode that records a crash and carries on (to measure a
  # target whose known finding is not fixed yet).
  local keep=()
  [ -n "${FLYPATH_FUZZ_KEEP_GOING:-}" ] && keep=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  local dict=()
  case $target in
    path_loader | scene_loader) dict=(-dict="$root/tests/fuzz/yaml.dict") ;;
    mesh_gltf) dict=(-dict="$root/tests/fuzz/gltf.dict") ;;
  esac
  echo "flypath fuzz: $target for ${seconds} s (log: $log)" >&2
  # Findings of this run only: what an earlier run left in artifacts/ was reported then.
  local stamp=$build_dir/.fuzz-start-$target
  touch "$stamp"
  local status=0
  ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$root/tools/sanitize/lsan.supp \
    "$build_dir/tests/fuzz/fuzz_$target" "$build_dir/corpus/$target" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "${dict[@]}" "${keep[@]}" >"$log" 2>&1 || status=$?
  local execs cov corpus found
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' ||
    grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#' || echo '?')
  cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 || true)
  corpus=$(find "$build_dir/corpus/$target" -type f | wc -l)
  found=$(find "$artifacts" -type f -newer "$stamp" | wc -l)
  printf '%-13s %10s execs  %-22s corpus %5d  findings %d  exit %d\n' \
    "$target" "$execs" "${cov:-cov: ?}" "$corpus" "$found" "$status" >"$build_dir/fuzz-$target.summary"
  if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
    grep -m3 -E 'ERROR|SUMMARY|Test unit written' "$log" >&2 || true
    echo 1 >"$build_dir/fuzz-$target.status"
  else
    echo 0 >"$build_dir/fuzz-$target.status"
  fi
}

running=0
for target in "${targets[@]}"; do
  seed "$target"
  rm -f "$build_dir/fuzz-$target.summary" "$build_dir/fuzz-$target.status"
  fuzz "$target" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

failed=0
for target in "${targets[@]}"; do
  cat "$build_dir/fuzz-$target.summary" 2>/dev/null || echo "$target: no summary (the run failed)"
  [ "$(cat "$build_dir/fuzz-$target.status" 2>/dev/null)" = 0 ] || failed=1
done
exit $failed
