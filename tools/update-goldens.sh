#!/bin/sh
# Regenerates the golden images under tests/golden/ from the current build (lavapipe).
# Run only when a rendering change is intended, then inspect and commit the PNGs.
#   tools/update-goldens.sh [BUILD_DIR]     (default: build)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
cmake --build "$build" --target ramus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/ramus" demo --size 320x240 --validate --out "$tmp" >/dev/null
cp "$tmp/demo.png" "$root/tests/golden/demo_tree_320x240.png"
echo "updated tests/golden/demo_tree_320x240.png"
