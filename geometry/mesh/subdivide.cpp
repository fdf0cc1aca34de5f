#include "geometry/mesh/subdivide.h"

#include "geometry/error.h"
#include "geometry/mesh/topology.h"

#include <limits>
#include <string>

namespace ramus::geometry {
namespace {

Mesh subdivide_once(const Mesh& mesh) {
    const Eigen::Index n = mesh.V.rows();
    const Eigen::Index m = mesh.F.rows();
    const Topology topo(mesh.F, n); // throws InvalidInput for bad indices
    const Eigen::Index e = topo.edge_count();
    constexpr auto kMax = static_cast<Eigen::Index>(std::numeric_limits<int>::max());
    if (n + e > kMax || 4 * m > kMax) {
        throw InvalidInput("subdivide: " + std::to_string(m) +
                           " triangles are too many to subdivide (the result needs more than "
                           "2^31 - 1 vertices or triangles)");
    }
    const Eigen::MatrixX2i& edges = topo.edges();
    Mesh out;
    out.V.resize(n + e, 3);
    out.V.topRows(n) = mesh.V;
    for (Eigen::Index k = 0; k < e; ++k) {
        out.V.row(n + k) = 0.5 * (mesh.V.row(edges(k, 0)) + mesh.V.row(edges(k, 1)));
    }
    for (const auto& [name, field] : mesh.vertex_fields) {
        Eigen::VectorXd f(n + e);
        f.head(n) = field;
        for (Eigen::Index k = 0; k < e; ++k) {
            f[n + k] = 0.5 * (field[edges(k, 0)] + field[edges(k, 1)]);
        }
        out.vertex_fields.emplace(name, std::move(f));
    }
    // Corner k of face f lies between edges k−1 and k (face_edges(f, k) runs F(f,k) → F(f,k+1)).
    // A degenerate face has no edges: its midpoints are its own corners' (it stays degenerate).
    const FaceMatrix& fe = topo.face_edges();
    out.F.resize(4 * m, 3);
    for (Eigen::Index f = 0; f < m; ++f) {
        int mid[3];
        for (int k = 0; k < 3; ++k) {
            mid[k] = fe(f, k) >= 0 ? static_cast<int>(n + fe(f, k)) : mesh.F(f, k);
        }
        const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
        out.F.row(4 * f + 0) << a, mid[0], mid[2];
        out.F.row(4 * f + 1) << mid[0], b, mid[1];
        out.F.row(4 * f + 2) << mid[2], mid[1], c;
        out.F.row(4 * f + 3) << mid[0], mid[1], mid[2];
    }
    return out;
}

} // namespace

Mesh subdivide_midpoint(const Mesh& mesh, int levels) {
    if (levels < 0) {
        throw InvalidInput("subdivide: the level count must be at least 0, not " +
                           std::to_string(levels));
    }
    if (mesh.V.rows() > 0 && mesh.F.rows() > 0 &&
        (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows())) {
        throw InvalidInput("subdivide: triangle vertex index out of range");
    }
    Mesh out = mesh;
    for (int level = 0; level < levels; ++level) {
        out = subdivide_once(out);
    }
    return out;
}

} // namespace ramus::geometry
