#include "geometry/mesh/simplify.h"

#include "geometry/error.h"

#include <meshoptimizer.h>

#include <cmath>
#include <vector>

namespace ramus::geometry {

SimplifiedMesh simplify_mesh(const Mesh& mesh, double max_error) {
    if (mesh.V.rows() == 0 || mesh.F.rows() == 0) {
        throw InvalidInput("simplify: the mesh has no triangles");
    }
    if (!(max_error > 0.0) || !std::isfinite(max_error)) {
        throw InvalidInput("simplify: the error bound must be positive");
    }
    const auto n = static_cast<std::size_t>(mesh.V.rows());
    std::vector<float> positions(3 * n);
    for (std::size_t v = 0; v < n; ++v) {
        for (int k = 0; k < 3; ++k) {
            positions[3 * v + std::size_t(k)] = static_cast<float>(mesh.V(Eigen::Index(v), k));
        }
    }
    std::vector<unsigned int> indices(3 * static_cast<std::size_t>(mesh.F.rows()));
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            indices[3 * std::size_t(f) + std::size_t(k)] = static_cast<unsigned int>(mesh.F(f, k));
        }
    }
    // meshopt_simplify's error is relative to the mesh's extent.
    const float scale = meshopt_simplifyScale(positions.data(), n, 3 * sizeof(float));
    const float relative = scale > 0.0f ? static_cast<float>(max_error / scale) : 0.0f;
    std::vector<unsigned int> kept(indices.size());
    float reached = 0.0f;
    const std::size_t count =
        meshopt_simplify(kept.data(), indices.data(), indices.size(), positions.data(), n,
                         3 * sizeof(float), 0, relative, meshopt_SimplifyLockBorder, &reached);
    // Compact the vertices the kept triangles use, in input order.
    std::vector<int> to_output(n, -1);
    SimplifiedMesh out;
    for (std::size_t i = 0; i < count; ++i) {
        to_output[kept[i]] = 0;
    }
    for (std::size_t v = 0; v < n; ++v) {
        if (to_output[v] == 0) {
            to_output[v] = static_cast<int>(out.to_input.size());
            out.to_input.push_back(static_cast<int>(v));
        }
    }
    out.mesh.V.resize(static_cast<Eigen::Index>(out.to_input.size()), 3);
    for (std::size_t i = 0; i < out.to_input.size(); ++i) {
        out.mesh.V.row(Eigen::Index(i)) = mesh.V.row(out.to_input[i]);
    }
    out.mesh.F.resize(static_cast<Eigen::Index>(count / 3), 3);
    for (std::size_t i = 0; i < count; ++i) {
        out.mesh.F(Eigen::Index(i / 3), int(i % 3)) = to_output[kept[i]];
    }
    out.error = static_cast<double>(reached) * static_cast<double>(scale);
    return out;
}

} // namespace ramus::geometry
