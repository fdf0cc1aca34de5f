#!/bin/sh
# Regenerates the golden images under tests/golden/ from the current build (lavapipe).
# Run only when a rendering change is intended, then inspect and commit the PNGs.
#   tools/update-goldens.sh [BUILD_DIR]     (default: build)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
cmake --build "$build" --target ramus ramus_frame_vk_tests
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/ramus" demo --size 320x240 --validate --out "$tmp" >/dev/null
cp "$tmp/demo.png" "$root/tests/golden/demo_tree_320x240.png"
echo "updated tests/golden/demo_tree_320x240.png"
# One golden per compositing style (tests/frame/style_gallery_vk_test.cpp).
RAMUS_UPDATE_GOLDENS=1 "$build/tests/ramus_frame_vk_tests" \
    --gtest_filter=StyleGallery.GoldenImagePerStyle >/dev/null
echo "updated tests/golden/composite_*_320x240.png"
