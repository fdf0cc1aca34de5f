#pragma once
// Midpoint subdivision: every edge gets a vertex at its midpoint and every triangle becomes four
// (the three corners and the middle one), so the surface and its shape stay exactly the same and
// the triangle count grows 4× per level. It makes larger meshes of the same vessel tree for the
// scale benchmark (`ramus bench geometry --scale`) and the tests that compare fields across
// resolutions: vertex i of the input is vertex i of the output, the midpoints follow (in edge order
// of Topology), and vertex fields are interpolated linearly (the midpoint of an edge gets the mean
// of its ends).
#include "geometry/mesh/mesh.h"

namespace ramus::geometry {

/// `mesh` subdivided `levels` times (0: a copy). Throws InvalidInput for bad indices, a negative
/// level count or a result beyond 2^31 − 1 vertices or triangles. Degenerate triangles (a repeated
/// index) are kept as four degenerate ones.
[[nodiscard]] Mesh subdivide_midpoint(const Mesh& mesh, int levels = 1);

} // namespace ramus::geometry
