#include "geometry/io/detail/mesh_builder.h"

#include "geometry/error.h"
#include "geometry/io/detail/input_limits.h"

namespace ramus::geometry::io_detail {

void MeshBuilder::check_polygon_size(std::size_t count, std::string_view file) {
    if (count > static_cast<std::size_t>(kMaxPolygonCorners)) {
        throw InvalidInput(std::string(file) + ": a polygon has " + std::to_string(count) +
                           " corners, above the limit of " + std::to_string(kMaxPolygonCorners) +
                           " per polygon (triangulate it first)");
    }
}

Mesh MeshBuilder::to_mesh() {
    Mesh mesh;
    const auto nv = static_cast<Eigen::Index>(positions.size() / 3);
    const auto nf = static_cast<Eigen::Index>(triangles.size() / 3);
    mesh.V.resize(nv, 3);
    for (Eigen::Index i = 0; i < nv; ++i) {
        for (int k = 0; k < 3; ++k) {
            mesh.V(i, k) = positions[static_cast<std::size_t>(3 * i + k)];
        }
    }
    mesh.F.resize(nf, 3);
    for (Eigen::Index f = 0; f < nf; ++f) {
        for (int k = 0; k < 3; ++k) {
            mesh.F(f, k) = triangles[static_cast<std::size_t>(3 * f + k)];
        }
    }
    positions.clear();
    positions.shrink_to_fit();
    triangles.clear();
    triangles.shrink_to_fit();
    return mesh;
}

} // namespace ramus::geometry::io_detail
