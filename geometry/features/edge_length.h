#pragma once
// Mean edge length of a mesh's unique edges at given positions (the scale the feature code
// measures its radii in).
#include "geometry/mesh/topology.h"

#include <Eigen/Core>

namespace ramus::geometry::features_detail {

/// Mean over topology.edges() of |V(a) − V(b)|; 0 without edges. V: #V×3, rows indexed as the
/// topology's vertices.
[[nodiscard]] inline double mean_edge_length(const Eigen::MatrixX3d& V, const Topology& topology) {
    const Eigen::MatrixX2i& E = topology.edges();
    double sum = 0.0;
    for (Eigen::Index e = 0; e < E.rows(); ++e) {
        sum += (V.row(E(e, 0)) - V.row(E(e, 1))).norm();
    }
    return E.rows() > 0 ? sum / static_cast<double>(E.rows()) : 0.0;
}

} // namespace ramus::geometry::features_detail
