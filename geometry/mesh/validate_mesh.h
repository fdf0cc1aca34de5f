#pragma once
// Checks that a Mesh is usable input: at least one triangle, finite coordinates within the
// float32 range, some extent and area, every index in range and every vertex field of length #V
// with finite values. Readers call it on what they parsed; clean_mesh calls it first.
#include "geometry/mesh/mesh.h"

#include <string_view>

namespace ramus::geometry {

/// Throws InvalidInput "<name>: ..." (one line naming the first problem) when `mesh` has no
/// vertices or triangles, a NaN/inf coordinate or one beyond float32 (|x| > FLT_MAX), all
/// vertices at one point, only zero-area triangles, an index outside [0, #V), or a vertex field
/// whose length is not #V or that holds a NaN/inf (naming the field and the first such vertex).
/// `name` is usually the file the mesh came from.
void validate_mesh(const Mesh& mesh, std::string_view name);

} // namespace ramus::geometry
