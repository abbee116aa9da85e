#!/bin/sh
# Regenerates f_###.exr with flypath as it was before depth of field and motion blur (commit
# fd8f34f): builds that commit in a temporary worktree and renders scene.yaml along path.yaml.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel)
tmp=$(mktemp -d)
git -C "$repo" worktree add --detach "$tmp/src" fd8f34f
cmake -S "$tmp/src" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release -DFLYPATH_BUILD_TESTS=OFF
cmake --build "$tmp/build" -j2 --target flypath
rm -f "$here"/f_*.exr
"$tmp/build/src/app/flypath" render "$here/scene.yaml" "$here/path.yaml" -o "$here/f_###.exr" -q
rm -f "$here/.flypath-manifest.json"
git -C "$repo" worktree remove --force "$tmp/src"
rm -rf "$tmp"
