#!/usr/bin/env bash
# Benchmark (not a test): issue 15's table, measured end to end on the real binary as a user
# runs it, beside Embree's own figures from ../shared/tools/embree-limit run in the same
# session on the same machine.
#
#   tools/bench/end_to_end.sh [--runs N] [--rows LIST] [BUILD_DIR ...]
#
# Each BUILD_DIR (default: build) holds a built flypath (src/app/flypath; for the
# tessellation-speed row also tests/geometry/geometry_benchmark); several are measured side
# by side in one go, row by row (so a before/after comparison shares the machine's load).
# Every figure is the median of N runs (default 3) with the 1-minute load average beside it;
# the machine's core count is printed once. --rows picks rows by number (1-7, default all).
#
# The probe scene (1,028,898 triangles, y up) is exported by the probe as OBJ, and written
# as binary PLY by `flypath tessellate`; both are cached in $FLYPATH_BENCH_DIR (default
# ${TMPDIR:-/tmp}/flypath-bench). The probe waits for a quiet machine before each of its
# measurements and may never find one on a shared machine: it is stopped after
# $PROBE_TIMEOUT seconds (default 900) and its figures are then reported as not measured
# (set PROBE_BVH_MS and PROBE_FRAME_MS to supply them from a quiet run).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
runs=3
rows=1,2,3,4,5,6,7
builds=()
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --rows) rows=$2; shift 2 ;;
    -h|--help) sed -n 2,20p "$0"; exit 0 ;;
    *) builds+=("$(cd "$1" && pwd)"); shift ;;
  esac
done
[ ${#builds[@]} -gt 0 ] || builds=("$root/build")
for b in "${builds[@]}"; do
  [ -x "$b/src/app/flypath" ] || { echo "error: $b/src/app/flypath is not built" >&2; exit 1; }
done
want() { [[ ",$rows," == *",$1,"* ]]; }
work=${FLYPATH_BENCH_DIR:-${TMPDIR:-/tmp}/flypath-bench}
mkdir -p "$work"
probe_dir=$root/../shared/tools/embree-limit
load() { cut -d' ' -f1 /proc/loadavg; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "nan"; else print v[int((NR + 1) / 2)] }'; }
cores=$(nproc)
echo "# flypath end-to-end benchmark, $(date -u +%Y-%m-%dT%H:%MZ), $cores cores, $runs runs per figure"
for b in "${builds[@]}"; do echo "# build: $b ($(git -C "$b/.." log -1 --format=%h 2>/dev/null || echo '?'))"; done

# --- The probe: its scene as OBJ, its BVH build and its primary + shadow frame ----------------
probe=$(EMBREE_LIMIT_BUILD="$work/embree-limit" "$probe_dir/build.sh")
probe_timeout=${PROBE_TIMEOUT:-900}
if [ ! -s "$work/limit-scene.obj" ] || [ -z "${PROBE_BVH_MS:-}" ]; then
  echo "# probe: BVH build (medium quality) and the OBJ export, at most ${probe_timeout}s, load $(load)"
  timeout "$probe_timeout" stdbuf -oL "$probe" --threads 2 --only-build --build-runs "$runs" \
    --obj "$work/limit-scene.obj" > "$work/probe-build.txt" 2>&1 || true
fi
if [ -z "${PROBE_FRAME_MS:-}" ] && { want 3 || want 4; }; then
  echo "# probe: traversal and frame figures, at most ${probe_timeout}s, load $(load)"
  timeout "$probe_timeout" stdbuf -oL "$probe" --threads 2 --skip-build --runs "$runs" \
    > "$work/probe-frame.txt" 2>&1 || true
fi
field() { { grep "^RESULT|$2|" "$1" 2>/dev/null || true; } | tr '|' '\n' | sed -n "s/^$3=//p" | head -1; }
bvh_ms=${PROBE_BVH_MS:-$(field "$work/probe-build.txt" build_MEDIUM_NONE commit_ms_med)}
bvh_foreign=$(field "$work/probe-build.txt" build_MEDIUM_NONE foreign_cores)
frame_ms=${PROBE_FRAME_MS:-$(field "$work/probe-frame.txt" frame_primary16coh+shadow16_ms ms_med)}
frame_foreign=$(field "$work/probe-frame.txt" frame_primary16coh+shadow16_ms foreign_cores)
bounce_mrays=$(field "$work/probe-frame.txt" diffuse_bounce_rtcIntersect16 Mrays_med)
echo "probe BVH build (medium): ${bvh_ms:-not measured (no quiet moment within ${probe_timeout}s)} ms${bvh_foreign:+ (foreign cores $bvh_foreign)}"
echo "probe frame, primary16 coherent + shadow16: ${frame_ms:-not measured} ms${frame_foreign:+ (foreign cores $frame_foreign)}"
echo "probe diffuse bounce rtcIntersect16: ${bounce_mrays:-not measured} Mrays/s"
[ -s "$work/limit-scene.obj" ] || { echo "error: the probe wrote no OBJ ($work/probe-build.txt)" >&2; exit 1; }

# --- The scene files -----------------------------------------------------------------------
cat > "$work/probe_obj.yaml" <<'EOF'
description: embree-limit probe scene (1,028,898 triangles), as OBJ
render: {width: 1280, height: 720, spp: 16, max_bounces: 4, background: [0.6, 0.7, 0.9], seed: 1}
materials:
  ground: {color: [0.55, 0.5, 0.4], roughness: 0.9}
lights:
  - {type: sun, direction: [0.3, -1, 0.2], color: [1, 1, 1], intensity: 3, angle: 0.5}
objects:
  - {type: mesh, name: probe, file: limit-scene.obj, material: ground}
EOF
sed 's/limit-scene.obj/limit-scene.ply/; s/as OBJ/as binary PLY/' "$work/probe_obj.yaml" > "$work/probe_ply.yaml"
# The probe's camera: at (-300, 75, -300) looking at (-100, 0, -100), y up, 45 degrees.
cat > "$work/probe_path.yaml" <<'EOF'
fps: 24
frames: 8
curve: {type: bezier, points: [[-300, 75, -300], [-299.5, 75, -299.5]]}
camera: {fov: 45, up: [0, 1, 0], look: {at: [-100, 0, -100]}}
EOF
cat > "$work/sphere.yaml" <<'EOF'
render: {width: 64, height: 36}
materials: {clay: {color: [0.8, 0.45, 0.3]}}
objects:
  - {type: nurbs_sphere, name: sphere, center: [0, 0, 0], radius: 2.5, material: clay,
     tessellation: {tolerance: 0.001}}
EOF
[ -s "$work/limit-scene.ply" ] ||
  "${builds[0]}/src/app/flypath" tessellate "$work/probe_obj.yaml" -o "$work/limit-scene.ply" -q

# --- Measurements --------------------------------------------------------------------------
# run_timed OUT CMD...: runs CMD with /usr/bin/time, stderr to OUT; prints "wall_s rss_kb"
run_timed() {
  local out=$1; shift
  /usr/bin/time -f "TIME %e %M %U %S" "$@" > /dev/null 2> "$out" || { echo "FAILED"; return; }
  awk '/^TIME/ { print $2, $3, $4 + $5 }' "$out"
}
ms_per_frame() { sed -n 's/.*: \([0-9.]*\) ms per frame.*/\1/p' "$1" | tail -1; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "" || b == "" || a == "nan" || b == "nan" || b == 0) print "-"; else printf "%.2fx", a / b }'; }

# start_up SCENE: start-up before the first frame = wall time of a 1-frame direct-light render
# minus that frame (with its EXR written); prints "seconds rss_mb load cpu_seconds" (the
# process's whole CPU time: on a loaded machine the less disturbed figure).
start_up() {
  local flypath=$1 scene=$2 s=() m=() c=() l
  l=$(load)
  for i in $(seq "$runs"); do
    read -r wall rss cpu < <(run_timed "$work/log.txt" "$flypath" render "$scene" "$work/probe_path.yaml" \
      -o "$work/out/start.exr" --frames 0 --spp 1 --bounces 0 --threads 2 --overwrite)
    local frame; frame=$(ms_per_frame "$work/log.txt")
    s+=("$(awk -v w="$wall" -v f="$frame" 'BEGIN { printf "%.3f", w - f / 1000 }')")
    m+=("$(awk -v r="$rss" 'BEGIN { printf "%.0f", r / 1024 }')")
    c+=("$cpu")
  done
  echo "$(printf '%s\n' "${s[@]}" | median) $(printf '%s\n' "${m[@]}" | median) $l $(printf '%s\n' "${c[@]}" | median)"
}
# frame_ms SPP BOUNCES EXT FRAMES: median ms per frame, writing included; prints "ms rss_mb load"
frame_time() {
  local flypath=$1 spp=$2 bounces=$3 ext=$4 frames=$5 t=() m=() l
  l=$(load)
  for i in $(seq "$runs"); do
    read -r wall rss _ < <(run_timed "$work/log.txt" "$flypath" render "$work/probe_obj.yaml" \
      "$work/probe_path.yaml" -o "$work/out/f_####.$ext" --frames "$frames" --spp "$spp" \
      --bounces "$bounces" --threads 2 --overwrite)
    t+=("$(ms_per_frame "$work/log.txt")")
    m+=("$(awk -v r="$rss" 'BEGIN { printf "%.0f", r / 1024 }')")
  done
  echo "$(printf '%s\n' "${t[@]}" | median) $(printf '%s\n' "${m[@]}" | median) $l"
}

printf '\n%-56s %-48s %s\n' "row" "figure (median of $runs; 1-min load)" "build"
line() { printf '%-56s %-48s %s\n' "$1" "$2" "$3"; }
ms() { awk -v s="$1" 'BEGIN { print s * 1000 }'; }
declare -A peak
names=()
for b in "${builds[@]}"; do names+=("$(basename "$(dirname "$b")")/$(basename "$b")"); peak[$b]=0; done
keep_peak() { [ "${2:-0}" -gt "${peak[$1]}" ] && peak[$1]=$2 || true; }
# Row by row, the builds one after the other, so that they share the machine's load.
for k in "${!builds[@]}"; do b=${builds[$k]}; want 1 || break
  read -r s rss l cpu < <(start_up "$b/src/app/flypath" "$work/probe_obj.yaml"); keep_peak "$b" "$rss"
  line "1a start-up from OBJ (target <= 4x probe BVH build)" "$s s = $(ratio "$(ms "$s")" "$bvh_ms") (cpu $cpu s); load $l" "${names[$k]}"
done
for k in "${!builds[@]}"; do b=${builds[$k]}; want 1 || break
  read -r s rss l cpu < <(start_up "$b/src/app/flypath" "$work/probe_ply.yaml"); keep_peak "$b" "$rss"
  line "1b start-up from binary PLY (target <= 2.5x)" "$s s = $(ratio "$(ms "$s")" "$bvh_ms") (cpu $cpu s); load $l" "${names[$k]}"
done
for k in "${!builds[@]}"; do b=${builds[$k]}; want 3 || break
  read -r t rss l < <(frame_time "$b/src/app/flypath" 1 0 exr 0-7); keep_peak "$b" "$rss"
  line "3 direct-light frame, EXR written (target <= 1.25x)" "$t ms = $(ratio "$t" "$frame_ms"); load $l" "${names[$k]}"
done
for k in "${!builds[@]}"; do b=${builds[$k]}; want 4 || break
  read -r t rss l < <(frame_time "$b/src/app/flypath" 16 4 png 0-1); keep_peak "$b" "$rss"
  line "4 16 spp, 4 bounces, PNG written (target <= 33x)" "$t ms = $(ratio "$t" "$frame_ms"); load $l" "${names[$k]}"
done
for k in "${!builds[@]}"; do b=${builds[$k]}; want 2 || break
  if [ "${peak[$b]}" -eq 0 ]; then read -r _ rss _ < <(start_up "$b/src/app/flypath" "$work/probe_obj.yaml"); keep_peak "$b" "$rss"; fi
  line "2 peak RSS of render (target <= 300 MB)" "${peak[$b]} MB (the largest of the renders)" "${names[$k]}"
done
for k in "${!builds[@]}"; do b=${builds[$k]}; want 5 || break
  "$b/src/app/flypath" tessellate "$work/sphere.yaml" -o "$work/out/sphere.ply" > "$work/log.txt" 2>&1 || true
  read -r tris dev < <(awk '$1 == "sphere" { print $3, $5 }' "$work/log.txt")
  line "5 NURBS sphere R 2.5 at 1e-3 (target <= 25000)" "${tris:-?} triangles, deviation ${dev:-?}" "${names[$k]}"
done
for k in "${!builds[@]}"; do b=${builds[$k]}; want 6 || break
  bench=$b/tests/geometry/geometry_benchmark
  if [ -x "$bench" ]; then
    l=$(load)
    rate=$("$bench" --benchmark_filter='BM_BicubicPatchSet/tolerance_1e-:3(/real_time)?$' \
      --benchmark_repetitions="$runs" --benchmark_report_aggregates_only=true 2>/dev/null |
      awk '/^BM_/ && !/_mean|_stddev|_cv/ { for (i = 1; i <= NF; ++i) if ($i ~ /^triangles\/s=/) { sub("triangles/s=", "", $i); r = $i } } END { print r }')
    line "6 tessellation, bicubic patches at 1e-3 (target >= 3M/s)" "${rate:-?} triangles/s; load $l" "${names[$k]}"
  else
    line "6 tessellation, bicubic patches at 1e-3" "not built (geometry_benchmark)" "${names[$k]}"
  fi
done
for k in "${!builds[@]}"; do b=${builds[$k]}; want 7 || break
  l=$(load); t=()
  for i in $(seq "$runs"); do
    read -r wall _ < <(run_timed "$work/log.txt" "$b/src/app/flypath" plot "$work/probe_path.yaml" \
      --scene "$work/probe_obj.yaml" -o "$work/out/plot.png" --quiet)
    t+=("$wall")
  done
  line "7 plot --scene of the 1M-triangle scene (target <= 1 s)" "$(printf '%s\n' "${t[@]}" | median) s; load $l" "${names[$k]}"
done
echo "# probe figures: BVH ${bvh_ms:-?} ms, frame ${frame_ms:-?} ms; load now $(load) on $cores cores"
