#pragma once
// Small connectivity helpers the feature code needs (vertex adjacency, boundary loops, ordered
// one-rings), built straight from F. Kept local to geometry/features so root and U-feature
// detection do not depend on the full Topology class.
#include "geometry/mesh/mesh.h"

#include <Eigen/Core>
#include <vector>

namespace ramus::geometry::features_detail {

/// Vertex adjacency in CSR form: the neighbours of v are adj[start[v] .. start[v+1]).
struct VertexGraph {
    std::vector<int> start;
    std::vector<int> adj;
    [[nodiscard]] int degree(int v) const {
        return start[static_cast<std::size_t>(v) + 1] - start[static_cast<std::size_t>(v)];
    }
};

[[nodiscard]] VertexGraph vertex_graph(const Eigen::MatrixX3i& F, Eigen::Index vertex_count);

/// Boundary loops (edges with exactly one face), each an ordered vertex list.
[[nodiscard]] std::vector<std::vector<int>> boundary_loops(const Eigen::MatrixX3i& F,
                                                           Eigen::Index vertex_count);

/// Ordered one-ring of every vertex (CSR like VertexGraph): neighbours in the cyclic order of the
/// incident faces. `closed[v]` is 1 for an interior vertex whose fan closes, 0 for boundary or
/// non-manifold vertices (then the order is that of one maximal fan walk, which may miss faces).
struct OrderedRings {
    std::vector<int> start;
    std::vector<int> ring;
    std::vector<char> closed;
};

[[nodiscard]] OrderedRings ordered_rings(const Eigen::MatrixX3i& F, Eigen::Index vertex_count);

/// Mean length over the unique edges of F with positions V.
[[nodiscard]] double mean_edge_length(const Eigen::MatrixX3d& V, const VertexGraph& graph);

/// |area-weighted mean of H| over the vertices within `radius` of `seed` reachable from it on the
/// mesh (at least its one-ring), H = (L·x)·n / (2A) the signed cotangent mean curvature (Meyer et
/// al. 2003); vertices flagged in `skip` (e.g. boundary vertices, whose L·x is one-sided) and
/// vertices whose star leaves the region are not counted. Signed values average noise out.
[[nodiscard]] double averaged_mean_curvature(const Mesh& mesh, const VertexGraph& graph,
                                             const std::vector<std::vector<int>>& vertex_faces,
                                             const std::vector<char>& skip, int seed,
                                             double radius);

/// Faces incident to each vertex.
[[nodiscard]] std::vector<std::vector<int>> vertex_faces(const Eigen::MatrixX3i& F,
                                                         Eigen::Index vertex_count);

} // namespace ramus::geometry::features_detail
