#pragma once
// A simplified copy of a mesh for the stages whose cost grows faster than the mesh but whose
// result does not need its resolution (root detection's contraction, root_detection.h): edge
// collapses by quadric error (meshoptimizer's meshopt_simplify) that keep the topology where
// they can and never move a boundary, down to a geometric error bound. The copy's vertices are a
// subset of the input's (to_input maps them back), so features found on it are input vertices.
#include "geometry/mesh/mesh.h"

#include <vector>

namespace ramus::geometry {

struct SimplifiedMesh {
    Mesh mesh;                 ///< positions and triangles only (no fields)
    std::vector<int> to_input; ///< per simplified vertex its input vertex
    double error = 0.0;        ///< the deviation reached (length units, <= max_error)
};

/// Collapses edges of `mesh` while the surface moves by at most `max_error` (length units) and
/// boundary vertices stay. Throws InvalidInput for an empty mesh or a non-positive bound.
[[nodiscard]] SimplifiedMesh simplify_mesh(const Mesh& mesh, double max_error);

} // namespace ramus::geometry
