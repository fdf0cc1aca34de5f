#!/usr/bin/env bash
# CGAL's heat method (Debian libcgal-dev) beside `ramus bench geometry`, the comparison issues 13
# and 15 state their speed targets in: builds tools/cgal-compare into build-cgal once, then per
# mesh prints CGAL's Direct and intrinsic-Delaunay build + solve times (JSON lines) and the U
# pipeline's stages. Ratio = ramus U-pipeline total / CGAL total_ms. It also builds
# build-cgal/cgal_heat_unregularized (the same, without the 1e-8 CGAL adds to φ's diagonal) for
# accuracy comparisons: same arguments, --out writes the distances.
#   tools/compare-cgal.sh MESH... [--repeats N]   (needs `apt-get install libcgal-dev`)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=3
meshes=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        --repeats) repeats="$2"; shift 2 ;;
        *) meshes+=("$1"); shift ;;
    esac
done
[[ ${#meshes[@]} -gt 0 ]] || { echo "usage: tools/compare-cgal.sh MESH... [--repeats N]" >&2; exit 2; }
[[ -x build/ramus ]] || { echo "compare-cgal: build ramus first (build/ramus)" >&2; exit 1; }
if [[ ! -x build-cgal/cgal_heat || ! -x build-cgal/cgal_heat_unregularized ]]; then
    cmake -S tools/cgal-compare -B build-cgal -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build-cgal >/dev/null
fi
for mesh in "${meshes[@]}"; do
    echo "== $mesh"
    build-cgal/cgal_heat "$mesh" --repeats "$repeats"
    build-cgal/cgal_heat "$mesh" --idt --repeats "$repeats"
done
build/ramus bench geometry "${meshes[@]}" --repeats "$repeats" --root-detection off
