#!/usr/bin/env bash
# Benchmark (not a test): the memory and start-up of `flypath render` on big meshes, the
# figures behind README's "Memory" paragraph (issue 14's 5 M-triangle scene).
#
#   tools/bench/big_scene.sh [--millions M[,M...]] [--formats ply,obj] [--spp N] [--runs N] [BUILD_DIR]
#
# For each M (default 1,5) it writes a height field of about M million triangles (a grid of
# rolling hills, every triangle its own, no instancing) as binary PLY and/or OBJ with Debian's
# numpy, then renders one 1280x720 frame of it (--spp, default 4; 2 bounces; 2 threads; EXR
# written) and prints wall time, CPU time and peak RSS (medians of --runs, default 3) and the
# peak RSS per triangle. Files are cached in $FLYPATH_BENCH_DIR (default
# ${TMPDIR:-/tmp}/flypath-bench-big): the 5 M OBJ is about 250 MB.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
millions=1,5 formats=ply,obj spp=4 runs=3 build=$root/build
while [ $# -gt 0 ]; do
  case $1 in
    --millions) millions=$2; shift 2 ;;
    --formats) formats=$2; shift 2 ;;
    --spp) spp=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    -h | --help) sed -n 2,13p "$0"; exit 0 ;;
    *) build=$(cd "$1" && pwd); shift ;;
  esac
done
flypath=$build/src/app/flypath
[ -x "$flypath" ] || { echo "error: $flypath is not built" >&2; exit 1; }
python=/usr/bin/python3  # Debian's, with python3-numpy (another python3 may be first on PATH)
work=${FLYPATH_BENCH_DIR:-${TMPDIR:-/tmp}/flypath-bench-big}
mkdir -p "$work/out"
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

# write_field M FORMAT FILE: a (n+1)^2-vertex height field of 2 n^2 >= M million triangles.
write_field() {
  "$python" - "$1" "$2" "$3" <<'EOF'
import math, sys
import numpy as np
millions, fmt, path = float(sys.argv[1]), sys.argv[2], sys.argv[3]
n = math.ceil(math.sqrt(millions * 1e6 / 2))
x, y = np.meshgrid(np.linspace(-50, 50, n + 1), np.linspace(-50, 50, n + 1))
z = 6 * np.sin(x / 9) * np.cos(y / 7) + 0.4 * np.sin(x * 0.9 + y * 1.3)
v = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1).astype(np.float32)
i = np.arange(n)[None, :] + (n + 1) * np.arange(n)[:, None]
a, b, c, d = i.ravel(), i.ravel() + 1, i.ravel() + n + 1, i.ravel() + n + 2
f = np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)]).astype(np.int32)
with open(path, "wb") as out:
    if fmt == "ply":
        out.write(b"ply\nformat binary_little_endian 1.0\n")
        out.write(f"element vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n".encode())
        out.write(f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
        out.write(v.tobytes())
        rows = np.zeros(len(f), dtype=[("n", "u1"), ("i", "<i4", 3)])
        rows["n"], rows["i"] = 3, f
        out.write(rows.tobytes())
    else:
        np.savetxt(out, v, fmt="v %.5f %.5f %.5f")
        np.savetxt(out, f + 1, fmt="f %d %d %d")
print(len(f))
EOF
}

cat > "$work/path.yaml" <<'EOF'
fps: 24
frames: 2
curve: {type: bezier, points: [[-60, -60, 25], [-59, -59, 25]]}
camera: {fov: 50, look: {at: [0, 0, 0]}}
EOF
echo "# flypath big-scene memory, $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, $(git -C "$root" log -1 --format=%h 2>/dev/null || echo '?'), medians of $runs"
printf '%-10s %-6s %12s %10s %10s %12s %14s %s\n' millions format triangles wall_s cpu_s peak_MB bytes/triangle load
for m in ${millions//,/ }; do
  for fmt in ${formats//,/ }; do
    mesh=$work/field-${m}M.$fmt
    [ -s "$mesh" ] && [ -s "$mesh.count" ] || write_field "$m" "$fmt" "$mesh" > "$mesh.count"
    tris=$(cat "$mesh.count")
    cat > "$work/scene-${m}M-$fmt.yaml" <<EOF
render: {width: 1280, height: 720, spp: $spp, max_bounces: 2, background: [0.6, 0.7, 0.9], seed: 1}
materials:
  ground: {color: [0.45, 0.5, 0.35], roughness: 0.9}
lights:
  - {type: sun, direction: [-1, -0.6, -1.5], color: [1, 1, 1], intensity: 2, angle: 0.5}
objects:
  - {type: mesh, name: field, file: $(basename "$mesh"), material: ground}
EOF
    w=() c=() r=() l=$(cut -d' ' -f1 /proc/loadavg)
    for _ in $(seq "$runs"); do
      /usr/bin/time -f "TIME %e %M %U %S" "$flypath" render "$work/scene-${m}M-$fmt.yaml" "$work/path.yaml" \
        -o "$work/out/big.exr" --frames 0 --threads 2 --overwrite -q 2> "$work/log.txt" ||
        { cat "$work/log.txt" >&2; exit 1; }
      read -r wall rss user sys < <(awk '/^TIME/ { print $2, $3, $4, $5 }' "$work/log.txt")
      w+=("$wall") c+=("$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')") r+=("$rss")
    done
    rss=$(printf '%s\n' "${r[@]}" | median)
    printf '%-10s %-6s %12d %10s %10s %12.0f %14.0f %s\n' "$m" "$fmt" "$tris" \
      "$(printf '%s\n' "${w[@]}" | median)" "$(printf '%s\n' "${c[@]}" | median)" \
      "$(awk -v k="$rss" 'BEGIN { print k / 1024 }')" \
      "$(awk -v k="$rss" -v t="$tris" 'BEGIN { print k * 1024 / t }')" "$l"
  done
done
