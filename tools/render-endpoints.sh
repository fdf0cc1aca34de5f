#!/usr/bin/env bash
# Renders docs/endpoints/<mesh>.png for every real mesh of ../shared/data/meshes: the shaded mesh
# with the root, the root-detection end-points and the U end-points / branch points marked
# (`ramus render --features auto`), and writes <mesh>.json, the `ramus param` report of the same
# pipeline (counts, root, end-points, timings) that docs/endpoints/README.md tabulates.
#
# Usage: tools/render-endpoints.sh [MESH_NAME...]   (default: all ten)
# Environment: RAMUS (default build/ramus), MESHES (default ../shared/data/meshes),
#              OUT (default docs/endpoints), SIZE (default 960x720).
set -euo pipefail
cd "$(dirname "$0")/.."
RAMUS=${RAMUS:-build/ramus}
MESHES=${MESHES:-../shared/data/meshes}
OUT=${OUT:-docs/endpoints}
SIZE=${SIZE:-960x720}

# Per mesh: up axis and orbit camera (azimuth,elevation), chosen so the tree faces the viewer.
declare -A UP=(
    [aorta_bifurcation_closed]=y [aorta_bifurcation_open]=y [carotid_bifurcation_open]=z
    [cerebral_tree_open]=z [aortic_arch_open]=z [coronary_tree_closed]=y
    [pulmonary_tree_capped]=z [coronary_aneurysms_capped]=z [fertility]=y [octopus]=z)
declare -A CAMERA=(
    [aorta_bifurcation_closed]=0,30 [aorta_bifurcation_open]=0,30 [carotid_bifurcation_open]=30,10
    [cerebral_tree_open]=30,20 [aortic_arch_open]=0,10 [coronary_tree_closed]=60,20
    [pulmonary_tree_capped]=0,20 [coronary_aneurysms_capped]=20,10 [fertility]=0,10
    [octopus]=30,30)

names=("$@")
if [ ${#names[@]} -eq 0 ]; then
    names=(aorta_bifurcation_closed aorta_bifurcation_open carotid_bifurcation_open
           cerebral_tree_open aortic_arch_open coronary_tree_closed pulmonary_tree_capped
           coronary_aneurysms_capped fertility octopus)
fi
mkdir -p "$OUT"
for name in "${names[@]}"; do
    mesh="$MESHES/$name.ply"
    cmd=("$RAMUS" render "$mesh" --features auto --size "$SIZE" --up "${UP[$name]}"
         --camera "${CAMERA[$name]}" --out "$OUT/$name.png" --verbose)
    echo "+ ${cmd[*]}"
    "${cmd[@]}"
    "$RAMUS" param "$mesh" --component all --report "$OUT/$name.json"
done
